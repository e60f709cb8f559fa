//! Export of a model and a scenario to MuJoCo's MJCF, for the cross-check and the speed
//! comparison with MuJoCo (sim/mujoco/), and the conversions between Pinocchio's and MuJoCo's
//! state layouts.
//!
//! One MuJoCo body per joint, at the joint's placement, with the joint's merged inertia given
//! explicitly (`<inertial>`, so geoms add no mass). Shapes keep their size: collision spheres
//! and boxes and the scenario's extra spheres collide with the floor and the load; cylinders
//! are drawn only, as in the plant. A floating base gets a `<freejoint>`, every other joint a
//! hinge or slide with a motor limited to its effort. The integrator is MuJoCo's `Euler`
//! (semi-implicit, like the plant) at the plant's sub-step. Contact softness is MuJoCo's own
//! (default `solref`/`solimp`); friction is the scenario's (MuJoCo takes the larger of two
//! geoms' coefficients, so the torso box gets the smaller of the ground's and the load's).
//!
//! MuJoCo's free joint keeps `[x y z qw qx qy qz]` and a velocity whose linear part is in the
//! world frame; Pinocchio's keeps `[x y z qx qy qz qw]` and the linear velocity in the base
//! frame. [`qpos_from_q`] and the functions beside it convert.

use std::fmt::Write;

use models::Description;
use nalgebra::UnitQuaternion;
use spatial::{GeometryRole, JointKind, Model, SE3, Shape, Vector3};

use crate::contact::{ContactPoint, PointKind};
use crate::error::{Result, invalid};
use crate::robot::RobotSetup;
use crate::scenario::Scenario;
use crate::terrain::Terrain;

/// A free box resting somewhere, to add to the export (the load).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoadBox {
    /// Mass (kg).
    pub mass: f64,
    /// Side lengths (m).
    pub size: Vector3,
    /// Centre in the world (m), level.
    pub position: Vector3,
}

/// The paper's 60 kg load (0.6 x 0.3 x 0.2 m) resting centred on the top face of a robot
/// standing level at its standing height (for the vehicle, 0.687 m, the face 0.125 m above the
/// torso's centre).
pub fn resting_load(robot: &Description) -> LoadBox {
    let size = Vector3::new(0.6, 0.3, 0.2);
    let [x, y, z] = robot.top_face.center;
    LoadBox {
        mass: 60.0,
        size,
        position: Vector3::new(x, y, robot.standing_height + z + size.z / 2.0),
    }
}

/// The MJCF text of `model` under `scenario` (gravity, sub-step, flat terrain or none,
/// friction, extra spheres, initial state as the keyframe `initial`), with an optional load.
pub fn to_mjcf(model: &Model, scenario: &Scenario, load: Option<&LoadBox>) -> Result<String> {
    scenario.validate()?;
    let floor = match &scenario.terrain {
        Terrain::None => None,
        Terrain::Flat { height } => Some(*height),
        _ => return Err(invalid("terrain", "the MJCF export supports flat terrain or none")),
    };
    let (mu_ground, mu_load) = (scenario.contact.ground.friction, scenario.contact.load.friction);
    let mut xml = String::new();
    let g = scenario.gravity.0;
    let dt = scenario.integration.substep();
    writeln!(xml, "<mujoco model=\"{}\">", model.name()).unwrap();
    writeln!(xml, "  <compiler angle=\"radian\" autolimits=\"true\"/>").unwrap();
    writeln!(
        xml,
        "  <option timestep=\"{dt}\" integrator=\"Euler\" gravity=\"{} {} {}\"/>",
        g[0], g[1], g[2]
    )
    .unwrap();
    writeln!(xml, "  <worldbody>").unwrap();
    if let Some(h) = floor {
        let f = friction(mu_ground);
        writeln!(
            xml,
            "    <geom name=\"floor\" type=\"plane\" size=\"0 0 1\" pos=\"0 0 {h}\" contype=\"0\" conaffinity=\"1\" friction=\"{f}\"/>"
        )
        .unwrap();
    }
    let description = scenario.model.description()?;
    let setup = RobotSetup::new(model, scenario, description.as_ref())?;
    let spheres = added_spheres(&setup.points);
    let geoms = Geoms { model, spheres: &spheres, mu_ground, mu_torso: mu_ground.min(mu_load) };
    geoms.write(&mut xml, None, 2);
    for root in
        model.joints().iter().enumerate().filter(|(_, j)| j.parent.is_none()).map(|(i, _)| i)
    {
        write_body(&mut xml, &geoms, root, 2);
    }
    if let Some(l) = load {
        write_load(&mut xml, l, mu_load);
    }
    writeln!(xml, "  </worldbody>").unwrap();
    write_actuators(&mut xml, model);
    write_keyframe(&mut xml, model, &setup.q, load)?;
    writeln!(xml, "</mujoco>").unwrap();
    Ok(xml)
}

/// The spheres the plant adds to the model's collision shapes, each with its joint, placement
/// in the joint's frame, radius and geom name: the feet added at foot frames
/// (`<frame>_sphere`) and the extra spheres (`<frame>_sphere<k>`, k counting them).
fn added_spheres(points: &[ContactPoint]) -> Vec<(usize, SE3, f64, String)> {
    let mut extra = 0;
    let mut spheres = Vec::new();
    for p in points {
        let name = match p.kind {
            PointKind::Foot => format!("{}_sphere", p.name),
            PointKind::ExtraSphere => {
                extra += 1;
                format!("{}_sphere{}", p.name, extra - 1)
            }
            PointKind::Sphere | PointKind::BoxCorner => continue,
        };
        spheres.push((p.joint, SE3::from_translation(p.local), p.radius, name));
    }
    spheres
}

/// What decides each geom: the model's shapes and the added spheres by joint.
struct Geoms<'a> {
    model: &'a Model,
    /// Extra spheres: joint, placement in its frame, radius, name.
    spheres: &'a [(usize, SE3, f64, String)],
    mu_ground: f64,
    mu_torso: f64,
}

impl Geoms<'_> {
    /// The geoms carried by `joint`'s body (`None`: the world).
    fn write(&self, xml: &mut String, joint: Option<usize>, depth: usize) {
        let pad = "  ".repeat(depth);
        let model = self.model;
        for (index, g) in
            model.geometries().iter().enumerate().filter(|(_, g)| g.role == GeometryRole::Collision)
        {
            let frame = &model.frames()[g.frame];
            if frame.parent_joint != joint {
                continue;
            }
            let at = pose(&(frame.placement * g.placement));
            let (kind, size, collides, mu) = match &g.shape {
                Shape::Sphere { radius } => {
                    ("sphere", format!("{radius}"), joint.is_some(), self.mu_ground)
                }
                Shape::Box { size } => (
                    "box",
                    format!("{} {} {}", size.x / 2.0, size.y / 2.0, size.z / 2.0),
                    joint.is_some(),
                    self.mu_torso,
                ),
                Shape::Cylinder { radius, length } => {
                    ("cylinder", format!("{radius} {}", length / 2.0), false, self.mu_ground)
                }
                Shape::Mesh { .. } => continue,
            };
            let contype = if collides {
                "contype=\"1\" conaffinity=\"0\""
            } else {
                "contype=\"0\" conaffinity=\"0\" group=\"1\""
            };
            writeln!(
                xml,
                "{pad}<geom name=\"{}_{index}\" type=\"{kind}\" size=\"{size}\" {at} {contype} friction=\"{}\"/>",
                g.link,
                friction(mu)
            )
            .unwrap();
        }
        for (_, placement, radius, name) in self.spheres.iter().filter(|s| Some(s.0) == joint) {
            let at = pose(placement);
            writeln!(
                xml,
                "{pad}<geom name=\"{name}\" type=\"sphere\" size=\"{radius}\" {at} contype=\"1\" conaffinity=\"0\" friction=\"{}\"/>",
                friction(self.mu_ground)
            )
            .unwrap();
        }
    }
}

/// A joint's body, its inertia, geoms and children.
fn write_body(xml: &mut String, geoms: &Geoms, joint: usize, depth: usize) {
    let model = geoms.model;
    let j = &model.joints()[joint];
    let pad = "  ".repeat(depth);
    // Named after the link the joint moves (its first body frame), as in the URDF.
    let link = model
        .frames()
        .iter()
        .find(|f| f.parent_joint == Some(joint) && f.kind == spatial::FrameKind::Body);
    writeln!(
        xml,
        "{pad}<body name=\"{}\" {}>",
        link.map_or(&j.name, |f| &f.name),
        pose(&j.placement)
    )
    .unwrap();
    let inner = format!("{pad}  ");
    match j.kind {
        JointKind::FreeFlyer => writeln!(xml, "{inner}<freejoint name=\"{}\"/>", j.name).unwrap(),
        JointKind::Revolute { axis } | JointKind::RevoluteUnbounded { axis } => writeln!(
            xml,
            "{inner}<joint name=\"{}\" type=\"hinge\" axis=\"{} {} {}\"/>",
            j.name, axis.x, axis.y, axis.z
        )
        .unwrap(),
        JointKind::Prismatic { axis } => writeln!(
            xml,
            "{inner}<joint name=\"{}\" type=\"slide\" axis=\"{} {} {}\"/>",
            j.name, axis.x, axis.y, axis.z
        )
        .unwrap(),
    }
    let (c, i) = (j.inertia.com(), j.inertia.rotational_at_com());
    writeln!(
        xml,
        "{inner}<inertial pos=\"{} {} {}\" mass=\"{}\" fullinertia=\"{} {} {} {} {} {}\"/>",
        c.x,
        c.y,
        c.z,
        j.inertia.mass(),
        i[(0, 0)],
        i[(1, 1)],
        i[(2, 2)],
        i[(0, 1)],
        i[(0, 2)],
        i[(1, 2)]
    )
    .unwrap();
    geoms.write(xml, Some(joint), depth + 1);
    for child in
        model.joints().iter().enumerate().filter(|(_, c)| c.parent == Some(joint)).map(|(k, _)| k)
    {
        write_body(xml, geoms, child, depth + 1);
    }
    writeln!(xml, "{pad}</body>").unwrap();
}

/// The load: a free box with its inertia, colliding with everything.
fn write_load(xml: &mut String, load: &LoadBox, mu: f64) {
    let (s, p, m) = (load.size, load.position, load.mass);
    // The plant's own inertia of the box, so that both sides round it alike.
    let inertia = crate::payload::box_inertia(m, &s);
    writeln!(xml, "    <body name=\"load\" pos=\"{} {} {}\">", p.x, p.y, p.z).unwrap();
    writeln!(xml, "      <freejoint name=\"load_joint\"/>").unwrap();
    writeln!(
        xml,
        "      <inertial pos=\"0 0 0\" mass=\"{m}\" diaginertia=\"{} {} {}\"/>",
        inertia[(0, 0)],
        inertia[(1, 1)],
        inertia[(2, 2)]
    )
    .unwrap();
    writeln!(
        xml,
        "      <geom name=\"load\" type=\"box\" size=\"{} {} {}\" contype=\"1\" conaffinity=\"1\" friction=\"{}\"/>",
        s.x / 2.0,
        s.y / 2.0,
        s.z / 2.0,
        friction(mu)
    )
    .unwrap();
    writeln!(xml, "    </body>").unwrap();
}

/// A motor per joint but the free-flyers, limited to the joint's effort.
fn write_actuators(xml: &mut String, model: &Model) {
    writeln!(xml, "  <actuator>").unwrap();
    for j in model.joints().iter().filter(|j| j.kind != JointKind::FreeFlyer) {
        let limit = j.limits.effort;
        let range = if limit.is_finite() {
            format!(" forcerange=\"{} {limit}\"", -limit)
        } else {
            String::new()
        };
        writeln!(xml, "    <motor name=\"{}\" joint=\"{}\" gear=\"1\"{range}/>", j.name, j.name)
            .unwrap();
    }
    writeln!(xml, "  </actuator>").unwrap();
}

/// The initial configuration `q`, and the load at rest where it is placed.
fn write_keyframe(
    xml: &mut String,
    model: &Model,
    q: &[f64],
    load: Option<&LoadBox>,
) -> Result<()> {
    let mut qpos = qpos_from_q(model, q)?;
    if let Some(l) = load {
        qpos.extend_from_slice(&[l.position.x, l.position.y, l.position.z, 1.0, 0.0, 0.0, 0.0]);
    }
    let list = |x: &[f64]| x.iter().map(|v| v.to_string()).collect::<Vec<_>>().join(" ");
    writeln!(
        xml,
        "  <keyframe>\n    <key name=\"initial\" qpos=\"{}\"/>\n  </keyframe>",
        list(&qpos)
    )
    .unwrap();
    Ok(())
}

/// `friction="sliding torsional rolling"` with MuJoCo's default torsional and rolling terms.
fn friction(mu: f64) -> String {
    format!("{mu} 0.005 0.0001")
}

/// `pos` and `quat` (w x y z) attributes of a placement.
fn pose(x: &SE3) -> String {
    let (t, r) = (x.translation, x.quaternion());
    format!("pos=\"{} {} {}\" quat=\"{} {} {} {}\"", t.x, t.y, t.z, r.w, r.i, r.j, r.k)
}

/// MuJoCo's `qpos` of Pinocchio's `q`: the free-flyer quaternion with w first, continuous
/// joints as an angle.
pub fn qpos_from_q(model: &Model, q: &[f64]) -> Result<Vec<f64>> {
    check_length("q", model.nq(), q.len())?;
    let mut out = Vec::with_capacity(q.len());
    for j in model.joints() {
        let qj = &q[j.idx_q..j.idx_q + j.nq()];
        match j.kind {
            JointKind::FreeFlyer => {
                out.extend_from_slice(&[qj[0], qj[1], qj[2], qj[6], qj[3], qj[4], qj[5]])
            }
            JointKind::RevoluteUnbounded { .. } => out.push(qj[1].atan2(qj[0])),
            _ => out.push(qj[0]),
        }
    }
    Ok(out)
}

/// Pinocchio's `q` of MuJoCo's `qpos`.
pub fn q_from_qpos(model: &Model, qpos: &[f64]) -> Result<Vec<f64>> {
    let continuous = model
        .joints()
        .iter()
        .filter(|j| matches!(j.kind, JointKind::RevoluteUnbounded { .. }))
        .count();
    check_length("qpos", model.nq() - continuous, qpos.len())?;
    let mut out = Vec::with_capacity(model.nq());
    let mut k = 0;
    for j in model.joints() {
        match j.kind {
            JointKind::FreeFlyer => {
                let p = &qpos[k..k + 7];
                out.extend_from_slice(&[p[0], p[1], p[2], p[4], p[5], p[6], p[3]]);
                k += 7;
            }
            JointKind::RevoluteUnbounded { .. } => {
                out.extend_from_slice(&[qpos[k].cos(), qpos[k].sin()]);
                k += 1;
            }
            _ => {
                out.push(qpos[k]);
                k += 1;
            }
        }
    }
    Ok(out)
}

/// MuJoCo's `qvel` of Pinocchio's `v` at `q`: the free-flyer's linear velocity in the world.
pub fn qvel_from_v(model: &Model, q: &[f64], v: &[f64]) -> Result<Vec<f64>> {
    map_free_velocity(model, q, v, |r, lin| r * lin)
}

/// Pinocchio's `v` of MuJoCo's `qvel` at `q` (Pinocchio's layout).
pub fn v_from_qvel(model: &Model, q: &[f64], qvel: &[f64]) -> Result<Vec<f64>> {
    map_free_velocity(model, q, qvel, |r, lin| r.inverse() * lin)
}

/// Velocities agree but for the free-flyers' linear part, which `map` re-expresses.
fn map_free_velocity(
    model: &Model,
    q: &[f64],
    v: &[f64],
    map: impl Fn(UnitQuaternion<f64>, Vector3) -> Vector3,
) -> Result<Vec<f64>> {
    check_length("q", model.nq(), q.len())?;
    check_length("v", model.nv(), v.len())?;
    let mut out = v.to_vec();
    for j in model.joints().iter().filter(|j| j.kind == JointKind::FreeFlyer) {
        let c = &q[j.idx_q + 3..j.idx_q + 7];
        let r = SE3::unit_quaternion_xyzw(c);
        let lin = map(r, Vector3::new(v[j.idx_v], v[j.idx_v + 1], v[j.idx_v + 2]));
        out[j.idx_v..j.idx_v + 3].copy_from_slice(lin.as_slice());
    }
    Ok(out)
}

/// A state of the wrong length for the model is refused, naming it.
fn check_length(what: &'static str, expected: usize, got: usize) -> Result<()> {
    if expected == got { Ok(()) } else { Err(crate::SimError::Dimension { what, expected, got }) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_layouts_convert_both_ways() {
        let scenario = Scenario::default();
        let model = scenario.model.load().unwrap();
        let mut q = vec![0.0; model.nq()];
        spatial::neutral(&model, &mut q).unwrap();
        q[3..7].copy_from_slice(&[0.1, 0.2, -0.3, (1.0f64 - 0.14).sqrt()]);
        let v: Vec<f64> = (0..model.nv()).map(|k| 0.1 * k as f64 - 0.5).collect();
        let qpos = qpos_from_q(&model, &q).unwrap();
        assert_eq!(qpos[3], q[6]);
        assert_eq!(q_from_qpos(&model, &qpos).unwrap(), q);
        let back = v_from_qvel(&model, &q, &qvel_from_v(&model, &q, &v).unwrap()).unwrap();
        assert!(matches!(
            qpos_from_q(&model, &q[1..]),
            Err(crate::SimError::Dimension { what: "q", .. })
        ));
        assert!(matches!(
            v_from_qvel(&model, &q, &v[1..]),
            Err(crate::SimError::Dimension { what: "v", .. })
        ));
        assert!(back.iter().zip(&v).all(|(a, b)| (a - b).abs() < 1e-14));
    }
}
