//! # models
//!
//! The robot models of this folder and the facts about them that more than one crate needs, kept
//! here so that each has one source. The simulator (`sim`) and the controller (`controller`)
//! may not depend on each other, and `spatial` is a general library that knows no particular
//! robot; both depend on this crate instead.
//!
//! [`vehicle`]: the paper's load-carrying quadruped, `models/vehicle.urdf` (described, number by
//! number, in `models/README.md`).

#![warn(missing_docs)]
#![no_std]

/// The paper's vehicle, `models/vehicle.urdf`.
pub mod vehicle {
    /// The vehicle's URDF, embedded so that a crate can load it without a file.
    pub const URDF: &str = include_str!("../vehicle.urdf");

    /// The standing posture of one leg (hip roll, hip pitch, knee; rad) that puts the foot
    /// centre directly below the hip-pitch axis and 0.657 m below the torso centre, i.e. the
    /// torso 0.687 m above flat ground through 0.03 m foot spheres (models/README.md derives
    /// it). The same for every leg.
    pub const LEG_STANDING: [f64; 3] = [0.0, 0.3712672204085335, -0.7555451505893918];

    /// [`LEG_STANDING`] for the four legs in Pinocchio's joint order, FL, FR, RL, RR.
    pub const STANDING: [f64; 12] = {
        let [roll, pitch, knee] = LEG_STANDING;
        [roll, pitch, knee, roll, pitch, knee, roll, pitch, knee, roll, pitch, knee]
    };
}
