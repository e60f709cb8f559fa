//! The gaits other than the trot, as `trot run --gait GAIT` runs them, on the plant's state (as
//! the robots test), and changes of gait at run time:
//! - the vehicle walks at 0.3 m/s while 60 kg lands on it at 3 s: no fall in 12 s, the height
//!   within 2 cm of the desired and the mass estimate within 10 % of the true mass from 1 s
//!   and 1.5 s after the landing;
//! - the vehicle paces and bounds at 0.5 m/s without load: no fall in 12 s, the height within
//!   2 cm and the roll and the pitch within 0.15 rad after the first second;
//! - every built-in robot stands, trots, walks, paces and bounds for 10 s at the speed of a
//!   Froude number of 0.015 (0.3 m/s on the vehicle) without falling, but ANYmal C's pace
//!   ([`CANNOT`]);
//! - the vehicle goes trot -> walk -> trot at 0.3 m/s, and trot -> bound -> trot and
//!   trot -> stand -> pace at 0.5 m/s, within one run each: no fall, the torso within
//!   0.15 rad of level, and no foot lifts during a change until every foot is down.
//!
//! Release only (about 15 s of wall time):
//! `cargo test --release -p trot --test gaits -- --nocapture`.

use closed_loop::metrics::{max_over, worst_after_changes};
use closed_loop::{Asked, Rig};
use controller::gait::GaitMode;
use controller::models::{BUILTIN, Description};
use controller::{Command, ControllerKind, Gait};
use trot::run::{Ending, RunResult, run};
use trot::spec::{self, GaitChange, Load, RunSpec};

/// The gaits a robot cannot keep, with what happens: pacing, ANYmal C tips about its stance
/// side past 45 degrees at 0.32 s, its joint torques at their limits for two thirds of its
/// first 0.4 s, and its mass estimate at its ceiling (2.5 times its 52 kg).
const CANNOT: [(&str, Gait); 1] = [("anymal_c", Gait::Pace)];

/// The Froude number `v^2 / (g l)` of the robots' runs: 0.3 m/s on the vehicle.
const FROUDE: f64 = 0.015;

/// `trot run --robot ROBOT --gait GAIT --vx VX --vy 0 --duration D` with `loads` and the
/// plant's state.
fn gait_run(robot: &str, gait: Gait, vx: f64, loads: Vec<Load>, duration: f64) -> RunResult {
    let robot = spec::robot(robot).unwrap_or_else(|e| panic!("{e}"));
    let spec = RunSpec {
        name: format!("{}_{gait}", robot.name),
        height: robot.standing_height,
        robot,
        gait,
        vx,
        vy: 0.0,
        loads,
        duration,
        ..RunSpec::default()
    };
    run(&spec, |_| {}).unwrap_or_else(|e| panic!("{e}"))
}

/// The speed of [`FROUDE`] for `robot`, whose leg length `l` follows from its trot period
/// `T = 2 sqrt(l / g)` (`controller::rules`).
fn froude_speed(robot: &str) -> f64 {
    let spec = RunSpec {
        robot: spec::robot(robot).unwrap_or_else(|e| panic!("{e}")),
        ..RunSpec::default()
    };
    let period = spec.params().unwrap_or_else(|e| panic!("{e}")).gait.period;
    let g = 9.81;
    let leg = g * period * period / 4.0;
    (FROUDE * g * leg).sqrt()
}

/// The largest of `f` from 1 s on.
fn worst(r: &RunResult, f: impl Fn(&closed_loop::Sample) -> f64) -> f64 {
    max_over(&r.trace, 1.0, f64::INFINITY, f).unwrap()
}

#[test]
#[cfg_attr(debug_assertions, ignore = "release only: cargo test --release -p trot --test gaits")]
fn the_vehicle_walks_at_0_3_m_s_while_60_kg_land_on_it() {
    let load = Load { mass: 60.0, t0: 3.0, t1: 20.0, offset: [0.0; 2] };
    let r = gait_run("vehicle", Gait::Walk, 0.3, vec![load], 12.0);
    assert_eq!(r.ending, Ending::Completed);
    assert!(r.trace.last().unwrap().resting, "the load is carried to the end");
    let height = worst_after_changes(&r.trace, 1.0, |s| (s.z - s.z_des).abs()).unwrap();
    let mass =
        worst_after_changes(&r.trace, 1.5, |s| (s.mass_est - s.mass_true).abs() / s.mass_true)
            .unwrap();
    let landing = max_over(&r.trace, load.t0, load.t0 + 1.0, |s| (s.z - s.z_des).abs()).unwrap();
    let late = |f: fn(&closed_loop::Sample) -> f64| {
        closed_loop::metrics::mean_over(&r.trace, load.t0 + 1.5, 12.0, f).unwrap()
    };
    println!(
        "walk, 60 kg at 3 s, 0.3 m/s: height error {:.1} mm from 1 s after each change ({:.1} mm in the landing's second), \
         mass estimate {:.1} % off from 1.5 s after, mean estimate {:.1} kg against {:.1} kg after the landing",
        1e3 * height,
        1e3 * landing,
        100.0 * mass,
        late(|s| s.mass_est),
        late(|s| s.mass_true),
    );
    assert!(height <= 0.02, "height error {height} m");
    assert!(mass <= 0.10, "mass estimate {:.1} % off", 100.0 * mass);
}

#[test]
#[cfg_attr(debug_assertions, ignore = "release only: cargo test --release -p trot --test gaits")]
fn the_vehicle_paces_and_bounds_at_0_5_m_s() {
    for gait in [Gait::Pace, Gait::Bound] {
        let r = gait_run("vehicle", gait, 0.5, Vec::new(), 12.0);
        assert_eq!(r.ending, Ending::Completed, "{gait}");
        let rms = |f: fn(&closed_loop::Sample) -> f64| {
            let e = closed_loop::metrics::mean_over(&r.trace, 1.0, 12.0, |s| f(s).powi(2));
            e.unwrap().sqrt()
        };
        let height = worst(&r, |s| (s.z - s.z_des).abs());
        let (roll, pitch) = (worst(&r, |s| s.roll.abs()), worst(&r, |s| s.pitch.abs()));
        let vx = closed_loop::metrics::mean_over(&r.trace, 1.0, 12.0, |s| s.vx).unwrap();
        println!(
            "{gait} at 0.5 m/s: height error RMS {:.1} mm, max {:.1} mm; roll RMS {:.3} rad, max {roll:.3}; \
             pitch RMS {:.3} rad, max {pitch:.3}; mean vx {vx:.3} m/s",
            1e3 * rms(|s| s.z - s.z_des),
            1e3 * height,
            rms(|s| s.roll),
            rms(|s| s.pitch),
        );
        assert!(height <= 0.02, "{gait}: height error {height} m");
        assert!(roll <= 0.15 && pitch <= 0.15, "{gait}: roll {roll}, pitch {pitch} rad");
    }
}

#[test]
#[cfg_attr(debug_assertions, ignore = "release only: cargo test --release -p trot --test gaits")]
fn every_built_in_robot_keeps_every_gait() {
    let mut failures = Vec::new();
    for name in BUILTIN {
        let vx = froude_speed(name);
        for gait in Gait::ALL {
            let r = gait_run(name, gait, vx, Vec::new(), 10.0);
            let cannot = CANNOT.contains(&(name, gait));
            let fell = r.ending != Ending::Completed;
            let t = r.trace.last().unwrap().t;
            let tilt = max_over(&r.trace, 0.0, f64::INFINITY, |s| s.roll.abs().max(s.pitch.abs()));
            let tilt = tilt.unwrap();
            let vy = closed_loop::metrics::mean_over(&r.trace, 1.0, 10.0, |s| s.vy.abs());
            println!(
                "{name:>9} {gait:>5} at {vx:.3} m/s: {} at {t:.2} s, worst tilt {tilt:.3} rad, mean |vy| {:.3} m/s{}",
                if fell { "fell" } else { "stood" },
                vy.unwrap_or(f64::NAN),
                if cannot { " (known not to hold)" } else { "" },
            );
            if fell != cannot {
                failures.push(format!("{name} {gait}: {:?}", r.ending));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// The vehicle at `vx` under the gaits of `plan` (`(from, gait)`, the first from 0) for
/// `duration` s: the torso's worst tilt, and per tick the gait, the mode and the stance feet.
fn switching(vx: f64, plan: &[(f64, Gait)], duration: f64) -> (f64, Vec<(Gait, GaitMode, usize)>) {
    let robot = Description::builtin("vehicle").unwrap();
    let scenario = RunSpec { loads: Vec::new(), ..RunSpec::default() }.scenario();
    let mut rig = Rig::new(&robot, scenario, ControllerKind::CentroidalSmc, None, false).unwrap();
    let (mut tilt, mut ticks) = (0.0f64, Vec::new());
    while rig.plant().time() < duration - 1e-9 {
        let t = rig.plant().time();
        let gait = plan.iter().rev().find(|(from, _)| *from <= t + 1e-9).unwrap().1;
        let command =
            Command { forward_speed: vx, gait, ..Command::standing(robot.standing_height) };
        let out = rig.tick(&command).unwrap_or_else(|stop| panic!("{plan:?}: {stop}"));
        let d = out.diagnostics;
        ticks.push((d.gait, d.mode, d.phases.iter().filter(|p| p.is_stance()).count()));
        let s = rig.sample(&Asked::of(&command, &out));
        tilt = tilt.max(s.roll.abs()).max(s.pitch.abs());
    }
    (tilt, ticks)
}

#[test]
#[cfg_attr(debug_assertions, ignore = "release only: cargo test --release -p trot --test gaits")]
fn the_gait_changes_at_run_time_without_a_fall() {
    // Changes in mid-swing (the trot's cycles start at 0 and last 0.5 s).
    for (vx, plan) in [
        (0.3, [(0.0, Gait::Trot), (3.1, Gait::Walk), (7.1, Gait::Trot)]),
        (0.5, [(0.0, Gait::Trot), (3.1, Gait::Bound), (7.1, Gait::Trot)]),
        (0.5, [(0.0, Gait::Trot), (3.1, Gait::Stand), (5.1, Gait::Pace)]),
    ] {
        let (tilt, ticks) = switching(vx, &plan, 10.0);
        // Each gait of the plan is followed in turn, with a stop between (swings finishing,
        // no new lift-off) that ends with all four feet down.
        let mut followed: Vec<Gait> =
            ticks.iter().filter(|t| t.1 == GaitMode::Stepping).map(|t| t.0).collect();
        followed.dedup();
        let stepping: Vec<Gait> = plan.iter().map(|p| p.1).filter(|g| *g != Gait::Stand).collect();
        assert_eq!(followed, stepping, "{plan:?}");
        // A stop lets the swings in progress land and lifts no foot: the feet down never
        // drop in number, and it lasts at most a swing (250 ms).
        let stops: Vec<&[(Gait, GaitMode, usize)]> =
            ticks.split(|t| t.1 != GaitMode::Stopping).filter(|s| !s.is_empty()).collect();
        for stop in &stops {
            assert!(stop.windows(2).all(|w| w[1].2 >= w[0].2), "{plan:?}: a foot lifted");
        }
        let longest = stops.iter().map(|s| s.len()).max().unwrap_or(0);
        println!(
            "{plan:?} at {vx} m/s: worst tilt {tilt:.3} rad, {} stops, the longest {longest} ms",
            stops.len()
        );
        // Standing has no swing to finish: a change from it starts the new gait at once.
        let from_stepping = plan.windows(2).filter(|w| w[0].1 != Gait::Stand).count();
        assert_eq!(stops.len(), from_stepping, "{plan:?}: a stop per change from a gait");
        assert!(longest <= 250, "{plan:?}: a stop of {longest} ms");
        assert!(tilt <= 0.15, "{plan:?}: tilt {tilt} rad");
    }
}

#[test]
fn a_gait_change_in_the_spec_takes_over_at_its_time() {
    let spec = RunSpec {
        gait: Gait::Trot,
        gait_changes: vec![
            GaitChange { gait: Gait::Walk, time: 3.0 },
            GaitChange { gait: Gait::Trot, time: 7.0 },
        ],
        ..RunSpec::default()
    };
    spec.validate().unwrap();
    let at: Vec<Gait> = [0.0, 2.999, 3.0, 6.0, 7.0, 11.0].map(|t| spec.gait_at(t)).to_vec();
    assert_eq!(at, [Gait::Trot, Gait::Trot, Gait::Walk, Gait::Walk, Gait::Trot, Gait::Trot]);
    let late = RunSpec { gait_changes: vec![GaitChange { gait: Gait::Walk, time: 12.0 }], ..spec };
    let e = late.validate().unwrap_err();
    assert!(e.culprit.contains("--gait-change walk@12"), "{e}");
}
