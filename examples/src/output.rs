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

/// A column of trace.csv: its name, its decimals and its value in a sample.
pub type Column = (&'static str, usize, fn(&Sample) -> f64);

/// 1 for true, 0 for false: the flags' columns.
fn flag(b: bool) -> f64 {
    f64::from(u8::from(b))
}

/// trace.csv's columns, in order, with their decimals: the one rule for how a sample is
/// written, which the replay's series follow too.
pub const TRACE_COLUMNS: [Column; 37] = [
    ("t", 4, |s| s.t),
    ("x", 6, |s| s.x),
    ("y", 6, |s| s.y),
    ("z", 6, |s| s.z),
    ("z_des", 4, |s| s.z_des),
    ("roll", 6, |s| s.roll),
    ("pitch", 6, |s| s.pitch),
    ("yaw", 6, |s| s.yaw),
    ("vx", 5, |s| s.vx),
    ("vx_des", 4, |s| s.vx_des),
    ("vy", 5, |s| s.vy),
    ("vy_des", 4, |s| s.vy_des),
    ("yaw_rate", 5, |s| s.yaw_rate),
    ("yaw_rate_des", 4, |s| s.yaw_rate_des),
    ("mass_est", 3, |s| s.mass_est),
    ("mass_true", 3, |s| s.mass_true),
    ("load_on", 0, |s| flag(s.resting)),
    ("load_fx", 2, |s| s.load_f[0]),
    ("load_fy", 2, |s| s.load_f[1]),
    ("load_fz", 2, |s| s.load_f[2]),
    ("slope", 6, |s| s.slope),
    ("saturated", 0, |s| flag(s.saturated)),
    ("height_err", 6, |s| s.z - s.z_des),
    ("load_contact", 0, |s| flag(s.load_on)),
    ("x_est", 6, |s| s.est.x),
    ("y_est", 6, |s| s.est.y),
    ("z_est", 6, |s| s.est.z),
    ("vx_est", 5, |s| s.est.vx),
    ("vy_est", 5, |s| s.est.vy),
    ("vz_est", 5, |s| s.est.vz),
    ("roll_est", 6, |s| s.est.roll),
    ("pitch_est", 6, |s| s.est.pitch),
    ("yaw_est", 6, |s| s.est.yaw),
    ("com_offset_est_x", 5, |s| s.com_offset_est[0]),
    ("com_offset_est_y", 5, |s| s.com_offset_est[1]),
    ("com_offset_true_x", 5, |s| s.com_offset_true[0]),
    ("com_offset_true_y", 5, |s| s.com_offset_true[1]),
];

/// The column of trace.csv named `name`.
pub fn column(name: &str) -> Option<&'static Column> {
    TRACE_COLUMNS.iter().find(|c| c.0 == name)
}

/// `x` written with `decimals` decimals: how trace.csv writes its values.
#[derive(Clone, Copy, Debug)]
pub struct Fixed(pub f64, pub usize);

impl std::fmt::Display for Fixed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{:.*}", self.1, self.0)
    }
}

/// `x` rounded to `decimals` as trace.csv writes it ([`Fixed`]): the number its text reads
/// back as, so that other outputs carry exactly trace.csv's values.
pub fn rounded(x: f64, decimals: usize) -> f64 {
    // Rust reads back every text its formatting writes (NaN and infinities included).
    Fixed(x, decimals).to_string().parse().unwrap_or(x)
}

/// trace.csv's text: a header of [`TRACE_COLUMNS`]' names, then one row every `every` samples.
pub fn trace_csv(trace: &[Sample], every: usize) -> String {
    let mut out = String::with_capacity(trace.len() / every.max(1) * 200 + 200);
    let names: Vec<&str> = TRACE_COLUMNS.iter().map(|c| c.0).collect();
    out.push_str(&names.join(","));
    out.push('\n');
    for s in trace.iter().step_by(every.max(1)) {
        for (k, (_, decimals, value)) in TRACE_COLUMNS.iter().enumerate() {
            let comma = if k == 0 { "" } else { "," };
            let _ = write!(out, "{comma}{}", Fixed(value(s), *decimals));
        }
        out.push('\n');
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
