//! The library's error type: every failure names what is wrong and where.

use thiserror::Error;

/// An error of the `spatial` library.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum Error {
    /// A row of a batch ([`aba_batch`](crate::aba_batch)) is refused: which, and why.
    #[error("row {row}: {error}")]
    Row {
        /// The row, from 0.
        row: usize,
        /// What is wrong with it.
        error: Box<Error>,
    },
    /// An input vector has the wrong length.
    #[error("{what} has length {got}, but the model needs {expected}")]
    Dimension {
        /// Which input (`"q"`, `"v"`, `"a"`, `"tau"`).
        what: &'static str,
        /// The length the model needs.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// An input holds a NaN or an infinity.
    #[error("{what}[{index}] is not finite ({value})")]
    NonFinite {
        /// Which input.
        what: &'static str,
        /// The first bad index.
        index: usize,
        /// The value found there.
        value: f64,
    },
    /// A unit-norm part of the configuration (a quaternion, or the `(cos, sin)` pair of a
    /// continuous joint) is far from unit norm.
    #[error("joint '{joint}': q[{index}..{end}] has norm {norm}, which should be 1", end = index + len)]
    NotNormalized {
        /// The joint.
        joint: String,
        /// Index of the first coordinate in q.
        index: usize,
        /// Number of coordinates.
        len: usize,
        /// Their norm.
        norm: f64,
    },
    /// The articulated inertia seen by a joint is not positive definite, so accelerations are
    /// not defined (a massless subtree, or a bad inertia).
    #[error(
        "joint '{joint}': the inertia it moves is not positive definite (a massless or invalid subtree)"
    )]
    SingularInertia {
        /// The joint.
        joint: String,
    },
    /// The mass matrix is not positive definite.
    #[error("the mass matrix is not positive definite at velocity index {index} (joint '{joint}')")]
    NotPositiveDefinite {
        /// The velocity index where the factorisation failed.
        index: usize,
        /// The joint that index belongs to.
        joint: String,
    },
    /// The `Data` was made for another model (its sizes differ).
    #[error("this Data was not made for model '{model}': create it with Data::new(&model)")]
    DataMismatch {
        /// The model's name.
        model: String,
    },
    /// No frame has this name.
    #[error("no frame named '{0}'")]
    UnknownFrame(String),
    /// No joint has this name.
    #[error("no joint named '{0}'")]
    UnknownJoint(String),
    /// A model being built is invalid.
    #[error("invalid model: {0}")]
    Model(String),
    /// A URDF document could not be turned into a model.
    #[error("URDF: {0}")]
    Urdf(String),
    /// A matrix given as a rigid transform is not one: its 3x3 block scales, shears or
    /// reflects, or the last row of a 4x4 matrix is not `[0, 0, 0, 1]` (from the `glam`
    /// feature's conversions).
    #[error("{what} is not a rigid transform: {reason}")]
    NotRigid {
        /// Which input (`"DAffine3"`, `"DMat4"`).
        what: &'static str,
        /// What is wrong, with the values found.
        reason: String,
    },
}

/// The library's result type.
pub type Result<T> = std::result::Result<T, Error>;
