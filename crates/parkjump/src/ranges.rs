//! One documented range per physical input, used everywhere.
//!
//! Every command of the CLI checks its flags against these (and shows them in
//! `--help`), the web layer can do the same, and the library's own checks
//! ([`crate::Conditions::validate`], the analysis options) use the same
//! constants, so a value accepted at the edge is accepted inside. Each range
//! says why its bounds are where they are. Angles are in degrees and given as
//! the user gives them (pitches positive, see [`crate::conventions`]); every
//! other value is SI.
//!
//! A value inside its range gives a finite answer or a named error (a rider
//! who stops, a landing that is missed); it never gives NaN.
//!
//! # Example
//! ```
//! use parkjump::ranges::MASS_KG;
//! assert!(MASS_KG.contains(75.0));
//! assert!(!MASS_KG.contains(f64::NAN));
//! let e = MASS_KG.check("mass_kg", 1e9).unwrap_err();
//! assert_eq!(e.to_string(), "mass_kg = 1e9 is out of range: must be between 10 and 300 kg");
//! ```

use crate::error::{Error, Result};
use serde::Serialize;

/// The closed range `[min, max]` of one physical quantity, in display units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Range {
    /// What the quantity is, in words.
    pub quantity: &'static str,
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
    /// Unit as shown to people ("m", "m/s", "°", "" for a ratio).
    pub unit: &'static str,
    /// Why the bounds are where they are.
    pub reason: &'static str,
}

impl Range {
    /// Whether `value` is finite and inside the range.
    pub fn contains(&self, value: f64) -> bool {
        value.is_finite() && value >= self.min && value <= self.max
    }

    /// The range in words: "between 10 and 300 kg".
    pub fn describe(&self) -> String {
        let unit = match self.unit {
            "" => String::new(),
            "°" => "°".into(),
            u => format!(" {u}"),
        };
        format!("between {} and {}{unit}", readable(self.min), readable(self.max))
    }

    /// The bounds in words: "10 to 300 kg".
    pub fn bounds(&self) -> String {
        self.describe().trim_start_matches("between ").replacen(" and ", " to ", 1)
    }

    /// Checks `value`, naming it `field` in the error.
    ///
    /// # Errors
    /// [`Error::NotFinite`] for NaN or ±∞, [`Error::OutOfRange`] (with
    /// [`Range::describe`] as the limit) outside the range.
    pub fn check(&self, field: &'static str, value: f64) -> Result<f64> {
        if !value.is_finite() {
            return Err(Error::NotFinite { field, value });
        }
        if self.contains(value) {
            Ok(value)
        } else {
            Err(Error::OutOfRange { field, value, limit: format!("must be {}", self.describe()) })
        }
    }
}

/// A number as people read it: up to 6 significant digits, exponent notation
/// for very large or very small magnitudes (never a 300-digit expansion).
///
/// ```
/// use parkjump::ranges::readable;
/// assert_eq!(readable(1e-308), "1e-308");
/// assert_eq!(readable(0.25), "0.25");
/// assert_eq!(readable(9.144), "9.144");
/// assert_eq!(readable(1.0 / 3.0), "0.333333");
/// assert_eq!(readable(-2.6), "-2.6");
/// assert_eq!(readable(1e12), "1e12");
/// ```
pub fn readable(value: f64) -> String {
    if !value.is_finite() {
        return format!("{value}");
    }
    let a = value.abs();
    if a != 0.0 && !(1e-4..1e9).contains(&a) {
        let s = format!("{value:.5e}");
        // Trim trailing zeros of the mantissa: 1.00000e-308 → 1e-308.
        let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
        let m = if m.contains('.') { m.trim_end_matches('0').trim_end_matches('.') } else { m };
        return format!("{m}e{e}");
    }
    let digits = (6 - 1 - a.log10().floor().max(-4.0) as i32).clamp(0, 10) as usize;
    let s = format!("{value:.digits$}");
    let s = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s };
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

macro_rules! ranges {
    ($($(#[$doc:meta])* $name:ident = $quantity:literal, $min:expr, $max:expr, $unit:literal, $reason:literal;)*) => {
        $(
            $(#[$doc])*
            #[doc = concat!("\n\n", $reason)]
            pub const $name: Range = Range { quantity: $quantity, min: $min, max: $max, unit: $unit, reason: $reason };
        )*
        /// Every range, in the order of this module.
        pub const ALL: &[(&str, Range)] = &[$((stringify!($name), $name)),*];
    };
}

ranges! {
    /// Rider mass with gear.
    MASS_KG = "rider mass", 10.0, 300.0, "kg",
        "From a small child to a heavy adult with gear; the paper uses 75 kg.";
    /// Drag area C_dA.
    CDA_M2 = "drag area C_dA", 0.0, 2.0, "m²",
        "0 is no drag (the paper's closed forms); Table I gives 0.279 tucked to 0.836 standing, so 2 m² covers any posture.";
    /// Air density ρ.
    AIR_DENSITY_KG_M3 = "air density", 0.3, 2.0, "kg/m³",
        "Eq. 3 gives 0.4 kg/m³ at 9000 m and 1.8 kg/m³ at −500 m and −60 °C; sea-level air is about 1.2.";
    /// Altitude for Eq. 3.
    ALTITUDE_M = "altitude", -500.0, 9000.0, "m",
        "Where Eq. 3's exponential atmosphere applies: from the Dead Sea shore to above the highest ski area.";
    /// Air temperature for Eq. 3.
    TEMPERATURE_C = "air temperature", -60.0, 50.0, "°C",
        "Colder or warmer air than any snow park sees.";
    /// Kinetic friction coefficient μ.
    FRICTION = "friction coefficient μ", 0.0, 1.0, "",
        "Snow on ski or board is 0.04–0.12 (Table I); μ = 1 would stop a rider on a 45° slope.";
    /// Lift-to-drag ratio ρ_ld.
    LIFT_DRAG_RATIO = "lift-to-drag ratio", 0.0, 1.0, "",
        "Table I gives 0–0.1 for a rider; 1 is a wing, well beyond any rider.";
    /// Horizontal or vertical wind speed.
    WIND_M_S = "wind speed", -60.0, 60.0, "m/s",
        "Hurricane force is 33 m/s; no park runs in more. Positive blows downhill.";
    /// Pitch of an approach or parent slope (positive descending).
    SLOPE_DEG = "slope pitch", 0.5, 45.0, "°",
        "Below 0.5° nothing slides or the approach is flat ground; above 45° no park builds an approach.";
    /// Takeoff angle θ_T (positive rising to the lip).
    TAKEOFF_DEG = "takeoff angle", 1.0, 60.0, "°",
        "Below 1° the ramp is flat; park jumps use 10–35°, and Eq. 20 needs the ramp below 60°.";
    /// Landing pitch θ_L (positive descending).
    LANDING_DEG = "landing pitch", 0.0, 60.0, "°",
        "0 is a flat landing; built landings are 25–40°, and 60° is beyond any snowcat or winch.";
    /// Steepest groomable pitch.
    BUILDABLE_DEG = "buildable pitch", 5.0, 60.0, "°",
        "Snowcats groom up to about 30° without a winch (Sec. V); 60° is the limit with one.";
    /// A takeoff or design speed at the lip.
    SPEED_M_S = "takeoff speed", 1.0, 60.0, "m/s",
        "Below 1 m/s a rider does not clear the lip; 60 m/s (216 km/h) is beyond any park rider.";
    /// A speed at the start of a slide (0: from rest).
    START_SPEED_M_S = "start speed", 0.0, 60.0, "m/s",
        "From rest up to the fastest takeoff speed.";
    /// The fastest takeoff speed a search considers.
    MAX_TAKEOFF_SPEED_M_S = "fastest takeoff speed considered", 1.0, 100.0, "m/s",
        "The landing search brackets the takeoff speed between 1 mm/s and this; below 1 m/s nothing lands past the lip.";
    /// Pop: extra takeoff speed normal to the ramp (Eq. 12).
    POP_M_S = "pop speed", -3.0, 3.0, "m/s",
        "McNeil's field range is −2.6 to +1.2 m/s (a negative pop is absorbing the lip); ±3 m/s covers it with margin.";
    /// Sideways takeoff speed.
    LATERAL_M_S = "sideways takeoff speed", -10.0, 10.0, "m/s",
        "A rider drifting sideways at the lip, far beyond a controlled takeoff.";
    /// An equivalent fall height, designed or as a criterion.
    EFH_M = "equivalent fall height", 0.05, 5.0, "m",
        "Below 5 cm no surface can be shaped; the USTPC criterion is 1.5 m and 5 m is a fall from two storeys.";
    /// Height of a lip above a deck or the ground.
    LIP_HEIGHT_M = "lip height", 0.0, 20.0, "m",
        "0 is a landing starting at the lip; 20 m is beyond any built jump.";
    /// Deck (table) length of a tabletop.
    DECK_M = "deck length", 0.0, 100.0, "m",
        "0 is no deck; the paper's tabletops are 3–30 m.";
    /// A length of surface (approach, landing, slope).
    LENGTH_M = "length", 0.1, 2000.0, "m",
        "From a few centimetres to the longest park run.";
    /// Straight takeoff length L_TO.
    TAKEOFF_LENGTH_M = "straight takeoff length", 0.0, 50.0, "m",
        "The paper uses 4 m; the USTPC rule asks 0.3 s × speed, under 20 m at any park speed.";
    /// A transition radius.
    RADIUS_M = "transition radius", 1.0, 200.0, "m",
        "Tighter than 1 m is a kink; wider than 200 m is a straight slope at park scale.";
    /// A limit on the normal acceleration of a transition or bucket.
    ACCEL_G = "normal acceleration limit", 1.2, 10.0, "g",
        "It must exceed the 1 g of standing still; the USTPC asks for 2 g radial (3 g total), and 10 g injures.";
    /// A limit on the radial acceleration v²/R.
    RADIAL_G = "radial acceleration limit", 0.5, 10.0, "g",
        "The USTPC limit is 2 g; the range brackets any study of it.";
    /// Width of the takeoff.
    WIDTH_M = "takeoff width", 0.1, 50.0, "m",
        "From a narrow rail-width kicker to the widest pro jump.";
    /// Depth of snow.
    SNOW_DEPTH_M = "snow depth", 0.01, 100.0, "m",
        "A depth limit for the space box, from a centimetre to any pile of snow.";
    /// Horizontal distance from the lip (boundary points, space box, jump distances).
    DISTANCE_M = "distance from the lip", 0.1, 500.0, "m",
        "From just past the lip to beyond the longest jump on record.";
    /// A vertical coordinate of a boundary point, relative to the lip.
    HEIGHT_M = "height relative to the lip", -500.0, 500.0, "m",
        "Within any park's relief.";
    /// A spacing of output points, stations or samples.
    SPACING_M = "spacing", 0.01, 100.0, "m",
        "A centimetre is finer than any staking; together with the row cap (`MAX_ROWS`) it keeps outputs finite.";
    /// Smoothing bandwidth of a survey.
    SMOOTHING_M = "smoothing bandwidth", 0.05, 50.0, "m",
        "At least a few survey points wide at 1–5 cm spacing, at most the length of a jump.";
    /// A survey's error bound.
    SURVEY_SIGMA_M = "survey error", 0.0001, 1.0, "m",
        "From a total station's tenth of a millimetre to a metre (a hand-drawn profile).";
    /// Azimuth of a jump's centre line.
    AZIMUTH_DEG = "azimuth", -360.0, 360.0, "°",
        "Any direction, clockwise from north, either sign.";
    /// Flight-time limit.
    FLIGHT_TIME_S = "flight-time limit", 0.1, 600.0, "s",
        "A park flight lasts 1–4 s; ten minutes is a safe upper bound for any search.";
    /// A threshold on the total backward angle (Sec. IV).
    BACKWARD_ANGLE_DEG = "backward-angle threshold", 1.0, 360.0, "°",
        "Sec. IV's bands are 90° and 180°; a full turn bounds any threshold.";
    /// A coordinate of the lip in a survey's own frame.
    COORDINATE_M = "survey coordinate", -100000.0, 100000.0, "m",
        "Any local survey frame; the lip is moved to the origin.";
}

/// Most rows any output (table, CSV, JSON list) may have: spacings are
/// checked against the span they cover so a tiny spacing is refused instead
/// of producing millions of identical rows.
pub const MAX_ROWS: usize = 100_000;

/// Largest |takeoff angle| the library's flights and analyses accept, °:
/// wider than [`TAKEOFF_DEG`] (the input range at the edges) so that a
/// surveyed lip or a ramp rising or falling steeply can be studied, yet short
/// of ±90°, where the takeoff direction is vertical and the paper's
/// formulas (tan θ, 1/cos θ) break down.
pub const MAX_ABS_TAKEOFF_DEG: f64 = 80.0;
/// Steepest landing pitch the library's analyses accept, °: the same bound
/// as [`MAX_ABS_TAKEOFF_DEG`], short of a vertical wall.
pub const MAX_LANDING_PITCH_DEG: f64 = 80.0;
/// Largest |pop| the library accepts, m/s: several times McNeil's field
/// range (−2.6 to +1.2 m/s) and [`POP_M_S`], so that studies may go beyond
/// it; anything larger is a units mistake, not a rider.
pub const MAX_ABS_POP_M_S: f64 = 20.0;
/// Largest |sideways takeoff speed| the library accepts, m/s: five times
/// [`LATERAL_M_S`]; anything larger is a units mistake, not a rider.
pub const MAX_ABS_LATERAL_M_S: f64 = 50.0;
/// Fastest speed (takeoff, start of a slide) the library accepts, m/s:
/// beyond [`SPEED_M_S`] and [`MAX_TAKEOFF_SPEED_M_S`]' top (100 m/s,
/// 360 km/h, faster than any skier has gone), so searches can bracket.
pub const MAX_SPEED_M_S: f64 = 100.0;

/// Most cases a sweep may have: 10⁷ flights take about ten seconds on two
/// cores, and the cases are streamed, never held in memory.
pub const MAX_SWEEP_CASES: usize = 10_000_000;

/// Checks that a `span_m` covered every `spacing_m` gives at most
/// [`MAX_ROWS`] rows, naming `field`.
///
/// # Errors
/// [`Error::OutOfRange`] with the smallest spacing that fits.
pub fn check_rows(field: &'static str, spacing_m: f64, span_m: f64) -> Result<usize> {
    SPACING_M.check(field, spacing_m)?;
    let rows = (span_m.abs() / spacing_m).floor() + 1.0;
    if rows > MAX_ROWS as f64 {
        return Err(Error::OutOfRange {
            field,
            value: spacing_m,
            limit: format!(
                "covering {} m it would give {} rows, over the {MAX_ROWS}-row limit; use at least {} m",
                readable(span_m),
                readable(rows),
                readable(span_m.abs() / (MAX_ROWS as f64 - 1.0))
            ),
        });
    }
    Ok(rows as usize)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_range_is_ordered_finite_and_explained() {
        for (name, r) in ALL {
            assert!(r.min.is_finite() && r.max.is_finite() && r.min < r.max, "{name}");
            assert!(r.reason.len() > 20, "{name} needs a reason");
            assert!(r.contains(r.min) && r.contains(r.max) && r.contains(0.5 * (r.min + r.max)), "{name}");
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                assert!(!r.contains(bad), "{name} accepts {bad}");
                assert!(matches!(r.check("x", bad), Err(Error::NotFinite { .. })));
            }
            let above = r.max + (r.max - r.min) * 1e-6 + 1e-12;
            assert!(matches!(r.check("x", above), Err(Error::OutOfRange { .. })), "{name}");
        }
    }

    #[test]
    fn the_paper_defaults_are_inside() {
        let c = crate::Conditions::default();
        assert!(MASS_KG.contains(c.mass_kg) && CDA_M2.contains(c.cda_m2) && FRICTION.contains(c.friction));
        assert!(AIR_DENSITY_KG_M3.contains(c.air_density_kg_m3) && LIFT_DRAG_RATIO.contains(c.lift_drag_ratio));
        // Eq. 3 over the altitude and temperature ranges stays inside the density range.
        for alt in [ALTITUDE_M.min, 0.0, ALTITUDE_M.max] {
            for t in [TEMPERATURE_C.min, 0.0, TEMPERATURE_C.max] {
                let rho = crate::air_density_kg_m3(alt, t).unwrap();
                assert!(AIR_DENSITY_KG_M3.contains(rho), "{alt} m, {t} °C: {rho}");
            }
        }
        // McNeil's pop range, Table I's C_dA and μ.
        assert!(POP_M_S.contains(-2.6) && POP_M_S.contains(1.2));
        assert!(CDA_M2.contains(0.279) && CDA_M2.contains(0.836));
        assert!(FRICTION.contains(0.04) && FRICTION.contains(0.12));
    }

    #[test]
    fn row_cap() {
        assert_eq!(check_rows("spacing_m", 0.5, 100.0).unwrap(), 201);
        let e = check_rows("spacing_m", 0.01, 2000.0).unwrap_err().to_string();
        assert!(e.contains("200001 rows") && e.contains("100000-row limit") && e.contains("0.0200002 m"), "{e}");
        let e = check_rows("spacing_m", 1e-308, 10.0).unwrap_err().to_string();
        assert_eq!(e, "spacing_m = 1e-308 is out of range: must be between 0.01 and 100 m");
    }

    #[test]
    fn readable_numbers() {
        assert_eq!(readable(1e-308), "1e-308");
        assert_eq!(readable(-1.5e300), "-1.5e300");
        assert_eq!(readable(123456789.0), "123456789");
        assert_eq!(readable(0.0), "0");
        assert_eq!(readable(-0.0), "0");
        assert_eq!(readable(15.0), "15");
        assert_eq!(readable(0.000123456), "0.000123456");
    }
}
