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

    /// The `i`-th palette colour, cycling through [`PALETTE`].
    pub fn palette(i: usize) -> Color {
        PALETTE[i % PALETTE.len()]
    }
}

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
}
