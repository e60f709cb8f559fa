//! Scenarios as data: the robot, terrain, contact parameters, initial state, events in time
//! and the sensor model, read from JSON with serde. Every field has a default (the paper's
//! vehicle standing on flat ground), unknown fields are refused, and a value the plant
//! cannot use is refused with the field's path.
//!
//! ```
//! let scenario = sim::Scenario::from_json(r#"{
//!     "model": {"robot": {"builtin": "go1"}},
//!     "terrain": {"type": "flat_then_slope", "start": 2.0, "angle": 0.1},
//!     "events": [
//!         {"type": "load_drop", "time": 1.0, "mass": 30, "size": [0.6, 0.3, 0.2], "drop_height": 0.2},
//!         {"type": "load_removal", "time": 4.0}
//!     ]
//! }"#).unwrap();
//! assert_eq!(scenario.events.len(), 2);
//! assert_eq!(scenario.model.robot, sim::Robot::Builtin("go1".into()));
//! let err = sim::Scenario::from_json(r#"{"terrain": {"type": "flat", "hieght": 1}}"#).unwrap_err();
//! assert!(err.to_string().contains("hieght"), "{err}");
//! ```

use models::{Description, UrdfSource};
use serde::{Deserialize, Serialize};
use spatial::{Model, SE3, Vector3, urdf};

use crate::contact::ContactParams;
use crate::error::{Result, SimError, invalid};
use crate::sensor::SensorModel;
use crate::terrain::Terrain;

/// A whole scenario.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Scenario {
    /// The robot.
    pub model: ModelSpec,
    /// Gravity (m/s^2); replaces the model's.
    pub gravity: Gravity,
    /// Control period and sub-steps.
    pub integration: Integration,
    /// The ground.
    pub terrain: Terrain,
    /// Contact parameters and contact geometry.
    pub contact: ContactSpec,
    /// Joint friction, damping and position limits.
    pub joints: JointDynamics,
    /// The state at t = 0.
    pub initial: InitialState,
    /// Events in time, in any order.
    pub events: Vec<Event>,
    /// What the controller is given.
    pub sensor: SensorModel,
}

/// Gravity as a 3-vector, `(0, 0, -9.81)` by default.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Gravity(pub [f64; 3]);

impl Default for Gravity {
    fn default() -> Self {
        Gravity([0.0, 0.0, -9.81])
    }
}

/// Where the robot comes from: `{"robot": {"builtin": "go1"}}` (default: the paper's vehicle),
/// `{"robot": {"description": {...}}}` or `{"robot": {"urdf": {"text": "..."}}}`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ModelSpec {
    /// The robot.
    pub robot: Robot,
    /// Weld the URDF's root link to the world instead of giving it a free-flyer.
    pub fixed_base: bool,
}

/// A robot: a quadruped with its [`Description`] (built in or given), or a bare URDF.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Robot {
    /// A built-in robot of [`models::BUILTIN`], by name (`vehicle`, `go1`, ...): its
    /// [`Description::builtin`].
    Builtin(String),
    /// A description given in full (checked as [`Description::from_json`] checks one).
    Description(Box<Description>),
    /// A bare URDF: no legs known. Its contact points are its collision spheres and box
    /// corners, its posture the neutral configuration, and its feet (the observation's
    /// `foot_contacts`) its collision spheres in model order.
    Urdf(UrdfSource),
}

impl Default for Robot {
    /// The paper's vehicle.
    fn default() -> Self {
        Robot::Builtin("vehicle".into())
    }
}

impl ModelSpec {
    /// The robot's description: the built-in one or the one given; `None` for a bare URDF.
    pub fn description(&self) -> Result<Option<Description>> {
        match &self.robot {
            Robot::Builtin(name) => Description::builtin(name)
                .map(Some)
                .map_err(|e| from_models("model.robot.builtin", e)),
            Robot::Description(d) => Ok(Some(d.as_ref().clone())),
            Robot::Urdf(_) => Ok(None),
        }
    }

    /// Reads the model: the description's ([`Description::model`], its limits in place of the
    /// URDF's) or the bare URDF's.
    pub fn load(&self) -> Result<Model> {
        self.model_of(self.description()?.as_ref())
    }

    /// The model of the robot whose description (if any) is `description`.
    pub(crate) fn model_of(&self, description: Option<&Description>) -> Result<Model> {
        let root = if self.fixed_base { urdf::Root::Fixed } else { urdf::Root::FreeFlyer };
        let Some(d) = description else {
            let Robot::Urdf(source) = &self.robot else {
                return Err(invalid("model.robot", "a described robot needs its description"));
            };
            return Ok(match source {
                UrdfSource::Path(path) => urdf::from_path(path, root)?,
                UrdfSource::Text(text) => urdf::from_str(text, root)?,
                UrdfSource::Builtin(name) => urdf::from_str(
                    models::builtin_urdf(name).map_err(|e| from_models("model.robot.urdf", e))?,
                    root,
                )?,
            });
        };
        let field = self.robot_field();
        let free = d.model().map_err(|e| from_models(field, e))?;
        if !self.fixed_base {
            return Ok(free);
        }
        let text = d.urdf_text().map_err(|e| from_models(field, e))?;
        let mut welded = urdf::from_str(&text, root)?;
        for joint in free.joints().iter().filter(|j| j.kind != spatial::JointKind::FreeFlyer) {
            welded = welded.with_joint_limits(&joint.name, joint.limits)?;
        }
        Ok(welded)
    }

    /// The field that names the robot in errors: `model.robot.builtin`, and so on.
    pub(crate) fn robot_field(&self) -> &'static str {
        match self.robot {
            Robot::Builtin(_) => "model.robot.builtin",
            Robot::Description(_) => "model.robot.description",
            Robot::Urdf(_) => "model.robot.urdf",
        }
    }

    /// Checks what can be checked without reading a URDF: a built-in name, a description's
    /// values.
    fn validate(&self) -> Result<()> {
        match &self.robot {
            Robot::Builtin(name) if !models::BUILTIN.contains(&name.as_str()) => Err(invalid(
                "model.robot.builtin",
                format!(
                    "no built-in robot is named '{name}' (the built-in robots: {})",
                    models::BUILTIN.join(", ")
                ),
            )),
            Robot::Description(d) => Description::from_json(&d.to_json())
                .map(|_| ())
                .map_err(|e| from_models("model.robot.description", e)),
            _ => Ok(()),
        }
    }
}

/// A `models` error as the plant's: a URDF's error stays the dynamics library's, the rest is
/// a fault of the scenario's `field`.
fn from_models(field: &str, error: models::Error) -> SimError {
    match error {
        models::Error::Urdf(e) => SimError::Dynamics(e),
        e => invalid(field, e.to_string()),
    }
}

/// Time stepping.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Integration {
    /// The controller's period: torques are held over it (s).
    pub control_period: f64,
    /// Semi-implicit Euler sub-steps per control period.
    pub substeps: usize,
    /// A kinetic energy above that of the whole system moving at this speed is a divergence
    /// (m/s).
    pub divergence_speed: f64,
}

impl Integration {
    /// The length of one sub-step (s).
    pub fn substep(&self) -> f64 {
        self.control_period / self.substeps as f64
    }
}

impl Default for Integration {
    /// 1 ms control period, two sub-steps of 0.5 ms (see the crate documentation).
    fn default() -> Self {
        Integration { control_period: 1e-3, substeps: 2, divergence_speed: 50.0 }
    }
}

/// The contact parameters and the contact geometry beyond the model's collision shapes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ContactSpec {
    /// Robot and load against the ground (each contact point's gains lowered to what the
    /// sub-step takes for the mass it moves; see the crate documentation).
    pub ground: ContactParams,
    /// Load against the torso's top face (lowered alike for a light load).
    pub load: ContactParams,
    /// Spheres added to the feet, collision spheres and box corners of the model; absent:
    /// the description's `contact_spheres` (the vehicle's knees), none for a bare URDF.
    pub extra_spheres: Option<Vec<ExtraSphere>>,
    /// Points per side of the grid sampled on the load's bottom and top faces (corners
    /// included) that press on the torso's top face; at least 2.
    pub load_grid: usize,
}

impl Default for ContactSpec {
    fn default() -> Self {
        ContactSpec {
            ground: ContactParams::default(),
            load: ContactParams::load_default(),
            extra_spheres: None,
            load_grid: 3,
        }
    }
}

/// A contact sphere on a frame of the model (`frame`, `offset` in it, `radius`): the
/// description's [`models::Sphere`].
pub type ExtraSphere = models::Sphere;

/// The joint whose body carries `sphere`, and its centre's placement in that joint's frame.
/// An error names `field` (e.g. `contact.extra_spheres[2].frame`) when the frame is unknown or
/// fixed to the world.
pub(crate) fn sphere_on_body(
    sphere: &ExtraSphere,
    model: &Model,
    field: &str,
) -> Result<(usize, SE3)> {
    let index = model.frame_index(&sphere.frame).map_err(|e| invalid(field, e.to_string()))?;
    let frame = &model.frames()[index];
    let joint = frame
        .parent_joint
        .ok_or_else(|| invalid(field, format!("'{}' is fixed to the world", sphere.frame)))?;
    Ok((joint, frame.placement * SE3::from_translation(Vector3::from(sphere.offset))))
}

/// Joint damping, Coulomb friction and position limits for every joint but the free-flyer;
/// damping and friction absent: each joint's `Joint::damping` and `Joint::friction` (the
/// URDF's `<dynamics>`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct JointDynamics {
    /// Viscous damping (N m s/rad).
    pub damping: Option<f64>,
    /// Coulomb friction (N m).
    pub friction: Option<f64>,
    /// The joint speed over which Coulomb friction rises from 0 to full (`tanh(v / this)`),
    /// the regularisation that keeps it from chattering (rad/s).
    pub friction_velocity: f64,
    /// Whether the joints' position limits (the model's, the description's `range` in place
    /// of the URDF's) push back: a stiff, damped spring beyond each finite limit (see the
    /// crate documentation). Default true.
    pub position_limits: bool,
}

impl Default for JointDynamics {
    fn default() -> Self {
        JointDynamics {
            damping: None,
            friction: None,
            friction_velocity: 0.01,
            position_limits: true,
        }
    }
}

/// The state at t = 0. The base fields apply to a floating base (a fixed base stays at the
/// world origin).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct InitialState {
    /// Base origin's x and y (m).
    pub base_xy: [f64; 2],
    /// Base origin's height above the terrain below it (m); absent: the description's
    /// `standing_height`, or for a bare URDF the height at which its lowest contact point (at
    /// the initial posture and orientation) just touches the terrain below the base origin.
    pub base_height: Option<f64>,
    /// Base roll, pitch, yaw (rad, URDF convention `Rz Ry Rx`).
    pub base_rpy: [f64; 3],
    /// Base twist in the base frame, linear first (m/s, rad/s).
    pub base_velocity: [f64; 6],
    /// The model's configuration after the base (nq - 7 values; nq for a fixed base), inside
    /// the joints' position limits; absent: the description's standing posture, or the
    /// neutral configuration of a bare URDF.
    pub joint_positions: Option<Vec<f64>>,
    /// Joint rates (nv - 6 values; nv for a fixed base); absent: zero.
    pub joint_velocities: Option<Vec<f64>>,
}

/// Something that happens at a time.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Event {
    /// A box appears above the torso's top face and falls onto it.
    LoadDrop(LoadDrop),
    /// The load is lifted off.
    LoadRemoval(LoadRemoval),
    /// A constant world force on the torso.
    Push(Push),
}

/// A box that appears above the torso's top face, level, and falls onto it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadDrop {
    /// When (s).
    pub time: f64,
    /// Mass (kg).
    pub mass: f64,
    /// Side lengths along its x, y, z (m).
    pub size: [f64; 3],
    /// Gap between the load's bottom face and the torso's top face when it appears (m).
    pub drop_height: f64,
    /// Where above the top face's centre, along the torso's heading (m).
    #[serde(default)]
    pub offset: [f64; 2],
    /// Yaw relative to the torso's heading (rad).
    #[serde(default)]
    pub yaw: f64,
    /// Initial world velocity (m/s); absent: the torso's velocity there, so that the load
    /// falls on a moving robot as if it had been carried along.
    #[serde(default)]
    pub velocity: Option<[f64; 3]>,
}

/// The load lifted off: carried straight up at `lift_speed` by something outside the
/// simulation (nothing the robot does can hold it down), then removed after `lift_duration`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadRemoval {
    /// When the lift starts (s).
    pub time: f64,
    /// Upward speed (m/s).
    #[serde(default = "default_lift_speed")]
    pub lift_speed: f64,
    /// How long it is carried before it is removed (s).
    #[serde(default = "default_lift_duration")]
    pub lift_duration: f64,
}

/// A constant world force on the torso over a time window.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Push {
    /// When it starts (s).
    pub time: f64,
    /// How long it lasts (s).
    pub duration: f64,
    /// The force (N, world frame).
    pub force: [f64; 3],
    /// Where it acts, in the torso frame (m).
    #[serde(default)]
    pub point: [f64; 3],
}

/// 1 m/s: lifted clear of the torso in a few milliseconds.
fn default_lift_speed() -> f64 {
    1.0
}

/// 0.5 s: half a metre up before it is removed.
fn default_lift_duration() -> f64 {
    0.5
}

impl Event {
    /// When it happens (s).
    pub fn time(&self) -> f64 {
        match self {
            Event::LoadDrop(e) => e.time,
            Event::LoadRemoval(e) => e.time,
            Event::Push(e) => e.time,
        }
    }

    /// Checks the event's own values (not the load's life), naming a field through `field`.
    pub(crate) fn validate_values(&self, field: &dyn Fn(&str) -> String) -> Result<()> {
        let t = self.time();
        if !(t.is_finite() && t >= 0.0) {
            return Err(invalid(field("time"), format!("{t} s must be finite and non-negative")));
        }
        match self {
            Event::LoadDrop(d) => {
                positive(&field("mass"), &[d.mass])?;
                positive(&field("size"), &d.size)?;
                if !(d.drop_height.is_finite() && d.drop_height >= 0.0) {
                    return Err(invalid(field("drop_height"), "must be finite and non-negative"));
                }
                if !(d.offset.iter().all(|x| x.is_finite()) && d.yaw.is_finite()) {
                    return Err(invalid(field("offset"), "offset and yaw must be finite"));
                }
                if !d.velocity.iter().flatten().all(|x| x.is_finite()) {
                    return Err(invalid(field("velocity"), "must be finite"));
                }
            }
            Event::LoadRemoval(r) => {
                positive(&field("lift_speed"), &[r.lift_speed])?;
                positive(&field("lift_duration"), &[r.lift_duration])?;
            }
            Event::Push(p) => {
                positive(&field("duration"), &[p.duration])?;
                if !p.force.iter().chain(&p.point).all(|x| x.is_finite()) {
                    return Err(invalid(field("force"), "force and point must be finite"));
                }
            }
        }
        Ok(())
    }
}

impl Push {
    /// Whether it acts on the sub-step starting at `t` of length `dt` (to the nearest
    /// sub-step).
    pub(crate) fn acts_at(&self, t: f64, dt: f64) -> bool {
        reached(t, self.time, dt) && !reached(t, self.time + self.duration, dt)
    }
}

/// Whether `at` falls on or before the sub-step starting at `t` (to the nearest sub-step).
pub(crate) fn reached(t: f64, at: f64, dt: f64) -> bool {
    at <= t + 0.5 * dt
}

impl Scenario {
    /// The extra contact spheres, `contact.extra_spheres` or when absent the description's
    /// `contact_spheres`, with the field that names them in errors.
    pub(crate) fn extra_spheres<'a>(
        &'a self,
        description: Option<&'a Description>,
    ) -> (&'a [ExtraSphere], String) {
        match (&self.contact.extra_spheres, description) {
            (Some(spheres), _) => (spheres, "contact.extra_spheres".into()),
            (None, Some(d)) => {
                (&d.contact_spheres, format!("{}.contact_spheres", self.model.robot_field()))
            }
            (None, None) => (&[], String::new()),
        }
    }

    /// Reads a scenario from JSON; an error names the field and shows the line it is on.
    pub fn from_json(text: &str) -> Result<Scenario> {
        let scenario: Scenario = serde_json::from_str(text).map_err(|e| {
            let line = text.lines().nth(e.line().saturating_sub(1)).unwrap_or("").trim();
            SimError::Parse(if line.is_empty() { e.to_string() } else { format!("{e}: `{line}`") })
        })?;
        scenario.validate()?;
        Ok(scenario)
    }

    /// The scenario as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a scenario has only JSON-representable fields")
    }

    /// Checks every value the plant will use; an error names the field's path.
    pub fn validate(&self) -> Result<()> {
        if !self.gravity.0.iter().all(|g| g.is_finite()) {
            return Err(invalid("gravity", "must be finite"));
        }
        self.model.validate()?;
        self.validate_integration()?;
        self.terrain.validate("terrain")?;
        self.contact.ground.validate("contact.ground")?;
        self.contact.load.validate("contact.load")?;
        self.validate_contact_geometry()?;
        self.validate_joints()?;
        self.validate_initial()?;
        self.validate_events()?;
        self.sensor.validate("sensor")
    }

    fn validate_integration(&self) -> Result<()> {
        let i = &self.integration;
        if !(i.control_period.is_finite() && i.control_period > 0.0) {
            return Err(invalid(
                "integration.control_period",
                format!("{} s must be positive", i.control_period),
            ));
        }
        if i.substeps == 0 {
            return Err(invalid("integration.substeps", "must be at least 1"));
        }
        if !(i.divergence_speed.is_finite() && i.divergence_speed > 0.0) {
            return Err(invalid("integration.divergence_speed", "must be positive"));
        }
        Ok(())
    }

    fn validate_contact_geometry(&self) -> Result<()> {
        if self.contact.load_grid < 2 {
            return Err(invalid("contact.load_grid", "must be at least 2 (the corners)"));
        }
        for (k, s) in self.contact.extra_spheres.iter().flatten().enumerate() {
            if !(s.radius.is_finite() && s.radius > 0.0) {
                return Err(invalid(
                    format!("contact.extra_spheres[{k}].radius"),
                    "must be positive",
                ));
            }
            if !s.offset.iter().all(|x| x.is_finite()) {
                return Err(invalid(
                    format!("contact.extra_spheres[{k}].offset"),
                    "must be finite",
                ));
            }
        }
        Ok(())
    }

    fn validate_joints(&self) -> Result<()> {
        let j = &self.joints;
        for (name, value) in [("damping", j.damping), ("friction", j.friction)] {
            if let Some(x) = value.filter(|x| !(x.is_finite() && *x >= 0.0)) {
                return Err(invalid(
                    format!("joints.{name}"),
                    format!("{x} must be finite and non-negative"),
                ));
            }
        }
        if !(j.friction_velocity.is_finite() && j.friction_velocity > 0.0) {
            return Err(invalid("joints.friction_velocity", "must be positive"));
        }
        Ok(())
    }

    fn validate_initial(&self) -> Result<()> {
        let s = &self.initial;
        let finite = |field: &str, x: &[f64]| match x.iter().position(|v| !v.is_finite()) {
            Some(k) => Err(invalid(format!("initial.{field}[{k}]"), "must be finite")),
            None => Ok(()),
        };
        finite("base_xy", &s.base_xy)?;
        finite("base_height", s.base_height.as_slice())?;
        finite("base_rpy", &s.base_rpy)?;
        finite("base_velocity", &s.base_velocity)?;
        finite("joint_positions", s.joint_positions.as_deref().unwrap_or(&[]))?;
        finite("joint_velocities", s.joint_velocities.as_deref().unwrap_or(&[]))
    }

    /// Event values, and the load's life: a drop needs no load on, a removal needs one.
    fn validate_events(&self) -> Result<()> {
        let mut load_on = false;
        for (k, event) in self.events_in_order() {
            let field = |name: &str| format!("events[{k}].{name}");
            event.validate_values(&field)?;
            match event {
                Event::LoadDrop(_) if load_on => {
                    return Err(invalid(
                        field("time"),
                        "a load is already on the robot: remove it first",
                    ));
                }
                Event::LoadRemoval(_) if !load_on => {
                    return Err(invalid(
                        field("time"),
                        "no load has been dropped before this removal",
                    ));
                }
                Event::LoadDrop(_) => load_on = true,
                Event::LoadRemoval(_) => load_on = false,
                Event::Push(_) => {}
            }
        }
        Ok(())
    }

    /// The events with their index in [`Scenario::events`], in time order (stable).
    pub(crate) fn events_in_order(&self) -> Vec<(usize, &Event)> {
        let mut events: Vec<(usize, &Event)> = self.events.iter().enumerate().collect();
        events.sort_by(|a, b| a.1.time().total_cmp(&b.1.time()));
        events
    }
}

/// Every value must be finite and positive.
fn positive(field: &str, x: &[f64]) -> Result<()> {
    match x.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
        Some(v) => Err(invalid(field, format!("{v} must be positive"))),
        None => Ok(()),
    }
}
