//! The two controllers behind one API: CD+SMC (the paper's method) and VMC (its baseline).
//! They share the gait schedule, the swing legs and the stance-torque mapping, and differ in
//! the torso: centroidal dynamics with the sliding-mode height force, the identified mass and
//! the force QP, against virtual spring-dampers with a fixed mass and least squares.

use centroidal::{
    ContactProblem, GrfQp, LegActuation, QpStatus, TorsoModel, desired_wrench, set_force_along,
    stance_leg_torques,
};
use models::Description;
use nalgebra::{Matrix3, Vector3, Vector6};
use serde::Serialize;
use spatial::{Force, Model};

use crate::balance::ComOffset;
use crate::gait::{Gait, GaitMode, GaitScheduler, LegPhase};
use crate::heading::HeadingHold;
use crate::robot::Robot;
use crate::smc::{HeightControl, HeightSmc, HeightTracking};
use crate::stance::{TorsoFrame, task_space_acceleration};
use crate::state::{Command, JOINTS, LEGS, RobotState};
use crate::swing::{
    FootTarget, FootholdInputs, foothold, joint_accelerations, swing_target, swing_torques,
    virtual_force,
};
use crate::{Error, Params, Result, vmc};

/// Which controller drives the torso. It serialises as its [`name`](ControllerKind::name).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum ControllerKind {
    /// Centroidal dynamics with adaptive sliding-mode height control (the paper's CD+SMC).
    #[serde(rename = "cd-smc")]
    CentroidalSmc,
    /// Virtual model control with a fixed nominal mass (the paper's baseline).
    #[serde(rename = "vmc")]
    Vmc,
}

impl ControllerKind {
    /// Both kinds, the paper's method first.
    pub const ALL: [ControllerKind; 2] = [ControllerKind::CentroidalSmc, ControllerKind::Vmc];

    /// The short name front ends use: `"cd-smc"` or `"vmc"`.
    pub fn name(self) -> &'static str {
        match self {
            ControllerKind::CentroidalSmc => "cd-smc",
            ControllerKind::Vmc => "vmc",
        }
    }

    /// The paper's label: `"CD+SMC"` or `"VMC"`.
    pub fn label(self) -> &'static str {
        match self {
            ControllerKind::CentroidalSmc => "CD+SMC",
            ControllerKind::Vmc => "VMC",
        }
    }

    /// The kind of a [`name`](ControllerKind::name), if it is one.
    pub fn from_name(name: &str) -> Option<ControllerKind> {
        ControllerKind::ALL.into_iter().find(|k| k.name() == name)
    }
}

impl std::fmt::Display for ControllerKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// What a tick computed besides the torques.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Diagnostics {
    /// The state's time (s).
    pub time: f64,
    /// The gait's mode.
    pub mode: GaitMode,
    /// The gait followed (or being stopped); [`Gait::Stand`] while standing.
    pub gait: Gait,
    /// Each leg's scheduled phase.
    pub phases: [LegPhase; LEGS],
    /// The feet given ground forces: scheduled stance and, with contact flags, in contact.
    pub stance: [bool; LEGS],
    /// Torso height above the terrain along its normal (m).
    pub height: f64,
    /// The wrench asked of the ground (world axes, at the centre of mass).
    pub desired_wrench: Force,
    /// The ground forces distributed to the feet (on the robot, world axes).
    pub forces: [Vector3<f64>; LEGS],
    /// The force QP's status (CD+SMC only).
    pub qp_status: Option<QpStatus>,
    /// clarabel's iterations this tick.
    pub qp_iterations: u32,
    /// The mass the torso model used (kg): the identified one with the sliding-mode
    /// controller, the fixed one otherwise.
    pub mass_estimate: f64,
    /// The sliding-mode step (zero when it is not used).
    pub height_control: HeightControl,
    /// The target of each foot (swing trajectory, or landing point of a scheduled stance
    /// foot out of contact); the foot position itself for feet in stance.
    pub foot_targets: [FootTarget; LEGS],
    /// Whether any torque was clamped to its effort limit.
    pub saturated: bool,
    /// How much of the desired push along the terrain normal the stance feet were not given
    /// (N): what the force QP could not distribute within the torque limits, friction and
    /// bounds, plus what the clamping took. The next tick's mass estimate rises no higher than
    /// the weight the feet carry while it exceeds `smc.disturbance_bound`.
    pub actuator_deficit: f64,
    /// The identified horizontal offset of the centre of mass of the torso and its load from
    /// the torso's own, along the torso's x and y (m; module `balance`). Zero for VMC.
    pub com_offset: [f64; 2],
}

/// A tick's result.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Output {
    /// Joint torques (N m), in the model's joint order (that of `v[6..]`), whatever the legs
    /// are called.
    pub torques: [f64; JOINTS],
    /// What went into them.
    pub diagnostics: Diagnostics,
}

/// The trotting controller. Build it once; [`Controller::tick`] then allocates nothing (with
/// the workspace's clarabel; see [`centroidal::GrfQp::new`] for the upstream release).
pub struct Controller {
    kind: ControllerKind,
    params: Params,
    robot: Robot,
    torso: TorsoModel,
    qp: GrfQp,
    smc: HeightSmc,
    balance: ComOffset,
    /// The torso model's own centre of mass (torso frame), before the identified offset.
    torso_com: Vector3<f64>,
    /// The mass of the legs (kg): the whole robot's less its torso body's.
    leg_mass: f64,
    /// The angular acceleration eq. 13 asked this tick (world axes), for the identification.
    attitude_acceleration: Vector3<f64>,
    gait: GaitScheduler,
    /// The desired heading, from the torso's at the first tick on.
    heading: HeadingHold,
    /// Where each foot lifted off, for its swing trajectory.
    lift_off: [Vector3<f64>; LEGS],
    /// Where each swing foot is headed: the swing's last target, from which a foot that
    /// has not touched down at the end of its swing reaches down.
    landing: [Vector3<f64>; LEGS],
    last_time: Option<f64>,
    /// What this tick's free legs' accelerations ask of the base: the base rows of `M(q)`
    /// times their joint accelerations (base frame, at its origin, linear first).
    swing_reaction: Vector6<f64>,
    output: Output,
    /// Set by [`Controller::inject_qp_fault`]: corrupt the next tick's contact problem.
    qp_fault: bool,
}

impl std::fmt::Debug for Controller {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Controller")
            .field("kind", &self.kind)
            .field("output", &self.output)
            .finish_non_exhaustive()
    }
}

impl Controller {
    /// A controller of `kind` for the quadruped `robot` (its model is `robot.model()`),
    /// standing. [`Params::for_robot`] gives parameters for it.
    pub fn new(robot: &Description, params: Params, kind: ControllerKind) -> Result<Self> {
        let model = robot.model().map_err(|e| Error::Model(e.to_string()))?;
        Self::with_model(robot, model, params, kind)
    }

    /// [`Controller::new`] with the model given: `robot`'s, built or changed in code (its
    /// joints and frames are found by the names `robot` gives).
    pub fn with_model(
        robot: &Description,
        model: Model,
        params: Params,
        kind: ControllerKind,
    ) -> Result<Self> {
        params.validate()?;
        let mut torso = torso_model(robot, &model)?;
        torso.set_mass(params.smc.initial_mass)?;
        let leg_mass = model.total_mass() - model.joints()[0].inertia.mass();
        let robot = Robot::new(model, robot)?;
        let output = initial_output(kind, &params);
        Ok(Self {
            kind,
            qp: GrfQp::new(params.qp.clone())?,
            smc: HeightSmc::new(params.smc.clone())?,
            balance: ComOffset::new(params.balance.clone(), params.gait.period),
            torso_com: *torso.com(),
            leg_mass,
            attitude_acceleration: Vector3::zeros(),
            gait: GaitScheduler::new(params.gait.clone()),
            heading: HeadingHold::new(),
            lift_off: [Vector3::zeros(); LEGS],
            landing: [Vector3::zeros(); LEGS],
            last_time: None,
            swing_reaction: Vector6::zeros(),
            output,
            qp_fault: false,
            torso,
            robot,
            params,
        })
    }

    /// Which controller this is.
    pub fn kind(&self) -> ControllerKind {
        self.kind
    }

    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The model.
    pub fn model(&self) -> &Model {
        self.robot.model()
    }

    /// The last tick's output.
    pub fn output(&self) -> &Output {
        &self.output
    }

    /// Fault injection, for tests: the next tick with a foot in stance hands the force QP its
    /// contact problem with a NaN in the desired wrench, as a corrupted estimate would, so that
    /// the QP refuses it and the safe distribution is used ([`Diagnostics::qp_status`] says
    /// `Fallback(NonFiniteInput)`). One tick only; no effect on VMC, which has no QP.
    pub fn inject_qp_fault(&mut self) {
        self.qp_fault = true;
    }

    /// Back to standing, with the mass estimate at its initial value and no time history (the
    /// desired heading is taken again from the next tick's state).
    pub fn reset(&mut self) -> Result<()> {
        self.gait.reset();
        self.smc.reset();
        self.balance.reset();
        self.heading.reset();
        self.torso.set_mass(self.params.smc.initial_mass)?;
        self.torso.set_com(self.torso_com)?;
        self.attitude_acceleration = Vector3::zeros();
        self.last_time = None;
        self.output = initial_output(self.kind, &self.params);
        Ok(())
    }

    /// Every leg's kinematics at the last tick.
    pub(crate) fn legs(&self) -> &[crate::robot::LegKinematics; LEGS] {
        self.robot.legs()
    }

    /// The v index of each leg's three joints.
    pub(crate) fn joint_v(&self) -> &[[usize; 3]; LEGS] {
        self.robot.joint_v()
    }

    /// How long a stance lasts in the gait followed, or the last one (s).
    pub(crate) fn stance_duration(&self) -> f64 {
        self.gait.stance_duration()
    }

    /// One control step: the joint torques for `state` under `command`. Refuses non-finite
    /// input and a time earlier than the last tick's, leaving the last output in place.
    pub fn tick(&mut self, state: &RobotState, command: &Command) -> Result<&Output> {
        state.check()?;
        command.check()?;
        let dt = self.advance_clock(state.time)?;
        self.robot.update(state)?;
        let rotation = state.base_orientation.to_rotation_matrix().into_inner();
        let frame = TorsoFrame::new(
            &rotation,
            &state.base_position,
            &state.base_linear_velocity,
            &state.base_angular_velocity,
            &state.terrain,
        );
        let previous = self.output.diagnostics.phases;
        let phases = *self.gait.update(state.time, command.gait);
        let command = &command.as_followed(self.gait.mode());
        let stance = self.touchdowns(&phases, state.contacts);
        let d = &mut self.output.diagnostics;
        (d.time, d.mode, d.gait, d.phases, d.stance, d.height) =
            (state.time, self.gait.mode(), self.gait.gait(), phases, stance, frame.height);
        self.free_legs(state, &frame, command, &previous, &stance);
        let heading_error = self.heading.update(frame.yaw, command.yaw_rate, dt);
        let wrench = self.torso_wrench(state, &frame, command, heading_error, &rotation, dt)?;
        let withheld = self.stance_legs(state, &frame, &rotation, wrench, &stance);
        self.clamp_torques(&frame.normal(), &stance, withheld);
        if self.kind == ControllerKind::CentroidalSmc {
            self.identify_offset(&rotation, self.robot.model().gravity().norm(), dt)?;
        }
        Ok(&self.output)
    }

    /// The feet that get ground force. Without contact flags, the scheduled stance feet.
    /// With them, the feet on the ground that are in their scheduled stance or past
    /// `gait.early_touchdown` of their swing (an early touchdown).
    fn touchdowns(
        &self,
        phases: &[LegPhase; LEGS],
        contacts: Option<[bool; LEGS]>,
    ) -> [bool; LEGS] {
        let early = self.params.gait.early_touchdown;
        std::array::from_fn(|leg| match (phases[leg], contacts) {
            (LegPhase::Stance { .. }, None) => true,
            (LegPhase::Swing { .. }, None) => false,
            (LegPhase::Stance { .. }, Some(c)) => c[leg],
            (LegPhase::Swing { progress }, Some(c)) => c[leg] && progress >= early,
        })
    }

    /// Seconds since the last tick, at most `max_dt` (0 on the first tick).
    fn advance_clock(&mut self, time: f64) -> Result<f64> {
        let dt = match self.last_time {
            None => 0.0,
            Some(previous) if time < previous => {
                return Err(Error::TimeWentBackwards { previous, now: time });
            }
            Some(previous) => (time - previous).min(self.params.robot.max_dt),
        };
        self.last_time = Some(time);
        Ok(dt)
    }

    /// Torques of the legs without ground force: swing legs follow their trajectory, and
    /// scheduled stance legs out of contact reach for their landing point (eqs. 17-18).
    fn free_legs(
        &mut self,
        state: &RobotState,
        frame: &TorsoFrame,
        command: &Command,
        previous: &[LegPhase; LEGS],
        stance: &[bool; LEGS],
    ) {
        let p = &self.params.swing;
        let phases = self.output.diagnostics.phases;
        self.swing_reaction = Vector6::zeros();
        for leg in 0..LEGS {
            let kin = self.robot.legs()[leg];
            if stance[leg] {
                self.output.diagnostics.foot_targets[leg] = FootTarget {
                    position: kin.position,
                    velocity: kin.velocity,
                    acceleration: Vector3::zeros(),
                };
                continue;
            }
            let target = match phases[leg] {
                LegPhase::Swing { progress } => {
                    if previous[leg].is_stance() {
                        self.lift_off[leg] = kin.position;
                    }
                    let time_to_touchdown = (1.0 - progress) * self.gait.swing_duration();
                    let landing = self.landing_point(state, frame, command, leg, time_to_touchdown);
                    self.landing[leg] = landing;
                    swing_target(
                        &self.lift_off[leg],
                        &landing,
                        &frame.normal(),
                        p.height + state.terrain.roughness,
                        progress,
                        self.gait.swing_duration(),
                        p.travel,
                    )
                }
                LegPhase::Stance { progress } => {
                    if previous[leg].is_stance() && progress == 0.0 {
                        // Standing, or a stance that began without a swing: the foot is
                        // wanted where it would land from here.
                        self.landing[leg] = self.landing_point(state, frame, command, leg, 0.0);
                    }
                    // A late touchdown: the foot reaches down from its landing point along
                    // the terrain normal until it finds the ground.
                    let late = progress * self.gait.stance_duration();
                    let depth = (p.probe_speed * late).min(p.probe_depth);
                    let speed = if depth < p.probe_depth { p.probe_speed } else { 0.0 };
                    FootTarget {
                        position: self.landing[leg] - depth * frame.normal(),
                        velocity: -speed * frame.normal(),
                        acceleration: Vector3::zeros(),
                    }
                }
            };
            let force = virtual_force(&target, &kin.position, &kin.velocity, p);
            let compensation = if p.compensate_dynamics { kin.bias } else { Vector3::zeros() };
            let qdd = joint_accelerations(
                &kin.jacobian,
                &kin.drift,
                &target.acceleration,
                p.feed_forward_damping,
            );
            let inertial = if p.feed_forward { kin.inertia * qdd } else { Vector3::zeros() };
            self.swing_reaction += kin.coupling * qdd;
            let torques = swing_torques(&kin.jacobian, &force) + compensation + inertial;
            set_leg(&mut self.output.torques, &self.robot.joint_v()[leg], torques);
            self.output.diagnostics.foot_targets[leg] = target;
        }
    }

    /// The foothold of `leg` (module `swing`), with the foot centre one radius above ground.
    fn landing_point(
        &self,
        state: &RobotState,
        frame: &TorsoFrame,
        command: &Command,
        leg: usize,
        time_to_touchdown: f64,
    ) -> Vector3<f64> {
        let nominal = self.robot.nominal_feet()[leg];
        let hip = state.base_position + frame.axes * Vector3::new(nominal.x, nominal.y, 0.0);
        let normal = frame.normal();
        let velocity =
            state.base_linear_velocity - state.base_linear_velocity.dot(&normal) * normal;
        let inputs = FootholdInputs {
            hip,
            base: state.base_position,
            normal,
            velocity,
            desired_velocity: frame.desired_velocity(command),
            yaw_rate: frame.angular_velocity.z,
            desired_yaw_rate: command.yaw_rate,
            height: command.height,
            gravity: self.robot.model().gravity().norm(),
            time_to_touchdown,
            stance_duration: self.gait.stance_duration(),
        };
        frame.above_ground(&foothold(&inputs, &self.params.swing), self.robot.foot_radius()[leg])
    }

    /// The wrench the ground should apply on the torso, by the controller's method, with
    /// `heading_error` the desired heading minus the torso's (rad).
    fn torso_wrench(
        &mut self,
        state: &RobotState,
        frame: &TorsoFrame,
        command: &Command,
        heading_error: f64,
        rotation: &Matrix3<f64>,
        dt: f64,
    ) -> Result<Force> {
        let gravity = self.robot.model().gravity();
        let reaction = self.swing_reaction_moment(&state.base_position, rotation, &frame.normal());
        let d = &mut self.output.diagnostics;
        let wrench = match self.kind {
            ControllerKind::Vmc => {
                d.mass_estimate = self.params.vmc.nominal_mass;
                vmc::virtual_wrench(&self.params.vmc, frame, command, heading_error, &gravity)
            }
            ControllerKind::CentroidalSmc => {
                let acc =
                    task_space_acceleration(&self.params.torso, frame, command, heading_error);
                let mut wrench = desired_wrench(
                    &self.torso,
                    rotation,
                    &state.base_angular_velocity,
                    &acc,
                    &gravity,
                );
                d.mass_estimate = self.torso.mass();
                if self.params.stance.swing_reaction {
                    wrench += reaction;
                }
                if self.params.smc.enabled {
                    // Eq. 38 with this tick's estimate replaces the height row; eq. 39's new
                    // estimate is the mass of the next tick's model (section 5.2).
                    let tracking = HeightTracking {
                        height: frame.height,
                        rate: frame.velocity.z,
                        desired: command.height,
                        ..Default::default()
                    };
                    d.height_control = self.smc.update(
                        &tracking,
                        state.terrain.slope,
                        gravity.norm(),
                        dt,
                        d.actuator_deficit,
                    );
                    set_force_along(&mut wrench, &frame.normal(), d.height_control.force);
                    self.torso.set_mass(self.smc.mass())?;
                }
                self.attitude_acceleration = acc.angular;
                wrench
            }
        };
        self.output.diagnostics.desired_wrench = wrench;
        Ok(wrench)
    }

    /// One step of the load's offset identification from the attitude acceleration asked this
    /// tick; the next tick's torso model has its centre there (module `balance`).
    fn identify_offset(&mut self, rotation: &Matrix3<f64>, gravity: f64, dt: f64) -> Result<()> {
        let mass = self.torso.mass();
        let moment = self.torso.inertia() * (rotation.transpose() * self.attitude_acceleration);
        let carried = mass - self.leg_mass;
        let standing = self.output.diagnostics.stance.contains(&true);
        let offset = self.balance.update(&moment, gravity * carried, standing, dt);
        let shift = offset * (carried.max(0.0) / mass);
        self.torso.set_com(self.torso_com + Vector3::new(shift.x, shift.y, 0.0))?;
        self.output.diagnostics.com_offset = offset.into();
        Ok(())
    }

    /// The yaw moment (about the terrain `normal`) that the free legs' accelerations ask of the
    /// ground ([`StanceParams`]'s `swing_reaction`), in world axes, for the torso at `position`
    /// with orientation `rotation`. Only that part: roll and pitch already have eq. 13's stiff
    /// loops, and two diagonal feet cannot push sideways without a moment about the line
    /// between them (`docs/tuning.md` gives what the other parts did).
    ///
    /// [`StanceParams`]: crate::StanceParams
    fn swing_reaction_moment(
        &self,
        position: &Vector3<f64>,
        rotation: &Matrix3<f64>,
        normal: &Vector3<f64>,
    ) -> Force {
        let r = &self.swing_reaction;
        let force = rotation * Vector3::new(r[0], r[1], r[2]);
        let com = self.torso.com_in_world(position, rotation);
        let moment = rotation * Vector3::new(r[3], r[4], r[5]) + (position - com).cross(&force);
        Force::new(Vector3::zeros(), normal * moment.dot(normal))
    }

    /// Distributes `wrench` to the stance feet (QP or least squares) and sets their torques
    /// (eq. 16). Returns how much of the wrench's push along the terrain normal the force QP
    /// did not give the feet (N; 0 for VMC), for want of torque, friction or bounds.
    fn stance_legs(
        &mut self,
        state: &RobotState,
        frame: &TorsoFrame,
        rotation: &Matrix3<f64>,
        wrench: Force,
        stance: &[bool; LEGS],
    ) -> f64 {
        let legs = *self.robot.legs();
        let radius = *self.robot.foot_radius();
        let compensation = |leg: usize| {
            if self.params.stance.compensate_dynamics { legs[leg].bias } else { Vector3::zeros() }
        };
        let problem = ContactProblem {
            wrench,
            com: self.torso.com_in_world(&state.base_position, rotation),
            feet: std::array::from_fn(|leg| legs[leg].position - frame.normal() * radius[leg]),
            stance: *stance,
            frame: frame.axes,
            legs: std::array::from_fn(|leg| self.actuation(leg, compensation(leg))),
        };
        let d = &mut self.output.diagnostics;
        let mut withheld = 0.0;
        d.forces = match self.kind {
            ControllerKind::CentroidalSmc => {
                let solution = if stance.contains(&true) && std::mem::take(&mut self.qp_fault) {
                    let mut corrupted = problem;
                    corrupted.wrench.linear.x = f64::NAN;
                    self.qp.solve(&corrupted)
                } else {
                    self.qp.solve(&problem)
                };
                (d.qp_status, d.qp_iterations) = (Some(solution.status), solution.iterations);
                // Only a shortfall: more push than asked (the minimum normal force) hides none.
                withheld = (wrench.linear - solution.achieved.linear).dot(&frame.normal()).max(0.0);
                solution.forces
            }
            ControllerKind::Vmc => vmc::distribute(&problem, &self.params.qp),
        };
        for leg in (0..LEGS).filter(|&l| stance[l]) {
            let force = self.output.diagnostics.forces[leg];
            let torques = stance_leg_torques(&legs[leg].jacobian, &force) + problem.legs[leg].bias;
            set_leg(&mut self.output.torques, &self.robot.joint_v()[leg], torques);
        }
        withheld
    }

    /// What `leg`'s joints can give its foot, for the force QP: its Jacobian, the torques
    /// `bias` it needs besides eq. 16's, and its effort limits (none when torques are not
    /// clamped).
    fn actuation(&self, leg: usize, bias: Vector3<f64>) -> LegActuation {
        let joints = &self.robot.joint_v()[leg];
        let effort = if self.params.robot.clamp_torques {
            Vector3::from_fn(|k, _| self.robot.effort()[joints[k] - 6])
        } else {
            Vector3::repeat(f64::INFINITY)
        };
        LegActuation { jacobian: self.robot.legs()[leg].jacobian, bias, effort }
    }

    /// Clamps to the model's effort limits, as `spatial` reads them and the plant applies
    /// them: an infinite limit (a URDF `<limit>` without `effort`, or no `<limit>`) means
    /// none, and a limit of 0 holds the torque at 0. Measures what the clamping took from the
    /// stance feet's force along `normal`, and adds it to what the force QP `withheld`.
    fn clamp_torques(&mut self, normal: &Vector3<f64>, stance: &[bool; LEGS], withheld: f64) {
        let mut saturated = false;
        let mut deficit = withheld;
        if self.params.robot.clamp_torques {
            let requested = self.output.torques;
            for (tau, &limit) in self.output.torques.iter_mut().zip(self.robot.effort()) {
                if tau.abs() > limit {
                    *tau = tau.clamp(-limit, limit);
                    saturated = true;
                }
            }
            for leg in (0..LEGS).filter(|&l| stance[l]) {
                let joints = &self.robot.joint_v()[leg];
                let withheld = Vector3::from_fn(|k, _| {
                    requested[joints[k] - 6] - self.output.torques[joints[k] - 6]
                });
                deficit += withheld_push(&self.robot.legs()[leg].jacobian, &withheld, normal);
            }
        }
        let d = &mut self.output.diagnostics;
        (d.saturated, d.actuator_deficit) = (saturated, deficit);
    }
}

/// The push along `normal` that a stance leg loses when `withheld` is taken from its joint
/// torques: the torques `-J^T f` give the force `f` on the robot (eq. 16), so the force lost
/// is `-J^-T withheld`. Zero for a singular leg, whose force the torques do not determine.
fn withheld_push(jacobian: &Matrix3<f64>, withheld: &Vector3<f64>, normal: &Vector3<f64>) -> f64 {
    if *withheld == Vector3::zeros() {
        return 0.0;
    }
    jacobian.transpose().lu().solve(withheld).map_or(0.0, |gained| -gained.dot(normal))
}

/// Writes one leg's three torques at its joints' places in model order (`joint_v`, the
/// joints' v indices).
fn set_leg(torques: &mut [f64; JOINTS], joint_v: &[usize; 3], value: Vector3<f64>) {
    for (&iv, tau) in joint_v.iter().zip(value.iter()) {
        torques[iv - 6] = *tau;
    }
}

/// The controller's torso model: the base body alone or the whole body at its standing
/// posture, as the description says.
pub(crate) fn torso_model(robot: &Description, model: &Model) -> Result<TorsoModel> {
    Ok(match robot.torso_model {
        models::TorsoModel::Base => TorsoModel::from_model(model)?,
        models::TorsoModel::WholeBody => {
            let q = robot.standing_configuration(model).map_err(|e| Error::Model(e.to_string()))?;
            TorsoModel::whole_body(model, &q)?
        }
    })
}

/// The output before the first tick: no torque, standing, the initial or fixed mass.
fn initial_output(kind: ControllerKind, params: &Params) -> Output {
    let mass = match kind {
        ControllerKind::CentroidalSmc => params.smc.initial_mass,
        ControllerKind::Vmc => params.vmc.nominal_mass,
    };
    Output { torques: [0.0; JOINTS], diagnostics: initial_diagnostics(mass) }
}

fn initial_diagnostics(mass: f64) -> Diagnostics {
    Diagnostics {
        time: 0.0,
        mode: GaitMode::Standing,
        gait: Gait::Stand,
        phases: [LegPhase::Stance { progress: 0.0 }; LEGS],
        stance: [true; LEGS],
        height: 0.0,
        desired_wrench: Force::zero(),
        forces: [Vector3::zeros(); LEGS],
        qp_status: None,
        qp_iterations: 0,
        mass_estimate: mass,
        height_control: HeightControl::default(),
        foot_targets: [FootTarget::default(); LEGS],
        saturated: false,
        actuator_deficit: 0.0,
        com_offset: [0.0; 2],
    }
}
