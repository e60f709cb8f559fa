//! Swing legs: where a foot lands (a Raibert-style foothold rule), how it gets there (a
//! quintic lift-and-touchdown profile), and the virtual spring-damper that pulls it along
//! (eqs. 17-18).
//!
//! The paper takes its trajectory from its reference \[33\], which it does not give; this is
//! our choice. Over the swing, with `t` the fraction done:
//! - along the ground the foot moves from lift-off to foothold by the quintic smoothstep
//!   `10 t^3 - 15 t^4 + 6 t^5`, which starts and ends with zero velocity and acceleration;
//! - along the terrain normal it rises by `h * 64 t^3 (1 - t)^3`, which peaks at `h` (0.08 m)
//!   at mid-swing and also starts and ends with zero velocity and acceleration, so the foot
//!   lifts off and touches down vertically and softly.
//!
//! The foothold is re-planned every tick (the target moves smoothly, so the swing follows
//! velocity changes), in the horizontal plane:
//! `p_f = hip(t_touchdown) + v_d T_stance / 2 + k_v (v - v_d)`, where `hip(t_touchdown)` is
//! the point below the hip (the foot's nominal position) carried forward at the measured
//! velocity `v` over the rest of the swing, `v_d T_stance / 2` centres the stance on the hip,
//! and `k_v (v - v_d)` steps towards a velocity error to correct it. The step from the hip is
//! limited to a maximum length, and the foot centre is placed one foot radius above the
//! terrain plane.

use nalgebra::{Matrix3, Vector3};

use crate::params::SwingParams;

/// A point of a foot trajectory, world frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FootTarget {
    /// Position (m).
    pub position: Vector3<f64>,
    /// Velocity (m/s).
    pub velocity: Vector3<f64>,
}

/// The quintic smoothstep `10 t^3 - 15 t^4 + 6 t^5` and its derivative in `t`, for `t` in
/// `[0, 1]` (clamped).
pub fn smoothstep(t: f64) -> (f64, f64) {
    let t = t.clamp(0.0, 1.0);
    let value = t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
    let slope = 30.0 * t * t * (1.0 - t) * (1.0 - t);
    (value, slope)
}

/// The lift profile `64 t^3 (1 - t)^3` (1 at mid-swing) and its derivative in `t`.
pub fn lift(t: f64) -> (f64, f64) {
    let t = t.clamp(0.0, 1.0);
    let u = t * (1.0 - t);
    (64.0 * u * u * u, 192.0 * u * u * (1.0 - 2.0 * t))
}

/// The swing trajectory at `progress` from `start` (lift-off) to `end` (foothold), lifting
/// `height` along `normal`, for a swing lasting `duration` seconds.
pub fn swing_target(
    start: &Vector3<f64>,
    end: &Vector3<f64>,
    normal: &Vector3<f64>,
    height: f64,
    progress: f64,
    duration: f64,
) -> FootTarget {
    let (s, ds) = smoothstep(progress);
    let (b, db) = lift(progress);
    let travel = end - start;
    FootTarget { position: start + s * travel + height * b * normal, velocity: (ds * travel + height * db * normal) / duration }
}

/// The horizontal inputs of the foothold rule, world frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FootholdInputs {
    /// The point below the hip now: the foot's nominal position.
    pub hip: Vector3<f64>,
    /// The torso's measured velocity along the ground.
    pub velocity: Vector3<f64>,
    /// The commanded velocity along the ground.
    pub desired_velocity: Vector3<f64>,
    /// Time left before touchdown (s).
    pub time_to_touchdown: f64,
    /// Duration of the coming stance (s).
    pub stance_duration: f64,
}

/// The foothold rule (see the module docs), in the horizontal plane: the returned point has
/// the hip point's height; the caller puts it on the terrain.
pub fn foothold(inputs: &FootholdInputs, params: &SwingParams) -> Vector3<f64> {
    let under_hip = inputs.hip + inputs.velocity * inputs.time_to_touchdown;
    let mut step = inputs.desired_velocity * (inputs.stance_duration / 2.0)
        + params.velocity_gain * (inputs.velocity - inputs.desired_velocity);
    step.z = 0.0;
    let length = step.norm();
    if length > params.max_step {
        step *= params.max_step / length;
    }
    Vector3::new(under_hip.x + step.x, under_hip.y + step.y, under_hip.z)
}

/// Eq. 17: the virtual spring-damper force on a foot (world frame, N), pulling it to
/// `target`.
pub fn virtual_force(
    target: &FootTarget,
    position: &Vector3<f64>,
    velocity: &Vector3<f64>,
    params: &SwingParams,
) -> Vector3<f64> {
    let stiffness = Matrix3::from_diagonal(&Vector3::from(params.stiffness));
    let damping = Matrix3::from_diagonal(&Vector3::from(params.damping));
    stiffness * (target.position - position) + damping * (target.velocity - velocity)
}

/// Eq. 18: the joint torques that apply `force` at the foot, `J^T F`, with `jacobian` the
/// foot's linear LOCAL_WORLD_ALIGNED Jacobian restricted to the leg's joints.
pub fn swing_torques(jacobian: &Matrix3<f64>, force: &Vector3<f64>) -> Vector3<f64> {
    jacobian.transpose() * force
}
