//! The analytical derivatives against central finite differences on the configuration manifold
//! (`q (+) h e_k`), a witness independent of the recursions; Pinocchio checks the same
//! quantities in oracle-tests. Models: a quadruped and the zoo tree (every joint kind) with a
//! free-flyer, and a fixed-base arm.

#[allow(dead_code)]
mod common;

use common::{FD, H, State, axpy, step};
use nalgebra::{DMatrix, Matrix6xX};
use spatial::urdf::{self, Root};
use spatial::{Data, Force, Model, Motion, ReferenceFrame, Vector3};

fn models() -> Vec<(Model, &'static str)> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../oracle-tests/urdf");
    let load = |name: &str, root| urdf::from_path(format!("{dir}/{name}.urdf"), root).unwrap();
    vec![
        (load("hyq", Root::FreeFlyer), "lf_foot"),
        (load("zoo", Root::FreeFlyer), "tool"),
        (load("panda", Root::Fixed), "panda_hand"),
    ]
}

/// Central differences of `f` along each tangent direction of q: an `n x nv` matrix.
fn fd_q(model: &Model, q: &[f64], n: usize, mut f: impl FnMut(&[f64]) -> Vec<f64>) -> DMatrix<f64> {
    let mut out = DMatrix::zeros(n, model.nv());
    for k in 0..model.nv() {
        let mut e = vec![0.0; model.nv()];
        e[k] = 1.0;
        let (plus, minus) = (f(&step(model, q, &e, H)), f(&step(model, q, &e, -H)));
        for r in 0..n {
            out[(r, k)] = (plus[r] - minus[r]) / (2.0 * H);
        }
    }
    out
}

/// Central differences of `f` along each coordinate of a vector `x` of length nv.
fn fd_vec(x: &[f64], n: usize, mut f: impl FnMut(&[f64]) -> Vec<f64>) -> DMatrix<f64> {
    let mut out = DMatrix::zeros(n, x.len());
    for k in 0..x.len() {
        let mut e = vec![0.0; x.len()];
        e[k] = 1.0;
        let (plus, minus) = (f(&axpy(x, &e, H)), f(&axpy(x, &e, -H)));
        for r in 0..n {
            out[(r, k)] = (plus[r] - minus[r]) / (2.0 * H);
        }
    }
    out
}

fn assert_close(what: &str, got: &DMatrix<f64>, expected: &DMatrix<f64>) {
    assert_eq!(got.shape(), expected.shape(), "{what}");
    let scale = 1.0 + expected.amax();
    let error = (got - expected).amax();
    assert!(error < FD * scale, "{what}: error {error:e} at scale {scale}");
}

fn dyn6(m: &Matrix6xX<f64>) -> DMatrix<f64> {
    DMatrix::from_column_slice(6, m.ncols(), m.as_slice())
}

/// A force on every joint's body, in its frame.
fn some_forces(model: &Model) -> Vec<Force> {
    (0..model.joints().len())
        .map(|j| {
            let x = j as f64;
            Force::new(Vector3::new(x.sin(), 2.0, -x), Vector3::new(0.3, x.cos(), 0.1 * x))
        })
        .collect()
}

#[test]
fn rnea_derivatives_are_the_differences_of_rnea_with_and_without_external_forces() {
    for (model, _) in models() {
        let s = State::random(&model, 11);
        let fext = some_forces(&model);
        for forces in [None, Some(fext.as_slice())] {
            let mut data = Data::new(&model);
            let rnea = |data: &mut Data, q: &[f64], v: &[f64]| -> Vec<f64> {
                match forces {
                    Some(f) => spatial::rnea_with_external_forces(&model, data, q, v, &s.a, f),
                    None => spatial::rnea(&model, data, q, v, &s.a),
                }
                .unwrap()
                .as_slice()
                .to_vec()
            };
            let (dq, dv) =
                spatial::rnea_derivatives(&model, &mut data, &s.q, &s.v, &s.a, forces).unwrap();
            let (dq, dv, tau) = (dq.clone(), dv.clone(), data.tau().clone());
            let mut d = Data::new(&model);
            let name = format!("{} (fext: {})", model.name(), forces.is_some());
            let expected_tau = rnea(&mut d, &s.q, &s.v);
            assert!((tau.as_slice().iter().zip(&expected_tau)).all(|(a, b)| (a - b).abs() < 1e-9));
            assert_close(
                &format!("{name} dtau/dq"),
                &dq,
                &fd_q(&model, &s.q, model.nv(), |q| rnea(&mut d, q, &s.v)),
            );
            assert_close(
                &format!("{name} dtau/dv"),
                &dv,
                &fd_vec(&s.v, model.nv(), |v| rnea(&mut d, &s.q, v)),
            );
        }
    }
}

#[test]
fn aba_derivatives_are_the_differences_of_aba() {
    for (model, _) in models() {
        let s = State::random(&model, 12);
        let fext = some_forces(&model);
        for forces in [None, Some(fext.as_slice())] {
            let mut data = Data::new(&model);
            let aba = |data: &mut Data, q: &[f64], v: &[f64], tau: &[f64]| -> Vec<f64> {
                match forces {
                    Some(f) => spatial::aba_with_external_forces(&model, data, q, v, tau, f),
                    None => spatial::aba(&model, data, q, v, tau),
                }
                .unwrap()
                .as_slice()
                .to_vec()
            };
            let (dq, dv, dtau) =
                spatial::aba_derivatives(&model, &mut data, &s.q, &s.v, &s.tau, forces).unwrap();
            let (dq, dv, dtau) = (dq.clone(), dv.clone(), dtau.clone());
            let mut d = Data::new(&model);
            let name = format!("{} (fext: {})", model.name(), forces.is_some());
            let nv = model.nv();
            assert_close(
                &format!("{name} ddq/dq"),
                &dq,
                &fd_q(&model, &s.q, nv, |q| aba(&mut d, q, &s.v, &s.tau)),
            );
            assert_close(
                &format!("{name} ddq/dv"),
                &dv,
                &fd_vec(&s.v, nv, |v| aba(&mut d, &s.q, v, &s.tau)),
            );
            assert_close(
                &format!("{name} ddq/dtau"),
                &dtau,
                &fd_vec(&s.tau, nv, |t| aba(&mut d, &s.q, &s.v, t)),
            );
        }
    }
}

#[test]
fn centroidal_dynamics_derivatives_are_the_differences_of_hg_and_its_rate() {
    for (model, _) in models() {
        let s = State::random(&model, 13);
        let mut data = Data::new(&model);
        spatial::centroidal_dynamics_derivatives(&model, &mut data, &s.q, &s.v, &s.a).unwrap();
        let (dh_dq, dhdot_dq, dhdot_dv, ag) = (
            dyn6(data.dh_dq()),
            dyn6(data.dhdot_dq()),
            dyn6(data.dhdot_dv()),
            dyn6(data.centroidal_map()),
        );
        let mut d = Data::new(&model);
        let hg = |d: &mut Data, q: &[f64]| {
            spatial::ccrba(&model, d, q, &s.v).unwrap();
            d.centroidal_momentum().to_vector().as_slice().to_vec()
        };
        // d hg / dt = Ag a + dAg v.
        let hdot = |d: &mut Data, q: &[f64], v: &[f64], a: &[f64]| {
            let dag = spatial::dccrba(&model, d, q, v).unwrap().clone();
            let x = d.centroidal_map() * common::dv(a) + dag * common::dv(v);
            x.as_slice().to_vec()
        };
        let name = model.name().to_string();
        assert_close(&format!("{name} dh/dq"), &dh_dq, &fd_q(&model, &s.q, 6, |q| hg(&mut d, q)));
        assert_close(
            &format!("{name} dhdot/dq"),
            &dhdot_dq,
            &fd_q(&model, &s.q, 6, |q| hdot(&mut d, q, &s.v, &s.a)),
        );
        assert_close(
            &format!("{name} dhdot/dv"),
            &dhdot_dv,
            &fd_vec(&s.v, 6, |v| hdot(&mut d, &s.q, v, &s.a)),
        );
        assert_close(
            &format!("{name} dhdot/da"),
            &ag,
            &fd_vec(&s.a, 6, |a| hdot(&mut d, &s.q, &s.v, a)),
        );
        spatial::ccrba(&model, &mut d, &s.q, &s.v).unwrap();
        assert!(
            (d.centroidal_momentum().to_vector() - data.centroidal_momentum().to_vector()).amax()
                < 1e-12
        );
    }
}

/// The frame's twist and spatial acceleration in `reference`, after forward kinematics; in
/// `LocalWorldAligned`, at the fixed world point `point` (Pinocchio's convention for the
/// derivatives).
fn frame_motion(
    model: &Model,
    data: &mut Data,
    frame: usize,
    reference: ReferenceFrame,
    point: &Vector3,
    (q, v, a): (&[f64], &[f64], &[f64]),
) -> (Motion, Motion) {
    spatial::forward_kinematics_acceleration(model, data, q, v, a).unwrap();
    let at = if reference == ReferenceFrame::LocalWorldAligned {
        ReferenceFrame::World
    } else {
        reference
    };
    let twist = spatial::frame_velocity(model, data, frame, at).unwrap();
    let mut acceleration = spatial::frame_classical_acceleration(model, data, frame, at).unwrap();
    acceleration.linear -= twist.angular.cross(&twist.linear);
    if reference == ReferenceFrame::LocalWorldAligned {
        let shift = |m: Motion| Motion::new(m.linear - point.cross(&m.angular), m.angular);
        return (shift(twist), shift(acceleration));
    }
    (twist, acceleration)
}

#[test]
fn frame_velocity_and_acceleration_derivatives_are_the_differences_of_the_frame_motion() {
    let frames = [ReferenceFrame::Local, ReferenceFrame::World, ReferenceFrame::LocalWorldAligned];
    for (model, frame_name) in models() {
        let frame = model.frame_index(frame_name).unwrap();
        let s = State::random(&model, 14);
        let mut data = Data::new(&model);
        spatial::forward_kinematics(&model, &mut data, &s.q).unwrap();
        let point = spatial::frame_placement(&model, &data, frame).unwrap().translation;
        let nv = model.nv();
        for reference in frames {
            spatial::forward_kinematics_derivatives(&model, &mut data, &s.q, &s.v, &s.a).unwrap();
            let mut m: Vec<Matrix6xX<f64>> = (0..5).map(|_| Matrix6xX::zeros(nv)).collect();
            let [dv_dq, dv_dv, da_dq, da_dv, da_da] = &mut m[..] else { unreachable!() };
            spatial::frame_velocity_derivatives(&model, &data, frame, reference, dv_dq, dv_dv)
                .unwrap();
            spatial::frame_acceleration_derivatives(
                &model, &data, frame, reference, da_dq, da_dv, da_da,
            )
            .unwrap();
            let mut d = Data::new(&model);
            let mut motion = |q: &[f64], v: &[f64], a: &[f64], acceleration: bool| {
                let (t, acc) = frame_motion(&model, &mut d, frame, reference, &point, (q, v, a));
                (if acceleration { acc } else { t }).to_vector().as_slice().to_vec()
            };
            let name = format!("{} {reference:?}", model.name());
            let checks: [(&str, &Matrix6xX<f64>, DMatrix<f64>); 5] = [
                ("dv/dq", dv_dq, fd_q(&model, &s.q, 6, |q| motion(q, &s.v, &s.a, false))),
                ("dv/dv", dv_dv, fd_vec(&s.v, 6, |v| motion(&s.q, v, &s.a, false))),
                ("da/dq", da_dq, fd_q(&model, &s.q, 6, |q| motion(q, &s.v, &s.a, true))),
                ("da/dv", da_dv, fd_vec(&s.v, 6, |v| motion(&s.q, v, &s.a, true))),
                ("da/da", da_da, fd_vec(&s.a, 6, |a| motion(&s.q, &s.v, a, true))),
            ];
            for (what, got, expected) in checks {
                assert_close(&format!("{name} {what}"), &dyn6(got), &expected);
            }
        }
    }
}

#[test]
fn the_jacobian_time_variation_is_the_difference_of_the_jacobian_along_v() {
    let frames = [ReferenceFrame::Local, ReferenceFrame::World, ReferenceFrame::LocalWorldAligned];
    for (model, frame_name) in models() {
        let frame = model.frame_index(frame_name).unwrap();
        let s = State::random(&model, 15);
        let mut data = Data::new(&model);
        spatial::compute_joint_jacobians_time_variation(&model, &mut data, &s.q, &s.v).unwrap();
        for reference in frames {
            let mut dj = Matrix6xX::zeros(model.nv());
            spatial::frame_jacobian_time_variation(&model, &data, frame, reference, &mut dj)
                .unwrap();
            let mut d = Data::new(&model);
            let mut jacobian = |q: &[f64]| {
                let mut j = Matrix6xX::zeros(model.nv());
                spatial::compute_frame_jacobian(&model, &mut d, q, frame, reference, &mut j)
                    .unwrap();
                j.as_slice().to_vec()
            };
            let (plus, minus) =
                (jacobian(&step(&model, &s.q, &s.v, H)), jacobian(&step(&model, &s.q, &s.v, -H)));
            let expected: Vec<f64> =
                plus.iter().zip(&minus).map(|(p, m)| (p - m) / (2.0 * H)).collect();
            let expected = DMatrix::from_column_slice(6, model.nv(), &expected);
            assert_close(&format!("{} {reference:?} dJ/dt", model.name()), &dyn6(&dj), &expected);
        }
    }
}
