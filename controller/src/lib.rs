//! # controller
//!
//! The paper's trotting controller (sections 4 and 5 of `seed/trotting-control-paper.txt`)
//! and the virtual-model-control baseline it is compared with, behind one API:
//! a [`RobotState`] (what a state estimator gives) and a [`Command`] go in, joint torques and
//! [`Diagnostics`] come out of [`Controller::tick`].
//!
//! - [`gait`]: the trot schedule (diagonal pairs), with standing, starting and stopping.
//! - [`swing`]: footholds (Raibert's rule), lift-and-touchdown profiles, and the swing legs'
//!   virtual spring-dampers (eqs. 17-18) with an inertial feed-forward.
//! - [`stance`]: the torso's task-space PD (eq. 13), giving the accelerations that
//!   [`centroidal`] turns into a wrench (eq. 14), forces (eq. 15) and torques (eq. 16).
//! - [`smc`]: the adaptive sliding-mode height controller and the mass identification
//!   (eqs. 21-39).
//! - [`vmc`]: the baseline: virtual spring-dampers on the torso with a fixed nominal mass.
//! - [`Params`]: every gain and setting, one serde struct with the paper's values where it
//!   gives them.
//!
//! The controller never sees the simulator: drive it from any plant or robot that reports the
//! base pose and twist and the joint positions and velocities.
//!
//! ```
//! use controller::{Command, Controller, ControllerKind, Params, RobotState};
//!
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../models/vehicle.urdf");
//! let model = spatial::urdf::from_path(path, spatial::urdf::Root::FreeFlyer)?;
//! let mut controller = Controller::new(model, Params::default(), ControllerKind::CentroidalSmc)?;
//! // Standing in the nominal posture, torso 0.687 m above flat ground (Pinocchio layout).
//! let mut q = [0.0; 19];
//! (q[2], q[6]) = (0.687, 1.0);
//! for leg in 0..4 {
//!     (q[8 + 3 * leg], q[9 + 3 * leg]) = (0.371267, -0.755545);
//! }
//! let state = RobotState::from_generalized(0.0, &q, &[0.0; 18])?;
//! let out = controller.tick(&state, &Command::default())?;
//! // It asks the ground for the estimated weight: the torso's 150 kg at start.
//! assert!((out.diagnostics.desired_wrench.linear.z - 150.0 * 9.81).abs() < 1e-6);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

mod controller;
mod error;
pub mod gait;
mod params;
mod robot;
pub mod smc;
pub mod stance;
mod state;
pub mod swing;
pub mod vmc;

pub use controller::{Controller, ControllerKind, Diagnostics, Output};
pub use error::{Error, Result};
pub use params::{
    GaitParams, Params, RobotParams, SmcParams, StanceParams, SwingParams, TorsoGains, VmcParams,
};
pub use state::{Command, JOINTS, LEGS, RobotState, Terrain};
