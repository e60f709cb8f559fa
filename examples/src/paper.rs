//! `trot paper`: the whole of the paper's section 6, its runs in parallel on every core, the
//! figures named after the paper's and report.md with the claims measured.

use std::fmt::Write as _;
use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use controller::ControllerKind;
use indicatif::{ProgressBar, ProgressStyle};

use crate::claims::{self, Claim};
use crate::figures;
use crate::metrics::Summary;
use crate::output::{self, OutputError};
use crate::replay;
use crate::run::{self, Ending, RunResult, SetupError};
use crate::spec::{Ground, Load, Profile, RunSpec, SLOPE_START, SmcOverrides, StateSource};

/// The slope of section 6.4 (degrees): the paper does not give its angle. Ten degrees is a
/// clear climb (0.17 m of rise per metre) that both controllers can walk up with 30 kg on
/// board.
pub const SLOPE_DEG: f64 = 10.0;

/// The paper's sliding-mode parameters (section 6.2), the sweeps' fixed values.
pub const PAPER_SMC: [f64; 4] = [30.0, 1500.0, 30.0, 150.0];

/// Section 6.1's sweeps: name, symbol, figure file, values.
pub const SWEEPS: [(&str, &str, &str, &[f64]); 4] = [
    ("lambda", "λ", "fig05_lambda.png", &[3.0, 30.0, 60.0]),
    ("eta", "η", "fig06_eta.png", &[100.0, 500.0, 1500.0, 5000.0]),
    ("D", "D", "fig07_d.png", &[0.3, 3.0, 30.0, 300.0]),
    ("gamma_1", "γ₁", "fig08_gamma1.png", &[5.0, 50.0, 150.0, 500.0]),
];

/// What section 6.1 says of the height error as each parameter rises: its section, and
/// whether the error falls (`true`) or rises.
pub const SWEEP_TRENDS: [(&str, bool); 4] = [
    ("6.1.1, fig. 5a", true),
    ("6.1.2, fig. 6a", true),
    ("6.1.3, fig. 7a", false),
    ("6.1.4, fig. 8a", true),
];

/// A sweep run: CD+SMC on flat ground without load, the forward speed rising to 0.8 m/s over
/// 2 s, held to 7 s and brought back to 0 by 9 s, 10 s in all; the four parameters at
/// `values` (lambda, eta, D, gamma_1).
pub fn sweep_spec(values: [f64; 4]) -> RunSpec {
    let [lambda, eta, d, gamma1] = values;
    RunSpec {
        name: format!("sweep_lambda{}_eta{}_d{}_gamma{}", lambda, eta, d, gamma1),
        controller: ControllerKind::CentroidalSmc,
        vx: 0.8,
        vy: 0.0,
        profile: Profile::Trapezoid { up: 2.0, down: 7.0, end: 9.0 },
        loads: Vec::new(),
        smc: SmcOverrides {
            lambda: Some(lambda),
            eta: Some(eta),
            d: Some(d),
            gamma1: Some(gamma1),
        },
        duration: 10.0,
        ..RunSpec::default()
    }
}

/// The flat-ground run of section 6.3 (the `trot run` default) with `kind`.
pub fn flat_spec(kind: ControllerKind) -> RunSpec {
    RunSpec { name: format!("flat_{}", kind.name()), controller: kind, ..RunSpec::default() }
}

/// The slope run of section 6.4 with `kind`: a 30 kg load lands at 1 s on the flat run-up and
/// stays; 0.4 m/s forward, 0 lateral; the slope starts 2 m ahead; 16 s.
pub fn slope_spec(kind: ControllerKind) -> RunSpec {
    let duration = 16.0;
    RunSpec {
        name: format!("slope_{}", kind.name()),
        controller: kind,
        ground: Ground::Slope(SLOPE_DEG),
        vx: 0.4,
        vy: 0.0,
        loads: vec![Load { mass: 30.0, t0: 1.0, t1: duration, offset: [0.0; 2] }],
        duration,
        ..RunSpec::default()
    }
}

/// `spec` with the controller given the robot's own estimate (IMU and encoders) instead of the
/// plant's state, named `NAME_kf`.
pub fn on_estimate(spec: RunSpec) -> RunSpec {
    RunSpec { name: format!("{}_kf", spec.name), estimator: StateSource::Estimator, ..spec }
}

/// Every run of the section, each once (the sweeps share their default run), and the
/// flat-ground and slope runs again on the robot's own estimate.
pub fn all_specs() -> Vec<RunSpec> {
    let mut specs: Vec<RunSpec> = Vec::new();
    for (k, _, _, values) in SWEEPS.iter().enumerate().map(|(k, s)| (k, s.0, s.1, s.3)) {
        for &v in values {
            let mut p = PAPER_SMC;
            p[k] = v;
            let spec = sweep_spec(p);
            if !specs.iter().any(|s| s.name == spec.name) {
                specs.push(spec);
            }
        }
    }
    for kind in [ControllerKind::CentroidalSmc, ControllerKind::Vmc] {
        specs.push(flat_spec(kind));
    }
    for kind in [ControllerKind::CentroidalSmc, ControllerKind::Vmc] {
        specs.push(slope_spec(kind));
    }
    for kind in [ControllerKind::CentroidalSmc, ControllerKind::Vmc] {
        specs.push(on_estimate(flat_spec(kind)));
        specs.push(on_estimate(slope_spec(kind)));
    }
    specs
}

/// Runs `specs` on `threads` threads, longest first, advancing `bar` by simulated
/// milliseconds, recording their replays when `replays` holds. Results come back in the order
/// of `specs`.
pub fn run_parallel(
    specs: &[RunSpec],
    threads: usize,
    bar: &ProgressBar,
    replays: bool,
) -> Vec<Result<RunResult, SetupError>> {
    let mut order: Vec<usize> = (0..specs.len()).collect();
    order.sort_by(|&a, &b| specs[b].duration.total_cmp(&specs[a].duration));
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<Result<RunResult, SetupError>>>> =
        Mutex::new((0..specs.len()).map(|_| None).collect());
    std::thread::scope(|scope| {
        for _ in 0..threads.max(1) {
            scope.spawn(|| {
                loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    let Some(&index) = order.get(k) else { break };
                    let spec = &specs[index];
                    let mut reported = 0u64;
                    let result = run::run_recording(spec, replays, |t| {
                        let ms = (t * 1e3) as u64;
                        bar.inc(ms.saturating_sub(reported));
                        reported = ms;
                    });
                    bar.inc(((spec.duration * 1e3) as u64).saturating_sub(reported));
                    let n = done.fetch_add(1, Ordering::Relaxed) + 1;
                    bar.set_message(format!("{n}/{} runs", specs.len()));
                    results.lock().expect("no thread panics holding it")[index] = Some(result);
                }
            });
        }
    });
    results
        .into_inner()
        .expect("no thread panicked")
        .into_iter()
        .map(|r| r.expect("every run ran"))
        .collect()
}

/// A progress bar on stderr over `total_ms` simulated milliseconds.
pub fn progress_bar(total_ms: u64) -> ProgressBar {
    let bar = ProgressBar::new(total_ms);
    bar.set_style(
        ProgressStyle::with_template(
            "{spinner} {elapsed_precise} [{bar:30.cyan/blue}] {percent:>3}% eta {eta} {msg}",
        )
        .expect("a valid template")
        .progress_chars("=> "),
    );
    bar
}

/// What went wrong in `trot paper`.
#[derive(Debug)]
pub enum PaperError {
    /// An output could not be written.
    Output(OutputError),
    /// A run could not be set up.
    Setup(String),
    /// A figure could not be drawn.
    Plot(String),
    /// A run was found in the place of the other controller's run.
    Pair(claims::PairError),
}

impl std::fmt::Display for PaperError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PaperError::Output(e) => e.fmt(f),
            PaperError::Setup(e) => write!(f, "a run could not be set up: {e}"),
            PaperError::Plot(e) => write!(f, "a figure could not be drawn: {e}"),
            PaperError::Pair(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for PaperError {}

impl From<claims::PairError> for PaperError {
    fn from(e: claims::PairError) -> Self {
        PaperError::Pair(e)
    }
}

impl From<OutputError> for PaperError {
    fn from(e: OutputError) -> Self {
        PaperError::Output(e)
    }
}

/// What `trot paper` measured about itself.
#[derive(Clone, Debug)]
pub struct PaperOutcome {
    /// Wall time of the runs (s).
    pub runs_s: f64,
    /// Wall time of the whole command (s).
    pub total_s: f64,
    /// The claims.
    pub claims: Vec<Claim>,
    /// The threads used.
    pub threads: usize,
}

/// `trot paper --out DIR`, with each run's replay in `runs/NAME/` when `replays` holds.
pub fn paper(
    dir: &Path,
    threads: usize,
    quiet: bool,
    replays: bool,
) -> Result<PaperOutcome, PaperError> {
    let start = Instant::now();
    output::prepare_dir(dir)?;
    let runs_dir = dir.join("runs");
    output::prepare_dir(&runs_dir)?;
    let specs = all_specs();
    for s in &specs {
        s.validate().map_err(|e| PaperError::Setup(format!("{}: {e}", s.name)))?;
    }
    let total_ms: u64 = specs.iter().map(|s| (s.duration * 1e3) as u64).sum();
    let bar = if quiet { ProgressBar::hidden() } else { progress_bar(total_ms) };
    bar.set_message(format!("0/{} runs", specs.len()));
    let results = run_parallel(&specs, threads, &bar, replays);
    let runs_s = start.elapsed().as_secs_f64();
    bar.finish_with_message(format!("{} runs in {runs_s:.1} s", specs.len()));
    let mut runs = Vec::new();
    for (spec, r) in specs.iter().zip(results) {
        let r = r.map_err(|e| PaperError::Setup(format!("{}: {e}", spec.name)))?;
        if let Ending::Fell { time, reason } | Ending::Diverged { time, reason } = &r.ending {
            eprintln!("warning: run {} stopped at t = {time:.3} s: {reason}", spec.name);
        }
        let run_dir = runs_dir.join(&spec.name);
        output::prepare_dir(&run_dir)?;
        output::write_run(&run_dir, &r.trace, &Summary::of(&r), 10)?;
        if let Some(recording) = &r.recording {
            replay::write_replay(&run_dir, &r, recording)?;
        }
        runs.push(r);
    }
    let find = |name: &str| runs.iter().find(|r| r.spec.name == name).expect("every spec ran");
    let plot_err = |e: Box<dyn std::error::Error + Send + Sync>| PaperError::Plot(e.to_string());
    let mut sweep_claims = Vec::new();
    for (k, (_, symbol, file, values)) in SWEEPS.iter().enumerate() {
        let sweep: Vec<(f64, &RunResult)> = values
            .iter()
            .map(|&v| {
                let mut p = PAPER_SMC;
                p[k] = v;
                (v, find(&sweep_spec(p).name))
            })
            .collect();
        let others: Vec<String> = ["λ", "η", "D", "γ₁"]
            .iter()
            .zip(PAPER_SMC)
            .enumerate()
            .filter(|(j, _)| *j != k)
            .map(|(_, (s, v))| format!("{s} = {v}"))
            .collect();
        let title = format!(
            "Figure {}: effect of {symbol} on the sliding-mode controller ({})",
            5 + k,
            others.join(", ")
        );
        figures::sweep_figure(&dir.join(file), &title, symbol, &sweep).map_err(plot_err)?;
        let (section, falls) = SWEEP_TRENDS[k];
        sweep_claims.push(claims::sweep_trend(section, symbol, falls, &sweep));
    }
    let flat = claims::Pair::new(find("flat_cd-smc"), find("flat_vmc"))?;
    let slope = claims::Pair::new(find("slope_cd-smc"), find("slope_vmc"))?;
    figures::fig10(&dir.join("fig10_flat.png"), flat.cd_smc(), flat.vmc()).map_err(plot_err)?;
    figures::fig11(&dir.join("fig11_flat_speed.png"), flat.cd_smc(), flat.vmc())
        .map_err(plot_err)?;
    figures::fig13(&dir.join("fig13_slope.png"), slope.cd_smc(), slope.vmc(), SLOPE_DEG)
        .map_err(plot_err)?;
    let mut claims = claims::all(flat, slope);
    claims.extend(sweep_claims);
    let flat_kf = claims::Pair::new(find("flat_cd-smc_kf"), find("flat_vmc_kf"))?;
    let slope_kf = claims::Pair::new(find("slope_cd-smc_kf"), find("slope_vmc_kf"))?;
    figures::fig14(&dir.join("fig14_estimate.png"), flat_kf.cd_smc()).map_err(plot_err)?;
    let estimate_claims = claims::all(flat_kf, slope_kf);
    let total_s = start.elapsed().as_secs_f64();
    let report = report(&runs, &claims, &estimate_claims, runs_s, total_s, threads);
    output::write(&dir.join("report.md"), &report)?;
    Ok(PaperOutcome { runs_s, total_s, claims, threads })
}

fn opt(x: Option<f64>, scale: f64, decimals: usize) -> String {
    x.map_or("-".into(), |x| format!("{:.*}", decimals, x * scale))
}

/// report.md.
pub fn report(
    runs: &[RunResult],
    claims: &[Claim],
    estimate_claims: &[Claim],
    runs_s: f64,
    total_s: f64,
    threads: usize,
) -> String {
    let flat = flat_spec(ControllerKind::CentroidalSmc);
    let p = flat.params().expect("the paper's vehicle has parameters");
    let model = flat.robot.model().expect("the paper's vehicle loads");
    let half_base = closed_loop::hip_half_base(&flat.robot, &model).expect("the vehicle has legs");
    let load = flat.robot.top_face.load_size();
    let mut out = String::new();
    let simulated: f64 = runs.iter().map(|r| r.trace.last().map_or(0.0, |s| s.t)).sum();
    let _ = writeln!(out, "# The paper's section 6, reproduced\n");
    let _ = writeln!(
        out,
        "Written by `trot paper`: {} runs, {simulated:.0} s simulated in {runs_s:.1} s of wall time on {threads} threads \
         ({total_s:.1} s with the figures and this report). Every number below is computed from the runs' traces; `runs/NAME/` \
         holds each run's `summary.json` and `trace.csv` (at 100 Hz){}.\n",
        runs.len(),
        if runs.iter().any(|r| r.recording.is_some()) {
            ", and its replay: open `replay.html` in a browser (the metrics table links each)"
        } else {
            ""
        }
    );
    let _ = writeln!(out, "## The paper's claims, measured\n");
    for c in claims {
        let _ = writeln!(out, "{}", c.line());
    }
    let _ = writeln!(out, "\n## The same claims on the robot's own estimate\n");
    let _ = writeln!(
        out,
        "The paper's simulation gave its controller the true state. Here the flat-ground and slope runs are repeated with the \
         controller given the robot's own estimate (`--estimator kf`): an attitude filter and a linear Kalman filter on leg \
         kinematics, fed by the plant's IMU (ADIS16448 noise and bias random walk, 1 kHz) and joint encoders (16 bits). \
         [`fig14_estimate.png`](fig14_estimate.png) shows the estimate against the truth in the flat-ground run of CD+SMC.\n"
    );
    for c in estimate_claims {
        let _ = writeln!(out, "{}", c.line());
    }
    let _ = writeln!(out, "\n## Figures\n");
    for (file, what) in [
        ("fig05_lambda.png", "section 6.1.1: height and estimated weight for λ = 3, 30, 60"),
        ("fig06_eta.png", "section 6.1.2: η = 100, 500, 1500, 5000"),
        ("fig07_d.png", "section 6.1.3: D = 0.3, 3, 30, 300"),
        ("fig08_gamma1.png", "section 6.1.4: γ₁ = 5, 50, 150, 500"),
        (
            "fig10_flat.png",
            "section 6.3: height of both controllers and CD+SMC's weight estimate with the 60 kg load",
        ),
        (
            "fig11_flat_speed.png",
            "section 6.3: load-torso forces (mean |F| over each gait period) and speed errors (running means of |error|)",
        ),
        (
            "fig13_slope.png",
            "section 6.4: height, forward and lateral speed, lateral and forward errors and weight estimate on the slope",
        ),
        (
            "fig14_estimate.png",
            "ours: the flat-ground run of CD+SMC on the robot's own estimate, height and forward speed against the truth",
        ),
    ] {
        let _ = writeln!(out, "- [`{file}`]({file}): {what}");
    }
    let _ = writeln!(
        out,
        "\nFigures 9 and 12 of the paper are snapshots of the animation; there is no counterpart here.\n"
    );
    let _ = writeln!(out, "## Metrics\n");
    let _ = writeln!(
        out,
        "Errors are measured from t = 1 s on (the first second is the start-up transient: the vehicle goes from standing to \
         trotting and the mass estimate leaves its initial {:.0} kg). Settle: the time after each load change until the estimate \
         stays within 10 % of the true mass (vehicle + load on it); `never` if it does not, `-` without load changes. The \
         realtime factors are per run, with the runs sharing the cores.\n",
        p.smc.initial_mass
    );
    let _ = writeln!(
        out,
        "| run | controller | λ, η, D, γ₁ | ended | height RMS (mm) | height max (mm) | vx mean abs (m/s) | vy mean abs (m/s) | mass est / true at end (kg) | settle (s) | realtime × | tick median (µs) |"
    );
    let _ = writeln!(out, "|---|---|---|---|---:|---:|---:|---:|---:|---|---:|---:|");
    for r in runs {
        let s = Summary::of(r);
        let settle: Vec<String> = s
            .mass_est_settle_s
            .iter()
            .map(|x| x.map_or("never".into(), |x| format!("{x:.2}")))
            .collect();
        let ended = match &r.ending {
            Ending::Completed => format!("{:.0} s", s.duration_s),
            Ending::Fell { time, .. } => format!("fell at {time:.2} s"),
            Ending::Diverged { time, .. } => format!("diverged at {time:.2} s"),
        };
        let smc = match r.spec.controller {
            ControllerKind::CentroidalSmc => {
                format!("{}, {}, {}, {}", s.smc.lambda, s.smc.eta, s.smc.d, s.smc.gamma1)
            }
            ControllerKind::Vmc => "-".into(),
        };
        let _ = writeln!(
            out,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {:.0} / {:.0} | {} | {:.0} | {:.1} |",
            match r.recording {
                // Linked to its replay, beside report.md in runs/NAME/.
                Some(_) => format!("[{0}](runs/{0}/{1})", r.spec.name, replay::PAGE_FILE),
                None => r.spec.name.clone(),
            },
            r.spec.controller.label(),
            smc,
            ended,
            opt(s.height_rms_err_m, 1e3, 1),
            opt(s.height_max_abs_err_m, 1e3, 1),
            opt(s.vx_mean_abs_err, 1.0, 3),
            opt(s.vy_mean_abs_err, 1.0, 3),
            s.mass_est_final_kg,
            s.mass_true_final_kg,
            if settle.is_empty() { "-".into() } else { settle.join(", ") },
            s.realtime_factor,
            s.controller_tick_us_median
        );
    }
    let _ = writeln!(out, "\n## Scenarios and parameters\n");
    let _ = writeln!(
        out,
        "- **Vehicle and plant**: the paper's vehicle (`models/vehicle.urdf`, 150 kg torso, 210 kg in all) in `sim`, the plant \
         with compliant ground contact (see `sim/README.md`), 1 ms control period, two 0.5 ms sub-steps. The controller gets the \
         plant's state (base pose and twist, joint positions and rates; no contact flags: it trusts its gait schedule) and the \
         terrain as the plane through the ground below its front and rear hips."
    );
    let _ = writeln!(
        out,
        "- **Loads**: a {:.1} x {:.1} x {:.1} m box released {:.1} m above the torso's top face so that it lands at the time given, \
         and lifted off straight up at 1 m/s at its lift-off time (removed 0.5 s later). The true mass is the vehicle's plus the \
         load's while the load rests on the torso (touching it; hops of less than 0.15 s at the trot's footfalls bridged).",
        load[0],
        load[1],
        load[2],
        closed_loop::loads::DROP_HEIGHT
    );
    let _ = writeln!(
        out,
        "- **Sweeps (6.1, figures 5-8)**: CD+SMC on flat ground without load; the forward speed command rises from 0 to 0.8 m/s \
         over 0-2 s, is held to 7 s and falls back to 0 by 9 s (the paper's \"increases first and then remains the same and \
         finally decreases\"), lateral 0, height 0.687 m, 10 s. One parameter takes each of its values, the others the paper's \
         λ = 30, η = 1500, D = 30, γ₁ = 150. The vehicle starts standing at the desired height with the estimate at the torso's \
         150 kg, so the start-up transient is the estimate rising to the whole vehicle's mass."
    );
    let _ = writeln!(
        out,
        "- **Flat ground (6.3, figures 10-11)**: 0.8 m/s forward and -0.2 m/s lateral from the start, height 0.687 m, a 60 kg load \
         lands at 5 s and leaves at 8 s, 12 s; CD+SMC and VMC."
    );
    let _ = writeln!(
        out,
        "- **Slope (6.4, figure 13)**: the paper gives no angle; we take {SLOPE_DEG} degrees, rising {SLOPE_START} m ahead of the \
         torso's start (a flat run-up). A 30 kg load lands at 1 s, on the flat, and stays; 0.4 m/s forward, 0 lateral, height \
         0.687 m along the slope's normal, 16 s. \"On the slope\" means the torso centre at least {:.3} m past the slope's foot \
         (all four feet on it). Crossing the foot of the slope the controllers hold their height above the plane through their \
         footholds, which there lies above the ground directly below the torso: the height plot (measured from that ground) \
         bulges by a few centimetres for about two seconds, and the slope runs' height RMS includes it.",
        half_base + claims::ON_SLOPE
    );
    let _ = writeln!(
        out,
        "- **Controller parameters** (`Params::for_robot` on the vehicle's description, read at run time): sliding mode λ = {}, η = {}, D = {}, γ₁ = {} \
         (boundary layer φ = D/η = {:.4} m/s), initial estimate {} kg, estimate range {:?} kg; gait period {} s, duty {}; swing \
         height {} m; torso gains roll {:?}, pitch {:?}, forward {}, lateral {}, yaw rate {}; VMC nominal mass {} kg, height \
         spring-damper {:?}, forward and lateral dampers {} and {} N s/m.",
        p.smc.lambda,
        p.smc.eta,
        p.smc.disturbance_bound,
        p.smc.gamma,
        p.smc.disturbance_bound / p.smc.eta,
        p.smc.initial_mass,
        p.smc.mass_range,
        p.gait.period,
        p.gait.duty,
        p.swing.height,
        p.torso.roll,
        p.torso.pitch,
        p.torso.forward,
        p.torso.lateral,
        p.torso.yaw_rate,
        p.vmc.nominal_mass,
        p.vmc.height,
        p.vmc.forward,
        p.vmc.lateral
    );
    let _ = writeln!(
        out,
        "- **Measured quantities**: height is the torso centre's distance to the terrain beneath it along the terrain's normal \
         (vertical on flat ground), as the controller's desired height is defined; speeds are the torso centre's, in its heading \
         frame along the terrain (the yaw-aligned frame on flat ground)."
    );
    let _ = writeln!(
        out,
        "- **Thresholds of the claims**: \"sags\" at least {:.0} mm below the desired height on average, \"does not\" within {:.0} mm; \
         \"follows\" within {:.0} % on average in each settled window and settled after every change; \"about 33 % slower\" a \
         shortfall of {:.0}-{:.0} %, \"near the command\" within {:.0} %. A sweep trend holds when the RMS height error moves \
         the paper's way at every step, and holds in part when only its ends do.",
        1e3 * claims::SAG_MIN,
        1e3 * claims::HOLD_MAX,
        100.0 * claims::FOLLOW_BAND,
        100.0 * claims::SLOW_RANGE[0],
        100.0 * claims::SLOW_RANGE[1],
        100.0 * claims::NEAR_COMMAND
    );
    out
}
