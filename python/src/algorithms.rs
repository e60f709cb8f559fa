//! The library's algorithms as Pinocchio-style functions `f(model, data, q, ...)`: each checks
//! its inputs, runs in Rust and returns new numpy arrays.

use std::time::{SystemTime, UNIX_EPOCH};

use numpy::{PyArray1, PyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;
use rand::SeedableRng;
use rand::rngs::SmallRng;
use spatial::{Force, ReferenceFrame as Reference, Vector3};

use crate::convert::{
    error, input_error, matrix_out, placement_out, rows, slice, vector, vector_out,
};
use crate::model::{Data, Model};

type Vector<'py> = Bound<'py, PyArray1<f64>>;
type Matrix<'py> = Bound<'py, PyArray2<f64>>;

/// The frame a Jacobian is expressed in, as Pinocchio's `pin.ReferenceFrame`.
#[pyclass(eq, eq_int, hash, frozen, from_py_object, module = "spatial_rs")]
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
#[allow(clippy::upper_case_acronyms, non_camel_case_types)]
pub enum ReferenceFrame {
    /// World axes, about the world origin.
    WORLD,
    /// The frame's own axes, at its origin.
    LOCAL,
    /// World axes, at the frame's origin.
    LOCAL_WORLD_ALIGNED,
}

impl From<ReferenceFrame> for Reference {
    fn from(r: ReferenceFrame) -> Self {
        match r {
            ReferenceFrame::WORLD => Reference::World,
            ReferenceFrame::LOCAL => Reference::Local,
            ReferenceFrame::LOCAL_WORLD_ALIGNED => Reference::LocalWorldAligned,
        }
    }
}

/// External forces from an (njoints, 6) array: per joint (no universe) the force then the
/// moment, in that joint's frame, as Pinocchio's `fext[1:]`.
fn forces(model: &Model, fext: &Bound<'_, PyAny>) -> PyResult<Vec<Force>> {
    let array = rows(fext, "fext")?;
    let n = model.inner.joints().len();
    if array.shape() != [n, 6] {
        return Err(input_error(format!(
            "fext has shape {:?}, but the model needs ({n}, 6): one (force, moment) per joint",
            array.shape()
        )));
    }
    Ok(slice(&array)
        .chunks_exact(6)
        .map(|f| Force {
            linear: Vector3::new(f[0], f[1], f[2]),
            angular: Vector3::new(f[3], f[4], f[5]),
        })
        .collect())
}

/// The neutral configuration. `pin.neutral(model)`.
#[pyfunction]
pub fn neutral<'py>(py: Python<'py>, model: &Model) -> PyResult<Vector<'py>> {
    let mut q = vec![0.0; model.inner.nq()];
    spatial::neutral(&model.inner, &mut q).map_err(error)?;
    Ok(vector_out(py, &q))
}

/// A random configuration within the limits (an unbounded coordinate in [-1, 1]), drawn from
/// `seed` (from the clock when None). `pin.randomConfiguration(model)`.
#[pyfunction]
#[pyo3(signature = (model, seed = None))]
pub fn random_configuration<'py>(
    py: Python<'py>,
    model: &Model,
    seed: Option<u64>,
) -> PyResult<Vector<'py>> {
    let seed = seed.unwrap_or_else(|| {
        SystemTime::now().duration_since(UNIX_EPOCH).map_or(0, |d| d.as_nanos() as u64)
    });
    let mut q = vec![0.0; model.inner.nq()];
    spatial::random_configuration(&model.inner, &mut SmallRng::seed_from_u64(seed), &mut q)
        .map_err(error)?;
    Ok(vector_out(py, &q))
}

/// The configuration reached from q along v in unit time. `pin.integrate(model, q, v)`.
#[pyfunction]
pub fn integrate<'py>(
    py: Python<'py>,
    model: &Model,
    q: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
) -> PyResult<Vector<'py>> {
    let (q, v) = (vector(q, "q")?, vector(v, "v")?);
    let mut out = vec![0.0; model.inner.nq()];
    spatial::integrate(&model.inner, slice(&q), slice(&v), &mut out).map_err(error)?;
    Ok(vector_out(py, &out))
}

/// The velocity that takes q0 to q1 in unit time. `pin.difference(model, q0, q1)`.
#[pyfunction]
pub fn difference<'py>(
    py: Python<'py>,
    model: &Model,
    q0: &Bound<'py, PyAny>,
    q1: &Bound<'py, PyAny>,
) -> PyResult<Vector<'py>> {
    let (q0, q1) = (vector(q0, "q0")?, vector(q1, "q1")?);
    let mut out = vec![0.0; model.inner.nv()];
    spatial::difference(&model.inner, slice(&q0), slice(&q1), &mut out).map_err(error)?;
    Ok(vector_out(py, &out))
}

/// Joint placements (and velocities, accelerations when v, a are given) into `data`.
/// `pin.forwardKinematics(model, data, q[, v[, a]])` followed by `pin.updateFramePlacements`.
#[pyfunction]
#[pyo3(signature = (model, data, q, v = None, a = None))]
pub fn forward_kinematics(
    model: &Model,
    data: &mut Data,
    q: &Bound<'_, PyAny>,
    v: Option<&Bound<'_, PyAny>>,
    a: Option<&Bound<'_, PyAny>>,
) -> PyResult<()> {
    let (m, d, q) = (&model.inner, &mut data.inner, vector(q, "q")?);
    let result = match (v.map(|v| vector(v, "v")).transpose()?, a) {
        (None, None) => spatial::forward_kinematics(m, d, slice(&q)),
        (Some(v), None) => spatial::forward_kinematics_velocity(m, d, slice(&q), slice(&v)),
        (Some(v), Some(a)) => {
            let a = vector(a, "a")?;
            spatial::forward_kinematics_acceleration(m, d, slice(&q), slice(&v), slice(&a))
        }
        (None, Some(_)) => return Err(input_error("a given without v".into())),
    };
    result.and_then(|()| spatial::update_frame_placements(m, d)).map_err(error)
}

/// World placement (4 x 4) of a frame (an index or a name) after `forward_kinematics`.
/// `pin.updateFramePlacement(model, data, id).homogeneous`.
#[pyfunction]
pub fn frame_placement<'py>(
    py: Python<'py>,
    model: &Model,
    data: &Data,
    frame: &Bound<'py, PyAny>,
) -> PyResult<Matrix<'py>> {
    let frame = model.frame(frame)?;
    let placement = spatial::frame_placement(&model.inner, &data.inner, frame).map_err(error)?;
    Ok(placement_out(py, &placement))
}

/// Inverse dynamics: the torques for accelerations a, with external forces `fext` ((njoints,
/// 6), each joint's force then moment in its frame) if given. `pin.rnea(model, data, q, v, a[, fext])`.
#[pyfunction]
#[pyo3(signature = (model, data, q, v, a, fext = None))]
pub fn rnea<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    a: &Bound<'py, PyAny>,
    fext: Option<&Bound<'py, PyAny>>,
) -> PyResult<Vector<'py>> {
    let (q, v, a) = (vector(q, "q")?, vector(v, "v")?, vector(a, "a")?);
    let (m, d) = (&model.inner, &mut data.inner);
    let tau = match fext {
        None => spatial::rnea(m, d, slice(&q), slice(&v), slice(&a)),
        Some(f) => {
            let f = forces(model, f)?;
            spatial::rnea_with_external_forces(m, d, slice(&q), slice(&v), slice(&a), &f)
        }
    };
    Ok(vector_out(py, tau.map_err(error)?.as_slice()))
}

/// Coriolis, centrifugal and gravity torques. `pin.nonLinearEffects(model, data, q, v)`.
#[pyfunction]
pub fn nonlinear_effects<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
) -> PyResult<Vector<'py>> {
    let (q, v) = (vector(q, "q")?, vector(v, "v")?);
    let nle = spatial::nonlinear_effects(&model.inner, &mut data.inner, slice(&q), slice(&v));
    Ok(vector_out(py, nle.map_err(error)?.as_slice()))
}

/// Gravity torques. `pin.computeGeneralizedGravity(model, data, q)`.
#[pyfunction]
pub fn generalized_gravity<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: &Bound<'py, PyAny>,
) -> PyResult<Vector<'py>> {
    let q = vector(q, "q")?;
    let g = spatial::generalized_gravity(&model.inner, &mut data.inner, slice(&q));
    Ok(vector_out(py, g.map_err(error)?.as_slice()))
}

/// The joint-space mass matrix, full and symmetric. `pin.crba(model, data, q)`.
#[pyfunction]
pub fn crba<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: &Bound<'py, PyAny>,
) -> PyResult<Matrix<'py>> {
    let q = vector(q, "q")?;
    let m = spatial::crba(&model.inner, &mut data.inner, slice(&q)).map_err(error)?;
    Ok(matrix_out(py, m))
}

/// Forward dynamics: the accelerations under torques tau (and external forces `fext`, as in
/// `rnea`). `pin.aba(model, data, q, v, tau[, fext])`.
#[pyfunction]
#[pyo3(signature = (model, data, q, v, tau, fext = None))]
pub fn aba<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    tau: &Bound<'py, PyAny>,
    fext: Option<&Bound<'py, PyAny>>,
) -> PyResult<Vector<'py>> {
    let (q, v, tau) = (vector(q, "q")?, vector(v, "v")?, vector(tau, "tau")?);
    let (m, d) = (&model.inner, &mut data.inner);
    let ddq = match fext {
        None => spatial::aba(m, d, slice(&q), slice(&v), slice(&tau)),
        Some(f) => {
            let f = forces(model, f)?;
            spatial::aba_with_external_forces(m, d, slice(&q), slice(&v), slice(&tau), &f)
        }
    };
    Ok(vector_out(py, ddq.map_err(error)?.as_slice()))
}

/// The inverse of the mass matrix. `pin.computeMinverse(model, data, q)`.
#[pyfunction]
pub fn minv<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: &Bound<'py, PyAny>,
) -> PyResult<Matrix<'py>> {
    let q = vector(q, "q")?;
    let (m, d) = (&model.inner, &mut data.inner);
    spatial::crba(m, d, slice(&q)).map_err(error)?;
    spatial::cholesky_decompose(m, d).map_err(error)?;
    Ok(matrix_out(py, spatial::mass_matrix_inverse(m, d).map_err(error)?))
}

/// Centre of mass in the world. `pin.centerOfMass(model, data, q)`.
#[pyfunction]
pub fn center_of_mass<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: &Bound<'py, PyAny>,
) -> PyResult<Vector<'py>> {
    let q = vector(q, "q")?;
    let com = spatial::center_of_mass(&model.inner, &mut data.inner, slice(&q)).map_err(error)?;
    Ok(vector_out(py, com.as_slice()))
}

/// Jacobian of the centre of mass, 3 x nv. `pin.jacobianCenterOfMass(model, data, q)`.
#[pyfunction]
pub fn jacobian_center_of_mass<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: &Bound<'py, PyAny>,
) -> PyResult<Matrix<'py>> {
    let q = vector(q, "q")?;
    let j = spatial::jacobian_center_of_mass(&model.inner, &mut data.inner, slice(&q));
    Ok(matrix_out(py, j.map_err(error)?))
}

/// The centroidal momentum matrix Ag (6 x nv, at the centre of mass, world axes) and the
/// momentum hg = Ag v (linear first). `pin.ccrba(model, data, q, v)` and `data.hg`.
#[pyfunction]
pub fn ccrba<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
) -> PyResult<(Matrix<'py>, Vector<'py>)> {
    let (q, v) = (vector(q, "q")?, vector(v, "v")?);
    let d = &mut data.inner;
    let ag = matrix_out(py, spatial::ccrba(&model.inner, d, slice(&q), slice(&v)).map_err(error)?);
    let h = d.centroidal_momentum();
    let hg = [h.linear.as_slice(), h.angular.as_slice()].concat();
    Ok((ag, vector_out(py, &hg)))
}

/// The time variation dAg of the centroidal momentum matrix, 6 x nv.
/// `pin.dccrba(model, data, q, v)` (`data.dAg`).
#[pyfunction]
pub fn dccrba<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
) -> PyResult<Matrix<'py>> {
    let (q, v) = (vector(q, "q")?, vector(v, "v")?);
    let dag = spatial::dccrba(&model.inner, &mut data.inner, slice(&q), slice(&v));
    Ok(matrix_out(py, dag.map_err(error)?))
}

/// Jacobian (6 x nv, linear rows first) of a frame (an index or a name) in `reference_frame`.
/// `pin.computeFrameJacobian(model, data, q, id, reference_frame)`.
#[pyfunction]
#[pyo3(signature = (model, data, q, frame, reference_frame = ReferenceFrame::LOCAL))]
pub fn frame_jacobian<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: &Bound<'py, PyAny>,
    frame: &Bound<'py, PyAny>,
    reference_frame: ReferenceFrame,
) -> PyResult<Matrix<'py>> {
    let (q, frame) = (vector(q, "q")?, model.frame(frame)?);
    let mut j = spatial::nalgebra::Matrix6xX::zeros(model.inner.nv());
    let (m, d) = (&model.inner, &mut data.inner);
    spatial::compute_frame_jacobian(m, d, slice(&q), frame, reference_frame.into(), &mut j)
        .map_err(error)?;
    Ok(matrix_out(py, &j))
}

/// Kinetic energy. `pin.computeKineticEnergy(model, data, q, v)`.
#[pyfunction]
pub fn kinetic_energy(
    model: &Model,
    data: &mut Data,
    q: &Bound<'_, PyAny>,
    v: &Bound<'_, PyAny>,
) -> PyResult<f64> {
    let (q, v) = (vector(q, "q")?, vector(v, "v")?);
    spatial::kinetic_energy(&model.inner, &mut data.inner, slice(&q), slice(&v)).map_err(error)
}

/// Potential energy in gravity. `pin.computePotentialEnergy(model, data, q)`.
#[pyfunction]
pub fn potential_energy(model: &Model, data: &mut Data, q: &Bound<'_, PyAny>) -> PyResult<f64> {
    let q = vector(q, "q")?;
    spatial::potential_energy(&model.inner, &mut data.inner, slice(&q)).map_err(error)
}

/// Derivatives of inverse dynamics (dtau_dq, dtau_dv, dtau_da = M), with `fext` as in `rnea`.
/// `pin.computeRNEADerivatives(model, data, q, v, a[, fext])`.
#[pyfunction]
#[pyo3(signature = (model, data, q, v, a, fext = None))]
pub fn rnea_derivatives<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    a: &Bound<'py, PyAny>,
    fext: Option<&Bound<'py, PyAny>>,
) -> PyResult<(Matrix<'py>, Matrix<'py>, Matrix<'py>)> {
    let (q, v, a) = (vector(q, "q")?, vector(v, "v")?, vector(a, "a")?);
    let f = fext.map(|f| forces(model, f)).transpose()?;
    let (m, d) = (&model.inner, &mut data.inner);
    let (dq, dv) = spatial::rnea_derivatives(m, d, slice(&q), slice(&v), slice(&a), f.as_deref())
        .map_err(error)?;
    let (dq, dv) = (matrix_out(py, dq), matrix_out(py, dv));
    Ok((dq, dv, matrix_out(py, spatial::crba(m, d, slice(&q)).map_err(error)?)))
}

/// Derivatives of forward dynamics (ddq_dq, ddq_dv, ddq_dtau = M^-1), with `fext` as in `aba`.
/// `pin.computeABADerivatives(model, data, q, v, tau[, fext])`.
#[pyfunction]
#[pyo3(signature = (model, data, q, v, tau, fext = None))]
pub fn aba_derivatives<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    tau: &Bound<'py, PyAny>,
    fext: Option<&Bound<'py, PyAny>>,
) -> PyResult<(Matrix<'py>, Matrix<'py>, Matrix<'py>)> {
    let (q, v, tau) = (vector(q, "q")?, vector(v, "v")?, vector(tau, "tau")?);
    let f = fext.map(|f| forces(model, f)).transpose()?;
    let (m, d) = (&model.inner, &mut data.inner);
    let (dq, dv, dtau) =
        spatial::aba_derivatives(m, d, slice(&q), slice(&v), slice(&tau), f.as_deref())
            .map_err(error)?;
    Ok((matrix_out(py, dq), matrix_out(py, dv), matrix_out(py, dtau)))
}

/// Derivatives of the centroidal momentum and its rate: (dh_dq, dhdot_dq, dhdot_dv,
/// dhdot_da = Ag), each 6 x nv. `pin.computeCentroidalDynamicsDerivatives(model, data, q, v, a)`.
#[pyfunction]
pub fn centroidal_dynamics_derivatives<'py>(
    py: Python<'py>,
    model: &Model,
    data: &mut Data,
    q: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    a: &Bound<'py, PyAny>,
) -> PyResult<(Matrix<'py>, Matrix<'py>, Matrix<'py>, Matrix<'py>)> {
    let (q, v, a) = (vector(q, "q")?, vector(v, "v")?, vector(a, "a")?);
    let d = &mut data.inner;
    spatial::centroidal_dynamics_derivatives(&model.inner, d, slice(&q), slice(&v), slice(&a))
        .map_err(error)?;
    Ok((
        matrix_out(py, d.dh_dq()),
        matrix_out(py, d.dhdot_dq()),
        matrix_out(py, d.dhdot_dv()),
        matrix_out(py, d.centroidal_map()),
    ))
}
