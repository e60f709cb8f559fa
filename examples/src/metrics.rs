//! The summary of a run, written as summary.json, from the metrics of
//! [`closed_loop::metrics`] (re-exported here).

use serde::Serialize;

use crate::run::{Ending, RunResult};
use crate::spec::{GaitChange, Load, SmcOverrides, TRANSIENT};

pub use closed_loop::metrics::{
    Errors, EstimationErrors, SETTLE_BAND, errors, estimation_errors, heading_drift, max_over,
    mean_over, settle_times,
};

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
    /// Terrain, as `--terrain` gives it (`flat`, `slope:DEG`, `steps:H@X ...` or `rough:AMP`).
    pub terrain: String,
    /// The gait commanded from the start (`trot`, `walk`, `pace`, `bound` or `stand`).
    pub gait: String,
    /// The changes of gait commanded, in time order.
    pub gait_changes: Vec<GaitChange>,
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
    /// The robot's mass without load (kg); the same as `robot_mass_kg`.
    pub vehicle_mass_kg: f64,
    /// The robot's name.
    pub robot: String,
    /// The robot's mass without load (kg).
    pub robot_mass_kg: f64,
    /// Wall time of the loop (s).
    pub wall_s: f64,
    /// Where the controller's state came from: `kf` (the robot's estimator) or `truth`.
    pub estimator: String,
    /// RMS of the estimate's horizontal velocity error from the end of the first second (m/s).
    pub est_velocity_rmse_mps: Option<f64>,
    /// RMS of the estimate's height error from the end of the first second (m).
    pub est_height_rmse_m: Option<f64>,
    /// Horizontal distance between the estimated and the true position at the end (m).
    pub est_position_drift_m: Option<f64>,
    /// True horizontal distance travelled (m).
    pub distance_m: Option<f64>,
    /// Commanded yaw rate (rad/s).
    pub yaw_rate_des: f64,
    /// Mean absolute yaw-rate error from the end of the first second (rad/s).
    pub yaw_rate_mean_abs_err: Option<f64>,
    /// The largest distance of the heading from the commanded one (the start's plus the
    /// commanded yaw rate integrated) over the run (rad).
    pub heading_drift_rad: Option<f64>,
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
        let est = estimation_errors(trace, TRANSIENT, f64::INFINITY);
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
        let p = &r.params;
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
            gait: r.spec.gait.name().into(),
            gait_changes: r.spec.gait_changes.clone(),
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
            robot: r.spec.robot.name.clone(),
            robot_mass_kg: r.vehicle_mass,
            wall_s: r.wall_s,
            estimator: r.spec.estimator.name().into(),
            est_velocity_rmse_mps: est.map(|e| e.velocity_rms),
            est_height_rmse_m: est.map(|e| e.height_rms),
            est_position_drift_m: est.map(|e| e.position_drift),
            distance_m: est.map(|e| e.distance),
            yaw_rate_des: r.spec.yaw_rate,
            yaw_rate_mean_abs_err: e.map(|e| e.yaw_rate_mean_abs),
            heading_drift_rad: heading_drift(trace),
        }
    }
}

/// The summary as pretty JSON (non-finite numbers become null).
pub fn summary_json(s: &Summary) -> String {
    serde_json::to_string_pretty(s).expect("a summary is plain data")
}
