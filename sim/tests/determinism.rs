//! The same scenario and the same inputs give bit-identical trajectories.

mod common;

use sim::Plant;

/// Every state and observation of a 2 s run, as bits.
fn run() -> Vec<u64> {
    // Everything at once: slope, noisy and delayed sensor, a load that lands, slides and is
    // lifted off, a push.
    let scenario = common::scenario(
        r#"{"terrain": {"type": "flat_then_slope", "start": 0.3, "angle": 0.1},
            "sensor": {"noise": {"base_position": 0.001, "base_orientation": 0.002, "base_linear_velocity": 0.01,
                                  "base_angular_velocity": 0.01, "joint_position": 0.001, "joint_velocity": 0.02},
                       "delay_ticks": 3, "seed": 42},
            "events": [{"type": "load_drop", "time": 0.3, "mass": 60, "size": [0.6, 0.3, 0.2], "drop_height": 0.15, "offset": [0.1, 0.05], "yaw": 0.3},
                       {"type": "push", "time": 0.8, "duration": 0.2, "force": [150, -80, 0], "point": [0.3, 0, 0.1]},
                       {"type": "load_removal", "time": 1.5}]}"#,
    );
    let mut plant = Plant::new(&scenario).unwrap();
    let standing = common::standing(&plant);
    let mut bits = Vec::new();
    for _ in 0..2000 {
        let tau = common::pd(&plant, &standing, common::KP, common::KD);
        plant.step(&tau).unwrap();
        let obs = plant.observe();
        let load = plant.load().map(|l| l.v).unwrap_or_default();
        bits.extend(
            plant
                .q()
                .iter()
                .chain(plant.v())
                .chain(&obs.q)
                .chain(&obs.v)
                .chain(&load)
                .map(|x| x.to_bits()),
        );
    }
    bits
}

#[test]
fn two_runs_of_the_same_scenario_are_bit_identical() {
    let (a, b) = (run(), run());
    let first_difference = a.iter().zip(&b).position(|(x, y)| x != y);
    println!("2 s, {} values compared: first difference {first_difference:?}", a.len());
    assert_eq!(a.len(), b.len());
    assert_eq!(first_difference, None);
}
