//! The paper's claims (section 6; the `controller` crate's documentation gives its title) on
//! our plant: CD+SMC and the VMC baseline driving the paper's vehicle in a [`Rig`], with the
//! parameters `Params::for_robot` gives it, on sim's two paper scenarios. Each test prints the
//! figures it measured and asserts them against the claim.
//!
//! Closed-loop runs take well under a second each in release and far longer unoptimised, so
//! these tests are ignored in debug builds. Run them with
//!
//! ```text
//! cargo test --release -p closed-loop --test paper -- --nocapture
//! ```
//!
//! The protocol, the same for every run:
//! - The plant's sensor is perfect and reports foot contact flags (sim's defaults); the
//!   controller is given them. The terrain it is given is the [`Rig`]'s estimate from the
//!   footholds: the plane through the ground below its front and rear hips.
//! - The vehicle stands for 1 s, then trots; the commanded speeds rise linearly from zero to
//!   their value over the next second (the paper's section 6.1 ramps its speed too).
//! - Heights and speeds are the plant's true ones as [`Sample`] measures them: the torso
//!   frame's height above the ground along its normal, and the speeds in the terrain-heading
//!   frame, forward and to the left of the torso's heading.
//! - The vehicle has fallen by the one fall rule ([`closed_loop::fall`], which
//!   [`Rig::step`] applies); a fall, or the plant or the controller stopping with an error,
//!   fails the claim.

use std::sync::OnceLock;

use closed_loop::metrics::{bridge_bounces, max_over, mean_over, settle_times};
use closed_loop::models::Description;
use closed_loop::{Asked, Rig, Sample};
use controller::{Command, ControllerKind, Gait};
use sim::Scenario;

/// When the trot starts (s); the speeds reach their command one second later.
const TROT_START: f64 = 1.0;
/// How long the speeds take to rise to their command (s).
const RAMP: f64 = 1.0;
/// Speeds are averaged from here on (s): one second after the ramp ends.
const STEADY: f64 = 3.0;

/// The paper's vehicle.
fn vehicle() -> Description {
    Description::builtin("vehicle").expect("the built-in vehicle loads")
}

/// A finished run.
struct Run {
    label: &'static str,
    /// One sample a control period, after it.
    samples: Vec<Sample>,
    /// Why it stopped early (a fall among them), if it did.
    stopped: Option<String>,
    /// The desired height: the vehicle's standing height (m).
    height: f64,
    /// The whole vehicle's mass, legs included, without load (kg).
    mass: f64,
    /// Half the distance between its front and rear hips (m).
    hip_half_base: f64,
}

fn scenario(name: &str) -> Scenario {
    let path = format!("{}/../sim/scenarios/{name}.json", env!("CARGO_MANIFEST_DIR"));
    Scenario::from_json(&std::fs::read_to_string(&path).unwrap()).unwrap()
}

/// Runs `kind` on `scenario` for `duration` seconds, trotting at `forward` and `lateral` m/s.
fn run(
    label: &'static str,
    scenario: Scenario,
    kind: ControllerKind,
    duration: f64,
    forward: f64,
    lateral: f64,
) -> Run {
    let robot = vehicle();
    let height = robot.standing_height;
    let mut rig = Rig::new(&robot, scenario, kind, None, true).unwrap();
    let mut samples = Vec::with_capacity((duration / rig.plant().control_period()) as usize + 1);
    let mut stopped = None;
    while rig.plant().time() < duration - 1e-9 {
        let result = (|| {
            let state = rig.state()?;
            let ramp = ((state.time - TROT_START) / RAMP).clamp(0.0, 1.0);
            let command = Command {
                forward_speed: ramp * forward,
                lateral_speed: ramp * lateral,
                gait: if state.time >= TROT_START { Gait::Trot } else { Gait::Stand },
                ..Command::standing(height)
            };
            let out = rig.control(&state, &command)?;
            let stepped = rig.step(&out.torques);
            samples.push(rig.sample(&Asked::of(&command, &out)));
            stepped
        })();
        if let Err(stop) = result {
            stopped = Some(stop.to_string());
            break;
        }
    }
    let mass = rig.robot_mass();
    bridge_bounces(&mut samples, mass);
    Run { label, samples, stopped, height, mass, hip_half_base: rig.hip_half_base() }
}

impl Run {
    fn mean(&self, from: f64, to: f64, f: impl Fn(&Sample) -> f64) -> f64 {
        mean_over(&self.samples, from, to, f)
            .unwrap_or_else(|| panic!("{}: no samples in [{from}, {to})", self.label))
    }

    fn max(&self, from: f64, to: f64, f: impl Fn(&Sample) -> f64) -> f64 {
        max_over(&self.samples, from, to, f)
            .unwrap_or_else(|| panic!("{}: no samples in [{from}, {to})", self.label))
    }

    /// Largest |height - standing height| over the window (m).
    fn height_error(&self, from: f64, to: f64) -> f64 {
        self.max(from, to, |s| (s.z - self.height).abs())
    }

    /// Mean |height - standing height| over the window (m).
    fn mean_height_error(&self, from: f64, to: f64) -> f64 {
        self.mean(from, to, |s| (s.z - self.height).abs())
    }

    /// When the load first touched the torso (it bounces for a few tens of milliseconds
    /// after), and when it last touched it.
    fn load_changes(&self) -> (f64, f64) {
        let landed = self.samples.iter().find(|s| s.load_on).expect("the load never landed").t;
        let left = self.samples.iter().rev().find(|s| s.load_on).expect("the load never landed").t;
        assert!(left < self.samples.last().unwrap().t, "{}: the load never left", self.label);
        (landed, left)
    }

    /// Asserts that the run went to the end and the vehicle stayed up.
    fn assert_upright(&self) {
        assert!(
            self.stopped.is_none(),
            "{} stopped: {}",
            self.label,
            self.stopped.as_deref().unwrap_or("")
        );
    }
}

/// sim's paper_flat: 60 kg lands at about 5 s and is lifted off at 8 s; 0.8 m/s forward and
/// -0.2 m/s lateral.
const FLAT_FORWARD: f64 = 0.8;
const FLAT_LATERAL: f64 = -0.2;
const FLAT_END: f64 = 12.0;
const FLAT_LOAD: f64 = 60.0;

fn flat(kind: ControllerKind) -> &'static Run {
    static SMC: OnceLock<Run> = OnceLock::new();
    static VMC: OnceLock<Run> = OnceLock::new();
    let (cell, label) = match kind {
        ControllerKind::CentroidalSmc => (&SMC, "CD+SMC flat"),
        ControllerKind::Vmc => (&VMC, "VMC flat"),
    };
    cell.get_or_init(|| {
        run(label, scenario("paper_flat"), kind, FLAT_END, FLAT_FORWARD, FLAT_LATERAL)
    })
}

/// sim's paper_slope: flat ground, then a 10 degree slope from x = 2 m; 30 kg lands at about
/// 1.2 s, before the slope; 0.4 m/s forward.
const SLOPE_FORWARD: f64 = 0.4;
const SLOPE_END: f64 = 15.0;
const SLOPE_LOAD: f64 = 30.0;

fn slope(kind: ControllerKind) -> &'static Run {
    static SMC: OnceLock<Run> = OnceLock::new();
    static VMC: OnceLock<Run> = OnceLock::new();
    let (cell, label) = match kind {
        ControllerKind::CentroidalSmc => (&SMC, "CD+SMC slope"),
        ControllerKind::Vmc => (&VMC, "VMC slope"),
    };
    cell.get_or_init(|| run(label, scenario("paper_slope"), kind, SLOPE_END, SLOPE_FORWARD, 0.0))
}

/// From when the whole vehicle is on the slope: its rear hips 0.2 m past the foot of it.
fn on_the_slope(run: &Run) -> f64 {
    let sim::Terrain::FlatThenSlope { start, .. } = scenario("paper_slope").terrain else {
        panic!("paper_slope is not flat_then_slope")
    };
    let first = run.samples.iter().find(|s| s.x - run.hip_half_base > start + 0.2);
    first.unwrap_or_else(|| panic!("{} never got onto the slope", run.label)).t
}

/// The speed tolerance on flat ground (m/s), on each axis. Eq. 13 is proportional on the
/// speeds, so a steady error remains (see `TorsoGains::forward`); the paper reports speed
/// errors too and leaves reducing them to future work (section 7); and the trot sways the
/// torso sideways by about 0.05 m/s within each step. 0.05 m/s is 6 % of the forward
/// command and a quarter of the lateral one.
const SPEED_TOLERANCE: f64 = 0.05;

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "minutes unoptimised: cargo test --release -p closed-loop --test paper"
)]
fn cd_smc_stands_at_0_687_m_and_trots_at_the_commanded_speeds_on_flat_ground() {
    let r = flat(ControllerKind::CentroidalSmc);
    r.assert_upright();
    let standing = r.mean(0.5, TROT_START, |s| s.z);
    let (forward, lateral) =
        (r.mean(STEADY, FLAT_END, |s| s.vx), r.mean(STEADY, FLAT_END, |s| s.vy));
    let (landed, left) = r.load_changes();
    println!(
        "CD+SMC on paper_flat: standing height {standing:.4} m (mean over [0.5, 1) s; desired {} m)",
        r.height
    );
    println!(
        "  mean speeds over [{STEADY}, {FLAT_END}) s: forward {forward:.3} (command {FLAT_FORWARD}), lateral {lateral:.3} m/s (command {FLAT_LATERAL})"
    );
    let windows = [
        ("before the load", STEADY, landed),
        ("under the load", landed + 1.0, left),
        ("after it", left + 1.0, FLAT_END),
    ];
    for (name, from, to) in windows {
        println!(
            "  {name:>15} [{from:.2}, {to:.2}): forward {:.3}, lateral {:.3} m/s",
            r.mean(from, to, |s| s.vx),
            r.mean(from, to, |s| s.vy)
        );
    }
    assert!((standing - r.height).abs() < 0.002, "standing at {standing} m");
    assert!((forward - FLAT_FORWARD).abs() < SPEED_TOLERANCE, "forward {forward} m/s");
    assert!((lateral - FLAT_LATERAL).abs() < SPEED_TOLERANCE, "lateral {lateral} m/s");
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "minutes unoptimised: cargo test --release -p closed-loop --test paper"
)]
fn cd_smc_holds_its_height_and_identifies_the_mass_as_60_kg_lands_and_leaves() {
    let r = flat(ControllerKind::CentroidalSmc);
    r.assert_upright();
    let (landed, left) = r.load_changes();
    let loaded = r.mass + FLAT_LOAD;
    println!("CD+SMC on paper_flat: the load lands at {landed:.3} s and leaves at {left:.3} s");
    // The issue asks for 2 cm; the bound is 5 mm, so that a regression shows.
    let windows = [
        ("before the load", TROT_START, landed),
        ("under the load", landed + 1.0, left),
        ("after it", left + 1.0, FLAT_END),
    ];
    for (name, from, to) in windows {
        let (max, mean) = (r.height_error(from, to), r.mean_height_error(from, to));
        println!(
            "  height error {name:>15} [{from:.2}, {to:.2}): max {:.1} mm, mean {:.2} mm",
            1e3 * max,
            1e3 * mean
        );
        assert!(max < 0.005, "{name}: height off by {max} m");
    }
    println!(
        "  height error in the second after the landing: max {:.1} mm; after the removal: {:.1} mm",
        1e3 * r.height_error(landed, landed + 1.0),
        1e3 * r.height_error(left, left + 1.0)
    );
    // Settled: within 10 % of the true mass (the vehicle, plus the load while it rests on
    // the torso) for the rest of the window, from the start, the landing and the removal.
    let settle = settle_times(&r.samples, &[0.0, landed, left]);
    let changes = [
        ("unloaded, from the start", r.mass, 0.0, landed),
        ("loaded", loaded, landed, left),
        ("unloaded again", r.mass, left, FLAT_END),
    ];
    for ((name, truth, from, to), settle) in changes.into_iter().zip(settle) {
        let steady = r.mean((from + 1.5).min(to - 0.5), to, |s| s.mass_est);
        println!(
            "  mass estimate, {name}: true {truth:.1} kg, within 10 % {} after the change, then {steady:.1} kg ({:+.1} %)",
            settle.map_or("never".to_string(), |t| format!("{t:.3} s")),
            100.0 * (steady - truth) / truth
        );
        if from > 0.0 {
            let late =
                format!("{name}: the estimate took {settle:?} s to come within 10 % of {truth} kg");
            assert!(settle.is_some_and(|t| t <= 1.5), "{late}");
        }
        assert!(
            (steady - truth).abs() < 0.1 * truth,
            "{name}: estimate {steady} kg for {truth} kg"
        );
    }
    // The paper: the estimate reads above the torso plus the load, since the legs are neglected.
    let under_load = r.mean(landed + 1.5, left, |s| s.mass_est);
    assert!(under_load > 150.0 + FLAT_LOAD, "loaded estimate {under_load} kg");
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "minutes unoptimised: cargo test --release -p closed-loop --test paper"
)]
fn vmc_sags_under_the_load_where_cd_smc_does_not_and_neither_falls() {
    let (smc, vmc) = (flat(ControllerKind::CentroidalSmc), flat(ControllerKind::Vmc));
    smc.assert_upright();
    vmc.assert_upright();
    let (landed, left) = vmc.load_changes();
    let (from, to) = (landed + 1.0, left);
    let (e_smc, e_vmc) = (smc.mean_height_error(from, to), vmc.mean_height_error(from, to));
    println!("paper_flat, under the load [{from:.2}, {to:.2}) s:");
    println!(
        "  mean height: CD+SMC {:.4} m, VMC {:.4} m",
        smc.mean(from, to, |s| s.z),
        vmc.mean(from, to, |s| s.z)
    );
    println!(
        "  mean |height error|: CD+SMC {:.2} mm, VMC {:.1} mm ({:.0} x)",
        1e3 * e_smc,
        1e3 * e_vmc,
        e_vmc / e_smc
    );
    println!(
        "  VMC unloaded: mean height {:.4} m before the load, {:.4} m after it; highest after the removal {:.4} m",
        vmc.mean(STEADY, landed, |s| s.z),
        vmc.mean(left + 1.0, FLAT_END, |s| s.z),
        vmc.max(left, FLAT_END, |s| s.z)
    );
    assert!(e_vmc > 0.01 && e_vmc > 5.0 * e_smc, "VMC {e_vmc} m against CD+SMC {e_smc} m");
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "minutes unoptimised: cargo test --release -p closed-loop --test paper"
)]
fn cd_smc_tracks_the_speeds_on_flat_ground_better_than_vmc() {
    let (smc, vmc) = (flat(ControllerKind::CentroidalSmc), flat(ControllerKind::Vmc));
    smc.assert_upright();
    vmc.assert_upright();
    // The paper's measure (its figure 11): the mean of the absolute speed error.
    let error = |r: &Run, f: fn(&Sample) -> f64, command: f64| {
        r.mean(STEADY, FLAT_END, |s| (f(s) - command).abs())
    };
    let forward = [smc, vmc].map(|r| error(r, |s| s.vx, FLAT_FORWARD));
    let lateral = [smc, vmc].map(|r| error(r, |s| s.vy, FLAT_LATERAL));
    println!("paper_flat, mean |speed error| over [{STEADY}, {FLAT_END}) s:");
    println!("  forward: CD+SMC {:.3} m/s, VMC {:.3} m/s", forward[0], forward[1]);
    println!("  lateral: CD+SMC {:.3} m/s, VMC {:.3} m/s", lateral[0], lateral[1]);
    println!(
        "  mean speeds: CD+SMC ({:.3}, {:.3}), VMC ({:.3}, {:.3}) m/s",
        smc.mean(STEADY, FLAT_END, |s| s.vx),
        smc.mean(STEADY, FLAT_END, |s| s.vy),
        vmc.mean(STEADY, FLAT_END, |s| s.vx),
        vmc.mean(STEADY, FLAT_END, |s| s.vy)
    );
    assert!(forward[0] < forward[1], "forward: CD+SMC {} against VMC {}", forward[0], forward[1]);
    assert!(lateral[0] < lateral[1], "lateral: CD+SMC {} against VMC {}", lateral[0], lateral[1]);
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "minutes unoptimised: cargo test --release -p closed-loop --test paper"
)]
fn on_a_10_degree_slope_with_30_kg_cd_smc_keeps_its_speed_and_vmc_runs_about_a_third_slower() {
    let (smc, vmc) = (slope(ControllerKind::CentroidalSmc), slope(ControllerKind::Vmc));
    smc.assert_upright();
    vmc.assert_upright();
    let figures = [smc, vmc].map(|r| {
        let from = on_the_slope(r);
        let speed = r.mean(from, SLOPE_END, |s| s.vx);
        (from, speed, r.mean_height_error(from, SLOPE_END), r.mean(from, SLOPE_END, |s| s.mass_est))
    });
    let loaded = smc.mass + SLOPE_LOAD;
    println!(
        "paper_slope (10 degrees, 30 kg), command {SLOPE_FORWARD} m/s, on the slope until {SLOPE_END} s:"
    );
    for (r, (from, speed, height, mass)) in [smc, vmc].iter().zip(figures) {
        println!(
            "  {:>12} from {from:.2} s: speed {speed:.3} m/s ({:+.1} %), mean |height error| {:.1} mm, mass {mass:.1} kg",
            r.label,
            100.0 * (speed - SLOPE_FORWARD) / SLOPE_FORWARD,
            1e3 * height
        );
    }
    let [(_, speed_smc, height_smc, mass_smc), (_, speed_vmc, height_vmc, _)] = figures;
    assert!((speed_smc - SLOPE_FORWARD).abs() < 0.1 * SLOPE_FORWARD, "CD+SMC at {speed_smc} m/s");
    // The paper: VMC about 33.3 % slower than commanded on the slope.
    let shortfall = 1.0 - speed_vmc / SLOPE_FORWARD;
    assert!((0.2..0.45).contains(&shortfall), "VMC {:.1} % slower", 100.0 * shortfall);
    // ... its height deviates where CD+SMC's stays near the target, and the estimate follows
    // the vehicle's weight.
    assert!(
        height_vmc > 3.0 * height_smc && height_smc < 0.005,
        "height error CD+SMC {height_smc} m, VMC {height_vmc} m"
    );
    assert!((mass_smc - loaded).abs() < 0.1 * loaded, "estimate {mass_smc} kg for {loaded} kg");
}
