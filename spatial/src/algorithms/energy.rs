//! Kinetic and potential energy.

use super::kinematics::forward;
use crate::{Data, Model, Result};

/// The kinetic energy `v^T M(q) v / 2` (J).
pub fn kinetic_energy(model: &Model, data: &mut Data, q: &[f64], v: &[f64]) -> Result<f64> {
    forward(model, data, q, Some(v), None)?;
    data.kinetic_energy =
        model.joints().iter().zip(&data.v).map(|(j, vi)| j.inertia.kinetic_energy(vi)).sum();
    Ok(data.kinetic_energy)
}

/// The potential energy in the gravity field, `-sum m_i g . c_i`, zero at the world origin (J).
pub fn potential_energy(model: &Model, data: &mut Data, q: &[f64]) -> Result<f64> {
    forward(model, data, q, None, None)?;
    let g = model.gravity();
    data.potential_energy = model
        .joints()
        .iter()
        .zip(&data.o_m_i)
        .map(|(j, o_m_i)| -j.inertia.mass() * g.dot(&o_m_i.act_point(&j.inertia.com())))
        .sum();
    Ok(data.potential_energy)
}
