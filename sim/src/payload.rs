//! The payload: a free rigid box that is dropped onto the torso's top face, bounces, slides and
//! settles there, and is lifted off at a scripted time.
//!
//! Its dynamics are Newton-Euler of a free body: it is a one-body `spatial` model with a
//! free-flyer, stepped by the same semi-implicit Euler as the robot. It touches the torso
//! through points sampled on its bottom and top faces (a grid, corners included) pressing on
//! the plane of the torso's top face inside that face's rectangle, with the same compliant law
//! as the ground; the reaction is applied to the torso at the same point. A light box gets the
//! law's gains lowered to what the sub-step takes for its mass (`ContactLaw::for_body`). Its eight corners
//! touch the ground, so a load that slides off lies on the ground. The torso's side faces are
//! not modelled: a point that enters the torso box from the side, deeper than half the
//! torso's height, is ignored rather than popped up through the top.

use nalgebra::UnitQuaternion;
use spatial::{
    Geometry, GeometryRole, Inertia, JointKind, JointLimits, Matrix3, Model, ModelBuilder, SE3,
    Shape, Vector3,
};

use crate::contact::{
    ContactLaw, ContactPoint, ContactReport, GroundContacts, PointKind, Rates, Touch, too_deep,
};
use crate::error::{Result, SimError};
use crate::integrator::Articulation;
use crate::scenario::{ContactSpec, LoadDrop};
use crate::terrain::Terrain;

/// The torso's top face: a rectangle on its body, with its outward normal along the face
/// frame's z.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct TopFace {
    /// The joint whose body is the torso.
    pub joint: usize,
    /// The face frame (origin at the face's centre) in the joint's frame.
    pub placement: SE3,
    /// Half side lengths along the face frame's x and y (m).
    pub half: [f64; 2],
    /// How deep the torso extends below the face: the deepest penetration it can push back.
    pub max_depth: f64,
}

impl TopFace {
    /// A described robot's top face ([`models::TopFace`], in the base frame) on the
    /// free-flyer's body, if it has one.
    pub fn described(model: &Model, face: &models::TopFace) -> Option<TopFace> {
        let base = model.joints().iter().position(|j| j.kind == JointKind::FreeFlyer)?;
        Some(TopFace {
            joint: base,
            placement: SE3::from_translation(Vector3::from(face.center)),
            half: [face.size[0] / 2.0, face.size[1] / 2.0],
            max_depth: face.depth,
        })
    }

    /// A bare URDF's: the +z face of the first collision box on the free-flyer's body, if any.
    pub fn of(model: &Model) -> Option<TopFace> {
        let base = model.joints().iter().position(|j| j.kind == JointKind::FreeFlyer)?;
        model.geometries().iter().find_map(|g| {
            let frame = &model.frames()[g.frame];
            match (&g.shape, g.role, frame.parent_joint) {
                (Shape::Box { size }, GeometryRole::Collision, Some(j)) if j == base => {
                    Some(TopFace {
                        joint: j,
                        placement: frame.placement
                            * g.placement
                            * SE3::from_translation(Vector3::new(0.0, 0.0, size.z / 2.0)),
                        half: [size.x / 2.0, size.y / 2.0],
                        max_depth: size.z / 2.0,
                    })
                }
                _ => None,
            }
        })
    }

    /// The face frame in the world, from the robot's current kinematics.
    fn in_world(&self, robot: &Articulation) -> SE3 {
        robot.placement(self.joint) * &self.placement
    }
}

/// The fastest a face point of the load is taken to approach the torso's top face (m/s): one
/// sub-step at this speed is the deepest it can be when it first touches (5 mm at the default
/// 0.5 ms). A point found deeper with no contact before came in through a side of the torso,
/// as when the box has tipped over an edge of the face and swings back; pressing it out at
/// once would launch the box (the soak's finding: 60 kg thrown off at 20 rad/s by a few points
/// found 2 to 4 cm deep).
const FIRST_TOUCH_SPEED: f64 = 10.0;

/// The load, from its drop to its removal.
#[derive(Clone, Debug)]
pub(crate) struct Payload {
    body: Articulation,
    size: Vector3,
    /// Points on the bottom and top faces, in the box frame.
    face_points: Vec<Vector3>,
    /// Stick anchors of the face points on the torso, in the face frame.
    anchors: Vec<Option<Vector3>>,
    ground: GroundContacts,
    /// The contact law of the face points on the torso (the scenario's, made stable for this
    /// box's mass: [`ContactLaw::for_body`]).
    on_torso: ContactLaw,
    /// The deepest a face point can first touch the torso at (m): [`FIRST_TOUCH_SPEED`] times
    /// the sub-step.
    first_touch_depth: f64,
    /// When the lift ends, once the removal has started.
    lift_until: Option<f64>,
    /// The load's force on the torso, averaged over the control period (N, world).
    force_on_torso: Vector3,
    touching: bool,
    /// The largest force of a face point on the torso in the last sub-step, squared (N^2), and
    /// its depth (m).
    peak_on_torso: (f64, f64),
}

impl Payload {
    /// A load above the torso's top face, as `drop` says, at the robot's current kinematics,
    /// to be stepped at `dt`.
    pub fn drop_onto(
        drop: &LoadDrop,
        face: &TopFace,
        robot: &Articulation,
        contact: &ContactSpec,
        dt: f64,
        gravity: Vector3,
    ) -> Result<Payload> {
        let top = face.in_world(robot);
        let heading = top.rotation * Vector3::x();
        let yaw = heading.y.atan2(heading.x) + drop.yaw;
        let level = UnitQuaternion::from_euler_angles(0.0, 0.0, yaw);
        let along = level * Vector3::new(drop.offset[0], drop.offset[1], 0.0);
        let size = Vector3::from(drop.size);
        let center = top.translation + along + Vector3::z() * (drop.drop_height + size.z / 2.0);
        let velocity =
            drop.velocity.map_or_else(|| robot.point_velocity(face.joint, &center), Vector3::from);
        let mut q = center.as_slice().to_vec();
        q.extend_from_slice(&[level.i, level.j, level.k, level.w]);
        let inertia = box_inertia(drop.mass, &size);
        let mut body =
            Articulation::new(box_model(drop.mass, &size, &inertia, gravity)?, q, "load v")?;
        let in_body = level.inverse() * velocity;
        body.v[..3].copy_from_slice(in_body.as_slice());
        let grid = contact.load_grid;
        let face_points = face_grid(&size, grid);
        // One face's points stick at once on the torso; on the ground, at most all corners.
        let face_rate = stick_rate(&face_points[..grid * grid], drop.mass, &inertia);
        let corner_rate = stick_rate(&box_corners(&size).collect::<Vec<_>>(), drop.mass, &inertia);
        Ok(Payload {
            body,
            size,
            anchors: vec![None; face_points.len()],
            face_points,
            ground: GroundContacts::new(
                corner_points("load", 0, &SE3::identity(), &size).collect(),
                vec![ContactLaw::for_body(contact.ground, Rates::uniform(corner_rate), dt); 8],
            ),
            on_torso: ContactLaw::for_body(contact.load, Rates::uniform(face_rate), dt),
            first_touch_depth: FIRST_TOUCH_SPEED * dt,
            lift_until: None,
            force_on_torso: Vector3::zeros(),
            touching: false,
            peak_on_torso: (0.0, 0.0),
        })
    }

    /// Starts the lift: from now on the load moves straight up at `speed`, whatever pushes it.
    pub fn lift(&mut self, speed: f64, until: f64) {
        let up = self.pose().rotation.transpose() * Vector3::new(0.0, 0.0, speed);
        self.body.v.fill(0.0);
        self.body.v[..3].copy_from_slice(up.as_slice());
        self.lift_until = Some(until);
    }

    /// Whether the lift is over and the load should be removed.
    pub fn is_gone(&self, time: f64) -> bool {
        self.lift_until.is_some_and(|until| time >= until)
    }

    /// Starts a control period: the averaged force restarts from zero.
    pub fn begin_period(&mut self) {
        self.force_on_torso = Vector3::zeros();
        self.ground.begin_period();
    }

    /// Computes the load's kinematics and its contacts with the torso and the ground, and
    /// applies the forces to both bodies. `weight` scales forces into the period's average.
    pub fn apply_contacts(
        &mut self,
        robot: &mut Articulation,
        face: &TopFace,
        terrain: &Terrain,
        weight: f64,
        time: f64,
    ) -> Result<()> {
        self.body.forward_kinematics()?;
        self.ground.apply(&mut self.body, terrain, weight, time)?;
        self.press_on_torso(robot, face, weight, time)
    }

    /// The face points against the plane of the torso's top face, inside its rectangle.
    fn press_on_torso(
        &mut self,
        robot: &mut Articulation,
        face: &TopFace,
        weight: f64,
        time: f64,
    ) -> Result<()> {
        let top = face.in_world(robot);
        let normal = top.rotation * Vector3::z();
        let box_pose = *self.body.placement(0);
        self.touching = false;
        self.peak_on_torso = (0.0, 0.0);
        for (local, anchor) in self.face_points.iter().zip(&mut self.anchors) {
            let p = box_pose.act_point(local);
            let on_face = top.act_inv_point(&p);
            let depth = -on_face.z;
            let over = on_face.x.abs() <= face.half[0] && on_face.y.abs() <= face.half[1];
            // A point that first touches deeper than a sub-step can take it came in through a
            // side (ignored): the box tipped over an edge of the face and swung back. Unless it
            // was pressing already: then a point deeper than the face can push back was pushed
            // through (a divergence).
            if !over || depth <= 0.0 || (depth > self.first_touch_depth && anchor.is_none()) {
                *anchor = None;
                continue;
            }
            if depth > face.max_depth {
                return Err(too_deep("load on torso", depth, face.max_depth, time));
            }
            let velocity = self.body.point_velocity(0, &p) - robot.point_velocity(face.joint, &p);
            let mut in_world = anchor.map(|a| top.act_point(&a));
            let (force, _) =
                self.on_torso.force(&Touch { depth, normal, point: p, velocity }, &mut in_world);
            *anchor = in_world.map(|a| top.act_inv_point(&a));
            self.body.apply_force(0, &p, &force);
            robot.apply_force(face.joint, &p, &-force);
            self.force_on_torso -= force * weight;
            self.touching = true;
            if force.norm_squared() > self.peak_on_torso.0 {
                self.peak_on_torso = (force.norm_squared(), depth);
            }
        }
        Ok(())
    }

    /// One step: dynamics while it is free, carried up while it is lifted.
    pub fn advance(&mut self, dt: f64, time: f64) -> Result<()> {
        if self.lift_until.is_some() { self.body.carry(dt) } else { self.body.advance(dt, time) }
    }

    /// The kinetic energy (J), from the current kinematics.
    pub fn kinetic_energy(&self) -> f64 {
        self.body.kinetic_energy()
    }

    /// The load's mass (kg).
    pub fn mass(&self) -> f64 {
        self.body.model().total_mass()
    }

    /// The box's pose now (from its configuration: the kinematics lag by a sub-step).
    fn pose(&self) -> SE3 {
        let q = &self.body.q;
        let rotation = SE3::unit_quaternion_xyzw(&q[3..7]);
        SE3::from_quaternion(Vector3::new(q[0], q[1], q[2]), &rotation)
    }

    /// What the plant reports about the load.
    pub fn state(&self) -> LoadState {
        let x = self.pose();
        LoadState {
            position: x.translation,
            orientation: x.quaternion(),
            size: self.size,
            mass: self.mass(),
            v: self.body.v.clone(),
            force_on_torso: self.force_on_torso,
            on_torso: self.touching,
            lifting: self.lift_until.is_some(),
        }
    }

    /// The load's averaged force on the torso and whether it touches it now.
    pub fn torso_contact(&self) -> (Vector3, bool) {
        (self.force_on_torso, self.touching)
    }

    /// The load's contact that pushed hardest in the last sub-step, on the ground or on the
    /// torso: its name, force (N) and depth (m).
    pub fn strongest(&self) -> Option<(&str, f64, f64)> {
        let (squared, depth) = self.peak_on_torso;
        let torso = (squared > 0.0).then_some(("load on torso", squared.sqrt(), depth));
        [self.ground.strongest(), torso].into_iter().flatten().max_by(|a, b| a.1.total_cmp(&b.1))
    }

    /// The load's ground contacts over the last control period.
    pub fn ground_reports(&self) -> &[ContactReport] {
        self.ground.reports()
    }
}

/// A snapshot of the load.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadState {
    /// Centre of the box in the world (m).
    pub position: Vector3,
    /// Orientation, box to world.
    pub orientation: UnitQuaternion<f64>,
    /// Side lengths (m).
    pub size: Vector3,
    /// Mass (kg).
    pub mass: f64,
    /// Its twist in the box frame, linear first.
    pub v: Vec<f64>,
    /// Its force on the torso, averaged over the last control period (N, world).
    pub force_on_torso: Vector3,
    /// Whether it touches the torso's top face (`load_on`).
    pub on_torso: bool,
    /// Whether it is being lifted off.
    pub lifting: bool,
}

/// The rotational inertia of a homogeneous box about its centre, in its own frame.
pub(crate) fn box_inertia(mass: f64, size: &Vector3) -> Matrix3 {
    let (a, b, c) = (size.x * size.x, size.y * size.y, size.z * size.z);
    Matrix3::from_diagonal(&Vector3::new(b + c, a + c, a + b)) * (mass / 12.0)
}

/// The largest eigenvalue of `M^-1 sum_p J_p^T J_p` (1/kg) for a box of `mass` and central
/// `inertia` (diagonal, its own frame) with stick points at `points` (box frame):
/// `J_p = [I, -[r_p]x]` maps the twist at the centre to the point's velocity. See
/// [`ContactLaw::for_body`].
fn stick_rate(points: &[Vector3], mass: f64, inertia: &Matrix3) -> f64 {
    let mut g = nalgebra::Matrix6::<f64>::zeros();
    for r in points {
        let mut j = nalgebra::Matrix3x6::<f64>::zeros();
        j.fixed_view_mut::<3, 3>(0, 0).copy_from(&Matrix3::identity());
        j.fixed_view_mut::<3, 3>(0, 3).copy_from(&-r.cross_matrix());
        g += j.transpose() * j;
    }
    // M^-1/2 G M^-1/2 is symmetric with the eigenvalues of M^-1 G (M is diagonal).
    let root =
        nalgebra::Vector6::new(mass, mass, mass, inertia[(0, 0)], inertia[(1, 1)], inertia[(2, 2)])
            .map(|m| 1.0 / m.sqrt());
    let scaled = nalgebra::Matrix6::from_fn(|i, k| root[i] * g[(i, k)] * root[k]);
    scaled.symmetric_eigenvalues().max()
}

/// A homogeneous box on a free-flyer: its one body's frame is the box's centre.
fn box_model(mass: f64, size: &Vector3, inertia: &Matrix3, gravity: Vector3) -> Result<Model> {
    let mut builder = ModelBuilder::new("load");
    let root = builder.add_joint(
        None,
        "load_joint",
        JointKind::FreeFlyer,
        SE3::identity(),
        JointLimits::default(),
    )?;
    let frame = builder.add_body(
        Some(root),
        "load",
        SE3::identity(),
        Inertia::new(mass, Vector3::zeros(), *inertia),
    )?;
    let shape = Shape::Box { size: *size };
    builder.add_geometry(Geometry {
        link: "load".into(),
        frame,
        placement: SE3::identity(),
        shape,
        role: GeometryRole::Collision,
    })?;
    builder.gravity(gravity);
    builder.build().map_err(SimError::from)
}

/// The ground contact points of a box of `size` on `link` (joint `joint`), placed at `pose` in
/// the joint's frame: its eight corners, each as deep as half the box's smallest side.
pub(crate) fn corner_points<'a>(
    link: &'a str,
    joint: usize,
    pose: &'a SE3,
    size: &'a Vector3,
) -> impl Iterator<Item = ContactPoint> + 'a {
    box_corners(size).enumerate().map(move |(k, corner)| ContactPoint {
        name: format!("{link} corner {k}"),
        kind: PointKind::BoxCorner,
        leg: None,
        joint,
        local: pose.act_point(&corner),
        radius: 0.0,
        max_depth: size.min() / 2.0,
    })
}

/// The corners of a box of `size` centred at the origin.
fn box_corners(size: &Vector3) -> impl Iterator<Item = Vector3> + '_ {
    (0..8).map(move |k| {
        let sign = |bit: usize| if k & bit == 0 { -0.5 } else { 0.5 };
        Vector3::new(sign(1) * size.x, sign(2) * size.y, sign(4) * size.z)
    })
}

/// An `n` x `n` grid on the bottom and on the top face, corners included.
fn face_grid(size: &Vector3, n: usize) -> Vec<Vector3> {
    let at = |k: usize, side: f64| side * (k as f64 / (n - 1) as f64 - 0.5);
    let mut points = Vec::with_capacity(2 * n * n);
    for z in [-0.5 * size.z, 0.5 * size.z] {
        for i in 0..n {
            for j in 0..n {
                points.push(Vector3::new(at(i, size.x), at(j, size.y), z));
            }
        }
    }
    points
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_stick_rate_is_the_inverse_effective_mass_at_the_points() {
        let size = Vector3::new(0.6, 0.3, 0.2);
        let (mass, inertia) = (10.0, box_inertia(10.0, &size));
        // One point at the centre moves the whole mass; n of them, n times as fast.
        assert!((stick_rate(&[Vector3::zeros()], mass, &inertia) - 1.0 / mass).abs() < 1e-12);
        assert!((stick_rate(&[Vector3::zeros(); 4], mass, &inertia) - 4.0 / mass).abs() < 1e-12);
        // A point at (d, 0, 0): pushed along y it also turns the box about z, along z about y,
        // so its inverse effective mass is 1/m + d^2 / min(I_yy, I_zz).
        let d = 0.3;
        let expected = 1.0 / mass + d * d / inertia[(1, 1)].min(inertia[(2, 2)]);
        assert!(
            (stick_rate(&[Vector3::new(d, 0.0, 0.0)], mass, &inertia) - expected).abs() < 1e-12
        );
        // It scales with 1/m at a fixed shape.
        let grid = face_grid(&size, 3);
        let light = stick_rate(&grid[..9], 1.0, &box_inertia(1.0, &size));
        let heavy = stick_rate(&grid[..9], 60.0, &box_inertia(60.0, &size));
        assert!((light / heavy - 60.0).abs() < 1e-9, "{light} / {heavy}");
        // The figure the contact law's documentation quotes for this box: 25.3 / m.
        assert!((light - 25.344).abs() < 1e-3, "{light}");
    }
}
