//! Inverse dynamics by the recursive Newton-Euler algorithm (RBDA 5.3), and its special cases:
//! nonlinear effects and generalized gravity.

use nalgebra::DVector;

use super::input::check_forces;
use super::kinematics::{Frames, check_state, placements, velocities};
use crate::{Data, Force, Model, Result};

/// The joint torques `tau = M(q) a + C(q, v) v + g(q)` that produce the acceleration `a`.
pub fn rnea<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    a: &[f64],
) -> Result<&'d DVector<f64>> {
    check_state(model, data, q, Some(v), Some(a))?;
    inverse_dynamics(model, data, q, Some(v), Some(a), None, Output::Tau);
    Ok(&data.tau)
}

/// The joint torques that produce the acceleration `a` while the external forces `fext` act
/// on the bodies: `tau = M a + C v + g - sum J_i^T fext_i`. `fext` holds one spatial force per
/// joint, acting on that joint's body and expressed in the joint's frame, as Pinocchio's
/// `rnea(model, data, q, v, a, fext)`.
///
/// ```
/// let model = spatial::urdf::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/hopper.urdf"), spatial::urdf::Root::FreeFlyer)?;
/// let mut data = spatial::Data::new(&model);
/// let mut q = vec![0.0; model.nq()];
/// spatial::neutral(&model, &mut q)?;
/// let zero = vec![0.0; model.nv()];
/// // Holding the whole hopper up by its base: no torque is left for the base to need.
/// let mut fext = vec![spatial::Force::zero(); model.joints().len()];
/// let weight = model.total_mass() * 9.81;
/// let com = spatial::center_of_mass(&model, &mut data, &q)?.clone();
/// fext[0] = spatial::Force::new(spatial::Vector3::z() * weight, com.cross(&(spatial::Vector3::z() * weight)));
/// let tau = spatial::rnea_with_external_forces(&model, &mut data, &q, &zero, &zero, &fext)?;
/// assert!(tau.rows(0, 6).amax() < 1e-9);
/// # Ok::<(), spatial::Error>(())
/// ```
pub fn rnea_with_external_forces<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    a: &[f64],
    fext: &[Force],
) -> Result<&'d DVector<f64>> {
    check_state(model, data, q, Some(v), Some(a))?;
    check_forces(model, fext)?;
    inverse_dynamics(model, data, q, Some(v), Some(a), Some(fext), Output::Tau);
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
    inverse_dynamics(model, data, q, Some(v), None, None, Output::Nle);
    Ok(&data.nle)
}

/// The generalized gravity `g(q)`: RNEA at zero velocity and acceleration.
pub fn generalized_gravity<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
) -> Result<&'d DVector<f64>> {
    check_state(model, data, q, None, None)?;
    inverse_dynamics(model, data, q, None, None, None, Output::Gravity);
    Ok(&data.gravity_torque)
}

/// The forward pass of inverse dynamics, from current placements in parents: body twists into
/// `data.v` and body accelerations with gravity folded in (the world accelerating upwards)
/// into `data.a_gf`, leaving `data.a` as the last forward kinematics left it.
pub(crate) fn forward_with_gravity(
    model: &Model,
    data: &mut Data,
    v: Option<&[f64]>,
    a: Option<&[f64]>,
) {
    std::mem::swap(&mut data.a, &mut data.a_gf);
    velocities(model, data, v, a, &model.gravity_bias());
    std::mem::swap(&mut data.a, &mut data.a_gf);
}

/// Where a run of RNEA writes its torques.
pub(crate) enum Output {
    Tau,
    Nle,
    Gravity,
}

/// RNEA on a checked state: the placements, then [`newton_euler`].
fn inverse_dynamics(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: Option<&[f64]>,
    a: Option<&[f64]>,
    fext: Option<&[Force]>,
    output: Output,
) {
    placements(model, data, q, Frames::Local);
    newton_euler(model, data, v, a, fext, output);
}

/// RNEA from current placements in parents: [`forward_with_gravity`], then the body forces
/// `f_i = I_i a_i + v_i x* I_i v_i - fext_i`, and from the leaves in `tau_i = S_i^T f_i` and
/// `f_parent += X* f_i`.
pub(crate) fn newton_euler(
    model: &Model,
    data: &mut Data,
    v: Option<&[f64]>,
    a: Option<&[f64]>,
    fext: Option<&[Force]>,
    output: Output,
) {
    forward_with_gravity(model, data, v, a);
    for (i, joint) in model.joints().iter().enumerate() {
        let momentum = joint.inertia.mul_motion(&data.v[i]);
        data.f[i] = joint.inertia.mul_motion(&data.a_gf[i]) + data.v[i].cross_force(&momentum);
        if let Some(fext) = fext {
            data.f[i] -= fext[i];
        }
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
