//! Bad input and faults: every error names its culprit, nothing runs on garbage.

mod common;

use sim::models::UrdfSource;
use sim::{Plant, Robot, Scenario, SimError};

fn plant() -> Plant {
    Plant::new(&Scenario::default()).unwrap()
}

#[test]
fn a_non_finite_torque_is_refused_with_its_index() {
    let mut plant = plant();
    let mut tau = vec![0.0; 12];
    tau[3] = f64::NAN;
    let err = plant.step(&tau).unwrap_err();
    println!("{err}");
    assert!(matches!(err, SimError::NonFinite { what: "torque", index: 3, .. }), "{err:?}");
    tau[3] = 0.0;
    tau[7] = f64::INFINITY;
    assert!(matches!(plant.step(&tau).unwrap_err(), SimError::NonFinite { index: 7, .. }));
    let err = plant.step(&[0.0; 11]).unwrap_err();
    println!("{err}");
    assert!(matches!(err, SimError::Dimension { expected: 12, got: 11, .. }));
}

#[test]
fn a_non_finite_initial_state_is_refused_with_its_field_and_index() {
    let mut scenario = Scenario::default();
    scenario.initial.joint_positions =
        Some(vec![0.0, 0.1, f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let err = Plant::new(&scenario).unwrap_err();
    println!("{err}");
    assert!(err.to_string().contains("initial.joint_positions[2]"), "{err}");
    scenario.initial.joint_positions = Some(vec![0.0; 5]);
    let err = Plant::new(&scenario).unwrap_err();
    println!("{err}");
    assert!(
        err.to_string().contains("initial.joint_positions") && err.to_string().contains("12"),
        "{err}"
    );
}

#[test]
fn a_torque_beyond_the_effort_limit_is_clamped_and_reported() {
    let mut plant = plant();
    let mut tau = vec![0.0; 12];
    tau[2] = 900.0; // FL knee, limit 500 N m
    let report = plant.step(&tau).unwrap();
    println!(
        "asked 900 N m of the FL knee: applied {} N m, saturated {:?}",
        report.torque[2], report.saturated
    );
    assert_eq!(report.torque[2], 500.0);
    assert_eq!(report.saturated.iter().filter(|s| **s).count(), 1);
    assert!(report.saturated[2]);
}

/// The vehicle standing, its URDF text edited by `edit`.
fn vehicle_with(edit: impl Fn(String) -> String) -> Scenario {
    let mut scenario = Scenario::default();
    scenario.model.robot =
        Robot::Urdf(UrdfSource::Text(edit(sim::models::vehicle::URDF.to_string())));
    scenario.initial.joint_positions = Some(common::vehicle_standing());
    scenario
}

/// The FL hip roll's and FL knee's `<limit>` lines (the first of each in the file).
const FL_HIP_ROLL_LIMIT: &str = r#"<limit lower="-0.6" upper="0.6" effort="250" velocity="20"/>"#;
const FL_KNEE_LIMIT: &str = r#"<limit lower="-2.6" upper="0" effort="500" velocity="20"/>"#;

#[test]
fn an_effort_limit_of_0_holds_the_torque_at_0_and_no_limit_is_infinite() {
    // The workspace's convention (spatial's, Pinocchio's): a URDF effort of 0 is a limit of
    // 0; a <limit> without an effort is no limit (infinity).
    let scenario = vehicle_with(|urdf| {
        urdf.replacen(
            FL_KNEE_LIMIT,
            r#"<limit lower="-2.6" upper="0" effort="0" velocity="20"/>"#,
            1,
        )
        .replacen(
            FL_HIP_ROLL_LIMIT,
            r#"<limit lower="-0.6" upper="0.6" velocity="20"/>"#,
            1,
        )
    });
    let mut plant = Plant::new(&scenario).unwrap();
    let mut tau = vec![0.0; 12];
    (tau[0], tau[2], tau[5]) = (900.0, 40.0, -900.0); // FL hip roll, FL knee, FR knee
    let report = plant.step(&tau).unwrap();
    println!("asked {tau:?}: applied {:?}, saturated {:?}", report.torque, report.saturated);
    assert_eq!((report.torque[0], report.saturated[0]), (900.0, false), "no limit");
    assert_eq!((report.torque[2], report.saturated[2]), (0.0, true), "a limit of 0");
    assert_eq!((report.torque[5], report.saturated[5]), (-500.0, true), "the FR knee's 500");
    assert_eq!(report.saturated.iter().filter(|s| **s).count(), 2);
}

#[test]
fn a_negative_effort_limit_is_refused_with_the_joint_s_name() {
    let scenario = vehicle_with(|urdf| {
        urdf.replacen(
            FL_KNEE_LIMIT,
            r#"<limit lower="-2.6" upper="0" effort="-5" velocity="20"/>"#,
            1,
        )
    });
    let err = Plant::new(&scenario).unwrap_err();
    println!("{err}");
    assert!(matches!(&err, SimError::Dynamics(spatial::Error::Model(_))), "{err:?}");
    assert!(err.to_string().contains("joint 'FL_knee' has the effort limit -5"), "{err}");
}

#[test]
fn a_blow_up_stops_the_run_with_the_time() {
    // A push no robot survives: the kinetic energy passes the divergence bound.
    let scenario = common::scenario(
        r#"{"events": [{"type": "push", "time": 0.1, "duration": 1.0, "force": [0, 0, 1e6]}]}"#,
    );
    let mut plant = Plant::new(&scenario).unwrap();
    let err = (0..2000).find_map(|_| plant.step(&[0.0; 12]).err()).expect("the run should stop");
    println!("{err}");
    assert!(
        matches!(&err, SimError::Divergence { time, reason } if *time > 0.1 && reason.contains("kinetic energy")),
        "{err:?}"
    );
}

#[test]
fn a_contact_pressed_through_its_geometry_stops_the_run_with_the_time() {
    // Ground a thousand times too soft for the vehicle: its feet would have to sink 14 cm,
    // past their 3 cm radius.
    let scenario = common::scenario(r#"{"contact": {"ground": {"stiffness": 1e4}}}"#);
    let mut plant = Plant::new(&scenario).unwrap();
    let err = (0..2000).find_map(|_| plant.step(&[0.0; 12]).err()).expect("the run should stop");
    println!("{err}");
    assert!(
        matches!(&err, SimError::Divergence { time, reason } if *time > 0.0 && reason.contains("_foot")),
        "{err:?}"
    );
}

#[test]
fn a_bad_scenario_file_names_the_field() {
    let cases = [
        (r#"{"terrain": {"type": "flat", "hieght": 1.0}}"#, "hieght"),
        (r#"{"integration": {"substeps": 0}}"#, "integration.substeps"),
        (
            r#"{"events": [{"type": "load_drop", "time": 1, "mass": -60, "size": [0.6, 0.3, 0.2], "drop_height": 0.1}]}"#,
            "events[0].mass",
        ),
        (r#"{"events": [{"type": "load_removal", "time": 1}]}"#, "events[0].time"),
        (r#"{"contact": {"ground": {"friction": -0.1}}}"#, "contact.ground.friction"),
        (
            r#"{"contact": {"extra_spheres": [{"frame": "FL_knee_cap", "radius": 0.04}]}}"#,
            "contact.extra_spheres[0].frame",
        ),
        (r#"{"initial": {"base_height": "high"}}"#, "base_height"),
        (r#"{"terrain": {"type": "incline", "angle": 2.0}}"#, "terrain.angle"),
        (
            r#"{"events": [{"type": "push", "time": 1, "duration": 1, "force": [0, 0, 9], "pont": [0, 0, 0]}]}"#,
            "pont",
        ),
        (r#"{"events": [{"type": "lift", "time": 1}]}"#, "lift"),
        (
            r#"{"sensor": {"delay_ticks": 2, "noise": {"joint_position": -1}}}"#,
            "sensor.noise.joint_position",
        ),
    ];
    for (json, field) in cases {
        let err = Scenario::from_json(json).and_then(|s| Plant::new(&s)).unwrap_err();
        println!("{json}\n  -> {err}");
        assert!(err.to_string().contains(field), "{json}: {err}");
    }
}

/// An extra sphere on a link welded to the world cannot touch anything that moves: the plant
/// and the MJCF export refuse it alike, naming the entry.
#[test]
fn an_extra_sphere_fixed_to_the_world_is_refused_by_the_plant_and_the_export() {
    let json = r#"{"model": {"fixed_base": true}, "contact": {"extra_spheres": [{"frame": "torso", "radius": 0.1}]}}"#;
    let scenario = Scenario::from_json(json).unwrap();
    let model = scenario.model.load().unwrap();
    let errors = [
        Plant::new(&scenario).unwrap_err(),
        sim::mjcf::to_mjcf(&model, &scenario, None).unwrap_err(),
    ];
    for err in errors {
        let message = err.to_string();
        assert!(
            message.contains("contact.extra_spheres[0].frame")
                && message.contains("'torso' is fixed to the world"),
            "{message}"
        );
    }
}

#[test]
fn a_robot_that_is_not_there_is_refused_with_its_field() {
    let err = Scenario::from_json(r#"{"model": {"robot": {"builtin": "spot"}}}"#).unwrap_err();
    println!("{err}");
    assert!(err.to_string().contains("model.robot.builtin") && err.to_string().contains("go1"));
    // A description given in full is checked as models checks one, naming its key.
    let vehicle = sim::models::Description::builtin("vehicle").unwrap();
    let mut bad = vehicle.clone();
    bad.legs[0].foot_radius = -0.03;
    let scenario = Scenario {
        model: sim::ModelSpec { robot: Robot::Description(Box::new(bad)), fixed_base: false },
        ..Scenario::default()
    };
    let err = Plant::new(&scenario).unwrap_err();
    println!("{err}");
    let message = err.to_string();
    assert!(
        message.contains("model.robot.description") && message.contains("legs[FL].foot_radius")
    );
    // A model given in code must have the names of the scenario's description.
    let block = spatial::urdf::from_str(
        r#"<robot name="block"><link name="block"><inertial><mass value="1"/>
            <inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link></robot>"#,
        spatial::urdf::Root::FreeFlyer,
    )
    .unwrap();
    let err = Plant::with_model(block, &Scenario::default()).unwrap_err();
    println!("{err}");
    assert!(err.to_string().contains("model.robot.builtin") && err.to_string().contains("FL_foot"));
}

#[test]
fn a_posture_outside_the_joint_limits_is_refused_with_the_joint() {
    // A bare Go1 stands at its neutral configuration, its knees straight: 0 is outside the
    // knee's limits [-2.818, -0.888].
    let scenario =
        Scenario::from_json(r#"{"model": {"robot": {"urdf": {"builtin": "go1"}}}}"#).unwrap();
    let err = Plant::new(&scenario).unwrap_err();
    println!("{err}");
    let message = err.to_string();
    assert!(message.contains("initial.joint_positions[2]") && message.contains("'FL_calf_joint'"));
    let mut scenario = Scenario::default();
    scenario.initial.joint_positions =
        Some(vec![0.0, 0.3, 0.5, 0.0, 0.3, -0.7, 0.0, 0.3, -0.7, 0.0, 0.3, -0.7]);
    let err = Plant::new(&scenario).unwrap_err();
    println!("{err}");
    assert!(
        err.to_string().contains("initial.joint_positions[2]")
            && err.to_string().contains("'FL_knee'")
    );
    // With the limits off, the same posture runs.
    scenario.joints.position_limits = false;
    Plant::new(&scenario).unwrap();
}
