//! The step allocates nothing once the plant exists (and the load has been dropped: a drop
//! builds the load's model once). A counting global allocator, per thread, checks it.

use alloc_count::{CountingAllocator, thread_allocations};
use sim::{Plant, Scenario};

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

#[test]
fn a_step_allocates_nothing() {
    let scenario = Scenario::from_json(
        r#"{"terrain": {"type": "flat_then_slope", "start": 0.3, "angle": 0.1}, "joints": {"friction": 1.0},
            "sensor": {"noise": {"joint_position": 0.001, "base_orientation": 0.001}, "delay_ticks": 2,
                       "imu": {"frame": "torso", "rate_hz": 500}, "encoders": {"noise": 1e-4, "velocity_noise": 1e-3}},
            "events": [{"type": "load_drop", "time": 0.0, "mass": 60, "size": [0.6, 0.3, 0.2], "drop_height": 0.05},
                       {"type": "push", "time": 0.1, "duration": 0.1, "force": [100, 0, 0]},
                       {"type": "load_removal", "time": 0.3}]}"#,
    )
    .unwrap();
    let mut plant = Plant::new(&scenario).unwrap();
    let description = plant.description().unwrap();
    let standing = description.standing_configuration(plant.model()).unwrap()[7..].to_vec();
    let mut tau = [0.0; 12];
    let mut step = |plant: &mut Plant| {
        let obs = plant.observe();
        for (k, t) in tau.iter_mut().enumerate() {
            *t = 2000.0 * (standing[k] - obs.joint_positions[k]) - 50.0 * obs.joint_velocities[k];
        }
        plant.step(&tau).unwrap();
    };
    step(&mut plant); // the drop
    let before = thread_allocations();
    for _ in 0..1000 {
        step(&mut plant);
    }
    let made = thread_allocations() - before;
    println!(
        "1000 control periods (load resting, a push, lift-off and removal, noisy sensor, IMU and encoders): {made} allocations"
    );
    assert_eq!(made, 0);
}

/// A joint beyond its limit costs a mass matrix and its factorisation per sub-step, in buffers
/// allocated once.
#[test]
fn a_step_with_a_joint_at_its_limit_allocates_nothing() {
    let scenario =
        Scenario::from_json(r#"{"model": {"fixed_base": true}, "terrain": {"type": "none"}}"#)
            .unwrap();
    let mut plant = Plant::new(&scenario).unwrap();
    let mut tau = [0.0; 12];
    tau[2] = 500.0; // the FL knee, driven into its straight-leg limit
    for _ in 0..100 {
        plant.step(&tau).unwrap();
    }
    assert!(plant.q()[2] > 0.0, "the knee is beyond its limit");
    let before = thread_allocations();
    for _ in 0..100 {
        plant.step(&tau).unwrap();
    }
    let made = thread_allocations() - before;
    println!("100 control periods with the FL knee held against its limit: {made} allocations");
    assert!(plant.q()[2] > 0.0 && made == 0);
}
