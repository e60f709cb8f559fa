//! An update allocates nothing: a trot's updates (stance, swing, four-foot phases) and the
//! rejection paths, measured with the workspace's counting allocator.

mod support;

use alloc_count::{CountingAllocator, count};
use estimator::Rejection;
use estimator::nalgebra::Vector3;
use support::{ImuErrors, Motion, Sensors, estimator_at_start, offset_mount, truth};

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

#[test]
fn an_update_allocates_nothing() {
    let motion = Motion::trot();
    let mount = offset_mount();
    let errors = ImuErrors::adis16448(Vector3::new(0.01, 0.0, 0.0), Vector3::zeros());
    let mut sensors = Sensors::new(mount, Some(errors), 1000.0, 11);
    let inputs: Vec<_> = (0..600)
        .map(|k| {
            let t = f64::from(k) * 1e-3;
            let truth = truth(&motion, t);
            let (mut imu, mut legs) = (sensors.imu(&truth, t), sensors.legs(&truth));
            match k {
                300 => imu.accelerometer.x = f64::NAN,
                301 => legs[1].trust = 2.0,
                302 => imu.time = 0.0,
                _ => {}
            }
            (imu, legs)
        })
        .collect();
    let mut estimator = estimator_at_start(&motion, mount);
    let (_, allocations) = count(|| {
        for (imu, legs) in &inputs {
            estimator.update(imu, legs);
        }
    });
    assert_eq!(allocations, 0);
    assert_eq!(estimator.estimate().rejected, 3);
    assert_eq!(estimator.estimate().last_rejection, Some(Rejection::BadTime));
}
