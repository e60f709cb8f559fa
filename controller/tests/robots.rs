//! The controller for a robot from its description: `Params::for_robot` gives the paper's
//! vehicle the paper's set-up, the rules alone carry the vehicle's tuning, a description's
//! `controller` section refuses keys it does not know, and joints are found by name, so that a
//! URDF whose legs are named (and so ordered) otherwise gets the same physical torques.

mod support;

use centroidal::QpSettings;
use controller::models::{Description, UrdfSource};
use controller::{
    BalanceParams, Command, Controller, ControllerKind, GaitParams, Output, Params, RobotParams,
    RobotState, SmcParams, StanceParams, SwingParams, Terrain, TorsoGains, VmcParams,
};
use spatial::Model;
use support::{trotting_command, trotting_state, vehicle_controller};

fn vehicle() -> Description {
    Description::builtin("vehicle").unwrap()
}

/// The parameters of the paper's set-up: section 6's sliding-mode parameters and gait period,
/// and the gains tuned on the vehicle (`docs/tuning.md`), as `Params::default()` had them.
fn papers_set_up() -> Params {
    Params {
        balance: BalanceParams { enabled: true, periods: 2.0, max_offset: [0.55, 0.175] },
        gait: GaitParams {
            period: 0.5,
            duty: 0.5,
            offsets: [0.0, 0.5, 0.5, 0.0],
            early_touchdown: 0.5,
        },
        swing: SwingParams {
            height: 0.08,
            stiffness: [10000.0; 3],
            damping: [300.0; 3],
            velocity_gain: 0.05,
            max_step: 0.12,
            compensate_dynamics: true,
            travel: 0.75,
            probe_speed: 0.3,
            probe_depth: 0.05,
            feed_forward: true,
            feed_forward_damping: 0.02,
        },
        stance: StanceParams { compensate_dynamics: true, swing_reaction: true },
        torso: TorsoGains {
            roll: [1500.0, 80.0],
            pitch: [600.0, 50.0],
            yaw_rate: 10.0,
            heading: 25.0,
            forward: 20.0,
            lateral: 20.0,
            max_acceleration: 3.0,
            height: [200.0, 30.0],
        },
        smc: SmcParams {
            enabled: true,
            lambda: 30.0,
            eta: 1500.0,
            disturbance_bound: 30.0,
            gamma: 150.0,
            initial_mass: 150.0,
            // The rule's [m / 10, (1 + 1.5) m]: up to the vehicle with its heaviest load.
            mass_range: [21.0, 525.0],
        },
        qp: QpSettings {
            wrench_weights: [1.0, 1.0, 1.0, 10.0, 10.0, 10.0],
            force_weights: [1e-4; 3],
            friction: 0.6,
            min_normal_force: 10.0,
            // The rule's (1 + 1.5) W: a foot may carry the vehicle with its heaviest load.
            max_normal_force: 2.5 * 210.0 * 9.81,
            tolerance: 1e-6,
            max_iterations: 50,
            iterative_refinement: false,
        },
        vmc: VmcParams {
            nominal_mass: 210.0,
            height: [20000.0, 3000.0],
            roll: [3500.0, 185.0],
            pitch: [9500.0, 800.0],
            yaw_rate: 200.0,
            heading: vmc_heading_by_rule(),
            forward: 1000.0,
            lateral: 1000.0,
        },
        robot: RobotParams { clamp_torques: true, max_dt: 0.02 },
    }
}

/// VMC's heading spring on the vehicle, which its description leaves to the rule:
/// `0.25 m l^2 / tau^2 = 0.25 m g l`, about 292 N m/rad for its legs' 0.567 m.
fn vmc_heading_by_rule() -> f64 {
    let (robot, model) = (vehicle(), vehicle().model().unwrap());
    let torso = centroidal::TorsoModel::from_model(&model).unwrap();
    let s = controller::rules::Scales::of(&robot, &model, &torso).unwrap();
    // The rule's own arithmetic, so that the comparison below can be exact.
    let heading = 0.25 * s.mass * s.leg_length.powi(2) * s.tau.powi(-2);
    assert!((heading - 292.1).abs() < 0.1, "{heading}");
    heading
}

#[test]
fn the_vehicle_s_description_gives_the_paper_s_set_up() {
    let robot = vehicle();
    let p = Params::for_robot(&robot, &robot.model().unwrap()).unwrap();
    let expected = papers_set_up();
    assert_eq!(p.gait, expected.gait);
    assert_eq!(p.swing, expected.swing);
    assert_eq!(p.stance, expected.stance);
    assert_eq!(p.torso, expected.torso);
    assert_eq!(p.smc, expected.smc);
    assert_eq!(p.qp, expected.qp);
    assert_eq!(p.vmc, expected.vmc);
    assert_eq!(p.robot, expected.robot);
    assert_eq!(p, expected);
    assert_eq!(robot.standing_height, 0.687);
}

#[test]
fn the_rules_alone_come_within_10_percent_of_the_vehicle_s_tuning() {
    let mut robot = vehicle();
    let model = robot.model().unwrap();
    let tuned = Params::for_robot(&robot, &model).unwrap();
    robot.controller.clear();
    let derived = Params::for_robot(&robot, &model).unwrap();
    let pairs = [
        ("gait.period", derived.gait.period, tuned.gait.period),
        ("swing.stiffness[0]", derived.swing.stiffness[0], tuned.swing.stiffness[0]),
        ("swing.stiffness[1]", derived.swing.stiffness[1], tuned.swing.stiffness[1]),
        ("swing.stiffness[2]", derived.swing.stiffness[2], tuned.swing.stiffness[2]),
        ("swing.damping[0]", derived.swing.damping[0], tuned.swing.damping[0]),
        ("swing.damping[1]", derived.swing.damping[1], tuned.swing.damping[1]),
        ("swing.damping[2]", derived.swing.damping[2], tuned.swing.damping[2]),
        ("smc.lambda", derived.smc.lambda, tuned.smc.lambda),
        ("smc.eta", derived.smc.eta, tuned.smc.eta),
        ("smc.disturbance_bound", derived.smc.disturbance_bound, tuned.smc.disturbance_bound),
        ("smc.gamma", derived.smc.gamma, tuned.smc.gamma),
    ];
    let mut worst: f64 = 0.0;
    for (name, by_rule, value) in pairs {
        let off = (by_rule - value) / value;
        println!("{name:<22} by rule {by_rule:>10.3}, tuned {value:>8.1} ({:+.1} %)", 100.0 * off);
        assert!(off.abs() < 0.1, "{name}: {by_rule} by rule against {value} tuned");
        worst = worst.max(off.abs());
    }
    println!("worst: {:.1} %", 100.0 * worst);
}

#[test]
fn an_unknown_key_in_the_controller_section_is_refused_by_name() {
    for (section, name) in
        [(r#"{"smc": {"lamda": 3}}"#, "lamda"), (r#"{"smcc": {"lambda": 3}}"#, "smcc")]
    {
        let mut robot = vehicle();
        robot.controller = serde_json::from_str(section).unwrap();
        let model = robot.model().unwrap();
        let err = Params::for_robot(&robot, &model).unwrap_err();
        println!("{section}: {err}");
        assert!(err.to_string().contains(&format!("`{name}`")), "{section}: {err}");
    }
}

/// The vehicle's legs renamed to the other common convention: front/hind and left/right
/// first. The model orders a body's children by name, so the vehicle's FL, FR, RL, RR become
/// LF, LH, RF, RH: the front-right leg's joints come after the rear-left's.
const RENAMES: [(&str, &str); 4] = [("FL", "LF"), ("FR", "RF"), ("RL", "LH"), ("RR", "RH")];

/// `name` with its leg prefix renamed.
fn renamed(name: &str) -> String {
    for (old, new) in RENAMES {
        if let Some(rest) = name.strip_prefix(old).filter(|rest| rest.starts_with('_')) {
            return format!("{new}{rest}");
        }
    }
    panic!("'{name}' has no leg prefix")
}

/// The vehicle with its legs renamed ([`RENAMES`]): its URDF and its description, which names
/// the same legs (FL is `LF_...`, and so on).
fn renamed_vehicle() -> Description {
    let mut urdf = models::vehicle::URDF.to_string();
    for (old, new) in RENAMES {
        urdf = urdf.replace(&format!("\"{old}_"), &format!("\"{new}_"));
    }
    for (old, _) in RENAMES {
        assert!(!urdf.contains(&format!("{old}_")), "{old}_ is left in the URDF");
    }
    let mut robot = vehicle();
    robot.name = "vehicle_renamed".into();
    robot.urdf = UrdfSource::Text(urdf);
    for leg in &mut robot.legs {
        leg.joints = leg.joints.each_ref().map(|j| renamed(j));
        leg.foot = renamed(&leg.foot);
    }
    for sphere in &mut robot.contact_spheres {
        sphere.frame = renamed(&sphere.frame);
    }
    robot
}

/// The name of each actuated joint in model order (that of `v[6..]`).
fn joint_names(model: &Model) -> Vec<String> {
    let mut names = vec![String::new(); 12];
    for joint in model.joints().iter().filter(|j| j.nv() == 1) {
        names[joint.idx_v - 6] = joint.name.clone();
    }
    names
}

/// `state`, whose joints are in the order `perm` maps from: joint `k` of the result is joint
/// `perm[k]` of `state`.
fn permuted(state: &RobotState, perm: &[usize; 12]) -> RobotState {
    RobotState {
        joint_positions: perm.map(|k| state.joint_positions[k]),
        joint_velocities: perm.map(|k| state.joint_velocities[k]),
        ..*state
    }
}

/// The largest difference between torques in the vehicle's order and torques in the renamed
/// model's order, mapped by name (`perm`).
fn torque_difference(vehicle: &Output, renamed: &Output, perm: &[usize; 12]) -> f64 {
    (0..12).map(|k| (renamed.torques[k] - vehicle.torques[perm[k]]).abs()).fold(0.0, f64::max)
}

#[test]
fn joints_are_found_by_name_so_a_renamed_robot_gets_the_same_physical_torques() {
    let robot = renamed_vehicle();
    let model = robot.model().unwrap();
    let original = vehicle().model().unwrap();
    // Joint k of the renamed model is joint perm[k] of the vehicle's.
    let names = joint_names(&original);
    let perm: [usize; 12] = std::array::from_fn(|k| {
        let name = &joint_names(&model)[k];
        let old = RENAMES.iter().find(|(_, new)| name.starts_with(new)).unwrap().0;
        let original_name = format!("{old}{}", &name[2..]);
        names.iter().position(|n| *n == original_name).unwrap()
    });
    // The renamed model orders its legs LF, LH, RF, RH: FL, RL, FR, RR, not the vehicle's
    // FL, FR, RL, RR, so a controller that assumed the vehicle's order would drive the wrong
    // joints.
    assert_eq!(perm, [0, 1, 2, 6, 7, 8, 3, 4, 5, 9, 10, 11], "{:?}", joint_names(&model));
    assert_ne!(perm, std::array::from_fn(|k| k), "the permutation is not the identity");
    let params = Params::for_robot(&robot, &model).unwrap();
    let vehicle_params = Params::for_robot(&vehicle(), &original).unwrap();
    assert_eq!(params, vehicle_params);

    let stand = Command::standing(robot.standing_height);
    let trot = trotting_command(robot.standing_height);
    for kind in ControllerKind::ALL {
        let mut a = vehicle_controller(kind);
        let mut b = Controller::new(&robot, params.clone(), kind).unwrap();
        // The renamed controller fed the vehicle's joint order, as if it assumed that order.
        let mut wrong = Controller::new(&robot, params.clone(), kind).unwrap();
        // Standing, starting, trotting through both pairs with a foot out of contact now and
        // then, and stopping.
        let (mut worst, mut worst_force, mut wrong_worst) = (0.0, 0.0, 0.0);
        for k in 0..400 {
            let t = k as f64 * 0.002;
            let mut state = trotting_state(t, Terrain { height: 0.0, slope: 0.02, roughness: 0.0 });
            if k % 7 == 0 {
                state.contacts = Some([true, k % 2 == 0, true, true]);
            }
            let command = if (50..350).contains(&k) { &trot } else { &stand };
            let out_a = *a.tick(&state, command).unwrap();
            let out_b = *b.tick(&permuted(&state, &perm), command).unwrap();
            let out_wrong = *wrong.tick(&state, command).unwrap();
            worst = f64::max(worst, torque_difference(&out_a, &out_b, &perm));
            wrong_worst = f64::max(wrong_worst, torque_difference(&out_a, &out_wrong, &perm));
            for (fa, fb) in out_a.diagnostics.forces.iter().zip(&out_b.diagnostics.forces) {
                worst_force = f64::max(worst_force, (fa - fb).norm());
            }
            assert_eq!(out_a.diagnostics.stance, out_b.diagnostics.stance, "{kind}, tick {k}");
        }
        println!(
            "{kind}: torques by name differ by at most {worst:.1e} N m (forces {worst_force:.1e} \
             N); fed the vehicle's order, by {wrong_worst:.1} N m"
        );
        assert!(worst < 1e-9, "{kind}: {worst} N m");
        assert!(worst_force < 1e-9, "{kind}: {worst_force} N");
        assert!(wrong_worst > 1.0, "{kind}: the wrong order went unnoticed ({wrong_worst} N m)");
    }
}
