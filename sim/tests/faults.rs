//! The plant's fault injection and its limits under faults: the sensor model's delay and noise
//! act on the observation as documented (the controller-in-the-loop fault tests are in
//! closed-loop/tests/faults.rs), and loads from 1 g to 80 kg land on the vehicle without the
//! plant diverging.
//!
//! Closed-loop runs of several seconds: ignored in debug builds, run in release by
//! `scripts/test` (`cargo test --release -p sim --test faults`).

mod common;

use common::{KD, KP, pd, scenario};
use sim::Plant;

/// The observation is the true state `delay_ticks` ticks old, plus noise of the documented
/// standard deviation on the base twist and the joint encoders (and nothing elsewhere).
#[test]
fn the_sensor_delays_and_noises_the_observation_as_configured() {
    let (delay, noise) = (3usize, 0.05);
    let s = scenario(&format!(
        r#"{{"sensor": {{"delay_ticks": {delay}, "seed": 11, "noise": {{"base_linear_velocity": {noise}, "base_angular_velocity": {noise},
            "joint_position": {noise}, "joint_velocity": {noise}}}}}}}"#
    ));
    let mut plant = Plant::new(&s).unwrap();
    let standing = common::standing(&plant);
    let mut truth: Vec<(Vec<f64>, Vec<f64>)> = Vec::new();
    let (mut sum_sq, mut count) = ([0.0f64; 4], 0usize);
    for tick in 0..400 {
        truth.push((plant.q().to_vec(), plant.v().to_vec()));
        let obs = plant.observe().clone();
        if tick >= delay {
            let (q, v) = &truth[tick - delay];
            assert!(
                (obs.time - (tick - delay) as f64 * plant.control_period()).abs() < 1e-12,
                "tick {tick}: time {}",
                obs.time
            );
            // Base pose: no noise configured, so exact.
            assert_eq!(&obs.q[..7], &q[..7], "tick {tick}");
            let groups = [
                (&obs.v[..3], &v[..3]),
                (&obs.v[3..6], &v[3..6]),
                (&obs.q[7..], &q[7..]),
                (&obs.v[6..], &v[6..]),
            ];
            for (k, (seen, true_value)) in groups.into_iter().enumerate() {
                sum_sq[k] +=
                    seen.iter().zip(true_value).map(|(a, b)| (a - b) * (a - b)).sum::<f64>()
                        / seen.len() as f64;
            }
            count += 1;
        }
        let tau: Vec<f64> = pd(&plant, &standing, 0.2 * KP, 0.2 * KD);
        plant.step(&tau).unwrap();
    }
    let std: Vec<f64> = sum_sq.iter().map(|s| (s / count as f64).sqrt()).collect();
    println!(
        "noise std (asked {noise}): base linear velocity, angular velocity, joint positions, joint velocities: {std:.4?}"
    );
    for s in std {
        assert!((s - noise).abs() < 0.1 * noise, "{s}");
    }
}

/// How a dropped load ended: its largest angular rate on the way (rad/s), whether it touches
/// the torso at the end, and how far it moved relative to the torso over the last 0.5 s (m).
struct Landing {
    rate: f64,
    on_torso: bool,
    creep: f64,
}

/// Drops a load of `mass` kg from `height` m onto the standing vehicle (held by a joint PD)
/// and runs 3 s; the plant's verdict, with how the load ended.
fn drop_load(mass: f64, height: f64) -> sim::Result<Landing> {
    let s = scenario(&format!(
        r#"{{"events": [{{"type": "load_drop", "time": 0.2, "mass": {mass}, "size": [0.6, 0.3, 0.2], "drop_height": {height}}}]}}"#
    ));
    let mut plant = Plant::new(&s).unwrap();
    let standing = common::standing(&plant);
    let relative = |plant: &Plant| {
        plant
            .load()
            .map(|load| load.position - nalgebra::Vector3::from_column_slice(&plant.q()[..3]))
    };
    let (mut rate, mut before_end): (f64, _) = (0.0, None);
    for k in 0..3000 {
        let tau = pd(&plant, &standing, KP, KD);
        plant.step(&tau)?;
        if let Some(load) = plant.load() {
            rate = rate.max(load.v[3..6].iter().fold(0.0, |m, x| m.max(x.abs())));
        }
        if k == 2500 {
            before_end = relative(&plant);
        }
    }
    let on_torso = plant.load().is_some_and(|load| load.on_torso);
    let creep = match (before_end, relative(&plant)) {
        (Some(a), Some(b)) => (b - a).norm(),
        _ => f64::INFINITY,
    };
    Ok(Landing { rate, on_torso, creep })
}

/// Loads from 1 g to 80 kg land on the standing vehicle from 10 cm and from 50 cm, rock and
/// come to rest on the torso.
///
/// Regression (found by the soak): a load under about 2 kg made the plant diverge, its contact
/// too stiff for its mass at the 0.5 ms sub-step; a light box's contact gains are now lowered
/// to what the sub-step takes (`ContactLaw::for_body` in contact.rs).
#[test]
#[cfg_attr(debug_assertions, ignore = "several seconds of plant: run in release")]
fn loads_from_1_g_to_80_kg_land_and_settle() {
    for height in [0.1, 0.5] {
        for mass in [0.001, 0.01, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 3.0, 5.0, 10.0, 30.0, 60.0, 80.0] {
            let at = format!("{mass} kg from {height} m");
            let landing = drop_load(mass, height).unwrap_or_else(|e| panic!("{at}: {e}"));
            let Landing { rate, on_torso, creep } = landing;
            println!(
                "{at}: largest angular rate {rate:.2} rad/s; at the end on the torso {on_torso}, moved {creep:.1e} m on it in 0.5 s"
            );
            assert!(rate < 5.0, "{at}: the load rocks at {rate} rad/s");
            assert!(
                on_torso && creep < 1e-3,
                "{at}: on the torso {on_torso}, moved {creep} m on it in the last 0.5 s"
            );
        }
    }
}

/// Regression (found by the soak, fixed in payload.rs): a load that lands overhanging the
/// torso's side tips over the edge; points of its bottom face that dipped below the face's
/// plane beyond the edge, then swung back over it, were pressed out from centimetres deep at
/// once and threw the box off (60 kg at 200 rad/s and 95 m/s, then the plant diverged). Now a
/// point that first touches deeper than one sub-step can take it is taken to come in through a
/// side and ignored: the box tips and falls off, at the rates of a tumbling box.
#[test]
#[cfg_attr(debug_assertions, ignore = "several seconds of plant: run in release")]
fn a_load_tipping_over_the_torso_edge_is_not_launched() {
    // (sideways offset on the torso (m), sideways velocity (m/s)): the two drops that launched it.
    for (offset, vy) in [(0.16, 0.5), (0.22, 0.0)] {
        let s = scenario(&format!(
            r#"{{"events": [{{"type": "load_drop", "time": 0.2, "mass": 60, "size": [0.6, 0.3, 0.2], "drop_height": 0.05,
                "offset": [0, {offset}], "velocity": [0, {vy}, 0]}}]}}"#
        ));
        let mut plant = Plant::new(&s).unwrap();
        let standing = common::standing(&plant);
        let (mut rate, mut vertical): (f64, f64) = (0.0, 0.0);
        for _ in 0..2000 {
            let tau = pd(&plant, &standing, KP, KD);
            plant.step(&tau).unwrap_or_else(|e| panic!("offset {offset}, vy {vy}: {e}"));
            if let Some(load) = plant.load() {
                vertical = vertical.max(load.v[2].abs());
                rate = rate.max(load.v[3..6].iter().fold(0.0, |m, x| m.max(x.abs())));
            }
        }
        println!(
            "load dropped {offset} m off centre at {vy} m/s sideways: largest angular rate {rate:.1} rad/s, vertical speed {vertical:.2} m/s"
        );
        // Falling 0.9 m to the ground gives 4.2 m/s; a 0.6 m box tumbling off at that speed turns
        // at about 14 rad/s.
        assert!(
            rate < 25.0 && vertical < 5.0,
            "offset {offset}, vy {vy}: thrown at {rate} rad/s, {vertical} m/s"
        );
    }
}
