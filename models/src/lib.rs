//! # models
//!
//! Quadrupeds as a legged-robot loop needs to know them. A [`Description`] says, for one robot,
//! which URDF it is, which joints make its four legs and where its feet are, how it stands,
//! where a load lands on its torso, and the contact geometry its URDF lacks. It is data (JSON),
//! and it can be derived from a bare URDF ([`Description::derive`]) for a user to check and
//! edit. The simulator (`sim`) and the controller (`controller`) may not depend on each other,
//! and `spatial` is a general library that knows no particular robot: both take their robot
//! from here.
//!
//! Built in ([`BUILTIN`]): the paper's vehicle, `models/vehicle.urdf` (described, number by
//! number, in `models/README.md`), and five quadrupeds of example-robot-data 6.0.0 whose URDFs
//! are in `models/urdf/`.
//!
//! ```
//! let go1 = models::Description::builtin("go1")?;
//! let model = go1.model()?;
//! assert_eq!(model.nv(), 18);
//! assert_eq!(go1.legs.map(|l| l.name), ["FL", "FR", "RL", "RR"]);
//! # Ok::<(), models::Error>(())
//! ```

#![warn(missing_docs)]

mod derive;
mod description;
mod error;

pub use derive::{MAX_STANDING_REACH, STANDING_EFFORT, STANDING_REACH};
pub use description::{
    BUILTIN, Description, LEG_NAMES, Leg, Sphere, TopFace, TorsoModel, UrdfSource, builtin_urdf,
};
pub use error::{Error, Result};
/// spatial, whose `Model` this API returns.
pub use spatial;

/// The paper's vehicle, `models/vehicle.urdf`.
pub mod vehicle {
    /// The vehicle's URDF, embedded so that a crate can load it without a file.
    pub const URDF: &str = include_str!("../vehicle.urdf");
}

/// The examples of `README.md`, run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
