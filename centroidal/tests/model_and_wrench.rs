//! The torso model against `spatial` (eqs. 11-12), the desired wrench (eq. 14) and the sign
//! of the stance torques (eq. 16).

use centroidal::{
    TorsoAcceleration, TorsoModel, desired_wrench, set_force_along, stance_leg_torques,
};
use nalgebra::{Matrix3, Matrix3xX, Matrix6xX, UnitQuaternion, Vector3};
use spatial::urdf::{self, Root};
use spatial::{Data, Inertia, JointKind, JointLimits, Model, ModelBuilder, ReferenceFrame, SE3};

const G: Vector3<f64> = Vector3::new(0.0, 0.0, -9.81);

fn vehicle() -> Model {
    urdf::from_str(include_str!("../../models/vehicle.urdf"), Root::FreeFlyer).unwrap()
}

#[test]
fn the_torso_of_the_vehicle_is_table_1s() {
    let torso = TorsoModel::from_model(&vehicle()).unwrap();
    assert_eq!(torso.mass(), 150.0);
    assert!(torso.com().norm() < 1e-12);
    let expected = Matrix3::from_diagonal(&Vector3::new(2.3125, 15.90625, 16.65625));
    assert!((torso.inertia() - expected).norm() < 1e-9);
}

#[test]
fn a_fixed_base_model_and_bad_masses_are_refused() {
    let fixed = urdf::from_str(include_str!("../../models/vehicle.urdf"), Root::Fixed).unwrap();
    assert_eq!(TorsoModel::from_model(&fixed), Err(centroidal::Error::NoFloatingBase));
    let mut torso = TorsoModel::from_model(&vehicle()).unwrap();
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(torso.set_mass(bad).is_err());
    }
    assert_eq!(torso.mass(), 150.0, "a refused mass leaves the old one");
    torso.set_mass(210.0).unwrap();
    assert_eq!(torso.mass(), 210.0);
}

/// A lone free-flying body with the torso's inertia and an off-centre centre of mass, as a
/// `spatial` model: its `Ag` and `dAg v` are eqs. 11 and 12 computed the general way.
fn lone_body(torso: &TorsoModel) -> Model {
    let mut b = ModelBuilder::new("torso");
    let inertia = Inertia::new(torso.mass(), *torso.com(), *torso.inertia());
    let root = b
        .add_joint(
            None,
            "root_joint",
            JointKind::FreeFlyer,
            SE3::identity(),
            JointLimits::default(),
        )
        .unwrap();
    b.add_body(Some(root), "torso", SE3::identity(), inertia).unwrap();
    b.build().unwrap()
}

#[test]
fn the_centroidal_map_and_drift_are_spatials_for_the_torso_alone() {
    let inertia = Matrix3::new(2.0, 0.1, -0.2, 0.1, 5.0, 0.3, -0.2, 0.3, 6.0);
    let torso = TorsoModel::new(150.0, Vector3::new(0.05, -0.02, 0.03), inertia).unwrap();
    let model = lone_body(&torso);
    let mut data = Data::new(&model);
    let rotation = UnitQuaternion::from_euler_angles(0.3, -0.2, 1.1);
    let position = Vector3::new(0.4, -0.1, 0.7);
    let q: Vec<f64> = position.iter().chain(rotation.coords.iter()).copied().collect();
    // Base twist in the base frame (Pinocchio's v), and the same motion at the centre of mass
    // in world axes (what the torso model takes).
    let (v_base, w_base) = (Vector3::new(0.3, -0.5, 0.2), Vector3::new(0.7, -0.4, 1.3));
    let v: Vec<f64> = v_base.iter().chain(w_base.iter()).copied().collect();
    let r = rotation.to_rotation_matrix().into_inner();
    let w_world = r * w_base;
    let v_com_world = r * v_base + w_world.cross(&(r * torso.com()));

    spatial::ccrba(&model, &mut data, &q, &v).unwrap();
    let hg = data.centroidal_momentum().to_vector();
    let twist = spatial::Motion::new(v_com_world, w_world).to_vector();
    assert!((torso.centroidal_map(&r) * twist - hg).norm() < 1e-9, "eq. 11");
    assert!((torso.com_in_world(&position, &r) - data.com()).norm() < 1e-12);

    let drift = spatial::centroidal_momentum_drift(&model, &mut data, &q, &v).unwrap().to_vector();
    // spatial's drift is that of zero *base-frame* acceleration; at the centre of mass in world
    // axes, that is a linear acceleration w x v_com and no angular acceleration.
    let bias = spatial::Motion::new(w_world.cross(&v_com_world), Vector3::zeros()).to_vector();
    let ours = torso.momentum_drift(&r, &w_world).to_vector() + torso.centroidal_map(&r) * bias;
    assert!((ours - drift).norm() < 1e-9, "eq. 12: {ours} vs {drift}");
}

#[test]
fn a_static_torso_needs_exactly_its_weight() {
    let torso = TorsoModel::from_model(&vehicle()).unwrap();
    let r = UnitQuaternion::from_euler_angles(0.1, 0.2, -0.5).to_rotation_matrix().into_inner();
    let w = desired_wrench(&torso, &r, &Vector3::zeros(), &TorsoAcceleration::default(), &G);
    assert!((w.linear - Vector3::new(0.0, 0.0, 150.0 * 9.81)).norm() < 1e-9);
    assert!(w.angular.norm() < 1e-12);
}

#[test]
fn the_wrench_is_newton_and_euler() {
    let mut torso = TorsoModel::from_model(&vehicle()).unwrap();
    torso.set_mass(200.0).unwrap();
    let r = UnitQuaternion::from_euler_angles(0.0, 0.0, 0.7).to_rotation_matrix().into_inner();
    let omega = Vector3::new(0.2, -0.1, 0.5);
    let acc = TorsoAcceleration {
        linear: Vector3::new(1.0, -0.5, 0.3),
        angular: Vector3::new(0.4, 0.2, -1.0),
    };
    let w = desired_wrench(&torso, &r, &omega, &acc, &G);
    assert!((w.linear - 200.0 * (acc.linear - G)).norm() < 1e-9);
    let iw = r * torso.inertia() * r.transpose();
    assert!((w.angular - (iw * acc.angular + omega.cross(&(iw * omega)))).norm() < 1e-9);
}

#[test]
fn setting_the_force_along_a_direction_keeps_the_rest() {
    let torso = TorsoModel::from_model(&vehicle()).unwrap();
    let acc = TorsoAcceleration { linear: Vector3::new(1.0, 2.0, 0.0), angular: Vector3::zeros() };
    let mut w = desired_wrench(&torso, &Matrix3::identity(), &Vector3::zeros(), &acc, &G);
    let before = w;
    let n = Vector3::new(-0.2f64.sin(), 0.0, 0.2f64.cos());
    set_force_along(&mut w, &n, 1234.0);
    assert!((w.linear.dot(&n) - 1234.0).abs() < 1e-9);
    let tangent = Vector3::new(0.2f64.cos(), 0.0, 0.2f64.sin());
    assert!((w.linear.dot(&tangent) - before.linear.dot(&tangent)).abs() < 1e-9);
    assert_eq!(w.angular, before.angular);
}

/// Eq. 16's sign: standing on four feet, with ground forces that balance the whole vehicle,
/// `tau = g_legs + stance_leg_torques` (gravity compensation of the legs plus eq. 16) makes
/// the full equations of motion balance: `rnea(q, 0, 0) - sum J^T f` has zero base rows and
/// leg rows equal to `tau`.
#[test]
fn stance_torques_hold_the_standing_vehicle() {
    let model = vehicle();
    let mut data = Data::new(&model);
    let mut q = vec![0.0; model.nq()];
    spatial::neutral(&model, &mut q).unwrap();
    for leg in 0..4 {
        q[7 + 3 * leg + 1] = 0.371267;
        q[7 + 3 * leg + 2] = -0.755545;
    }
    let g = spatial::generalized_gravity(&model, &mut data, &q).unwrap().clone();
    let feet = ["FL_foot", "FR_foot", "RL_foot", "RR_foot"].map(|n| model.frame_index(n).unwrap());
    let mut jacobians = Vec::new();
    for &foot in &feet {
        let mut j = Matrix6xX::zeros(model.nv());
        spatial::compute_frame_jacobian(
            &model,
            &mut data,
            &q,
            foot,
            ReferenceFrame::LocalWorldAligned,
            &mut j,
        )
        .unwrap();
        jacobians.push(Matrix3xX::from(j.fixed_rows::<3>(0)));
    }
    // Ground forces: least squares on the six base rows, g_base = sum J_base^T f.
    let mut stacked = nalgebra::DMatrix::zeros(6, 12);
    for (i, j) in jacobians.iter().enumerate() {
        stacked.view_mut((0, 3 * i), (6, 3)).copy_from(&j.columns(0, 6).transpose());
    }
    let f = stacked.clone().svd(true, true).solve(&g.rows(0, 6), 1e-12).unwrap();
    assert!((stacked * &f - g.rows(0, 6)).norm() < 1e-6);
    assert!(f.iter().skip(2).step_by(3).all(|&fz| fz > 400.0), "the ground pushes up: {f}");
    let mut residual = g.clone();
    for (i, j) in jacobians.iter().enumerate() {
        let force = Vector3::new(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
        residual -= j.transpose() * force;
        let leg = j.fixed_columns::<3>(6 + 3 * i).into_owned();
        let tau = g.fixed_rows::<3>(6 + 3 * i) + stance_leg_torques(&leg, &force);
        assert!((residual.fixed_rows::<3>(6 + 3 * i) - tau).norm() < 1e-9, "leg {i}");
    }
    assert!(residual.rows(0, 6).norm() < 1e-6, "the base is balanced: {}", residual.rows(0, 6));
}
