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
//!   next start of a trot cycle, when FL and RR lift off, or at once while standing. A new
//!   controller starts its gait cycle there, so its schedule lines up with the old one's and no
//!   foot is yanked out of its phase. A change of the sliding-mode parameters keeps the current
//!   mass estimate; switching from VMC to CD+SMC starts the estimate from its initial value,
//!   as at start.
//! - **The state estimator** ([`Demo::set_estimator`]): the controller is given the plant's
//!   true state (`truth`) or the robot's own estimate from its IMU and joint encoders (`kf`,
//!   [`Rig::use_estimator`]). The estimator starts from the robot at rest, so switching starts
//!   the run again, as a change of terrain does. The plot samples and the state carry the
//!   estimate beside the truth.
//! - **Fallen**: `closed_loop`'s fall rule, or a fault of the plant or the controller (then
//!   the simulation stops and [`Demo::fault`] says why). It stays set until [`Demo::reset`].

use closed_loop::{Asked, Rig, SpeedRamp, StateSource, Stop, heading_velocity, loads};
use controller::estimation::EstimationParams;
use controller::gait::{Gait, GaitMode, LegPhase};
use controller::models::Description;
use controller::{Command, Controller, ControllerKind, Params, SmcParams};
use sim::{Event, Scenario, Terrain};
use spatial::{Data, FrameKind};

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
}

impl TerrainChoice {
    /// From `"flat"` or `"slope"`.
    pub fn parse(name: &str) -> Result<Self, String> {
        match name {
            "flat" => Ok(Self::Flat),
            "slope" => Ok(Self::Slope),
            other => Err(format!("unknown terrain '{other}': use \"flat\" or \"slope\"")),
        }
    }

    /// `"flat"` or `"slope"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Flat => "flat",
            Self::Slope => "slope",
        }
    }

    fn terrain(self) -> Terrain {
        match self {
            Self::Flat => Terrain::Flat { height: 0.0 },
            Self::Slope => Terrain::FlatThenSlope { start: SLOPE.0, angle: SLOPE.1 },
        }
    }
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
    /// Whether the gait is trotting.
    pub trotting: bool,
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
        let links = rig
            .plant()
            .model()
            .frames()
            .iter()
            .enumerate()
            .filter(|(_, f)| f.kind == FrameKind::Body)
            .map(|(k, _)| k)
            .collect();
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

    /// Drops a load of `mass` kg onto the torso now, from [`LOAD_DROP_FRACTION`] of the robot's
    /// standing height above it.
    pub fn drop_load(&mut self, mass: f64) -> Result<(), String> {
        self.drop_load_from(mass, LOAD_DROP_FRACTION * self.robot.standing_height)
    }

    /// Drops a load of `mass` kg onto the torso now, from `height` (m, up to 1) above it.
    pub fn drop_load_from(&mut self, mass: f64, height: f64) -> Result<(), String> {
        let [low, high] = self.load_range();
        if !(mass.is_finite() && (low..=high).contains(&mass)) {
            return Err(format!("load mass {mass} kg is outside [{low}, {high}]"));
        }
        if !(height.is_finite() && (0.0..=1.0).contains(&height)) {
            return Err(format!("drop height {height} m is outside [0, 1]"));
        }
        let drop = loads::drop_now(&self.robot, self.rig.plant().time(), mass, height, [0.0; 2]);
        self.rig.plant_mut().schedule(Event::LoadDrop(drop)).map_err(|e| e.to_string())
    }

    /// Lifts the load off now (at `closed_loop::loads::LIFT`).
    pub fn remove_load(&mut self) -> Result<(), String> {
        let removal = loads::lift_now(self.rig.plant().time());
        self.rig.plant_mut().schedule(Event::LoadRemoval(removal)).map_err(|e| e.to_string())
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

    /// Whether the tick just done started a trot cycle (FL lifted off), or the gait stands.
    fn at_cycle_start(&self, previous: &[LegPhase; 4]) -> bool {
        let d = &self.rig.controller().output().diagnostics;
        d.mode == GaitMode::Standing || (previous[0].is_stance() && !d.phases[0].is_stance())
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
        Command {
            forward_speed: forward,
            lateral_speed: lateral,
            gait: if trot { Gait::Trot } else { Gait::Stand },
            ..Command::standing(self.robot.standing_height)
        }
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
        let q = plant.q();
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

    /// Names of the links, in the order of [`Demo::transforms`].
    pub fn link_names(&self) -> Vec<String> {
        self.links.iter().map(|&k| self.rig.plant().model().frames()[k].name.clone()).collect()
    }

    /// The world transform of every link (the feet are links), then of the load: 16 values
    /// each, a **column-major** 4 x 4 matrix (WebGL's and three.js's order). The load's is all
    /// zeros while there is none.
    pub fn transforms(&mut self, out: &mut Vec<f32>) {
        out.clear();
        let plant = self.rig.plant();
        let model = plant.model();
        // The plant's q is always a valid configuration, so kinematics cannot fail.
        let placed = spatial::forward_kinematics(model, &mut self.data, plant.q())
            .and_then(|()| spatial::update_frame_placements(model, &mut self.data));
        for &k in &self.links {
            let h = if placed.is_ok() {
                self.data.frame_placements()[k].to_homogeneous()
            } else {
                nalgebra::Matrix4::identity()
            };
            out.extend(h.as_slice().iter().map(|&x| x as f32));
        }
        match plant.load() {
            Some(load) => {
                let h = nalgebra::Isometry3::from_parts(load.position.into(), load.orientation)
                    .to_homogeneous();
                out.extend(h.as_slice().iter().map(|&x| x as f32));
            }
            None => out.extend([0.0f32; 16]),
        }
    }

    /// The scene for the renderer as JSON: the robot's name, the links (names), the shapes on
    /// them with their placement in the link (column-major 4 x 4; [`crate::scene::shapes`]),
    /// the load's size, the load masses accepted, and the terrain.
    pub fn scene_json(&self) -> String {
        let plant = self.rig.plant();
        let shapes = crate::scene::shapes(plant.model(), &self.robot, &self.links);
        let terrain = match self.terrain {
            TerrainChoice::Flat => serde_json::json!({"type": "flat"}),
            TerrainChoice::Slope => {
                serde_json::json!({"type": "slope", "start": SLOPE.0, "angle": SLOPE.1})
            }
        };
        serde_json::json!({
            "robot": self.robot.name,
            "links": self.link_names(),
            "shapes": shapes,
            "load": {"size": self.robot.top_face.load_size(), "range": self.load_range()},
            "standingHeight": self.robot.standing_height,
            "terrain": terrain,
            "samplePeriod": SAMPLE_PERIOD,
            "sampleWidth": SAMPLE_WIDTH,
            "controlPeriod": plant.control_period(),
        })
        .to_string()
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
    let scenario = Scenario { terrain: terrain.terrain(), ..Scenario::default() };
    let mut rig =
        Rig::new(robot, scenario, kind, Some(params.clone()), true).map_err(|e| e.to_string())?;
    if estimator == StateSource::Estimator {
        rig.use_estimator(EstimationParams::default()).map_err(|e| e.to_string())?;
    }
    Ok(rig)
}
