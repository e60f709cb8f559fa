//! # centroidal
//!
//! The torso half of the paper's controller (sections 3 and 4.1 of
//! `seed/trotting-control-paper.txt`):
//!
//! - [`TorsoModel`]: the torso as one rigid body (mass, centre of mass, inertia at the centre
//!   of mass) taken from a `spatial` [`Model`](spatial::Model); its mass can be replaced by an
//!   identified one. Its centroidal momentum matrix and drift are eqs. 11-12 for a torso whose
//!   legs are neglected, as the paper's eq. 8 neglects them.
//! - [`desired_wrench`]: eq. 14, the contact wrench that gives the torso desired accelerations.
//! - [`GrfQp`]: eq. 15, the ground reaction forces of the stance feet that best reproduce that
//!   wrench within friction pyramids, normal-force bounds and the legs' torque limits
//!   ([`LegActuation`]), on clarabel, with two solvers per contact pattern (without and with
//!   the torque rows) built once and updated every tick.
//! - [`stance_leg_torques`]: eq. 16, the joint torques that make a foot push on the ground.
//!
//! Conventions are Pinocchio's: six-dimensional quantities are linear first (the paper writes
//! angular first), gravity is `(0, 0, -9.81)`, and a wrench is a [`spatial::Force`] whose
//! `linear` part is the force and whose `angular` part is the moment about the torso's centre
//! of mass, both in world axes. A ground reaction force is the force the ground applies **on
//! the robot**.
//!
//! [`spatial`] and [`nalgebra`] are re-exported: their types appear in this API.

#![warn(missing_docs)]

mod error;
mod grf_qp;
mod model;
mod torques;
mod wrench;

pub use error::{Error, Result};
pub use grf_qp::{
    ContactProblem, FEET, FallbackReason, GraspMatrix, GrfQp, GrfSolution, LegActuation,
    QpSettings, QpStatus, grasp_matrix, wrench_tracking,
};
pub use model::TorsoModel;
/// nalgebra, the version whose vectors and matrices this API takes and returns.
pub use nalgebra;
/// spatial, whose `Force` and `Model` this API takes and returns.
pub use spatial;
pub use torques::stance_leg_torques;
pub use wrench::{TorsoAcceleration, desired_wrench, set_force_along};

/// The examples of `README.md`, run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
