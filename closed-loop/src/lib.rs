//! # closed-loop
//!
//! A quadruped in the loop: the trotting controller (`controller`) driving the plant (`sim`)
//! for any robot of `models`, and the rules every front end shares, each in one place. The
//! `trot` command line, the browser demo and the closed-loop tests all run robots through it.
//!
//! - [`Rig`]: the plant and the controller of one robot; each control period the plant's
//!   observation becomes the controller's state (with the terrain as the robot estimates it
//!   from its footholds), its torques drive the plant, and [`fall()`] watches the result.
//! - [`fall()`]: the one fall rule.
//! - [`Sample`]: the true state a run records, with one definition of each measured quantity
//!   (heights along the terrain's normal, speeds in the terrain-heading frame).
//! - [`metrics`]: errors over a window, the mass estimate's settle times, bounces bridged.
//! - [`loads`]: loads that land on the torso and leave it, sized to its top face.
//! - [`SpeedRamp`]: commands that follow a target at a bounded rate.
//! - [`scene`]: what a renderer draws (links, shapes, their placements, the ground), for the
//!   browser demo and the replays alike.
//!
//! `README.md` has an example.

#![warn(missing_docs)]

pub mod fall;
pub mod loads;
pub mod metrics;
mod ramp;
mod rig;
mod sample;
pub mod scene;

pub use fall::fall;
pub use ramp::SpeedRamp;
pub use rig::{Rig, SetupError, StateSource, Stop, TerrainSource, hip_half_base};
pub use sample::{Asked, Believed, Sample, heading_frame, heading_velocity, orientation};

/// controller, whose `Command`, `ControllerKind` and `Params` this API takes.
pub use controller;
/// models, whose `Description` says which robot is in the loop.
pub use models;
/// sim, whose `Plant` and `Scenario` this API takes and returns.
pub use sim;

/// The examples of `README.md`, run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
