//! The regressors of rigid-body dynamics: inverse dynamics is linear in the bodies' dynamic
//! parameters ([`Inertia::to_dynamic_parameters`](crate::Inertia::to_dynamic_parameters)),
//! which is what identifying them from measured torques rests on (Pinocchio's
//! `algorithm/regressor.hpp`).

use nalgebra::{DMatrix, SMatrix};

use super::kinematics::{Frames, check_state, placements};
use super::rnea::forward_with_gravity;
use crate::algebra::{Force, Motion, Vector3, skew};
use crate::{Data, Model, Result};

/// The regressor of one rigid body: the 6x10 matrix `Y` with
/// `I a + v x* I v = Y I.to_dynamic_parameters()` for every inertia `I`, for a body moving
/// with the twist `v` and the spatial acceleration `a` (all in the body's frame, linear
/// rows first). Pinocchio's `bodyRegressor(v, a)`.
///
/// With `w` the angular velocity and `g = a_linear + w x v_linear` the classical acceleration
/// of the frame's origin, the force is
/// `(m g + ([a_angular]x + [w]x^2) m c, I_o a_angular + w x I_o w - g x m c)`.
///
/// ```
/// use spatial::{Inertia, Matrix3, Motion, Vector3};
///
/// let inertia = Inertia::new(2.0, Vector3::new(0.1, 0.0, 0.3), Matrix3::identity() * 0.05);
/// let v = Motion::new(Vector3::new(0.2, -1.0, 0.5), Vector3::new(1.0, 0.3, -0.7));
/// let a = Motion::new(Vector3::new(0.0, 0.0, 9.81), Vector3::new(-0.4, 0.8, 0.1));
/// let f = inertia.mul_motion(&a) + v.cross_force(&inertia.mul_motion(&v));
/// let y = spatial::body_regressor(&v, &a) * inertia.to_dynamic_parameters();
/// assert!((y - f.to_vector()).amax() < 1e-12);
/// ```
pub fn body_regressor(v: &Motion, a: &Motion) -> SMatrix<f64, 6, 10> {
    let (w, dw) = (&v.angular, &a.angular);
    let g = a.linear + w.cross(&v.linear);
    let wx = skew(w);
    let mut y = SMatrix::<f64, 6, 10>::zeros();
    y.fixed_view_mut::<3, 1>(0, 0).copy_from(&g);
    y.fixed_view_mut::<3, 3>(0, 1).copy_from(&(skew(dw) + wx * wx));
    y.fixed_view_mut::<3, 3>(3, 1).copy_from(&(-skew(&g)));
    y.fixed_view_mut::<3, 6>(3, 4).copy_from(&(rotational_map(dw) + wx * rotational_map(w)));
    y
}

/// The joint torque regressor: the nv x (10 nj) matrix `Y` with `rnea(q, v, a) = Y pi`, where
/// `pi` stacks the dynamic parameters
/// ([`Inertia::to_dynamic_parameters`](crate::Inertia::to_dynamic_parameters)) of every
/// joint's body ([`Joint::inertia`](crate::Joint::inertia), in its joint frame) in joint
/// order, so that columns `10 j..10 j + 10` belong to joint `j`. Gravity is included. Pinocchio's
/// `computeJointTorqueRegressor` (whose columns skip the universe, as here).
///
/// The result is kept in [`Data::joint_torque_regressor`]; entries linking a joint to a body
/// outside its subtree are zero. The twists and the accelerations with gravity are left in
/// `Data` as [`rnea`](crate::rnea) leaves them.
///
/// ```
/// use spatial::{Data, urdf};
///
/// let model = urdf::from_path(
///     concat!(env!("CARGO_MANIFEST_DIR"), "/examples/hopper.urdf"),
///     urdf::Root::FreeFlyer,
/// )
/// .unwrap();
/// let mut data = Data::new(&model);
/// let mut q = vec![0.0; model.nq()];
/// spatial::neutral(&model, &mut q).unwrap();
/// let (v, a) = (vec![0.3; model.nv()], vec![-0.2; model.nv()]);
/// let pi: Vec<f64> = model
///     .joints()
///     .iter()
///     .flat_map(|j| j.inertia.to_dynamic_parameters().iter().copied().collect::<Vec<_>>())
///     .collect();
/// let y = spatial::joint_torque_regressor(&model, &mut data, &q, &v, &a).unwrap();
/// let tau = y * nalgebra::DVector::from_vec(pi);
/// let rnea = spatial::rnea(&model, &mut data, &q, &v, &a).unwrap();
/// assert!((tau - rnea).amax() < 1e-10);
/// ```
pub fn joint_torque_regressor<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    a: &[f64],
) -> Result<&'d DMatrix<f64>> {
    check_state(model, data, q, Some(v), Some(a))?;
    placements(model, data, q, Frames::Local);
    forward_with_gravity(model, data, Some(v), Some(a));
    // For each body j, up its support: joint i's rows of j's block are S_i^T Y_j, with the
    // body regressor Y_j moved (column by column, as forces) from frame j into frame i.
    let y = &mut data.joint_torque_regressor;
    y.fill(0.0);
    for j in 0..model.joints().len() {
        let mut block = force_columns(&body_regressor(&data.v[j], &data.a_gf[j]));
        let mut i = j;
        loop {
            let joint = &model.joints()[i];
            joint.kind.project_forces(&block, |k, rows| {
                y.column_mut(10 * j + k).rows_mut(joint.idx_v, rows.len()).copy_from_slice(rows)
            });
            let Some(parent) = joint.parent else { break };
            block.iter_mut().for_each(|f| *f = data.li_m_i[i].act_force(f));
            i = parent;
        }
    }
    Ok(&data.joint_torque_regressor)
}

/// The 3x6 matrix `L(x)` with `I x = L(x) (I_xx, I_xy, I_yy, I_xz, I_yz, I_zz)` for every
/// symmetric `I`.
fn rotational_map(x: &Vector3) -> SMatrix<f64, 3, 6> {
    #[rustfmt::skip]
    let l = SMatrix::<f64, 3, 6>::new(
        x.x, x.y, 0.0, x.z, 0.0, 0.0,
        0.0, x.x, x.y, 0.0, x.z, 0.0,
        0.0, 0.0, 0.0, x.x, x.y, x.z,
    );
    l
}

/// The ten columns of a body regressor, as the forces they are.
fn force_columns(y: &SMatrix<f64, 6, 10>) -> [Force; 10] {
    std::array::from_fn(|k| Force::from_vector(&y.column(k).into_owned()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Inertia;

    #[test]
    fn the_body_regressor_is_linear_in_each_parameter() {
        let v = Motion::new(Vector3::new(0.3, -0.1, 0.8), Vector3::new(-0.6, 0.4, 0.2));
        let a = Motion::new(Vector3::new(1.0, 0.5, -2.0), Vector3::new(0.7, -0.9, 0.3));
        let y = body_regressor(&v, &a);
        for k in 0..10 {
            let inertia =
                Inertia::from_dynamic_parameters(&SMatrix::<f64, 10, 1>::from_fn(|r, _| {
                    if r == k { 1.0 } else { 0.0 }
                }));
            let f = inertia.mul_motion(&a) + v.cross_force(&inertia.mul_motion(&v));
            assert!((y.column(k) - f.to_vector()).amax() < 1e-15, "column {k}");
        }
    }
}
