//! Property tests: the identities of rigid-body dynamics on randomly generated kinematic trees
//! (proptest), beyond the URDFs we ship (`identities.rs` checks those).
//!
//! A tree has 1 to 8 joints added depth first (each new joint hangs from the last one added or
//! from one of its ancestors, so every topology from a chain to a star comes up), each
//! revolute, continuous or prismatic about a coordinate axis (either sign: the kernels' fast
//! path) or a random unit axis, at a random placement (rotation uniform in angle up to pi,
//! translation up to 0.4 m per axis), and carrying a body of 0.1 to 10 kg whose inertia is
//! that of a box of sides 0.05 to 0.5 m (positive definite, and physical: its principal
//! moments obey the triangle inequality), rotated at random, its centre of mass up to 0.3 m
//! off the joint. The root is welded to the world or is a free-flyer carrying a body of its
//! own. States: a random configuration, and velocities, accelerations and torques uniform in
//! [-1, 1].
//!
//! Tolerances are those of `identities.rs`, from floating-point analysis, not from what passes:
//! - `TIGHT = 1e-12` relative to the size of the terms summed: an O(n) recursion over at most
//!   14 velocity coordinates accumulates at most a few hundred ulps (U = 2.2e-16).
//! - A solve with M loses cond(M) in the forward error, none in the backward error.
//! - Central differences at h = 1e-5 on motions of time scale about 1 s: truncation h^2/6
//!   |f'''| and rounding U |f| / h are both below 1e-9 of the terms' scale; `FD = 1e-7`, and
//!   the error at h must be smaller than at 10 h wherever that one is above rounding.
//!
//! Each property runs 256 cases (proptest shrinks a failure to a smallest tree and stores its
//! seed in `tests/properties.proptest-regressions`).

mod common;

use common::{FD, H, State, TIGHT, amax, axpy, dv, forward_error_scale, norm_inf, step};
use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence, TestRunner};
use spatial::algebra::exp3;
use spatial::{
    Data, Force, Inertia, JointKind, JointLimits, Matrix3, Model, ModelBuilder, Motion, SE3,
    Vector3,
};

const CASES: u32 = 256;

// ------------------------------------------------------------------------------------------
// Random trees
// ------------------------------------------------------------------------------------------

/// A body: mass, centre of mass in the joint frame, box sides, orientation of the box.
#[derive(Clone, Debug)]
struct BodySpec {
    mass: f64,
    com: [f64; 3],
    sides: [f64; 3],
    turn: [f64; 3],
}

/// A joint: which ancestor of the last joint it hangs from, its kind and axis, its
/// placement and its body.
#[derive(Clone, Debug)]
struct JointSpec {
    /// Index into the path from the last joint added up to the root (0: the last joint).
    up: usize,
    /// 0 revolute, 1 continuous, 2 prismatic.
    kind: u8,
    /// Some((k, sign)): coordinate axis k with that sign; None: `random_axis`.
    coordinate_axis: Option<(usize, bool)>,
    random_axis: [f64; 3],
    turn: [f64; 3],
    translation: [f64; 3],
    body: BodySpec,
}

#[derive(Clone, Debug)]
struct TreeSpec {
    floating: bool,
    root_body: BodySpec,
    joints: Vec<JointSpec>,
    /// Seed of the state.
    seed: u64,
}

fn vec3(range: f64) -> impl Strategy<Value = [f64; 3]> {
    [-range..range, -range..range, -range..range]
}

/// A rotation vector of angle up to pi (uniform in angle, random direction).
fn turn() -> impl Strategy<Value = [f64; 3]> {
    (vec3(1.0), 0.0..std::f64::consts::PI).prop_map(|(d, angle)| {
        let d = Vector3::from(d);
        let n = d.norm();
        if n < 1e-3 { [0.0, 0.0, angle] } else { (d * (angle / n)).into() }
    })
}

fn body() -> impl Strategy<Value = BodySpec> {
    (0.1..10.0, vec3(0.3), [0.05..0.5, 0.05..0.5, 0.05..0.5], turn())
        .prop_map(|(mass, com, sides, turn)| BodySpec { mass, com, sides, turn })
}

fn joint() -> impl Strategy<Value = JointSpec> {
    (
        0usize..4,
        0u8..3,
        proptest::option::of((0usize..3, any::<bool>())),
        vec3(1.0),
        turn(),
        vec3(0.4),
        body(),
    )
        .prop_map(|(up, kind, coordinate_axis, random_axis, turn, translation, body)| {
            JointSpec { up, kind, coordinate_axis, random_axis, turn, translation, body }
        })
}

fn tree() -> impl Strategy<Value = TreeSpec> {
    (any::<bool>(), body(), proptest::collection::vec(joint(), 1..=8), any::<u64>()).prop_map(
        |(floating, root_body, joints, seed)| TreeSpec { floating, root_body, joints, seed },
    )
}

fn inertia(b: &BodySpec) -> Inertia {
    let [x, y, z] = b.sides.map(|s| s * s);
    let principal = Matrix3::from_diagonal(&Vector3::new(y + z, x + z, x + y)) * (b.mass / 12.0);
    let r = exp3(&Vector3::from(b.turn));
    Inertia::new(b.mass, Vector3::from(b.com), r * principal * r.transpose())
}

fn placement(turn: &[f64; 3], translation: &[f64; 3]) -> SE3 {
    SE3::new(exp3(&Vector3::from(*turn)), Vector3::from(*translation))
}

/// The model of a tree spec, joints added depth first.
fn build(spec: &TreeSpec) -> Model {
    let mut b = ModelBuilder::new("random tree");
    let mut parent_of: Vec<Option<usize>> = Vec::new();
    let mut root = None;
    if spec.floating {
        let j = b
            .add_joint(
                None,
                "root_joint",
                JointKind::FreeFlyer,
                SE3::identity(),
                JointLimits::default(),
            )
            .unwrap();
        b.add_body(Some(j), "root_body", SE3::identity(), inertia(&spec.root_body)).unwrap();
        parent_of.push(None);
        root = Some(j);
    }
    let mut last = root;
    for (k, js) in spec.joints.iter().enumerate() {
        // The path from the last joint added up to the root (or the world).
        let mut path = vec![last];
        while let Some(j) = *path.last().unwrap() {
            if Some(j) == root {
                break;
            }
            path.push(parent_of[j]);
        }
        let parent = path[js.up % path.len()];
        let axis = match js.coordinate_axis {
            Some((i, positive)) => Vector3::ith(i, if positive { 1.0 } else { -1.0 }),
            None => {
                let a = Vector3::from(js.random_axis);
                if a.norm() < 0.1 { Vector3::new(0.3, -0.5, 0.8) } else { a }
            }
        };
        let kind = match js.kind {
            0 => JointKind::Revolute { axis },
            1 => JointKind::RevoluteUnbounded { axis },
            _ => JointKind::Prismatic { axis },
        };
        let j = b
            .add_joint(
                parent,
                &format!("j{k}"),
                kind,
                placement(&js.turn, &js.translation),
                JointLimits::default(),
            )
            .unwrap();
        b.add_body(Some(j), &format!("b{k}"), SE3::identity(), inertia(&js.body)).unwrap();
        parent_of.push(parent);
        last = Some(j);
    }
    b.build().unwrap()
}

fn case(spec: &TreeSpec) -> (Model, State) {
    let model = build(spec);
    let s = State::random(&model, spec.seed);
    (model, s)
}

// ------------------------------------------------------------------------------------------
// Helpers (the linear-algebra ones are in common/)
// ------------------------------------------------------------------------------------------

/// The error of a central difference at h, after checking that where the error at 10 h is
/// above rounding, the one at h is smaller (truncation shrinks as h^2; a wrong derivative
/// does not).
fn central(mut error_at: impl FnMut(f64) -> f64) -> Result<f64, TestCaseError> {
    let (e, coarse) = (error_at(H), error_at(10.0 * H));
    if coarse > 1e-3 * FD {
        prop_assert!(
            e < coarse,
            "the error does not shrink with h: {e:.2e} at h, {coarse:.2e} at 10 h"
        );
    }
    Ok(e)
}

fn motion(v: [f64; 6]) -> Motion {
    Motion::new(Vector3::new(v[0], v[1], v[2]), Vector3::new(v[3], v[4], v[5]))
}

fn force(v: [f64; 6]) -> Force {
    Force::new(Vector3::new(v[0], v[1], v[2]), Vector3::new(v[3], v[4], v[5]))
}

fn six() -> impl Strategy<Value = [f64; 6]> {
    [-2.0..2.0, -2.0..2.0, -2.0..2.0, -2.0..2.0, -2.0..2.0, -2.0..2.0]
}

fn transform() -> impl Strategy<Value = SE3> {
    (turn(), vec3(2.0)).prop_map(|(t, p)| placement(&t, &p))
}

// ------------------------------------------------------------------------------------------
// The runner: each property returns its residuals as fractions of their tolerances
// ------------------------------------------------------------------------------------------

/// The residuals of one case, each as a fraction of its tolerance; `check` fails the case
/// (and proptest shrinks it) when one is above 1 or NaN.
#[derive(Default)]
struct Residuals {
    worst: f64,
    what: &'static str,
}

impl Residuals {
    fn check(
        &mut self,
        what: &'static str,
        error: f64,
        tolerance: f64,
    ) -> Result<(), TestCaseError> {
        let ratio = error / tolerance;
        // NaN fails too.
        if ratio.is_nan() || ratio > 1.0 {
            return Err(TestCaseError::fail(format!(
                "{what}: {error:.3e} over the tolerance {tolerance:.0e}"
            )));
        }
        if ratio > self.worst {
            (self.worst, self.what) = (ratio, what);
        }
        Ok(())
    }
}

/// Runs `property` on `cases` values of `strategy`, and prints the worst residual seen as a
/// fraction of its tolerance (the margin the tolerance leaves).
fn check<S: Strategy>(
    name: &str,
    cases: u32,
    strategy: S,
    property: impl Fn(S::Value, &mut Residuals) -> Result<(), TestCaseError>,
) where
    S::Value: std::fmt::Debug,
{
    let config = Config {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "tests/properties.proptest-regressions",
        ))),
        ..Config::default()
    };
    let worst = std::cell::RefCell::new((0.0f64, ""));
    let mut runner = TestRunner::new(config);
    let outcome = runner.run(&strategy, |value| {
        let mut r = Residuals::default();
        property(value, &mut r)?;
        let mut w = worst.borrow_mut();
        if r.worst > w.0 {
            *w = (r.worst, r.what);
        }
        Ok(())
    });
    if let Err(e) = outcome {
        panic!("{name}: {e}");
    }
    let (ratio, what) = *worst.borrow();
    println!("{name}: {cases} cases, worst residual {ratio:.2e} of its tolerance ({what})");
}

// ------------------------------------------------------------------------------------------
// Spatial algebra
// ------------------------------------------------------------------------------------------

/// Composition is associative, the inverse inverts, and the actions on motions, forces and
/// inertias compose as the transforms do; the power pairing is frame independent. Values are
/// O(1) (|p| <= 3.5 m, |m|, |f| <= 3.5): errors are some ulps of the terms; 1e-11 absolute
/// (TIGHT times ten for the products of three transforms' sizes) bounds them.
#[test]
fn transforms_compose_and_invert() {
    let strategy = (transform(), transform(), transform(), six(), six());
    check("transforms compose and invert", 256, strategy, |(a, b, c, m, f), r| {
        let (m, f) = (motion(m), force(f));
        let tol = 10.0 * TIGHT;
        r.check(
            "(AB)C = A(BC)",
            (((a * b) * c).to_homogeneous() - (a * (b * c)).to_homogeneous()).amax(),
            tol,
        )?;
        r.check(
            "A A^-1 = 1",
            ((a * a.inverse()).to_homogeneous() - nalgebra::Matrix4::identity()).amax(),
            tol,
        )?;
        r.check(
            "A^-1 A = 1",
            ((a.inverse() * a).to_homogeneous() - nalgebra::Matrix4::identity()).amax(),
            tol,
        )?;
        let ab = a * b;
        r.check(
            "(AB) m = A (B m)",
            (ab.act_motion(&m).to_vector() - a.act_motion(&b.act_motion(&m)).to_vector()).amax(),
            tol,
        )?;
        r.check(
            "(AB)* f = A* (B* f)",
            (ab.act_force(&f).to_vector() - a.act_force(&b.act_force(&f)).to_vector()).amax(),
            tol,
        )?;
        r.check(
            "(AB)^-1 m = B^-1 (A^-1 m)",
            (ab.act_inv_motion(&m).to_vector()
                - b.act_inv_motion(&a.act_inv_motion(&m)).to_vector())
            .amax(),
            tol,
        )?;
        r.check(
            "A^-1 (A m) = m",
            (a.act_inv_motion(&a.act_motion(&m)).to_vector() - m.to_vector()).amax(),
            tol,
        )?;
        r.check(
            "A^-1* (A* f) = f",
            (a.act_inv_force(&a.act_force(&f)).to_vector() - f.to_vector()).amax(),
            tol,
        )?;
        r.check(
            "inverse().act = act_inv",
            (a.inverse().act_motion(&m).to_vector() - a.act_inv_motion(&m).to_vector()).amax(),
            tol,
        )?;
        r.check(
            "X(AB) = X(A) X(B)",
            (ab.action_matrix() - a.action_matrix() * b.action_matrix()).amax(),
            tol,
        )?;
        r.check(
            "(A m) . (A* f) = m . f",
            (a.act_motion(&m).dot(&a.act_force(&f)) - m.dot(&f)).abs(),
            tol,
        )?;
        let body = Inertia::new(
            2.0,
            Vector3::new(0.1, -0.2, 0.3),
            Matrix3::new(0.3, 0.01, -0.02, 0.01, 0.2, 0.03, -0.02, 0.03, 0.4),
        );
        let (i_ab, i_a_b) =
            (ab.act_inertia(&body).to_matrix(), a.act_inertia(&b.act_inertia(&body)).to_matrix());
        r.check("(AB) I = A (B I)", (i_ab - i_a_b).amax() / i_ab.amax(), tol)?;
        let moved = a.act_inertia(&body).mul_motion(&a.act_motion(&m));
        r.check(
            "(A I)(A m) = A* (I m)",
            (moved.to_vector() - a.act_force(&body.mul_motion(&m)).to_vector()).amax()
                / i_ab.amax(),
            tol,
        )
    });
}

/// The motion and force cross products are dual, antisymmetric, and commute with
/// transforms: (m x* f) . n = -(m x n) . f, m x m = 0, m x n = -(n x m),
/// X (m x n) = (X m) x (X n), X* (m x* f) = (X m) x* (X* f), and a body's gyroscopic force
/// m x* (I m) does no work along m.
#[test]
fn cross_products_are_dual_and_equivariant() {
    check(
        "cross products dual and equivariant",
        256,
        (six(), six(), six(), transform()),
        |(m, n, f, x), r| {
            let (m, n, f) = (motion(m), motion(n), force(f));
            let tol = 10.0 * TIGHT;
            r.check(
                "(m x* f) . n = -(m x n) . f",
                (m.cross_force(&f).dot(&n) + m.cross_motion(&n).dot(&f)).abs(),
                tol,
            )?;
            r.check("m x m = 0", m.cross_motion(&m).to_vector().amax(), tol)?;
            r.check(
                "m x n = -(n x m)",
                (m.cross_motion(&n).to_vector() + n.cross_motion(&m).to_vector()).amax(),
                tol,
            )?;
            let body = Inertia::new(
                1.5,
                Vector3::new(0.2, 0.1, -0.1),
                Matrix3::from_diagonal(&Vector3::new(0.1, 0.2, 0.25)),
            );
            r.check("(m x* I m) . m = 0", m.cross_force(&body.mul_motion(&m)).dot(&m).abs(), tol)?;
            let lhs = x.act_motion(&m.cross_motion(&n)).to_vector();
            r.check(
                "X (m x n) = (X m) x (X n)",
                (lhs - x.act_motion(&m).cross_motion(&x.act_motion(&n)).to_vector()).amax(),
                10.0 * tol,
            )?;
            let lhs = x.act_force(&m.cross_force(&f)).to_vector();
            r.check(
                "X* (m x* f) = (X m) x* (X* f)",
                (lhs - x.act_motion(&m).cross_force(&x.act_force(&f)).to_vector()).amax(),
                10.0 * tol,
            )
        },
    );
}

// ------------------------------------------------------------------------------------------
// Dynamics on random trees
// ------------------------------------------------------------------------------------------

/// Forward kinematics composes the joint placements down the tree, oMi = oM(parent) liMi,
/// and keeps rotations orthonormal.
#[test]
fn placements_compose_down_the_tree() {
    check("placements compose down the tree", CASES, tree(), |spec, r| {
        let (model, s) = case(&spec);
        let mut data = Data::new(&model);
        spatial::forward_kinematics(&model, &mut data, &s.q).unwrap();
        for (i, joint) in model.joints().iter().enumerate() {
            let local = data.joint_placements_in_parent()[i];
            let expected = joint.parent.map_or(local, |p| data.joint_placements()[p] * local);
            let scale = 1.0 + expected.translation.amax();
            r.check(
                "oMi = oMp liMi",
                (data.joint_placements()[i].to_homogeneous() - expected.to_homogeneous()).amax()
                    / scale,
                TIGHT,
            )?;
            let rot = data.joint_placements()[i].rotation;
            r.check("R^T R = 1", (rot.transpose() * rot - Matrix3::identity()).amax(), TIGHT)?;
        }
        Ok(())
    });
}

/// M(q) is symmetric and positive definite, numerically: its smallest eigenvalue clears
/// the eigenvalues' rounding (about U ||M||) by three decades, and both Cholesky
/// factorisations (nalgebra's dense one and the library's sparse one) succeed.
#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    check("M symmetric positive definite", CASES, tree(), |spec, r| {
        let (model, s) = case(&spec);
        let mut data = Data::new(&model);
        let m = spatial::crba(&model, &mut data, &s.q).unwrap().clone();
        r.check("M - M^T", (&m - m.transpose()).amax() / m.amax(), TIGHT)?;
        let eigen = m.clone().symmetric_eigenvalues();
        // As a residual: 1e3 U lambda_max / lambda_min must be below 1.
        r.check(
            "lambda_min > 1e3 U lambda_max",
            1e3 * f64::EPSILON * eigen.max() / eigen.min().max(0.0),
            1.0,
        )?;
        prop_assert!(m.clone().cholesky().is_some());
        prop_assert!(spatial::cholesky_decompose(&model, &mut data).is_ok());
        Ok(())
    });
}

/// ABA(q, v, RNEA(q, v, a)) = a, to cond(M) of the forward error, and
/// M ABA(q, v, tau) + nle(q, v) = tau, the backward error, to the size of its terms.
#[test]
fn aba_inverts_rnea_and_m_aba_plus_nle_is_tau() {
    check("ABA inverts RNEA; M ABA + nle = tau", CASES, tree(), |spec, r| {
        let (model, s) = case(&spec);
        let mut data = Data::new(&model);
        let m = spatial::crba(&model, &mut data, &s.q).unwrap().clone();
        let nle = spatial::nonlinear_effects(&model, &mut data, &s.q, &s.v).unwrap().clone();
        let tau = spatial::rnea(&model, &mut data, &s.q, &s.v, &s.a).unwrap().clone();
        let a = spatial::aba(&model, &mut data, &s.q, &s.v, tau.as_slice()).unwrap().clone();
        let scale = forward_error_scale(&m, &s.a, tau.as_slice(), nle.as_slice());
        r.check(
            "ABA(RNEA(a)) - a, of cond(M) (|a| + (|tau| + |nle|) / ||M||)",
            (&a - dv(&s.a)).amax() / scale,
            TIGHT,
        )?;
        let a = spatial::aba(&model, &mut data, &s.q, &s.v, &s.tau).unwrap().clone();
        let scale = norm_inf(&m) * a.amax() + nle.amax() + amax(&s.tau);
        r.check(
            "M ABA(tau) + nle - tau, of the terms",
            (&m * &a + &nle - dv(&s.tau)).amax() / scale,
            TIGHT,
        )
    });
}

/// Without contact, along the ABA motion q(t) = q (+) t v, v(t) = v + t ABA(q, v, tau),
/// d(KE + PE)/dt = v . tau (central differences). The torques are RNEA(q, v, a) for a of
/// order one, so that the motion's time scale is about 1 s (see identities.rs).
#[test]
fn energy_rate_is_the_power_of_the_torques() {
    check("d(KE + PE)/dt = v . tau", CASES, tree(), |spec, r| {
        let (model, s) = case(&spec);
        let mut data = Data::new(&model);
        let tau = spatial::rnea(&model, &mut data, &s.q, &s.v, &s.a).unwrap().clone();
        let a = spatial::aba(&model, &mut data, &s.q, &s.v, tau.as_slice()).unwrap().clone();
        let m = spatial::crba(&model, &mut data, &s.q).unwrap().clone();
        let nle = spatial::nonlinear_effects(&model, &mut data, &s.q, &s.v).unwrap().clone();
        let v = dv(&s.v);
        let vabs = v.abs();
        let terms = vabs.dot(&(m.abs() * a.abs())) + vabs.dot(&(tau.abs() + nle.abs()));
        let ke = spatial::kinetic_energy(&model, &mut data, &s.q, &s.v).unwrap();
        let pe = spatial::potential_energy(&model, &mut data, &s.q).unwrap();
        let scale = ke.abs() + pe.abs() + terms;
        let power = v.dot(&tau);
        let error = central(|h| {
            let mut energy = |t: f64| {
                let (q, vt) = (step(&model, &s.q, &s.v, t), axpy(&s.v, a.as_slice(), t));
                spatial::kinetic_energy(&model, &mut data, &q, &vt).unwrap()
                    + spatial::potential_energy(&model, &mut data, &q).unwrap()
            };
            ((energy(h) - energy(-h)) / (2.0 * h) - power).abs() / scale
        })?;
        r.check("central difference of KE + PE - v . tau", error, FD)
    });
}

/// Ag v = hg = the sum of the bodies' momenta about the centre of mass (from forward
/// kinematics, body by body), and its linear part is the total mass times vcom.
#[test]
fn centroidal_map_gives_the_momentum() {
    check("Ag v = hg", CASES, tree(), |spec, r| {
        let (model, s) = case(&spec);
        let mut data = Data::new(&model);
        let ag = spatial::ccrba(&model, &mut data, &s.q, &s.v).unwrap().clone();
        let hg = data.centroidal_momentum().to_vector();
        let scale = ag.abs().column_sum().amax() * amax(&s.v);
        r.check("Ag v - hg", (&ag * dv(&s.v) - hg).amax() / scale, TIGHT)?;
        spatial::forward_kinematics_velocity(&model, &mut data, &s.q, &s.v).unwrap();
        let (mut total, mut terms) = (Force::zero(), 0.0);
        for (i, joint) in model.joints().iter().enumerate() {
            let world = data.joint_placements()[i]
                .act_force(&joint.inertia.mul_motion(&data.joint_velocities()[i]));
            terms += world.linear.amax() + world.angular.amax();
            total += world;
        }
        let com = *spatial::center_of_mass(&model, &mut data, &s.q).unwrap();
        // The moment about the CoM subtracts c x h_lin from the one about the origin.
        let terms = terms * (1.0 + com.amax());
        r.check(
            "sum of body momenta about the CoM - hg",
            (total.moment_about(&com).to_vector() - hg).amax() / terms,
            TIGHT,
        )?;
        let vcom = *spatial::center_of_mass_velocity(&model, &mut data, &s.q, &s.v).unwrap();
        r.check(
            "hg linear - m vcom",
            (hg.fixed_rows::<3>(0) - vcom * model.total_mass()).amax() / scale,
            TIGHT,
        )
    });
}

/// For a free-flyer without contact, gravity is the only external wrench, and about the
/// centre of mass it has no moment: d hg / dt = Ag a + dAg v = (m g, 0) for
/// a = ABA(q, v, tau) and any joint torques (none on the free-flyer). The error of ABA's
/// a is large only along M's small eigenvalues, but Ag a is the base rows of M a (moved to
/// the CoM), and M a is backward stable: the scale is ABA's backward error times the lever
/// arm from the base to the CoM, with the terms of the sum.
#[test]
fn centroidal_momentum_changes_by_the_weight_alone() {
    check("d hg/dt = (m g, 0) for a free-flyer", CASES, tree(), |mut spec, r| {
        spec.floating = true;
        let (model, s) = case(&spec);
        let mut data = Data::new(&model);
        let mut tau = s.tau.clone();
        tau[..6].fill(0.0);
        let a = spatial::aba(&model, &mut data, &s.q, &s.v, &tau).unwrap().clone();
        let m = spatial::crba(&model, &mut data, &s.q).unwrap().clone();
        let nle = spatial::nonlinear_effects(&model, &mut data, &s.q, &s.v).unwrap().clone();
        let dag = spatial::dccrba(&model, &mut data, &s.q, &s.v).unwrap().clone();
        let ag = data.centroidal_map().clone();
        let com = *data.com();
        let rate = &ag * &a + &dag * dv(&s.v);
        let weight = model.gravity() * model.total_mass();
        let lever = 1.0 + (com - Vector3::new(s.q[0], s.q[1], s.q[2])).amax();
        let scale = (ag.abs() * a.abs()).amax()
            + (dag.abs() * dv(&s.v).abs()).amax()
            + weight.amax()
            + lever * (norm_inf(&m) * a.amax() + nle.amax() + amax(&tau));
        r.check(
            "linear: Ag a + dAg v - m g",
            (rate.fixed_rows::<3>(0) - weight).amax() / scale,
            TIGHT,
        )?;
        r.check("angular: Ag a + dAg v", rate.fixed_rows::<3>(3).amax() / scale, TIGHT)?;
        let drift =
            spatial::centroidal_momentum_drift(&model, &mut data, &s.q, &s.v).unwrap().to_vector();
        r.check(
            "centroidal_momentum_drift - dAg v",
            (drift - &dag * dv(&s.v)).amax() / scale,
            TIGHT,
        )
    });
}

/// The same rate by central differences of hg along the motion, so that dAg itself is
/// checked against its definition: (hg(t + h) - hg(t - h)) / 2h = Ag a + dAg v, fixed base
/// and free-flyer.
#[test]
fn centroidal_rate_matches_finite_differences() {
    check("d hg/dt = Ag a + dAg v (central differences)", CASES, tree(), |spec, r| {
        let (model, s) = case(&spec);
        let mut data = Data::new(&model);
        let dag = spatial::dccrba(&model, &mut data, &s.q, &s.v).unwrap().clone();
        let ag = data.centroidal_map().clone();
        let hg = data.centroidal_momentum().to_vector();
        let analytic = &ag * dv(&s.a) + &dag * dv(&s.v);
        let scale = hg.amax() + analytic.amax() + ag.abs().column_sum().amax();
        let error = central(|h| {
            let mut hg_at = |t: f64| {
                let (q, v) = (step(&model, &s.q, &s.v, t), axpy(&s.v, &s.a, t));
                spatial::ccrba(&model, &mut data, &q, &v).unwrap();
                data.centroidal_momentum().to_vector()
            };
            ((hg_at(h) - hg_at(-h)) / (2.0 * h) - analytic).amax() / scale
        })?;
        r.check("central difference of hg - (Ag a + dAg v)", error, FD)
    });
}
