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
    /// Gait period (s). The paper's 0.5.
    pub period: f64,
    /// Fraction of the period a foot is in stance. 0.5: a pure trot, one diagonal pair on the
    /// ground at a time; above 0.5 all four feet share short double-support phases.
    pub duty: f64,
    /// Phase offset of each leg (FL, FR, RL, RR), in periods. `[0, 0.5, 0.5, 0]` pairs FL with
    /// RR and FR with RL; FL and RR swing first.
    pub offsets: [f64; LEGS],
    /// With contact flags, a swing foot reported on the ground after this fraction of its
    /// swing has touched down early and is given ground force (in stance while it touches).
    /// 0.5: before mid-swing a contact is the lift-off's; after it, a touchdown. Feet land a
    /// few milliseconds early as a rule; left to their swing spring they pushed on the ground
    /// with forces the QP never chose.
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
    /// Apex height of the swing foot above the line from lift-off to touchdown (m). 0.08.
    pub height: f64,
    /// Virtual spring stiffness on the foot, x y z world axes (N/m), eq. 17's `k_s`: 10000
    /// on each axis, a natural frequency of 33 to 88 rad/s for the 1.3 to 9 kg the foot moves
    /// with. With the earlier 3000 and no feed-forward the foot trailed its target by
    /// centimetres and struck the ground at about 1 m/s, 10 ms before its touchdown was due
    /// (tests/closed_loop.rs on sim's paper_flat); with the feed-forward
    /// ([`Self::feed_forward`]) 3000 tracks on flat ground but lets the feet land off their
    /// footholds on the 10 degree slope of paper_slope, where the vehicle wobbled and, in one
    /// run, fell. The price of the stiffer spring is delay: the swing loop stays stable with
    /// a sensor 5 ms late, not with 10 ms (3000 took 15 ms).
    pub stiffness: [f64; 3],
    /// Virtual damper (N s/m), eq. 17's `k_s'`: 300, a damping ratio of 0.5 (9 kg) to 1.3
    /// (1.3 kg) with that spring; `b dt / m` stays below 0.25 at the 1 ms control period.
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
    /// Fraction of the swing by which the foot's travel along the ground is done; the rest
    /// is the lift profile's descent alone. 0.75: with the travel spread over the whole
    /// swing the foot still moved forward at 0.5 to 0.7 m/s in the last centimetre above the
    /// ground, so a touchdown a few milliseconds early (the usual case) was a sliding impact
    /// that braked the vehicle by about 50 N on average and bounced feet off the slope of
    /// sim's paper_slope. Done by 75 %, the foot comes down on its foothold at rest along
    /// the ground.
    pub travel: f64,
    /// A foot still in the air when its stance is due (a late touchdown, e.g. a foothold
    /// planned on the estimated terrain plane above the real ground) reaches down from its
    /// landing point along the terrain normal at this speed (m/s): 0.3. Without it such a
    /// foot hovered at its landing point, and the diagonal pair was left with one foot.
    pub probe_speed: f64,
    /// ... to at most this depth below its landing point (m): 0.05.
    pub probe_depth: f64,
    /// Add the leg's inertia times the trajectory's acceleration to the swing torques
    /// ([`crate::swing::inertial_torques`]): a computed-torque feed-forward to eq. 17's
    /// spring-damper, which alone must lag a target that accelerates at up to 50 m/s^2 (the
    /// stride at 0.8 m/s). Default on; off, the vehicle fell 1.4 s after the 60 kg load landed
    /// on sim's paper_flat (tests/closed_loop.rs' protocol).
    pub feed_forward: bool,
    /// Damping of the least squares that turn the foot's acceleration into joint
    /// accelerations for the feed-forward (m): 0.02.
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
    /// Add the leg's own `C(q, v) v + g(q)` (the leg rows of eq. 6: `tau_* = H_*1 q1'' +
    /// H_** q*'' + C_* q' + tau_g* - J_*^T f_c`, without the acceleration terms) to eq. 16's
    /// `-J^T f`, so that the foot pushes on the ground with the force the QP chose and the
    /// leg's own weight is carried by its joints. Default on. Off, each stance foot pushes
    /// with the QP's force plus part of its leg's weight, so the mass estimate settles under
    /// the whole vehicle's (200 kg for 210 and 258 for 270 on sim's paper_flat, 201 for 240
    /// on paper_slope; 192 for 210 with the swing defaults before this one), and VMC, whose
    /// fixed mass is the whole vehicle's, stood 5 to 10 mm high.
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
    /// Roll `[k_alpha, k_alpha']`: `[1500, 80]`, a 39 rad/s loop damped at 1. Stiff because the
    /// torso model keeps the nominal roll inertia (2.3 kg m^2) while a 60 kg load on top about
    /// triples it and raises the centre of mass: with `[150, 25]` the vehicle rolled over when
    /// the load of sim's paper_flat scenario landed.
    pub roll: [f64; 2],
    /// Pitch `[k_beta, k_beta']`: `[600, 50]`, a 24 rad/s loop damped at 1.
    pub pitch: [f64; 2],
    /// Yaw rate `k_psi`: 10.
    pub yaw_rate: f64,
    /// Forward speed `k_x`: 20 (a 0.05 s time constant). Eq. 13 is proportional only, so the
    /// mean speed settles where the force asked, times the share of it the QP delivers,
    /// balances what the touchdowns take. The share is low: a diagonal pair cannot make a
    /// moment about its diagonal, a horizontal force at the feet has one through the torso's
    /// height, and the weights `S` trade about 40 % of a forward force and 70 % of a lateral
    /// one away. The gain does little for the mean speeds (0.78 of 0.8 m/s on sim's
    /// paper_flat with 10, 20 or 40); it steadies the torso on the 10 degree slope of
    /// paper_slope, where with 10 the height wandered by up to 12 mm (2.6 mm with 20).
    pub forward: f64,
    /// Lateral speed `k_y`: 20 (see `forward`): -0.18 of -0.2 m/s on sim's paper_flat.
    pub lateral: f64,
    /// Largest acceleration along the ground the speed loops ask for (m/s^2): 3, below the
    /// 4.2 m/s^2 the friction pyramid allows (`mu / sqrt(2) g` with the QP's `mu` = 0.6). A
    /// speed command stepped from 0 to 0.5 m/s otherwise asks 10 m/s^2 of the speed loops:
    /// the QP clips it at the pyramids and the torso pitches by 0.05 rad.
    pub max_acceleration: f64,
    /// Height `[k_z, k_z']`: `[200, 30]`. Used only when the sliding-mode height controller is
    /// off ([`SmcParams::enabled`]); with it on, eq. 38's force replaces this row.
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
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(Error::BadParameter { what, value })
    }
}
