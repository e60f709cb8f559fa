//! Inverse dynamics by the recursive Newton-Euler algorithm (RBDA 5.3), and its special cases:
//! nonlinear effects and generalized gravity.

use nalgebra::DVector;

use super::kinematics::forward;
use crate::{Data, Model, Result};

/// The joint torques `tau = M(q) a + C(q, v) v + g(q)` that produce the acceleration `a`.
pub fn rnea<'d>(model: &Model, data: &'d mut Data, q: &[f64], v: &[f64], a: &[f64]) -> Result<&'d DVector<f64>> {
    forward(model, data, q, Some(v), Some(a))?;
    let mut tau = std::mem::replace(&mut data.tau, DVector::zeros(0));
    backward_pass(model, data, &mut tau);
    data.tau = tau;
    Ok(&data.tau)
}

/// The nonlinear effects `C(q, v) v + g(q)`: RNEA at zero acceleration.
pub fn nonlinear_effects<'d>(model: &Model, data: &'d mut Data, q: &[f64], v: &[f64]) -> Result<&'d DVector<f64>> {
    forward(model, data, q, Some(v), None)?;
    let mut nle = std::mem::replace(&mut data.nle, DVector::zeros(0));
    backward_pass(model, data, &mut nle);
    data.nle = nle;
    Ok(&data.nle)
}

/// The generalized gravity `g(q)`: RNEA at zero velocity and acceleration.
pub fn generalized_gravity<'d>(model: &Model, data: &'d mut Data, q: &[f64]) -> Result<&'d DVector<f64>> {
    forward(model, data, q, None, None)?;
    for (v, a) in data.v.iter_mut().zip(data.a.iter_mut()) {
        *v = Default::default();
        *a = Default::default();
    }
    let mut g = std::mem::replace(&mut data.gravity_torque, DVector::zeros(0));
    backward_pass(model, data, &mut g);
    data.gravity_torque = g;
    Ok(&data.gravity_torque)
}

/// From the body twists and accelerations in `data`: body forces
/// `f_i = I_i (a_i - g_i) + v_i x* I_i v_i`, then `tau_i = S_i^T f_i` and `f_parent += X* f_i`
/// from the leaves in. Gravity enters as an upward acceleration of the world.
fn backward_pass(model: &Model, data: &mut Data, tau: &mut DVector<f64>) {
    let up = model.gravity_bias();
    for (i, joint) in model.joints().iter().enumerate() {
        let a_gf = data.a[i] + data.o_m_i[i].act_inv_motion(&up);
        let momentum = joint.inertia.mul_motion(&data.v[i]);
        data.a_gf[i] = a_gf;
        data.f[i] = joint.inertia.mul_motion(&a_gf) + data.v[i].cross_force(&momentum);
    }
    for (i, joint) in model.joints().iter().enumerate().rev() {
        joint.kind.project_force(&data.f[i], &mut tau.as_mut_slice()[joint.idx_v..joint.idx_v + joint.nv()]);
        if let Some(p) = joint.parent {
            let f = data.li_m_i[i].act_force(&data.f[i]);
            data.f[p] += f;
        }
    }
}
