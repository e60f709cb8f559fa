//! The plant: the robot, the ground, the payload and the scripted events, stepped one control
//! period at a time with the torques a controller gives.

use models::Description;
use spatial::{Data, JointKind, Model, SE3, Vector3};

use crate::contact::{ContactLaw, ContactPoint, ContactReport, GroundContacts};
use crate::error::{Result, SimError, check_finite, invalid};
use crate::integrator::Articulation;
use crate::limits::PositionLimits;
use crate::payload::{LoadState, Payload, TopFace};
use crate::robot::{RobotSetup, mass_matrix_inverse, point_rates};
use crate::scenario::{ContactSpec, Event, LoadDrop, LoadRemoval, Push, Scenario, reached};
use crate::sensor::{Observation, Sensor};
use crate::terrain::Terrain;

/// What happened over the last control period.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// Simulated time at the end of the period (s).
    pub time: f64,
    /// The torques applied to the actuated joints, after clamping to the effort limits (N m):
    /// an infinite limit (a URDF `<limit>` without `effort`) is none, and a limit of 0 holds
    /// the joint's torque at 0.
    pub torque: Vec<f64>,
    /// Whether each actuated joint's command was clamped.
    pub saturated: Vec<bool>,
    /// The load's force on the torso, averaged over the period (N, world); zero without load.
    pub load_force: Vector3,
    /// Whether the load touches the torso's top face at the end of the period.
    pub load_on: bool,
}

/// The load's drops and removals in time order, the next one to fire, and the torso face
/// the load lands on.
#[derive(Clone, Debug)]
struct LoadSchedule {
    face: TopFace,
    events: Vec<LoadEvent>,
    next: usize,
}

#[derive(Clone, Copy, Debug)]
enum LoadEvent {
    Drop(LoadDrop),
    Removal(LoadRemoval),
}

/// The simulator. Build it from a [`Scenario`], then alternate [`Plant::observe`] and
/// [`Plant::step`].
///
/// ```
/// let mut plant = sim::Plant::new(&sim::Scenario::default())?;
/// let hold = vec![0.0; plant.actuated_joints().len()];
/// for _ in 0..10 {
///     let _seen = plant.observe(); // what a state estimator would give
///     plant.step(&hold)?;          // one control period with these joint torques
/// }
/// assert!((plant.time() - 10.0 * plant.control_period()).abs() < 1e-12);
/// # Ok::<(), sim::SimError>(())
/// ```
#[derive(Clone, Debug)]
pub struct Plant {
    robot: Articulation,
    description: Option<Description>,
    /// Index in the ground contacts of each foot (leg order for a described robot).
    feet: Vec<usize>,
    /// Where a load lands, if the robot has such a face.
    face: Option<TopFace>,
    limits: PositionLimits,
    /// Index in v of the first actuated coordinate (6 for a floating base, else 0).
    actuated: usize,
    actuated_names: Vec<String>,
    effort: Vec<f64>,
    damping: Vec<f64>,
    friction: Vec<f64>,
    friction_velocity: f64,
    terrain: Terrain,
    contact: ContactSpec,
    ground: GroundContacts,
    loads: Option<LoadSchedule>,
    payload: Option<Payload>,
    pushes: Vec<Push>,
    sensor: Sensor,
    dt: f64,
    substeps: usize,
    divergence_speed: f64,
    substep_count: u64,
    report: Report,
}

impl LoadEvent {
    fn time(&self) -> f64 {
        match self {
            LoadEvent::Drop(d) => d.time,
            LoadEvent::Removal(r) => r.time,
        }
    }
}

impl Plant {
    /// The plant of a scenario, with the model it names.
    pub fn new(scenario: &Scenario) -> Result<Plant> {
        let description = scenario.model.description()?;
        let model = scenario.model.model_of(description.as_ref())?;
        Plant::build(model, description, scenario)
    }

    /// The plant of a scenario with a model given in code: `scenario.model` then only
    /// supplies the description (feet, standing posture and height, top face, contact
    /// spheres), whose names the model must have; a bare URDF's supplies nothing.
    pub fn with_model(model: Model, scenario: &Scenario) -> Result<Plant> {
        Plant::build(model, scenario.model.description()?, scenario)
    }

    fn build(model: Model, description: Option<Description>, scenario: &Scenario) -> Result<Plant> {
        scenario.validate()?;
        let model = model.with_gravity(Vector3::from(scenario.gravity.0));
        let floating = model.has_floating_base();
        if let Some(j) = model.joints().iter().skip(1).find(|j| j.kind == JointKind::FreeFlyer) {
            return Err(invalid(
                "model",
                format!(
                    "joint '{}' is a free-flyer below the root, which the plant does not support",
                    j.name
                ),
            ));
        }
        if let Some(k) =
            scenario.events.iter().position(|e| matches!(e, Event::Push(_))).filter(|_| !floating)
        {
            return Err(invalid(format!("events[{k}]"), "a push needs a floating base"));
        }
        let setup = RobotSetup::new(&model, scenario, description.as_ref())?;
        let integration = &scenario.integration;
        let dt = integration.substep();
        let ground = ground_contacts(&model, &setup.q, setup.points, scenario)?;
        let limits = PositionLimits::new(&model, &setup.q, dt, scenario.joints.position_limits)?;
        let actuated = if floating { 6 } else { 0 };
        let mut robot = Articulation::new(model, setup.q, "v")?;
        set_initial_velocity(&mut robot, scenario, actuated)?;
        robot.forward_kinematics()?;
        let loads = load_schedule(scenario, setup.face.as_ref())?;
        let (effort, damping, friction) = joint_parameters(robot.model(), scenario, actuated);
        let nv = robot.model().nv();
        let sensor = Sensor::new(&scenario.sensor, robot.model(), setup.feet.len(), "sensor")?;
        let mut plant = Plant {
            actuated_names: actuated_names(robot.model()),
            report: Report {
                time: 0.0,
                torque: vec![0.0; nv - actuated],
                saturated: vec![false; nv - actuated],
                load_force: Vector3::zeros(),
                load_on: false,
            },
            robot,
            description,
            sensor,
            feet: setup.feet,
            face: setup.face,
            limits,
            actuated,
            effort,
            damping,
            friction,
            friction_velocity: scenario.joints.friction_velocity,
            terrain: scenario.terrain.clone(),
            contact: scenario.contact.clone(),
            ground,
            loads,
            payload: None,
            pushes: pushes(scenario),
            dt,
            substeps: integration.substeps,
            divergence_speed: integration.divergence_speed,
            substep_count: 0,
        };
        plant.measure();
        Ok(plant)
    }

    /// Advances one control period with the joint torques `torque` (one per actuated joint,
    /// in model order), clamped to the model's effort limits.
    pub fn step(&mut self, torque: &[f64]) -> Result<&Report> {
        self.command(torque)?;
        // A push that has ended acts no more: dropped, so that a stream of short pushes (a
        // drag in the demo) costs what the pushes in force cost.
        let (now, dt) = (self.time(), self.dt);
        self.pushes.retain(|p| !crate::scenario::reached(now, p.time + p.duration, dt));
        self.ground.begin_period();
        if let Some(p) = &mut self.payload {
            p.begin_period();
        }
        let weight = 1.0 / self.substeps as f64;
        for _ in 0..self.substeps {
            self.substep(weight)?;
        }
        self.report.time = self.time();
        (self.report.load_force, self.report.load_on) =
            self.payload.as_ref().map_or((Vector3::zeros(), false), |p| p.torso_contact());
        self.measure();
        Ok(&self.report)
    }

    /// Adds an event while the plant runs, as if the scenario had listed it: a load drop, a
    /// load removal or a push, at `event`'s time (the current time or later). A drop needs no
    /// load on the robot and a removal needs one, counting the load events still to come; a
    /// load event must not come before one already scheduled.
    pub fn schedule(&mut self, event: Event) -> Result<()> {
        let now = self.time();
        event.validate_values(&|name| format!("event.{name}"))?;
        if event.time() < now - 0.5 * self.dt {
            return Err(invalid(
                "event.time",
                format!("{} s is in the past (now {now} s)", event.time()),
            ));
        }
        let load_event = match event {
            Event::Push(push) => {
                if self.actuated != 6 {
                    return Err(invalid("event", "a push needs a floating base"));
                }
                self.pushes.push(push);
                return Ok(());
            }
            Event::LoadDrop(drop) => LoadEvent::Drop(drop),
            Event::LoadRemoval(removal) => LoadEvent::Removal(removal),
        };
        if self.loads.is_none() {
            let face = self.face.clone().ok_or_else(|| invalid("event", NO_FACE))?;
            self.loads = Some(LoadSchedule { face, events: Vec::new(), next: 0 });
        }
        let loads = self.loads.as_mut().expect("just set");
        let pending = &loads.events[loads.next..];
        if let Some(last) = pending.last().filter(|last| last.time() > event.time()) {
            return Err(invalid(
                "event.time",
                format!("comes before a load event already scheduled at {} s", last.time()),
            ));
        }
        let mut load_on = self.payload.as_ref().is_some_and(|p| !p.state().lifting);
        for e in pending {
            load_on = matches!(e, LoadEvent::Drop(_));
        }
        match load_event {
            LoadEvent::Drop(_) if load_on => {
                return Err(invalid("event", "a load is already on the robot: remove it first"));
            }
            LoadEvent::Removal(_) if !load_on => {
                return Err(invalid("event", "there is no load on the robot to remove"));
            }
            _ => {}
        }
        loads.events.push(load_event);
        Ok(())
    }

    /// Checks and clamps the command into the report.
    fn command(&mut self, torque: &[f64]) -> Result<()> {
        let n = self.report.torque.len();
        if torque.len() != n {
            return Err(SimError::Dimension { what: "torque", expected: n, got: torque.len() });
        }
        check_finite("torque", torque, self.time())?;
        let report = &mut self.report;
        for (((applied, saturated), asked), limit) in
            report.torque.iter_mut().zip(&mut report.saturated).zip(torque).zip(&self.effort)
        {
            *applied = asked.clamp(-limit, *limit);
            *saturated = asked.abs() > *limit;
        }
        Ok(())
    }

    /// One semi-implicit Euler sub-step of every body; `weight` averages the contact forces
    /// over the period.
    fn substep(&mut self, weight: f64) -> Result<()> {
        let t = self.time();
        self.robot.forward_kinematics()?;
        self.fire_load_events(t)?;
        self.set_joint_torques()?;
        self.ground.apply(&mut self.robot, &self.terrain, weight, t)?;
        if let (Some(payload), Some(loads)) = (&mut self.payload, &self.loads) {
            payload.apply_contacts(&mut self.robot, &loads.face, &self.terrain, weight, t)?;
        }
        self.check_energy(t)?;
        self.apply_pushes(t);
        self.robot.advance(self.dt, t)?;
        if let Some(payload) = &mut self.payload {
            payload.advance(self.dt, t)?;
        }
        self.substep_count += 1;
        Ok(())
    }

    /// Drops, lifts and removes the load when their time has come.
    fn fire_load_events(&mut self, t: f64) -> Result<()> {
        if self.payload.as_ref().is_some_and(|p| p.is_gone(t)) {
            self.payload = None;
        }
        let Some(loads) = &mut self.loads else { return Ok(()) };
        while let Some(&event) =
            loads.events.get(loads.next).filter(|e| reached(t, e.time(), self.dt))
        {
            match event {
                LoadEvent::Drop(drop) => {
                    let gravity = self.robot.model().gravity();
                    self.payload = Some(Payload::drop_onto(
                        &drop,
                        &loads.face,
                        &self.robot,
                        &self.contact,
                        self.dt,
                        gravity,
                    )?);
                }
                LoadEvent::Removal(r) => {
                    if let Some(p) = &mut self.payload {
                        p.lift(r.lift_speed, r.time + r.lift_duration);
                    }
                }
            }
            loads.next += 1;
        }
        Ok(())
    }

    /// The command plus joint damping, regularised Coulomb friction and the position limits'
    /// springs, on the actuated joints (the base's part of `tau` stays zero).
    fn set_joint_torques(&mut self) -> Result<()> {
        let a = self.actuated;
        for k in 0..self.report.torque.len() {
            let rate = self.robot.v[a + k];
            let friction = if self.friction[k] > 0.0 {
                self.friction[k] * (rate / self.friction_velocity).tanh()
            } else {
                0.0
            };
            self.robot.tau[a + k] = self.report.torque[k] - self.damping[k] * rate - friction;
        }
        let (model, q, v, tau) = self.robot.torque_inputs();
        self.limits.add_torques(model, q, v, tau)
    }

    /// Stops the run when the kinetic energy exceeds that of everything moving at the
    /// divergence speed.
    fn check_energy(&self, t: f64) -> Result<()> {
        let (load_energy, load_mass) =
            self.payload.as_ref().map_or((0.0, 0.0), |p| (p.kinetic_energy(), p.mass()));
        let energy = self.robot.kinetic_energy() + load_energy;
        let bound =
            0.5 * (self.robot.model().total_mass() + load_mass) * self.divergence_speed.powi(2);
        if energy.is_finite() && energy <= bound {
            return Ok(());
        }
        let culprit = self.strongest_contact();
        Err(SimError::Divergence {
            time: t,
            reason: format!(
                "kinetic energy {energy:.4e} J exceeds {bound:.4e} J, everything moving at {} m/s{culprit}",
                self.divergence_speed
            ),
        })
    }

    /// The contact that pushed hardest in the sub-step, robot's or load's, for a divergence
    /// report.
    fn strongest_contact(&self) -> String {
        let strongest =
            [self.ground.strongest(), self.payload.as_ref().and_then(Payload::strongest)]
                .into_iter()
                .flatten()
                .max_by(|a, b| a.1.total_cmp(&b.1));
        match strongest {
            Some((name, force, depth)) => format!(
                "; the strongest contact is '{name}': {force:.4e} N at a depth of {:.3} mm",
                depth * 1e3
            ),
            None => "; no contact pushes".to_string(),
        }
    }

    fn apply_pushes(&mut self, t: f64) {
        for push in self.pushes.iter().filter(|p| p.acts_at(t, self.dt)) {
            let at = self.robot.placement(0).act_point(&Vector3::from(push.point));
            self.robot.apply_force(0, &at, &Vector3::from(push.force));
        }
    }

    /// Feeds the sensor with the true state.
    fn measure(&mut self) {
        let reports = self.ground.reports();
        let feet = self.feet.iter().map(|&k| reports[k].in_contact);
        let time = self.time();
        self.sensor.measure(time, &self.robot.q, &self.robot.v, feet);
    }

    /// What the controller sees now (after the sensor's noise and delay): the state as an
    /// estimator would give it, the IMU's last sample, the joint encoders, the foot contacts.
    pub fn observe(&self) -> &Observation {
        self.sensor.latest()
    }

    /// Where the IMU is: its frame's placement in the base body's frame (the scenario's
    /// `sensor.imu.frame`, identity when absent; in the world for a fixed base).
    pub fn imu_placement(&self) -> &SE3 {
        self.sensor.imu_placement()
    }

    /// The report of the last control period.
    pub fn report(&self) -> &Report {
        &self.report
    }

    /// Simulated time (s), counted in sub-steps so that it does not drift.
    pub fn time(&self) -> f64 {
        self.substep_count as f64 * self.dt
    }

    /// The control period (s).
    pub fn control_period(&self) -> f64 {
        self.dt * self.substeps as f64
    }

    /// The robot's model (with the scenario's gravity).
    pub fn model(&self) -> &Model {
        self.robot.model()
    }

    /// The true configuration.
    pub fn q(&self) -> &[f64] {
        &self.robot.q
    }

    /// The true velocity.
    pub fn v(&self) -> &[f64] {
        &self.robot.v
    }

    /// Names of the actuated joints, the order of [`Plant::step`]'s torques.
    pub fn actuated_joints(&self) -> &[String] {
        &self.actuated_names
    }

    /// The robot's ground contact points: its collision spheres and box corners (model
    /// order), the feet added at foot frames, the corners of the box below the description's
    /// top face when the base has no box, then the extra spheres.
    pub fn contact_points(&self) -> &[ContactPoint] {
        self.ground.points()
    }

    /// Index in [`Plant::contact_points`] of each foot, the order of the observation's
    /// `foot_contacts`: the legs FL, FR, RL, RR of a described robot, the collision spheres in
    /// model order of a bare URDF.
    pub fn foot_points(&self) -> &[usize] {
        &self.feet
    }

    /// The robot's description; `None` for a bare URDF.
    pub fn description(&self) -> Option<&Description> {
        self.description.as_ref()
    }

    /// The robot's ground contacts over the last control period, in the order of
    /// [`Plant::contact_points`].
    pub fn ground_contacts(&self) -> &[ContactReport] {
        self.ground.reports()
    }

    /// The load's ground contacts over the last control period (empty without load).
    pub fn load_ground_contacts(&self) -> &[ContactReport] {
        self.payload.as_ref().map_or(&[], |p| p.ground_reports())
    }

    /// The load's mass while there is one (kg); unlike [`Plant::load`], it allocates nothing.
    pub fn load_mass(&self) -> Option<f64> {
        self.payload.as_ref().map(Payload::mass)
    }

    /// The load, while there is one.
    pub fn load(&self) -> Option<LoadState> {
        self.payload.as_ref().map(Payload::state)
    }

    /// The terrain.
    pub fn terrain(&self) -> &Terrain {
        &self.terrain
    }

    /// The base origin's height above the terrain below it (m); `None` without a floating
    /// base.
    pub fn base_height(&self) -> Option<f64> {
        let q = &self.robot.q;
        (self.actuated == 6).then(|| q[2] - self.terrain.height_at(q[0], q[1]))
    }
}

/// The base twist (floating base) and joint rates at t = 0.
fn set_initial_velocity(
    robot: &mut Articulation,
    scenario: &Scenario,
    actuated: usize,
) -> Result<()> {
    let s = &scenario.initial;
    if actuated == 6 {
        robot.v[..6].copy_from_slice(&s.base_velocity);
    }
    if let Some(rates) = &s.joint_velocities {
        let n = robot.v.len() - actuated;
        if rates.len() != n {
            return Err(invalid(
                "initial.joint_velocities",
                format!("has {} values, the model needs {n}", rates.len()),
            ));
        }
        robot.v[actuated..].copy_from_slice(rates);
    }
    Ok(())
}

/// The robot's ground contacts at `points`, each with the scenario's ground law made stable at
/// the sub-step for the effective masses it moves at the initial configuration `q`.
fn ground_contacts(
    model: &Model,
    q: &[f64],
    points: Vec<ContactPoint>,
    scenario: &Scenario,
) -> Result<GroundContacts> {
    let inverse_mass = mass_matrix_inverse(model, &mut Data::new(model), q)?;
    let (params, dt) = (scenario.contact.ground, scenario.integration.substep());
    let laws = point_rates(model, q, &inverse_mass, &points, &scenario.terrain)?
        .into_iter()
        .map(|rates| ContactLaw::for_body(params, rates, dt))
        .collect();
    Ok(GroundContacts::new(points, laws))
}

/// Why a robot takes no load.
const NO_FACE: &str = "the load needs a floating base with a top face (the description's \
    `top_face`, or for a bare URDF a collision box on the base body)";

/// The load events in time order, with the face they need.
fn load_schedule(scenario: &Scenario, face: Option<&TopFace>) -> Result<Option<LoadSchedule>> {
    let mut events = Vec::new();
    for (k, event) in scenario.events_in_order() {
        let load_event = match *event {
            Event::LoadDrop(drop) => LoadEvent::Drop(drop),
            Event::LoadRemoval(removal) => LoadEvent::Removal(removal),
            Event::Push(_) => continue,
        };
        if face.is_none() {
            return Err(invalid(format!("events[{k}]"), NO_FACE));
        }
        events.push(load_event);
    }
    Ok(face.filter(|_| !events.is_empty()).map(|face| LoadSchedule {
        face: face.clone(),
        events,
        next: 0,
    }))
}

/// Effort limits, damping and friction of the actuated coordinates.
fn joint_parameters(
    model: &Model,
    scenario: &Scenario,
    actuated: usize,
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let effort = model.effort_limit()[actuated..].to_vec();
    let per_dof = |pick: fn(&spatial::Joint) -> f64, scenario_value: Option<f64>| -> Vec<f64> {
        model
            .joints()
            .iter()
            .filter(|j| j.kind != JointKind::FreeFlyer)
            .flat_map(|j| std::iter::repeat_n(scenario_value.unwrap_or(pick(j)), j.nv()))
            .collect()
    };
    let damping = per_dof(|j| j.damping, scenario.joints.damping);
    let friction = per_dof(|j| j.friction, scenario.joints.friction);
    (effort, damping, friction)
}

/// The joints the controller drives, in model order.
fn actuated_names(model: &Model) -> Vec<String> {
    model
        .joints()
        .iter()
        .filter(|j| j.kind != JointKind::FreeFlyer)
        .map(|j| j.name.clone())
        .collect()
}

/// The pushes of the scenario.
fn pushes(scenario: &Scenario) -> Vec<Push> {
    scenario
        .events
        .iter()
        .filter_map(|e| if let Event::Push(p) = e { Some(*p) } else { None })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's vehicle keeps the ground's parameters at every contact point: the stick
    /// gains as given, the normal force Hertz to beyond the depth its geometry allows (deeper
    /// stops the run), the damping uncapped up to a spring force of 6 kN (the feet; standing,
    /// 0.5 kN a foot; stomping with the 60 kg load, peaks of 3.9 kN).
    #[test]
    fn the_vehicle_keeps_the_ground_law_at_every_point() {
        let plant = Plant::new(&Scenario::default()).unwrap();
        let params = crate::ContactParams::default();
        for (k, point) in plant.contact_points().iter().enumerate() {
            let law = plant.ground.law(k);
            let (linear_from, max_damping) = law.normal_caps();
            let capped_from = max_damping / params.damping;
            println!(
                "{}: stick gains scaled {}, Hertz to {linear_from:.3} m, damping capped from a spring force of {capped_from:.0} N",
                point.name,
                law.stick_scaled()
            );
            assert!(!law.stick_scaled() && linear_from > point.max_depth && capped_from > 6e3);
        }
    }
}
