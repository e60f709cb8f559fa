//! The estimator's inputs and outputs.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

/// The number of legs.
pub const LEGS: usize = 4;

/// One IMU reading.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImuSample {
    /// When it was taken (s). Must increase from one sample to the next: the interval between
    /// two samples is the integration step.
    pub time: f64,
    /// Specific force `a - g` at the IMU, in IMU axes (m/s²): at rest and level it reads
    /// `(0, 0, +9.81)`.
    pub accelerometer: Vector3<f64>,
    /// Angular velocity, in IMU axes (rad/s), bias included.
    pub gyroscope: Vector3<f64>,
}

/// Where the IMU sits on the base.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImuMount {
    /// Rotation from IMU axes to base axes: a vector `u` in IMU axes is `rotation * u` in
    /// base axes.
    pub rotation: Matrix3<f64>,
    /// The IMU's origin (its accelerometer's point) in the base frame (m).
    pub position: Vector3<f64>,
}

impl Default for ImuMount {
    /// An IMU at the base origin with the base's axes.
    fn default() -> Self {
        Self { rotation: Matrix3::identity(), position: Vector3::zeros() }
    }
}

/// One leg's kinematics at the time of an IMU sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegMeasurement {
    /// The foot point relative to the base origin, in base axes (m): forward kinematics.
    pub position: Vector3<f64>,
    /// The foot point's velocity relative to the base, in base axes (m/s): `J q̇`.
    pub velocity: Vector3<f64>,
    /// How sure it is that the foot is in stance and still, in `[0, 1]`: 0 in swing (the
    /// foot constrains nothing), 1 in firm stance, and between them the foot's noise is
    /// raised by `1 + (1 - trust) * swing_inflation`.
    pub trust: f64,
    /// The world height of the ground under the foot (m) if known, which anchors the
    /// estimate's height; `None` otherwise (height then drifts like horizontal position).
    pub ground_height: Option<f64>,
}

impl LegMeasurement {
    /// A swinging leg that tells nothing: zero position and velocity, trust 0, no ground.
    pub const SWING: Self = Self {
        position: Vector3::new(0.0, 0.0, 0.0),
        velocity: Vector3::new(0.0, 0.0, 0.0),
        trust: 0.0,
        ground_height: None,
    };
}

/// Where the estimator starts: the base pose and the feet; the base velocity starts at zero
/// and the gyro bias at zero.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InitialState {
    /// The base origin in the world (m).
    pub position: Vector3<f64>,
    /// The base orientation, base to world.
    pub orientation: UnitQuaternion<f64>,
    /// The feet in the world (m).
    pub feet: [Vector3<f64>; LEGS],
}

/// The estimator's output.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    /// The time of the last IMU sample accepted (s); the initial state's is 0 until the first
    /// update.
    pub time: f64,
    /// The base origin in the world (m).
    pub position: Vector3<f64>,
    /// The base orientation, base to world.
    pub orientation: UnitQuaternion<f64>,
    /// The velocity of the base origin, in world axes (m/s).
    pub linear_velocity: Vector3<f64>,
    /// The base's angular velocity, in base axes (rad/s), with the estimated bias removed.
    pub angular_velocity: Vector3<f64>,
    /// The feet in the world (m).
    pub feet: [Vector3<f64>; LEGS],
    /// The estimated gyro bias, in base axes (rad/s). Only its components across gravity are
    /// observable (a level robot's yaw-rate bias is not).
    pub gyro_bias: Vector3<f64>,
    /// How many samples (IMU samples, legs, or whole updates) were rejected since the
    /// estimator was built or reset.
    pub rejected: u32,
    /// The last rejection, if any.
    pub last_rejection: Option<Rejection>,
}

/// Why an input was rejected, and what the estimator did instead. Every rejection is counted
/// in [`Estimate::rejected`] and the estimate stays finite.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rejection {
    /// The IMU's accelerometer or gyroscope had a NaN or infinite component. The update still
    /// runs with the last accepted IMU reading held (zero-order hold; at rest before any was
    /// accepted) and no accelerometer correction of the attitude.
    NonFiniteImu,
    /// The IMU sample's time was NaN or infinite, or not later than the previous sample's.
    /// The whole update is skipped (legs included): the estimate holds.
    BadTime,
    /// The interval since the previous sample exceeded `max_dt`. The clock restarts at this
    /// sample: nothing is predicted over the gap, the legs are fused.
    TimeGap,
    /// This leg's position, velocity, trust or ground height had a NaN or infinite
    /// component. The leg is treated as swinging and none of its measurements is fused.
    NonFiniteLeg {
        /// The leg's index.
        leg: usize,
    },
    /// This leg's trust was outside `[0, 1]`. The leg is treated as swinging and none of its
    /// measurements is fused.
    TrustOutOfRange {
        /// The leg's index.
        leg: usize,
    },
    /// The innovation covariance was not positive definite (Cholesky failed): the measurement
    /// update is skipped, the prediction kept.
    NotPositiveDefinite,
    /// The update would have produced a non-finite state (from finite but absurd inputs):
    /// the estimate holds as it was before the update.
    NonFiniteState,
    /// [`StateEstimator::reset`](crate::StateEstimator::reset) was given a non-finite initial
    /// state: the reset is refused, the estimator continues.
    BadInitialState,
}
