//! Whatever a URDF calls its legs, joints and links, the loop drives the robot the same: the
//! paper's vehicle with its legs renamed the ANYmal way (LF, LH, RF, RH) and with every name
//! replaced by a meaningless token, each described by [`Description::derive`] from the renamed
//! URDF text, trots with a 60 kg load landing on it, without falling, with its height held and
//! its mass identified.
//!
//! These are the tests that would have caught the old order defect: the model orders its
//! joints by name, so the LF, LH, RF, RH vehicle's model has its legs in the order FL, RL, FR,
//! RR, and the old code, which took joint arrays to be in FL, FR, RL, RR order, swapped the
//! front-right and rear-left legs' torques. Each test checks first that its model's order is
//! not the legs' order, so that it still exercises that case.
//!
//! The protocol: a 6 s run on flat ground with a perfect sensor and contact flags; the robot
//! stands for 1 s, then trots, its forward speed ramped to 0.5 m/s over 1 s ([`SpeedRamp`]);
//! 60 kg lands on the torso at 3 s ([`loads::events`]) and stays. Closed-loop runs: ignored in
//! debug builds, run with
//!
//! ```text
//! cargo test --release -p closed-loop --test names -- --nocapture
//! ```

use closed_loop::metrics::{bridge_bounces, max_over};
use closed_loop::models::{Description, UrdfSource, vehicle};
use closed_loop::{Asked, Rig, Sample, SpeedRamp, loads};
use controller::{Command, ControllerKind, Gait};
use sim::Scenario;

/// When the trot starts (s).
const TROT_START: f64 = 1.0;
/// The forward speed (m/s), reached 1 s after the trot starts.
const SPEED: f64 = 0.5;
const END: f64 = 6.0;
/// The load (kg) and when it lands (s).
const LOAD: (f64, f64) = (60.0, 3.0);
/// The mass estimate is within 10 % of the true mass from here on (s) ...
const MASS_FROM: f64 = 4.5;
/// ... and the height within 2 % of the standing height from here on (s).
const HEIGHT_FROM: f64 = 4.0;

/// `text` with every quoted string of `renames` replaced: the names where they are defined
/// and where they are referred to.
fn renamed(text: &str, renames: &[(String, String)]) -> String {
    let mut out = text.to_string();
    for (from, to) in renames {
        out = out.replace(&format!("\"{from}\""), &format!("\"{to}\""));
    }
    out
}

/// Every `name` attribute of the vehicle's URDF: the robot's, its links', joints', visuals'
/// and collisions'.
fn names(text: &str) -> Vec<String> {
    let mut names: Vec<String> = text
        .split(" name=\"")
        .skip(1)
        .map(|rest| rest.split('"').next().unwrap().to_string())
        .collect();
    names.sort();
    names.dedup();
    names
}

/// The description derived from `text`, named `name`, and its model; checked to order its
/// joints otherwise than its legs (FL, FR, RL, RR).
fn derived(name: &str, text: String) -> Description {
    let robot = Description::derive(name, UrdfSource::Text(text)).expect("the URDF derives");
    let model = robot.model().unwrap();
    let legs = robot.leg_joints(&model).unwrap();
    let firsts = legs.map(|l| l[0]);
    println!(
        "{name}: legs FL, FR, RL, RR are {:?}; first joints at model indices {firsts:?}",
        robot.legs.each_ref().map(|l| l.joints[0].as_str())
    );
    assert!(
        firsts.windows(2).any(|w| w[0] > w[1]),
        "{name}: the model orders its joints as the legs are ordered: {firsts:?}"
    );
    robot
}

/// What a run measured.
struct Figures {
    /// Why it stopped early, if it did.
    stopped: Option<String>,
    /// Largest |estimate - true mass| / true mass from [`MASS_FROM`].
    mass_error: f64,
    /// Largest |height - standing height| / standing height from [`HEIGHT_FROM`].
    height_error: f64,
    /// The robot's mass (kg) and its standing height (m).
    mass: f64,
    standing_height: f64,
    /// Mean forward speed over the last second (m/s).
    speed: f64,
}

fn trot_with_load(robot: &Description) -> Figures {
    let mass = robot.model().unwrap().total_mass();
    let load = loads::Load { mass: LOAD.0, t0: LOAD.1, t1: f64::INFINITY, offset: [0.0; 2] };
    let scenario = Scenario::default();
    let gravity = -scenario.gravity.0[2];
    let scenario = Scenario { events: loads::events(robot, &[load], END, gravity), ..scenario };
    let mut rig = Rig::new(robot, scenario, ControllerKind::CentroidalSmc, None, true).unwrap();
    let height = robot.standing_height;
    let mut ramp = SpeedRamp::new(SPEED / 1.0);
    let mut samples: Vec<Sample> = Vec::new();
    let mut stopped = None;
    while rig.plant().time() < END - 1e-9 {
        let dt = rig.plant().control_period();
        let result = (|| {
            let state = rig.state()?;
            let trot = state.time >= TROT_START;
            if trot {
                ramp.target = (SPEED, 0.0);
            }
            let (forward, lateral) = ramp.advance(dt);
            let command = Command {
                forward_speed: forward,
                lateral_speed: lateral,
                gait: if trot { Gait::Trot } else { Gait::Stand },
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
    bridge_bounces(&mut samples, rig.robot_mass());
    let end = samples.last().map_or(0.0, |s| s.t) + 1.0;
    let max = |from: f64, f: &dyn Fn(&Sample) -> f64| max_over(&samples, from, end, f);
    Figures {
        stopped,
        mass_error: max(MASS_FROM, &|s| (s.mass_est - s.mass_true).abs() / s.mass_true)
            .unwrap_or(f64::NAN),
        height_error: max(HEIGHT_FROM, &|s| (s.z - height).abs() / height).unwrap_or(f64::NAN),
        mass,
        standing_height: height,
        speed: closed_loop::metrics::mean_over(&samples, END - 1.0, end, |s| s.vx)
            .unwrap_or(f64::NAN),
    }
}

/// Runs `robot` and asserts the claims, printing the figures.
fn check(what: &str, robot: &Description) {
    let f = trot_with_load(robot);
    println!(
        "{what}: {} kg, standing height {:.4} m; {}; from {MASS_FROM} s the estimate within {:.1} % of the true mass, \
         from {HEIGHT_FROM} s the height within {:.2} % ({:.1} mm) of the standing height; mean speed over the last second {:.3} m/s",
        f.mass,
        f.standing_height,
        f.stopped.as_deref().unwrap_or("no fall"),
        100.0 * f.mass_error,
        100.0 * f.height_error,
        1e3 * f.height_error * f.standing_height,
        f.speed
    );
    assert!(f.stopped.is_none(), "{what} stopped: {}", f.stopped.unwrap());
    assert!(f.mass_error < 0.10, "{what}: the estimate off by {:.1} %", 100.0 * f.mass_error);
    assert!(f.height_error < 0.02, "{what}: the height off by {:.2} %", 100.0 * f.height_error);
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "closed loop: cargo test --release -p closed-loop --test names"
)]
fn the_vehicle_with_its_legs_named_lf_lh_rf_rh_trots_with_60_kg() {
    let prefixes = [("FL_", "LF_"), ("FR_", "RF_"), ("RL_", "LH_"), ("RR_", "RH_")];
    let renames: Vec<(String, String)> = names(vehicle::URDF)
        .into_iter()
        .filter_map(|n| {
            let (from, to) = prefixes.iter().find(|(p, _)| n.starts_with(p))?;
            Some((n.clone(), n.replacen(from, to, 1)))
        })
        .collect();
    let text = renamed(vehicle::URDF, &renames);
    assert!(!["\"FL_", "\"FR_", "\"RL_", "\"RR_"].iter().any(|p| text.contains(p)));
    let robot = derived("lf_lh", text);
    let knees = robot.legs.each_ref().map(|l| l.joints[2].as_str());
    assert_eq!(knees, ["LF_knee", "RF_knee", "LH_knee", "RH_knee"]);
    check("vehicle with legs LF, LH, RF, RH", &robot);
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "closed loop: cargo test --release -p closed-loop --test names"
)]
fn the_vehicle_with_meaningless_joint_and_link_names_trots_with_60_kg() {
    // Each name becomes a token from a small generator, unrelated to the leg or its order.
    let mut state = 0x9e37_79b9_u64;
    let mut token = || {
        state =
            state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        format!("n{:08x}", state >> 32)
    };
    let renames: Vec<(String, String)> =
        names(vehicle::URDF).into_iter().map(|n| (n, token())).collect();
    let text = renamed(vehicle::URDF, &renames);
    for word in ["FL", "FR", "RL", "RR", "torso", "hip", "knee", "foot", "thigh", "shank"] {
        assert!(!text.contains(&format!("\"{word}")), "{word} is left in the URDF");
    }
    let robot = derived("tokens", text);
    // The same legs as the vehicle's, found by where they are.
    let original = Description::builtin("vehicle").unwrap();
    let back = |name: &str| renames.iter().find(|(_, t)| t == name).unwrap().0.clone();
    for (o, s) in original.legs.iter().zip(&robot.legs) {
        assert_eq!(o.joints, s.joints.clone().map(|j| back(&j)));
    }
    check("vehicle with meaningless names", &robot);
}
