//! Every gain and setting of both controllers, in one serde struct. The paper's values where
//! it gives them (section 6: sliding-mode parameters, gait period, height); ours, and why,
//! everywhere else.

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
        positive("vmc.nominal_mass", self.vmc.nominal_mass)
    }
}

/// The trot schedule: diagonal pairs alternate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GaitParams {
    /// Gait period (s). The paper's 0.5.
    pub period: f64,
    /// Fraction of the period a foot is in stance. 0.5: a pure trot, one diagonal pair on the
    /// ground at a time; above 0.5 all four feet share short double-support phases.
    pub duty: f64,
    /// Phase offset of each leg (FL, FR, RL, RR), in periods. `[0, 0.5, 0.5, 0]` pairs FL with
    /// RR and FR with RL; FL and RR swing first.
    pub offsets: [f64; LEGS],
}

impl Default for GaitParams {
    fn default() -> Self {
        Self { period: 0.5, duty: 0.5, offsets: [0.0, 0.5, 0.5, 0.0] }
    }
}

impl GaitParams {
    fn validate(&self) -> Result<()> {
        positive("gait.period", self.period)?;
        if !(self.duty > 0.0 && self.duty < 1.0) {
            return Err(Error::BadParameter { what: "gait.duty (in (0, 1))", value: self.duty });
        }
        Ok(())
    }
}

/// Swing-foot trajectory and swing-leg virtual model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SwingParams {
    /// Apex height of the swing foot above the line from lift-off to touchdown (m). 0.08.
    pub height: f64,
    /// Virtual spring stiffness on the foot, x y z world axes (N/m), eq. 17's `k_s`.
    /// 3000 on each axis: a natural frequency of 18 to 30 rad/s for the 3 to 9 kg the foot
    /// moves with, fast against the 0.25 s swing.
    pub stiffness: [f64; 3],
    /// Virtual damper (N s/m), eq. 17's `k_s'`. 150: a damping ratio of 0.5 to 0.8 for that
    /// mass and spring.
    pub damping: [f64; 3],
    /// Gain of the velocity-error term of the foothold rule (s). 0.05.
    pub velocity_gain: f64,
    /// Largest horizontal distance of a foothold from the point under the hip at touchdown
    /// (m). 0.12: the stance leg reaches about 0.10 m fore and aft at the nominal height.
    pub max_step: f64,
    /// Radius of the foot spheres (m): the foot centre touches down this far above the
    /// ground. 0.03, as models/vehicle.urdf.
    pub foot_radius: f64,
    /// Add the leg's own `C(q, v) v + g(q)` to the swing torques (eq. 18 plus compensation).
    pub compensate_dynamics: bool,
}

impl Default for SwingParams {
    fn default() -> Self {
        Self {
            height: 0.08,
            stiffness: [3000.0; 3],
            damping: [150.0; 3],
            velocity_gain: 0.05,
            max_step: 0.12,
            foot_radius: 0.03,
            compensate_dynamics: true,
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
        non_negative("swing.velocity_gain", self.velocity_gain)
    }
}

/// Eq. 13's gains: `[k, k']` pairs are (stiffness 1/s^2, damping 1/s); single gains are
/// velocity loops (1/s). The first of eq. 13's two `y` rows is the yaw-rate loop.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TorsoGains {
    /// Roll `[k_alpha, k_alpha']`: `[1500, 80]`, a 39 rad/s loop damped at 1. Stiff because the
    /// torso model keeps the nominal roll inertia (2.3 kg m^2) while a 60 kg load on top about
    /// triples it and raises the centre of mass: with `[150, 25]` the vehicle rolled over when
    /// the load of sim's paper_flat scenario landed.
    pub roll: [f64; 2],
    /// Pitch `[k_beta, k_beta']`: `[600, 50]`, a 24 rad/s loop damped at 1.
    pub pitch: [f64; 2],
    /// Yaw rate `k_psi`: 10.
    pub yaw_rate: f64,
    /// Forward speed `k_x`: 10 (a 0.1 s time constant).
    pub forward: f64,
    /// Lateral speed `k_y`: 10.
    pub lateral: f64,
    /// Height `[k_z, k_z']`: `[200, 30]`. Used only when the sliding-mode height controller is
    /// off ([`SmcParams::enabled`]); with it on, eq. 38's force replaces this row.
    pub height: [f64; 2],
}

impl Default for TorsoGains {
    fn default() -> Self {
        Self { roll: [1500.0, 80.0], pitch: [600.0, 50.0], yaw_rate: 10.0, forward: 10.0, lateral: 10.0, height: [200.0, 30.0] }
    }
}

/// The adaptive sliding-mode height controller (eqs. 35-39). Defaults: section 6.2.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SmcParams {
    /// Use it (CD+SMC, the paper's method). `false` gives centroidal dynamics with eq. 13's
    /// height PD and a fixed mass, an ablation.
    pub enabled: bool,
    /// `lambda` (1/s), the sliding surface's slope: 30.
    pub lambda: f64,
    /// `eta` (N s/m), the switching gain: 1500.
    pub eta: f64,
    /// `D` (N), the bound of the height disturbance: 30. The boundary layer is `phi = D / eta`.
    pub disturbance_bound: f64,
    /// `gamma_1`, the adaptation gain: 150.
    pub gamma: f64,
    /// The mass estimate at start and after a reset (kg): the torso's nominal 150.
    pub initial_mass: f64,
    /// The estimate is clamped to `[min, max]` (kg): `[20, 600]`. It can never go negative or
    /// run away, and the range holds the vehicle with any of the paper's loads.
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
            return Err(Error::BadParameter { what: "smc.initial_mass (inside mass_range)", value: self.initial_mass });
        }
        Ok(())
    }
}

/// The VMC baseline: virtual spring-dampers on the torso, in the terrain-heading frame, and
/// gravity compensation with a fixed mass.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct VmcParams {
    /// The fixed mass whose weight is compensated (kg). 210: the whole unloaded vehicle of
    /// models/vehicle.urdf, so that VMC stands at its height without a load and sags with one.
    pub nominal_mass: f64,
    /// Height spring and damper `[N/m, N s/m]`: `[20000, 3000]` (damping ratio about 0.7 for
    /// 210 kg; a 60 kg load sags it by about 3 cm).
    pub height: [f64; 2],
    /// Roll spring and damper `[N m/rad, N m s/rad]`: `[3500, 185]`, the stiffness and damping
    /// CD+SMC's roll loop has through the torso's nominal inertia (2.31 x `[1500, 80]`).
    pub roll: [f64; 2],
    /// Pitch spring and damper: `[9500, 800]` (15.9 x `[600, 50]`).
    pub pitch: [f64; 2],
    /// Yaw-rate damper (N m s/rad): 200.
    pub yaw_rate: f64,
    /// Forward-speed damper (N s/m): 1000.
    pub forward: f64,
    /// Lateral-speed damper (N s/m): 1000.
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
    /// Leg name prefixes in the controller's order: `["FL", "FR", "RL", "RR"]`.
    pub legs: [String; LEGS],
    /// Joint names after `<leg>_`, from the torso down: `["hip_roll", "hip_pitch", "knee"]`.
    pub joints: [String; 3],
    /// Foot frame name after `<leg>_`: `"foot"`.
    pub foot: String,
    /// The standing posture of a leg (hip roll, hip pitch, knee; rad), which also defines the
    /// foothold under each hip: `[0, 0.371267, -0.755545]`, the foot centres 0.657 m below
    /// the torso, i.e. the torso 0.687 m above the ground through 0.03 m feet.
    pub nominal_posture: [f64; 3],
    /// Clamp torques to the model's effort limits.
    pub clamp_torques: bool,
    /// Longest time step the sliding-mode adaptation integrates at once (s): 0.02. A longer
    /// gap between ticks (a stall) is integrated as this much.
    pub max_dt: f64,
}

impl Default for RobotParams {
    fn default() -> Self {
        Self {
            legs: ["FL", "FR", "RL", "RR"].map(String::from),
            joints: ["hip_roll", "hip_pitch", "knee"].map(String::from),
            foot: "foot".to_string(),
            nominal_posture: [0.0, 0.371267, -0.755545],
            clamp_torques: true,
            max_dt: 0.02,
        }
    }
}

fn positive(what: &'static str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 { Ok(()) } else { Err(Error::BadParameter { what, value }) }
}

fn non_negative(what: &'static str, value: f64) -> Result<()> {
    if value.is_finite() && value >= 0.0 { Ok(()) } else { Err(Error::BadParameter { what, value }) }
}
