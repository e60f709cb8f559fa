//! A robot in the loop: the plant's observation becomes the controller's state, the
//! controller's torques drive the plant, and the one fall rule watches the result.

use controller::{Command, Controller, ControllerKind, Output, Params, RobotState, Terrain};
use models::Description;
use sim::spatial::Model;
use sim::{Plant, Scenario};

use crate::fall::fall;
use crate::sample::{Asked, Sample, orientation};

/// Why a run stopped.
#[derive(Debug)]
pub enum Stop {
    /// The observation is not a state the controller takes (non-finite, say).
    Observation(controller::Error),
    /// The controller refused its input.
    Controller(controller::Error),
    /// The plant refused a torque or diverged.
    Plant(sim::SimError),
    /// The robot fell ([`crate::fall()`]).
    Fell {
        /// When (s).
        time: f64,
        /// What happened.
        reason: String,
    },
}

impl Stop {
    /// Whether it is a fall (not a fault of the plant or the controller).
    pub fn is_fall(&self) -> bool {
        matches!(self, Stop::Fell { .. })
    }
}

impl std::fmt::Display for Stop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Stop::Observation(e) => write!(f, "the observed state: {e}"),
            Stop::Controller(e) => write!(f, "the controller: {e}"),
            Stop::Plant(e) => write!(f, "the plant: {e}"),
            Stop::Fell { time, reason } => write!(f, "fell at t = {time:.3} s: {reason}"),
        }
    }
}

impl std::error::Error for Stop {}

/// A set-up the plant or the controller refused, with which and why.
#[derive(Debug)]
pub struct SetupError(pub String);

impl std::fmt::Display for SetupError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SetupError {}

/// The plant and the controller of one robot, and what the loop between them needs.
pub struct Rig {
    robot: Description,
    plant: Plant,
    controller: Controller,
    /// Half the distance between the front and rear hips (m): where the terrain estimate
    /// measures the ground.
    hip_half_base: f64,
    contact_flags: bool,
}

impl std::fmt::Debug for Rig {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Rig").field("robot", &self.robot.name).finish_non_exhaustive()
    }
}

impl Rig {
    /// `robot` on the plant of `scenario` (whose model is replaced by `robot`'s), driven by a
    /// `kind` controller with `params` (`None`: [`Params::for_robot`]). With `contact_flags`
    /// the controller is given the plant's foot contact flags; without, it trusts its gait
    /// schedule.
    pub fn new(
        robot: &Description,
        mut scenario: Scenario,
        kind: ControllerKind,
        params: Option<Params>,
        contact_flags: bool,
    ) -> Result<Rig, SetupError> {
        let model = robot.model().map_err(|e| SetupError(format!("the robot: {e}")))?;
        scenario.model = sim::ModelSpec {
            robot: sim::Robot::Description(Box::new(robot.clone())),
            fixed_base: false,
        };
        let plant = Plant::with_model(model.clone(), &scenario)
            .map_err(|e| SetupError(format!("the plant: {e}")))?;
        let params = match params {
            Some(p) => p,
            None => Params::for_robot(robot, plant.model())
                .map_err(|e| SetupError(format!("the controller's parameters: {e}")))?,
        };
        let controller = Controller::with_model(robot, plant.model().clone(), params, kind)
            .map_err(|e| SetupError(format!("the controller: {e}")))?;
        let hip_half_base = hip_half_base(robot, &model)?;
        Ok(Rig { robot: robot.clone(), plant, controller, hip_half_base, contact_flags })
    }

    /// The robot.
    pub fn robot(&self) -> &Description {
        &self.robot
    }

    /// The plant.
    pub fn plant(&self) -> &Plant {
        &self.plant
    }

    /// The plant, to schedule events on it.
    pub fn plant_mut(&mut self) -> &mut Plant {
        &mut self.plant
    }

    /// The controller.
    pub fn controller(&self) -> &Controller {
        &self.controller
    }

    /// The controller, to reset it or inject a fault into it
    /// ([`Controller::inject_qp_fault`]).
    pub fn controller_mut(&mut self) -> &mut Controller {
        &mut self.controller
    }

    /// Replaces the controller (a switch of kind or of parameters).
    pub fn set_controller(&mut self, controller: Controller) {
        self.controller = controller;
    }

    /// Half the distance along the torso between the front and rear legs' first joints (m):
    /// where the terrain estimate measures the ground.
    pub fn hip_half_base(&self) -> f64 {
        self.hip_half_base
    }

    /// The whole robot's mass without load (kg).
    pub fn robot_mass(&self) -> f64 {
        self.plant.model().total_mass()
    }

    /// The state the controller is given now: the plant's observation, the foot contact flags
    /// if this rig gives them, and the terrain as the robot estimates it from its footholds
    /// (the plane through the ground below its front and rear hips, along its heading).
    pub fn state(&self) -> Result<RobotState, Stop> {
        let obs = self.plant.observe();
        let mut state =
            RobotState::from_generalized(obs.time, &obs.q, &obs.v).map_err(Stop::Observation)?;
        if self.contact_flags
            && let Ok(flags) = <[bool; 4]>::try_from(obs.foot_contacts.as_slice())
        {
            state.contacts = Some(flags);
        }
        let (_, _, yaw) = orientation(&obs.q).euler_angles();
        let (height, slope) =
            self.plant.terrain().plane_between(obs.q[0], obs.q[1], yaw, self.hip_half_base);
        state.terrain = Terrain { height, slope };
        Ok(state)
    }

    /// The controller's torques for `state` under `command`.
    pub fn control(&mut self, state: &RobotState, command: &Command) -> Result<Output, Stop> {
        self.controller.tick(state, command).copied().map_err(Stop::Controller)
    }

    /// One control period of the plant with `torques`, then the fall rule.
    pub fn step(&mut self, torques: &[f64]) -> Result<(), Stop> {
        self.plant.step(torques).map_err(Stop::Plant)?;
        match fall(&self.plant, self.robot.standing_height) {
            Some(reason) => Err(Stop::Fell { time: self.plant.time(), reason }),
            None => Ok(()),
        }
    }

    /// One control period: [`Rig::state`], [`Rig::control`], [`Rig::step`].
    pub fn tick(&mut self, command: &Command) -> Result<Output, Stop> {
        let state = self.state()?;
        let out = self.control(&state, command)?;
        self.step(&out.torques)?;
        Ok(out)
    }

    /// The true state now as a trace row, with what was `asked`.
    pub fn sample(&self, asked: &Asked) -> Sample {
        Sample::record(&self.plant, self.plant.time(), self.robot_mass(), asked)
    }
}

/// Half the mean distance along the torso between the front and rear legs' first joints, at
/// the standing posture.
pub fn hip_half_base(robot: &Description, model: &Model) -> Result<f64, SetupError> {
    let legs = robot.leg_joints(model).map_err(|e| SetupError(format!("the robot: {e}")))?;
    let x = |leg: usize| model.joints()[legs[leg][0]].placement.translation.x;
    // Legs in FL, FR, RL, RR order; a first joint hangs from the torso's body.
    Ok(0.25 * (x(0) + x(1) - x(2) - x(3)))
}
