//! Bad input: every kind is rejected, counted and named, the estimate stays finite and
//! keeps tracking; bad parameters, mounts, gravity and initial states are refused by name.

mod support;

use estimator::nalgebra::{Matrix3, UnitQuaternion, Vector3};
use estimator::{
    Error, Estimate, EstimatorParams, ImuMount, ImuSample, InitialState, LEGS, LegMeasurement,
    Rejection, StateEstimator,
};
use support::{GRAVITY, Motion, Sensors, estimator_at_start, initial_state, offset_mount, truth};

/// Spoils a leg measurement.
type Spoil = fn(&mut LegMeasurement);
/// Picks a parameter.
type Field = fn(&mut EstimatorParams) -> &mut f64;

fn finite(e: &Estimate) -> bool {
    e.position
        .iter()
        .chain(e.linear_velocity.iter())
        .chain(e.angular_velocity.iter())
        .chain(e.gyro_bias.iter())
        .chain(e.orientation.coords.iter())
        .chain(e.feet.iter().flat_map(|f| f.iter()))
        .all(|x| x.is_finite())
}

/// A standing robot: runs `steps` good samples from `start`, returns the time of the next.
fn stand(
    estimator: &mut StateEstimator,
    sensors: &mut Sensors,
    motion: &Motion,
    start: usize,
    steps: usize,
) -> usize {
    for k in start..start + steps {
        let t = k as f64 * 1e-3;
        let truth = truth(motion, t);
        let e = estimator.update(&sensors.imu(&truth, t), &sensors.legs(&truth));
        assert!(finite(e));
    }
    start + steps
}

fn setup() -> (StateEstimator, Sensors, Motion) {
    let motion = Motion::standing(0.03, 0.02);
    let mount = offset_mount();
    (estimator_at_start(&motion, mount), Sensors::new(mount, None, 1000.0, 3), motion)
}

fn error_to_truth(e: &Estimate, motion: &Motion) -> f64 {
    (e.position - truth(motion, e.time).position).norm()
}

#[test]
fn a_nan_imu_sample_is_rejected_counted_and_held_over() {
    let (mut estimator, mut sensors, motion) = setup();
    let k = stand(&mut estimator, &mut sensors, &motion, 0, 500);
    let t = k as f64 * 1e-3;
    let truth_now = truth(&motion, t);
    let legs = sensors.legs(&truth_now);
    for bad in [
        Vector3::new(f64::NAN, 0.0, 9.81),
        Vector3::new(0.0, f64::INFINITY, 9.81),
        Vector3::new(0.0, 0.0, f64::NEG_INFINITY),
    ] {
        let rejected = estimator.estimate().rejected;
        let mut imu = sensors.imu(&truth_now, t);
        imu.time = estimator.estimate().time + 1e-3;
        imu.accelerometer = bad;
        let e = estimator.update(&imu, &legs);
        assert_eq!(e.rejected, rejected + 1);
        assert_eq!(e.last_rejection, Some(Rejection::NonFiniteImu));
        assert!(finite(e));
        let mut imu = sensors.imu(&truth_now, t);
        imu.time = e.time + 1e-3;
        imu.gyroscope.y = f64::NAN;
        let e = estimator.update(&imu, &legs);
        assert_eq!(e.rejected, rejected + 2);
        assert!(finite(e));
    }
    // The clock moved on with the held samples; good samples continue from there.
    let e = *estimator.estimate();
    assert!((e.time - (t + 0.005)).abs() < 1e-12, "time {}", e.time);
    let k = stand(&mut estimator, &mut sensors, &motion, k + 7, 500);
    let e = estimator.estimate();
    println!("after 6 non-finite IMU samples: position error {:.2e} m", error_to_truth(e, &motion));
    assert!(error_to_truth(e, &motion) < 1e-6);
    assert_eq!(e.rejected, 6);
    assert!(k > 0);
}

#[test]
fn a_bad_time_holds_the_estimate() {
    let (mut estimator, mut sensors, motion) = setup();
    let k = stand(&mut estimator, &mut sensors, &motion, 0, 100);
    let before = *estimator.estimate();
    let truth_now = truth(&motion, 0.1);
    let legs = sensors.legs(&truth_now);
    for time in [before.time, before.time - 0.01, f64::NAN, f64::INFINITY] {
        let imu = ImuSample { time, ..sensors.imu(&truth_now, 0.1) };
        let e = estimator.update(&imu, &legs);
        assert_eq!(e.last_rejection, Some(Rejection::BadTime));
        assert_eq!(
            (e.position, e.time, e.orientation),
            (before.position, before.time, before.orientation)
        );
    }
    assert_eq!(estimator.estimate().rejected, 4);
    // A gap restarts the clock without predicting over it.
    let imu = sensors.imu(&truth(&motion, 1.0), 1.0);
    let e = estimator.update(&imu, &sensors.legs(&truth(&motion, 1.0)));
    assert_eq!(e.last_rejection, Some(Rejection::TimeGap));
    assert_eq!(e.rejected, 5);
    assert!(finite(e) && error_to_truth(e, &motion) < 1e-6);
    stand(&mut estimator, &mut sensors, &motion, 1001, 100);
    assert!(k > 0 && error_to_truth(estimator.estimate(), &motion) < 1e-6);
}

#[test]
fn bad_legs_are_rejected_and_treated_as_swinging() {
    let (mut estimator, mut sensors, motion) = setup();
    let mut k = stand(&mut estimator, &mut sensors, &motion, 0, 200);
    let cases: [(Spoil, Rejection); 5] = [
        (|m| m.position.x = f64::NAN, Rejection::NonFiniteLeg { leg: 2 }),
        (|m| m.velocity.z = f64::INFINITY, Rejection::NonFiniteLeg { leg: 2 }),
        (|m| m.ground_height = Some(f64::NAN), Rejection::NonFiniteLeg { leg: 2 }),
        (|m| m.trust = 1.5, Rejection::TrustOutOfRange { leg: 2 }),
        (|m| m.trust = -0.1, Rejection::TrustOutOfRange { leg: 2 }),
    ];
    for (i, (spoil, rejection)) in cases.iter().enumerate() {
        for _ in 0..100 {
            let t = k as f64 * 1e-3;
            let truth = truth(&motion, t);
            let mut legs = sensors.legs(&truth);
            spoil(&mut legs[2]);
            let e = estimator.update(&sensors.imu(&truth, t), &legs);
            assert_eq!(e.last_rejection, Some(*rejection));
            assert!(finite(e));
            k += 1;
        }
        assert_eq!(estimator.estimate().rejected, 100 * (i as u32 + 1));
    }
    let e = estimator.estimate();
    println!("after 500 bad samples of leg 2: position error {:.2e} m", error_to_truth(e, &motion));
    assert!(error_to_truth(e, &motion) < 1e-6);
    // A NaN trust is a non-finite leg.
    let t = k as f64 * 1e-3;
    let truth = truth(&motion, t);
    let mut legs = sensors.legs(&truth);
    legs[0].trust = f64::NAN;
    let e = estimator.update(&sensors.imu(&truth, t), &legs);
    assert_eq!(e.last_rejection, Some(Rejection::NonFiniteLeg { leg: 0 }));
}

#[test]
fn absurd_finite_input_never_makes_the_estimate_non_finite() {
    let (mut estimator, mut sensors, motion) = setup();
    let start = stand(&mut estimator, &mut sensors, &motion, 0, 100);
    let huge = [1e300, -1e308, f64::MAX, 1e200];
    for (k, &h) in (start..).zip(&huge) {
        let t = k as f64 * 1e-3;
        let truth = truth(&motion, t);
        let mut legs = sensors.legs(&truth);
        legs[1].position.x = h;
        legs[3].velocity.y = -h;
        let imu = ImuSample {
            accelerometer: Vector3::repeat(h),
            gyroscope: Vector3::new(h, -h, h),
            ..sensors.imu(&truth, t)
        };
        let e = estimator.update(&imu, &legs);
        assert!(finite(e), "{e:?}");
    }
    println!(
        "absurd inputs: {} rejected, last {:?}",
        estimator.estimate().rejected,
        estimator.estimate().last_rejection
    );
    assert!(estimator.estimate().rejected > 0);
}

#[test]
fn reset_restarts_and_refuses_a_non_finite_state() {
    let (mut estimator, mut sensors, motion) = setup();
    stand(&mut estimator, &mut sensors, &motion, 0, 100);
    let initial = initial_state(&truth(&motion, 0.0));
    let mut bad = initial;
    bad.feet[3].z = f64::NAN;
    estimator.reset(&bad);
    assert_eq!(estimator.estimate().last_rejection, Some(Rejection::BadInitialState));
    assert!(finite(estimator.estimate()));
    estimator.reset(&initial);
    let e = estimator.estimate();
    assert_eq!((e.rejected, e.last_rejection, e.time), (0, None, 0.0));
    assert_eq!(e.position, initial.position);
    // The clock starts again at the next sample, even an earlier one.
    stand(&mut estimator, &mut sensors, &motion, 0, 100);
    assert_eq!(estimator.estimate().rejected, 0);
}

#[test]
fn bad_parameters_are_refused_by_name() {
    let fields: [(&str, Field); 14] = [
        ("attitude_kp", |p| &mut p.attitude_kp),
        ("attitude_ki", |p| &mut p.attitude_ki),
        ("accel_weight_band", |p| &mut p.accel_weight_band),
        ("max_gyro_bias", |p| &mut p.max_gyro_bias),
        ("accelerometer_noise", |p| &mut p.accelerometer_noise),
        ("foot_drift", |p| &mut p.foot_drift),
        ("leg_position_noise", |p| &mut p.leg_position_noise),
        ("leg_velocity_noise", |p| &mut p.leg_velocity_noise),
        ("ground_height_noise", |p| &mut p.ground_height_noise),
        ("swing_inflation", |p| &mut p.swing_inflation),
        ("initial_position_std", |p| &mut p.initial_position_std),
        ("initial_velocity_std", |p| &mut p.initial_velocity_std),
        ("initial_foot_std", |p| &mut p.initial_foot_std),
        ("max_dt", |p| &mut p.max_dt),
    ];
    let initial = InitialState {
        position: Vector3::new(0.0, 0.0, 0.3),
        orientation: UnitQuaternion::identity(),
        feet: [Vector3::zeros(); LEGS],
    };
    assert!(EstimatorParams::default().validate().is_ok());
    for (name, field) in fields {
        for value in [f64::NAN, f64::INFINITY, -1.0] {
            let mut params = EstimatorParams::default();
            *field(&mut params) = value;
            let Err(Error::BadParameter { field, .. }) = params.validate() else {
                panic!("{name} = {value} accepted");
            };
            assert_eq!(field, name);
            let error = StateEstimator::new(params, ImuMount::default(), GRAVITY, &initial);
            assert!(matches!(error, Err(Error::BadParameter { field, .. }) if field == name));
        }
    }
    // Zero is allowed for gains and process noise, not for measurement noise.
    let zero_ok = EstimatorParams { attitude_kp: 0.0, foot_drift: 0.0, ..Default::default() };
    assert!(zero_ok.validate().is_ok());
    let zero_bad = EstimatorParams { leg_position_noise: 0.0, ..Default::default() };
    assert!(zero_bad.validate().is_err());
    let message = zero_bad.validate().unwrap_err().to_string();
    assert_eq!(message, "parameter leg_position_noise must be positive and finite, got 0");

    let new = |mount: ImuMount, gravity: Vector3<f64>, initial: &InitialState| {
        StateEstimator::new(EstimatorParams::default(), mount, gravity, initial).map(|_| ())
    };
    let skewed = ImuMount {
        rotation: Matrix3::new(1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        ..ImuMount::default()
    };
    let mirrored = ImuMount {
        rotation: Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0)),
        ..ImuMount::default()
    };
    let lost = ImuMount { position: Vector3::new(f64::NAN, 0.0, 0.0), ..ImuMount::default() };
    for (mount, field) in [(skewed, "rotation"), (mirrored, "rotation"), (lost, "position")] {
        assert!(
            matches!(new(mount, GRAVITY, &initial), Err(Error::BadMount { field: f, .. }) if f == field)
        );
    }
    assert_eq!(new(ImuMount::default(), Vector3::zeros(), &initial), Err(Error::BadGravity));
    assert_eq!(
        new(ImuMount::default(), Vector3::repeat(f64::NAN), &initial),
        Err(Error::BadGravity)
    );
    let mut bad = initial;
    bad.position.y = f64::INFINITY;
    assert_eq!(
        new(ImuMount::default(), GRAVITY, &bad),
        Err(Error::BadInitialState { field: "position" })
    );
    let mut bad = initial;
    bad.feet[1].x = f64::NAN;
    assert_eq!(
        new(ImuMount::default(), GRAVITY, &bad),
        Err(Error::BadInitialState { field: "feet" })
    );
}

#[test]
fn parameters_read_from_json_with_defaults_and_refuse_unknown_fields() {
    let params: EstimatorParams =
        serde_json::from_str(r#"{ "attitude_kp": 2.5, "foot_drift": 0.02 }"#).unwrap();
    assert_eq!(params.attitude_kp, 2.5);
    assert_eq!(params.foot_drift, 0.02);
    assert_eq!(params.leg_velocity_noise, EstimatorParams::default().leg_velocity_noise);
    let text = serde_json::to_string(&EstimatorParams::default()).unwrap();
    assert_eq!(serde_json::from_str::<EstimatorParams>(&text).unwrap(), EstimatorParams::default());
    assert!(serde_json::from_str::<EstimatorParams>(r#"{ "attitude_kq": 1 }"#).is_err());
}
