//! One run: the plant and the controller in a loop, one control period at a time, and the
//! trace of what happened.
//!
//! The controller is given what a state estimator would give (the plant's observation: base
//! pose and twist, joint positions and rates, foot contact flags) and the terrain as the robot
//! would estimate it from its footholds: the plane through the ground below its front and rear
//! hips along its heading. The trace records the plant's true state.

use std::time::Instant;

use controller::{Command, Controller, ControllerKind, RobotState, Terrain};
use nalgebra::{Rotation3, UnitQuaternion, Vector3};
use sim::{Plant, PointKind};

use crate::spec::RunSpec;

/// A tilt past this is a fall (degrees).
pub const FALL_TILT_DEG: f64 = 60.0;

/// One row of the trace: the true state after a control period.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    /// Time (s).
    pub t: f64,
    /// Torso centre in the world (m).
    pub x: f64,
    /// (m)
    pub y: f64,
    /// Torso centre's height above the terrain beneath it, along the terrain's normal there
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
    /// Forward speed of the torso centre in its heading frame (m/s).
    pub vx: f64,
    /// Forward speed commanded (m/s).
    pub vx_des: f64,
    /// Lateral speed in the heading frame (m/s, positive to the left).
    pub vy: f64,
    /// Lateral speed commanded (m/s).
    pub vy_des: f64,
    /// The controller's mass (kg): the sliding-mode estimate (CD+SMC), the fixed nominal mass
    /// (VMC).
    pub mass_est: f64,
    /// The whole vehicle plus the load resting on it (kg).
    pub mass_true: f64,
    /// Whether the load touches the torso (the plant's contact flag, this instant).
    pub load_on: bool,
    /// The mass of the load while there is one, on the torso or not (kg).
    pub load_mass: f64,
    /// Whether the load rests on the vehicle: it touches the torso, or it is in a bounce of
    /// less than [`BOUNCE`] between two touches. `mass_true` counts the load when this holds.
    pub resting: bool,
    /// The load's force on the torso in the heading frame: forward, lateral, normal (N).
    pub load_f: [f64; 3],
    /// Whether a torque was clamped to its effort limit.
    pub saturated: bool,
    /// The slope under the torso (rad).
    pub slope: f64,
}

/// How a run ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Ending {
    /// It ran its whole duration.
    Completed,
    /// The torso touched the ground or tipped past [`FALL_TILT_DEG`]: the run stopped there.
    Fell {
        /// When (s).
        time: f64,
        /// What happened.
        reason: String,
    },
    /// The plant or the controller failed (a divergence): the run stopped there.
    Diverged {
        /// When (s).
        time: f64,
        /// The error.
        reason: String,
    },
}

/// A finished run: its spec, the trace and the timings.
#[derive(Clone, Debug)]
pub struct RunResult {
    /// What was run.
    pub spec: RunSpec,
    /// One sample per control period, from t = 0.
    pub trace: Vec<Sample>,
    /// How it ended.
    pub ending: Ending,
    /// The vehicle's mass without load (kg).
    pub vehicle_mass: f64,
    /// The torso's mass (kg).
    pub torso_mass: f64,
    /// Wall time of the loop (s).
    pub wall_s: f64,
    /// Wall time of each controller tick (us).
    pub tick_us: Vec<f32>,
}

impl RunResult {
    /// Simulated time over wall time.
    pub fn realtime_factor(&self) -> f64 {
        self.trace.last().map_or(0.0, |s| s.t) / self.wall_s.max(1e-9)
    }

    /// Median controller tick (us).
    pub fn tick_median_us(&self) -> f64 {
        let mut t = self.tick_us.clone();
        if t.is_empty() {
            return 0.0;
        }
        t.sort_by(f32::total_cmp);
        f64::from(t[t.len() / 2])
    }
}

/// An error before the run could start (the plant or controller refused the set-up).
#[derive(Debug)]
pub struct SetupError(pub String);

impl std::fmt::Display for SetupError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SetupError {}

/// The terrain as the robot estimates it: the plane through the ground below its front and
/// rear hips along its heading, at the torso's height.
fn believed_terrain(terrain: &sim::Terrain, x: f64, y: f64, yaw: f64) -> Terrain {
    let (height, slope) = terrain.plane_between(x, y, yaw, sim::VEHICLE_HIP_HALF_BASE);
    Terrain { height, slope }
}

/// The slope of the true terrain under `(x, y)` along a heading `yaw` (rad).
fn true_slope(terrain: &sim::Terrain, x: f64, y: f64, yaw: f64) -> f64 {
    // The plane through the ground 0.1 mm either side.
    terrain.plane_between(x, y, yaw, 1e-4).1
}

/// Runs `spec` to its end, a fall or a divergence. `progress` is called with the simulated
/// time every 100 ms of it.
pub fn run(spec: &RunSpec, mut progress: impl FnMut(f64)) -> Result<RunResult, SetupError> {
    spec.validate().map_err(|e| SetupError(e.to_string()))?;
    let scenario = spec.scenario();
    let mut plant = Plant::new(&scenario).map_err(|e| SetupError(format!("the plant: {e}")))?;
    let model = plant.model().clone();
    let vehicle_mass = model.total_mass();
    let torso_mass = model.joints().first().map_or(0.0, |j| j.inertia.mass());
    let mut ctl = Controller::new(model, spec.params(), spec.controller)
        .map_err(|e| SetupError(format!("the controller: {e}")))?;
    let terrain = *plant.terrain();
    let torso_corners: Vec<usize> = plant
        .contact_points()
        .iter()
        .enumerate()
        .filter(|(_, p)| p.kind == PointKind::BoxCorner)
        .map(|(k, _)| k)
        .collect();
    let period = plant.control_period();
    let steps = (spec.duration / period).round() as usize;
    let mut trace = Vec::with_capacity(steps + 1);
    let mut tick_us = Vec::with_capacity(steps);
    let mut mass_est = spec.params().smc.initial_mass;
    if spec.controller == ControllerKind::Vmc {
        mass_est = spec.params().vmc.nominal_mass;
    }
    let sample = |plant: &Plant, t: f64, mass_est: f64, saturated: bool| -> Sample {
        record(plant, &terrain, spec, t, vehicle_mass, mass_est, saturated)
    };
    trace.push(sample(&plant, 0.0, mass_est, false));
    let start = Instant::now();
    let mut ending = Ending::Completed;
    for k in 0..steps {
        let obs = plant.observe();
        let mut state = match RobotState::from_generalized(obs.time, &obs.q, &obs.v) {
            Ok(s) => s,
            Err(e) => {
                ending = Ending::Diverged {
                    time: plant.time(),
                    reason: format!("the observed state: {e}"),
                };
                break;
            }
        };
        // No contact flags: the controller trusts its gait schedule. (The plant's first
        // observation has every foot out of contact, since the feet start just touching, and a
        // trot started on that observation finds no stance foot to stand on.)
        let yaw = yaw_of(&state.base_orientation);
        state.terrain =
            believed_terrain(&terrain, state.base_position.x, state.base_position.y, yaw);
        let (vx, vy) = spec.speed_at(obs.time);
        let command = Command {
            forward_speed: vx,
            lateral_speed: vy,
            yaw_rate: 0.0,
            height: spec.height,
            trot: true,
        };
        let t0 = Instant::now();
        let out = match ctl.tick(&state, &command) {
            Ok(out) => *out,
            Err(e) => {
                ending =
                    Ending::Diverged { time: plant.time(), reason: format!("the controller: {e}") };
                break;
            }
        };
        tick_us.push(t0.elapsed().as_secs_f32() * 1e6);
        if let Err(e) = plant.step(&out.torques) {
            ending = Ending::Diverged { time: plant.time(), reason: format!("the plant: {e}") };
            break;
        }
        let t = plant.time();
        mass_est = out.diagnostics.mass_estimate;
        let s = sample(&plant, t, mass_est, out.diagnostics.saturated);
        trace.push(s);
        if let Some(reason) = fall(&plant, &torso_corners, &s) {
            ending = Ending::Fell { time: t, reason };
            break;
        }
        if k % 100 == 99 {
            progress(t);
        }
    }
    let wall_s = start.elapsed().as_secs_f64();
    bridge_bounces(&mut trace, vehicle_mass);
    Ok(RunResult { spec: spec.clone(), trace, ending, vehicle_mass, torso_mass, wall_s, tick_us })
}

fn yaw_of(q: &UnitQuaternion<f64>) -> f64 {
    let r = q.to_rotation_matrix();
    r[(1, 0)].atan2(r[(0, 0)])
}

/// Whether the torso touched the ground or tipped over.
fn fall(plant: &Plant, corners: &[usize], s: &Sample) -> Option<String> {
    let reports = plant.ground_contacts();
    if let Some(&k) = corners.iter().find(|&&k| reports[k].in_contact) {
        return Some(format!("the torso touched the ground ({})", reports[k].name));
    }
    let tilt = (s.roll.cos() * s.pitch.cos()).clamp(-1.0, 1.0).acos().to_degrees();
    (tilt > FALL_TILT_DEG).then(|| format!("the torso tipped {tilt:.0} degrees"))
}

/// Contact gaps of the load shorter than this are bounces: the load still rests on the
/// vehicle (s).
pub const BOUNCE: f64 = 0.15;

/// Sets `mass_true` to the vehicle's mass plus the load's from each landing to the lift-off,
/// with the load's contact gaps shorter than [`BOUNCE`] bridged (the load hops on the torso at
/// the trot's footfalls; it is resting on the vehicle all the same).
pub fn bridge_bounces(trace: &mut [Sample], vehicle_mass: f64) {
    let mut k = 0;
    while k < trace.len() {
        if trace[k].load_on {
            k += 1;
            continue;
        }
        let gap_start = k;
        while k < trace.len() && !trace[k].load_on {
            k += 1;
        }
        let bounded = gap_start > 0 && k < trace.len();
        if bounded && trace[k].t - trace[gap_start].t < BOUNCE && trace[gap_start - 1].load_on {
            let mass = trace[gap_start - 1].load_mass;
            for s in &mut trace[gap_start..k] {
                s.mass_true = vehicle_mass + mass;
                s.resting = true;
            }
        }
    }
}

/// The trace row of the plant's true state.
fn record(
    plant: &Plant,
    terrain: &sim::Terrain,
    spec: &RunSpec,
    t: f64,
    vehicle_mass: f64,
    mass_est: f64,
    saturated: bool,
) -> Sample {
    let q = plant.q();
    let v = plant.v();
    let orientation =
        UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[6], q[3], q[4], q[5]));
    let (roll, pitch, yaw) = orientation.euler_angles();
    let slope = true_slope(terrain, q[0], q[1], yaw);
    // The heading frame along the terrain: yaw, then pitched up the slope (the yaw-aligned
    // frame on flat ground).
    let axes = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw)
        * Rotation3::from_axis_angle(&Vector3::y_axis(), -slope);
    let world_velocity = orientation * Vector3::new(v[0], v[1], v[2]);
    let local = axes.inverse() * world_velocity;
    let height = (q[2] - terrain.height_at(q[0], q[1])) * slope.cos();
    let load = plant.report();
    let load_mass = plant.load().map_or(0.0, |l| l.mass);
    let load_f = axes.inverse() * load.load_force;
    let (vx_des, vy_des) = spec.speed_at(t);
    Sample {
        t,
        x: q[0],
        y: q[1],
        z: height,
        z_des: spec.height,
        roll,
        pitch,
        yaw,
        vx: local.x,
        vx_des,
        vy: local.y,
        vy_des,
        mass_est,
        mass_true: vehicle_mass + if load.load_on { load_mass } else { 0.0 },
        load_on: load.load_on,
        load_mass,
        resting: load.load_on,
        load_f: [load_f.x, load_f.y, load_f.z],
        saturated,
        slope,
    }
}
