//! The replay `trot run` writes beside its trace: replay.html and replay-data.js, whose series
//! agree with trace.csv at the same times, whose poses place the torso where the trace has it,
//! whose events are the run's; a run that falls ends its replay fallen, its fall on the
//! timeline; `--no-replay` writes neither; and a 12 s run's replay is under 5 MB.

use std::path::{Path, PathBuf};
use std::process::Command;

use serde_json::Value;

fn out_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn trot_run(dir: &Path, args: &[&str]) {
    let status = Command::new(env!("CARGO_BIN_EXE_trot"))
        .args(["run", "--no-plots", "--out"])
        .arg(dir)
        .args(args)
        .status()
        .expect("trot runs");
    assert!(status.success(), "trot run {args:?}: {status}");
}

/// replay-data.js's recording, checked to end with its end marker.
fn recording(dir: &Path) -> Value {
    let text = std::fs::read_to_string(dir.join("replay-data.js")).expect("replay-data.js");
    let start = text.find("window.TROT_REPLAY = ").expect("the global") + 21;
    let end = text.rfind(";\nwindow.TROT_REPLAY_END = true;\n").expect("the end marker");
    serde_json::from_str(&text[start..end]).expect("the recording is JSON")
}

/// trace.csv's rows by column.
fn trace(dir: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(dir.join("trace.csv")).expect("trace.csv");
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    (header, rows)
}

#[test]
fn a_twelve_second_run_writes_a_replay_under_5_mb_that_agrees_with_its_trace() {
    let dir = out_dir("replay-12s");
    trot_run(&dir, &["--duration", "12", "--push", "300@9-9.2"]);
    let html = std::fs::metadata(dir.join("replay.html")).unwrap().len();
    let data = std::fs::metadata(dir.join("replay-data.js")).unwrap().len();
    println!(
        "12 s replay: replay.html {html} bytes, replay-data.js {data} bytes ({:.1} kB per \
         simulated second), {:.2} MB in all",
        data as f64 / 12.0 / 1e3,
        (html + data) as f64 / 1e6
    );
    assert!(html + data < 5_000_000, "{} bytes", html + data);
    let page = std::fs::read_to_string(dir.join("replay.html")).unwrap();
    assert!(page.contains("<script src=\"replay-data.js\""), "the page loads its data");
    assert_eq!(page.matches("</script>").count(), 4, "the bundle closes no element early");

    let r = recording(&dir);
    let (header, rows) = trace(&dir);
    let column = |name: &str| header.iter().position(|h| h == name).unwrap();
    let frames = r["frames"].as_u64().unwrap() as usize;
    assert_eq!(r["rate"], 100.0);
    // 100 Hz over 12 s, both ends included.
    assert_eq!(frames, 1201);
    let links = r["scene"]["links"].as_array().unwrap().len();
    let poses = r["poses"].as_array().unwrap();
    assert_eq!(poses.len(), frames * 7 * (links + 1));
    let series = &r["series"];
    let times = series["t"].as_array().unwrap();
    let unit = r["poseUnit"].as_f64().unwrap();
    let mut compared = 0;
    for (k, t) in times.iter().enumerate() {
        let t = t.as_f64().unwrap();
        assert!((t - k as f64 * 0.01).abs() < 1e-9, "frame {k} at {t} s");
        // trace.csv has a row every control period (1 ms).
        let row = &rows[(t * 1e3).round() as usize];
        assert!((row[column("t")] - t).abs() < 1e-9);
        for name in trot::replay::SERIES {
            // Rounded by the same rule: trace.csv's very numbers.
            let replay = series[name][k].as_f64().unwrap();
            let written = row[column(name)];
            assert_eq!(replay, written, "{name} at {t} s: replay {replay}, trace.csv {written}");
        }
        // The torso's recorded pose is where the trace has it (to 0.1 mm).
        let x = poses[k * 7 * (links + 1)].as_f64().unwrap() * unit;
        assert!((x - row[column("x")]).abs() < 1.5e-4, "torso x at {t} s: {x}");
        assert_eq!(series["fallen"][k], 0);
        compared += 1;
    }
    assert_eq!(compared, frames);
    // The load is in the recording while the trace has it on (it lands at 5 s).
    let load = |k: usize| poses[k * 7 * (links + 1) + 7 * links + 6].as_i64().unwrap() != 0;
    assert!(!load(400) && load(700), "no load at 4 s, one at 7 s");
    let events: Vec<(f64, &str)> = r["events"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| (e["t"].as_f64().unwrap(), e["kind"].as_str().unwrap()))
        .collect();
    assert_eq!(events, [(5.0, "load-landing"), (8.0, "load-lift-off"), (9.0, "push")]);
    // Each foot lands about once per trot period: dozens of footholds, not one per bounce.
    let footholds = r["footholds"].as_array().unwrap();
    println!("{} footholds", footholds.len());
    assert!((40..=120).contains(&footholds.len()), "{} footholds", footholds.len());
    for f in footholds {
        let z = f[4].as_f64().unwrap();
        assert!(z.abs() < 0.01, "a foothold on flat ground: {f}");
    }
}

#[test]
fn a_run_that_falls_ends_its_replay_fallen_with_the_fall_on_the_timeline() {
    let dir = out_dir("replay-fall");
    // A push of 3000 N for 0.2 s, about the robot's weight and a half: it tips over in a second.
    trot_run(&dir, &["--duration", "3", "--no-load", "--push", "3000@0.5-0.7"]);
    let r = recording(&dir);
    let (header, rows) = trace(&dir);
    let t_end = rows.last().unwrap()[header.iter().position(|h| h == "t").unwrap()];
    assert!(t_end < 2.9, "the run stopped at its fall, {t_end} s, before its 3 s");
    let events = r["events"].as_array().unwrap();
    let fall = events.iter().find(|e| e["kind"] == "fall").expect("a fall event");
    let label = fall["label"].as_str().unwrap();
    assert!(label.starts_with("fell: ") && label.len() > 10, "the fall's reason: {label}");
    assert!(
        (fall["t"].as_f64().unwrap() - t_end).abs() < 1e-9,
        "{fall} at the trace's end {t_end}"
    );
    let series = &r["series"];
    let frames = r["frames"].as_u64().unwrap() as usize;
    let (times, fallen) = (series["t"].as_array().unwrap(), series["fallen"].as_array().unwrap());
    assert_eq!(times.len(), frames);
    assert_eq!(times[frames - 1].as_f64().unwrap(), t_end, "the last frame is the last sample");
    assert_eq!(fallen[frames - 1], 1, "fallen at the end");
    assert_eq!(fallen[0], 0, "standing at first");
}

#[test]
fn no_replay_writes_neither_file() {
    let dir = out_dir("replay-none");
    trot_run(&dir, &["--duration", "0.2", "--no-replay"]);
    assert!(dir.join("trace.csv").exists());
    assert!(!dir.join("replay.html").exists() && !dir.join("replay-data.js").exists());
}
