//! The linear Kalman filter on base position, base velocity and the four feet, all in the
//! world frame.

use nalgebra::{Cholesky, SMatrix, SVector, Vector3};

use crate::params::EstimatorParams;
use crate::types::LEGS;

/// State size: base position (3), base velocity (3), feet (4 × 3).
pub(crate) const STATE: usize = 6 + 3 * LEGS;
/// Measurement rows: relative foot positions (12), base velocities (12), foot heights (4).
pub(crate) const ROWS: usize = 7 * LEGS;
const NONE: usize = usize::MAX;

/// The state's covariance.
pub(crate) type Covariance = SMatrix<f64, STATE, STATE>;

/// One foot's measurements, in world axes.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FootMeasurement {
    /// Whether to fuse them at all (false for a rejected leg).
    pub active: bool,
    /// `p_foot - p`, from kinematics: `R r`.
    pub relative_position: Vector3<f64>,
    /// The base velocity this foot implies if it is still: `-R (ω × r + ṙ)`.
    pub base_velocity: Vector3<f64>,
    /// The foot's world height, if the ground's is known.
    pub ground_height: Option<f64>,
    /// `1 + (1 - trust) * swing_inflation`: multiplies its noises and its random walk.
    pub inflation: f64,
}

impl FootMeasurement {
    /// A foot that is not fused and walks freely.
    pub const REJECTED: Self = Self {
        active: false,
        relative_position: Vector3::new(0.0, 0.0, 0.0),
        base_velocity: Vector3::new(0.0, 0.0, 0.0),
        ground_height: None,
        inflation: 1.0,
    };
}

/// The filter: `x = [p, v, p_1, p_2, p_3, p_4]` and its covariance.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LinearKf {
    pub x: SVector<f64, STATE>,
    pub p: Covariance,
}

/// Row `e_plus - e_minus` of `C` (`e_plus` if `minus` is `NONE`, zero if `plus` is) applied
/// to a vector given by its components.
#[inline(always)]
fn apply_row(plus: usize, minus: usize, v: impl Fn(usize) -> f64) -> f64 {
    match (plus, minus) {
        (NONE, _) => 0.0,
        (a, NONE) => v(a),
        (a, b) => v(a) - v(b),
    }
}

fn foot(leg: usize) -> usize {
    6 + 3 * leg
}

impl LinearKf {
    pub fn new(
        position: &Vector3<f64>,
        feet: &[Vector3<f64>; LEGS],
        params: &EstimatorParams,
    ) -> Self {
        let mut x = SVector::<f64, STATE>::zeros();
        let mut p = Covariance::zeros();
        x.fixed_rows_mut::<3>(0).copy_from(position);
        for (leg, f) in feet.iter().enumerate() {
            x.fixed_rows_mut::<3>(foot(leg)).copy_from(f);
        }
        for i in 0..3 {
            p[(i, i)] = params.initial_position_std.powi(2);
            p[(3 + i, 3 + i)] = params.initial_velocity_std.powi(2);
        }
        for i in 6..STATE {
            p[(i, i)] = params.initial_foot_std.powi(2);
        }
        Self { x, p }
    }

    /// Propagates over `dt` with the world acceleration `a`: `p += v dt + a dt²/2`,
    /// `v += a dt`, feet still; `P = A P Aᵀ + Q` with the acceleration noise integrated
    /// exactly (`σ² [dt³/3, dt²/2; dt²/2, dt]`) and each foot's random walk `σ_f² dt k`.
    pub fn predict(
        &mut self,
        a: &Vector3<f64>,
        dt: f64,
        inflation: &[f64; LEGS],
        params: &EstimatorParams,
    ) {
        if dt <= 0.0 {
            return;
        }
        let v: Vector3<f64> = self.x.fixed_rows::<3>(3).into();
        let dp = v * dt + a * (0.5 * dt * dt);
        let dv = a * dt;
        let mut position = self.x.fixed_rows_mut::<3>(0);
        position += dp;
        let mut velocity = self.x.fixed_rows_mut::<3>(3);
        velocity += dv;
        // A = I + dt E, E moving v into p: rows then columns.
        let p = &mut self.p;
        for i in 0..3 {
            for k in 0..STATE {
                p[(i, k)] += dt * p[(i + 3, k)];
            }
        }
        for i in 0..3 {
            for k in 0..STATE {
                p[(k, i)] += dt * p[(k, i + 3)];
            }
        }
        let q = params.accelerometer_noise.powi(2);
        let qf = params.foot_drift.powi(2) * dt;
        for i in 0..3 {
            p[(i, i)] += q * dt * dt * dt / 3.0;
            p[(i, i + 3)] += q * dt * dt / 2.0;
            p[(i + 3, i)] += q * dt * dt / 2.0;
            p[(i + 3, i + 3)] += q * dt;
            for (leg, k) in inflation.iter().enumerate() {
                let j = foot(leg) + i;
                p[(j, j)] += qf * k;
            }
        }
    }

    /// Fuses the feet's measurements. Each row of `C` is `e_plus - e_minus` (or `e_plus`), so
    /// `C P` and `C P Cᵀ` are row and column differences; `S = C P Cᵀ + R` is factored by
    /// Cholesky, `W = S⁻¹ C P`, then `x += Wᵀ (y - C x)` and `P -= (C P)ᵀ W`, symmetrized.
    /// Rows that are not fused have a zero `C` row, zero innovation and unit variance, which
    /// leaves them without effect. Returns `false`, changing nothing, if `S` is not positive
    /// definite.
    pub fn correct(&mut self, feet: &[FootMeasurement; LEGS], params: &EstimatorParams) -> bool {
        let mut plus = [NONE; ROWS];
        let mut minus = [NONE; ROWS];
        let mut y = [0.0; ROWS];
        let mut r = [1.0; ROWS];
        let (sp, sv, sh) = (
            params.leg_position_noise.powi(2),
            params.leg_velocity_noise.powi(2),
            params.ground_height_noise.powi(2),
        );
        for (leg, m) in feet.iter().enumerate() {
            if !m.active {
                continue;
            }
            for c in 0..3 {
                let j = 3 * leg + c;
                (plus[j], minus[j], y[j], r[j]) =
                    (foot(leg) + c, c, m.relative_position[c], sp * m.inflation);
                let j = 3 * LEGS + 3 * leg + c;
                (plus[j], y[j], r[j]) = (3 + c, m.base_velocity[c], sv * m.inflation);
            }
            if let Some(h) = m.ground_height {
                let j = 6 * LEGS + leg;
                (plus[j], y[j], r[j]) = (foot(leg) + 2, h, sh * m.inflation);
            }
        }
        let mut cp = SMatrix::<f64, ROWS, STATE>::zeros();
        let mut innovation = SVector::<f64, ROWS>::zeros();
        for j in 0..ROWS {
            if plus[j] == NONE {
                continue;
            }
            for k in 0..STATE {
                cp[(j, k)] = apply_row(plus[j], minus[j], |i| self.p[(i, k)]);
            }
            innovation[j] = y[j] - apply_row(plus[j], minus[j], |i| self.x[i]);
        }
        let mut s = SMatrix::<f64, ROWS, ROWS>::zeros();
        for l in 0..ROWS {
            for j in 0..ROWS {
                s[(j, l)] = apply_row(plus[l], minus[l], |i| cp[(j, i)]);
            }
            s[(l, l)] += r[l];
        }
        let Some(cholesky) = Cholesky::new(s) else {
            return false;
        };
        let mut w = cp;
        cholesky.solve_mut(&mut w);
        self.x += w.tr_mul(&innovation);
        self.p -= cp.tr_mul(&w);
        let transpose = self.p.transpose();
        self.p = (self.p + transpose) * 0.5;
        true
    }
}
