//! The crate's error type.

use thiserror::Error;

/// An error of the controller. A tick's errors carry only static text and numbers, so that
/// reporting one allocates nothing.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum Error {
    /// A state or command value is NaN or infinite.
    #[error("{what} is not finite")]
    NonFinite {
        /// Which input.
        what: &'static str,
    },
    /// The base quaternion of a configuration is zero, so it is no orientation.
    #[error("the base quaternion is zero")]
    ZeroQuaternion,
    /// The state's time is earlier than the previous tick's.
    #[error("time went backwards: {now} s after {previous} s (call reset() to start again)")]
    TimeWentBackwards {
        /// The previous tick's time.
        previous: f64,
        /// This tick's time.
        now: f64,
    },
    /// A generalized position or velocity vector has the wrong length.
    #[error("{what} has length {got}, but the model needs {expected}")]
    Dimension {
        /// `"q"` or `"v"`.
        what: &'static str,
        /// The length the model needs.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// A parameter is out of its valid range.
    #[error("parameter {what} is invalid: {value}")]
    BadParameter {
        /// Which parameter.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// The model does not have the legs, joints or feet the parameters name.
    #[error("the model does not fit the controller: {0}")]
    Model(String),
    /// An error of the centroidal layer.
    #[error(transparent)]
    Centroidal(#[from] centroidal::Error),
    /// An error of the dynamics library.
    #[error(transparent)]
    Spatial(#[from] spatial::Error),
}

/// The crate's result type.
pub type Result<T> = std::result::Result<T, Error>;
