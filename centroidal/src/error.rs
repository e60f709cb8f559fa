//! The crate's error type.

use thiserror::Error;

/// An error of the `centroidal` crate. Messages carry only static text and numbers, so that
/// building one allocates nothing.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum Error {
    /// The model has no free-flyer base, so it has no torso to control.
    #[error("the model has no floating base: its first joint must be a free-flyer")]
    NoFloatingBase,
    /// A mass that must be positive and finite is not.
    #[error("{what} must be positive and finite, got {value}")]
    BadMass {
        /// Which mass.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// A setting is out of its valid range.
    #[error("setting {what} is invalid: {value}")]
    BadSetting {
        /// Which setting.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// clarabel refused to build a solver (it should not, for the problems built here).
    #[error("clarabel could not build the force QP for contact pattern {pattern:#06b}")]
    SolverSetup {
        /// The contact pattern, bit `i` set for foot `i` in stance.
        pattern: usize,
    },
    /// An error of the dynamics library.
    #[error(transparent)]
    Spatial(#[from] spatial::Error),
}

/// The crate's result type.
pub type Result<T> = std::result::Result<T, Error>;
