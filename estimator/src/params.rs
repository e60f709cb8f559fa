//! The estimator's parameters.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// The estimator's tuning: attitude filter gains, process and measurement noise, and the
/// inflation that frees a swinging foot. All noise figures are **standard deviations** (or
/// densities of them), never variances. [`Default`] gives values that suit a quadruped of a
/// few tens of kilograms with a MEMS IMU at about 1 kHz and leg kinematics good to a few
/// millimetres.
///
/// Serialized with serde field by field under these names; missing fields take their default
/// value and unknown fields are refused.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EstimatorParams {
    /// Proportional gain of the attitude correction toward the accelerometer's gravity
    /// direction (1/s): roughly the inverse time constant with which roll and pitch follow
    /// the accelerometer. Default 1.0.
    pub attitude_kp: f64,
    /// Integral gain of the attitude correction, which estimates the gyro bias (1/s²).
    /// Default 0.5 (with `attitude_kp` 1, at rest: error dynamics `s² + s + 0.5`, damping
    /// 0.71, settling with a time constant of 2 s).
    pub attitude_ki: f64,
    /// How far `|f| / |g|` (the accelerometer's magnitude over gravity's) may depart from 1
    /// before the accelerometer is ignored (dimensionless): its weight falls linearly from 1
    /// at no departure to 0 at this one. Default 1.0: ignored in free fall and beyond 2 g.
    /// A trot's vertical bob alone reaches ±0.5 g while leaving the accelerometer's direction
    /// right (only horizontal acceleration tilts it), so a narrow band (0.1-0.2, usual for
    /// drones) would starve the filter during a gait.
    pub accel_weight_band: f64,
    /// Largest magnitude of each component of the gyro-bias estimate (rad/s); the integral
    /// is clamped to it. Default 0.1 (about 5.7 °/s).
    pub max_gyro_bias: f64,
    /// Density of the white noise on the acceleration that drives the Kalman filter
    /// (m/s²/√Hz): the accelerometer's own noise plus what attitude errors and vibration add
    /// to `R f + g`. Default 0.1 (a MEMS IMU's own is about 0.002).
    pub accelerometer_noise: f64,
    /// Density of the random walk of a foot in firm stance (trust 1), its slip (m/√s).
    /// Default 0.01.
    pub foot_drift: f64,
    /// Standard deviation of a foot position from leg kinematics, per component (m).
    /// Default 0.005.
    pub leg_position_noise: f64,
    /// Standard deviation of a foot's velocity relative to the base from leg kinematics
    /// (`J q̇` and the gyro), per component (m/s). Default 0.1.
    pub leg_velocity_noise: f64,
    /// Standard deviation of a known ground height under a foot (m). Default 0.01.
    pub ground_height_noise: f64,
    /// How much a foot's random walk and its measurements' variances grow as its trust falls:
    /// they are multiplied by `1 + (1 - trust) * swing_inflation` (dimensionless). Default
    /// 1000: a swinging foot's measurements weigh a thousandth of a stance foot's.
    pub swing_inflation: f64,
    /// Standard deviation of the initial base position, per component (m). Default 0.01.
    pub initial_position_std: f64,
    /// Standard deviation of the initial base velocity (which starts at zero), per component
    /// (m/s). Default 0.5.
    pub initial_velocity_std: f64,
    /// Standard deviation of the initial foot positions, per component (m). Default 0.01.
    pub initial_foot_std: f64,
    /// Longest IMU sample interval integrated (s); after a longer gap the clock restarts at
    /// the new sample without predicting over the gap (reported as
    /// [`Rejection::TimeGap`](crate::Rejection::TimeGap)). Default 0.05.
    pub max_dt: f64,
}

impl Default for EstimatorParams {
    fn default() -> Self {
        Self {
            attitude_kp: 1.0,
            attitude_ki: 0.5,
            accel_weight_band: 1.0,
            max_gyro_bias: 0.1,
            accelerometer_noise: 0.1,
            foot_drift: 0.01,
            leg_position_noise: 0.005,
            leg_velocity_noise: 0.1,
            ground_height_noise: 0.01,
            swing_inflation: 1000.0,
            initial_position_std: 0.01,
            initial_velocity_std: 0.5,
            initial_foot_std: 0.01,
            max_dt: 0.05,
        }
    }
}

impl EstimatorParams {
    /// Checks every field, in declaration order; the first invalid one is named in
    /// [`Error::BadParameter`]. Gains and process noises must be finite and non-negative;
    /// measurement noises, initial deviations, `accel_weight_band` and `max_dt` finite and
    /// positive (so that every covariance stays positive definite).
    pub fn validate(&self) -> Result<()> {
        non_negative("attitude_kp", self.attitude_kp)?;
        non_negative("attitude_ki", self.attitude_ki)?;
        positive("accel_weight_band", self.accel_weight_band)?;
        non_negative("max_gyro_bias", self.max_gyro_bias)?;
        non_negative("accelerometer_noise", self.accelerometer_noise)?;
        non_negative("foot_drift", self.foot_drift)?;
        positive("leg_position_noise", self.leg_position_noise)?;
        positive("leg_velocity_noise", self.leg_velocity_noise)?;
        positive("ground_height_noise", self.ground_height_noise)?;
        non_negative("swing_inflation", self.swing_inflation)?;
        positive("initial_position_std", self.initial_position_std)?;
        positive("initial_velocity_std", self.initial_velocity_std)?;
        positive("initial_foot_std", self.initial_foot_std)?;
        positive("max_dt", self.max_dt)
    }
}

fn positive(field: &'static str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(Error::BadParameter { field, value, requirement: "positive and finite" })
    }
}

fn non_negative(field: &'static str, value: f64) -> Result<()> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(Error::BadParameter { field, value, requirement: "non-negative and finite" })
    }
}
