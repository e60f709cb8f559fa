//! Solving with the mass matrix: a factorisation `M = L^T D L` that keeps the tree's sparsity
//! (RBDA 6.5, "LTDL"), and the inverse mass matrix built from it.

use super::input::{check_data, check_vector};
use crate::{Data, Error, Model, Result};

/// Factorises the mass matrix of the last [`crba`](crate::crba) as `L^T D L`, where `L` is
/// unit lower triangular with non-zeros only between a degree of freedom and its ancestors.
pub fn cholesky_decompose(model: &Model, data: &mut Data) -> Result<()> {
    check_data(model, data)?;
    let parent = model.dof_parent();
    let h = &mut data.mass_factor;
    h.copy_from(&data.mass_matrix);
    for k in (0..model.nv()).rev() {
        if h[(k, k)].is_nan() || h[(k, k)] <= 0.0 {
            let joint = model.joint_of_dof(k).map_or_else(String::new, |j| j.name.clone());
            return Err(Error::NotPositiveDefinite { index: k, joint });
        }
        let mut i = parent[k];
        while let Some(ii) = i {
            let a = h[(k, ii)] / h[(k, k)];
            let mut j = Some(ii);
            while let Some(jj) = j {
                h[(ii, jj)] -= a * h[(k, jj)];
                j = parent[jj];
            }
            h[(k, ii)] = a;
            i = parent[ii];
        }
    }
    Ok(())
}

/// Solves `M x = b` in place with the factors of the last [`cholesky_decompose`].
pub fn cholesky_solve(model: &Model, data: &Data, b: &mut [f64]) -> Result<()> {
    check_data(model, data)?;
    check_vector("b", model.nv(), b)?;
    let (parent, l) = (model.dof_parent(), &data.mass_factor);
    for i in (0..model.nv()).rev() {
        let mut j = parent[i];
        while let Some(jj) = j {
            b[jj] -= l[(i, jj)] * b[i];
            j = parent[jj];
        }
    }
    for (i, x) in b.iter_mut().enumerate() {
        *x /= l[(i, i)];
    }
    for i in 0..model.nv() {
        let mut j = parent[i];
        while let Some(jj) = j {
            b[i] -= l[(i, jj)] * b[jj];
            j = parent[jj];
        }
    }
    Ok(())
}

/// The inverse of the mass matrix of the last [`crba`](crate::crba), from its factors.
pub fn mass_matrix_inverse<'d>(
    model: &Model,
    data: &'d mut Data,
) -> Result<&'d nalgebra::DMatrix<f64>> {
    check_data(model, data)?;
    cholesky_decompose(model, data)?;
    let mut inverse = std::mem::replace(&mut data.mass_inverse, nalgebra::DMatrix::zeros(0, 0));
    inverse.fill_with_identity();
    let result = inverse
        .column_iter_mut()
        .try_for_each(|mut col| cholesky_solve(model, data, col.as_mut_slice()));
    data.mass_inverse = inverse;
    result.map(|()| &data.mass_inverse)
}

/// Replaces each row `r` of `x` (n x nv, n >= nv) by `M^-1 r`, i.e. `x` by `x M^-1` (M is
/// symmetric), with the factors `factor` of [`cholesky_decompose`], where the first nv rows
/// of `x` are the identity: they become the lower triangle of `M^-1` (its strict upper
/// triangle is left at zero). The solve of [`cholesky_solve`] on all rows at once: each of
/// its steps on one coordinate becomes a step on a column of `x`, which is contiguous. In the
/// identity rows, column i holds non-zeros only in the rows of i's subtree after the first
/// pass, and only the rows from i down are wanted after the second.
pub(crate) fn solve_rows(
    model: &Model,
    factor: &nalgebra::DMatrix<f64>,
    x: &mut nalgebra::DMatrix<f64>,
) {
    let (n, nv, parent) = (x.nrows(), model.nv(), model.dof_parent());
    let columns = x.as_mut_slice();
    for (j, joint) in model.joints().iter().enumerate().rev() {
        let subtree_end = model.subtree_dofs(j).end;
        for i in (joint.idx_v..joint.idx_v + joint.nv()).rev() {
            let mut ancestor = parent[i];
            while let Some(a) = ancestor {
                let l = factor[(i, a)];
                subtract_column(columns, n, a, i, l, i..subtree_end);
                subtract_column(columns, n, a, i, l, nv..n);
                ancestor = parent[a];
            }
        }
    }
    for (i, column) in columns.chunks_exact_mut(n).enumerate() {
        // A product by the reciprocal: a division per entry was a fifth of ABA's derivatives.
        let d_inv = 1.0 / factor[(i, i)];
        column.iter_mut().for_each(|v| *v *= d_inv);
    }
    for i in 0..nv {
        let mut ancestor = parent[i];
        while let Some(a) = ancestor {
            subtract_column(columns, n, i, a, factor[(i, a)], i..n);
            ancestor = parent[a];
        }
    }
}

/// Rows `rows` of column `a` -= `l` times those of column `b` (`a != b`), in the column-major
/// `columns` of `n` rows.
fn subtract_column(
    columns: &mut [f64],
    n: usize,
    a: usize,
    b: usize,
    l: f64,
    rows: std::ops::Range<usize>,
) {
    let (target, source) = if a < b {
        let (head, tail) = columns.split_at_mut(b * n);
        (&mut head[a * n..a * n + n], &tail[..n])
    } else {
        let (head, tail) = columns.split_at_mut(a * n);
        (&mut tail[..n], &head[b * n..b * n + n])
    };
    target[rows.clone()].iter_mut().zip(&source[rows]).for_each(|(t, s)| *t -= l * s);
}
