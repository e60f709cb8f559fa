//! Beyond the paper: what the controller does past the paper's experiments, each as `trot run`
//! runs it, with the figures it measured printed and asserted.
//!
//! - A load as heavy as the vehicle itself (210 kg on its 210 kg) lands at 3 s of a 0.5 m/s
//!   trot and stays: no fall, and from 1.5 s after the landing the height within 3 cm of the
//!   desired and the mass estimate within 5 % of the true mass, on the plant's true state and
//!   on the robot's own estimate.
//!
//! Release only (about a second of wall time per run):
//! `cargo test --release -p trot --test beyond -- --nocapture`.

use closed_loop::metrics::max_over;
use trot::run::{Ending, RunResult, run};
use trot::spec::{self, Load, RunSpec, StateSource};

/// The run of `trot run --robot ROBOT --load KG@T0-100 --vx VX --vy 0 --duration DURATION
/// --estimator SOURCE`: a load of `load` kg landing at `t0` s that stays to the end.
fn trot_with_load(
    robot: &str,
    load: f64,
    t0: f64,
    vx: f64,
    duration: f64,
    source: StateSource,
) -> RunResult {
    let robot = spec::robot(robot).unwrap_or_else(|e| panic!("{e}"));
    let spec = RunSpec {
        name: format!("{}_{load}kg_{}", robot.name, source.name()),
        height: robot.standing_height,
        robot,
        vx,
        vy: 0.0,
        loads: vec![Load { mass: load, t0, t1: 100.0, offset: [0.0; 2] }],
        duration,
        estimator: source,
        ..RunSpec::default()
    };
    run(&spec, |_| {}).unwrap_or_else(|e| panic!("{e}"))
}

/// The largest height error (m) and relative mass-estimate error from `from` s to the end.
fn worst_from(r: &RunResult, from: f64) -> (f64, f64) {
    let end = f64::INFINITY;
    let height = max_over(&r.trace, from, end, |s| (s.z - s.z_des).abs()).unwrap();
    let mass =
        max_over(&r.trace, from, end, |s| (s.mass_est - s.mass_true).abs() / s.mass_true).unwrap();
    (height, mass)
}

#[test]
#[cfg_attr(debug_assertions, ignore = "release only: cargo test --release -p trot --test beyond")]
fn heavy_load_as_heavy_as_the_robot() {
    const LANDING: f64 = 3.0;
    const SETTLE: f64 = 1.5;
    let mut failures = Vec::new();
    for source in [StateSource::Truth, StateSource::Estimator] {
        let r = trot_with_load("vehicle", 210.0, LANDING, 0.5, 12.0, source);
        assert_eq!(r.spec.loads[0].mass, r.vehicle_mass, "a load as heavy as the robot");
        if r.ending != Ending::Completed {
            failures.push(format!("{}: {:?}", source.name(), r.ending));
            continue;
        }
        let (height, mass) = worst_from(&r, LANDING + SETTLE);
        let last = r.trace.last().unwrap();
        println!(
            "210 kg on the 210 kg vehicle ({}): from {:.1} s the height within {:.1} mm, the mass estimate within {:.2} % (final {:.1} kg of {:.1})",
            source.name(),
            LANDING + SETTLE,
            1e3 * height,
            100.0 * mass,
            last.mass_est,
            last.mass_true
        );
        if !last.resting {
            failures.push(format!("{}: the load is not on the robot at the end", source.name()));
        }
        if height > 0.03 {
            failures.push(format!("{}: height error {height} m", source.name()));
        }
        if mass > 0.05 {
            failures.push(format!("{}: mass estimate {mass} off", source.name()));
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
