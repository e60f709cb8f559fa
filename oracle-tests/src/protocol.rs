//! The request and response of the `spatial-eval` protocol, as serde types.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// How the URDF's root link is attached to the world.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Root {
    /// A free-flyer joint `root_joint` carries the root link.
    #[serde(rename = "free_flyer")]
    FreeFlyer,
    /// The root link is welded to the world.
    #[serde(rename = "fixed")]
    Fixed,
}

/// What to evaluate: a model and the states at which to evaluate it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Request {
    /// Path of the URDF file.
    pub urdf: String,
    /// How the root link is attached.
    pub root: Root,
    /// Frames to report, by URDF link or joint name.
    #[serde(default)]
    pub frames: Vec<String>,
    /// The states.
    pub states: Vec<State>,
}

/// One state: configuration, velocity, acceleration and joint torques.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct State {
    /// Configuration (nq).
    pub q: Vec<f64>,
    /// Velocity (nv).
    pub v: Vec<f64>,
    /// Acceleration (nv), for `rnea` and the frame accelerations.
    pub a: Vec<f64>,
    /// Joint torques (nv), for `aba`.
    pub tau: Vec<f64>,
}

/// The answer: the model's sizes and joints, and the quantities at each state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Response {
    /// Size of q.
    pub nq: usize,
    /// Size of v.
    pub nv: usize,
    /// Mass of the moving bodies (kg).
    pub total_mass: f64,
    /// The joints in order, without the world.
    pub joint_names: Vec<String>,
    /// One result per state, in order.
    pub results: Vec<StateResult>,
}

/// Every quantity at one state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StateResult {
    /// Mass matrix, nv x nv.
    #[serde(rename = "M")]
    pub mass_matrix: Vec<Vec<f64>>,
    /// Nonlinear effects `C v + g`.
    pub nle: Vec<f64>,
    /// Generalized gravity.
    pub gravity: Vec<f64>,
    /// Inverse dynamics at `(q, v, a)`.
    pub rnea: Vec<f64>,
    /// Forward dynamics at `(q, v, tau)`.
    pub aba: Vec<f64>,
    /// Centre of mass.
    pub com: Vec<f64>,
    /// Centre-of-mass velocity.
    pub vcom: Vec<f64>,
    /// Centre-of-mass Jacobian, 3 x nv.
    #[serde(rename = "Jcom")]
    pub jcom: Vec<Vec<f64>>,
    /// Centroidal momentum matrix, 6 x nv.
    #[serde(rename = "Ag")]
    pub ag: Vec<Vec<f64>>,
    /// Centroidal momentum.
    pub hg: Vec<f64>,
    /// `dAg v`.
    #[serde(rename = "dAg_v")]
    pub dag_v: Vec<f64>,
    /// `dAg`, 6 x nv.
    #[serde(rename = "dAg")]
    pub dag: Vec<Vec<f64>>,
    /// Kinetic energy.
    pub kinetic_energy: f64,
    /// Potential energy.
    pub potential_energy: f64,
    /// Inverse mass matrix, nv x nv.
    #[serde(rename = "Minv")]
    pub mass_inverse: Vec<Vec<f64>>,
    /// The configuration reached from q after a unit time at v (nq).
    pub integrate: Vec<f64>,
    /// The velocity that takes the neutral configuration to q in a unit time (nv).
    pub difference: Vec<f64>,
    /// Per requested frame.
    pub frames: BTreeMap<String, FrameResult>,
}

/// The quantities of one frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FrameResult {
    /// World placement, 4 x 4 homogeneous.
    pub placement: Vec<Vec<f64>>,
    /// Jacobian in WORLD.
    #[serde(rename = "J_world")]
    pub j_world: Vec<Vec<f64>>,
    /// Jacobian in LOCAL.
    #[serde(rename = "J_local")]
    pub j_local: Vec<Vec<f64>>,
    /// Jacobian in LOCAL_WORLD_ALIGNED.
    #[serde(rename = "J_local_world_aligned")]
    pub j_local_world_aligned: Vec<Vec<f64>>,
    /// Twist in LOCAL_WORLD_ALIGNED at `(q, v)`.
    pub velocity_local_world_aligned: Vec<f64>,
    /// Classical acceleration in LOCAL_WORLD_ALIGNED at `(q, v, a)`.
    pub classical_acceleration_local_world_aligned: Vec<f64>,
}
