//! A titled page of charts stacked vertically.

use crate::chart::Chart;
use crate::svg::{self, text, Anchor};

const PAD_PX: f64 = 8.0;
const TITLE_FONT_PX: f64 = 18.0;
const SUBTITLE_FONT_PX: f64 = 12.0;
const SUBTITLE_LINE_PX: f64 = 16.0;
/// Generous average glyph width (em) for wrapping the subtitle.
const SUBTITLE_GLYPH_EM: f64 = 0.58;
const MIN_WIDTH_PX: f64 = 160.0;
const MIN_CHART_HEIGHT_PX: f64 = 120.0;
/// Bounds on the height of a side view fitted to its data (px): a long flat
/// jump is not squeezed into a sliver, a tall one does not run off a page.
const MIN_FITTED_HEIGHT_PX: f64 = 200.0;
const MAX_FITTED_HEIGHT_PX: f64 = 620.0;
/// Height of the "no charts" note when `charts` is empty (px).
const EMPTY_BODY_PX: f64 = 40.0;

/// A report figure: a title, a subtitle (e.g. the inputs) and charts stacked
/// top to bottom, each with its own axes (nothing is shared between charts).
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// Bold title at the top; may be empty.
    pub title: String,
    /// Smaller grey text under the title, e.g. the inputs of the run. `\n`
    /// starts a new line; long lines are wrapped at word boundaries.
    pub subtitle: String,
    /// Charts, top to bottom.
    pub charts: Vec<Chart>,
    /// Width of the figure and of every chart (px), at least 160.
    pub width_px: f64,
    /// Height of each chart (px), at least 120, except an equal-aspect chart
    /// (a side view), which is as tall as its data need at the figure's width
    /// (200 to 620 px). The figure is as tall as the header plus its charts.
    pub height_px_per_chart: f64,
    /// The charts share one x axis: the same x range (the union of theirs,
    /// widened for an equal-aspect chart) and the same plot width and left
    /// edge, so a point can be read from one chart down to the other.
    pub share_x: bool,
}

impl Figure {
    /// A figure 800 px wide with 320 px per chart.
    pub fn new(title: impl Into<String>, subtitle: impl Into<String>, charts: Vec<Chart>) -> Self {
        Figure {
            title: title.into(),
            subtitle: subtitle.into(),
            charts,
            width_px: 800.0,
            height_px_per_chart: 320.0,
            share_x: false,
        }
    }

    /// The charts share their x axis (see [`Figure::share_x`]).
    pub fn with_shared_x(mut self) -> Self {
        self.share_x = true;
        self
    }

    /// The charts as drawn (with the common x range when shared), the height
    /// of each (px) and the common margins when shared.
    fn plan(&self, w: f64, ch: f64) -> (Vec<Chart>, Vec<f64>, Option<(f64, f64)>) {
        let share = self.share_x && self.charts.len() >= 2;
        let with_range =
            |r: (f64, f64)| -> Vec<Chart> { self.charts.iter().cloned().map(|c| c.with_x_range(r.0, r.1)).collect() };
        // 1. The union of the charts' own x ranges; 2. margins that fit every chart.
        let mut range = None;
        let mut margins = None;
        let mut charts = self.charts.clone();
        if share {
            range = self.charts.iter().map(|c| c.base_ranges().0).reduce(|a, b| (a.0.min(b.0), a.1.max(b.1)));
            if let Some(r) = range {
                charts = with_range(r);
                margins = Some(charts.iter().fold((0.0_f64, 0.0_f64), |m, c| {
                    let l = c.layout(w, ch);
                    (m.0.max(l.frame.x), m.1.max(w - l.frame.x - l.frame.w))
                }));
            }
        }
        // 3. An equal-aspect chart (a side view) is as tall as its data at that width.
        let heights: Vec<f64> =
            charts.iter().map(|c| if c.equal_aspect { fit_height(c, w, ch, margins) } else { ch }).collect();
        // 4. Where its height was clamped, the side view widens x: every chart takes that.
        if let Some(mut r) = range {
            for (c, &h) in charts.iter().zip(&heights).filter(|(c, _)| c.equal_aspect) {
                let l = c.layout_with(w, h, margins);
                r = (r.0.min(l.x.lo), r.1.max(l.x.hi));
            }
            charts = with_range(r);
        }
        (charts, heights, margins)
    }

    /// A standalone SVG document of the whole figure.
    pub fn to_svg(&self) -> String {
        let w = size(self.width_px, MIN_WIDTH_PX);
        let ch = size(self.height_px_per_chart, MIN_CHART_HEIGHT_PX);
        let max_chars = (((w - 2.0 * PAD_PX) / (SUBTITLE_FONT_PX * SUBTITLE_GLYPH_EM)).floor() as usize).max(10);
        let lines = wrap(&self.subtitle, max_chars);

        let mut y = PAD_PX;
        let title_y = if self.title.is_empty() {
            None
        } else {
            y += TITLE_FONT_PX;
            let t = y;
            y += 6.0;
            Some(t)
        };
        let mut line_ys = Vec::new();
        for _ in &lines {
            y += SUBTITLE_LINE_PX;
            line_ys.push(y - 4.0);
        }
        let header = if title_y.is_none() && lines.is_empty() { 0.0 } else { y + PAD_PX };
        let (charts, heights, margins) = self.plan(w, ch);
        let body = if self.charts.is_empty() { EMPTY_BODY_PX } else { heights.iter().sum() };
        let h = header + body;

        let mut out = String::new();
        svg::open_document(&mut out, w, h);
        if let Some(ty) = title_y {
            text(&mut out, w / 2.0, ty, TITLE_FONT_PX, Anchor::Middle, "font-weight=\"bold\"", &self.title);
        }
        for (line, ly) in lines.iter().zip(line_ys) {
            text(&mut out, w / 2.0, ly, SUBTITLE_FONT_PX, Anchor::Middle, "fill=\"#555555\"", line);
        }
        if self.charts.is_empty() {
            text(
                &mut out,
                w / 2.0,
                header + EMPTY_BODY_PX / 2.0 + 5.0,
                14.0,
                Anchor::Middle,
                "fill=\"#555555\"",
                "no data",
            );
        }
        let mut top = header;
        for (i, (chart, &h)) in charts.iter().zip(&heights).enumerate() {
            out.push_str(&format!("<g transform=\"translate(0,{})\">\n", svg::num(top)));
            chart.render_into_with(&mut out, w, h, &format!("c{i}"), margins);
            out.push_str("</g>\n");
            top += h;
        }
        svg::close_document(&mut out);
        out
    }
}

/// The height (px) at which an equal-aspect chart `w` px wide shows its data
/// ranges at one scale without widening either, within
/// [`MIN_FITTED_HEIGHT_PX`, `MAX_FITTED_HEIGHT_PX`] (outside, the aspect is
/// kept by widening a range).
fn fit_height(c: &Chart, w: f64, ch: f64, margins: Option<(f64, f64)>) -> f64 {
    let ((x0, x1), (y0, y1)) = c.base_ranges();
    let mut h = ch;
    // Twice: the height can move the legend (right or below), which changes the plot width.
    for _ in 0..2 {
        let l = c.layout_with(w, h, margins);
        let ph = l.frame.w * (y1 - y0) / (x1 - x0);
        let fitted = ph + (h - l.frame.h);
        h = if fitted.is_finite() { fitted.clamp(MIN_FITTED_HEIGHT_PX, MAX_FITTED_HEIGHT_PX) } else { ch };
    }
    h
}

fn size(v: f64, min: f64) -> f64 {
    if v.is_finite() {
        v.max(min)
    } else {
        min
    }
}

/// Splits on `\n`, then greedily packs the `; `-separated clauses of each
/// line into lines of at most `max_chars` characters, so that an expression
/// such as `C_dA = 0.557 m²` is never split; a clause longer than a line is
/// wrapped at its words (a longer word gets a line of its own).
fn wrap(s: &str, max_chars: usize) -> Vec<String> {
    let mut lines = Vec::new();
    for para in s.lines() {
        let mut cur = String::new();
        for clause in para.split("; ").map(str::trim).filter(|c| !c.is_empty()) {
            let sep = if cur.is_empty() { 0 } else { 2 };
            if cur.chars().count() + sep + clause.chars().count() <= max_chars {
                if sep > 0 {
                    cur.push_str("; ");
                }
                cur.push_str(clause);
                continue;
            }
            if !cur.is_empty() {
                cur.push(';');
                lines.push(std::mem::take(&mut cur));
            }
            if clause.chars().count() <= max_chars {
                cur.push_str(clause);
            } else {
                let mut words = wrap_words(clause, max_chars);
                cur = words.pop().unwrap_or_default();
                lines.extend(words);
            }
        }
        if !cur.is_empty() {
            lines.push(cur);
        }
    }
    lines
}

/// Greedy word wrap of one clause.
fn wrap_words(para: &str, max_chars: usize) -> Vec<String> {
    let mut lines = Vec::new();
    {
        let mut cur = String::new();
        for word in para.split_whitespace() {
            let n = cur.chars().count();
            if n > 0 && n + 1 + word.chars().count() > max_chars {
                lines.push(std::mem::take(&mut cur));
            }
            if !cur.is_empty() {
                cur.push(' ');
            }
            cur.push_str(word);
        }
        if !cur.is_empty() {
            lines.push(cur);
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_breaks_at_words_and_newlines() {
        assert_eq!(wrap("a bb ccc\ndd", 4), ["a bb", "ccc", "dd"]);
        assert_eq!(wrap("", 10), Vec::<String>::new());
        assert_eq!(wrap("averyveryverylongword x", 5), ["averyveryverylongword", "x"]);
    }

    #[test]
    fn wrap_keeps_clauses_whole() {
        let s = "takeoff 20.0°, pop 0 m/s; with drag; m = 75 kg, C_dA = 0.557 m², ρ = 0.900 kg/m³, μ = 0.04";
        let lines = wrap(s, 60);
        assert_eq!(
            lines,
            ["takeoff 20.0°, pop 0 m/s; with drag;", "m = 75 kg, C_dA = 0.557 m², ρ = 0.900 kg/m³, μ = 0.04"]
        );
        assert!(lines.iter().all(|l| !l.ends_with('=') && !l.starts_with('=')), "{lines:?}");
    }

    #[test]
    fn shared_x_gives_every_chart_the_same_plot_area_and_range() {
        use crate::{Chart, Color};
        let top = Chart::new("", "x (m)", "y (m)")
            .line("surface", vec![(0.0, 0.0), (30.0, -10.0)], Color::palette(0))
            .with_equal_aspect();
        let bottom = Chart::new("", "x (m)", "EFH (m)")
            .bars("EFH", vec![(5.0, 0.5), (12.0, 1.6)], Color::palette(1), 0.5)
            .line("a long legend label that goes to the right or below", vec![(5.0, 1.0)], Color::palette(2));
        let f = Figure::new("t", "s", vec![top, bottom]).with_shared_x();
        let (charts, heights, margins) = f.plan(800.0, 320.0);
        let l: Vec<_> = charts.iter().zip(&heights).map(|(c, &h)| c.layout_with(800.0, h, margins)).collect();
        assert_eq!(l[0].frame.x, l[1].frame.x);
        assert_eq!(l[0].frame.w, l[1].frame.w);
        assert!((l[0].x.lo - l[1].x.lo).abs() < 1e-9 && (l[0].x.hi - l[1].x.hi).abs() < 1e-9);
        assert!(l[0].x.lo <= 0.0 && l[0].x.hi >= 30.0);
        // The side view is to scale and as tall as its 10 m need at that width: x is not widened.
        let px_m = |s: &crate::chart::Scale| (s.map(1.0) - s.map(0.0)).abs();
        assert!((px_m(&l[0].x) - px_m(&l[0].y)).abs() < 1e-6 * px_m(&l[0].x));
        assert!(l[0].x.lo > -2.0 && l[0].x.hi < 32.0, "x {}..{}", l[0].x.lo, l[0].x.hi);
        assert!(heights[0] < 320.0 && heights[1] == 320.0, "{heights:?}");
    }
}
