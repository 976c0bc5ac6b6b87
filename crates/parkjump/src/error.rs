//! One error type for the whole library.
//!
//! Every variant carries the offending value and, where there is one, the
//! limit it broke, so that a message can be shown to a park manager as it is.
//! Lengths are in metres, speeds in m/s and angles in degrees in the
//! *messages* (that is what people read); the fields say their unit.

use thiserror::Error;

/// Result alias used throughout the crate.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Everything that can go wrong in parkjump's physics.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum Error {
    /// A parameter is NaN or infinite.
    #[error("{field} must be a finite number, got {value}")]
    NotFinite {
        /// Name of the parameter, as the user knows it.
        field: &'static str,
        /// The value given.
        value: f64,
    },
    /// A parameter is outside the range where the model means anything.
    #[error("{field} = {} is out of range: {limit}", crate::ranges::readable(*value))]
    OutOfRange {
        /// Name of the parameter, as the user knows it.
        field: &'static str,
        /// The value given.
        value: f64,
        /// The limit, in words (e.g. "must be > 0").
        limit: String,
    },
    /// A measured profile whose x goes backwards.
    #[error("profile row {row}: x = {x_m} m is less than the previous x = {previous_x_m} m (x must not decrease)")]
    XDecreasing {
        /// 1-based index of the offending point.
        row: usize,
        /// Its x, m.
        x_m: f64,
        /// The previous point's x, m.
        previous_x_m: f64,
    },
    /// A measured profile with too few distinct stations.
    #[error("a measured profile needs at least {needed} distinct x stations, got {got}")]
    TooFewPoints {
        /// Minimum number of distinct stations.
        needed: usize,
        /// Number given.
        got: usize,
    },
    /// A query outside a profile's extent.
    #[error("x = {x_m} m is outside the profile, which spans {start_m} m to {end_m} m")]
    OutsideProfile {
        /// The x asked for, m.
        x_m: f64,
        /// Start of the profile, m.
        start_m: f64,
        /// End of the profile, m.
        end_m: f64,
    },
    /// A profile piece that cannot be built (e.g. a surface turning vertical).
    #[error("invalid profile: {reason}")]
    InvalidProfile {
        /// Why.
        reason: String,
    },
    /// The rider came to rest on the snow before the end of the profile.
    #[error("the rider stops at x = {x_m:.2} m ({distance_m:.2} m along the surface) before reaching the end at x = {end_x_m:.2} m; about {missing_speed_m_s:.2} m/s more speed at the start would be needed")]
    RiderStops {
        /// Where the rider stopped, m.
        x_m: f64,
        /// Arc length travelled, m.
        distance_m: f64,
        /// The end of the profile, m.
        end_x_m: f64,
        /// Extra starting speed that would carry the rider to the end, m/s
        /// (an estimate from the energy still to be lost, see `slide`).
        missing_speed_m_s: f64,
    },
    /// The rider cannot start moving from rest: the slope is too shallow for
    /// the friction.
    #[error("a rider at rest at x = {x_m:.2} m does not start to slide: slope {slope_deg:.2}° is not steeper than the friction angle {friction_angle_deg:.2}°")]
    CannotStart {
        /// Where, m.
        x_m: f64,
        /// Pitch of the surface there, degrees (positive downhill).
        slope_deg: f64,
        /// atan(μ), degrees.
        friction_angle_deg: f64,
    },
    /// No landing within the flight-time limit.
    #[error("no landing within the flight-time limit of {limit_s} s")]
    NoLanding {
        /// The limit, s.
        limit_s: f64,
    },
    /// The flight left the end of the landing profile without touching it.
    #[error("the rider flies past the end of the landing surface at x = {end_x_m:.2} m while still {height_above_m:.2} m above it")]
    FlewPastEnd {
        /// Where the surface ends, m.
        end_x_m: f64,
        /// Height of the path above the surface's end, m.
        height_above_m: f64,
    },
    /// The flight starts below the landing surface.
    #[error("the flight starts {depth_m:.3} m below the landing surface at x = {x_m:.2} m")]
    StartsBelowSurface {
        /// Where, m.
        x_m: f64,
        /// How far below, m.
        depth_m: f64,
    },
    /// The design rider leaves the snow on the approach, before the lip, so
    /// the lip speed (the design speed) depends on how they land again.
    #[error(
        "the design rider leaves the snow at x = {x_m:.2} m, {before_lip_m:.2} m before the lip, at {speed_m_s:.2} m/s \
         (a crest of the approach taken fast): the design speed would depend on how they land again; smooth the \
         approach there, start lower, or give the design speed (design_speed_override_m_s)"
    )]
    LeavesSnowBeforeLip {
        /// Where the rider leaves the snow, ground-frame x, m.
        x_m: f64,
        /// How far before the lip, horizontally, m.
        before_lip_m: f64,
        /// Speed there, m/s.
        speed_m_s: f64,
    },
    /// An integration needed more steps than allowed.
    #[error(
        "integration did not finish within {max_steps} steps (at t = {at}); tighten the input or raise the step limit"
    )]
    StepLimit {
        /// The limit.
        max_steps: usize,
        /// Independent variable reached.
        at: f64,
    },
    /// A root or shooting solve that found no answer.
    #[error("{what}: {reason}")]
    NoSolution {
        /// What was being solved for.
        what: &'static str,
        /// Why it failed, with the numbers.
        reason: String,
    },
    /// Inconsistent geometry or design constraints.
    #[error("{0}")]
    Infeasible(String),
}

/// Checks that `value` is finite, naming `field` otherwise.
pub(crate) fn finite(field: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::NotFinite { field, value })
    }
}

/// Checks `value > 0` (and finite).
pub(crate) fn positive(field: &'static str, value: f64) -> Result<f64> {
    finite(field, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(Error::OutOfRange { field, value, limit: "must be > 0".into() })
    }
}

/// Checks `value >= 0` (and finite).
pub(crate) fn non_negative(field: &'static str, value: f64) -> Result<f64> {
    finite(field, value)?;
    if value >= 0.0 {
        Ok(value)
    } else {
        Err(Error::OutOfRange { field, value, limit: "must be >= 0".into() })
    }
}

/// Checks `lo <= value <= hi` (and finite); the limit text gives units.
pub(crate) fn within(field: &'static str, value: f64, lo: f64, hi: f64, unit: &str) -> Result<f64> {
    finite(field, value)?;
    if (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(Error::OutOfRange { field, value, limit: format!("must be between {lo} and {hi}{unit}") })
    }
}
