//! The estimator: the attitude filter and the Kalman filter run on each IMU sample.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

use crate::attitude::Attitude;
use crate::error::{Error, Result};
use crate::kalman::{Covariance, FootMeasurement, LinearKf};
use crate::params::EstimatorParams;
use crate::types::{Estimate, ImuMount, ImuSample, InitialState, LEGS, LegMeasurement, Rejection};

/// Everything an update changes except the rejection counters: copied before an update so
/// that a failed one can be undone.
#[derive(Clone, Copy, Debug)]
struct Core {
    attitude: Attitude,
    kf: LinearKf,
    /// The previous accepted sample's time; `None` until the first update.
    last_time: Option<f64>,
    /// The last finite IMU reading (IMU axes), held when a sample is not finite.
    held_accelerometer: Vector3<f64>,
    held_gyroscope: Vector3<f64>,
    /// The previous sample's gyro in base axes (bias included), for the angular acceleration.
    last_omega_raw: Vector3<f64>,
}

/// The kinematic-inertial state estimator: see the [crate documentation](crate) for what it
/// computes and how.
///
/// Build it once with [`new`](Self::new), call [`update`](Self::update) with every IMU sample
/// and the four legs' kinematics at that time. It allocates nothing after `new` and never
/// panics; bad input is rejected, counted and reported in the [`Estimate`].
#[derive(Clone, Debug)]
pub struct StateEstimator {
    params: EstimatorParams,
    mount: ImuMount,
    gravity: Vector3<f64>,
    /// Unit vector against gravity, world axes.
    up: Vector3<f64>,
    core: Core,
    estimate: Estimate,
}

impl StateEstimator {
    /// An estimator starting at `initial`, with zero velocity and zero gyro bias.
    ///
    /// `mount` places the IMU on the base; `gravity` is the world's gravity vector (m/s²),
    /// e.g. `(0, 0, -9.81)`.
    ///
    /// # Errors
    /// [`Error::BadParameter`] naming the first invalid field of `params`,
    /// [`Error::BadMount`], [`Error::BadGravity`] or [`Error::BadInitialState`].
    pub fn new(
        params: EstimatorParams,
        mount: ImuMount,
        gravity: Vector3<f64>,
        initial: &InitialState,
    ) -> Result<Self> {
        params.validate()?;
        check_mount(&mount)?;
        let g = gravity.norm();
        if !(g.is_finite() && g > 0.0) {
            return Err(Error::BadGravity);
        }
        check_initial(initial)?;
        let up = -gravity / g;
        let core = initial_core(initial, &mount, &gravity, &params);
        let estimate = at_rest(initial, &core);
        Ok(Self { params, mount, gravity, up, core, estimate })
    }

    /// Fuses one IMU sample and the legs' kinematics at its time, and returns the new
    /// estimate.
    ///
    /// The step is the time since the previous sample; the first call (after `new` or
    /// `reset`) only starts the clock and fuses the legs. Per update:
    /// 1. the gyro and accelerometer are brought to base axes and the accelerometer to the
    ///    base origin (lever arm: `f_o = R_m f - α × r_m - ω × (ω × r_m)`, `α` the finite
    ///    difference of the gyro);
    /// 2. the attitude filter advances (gyro integration, accelerometer correction of roll,
    ///    pitch and the bias);
    /// 3. the Kalman filter predicts with `a = R f_o + g`, each foot's random walk inflated by
    ///    its trust;
    /// 4. it fuses each leg's relative position, the base velocity it implies and, if given,
    ///    its ground height, each inflated by its trust.
    ///
    /// Bad input is handled as [`Rejection`] documents; the returned estimate is always
    /// finite.
    pub fn update(&mut self, imu: &ImuSample, legs: &[LegMeasurement; LEGS]) -> &Estimate {
        let time = imu.time;
        if !time.is_finite() || self.core.last_time.is_some_and(|last| time <= last) {
            self.reject(Rejection::BadTime);
            return &self.estimate;
        }
        let before = self.core;
        let imu_finite =
            imu.accelerometer.iter().chain(imu.gyroscope.iter()).all(|x| x.is_finite());
        if imu_finite {
            self.core.held_accelerometer = imu.accelerometer;
            self.core.held_gyroscope = imu.gyroscope;
        } else {
            self.reject(Rejection::NonFiniteImu);
        }
        let mut dt = self.core.last_time.map_or(0.0, |last| time - last);
        if dt > self.params.max_dt {
            self.reject(Rejection::TimeGap);
            dt = 0.0;
        }

        // 1. The IMU in base axes, at the base origin.
        let rotation = &self.mount.rotation;
        let omega_raw = rotation * self.core.held_gyroscope;
        let omega = omega_raw - self.core.attitude.bias;
        let alpha =
            if dt > 0.0 { (omega_raw - self.core.last_omega_raw) / dt } else { Vector3::zeros() };
        let r = &self.mount.position;
        let specific_force =
            rotation * self.core.held_accelerometer - alpha.cross(r) - omega.cross(&omega.cross(r));

        // 2. Attitude.
        let g = self.gravity.norm();
        let accelerometer = imu_finite.then_some(&specific_force);
        self.core.attitude.update(&omega_raw, accelerometer, &self.up, g, dt, &self.params);
        let base_to_world = self.core.attitude.orientation.to_rotation_matrix();
        let omega = omega_raw - self.core.attitude.bias;

        // 3-4. Position, velocity and feet.
        let mut feet = [FootMeasurement::REJECTED; LEGS];
        let mut inflation = [1.0 + self.params.swing_inflation; LEGS];
        for (leg, m) in legs.iter().enumerate() {
            match foot_measurement(m, base_to_world.matrix(), &omega, self.params.swing_inflation) {
                Ok(foot) => {
                    inflation[leg] = foot.inflation;
                    feet[leg] = foot;
                }
                Err(rejection) => self.reject(rejection(leg)),
            }
        }
        let acceleration = base_to_world * specific_force + self.gravity;
        self.core.kf.predict(&acceleration, dt, &inflation, &self.params);
        if !self.core.kf.correct(&feet, &self.params) {
            self.reject(Rejection::NotPositiveDefinite);
        }
        self.core.last_time = Some(time);
        self.core.last_omega_raw = omega_raw;

        let core = &self.core;
        let finite = core.kf.x.iter().chain(core.kf.p.iter()).all(|x| x.is_finite())
            && core.attitude.orientation.coords.iter().all(|x| x.is_finite())
            && core.attitude.bias.iter().all(|x| x.is_finite())
            && omega.iter().all(|x| x.is_finite());
        if !finite {
            self.core = before;
            self.reject(Rejection::NonFiniteState);
            return &self.estimate;
        }
        let x = &self.core.kf.x;
        let e = &mut self.estimate;
        e.time = time;
        e.position = x.fixed_rows::<3>(0).into();
        e.linear_velocity = x.fixed_rows::<3>(3).into();
        for (leg, f) in e.feet.iter_mut().enumerate() {
            *f = x.fixed_rows::<3>(6 + 3 * leg).into();
        }
        e.orientation = self.core.attitude.orientation;
        e.angular_velocity = omega;
        e.gyro_bias = self.core.attitude.bias;
        &self.estimate
    }

    /// The last estimate (the initial state's before the first update).
    pub fn estimate(&self) -> &Estimate {
        &self.estimate
    }

    /// Restarts from `initial` as [`new`](Self::new) did: zero velocity, zero gyro bias,
    /// the clock waiting for its first sample, and no rejections. A non-finite `initial` is
    /// refused: the estimator continues unchanged and reports
    /// [`Rejection::BadInitialState`].
    pub fn reset(&mut self, initial: &InitialState) {
        if check_initial(initial).is_err() {
            self.reject(Rejection::BadInitialState);
            return;
        }
        self.core = initial_core(initial, &self.mount, &self.gravity, &self.params);
        self.estimate = at_rest(initial, &self.core);
    }

    /// The Kalman filter's covariance, over `[p, v, p_1, p_2, p_3, p_4]` in world axes
    /// (m², m²/s², m²·s⁻¹ between them).
    pub fn covariance(&self) -> &Covariance {
        &self.core.kf.p
    }

    /// The parameters.
    pub fn params(&self) -> &EstimatorParams {
        &self.params
    }

    fn reject(&mut self, rejection: Rejection) {
        self.estimate.rejected = self.estimate.rejected.saturating_add(1);
        self.estimate.last_rejection = Some(rejection);
    }
}

/// One leg's measurement in world axes, or the rejection it earns (given its index).
fn foot_measurement(
    m: &LegMeasurement,
    base_to_world: &Matrix3<f64>,
    omega: &Vector3<f64>,
    swing_inflation: f64,
) -> std::result::Result<FootMeasurement, fn(usize) -> Rejection> {
    let finite = m.position.iter().chain(m.velocity.iter()).all(|x| x.is_finite())
        && m.trust.is_finite()
        && m.ground_height.is_none_or(f64::is_finite);
    if !finite {
        return Err(|leg| Rejection::NonFiniteLeg { leg });
    }
    if !(0.0..=1.0).contains(&m.trust) {
        return Err(|leg| Rejection::TrustOutOfRange { leg });
    }
    Ok(FootMeasurement {
        active: true,
        relative_position: base_to_world * m.position,
        base_velocity: -(base_to_world * (omega.cross(&m.position) + m.velocity)),
        ground_height: m.ground_height,
        inflation: 1.0 + (1.0 - m.trust) * swing_inflation,
    })
}

fn initial_core(
    initial: &InitialState,
    mount: &ImuMount,
    gravity: &Vector3<f64>,
    params: &EstimatorParams,
) -> Core {
    let orientation = UnitQuaternion::new_normalize(initial.orientation.into_inner());
    // At rest: the accelerometer reads -g, in IMU axes.
    let at_rest = mount.rotation.transpose() * orientation.inverse_transform_vector(&-gravity);
    Core {
        attitude: Attitude { orientation, bias: Vector3::zeros() },
        kf: LinearKf::new(&initial.position, &initial.feet, params),
        last_time: None,
        held_accelerometer: at_rest,
        held_gyroscope: Vector3::zeros(),
        last_omega_raw: Vector3::zeros(),
    }
}

fn check_mount(mount: &ImuMount) -> Result<()> {
    let r = &mount.rotation;
    let orthonormal = (r.transpose() * r - Matrix3::identity()).amax() < 1e-6;
    if !(r.iter().all(|x| x.is_finite()) && orthonormal && r.determinant() > 0.0) {
        return Err(Error::BadMount {
            field: "rotation",
            requirement: "a rotation matrix (orthonormal, determinant +1)",
        });
    }
    if !mount.position.iter().all(|x| x.is_finite()) {
        return Err(Error::BadMount { field: "position", requirement: "finite" });
    }
    Ok(())
}

fn check_initial(initial: &InitialState) -> Result<()> {
    if !initial.position.iter().all(|x| x.is_finite()) {
        return Err(Error::BadInitialState { field: "position" });
    }
    let q = initial.orientation.coords;
    if !(q.iter().all(|x| x.is_finite()) && q.norm() > 0.5) {
        return Err(Error::BadInitialState { field: "orientation" });
    }
    if !initial.feet.iter().flat_map(|f| f.iter()).all(|x| x.is_finite()) {
        return Err(Error::BadInitialState { field: "feet" });
    }
    Ok(())
}

/// The estimate of a robot at rest at `initial`, with the attitude `core` starts from.
fn at_rest(initial: &InitialState, core: &Core) -> Estimate {
    Estimate {
        time: 0.0,
        position: initial.position,
        orientation: core.attitude.orientation,
        linear_velocity: Vector3::zeros(),
        angular_velocity: Vector3::zeros(),
        feet: initial.feet,
        gyro_bias: Vector3::zeros(),
        rejected: 0,
        last_rejection: None,
    }
}
