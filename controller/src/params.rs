//! Every gain and setting of both controllers, in one serde struct. The paper's values where
//! it gives them (section 6: sliding-mode parameters, gait period, height); ours everywhere
//! else, with the reasons for them in `docs/tuning.md`.

use centroidal::QpSettings;
use serde::{Deserialize, Serialize};

use crate::{Error, LEGS, Result};

/// All parameters. `Params::default()` is the configuration the README documents; any field
/// may be omitted from a JSON file and takes its default.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Params {
    /// The trot schedule.
    pub gait: GaitParams,
    /// Swing-foot trajectories and the swing legs' virtual model (eqs. 17-18).
    pub swing: SwingParams,
    /// The stance legs' torques (eq. 16).
    pub stance: StanceParams,
    /// The torso's task-space PD gains (eq. 13).
    pub torso: TorsoGains,
    /// The adaptive sliding-mode height controller (eqs. 35-39).
    pub smc: SmcParams,
    /// The force QP (eq. 15); the VMC baseline uses its weights too.
    pub qp: QpSettings,
    /// The VMC baseline.
    pub vmc: VmcParams,
    /// Names and limits of the robot.
    pub robot: RobotParams,
}

impl Params {
    /// Checks the ranges the controller relies on.
    pub fn validate(&self) -> Result<()> {
        self.gait.validate()?;
        self.swing.validate()?;
        self.smc.validate()?;
        self.qp.validate()?;
        positive("robot.max_dt", self.robot.max_dt)?;
        positive("torso.max_acceleration", self.torso.max_acceleration)?;
        positive("vmc.nominal_mass", self.vmc.nominal_mass)
    }
}

/// The trot schedule: diagonal pairs alternate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GaitParams {
    /// Gait period (s). Default 0.5, the paper's.
    pub period: f64,
    /// Fraction of the period a foot is in stance. Default 0.5, a pure trot (above 0.5 the
    /// diagonal pairs share double-support phases).
    pub duty: f64,
    /// Phase offset of each leg (FL, FR, RL, RR), in periods. Default `[0, 0.5, 0.5, 0]`: FL
    /// with RR, FR with RL, FL and RR swinging first.
    pub offsets: [f64; LEGS],
    /// With contact flags: the fraction of its swing after which a foot reported on the ground
    /// counts as touched down early and is given ground force. Default 0.5 (mid-swing).
    pub early_touchdown: f64,
}

impl Default for GaitParams {
    fn default() -> Self {
        Self { period: 0.5, duty: 0.5, offsets: [0.0, 0.5, 0.5, 0.0], early_touchdown: 0.5 }
    }
}

impl GaitParams {
    fn validate(&self) -> Result<()> {
        positive("gait.period", self.period)?;
        if !(self.duty > 0.0 && self.duty < 1.0) {
            return Err(Error::BadParameter { what: "gait.duty (in (0, 1))", value: self.duty });
        }
        if self.early_touchdown.is_nan() || self.early_touchdown < 0.0 {
            return Err(Error::BadParameter {
                what: "gait.early_touchdown (at least 0)",
                value: self.early_touchdown,
            });
        }
        Ok(())
    }
}

/// Swing-foot trajectory and swing-leg virtual model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SwingParams {
    /// Apex height of the swing foot above the line from lift-off to touchdown (m). Default
    /// 0.08.
    pub height: f64,
    /// Eq. 17's virtual spring on the swing foot, per world axis x, y, z (N/m). Default 10000
    /// on each axis.
    pub stiffness: [f64; 3],
    /// Eq. 17's virtual damper on the swing foot, per world axis (N s/m). Default 300 on each
    /// axis.
    pub damping: [f64; 3],
    /// Gain of the foothold rule's velocity-error term (s). Default 0.05.
    pub velocity_gain: f64,
    /// Largest horizontal distance of a foothold from the point under the hip at touchdown
    /// (m). Default 0.12.
    pub max_step: f64,
    /// Radius of the foot spheres (m): the foot centre touches down this far above the
    /// ground. Default 0.03, as in models/vehicle.urdf.
    pub foot_radius: f64,
    /// Add the leg's own `C(q, v) v + g(q)` to eq. 18's swing torques. Default on.
    pub compensate_dynamics: bool,
    /// Fraction of the swing by which the foot's travel along the ground is done; the rest is
    /// the lift profile's descent alone. Default 0.75.
    pub travel: f64,
    /// Speed at which a foot still in the air when its stance is due reaches down from its
    /// landing point along the terrain normal (m/s). Default 0.3.
    pub probe_speed: f64,
    /// Deepest that foot reaches below its landing point (m). Default 0.05.
    pub probe_depth: f64,
    /// Add the leg's inertia times the trajectory's acceleration to the swing torques
    /// ([`crate::swing::inertial_torques`]), a feed-forward beside eq. 17. Default on.
    pub feed_forward: bool,
    /// Damping of the least squares that turn the foot's acceleration into joint
    /// accelerations for the feed-forward (m). Default 0.02.
    pub feed_forward_damping: f64,
}

impl Default for SwingParams {
    fn default() -> Self {
        Self {
            height: 0.08,
            stiffness: [10000.0; 3],
            damping: [300.0; 3],
            velocity_gain: 0.05,
            max_step: 0.12,
            foot_radius: 0.03,
            compensate_dynamics: true,
            travel: 0.75,
            probe_speed: 0.3,
            probe_depth: 0.05,
            feed_forward: true,
            feed_forward_damping: 0.02,
        }
    }
}

impl SwingParams {
    fn validate(&self) -> Result<()> {
        non_negative("swing.height", self.height)?;
        non_negative("swing.max_step", self.max_step)?;
        non_negative("swing.foot_radius", self.foot_radius)?;
        for (&k, &d) in self.stiffness.iter().zip(&self.damping) {
            non_negative("swing.stiffness", k)?;
            non_negative("swing.damping", d)?;
        }
        non_negative("swing.probe_speed", self.probe_speed)?;
        non_negative("swing.probe_depth", self.probe_depth)?;
        non_negative("swing.feed_forward_damping", self.feed_forward_damping)?;
        if !(self.travel > 0.0 && self.travel <= 1.0) {
            return Err(Error::BadParameter {
                what: "swing.travel (in (0, 1])",
                value: self.travel,
            });
        }
        non_negative("swing.velocity_gain", self.velocity_gain)
    }
}

/// The stance legs' torques.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StanceParams {
    /// Add the leg's own `C(q, v) v + g(q)` (eq. 6's leg rows without the acceleration terms)
    /// to eq. 16's `-J^T f`, so that the foot pushes with the QP's force. Default on.
    pub compensate_dynamics: bool,
}

impl Default for StanceParams {
    fn default() -> Self {
        Self { compensate_dynamics: true }
    }
}

/// Eq. 13's gains: `[k, k']` pairs are (stiffness 1/s^2, damping 1/s); single gains are
/// velocity loops (1/s). The first of eq. 13's two `y` rows is the yaw-rate loop.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TorsoGains {
    /// Roll `[k_alpha, k_alpha']` (1/s^2, 1/s). Default `[1500, 80]`.
    pub roll: [f64; 2],
    /// Pitch `[k_beta, k_beta']` (1/s^2, 1/s). Default `[600, 50]`.
    pub pitch: [f64; 2],
    /// Yaw rate `k_psi` (1/s). Default 10.
    pub yaw_rate: f64,
    /// Forward speed `k_x` (1/s). Default 20 (a 0.05 s time constant).
    pub forward: f64,
    /// Lateral speed `k_y` (1/s). Default 20.
    pub lateral: f64,
    /// Largest acceleration along the ground the speed loops ask for (m/s^2). Default 3, below
    /// the `mu / sqrt(2) g` the QP's friction pyramid allows.
    pub max_acceleration: f64,
    /// Height `[k_z, k_z']` (1/s^2, 1/s), used only with [`SmcParams::enabled`] off (eq. 38
    /// replaces this row otherwise). Default `[200, 30]`.
    pub height: [f64; 2],
}

impl Default for TorsoGains {
    fn default() -> Self {
        Self {
            roll: [1500.0, 80.0],
            pitch: [600.0, 50.0],
            yaw_rate: 10.0,
            forward: 20.0,
            lateral: 20.0,
            max_acceleration: 3.0,
            height: [200.0, 30.0],
        }
    }
}

/// The adaptive sliding-mode height controller (eqs. 35-39). Defaults: section 6.2.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SmcParams {
    /// Use it (CD+SMC, the paper's method); `false` gives eq. 13's height PD and a fixed mass,
    /// an ablation. Default on.
    pub enabled: bool,
    /// `lambda`, the sliding surface's slope (1/s). Default 30.
    pub lambda: f64,
    /// `eta`, the switching gain (N s/m). Default 1500.
    pub eta: f64,
    /// `D`, the bound of the height disturbance (N); the boundary layer is `phi = D / eta`.
    /// Default 30.
    pub disturbance_bound: f64,
    /// `gamma_1`, the adaptation gain (kg s^2/m^2, so that eq. 39 gives kg/s). Default 150.
    pub gamma: f64,
    /// The mass estimate at start and after a reset (kg). Default 150, the torso's.
    pub initial_mass: f64,
    /// The range `[min, max]` the estimate is clamped to (kg). Default `[20, 600]`.
    pub mass_range: [f64; 2],
}

impl Default for SmcParams {
    fn default() -> Self {
        Self {
            enabled: true,
            lambda: 30.0,
            eta: 1500.0,
            disturbance_bound: 30.0,
            gamma: 150.0,
            initial_mass: 150.0,
            mass_range: [20.0, 600.0],
        }
    }
}

impl SmcParams {
    fn validate(&self) -> Result<()> {
        positive("smc.lambda", self.lambda)?;
        positive("smc.eta", self.eta)?;
        positive("smc.disturbance_bound", self.disturbance_bound)?;
        non_negative("smc.gamma", self.gamma)?;
        let [low, high] = self.mass_range;
        positive("smc.mass_range[0]", low)?;
        if !(low <= self.initial_mass && self.initial_mass <= high) {
            return Err(Error::BadParameter {
                what: "smc.initial_mass (inside mass_range)",
                value: self.initial_mass,
            });
        }
        Ok(())
    }
}

/// The VMC baseline: virtual spring-dampers on the torso, in the terrain-heading frame, and
/// gravity compensation with a fixed mass.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct VmcParams {
    /// The fixed mass whose weight is compensated (kg). Default 210, the whole unloaded
    /// vehicle of models/vehicle.urdf.
    pub nominal_mass: f64,
    /// Height spring and damper `[N/m, N s/m]`. Default `[20000, 3000]`.
    pub height: [f64; 2],
    /// Roll spring and damper `[N m/rad, N m s/rad]`. Default `[3500, 185]`.
    pub roll: [f64; 2],
    /// Pitch spring and damper `[N m/rad, N m s/rad]`. Default `[9500, 800]`.
    pub pitch: [f64; 2],
    /// Yaw-rate damper (N m s/rad). Default 200.
    pub yaw_rate: f64,
    /// Forward-speed damper (N s/m). Default 1000.
    pub forward: f64,
    /// Lateral-speed damper (N s/m). Default 1000.
    pub lateral: f64,
}

impl Default for VmcParams {
    fn default() -> Self {
        Self {
            nominal_mass: 210.0,
            height: [20000.0, 3000.0],
            roll: [3500.0, 185.0],
            pitch: [9500.0, 800.0],
            yaw_rate: 200.0,
            forward: 1000.0,
            lateral: 1000.0,
        }
    }
}

/// How the controller finds the robot in the model, and its limits.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RobotParams {
    /// Leg name prefixes in the controller's order. Default `["FL", "FR", "RL", "RR"]`.
    pub legs: [String; LEGS],
    /// Joint names after `<leg>_`, from the torso down. Default
    /// `["hip_roll", "hip_pitch", "knee"]`.
    pub joints: [String; 3],
    /// Foot frame name after `<leg>_`. Default `"foot"`.
    pub foot: String,
    /// The standing posture of a leg (hip roll, hip pitch, knee; rad), which also defines the
    /// foothold under each hip. Default [`models::vehicle::LEG_STANDING`], about
    /// `[0, 0.371267, -0.755545]`: the torso 0.687 m above flat ground.
    pub nominal_posture: [f64; 3],
    /// Clamp torques to the model's effort limits (an infinite limit is none, 0 holds the
    /// torque at 0). Default on.
    pub clamp_torques: bool,
    /// Longest time step the sliding-mode adaptation integrates at once (s); a longer gap
    /// between ticks is integrated as this much. Default 0.02.
    pub max_dt: f64,
}

impl Default for RobotParams {
    fn default() -> Self {
        Self {
            legs: ["FL", "FR", "RL", "RR"].map(String::from),
            joints: ["hip_roll", "hip_pitch", "knee"].map(String::from),
            foot: "foot".to_string(),
            nominal_posture: models::vehicle::LEG_STANDING,
            clamp_torques: true,
            max_dt: 0.02,
        }
    }
}

fn positive(what: &'static str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 { Ok(()) } else { Err(Error::BadParameter { what, value }) }
}

fn non_negative(what: &'static str, value: f64) -> Result<()> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(Error::BadParameter { what, value })
    }
}
