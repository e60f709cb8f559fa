//! numpy arrays in and out, and the library's errors as Python exceptions.
//!
//! Inputs must be float64 numpy arrays of the right number of dimensions, C-contiguous; lengths,
//! NaNs and unit quaternions are checked by `spatial` itself, so its messages reach Python
//! unchanged. Outputs are new float64 arrays, matrices C-contiguous as Pinocchio returns them.

use numpy::ndarray::{Array2, Dimension, Ix1, Ix2};
use numpy::{
    IntoPyArray, PyArray, PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray, PyUntypedArray,
    PyUntypedArrayMethods,
};
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use spatial::nalgebra::{Dim, Matrix, RawStorage};

create_exception!(
    spatial_rs,
    SpatialError,
    PyValueError,
    "A wrong input or model: the message names the culprit (a ValueError)."
);

/// The library's error as a [`SpatialError`] carrying its message.
pub fn error(e: spatial::Error) -> PyErr {
    SpatialError::new_err(e.to_string())
}

/// A [`SpatialError`] with a message of this package (about an array's type or layout).
pub fn input_error(message: String) -> PyErr {
    SpatialError::new_err(message)
}

/// `obj` as a read-only float64 array of dimension `D`, C-contiguous; `what` names it in errors.
pub fn array<'py, D: Dimension>(
    obj: &Bound<'py, PyAny>,
    what: &str,
) -> PyResult<PyReadonlyArray<'py, f64, D>> {
    let ndim = D::NDIM.unwrap_or(0);
    let Ok(typed) = obj.cast::<PyArray<f64, D>>() else {
        return Err(input_error(match obj.cast::<PyUntypedArray>() {
            Ok(a) => format!(
                "{what} must be a {ndim}-d float64 numpy array, got a {}-d {} array of shape {:?}",
                a.ndim(),
                a.dtype(),
                a.shape()
            ),
            Err(_) => format!(
                "{what} must be a {ndim}-d float64 numpy array, got {}",
                obj.get_type().name()?
            ),
        }));
    };
    if !typed.is_c_contiguous() {
        return Err(input_error(format!(
            "{what} is not C-contiguous: pass numpy.ascontiguousarray({what})"
        )));
    }
    Ok(typed.readonly())
}

/// A 1-d input array; [`slice`] gives its values.
pub fn vector<'py>(
    obj: &Bound<'py, PyAny>,
    what: &str,
) -> PyResult<PyReadonlyArray<'py, f64, Ix1>> {
    array::<Ix1>(obj, what)
}

/// A 2-d input array (one state per row); [`slice`] gives its values row after row.
pub fn rows<'py>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<PyReadonlyArray<'py, f64, Ix2>> {
    array::<Ix2>(obj, what)
}

/// The values of an array checked by [`array`] (always contiguous).
pub fn slice<'a, D: Dimension>(a: &'a PyReadonlyArray<'_, f64, D>) -> &'a [f64] {
    a.as_slice().expect("array() accepts only C-contiguous arrays")
}

/// A new 1-d array holding `values`.
pub fn vector_out<'py>(py: Python<'py>, values: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, values)
}

/// A new C-contiguous 2-d array holding the nalgebra matrix `m`.
pub fn matrix_out<'py, R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
    py: Python<'py>,
    m: &Matrix<f64, R, C, S>,
) -> Bound<'py, PyArray2<f64>> {
    Array2::from_shape_fn(m.shape(), |(i, j)| m[(i, j)]).into_pyarray(py)
}

/// The 4 x 4 homogeneous matrix of a placement, C-contiguous.
pub fn placement_out<'py>(py: Python<'py>, m: &spatial::SE3) -> Bound<'py, PyArray2<f64>> {
    matrix_out(py, &m.to_homogeneous())
}
