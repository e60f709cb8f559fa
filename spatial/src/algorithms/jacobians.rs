//! Joint and frame Jacobians in the world, local and local-world-aligned frames.

use nalgebra::Matrix6xX;

use super::frames::ReferenceFrame;
use super::input::{check_data, check_frame};
use super::kinematics::forward;
use crate::algebra::{Motion, SE3};
use crate::{Data, Error, Model, Result};

/// Computes placements and the world Jacobian columns of every joint: column `k` is the world
/// twist (at the world origin) that a unit velocity of coordinate `k` gives its body.
pub fn compute_joint_jacobians<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
) -> Result<&'d Matrix6xX<f64>> {
    forward(model, data, q, None, None)?;
    world_columns(model, data);
    Ok(&data.jacobian)
}

#[inline]
pub(crate) fn world_columns(model: &Model, data: &mut Data) {
    for (i, joint) in model.joints().iter().enumerate() {
        for k in 0..joint.nv() {
            let column = data.o_m_i[i].act_motion(&joint.kind.subspace_column(k)).to_vector();
            data.jacobian.set_column(joint.idx_v + k, &column);
        }
    }
}

/// The Jacobian of joint `joint`'s frame in `reference`, from the columns of the last
/// [`compute_joint_jacobians`]; `out` must be 6 x nv. Columns of joints that do not move it
/// are zero.
pub fn joint_jacobian(
    model: &Model,
    data: &Data,
    joint: usize,
    reference: ReferenceFrame,
    out: &mut Matrix6xX<f64>,
) -> Result<()> {
    check_data(model, data)?;
    if joint >= model.joints().len() {
        return Err(Error::UnknownJoint(format!("#{joint}")));
    }
    fill(model, data, Some(joint), &data.o_m_i[joint], reference, out)
}

/// The Jacobian of frame `frame` in `reference`, from the columns of the last
/// [`compute_joint_jacobians`] (and the joint placements it computed); `out` must be 6 x nv.
pub fn frame_jacobian(
    model: &Model,
    data: &Data,
    frame: usize,
    reference: ReferenceFrame,
    out: &mut Matrix6xX<f64>,
) -> Result<()> {
    check_data(model, data)?;
    check_frame(model, frame)?;
    let f = &model.frames()[frame];
    let o_m_f = f.parent_joint.map_or(f.placement, |j| data.o_m_i[j] * f.placement);
    fill(model, data, f.parent_joint, &o_m_f, reference, out)
}

/// Computes the joint Jacobians at `q` and then the Jacobian of frame `frame`.
///
/// ```
/// let model = spatial::urdf::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/hopper.urdf"), spatial::urdf::Root::FreeFlyer)?;
/// let mut data = spatial::Data::new(&model);
/// let mut q = vec![0.0; model.nq()];
/// spatial::neutral(&model, &mut q)?;
/// let foot = model.frame_index("foot")?;
/// let mut j = spatial::nalgebra::Matrix6xX::zeros(model.nv());
/// spatial::compute_frame_jacobian(&model, &mut data, &q, foot, spatial::ReferenceFrame::LocalWorldAligned, &mut j)?;
/// // Moving the base forward moves the foot forward at the same speed.
/// assert!((j[(0, 0)] - 1.0).abs() < 1e-12);
/// # Ok::<(), spatial::Error>(())
/// ```
pub fn compute_frame_jacobian(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    frame: usize,
    reference: ReferenceFrame,
    out: &mut Matrix6xX<f64>,
) -> Result<()> {
    check_data(model, data)?;
    compute_joint_jacobians(model, data, q)?;
    frame_jacobian(model, data, frame, reference, out)
}

/// Copies the world columns of the joints supporting `joint`, re-expressed in `reference` for a
/// frame placed at `o_m_f`.
fn fill(
    model: &Model,
    data: &Data,
    joint: Option<usize>,
    o_m_f: &SE3,
    reference: ReferenceFrame,
    out: &mut Matrix6xX<f64>,
) -> Result<()> {
    if out.ncols() != model.nv() {
        return Err(Error::Dimension {
            what: "Jacobian columns",
            expected: model.nv(),
            got: out.ncols(),
        });
    }
    out.as_mut_slice().fill(0.0);
    let mut support = joint;
    while let Some(j) = support {
        let joint = &model.joints()[j];
        for c in joint.idx_v..joint.idx_v + joint.nv() {
            let world = Motion::from_vector(&data.jacobian.column(c).into_owned());
            let expressed = match reference {
                ReferenceFrame::World => world,
                ReferenceFrame::Local => o_m_f.act_inv_motion(&world),
                ReferenceFrame::LocalWorldAligned => Motion::new(
                    world.linear - o_m_f.translation.cross(&world.angular),
                    world.angular,
                ),
            };
            out.set_column(c, &expressed.to_vector());
        }
        support = joint.parent;
    }
    Ok(())
}
