//! The reliability sweep over the demo's input (README, reliability), natively: the `demo`
//! layer behind the JavaScript bindings (which only turn its `Err` strings into JavaScript
//! `Error`s) gets malformed input of every kind and must answer with an error value, never a
//! panic (the dynamics layer's sweep is spatial-wasm's `tests/no_panic.rs`).

use std::panic::{AssertUnwindSafe, catch_unwind};

use trot_wasm::demo::{Demo, TerrainChoice, parse_gait, parse_kind};

#[track_caller]
fn no_panic<T>(what: &str, f: impl FnOnce() -> T) -> T {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(value) => value,
        Err(_) => panic!("{what} panicked"),
    }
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
