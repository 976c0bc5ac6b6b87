//! Landmarks of a measured landing: the knuckle, where the surface turns
//! down from a deck or a crest onto the steeper landing (the convex edge a
//! short rider lands on, Sec. III.A).

use crate::surfaces::Profile;

/// How a knuckle is recognised on a landing profile.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KnuckleOptions {
    /// Least downward turn of the surface (pitch increase), rad, within
    /// `window_m` for a bend to count as a knuckle. Default 10°: a deck
    /// onto a landing of the paper's pitches (20–40°) turns far more, while
    /// the curvature of a smoothed constant-EFH or circular landing over
    /// 2 m stays well below it.
    pub min_turn_rad: f64,
    /// Horizontal length over which the turn is measured, m. Default 2 m,
    /// a few survey spacings and about a ski length.
    pub window_m: f64,
    /// Sampling step of the surface angle, m. Default 0.05 m, finer than
    /// any survey spacing.
    pub step_m: f64,
}

impl Default for KnuckleOptions {
    fn default() -> Self {
        KnuckleOptions { min_turn_rad: 10f64.to_radians(), window_m: 2.0, step_m: 0.05 }
    }
}

/// The x (m, the profile's frame) of the first knuckle of `surface`: the
/// sharpest point (most negative curvature) of the first bend where the
/// tangent angle falls by at least `min_turn_rad` within `window_m`.
/// `None` for a surface with no such convex bend (a straight or concave
/// landing, a constant-EFH surface), or options that are not finite and > 0.
pub fn knuckle_x_m(surface: &impl Profile, o: &KnuckleOptions) -> Option<f64> {
    let ok = |v: f64| v.is_finite() && v > 0.0;
    if !(ok(o.min_turn_rad) && ok(o.window_m) && ok(o.step_m)) {
        return None;
    }
    let (a, b) = (surface.x_start_m(), surface.x_end_m());
    if !(a.is_finite() && b.is_finite()) || b - a < o.window_m {
        return None;
    }
    let n = ((b - a) / o.step_m).floor() as usize;
    let xs: Vec<f64> = (0..=n).map(|i| a + i as f64 * o.step_m).collect();
    let angle: Vec<f64> = xs.iter().map(|&x| surface.angle_rad(x)).collect();
    let w = ((o.window_m / o.step_m).round() as usize).max(1);
    let start = (0..xs.len().saturating_sub(w)).find(|&i| angle[i] - angle[i + w] >= o.min_turn_rad)?;
    // Within the bend, the sharpest turn per step.
    let end = (start + 2 * w).min(xs.len() - 1);
    (start..end)
        .max_by(|&i, &j| (angle[i] - angle[i + 1]).total_cmp(&(angle[j] - angle[j + 1])))
        .map(|i| (xs[i] + xs[i + 1]) / 2.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surfaces::{MeasuredProfile, SmoothingOptions, Tabletop};

    fn tabletop(deck_m: f64, landing_deg: f64) -> Tabletop {
        Tabletop { lip_height_m: 1.5, deck_m, landing_pitch_rad: landing_deg.to_radians(), landing_length_x_m: 30.0 }
    }

    #[test]
    fn a_tabletop_knuckle_is_found_at_the_end_of_its_deck() {
        for (deck_m, landing_deg) in [(6.1, 30.0), (9.1, 25.0), (12.0, 40.0)] {
            let x = knuckle_x_m(&tabletop(deck_m, landing_deg).profile().unwrap(), &KnuckleOptions::default())
                .expect("a knuckle");
            // The deck–landing corner is exact: within one sampling step.
            assert!((x - deck_m).abs() <= 0.05, "knuckle at {x} m, deck ends at {deck_m} m");
        }
    }

    #[test]
    fn a_surveyed_tabletop_has_its_knuckle_within_the_smoothing() {
        // Points every 0.1 m with ±5 mm of deterministic noise: a 6 m deck, then 30°.
        let pts: Vec<(f64, f64)> = (0..=300)
            .map(|i| {
                let x = i as f64 * 0.1;
                let y = if x <= 6.0 { -1.5 } else { -1.5 - (x - 6.0) * 30f64.to_radians().tan() };
                (x, y + 0.005 * ((i * 7919) % 11) as f64 / 5.0 - 0.005)
            })
            .collect();
        let s = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
        let x = knuckle_x_m(&s, &KnuckleOptions::default()).expect("a knuckle");
        assert!((x - 6.0).abs() < 0.3, "knuckle at {x} m, the deck ends at 6 m");
    }

    #[test]
    fn straight_and_concave_landings_have_no_knuckle() {
        let line: Vec<(f64, f64)> = (0..=300).map(|i| i as f64 * 0.1).map(|x| (x, -0.5 * x)).collect();
        let straight = MeasuredProfile::fit(&line, &SmoothingOptions::default()).unwrap();
        assert_eq!(knuckle_x_m(&straight, &KnuckleOptions::default()), None);
        // A concave bowl (pitch decreasing downhill): y = -x + x²/60 over 0..30 m.
        let bowl: Vec<(f64, f64)> = (0..=300).map(|i| i as f64 * 0.1).map(|x| (x, -x + x * x / 60.0)).collect();
        let s = MeasuredProfile::fit(&bowl, &SmoothingOptions::default()).unwrap();
        assert_eq!(knuckle_x_m(&s, &KnuckleOptions::default()), None);
        // A gentle convex rollover (1.5° per metre) turns less than 10° in 2 m.
        let roll: Vec<(f64, f64)> =
            (0..=300).map(|i| i as f64 * 0.1).map(|x| (x, -(x * x) * 1.5f64.to_radians() / 2.0)).collect();
        let s = MeasuredProfile::fit(&roll, &SmoothingOptions::default()).unwrap();
        assert_eq!(knuckle_x_m(&s, &KnuckleOptions::default()), None);
    }
}
