//! Figures on plotters, written as PNG and SVG: multi-panel sheets of layered charts.
//!
//! A [`Chart`] is a panel of layers drawn in order: solid, dashed or dotted lines, filled
//! bands between two curves (a +-1 sigma band, a confidence interval), markers by category,
//! horizontal and vertical reference lines, paths coloured along a parameter ([`viridis`]),
//! and text; axes linear or logarithmic in x and y, with tick labels that resolve the range.
//! Legends go where they cover the fewest data points unless a corner is asked for. A
//! [`Sheet`] lays charts out in columns and writes them.
//!
//! [`Figure`], [`Panel`] and [`Series`] are the short form for plain line figures (the
//! mission, the aerodynamic table, the L_eff fit): series in the palette's colours in turn,
//! dashed grey targets and markers, the legend upper right, drawn as a [`Sheet`].
//!
//! Text is drawn with DejaVu Sans, registered at runtime from the system font directory
//! (plotters' ab_glyph backend has no built-in fonts).

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use anyhow::{anyhow, bail, Context, Result};
use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

pub const FONT_PATH: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
pub const FONT_FAMILY: &str = "sans-serif";

/// Okabe-Ito colours (distinguishable in print and for colour-blind readers).
pub const BLUE: RGBColor = RGBColor(0, 114, 178);
pub const ORANGE: RGBColor = RGBColor(213, 94, 0);
pub const GREEN: RGBColor = RGBColor(0, 158, 115);
pub const PURPLE: RGBColor = RGBColor(204, 121, 167);
pub const YELLOW: RGBColor = RGBColor(230, 159, 0);
pub const SKY: RGBColor = RGBColor(86, 180, 233);
pub const RED: RGBColor = RGBColor(200, 30, 30);
pub const GREY: RGBColor = RGBColor(120, 120, 120);
/// The reference lines of a [`Figure`].
const DARK_GREY: RGBColor = RGBColor(90, 90, 90);
/// Colours for a few labelled series in turn.
pub const CYCLE: [RGBColor; 6] = [BLUE, ORANGE, GREEN, PURPLE, YELLOW, SKY];

/// (x, y) data.
pub type Points = Vec<(f64, f64)>;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stroke {
    Solid,
    Dashed,
    Dotted,
}

impl Stroke {
    /// (dash, gap) in pixels of a non-solid stroke.
    fn dashes(self) -> (u32, u32) {
        if self == Stroke::Dotted { (3, 4) } else { (10, 6) }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    Circle,
    OpenCircle,
    Cross,
}

#[derive(Clone, Debug)]
pub enum Layer {
    Line { label: String, points: Points, colour: RGBColor, stroke: Stroke, width: u32 },
    /// The region between two curves on the same abscissae (a +-1 sigma band, a CI).
    Band { label: String, lower: Points, upper: Points, colour: RGBColor, opacity: f64 },
    Markers { label: String, points: Points, colour: RGBColor, shape: Shape, size: u32 },
    /// A horizontal (`horizontal = true`, at y = value) or vertical reference line.
    Reference { label: String, value: f64, horizontal: bool, colour: RGBColor, stroke: Stroke },
    /// A path coloured along `values` (viridis, low = dark blue); `legend` lists the
    /// (label, value) pairs whose colours the legend shows.
    Gradient { points: Points, values: Vec<f64>, legend: Vec<(String, f64)> },
    Text { text: String, at: (f64, f64), colour: RGBColor },
}

/// How a backend draws a line series.
#[derive(Clone, Copy)]
enum Joins {
    Polyline,
    Separate,
}

/// One panel: title, axis labels with units, layers drawn in order.
#[derive(Clone, Debug)]
pub struct Chart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub layers: Vec<Layer>,
    pub x_range: Option<(f64, f64)>,
    pub y_range: Option<(f64, f64)>,
    pub log_x: bool,
    pub log_y: bool,
    /// Where the legend goes; `None`: the corner that covers the fewest data points.
    pub legend: Option<SeriesLabelPosition>,
}

impl Chart {
    pub fn new(title: impl Into<String>, x_label: impl Into<String>, y_label: impl Into<String>) -> Chart {
        Chart {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            layers: Vec::new(),
            x_range: None,
            y_range: None,
            log_x: false,
            log_y: false,
            legend: None,
        }
    }

    pub fn line(mut self, label: impl Into<String>, points: Points, colour: RGBColor, stroke: Stroke) -> Chart {
        self.layers.push(Layer::Line { label: label.into(), points, colour, stroke, width: 2 });
        self
    }

    pub fn thin_line(mut self, label: impl Into<String>, points: Points, colour: RGBColor) -> Chart {
        self.layers.push(Layer::Line { label: label.into(), points, colour, stroke: Stroke::Solid, width: 1 });
        self
    }

    pub fn bold_line(mut self, label: impl Into<String>, points: Points, colour: RGBColor) -> Chart {
        self.layers.push(Layer::Line { label: label.into(), points, colour, stroke: Stroke::Solid, width: 4 });
        self
    }

    pub fn band(mut self, label: impl Into<String>, lower: Points, upper: Points, colour: RGBColor, opacity: f64) -> Chart {
        self.layers.push(Layer::Band { label: label.into(), lower, upper, colour, opacity });
        self
    }

    pub fn markers(self, label: impl Into<String>, points: Points, colour: RGBColor, shape: Shape) -> Chart {
        self.sized_markers(label, points, colour, shape, 6)
    }

    /// Markers of `size` pixels (radius or half-width).
    pub fn sized_markers(mut self, label: impl Into<String>, points: Points, colour: RGBColor, shape: Shape, size: u32) -> Chart {
        self.layers.push(Layer::Markers { label: label.into(), points, colour, shape, size });
        self
    }

    /// A target or limit y = value (dashed).
    pub fn target(self, label: impl Into<String>, value: f64, colour: RGBColor) -> Chart {
        self.reference(label, value, true, colour, Stroke::Dashed)
    }

    /// An event x = value (dash-dotted in the paper; dotted here).
    pub fn event(self, label: impl Into<String>, value: f64, colour: RGBColor) -> Chart {
        self.reference(label, value, false, colour, Stroke::Dotted)
    }

    pub fn reference(mut self, label: impl Into<String>, value: f64, horizontal: bool, colour: RGBColor, stroke: Stroke) -> Chart {
        self.layers.push(Layer::Reference { label: label.into(), value, horizontal, colour, stroke });
        self
    }

    pub fn gradient(mut self, points: Points, values: Vec<f64>, legend: Vec<(String, f64)>) -> Chart {
        self.layers.push(Layer::Gradient { points, values, legend });
        self
    }

    pub fn text(mut self, text: impl Into<String>, at: (f64, f64), colour: RGBColor) -> Chart {
        self.layers.push(Layer::Text { text: text.into(), at, colour });
        self
    }

    pub fn x_range(mut self, lo: f64, hi: f64) -> Chart {
        self.x_range = Some((lo, hi));
        self
    }

    pub fn y_range(mut self, lo: f64, hi: f64) -> Chart {
        self.y_range = Some((lo, hi));
        self
    }

    pub fn log_x(mut self) -> Chart {
        self.log_x = true;
        self
    }

    pub fn log_y(mut self) -> Chart {
        self.log_y = true;
        self
    }

    /// Without any data (e.g. no run settled): a unit frame that says so.
    pub fn or_note(self, note: &str) -> Chart {
        let has_data = self.layers.iter().any(|l| match l {
            Layer::Line { points, .. } | Layer::Markers { points, .. } | Layer::Gradient { points, .. } => !points.is_empty(),
            Layer::Band { upper, .. } => !upper.is_empty(),
            Layer::Reference { .. } | Layer::Text { .. } => false,
        });
        if has_data {
            return self;
        }
        let mut chart = self.x_range(0.0, 1.0).y_range(0.0, 1.0);
        chart.layers = Vec::new();
        chart.text(note, (0.04, 0.55), GREY)
    }

    /// The (x, y) ranges of the data and reference lines (each on its own axis), y over
    /// `x_window` only; non-finite values, and non-positive ones on a log axis, left out.
    fn extent(&self, x_window: Option<(f64, f64)>) -> [Option<(f64, f64)>; 2] {
        let (mut xs, mut ys) = (Vec::new(), Vec::new());
        let mut point = |p: &(f64, f64)| {
            xs.push(p.0);
            if x_window.is_none_or(|(lo, hi)| p.0 >= lo && p.0 <= hi) {
                ys.push(p.1);
            }
        };
        for layer in &self.layers {
            match layer {
                Layer::Line { points, .. } | Layer::Markers { points, .. } | Layer::Gradient { points, .. } => {
                    points.iter().for_each(&mut point)
                }
                Layer::Band { lower, upper, .. } => lower.iter().chain(upper).for_each(&mut point),
                Layer::Text { at, .. } => point(at),
                Layer::Reference { .. } => {}
            }
        }
        for layer in &self.layers {
            if let Layer::Reference { value, horizontal, .. } = layer {
                if *horizontal { ys.push(*value) } else { xs.push(*value) }
            }
        }
        let keep = |v: &f64, log: bool| v.is_finite() && (!log || *v > 0.0);
        let range = |v: Vec<f64>, log: bool| {
            v.into_iter().filter(|x| keep(x, log)).fold(None, |acc: Option<(f64, f64)>, x| {
                Some(acc.map_or((x, x), |(lo, hi)| (lo.min(x), hi.max(x))))
            })
        };
        [range(xs, self.log_x), range(ys, self.log_y)]
    }
}

/// Panels laid out row by row in `columns` columns of `panel_px` pixels each: [`Chart`]s,
/// or [`Panel`]s (a [`Figure`]).
#[derive(Clone, Debug)]
pub struct Sheet<P = Chart> {
    pub charts: Vec<P>,
    pub columns: usize,
    pub panel_px: (u32, u32),
}

impl<P> Sheet<P> {
    pub fn new(charts: Vec<P>, columns: usize) -> Sheet<P> {
        Sheet { charts, columns, panel_px: (900, 560) }
    }
}

impl Sheet {
    /// Writes `<stem>.png` and `<stem>.svg`; returns both paths.
    pub fn write(&self, stem: &Path) -> Result<Vec<PathBuf>> {
        if self.charts.is_empty() || self.columns == 0 {
            bail!("figure {} has no panels or no columns", stem.display());
        }
        register_font()?;
        if let Some(dir) = stem.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        }
        let rows = self.charts.len().div_ceil(self.columns) as u32;
        let size = (self.panel_px.0 * self.columns as u32, self.panel_px.1 * rows);
        let (png, svg) = (stem.with_extension("png"), stem.with_extension("svg"));
        // The bitmap rasterizer draws wide polylines with unlimited miter joins, so a sharp
        // spike in a record shoots far out of its panel: there, lines go segment by segment.
        self.draw(BitMapBackend::new(&png, size).into_drawing_area(), Joins::Separate)
            .with_context(|| format!("drawing {}", png.display()))?;
        self.draw(SVGBackend::new(&svg, size).into_drawing_area(), Joins::Polyline)
            .with_context(|| format!("drawing {}", svg.display()))?;
        Ok(vec![png, svg])
    }

    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>, joins: Joins) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE).map_err(plot_error)?;
        let rows = self.charts.len().div_ceil(self.columns);
        for (chart, area) in self.charts.iter().zip(root.split_evenly((rows, self.columns))) {
            draw_chart(chart, &area, joins).with_context(|| format!("panel '{}'", chart.title))?;
        }
        root.present().map_err(plot_error)?;
        Ok(())
    }
}

fn draw_chart<DB: DrawingBackend>(chart: &Chart, area: &DrawingArea<DB, Shift>, joins: Joins) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let x_range = match chart.x_range {
        Some(r) => r,
        None => {
            // time histories fill the width; sparse points (a sweep) get a margin for their markers
            let history = chart.layers.iter().any(|l| matches!(l, Layer::Line { points, .. } | Layer::Gradient { points, .. } if points.len() >= 100));
            let margin = if history { 0.0 } else { 0.05 };
            chart.extent(None)[0].map(|r| pad(r, margin, chart.log_x)).ok_or_else(|| anyhow!("no data"))?
        }
    };
    let y_range = match chart.y_range {
        Some(r) => r,
        None => chart.extent(Some(x_range))[1].map(|r| pad(r, 0.06, chart.log_y)).ok_or_else(|| anyhow!("no data in range"))?,
    };
    for (log, (lo, _), axis) in [(chart.log_x, x_range, "x"), (chart.log_y, y_range, "y")] {
        if log && lo <= 0.0 {
            bail!("a logarithmic {axis} axis needs a positive range, got lower end {lo}");
        }
    }
    let mut builder = ChartBuilder::on(area);
    builder.caption(&chart.title, (FONT_FAMILY, 22)).margin(14).x_label_area_size(50).y_label_area_size(84);
    let (x, y) = (x_range.0..x_range.1, y_range.0..y_range.1);
    match (chart.log_x, chart.log_y) {
        (false, false) => fill(chart, builder.build_cartesian_2d(x, y).map_err(plot_error)?, x_range, y_range, joins),
        (true, false) => fill(chart, builder.build_cartesian_2d(x.log_scale(), y).map_err(plot_error)?, x_range, y_range, joins),
        (false, true) => fill(chart, builder.build_cartesian_2d(x, y.log_scale()).map_err(plot_error)?, x_range, y_range, joins),
        (true, true) => {
            fill(chart, builder.build_cartesian_2d(x.log_scale(), y.log_scale()).map_err(plot_error)?, x_range, y_range, joins)
        }
    }
}

fn fill<'a, DB, X, Y>(
    chart: &Chart,
    mut ctx: ChartContext<'a, DB, Cartesian2d<X, Y>>,
    x_range: (f64, f64),
    y_range: (f64, f64),
    joins: Joins,
) -> Result<()>
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let (x_format, y_format) = (ticks(x_range, chart.log_x), ticks(y_range, chart.log_y));
    ctx.configure_mesh()
        .x_desc(chart.x_label.as_str())
        .y_desc(chart.y_label.as_str())
        .x_label_formatter(&x_format)
        .y_label_formatter(&y_format)
        .label_style((FONT_FAMILY, 15))
        .axis_desc_style((FONT_FAMILY, 17))
        .light_line_style(RGBColor(236, 236, 236))
        .draw()
        .map_err(plot_error)?;
    let mut labelled = false;
    for layer in &chart.layers {
        match layer {
            Layer::Band { label, lower, upper, colour, opacity } => {
                let outline: Points = upper.iter().chain(lower.iter().rev()).copied().collect();
                let fill_style = colour.mix(*opacity).filled();
                let drawn = ctx.draw_series(std::iter::once(Polygon::new(outline, fill_style))).map_err(plot_error)?;
                if !label.is_empty() {
                    labelled = true;
                    drawn.label(label.as_str()).legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 24, y + 6)], fill_style));
                }
            }
            Layer::Line { label, points, colour, stroke, width } => {
                let s = colour.stroke_width(*width);
                // plotters clamps points outside the axis range onto its edge: leave them out
                let visible: Points = points.iter().copied().filter(|p| p.0 >= x_range.0 && p.0 <= x_range.1).collect();
                let (dash, gap) = stroke.dashes();
                let drawn = match (stroke, joins) {
                    (Stroke::Solid, Joins::Separate) => {
                        ctx.draw_series(visible.windows(2).map(|w| PathElement::new(vec![w[0], w[1]], s)))
                    }
                    (Stroke::Solid, Joins::Polyline) => ctx.draw_series(LineSeries::new(visible, s)),
                    _ => ctx.draw_series(DashedLineSeries::new(visible, dash, gap, s)),
                }
                .map_err(plot_error)?;
                if !label.is_empty() {
                    labelled = true;
                    let stroke = *stroke;
                    drawn.label(label.as_str()).legend(move |(x, y)| legend_line(x, y, s, stroke));
                }
            }
            Layer::Markers { label, points, colour, shape, size } => {
                let (c, n, shape) = (*colour, *size as i32, *shape);
                let drawn = ctx.draw_series(points.iter().map(|&p| marker(p, c, shape, n))).map_err(plot_error)?;
                if !label.is_empty() {
                    labelled = true;
                    drawn.label(label.as_str()).legend(move |(x, y)| marker((x + 12, y), c, shape, n));
                }
            }
            Layer::Reference { label, value, horizontal, colour, stroke } => {
                let ends = if *horizontal {
                    [(x_range.0, *value), (x_range.1, *value)]
                } else {
                    [(*value, y_range.0), (*value, y_range.1)]
                };
                let s = colour.stroke_width(2);
                let (dash, gap) = stroke.dashes();
                let drawn = ctx.draw_series(DashedLineSeries::new(ends, dash, gap, s)).map_err(plot_error)?;
                if !label.is_empty() {
                    labelled = true;
                    let stroke = *stroke;
                    drawn.label(label.as_str()).legend(move |(x, y)| legend_line(x, y, s, stroke));
                }
            }
            Layer::Gradient { points, values, legend } => {
                let (lo, hi) = values.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
                let scale = |v: f64| if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
                // about 1500 segments whatever the record length, to keep the SVG small
                let stride = (points.len() / 1500).max(1);
                let segments = (stride..points.len()).step_by(stride).map(|k| {
                    let colour = viridis(scale(values[k]));
                    PathElement::new(vec![points[k - stride], points[k]], colour.stroke_width(3))
                });
                ctx.draw_series(segments).map_err(plot_error)?;
                for (label, value) in legend {
                    labelled = true;
                    let colour = viridis(scale(*value));
                    ctx.draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
                        .map_err(plot_error)?
                        .label(label.as_str())
                        .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 24, y + 5)], colour.filled()));
                }
            }
            Layer::Text { text, at, colour } => {
                let font = (FONT_FAMILY, 15).into_font().color(colour);
                ctx.draw_series(std::iter::once(Text::new(text.clone(), *at, font))).map_err(plot_error)?;
            }
        }
    }
    if labelled {
        ctx.configure_series_labels()
            .position(chart.legend.clone().unwrap_or_else(|| auto_position(chart, x_range, y_range)))
            .label_font((FONT_FAMILY, 15))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(plot_error)?;
    }
    Ok(())
}

fn legend_line<DB: DrawingBackend>(x: i32, y: i32, s: ShapeStyle, stroke: Stroke) -> DynElement<'static, DB, (i32, i32)> {
    let ends = vec![(x, y), (x + 24, y)];
    match stroke {
        Stroke::Solid => PathElement::new(ends, s).into_dyn(),
        Stroke::Dashed => DashedPathElement::new(ends, 9, 6, s).into_dyn(),
        Stroke::Dotted => DashedPathElement::new(ends, 3, 4, s).into_dyn(),
    }
}

/// One marker at `at` (data or pixel coordinates) of size `n` pixels.
fn marker<DB: DrawingBackend, C: Clone + 'static>(at: C, c: RGBColor, shape: Shape, n: i32) -> DynElement<'static, DB, C> {
    match shape {
        Shape::Circle => Circle::new(at, n, c.filled()).into_dyn(),
        Shape::OpenCircle => Circle::new(at, n, c.stroke_width(2)).into_dyn(),
        Shape::Cross => Cross::new(at, n, c.stroke_width(3)).into_dyn(),
    }
}

/// The legend position whose box (a third of the width, 24 px of a 450 px high plot per
/// entry) covers the fewest data points.
fn auto_position(chart: &Chart, x_range: (f64, f64), y_range: (f64, f64)) -> SeriesLabelPosition {
    let unit = |v: f64, (lo, hi): (f64, f64), log: bool| {
        if log { (v.log10() - lo.log10()) / (hi.log10() - lo.log10()) } else { (v - lo) / (hi - lo) }
    };
    let mut entries = 0;
    let mut points: Points = Vec::new();
    for layer in &chart.layers {
        let (label_count, data): (usize, Vec<&(f64, f64)>) = match layer {
            Layer::Line { label, points, .. } | Layer::Markers { label, points, .. } => (usize::from(!label.is_empty()), points.iter().collect()),
            Layer::Band { label, lower, upper, .. } => (usize::from(!label.is_empty()), lower.iter().chain(upper).collect()),
            Layer::Gradient { points, legend, .. } => (legend.len(), points.iter().collect()),
            Layer::Reference { label, .. } => (usize::from(!label.is_empty()), Vec::new()),
            Layer::Text { .. } => (0, Vec::new()),
        };
        entries += label_count;
        points.extend(data.into_iter().map(|p| (unit(p.0, x_range, chart.log_x), unit(p.1, y_range, chart.log_y))));
    }
    let height = (0.05 + entries as f64 * 24.0 / 450.0).min(0.95);
    let width = 0.36;
    let candidates = [
        (SeriesLabelPosition::UpperRight, (1.0 - width, 1.0), (1.0 - height, 1.0)),
        (SeriesLabelPosition::UpperLeft, (0.0, width), (1.0 - height, 1.0)),
        (SeriesLabelPosition::LowerRight, (1.0 - width, 1.0), (0.0, height)),
        (SeriesLabelPosition::LowerLeft, (0.0, width), (0.0, height)),
        (SeriesLabelPosition::MiddleRight, (1.0 - width, 1.0), (0.5 - height / 2.0, 0.5 + height / 2.0)),
    ];
    let covered = |(x, y): ((f64, f64), (f64, f64))| points.iter().filter(|p| p.0 >= x.0 && p.0 <= x.1 && p.1 >= y.0 && p.1 <= y.1).count();
    // the first of the least covered, in the order above
    let mut best = (SeriesLabelPosition::UpperRight, usize::MAX);
    for (position, x, y) in candidates {
        let n = covered((x, y));
        if n < best.1 {
            best = (position, n);
        }
    }
    best.0
}

/// Viridis colour map, piecewise linear through five of its anchor colours; t in [0, 1].
pub fn viridis(t: f64) -> RGBColor {
    const ANCHORS: [(f64, f64, f64); 5] =
        [(68.0, 1.0, 84.0), (59.0, 82.0, 139.0), (33.0, 145.0, 140.0), (94.0, 201.0, 98.0), (253.0, 231.0, 37.0)];
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 } * 4.0;
    let k = (t.floor() as usize).min(3);
    let f = t - k as f64;
    let (a, b) = (ANCHORS[k], ANCHORS[k + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// plotters errors borrow the backend's error type; flatten them to text for anyhow.
fn plot_error<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> anyhow::Error {
    anyhow!("plotting failed: {e}")
}

/// Widens a range by `margin` of its span (a factor on log axes); a degenerate range gets a span.
fn pad((lo, hi): (f64, f64), margin: f64, log: bool) -> (f64, f64) {
    if log {
        let (lo, hi) = (lo.log10(), hi.log10());
        let span = (hi - lo).max(1.0);
        return (10f64.powf(lo - margin * span), 10f64.powf(hi + margin * span));
    }
    let span = hi - lo;
    if span > 0.0 {
        (lo - margin * span, hi + margin * span)
    } else {
        let half = if lo == 0.0 { 1.0 } else { 0.05 * lo.abs() };
        (lo - half, hi + half)
    }
}

/// Widens a positive range to whole decades, so a log axis has labelled decade ticks.
fn decades((lo, hi): (f64, f64)) -> (f64, f64) {
    let lo = 10f64.powf(lo.log10().floor());
    let hi = 10f64.powf(hi.log10().ceil());
    let hi = if hi > lo { hi } else { 10.0 * hi };
    // A hair wider, so that rounding in the tick computation keeps the end decades.
    (lo * (1.0 - 1e-6), hi * (1.0 + 1e-6))
}

/// Tick labels with just enough decimals to tell ticks of this range apart (about ten
/// ticks), so that ranges such as 4.50732..4.50739 are not printed as identical labels; on
/// log axes only at 1, 2 and 5 times a power of ten (the others stay unlabelled), in 1e-3
/// form unless the whole axis lies within 0.01..1e4.
fn ticks((lo, hi): (f64, f64), log: bool) -> impl Fn(&f64) -> String {
    let decimals = (-((hi - lo) / 10.0).log10().floor()).clamp(0.0, 12.0) as usize;
    let plain = lo >= 0.01 && hi <= 1e4;
    move |v: &f64| {
        if log {
            let exponent = v.abs().log10().floor();
            let leading = (v.abs() / 10f64.powf(exponent)).round() as i64;
            if ![1, 2, 5].contains(&leading) {
                String::new()
            } else if plain {
                format!("{:.*}", (-exponent).max(0.0) as usize, v)
            } else {
                format!("{v:.0e}")
            }
        } else {
            // a tick at -1e-17 would print as "-0.0"
            let zero_below = 0.5 * 10f64.powi(-(decimals as i32));
            format!("{:.*}", decimals, if v.abs() < zero_below { 0.0 } else { *v })
        }
    }
}

/// Registers DejaVu Sans for figure text once per process (every figure writer calls it).
pub fn register_font() -> Result<()> {
    static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            let bytes = std::fs::read(FONT_PATH)
                .map_err(|e| format!("font {FONT_PATH} is needed for figure text: {e} (install fonts-dejavu-core)"))?;
            // plotters keeps fonts for the life of the process and needs 'static data.
            let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
            plotters::style::register_font(FONT_FAMILY, FontStyle::Normal, bytes)
                .map_err(|_| format!("{FONT_PATH} is not a usable TrueType font"))
        })
        .clone()
        .map_err(|e| anyhow!(e))
}

/// One data series of a [`Panel`].
#[derive(Clone, Debug)]
pub struct Series {
    pub label: String,
    pub points: Points,
    /// Draw a marker at every point (for sparse data such as a refinement study).
    pub markers: bool,
}

impl Series {
    pub fn line(label: impl Into<String>, points: Points) -> Self {
        Series { label: label.into(), points, markers: false }
    }

    pub fn line_with_markers(label: impl Into<String>, points: Points) -> Self {
        Series { label: label.into(), points, markers: true }
    }
}

/// A dashed reference line across a [`Panel`] (a target value, an interval boundary).
#[derive(Clone, Debug)]
pub struct RefLine {
    pub label: String,
    pub value: f64,
}

/// A plain line chart: axes with labels (include the unit, e.g. "time [s]"), series in the
/// palette's colours in turn and dashed reference lines.
#[derive(Clone, Debug)]
pub struct Panel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// Horizontal lines y = value.
    pub targets: Vec<RefLine>,
    /// Vertical lines x = value.
    pub x_markers: Vec<RefLine>,
    /// Axis ranges; `None` fits the data and reference lines (x tight, y with a 5 % margin).
    pub x_range: Option<(f64, f64)>,
    pub y_range: Option<(f64, f64)>,
    /// Logarithmic y axis over whole decades (non-positive values are left out of the range).
    pub log_y: bool,
}

impl Panel {
    pub fn new(title: impl Into<String>, x_label: impl Into<String>, y_label: impl Into<String>) -> Self {
        Panel {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: Vec::new(),
            targets: Vec::new(),
            x_markers: Vec::new(),
            x_range: None,
            y_range: None,
            log_y: false,
        }
    }

    pub fn with_series(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    pub fn with_target(mut self, label: impl Into<String>, y: f64) -> Self {
        self.targets.push(RefLine { label: label.into(), value: y });
        self
    }

    pub fn with_x_marker(mut self, label: impl Into<String>, x: f64) -> Self {
        self.x_markers.push(RefLine { label: label.into(), value: x });
        self
    }

    pub fn with_x_range(mut self, lo: f64, hi: f64) -> Self {
        self.x_range = Some((lo, hi));
        self
    }

    pub fn with_log_y(mut self) -> Self {
        self.log_y = true;
        self
    }

    /// The panel as a [`Chart`]: markers under their line's legend entry, references after
    /// the series, the legend upper right, the ranges fitted as documented on the fields.
    pub fn chart(&self) -> Chart {
        let mut chart = Chart::new(&self.title, &self.x_label, &self.y_label);
        chart.legend = Some(SeriesLabelPosition::UpperRight);
        for (i, s) in self.series.iter().enumerate() {
            let colour = CYCLE[i % CYCLE.len()];
            chart = chart.line(&s.label, s.points.clone(), colour, Stroke::Solid);
            if s.markers {
                chart = chart.sized_markers("", s.points.clone(), colour, Shape::Circle, 4);
            }
        }
        for t in &self.targets {
            chart = chart.target(&t.label, t.value, DARK_GREY);
        }
        for m in &self.x_markers {
            chart = chart.reference(&m.label, m.value, false, DARK_GREY, Stroke::Dashed);
        }
        chart.log_y = self.log_y;
        let x_range = self.x_range.or_else(|| chart.extent(None)[0].map(|r| pad(r, 0.0, false)));
        let y_range = self.y_range.or_else(|| {
            chart.extent(x_range)[1].map(|r| if self.log_y { decades(r) } else { pad(r, 0.05, false) })
        });
        chart.x_range = x_range;
        chart.y_range = y_range;
        chart
    }
}

/// [`Panel`]s laid out row by row.
pub type Figure = Sheet<Panel>;

impl Figure {
    /// Writes `<stem>.png` and `<stem>.svg`; returns both paths. Refuses non-finite points.
    pub fn write(&self, stem: &Path) -> Result<Vec<PathBuf>> {
        for panel in &self.charts {
            for series in &panel.series {
                if series.points.iter().any(|(x, y)| !x.is_finite() || !y.is_finite()) {
                    bail!("series '{}' of panel '{}' has non-finite points", series.label, panel.title);
                }
            }
        }
        let sheet = Sheet { charts: self.charts.iter().map(Panel::chart).collect(), columns: self.columns, panel_px: self.panel_px };
        sheet.write(stem)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_every_layer_kind_with_its_legend() {
        let dir = std::env::temp_dir().join(format!("plot-layers-test-{}", std::process::id()));
        let line: Points = (0..50).map(|k| (k as f64, (k as f64 * 0.2).sin())).collect();
        let lower: Points = line.iter().map(|&(x, y)| (x, y - 0.3)).collect();
        let upper: Points = line.iter().map(|&(x, y)| (x, y + 0.3)).collect();
        let times: Vec<f64> = line.iter().map(|p| p.0).collect();
        let sheet = Sheet::new(
            vec![
                Chart::new("band", "time [s]", "pitch [deg]")
                    .band("mean +- 1 sigma", lower, upper, BLUE, 0.25)
                    .line("solid", line.clone(), BLUE, Stroke::Solid)
                    .line("dashed", line.clone(), ORANGE, Stroke::Dashed)
                    .target("target 0.5 deg", 0.5, GREY)
                    .event("phase 4", 20.0, GREY),
                Chart::new("markers", "Q_max [L/s]", "cargo [kg]")
                    .markers("pass", vec![(10.0, 500.0)], GREEN, Shape::Circle)
                    .markers("fail", vec![(20.0, 1000.0)], RED, Shape::Cross)
                    .markers("open", vec![(15.0, 700.0)], BLUE, Shape::OpenCircle)
                    .text("Pi = 1", (12.0, 900.0), GREY),
                Chart::new("path", "x_cg [mm]", "z_cg [mm]").gradient(
                    line.clone(),
                    times,
                    vec![("t = 0 s".into(), 0.0), ("t = 49 s".into(), 49.0)],
                ),
                Chart::new("log", "runs n [-]", "amplitude [deg/s]")
                    .line("decay", (1..100).map(|k| (k as f64, 1.0 / k as f64)).collect(), GREEN, Stroke::Dotted)
                    .log_x()
                    .log_y(),
            ],
            2,
        );
        let paths = sheet.write(&dir.join("fig")).unwrap();
        let svg = std::fs::read_to_string(&paths[1]).unwrap();
        for text in ["time [s]", "pitch [deg]", "mean +- 1 sigma", "dashed", "target 0.5 deg", "fail", "Pi = 1", "t = 49 s", "runs n [-]"] {
            assert!(svg.contains(text), "svg lacks '{text}'");
        }
        assert_eq!(&std::fs::read(&paths[0]).unwrap()[1..4], b"PNG");
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn figures_write_png_and_svg_with_labels_legend_and_references() {
        let dir = std::env::temp_dir().join(format!("plot-figure-test-{}", std::process::id()));
        let sine: Points = (0..=100).map(|k| (k as f64 * 0.01, (k as f64 * 0.1).sin())).collect();
        let fig = Figure::new(
            vec![
                Panel::new("Sine", "time [s]", "amplitude [m]")
                    .with_series(Series::line("sin(10 t)", sine))
                    .with_target("target 0.5 m", 0.5)
                    .with_x_marker("t = 0.3 s", 0.3),
                Panel::new("Steps", "cells [-]", "value [kN]")
                    .with_series(Series::line_with_markers("peak", vec![(25.0, 4.50732), (200.0, 4.50739)])),
                Panel::new("Decades", "cells [-]", "difference [%]")
                    .with_series(Series::line_with_markers("log", vec![(25.0, 1.5e-3), (100.0, 2.2e-4)]))
                    .with_log_y(),
            ],
            3,
        );
        let paths = fig.write(&dir.join("figure")).unwrap();
        let png = std::fs::read(&paths[0]).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        // Width and height from the PNG header: three panels side by side.
        assert_eq!(u32::from_be_bytes(png[16..20].try_into().unwrap()), 2700);
        assert_eq!(u32::from_be_bytes(png[20..24].try_into().unwrap()), 560);
        let svg = std::fs::read_to_string(&paths[1]).unwrap();
        for text in ["time [s]", "amplitude [m]", "sin(10 t)", "target 0.5 m", "t = 0.3 s", "cells [-]", "peak", "1e-3"] {
            assert!(svg.contains(text), "svg lacks '{text}'");
        }
        // The 1e-4-wide range still gets distinct tick labels.
        assert!(svg.contains("4.50735"), "fine tick labels missing");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn panels_keep_their_look_as_charts() {
        let panel = Panel::new("p", "x [m]", "y [m]")
            .with_series(Series::line("a", vec![(0.0, 1.0), (10.0, 3.0)]))
            .with_series(Series::line_with_markers("b", vec![(2.0, 2.0), (4.0, 2.5)]))
            .with_target("target", 5.0);
        let chart = panel.chart();
        // x tight on the data, y with a 5 % margin over data and target (1..5)
        assert_eq!(chart.x_range, Some((0.0, 10.0)));
        assert_eq!(chart.y_range, Some((0.8, 5.2)));
        assert!(matches!(chart.legend, Some(SeriesLabelPosition::UpperRight)));
        let colours: Vec<RGBColor> =
            chart.layers.iter().filter_map(|l| if let Layer::Line { colour, .. } = l { Some(*colour) } else { None }).collect();
        assert_eq!(colours, [BLUE, ORANGE]);
        assert!(chart.layers.iter().any(|l| matches!(l, Layer::Markers { label, size: 4, .. } if label.is_empty())));
        let log = Panel::new("l", "x [-]", "y [-]").with_series(Series::line("d", vec![(1.0, 1.5e-4), (2.0, 6e-3)])).with_log_y().chart();
        let (lo, hi) = log.y_range.unwrap();
        assert!((lo / 1e-4 - 1.0).abs() < 1e-5 && (hi / 1e-2 - 1.0).abs() < 1e-5, "{lo} {hi}");
    }

    #[test]
    fn rejects_non_finite_points() {
        let fig = Figure::new(vec![Panel::new("bad", "x [m]", "y [m]").with_series(Series::line("nan", vec![(0.0, f64::NAN)]))], 1);
        let err = fig.write(Path::new("/nonexistent/never-written")).unwrap_err();
        assert!(err.to_string().contains("non-finite"), "{err}");
    }

    #[test]
    fn tick_labels_resolve_the_range() {
        let f = ticks((4.50732, 4.50739), false);
        assert_eq!(f(&4.507345), "4.507345");
        assert_eq!(ticks((0.0, 2000.0), false)(&1500.0), "1500");
        assert_eq!(ticks((-1.0, 1.0), false)(&-1e-17), "0.0");
    }

    #[test]
    fn log_ticks_are_labelled_at_1_2_5_only() {
        let f = ticks((0.1, 2000.0), true);
        let labels: Vec<String> = [1.0, 2.0, 3.0, 5.0, 0.7000000000000001, 0.2, 20.0, 90.0, 100.0].iter().map(|v| f(v)).collect();
        assert_eq!(labels, ["1", "2", "", "5", "", "0.2", "20", "", "100"]);
        // an axis reaching below 0.01 is labelled in exponent form throughout
        let f = ticks((1e-4, 1.0), true);
        let labels: Vec<String> = [2e-4, 3e-4, 1e-2, 0.5, 1.0].iter().map(|v| f(v)).collect();
        assert_eq!(labels, ["2e-4", "", "1e-2", "5e-1", "1e0"]);
    }

    #[test]
    fn viridis_runs_from_dark_blue_to_yellow() {
        assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
        assert_eq!(viridis(1.0), RGBColor(253, 231, 37));
        assert_eq!(viridis(0.5), RGBColor(33, 145, 140));
        assert_eq!(viridis(f64::NAN), viridis(0.0));
    }
}
