//! A short `trot run` end to end: trace.csv with the required columns, summary.json with the
//! required keys and sane values, and the three plots.

use std::path::PathBuf;
use std::process::Command;

const REQUIRED_COLUMNS: [&str; 15] = [
    "t",
    "x",
    "y",
    "z",
    "z_des",
    "roll",
    "pitch",
    "yaw",
    "vx",
    "vx_des",
    "vy",
    "vy_des",
    "mass_est",
    "mass_true",
    "load_on",
];

const REQUIRED_KEYS: [&str; 12] = [
    "controller",
    "duration_s",
    "fell",
    "height_rms_err_m",
    "height_max_abs_err_m",
    "vx_mean_abs_err",
    "vy_mean_abs_err",
    "mass_true_final_kg",
    "mass_est_final_kg",
    "mass_est_settle_s",
    "realtime_factor",
    "controller_tick_us_median",
];

#[test]
fn a_two_second_run_writes_its_trace_summary_and_plots() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("trot-run-short-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    // A 30 kg load lands at 0.8 s and stays: one load change inside the run.
    let out = Command::new(env!("CARGO_BIN_EXE_trot"))
        .args(["run", "--duration", "2", "--load", "30@0.8-5", "--out", dir.to_str().unwrap()])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");

    let csv = std::fs::read_to_string(dir.join("trace.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    for c in REQUIRED_COLUMNS {
        assert!(header.contains(&c), "trace.csv lacks column {c}: {header:?}");
    }
    let rows: Vec<Vec<f64>> =
        lines.map(|l| l.split(',').map(|x| x.parse::<f64>().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 2001, "one row a millisecond from 0 to 2 s");
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (t, z, z_des, mass_true, load_on, vx_des) =
        (col("t"), col("z"), col("z_des"), col("mass_true"), col("load_on"), col("vx_des"));
    assert_eq!(rows[0][t], 0.0);
    assert!((rows[2000][t] - 2.0).abs() < 1e-9);
    for r in &rows {
        assert!(r.iter().all(|x| x.is_finite()), "{r:?}");
        assert!((r[z] - 0.687).abs() < 0.05, "height {} at t = {}", r[z], r[t]);
        assert_eq!((r[z_des], r[vx_des]), (0.687, 0.8));
        assert!(r[load_on] == 0.0 || r[load_on] == 1.0);
        let expected = if r[load_on] == 1.0 { 240.0 } else { 210.0 };
        assert!(
            (r[mass_true] - expected).abs() < 1e-6,
            "mass_true {} with load_on {} at t = {}",
            r[mass_true],
            r[load_on],
            r[t]
        );
        assert!(
            r[load_on] == 0.0 || r[t] >= 0.8 - 1e-9,
            "the load rests on the torso before it lands, at t = {}",
            r[t]
        );
    }
    assert!(
        rows.iter().filter(|r| r[t] > 1.0).all(|r| r[load_on] == 1.0),
        "the load stays on once it has landed"
    );

    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let keys: Vec<&String> = summary.as_object().unwrap().keys().collect();
    for k in REQUIRED_KEYS {
        assert!(summary.get(k).is_some(), "summary.json lacks {k}: {keys:?}");
    }
    let number = |k: &str| {
        summary[k].as_f64().unwrap_or_else(|| panic!("{k} is not a number: {}", summary[k]))
    };
    assert_eq!(summary["controller"], "cd-smc");
    assert_eq!(summary["fell"], false);
    assert!((number("duration_s") - 2.0).abs() < 1e-9);
    assert!(
        number("height_rms_err_m") < 0.02 && number("height_max_abs_err_m") < 0.05,
        "{summary}"
    );
    assert!(number("height_max_abs_err_m") >= number("height_rms_err_m"));
    assert!(number("vx_mean_abs_err") < 0.4 && number("vy_mean_abs_err") < 0.4, "{summary}");
    assert_eq!(number("mass_true_final_kg"), 240.0);
    assert!((number("mass_est_final_kg") - 240.0).abs() < 60.0, "{summary}");
    let settle = summary["mass_est_settle_s"].as_array().unwrap();
    assert_eq!(settle.len(), 1, "one load change: {summary}");
    assert!(settle[0].is_null() || settle[0].as_f64().unwrap() >= 0.0);
    assert!(number("realtime_factor") > 0.0 && number("controller_tick_us_median") > 0.0);

    for png in ["height.png", "mass.png", "speed.png"] {
        let bytes = std::fs::read(dir.join(png)).unwrap();
        assert!(
            bytes.starts_with(b"\x89PNG\r\n\x1a\n") && bytes.len() > 10_000,
            "{png}: {} bytes",
            bytes.len()
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_run_that_diverges_reports_the_time_and_keeps_what_it_has() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("trot-run-diverges-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    // A blow-up threshold of 0.3 m/s: the vehicle trotting towards 0.8 m/s crosses it early.
    let out = Command::new(env!("CARGO_BIN_EXE_trot"))
        .args([
            "run",
            "--duration",
            "2",
            "--divergence-speed",
            "0.3",
            "--no-plots",
            "--out",
            dir.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{stderr}");
    assert!(stderr.contains("diverged at t = ") && stderr.contains("kinetic energy"), "{stderr}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["ending"], "diverged", "{summary}");
    let reached = summary["duration_s"].as_f64().unwrap();
    assert!(reached > 0.0 && reached < 2.0, "{summary}");
    let rows = std::fs::read_to_string(dir.join("trace.csv")).unwrap().lines().count() - 1;
    assert_eq!(
        rows,
        (reached * 1000.0).round() as usize + 1,
        "the trace holds every period up to the divergence"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
