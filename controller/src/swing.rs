//! Swing legs: where a foot lands (a Raibert-style foothold rule), how it gets there (a
//! quintic lift-and-touchdown profile), and the virtual spring-damper that pulls it along
//! (eqs. 17-18).
//!
//! The paper takes its trajectory from its reference \[33\], which it does not give; this is
//! our choice. Over the swing, with `t` the fraction done:
//! - along the ground the foot moves from lift-off to foothold by the quintic smoothstep
//!   `10 t^3 - 15 t^4 + 6 t^5` of `t / travel` (`SwingParams::travel`, 0.75), which starts and
//!   ends with zero velocity and acceleration: the travel is done before the foot comes down,
//!   so that a foot that lands a little early lands at rest along the ground;
//! - along the terrain normal it rises by `h * 64 t^3 (1 - t)^3`, which peaks at `h` (0.08 m)
//!   at mid-swing and also starts and ends with zero velocity and acceleration, so the foot
//!   lifts off and touches down vertically and softly.
//!
//! The foothold is re-planned every tick (the target moves smoothly, so the swing follows
//! velocity changes), in the horizontal plane:
//! `p_f = hip(t_touchdown) + R (u_d T_stance / 2 + k_v (u - u_d) - (h / g) w_d n x v_d)`.
//! `hip(t_touchdown)` is the point below the hip (the foot's nominal position) carried over
//! the rest of the swing by the torso's measured twist (its velocity `v` and its yaw rate `w`
//! about the terrain normal `n`, held in the torso's frame: the torso travels along an arc and
//! the hip turns with it by `R`, the rotation of `w t_touchdown` about `n`). `u = v + w n x r`
//! is the hip's velocity, `r` its offset from the torso's origin, and `u_d = v_d + w_d n x r`
//! the one the command asks for: `u_d T_stance / 2` centres the stance on the hip, and
//! `k_v (u - u_d)` steps towards a velocity error to correct it, so that in a turn the feet
//! step around it. The last term puts the feet outward of a turn by `h / g` (`h` the desired
//! height) times its centripetal acceleration `w_d n x v_d`: the offset at which the inverted
//! pendulum over them supplies it (a trot's two diagonal feet cannot push sideways otherwise).
//! The step from the hip is limited to a maximum length, and the foot centre is placed one
//! foot radius above the terrain plane.
//!
//! The swing torques are eq. 18's `J^T F` of eq. 17's spring-damper, plus the leg's own
//! `C(q, v) v + g(q)` and its inertia times the trajectory's acceleration
//! ([`inertial_torques`]): the spring-damper is left to correct errors rather than drag the
//! foot along.

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

use crate::params::SwingParams;

/// A point of a foot trajectory, world frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FootTarget {
    /// Position (m).
    pub position: Vector3<f64>,
    /// Velocity (m/s).
    pub velocity: Vector3<f64>,
    /// Acceleration (m/s^2).
    pub acceleration: Vector3<f64>,
}

/// The quintic smoothstep `10 t^3 - 15 t^4 + 6 t^5` and its derivative in `t`, for `t` in
/// `[0, 1]` (clamped).
pub fn smoothstep(t: f64) -> (f64, f64) {
    let t = t.clamp(0.0, 1.0);
    let value = t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
    let slope = 30.0 * t * t * (1.0 - t) * (1.0 - t);
    (value, slope)
}

/// The smoothstep's second derivative in `t`, `60 t (1 - t) (1 - 2 t)` (0 outside `[0, 1]`).
pub fn smoothstep_curvature(t: f64) -> f64 {
    if (0.0..=1.0).contains(&t) { 60.0 * t * (1.0 - t) * (1.0 - 2.0 * t) } else { 0.0 }
}

/// The lift profile `64 t^3 (1 - t)^3` (1 at mid-swing) and its derivative in `t`.
pub fn lift(t: f64) -> (f64, f64) {
    let t = t.clamp(0.0, 1.0);
    let u = t * (1.0 - t);
    (64.0 * u * u * u, 192.0 * u * u * (1.0 - 2.0 * t))
}

/// The lift profile's second derivative in `t`, `384 u ((1 - 2 t)^2 - u)` with
/// `u = t (1 - t)` (0 outside `[0, 1]`).
pub fn lift_curvature(t: f64) -> f64 {
    if !(0.0..=1.0).contains(&t) {
        return 0.0;
    }
    let u = t * (1.0 - t);
    384.0 * u * ((1.0 - 2.0 * t).powi(2) - u)
}

/// The swing trajectory at `progress` from `start` (lift-off) to `end` (foothold), lifting
/// `height` along `normal`, for a swing lasting `duration` seconds. The travel along the
/// ground is done by `travel` of the swing (in (0, 1]); the rest is the lift profile's descent
/// alone, straight down onto the foothold.
pub fn swing_target(
    start: &Vector3<f64>,
    end: &Vector3<f64>,
    normal: &Vector3<f64>,
    height: f64,
    progress: f64,
    duration: f64,
    travel: f64,
) -> FootTarget {
    let (s, ds) = smoothstep(progress / travel);
    let (b, db) = lift(progress);
    let (dds, ddb) = (smoothstep_curvature(progress / travel), lift_curvature(progress));
    let stride = end - start;
    FootTarget {
        position: start + s * stride + height * b * normal,
        velocity: (ds / travel * stride + height * db * normal) / duration,
        acceleration: (dds / (travel * travel) * stride + height * ddb * normal)
            / (duration * duration),
    }
}

/// The horizontal inputs of the foothold rule, world frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FootholdInputs {
    /// The point below the hip now: the foot's nominal position, in the plane through `base`
    /// across `normal`.
    pub hip: Vector3<f64>,
    /// The torso frame's origin now.
    pub base: Vector3<f64>,
    /// The terrain normal (unit), the axis the torso turns about.
    pub normal: Vector3<f64>,
    /// The torso's measured velocity along the ground.
    pub velocity: Vector3<f64>,
    /// The commanded velocity along the ground.
    pub desired_velocity: Vector3<f64>,
    /// The torso's measured yaw rate about `normal` (rad/s).
    pub yaw_rate: f64,
    /// The commanded yaw rate (rad/s).
    pub desired_yaw_rate: f64,
    /// The torso's desired height above the terrain (m).
    pub height: f64,
    /// Gravity's magnitude (m/s^2).
    pub gravity: f64,
    /// Time left before touchdown (s).
    pub time_to_touchdown: f64,
    /// Duration of the coming stance (s).
    pub stance_duration: f64,
}

/// The foothold rule (see the module docs), in the horizontal plane: the returned point has
/// the hip point's height; the caller puts it on the terrain.
pub fn foothold(inputs: &FootholdInputs, params: &SwingParams) -> Vector3<f64> {
    let (n, t) = (inputs.normal, inputs.time_to_touchdown);
    let offset = inputs.hip - inputs.base;
    let turn = Rotation3::from_axis_angle(&Unit::new_normalize(n), inputs.yaw_rate * t);
    let under_hip = inputs.base + arc(&inputs.velocity, &n, inputs.yaw_rate, t) + turn * offset;
    let hip_velocity =
        |velocity: &Vector3<f64>, yaw_rate: f64| velocity + yaw_rate * n.cross(&offset);
    let actual = hip_velocity(&inputs.velocity, inputs.yaw_rate);
    let desired = hip_velocity(&inputs.desired_velocity, inputs.desired_yaw_rate);
    // The turn's centripetal acceleration, which a trot gets from its footholds: the linear
    // inverted pendulum over them accelerates by g / h times the torso's offset from them.
    // Without gravity there is no pendulum, and no such term.
    let centripetal = inputs.desired_yaw_rate * n.cross(&inputs.desired_velocity);
    let lean = if inputs.gravity > 0.0 { inputs.height / inputs.gravity } else { 0.0 };
    let mut step = turn
        * (desired * (inputs.stance_duration / 2.0) + params.velocity_gain * (actual - desired)
            - centripetal * lean);
    step.z = 0.0;
    let length = step.norm();
    if length > params.max_step {
        step *= params.max_step / length;
    }
    Vector3::new(under_hip.x + step.x, under_hip.y + step.y, under_hip.z)
}

/// How far a body moving at `velocity` (perpendicular to `normal`) travels in `t` while it
/// turns at `yaw_rate` about `normal` with its velocity fixed in its own frame: the integral
/// over `[0, t]` of `velocity` rotated by `yaw_rate s`, an arc (`velocity t` without turning).
fn arc(velocity: &Vector3<f64>, normal: &Vector3<f64>, yaw_rate: f64, t: f64) -> Vector3<f64> {
    if yaw_rate == 0.0 {
        return velocity * t;
    }
    let angle = yaw_rate * t;
    // (sin a) / w along the velocity, (1 - cos a) / w across it, the latter written without
    // the cancellation of a small angle.
    let across = 2.0 * (0.5 * angle).sin().powi(2) / yaw_rate;
    velocity * (angle.sin() / yaw_rate) + normal.cross(velocity) * across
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

/// The joint torques that give the foot the acceleration `acceleration` through the leg's own
/// inertia (a computed-torque feed-forward to eq. 17's spring-damper): `M_l qdd` with `qdd`
/// the [`joint_accelerations`] for it. The torso's own acceleration is neglected.
pub fn inertial_torques(
    jacobian: &Matrix3<f64>,
    inertia: &Matrix3<f64>,
    drift: &Vector3<f64>,
    acceleration: &Vector3<f64>,
    damping: f64,
) -> Vector3<f64> {
    inertia * joint_accelerations(jacobian, drift, acceleration, damping)
}

/// The joint accelerations `qdd` for which `J qdd + J' v = acceleration` (`drift` is `J' v`),
/// found by damped least squares (`damping`, m) so that they stay bounded as the leg
/// straightens.
pub fn joint_accelerations(
    jacobian: &Matrix3<f64>,
    drift: &Vector3<f64>,
    acceleration: &Vector3<f64>,
    damping: f64,
) -> Vector3<f64> {
    let jt = jacobian.transpose();
    let normal = jt * jacobian + Matrix3::identity() * (damping * damping);
    normal.cholesky().map_or(Vector3::zeros(), |c| c.solve(&(jt * (acceleration - drift))))
}
