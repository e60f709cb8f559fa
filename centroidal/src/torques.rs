//! Eq. 16: stance-leg joint torques from ground reaction forces.

use nalgebra::{Matrix3, Vector3};

/// The joint torques of one leg that make its foot push on the ground so that the ground
/// pushes back on the robot with `force_on_robot` (world axes).
///
/// `jacobian` is the linear part of the foot frame's Jacobian in LOCAL_WORLD_ALIGNED,
/// restricted to the leg's three joint columns. An external force `f` at the foot enters the
/// equations of motion as `J^T f` (eq. 5); a quasi-static leg balances it when its joint
/// torques are `-J^T f`. Equivalently, `J^T` of the force the foot applies to the ground,
/// which is the paper's `tau = J f_c` (eq. 16) with its force taken as the foot's push.
pub fn stance_leg_torques(jacobian: &Matrix3<f64>, force_on_robot: &Vector3<f64>) -> Vector3<f64> {
    -(jacobian.transpose() * force_on_robot)
}
