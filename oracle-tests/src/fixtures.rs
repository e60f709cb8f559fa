//! Files of Pinocchio's answers (`oracle.py` writes them): each holds a request and the
//! response Pinocchio gave to it. Checking a folder of them against an evaluator is the
//! oracle test, whether the folder holds the committed fixtures or a fresh live run.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::compare::{Report, compare};
use crate::{Request, Response};

/// One oracle file.
#[derive(Debug, Deserialize)]
pub struct OracleFile {
    /// The request.
    pub input: Request,
    /// Pinocchio's response.
    pub expected: Response,
}

/// Whether a file whose URDF is missing is skipped (with a line on stdout) or fails.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MissingUrdf {
    /// Skip it.
    Skip,
    /// Count it as a failure.
    Fail,
}

/// The workspace root, against which the URDF paths of oracle files are resolved.
pub fn repository_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("oracle-tests lies in the workspace")
        .to_path_buf()
}

/// Evaluates the request of every oracle file in `dir` with `evaluate`, compares with the
/// expected response, and prints the worst error of each kind of quantity.
pub fn check_dir(
    dir: &Path,
    missing: MissingUrdf,
    mut evaluate: impl FnMut(&Request) -> Result<Response, String>,
) -> Report {
    let root = repository_root();
    let mut report = Report::default();
    let listing =
        std::fs::read_dir(dir).unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display()));
    let mut files: Vec<PathBuf> = listing
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.sort();
    if files.is_empty() {
        report.failures.push(format!("no oracle files in {}", dir.display()));
    }
    for path in files {
        let name = path.file_stem().unwrap_or_default().to_string_lossy().to_string();
        let file: OracleFile = match std::fs::read_to_string(&path)
            .map_err(|e| e.to_string())
            .and_then(|t| serde_json::from_str(&t).map_err(|e| e.to_string()))
        {
            Ok(file) => file,
            Err(e) => {
                report.failures.push(format!("{}: {e}", path.display()));
                continue;
            }
        };
        if !root.join(&file.input.urdf).exists() && missing == MissingUrdf::Skip {
            println!(
                "skipped {name}: {} is not there (the test command's venv provides it)",
                file.input.urdf
            );
            continue;
        }
        match evaluate(&file.input) {
            Ok(actual) => report.merge(compare(&name, &file.expected, &actual)),
            Err(e) => report.failures.push(format!("{name}: {e}")),
        }
    }
    for line in &report.not_compared {
        println!("not compared: {line}");
    }
    println!("per kind of quantity, the worst ratio of max abs error to tolerance:");
    for (kind, w) in &report.worst {
        println!(
            "{kind:<46} error/tolerance {:.2e} (error {:.2e}, tolerance {:.2e}) at {}",
            w.ratio, w.error, w.tolerance, w.path
        );
    }
    println!(
        "{} quantities compared, {} failed, {} not compared",
        report.quantities,
        report.failures.len(),
        report.not_compared.len()
    );
    report
}
