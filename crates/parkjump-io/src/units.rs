//! What the two columns mean ([`Layout`]) and the length unit they are in ([`Units`]).

use std::fmt;
use std::str::FromStr;

use thiserror::Error;

/// Metres in one international foot (exact, by definition since 1959).
pub const METRES_PER_FOOT: f64 = 0.3048;

/// What the two used columns of a survey hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Layout {
    /// Column 1: horizontal distance x; column 2: height y. Both lengths.
    Xy,
    /// Column 1: distance measured along the snow surface (a length);
    /// column 2: surface angle in degrees (an inclinometer survey).
    /// The angle is never converted: it is degrees in and degrees out.
    DistanceAngle,
    /// Columns 1–3: easting, northing, elevation (a 3-D survey, e.g. a GNSS
    /// rover file). All lengths. The elevations are in [`crate::Rows::third`].
    Enz,
}

impl Layout {
    /// Whether the second column is a length (and so is converted from feet).
    pub fn second_is_length(self) -> bool {
        match self {
            Layout::Xy | Layout::Enz => true,
            Layout::DistanceAngle => false,
        }
    }

    /// How many columns the layout reads: 2, or 3 for [`Layout::Enz`].
    pub fn columns(self) -> usize {
        match self {
            Layout::Xy | Layout::DistanceAngle => 2,
            Layout::Enz => 3,
        }
    }
}

impl fmt::Display for Layout {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Layout::Xy => "xy",
            Layout::DistanceAngle => "distance-angle",
            Layout::Enz => "enz",
        })
    }
}

/// A layout name that is not one of those [`Layout::from_str`] accepts.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("unknown layout '{text}': use 'xy', 'distance-angle' or 'enz'")]
pub struct ParseLayoutError {
    /// The text given.
    pub text: String,
}

impl FromStr for Layout {
    type Err = ParseLayoutError;

    /// Accepts `xy`, `distance-angle` (also `distance_angle`, `da`) and
    /// `enz` (also `e-n-z`, `e,n,z`), ignoring case and surrounding spaces.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "xy" | "x-y" | "x,y" => Ok(Layout::Xy),
            "distance-angle" | "distance_angle" | "da" => Ok(Layout::DistanceAngle),
            "enz" | "e-n-z" | "e,n,z" => Ok(Layout::Enz),
            _ => Err(ParseLayoutError { text: s.into() }),
        }
    }
}

/// The length unit of a survey file. Applies to lengths only (x, y, distance),
/// never to angles, which are always degrees.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Units {
    /// Metres (what this crate returns).
    Metres,
    /// International feet, 1 ft = 0.3048 m exactly.
    Feet,
}

impl Units {
    /// Metres in one unit: 1 for [`Units::Metres`], 0.3048 for [`Units::Feet`].
    ///
    /// # Example
    /// ```
    /// use parkjump_io::Units;
    /// assert_eq!(10.0 * Units::Feet.metres_per_unit(), 3.048);
    /// ```
    pub fn metres_per_unit(self) -> f64 {
        match self {
            Units::Metres => 1.0,
            Units::Feet => METRES_PER_FOOT,
        }
    }
}

impl fmt::Display for Units {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Units::Metres => "m",
            Units::Feet => "ft",
        })
    }
}

/// A unit name that is not one of those [`Units::from_str`] accepts.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("unknown length unit '{text}': use 'm' (metres) or 'ft' (feet)")]
pub struct ParseUnitsError {
    /// The text given.
    pub text: String,
}

impl FromStr for Units {
    type Err = ParseUnitsError;

    /// Accepts `m`, `metre(s)`, `meter(s)`, `ft`, `foot`, `feet`, ignoring
    /// case and surrounding spaces.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "m" | "metre" | "metres" | "meter" | "meters" => Ok(Units::Metres),
            "ft" | "foot" | "feet" => Ok(Units::Feet),
            _ => Err(ParseUnitsError { text: s.into() }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_parse_all_spellings() {
        for s in ["m", "metres", "meters", "metre", " M ", "Metres"] {
            assert_eq!(s.parse::<Units>(), Ok(Units::Metres), "{s:?}");
        }
        for s in ["ft", "feet", "foot", "FT"] {
            assert_eq!(s.parse::<Units>(), Ok(Units::Feet), "{s:?}");
        }
        let err = "yd".parse::<Units>().unwrap_err();
        assert_eq!(err.to_string(), "unknown length unit 'yd': use 'm' (metres) or 'ft' (feet)");
    }

    #[test]
    fn units_display_round_trips() {
        for u in [Units::Metres, Units::Feet] {
            assert_eq!(u.to_string().parse::<Units>(), Ok(u));
        }
    }

    #[test]
    fn foot_is_exact() {
        assert_eq!(Units::Feet.metres_per_unit(), 0.3048);
        assert_eq!(Units::Metres.metres_per_unit(), 1.0);
    }

    #[test]
    fn layout_parses_and_round_trips() {
        for l in [Layout::Xy, Layout::DistanceAngle, Layout::Enz] {
            assert_eq!(l.to_string().parse::<Layout>(), Ok(l));
        }
        assert_eq!("DA".parse::<Layout>(), Ok(Layout::DistanceAngle));
        assert!("polar".parse::<Layout>().is_err());
    }
}
