//! The live oracle: states drawn afresh by `oracle.py live --seed N --out DIR` (the test
//! command does it), evaluated through the `spatial-eval` binary and compared with Pinocchio.
//! Run with `ORACLE_LIVE_DIR=DIR cargo test -p oracle-tests --test live -- --ignored`.

use std::io::Write;
use std::process::{Command, Stdio};

use oracle_tests::fixtures::{MissingUrdf, check_dir, repository_root};
use oracle_tests::{Request, Response};

/// Runs `spatial-eval` from the repository root on one request.
fn spatial_eval(request: &Request) -> Result<Response, String> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_spatial-eval"))
        .current_dir(repository_root())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot start spatial-eval: {e}"))?;
    let body = serde_json::to_vec(request).map_err(|e| e.to_string())?;
    child.stdin.take().expect("stdin is piped").write_all(&body).map_err(|e| e.to_string())?;
    let out = child.wait_with_output().map_err(|e| e.to_string())?;
    if !out.status.success() {
        return Err(format!("spatial-eval failed: {}", String::from_utf8_lossy(&out.stderr)));
    }
    serde_json::from_slice(&out.stdout)
        .map_err(|e| format!("spatial-eval's answer does not parse: {e}"))
}

#[test]
#[ignore = "needs a live oracle run: set ORACLE_LIVE_DIR (the test command does)"]
fn live_states_match_pinocchio() {
    let dir = std::env::var_os("ORACLE_LIVE_DIR")
        .expect("ORACLE_LIVE_DIR must name the folder of `oracle.py live --out`");
    // A relative folder is taken from the repository root, where the test command runs.
    let report = check_dir(&repository_root().join(dir), MissingUrdf::Fail, spatial_eval);
    assert!(report.quantities > 0, "nothing was compared");
    assert!(
        report.passed(),
        "{} mismatches:\n{}",
        report.failures.len(),
        report.failures.join("\n")
    );
}
