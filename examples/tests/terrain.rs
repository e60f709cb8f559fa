//! Beyond the paper's plane: a step across the path and a rough field, walked on the robot's
//! own estimate with the terrain from its footholds (`TerrainSource::Footholds`: the plant's
//! ground is not told to the controller):
//! - the paper's vehicle with 30 kg at 0.3 m/s climbs an 8 cm step at x = 2 m and goes on past
//!   it, all four feet on the step;
//! - with 30 kg at 0.4 m/s it crosses a 3 cm rough field for 12 s without falling and with the
//!   torso within 5 cm of its height, for three fields.
//!
//! Release only: `cargo test --release -p trot --test terrain -- --nocapture`.

use trot::run::{Ending, RunResult, run};
use trot::spec::{Ground, Load, RunSpec, StateSource, TerrainSource};

fn carrying_30_kg(name: &str, ground: Ground, vx: f64, duration: f64, seed: u64) -> RunResult {
    let spec = RunSpec {
        name: name.into(),
        ground,
        vx,
        vy: 0.0,
        loads: vec![Load { mass: 30.0, t0: 1.0, t1: duration + 1.0, offset: [0.0; 2] }],
        duration,
        seed,
        estimator: StateSource::Estimator,
        terrain_estimate: TerrainSource::Footholds,
        ..RunSpec::default()
    };
    spec.validate().unwrap_or_else(|e| panic!("{e}"));
    run(&spec, |_| {}).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
#[cfg_attr(debug_assertions, ignore = "release only: cargo test --release -p trot --test terrain")]
fn the_vehicle_climbs_an_8_cm_step_with_30_kg_and_goes_on() {
    let step = sim::Step { x: 2.0, height: 0.08 };
    let r = carrying_30_kg("step", Ground::Steps(vec![step]), 0.3, 14.0, 0);
    assert_eq!(r.ending, Ending::Completed);
    let last = r.trace.last().unwrap();
    // The rear hips are `hip_half_base` behind the torso's origin: past the riser by a stride.
    let rear_hips = last.x - r.hip_half_base;
    println!(
        "8 cm step at 2 m: torso at x = {:.2} m, rear hips {:.2} m, height above the step {:.3} m",
        last.x, rear_hips, last.z
    );
    assert!(rear_hips > step.x + 0.3, "the rear hips reached only x = {rear_hips} m");
    assert!((last.z - r.spec.height).abs() < 0.03, "on the step the torso is {} m high", last.z);
}

#[test]
#[cfg_attr(debug_assertions, ignore = "release only: cargo test --release -p trot --test terrain")]
fn the_vehicle_crosses_a_3_cm_rough_field_with_30_kg() {
    for seed in [0, 1, 2] {
        let r = carrying_30_kg("rough", Ground::Rough(0.03), 0.4, 12.0, seed);
        let last = r.trace.last().unwrap();
        let worst = r.trace.iter().map(|s| (s.z - r.spec.height).abs()).fold(0.0, f64::max);
        println!(
            "3 cm rough field, seed {seed}: {:?}, x = {:.2} m, largest height error {:.1} mm",
            r.ending,
            last.x,
            1e3 * worst
        );
        assert_eq!(r.ending, Ending::Completed, "seed {seed}");
        assert!(worst <= 0.05, "seed {seed}: the height strayed {worst} m");
        assert!(last.x > trot::spec::SLOPE_START + 1.5, "seed {seed}: it reached x = {} m", last.x);
    }
}
