//! Synthetic robots for the tests and the benchmark: a base trajectory known in closed form,
//! feet fixed in the world in stance and moving in swing, and the IMU readings and leg
//! kinematics that trajectory produces, with optional white noise and biases.

// Each test binary uses a different part of this module.
#![allow(dead_code)]

use std::f64::consts::{PI, TAU};

use estimator::nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use estimator::{
    Estimate, EstimatorParams, ImuMount, ImuSample, InitialState, LEGS, LegMeasurement,
    StateEstimator,
};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};

/// Hips in the base frame (FL, FR, RL, RR) and the nominal base height (m).
pub const HIPS: [(f64, f64); LEGS] = [(0.3, 0.15), (0.3, -0.15), (-0.3, 0.15), (-0.3, -0.15)];
pub const HEIGHT: f64 = 0.3;
pub const GRAVITY: Vector3<f64> = Vector3::new(0.0, 0.0, -9.81);

/// A trot: diagonal pairs (FL with RR, FR with RL) alternate.
#[derive(Clone, Copy, Debug)]
pub struct Gait {
    /// Period (s).
    pub period: f64,
    /// Fraction of the period in stance (above 0.5: four-foot phases).
    pub duty: f64,
    /// Swing apex height (m).
    pub lift: f64,
    /// Fraction of the stance over which trust ramps up (and down at its end).
    pub ramp: f64,
}

/// The base's motion: forward at `speed` with oscillations, over ground at height 0.
#[derive(Clone, Copy, Debug)]
pub struct Motion {
    pub speed: f64,
    /// Oscillation period (s): sway and roll at it, bob and pitch at half of it.
    pub period: f64,
    pub bob: f64,
    pub sway: f64,
    /// Constant roll and pitch (rad) and oscillation amplitudes (rad).
    pub roll0: f64,
    pub pitch0: f64,
    pub roll: f64,
    pub pitch: f64,
    /// Yaw amplitude (rad) and frequency (Hz).
    pub yaw: f64,
    pub yaw_frequency: f64,
    /// `None`: all four feet stand still where they are at time 0.
    pub gait: Option<Gait>,
}

impl Motion {
    /// Still, with the given constant roll and pitch.
    pub fn standing(roll0: f64, pitch0: f64) -> Self {
        Self {
            speed: 0.0,
            period: 0.5,
            bob: 0.0,
            sway: 0.0,
            roll0,
            pitch0,
            roll: 0.0,
            pitch: 0.0,
            yaw: 0.0,
            yaw_frequency: 0.0,
            gait: None,
        }
    }

    /// A trot at 0.5 m/s, period 0.5 s, duty 0.6, with a 1 cm bob, 5 mm sway, and roll,
    /// pitch and yaw oscillations of 0.02, 0.02 and 0.1 rad.
    pub fn trot() -> Self {
        Self {
            speed: 0.5,
            period: 0.5,
            bob: 0.01,
            sway: 0.005,
            roll0: 0.0,
            pitch0: 0.0,
            roll: 0.02,
            pitch: 0.02,
            yaw: 0.1,
            yaw_frequency: 0.2,
            gait: Some(Gait { period: 0.5, duty: 0.6, lift: 0.08, ramp: 0.2 }),
        }
    }
}

/// The ground truth at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Truth {
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
    pub acceleration: Vector3<f64>,
    pub orientation: Rotation3<f64>,
    /// Angular velocity and acceleration, base axes.
    pub omega: Vector3<f64>,
    pub alpha: Vector3<f64>,
    pub feet: [Vector3<f64>; LEGS],
    pub feet_velocity: [Vector3<f64>; LEGS],
    pub trust: [f64; LEGS],
}

/// Euler angles (roll, pitch, yaw) and their rates.
fn euler(m: &Motion, t: f64) -> ([f64; 3], [f64; 3]) {
    let w = TAU / m.period;
    let wy = TAU * m.yaw_frequency;
    let angles = [
        m.roll0 + m.roll * (w * t).sin(),
        m.pitch0 + m.pitch * (2.0 * w * t + 0.3).sin(),
        m.yaw * (wy * t).sin(),
    ];
    let rates = [
        m.roll * w * (w * t).cos(),
        2.0 * w * m.pitch * (2.0 * w * t + 0.3).cos(),
        m.yaw * wy * (wy * t).cos(),
    ];
    (angles, rates)
}

/// Body angular velocity of `R = Rz(yaw) Ry(pitch) Rx(roll)`.
fn omega(m: &Motion, t: f64) -> Vector3<f64> {
    let ([r, p, _], [dr, dp, dy]) = euler(m, t);
    Vector3::new(
        dr - dy * p.sin(),
        dp * r.cos() + dy * p.cos() * r.sin(),
        -dp * r.sin() + dy * p.cos() * r.cos(),
    )
}

pub fn truth(m: &Motion, t: f64) -> Truth {
    let w = TAU / m.period;
    let position =
        Vector3::new(m.speed * t, m.sway * (w * t).sin(), HEIGHT + m.bob * (2.0 * w * t).sin());
    let velocity =
        Vector3::new(m.speed, m.sway * w * (w * t).cos(), 2.0 * w * m.bob * (2.0 * w * t).cos());
    let acceleration = Vector3::new(
        0.0,
        -m.sway * w * w * (w * t).sin(),
        -4.0 * w * w * m.bob * (2.0 * w * t).sin(),
    );
    let ([r, p, y], _) = euler(m, t);
    let orientation = Rotation3::from_euler_angles(r, p, y);
    let h = 1e-5;
    let alpha = (omega(m, t + h) - omega(m, t - h)) / (2.0 * h);
    let mut feet = [Vector3::zeros(); LEGS];
    let mut feet_velocity = [Vector3::zeros(); LEGS];
    let mut trust = [1.0; LEGS];
    for (leg, &(hx, hy)) in HIPS.iter().enumerate() {
        let Some(g) = m.gait else {
            let start = truth_base_start(m);
            // On the ground (height 0), under the hip as the base stands at time 0.
            let hip = start.0 + start.1 * Vector3::new(hx, hy, 0.0);
            feet[leg] = Vector3::new(hip.x, hip.y, 0.0);
            continue;
        };
        let offset = [0.0, 0.5, 0.5, 0.0][leg];
        let cycles = t / g.period + offset;
        let n = cycles.floor();
        let phase = cycles - n;
        // Touchdown of cycle k: under the hip at mid-stance, on a base moving at `speed`.
        let touchdown = |k: f64| {
            let mid = (k - offset + g.duty / 2.0) * g.period;
            Vector3::new(hx + m.speed * mid, hy, 0.0)
        };
        if phase < g.duty {
            feet[leg] = touchdown(n);
            let ramp = g.ramp * g.duty;
            trust[leg] = (phase / ramp).min((g.duty - phase) / ramp).min(1.0);
        } else {
            let (a, b) = (touchdown(n), touchdown(n + 1.0));
            let s = (phase - g.duty) / (1.0 - g.duty);
            let ds = 1.0 / ((1.0 - g.duty) * g.period);
            let blend = (1.0 - (PI * s).cos()) / 2.0;
            let dblend = PI / 2.0 * (PI * s).sin() * ds;
            feet[leg] = a + (b - a) * blend + Vector3::z() * g.lift * (PI * s).sin();
            feet_velocity[leg] =
                (b - a) * dblend + Vector3::z() * g.lift * PI * (PI * s).cos() * ds;
            trust[leg] = 0.0;
        }
    }
    Truth {
        position,
        velocity,
        acceleration,
        orientation,
        omega: omega(m, t),
        alpha,
        feet,
        feet_velocity,
        trust,
    }
}

fn truth_base_start(m: &Motion) -> (Vector3<f64>, Rotation3<f64>) {
    let ([r, p, y], _) = euler(m, 0.0);
    (Vector3::new(0.0, 0.0, HEIGHT), Rotation3::from_euler_angles(r, p, y))
}

/// IMU noise and biases. Densities per √Hz; biases constant, in IMU axes.
#[derive(Clone, Copy, Debug)]
pub struct ImuErrors {
    pub gyro_density: f64,
    pub accel_density: f64,
    pub gyro_bias: Vector3<f64>,
    pub accel_bias: Vector3<f64>,
}

impl ImuErrors {
    /// The ADIS16448 noise densities (gyro 0.0097 °/s/√Hz, accel 0.2 mg/√Hz, as the
    /// RotorS/PX4 models use them) with the given gyro bias.
    pub fn adis16448(gyro_bias: Vector3<f64>, accel_bias: Vector3<f64>) -> Self {
        Self { gyro_density: 1.6968e-4, accel_density: 2.0e-3, gyro_bias, accel_bias }
    }
}

/// Produces the sensor readings of a truth.
pub struct Sensors {
    pub mount: ImuMount,
    pub errors: Option<ImuErrors>,
    pub rate: f64,
    pub ground_known: bool,
    rng: SmallRng,
}

impl Sensors {
    pub fn new(mount: ImuMount, errors: Option<ImuErrors>, rate: f64, seed: u64) -> Self {
        Self { mount, errors, rate, ground_known: true, rng: SmallRng::seed_from_u64(seed) }
    }

    fn gaussian(&mut self) -> Vector3<f64> {
        Vector3::from_fn(|_, _| {
            let u1: f64 = 1.0 - self.rng.random::<f64>();
            let u2: f64 = self.rng.random::<f64>();
            (-2.0 * u1.ln()).sqrt() * (TAU * u2).cos()
        })
    }

    pub fn imu(&mut self, truth: &Truth, time: f64) -> ImuSample {
        let (rm, r) = (self.mount.rotation, self.mount.position);
        let rot = truth.orientation;
        let (w, a) = (truth.omega, truth.alpha);
        let imu_acceleration = truth.acceleration + rot * (a.cross(&r) + w.cross(&w.cross(&r)));
        let specific_force = rot.inverse() * (imu_acceleration - GRAVITY);
        let mut sample = ImuSample {
            time,
            accelerometer: rm.transpose() * specific_force,
            gyroscope: rm.transpose() * w,
        };
        if let Some(e) = self.errors {
            let root_rate = self.rate.sqrt();
            let (gn, an) = (self.gaussian(), self.gaussian());
            sample.gyroscope += e.gyro_bias + gn * (e.gyro_density * root_rate);
            sample.accelerometer += e.accel_bias + an * (e.accel_density * root_rate);
        }
        sample
    }

    pub fn legs(&self, truth: &Truth) -> [LegMeasurement; LEGS] {
        let rt = truth.orientation.inverse();
        std::array::from_fn(|leg| {
            let r = rt * (truth.feet[leg] - truth.position);
            let rdot = rt * (truth.feet_velocity[leg] - truth.velocity) - truth.omega.cross(&r);
            LegMeasurement {
                position: r,
                velocity: rdot,
                trust: truth.trust[leg],
                ground_height: self.ground_known.then_some(0.0),
            }
        })
    }
}

pub fn initial_state(truth: &Truth) -> InitialState {
    InitialState {
        position: truth.position,
        orientation: UnitQuaternion::from_rotation_matrix(&truth.orientation),
        feet: truth.feet,
    }
}

/// An IMU rotated away from the base's axes and offset from its origin.
pub fn offset_mount() -> ImuMount {
    ImuMount {
        rotation: *Rotation3::from_euler_angles(PI, 0.1, -PI / 2.0).matrix(),
        position: Vector3::new(0.08, -0.03, 0.04),
    }
}

pub fn identity() -> Matrix3<f64> {
    Matrix3::identity()
}

/// Runs `estimator` on `motion` for `duration` seconds, calling `check` after each update.
pub fn run(
    estimator: &mut StateEstimator,
    motion: &Motion,
    sensors: &mut Sensors,
    duration: f64,
    mut check: impl FnMut(f64, &Truth, &Estimate),
) {
    let steps = (duration * sensors.rate).round() as usize;
    for k in 0..=steps {
        let t = k as f64 / sensors.rate;
        let truth = truth(motion, t);
        let imu = sensors.imu(&truth, t);
        let legs = sensors.legs(&truth);
        let estimate = estimator.update(&imu, &legs);
        check(t, &truth, estimate);
    }
}

/// An estimator with default parameters started at the motion's true initial state.
pub fn estimator_at_start(motion: &Motion, mount: ImuMount) -> StateEstimator {
    StateEstimator::new(
        EstimatorParams::default(),
        mount,
        GRAVITY,
        &initial_state(&truth(motion, 0.0)),
    )
    .unwrap()
}

/// Angle (rad) between the true and estimated gravity directions in base axes: the roll and
/// pitch error, whatever the yaw.
pub fn tilt_error(truth: &Truth, estimate: &Estimate) -> f64 {
    let true_up = truth.orientation.inverse() * Vector3::z();
    let estimated_up = estimate.orientation.inverse() * Vector3::z();
    true_up.angle(&estimated_up)
}

/// True gyro bias in base axes.
pub fn base_bias(mount: &ImuMount, errors: &ImuErrors) -> Vector3<f64> {
    mount.rotation * errors.gyro_bias
}
