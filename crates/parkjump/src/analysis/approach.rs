//! Approach length → takeoff speed → landing: the coupling of Sec. III.B
//! (Figs. 5, 6) for a tabletop behind the standard approach geometry.
//!
//! A rider starts from rest at the top of a straight approach of length L_A
//! (measured along the slope), rides the circular transition and the straight
//! takeoff of [`StandardTakeoff`] (`conventions.md`, "Standard approach
//! geometry"), leaves the lip without pop and flies onto a [`Tabletop`] whose
//! origin is the lip. [`approach_point`] does this once; [`approach_study`]
//! sweeps L_A for a range of friction coefficients and answers the designer's
//! questions (how long must the approach be to clear the knuckle, where does
//! the transition exceed the radial-acceleration limit, which approach lengths
//! keep the EFH below the criterion for every snow condition), each answer
//! refined by Brent's method on the approach length rather than read off the
//! grid.
//!
//! Units: SI inside (m, m/s, s), accelerations in g, angles in radians;
//! pitches positive (θ_A descending, θ_T rising, θ_L descending).

use serde::Serialize;

use crate::conditions::Conditions;
use crate::error::{positive, within, Error, Result};
use crate::motion::flight::{fly, FlightOptions, Launch};
use crate::motion::slide::{slide, SlideEnd, SlideOptions};
use crate::numerics::root::brent;
use crate::surfaces::{Piecewise, StandardTakeoff, Tabletop};

/// Most friction coefficients in one study (bounds the work of a study).
pub const MAX_FRICTIONS: usize = 101;
/// Most approach lengths in one study's grid (bounds the work of a study).
pub const MAX_APPROACH_LENGTHS: usize = 2001;
/// Longest approach accepted, m: a rider is within 1 % of terminal speed after
/// a few hundred metres on any pitch where the model applies, so longer
/// approaches add nothing but integration time.
pub const MAX_APPROACH_LENGTH_M: f64 = 2000.0;

/// Numerical settings for [`approach_point`] and [`approach_study`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ApproachOptions {
    /// Settings of the slide down the approach.
    pub slide: SlideOptions,
    /// Settings of the flight onto the landing.
    pub flight: FlightOptions,
    /// Width to which approach lengths found by root solves are refined, m.
    /// Default 0.01 m: far below what a park crew can mark on the hill, and
    /// about 1e-3 m/s of takeoff speed.
    pub length_tol_m: f64,
}

impl Default for ApproachOptions {
    fn default() -> Self {
        Self { slide: SlideOptions::default(), flight: FlightOptions::default(), length_tol_m: 0.01 }
    }
}

impl ApproachOptions {
    /// Checks the options.
    ///
    /// # Errors
    /// `length_tol_m` not finite or not > 0.
    pub fn validate(&self) -> Result<()> {
        positive("length_tol_m", self.length_tol_m)?;
        Ok(())
    }
}

/// One approach length under one set of conditions: the takeoff, the peak
/// accelerations in the transition and the landing on the tabletop.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ApproachPoint {
    /// L_A, along the slope, m.
    pub approach_length_m: f64,
    /// Kinetic friction coefficient μ used (dimensionless).
    pub friction: f64,
    /// Vertical height of the start above the lip, m (positive when the start
    /// is higher).
    pub start_height_above_lip_m: f64,
    /// No-pop takeoff speed at the lip, m/s.
    pub takeoff_speed_m_s: f64,
    /// Peak radial (centripetal) acceleration v²/R in the transition, g: the
    /// quantity of Fig. 6a and the USTPC 2 g limit.
    pub peak_radial_accel_g: f64,
    /// Peak total normal acceleration (g cos α + v²/R)/g in the transition, g:
    /// what the rider's legs carry; larger than `peak_radial_accel_g`.
    pub peak_normal_accel_g: f64,
    /// Horizontal landing distance x_J from the lip, m (Fig. 5b).
    pub landing_x_m: f64,
    /// Equivalent fall height of the landing, m (Eq. 7, Fig. 6b).
    pub landing_efh_m: f64,
    /// Time in the air, s.
    pub flight_time_s: f64,
    /// True when the rider lands on the deck, short of the knuckle (x_J < D).
    pub lands_on_deck: bool,
}

/// The slide part of an [`ApproachPoint`].
#[derive(Debug, Clone, Copy, PartialEq)]
struct Takeoff {
    speed_m_s: f64,
    peak_radial_accel_g: f64,
    peak_normal_accel_g: f64,
    start_height_above_lip_m: f64,
}

fn takeoff(geometry: &StandardTakeoff, conditions: &Conditions, opts: &ApproachOptions) -> Result<Takeoff> {
    let profile = geometry.profile()?;
    let s = slide(&profile, 0.0, 0.0, conditions, &opts.slide)?;
    if s.end != SlideEnd::ReachedEnd {
        // Cannot happen on the concave standard shape; kept as an error, not a panic.
        return Err(Error::NoSolution {
            what: "approach slide",
            reason: format!("the rider left the snow at x = {:.2} m, before the lip", s.last.x_m),
        });
    }
    let (x0, x1) = geometry.transition_x_range_m();
    let no_transition =
        || Error::NoSolution { what: "transition peak", reason: format!("empty transition {x0} m to {x1} m") };
    let radial = s
        .peak_between(&profile, x0, x1, "the peak radial acceleration", |p| p.radial_accel_g)?
        .ok_or_else(no_transition)?;
    let normal = s
        .peak_between(&profile, x0, x1, "the peak normal acceleration", |p| p.normal_accel_g)?
        .ok_or_else(no_transition)?;
    Ok(Takeoff {
        speed_m_s: s.end_speed_m_s(),
        peak_radial_accel_g: radial.radial_accel_g,
        peak_normal_accel_g: normal.normal_accel_g,
        start_height_above_lip_m: -geometry.lip_m().1,
    })
}

fn land(
    t: &Takeoff,
    geometry: &StandardTakeoff,
    tabletop: &Tabletop,
    landing: &Piecewise,
    conditions: &Conditions,
    opts: &ApproachOptions,
) -> Result<ApproachPoint> {
    let f = fly(&Launch::from_lip(t.speed_m_s, geometry.takeoff_angle_rad), conditions, landing, &opts.flight)?;
    Ok(ApproachPoint {
        approach_length_m: geometry.approach_length_m,
        friction: conditions.friction,
        start_height_above_lip_m: t.start_height_above_lip_m,
        takeoff_speed_m_s: t.speed_m_s,
        peak_radial_accel_g: t.peak_radial_accel_g,
        peak_normal_accel_g: t.peak_normal_accel_g,
        landing_x_m: f.landing.x_m,
        landing_efh_m: f.landing.efh_m(),
        flight_time_s: f.flight_time_s(),
        lands_on_deck: f.landing.x_m < tabletop.deck_m,
    })
}

/// Slides from rest down `geometry` (its `approach_length_m` is used) and
/// flies from the lip onto `tabletop` (origin at the lip) under `conditions`.
///
/// # Errors
/// Invalid geometry, tabletop, conditions or options;
/// [`Error::RiderStops`] / [`Error::CannotStart`] when the approach is too
/// short or too shallow for the friction; [`Error::FlewPastEnd`] when the
/// rider clears the whole tabletop (make `landing_length_x_m` longer).
///
/// # Example
/// ```
/// use parkjump::analysis::approach::{approach_point, ApproachOptions};
/// use parkjump::surfaces::{StandardTakeoff, Tabletop};
/// use parkjump::Conditions;
/// let geometry = StandardTakeoff {
///     approach_pitch_rad: 15f64.to_radians(),
///     approach_length_m: 100.0,
///     radius_m: 15.0,
///     takeoff_angle_rad: 20f64.to_radians(),
///     takeoff_length_m: 4.0,
/// };
/// let tabletop =
///     Tabletop { lip_height_m: 1.5, deck_m: 9.1, landing_pitch_rad: 30f64.to_radians(), landing_length_x_m: 60.0 };
/// let p = approach_point(&geometry, &tabletop, &Conditions::default(), &ApproachOptions::default()).unwrap();
/// assert!(!p.lands_on_deck && p.takeoff_speed_m_s > 14.0 && p.takeoff_speed_m_s < 16.0);
/// ```
pub fn approach_point(
    geometry: &StandardTakeoff,
    tabletop: &Tabletop,
    conditions: &Conditions,
    opts: &ApproachOptions,
) -> Result<ApproachPoint> {
    opts.validate()?;
    conditions.validate()?;
    geometry.validate()?;
    within("approach_length_m", geometry.approach_length_m, 0.0, MAX_APPROACH_LENGTH_M, " m")?;
    let landing = tabletop.profile()?;
    let t = takeoff(geometry, conditions, opts)?;
    land(&t, geometry, tabletop, &landing, conditions, opts)
}

/// What one approach length gives in a study: a jump, or why there is none.
/// A rider who stops on a short approach at high friction is a data point,
/// not a failure of the study.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "outcome", rename_all = "snake_case")]
pub enum GridPoint {
    /// The rider takes off and lands on the tabletop.
    Jump(ApproachPoint),
    /// The rider does not reach the lip (stops, or cannot start from rest).
    NoTakeoff {
        /// L_A, m.
        approach_length_m: f64,
        /// Why, with the numbers (where the rider stopped, the speed missing).
        note: String,
    },
    /// The rider flies past the end of the tabletop's landing.
    PastLandingEnd {
        /// L_A, m.
        approach_length_m: f64,
        /// Takeoff speed, m/s.
        takeoff_speed_m_s: f64,
        /// Peak v²/R in the transition, g.
        peak_radial_accel_g: f64,
        /// Peak total normal acceleration in the transition, g.
        peak_normal_accel_g: f64,
        /// The flight's message.
        note: String,
    },
}

impl GridPoint {
    /// L_A of this point, m.
    pub fn approach_length_m(&self) -> f64 {
        match self {
            Self::Jump(p) => p.approach_length_m,
            Self::NoTakeoff { approach_length_m, .. } | Self::PastLandingEnd { approach_length_m, .. } => {
                *approach_length_m
            }
        }
    }
    /// The jump, if there is one.
    pub fn point(&self) -> Option<&ApproachPoint> {
        match self {
            Self::Jump(p) => Some(p),
            _ => None,
        }
    }
}

/// Where along the swept approach lengths a quantity first reaches its limit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum LengthCrossing {
    /// Reached at this approach length, m (refined by a root solve).
    At {
        /// L_A, m.
        approach_length_m: f64,
    },
    /// Already reached at the shortest swept length.
    AtShortest,
    /// Not reached up to the longest swept length.
    BeyondLongest,
}

impl LengthCrossing {
    /// The approach length, m, when the crossing lies inside the sweep.
    pub fn length_m(&self) -> Option<f64> {
        match self {
            Self::At { approach_length_m } => Some(*approach_length_m),
            _ => None,
        }
    }
}

/// An interval of approach lengths, m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LengthRange {
    /// Shortest L_A in the range, m.
    pub from_m: f64,
    /// Longest L_A in the range, m.
    pub to_m: f64,
    /// True when the range starts at the shortest swept length (it may
    /// continue below the sweep).
    pub reaches_shortest: bool,
    /// True when the range ends at the longest swept length (it may continue
    /// beyond the sweep).
    pub reaches_longest: bool,
}

impl LengthRange {
    /// Width, m.
    pub fn width_m(&self) -> f64 {
        self.to_m - self.from_m
    }
    /// Middle, m.
    pub fn middle_m(&self) -> f64 {
        0.5 * (self.from_m + self.to_m)
    }
}

/// A study of approach lengths: the paper's Sec. III.B setting.
#[derive(Debug, Clone, PartialEq)]
pub struct ApproachStudySpec {
    /// Approach, transition and takeoff; `approach_length_m` is ignored (swept).
    pub geometry: StandardTakeoff,
    /// The landing, origin at the lip. Make `landing_length_x_m` long enough
    /// for the fastest rider; landings past its end are reported as
    /// [`GridPoint::PastLandingEnd`].
    pub tabletop: Tabletop,
    /// (lowest, highest) kinetic friction coefficient μ. Default (0.04, 0.12),
    /// the practical range of Sec. II.B.
    pub friction_range: (f64, f64),
    /// How many friction values, evenly spaced over `friction_range`
    /// (1 = the lowest only). Default 3.
    pub friction_count: usize,
    /// Approach lengths L_A to sweep, m along the slope, strictly increasing.
    /// Default 10, 15, …, 200. Between two grid lengths the answers are refined
    /// by root solves, but a feature narrower than the spacing can be missed.
    pub approach_lengths_m: Vec<f64>,
    /// Rider and air; `friction` is overridden by each value of the sweep.
    pub conditions: Conditions,
    /// Largest acceptable EFH, m. Default 1.5 (USTPC).
    pub criterion_m: f64,
    /// Largest acceptable peak v²/R in the transition, g. Default 2.0 (USTPC).
    pub radial_limit_g: f64,
}

impl Default for ApproachStudySpec {
    /// The paper's Sec. III.B jump: θ_A = 15°, R = 15 m, θ_T = 20°, L_TO = 4 m;
    /// H = 1.5 m, D = 9.1 m, θ_L = 30° with 80 m of landing; default
    /// [`Conditions`] (m = 75 kg, C_dA = 0.557 m², ρ = 0.90 kg/m³).
    fn default() -> Self {
        Self {
            geometry: StandardTakeoff {
                approach_pitch_rad: 15f64.to_radians(),
                approach_length_m: 0.0,
                radius_m: 15.0,
                takeoff_angle_rad: 20f64.to_radians(),
                takeoff_length_m: 4.0,
            },
            tabletop: Tabletop {
                lip_height_m: 1.5,
                deck_m: 9.1,
                landing_pitch_rad: 30f64.to_radians(),
                landing_length_x_m: 80.0,
            },
            friction_range: (0.04, 0.12),
            friction_count: 3,
            approach_lengths_m: (2..=40).map(|i| 5.0 * i as f64).collect(),
            conditions: Conditions::default(),
            criterion_m: 1.5,
            radial_limit_g: 2.0,
        }
    }
}

impl ApproachStudySpec {
    /// Checks the spec.
    ///
    /// # Errors
    /// Invalid geometry, tabletop or conditions; friction bounds outside 0…1
    /// or reversed; `friction_count` 0 or above [`MAX_FRICTIONS`]; no approach
    /// lengths, more than [`MAX_APPROACH_LENGTHS`], one outside
    /// 0…[`MAX_APPROACH_LENGTH_M`] or not strictly increasing; criterion or
    /// radial limit not > 0.
    pub fn validate(&self) -> Result<()> {
        let (lo, hi) = self.friction_range;
        within("friction_range.0", lo, 0.0, 1.0, "")?;
        within("friction_range.1", hi, lo, 1.0, " (not below the lowest friction)")?;
        if self.friction_count == 0 || self.friction_count > MAX_FRICTIONS {
            return Err(Error::OutOfRange {
                field: "friction_count",
                value: self.friction_count as f64,
                limit: format!("must be between 1 and {MAX_FRICTIONS}"),
            });
        }
        let n = self.approach_lengths_m.len();
        if n == 0 || n > MAX_APPROACH_LENGTHS {
            return Err(Error::OutOfRange {
                field: "approach_lengths_m (count)",
                value: n as f64,
                limit: format!("must hold between 1 and {MAX_APPROACH_LENGTHS} lengths"),
            });
        }
        for (i, &l) in self.approach_lengths_m.iter().enumerate() {
            within("approach_lengths_m", l, 0.0, MAX_APPROACH_LENGTH_M, " m")?;
            if i > 0 && l <= self.approach_lengths_m[i - 1] {
                return Err(Error::OutOfRange {
                    field: "approach_lengths_m",
                    value: l,
                    limit: format!("must increase: it follows {} m", self.approach_lengths_m[i - 1]),
                });
            }
        }
        StandardTakeoff { approach_length_m: self.approach_lengths_m[0], ..self.geometry }.validate()?;
        self.tabletop.validate()?;
        self.conditions.validate()?;
        positive("criterion_m", self.criterion_m)?;
        positive("radial_limit_g", self.radial_limit_g)?;
        Ok(())
    }

    /// The friction coefficients swept, evenly spaced, lowest first.
    pub fn frictions(&self) -> Vec<f64> {
        let (lo, hi) = self.friction_range;
        let n = self.friction_count.min(MAX_FRICTIONS);
        if n <= 1 {
            return vec![lo];
        }
        // The sweeps' grid: its interior values the short decimals asked for.
        crate::sweep::Axis { lo, hi, count: n }.values().collect()
    }
}

/// The sweep and the answers for one friction coefficient.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrictionCurve {
    /// μ.
    pub friction: f64,
    /// One entry per swept approach length, in order (Figs. 5, 6).
    pub grid: Vec<GridPoint>,
    /// Shortest approach whose landing reaches the knuckle (x_J = D).
    pub approach_to_clear_knuckle: LengthCrossing,
    /// Approach at which the peak v²/R in the transition reaches
    /// `radial_limit_g` (Fig. 6a).
    pub approach_at_radial_limit: LengthCrossing,
    /// Approach lengths whose landing EFH is ≤ the criterion (Fig. 6b). On a
    /// tabletop with H ≥ the criterion the deck is never acceptable, so the
    /// first range starts where the knuckle is cleared and ends where the
    /// landing gets too deep.
    pub acceptable_m: Vec<LengthRange>,
    /// The middle of the widest acceptable range, evaluated; `None` when no
    /// swept length is acceptable (or, exceptionally, when that middle gives
    /// no jump).
    pub proposed_start: Option<ApproachPoint>,
}

/// A start that suits every friction of the study.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CommonStart {
    /// L_A, m: the middle of the widest common acceptable range.
    pub approach_length_m: f64,
    /// Height of that start above the lip, m.
    pub start_height_above_lip_m: f64,
    /// The jump at that start for each friction, lowest first.
    pub points: Vec<ApproachPoint>,
}

/// Result of [`approach_study`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ApproachStudy {
    /// The EFH criterion used, m.
    pub criterion_m: f64,
    /// The radial-acceleration limit used, g.
    pub radial_limit_g: f64,
    /// One curve per friction, lowest first.
    pub curves: Vec<FrictionCurve>,
    /// Approach lengths acceptable for every friction (the intersection).
    pub common_acceptable_m: Vec<LengthRange>,
    /// True when no approach length is acceptable for every friction: the
    /// paper's dilemma (Sec. III.B); then use one start per snow condition
    /// (each curve's `proposed_start`).
    pub dilemma: bool,
    /// A single start for all frictions, when there is one.
    pub common_start: Option<CommonStart>,
    /// The answer in words, for a park manager.
    pub message: String,
}

struct Ctx<'a> {
    geometry: StandardTakeoff,
    tabletop: &'a Tabletop,
    landing: Piecewise,
    conditions: Conditions,
    opts: &'a ApproachOptions,
}

impl Ctx<'_> {
    fn evaluate(&self, length_m: f64) -> Result<GridPoint> {
        let geometry = StandardTakeoff { approach_length_m: length_m, ..self.geometry };
        let t = match takeoff(&geometry, &self.conditions, self.opts) {
            Ok(t) => t,
            Err(e @ (Error::RiderStops { .. } | Error::CannotStart { .. })) => {
                return Ok(GridPoint::NoTakeoff { approach_length_m: length_m, note: e.to_string() })
            }
            Err(e) => return Err(e),
        };
        match land(&t, &geometry, self.tabletop, &self.landing, &self.conditions, self.opts) {
            Ok(p) => Ok(GridPoint::Jump(p)),
            Err(e @ Error::FlewPastEnd { .. }) => Ok(GridPoint::PastLandingEnd {
                approach_length_m: length_m,
                takeoff_speed_m_s: t.speed_m_s,
                peak_radial_accel_g: t.peak_radial_accel_g,
                peak_normal_accel_g: t.peak_normal_accel_g,
                note: e.to_string(),
            }),
            Err(e) => Err(e),
        }
    }

    fn point(&self, length_m: f64) -> Result<ApproachPoint> {
        match self.evaluate(length_m)? {
            GridPoint::Jump(p) => Ok(p),
            GridPoint::NoTakeoff { note, .. } | GridPoint::PastLandingEnd { note, .. } => {
                Err(Error::NoSolution { what: "approach point", reason: note })
            }
        }
    }

    /// Root of `measure` on [a, b] (values fa < 0 ≤ fb or the reverse).
    fn refine(&self, a: f64, b: f64, fa: f64, fb: f64, measure: &impl Fn(&GridPoint) -> f64) -> Result<f64> {
        let mut failure: Option<Error> = None;
        let root = brent(
            |l| match self.evaluate(l) {
                Ok(p) => measure(&p),
                Err(e) => {
                    failure.get_or_insert(e);
                    f64::NAN
                }
            },
            a,
            b,
            fa,
            fb,
            self.opts.length_tol_m,
        );
        match failure {
            Some(e) => Err(e),
            None => root,
        }
    }

    /// First length where `measure` (increasing with L_A) turns ≥ 0.
    fn first_crossing(
        &self,
        lengths: &[f64],
        grid: &[GridPoint],
        measure: impl Fn(&GridPoint) -> f64,
    ) -> Result<LengthCrossing> {
        let vals: Vec<f64> = grid.iter().map(&measure).collect();
        if vals.first().is_some_and(|&v| v >= 0.0) {
            return Ok(LengthCrossing::AtShortest);
        }
        for i in 0..vals.len().saturating_sub(1) {
            if vals[i] < 0.0 && vals[i + 1] >= 0.0 {
                let l = self.refine(lengths[i], lengths[i + 1], vals[i], vals[i + 1], &measure)?;
                return Ok(LengthCrossing::At { approach_length_m: l });
            }
        }
        Ok(LengthCrossing::BeyondLongest)
    }

    /// Maximal runs where `measure` ≤ 0, with refined ends.
    fn ranges(
        &self,
        lengths: &[f64],
        grid: &[GridPoint],
        measure: impl Fn(&GridPoint) -> f64,
    ) -> Result<Vec<LengthRange>> {
        let vals: Vec<f64> = grid.iter().map(&measure).collect();
        let n = vals.len();
        let mut out = Vec::new();
        let mut i = 0;
        while i < n {
            if vals[i] > 0.0 {
                i += 1;
                continue;
            }
            let start = i;
            while i + 1 < n && vals[i + 1] <= 0.0 {
                i += 1;
            }
            let end = i;
            let from_m = if start == 0 {
                lengths[0]
            } else {
                self.refine(lengths[start - 1], lengths[start], vals[start - 1], vals[start], &measure)?
            };
            let to_m = if end + 1 == n {
                lengths[n - 1]
            } else {
                self.refine(lengths[end], lengths[end + 1], vals[end], vals[end + 1], &measure)?
            };
            out.push(LengthRange { from_m, to_m, reaches_shortest: start == 0, reaches_longest: end + 1 == n });
            i = end + 1;
        }
        Ok(out)
    }
}

/// Intersection of two sorted lists of disjoint ranges.
fn intersect(a: &[LengthRange], b: &[LengthRange]) -> Vec<LengthRange> {
    let mut out = Vec::new();
    for x in a {
        for y in b {
            let (from_m, to_m) = (x.from_m.max(y.from_m), x.to_m.min(y.to_m));
            if to_m > from_m {
                out.push(LengthRange {
                    from_m,
                    to_m,
                    reaches_shortest: x.reaches_shortest && y.reaches_shortest,
                    reaches_longest: x.reaches_longest && y.reaches_longest,
                });
            }
        }
    }
    out.sort_by(|p, q| p.from_m.total_cmp(&q.from_m));
    out
}

fn widest(ranges: &[LengthRange]) -> Option<&LengthRange> {
    ranges.iter().max_by(|p, q| p.width_m().total_cmp(&q.width_m()))
}

/// Sweeps the approach length for each friction of `spec` and answers the
/// designer's questions (see [`ApproachStudy`]). Work: one slide and one
/// flight per grid point, plus about ten per root solve (a few per friction).
///
/// # Errors
/// Invalid spec or options; a slide or flight that fails for a reason other
/// than the rider stopping or overshooting the landing (e.g. a step limit).
pub fn approach_study(spec: &ApproachStudySpec, opts: &ApproachOptions) -> Result<ApproachStudy> {
    spec.validate()?;
    opts.validate()?;
    let lengths = &spec.approach_lengths_m;
    let landing = spec.tabletop.profile()?;
    let deck = spec.tabletop.deck_m;
    let landing_end = deck + spec.tabletop.landing_length_x_m;
    let (criterion, limit) = (spec.criterion_m, spec.radial_limit_g);
    let knuckle = |p: &GridPoint| match p {
        GridPoint::Jump(a) => a.landing_x_m - deck,
        GridPoint::NoTakeoff { .. } => -(deck + 1.0),
        GridPoint::PastLandingEnd { .. } => landing_end - deck + 1.0,
    };
    let radial = |p: &GridPoint| match p {
        GridPoint::Jump(a) => a.peak_radial_accel_g - limit,
        GridPoint::PastLandingEnd { peak_radial_accel_g, .. } => peak_radial_accel_g - limit,
        GridPoint::NoTakeoff { .. } => -limit,
    };
    // No jump, or a landing past the end, is never acceptable.
    let efh = |p: &GridPoint| match p {
        GridPoint::Jump(a) => a.landing_efh_m - criterion,
        _ => 1.0,
    };

    let mut curves = Vec::with_capacity(spec.friction_count);
    let mut contexts = Vec::with_capacity(spec.friction_count);
    for mu in spec.frictions() {
        let ctx = Ctx {
            geometry: spec.geometry,
            tabletop: &spec.tabletop,
            landing: landing.clone(),
            conditions: Conditions { friction: mu, ..spec.conditions },
            opts,
        };
        let grid = lengths.iter().map(|&l| ctx.evaluate(l)).collect::<Result<Vec<_>>>()?;
        let approach_to_clear_knuckle = ctx.first_crossing(lengths, &grid, knuckle)?;
        let approach_at_radial_limit = ctx.first_crossing(lengths, &grid, radial)?;
        let acceptable_m = ctx.ranges(lengths, &grid, efh)?;
        let proposed_start = match widest(&acceptable_m) {
            Some(r) => ctx.evaluate(r.middle_m())?.point().copied(),
            None => None,
        };
        curves.push(FrictionCurve {
            friction: mu,
            grid,
            approach_to_clear_knuckle,
            approach_at_radial_limit,
            acceptable_m,
            proposed_start,
        });
        contexts.push(ctx);
    }

    let mut common = curves.first().map(|c| c.acceptable_m.clone()).unwrap_or_default();
    for c in curves.iter().skip(1) {
        common = intersect(&common, &c.acceptable_m);
    }
    let dilemma = common.is_empty();
    let common_start = match widest(&common) {
        Some(r) => {
            let l = r.middle_m();
            let points = contexts.iter().map(|c| c.point(l)).collect::<Result<Vec<_>>>()?;
            let start_height_above_lip_m = -StandardTakeoff { approach_length_m: l, ..spec.geometry }.lip_m().1;
            Some(CommonStart { approach_length_m: l, start_height_above_lip_m, points })
        }
        None => None,
    };
    let message = summarise(spec, &curves, &common, common_start.as_ref());
    Ok(ApproachStudy {
        criterion_m: criterion,
        radial_limit_g: limit,
        curves,
        common_acceptable_m: common,
        dilemma,
        common_start,
        message,
    })
}

fn summarise(
    spec: &ApproachStudySpec,
    curves: &[FrictionCurve],
    common: &[LengthRange],
    common_start: Option<&CommonStart>,
) -> String {
    let (lo, hi) = spec.friction_range;
    let crit = spec.criterion_m;
    let lengths = &spec.approach_lengths_m;
    let (l0, l1) = (lengths[0], lengths[lengths.len() - 1]);
    let radial_note = |p: &ApproachPoint| {
        if p.peak_radial_accel_g > spec.radial_limit_g {
            format!(
                " — but the transition then reaches {:.2} g, above the {} g limit",
                p.peak_radial_accel_g, spec.radial_limit_g
            )
        } else {
            String::new()
        }
    };
    match common_start {
        Some(s) => {
            let ranges: Vec<String> = common.iter().map(|r| format!("{:.1}–{:.1} m", r.from_m, r.to_m)).collect();
            let worst = s.points.iter().max_by(|a, b| a.peak_radial_accel_g.total_cmp(&b.peak_radial_accel_g));
            format!(
                "Approach lengths of {} keep the EFH at or below {crit} m for every friction from μ = {lo} to {hi}; \
                 a start {:.1} m along the approach ({:.1} m above the lip) is in the middle{}.",
                ranges.join(", "),
                s.approach_length_m,
                s.start_height_above_lip_m,
                worst.map(radial_note).unwrap_or_default()
            )
        }
        None => {
            let per: Vec<String> = curves
                .iter()
                .map(|c| match &c.proposed_start {
                    Some(p) => format!(
                        "μ = {:.3}: {:.1} m along the approach ({:.1} m above the lip, takeoff {:.1} m/s, landing at {:.1} m, EFH {:.2} m){}",
                        c.friction,
                        p.approach_length_m,
                        p.start_height_above_lip_m,
                        p.takeoff_speed_m_s,
                        p.landing_x_m,
                        p.landing_efh_m,
                        radial_note(p)
                    ),
                    None => format!(
                        "μ = {:.3}: no approach length between {l0} m and {l1} m keeps the EFH at or below {crit} m",
                        c.friction
                    ),
                })
                .collect();
            format!(
                "No single approach length keeps the EFH at or below {crit} m for every friction from μ = {lo} to {hi}; \
                 open one start per snow condition: {}.",
                per.join("; ")
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::slide::SlideOptions;
    use crate::surfaces::{PiecewiseBuilder, Profile};

    fn deg(d: f64) -> f64 {
        d.to_radians()
    }

    fn paper_geometry(length: f64, radius: f64) -> StandardTakeoff {
        StandardTakeoff {
            approach_pitch_rad: deg(15.0),
            approach_length_m: length,
            radius_m: radius,
            takeoff_angle_rad: deg(20.0),
            takeoff_length_m: 4.0,
        }
    }

    fn paper_tabletop() -> Tabletop {
        ApproachStudySpec::default().tabletop
    }

    fn point(length: f64, mu: f64) -> ApproachPoint {
        let c = Conditions { friction: mu, ..Conditions::default() };
        approach_point(&paper_geometry(length, 15.0), &paper_tabletop(), &c, &ApproachOptions::default()).unwrap()
    }

    #[test]
    fn fig2_terminal_speed_approach_on_a_straight_slope() {
        // Fig. 2 / Sec. II.B: 15°, μ = 0.04, m = 75 kg, C_dA = 0.557 m².
        // The text says "≈150 m to reach ≈20.3 m/s (80 % of terminal)" but
        // quotes v_T = 24.5 m/s at ρ = 0.928 (80 % of which is 19.6 m/s).
        // The model: ρ = 0.928 gives v_T = 25.0 m/s, 80 % = 20.0 m/s at 148.2 m;
        // ρ = 0.90 (Sec. III.B) gives v_T = 25.39 m/s, 80 % = 20.31 m/s at
        // 152.8 m. So Fig. 2 was drawn with ρ = 0.90: that reproduces both
        // of its numbers.
        let p = deg(15.0);
        let c90 = Conditions::default();
        let c928 = Conditions { air_density_kg_m3: 0.928, ..c90 };
        let (vt90, s90) = (c90.terminal_speed_m_s(p).unwrap(), c90.distance_to_terminal_fraction_m(p, 0.8).unwrap());
        let (vt928, s928) =
            (c928.terminal_speed_m_s(p).unwrap(), c928.distance_to_terminal_fraction_m(p, 0.8).unwrap());
        let (v80, s80) = (
            crate::paper::paper_number(&crate::paper::Quantity::TerminalSpeedFraction {
                pitch_rad: p,
                friction: 0.04,
                fraction: 0.8,
            }),
            crate::paper::paper_number(&crate::paper::Quantity::DistanceToTerminalFraction {
                pitch_rad: p,
                friction: 0.04,
                fraction: 0.8,
            }),
        );
        assert!((0.8 * vt90 - v80).abs() < 0.05 && (s90 - s80).abs() < 5.0, "{vt90} {s90}");
        assert!((0.8 * vt928 - 20.0).abs() < 0.05 && (s928 - 148.2).abs() < 0.1, "{vt928} {s928}");
        // The slide on the straight slope equals the closed form, both
        // frictions of Fig. 2.
        for mu in [0.04, 0.12] {
            let c = Conditions { friction: mu, ..c90 };
            let line = PiecewiseBuilder::new(0.0, 0.0, -p).line(s90).build().unwrap();
            let s = slide(&line, 0.0, 0.0, &c, &SlideOptions::default()).unwrap();
            let exact = c.straight_slope_speed_sq(p, 0.0, s90).sqrt();
            assert!((s.end_speed_m_s() / exact - 1.0).abs() < 1e-6, "μ {mu}: {} vs {exact}", s.end_speed_m_s());
            if mu == 0.04 {
                assert!((s.end_speed_m_s() - 0.8 * vt90).abs() < 1e-4);
            }
        }
    }

    #[test]
    fn sec_v_hundred_metres_at_low_friction_gives_fifteen_metres_per_second() {
        // Sec. V.A: "an approach length of 100 m for the low friction case …
        // v ≃ 15.0 m/s". The paper cites Fig. 2 (a straight slope), but on a
        // straight 100 m the model gives 17.75 m/s; 15.0 m/s is the takeoff
        // speed of the standard geometry (transition and 4 m ramp climbing
        // 1.76 m, with friction on v²/R): the model gives 15.17 m/s.
        let straight = Conditions::default().straight_slope_speed_sq(deg(15.0), 0.0, 100.0).sqrt();
        assert!((straight - 17.75).abs() < 0.01, "{straight}");
        let p = point(100.0, 0.04);
        assert!((p.takeoff_speed_m_s - 15.0).abs() < 0.3, "{}", p.takeoff_speed_m_s);
    }

    #[test]
    fn fig5_landing_distances_at_a_hundred_metres() {
        // III.B: a 100 m approach lands "about 32 m" at low friction: the
        // model gives 31.7 m.
        let low = point(100.0, 0.04);
        let quoted = crate::paper::paper_number(&crate::paper::Quantity::LandingDistanceAfterApproach {
            friction: crate::paper::FrictionEnd::Low,
            approach_length_m: 100.0,
        });
        assert!((low.landing_x_m - quoted).abs() < 1.0, "{low:?}");
        // "About 18 m" at high friction disagrees with the model (9.7 m, just
        // past the knuckle) and with the paper's own Fig. 6b, where the
        // high-friction rider needs about 95 m just to reach the knuckle at
        // 9.1 m: 5 m more approach cannot add 9 m of flight. The 18 m matches
        // the paper's other reading (75 m to clear the knuckle, Fig. 5b), i.e.
        // a high-friction curve faster than μ = 0.12 gives here; the model
        // reaches 18 m at μ = 0.12 only near 143 m, and at 100 m with μ ≈ 0.09.
        // We assert the model.
        let high = point(100.0, 0.12);
        assert!((high.landing_x_m - 9.7).abs() < 0.3, "{high:?}");
        assert!(!high.lands_on_deck && !low.lands_on_deck);
        let mid = point(100.0, 0.09);
        assert!((mid.landing_x_m - 18.0).abs() < 1.5, "{mid:?}");
        // Normal acceleration exceeds the radial part by about g cos α.
        assert!(low.peak_normal_accel_g > low.peak_radial_accel_g + 0.9);
        assert!(low.flight_time_s > 1.0 && low.landing_efh_m > high.landing_efh_m);
    }

    #[test]
    fn fig6a_radial_limit_lengths() {
        // Fig. 6a (μ = 0.04): 2 g at about 90 m for R = 15 m, about 150 m for
        // R = 20 m. Root-solved on a coarse two-point bracket.
        let opts = ApproachOptions { length_tol_m: 0.1, ..ApproachOptions::default() };
        for (radius, lo, hi) in [(15.0, 60.0, 120.0), (20.0, 110.0, 180.0)] {
            let paper = crate::paper::paper_number(&crate::paper::Quantity::ApproachAtRadialLimit { radius_m: radius });
            let spec = ApproachStudySpec {
                geometry: paper_geometry(0.0, radius),
                friction_count: 1,
                approach_lengths_m: vec![lo, hi],
                ..ApproachStudySpec::default()
            };
            let s = approach_study(&spec, &opts).unwrap();
            let l = s.curves[0].approach_at_radial_limit.length_m().unwrap();
            // R = 15: model 90.8 m, paper "about 90". R = 20: model 139.8 m,
            // paper "about 150" — 10 m (7 %) more than the model. The R = 20
            // curve is flat there (≈ 0.009 g per metre), so the paper's 150 m
            // is 2.09 g in the model: a 0.1 g reading error on Fig. 6a, or a
            // slightly different ρ or μ. We assert the model.
            let model = if radius == 15.0 { 90.8 } else { 139.8 };
            assert!((l - model).abs() < 0.5, "R = {radius}: {l} m");
            assert!((l - paper).abs() < if radius == 15.0 { 3.0 } else { 11.0 }, "R = {radius}: {l} m");
            let at = point_with_radius(l, radius);
            assert!((at.peak_radial_accel_g - 2.0).abs() < 2e-3, "{at:?}");
        }
        let at150 = point_with_radius(150.0, 20.0);
        assert!((at150.peak_radial_accel_g - 2.09).abs() < 0.02, "{at150:?}");
    }

    fn point_with_radius(length: f64, radius: f64) -> ApproachPoint {
        approach_point(&paper_geometry(length, radius), &paper_tabletop(), &Conditions::default(), &Default::default())
            .unwrap()
    }

    #[test]
    fn figs5_6b_knuckle_lengths_and_the_dilemma() {
        // Coarse grid (debug-mode tests), answers refined by Brent.
        let spec = ApproachStudySpec {
            friction_count: 2,
            approach_lengths_m: (1..=8).map(|i| 20.0 * i as f64).collect(),
            ..ApproachStudySpec::default()
        };
        let opts = ApproachOptions { length_tol_m: 0.05, ..ApproachOptions::default() };
        let s = approach_study(&spec, &opts).unwrap();
        let (low, high) = (&s.curves[0], &s.curves[1]);
        let k_low = low.approach_to_clear_knuckle.length_m().unwrap();
        let k_high = high.approach_to_clear_knuckle.length_m().unwrap();
        // The paper gives two readings: 40 m / 75 m (III.B text, Fig. 5b) and
        // 45 m / 95 m (Fig. 6b text). The model gives 43.3 m / 98.4 m: it
        // agrees with Fig. 6b (±4 m, reading a length off a 0–200 m axis);
        // the 75 m of the Fig. 5b text is 23 m short of the model (see
        // `fig5_landing_distances_at_a_hundred_metres`).
        use crate::paper::{paper_number_in, FrictionEnd, Quantity};
        let fig6b = |end| paper_number_in(Some("Fig. 6(b)"), &Quantity::ApproachToClearKnuckle(end));
        assert!((k_low - fig6b(FrictionEnd::Low)).abs() < 4.0, "{k_low}");
        assert!((k_high - fig6b(FrictionEnd::High)).abs() < 4.0, "{k_high}");
        // At the refined length the rider lands at the knuckle.
        let at = point(k_low, 0.04);
        assert!((at.landing_x_m - 9.1).abs() < 0.05, "{at:?}");
        // Each friction has an acceptable range starting at the knuckle …
        for (c, k) in [(low, k_low), (high, k_high)] {
            let r = c.acceptable_m.first().unwrap();
            assert!((r.from_m - k).abs() < 0.1, "{r:?} vs {k}");
            let p = c.proposed_start.unwrap();
            assert!(p.landing_efh_m <= 1.5 && !p.lands_on_deck);
            assert!((p.approach_length_m - r.middle_m()).abs() < 1e-9);
        }
        // … but they do not overlap: the dilemma.
        assert!(s.dilemma && s.common_acceptable_m.is_empty() && s.common_start.is_none());
        assert!(low.acceptable_m[0].to_m < k_high, "{:?}", low.acceptable_m);
        assert!(s.message.contains("No single approach length"), "{}", s.message);
        // Short approaches at high friction are data points, not failures.
        assert!(matches!(high.grid[0], GridPoint::NoTakeoff { .. } | GridPoint::Jump(_)));
    }

    #[test]
    fn too_short_approach_is_a_note_and_common_range_when_it_exists() {
        // A tiny approach at very high friction: the rider stops on the ramp.
        let spec = ApproachStudySpec {
            friction_range: (0.2, 0.2),
            friction_count: 1,
            approach_lengths_m: vec![1.0, 3.0],
            ..ApproachStudySpec::default()
        };
        let s = approach_study(&spec, &ApproachOptions::default()).unwrap();
        let GridPoint::NoTakeoff { note, .. } = &s.curves[0].grid[0] else { panic!("{:?}", s.curves[0].grid[0]) };
        assert!(note.contains("stops"), "{note}");
        assert!(s.dilemma && s.curves[0].proposed_start.is_none());
        assert!(s.message.contains("no approach length"), "{}", s.message);
        // A small deck that even slow riders clear: one friction → common = own range.
        let spec = ApproachStudySpec {
            tabletop: Tabletop { lip_height_m: 0.5, deck_m: 2.0, ..paper_tabletop() },
            friction_count: 1,
            approach_lengths_m: vec![20.0, 40.0],
            ..ApproachStudySpec::default()
        };
        let s = approach_study(&spec, &ApproachOptions::default()).unwrap();
        assert!(!s.dilemma, "{}", s.message);
        let cs = s.common_start.as_ref().unwrap();
        assert_eq!(cs.points.len(), 1);
        assert!(cs.start_height_above_lip_m > 0.0 && s.message.contains("keep the EFH"), "{}", s.message);
        // The results serialize (serde derive; JSON lives in parkjump-io).
        fn assert_serialize<T: Serialize>(_: &T) {}
        assert_serialize(&s);
    }

    #[test]
    fn bad_specs_name_the_field() {
        let base = ApproachStudySpec::default();
        let cases: Vec<(ApproachStudySpec, &str)> = vec![
            (ApproachStudySpec { friction_range: (0.12, 0.04), ..base.clone() }, "friction_range.1"),
            (ApproachStudySpec { friction_range: (f64::NAN, 0.04), ..base.clone() }, "friction_range.0"),
            (ApproachStudySpec { friction_count: 0, ..base.clone() }, "friction_count"),
            (ApproachStudySpec { approach_lengths_m: vec![], ..base.clone() }, "approach_lengths_m"),
            (ApproachStudySpec { approach_lengths_m: vec![20.0, 10.0], ..base.clone() }, "approach_lengths_m"),
            (ApproachStudySpec { approach_lengths_m: vec![-1.0], ..base.clone() }, "approach_lengths_m"),
            (ApproachStudySpec { criterion_m: 0.0, ..base.clone() }, "criterion_m"),
            (ApproachStudySpec { radial_limit_g: f64::NAN, ..base.clone() }, "radial_limit_g"),
            (
                ApproachStudySpec { conditions: Conditions { mass_kg: -1.0, ..Conditions::default() }, ..base.clone() },
                "mass_kg",
            ),
        ];
        for (spec, field) in cases {
            // The list's length is reported as "approach_lengths_m (count)".
            let e = approach_study(&spec, &ApproachOptions::default()).unwrap_err();
            assert!(e.field().is_some_and(|f| f.starts_with(field)), "{field}: {e}");
        }
        let bad = ApproachOptions { length_tol_m: 0.0, ..ApproachOptions::default() };
        assert!(approach_study(&base, &bad).unwrap_err().field() == Some("length_tol_m"));
        let g = paper_geometry(f64::NAN, 15.0);
        assert!(approach_point(&g, &paper_tabletop(), &Conditions::default(), &Default::default()).is_err());
    }

    #[test]
    fn intersection_of_ranges() {
        let r = |a, b| LengthRange { from_m: a, to_m: b, reaches_shortest: false, reaches_longest: false };
        let x = intersect(&[r(10.0, 20.0), r(30.0, 50.0)], &[r(15.0, 35.0), r(45.0, 60.0)]);
        assert_eq!(x, vec![r(15.0, 20.0), r(30.0, 35.0), r(45.0, 50.0)]);
        assert!(intersect(&[r(10.0, 20.0)], &[r(20.0, 30.0)]).is_empty());
        let _ = paper_geometry(10.0, 15.0).profile().unwrap().x_end_m();
    }

    /// Prints the paper-vs-model numbers on the paper's 5 m grid (release:
    /// `cargo test --release -p parkjump paper_numbers -- --ignored --nocapture`).
    #[test]
    #[ignore]
    fn paper_numbers() {
        let s = approach_study(&ApproachStudySpec::default(), &ApproachOptions::default()).unwrap();
        for c in &s.curves {
            println!(
                "μ = {:.2}: knuckle {:?}, radial limit {:?}, acceptable {:?}",
                c.friction, c.approach_to_clear_knuckle, c.approach_at_radial_limit, c.acceptable_m
            );
            for g in c.grid.iter().step_by(2) {
                if let Some(p) = g.point() {
                    println!(
                        "  L = {:5.1} v0 = {:5.2} x_J = {:5.2} EFH = {:4.2} radial = {:4.2} g normal = {:4.2} g",
                        p.approach_length_m,
                        p.takeoff_speed_m_s,
                        p.landing_x_m,
                        p.landing_efh_m,
                        p.peak_radial_accel_g,
                        p.peak_normal_accel_g
                    );
                } else {
                    println!("  {g:?}");
                }
            }
        }
        println!("{}", s.message);
    }
}
