//! The joint-space mass matrix by the composite-rigid-body algorithm (RBDA 6.2).

use nalgebra::DMatrix;

use super::kinematics::{Frames, check_state, placements};
use crate::{Data, Model, Result};

/// The full symmetric joint-space mass matrix `M(q)`.
///
/// ```
/// let model = spatial::urdf::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/hopper.urdf"), spatial::urdf::Root::FreeFlyer)?;
/// let mut data = spatial::Data::new(&model);
/// let mut q = vec![0.0; model.nq()];
/// spatial::neutral(&model, &mut q)?;
/// let m = spatial::crba(&model, &mut data, &q)?;
/// assert_eq!(m.shape(), (8, 8)); // six base coordinates, hip and knee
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
/// i of M is `S_i^T F` over every column of the subtree, and column block i its transpose;
/// then the subtree's columns move to the parent's frame, all at once, which keeps the work of
/// the columns independent.
///
/// That writes every entry but the structural zeros (pairs of degrees of freedom neither of
/// which supports the other), which stay zero from the last call on a model of the same
/// pattern: the matrix is cleared only when the pattern changes. Writing the lower triangle
/// as it goes, rather than mirroring the whole upper one after, skips those zeros too; for
/// Talos's 50 x 50 the clearing and the mirror were 14 % of the call.
pub(crate) fn composite_mass_matrix(model: &Model, data: &mut Data) {
    let nv = model.nv();
    // Through the slice: nalgebra's element-wise fill is several times slower than a memset.
    let m = data.mass_matrix.as_mut_slice();
    if data.mass_matrix_pattern != model.dof_parent() {
        m.fill(0.0);
        data.mass_matrix_pattern.clear();
        data.mass_matrix_pattern.extend_from_slice(model.dof_parent());
    }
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
            // The same numbers in row `col`. Inside the joint's own block a later column
            // overwrites what an earlier one wrote across the diagonal, so the block ends
            // symmetric with the upper triangle's values.
            for (row, &value) in rows.clone().zip(values) {
                m[row * nv + col] = value;
            }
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
}

#[cfg(test)]
mod tests {
    use crate::{
        Data, Inertia, JointKind, JointLimits, Matrix3, Model, ModelBuilder, SE3, Vector3,
    };

    /// Three hinges with a body each: a chain (`parents` 0, 1) or a fork (0, 0).
    fn three_hinges(second_parent: usize) -> Model {
        let mut b = ModelBuilder::new("hinges");
        let hinge = JointKind::Revolute { axis: Vector3::y() };
        let offset = SE3::from_translation(Vector3::new(0.0, 0.0, -0.5));
        let body = Inertia::new(1.0, Vector3::new(0.1, 0.0, -0.25), Matrix3::identity() * 1e-2);
        let mut joints = Vec::new();
        for (k, parent) in [None, Some(0), Some(second_parent)].into_iter().enumerate() {
            let j = b
                .add_joint(
                    parent.map(|p| joints[p]),
                    &format!("j{k}"),
                    hinge,
                    offset,
                    JointLimits::default(),
                )
                .unwrap();
            b.add_body(Some(j), &format!("b{k}"), SE3::identity(), body).unwrap();
            joints.push(j);
        }
        b.build().unwrap()
    }

    #[test]
    fn a_workspace_reused_on_another_pattern_keeps_no_stale_entries() {
        let (chain, fork) = (three_hinges(1), three_hinges(0));
        assert_ne!(chain.dof_parent(), fork.dof_parent());
        let q = [0.3, -0.4, 0.5];
        let mut fresh = Data::new(&fork);
        let expected = super::crba(&fork, &mut fresh, &q).unwrap().clone();
        assert_eq!(expected[(1, 2)], 0.0, "the fork's two branches do not couple");
        // The chain's M has (1, 2) non-zero; the same workspace then serves the fork.
        let mut shared = Data::new(&chain);
        assert_ne!(super::crba(&chain, &mut shared, &q).unwrap()[(1, 2)], 0.0);
        assert_eq!(super::crba(&fork, &mut shared, &q).unwrap(), &expected);
        assert_eq!(
            super::crba(&chain, &mut shared, &q).unwrap(),
            super::crba(&chain, &mut Data::new(&chain), &q).unwrap()
        );
    }
}
