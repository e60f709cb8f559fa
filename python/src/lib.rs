//! `spatial_rs`: the `spatial` rigid-body dynamics library from Python and numpy, with
//! Pinocchio's names (in snake_case), argument order and q/v layout, and a `batch` module that
//! runs one algorithm over many states across threads.

mod algorithms;
mod batch;
mod convert;
mod model;

use pyo3::prelude::*;
use pyo3::wrap_pyfunction;

use algorithms::ReferenceFrame;

/// The Python module `spatial_rs`.
#[pymodule]
fn spatial_rs(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("SpatialError", py.get_type::<convert::SpatialError>())?;
    m.add_class::<model::Model>()?;
    m.add_class::<model::Data>()?;
    m.add_class::<ReferenceFrame>()?;
    for (name, frame) in [
        ("WORLD", ReferenceFrame::WORLD),
        ("LOCAL", ReferenceFrame::LOCAL),
        ("LOCAL_WORLD_ALIGNED", ReferenceFrame::LOCAL_WORLD_ALIGNED),
    ] {
        m.add(name, frame)?;
    }
    m.add_function(wrap_pyfunction!(algorithms::neutral, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::random_configuration, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::integrate, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::difference, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::forward_kinematics, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::frame_placement, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::rnea, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::nonlinear_effects, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::generalized_gravity, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::crba, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::aba, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::minv, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::center_of_mass, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::jacobian_center_of_mass, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::ccrba, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::dccrba, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::frame_jacobian, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::kinetic_energy, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::potential_energy, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::rnea_derivatives, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::aba_derivatives, m)?)?;
    m.add_function(wrap_pyfunction!(algorithms::centroidal_dynamics_derivatives, m)?)?;
    m.add_submodule(&batch_module(py)?)?;
    Ok(())
}

/// The submodule `spatial_rs.batch`, registered in `sys.modules` so that
/// `import spatial_rs.batch` works too.
fn batch_module(py: Python<'_>) -> PyResult<Bound<'_, PyModule>> {
    let b = PyModule::new(py, "batch")?;
    b.add_function(wrap_pyfunction!(batch::rnea, &b)?)?;
    b.add_function(wrap_pyfunction!(batch::aba, &b)?)?;
    b.add_function(wrap_pyfunction!(batch::crba, &b)?)?;
    b.add_function(wrap_pyfunction!(batch::forward_kinematics_frames, &b)?)?;
    py.import("sys")?.getattr("modules")?.set_item("spatial_rs.batch", &b)?;
    Ok(b)
}
