//! Forward dynamics by the articulated-body algorithm (RBDA 7.3).

use nalgebra::{DVector, SMatrix, SVector};

use super::input::{check_forces, check_vector};
use super::kinematics::{Frames, check_state, placements};
use crate::algebra::{Force, Motion};
use crate::model::{Joint, JointKind};
use crate::{Data, Error, Model, Result};

/// The joint accelerations `a = M(q)^-1 (tau - C(q, v) v - g(q))` produced by the torques `tau`.
///
/// Fails with [`Error::SingularInertia`] naming the joint whose articulated inertia is not
/// positive definite (for instance a massless leaf body on a moving joint).
///
/// ```
/// let model = spatial::urdf::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/hopper.urdf"), spatial::urdf::Root::FreeFlyer)?;
/// let mut data = spatial::Data::new(&model);
/// let mut q = vec![0.0; model.nq()];
/// spatial::neutral(&model, &mut q)?;
/// let (v, a) = (vec![0.1; model.nv()], vec![0.5; model.nv()]);
/// let tau = spatial::rnea(&model, &mut data, &q, &v, &a)?.clone();
/// let back = spatial::aba(&model, &mut data, &q, &v, tau.as_slice())?;
/// assert!(back.iter().all(|x| (x - 0.5).abs() < 1e-9));
/// # Ok::<(), spatial::Error>(())
/// ```
pub fn aba<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<&'d DVector<f64>> {
    check_vector("tau", model.nv(), tau)?;
    check_state(model, data, q, Some(v), None)?;
    forward_dynamics(model, data, q, v, tau, None)?;
    Ok(&data.ddq)
}

/// The joint accelerations produced by the torques `tau` while the external forces `fext`
/// act on the bodies: one spatial force per joint, on that joint's body, in the joint's frame,
/// as Pinocchio's `aba(model, data, q, v, tau, fext)`.
///
/// ```
/// let model = spatial::urdf::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/hopper.urdf"), spatial::urdf::Root::FreeFlyer)?;
/// let mut data = spatial::Data::new(&model);
/// let mut q = vec![0.0; model.nq()];
/// spatial::neutral(&model, &mut q)?;
/// let (v, tau) = (vec![0.2; model.nv()], vec![1.0; model.nv()]);
/// let mut fext = vec![spatial::Force::zero(); model.joints().len()];
/// fext[2] = spatial::Force::new(spatial::Vector3::new(0.0, 0.0, 30.0), spatial::Vector3::zeros());
/// let a = spatial::aba_with_external_forces(&model, &mut data, &q, &v, &tau, &fext)?.clone();
/// // The same accelerations from inverse dynamics with the same forces.
/// let back = spatial::rnea_with_external_forces(&model, &mut data, &q, &v, a.as_slice(), &fext)?;
/// assert!(back.iter().zip(&tau).all(|(x, y)| (x - y).abs() < 1e-9));
/// # Ok::<(), spatial::Error>(())
/// ```
pub fn aba_with_external_forces<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
    fext: &[Force],
) -> Result<&'d DVector<f64>> {
    check_vector("tau", model.nv(), tau)?;
    check_state(model, data, q, Some(v), None)?;
    check_forces(model, fext)?;
    forward_dynamics(model, data, q, v, tau, Some(fext))?;
    Ok(&data.ddq)
}

/// ABA on a checked state: velocities and bias forces out, articulated inertias in, then
/// accelerations out.
fn forward_dynamics(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
    fext: Option<&[Force]>,
) -> Result<()> {
    placements(model, data, q, Frames::Local);
    for (i, joint) in model.joints().iter().enumerate() {
        let joint_twist = joint.kind.motion(&v[joint.idx_v..joint.idx_v + joint.nv()]);
        let vi = joint.parent.map_or(Motion::zero(), |p| data.li_m_i[i].act_inv_motion(&data.v[p]))
            + joint_twist;
        data.v[i] = vi;
        data.bias_acceleration[i] = vi.cross_motion(&joint_twist);
        data.articulated[i] = joint.inertia.to_matrix();
        data.bias_force[i] = vi.cross_force(&joint.inertia.mul_motion(&vi));
        if let Some(fext) = fext {
            data.bias_force[i] -= fext[i];
        }
    }
    for (i, joint) in model.joints().iter().enumerate().rev() {
        match joint.kind {
            JointKind::FreeFlyer => articulate::<6>(data, i, joint, tau)?,
            _ => articulate::<1>(data, i, joint, tau)?,
        }
    }
    let up = model.gravity_bias();
    for (i, joint) in model.joints().iter().enumerate() {
        match joint.kind {
            JointKind::FreeFlyer => accelerate::<6>(data, i, joint, &up),
            _ => accelerate::<1>(data, i, joint, &up),
        }
    }
    Ok(())
}

/// The joint's motion subspace `S` as a 6 x N matrix.
fn subspace<const N: usize>(kind: &JointKind) -> SMatrix<f64, 6, N> {
    let mut s = SMatrix::<f64, 6, N>::zeros();
    for c in 0..N {
        s.set_column(c, &kind.subspace_column(c).to_vector());
    }
    s
}

/// Second pass at joint i: `U = IA S`, `D = S^T U`, `u = tau - S^T pA`, then the articulated
/// inertia `IA - U D^-1 U^T` and bias force `pA + Ia c + U D^-1 u` handed to the parent.
fn articulate<const N: usize>(data: &mut Data, i: usize, joint: &Joint, tau: &[f64]) -> Result<()> {
    let s = subspace::<N>(&joint.kind);
    let ia = data.articulated[i];
    let u_mat: SMatrix<f64, 6, N> = ia * s;
    let d_inv = (s.transpose() * u_mat)
        .cholesky()
        .ok_or_else(|| Error::SingularInertia { joint: joint.name.clone() })?
        .inverse();
    let tau_j = SVector::<f64, N>::from_column_slice(&tau[joint.idx_v..joint.idx_v + N]);
    let u = tau_j - s.transpose() * data.bias_force[i].to_vector();
    data.aba_u[i].fixed_view_mut::<6, N>(0, 0).copy_from(&u_mat);
    data.aba_d_inv[i].fixed_view_mut::<N, N>(0, 0).copy_from(&d_inv);
    data.aba_u_tau[i].fixed_rows_mut::<N>(0).copy_from(&u);
    if let Some(p) = joint.parent {
        let u_d_inv = u_mat * d_inv;
        let ia_a = ia - u_d_inv * u_mat.transpose();
        let pa = data.bias_force[i].to_vector()
            + ia_a * data.bias_acceleration[i].to_vector()
            + u_d_inv * u;
        data.articulated[p] += data.li_m_i[i].act_inertia_matrix(&ia_a);
        let pa_parent = data.li_m_i[i].act_force(&Force::from_vector(&pa));
        data.bias_force[p] += pa_parent;
    }
    Ok(())
}

/// Third pass at joint i: `a' = X a_parent + c`, `qdd = D^-1 (u - U^T a')`, `a = a' + S qdd`.
/// Accelerations here include gravity (the world accelerates upwards).
fn accelerate<const N: usize>(data: &mut Data, i: usize, joint: &Joint, up: &Motion) {
    let parent_a = match joint.parent {
        Some(p) => data.a_gf[p],
        None => *up,
    };
    let a_prime = data.li_m_i[i].act_inv_motion(&parent_a) + data.bias_acceleration[i];
    let u_mat = data.aba_u[i].fixed_view::<6, N>(0, 0).into_owned();
    let d_inv = data.aba_d_inv[i].fixed_view::<N, N>(0, 0).into_owned();
    let u = data.aba_u_tau[i].fixed_rows::<N>(0).into_owned();
    let qdd = d_inv * (u - u_mat.transpose() * a_prime.to_vector());
    data.ddq.as_mut_slice()[joint.idx_v..joint.idx_v + N].copy_from_slice(qdd.as_slice());
    let s = subspace::<N>(&joint.kind);
    data.a_gf[i] = a_prime + Motion::from_vector(&(s * qdd));
}
