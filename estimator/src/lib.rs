//! # estimator
//!
//! A kinematic-inertial state estimator for legged robots: from an IMU and the legs'
//! kinematics it estimates the base's pose and twist and the feet's positions, as the
//! `LinearKFPositionVelocityEstimator` of MIT's Cheetah-Software does and after Bloesch et
//! al., "State Estimation for Legged Robots: Consistent Fusion of Leg Kinematics and IMU"
//! (RSS 2012). It depends on no other crate of its workspace: a controller, a simulator or a
//! robot's driver feeds it.
//!
//! [`StateEstimator::update`] takes one [`ImuSample`] and the four legs'
//! [`LegMeasurement`]s and returns an [`Estimate`]. Two filters run in cascade:
//!
//! 1. **Attitude: an explicit complementary filter on SO(3)** (Mahony, Hamel and Pflimlin,
//!    "Nonlinear Complementary Filters on the Special Orthogonal Group", IEEE TAC 2008). The
//!    bias-corrected gyro is integrated; roll and pitch are corrected toward the gravity
//!    direction the accelerometer measures with a proportional gain
//!    ([`attitude_kp`](EstimatorParams::attitude_kp)) and an integral gain
//!    ([`attitude_ki`](EstimatorParams::attitude_ki)) that estimates the gyro bias. The
//!    correction is weighted down linearly as `|f|` departs from `|g|` (dynamic motion), to
//!    zero at [`accel_weight_band`](EstimatorParams::accel_weight_band). **Yaw is the gyro's
//!    integral only**: gravity says nothing about it and there is no magnetometer, so yaw
//!    drifts with the yaw-rate bias, which is itself unobservable while the base is level.
//! 2. **Position, velocity and feet: a linear Kalman filter** on
//!    `x = [p, v, p_1, p_2, p_3, p_4]` (18 states, all in the world frame). Its input is the
//!    world acceleration `a = R f + g`, `f` the specific force at the base origin and `R` the
//!    attitude of step 1; its process noise is the acceleration's
//!    ([`accelerometer_noise`](EstimatorParams::accelerometer_noise), integrated exactly over
//!    the step) and each foot's random walk ([`foot_drift`](EstimatorParams::foot_drift)),
//!    multiplied by `1 + (1 - trust) * swing_inflation` so that a swinging foot moves freely.
//!    Each leg then gives up to seven measurements:
//!    - `p_i - p = R r_i`, the foot relative to the base (`r_i` from kinematics);
//!    - `v = -R (ω × r_i + ṙ_i)`, the base velocity if the foot is still;
//!    - `p_i,z = h_i`, when the ground height under the foot is known;
//!
//!    each with its noise variance multiplied by the same `1 + (1 - trust) * swing_inflation`:
//!    a foot in swing (trust 0) constrains almost nothing, a foot in firm stance (trust 1)
//!    fully. Horizontal position is unobservable (it drifts slowly, as the feet slip and
//!    touch down); height is anchored only by known ground heights.
//!
//! The IMU may sit anywhere on the base ([`ImuMount`]): its gyro is rotated into base axes
//! (`ω = R_m ω_imu`) and its specific force is brought to the base origin,
//! `f_o = R_m f_imu - α × r_m - ω × (ω × r_m)`, with the angular acceleration `α` the
//! finite difference of successive gyro samples. (That difference is noisy, but its sum
//! over time telescopes, so its noise does not accumulate in the velocity.)
//!
//! Everything is fixed-size (nalgebra static matrices; the measurement has 28 rows, those not
//! used having no effect), the innovation covariance is factored by Cholesky, and an update
//! allocates nothing.
//!
//! ## Bad input
//!
//! An update never panics and the estimate is always finite. A non-finite IMU reading, a bad
//! or non-increasing sample time, a non-finite leg measurement or a trust outside `[0, 1]`
//! is skipped as [`Rejection`] documents for each (the IMU held at its last good reading,
//! the leg treated as swinging, or the whole sample ignored), counted in
//! [`Estimate::rejected`] and named in [`Estimate::last_rejection`]. Invalid parameters, mount,
//! gravity or initial state are refused by [`StateEstimator::new`] with an [`Error`] naming
//! the field.
//!
//! ## Conventions
//!
//! SI units; the orientation is base to world; the linear velocity is the base origin's in
//! world axes and the angular velocity is in base axes; the accelerometer measures specific
//! force `a - g` (`+9.81` up at rest). Legs are indexed 0 to 3 in whatever order the caller
//! uses (the estimator treats them alike).
//!
//! [`nalgebra`] is re-exported: its types appear in this API.

#![warn(missing_docs)]

mod attitude;
mod error;
mod estimator;
mod kalman;
mod params;
mod types;

pub use error::{Error, Result};
pub use estimator::StateEstimator;
/// nalgebra, the version whose vectors, matrices and quaternions this API takes and returns.
pub use nalgebra;
pub use params::EstimatorParams;
pub use types::{Estimate, ImuMount, ImuSample, InitialState, LEGS, LegMeasurement, Rejection};

/// The examples of `README.md`, run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
