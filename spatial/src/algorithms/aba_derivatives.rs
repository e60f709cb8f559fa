//! Analytical derivatives of forward dynamics. Differentiating `M(q) ddq + b(q, v) = tau` at the
//! accelerations ABA gives: `d ddq / dx = -M^-1 d tau / dx`, with `d tau / dx` the RNEA
//! derivatives at `(q, v, ddq)`, and `d ddq / dtau = M^-1`. M and its sparse factors serve
//! three times: for `ddq = M^-1 (tau - C v - g)` itself, then for the three products with
//! `M^-1`, one solve on the rows of `[1; dtau_dq^T; dtau_dv^T]`.

use nalgebra::{DMatrix, DVector};

use super::cholesky::{cholesky_decompose, cholesky_solve, solve_rows};
use super::crba::composite_mass_matrix;
use super::input::{check_forces, check_vector};
use super::kinematics::{Frames, check_state, placements};
use super::kinematics_derivatives::motion_derivatives;
use super::rnea::{Output, newton_euler};
use super::rnea_derivatives::{project_into, subtree_force_derivatives};
use crate::{Data, Force, Model, Result};

/// The partial derivatives `d ddq / dq` (in the tangent space), `d ddq / dv` and
/// `d ddq / dtau = M^-1` of forward dynamics at `(q, v, tau)`, with the external forces `fext`
/// when given (one per joint, in its frame, as
/// [`aba_with_external_forces`](crate::aba_with_external_forces)). Also leaves `ddq` in
/// [`Data::ddq`]. Pinocchio's `computeABADerivatives`.
///
/// ```
/// let model = spatial::urdf::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/hopper.urdf"), spatial::urdf::Root::FreeFlyer)?;
/// let mut data = spatial::Data::new(&model);
/// let mut q = vec![0.0; model.nq()];
/// spatial::neutral(&model, &mut q)?;
/// let (v, tau) = (vec![0.3; model.nv()], vec![1.0; model.nv()]);
/// let (_, _, ddq_dtau) = spatial::aba_derivatives(&model, &mut data, &q, &v, &tau, None)?;
/// let ddq_dtau = ddq_dtau.clone();
/// let m = spatial::crba(&model, &mut data, &q)?;
/// assert!((m * ddq_dtau - spatial::nalgebra::DMatrix::<f64>::identity(8, 8)).amax() < 1e-9);
/// # Ok::<(), spatial::Error>(())
/// ```
pub fn aba_derivatives<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
    fext: Option<&[Force]>,
) -> Result<(&'d DMatrix<f64>, &'d DMatrix<f64>, &'d DMatrix<f64>)> {
    check_vector("tau", model.nv(), tau)?;
    check_state(model, data, q, Some(v), None)?;
    if let Some(fext) = fext {
        check_forces(model, fext)?;
    }
    // One pass of placements serves M, the nonlinear effects and the derivatives.
    placements(model, data, q, Frames::World);
    composite_mass_matrix(model, data);
    cholesky_decompose(model, data)?;
    newton_euler(model, data, Some(v), None, fext, Output::Nle);
    let mut ddq = std::mem::replace(&mut data.ddq, DVector::zeros(0));
    for ((x, tau), nle) in ddq.iter_mut().zip(tau).zip(&data.nle) {
        *x = tau - nle;
    }
    cholesky_solve(model, data, ddq.as_mut_slice())?;
    motion_derivatives(model, data, v, Some(ddq.as_slice()), &model.gravity_bias());
    data.ddq = ddq;
    subtree_force_derivatives(model, data, fext);
    // Column c of the rows to solve: e_c, then row c of dtau_dq and of dtau_dv, written there
    // by the projection itself.
    let (nv, n) = (model.nv(), 3 * model.nv());
    let mut rows = std::mem::take(&mut data.minv_rows);
    let x = rows.as_mut_slice();
    x.fill(0.0);
    for c in 0..nv {
        x[c * n + c] = 1.0;
    }
    project_into(model, data, |r, k, dq, dv| {
        (x[r * n + nv + k], x[r * n + 2 * nv + k]) = (dq, dv);
    });
    data.minv_rows = rows;
    solve_rows(model, &data.mass_factor, &mut data.minv_rows);
    let (minv, ddq_dq, ddq_dv) =
        (data.mass_inverse.as_mut_slice(), data.ddq_dq.as_mut_slice(), data.ddq_dv.as_mut_slice());
    for (c, column) in data.minv_rows.as_slice().chunks_exact(n).enumerate() {
        for r in c..nv {
            (minv[r + nv * c], minv[c + nv * r]) = (column[r], column[r]);
        }
        for k in 0..nv {
            (ddq_dq[c + nv * k], ddq_dv[c + nv * k]) = (-column[nv + k], -column[2 * nv + k]);
        }
    }
    Ok((&data.ddq_dq, &data.ddq_dv, &data.mass_inverse))
}
