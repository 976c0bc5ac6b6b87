//! Low-level SVG text helpers: escaping, fixed-precision numbers, text width
//! estimates and the document wrapper.

/// Decimals printed for every coordinate, so output diffs cleanly.
const DECIMALS: usize = 2;

/// Pixel coordinates are clamped to this magnitude before printing: a data
/// point far outside the axes must not print as a 300-digit number (it is
/// clipped away anyway).
const MAX_COORD_PX: f64 = 1e6;

/// Average glyph advance of a sans-serif font as a fraction of the font
/// size. There are no font metrics here (on purpose), so layout uses this
/// deliberately generous estimate.
const GLYPH_WIDTH_EM: f64 = 0.62;

/// Escapes `&`, `<`, `>`, `"` and `'` and drops characters that XML 1.0
/// forbids (control characters other than tab, newline and carriage return).
pub(crate) fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' | '\n' | '\r' => out.push(' '),
            c if (c as u32) < 0x20 || c == '\u{FFFE}' || c == '\u{FFFF}' => {}
            c => out.push(c),
        }
    }
    out
}

/// Formats a pixel coordinate or length with a fixed number of decimals.
/// Non-finite values print as `0.00`; `-0.00` prints as `0.00`.
pub(crate) fn num(v: f64) -> String {
    let v = if v.is_finite() { v.clamp(-MAX_COORD_PX, MAX_COORD_PX) } else { 0.0 };
    let s = format!("{v:.DECIMALS$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// Estimated rendered width (px) of `s` at `font_px`.
pub(crate) fn text_width(s: &str, font_px: f64) -> f64 {
    s.chars().count() as f64 * font_px * GLYPH_WIDTH_EM
}

/// Opens a standalone SVG 1.1 document of `width_px` × `height_px` with a
/// white background.
pub(crate) fn open_document(out: &mut String, width_px: f64, height_px: f64) {
    let (w, h) = (num(width_px), num(height_px));
    out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out.push_str(&format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{w}\" height=\"{h}\" \
         viewBox=\"0 0 {w} {h}\" font-family=\"sans-serif\">\n"
    ));
    out.push_str(&format!("<rect x=\"0\" y=\"0\" width=\"{w}\" height=\"{h}\" fill=\"#ffffff\"/>\n"));
}

/// Closes the document opened by [`open_document`].
pub(crate) fn close_document(out: &mut String) {
    out.push_str("</svg>\n");
}

/// Horizontal anchoring of a `<text>` element.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Anchor {
    Start,
    Middle,
    End,
}

impl Anchor {
    fn as_str(self) -> &'static str {
        match self {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
            Anchor::End => "end",
        }
    }
}

/// Writes a `<text>` element. `extra` is inserted verbatim as additional
/// attributes (it must already be valid XML, never user text).
pub(crate) fn text(out: &mut String, x: f64, y: f64, font_px: f64, anchor: Anchor, extra: &str, content: &str) {
    out.push_str(&format!(
        "<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"{}\"{}{}>{}</text>\n",
        num(x),
        num(y),
        num(font_px),
        anchor.as_str(),
        if extra.is_empty() { "" } else { " " },
        extra,
        esc(content)
    ));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_all_special_characters() {
        assert_eq!(esc("a&b<c>d\"e'f"), "a&amp;b&lt;c&gt;d&quot;e&apos;f");
        assert_eq!(esc("bell\u{7}"), "bell");
    }

    #[test]
    fn numbers_have_fixed_decimals_and_no_negative_zero() {
        assert_eq!(num(1.0), "1.00");
        assert_eq!(num(0.1 + 0.2), "0.30");
        assert_eq!(num(-0.001), "0.00");
        assert_eq!(num(f64::NAN), "0.00");
        assert_eq!(num(1e300), "1000000.00");
        assert_eq!(num(-2.5), "-2.50");
    }
}
