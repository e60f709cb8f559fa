//! No damping, no contact, no torques, gravity on: mechanical energy is conserved in
//! continuous time. Semi-implicit Euler keeps the drift bounded and proportional to the step.
//! The joints' position limits are off: their dampers dissipate what the legs bring into them.

mod common;

use sim::Plant;

/// Largest |E(t) - E(0)| over `seconds` (J) and the largest kinetic energy met (J).
fn energy_drift(json: &str, substeps: usize, seconds: f64) -> (f64, f64) {
    let scenario = common::scenario(&json.replace("SUBSTEPS", &substeps.to_string()));
    let mut plant = Plant::new(&scenario).unwrap();
    let model = plant.model().clone();
    let mut data = spatial::Data::new(&model);
    let mut energy = |plant: &Plant| {
        let kinetic = spatial::kinetic_energy(&model, &mut data, plant.q(), plant.v()).unwrap();
        (kinetic + spatial::potential_energy(&model, &mut data, plant.q()).unwrap(), kinetic)
    };
    let (e0, _) = energy(&plant);
    let zero = vec![0.0; plant.actuated_joints().len()];
    let (mut drift, mut peak) = (0.0f64, 0.0f64);
    for _ in 0..(seconds / plant.control_period()).round() as usize {
        plant.step(&zero).unwrap();
        let (e, kinetic) = energy(&plant);
        drift = drift.max((e - e0).abs());
        peak = peak.max(kinetic);
    }
    (drift, peak)
}

fn assert_first_order(what: &str, json: &str, seconds: f64) {
    let (coarse, peak) = energy_drift(json, 2, seconds);
    let (fine, _) = energy_drift(json, 4, seconds);
    println!("{what}, {seconds} s, kinetic energy up to {peak:.2} J:");
    println!(
        "  energy drift {coarse:.3e} J at dt = 0.5 ms, {fine:.3e} J at 0.25 ms: ratio {:.3} (first order: 0.5)",
        fine / coarse
    );
    assert!((0.4..0.6).contains(&(fine / coarse)), "{coarse} -> {fine}");
    // A first-order scheme errs by about the fastest motion's angle per step; at 0.5 ms that
    // stays under 1 % of the energy in motion.
    assert!(coarse < 1e-2 * peak, "drift {coarse} J against {peak} J");
}

#[test]
fn a_hanging_vehicle_keeps_its_energy_to_first_order_in_the_step() {
    // The torso welded to the world; four legs released from bent postures swing as triple
    // pendulums.
    let json = r#"{"model": {"fixed_base": true}, "terrain": {"type": "none"}, "integration": {"substeps": SUBSTEPS},
        "joints": {"position_limits": false},
        "initial": {"joint_positions": [0.3, 0.8, -1.2, -0.2, -0.5, -0.4, 0.1, 1.2, -2.0, -0.4, 0.2, -0.9]}}"#;
    assert_first_order("hanging legs swinging", json, 2.0);
}

#[test]
fn a_spinning_free_fall_keeps_its_energy_to_first_order_in_the_step() {
    let json = r#"{"terrain": {"type": "none"}, "integration": {"substeps": SUBSTEPS},
        "joints": {"position_limits": false},
        "initial": {"base_velocity": [0.5, -0.3, 2.0, 3.0, -2.0, 4.0],
                    "joint_velocities": [1, -2, 3, -1, 2, -3, 0.5, 1, -1, 2, -0.5, 1]}}"#;
    assert_first_order("free fall, spinning, legs flailing", json, 1.0);
}
