//! Centre of mass, its Jacobian, and centroidal momentum: the centroidal momentum matrix `Ag`
//! (Orin and Goswami), `hg`, the centroidal inertia and `dAg v`.

use super::input::check_vector;
use super::jacobians::world_columns;
use super::kinematics::{forward, velocities};
use super::kinematics_derivatives::set;
use crate::algebra::{Force, Inertia, InertiaRate, Motion, SE3, Vector3, Vector6};
use crate::{Data, Model, Result};

/// The centre of mass of the moving bodies in the world, at `q`.
///
/// ```
/// let model = spatial::urdf::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/hopper.urdf"), spatial::urdf::Root::FreeFlyer)?;
/// let mut data = spatial::Data::new(&model);
/// let mut q = vec![0.0; model.nq()];
/// spatial::neutral(&model, &mut q)?;
/// let com = spatial::center_of_mass(&model, &mut data, &q)?;
/// assert!(com.z < 0.0); // the leg hangs below the torso centre
/// # Ok::<(), spatial::Error>(())
/// ```
pub fn center_of_mass<'d>(model: &Model, data: &'d mut Data, q: &[f64]) -> Result<&'d Vector3> {
    forward(model, data, q, None, None)?;
    data.com = com_of_placed_bodies(model, data);
    Ok(&data.com)
}

/// The centre of mass and its velocity in the world, at `(q, v)`; returns the velocity, the
/// position is in [`Data::com`].
pub fn center_of_mass_velocity<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
) -> Result<&'d Vector3> {
    forward(model, data, q, Some(v), None)?;
    data.com = com_of_placed_bodies(model, data);
    let mut momentum = Vector3::zeros();
    for (i, joint) in model.joints().iter().enumerate() {
        let local = joint.inertia.mul_motion(&data.v[i]).linear;
        momentum += data.o_m_i[i].rotation * local;
    }
    data.vcom = momentum / model.total_mass();
    Ok(&data.vcom)
}

/// The Jacobian of the centre of mass, 3 x nv: `vcom = Jcom v`.
pub fn jacobian_center_of_mass<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
) -> Result<&'d nalgebra::Matrix3xX<f64>> {
    forward(model, data, q, None, None)?;
    momentum_columns(model, data);
    data.jacobian_com.copy_from(&data.momentum.fixed_rows::<3>(0));
    data.jacobian_com /= model.total_mass();
    Ok(&data.jacobian_com)
}

/// The centroidal momentum matrix `Ag` (6 x nv, linear rows first, at the centre of mass with
/// world axes) at `q`, and with it `hg = Ag v`, the centre of mass and the centroidal inertia.
///
/// ```
/// let model = spatial::urdf::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/hopper.urdf"), spatial::urdf::Root::FreeFlyer)?;
/// let mut data = spatial::Data::new(&model);
/// let mut q = vec![0.0; model.nq()];
/// spatial::neutral(&model, &mut q)?;
/// let mut v = vec![0.0; model.nv()];
/// v[0] = 1.0; // the whole hopper moves forward at 1 m/s
/// spatial::ccrba(&model, &mut data, &q, &v)?;
/// let hg = data.centroidal_momentum();
/// assert!((hg.linear.x - model.total_mass()).abs() < 1e-9 && hg.angular.norm() < 1e-9);
/// # Ok::<(), spatial::Error>(())
/// ```
pub fn ccrba<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
) -> Result<&'d nalgebra::Matrix6xX<f64>> {
    check_vector("v", model.nv(), v)?;
    forward(model, data, q, None, None)?;
    // From the leaves in, as CRBA: the composite inertias in the joints' own frames, and each
    // joint's momentum columns `Ic_i S_i` there; the roots' subtrees summed in the world.
    let joints = model.joints();
    for (i, joint) in joints.iter().enumerate() {
        data.composite[i] = joint.inertia;
    }
    let mut total = Inertia::zero();
    for (i, joint) in joints.iter().enumerate().rev() {
        match joint.parent {
            Some(p) => {
                let (head, tail) = data.composite.split_at_mut(i);
                data.li_m_i[i].add_act_inertia(&tail[0], &mut head[p]);
            }
            None => data.o_m_i[i].add_act_inertia(&data.composite[i], &mut total),
        }
        for k in 0..joint.nv() {
            data.column_forces[joint.idx_v + k] = joint.kind.inertia_column(&data.composite[i], k);
        }
    }
    // Each column then moves straight to the centre of mass with world axes: one action each.
    let com = total.com();
    let mut hg = Force::zero();
    for (i, joint) in joints.iter().enumerate() {
        let to_com = SE3::new(data.o_m_i[i].rotation, data.o_m_i[i].translation - com);
        let dofs = joint.idx_v..joint.idx_v + joint.nv();
        for (c, vc) in dofs.clone().zip(&v[dofs]) {
            let column = to_com.act_force(&data.column_forces[c]);
            set(&mut data.ag, c, &column);
            hg += column * *vc;
        }
    }
    data.hg = hg;
    data.com = com;
    data.ig = SE3::translate_inertia(&-com, &total);
    Ok(&data.ag)
}

/// [`ccrba`]'s quantities from the world momentum columns, which [`dccrba`] reads too: also
/// leaves the world Jacobian columns in `data.jacobian`, the momentum columns about the world
/// origin in `data.momentum` and the subtrees' world inertias in `data.composite`.
fn world_ccrba(model: &Model, data: &mut Data, v: &[f64]) {
    let total = momentum_columns(model, data);
    let com = total.com();
    for (mut col, at_origin) in data.ag.column_iter_mut().zip(data.momentum.column_iter()) {
        let at_origin =
            Force::new(at_origin.fixed_rows::<3>(0).into(), at_origin.fixed_rows::<3>(3).into());
        col.copy_from(&at_origin.moment_about(&com).to_vector());
    }
    let mut hg = Vector6::zeros();
    for (col, vk) in data.ag.column_iter().zip(v) {
        hg += col * *vk;
    }
    data.hg = Force::from_vector(&hg);
    data.com = com;
    data.ig = SE3::from_translation(-com).act_inertia(&total);
}

/// The time variation `dAg(q, v)` of the centroidal momentum matrix (6 x nv), so that
/// `d hg / dt = Ag a + dAg v`; computes [`ccrba`]'s quantities on the way.
///
/// In the world frame, a subtree's momentum column `Ic_j S_j` varies as
/// `dIc_j S_j + Ic_j (v_j x S_j)`, where each body's inertia varies as
/// `v x* I - I v x`; the centroidal column then moves with the centre of mass:
/// `d/dt (h - c x h_lin) = dh - c x dh_lin - vcom x h_lin`.
pub fn dccrba<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
) -> Result<&'d nalgebra::Matrix6xX<f64>> {
    check_vector("v", model.nv(), v)?;
    forward(model, data, q, None, None)?;
    world_ccrba(model, data, v);
    velocities(model, data, Some(v), None, &Motion::zero());
    let joints = model.joints();
    for i in 0..joints.len() {
        let twist = data.o_m_i[i].act_motion(&data.v[i]);
        data.composite_rate[i] = InertiaRate::of(&data.world_inertia[i], &twist);
        data.world_twist[i] = twist;
    }
    for (i, joint) in joints.iter().enumerate().rev() {
        if let Some(p) = joint.parent {
            let rate = data.composite_rate[i];
            data.composite_rate[p] += rate;
        }
    }
    let (com, vcom) = (data.com, data.hg.linear / model.total_mass());
    for (i, joint) in joints.iter().enumerate() {
        let twist = data.world_twist[i];
        for c in joint.idx_v..joint.idx_v + joint.nv() {
            let column = Motion::from_vector(&data.jacobian.fixed_view::<6, 1>(0, c).into_owned());
            let momentum_linear: Vector3 = data.momentum.fixed_view::<3, 1>(0, c).into_owned();
            let rate = data.composite_rate[i].mul_motion(&column)
                + data.composite[i].mul_motion(&twist.cross_motion(&column));
            let mut centroidal = rate.moment_about(&com);
            centroidal.angular -= vcom.cross(&momentum_linear);
            data.dag.set_column(c, &centroidal.to_vector());
        }
    }
    Ok(&data.dag)
}

/// `dAg(q, v) v`: the rate of the centroidal momentum when the joint accelerations are zero,
/// i.e. `d hg / dt = Ag a + dAg v`. Without gravity and at `a = 0`, it is the sum of the
/// bodies' rates of momentum, with the moment taken about the centre of mass (whose own
/// velocity is parallel to the linear momentum, so it adds nothing).
pub fn centroidal_momentum_drift<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
) -> Result<&'d Force> {
    forward(model, data, q, Some(v), None)?;
    data.com = com_of_placed_bodies(model, data);
    let mut rate = Force::zero();
    for (i, joint) in model.joints().iter().enumerate() {
        let (vi, ai) = (&data.v[i], &data.a[i]);
        let local = joint.inertia.mul_motion(ai) + vi.cross_force(&joint.inertia.mul_motion(vi));
        rate += data.o_m_i[i].act_force(&local);
    }
    data.dag_v = rate.moment_about(&data.com);
    Ok(&data.dag_v)
}

/// Centre of mass from current placements.
fn com_of_placed_bodies(model: &Model, data: &Data) -> Vector3 {
    let mut first_moment = Vector3::zeros();
    for (i, joint) in model.joints().iter().enumerate() {
        first_moment += data.o_m_i[i].act_point(&joint.inertia.com()) * joint.inertia.mass();
    }
    first_moment / model.total_mass()
}

/// The world momentum that a unit velocity of each degree of freedom gives the subtree it
/// moves: with `S_j` the world Jacobian column (written to `data.jacobian`) and `Ic_j` the
/// world inertia of joint j's subtree, column `Ic_j S_j` of `data.momentum`, about the world
/// origin. Also keeps each body's own world inertia in `data.world_inertia`. Returns the world
/// inertia of the whole model. Placements must be current.
pub(crate) fn momentum_columns(model: &Model, data: &mut Data) -> Inertia {
    world_columns(model, data);
    let joints = model.joints();
    for (i, joint) in joints.iter().enumerate() {
        let body = data.o_m_i[i].act_inertia(&joint.inertia);
        (data.world_inertia[i], data.composite[i]) = (body, body);
    }
    let mut total = Inertia::zero();
    for (i, joint) in joints.iter().enumerate().rev() {
        let subtree = data.composite[i];
        match joint.parent {
            Some(p) => data.composite[p] += subtree,
            None => total += subtree,
        }
        for c in joint.idx_v..joint.idx_v + joint.nv() {
            let column = Motion::from_vector(&data.jacobian.fixed_view::<6, 1>(0, c).into_owned());
            data.momentum.set_column(c, &subtree.mul_motion(&column).to_vector());
        }
    }
    total
}
