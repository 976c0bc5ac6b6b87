//! The paper's standard shapes: the approach–transition–takeoff geometry
//! (Table II, Sec. III.B) and the tabletop landing (Eq. 15).

#[cfg(test)]
use super::Profile;
use super::{Piecewise, PiecewiseBuilder};
use crate::error::{non_negative, positive, within, Error, Result};

/// Shortest straight (approach or takeoff) built as its own segment, m: a
/// shorter one (`--takeoff-length-m 1e-308`) has no length in floating point
/// once added to the transition's end x, and is left out (the same 1e-9 m
/// as the joins of a piecewise profile are matched to).
const MIN_STRAIGHT_M: f64 = 1e-9;

/// Approach, transition and takeoff of `conventions.md`: a straight approach
/// of `approach_length_m` (along the slope) at pitch `approach_pitch_rad`,
/// starting at rest at (0, 0); a circular transition of `radius_m` turning
/// from −θ_A to +θ_T; a straight takeoff of `takeoff_length_m` ending at the lip.
///
/// Pitches are positive numbers: `approach_pitch_rad` for a descending
/// approach, `takeoff_angle_rad` for a ramp rising toward the lip.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StandardTakeoff {
    /// θ_A, rad, positive downhill.
    pub approach_pitch_rad: f64,
    /// L_A along the slope, m (may be 0 for geometry-only questions).
    pub approach_length_m: f64,
    /// Transition radius R, m.
    pub radius_m: f64,
    /// θ_T, rad, positive rising.
    pub takeoff_angle_rad: f64,
    /// L_TO along the ramp, m (the paper uses 4 m).
    pub takeoff_length_m: f64,
}

impl StandardTakeoff {
    /// Validates the geometry.
    ///
    /// # Errors
    /// Pitches outside 0…60° (approach) or 0…60° (takeoff), non-positive
    /// radius, negative lengths.
    pub fn validate(&self) -> Result<()> {
        within("approach_deg", self.approach_pitch_rad.to_degrees(), 0.0, 60.0, "°")?;
        within("takeoff_deg", self.takeoff_angle_rad.to_degrees(), 0.0, 60.0, "°")?;
        positive("radius_m", self.radius_m)?;
        non_negative("approach_length_m", self.approach_length_m)?;
        non_negative("takeoff_length_m", self.takeoff_length_m)?;
        if self.takeoff_angle_rad <= -self.approach_pitch_rad {
            return Err(Error::TakeoffBelowSlope {
                takeoff_angle_rad: self.takeoff_angle_rad,
                approach_pitch_rad: self.approach_pitch_rad,
            });
        }
        Ok(())
    }

    /// The surface from the start (0, 0) to the lip.
    ///
    /// # Errors
    /// As [`Self::validate`].
    pub fn profile(&self) -> Result<Piecewise> {
        self.validate()?;
        let mut b = PiecewiseBuilder::new(0.0, 0.0, -self.approach_pitch_rad);
        if self.approach_length_m > MIN_STRAIGHT_M {
            b = b.line(self.approach_length_m);
        }
        b = b.arc_to_angle(self.radius_m, self.takeoff_angle_rad);
        if self.takeoff_length_m > MIN_STRAIGHT_M {
            b = b.line(self.takeoff_length_m);
        }
        b.build()
    }

    /// Start of the transition (end of the approach), (x, y) m, start at (0, 0).
    pub fn transition_start_m(&self) -> (f64, f64) {
        let a = self.approach_pitch_rad;
        (self.approach_length_m * a.cos(), -self.approach_length_m * a.sin())
    }

    /// The lip (x, y), m, with the start at (0, 0): closed form.
    pub fn lip_m(&self) -> (f64, f64) {
        let (a, t, r, l) = (self.approach_pitch_rad, self.takeoff_angle_rad, self.radius_m, self.takeoff_length_m);
        let (x0, y0) = self.transition_start_m();
        let x = x0 + r * (t.sin() + a.sin()) + l * t.cos();
        let y = y0 + r * (a.cos() - t.cos()) + l * t.sin();
        (x, y)
    }

    /// Height of the takeoff (Table II): vertical distance from the lip down to
    /// the parent-slope line through the start of the transition, m.
    pub fn lip_height_m(&self) -> f64 {
        let (x0, y0) = self.transition_start_m();
        let (xl, yl) = self.lip_m();
        yl - (y0 - self.approach_pitch_rad.tan() * (xl - x0))
    }

    /// The x-range of the transition arc, m.
    pub fn transition_x_range_m(&self) -> (f64, f64) {
        let (x0, _) = self.transition_start_m();
        let (a, t, r) = (self.approach_pitch_rad, self.takeoff_angle_rad, self.radius_m);
        (x0, x0 + r * (t.sin() + a.sin()))
    }
}

/// The tabletop landing of Eq. 15, origin at the lip: a deck at y = −H for
/// 0 ≤ x < D, then a landing line of pitch θ_L from the knuckle at x = D.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tabletop {
    /// H: height of the lip above the deck, m (≥ 0).
    pub lip_height_m: f64,
    /// D: deck length, m (≥ 0).
    pub deck_m: f64,
    /// θ_L: landing pitch, rad, positive descending.
    pub landing_pitch_rad: f64,
    /// Horizontal length of the landing line after the knuckle, m.
    pub landing_length_x_m: f64,
}

impl Tabletop {
    /// Validates the shape.
    ///
    /// # Errors
    /// Negative H or D, landing pitch outside 0…80°, non-positive landing length.
    pub fn validate(&self) -> Result<()> {
        non_negative("lip_height_m", self.lip_height_m)?;
        non_negative("deck_m", self.deck_m)?;
        within("landing_deg", self.landing_pitch_rad.to_degrees(), 0.0, 80.0, "°")?;
        positive("landing length", self.landing_length_x_m)?;
        Ok(())
    }

    /// The surface y_L(x) of Eq. 15 from x = 0 to the end of the landing.
    ///
    /// # Errors
    /// As [`Self::validate`].
    pub fn profile(&self) -> Result<Piecewise> {
        self.validate()?;
        let mut b = PiecewiseBuilder::new(0.0, -self.lip_height_m, 0.0);
        if self.deck_m > 0.0 {
            b = b.line(self.deck_m);
        }
        b.kink_to_angle(-self.landing_pitch_rad).line_to_x(self.deck_m + self.landing_length_x_m).build()
    }

    /// Eq. 15 evaluated directly (for tests and cross-checks), m.
    pub fn height_eq15_m(&self, x_m: f64) -> f64 {
        if x_m >= self.deck_m {
            -self.landing_pitch_rad.tan() * (x_m - self.deck_m) - self.lip_height_m
        } else {
            -self.lip_height_m
        }
    }
}

/// Ensures a profile's piece at `x` has the pitch the caller expects (used by tests).
#[cfg(test)]
fn pitch_deg_at(p: &impl Profile, x: f64) -> f64 {
    -p.angle_rad(x).to_degrees()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_straight_too_short_for_floating_point_is_left_out() {
        // 1e-308 m after a transition ending near x = 38 m adds nothing to x:
        // built as a segment it had no length and the profile was refused.
        let s = StandardTakeoff {
            approach_pitch_rad: 15f64.to_radians(),
            approach_length_m: 30.0,
            radius_m: 15.0,
            takeoff_angle_rad: 20f64.to_radians(),
            takeoff_length_m: 1e-308,
        };
        let p = s.profile().expect("a negligible takeoff straight is no error");
        let zero = StandardTakeoff { takeoff_length_m: 0.0, ..s }.profile().unwrap();
        assert_eq!(p.segments().len(), zero.segments().len());
        let tiny_approach = StandardTakeoff { approach_length_m: 1e-300, ..s };
        assert!(tiny_approach.profile().is_ok());
    }

    #[test]
    fn table_ii_lip_heights_to_three_decimals() {
        // The four rows of Table II, as the paper's claims hold them.
        for (t, r) in [(10.0, 15.0), (25.0, 15.0), (10.0, 20.0), (25.0, 20.0)] {
            let h = crate::paper::paper_number(&crate::paper::Quantity::LipHeight {
                takeoff_angle_rad: f64::to_radians(t),
                radius_m: r,
            });
            let s = StandardTakeoff {
                approach_pitch_rad: 15f64.to_radians(),
                approach_length_m: 50.0,
                radius_m: r,
                takeoff_angle_rad: f64::to_radians(t),
                takeoff_length_m: 4.0,
            };
            let got = s.lip_height_m();
            assert!((got - h).abs() < 5e-4, "θT={t} R={r}: {got:.4} vs Table II {h}");
            // The built profile ends at the closed-form lip.
            let p = s.profile().unwrap();
            let (xl, yl) = s.lip_m();
            assert!((p.x_end_m() - xl).abs() < 1e-9 && (p.height_m(xl) - yl).abs() < 1e-9);
            assert!((pitch_deg_at(&p, xl - 0.1) + t).abs() < 1e-9);
        }
    }

    #[test]
    fn tabletop_matches_eq15() {
        let t = Tabletop {
            lip_height_m: 1.5,
            deck_m: 9.1,
            landing_pitch_rad: 30f64.to_radians(),
            landing_length_x_m: 30.0,
        };
        let p = t.profile().unwrap();
        for i in 0..=390 {
            let x = i as f64 * 0.1;
            assert!((p.height_m(x) - t.height_eq15_m(x)).abs() < 1e-9, "x={x}");
        }
        assert_eq!(p.breakpoints_m(), vec![9.1]);
        // Zero height and deck: a straight landing from the lip.
        let s = Tabletop { lip_height_m: 0.0, deck_m: 0.0, ..t };
        let p = s.profile().unwrap();
        assert!(p.height_m(0.0).abs() < 1e-12 && (p.height_m(10.0) + 10.0 * 30f64.to_radians().tan()).abs() < 1e-9);
    }
}
