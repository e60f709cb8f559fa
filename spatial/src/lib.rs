//! # spatial
//!
//! Rigid-body dynamics for kinematic trees with a fixed or floating base: spatial algebra,
//! URDF models and Featherstone's recursive algorithms, in Pinocchio's conventions and checked
//! against Pinocchio.
//!
//! A [`Model`] is the immutable description of a robot (from [`urdf`] or [`ModelBuilder`]); a
//! [`Data`] is the workspace that the algorithms fill. Configuration `q` and velocity `v` are
//! laid out as Pinocchio lays them: a free-flyer base takes `[x, y, z, qx, qy, qz, qw]` in q
//! and `[v, w]` (in the base frame) in v; six-dimensional quantities are linear first.
//!
//! ```
//! use spatial::{urdf, Data};
//!
//! let xml = r#"<robot name="arm">
//!   <link name="base"/>
//!   <link name="upper"><inertial><mass value="2"/><origin xyz="0 0 0.25"/>
//!     <inertia ixx="0.01" iyy="0.01" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
//!   <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
//!     <axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="50" velocity="5"/></joint>
//! </robot>"#;
//! let model = urdf::from_str(xml, urdf::Root::Fixed).unwrap();
//! let mut data = Data::new(&model);
//! let tau = spatial::rnea(&model, &mut data, &[0.0], &[0.0], &[0.0]).unwrap();
//! assert!(tau[0].abs() < 1e-12); // the arm hangs straight up: no gravity torque
//! ```
//!
//! The `glam` feature adds conversions to and from glam's types for rendering and games
//! (module `glam_interop`, and glam re-exported as `spatial::glam`).
//!
//! [`nalgebra`] and [`rand`] are re-exported: their types appear in this API.

#![warn(missing_docs)]

pub mod algebra;
mod algorithms;
mod data;
mod error;
#[cfg(feature = "glam")]
pub mod glam_interop;
pub mod model;
pub mod urdf;

pub use algebra::{Force, Inertia, Matrix3, Matrix6, Motion, SE3, Vector3, Vector6};
pub use algorithms::*;
pub use data::Data;
pub use error::{Error, Result};
/// glam, the version whose types [`glam_interop`] converts to and from.
#[cfg(feature = "glam")]
pub use glam;
pub use model::{
    Frame, FrameKind, Geometry, GeometryRole, InertiaCheck, Joint, JointKind, JointLimits, Model,
    ModelBuilder, ModelWarning, Shape,
};
/// nalgebra, the version whose matrices and vectors this API takes and returns.
pub use nalgebra;
/// rand, the version whose `Rng` [`random_configuration`] draws from.
pub use rand;

/// The examples of `README.md`, run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
