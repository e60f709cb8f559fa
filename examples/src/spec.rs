//! What one run is: the controller, the ground, the command, the loads and pushes, the
//! sliding-mode parameters and the length, checked before anything runs, and turned into a
//! `sim::Scenario` and `controller::Params`.

use std::fmt;

use controller::{ControllerKind, Params};
use serde::Serialize;

/// The desired torso height of the paper (m).
pub const PAPER_HEIGHT: f64 = 0.687;

/// How far the load falls before it lands (m): it is released this far above the torso's top
/// face, `sqrt(2 h / g)` = 0.20 s before its landing time.
pub const DROP_HEIGHT: f64 = 0.2;

/// The load box of the paper scenarios (m): the torso's top face is 1.1 x 0.35 m.
pub const LOAD_SIZE: [f64; 3] = [0.6, 0.3, 0.2];

/// Where a slope begins: this far ahead of the torso's start (m), a flat run-up of 1.5 m for
/// the front feet.
pub const SLOPE_START: f64 = 2.0;

/// The errors and the settle times ignore the first second: the start-up transient, while the
/// vehicle goes from standing to trotting and the mass estimate leaves its initial 150 kg.
pub const TRANSIENT: f64 = 1.0;

/// Ranges of the inputs (checked before a run).
pub mod limits {
    /// Largest load (kg): with the 210 kg vehicle the mass estimate's range (20..600 kg) and the
    /// knees' effort limits still hold it.
    pub const MAX_LOAD: f64 = 300.0;
    /// Largest slope (degrees, either way).
    pub const MAX_SLOPE_DEG: f64 = 30.0;
    /// Largest forward speed (m/s, either way).
    pub const MAX_VX: f64 = 2.0;
    /// Largest lateral speed (m/s, either way).
    pub const MAX_VY: f64 = 1.0;
    /// Torso height range (m): the legs reach 0.73 m fully stretched.
    pub const HEIGHT: [f64; 2] = [0.45, 0.72];
    /// Largest push (N, either way).
    pub const MAX_PUSH: f64 = 3000.0;
    /// Longest run (s).
    pub const MAX_DURATION: f64 = 600.0;
}

/// The ground.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub enum Ground {
    /// Flat ground.
    Flat,
    /// A flat run-up of [`SLOPE_START`] m, then a slope rising at this many degrees (falling if
    /// negative).
    Slope(f64),
}

impl Ground {
    /// The slope angle (rad), 0 on flat ground.
    pub fn angle(self) -> f64 {
        match self {
            Ground::Flat => 0.0,
            Ground::Slope(deg) => deg.to_radians(),
        }
    }

    /// The plant's terrain.
    pub fn terrain(self) -> sim::Terrain {
        match self {
            Ground::Slope(deg) if deg != 0.0 => {
                sim::Terrain::FlatThenSlope { start: SLOPE_START, angle: deg.to_radians() }
            }
            _ => sim::Terrain::Flat { height: 0.0 },
        }
    }
}

impl fmt::Display for Ground {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Ground::Flat => f.write_str("flat"),
            Ground::Slope(deg) => write!(f, "slope:{deg}"),
        }
    }
}

/// A load of `mass` kg that lands on the torso at `t0` and is lifted off at `t1` (a `t1` past
/// the end of the run: it stays).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Load {
    /// Mass (kg).
    pub mass: f64,
    /// Landing time (s).
    pub t0: f64,
    /// Lift-off time (s).
    pub t1: f64,
}

/// A lateral push of `force` N (world y, the vehicle's left at the start; negative: to the
/// right) on the torso's centre from `t0` to `t1`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Push {
    /// Force (N).
    pub force: f64,
    /// Start (s).
    pub t0: f64,
    /// End (s).
    pub t1: f64,
}

/// The commanded speeds over time.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub enum Profile {
    /// The command from the start (the vehicle starts trotting at once).
    Constant,
    /// Section 6.1's "increases first and then remains the same and finally decreases": from 0
    /// to the command over `[0, up]`, held, and back to 0 over `[down, end]` (s).
    Trapezoid {
        /// End of the ramp up (s).
        up: f64,
        /// Start of the ramp down (s).
        down: f64,
        /// End of the ramp down (s).
        end: f64,
    },
}

/// The sliding-mode parameters asked for on the command line; `None` keeps
/// `Params::default()`'s.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct SmcOverrides {
    /// `lambda` (1/s).
    pub lambda: Option<f64>,
    /// `eta` (N s/m).
    pub eta: Option<f64>,
    /// `D` (N).
    pub d: Option<f64>,
    /// `gamma_1`.
    pub gamma1: Option<f64>,
}

/// One run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunSpec {
    /// A name for the run (file names, legends).
    pub name: String,
    /// The controller.
    pub controller: ControllerKind,
    /// The ground.
    pub ground: Ground,
    /// Forward speed command (m/s).
    pub vx: f64,
    /// Lateral speed command (m/s).
    pub vy: f64,
    /// How the speed command is applied over time.
    pub profile: Profile,
    /// Desired torso height (m).
    pub height: f64,
    /// Loads, in time order, not overlapping.
    pub loads: Vec<Load>,
    /// Lateral pushes.
    pub pushes: Vec<Push>,
    /// Sliding-mode parameters.
    pub smc: SmcOverrides,
    /// Simulated time (s).
    pub duration: f64,
    /// Seed of the sensor noise.
    pub seed: u64,
    /// Sensor noise scale: 0 is a perfect sensor, 1 the levels of [`noise_levels`].
    pub noise: f64,
    /// The plant stops the run as diverged when the kinetic energy exceeds that of everything
    /// moving at this speed (m/s); the plant's default is 50.
    pub divergence_speed: f64,
}

impl Default for RunSpec {
    /// The paper's flat-ground experiment (section 6.3): CD+SMC at 0.8 m/s forward and -0.2
    /// m/s lateral, 0.687 m, a 60 kg load from 5 to 8 s, 12 s.
    fn default() -> Self {
        RunSpec {
            name: "run".into(),
            controller: ControllerKind::CentroidalSmc,
            ground: Ground::Flat,
            vx: 0.8,
            vy: -0.2,
            profile: Profile::Constant,
            height: PAPER_HEIGHT,
            loads: vec![Load { mass: 60.0, t0: 5.0, t1: 8.0 }],
            pushes: Vec::new(),
            smc: SmcOverrides::default(),
            duration: 12.0,
            seed: 0,
            noise: 0.0,
            divergence_speed: sim::Integration::default().divergence_speed,
        }
    }
}

/// Bad input: the flag (or field) and what is wrong with it.
#[derive(Clone, Debug, PartialEq)]
pub struct SpecError {
    /// The culprit, e.g. `--load 60@8-5`.
    pub culprit: String,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for SpecError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.culprit, self.message)
    }
}

impl std::error::Error for SpecError {}

fn bad(culprit: impl Into<String>, message: impl Into<String>) -> SpecError {
    SpecError { culprit: culprit.into(), message: message.into() }
}

/// Parses `--terrain`: `flat` or `slope:DEG`.
pub fn parse_ground(text: &str) -> Result<Ground, String> {
    if text == "flat" {
        return Ok(Ground::Flat);
    }
    let Some(deg) = text.strip_prefix("slope:") else {
        return Err(format!("'{text}' is neither `flat` nor `slope:DEG` (e.g. slope:10)"));
    };
    let deg: f64 =
        deg.parse().map_err(|_| format!("'{deg}' in '{text}' is not a number of degrees"))?;
    if !(deg.is_finite() && deg.abs() <= limits::MAX_SLOPE_DEG) {
        return Err(format!(
            "a slope of {deg} degrees is out of range: at most {} degrees either way",
            limits::MAX_SLOPE_DEG
        ));
    }
    Ok(if deg == 0.0 { Ground::Flat } else { Ground::Slope(deg) })
}

/// Parses `VALUE@T0-T1` into its three numbers.
fn parse_window(text: &str, unit: &str) -> Result<(f64, f64, f64), String> {
    let form = || format!("'{text}' is not of the form {unit}@T0-T1 (e.g. 60@5-8)");
    let (value, window) = text.split_once('@').ok_or_else(form)?;
    let (t0, t1) = window.split_once('-').ok_or_else(form)?;
    let number = |s: &str| s.trim().parse::<f64>().ok().filter(|x| x.is_finite());
    match (number(value), number(t0), number(t1)) {
        (Some(v), Some(a), Some(b)) => Ok((v, a, b)),
        _ => Err(form()),
    }
}

/// Parses `--load KG@T0-T1` (the ranges are checked by [`RunSpec::validate`]).
pub fn parse_load(text: &str) -> Result<Load, String> {
    let (mass, t0, t1) = parse_window(text, "KG")?;
    Ok(Load { mass, t0, t1 })
}

/// Parses `--push NEWTONS@T0-T1`.
pub fn parse_push(text: &str) -> Result<Push, String> {
    let (force, t0, t1) = parse_window(text, "NEWTONS")?;
    Ok(Push { force, t0, t1 })
}

impl RunSpec {
    /// Checks every value; the error names the flag.
    pub fn validate(&self) -> Result<(), SpecError> {
        let d = self.duration;
        if !(d.is_finite() && d > 0.0 && d <= limits::MAX_DURATION) {
            return Err(bad(
                format!("--duration {d}"),
                format!("must be more than 0 s and at most {} s", limits::MAX_DURATION),
            ));
        }
        if let Ground::Slope(deg) = self.ground
            && !(deg.is_finite() && deg.abs() <= limits::MAX_SLOPE_DEG)
        {
            return Err(bad(
                format!("--terrain slope:{deg}"),
                format!("at most {} degrees either way", limits::MAX_SLOPE_DEG),
            ));
        }
        let range = |flag: &str, x: f64, low: f64, high: f64, unit: &str| {
            if x.is_finite() && (low..=high).contains(&x) {
                Ok(())
            } else {
                Err(bad(format!("{flag} {x}"), format!("must be between {low} and {high} {unit}")))
            }
        };
        range("--vx", self.vx, -limits::MAX_VX, limits::MAX_VX, "m/s")?;
        range("--vy", self.vy, -limits::MAX_VY, limits::MAX_VY, "m/s")?;
        range("--height", self.height, limits::HEIGHT[0], limits::HEIGHT[1], "m")?;
        self.validate_loads()?;
        for p in &self.pushes {
            let flag = format!("--push {}@{}-{}", p.force, p.t0, p.t1);
            if !(p.force.is_finite() && p.force.abs() <= limits::MAX_PUSH) {
                return Err(bad(
                    flag,
                    format!("the force must be at most {} N either way", limits::MAX_PUSH),
                ));
            }
            if !(p.t0 >= 0.0 && p.t1 > p.t0) {
                return Err(bad(flag, "needs 0 <= T0 < T1"));
            }
            if p.t0 >= d {
                return Err(bad(flag, format!("starts at or after the end of the run ({d} s)")));
            }
        }
        let positive = |flag: &str, x: Option<f64>, zero_ok: bool| match x {
            Some(x) if !(x.is_finite() && (x > 0.0 || (zero_ok && x == 0.0)) && x <= 1e6) => {
                Err(bad(
                    format!("{flag} {x}"),
                    if zero_ok {
                        "must be between 0 and 1e6"
                    } else {
                        "must be positive and at most 1e6"
                    },
                ))
            }
            _ => Ok(()),
        };
        positive("--lambda", self.smc.lambda, false)?;
        positive("--eta", self.smc.eta, false)?;
        positive("--d", self.smc.d, false)?;
        positive("--gamma1", self.smc.gamma1, true)?;
        if !(self.divergence_speed.is_finite()
            && self.divergence_speed > 0.0
            && self.divergence_speed <= 1e3)
        {
            return Err(bad(
                format!("--divergence-speed {}", self.divergence_speed),
                "must be more than 0 and at most 1000 m/s",
            ));
        }
        if !(self.noise.is_finite() && (0.0..=10.0).contains(&self.noise)) {
            return Err(bad(format!("--noise {}", self.noise), "must be between 0 and 10"));
        }
        // What the controller itself refuses, said with the flag's name.
        self.params().validate().map_err(|e| bad("the sliding-mode parameters", e.to_string()))?;
        Ok(())
    }

    fn validate_loads(&self) -> Result<(), SpecError> {
        let mut loads = self.loads.clone();
        loads.sort_by(|a, b| a.t0.total_cmp(&b.t0));
        let flag = |l: &Load| format!("--load {}@{}-{}", l.mass, l.t0, l.t1);
        for l in &loads {
            if !(l.mass > 0.0 && l.mass <= limits::MAX_LOAD) {
                return Err(bad(
                    flag(l),
                    format!("the mass must be more than 0 kg and at most {} kg", limits::MAX_LOAD),
                ));
            }
            if !(l.t0 >= 0.0 && l.t1 > l.t0) {
                return Err(bad(flag(l), "needs 0 <= T0 < T1"));
            }
            if l.t0 >= self.duration {
                return Err(bad(
                    flag(l),
                    format!("lands at or after the end of the run ({} s)", self.duration),
                ));
            }
        }
        for pair in loads.windows(2) {
            // The first must be lifted (and carried clear for 0.5 s) before the next lands.
            if pair[1].t0 < pair[0].t1 + 0.5 {
                return Err(bad(
                    format!("{} and {}", flag(&pair[0]), flag(&pair[1])),
                    "the loads overlap: one must have left (and been carried clear for 0.5 s) before the next lands",
                ));
            }
        }
        Ok(())
    }

    /// The controller's parameters: `Params::default()` with the sliding-mode overrides.
    pub fn params(&self) -> Params {
        let mut p = Params::default();
        let s = &self.smc;
        if let Some(x) = s.lambda {
            p.smc.lambda = x;
        }
        if let Some(x) = s.eta {
            p.smc.eta = x;
        }
        if let Some(x) = s.d {
            p.smc.disturbance_bound = x;
        }
        if let Some(x) = s.gamma1 {
            p.smc.gamma = x;
        }
        p
    }

    /// The loads in time order.
    pub fn loads_in_order(&self) -> Vec<Load> {
        let mut loads = self.loads.clone();
        loads.sort_by(|a, b| a.t0.total_cmp(&b.t0));
        loads
    }

    /// The times the mass on the vehicle changes within the run: landings and lift-offs.
    pub fn load_changes(&self) -> Vec<f64> {
        let mut t: Vec<f64> =
            self.loads.iter().flat_map(|l| [l.t0, l.t1]).filter(|t| *t < self.duration).collect();
        t.sort_by(f64::total_cmp);
        t
    }

    /// The plant's scenario: the terrain, the loads (released [`DROP_HEIGHT`] above the torso
    /// so that they land at `t0`, or lower when `t0` is too early for that), the pushes and
    /// the sensor.
    pub fn scenario(&self) -> sim::Scenario {
        let g = 9.81;
        let mut events = Vec::new();
        for l in self.loads_in_order() {
            let drop_height = DROP_HEIGHT.min(0.5 * g * l.t0 * l.t0);
            let fall = (2.0 * drop_height / g).sqrt();
            events.push(sim::Event::LoadDrop(sim::LoadDrop {
                time: (l.t0 - fall).max(0.0),
                mass: l.mass,
                size: LOAD_SIZE,
                drop_height,
                offset: [0.0, 0.0],
                yaw: 0.0,
                velocity: None,
            }));
            if l.t1 < self.duration {
                events.push(sim::Event::LoadRemoval(sim::LoadRemoval {
                    time: l.t1,
                    lift_speed: 1.0,
                    lift_duration: 0.5,
                }));
            }
        }
        for p in &self.pushes {
            events.push(sim::Event::Push(sim::Push {
                time: p.t0,
                duration: p.t1.min(self.duration) - p.t0,
                force: [0.0, p.force, 0.0],
                point: [0.0; 3],
            }));
        }
        let mut sensor = sim::SensorModel { seed: self.seed, ..sim::SensorModel::default() };
        sensor.noise = noise_levels(self.noise);
        let integration = sim::Integration {
            divergence_speed: self.divergence_speed,
            ..sim::Integration::default()
        };
        sim::Scenario {
            terrain: self.ground.terrain(),
            events,
            sensor,
            integration,
            ..sim::Scenario::default()
        }
    }

    /// The speed command at `t`: (forward, lateral).
    pub fn speed_at(&self, t: f64) -> (f64, f64) {
        let s = match self.profile {
            Profile::Constant => 1.0,
            Profile::Trapezoid { up, down, end } => {
                if t < up {
                    t / up
                } else if t < down {
                    1.0
                } else {
                    ((end - t) / (end - down)).clamp(0.0, 1.0)
                }
            }
        };
        (s * self.vx, s * self.vy)
    }
}

/// Sensor noise at scale `k`: `k` times 1 mm and 1 mrad on the base pose, 5 mm/s and 5 mrad/s
/// on its twist, 0.5 mrad and 5 mrad/s on the joints.
pub fn noise_levels(k: f64) -> sim::Noise {
    sim::Noise {
        base_position: 1e-3 * k,
        base_orientation: 1e-3 * k,
        base_linear_velocity: 5e-3 * k,
        base_angular_velocity: 5e-3 * k,
        joint_position: 5e-4 * k,
        joint_velocity: 5e-3 * k,
    }
}
