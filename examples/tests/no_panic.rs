//! The reliability sweep over `trot`'s input (README, reliability): malformed arguments of
//! every kind end in a normal exit with a message (status 2 for bad input; 0, 1 or 3 where
//! the input was valid), never in a panic (status 101) or a signal. `cli_bad_input.rs` checks
//! the messages of the documented cases; this one only that nothing crashes.

use std::ffi::OsString;
use std::os::unix::ffi::OsStringExt;
use std::process::Command;

fn run(args: &[OsString], out: &std::path::Path) -> (Option<i32>, String) {
    let mut all: Vec<OsString> = args.to_vec();
    if args.first().is_some_and(|a| a == "run") {
        all.extend(["--out".into(), out.as_os_str().to_owned(), "--no-plots".into()]);
    }
    let output = Command::new(env!("CARGO_BIN_EXE_trot")).args(&all).output().expect("trot runs");
    (output.status.code(), String::from_utf8_lossy(&output.stderr).into_owned())
}

#[test]
fn malformed_arguments_never_crash_trot() {
    let out = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("trot-no-panic-{}", std::process::id()));
    let s = |x: &str| OsString::from(x);
    let mut cases: Vec<Vec<OsString>> = vec![
        vec![s("frobnicate")],
        vec![s("run"), s("--vx")],
        vec![s("run"), OsString::from_vec(b"--vx=\xff\xfe".to_vec())],
        vec![s("run"), OsString::from_vec(b"\xc3\x28".to_vec())],
        vec![s("paper"), s("--out")],
        vec![s("run"), s("--terrain"), s("")],
        vec![s("run"), s("--controller"), s("")],
    ];
    let long = "9".repeat(400);
    let numbers = [
        "nan",
        "NaN",
        "inf",
        "-inf",
        "1e309",
        "-1e309",
        "1e-320",
        "",
        " ",
        "0x10",
        "1,5",
        "--",
        "-0",
        long.as_str(),
    ];
    for flag in [
        "--vx",
        "--vy",
        "--height",
        "--lambda",
        "--eta",
        "--d",
        "--gamma1",
        "--duration",
        "--seed",
        "--noise",
        "--divergence-speed",
        "--trace-every",
    ] {
        for n in numbers {
            cases.push(vec![s("run"), s(flag), s(n), s("--duration"), s("0.01")]);
        }
    }
    for terrain in [
        "slope",
        "slope:",
        "slope:nan",
        "slope:90",
        "slope:-1e308",
        "slope:1:2",
        "hill",
        "SLOPE:5",
        "slope:5deg",
    ] {
        cases.push(vec![s("run"), s("--terrain"), s(terrain), s("--duration"), s("0.01")]);
    }
    for load in [
        "",
        "@",
        "60",
        "60@",
        "60@5",
        "60@-5",
        "60@5-",
        "60@8-5",
        "nan@1-2",
        "60@nan-2",
        "-1@1-2",
        "1e309@1-2",
        "60@1-2@3",
        "60@1-2,30@1.5-3",
    ] {
        cases.push(vec![s("run"), s("--load"), s(load), s("--duration"), s("0.01")]);
        cases.push(vec![s("run"), s("--push"), s(load), s("--duration"), s("0.01")]);
    }
    // Valid but extreme: a very light load, a huge push, a tiny run.
    cases.push(vec![s("run"), s("--load"), s("0.1@0.1-0.5"), s("--duration"), s("0.6")]);
    cases.push(vec![s("run"), s("--push"), s("100000@0.1-0.2"), s("--duration"), s("0.3")]);
    cases.push(vec![s("run"), s("--duration"), s("0.001")]);
    let mut statuses = std::collections::BTreeMap::new();
    for args in &cases {
        let (code, stderr) = run(args, &out);
        let shown: Vec<String> = args.iter().map(|a| a.to_string_lossy().into_owned()).collect();
        assert!(!stderr.contains("panicked"), "{shown:?} panicked: {stderr}");
        assert!(matches!(code, Some(0..=3)), "{shown:?}: status {code:?}, stderr: {stderr}");
        *statuses.entry(code.unwrap()).or_insert(0) += 1;
    }
    println!("{} malformed or extreme argument lists, by exit status: {statuses:?}", cases.len());
    let _ = std::fs::remove_dir_all(&out);
}
