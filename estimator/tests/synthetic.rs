//! The estimator against synthetic robots whose truth is known: standing still, trotting
//! with a noisy biased IMU, tilted at rest from a wrong start, and yawing with an offset IMU.

mod support;

use estimator::nalgebra::{UnitQuaternion, Vector3};
use estimator::{EstimatorParams, ImuMount, StateEstimator};
use support::{
    GRAVITY, ImuErrors, Motion, Sensors, base_bias, estimator_at_start, initial_state,
    offset_mount, run, tilt_error, truth,
};

#[test]
fn standing_still_with_a_perfect_imu_keeps_its_pose() {
    // Tilted a little, the IMU rotated and offset, no ground heights: legs and IMU alone.
    let motion = Motion::standing(0.05, -0.03);
    let mount = offset_mount();
    let mut sensors = Sensors::new(mount, None, 1000.0, 1);
    sensors.ground_known = false;
    let mut estimator = estimator_at_start(&motion, mount);
    let (mut drift, mut speed, mut tilt, mut foot) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
    run(&mut estimator, &motion, &mut sensors, 10.0, |_, truth, e| {
        drift = drift.max((e.position - truth.position).norm());
        speed = speed.max(e.linear_velocity.norm());
        tilt = tilt.max(tilt_error(truth, e));
        for (f, t) in e.feet.iter().zip(&truth.feet) {
            foot = foot.max((f - t).norm());
        }
    });
    let e = estimator.estimate();
    println!(
        "standing 10 s: max position drift {drift:.3e} m, max speed {speed:.3e} m/s, \
         max tilt error {tilt:.3e} rad, max foot error {foot:.3e} m, bias {:.3e}",
        e.gyro_bias.norm()
    );
    assert!(drift < 1e-3, "position drift {drift} m");
    assert!(speed < 1e-4, "speed {speed} m/s");
    assert!(tilt < 1e-6, "tilt error {tilt} rad");
    assert!(e.orientation.angle_to(&initial_state(&truth(&motion, 0.0)).orientation) < 1e-6);
    assert_eq!(e.rejected, 0);
}

#[test]
fn trotting_with_adis16448_noise_and_bias_tracks_the_truth() {
    let motion = Motion::trot();
    let mount = offset_mount();
    let gyro_bias = Vector3::new(0.005, -0.004, 0.003);
    let errors = ImuErrors::adis16448(gyro_bias, Vector3::new(0.01, -0.01, 0.02));
    let mut sensors = Sensors::new(mount, Some(errors), 1000.0, 2024);
    let mut estimator = estimator_at_start(&motion, mount);
    let (mut world, mut base, mut count) = (Vector3::zeros(), Vector3::zeros(), 0.0);
    let (mut tilt, mut tilt_late, mut yaw) = (0.0_f64, 0.0_f64, 0.0_f64);
    let mut height = 0.0_f64;
    run(&mut estimator, &motion, &mut sensors, 20.0, |t, truth, e| {
        if t >= 1.0 {
            let error = e.linear_velocity - truth.velocity;
            world += error.component_mul(&error);
            // In base axes: the heading-independent error (yaw drifts with the unobservable
            // yaw-rate bias, and rotates the world-axes velocity with it).
            let error = e.orientation.inverse() * e.linear_velocity
                - truth.orientation.inverse() * truth.velocity;
            base += error.component_mul(&error);
            count += 1.0;
            tilt = tilt.max(tilt_error(truth, e));
            height = height.max((e.position.z - truth.position.z).abs());
        }
        if t >= 10.0 {
            tilt_late = tilt_late.max(tilt_error(truth, e));
        }
        yaw = e.orientation.angle_to(&UnitQuaternion::from_rotation_matrix(&truth.orientation));
    });
    let rmse_base = (base / count).map(f64::sqrt);
    let rmse = (base.sum() / count).sqrt();
    let rmse_world = (world.sum() / count).sqrt();
    let end = truth(&motion, 20.0);
    let e = *estimator.estimate();
    let drift = e.position - end.position;
    let true_bias = base_bias(&mount, &errors);
    let bias_error = e.gyro_bias - true_bias;
    println!(
        "trot 20 s at 0.5 m/s, t >= 1 s: velocity RMSE in base axes {rmse:.4} m/s \
         (x {:.4}, y {:.4}, z {:.4}), in world axes {rmse_world:.4} m/s; \
         final position error ({:.4}, {:.4}, {:.4}) m over {:.2} m, max height error {height:.4} m; \
         max tilt error {tilt:.4} rad (t >= 1 s), {tilt_late:.4} rad (t >= 10 s); final attitude \
         error {yaw:.4} rad (yaw); gyro bias (base axes) true {:?} estimated {:?} rad/s",
        rmse_base.x,
        rmse_base.y,
        rmse_base.z,
        drift.x,
        drift.y,
        drift.z,
        end.position.x,
        true_bias.as_slice(),
        e.gyro_bias.as_slice(),
    );
    assert!(rmse < 0.02, "velocity RMSE {rmse} m/s");
    assert!(rmse_world < 0.05, "velocity RMSE in world axes {rmse_world} m/s");
    // Along track the drift is small; across track it is the yaw drift (about 0.07 rad at
    // the end, from the 3.5e-3 rad/s yaw-rate bias) times the distance walked.
    assert!(drift.x.abs() < 0.1, "along-track drift {}", drift.x);
    assert!(drift.xy().norm() < 0.5, "horizontal drift {drift}");
    assert!(yaw < 0.1, "attitude error {yaw} rad");
    assert!(drift.z.abs() < 0.01, "height error {}", drift.z);
    assert!(tilt < 0.01, "tilt error {tilt} rad");
    // The bias across gravity (x and y of a nearly level base) is observable; it starts at
    // zero, an error of 6.2e-3 rad/s.
    assert!(bias_error.xy().norm() < 2.5e-3, "bias error {bias_error}");
    assert_eq!(e.rejected, 0);
}

#[test]
fn tilted_robot_at_rest_converges_to_its_roll_and_pitch_from_a_level_start() {
    let motion = Motion::standing(0.2, -0.15);
    let mount = ImuMount::default();
    let errors = ImuErrors::adis16448(Vector3::new(0.004, -0.006, 0.002), Vector3::zeros());
    let mut sensors = Sensors::new(mount, Some(errors), 1000.0, 99);
    let mut initial = initial_state(&truth(&motion, 0.0));
    initial.orientation = UnitQuaternion::identity();
    let mut estimator =
        StateEstimator::new(EstimatorParams::default(), mount, GRAVITY, &initial).unwrap();
    let mut at = [0.0; 4];
    let mut roll_pitch = (0.0, 0.0);
    run(&mut estimator, &motion, &mut sensors, 20.0, |t, truth, e| {
        for (i, when) in [1.0, 5.0, 10.0, 20.0].into_iter().enumerate() {
            if (t - when).abs() < 1e-9 {
                at[i] = tilt_error(truth, e);
            }
        }
        let (r, p, _) = e.orientation.euler_angles();
        roll_pitch = (r, p);
    });
    let e = estimator.estimate();
    println!(
        "tilted at rest (roll 0.2, pitch -0.15) from level: tilt error {:.4} rad at start, \
         {:.2e} at 1 s, {:.2e} at 5 s, {:.2e} at 10 s, {:.2e} at 20 s; final roll {:.5}, pitch {:.5}; \
         position error {:.2e} m; bias error {:.2e} rad/s (x, y)",
        initial_state(&truth(&motion, 0.0)).orientation.angle_to(&UnitQuaternion::identity()),
        at[0],
        at[1],
        at[2],
        at[3],
        roll_pitch.0,
        roll_pitch.1,
        (e.position - truth(&motion, 20.0).position).norm(),
        (e.gyro_bias - errors.gyro_bias).xy().norm(),
    );
    assert!(at[2] < 0.01, "tilt error at 10 s {}", at[2]);
    assert!(at[3] < 2e-3, "tilt error at 20 s {}", at[3]);
    assert!((roll_pitch.0 - 0.2).abs() < 3e-3 && (roll_pitch.1 + 0.15).abs() < 3e-3);
}

#[test]
fn an_offset_imu_on_a_yawing_base_is_corrected_for_its_lever_arm() {
    // The base yaws ±0.5 rad at 1 Hz on its four still feet; the IMU is 0.15 m from the
    // base origin, so it sees up to 3 m/s² of tangential and 1.5 m/s² of centripetal
    // acceleration that the base origin does not have.
    let motion = Motion { yaw: 0.5, yaw_frequency: 1.0, roll: 0.02, ..Motion::standing(0.0, 0.0) };
    let mount = ImuMount { position: Vector3::new(0.15, 0.05, 0.02), ..ImuMount::default() };
    let errors = ImuErrors::adis16448(Vector3::zeros(), Vector3::zeros());
    let rmse = |claimed: ImuMount| {
        let mut sensors = Sensors::new(mount, Some(errors), 1000.0, 5);
        let mut estimator = estimator_at_start(&motion, claimed);
        let (mut squared, mut count) = (0.0, 0.0);
        run(&mut estimator, &motion, &mut sensors, 5.0, |_, truth, e| {
            squared += (e.linear_velocity - truth.velocity).norm_squared();
            count += 1.0;
        });
        (squared / count).sqrt()
    };
    let (corrected, ignored) = (rmse(mount), rmse(ImuMount::default()));
    println!(
        "yawing base, IMU 0.16 m off: velocity RMSE {corrected:.5} m/s with the lever arm, \
         {ignored:.5} m/s with the offset ignored"
    );
    assert!(corrected < 0.005, "velocity RMSE {corrected} m/s");
    assert!(ignored > 3.0 * corrected);
}
