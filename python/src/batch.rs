//! `spatial_rs.batch`: one algorithm over many states (one per row) in one call, computed in
//! Rust across threads with the GIL released. Each worker thread takes contiguous blocks of
//! rows, with one `Data` (or, for ABA, one `spatial::BatchData`) per block; an error names a bad
//! row (the first of its block).

use numpy::ndarray::Array;
use numpy::{IntoPyArray, PyArrayDyn, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;
use rayon::prelude::*;
use std::ops::Range;

use spatial::{BatchData, Data, Model as Tree};

use crate::convert::{input_error, rows, slice};
use crate::model::Model;

/// Blocks per thread: a few, so that a slow block does not keep the others waiting.
const BLOCKS_PER_THREAD: usize = 4;

/// The inputs of a batch: row-major (N, width) arrays with the same N.
struct Rows<'a> {
    count: usize,
    arrays: Vec<(&'a [f64], usize)>,
}

impl<'a> Rows<'a> {
    /// Checks that every array has `width` columns and the same number of rows as the first.
    fn new(arrays: &'a [(PyReadonlyArray2<'_, f64>, &str, usize)]) -> PyResult<Self> {
        let count = arrays[0].0.shape()[0];
        for (array, what, width) in arrays {
            let shape = array.shape();
            if shape != [count, *width] {
                return Err(input_error(format!(
                    "{what} has shape {shape:?}, but the batch needs ({count}, {width})"
                )));
            }
        }
        Ok(Self { count, arrays: arrays.iter().map(|(a, _, w)| (slice(a), *w)).collect() })
    }

    /// Row `i` of input `k`.
    fn row(&self, k: usize, i: usize) -> &'a [f64] {
        self.block(k, i..i + 1)
    }

    /// Rows `rows` of input `k`, one after the other.
    fn block(&self, k: usize, rows: Range<usize>) -> &'a [f64] {
        let (values, width) = self.arrays[k];
        &values[rows.start * width..rows.end * width]
    }
}

/// Runs `kernel(model, rows, out)` over blocks of consecutive rows, writing `width` outputs per
/// row, on `threads` threads (all cores when None), with the GIL released.
fn run<K>(
    py: Python<'_>,
    model: &Tree,
    count: usize,
    width: usize,
    threads: Option<usize>,
    kernel: K,
) -> PyResult<Vec<f64>>
where
    K: Fn(&Tree, Range<usize>, &mut [f64]) -> Result<(), String> + Sync,
{
    let mut out = vec![0.0; count * width];
    let mut work = |pool_threads: usize| {
        let block = count.div_ceil(pool_threads * BLOCKS_PER_THREAD).max(1);
        out.par_chunks_mut(block * width.max(1)).enumerate().try_for_each(|(b, chunk)| {
            let first = b * block;
            kernel(model, first..first + chunk.len() / width.max(1), chunk)
        })
    };
    let result = py.detach(|| match threads {
        None => Ok(work(rayon::current_num_threads())),
        Some(0) => Err("threads must be at least 1".to_string()),
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map(|pool| pool.install(|| work(n)))
            .map_err(|e| format!("cannot start {n} threads: {e}")),
    });
    result.and_then(|r| r).map_err(input_error)?;
    Ok(out)
}

/// A block kernel that runs `kernel(model, data, row, out)` on each row of the block, with one
/// `Data` for the block; an error names its row.
fn each_row<K>(kernel: K) -> impl Fn(&Tree, Range<usize>, &mut [f64]) -> Result<(), String> + Sync
where
    K: Fn(&Tree, &mut Data, usize, &mut [f64]) -> spatial::Result<()> + Sync,
{
    move |model, rows, out| {
        let mut data = Data::new(model);
        let width = out.len() / rows.len().max(1);
        for (i, row_out) in rows.zip(out.chunks_mut(width.max(1))) {
            kernel(model, &mut data, i, row_out).map_err(|e| format!("row {i}: {e}"))?;
        }
        Ok(())
    }
}

/// `values` as an array of `shape`.
fn shaped<'py>(py: Python<'py>, values: Vec<f64>, shape: &[usize]) -> Bound<'py, PyArrayDyn<f64>> {
    Array::from_shape_vec(shape, values).expect("the batch filled every row").into_pyarray(py)
}

/// Inverse dynamics for each row of Q (N, nq), V and A (N, nv): torques (N, nv).
#[pyfunction]
#[pyo3(signature = (model, q, v, a, threads = None))]
pub fn rnea<'py>(
    py: Python<'py>,
    model: &Model,
    q: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    a: &Bound<'py, PyAny>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let m = &model.inner;
    let (nq, nv) = (m.nq(), m.nv());
    let inputs = [(rows(q, "Q")?, "Q", nq), (rows(v, "V")?, "V", nv), (rows(a, "A")?, "A", nv)];
    let r = Rows::new(&inputs)?;
    let out = run(
        py,
        m,
        r.count,
        nv,
        threads,
        each_row(|m, d, i, out| {
            let tau = spatial::rnea(m, d, r.row(0, i), r.row(1, i), r.row(2, i))?;
            out.copy_from_slice(tau.as_slice());
            Ok(())
        }),
    )?;
    Ok(shaped(py, out, &[r.count, nv]))
}

/// Forward dynamics for each row of Q (N, nq), V and TAU (N, nv): accelerations (N, nv).
#[pyfunction]
#[pyo3(signature = (model, q, v, tau, threads = None))]
pub fn aba<'py>(
    py: Python<'py>,
    model: &Model,
    q: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    tau: &Bound<'py, PyAny>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let m = &model.inner;
    let (nq, nv) = (m.nq(), m.nv());
    let inputs =
        [(rows(q, "Q")?, "Q", nq), (rows(v, "V")?, "V", nv), (rows(tau, "TAU")?, "TAU", nv)];
    let r = Rows::new(&inputs)?;
    // spatial's batch ABA: four rows at a time in the lanes of one vector register.
    let out = run(py, m, r.count, nv, threads, |m, rows, out| {
        let first = rows.start;
        let (q, v, tau) = (r.block(0, rows.clone()), r.block(1, rows.clone()), r.block(2, rows));
        spatial::aba_batch(m, &mut BatchData::new(m), q, v, tau, out).map_err(|e| match e {
            spatial::Error::Row { row, error } => format!("row {}: {error}", first + row),
            other => other.to_string(),
        })
    })?;
    Ok(shaped(py, out, &[r.count, nv]))
}

/// The mass matrix for each row of Q (N, nq): (N, nv, nv), each full and symmetric.
#[pyfunction]
#[pyo3(signature = (model, q, threads = None))]
pub fn crba<'py>(
    py: Python<'py>,
    model: &Model,
    q: &Bound<'py, PyAny>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let m = &model.inner;
    let (nq, nv) = (m.nq(), m.nv());
    let inputs = [(rows(q, "Q")?, "Q", nq)];
    let r = Rows::new(&inputs)?;
    let out = run(
        py,
        m,
        r.count,
        nv * nv,
        threads,
        each_row(|m, d, i, out| {
            // Symmetric, so its column-major storage is also its row-major layout.
            out.copy_from_slice(spatial::crba(m, d, r.row(0, i))?.as_slice());
            Ok(())
        }),
    )?;
    Ok(shaped(py, out, &[r.count, nv, nv]))
}

/// World placements (N, len(frames), 4, 4) of the given frames (indices or names) for each row
/// of Q (N, nq).
#[pyfunction]
#[pyo3(signature = (model, q, frames, threads = None))]
pub fn forward_kinematics_frames<'py>(
    py: Python<'py>,
    model: &Model,
    q: &Bound<'py, PyAny>,
    frames: Vec<Bound<'py, PyAny>>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let ids = frames.iter().map(|f| model.frame(f)).collect::<PyResult<Vec<_>>>()?;
    let m = &model.inner;
    let inputs = [(rows(q, "Q")?, "Q", m.nq())];
    let r = Rows::new(&inputs)?;
    let out = run(
        py,
        m,
        r.count,
        16 * ids.len(),
        threads,
        each_row(|m, d, i, out| {
            spatial::forward_kinematics(m, d, r.row(0, i))?;
            for (&id, block) in ids.iter().zip(out.chunks_exact_mut(16)) {
                let h = spatial::frame_placement(m, d, id)?.to_homogeneous();
                // Row-major 4 x 4.
                block.copy_from_slice(h.transpose().as_slice());
            }
            Ok(())
        }),
    )?;
    Ok(shaped(py, out, &[r.count, ids.len(), 4, 4]))
}
