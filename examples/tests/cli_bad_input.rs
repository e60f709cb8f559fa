//! Bad input to `trot run` and `trot paper`: each case is refused before anything runs, with a
//! message that names the culprit, and nothing is written.

use std::path::PathBuf;
use std::process::{Command, Output};
use std::time::{Duration, Instant};

fn trot(args: &[&str]) -> (Output, Duration) {
    let start = Instant::now();
    let out =
        Command::new(env!("CARGO_BIN_EXE_trot")).args(args).output().expect("the trot binary runs");
    (out, start.elapsed())
}

/// A folder under the test's temporary directory that does not exist yet.
fn fresh_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("trot-bad-input-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// `trot run ARGS --out DIR` fails, names every one of `culprits` on stderr, and creates no
/// output.
fn refused(name: &str, args: &[&str], culprits: &[&str]) {
    let dir = fresh_dir(name);
    let mut all = vec!["run"];
    all.extend_from_slice(args);
    let out_arg = dir.to_str().unwrap().to_string();
    all.extend(["--out", &out_arg]);
    let (out, took) = trot(&all);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{name}: {args:?} was accepted; stderr: {stderr}");
    for c in culprits {
        assert!(stderr.contains(c), "{name}: the message does not name '{c}': {stderr}");
    }
    assert!(!dir.exists(), "{name}: the output folder was created, so something ran");
    assert!(took < Duration::from_secs(5), "{name}: took {took:?}, as if it ran");
}

#[test]
fn a_negative_mass_is_refused() {
    refused("negative-mass", &["--load", "-60@5-8"], &["--load -60@5-8", "mass"]);
}

#[test]
fn a_load_heavier_than_one_and_a_half_robots_is_refused() {
    // 1.5 times the vehicle's 210 kg.
    refused("heavy", &["--load", "400@5-8"], &["--load 400@5-8", "315"]);
}

#[test]
fn a_load_that_leaves_before_it_lands_is_refused() {
    refused("backwards", &["--load", "60@8-5"], &["--load 60@8-5", "T0 < T1"]);
}

#[test]
fn a_load_that_lands_after_the_run_is_refused() {
    refused("late", &["--load", "60@20-25"], &["--load 60@20-25", "end of the run"]);
}

#[test]
fn overlapping_loads_are_refused_naming_both() {
    refused(
        "overlap",
        &["--load", "60@5-8", "--load", "30@7-9"],
        &["--load 60@5-8", "--load 30@7-9", "overlap"],
    );
}

#[test]
fn a_malformed_load_is_refused() {
    refused("malformed", &["--load", "sixty"], &["--load", "KG@T0-T1"]);
}

#[test]
fn a_slope_of_90_degrees_is_refused() {
    refused("slope90", &["--terrain", "slope:90"], &["--terrain", "90", "30 degrees"]);
}

#[test]
fn an_unknown_terrain_is_refused() {
    refused("hill", &["--terrain", "hill"], &["--terrain", "hill", "slope:DEG"]);
}

#[test]
fn a_zero_duration_is_refused() {
    refused("zero-duration", &["--duration", "0"], &["--duration 0"]);
}

#[test]
fn a_negative_duration_is_refused() {
    refused("negative-duration", &["--duration", "-3"], &["--duration -3"]);
}

#[test]
fn speeds_and_heights_out_of_range_are_refused() {
    refused("vx", &["--vx", "5"], &["--vx 5", "m/s"]);
    refused("vy", &["--vy", "-3"], &["--vy -3", "m/s"]);
    // 0.65 to 1.05 times the vehicle's standing 0.687 m.
    refused("height", &["--height", "1.2"], &["--height 1.2", "0.447", "0.721"]);
}

#[test]
fn a_yaw_rate_not_finite_or_out_of_range_is_refused() {
    refused("yaw-rate-nan", &["--yaw-rate", "nan"], &["--yaw-rate NaN", "-2 and 2 rad/s"]);
    refused("yaw-rate-inf", &["--yaw-rate", "inf"], &["--yaw-rate inf", "-2 and 2 rad/s"]);
    refused("yaw-rate-fast", &["--yaw-rate", "-2.5"], &["--yaw-rate -2.5", "-2 and 2 rad/s"]);
}

#[test]
fn sliding_mode_parameters_out_of_range_are_refused() {
    refused("lambda", &["--lambda", "-1"], &["--lambda -1", "positive"]);
    refused("eta", &["--eta", "0"], &["--eta 0", "positive"]);
    refused("d", &["--d", "NaN"], &["--d NaN"]);
    refused("gamma1", &["--gamma1", "-5"], &["--gamma1 -5"]);
}

#[test]
fn a_push_out_of_range_is_refused() {
    // 1.5 times the vehicle's weight, 210 kg x 9.81 m/s^2.
    refused("push", &["--push", "5000@1-2"], &["--push 5000@1-2", "3090"]);
    refused("push-window", &["--push", "200@3-2"], &["--push 200@3-2", "T0 < T1"]);
}

/// A URDF file under the test's temporary directory holding `text`.
fn urdf_file(name: &str, text: &str) -> String {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("trot-bad-robot-{name}-{}.urdf", std::process::id()));
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

/// The vehicle's URDF with its rear right leg (the last in the file) cut off.
fn vehicle_with_three_legs() -> String {
    let text = controller::models::vehicle::URDF;
    let rear_right = text.find("<joint name=\"RR_hip_roll\"").unwrap();
    format!("{}</robot>\n", &text[..rear_right])
}

/// The vehicle's URDF with its front left knee made a fixed joint.
fn vehicle_with_a_fixed_knee() -> String {
    let text = controller::models::vehicle::URDF;
    let start = text.find("<joint name=\"FL_knee\"").unwrap();
    let end = start + text[start..].find("</joint>").unwrap();
    let knee = &text[start..end];
    text.replace(knee, &knee.replace("type=\"revolute\"", "type=\"fixed\""))
}

#[test]
fn a_urdf_that_is_not_a_quadruped_is_refused_naming_what_it_found() {
    let three = urdf_file("three-legs", &vehicle_with_three_legs());
    refused("three-legs", &["--robot", &three], &["--robot", "found 3 legs", "RL_hip_roll"]);
    let two = urdf_file("two-joints", &vehicle_with_a_fixed_knee());
    refused("two-joints", &["--robot", &two], &["--robot", "'FL_hip_roll'", "2 moving joints"]);
    for (name, path) in [("three-legs", &three), ("two-joints", &two)] {
        let (out, _) = trot(&["describe", path]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && stderr.contains(path.as_str()), "{name}: {stderr}");
        assert!(out.stdout.is_empty(), "{name}: describe printed a description");
    }
}

/// A description file under the test's temporary directory: the vehicle's, edited by `edit`.
fn description_file(name: &str, edit: impl Fn(String) -> String) -> String {
    let vehicle = controller::models::Description::builtin("vehicle").unwrap().to_json();
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("trot-bad-description-{name}-{}.json", std::process::id()));
    std::fs::write(&path, edit(vehicle)).unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn a_bad_description_file_is_refused_naming_the_key_or_joint() {
    let unknown =
        description_file("unknown-key", |t| t.replace("\"foot_radius\"", "\"foot_raduis\""));
    refused("unknown-key", &["--robot", &unknown], &["foot_raduis"]);
    let joint = description_file("no-joint", |t| t.replacen("\"FL_knee\"", "\"FL_kneee\"", 1));
    refused("no-joint", &["--robot", &joint], &["legs[FL].joints[2]", "FL_kneee"]);
    let posture = description_file("posture", |t| t.replacen("-0.7555451505893918", "-3.0", 1));
    refused("posture", &["--robot", &posture], &["legs[FL].standing[2]", "FL_knee"]);
    refused("no-such-robot", &["--robot", "spot"], &["--robot spot", "vehicle", "go1"]);
}

#[test]
fn an_unknown_controller_is_refused() {
    refused("controller", &["--controller", "pid"], &["--controller", "pid", "cd-smc", "vmc"]);
}

#[test]
fn an_output_folder_that_cannot_be_written_is_named() {
    // A folder below a regular file cannot be created, even by root.
    let file = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("trot-not-a-folder-{}", std::process::id()));
    std::fs::write(&file, "a file").unwrap();
    let out = file.join("out");
    for args in [vec!["run", "--duration", "1"], vec!["paper"]] {
        let mut args = args.clone();
        args.extend(["--out", out.to_str().unwrap()]);
        let (result, took) = trot(&args);
        let stderr = String::from_utf8_lossy(&result.stderr);
        assert!(!result.status.success(), "{args:?}: {stderr}");
        assert!(
            stderr.contains(out.to_str().unwrap()) && stderr.contains("cannot write"),
            "{args:?}: {stderr}"
        );
        assert!(took < Duration::from_secs(5), "{args:?} took {took:?}");
    }
    std::fs::remove_file(&file).unwrap();
}

#[test]
fn help_explains_every_flag() {
    let (out, _) = trot(&["run", "--help"]);
    let help = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success());
    for flag in [
        "--controller",
        "--terrain",
        "--vx",
        "--vy",
        "--height",
        "--load",
        "--push",
        "--lambda",
        "--eta",
        "--d",
        "--gamma1",
        "--duration",
        "--seed",
        "--out",
    ] {
        assert!(help.contains(flag), "--help does not mention {flag}:\n{help}");
    }
    assert!(
        help.contains("KG@T0-T1") && help.contains("slope:DEG") && help.contains("m/s"),
        "{help}"
    );
}

#[test]
fn a_step_down_an_unknown_ground_and_a_rough_field_of_nan_are_refused() {
    refused("step-down", &["--terrain", "steps:-0.1@2"], &["--terrain", "steps:-0.1@2", "0.5 m"]);
    refused("rough-nan", &["--terrain", "rough:nan"], &["--terrain", "rough:nan", "finite"]);
    refused("gravel", &["--terrain", "gravel"], &["--terrain", "steps:H@X", "rough:AMP"]);
    refused(
        "slope-and-steps",
        &["--terrain", "slope:5", "--terrain", "steps:0.1@2"],
        &["--terrain slope:5 --terrain steps:0.1@2", "only steps"],
    );
}

#[test]
fn the_terrain_from_the_footholds_without_the_estimator_is_refused() {
    refused(
        "footholds-truth",
        &["--terrain-estimate", "footholds", "--estimator", "truth"],
        &["--terrain-estimate footholds", "--estimator kf"],
    );
}

#[test]
fn a_load_off_the_top_face_is_refused() {
    refused("off-face", &["--load", "40@3-9:0.9,0"], &["--load 40@3-9:0.9,0", "0.55 m"]);
    refused("bad-offset", &["--load", "40@3-9:0.9"], &["--load", "DX,DY"]);
}

#[test]
fn an_unknown_gait_is_refused() {
    refused(
        "gallop",
        &["--gait", "gallop"],
        &["--gait", "gallop", "stand, trot, walk, pace, bound"],
    );
    refused(
        "gallop-change",
        &["--gait-change", "gallop@3"],
        &["--gait-change", "gallop", "stand, trot, walk, pace, bound"],
    );
}

#[test]
fn a_gait_change_after_the_run_is_refused() {
    refused(
        "late-gait",
        &["--gait-change", "walk@20"],
        &["--gait-change walk@20", "end of the run"],
    );
}
