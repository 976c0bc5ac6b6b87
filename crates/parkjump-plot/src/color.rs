//! Colours and the default palette.

/// An sRGB colour, 8 bits per channel (red, green, blue).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Color(pub u8, pub u8, pub u8);

impl Color {
    /// Pure black, for criterion lines and text.
    pub const BLACK: Color = Color(0, 0, 0);
    /// Mid grey, for secondary reference lines.
    pub const GREY: Color = Color(119, 119, 119);
    /// Pure white.
    pub const WHITE: Color = Color(255, 255, 255);
    /// Every criterion line (the 1.5 m EFH limit, the 2 g limit, 80 % of
    /// terminal speed), in every figure: a dark crimson that is in no data
    /// palette, drawn dashed.
    pub const CRITERION: Color = Color(170, 0, 40);
    /// Surveyed points: a light grey-blue, so the line through them stays readable.
    pub const SURVEY: Color = Color(150, 160, 175);

    /// The colour as an SVG hex string, e.g. `"#0072b2"`.
    pub fn hex(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.0, self.1, self.2)
    }

    /// Relative luminance, 0 (black) to 1 (white), of the sRGB colour (WCAG 2).
    pub fn luminance(self) -> f64 {
        let l = |v: u8| {
            let v = v as f64 / 255.0;
            if v <= 0.04045 {
                v / 12.92
            } else {
                ((v + 0.055) / 1.055).powf(2.4)
            }
        };
        0.2126 * l(self.0) + 0.7152 * l(self.1) + 0.0722 * l(self.2)
    }

    /// The `i`-th palette colour, cycling through [`PALETTE`].
    pub fn palette(i: usize) -> Color {
        PALETTE[i % PALETTE.len()]
    }

    /// The `i`-th of `n` colours on an ordered ramp, for series that are
    /// values of one numeric parameter (low to high): dark blue-violet
    /// through teal to green (the viridis map, stopped before its yellow,
    /// which is faint on white). Every colour differs from its neighbours
    /// for any `n` up to a few dozen, and none is the criterion crimson.
    pub fn sequential(i: usize, n: usize) -> Color {
        let t = if n <= 1 { 0.5 } else { i.min(n - 1) as f64 / (n - 1) as f64 };
        let at = t * SEQUENTIAL_END * (VIRIDIS.len() - 1) as f64;
        let k = (at.floor() as usize).min(VIRIDIS.len() - 2);
        let f = at - k as f64;
        let (a, b) = (VIRIDIS[k], VIRIDIS[k + 1]);
        let c = |p: u8, q: u8| (p as f64 + (q as f64 - p as f64) * f).round() as u8;
        Color(c(a.0, b.0), c(a.1, b.1), c(a.2, b.2))
    }
}

/// The viridis colour map at 0, 0.1, …, 1 (van der Walt and Smith, matplotlib).
const VIRIDIS: [Color; 11] = [
    Color(68, 1, 84),
    Color(72, 36, 117),
    Color(65, 68, 135),
    Color(53, 95, 141),
    Color(42, 120, 142),
    Color(33, 145, 140),
    Color(34, 168, 132),
    Color(68, 191, 112),
    Color(122, 209, 81),
    Color(189, 223, 38),
    Color(253, 231, 37),
];
/// Where [`Color::sequential`] stops on the viridis map: its light green,
/// before the yellow that a thin line on white does not show.
const SEQUENTIAL_END: f64 = 0.82;

/// Eight colours that stay distinguishable for the common forms of colour
/// blindness (the Okabe–Ito set), ordered so the first ones have the best
/// contrast on white. Yellow is last because it is faint on white paper.
pub const PALETTE: [Color; 8] = [
    Color(0, 114, 178),   // blue
    Color(213, 94, 0),    // vermillion
    Color(0, 158, 115),   // bluish green
    Color(204, 121, 167), // reddish purple
    Color(230, 159, 0),   // orange
    Color(86, 180, 233),  // sky blue
    Color(0, 0, 0),       // black
    Color(240, 228, 66),  // yellow
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hex_is_lowercase_six_digits() {
        assert_eq!(Color(0, 114, 178).hex(), "#0072b2");
        assert_eq!(Color::WHITE.hex(), "#ffffff");
    }

    #[test]
    fn palette_colours_are_distinct_and_cycle() {
        assert!(!PALETTE.contains(&Color::CRITERION), "the criterion colour is not a data colour");
        for (i, a) in PALETTE.iter().enumerate() {
            for b in &PALETTE[i + 1..] {
                assert_ne!(a, b);
            }
        }
        assert_eq!(Color::palette(8), PALETTE[0]);
    }

    #[test]
    fn sequential_colours_are_distinct_ordered_and_visible_on_white() {
        for n in [2, 9, 12, 20] {
            let c: Vec<Color> = (0..n).map(|i| Color::sequential(i, n)).collect();
            for (i, a) in c.iter().enumerate() {
                for b in &c[i + 1..] {
                    assert_ne!(a, b, "{n} series: {c:?}");
                }
                assert_ne!(*a, Color::CRITERION);
                // Contrast with white of at least 1.6 : 1 (the light end is not yellow).
                assert!((1.05) / (a.luminance() + 0.05) >= 1.6, "{a:?} is faint on white");
            }
            // Low to high reads dark to light.
            assert!(c.windows(2).all(|w| w[0].luminance() < w[1].luminance()), "{n}: {c:?}");
        }
        assert_eq!(Color::sequential(0, 12), VIRIDIS[0]);
        assert_eq!(Color::sequential(5, 1), Color::sequential(0, 1));
    }
}
