//! # sim
//!
//! The light plant of the paper reproduction: a floating-base articulated-body simulator built
//! on `spatial`, with compliant ground contact, slopes, and a payload box that falls onto the
//! torso, slides, settles, and is lifted off.
//!
//! - [`Scenario`]: everything a run needs, as JSON data (serde, unknown fields refused).
//! - [`Plant`]: built from a scenario; [`Plant::observe`] gives what a state estimator would
//!   give, [`Plant::step`] advances one control period with the controller's joint torques.
//! - The step: contact forces at the current state become generalized forces `J^T f`, the
//!   articulated-body algorithm gives the accelerations, and a semi-implicit Euler step on the
//!   configuration manifold advances the state (`v += dt a`, `q = integrate(q, v dt)`), a few
//!   sub-steps per control period.
//!
//! [`spatial`] and [`nalgebra`] are re-exported: their types appear in this API.
//!
//! The core has no threads, no clock and no files (a URDF path aside), so it builds for
//! `wasm32-unknown-unknown`. The same scenario and torques give bit-identical trajectories on
//! one platform.
//!
//! ## Contact model and parameters
//!
//! Contact points are the model's collision spheres (the vehicle's feet, r = 0.03 m), the
//! corners of its collision boxes (the torso), and spheres the scenario adds (the vehicle's
//! knees, r = 0.04 m at each knee axis), against the terrain's planes. Per point, with
//! penetration `d` and penetration rate `d_dot`:
//!
//! - normal (Hunt-Crossley): `f_n = max(0, k d^1.5 (1 + c d_dot))`, zero at first touch, never
//!   pulling;
//! - friction: a spring-damper `-k_t s - b_t u_t` from a stick anchor, capped at `mu f_n`; at
//!   the cap the anchor is dragged so the spring alone carries `mu f_n` (Coulomb sliding).
//!
//! Ground defaults ([`ContactParams::default`]):
//!
//! | parameter | value | why |
//! |---|---|---|
//! | `k` | 8e6 N/m^1.5 | the loaded 270 kg vehicle on two feet (1324 N a foot) sinks 3.0 mm; unloaded on four, 1.6 mm |
//! | `c` | 2 s/m | restitution about `1 - 1.33 v`: impacts above 0.75 m/s end without rebound; standing, the vertical mode (about 16 Hz) decays in 0.1 s |
//! | `mu` | 0.8 | rubber feet on a dry floor |
//! | `k_t` | 5e5 N/m | a stance foot under 1324 N stretches its stick spring by 2 mm before it slides |
//! | `b_t` | 1e3 N s/m | damps the stick spring of a foot's 1.3 kg of tangential mass (damping ratio 0.6) |
//!
//! The load on the torso ([`ContactParams::load_default`]) has the same compliance and
//! `mu = 0.5`; its bottom and top faces are sampled by a 3 x 3 grid of points (corners
//! included) that press on the torso's top face, and its corners touch the ground.
//!
//! ## Step
//!
//! The contact forces are explicit, so the sub-step is set by the lightest mass a contact
//! moves: a foot moves 1.3 kg sideways and 2.2 kg vertically on a bent leg (`(J M^-1 J^T)^-1`
//! at the standing posture, the joints free within a sub-step since torques are held). Per unit
//! mass, semi-implicit Euler on a spring-damper needs `b dt / m < 2` and
//! `k dt^2 / m < 4 - 2 b dt / m`. The normal damping is `b = c f_n`: at `dt` = 0.5 ms it stays
//! stable up to 4.4 kN on a bent leg, 3.3 times a trotting foot's static load; at 1 ms only
//! 2.2 kN. Measured on feet slammed down by a stomping PD with the load on (tests/substep.rs):
//! at 0.5 ms the peak foot force is 3855 N, against 3842 N at 0.125 ms; at 1 ms the feet chatter
//! (9 kN peaks). Default: a 1 ms control period of two 0.5 ms sub-steps
//! ([`Integration::default`]).
//!
//! A light load is lighter than any foot, and the same stiffness would make it diverge (a 1 kg
//! box on the torso at 0.5 ms did). So the load's contacts, on the torso and on the ground, get
//! their gains lowered to what the sub-step takes for its mass: the stick spring and damper
//! scaled down, the normal force linear beyond the depth where its stiffness would be too
//! high, the normal damping capped. For the paper's 0.6 x 0.3 x 0.2 m box on the default grid
//! and sub-step, boxes of 30 kg or more keep the scenario's parameters exactly (no cap engaged
//! in drops from 10 and 50 cm onto the standing vehicle); loads from 10 g up land and settle.

#![warn(missing_docs)]

mod contact;
mod error;
mod integrator;
pub mod mjcf;
mod payload;
mod plant;
mod scenario;
mod sensor;
mod terrain;

pub use contact::{ContactParams, ContactPoint, ContactReport, PointKind};
pub use error::{Result, SimError};
/// nalgebra, the version whose `UnitQuaternion` this API returns.
pub use nalgebra;
pub use payload::LoadState;
pub use plant::{Plant, Report};
pub use scenario::{
    ContactSpec, Event, ExtraSphere, Gravity, InitialState, Integration, JointDynamics, LoadDrop,
    LoadRemoval, ModelSpec, Push, Scenario, UrdfSource, VEHICLE_HEIGHT, VEHICLE_HIP_HALF_BASE,
    VEHICLE_KNEE_RADIUS, VEHICLE_STANDING, VEHICLE_URDF,
};
pub use sensor::{Noise, Observation, SensorModel};
/// spatial, whose `Model`, `SE3` and `Vector3` this API takes and returns.
pub use spatial;
pub use terrain::Terrain;

/// The examples of `README.md`, run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
