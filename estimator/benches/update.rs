//! One `StateEstimator::update` at 1 kHz in a trot (two feet in stance, two swinging, and
//! the four-foot phases in between), with a rotated and offset IMU.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use estimator::nalgebra::Vector3;

#[path = "../tests/support/mod.rs"]
mod support;
use support::{ImuErrors, Motion, Sensors, estimator_at_start, offset_mount, truth};

fn update(c: &mut Criterion) {
    let motion = Motion::trot();
    let mount = offset_mount();
    let errors = ImuErrors::adis16448(Vector3::new(0.01, -0.008, 0.005), Vector3::zeros());
    let mut sensors = Sensors::new(mount, Some(errors), 1000.0, 7);
    // Five seconds of inputs (the motion's relative kinematics, attitude and IMU readings
    // repeat every 5 s), precomputed so that only the update is timed; the clock runs on.
    let inputs: Vec<_> = (0..5000)
        .map(|k| {
            let t = f64::from(k) * 1e-3;
            let truth = truth(&motion, t);
            (sensors.imu(&truth, t), sensors.legs(&truth))
        })
        .collect();
    let mut estimator = estimator_at_start(&motion, mount);
    let mut k = 0usize;
    let mut time_offset = 0.0;
    c.bench_function("estimator update (trot, 1 kHz)", |b| {
        b.iter(|| {
            let (mut imu, legs) = inputs[k % inputs.len()];
            if k.is_multiple_of(inputs.len()) && k > 0 {
                time_offset += 5.0;
            }
            imu.time += time_offset;
            k += 1;
            black_box(estimator.update(black_box(&imu), black_box(&legs)).position.x)
        })
    });
}

criterion_group!(benches, update);
criterion_main!(benches);
