//! Comparing a response with a reference one, quantity by quantity.
//!
//! A quantity is one matrix, vector or scalar of a response (`results[3].M`,
//! `results[0].frames.FL_foot.J_world`); it passes when its largest absolute error is at most
//! `RELATIVE_TOLERANCE * (1 + largest absolute value of the reference)`. Sizes and names must
//! match exactly.
//!
//! The quantities that solve with the mass matrix, `aba`, `Minv` and ABA's derivatives
//! `aba_dq`, `aba_dv` and `aba_dtau` (`-M^-1 d tau / dq`, `-M^-1 d tau / dv` and `M^-1`), may
//! also differ by what perturbation theory allows any backward-stable solve:
//! `cond(M) * f64::EPSILON` times their size, with `cond(M)` the reference M's condition number.
//! For the robots of the fixtures this is far below the first term; it matters where M is
//! nearly singular (iCub's reaches 1e12), where Pinocchio's own answer is farther than the
//! first term from the exact solution (for iCub's `aba_dq` and `aba_dtau`, 7 times the first
//! term, against 0.1 times for ours, both measured against Pinocchio's M inverted in 40 digits).
//!
//! A quantity the reference leaves out (Pinocchio returned NaN: its `errors` say so) is not
//! compared, and is listed in [`Report::not_compared`] with both sides' word on it; a quantity
//! the reference has and the answer leaves out fails, with the answer's reason.

use std::collections::BTreeMap;

use serde_json::Value;

use crate::Response;

/// The tolerance factor of every quantity.
pub const RELATIVE_TOLERANCE: f64 = 1e-9;

/// The quantity of a kind with the worst ratio of error to tolerance.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Worst {
    /// Its error divided by its tolerance (infinite for a NaN error).
    pub ratio: f64,
    /// Its largest absolute error.
    pub error: f64,
    /// Its tolerance.
    pub tolerance: f64,
    /// Its path, as `label.results[k].name`.
    pub path: String,
}

/// What a comparison found.
#[derive(Debug, Default)]
pub struct Report {
    /// Number of quantities compared.
    pub quantities: usize,
    /// For each kind of quantity (its path without state index or frame name), the one of
    /// worst ratio of error to tolerance.
    pub worst: BTreeMap<String, Worst>,
    /// Every quantity that failed, with its error and tolerance.
    pub failures: Vec<String>,
    /// Every quantity the reference could not give, with the reference's reason and what the
    /// answer gave instead.
    pub not_compared: Vec<String>,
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
        self.not_compared.extend(other.not_compared);
        for (kind, worst) in other.worst {
            self.note(kind, worst);
        }
    }

    fn note(&mut self, kind: String, worst: Worst) {
        let entry = self.worst.entry(kind).or_default();
        if worst.ratio > entry.ratio || entry.path.is_empty() {
            *entry = worst;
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
    let conditioning: Vec<f64> =
        reference.results.iter().map(|s| s.mass_matrix.as_deref().map_or(1.0, condition)).collect();
    walk(&Context { label, conditioning }, "", &r, &a, &mut report);
    for (k, (expected, got)) in reference.results.iter().zip(&actual.results).enumerate() {
        for (quantity, reason) in &expected.errors {
            let ours = got.errors.get(quantity).map_or("computed", String::as_str);
            report.not_compared.push(format!(
                "{label}.results[{k}].{quantity}: reference: {reason}; ours: {ours}"
            ));
        }
    }
    report
}

/// What every quantity's check needs besides its numbers.
struct Context<'a> {
    /// Prefixes every path in the report.
    label: &'a str,
    /// The condition number of the reference M at each state.
    conditioning: Vec<f64>,
}

/// The condition number of a symmetric matrix given by rows: the ratio of its extreme
/// eigenvalues, or 1 where it is not positive definite (Pinocchio's solves then give NaN).
fn condition(rows: &[Vec<f64>]) -> f64 {
    let n = rows.len();
    let m = nalgebra::DMatrix::from_fn(n, n, |i, j| rows[i].get(j).copied().unwrap_or(f64::NAN));
    if n == 0 || !m.iter().all(|x| x.is_finite()) {
        return 1.0;
    }
    let eigen = m.symmetric_eigenvalues();
    let (low, high) = (eigen.min(), eigen.max());
    if low > 0.0 { high / low } else { 1.0 }
}

fn walk(ctx: &Context, path: &str, reference: &Value, actual: &Value, report: &mut Report) {
    let label = ctx.label;
    if let Some(numbers) = flatten(reference) {
        match flatten(actual) {
            Some(got) if same_shape(reference, actual) => check(ctx, path, &numbers, &got, report),
            _ => report.failures.push(format!("{label}{path}: shape differs from the reference")),
        }
        return;
    }
    match (reference, actual) {
        (Value::Object(r), Value::Object(a)) => {
            // Warnings and errors are words, not numbers: `compare` reports the errors.
            for (key, rv) in
                r.iter().filter(|(key, _)| !matches!(key.as_str(), "errors" | "warnings"))
            {
                match a.get(key) {
                    Some(av) => walk(ctx, &format!("{path}.{key}"), rv, av, report),
                    None => {
                        let reason =
                            a.get("errors").and_then(|e| e.get(key)).and_then(Value::as_str);
                        report.failures.push(format!(
                            "{label}{path}.{key}: missing ({})",
                            reason.unwrap_or("no reason given")
                        ))
                    }
                }
            }
        }
        (Value::Array(r), Value::Array(a)) if r.len() == a.len() => {
            for (k, (rv, av)) in r.iter().zip(a).enumerate() {
                walk(ctx, &format!("{path}[{k}]"), rv, av, report);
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

/// The kinds of quantity that solve with the mass matrix.
const SOLVES: [&str; 5] = ["aba", "Minv", "aba_dq", "aba_dv", "aba_dtau"];

fn check(ctx: &Context, path: &str, reference: &[f64], actual: &[f64], report: &mut Report) {
    let label = ctx.label;
    let scale = reference.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let kind = kind_of(path);
    let solve = match state_index(path) {
        Some(k) if SOLVES.contains(&kind.as_str()) => ctx.conditioning[k] * f64::EPSILON * scale,
        _ => 0.0,
    };
    let tolerance = RELATIVE_TOLERANCE * (1.0 + scale) + solve;
    let error = reference.iter().zip(actual).fold(0.0f64, |m, (r, a)| m.max((r - a).abs()));
    report.quantities += 1;
    // A NaN error compares false everywhere: count it as a failure explicitly.
    if error.is_nan() || error > tolerance {
        report
            .failures
            .push(format!("{label}{path}: max abs error {error:.3e} > tolerance {tolerance:.3e}"));
    }
    let ratio = if error.is_nan() { f64::INFINITY } else { error / tolerance };
    report.note(kind, Worst { ratio, error, tolerance, path: format!("{label}{path}") });
}

/// `.results[3].aba` -> 3; `.nq` -> `None`.
fn state_index(path: &str) -> Option<usize> {
    path.strip_prefix(".results[")?.split(']').next()?.parse().ok()
}

/// `.results[3].frames.FL_foot.J_world` -> `frames.J_world`; `.results[0].M` -> `M`.
fn kind_of(path: &str) -> String {
    let parts: Vec<&str> =
        path.split('.').filter(|p| !p.is_empty() && !p.starts_with("results")).collect();
    match parts.as_slice() {
        // A frame's name may hold dots ("link_11.0_tip"): the quantity is the last part.
        ["frames", .., quantity] => format!("frames.{quantity}"),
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
            warnings: Vec::new(),
            results: vec![StateResult {
                mass_matrix: Some(vec![vec![m00]]),
                nle: Some(vec![1.0]),
                gravity: Some(vec![1.0]),
                rnea: Some(vec![1.0]),
                aba: Some(vec![1.0]),
                com: Some(vec![0.0, 0.0, 1.0]),
                vcom: Some(vec![0.0; 3]),
                jcom: Some(vec![vec![0.0]; 3]),
                ag: Some(vec![vec![0.0]; 6]),
                hg: Some(vec![0.0; 6]),
                dag_v: Some(vec![0.0; 6]),
                dag: Some(vec![vec![0.0]; 6]),
                kinetic_energy: Some(0.0),
                potential_energy: Some(1.0),
                mass_inverse: Some(vec![vec![1.0 / m00]]),
                integrate: Some(vec![0.0]),
                difference: Some(vec![0.0]),
                ..Default::default()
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
        wide.results[0].mass_matrix = Some(vec![vec![1.0, 0.0]]);
        assert!(!compare("r", &reference, &wide).passed());
    }

    #[test]
    fn a_quantity_the_reference_lacks_is_listed_and_one_we_lack_fails_with_our_reason() {
        let mut reference = response(1.0, "j");
        reference.results[0].aba = None;
        reference.results[0].errors.insert("aba".into(), "not finite".into());
        let mut ours = response(1.0, "j");
        ours.results[0].aba = Some(vec![123.0]);
        let report = compare("r", &reference, &ours);
        assert!(report.passed(), "{:?}", report.failures);
        assert_eq!(
            report.not_compared,
            ["r.results[0].aba: reference: not finite; ours: computed"]
        );
        ours.results[0].mass_inverse = None;
        ours.results[0].errors.insert("Minv".into(), "not positive definite".into());
        let report = compare("r", &reference, &ours);
        assert_eq!(report.failures, ["r.results[0].Minv: missing (not positive definite)"]);
    }

    #[test]
    fn only_the_solves_may_differ_by_what_the_conditioning_of_m_allows() {
        let nearly_singular = vec![vec![1.0, 0.0], vec![0.0, 1e-12]];
        let mut reference = response(1.0, "j");
        reference.results[0].mass_matrix = Some(nearly_singular.clone());
        reference.results[0].aba_dtau = Some(vec![vec![1.0]]);
        reference.results[0].rnea_dq = Some(vec![vec![1.0]]);
        // cond(M) = 1e12: aba, Minv and aba_dtau (of size 1) may differ by 1e12 * eps = 2.2e-4.
        let off = |reference: &Response, quantity: &str, by: f64| {
            let mut ours = reference.clone();
            let state = &mut ours.results[0];
            match quantity {
                "aba" => state.aba = Some(vec![1.0 + by]),
                "Minv" => state.mass_inverse = Some(vec![vec![1.0 + by]]),
                "aba_dtau" => state.aba_dtau = Some(vec![vec![1.0 + by]]),
                "rnea_dq" => state.rnea_dq = Some(vec![vec![1.0 + by]]),
                _ => state.rnea = Some(vec![1.0 + by]),
            }
            compare("r", reference, &ours)
        };
        assert!(off(&reference, "aba", 2e-4).passed());
        assert!(off(&reference, "Minv", 2e-4).passed());
        assert!(off(&reference, "aba_dtau", 2e-4).passed());
        assert!(!off(&reference, "aba", 3e-4).passed());
        assert!(!off(&reference, "aba_dtau", 3e-4).passed());
        assert!(!off(&reference, "rnea_dq", 2e-8).passed(), "rnea_dq does not solve with M");
        assert!(!off(&reference, "rnea", 2e-8).passed(), "rnea does not solve with M");
        // With a well-conditioned M the plain tolerance holds for the solves too.
        reference.results[0].mass_matrix = Some(vec![vec![1.0, 0.0], vec![0.0, 1.0]]);
        assert!(!off(&reference, "aba", 2e-8).passed());
    }
}
