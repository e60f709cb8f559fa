//! Heading hold: the desired heading, which integrates the commanded yaw rate, and the
//! torso's heading error from it. Both torso controllers add a spring on this error to their
//! yaw-rate loop (an addition to eq. 13's yaw row, `docs/equations.md`), so that a trot at zero
//! yaw rate keeps its heading and a turn keeps up with its command.

use std::f64::consts::{PI, TAU};

/// The largest heading error the hold acts on (rad, 15 degrees). Beyond it the desired heading
/// is dragged along with the torso (anti-windup), so that a push that turns the robot, or a yaw
/// rate it cannot follow, asks for no more than this error's correction.
pub const MAX_HEADING_ERROR: f64 = 15.0 * PI / 180.0;

/// The desired heading. It starts at the torso's heading on the first update (after
/// construction or [`HeadingHold::reset`]) and then integrates the commanded yaw rate.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HeadingHold {
    desired: Option<f64>,
}

impl HeadingHold {
    /// A hold that takes its heading from the first update.
    pub fn new() -> Self {
        Self::default()
    }

    /// Forgets the desired heading: the next update starts from the torso's.
    pub fn reset(&mut self) {
        self.desired = None;
    }

    /// The desired heading (rad, within [`MAX_HEADING_ERROR`] of the torso's at the last
    /// update, unwrapped), once an update has set it.
    pub fn desired(&self) -> Option<f64> {
        self.desired
    }

    /// Advances the desired heading by `yaw_rate * dt` (rad/s, s) and returns its error from
    /// the torso's `heading` (rad): desired minus measured, wrapped to `[-pi, pi)` and at most
    /// [`MAX_HEADING_ERROR`] either way, the desired heading dragged to that bound.
    pub fn update(&mut self, heading: f64, yaw_rate: f64, dt: f64) -> f64 {
        let desired = self.desired.map_or(heading, |d| d + yaw_rate * dt);
        let error = wrap(desired - heading).clamp(-MAX_HEADING_ERROR, MAX_HEADING_ERROR);
        // Bounded without a wrap: the heading is, and the error is.
        self.desired = Some(heading + error);
        error
    }
}

/// `angle` wrapped to `[-pi, pi)` (rad).
pub fn wrap(angle: f64) -> f64 {
    (angle + PI).rem_euclid(TAU) - PI
}
