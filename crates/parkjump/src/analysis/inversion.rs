//! Inversion hazard of a concave takeoff (Sec. IV, Eqs. 17–19, after McNeil).
//!
//! A rigid rider riding a takeoff of concave radius R_TO at speed v0 turns
//! with the surface at ω = v0/R_TO. In the air, with no torque (no drag or
//! lift moments), a rigid body keeps that angular velocity, so over the
//! drag-free flight time t_F = x_L/(v0 cos θ_T) (Eq. 17) it rotates backward
//! by φ = ω t_F = x_L/(R_TO cos θ_T) (Eq. 18). Standing normal to the ramp at
//! takeoff (tilted back by θ_T from vertical) and landing on a slope whose
//! normal is tilted forward by θ_L, the rider meets the landing at
//! Φ = φ + θ_T + θ_L (Eq. 19) from its normal, backward.
//!
//! This is a **rigid-body bound**, not a prediction: real riders move their
//! arms and legs, and the most common manoeuvre, a grab, lowers the moment of
//! inertia and so *increases* the rotation. Use it to compare takeoffs and to
//! flag curved ones, not to promise a safe landing posture.
//!
//! The straight-takeoff rules are separate design margins: a straight
//! section of at least 0.3 s × v0 (USTPC, 1.5 human reaction times) or
//! 0.25 s × v0 (Nordic jumping standard) before the lip.
//!
//! Units: SI (m, m/s, s, rad) in the spec and the results; serialized results
//! keep degree keys (`rotation_deg`, …) as the JSON contract. θ_T is
//! positive for a ramp rising to the lip, θ_L positive for a descending
//! landing.

use serde::Serialize;

use crate::error::{finite, non_negative, positive, within, Error, Result};
use crate::ranges::{MAX_ABS_TAKEOFF_DEG, MAX_LANDING_PITCH_DEG, MAX_SPEED_M_S};
use crate::surfaces::{MeasuredProfile, Profile, SmoothingOptions};

/// USTPC straight-takeoff rule: 1.5 human reaction times, s (Sec. IV).
pub const USTPC_STRAIGHT_TIME_S: f64 = 0.3;
/// Nordic ski-jumping straight-takeoff rule, s (Sec. IV).
pub const NORDIC_STRAIGHT_TIME_S: f64 = 0.25;

/// Default curvature below which a smoothed survey counts as straight, 1/m
/// (a radius of about 67 m or more). Measured on a straight 10 m survey, points
/// every 0.1 m with ±1 cm uniform noise, default smoothing of
/// [`crate::surfaces::SmoothingOptions`] (±2.5 m), 50 seeds: spurious |κ|
/// reaches 0.0027 1/m away from the ends and 0.012 1/m within one half-window
/// of an end, where the fits are one-sided — and a survey of a takeoff ends at
/// the lip. 0.015 clears that end noise; a 67 m radius would add at most
/// x_L/(67 m · cos θ_T) of inverting rotation, about 9° on a 10 m jump, small
/// against the 30°-plus margins of Eq. 19.
pub const DEFAULT_STRAIGHT_CURVATURE_TOL_PER_M: f64 = 0.015;

/// Default fit length for [`takeoff_radius_from_profile`], m (horizontal):
/// the last 3 m before the lip, about the straight section the USTPC rule asks
/// of a 10 m/s takeoff. On an 8 m radius its sagitta (c²/8R ≈ 0.14 m) is
/// fourteen times a 1 cm survey noise, so the circle fit is not noise-biased.
pub const DEFAULT_FIT_LENGTH_M: f64 = 3.0;

/// Horizontal step of the scan in [`straight_length_before_lip_m`], m; the
/// crossing is then bisected to [`STRAIGHT_BISECTION_TOL_M`]. A curved
/// stretch shorter than the step between two straight ones could be missed;
/// on a smoothed survey no feature is narrower than the smoothing window.
const STRAIGHT_SCAN_STEP_M: f64 = 0.01;
/// Most scan steps in [`straight_length_before_lip_m`] (10 km at 1 cm).
const MAX_STRAIGHT_SCAN_STEPS: usize = 1_000_000;
/// Width to which the end of the straight is bisected, m.
const STRAIGHT_BISECTION_TOL_M: f64 = 1e-6;
/// Bound on the bisection that finds where the straight takeoff begins:
/// it needs 14 halvings from the scan step to [`STRAIGHT_BISECTION_TOL_M`];
/// 60 only guards against a tolerance below f64 resolution.
const MAX_STRAIGHT_BISECTIONS: usize = 60;
/// A lip or fit start this close outside the profile, m, is on its end
/// (rounding of a computed x), not outside it.
const PROFILE_END_TOL_M: f64 = 1e-9;

/// Risk bands on the total backward angle Φ of Eq. 19, rad.
///
/// # Default
/// Warning from 70°, danger from 90°. At Φ = 90° the rigid rider's body is
/// parallel to the landing (flat on the back); beyond it the head and
/// shoulders meet the snow before the feet. The paper's Sec. IV example,
/// Φ = 126°, is therefore *danger*. A straight takeoff on a large jump with
/// θ_T = θ_L = 30° already gives Φ = 60° (the paper: "very little additional
/// inverting rotation can result in a potentially disastrous landing"); the
/// warning band starts 10° above that, within 20° of landing flat on the back.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct InversionThresholds {
    /// Φ at or above this is [`InversionRisk::Warning`], rad (serialized as
    /// `warn_deg`, degrees).
    #[serde(rename = "warn_deg", serialize_with = "crate::conventions::serialize_deg")]
    pub warn_rad: f64,
    /// Φ at or above this is [`InversionRisk::Danger`], rad (serialized as
    /// `danger_deg`, degrees).
    #[serde(rename = "danger_deg", serialize_with = "crate::conventions::serialize_deg")]
    pub danger_rad: f64,
}

impl Default for InversionThresholds {
    fn default() -> Self {
        Self { warn_rad: 70f64.to_radians(), danger_rad: 90f64.to_radians() }
    }
}

impl InversionThresholds {
    /// Checks the bands.
    ///
    /// # Errors
    /// Either not finite or not > 0, or the danger band below the warning
    /// band (named and valued in degrees, as users give them).
    pub fn validate(&self) -> Result<()> {
        let (warn_deg, danger_deg) = (self.warn_rad.to_degrees(), self.danger_rad.to_degrees());
        positive("warn_deg", warn_deg)?;
        positive("danger_deg", danger_deg)?;
        if self.danger_rad < self.warn_rad {
            return Err(Error::OutOfRange {
                field: "danger_deg",
                value: danger_deg,
                limit: format!("must not be below warn_deg = {warn_deg}°"),
            });
        }
        Ok(())
    }

    /// The band of a total backward angle `phi_total_rad`, rad.
    pub fn classify(&self, phi_total_rad: f64) -> InversionRisk {
        if phi_total_rad >= self.danger_rad {
            InversionRisk::Danger
        } else if phi_total_rad >= self.warn_rad {
            InversionRisk::Warning
        } else {
            InversionRisk::Ok
        }
    }
}

/// How worrying a total backward angle is (see [`InversionThresholds`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum InversionRisk {
    /// Below the warning band.
    Ok,
    /// In the warning band.
    Warning,
    /// At or beyond the danger angle.
    Danger,
}

/// A takeoff and jump to assess (Sec. IV).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InversionSpec {
    /// No-pop takeoff speed v0, m/s (> 0).
    pub takeoff_speed_m_s: f64,
    /// R_TO: radius of the concave curvature of the takeoff at the lip, m
    /// (> 0); `f64::INFINITY` for a straight takeoff. A convex lip is not an
    /// inverting one: pass `f64::INFINITY` (see [`FittedRadius::takeoff_radius_m`]).
    pub takeoff_radius_m: f64,
    /// θ_T, rad, positive rising toward the lip (−80°…80°).
    pub takeoff_angle_rad: f64,
    /// θ_L at the landing point, rad, positive descending (0…80°).
    pub landing_pitch_rad: f64,
    /// Horizontal jump distance x_L, m (> 0).
    pub jump_distance_m: f64,
    /// Straight part of the takeoff before the lip, m along the ramp, if
    /// known (see [`straight_length_before_lip_m`]).
    pub straight_length_m: Option<f64>,
    /// Risk bands.
    pub thresholds: InversionThresholds,
}

impl InversionSpec {
    /// Checks the spec.
    ///
    /// # Errors
    /// Each value named: speed not in (0, 100] m/s, radius NaN or ≤ 0, angles
    /// out of range, jump distance not > 0, negative straight length, bad
    /// thresholds.
    pub fn validate(&self) -> Result<()> {
        positive("takeoff_speed_m_s", self.takeoff_speed_m_s)?;
        within("takeoff_speed_m_s", self.takeoff_speed_m_s, 0.0, MAX_SPEED_M_S, " m/s")?;
        if self.takeoff_radius_m.is_nan() {
            return Err(Error::NotFinite { field: "takeoff_radius_m", value: self.takeoff_radius_m });
        }
        if self.takeoff_radius_m <= 0.0 {
            return Err(Error::OutOfRange {
                field: "takeoff_radius_m",
                value: self.takeoff_radius_m,
                limit: "must be > 0 (f64::INFINITY for a straight takeoff)".into(),
            });
        }
        within(
            "takeoff_angle_deg",
            self.takeoff_angle_rad.to_degrees(),
            -MAX_ABS_TAKEOFF_DEG,
            MAX_ABS_TAKEOFF_DEG,
            "°",
        )?;
        within("landing_pitch_deg", self.landing_pitch_rad.to_degrees(), 0.0, MAX_LANDING_PITCH_DEG, "°")?;
        positive("jump_distance_m", self.jump_distance_m)?;
        if let Some(l) = self.straight_length_m {
            non_negative("straight_length_m", l)?;
        }
        self.thresholds.validate()
    }
}

/// A straight-takeoff rule and how the takeoff fares against it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StraightCheck {
    /// The rule's time, s.
    pub time_s: f64,
    /// Required straight length, time × v0, m along the ramp.
    pub required_m: f64,
    /// Whether the given straight length meets it; `None` when none was given.
    pub passes: Option<bool>,
}

impl StraightCheck {
    fn new(time_s: f64, speed_m_s: f64, given_m: Option<f64>) -> Self {
        let required_m = time_s * speed_m_s;
        Self { time_s, required_m, passes: given_m.map(|l| l >= required_m) }
    }
}

/// Result of [`inversion`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Inversion {
    /// Angular speed of the rigid rider at takeoff, ω = v0/R_TO, rad/s (0 for
    /// a straight takeoff).
    pub omega_rad_s: f64,
    /// Drag-free flight time, Eq. 17: x_L/(v0 cos θ_T), s.
    pub flight_time_s: f64,
    /// Inverting rotation in the air, Eq. 18: φ = x_L/(R_TO cos θ_T), rad
    /// (serialized as `rotation_deg`, degrees).
    #[serde(rename = "rotation_deg", serialize_with = "crate::conventions::serialize_deg")]
    pub rotation_rad: f64,
    /// Total backward angle from the landing normal at touchdown, Eq. 19:
    /// Φ = φ + θ_T + θ_L, rad (rigid-body bound; serialized as
    /// `total_backward_angle_deg`, degrees).
    #[serde(rename = "total_backward_angle_deg", serialize_with = "crate::conventions::serialize_deg")]
    pub total_backward_angle_rad: f64,
    /// Band of Φ.
    pub risk: InversionRisk,
    /// USTPC rule: straight ≥ 0.3 s × v0.
    pub ustpc_straight: StraightCheck,
    /// Nordic rule: straight ≥ 0.25 s × v0.
    pub nordic_straight: StraightCheck,
}

/// Rigid-body inversion of a concave takeoff (Eqs. 17–19) and the
/// straight-takeoff checks.
///
/// # Errors
/// As [`InversionSpec::validate`].
///
/// # Example
/// ```
/// use parkjump::analysis::inversion::{inversion, InversionRisk, InversionSpec, InversionThresholds};
/// let spec = InversionSpec {
///     takeoff_speed_m_s: 7.2,
///     takeoff_radius_m: f64::INFINITY, // straight
///     takeoff_angle_rad: 20f64.to_radians(),
///     landing_pitch_rad: 30f64.to_radians(),
///     jump_distance_m: 8.0,
///     straight_length_m: Some(2.5),
///     thresholds: InversionThresholds::default(),
/// };
/// let i = inversion(&spec).unwrap();
/// assert_eq!(i.rotation_rad, 0.0);
/// assert!((i.total_backward_angle_rad.to_degrees() - 50.0).abs() < 1e-9);
/// assert_eq!(i.risk, InversionRisk::Ok);
/// assert_eq!(i.ustpc_straight.passes, Some(true)); // 2.5 m ≥ 0.3 s × 7.2 m/s = 2.16 m
/// ```
pub fn inversion(spec: &InversionSpec) -> Result<Inversion> {
    spec.validate()?;
    let v0 = spec.takeoff_speed_m_s;
    let omega_rad_s = v0 / spec.takeoff_radius_m; // 0 for an infinite radius
    let flight_time_s = spec.jump_distance_m / (v0 * spec.takeoff_angle_rad.cos());
    let rotation_rad = omega_rad_s * flight_time_s;
    let total_backward_angle_rad = rotation_rad + spec.takeoff_angle_rad + spec.landing_pitch_rad;
    Ok(Inversion {
        omega_rad_s,
        flight_time_s,
        rotation_rad,
        total_backward_angle_rad,
        risk: spec.thresholds.classify(total_backward_angle_rad),
        ustpc_straight: StraightCheck::new(USTPC_STRAIGHT_TIME_S, v0, spec.straight_length_m),
        nordic_straight: StraightCheck::new(NORDIC_STRAIGHT_TIME_S, v0, spec.straight_length_m),
    })
}

/// A circle fitted to the last stretch of a measured takeoff.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FittedRadius {
    /// Signed radius, m: positive concave up (an inverting takeoff), negative
    /// convex, `f64::INFINITY` when the stations are collinear.
    pub radius_m: f64,
    /// Start of the fitted stretch, m (x).
    pub from_x_m: f64,
    /// End of the fitted stretch (the lip), m (x).
    pub to_x_m: f64,
    /// Horizontal length of the stretch, m.
    pub fit_length_x_m: f64,
    /// Length of the stretch along the surface, m.
    pub fit_length_along_m: f64,
    /// Survey stations in the stretch.
    pub stations: usize,
}

impl FittedRadius {
    /// The radius to put in [`InversionSpec::takeoff_radius_m`], m: the fitted
    /// radius when concave, `f64::INFINITY` when straight or convex (a convex
    /// lip pitches the rider forward; ignoring that keeps Φ an upper bound).
    pub fn takeoff_radius_m(&self) -> f64 {
        if self.radius_m > 0.0 {
            self.radius_m
        } else {
            f64::INFINITY
        }
    }
}

/// Fits a circle (Kåsa, to the raw survey stations) over the horizontal
/// stretch [lip − `fit_length_m`, lip] of a measured takeoff: R_TO for
/// [`inversion`]. Use the last 2–3 m before the lip
/// ([`DEFAULT_FIT_LENGTH_M`]): the rotation the rider carries into the air is
/// set by the curvature where they leave, and over a longer stretch the fit
/// averages in the transition. The stretch's sagitta (fit_length²/8R) should
/// be many times the survey noise.
///
/// # Errors
/// Non-finite `lip_x_m` or `fit_length_m`; `fit_length_m` ≤ 0;
/// [`Error::OutsideProfile`] when the stretch is not inside the survey;
/// [`Error::TooFewPoints`] with fewer than 3 stations in it.
pub fn takeoff_radius_from_profile(profile: &MeasuredProfile, lip_x_m: f64, fit_length_m: f64) -> Result<FittedRadius> {
    finite("lip_x_m", lip_x_m)?;
    positive("fit_length_m", fit_length_m)?;
    let (start, end) = (profile.x_start_m(), profile.x_end_m());
    let from_x_m = lip_x_m - fit_length_m;
    for x in [lip_x_m, from_x_m] {
        if x < start - PROFILE_END_TOL_M || x > end + PROFILE_END_TOL_M {
            return Err(Error::OutsideProfile { x_m: x, start_m: start, end_m: end });
        }
    }
    let radius_m = profile.fit_circle_radius_m(from_x_m, lip_x_m)?;
    let stations = profile.stations_m().iter().filter(|&&x| x >= from_x_m && x <= lip_x_m).count();
    Ok(FittedRadius {
        radius_m,
        from_x_m,
        to_x_m: lip_x_m,
        fit_length_x_m: fit_length_m,
        fit_length_along_m: profile.arc_length_m(from_x_m, lip_x_m),
        stations,
    })
}

/// The takeoff ramp read from a survey that may continue past the lip.
#[derive(Debug, Clone, PartialEq)]
pub struct SurveyedTakeoff {
    /// The ramp: the survey's points before the lip (and the top of a
    /// vertical face at the lip), represented on their own.
    pub ramp: MeasuredProfile,
    /// The ramp's angle at the lip, rad (positive rising): its tangent at
    /// the lip, extended from the last ramp point if the lip itself is not
    /// surveyed.
    pub takeoff_angle_rad: f64,
    /// The radius fitted over the last stretch before the lip.
    pub radius: FittedRadius,
    /// Straight length before the lip, m along the surface
    /// ([`straight_length_before_lip_m`]).
    pub straight_length_m: f64,
    /// Survey points beyond the lip (a deck, a drop face, the landing),
    /// left out of the ramp.
    pub points_beyond_lip: usize,
}

/// Reads the takeoff ramp out of a survey `points_m` (x, y, m, x not
/// decreasing) whose lip is at `lip_x_m`: only the points before the lip are
/// the ramp (a tabletop's deck or a drop face after the lip would otherwise
/// bend the surface at the lip down, and a survey of a whole jump gave a
/// takeoff angle of −20.8°). At a vertical face (several points at the lip's
/// x) the top one is the lip. The radius is fitted over the last
/// `fit_length_m` (or the whole ramp if shorter), the straight length uses
/// `curvature_tol_per_m`.
///
/// # Errors
/// [`Error::TooFewPoints`] with fewer than 3 ramp stations; the errors of
/// [`MeasuredProfile::fit`], [`takeoff_radius_from_profile`] and
/// [`straight_length_before_lip_m`].
pub fn takeoff_from_survey(
    points_m: &[(f64, f64)],
    lip_x_m: f64,
    fit_length_m: f64,
    options: &SmoothingOptions,
    curvature_tol_per_m: f64,
) -> Result<SurveyedTakeoff> {
    finite("lip_x_m", lip_x_m)?;
    let tol = crate::surfaces::measured::DUPLICATE_X_TOL_M;
    let mut ramp: Vec<(f64, f64)> = points_m.iter().copied().filter(|p| p.0 < lip_x_m - tol).collect();
    let at_lip = points_m.iter().filter(|p| (p.0 - lip_x_m).abs() <= tol).map(|p| p.1).reduce(f64::max);
    if let Some(top) = at_lip {
        ramp.push((lip_x_m, top));
    }
    let points_beyond_lip = points_m.iter().filter(|p| p.0 > lip_x_m + tol).count();
    if ramp.len() < 3 {
        return Err(Error::TooFewPoints { needed: 3, got: ramp.len() });
    }
    let profile = MeasuredProfile::fit(&ramp, options)?;
    let end = profile.x_end_m();
    let fit = takeoff_radius_from_profile(&profile, end, fit_length_m.min(end - profile.x_start_m()))?;
    let straight_length_m = straight_length_before_lip_m(&profile, end, curvature_tol_per_m)?;
    Ok(SurveyedTakeoff {
        takeoff_angle_rad: profile.angle_rad(lip_x_m),
        ramp: profile,
        radius: fit,
        straight_length_m,
        points_beyond_lip,
    })
}

/// How far back from the lip the surface stays straight, m along the surface:
/// the arc length from the lip back to the first x where
/// |κ| > `curvature_tol_per_m` (concave or convex), or back to the start of
/// the profile if it never is. 0 when the lip itself is curved.
///
/// For a smoothed survey use [`DEFAULT_STRAIGHT_CURVATURE_TOL_PER_M`] (see its
/// reasoning). Smoothing spreads the transition's curvature over about one
/// half-window of [`crate::surfaces::SmoothingOptions`], so on a survey the
/// straight reads short by half to one half-window (the safe side): with the
/// default ±2.5 m window a 6 m straight reads about 4.8 m, and a straight
/// shorter than the half-window (e.g. the 2.2 m USTPC minimum at 7.2 m/s) is
/// mostly smeared away (it reads about 0.5 m). Resolve short straights with a
/// denser, cleaner survey and a smaller window (±1 m reads a 2.2 m straight
/// as about 1.75 m). An analytic profile ([`crate::surfaces::Piecewise`])
/// gives the exact length.
///
/// # Errors
/// Non-finite `lip_x_m`; `curvature_tol_per_m` not > 0;
/// [`Error::OutsideProfile`] for a lip outside the profile.
pub fn straight_length_before_lip_m(profile: &impl Profile, lip_x_m: f64, curvature_tol_per_m: f64) -> Result<f64> {
    finite("lip_x_m", lip_x_m)?;
    positive("curvature_tol_per_m", curvature_tol_per_m)?;
    let (start, end) = (profile.x_start_m(), profile.x_end_m());
    if !(start..=end).contains(&lip_x_m) {
        return Err(Error::OutsideProfile { x_m: lip_x_m, start_m: start, end_m: end });
    }
    let curved = |x: f64| profile.curvature_per_m(x).abs() > curvature_tol_per_m;
    if curved(lip_x_m) {
        return Ok(0.0);
    }
    let step = STRAIGHT_SCAN_STEP_M.max((lip_x_m - start) / MAX_STRAIGHT_SCAN_STEPS as f64);
    // Invariant: `straight_x` is straight, `curved_x` (if any) curved.
    let mut straight_x = lip_x_m;
    let mut curved_x = None;
    for _ in 0..MAX_STRAIGHT_SCAN_STEPS {
        if straight_x <= start {
            break;
        }
        let x = (straight_x - step).max(start);
        if curved(x) {
            curved_x = Some(x);
            break;
        }
        straight_x = x;
    }
    let Some(mut lo) = curved_x else {
        return Ok(profile.arc_length_m(straight_x, lip_x_m));
    };
    let mut hi = straight_x;
    // Bisection: the step (1 cm) shrinks to 1e-6 m in 14 halvings.
    for _ in 0..MAX_STRAIGHT_BISECTIONS {
        if hi - lo <= STRAIGHT_BISECTION_TOL_M {
            break;
        }
        let mid = 0.5 * (lo + hi);
        if curved(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(profile.arc_length_m(hi, lip_x_m))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surfaces::PiecewiseBuilder;

    fn deg(d: f64) -> f64 {
        d.to_radians()
    }

    fn spec(v0: f64, r: f64, t_deg: f64, l_deg: f64, x_l: f64) -> InversionSpec {
        InversionSpec {
            takeoff_speed_m_s: v0,
            takeoff_radius_m: r,
            takeoff_angle_rad: deg(t_deg),
            landing_pitch_rad: deg(l_deg),
            jump_distance_m: x_l,
            straight_length_m: None,
            thresholds: InversionThresholds::default(),
        }
    }

    #[test]
    fn equations_17_to_19() {
        let s = spec(10.0, 12.0, 25.0, 28.0, 15.0);
        let i = inversion(&s).unwrap();
        let c = deg(25.0).cos();
        assert!((i.omega_rad_s - 10.0 / 12.0).abs() < 1e-15);
        assert!((i.flight_time_s - 15.0 / (10.0 * c)).abs() < 1e-12);
        // Eq. 18 = ω t_F: the speed cancels.
        assert!((i.rotation_rad.to_degrees() - (15.0 / (12.0 * c)).to_degrees()).abs() < 1e-9);
        assert!((i.total_backward_angle_rad.to_degrees() - (i.rotation_rad.to_degrees() + 53.0)).abs() < 1e-9);
        let j = inversion(&InversionSpec { takeoff_speed_m_s: 20.0, ..s }).unwrap();
        assert!((j.rotation_rad.to_degrees() - i.rotation_rad.to_degrees()).abs() < 1e-9);
    }

    #[test]
    fn paper_sec_iv_example() {
        // Sec. IV (after McNeil): R_TO ≈ 8.1 m, v0 ≈ 7.2 m/s, a ~6 m table,
        // φ ≈ 63°, and Φ = 126° "with respect to the landing surface normal".
        // The paper gives neither x_L nor the angles. Eq. 18 with φ = 63°
        // (1.0996 rad) needs x_L = 1.0996 · 8.1 · cos θ_T; Eq. 19 with Φ = 126°
        // needs θ_T + θ_L = 63°. Assumption: θ_T = θ_L = 31.5° (the paper's
        // "θ_T = θ_L ∼ 30°"), so x_L = 7.59 m — a plausible jump over a ~6 m
        // deck. With θ_T = θ_L = 30° exactly, Eq. 19 gives 123°, not 126°.
        use crate::paper::{paper_number, Quantity};
        let (phi, big_phi) =
            (paper_number(&Quantity::InversionRotation), paper_number(&Quantity::InversionTotalBackwardAngle));
        let x_l = phi.to_radians() * 8.1 * deg(31.5).cos();
        assert!((x_l - 7.594).abs() < 1e-3 && x_l > 6.0);
        // The paper's claims are computed on this case (x_L rounded to 7.59 m).
        assert!((x_l - crate::paper::setups::SEC4_JUMP_DISTANCE_M).abs() < 5e-3);
        let i = inversion(&spec(7.2, 8.1, 31.5, 31.5, x_l)).unwrap();
        assert!((i.rotation_rad.to_degrees() - phi).abs() < 1e-9, "{}", i.rotation_rad.to_degrees());
        assert!((i.total_backward_angle_rad.to_degrees() - big_phi).abs() < 1e-9);
        assert_eq!(i.risk, InversionRisk::Danger);
        assert!((i.omega_rad_s - 0.8889).abs() < 1e-4 && (i.flight_time_s - 1.237).abs() < 1e-3);
        // The 30°/30° reading: φ = 63° needs x_L = 7.71 m and gives Φ = 123°.
        let x30 = 63f64.to_radians() * 8.1 * deg(30.0).cos();
        let j = inversion(&spec(7.2, 8.1, 30.0, 30.0, x30)).unwrap();
        assert!((j.total_backward_angle_rad.to_degrees() - 123.0).abs() < 1e-9 && j.risk == InversionRisk::Danger);
        // Straight section: 7.2 m/s → 2.16 m ≈ "about 2.2 m" (USTPC, 0.3 s);
        // the Nordic 0.25 s rule gives 1.8 m.
        assert!((i.ustpc_straight.required_m - 2.16).abs() < 1e-12);
        assert!((i.ustpc_straight.required_m - paper_number(&Quantity::InversionMinimumStraightTakeoff)).abs() < 0.05);
        assert!((i.nordic_straight.required_m - 1.8).abs() < 1e-12);
        assert_eq!(i.ustpc_straight.passes, None);
        let k = inversion(&InversionSpec { straight_length_m: Some(2.0), ..spec(7.2, 8.1, 30.0, 30.0, x30) }).unwrap();
        assert_eq!((k.ustpc_straight.passes, k.nordic_straight.passes), (Some(false), Some(true)));
    }

    #[test]
    fn straight_takeoff_has_no_rotation_and_risk_bands() {
        let i = inversion(&spec(12.0, f64::INFINITY, 30.0, 30.0, 20.0)).unwrap();
        assert_eq!((i.omega_rad_s, i.rotation_rad), (0.0, 0.0));
        assert!((i.total_backward_angle_rad.to_degrees() - 60.0).abs() < 1e-12);
        assert_eq!(i.risk, InversionRisk::Ok);
        let t = InversionThresholds::default();
        assert_eq!(
            [t.classify(deg(69.9)), t.classify(deg(70.0)), t.classify(deg(89.9)), t.classify(deg(90.0))],
            [InversionRisk::Ok, InversionRisk::Warning, InversionRisk::Warning, InversionRisk::Danger]
        );
    }

    #[test]
    fn bad_input_names_the_value() {
        let ok = spec(7.2, 8.1, 30.0, 30.0, 7.7);
        let cases = [
            (InversionSpec { takeoff_speed_m_s: 0.0, ..ok }, "takeoff_speed_m_s"),
            (InversionSpec { takeoff_speed_m_s: -3.0, ..ok }, "takeoff_speed_m_s"),
            (InversionSpec { takeoff_speed_m_s: f64::NAN, ..ok }, "takeoff_speed_m_s"),
            (InversionSpec { takeoff_radius_m: 0.0, ..ok }, "takeoff_radius_m"),
            (InversionSpec { takeoff_radius_m: -8.0, ..ok }, "takeoff_radius_m"),
            (InversionSpec { takeoff_radius_m: f64::NAN, ..ok }, "takeoff_radius_m"),
            (InversionSpec { takeoff_angle_rad: f64::NAN, ..ok }, "takeoff_angle_deg"),
            (InversionSpec { landing_pitch_rad: deg(95.0), ..ok }, "landing_pitch_deg"),
            (InversionSpec { jump_distance_m: 0.0, ..ok }, "jump_distance_m"),
            (InversionSpec { straight_length_m: Some(-1.0), ..ok }, "straight_length_m"),
            (
                InversionSpec { thresholds: InversionThresholds { warn_rad: deg(90.0), danger_rad: deg(70.0) }, ..ok },
                "danger_deg",
            ),
        ];
        for (s, field) in cases {
            let e = inversion(&s).unwrap_err();
            assert_eq!(e.field(), Some(field), "{field}: {e}");
        }
        // The message carries the value.
        let e = inversion(&InversionSpec { takeoff_radius_m: -8.0, ..ok }).unwrap_err();
        assert!(matches!(e, Error::OutOfRange { value, .. } if value == -8.0), "{e}");
    }

    /// Points every 0.1 m on the last `arc_x_m` (horizontal) of an arc of
    /// radius `r` ending at the lip at θ_T, with a deterministic ±`noise_m`
    /// jitter; returns the points and the lip x.
    fn circle_takeoff(r: f64, theta_t: f64, arc_x_m: f64, noise_m: f64) -> (Vec<(f64, f64)>, f64) {
        // Circle centre (0, r): y = r − sqrt(r² − x²); the lip where the slope is tan θ_T.
        let lip_x = r * theta_t.sin();
        let x0 = lip_x - arc_x_m;
        let n = (arc_x_m / 0.1).round() as usize;
        let mut seed: u64 = 12345;
        let pts = (0..=n)
            .map(|i| {
                let x = x0 + 0.1 * i as f64;
                seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                let u = (seed >> 11) as f64 / (1u64 << 53) as f64;
                (x, r - (r * r - x * x).sqrt() + noise_m * (2.0 * u - 1.0))
            })
            .collect();
        (pts, lip_x)
    }

    #[test]
    fn measured_circle_recovers_the_radius() {
        // R = 8.1 m ending at θ_T = 30°, surveyed every 0.1 m over 5 m with
        // ±5 mm noise; fit over the last 3 m (sagitta 0.14 m ≫ 5 mm).
        let (pts, lip) = circle_takeoff(8.1, deg(30.0), 5.0, 0.005);
        let p = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
        let f = takeoff_radius_from_profile(&p, lip, DEFAULT_FIT_LENGTH_M).unwrap();
        assert!((f.radius_m / 8.1 - 1.0).abs() < 0.02, "{f:?}");
        assert_eq!(f.stations, 31);
        assert!(f.fit_length_along_m > 3.0 && f.fit_length_along_m < 3.0 / deg(30.0).cos());
        assert_eq!(f.takeoff_radius_m(), f.radius_m);
        // And it feeds the inversion: φ ≈ 63° at x_L = 7.71 m, θ_T = 30°.
        let s = InversionSpec { takeoff_radius_m: f.takeoff_radius_m(), ..spec(7.2, 1.0, 30.0, 30.0, 7.71) };
        assert!((inversion(&s).unwrap().rotation_rad.to_degrees() - 63.0).abs() < 1.5);
        // Errors: outside the survey, too short a stretch.
        assert!(matches!(takeoff_radius_from_profile(&p, lip, 10.0), Err(Error::OutsideProfile { .. })));
        assert!(matches!(takeoff_radius_from_profile(&p, lip, 0.15), Err(Error::TooFewPoints { .. })));
        assert!(takeoff_radius_from_profile(&p, f64::NAN, 3.0).unwrap_err().field() == Some("lip_x_m"));
    }

    #[test]
    fn straight_survey_gives_infinite_radius_and_full_straight_length() {
        let pts: Vec<(f64, f64)> = (0..=50).map(|i| (0.1 * i as f64, 0.3 * 0.1 * i as f64)).collect();
        let p = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
        let f = takeoff_radius_from_profile(&p, 5.0, 3.0).unwrap();
        assert_eq!(f.radius_m, f64::INFINITY);
        assert_eq!(f.takeoff_radius_m(), f64::INFINITY);
        let i = inversion(&InversionSpec { takeoff_radius_m: f.takeoff_radius_m(), ..spec(7.2, 1.0, 16.7, 30.0, 8.0) })
            .unwrap();
        assert_eq!(i.rotation_rad, 0.0);
        let l = straight_length_before_lip_m(&p, 5.0, DEFAULT_STRAIGHT_CURVATURE_TOL_PER_M).unwrap();
        assert!((l - 5.0 * 1.09f64.sqrt()).abs() < 1e-6, "{l}");
    }

    /// Transition R = 8 m from −15° to 25°, then `straight_m` to the lip,
    /// surveyed every 0.1 m with ±`noise_m` noise and smoothed over ±`half_window_m`.
    fn surveyed(straight_m: f64, half_window_m: f64, noise_m: f64) -> MeasuredProfile {
        let p = PiecewiseBuilder::new(0.0, 0.0, deg(-15.0))
            .line(10.0)
            .arc_to_angle(8.0, deg(25.0))
            .line(straight_m)
            .build()
            .unwrap();
        let mut seed: u64 = 7;
        let n = (p.x_end_m() / 0.1).floor() as usize;
        let pts: Vec<(f64, f64)> = (0..=n)
            .map(|i| {
                let x = 0.1 * i as f64;
                seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                let u = (seed >> 11) as f64 / (1u64 << 53) as f64;
                (x, p.height_m(x) + noise_m * (2.0 * u - 1.0))
            })
            .collect();
        let opts = SmoothingOptions { bandwidth_m: Some(half_window_m), ..SmoothingOptions::default() };
        MeasuredProfile::fit(&pts, &opts).unwrap()
    }

    #[test]
    fn straight_length_of_analytic_and_surveyed_takeoffs() {
        // Transition R = 8 m to 25°, then 2.2 m straight to the lip.
        let p = PiecewiseBuilder::new(0.0, 0.0, deg(-15.0))
            .line(10.0)
            .arc_to_angle(8.0, deg(25.0))
            .line(2.2)
            .build()
            .unwrap();
        let lip = p.x_end_m();
        let l = straight_length_before_lip_m(&p, lip, DEFAULT_STRAIGHT_CURVATURE_TOL_PER_M).unwrap();
        assert!((l - 2.2).abs() < 1e-5, "{l}");
        // On the arc the lip itself is curved.
        let arc_x = p.x_end_m() - 2.2 * deg(25.0).cos() - 1.0;
        assert_eq!(straight_length_before_lip_m(&p, arc_x, 0.01).unwrap(), 0.0);
        // Surveys every 0.1 m, ending at the lip: smoothing spreads the arc's
        // curvature over about one half-window, so the straight reads short
        // by up to that much, never long.
        // (6 m reads 4.85 m with ±1 cm and the default ±2.5 m window; 2.2 m reads
        // 1.75 m with ±1 mm and a ±1 m window, but only about 0.5 m with ±2.5 m.)
        for (straight, half_window, noise) in [(6.0, 2.5, 0.01), (2.2, 1.0, 0.001)] {
            let m = surveyed(straight, half_window, noise);
            let l = straight_length_before_lip_m(&m, m.x_end_m(), DEFAULT_STRAIGHT_CURVATURE_TOL_PER_M).unwrap();
            assert!(l > straight - half_window && l < straight + 0.05, "{straight} m, ±{half_window} m window: {l}");
        }
        // Bad input.
        assert!(straight_length_before_lip_m(&p, f64::NAN, 0.01).unwrap_err().field() == Some("lip_x_m"));
        assert!(straight_length_before_lip_m(&p, lip, 0.0).unwrap_err().field() == Some("curvature_tol_per_m"));
        assert!(matches!(straight_length_before_lip_m(&p, lip + 5.0, 0.01), Err(Error::OutsideProfile { .. })));
    }

    #[test]
    fn takeoff_angle_from_a_whole_jump_survey_ignores_the_deck() {
        // The project's tabletop example: a 20° straight ramp surveyed every
        // 0.1 m to x = −0.2, then a deck 1.5 m below from x = 0.2. The ramp
        // alone gives the 20° it was built with (to 0.01°: exact points of a
        // line), straight all the way; the whole survey bent the surface at
        // the lip down to −20.8°.
        let t = 20f64.to_radians().tan();
        let mut pts: Vec<(f64, f64)> = (0..=28).map(|i| -3.0 + 0.1 * i as f64).map(|x| (x, x * t)).collect();
        pts.extend((2..=60).map(|i| (0.1 * i as f64, -1.5)));
        let s = takeoff_from_survey(
            &pts,
            0.0,
            DEFAULT_FIT_LENGTH_M,
            &SmoothingOptions::default(),
            DEFAULT_STRAIGHT_CURVATURE_TOL_PER_M,
        )
        .unwrap();
        assert!((s.takeoff_angle_rad.to_degrees() - 20.0).abs() < 0.01, "{}", s.takeoff_angle_rad.to_degrees());
        assert_eq!(s.radius.takeoff_radius_m(), f64::INFINITY);
        assert!((s.straight_length_m - 2.8 / 20f64.to_radians().cos()).abs() < 1e-3, "{}", s.straight_length_m);
        assert_eq!(s.points_beyond_lip, 59);
        let whole = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
        assert!(whole.angle_rad(0.0).to_degrees() < -10.0);
        // A curved ramp (R = 8 m) ending at the lip at 25°: its radius.
        let p = PiecewiseBuilder::new(0.0, 0.0, deg(-15.0)).line(6.0).arc_to_angle(8.0, deg(25.0)).build().unwrap();
        let lip = p.x_end_m();
        let mut pts: Vec<(f64, f64)> = (0..=(lip / 0.1) as usize)
            .map(|i| 0.1 * i as f64)
            .map(|x| (x - lip, p.height_m(x) - p.height_m(lip)))
            .collect();
        pts.extend((1..=40).map(|i| (0.25 * i as f64, -1.0 - 0.5 * 0.25 * i as f64)));
        let s = takeoff_from_survey(
            &pts,
            0.0,
            DEFAULT_FIT_LENGTH_M,
            &SmoothingOptions::default(),
            DEFAULT_STRAIGHT_CURVATURE_TOL_PER_M,
        )
        .unwrap();
        assert!((s.radius.radius_m - 8.0).abs() < 0.05, "{:?}", s.radius);
        assert!((s.takeoff_angle_rad.to_degrees() - 25.0).abs() < 1.0, "{}", s.takeoff_angle_rad.to_degrees());
    }
}
