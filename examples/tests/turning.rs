//! Turning and heading hold, on the plant, with the controller given the plant's true state
//! and its own estimate (`--estimator truth` and `kf`):
//! - the vehicle trotting at 0.3 m/s with a yaw rate of 0.5 rad/s, no load: the mean
//!   |yaw-rate error| over 3-10 s at most 0.05 rad/s;
//! - the vehicle at 0.3 m/s and zero yaw rate for 10 s: the heading within 0.05 rad of the
//!   start's throughout;
//! - Go1 likewise at 0.3 m/s, and at `trot run --robot go1`'s command (0.8 m/s forward,
//!   -0.2 m/s lateral), at which its heading wandered up to 1.2 rad away in 10 s on its
//!   estimate before the heading hold: within 0.05 rad on the true state, 0.2 rad on the
//!   estimate.
//!
//! Release only (about half a minute of wall time):
//! `cargo test --release -p trot --test turning -- --nocapture`.

use closed_loop::metrics::{errors, heading_drift};
use trot::run::{Ending, RunResult, run};
use trot::spec::{RunSpec, StateSource};

/// `robot` trotting at `vx`, `vy` (m/s) and `yaw_rate` (rad/s) for 10 s without load, its
/// state from `estimator`; it must complete.
fn trot(robot: &str, (vx, vy, yaw_rate): (f64, f64, f64), estimator: StateSource) -> RunResult {
    let robot = controller::models::Description::builtin(robot).unwrap();
    let spec = RunSpec {
        name: format!("{}_{vx}_{vy}_{yaw_rate}_{}", robot.name, estimator.name()),
        height: robot.standing_height,
        robot,
        vx,
        vy,
        yaw_rate,
        loads: Vec::new(),
        duration: 10.0,
        estimator,
        ..RunSpec::default()
    };
    let r = run(&spec, |_| {}).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.ending, Ending::Completed, "{}", r.spec.name);
    r
}

#[test]
#[cfg_attr(debug_assertions, ignore = "release only: cargo test --release -p trot --test turning")]
fn the_vehicle_follows_half_a_radian_a_second_at_0_3_m_s() {
    for estimator in [StateSource::Truth, StateSource::Estimator] {
        let r = trot("vehicle", (0.3, 0.0, 0.5), estimator);
        let e = errors(&r.trace, 3.0, 10.0).unwrap();
        let turned = r.trace.last().unwrap().yaw - r.trace[0].yaw;
        println!(
            "vehicle, 0.3 m/s, 0.5 rad/s ({}): mean |yaw-rate error| 3-10 s {:.4} rad/s; \
             mean |vx error| {:.3}, |vy error| {:.3} m/s; heading at 10 s {turned:.3} rad (wrapped)",
            estimator.name(),
            e.yaw_rate_mean_abs,
            e.vx_mean_abs,
            e.vy_mean_abs
        );
        assert!(e.yaw_rate_mean_abs <= 0.05, "{}: {} rad/s", r.spec.name, e.yaw_rate_mean_abs);
    }
}

#[test]
#[cfg_attr(debug_assertions, ignore = "release only: cargo test --release -p trot --test turning")]
fn at_zero_yaw_rate_the_vehicle_and_go1_hold_their_heading_for_10_s() {
    use StateSource::{Estimator, Truth};
    // Robot, speeds (m/s), state source, the bound on the heading's drift (rad).
    let runs = [
        ("vehicle", (0.3, 0.0), Truth, 0.05),
        ("vehicle", (0.3, 0.0), Estimator, 0.05),
        ("go1", (0.3, 0.0), Truth, 0.05),
        ("go1", (0.3, 0.0), Estimator, 0.05),
        ("go1", (0.8, -0.2), Truth, 0.05),
        // On its estimate Go1 trots roughly at this speed (mean |vx error| about 0.25 m/s):
        // its heading stays within 0.2 rad, where it wandered 1.2 rad away without the hold.
        ("go1", (0.8, -0.2), Estimator, 0.2),
    ];
    for (robot, (vx, vy), estimator, bound) in runs {
        let r = trot(robot, (vx, vy, 0.0), estimator);
        let drift = heading_drift(&r.trace).unwrap();
        let vx_error = errors(&r.trace, 1.0, 10.0).unwrap().vx_mean_abs;
        println!(
            "{robot} at ({vx}, {vy}) m/s, zero yaw rate ({}): heading within {drift:.4} rad of the start's over 10 s; mean |vx error| {vx_error:.3} m/s",
            estimator.name()
        );
        assert!(drift < bound, "{}: drifted {drift} rad", r.spec.name);
    }
}
