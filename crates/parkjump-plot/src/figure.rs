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
    /// Height of each chart (px), at least 120. The figure is as tall as the
    /// header plus `charts.len()` × this.
    pub height_px_per_chart: f64,
}

impl Figure {
    /// A figure 800 px wide with 320 px per chart.
    pub fn new(title: impl Into<String>, subtitle: impl Into<String>, charts: Vec<Chart>) -> Self {
        Figure { title: title.into(), subtitle: subtitle.into(), charts, width_px: 800.0, height_px_per_chart: 320.0 }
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
        let body = if self.charts.is_empty() { EMPTY_BODY_PX } else { ch * self.charts.len() as f64 };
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
        for (i, chart) in self.charts.iter().enumerate() {
            out.push_str(&format!("<g transform=\"translate(0,{})\">\n", svg::num(header + i as f64 * ch)));
            chart.render_into(&mut out, w, ch, &format!("c{i}"));
            out.push_str("</g>\n");
        }
        svg::close_document(&mut out);
        out
    }
}

fn size(v: f64, min: f64) -> f64 {
    if v.is_finite() {
        v.max(min)
    } else {
        min
    }
}

/// Splits on `\n`, then greedily wraps words into lines of at most
/// `max_chars` characters (a longer word gets a line of its own).
fn wrap(s: &str, max_chars: usize) -> Vec<String> {
    let mut lines = Vec::new();
    for para in s.lines() {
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
}
