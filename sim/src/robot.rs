//! The robot of a scenario as the plant needs it, from its model and its description (if any):
//! the ground contact points with the feet in leg order, the face a load lands on, the
//! configuration at t = 0, and the effective masses each contact point moves there, which its
//! contact law is made stable for.

use models::Description;
use nalgebra::{DMatrix, Matrix3xX, Matrix6xX};
use spatial::{Data, GeometryRole, JointKind, Matrix3, Model, ReferenceFrame, SE3, Shape, Vector3};

use crate::contact::{ContactPoint, PointKind, Rates};
use crate::error::{Result, invalid};
use crate::payload::{TopFace, corner_points};
use crate::scenario::{Scenario, sphere_on_body};
use crate::terrain::Terrain;

/// The robot's contact geometry and its configuration at t = 0.
#[derive(Clone, Debug)]
pub(crate) struct RobotSetup {
    /// The points that can touch the ground.
    pub points: Vec<ContactPoint>,
    /// Index in `points` of each foot: in leg order for a described robot, the collision
    /// spheres in model order for a bare URDF.
    pub feet: Vec<usize>,
    /// Where a load lands: the description's top face, or a bare URDF's first base box's.
    pub face: Option<TopFace>,
    /// The configuration at t = 0.
    pub q: Vec<f64>,
}

impl RobotSetup {
    /// The setup of `model` under `scenario`, with the robot's description if it has one.
    pub fn new(
        model: &Model,
        scenario: &Scenario,
        description: Option<&Description>,
    ) -> Result<Self> {
        let field = scenario.model.robot_field();
        let mut points = collision_points(model);
        let feet = match description {
            Some(d) => described_feet(model, d, &mut points, field)?,
            None => (0..points.len()).filter(|&k| points[k].kind == PointKind::Sphere).collect(),
        };
        let face = match description {
            Some(d) => {
                points.extend(torso_corners(model, &d.top_face, &points));
                TopFace::described(model, &d.top_face)
            }
            None => TopFace::of(model),
        };
        points.extend(extra_points(model, scenario, description)?);
        let q = initial_configuration(model, scenario, description, &points)?;
        Ok(RobotSetup { points, feet, face, q })
    }
}

/// The extra spheres: the scenario's, or the description's `contact_spheres`.
fn extra_points(
    model: &Model,
    scenario: &Scenario,
    description: Option<&Description>,
) -> Result<Vec<ContactPoint>> {
    let (spheres, field) = scenario.extra_spheres(description);
    let point = |(k, s): (usize, &crate::ExtraSphere)| {
        let (joint, placement) = sphere_on_body(s, model, &format!("{field}[{k}].frame"))?;
        Ok(ContactPoint {
            name: s.frame.clone(),
            kind: PointKind::ExtraSphere,
            leg: None,
            joint,
            local: placement.translation,
            radius: s.radius,
            max_depth: s.radius,
        })
    };
    spheres.iter().enumerate().map(point).collect()
}

/// Collision spheres and the corners of collision boxes, on bodies that move. Cylinders and
/// meshes are not contact geometry here.
fn collision_points(model: &Model) -> Vec<ContactPoint> {
    let mut points = Vec::new();
    for g in model.geometries().iter().filter(|g| g.role == GeometryRole::Collision) {
        let frame = &model.frames()[g.frame];
        let Some(joint) = frame.parent_joint else { continue };
        let pose = frame.placement * g.placement;
        match g.shape {
            Shape::Sphere { radius } => points.push(ContactPoint {
                name: g.link.clone(),
                kind: PointKind::Sphere,
                leg: None,
                joint,
                local: pose.translation,
                radius,
                max_depth: radius,
            }),
            Shape::Box { size } => points.extend(corner_points(&g.link, joint, &pose, &size)),
            Shape::Cylinder { .. } | Shape::Mesh { .. } => {}
        }
    }
    points
}

/// Each leg's foot, in leg order: the collision sphere of the foot frame's body that holds the
/// frame (the nearest, if several do: ANYmal's is centred 22.5 mm up the shank from its foot
/// frame), or else a sphere of the leg's `foot_radius` added at the frame.
fn described_feet(
    model: &Model,
    description: &Description,
    points: &mut Vec<ContactPoint>,
    field: &str,
) -> Result<Vec<usize>> {
    let mut feet = Vec::with_capacity(description.legs.len());
    for (leg, l) in description.legs.iter().enumerate() {
        let fault = |what: &str| invalid(field, format!("legs[{}].foot: {what}", l.name));
        let index = model.frame_index(&l.foot).map_err(|e| fault(&e.to_string()))?;
        let frame = &model.frames()[index];
        let joint = frame
            .parent_joint
            .ok_or_else(|| fault(&format!("'{}' is fixed to the world", l.foot)))?;
        let at = frame.placement.translation;
        let holds = |p: &ContactPoint| {
            p.kind == PointKind::Sphere
                && p.leg.is_none()
                && p.joint == joint
                && (p.local - at).norm() < p.radius
        };
        let found = (0..points.len()).filter(|&k| holds(&points[k])).min_by(|&a, &b| {
            (points[a].local - at).norm().total_cmp(&(points[b].local - at).norm())
        });
        let k = found.unwrap_or_else(|| {
            points.push(ContactPoint {
                name: l.foot.clone(),
                kind: PointKind::Foot,
                leg: None,
                joint,
                local: at,
                radius: l.foot_radius,
                max_depth: l.foot_radius,
            });
            points.len() - 1
        });
        points[k].leg = Some(leg);
        feet.push(k);
    }
    Ok(feet)
}

/// For a floating base with no collision box of its own (Solo12's is a mesh): the corners of
/// the box below the description's top face (its size, `depth` deep), so that a fallen torso
/// rests on the ground. None otherwise.
fn torso_corners(
    model: &Model,
    face: &models::TopFace,
    points: &[ContactPoint],
) -> Vec<ContactPoint> {
    let Some(base) = model.joints().iter().position(|j| j.kind == JointKind::FreeFlyer) else {
        return Vec::new();
    };
    if points.iter().any(|p| p.joint == base && p.kind == PointKind::BoxCorner) {
        return Vec::new();
    }
    let link = model
        .frames()
        .iter()
        .find(|f| f.parent_joint == Some(base) && f.kind == spatial::FrameKind::Body)
        .map_or("torso", |f| f.name.as_str());
    let [x, y, z] = face.center;
    let pose = SE3::from_translation(Vector3::new(x, y, z - face.depth / 2.0));
    let size = Vector3::new(face.size[0], face.size[1], face.depth);
    corner_points(link, base, &pose, &size).collect()
}

/// The configuration at t = 0: the base above the terrain (floating base), then the scenario's
/// posture, the description's standing one, or the neutral configuration.
fn initial_configuration(
    model: &Model,
    scenario: &Scenario,
    description: Option<&Description>,
    points: &[ContactPoint],
) -> Result<Vec<f64>> {
    let mut q = vec![0.0; model.nq()];
    spatial::neutral(model, &mut q)?;
    let start = if model.has_floating_base() { 7 } else { 0 };
    match (&scenario.initial.joint_positions, description) {
        (Some(posture), _) => {
            if posture.len() != q.len() - start {
                return Err(invalid(
                    "initial.joint_positions",
                    format!("has {} values, the model needs {}", posture.len(), q.len() - start),
                ));
            }
            q[start..].copy_from_slice(posture);
        }
        (None, Some(d)) => {
            let legs = d
                .leg_joints(model)
                .map_err(|e| invalid(scenario.model.robot_field(), e.to_string()))?;
            for (leg, joints) in d.legs.iter().zip(legs) {
                for (&joint, &value) in joints.iter().zip(&leg.standing) {
                    q[model.joints()[joint].idx_q] = value;
                }
            }
        }
        (None, None) => {}
    }
    if start == 7 {
        place_base(model, scenario, description, points, &mut q)?;
    }
    Ok(q)
}

/// The base's pose in `q`: at the scenario's x, y and roll-pitch-yaw, and its height above the
/// terrain (see [`crate::InitialState::base_height`]).
fn place_base(
    model: &Model,
    scenario: &Scenario,
    description: Option<&Description>,
    points: &[ContactPoint],
    q: &mut [f64],
) -> Result<()> {
    let s = &scenario.initial;
    let [x, y] = s.base_xy;
    let r =
        nalgebra::UnitQuaternion::from_euler_angles(s.base_rpy[0], s.base_rpy[1], s.base_rpy[2]);
    q[..7].copy_from_slice(&[x, y, 0.0, r.i, r.j, r.k, r.w]);
    let height = match (s.base_height, description) {
        (Some(h), _) => h,
        (None, Some(d)) => d.standing_height,
        (None, None) => resting_height(model, q, points)?,
    };
    q[2] = scenario.terrain.height_at(x, y) + height;
    Ok(())
}

/// The base height at which the lowest point of `points` (sphere bottoms, corners) touches a
/// level plane, the base origin at height 0 in `q`; 0 without points.
fn resting_height(model: &Model, q: &[f64], points: &[ContactPoint]) -> Result<f64> {
    let mut data = Data::new(model);
    spatial::forward_kinematics(model, &mut data, q)?;
    let lowest = points
        .iter()
        .map(|p| data.joint_placements()[p.joint].act_point(&p.local).z - p.radius)
        .fold(f64::INFINITY, f64::min);
    Ok(if lowest.is_finite() { -lowest } else { 0.0 })
}

/// The inverse mass matrix at `q`.
pub(crate) fn mass_matrix_inverse(
    model: &Model,
    data: &mut Data,
    q: &[f64],
) -> Result<DMatrix<f64>> {
    spatial::crba(model, data, q)?;
    Ok(spatial::mass_matrix_inverse(model, data)?.clone())
}

/// Each point's inverse effective masses ([`Rates`]) at `q` where it would touch each of the
/// terrain's faces (the sphere's deepest point; a level face without terrain), the largest
/// over the faces: what its contact law is made stable for.
pub(crate) fn point_rates(
    model: &Model,
    q: &[f64],
    inverse_mass: &DMatrix<f64>,
    points: &[ContactPoint],
    terrain: &Terrain,
) -> Result<Vec<Rates>> {
    let normals = terrain.face_normals();
    let normals = if normals.is_empty() { vec![Vector3::z()] } else { normals };
    let mut data = Data::new(model);
    spatial::compute_joint_jacobians(model, &mut data, q)?;
    let mut jacobian = Matrix6xX::zeros(model.nv());
    let mut out = Vec::with_capacity(points.len());
    for p in points {
        spatial::joint_jacobian(model, &data, p.joint, ReferenceFrame::World, &mut jacobian)?;
        let center = data.joint_placements()[p.joint].act_point(&p.local);
        let mut worst = Rates { normal: 0.0, tangential: 0.0 };
        for n in &normals {
            let j = point_jacobian(&jacobian, &(center - n * p.radius));
            let r = rates(&(&j * inverse_mass * j.transpose()), n);
            worst = Rates {
                normal: worst.normal.max(r.normal),
                tangential: worst.tangential.max(r.tangential),
            };
        }
        out.push(worst);
    }
    Ok(out)
}

/// The world velocity of the world point `at` per unit coordinate rate, from a body's world
/// Jacobian (twists at the world origin, linear first): `v + w x at`.
fn point_jacobian(jacobian: &Matrix6xX<f64>, at: &Vector3) -> Matrix3xX<f64> {
    let mut j = Matrix3xX::zeros(jacobian.ncols());
    for (c, column) in jacobian.column_iter().enumerate() {
        let linear = Vector3::new(column[0], column[1], column[2]);
        let angular = Vector3::new(column[3], column[4], column[5]);
        j.set_column(c, &(linear + angular.cross(at)));
    }
    j
}

/// The rates of a point whose `G = J M^-1 J^T` is `g` against a face of normal `n`: `n^T G n`
/// along it, and the largest eigenvalue of `G` restricted to the face's plane across it.
fn rates(g: &Matrix3, n: &Vector3) -> Rates {
    let across = Matrix3::identity() - n * n.transpose();
    Rates {
        normal: n.dot(&(g * n)),
        tangential: (across * g * across).symmetric_eigenvalues().max(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rates of the feet of built-in robot `name` at its standing posture on flat ground.
    fn foot_rates(name: &str) -> Vec<Rates> {
        let scenario =
            Scenario::from_json(&format!(r#"{{"model": {{"robot": {{"builtin": "{name}"}}}}}}"#))
                .unwrap();
        let description = scenario.model.description().unwrap();
        let model = scenario.model.model_of(description.as_ref()).unwrap();
        let setup = RobotSetup::new(&model, &scenario, description.as_ref()).unwrap();
        let inverse_mass = mass_matrix_inverse(&model, &mut Data::new(&model), &setup.q).unwrap();
        let rates =
            point_rates(&model, &setup.q, &inverse_mass, &setup.points, &Terrain::default());
        let rates = rates.unwrap();
        setup.feet.iter().map(|&k| rates[k]).collect()
    }

    /// The figures the crate documentation quotes: the vehicle's feet move 1.39 kg across the
    /// ground and 4.28 kg along its normal, Solo12's 26 g and 37 g.
    #[test]
    fn the_feet_move_the_effective_masses_the_documentation_quotes() {
        for (name, across, along) in [("vehicle", 1.39, 4.28), ("solo12", 0.026, 0.037)] {
            for (leg, r) in foot_rates(name).iter().enumerate() {
                let (t, n) = (1.0 / r.tangential, 1.0 / r.normal);
                println!("{name} leg {leg}: {t:.4} kg across, {n:.4} kg along the normal");
                assert!(
                    (t / across - 1.0).abs() < 0.01 && (n / along - 1.0).abs() < 0.01,
                    "{name}"
                );
            }
        }
    }

    #[test]
    fn a_point_on_a_free_body_moves_its_mass_along_a_face_through_its_centre() {
        // A 2 kg ball (inertia 0.01 about each axis), the point 0.1 m below its centre: pushed
        // up it moves 2 kg; pushed sideways it also turns the ball: 1/2 + 0.1^2 / 0.01 per kg.
        let g = Matrix3::from_diagonal(&Vector3::new(0.5 + 1.0, 0.5 + 1.0, 0.5));
        let r = rates(&g, &Vector3::z());
        assert!((r.normal - 0.5).abs() < 1e-15 && (r.tangential - 1.5).abs() < 1e-15);
    }
}
