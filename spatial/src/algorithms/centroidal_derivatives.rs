//! Analytical derivatives of the centroidal dynamics: of the centroidal momentum `hg` and of its
//! rate `d hg / dt = Ag a + dAg v`, without gravity.
//!
//! Both are the whole model's world momentum `H` and rate `F` (the inverse-dynamics subtree
//! sums at the root, with the world not accelerating) with the moment taken about the centre of
//! mass `c`. Their derivatives are the subtree columns of `rnea_derivatives` moved to `c` in the
//! same way, plus the move of `c` itself: `d (H_ang - c x H_lin) = dH_ang - c x dH_lin -
//! dc x H_lin`, where `dc / dq_k` is the centre of mass Jacobian's column.

use super::kinematics_derivatives::{forward_kinematics_derivatives, get, get_force, set};
use super::rnea_derivatives::subtree_force_derivatives;
use crate::algebra::{Force, Inertia, SE3};
use crate::{Data, Model, Result};

/// The partial derivatives of the centroidal dynamics at `(q, v, a)`: `d hg / dq`
/// ([`Data::dh_dq`]), `d hdot / dq` ([`Data::dhdot_dq`]), `d hdot / dv` ([`Data::dhdot_dv`]) and
/// `d hdot / da = Ag` ([`Data::centroidal_map`]), each 6 x nv, with `hdot = d hg / dt`; `q` in
/// the tangent space. Also leaves `hg`, the centre of mass and the centroidal inertia, as
/// [`ccrba`](crate::ccrba) does. Pinocchio's `computeCentroidalDynamicsDerivatives`.
///
/// ```
/// let model = spatial::urdf::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/hopper.urdf"), spatial::urdf::Root::FreeFlyer)?;
/// let mut data = spatial::Data::new(&model);
/// let mut q = vec![0.0; model.nq()];
/// spatial::neutral(&model, &mut q)?;
/// let (v, a) = (vec![0.3; model.nv()], vec![-0.2; model.nv()]);
/// spatial::centroidal_dynamics_derivatives(&model, &mut data, &q, &v, &a)?;
/// // Translating the model changes neither its centroidal momentum nor its rate.
/// assert!(data.dh_dq().columns(0, 3).amax() < 1e-9);
/// assert!(data.dhdot_dq().columns(0, 3).amax() < 1e-9);
/// # Ok::<(), spatial::Error>(())
/// ```
pub fn centroidal_dynamics_derivatives(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    a: &[f64],
) -> Result<()> {
    forward_kinematics_derivatives(model, data, q, v, a)?;
    subtree_force_derivatives(model, data, None);
    let (mut inertia, mut momentum, mut rate) = (Inertia::zero(), Force::zero(), Force::zero());
    for (i, joint) in model.joints().iter().enumerate() {
        if joint.parent.is_none() {
            inertia += data.composite[i];
            momentum += data.subtree_momentum[i];
            rate += data.subtree_force[i];
        }
    }
    let (mass, com) = (inertia.mass(), inertia.com());
    for (j, joint) in model.joints().iter().enumerate() {
        let (subtree, subtree_momentum) = (data.composite[j], data.subtree_momentum[j]);
        for k in joint.idx_v..joint.idx_v + joint.nv() {
            let column = get(&data.jacobian, k);
            let column_momentum = get_force(&data.momentum, k);
            let com_velocity = column_momentum.linear / mass;
            let dh =
                column.cross_force(&subtree_momentum) + subtree.mul_motion(&get(&data.dvdq, k));
            let mut dh_g = dh.moment_about(&com);
            dh_g.angular -= com_velocity.cross(&momentum.linear);
            let mut dhdot_g = get_force(&data.dfdq, k).moment_about(&com);
            dhdot_g.angular -= com_velocity.cross(&rate.linear);
            set(&mut data.dh_dq, k, &dh_g);
            set(&mut data.dhdot_dq, k, &dhdot_g);
            set(&mut data.dhdot_dv, k, &get_force(&data.dfdv, k).moment_about(&com));
            set(&mut data.ag, k, &column_momentum.moment_about(&com));
        }
    }
    data.hg = momentum.moment_about(&com);
    data.com = com;
    data.ig = SE3::from_translation(-com).act_inertia(&inertia);
    Ok(())
}
