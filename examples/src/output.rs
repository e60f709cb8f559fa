//! Files: the output folder (checked before anything runs), trace.csv and summary.json.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use crate::metrics::{Summary, summary_json};
use crate::run::Sample;

/// An output that could not be written, naming the path.
#[derive(Debug)]
pub struct OutputError {
    /// The folder or file.
    pub path: PathBuf,
    /// What went wrong.
    pub message: String,
}

impl std::fmt::Display for OutputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "cannot write to '{}': {}", self.path.display(), self.message)
    }
}

impl std::error::Error for OutputError {}

fn error(path: &Path, e: impl std::fmt::Display) -> OutputError {
    OutputError { path: path.to_path_buf(), message: e.to_string() }
}

/// Creates `dir` (and its parents) and checks that a file can be written in it.
pub fn prepare_dir(dir: &Path) -> Result<(), OutputError> {
    if dir.exists() && !dir.is_dir() {
        return Err(error(dir, "it exists and is not a folder"));
    }
    std::fs::create_dir_all(dir).map_err(|e| error(dir, e))?;
    let probe = dir.join(".trot-write-check");
    std::fs::File::create(&probe)
        .and_then(|mut f| f.write_all(b"ok"))
        .map_err(|e| error(dir, e))?;
    std::fs::remove_file(&probe).map_err(|e| error(dir, e))?;
    Ok(())
}

/// Writes `text` to `path`.
pub fn write(path: &Path, text: &str) -> Result<(), OutputError> {
    std::fs::write(path, text).map_err(|e| error(path, e))
}

/// The columns of trace.csv, in order.
pub const COLUMNS: [&str; 37] = [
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
    "yaw_rate",
    "yaw_rate_des",
    "mass_est",
    "mass_true",
    "load_on",
    "load_fx",
    "load_fy",
    "load_fz",
    "slope",
    "saturated",
    "height_err",
    "load_contact",
    "x_est",
    "y_est",
    "z_est",
    "vx_est",
    "vy_est",
    "vz_est",
    "roll_est",
    "pitch_est",
    "yaw_est",
    "com_offset_est_x",
    "com_offset_est_y",
    "com_offset_true_x",
    "com_offset_true_y",
];

/// trace.csv's text: a header of [`COLUMNS`], then one row every `every` samples.
pub fn trace_csv(trace: &[Sample], every: usize) -> String {
    let mut out = String::with_capacity(trace.len() / every.max(1) * 200 + 200);
    out.push_str(&COLUMNS.join(","));
    out.push('\n');
    for s in trace.iter().step_by(every.max(1)) {
        let _ = writeln!(
            out,
            "{:.4},{:.6},{:.6},{:.6},{:.4},{:.6},{:.6},{:.6},{:.5},{:.4},{:.5},{:.4},{:.5},{:.4},{:.3},{:.3},{},{:.2},{:.2},{:.2},{:.6},{},{:.6},{},{:.6},{:.6},{:.6},{:.5},{:.5},{:.5},{:.6},{:.6},{:.6},{:.5},{:.5},{:.5},{:.5}",
            s.t,
            s.x,
            s.y,
            s.z,
            s.z_des,
            s.roll,
            s.pitch,
            s.yaw,
            s.vx,
            s.vx_des,
            s.vy,
            s.vy_des,
            s.yaw_rate,
            s.yaw_rate_des,
            s.mass_est,
            s.mass_true,
            u8::from(s.resting),
            s.load_f[0],
            s.load_f[1],
            s.load_f[2],
            s.slope,
            u8::from(s.saturated),
            s.z - s.z_des,
            u8::from(s.load_on),
            s.est.x,
            s.est.y,
            s.est.z,
            s.est.vx,
            s.est.vy,
            s.est.vz,
            s.est.roll,
            s.est.pitch,
            s.est.yaw,
            s.com_offset_est[0],
            s.com_offset_est[1],
            s.com_offset_true[0],
            s.com_offset_true[1],
        );
    }
    out
}

/// Writes trace.csv and summary.json into `dir`.
pub fn write_run(
    dir: &Path,
    trace: &[Sample],
    summary: &Summary,
    every: usize,
) -> Result<(), OutputError> {
    write(&dir.join("trace.csv"), &trace_csv(trace, every))?;
    write(&dir.join("summary.json"), &(summary_json(summary) + "\n"))
}
