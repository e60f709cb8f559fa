//! The numbers of a run, one definition each: tracking errors over a window, the heading's
//! drift, the mass estimate's settle times, and the load's bounces bridged in the true mass.

use serde::Serialize;

use controller::heading::wrap;

use crate::sample::Sample;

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
/// and yaw-rate errors, mean signed speed errors.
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
    /// Mean |yaw_rate - yaw_rate_des| (rad/s).
    pub yaw_rate_mean_abs: f64,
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
        yaw_rate_mean_abs: mean_over(trace, from, to, |s| (s.yaw_rate - s.yaw_rate_des).abs())?,
        vx_mean: mean_over(trace, from, to, |s| s.vx - s.vx_des)?,
        vy_mean: mean_over(trace, from, to, |s| s.vy - s.vy_des)?,
    })
}

/// How far the heading strayed from the commanded one: the largest |yaw - yaw_c| over the
/// trace (rad), with `yaw_c` the first sample's yaw plus the commanded yaw rate integrated
/// (trapezoids between samples), the difference wrapped to `[-pi, pi)`. None for an empty
/// trace.
pub fn heading_drift(trace: &[Sample]) -> Option<f64> {
    let first = trace.first()?;
    let mut commanded = first.yaw;
    let mut worst: f64 = 0.0;
    for w in trace.windows(2) {
        commanded += 0.5 * (w[0].yaw_rate_des + w[1].yaw_rate_des) * (w[1].t - w[0].t);
        worst = worst.max(wrap(w[1].yaw - commanded).abs());
    }
    Some(worst)
}

/// The largest `f` over the samples from `settle` seconds after each change of the true mass
/// (and after the start) to the next change: how a figure holds once a landing's or a
/// lift-off's transient is over. The changes are as they happened, not as scheduled (a load
/// touches the torso a few milliseconds before its scheduled landing). None for an empty
/// trace or a window without samples.
pub fn worst_after_changes(
    trace: &[Sample],
    settle: f64,
    f: impl Fn(&Sample) -> f64,
) -> Option<f64> {
    let mut changes = vec![0.0];
    changes.extend(trace.windows(2).filter(|w| w[1].mass_true != w[0].mass_true).map(|w| w[1].t));
    changes.push(f64::INFINITY);
    changes
        .windows(2)
        .map(|w| max_over(trace, w[0] + settle, w[1], &f))
        .try_fold(f64::NEG_INFINITY, |worst, window| window.map(|w| worst.max(w)))
}

/// How far the state the controller was given ([`Sample::est`]) strayed from the truth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EstimationErrors {
    /// RMS of the horizontal velocity error, forward and lateral together (m/s).
    pub velocity_rms: f64,
    /// RMS of the height error (m).
    pub height_rms: f64,
    /// Horizontal distance between the believed and the true position at the end (m).
    pub position_drift: f64,
    /// True horizontal distance travelled over the whole trace (m).
    pub distance: f64,
}

/// The estimate's errors over `[from, to)`; the drift is at the last sample before `to`.
pub fn estimation_errors(trace: &[Sample], from: f64, to: f64) -> Option<EstimationErrors> {
    let velocity = |s: &Sample| (s.est.vx - s.vx).powi(2) + (s.est.vy - s.vy).powi(2);
    let last = trace.iter().rev().find(|s| s.t < to)?;
    let distance =
        trace.windows(2).filter(|w| w[1].t < to).map(|w| (w[1].x - w[0].x).hypot(w[1].y - w[0].y));
    Some(EstimationErrors {
        velocity_rms: mean_over(trace, from, to, velocity)?.sqrt(),
        height_rms: mean_over(trace, from, to, |s| (s.est.z - s.z).powi(2))?.sqrt(),
        position_drift: (last.est.x - last.x).hypot(last.est.y - last.y),
        distance: distance.sum(),
    })
}

/// Contact gaps of the load shorter than this are bounces: the load still rests on the
/// robot (s).
pub const BOUNCE: f64 = 0.15;

/// Sets `mass_true` to the robot's mass plus the load's from each landing to the lift-off,
/// with the load's contact gaps shorter than [`BOUNCE`] bridged (the load hops on the torso at
/// the trot's footfalls; it is resting on the robot all the same).
pub fn bridge_bounces(trace: &mut [Sample], robot_mass: f64) {
    let mut k = 0;
    while k < trace.len() {
        if trace[k].load_on {
            k += 1;
            continue;
        }
        let gap_start = k;
        while k < trace.len() && !trace[k].load_on {
            k += 1;
        }
        let bounded = gap_start > 0 && k < trace.len();
        if bounded && trace[k].t - trace[gap_start].t < BOUNCE && trace[gap_start - 1].load_on {
            let mass = trace[gap_start - 1].load_mass;
            for s in &mut trace[gap_start..k] {
                s.mass_true = robot_mass + mass;
                s.resting = true;
            }
        }
    }
}
