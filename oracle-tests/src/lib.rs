//! The `spatial-eval` protocol: a JSON request naming a URDF and a list of states, and a JSON
//! answer with every dynamics quantity of the library at each state, laid out as Pinocchio
//! lays them (matrices as lists of rows, six-dimensional rows linear first), and with
//! `"derivatives": true` their derivatives; a state may carry external forces (`"fext"`). The
//! `spatial-eval` binary speaks it on stdin and stdout; the oracle tests compare its answers
//! with Pinocchio's, written by `oracle.py` in the same format.

#![warn(missing_docs)]

pub mod compare;
pub mod fixtures;
pub mod protocol;

use std::collections::BTreeMap;

use nalgebra::{DMatrix, Matrix6xX};
use spatial::ArgumentPosition::{First, Second};
use spatial::{Data, Error, Force, Model, ReferenceFrame, Vector3, urdf};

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
            let fext = external_forces(&model, state)
                .map_err(|error| EvalError::Fext { state: k, error })?;
            evaluate_state(&model, &mut data, &frames, state, fext.as_deref(), request.derivatives)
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
    /// A state's external forces `fext` are malformed.
    Fext {
        /// Index of the state in the request.
        state: usize,
        /// What is wrong with them.
        error: FextError,
    },
}

impl std::fmt::Display for EvalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EvalError::Model(e) => write!(f, "{e}"),
            EvalError::State { index, error } => write!(f, "state {index}: {error}"),
            EvalError::Fext { state, error } => write!(f, "state {state}: {error}"),
        }
    }
}

impl std::error::Error for EvalError {}

/// What is wrong with a state's `fext`.
#[derive(Debug, Clone, PartialEq)]
pub enum FextError {
    /// Not one force per joint.
    Count {
        /// The model's number of joints (without the world).
        expected: usize,
        /// The number of forces given.
        got: usize,
    },
    /// A force that is not a 6-vector.
    Length {
        /// Index of the force (and of its joint).
        index: usize,
        /// The joint's name.
        joint: String,
        /// Its number of entries.
        got: usize,
    },
    /// A force with a NaN or an infinity.
    NonFinite {
        /// Index of the force (and of its joint).
        index: usize,
        /// The joint's name.
        joint: String,
        /// The entry's index in the force, linear part first.
        component: usize,
        /// The value found there.
        value: f64,
    },
}

impl std::fmt::Display for FextError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FextError::Count { expected, got } => write!(
                f,
                "fext has {got} forces, but the model has {expected} joints (one force per \
                 joint, without the world)"
            ),
            FextError::Length { index, joint, got } => write!(
                f,
                "fext[{index}] (joint '{joint}') has {got} entries, but a force has 6 (linear, \
                 then angular)"
            ),
            FextError::NonFinite { index, joint, component, value } => {
                write!(f, "fext[{index}][{component}] (joint '{joint}') is not finite ({value})")
            }
        }
    }
}

impl std::error::Error for FextError {}

/// The state's external forces as the library takes them, after checking their shape and
/// values; `None` without `fext`.
fn external_forces(model: &Model, state: &State) -> Result<Option<Vec<Force>>, FextError> {
    let Some(fext) = &state.fext else { return Ok(None) };
    let joints = model.joints();
    if fext.len() != joints.len() {
        return Err(FextError::Count { expected: joints.len(), got: fext.len() });
    }
    let forces = fext.iter().zip(joints).enumerate().map(|(index, (f, joint))| {
        let joint = || joint.name.clone();
        if f.len() != 6 {
            return Err(FextError::Length { index, joint: joint(), got: f.len() });
        }
        if let Some((component, &value)) = f.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(FextError::NonFinite { index, joint: joint(), component, value });
        }
        Ok(Force::new(Vector3::new(f[0], f[1], f[2]), Vector3::new(f[3], f[4], f[5])))
    });
    forces.collect::<Result<_, _>>().map(Some)
}

fn evaluate_state(
    model: &Model,
    data: &mut Data,
    frames: &[(&str, usize)],
    s: &State,
    fext: Option<&[Force]>,
    derivatives: bool,
) -> spatial::Result<StateResult> {
    let (q, v, a, tau) = (&s.q[..], &s.v[..], &s.a[..], &s.tau[..]);
    let mut neutral = vec![0.0; model.nq()];
    spatial::neutral(model, &mut neutral)?;
    let mut integrate = vec![0.0; model.nq()];
    let mut difference = vec![0.0; model.nv()];
    let mut e = BTreeMap::new();
    let m = &mut e;
    let mut result = StateResult {
        mass_matrix: quantity(m, "M", spatial::crba(model, data, q).map(rows))?,
        nle: quantity(m, "nle", spatial::nonlinear_effects(model, data, q, v).map(list))?,
        gravity: quantity(m, "gravity", spatial::generalized_gravity(model, data, q).map(list))?,
        rnea: quantity(
            m,
            "rnea",
            match fext {
                Some(f) => spatial::rnea_with_external_forces(model, data, q, v, a, f),
                None => spatial::rnea(model, data, q, v, a),
            }
            .map(list),
        )?,
        aba: quantity(
            m,
            "aba",
            match fext {
                Some(f) => spatial::aba_with_external_forces(model, data, q, v, tau, f),
                None => spatial::aba(model, data, q, v, tau),
            }
            .map(list),
        )?,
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
        frames: evaluate_frames(model, data, frames, s, derivatives)?,
        errors: e,
        ..Default::default()
    };
    if derivatives {
        evaluate_derivatives(model, data, s, fext, &neutral, &mut result)?;
    }
    Ok(result)
}

/// The derivative quantities at `s` (with `fext` for RNEA's and ABA's), into `r`.
fn evaluate_derivatives(
    model: &Model,
    data: &mut Data,
    s: &State,
    fext: Option<&[Force]>,
    neutral: &[f64],
    r: &mut StateResult,
) -> spatial::Result<()> {
    let (q, v, a, tau) = (&s.q[..], &s.v[..], &s.a[..], &s.tau[..]);
    let (dq, dv) = spatial::rnea_derivatives(model, data, q, v, a, fext)?;
    (r.rnea_dq, r.rnea_dv) = (Some(rows(dq)), Some(rows(dv)));
    let aba = spatial::aba_derivatives(model, data, q, v, tau, fext);
    let e = &mut r.errors;
    let aba = quantity(e, "aba_dq", aba.map(|(dq, dv, dtau)| (rows(dq), rows(dv), rows(dtau))))?;
    if aba.is_none() {
        for name in ["aba_dv", "aba_dtau"] {
            e.insert(name.into(), e["aba_dq"].clone());
        }
    }
    (r.aba_dq, r.aba_dv, r.aba_dtau) = match aba {
        Some((dq, dv, dtau)) => (Some(dq), Some(dv), Some(dtau)),
        None => (None, None, None),
    };
    spatial::centroidal_dynamics_derivatives(model, data, q, v, a)?;
    r.dh_dq = Some(rows(data.dh_dq()));
    r.dhdot_dq = Some(rows(data.dhdot_dq()));
    r.dhdot_dv = Some(rows(data.dhdot_dv()));
    r.dhdot_da = Some(rows(data.centroidal_map()));
    let mut out = DMatrix::zeros(model.nv(), model.nv());
    for (wrt, into) in [(First, &mut r.integrate_dq), (Second, &mut r.integrate_dv)] {
        spatial::d_integrate(model, q, v, wrt, &mut out)?;
        *into = Some(rows(&out));
    }
    for (wrt, into) in [(First, &mut r.difference_dq0), (Second, &mut r.difference_dq1)] {
        spatial::d_difference(model, neutral, q, wrt, &mut out)?;
        *into = Some(rows(&out));
    }
    r.regressor = Some(rows(spatial::joint_torque_regressor(model, data, q, v, a)?));
    Ok(())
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

/// The frames' placements, Jacobians, velocities and classical accelerations at `s`, and with
/// `derivatives` those of their twists and accelerations and their Jacobians' time variation.
fn evaluate_frames(
    model: &Model,
    data: &mut Data,
    frames: &[(&str, usize)],
    s: &State,
    derivatives: bool,
) -> spatial::Result<BTreeMap<String, FrameResult>> {
    spatial::compute_joint_jacobians(model, data, &s.q)?;
    spatial::forward_kinematics_acceleration(model, data, &s.q, &s.v, &s.a)?;
    spatial::update_frame_placements(model, data)?;
    let lwa = ReferenceFrame::LocalWorldAligned;
    let mut jacobian = Matrix6xX::zeros(model.nv());
    let mut frame_results = BTreeMap::new();
    for &(name, index) in frames {
        let mut jacobian_in = |reference| -> spatial::Result<Vec<Vec<f64>>> {
            spatial::frame_jacobian(model, data, index, reference, &mut jacobian)?;
            Ok(rows(&jacobian))
        };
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
            velocity_dq: None,
            velocity_dv: None,
            acceleration_dq: None,
            acceleration_dv: None,
            acceleration_da: None,
            jacobian_dot_local_world_aligned: None,
        };
        frame_results.insert(name.to_string(), result);
    }
    if !derivatives {
        return Ok(frame_results);
    }
    let nv = model.nv();
    let mut out: [Matrix6xX<f64>; 3] = std::array::from_fn(|_| Matrix6xX::zeros(nv));
    spatial::forward_kinematics_derivatives(model, data, &s.q, &s.v, &s.a)?;
    for &(name, index) in frames {
        let result = frame_results.get_mut(name).expect("every frame has its result");
        let [dq, dv, _] = &mut out;
        spatial::frame_velocity_derivatives(model, data, index, lwa, dq, dv)?;
        (result.velocity_dq, result.velocity_dv) = (Some(rows(dq)), Some(rows(dv)));
        let [dq, dv, da] = &mut out;
        spatial::frame_acceleration_derivatives(model, data, index, lwa, dq, dv, da)?;
        result.acceleration_dq = Some(rows(dq));
        result.acceleration_dv = Some(rows(dv));
        result.acceleration_da = Some(rows(da));
    }
    spatial::compute_joint_jacobians_time_variation(model, data, &s.q, &s.v)?;
    for &(name, index) in frames {
        let result = frame_results.get_mut(name).expect("every frame has its result");
        spatial::frame_jacobian_time_variation(model, data, index, lwa, &mut out[0])?;
        result.jacobian_dot_local_world_aligned = Some(rows(&out[0]));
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
