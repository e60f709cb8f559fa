//! The controller in the loop with the plant, for the fault tests (`tests/faults.rs`) and the
//! soak (`tests/soak.rs`, `examples/soak.rs`).
//!
//! Each tick: the plant's sensor gives an observation (noise and delay as its scenario says),
//! it becomes a [`RobotState`] (contact flags included, the terrain height below the observed
//! torso from the plant's terrain, and its slope only when [`ClosedLoop::tell_slope`] is on),
//! the controller gives torques, and the plant steps one control period with them.

#![allow(dead_code)]

pub mod soak;

use controller::{Command, Controller, ControllerKind, Params, RobotState, Terrain};
use sim::{Plant, Scenario};
use spatial::Model;

/// The vehicle has fallen when its torso is this low above the ground (m) ...
pub const FALLEN_HEIGHT: f64 = 0.40;
/// ... or tilted this far from upright (rad).
pub const FALLEN_TILT: f64 = 0.7;

/// Why a closed-loop run stopped.
#[derive(Debug)]
pub enum Stop {
    /// The plant refused a torque or diverged.
    Plant(sim::SimError),
    /// The controller refused its input.
    Controller(controller::Error),
    /// The torso fell below [`FALLEN_HEIGHT`] or tilted past [`FALLEN_TILT`].
    Fell { time: f64, height: f64, tilt: f64 },
}

impl std::fmt::Display for Stop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Stop::Plant(e) => write!(f, "plant: {e}"),
            Stop::Controller(e) => write!(f, "controller: {e}"),
            Stop::Fell { time, height, tilt } => {
                write!(f, "fell at t = {time:.3} s (height {height:.3} m, tilt {tilt:.3} rad)")
            }
        }
    }
}

/// The plant and the controller, and the command the operator gives.
pub struct ClosedLoop {
    pub plant: Plant,
    pub controller: Controller,
    pub command: Command,
    /// Give the controller the terrain's slope below the torso (else it believes it flat).
    pub tell_slope: bool,
}

/// The paper's vehicle on its own.
pub fn vehicle() -> Model {
    spatial::urdf::from_str(sim::VEHICLE_URDF, spatial::urdf::Root::FreeFlyer)
        .expect("the embedded vehicle loads")
}

impl ClosedLoop {
    /// CD+SMC with `Params::default()` on the vehicle of `scenario`.
    pub fn new(scenario: &Scenario) -> Self {
        Self::with_model(vehicle(), scenario)
    }

    /// CD+SMC with `Params::default()` on `model`, given to both the plant and the controller.
    pub fn with_model(model: Model, scenario: &Scenario) -> Self {
        let plant =
            Plant::with_model(model.clone(), scenario).expect("the scenario builds a plant");
        let controller = Controller::new(model, Params::default(), ControllerKind::CentroidalSmc)
            .expect("the controller builds");
        Self { plant, controller, command: Command::default(), tell_slope: false }
    }

    /// The state the controller is given from the plant's current observation.
    pub fn state(&self) -> Result<RobotState, Stop> {
        let obs = self.plant.observe();
        let mut state =
            RobotState::from_generalized(obs.time, &obs.q, &obs.v).map_err(Stop::Controller)?;
        if let Ok(flags) = <[bool; 4]>::try_from(obs.foot_contacts.as_slice()) {
            state.contacts = Some(flags);
        }
        let (x, y) = (obs.q[0], obs.q[1]);
        let slope = if self.tell_slope { self.plant.terrain().slope_at(x) } else { 0.0 };
        state.terrain = Terrain { height: self.plant.terrain().height_at(x, y), slope };
        Ok(state)
    }

    /// One control period.
    pub fn tick(&mut self) -> Result<(), Stop> {
        let state = self.state()?;
        let torques =
            self.controller.tick(&state, &self.command).map_err(Stop::Controller)?.torques;
        self.plant.step(&torques).map_err(Stop::Plant)?;
        let (height, tilt) = (self.height(), self.tilt());
        if height < FALLEN_HEIGHT || tilt > FALLEN_TILT {
            return Err(Stop::Fell { time: self.plant.time(), height, tilt });
        }
        Ok(())
    }

    /// Runs until the plant's clock reaches `until` (s), calling `each` after every tick.
    pub fn run_until(&mut self, until: f64, mut each: impl FnMut(&ClosedLoop)) -> Result<(), Stop> {
        while self.plant.time() < until - 0.5 * self.plant.control_period() {
            self.tick()?;
            each(self);
        }
        Ok(())
    }

    /// The torso's true height above the ground below it (m).
    pub fn height(&self) -> f64 {
        self.plant.base_height().expect("the vehicle has a floating base")
    }

    /// The torso's true tilt from upright: the angle between its z axis and the world's (rad).
    pub fn tilt(&self) -> f64 {
        let q = self.plant.q();
        let r = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
            q[6], q[3], q[4], q[5],
        ));
        (r * nalgebra::Vector3::z()).z.clamp(-1.0, 1.0).acos()
    }

    /// The torso's true velocity in world axes (m/s).
    pub fn world_velocity(&self) -> nalgebra::Vector3<f64> {
        let (q, v) = (self.plant.q(), self.plant.v());
        let r = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
            q[6], q[3], q[4], q[5],
        ));
        r * nalgebra::Vector3::new(v[0], v[1], v[2])
    }

    /// The torso's true heading velocity: forward and lateral speed in the yawed frame (m/s).
    pub fn heading_velocity(&self) -> (f64, f64) {
        let q = self.plant.q();
        let r = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
            q[6], q[3], q[4], q[5],
        ));
        let yaw = r.euler_angles().2;
        let w = self.world_velocity();
        let (s, c) = yaw.sin_cos();
        (c * w.x + s * w.y, -s * w.x + c * w.y)
    }
}

/// A trot command at these speeds and the paper's height.
pub fn trot(forward: f64, lateral: f64) -> Command {
    Command { forward_speed: forward, lateral_speed: lateral, trot: true, ..Command::default() }
}

/// Resident memory of this process (bytes), from /proc/self/statm; `None` where there is none.
pub fn resident_bytes() -> Option<u64> {
    let statm = std::fs::read_to_string("/proc/self/statm").ok()?;
    let pages: u64 = statm.split_whitespace().nth(1)?.parse().ok()?;
    Some(pages * 4096)
}
