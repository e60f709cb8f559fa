//! What one run is: the controller, the ground, the command, the loads and pushes, the
//! sliding-mode parameters and the length, checked before anything runs, and turned into a
//! `sim::Scenario` and `controller::Params`.

use std::fmt;

use closed_loop::loads;
pub use closed_loop::loads::Load;
pub use closed_loop::{StateSource, TerrainSource};
use controller::models::Description;
use controller::{ControllerKind, Gait, Params};
use serde::Serialize;

/// Where a slope begins: this far ahead of the torso's start (m), a flat run-up of 1.5 m for
/// the front feet.
pub const SLOPE_START: f64 = 2.0;

/// The errors and the settle times ignore the first second: the start-up transient, while the
/// robot goes from standing to trotting and the mass estimate leaves its initial value.
pub const TRANSIENT: f64 = 1.0;

/// Ranges of the inputs (checked before a run), absolute or relative to the robot.
pub mod limits {
    /// Largest load, as a multiple of the robot's mass: the one the controller's rules
    /// provision for (its mass estimate's range and its feet's force bound).
    pub const MAX_LOAD_RATIO: f64 = controller::rules::MAX_LOAD_RATIO;
    /// Largest slope (degrees, either way).
    pub const MAX_SLOPE_DEG: f64 = 30.0;
    /// Highest step (m).
    pub const MAX_STEP: f64 = 0.5;
    /// Largest amplitude of a rough field (m).
    pub const MAX_ROUGH: f64 = 0.2;
    /// Farthest a step may stand from the start (m).
    pub const MAX_TERRAIN_X: f64 = 1000.0;
    /// Largest forward speed (m/s, either way).
    pub const MAX_VX: f64 = 2.0;
    /// Largest lateral speed (m/s, either way).
    pub const MAX_VY: f64 = 1.0;
    /// Largest yaw rate (rad/s, either way): a turn on the spot in about 3 s.
    pub const MAX_YAW_RATE: f64 = 2.0;
    /// Torso height range, as fractions of the robot's standing height: from a deep crouch to
    /// nearly straight legs (the paper's vehicle: 0.45 to 0.72 m).
    pub const HEIGHT_RATIO: [f64; 2] = [0.65, 1.05];
    /// Largest push, as a multiple of the robot's weight (either way).
    pub const MAX_PUSH_RATIO: f64 = 1.5;
    /// Longest run (s).
    pub const MAX_DURATION: f64 = 600.0;
}

/// The ground.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub enum Ground {
    /// Flat ground.
    Flat,
    /// A flat run-up of [`SLOPE_START`] m, then a slope rising at this many degrees (falling if
    /// negative).
    Slope(f64),
    /// Flat ground with steps across the path, in increasing x: each raises the ground by its
    /// height from its x on.
    Steps(Vec<sim::Step>),
    /// A flat run-up of [`SLOPE_START`] m, then a rough field of this amplitude (m), in cells
    /// of [`ROUGH_CELL`] m, seeded by the run's seed.
    Rough(f64),
}

/// The side of a rough field's cells (m): bumps about a stride long for the paper's vehicle.
pub const ROUGH_CELL: f64 = 0.5;

impl Ground {
    /// The slope angle (rad), 0 on flat ground.
    pub fn angle(&self) -> f64 {
        match self {
            Ground::Slope(deg) => deg.to_radians(),
            _ => 0.0,
        }
    }

    /// The plant's terrain; `seed` draws a rough field.
    pub fn terrain(&self, seed: u64) -> sim::Terrain {
        match self {
            Ground::Slope(deg) if *deg != 0.0 => {
                sim::Terrain::FlatThenSlope { start: SLOPE_START, angle: deg.to_radians() }
            }
            Ground::Steps(steps) => sim::Terrain::Steps { steps: steps.clone() },
            Ground::Rough(amplitude) => sim::Terrain::Rough {
                amplitude: *amplitude,
                cell: ROUGH_CELL,
                start: SLOPE_START,
                seed,
            },
            _ => sim::Terrain::Flat { height: 0.0 },
        }
    }

    /// The ground of the `--terrain` flags given: one of `flat`, `slope:DEG` or `rough:AMP`,
    /// or any number of `steps:H@X`.
    pub fn of(parts: &[Ground]) -> Result<Ground, SpecError> {
        let steps: Vec<sim::Step> = parts
            .iter()
            .flat_map(|p| match p {
                Ground::Steps(s) => s.clone(),
                _ => Vec::new(),
            })
            .collect();
        match parts {
            [] => Ok(Ground::Flat),
            [one] => Ok(one.clone()),
            _ if steps.len() == parts.len() => {
                let mut steps = steps;
                steps.sort_by(|a, b| a.x.total_cmp(&b.x));
                if let Some(pair) = steps.windows(2).find(|w| w[0].x == w[1].x) {
                    return Err(bad(
                        format!("--terrain steps:..@{}", pair[0].x),
                        "two steps at the same x",
                    ));
                }
                Ok(Ground::Steps(steps))
            }
            _ => Err(bad(
                format!(
                    "--terrain {}",
                    parts.iter().map(|p| p.to_string()).collect::<Vec<_>>().join(" --terrain ")
                ),
                "only steps:H@X may be given more than once, and not beside flat, slope or rough",
            )),
        }
    }
}

impl fmt::Display for Ground {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Ground::Flat => f.write_str("flat"),
            Ground::Slope(deg) => write!(f, "slope:{deg}"),
            Ground::Steps(steps) => {
                let each: Vec<String> =
                    steps.iter().map(|s| format!("steps:{}@{}", s.height, s.x)).collect();
                f.write_str(&each.join(" "))
            }
            Ground::Rough(amplitude) => write!(f, "rough:{amplitude}"),
        }
    }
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

/// The commanded speeds and yaw rate over time.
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

/// A change of gait during a run: from `time` (s) on, `gait` is commanded.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct GaitChange {
    /// The gait commanded from `time` on.
    pub gait: Gait,
    /// When (s).
    pub time: f64,
}

/// The sliding-mode parameters asked for on the command line; `None` keeps the robot's
/// (`Params::for_robot`).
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
    /// The robot.
    pub robot: Description,
    /// The controller.
    pub controller: ControllerKind,
    /// The ground.
    pub ground: Ground,
    /// Forward speed command (m/s).
    pub vx: f64,
    /// Lateral speed command (m/s).
    pub vy: f64,
    /// Yaw rate command (rad/s, positive counter-clockwise seen from above).
    pub yaw_rate: f64,
    /// How the speed and yaw-rate commands are applied over time.
    pub profile: Profile,
    /// The gait commanded from the start.
    pub gait: Gait,
    /// Changes of gait, in time order (the controller finishes the swings in progress, then
    /// starts the new gait with all four feet down).
    pub gait_changes: Vec<GaitChange>,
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
    /// Where the controller's state comes from: the plant's (the paper's simulation had
    /// perfect state) or the robot's own estimator.
    pub estimator: StateSource,
    /// Where the controller's terrain comes from: the plant's ground as a map, or the footholds
    /// of the robot's own estimate (with [`StateSource::Estimator`] only).
    pub terrain_estimate: TerrainSource,
    /// The IMU's noise and bias random walk, in multiples of the plant's defaults.
    pub imu_noise: f64,
    /// The sensors' delay (control periods).
    pub delay_ticks: usize,
    /// The plant stops the run as diverged when the kinetic energy exceeds that of everything
    /// moving at this speed (m/s); the plant's default is 50.
    pub divergence_speed: f64,
}

impl Default for RunSpec {
    /// The paper's flat-ground experiment (section 6.3): the paper's vehicle under CD+SMC at
    /// 0.8 m/s forward and -0.2 m/s lateral, 0.687 m, a 60 kg load from 5 to 8 s, 12 s.
    fn default() -> Self {
        let robot = Description::builtin("vehicle").expect("the vehicle's description is built in");
        RunSpec {
            name: "run".into(),
            height: robot.standing_height,
            robot,
            controller: ControllerKind::CentroidalSmc,
            ground: Ground::Flat,
            vx: 0.8,
            vy: -0.2,
            yaw_rate: 0.0,
            profile: Profile::Constant,
            gait: Gait::Trot,
            gait_changes: Vec::new(),
            loads: vec![Load { mass: 60.0, t0: 5.0, t1: 8.0, offset: [0.0; 2] }],
            pushes: Vec::new(),
            smc: SmcOverrides::default(),
            duration: 12.0,
            seed: 0,
            noise: 0.0,
            estimator: StateSource::Truth,
            terrain_estimate: TerrainSource::Map,
            imu_noise: 1.0,
            delay_ticks: 0,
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

/// Parses one `--terrain`: `flat`, `slope:DEG`, `steps:H@X` or `rough:AMP` (their ranges, of
/// [`limits`], are checked by [`RunSpec::validate`]).
pub fn parse_ground(text: &str) -> Result<Ground, String> {
    if text == "flat" {
        return Ok(Ground::Flat);
    }
    let number = |s: &str, what: &str| {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| format!("'{s}' in '{text}' is not a finite number of {what}"))
    };
    if let Some(deg) = text.strip_prefix("slope:") {
        let deg = number(deg, "degrees")?;
        return Ok(if deg == 0.0 { Ground::Flat } else { Ground::Slope(deg) });
    }
    if let Some(step) = text.strip_prefix("steps:") {
        let (height, x) = step
            .split_once('@')
            .ok_or_else(|| format!("'{text}' is not of the form steps:H@X (e.g. steps:0.08@2)"))?;
        let (height, x) = (number(height, "metres")?, number(x, "metres")?);
        return Ok(Ground::Steps(vec![sim::Step { x, height }]));
    }
    if let Some(amplitude) = text.strip_prefix("rough:") {
        let amplitude = number(amplitude, "metres")?;
        return Ok(Ground::Rough(amplitude));
    }
    Err(format!(
        "'{text}' is none of `flat`, `slope:DEG` (e.g. slope:10), `steps:H@X` (e.g. steps:0.08@2) \
         and `rough:AMP` (e.g. rough:0.03)"
    ))
}

/// Parses `--gait`: one of [`Gait::ALL`]'s names.
pub fn parse_gait(text: &str) -> Result<Gait, String> {
    Gait::from_name(text).ok_or_else(|| {
        let names: Vec<&str> = Gait::ALL.iter().map(|g| g.name()).collect();
        format!("'{text}' is not a gait: one of {}", names.join(", "))
    })
}

/// Parses `--gait-change GAIT@T` (the time is checked by [`RunSpec::validate`]).
pub fn parse_gait_change(text: &str) -> Result<GaitChange, String> {
    let form = || format!("'{text}' is not of the form GAIT@T (e.g. walk@4)");
    let (gait, time) = text.split_once('@').ok_or_else(form)?;
    let time = time.trim().parse::<f64>().ok().filter(|t| t.is_finite()).ok_or_else(form)?;
    Ok(GaitChange { gait: parse_gait(gait)?, time })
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

/// Parses `--load KG@T0-T1[:DX,DY]` (the ranges are checked by [`RunSpec::validate`]).
pub fn parse_load(text: &str) -> Result<Load, String> {
    let (window, offset) = match text.split_once(':') {
        None => (text, [0.0; 2]),
        Some((window, offset)) => {
            let form = || format!("'{offset}' in '{text}' is not of the form DX,DY (e.g. 0.15,0)");
            let (dx, dy) = offset.split_once(',').ok_or_else(form)?;
            let number = |s: &str| s.trim().parse::<f64>().ok().filter(|x| x.is_finite());
            match (number(dx), number(dy)) {
                (Some(dx), Some(dy)) => (window, [dx, dy]),
                _ => return Err(form()),
            }
        }
    };
    let (mass, t0, t1) = parse_window(window, "KG")?;
    Ok(Load { mass, t0, t1, offset })
}

/// Parses `--push NEWTONS@T0-T1`.
pub fn parse_push(text: &str) -> Result<Push, String> {
    let (force, t0, t1) = parse_window(text, "NEWTONS")?;
    Ok(Push { force, t0, t1 })
}

impl RunSpec {
    /// Checks every value; the error names the flag.
    pub fn validate(&self) -> Result<(), SpecError> {
        self.robot
            .model()
            .map_err(|e| bad(format!("--robot {}", self.robot.name), e.to_string()))?;
        let d = self.duration;
        if !(d.is_finite() && d > 0.0 && d <= limits::MAX_DURATION) {
            return Err(bad(
                format!("--duration {d}"),
                format!("must be more than 0 s and at most {} s", limits::MAX_DURATION),
            ));
        }
        self.validate_ground()?;
        let range = |flag: &str, x: f64, low: f64, high: f64, unit: &str| {
            if x.is_finite() && (low..=high).contains(&x) {
                Ok(())
            } else {
                Err(bad(format!("{flag} {x}"), format!("must be between {low} and {high} {unit}")))
            }
        };
        range("--vx", self.vx, -limits::MAX_VX, limits::MAX_VX, "m/s")?;
        range("--vy", self.vy, -limits::MAX_VY, limits::MAX_VY, "m/s")?;
        let max_yaw_rate = limits::MAX_YAW_RATE;
        range("--yaw-rate", self.yaw_rate, -max_yaw_rate, max_yaw_rate, "rad/s")?;
        // To the millimetre, as the message shows them.
        let [low, high] =
            limits::HEIGHT_RATIO.map(|r| (r * self.robot.standing_height * 1e3).round() / 1e3);
        range("--height", self.height, low, high, "m")?;
        self.validate_loads()?;
        self.validate_gait_changes()?;
        for p in &self.pushes {
            let flag = format!("--push {}@{}-{}", p.force, p.t0, p.t1);
            let max = limits::MAX_PUSH_RATIO * self.robot_mass() * 9.81;
            if !(p.force.is_finite() && p.force.abs() <= max) {
                return Err(bad(
                    flag,
                    format!(
                        "the force must be at most {max:.0} N either way ({} times the robot's weight)",
                        limits::MAX_PUSH_RATIO
                    ),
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
        if self.terrain_estimate == TerrainSource::Footholds
            && self.estimator != StateSource::Estimator
        {
            return Err(bad(
                "--terrain-estimate footholds",
                "the footholds are the estimator's: it needs --estimator kf",
            ));
        }
        if self.delay_ticks > 100 {
            return Err(bad(format!("--delay-ticks {}", self.delay_ticks), "must be at most 100"));
        }
        if !(self.imu_noise.is_finite() && (0.0..=10.0).contains(&self.imu_noise)) {
            return Err(bad(format!("--imu-noise {}", self.imu_noise), "must be between 0 and 10"));
        }
        // What the controller itself refuses, said with the flag's name.
        self.params()?.validate().map_err(|e| bad("the sliding-mode parameters", e.to_string()))?;
        Ok(())
    }

    fn validate_gait_changes(&self) -> Result<(), SpecError> {
        let mut last = 0.0;
        for c in &self.gait_changes {
            let flag = format!("--gait-change {}@{}", c.gait, c.time);
            if !(c.time.is_finite() && c.time > last && c.time < self.duration) {
                return Err(bad(
                    flag,
                    format!(
                        "the time must be after 0 s and the change before it ({last} s) and before the end of the run ({} s)",
                        self.duration
                    ),
                ));
            }
            last = c.time;
        }
        Ok(())
    }

    /// The ground's ranges ([`limits`]), naming the `--terrain` at fault.
    fn validate_ground(&self) -> Result<(), SpecError> {
        let out_of_range =
            |part: String, message: String| Err(bad(format!("--terrain {part}"), message));
        match &self.ground {
            Ground::Flat => Ok(()),
            Ground::Slope(deg) if !(deg.is_finite() && deg.abs() <= limits::MAX_SLOPE_DEG) => {
                out_of_range(
                    self.ground.to_string(),
                    format!("a slope of at most {} degrees either way", limits::MAX_SLOPE_DEG),
                )
            }
            Ground::Slope(_) => Ok(()),
            Ground::Steps(steps) => steps.iter().try_for_each(|step| {
                let part = format!("steps:{}@{}", step.height, step.x);
                if !(step.height > 0.0 && step.height <= limits::MAX_STEP) {
                    return out_of_range(
                        part,
                        format!(
                            "a step more than 0 and at most {} m high (steps go up)",
                            limits::MAX_STEP
                        ),
                    );
                }
                if !(0.0..=limits::MAX_TERRAIN_X).contains(&step.x) {
                    return out_of_range(
                        part,
                        format!("a step from 0 to {} m ahead of the start", limits::MAX_TERRAIN_X),
                    );
                }
                Ok(())
            }),
            Ground::Rough(amplitude) if !(*amplitude > 0.0 && *amplitude <= limits::MAX_ROUGH) => {
                out_of_range(
                    self.ground.to_string(),
                    format!("a rough field more than 0 and at most {} m high", limits::MAX_ROUGH),
                )
            }
            Ground::Rough(_) => Ok(()),
        }
    }

    fn validate_loads(&self) -> Result<(), SpecError> {
        let mut loads = self.loads.clone();
        loads.sort_by(|a, b| a.t0.total_cmp(&b.t0));
        let flag = |l: &Load| match l.offset {
            [0.0, 0.0] => format!("--load {}@{}-{}", l.mass, l.t0, l.t1),
            [dx, dy] => format!("--load {}@{}-{}:{dx},{dy}", l.mass, l.t0, l.t1),
        };
        let half = self.robot.top_face.size.map(|side| 0.5 * side);
        let max = limits::MAX_LOAD_RATIO * self.robot_mass();
        for l in &loads {
            if !(l.mass > 0.0 && l.mass <= max) {
                return Err(bad(
                    flag(l),
                    format!(
                        "the mass must be more than 0 kg and at most {max} kg ({} times the robot's {} kg)",
                        limits::MAX_LOAD_RATIO,
                        self.robot_mass()
                    ),
                ));
            }
            if !(l.t0 >= 0.0 && l.t1 > l.t0) {
                return Err(bad(flag(l), "needs 0 <= T0 < T1"));
            }
            let [dx, dy] = l.offset;
            if !(dx.abs() <= half[0] && dy.abs() <= half[1]) {
                return Err(bad(
                    flag(l),
                    format!(
                        "the load's centre must land on the top face: DX within {} m and DY within {} m either way",
                        half[0], half[1]
                    ),
                ));
            }
            if l.t0 >= self.duration {
                return Err(bad(
                    flag(l),
                    format!("lands at or after the end of the run ({} s)", self.duration),
                ));
            }
        }
        for pair in loads.windows(2) {
            // The first must be lifted (and carried clear) before the next lands.
            if pair[1].t0 < pair[0].t1 + loads::LIFT.1 {
                return Err(bad(
                    format!("{} and {}", flag(&pair[0]), flag(&pair[1])),
                    "the loads overlap: one must have left (and been carried clear for 0.5 s) before the next lands",
                ));
            }
        }
        Ok(())
    }

    /// The robot's whole mass (kg), 0 if its model does not load (`validate` says why).
    pub fn robot_mass(&self) -> f64 {
        self.robot.model().map_or(0.0, |m| m.total_mass())
    }

    /// The controller's parameters: the robot's ([`Params::for_robot`]) with the sliding-mode
    /// overrides.
    pub fn params(&self) -> Result<Params, SpecError> {
        let culprit = || format!("--robot {}", self.robot.name);
        let model = self.robot.model().map_err(|e| bad(culprit(), e.to_string()))?;
        let mut p =
            Params::for_robot(&self.robot, &model).map_err(|e| bad(culprit(), e.to_string()))?;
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
        Ok(p)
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

    /// The plant's scenario (its robot is set by the rig): the terrain, the loads
    /// ([`closed_loop::loads::events`]), the pushes and the sensor.
    pub fn scenario(&self) -> sim::Scenario {
        let mut events = loads::events(&self.robot, &self.loads, self.duration, 9.81);
        for p in &self.pushes {
            events.push(sim::Event::Push(sim::Push {
                time: p.t0,
                duration: p.t1.min(self.duration) - p.t0,
                force: [0.0, p.force, 0.0],
                point: [0.0; 3],
            }));
        }
        let mut sensor = sim::SensorModel {
            seed: self.seed,
            delay_ticks: self.delay_ticks,
            ..sim::SensorModel::default()
        };
        sensor.noise = noise_levels(self.noise);
        let imu = &mut sensor.imu;
        for density in [
            &mut imu.accelerometer.noise_density,
            &mut imu.accelerometer.bias_random_walk,
            &mut imu.gyroscope.noise_density,
            &mut imu.gyroscope.bias_random_walk,
        ] {
            *density *= self.imu_noise;
        }
        let integration = sim::Integration {
            divergence_speed: self.divergence_speed,
            ..sim::Integration::default()
        };
        sim::Scenario {
            terrain: self.ground.terrain(self.seed),
            events,
            sensor,
            integration,
            ..sim::Scenario::default()
        }
    }

    /// The gait commanded at `t`: the last change's at or before `t`, else [`RunSpec::gait`].
    pub fn gait_at(&self, t: f64) -> Gait {
        self.gait_changes.iter().rev().find(|c| c.time <= t).map_or(self.gait, |c| c.gait)
    }

    /// The speed command at `t`: (forward, lateral).
    pub fn speed_at(&self, t: f64) -> (f64, f64) {
        let s = self.profile_at(t);
        (s * self.vx, s * self.vy)
    }

    /// The yaw-rate command at `t` (rad/s), on the speeds' profile.
    pub fn yaw_rate_at(&self, t: f64) -> f64 {
        self.profile_at(t) * self.yaw_rate
    }

    /// The fraction of the commands the profile applies at `t`.
    fn profile_at(&self, t: f64) -> f64 {
        match self.profile {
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
        }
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

/// The robot of `--robot`: a built-in robot's name ([`controller::models::BUILTIN`]), a description file
/// (`.json`), or a URDF file, described on the fly ([`Description::derive`]).
pub fn robot(text: &str) -> Result<Description, SpecError> {
    use controller::models::{self, UrdfSource};
    let culprit = || format!("--robot {text}");
    if models::BUILTIN.contains(&text) {
        return Description::builtin(text).map_err(|e| bad(culprit(), e.to_string()));
    }
    let path = std::path::Path::new(text);
    if !path.exists() {
        return Err(bad(
            culprit(),
            format!("is neither a built-in robot ({}) nor a file", models::BUILTIN.join(", ")),
        ));
    }
    let description = if path.extension().is_some_and(|e| e == "json") {
        let json = std::fs::read_to_string(path).map_err(|e| bad(culprit(), e.to_string()))?;
        Description::from_json(&json)
    } else {
        let name = path.file_stem().map_or("robot".into(), |s| s.to_string_lossy().into_owned());
        Description::derive(&name, UrdfSource::Path(text.to_string()))
    };
    let description = description.map_err(|e| bad(culprit(), e.to_string()))?;
    // The URDF and the names in the description, checked before anything runs.
    description.model().map_err(|e| bad(culprit(), e.to_string()))?;
    Ok(description)
}
