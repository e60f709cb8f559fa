//! `trot`: the paper reproduction's command line. `trot` alone is `trot paper --out out`.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand, ValueEnum};
use controller::{ControllerKind, Gait};
use trot::metrics::Summary;
use trot::run::Ending;
use trot::spec::{
    self, GaitChange, Ground, Load, Push, RunSpec, SmcOverrides, StateSource, TerrainSource,
};

/// Trotting a load-carrying quadruped whose weight changes: the paper's controller (centroidal
/// dynamics with adaptive sliding-mode height control, CD+SMC) against virtual model control
/// (VMC), on the `sim` plant.
///
/// With no command, `trot` runs `trot paper --out out`: the whole of the paper's section 6, its
/// figures and report.md.
#[derive(Parser, Debug)]
#[command(name = "trot", version, about, long_about)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// One run: writes trace.csv, summary.json, height, mass and speed plots, and replay.html
    /// (with replay-data.js beside it: open it in a browser to watch the run) into --out.
    ///
    /// The defaults are the paper's flat-ground experiment (section 6.3): CD+SMC at 0.8 m/s
    /// forward and -0.2 m/s lateral, 0.687 m high, a 60 kg load from 5 s to 8 s, 12 s. The
    /// errors in summary.json are measured from t = 1 s on, leaving out the start-up transient;
    /// the settle times count from each landing and lift-off. Exit status: 0 for a run that
    /// completed or fell (summary.json says which), 2 for bad input, 1 for an output that cannot
    /// be written, 3 for a run that diverged (what it had is written).
    Run(Box<RunArgs>),
    /// The paper's section 6: the parameter sweeps (figures 5-8), the flat-ground load drop
    /// (figures 10-11) and the slope climb (figure 13), with report.md.
    Paper(PaperArgs),
    /// The built-in robots: mass, standing height, legs and gait period.
    Robots,
    /// Prints the description derived from a URDF (JSON), for editing and `--robot FILE`.
    ///
    /// The legs are found from the tree's shape and named by where they sit; the standing
    /// posture comes from inverse kinematics (`models/README.md` gives the rules).
    Describe(DescribeArgs),
}

#[derive(Args, Debug)]
struct DescribeArgs {
    /// A URDF file, or the name of a built-in robot.
    robot: String,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum ControllerArg {
    /// Centroidal dynamics with adaptive sliding-mode height control and mass identification
    /// (the paper's method).
    CdSmc,
    /// Virtual model control with a fixed nominal mass (the paper's baseline).
    Vmc,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum EstimatorArg {
    /// The robot's own kinematic-inertial estimator, from its IMU and joint encoders.
    Kf,
    /// The plant's true state (with --noise), as the paper's simulation had it.
    Truth,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum TerrainEstimateArg {
    /// The plant's ground, as a map: the plane through it below the front and rear hips.
    Map,
    /// The plane through the feet's last footholds in the robot's own estimate (needs
    /// --estimator kf).
    Footholds,
}

#[derive(Args, Debug)]
struct RunArgs {
    /// The robot: a built-in one (`trot robots` lists them), a URDF file (described on the
    /// fly, as `trot describe` prints it) or a description file (.json).
    #[arg(long, default_value = "vehicle", value_name = "NAME|PATH")]
    robot: String,
    /// The controller.
    #[arg(long, value_enum, default_value = "cd-smc")]
    controller: ControllerArg,
    /// The ground: `flat`; `slope:DEG`, a slope rising at DEG degrees (negative: falling; at
    /// most 30 either way) that starts 2 m ahead of the torso's start, after a flat run-up;
    /// `steps:H@X`, a step H m high (up to 0.5) across the path at x = X m, repeatable for a
    /// staircase; or `rough:AMP`, from 2 m ahead a rough field of bumps up to AMP m (up to 0.2)
    /// either way in 0.5 m cells, drawn from --seed. Default: flat.
    #[arg(long, value_parser = spec::parse_ground, value_name = "flat|slope:DEG|steps:H@X|rough:AMP")]
    terrain: Vec<Ground>,
    /// Forward speed command in the heading frame, along the ground (m/s, -2 to 2).
    #[arg(long, default_value_t = 0.8, allow_negative_numbers = true)]
    vx: f64,
    /// Lateral speed command (m/s, positive to the left, -1 to 1).
    #[arg(long, default_value_t = -0.2, allow_negative_numbers = true)]
    vy: f64,
    /// The gait: trot (the paper's), walk (four beats, three feet down: slow heavy carrying),
    /// pace (the legs of one side together), bound (front pair, back pair) or stand.
    #[arg(long, default_value = "trot", value_parser = spec::parse_gait, value_name = "GAIT")]
    gait: Gait,
    /// From T s on, gait GAIT (as --gait): the swings in progress end, then the new gait
    /// starts with all four feet down. Repeatable, in time order.
    #[arg(long = "gait-change", value_name = "GAIT@T", value_parser = spec::parse_gait_change)]
    gait_changes: Vec<GaitChange>,
    /// Yaw rate command about the terrain's normal (rad/s, positive counter-clockwise seen from
    /// above, -2 to 2). With 0 the robot holds its starting heading.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true, value_name = "RAD_PER_S")]
    yaw_rate: f64,
    /// Desired torso height above the ground, along its normal (m, 0.65 to 1.05 times the
    /// robot's standing height). Default: the robot's standing height (the vehicle's 0.687).
    #[arg(long, allow_negative_numbers = true)]
    height: Option<f64>,
    /// A load of KG kilograms (up to 1.5 times the robot's mass) that lands on the torso at T0 s
    /// and is lifted off at T1 s; a T1 past the end of the run means it stays. With :DX,DY its
    /// centre lands DX m forward and DY m left of the top face's centre (on the face).
    /// Repeatable; loads may not overlap. Default: none, except on the paper's vehicle, 60@5-8 (when the run lasts
    /// past 5 s). `--no-load` runs without.
    #[arg(long = "load", value_name = "KG@T0-T1[:DX,DY]", value_parser = spec::parse_load, allow_hyphen_values = true)]
    loads: Vec<Load>,
    /// No load at all (instead of the vehicle's default 60 kg from 5 s to 8 s).
    #[arg(long, conflicts_with = "loads")]
    no_load: bool,
    /// A lateral push of NEWTONS (world y: positive to the robot's left at the start, at most
    /// 1.5 times its weight either way) on the torso's origin from T0 s to T1 s. Repeatable.
    #[arg(long = "push", value_name = "NEWTONS@T0-T1", value_parser = spec::parse_push, allow_hyphen_values = true)]
    pushes: Vec<Push>,
    /// Sliding-surface slope lambda of eq. 36 (1/s, positive). Default: the robot's (the
    /// paper's 30 on its vehicle).
    #[arg(long, allow_negative_numbers = true)]
    lambda: Option<f64>,
    /// Switching gain eta of eq. 38 (N s/m, positive). Default: the robot's (the paper's 1500).
    #[arg(long, allow_negative_numbers = true)]
    eta: Option<f64>,
    /// Disturbance bound D (N, positive); the boundary layer is D / eta. Default: the robot's
    /// (the paper's 30).
    #[arg(long, allow_negative_numbers = true)]
    d: Option<f64>,
    /// Adaptation gain gamma_1 of eq. 39 (0 or more; 0 freezes the mass estimate). Default: the
    /// robot's (the paper's 150).
    #[arg(long, allow_negative_numbers = true)]
    gamma1: Option<f64>,
    /// Simulated time (s, more than 0, at most 600).
    #[arg(long, default_value_t = 12.0, allow_negative_numbers = true)]
    duration: f64,
    /// Seed of the sensor noise (with --noise); the same seed gives the same run.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Sensor noise scale (0 to 10): 0 is a perfect state estimate; 1 adds 1 mm and 1 mrad on the
    /// base pose, 5 mm/s and 5 mrad/s on its twist, 0.5 mrad and 5 mrad/s on the joints.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    noise: f64,
    /// Where the controller's state comes from.
    #[arg(long, value_enum, default_value_t = EstimatorArg::Kf)]
    estimator: EstimatorArg,
    /// Where the controller's terrain comes from.
    #[arg(long, value_enum, default_value_t = TerrainEstimateArg::Map)]
    terrain_estimate: TerrainEstimateArg,
    /// The IMU's noise densities and bias random walks, in multiples of the plant's defaults
    /// (0 to 10; see sim/README.md).
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    imu_noise: f64,
    /// The sensors' delay in control periods (1 ms each; 0 to 100): the controller sees the
    /// measurement this many periods old.
    #[arg(long, default_value_t = 0)]
    delay_ticks: usize,
    /// Stop the run as diverged when the kinetic energy exceeds that of the whole robot and
    /// load moving at this speed (m/s, more than 0, at most 1000).
    #[arg(long, default_value_t = 50.0, allow_negative_numbers = true)]
    divergence_speed: f64,
    /// Write one trace row every N control periods (1 ms each).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..=1000))]
    trace_every: u64,
    /// Skip the PNG plots.
    #[arg(long)]
    no_plots: bool,
    /// Skip the replay (replay.html and replay-data.js, recorded at 100 frames per simulated
    /// second: about 70 kB per simulated second of the vehicle, and the page's 0.64 MB).
    #[arg(long)]
    no_replay: bool,
    /// The output folder (created if missing).
    #[arg(long, default_value = "out/run")]
    out: PathBuf,
}

#[derive(Args, Debug)]
struct PaperArgs {
    /// The output folder (created if missing).
    #[arg(long, default_value = "out")]
    out: PathBuf,
    /// Threads (default: every core).
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..=256))]
    threads: Option<u64>,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
    /// Write each run's replay (replay.html and replay-data.js in runs/NAME/), linked from
    /// report.md. Off by default: the paper's 20 runs' replays take 28 MB.
    #[arg(long)]
    replays: bool,
}

impl RunArgs {
    fn spec(&self) -> Result<RunSpec, spec::SpecError> {
        let defaults = RunSpec::default();
        let robot = spec::robot(&self.robot)?;
        let loads = if self.no_load {
            Vec::new()
        } else if self.loads.is_empty() && robot == defaults.robot {
            // The paper's load on its vehicle, when the run is long enough for it to land.
            defaults.loads.iter().copied().filter(|l| l.t0 < self.duration).collect()
        } else {
            self.loads.clone()
        };
        Ok(RunSpec {
            name: "run".into(),
            height: self.height.unwrap_or(robot.standing_height),
            robot,
            controller: match self.controller {
                ControllerArg::CdSmc => ControllerKind::CentroidalSmc,
                ControllerArg::Vmc => ControllerKind::Vmc,
            },
            ground: Ground::of(&self.terrain)?,
            vx: self.vx,
            vy: self.vy,
            gait: self.gait,
            gait_changes: self.gait_changes.clone(),
            yaw_rate: self.yaw_rate,
            loads,
            pushes: self.pushes.clone(),
            smc: SmcOverrides {
                lambda: self.lambda,
                eta: self.eta,
                d: self.d,
                gamma1: self.gamma1,
            },
            duration: self.duration,
            seed: self.seed,
            noise: self.noise,
            estimator: match self.estimator {
                EstimatorArg::Kf => StateSource::Estimator,
                EstimatorArg::Truth => StateSource::Truth,
            },
            terrain_estimate: match self.terrain_estimate {
                TerrainEstimateArg::Map => TerrainSource::Map,
                TerrainEstimateArg::Footholds => TerrainSource::Footholds,
            },
            imu_noise: self.imu_noise,
            delay_ticks: self.delay_ticks,
            divergence_speed: self.divergence_speed,
            ..defaults
        })
    }
}

fn run_command(args: &RunArgs) -> Result<ExitCode, (String, u8)> {
    let spec = args.spec().map_err(|e| (format!("error: {e}"), 2))?;
    spec.validate().map_err(|e| (format!("error: {e}"), 2))?;
    trot::output::prepare_dir(&args.out).map_err(|e| (format!("error: {e}"), 1))?;
    let bar = trot::paper::progress_bar((spec.duration * 1e3) as u64);
    let mut reported = 0u64;
    let result = trot::run::run_recording(&spec, !args.no_replay, |t| {
        let ms = (t * 1e3) as u64;
        bar.inc(ms.saturating_sub(reported));
        reported = ms;
    })
    .map_err(|e| (format!("error: {e}"), 2))?;
    bar.finish_and_clear();
    let summary = Summary::of(&result);
    trot::output::write_run(&args.out, &result.trace, &summary, args.trace_every as usize)
        .map_err(|e| (format!("error: {e}"), 1))?;
    if let Some(recording) = &result.recording {
        trot::replay::write_replay(&args.out, &result, recording)
            .map_err(|e| (format!("error: {e}"), 1))?;
    }
    if !args.no_plots && result.trace.len() > 1 {
        trot::figures::run_figures(&result, &args.out)
            .map_err(|e| (format!("error: the plots: {e}"), 1))?;
    }
    let code = match &result.ending {
        Ending::Completed => ExitCode::SUCCESS,
        Ending::Fell { time, reason } => {
            eprintln!("the robot fell at t = {time:.3} s: {reason}; the run stopped there");
            ExitCode::SUCCESS
        }
        Ending::Diverged { time, reason } => {
            eprintln!(
                "error: the run diverged at t = {time:.3} s: {reason}; wrote what it had up to then"
            );
            ExitCode::from(3)
        }
    };
    let e = |x: Option<f64>, scale: f64| x.map_or("-".into(), |x| format!("{:.1}", x * scale));
    eprintln!(
        "{} {:.1} s simulated: height RMS error {} mm, mean |vx error| {} mm/s, |vy error| {} mm/s, mass estimate {:.0} kg (true {:.0}); \
         realtime x{:.1}, tick {:.1} us; wrote {}",
        spec.controller.label(),
        summary.duration_s,
        e(summary.height_rms_err_m, 1e3),
        e(summary.vx_mean_abs_err, 1e3),
        e(summary.vy_mean_abs_err, 1e3),
        summary.mass_est_final_kg,
        summary.mass_true_final_kg,
        summary.realtime_factor,
        summary.controller_tick_us_median,
        args.out.display()
    );
    Ok(code)
}

fn paper_command(args: &PaperArgs) -> Result<ExitCode, (String, u8)> {
    let threads = args.threads.map_or_else(
        || std::thread::available_parallelism().map_or(1, usize::from),
        |t| t as usize,
    );
    let outcome = trot::paper::paper(&args.out, threads, args.quiet, args.replays)
        .map_err(|e| (format!("error: {e}"), 1))?;
    for c in &outcome.claims {
        eprintln!("{}", c.line());
    }
    eprintln!(
        "section 6 in {:.1} s ({:.1} s of runs on {} threads); wrote {}",
        outcome.total_s,
        outcome.runs_s,
        outcome.threads,
        args.out.join("report.md").display()
    );
    Ok(ExitCode::SUCCESS)
}

fn robots_command() -> Result<ExitCode, (String, u8)> {
    let table = trot::robots::table().map_err(|e| (format!("error: {e}"), 1))?;
    print!("{table}");
    Ok(ExitCode::SUCCESS)
}

fn describe_command(args: &DescribeArgs) -> Result<ExitCode, (String, u8)> {
    let robot = spec::robot(&args.robot).map_err(|e| (format!("error: {e}"), 2))?;
    println!("{}", robot.to_json());
    Ok(ExitCode::SUCCESS)
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Some(Command::Run(args)) => run_command(args),
        Some(Command::Paper(args)) => paper_command(args),
        Some(Command::Robots) => robots_command(),
        Some(Command::Describe(args)) => describe_command(args),
        None => paper_command(&PaperArgs {
            out: PathBuf::from("out"),
            threads: None,
            quiet: false,
            replays: false,
        }),
    };
    match result {
        Ok(code) => code,
        Err((message, code)) => {
            eprintln!("{message}");
            ExitCode::from(code)
        }
    }
}
