//! One run: a robot in the loop ([`closed_loop::Rig`]), one control period at a time, and the
//! trace of what happened.
//!
//! The controller is given what a state estimator would give (the plant's observation: base
//! pose and twist, joint positions and rates), without foot contact flags (it trusts its gait
//! schedule), and the terrain as the robot estimates it from its footholds. The trace records
//! the plant's true state ([`Sample`]).

use std::time::Instant;

pub use closed_loop::Sample;
use closed_loop::{Asked, Rig, StateSource, Stop};
use controller::Command;
use controller::estimation::EstimationParams;

use crate::replay::{Recorder, Recording};
use crate::spec::RunSpec;

/// How a run ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Ending {
    /// It ran its whole duration.
    Completed,
    /// The robot fell ([`closed_loop::fall()`]): the run stopped there.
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
    /// The controller's parameters it ran with.
    pub params: controller::Params,
    /// One sample per control period, from t = 0.
    pub trace: Vec<Sample>,
    /// How it ended.
    pub ending: Ending,
    /// The robot's mass without load (kg).
    pub vehicle_mass: f64,
    /// The torso's (the base body's) mass (kg).
    pub torso_mass: f64,
    /// Half the distance between the robot's front and rear hips (m).
    pub hip_half_base: f64,
    /// Wall time of the loop (s).
    pub wall_s: f64,
    /// Wall time of each controller tick (us).
    pub tick_us: Vec<f32>,
    /// The replay's recording, when one was asked for ([`run_recording`]).
    pub recording: Option<Recording>,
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

pub use closed_loop::SetupError;

/// Runs `spec` to its end, a fall or a divergence. `progress` is called with the simulated
/// time every 100 ms of it.
pub fn run(spec: &RunSpec, progress: impl FnMut(f64)) -> Result<RunResult, SetupError> {
    run_recording(spec, false, progress)
}

/// [`run`], recording the replay when `replay` is set ([`RunResult::recording`], at
/// [`crate::replay::RATE`]).
pub fn run_recording(
    spec: &RunSpec,
    replay: bool,
    mut progress: impl FnMut(f64),
) -> Result<RunResult, SetupError> {
    spec.validate().map_err(|e| SetupError(e.to_string()))?;
    let params = spec.params().map_err(|e| SetupError(e.to_string()))?;
    // No contact flags: the controller trusts its gait schedule. (The plant's first
    // observation has every foot out of contact, since the feet start just touching, and a
    // trot started on that observation finds no stance foot to stand on.)
    let mut rig =
        Rig::new(&spec.robot, spec.scenario(), spec.controller, Some(params.clone()), false)?;
    if spec.estimator == StateSource::Estimator {
        rig.use_estimator(EstimationParams::default())?;
    }
    rig.set_terrain_source(spec.terrain_estimate)?;
    let vehicle_mass = rig.robot_mass();
    let torso_mass = rig.plant().model().joints()[0].inertia.mass();
    let hip_half_base = rig.hip_half_base();
    let initial_mass = match spec.controller {
        controller::ControllerKind::CentroidalSmc => params.smc.initial_mass,
        controller::ControllerKind::Vmc => params.vmc.nominal_mass,
    };
    let period = rig.plant().control_period();
    let steps = (spec.duration / period).round() as usize;
    let mut trace = Vec::with_capacity(steps + 1);
    let mut tick_us = Vec::with_capacity(steps);
    let asked = |t: f64, out: Option<&controller::Output>| Asked {
        height: spec.height,
        speed: spec.speed_at(t),
        yaw_rate: spec.yaw_rate_at(t),
        mass_estimate: out.map_or(initial_mass, |o| o.diagnostics.mass_estimate),
        saturated: out.is_some_and(|o| o.diagnostics.saturated),
        com_offset: out.map_or([0.0; 2], |o| o.diagnostics.com_offset),
    };
    trace.push(rig.sample(&asked(0.0, None)));
    let mut recorder = replay.then(|| Recorder::new(&rig));
    if let Some(r) = recorder.as_mut() {
        r.observe(&rig);
    }
    let start = Instant::now();
    let mut ending = Ending::Completed;
    for k in 0..steps {
        let time = rig.plant().time();
        let stopped = |stop: Stop| Ending::Diverged { time, reason: stop.to_string() };
        let state = match rig.state() {
            Ok(state) => state,
            Err(stop) => {
                ending = stopped(stop);
                break;
            }
        };
        let (vx, vy) = spec.speed_at(state.time);
        let command = Command {
            forward_speed: vx,
            lateral_speed: vy,
            yaw_rate: spec.yaw_rate_at(state.time),
            height: spec.height,
            gait: spec.gait_at(state.time),
        };
        let t0 = Instant::now();
        let out = match rig.control(&state, &command) {
            Ok(out) => out,
            Err(stop) => {
                ending = stopped(stop);
                break;
            }
        };
        tick_us.push(t0.elapsed().as_secs_f32() * 1e6);
        let stepped = rig.step(&out.torques);
        if matches!(stepped, Err(Stop::Plant(_))) {
            ending = stopped(stepped.unwrap_err());
            break;
        }
        let t = rig.plant().time();
        trace.push(rig.sample(&asked(t, Some(&out))));
        if let Some(r) = recorder.as_mut() {
            r.observe(&rig);
        }
        if let Err(Stop::Fell { time, reason }) = stepped {
            ending = Ending::Fell { time, reason };
            break;
        }
        if k % 100 == 99 {
            progress(t);
        }
    }
    let wall_s = start.elapsed().as_secs_f64();
    closed_loop::metrics::bridge_bounces(&mut trace, vehicle_mass);
    let recording = recorder.map(|r| r.finish(&rig, &trace));
    Ok(RunResult {
        spec: spec.clone(),
        params,
        trace,
        ending,
        vehicle_mass,
        torso_mass,
        hip_half_base,
        wall_s,
        tick_us,
        recording,
    })
}
