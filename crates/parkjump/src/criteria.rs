//! The safety criteria a jump is checked against, each with its value, its
//! limit and whether it passes: what a report's checklist shows.
//!
//! The limits are the paper's (Sec. II–V) and the US Terrain Park Council's:
//! EFH ≤ 1.5 m along the landing (Sec. III.A), radial acceleration in the
//! transition ≤ 2 g (Sec. II.A), a straight takeoff of ≥ 0.3 s at the design
//! speed (Sec. IV), an approach no longer than the distance to 80 % of the
//! terminal speed (Eq. 6, Sec. II.B), and a landing at least 3× the takeoff
//! width at the design landing point, tapering outward by ≥ 10° (Sec. II.B).
//! [`classify_efh`] is the one place an EFH is called within or over the
//! criterion: text, tables and figures all use it. Which lines allow a value
//! a hair past its limit ([`EFH_ROUNDING_M`], `SIZED_TO_LIMIT_SLACK`), and
//! why, is written for users in docs/modelling.md ("Numerical slack on the
//! limits").

use crate::analysis::inversion::{inversion, InversionRisk, InversionSpec, InversionThresholds, USTPC_STRAIGHT_TIME_S};
use crate::analysis::landing::EfhProfile;
use crate::design::jump::{JumpDesign, JumpSpec, Parent};
/// The limits a checklist holds a jump to: the EFH criterion, the radial
/// limit in the transition and the shortest straight takeoff (defaults: the
/// USTPC's 1.5 m, 2 g and 0.3 s). The envelope's criteria are the same limits.
pub use crate::envelope::Criteria as Limits;
use crate::motion::slide::{slide, SlideOptions};
use crate::surfaces::Profile;
use crate::Result;
use serde::Serialize;

/// USTPC EFH criterion, m (Sec. III.A: snowboarders' knees buckle above it).
pub const USTPC_EFH_M: f64 = 1.5;
/// USTPC limit on the radial acceleration v²/R in a transition, g (Sec. II.A).
pub const USTPC_RADIAL_G: f64 = 2.0;
/// USTPC: approaches no longer than the distance to this fraction of the
/// terminal speed (Sec. II.B).
pub const USTPC_TERMINAL_FRACTION: f64 = 0.8;
pub use crate::design::snow::LANDING_WIDTH_FACTOR;
/// Outward taper of each edge of the landing beyond the design landing point, degrees (Sec. II.B).
pub const LANDING_TAPER_DEG: f64 = crate::design::snow::LANDING_TAPER_RAD.to_degrees();
/// Length over which the taper is measured beyond the design landing point, m:
/// long enough to average over the sampling, short enough to stay on the landing.
const TAPER_PROBE_M: f64 = 5.0;
/// Relative slack on a limit when comparing a value sized *to* that limit
/// (a takeoff of exactly 0.3 s, a radius sized to exactly 2 g): the sizing
/// iterations settle to 1e-4, so a 1e-3 excess is numerical, not a failure.
/// Documented, with every other slack on a limit, in docs/modelling.md
/// ("Numerical slack on the limits"); a test holds the two together.
const SIZED_TO_LIMIT_SLACK: f64 = 1e-3;

/// How an EFH compares with the criterion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EfhClass {
    /// EFH ≤ criterion: a soft landing.
    Within,
    /// EFH > criterion.
    Over,
}

/// How far above the criterion an EFH may lie and still be within it, m:
/// rounding, not a harder landing. A constant-EFH landing designed to the
/// criterion itself lands at it to about 1e-13 m (the design's 1 m EFH came
/// out 1.0000000000000722 m), and was counted over it: a design checked
/// against `--criterion-m` equal to its own `--efh-m` failed its soft
/// fraction on half its design-pop landings.
pub const EFH_ROUNDING_M: f64 = 1e-9;

/// Classifies `efh_m` against `criterion_m` (both m): within at or under
/// the criterion (to [`EFH_ROUNDING_M`]), over above it. 1.49 m against
/// 1.5 m is within.
pub fn classify_efh(efh_m: f64, criterion_m: f64) -> EfhClass {
    if efh_m <= criterion_m + EFH_ROUNDING_M {
        EfhClass::Within
    } else {
        EfhClass::Over
    }
}

/// Which side of the limit passes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Bound {
    /// value ≤ limit passes.
    AtMost,
    /// value ≥ limit passes.
    AtLeast,
}

/// One line of the checklist.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Criterion {
    /// What is checked, in words.
    pub name: String,
    /// The measured or designed value, in `unit`; `None` when the inputs
    /// do not contain it (e.g. a survey of the landing only has no transition).
    pub value: Option<f64>,
    /// The limit, in `unit`.
    pub limit: f64,
    /// Unit of `value` and `limit` (SI, `"m"`, `"s"`, `"g"`, `"deg"`, `""`).
    pub unit: &'static str,
    /// Which side of the limit passes.
    pub bound: Bound,
    /// Pass (`Some(true)`), fail (`Some(false)`), or not assessed (`None`).
    pub pass: Option<bool>,
    /// Where the value comes from (one short sentence).
    pub basis: String,
}

impl Criterion {
    fn new(name: &str, value: Option<f64>, limit: f64, unit: &'static str, bound: Bound, basis: String) -> Self {
        let pass = value.map(|v| match bound {
            Bound::AtMost => v <= limit,
            Bound::AtLeast => v >= limit,
        });
        Self { name: name.into(), value, limit, unit, bound, pass, basis }
    }
    /// As `new`, allowing [`SIZED_TO_LIMIT_SLACK`] for values sized to the limit.
    fn sized(name: &str, value: Option<f64>, limit: f64, unit: &'static str, bound: Bound, basis: String) -> Self {
        let mut c = Self::new(name, value, limit, unit, bound, basis);
        c.pass = value.map(|v| match bound {
            Bound::AtMost => v <= limit * (1.0 + SIZED_TO_LIMIT_SLACK),
            Bound::AtLeast => v >= limit * (1.0 - SIZED_TO_LIMIT_SLACK),
        });
        c
    }
}

/// Names of the checklist lines, the same for designs and surveys.
pub mod names {
    /// Largest EFH along the landing.
    pub const EFH: &str = "EFH along the landing";
    /// Share of landings within the criterion.
    pub const SOFT_FRACTION: &str = "landings within the EFH criterion (soft fraction)";
    /// Time on the straight takeoff.
    pub const STRAIGHT_TAKEOFF: &str = "straight takeoff at the design speed";
    /// Peak v²/R.
    pub const RADIAL: &str = "transition radial acceleration v²/R";
    /// Total backward angle (Sec. IV).
    pub const INVERSION: &str = "inversion: total backward angle at landing";
    /// Approach vs distance to 80 % of terminal.
    pub const APPROACH: &str = "approach length vs distance to 80 % of terminal speed";
    /// Width at the design landing point.
    pub const WIDTH: &str = "landing width at the design landing point, in takeoff widths";
    /// Taper of the landing edges.
    pub const TAPER: &str = "landing edge taper beyond the design landing point";
}

/// Distance along a straight approach of `pitch_rad` to 80 % of the terminal
/// speed of the rider `c`, m (`None` without drag or on a slope too gentle to slide).
pub fn distance_to_80pct_terminal_m(c: &crate::Conditions, pitch_rad: f64) -> Option<f64> {
    c.distance_to_terminal_fraction_m(pitch_rad, USTPC_TERMINAL_FRACTION)
}

/// Peak radial acceleration v²κ in units of g on `profile` between
/// `x_from_m` and `x_to_m`, for a rider starting from rest at the profile's
/// start under `c`.
///
/// # Errors
/// The slide's errors (the rider stops, bad conditions);
/// [`crate::Error::NotANumberInside`] from the peak search;
/// [`crate::Error::NoSolution`] when the slide does not cross the range (no
/// made-up 0 g).
pub fn peak_radial_g(
    profile: &impl crate::surfaces::Profile,
    c: &crate::Conditions,
    x_from_m: f64,
    x_to_m: f64,
) -> Result<f64> {
    let s = slide(profile, profile.x_start_m(), 0.0, c, &SlideOptions::default())?;
    let peak = s.peak_between(profile, x_from_m, x_to_m, "the peak radial acceleration", |p| p.radial_accel_g)?;
    peak.map(|p| p.radial_accel_g).ok_or_else(|| crate::Error::NoSolution {
        what: "peak radial acceleration",
        reason: format!(
            "the slide does not cross the transition from x = {} m to {} m",
            crate::ranges::readable(x_from_m),
            crate::ranges::readable(x_to_m)
        ),
    })
}

/// The EFH lines of the checklist from EFH values along a landing: the
/// largest against `criterion_m`, and the share within it.
pub fn efh_criteria(efh_values_m: &[f64], criterion_m: f64, basis: &str) -> [Criterion; 2] {
    let max = efh_values_m.iter().copied().reduce(f64::max);
    let within = efh_values_m.iter().filter(|&&e| classify_efh(e, criterion_m) == EfhClass::Within).count();
    let frac = (!efh_values_m.is_empty()).then(|| within as f64 / efh_values_m.len() as f64);
    // The largest EFH passes as every landing within it does (classify_efh).
    let mut largest = Criterion::new(names::EFH, max, criterion_m, "m", Bound::AtMost, format!("largest EFH, {basis}"));
    largest.pass = max.map(|e| classify_efh(e, criterion_m) == EfhClass::Within);
    [
        largest,
        Criterion::new(
            names::SOFT_FRACTION,
            frac,
            1.0,
            "",
            Bound::AtLeast,
            format!("{within} of {} landings, {basis}", efh_values_m.len()),
        ),
    ]
}

/// The checklist of a designed jump against the USTPC limits (EFH 1.5 m,
/// 2 g, 0.3 s): [`design_criteria_within`] with [`Limits::default`].
///
/// # Errors
/// Those of [`design_criteria_within`].
pub fn design_criteria(spec: &JumpSpec, d: &JumpDesign) -> Result<Vec<Criterion>> {
    design_criteria_within(spec, d, &Limits::default())
}

/// The checklist of a designed jump: its EFH lines against
/// `limits.efh_max_m`, the straight takeoff against
/// `limits.straight_takeoff_min_s` and the transition's v²/R against
/// `limits.transition_radial_max_g`; the inversion, approach and width lines
/// have their own (USTPC and paper) limits.
///
/// # Errors
/// A limit that is not finite and > 0; the slide of the design rider over
/// the takeoff fails (it should not: the design was made with it), or the
/// inversion inputs are out of range.
pub fn design_criteria_within(spec: &JumpSpec, d: &JumpDesign, limits: &Limits) -> Result<Vec<Criterion>> {
    limits.validate()?;
    let efh: Vec<f64> = d.efh_along_landing.iter().map(|s| s.efh_m).collect();
    let mut out = Vec::from(efh_criteria(
        &efh,
        limits.efh_max_m,
        "drag-free flights over the design speeds and the pop range onto the built landing",
    ));
    let c = spec.design_conditions();
    let v = d.design_speed_m_s;
    out.push(Criterion::sized(
        names::STRAIGHT_TAKEOFF,
        crate::design::jump::straight_takeoff_time_s(d.takeoff_length_m, v),
        limits.straight_takeoff_min_s,
        "s",
        Bound::AtLeast,
        format!("{:.2} m of straight takeoff at {v:.2} m/s", d.takeoff_length_m),
    ));
    let straight_start_x = d.lip_m.0 - d.takeoff_length_m * d.takeoff_angle_rad.cos();
    let radial = peak_radial_g(&d.surface, &c, d.transition_start_x_m, straight_start_x)?;
    out.push(Criterion::sized(
        names::RADIAL,
        Some(radial),
        limits.transition_radial_max_g,
        "g",
        Bound::AtMost,
        format!("fastest rider from rest at the start, transition radius {:.2} m", d.transition_radius_m),
    ));
    let landing_pitch = (-d.landing_from_lip.angle_rad(d.jump_length_m)).clamp(0.0, 80f64.to_radians());
    let inv = inversion(&InversionSpec {
        takeoff_speed_m_s: v,
        takeoff_radius_m: f64::INFINITY,
        takeoff_angle_rad: d.takeoff_angle_rad,
        landing_pitch_rad: landing_pitch,
        jump_distance_m: d.jump_length_m,
        straight_length_m: Some(d.takeoff_length_m),
        thresholds: InversionThresholds::default(),
    })?;
    out.push(inversion_criterion(
        inv.total_backward_angle_rad.to_degrees(),
        inv.risk,
        "straight takeoff: no inverting rotation",
    ));
    let (pitch, what) = match &spec.parent {
        Parent::Slope { pitch_rad } => (*pitch_rad, "the straight approach".to_string()),
        Parent::Terrain(_) => {
            // Mean pitch from the start to the transition: a straight line of the same drop.
            let (x, y) = (d.transition_start_x_m, d.surface.height_m(d.transition_start_x_m) - d.surface.height_m(0.0));
            ((-y).atan2(x), "a straight approach of the surveyed mean pitch".to_string())
        }
    };
    let d80 = distance_to_80pct_terminal_m(&c, pitch);
    out.push(approach_criterion(d.approach_length_m, d80, pitch, &what));
    out.extend(width_criteria(d));
    Ok(out)
}

fn inversion_criterion(total_deg: f64, risk: InversionRisk, basis: &str) -> Criterion {
    let t = InversionThresholds::default();
    let mut c = Criterion::new(
        names::INVERSION,
        Some(total_deg),
        t.warn_rad.to_degrees(),
        "deg",
        Bound::AtMost,
        format!(
            "{basis}; risk {risk:?} (warning from {}°, danger from {}°)",
            t.warn_rad.to_degrees(),
            t.danger_rad.to_degrees()
        )
        .to_lowercase(),
    );
    c.pass = Some(risk == InversionRisk::Ok);
    c
}

/// The approach line: passes when `length_m` is at most the distance to 80 %
/// of terminal speed; with no terminal speed (no drag) there is nothing to exceed.
fn approach_criterion(length_m: f64, d80_m: Option<f64>, pitch_rad: f64, what: &str) -> Criterion {
    match d80_m {
        Some(lim) => Criterion::new(
            names::APPROACH,
            Some(length_m),
            lim,
            "m",
            Bound::AtMost,
            format!("{what} at {:.1}°, fastest rider (Eq. 6)", pitch_rad.to_degrees()),
        ),
        None => {
            let mut c =
                Criterion::new(names::APPROACH, Some(length_m), f64::INFINITY, "m", Bound::AtMost, String::new());
            c.basis = "no terminal speed without drag on this slope".into();
            c
        }
    }
}

/// The approach line for a straight approach of `length_m` at `pitch_rad`
/// for rider `c` (for `approach` and `takeoff` checks).
pub fn straight_approach_criterion(c: &crate::Conditions, pitch_rad: f64, length_m: f64) -> Criterion {
    approach_criterion(length_m, distance_to_80pct_terminal_m(c, pitch_rad), pitch_rad, "a straight approach")
}

/// The transition line for a peak radial acceleration (for `takeoff`).
pub fn radial_criterion(peak_radial_g: f64, basis: &str) -> Criterion {
    Criterion::new(names::RADIAL, Some(peak_radial_g), USTPC_RADIAL_G, "g", Bound::AtMost, basis.into())
}

fn width_criteria(d: &JumpDesign) -> [Criterion; 2] {
    let xl = d.lip_m.0 + d.jump_length_m;
    let w0 = d.takeoff_width_m;
    let wl = d.width_m(xl);
    let taper = ((d.width_m(xl + TAPER_PROBE_M) - wl) / (2.0 * TAPER_PROBE_M)).atan().to_degrees();
    [
        Criterion::sized(
            names::WIDTH,
            (w0 > 0.0).then(|| wl / w0),
            LANDING_WIDTH_FACTOR,
            "",
            Bound::AtLeast,
            format!("{wl:.1} m wide for a {w0:.1} m takeoff"),
        ),
        Criterion::sized(
            names::TAPER,
            Some(taper),
            LANDING_TAPER_DEG,
            "deg",
            Bound::AtLeast,
            format!("each edge, over the {TAPER_PROBE_M} m after the design landing point"),
        ),
    ]
}

/// The checklist of a surveyed landing: EFH along it from `p`; the takeoff
/// lines from the surveyed ramp when the survey has one (`ramp`: fitted
/// inversion angle and risk, straight length in m, for the fastest rider
/// `ramp_speed_m_s`); every other line is present but not assessed.
pub fn survey_criteria(p: &EfhProfile, ramp: Option<SurveyedRamp>) -> Vec<Criterion> {
    let efh: Vec<f64> = p.stations.iter().filter_map(|s| s.efh_m).collect();
    let mut out = Vec::from(efh_criteria(
        &efh,
        p.criterion_m,
        &format!("stations every {:.2} m of the surveyed landing", spacing_m(p)),
    ));
    let not = |name: &str, limit: f64, unit: &'static str, bound: Bound, why: &str| {
        let mut c = Criterion::new(name, None, limit, unit, bound, why.into());
        c.pass = None;
        c
    };
    match ramp {
        Some(r) => {
            out.push(Criterion::new(
                names::STRAIGHT_TAKEOFF,
                (r.speed_m_s > 0.0).then(|| r.straight_length_m / r.speed_m_s),
                USTPC_STRAIGHT_TIME_S,
                "s",
                Bound::AtLeast,
                format!(
                    "{:.2} m straight before the lip at {:.2} m/s (fastest rider landing on the survey)",
                    r.straight_length_m, r.speed_m_s
                ),
            ));
            out.push(inversion_criterion(
                r.total_backward_angle_rad.to_degrees(),
                r.risk,
                "surveyed ramp, fitted radius",
            ));
        }
        None => {
            out.push(not(
                names::STRAIGHT_TAKEOFF,
                USTPC_STRAIGHT_TIME_S,
                "s",
                Bound::AtLeast,
                "not assessed: the survey has no takeoff ramp",
            ));
            out.push(not(
                names::INVERSION,
                InversionThresholds::default().warn_rad.to_degrees(),
                "deg",
                Bound::AtMost,
                "not assessed: the survey has no takeoff ramp",
            ));
        }
    }
    out.push(not(names::RADIAL, USTPC_RADIAL_G, "g", Bound::AtMost, "not assessed: the survey has no transition"));
    out.push(not(
        names::APPROACH,
        f64::INFINITY,
        "m",
        Bound::AtMost,
        "not assessed: the survey has no approach (use `parkjump approach`)",
    ));
    out.push(not(
        names::WIDTH,
        LANDING_WIDTH_FACTOR,
        "",
        Bound::AtLeast,
        "not assessed: a profile survey has no widths",
    ));
    out
}

fn spacing_m(p: &EfhProfile) -> f64 {
    match p.stations.as_slice() {
        [a, b, ..] => b.x_m - a.x_m,
        _ => 0.0,
    }
}

/// What a survey says about its takeoff ramp, for [`survey_criteria`].
#[derive(Debug, Clone, Copy)]
pub struct SurveyedRamp {
    /// Straight length before the lip, m.
    pub straight_length_m: f64,
    /// Takeoff speed of the fastest rider considered, m/s.
    pub speed_m_s: f64,
    /// Total backward angle (Eq. 19), rad.
    pub total_backward_angle_rad: f64,
    /// The risk band of that angle.
    pub risk: InversionRisk,
}

/// A design that meets the EFH criterion for the pop range, when the
/// paper's rule (the constant-EFH landing ends where the no-pop design path
/// lands) does not.
#[derive(Debug, Clone)]
pub struct SafeDesign {
    /// The design delivered.
    pub design: JumpDesign,
    /// The spec it was made from (with the design pop used).
    pub spec: JumpSpec,
    /// When the pop had to be designed for: the snow cross-section of the
    /// paper's rule, m² per m of width, for the snow cost.
    pub without_pop_snow_area_m2: Option<f64>,
}

/// [`design_for_pop_range_within`] the USTPC criterion, [`USTPC_EFH_M`].
///
/// # Errors
/// Those of [`crate::design::jump::design_jump`].
pub fn design_for_pop_range(spec: &JumpSpec) -> Result<SafeDesign> {
    design_for_pop_range_within(spec, USTPC_EFH_M)
}

/// Designs the jump of `spec`; if a rider at the design speed who pops the
/// top of the pop range then lands above `criterion_m` (m) and `spec` has no
/// design pop, designs again with the constant-EFH landing extended to that
/// popped path (`design_pop_m_s` = the top of `pop_range_m_s`) and reports
/// the snow the paper's rule would have used.
///
/// # Errors
/// Those of [`crate::design::jump::design_jump`]; a criterion that is not
/// finite and > 0.
pub fn design_for_pop_range_within(spec: &JumpSpec, criterion_m: f64) -> Result<SafeDesign> {
    crate::error::positive("efh criterion (m)", criterion_m)?;
    let d = crate::design::jump::design_jump(spec)?;
    let over = d.efh_along_landing.iter().any(|s| classify_efh(s.efh_m, criterion_m) == EfhClass::Over);
    let pop = spec.pop_range_m_s.1;
    if !over || spec.design_pop_m_s != 0.0 || pop <= 0.0 {
        return Ok(SafeDesign { design: d, spec: spec.clone(), without_pop_snow_area_m2: None });
    }
    let popped = JumpSpec { design_pop_m_s: pop, ..spec.clone() };
    match crate::design::jump::design_jump(&popped) {
        Ok(p) => Ok(SafeDesign { design: p, spec: popped, without_pop_snow_area_m2: Some(d.snow_area_m2) }),
        // The popped design does not fit (space box, ground): keep the paper's rule, whose
        // checklist then shows the failure.
        Err(_) => Ok(SafeDesign { design: d, spec: spec.clone(), without_pop_snow_area_m2: None }),
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_checklists_slack_is_the_one_documented() {
        let doc = crate::test_support::modelling_doc();
        for phrase in [
            format!("EFH ≤ criterion + {:e} m", EFH_ROUNDING_M),
            "`criteria::EFH_ROUNDING_M`".to_string(),
            format!("time ≥ limit × (1 − {:e})", SIZED_TO_LIMIT_SLACK),
            format!("peak ≤ limit × (1 + {:e})", SIZED_TO_LIMIT_SLACK),
            "`SIZED_TO_LIMIT_SLACK` in `criteria.rs`".to_string(),
        ] {
            assert!(doc.contains(&phrase), "docs/modelling.md does not say '{phrase}'");
        }
    }
    use super::*;
    use crate::design::jump::{design_jump, TransitionSpec};

    #[test]
    fn classification_is_at_or_under() {
        assert_eq!(classify_efh(1.49, 1.5), EfhClass::Within);
        assert_eq!(classify_efh(1.5, 1.5), EfhClass::Within);
        assert_eq!(classify_efh(1.5000001, 1.5), EfhClass::Over);
    }

    #[test]
    fn efh_lines_count_the_soft_share() {
        let [max, frac] = efh_criteria(&[0.5, 1.49, 1.6, 2.0], 1.5, "test");
        assert_eq!(max.value, Some(2.0));
        assert_eq!(max.pass, Some(false));
        assert_eq!(frac.value, Some(0.5));
        assert_eq!(frac.pass, Some(false));
        let [max, frac] = efh_criteria(&[], 1.5, "none");
        assert_eq!((max.pass, frac.pass), (None, None));
    }

    #[test]
    fn paper_example_fails_radial_and_pop_but_passes_takeoff_and_width() {
        // The Sec. V example (R = 15 m) without pop in the design: the paper's
        // numbers, which the default CLI design no longer uses.
        let spec = JumpSpec::default();
        let d = design_jump(&spec).unwrap();
        let cs = design_criteria(&spec, &d).unwrap();
        let get = |n: &str| cs.iter().find(|c| c.name == n).unwrap();
        // v²/R with R = 15 m and ≈ 17–19 m/s in the transition exceeds 2 g.
        let radial = get(names::RADIAL);
        assert!(radial.value.unwrap() > 2.0, "{radial:?}");
        assert_eq!(radial.pass, Some(false));
        // Radial + gravity's normal share is the printed total normal acceleration, less cos α ≤ 1.
        assert!(d.transition_peak_normal_g - radial.value.unwrap() <= 1.0 + 1e-6);
        assert_eq!(get(names::EFH).pass, Some(false), "pop +1.2 m/s lands at 1.95 m EFH");
        // Takeoff sized to 0.3 s, width to 3× and 10° by construction.
        assert_eq!(get(names::STRAIGHT_TAKEOFF).pass, Some(true));
        assert!((get(names::WIDTH).value.unwrap() - 3.0).abs() < 1e-9);
        assert!((get(names::TAPER).value.unwrap() - 10.0).abs() < 1e-9);
        // 100 m < ≈ 150 m to 80 % of terminal on 15° for the fastest rider (Fig. 2).
        let a = get(names::APPROACH);
        assert!(a.limit > 100.0 && a.pass == Some(true), "{a:?}");
        assert_eq!(get(names::INVERSION).pass, Some(true));
    }

    #[test]
    fn the_checklist_holds_the_design_to_the_limits_given() {
        let spec = JumpSpec { design_pop_m_s: 1.2, ..JumpSpec::default() };
        let d = design_jump(&spec).unwrap();
        let ustpc = design_criteria(&spec, &d).unwrap();
        let get = |cs: &[Criterion], n: &str| cs.iter().find(|c| c.name == n).unwrap().clone();
        let efh = get(&ustpc, names::EFH);
        let (radial, straight) = (get(&ustpc, names::RADIAL), get(&ustpc, names::STRAIGHT_TAKEOFF));
        assert_eq!((efh.limit, radial.limit, straight.limit), (1.5, 2.0, 0.3));
        // Limits below this design's values: each line is checked against its own limit and fails.
        let e = efh.value.unwrap();
        let strict = Limits {
            efh_max_m: e - 0.1,
            transition_radial_max_g: radial.value.unwrap() - 0.1,
            straight_takeoff_min_s: 0.4,
        };
        let cs = design_criteria_within(&spec, &d, &strict).unwrap();
        for (n, limit) in [
            (names::EFH, strict.efh_max_m),
            (names::RADIAL, strict.transition_radial_max_g),
            (names::STRAIGHT_TAKEOFF, 0.4),
        ] {
            let c = get(&cs, n);
            assert_eq!((c.limit, c.pass), (limit, Some(false)), "{c:?}");
        }
        assert_eq!(get(&cs, names::EFH).value, Some(e));
        // The inversion, approach and width lines keep their own limits.
        for n in [names::INVERSION, names::APPROACH, names::WIDTH, names::TAPER] {
            assert_eq!(get(&cs, n), get(&ustpc, n));
        }
        assert!(design_criteria_within(&spec, &d, &Limits { efh_max_m: f64::NAN, ..Limits::default() }).is_err());
        // Held to its own design EFH, a constant-EFH design's no-pop landings
        // are within it (they come out a few 1e-14 m above it), and a landing
        // 1 mm above it is not.
        let own = Limits { efh_max_m: spec.efh_m, ..Limits::default() };
        let no_pop: Vec<f64> = d.efh_along_landing.iter().filter(|s| s.pop_m_s == 0.0).map(|s| s.efh_m).collect();
        assert!(no_pop.iter().all(|&e| (e - spec.efh_m).abs() < 1e-9), "{no_pop:?}");
        let [largest, soft] = efh_criteria(&no_pop, spec.efh_m, "no pop");
        assert_eq!((largest.pass, soft.value), (Some(true), Some(1.0)));
        assert_eq!(classify_efh(spec.efh_m + 1e-3, spec.efh_m), EfhClass::Over);
        let cs = design_criteria_within(&spec, &d, &own).unwrap();
        assert!(cs.iter().any(|c| c.name == names::SOFT_FRACTION), "{cs:?}");
    }

    #[test]
    fn the_pop_range_rule_uses_the_criterion_given() {
        // The paper's rule lands popped riders below 2 m EFH (1.95 m): a 2 m criterion
        // needs no design pop, the USTPC 1.5 m does.
        let spec = JumpSpec::default();
        assert!(design_for_pop_range_within(&spec, 2.0).unwrap().without_pop_snow_area_m2.is_none());
        assert!(design_for_pop_range_within(&spec, 1.5).unwrap().without_pop_snow_area_m2.is_some());
    }

    #[test]
    fn default_pop_range_is_designed_for_at_a_snow_cost() {
        let safe = design_for_pop_range(&JumpSpec::default()).unwrap();
        assert_eq!(safe.spec.design_pop_m_s, 1.2);
        let max = safe.design.efh_along_landing.iter().map(|s| s.efh_m).fold(0.0, f64::max);
        assert!(max <= USTPC_EFH_M, "{max}");
        let before = safe.without_pop_snow_area_m2.unwrap();
        assert!(safe.design.snow_area_m2 > before, "{} vs {before}", safe.design.snow_area_m2);
        // Already designed for a pop: left alone.
        let s = JumpSpec { design_pop_m_s: 0.5, ..JumpSpec::default() };
        assert!(design_for_pop_range(&s).unwrap().without_pop_snow_area_m2.is_none());
    }

    #[test]
    fn radius_sized_to_the_radial_limit_meets_it() {
        let spec =
            JumpSpec { transition: TransitionSpec::CircularRadialLimit { max_radial_g: 2.0 }, ..JumpSpec::default() };
        let d = design_jump(&spec).unwrap();
        let cs = design_criteria(&spec, &d).unwrap();
        let radial = cs.iter().find(|c| c.name == names::RADIAL).unwrap();
        // Sized by the fixed point to within 2 % below and 1e-4 above the limit.
        let r = radial.value.unwrap();
        assert!((1.96..=2.0002).contains(&r), "{radial:?}");
        assert_eq!(radial.pass, Some(true));
        // The closed form at the bottom of the arc: R = v²/(2g) with v the peak speed,
        // which exceeds the 16.2 m/s lip speed, so R > 16.2²/(2·9.81) = 13.4 m.
        assert!(d.transition_radius_m > 13.4 && d.transition_radius_m < 25.0, "{}", d.transition_radius_m);
    }
}
