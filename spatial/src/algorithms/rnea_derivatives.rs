//! Analytical derivatives of inverse dynamics (Carpentier and Mansard, RSS 2018), in the world
//! frame.
//!
//! With the body forces `f_i = I_i a_i + v_i x* I_i v_i - fext_i` (world, gravity folded into
//! the accelerations) and `F_i` their sum over joint i's subtree, `tau_c = J_c . F_i`. A tangent
//! step of coordinate k moves the subtree of its joint j rigidly and changes the twists and
//! accelerations as `kinematics_derivatives` lays out; summed over the subtree,
//!
//! - `dF_j / dq_k = Ic_j dadq_k + Bc_j dvdq_k + J_k x* F_j` and
//!   `dF_j / dv_k = Ic_j dadv_k + Bc_j J_k`,
//!
//! with `Ic_j` the subtree's world inertia and `Bc_j x = dIc_j x + x x* H_j` (`dIc_j` the rate of
//! the subtree's inertia, `H_j` its momentum). For an ancestor coordinate a of k,
//! `d tau_a / dq_k = J_a . dF_j / dq_k`; for a coordinate c of joint i at or below a, the
//! column `J_c` moves too and the `J_a x*` term cancels: `d tau_c / dq_a = J_c . (Ic_i dadq_a +
//! Bc_i dvdq_a)`. The same holds for v without the cancellation.

use nalgebra::DMatrix;

use super::input::check_forces;
use super::kinematics::{Frames, check_state, placements};
use super::kinematics_derivatives::{get, motion_derivatives, set};
use crate::algebra::{Inertia, InertiaRate};
use crate::{Data, Force, Model, Result};

/// The partial derivatives `d tau / dq` (in the tangent space) and `d tau / dv` of inverse
/// dynamics at `(q, v, a)`, with the external forces `fext` when given (one per joint, in its
/// frame, as [`rnea_with_external_forces`](crate::rnea_with_external_forces)); `d tau / da` is
/// the mass matrix. Also leaves `tau` in [`Data::tau`]. Pinocchio's `computeRNEADerivatives`.
///
/// ```
/// let model = spatial::urdf::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/hopper.urdf"), spatial::urdf::Root::FreeFlyer)?;
/// let mut data = spatial::Data::new(&model);
/// let mut q = vec![0.0; model.nq()];
/// spatial::neutral(&model, &mut q)?;
/// let (v, a) = (vec![0.3; model.nv()], vec![-0.2; model.nv()]);
/// let (dtau_dq, _) = spatial::rnea_derivatives(&model, &mut data, &q, &v, &a, None)?;
/// // Translating the whole hopper changes no torque.
/// assert!(dtau_dq.columns(0, 3).amax() < 1e-9);
/// # Ok::<(), spatial::Error>(())
/// ```
pub fn rnea_derivatives<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    a: &[f64],
    fext: Option<&[Force]>,
) -> Result<(&'d DMatrix<f64>, &'d DMatrix<f64>)> {
    check_state(model, data, q, Some(v), Some(a))?;
    if let Some(fext) = fext {
        check_forces(model, fext)?;
    }
    placements(model, data, q, Frames::World);
    motion_derivatives(model, data, v, Some(a), &model.gravity_bias());
    subtree_force_derivatives(model, data, fext);
    project_force_derivatives(model, data);
    Ok((&data.dtau_dq, &data.dtau_dv))
}

/// The body forces of the last forward pass and, from the leaves in, each subtree's inertia,
/// inertia rate, momentum and force, with the columns `dF_j / dq_k` (into `data.dfdq`),
/// `dF_j / dv_k` (`data.dfdv`) and the momentum columns `Ic_j J_k` (`data.momentum`).
pub(crate) fn subtree_force_derivatives(model: &Model, data: &mut Data, fext: Option<&[Force]>) {
    for (i, joint) in model.joints().iter().enumerate() {
        // act_inertia, by the sum of the composite recursions: it is cheaper.
        let mut body = Inertia::zero();
        data.o_m_i[i].add_act_inertia(&joint.inertia, &mut body);
        let (twist, acceleration) = (data.world_twist[i], data.world_acceleration[i]);
        let momentum = body.mul_motion(&twist);
        let mut force = body.mul_motion(&acceleration) + twist.cross_force(&momentum);
        if let Some(fext) = fext {
            force -= data.o_m_i[i].act_force(&fext[i]);
        }
        data.composite[i] = body;
        data.composite_rate[i] = InertiaRate::of(&body, &twist);
        data.subtree_momentum[i] = momentum;
        data.subtree_force[i] = force;
    }
    for (i, joint) in model.joints().iter().enumerate().rev() {
        let (inertia, rate) = (data.composite[i], data.composite_rate[i]);
        let (momentum, force) = (data.subtree_momentum[i], data.subtree_force[i]);
        for c in joint.idx_v..joint.idx_v + joint.nv() {
            let column = get(&data.jacobian, c);
            let dvdq = get(&data.dvdq, c);
            let dfdq = inertia.mul_motion(&get(&data.dadq, c))
                + rate.mul_motion(&dvdq)
                + dvdq.cross_force(&momentum)
                + column.cross_force(&force);
            let dfdv = inertia.mul_motion(&get(&data.dadv, c))
                + rate.mul_motion(&column)
                + column.cross_force(&momentum);
            set(&mut data.dfdq, c, &dfdq);
            set(&mut data.dfdv, c, &dfdv);
            set(&mut data.momentum, c, &inertia.mul_motion(&column));
        }
        if let Some(p) = joint.parent {
            data.composite[p] += inertia;
            data.composite_rate[p] += rate;
            data.subtree_momentum[p] += momentum;
            data.subtree_force[p] += force;
        }
    }
}

/// `tau`, `d tau / dq` and `d tau / dv` from the subtree quantities: for each coordinate c of
/// joint i, the entries with the coordinates of its own joint and of its ancestors, both ways.
/// With a free-flyer root, the columns of its translation stay zero (a rigid translation of the
/// whole tree changes no torque). The same entries as [`project_into`], written straight into
/// the matrices: through its closure, this was 5 % slower.
pub(crate) fn project_force_derivatives(model: &Model, data: &mut Data) {
    let nv = model.nv();
    let Data {
        ref jacobian,
        ref dvdq,
        ref dadq,
        ref dadv,
        ref dfdq,
        ref dfdv,
        ref momentum,
        ref composite_rate,
        ref subtree_momentum,
        ref subtree_force,
        ref mut dtau_dq,
        ref mut dtau_dv,
        ref mut tau,
        ..
    } = *data;
    let (columns, dvdq, dadq, dadv) =
        (jacobian.as_slice(), dvdq.as_slice(), dadq.as_slice(), dadv.as_slice());
    let (dtau_dq, dtau_dv) = (dtau_dq.as_mut_slice(), dtau_dv.as_mut_slice());
    dtau_dq.fill(0.0);
    dtau_dv.fill(0.0);
    let translation = if model.has_floating_base() { 3 } else { 0 };
    for (i, joint) in model.joints().iter().enumerate() {
        let (rate, subtree_momentum) = (composite_rate[i], subtree_momentum[i]);
        for c in joint.idx_v..joint.idx_v + joint.nv() {
            let column = get(jacobian, c);
            tau[c] = column.dot(&subtree_force[i]);
            // J_c^T Ic_i and J_c^T Bc_i as rows (Ic is symmetric, Bc^T y = dIc y - y x* H).
            let inertia_row = six(momentum.as_slice(), c);
            let rate_row =
                (rate.mul_motion(&column) - column.cross_force(&subtree_momentum)).to_vector();
            let rate_row: &[f64; 6] = rate_row.as_slice().try_into().expect("six entries");
            let (dfdq_c, dfdv_c) = (six(dfdq.as_slice(), c), six(dfdv.as_slice(), c));
            let own = joint.idx_v..joint.idx_v + joint.nv();
            let ancestors =
                std::iter::successors(model.dof_parent()[joint.idx_v], |&k| model.dof_parent()[k]);
            for k in own.chain(ancestors) {
                if k >= translation {
                    dtau_dq[c + nv * k] =
                        dot(inertia_row, six(dadq, k)) + dot(rate_row, six(dvdq, k));
                }
                dtau_dv[c + nv * k] =
                    dot(inertia_row, six(dadv, k)) + dot(rate_row, six(columns, k));
                if k < joint.idx_v {
                    dtau_dq[k + nv * c] = dot(six(columns, k), dfdq_c);
                    dtau_dv[k + nv * c] = dot(six(columns, k), dfdv_c);
                }
            }
        }
    }
}

/// `tau` into `data.tau`, and every structurally non-zero entry `(r, k)` of `d tau / dq` and
/// `d tau / dv` handed to `put(r, k, dtau_dq[r, k], dtau_dv[r, k])`: for each coordinate c of
/// joint i, the entries with the coordinates of its own joint and of its ancestors, both ways.
/// With a free-flyer root, the columns of its translation are zero (a rigid translation of the
/// whole tree changes no torque) and are left out.
#[inline(always)]
pub(crate) fn project_into(
    model: &Model,
    data: &mut Data,
    mut put: impl FnMut(usize, usize, f64, f64),
) {
    let Data {
        ref jacobian,
        ref dvdq,
        ref dadq,
        ref dadv,
        ref dfdq,
        ref dfdv,
        ref momentum,
        ref composite_rate,
        ref subtree_momentum,
        ref subtree_force,
        ref mut tau,
        ..
    } = *data;
    let (columns, dvdq, dadq, dadv) =
        (jacobian.as_slice(), dvdq.as_slice(), dadq.as_slice(), dadv.as_slice());
    let translation = if model.has_floating_base() { 3 } else { 0 };
    for (i, joint) in model.joints().iter().enumerate() {
        let (rate, subtree_momentum) = (composite_rate[i], subtree_momentum[i]);
        for c in joint.idx_v..joint.idx_v + joint.nv() {
            let column = get(jacobian, c);
            tau[c] = column.dot(&subtree_force[i]);
            // J_c^T Ic_i and J_c^T Bc_i as rows (Ic is symmetric, Bc^T y = dIc y - y x* H).
            let inertia_row = six(momentum.as_slice(), c);
            let rate_row =
                (rate.mul_motion(&column) - column.cross_force(&subtree_momentum)).to_vector();
            let rate_row: &[f64; 6] = rate_row.as_slice().try_into().expect("six entries");
            let (dfdq_c, dfdv_c) = (six(dfdq.as_slice(), c), six(dfdv.as_slice(), c));
            let own = joint.idx_v..joint.idx_v + joint.nv();
            let ancestors =
                std::iter::successors(model.dof_parent()[joint.idx_v], |&k| model.dof_parent()[k]);
            for k in own.chain(ancestors) {
                let dq = if k < translation {
                    0.0
                } else {
                    dot(inertia_row, six(dadq, k)) + dot(rate_row, six(dvdq, k))
                };
                put(c, k, dq, dot(inertia_row, six(dadv, k)) + dot(rate_row, six(columns, k)));
                if k < joint.idx_v {
                    put(k, c, dot(six(columns, k), dfdq_c), dot(six(columns, k), dfdv_c));
                }
            }
        }
    }
}

/// Column `c` of a 6 x nv matrix, as its slice.
fn six(m: &[f64], c: usize) -> &[f64; 6] {
    m[6 * c..6 * c + 6].try_into().expect("six entries")
}

fn dot(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] + a[4] * b[4] + a[5] * b[5]
}
