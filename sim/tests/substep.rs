//! The default sub-step (0.5 ms) is converged on the hardest contact the plant sees: feet
//! slammed onto the ground by a trot-like stomp of the diagonal legs, with the load on.

mod common;

use sim::{Plant, PointKind};

/// Peak foot force (N) and the base height every 10 ms over 1 s of stomping (two stomps).
fn stomp(substeps: usize) -> (f64, Vec<f64>) {
    let scenario = common::scenario(&format!(
        r#"{{"integration": {{"substeps": {substeps}}},
            "events": [{{"type": "load_drop", "time": 0.0, "mass": 60, "size": [0.6, 0.3, 0.2], "drop_height": 0.0}}]}}"#
    ));
    let mut plant = Plant::new(&scenario).unwrap();
    let standing = common::standing(&plant);
    let (mut peak, mut heights) = (0.0f64, Vec::new());
    for tick in 0..1000 {
        let tau = common::pd(&plant, &common::stomp(&plant, &standing), 3000.0, 60.0);
        plant.step(&tau).unwrap();
        peak = plant
            .ground_contacts()
            .iter()
            .filter(|c| c.kind == PointKind::Sphere)
            .fold(peak, |p, c| p.max(c.force.z));
        if tick % 10 == 0 {
            heights.push(plant.base_height().unwrap());
        }
    }
    (peak, heights)
}

#[test]
fn the_default_substep_is_converged_on_stomping_feet() {
    let (peak, heights) = stomp(2);
    let (fine_peak, fine_heights) = stomp(8);
    let gap = heights.iter().zip(&fine_heights).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    println!(
        "stomping with the load, 1 s: peak foot force {peak:.0} N at 0.5 ms, {fine_peak:.0} N at 0.125 ms"
    );
    println!("  largest base height gap {:.3} mm", gap * 1e3);
    assert!((peak / fine_peak - 1.0).abs() < 0.01 && gap < 2e-4);
}
