//! One plant step (a 1 ms control period: two 0.5 ms sub-steps) of the vehicle standing on
//! its four feet with the 60 kg load resting on its torso, joints held by a PD. Compared with
//! MuJoCo's mj_step on the same exported model by sim/mujoco/bench.

#[path = "../tests/common/mod.rs"]
mod common;

use criterion::{Criterion, criterion_group, criterion_main};
use sim::{Plant, Scenario, VEHICLE_STANDING};

/// One control period with the standing PD (the same as sim/mujoco/bench.py's).
fn step(plant: &mut Plant) {
    let tau = common::pd(plant, &VEHICLE_STANDING, common::KP, common::KD);
    plant.step(&tau).unwrap();
}

fn plant_step(c: &mut Criterion) {
    let scenario =
        Scenario::from_json(r#"{"events": [{"type": "load_drop", "time": 0.0, "mass": 60, "size": [0.6, 0.3, 0.2], "drop_height": 0.0}]}"#)
            .unwrap();
    let mut plant = Plant::new(&scenario).unwrap();
    // Let the load settle first, so that what is timed is the resting state.
    for _ in 0..1000 {
        step(&mut plant);
    }
    assert!(plant.report().load_on);
    c.bench_function("plant_step_1ms", |b| b.iter(|| step(&mut plant)));
}

criterion_group!(benches, plant_step);
criterion_main!(benches);
