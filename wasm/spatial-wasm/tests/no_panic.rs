//! The reliability sweep over the dynamics library's input, natively: the `dynamics` layer
//! behind the JavaScript bindings (which only turn its `Err` strings into JavaScript `Error`s)
//! gets malformed input of every kind and must answer with an error value, never a panic.

use std::panic::{AssertUnwindSafe, catch_unwind};

use spatial_wasm::dynamics::Dynamics;

const VEHICLE: &str = include_str!("../../../models/vehicle.urdf");

#[track_caller]
fn no_panic<T>(what: &str, f: impl FnOnce() -> T) -> T {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(value) => value,
        Err(_) => panic!("{what} panicked"),
    }
}

#[test]
fn malformed_urdf_text_is_an_error() {
    for (k, xml) in [
        "",
        "not xml",
        "<robot/>",
        "<robot name='r'><link/></robot>",
        &VEHICLE[..VEHICLE.len() / 2],
        "\u{0}\u{ffff}",
    ]
    .into_iter()
    .enumerate()
    {
        for floating in [false, true] {
            let result = no_panic(&format!("from_urdf #{k}"), || {
                Dynamics::from_urdf(xml, floating).map(|_| ())
            });
            assert!(result.is_err(), "#{k} loaded");
        }
    }
}

#[test]
fn vectors_of_the_wrong_length_or_not_finite_are_errors() {
    let mut d = Dynamics::from_urdf(VEHICLE, true).unwrap();
    let (nq, nv) = (d.nq(), d.nv());
    let q0 = d.neutral();
    let mut bad_q: Vec<Vec<f64>> =
        vec![vec![], vec![0.0; nq - 1], vec![0.0; nq + 1], vec![0.0; nq]];
    for (k, x) in [(0, f64::NAN), (3, f64::INFINITY), (7, f64::NEG_INFINITY), (6, 1e300)] {
        let mut q = q0.clone();
        q[k] = x;
        bad_q.push(q);
    }
    let bad_v: Vec<Vec<f64>> =
        vec![vec![], vec![0.0; nv - 1], vec![0.0; nv + 1], vec![f64::NAN; nv]];
    let v = vec![0.0; nv];
    for (k, q) in bad_q.iter().enumerate() {
        let at = |name: &str| format!("{name} with bad q #{k}");
        assert!(
            no_panic(&at("mass_matrix"), || d.mass_matrix(q)).is_err(),
            "{}",
            at("mass_matrix")
        );
        assert!(no_panic(&at("rnea"), || d.rnea(q, &v, &v)).is_err());
        assert!(no_panic(&at("nonlinear_effects"), || d.nonlinear_effects(q, &v)).is_err());
        assert!(no_panic(&at("aba"), || d.aba(q, &v, &v)).is_err());
        assert!(no_panic(&at("centroidal_map"), || d.centroidal_map(q)).is_err());
        assert!(no_panic(&at("centroidal_momentum"), || d.centroidal_momentum(q, &v)).is_err());
        assert!(no_panic(&at("center_of_mass"), || d.center_of_mass(q)).is_err());
        assert!(no_panic(&at("frame_placements"), || d.frame_placements(q)).is_err());
    }
    for (k, bad) in bad_v.iter().enumerate() {
        let at = |name: &str| format!("{name} with bad v #{k}");
        assert!(no_panic(&at("rnea v"), || d.rnea(&q0, bad, &v)).is_err());
        assert!(no_panic(&at("rnea a"), || d.rnea(&q0, &v, bad)).is_err());
        assert!(no_panic(&at("aba"), || d.aba(&q0, &v, bad)).is_err());
        assert!(no_panic(&at("centroidal_momentum"), || d.centroidal_momentum(&q0, bad)).is_err());
    }
    // And the valid call still works afterwards.
    d.rnea(&q0, &v, &v).unwrap();
}
