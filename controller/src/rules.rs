//! The parameters of a robot from its description and model, by dynamic similarity: two
//! robots of different size trot alike when their gaits have the same Froude number, so each
//! gain is a dimensionless number times the robot's mass `m`, leg length `l` and time scale
//! `tau = sqrt(l / g)` to the powers its unit asks for. The dimensionless numbers are those of
//! the gains tuned on the first robot this controller trotted (`docs/tuning.md` gives the
//! reasons for each); `README.md` lists the rules. A description's `controller` section
//! replaces any value the rules give.

use centroidal::QpSettings;
use models::Description;
use nalgebra::Vector3;
use spatial::{Data, Model};

use crate::params::{
    BalanceParams, GaitParams, Params, RobotParams, SmcParams, StanceParams, SwingParams,
    TorsoGains, VmcParams,
};
use crate::{Error, LEGS, Result};

/// The gait period in units of `tau`: `T = 2 sqrt(l / g)`.
pub const PERIOD: f64 = 2.0;

/// The heaviest load the rules provision for, as a multiple of the robot's mass: the mass
/// estimate's range and the feet's force bound hold the robot with it.
pub const MAX_LOAD_RATIO: f64 = 1.5;

/// The sizes the rules scale with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scales {
    /// The whole robot's mass (kg).
    pub mass: f64,
    /// The mean height of the legs' first joints above their feet at the standing posture (m).
    pub leg_length: f64,
    /// The mean mass of one leg's three bodies (kg).
    pub leg_mass: f64,
    /// `sqrt(leg_length / g)` (s).
    pub tau: f64,
    /// Gravity's magnitude (m/s^2).
    pub gravity: f64,
    /// The torso model's mass (kg) and its moment of inertia about the pitch axis (kg m^2).
    pub torso_mass: f64,
    /// See `torso_mass`.
    pub torso_pitch_inertia: f64,
    /// The largest vertical force a foot can push with at the standing posture before one of
    /// its leg's joints reaches its effort limit (N): the least over the legs of
    /// `min_j effort_j / |J_z,j|`, with `J_z` the foot Jacobian's vertical row.
    pub foot_strength: f64,
    /// The top face's side lengths along the torso's x and y (m).
    pub top_face: [f64; 2],
}

impl Scales {
    /// The scales of `robot` on `model`, with the controller's torso model `torso`.
    pub fn of(robot: &Description, model: &Model, torso: &centroidal::TorsoModel) -> Result<Self> {
        let gravity = model.gravity().norm();
        let q = robot.standing_configuration(model).map_err(|e| Error::Model(e.to_string()))?;
        let mut data = Data::new(model);
        spatial::forward_kinematics(model, &mut data, &q)?;
        let legs = robot.leg_joints(model).map_err(|e| Error::Model(e.to_string()))?;
        let (mut length, mut leg_mass, mut foot_strength) = (0.0, 0.0, f64::INFINITY);
        let mut jacobian = nalgebra::Matrix6xX::zeros(model.nv());
        for (leg, joints) in robot.legs.iter().zip(&legs) {
            let foot = model.frame_index(&leg.foot)?;
            let frame = spatial::ReferenceFrame::LocalWorldAligned;
            spatial::compute_frame_jacobian(model, &mut data, &q, foot, frame, &mut jacobian)?;
            for &j in joints {
                let joint = &model.joints()[j];
                foot_strength =
                    foot_strength.min(joint.limits.effort / jacobian[(2, joint.idx_v)].abs());
            }
            let foot = spatial::frame_placement(model, &data, foot)?.translation;
            let hip: Vector3<f64> = data.joint_placements()[joints[0]].translation;
            length += (hip.z - foot.z) / LEGS as f64;
            leg_mass +=
                joints.iter().map(|&j| model.joints()[j].inertia.mass()).sum::<f64>() / LEGS as f64;
        }
        if !(length > 0.0 && gravity > 0.0) {
            return Err(Error::Model(format!(
                "the legs' first joints stand {length} m above the feet under gravity \
                 {gravity} m/s^2: no gait scales from that"
            )));
        }
        Ok(Self {
            mass: model.total_mass(),
            leg_length: length,
            leg_mass,
            tau: (length / gravity).sqrt(),
            gravity,
            torso_mass: torso.mass(),
            torso_pitch_inertia: torso.inertia()[(1, 1)],
            foot_strength,
            top_face: robot.top_face.size,
        })
    }

    /// `c m^a l^b tau^t`: a gain of unit kg^a m^b s^t from its dimensionless value `c`.
    fn similar(&self, c: f64, a: i32, b: i32, t: i32) -> f64 {
        c * self.mass.powi(a) * self.leg_length.powi(b) * self.tau.powi(t)
    }
}

impl Params {
    /// The parameters of `robot` (on `model`, its [`Description::model`]) by the rules of this
    /// module, with the description's `controller` values in their place where it gives them.
    /// An unknown key there is refused, naming it.
    pub fn for_robot(robot: &Description, model: &Model) -> Result<Params> {
        let torso = crate::controller::torso_model(robot, model)?;
        let derived = Params::from_scales(&Scales::of(robot, model, &torso)?);
        let mut value = serde_json::to_value(&derived).expect("parameters are plain data");
        merge(&mut value, &serde_json::Value::Object(robot.controller.clone()));
        let params: Params = serde_json::from_value(value)
            .map_err(|e| Error::Model(format!("the description's `controller` section: {e}")))?;
        params.validate()?;
        Ok(params)
    }

    /// The parameters the rules give for robots of these sizes.
    pub fn from_scales(s: &Scales) -> Params {
        let gait = GaitParams::with_period(s.similar(PERIOD, 0, 0, 1));
        let swing_time = (1.0 - gait.duty) * gait.period;
        let swing = SwingParams {
            // A 4.1 Hz oscillator (damping ratio 0.39) over a 0.25 s swing, kept in
            // proportion to the swing: k T_sw^2 / m_leg = 125/3, b T_sw / m_leg = 5.
            stiffness: [125.0 * s.leg_mass / (3.0 * swing_time * swing_time); 3],
            damping: [5.0 * s.leg_mass / swing_time; 3],
            height: s.leg_length / 7.0,
            max_step: 0.2 * s.leg_length,
            velocity_gain: 0.1 * gait.period,
            probe_speed: 0.25 * s.leg_length / gait.period,
            probe_depth: 0.1 * s.leg_length,
            feed_forward_damping: s.leg_length / 28.0,
            compensate_dynamics: true,
            travel: 0.75,
            feed_forward: true,
        };
        let weight = s.mass * s.gravity;
        let smc = SmcParams {
            lambda: s.similar(7.2, 0, 0, -1),
            eta: s.similar(1.72, 1, 0, -1),
            disturbance_bound: 0.0146 * weight,
            gamma: s.similar(3.97, 1, -2, 2),
            initial_mass: s.torso_mass,
            // Up to the robot with its heaviest load, and no higher: a higher ceiling lets a
            // landing's transient run the estimate further.
            mass_range: [0.1 * s.mass, (1.0 + MAX_LOAD_RATIO) * s.mass],
            enabled: true,
        };
        // A foot may carry the whole weight with the heaviest load, twice a trotting foot's
        // static share: the landing of that load needs it. The URDF's torque limits bound the
        // forces further, leg by leg at each posture (the force QP's torque rows).
        let qp = QpSettings {
            max_normal_force: (1.0 + MAX_LOAD_RATIO) * weight,
            ..QpSettings::for_weight(weight, s.torso_mass / s.torso_pitch_inertia)
        };
        let vmc = VmcParams {
            nominal_mass: s.mass,
            height: [s.similar(5.5, 1, 0, -2), s.similar(3.43, 1, 0, -1)],
            roll: [s.similar(3.0, 1, 2, -2), s.similar(0.66, 1, 2, -1)],
            pitch: [s.similar(8.13, 1, 2, -2), s.similar(2.85, 1, 2, -1)],
            yaw_rate: s.similar(0.71, 1, 2, -1),
            // Critically damped with the yaw-rate damper on the vehicle's whole-body yaw
            // inertia, 0.503 m l^2: d^2 / (4 I_z) = 0.71^2 / (4 * 0.503) m l^2 / tau^2.
            heading: s.similar(0.25, 1, 2, -2),
            forward: s.similar(1.14, 1, 0, -1),
            lateral: s.similar(1.14, 1, 0, -1),
        };
        let balance = BalanceParams {
            enabled: true,
            periods: 2.0,
            max_offset: s.top_face.map(|side| 0.5 * side),
        };
        Params {
            balance,
            gait,
            swing,
            stance: StanceParams::default(),
            torso: TorsoGains::default(),
            smc,
            qp,
            vmc,
            robot: RobotParams::default(),
        }
    }
}

/// Writes `patch` over `base`, object by object (JSON merge patch without deletions).
fn merge(base: &mut serde_json::Value, patch: &serde_json::Value) {
    match (base, patch) {
        (serde_json::Value::Object(base), serde_json::Value::Object(patch)) => {
            for (key, value) in patch {
                match base.get_mut(key) {
                    Some(existing) => merge(existing, value),
                    None => {
                        base.insert(key.clone(), value.clone());
                    }
                }
            }
        }
        (base, patch) => *base = patch.clone(),
    }
}
