//! One plant step (a 1 ms control period: two 0.5 ms sub-steps) of the vehicle standing on
//! its four feet with the 60 kg load resting on its torso, joints held by a PD. Compared with
//! MuJoCo's mj_step on the same exported model by sim/mujoco/bench.

#[path = "../tests/common/mod.rs"]
mod common;

use criterion::{Criterion, criterion_group, criterion_main};
use sim::{Plant, Scenario};

/// One control period with the PD on the standing posture `standing` (the same as
/// sim/mujoco/bench.py's).
fn step(plant: &mut Plant, standing: &[f64]) {
    let tau = common::pd(plant, standing, common::KP, common::KD);
    plant.step(&tau).unwrap();
}

fn plant_step(c: &mut Criterion) {
    let scenario =
        Scenario::from_json(r#"{"events": [{"type": "load_drop", "time": 0.0, "mass": 60, "size": [0.6, 0.3, 0.2], "drop_height": 0.0}]}"#)
            .unwrap();
    let mut plant = Plant::new(&scenario).unwrap();
    let standing = common::standing(&plant);
    // Let the load settle first, so that what is timed is the resting state.
    for _ in 0..1000 {
        step(&mut plant, &standing);
    }
    assert!(plant.report().load_on);
    c.bench_function("plant_step_1ms", |b| b.iter(|| step(&mut plant, &standing)));
}

criterion_group!(benches, plant_step);
criterion_main!(benches);
