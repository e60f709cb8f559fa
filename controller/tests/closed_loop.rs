//! The paper's claims (section 6; the crate documentation gives its title) on our plant: CD+SMC
//! and the VMC baseline in the loop with `sim`, with `Params::default()`, on sim's two paper
//! scenarios. Each test prints the figures it measured and asserts them against the claim.
//!
//! Closed-loop runs take well under a second each in release and far longer unoptimised, so
//! these tests are ignored in debug builds. Run them with
//!
//! ```text
//! cargo test --release -p controller --test closed_loop -- --nocapture
//! ```
//!
//! The protocol, the same for every run:
//! - The plant's sensor is perfect and reports foot contact flags (sim's defaults); the
//!   controller is given them. The terrain it is given is what a robot estimates from its
//!   footholds: the plane through the ground below its front and rear hips.
//! - The vehicle stands for 1 s, then trots; the commanded speeds rise linearly from zero to
//!   their value over the next second (the paper's section 6.1 ramps its speed too).
//! - Heights and speeds are the plant's true ones, in the controller's terrain-heading frame
//!   with the true terrain: the torso frame's height above the ground along its normal, and
//!   the speeds along the ground, forward and to the left of the torso's heading.
//! - The vehicle has fallen if its torso comes below 0.5 m or tilts by more than 0.5 rad, or
//!   if the plant or the controller stops with an error.

use std::sync::OnceLock;

use controller::stance::TorsoFrame;
use controller::{Command, Controller, ControllerKind, Params, RobotState, Terrain};
use sim::{Plant, Scenario};

/// The paper's desired height (m).
const HEIGHT: f64 = 0.687;
/// When the trot starts (s); the speeds reach their command one second later.
const TROT_START: f64 = 1.0;
/// Speeds are averaged from here on (s): one second after the ramp ends.
const STEADY: f64 = 3.0;
/// The whole vehicle of models/vehicle.urdf, legs included (kg).
const VEHICLE_MASS: f64 = 210.0;

/// One control tick of a run.
#[derive(Clone, Copy, Debug)]
struct Sample {
    time: f64,
    /// Torso frame's origin along x (m, world).
    x: f64,
    /// True height above the terrain along its normal (m).
    height: f64,
    /// True speeds along the ground in the heading frame (m/s).
    forward: f64,
    lateral: f64,
    /// The controller's mass estimate (kg; VMC's fixed mass).
    mass: f64,
    /// Whether the load touches the torso.
    load_on: bool,
}

/// A finished run.
struct Run {
    label: &'static str,
    samples: Vec<Sample>,
    /// Why it stopped early, if it did; and whether the torso came too low or tilted too far.
    stopped: Option<String>,
    fell: Option<String>,
}

/// The ground below the front and rear hips along the heading, as one plane: what the
/// controller is told (as `trot` and the demo tell it).
fn estimated_terrain(terrain: &sim::Terrain, x: f64, y: f64, yaw: f64) -> Terrain {
    let (height, slope) = terrain.plane_between(x, y, yaw, sim::VEHICLE_HIP_HALF_BASE);
    Terrain { height, slope }
}

/// The true ground plane directly below `x`: the face of the terrain under the torso.
fn true_terrain(terrain: &sim::Terrain, x: f64, y: f64) -> Terrain {
    Terrain { height: terrain.height_at(x, y), slope: terrain.slope_at(x) }
}

fn scenario(name: &str) -> Scenario {
    let path = format!("{}/../sim/scenarios/{name}.json", env!("CARGO_MANIFEST_DIR"));
    Scenario::from_json(&std::fs::read_to_string(&path).unwrap()).unwrap()
}

/// Runs `kind` on `scenario` for `duration` seconds, trotting at `forward` and `lateral` m/s.
fn run(
    label: &'static str,
    scenario: &Scenario,
    kind: ControllerKind,
    duration: f64,
    forward: f64,
    lateral: f64,
) -> Run {
    let mut plant = Plant::new(scenario).unwrap();
    let mut controller = Controller::new(plant.model().clone(), Params::default(), kind).unwrap();
    let mut samples = Vec::with_capacity((duration / plant.control_period()) as usize + 1);
    let (mut stopped, mut fell) = (None, None);
    while plant.time() < duration - 1e-9 {
        let seen = plant.observe();
        let mut state = RobotState::from_generalized(seen.time, &seen.q, &seen.v).unwrap();
        state.contacts = Some(std::array::from_fn(|leg| seen.foot_contacts[leg]));
        state.terrain = estimated_terrain(
            plant.terrain(),
            seen.q[0],
            seen.q[1],
            state.base_orientation.euler_angles().2,
        );
        let ramp = ((seen.time - TROT_START) / 1.0).clamp(0.0, 1.0);
        let command = Command {
            forward_speed: ramp * forward,
            lateral_speed: ramp * lateral,
            trot: seen.time >= TROT_START,
            ..Command::default()
        };
        let out = match controller.tick(&state, &command) {
            Ok(out) => *out,
            Err(e) => {
                stopped = Some(format!("controller at {:.3} s: {e}", seen.time));
                break;
            }
        };
        let rotation = state.base_orientation.to_rotation_matrix().into_inner();
        let truth = true_terrain(plant.terrain(), seen.q[0], seen.q[1]);
        let frame = TorsoFrame::new(
            &rotation,
            &state.base_position,
            &state.base_linear_velocity,
            &state.base_angular_velocity,
            &truth,
        );
        let tilt = rotation[(2, 2)].clamp(-1.0, 1.0).acos();
        if fell.is_none() && (frame.height < 0.5 || tilt > 0.5) {
            fell = Some(format!(
                "at {:.3} s: height {:.3} m, tilt {:.3} rad",
                seen.time, frame.height, tilt
            ));
        }
        samples.push(Sample {
            time: seen.time,
            x: seen.q[0],
            height: frame.height,
            forward: frame.velocity.x,
            lateral: frame.velocity.y,
            mass: out.diagnostics.mass_estimate,
            load_on: plant.report().load_on,
        });
        if let Err(e) = plant.step(&out.torques) {
            stopped = Some(format!("plant: {e}"));
            break;
        }
    }
    Run { label, samples, stopped, fell }
}

impl Run {
    fn window(&self, from: f64, to: f64) -> impl Iterator<Item = &Sample> {
        self.samples.iter().filter(move |s| s.time >= from && s.time < to)
    }

    fn mean(&self, from: f64, to: f64, f: impl Fn(&Sample) -> f64) -> f64 {
        let (sum, n) = self.window(from, to).fold((0.0, 0usize), |(sum, n), s| (sum + f(s), n + 1));
        assert!(n > 0, "{}: no samples in [{from}, {to})", self.label);
        sum / n as f64
    }

    fn max(&self, from: f64, to: f64, f: impl Fn(&Sample) -> f64) -> f64 {
        self.window(from, to).map(f).fold(f64::NEG_INFINITY, f64::max)
    }

    /// Largest |height - 0.687| over the window (m).
    fn height_error(&self, from: f64, to: f64) -> f64 {
        self.max(from, to, |s| (s.height - HEIGHT).abs())
    }

    /// Mean |height - 0.687| over the window (m).
    fn mean_height_error(&self, from: f64, to: f64) -> f64 {
        self.mean(from, to, |s| (s.height - HEIGHT).abs())
    }

    /// When the load first touched the torso (it bounces for a few tens of milliseconds
    /// after), and when it last touched it.
    fn load_changes(&self) -> (f64, f64) {
        let landed = self.samples.iter().find(|s| s.load_on).expect("the load never landed").time;
        let left =
            self.samples.iter().rev().find(|s| s.load_on).expect("the load never landed").time;
        assert!(left < self.samples.last().unwrap().time, "{}: the load never left", self.label);
        (landed, left)
    }

    /// How long after `from` the mass estimate came within `tolerance` (a fraction) of
    /// `target` for good, i.e. until `to`; `None` if it never did.
    fn settle_time(&self, target: f64, tolerance: f64, from: f64, to: f64) -> Option<f64> {
        let window: Vec<&Sample> = self.window(from, to).collect();
        let last_out = window.iter().rposition(|s| (s.mass - target).abs() > tolerance * target);
        match last_out {
            None => Some(0.0),
            Some(k) if k + 1 < window.len() => Some(window[k + 1].time - from),
            Some(_) => None,
        }
    }

    /// Asserts that the run went to the end and the vehicle stayed up.
    fn assert_upright(&self) {
        assert!(
            self.stopped.is_none(),
            "{} stopped: {}",
            self.label,
            self.stopped.as_deref().unwrap_or("")
        );
        assert!(self.fell.is_none(), "{} fell {}", self.label, self.fell.as_deref().unwrap_or(""));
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
        run(label, &scenario("paper_flat"), kind, FLAT_END, FLAT_FORWARD, FLAT_LATERAL)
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
    cell.get_or_init(|| run(label, &scenario("paper_slope"), kind, SLOPE_END, SLOPE_FORWARD, 0.0))
}

/// From when the whole vehicle is on the slope: its rear hips 0.2 m past the foot of it.
fn on_the_slope(run: &Run) -> f64 {
    let sim::Terrain::FlatThenSlope { start, .. } = scenario("paper_slope").terrain else {
        panic!("paper_slope is not flat_then_slope")
    };
    let first = run.samples.iter().find(|s| s.x - sim::VEHICLE_HIP_HALF_BASE > start + 0.2);
    first.unwrap_or_else(|| panic!("{} never got onto the slope", run.label)).time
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
    ignore = "minutes unoptimised: cargo test --release -p controller --test closed_loop"
)]
fn cd_smc_stands_at_0_687_m_and_trots_at_the_commanded_speeds_on_flat_ground() {
    let r = flat(ControllerKind::CentroidalSmc);
    r.assert_upright();
    let standing = r.mean(0.5, TROT_START, |s| s.height);
    let (forward, lateral) =
        (r.mean(STEADY, FLAT_END, |s| s.forward), r.mean(STEADY, FLAT_END, |s| s.lateral));
    let (landed, left) = r.load_changes();
    println!("CD+SMC on paper_flat: standing height {standing:.4} m (mean over [0.5, 1) s)");
    println!(
        "  mean speeds over [{STEADY}, {FLAT_END}) s: forward {forward:.3} (command {FLAT_FORWARD}), lateral {lateral:.3} m/s"
    );
    let windows = [
        ("before the load", STEADY, landed),
        ("under the load", landed + 1.0, left),
        ("after it", left + 1.0, FLAT_END),
    ];
    for (name, from, to) in windows {
        println!(
            "  {name:>15} [{from:.2}, {to:.2}): forward {:.3}, lateral {:.3} m/s",
            r.mean(from, to, |s| s.forward),
            r.mean(from, to, |s| s.lateral)
        );
    }
    assert!((standing - HEIGHT).abs() < 0.002, "standing at {standing} m");
    assert!((forward - FLAT_FORWARD).abs() < SPEED_TOLERANCE, "forward {forward} m/s");
    assert!((lateral - FLAT_LATERAL).abs() < SPEED_TOLERANCE, "lateral {lateral} m/s");
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "minutes unoptimised: cargo test --release -p controller --test closed_loop"
)]
fn cd_smc_holds_its_height_and_identifies_the_mass_as_60_kg_lands_and_leaves() {
    let r = flat(ControllerKind::CentroidalSmc);
    r.assert_upright();
    let (landed, left) = r.load_changes();
    let loaded = VEHICLE_MASS + FLAT_LOAD;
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
    let changes = [
        ("unloaded, from the start", VEHICLE_MASS, 0.0, landed),
        ("loaded", loaded, landed, left),
        ("unloaded again", VEHICLE_MASS, left, FLAT_END),
    ];
    for (name, truth, from, to) in changes {
        let settle = r.settle_time(truth, 0.1, from, to);
        let steady = r.mean((from + 1.5).min(to - 0.5), to, |s| s.mass);
        println!(
            "  mass estimate, {name}: true {truth} kg, within 10 % {} after the change, then {steady:.1} kg ({:+.1} %)",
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
    let under_load = r.mean(landed + 1.5, left, |s| s.mass);
    assert!(under_load > 150.0 + FLAT_LOAD, "loaded estimate {under_load} kg");
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "minutes unoptimised: cargo test --release -p controller --test closed_loop"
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
        smc.mean(from, to, |s| s.height),
        vmc.mean(from, to, |s| s.height)
    );
    println!(
        "  mean |height error|: CD+SMC {:.2} mm, VMC {:.1} mm ({:.0} x)",
        1e3 * e_smc,
        1e3 * e_vmc,
        e_vmc / e_smc
    );
    println!(
        "  VMC unloaded: mean height {:.4} m before the load, {:.4} m after it; highest after the removal {:.4} m",
        vmc.mean(STEADY, landed, |s| s.height),
        vmc.mean(left + 1.0, FLAT_END, |s| s.height),
        vmc.max(left, FLAT_END, |s| s.height)
    );
    assert!(e_vmc > 0.01 && e_vmc > 5.0 * e_smc, "VMC {e_vmc} m against CD+SMC {e_smc} m");
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "minutes unoptimised: cargo test --release -p controller --test closed_loop"
)]
fn cd_smc_tracks_the_speeds_on_flat_ground_better_than_vmc() {
    let (smc, vmc) = (flat(ControllerKind::CentroidalSmc), flat(ControllerKind::Vmc));
    smc.assert_upright();
    vmc.assert_upright();
    // The paper's measure (its figure 11): the mean of the absolute speed error.
    let error = |r: &Run, f: fn(&Sample) -> f64, command: f64| {
        r.mean(STEADY, FLAT_END, |s| (f(s) - command).abs())
    };
    let forward = [smc, vmc].map(|r| error(r, |s| s.forward, FLAT_FORWARD));
    let lateral = [smc, vmc].map(|r| error(r, |s| s.lateral, FLAT_LATERAL));
    println!("paper_flat, mean |speed error| over [{STEADY}, {FLAT_END}) s:");
    println!("  forward: CD+SMC {:.3} m/s, VMC {:.3} m/s", forward[0], forward[1]);
    println!("  lateral: CD+SMC {:.3} m/s, VMC {:.3} m/s", lateral[0], lateral[1]);
    println!(
        "  mean speeds: CD+SMC ({:.3}, {:.3}), VMC ({:.3}, {:.3}) m/s",
        smc.mean(STEADY, FLAT_END, |s| s.forward),
        smc.mean(STEADY, FLAT_END, |s| s.lateral),
        vmc.mean(STEADY, FLAT_END, |s| s.forward),
        vmc.mean(STEADY, FLAT_END, |s| s.lateral)
    );
    assert!(forward[0] < forward[1], "forward: CD+SMC {} against VMC {}", forward[0], forward[1]);
    assert!(lateral[0] < lateral[1], "lateral: CD+SMC {} against VMC {}", lateral[0], lateral[1]);
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "minutes unoptimised: cargo test --release -p controller --test closed_loop"
)]
fn on_a_10_degree_slope_with_30_kg_cd_smc_keeps_its_speed_and_vmc_runs_about_a_third_slower() {
    let (smc, vmc) = (slope(ControllerKind::CentroidalSmc), slope(ControllerKind::Vmc));
    smc.assert_upright();
    vmc.assert_upright();
    let figures = [smc, vmc].map(|r| {
        let from = on_the_slope(r);
        let speed = r.mean(from, SLOPE_END, |s| s.forward);
        (from, speed, r.mean_height_error(from, SLOPE_END), r.mean(from, SLOPE_END, |s| s.mass))
    });
    let loaded = VEHICLE_MASS + SLOPE_LOAD;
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
