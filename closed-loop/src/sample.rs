//! What a run records of the plant's true state each control period, measured one way for
//! every front end: heights along the terrain's normal, speeds in the terrain-heading frame.

use nalgebra::{Rotation3, UnitQuaternion, Vector3};
use sim::Plant;

/// One row of the trace: the true state after a control period.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    /// Time (s).
    pub t: f64,
    /// Torso origin in the world (m).
    pub x: f64,
    /// (m)
    pub y: f64,
    /// Torso origin's height above the terrain beneath it, along the terrain's normal there
    /// (vertical on flat ground) (m).
    pub z: f64,
    /// Desired height (m).
    pub z_des: f64,
    /// Torso attitude, world roll-pitch-yaw (rad, `Rz Ry Rx`).
    pub roll: f64,
    /// (rad)
    pub pitch: f64,
    /// (rad)
    pub yaw: f64,
    /// Forward speed of the torso origin in the terrain-heading frame (m/s).
    pub vx: f64,
    /// Forward speed commanded (m/s).
    pub vx_des: f64,
    /// Lateral speed in the terrain-heading frame (m/s, positive to the left).
    pub vy: f64,
    /// Lateral speed commanded (m/s).
    pub vy_des: f64,
    /// Yaw rate of the torso about the terrain's normal (world z on flat ground) (rad/s,
    /// positive counter-clockwise seen from above).
    pub yaw_rate: f64,
    /// Yaw rate commanded (rad/s).
    pub yaw_rate_des: f64,
    /// The controller's mass (kg): the sliding-mode estimate (CD+SMC), the fixed nominal mass
    /// (VMC).
    pub mass_est: f64,
    /// The whole robot plus the load resting on it (kg).
    pub mass_true: f64,
    /// Whether the load touches the torso (the plant's contact flag, this instant).
    pub load_on: bool,
    /// The mass of the load while there is one, on the torso or not (kg).
    pub load_mass: f64,
    /// Whether the load rests on the robot: it touches the torso, or it is in a bounce of
    /// less than [`crate::metrics::BOUNCE`] between two touches
    /// ([`crate::metrics::bridge_bounces`]). `mass_true` counts the load when this holds.
    pub resting: bool,
    /// The load's force on the torso in the terrain-heading frame: forward, lateral, normal
    /// (N).
    pub load_f: [f64; 3],
    /// Whether a torque was clamped to its effort limit.
    pub saturated: bool,
    /// The slope under the torso (rad).
    pub slope: f64,
    /// The controller's estimate of the offset below (m, torso x and y).
    pub com_offset_est: [f64; 2],
    /// The horizontal offset, in the torso frame, of the centre of mass of the torso and the
    /// load resting on it from the torso's own centre of mass (m; zero without a load on it).
    pub com_offset_true: [f64; 2],
    /// The state the controller was given at the start of the period, measured as the true
    /// one is: the estimator's estimate, or the plant's observation without one.
    pub est: Believed,
}

/// A state as the controller believed it, measured as [`Sample`] measures the true one.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Believed {
    /// Torso origin in the world (m).
    pub x: f64,
    /// (m)
    pub y: f64,
    /// Height above the terrain beneath it, along the terrain's normal (m).
    pub z: f64,
    /// Velocity in the terrain-heading frame: forward, lateral, normal (m/s).
    pub vx: f64,
    /// (m/s)
    pub vy: f64,
    /// (m/s)
    pub vz: f64,
    /// World roll-pitch-yaw (rad).
    pub roll: f64,
    /// (rad)
    pub pitch: f64,
    /// (rad)
    pub yaw: f64,
}

impl Believed {
    /// `state` over `terrain`.
    pub fn of(state: &controller::RobotState, terrain: &sim::Terrain) -> Believed {
        let velocity = &state.base_linear_velocity;
        Believed::at(&state.base_position, &state.base_orientation, velocity, terrain)
    }

    /// The torso at `position` with `orientation` moving at `velocity` (world axes) over
    /// `terrain`.
    fn at(
        position: &Vector3<f64>,
        orientation: &UnitQuaternion<f64>,
        velocity: &Vector3<f64>,
        terrain: &sim::Terrain,
    ) -> Believed {
        let p = position;
        let (roll, pitch, yaw) = orientation.euler_angles();
        let (axes, slope) = heading_axes(terrain, p.x, p.y, yaw);
        let local = axes.inverse() * velocity;
        Believed {
            x: p.x,
            y: p.y,
            z: (p.z - terrain.height_at(p.x, p.y)) * slope.cos(),
            vx: local.x,
            vy: local.y,
            vz: local.z,
            roll,
            pitch,
            yaw,
        }
    }
}

/// What the operator asked for and what the controller reported, for a [`Sample`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Asked {
    /// Desired height (m).
    pub height: f64,
    /// Commanded forward and lateral speeds (m/s).
    pub speed: (f64, f64),
    /// Commanded yaw rate (rad/s).
    pub yaw_rate: f64,
    /// The controller's mass (kg).
    pub mass_estimate: f64,
    /// Whether the controller clamped a torque.
    pub saturated: bool,
    /// The controller's estimate of the load's offset (m, torso x and y).
    pub com_offset: [f64; 2],
}

impl Asked {
    /// What `command` asked for and what the controller's `output` reported.
    pub fn of(command: &controller::Command, output: &controller::Output) -> Asked {
        Asked {
            height: command.height,
            speed: (command.forward_speed, command.lateral_speed),
            yaw_rate: command.yaw_rate,
            mass_estimate: output.diagnostics.mass_estimate,
            saturated: output.diagnostics.saturated,
            com_offset: output.diagnostics.com_offset,
        }
    }
}

/// The terrain-heading frame at the torso: yawed with it, then pitched up the slope beneath
/// it (the yaw-aligned frame on flat ground). Speeds of every front end are measured in it.
pub fn heading_frame(terrain: &sim::Terrain, q: &[f64]) -> (Rotation3<f64>, f64) {
    let (_, _, yaw) = orientation(q).euler_angles();
    heading_axes(terrain, q[0], q[1], yaw)
}

/// The terrain-heading frame at `(x, y)` with heading `yaw`, and the slope there.
fn heading_axes(terrain: &sim::Terrain, x: f64, y: f64, yaw: f64) -> (Rotation3<f64>, f64) {
    let slope = terrain.slope_along(x, y, yaw);
    let axes = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw)
        * Rotation3::from_axis_angle(&Vector3::y_axis(), -slope);
    (axes, slope)
}

/// The torso's velocity in the terrain-heading frame (m/s): forward, lateral, normal.
pub fn heading_velocity(plant: &Plant) -> Vector3<f64> {
    let (q, v) = (plant.q(), plant.v());
    let (axes, _) = heading_frame(plant.terrain(), q);
    axes.inverse() * (orientation(q) * Vector3::new(v[0], v[1], v[2]))
}

/// The horizontal offset (torso frame) of the centre of mass of the torso and the load resting
/// on it from the torso's own; zero without a load on it.
fn carried_offset(plant: &Plant, rotation: &UnitQuaternion<f64>) -> [f64; 2] {
    let Some(load) = plant.load().filter(|l| l.on_torso) else { return [0.0; 2] };
    let torso = &plant.model().joints()[0].inertia;
    let q = plant.q();
    let on_torso = rotation.inverse() * (load.position - Vector3::new(q[0], q[1], q[2]));
    let offset = (on_torso - torso.com()) * (load.mass / (load.mass + torso.mass()));
    [offset.x, offset.y]
}

/// The torso's orientation in Pinocchio's `q`.
pub fn orientation(q: &[f64]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[6], q[3], q[4], q[5]))
}

impl Sample {
    /// The plant's true state now, at time `t`, for a robot of `robot_mass` kg, and the state
    /// the controller was `given` (the true one when there is none yet).
    pub fn record(
        plant: &Plant,
        t: f64,
        robot_mass: f64,
        asked: &Asked,
        given: Option<&controller::RobotState>,
    ) -> Sample {
        let (q, v) = (plant.q(), plant.v());
        let terrain = plant.terrain();
        let rotation = orientation(q);
        let velocity = rotation * Vector3::new(v[0], v[1], v[2]);
        let angular_velocity = rotation * Vector3::new(v[3], v[4], v[5]);
        let truth = Believed::at(&Vector3::new(q[0], q[1], q[2]), &rotation, &velocity, terrain);
        let (axes, slope) = heading_frame(terrain, q);
        let report = plant.report();
        let load_mass = plant.load_mass().unwrap_or(0.0);
        let load_f = axes.inverse() * report.load_force;
        Sample {
            t,
            x: truth.x,
            y: truth.y,
            z: truth.z,
            z_des: asked.height,
            roll: truth.roll,
            pitch: truth.pitch,
            yaw: truth.yaw,
            vx: truth.vx,
            vx_des: asked.speed.0,
            vy: truth.vy,
            vy_des: asked.speed.1,
            yaw_rate: (axes.inverse() * angular_velocity).z,
            yaw_rate_des: asked.yaw_rate,
            mass_est: asked.mass_estimate,
            mass_true: robot_mass + if report.load_on { load_mass } else { 0.0 },
            load_on: report.load_on,
            load_mass,
            resting: report.load_on,
            load_f: [load_f.x, load_f.y, load_f.z],
            saturated: asked.saturated,
            slope,
            com_offset_est: asked.com_offset,
            com_offset_true: carried_offset(plant, &rotation),
            est: given.map_or(truth, |state| Believed::of(state, terrain)),
        }
    }
}
