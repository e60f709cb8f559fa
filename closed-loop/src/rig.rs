//! A robot in the loop: the plant's observation becomes the controller's state, the
//! controller's torques drive the plant, and the one fall rule watches the result.

use controller::estimation::{Estimation, EstimationParams, Readings};
use controller::estimator::{ImuMount, ImuSample};
use controller::{Command, Controller, ControllerKind, Output, Params, RobotState, Terrain};
use models::Description;
use sim::spatial::Model;
use sim::{Plant, Scenario};

use crate::fall::fall;
use crate::sample::{Asked, Sample, orientation};

/// Where the controller's state comes from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub enum StateSource {
    /// The plant's state as its sensor model reports it (perfect unless it adds noise): what
    /// the paper's simulation gave its controller.
    #[default]
    #[serde(rename = "truth")]
    Truth,
    /// The robot's own estimate from its IMU and joint encoders ([`Rig::use_estimator`]).
    #[serde(rename = "kf")]
    Estimator,
}

/// Where the controller's terrain comes from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub enum TerrainSource {
    /// The plant's ground, as a map: the plane through it below the front and rear hips along
    /// the heading (what the paper's simulation knew).
    #[default]
    #[serde(rename = "map")]
    Map,
    /// The plane through the feet's footholds in the robot's own estimate
    /// ([`controller::terrain::FootholdTerrain`]); needs [`Rig::use_estimator`].
    #[serde(rename = "footholds")]
    Footholds,
}

impl StateSource {
    /// Its name on the command line: `truth` or `kf`.
    pub fn name(self) -> &'static str {
        match self {
            StateSource::Truth => "truth",
            StateSource::Estimator => "kf",
        }
    }
}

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
    /// The robot's own state estimator, when the controller is given its estimate.
    estimation: Option<Estimation>,
    /// The state the controller was last given.
    given: Option<RobotState>,
    /// Set by [`Rig::inject_imu_fault`]: corrupt the next IMU sample.
    imu_fault: bool,
    /// Where the controller's terrain comes from.
    terrain_source: TerrainSource,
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
        Ok(Rig {
            robot: robot.clone(),
            plant,
            controller,
            hip_half_base,
            contact_flags,
            estimation: None,
            given: None,
            imu_fault: false,
            terrain_source: TerrainSource::Map,
        })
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

    /// Where the controller's state comes from now.
    pub fn state_source(&self) -> StateSource {
        match self.estimation {
            Some(_) => StateSource::Estimator,
            None => StateSource::Truth,
        }
    }

    /// From now on the controller is given the robot's own estimate, from its IMU and joint
    /// encoders ([`controller::estimation`]), instead of the plant's observed state. The
    /// estimator starts from the plant's state now, which must be at rest.
    pub fn use_estimator(&mut self, params: EstimationParams) -> Result<(), SetupError> {
        let q = self.plant.q();
        let imu = self.plant.imu_placement();
        let mount = ImuMount { rotation: imu.rotation, position: imu.translation };
        let estimation = Estimation::new(
            &self.robot,
            self.plant.model(),
            params,
            mount,
            nalgebra::Vector3::new(q[0], q[1], q[2]),
            orientation(q),
            &std::array::from_fn(|k| q[7 + k]),
        )
        .map_err(|e| SetupError(format!("the state estimator: {e}")))?;
        self.estimation = Some(estimation);
        Ok(())
    }

    /// From now on the controller's terrain comes from `source`. The footholds are the
    /// estimator's: [`TerrainSource::Footholds`] without [`Rig::use_estimator`] is refused.
    pub fn set_terrain_source(&mut self, source: TerrainSource) -> Result<(), SetupError> {
        if source == TerrainSource::Footholds && self.estimation.is_none() {
            return Err(SetupError(
                "the terrain from the footholds needs the robot's own estimator".into(),
            ));
        }
        self.terrain_source = source;
        Ok(())
    }

    /// Corrupts the next IMU sample the estimator is given with a NaN, as a failing sensor
    /// would (one tick; nothing without the estimator). The estimator rejects it and says so
    /// in its estimate ([`controller::estimator::Estimate::rejected`] and `last_rejection`).
    pub fn inject_imu_fault(&mut self) {
        self.imu_fault = true;
    }

    /// The state estimator, if the controller is given its estimate.
    pub fn estimation(&self) -> Option<&Estimation> {
        self.estimation.as_ref()
    }

    /// The state the controller is given now: the plant's observation (or, with
    /// [`Rig::use_estimator`], the estimate from its IMU and encoders), the foot contact flags
    /// if this rig gives them, and the terrain of its [`TerrainSource`].
    pub fn state(&mut self) -> Result<RobotState, Stop> {
        let obs = self.plant.observe();
        let flags = <[bool; 4]>::try_from(obs.foot_contacts.as_slice()).ok();
        let contacts = if self.contact_flags { flags } else { None };
        let mut state = match &mut self.estimation {
            None => {
                let mut state = RobotState::from_generalized(obs.time, &obs.q, &obs.v)
                    .map_err(Stop::Observation)?;
                state.contacts = contacts;
                state
            }
            Some(estimation) => {
                let mut imu = ImuSample {
                    time: obs.imu.time,
                    accelerometer: obs.imu.accelerometer,
                    gyroscope: obs.imu.gyroscope,
                };
                if std::mem::take(&mut self.imu_fault) {
                    imu.gyroscope.x = f64::NAN;
                }
                // With the map, the ground below each foot where the last estimate put it
                // anchors the estimate's height, as the map gives the torso's terrain below;
                // on its footholds the robot knows no ground but what it stood on.
                let feet = &estimation.estimate().feet;
                let radius = self.robot.legs.each_ref().map(|l| l.foot_radius);
                let terrain = self.plant.terrain();
                let ground = (self.terrain_source == TerrainSource::Map).then(|| {
                    std::array::from_fn(|leg| {
                        terrain.height_at(feet[leg].x, feet[leg].y) + radius[leg]
                    })
                });
                let readings = Readings::new(
                    obs.time,
                    imu,
                    &obs.joint_positions,
                    &obs.joint_velocities,
                    contacts,
                    ground,
                )
                .map_err(Stop::Observation)?;
                estimation.update(&readings, &self.controller).map_err(Stop::Observation)?
            }
        };
        if self.terrain_source == TerrainSource::Map {
            let (_, _, yaw) = state.base_orientation.euler_angles();
            let p = state.base_position;
            let (height, slope) =
                self.plant.terrain().plane_between(p.x, p.y, yaw, self.hip_half_base);
            state.terrain = Terrain { height, slope, roughness: 0.0 };
        }
        self.given = Some(state);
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
        Sample::record(
            &self.plant,
            self.plant.time(),
            self.robot_mass(),
            asked,
            self.given.as_ref(),
        )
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
