//! What the identity tests (identities.rs, on the shipped models) and the property tests
//! (properties.rs, on generated trees) share: their tolerances, random states and the small
//! linear-algebra helpers they measure residuals with. The tolerances are explained in
//! identities.rs.

use nalgebra::{DMatrix, DVector};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use spatial::Model;

/// Agreement of two independent computations, relative to the terms summed.
pub const TIGHT: f64 = 1e-12;
/// Agreement of a central difference with its derivative, relative to the terms.
pub const FD: f64 = 1e-7;
/// The step of the central differences.
pub const H: f64 = 1e-5;

/// A random state: a configuration, and velocities, accelerations and torques in (-1, 1).
pub struct State {
    pub q: Vec<f64>,
    pub v: Vec<f64>,
    pub a: Vec<f64>,
    pub tau: Vec<f64>,
}

impl State {
    /// The state drawn from `seed`.
    pub fn random(model: &Model, seed: u64) -> Self {
        let mut rng = SmallRng::seed_from_u64(seed);
        let mut q = vec![0.0; model.nq()];
        spatial::random_configuration(model, &mut rng, &mut q).unwrap();
        let mut uniform =
            || (0..model.nv()).map(|_| rng.random_range(-1.0..1.0)).collect::<Vec<f64>>();
        let (v, a, tau) = (uniform(), uniform(), uniform());
        Self { q, v, a, tau }
    }
}

pub fn dv(x: &[f64]) -> DVector<f64> {
    DVector::from_column_slice(x)
}

/// max |x|.
pub fn amax(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}

/// The infinity norm of a matrix (max row sum).
pub fn norm_inf(m: &DMatrix<f64>) -> f64 {
    m.row_iter().map(|r| r.iter().map(|x| x.abs()).sum::<f64>()).fold(0.0, f64::max)
}

/// cond_2(M) of a symmetric positive definite matrix.
pub fn condition(m: &DMatrix<f64>) -> f64 {
    let eigen = m.clone().symmetric_eigenvalues();
    eigen.max() / eigen.min()
}

/// The scale of ABA's forward error when it inverts RNEA, `cond(M) (|a| + (|tau| + |nle|) /
/// ||M||)`: solving `M a = tau - nle` loses cond(M), and `tau - nle` carries the rounding of
/// its terms, which can be far larger than `M a` (a joint turning a 0.1 kg body at 1.7e-3
/// rad/s^2 against 0.11 N m of gravity cancels four digits).
pub fn forward_error_scale(m: &DMatrix<f64>, a: &[f64], tau: &[f64], nle: &[f64]) -> f64 {
    condition(m) * (amax(a) + (amax(tau) + amax(nle)) / norm_inf(m))
}

/// `q (+) (s v)`.
pub fn step(model: &Model, q: &[f64], v: &[f64], s: f64) -> Vec<f64> {
    let sv: Vec<f64> = v.iter().map(|x| x * s).collect();
    let mut out = vec![0.0; model.nq()];
    spatial::integrate(model, q, &sv, &mut out).unwrap();
    out
}

/// `v + s a` in the plain vector space of velocities.
pub fn axpy(v: &[f64], a: &[f64], s: f64) -> Vec<f64> {
    v.iter().zip(a).map(|(v, a)| v + s * a).collect()
}
