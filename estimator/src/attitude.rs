//! The attitude filter: Mahony et al.'s explicit complementary filter on SO(3), with one
//! reference direction (gravity) and gyro-bias estimation.

use nalgebra::{UnitQuaternion, Vector3};

use crate::params::EstimatorParams;

/// The attitude and the gyro bias.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Attitude {
    /// Base to world.
    pub orientation: UnitQuaternion<f64>,
    /// Gyro bias in base axes (rad/s).
    pub bias: Vector3<f64>,
}

impl Attitude {
    /// Advances the attitude by `dt` (s).
    ///
    /// `omega_raw` is the gyro in base axes, bias included. `specific_force` is the specific
    /// force at the base origin in base axes, or `None` when it is not to be trusted; `up` is
    /// the world's unit up vector (against gravity) and `g` gravity's magnitude.
    ///
    /// With `v` the measured up direction in base axes (`f / |f|`) and `v̂ = R̂ᵀ up` the
    /// estimated one, the correction is `ω_mes = w (v × v̂)` (Mahony et al. 2008, eq. 32
    /// with one direction), `w` the accelerometer's weight. Then `b̂ ← b̂ - k_I ω_mes dt`
    /// (clamped) and `R̂ ← R̂ exp((ω_y - b̂ + k_P ω_mes) dt)`. `ω_mes` is orthogonal to
    /// `v̂`: yaw (the rotation about gravity) gets no correction.
    pub fn update(
        &mut self,
        omega_raw: &Vector3<f64>,
        specific_force: Option<&Vector3<f64>>,
        up: &Vector3<f64>,
        g: f64,
        dt: f64,
        params: &EstimatorParams,
    ) {
        let mut correction = Vector3::zeros();
        if let Some(f) = specific_force {
            let norm = f.norm();
            let weight = (1.0 - (norm / g - 1.0).abs() / params.accel_weight_band).clamp(0.0, 1.0);
            if weight > 0.0 && norm > 0.0 {
                let measured = f / norm;
                let estimated = self.orientation.inverse_transform_vector(up);
                correction = measured.cross(&estimated) * weight;
            }
        }
        let max = params.max_gyro_bias;
        self.bias =
            (self.bias - correction * (params.attitude_ki * dt)).map(|b| b.clamp(-max, max));
        let omega = omega_raw - self.bias + correction * params.attitude_kp;
        self.orientation *= UnitQuaternion::from_scaled_axis(omega * dt);
        self.orientation.renormalize_fast();
    }
}
