//! The `glam` feature's conversions: round trips, agreement with the crate's own actions and
//! with glam's own constructors, composition, and the refusal of matrices that are not rigid.
#![cfg(feature = "glam")]

use glam::{Affine3A, DAffine3, DMat3, DMat4, DQuat, DVec3, DVec4, Mat4, Vec3};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use spatial::algebra::exp3;
use spatial::glam_interop::{
    RIGID_TOLERANCE, matrix_from_dmat3, matrix_to_dmat3, rotation_from_dquat, rotation_to_dquat,
    rotation_to_quat, vector_from_dvec3, vector_to_dvec3, vector_to_vec3,
};
use spatial::{Error, Force, Matrix3, Motion, SE3, Vector3};

/// Agreement of two f64 computations of the same quantity.
const TIGHT: f64 = 1e-12;
/// Agreement of an f32 conversion with its f64 value.
const SINGLE: f64 = 1e-6;
const SAMPLES: usize = 200;

fn vector(rng: &mut SmallRng, half_width: f64) -> Vector3 {
    Vector3::from_fn(|_, _| rng.random_range(-half_width..half_width))
}

/// A rotation `exp3(w)` with `|w|` up to about 1.7 pi, so every angle in [0, pi] occurs, with
/// half turns approached from both sides.
fn rotation(rng: &mut SmallRng) -> Matrix3 {
    exp3(&vector(rng, std::f64::consts::PI))
}

fn transform(rng: &mut SmallRng) -> SE3 {
    SE3::new(rotation(rng), vector(rng, 2.0))
}

fn transforms() -> impl Iterator<Item = SE3> {
    let mut rng = SmallRng::seed_from_u64(0x61a3);
    (0..SAMPLES).map(move |_| transform(&mut rng))
}

/// Rotations where matrix-to-quaternion conversions are known to lose digits: the identity,
/// half turns (about the axes and about a skew axis) and angles just short of a half turn.
fn hard_rotations() -> Vec<Matrix3> {
    let pi = std::f64::consts::PI;
    let skew_axis = Vector3::new(1.0, -2.0, 0.5).normalize();
    let mut out = vec![Matrix3::identity()];
    for axis in [Vector3::x(), Vector3::y(), Vector3::z(), skew_axis, -skew_axis] {
        for angle in [pi, pi - 1e-9, pi - 1e-4, 1e-9] {
            out.push(exp3(&(axis * angle)));
        }
    }
    out
}

fn max_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}

fn se3_distance(a: &SE3, b: &SE3) -> f64 {
    (a.rotation - b.rotation).amax().max((a.translation - b.translation).amax())
}

fn affine_distance(a: &DAffine3, b: &DAffine3) -> f64 {
    let d: Vec<f64> = a.to_cols_array().iter().zip(b.to_cols_array()).map(|(x, y)| x - y).collect();
    max_abs(&d)
}

fn mat4_distance(a: &DMat4, b: &DMat4) -> f64 {
    let d: Vec<f64> = a.to_cols_array().iter().zip(b.to_cols_array()).map(|(x, y)| x - y).collect();
    max_abs(&d)
}

/// The distance between two rotations given as quaternions, which agree up to sign.
fn quat_distance(a: DQuat, b: DQuat) -> f64 {
    (a - b).length().min((a + b).length())
}

#[test]
fn se3_to_daffine3_and_back_is_exact_and_keeps_the_parts_apart() {
    for x in transforms() {
        let a = DAffine3::from(&x);
        assert_eq!(a, DAffine3::from(x));
        // glam's own constructor from a quaternion and a translation gives the same matrix,
        // which a transposed rotation or a misplaced translation would not.
        let rebuilt =
            DAffine3::from_rotation_translation(rotation_to_dquat(&x.rotation), a.translation);
        assert!(affine_distance(&a, &rebuilt) < TIGHT, "{x:?}");
        assert_eq!(vector_from_dvec3(a.translation), x.translation);
        assert_eq!(SE3::try_from(a), Ok(x));
    }
}

#[test]
fn se3_to_dmat4_and_back_is_exact_and_matches_to_homogeneous() {
    for x in transforms() {
        let m = DMat4::from(&x);
        assert_eq!(m, DMat4::from(x));
        let h = x.to_homogeneous();
        for (i, j) in (0..4).flat_map(|i| (0..4).map(move |j| (i, j))) {
            assert_eq!(m.col(j)[i], h[(i, j)], "entry ({i}, {j})");
        }
        assert_eq!(m, DMat4::from(DAffine3::from(&x)));
        assert_eq!(SE3::try_from(m), Ok(x));
    }
}

#[test]
fn rotation_to_dquat_and_back_agrees_on_random_and_hard_rotations() {
    let mut rng = SmallRng::seed_from_u64(7);
    let random = (0..SAMPLES).map(|_| rotation(&mut rng));
    for r in random.chain(hard_rotations()) {
        let q = rotation_to_dquat(&r);
        assert!((q.length() - 1.0).abs() < TIGHT);
        // nalgebra's quaternion of the same matrix, computed independently.
        let n = SE3::new(r, Vector3::zeros()).quaternion();
        let expected = DQuat::from_xyzw(n.i, n.j, n.k, n.w);
        assert!(quat_distance(q, expected) < TIGHT, "{r}: glam {q}, nalgebra {expected}");
        assert!((rotation_from_dquat(q) - r).amax() < TIGHT, "{r}");
        // The quaternion rotates vectors as the matrix does.
        let v = Vector3::new(0.3, -1.2, 0.7);
        assert!((vector_from_dvec3(q * vector_to_dvec3(&v)) - r * v).amax() < TIGHT);
    }
}

#[test]
fn rotation_from_dquat_normalises() {
    let q = DQuat::from_axis_angle(DVec3::new(0.0, 0.6, 0.8), 1.1);
    let r = rotation_from_dquat(q * 3.0);
    assert!((r - rotation_from_dquat(q)).amax() < TIGHT);
    assert!((r.transpose() * r - Matrix3::identity()).amax() < TIGHT);
    assert!(rotation_from_dquat(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)).iter().all(|x| x.is_nan()));
}

#[test]
fn vectors_and_matrices_convert_entry_for_entry() {
    let v = Vector3::new(1.5, -2.25, 3.125);
    assert_eq!(vector_to_dvec3(&v), DVec3::new(1.5, -2.25, 3.125));
    assert_eq!(vector_from_dvec3(vector_to_dvec3(&v)), v);
    assert_eq!(vector_to_vec3(&v), Vec3::new(1.5, -2.25, 3.125));
    let m = Matrix3::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0);
    let g = matrix_to_dmat3(&m);
    // Row 0 of m is (1, 2, 3); glam indexes by column.
    assert_eq!(g.row(0), DVec3::new(1.0, 2.0, 3.0));
    assert_eq!(g.col(0), DVec3::new(1.0, 4.0, 7.0));
    assert_eq!(matrix_from_dmat3(&g), m);
    assert_eq!(g * vector_to_dvec3(&v), vector_to_dvec3(&(m * v)));
}

#[test]
fn points_move_the_same_through_se3_and_through_glam() {
    let mut rng = SmallRng::seed_from_u64(11);
    for x in transforms() {
        let p = vector(&mut rng, 3.0);
        let expected = x.act_point(&p);
        let gp = vector_to_dvec3(&p);
        let by_affine = vector_from_dvec3(DAffine3::from(&x).transform_point3(gp));
        let by_mat4 = vector_from_dvec3(DMat4::from(&x).transform_point3(gp));
        assert!((by_affine - expected).amax() < TIGHT);
        assert!((by_mat4 - expected).amax() < TIGHT);
        // The inverse maps back as act_inv_point does.
        let back = DAffine3::from(&x).inverse().transform_point3(vector_to_dvec3(&expected));
        assert!((vector_from_dvec3(back) - x.act_inv_point(&expected)).amax() < TIGHT);
        assert!((vector_from_dvec3(back) - p).amax() < TIGHT);
        // Directions turn without the translation.
        let turned = DAffine3::from(&x).transform_vector3(gp);
        assert!((vector_from_dvec3(turned) - x.rotation * p).amax() < TIGHT);
    }
}

#[test]
fn conversion_commutes_with_composition_and_inversion() {
    let all: Vec<SE3> = transforms().collect();
    for pair in all.chunks(2) {
        let (a, b) = (pair[0], pair[1]);
        let ab = a * b;
        let affine = DAffine3::from(a) * DAffine3::from(b);
        assert!(affine_distance(&DAffine3::from(ab), &affine) < TIGHT);
        let mat4 = DMat4::from(a) * DMat4::from(b);
        assert!(mat4_distance(&DMat4::from(ab), &mat4) < TIGHT);
        let back = SE3::try_from(affine).expect("a product of rigid transforms is rigid");
        assert!(se3_distance(&back, &ab) < TIGHT);
        let back = SE3::try_from(mat4).expect("a product of rigid transforms is rigid");
        assert!(se3_distance(&back, &ab) < TIGHT);
        assert!(
            affine_distance(&DAffine3::from(a.inverse()), &DAffine3::from(a).inverse()) < TIGHT
        );
        let product = (a.to_mat4() * b.to_mat4()).as_dmat4();
        assert!(mat4_distance(&product, &DMat4::from(ab)) < SINGLE * 10.0);
    }
}

#[test]
fn f32_conversions_agree_with_f64_to_single_precision() {
    let mut rng = SmallRng::seed_from_u64(13);
    // Points within a metre, moved at most 2 m: single precision's 6e-8 relative rounding
    // stays well under SINGLE.
    for x in transforms() {
        let exact = DMat4::from(&x);
        assert!(mat4_distance(&x.to_mat4().as_dmat4(), &exact) < SINGLE);
        let affine: Affine3A = x.to_affine3a();
        assert!(mat4_distance(&Mat4::from(affine).as_dmat4(), &exact) < SINGLE);
        let p = vector(&mut rng, 1.0);
        let moved = affine.transform_point3(vector_to_vec3(&p)).as_dvec3();
        assert!((vector_from_dvec3(moved) - x.act_point(&p)).amax() < SINGLE);
        let q = rotation_to_quat(&x.rotation).as_dquat();
        assert!(quat_distance(q, rotation_to_dquat(&x.rotation)) < SINGLE);
        // The f32 quaternion rotates as the f32 matrix does.
        let v = vector_to_vec3(&p);
        let by_quat = (rotation_to_quat(&x.rotation) * v).as_dvec3();
        assert!((vector_from_dvec3(by_quat) - x.rotation * p).amax() < SINGLE);
    }
}

#[test]
fn motion_and_force_are_pairs_linear_first() {
    let (linear, angular) = (Vector3::new(1.0, 2.0, 3.0), Vector3::new(-4.0, 5.0, -6.0));
    let m = Motion::new(linear, angular);
    let (v, w) = <(DVec3, DVec3)>::from(m);
    assert_eq!((v, w), (DVec3::new(1.0, 2.0, 3.0), DVec3::new(-4.0, 5.0, -6.0)));
    assert_eq!(<(DVec3, DVec3)>::from(&m), (v, w));
    assert_eq!(Motion::from((v, w)), m);
    let f = Force::new(angular, linear);
    let (force, moment) = <(DVec3, DVec3)>::from(&f);
    assert_eq!((force, moment), (DVec3::new(-4.0, 5.0, -6.0), DVec3::new(1.0, 2.0, 3.0)));
    assert_eq!(Force::from((force, moment)), f);
    assert_eq!(Force::from(<(DVec3, DVec3)>::from(f)), f);
}

#[test]
fn a_twist_moved_by_glam_parts_matches_act_motion() {
    // act_motion in glam terms: w' = R w, v' = R v + t x w', from the converted parts.
    let mut rng = SmallRng::seed_from_u64(17);
    for x in transforms() {
        let m = Motion::new(vector(&mut rng, 1.0), vector(&mut rng, 1.0));
        let (v, w) = <(DVec3, DVec3)>::from(m);
        let a = DAffine3::from(&x);
        let w2 = a.transform_vector3(w);
        let v2 = a.transform_vector3(v) + a.translation.cross(w2);
        let expected = x.act_motion(&m);
        assert!((Motion::from((v2, w2)) - expected).to_vector().amax() < TIGHT);
    }
}

fn not_rigid_reason(result: spatial::Result<SE3>, what: &str) -> String {
    match result {
        Err(Error::NotRigid { what: got, reason }) => {
            assert_eq!(got, what);
            reason
        }
        other => panic!("expected NotRigid for {what}, got {other:?}"),
    }
}

#[test]
fn a_scaled_matrix_is_refused() {
    let x = transforms().next().unwrap();
    for scale in [DVec3::splat(2.0), DVec3::new(1.0, 1.0 + 1e-6, 1.0), DVec3::splat(0.0)] {
        let m = DMat4::from(&x) * DMat4::from_scale(scale);
        let reason = not_rigid_reason(SE3::try_from(m), "DMat4");
        assert!(reason.contains("scales"), "{reason}");
        let a = DAffine3::from(&x) * DAffine3::from_scale(scale);
        let reason = not_rigid_reason(SE3::try_from(a), "DAffine3");
        assert!(reason.contains("scales"), "{reason}");
    }
    let message = SE3::try_from(DMat4::from_scale(DVec3::splat(2.0))).unwrap_err().to_string();
    assert_eq!(
        message,
        "DMat4 is not a rigid transform: it scales: column 0 of its 3x3 block has length 2, not 1"
    );
}

#[test]
fn a_sheared_or_reflected_matrix_is_refused() {
    // Unit columns, but not orthogonal.
    let c = 0.01f64;
    let sheared = DMat3::from_cols(DVec3::X, DVec3::new(c, (1.0 - c * c).sqrt(), 0.0), DVec3::Z);
    let reason = not_rigid_reason(SE3::try_from(DMat4::from_mat3(sheared)), "DMat4");
    assert!(reason.contains("shears") && reason.contains("columns 0 and 1"), "{reason}");
    // Orthonormal, but a mirror.
    let mirror = DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0));
    let reason = not_rigid_reason(SE3::try_from(DAffine3::from_mat3(mirror)), "DAffine3");
    assert!(reason.contains("reflects") && reason.contains("-1"), "{reason}");
}

#[test]
fn a_bad_last_row_is_refused() {
    let x = transforms().nth(3).unwrap();
    for (index, value) in [(0, 0.5), (2, -1e-6), (3, 2.0)] {
        let mut m = DMat4::from(&x);
        let mut row = m.row(3);
        row[index] = value;
        m.x_axis.w = row.x;
        m.y_axis.w = row.y;
        m.z_axis.w = row.z;
        m.w_axis.w = row.w;
        let reason = not_rigid_reason(SE3::try_from(m), "DMat4");
        assert!(reason.contains("last row"), "{reason}");
    }
    // A perspective projection is not a placement either.
    let projection =
        glam::DMat4::from_cols(DVec4::X, DVec4::Y, DVec4::new(0.0, 0.0, 1.0, 1.0), DVec4::ZERO);
    let reason = not_rigid_reason(SE3::try_from(projection), "DMat4");
    assert!(reason.contains("last row"), "{reason}");
}

#[test]
fn a_non_finite_entry_is_refused_with_its_index() {
    let x = transforms().nth(5).unwrap();
    for (index, value) in
        [(0, f64::NAN), (13, f64::NAN), (10, f64::INFINITY), (15, f64::NEG_INFINITY)]
    {
        let mut entries = DMat4::from(&x).to_cols_array();
        entries[index] = value;
        match SE3::try_from(DMat4::from_cols_array(&entries)) {
            Err(Error::NonFinite { what: "DMat4", index: got, value: v }) => {
                assert_eq!(got, index);
                assert!(v.is_nan() == value.is_nan() && (v.is_nan() || v == value));
            }
            other => panic!("expected NonFinite at {index}, got {other:?}"),
        }
    }
    let mut a = DAffine3::from(&x);
    a.translation.z = f64::NAN;
    match SE3::try_from(a) {
        Err(Error::NonFinite { what: "DAffine3", index: 11, .. }) => {}
        other => panic!("expected NonFinite at 11, got {other:?}"),
    }
}

#[test]
fn rounding_within_the_tolerance_is_accepted_and_just_beyond_it_refused() {
    // A thousand composed rotations drift far less than the tolerance.
    let mut rng = SmallRng::seed_from_u64(19);
    let mut product = DAffine3::IDENTITY;
    for _ in 0..1000 {
        product *= DAffine3::from(&SE3::new(rotation(&mut rng), vector(&mut rng, 0.1)));
    }
    let drift = (product.matrix3.transpose() * product.matrix3 - DMat3::IDENTITY)
        .to_cols_array()
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(drift < 1e-13, "drift {drift}"); // as RIGID_TOLERANCE's rustdoc says
    assert!(SE3::try_from(product).is_ok());
    // A column whose squared length is off by ten times the tolerance is refused.
    let mut stretched = DAffine3::from(&transforms().next().unwrap());
    stretched.matrix3.y_axis *= 1.0 + 5.0 * RIGID_TOLERANCE;
    let reason = not_rigid_reason(SE3::try_from(stretched), "DAffine3");
    assert!(reason.contains("column 1"), "{reason}");
    // An f32 rotation widened to f64 is not rigid to f64 precision.
    let widened = transforms().nth(1).unwrap().to_affine3a().as_daffine3();
    assert!(SE3::try_from(widened).is_err());
}
