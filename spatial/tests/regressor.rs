//! The regressors: inverse dynamics is linear in the bodies' dynamic parameters.
//! - `joint_torque_regressor(q, v, a) pi = rnea(q, v, a)` on the shipped models, fixed and
//!   free-flyer, at random states;
//! - `body_regressor(v, a) I.to_dynamic_parameters() = I a + v x* I v` on random inertias;
//! - the dynamic parameters round trip, and their order is Pinocchio's;
//! - bad input is refused with the typed errors.
//!
//! Tolerance: both sides sum the same O(depth) terms in a different order, so they agree to a
//! few hundred ulps of the largest term; `1e-10 (1 + max |tau|)` leaves a wide margin.

#[allow(dead_code)] // the helpers this file does not use
mod common;

use common::{State, amax};
use nalgebra::{DVector, SVector};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use spatial::urdf::{self, Root};
use spatial::{Data, Error, Inertia, Matrix3, Model, Motion, Vector3};

const URDFS: [&str; 5] = [
    "oracle-tests/urdf/solo12.urdf",
    "oracle-tests/urdf/hyq.urdf",
    "oracle-tests/urdf/zoo.urdf",
    "oracle-tests/urdf/panda.urdf",
    "models/vehicle.urdf",
];

fn load(file: &str, root: Root) -> Model {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(file);
    urdf::from_path(path, root).unwrap_or_else(|e| panic!("{file}: {e}"))
}

/// The stacked dynamic parameters of every joint's body, in joint order.
fn parameters(model: &Model) -> DVector<f64> {
    let mut pi = DVector::zeros(10 * model.joints().len());
    for (j, joint) in model.joints().iter().enumerate() {
        pi.rows_mut(10 * j, 10).copy_from(&joint.inertia.to_dynamic_parameters());
    }
    pi
}

#[test]
fn the_joint_torque_regressor_times_the_parameters_is_rnea() {
    let mut worst = 0.0_f64;
    for (k, file) in URDFS.iter().enumerate() {
        for root in [Root::Fixed, Root::FreeFlyer] {
            let model = load(file, root);
            let (nv, nj) = (model.nv(), model.joints().len());
            let pi = parameters(&model);
            let mut data = Data::new(&model);
            assert_eq!(data.joint_torque_regressor().shape(), (nv, 10 * nj));
            for seed in 0..4 {
                let s = State::random(&model, 100 * k as u64 + 10 * root as u64 + seed);
                let y = spatial::joint_torque_regressor(&model, &mut data, &s.q, &s.v, &s.a)
                    .unwrap()
                    .clone();
                assert_eq!(&y, data.joint_torque_regressor());
                let tau = spatial::rnea(&model, &mut data, &s.q, &s.v, &s.a).unwrap().clone();
                let err = (&y * &pi - &tau).amax() / (1.0 + amax(tau.as_slice()));
                worst = worst.max(err);
                assert!(err < 1e-10, "{file} ({root:?}) seed {seed}: relative error {err:e}");
                // A joint's block is zero on the rows of joints outside its support.
                for j in 0..nj {
                    let mut support = vec![false; nj];
                    let mut i = Some(j);
                    while let Some(a) = i {
                        support[a] = true;
                        i = model.joints()[a].parent;
                    }
                    for (i, other) in
                        model.joints().iter().enumerate().filter(|(i, _)| !support[*i])
                    {
                        let block = y.view((other.idx_v, 10 * j), (other.nv(), 10));
                        assert!(block.amax() == 0.0, "{file}: joint {i} rows of body {j}");
                    }
                }
            }
        }
    }
    println!("worst relative error of Y pi against rnea: {worst:e}");
}

#[test]
fn the_regressor_is_the_same_after_another_model_state() {
    // Structural zeros stay zero from one call to the next: a second call at another state,
    // then the first state again, gives the first result bit for bit.
    let model = load("oracle-tests/urdf/zoo.urdf", Root::FreeFlyer);
    let mut data = Data::new(&model);
    let (s1, s2) = (State::random(&model, 7), State::random(&model, 8));
    let y1 =
        spatial::joint_torque_regressor(&model, &mut data, &s1.q, &s1.v, &s1.a).unwrap().clone();
    spatial::joint_torque_regressor(&model, &mut data, &s2.q, &s2.v, &s2.a).unwrap();
    let again = spatial::joint_torque_regressor(&model, &mut data, &s1.q, &s1.v, &s1.a).unwrap();
    assert_eq!(&y1, again);
}

fn random_vector3(rng: &mut SmallRng, scale: f64) -> Vector3 {
    Vector3::from_fn(|_, _| rng.random_range(-scale..scale))
}

/// A physically consistent random inertia: positive mass, an offset centre of mass, and a
/// rotated diagonal inertia satisfying the triangle inequalities.
fn random_inertia(rng: &mut SmallRng) -> Inertia {
    let mass = rng.random_range(0.1..10.0);
    let com = random_vector3(rng, 0.5);
    let principal = Vector3::from_fn(|_, _| rng.random_range(0.1..1.0));
    let moments = Vector3::new(
        principal.y + principal.z,
        principal.x + principal.z,
        principal.x + principal.y,
    ) * mass
        * 0.1;
    let axis = nalgebra::Unit::new_normalize(random_vector3(rng, 1.0));
    let r = nalgebra::Rotation3::from_axis_angle(&axis, rng.random_range(-3.0..3.0));
    let r = r.into_inner();
    Inertia::new(mass, com, r * Matrix3::from_diagonal(&moments) * r.transpose())
}

#[test]
fn the_body_regressor_times_the_parameters_is_the_body_force() {
    let mut rng = SmallRng::seed_from_u64(42);
    for _ in 0..200 {
        let inertia = random_inertia(&mut rng);
        let v = Motion::new(random_vector3(&mut rng, 2.0), random_vector3(&mut rng, 2.0));
        let a = Motion::new(random_vector3(&mut rng, 10.0), random_vector3(&mut rng, 10.0));
        let f = inertia.mul_motion(&a) + v.cross_force(&inertia.mul_motion(&v));
        let y = spatial::body_regressor(&v, &a) * inertia.to_dynamic_parameters();
        let scale = 1.0 + f.to_vector().amax();
        assert!((y - f.to_vector()).amax() < 1e-12 * scale, "{inertia:?} {v:?} {a:?}");
    }
}

#[test]
fn dynamic_parameters_round_trip_in_pinocchios_order() {
    let mut rng = SmallRng::seed_from_u64(3);
    for _ in 0..100 {
        let inertia = random_inertia(&mut rng);
        let p = inertia.to_dynamic_parameters();
        let back = Inertia::from_dynamic_parameters(&p);
        assert!((back.to_matrix() - inertia.to_matrix()).amax() < 1e-14);
        assert_eq!(back.to_dynamic_parameters(), p);
        let p: SVector<f64, 10> = SVector::from_fn(|_, _| rng.random_range(-1.0..1.0));
        assert_eq!(Inertia::from_dynamic_parameters(&p).to_dynamic_parameters(), p);
    }
    // The order (m, mc, Ixx, Ixy, Iyy, Ixz, Iyz, Izz), the inertia about the origin:
    // pin.Inertia(2, [1, 2, 3], [[4, .1, .2], [.1, 5, .3], [.2, .3, 6]]).toDynamicParameters().
    let inertia = Inertia::new(
        2.0,
        Vector3::new(1.0, 2.0, 3.0),
        Matrix3::new(4.0, 0.1, 0.2, 0.1, 5.0, 0.3, 0.2, 0.3, 6.0),
    );
    let expected = [2.0, 2.0, 4.0, 6.0, 30.0, -3.9, 25.0, -5.8, -11.7, 16.0];
    let p = inertia.to_dynamic_parameters();
    assert!((p - SVector::from(expected)).amax() < 1e-14, "{p}");
}

#[test]
fn bad_input_is_refused_with_typed_errors() {
    let model = load("oracle-tests/urdf/solo12.urdf", Root::FreeFlyer);
    let mut data = Data::new(&model);
    let s = State::random(&model, 1);
    let short = &s.v[1..];
    let e = spatial::joint_torque_regressor(&model, &mut data, &s.q, short, &s.a).unwrap_err();
    assert!(matches!(e, Error::Dimension { what: "v", .. }), "{e}");
    let e = spatial::joint_torque_regressor(&model, &mut data, &s.q, &s.v, short).unwrap_err();
    assert!(matches!(e, Error::Dimension { what: "a", .. }), "{e}");
    let e = spatial::joint_torque_regressor(&model, &mut data, &s.q[1..], &s.v, &s.a).unwrap_err();
    assert!(matches!(e, Error::Dimension { what: "q", .. }), "{e}");
    let mut nan = s.a.clone();
    nan[4] = f64::NAN;
    let e = spatial::joint_torque_regressor(&model, &mut data, &s.q, &s.v, &nan).unwrap_err();
    assert!(matches!(e, Error::NonFinite { what: "a", index: 4, .. }), "{e}");
    let mut q = s.q.clone();
    q[3] = 2.0;
    let e = spatial::joint_torque_regressor(&model, &mut data, &q, &s.v, &s.a).unwrap_err();
    assert!(matches!(e, Error::NotNormalized { .. }), "{e}");
    let other = load("oracle-tests/urdf/panda.urdf", Root::Fixed);
    let mut wrong = Data::new(&other);
    let e = spatial::joint_torque_regressor(&model, &mut wrong, &s.q, &s.v, &s.a).unwrap_err();
    assert!(matches!(e, Error::DataMismatch { .. }), "{e}");
}
