//! Analytical derivatives of forward kinematics: the partial derivatives of frame twists and
//! spatial accelerations with respect to q, v and a, and the frame Jacobian's time variation.
//!
//! Everything is first computed in the world frame (about the world origin), as in Carpentier
//! and Mansard, "Analytical Derivatives of Rigid Body Dynamics Algorithms" (RSS 2018). For a
//! coordinate k of joint j with world column `J_k`, a tangent step of `q_k` moves the whole
//! subtree of j by `exp(dq_k J_k)`. A body i of that subtree, of world twist `v_i` and
//! acceleration `a_i`, then has
//!
//! - `d v_i / dq_k = J_k x v_i + dvdq_k` with `dvdq_k = v_parent(j) x J_k`;
//! - `d a_i / dq_k = J_k x a_i + dvdq_k x v_i + dadq_k` with
//!   `dadq_k = a_parent(j) x J_k + v_parent(j) x dvdq_k`;
//! - `d v_i / dv_k = J_k`, `d a_i / dv_k = J_k x v_i + dadv_k` with
//!   `dadv_k = (v_j + v_parent(j)) x J_k`, and `d a_i / da_k = J_k`.
//!
//! The `J_k x` terms are the rigid motion of the frame the quantity is seen from: they vanish in
//! the body's own frame. The forward pass keeps the per-column `dvdq`, `dadq` and `dadv`; the
//! dynamics derivatives (RNEA, ABA, centroidal) start from the same pass.

use nalgebra::Matrix6xX;

use super::frames::ReferenceFrame;
use super::input::{check_data, check_frame};
use super::kinematics::{Frames, check_state, placements};
use crate::algebra::{Force, Motion, SE3};
use crate::{Data, Error, Model, Result};

/// Computes what the frame derivatives read: placements, world Jacobian columns, world twists
/// and accelerations (without gravity) and their per-column derivatives, at `(q, v, a)`.
/// Pinocchio's `computeForwardKinematicsDerivatives`.
pub fn forward_kinematics_derivatives(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    a: &[f64],
) -> Result<()> {
    check_state(model, data, q, Some(v), Some(a))?;
    placements(model, data, q, Frames::World);
    motion_derivatives(model, data, v, Some(a), &Motion::zero());
    Ok(())
}

/// Computes the world Jacobian columns and world twists that
/// [`frame_jacobian_time_variation`] reads, at `(q, v)`. Pinocchio's
/// `computeJointJacobiansTimeVariation`.
pub fn compute_joint_jacobians_time_variation(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
) -> Result<()> {
    check_state(model, data, q, Some(v), None)?;
    placements(model, data, q, Frames::World);
    motion_derivatives(model, data, v, None, &Motion::zero());
    Ok(())
}

/// The forward pass of every derivative, on a checked state and from current world placements:
/// the world columns `J`, the world twists and accelerations (the world accelerating at
/// `world`: zero, or minus gravity for dynamics) and the columns `dvdq`, `dadq`, `dadv` of the
/// module's formulas.
pub(crate) fn motion_derivatives(
    model: &Model,
    data: &mut Data,
    v: &[f64],
    a: Option<&[f64]>,
    world: &Motion,
) {
    for (i, joint) in model.joints().iter().enumerate() {
        let (v_parent, a_parent) = match joint.parent {
            Some(p) => (data.world_twist[p], data.world_acceleration[p]),
            None => (Motion::zero(), *world),
        };
        let mut joint_twist = Motion::zero();
        let mut joint_acceleration = Motion::zero();
        for k in 0..joint.nv() {
            let c = joint.idx_v + k;
            let column = data.o_m_i[i].act_motion(&joint.kind.subspace_column(k));
            set(&mut data.jacobian, c, &column);
            joint_twist += column * v[c];
            if let Some(a) = a {
                joint_acceleration += column * a[c];
            }
        }
        let twist = v_parent + joint_twist;
        data.world_twist[i] = twist;
        data.world_acceleration[i] =
            a_parent + joint_acceleration + twist.cross_motion(&joint_twist);
        for c in joint.idx_v..joint.idx_v + joint.nv() {
            let column = get(&data.jacobian, c);
            let dvdq = v_parent.cross_motion(&column);
            set(&mut data.dvdq, c, &dvdq);
            set(
                &mut data.dadq,
                c,
                &(a_parent.cross_motion(&column) + v_parent.cross_motion(&dvdq)),
            );
            set(&mut data.dadv, c, &(twist + v_parent).cross_motion(&column));
        }
    }
}

/// Column `c` of a 6 x nv matrix of motions.
pub(crate) fn get(m: &Matrix6xX<f64>, c: usize) -> Motion {
    let s = &m.as_slice()[6 * c..6 * c + 6];
    Motion::new([s[0], s[1], s[2]].into(), [s[3], s[4], s[5]].into())
}

/// Column `c` of a 6 x nv matrix of forces.
pub(crate) fn get_force(m: &Matrix6xX<f64>, c: usize) -> Force {
    let s = &m.as_slice()[6 * c..6 * c + 6];
    Force::new([s[0], s[1], s[2]].into(), [s[3], s[4], s[5]].into())
}

/// Writes column `c` of a 6 x nv matrix of motions or forces (as a linear-first 6-vector).
pub(crate) fn set(m: &mut Matrix6xX<f64>, c: usize, x: &impl SixVector) {
    m.as_mut_slice()[6 * c..6 * c + 6].copy_from_slice(x.to_vector().as_slice());
}

/// A motion or a force, as a linear-first 6-vector.
pub(crate) trait SixVector {
    fn to_vector(&self) -> crate::Vector6;
}

impl SixVector for Motion {
    fn to_vector(&self) -> crate::Vector6 {
        Motion::to_vector(self)
    }
}

impl SixVector for Force {
    fn to_vector(&self) -> crate::Vector6 {
        Force::to_vector(self)
    }
}

/// The partial derivatives of frame `frame`'s twist in `reference` with respect to q (in the
/// tangent space) and to v, 6 x nv each, after [`forward_kinematics_derivatives`]. Pinocchio's
/// `getFrameVelocityDerivatives`; in `LocalWorldAligned` the point of reference is held fixed
/// in the world while q varies, as Pinocchio does.
pub fn frame_velocity_derivatives(
    model: &Model,
    data: &Data,
    frame: usize,
    reference: ReferenceFrame,
    dv_dq: &mut Matrix6xX<f64>,
    dv_dv: &mut Matrix6xX<f64>,
) -> Result<()> {
    let (o_m_f, joint) = frame_support(model, data, frame, &[&*dv_dq, &*dv_dv])?;
    let twist = joint.map_or(Motion::zero(), |j| data.world_twist[j]);
    for_support(model, joint, &mut [dv_dq, dv_dv], |c| {
        let column = get(&data.jacobian, c);
        let dq = column.cross_motion(&twist) + get(&data.dvdq, c);
        [
            express(&o_m_f, reference, dq, &column, &twist),
            express(&o_m_f, reference, column, &column, &Motion::zero()),
        ]
    });
    Ok(())
}

/// The partial derivatives of frame `frame`'s spatial acceleration (not the classical one) in
/// `reference`, after [`forward_kinematics_derivatives`]: `da_dq`, `da_dv` and `da_da`, 6 x nv
/// each, the last three outputs of Pinocchio's `getFrameAccelerationDerivatives` (its first,
/// the twist's `dv_dq`, is [`frame_velocity_derivatives`]'). `da_da` is the frame's Jacobian.
pub fn frame_acceleration_derivatives(
    model: &Model,
    data: &Data,
    frame: usize,
    reference: ReferenceFrame,
    da_dq: &mut Matrix6xX<f64>,
    da_dv: &mut Matrix6xX<f64>,
    da_da: &mut Matrix6xX<f64>,
) -> Result<()> {
    let (o_m_f, joint) = frame_support(model, data, frame, &[&*da_dq, &*da_dv, &*da_da])?;
    let (twist, acceleration) = joint.map_or((Motion::zero(), Motion::zero()), |j| {
        (data.world_twist[j], data.world_acceleration[j])
    });
    for_support(model, joint, &mut [da_dq, da_dv, da_da], |c| {
        let column = get(&data.jacobian, c);
        let dvdq = get(&data.dvdq, c);
        let dq =
            column.cross_motion(&acceleration) + dvdq.cross_motion(&twist) + get(&data.dadq, c);
        let dv = column.cross_motion(&twist) + get(&data.dadv, c);
        [
            express(&o_m_f, reference, dq, &column, &acceleration),
            express(&o_m_f, reference, dv, &column, &Motion::zero()),
            express(&o_m_f, reference, column, &column, &Motion::zero()),
        ]
    });
    Ok(())
}

/// The time variation `dJ/dt` of frame `frame`'s Jacobian in `reference` (6 x nv), after
/// [`compute_joint_jacobians_time_variation`] or [`forward_kinematics_derivatives`]:
/// `J a + dJ/dt v` is the time derivative of the frame's twist `J v` in `reference` (in
/// `LocalWorldAligned`, the classical acceleration of its origin). Pinocchio's
/// `getFrameJacobianTimeVariation`.
pub fn frame_jacobian_time_variation(
    model: &Model,
    data: &Data,
    frame: usize,
    reference: ReferenceFrame,
    out: &mut Matrix6xX<f64>,
) -> Result<()> {
    let (o_m_f, joint) = frame_support(model, data, frame, &[&*out])?;
    let twist = joint.map_or(Motion::zero(), |j| data.world_twist[j]);
    for_support(model, joint, &mut [out], |c| {
        let column = get(&data.jacobian, c);
        // The world column moves with its joint's body: dJ_c = v_j x J_c = dadv_c - dvdq_c.
        let world = get(&data.dadv, c) - get(&data.dvdq, c);
        [match reference {
            ReferenceFrame::World => world,
            ReferenceFrame::Local => o_m_f.act_inv_motion(&(world - twist.cross_motion(&column))),
            ReferenceFrame::LocalWorldAligned => {
                let p = &o_m_f.translation;
                let p_dot = twist.linear + twist.angular.cross(p);
                let mut shifted = at_point(p, &world);
                shifted.linear -= p_dot.cross(&column.angular);
                shifted
            }
        }]
    });
    Ok(())
}

/// The frame's world placement and parent joint, after checking the frame and the output
/// buffers' widths.
fn frame_support(
    model: &Model,
    data: &Data,
    frame: usize,
    outputs: &[&Matrix6xX<f64>],
) -> Result<(SE3, Option<usize>)> {
    check_data(model, data)?;
    check_frame(model, frame)?;
    if let Some(out) = outputs.iter().find(|m| m.ncols() != model.nv()) {
        return Err(Error::Dimension {
            what: "derivative columns",
            expected: model.nv(),
            got: out.ncols(),
        });
    }
    let f = &model.frames()[frame];
    let o_m_f = f.parent_joint.map_or(f.placement, |j| data.o_m_i[j] * f.placement);
    Ok((o_m_f, f.parent_joint))
}

/// Zeroes the outputs and writes, for each coordinate c supporting `joint`, column c of each
/// from `columns(c)`.
fn for_support<const N: usize>(
    model: &Model,
    joint: Option<usize>,
    outputs: &mut [&mut Matrix6xX<f64>; N],
    columns: impl Fn(usize) -> [Motion; N],
) {
    outputs.iter_mut().for_each(|m| m.fill(0.0));
    let mut support = joint;
    while let Some(j) = support {
        let joint = &model.joints()[j];
        for c in joint.idx_v..joint.idx_v + joint.nv() {
            for (out, x) in outputs.iter_mut().zip(columns(c)) {
                set(out, c, &x);
            }
        }
        support = joint.parent;
    }
}

/// A world derivative column `world` seen in `reference` for a frame at `o_m_f`. In `Local`
/// the rigid motion `column x quantity` of the frame itself is taken out, `column` being the
/// coordinate's world column and `quantity` the world twist or acceleration differentiated
/// (zero where the frame does not move with the coordinate).
fn express(
    o_m_f: &SE3,
    reference: ReferenceFrame,
    world: Motion,
    column: &Motion,
    quantity: &Motion,
) -> Motion {
    match reference {
        ReferenceFrame::World => world,
        ReferenceFrame::Local => o_m_f.act_inv_motion(&(world - column.cross_motion(quantity))),
        ReferenceFrame::LocalWorldAligned => at_point(&o_m_f.translation, &world),
    }
}

/// A world motion re-expressed at the point `p`, world axes kept.
fn at_point(p: &crate::Vector3, m: &Motion) -> Motion {
    Motion::new(m.linear - p.cross(&m.angular), m.angular)
}
