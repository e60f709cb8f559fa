//! The shapes the page draws for a robot: its URDF's visual primitives, and for every body
//! with a mesh among its visuals (which the page cannot fetch) or with no visual primitive,
//! shapes along the links: a box for the torso from the description's top face, a rod from each
//! joint to the next and to the foot, and a sphere at each foot. A body's primitives do not
//! stand in for its meshes: Go1's and A1's torsos carry a 1 mm box beside the trunk's mesh, HyQ's
//! a small cylinder, Go1's legs the rotors' cylinders, and the feet's spheres are merged into
//! the shanks.

use controller::models::Description;
use serde_json::{Value, json};
use spatial::{GeometryRole, Model, SE3, Shape, Vector3};

/// A rod's radius as a fraction of its length.
const ROD_RADIUS: f64 = 0.12;

/// The shapes of `model` (described by `robot`), each on the link of `links` (frame indices,
/// the page's order) it belongs to, with its placement in that link's frame (column-major 4 x 4).
pub fn shapes(model: &Model, robot: &Description, links: &[usize]) -> Vec<Value> {
    let mut out = Vec::new();
    let joints = model.joints().len();
    let (mut primitive, mut meshed) = (vec![false; joints], vec![false; joints]);
    for g in model.geometries().iter().filter(|g| g.role == GeometryRole::Visual) {
        let body = model.frames()[g.frame].parent_joint;
        if let (Shape::Mesh { .. }, Some(j)) = (&g.shape, body) {
            meshed[j] = true;
        }
        let Some(link) = links.iter().position(|&k| k == g.frame) else { continue };
        let shape = match &g.shape {
            Shape::Box { size } => json!({"type": "box", "size": [size.x, size.y, size.z]}),
            Shape::Cylinder { radius, length } => {
                json!({"type": "cylinder", "radius": radius, "length": length})
            }
            Shape::Sphere { radius } => json!({"type": "sphere", "radius": radius}),
            Shape::Mesh { .. } => continue,
        };
        if let Some(j) = body {
            primitive[j] = true;
        }
        out.push(entry(link, &g.link, shape, &g.placement));
    }
    for joint in (0..joints).filter(|&j| meshed[j] || !primitive[j]) {
        out.extend(along_links(model, robot, links, joint));
    }
    out
}

/// The shapes drawn along `joint`'s body, whose visuals are meshes.
fn along_links(model: &Model, robot: &Description, links: &[usize], joint: usize) -> Vec<Value> {
    let frames = model.frames();
    let Some(link) = links.iter().position(|&k| frames[k].parent_joint == Some(joint)) else {
        return Vec::new();
    };
    let frame = &frames[links[link]];
    let name = &frame.name;
    // Points in the joint's frame, drawn in the link's.
    let in_link = frame.placement.inverse();
    if joint == 0 {
        let face = &robot.top_face;
        let [x, y, z] = face.center;
        let centre = SE3::from_translation(Vector3::new(x, y, z - face.depth));
        let size = [face.size[0], face.size[1], 2.0 * face.depth];
        return vec![entry(link, name, json!({"type": "box", "size": size}), &(in_link * centre))];
    }
    let mut ends: Vec<Vector3> = model
        .joints()
        .iter()
        .filter(|j| j.parent == Some(joint))
        .map(|j| j.placement.translation)
        .collect();
    let mut out = Vec::new();
    for leg in &robot.legs {
        let Ok(foot) = model.frame_index(&leg.foot) else { continue };
        if frames[foot].parent_joint == Some(joint) {
            let at = frames[foot].placement.translation;
            ends.push(at);
            let sphere = json!({"type": "sphere", "radius": leg.foot_radius});
            out.push(entry(link, &leg.foot, sphere, &(in_link * SE3::from_translation(at))));
        }
    }
    for end in ends.iter().filter(|e| e.norm() > 1e-6) {
        let length = end.norm();
        let rod = json!({"type": "cylinder", "radius": ROD_RADIUS * length, "length": length});
        out.push(entry(link, name, rod, &(in_link * rod_placement(end))));
    }
    out
}

/// The placement of a cylinder (along its z) from the origin to `end`.
fn rod_placement(end: &Vector3) -> SE3 {
    let rotation = nalgebra::Rotation3::rotation_between(&Vector3::z(), end).unwrap_or_else(|| {
        nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
    });
    SE3::new(rotation.into_inner(), end / 2.0)
}

fn entry(link: usize, name: &str, shape: Value, placement: &SE3) -> Value {
    let placement: Vec<f64> = placement.to_homogeneous().as_slice().to_vec();
    json!({"link": link, "name": name, "shape": shape, "placement": placement})
}
