//! A failing IMU in the loop: a NaN in one sample is rejected by the robot's estimator and
//! reported, and no NaN reaches the torques.

use closed_loop::controller::estimation::EstimationParams;
use closed_loop::controller::estimator::Rejection;
use closed_loop::controller::{Command, ControllerKind, Gait};
use closed_loop::models::Description;
use closed_loop::{Rig, sim};

#[test]
fn a_nan_from_the_imu_is_rejected_and_the_trot_goes_on() {
    let robot = Description::builtin("vehicle").unwrap();
    let mut rig =
        Rig::new(&robot, sim::Scenario::default(), ControllerKind::CentroidalSmc, None, false)
            .unwrap();
    rig.use_estimator(EstimationParams::default()).unwrap();
    let trot = Command { forward_speed: 0.3, gait: Gait::Trot, ..Command::standing(0.687) };
    let mut injected = false;
    while rig.plant().time() < 1.0 {
        if !injected && rig.plant().time() >= 0.5 {
            rig.inject_imu_fault();
            injected = true;
        }
        let out = rig.tick(&trot).unwrap();
        assert!(out.torques.iter().all(|t| t.is_finite()), "at {} s", rig.plant().time());
    }
    let estimate = rig.estimation().unwrap().estimate();
    assert_eq!(estimate.rejected, 1);
    assert_eq!(estimate.last_rejection, Some(Rejection::NonFiniteImu));
    assert!(estimate.position.iter().all(|x| x.is_finite()));
    let (x, z) = (rig.plant().q()[0], rig.plant().q()[2]);
    assert!(x > 0.1 && (z - 0.687).abs() < 0.03, "it trots on: x = {x} m, z = {z} m");
}
