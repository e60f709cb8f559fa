//! PNG figures with plotters' bitmap backend.
//!
//! Text is DejaVu Sans, embedded from the `dejavu` crate and rasterised by `ab_glyph` (pure
//! Rust): no system font, fontconfig or freetype is needed. The text is laid out and drawn here
//! rather than by plotters, because plotters 0.3.7's `ab_glyph` text drops each glyph's left
//! side bearing (narrow letters drift left: "tim e"); so captions, tick labels, axis labels and
//! legends are drawn by this module, and plotters draws the lines, areas and frames.
//!
//! A figure is a grid of panels; a panel has a title, a time axis, a labelled y axis with its
//! unit, line series (the desired value dashed beside the actual), and shaded spans (the load's
//! presence).

use std::path::Path;
use std::sync::LazyLock;

use ab_glyph::{Font, FontRef, PxScale, ScaleFont, point};
use plotters::coord::Shift;
use plotters::prelude::*;
pub use plotters::style::RGBColor;

use crate::run::Sample;
use controller::ControllerKind;

/// CD+SMC's colour, in every figure.
pub const CD_SMC: RGBColor = RGBColor(31, 119, 180);
/// VMC's colour, in every figure.
pub const VMC: RGBColor = RGBColor(230, 110, 0);
/// Desired values and the true mass: dashed near-black.
pub const DESIRED: RGBColor = RGBColor(30, 30, 30);
/// References (torso + load): grey.
pub const REFERENCE: RGBColor = RGBColor(120, 120, 120);
/// The shading of the load's presence.
pub const LOAD_SHADE: RGBColor = RGBColor(255, 214, 120);
/// A sweep's values, first to last (a perceptual sequence, dark to light).
pub const SWEEP: [RGBColor; 4] =
    [RGBColor(68, 1, 84), RGBColor(49, 104, 142), RGBColor(53, 183, 121), RGBColor(222, 165, 0)];

const TEXT: RGBColor = RGBColor(20, 20, 20);
const GRID: RGBColor = RGBColor(228, 228, 228);
const FRAME: RGBColor = RGBColor(90, 90, 90);

/// The colour of a controller.
pub fn colour(kind: ControllerKind) -> RGBColor {
    match kind {
        ControllerKind::CentroidalSmc => CD_SMC,
        ControllerKind::Vmc => VMC,
    }
}

struct Fonts {
    regular: FontRef<'static>,
    bold: FontRef<'static>,
}

static FONTS: LazyLock<Fonts> = LazyLock::new(|| Fonts {
    regular: FontRef::try_from_slice(dejavu::sans::regular()).expect("DejaVu Sans is a valid font"),
    bold: FontRef::try_from_slice(dejavu::sans::bold()).expect("DejaVu Sans Bold is a valid font"),
});

/// Horizontal anchor of a text.
#[derive(Clone, Copy, Debug, PartialEq)]
enum HAlign {
    Left,
    Center,
    Right,
}

/// Vertical anchor of a text.
#[derive(Clone, Copy, Debug, PartialEq)]
enum VAlign {
    Top,
    Middle,
}

/// How a text is set.
#[derive(Clone, Copy, Debug)]
struct TextStyle {
    size: f32,
    bold: bool,
    colour: RGBColor,
    h: HAlign,
    v: VAlign,
    /// Rotated a quarter turn counter-clockwise (reads bottom to top).
    vertical: bool,
}

impl TextStyle {
    fn new(size: f32) -> Self {
        TextStyle {
            size,
            bold: false,
            colour: TEXT,
            h: HAlign::Left,
            v: VAlign::Top,
            vertical: false,
        }
    }
    fn bold(mut self) -> Self {
        self.bold = true;
        self
    }
    fn at(mut self, h: HAlign, v: VAlign) -> Self {
        (self.h, self.v) = (h, v);
        self
    }
    fn vertical(mut self) -> Self {
        self.vertical = true;
        self
    }
}

/// The width and height (ascent + descent) of `text` (px).
fn text_size(text: &str, style: &TextStyle) -> (f32, f32) {
    let font = if style.bold { &FONTS.bold } else { &FONTS.regular };
    let scaled = font.as_scaled(PxScale::from(style.size));
    let mut width = 0.0;
    let mut previous = None;
    for c in text.chars() {
        let id = scaled.glyph_id(c);
        if let Some(p) = previous {
            width += scaled.kern(p, id);
        }
        width += scaled.h_advance(id);
        previous = Some(id);
    }
    (width, scaled.ascent() - scaled.descent())
}

/// Draws `text` anchored at `at` (absolute pixels of `root`).
fn draw_text(
    root: &DrawingArea<BitMapBackend<'_>, Shift>,
    text: &str,
    at: (i32, i32),
    style: &TextStyle,
) {
    let font = if style.bold { &FONTS.bold } else { &FONTS.regular };
    let scale = PxScale::from(style.size);
    let scaled = font.as_scaled(scale);
    let (width, height) = text_size(text, style);
    let ox = match style.h {
        HAlign::Left => 0.0,
        HAlign::Center => width / 2.0,
        HAlign::Right => width,
    };
    let oy = match style.v {
        VAlign::Top => 0.0,
        VAlign::Middle => height / 2.0,
    };
    let mut pen = 0.0;
    let mut previous = None;
    for c in text.chars() {
        let id = scaled.glyph_id(c);
        if let Some(p) = previous {
            pen += scaled.kern(p, id);
        }
        let glyph = id.with_scale_and_position(scale, point(pen, scaled.ascent()));
        pen += scaled.h_advance(id);
        previous = Some(id);
        let Some(outline) = font.outline_glyph(glyph) else { continue };
        let bounds = outline.px_bounds();
        outline.draw(|x, y, coverage| {
            if coverage <= 0.0 {
                return;
            }
            let u = bounds.min.x + x as f32 - ox;
            let v = bounds.min.y + y as f32 - oy;
            let (px, py) = if style.vertical {
                (at.0 as f32 + v, at.1 as f32 - u)
            } else {
                (at.0 as f32 + u, at.1 as f32 + v)
            };
            let _ = root.draw_pixel(
                (px.round() as i32, py.round() as i32),
                &style.colour.mix(f64::from(coverage.min(1.0))),
            );
        });
    }
}

/// How a line is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stroke {
    /// Solid.
    Solid,
    /// Dashed (desired values).
    Dashed,
    /// Dotted (references).
    Dotted,
}

/// A line on a panel.
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Colour.
    pub colour: RGBColor,
    /// Stroke.
    pub stroke: Stroke,
    /// Width (px).
    pub width: u32,
    /// Points (t, value).
    pub points: Vec<(f64, f64)>,
}

impl Series {
    /// A solid line.
    pub fn solid(label: impl Into<String>, colour: RGBColor, points: Vec<(f64, f64)>) -> Series {
        Series { label: label.into(), colour, stroke: Stroke::Solid, width: 2, points }
    }

    /// A dashed line (a desired value).
    pub fn dashed(label: impl Into<String>, colour: RGBColor, points: Vec<(f64, f64)>) -> Series {
        Series { label: label.into(), colour, stroke: Stroke::Dashed, width: 2, points }
    }

    /// A dotted line (a reference).
    pub fn dotted(label: impl Into<String>, colour: RGBColor, points: Vec<(f64, f64)>) -> Series {
        Series { label: label.into(), colour, stroke: Stroke::Dotted, width: 2, points }
    }
}

/// Where the legend goes, inside the plot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LegendAt {
    /// Top right.
    UpperRight,
    /// Top left.
    UpperLeft,
    /// Bottom right.
    LowerRight,
    /// Bottom left.
    LowerLeft,
}

impl LegendAt {
    fn upper(self) -> bool {
        matches!(self, LegendAt::UpperRight | LegendAt::UpperLeft)
    }
}

/// One panel of a figure.
#[derive(Clone, Debug)]
pub struct Panel {
    /// Title, e.g. "(a) Height".
    pub title: String,
    /// The y axis label with its unit, e.g. "height (m)".
    pub y_label: String,
    /// The lines, drawn in order.
    pub series: Vec<Series>,
    /// Shaded time spans.
    pub shade: Vec<(f64, f64)>,
    /// Legend text of the shading.
    pub shade_label: String,
    /// Vertical marker lines (t, legend text, colour).
    pub markers: Vec<(f64, String, RGBColor)>,
    /// The least span of an automatic y range (so that a flat line is not magnified).
    pub min_span: f64,
    /// Fixed time range, or the data's.
    pub x_range: Option<(f64, f64)>,
    /// The legend's place.
    pub legend: LegendAt,
}

impl Panel {
    /// An empty panel.
    pub fn new(title: impl Into<String>, y_label: impl Into<String>) -> Panel {
        Panel {
            title: title.into(),
            y_label: y_label.into(),
            series: Vec::new(),
            shade: Vec::new(),
            shade_label: "load on the torso".into(),
            markers: Vec::new(),
            min_span: 0.0,
            x_range: None,
            legend: LegendAt::UpperRight,
        }
    }

    /// Adds a line.
    pub fn with(mut self, s: Series) -> Panel {
        self.series.push(s);
        self
    }

    /// Shades spans (the load's presence).
    pub fn shaded(mut self, spans: Vec<(f64, f64)>) -> Panel {
        self.shade = spans;
        self
    }

    /// Sets the least span of the automatic y range.
    pub fn min_span(mut self, span: f64) -> Panel {
        self.min_span = span;
        self
    }

    /// Places the legend.
    pub fn legend(mut self, at: LegendAt) -> Panel {
        self.legend = at;
        self
    }

    /// Adds a vertical marker.
    pub fn marker(mut self, t: f64, label: impl Into<String>, colour: RGBColor) -> Panel {
        self.markers.push((t, label.into(), colour));
        self
    }

    /// Fixes the time range.
    pub fn x_range(mut self, from: f64, to: f64) -> Panel {
        self.x_range = Some((from, to));
        self
    }

    fn time_range(&self) -> (f64, f64) {
        if let Some(r) = self.x_range {
            return r;
        }
        let all = self.series.iter().flat_map(|s| s.points.iter().map(|p| p.0));
        let (lo, hi) =
            all.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| (lo.min(x), hi.max(x)));
        if lo.is_finite() && hi > lo { (lo, hi) } else { (0.0, 1.0) }
    }

    fn legend_entries(&self) -> usize {
        self.series.len() + self.markers.len() + usize::from(!self.shade.is_empty())
    }

    /// The y range: the data's, at least `min_span` wide, with room for the legend on its side.
    fn auto_y_range(&self, legend_fraction: f64) -> (f64, f64) {
        let all =
            self.series.iter().flat_map(|s| s.points.iter().map(|p| p.1)).filter(|y| y.is_finite());
        let (mut lo, mut hi) =
            all.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| (lo.min(y), hi.max(y)));
        if !lo.is_finite() {
            (lo, hi) = (0.0, 1.0);
        }
        let span = (hi - lo).max(self.min_span).max(1e-9);
        let mid = 0.5 * (hi + lo);
        let (lo, hi) = (mid - 0.5 * span, mid + 0.5 * span);
        let pad = 0.05 * span;
        // The legend takes `legend_fraction` of the plot's height on its side.
        let room = span * legend_fraction / (1.0 - legend_fraction).max(0.2);
        if self.legend.upper() { (lo - pad, hi + pad + room) } else { (lo - pad - room, hi + pad) }
    }
}

/// A figure: a title and a grid of panels, `columns` wide.
#[derive(Clone, Debug)]
pub struct Figure {
    /// The figure's title.
    pub title: String,
    /// Panels, row by row.
    pub panels: Vec<Panel>,
    /// Panels per row.
    pub columns: usize,
    /// Size of one panel (px).
    pub panel_size: (u32, u32),
}

type PlotError = Box<dyn std::error::Error + Send + Sync>;

const TITLE_HEIGHT: u32 = 56;
const CAPTION: f32 = 20.0;
const LABEL: f32 = 17.0;
const TICK: f32 = 15.0;
const LEGEND: f32 = 15.0;
const LEGEND_ROW: i32 = 22;

impl Figure {
    /// Draws the figure into a PNG at `path`.
    pub fn save(&self, path: &Path) -> Result<(), PlotError> {
        let columns = self.columns.max(1);
        let rows = self.panels.len().div_ceil(columns).max(1);
        let size =
            (self.panel_size.0 * columns as u32, self.panel_size.1 * rows as u32 + TITLE_HEIGHT);
        let root = BitMapBackend::new(path, size).into_drawing_area();
        root.fill(&WHITE)?;
        draw_text(
            &root,
            &self.title,
            (size.0 as i32 / 2, 16),
            &TextStyle::new(24.0).bold().at(HAlign::Center, VAlign::Top),
        );
        let (_, body) = root.split_vertically(TITLE_HEIGHT);
        let areas = body.split_evenly((rows, columns));
        // Every panel of a figure shares the time axis of the longest.
        let mut span = self
            .panels
            .iter()
            .map(Panel::time_range)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |a, b| (a.0.min(b.0), a.1.max(b.1)));
        // A trace's first box-filtered point is a little after 0: start the axis at 0.
        if span.0 > 0.0 && span.0 < 0.05 * (span.1 - span.0) {
            span.0 = 0.0;
        }
        for (panel, area) in self.panels.iter().zip(areas.iter()) {
            let mut panel = panel.clone();
            if panel.x_range.is_none() {
                panel.x_range = Some(span);
            }
            draw_panel(&root, &panel, area)?;
        }
        root.present()?;
        Ok(())
    }
}

/// About `target` round tick values (1, 2 or 5 times a power of ten apart) inside `[lo, hi]`.
pub fn nice_ticks(lo: f64, hi: f64, target: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite() && hi > lo) {
        return vec![lo];
    }
    let raw = (hi - lo) / target.max(1) as f64;
    let magnitude = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * magnitude)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * magnitude);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// A tick label with the decimals the step needs (0.25 has two, 0.5 one, 5 none).
fn format_tick(v: f64, step: f64) -> String {
    let decimals = (0..6).find(|&d| {
        let scaled = step * 10f64.powi(d);
        (scaled - scaled.round()).abs() < 1e-6 * scaled.max(1.0)
    });
    let decimals = decimals.unwrap_or(6) as usize;
    let s = format!("{v:.decimals$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

fn draw_panel(
    root: &DrawingArea<BitMapBackend<'_>, Shift>,
    panel: &Panel,
    area: &DrawingArea<BitMapBackend<'_>, Shift>,
) -> Result<(), PlotError> {
    let (left, right, top, bottom) = (92, 24, 40, 56);
    let (w, h) = area.dim_in_pixel();
    let plot_height = h as i32 - top - bottom;
    let legend_height = panel.legend_entries() as i32 * LEGEND_ROW + 12;
    let legend_fraction = f64::from(legend_height + 8) / f64::from(plot_height.max(1));
    let (x0, x1) = panel.time_range();
    let (y0, y1) = panel.auto_y_range(legend_fraction.min(0.6));
    let mut chart = ChartBuilder::on(area)
        .margin_top(top as u32)
        .margin_right(right as u32)
        .set_label_area_size(LabelAreaPosition::Left, left as u32)
        .set_label_area_size(LabelAreaPosition::Bottom, bottom as u32)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    let (px, py) = chart.plotting_area().get_pixel_range();
    let base = area.get_base_pixel();
    // Title.
    draw_text(
        root,
        &panel.title,
        ((px.start + px.end) / 2, base.1 + 10),
        &TextStyle::new(CAPTION).bold().at(HAlign::Center, VAlign::Top),
    );
    // Grid, ticks and their labels.
    let x_ticks = nice_ticks(x0, x1, (w as usize / 110).clamp(4, 14));
    let y_ticks = nice_ticks(y0, y1, (plot_height as usize / 55).clamp(3, 10));
    let step = |t: &[f64]| if t.len() > 1 { t[1] - t[0] } else { 1.0 };
    let (x_step, y_step) = (step(&x_ticks), step(&y_ticks));
    for &x in &x_ticks {
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(x, y0), (x, y1)],
            GRID.stroke_width(1),
        )))?;
        let (bx, by) = chart.backend_coord(&(x, y0));
        root.draw(&PathElement::new(vec![(bx, by), (bx, by + 5)], FRAME.stroke_width(1)))?;
        draw_text(
            root,
            &format_tick(x, x_step),
            (bx, by + 8),
            &TextStyle::new(TICK).at(HAlign::Center, VAlign::Top),
        );
    }
    for &y in &y_ticks {
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(x0, y), (x1, y)],
            GRID.stroke_width(1),
        )))?;
        let (bx, by) = chart.backend_coord(&(x0, y));
        root.draw(&PathElement::new(vec![(bx - 5, by), (bx, by)], FRAME.stroke_width(1)))?;
        draw_text(
            root,
            &format_tick(y, y_step),
            (bx - 8, by),
            &TextStyle::new(TICK).at(HAlign::Right, VAlign::Middle),
        );
    }
    draw_text(
        root,
        "time (s)",
        ((px.start + px.end) / 2, py.end + 30),
        &TextStyle::new(LABEL).at(HAlign::Center, VAlign::Top),
    );
    draw_text(
        root,
        &panel.y_label,
        (base.0 + 14, (py.start + py.end) / 2),
        &TextStyle::new(LABEL).at(HAlign::Center, VAlign::Top).vertical(),
    );
    // Shading, markers, lines.
    let shade_style = LOAD_SHADE.mix(0.45).filled();
    for &(a, b) in &panel.shade {
        chart.draw_series(std::iter::once(Rectangle::new(
            [(a.max(x0), y0), (b.min(x1), y1)],
            shade_style,
        )))?;
    }
    for (t, _, c) in &panel.markers {
        chart.draw_series(DashedLineSeries::new(
            vec![(*t, y0), (*t, y1)],
            4,
            4,
            c.stroke_width(1),
        ))?;
    }
    for s in &panel.series {
        let style = s.colour.stroke_width(s.width);
        match s.stroke {
            Stroke::Solid => chart.draw_series(LineSeries::new(s.points.iter().copied(), style))?,
            Stroke::Dashed => {
                chart.draw_series(DashedLineSeries::new(s.points.iter().copied(), 10, 6, style))?
            }
            Stroke::Dotted => {
                chart.draw_series(DashedLineSeries::new(s.points.iter().copied(), 3, 4, style))?
            }
        };
    }
    // Frame.
    root.draw(&Rectangle::new(
        [(px.start, py.start), (px.end - 1, py.end - 1)],
        FRAME.stroke_width(1),
    ))?;
    draw_legend(root, panel, (px.start, px.end, py.start, py.end))?;
    Ok(())
}

/// The legend box inside the plot, at the panel's corner.
fn draw_legend(
    root: &DrawingArea<BitMapBackend<'_>, Shift>,
    panel: &Panel,
    (x0, x1, y0, y1): (i32, i32, i32, i32),
) -> Result<(), PlotError> {
    enum Key {
        Shade,
        Marker(RGBColor),
        Line(RGBColor, Stroke),
    }
    let mut entries: Vec<(Key, &str)> = Vec::new();
    if !panel.shade.is_empty() {
        entries.push((Key::Shade, &panel.shade_label));
    }
    for (_, label, c) in &panel.markers {
        entries.push((Key::Marker(*c), label));
    }
    for s in &panel.series {
        entries.push((Key::Line(s.colour, s.stroke), &s.label));
    }
    if entries.is_empty() {
        return Ok(());
    }
    let style = TextStyle::new(LEGEND).at(HAlign::Left, VAlign::Middle);
    let text_width = entries.iter().map(|(_, t)| text_size(t, &style).0).fold(0.0, f32::max) as i32;
    let (w, h) = (text_width + 54, entries.len() as i32 * LEGEND_ROW + 10);
    let left = if matches!(panel.legend, LegendAt::UpperRight | LegendAt::LowerRight) {
        x1 - w - 10
    } else {
        x0 + 10
    };
    let top = if panel.legend.upper() { y0 + 8 } else { y1 - h - 8 };
    root.draw(&Rectangle::new([(left, top), (left + w, top + h)], WHITE.mix(0.9).filled()))?;
    root.draw(&Rectangle::new(
        [(left, top), (left + w, top + h)],
        RGBColor(170, 170, 170).stroke_width(1),
    ))?;
    for (k, (key, label)) in entries.iter().enumerate() {
        let y = top + 5 + LEGEND_ROW / 2 + k as i32 * LEGEND_ROW;
        let (a, b) = (left + 8, left + 38);
        match key {
            Key::Shade => {
                root.draw(&Rectangle::new([(a, y - 7), (b, y + 7)], LOAD_SHADE.mix(0.45).filled()))?
            }
            Key::Marker(c) => dashes(root, (a, b), y, (4, 4), c.stroke_width(1))?,
            Key::Line(c, Stroke::Solid) => {
                root.draw(&PathElement::new(vec![(a, y), (b, y)], c.stroke_width(2)))?
            }
            Key::Line(c, Stroke::Dashed) => dashes(root, (a, b), y, (10, 6), c.stroke_width(2))?,
            Key::Line(c, Stroke::Dotted) => dashes(root, (a, b), y, (3, 4), c.stroke_width(2))?,
        }
        draw_text(root, label, (b + 8, y), &style);
    }
    Ok(())
}

/// A horizontal dashed line from `a` to `b` at `y` (pixels), `(dash, gap)` long.
fn dashes(
    root: &DrawingArea<BitMapBackend<'_>, Shift>,
    (a, b): (i32, i32),
    y: i32,
    (dash, gap): (i32, i32),
    style: ShapeStyle,
) -> Result<(), PlotError> {
    let mut x = a;
    while x < b {
        root.draw(&PathElement::new(vec![(x, y), ((x + dash).min(b), y)], style))?;
        x += dash + gap;
    }
    Ok(())
}

/// The points of `f` over a trace: the mean of each run of `every` samples, at its middle
/// time (a box filter, so that the 1 kHz contact vibration does not alias into the line).
pub fn points(trace: &[Sample], every: usize, f: impl Fn(&Sample) -> f64) -> Vec<(f64, f64)> {
    trace
        .chunks(every.max(1))
        .map(|c| {
            let n = c.len() as f64;
            (0.5 * (c[0].t + c[c.len() - 1].t), c.iter().map(&f).sum::<f64>() / n)
        })
        .collect()
}

/// The running mean of `f` from `from` on, one point every `every` samples.
pub fn running_mean(
    trace: &[Sample],
    from: f64,
    every: usize,
    f: impl Fn(&Sample) -> f64,
) -> Vec<(f64, f64)> {
    let mut sum = 0.0;
    let mut n = 0usize;
    let mut out = Vec::new();
    for (k, s) in trace.iter().enumerate().filter(|(_, s)| s.t >= from) {
        sum += f(s);
        n += 1;
        if k % every.max(1) == 0 || k + 1 == trace.len() {
            out.push((s.t, sum / n as f64));
        }
    }
    out
}

/// The trailing mean of `f` over `window` seconds, one point every `every` samples.
pub fn moving_mean(
    trace: &[Sample],
    window: f64,
    every: usize,
    f: impl Fn(&Sample) -> f64,
) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut sum = 0.0;
    let mut first = 0;
    for (k, s) in trace.iter().enumerate() {
        sum += f(s);
        while trace[first].t <= s.t - window {
            sum -= f(&trace[first]);
            first += 1;
        }
        if k % every.max(1) == 0 || k + 1 == trace.len() {
            out.push((s.t, sum / (k + 1 - first) as f64));
        }
    }
    out
}

/// The spans where the load rests on the vehicle (touching the torso, bounces bridged).
pub fn load_spans(trace: &[Sample]) -> Vec<(f64, f64)> {
    let mut spans: Vec<(f64, f64)> = Vec::new();
    let mut start: Option<f64> = None;
    for s in trace {
        match (s.resting, start) {
            (true, None) => start = Some(s.t),
            (false, Some(a)) => {
                spans.push((a, s.t));
                start = None;
            }
            _ => {}
        }
    }
    if let (Some(a), Some(last)) = (start, trace.last()) {
        spans.push((a, last.t));
    }
    spans
}
