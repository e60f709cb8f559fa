//! The paper vehicle, `models/vehicle.urdf`, read back through the library: Table 1 of the
//! trotting-control paper and the choices recorded in `models/README.md`, measured on the
//! loaded model (masses from the joints' inertias, lengths from joint and frame placements,
//! heights from forward kinematics) rather than restated.

use nalgebra::{DMatrix, DVector, Matrix6xX};
use spatial::urdf::{self, Root};
use spatial::{Data, GeometryRole, JointKind, Model, ReferenceFrame, Shape, Vector3};

const URDF: &str = include_str!("../../models/vehicle.urdf");
const LEGS: [&str; 4] = ["FL", "FR", "RL", "RR"];
/// Placements and masses are decimal numbers in the file; reading and composing them costs a
/// few ulps.
const EXACT: f64 = 1e-12;
/// The nominal standing posture of models/README.md (foot centres 0.687 m below the torso
/// centre), hip pitch and knee to full precision.
const STANCE_HIP_PITCH: f64 = 0.20340971319843937;
const STANCE_KNEE: f64 = -0.41369977372398514;

fn vehicle() -> Model {
    urdf::from_str(URDF, Root::FreeFlyer).unwrap()
}

fn joint<'m>(model: &'m Model, name: &str) -> &'m spatial::Joint {
    &model.joints()[model.joint_index(name).unwrap()]
}

fn assert_close(what: &str, got: f64, want: f64, tol: f64) {
    assert!((got - want).abs() <= tol, "{what}: {got} instead of {want} (tolerance {tol})");
}

/// The configuration with the torso at the origin, level, and every leg at (roll, pitch, knee).
fn posture(model: &Model, leg: [f64; 3]) -> Vec<f64> {
    let mut q = vec![0.0; model.nq()];
    spatial::neutral(model, &mut q).unwrap();
    for name in LEGS {
        for (suffix, value) in ["hip_roll", "hip_pitch", "knee"].iter().zip(leg) {
            q[joint(model, &format!("{name}_{suffix}")).idx_q] = value;
        }
    }
    q
}

#[test]
fn joint_tree_order_and_axes() {
    let model = vehicle();
    assert_eq!((model.nq(), model.nv()), (19, 18));
    assert!(model.has_floating_base());
    let names: Vec<&str> = model.joints().iter().map(|j| j.name.as_str()).collect();
    let mut expected = vec!["root_joint".to_string()];
    for leg in LEGS {
        expected.extend(["hip_roll", "hip_pitch", "knee"].map(|s| format!("{leg}_{s}")));
    }
    assert_eq!(names, expected, "joint order must be root_joint, then FL, FR, RL, RR");
    for (k, leg) in LEGS.iter().enumerate() {
        let roll = joint(&model, &format!("{leg}_hip_roll"));
        let pitch = joint(&model, &format!("{leg}_hip_pitch"));
        let knee = joint(&model, &format!("{leg}_knee"));
        // The README's index table: v index 6 + 3k, q index one more (the quaternion).
        for (dof, joint) in [roll, pitch, knee].into_iter().enumerate() {
            assert_eq!(
                (joint.idx_v, joint.idx_q),
                (6 + 3 * k + dof, 7 + 3 * k + dof),
                "{}",
                joint.name
            );
        }
        assert_eq!(roll.parent, Some(0), "{leg}_hip_roll hangs from the torso");
        assert_eq!(pitch.parent, model.joint_index(&roll.name).ok());
        assert_eq!(knee.parent, model.joint_index(&pitch.name).ok());
        assert_eq!(roll.kind, JointKind::Revolute { axis: Vector3::x() }, "{leg} hip roll about x");
        assert_eq!(
            pitch.kind,
            JointKind::Revolute { axis: Vector3::y() },
            "{leg} hip pitch about y"
        );
        assert_eq!(knee.kind, JointKind::Revolute { axis: Vector3::y() }, "{leg} knee about y");
    }
}

#[test]
fn table_1_masses() {
    let model = vehicle();
    assert_close(
        "torso mass m_b (root_joint body)",
        joint(&model, "root_joint").inertia.mass(),
        150.0,
        EXACT,
    );
    for leg in LEGS {
        for (segment, mass) in [("hip_roll", 6.0), ("hip_pitch", 4.5), ("knee", 4.5)] {
            let name = format!("{leg}_{segment}");
            assert_close(
                &format!("mass of {name}'s body"),
                joint(&model, &name).inertia.mass(),
                mass,
                EXACT,
            );
        }
    }
    assert_close("total mass", model.total_mass(), 210.0, EXACT);
}

#[test]
fn table_1_lengths() {
    let model = vehicle();
    let mut data = Data::new(&model);
    // Torso at the origin, level, legs straight: world coordinates are torso coordinates.
    let q = posture(&model, [0.0; 3]);
    spatial::forward_kinematics(&model, &mut data, &q).unwrap();
    spatial::update_frame_placements(&model, &mut data).unwrap();
    let origin = |name: &str| data.joint_placements()[model.joint_index(name).unwrap()].translation;
    let torso_com =
        data.joint_placements()[0].act_point(&joint(&model, "root_joint").inertia.com());

    let (fl, fr, rl, rr) = (
        origin("FL_hip_roll"),
        origin("FR_hip_roll"),
        origin("RL_hip_roll"),
        origin("RR_hip_roll"),
    );
    for (front, rear) in [(fl, rl), (fr, rr)] {
        assert_close("2n, front-to-rear hip-roll distance along x", front.x - rear.x, 0.95, EXACT);
        assert_close("front and rear hip-roll joints share y", front.y - rear.y, 0.0, EXACT);
    }
    for (left, right) in [(fl, fr), (rl, rr)] {
        assert_close("2w, left-to-right hip-roll distance along y", left.y - right.y, 0.35, EXACT);
        assert_close("left and right hip-roll joints share x", left.x - right.x, 0.0, EXACT);
    }
    for (leg, base) in LEGS.iter().zip([fl, fr, rl, rr]) {
        assert_close(
            &format!("h, torso CoM above the {leg} leg base"),
            torso_com.z - base.z,
            0.09,
            EXACT,
        );
    }
    // The leg bases are placed symmetrically about the torso's centre of mass.
    let centre = (fl + fr + rl + rr) / 4.0;
    assert!(
        (centre.xy() - torso_com.xy()).norm() <= EXACT,
        "leg bases centred on the torso CoM: {centre:?} vs {torso_com:?}"
    );

    for leg in LEGS {
        let roll = origin(&format!("{leg}_hip_roll"));
        let pitch = origin(&format!("{leg}_hip_pitch"));
        let knee = origin(&format!("{leg}_knee"));
        let foot =
            data.frame_placements()[model.frame_index(&format!("{leg}_foot")).unwrap()].translation;
        assert_close(&format!("l_1 of {leg}"), (pitch - roll).norm(), 0.085, EXACT);
        assert_close(&format!("l_2 of {leg}"), (knee - pitch).norm(), 0.31, EXACT);
        assert_close(&format!("l_3 of {leg}"), (foot - knee).norm(), 0.30, EXACT);
        // README decision 3: the lateral segment points outwards, thigh and shank straight down.
        let outwards = if leg.ends_with('L') { 1.0 } else { -1.0 };
        assert!(
            ((pitch - roll) - Vector3::new(0.0, 0.085 * outwards, 0.0)).norm() <= EXACT,
            "{leg} lateral segment"
        );
        assert!(
            ((foot - pitch) - Vector3::new(0.0, 0.0, -0.61)).norm() <= EXACT,
            "{leg} straight leg"
        );
        // Zero configuration: foot centres 0.70 m below the torso centre.
        assert_close(
            &format!("{leg} foot height, legs straight"),
            foot.z - torso_com.z,
            -0.70,
            EXACT,
        );
    }
}

#[test]
fn foot_frames_carry_collision_spheres() {
    let model = vehicle();
    for leg in LEGS {
        let name = format!("{leg}_foot");
        let frame = model.frame_index(&name).unwrap();
        let knee = model.joint_index(&format!("{leg}_knee")).unwrap();
        assert_eq!(model.frames()[frame].parent_joint, Some(knee), "{name} rides on the shank");
        let spheres: Vec<_> = model
            .geometries()
            .iter()
            .filter(|g| g.frame == frame && g.role == GeometryRole::Collision)
            .collect();
        assert_eq!(spheres.len(), 1, "{name}: one collision geometry");
        let sphere = spheres[0];
        assert_eq!(sphere.shape, Shape::Sphere { radius: 0.03 }, "{name}: a 0.03 m sphere");
        assert!(
            sphere.placement.translation.norm() <= EXACT,
            "{name}: the frame is at the sphere's centre"
        );
    }
}

#[test]
fn nominal_stance_is_0_687_m() {
    let model = vehicle();
    let mut data = Data::new(&model);
    let q = posture(&model, [0.0, STANCE_HIP_PITCH, STANCE_KNEE]);
    spatial::forward_kinematics(&model, &mut data, &q).unwrap();
    spatial::update_frame_placements(&model, &mut data).unwrap();
    let torso_com =
        data.joint_placements()[0].act_point(&joint(&model, "root_joint").inertia.com());
    for leg in LEGS {
        let foot = data.frame_placements()[model.frame_index(&format!("{leg}_foot")).unwrap()]
            .translation
            - torso_com;
        let hip = data.joint_placements()[model.joint_index(&format!("{leg}_hip_pitch")).unwrap()]
            .translation
            - torso_com;
        assert_close(&format!("{leg} foot depth below the torso centre"), foot.z, -0.687, 1e-6);
        // The posture puts each foot centre directly below its hip-pitch axis.
        assert_close(&format!("{leg} foot under the hip, x"), foot.x, hip.x, 1e-6);
        assert_close(&format!("{leg} foot under the hip, y"), foot.y, hip.y, EXACT);
        assert_close(&format!("{leg} foot x"), foot.x.abs(), 0.475, 1e-6);
        assert_close(&format!("{leg} foot y"), foot.y.abs(), 0.26, EXACT);
        // README: "the knees are at x = hip x - 0.0626 m, z = -0.3936 m" (knee behind the
        // hip-foot line; figures rounded to 0.1 mm).
        let knee = data.joint_placements()[model.joint_index(&format!("{leg}_knee")).unwrap()]
            .translation
            - torso_com;
        assert_close(&format!("{leg} knee behind the hip"), knee.x - hip.x, -0.0626, 1e-4);
        assert_close(&format!("{leg} knee height"), knee.z, -0.3936, 1e-4);
    }
    // And the posture is inside the position limits.
    let (lo, hi) = (model.lower_position_limit(), model.upper_position_limit());
    for k in 7..model.nq() {
        assert!(lo[k] <= q[k] && q[k] <= hi[k], "q[{k}] = {} outside [{}, {}]", q[k], lo[k], hi[k]);
    }
}

/// The README's load: a 60 kg box of 0.6 x 0.3 x 0.2 m resting centred on the torso's top face
/// (centre at z = +0.225), fixed to the torso so that its inertia merges into the torso's.
fn loaded_vehicle() -> Model {
    let (m, a, b, c) = (60.0, 0.6, 0.3, 0.2);
    let (ixx, iyy, izz) =
        (m * (b * b + c * c) / 12.0, m * (a * a + c * c) / 12.0, m * (a * a + b * b) / 12.0);
    let load = format!(
        r#"<link name="load"><inertial><origin xyz="0 0 0"/><mass value="{m}"/>
             <inertia ixx="{ixx}" iyy="{iyy}" izz="{izz}" ixy="0" ixz="0" iyz="0"/></inertial></link>
           <joint name="load_fixed" type="fixed"><parent link="torso"/><child link="load"/>
             <origin xyz="0 0 0.225" rpy="0 0 0"/></joint>
           </robot>"#
    );
    assert_eq!(URDF.matches("</robot>").count(), 1);
    urdf::from_str(&URDF.replace("</robot>", &load), Root::FreeFlyer).unwrap()
}

/// Static stance at the nominal posture, the loaded vehicle (270 kg) on the diagonal pair
/// FL + RR as in a trot. Static equilibrium is `g(q) = tau + J_c^T f` with `tau = 0` on the
/// base: the contact forces `f` (world axes, at the foot centres) are the least-squares
/// solution of the six base rows, and the leg torques are `tau = g_legs - J_legs^T f`. Every
/// torque must be inside its effort limit; the README claims they are below half of it.
#[test]
fn effort_limits_hold_a_loaded_two_foot_stance() {
    let model = loaded_vehicle();
    assert_close("loaded mass", model.total_mass(), 270.0, EXACT);
    let mut data = Data::new(&model);
    let nv = model.nv();
    let q = posture(&model, [0.0, STANCE_HIP_PITCH, STANCE_KNEE]);
    let g = spatial::generalized_gravity(&model, &mut data, &q).unwrap().clone();

    let stance = ["FL_foot", "RR_foot"];
    let mut jc = DMatrix::zeros(3 * stance.len(), nv);
    let mut jacobian = Matrix6xX::zeros(nv);
    for (k, foot) in stance.iter().enumerate() {
        let frame = model.frame_index(foot).unwrap();
        spatial::compute_frame_jacobian(
            &model,
            &mut data,
            &q,
            frame,
            ReferenceFrame::LocalWorldAligned,
            &mut jacobian,
        )
        .unwrap();
        jc.rows_mut(3 * k, 3).copy_from(&jacobian.fixed_rows::<3>(0));
    }
    // Base rows: g_base = J_base^T f, six equations in six unknowns but of rank 5: two point
    // contacts cannot resist a moment about the line through them. So balance the force
    // exactly and the moment about the two axes normal to that line, and take the
    // minimum-norm f (no internal squeeze along the line); what is left over is a pure moment
    // about the diagonal, which only the CoM's offset from the diagonal causes.
    let at = |foot: &str| {
        spatial::frame_placement(&model, &data, model.frame_index(foot).unwrap())
            .unwrap()
            .translation
    };
    let (fl, rr) = (at("FL_foot"), at("RR_foot"));
    let diagonal = (rr - fl).normalize();
    let across = diagonal.cross(&Vector3::z()).normalize();
    let up = across.cross(&diagonal);
    let mut balanced = DMatrix::zeros(5, 6);
    balanced.view_mut((0, 0), (3, 3)).fill_with_identity();
    balanced.view_mut((3, 3), (1, 3)).copy_from(&across.transpose());
    balanced.view_mut((4, 3), (1, 3)).copy_from(&up.transpose());
    let jt_base: DMatrix<f64> = jc.columns(0, 6).transpose();
    let g_base = g.rows(0, 6).into_owned();
    let svd = (&balanced * &jt_base).svd(true, true);
    let f = svd.solve(&(&balanced * &g_base), 1e-12).unwrap();
    let residual = &jt_base * &f - &g_base;
    let weight = 270.0 * 9.81;
    let (force, moment) =
        (residual.fixed_rows::<3>(0).into_owned(), residual.fixed_rows::<3>(3).into_owned());
    assert!(force.norm() <= 1e-9 * weight, "unbalanced base force {force:?}");
    assert!(
        moment.cross(&diagonal).norm() <= 1e-9 * weight,
        "unbalanced base moment {moment:?} is not about the diagonal"
    );
    // That moment is the weight times the CoM's horizontal distance from the diagonal.
    let com = *spatial::center_of_mass(&model, &mut data, &q).unwrap();
    let off = (com - fl).cross(&diagonal).z;
    assert_close(
        "unbalanced moment about the diagonal (N m)",
        moment.norm(),
        weight * off.abs(),
        1e-9 * weight,
    );
    assert!(moment.norm() < 10.0, "unbalanced moment about the diagonal {} N m", moment.norm());
    assert_close("vertical contact forces carry the weight", f[2] + f[5], weight, 1e-9 * weight);

    let tau: DVector<f64> = &g - jc.transpose() * &f;
    let effort = model.effort_limit();
    let mut report = Vec::new();
    for j in &model.joints()[1..] {
        let (t, limit) = (tau[j.idx_v], effort[j.idx_v]);
        report.push(format!("{}: {t:.1} N m (limit {limit})", j.name));
        assert!(
            t.abs() < limit,
            "{}: static torque {t} N m exceeds the effort limit {limit} N m",
            j.name
        );
        assert!(
            t.abs() < limit / 2.0,
            "{}: static torque {t} N m is above half the limit {limit} N m (README)",
            j.name
        );
    }
    println!(
        "contact forces {:?}, unbalanced moment {:?}\n{}",
        f.as_slice(),
        moment.as_slice(),
        report.join("\n")
    );
}
