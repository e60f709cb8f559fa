//! The `spatial-eval` protocol: a JSON request naming a URDF and a list of states, and a JSON
//! answer with every dynamics quantity of the library at each state, laid out as Pinocchio
//! lays them (matrices as lists of rows, six-dimensional rows linear first). The
//! `spatial-eval` binary speaks it on stdin and stdout; the oracle tests compare its answers
//! with Pinocchio's, written by `oracle.py` in the same format.

#![warn(missing_docs)]

pub mod compare;
pub mod fixtures;
pub mod protocol;

use std::collections::BTreeMap;

use spatial::{Data, Error, Model, ReferenceFrame, urdf};

pub use protocol::{FrameResult, Request, Response, Root, State, StateResult};

/// Loads the request's model (its URDF path taken relative to `base`, unless absolute) and
/// evaluates every state.
pub fn evaluate(request: &Request, base: &std::path::Path) -> Result<Response, EvalError> {
    let root = match request.root {
        Root::FreeFlyer => urdf::Root::FreeFlyer,
        Root::Fixed => urdf::Root::Fixed,
    };
    let model = urdf::from_path(base.join(&request.urdf), root).map_err(EvalError::Model)?;
    let frames = request
        .frames
        .iter()
        .map(|name| model.frame_index(name).map(|i| (name.as_str(), i)))
        .collect::<Result<Vec<_>, _>>()
        .map_err(EvalError::Model)?;
    let mut data = Data::new(&model);
    let results = request
        .states
        .iter()
        .enumerate()
        .map(|(k, state)| {
            evaluate_state(&model, &mut data, &frames, state)
                .map_err(|error| EvalError::State { index: k, error })
        })
        .collect::<Result<_, _>>()?;
    Ok(Response {
        nq: model.nq(),
        nv: model.nv(),
        total_mass: model.total_mass(),
        joint_names: model.joints().iter().map(|j| j.name.clone()).collect(),
        warnings: model.warnings().iter().map(ToString::to_string).collect(),
        results,
    })
}

/// Why a request could not be evaluated.
#[derive(Debug, Clone, PartialEq)]
pub enum EvalError {
    /// The model could not be loaded, or a frame is unknown.
    Model(spatial::Error),
    /// A state was refused.
    State {
        /// Index of the state in the request.
        index: usize,
        /// What was wrong with it.
        error: spatial::Error,
    },
}

impl std::fmt::Display for EvalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EvalError::Model(e) => write!(f, "{e}"),
            EvalError::State { index, error } => write!(f, "state {index}: {error}"),
        }
    }
}

impl std::error::Error for EvalError {}

fn evaluate_state(
    model: &Model,
    data: &mut Data,
    frames: &[(&str, usize)],
    s: &State,
) -> spatial::Result<StateResult> {
    let (q, v, a, tau) = (&s.q[..], &s.v[..], &s.a[..], &s.tau[..]);
    let mut neutral = vec![0.0; model.nq()];
    spatial::neutral(model, &mut neutral)?;
    let mut integrate = vec![0.0; model.nq()];
    let mut difference = vec![0.0; model.nv()];
    let mut e = BTreeMap::new();
    let m = &mut e;
    Ok(StateResult {
        mass_matrix: quantity(m, "M", spatial::crba(model, data, q).map(rows))?,
        nle: quantity(m, "nle", spatial::nonlinear_effects(model, data, q, v).map(list))?,
        gravity: quantity(m, "gravity", spatial::generalized_gravity(model, data, q).map(list))?,
        rnea: quantity(m, "rnea", spatial::rnea(model, data, q, v, a).map(list))?,
        aba: quantity(m, "aba", spatial::aba(model, data, q, v, tau).map(list))?,
        vcom: quantity(m, "vcom", spatial::center_of_mass_velocity(model, data, q, v).map(list))?,
        com: Some(list(data.com())),
        jcom: quantity(m, "Jcom", spatial::jacobian_center_of_mass(model, data, q).map(rows))?,
        ag: quantity(m, "Ag", spatial::ccrba(model, data, q, v).map(rows))?,
        hg: Some(list(&data.centroidal_momentum().to_vector())),
        dag_v: quantity(
            m,
            "dAg_v",
            spatial::centroidal_momentum_drift(model, data, q, v).map(|h| list(&h.to_vector())),
        )?,
        dag: quantity(m, "dAg", spatial::dccrba(model, data, q, v).map(rows))?,
        kinetic_energy: quantity(m, "kinetic_energy", spatial::kinetic_energy(model, data, q, v))?,
        potential_energy: quantity(
            m,
            "potential_energy",
            spatial::potential_energy(model, data, q),
        )?,
        mass_inverse: quantity(
            m,
            "Minv",
            spatial::crba(model, data, q)
                .map(|_| ())
                .and_then(|()| spatial::mass_matrix_inverse(model, data).map(rows)),
        )?,
        integrate: quantity(
            m,
            "integrate",
            spatial::integrate(model, q, v, &mut integrate).map(|()| integrate),
        )?,
        difference: quantity(
            m,
            "difference",
            spatial::difference(model, &neutral, q, &mut difference).map(|()| difference),
        )?,
        frames: evaluate_frames(model, data, frames, s)?,
        errors: e,
    })
}

/// A quantity's value, or `None` with the reason in `errors` when the model's inertias do not
/// allow it (ABA or the mass matrix's factorisation on an inertia that is not physical). Any
/// other error is the input's, and fails the state.
fn quantity<T>(
    errors: &mut BTreeMap<String, String>,
    name: &str,
    computed: spatial::Result<T>,
) -> spatial::Result<Option<T>> {
    match computed {
        Ok(value) => Ok(Some(value)),
        Err(e @ (Error::SingularInertia { .. } | Error::NotPositiveDefinite { .. })) => {
            errors.insert(name.to_string(), e.to_string());
            Ok(None)
        }
        Err(e) => Err(e),
    }
}

/// The frames' placements, Jacobians, velocities and classical accelerations at `s`.
fn evaluate_frames(
    model: &Model,
    data: &mut Data,
    frames: &[(&str, usize)],
    s: &State,
) -> spatial::Result<BTreeMap<String, FrameResult>> {
    spatial::compute_joint_jacobians(model, data, &s.q)?;
    spatial::forward_kinematics_acceleration(model, data, &s.q, &s.v, &s.a)?;
    spatial::update_frame_placements(model, data)?;
    let mut jacobian = nalgebra::Matrix6xX::zeros(model.nv());
    let mut frame_results = BTreeMap::new();
    for &(name, index) in frames {
        let mut jacobian_in = |reference| -> spatial::Result<Vec<Vec<f64>>> {
            spatial::frame_jacobian(model, data, index, reference, &mut jacobian)?;
            Ok(rows(&jacobian))
        };
        let lwa = ReferenceFrame::LocalWorldAligned;
        let result = FrameResult {
            placement: rows(&data.frame_placements()[index].to_homogeneous()),
            j_world: jacobian_in(ReferenceFrame::World)?,
            j_local: jacobian_in(ReferenceFrame::Local)?,
            j_local_world_aligned: jacobian_in(lwa)?,
            velocity_local_world_aligned: list(
                &spatial::frame_velocity(model, data, index, lwa)?.to_vector(),
            ),
            classical_acceleration_local_world_aligned: list(
                &spatial::frame_classical_acceleration(model, data, index, lwa)?.to_vector(),
            ),
        };
        frame_results.insert(name.to_string(), result);
    }
    Ok(frame_results)
}

/// A vector as a list.
fn list<R: nalgebra::Dim, S: nalgebra::RawStorage<f64, R>>(
    x: &nalgebra::Matrix<f64, R, nalgebra::U1, S>,
) -> Vec<f64> {
    x.iter().copied().collect()
}

/// A matrix as a list of rows.
fn rows<R: nalgebra::Dim, C: nalgebra::Dim, S: nalgebra::RawStorage<f64, R, C>>(
    m: &nalgebra::Matrix<f64, R, C, S>,
) -> Vec<Vec<f64>> {
    m.row_iter().map(|r| r.iter().copied().collect()).collect()
}
