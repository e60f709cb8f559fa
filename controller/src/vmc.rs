//! The baseline: virtual model control of the torso (Pratt's VMC, the paper's comparison).
//!
//! Virtual spring-dampers act on the torso in the terrain-heading frame: a spring-damper on
//! the height, torsional spring-dampers on roll and pitch, and dampers on the yaw rate and on
//! the forward and lateral speed errors, with a torsional spring on the heading error (module
//! `heading`) beside the yaw-rate damper; gravity is compensated with a **fixed** nominal mass
//! and nothing adapts. The virtual wrench is shared among the stance feet by weighted least
//! squares with the QP's weights `S` and `W` but without its constraints (the pseudo-inverse
//! of classical VMC, regularised so that two feet can carry it); a foot asked to pull is given
//! no force at all, since the ground cannot pull.

use centroidal::{ContactProblem, FEET, QpSettings, grasp_matrix, wrench_tracking};
use nalgebra::{SVector, Vector3};
use spatial::Force;

use crate::params::VmcParams;
use crate::stance::TorsoFrame;
use crate::state::Command;

/// The virtual wrench on the torso (world axes, at the centre of mass): the spring-dampers of
/// the module docs plus `-m_nominal g`, with `heading_error` the desired heading minus the
/// torso's (rad).
pub fn virtual_wrench(
    params: &VmcParams,
    frame: &TorsoFrame,
    command: &Command,
    heading_error: f64,
    gravity: &Vector3<f64>,
) -> Force {
    let (v, w) = (&frame.velocity, &frame.angular_velocity);
    let force = Vector3::new(
        params.forward * (command.forward_speed - v.x),
        params.lateral * (command.lateral_speed - v.y),
        params.height[0] * (command.height - frame.height) - params.height[1] * v.z,
    );
    let moment = Vector3::new(
        -params.roll[0] * frame.roll - params.roll[1] * w.x,
        -params.pitch[0] * frame.pitch - params.pitch[1] * w.y,
        params.yaw_rate * (command.yaw_rate - w.z) + params.heading * heading_error,
    );
    Force::new(frame.axes * force - params.nominal_mass * gravity, frame.axes * moment)
}

/// Shares `problem.wrench` among the stance feet: the minimiser of
/// `(A f - b)^T S (A f - b) + f^T W f`, then the force of a foot asked to pull set to zero. Returns the
/// forces on the robot in world axes (zero for swing feet).
pub fn distribute(problem: &ContactProblem, settings: &QpSettings) -> [Vector3<f64>; FEET] {
    let (mut hessian, rhs) =
        wrench_tracking(&grasp_matrix(problem), &problem.wrench, &settings.wrench_weights);
    // One variable per foot and contact-frame axis, as `grasp_matrix` lays them out.
    let axes = settings.force_weights.len();
    for (foot, &stance) in problem.stance.iter().enumerate() {
        for (axis, &weight) in settings.force_weights.iter().enumerate() {
            let i = axes * foot + axis;
            // Swing feet's blocks are zero: their unit diagonal pins their forces at zero.
            hessian[(i, i)] += if stance { weight } else { 1.0 };
        }
    }
    let local = hessian.cholesky().map_or(SVector::zeros(), |c| c.solve(&rhs));
    std::array::from_fn(|foot| {
        let f = local.fixed_rows::<3>(3 * foot);
        let pushing = if problem.stance[foot] && f.z > 0.0 { 1.0 } else { 0.0 };
        problem.frame * (f * pushing)
    })
}
