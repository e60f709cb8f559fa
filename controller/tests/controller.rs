//! The two controllers through their one API, on the paper's vehicle held in given states
//! (the closed-loop tests on the plant are the `closed-loop` crate's).

use centroidal::QpStatus;
use controller::gait::{Gait, GaitMode, LegPhase};
use controller::models::Description;
use controller::{Command, Controller, ControllerKind, Error, Params, RobotState, Terrain};
use nalgebra::{UnitQuaternion, Vector3};
use spatial::Model;
use spatial::urdf::{self, Root};

const G: f64 = 9.81;
/// The vehicle's standing posture of a leg (hip roll, hip pitch, knee), every leg's in its
/// description (`models/robots/vehicle.json`).
const POSTURE: [f64; 3] = [0.0, 0.3712672204085335, -0.7555451505893918];

/// The paper's vehicle, the built-in description.
fn vehicle() -> Description {
    Description::builtin("vehicle").unwrap()
}

/// The vehicle's model.
fn model() -> Model {
    vehicle().model().unwrap()
}

/// The vehicle's parameters, as its description gives them.
fn params() -> Params {
    Params::for_robot(&vehicle(), &model()).unwrap()
}

/// Stand at the vehicle's 0.687 m.
fn stand() -> Command {
    Command::standing(0.687)
}

/// The vehicle standing still in the nominal posture with its torso 0.687 m above the ground.
fn standing(time: f64) -> RobotState {
    RobotState {
        time,
        base_position: Vector3::new(0.0, 0.0, 0.687),
        base_orientation: UnitQuaternion::identity(),
        base_linear_velocity: Vector3::zeros(),
        base_angular_velocity: Vector3::zeros(),
        joint_positions: std::array::from_fn(|i| POSTURE[i % 3]),
        joint_velocities: [0.0; 12],
        contacts: None,
        terrain: Terrain::default(),
    }
}

fn controller(kind: ControllerKind) -> Controller {
    Controller::new(&vehicle(), params(), kind).unwrap()
}

#[test]
fn the_nominal_posture_puts_the_foot_centres_0_657_m_below_the_torso() {
    let model = model();
    let mut data = spatial::Data::new(&model);
    let mut q = vec![0.0; model.nq()];
    spatial::neutral(&model, &mut q).unwrap();
    for k in 0..12 {
        q[7 + k] = POSTURE[k % 3];
    }
    spatial::forward_kinematics(&model, &mut data, &q).unwrap();
    for leg in ["FL", "FR", "RL", "RR"] {
        let p = spatial::frame_placement(
            &model,
            &data,
            model.frame_index(&format!("{leg}_foot")).unwrap(),
        )
        .unwrap()
        .translation;
        assert!(
            (p.z + 0.657).abs() < 1e-12
                && (p.y.abs() - 0.26).abs() < 1e-12
                && (p.x.abs() - 0.475).abs() < 1e-12,
            "{leg}: {p}"
        );
    }
}

#[test]
fn the_controller_and_the_standing_configuration_stand_in_one_posture() {
    // The controller's footholds and the standing configuration (the plant's standing start)
    // come from one definition, the description's, to the last bit.
    let robot = vehicle();
    let model = model();
    let q = robot.standing_configuration(&model).unwrap();
    assert_eq!(q[2], 0.687);
    for (k, leg) in robot.legs.iter().enumerate() {
        assert_eq!(leg.standing, POSTURE, "leg {}", leg.name);
        assert_eq!(leg.standing, [0.0, 0.3712672204085335, -0.7555451505893918]);
        assert_eq!(q[7 + 3 * k..10 + 3 * k], POSTURE, "leg {}", leg.name);
    }
    // Standing there with no foot on the ground, each foot reaches for the foothold under its
    // hip, which is where the standing configuration put it.
    let mut state = RobotState::from_generalized(0.0, &q, &[0.0; 18]).unwrap();
    assert_eq!(state, standing(0.0));
    state.contacts = Some([false; 4]);
    let mut c = controller(ControllerKind::CentroidalSmc);
    let d = c.tick(&state, &stand()).unwrap().diagnostics;
    let mut data = spatial::Data::new(&model);
    spatial::forward_kinematics(&model, &mut data, &q).unwrap();
    for (leg, target) in robot.legs.iter().zip(&d.foot_targets) {
        let foot = model.frame_index(&leg.foot).unwrap();
        let p = spatial::frame_placement(&model, &data, foot).unwrap().translation;
        assert!((target.position - p).norm() < 1e-12, "{}: {target:?} against {p}", leg.name);
    }
}

#[test]
fn standing_still_the_wrench_is_the_estimated_weight_shared_by_four_feet() {
    let mut c = controller(ControllerKind::CentroidalSmc);
    let out = *c.tick(&standing(0.0), &stand()).unwrap();
    let d = &out.diagnostics;
    assert_eq!(d.mode, GaitMode::Standing);
    assert_eq!(d.qp_status, Some(QpStatus::Solved));
    assert!((d.height - 0.687).abs() < 1e-12);
    assert!(
        (d.desired_wrench.linear - Vector3::new(0.0, 0.0, 150.0 * G)).norm() < 1e-6,
        "{:?}",
        d.desired_wrench
    );
    assert!(d.desired_wrench.angular.norm() < 1e-6);
    for f in &d.forces {
        assert!((f.z - 150.0 * G / 4.0).abs() < 1.0 && f.xy().norm() < 0.1, "{f}");
    }
    assert_eq!(d.mass_estimate, 150.0);
    // Eq. 16's signs: the foot is ahead of the knee, so pushing it down takes a positive knee
    // torque (about +y); a left foot is outboard of its roll axis, so pushing it down takes a
    // negative hip-roll torque (about +x), and a right foot a positive one.
    assert!(
        out.torques[2] > 0.0 && out.torques[0] < 0.0 && out.torques[3] > 0.0,
        "{:?}",
        out.torques
    );
}

#[test]
fn vmc_standing_compensates_its_fixed_mass() {
    let mut c = controller(ControllerKind::Vmc);
    let d = c.tick(&standing(0.0), &stand()).unwrap().diagnostics;
    assert!((d.desired_wrench.linear.z - 210.0 * G).abs() < 1e-6);
    assert_eq!(d.qp_status, None);
    assert_eq!(d.mass_estimate, 210.0);
    assert!((d.forces.iter().map(|f| f.z).sum::<f64>() - 210.0 * G).abs() < 1.0);
}

#[test]
fn standing_the_torso_holds_still_whatever_the_speeds_say_and_trotting_follows_them() {
    for kind in [ControllerKind::CentroidalSmc, ControllerKind::Vmc] {
        let moving = Command { forward_speed: 0.8, lateral_speed: -0.2, yaw_rate: 0.3, ..stand() };
        let (mut still, mut asked) = (controller(kind), controller(kind));
        for k in 0..3 {
            let t = 0.01 * k as f64;
            let a = *still.tick(&standing(t), &stand()).unwrap();
            let b = *asked.tick(&standing(t), &moving).unwrap();
            assert_eq!(b.diagnostics.mode, GaitMode::Standing);
            assert_eq!(a.torques, b.torques, "{kind:?}: standing, the speeds are not followed");
            assert_eq!(a.diagnostics.desired_wrench, b.diagnostics.desired_wrench, "{kind:?}");
        }
        // Once trotting, the same speeds are: a forward speed error asks a forward force.
        let trot = Command { gait: Gait::Trot, ..moving };
        let out = *asked.tick(&standing(0.03), &trot).unwrap();
        let still_trot =
            *still.tick(&standing(0.03), &Command { gait: Gait::Trot, ..stand() }).unwrap();
        assert_eq!(out.diagnostics.mode, GaitMode::Stepping);
        let push = out.diagnostics.desired_wrench.linear.x
            - still_trot.diagnostics.desired_wrench.linear.x;
        assert!(push > 100.0, "{kind:?}: forward force for 0.8 m/s asked: {push} N");
    }
}

#[test]
fn the_heading_of_the_first_tick_is_held_and_a_reset_takes_it_afresh() {
    let yawed = |time: f64, yaw: f64| RobotState {
        base_orientation: UnitQuaternion::from_euler_angles(0.0, 0.0, yaw),
        ..standing(time)
    };
    let yaw_moment = |c: &mut Controller, state: &RobotState| {
        c.tick(state, &stand()).unwrap().diagnostics.desired_wrench.angular.z
    };
    for kind in ControllerKind::ALL {
        let mut c = controller(kind);
        assert!(yaw_moment(&mut c, &yawed(0.0, 0.1)).abs() < 1e-9, "{kind:?}: held where it is");
        // Turned on by 0.05 rad, the torso is turned back.
        let back = yaw_moment(&mut c, &yawed(0.01, 0.15));
        match kind {
            ControllerKind::Vmc => {
                assert!((back + 0.05 * params().vmc.heading).abs() < 1e-9, "{kind:?}: {back}")
            }
            ControllerKind::CentroidalSmc => assert!(back < -1.0, "{kind:?}: {back}"),
        }
        c.reset().unwrap();
        assert!(yaw_moment(&mut c, &yawed(0.0, 0.15)).abs() < 1e-9, "{kind:?}: after a reset");
    }
}

#[test]
fn in_trot_the_swing_feet_carry_no_force_and_follow_their_trajectory() {
    for kind in [ControllerKind::CentroidalSmc, ControllerKind::Vmc] {
        let mut c = controller(kind);
        // Slow enough that the forces asked (k_x = k_y = 20 times the speed error) stay inside
        // the friction pyramids.
        let trot =
            Command { forward_speed: 0.15, lateral_speed: -0.05, gait: Gait::Trot, ..stand() };
        c.tick(&standing(0.0), &trot).unwrap();
        let out = *c.tick(&standing(0.1), &trot).unwrap();
        let d = &out.diagnostics;
        assert!(
            matches!(d.phases[0], LegPhase::Swing { .. })
                && matches!(d.phases[3], LegPhase::Swing { .. })
        );
        assert_eq!(d.stance, [false, true, true, false]);
        assert!(d.forces[0] == Vector3::zeros() && d.forces[3] == Vector3::zeros(), "{kind:?}");
        // Both stance feet push; the rear one more, since the forward acceleration asked
        // (k_x * 0.15 m/s) pitches the torso nose-up.
        assert!(
            d.forces[1].z > 200.0 && d.forces[2].z > d.forces[1].z,
            "{kind:?} {:?} {:?}",
            d.forces,
            d.desired_wrench
        );
        // 40 % through the swing the target is up in the air and moving forward.
        assert!(
            d.foot_targets[0].position.z > 0.03 + 0.05 && d.foot_targets[0].velocity.x > 0.0,
            "{:?}",
            d.foot_targets[0]
        );
        if kind == ControllerKind::CentroidalSmc {
            assert_eq!(d.qp_status, Some(QpStatus::Solved));
            // Two diagonal feet cannot make a moment about their diagonal, so a horizontal
            // force across it (which has one, through the torso's height) is traded against
            // that moment by the weights S; the force along the diagonal and the vertical one
            // are reproduced.
            let f: Vector3<f64> = d.forces.iter().sum();
            let diagonal = (d.foot_targets[1].position - d.foot_targets[2].position).normalize();
            assert!(
                (f.z - d.desired_wrench.linear.z).abs() < 1.0,
                "{f} vs {:?}",
                d.desired_wrench.linear
            );
            assert!(
                (f - d.desired_wrench.linear).dot(&diagonal).abs() < 1.0,
                "{f} vs {:?}",
                d.desired_wrench.linear
            );
        }
    }
}

#[test]
fn a_low_torso_raises_the_mass_estimate_and_pushes_harder() {
    let mut c = controller(ControllerKind::CentroidalSmc);
    let mut low = standing(0.0);
    low.base_position.z = 0.667;
    low.joint_positions = std::array::from_fn(|i| [0.0, 0.45, -0.9][i % 3]);
    c.tick(&low, &stand()).unwrap();
    let mut last = 0.0;
    for k in 1..=50 {
        low.time = k as f64 * 0.002;
        last = c.tick(&low, &stand()).unwrap().diagnostics.desired_wrench.linear.z;
    }
    let d = c.output().diagnostics;
    assert!(d.mass_estimate > 150.0, "{}", d.mass_estimate);
    assert!(d.height_control.surface < 0.0 && last > 150.0 * G, "{last}");
}

#[test]
fn contact_flags_take_feet_out_of_the_qp() {
    let mut c = controller(ControllerKind::CentroidalSmc);
    let mut s = standing(0.0);
    s.contacts = Some([true, true, false, true]);
    let d = c.tick(&s, &stand()).unwrap().diagnostics;
    assert_eq!(d.stance, [true, true, false, true]);
    assert_eq!(d.forces[2], Vector3::zeros());
    // The foot out of contact reaches for the ground below its hip.
    assert!(
        (d.foot_targets[2].position - Vector3::new(-0.475, 0.26, 0.03)).norm() < 1e-3,
        "{:?}",
        d.foot_targets[2]
    );
}

#[test]
fn a_foot_on_the_ground_after_mid_swing_has_touched_down_early_and_gets_ground_force() {
    let mut c = controller(ControllerKind::CentroidalSmc);
    let trot = Command { gait: Gait::Trot, ..stand() };
    let mut s = standing(0.0);
    s.contacts = Some([true; 4]);
    c.tick(&s, &trot).unwrap();
    // 20 % into FL and RR's swing, a contact is the lift-off's: the foot stays a swing foot.
    s.time = 0.05;
    assert_eq!(c.tick(&s, &trot).unwrap().diagnostics.stance, [false, true, true, false]);
    // 80 % into it, FL is on the ground early: it joins the stance feet; RR is in the air.
    s.time = 0.2;
    s.contacts = Some([true, true, true, false]);
    let d = c.tick(&s, &trot).unwrap().diagnostics;
    assert!(matches!(d.phases[0], LegPhase::Swing { .. }));
    assert_eq!(d.stance, [true, true, true, false]);
    assert!(d.forces[0].z > 0.0 && d.forces[3] == Vector3::zeros(), "{:?}", d.forces);
}

#[test]
fn a_foot_still_in_the_air_when_its_stance_is_due_reaches_down_for_the_ground() {
    let mut c = controller(ControllerKind::CentroidalSmc);
    let p = c.params().swing.clone();
    let trot = Command { gait: Gait::Trot, ..stand() };
    let mut s = standing(0.0);
    s.contacts = Some([true; 4]);
    c.tick(&s, &trot).unwrap();
    s.time = 0.249;
    let landing = c.tick(&s, &trot).unwrap().diagnostics.foot_targets[0];
    // FL's stance began at 0.25 s; 20 ms later it has not touched down.
    s.time = 0.27;
    s.contacts = Some([false, true, true, true]);
    let d = c.tick(&s, &trot).unwrap().diagnostics;
    assert!(matches!(d.phases[0], LegPhase::Stance { .. }) && !d.stance[0]);
    let target = d.foot_targets[0];
    let late = 0.27 - 0.25;
    assert!(
        (target.position.xy() - landing.position.xy()).norm() < 1e-3,
        "{target:?} against {landing:?}"
    );
    assert!(
        (landing.position.z - target.position.z - p.probe_speed * late).abs() < 2e-3,
        "{target:?} against {landing:?}"
    );
    assert!((target.velocity - Vector3::new(0.0, 0.0, -p.probe_speed)).norm() < 1e-12);
}

#[test]
fn stance_legs_carry_their_own_weight_on_top_of_the_force_they_push_with() {
    let mut p = params();
    let torques = |p: Params| {
        let mut c = Controller::new(&vehicle(), p, ControllerKind::CentroidalSmc).unwrap();
        let out = c.tick(&standing(0.0), &stand()).unwrap();
        (out.torques, out.diagnostics.forces)
    };
    let (on, on_forces) = torques(p.clone());
    p.stance.compensate_dynamics = false;
    let (off, off_forces) = torques(p);
    // Standing still, each run's torques are eq. 16's for its own forces, plus the legs'
    // gravity torques g(q) with the compensation. (The two runs' forces differ a little: the
    // force QP keeps the torques, compensation included, within the limits.)
    let model = model();
    let mut data = spatial::Data::new(&model);
    let mut q = vec![0.0; model.nq()];
    spatial::neutral(&model, &mut q).unwrap();
    q[2] = 0.687;
    for k in 0..12 {
        q[7 + k] = POSTURE[k % 3];
    }
    let gravity = spatial::generalized_gravity(&model, &mut data, &q).unwrap().clone_owned();
    let mut jacobian = nalgebra::Matrix6xX::zeros(model.nv());
    for (leg, description) in vehicle().legs.iter().enumerate() {
        let foot = model.frame_index(&description.foot).unwrap();
        let frame = spatial::ReferenceFrame::LocalWorldAligned;
        spatial::compute_frame_jacobian(&model, &mut data, &q, foot, frame, &mut jacobian).unwrap();
        let j = jacobian.fixed_view::<3, 3>(0, 6 + 3 * leg).into_owned();
        let eq16 = |forces: &[Vector3<f64>; 4]| centroidal::stance_leg_torques(&j, &forces[leg]);
        let (pushed_on, pushed_off) = (eq16(&on_forces), eq16(&off_forces));
        for axis in 0..3 {
            let k = 3 * leg + axis;
            let compensation = on[k] - pushed_on[axis];
            assert!(
                (compensation - gravity[6 + k]).abs() < 1e-6,
                "joint {k}: {compensation} against {}",
                gravity[6 + k]
            );
            assert!((off[k] - pushed_off[axis]).abs() < 1e-9, "joint {k} without it");
        }
    }
    assert!(gravity.rows(6, 12).amax() > 1.0);
}

/// The vehicle with the FL knee's effort attribute (`effort="500"`, the first in the file)
/// replaced by `attribute`.
fn vehicle_with_fl_knee_effort(attribute: &str) -> Model {
    let knee = r#"<limit lower="-2.6" upper="0" effort="500" velocity="20"/>"#;
    let text = models::vehicle::URDF;
    assert!(text.contains(knee));
    let edited = text.replacen(
        knee,
        &format!(r#"<limit lower="-2.6" upper="0" {attribute} velocity="20"/>"#),
        1,
    );
    urdf::from_str(&edited, Root::FreeFlyer).unwrap()
}

#[test]
fn an_effort_limit_of_0_holds_the_torque_at_0_and_no_limit_is_infinite() {
    // The workspace's convention (spatial's, the plant's, Pinocchio's): a URDF effort of 0 is
    // a limit of 0; a <limit> without an effort is no limit (infinity). A negative one is
    // refused with the joint's name.
    let tick = |model: Model, clamp: bool| {
        let mut params = params();
        params.robot.clamp_torques = clamp;
        let mut c =
            Controller::with_model(&vehicle(), model, params, ControllerKind::CentroidalSmc)
                .unwrap();
        *c.tick(&standing(0.0), &stand()).unwrap()
    };
    let free = tick(model(), false);
    assert!(free.torques[2].abs() > 10.0, "the FL knee carries weight: {:?}", free.torques);
    let limited = tick(model(), true);
    assert!(!limited.diagnostics.saturated, "standing is within the limits");
    // The same distribution, to the 0.1 N the four-foot stance's internal forces are solved
    // to (the force QP is given the limits, which do not bind).
    let same = |a: &controller::Output, b: &controller::Output| {
        let (fa, fb) = (a.diagnostics.forces, b.diagnostics.forces);
        (0..4).all(|leg| (fa[leg] - fb[leg]).norm() < 0.1)
    };
    assert!(
        same(&limited, &free),
        "{:?} against {:?}",
        limited.diagnostics.forces,
        free.diagnostics.forces
    );

    // The force QP knows the FL knee can give nothing: it tilts that foot's force through the
    // knee's axis (within friction) and shifts weight to the other feet, so that the wrench is
    // still delivered and the clamp takes less than the sliding mode's disturbance bound D.
    let zero = tick(vehicle_with_fl_knee_effort(r#"effort="0""#), true);
    assert_eq!(zero.torques[2], 0.0);
    let deficit = zero.diagnostics.actuator_deficit;
    assert!(deficit.abs() < params().smc.disturbance_bound, "{deficit} N withheld");
    let fl = zero.diagnostics.forces[0];
    assert!(fl.z < free.diagnostics.forces[0].z - 5.0 && fl.x.abs() > 5.0, "FL pushes {fl}");

    let unlimited = vehicle_with_fl_knee_effort("");
    assert_eq!(unlimited.effort_limit()[6 + 2], f64::INFINITY);
    let none = tick(unlimited, true);
    assert!(!none.diagnostics.saturated);
    assert!(
        same(&none, &free),
        "{:?} against {:?}",
        none.diagnostics.forces,
        free.diagnostics.forces
    );

    // A negative limit never reaches the controller: the model refuses it.
    let knee = r#"<limit lower="-2.6" upper="0" effort="500" velocity="20"/>"#;
    let negative = models::vehicle::URDF.replacen(
        knee,
        r#"<limit lower="-2.6" upper="0" effort="-5" velocity="20"/>"#,
        1,
    );
    let err = urdf::from_str(&negative, Root::FreeFlyer).unwrap_err();
    assert!(err.to_string().contains("joint 'FL_knee' has the effort limit -5"), "{err}");
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let mut c = controller(ControllerKind::CentroidalSmc);
    let mut s = standing(1.0);
    c.tick(&s, &stand()).unwrap();
    s.time = 0.5;
    assert!(matches!(c.tick(&s, &stand()), Err(Error::TimeWentBackwards { .. })));
    s.time = 2.0;
    s.joint_velocities[4] = f64::NAN;
    assert!(matches!(c.tick(&s, &stand()), Err(Error::NonFinite { .. })));
    s.joint_velocities[4] = 0.0;
    let command = Command { forward_speed: f64::INFINITY, ..stand() };
    assert!(matches!(c.tick(&s, &command), Err(Error::NonFinite { .. })));
    c.reset().unwrap();
    s.time = 0.0;
    assert!(c.tick(&s, &stand()).is_ok(), "after a reset time may start again");
    assert!(RobotState::from_generalized(0.0, &[0.0; 10], &[0.0; 18]).is_err());
}

#[test]
fn from_generalized_turns_the_base_twist_into_world_axes() {
    let rotation = UnitQuaternion::from_euler_angles(0.0, 0.0, std::f64::consts::FRAC_PI_2);
    let mut q = vec![0.0; 19];
    q[2] = 0.687;
    q[3..7].copy_from_slice(rotation.coords.as_slice());
    q[8] = 0.3;
    let mut v = vec![0.0; 18];
    v[0] = 1.0; // forward in the base frame, which faces +y
    v[5] = 0.2;
    v[6] = -0.4;
    let s = RobotState::from_generalized(3.0, &q, &v).unwrap();
    assert!((s.base_linear_velocity - Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-12);
    assert!((s.base_angular_velocity - Vector3::new(0.0, 0.0, 0.2)).norm() < 1e-12);
    assert_eq!((s.joint_positions[1], s.joint_velocities[0], s.time), (0.3, -0.4, 3.0));
}

#[test]
fn the_parameters_are_the_papers_and_a_description_replaces_them_from_json() {
    let p = params();
    assert_eq!(
        (p.smc.lambda, p.smc.eta, p.smc.disturbance_bound, p.smc.gamma),
        (30.0, 1500.0, 30.0, 150.0)
    );
    assert_eq!((p.gait.period, p.gait.duty, p.smc.initial_mass), (0.5, 0.5, 150.0));
    let json = serde_json::to_string(&p).unwrap();
    assert_eq!(serde_json::from_str::<Params>(&json).unwrap(), p);
    // Values added to the description's `controller` section replace the ones it had and
    // keep the others.
    let with_section = |section: &str| {
        let mut robot = vehicle();
        let section: serde_json::Map<String, serde_json::Value> =
            serde_json::from_str(section).unwrap();
        for (group, values) in section {
            let entry = robot.controller.entry(group).or_insert_with(|| serde_json::json!({}));
            entry.as_object_mut().unwrap().extend(values.as_object().unwrap().clone());
        }
        Params::for_robot(&robot, &model())
    };
    let partial = with_section(r#"{"smc": {"gamma": 50}, "swing": {"height": 0.1}}"#).unwrap();
    assert_eq!((partial.smc.gamma, partial.smc.lambda, partial.swing.height), (50.0, 30.0, 0.1));
    assert!(with_section(r#"{"smc": {"gama": 50}}"#).is_err(), "a misspelt field is refused");
    assert!(
        serde_json::from_str::<Params>(r#"{"smc": {"gama": 50}}"#).is_err(),
        "a misspelt field is refused"
    );
    let bad = Params {
        gait: controller::GaitParams { duty: 1.0, ..controller::GaitParams::with_period(0.5) },
        ..params()
    };
    assert!(Controller::new(&vehicle(), bad, ControllerKind::Vmc).is_err());
    let mut renamed = vehicle();
    renamed.legs[0].foot = "toe".into();
    assert!(matches!(
        Controller::new(&renamed, params(), ControllerKind::Vmc),
        Err(Error::Model(_))
    ));
}
