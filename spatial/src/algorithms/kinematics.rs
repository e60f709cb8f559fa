//! Forward kinematics: joint placements, twists and spatial accelerations (RBDA 4.1).

use super::input::{check_data, check_q, check_vector};
use crate::algebra::Motion;
use crate::{Data, Model, Result};

/// Computes the placement of every joint, in its parent (`liMi`) and in the world (`oMi`).
pub fn forward_kinematics(model: &Model, data: &mut Data, q: &[f64]) -> Result<()> {
    forward(model, data, q, None, None)
}

/// Computes placements and the twist of every body in its own frame.
pub fn forward_kinematics_velocity(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
) -> Result<()> {
    forward(model, data, q, Some(v), None)
}

/// Computes placements, twists and the spatial acceleration (without gravity) of every body
/// in its own frame.
pub fn forward_kinematics_acceleration(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    a: &[f64],
) -> Result<()> {
    forward(model, data, q, Some(v), Some(a))
}

/// Checks the state, then runs the forward passes an algorithm starts from: world placements,
/// and with `v` the twists and accelerations (those of zero joint acceleration without `a`).
pub(crate) fn forward(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: Option<&[f64]>,
    a: Option<&[f64]>,
) -> Result<()> {
    check_state(model, data, q, v, a)?;
    placements(model, data, q, Frames::World);
    if let Some(v) = v {
        velocities(model, data, Some(v), a, &Motion::zero());
    }
    Ok(())
}

/// Checks that `data` fits the model and that q (and v, a when given) are valid.
pub(crate) fn check_state(
    model: &Model,
    data: &Data,
    q: &[f64],
    v: Option<&[f64]>,
    a: Option<&[f64]>,
) -> Result<()> {
    check_data(model, data)?;
    check_q(model, q)?;
    for (what, x) in [("v", v), ("a", a)] {
        if let Some(x) = x {
            check_vector(what, model.nv(), x)?;
        }
    }
    Ok(())
}

/// Which placements a pass computes: the recursions of dynamics run in body frames and need
/// only each joint's placement in its parent.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum Frames {
    /// `liMi` only.
    Local,
    /// `liMi` and `oMi`.
    World,
}

/// `liMi = placement * X_J(q)` and, for [`Frames::World`], `oMi = oMparent * liMi`, parents
/// first.
pub(crate) fn placements(model: &Model, data: &mut Data, q: &[f64], frames: Frames) {
    for (i, joint) in model.joints().iter().enumerate() {
        let li_m_i = joint.kind.placed(&joint.placement, &q[joint.idx_q..joint.idx_q + joint.nq()]);
        data.li_m_i[i] = li_m_i;
        if frames == Frames::World {
            data.o_m_i[i] = match joint.parent {
                Some(p) => data.o_m_i[p] * li_m_i,
                None => li_m_i,
            };
        }
    }
}

/// `v_i = X v_parent + S v_J` and `a_i = X a_parent + S a_J + v_i x S v_J`, in body frames, into
/// `data.v` and `data.a`; the world moves with the acceleration `world` (zero, or minus gravity
/// to fold gravity in). Without `v` the twists are zero, without `a` the joint accelerations.
/// Placements in parents must be current.
pub(crate) fn velocities(
    model: &Model,
    data: &mut Data,
    v: Option<&[f64]>,
    a: Option<&[f64]>,
    world: &Motion,
) {
    for (i, joint) in model.joints().iter().enumerate() {
        let dofs = joint.idx_v..joint.idx_v + joint.nv();
        let joint_twist = v.map_or(Motion::zero(), |v| joint.kind.motion(&v[dofs.clone()]));
        let (parent_v, parent_a) = match joint.parent {
            Some(p) => (
                data.li_m_i[i].act_inv_motion(&data.v[p]),
                data.li_m_i[i].act_inv_motion(&data.a[p]),
            ),
            None => (Motion::zero(), data.li_m_i[i].act_inv_motion(world)),
        };
        let vi = parent_v + joint_twist;
        let joint_acc = a.map_or(Motion::zero(), |a| joint.kind.motion(&a[dofs]));
        data.v[i] = vi;
        data.a[i] = parent_a + joint_acc + vi.cross_motion(&joint_twist);
    }
}
