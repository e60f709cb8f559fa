//! The crate's error type: every failure names its culprit (an index, a field, a contact) and,
//! during a run, the simulated time.

use thiserror::Error;

/// An error of the plant.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SimError {
    /// A scenario could not be parsed (serde's message, with the field and the line).
    #[error("scenario: {0}")]
    Parse(String),
    /// A scenario field holds a value the plant cannot use.
    #[error("scenario field `{field}`: {message}")]
    Invalid {
        /// Path of the field, e.g. `events[1].mass`.
        field: String,
        /// What is wrong with it.
        message: String,
    },
    /// An input vector has the wrong length.
    #[error("{what} has length {got}, but the plant needs {expected}")]
    Dimension {
        /// Which input.
        what: &'static str,
        /// The length the plant needs.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// An input or a state holds a NaN or an infinity.
    #[error("{what}[{index}] is not finite ({value}) at t = {time} s")]
    NonFinite {
        /// Which vector (`"tau"`, `"q"`, `"v"`, `"load v"`).
        what: &'static str,
        /// The first bad index.
        index: usize,
        /// The value found there.
        value: f64,
        /// Simulated time (s).
        time: f64,
    },
    /// The simulation blew up: the run stops rather than continue on garbage.
    #[error("divergence at t = {time} s: {reason}")]
    Divergence {
        /// Simulated time (s).
        time: f64,
        /// What was seen, with the culprit named.
        reason: String,
    },
    /// An error of the dynamics library.
    #[error("dynamics: {0}")]
    Dynamics(#[from] spatial::Error),
}

/// The crate's result type.
pub type Result<T> = std::result::Result<T, SimError>;

/// An [`SimError::Invalid`] for `field`.
pub(crate) fn invalid(field: impl Into<String>, message: impl Into<String>) -> SimError {
    SimError::Invalid { field: field.into(), message: message.into() }
}

/// The first non-finite entry of `x` as an error, if any.
pub(crate) fn check_finite(what: &'static str, x: &[f64], time: f64) -> Result<()> {
    match x.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(SimError::NonFinite { what, index, value: x[index], time }),
        None => Ok(()),
    }
}
