//! The browser demo's simulation, in plain Rust: a robot (any of `models`' built-in robots, or
//! a URDF described on the fly) in the loop of `closed_loop`, driven by the paper's controller,
//! with the operator's commands, loads dropped and removed at any time, the controller
//! switched between CD+SMC and VMC, the sliding-mode parameters changed, and what the page
//! draws and plots.
//!
//! It holds no JavaScript types, so the native tests drive it exactly as the page does.
//!
//! - **Commands** are ramped at [`SPEED_RAMP`] toward the operator's target; the speed errors
//!   are measured against the ramped command, which is what the controller is given.
//! - **Switching controller** (or changing the sliding-mode parameters) takes effect at the
//!   next start of a gait cycle (in the trot, when FL and RR lift off), or at once while
//!   standing. A new
//!   controller starts its gait cycle there, so its schedule lines up with the old one's and no
//!   foot is yanked out of its phase. A change of the sliding-mode parameters keeps the current
//!   mass estimate; switching from VMC to CD+SMC starts the estimate from its initial value,
//!   as at start.
//! - **The state estimator** ([`Demo::set_estimator`]): the controller is given the plant's
//!   true state (`truth`) or the robot's own estimate from its IMU and joint encoders (`kf`,
//!   [`Rig::use_estimator`]). The estimator starts from the robot at rest, so switching starts
//!   the run again, as a change of terrain does. The plot samples and the state carry the
//!   estimate beside the truth.
//! - **Yaw rate and gait**: the operator's yaw rate is ramped at [`YAW_RAMP`] as the speeds
//!   are; the gait chosen ([`Demo::set_gait`]) is commanded from the trot's start on, and the
//!   controller finishes the swings in progress before it starts a new one.
//! - **Pushes** ([`Demo::drag_push`]): a horizontal force on the torso proportional to the
//!   operator's drag, [`push_gain`], clamped at [`MAX_PUSH_RATIO`] times the robot's weight,
//!   given to the plant as pushes of [`PUSH_SLICE`] s while the drag lasts.
//! - **Fallen**: `closed_loop`'s fall rule, or a fault of the plant or the controller (then
//!   the simulation stops and [`Demo::fault`] says why). It stays set until [`Demo::reset`].

use closed_loop::{
    Asked, Rig, SpeedRamp, StateSource, Stop, heading_velocity, loads, orientation, scene,
};
use controller::estimation::EstimationParams;
use controller::gait::{Gait, GaitMode, LegPhase};
use controller::models::Description;
use controller::{Command, Controller, ControllerKind, Params, SmcParams};
use sim::{Event, Push, Scenario, Step, Terrain};
use spatial::Data;

/// The paper's flat-ground command, the vehicle's default target: 0.8 m/s forward, 0.2 m/s to
/// the right.
pub const PAPER_COMMAND: (f64, f64) = (0.8, -0.2);
/// The default target of the other robots: 0.3 m/s forward.
pub const DEFAULT_COMMAND: (f64, f64) = (0.3, 0.0);
/// How fast the command follows the operator's target (m/s^2).
pub const SPEED_RAMP: f64 = 1.0;
/// Largest forward speed the demo accepts (m/s).
pub const MAX_FORWARD: f64 = 1.5;
/// Largest lateral speed the demo accepts (m/s).
pub const MAX_LATERAL: f64 = 0.5;
/// The trot starts this long after a reset, once the robot has settled on its feet (s).
pub const TROT_START: f64 = 0.3;
/// Load masses the demo accepts, as fractions of the robot's mass (the vehicle: about 1 to
/// 315 kg).
pub const LOAD_RANGE: [f64; 2] = [0.005, 1.5];
/// Gap above the torso from which the load falls by default, as a fraction of the robot's
/// standing height: 0.05 m on the vehicle. From the paper scenarios' 0.2 m, dropped at 20
/// moments of a 0.8 m/s trot under CD+SMC, the load slid off the vehicle's torso 6 times and the
/// vehicle fell 4 times; from 0.05 m, never (0.1 m: once off).
pub const LOAD_DROP_FRACTION: f64 = 0.073;
/// Largest yaw rate the demo accepts (rad/s, either way): the trot CLI has no yaw command to
/// borrow a limit from, so this one is ours. 0.5 rad/s turns the vehicle's 0.95 m body at its
/// ends by about 0.24 m/s, below its lateral speed limit [`MAX_LATERAL`].
pub const MAX_YAW_RATE: f64 = 0.5;
/// How fast the yaw rate command follows the operator's target (rad/s^2).
pub const YAW_RAMP: f64 = 1.0;
/// The step of the demo's step terrain: its riser 2 m ahead of the start (where the slope
/// starts), its height this fraction of the robot's standing height: 8 cm on the vehicle's
/// 0.687 m, the step the trot CLI's tests climb.
pub const STEP: (f64, f64) = (2.0, 0.08 / 0.687);
/// Largest push, as a multiple of the robot's weight: the trot CLI's `--push` limit.
pub const MAX_PUSH_RATIO: f64 = 1.5;
/// How long each push given to the plant lasts while a drag goes on (s): the force follows the
/// drag in these slices, and acts this long at most after the release.
pub const PUSH_SLICE: f64 = 0.02;
/// The slope of the demo's slope terrain: 0.1 rad (5.7 degrees) from 2 m ahead of the start.
pub const SLOPE: (f64, f64) = (2.0, 0.1);
/// The longest stretch [`Demo::advance`] takes in one call (s).
pub const MAX_ADVANCE: f64 = 600.0;
/// The simulation records a plot sample this often (s).
pub const SAMPLE_PERIOD: f64 = 0.01;
/// Values per plot sample: t, z, z_des, mass estimate, true mass, forward and lateral speed
/// errors (command minus actual), then the estimated height and the forward speed error
/// against the estimated speed (command minus estimate): the state the controller was given,
/// the truth itself under [`StateSource::Truth`].
pub const SAMPLE_WIDTH: usize = 9;
/// Where the controller's state comes from at start and after [`Demo::new`].
pub const DEFAULT_ESTIMATOR: StateSource = StateSource::Truth;

/// Ranges the demo accepts for the sliding-mode parameters: `(name, min, max)`, the minimum
/// excluded except for gamma_1. The controller itself takes any positive value; these keep the
/// page's sliders and scripts within what the simulation survives.
pub const SMC_RANGES: [(&str, f64, f64); 4] =
    [("lambda", 0.0, 1000.0), ("eta", 0.0, 1e5), ("D", 0.0, 1e4), ("gamma_1", 0.0, 1e4)];

/// The ground.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TerrainChoice {
    /// Flat ground.
    Flat,
    /// Flat, then a 0.1 rad slope rising from 2 m ahead of the start ([`SLOPE`]).
    Slope,
    /// Flat, then a step up across the path 2 m ahead of the start, its height scaled to the
    /// robot ([`STEP`]).
    Step,
}

impl TerrainChoice {
    /// From `"flat"` or `"slope"`.
    pub fn parse(name: &str) -> Result<Self, String> {
        match name {
            "flat" => Ok(Self::Flat),
            "slope" => Ok(Self::Slope),
            "step" => Ok(Self::Step),
            other => Err(format!("unknown terrain '{other}': use \"flat\", \"slope\" or \"step\"")),
        }
    }

    /// `"flat"`, `"slope"` or `"step"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Flat => "flat",
            Self::Slope => "slope",
            Self::Step => "step",
        }
    }

    /// The ground for `robot`.
    fn terrain(self, robot: &Description) -> Terrain {
        match self {
            Self::Flat => Terrain::Flat { height: 0.0 },
            Self::Slope => Terrain::FlatThenSlope { start: SLOPE.0, angle: SLOPE.1 },
            Self::Step => Terrain::Steps { steps: vec![step(robot)] },
        }
    }
}

/// The step of [`TerrainChoice::Step`] for `robot` ([`STEP`]).
pub fn step(robot: &Description) -> Step {
    Step { x: STEP.0, height: STEP.1 * robot.standing_height }
}

/// The push per metre of drag (N/m): the robot's weight per standing height, so that a drag
/// as long as the robot stands tall pushes with its weight (the vehicle: 3.0 kN/m).
pub fn push_gain(mass: f64, gravity: f64, standing_height: f64) -> f64 {
    mass * gravity / standing_height
}

/// From one of [`Gait::ALL`]'s names.
pub fn parse_gait(name: &str) -> Result<Gait, String> {
    Gait::from_name(name).ok_or_else(|| {
        let names: Vec<String> = Gait::ALL.iter().map(|g| format!("\"{}\"", g.name())).collect();
        format!("unknown gait '{name}': use one of {}", names.join(", "))
    })
}

/// From `"cd-smc"` or `"vmc"` ([`ControllerKind::name`]).
pub fn parse_kind(name: &str) -> Result<ControllerKind, String> {
    ControllerKind::from_name(name)
        .ok_or_else(|| format!("unknown controller '{name}': use \"cd-smc\" or \"vmc\""))
}

/// From `"kf"` or `"truth"` ([`StateSource::name`]).
pub fn parse_estimator(name: &str) -> Result<StateSource, String> {
    match name {
        "kf" => Ok(StateSource::Estimator),
        "truth" => Ok(StateSource::Truth),
        other => Err(format!("unknown estimator '{other}': use \"kf\" or \"truth\"")),
    }
}

/// What the page shows of the simulation now.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DemoState {
    /// Simulated time (s).
    pub t: f64,
    /// Torso height above the terrain beneath it along its normal, true (m; `closed_loop`'s
    /// [`closed_loop::Sample::z`]).
    pub z: f64,
    /// Desired height (m).
    pub z_des: f64,
    /// Forward speed in the terrain-heading frame (m/s).
    pub vx: f64,
    /// Lateral speed in the terrain-heading frame, positive to the left (m/s).
    pub vy: f64,
    /// The ramped command the controller is given (m/s).
    pub vx_command: f64,
    /// The ramped lateral command (m/s).
    pub vy_command: f64,
    /// The operator's targets (m/s).
    pub vx_target: f64,
    /// The operator's lateral target (m/s).
    pub vy_target: f64,
    /// The ramped yaw rate command the controller is given (rad/s, counter-clockwise).
    pub yaw_rate_command: f64,
    /// The operator's yaw rate target (rad/s).
    pub yaw_rate_target: f64,
    /// The torso's yaw rate (rad/s, world z).
    pub yaw_rate: f64,
    /// The gait the operator chose, commanded from the trot's start on.
    pub gait: Gait,
    /// The gait the controller's schedule runs (the previous one while it finishes swings).
    pub gait_running: Gait,
    /// The push on the torso now (N, world x and y), zero without a drag.
    pub push: [f64; 2],
    /// The mass the controller's torso model uses (kg): CD+SMC's estimate, VMC's fixed mass.
    pub mass_estimate: f64,
    /// The true mass on the feet: the robot's, plus the load while it is on (kg).
    pub mass_true: f64,
    /// The height the controller was given at the start of the last control period (m): the
    /// estimate under [`StateSource::Estimator`], the truth then (one period old) otherwise.
    pub z_estimate: f64,
    /// The forward speed the controller was given (m/s, terrain-heading frame).
    pub vx_estimate: f64,
    /// The lateral speed the controller was given (m/s).
    pub vy_estimate: f64,
    /// Where the controller's state comes from.
    pub estimator: StateSource,
    /// The controller driving now.
    pub controller: ControllerKind,
    /// The controller asked for, which takes over at the next trot cycle.
    pub pending: Option<ControllerKind>,
    /// See the module documentation.
    pub fallen: bool,
    /// A load is in the simulation (falling, on the torso, or being lifted off).
    pub load_present: bool,
    /// A load is on the robot: dropped and not being lifted off.
    pub load_carried: bool,
    /// The load touches the torso.
    pub load_on: bool,
    /// The load's mass (kg), 0 without one.
    pub load_mass: f64,
    /// Base position in the world (m).
    pub x: f64,
    /// Base position in the world (m).
    pub y: f64,
    /// Feet in contact: FL, FR, RL, RR.
    pub contacts: [bool; 4],
    /// Whether the gait is stepping (any gait but standing, or finishing its swings).
    pub trotting: bool,
}

/// The operator's push: the force and until when the plant has it.
#[derive(Clone, Copy, Debug)]
struct Drag {
    force: [f64; 2],
    /// The end of the last push slice given to the plant (s).
    until: f64,
}

/// The controller and what it needs to be rebuilt.
struct Pending {
    kind: ControllerKind,
    smc: SmcParams,
}

/// The demo's simulation.
pub struct Demo {
    robot: Description,
    terrain: TerrainChoice,
    estimator: StateSource,
    rig: Rig,
    /// The robot's own parameters, the sliding-mode ones as the operator set them.
    params: Params,
    pending: Option<Pending>,
    ramp: SpeedRamp,
    yaw_target: f64,
    gait: Gait,
    drag: Option<Drag>,
    command: Command,
    fault: Option<String>,
    fallen: bool,
    data: Data,
    links: Vec<usize>,
    samples: Vec<f64>,
    next_sample: f64,
    ticks: u64,
}

impl std::fmt::Debug for Demo {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Demo")
            .field("robot", &self.robot.name)
            .field("state", &self.state())
            .field("fault", &self.fault)
            .finish_non_exhaustive()
    }
}

impl Demo {
    /// The paper's vehicle standing on `terrain` under CD+SMC, commanded the paper's speeds.
    pub fn new(terrain: TerrainChoice) -> Result<Self, String> {
        let robot = Description::builtin("vehicle").map_err(|e| e.to_string())?;
        Self::with_robot(robot, terrain)
    }

    /// `robot` standing on `terrain` under CD+SMC, commanded its default speeds (the paper's
    /// for the vehicle, [`DEFAULT_COMMAND`] for the others).
    pub fn with_robot(robot: Description, terrain: TerrainChoice) -> Result<Self, String> {
        let model = robot.model().map_err(|e| e.to_string())?;
        let params = Params::for_robot(&robot, &model).map_err(|e| e.to_string())?;
        let rig =
            new_rig(&robot, terrain, ControllerKind::CentroidalSmc, &params, DEFAULT_ESTIMATOR)?;
        let data = Data::new(rig.plant().model());
        let links = scene::links(rig.plant().model());
        let mut ramp = SpeedRamp::new(SPEED_RAMP);
        ramp.target = if robot.name == "vehicle" { PAPER_COMMAND } else { DEFAULT_COMMAND };
        let mut demo = Self {
            command: Command::standing(robot.standing_height),
            robot,
            terrain,
            estimator: DEFAULT_ESTIMATOR,
            rig,
            params,
            pending: None,
            ramp,
            yaw_target: 0.0,
            gait: Gait::Trot,
            drag: None,
            fault: None,
            fallen: false,
            data,
            links,
            samples: Vec::new(),
            next_sample: SAMPLE_PERIOD,
            ticks: 0,
        };
        demo.command = demo.next_command(0.0);
        Ok(demo)
    }

    /// The robot.
    pub fn robot(&self) -> &Description {
        &self.robot
    }

    /// Back to the start on `terrain`, keeping the command, the controller chosen, the
    /// sliding-mode parameters and the estimator; the load is gone and the mass estimate starts
    /// again.
    pub fn reset(&mut self, terrain: TerrainChoice) -> Result<(), String> {
        let kind = self.pending.as_ref().map_or(self.rig.controller().kind(), |p| p.kind);
        if let Some(p) = self.pending.take() {
            self.params.smc = p.smc;
        }
        self.params.smc.initial_mass = self.initial_mass()?;
        self.rig = new_rig(&self.robot, terrain, kind, &self.params, self.estimator)?;
        self.terrain = terrain;
        self.fault = None;
        self.fallen = false;
        self.samples.clear();
        self.next_sample = SAMPLE_PERIOD;
        self.ticks = 0;
        self.ramp.command = (0.0, 0.0);
        self.drag = None;
        self.command = self.next_command(0.0);
        Ok(())
    }

    /// Where the controller's state comes from: the truth, or the robot's own estimate.
    pub fn estimator(&self) -> StateSource {
        self.estimator
    }

    /// Gives the controller its state from `source` from now on, and starts again on the same
    /// terrain (as [`Demo::reset`]): the estimator starts from the robot at rest. If the
    /// estimator refuses the robot, nothing changes.
    pub fn set_estimator(&mut self, source: StateSource) -> Result<(), String> {
        let previous = self.estimator;
        self.estimator = source;
        let result = self.reset(self.terrain);
        if result.is_err() {
            self.estimator = previous;
        }
        result
    }

    /// The robot's own initial mass estimate.
    fn initial_mass(&self) -> Result<f64, String> {
        let model = self.rig.plant().model();
        Ok(Params::for_robot(&self.robot, model).map_err(|e| e.to_string())?.smc.initial_mass)
    }

    /// The terrain.
    pub fn terrain(&self) -> TerrainChoice {
        self.terrain
    }

    /// The plant.
    pub fn plant(&self) -> &sim::Plant {
        self.rig.plant()
    }

    /// Why the simulation stopped, if it did.
    pub fn fault(&self) -> Option<&str> {
        self.fault.as_deref()
    }

    /// Control ticks since the reset.
    pub fn ticks(&self) -> u64 {
        self.ticks
    }

    /// Sets the operator's target speeds (m/s, heading frame; lateral positive to the left).
    pub fn set_command(&mut self, forward: f64, lateral: f64) -> Result<(), String> {
        if !(forward.is_finite() && forward.abs() <= MAX_FORWARD) {
            return Err(format!(
                "forward speed {forward} m/s is outside [-{MAX_FORWARD}, {MAX_FORWARD}]"
            ));
        }
        if !(lateral.is_finite() && lateral.abs() <= MAX_LATERAL) {
            return Err(format!(
                "lateral speed {lateral} m/s is outside [-{MAX_LATERAL}, {MAX_LATERAL}]"
            ));
        }
        self.ramp.target = (forward, lateral);
        Ok(())
    }

    /// Sets the operator's target yaw rate (rad/s, counter-clockwise seen from above).
    pub fn set_yaw_rate(&mut self, rate: f64) -> Result<(), String> {
        if !(rate.is_finite() && rate.abs() <= MAX_YAW_RATE) {
            return Err(format!(
                "yaw rate {rate} rad/s is outside [-{MAX_YAW_RATE}, {MAX_YAW_RATE}]"
            ));
        }
        self.yaw_target = rate;
        Ok(())
    }

    /// Chooses the gait, commanded from the trot's start on: the controller finishes the
    /// swings in progress, then starts it ([`Gait::Stand`]: stands).
    pub fn set_gait(&mut self, gait: Gait) {
        self.gait = gait;
    }

    /// The gait chosen.
    pub fn gait(&self) -> Gait {
        self.gait
    }

    /// Asks for another controller; it takes over at the next trot cycle (at once while
    /// standing).
    pub fn set_controller(&mut self, kind: ControllerKind) {
        let smc = self.pending.as_ref().map_or_else(|| self.params.smc.clone(), |p| p.smc.clone());
        self.pending = Some(Pending { kind, smc });
        if self.pending_is_noop() {
            self.pending = None;
        }
    }

    /// The sliding-mode parameters in use, or those waiting to take over.
    pub fn smc_params(&self) -> &SmcParams {
        self.pending.as_ref().map_or(&self.params.smc, |p| &p.smc)
    }

    /// Changes the sliding-mode parameters lambda (1/s), eta (N s/m), D (N) and gamma_1; they
    /// take over at the next trot cycle with the current mass estimate.
    pub fn set_smc(
        &mut self,
        lambda: f64,
        eta: f64,
        disturbance_bound: f64,
        gamma: f64,
    ) -> Result<(), String> {
        for ((name, low, high), value) in
            SMC_RANGES.iter().zip([lambda, eta, disturbance_bound, gamma])
        {
            let above_low = if *name == "gamma_1" { value >= *low } else { value > *low };
            if !(value.is_finite() && above_low && value <= *high) {
                let open = if *name == "gamma_1" { "[" } else { "(" };
                return Err(format!(
                    "sliding-mode parameter {name} = {value} is outside {open}{low}, {high}]"
                ));
            }
        }
        let smc = SmcParams { lambda, eta, disturbance_bound, gamma, ..self.params.smc.clone() };
        let mut check = self.params.clone();
        check.smc = smc.clone();
        check.validate().map_err(|e| e.to_string())?;
        let kind = self.pending.as_ref().map_or(self.rig.controller().kind(), |p| p.kind);
        self.pending = Some(Pending { kind, smc });
        if self.pending_is_noop() {
            self.pending = None;
        }
        Ok(())
    }

    fn pending_is_noop(&self) -> bool {
        self.pending
            .as_ref()
            .is_some_and(|p| p.kind == self.rig.controller().kind() && p.smc == self.params.smc)
    }

    /// The load masses the demo accepts for this robot (kg): [`LOAD_RANGE`] of its mass.
    pub fn load_range(&self) -> [f64; 2] {
        LOAD_RANGE.map(|r| r * self.rig.robot_mass())
    }

    /// Drops a load of `mass` kg onto the torso now, from [`Demo::default_drop_height`].
    pub fn drop_load(&mut self, mass: f64) -> Result<(), String> {
        self.drop_load_from(mass, self.default_drop_height())
    }

    /// The gap the load falls from by default (m): [`LOAD_DROP_FRACTION`] of the robot's
    /// standing height.
    pub fn default_drop_height(&self) -> f64 {
        LOAD_DROP_FRACTION * self.robot.standing_height
    }

    /// Drops a load of `mass` kg onto the torso now, from `height` (m, up to 1) above it.
    pub fn drop_load_from(&mut self, mass: f64, height: f64) -> Result<(), String> {
        self.drop_load_at(mass, height, [0.0; 2])
    }

    /// The largest load offsets the demo accepts (m, forward and to the left, either way): the
    /// load's whole footprint stays on the top face, half the face's side less half the load's
    /// (the vehicle: 0.25 m forward, 0.025 m to the side). The plant bears the load at points
    /// over the face only, so an overhanging load rests on its middle row and rolls off: 5 cm to
    /// the side, within the face's half width, rolled the vehicle's off in 0.4 s.
    pub fn load_offset_range(&self) -> [f64; 2] {
        let face = &self.robot.top_face;
        let load = face.load_size();
        [0.5 * (face.size[0] - load[0]), 0.5 * (face.size[1] - load[1])]
    }

    /// Drops a load of `mass` kg now, from `height` (m, up to 1) above the torso, its centre
    /// `offset` (m, forward and to the left, along the torso) from the top face's centre.
    pub fn drop_load_at(&mut self, mass: f64, height: f64, offset: [f64; 2]) -> Result<(), String> {
        let [low, high] = self.load_range();
        if !(mass.is_finite() && (low..=high).contains(&mass)) {
            return Err(format!("load mass {mass} kg is outside [{low}, {high}]"));
        }
        if !(height.is_finite() && (0.0..=1.0).contains(&height)) {
            return Err(format!("drop height {height} m is outside [0, 1]"));
        }
        let range = self.load_offset_range();
        for ((name, value), max) in ["forward", "left"].iter().zip(offset).zip(range) {
            if !(value.is_finite() && value.abs() <= max) {
                return Err(format!(
                    "load offset {name} {value} m puts the load over the top face's edge: \
                     within [-{max:.3}, {max:.3}] m"
                ));
            }
        }
        let drop = loads::drop_now(&self.robot, self.rig.plant().time(), mass, height, offset);
        self.rig.plant_mut().schedule(Event::LoadDrop(drop)).map_err(|e| e.to_string())
    }

    /// Lifts the load off now (at `closed_loop::loads::LIFT`).
    pub fn remove_load(&mut self) -> Result<(), String> {
        let removal = loads::lift_now(self.rig.plant().time());
        self.rig.plant_mut().schedule(Event::LoadRemoval(removal)).map_err(|e| e.to_string())
    }

    /// The push per metre of drag (N/m, [`push_gain`]) and the largest push (N,
    /// [`MAX_PUSH_RATIO`] times the robot's weight).
    pub fn push_limits(&self) -> (f64, f64) {
        let mass = self.rig.robot_mass();
        let g = self.gravity();
        (push_gain(mass, g, self.robot.standing_height), MAX_PUSH_RATIO * mass * g)
    }

    /// The magnitude of gravity in the plant (m/s^2).
    fn gravity(&self) -> f64 {
        self.rig.plant().model().gravity().norm()
    }

    /// Pushes the torso by a drag of `drag` m (world x and y): a horizontal force of
    /// [`push_gain`] times the drag, its magnitude clamped at the largest push, acting from
    /// now until [`Demo::release_push`]. Returns the force (N).
    pub fn drag_push(&mut self, drag: [f64; 2]) -> Result<[f64; 2], String> {
        if let Some(bad) = drag.iter().find(|d| !d.is_finite()) {
            return Err(format!("push drag {bad} m is not a finite length"));
        }
        let (gain, max) = self.push_limits();
        // Scaled by its largest component first, so that no finite drag overflows.
        let largest = drag[0].abs().max(drag[1].abs());
        let force = if largest == 0.0 {
            [0.0; 2]
        } else {
            let unit = drag.map(|d| d / largest);
            let norm = unit[0].hypot(unit[1]);
            let magnitude = (gain * largest * norm).min(max);
            unit.map(|u| u / norm * magnitude)
        };
        let until = self.drag.map_or(f64::NEG_INFINITY, |d| d.until);
        self.drag = Some(Drag { force, until });
        Ok(force)
    }

    /// Ends the push (the last slice given to the plant runs out, [`PUSH_SLICE`] at most).
    pub fn release_push(&mut self) {
        self.drag = None;
    }

    /// Gives the plant the next slice of the operator's push once the last one ends.
    fn feed_push(&mut self) -> Result<(), String> {
        let Some(drag) = self.drag.as_mut() else { return Ok(()) };
        let now = self.rig.plant().time();
        if now + 0.5 * self.rig.plant().control_period() < drag.until {
            return Ok(());
        }
        let [x, y] = drag.force;
        drag.until = now + PUSH_SLICE;
        let push = Push { time: now, duration: PUSH_SLICE, force: [x, y, 0.0], point: [0.0; 3] };
        self.rig.plant_mut().schedule(Event::Push(push)).map_err(|e| e.to_string())
    }

    /// Advances the simulation by `seconds` of simulated time (whole control periods). After
    /// a fault it does nothing.
    pub fn advance(&mut self, seconds: f64) -> Result<(), String> {
        if !(seconds.is_finite() && (0.0..=MAX_ADVANCE).contains(&seconds)) {
            return Err(format!(
                "cannot advance by {seconds} s: give a time in [0, {MAX_ADVANCE}] s"
            ));
        }
        let end = self.rig.plant().time() + seconds;
        let half = 0.5 * self.rig.plant().control_period();
        while self.fault.is_none() && self.rig.plant().time() + half < end {
            if let Err(e) = self.tick() {
                self.fault = Some(e);
                self.fallen = true;
            }
        }
        Ok(())
    }

    /// One control period.
    fn tick(&mut self) -> Result<(), String> {
        let state = self.rig.state().map_err(|e| e.to_string())?;
        let dt = self.rig.plant().control_period();
        self.command = self.next_command(dt);
        let previous = self.rig.controller().output().diagnostics.phases;
        let at = |e: Stop| format!("at t = {:.3} s: {e}", state.time);
        let mut out = self.rig.control(&state, &self.command).map_err(at)?;
        if self.pending.is_some() && self.at_cycle_start(&previous) {
            self.switch()?;
            out = self.rig.control(&state, &self.command).map_err(at)?;
        }
        self.feed_push()?;
        match self.rig.step(&out.torques) {
            Ok(()) => {}
            Err(Stop::Fell { .. }) => self.fallen = true,
            Err(e) => return Err(e.to_string()),
        }
        self.ticks += 1;
        if self.rig.plant().time() + 1e-9 >= self.next_sample {
            self.record();
            self.next_sample += SAMPLE_PERIOD;
        }
        Ok(())
    }

    /// Whether the tick just done started a gait cycle (the leg of offset 0 lifted off: FL in
    /// the trot, the pace and the bound, RL in the walk), or the gait stands.
    fn at_cycle_start(&self, previous: &[LegPhase; 4]) -> bool {
        let d = &self.rig.controller().output().diagnostics;
        let lead = d
            .gait
            .pattern(&self.params.gait)
            .map_or(0, |p| p.offsets.iter().position(|&o| o == 0.0).unwrap_or(0));
        d.mode == GaitMode::Standing || (previous[lead].is_stance() && !d.phases[lead].is_stance())
    }

    /// The pending controller takes over.
    fn switch(&mut self) -> Result<(), String> {
        let Some(pending) = self.pending.take() else { return Ok(()) };
        let current = self.rig.controller();
        let estimate = current.output().diagnostics.mass_estimate;
        let mut params = self.params.clone();
        params.smc = pending.smc;
        let [low, high] = params.smc.mass_range;
        params.smc.initial_mass = match (current.kind(), pending.kind) {
            (ControllerKind::CentroidalSmc, ControllerKind::CentroidalSmc) => estimate,
            _ => self.initial_mass()?,
        }
        .clamp(low, high);
        let model = self.rig.plant().model().clone();
        let controller = Controller::with_model(&self.robot, model, params.clone(), pending.kind)
            .map_err(|e| e.to_string())?;
        self.rig.set_controller(controller);
        self.params = params;
        Ok(())
    }

    /// The command ramped toward the target over `dt`.
    fn next_command(&mut self, dt: f64) -> Command {
        let trot = self.rig.plant().time() >= TROT_START - 1e-9;
        let (forward, lateral) = if trot { self.ramp.advance(dt) } else { (0.0, 0.0) };
        let yaw_rate = if trot { self.ramped_yaw_rate(dt) } else { 0.0 };
        Command {
            forward_speed: forward,
            lateral_speed: lateral,
            yaw_rate,
            gait: if trot { self.gait } else { Gait::Stand },
            ..Command::standing(self.robot.standing_height)
        }
    }

    /// The yaw rate command moved toward the target by at most [`YAW_RAMP`] over `dt`.
    fn ramped_yaw_rate(&self, dt: f64) -> f64 {
        let now = self.command.yaw_rate;
        let step = YAW_RAMP * dt;
        now + (self.yaw_target - now).clamp(-step, step)
    }

    fn record(&mut self) {
        let s = self.state();
        self.samples.extend_from_slice(&[
            s.t,
            s.z,
            s.z_des,
            s.mass_estimate,
            s.mass_true,
            s.vx_command - s.vx,
            s.vy_command - s.vy,
            s.z_estimate,
            s.vx_command - s.vx_estimate,
        ]);
    }

    /// The plot samples recorded since the last call ([`SAMPLE_WIDTH`] values each), emptied.
    pub fn take_samples(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.samples)
    }

    /// What the page shows now.
    pub fn state(&self) -> DemoState {
        let plant = self.rig.plant();
        let (q, v) = (plant.q(), plant.v());
        let d = &self.rig.controller().output().diagnostics;
        let velocity = heading_velocity(plant);
        let load = plant.load();
        let carried = load.as_ref().is_some_and(|l| !l.lifting);
        let obs = plant.observe();
        let asked = Asked { height: self.command.height, ..Asked::default() };
        let sample = self.rig.sample(&asked);
        DemoState {
            t: plant.time(),
            z: sample.z,
            z_des: self.command.height,
            vx: velocity.x,
            vy: velocity.y,
            vx_command: self.command.forward_speed,
            vy_command: self.command.lateral_speed,
            vx_target: self.ramp.target.0,
            vy_target: self.ramp.target.1,
            yaw_rate_command: self.command.yaw_rate,
            yaw_rate_target: self.yaw_target,
            yaw_rate: (orientation(q) * nalgebra::Vector3::new(v[3], v[4], v[5])).z,
            gait: self.gait,
            gait_running: d.gait,
            push: self.drag.map_or([0.0; 2], |d| d.force),
            mass_estimate: d.mass_estimate,
            mass_true: self.rig.robot_mass()
                + if carried { load.as_ref().map_or(0.0, |l| l.mass) } else { 0.0 },
            z_estimate: sample.est.z,
            vx_estimate: sample.est.vx,
            vy_estimate: sample.est.vy,
            estimator: self.rig.state_source(),
            controller: self.rig.controller().kind(),
            pending: self.pending.as_ref().map(|p| p.kind),
            fallen: self.fallen,
            load_present: load.is_some(),
            load_carried: carried,
            load_on: sample.load_on,
            load_mass: sample.load_mass,
            x: q[0],
            y: q[1],
            contacts: std::array::from_fn(|i| obs.foot_contacts.get(i).copied().unwrap_or(false)),
            trotting: d.mode != GaitMode::Standing,
        }
    }

    /// The world transform of every link (the feet are links), then of the load: 16 values
    /// each, a **column-major** 4 x 4 matrix (WebGL's and three.js's order). The load's is all
    /// zeros while there is none.
    pub fn transforms(&mut self, out: &mut Vec<f32>) {
        out.clear();
        scene::placements(self.rig.plant(), &mut self.data, &self.links, |h| match h {
            Some(h) => out.extend(h.as_slice().iter().map(|&x| x as f32)),
            None => out.extend([0.0f32; 16]),
        });
    }

    /// The scene for the renderer as JSON: `closed_loop::scene::scene` (the robot's name, the
    /// links, the shapes on them, the load's size, the standing height and the terrain), with
    /// the load masses and offsets accepted, the push's gain and limit, the yaw rate limit, the
    /// gaits, the step of the step terrain, and the plot samples' period and width.
    pub fn scene_json(&self) -> String {
        let plant = self.rig.plant();
        // No rough ground in the demo, so the area sampled does not matter.
        let area = scene::Area { x_min: 0.0, x_max: 0.0, y_min: 0.0, y_max: 0.0 };
        let mut out = scene::scene(plant, &self.robot, &self.links, area);
        // The load's entry is the shared scene's (its size), with what the demo accepts.
        if let Some(serde_json::Value::Object(load)) = out.get_mut("load") {
            load.insert("range".into(), serde_json::json!(self.load_range()));
            load.insert("offsetRange".into(), serde_json::json!(self.load_offset_range()));
        }
        let (gain, max_push) = self.push_limits();
        let gaits: Vec<&str> = Gait::ALL.iter().map(|g| g.name()).collect();
        let extra = serde_json::json!({
            "push": {"gain": gain, "max": max_push},
            "step": step(&self.robot),
            "yawRateMax": MAX_YAW_RATE,
            "gaits": gaits,
            "samplePeriod": SAMPLE_PERIOD,
            "sampleWidth": SAMPLE_WIDTH,
            "controlPeriod": plant.control_period(),
        });
        if let serde_json::Value::Object(extra) = extra {
            out.extend(extra);
        }
        serde_json::Value::Object(out).to_string()
    }
}

/// `robot` standing on `terrain` in the loop with a `kind` controller of `params`, given the
/// plant's foot contact flags, and its state from `estimator`.
fn new_rig(
    robot: &Description,
    terrain: TerrainChoice,
    kind: ControllerKind,
    params: &Params,
    estimator: StateSource,
) -> Result<Rig, String> {
    let scenario = Scenario { terrain: terrain.terrain(robot), ..Scenario::default() };
    let mut rig =
        Rig::new(robot, scenario, kind, Some(params.clone()), true).map_err(|e| e.to_string())?;
    if estimator == StateSource::Estimator {
        rig.use_estimator(EstimationParams::default()).map_err(|e| e.to_string())?;
    }
    Ok(rig)
}
