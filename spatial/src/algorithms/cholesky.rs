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
/// pass, and only the rows from i down are wanted after the second. Elsewhere each column
/// gathers what the steps of the others bring it, up to four columns in one sweep: the
/// stores of one sweep per term had bounded the solve (a third of ABA's derivatives on Talos).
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
                subtract_column(columns, n, a, i, factor[(i, a)], i..subtree_end);
                ancestor = parent[a];
            }
            // The other rows gather from the descendants (the rest of the subtree), whose
            // columns are complete, four at a time as in the second pass.
            let (head, done) = columns.split_at_mut((i + 1) * n);
            let target = &mut head[i * n + nv..i * n + n];
            let column = |d: usize| &done[(d - i - 1) * n + nv..(d - i - 1) * n + n];
            let mut d = i + 1;
            while d + 4 <= subtree_end {
                let l =
                    [factor[(d, i)], factor[(d + 1, i)], factor[(d + 2, i)], factor[(d + 3, i)]];
                gather_four(target, [column(d), column(d + 1), column(d + 2), column(d + 3)], l);
                d += 4;
            }
            for d in d..subtree_end {
                let l = factor[(d, i)];
                target.iter_mut().zip(column(d)).for_each(|(t, s)| *t -= l * s);
            }
        }
    }
    for (i, column) in columns.chunks_exact_mut(n).enumerate() {
        // A product by the reciprocal: a division per entry was a fifth of ABA's derivatives.
        let d_inv = 1.0 / factor[(i, i)];
        column.iter_mut().for_each(|v| *v *= d_inv);
    }
    // The second pass gathers into column i from its ancestors' final columns, four at a time:
    // a quarter of the stores of one subtraction per ancestor.
    for i in 0..nv {
        let (done, rest) = columns.split_at_mut(i * n);
        let target = &mut rest[..n];
        let column = |a: usize| &done[a * n..a * n + n];
        let (mut group, mut len) = ([(0, 0.0); 4], 0);
        let mut ancestor = parent[i];
        while let Some(a) = ancestor {
            group[len] = (a, factor[(i, a)]);
            len += 1;
            if len == 4 {
                let [(a0, l0), (a1, l1), (a2, l2), (a3, l3)] = group;
                let sources =
                    [&column(a0)[i..], &column(a1)[i..], &column(a2)[i..], &column(a3)[i..]];
                gather_four(&mut target[i..], sources, [l0, l1, l2, l3]);
                len = 0;
            }
            ancestor = parent[a];
        }
        for &(a, l) in &group[..len] {
            target[i..].iter_mut().zip(&column(a)[i..]).for_each(|(t, s)| *t -= l * s);
        }
    }
}

/// `target -= l[0] sources[0] + ... + l[3] sources[3]`, entry by entry.
fn gather_four(target: &mut [f64], sources: [&[f64]; 4], l: [f64; 4]) {
    let [s0, s1, s2, s3] = sources;
    let pairs = s0.iter().zip(s1).zip(s2.iter().zip(s3));
    for (t, ((a, b), (c, d))) in target.iter_mut().zip(pairs) {
        *t -= (l[0] * a + l[1] * b) + (l[2] * c + l[3] * d);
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
