//! The paper's claims (section 6.3 and 6.4), each measured on the runs and judged by a stated
//! threshold. Nothing here is written in by hand: every number of a claim line comes from the
//! traces.
//!
//! Windows:
//! - *under the load*: from 0.5 s after the first load lands (the landing's bounce is over) to
//!   its lift-off;
//! - *settled under the load*: from 1 s after the landing to the lift-off;
//! - *before the load*: from the end of the start-up transient (1 s) to the landing;
//! - *on the slope*: while the torso centre is at least 0.775 m past the foot of the slope
//!   (the rear hips 0.3 m up it, so all four feet are on the slope).

use std::fmt;

use controller::ControllerKind;

use crate::metrics::{Errors, errors, mean_over, settle_times};
use crate::run::{Ending, RunResult, Sample};
use crate::spec::{SLOPE_START, TRANSIENT};

/// VMC "sags" when its mean height under the load is at least this far below the desired (m).
pub const SAG_MIN: f64 = 0.010;
/// CD+SMC "does not sag" when its mean height error under the load is within this (m).
pub const HOLD_MAX: f64 = 0.005;
/// The estimate "follows" when its settled mean is within this fraction of the true mass.
pub const FOLLOW_BAND: f64 = 0.10;
/// "About 33 % slower": a shortfall of the mean forward speed on the slope in this range.
pub const SLOW_RANGE: [f64; 2] = [0.20, 0.45];
/// "Stays near the command": a shortfall (or excess) within this fraction.
pub const NEAR_COMMAND: f64 = 0.10;
/// On the slope once the rear hips are this far up it (m).
pub const ON_SLOPE: f64 = 0.3;

/// Where the torso centre of run `r` is on the slope (m along x): its rear hips [`ON_SLOPE`]
/// up it.
pub fn on_slope(r: &RunResult) -> f64 {
    SLOPE_START + r.hip_half_base + ON_SLOPE
}

/// How a claim came out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Every part holds.
    Holds,
    /// Some parts hold, some do not.
    Partly,
    /// It does not hold.
    DoesNotHold,
    /// It cannot be measured (a run fell or stopped before the window).
    NotMeasurable,
}

impl fmt::Display for Verdict {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Verdict::Holds => "holds",
            Verdict::Partly => "holds in part",
            Verdict::DoesNotHold => "does not hold",
            Verdict::NotMeasurable => "cannot be measured",
        })
    }
}

fn verdict(parts: &[bool]) -> Verdict {
    match parts.iter().filter(|p| **p).count() {
        n if n == parts.len() => Verdict::Holds,
        0 => Verdict::DoesNotHold,
        _ => Verdict::Partly,
    }
}

/// One claim of the paper, with what was measured.
#[derive(Clone, Debug, PartialEq)]
pub struct Claim {
    /// Short name (the figure it belongs to).
    pub figure: &'static str,
    /// The paper's claim.
    pub statement: String,
    /// The numbers measured, in words.
    pub measured: String,
    /// The verdict.
    pub verdict: Verdict,
}

impl Claim {
    /// The claim as one Markdown line.
    pub fn line(&self) -> String {
        format!(
            "- {} ({}): **{}**. Measured: {}.",
            self.statement, self.figure, self.verdict, self.measured
        )
    }
}

/// A CD+SMC run and a VMC run of one experiment. The only way to make one is [`Pair::new`],
/// which checks each run's controller, so the claims cannot be handed the two runs swapped.
#[derive(Clone, Copy, Debug)]
pub struct Pair<'a> {
    cd_smc: &'a RunResult,
    vmc: &'a RunResult,
}

impl<'a> Pair<'a> {
    /// The pair, or an error naming the run whose controller is not the one of its place.
    pub fn new(cd_smc: &'a RunResult, vmc: &'a RunResult) -> Result<Self, PairError> {
        for (run, expected) in [(cd_smc, ControllerKind::CentroidalSmc), (vmc, ControllerKind::Vmc)]
        {
            if run.spec.controller != expected {
                return Err(PairError {
                    run: run.spec.name.clone(),
                    expected,
                    found: run.spec.controller,
                });
            }
        }
        Ok(Pair { cd_smc, vmc })
    }

    /// The CD+SMC run.
    pub fn cd_smc(&self) -> &'a RunResult {
        self.cd_smc
    }

    /// The VMC run.
    pub fn vmc(&self) -> &'a RunResult {
        self.vmc
    }
}

/// A run given in the place of the other controller's run.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PairError {
    /// The run's name.
    pub run: String,
    /// The controller its place asks for.
    pub expected: ControllerKind,
    /// Its controller.
    pub found: ControllerKind,
}

impl fmt::Display for PairError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "run {} is a {} run, given where a {} run belongs",
            self.run,
            self.found.label(),
            self.expected.label()
        )
    }
}

impl std::error::Error for PairError {}

fn not_measurable(figure: &'static str, statement: &str, why: String) -> Claim {
    Claim { figure, statement: statement.into(), measured: why, verdict: Verdict::NotMeasurable }
}

/// Why a run cannot be measured over `[from, to)`, if it cannot.
fn unusable(r: &RunResult, to: f64) -> Option<String> {
    let end = r.trace.last().map_or(0.0, |s| s.t);
    match &r.ending {
        Ending::Fell { time, reason } if *time < to => {
            Some(format!("{} fell at t = {time:.2} s ({reason})", r.spec.controller.label()))
        }
        Ending::Diverged { time, reason } if *time < to => {
            Some(format!("{} diverged at t = {time:.2} s ({reason})", r.spec.controller.label()))
        }
        _ if end < to.min(r.spec.duration) - 1e-9 => {
            Some(format!("{} stopped at t = {end:.2} s", r.spec.controller.label()))
        }
        _ => None,
    }
}

/// The first load's landing and lift-off (lift-off clipped to the run's end).
fn first_load(r: &RunResult) -> Option<(f64, f64, f64)> {
    r.spec.loads_in_order().first().map(|l| (l.mass, l.t0, l.t1.min(r.spec.duration)))
}

/// Mean height error below the desired over a window (positive: lower than desired).
pub fn sag(trace: &[Sample], from: f64, to: f64) -> Option<f64> {
    mean_over(trace, from, to, |s| s.z_des - s.z)
}

/// Section 6.3, figure 10(a): VMC's height sags under the load, CD+SMC's does not.
pub fn height_under_load(runs: Pair<'_>) -> Claim {
    let (cd, vmc) = (runs.cd_smc(), runs.vmc());
    let statement = "VMC's height sags under the load and CD+SMC's does not";
    let Some((mass, t0, t1)) = first_load(cd) else {
        return not_measurable("fig. 10a", statement, "the flat run has no load".into());
    };
    if let Some(why) = unusable(cd, t1).or_else(|| unusable(vmc, t1)) {
        return not_measurable("fig. 10a", statement, why);
    }
    let (from, to) = (t0 + 0.5, t1);
    let (Some(s_cd), Some(s_vmc)) = (sag(&cd.trace, from, to), sag(&vmc.trace, from, to)) else {
        return not_measurable("fig. 10a", statement, "no samples under the load".into());
    };
    let before = |r: &RunResult| sag(&r.trace, TRANSIENT, t0).unwrap_or(f64::NAN);
    let measured = format!(
        "mean height below the desired 0.687 m with the {mass:.0} kg load on ({from:.1}-{to:.1} s): VMC {:.1} mm (before the load {:.1} mm), \
         CD+SMC {:.1} mm (before {:.1} mm); thresholds: VMC at least {:.0} mm, CD+SMC within {:.0} mm",
        1e3 * s_vmc,
        1e3 * before(vmc),
        1e3 * s_cd,
        1e3 * before(cd),
        1e3 * SAG_MIN,
        1e3 * HOLD_MAX
    );
    Claim {
        figure: "fig. 10a",
        statement: statement.into(),
        measured,
        verdict: verdict(&[s_vmc >= SAG_MIN, s_cd.abs() <= HOLD_MAX]),
    }
}

/// Section 6.3, figure 10(b): the estimate follows the true weight.
pub fn estimate_follows(cd: &RunResult) -> Claim {
    let statement = "the weight estimate follows the true weight";
    let Some((_, t0, t1)) = first_load(cd) else {
        return not_measurable("fig. 10b", statement, "the flat run has no load".into());
    };
    if let Some(why) = unusable(cd, t1) {
        return not_measurable("fig. 10b", statement, why);
    }
    let changes = cd.spec.load_changes();
    let settle = settle_times(&cd.trace, &changes);
    let end = cd.trace.last().map_or(0.0, |s| s.t);
    let mut windows = vec![(TRANSIENT, t0, "before the load"), (t0 + 1.0, t1, "under the load")];
    if t1 + 1.0 < end {
        windows.push((t1 + 1.0, f64::INFINITY, "after it left"));
    }
    let mut parts = Vec::new();
    let mut text = Vec::new();
    for (from, to, name) in windows {
        let (Some(est), Some(truth)) = (
            mean_over(&cd.trace, from, to, |s| s.mass_est),
            mean_over(&cd.trace, from, to, |s| s.mass_true),
        ) else {
            continue;
        };
        let off = est / truth - 1.0;
        parts.push(off.abs() <= FOLLOW_BAND);
        text.push(format!("{name} {est:.0} kg against {truth:.0} kg ({:+.0} %)", 100.0 * off));
    }
    let settled: Vec<String> = changes
        .iter()
        .zip(&settle)
        .map(|(t, s)| match s {
            Some(s) => format!("{s:.2} s after {t:.1} s"),
            None => format!("never after {t:.1} s"),
        })
        .collect();
    parts.extend(settle.iter().map(Option::is_some));
    let measured = format!(
        "CD+SMC's settled mean estimate {}; it stays within 10 % of the true mass {}; threshold: means within {:.0} %, every change settled",
        text.join(", "),
        settled.join(", "),
        100.0 * FOLLOW_BAND
    );
    Claim { figure: "fig. 10b", statement: statement.into(), measured, verdict: verdict(&parts) }
}

/// Section 6.3, figure 10(b): the estimate reads above torso + load (the legs are neglected).
pub fn estimate_above_torso_and_load(cd: &RunResult) -> Claim {
    let statement = "the weight estimate reads above torso + load, since the legs are neglected";
    let Some((mass, t0, t1)) = first_load(cd) else {
        return not_measurable("fig. 10b", statement, "the flat run has no load".into());
    };
    if let Some(why) = unusable(cd, t1) {
        return not_measurable("fig. 10b", statement, why);
    }
    let torso = cd.torso_mass;
    let (Some(loaded), Some(unloaded)) = (
        mean_over(&cd.trace, t0 + 1.0, t1, |s| s.mass_est),
        mean_over(&cd.trace, TRANSIENT, t0, |s| s.mass_est),
    ) else {
        return not_measurable("fig. 10b", statement, "no samples in the windows".into());
    };
    let measured = format!(
        "CD+SMC's mean estimate under the load {loaded:.0} kg against torso + load {:.0} kg, before the load {unloaded:.0} kg against \
         the torso's {torso:.0} kg (the whole vehicle is {:.0} kg)",
        torso + mass,
        cd.vehicle_mass
    );
    Claim {
        figure: "fig. 10b",
        statement: statement.into(),
        measured,
        verdict: verdict(&[loaded > torso + mass, unloaded > torso]),
    }
}

fn run_errors(r: &RunResult) -> Option<Errors> {
    errors(&r.trace, TRANSIENT, f64::INFINITY)
}

/// Section 6.3, figure 11(c, d): CD+SMC's mean forward and lateral speed errors are smaller.
pub fn speed_errors(runs: Pair<'_>) -> Claim {
    let (cd, vmc) = (runs.cd_smc(), runs.vmc());
    let statement = "CD+SMC's mean forward and lateral speed errors are smaller than VMC's";
    if let Some(why) = unusable(cd, cd.spec.duration).or_else(|| unusable(vmc, vmc.spec.duration)) {
        return not_measurable("fig. 11c-d", statement, why);
    }
    let (Some(a), Some(b)) = (run_errors(cd), run_errors(vmc)) else {
        return not_measurable("fig. 11c-d", statement, "no samples after the first second".into());
    };
    let measured = format!(
        "mean |forward speed error| from {TRANSIENT:.0} s: CD+SMC {:.3} m/s, VMC {:.3} m/s; mean |lateral speed error|: CD+SMC {:.3} m/s, VMC {:.3} m/s",
        a.vx_mean_abs, b.vx_mean_abs, a.vy_mean_abs, b.vy_mean_abs
    );
    Claim {
        figure: "fig. 11c-d",
        statement: statement.into(),
        measured,
        verdict: verdict(&[a.vx_mean_abs < b.vx_mean_abs, a.vy_mean_abs < b.vy_mean_abs]),
    }
}

/// The mean forward speed and its command while the whole vehicle is on the slope.
pub fn slope_speed(r: &RunResult) -> Option<(f64, f64, f64, f64)> {
    let on: Vec<&Sample> = r.trace.iter().filter(|s| s.x >= on_slope(r)).collect();
    let (first, last) = (on.first()?, on.last()?);
    let n = on.len() as f64;
    let vx = on.iter().map(|s| s.vx).sum::<f64>() / n;
    let des = on.iter().map(|s| s.vx_des).sum::<f64>() / n;
    Some((vx, des, first.t, last.t))
}

/// Section 6.4, figure 13(b): on the slope VMC runs about 33 % slower than commanded, while
/// CD+SMC stays near the command.
pub fn slope_speeds(runs: Pair<'_>) -> Claim {
    let (cd, vmc) = (runs.cd_smc(), runs.vmc());
    let statement = "on the slope VMC runs about 33 % slower than commanded while CD+SMC stays near the command";
    let fell = |r: &RunResult| match &r.ending {
        Ending::Completed => None,
        Ending::Fell { time, reason } | Ending::Diverged { time, reason } => {
            Some(format!("{} stopped at t = {time:.2} s ({reason})", r.spec.controller.label()))
        }
    };
    if let Some(why) = fell(cd).or_else(|| fell(vmc)) {
        return not_measurable("fig. 13b", statement, why);
    }
    let (Some(a), Some(b)) = (slope_speed(cd), slope_speed(vmc)) else {
        let who = if slope_speed(cd).is_none() { "CD+SMC" } else { "VMC" };
        return not_measurable(
            "fig. 13b",
            statement,
            format!("{who} never got all four feet onto the slope"),
        );
    };
    let short = |(vx, des, ..): (f64, f64, f64, f64)| 1.0 - vx / des;
    let (s_cd, s_vmc) = (short(a), short(b));
    let measured = format!(
        "mean forward speed with all four feet on the slope against the {:.2} m/s commanded: VMC {:.3} m/s ({:.0} % slower, {:.1}-{:.1} s), \
         CD+SMC {:.3} m/s ({:.0} % slower, {:.1}-{:.1} s); thresholds: VMC {:.0}-{:.0} % slower, CD+SMC within {:.0} %",
        a.1,
        b.0,
        100.0 * s_vmc,
        b.2,
        b.3,
        a.0,
        100.0 * s_cd,
        a.2,
        a.3,
        100.0 * SLOW_RANGE[0],
        100.0 * SLOW_RANGE[1],
        100.0 * NEAR_COMMAND
    );
    Claim {
        figure: "fig. 13b",
        statement: statement.into(),
        measured,
        verdict: verdict(&[
            (SLOW_RANGE[0]..=SLOW_RANGE[1]).contains(&s_vmc),
            s_cd.abs() <= NEAR_COMMAND,
        ]),
    }
}

/// Section 6.4, figure 13(a): on the slope VMC's height deviates, CD+SMC's stays near the
/// target.
pub fn slope_height(runs: Pair<'_>) -> Claim {
    let (cd, vmc) = (runs.cd_smc(), runs.vmc());
    let statement =
        "on the slope VMC's height deviates from the desired one while CD+SMC's stays near it";
    let window = |r: &RunResult| slope_speed(r).map(|(_, _, a, b)| (a, b));
    let (Some((a0, a1)), Some((b0, b1))) = (window(cd), window(vmc)) else {
        return not_measurable(
            "fig. 13a",
            statement,
            "a run never got all four feet onto the slope".into(),
        );
    };
    let (Some(s_cd), Some(s_vmc)) = (sag(&cd.trace, a0, a1 + 1e-9), sag(&vmc.trace, b0, b1 + 1e-9))
    else {
        return not_measurable("fig. 13a", statement, "no samples on the slope".into());
    };
    let measured = format!(
        "mean height below the desired with all four feet on the slope: VMC {:.1} mm, CD+SMC {:.1} mm; thresholds: VMC at least {:.0} mm, \
         CD+SMC within {:.0} mm",
        1e3 * s_vmc,
        1e3 * s_cd,
        1e3 * SAG_MIN,
        1e3 * HOLD_MAX
    );
    Claim {
        figure: "fig. 13a",
        statement: statement.into(),
        measured,
        verdict: verdict(&[s_vmc.abs() >= SAG_MIN, s_cd.abs() <= HOLD_MAX]),
    }
}

/// Section 6.3, figure 11(a, b): the load-torso forces are greater with CD+SMC.
pub fn load_forces(runs: Pair<'_>) -> Claim {
    let (cd, vmc) = (runs.cd_smc(), runs.vmc());
    let statement = "the forces between load and torso are greater with CD+SMC than with VMC";
    let Some((_, t0, t1)) = first_load(cd) else {
        return not_measurable("fig. 11a-b", statement, "the flat run has no load".into());
    };
    if let Some(why) = unusable(cd, t1).or_else(|| unusable(vmc, t1)) {
        return not_measurable("fig. 11a-b", statement, why);
    }
    let mean = |r: &RunResult, axis: usize| {
        mean_over(&r.trace, t0, t1, |s| s.load_f[axis].abs()).unwrap_or(f64::NAN)
    };
    let (fx, fy) = ((mean(cd, 0), mean(vmc, 0)), (mean(cd, 1), mean(vmc, 1)));
    let measured = format!(
        "mean |force| of the load on the torso from its landing to its lift-off, forward: CD+SMC {:.0} N, VMC {:.0} N; lateral: CD+SMC {:.0} N, VMC {:.0} N",
        fx.0, fx.1, fy.0, fy.1
    );
    Claim {
        figure: "fig. 11a-b",
        statement: statement.into(),
        measured,
        verdict: verdict(&[fx.0 > fx.1, fy.0 > fy.1]),
    }
}

/// Section 6.4, figure 13(d): on the slope VMC's lateral speed error is greater.
pub fn slope_lateral(runs: Pair<'_>) -> Claim {
    let (cd, vmc) = (runs.cd_smc(), runs.vmc());
    let statement = "on the slope VMC's mean lateral speed error is greater than CD+SMC's";
    if let Some(why) = unusable(cd, cd.spec.duration).or_else(|| unusable(vmc, vmc.spec.duration)) {
        return not_measurable("fig. 13d", statement, why);
    }
    let (Some(a), Some(b)) = (run_errors(cd), run_errors(vmc)) else {
        return not_measurable("fig. 13d", statement, "no samples after the first second".into());
    };
    let measured = format!(
        "mean |lateral speed error| from {TRANSIENT:.0} s: VMC {:.3} m/s, CD+SMC {:.3} m/s",
        b.vy_mean_abs, a.vy_mean_abs
    );
    Claim {
        figure: "fig. 13d",
        statement: statement.into(),
        measured,
        verdict: verdict(&[b.vy_mean_abs > a.vy_mean_abs]),
    }
}

/// Section 6.4, figure 13(e): on the slope the estimate follows the true weight.
pub fn slope_estimate(cd: &RunResult) -> Claim {
    let statement = "on the slope the weight estimate follows the vehicle's weight";
    let Some((_, _, from, to)) = slope_speed(cd) else {
        return not_measurable(
            "fig. 13e",
            statement,
            "CD+SMC never got all four feet onto the slope".into(),
        );
    };
    let (Some(est), Some(truth)) = (
        mean_over(&cd.trace, from, to + 1e-9, |s| s.mass_est),
        mean_over(&cd.trace, from, to + 1e-9, |s| s.mass_true),
    ) else {
        return not_measurable("fig. 13e", statement, "no samples on the slope".into());
    };
    let off = est / truth - 1.0;
    let measured = format!(
        "CD+SMC's mean estimate with all four feet on the slope {est:.0} kg against {truth:.0} kg ({:+.0} %); threshold {:.0} %",
        100.0 * off,
        100.0 * FOLLOW_BAND
    );
    Claim {
        figure: "fig. 13e",
        statement: statement.into(),
        measured,
        verdict: verdict(&[off.abs() <= FOLLOW_BAND]),
    }
}

/// Section 6.1: the height error (RMS from 1 s) for each value of a swept parameter, and
/// whether it falls as the value rises (`falls = true`) or rises (`falls = false`), as the
/// paper says.
pub fn sweep_trend(
    section: &'static str,
    symbol: &str,
    falls: bool,
    runs: &[(f64, &RunResult)],
) -> Claim {
    let statement = format!(
        "as {symbol} increases, the height error {}",
        if falls { "decreases" } else { "increases" }
    );
    let mut values = Vec::new();
    for (v, r) in runs {
        if let Some(why) = unusable(r, r.spec.duration) {
            return not_measurable(section, &statement, format!("{symbol} = {v}: {why}"));
        }
        match run_errors(r) {
            Some(e) => values.push((*v, e.height_rms)),
            None => {
                return not_measurable(
                    section,
                    &statement,
                    format!("{symbol} = {v}: no samples after the first second"),
                );
            }
        }
    }
    let monotone = values.windows(2).all(|w| if falls { w[1].1 < w[0].1 } else { w[1].1 > w[0].1 });
    let ends = values.len() >= 2
        && if falls {
            values[values.len() - 1].1 < values[0].1
        } else {
            values[values.len() - 1].1 > values[0].1
        };
    let list: Vec<String> =
        values.iter().map(|(v, e)| format!("{symbol} = {v}: {:.2} mm", 1e3 * e)).collect();
    let measured = format!(
        "RMS height error from {TRANSIENT:.0} s, {}; counted as holding when it moves that way at every step",
        list.join(", ")
    );
    let verdict = if monotone {
        Verdict::Holds
    } else if ends {
        Verdict::Partly
    } else {
        Verdict::DoesNotHold
    };
    Claim { figure: section, statement, measured, verdict }
}

/// Every claim of sections 6.3 and 6.4, from the flat pair and the slope pair.
pub fn all(flat: Pair<'_>, slope: Pair<'_>) -> Vec<Claim> {
    vec![
        height_under_load(flat),
        estimate_follows(flat.cd_smc()),
        estimate_above_torso_and_load(flat.cd_smc()),
        speed_errors(flat),
        load_forces(flat),
        slope_speeds(slope),
        slope_height(slope),
        slope_lateral(slope),
        slope_estimate(slope.cd_smc()),
    ]
}
