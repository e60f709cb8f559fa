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

use spatial::{Data, Model, ReferenceFrame, urdf};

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
    let mass_matrix = rows(spatial::crba(model, data, q)?);
    let nle = spatial::nonlinear_effects(model, data, q, v)?.as_slice().to_vec();
    let gravity = spatial::generalized_gravity(model, data, q)?.as_slice().to_vec();
    let rnea = spatial::rnea(model, data, q, v, a)?.as_slice().to_vec();
    let aba = spatial::aba(model, data, q, v, tau)?.as_slice().to_vec();
    let vcom = spatial::center_of_mass_velocity(model, data, q, v)?.as_slice().to_vec();
    let com = data.com().as_slice().to_vec();
    let jcom = rows(spatial::jacobian_center_of_mass(model, data, q)?);
    let ag = rows(spatial::ccrba(model, data, q, v)?);
    let hg = data.centroidal_momentum().to_vector().as_slice().to_vec();
    let dag_v =
        spatial::centroidal_momentum_drift(model, data, q, v)?.to_vector().as_slice().to_vec();
    let dag = rows(spatial::dccrba(model, data, q, v)?);
    let kinetic_energy = spatial::kinetic_energy(model, data, q, v)?;
    let potential_energy = spatial::potential_energy(model, data, q)?;
    spatial::crba(model, data, q)?;
    let mass_inverse = rows(spatial::mass_matrix_inverse(model, data)?);
    let mut integrate = vec![0.0; model.nq()];
    spatial::integrate(model, q, v, &mut integrate)?;
    let mut neutral = vec![0.0; model.nq()];
    spatial::neutral(model, &mut neutral)?;
    let mut difference = vec![0.0; model.nv()];
    spatial::difference(model, &neutral, q, &mut difference)?;

    spatial::compute_joint_jacobians(model, data, q)?;
    spatial::forward_kinematics_acceleration(model, data, q, v, a)?;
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
            velocity_local_world_aligned: spatial::frame_velocity(model, data, index, lwa)?
                .to_vector()
                .as_slice()
                .to_vec(),
            classical_acceleration_local_world_aligned: spatial::frame_classical_acceleration(
                model, data, index, lwa,
            )?
            .to_vector()
            .as_slice()
            .to_vec(),
        };
        frame_results.insert(name.to_string(), result);
    }
    Ok(StateResult {
        mass_matrix,
        nle,
        gravity,
        rnea,
        aba,
        com,
        vcom,
        jcom,
        ag,
        hg,
        dag_v,
        dag,
        kinetic_energy,
        potential_energy,
        mass_inverse,
        integrate,
        difference,
        frames: frame_results,
    })
}

/// A matrix as a list of rows.
fn rows<R: nalgebra::Dim, C: nalgebra::Dim, S: nalgebra::RawStorage<f64, R, C>>(
    m: &nalgebra::Matrix<f64, R, C, S>,
) -> Vec<Vec<f64>> {
    m.row_iter().map(|r| r.iter().copied().collect()).collect()
}
