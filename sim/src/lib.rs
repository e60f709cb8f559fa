//! # sim
//!
//! The light plant of the paper reproduction: a floating-base articulated-body simulator built
//! on `spatial`, for any quadruped that [`models`] describes (the paper's vehicle by default),
//! with compliant ground contact, slopes, and a payload box that falls onto the torso, slides,
//! settles, and is lifted off.
//!
//! - [`Scenario`]: everything a run needs, as JSON data (serde, unknown fields refused); its
//!   [`Robot`] is a built-in robot, a [`models::Description`] or a bare URDF.
//! - [`Plant`]: built from a scenario; [`Plant::observe`] gives what a state estimator would
//!   give (foot contacts in leg order FL, FR, RL, RR) and the raw sensors such an estimator
//!   reads (an [`Imu`] on the torso, [`Encoders`] on the joints: [`Observation`]),
//!   [`Plant::step`] advances one control period with the controller's joint torques.
//! - The step: contact forces and joint-limit torques at the current state become generalized
//!   forces, the articulated-body algorithm gives the accelerations, and a semi-implicit Euler
//!   step on the configuration manifold advances the state (`v += dt a`,
//!   `q = integrate(q, v dt)`), a few sub-steps per control period.
//!
//! [`spatial`], [`nalgebra`] and [`models`] are re-exported: their types appear in this API.
//!
//! The core has no threads, no clock and no files (a URDF path aside), so it builds for
//! `wasm32-unknown-unknown`. The same scenario and torques give bit-identical trajectories on
//! one platform.
//!
//! ## Robots
//!
//! With a description, the model is [`models::Description::model`]; the robot starts at the
//! description's standing posture and height; each leg's foot is a sphere of its `foot_radius`
//! at its `foot` frame (the foot body's collision sphere that holds the frame, or one added
//! there, [`PointKind::Foot`]); the extra spheres are its `contact_spheres`; a load
//! lands on its `top_face`. A bare URDF keeps the plain rules: its collision spheres are its
//! feet (model order), a load lands on its base's first collision box, it starts at its neutral
//! configuration with its lowest contact point on the ground.
//!
//! ## Contact model and parameters
//!
//! Contact points are the feet, the model's collision spheres, the corners of its collision
//! boxes (the torso; for a base without a box, the box below the description's top face), and
//! the extra spheres (the vehicle's knees, r = 0.04 m at each knee axis), against the terrain's
//! planes. Per point, with penetration `d` and penetration rate `d_dot`:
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
//! | `b_t` | 1e3 N s/m | damps the stick spring of a foot's 1.4 kg of tangential mass (damping ratio 0.6) |
//!
//! The load on the torso ([`ContactParams::load_default`]) has the same compliance and
//! `mu = 0.5`; its bottom and top faces are sampled by a 3 x 3 grid of points (corners
//! included) that press on the torso's top face, and its corners touch the ground.
//!
//! ## Gains the sub-step can take
//!
//! The contact forces are explicit. Per mode of inverse mass `r`, a stiffness `k` and damping
//! `b` make `a = k r dt^2` and `b r dt`, and semi-implicit Euler is stable for `a + 2 b < 4`
//! and `b < 2`. Every contact law is the scenario's with only what the sub-step cannot take
//! lowered: the stick spring and damper scaled together to `a + 2 b <= 1`, the normal force
//! linear (at `a = 0.5`) beyond the depth where Hertz's stiffness would be higher, the normal
//! damping `c f_n` capped at `b = 1.5`. A robot's contact point takes its own `r`, at the
//! initial configuration, from `G = J M^-1 J^T` at the point where it touches: `n^T G n` along
//! the terrain's normal for the normal gains, the largest eigenvalue of `G` across it for the
//! stick gains. The load takes one rate for both, the largest eigenvalue of
//! `M^-1 sum_p J_p^T J_p` over its points (25.3/m for the 0.6 x 0.3 x 0.2 m box on its grid).
//!
//! | at 0.5 ms | mass across | mass along the normal | lowered |
//! |---|---|---|---|
//! | the vehicle's foot | 1.39 kg | 4.28 kg | nothing: stick `a + 2 b` = 0.81, Hertz to 0.51 m (past its 0.03 m radius), damping uncapped to 6.4 kN of spring force |
//! | Solo12's foot | 26 g | 37 g | stick gains x 0.023; linear from 0.038 mm (1.9 N) at 74 kN/m; damping capped at 111 N s/m |
//! | the 60 kg load | 2.4 kg (grid) | 2.4 kg | nothing in drops from 10 and 50 cm (boxes from 30 kg up) |
//!
//! The vehicle's feet slammed down by a stomping PD with the load on peak at 3855 N with no
//! lowered gain acting; the peak is within 0.4 % of the one at 0.125 ms; at 1 ms the feet
//! chatter (8.2 kN). Default: a 1 ms control period of two 0.5 ms sub-steps
//! ([`Integration::default`]).
//!
//! ## Joint limits
//!
//! Beyond a finite position limit a joint feels `-k (q - limit) - b qdot_out` (`qdot_out` its
//! rate away from the range when positive; nothing inside the limits), with `k = I w^2`,
//! `b = 2 I w`: a critically damped mode of undamped period 10 sub-steps
//! (`w` = 1257 rad/s at 0.5 ms) for the inertia `I = 1 / (A_jj rho_j)` the joint moves at the
//! current configuration (`A = M^-1`; `rho_j` >= 1 its coupling to the other joints beyond a
//! limit). [`JointDynamics::position_limits`] turns them off.

#![warn(missing_docs)]

mod contact;
mod error;
mod integrator;
mod limits;
pub mod mjcf;
mod payload;
mod plant;
mod robot;
mod scenario;
mod sensor;
mod terrain;

pub use contact::{ContactParams, ContactPoint, ContactReport, PointKind};
pub use error::{Result, SimError};
/// models, whose `Description` and `UrdfSource` this API takes.
pub use models;
/// nalgebra, the version whose `UnitQuaternion` this API returns.
pub use nalgebra;
pub use payload::LoadState;
pub use plant::{Plant, Report};
pub use scenario::{
    ContactSpec, Event, ExtraSphere, Gravity, InitialState, Integration, JointDynamics, LoadDrop,
    LoadRemoval, ModelSpec, Push, Robot, Scenario,
};
pub use sensor::{
    Accelerometer, Encoders, Gyroscope, Imu, ImuReading, Noise, Observation, SensorModel,
};
/// spatial, whose `Model`, `SE3` and `Vector3` this API takes and returns.
pub use spatial;
pub use terrain::{Step, Terrain};

/// The examples of `README.md`, run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
