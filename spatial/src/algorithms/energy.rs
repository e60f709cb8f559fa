//! Kinetic and potential energy.

use super::input::{check_data, check_q, check_vector};
use super::kinematics::{placements, velocities};
use crate::{Data, Model, Result};

/// The kinetic energy `v^T M(q) v / 2` (J).
pub fn kinetic_energy(model: &Model, data: &mut Data, q: &[f64], v: &[f64]) -> Result<f64> {
    check_data(model, data)?;
    check_q(model, q)?;
    check_vector("v", model.nv(), v)?;
    placements(model, data, q);
    velocities(model, data, v, None);
    data.kinetic_energy = model.joints().iter().zip(&data.v).map(|(j, vi)| j.inertia.kinetic_energy(vi)).sum();
    Ok(data.kinetic_energy)
}

/// The potential energy in the gravity field, `-sum m_i g . c_i`, zero at the world origin (J).
pub fn potential_energy(model: &Model, data: &mut Data, q: &[f64]) -> Result<f64> {
    check_data(model, data)?;
    check_q(model, q)?;
    placements(model, data, q);
    let g = model.gravity();
    data.potential_energy = model
        .joints()
        .iter()
        .zip(&data.o_m_i)
        .map(|(j, o_m_i)| -j.inertia.mass() * g.dot(&o_m_i.act_point(&j.inertia.com())))
        .sum();
    Ok(data.potential_energy)
}
