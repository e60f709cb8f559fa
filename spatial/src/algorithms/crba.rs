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

/// From the leaves in: the composite inertia `Ic_i` of each subtree; for each degree of
/// freedom of joint i, the force `F = Ic_i S_i` carried up the chain of ancestors j gives
/// `M[j, i] = S_j^T F`. Ancestors come first in v, so these entries fill the upper triangle,
/// which is then mirrored.
fn composite_mass_matrix(model: &Model, data: &mut Data) {
    let joints = model.joints();
    let nv = model.nv();
    // Through the slice: nalgebra's element-wise fill is several times slower than a memset.
    let m = data.mass_matrix.as_mut_slice();
    m.fill(0.0);
    for (i, joint) in joints.iter().enumerate() {
        data.composite[i] = joint.inertia;
    }
    for (i, joint) in joints.iter().enumerate().rev() {
        for k in 0..joint.nv() {
            let col = joint.idx_v + k;
            let column = &mut m[col * nv..(col + 1) * nv];
            let mut force = joint.kind.inertia_column(&data.composite[i], k);
            let mut j = i;
            loop {
                let ancestor = &joints[j];
                ancestor.kind.project_force(&force, &mut column[ancestor.idx_v..ancestor.idx_v + ancestor.nv()]);
                let Some(p) = ancestor.parent else { break };
                force = data.li_m_i[j].act_force(&force);
                j = p;
            }
        }
        if let Some(p) = joint.parent {
            let carried = data.li_m_i[i].act_inertia(&data.composite[i]);
            data.composite[p] += carried;
        }
    }
    data.mass_matrix.fill_lower_triangle_with_upper_triangle();
}
