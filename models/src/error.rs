//! What can go wrong with a description.

use thiserror::Error;

/// An error of this crate: each names what it found and the key, joint or file at fault.
#[derive(Debug, Error)]
pub enum Error {
    /// The URDF could not be read or is not a model.
    #[error("the URDF: {0}")]
    Urdf(#[from] spatial::Error),
    /// A file could not be read.
    #[error("cannot read '{path}': {message}")]
    Io {
        /// The file.
        path: String,
        /// The system's message.
        message: String,
    },
    /// The description's JSON is not a description (an unknown key, a missing one, a wrong
    /// type); the message names it and shows its line.
    #[error("the description: {0}")]
    Parse(String),
    /// A value out of range.
    #[error("the description's `{key}` {message}")]
    Value {
        /// The key, e.g. `legs[FL].standing[2]`.
        key: String,
        /// What is wrong with it.
        message: String,
    },
    /// The description names a joint or frame the model lacks.
    #[error("the description's `{key}` names {what} '{name}', which the URDF does not have")]
    UnknownName {
        /// The key.
        key: String,
        /// `joint` or `frame`.
        what: &'static str,
        /// The name given.
        name: String,
    },
    /// The model is not a quadruped the loop can drive.
    #[error("not a quadruped the loop can drive: {0}")]
    Model(String),
    /// No built-in robot of that name.
    #[error("no built-in robot is named '{name}' (the built-in robots: {known})")]
    UnknownRobot {
        /// The name asked for.
        name: String,
        /// The names there are.
        known: String,
    },
}

/// `Result` with this crate's [`enum@Error`].
pub type Result<T> = std::result::Result<T, Error>;
