//! What goes into a tick: the robot's state and the operator's command.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

use crate::gait::{Gait, GaitMode};
use crate::{Error, Result};

/// Legs, in the order of every per-leg array: [`models::LEG_NAMES`] (FL, FR, RL, RR), whatever
/// the URDF calls them.
pub const LEGS: usize = 4;
/// Actuated joints: three per leg. Joint arrays are in the model's order (that of `v[6..]`).
pub const JOINTS: usize = 3 * LEGS;

/// The terrain under the torso, as the robot believes it to be: a plane.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Terrain {
    /// Height (m, world z) of the ground directly below the torso frame's origin.
    pub height: f64,
    /// Slope angle beta (rad) in the heading direction: positive when the ground rises ahead.
    /// The terrain is level across the heading. 0 on flat ground.
    pub slope: f64,
    /// How far the ground strays from that plane (m, at least 0): the swing feet clear it
    /// by this much more. 0 on a plane.
    pub roughness: f64,
}

/// The robot's state, as a state estimator (or a simulator) reports it.
///
/// The base (torso) pose is in the world; its twist is in **world axes** (Pinocchio's
/// LOCAL_WORLD_ALIGNED): the linear velocity of the torso frame's origin and the angular
/// velocity, both expressed in the world. Use [`RobotState::from_generalized`] to build one
/// from Pinocchio-layout `q` and `v` (whose base twist is in the base frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotState {
    /// Time (s); it must not decrease from tick to tick.
    pub time: f64,
    /// Position of the torso frame's origin in the world (m).
    pub base_position: Vector3<f64>,
    /// Orientation of the torso, torso to world.
    pub base_orientation: UnitQuaternion<f64>,
    /// Linear velocity of the torso frame's origin, world axes (m/s).
    pub base_linear_velocity: Vector3<f64>,
    /// Angular velocity of the torso, world axes (rad/s).
    pub base_angular_velocity: Vector3<f64>,
    /// Joint positions (rad), in the model's order (that of `q[7..]`).
    pub joint_positions: [f64; JOINTS],
    /// Joint velocities (rad/s), in the model's order (that of `v[6..]`).
    pub joint_velocities: [f64; JOINTS],
    /// Foot contact flags in leg order (FL, FR, RL, RR) if the robot senses them; `None`
    /// trusts the gait schedule.
    pub contacts: Option<[bool; LEGS]>,
    /// The terrain below the torso.
    pub terrain: Terrain,
}

impl RobotState {
    /// A state from a free-flyer configuration `q = [x, y, z, qx, qy, qz, qw, 12 joints]` and
    /// velocity `v = [v_base, w_base, 12 joint rates]` with the base twist in the **base**
    /// frame and the joints in the model's order (Pinocchio's layout, and `spatial`'s), on
    /// flat ground at height 0, without contact flags. The quaternion is normalised.
    pub fn from_generalized(time: f64, q: &[f64], v: &[f64]) -> Result<Self> {
        check_length("q", 7 + JOINTS, q.len())?;
        check_length("v", 6 + JOINTS, v.len())?;
        if q.iter().chain(v).any(|x| !x.is_finite()) {
            return Err(Error::NonFinite { what: "q or v" });
        }
        let quaternion = Quaternion::new(q[6], q[3], q[4], q[5]);
        if quaternion.norm() == 0.0 {
            return Err(Error::ZeroQuaternion);
        }
        let orientation = UnitQuaternion::from_quaternion(quaternion);
        let rotation = orientation.to_rotation_matrix();
        Ok(Self {
            time,
            base_position: Vector3::new(q[0], q[1], q[2]),
            base_orientation: orientation,
            base_linear_velocity: rotation * Vector3::new(v[0], v[1], v[2]),
            base_angular_velocity: rotation * Vector3::new(v[3], v[4], v[5]),
            joint_positions: std::array::from_fn(|i| q[7 + i]),
            joint_velocities: std::array::from_fn(|i| v[6 + i]),
            contacts: None,
            terrain: Terrain::default(),
        })
    }

    /// Checks that every number is finite.
    pub(crate) fn check(&self) -> Result<()> {
        let vectors = [self.base_position, self.base_linear_velocity, self.base_angular_velocity];
        let finite = self.time.is_finite()
            && vectors.iter().all(|v| v.iter().all(|x| x.is_finite()))
            && self.base_orientation.coords.iter().all(|x| x.is_finite())
            && self.joint_positions.iter().chain(&self.joint_velocities).all(|x| x.is_finite())
            && self.terrain.height.is_finite()
            && self.terrain.slope.is_finite()
            && self.terrain.roughness.is_finite()
            && self.terrain.roughness >= 0.0;
        if finite { Ok(()) } else { Err(Error::NonFinite { what: "robot state" }) }
    }
}

fn check_length(what: &'static str, expected: usize, got: usize) -> Result<()> {
    if expected == got { Ok(()) } else { Err(Error::Dimension { what, expected, got }) }
}

/// What the operator asks for. Speeds are along the terrain in the heading frame.
///
/// The speeds and the yaw rate are followed while the vehicle steps in any gait (starting,
/// stopping and changing gait included). Standing, its feet stay planted, so the torso cannot
/// travel: it holds still over them whatever the speeds say, and follows them once `gait`
/// asks for one that steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command {
    /// Forward speed (m/s).
    pub forward_speed: f64,
    /// Lateral speed (m/s, positive to the left).
    pub lateral_speed: f64,
    /// Yaw rate (rad/s, positive counter-clockwise seen from above).
    pub yaw_rate: f64,
    /// Height of the torso frame's origin above the terrain, along its normal (m).
    pub height: f64,
    /// The gait. A change finishes the swings in progress, then, with all four feet down,
    /// starts the new gait's cycle ([`Gait::Stand`]: stands).
    pub gait: Gait,
}

impl Command {
    /// Stand still with the torso `height` above the terrain (m).
    pub fn standing(height: f64) -> Self {
        Self { forward_speed: 0.0, lateral_speed: 0.0, yaw_rate: 0.0, height, gait: Gait::Stand }
    }

    /// The command as the controller follows it in gait `mode`: standing, without the speeds
    /// and the yaw rate (see [`Command`]).
    pub(crate) fn as_followed(&self, mode: GaitMode) -> Command {
        match mode {
            GaitMode::Standing => {
                Command { forward_speed: 0.0, lateral_speed: 0.0, yaw_rate: 0.0, ..*self }
            }
            _ => *self,
        }
    }

    /// Checks that every number is finite.
    pub(crate) fn check(&self) -> Result<()> {
        let all = [self.forward_speed, self.lateral_speed, self.yaw_rate, self.height];
        if all.iter().all(|x| x.is_finite()) {
            Ok(())
        } else {
            Err(Error::NonFinite { what: "command" })
        }
    }
}
