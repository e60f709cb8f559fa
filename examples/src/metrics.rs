//! The numbers of a run: tracking errors after the start-up transient, the mass estimate's
//! settle times, and the summary written as summary.json.

use serde::Serialize;

use crate::run::{Ending, RunResult, Sample};
use crate::spec::{Load, SmcOverrides, TRANSIENT};

/// The band the mass estimate must stay in to count as settled: 10 % of the true mass.
pub const SETTLE_BAND: f64 = 0.10;

/// Mean of `f` over the samples with `from <= t < to` (None if there are none).
pub fn mean_over(trace: &[Sample], from: f64, to: f64, f: impl Fn(&Sample) -> f64) -> Option<f64> {
    let (sum, n) = trace
        .iter()
        .filter(|s| s.t >= from && s.t < to)
        .fold((0.0, 0usize), |(sum, n), s| (sum + f(s), n + 1));
    (n > 0).then(|| sum / n as f64)
}

/// Largest `f` over `from <= t < to`.
pub fn max_over(trace: &[Sample], from: f64, to: f64, f: impl Fn(&Sample) -> f64) -> Option<f64> {
    trace.iter().filter(|s| s.t >= from && s.t < to).map(f).reduce(f64::max)
}

/// For each load change at `changes[k]`, the time until the estimate stays within
/// [`SETTLE_BAND`] of the true mass for the rest of the window up to the next change (or the
/// end of the trace): the first sample of the final unbroken run of samples inside the band,
/// minus the change time. `None` when the window's last sample is outside the band (it never
/// settles), or the window holds no sample.
pub fn settle_times(trace: &[Sample], changes: &[f64]) -> Vec<Option<f64>> {
    let end = trace.last().map_or(0.0, |s| s.t);
    changes
        .iter()
        .enumerate()
        .map(|(k, &start)| {
            let stop = changes.get(k + 1).copied().unwrap_or(f64::INFINITY);
            let window: Vec<&Sample> =
                trace.iter().filter(|s| s.t >= start && s.t < stop).collect();
            if window.is_empty() || start > end {
                return None;
            }
            let inside = |s: &Sample| (s.mass_est - s.mass_true).abs() <= SETTLE_BAND * s.mass_true;
            match window.iter().rposition(|s| !inside(s)) {
                None => Some(0.0),
                Some(last) if last + 1 == window.len() => None,
                Some(last) => Some(window[last + 1].t - start),
            }
        })
        .collect()
}

/// Tracking errors from `from` on: height RMS and largest absolute error, mean absolute speed
/// errors, mean signed speed errors.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Errors {
    /// RMS of z - z_des (m).
    pub height_rms: f64,
    /// Largest |z - z_des| (m).
    pub height_max_abs: f64,
    /// Mean |vx - vx_des| (m/s).
    pub vx_mean_abs: f64,
    /// Mean |vy - vy_des| (m/s).
    pub vy_mean_abs: f64,
    /// Mean vx - vx_des (m/s).
    pub vx_mean: f64,
    /// Mean vy - vy_des (m/s).
    pub vy_mean: f64,
}

/// The errors over `from <= t < to`, None without samples there.
pub fn errors(trace: &[Sample], from: f64, to: f64) -> Option<Errors> {
    let dz = |s: &Sample| s.z - s.z_des;
    Some(Errors {
        height_rms: mean_over(trace, from, to, |s| dz(s).powi(2))?.sqrt(),
        height_max_abs: max_over(trace, from, to, |s| dz(s).abs())?,
        vx_mean_abs: mean_over(trace, from, to, |s| (s.vx - s.vx_des).abs())?,
        vy_mean_abs: mean_over(trace, from, to, |s| (s.vy - s.vy_des).abs())?,
        vx_mean: mean_over(trace, from, to, |s| s.vx - s.vx_des)?,
        vy_mean: mean_over(trace, from, to, |s| s.vy - s.vy_des)?,
    })
}

/// summary.json. The first twelve fields are the issue's; the rest say more about the run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// `cd-smc` or `vmc`.
    pub controller: String,
    /// Simulated time reached (s): the requested duration unless the run fell or diverged.
    pub duration_s: f64,
    /// The torso touched the ground or tipped past 60 degrees.
    pub fell: bool,
    /// RMS height error from the end of the first second (m).
    pub height_rms_err_m: Option<f64>,
    /// Largest absolute height error from the end of the first second (m).
    pub height_max_abs_err_m: Option<f64>,
    /// Mean absolute forward speed error from the end of the first second (m/s).
    pub vx_mean_abs_err: Option<f64>,
    /// Mean absolute lateral speed error from the end of the first second (m/s).
    pub vy_mean_abs_err: Option<f64>,
    /// True mass at the end: vehicle plus the load resting on it (kg).
    pub mass_true_final_kg: f64,
    /// The controller's mass at the end (kg).
    pub mass_est_final_kg: f64,
    /// For each load change (landing, lift-off) in the run, the time until the estimate stays
    /// within 10 % of the true mass (s); null if it never does.
    pub mass_est_settle_s: Vec<Option<f64>>,
    /// Simulated time over wall time of the loop (controller and plant).
    pub realtime_factor: f64,
    /// Median wall time of one controller tick (us).
    pub controller_tick_us_median: f64,
    /// `completed`, `fell` or `diverged`.
    pub ending: String,
    /// Why the run stopped early (null if it completed).
    pub ending_reason: Option<String>,
    /// The duration asked for (s).
    pub duration_requested_s: f64,
    /// Errors are measured from this time on (s): the start-up transient is left out.
    pub errors_from_s: f64,
    /// The load changes `mass_est_settle_s` refers to (s).
    pub load_changes_s: Vec<f64>,
    /// Mean signed forward speed error (m/s).
    pub vx_mean_err: Option<f64>,
    /// Mean signed lateral speed error (m/s).
    pub vy_mean_err: Option<f64>,
    /// Terrain (`flat` or `slope:DEG`).
    pub terrain: String,
    /// Commanded forward speed (m/s).
    pub vx_des: f64,
    /// Commanded lateral speed (m/s).
    pub vy_des: f64,
    /// Desired height (m).
    pub height_des_m: f64,
    /// The loads.
    pub loads: Vec<Load>,
    /// The sliding-mode parameters in force.
    pub smc: SmcValues,
    /// The sliding-mode parameters given on the command line.
    pub smc_overrides: SmcOverrides,
    /// The vehicle's mass without load (kg).
    pub vehicle_mass_kg: f64,
    /// Wall time of the loop (s).
    pub wall_s: f64,
}

/// The sliding-mode parameters a run used.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SmcValues {
    /// lambda (1/s).
    pub lambda: f64,
    /// eta (N s/m).
    pub eta: f64,
    /// D (N).
    pub d: f64,
    /// gamma_1.
    pub gamma1: f64,
    /// Initial mass estimate (kg).
    pub initial_mass_kg: f64,
}

impl Summary {
    /// The summary of a run.
    pub fn of(r: &RunResult) -> Summary {
        let trace = &r.trace;
        let last = trace.last().copied().unwrap_or_default();
        let e = errors(trace, TRANSIENT, f64::INFINITY);
        let changes = r.spec.load_changes();
        let (ending, reason) = match &r.ending {
            Ending::Completed => ("completed", None),
            Ending::Fell { time, reason } => {
                ("fell", Some(format!("at t = {time:.3} s: {reason}")))
            }
            Ending::Diverged { time, reason } => {
                ("diverged", Some(format!("at t = {time:.3} s: {reason}")))
            }
        };
        let p = r.spec.params();
        Summary {
            controller: r.spec.controller.name().into(),
            duration_s: last.t,
            fell: matches!(r.ending, Ending::Fell { .. }),
            height_rms_err_m: e.map(|e| e.height_rms),
            height_max_abs_err_m: e.map(|e| e.height_max_abs),
            vx_mean_abs_err: e.map(|e| e.vx_mean_abs),
            vy_mean_abs_err: e.map(|e| e.vy_mean_abs),
            mass_true_final_kg: last.mass_true,
            mass_est_final_kg: last.mass_est,
            mass_est_settle_s: settle_times(trace, &changes),
            realtime_factor: r.realtime_factor(),
            controller_tick_us_median: r.tick_median_us(),
            ending: ending.into(),
            ending_reason: reason,
            duration_requested_s: r.spec.duration,
            errors_from_s: TRANSIENT,
            load_changes_s: changes,
            vx_mean_err: e.map(|e| e.vx_mean),
            vy_mean_err: e.map(|e| e.vy_mean),
            terrain: r.spec.ground.to_string(),
            vx_des: r.spec.vx,
            vy_des: r.spec.vy,
            height_des_m: r.spec.height,
            loads: r.spec.loads_in_order(),
            smc: SmcValues {
                lambda: p.smc.lambda,
                eta: p.smc.eta,
                d: p.smc.disturbance_bound,
                gamma1: p.smc.gamma,
                initial_mass_kg: p.smc.initial_mass,
            },
            smc_overrides: r.spec.smc,
            vehicle_mass_kg: r.vehicle_mass,
            wall_s: r.wall_s,
        }
    }
}

/// The summary as pretty JSON (non-finite numbers become null).
pub fn summary_json(s: &Summary) -> String {
    serde_json::to_string_pretty(s).expect("a summary is plain data")
}
