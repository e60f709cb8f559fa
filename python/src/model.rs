//! `Model` (a robot read from URDF) and `Data` (its workspace, with the results of the last
//! call), as Pinocchio splits them.

use std::path::PathBuf;

use numpy::PyArray1;
use numpy::PyArray2;
use pyo3::prelude::*;
use spatial::urdf::{self, Root};

use crate::convert::{error, input_error, matrix_out, vector_out};

/// A robot: its joints, bodies and frames, read from URDF. Immutable.
#[pyclass(frozen, module = "spatial_rs")]
pub struct Model {
    /// The library's model.
    pub inner: spatial::Model,
}

fn root(free_flyer: bool) -> Root {
    if free_flyer { Root::FreeFlyer } else { Root::Fixed }
}

#[pymethods]
impl Model {
    /// Reads a URDF file; `free_flyer=True` adds Pinocchio's `root_joint` (a free-flyer base),
    /// `False` welds the root link to the world. `pin.buildModelFromUrdf(path[, JointModelFreeFlyer()])`.
    #[staticmethod]
    #[pyo3(signature = (path, free_flyer = true))]
    fn from_urdf(path: PathBuf, free_flyer: bool) -> PyResult<Self> {
        let inner = urdf::from_path(&path, root(free_flyer)).map_err(error)?;
        Ok(Self { inner })
    }

    /// Reads URDF text. `pin.buildModelFromXML(text[, JointModelFreeFlyer()])`.
    #[staticmethod]
    #[pyo3(signature = (text, free_flyer = true))]
    fn from_urdf_string(text: &str, free_flyer: bool) -> PyResult<Self> {
        let inner = urdf::from_str(text, root(free_flyer)).map_err(error)?;
        Ok(Self { inner })
    }

    /// The robot's name (the URDF's `<robot name>`).
    #[getter]
    fn name(&self) -> &str {
        self.inner.name()
    }

    /// Size of the configuration q.
    #[getter]
    fn nq(&self) -> usize {
        self.inner.nq()
    }

    /// Size of the velocity v.
    #[getter]
    fn nv(&self) -> usize {
        self.inner.nv()
    }

    /// Names of the joints in model order (Pinocchio's `model.names[1:]`: no `universe`).
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.inner.joints().iter().map(|j| j.name.clone()).collect()
    }

    /// Names of the frames in model order (Pinocchio's frames without `universe`).
    #[getter]
    fn frame_names(&self) -> Vec<String> {
        self.inner.frames().iter().map(|f| f.name.clone()).collect()
    }

    /// Total mass of the bodies (kg).
    #[getter]
    fn total_mass(&self) -> f64 {
        self.inner.total_mass()
    }

    /// Gravity (m/s^2), world axes.
    #[getter]
    fn gravity<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector_out(py, self.inner.gravity().as_slice())
    }

    /// Lower position limit of each coordinate of q.
    #[getter]
    fn lower_position_limit<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector_out(py, &self.inner.lower_position_limit())
    }

    /// Upper position limit of each coordinate of q.
    #[getter]
    fn upper_position_limit<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector_out(py, &self.inner.upper_position_limit())
    }

    /// Index of the frame `name` (in [`Model::frame_names`]); a `SpatialError` if none has it.
    fn frame_index(&self, name: &str) -> PyResult<usize> {
        self.inner.frame_index(name).map_err(error)
    }

    /// A new workspace for this model. `model.createData()`.
    fn create_data(&self) -> Data {
        Data { inner: spatial::Data::new(&self.inner) }
    }

    fn __repr__(&self) -> String {
        format!(
            "Model('{}', nq={}, nv={}, joints={}, frames={})",
            self.inner.name(),
            self.inner.nq(),
            self.inner.nv(),
            self.inner.joints().len(),
            self.inner.frames().len()
        )
    }
}

impl Model {
    /// The frame index of `frame`, given as an index or a name.
    pub fn frame(&self, frame: &Bound<'_, PyAny>) -> PyResult<usize> {
        if let Ok(name) = frame.extract::<&str>() {
            return self.frame_index(name);
        }
        let index: usize = frame.extract().map_err(|_| {
            input_error(format!("frame must be a frame name or index, got {frame}"))
        })?;
        let count = self.inner.frames().len();
        if index >= count {
            return Err(input_error(format!(
                "frame index {index} is out of range: the model has {count} frames"
            )));
        }
        Ok(index)
    }
}

/// The workspace of a [`Model`]: preallocated buffers and the results of the last call.
#[pyclass(module = "spatial_rs")]
pub struct Data {
    /// The library's workspace.
    pub inner: spatial::Data,
}

/// Read-only views of `Data`'s results under Pinocchio's attribute names, as new arrays.
#[pymethods]
impl Data {
    /// The mass matrix of the last `crba`, full and symmetric. `data.M`.
    #[getter(M)]
    fn mass_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix_out(py, self.inner.mass_matrix())
    }

    /// Torques of the last `rnea`. `data.tau`.
    #[getter]
    fn tau<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector_out(py, self.inner.tau().as_slice())
    }

    /// Accelerations of the last `aba`. `data.ddq`.
    #[getter]
    fn ddq<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector_out(py, self.inner.ddq().as_slice())
    }

    /// Centre of mass of the last `center_of_mass` or `ccrba`. `data.com[0]`.
    #[getter]
    fn com<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector_out(py, self.inner.com().as_slice())
    }

    /// Centroidal momentum matrix of the last `ccrba`, 6 x nv. `data.Ag`.
    #[getter(Ag)]
    fn centroidal_map<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix_out(py, self.inner.centroidal_map())
    }

    /// Its time variation from the last `dccrba`, 6 x nv. `data.dAg`.
    #[getter(dAg)]
    fn centroidal_map_time_variation<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix_out(py, self.inner.centroidal_map_time_variation())
    }

    /// Kinetic energy of the last `kinetic_energy`. `data.kinetic_energy`.
    #[getter]
    fn kinetic_energy(&self) -> f64 {
        self.inner.kinetic_energy()
    }

    /// Potential energy of the last `potential_energy`. `data.potential_energy`.
    #[getter]
    fn potential_energy(&self) -> f64 {
        self.inner.potential_energy()
    }
}
