//! The reliability sweep over the wasm API's input (README, reliability), natively: the
//! `dynamics` and `demo` layers behind the JavaScript bindings (which only turn their `Err`
//! strings into JavaScript `Error`s) get malformed input of every kind and must answer with an
//! error value, never a panic.

use std::panic::{AssertUnwindSafe, catch_unwind};

use trot_wasm::demo::{Demo, TerrainChoice, parse_gait, parse_kind};
use trot_wasm::dynamics::Dynamics;

const VEHICLE: &str = include_str!("../../models/vehicle.urdf");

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

#[test]
fn the_demo_refuses_bad_commands_parameters_and_loads() {
    assert!(TerrainChoice::parse("").is_err() && TerrainChoice::parse("hill").is_err());
    assert!(parse_kind("").is_err() && parse_kind("VMC").is_err());
    let mut demo = Demo::new(TerrainChoice::Flat).unwrap();
    let bad = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300, -1e300];
    for x in bad {
        assert!(no_panic("set_command", || demo.set_command(x, 0.0)).is_err(), "forward {x}");
        assert!(no_panic("set_command", || demo.set_command(0.0, x)).is_err(), "lateral {x}");
        assert!(
            no_panic("set_smc", || demo.set_smc(x, 1500.0, 30.0, 150.0)).is_err(),
            "lambda {x}"
        );
        assert!(no_panic("set_smc", || demo.set_smc(30.0, 1500.0, x, 150.0)).is_err(), "D {x}");
        assert!(no_panic("drop_load", || demo.drop_load(x)).is_err(), "mass {x}");
        assert!(no_panic("drop_load_from", || demo.drop_load_from(60.0, x)).is_err(), "height {x}");
        assert!(no_panic("advance", || demo.advance(x)).is_err(), "advance {x}");
        assert!(no_panic("set_yaw_rate", || demo.set_yaw_rate(x)).is_err(), "yaw rate {x}");
        for offset in [[x, 0.0], [0.0, x]] {
            let drop = || demo.drop_load_at(60.0, 0.05, offset);
            assert!(no_panic("drop_load_at", drop).is_err(), "offset {offset:?}");
        }
        // A drag of any finite length is clamped; only a non-finite one is refused.
        match no_panic("drag_push", || demo.drag_push([x, x])) {
            Ok(f) => assert!(x.is_finite() && f.iter().all(|f| f.is_finite()), "drag {x}: {f:?}"),
            Err(e) => assert!(!x.is_finite(), "drag {x}: {e}"),
        }
        demo.release_push();
    }
    assert!(parse_gait("").is_err() && parse_gait("Trot").is_err());
    for mass in [0.0, -1.0] {
        assert!(no_panic("drop_load", || demo.drop_load(mass)).is_err(), "mass {mass}");
    }
    assert!(no_panic("remove_load", || demo.remove_load()).is_err(), "no load to remove");
    assert!(no_panic("advance", || demo.advance(-1.0)).is_err());
    // The demo still runs after all that.
    no_panic("advance", || demo.advance(0.05)).unwrap();
    assert!(demo.fault().is_none(), "{:?}", demo.fault());
}
