//! A run's replay: `replay.html`, the page that plays the run in a browser with the demo's scene
//! code, and `replay-data.js` beside it, the run's recording.
//!
//! The page is a committed bundle (`examples/replay/replay.js`, built by `npm run build` or
//! `node build.mjs --replay-only` in `wasm/web` from `wasm/web/src/replay.js`, and checked
//! against a fresh build by `npm test`) inlined in a small template, so that `trot` writes it
//! without Node. The data is a classic script setting `window.TROT_REPLAY` (a page opened from
//! the file system cannot `fetch`), then `window.TROT_REPLAY_END`, so that a truncated file is
//! told from a whole one; the template notes an error while the data script runs, the file being
//! truncated or damaged (from the file system, the browser hides which file failed).
//!
//! The recording: the scene as the demo describes it ([`closed_loop::scene::scene`]), and at
//! [`RATE`] the time, every link's and the load's world pose (position in 0.1 mm, quaternion
//! in units of 1e-4, integers), and the series the page plots and `trotReplay.state()` returns,
//! taken from the same samples as trace.csv and rounded by its rule
//! ([`crate::output::rounded`]). Then the events (the loads' landings and lift-offs, the pushes,
//! the gait changes, a fall or a divergence with its reason) and the footholds (each foot's
//! touchdown points on the ground).

use std::fmt::Write as _;
use std::path::Path;

use closed_loop::Rig;
use closed_loop::scene::{self, Area};
use nalgebra::{Matrix4, Rotation3, UnitQuaternion};
use serde_json::{Value, json};
use spatial::Data;

use crate::output::{OutputError, column, rounded, write};
use crate::run::{Ending, RunResult, Sample};

/// Frames recorded per simulated second: enough to watch a trot.
pub const RATE: f64 = 100.0;
/// The page's file name.
pub const PAGE_FILE: &str = "replay.html";
/// The data file's name.
pub const DATA_FILE: &str = "replay-data.js";
/// Poses' units: positions in 0.1 mm, quaternions' components in 1e-4.
pub const POSE_UNIT: f64 = 1e-4;
/// The page's script (three.js, the demo's scene module, uPlot and the replay's code, minified).
const BUNDLE: &str = include_str!("../replay/replay.js");
/// The page around the bundle: `{{TITLE}}` and `{{BUNDLE}}` are filled in.
const TEMPLATE: &str = include_str!("../replay/replay.html");
/// A foot must have been off the ground this long for its touchdown to be a new foothold (s).
const AIR_TIME: f64 = 0.05;
/// Margin around the torso's path where a rough ground is drawn (m).
const GROUND_MARGIN: f64 = 3.0;

/// What a run's replay records while it runs: the poses at its rate and the footholds.
#[derive(Debug)]
pub struct Recorder {
    every: usize,
    links: Vec<usize>,
    feet: Vec<(usize, f64)>,
    data: Data,
    calls: usize,
    /// The plant's time at the last call of [`Recorder::observe`] (s).
    observed: f64,
    contact: Vec<bool>,
    /// When each foot last left the ground (s), while it is off it.
    lifted: Vec<Option<f64>>,
    recording: Recording,
}

/// A run's recording, before the trace's series are added ([`data_js`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Recording {
    /// The scene (`closed_loop::scene::scene`'s JSON).
    pub scene: serde_json::Map<String, Value>,
    /// Frames per simulated second.
    pub rate: f64,
    /// The trace's index of each frame.
    pub indices: Vec<usize>,
    /// Per frame, per link then the load: x, y, z, then the quaternion's x, y, z, w, in units of
    /// [`POSE_UNIT`] (all zeros for a load absent).
    pub poses: Vec<i32>,
    /// Touchdowns: time (s), the foot's index (the description's legs' order), and where on
    /// the ground (m, world).
    pub footholds: Vec<(f64, usize, [f64; 3])>,
}

impl Recorder {
    /// A recorder of `rig`'s robot at [`RATE`] frames per simulated second (at most one per
    /// control period).
    pub fn new(rig: &Rig) -> Self {
        let plant = rig.plant();
        let model = plant.model();
        let every = (1.0 / (RATE * plant.control_period())).round().max(1.0) as usize;
        let feet = rig
            .robot()
            .legs
            .iter()
            .filter_map(|leg| model.frame_index(&leg.foot).ok().map(|k| (k, leg.foot_radius)))
            .collect();
        Self {
            every,
            links: scene::links(model),
            feet,
            data: Data::new(model),
            calls: 0,
            observed: f64::NAN,
            contact: Vec::new(),
            lifted: Vec::new(),
            recording: Recording {
                rate: 1.0 / (every as f64 * plant.control_period()),
                ..Recording::default()
            },
        }
    }

    /// Called after each trace sample is taken (the first at t = 0): records a frame every
    /// so many, and the feet that have just touched down (the plant's true contacts, not the
    /// controller's observation, which a sensor delay makes late). A state that is not finite
    /// (a plant that has failed) is not recorded.
    pub fn observe(&mut self, rig: &Rig) {
        let index = self.calls;
        self.calls += 1;
        let plant = rig.plant();
        let now = plant.time();
        self.observed = now;
        let (points, reports) = (plant.foot_points(), plant.ground_contacts());
        self.contact.resize(self.feet.len(), false);
        self.lifted.resize(self.feet.len(), None);
        let mut landed = Vec::new();
        for i in 0..self.feet.len() {
            let touching =
                points.get(i).and_then(|&k| reports.get(k)).is_some_and(|r| r.in_contact);
            let (was, is) = (self.contact[i], touching);
            if was && !is {
                self.lifted[i] = Some(now);
            } else if !was && is {
                // A bounce shorter than AIR_TIME lands on the same foothold.
                if self.lifted[i].is_none_or(|t| now - t >= AIR_TIME) {
                    landed.push(i);
                }
                self.lifted[i] = None;
            }
            self.contact[i] = is;
        }
        let due = index.is_multiple_of(self.every);
        if (!due && landed.is_empty()) || !finite(rig) {
            return;
        }
        if due {
            self.frame(rig, index);
        } else {
            self.place(rig, |_| {});
        }
        for i in landed {
            let (frame, radius) = self.feet[i];
            let at = self.data.frame_placements()[frame].translation;
            let ground = plant.terrain().height_at(at.x, at.y);
            // The foot's centre is its radius above the ground, or less where it sinks in.
            let z = ground.max(at.z - radius);
            self.recording.footholds.push((now, i, [at.x, at.y, z]));
        }
    }

    /// Records the frame of trace index `index` (the state now).
    fn frame(&mut self, rig: &Rig, index: usize) {
        let mut poses = std::mem::take(&mut self.recording.poses);
        self.place(rig, |h| poses.extend(pose(h)));
        self.recording.poses = poses;
        self.recording.indices.push(index);
    }

    /// The world placements now, each given to `each`; the links' left in the workspace.
    fn place(&mut self, rig: &Rig, each: impl FnMut(Option<Matrix4<f64>>)) {
        scene::placements(rig.plant(), &mut self.data, &self.links, each);
    }

    /// The recording, once the run has stopped with `rig` in its last state and `trace` its
    /// samples: the last sample gets a frame too (if the plant is still in that sample's
    /// state, a finite one), and the scene is described, its rough ground sampled around the
    /// torso's path.
    pub fn finish(mut self, rig: &Rig, trace: &[Sample]) -> Recording {
        let last = self.calls.saturating_sub(1);
        // A plant that failed within a step has moved on from the last sample.
        let unmoved = rig.plant().time() == self.observed;
        if self.recording.indices.last() != Some(&last) && self.calls > 0 && unmoved && finite(rig)
        {
            self.frame(rig, last);
        }
        let start = trace.first().map_or([0.0; 2], |s| [s.x, s.y]);
        let area = trace.iter().fold(
            Area { x_min: start[0], x_max: start[0], y_min: start[1], y_max: start[1] },
            |a, s| Area {
                x_min: a.x_min.min(s.x),
                x_max: a.x_max.max(s.x),
                y_min: a.y_min.min(s.y),
                y_max: a.y_max.max(s.y),
            },
        );
        let area = Area {
            x_min: area.x_min - GROUND_MARGIN,
            x_max: area.x_max + GROUND_MARGIN,
            y_min: area.y_min - GROUND_MARGIN,
            y_max: area.y_max + GROUND_MARGIN,
        };
        self.recording.scene = scene::scene(rig.plant(), rig.robot(), &self.links, area);
        self.recording
    }
}

/// Whether the plant's state (the robot's configuration and velocity, the load's pose) is
/// finite: a plant that has failed may hold NaNs, whose placements mean nothing.
fn finite(rig: &Rig) -> bool {
    let plant = rig.plant();
    let load = plant.load().is_none_or(|l| {
        l.position.iter().chain(l.orientation.coords.iter()).all(|x| x.is_finite())
    });
    plant.q().iter().chain(plant.v()).all(|x| x.is_finite()) && load
}

/// A placement as integers: position, then quaternion (x, y, z, w), in [`POSE_UNIT`].
fn pose(h: Option<Matrix4<f64>>) -> [i32; 7] {
    let Some(h) = h else { return [0; 7] };
    let rotation = Rotation3::from_matrix_unchecked(h.fixed_view::<3, 3>(0, 0).into_owned());
    let q = UnitQuaternion::from_rotation_matrix(&rotation);
    let unit = |x: f64| (x / POSE_UNIT).round() as i32;
    [unit(h[(0, 3)]), unit(h[(1, 3)]), unit(h[(2, 3)]), unit(q.i), unit(q.j), unit(q.k), unit(q.w)]
}

/// The series the page plots and `state()` returns: trace.csv's columns of these names, with
/// its decimals ([`crate::output::TRACE_COLUMNS`]).
pub const SERIES: [&str; 9] =
    ["t", "x", "y", "z", "z_des", "vx", "vx_des", "mass_est", "mass_true"];

/// The events the page marks on its timeline: `{t, kind, label}` (and `t1` for a push).
pub fn events(result: &RunResult) -> Vec<Value> {
    let spec = &result.spec;
    let end = result.trace.last().map_or(0.0, |s| s.t);
    let mut out = Vec::new();
    // Masses to 10 g, without trailing zeros: "60 kg", "0.4 kg".
    let kg = |mass: f64| rounded(mass, 2);
    for load in spec.loads_in_order() {
        if load.t0 <= end {
            let label = format!("{} kg load lands", kg(load.mass));
            out.push(json!({"t": load.t0, "kind": "load-landing", "label": label}));
        }
        if load.t1 <= end {
            let label = format!("{} kg load lifted off", kg(load.mass));
            out.push(json!({"t": load.t1, "kind": "load-lift-off", "label": label}));
        }
    }
    for p in spec.pushes.iter().filter(|p| p.t0 <= end) {
        let label = format!("push of {:.0} N to the {}", p.force.abs(), side(p.force));
        out.push(json!({"t": p.t0, "t1": p.t1, "kind": "push", "label": label}));
    }
    for g in spec.gait_changes.iter().filter(|g| g.time <= end) {
        let label = format!("gait: {}", g.gait.name());
        out.push(json!({"t": g.time, "kind": "gait", "label": label}));
    }
    match &result.ending {
        Ending::Completed => {}
        Ending::Fell { time, reason } => {
            out.push(json!({"t": time, "kind": "fall", "label": format!("fell: {reason}")}));
        }
        Ending::Diverged { time, reason } => {
            let label = format!("diverged: {reason}");
            out.push(json!({"t": time, "kind": "diverged", "label": label}));
        }
    }
    out.sort_by(|a, b| a["t"].as_f64().unwrap_or(0.0).total_cmp(&b["t"].as_f64().unwrap_or(0.0)));
    out
}

/// Which way a lateral push of `force` N goes.
fn side(force: f64) -> &'static str {
    if force >= 0.0 { "left" } else { "right" }
}

/// replay-data.js's text for `result` and its `recording`.
pub fn data_js(result: &RunResult, recording: &Recording) -> String {
    let trace = &result.trace;
    let fell = match &result.ending {
        Ending::Fell { time, .. } => Some(*time),
        _ => None,
    };
    let mut series = serde_json::Map::new();
    for name in SERIES {
        let &(_, decimals, value) = column(name).expect("the series are trace.csv's columns");
        let values: Vec<f64> =
            recording.indices.iter().map(|&k| rounded(value(&trace[k]), decimals)).collect();
        series.insert(name.into(), json!(values));
    }
    let fallen: Vec<u8> = recording
        .indices
        .iter()
        .map(|&k| u8::from(fell.is_some_and(|t| trace[k].t >= t - 1e-9)))
        .collect();
    series.insert("fallen".into(), json!(fallen));
    let footholds: Vec<Value> = recording
        .footholds
        .iter()
        .map(|(t, foot, p)| {
            let mm = |x: f64| rounded(x, 4);
            json!([mm(*t), foot, mm(p[0]), mm(p[1]), mm(p[2])])
        })
        .collect();
    let spec = &result.spec;
    let data = json!({
        "title": format!("{} on {} under {}", spec.robot.name, spec.ground, spec.controller.label()),
        "scene": recording.scene,
        "rate": recording.rate,
        "duration": trace.last().map_or(0.0, |s| s.t),
        "poseUnit": POSE_UNIT,
        "frames": recording.indices.len(),
        "poses": recording.poses,
        "series": series,
        "events": events(result),
        "footholds": footholds,
    });
    let mut out = String::new();
    let _ = writeln!(out, "// The recording of a `trot` run, read by {PAGE_FILE} beside it.");
    let _ = writeln!(out, "window.TROT_REPLAY = {data};");
    // Last, so that a file cut short is told from a whole one.
    let _ = writeln!(out, "window.TROT_REPLAY_END = true;");
    out
}

/// replay.html's text: the template with the page's script inlined, titled `title`.
pub fn page_html(title: &str) -> String {
    let escaped = title.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;");
    TEMPLATE.replace("{{TITLE}}", &escaped).replacen("{{BUNDLE}}", BUNDLE, 1)
}

/// Writes replay.html and replay-data.js into `dir`.
pub fn write_replay(
    dir: &Path,
    result: &RunResult,
    recording: &Recording,
) -> Result<(), OutputError> {
    let spec = &result.spec;
    let title = format!("trot replay: {} ({})", spec.name, spec.controller.label());
    write(&dir.join(DATA_FILE), &data_js(result, recording))?;
    write(&dir.join(PAGE_FILE), &page_html(&title))
}
