//! The crate's error type.

use thiserror::Error;

/// An error of the `estimator` crate: something given to [`StateEstimator::new`] is invalid.
/// Messages carry only static text and numbers, so that building one allocates nothing.
///
/// [`StateEstimator::new`]: crate::StateEstimator::new
#[derive(Debug, Error, Clone, PartialEq)]
pub enum Error {
    /// A field of [`EstimatorParams`](crate::EstimatorParams) is out of its valid range.
    #[error("parameter {field} must be {requirement}, got {value}")]
    BadParameter {
        /// The field's name, as in `EstimatorParams` and its serialized form.
        field: &'static str,
        /// The value given.
        value: f64,
        /// What the field must be, e.g. "positive and finite".
        requirement: &'static str,
    },
    /// A field of [`ImuMount`](crate::ImuMount) is invalid: `rotation` is not a rotation
    /// matrix (orthonormal within 1e-6, determinant +1), or `position` is not finite.
    #[error("IMU mount {field} is invalid: {requirement}")]
    BadMount {
        /// `"rotation"` or `"position"`.
        field: &'static str,
        /// What it must be.
        requirement: &'static str,
    },
    /// The gravity vector is not finite or is zero.
    #[error("gravity must be finite and non-zero")]
    BadGravity,
    /// A field of [`InitialState`](crate::InitialState) is not finite.
    #[error("initial state {field} is not finite")]
    BadInitialState {
        /// `"position"`, `"orientation"` or `"feet"`.
        field: &'static str,
    },
}

/// The crate's result type.
pub type Result<T> = std::result::Result<T, Error>;
