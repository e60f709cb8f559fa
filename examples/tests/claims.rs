//! The claims computation on synthetic traces: each claim holds, fails or cannot be measured
//! as the numbers say.

use controller::ControllerKind;
use trot::claims::{self, Verdict};
use trot::paper::{flat_spec, slope_spec};
use trot::run::{Ending, RunResult, Sample};
use trot::spec::SLOPE_START;

/// A synthetic run of `spec`'s shape at 1 kHz, each sample made by `f` from a default one.
fn run(spec: trot::spec::RunSpec, f: impl Fn(&mut Sample)) -> RunResult {
    let n = (spec.duration * 1000.0).round() as usize;
    let trace = (0..=n)
        .map(|k| {
            let t = k as f64 * 1e-3;
            let (vx_des, vy_des) = spec.speed_at(t);
            let mut s = Sample {
                t,
                z: 0.687,
                z_des: 0.687,
                vx: vx_des,
                vx_des,
                vy: vy_des,
                vy_des,
                mass_est: 210.0,
                mass_true: 210.0,
                ..Sample::default()
            };
            for l in &spec.loads {
                if t >= l.t0 && t < l.t1 {
                    s.load_on = true;
                    s.resting = true;
                    s.load_mass = l.mass;
                    s.mass_true += l.mass;
                }
            }
            f(&mut s);
            s
        })
        .collect();
    let params = spec.params().unwrap();
    RunResult {
        spec,
        params,
        trace,
        ending: Ending::Completed,
        vehicle_mass: 210.0,
        torso_mass: 150.0,
        hip_half_base: 0.475,
        wall_s: 1.0,
        tick_us: vec![10.0],
        recording: None,
    }
}

/// The pair of a CD+SMC run and a VMC run, in that order.
fn pair<'a>(cd_smc: &'a RunResult, vmc: &'a RunResult) -> claims::Pair<'a> {
    claims::Pair::new(cd_smc, vmc).expect("a CD+SMC run, then a VMC run")
}

/// CD+SMC on flat ground as the paper describes it: height held, estimate on the true mass
/// plus 5 %, small speed errors, larger load forces.
fn flat_cd() -> RunResult {
    run(flat_spec(ControllerKind::CentroidalSmc), |s| {
        s.mass_est = s.mass_true * 1.05;
        s.vx -= 0.03;
        s.vy += 0.02 * (10.0 * s.t).sin();
        if s.load_on {
            s.load_f = [50.0, -40.0, 600.0];
        }
    })
}

/// VMC on flat ground as the paper describes it: sagging 30 mm under the load, larger speed
/// errors.
fn flat_vmc() -> RunResult {
    run(flat_spec(ControllerKind::Vmc), |s| {
        if s.load_on {
            s.z -= 0.03;
            s.load_f = [30.0, 20.0, 600.0];
        }
        s.vx -= 0.1;
        s.vy += 0.1;
    })
}

/// A slope run whose forward speed is `fraction` of the command, sagging by `sag` on the
/// slope, with a lateral drift of `drift`; x follows the speed.
fn slope(kind: ControllerKind, fraction: f64, sag: f64, drift: f64) -> RunResult {
    run(slope_spec(kind), |s| {
        s.vx = fraction * s.vx_des;
        s.vy += drift;
        s.x = s.vx * s.t;
        if s.x > SLOPE_START {
            s.z -= sag;
        }
        s.mass_est = s.mass_true;
    })
}

#[test]
fn the_paper_s_behaviour_makes_every_claim_hold() {
    let (cd, vmc) = (flat_cd(), flat_vmc());
    let (scd, svmc) = (
        slope(ControllerKind::CentroidalSmc, 0.98, 0.0, 0.01),
        slope(ControllerKind::Vmc, 0.67, 0.02, 0.05),
    );
    let all = claims::all(pair(&cd, &vmc), pair(&scd, &svmc));
    for c in &all {
        assert_eq!(c.verdict, Verdict::Holds, "{}", c.line());
    }
    // The measured numbers are in the line.
    let sag = &all[0];
    assert!(
        sag.measured.contains("VMC 30.0 mm") && sag.measured.contains("CD+SMC 0.0 mm"),
        "{}",
        sag.line()
    );
    let slow = &all[5];
    assert!(
        slow.measured.contains("33 % slower") && slow.measured.contains("2 % slower"),
        "{}",
        slow.line()
    );
    assert!(slow.line().contains("**holds**"));
}

#[test]
fn a_vmc_that_holds_its_height_breaks_the_sag_claim() {
    let vmc_holds = run(flat_spec(ControllerKind::Vmc), |s| s.z -= 0.002);
    assert_eq!(claims::height_under_load(pair(&flat_cd(), &vmc_holds)).verdict, Verdict::Partly);
    // A CD+SMC that sags too, beside a VMC that does not: it fails on both counts.
    let cd_sags = run(flat_spec(ControllerKind::CentroidalSmc), |s| {
        if s.load_on {
            s.z -= 0.02;
        }
    });
    assert_eq!(claims::height_under_load(pair(&cd_sags, &vmc_holds)).verdict, Verdict::DoesNotHold);
    assert_eq!(claims::height_under_load(pair(&cd_sags, &flat_vmc())).verdict, Verdict::Partly);
}

#[test]
fn an_estimate_below_the_torso_and_load_breaks_that_claim() {
    // Reading the torso's mass only (150 + 60 under the load, minus 10 kg): below torso + load.
    let cd = run(flat_spec(ControllerKind::CentroidalSmc), |s| s.mass_est = s.mass_true - 70.0);
    let c = claims::estimate_above_torso_and_load(&cd);
    assert_eq!(c.verdict, Verdict::DoesNotHold, "{}", c.line());
    // It does not follow the true weight either (26 % low under the load).
    assert_ne!(claims::estimate_follows(&cd).verdict, Verdict::Holds);
}

#[test]
fn an_estimate_that_never_moves_does_not_follow() {
    let cd = run(flat_spec(ControllerKind::CentroidalSmc), |s| s.mass_est = 210.0);
    let c = claims::estimate_follows(&cd);
    assert_eq!(c.verdict, Verdict::Partly, "{}", c.line());
    assert!(c.measured.contains("never after 5.0 s"), "{}", c.line());
}

#[test]
fn speed_errors_are_compared_forward_and_lateral_separately() {
    let cd = run(flat_spec(ControllerKind::CentroidalSmc), |s| {
        s.vx -= 0.05;
        s.vy += 0.2;
    });
    let c = claims::speed_errors(pair(&cd, &flat_vmc()));
    assert_eq!(c.verdict, Verdict::Partly, "{}", c.line());
    assert!(c.measured.contains("CD+SMC 0.050 m/s, VMC 0.100 m/s"), "{}", c.line());
}

#[test]
fn the_slope_claim_needs_vmc_about_a_third_slower_and_cd_smc_near_the_command() {
    let cd = slope(ControllerKind::CentroidalSmc, 0.98, 0.0, 0.01);
    assert_eq!(
        claims::slope_speeds(pair(&cd, &slope(ControllerKind::Vmc, 0.67, 0.0, 0.05))).verdict,
        Verdict::Holds
    );
    assert_eq!(
        claims::slope_speeds(pair(&cd, &slope(ControllerKind::Vmc, 0.95, 0.0, 0.05))).verdict,
        Verdict::Partly
    );
    assert_eq!(
        claims::slope_speeds(pair(
            &slope(ControllerKind::CentroidalSmc, 0.8, 0.0, 0.01),
            &slope(ControllerKind::Vmc, 0.95, 0.0, 0.05)
        ))
        .verdict,
        Verdict::DoesNotHold
    );
}

#[test]
fn a_run_that_fell_cannot_be_measured() {
    let mut vmc = flat_vmc();
    vmc.trace.truncate(6000);
    vmc.ending = Ending::Fell { time: 6.0, reason: "the torso touched the ground".into() };
    let c = claims::height_under_load(pair(&flat_cd(), &vmc));
    assert_eq!(c.verdict, Verdict::NotMeasurable);
    assert!(c.measured.contains("VMC fell at t = 6.00 s"), "{}", c.line());
    // A slope run that never reaches the slope cannot be measured either.
    let stuck = run(slope_spec(ControllerKind::Vmc), |s| s.x = 0.5);
    assert_eq!(
        claims::slope_speeds(pair(&slope(ControllerKind::CentroidalSmc, 1.0, 0.0, 0.01), &stuck))
            .verdict,
        Verdict::NotMeasurable
    );
}

#[test]
fn sweep_trends_are_judged_step_by_step() {
    let with = |err: f64| {
        run(flat_spec(ControllerKind::CentroidalSmc), move |s| s.z += err * (20.0 * s.t).sin())
    };
    let (a, b, c) = (with(0.004), with(0.002), with(0.001));
    let falling = claims::sweep_trend("6.1.1", "λ", true, &[(3.0, &a), (30.0, &b), (60.0, &c)]);
    assert_eq!(falling.verdict, Verdict::Holds, "{}", falling.line());
    let bumpy = claims::sweep_trend("6.1.1", "λ", true, &[(3.0, &a), (30.0, &c), (60.0, &b)]);
    assert_eq!(bumpy.verdict, Verdict::Partly, "{}", bumpy.line());
    let rising = claims::sweep_trend("6.1.3", "D", false, &[(3.0, &a), (30.0, &b)]);
    assert_eq!(rising.verdict, Verdict::DoesNotHold, "{}", rising.line());
}

#[test]
fn a_pair_refuses_the_runs_swapped() {
    let (cd, vmc) = (flat_cd(), flat_vmc());
    let e = claims::Pair::new(&vmc, &cd).unwrap_err();
    assert_eq!(
        (e.run.as_str(), e.expected, e.found),
        ("flat_vmc", ControllerKind::CentroidalSmc, ControllerKind::Vmc)
    );
    assert_eq!(e.to_string(), "run flat_vmc is a VMC run, given where a CD+SMC run belongs");
    // Two runs of one controller are refused too, naming the one out of place.
    let e = claims::Pair::new(&cd, &cd).unwrap_err();
    assert_eq!((e.run.as_str(), e.expected), ("flat_cd-smc", ControllerKind::Vmc));
    let p = claims::Pair::new(&cd, &vmc).unwrap();
    assert_eq!(p.cd_smc().spec.controller, ControllerKind::CentroidalSmc);
    assert_eq!(p.vmc().spec.controller, ControllerKind::Vmc);
}
