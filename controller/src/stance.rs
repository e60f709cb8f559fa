//! The torso's errors in its terrain-heading frame, and the task-space PD of eq. 13 that
//! turns them into desired accelerations for the centroidal model.
//!
//! The terrain-heading frame `T` has the torso's yaw and the terrain's slope: its x axis
//! points forward along the ground, its z axis is the terrain normal. The desired attitude is
//! level with the ground (roll 0, pitch equal to the slope, which keeps the rear legs in
//! reach on a slope: see models/README.md); speeds and the height are measured in `T`, so
//! that on a slope "forward" means up the slope and "height" means above the ground along
//! its normal (eq. 35's `g cos beta` is gravity along that normal).

use centroidal::TorsoAcceleration;
use nalgebra::{Matrix3, Rotation3, Vector3};

use crate::params::TorsoGains;
use crate::state::{Command, Terrain};

/// The torso's state relative to the terrain-heading frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TorsoFrame {
    /// `T` in world axes (columns: forward, left, terrain normal).
    pub axes: Matrix3<f64>,
    /// The heading: `T`'s yaw about world z, that of the torso's x axis (rad, in `[-pi, pi]`).
    pub yaw: f64,
    /// Roll of the torso relative to `T` (rad).
    pub roll: f64,
    /// Pitch of the torso relative to `T` (rad).
    pub pitch: f64,
    /// Angular velocity in `T` axes (rad/s).
    pub angular_velocity: Vector3<f64>,
    /// Velocity of the torso frame's origin in `T` axes (m/s).
    pub velocity: Vector3<f64>,
    /// Height of the torso frame's origin above the terrain, along its normal (m).
    pub height: f64,
    /// The terrain point directly below the torso frame's origin (world).
    pub ground: Vector3<f64>,
}

impl TorsoFrame {
    /// The frame for a torso at `position` with orientation `rotation` (torso to world),
    /// moving with `velocity` and `angular_velocity` (world axes), over `terrain`.
    pub fn new(
        rotation: &Matrix3<f64>,
        position: &Vector3<f64>,
        velocity: &Vector3<f64>,
        angular_velocity: &Vector3<f64>,
        terrain: &Terrain,
    ) -> Self {
        let yaw = rotation[(1, 0)].atan2(rotation[(0, 0)]);
        // Pitching the heading frame by -beta about its y axis tilts its x axis up the slope.
        let axes = (Rotation3::from_axis_angle(&Vector3::z_axis(), yaw)
            * Rotation3::from_axis_angle(&Vector3::y_axis(), -terrain.slope))
        .into_inner();
        let relative = axes.transpose() * rotation;
        let roll = relative[(2, 1)].atan2(relative[(2, 2)]);
        let pitch = (-relative[(2, 0)]).clamp(-1.0, 1.0).asin();
        Self {
            axes,
            yaw,
            roll,
            pitch,
            angular_velocity: axes.transpose() * angular_velocity,
            velocity: axes.transpose() * velocity,
            height: (position.z - terrain.height) * terrain.slope.cos(),
            ground: Vector3::new(position.x, position.y, terrain.height),
        }
    }

    /// The point `clearance` above the terrain plane along its normal, at the horizontal
    /// position of `point`.
    pub fn above_ground(&self, point: &Vector3<f64>, clearance: f64) -> Vector3<f64> {
        let n = self.normal();
        let ground_z = self.ground.z
            - (n.x * (point.x - self.ground.x) + n.y * (point.y - self.ground.y)) / n.z;
        Vector3::new(point.x, point.y, ground_z + clearance / n.z)
    }

    /// The terrain normal (world axes).
    pub fn normal(&self) -> Vector3<f64> {
        self.axes.column(2).into_owned()
    }

    /// The commanded velocity along the ground, world axes.
    pub fn desired_velocity(&self, command: &Command) -> Vector3<f64> {
        self.axes * Vector3::new(command.forward_speed, command.lateral_speed, 0.0)
    }
}

/// Eq. 13: desired torso accelerations (world axes) from the PD loops on roll, pitch, yaw
/// rate, forward and lateral speed and height, all in the terrain-heading frame with
/// `alpha_d = beta_d = 0` relative to it and `z_d' = 0`. Angular accelerations about `T`'s
/// axes stand for the roll, pitch and yaw accelerations (small-angle reading of eq. 13).
/// Our addition: the yaw row adds `k_heading` times `heading_error`, the desired heading minus
/// the torso's (rad, module `heading`).
pub fn task_space_acceleration(
    gains: &TorsoGains,
    frame: &TorsoFrame,
    command: &Command,
    heading_error: f64,
) -> TorsoAcceleration {
    let w = &frame.angular_velocity;
    let angular = Vector3::new(
        -gains.roll[0] * frame.roll - gains.roll[1] * w.x,
        -gains.pitch[0] * frame.pitch - gains.pitch[1] * w.y,
        gains.yaw_rate * (command.yaw_rate - w.z) + gains.heading * heading_error,
    );
    let v = &frame.velocity;
    let mut linear = Vector3::new(
        gains.forward * (command.forward_speed - v.x),
        gains.lateral * (command.lateral_speed - v.y),
        gains.height[0] * (command.height - frame.height) - gains.height[1] * v.z,
    );
    let along_ground = linear.xy().norm();
    if along_ground > gains.max_acceleration {
        let scale = gains.max_acceleration / along_ground;
        (linear.x, linear.y) = (linear.x * scale, linear.y * scale);
    }
    TorsoAcceleration { linear: frame.axes * linear, angular: frame.axes * angular }
}
