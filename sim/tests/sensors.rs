//! The plant's sensors: an IMU on the torso (specific force and angular velocity in the IMU
//! frame, white noise and bias random walk) and joint encoders (quantized), all delayed with
//! the rest of the observation.

mod common;

use sim::spatial::{Matrix3, SE3, Vector3};
use sim::{Observation, Plant, Scenario, SimError};

/// A 2 kg brick (principal axes along its own, origin at its centre of mass), an `imu` link
/// fixed 0.2 m along its x, turned a quarter turn about z, and a pendulum arm hanging from it.
/// With no collision shape, it has no contact points.
const BRICK: &str = r#"<robot name="brick">
  <link name="body"><inertial><mass value="2"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.04"/></inertial></link>
  <joint name="imu_joint" type="fixed"><parent link="body"/><child link="imu"/><origin xyz="0.2 0 0" rpy="0 0 1.5707963267948966"/></joint>
  <link name="imu"/>
  <joint name="swing" type="continuous"><parent link="body"/><child link="arm"/><origin xyz="0 0 -0.1"/><axis xyz="0 1 0"/></joint>
  <link name="arm"><inertial><origin xyz="0 0 -0.2"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
</robot>"#;

/// The brick without its arm: one free body.
fn lone_brick() -> String {
    let start = BRICK.find(r#"  <joint name="swing""#).unwrap();
    let end = BRICK.find("</robot>").unwrap();
    format!("{}{}", &BRICK[..start], &BRICK[end..])
}

/// A scenario of the brick (`urdf` its text) with these other top-level fields.
fn brick(urdf: &str, fields: &str) -> Scenario {
    let text = serde_json::to_string(urdf).unwrap();
    let json = format!(
        r#"{{"model": {{"robot": {{"urdf": {{"text": {text}}}}}}}, "terrain": {{"type": "none"}},
            {fields}}}"#
    );
    Scenario::from_json(&json).unwrap()
}

/// A perfect IMU on the `imu` frame, exact encoders.
const PERFECT: &str = r#""sensor": {"imu": {"frame": "imu",
    "accelerometer": {"noise_density": 0, "bias_random_walk": 0},
    "gyroscope": {"noise_density": 0, "bias_random_walk": 0}}, "encoders": {"resolution": 0}}"#;

/// The base's world rotation from the true configuration.
fn base_rotation(q: &[f64]) -> Matrix3 {
    SE3::unit_quaternion_xyzw(&q[3..7]).to_rotation_matrix().into_inner()
}

/// A vector as `(x, y, z)`.
fn show(v: &Vector3) -> String {
    format!("({:.6}, {:.6}, {:.6})", v.x, v.y, v.z)
}

fn close(a: &Vector3, b: &Vector3, tol: f64) -> bool {
    (a - b).norm() <= tol
}

/// The brick's IMU frame sits where its URDF puts it: 0.2 m along x, turned 90 degrees.
#[test]
fn the_imu_frame_is_the_urdf_frame_on_the_base() {
    let plant =
        Plant::new(&brick(BRICK, &format!(r#""initial": {{"base_height": 1.0}}, {PERFECT}"#)))
            .unwrap();
    let at = plant.imu_placement();
    let turn = Matrix3::new(0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    assert!(close(&at.translation, &Vector3::new(0.2, 0.0, 0.0), 1e-15));
    assert!((at.rotation - turn).norm() < 1e-15, "{}", at.rotation);
    let go1 = Scenario::from_json(
        r#"{"model": {"robot": {"builtin": "go1"}}, "sensor": {"imu": {"frame": "imu_link"}}}"#,
    )
    .unwrap();
    let go1 = Plant::new(&go1).unwrap();
    let expected = Vector3::new(-0.01592, -0.06659, -0.00617);
    println!("Go1's imu_link in its trunk: {}", show(&go1.imu_placement().translation));
    assert!(close(&go1.imu_placement().translation, &expected, 1e-12));
    assert_eq!(Plant::new(&Scenario::default()).unwrap().imu_placement(), &SE3::identity());
}

/// Go1 standing under a joint PD, its IMU on its `imu_link` (default: the ADIS16448's noise):
/// the mean specific force is the opposite of gravity in the IMU's axes and the mean rate the
/// trunk's (a slow rock), to the noise level.
#[test]
fn a_standing_robot_reads_the_opposite_of_gravity_and_its_rate() {
    let scenario =
        r#"{"model": {"robot": {"builtin": "go1"}}, "sensor": {"imu": {"frame": "imu_link"}}}"#;
    let mut plant = Plant::new(&common::scenario(scenario)).unwrap();
    let standing = common::standing(&plant);
    let (kp, kd) = (300.0, 2.0);
    let step = |plant: &mut Plant| {
        let tau = common::pd(plant, &standing, kp, kd);
        plant.step(&tau).unwrap();
    };
    for _ in 0..1000 {
        step(&mut plant);
    }
    let to_imu = plant.imu_placement().rotation.transpose();
    let velocity =
        |plant: &Plant| base_rotation(plant.q()) * Vector3::from_column_slice(&plant.v()[..3]);
    let (v0, n) = (velocity(&plant), 500);
    let (mut accel, mut gyro, mut up, mut rate) =
        (Vector3::zeros(), Vector3::zeros(), Vector3::zeros(), Vector3::zeros());
    for _ in 0..n {
        step(&mut plant);
        let imu = plant.observe().imu;
        assert_eq!(imu.time, plant.time());
        accel += imu.accelerometer / n as f64;
        gyro += imu.gyroscope / n as f64;
        up +=
            to_imu * base_rotation(plant.q()).transpose() * Vector3::new(0.0, 0.0, 9.81) / n as f64;
        rate += to_imu * Vector3::from_column_slice(&plant.v()[3..6]) / n as f64;
    }
    let drift = (velocity(&plant) - v0).norm() / (n as f64 * plant.control_period());
    println!(
        "Go1 standing, 1 s on, over 0.5 s: mean specific force {} m/s^2 (gravity's opposite in the IMU axes: {}; the trunk's mean acceleration {drift:.1e} m/s^2)",
        show(&accel),
        show(&up)
    );
    println!("  mean rate {} rad/s (the trunk's: {})", show(&gyro), show(&rate));
    assert!(drift < 1e-3, "the trunk is at rest");
    // White noise of 0.063 m/s^2 a sample averages to 2.8e-3 over 500 samples (per axis); the
    // bias walks 2.6e-3 in 1.5 s.
    assert!(close(&accel, &up, 0.012), "{accel} vs {up}");
    // White noise of 5.4e-3 rad/s averages to 2.4e-4; the bias walks 2.4e-5.
    assert!(close(&gyro, &rate, 1e-3), "{gyro} vs {rate}");
    assert!(rate.norm() < 0.01, "the trunk only rocks");
}

/// A body held still (a fixed base) in a tilted gravity: a perfect IMU reads exactly the
/// opposite of gravity in its own axes, at every tick, also with the arm swinging below.
#[test]
fn a_body_held_still_reads_the_opposite_of_gravity_in_the_imu_axes() {
    let mut scenario = brick(
        BRICK,
        &format!(
            r#""gravity": [1.0, -2.0, -9.5], "initial": {{"base_height": 1.0, "joint_positions": [0.0, 1.0]}}, {PERFECT}"#
        ),
    );
    scenario.model.fixed_base = true;
    let mut plant = Plant::new(&scenario).unwrap();
    // The IMU frame's axes are the body's turned 90 degrees about z: x_imu = y_body,
    // y_imu = -x_body, so -g = (-1, 2, 9.5) in the world (= the body) reads (2, 1, 9.5).
    let expected = Vector3::new(2.0, 1.0, 9.5);
    let mut swing = 0.0f64;
    for _ in 0..200 {
        plant.step(&[0.0]).unwrap();
        let imu = plant.observe().imu;
        assert!(close(&imu.accelerometer, &expected, 1e-12), "{}", imu.accelerometer);
        assert_eq!(imu.gyroscope, Vector3::zeros());
        swing = swing.max(plant.v()[0].abs());
    }
    assert!(swing > 0.5, "the arm swings ({swing} rad/s) while the body is held");
}

/// A tumbling brick (not about a principal axis, so its rate in its own axes changes): the
/// gyroscope reads the true angular velocity in the IMU axes, at every tick.
#[test]
fn a_spinning_body_reads_its_angular_velocity_in_the_imu_axes() {
    let mut plant = Plant::new(&brick(
        &lone_brick(),
        &format!(r#""gravity": [0, 0, -9.81], "initial": {{"base_height": 1.0, "base_velocity": [0.5, 0, 0, 1.0, -2.0, 3.0]}}, {PERFECT}"#),
    ))
    .unwrap();
    // x_imu = y_body, y_imu = -x_body: (1, -2, 3) in the body reads (-2, -1, 3).
    assert!(close(&plant.observe().imu.gyroscope, &Vector3::new(-2.0, -1.0, 3.0), 1e-15));
    let mut largest_change = 0.0f64;
    for _ in 0..500 {
        plant.step(&[]).unwrap();
        let v = plant.v();
        let expected = Vector3::new(v[4], -v[3], v[5]);
        let gyro = plant.observe().imu.gyroscope;
        assert!(close(&gyro, &expected, 1e-12), "{gyro} vs {expected}");
        largest_change = largest_change.max((gyro - Vector3::new(-2.0, -1.0, 3.0)).norm());
    }
    println!("over 0.5 s the rate in the IMU axes moved by up to {largest_change:.3} rad/s");
    assert!(largest_change > 0.5, "the tumble changes the rate in body axes");
}

/// In free fall, an IMU reads no specific force, wherever it is on the body (no spin): the
/// mean acceleration over each tick is gravity's, to round-off.
#[test]
fn a_falling_body_reads_no_specific_force() {
    let mut plant = Plant::new(&brick(
        &lone_brick(),
        &format!(r#""initial": {{"base_height": 1.0, "base_rpy": [0.3, -0.2, 1.0], "base_velocity": [1.0, 0.5, 2.0, 0, 0, 0]}}, {PERFECT}"#),
    ))
    .unwrap();
    let resting = plant.observe().imu.accelerometer;
    println!("the sample at t = 0 (acceleration taken as zero): {}", show(&resting));
    assert!((resting.norm() - 9.81).abs() < 1e-12);
    let mut largest = 0.0f64;
    for _ in 0..300 {
        plant.step(&[]).unwrap();
        largest = largest.max(plant.observe().imu.accelerometer.norm());
    }
    println!("0.3 s of free fall: specific force at most {largest:.3e} m/s^2");
    assert!(largest < 1e-9);
}

/// Spinning at 3 rad/s about its z axis in zero gravity, the brick's IMU 0.2 m from the axis
/// reads the centripetal acceleration `-w^2 r` (1.8 m/s^2 towards the axis), exactly the mean
/// over the tick `w x (r - Rz(-w T) r) / T` in the IMU's axes.
#[test]
fn an_imu_off_the_base_origin_reads_the_centripetal_acceleration() {
    let w = 3.0;
    let mut plant = Plant::new(&brick(
        &lone_brick(),
        &format!(r#""gravity": [0, 0, 0], "initial": {{"base_height": 1.0, "base_velocity": [0, 0, 0, 0, 0, {w}]}}, {PERFECT}"#),
    ))
    .unwrap();
    let period = plant.control_period();
    let r = Vector3::new(0.2, 0.0, 0.0);
    let (c, s) = ((w * period).cos(), (w * period).sin());
    let back = Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0); // Rz(-w T)
    let mean_body = Vector3::new(0.0, 0.0, w).cross(&(r - back * r)) / period;
    let to_imu = plant.imu_placement().rotation.transpose();
    let expected = to_imu * mean_body;
    let centripetal = to_imu * (-w * w * r);
    for _ in 0..100 {
        plant.step(&[]).unwrap();
        let accel = plant.observe().imu.accelerometer;
        assert!(close(&accel, &expected, 1e-9), "{accel} vs {expected}");
    }
    let accel = plant.observe().imu.accelerometer;
    println!(
        "IMU 0.2 m off a 3 rad/s spin axis: reads {} m/s^2 (-w^2 r = {}: the tick's mean leads by w T / 2)",
        show(&accel),
        show(&centripetal)
    );
    assert!(close(&accel, &centripetal, 2e-3 * centripetal.norm()));
    assert!(close(&centripetal, &Vector3::new(0.0, 1.8, 0.0), 1e-12), "y_imu = -x_body");
}

/// The vehicle's IMU at rest on the ground with the default ADIS16448 levels: differences of
/// successive accelerometer and gyroscope samples have the white noise's standard deviation
/// times sqrt(2) (the bias steps are 30 and 1000 times smaller).
#[test]
fn the_default_white_noise_has_the_adis16448_s_levels() {
    let scenario =
        Scenario::from_json(r#"{"model": {"fixed_base": true}, "terrain": {"type": "none"}}"#)
            .unwrap();
    let mut plant = Plant::new(&scenario).unwrap();
    let rate = scenario.sensor.imu.rate_hz;
    let (accel_sigma, gyro_sigma) = (2.0e-3 * rate.sqrt(), 1.6968e-4 * rate.sqrt());
    let n = 5000;
    let (mut accel_sq, mut gyro_sq) = (0.0, 0.0);
    let mut last = plant.observe().imu;
    for _ in 0..n {
        plant.step(&[0.0; 12]).unwrap();
        let imu = plant.observe().imu;
        accel_sq += (imu.accelerometer - last.accelerometer).norm_squared();
        gyro_sq += (imu.gyroscope - last.gyroscope).norm_squared();
        last = imu;
    }
    let accel_std = (accel_sq / (6 * n) as f64).sqrt();
    let gyro_std = (gyro_sq / (6 * n) as f64).sqrt();
    println!(
        "white noise: accelerometer {accel_std:.5} m/s^2 (2.0e-3 sqrt(1 kHz) = {accel_sigma:.5}), gyroscope {gyro_std:.6} rad/s (1.6968e-4 sqrt(1 kHz) = {gyro_sigma:.6})"
    );
    assert!((accel_std / accel_sigma - 1.0).abs() < 0.03);
    assert!((gyro_std / gyro_sigma - 1.0).abs() < 0.03);
}

/// Observations of the vehicle standing with every sensor noisy, under torques from the true
/// state (so that what is observed cannot change the trajectory).
fn observations(sensor: &str, ticks: usize) -> Vec<Observation> {
    let mut plant = Plant::new(&common::scenario(&format!(r#"{{"sensor": {sensor}}}"#))).unwrap();
    let standing = common::standing(&plant);
    let mut seen = vec![plant.observe().clone()];
    for _ in 0..ticks {
        let tau: Vec<f64> = (0..12)
            .map(|k| common::KP * (standing[k] - plant.q()[7 + k]) - common::KD * plant.v()[6 + k])
            .collect();
        plant.step(&tau).unwrap();
        seen.push(plant.observe().clone());
    }
    seen
}

#[test]
fn the_same_seed_gives_the_same_readings_and_each_sensor_its_own_noise() {
    let sensor = |seed: u64, accel: f64| {
        format!(
            r#"{{"seed": {seed}, "noise": {{"joint_position": 0.001}}, "imu": {{"accelerometer": {{"noise_density": {accel}}}}},
                "encoders": {{"noise": 1e-4, "velocity_noise": 1e-3}}}}"#
        )
    };
    let a = observations(&sensor(5, 2e-3), 200);
    let b = observations(&sensor(5, 2e-3), 200);
    let c = observations(&sensor(6, 2e-3), 200);
    let louder = observations(&sensor(5, 4e-3), 200);
    assert_eq!(a, b, "the same seed gives the same observations, bit for bit");
    assert!(a.iter().zip(&c).skip(1).all(|(a, c)| a.imu.accelerometer != c.imu.accelerometer
        && a.imu.gyroscope != c.imu.gyroscope
        && a.joint_positions != c.joint_positions
        && a.q != c.q));
    // A louder accelerometer changes the accelerometer only: the gyroscope, the encoders and
    // the estimated state keep their noise.
    for (a, l) in a.iter().zip(&louder).skip(1) {
        assert_ne!(a.imu.accelerometer, l.imu.accelerometer);
        assert_eq!(
            (&a.q, &a.v, &a.joint_positions, &a.joint_velocities, a.imu.gyroscope),
            (&l.q, &l.v, &l.joint_positions, &l.joint_velocities, l.imu.gyroscope)
        );
    }
}

/// The whole observation is delayed: with `delay_ticks` 3 the controller sees at tick k what
/// an undelayed sensor showed at tick k - 3, IMU and encoders included.
#[test]
fn the_delay_applies_to_the_imu_and_the_encoders() {
    let now = observations(r#"{"seed": 3, "encoders": {"noise": 1e-4}}"#, 50);
    let late = observations(r#"{"seed": 3, "encoders": {"noise": 1e-4}, "delay_ticks": 3}"#, 50);
    for (k, seen) in late.iter().enumerate() {
        assert_eq!(seen, &now[k.saturating_sub(3)], "tick {k}");
        assert_eq!(seen.imu.time, seen.time);
    }
}

/// The IMU at 250 Hz under a 1 kHz controller: a new sample every fourth tick, the last one
/// held in between; its noise is that of 250 Hz.
#[test]
fn a_slower_imu_samples_every_few_ticks_and_holds_its_sample() {
    let seen = observations(r#"{"imu": {"rate_hz": 250}}"#, 40);
    for (k, obs) in seen.iter().enumerate() {
        let sampled_at = (k / 4 * 4) as f64 * 1e-3;
        assert!((obs.imu.time - sampled_at).abs() < 1e-12, "tick {k}: {}", obs.imu.time);
        if k % 4 != 0 {
            assert_eq!(obs.imu, seen[k - 1].imu);
        }
    }
}

/// The vehicle's encoders (default 16 bits a turn) read each joint to within half a quantum,
/// on the grid; with a resolution of 0 and noise, the noise has the standard deviation asked.
#[test]
fn encoders_quantize_to_the_resolution_and_add_their_noise() {
    let mut plant = Plant::new(&Scenario::default()).unwrap();
    let standing = common::standing(&plant);
    let quantum = std::f64::consts::TAU / 65536.0;
    let mut off_grid = 0.0f64;
    for _ in 0..100 {
        let tau = common::pd(&plant, &standing, common::KP, common::KD);
        plant.step(&tau).unwrap();
        let obs = plant.observe();
        assert_eq!(obs.joint_velocities, plant.v()[6..]);
        for (reading, truth) in obs.joint_positions.iter().zip(&plant.q()[7..]) {
            assert!(
                (reading - truth).abs() <= 0.5 * quantum * (1.0 + 1e-9),
                "{reading} vs {truth}"
            );
            off_grid = off_grid.max((reading / quantum - (reading / quantum).round()).abs());
        }
    }
    println!(
        "16-bit encoders: every reading within half of {quantum:.3e} rad; off the grid by {off_grid:.1e} quanta"
    );
    assert!(off_grid < 1e-9);

    let mut plant = Plant::new(&common::scenario(
        r#"{"sensor": {"encoders": {"resolution": 0, "noise": 0.002, "velocity_noise": 0.01}}}"#,
    ))
    .unwrap();
    let (mut position_sq, mut rate_sq, mut count) = (0.0, 0.0, 0);
    for _ in 0..2000 {
        let tau = common::pd(&plant, &standing, common::KP, common::KD);
        plant.step(&tau).unwrap();
        let obs = plant.observe();
        for k in 0..12 {
            position_sq += (obs.joint_positions[k] - plant.q()[7 + k]).powi(2);
            rate_sq += (obs.joint_velocities[k] - plant.v()[6 + k]).powi(2);
            count += 1;
        }
    }
    let (position_std, rate_std) =
        ((position_sq / count as f64).sqrt(), (rate_sq / count as f64).sqrt());
    println!(
        "encoder noise: {position_std:.5} rad (asked 0.002), {rate_std:.5} rad/s (asked 0.01)"
    );
    assert!((position_std / 0.002 - 1.0).abs() < 0.03 && (rate_std / 0.01 - 1.0).abs() < 0.03);
}

/// A continuous joint's encoder reads its angle, in (-pi, pi].
#[test]
fn a_continuous_joint_s_encoder_reads_its_angle() {
    let mut scenario = brick(
        BRICK,
        &format!(
            r#""initial": {{"base_height": 1.0, "joint_positions": [-0.5, -0.8660254037844386]}}, {PERFECT}"#
        ),
    );
    scenario.model.fixed_base = true;
    let plant = Plant::new(&scenario).unwrap();
    let angle = plant.observe().joint_positions[0];
    assert!((angle - (-2.0 * std::f64::consts::FRAC_PI_3)).abs() < 1e-12, "{angle}");
}

/// A change to a scenario.
type Edit = fn(&mut Scenario);

#[test]
fn bad_sensor_values_are_refused_naming_the_field() {
    let json_cases = [
        (r#"{"sensor": {"imu": {"rate_hz": 0}}}"#, "sensor.imu.rate_hz"),
        (r#"{"sensor": {"imu": {"rate_hz": -100}}}"#, "sensor.imu.rate_hz"),
        (
            r#"{"sensor": {"imu": {"accelerometer": {"noise_density": -1}}}}"#,
            "sensor.imu.accelerometer.noise_density",
        ),
        (
            r#"{"sensor": {"imu": {"gyroscope": {"bias_random_walk": -1e-5}}}}"#,
            "sensor.imu.gyroscope.bias_random_walk",
        ),
        (r#"{"sensor": {"encoders": {"resolution": -0.001}}}"#, "sensor.encoders.resolution"),
        (r#"{"sensor": {"encoders": {"velocity_noise": -1}}}"#, "sensor.encoders.velocity_noise"),
    ];
    for (json, field) in json_cases {
        let err = Scenario::from_json(json).unwrap_err();
        println!("{json}\n  -> {err}");
        assert!(matches!(&err, SimError::Invalid { field: f, .. } if f == field), "{json}: {err}");
    }
    let non_finite: [(Edit, &str); 4] = [
        (|s| s.sensor.imu.rate_hz = f64::INFINITY, "sensor.imu.rate_hz"),
        (|s| s.sensor.imu.rate_hz = f64::NAN, "sensor.imu.rate_hz"),
        (|s| s.sensor.imu.gyroscope.noise_density = f64::NAN, "sensor.imu.gyroscope.noise_density"),
        (|s| s.sensor.encoders.noise = f64::INFINITY, "sensor.encoders.noise"),
    ];
    for (edit, field) in non_finite {
        let mut scenario = Scenario::default();
        edit(&mut scenario);
        let err = Plant::new(&scenario).unwrap_err();
        println!("{field}: {err}");
        assert!(matches!(&err, SimError::Invalid { field: f, .. } if f == field), "{err}");
    }
    let frames = [
        (r#"{"sensor": {"imu": {"frame": "imu_link"}}}"#, "no frame named 'imu_link'"),
        (r#"{"sensor": {"imu": {"frame": "FL_foot"}}}"#, "'FL_foot' moves with joint 'FL_knee'"),
        (
            r#"{"model": {"fixed_base": true}, "sensor": {"imu": {"frame": "FL_hip"}}}"#,
            "'FL_hip' moves with joint 'FL_hip_roll'",
        ),
    ];
    for (json, message) in frames {
        let err = Plant::new(&Scenario::from_json(json).unwrap()).unwrap_err();
        println!("{json}\n  -> {err}");
        assert!(
            matches!(&err, SimError::Invalid { field, message: m } if field == "sensor.imu.frame" && m.contains(message)),
            "{err}"
        );
    }
    let err = Scenario::from_json(r#"{"sensor": {"imu": {"enabled": false}}}"#).unwrap_err();
    assert!(err.to_string().contains("enabled"), "{err}");
}
