//! What falls comes to rest on the ground instead of sinking through it, and the scripted load
//! lands, rests and leaves when the scenario says.

mod common;

use sim::Plant;

#[test]
fn a_limp_vehicle_collapses_onto_its_knees_and_torso_and_lies_still() {
    let mut plant = Plant::new(&common::scenario("{}")).unwrap();
    for _ in 0..3000 {
        plant.step(&[0.0; 12]).unwrap();
    }
    let touching: Vec<&str> =
        plant.ground_contacts().iter().filter(|c| c.in_contact).map(|c| c.name.as_str()).collect();
    let model = plant.model().clone();
    let energy =
        spatial::kinetic_energy(&model, &mut spatial::Data::new(&model), plant.q(), plant.v())
            .unwrap();
    println!(
        "after 3 s limp: torso centre {:.4} m above the ground, kinetic energy {energy:.2e} J, touching: {touching:?}",
        plant.base_height().unwrap()
    );
    // The legs fold; what holds the torso up is its box corners and the knees, not the void.
    assert!(touching.iter().any(|n| n.contains("corner") || n.contains("shank")), "{touching:?}");
    assert!(plant.base_height().unwrap() > 0.05 && energy < 1e-2);
}

#[test]
fn a_load_that_misses_the_torso_lies_on_the_ground() {
    let scenario = common::scenario(
        r#"{"events": [{"type": "load_drop", "time": 0.1, "mass": 60, "size": [0.6, 0.3, 0.2], "drop_height": 0.1, "offset": [0, 1.0]}]}"#,
    );
    let mut plant = Plant::new(&scenario).unwrap();
    let standing = common::standing(&plant);
    common::hold(&mut plant, &standing, 2.0);
    let load = plant.load().unwrap();
    let ground: f64 = plant.load_ground_contacts().iter().map(|c| c.force.z).sum();
    println!(
        "load beside the robot: centre at z = {:.5} m (half its height: 0.1 m), ground carries {ground:.2} N of its {:.2} N, on torso {}",
        load.position.z,
        60.0 * 9.81,
        load.on_torso
    );
    assert!(!load.on_torso && (load.position.z - 0.1).abs() < 1e-3);
    assert!((ground - 60.0 * 9.81).abs() < 1.0);
}

#[test]
fn the_load_lands_rests_and_is_lifted_off_on_schedule() {
    let scenario = common::scenario(
        r#"{"joints": {"damping": 100},
            "events": [{"type": "load_drop", "time": 0.2, "mass": 60, "size": [0.6, 0.3, 0.2], "drop_height": 0.2},
                       {"type": "load_removal", "time": 1.5, "lift_speed": 1.0, "lift_duration": 0.5}]}"#,
    );
    let mut plant = Plant::new(&scenario).unwrap();
    let standing = common::standing(&plant);
    let mut first_touch = None;
    let mut history = Vec::new();
    for _ in 0..2500 {
        let tau = common::pd(&plant, &standing, common::KP, common::KD);
        let report = plant.step(&tau).unwrap();
        if report.load_on && first_touch.is_none() {
            first_touch = Some(report.time);
        }
        history.push((report.time, report.load_on, report.load_force.z, plant.load().is_some()));
    }
    // Free fall of 0.2 m takes sqrt(2 h / g) = 0.202 s.
    let landing = first_touch.unwrap();
    let rests = history
        .iter()
        .filter(|h| (1.0..1.5).contains(&h.0))
        .all(|h| h.1 && (h.2 + 588.6).abs() < 5.0);
    let lifted =
        history.iter().filter(|h| (1.51..2.0).contains(&h.0)).all(|h| !h.1 && h.2 == 0.0 && h.3);
    let gone = history.iter().filter(|h| h.0 > 2.001).all(|h| !h.3);
    println!(
        "dropped at 0.2 s from 0.2 m: first touch at {landing:.3} s (free fall predicts {:.3} s)",
        0.2 + (0.4f64 / 9.81).sqrt()
    );
    println!(
        "resting on the torso over [1.0, 1.5) s: {rests}; lifted and off over (1.51, 2.0) s: {lifted}; removed after 2.0 s: {gone}"
    );
    assert!((landing - 0.402).abs() < 0.003);
    assert!(rests && lifted && gone);
}
