//! The joint-space mass matrix by the composite-rigid-body algorithm (RBDA 6.2).

use nalgebra::DMatrix;

use super::kinematics::{Frames, check_state, placements};
use crate::{Data, Force, JointKind, Model, Result};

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
        // The parent's composite inertia first: it is the chain that the next joints wait on.
        if let Some(p) = joint.parent {
            let (head, tail) = data.composite.split_at_mut(i);
            data.li_m_i[i].add_act_inertia(&tail[0], &mut head[p]);
        }
        for k in 0..joint.nv() {
            data.column_forces[joint.idx_v + k] = joint.kind.inertia_column(&data.composite[i], k);
        }
        write_blocks(
            m,
            nv,
            &joint.kind,
            joint.idx_v,
            subtree.start,
            &data.column_forces[subtree.clone()],
        );
        if joint.parent.is_some() {
            let x = &data.li_m_i[i];
            for force in &mut data.column_forces[subtree] {
                *force = x.act_force(force);
            }
        }
    }
}

/// Writes `S^T F` for the joint of kind `kind` whose coordinates start at `row`, over the
/// subtree columns `forces` (starting at column `start`): row block `row..row + nv` of M, and
/// the same numbers as column block `row`.
fn write_blocks(
    m: &mut [f64],
    nv: usize,
    kind: &JointKind,
    row: usize,
    start: usize,
    forces: &[Force],
) {
    let mut one = |project: &dyn Fn(&Force) -> f64| {
        for (k, f) in forces.iter().enumerate() {
            let value = project(f);
            m[(start + k) * nv + row] = value;
            m[row * nv + start + k] = value;
        }
    };
    match kind {
        JointKind::Revolute { axis } | JointKind::RevoluteUnbounded { axis } => {
            one(&|f| axis.dot(&f.angular))
        }
        JointKind::Prismatic { axis } => one(&|f| axis.dot(&f.linear)),
        JointKind::FreeFlyer => {
            for (k, f) in forces.iter().enumerate() {
                let col = (start + k) * nv + row;
                m[col..col + 3].copy_from_slice(f.linear.as_slice());
                m[col + 3..col + 6].copy_from_slice(f.angular.as_slice());
            }
            // The same numbers in rows `row..row + 6`, one contiguous run each. Inside the
            // joint's own block (its first six columns) only the lower triangle is written
            // again, so the block ends symmetric with the upper triangle's values.
            for r in 0..6 {
                let from = r + 1;
                let out =
                    &mut m[(row + r) * nv + start + from..(row + r) * nv + start + forces.len()];
                for (value, f) in out.iter_mut().zip(&forces[from..]) {
                    *value = if r < 3 { f.linear[r] } else { f.angular[r - 3] };
                }
            }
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
