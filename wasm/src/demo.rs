//! The browser demo's simulation, in plain Rust: the paper's vehicle on the plant (`sim`),
//! driven by the paper's controller (`controller`), with the operator's commands, loads
//! dropped and removed at any time, the controller switched between CD+SMC and VMC, the
//! sliding-mode parameters changed, and what the page draws and plots.
//!
//! It holds no JavaScript types, so the native tests drive it exactly as the page does.
//!
//! - **Commands** are ramped at [`SPEED_RAMP`] toward the operator's target; the speed errors
//!   are measured against the ramped command, which is what the controller is given.
//! - **Switching controller** (or changing the sliding-mode parameters) takes effect at the
//!   next start of a trot cycle, when FL and RR lift off, or at once while standing. A new
//!   controller starts its gait cycle there, so its schedule lines up with the old one's and no
//!   foot is yanked out of its phase. A change of the sliding-mode parameters keeps the current
//!   mass estimate; switching from VMC to CD+SMC starts the estimate from the torso's 150 kg,
//!   as at start.
//! - **Fallen**: the torso's height above the ground below it under 0.35 m, or its up axis
//!   more than 45 degrees from vertical, or a fault of the plant or the controller (then the
//!   simulation stops and [`Demo::fault`] says why). It stays set until [`Demo::reset`].

use controller::gait::{GaitMode, LegPhase};
use controller::{Command, Controller, ControllerKind, Params, RobotState, SmcParams};
use sim::{Event, LoadDrop, LoadRemoval, Plant, Scenario, Terrain};
use spatial::{Data, FrameKind, Shape, Vector3};

/// The paper's flat-ground command: 0.8 m/s forward, 0.2 m/s to the right.
pub const PAPER_COMMAND: (f64, f64) = (0.8, -0.2);
/// How fast the command follows the operator's target (m/s^2).
pub const SPEED_RAMP: f64 = 1.0;
/// Largest forward speed the demo accepts (m/s).
pub const MAX_FORWARD: f64 = 1.5;
/// Largest lateral speed the demo accepts (m/s).
pub const MAX_LATERAL: f64 = 0.5;
/// The trot starts this long after a reset, once the vehicle has settled on its feet (s).
pub const TROT_START: f64 = 0.3;
/// Load masses the demo accepts (kg).
pub const LOAD_RANGE: [f64; 2] = [1.0, 300.0];
/// The load box of the paper scenarios (m).
pub const LOAD_SIZE: [f64; 3] = [0.6, 0.3, 0.2];
/// Gap above the torso from which the load falls by default (m): 0.05. From the paper
/// scenarios' 0.2 m, dropped at 20 moments of a 0.8 m/s trot under CD+SMC, the load slid off
/// the torso 6 times and the vehicle fell 4 times; from 0.05 m, never (0.1 m: once off).
pub const LOAD_DROP_HEIGHT: f64 = 0.05;
/// The slope of the demo's slope terrain: 0.1 rad (5.7 degrees) from 2 m ahead of the start.
pub const SLOPE: (f64, f64) = (2.0, 0.1);
/// The longest stretch [`Demo::advance`] takes in one call (s).
pub const MAX_ADVANCE: f64 = 600.0;
/// The simulation records a plot sample this often (s).
pub const SAMPLE_PERIOD: f64 = 0.01;
/// Values per plot sample: t, z, z_des, mass estimate, true mass, forward and lateral speed
/// errors (command minus actual).
pub const SAMPLE_WIDTH: usize = 7;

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

/// What the page shows of the simulation now.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DemoState {
    /// Simulated time (s).
    pub t: f64,
    /// Torso height above the terrain along its normal, as the controller measures it (m).
    pub z: f64,
    /// Desired height (m).
    pub z_des: f64,
    /// Forward speed in the heading frame (m/s).
    pub vx: f64,
    /// Lateral speed in the heading frame, positive to the left (m/s).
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
    /// The true mass on the feet: the vehicle's 210 kg, plus the load while it is on (kg).
    pub mass_true: f64,
    /// The controller driving now.
    pub controller: ControllerKind,
    /// The controller asked for, which takes over at the next trot cycle.
    pub pending: Option<ControllerKind>,
    /// See the module documentation.
    pub fallen: bool,
    /// A load is in the simulation (falling, on the torso, or being lifted off).
    pub load_present: bool,
    /// A load is on the vehicle: dropped and not being lifted off.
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
    terrain: TerrainChoice,
    plant: Plant,
    controller: Controller,
    params: Params,
    pending: Option<Pending>,
    target: (f64, f64),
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
            .field("state", &self.state())
            .field("fault", &self.fault)
            .finish_non_exhaustive()
    }
}

impl Demo {
    /// The paper's vehicle standing on `terrain` under CD+SMC, commanded the paper's speeds.
    pub fn new(terrain: TerrainChoice) -> Result<Self, String> {
        let plant = new_plant(terrain)?;
        let params = Params::default();
        let controller =
            Controller::new(plant.model().clone(), params.clone(), ControllerKind::CentroidalSmc)
                .map_err(|e| e.to_string())?;
        let data = Data::new(plant.model());
        let links = plant
            .model()
            .frames()
            .iter()
            .enumerate()
            .filter(|(_, f)| f.kind == FrameKind::Body)
            .map(|(k, _)| k)
            .collect();
        let mut demo = Self {
            terrain,
            plant,
            controller,
            params,
            pending: None,
            target: PAPER_COMMAND,
            command: Command::default(),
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

    /// Back to the start on `terrain`, keeping the command, the controller chosen and the
    /// sliding-mode parameters; the load is gone and the mass estimate starts again.
    pub fn reset(&mut self, terrain: TerrainChoice) -> Result<(), String> {
        let plant = new_plant(terrain)?;
        let kind = self.pending.as_ref().map_or(self.controller.kind(), |p| p.kind);
        if let Some(p) = self.pending.take() {
            self.params.smc = p.smc;
        }
        self.params.smc.initial_mass = SmcParams::default().initial_mass;
        self.controller = Controller::new(plant.model().clone(), self.params.clone(), kind)
            .map_err(|e| e.to_string())?;
        self.plant = plant;
        self.terrain = terrain;
        self.fault = None;
        self.fallen = false;
        self.samples.clear();
        self.next_sample = SAMPLE_PERIOD;
        self.ticks = 0;
        self.command = Command::default();
        self.command = self.next_command(0.0);
        Ok(())
    }

    /// The terrain.
    pub fn terrain(&self) -> TerrainChoice {
        self.terrain
    }

    /// The plant.
    pub fn plant(&self) -> &Plant {
        &self.plant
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
        self.target = (forward, lateral);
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
        let kind = self.pending.as_ref().map_or(self.controller.kind(), |p| p.kind);
        self.pending = Some(Pending { kind, smc });
        if self.pending_is_noop() {
            self.pending = None;
        }
        Ok(())
    }

    fn pending_is_noop(&self) -> bool {
        self.pending
            .as_ref()
            .is_some_and(|p| p.kind == self.controller.kind() && p.smc == self.params.smc)
    }

    /// Drops a load of `mass` kg onto the torso now, from [`LOAD_DROP_HEIGHT`] above it.
    pub fn drop_load(&mut self, mass: f64) -> Result<(), String> {
        self.drop_load_from(mass, LOAD_DROP_HEIGHT)
    }

    /// Drops a load of `mass` kg onto the torso now, from `height` (m, up to 1) above it.
    pub fn drop_load_from(&mut self, mass: f64, height: f64) -> Result<(), String> {
        let [low, high] = LOAD_RANGE;
        if !(mass.is_finite() && (low..=high).contains(&mass)) {
            return Err(format!("load mass {mass} kg is outside [{low}, {high}]"));
        }
        if !(height.is_finite() && (0.0..=1.0).contains(&height)) {
            return Err(format!("drop height {height} m is outside [0, 1]"));
        }
        let drop = LoadDrop {
            time: self.plant.time(),
            mass,
            size: LOAD_SIZE,
            drop_height: height,
            offset: [0.0; 2],
            yaw: 0.0,
            velocity: None,
        };
        self.plant.schedule(Event::LoadDrop(drop)).map_err(|e| e.to_string())
    }

    /// Lifts the load off now (at 1 m/s, gone after 0.5 s).
    pub fn remove_load(&mut self) -> Result<(), String> {
        let removal = LoadRemoval { time: self.plant.time(), lift_speed: 1.0, lift_duration: 0.5 };
        self.plant.schedule(Event::LoadRemoval(removal)).map_err(|e| e.to_string())
    }

    /// Advances the simulation by `seconds` of simulated time (whole control periods). After
    /// a fault it does nothing.
    pub fn advance(&mut self, seconds: f64) -> Result<(), String> {
        if !(seconds.is_finite() && (0.0..=MAX_ADVANCE).contains(&seconds)) {
            return Err(format!(
                "cannot advance by {seconds} s: give a time in [0, {MAX_ADVANCE}] s"
            ));
        }
        let end = self.plant.time() + seconds;
        let half = 0.5 * self.plant.control_period();
        while self.fault.is_none() && self.plant.time() + half < end {
            if let Err(e) = self.tick() {
                self.fault = Some(e);
                self.fallen = true;
            }
        }
        Ok(())
    }

    /// One control period.
    fn tick(&mut self) -> Result<(), String> {
        let obs = self.plant.observe();
        let mut state = RobotState::from_generalized(obs.time, &obs.q, &obs.v)
            .map_err(|e| format!("controller: {e}"))?;
        state.terrain = self.terrain_below(&obs.q);
        if obs.foot_contacts.len() == 4 {
            state.contacts = Some(std::array::from_fn(|i| obs.foot_contacts[i]));
        }
        let dt = self.plant.control_period();
        self.command = self.next_command(dt);
        let previous = self.controller.output().diagnostics.phases;
        let mut torques = self
            .controller
            .tick(&state, &self.command)
            .map_err(|e| format!("controller at t = {:.3} s: {e}", state.time))?
            .torques;
        if self.pending.is_some() && self.at_cycle_start(&previous) {
            self.switch()?;
            torques = self
                .controller
                .tick(&state, &self.command)
                .map_err(|e| format!("controller at t = {:.3} s: {e}", state.time))?
                .torques;
        }
        self.plant.step(&torques).map_err(|e| format!("plant: {e}"))?;
        self.ticks += 1;
        self.check_fallen();
        if self.plant.time() + 1e-9 >= self.next_sample {
            self.record();
            self.next_sample += SAMPLE_PERIOD;
        }
        Ok(())
    }

    /// Whether the tick just done started a trot cycle (FL lifted off), or the gait stands.
    fn at_cycle_start(&self, previous: &[LegPhase; 4]) -> bool {
        let d = &self.controller.output().diagnostics;
        d.mode == GaitMode::Standing || (previous[0].is_stance() && !d.phases[0].is_stance())
    }

    /// The pending controller takes over.
    fn switch(&mut self) -> Result<(), String> {
        let Some(pending) = self.pending.take() else { return Ok(()) };
        let estimate = self.controller.output().diagnostics.mass_estimate;
        let mut params = self.params.clone();
        params.smc = pending.smc;
        let [low, high] = params.smc.mass_range;
        params.smc.initial_mass = match (self.controller.kind(), pending.kind) {
            (ControllerKind::CentroidalSmc, ControllerKind::CentroidalSmc) => {
                estimate.clamp(low, high)
            }
            _ => SmcParams::default().initial_mass.clamp(low, high),
        };
        self.controller = Controller::new(self.plant.model().clone(), params.clone(), pending.kind)
            .map_err(|e| e.to_string())?;
        self.params = params;
        Ok(())
    }

    /// The command ramped toward the target over `dt`.
    fn next_command(&self, dt: f64) -> Command {
        let step = SPEED_RAMP * dt;
        let toward = |from: f64, to: f64| from + (to - from).clamp(-step, step);
        let trot = self.plant.time() >= TROT_START - 1e-9;
        let (forward, lateral) = if trot {
            (
                toward(self.command.forward_speed, self.target.0),
                toward(self.command.lateral_speed, self.target.1),
            )
        } else {
            (0.0, 0.0)
        };
        Command { forward_speed: forward, lateral_speed: lateral, trot, ..Command::default() }
    }

    /// The ground under the torso as the robot would estimate it: the plane through the
    /// ground below the front and rear hips, along the heading.
    fn terrain_below(&self, q: &[f64]) -> controller::Terrain {
        let heading = spatial::SE3::unit_quaternion_xyzw(&q[3..7]) * Vector3::x();
        let yaw = heading.y.atan2(heading.x);
        let (height, slope) =
            self.plant.terrain().plane_between(q[0], q[1], yaw, sim::VEHICLE_HIP_HALF_BASE);
        controller::Terrain { height, slope }
    }

    fn check_fallen(&mut self) {
        let q = self.plant.q();
        let height = self.plant.base_height().unwrap_or(0.0);
        // The torso's up axis in the world: the third column of R(q), whose z is 1 - 2(x^2 + y^2).
        let up_z = 1.0 - 2.0 * (q[3] * q[3] + q[4] * q[4]);
        if height < 0.35 || up_z < std::f64::consts::FRAC_1_SQRT_2 {
            self.fallen = true;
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
        ]);
    }

    /// The plot samples recorded since the last call ([`SAMPLE_WIDTH`] values each), emptied.
    pub fn take_samples(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.samples)
    }

    /// What the page shows now.
    pub fn state(&self) -> DemoState {
        let q = self.plant.q();
        let v = self.plant.v();
        let d = &self.controller.output().diagnostics;
        // World velocity of the base: R v_base.
        let r = spatial::SE3::unit_quaternion_xyzw(&q[3..7]);
        let world = r * Vector3::new(v[0], v[1], v[2]);
        let heading = r * Vector3::x();
        let yaw = heading.y.atan2(heading.x);
        let (c, s) = (yaw.cos(), yaw.sin());
        let load = self.plant.load();
        let carried = load.as_ref().is_some_and(|l| !l.lifting);
        let obs = self.plant.observe();
        let height =
            if self.ticks == 0 { self.plant.base_height().unwrap_or(0.0) } else { d.height };
        DemoState {
            t: self.plant.time(),
            z: height,
            z_des: self.command.height,
            vx: c * world.x + s * world.y,
            vy: -s * world.x + c * world.y,
            vx_command: self.command.forward_speed,
            vy_command: self.command.lateral_speed,
            vx_target: self.target.0,
            vy_target: self.target.1,
            mass_estimate: d.mass_estimate,
            mass_true: self.plant.model().total_mass()
                + if carried { load.as_ref().map_or(0.0, |l| l.mass) } else { 0.0 },
            controller: self.controller.kind(),
            pending: self.pending.as_ref().map(|p| p.kind),
            fallen: self.fallen,
            load_present: load.is_some(),
            load_carried: carried,
            load_on: self.plant.report().load_on,
            load_mass: load.as_ref().map_or(0.0, |l| l.mass),
            x: q[0],
            y: q[1],
            contacts: std::array::from_fn(|i| obs.foot_contacts.get(i).copied().unwrap_or(false)),
            trotting: d.mode != GaitMode::Standing,
        }
    }

    /// Names of the links, in the order of [`Demo::transforms`].
    pub fn link_names(&self) -> Vec<String> {
        self.links.iter().map(|&k| self.plant.model().frames()[k].name.clone()).collect()
    }

    /// The world transform of every link (the feet are links), then of the load: 16 values
    /// each, a **column-major** 4 x 4 matrix (WebGL's and three.js's order). The load's is all
    /// zeros while there is none.
    pub fn transforms(&mut self, out: &mut Vec<f32>) {
        out.clear();
        let model = self.plant.model();
        // The plant's q is always a valid configuration, so kinematics cannot fail.
        let placed = spatial::forward_kinematics(model, &mut self.data, self.plant.q())
            .and_then(|()| spatial::update_frame_placements(model, &mut self.data));
        for &k in &self.links {
            let h = if placed.is_ok() {
                self.data.frame_placements()[k].to_homogeneous()
            } else {
                nalgebra::Matrix4::identity()
            };
            out.extend(h.as_slice().iter().map(|&x| x as f32));
        }
        match self.plant.load() {
            Some(load) => {
                let h = nalgebra::Isometry3::from_parts(load.position.into(), load.orientation)
                    .to_homogeneous();
                out.extend(h.as_slice().iter().map(|&x| x as f32));
            }
            None => out.extend([0.0f32; 16]),
        }
    }

    /// The scene for the renderer as JSON: the links (names), the visual shapes on them with
    /// their placement in the link (column-major 4 x 4), the load's size, and the terrain.
    pub fn scene_json(&self) -> String {
        let model = self.plant.model();
        let mut shapes = Vec::new();
        for g in model.geometries().iter().filter(|g| g.role == spatial::GeometryRole::Visual) {
            let Some(link) = self.links.iter().position(|&k| k == g.frame) else { continue };
            let shape = match &g.shape {
                Shape::Box { size } => {
                    serde_json::json!({"type": "box", "size": [size.x, size.y, size.z]})
                }
                Shape::Cylinder { radius, length } => {
                    serde_json::json!({"type": "cylinder", "radius": radius, "length": length})
                }
                Shape::Sphere { radius } => serde_json::json!({"type": "sphere", "radius": radius}),
                Shape::Mesh { .. } => continue,
            };
            let placement: Vec<f64> = g.placement.to_homogeneous().as_slice().to_vec();
            shapes.push(serde_json::json!({"link": link, "name": g.link, "shape": shape, "placement": placement}));
        }
        let terrain = match self.terrain {
            TerrainChoice::Flat => serde_json::json!({"type": "flat"}),
            TerrainChoice::Slope => {
                serde_json::json!({"type": "slope", "start": SLOPE.0, "angle": SLOPE.1})
            }
        };
        serde_json::json!({
            "links": self.link_names(),
            "shapes": shapes,
            "load": {"size": LOAD_SIZE},
            "terrain": terrain,
            "samplePeriod": SAMPLE_PERIOD,
            "sampleWidth": SAMPLE_WIDTH,
            "controlPeriod": self.plant.control_period(),
        })
        .to_string()
    }
}

fn new_plant(terrain: TerrainChoice) -> Result<Plant, String> {
    let scenario = Scenario { terrain: terrain.terrain(), ..Scenario::default() };
    Plant::new(&scenario).map_err(|e| e.to_string())
}
