//! Jacobians of [`integrate`](super::integrate) and [`difference`](super::difference) on the
//! configuration manifold, in its tangent spaces: Pinocchio's `dIntegrate` and `dDifference`.
//!
//! Both are block diagonal, a block per joint: a free-flyer's 6x6 block comes from the right
//! Jacobians of SE(3) ([`jexp6`], [`jlog6`]) and adjoints, a one-dimensional joint's is `1` (or
//! `-1` for the start of a difference).

use nalgebra::DMatrix;

use super::input::{check_length, check_q, check_vector};
use crate::algebra::{Matrix6, Motion, Vector6, exp6, jexp6, jlog6};
use crate::model::JointKind;
use crate::{Model, Result};

/// Which argument a derivative is taken with respect to: Pinocchio's `ARG0` and `ARG1`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ArgumentPosition {
    /// The first argument: `q` of [`d_integrate`], `q0` of [`d_difference`] (`ARG0`).
    First,
    /// The second argument: `v` of [`d_integrate`], `q1` of [`d_difference`] (`ARG1`).
    Second,
}

/// Writes into `out` (nv x nv) the Jacobian of `integrate(q, v)` with respect to `q` (`First`,
/// a variation of `q` taken in its tangent space) or to `v` (`Second`), expressed in the tangent
/// space at `integrate(q, v)`: Pinocchio's `dIntegrate(model, q, v, ARG0 / ARG1)`.
///
/// A free-flyer's block is `Ad(exp6(v)^-1)` for `q` and `jexp6(v)` for `v`; the other joints'
/// is `1`. The rest of `out` is zeroed. Allocates nothing.
///
/// ```
/// use spatial::{ArgumentPosition, nalgebra::DMatrix};
///
/// let model = spatial::urdf::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/hopper.urdf"), spatial::urdf::Root::FreeFlyer)?;
/// let mut q = vec![0.0; model.nq()];
/// spatial::neutral(&model, &mut q)?;
/// let v: Vec<f64> = (0..model.nv()).map(|k| 0.1 * k as f64).collect();
/// let mut d_v = DMatrix::zeros(model.nv(), model.nv());
/// spatial::d_integrate(&model, &q, &v, ArgumentPosition::Second, &mut d_v)?;
/// // The difference back to the start undoes the integration: their Jacobians are inverse.
/// let mut q1 = vec![0.0; model.nq()];
/// spatial::integrate(&model, &q, &v, &mut q1)?;
/// let mut d_q1 = DMatrix::zeros(model.nv(), model.nv());
/// spatial::d_difference(&model, &q, &q1, ArgumentPosition::Second, &mut d_q1)?;
/// let identity = DMatrix::<f64>::identity(model.nv(), model.nv());
/// assert!((d_q1 * d_v - identity).amax() < 1e-12);
/// # Ok::<(), spatial::Error>(())
/// ```
pub fn d_integrate(
    model: &Model,
    q: &[f64],
    v: &[f64],
    wrt: ArgumentPosition,
    out: &mut DMatrix<f64>,
) -> Result<()> {
    check_q(model, q)?;
    check_vector("v", model.nv(), v)?;
    check_square("d_integrate out (rows)", "d_integrate out (columns)", model.nv(), out)?;
    out.fill(0.0);
    for joint in model.joints() {
        let iv = joint.idx_v;
        match joint.kind {
            JointKind::FreeFlyer => {
                let step = Motion::from_vector(&Vector6::from_column_slice(&v[iv..iv + 6]));
                let block = match wrt {
                    ArgumentPosition::First => exp6(&step).inverse().action_matrix(),
                    ArgumentPosition::Second => jexp6(&step),
                };
                out.fixed_view_mut::<6, 6>(iv, iv).copy_from(&block);
            }
            _ => out[(iv, iv)] = 1.0,
        }
    }
    Ok(())
}

/// Writes into `out` (nv x nv) the Jacobian of `difference(q0, q1)` with respect to `q0`
/// (`First`) or to `q1` (`Second`), each varied in its tangent space: Pinocchio's
/// `dDifference(model, q0, q1, ARG0 / ARG1)`.
///
/// With `x = x0^-1 x1` the relative placement of a free-flyer, its block is
/// `-jlog6(x) Ad(x^-1)` for `q0` and `jlog6(x)` for `q1`; the other joints' is `-1` for `q0`
/// and `1` for `q1`. The rest of `out` is zeroed. Allocates nothing.
pub fn d_difference(
    model: &Model,
    q0: &[f64],
    q1: &[f64],
    wrt: ArgumentPosition,
    out: &mut DMatrix<f64>,
) -> Result<()> {
    check_q(model, q0)?;
    check_q(model, q1)?;
    check_square("d_difference out (rows)", "d_difference out (columns)", model.nv(), out)?;
    out.fill(0.0);
    for joint in model.joints() {
        let iv = joint.idx_v;
        match joint.kind {
            JointKind::FreeFlyer => {
                let iq = joint.idx_q..joint.idx_q + 7;
                let relative =
                    joint.kind.transform(&q0[iq.clone()]).inverse() * joint.kind.transform(&q1[iq]);
                let jlog = jlog6(&relative);
                let block: Matrix6 = match wrt {
                    ArgumentPosition::First => -(jlog * relative.inverse().action_matrix()),
                    ArgumentPosition::Second => jlog,
                };
                out.fixed_view_mut::<6, 6>(iv, iv).copy_from(&block);
            }
            _ => {
                out[(iv, iv)] = match wrt {
                    ArgumentPosition::First => -1.0,
                    ArgumentPosition::Second => 1.0,
                }
            }
        }
    }
    Ok(())
}

/// An output Jacobian must be n x n.
fn check_square(
    rows: &'static str,
    columns: &'static str,
    n: usize,
    out: &DMatrix<f64>,
) -> Result<()> {
    check_length(rows, n, out.nrows())?;
    check_length(columns, n, out.ncols())
}

#[cfg(test)]
mod tests {
    use rand::rngs::SmallRng;
    use rand::{Rng, SeedableRng};

    use super::*;
    use crate::urdf::{self, Root};
    use crate::{Error, difference, integrate, random_configuration};

    /// Central differences on the manifold with this step: truncation `STEP^2 |f'''| / 6` and
    /// rounding `eps |f| / STEP`, both below 1e-9 for these O(1) maps; the tolerance
    /// `FD_TOLERANCE (1 + |J|)` leaves a hundredfold margin.
    const STEP: f64 = 1e-6;
    const FD_TOLERANCE: f64 = 1e-7;
    const STATES: usize = 30;

    /// The zoo tree on a free-flyer: revolute, continuous and prismatic joints.
    fn zoo() -> Model {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../oracle-tests/urdf/zoo.urdf");
        let model = urdf::from_path(path, Root::FreeFlyer).unwrap();
        let has = |kind: fn(&JointKind) -> bool| model.joints().iter().any(|j| kind(&j.kind));
        assert!(has(|k| matches!(k, JointKind::FreeFlyer)));
        assert!(has(|k| matches!(k, JointKind::RevoluteUnbounded { .. })));
        assert!(has(|k| matches!(k, JointKind::Revolute { .. })));
        assert!(has(|k| matches!(k, JointKind::Prismatic { .. })));
        model
    }

    /// A random configuration, and a velocity with entries in `[-1.5, 1.5]` (free-flyer
    /// rotations up to 2.6 rad).
    fn random_state(model: &Model, rng: &mut SmallRng) -> (Vec<f64>, Vec<f64>) {
        let mut q = vec![0.0; model.nq()];
        random_configuration(model, rng, &mut q).unwrap();
        let v = (0..model.nv()).map(|_| rng.random_range(-1.5..=1.5)).collect();
        (q, v)
    }

    fn integrated(model: &Model, q: &[f64], v: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; model.nq()];
        integrate(model, q, v, &mut out).unwrap();
        out
    }

    fn differenced(model: &Model, q0: &[f64], q1: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; model.nv()];
        difference(model, q0, q1, &mut out).unwrap();
        out
    }

    /// The nv x nv Jacobian at zero of `f`, from tangent vectors to tangent vectors, by
    /// central differences.
    fn central(nv: usize, f: impl Fn(&[f64]) -> Vec<f64>) -> DMatrix<f64> {
        let mut jacobian = DMatrix::zeros(nv, nv);
        let mut step = vec![0.0; nv];
        for k in 0..nv {
            step[k] = STEP;
            let plus = f(&step);
            step[k] = -STEP;
            let minus = f(&step);
            step[k] = 0.0;
            for i in 0..nv {
                jacobian[(i, k)] = (plus[i] - minus[i]) / (2.0 * STEP);
            }
        }
        jacobian
    }

    fn assert_close(what: &str, analytic: &DMatrix<f64>, fd: &DMatrix<f64>) {
        let error = (analytic - fd).amax();
        assert!(error < FD_TOLERANCE * (1.0 + analytic.amax()), "{what}: error {error}");
    }

    #[test]
    fn d_integrate_matches_finite_differences_on_the_manifold() {
        let model = zoo();
        let nv = model.nv();
        let mut rng = SmallRng::seed_from_u64(11);
        let mut analytic = DMatrix::from_element(nv, nv, f64::NAN);
        for _ in 0..STATES {
            let (q, v) = random_state(&model, &mut rng);
            let end = integrated(&model, &q, &v);
            // Perturb q along its tangent, then integrate; read the change at the end point.
            let fd = central(nv, |dq| {
                differenced(&model, &end, &integrated(&model, &integrated(&model, &q, dq), &v))
            });
            d_integrate(&model, &q, &v, ArgumentPosition::First, &mut analytic).unwrap();
            assert_close("d_integrate wrt q", &analytic, &fd);
            let fd = central(nv, |dv| {
                let moved: Vec<f64> = v.iter().zip(dv).map(|(a, b)| a + b).collect();
                differenced(&model, &end, &integrated(&model, &q, &moved))
            });
            d_integrate(&model, &q, &v, ArgumentPosition::Second, &mut analytic).unwrap();
            assert_close("d_integrate wrt v", &analytic, &fd);
        }
    }

    #[test]
    fn d_difference_matches_finite_differences_on_the_manifold() {
        let model = zoo();
        let nv = model.nv();
        let mut rng = SmallRng::seed_from_u64(12);
        let mut analytic = DMatrix::from_element(nv, nv, f64::NAN);
        for _ in 0..STATES {
            let (q0, _) = random_state(&model, &mut rng);
            let (q1, _) = random_state(&model, &mut rng);
            let fd = central(nv, |dq| differenced(&model, &integrated(&model, &q0, dq), &q1));
            d_difference(&model, &q0, &q1, ArgumentPosition::First, &mut analytic).unwrap();
            assert_close("d_difference wrt q0", &analytic, &fd);
            let fd = central(nv, |dq| differenced(&model, &q0, &integrated(&model, &q1, dq)));
            d_difference(&model, &q0, &q1, ArgumentPosition::Second, &mut analytic).unwrap();
            assert_close("d_difference wrt q1", &analytic, &fd);
        }
    }

    #[test]
    fn the_derivatives_of_integrate_and_difference_are_inverse() {
        let model = zoo();
        let nv = model.nv();
        let mut rng = SmallRng::seed_from_u64(13);
        let (mut d_int, mut d_diff) = (DMatrix::zeros(nv, nv), DMatrix::zeros(nv, nv));
        let identity = DMatrix::<f64>::identity(nv, nv);
        for _ in 0..STATES {
            let (q, v) = random_state(&model, &mut rng);
            let end = integrated(&model, &q, &v);
            // difference(q, integrate(q, v)) = v: the chain rule in v and in q.
            d_integrate(&model, &q, &v, ArgumentPosition::Second, &mut d_int).unwrap();
            d_difference(&model, &q, &end, ArgumentPosition::Second, &mut d_diff).unwrap();
            assert!((&d_diff * &d_int - &identity).amax() < 1e-12);
            let mut d_start = DMatrix::zeros(nv, nv);
            d_integrate(&model, &q, &v, ArgumentPosition::First, &mut d_int).unwrap();
            d_difference(&model, &q, &end, ArgumentPosition::First, &mut d_start).unwrap();
            assert!((&d_start + &d_diff * &d_int).amax() < 1e-12);
        }
    }

    #[test]
    fn the_other_entries_are_zeroed() {
        let model = zoo();
        let nv = model.nv();
        let (q, v) = random_state(&model, &mut SmallRng::seed_from_u64(14));
        let mut out = DMatrix::from_element(nv, nv, f64::NAN);
        d_difference(&model, &q, &q, ArgumentPosition::First, &mut out).unwrap();
        assert!((out + DMatrix::<f64>::identity(nv, nv)).amax() < 1e-15);
        let mut out = DMatrix::from_element(nv, nv, 7.0);
        d_integrate(&model, &q, &v, ArgumentPosition::First, &mut out).unwrap();
        let free_flyer_block = 6;
        assert!(out.iter().all(|x| x.is_finite()));
        for i in 0..nv {
            for k in 0..nv {
                if (i >= free_flyer_block || k >= free_flyer_block) && i != k {
                    assert_eq!(out[(i, k)], 0.0, "({i}, {k})");
                }
            }
        }
    }

    #[test]
    fn bad_inputs_give_typed_errors() {
        let model = zoo();
        let (nq, nv) = (model.nq(), model.nv());
        let (q, v) = random_state(&model, &mut SmallRng::seed_from_u64(15));
        let mut out = DMatrix::zeros(nv, nv);
        let first = ArgumentPosition::First;
        let dimension = |what, expected, got| Error::Dimension { what, expected, got };

        let short = &q[..nq - 1];
        assert_eq!(
            d_integrate(&model, short, &v, first, &mut out),
            Err(dimension("q", nq, nq - 1))
        );
        assert_eq!(
            d_integrate(&model, &q, &v[1..], ArgumentPosition::Second, &mut out),
            Err(dimension("v", nv, nv - 1))
        );
        assert_eq!(
            d_difference(&model, &q, short, first, &mut out),
            Err(dimension("q", nq, nq - 1))
        );

        let mut nan_v = v.clone();
        nan_v[2] = f64::NAN;
        assert!(matches!(
            d_integrate(&model, &q, &nan_v, first, &mut out),
            Err(Error::NonFinite { what: "v", index: 2, .. })
        ));
        let mut inf_q = q.clone();
        inf_q[8] = f64::INFINITY;
        assert!(matches!(
            d_difference(&model, &q, &inf_q, first, &mut out),
            Err(Error::NonFinite { what: "q", index: 8, .. })
        ));

        let mut skewed = q.clone();
        skewed[6] *= 2.0; // the free-flyer's qw
        for result in [
            d_integrate(&model, &skewed, &v, first, &mut out),
            d_difference(&model, &q, &skewed, first, &mut out),
            d_difference(&model, &skewed, &q, ArgumentPosition::Second, &mut out),
        ] {
            assert!(matches!(result, Err(Error::NotNormalized { index: 3, len: 4, .. })));
        }
        let continuous = model
            .joints()
            .iter()
            .find(|j| matches!(j.kind, JointKind::RevoluteUnbounded { .. }))
            .unwrap();
        let mut off_circle = q.clone();
        off_circle[continuous.idx_q] = 0.0;
        off_circle[continuous.idx_q + 1] = 0.5;
        assert!(matches!(
            d_integrate(&model, &off_circle, &v, first, &mut out),
            Err(Error::NotNormalized { len: 2, .. })
        ));

        let mut wide = DMatrix::zeros(nv, nv + 1);
        assert_eq!(
            d_integrate(&model, &q, &v, first, &mut wide),
            Err(dimension("d_integrate out (columns)", nv, nv + 1))
        );
        let mut tall = DMatrix::zeros(nv + 2, nv);
        assert_eq!(
            d_difference(&model, &q, &q, first, &mut tall),
            Err(dimension("d_difference out (rows)", nv, nv + 2))
        );
        let mut empty = DMatrix::zeros(0, 0);
        assert_eq!(
            d_integrate(&model, &q, &v, first, &mut empty),
            Err(dimension("d_integrate out (rows)", nv, 0))
        );
    }
}
