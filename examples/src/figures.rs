//! The figures: a run's height, mass and speed plots, and the paper's figures 5-8, 10, 11
//! and 13, and figure 14 (ours): the estimate against the truth.

use std::path::Path;

use crate::plot::{
    self, DESIRED, Figure, LegendAt, Panel, SWEEP, Series, colour, load_spans, moving_mean, points,
    running_mean,
};
use crate::run::{RunResult, Sample};
use crate::spec::{SLOPE_START, TRANSIENT};

/// One point every this many samples (5 ms at the 1 kHz control rate).
const EVERY: usize = 5;

type PlotError = Box<dyn std::error::Error + Send + Sync>;

/// A quantity read off a sample.
type Metric = fn(&Sample) -> f64;

/// A shared legend label for the run: "CD+SMC" or "VMC".
fn name(r: &RunResult) -> &'static str {
    r.spec.controller.label()
}

fn height_panel(title: &str, runs: &[&RunResult]) -> Panel {
    let mut p = Panel::new(title, "torso height above ground (m)")
        .min_span(0.03)
        .shaded(load_spans(&runs[0].trace));
    for r in runs {
        p = p.with(Series::solid(
            name(r),
            colour(r.spec.controller),
            points(&r.trace, EVERY, |s| s.z),
        ));
    }
    p.with(Series::dashed("desired", DESIRED, points(&runs[0].trace, EVERY, |s| s.z_des)))
        .legend(LegendAt::LowerRight)
}

fn mass_panel(title: &str, r: &RunResult, references: bool) -> Panel {
    let mut p = Panel::new(title, "mass (kg)")
        .min_span(40.0)
        .shaded(load_spans(&r.trace))
        .with(Series::solid(
            format!("{} estimate", name(r)),
            colour(r.spec.controller),
            points(&r.trace, EVERY, |s| s.mass_est),
        ))
        .with(Series::dashed(
            "true: vehicle + load on it",
            DESIRED,
            points(&r.trace, EVERY, |s| s.mass_true),
        ));
    if references {
        let torso = r.torso_mass;
        let vehicle = r.vehicle_mass;
        let torso_load = points(&r.trace, EVERY, |s| torso + (s.mass_true - vehicle));
        p = p.with(Series::dotted("torso + load (legs left out)", plot::REFERENCE, torso_load));
    }
    p.legend(LegendAt::UpperLeft)
}

/// When the run reached the slope: the front feet at its foot, and all four feet on it.
fn slope_marks(r: &RunResult) -> Vec<(f64, String, plot::RGBColor)> {
    if !matches!(r.spec.ground, crate::spec::Ground::Slope(_)) {
        return Vec::new();
    }
    let first = |x: f64| r.trace.iter().find(|s| s.x >= x).map(|s| s.t);
    let mut marks = Vec::new();
    if let Some(t) = first(SLOPE_START - r.hip_half_base) {
        marks.push((t, "front feet reach the slope".to_string(), plot::REFERENCE));
    }
    if let Some(t) = first(crate::claims::on_slope(r)) {
        marks.push((t, "all four feet on the slope".to_string(), plot::DESIRED));
    }
    marks
}

fn with_marks(mut p: Panel, marks: &[(f64, String, plot::RGBColor)]) -> Panel {
    for (t, label, c) in marks {
        p = p.marker(*t, label.clone(), *c);
    }
    p
}

/// height.png, mass.png and speed.png of one run.
pub fn run_figures(r: &RunResult, dir: &Path) -> Result<(), PlotError> {
    let size = (1300, 480);
    let c = colour(r.spec.controller);
    let subtitle = format!(
        "{} on {}, {:.2} m/s forward, {:.2} m/s lateral",
        name(r),
        match &r.spec.ground {
            crate::spec::Ground::Flat => "flat ground".to_string(),
            crate::spec::Ground::Slope(deg) =>
                format!("a {deg} degree slope after a {SLOPE_START} m run-up"),
            crate::spec::Ground::Steps(steps) => {
                let each: Vec<String> =
                    steps.iter().map(|s| format!("{} m at x = {} m", s.height, s.x)).collect();
                format!("steps of {}", each.join(", "))
            }
            crate::spec::Ground::Rough(amplitude) =>
                format!("rough ground of {amplitude} m after a {SLOPE_START} m run-up"),
        },
        r.spec.vx,
        r.spec.vy
    );
    let e = crate::metrics::errors(&r.trace, TRANSIENT, f64::INFINITY);
    let height_title = match e {
        Some(e) => format!(
            "Height: RMS error {:.1} mm, largest {:.1} mm (from t = 1 s)",
            1e3 * e.height_rms,
            1e3 * e.height_max_abs
        ),
        None => "Height".to_string(),
    };
    let marks = slope_marks(r);
    Figure {
        title: format!("Torso height: {subtitle}"),
        panels: vec![with_marks(height_panel(&height_title, &[r]), &marks)],
        columns: 1,
        panel_size: size,
    }
    .save(&dir.join("height.png"))?;
    let settle: Vec<String> = crate::metrics::settle_times(&r.trace, &r.spec.load_changes())
        .iter()
        .zip(r.spec.load_changes())
        .map(|(s, t)| match s {
            Some(s) => format!("{s:.2} s after {t:.1} s"),
            None => format!("never after {t:.1} s"),
        })
        .collect();
    let mass_title = if settle.is_empty() {
        "Estimated and true mass".to_string()
    } else {
        format!("Estimated and true mass: within 10 % to stay {}", settle.join(", "))
    };
    Figure {
        title: format!("Mass estimate: {subtitle}"),
        panels: vec![with_marks(mass_panel(&mass_title, r, true), &marks)],
        columns: 1,
        panel_size: size,
    }
    .save(&dir.join("mass.png"))?;
    let shade = load_spans(&r.trace);
    let forward = Panel::new("Forward speed (heading frame)", "speed (m/s)")
        .min_span(0.2)
        .shaded(shade.clone())
        .with(Series::solid(name(r), c, points(&r.trace, EVERY, |s| s.vx)))
        .with(Series::dashed("commanded", DESIRED, points(&r.trace, EVERY, |s| s.vx_des)))
        .legend(LegendAt::LowerRight);
    let forward = with_marks(forward, &marks);
    let lateral = Panel::new("Lateral speed (heading frame, + to the left)", "speed (m/s)")
        .min_span(0.2)
        .shaded(shade.clone())
        .with(Series::solid(name(r), c, points(&r.trace, EVERY, |s| s.vy)))
        .with(Series::dashed("commanded", DESIRED, points(&r.trace, EVERY, |s| s.vy_des)))
        .legend(LegendAt::LowerRight);
    let error_title = match e {
        Some(e) => format!(
            "Mean absolute speed errors since t = {TRANSIENT:.0} s: forward {:.3} m/s, lateral {:.3} m/s at the end",
            e.vx_mean_abs, e.vy_mean_abs
        ),
        None => format!("Mean absolute speed errors since t = {TRANSIENT:.0} s"),
    };
    let errors = Panel::new(error_title, "mean |error| (m/s)")
        .min_span(0.02)
        .shaded(shade)
        .with(Series::solid(
            "forward",
            c,
            running_mean(&r.trace, TRANSIENT, EVERY, |s| (s.vx - s.vx_des).abs()),
        ))
        .with(Series::dashed(
            "lateral",
            c,
            running_mean(&r.trace, TRANSIENT, EVERY, |s| (s.vy - s.vy_des).abs()),
        ));
    Figure {
        title: format!("Speeds and their errors: {subtitle}"),
        panels: vec![forward, lateral, errors],
        columns: 1,
        panel_size: (1300, 400),
    }
    .save(&dir.join("speed.png"))
}

/// Figures 5-8: the height and estimated weight for each value of one parameter.
pub fn sweep_figure(
    path: &Path,
    title: &str,
    symbol: &str,
    runs: &[(f64, &RunResult)],
) -> Result<(), PlotError> {
    let mut height = Panel::new("(a) Height of the vehicle", "torso height above ground (m)")
        .min_span(0.02)
        .legend(LegendAt::LowerRight);
    let mut mass = Panel::new("(b) Estimated weight", "estimated mass (kg)")
        .min_span(40.0)
        .legend(LegendAt::LowerRight);
    for (k, (value, r)) in runs.iter().enumerate() {
        let c = SWEEP[k % SWEEP.len()];
        let label = format!("{symbol} = {}", trim(*value));
        // The first drawn widest, so that a line hidden under a later one still shows.
        let width = (runs.len() - k + 1).clamp(2, 4) as u32;
        let line = |points| Series { width, ..Series::solid(label.clone(), c, points) };
        height = height.with(line(points(&r.trace, EVERY, |s| s.z)));
        mass = mass.with(line(points(&r.trace, EVERY, |s| s.mass_est)));
    }
    if let Some((_, r)) = runs.first() {
        height =
            height.with(Series::dashed("desired", DESIRED, points(&r.trace, EVERY, |s| s.z_des)));
        mass = mass.with(Series::dashed(
            "true: whole vehicle",
            DESIRED,
            points(&r.trace, EVERY, |s| s.mass_true),
        ));
    }
    Figure { title: title.into(), panels: vec![height, mass], columns: 1, panel_size: (1300, 470) }
        .save(path)
}

fn trim(x: f64) -> String {
    let s = format!("{x}");
    s.strip_suffix(".0").map(str::to_string).unwrap_or(s)
}

/// Figure 10: height of both controllers and CD+SMC's weight estimate, on flat ground.
pub fn fig10(path: &Path, cd: &RunResult, vmc: &RunResult) -> Result<(), PlotError> {
    let height = height_panel("(a) Height of the vehicle", &[cd, vmc]);
    let vmc_mass = points(&vmc.trace, EVERY, |s| s.mass_est);
    let mass = mass_panel("(b) Estimated weight of the adaptive sliding-mode controller", cd, true)
        .with(Series::dotted("VMC's fixed nominal mass", colour(vmc.spec.controller), vmc_mass));
    Figure {
        title: "Figure 10: trotting on flat ground with a 60 kg load (0.8 m/s forward, -0.2 m/s lateral)".into(),
        panels: vec![height, mass],
        columns: 1,
        panel_size: (1300, 470),
    }
    .save(path)
}

/// Figure 11: the load-torso forces (means of absolute values over one gait period) and the
/// speed errors (running means of absolute values), on flat ground.
pub fn fig11(path: &Path, cd: &RunResult, vmc: &RunResult) -> Result<(), PlotError> {
    let end = cd.trace.last().map_or(1.0, |s| s.t).max(vmc.trace.last().map_or(1.0, |s| s.t));
    let period = cd.params.gait.period;
    let (landing, lift) =
        cd.spec.loads_in_order().first().map_or((0.0, end), |l| (l.t0, l.t1.min(end)));
    let mut panels = Vec::new();
    let forces: [(&str, usize); 2] =
        [("(a) Load on the torso, forward force", 0), ("(b) Load on the torso, lateral force", 1)];
    for (title, axis) in forces {
        let mut p =
            Panel::new(format!("{title}: mean |F| over the last {period} s"), "mean |force| (N)")
                .shaded(load_spans(&cd.trace))
                .min_span(20.0);
        for r in [cd, vmc] {
            let mean = crate::metrics::mean_over(&r.trace, landing, lift, |s| s.load_f[axis].abs())
                .unwrap_or(0.0);
            let label = format!("{} (mean {mean:.0} N with the load on)", name(r));
            p = p.with(Series::solid(
                label,
                colour(r.spec.controller),
                moving_mean(&r.trace, period, EVERY, |s| s.load_f[axis].abs()),
            ));
        }
        panels.push(p.x_range(0.0, end));
    }
    let speeds: [(&str, Metric); 2] = [
        ("(c) Forward speed: mean |error| since t = 1 s", |s| (s.vx - s.vx_des).abs()),
        ("(d) Lateral speed: mean |error| since t = 1 s", |s| (s.vy - s.vy_des).abs()),
    ];
    for (title, f) in speeds {
        let mut p =
            Panel::new(title, "mean |error| (m/s)").shaded(load_spans(&cd.trace)).min_span(0.02);
        for r in [cd, vmc] {
            let line = running_mean(&r.trace, TRANSIENT, EVERY, f);
            let last = line.last().map_or(0.0, |p| p.1);
            p = p.with(Series::solid(
                format!("{} ({last:.3} m/s over the run)", name(r)),
                colour(r.spec.controller),
                line,
            ));
        }
        panels.push(p.x_range(0.0, end));
    }
    Figure {
        title: "Figure 11: load-torso forces and speed errors on flat ground (means of absolute values)".into(),
        panels,
        columns: 2,
        panel_size: (900, 470),
    }
    .save(path)
}

/// Figure 13: climbing the slope with a 30 kg load.
pub fn fig13(path: &Path, cd: &RunResult, vmc: &RunResult, degrees: f64) -> Result<(), PlotError> {
    let on_slope =
        |r: &RunResult| r.trace.iter().find(|s| s.x >= crate::claims::on_slope(r)).map(|s| s.t);
    let mark = |mut p: Panel| {
        for r in [cd, vmc] {
            if let Some(t) = on_slope(r) {
                p = p.marker(
                    t,
                    format!("{}: all four feet on the slope", name(r)),
                    colour(r.spec.controller),
                );
            }
        }
        p
    };
    let height =
        mark(height_panel("(a) Height of the vehicle (along the slope's normal)", &[cd, vmc]));
    let mut forward = Panel::new("(b) Forward speed (along the ground)", "speed (m/s)")
        .min_span(0.2)
        .shaded(load_spans(&cd.trace));
    let mut lateral =
        Panel::new("(c) Lateral speed", "speed (m/s)").min_span(0.2).shaded(load_spans(&cd.trace));
    let mut lateral_err =
        Panel::new("(d) Lateral speed: mean |error| since t = 1 s", "mean |error| (m/s)")
            .min_span(0.02)
            .shaded(load_spans(&cd.trace));
    for r in [cd, vmc] {
        let c = colour(r.spec.controller);
        forward = forward.with(Series::solid(name(r), c, points(&r.trace, EVERY, |s| s.vx)));
        lateral = lateral.with(Series::solid(name(r), c, points(&r.trace, EVERY, |s| s.vy)));
        lateral_err = lateral_err.with(Series::solid(
            name(r),
            c,
            running_mean(&r.trace, TRANSIENT, EVERY, |s| (s.vy - s.vy_des).abs()),
        ));
    }
    forward = mark(
        forward
            .with(Series::dashed("commanded", DESIRED, points(&cd.trace, EVERY, |s| s.vx_des)))
            .legend(LegendAt::LowerLeft),
    );
    lateral = lateral
        .with(Series::dashed("commanded", DESIRED, points(&cd.trace, EVERY, |s| s.vy_des)))
        .legend(LegendAt::LowerRight);
    let mass = mark(mass_panel("(e) Estimated weight", cd, true));
    let mut forward_err =
        Panel::new("(f) Forward speed: mean |error| since t = 1 s", "mean |error| (m/s)")
            .min_span(0.02)
            .shaded(load_spans(&cd.trace));
    for r in [cd, vmc] {
        let line = running_mean(&r.trace, TRANSIENT, EVERY, |s| (s.vx - s.vx_des).abs());
        forward_err = forward_err.with(Series::solid(name(r), colour(r.spec.controller), line));
    }
    let forward_err = mark(forward_err.legend(LegendAt::UpperLeft));
    Figure {
        title: format!("Figure 13: climbing a {degrees} degree slope with a 30 kg load at 0.4 m/s"),
        panels: vec![height, forward, lateral, lateral_err, mass, forward_err],
        columns: 2,
        panel_size: (900, 470),
    }
    .save(path)
}

/// Figure 14 (ours): the robot's own estimate against the truth in the flat-ground run of
/// CD+SMC on the estimator: height and forward speed, true and estimated, and their errors.
pub fn fig14(path: &Path, cd: &RunResult) -> Result<(), PlotError> {
    let end = cd.trace.last().map_or(1.0, |s| s.t);
    let blue = colour(cd.spec.controller);
    let height = Panel::new("(a) Height: true and estimated", "height (m)")
        .shaded(load_spans(&cd.trace))
        .with(Series::solid("true", blue, points(&cd.trace, EVERY, |s| s.z)))
        .with(Series::dashed("estimated", DESIRED, points(&cd.trace, EVERY, |s| s.est.z)))
        .min_span(0.02)
        .x_range(0.0, end);
    let speed = Panel::new("(b) Forward speed: true and estimated", "speed (m/s)")
        .shaded(load_spans(&cd.trace))
        .with(Series::solid("true", blue, points(&cd.trace, EVERY, |s| s.vx)))
        .with(Series::dashed("estimated", DESIRED, points(&cd.trace, EVERY, |s| s.est.vx)))
        .min_span(0.2)
        .x_range(0.0, end);
    let errors = Panel::new("(c) Estimate minus truth", "error (m, m/s)")
        .shaded(load_spans(&cd.trace))
        .with(Series::solid("height", blue, points(&cd.trace, EVERY, |s| s.est.z - s.z)))
        .with(Series::dotted(
            "forward speed",
            DESIRED,
            points(&cd.trace, EVERY, |s| s.est.vx - s.vx),
        ))
        .min_span(0.02)
        .x_range(0.0, end);
    Figure {
        title: "Figure 14: the flat-ground run of CD+SMC on its own estimate (IMU and encoders)"
            .into(),
        panels: vec![height, speed, errors],
        columns: 1,
        panel_size: (1300, 400),
    }
    .save(path)
}
