//! The desired contact wrench of eq. 14.

use nalgebra::{Matrix3, Vector3};
use spatial::{Force, Motion};

use crate::TorsoModel;

/// Desired accelerations of the torso: of its centre of mass and angular, both in world axes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TorsoAcceleration {
    /// Acceleration of the centre of mass (m/s^2), world axes.
    pub linear: Vector3<f64>,
    /// Angular acceleration (rad/s^2), world axes.
    pub angular: Vector3<f64>,
}

/// Eq. 14: the wrench the ground must apply on the torso, at its centre of mass in world axes,
/// for the torso to have the accelerations `acc`:
/// `A_G1 a + dA_G1 v + X^T tau_g1 = (m (a - g), I_w alpha + w x I_w w)`, with `I_w` the world
/// inertia at `rotation` and `w` the angular velocity (world axes). The gravity term of
/// eq. 14 is `-m g` for the force and nothing for the moment, since gravity acts at the centre
/// of mass.
pub fn desired_wrench(
    torso: &TorsoModel,
    rotation: &Matrix3<f64>,
    angular_velocity: &Vector3<f64>,
    acc: &TorsoAcceleration,
    gravity: &Vector3<f64>,
) -> Force {
    let inertial =
        torso.centroidal_map(rotation) * Motion::new(acc.linear, acc.angular).to_vector();
    let drift = torso.momentum_drift(rotation, angular_velocity);
    let weight = Force::new(-torso.mass() * gravity, Vector3::zeros());
    Force::from_vector(&inertial) + drift + weight
}

/// Replaces the component of the wrench's force along the unit vector `direction` by `value`,
/// keeping the other components: this is how the sliding-mode height force takes the height
/// row of the wrench (section 5.2).
pub fn set_force_along(wrench: &mut Force, direction: &Vector3<f64>, value: f64) {
    let current = wrench.linear.dot(direction);
    wrench.linear += (value - current) * direction;
}
