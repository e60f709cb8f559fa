//! Frames: world placements, twists and classical accelerations of named frames.

use super::input::{check_data, check_frame};
use crate::algebra::{Motion, SE3};
use crate::{Data, Model, Result};

/// The frame in which a twist, an acceleration or a Jacobian is expressed, as Pinocchio
/// defines it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReferenceFrame {
    /// World axes, about the world origin.
    World,
    /// The frame's own axes, at the frame's origin.
    Local,
    /// World axes, at the frame's origin.
    LocalWorldAligned,
}

/// Computes the world placement of every frame from the joint placements of the last forward
/// kinematics.
pub fn update_frame_placements(model: &Model, data: &mut Data) -> Result<()> {
    check_data(model, data)?;
    for (k, frame) in model.frames().iter().enumerate() {
        data.o_m_f[k] = match frame.parent_joint {
            Some(j) => data.o_m_i[j] * frame.placement,
            None => frame.placement,
        };
    }
    Ok(())
}

/// World placement of one frame, from the joint placements of the last forward kinematics.
pub fn frame_placement(model: &Model, data: &Data, frame: usize) -> Result<SE3> {
    check_data(model, data)?;
    check_frame(model, frame)?;
    let f = &model.frames()[frame];
    Ok(f.parent_joint.map_or(f.placement, |j| data.o_m_i[j] * f.placement))
}

/// Twist of a frame in `reference`, after forward kinematics with velocity.
pub fn frame_velocity(
    model: &Model,
    data: &Data,
    frame: usize,
    reference: ReferenceFrame,
) -> Result<Motion> {
    check_data(model, data)?;
    let (local, _) = frame_motions(model, data, frame)?;
    express(model, data, frame, reference, local)
}

/// Classical acceleration of a frame in `reference` (the linear part is the acceleration of
/// the frame's origin, not the spatial one), after forward kinematics with acceleration.
pub fn frame_classical_acceleration(
    model: &Model,
    data: &Data,
    frame: usize,
    reference: ReferenceFrame,
) -> Result<Motion> {
    check_data(model, data)?;
    let (v, a) = frame_motions(model, data, frame)?;
    let (v, mut a) =
        (express(model, data, frame, reference, v)?, express(model, data, frame, reference, a)?);
    a.linear += v.angular.cross(&v.linear);
    Ok(a)
}

/// The frame's twist and spatial acceleration in its own frame.
fn frame_motions(model: &Model, data: &Data, frame: usize) -> Result<(Motion, Motion)> {
    check_frame(model, frame)?;
    let f = &model.frames()[frame];
    Ok(match f.parent_joint {
        Some(j) => (f.placement.act_inv_motion(&data.v[j]), f.placement.act_inv_motion(&data.a[j])),
        None => (Motion::zero(), Motion::zero()),
    })
}

/// Re-expresses a motion given in the frame's own axes at its origin.
fn express(
    model: &Model,
    data: &Data,
    frame: usize,
    reference: ReferenceFrame,
    local: Motion,
) -> Result<Motion> {
    let o_m_f = frame_placement(model, data, frame)?;
    Ok(match reference {
        ReferenceFrame::Local => local,
        ReferenceFrame::World => o_m_f.act_motion(&local),
        ReferenceFrame::LocalWorldAligned => {
            Motion::new(o_m_f.rotation * local.linear, o_m_f.rotation * local.angular)
        }
    })
}
