//! The loop a real robot could run: the controller given its own estimate, from the plant's
//! IMU (the default ADIS16448 noise) and joint encoders, instead of the plant's true state.
//! The figures of the state estimator's set-up:
//! - a 60 s trot at 0.5 m/s without load: horizontal velocity RMSE at most 0.05 m/s, height
//!   RMSE at most 1 cm, final position drift at most 1 % of the distance travelled;
//! - the paper's flat-ground run (60 kg at 5-8 s): no fall, the height within 2 cm of the
//!   desired from 1 s after each load change, the mass estimate within 10 % from 1.5 s after
//!   each change, and VMC sagging under the load at least twice as much as CD+SMC;
//! - the paper's slope run: CD+SMC within 10 % of the commanded speed on the slope;
//! - the flat-ground run with the IMU's noise doubled and a 2 ms sensor delay does not fall.
//!
//! Release only (a few seconds of wall time):
//! `cargo test --release -p trot --test estimator -- --nocapture`.

use closed_loop::metrics::worst_after_changes;
use controller::ControllerKind;
use trot::claims::{sag, slope_speed};
use trot::metrics::Summary;
use trot::paper::{flat_spec, on_estimate, slope_spec};
use trot::run::{Ending, RunResult, run};
use trot::spec::RunSpec;

fn with_estimator(spec: RunSpec) -> RunResult {
    run(&on_estimate(spec), |_| {}).unwrap_or_else(|e| panic!("{e}"))
}

fn completed(r: &RunResult) {
    assert_eq!(r.ending, Ending::Completed, "{}", r.spec.name);
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "release only: cargo test --release -p trot --test estimator"
)]
fn a_minute_of_trotting_on_the_estimate_stays_on_the_truth() {
    let r = with_estimator(RunSpec {
        name: "trot_60s".into(),
        vx: 0.5,
        vy: 0.0,
        loads: Vec::new(),
        duration: 60.0,
        ..RunSpec::default()
    });
    completed(&r);
    let s = Summary::of(&r);
    let (velocity, height) = (s.est_velocity_rmse_mps.unwrap(), s.est_height_rmse_m.unwrap());
    let (drift, distance) = (s.est_position_drift_m.unwrap(), s.distance_m.unwrap());
    println!(
        "60 s at 0.5 m/s: velocity RMSE {velocity:.4} m/s, height RMSE {:.2} mm, drift {drift:.3} m over {distance:.2} m ({:.2} %)",
        1e3 * height,
        100.0 * drift / distance
    );
    assert!(velocity <= 0.05, "velocity RMSE {velocity} m/s");
    assert!(height <= 0.01, "height RMSE {height} m");
    assert!(distance > 25.0, "it trotted {distance} m");
    assert!(drift <= 0.01 * distance, "drift {drift} m over {distance} m");
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "release only: cargo test --release -p trot --test estimator"
)]
fn the_paper_s_flat_ground_run_holds_on_the_estimate() {
    let cd = with_estimator(flat_spec(ControllerKind::CentroidalSmc));
    let vmc = with_estimator(flat_spec(ControllerKind::Vmc));
    completed(&cd);
    completed(&vmc);
    let height = worst_after_changes(&cd.trace, 1.0, |s| (s.z - s.z_des).abs()).unwrap();
    let mass =
        worst_after_changes(&cd.trace, 1.5, |s| (s.mass_est - s.mass_true).abs() / s.mass_true)
            .unwrap();
    // Under the load, past its landing's transient (as the paper's claim of figure 10a).
    let load = cd.spec.loads[0];
    let sag_of = |r: &RunResult| sag(&r.trace, load.t0 + 0.5, load.t1).unwrap();
    let (sag_cd, sag_vmc) = (sag_of(&cd), sag_of(&vmc));
    println!(
        "flat ground, CD+SMC: height error {:.1} mm, mass estimate {:.1} % off; sag under the load: CD+SMC {:.1} mm, VMC {:.1} mm",
        1e3 * height,
        100.0 * mass,
        1e3 * sag_cd,
        1e3 * sag_vmc
    );
    assert!(height <= 0.02, "height error {height} m");
    assert!(mass <= 0.10, "mass estimate {mass} off");
    assert!(sag_vmc >= 2.0 * sag_cd.abs(), "VMC sags {sag_vmc} m, CD+SMC {sag_cd} m");
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "release only: cargo test --release -p trot --test estimator"
)]
fn on_the_slope_cd_smc_keeps_its_speed_on_the_estimate() {
    let r = with_estimator(slope_spec(ControllerKind::CentroidalSmc));
    completed(&r);
    let (vx, commanded, from, to) = slope_speed(&r).expect("the robot reached the slope");
    println!("slope: {vx:.3} m/s on the slope ({from:.1}-{to:.1} s) for {commanded:.3} commanded");
    assert!((vx - commanded).abs() <= 0.1 * commanded, "{vx} m/s for {commanded}");
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "release only: cargo test --release -p trot --test estimator"
)]
fn twice_the_imu_noise_and_a_sensor_delay_do_not_make_it_fall() {
    let r = with_estimator(RunSpec {
        imu_noise: 2.0,
        delay_ticks: 2,
        ..flat_spec(ControllerKind::CentroidalSmc)
    });
    completed(&r);
    let height = worst_after_changes(&r.trace, 1.0, |s| (s.z - s.z_des).abs()).unwrap();
    println!("twice the IMU noise, 2 ms delay: height error {:.1} mm", 1e3 * height);
}
