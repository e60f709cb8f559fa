//! The request and response of the `spatial-eval` protocol, as serde types.
//!
//! A request may set `"derivatives": true`: every result then adds the derivative quantities
//! (the `Option` fields of [`StateResult`] and [`FrameResult`] documented as such). A state may
//! carry `"fext"`, one spatial force per joint, for `rnea`, `aba` and their derivatives.

use std::collections::BTreeMap;
use std::fmt;

use serde::de::{self, Deserializer, SeqAccess, Visitor};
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
    /// Whether to add the derivative quantities to every result.
    #[serde(
        default,
        skip_serializing_if = "std::ops::Not::not",
        deserialize_with = "derivatives_flag"
    )]
    pub derivatives: bool,
    /// The states.
    #[serde(deserialize_with = "states_by_index")]
    pub states: Vec<State>,
}

/// One state: configuration, velocity, acceleration, joint torques and, optionally, external
/// forces.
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
    /// External forces for `rnea`, `aba` and their derivatives: one 6-vector per joint, in the
    /// model's joint order (without the world), linear part first, each in its joint's frame
    /// (Pinocchio's `fext[1..]`). Absent: no external force.
    #[serde(default, skip_serializing_if = "Option::is_none", deserialize_with = "forces")]
    pub fext: Option<Vec<Vec<f64>>>,
}

/// `derivatives`: a boolean, with an error naming the field otherwise (serde's own names only
/// the type it expected).
fn derivatives_flag<'de, D: Deserializer<'de>>(deserializer: D) -> Result<bool, D::Error> {
    struct Flag;
    impl Visitor<'_> for Flag {
        type Value = bool;
        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            f.write_str("`derivatives` to be a boolean (true or false)")
        }
        fn visit_bool<E: de::Error>(self, value: bool) -> Result<bool, E> {
            Ok(value)
        }
    }
    deserializer.deserialize_bool(Flag)
}

/// `fext`: a list of lists of numbers, with an error that names the field (a `null`, a string,
/// or a number too large for a double inside it).
fn forces<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Option<Vec<Vec<f64>>>, D::Error> {
    Option::<Vec<Vec<f64>>>::deserialize(deserializer).map_err(|e| {
        de::Error::custom(format_args!(
            "fext must be one list of 6 finite numbers per joint: {}",
            without_position(&e.to_string())
        ))
    })
}

/// `states`: a list of states, with an error that names the state it is in.
fn states_by_index<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Vec<State>, D::Error> {
    struct States;
    impl<'de> Visitor<'de> for States {
        type Value = Vec<State>;
        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            f.write_str("a list of states")
        }
        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vec<State>, A::Error> {
            let mut states = Vec::new();
            loop {
                match seq.next_element::<State>() {
                    Ok(Some(state)) => states.push(state),
                    Ok(None) => return Ok(states),
                    Err(e) => {
                        return Err(de::Error::custom(format_args!(
                            "state {}: {}",
                            states.len(),
                            without_position(&e.to_string())
                        )));
                    }
                }
            }
        }
    }
    deserializer.deserialize_seq(States)
}

/// A serde_json message without its trailing ` at line L column C`: the error it is wrapped
/// into gets the position again, from where the parser stopped.
fn without_position(message: &str) -> &str {
    match message.rfind(" at line ") {
        Some(at)
            if message[at + 9..]
                .split(" column ")
                .map(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()))
                .eq([true, true]) =>
        {
            &message[..at]
        }
        _ => message,
    }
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
    /// What the model accepted but doubts ([`spatial::Model::warnings`]), one sentence each.
    #[serde(default)]
    pub warnings: Vec<String>,
    /// One result per state, in order.
    pub results: Vec<StateResult>,
}

/// Every quantity at one state. A quantity that could not be computed at this state (ABA on an
/// inertia it cannot invert, say) is absent, and `errors` says why.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StateResult {
    /// Mass matrix, nv x nv.
    #[serde(rename = "M")]
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_matrix: Option<Vec<Vec<f64>>>,
    /// Nonlinear effects `C v + g`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nle: Option<Vec<f64>>,
    /// Generalized gravity.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gravity: Option<Vec<f64>>,
    /// Inverse dynamics at `(q, v, a)`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rnea: Option<Vec<f64>>,
    /// Forward dynamics at `(q, v, tau)`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub aba: Option<Vec<f64>>,
    /// Centre of mass.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub com: Option<Vec<f64>>,
    /// Centre-of-mass velocity.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vcom: Option<Vec<f64>>,
    /// Centre-of-mass Jacobian, 3 x nv.
    #[serde(rename = "Jcom")]
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub jcom: Option<Vec<Vec<f64>>>,
    /// Centroidal momentum matrix, 6 x nv.
    #[serde(rename = "Ag")]
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ag: Option<Vec<Vec<f64>>>,
    /// Centroidal momentum.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hg: Option<Vec<f64>>,
    /// `dAg v`.
    #[serde(rename = "dAg_v")]
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dag_v: Option<Vec<f64>>,
    /// `dAg`, 6 x nv.
    #[serde(rename = "dAg")]
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dag: Option<Vec<Vec<f64>>>,
    /// Kinetic energy.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kinetic_energy: Option<f64>,
    /// Potential energy.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub potential_energy: Option<f64>,
    /// Inverse mass matrix, nv x nv.
    #[serde(rename = "Minv")]
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_inverse: Option<Vec<Vec<f64>>>,
    /// The configuration reached from q after a unit time at v (nq).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub integrate: Option<Vec<f64>>,
    /// The velocity that takes the neutral configuration to q in a unit time (nv).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub difference: Option<Vec<f64>>,
    /// Derivatives: `d rnea / dq` at `(q, v, a)` with the state's `fext`, nv x nv (q in the
    /// tangent space, as every `_dq` here). Pinocchio's `computeRNEADerivatives`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rnea_dq: Option<Vec<Vec<f64>>>,
    /// Derivatives: `d rnea / dv`, nv x nv.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rnea_dv: Option<Vec<Vec<f64>>>,
    /// Derivatives: `d aba / dq` at `(q, v, tau)` with the state's `fext`, nv x nv.
    /// Pinocchio's `computeABADerivatives`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub aba_dq: Option<Vec<Vec<f64>>>,
    /// Derivatives: `d aba / dv`, nv x nv.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub aba_dv: Option<Vec<Vec<f64>>>,
    /// Derivatives: `d aba / dtau = M^-1`, nv x nv (both triangles).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub aba_dtau: Option<Vec<Vec<f64>>>,
    /// Derivatives: `d hg / dq`, 6 x nv. Pinocchio's `computeCentroidalDynamicsDerivatives`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dh_dq: Option<Vec<Vec<f64>>>,
    /// Derivatives: `d hg_dot / dq`, 6 x nv, with `hg_dot = Ag a + dAg v`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dhdot_dq: Option<Vec<Vec<f64>>>,
    /// Derivatives: `d hg_dot / dv`, 6 x nv.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dhdot_dv: Option<Vec<Vec<f64>>>,
    /// Derivatives: `d hg_dot / da = Ag`, 6 x nv.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dhdot_da: Option<Vec<Vec<f64>>>,
    /// Derivatives: `d integrate(q, v) / dq`, nv x nv. Pinocchio's `dIntegrate(.., ARG0)`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub integrate_dq: Option<Vec<Vec<f64>>>,
    /// Derivatives: `d integrate(q, v) / dv`, nv x nv. Pinocchio's `dIntegrate(.., ARG1)`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub integrate_dv: Option<Vec<Vec<f64>>>,
    /// Derivatives: `d difference(neutral, q) / d neutral`, nv x nv. Pinocchio's
    /// `dDifference(model, neutral, q, ARG0)`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub difference_dq0: Option<Vec<Vec<f64>>>,
    /// Derivatives: `d difference(neutral, q) / dq`, nv x nv (`ARG1`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub difference_dq1: Option<Vec<Vec<f64>>>,
    /// Derivatives: the joint torque regressor at `(q, v, a)`, nv x 10 njoints (without
    /// `fext`). Pinocchio's `computeJointTorqueRegressor`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub regressor: Option<Vec<Vec<f64>>>,
    /// Per requested frame.
    pub frames: BTreeMap<String, FrameResult>,
    /// The quantities left out, each with the reason, keyed by the quantity's name.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub errors: BTreeMap<String, String>,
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
    /// Derivatives: `d twist / dq` in LOCAL_WORLD_ALIGNED, 6 x nv. Pinocchio's
    /// `getFrameVelocityDerivatives`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity_dq: Option<Vec<Vec<f64>>>,
    /// Derivatives: `d twist / dv` in LOCAL_WORLD_ALIGNED, 6 x nv.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity_dv: Option<Vec<Vec<f64>>>,
    /// Derivatives: `d acceleration / dq` of the spatial (not classical) acceleration in
    /// LOCAL_WORLD_ALIGNED, 6 x nv. Pinocchio's `getFrameAccelerationDerivatives` (second of
    /// its four outputs).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub acceleration_dq: Option<Vec<Vec<f64>>>,
    /// Derivatives: `d acceleration / dv`, 6 x nv (third output).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub acceleration_dv: Option<Vec<Vec<f64>>>,
    /// Derivatives: `d acceleration / da`, 6 x nv (fourth output).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub acceleration_da: Option<Vec<Vec<f64>>>,
    /// Derivatives: the Jacobian's time variation `dJ/dt` in LOCAL_WORLD_ALIGNED at `(q, v)`,
    /// 6 x nv. Pinocchio's `getFrameJacobianTimeVariation`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub jacobian_dot_local_world_aligned: Option<Vec<Vec<f64>>>,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Numbers are read exactly as written: a configuration of 1e15 rad (a URDF's "unbounded"
    /// rotor limits) one ulp off is 0.125 rad off, and an ill-conditioned M magnifies any ulp.
    #[test]
    fn a_request_reads_every_number_to_the_nearest_double() {
        let mut bits: u64 = 0x9E37_79B9_7F4A_7C15;
        let q: Vec<f64> = (0..2000)
            .map(|k| {
                bits ^= bits << 13;
                bits ^= bits >> 7;
                bits ^= bits << 17;
                let unit = (bits >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
                if k % 2 == 0 { unit * 1e16 } else { unit * 10.0 }
            })
            .collect();
        let numbers: Vec<String> = q.iter().map(|x| format!("{x}")).collect();
        let text = format!(
            r#"{{"urdf": "r.urdf", "root": "fixed", "states": [{{"q": [{}], "v": [], "a": [], "tau": []}}]}}"#,
            numbers.join(", ")
        );
        let request: Request = serde_json::from_str(&text).expect("the request parses");
        let misread =
            q.iter().zip(&request.states[0].q).filter(|(a, b)| a.to_bits() != b.to_bits());
        assert_eq!(misread.count(), 0);
    }
}
