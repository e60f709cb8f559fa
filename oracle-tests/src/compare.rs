//! Comparing a response with a reference one, quantity by quantity.
//!
//! A quantity is one matrix, vector or scalar of a response (`results[3].M`,
//! `results[0].frames.FL_foot.J_world`); it passes when its largest absolute error is at most
//! `RELATIVE_TOLERANCE * (1 + largest absolute value of the reference)`. Sizes and names must
//! match exactly.

use std::collections::BTreeMap;

use serde_json::Value;

use crate::Response;

/// The tolerance factor of every quantity.
pub const RELATIVE_TOLERANCE: f64 = 1e-9;

/// What a comparison found.
#[derive(Debug, Default)]
pub struct Report {
    /// Number of quantities compared.
    pub quantities: usize,
    /// For each kind of quantity (its path without state index or frame name), the worst
    /// ratio of error to tolerance, with the path where it occurred.
    pub worst: BTreeMap<String, (f64, String)>,
    /// Every quantity that failed, with its error and tolerance.
    pub failures: Vec<String>,
}

impl Report {
    /// Whether every quantity passed.
    pub fn passed(&self) -> bool {
        self.failures.is_empty()
    }

    /// Adds another report's findings to this one.
    pub fn merge(&mut self, other: Report) {
        self.quantities += other.quantities;
        self.failures.extend(other.failures);
        for (kind, (ratio, path)) in other.worst {
            self.note(kind, ratio, path);
        }
    }

    fn note(&mut self, kind: String, ratio: f64, path: String) {
        let entry = self.worst.entry(kind).or_insert((0.0, String::new()));
        if ratio > entry.0 || entry.1.is_empty() {
            *entry = (ratio, path);
        }
    }
}

/// Compares `actual` with `reference`; `label` prefixes every path in the report.
pub fn compare(label: &str, reference: &Response, actual: &Response) -> Report {
    let (r, a) = (
        serde_json::to_value(reference).expect("a response serialises"),
        serde_json::to_value(actual).expect("a response serialises"),
    );
    let mut report = Report::default();
    walk(label, "", &r, &a, &mut report);
    report
}

fn walk(label: &str, path: &str, reference: &Value, actual: &Value, report: &mut Report) {
    if let Some(numbers) = flatten(reference) {
        match flatten(actual) {
            Some(got) if same_shape(reference, actual) => {
                check(label, path, &numbers, &got, report)
            }
            _ => report.failures.push(format!("{label}{path}: shape differs from the reference")),
        }
        return;
    }
    match (reference, actual) {
        (Value::Object(r), Value::Object(a)) => {
            for (key, rv) in r {
                match a.get(key) {
                    Some(av) => walk(label, &format!("{path}.{key}"), rv, av, report),
                    None => report.failures.push(format!("{label}{path}.{key}: missing")),
                }
            }
        }
        (Value::Array(r), Value::Array(a)) if r.len() == a.len() => {
            for (k, (rv, av)) in r.iter().zip(a).enumerate() {
                walk(label, &format!("{path}[{k}]"), rv, av, report);
            }
        }
        _ if reference == actual => {}
        _ => report.failures.push(format!("{label}{path}: expected {reference}, got {actual}")),
    }
}

/// The numbers of a number, a list of numbers or a list of lists of numbers.
fn flatten(v: &Value) -> Option<Vec<f64>> {
    match v {
        Value::Number(n) => n.as_f64().map(|x| vec![x]),
        Value::Array(items) if !items.is_empty() => {
            let mut out = Vec::new();
            for item in items {
                match item {
                    Value::Number(n) => out.push(n.as_f64()?),
                    Value::Array(row) => {
                        out.extend(row.iter().map(Value::as_f64).collect::<Option<Vec<_>>>()?)
                    }
                    _ => return None,
                }
            }
            Some(out)
        }
        _ => None,
    }
}

fn same_shape(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::Array(x), Value::Array(y)) => {
            x.len() == y.len() && x.iter().zip(y).all(|(p, q)| same_shape(p, q))
        }
        (Value::Number(_), Value::Number(_)) => true,
        _ => false,
    }
}

fn check(label: &str, path: &str, reference: &[f64], actual: &[f64], report: &mut Report) {
    let scale = reference.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let tolerance = RELATIVE_TOLERANCE * (1.0 + scale);
    let error = reference.iter().zip(actual).fold(0.0f64, |m, (r, a)| m.max((r - a).abs()));
    report.quantities += 1;
    let kind = kind_of(path);
    // A NaN error compares false everywhere: count it as a failure explicitly.
    if error.is_nan() || error > tolerance {
        report
            .failures
            .push(format!("{label}{path}: max abs error {error:.3e} > tolerance {tolerance:.3e}"));
    }
    report.note(
        kind,
        if error.is_nan() { f64::INFINITY } else { error / tolerance },
        format!("{label}{path}"),
    );
}

/// `.results[3].frames.FL_foot.J_world` -> `frames.J_world`; `.results[0].M` -> `M`.
fn kind_of(path: &str) -> String {
    let parts: Vec<&str> =
        path.split('.').filter(|p| !p.is_empty() && !p.starts_with("results")).collect();
    match parts.as_slice() {
        ["frames", _, quantity] => format!("frames.{quantity}"),
        _ => parts.join("."),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Response, StateResult};

    fn response(m00: f64, name: &str) -> Response {
        Response {
            nq: 1,
            nv: 1,
            total_mass: 2.0,
            joint_names: vec![name.to_string()],
            results: vec![StateResult {
                mass_matrix: vec![vec![m00]],
                nle: vec![1.0],
                gravity: vec![1.0],
                rnea: vec![1.0],
                aba: vec![1.0],
                com: vec![0.0, 0.0, 1.0],
                vcom: vec![0.0; 3],
                jcom: vec![vec![0.0]; 3],
                ag: vec![vec![0.0]; 6],
                hg: vec![0.0; 6],
                dag_v: vec![0.0; 6],
                dag: vec![vec![0.0]; 6],
                kinetic_energy: 0.0,
                potential_energy: 1.0,
                mass_inverse: vec![vec![1.0 / m00]],
                integrate: vec![0.0],
                difference: vec![0.0],
                frames: Default::default(),
            }],
        }
    }

    #[test]
    fn an_error_within_the_tolerance_passes_and_one_beyond_it_fails() {
        // Tolerance for M = [[1000]] is 1e-9 * 1001.
        let reference = response(1000.0, "j");
        let close = compare("r", &reference, &response(1000.0 + 1e-6, "j"));
        assert!(close.passed() && close.quantities > 10);
        let far = compare("r", &reference, &response(1000.0 + 2e-6, "j"));
        assert_eq!(far.failures.len(), 1, "{:?}", far.failures);
        assert!(far.failures[0].starts_with("r.results[0].M"));
    }

    #[test]
    fn names_nans_and_shapes_must_match() {
        let reference = response(1.0, "j");
        assert!(!compare("r", &reference, &response(1.0, "k")).passed());
        assert!(!compare("r", &reference, &response(f64::NAN, "j")).passed());
        let mut wide = response(1.0, "j");
        wide.results[0].mass_matrix = vec![vec![1.0, 0.0]];
        assert!(!compare("r", &reference, &wide).passed());
    }
}
