//! Every gain and setting of both controllers, in one serde struct. [`Params::for_robot`]
//! (module `rules`) gives them for a robot from its description; the paper's vehicle's
//! description sets the paper's values where it gives them (section 6: sliding-mode
//! parameters, gait period) and the tuned ones elsewhere, whose reasons `docs/tuning.md` keeps.

use centroidal::QpSettings;
use serde::{Deserialize, Serialize};

pub use crate::balance::BalanceParams;
use crate::{Error, LEGS, Result};

/// All parameters. [`Params::for_robot`] gives them for a robot; a description's
/// `controller` section, in this struct's JSON layout, replaces any of them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Params {
    /// The trot's schedule, from which every gait's derives ([`crate::gait::Gait::pattern`]).
    pub gait: GaitParams,
    /// Swing-foot trajectories and the swing legs' virtual model (eqs. 17-18).
    pub swing: SwingParams,
    /// The stance legs' torques (eq. 16).
    pub stance: StanceParams,
    /// The torso's task-space PD gains (eq. 13).
    pub torso: TorsoGains,
    /// The adaptive sliding-mode height controller (eqs. 35-39).
    pub smc: SmcParams,
    /// The force QP (eq. 15); the VMC baseline uses its weights too. By rule
    /// [`QpSettings::for_weight`] with `max_normal_force` at `(1 + r) W`: a foot may carry the
    /// robot with its heaviest load ([`crate::rules::MAX_LOAD_RATIO`] `r`), twice a trotting
    /// foot's static share, within the URDF's torque limits (the QP's torque rows).
    pub qp: QpSettings,
    /// The VMC baseline.
    pub vmc: VmcParams,
    /// The identification of the load's offset (module `balance`, CD+SMC only).
    pub balance: BalanceParams,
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
        self.balance.validate()?;
        positive("robot.max_dt", self.robot.max_dt)?;
        positive("torso.max_acceleration", self.torso.max_acceleration)?;
        positive("vmc.nominal_mass", self.vmc.nominal_mass)
    }
}

/// A gait's schedule; as [`Params::gait`], the trot's: diagonal pairs alternate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaitParams {
    /// Gait period (s). By rule `2 sqrt(l / g)` for legs of length `l`; the paper's vehicle:
    /// 0.5, the paper's.
    pub period: f64,
    /// Fraction of the period a foot is in stance. 0.5, a pure trot (above 0.5 the diagonal
    /// pairs share double-support phases).
    pub duty: f64,
    /// Phase offset of each leg (FL, FR, RL, RR), in periods. `[0, 0.5, 0.5, 0]`: FL with RR,
    /// FR with RL, FL and RR swinging first.
    pub offsets: [f64; LEGS],
    /// With contact flags: the fraction of its swing after which a foot reported on the ground
    /// counts as touched down early and is given ground force. 0.5 (mid-swing).
    pub early_touchdown: f64,
}

impl GaitParams {
    /// A pure trot of `period` seconds (the other fields as documented).
    pub fn with_period(period: f64) -> Self {
        Self { period, duty: 0.5, offsets: [0.0, 0.5, 0.5, 0.0], early_touchdown: 0.5 }
    }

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

/// Swing-foot trajectory and swing-leg virtual model. "By rule" values scale with the leg
/// length `l`, the leg's mass `m_leg` and the swing's duration `T_sw` ([`Params::for_robot`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SwingParams {
    /// Apex height of the swing foot above the line from lift-off to touchdown (m). By rule
    /// `l / 7`; the vehicle: 0.08.
    pub height: f64,
    /// Eq. 17's virtual spring on the swing foot, per world axis x, y, z (N/m). By rule
    /// `125 m_leg / (3 T_sw^2)`: 10000 for the vehicle.
    pub stiffness: [f64; 3],
    /// Eq. 17's virtual damper on the swing foot, per world axis (N s/m). By rule
    /// `5 m_leg / T_sw`: 300 for the vehicle.
    pub damping: [f64; 3],
    /// Gain of the foothold rule's velocity-error term (s). By rule a tenth of the gait
    /// period.
    pub velocity_gain: f64,
    /// Largest horizontal distance of a foothold from the point under the hip at touchdown
    /// (m). By rule `0.2 l`; the vehicle: 0.12.
    pub max_step: f64,
    /// Add the leg's own `C(q, v) v + g(q)` to eq. 18's swing torques. On.
    pub compensate_dynamics: bool,
    /// Fraction of the swing by which the foot's travel along the ground is done; the rest is
    /// the lift profile's descent alone. 0.75.
    pub travel: f64,
    /// Speed at which a foot still in the air when its stance is due reaches down from its
    /// landing point along the terrain normal (m/s). By rule `0.25 l / T`; the vehicle: 0.3.
    pub probe_speed: f64,
    /// Deepest that foot reaches below its landing point (m). By rule `l / 10`; the vehicle:
    /// 0.05.
    pub probe_depth: f64,
    /// Add the leg's inertia times the trajectory's acceleration to the swing torques
    /// ([`crate::swing::inertial_torques`]), a feed-forward beside eq. 17. On.
    pub feed_forward: bool,
    /// Damping of the least squares that turn the foot's acceleration into joint
    /// accelerations for the feed-forward (m). By rule `l / 28`; the vehicle: 0.02.
    pub feed_forward_damping: f64,
}

impl SwingParams {
    fn validate(&self) -> Result<()> {
        non_negative("swing.height", self.height)?;
        non_negative("swing.max_step", self.max_step)?;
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
    /// CD+SMC: add to eq. 14's desired moment the yaw moment (about the terrain normal) that
    /// the legs off the ground ask of the torso as they follow their trajectories, from the
    /// base rows of `M(q)` times their joint accelerations (our addition: the paper's torso
    /// model neglects the legs, and a turn's sideways swings would shake the yaw). Default on.
    pub swing_reaction: bool,
}

impl Default for StanceParams {
    fn default() -> Self {
        Self { compensate_dynamics: true, swing_reaction: true }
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
    /// Heading `k_heading` (1/s^2), our addition to eq. 13's yaw row: a spring on the error
    /// from the desired heading, which integrates the commanded yaw rate. Default 25,
    /// `k_psi^2 / 4`: critically damped with the yaw-rate loop.
    pub heading: f64,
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
            heading: 25.0,
            forward: 20.0,
            lateral: 20.0,
            max_acceleration: 3.0,
            height: [200.0, 30.0],
        }
    }
}

/// The adaptive sliding-mode height controller (eqs. 35-39). "By rule" values scale with the
/// robot's mass `m`, weight `W` and time scale `tau = sqrt(l / g)`; the paper's vehicle takes
/// section 6.2's.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SmcParams {
    /// Use it (CD+SMC, the paper's method); `false` gives eq. 13's height PD and a fixed mass,
    /// an ablation. On.
    pub enabled: bool,
    /// `lambda`, the sliding surface's slope (1/s). By rule `7.2 / tau`; the paper: 30.
    pub lambda: f64,
    /// `eta`, the switching gain (N s/m). By rule `1.72 m / tau`; the paper: 1500.
    pub eta: f64,
    /// `D`, the bound of the height disturbance (N); the boundary layer is `phi = D / eta`.
    /// By rule `0.0146 W`; the paper: 30.
    pub disturbance_bound: f64,
    /// `gamma_1`, the adaptation gain (kg s^2/m^2, so that eq. 39 gives kg/s). By rule
    /// `0.23 m / l^2`; the paper: 150.
    pub gamma: f64,
    /// The mass estimate at start and after a reset (kg): the torso model's mass (the base
    /// body's for the paper's vehicle, 150 kg).
    pub initial_mass: f64,
    /// The range `[min, max]` the estimate is clamped to (kg). By rule
    /// `[m / 10, (1 + r) m]`, up to the robot with its heaviest load
    /// ([`crate::rules::MAX_LOAD_RATIO`] `r` = 1.5); the vehicle: `[21, 525]`.
    pub mass_range: [f64; 2],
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
/// gravity compensation with a fixed mass. "By rule" values scale with the robot's mass `m`,
/// leg length `l` and `tau = sqrt(l / g)` by the vehicle's tuning (`README.md`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VmcParams {
    /// The fixed mass whose weight is compensated (kg): the whole unloaded robot's.
    pub nominal_mass: f64,
    /// Height spring and damper `[N/m, N s/m]`. By rule `[5.5 m / tau^2, 3.43 m / tau]`; the
    /// vehicle: `[20000, 3000]`.
    pub height: [f64; 2],
    /// Roll spring and damper `[N m/rad, N m s/rad]`. By rule
    /// `[3.0 m l^2 / tau^2, 0.66 m l^2 / tau]`; the vehicle: `[3500, 185]`.
    pub roll: [f64; 2],
    /// Pitch spring and damper `[N m/rad, N m s/rad]`. By rule
    /// `[8.13 m l^2 / tau^2, 2.85 m l^2 / tau]`; the vehicle: `[9500, 800]`.
    pub pitch: [f64; 2],
    /// Yaw-rate damper (N m s/rad). By rule `0.71 m l^2 / tau`; the vehicle: 200.
    pub yaw_rate: f64,
    /// Heading spring (N m/rad) on the error from the desired heading (module `heading`), our
    /// addition beside the yaw-rate damper. By rule `0.25 m l^2 / tau^2`, critically damped
    /// with that damper on the vehicle's yaw inertia; the vehicle: 292.
    pub heading: f64,
    /// Forward-speed damper (N s/m). By rule `1.14 m / tau`; the vehicle: 1000.
    pub forward: f64,
    /// Lateral-speed damper (N s/m). By rule `1.14 m / tau`; the vehicle: 1000.
    pub lateral: f64,
}

/// The robot's limits as the controller keeps them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RobotParams {
    /// Clamp torques to the model's effort limits (an infinite limit is none, 0 holds the
    /// torque at 0). Default on.
    pub clamp_torques: bool,
    /// Longest time step the sliding-mode adaptation and the desired heading integrate at
    /// once (s); a longer gap between ticks is integrated as this much. Default 0.02.
    pub max_dt: f64,
}

impl Default for RobotParams {
    fn default() -> Self {
        Self { clamp_torques: true, max_dt: 0.02 }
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
