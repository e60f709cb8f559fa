//! The joint-space mass matrix by the composite-rigid-body algorithm (RBDA 6.2).

use nalgebra::DMatrix;

use super::kinematics::{check_state, placements, Frames};
use crate::{Data, Model, Result};

/// The full symmetric joint-space mass matrix `M(q)`.
///
/// ```
/// let model = spatial::urdf::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../models/vehicle.urdf"), spatial::urdf::Root::FreeFlyer)?;
/// let mut data = spatial::Data::new(&model);
/// let mut q = vec![0.0; model.nq()];
/// spatial::neutral(&model, &mut q)?;
/// let m = spatial::crba(&model, &mut data, &q)?;
/// assert_eq!(m.shape(), (18, 18));
/// assert!((m[(0, 0)] - model.total_mass()).abs() < 1e-9); // the base moves all the mass
/// # Ok::<(), spatial::Error>(())
/// ```
pub fn crba<'d>(model: &Model, data: &'d mut Data, q: &[f64]) -> Result<&'d DMatrix<f64>> {
    check_state(model, data, q, None, None)?;
    placements(model, data, q, Frames::Local);
    composite_mass_matrix(model, data);
    Ok(&data.mass_matrix)
}

/// From the leaves in, as RBDA 6.2 with the columns of a subtree carried together: joint i's
/// own columns start as `F = Ic_i S_i` (`Ic_i` the composite inertia of its subtree); row block
/// i of M is `S_i^T F` over every column of the subtree; then the subtree's columns move to the
/// parent's frame, all at once, which keeps the work of the columns independent. Subtrees are
/// runs of v and supports come first, so this fills the upper triangle, which is then mirrored.
fn composite_mass_matrix(model: &Model, data: &mut Data) {
    let nv = model.nv();
    // Through the slice: nalgebra's element-wise fill is several times slower than a memset.
    let m = data.mass_matrix.as_mut_slice();
    m.fill(0.0);
    for (i, joint) in model.joints().iter().enumerate() {
        data.composite[i] = joint.inertia;
    }
    for (i, joint) in model.joints().iter().enumerate().rev() {
        let subtree = model.subtree_dofs(i);
        for k in 0..joint.nv() {
            data.column_forces[joint.idx_v + k] = joint.kind.inertia_column(&data.composite[i], k);
        }
        let rows = joint.idx_v..joint.idx_v + joint.nv();
        joint.kind.project_forces(&data.column_forces[subtree.clone()], |k, values| {
            let col = subtree.start + k;
            m[col * nv + rows.start..col * nv + rows.end].copy_from_slice(values);
        });
        if let Some(p) = joint.parent {
            let x = &data.li_m_i[i];
            for force in &mut data.column_forces[subtree] {
                *force = x.act_force(force);
            }
            let carried = x.act_inertia(&data.composite[i]);
            data.composite[p] += carried;
        }
    }
    data.mass_matrix.fill_lower_triangle_with_upper_triangle();
}
