//! `spatial-eval`: reads a protocol request (JSON) on stdin and writes the response on stdout.
//! URDF paths are taken relative to the working directory. On error: exit status 1 and one
//! line on stderr.

use std::io::{Read, Write};
use std::process::ExitCode;

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("spatial-eval: {}", message.replace('\n', " "));
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<(), String> {
    let mut input = String::new();
    std::io::stdin().read_to_string(&mut input).map_err(|e| format!("cannot read stdin: {e}"))?;
    let request: oracle_tests::Request =
        serde_json::from_str(&input).map_err(|e| format!("invalid request: {e}"))?;
    let response =
        oracle_tests::evaluate(&request, std::path::Path::new(".")).map_err(|e| e.to_string())?;
    let mut out = std::io::stdout().lock();
    serde_json::to_writer(&mut out, &response)
        .map_err(|e| format!("cannot write the response: {e}"))?;
    writeln!(out).map_err(|e| format!("cannot write the response: {e}"))
}
