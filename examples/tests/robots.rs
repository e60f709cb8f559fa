//! Every built-in robot trots with a load of 30 % of its mass, as `trot run --robot NAME
//! --load KG@3-100 --vx 0.3 --vy 0 --duration 10` runs it, and again given only the path of
//! its bare URDF (described on the fly). Each run must not fall, must carry the load to the end,
//! and must meet the figures of the "any quadruped" set-up:
//! - the mass estimate within 10 % of the true mass from 1.5 s after each change (the start
//!   and the landing),
//! - the height within 5 % of the desired height from 1 s after each change,
//! - the mean |vx error| at most 0.1 m/s over 3-10 s.
//!
//! Release only (about a second of wall time per run):
//! `cargo test --release -p trot --test robots -- --nocapture`.

use closed_loop::metrics::{mean_over, worst_after_changes};
use controller::models::BUILTIN;
use trot::run::{Ending, RunResult, run};
use trot::spec::{self, Load, RunSpec};

const LOAD_FRACTION: f64 = 0.3;
const LANDING: f64 = 3.0;
const DURATION: f64 = 10.0;
const FORWARD: f64 = 0.3;

/// The run of `trot run --robot ROBOT --load KG@3-100 --vx 0.3 --vy 0 --duration 10`.
fn trot_with_load(robot: &str) -> RunResult {
    let robot = spec::robot(robot).unwrap_or_else(|e| panic!("{e}"));
    let mass = robot.model().unwrap().total_mass();
    let spec = RunSpec {
        name: robot.name.clone(),
        height: robot.standing_height,
        robot,
        vx: FORWARD,
        vy: 0.0,
        loads: vec![Load { mass: LOAD_FRACTION * mass, t0: LANDING, t1: 100.0, offset: [0.0; 2] }],
        duration: DURATION,
        ..RunSpec::default()
    };
    run(&spec, |_| {}).unwrap_or_else(|e| panic!("{e}"))
}

/// The figures of a run, and the failures among them.
fn check(label: &str, r: &RunResult) -> Vec<String> {
    let trace = &r.trace;
    let mut failures = Vec::new();
    if r.ending != Ending::Completed {
        failures.push(format!("{label}: {:?}", r.ending));
        return failures;
    }
    let last = trace.last().unwrap();
    if !last.resting {
        failures.push(format!("{label}: the load is not on the robot at the end"));
    }
    let desired = r.spec.height;
    let worst_mass =
        worst_after_changes(trace, 1.5, |s| (s.mass_est - s.mass_true).abs() / s.mass_true)
            .unwrap();
    let worst_height =
        worst_after_changes(trace, 1.0, |s| (s.z - desired).abs() / desired).unwrap();
    let vx = mean_over(trace, 3.0, DURATION + 1.0, |s| (s.vx - s.vx_des).abs()).unwrap();
    let pitch = mean_over(trace, 3.0, DURATION + 1.0, |s| s.pitch).unwrap();
    println!(
        "{label:>28}: mass {:7.2} kg, load {:6.2} kg, estimate error {:5.1} %, height error {:4.1} % of {:.3} m, mean |vx error| {:.3} m/s, mean pitch {:+.3} rad",
        r.vehicle_mass,
        last.load_mass,
        100.0 * worst_mass,
        100.0 * worst_height,
        desired,
        vx,
        pitch
    );
    if worst_mass > 0.10 {
        failures.push(format!("{label}: mass estimate {:.1} % off", 100.0 * worst_mass));
    }
    if worst_height > 0.05 {
        failures.push(format!("{label}: height {:.1} % off", 100.0 * worst_height));
    }
    if vx > 0.1 {
        failures.push(format!("{label}: mean |vx error| {vx:.3} m/s"));
    }
    failures
}

/// The bare URDF of built-in robot `name`, as a user would have it.
fn urdf_path(name: &str) -> String {
    let file = if name == "vehicle" { "vehicle.urdf".into() } else { format!("urdf/{name}.urdf") };
    format!("{}/../models/{file}", env!("CARGO_MANIFEST_DIR"))
}

#[test]
#[cfg_attr(debug_assertions, ignore = "release only: cargo test --release -p trot --test robots")]
fn every_built_in_robot_trots_with_a_load_of_30_percent_of_its_mass() {
    let mut failures = Vec::new();
    for name in BUILTIN {
        failures.extend(check(name, &trot_with_load(name)));
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
#[cfg_attr(debug_assertions, ignore = "release only: cargo test --release -p trot --test robots")]
fn every_robot_trots_given_only_its_bare_urdf() {
    let mut failures = Vec::new();
    for name in BUILTIN {
        let path = urdf_path(name);
        failures.extend(check(&format!("{name} (bare URDF)"), &trot_with_load(&path)));
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
