//! The state estimator in the loop: from what a robot senses (an IMU on the torso, joint
//! encoders) to the [`RobotState`] the controller needs, through [`estimator`]'s
//! kinematic-inertial filter.
//!
//! Each tick the feet's positions and velocities relative to the torso come from the encoders
//! (the model's kinematics with the torso held at the origin). How far the filter trusts each
//! foot to stand still on the ground comes from the gait schedule combined with the force the
//! foot bears, as the last tick's torques give it: `f = -J^-T (tau - b)` (eq. 16 turned
//! round). A foot's contact begins when it bears more than `contact_force` of the robot's
//! weight in its scheduled stance, or past `gait.early_touchdown` of its swing (an early
//! touchdown), and holds until its scheduled lift-off, through the dips of force while the
//! other pair lands; a scheduled stance foot that bears nothing yet (a late touchdown) is not
//! in contact. Trust ramps up
//! over `trust_ramp` of a stance after the contact began and down over the same before the
//! scheduled lift-off, where the filter's covariance for that foot is raised.

use estimator::{
    Estimate, EstimatorParams, ImuMount, ImuSample, InitialState, LegMeasurement, StateEstimator,
};
use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use spatial::{Data, Model, ReferenceFrame};

use models::Description;

use crate::gait::LegPhase;
use crate::state::{JOINTS, LEGS, RobotState};
use crate::terrain::FootholdTerrain;
use crate::{Controller, Error, Result};

/// What the robot's sensors give at one tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Readings {
    /// The tick's time (s).
    pub time: f64,
    /// The IMU's latest sample (older than the tick when the IMU samples more slowly than
    /// the controller runs).
    pub imu: ImuSample,
    /// Joint encoder positions (rad), in the model's order (that of `q[7..]`).
    pub joint_positions: [f64; JOINTS],
    /// Joint rates (rad/s), in the model's order (that of `v[6..]`).
    pub joint_velocities: [f64; JOINTS],
    /// Foot contact switches in leg order (FL, FR, RL, RR), if the robot has them; passed on
    /// to the controller as [`RobotState::contacts`].
    pub contacts: Option<[bool; LEGS]>,
    /// The height of each foot's centre when it stands on the ground below it (m, world), where
    /// the robot knows the ground (flat ground, a map): it anchors the estimate's height, which
    /// leg kinematics alone leave to drift.
    pub ground_heights: Option<[f64; LEGS]>,
}

impl Readings {
    /// Readings from joint arrays in the model's order, which must have twelve entries each.
    pub fn new(
        time: f64,
        imu: ImuSample,
        joint_positions: &[f64],
        joint_velocities: &[f64],
        contacts: Option<[bool; LEGS]>,
        ground_heights: Option<[f64; LEGS]>,
    ) -> Result<Readings> {
        let twelve = |what: &'static str, x: &[f64]| {
            <[f64; JOINTS]>::try_from(x).map_err(|_| Error::Dimension {
                what,
                expected: JOINTS,
                got: x.len(),
            })
        };
        Ok(Readings {
            time,
            imu,
            joint_positions: twelve("joint_positions", joint_positions)?,
            joint_velocities: twelve("joint_velocities", joint_velocities)?,
            contacts,
            ground_heights,
        })
    }
}

/// How the estimator is fed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EstimationParams {
    /// The filter's own parameters.
    pub filter: EstimatorParams,
    /// The fraction of a stance over which a foot's trust ramps up after it touches down and
    /// down before its scheduled lift-off (0 to 0.5).
    pub trust_ramp: f64,
    /// The normal force above which a foot is taken to bear on the ground, as a fraction of
    /// the robot's weight.
    pub contact_force: f64,
}

impl Default for EstimationParams {
    fn default() -> Self {
        Self { filter: EstimatorParams::default(), trust_ramp: 0.1, contact_force: 0.05 }
    }
}

impl EstimationParams {
    fn validate(&self) -> Result<()> {
        self.filter.validate().map_err(|e| Error::Model(format!("estimation.filter: {e}")))?;
        if !(0.0..=0.5).contains(&self.trust_ramp) {
            return Err(Error::BadParameter {
                what: "estimation.trust_ramp (0 to 0.5)",
                value: self.trust_ramp,
            });
        }
        if !(self.contact_force >= 0.0 && self.contact_force.is_finite()) {
            return Err(Error::BadParameter {
                what: "estimation.contact_force (at least 0)",
                value: self.contact_force,
            });
        }
        Ok(())
    }
}

/// The estimator and the leg kinematics that feed it (buffers allocated once).
pub struct Estimation {
    params: EstimationParams,
    filter: StateEstimator,
    model: Model,
    data: Data,
    q: Vec<f64>,
    v: Vec<f64>,
    feet: [usize; LEGS],
    /// The robot's weight (N).
    weight: f64,
    /// When each foot's current contact began (s), if it is in contact.
    contact_since: [Option<f64>; LEGS],
    /// The feet's radii (m).
    foot_radius: [f64; LEGS],
    /// The ground as the footholds of the estimate show it.
    terrain: FootholdTerrain,
}

impl std::fmt::Debug for Estimation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Estimation").field("estimate", self.filter.estimate()).finish()
    }
}

impl Estimation {
    /// An estimator for `robot` (whose model is `model`) with the IMU at `mount` on the torso,
    /// starting at rest at the given pose with the joints at `joints`.
    pub fn new(
        robot: &Description,
        model: &Model,
        params: EstimationParams,
        mount: ImuMount,
        initial_position: Vector3<f64>,
        initial_orientation: UnitQuaternion<f64>,
        joints: &[f64; JOINTS],
    ) -> Result<Self> {
        params.validate()?;
        let mut feet = [0; LEGS];
        for (leg, foot) in robot.legs.iter().zip(&mut feet) {
            *foot = model
                .frame_index(&leg.foot)
                .map_err(|_| Error::Model(format!("no frame named '{}'", leg.foot)))?;
        }
        let gravity = model.gravity();
        let mut estimation = Self {
            filter: StateEstimator::new(
                params.filter.clone(),
                mount,
                gravity,
                &InitialState {
                    position: initial_position,
                    orientation: initial_orientation,
                    feet: [Vector3::zeros(); LEGS],
                },
            )
            .map_err(|e| Error::Model(format!("the estimator: {e}")))?,
            weight: model.total_mass() * gravity.norm(),
            data: Data::new(model),
            q: vec![0.0; model.nq()],
            v: vec![0.0; model.nv()],
            model: model.clone(),
            feet,
            params,
            contact_since: [None; LEGS],
            foot_radius: robot.legs.each_ref().map(|l| l.foot_radius),
            terrain: FootholdTerrain::new(),
        };
        estimation.reset(initial_position, initial_orientation, joints)?;
        Ok(estimation)
    }

    /// Restarts the filter at rest at the given pose, the feet where the joints put them.
    pub fn reset(
        &mut self,
        position: Vector3<f64>,
        orientation: UnitQuaternion<f64>,
        joints: &[f64; JOINTS],
    ) -> Result<()> {
        let relative = self.relative_feet(joints, &[0.0; JOINTS])?;
        let feet = relative.map(|(r, _)| position + orientation * r);
        self.filter.reset(&InitialState { position, orientation, feet });
        self.contact_since = [None; LEGS];
        self.terrain = FootholdTerrain::new();
        self.terrain.update(0.0, 1.0, &feet, &self.foot_radius, &[true; LEGS]);
        Ok(())
    }

    /// The filter's last estimate.
    pub fn estimate(&self) -> &Estimate {
        self.filter.estimate()
    }

    /// The ground as the estimate's footholds show it ([`FootholdTerrain`]).
    pub fn terrain(&self) -> &FootholdTerrain {
        &self.terrain
    }

    /// The state for `controller`'s next tick from `readings`, using its last tick's phases
    /// and torques to tell which feet stand. The terrain is the plane through the feet's last
    /// footholds in the estimate.
    pub fn update(&mut self, readings: &Readings, controller: &Controller) -> Result<RobotState> {
        let relative = self.relative_feet(&readings.joint_positions, &readings.joint_velocities)?;
        let time = readings.time;
        let output = controller.output();
        let legs = controller.legs();
        let early = controller.params().gait.early_touchdown;
        let measurements: [LegMeasurement; LEGS] = std::array::from_fn(|leg| {
            let joints = &controller.joint_v()[leg];
            let torques = Vector3::from_fn(|k, _| output.torques[joints[k] - 6]);
            let force = bearing_force(&legs[leg].jacobian, &(torques - legs[leg].bias));
            let phase = output.diagnostics.phases[leg];
            // Contact begins when the foot bears (in its stance, or late in its swing) and
            // holds until its scheduled lift-off, through the stance's dips in force.
            let bears = force > self.params.contact_force * self.weight
                || self.contact_since[leg].is_some();
            let in_contact = bears
                && match phase {
                    LegPhase::Stance { .. } => true,
                    LegPhase::Swing { progress } => progress >= early,
                };
            self.contact_since[leg] = match (in_contact, self.contact_since[leg]) {
                (true, Some(since)) => Some(since),
                (true, None) => Some(time),
                (false, _) => None,
            };
            LegMeasurement {
                position: relative[leg].0,
                velocity: relative[leg].1,
                trust: self.trust(leg, phase, time, controller.stance_duration()),
                ground_height: readings.ground_heights.map(|h| h[leg]),
            }
        });
        // An IMU slower than the controller gives the same sample again: the estimate holds.
        let estimate = if readings.imu.time > self.filter.estimate().time {
            self.filter.update(&readings.imu, &measurements)
        } else {
            self.filter.estimate()
        };
        let standing = self.contact_since.map(|c| c.is_some());
        let period = controller.params().gait.period;
        self.terrain.update(time, period, &estimate.feet, &self.foot_radius, &standing);
        let (_, _, yaw) = estimate.orientation.euler_angles();
        Ok(RobotState {
            time,
            base_position: estimate.position,
            base_orientation: estimate.orientation,
            base_linear_velocity: estimate.linear_velocity,
            base_angular_velocity: estimate.orientation * estimate.angular_velocity,
            joint_positions: readings.joint_positions,
            joint_velocities: readings.joint_velocities,
            contacts: readings.contacts,
            terrain: self.terrain.terrain(&estimate.position, yaw),
        })
    }

    /// How far the filter trusts `leg` to stand still: 0 out of contact, ramping to 1 over
    /// `trust_ramp` of a stance after the contact began and back to 0 before the scheduled
    /// lift-off.
    fn trust(&self, leg: usize, phase: LegPhase, time: f64, stance_duration: f64) -> f64 {
        let Some(since) = self.contact_since[leg] else { return 0.0 };
        let ramp = self.params.trust_ramp;
        if ramp == 0.0 {
            return 1.0;
        }
        let rising = (time - since) / (ramp * stance_duration);
        let falling = match phase {
            LegPhase::Stance { progress } if stance_duration > 0.0 => (1.0 - progress) / ramp,
            _ => 1.0,
        };
        rising.min(falling).clamp(0.0, 1.0)
    }

    /// Each foot's position and velocity relative to the torso, in its axes.
    fn relative_feet(
        &mut self,
        joints: &[f64; JOINTS],
        rates: &[f64; JOINTS],
    ) -> Result<[(Vector3<f64>, Vector3<f64>); LEGS]> {
        spatial::neutral(&self.model, &mut self.q)?;
        self.q[7..].copy_from_slice(joints);
        self.v[..6].fill(0.0);
        self.v[6..].copy_from_slice(rates);
        spatial::forward_kinematics_velocity(&self.model, &mut self.data, &self.q, &self.v)?;
        let mut out = [(Vector3::zeros(), Vector3::zeros()); LEGS];
        for (o, &foot) in out.iter_mut().zip(&self.feet) {
            let position = spatial::frame_placement(&self.model, &self.data, foot)?.translation;
            let velocity = spatial::frame_velocity(
                &self.model,
                &self.data,
                foot,
                ReferenceFrame::LocalWorldAligned,
            )?;
            *o = (position, velocity.linear);
        }
        Ok(out)
    }
}

/// The upward force a leg's torques make the ground bear, from `tau - b = -J^T f` (eq. 16):
/// `f = -J^-T (tau - b)` is the force on the robot; zero for a singular leg.
fn bearing_force(jacobian: &nalgebra::Matrix3<f64>, net_torques: &Vector3<f64>) -> f64 {
    jacobian.transpose().lu().solve(net_torques).map_or(0.0, |f| -f.z)
}
