//! One set of axes: data types, autoscaling, layout and rendering.

use crate::cells::{Cells, MISSING_COLOR};
use crate::color::Color;
use crate::svg::{self, num, text, text_width, Anchor};
use crate::ticks::{nice_ticks, widen_degenerate, Ticks};

/// Outer padding of a chart (px).
const PAD_PX: f64 = 8.0;
/// Font sizes (px).
const TITLE_FONT_PX: f64 = 14.0;
const LABEL_FONT_PX: f64 = 12.0;
const TICK_FONT_PX: f64 = 11.0;
const LEGEND_FONT_PX: f64 = 11.0;
/// Length of the outward tick marks (px).
const TICK_LEN_PX: f64 = 4.0;
/// Legend geometry (px): swatch length, gap to text, row height.
const SWATCH_PX: f64 = 24.0;
const SWATCH_GAP_PX: f64 = 6.0;
const LEGEND_ROW_PX: f64 = 16.0;
/// A legend wider than this fraction of the chart goes below the axes
/// instead of to the right, so it never covers data.
const LEGEND_RIGHT_MAX_FRACTION: f64 = 0.3;
/// Autoscale margin on each side, as a fraction of the data span.
const AUTOSCALE_MARGIN: f64 = 0.05;
/// Extra margin above the data of a chart with landmarks, as a fraction of
/// the span: room for a name over a landmark at the top (a lip).
const MARK_HEADROOM: f64 = 0.1;
/// Smallest drawable chart (px); smaller or non-finite sizes are raised to it.
const MIN_WIDTH_PX: f64 = 160.0;
const MIN_HEIGHT_PX: f64 = 120.0;
/// Smallest plot area (px), whatever the margins.
const MIN_PLOT_PX: f64 = 20.0;
/// Preferred pixels between ticks.
const X_TICK_SPACING_PX: f64 = 70.0;
const Y_TICK_SPACING_PX: f64 = 36.0;
/// Colours of the scaffolding.
const GRID_COLOR: &str = "#e0e0e0";
const FRAME_COLOR: &str = "#444444";
const MUTED_TEXT_COLOR: &str = "#555555";
/// Landmark triangles and their names: dark grey, away from every data colour.
const MARK_COLOR: &str = "#333333";
const MARK_FONT_PX: f64 = 10.0;
/// Colour bar of a heat map (px): gap from the plot, bar width, slices of its gradient.
const COLORBAR_GAP_PX: f64 = 14.0;
const COLORBAR_W_PX: f64 = 14.0;
const COLORBAR_SLICES: usize = 60;
/// Text inside heat-map cells (px).
const CELL_FONT_PX: f64 = 10.0;

/// Stroke pattern of a line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Dash {
    /// Continuous.
    #[default]
    Solid,
    /// Long dashes (4 × the line width, gaps 3 × the width).
    Dashed,
    /// Round dots spaced 2.5 × the line width.
    Dotted,
}

/// Which y axis a series or reference line is measured against.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Axis {
    /// The left axis (`Chart::y_label`).
    #[default]
    Left,
    /// The right axis (`Chart::y2_label`); autoscaled independently.
    Right,
}

/// How a series is drawn. Series are drawn in the order of
/// [`Chart::series`], so put filled styles first.
#[derive(Debug, Clone, PartialEq)]
pub enum Style {
    /// A polyline through the points; `width` in px. A non-finite point ends
    /// the current segment and the next finite point starts a new one. A
    /// segment of a single point is drawn as a dot.
    Line {
        /// Stroke colour.
        color: Color,
        /// Stroke width (px).
        width: f64,
        /// Stroke pattern.
        dash: Dash,
    },
    /// A circle at each finite point; `radius` in px.
    Markers {
        /// Fill colour.
        color: Color,
        /// Circle radius (px).
        radius: f64,
    },
    /// A vertical bar from y = 0 to each finite point's y, centred on its x;
    /// `width` in **data units of x** (e.g. metres). If 0 is outside the y
    /// range, bars start at the nearest edge of the axes. Autoscale includes
    /// y = 0 for bar series.
    Bars {
        /// Fill colour.
        color: Color,
        /// Bar width in data units of x.
        width: f64,
    },
    /// The region between the points and the line y = 0, filled. If y = 0
    /// is outside the y range, the fill goes to the nearest edge of the axes
    /// (usually the bottom). Non-finite points split the area into separate
    /// pieces. `opacity` is 0 (invisible) to 1 (opaque).
    Area {
        /// Fill colour.
        color: Color,
        /// Fill opacity, 0 to 1.
        opacity: f64,
    },
    /// The region between the series' points (the upper edge) and `lower`
    /// (another polyline, e.g. the ground under a landing surface), filled as
    /// one polygon: the points in order, then `lower` in reverse order.
    /// Non-finite points in either edge are skipped. `opacity` is 0 to 1.
    Band {
        /// Fill colour.
        color: Color,
        /// Fill opacity, 0 to 1.
        opacity: f64,
        /// The other edge of the band, in data units, ordered like the
        /// series' points (typically by increasing x).
        lower: Vec<(f64, f64)>,
    },
}

impl Style {
    /// The style's main colour.
    pub fn color(&self) -> Color {
        match self {
            Style::Line { color, .. }
            | Style::Markers { color, .. }
            | Style::Bars { color, .. }
            | Style::Area { color, .. }
            | Style::Band { color, .. } => *color,
        }
    }
}

/// One data series: points in data units, drawn in one style.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text; an empty label keeps the series out of the legend.
    pub label: String,
    /// `(x, y)` in the chart's data units. Non-finite coordinates are
    /// allowed: they break lines and are skipped otherwise.
    pub points: Vec<(f64, f64)>,
    /// How the series is drawn.
    pub style: Style,
    /// Which y axis the y values belong to.
    pub axis: Axis,
}

impl Series {
    /// A solid line, 1.5 px wide, on the left axis.
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>, color: Color) -> Self {
        Self::new(label, points, Style::Line { color, width: 1.5, dash: Dash::Solid })
    }

    /// Circles of radius 3 px, on the left axis.
    pub fn markers(label: impl Into<String>, points: Vec<(f64, f64)>, color: Color) -> Self {
        Self::new(label, points, Style::Markers { color, radius: 3.0 })
    }

    /// Bars `width` data units of x wide, from y = 0, on the left axis.
    pub fn bars(label: impl Into<String>, points: Vec<(f64, f64)>, color: Color, width: f64) -> Self {
        Self::new(label, points, Style::Bars { color, width })
    }

    /// A series in any style on the left axis.
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>, style: Style) -> Self {
        Series { label: label.into(), points, style, axis: Axis::Left }
    }

    /// The same series measured against the right axis.
    pub fn on_right(mut self) -> Self {
        self.axis = Axis::Right;
        self
    }

    /// The same series with a dash pattern (lines only; other styles are
    /// returned unchanged).
    pub fn dashed(mut self, pattern: Dash) -> Self {
        if let Style::Line { dash, .. } = &mut self.style {
            *dash = pattern;
        }
        self
    }
}

/// A horizontal reference line across the whole plot, e.g. the 1.5 m EFH
/// criterion. Included in autoscale.
#[derive(Debug, Clone, PartialEq)]
pub struct HLine {
    /// Height in the data units of `axis`.
    pub y: f64,
    /// Legend text; empty keeps it out of the legend.
    pub label: String,
    /// Stroke colour.
    pub color: Color,
    /// Stroke pattern.
    pub dash: Dash,
    /// Which y axis `y` belongs to.
    pub axis: Axis,
}

impl HLine {
    /// A dashed reference line on the left axis.
    pub fn new(y: f64, label: impl Into<String>, color: Color) -> Self {
        HLine { y, label: label.into(), color, dash: Dash::Dashed, axis: Axis::Left }
    }
}

/// One set of axes with its series, reference lines and legend.
///
/// The legend (every series and reference line with a non-empty label) is
/// placed outside the plot area: at the right when it is narrow, otherwise
/// below the x-axis label.
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    /// Title above the axes; may be empty (e.g. inside a titled `Figure`).
    pub title: String,
    /// x-axis label including units, e.g. `"x (m)"`.
    pub x_label: String,
    /// Left y-axis label including units.
    pub y_label: String,
    /// Right y-axis label; a right axis is drawn when this is set or any
    /// series or reference line uses [`Axis::Right`].
    pub y2_label: Option<String>,
    /// Data series, drawn in order.
    pub series: Vec<Series>,
    /// Horizontal reference lines, drawn over the series.
    pub hlines: Vec<HLine>,
    /// For geometry: one data unit in x has the same pixel length as one data
    /// unit in y (left axis). One of the two ranges, autoscaled or given, is
    /// widened symmetrically to achieve it; neither is ever shrunk.
    pub equal_aspect: bool,
    /// Fixed x range (data units) instead of autoscale. Reversed bounds are
    /// swapped, equal bounds widened, non-finite bounds ignored.
    pub x_range: Option<(f64, f64)>,
    /// Fixed left y range, same rules as `x_range`. The right axis is always
    /// autoscaled.
    pub y_range: Option<(f64, f64)>,
    /// Named points (landmarks: lip, knuckle, landing point, bucket), drawn
    /// over the data as a small triangle with the name above it.
    pub marks: Vec<Mark>,
    /// A heat map drawn under the series, with its colour bar at the right
    /// of the plot (the legend then goes below).
    pub cells: Option<Cells>,
}

/// A named point of a chart, in data units of the left axis.
#[derive(Debug, Clone, PartialEq)]
pub struct Mark {
    /// x, data units.
    pub x: f64,
    /// y, data units (left axis).
    pub y: f64,
    /// The name written above the point.
    pub label: String,
}

impl Chart {
    /// An empty chart with a title and axis labels (include units).
    pub fn new(title: impl Into<String>, x_label: impl Into<String>, y_label: impl Into<String>) -> Self {
        Chart {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            y2_label: None,
            series: Vec::new(),
            hlines: Vec::new(),
            equal_aspect: false,
            x_range: None,
            y_range: None,
            marks: Vec::new(),
            cells: None,
        }
    }

    /// Draws `cells` as a heat map under the series, with a colour bar.
    pub fn with_cells(mut self, cells: Cells) -> Self {
        self.cells = Some(cells);
        self
    }

    /// The chart in other display units: every x multiplied by `kx`, every
    /// left-axis y by `ky` (points, band edges, bar widths, reference lines,
    /// marks, fixed ranges), e.g. metres to feet. Labels are the caller's.
    pub fn scaled(mut self, kx: f64, ky: f64) -> Self {
        for s in &mut self.series {
            let k2 = if s.axis == Axis::Left { ky } else { 1.0 };
            for p in &mut s.points {
                *p = (p.0 * kx, p.1 * k2);
            }
            match &mut s.style {
                Style::Band { lower, .. } => {
                    for p in lower.iter_mut() {
                        *p = (p.0 * kx, p.1 * k2);
                    }
                }
                Style::Bars { width, .. } => *width *= kx,
                _ => {}
            }
        }
        for h in self.hlines.iter_mut().filter(|h| h.axis == Axis::Left) {
            h.y *= ky;
        }
        for m in &mut self.marks {
            (m.x, m.y) = (m.x * kx, m.y * ky);
        }
        if let Some(c) = &mut self.cells {
            c.xs.iter_mut().for_each(|x| *x *= kx);
            c.ys.iter_mut().for_each(|y| *y *= ky);
        }
        self.x_range = self.x_range.map(|(a, b)| (a * kx, b * kx));
        self.y_range = self.y_range.map(|(a, b)| (a * ky, b * ky));
        self
    }

    /// Marks a named point (a landmark) at (x, y), data units.
    pub fn mark(mut self, x: f64, y: f64, label: impl Into<String>) -> Self {
        self.marks.push(Mark { x, y, label: label.into() });
        self
    }

    /// Adds a series.
    pub fn with(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    /// Adds a solid line, 1.5 px wide, on the left axis.
    pub fn line(self, label: impl Into<String>, points: Vec<(f64, f64)>, color: Color) -> Self {
        self.with(Series::line(label, points, color))
    }

    /// Adds markers (radius 3 px) on the left axis.
    pub fn markers(self, label: impl Into<String>, points: Vec<(f64, f64)>, color: Color) -> Self {
        self.with(Series::markers(label, points, color))
    }

    /// Adds bars `width` data units of x wide on the left axis.
    pub fn bars(self, label: impl Into<String>, points: Vec<(f64, f64)>, color: Color, width: f64) -> Self {
        self.with(Series::bars(label, points, color, width))
    }

    /// Adds a filled band between `upper` and `lower` (opacity 0.35) on the
    /// left axis, e.g. snow between a landing surface and the ground.
    pub fn band(self, label: impl Into<String>, upper: Vec<(f64, f64)>, lower: Vec<(f64, f64)>, color: Color) -> Self {
        self.with(Series::new(label, upper, Style::Band { color, opacity: 0.35, lower }))
    }

    /// Adds a dashed horizontal reference line on the left axis.
    pub fn hline(mut self, y: f64, label: impl Into<String>, color: Color) -> Self {
        self.hlines.push(HLine::new(y, label, color));
        self
    }

    /// Sets the right-axis label.
    pub fn with_y2_label(mut self, label: impl Into<String>) -> Self {
        self.y2_label = Some(label.into());
        self
    }

    /// Makes one data unit the same pixel length in x and y.
    pub fn with_equal_aspect(mut self) -> Self {
        self.equal_aspect = true;
        self
    }

    /// Fixes the x range (data units).
    pub fn with_x_range(mut self, lo: f64, hi: f64) -> Self {
        self.x_range = Some((lo, hi));
        self
    }

    /// Fixes the left y range (data units).
    pub fn with_y_range(mut self, lo: f64, hi: f64) -> Self {
        self.y_range = Some((lo, hi));
        self
    }

    /// A standalone SVG document of this chart, `width_px` × `height_px`
    /// (raised to at least 160 × 120 px).
    pub fn to_svg(&self, width_px: f64, height_px: f64) -> String {
        let w = sanitize_size(width_px, MIN_WIDTH_PX);
        let h = sanitize_size(height_px, MIN_HEIGHT_PX);
        let mut out = String::new();
        svg::open_document(&mut out, w, h);
        self.render_into(&mut out, w, h, "c0");
        svg::close_document(&mut out);
        out
    }

    /// The colour bar's ticks (values inside the scale).
    fn colorbar_ticks(&self, target: usize) -> Option<Ticks> {
        let c = self.cells.as_ref()?;
        let (lo, hi) = widen_degenerate(c.scale.lo, c.scale.hi);
        let mut t = nice_ticks(lo, hi, target);
        let eps = (hi - lo) * 1e-9;
        t.values.retain(|v| *v >= lo - eps && *v <= hi + eps);
        Some(t)
    }

    /// Room the colour bar takes right of the plot (px), 0 without cells.
    fn colorbar_width(&self) -> f64 {
        let Some(t) = self.colorbar_ticks(5) else { return 0.0 };
        let labels = t.labels().iter().map(|l| text_width(l, TICK_FONT_PX)).fold(0.0, f64::max);
        COLORBAR_GAP_PX + COLORBAR_W_PX + TICK_LEN_PX + 2.0 + labels + 6.0 + LABEL_FONT_PX + PAD_PX
    }

    /// The colour bar right of the plot frame `f`: the gradient (bottom = the
    /// scale's low end), its ticks and label, and the level as a line in the
    /// criterion colour.
    fn render_colorbar(&self, out: &mut String, f: Rect) {
        let (Some(c), Some(t)) = (&self.cells, self.colorbar_ticks(y_tick_target(f.h).min(6))) else { return };
        let (lo, hi) = widen_degenerate(c.scale.lo, c.scale.hi);
        let x0 = f.x + f.w + COLORBAR_GAP_PX;
        let map = |v: f64| f.y + f.h - (v - lo) / (hi - lo) * f.h;
        out.push_str("<g class=\"colorbar\" stroke-width=\"0.6\">\n");
        let slice_h = f.h / COLORBAR_SLICES as f64;
        for i in 0..COLORBAR_SLICES {
            let v = lo + (hi - lo) * (i as f64 + 0.5) / COLORBAR_SLICES as f64;
            out.push_str(&format!(
                "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{4}\" stroke=\"{4}\"/>\n",
                num(x0),
                num(f.y + f.h - (i + 1) as f64 * slice_h),
                num(COLORBAR_W_PX),
                num(slice_h),
                c.scale.color(v).hex()
            ));
        }
        out.push_str("</g>\n");
        out.push_str(&format!(
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"{FRAME_COLOR}\" stroke-width=\"1\"/>\n",
            num(x0),
            num(f.y),
            num(COLORBAR_W_PX),
            num(f.h)
        ));
        let mut labels_w: f64 = 0.0;
        let right = x0 + COLORBAR_W_PX;
        for (v, label) in t.values.iter().zip(t.labels()) {
            let py = map(*v);
            tick_mark(out, right, py, right + TICK_LEN_PX, py);
            labels_w = labels_w.max(text_width(&label, TICK_FONT_PX));
            text(out, right + TICK_LEN_PX + 2.0, py + TICK_FONT_PX * 0.35, TICK_FONT_PX, Anchor::Start, "", &label);
        }
        if c.scale.mark_level && (lo..=hi).contains(&c.scale.level) {
            let py = map(c.scale.level);
            out.push_str(&format!(
                "<line class=\"colorbar-level\" x1=\"{}\" y1=\"{2}\" x2=\"{}\" y2=\"{2}\" stroke=\"{3}\" stroke-width=\"2.50\"/>\n",
                num(x0 - 3.0),
                num(right + 3.0),
                num(py),
                Color::CRITERION.hex()
            ));
        }
        if !c.label.is_empty() {
            let lx = right + TICK_LEN_PX + 2.0 + labels_w + 6.0 + LABEL_FONT_PX * 0.8;
            let cy = f.y + f.h / 2.0;
            text(
                out,
                lx,
                cy,
                LABEL_FONT_PX,
                Anchor::Middle,
                &format!("transform=\"rotate(-90 {} {})\"", num(lx), num(cy)),
                &c.label,
            );
        }
    }

    fn has_right_axis(&self) -> bool {
        self.y2_label.is_some()
            || self.series.iter().any(|s| s.axis == Axis::Right)
            || self.hlines.iter().any(|h| h.axis == Axis::Right)
    }

    fn legend_entries(&self) -> Vec<LegendEntry> {
        let mut entries = Vec::new();
        for s in self.series.iter().filter(|s| !s.label.is_empty()) {
            let swatch = match &s.style {
                Style::Line { color, width, dash } => Swatch::Line { color: *color, width: *width, dash: *dash },
                Style::Markers { color, radius } => Swatch::Marker { color: *color, radius: *radius },
                Style::Bars { color, .. } => Swatch::Rect { color: *color, opacity: 1.0 },
                Style::Area { color, opacity } | Style::Band { color, opacity, .. } => {
                    Swatch::Rect { color: *color, opacity: *opacity }
                }
            };
            entries.push(LegendEntry { label: s.label.clone(), swatch });
        }
        if let Some(c) = self.cells.as_ref().filter(|c| c.has_missing() && !c.missing_label.is_empty()) {
            entries.push(LegendEntry {
                label: c.missing_label.clone(),
                swatch: Swatch::Rect { color: MISSING_COLOR, opacity: 1.0 },
            });
        }
        for h in self.hlines.iter().filter(|h| !h.label.is_empty()) {
            entries.push(LegendEntry {
                label: h.label.clone(),
                swatch: Swatch::Line { color: h.color, width: 1.5, dash: h.dash },
            });
        }
        entries
    }

    /// Data extent of everything on the x axis, the left and the right axis.
    fn data_extents(&self) -> (Extent, Extent, Extent) {
        let (mut x, mut left, mut right) = (Extent::default(), Extent::default(), Extent::default());
        for s in &self.series {
            let y = match s.axis {
                Axis::Left => &mut left,
                Axis::Right => &mut right,
            };
            let mut any_finite = false;
            for &(px, py) in &s.points {
                if !(px.is_finite() && py.is_finite()) {
                    continue;
                }
                any_finite = true;
                match &s.style {
                    Style::Bars { width, .. } if width.is_finite() => {
                        x.add(px - width.abs() / 2.0);
                        x.add(px + width.abs() / 2.0);
                    }
                    _ => x.add(px),
                }
                y.add(py);
            }
            match &s.style {
                Style::Bars { .. } if any_finite => {
                    y.add(0.0);
                    y.pinned_zero = true;
                }
                Style::Band { lower, .. } => {
                    for &(px, py) in lower.iter().filter(|p| p.0.is_finite() && p.1.is_finite()) {
                        x.add(px);
                        y.add(py);
                    }
                }
                _ => {}
            }
        }
        for h in self.hlines.iter().filter(|h| h.y.is_finite()) {
            match h.axis {
                Axis::Left => left.add(h.y),
                Axis::Right => right.add(h.y),
            }
        }
        for m in self.marks.iter().filter(|m| m.x.is_finite() && m.y.is_finite()) {
            x.add(m.x);
            left.add(m.y);
            left.headroom = true;
        }
        if let Some(((x0, x1), (y0, y1))) = self.cells.as_ref().and_then(Cells::extent) {
            x.add(x0);
            x.add(x1);
            left.add(y0);
            left.add(y1);
            x.tight = true;
            left.tight = true;
        }
        (x, left, right)
    }

    /// The x and left-y ranges before any equal-aspect widening (data units).
    pub(crate) fn base_ranges(&self) -> ((f64, f64), (f64, f64)) {
        let (x_ext, left_ext, _) = self.data_extents();
        (resolve_range(self.x_range, &x_ext), resolve_range(self.y_range, &left_ext))
    }

    /// Computes where everything goes for a `w` × `h` px chart.
    pub(crate) fn layout(&self, w: f64, h: f64) -> Layout {
        self.layout_with(w, h, None)
    }

    /// As [`Chart::layout`], with the left and right margins (px) forced, so
    /// that charts stacked in one figure share their plot width.
    pub(crate) fn layout_with(&self, w: f64, h: f64, margins: Option<(f64, f64)>) -> Layout {
        let entries = self.legend_entries();
        let (x_ext, left_ext, right_ext) = self.data_extents();
        let no_data = x_ext.range().is_none() && left_ext.range().is_none() && right_ext.range().is_none();

        let x_base = resolve_range(self.x_range, &x_ext);
        let y_base = resolve_range(self.y_range, &left_ext);
        let right_axis = self.has_right_axis();
        let y2_range = if right_ext.range().is_some() { resolve_range(None, &right_ext) } else { y_base };

        let top = if self.title.is_empty() { PAD_PX + TICK_FONT_PX / 2.0 } else { PAD_PX + TITLE_FONT_PX + 10.0 };

        // Legend: to the right if narrow and short enough, else below.
        let entry_widths: Vec<f64> =
            entries.iter().map(|e| SWATCH_PX + SWATCH_GAP_PX + text_width(&e.label, LEGEND_FONT_PX)).collect();
        let right_legend_w = entry_widths.iter().cloned().fold(0.0, f64::max) + 2.0 * PAD_PX;
        let right_legend_h = entries.len() as f64 * LEGEND_ROW_PX + PAD_PX;
        let colorbar_w = self.colorbar_width();
        let legend_at_right = !entries.is_empty()
            && colorbar_w == 0.0
            && right_legend_w <= w * LEGEND_RIGHT_MAX_FRACTION
            && right_legend_h <= h - top - PAD_PX;
        let (legend_right_w, legend_below_h, below_rows) = if entries.is_empty() {
            (0.0, 0.0, Vec::new())
        } else if legend_at_right {
            (right_legend_w + PAD_PX, 0.0, Vec::new())
        } else {
            let rows = flow_rows(&entry_widths, w - 2.0 * PAD_PX - 2.0 * PAD_PX);
            (0.0, rows.len() as f64 * LEGEND_ROW_PX + PAD_PX + 4.0, rows)
        };

        let bottom = TICK_LEN_PX
            + TICK_FONT_PX
            + 6.0
            + if self.x_label.is_empty() { 0.0 } else { LABEL_FONT_PX + 4.0 }
            + PAD_PX
            + legend_below_h;

        // Margins depend on tick labels, which depend on the ranges, which
        // (with equal aspect) depend on the plot size: two passes settle it,
        // and the aspect is applied last with the final plot size so it is
        // exact.
        let mut left = PAD_PX + 60.0;
        let mut right = PAD_PX + 30.0 + legend_right_w + colorbar_w;
        if let Some((l, r)) = margins {
            (left, right) = (l, r);
        }
        let mut ranges = (x_base, y_base);
        let mut ticks = (Ticks::default_for(x_base), Ticks::default_for(y_base), None);
        for pass in 0..3 {
            let pw = (w - left - right).max(MIN_PLOT_PX);
            let ph = (h - top - bottom).max(MIN_PLOT_PX);
            ranges = if self.equal_aspect { equalize(x_base, y_base, pw, ph) } else { (x_base, y_base) };
            let centres = self.cells.as_ref().filter(|c| c.centre_ticks);
            let xt =
                centres.and_then(|c| centre_ticks(&c.xs, ranges.0, pw, true)).unwrap_or_else(|| x_ticks(ranges.0, pw));
            let yt =
                centres.and_then(|c| centre_ticks(&c.ys, ranges.1, ph, false)).unwrap_or_else(|| y_ticks(ranges.1, ph));
            let y2t = right_axis.then(|| y_ticks(y2_range, ph));
            if pass == 2 {
                ticks = (xt, yt, y2t);
                break;
            }
            let max_label = |t: &Ticks| t.labels().iter().map(|l| text_width(l, TICK_FONT_PX)).fold(0.0, f64::max);
            let y_label_w = if self.y_label.is_empty() { 0.0 } else { LABEL_FONT_PX + 6.0 };
            left = PAD_PX + y_label_w + max_label(&yt) + TICK_LEN_PX + 4.0;
            // Half of the last x tick label may stick out right of the plot.
            let x_overhang = xt.labels().last().map(|l| text_width(l, TICK_FONT_PX) / 2.0).unwrap_or(0.0);
            right = match &y2t {
                Some(t) => {
                    let y2_label_w =
                        if self.y2_label.as_deref().unwrap_or("").is_empty() { 0.0 } else { LABEL_FONT_PX + 6.0 };
                    PAD_PX + y2_label_w + max_label(t) + TICK_LEN_PX + 4.0
                }
                None => PAD_PX + x_overhang,
            } + legend_right_w
                + colorbar_w;
            if let Some((l, r)) = margins {
                (left, right) = (l, r);
            }
        }

        let pw = (w - left - right).max(MIN_PLOT_PX);
        let ph = (h - top - bottom).max(MIN_PLOT_PX);
        let frame = Rect { x: left, y: top, w: pw, h: ph };
        let x = Scale::new(ranges.0, (left, left + pw));
        let y = Scale::new(ranges.1, (top + ph, top));
        let y2 = right_axis.then(|| Scale::new(y2_range, (top + ph, top)));

        let legend = if entries.is_empty() {
            None
        } else if legend_at_right {
            let bx = w - PAD_PX - right_legend_w;
            let positions = (0..entries.len())
                .map(|i| (bx + PAD_PX, top + PAD_PX / 2.0 + (i as f64 + 0.5) * LEGEND_ROW_PX))
                .collect();
            Some(Legend { rect: Rect { x: bx, y: top, w: right_legend_w, h: right_legend_h }, entries, positions })
        } else {
            let by = h - PAD_PX - legend_below_h + 4.0;
            let mut positions = vec![(0.0, 0.0); entries.len()];
            let row_w: Vec<f64> = below_rows
                .iter()
                .map(|r: &Vec<(usize, f64)>| r.last().map(|&(i, off)| off + entry_widths[i]).unwrap_or(0.0))
                .collect();
            let box_w = row_w.iter().cloned().fold(0.0, f64::max) + 2.0 * PAD_PX;
            let bx = (w - box_w) / 2.0;
            for (r, row) in below_rows.iter().enumerate() {
                for &(i, off) in row {
                    positions[i] = (bx + PAD_PX + off, by + PAD_PX / 2.0 + (r as f64 + 0.5) * LEGEND_ROW_PX);
                }
            }
            Some(Legend { rect: Rect { x: bx, y: by, w: box_w, h: legend_below_h - 4.0 }, entries, positions })
        };

        Layout { frame, x, y, y2, x_ticks: ticks.0, y_ticks: ticks.1, y2_ticks: ticks.2, legend, no_data }
    }

    /// Writes the chart's elements (no document wrapper) for a `w` × `h` px
    /// area at the origin. `id` must be unique within the document.
    pub(crate) fn render_into(&self, out: &mut String, w: f64, h: f64, id: &str) {
        self.render_into_with(out, w, h, id, None)
    }

    /// As [`Chart::render_into`] with forced margins (see [`Chart::layout_with`]).
    pub(crate) fn render_into_with(&self, out: &mut String, w: f64, h: f64, id: &str, margins: Option<(f64, f64)>) {
        let l = self.layout_with(w, h, margins);
        let f = l.frame;

        if !self.title.is_empty() {
            text(
                out,
                w / 2.0,
                PAD_PX + TITLE_FONT_PX,
                TITLE_FONT_PX,
                Anchor::Middle,
                "font-weight=\"bold\"",
                &self.title,
            );
        }

        // Grid.
        out.push_str(&format!("<g stroke=\"{GRID_COLOR}\" stroke-width=\"1\">\n"));
        for &v in &l.x_ticks.values {
            let px = l.x.map(v);
            out.push_str(&format!(
                "<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\"/>\n",
                num(px),
                num(f.y),
                num(f.y + f.h)
            ));
        }
        for &v in &l.y_ticks.values {
            let py = l.y.map(v);
            out.push_str(&format!(
                "<line x1=\"{1}\" y1=\"{0}\" x2=\"{2}\" y2=\"{0}\"/>\n",
                num(py),
                num(f.x),
                num(f.x + f.w)
            ));
        }
        out.push_str("</g>\n");

        // Data, clipped to the plot area.
        out.push_str(&format!(
            "<defs><clipPath id=\"{id}-plot\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath></defs>\n",
            num(f.x),
            num(f.y),
            num(f.w),
            num(f.h)
        ));
        out.push_str(&format!("<g clip-path=\"url(#{id}-plot)\">\n"));
        if let Some(c) = &self.cells {
            // Each cell stroked in its own colour, so neighbours overlap and no seam shows in print.
            out.push_str("<g class=\"cells\" stroke-width=\"0.6\">\n");
            for (x0, x1, y0, y1, color) in c.rects() {
                let (px0, px1, py0, py1) = (l.x.map(x0), l.x.map(x1), l.y.map(y0), l.y.map(y1));
                out.push_str(&format!(
                    "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{4}\" stroke=\"{4}\"/>\n",
                    num(px0.min(px1)),
                    num(py0.min(py1)),
                    num((px1 - px0).abs()),
                    num((py1 - py0).abs()),
                    color.hex()
                ));
            }
            out.push_str("</g>\n");
            render_cell_labels(out, c, &l);
        }
        for s in &self.series {
            let ys = match (s.axis, &l.y2) {
                (Axis::Right, Some(y2)) => y2,
                _ => &l.y,
            };
            render_series(out, s, &l.x, ys);
        }
        for hl in self.hlines.iter().filter(|h| h.y.is_finite()) {
            let ys = match (hl.axis, &l.y2) {
                (Axis::Right, Some(y2)) => y2,
                _ => &l.y,
            };
            let py = ys.map(hl.y);
            out.push_str(&format!(
                "<line class=\"hline\" x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"{3}\" stroke-width=\"1.50\"{4}/>\n",
                num(f.x),
                num(f.x + f.w),
                num(py),
                hl.color.hex(),
                dash_attrs(hl.dash, 1.5)
            ));
        }
        out.push_str("</g>\n");

        // Frame, ticks, tick labels.
        out.push_str(&format!(
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"{FRAME_COLOR}\" stroke-width=\"1\"/>\n",
            num(f.x),
            num(f.y),
            num(f.w),
            num(f.h)
        ));
        let bottom = f.y + f.h;
        for (v, label) in l.x_ticks.values.iter().zip(l.x_ticks.labels()) {
            let px = l.x.map(*v);
            tick_mark(out, px, bottom, px, bottom + TICK_LEN_PX);
            text(out, px, bottom + TICK_LEN_PX + TICK_FONT_PX, TICK_FONT_PX, Anchor::Middle, "", &label);
        }
        for (v, label) in l.y_ticks.values.iter().zip(l.y_ticks.labels()) {
            let py = l.y.map(*v);
            tick_mark(out, f.x - TICK_LEN_PX, py, f.x, py);
            text(out, f.x - TICK_LEN_PX - 2.0, py + TICK_FONT_PX * 0.35, TICK_FONT_PX, Anchor::End, "", &label);
        }
        let mut y2_labels_w = 0.0;
        if let (Some(t), Some(y2)) = (&l.y2_ticks, &l.y2) {
            let right = f.x + f.w;
            for (v, label) in t.values.iter().zip(t.labels()) {
                let py = y2.map(*v);
                tick_mark(out, right, py, right + TICK_LEN_PX, py);
                y2_labels_w = text_width(&label, TICK_FONT_PX).max(y2_labels_w);
                text(out, right + TICK_LEN_PX + 2.0, py + TICK_FONT_PX * 0.35, TICK_FONT_PX, Anchor::Start, "", &label);
            }
        }

        self.render_colorbar(out, f);

        // Axis labels.
        if !self.x_label.is_empty() {
            text(
                out,
                f.x + f.w / 2.0,
                bottom + TICK_LEN_PX + TICK_FONT_PX + 6.0 + LABEL_FONT_PX,
                LABEL_FONT_PX,
                Anchor::Middle,
                "",
                &self.x_label,
            );
        }
        let cy = f.y + f.h / 2.0;
        if !self.y_label.is_empty() {
            let lx = PAD_PX + LABEL_FONT_PX;
            text(
                out,
                lx,
                cy,
                LABEL_FONT_PX,
                Anchor::Middle,
                &format!("transform=\"rotate(-90 {} {})\"", num(lx), num(cy)),
                &self.y_label,
            );
        }
        if let Some(label) = self.y2_label.as_deref().filter(|s| !s.is_empty()) {
            let lx = f.x + f.w + TICK_LEN_PX + 2.0 + y2_labels_w + 4.0 + LABEL_FONT_PX;
            text(
                out,
                lx,
                cy,
                LABEL_FONT_PX,
                Anchor::Middle,
                &format!("transform=\"rotate(-90 {} {})\"", num(lx), num(cy)),
                label,
            );
        }

        if l.no_data {
            text(
                out,
                f.x + f.w / 2.0,
                cy + 5.0,
                14.0,
                Anchor::Middle,
                &format!("fill=\"{MUTED_TEXT_COLOR}\""),
                "no data",
            );
        }

        // Landmarks over everything: a downward triangle on the point, its name above
        // (raised a line when it would overlap the name of a landmark placed before).
        let mut placed: Vec<(f64, f64, f64)> = Vec::new();
        for m in self.marks.iter().filter(|m| m.x.is_finite() && m.y.is_finite()) {
            let (px, py) = (l.x.map(m.x), l.y.map(m.y));
            if px < f.x - 0.5 || px > f.x + f.w + 0.5 || py < f.y - 0.5 || py > f.y + f.h + 0.5 {
                continue;
            }
            out.push_str(&format!(
                "<path class=\"mark\" d=\"M{} {}L{} {}L{} {}Z\" fill=\"{MARK_COLOR}\" stroke=\"#ffffff\" stroke-width=\"0.8\"/>\n",
                num(px),
                num(py),
                num(px - 4.5),
                num(py - 8.0),
                num(px + 4.5),
                num(py - 8.0)
            ));
            let half = text_width(&m.label, MARK_FONT_PX) / 2.0;
            // Above the point; if that overlaps a name placed before, a line
            // higher, then below the point, then lower still: the first place
            // free and inside the plot (else the first place).
            let candidates =
                [py - 11.0, py - 13.0 - MARK_FONT_PX, py + 8.0 + MARK_FONT_PX, py + 10.0 + 2.0 * MARK_FONT_PX];
            let free = |ty: f64| {
                ty - MARK_FONT_PX >= f.y - 0.5
                    && ty <= f.y + f.h + 0.5
                    && !placed
                        .iter()
                        .any(|&(x, hw, y)| (x - px).abs() < hw + half + 2.0 && (y - ty).abs() < MARK_FONT_PX + 1.0)
            };
            let ty = candidates.iter().copied().find(|&ty| free(ty)).unwrap_or(candidates[0]);
            placed.push((px, half, ty));
            // A white halo keeps the name legible over lines and fills.
            text(
                out,
                px,
                ty,
                MARK_FONT_PX,
                Anchor::Middle,
                &format!("fill=\"{MARK_COLOR}\" stroke=\"#ffffff\" stroke-width=\"3\" stroke-linejoin=\"round\" paint-order=\"stroke\""),
                &m.label,
            );
        }

        if let Some(legend) = &l.legend {
            render_legend(out, legend);
        }
    }
}

fn sanitize_size(v: f64, min: f64) -> f64 {
    if v.is_finite() {
        v.max(min)
    } else {
        min
    }
}

/// Running min/max of finite values.
#[derive(Debug, Default, Clone, Copy)]
struct Extent {
    min: Option<f64>,
    max: Option<f64>,
    /// Bars start at 0: no autoscale margin beyond a bound that is exactly 0.
    pinned_zero: bool,
    /// Heat-map cells fill the plot: no autoscale margin at all.
    tight: bool,
    /// Landmarks carry their names above them: more margin at the top.
    headroom: bool,
}

impl Extent {
    fn add(&mut self, v: f64) {
        self.min = Some(self.min.map_or(v, |m| m.min(v)));
        self.max = Some(self.max.map_or(v, |m| m.max(v)));
    }

    fn range(&self) -> Option<(f64, f64)> {
        Some((self.min?, self.max?))
    }
}

/// The user range if usable, else the data extent with a margin, else [0, 1].
fn resolve_range(user: Option<(f64, f64)>, ext: &Extent) -> (f64, f64) {
    if let Some((a, b)) = user {
        if a.is_finite() && b.is_finite() {
            return widen_degenerate(a, b);
        }
    }
    match ext.range() {
        None => (0.0, 1.0),
        Some((lo, hi)) => {
            let (lo, hi) = widen_degenerate(lo, hi);
            let m = if ext.tight { 0.0 } else { (hi - lo) * AUTOSCALE_MARGIN };
            let lo = if ext.pinned_zero && lo == 0.0 { lo } else { lo - m };
            let hi = if ext.pinned_zero && hi == 0.0 { hi } else { hi + m };
            let hi = if ext.headroom { hi + (hi - lo) * MARK_HEADROOM } else { hi };
            (lo, hi)
        }
    }
}

/// Widens one of the ranges (about its centre) so that one data unit is the
/// same number of pixels in x and y for a `pw` × `ph` px plot.
fn equalize(x: (f64, f64), y: (f64, f64), pw: f64, ph: f64) -> ((f64, f64), (f64, f64)) {
    let sx = pw / (x.1 - x.0);
    let sy = ph / (y.1 - y.0);
    if sx > sy {
        let half = pw / sy / 2.0;
        let c = (x.0 + x.1) / 2.0;
        ((c - half, c + half), y)
    } else {
        let half = ph / sx / 2.0;
        let c = (y.0 + y.1) / 2.0;
        (x, (c - half, c + half))
    }
}

fn y_tick_target(ph: f64) -> usize {
    ((ph / Y_TICK_SPACING_PX).floor() as usize).clamp(2, 10)
}

/// y ticks for a `ph` px tall plot: about one per [`Y_TICK_SPACING_PX`],
/// but at least two labelled values (a short axis with one label cannot be read).
fn y_ticks(range: (f64, f64), ph: f64) -> Ticks {
    let mut target = y_tick_target(ph);
    loop {
        let t = nice_ticks(range.0, range.1, target);
        if t.values.len() >= 2 || target >= 10 {
            return t;
        }
        target += 1;
    }
}

/// x ticks for a `pw` px wide plot, thinned until the labels do not overlap.
fn x_ticks(range: (f64, f64), pw: f64) -> Ticks {
    let mut target = ((pw / X_TICK_SPACING_PX).floor() as usize).clamp(2, 10);
    loop {
        let t = nice_ticks(range.0, range.1, target);
        let widest = t.labels().iter().map(|l| text_width(l, TICK_FONT_PX)).fold(0.0, f64::max);
        let spacing_px = t.step / (range.1 - range.0) * pw;
        if widest + 8.0 <= spacing_px || target <= 1 {
            return t;
        }
        target -= 1;
    }
}

/// Ticks on the cell centres `c` of an axis `len_px` long showing `range`:
/// every k-th centre from the first, k the least that keeps the labels
/// apart (`across`: side by side, as on an x axis; else stacked). The
/// labels carry a tenth of the smallest spacing (at most 6 decimals).
/// `None` without centres or where they are not increasing.
fn centre_ticks(c: &[f64], range: (f64, f64), len_px: f64, across: bool) -> Option<Ticks> {
    if c.is_empty() || c.iter().any(|v| !v.is_finite()) || c.windows(2).any(|w| w[1] <= w[0]) {
        return None;
    }
    let spacing = c.windows(2).map(|w| w[1] - w[0]).fold(f64::INFINITY, f64::min);
    let decimals = if spacing.is_finite() { (-(spacing / 10.0).log10()).ceil().clamp(0.0, 6.0) as usize } else { 2 };
    let px_per_unit = len_px / (range.1 - range.0).abs();
    for k in 1..=c.len().max(1) {
        let values: Vec<f64> = c.iter().step_by(k).copied().collect();
        let t = Ticks { step: spacing * k as f64, values, decimals };
        let need = if across {
            t.labels().iter().map(|l| text_width(l, TICK_FONT_PX)).fold(0.0, f64::max) + 8.0
        } else {
            TICK_FONT_PX + 4.0
        };
        if t.values.len() < 2 || need <= t.step * px_per_unit {
            return Some(t);
        }
    }
    None
}

/// Greedy left-to-right flow of legend entries into rows of at most
/// `max_w` px: for each row, (entry index, x offset) pairs.
fn flow_rows(widths: &[f64], max_w: f64) -> Vec<Vec<(usize, f64)>> {
    const GAP_PX: f64 = 16.0;
    let mut rows: Vec<Vec<(usize, f64)>> = Vec::new();
    let mut x = 0.0;
    for (i, &w) in widths.iter().enumerate() {
        match rows.last_mut() {
            Some(row) if x + GAP_PX + w <= max_w => {
                x += GAP_PX;
                row.push((i, x));
                x += w;
            }
            _ => {
                rows.push(vec![(i, 0.0)]);
                x = w;
            }
        }
    }
    rows
}

impl Ticks {
    fn default_for(r: (f64, f64)) -> Ticks {
        nice_ticks(r.0, r.1, 5)
    }
}

/// A rectangle in px.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Rect {
    pub x: f64,
    pub y: f64,
    pub w: f64,
    pub h: f64,
}

/// Linear map from a data range to a pixel range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Scale {
    pub lo: f64,
    pub hi: f64,
    px_lo: f64,
    px_hi: f64,
}

impl Scale {
    fn new(data: (f64, f64), px: (f64, f64)) -> Self {
        Scale { lo: data.0, hi: data.1, px_lo: px.0, px_hi: px.1 }
    }

    /// Pixel position of the data value `v`.
    pub fn map(&self, v: f64) -> f64 {
        self.px_lo + (v - self.lo) / (self.hi - self.lo) * (self.px_hi - self.px_lo)
    }

    /// `v` clamped into the visible data range.
    fn clamp(&self, v: f64) -> f64 {
        v.clamp(self.lo.min(self.hi), self.lo.max(self.hi))
    }
}

#[derive(Debug, Clone)]
enum Swatch {
    Line { color: Color, width: f64, dash: Dash },
    Marker { color: Color, radius: f64 },
    Rect { color: Color, opacity: f64 },
}

#[derive(Debug, Clone)]
struct LegendEntry {
    label: String,
    swatch: Swatch,
}

#[derive(Debug, Clone)]
pub(crate) struct Legend {
    pub rect: Rect,
    entries: Vec<LegendEntry>,
    /// Left end of the swatch and vertical centre of each entry (px).
    positions: Vec<(f64, f64)>,
}

/// Where everything of a chart goes (px).
#[derive(Debug, Clone)]
pub(crate) struct Layout {
    pub frame: Rect,
    pub x: Scale,
    pub y: Scale,
    pub y2: Option<Scale>,
    pub x_ticks: Ticks,
    pub y_ticks: Ticks,
    pub y2_ticks: Option<Ticks>,
    pub legend: Option<Legend>,
    pub no_data: bool,
}

fn tick_mark(out: &mut String, x1: f64, y1: f64, x2: f64, y2: f64) {
    out.push_str(&format!(
        "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{FRAME_COLOR}\" stroke-width=\"1\"/>\n",
        num(x1),
        num(y1),
        num(x2),
        num(y2)
    ));
}

fn dash_attrs(dash: Dash, width: f64) -> String {
    let w = if width.is_finite() { width.max(0.5) } else { 1.0 };
    match dash {
        Dash::Solid => String::new(),
        Dash::Dashed => format!(" stroke-dasharray=\"{},{}\"", num(4.0 * w), num(3.0 * w)),
        Dash::Dotted => format!(" stroke-dasharray=\"0.01,{}\" stroke-linecap=\"round\"", num(2.5 * w)),
    }
}

fn opacity(o: f64) -> f64 {
    if o.is_finite() {
        o.clamp(0.0, 1.0)
    } else {
        1.0
    }
}

/// Splits points at non-finite coordinates into runs of pixel positions.
fn segments(points: &[(f64, f64)], x: &Scale, y: &Scale) -> Vec<Vec<(f64, f64)>> {
    let mut segs = Vec::new();
    let mut cur = Vec::new();
    for &(px, py) in points {
        if px.is_finite() && py.is_finite() {
            cur.push((x.map(px), y.map(py)));
        } else if !cur.is_empty() {
            segs.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        segs.push(cur);
    }
    segs
}

fn points_attr(pts: &[(f64, f64)]) -> String {
    pts.iter().map(|&(x, y)| format!("{},{}", num(x), num(y))).collect::<Vec<_>>().join(" ")
}

fn render_series(out: &mut String, s: &Series, x: &Scale, y: &Scale) {
    match &s.style {
        Style::Line { color, width, dash } => {
            let width = if width.is_finite() { width.max(0.0) } else { 1.5 };
            out.push_str(&format!(
                "<g class=\"series-line\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" stroke-linejoin=\"round\"{}>\n",
                color.hex(),
                num(width),
                dash_attrs(*dash, width)
            ));
            for seg in segments(&s.points, x, y) {
                if seg.len() == 1 {
                    out.push_str(&format!(
                        "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\" stroke=\"none\"/>\n",
                        num(seg[0].0),
                        num(seg[0].1),
                        num(width.max(1.5)),
                        color.hex()
                    ));
                } else {
                    out.push_str(&format!("<polyline points=\"{}\"/>\n", points_attr(&seg)));
                }
            }
            out.push_str("</g>\n");
        }
        Style::Markers { color, radius } => {
            let r = if radius.is_finite() { radius.max(0.0) } else { 3.0 };
            out.push_str(&format!("<g class=\"series-markers\" fill=\"{}\">\n", color.hex()));
            for &(px, py) in s.points.iter().filter(|p| p.0.is_finite() && p.1.is_finite()) {
                out.push_str(&format!(
                    "<circle cx=\"{}\" cy=\"{}\" r=\"{}\"/>\n",
                    num(x.map(px)),
                    num(y.map(py)),
                    num(r)
                ));
            }
            out.push_str("</g>\n");
        }
        Style::Bars { color, width } => {
            let half = if width.is_finite() { width.abs() / 2.0 } else { 0.0 };
            let base = y.map(y.clamp(0.0));
            out.push_str(&format!("<g class=\"series-bars\" fill=\"{}\">\n", color.hex()));
            for &(px, py) in s.points.iter().filter(|p| p.0.is_finite() && p.1.is_finite()) {
                let (x0, x1) = (x.map(px - half), x.map(px + half));
                let top = y.map(py);
                out.push_str(&format!(
                    "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/>\n",
                    num(x0.min(x1)),
                    num(top.min(base)),
                    num((x1 - x0).abs()),
                    num((top - base).abs())
                ));
            }
            out.push_str("</g>\n");
        }
        Style::Area { color, opacity: o } => {
            let base = y.map(y.clamp(0.0));
            out.push_str(&format!(
                "<g class=\"series-area\" fill=\"{}\" fill-opacity=\"{}\" stroke=\"none\">\n",
                color.hex(),
                num(opacity(*o))
            ));
            for mut seg in segments(&s.points, x, y) {
                if seg.len() < 2 {
                    continue;
                }
                let (first_x, last_x) = (seg[0].0, seg[seg.len() - 1].0);
                seg.push((last_x, base));
                seg.push((first_x, base));
                out.push_str(&format!("<polygon points=\"{}\"/>\n", points_attr(&seg)));
            }
            out.push_str("</g>\n");
        }
        Style::Band { color, opacity: o, lower } => {
            let finite = |p: &&(f64, f64)| p.0.is_finite() && p.1.is_finite();
            out.push_str(&format!(
                "<g class=\"series-band\" fill=\"{}\" fill-opacity=\"{}\" stroke=\"none\">\n",
                color.hex(),
                num(opacity(*o))
            ));
            // Upper and lower of equal length pair up point by point: a
            // point missing on either side splits the band (no bridge over
            // it). Otherwise one polygon of the finite points.
            let runs: Vec<Vec<BandPair>> = if lower.len() == s.points.len() {
                s.points
                    .iter()
                    .zip(lower.iter())
                    .collect::<Vec<_>>()
                    .split(|(u, l)| !(finite(u) && finite(l)))
                    .map(|run| run.iter().map(|(u, l)| (**u, **l)).collect())
                    .collect()
            } else {
                let u: Vec<(f64, f64)> = s.points.iter().filter(finite).copied().collect();
                let l: Vec<(f64, f64)> = lower.iter().filter(finite).copied().collect();
                let n = u.len().max(l.len());
                let pad = |v: &Vec<(f64, f64)>, i: usize| v.get(i).or(v.last()).copied().unwrap_or((0.0, 0.0));
                vec![(0..n).map(|i| (pad(&u, i), pad(&l, i))).collect()]
            };
            for run in runs.iter().filter(|r| !r.is_empty()) {
                let mut pts: Vec<(f64, f64)> = run.iter().map(|(u, _)| (x.map(u.0), y.map(u.1))).collect();
                pts.extend(run.iter().rev().map(|(_, l)| (x.map(l.0), y.map(l.1))));
                if pts.len() >= 3 {
                    out.push_str(&format!("<polygon points=\"{}\"/>\n", points_attr(&pts)));
                }
            }
            out.push_str("</g>\n");
        }
    }
}

/// Each cell's label at its centre, black on a light cell and white on a
/// dark one; none at all unless every label fits its cell (a partial set
/// would read as missing values).
fn render_cell_labels(out: &mut String, c: &Cells, l: &Layout) {
    let (ex, ey) = (Cells::edges(&c.xs), Cells::edges(&c.ys));
    let mut placed = Vec::new();
    for iy in 0..c.ys.len() {
        for ix in 0..c.xs.len() {
            let Some(label) = c.label(ix, iy) else { continue };
            let w = (l.x.map(ex[ix + 1]) - l.x.map(ex[ix])).abs();
            let h = (l.y.map(ey[iy + 1]) - l.y.map(ey[iy])).abs();
            if text_width(label, CELL_FONT_PX) + 4.0 > w || CELL_FONT_PX + 2.0 > h {
                return;
            }
            let fill = c.at(ix, iy).map_or(MISSING_COLOR, |v| c.scale.color(v));
            placed.push((l.x.map(c.xs[ix]), l.y.map(c.ys[iy]), label, fill));
        }
    }
    if placed.is_empty() {
        return;
    }
    out.push_str("<g class=\"cell-labels\">\n");
    for (px, py, label, fill) in placed {
        let ink = if fill.luminance() > 0.3 { "#000000" } else { "#ffffff" };
        text(out, px, py + CELL_FONT_PX * 0.35, CELL_FONT_PX, Anchor::Middle, &format!("fill=\"{ink}\""), label);
    }
    out.push_str("</g>\n");
}

/// One x of a band: (upper point, lower point).
type BandPair = ((f64, f64), (f64, f64));

fn render_legend(out: &mut String, legend: &Legend) {
    let r = legend.rect;
    out.push_str(&format!(
        "<rect class=\"legend\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#ffffff\" stroke=\"#cccccc\" stroke-width=\"1\"/>\n",
        num(r.x),
        num(r.y),
        num(r.w),
        num(r.h)
    ));
    for (e, &(sx, cy)) in legend.entries.iter().zip(&legend.positions) {
        match e.swatch {
            Swatch::Line { color, width, dash } => {
                let width = if width.is_finite() { width.clamp(0.5, 4.0) } else { 1.5 };
                out.push_str(&format!(
                    "<line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"{3}\" stroke-width=\"{4}\"{5}/>\n",
                    num(sx),
                    num(sx + SWATCH_PX),
                    num(cy),
                    color.hex(),
                    num(width),
                    dash_attrs(dash, width)
                ));
            }
            Swatch::Marker { color, radius } => {
                let radius = if radius.is_finite() { radius.clamp(1.5, 5.0) } else { 3.0 };
                out.push_str(&format!(
                    "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\"/>\n",
                    num(sx + SWATCH_PX / 2.0),
                    num(cy),
                    num(radius),
                    color.hex()
                ));
            }
            Swatch::Rect { color, opacity: o } => {
                out.push_str(&format!(
                    "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"10.00\" fill=\"{}\" fill-opacity=\"{}\"/>\n",
                    num(sx + 2.0),
                    num(cy - 5.0),
                    num(SWATCH_PX - 4.0),
                    color.hex(),
                    num(opacity(o).max(0.2))
                ));
            }
        }
        text(
            out,
            sx + SWATCH_PX + SWATCH_GAP_PX,
            cy + LEGEND_FONT_PX * 0.35,
            LEGEND_FONT_PX,
            Anchor::Start,
            "",
            &e.label,
        );
    }
}
