//! The load resting on the standing robot (joints held by a PD on the standing posture): the
//! ground carries robot and load, and the torso carries the load.

mod common;

use sim::Plant;

const LOAD: f64 = 60.0;
const G: f64 = 9.81;

/// The vertical momentum of robot and load (kg m/s).
fn momentum(plant: &Plant, data: &mut spatial::Data) -> f64 {
    let model = plant.model();
    let robot = model.total_mass()
        * spatial::center_of_mass_velocity(model, data, plant.q(), plant.v()).unwrap().z;
    let load = plant.load().map_or(0.0, |l| {
        l.mass * (l.orientation * nalgebra::Vector3::new(l.v[0], l.v[1], l.v[2])).z
    });
    robot + load
}

#[test]
fn the_ground_carries_robot_and_load_and_the_torso_carries_the_load() {
    let scenario = common::scenario(
        r#"{"joints": {"damping": 100},
            "events": [{"type": "load_drop", "time": 0.2, "mass": 60, "size": [0.6, 0.3, 0.2], "drop_height": 0.1}]}"#,
    );
    let mut plant = Plant::new(&scenario).unwrap();
    let standing = common::standing(&plant);
    let mut data = spatial::Data::new(plant.model());
    let weight = (plant.model().total_mass() + LOAD) * G;
    common::hold(&mut plant, &standing, 2.0);
    // Averages over the next second; the momentum change over it is the residual motion.
    let p0 = momentum(&plant, &mut data);
    let ticks = 1000;
    let (mut ground, mut on_torso, mut always_on) = (0.0, 0.0, true);
    for _ in 0..ticks {
        let tau = common::pd(&plant, &standing, common::KP, common::KD);
        let report = plant.step(&tau).unwrap();
        on_torso += report.load_force.z / ticks as f64;
        always_on &= report.load_on;
        ground += plant
            .ground_contacts()
            .iter()
            .chain(plant.load_ground_contacts())
            .map(|c| c.force.z)
            .sum::<f64>()
            / ticks as f64;
    }
    let residual =
        (momentum(&plant, &mut data) - p0).abs() / (ticks as f64 * plant.control_period());
    let load = plant.load().unwrap();
    println!(
        "robot + load weight {weight:.2} N; mean ground force {ground:.3} N (gap {:.4} N, residual motion {residual:.4} N)",
        ground - weight
    );
    println!(
        "load on the torso: {always_on}; its mean force on the torso {on_torso:.2} N against its weight {:.2} N",
        LOAD * G
    );
    println!("load at ({:.4}, {:.4}, {:.4}) m", load.position.x, load.position.y, load.position.z);
    // The mean ground force equals the weight plus the rate of change of momentum, up to the
    // O(dt) of the discrete momentum balance (allowed: 1e-5 of the weight).
    assert!((ground - weight).abs() < residual + 1e-5 * weight, "{ground} vs {weight}");
    assert!(always_on && (on_torso + LOAD * G).abs() < 1e-3 * LOAD * G, "{on_torso}");
}
