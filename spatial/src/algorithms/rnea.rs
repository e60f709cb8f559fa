//! Inverse dynamics by the recursive Newton-Euler algorithm (RBDA 5.3), and its special cases:
//! nonlinear effects and generalized gravity.

use nalgebra::DVector;

use super::kinematics::{Frames, check_state, placements, velocities};
use crate::{Data, Model, Result};

/// The joint torques `tau = M(q) a + C(q, v) v + g(q)` that produce the acceleration `a`.
pub fn rnea<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    a: &[f64],
) -> Result<&'d DVector<f64>> {
    check_state(model, data, q, Some(v), Some(a))?;
    inverse_dynamics(model, data, q, Some(v), Some(a), Output::Tau);
    Ok(&data.tau)
}

/// The nonlinear effects `C(q, v) v + g(q)`: RNEA at zero acceleration.
pub fn nonlinear_effects<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
) -> Result<&'d DVector<f64>> {
    check_state(model, data, q, Some(v), None)?;
    inverse_dynamics(model, data, q, Some(v), None, Output::Nle);
    Ok(&data.nle)
}

/// The generalized gravity `g(q)`: RNEA at zero velocity and acceleration.
pub fn generalized_gravity<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
) -> Result<&'d DVector<f64>> {
    check_state(model, data, q, None, None)?;
    inverse_dynamics(model, data, q, None, None, Output::Gravity);
    Ok(&data.gravity_torque)
}

/// Where a run of RNEA writes its torques.
enum Output {
    Tau,
    Nle,
    Gravity,
}

/// RNEA on a checked state. The forward pass runs in body frames with gravity folded in as an
/// upward acceleration of the world, into `data.a_gf` (swapped in for `data.a`, which keeps
/// the accelerations without gravity of the last forward kinematics); then the body forces
/// `f_i = I_i a_i + v_i x* I_i v_i`, and from the leaves in `tau_i = S_i^T f_i` and
/// `f_parent += X* f_i`.
fn inverse_dynamics(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: Option<&[f64]>,
    a: Option<&[f64]>,
    output: Output,
) {
    placements(model, data, q, Frames::Local);
    std::mem::swap(&mut data.a, &mut data.a_gf);
    velocities(model, data, v, a, &model.gravity_bias());
    std::mem::swap(&mut data.a, &mut data.a_gf);
    for (i, joint) in model.joints().iter().enumerate() {
        let momentum = joint.inertia.mul_motion(&data.v[i]);
        data.f[i] = joint.inertia.mul_motion(&data.a_gf[i]) + data.v[i].cross_force(&momentum);
    }
    let tau = match output {
        Output::Tau => &mut data.tau,
        Output::Nle => &mut data.nle,
        Output::Gravity => &mut data.gravity_torque,
    };
    for (i, joint) in model.joints().iter().enumerate().rev() {
        joint.kind.project_force(
            &data.f[i],
            &mut tau.as_mut_slice()[joint.idx_v..joint.idx_v + joint.nv()],
        );
        if let Some(p) = joint.parent {
            let f = data.li_m_i[i].act_force(&data.f[i]);
            data.f[p] += f;
        }
    }
}
