//! What a renderer draws of a robot in the loop, for every front end (the browser demo and the
//! replays `trot run` writes): the links, the shapes on them, their world placements now, and
//! the ground.
//!
//! The shapes are the URDF's visual primitives, and for every body with a mesh among its visuals
//! (which a page cannot fetch) or with no visual primitive, shapes along the links: a box for the
//! torso from the description's top face, a rod from each joint to the next and to the foot, and
//! a sphere at each foot. A body's primitives do not stand in for its meshes: Go1's and A1's
//! torsos carry a 1 mm box beside the trunk's mesh, HyQ's a small cylinder, Go1's legs the
//! rotors' cylinders, and the feet's spheres are merged into the shanks.
//!
//! Matrices are **column-major** 4 x 4 (WebGL's and three.js's order).

use models::Description;
use nalgebra::Matrix4;
use serde_json::{Map, Value, json};
use sim::{Plant, Terrain};
use spatial::{Data, FrameKind, GeometryRole, Model, SE3, Shape, Vector3};

/// A rod's radius as a fraction of its length.
const ROD_RADIUS: f64 = 0.12;

/// The links a renderer places: the body frames of `model` (the feet among them), as frame
/// indices, in the order of [`placements`].
pub fn links(model: &Model) -> Vec<usize> {
    model
        .frames()
        .iter()
        .enumerate()
        .filter(|(_, f)| f.kind == FrameKind::Body)
        .map(|(k, _)| k)
        .collect()
}

/// The world placement of every link of `links` in `plant` now, then of the load (`None`
/// while there is none), each given to `each` in that order. `data` is `plant`'s model's
/// workspace.
pub fn placements(
    plant: &Plant,
    data: &mut Data,
    links: &[usize],
    mut each: impl FnMut(Option<Matrix4<f64>>),
) {
    let model = plant.model();
    // The plant's q is always a valid configuration, so kinematics cannot fail.
    let placed = spatial::forward_kinematics(model, data, plant.q())
        .and_then(|()| spatial::update_frame_placements(model, data));
    for &k in links {
        each(Some(if placed.is_ok() {
            data.frame_placements()[k].to_homogeneous()
        } else {
            Matrix4::identity()
        }));
    }
    each(plant.load().map(|load| {
        nalgebra::Isometry3::from_parts(load.position.into(), load.orientation).to_homogeneous()
    }));
}

/// The scene a renderer builds, as JSON: the robot's name, the links (names, in the order of
/// [`placements`]), the shapes on them ([`shapes`]), the load's size, the standing height and
/// the ground ([`terrain`], sampled over `area` where it is rough). Front ends add their own
/// keys.
pub fn scene(
    plant: &Plant,
    robot: &Description,
    links: &[usize],
    area: Area,
) -> Map<String, Value> {
    let model = plant.model();
    let names: Vec<&str> = links.iter().map(|&k| model.frames()[k].name.as_str()).collect();
    let mut out = Map::new();
    out.insert("robot".into(), json!(robot.name));
    out.insert("links".into(), json!(names));
    out.insert("shapes".into(), Value::Array(shapes(model, robot, links)));
    out.insert("load".into(), json!({"size": robot.top_face.load_size()}));
    out.insert("standingHeight".into(), json!(robot.standing_height));
    out.insert("terrain".into(), terrain(plant.terrain(), area));
    out
}

/// A rectangle of the ground (m, world x and y): where a rough field is sampled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Area {
    /// Smallest x.
    pub x_min: f64,
    /// Largest x.
    pub x_max: f64,
    /// Smallest y.
    pub y_min: f64,
    /// Largest y.
    pub y_max: f64,
}

/// Samples of a rough field per cell side: the page draws the ground between them as flat
/// triangles, within a few millimetres of the plant's smooth blend at this density.
pub const ROUGH_SAMPLES_PER_CELL: f64 = 4.0;
/// The most heights a rough field's drawing carries (a grid of 200 x 200): a larger area is
/// sampled more coarsely.
pub const ROUGH_MAX_SAMPLES: usize = 40_000;

/// The ground's drawing: `{"type": "flat", height}`, `{"type": "incline", angle}`,
/// `{"type": "slope", start, angle}`, `{"type": "steps", steps: [{x, height}...]}` (each step
/// raising the ground by its height from its x on), `{"type": "rough", x0, y0, dx, nx, ny,
/// heights}` (the plant's heights on a grid over `area`, row by row along x, `nx` to a row) or
/// `{"type": "none"}`.
pub fn terrain(terrain: &Terrain, area: Area) -> Value {
    match terrain {
        Terrain::None => json!({"type": "none"}),
        Terrain::Flat { height } => json!({"type": "flat", "height": height}),
        Terrain::Incline { angle } => json!({"type": "incline", "angle": angle}),
        Terrain::FlatThenSlope { start, angle } => {
            json!({"type": "slope", "start": start, "angle": angle})
        }
        Terrain::Steps { steps } => json!({"type": "steps", "steps": steps}),
        Terrain::Rough { cell, .. } => {
            let (width, depth) = (area.x_max - area.x_min, area.y_max - area.y_min);
            let fine = cell / ROUGH_SAMPLES_PER_CELL;
            let coarse = (width * depth / ROUGH_MAX_SAMPLES as f64).sqrt();
            let mut dx = fine.max(coarse);
            let count =
                |dx: f64| ((width / dx).ceil() as usize + 1, (depth / dx).ceil() as usize + 1);
            // The grid's ends are included: widened until they fit.
            while count(dx).0 * count(dx).1 > ROUGH_MAX_SAMPLES {
                dx *= 1.01;
            }
            let (nx, ny) = count(dx);
            let mut heights = Vec::with_capacity(nx * ny);
            for j in 0..ny {
                for i in 0..nx {
                    let (x, y) = (area.x_min + i as f64 * dx, area.y_min + j as f64 * dx);
                    // To 0.1 mm, finer than a drawing shows; fewer digits, a smaller file.
                    heights.push((terrain.height_at(x, y) * 1e4).round() / 1e4);
                }
            }
            json!({"type": "rough", "x0": area.x_min, "y0": area.y_min, "dx": dx, "nx": nx,
                   "ny": ny, "heights": heights})
        }
    }
}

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

#[cfg(test)]
mod tests {
    use super::*;

    const AREA: Area = Area { x_min: -1.0, x_max: 4.0, y_min: -2.0, y_max: 1.5 };

    #[test]
    fn a_rough_field_is_drawn_from_the_plants_heights_on_a_grid_over_the_area() {
        let rough = Terrain::Rough { amplitude: 0.05, cell: 0.5, start: 1.0, seed: 3 };
        let drawn = terrain(&rough, AREA);
        assert_eq!(drawn["type"], "rough");
        let dx = drawn["dx"].as_f64().unwrap();
        assert_eq!(dx, 0.5 / ROUGH_SAMPLES_PER_CELL);
        let (nx, ny) = (drawn["nx"].as_u64().unwrap(), drawn["ny"].as_u64().unwrap());
        assert_eq!((nx, ny), (41, 29), "5 m by 3.5 m at {dx} m, ends included");
        let heights = drawn["heights"].as_array().unwrap();
        assert_eq!(heights.len() as u64, nx * ny);
        let (mut bumps, mut worst) = (0, 0.0f64);
        for j in 0..ny as usize {
            for i in 0..nx as usize {
                let (x, y) = (-1.0 + i as f64 * dx, -2.0 + j as f64 * dx);
                let h = heights[j * nx as usize + i].as_f64().unwrap();
                worst = worst.max((h - rough.height_at(x, y)).abs());
                bumps += usize::from(h.abs() > 0.005);
            }
        }
        // Rounded to 0.1 mm, and bumpy past the field's start.
        assert!(worst <= 0.5e-4 + 1e-12, "{worst}");
        assert!(bumps > 200, "{bumps} heights off zero");
    }

    #[test]
    fn a_rough_field_over_a_large_area_is_sampled_more_coarsely() {
        let rough = Terrain::Rough { amplitude: 0.05, cell: 0.5, start: 0.0, seed: 1 };
        let area = Area { x_min: 0.0, x_max: 200.0, y_min: -50.0, y_max: 50.0 };
        let drawn = terrain(&rough, area);
        let n = drawn["heights"].as_array().unwrap().len();
        assert!(n <= ROUGH_MAX_SAMPLES && n > ROUGH_MAX_SAMPLES * 9 / 10, "{n} heights");
    }

    #[test]
    fn steps_slopes_and_flat_ground_are_described_by_their_parameters() {
        let steps = Terrain::Steps {
            steps: vec![sim::Step { x: 2.0, height: 0.08 }, sim::Step { x: 2.3, height: 0.05 }],
        };
        assert_eq!(
            terrain(&steps, AREA),
            json!({"type": "steps", "steps": [{"x": 2.0, "height": 0.08}, {"x": 2.3, "height": 0.05}]})
        );
        let slope = Terrain::FlatThenSlope { start: 2.0, angle: 0.1 };
        assert_eq!(terrain(&slope, AREA), json!({"type": "slope", "start": 2.0, "angle": 0.1}));
        assert_eq!(terrain(&Terrain::default(), AREA), json!({"type": "flat", "height": 0.0}));
    }
}
