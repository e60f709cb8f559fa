//! Cross-check against MuJoCo: the same vehicle exported as MJCF (sim::mjcf), the same initial
//! state and the same PD, stepped by MuJoCo's Euler (semi-implicit, like the plant) at the
//! same step. The export has no joint limits, so the runs that swing the legs far turn the
//! plant's off. Ignored by default; scripts/test runs them with the venv's Python:
//!
//! ```text
//! SIM_MUJOCO_PYTHON=$PWD/oracle-tests/.venv/bin/python cargo test -p sim --test mujoco -- --ignored --nocapture
//! ```

mod common;

use std::io::Write;
use std::process::{Command, Stdio};

use serde_json::json;
use sim::{Plant, Scenario, mjcf};
use spatial::SE3;

/// A sampled trajectory in Pinocchio's layout.
struct Trajectory {
    q: Vec<Vec<f64>>,
}

/// Runs sim/mujoco/crosscheck.py on `request` and converts its states to Pinocchio's layout.
fn mujoco(model: &spatial::Model, request: serde_json::Value) -> Trajectory {
    let python = std::env::var("SIM_MUJOCO_PYTHON")
        .expect("set SIM_MUJOCO_PYTHON to a Python with the mujoco package (an absolute path: tests run in sim/; scripts/test passes oracle-tests/.venv/bin/python)");
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/mujoco/crosscheck.py");
    let mut child = Command::new(python)
        .arg(script)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("cannot start Python");
    child.stdin.take().unwrap().write_all(request.to_string().as_bytes()).unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "crosscheck.py failed");
    let reply: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = |key: &str| -> Vec<Vec<f64>> { serde_json::from_value(reply[key].clone()).unwrap() };
    Trajectory {
        q: rows("qpos")
            .iter()
            .map(|qpos| mjcf::q_from_qpos(model, qpos).expect("MuJoCo's qpos fits the model"))
            .collect(),
    }
}

/// The request that replays `plant`'s scenario in MuJoCo for `controls` control periods.
fn request(
    plant: &Plant,
    scenario: &Scenario,
    controls: usize,
    record_every: usize,
    pd: Option<(f64, f64)>,
) -> serde_json::Value {
    let model = plant.model();
    let xml = mjcf::to_mjcf(model, scenario, None).unwrap();
    let pd = pd.map(|(kp, kd)| json!({"kp": kp, "kd": kd, "target": common::vehicle_standing()}));
    json!({
        "mjcf": xml,
        "qpos": mjcf::qpos_from_q(model, plant.q()).expect("the plant's q fits its model"),
        "qvel": mjcf::qvel_from_v(model, plant.q(), plant.v()).expect("the plant's v fits its model"),
        "controls": controls,
        "steps_per_control": scenario.integration.substeps,
        "record_every": record_every,
        "pd": pd,
    })
}

/// Runs the plant with zero torques (or the standing PD), sampled like the request.
fn run_plant(
    plant: &mut Plant,
    controls: usize,
    record_every: usize,
    pd: Option<(f64, f64)>,
) -> Vec<Vec<f64>> {
    let mut samples = vec![plant.q().to_vec()];
    let n = plant.actuated_joints().len();
    for tick in 0..controls {
        let tau = match pd {
            Some((kp, kd)) => common::pd(plant, &common::vehicle_standing(), kp, kd),
            None => vec![0.0; n],
        };
        plant.step(&tau).unwrap();
        if (tick + 1) % record_every == 0 {
            samples.push(plant.q().to_vec());
        }
    }
    samples
}

/// Largest joint-angle difference over the samples (rad), joints from q index `start`.
fn joint_gap(a: &[Vec<f64>], b: &[Vec<f64>], start: usize) -> f64 {
    a.iter()
        .zip(b)
        .flat_map(|(x, y)| x[start..].iter().zip(&y[start..]).map(|(u, w)| (u - w).abs()))
        .fold(0.0, f64::max)
}

#[test]
#[ignore = "needs SIM_MUJOCO_PYTHON (scripts/test sets it)"]
fn a_hanging_leg_swings_as_in_mujoco() {
    // Torso welded to the world, legs released from a bent posture, no ground, no torque.
    let scenario = common::scenario(
        r#"{"model": {"fixed_base": true}, "terrain": {"type": "none"}, "joints": {"position_limits": false},
            "initial": {"joint_positions": [0.3, 0.8, -1.2, -0.2, -0.5, -0.4, 0.1, 1.2, -2.0, -0.4, 0.2, -0.9]}}"#,
    );
    let mut plant = Plant::new(&scenario).unwrap();
    let model = plant.model().clone();
    let (controls, every) = (1000, 10);
    let theirs = mujoco(&model, request(&plant, &scenario, controls, every, None));
    let ours = run_plant(&mut plant, controls, every, None);
    let gap = joint_gap(&ours, &theirs.q, 0);
    let swing = joint_gap(&ours, &vec![ours[0].clone(); ours.len()], 0);
    println!(
        "hanging legs, 1 s at dt = 0.5 ms: joints swing up to {swing:.3} rad; largest gap to MuJoCo {gap:.3e} rad"
    );
    // The same scheme on the same equations: the gap is round-off, amplified by the
    // chaotic triple pendulums, far below the O(dt) difference between schemes (1e-3 rad).
    assert!(swing > 1.0 && gap < 1e-6, "gap {gap}");
}

/// Base position gap (m), base orientation gap (rad) and joint gap (rad) of a free fall with
/// spin, plant against MuJoCo, at `substeps` per 1 ms control period.
fn free_fall_gaps(substeps: usize) -> (f64, f64, f64) {
    let scenario = common::scenario(&format!(
        r#"{{"terrain": {{"type": "none"}}, "integration": {{"substeps": {substeps}}}, "joints": {{"position_limits": false}},
            "initial": {{"base_velocity": [0.5, -0.3, 2.0, 3.0, -2.0, 4.0],
                        "joint_velocities": [1, -2, 3, -1, 2, -3, 0.5, 1, -1, 2, -0.5, 1]}}}}"#
    ));
    let mut plant = Plant::new(&scenario).unwrap();
    let model = plant.model().clone();
    let (controls, every) = (1000, 10);
    let theirs = mujoco(&model, request(&plant, &scenario, controls, every, None));
    let ours = run_plant(&mut plant, controls, every, None);
    let mut gaps = (0.0f64, 0.0f64, joint_gap(&ours, &theirs.q, 7));
    for (a, b) in ours.iter().zip(&theirs.q) {
        let p = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
        let quat = |x: &[f64]| SE3::unit_quaternion_xyzw(&x[3..7]);
        gaps = (gaps.0.max(p), gaps.1.max(quat(a).angle_to(&quat(b))), gaps.2);
    }
    gaps
}

#[test]
#[ignore = "needs SIM_MUJOCO_PYTHON (scripts/test sets it)"]
fn a_spinning_free_fall_matches_mujoco_to_first_order_in_the_step() {
    // The rotation and the joints follow the same equations with the same scheme in both:
    // they agree to round-off. The position does not: MuJoCo moves a free body's origin with
    // its world velocity, the plant on SE(3) along the screw of its body twist (Pinocchio's
    // integrate). Both are first order, so the position gap is O(dt): halving the step must
    // halve it.
    let coarse = free_fall_gaps(2);
    let fine = free_fall_gaps(4);
    println!(
        "spinning free fall, 1 s: dt = 0.5 ms: position {:.3e} m, orientation {:.3e} rad, joints {:.3e} rad",
        coarse.0, coarse.1, coarse.2
    );
    println!(
        "                         dt = 0.25 ms: position {:.3e} m, orientation {:.3e} rad, joints {:.3e} rad",
        fine.0, fine.1, fine.2
    );
    let ratio = fine.0 / coarse.0;
    println!("position gap ratio {ratio:.4} (first order: 0.5)");
    assert!(
        (0.45..0.55).contains(&ratio) && coarse.0 < 1e-2,
        "position gap {} -> {}",
        coarse.0,
        fine.0
    );
    assert!(coarse.1.max(fine.1) < 1e-9 && coarse.2.max(fine.2) < 1e-9, "{coarse:?} {fine:?}");
}

#[test]
#[ignore = "needs SIM_MUJOCO_PYTHON (scripts/test sets it)"]
fn standing_on_the_ground_settles_at_the_height_mujoco_finds() {
    // The same posture held by the same PD, dropped from 1 cm; MuJoCo's contact is its own
    // soft constraint (default solref/solimp), the plant's Hunt-Crossley.
    let scenario = common::scenario(r#"{"initial": {"base_height": 0.697}}"#);
    let mut plant = Plant::new(&scenario).unwrap();
    let model = plant.model().clone();
    let (controls, every) = (3000, 10);
    let gains = Some((common::KP, common::KD));
    let theirs = mujoco(&model, request(&plant, &scenario, controls, every, gains));
    let ours = run_plant(&mut plant, controls, every, gains);
    // Mean over the last half second (the PD leaves a slow sway).
    let tail = |q: &[Vec<f64>]| q[q.len() - 50..].iter().map(|x| x[2]).sum::<f64>() / 50.0;
    let (h_ours, h_theirs) = (tail(&ours), tail(&theirs.q));
    println!(
        "standing, settled base height: plant {h_ours:.5} m, MuJoCo {h_theirs:.5} m, difference {:.2} mm",
        (h_ours - h_theirs) * 1e3
    );
    assert!((h_ours - h_theirs).abs() < 5e-3);
}
