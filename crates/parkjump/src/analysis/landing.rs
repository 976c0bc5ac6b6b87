//! Equivalent fall height along any landing surface (Sec. III.A).
//!
//! For each *station* x on a landing surface y_L(x) this finds the takeoff
//! speed v0 whose flight (with the rider's pop, Eq. 12) first meets the snow
//! at x, then reports the impact speed, the angle between the path and the
//! snow, the EFH (Eq. 7) and the Eq. 8 bound expressed as a height.
//!
//! * Drag-free (`conditions.cda_m2 == 0`): v0 is the closed-form speed whose
//!   parabola (Eqs. 10–12) passes through (x, y_L(x)); without pop this is
//!   Eq. 13 inverted and the EFH equals Eq. 14. The parabola is then flown on
//!   the real surface to check that it does not touch the snow earlier.
//! * With drag, lift or wind: v0 is found by shooting on `x_land(v0) − x`.
//!   Landing distance grows with v0 on a normal jump, so a secant step
//!   converges fast. Each station starts from its neighbours: the drag-free
//!   speed at x times the ratio v0/v_free extrapolated (quadratically, on the
//!   same smooth piece of the surface) from the previous stations, with the
//!   matching slope dv0/dx. The first flight then usually lands within a few
//!   micrometres, and a linearised Newton step moves it onto the station
//!   ([`LandingOptions::correction_window_m`]): most stations cost one
//!   flight (the 45 m benchmark: 235 flights for 225 stations). The
//!   shooting is the library's one safeguarded secant
//!   ([`crate::numerics::shoot`]): steps that leave the bracket bisect it,
//!   and it ends at the speed limits, on a jump in x_land(v0) (a shadowed
//!   station) or at the flight budget.
//!
//! A station that cannot be landed on is kept, with a [`StationIssue`] that
//! says why, never dropped.
//!
//! Conventions (`conventions.md`): origin at the takeoff lip, x downhill, y
//! up, SI units, angles in radians (serialized under the contract keys
//! `landing_angle_deg` and `takeoff_deg`, in degrees).

use std::fmt;

use serde::{Serialize, Serializer};

use crate::conditions::Conditions;
use crate::error::{finite, positive, within, Error, Result};
use crate::impact;
use crate::motion::flight::{fly, Flight, FlightOptions, Launch};
use crate::numerics::shoot::{shoot, Missed, ShootOptions, Start, Trial};
use crate::ranges::{MAX_ABS_POP_M_S, MAX_ABS_TAKEOFF_DEG};
use crate::surfaces::measured::Shape;
use crate::surfaces::{convex_kinks, ConvexCorner, MeasuredProfile, PiecewiseBuilder, Profile, SurfacePoint};

/// Most stations one profile may ask for; more is a spacing mistake.
pub const MAX_STATIONS: usize = 100_000;

/// The surface is extended this far (along its end tangent, as [`Profile`]
/// does outside its extent) for the station flights, m, so that a trial
/// speed that overshoots the last station still lands and gives the shooting
/// a number instead of a "flew past the end" error.
pub const END_MARGIN_M: f64 = 1.0;

/// A miss larger than this, m, left when the speed bracket has collapsed to
/// `speed_tol_m_s`, is a jump in x_land(v0) (paths that land upstream on one
/// side, downstream on the other): the station is shadowed. Integrator noise
/// is four orders of magnitude smaller.
pub const SHADOW_JUMP_M: f64 = 1e-3;

/// Horizontal distance over which a landing surface that starts slightly
/// above the lip is lowered onto it, m ([`LandingOptions::lip_tolerance_m`]):
/// 0.5 m tilts the first half metre by at most 0.03/0.5 = 3.4° at the
/// tolerance, where no rider lands (a takeoff at 3 m/s already flies ≈1 m).
pub const LIP_TAPER_M: f64 = 0.5;

/// Gaps in a survey longer than this, m, that lie in the analysed landing
/// are warned about ([`MeasuredProfile::gaps`]): 2 m is about one rider's
/// length and more than ten times the spacing of a dense survey.
pub const DEFAULT_GAP_WARNING_M: f64 = 2.0;

/// Lowest trial takeoff speed in the shooting, m/s (a rider who barely rolls
/// off the lip).
const MIN_SPEED_M_S: f64 = 1e-3;

/// Factor by which a trial speed grows or shrinks per bracketing step; 1.15
/// reaches 40 m/s from 1 m/s in 27 steps.
const BRACKET_GROWTH: f64 = 1.15;

/// Relative step for the backward difference of the drag-free speed, dvf/dx.
const DERIVATIVE_STEP_M: f64 = 1e-6;

/// An unbracketed secant step changes the trial speed by at most this factor
/// (the drag-free first guess is within a few per cent, so a larger step is
/// a bad slope, not a far answer).
const MAX_STEP_FACTOR: f64 = 2.0;

/// Depth of the floor used to measure the path height at a station without
/// the surface in the way, m below the station.
const FLOOR_DEPTH_M: f64 = 1000.0;

/// Spacing in x of the looks at a solved station's path just after takeoff
/// ([`StationSolver::submerged`]), m: the drag-free scan's 0.25 m.
const SUBMERGED_LOOK_M: f64 = 0.25;

/// How far from the snow a look must find the path to tell above from below
/// ([`StationSolver::submerged`]), m: a path within it (rolling off the lip
/// onto snow that falls away as fast) is looked at again further on. Far
/// above the flights' own error (rtol 1e-9), far below a survey's.
const SUBMERGED_TOL_M: f64 = 1e-6;

/// Widest [`LandingOptions::correction_window_m`], m: the linearised step's
/// error is second order in the miss (below 1e-9 m at the default 1e-5 m),
/// so at 1 mm it reaches about 1e-5 m, the most a station's EFH should carry.
const MAX_CORRECTION_WINDOW_M: f64 = 1e-3;

/// Most flights per station [`LandingOptions::validate`] accepts (a guard
/// against typos: a station takes a handful).
const MAX_SHOOTING_ITERATIONS: f64 = 10_000.0;

/// Largest [`LandingOptions::lip_tolerance_m`], m: a survey error of more
/// than a metre at the lip is no survey of this lip.
const MAX_LIP_TOLERANCE_M: f64 = 1.0;

/// Relative slack for rounding in station placement and kink tests: a
/// station or kink within 1e-9 of a length (relative, at least of 1 m) is on
/// it. Far above f64 rounding of sums of a few thousand spacings (≈1e-13),
/// far below any spacing a survey or a design uses.
const ROUNDING_REL: f64 = 1e-9;

/// The first guess of ∂(landing x)/∂v₀ (≈ 2 x/v₀) uses a landing distance of
/// at least this fraction of the station's x, so that a first shot landing
/// near the lip does not give a zero slope (a secant that goes nowhere).
const ROUGH_SLOPE_FLOOR_REL: f64 = 1e-3;

/// The inverted Eq. 13 with pop is a quadratic in v₀; its leading
/// coefficient below this fraction of |x| + |y| counts as zero (the linear
/// case), where dividing by it would amplify rounding.
const QUADRATIC_DEGENERATE_REL: f64 = 1e-12;

/// Settings for an EFH profile. Every tolerance of the analysis lives here.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LandingOptions {
    /// Horizontal distance between stations, m. Default 0.2.
    pub spacing_m: f64,
    /// EFH limit for a soft landing, m. Default 1.5 (the USTPC criterion, Sec. III.A).
    pub criterion_m: f64,
    /// Fastest takeoff considered, m/s; stations that need more are
    /// [`StationIssue::NeedsTooMuchSpeed`]. Default 40 (well above any
    /// terrain-park takeoff; at most 100, the flight model's limit).
    pub max_takeoff_speed_m_s: f64,
    /// The shooting stops when its speed bracket is narrower than this, m/s.
    /// Default 1e-9.
    pub speed_tol_m_s: f64,
    /// A flight counts as landing at a station when it lands within this
    /// horizontal distance of it, m. Default 1e-7 (integrator noise on the
    /// landing point is about 1e-8 m with the default flight options).
    pub landing_tol_m: f64,
    /// A trial flight that lands within this distance of the station, m,
    /// but outside `landing_tol_m`, is moved onto the station by one
    /// linearised Newton step instead of another flight: the takeoff speed by
    /// the extrapolated dv0/dx, the other values by their slope between the
    /// previous station and this flight. The step's error is second order in
    /// the miss: with the default 1e-5 m and 0.2 m spacing, below 1e-9 m in
    /// where the reported takeoff speed lands and below 1e-7 m in EFH. It
    /// saves about one flight per station; 0 disables it (every reported
    /// station is then a flight landing within `landing_tol_m`). Default 1e-5.
    pub correction_window_m: f64,
    /// Most flights flown per station (every step of the shooting). Default 60.
    pub max_iterations: usize,
    /// How far the landing surface at the lip (x = 0) may lie above the lip,
    /// m, before the analysis refuses it ([`Error::LipInsideLandingSurface`]: the rider
    /// would start inside the snow). Within it the surface is lowered by
    /// that excess, tapering to nothing over [`LIP_TAPER_M`]: a survey that
    /// starts at the lip honours the lip point only to its survey error, and
    /// a rounded lip may read a few millimetres high. Default 0.03 (three
    /// 1 cm survey errors). Stations the rider's path cannot reach are not
    /// errors: they carry [`StationIssue::Unreachable`].
    pub lip_tolerance_m: f64,
    /// Options for each flight.
    pub flight: FlightOptions,
}

impl Default for LandingOptions {
    fn default() -> Self {
        Self {
            spacing_m: 0.2,
            criterion_m: 1.5,
            max_takeoff_speed_m_s: 40.0,
            speed_tol_m_s: 1e-9,
            landing_tol_m: 1e-7,
            correction_window_m: 1e-5,
            max_iterations: 60,
            lip_tolerance_m: 0.03,
            flight: FlightOptions::default(),
        }
    }
}

impl LandingOptions {
    /// Checks every field.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] or [`Error::NotFinite`] naming the field: spacing
    /// ≤ 0, criterion ≤ 0, maximum speed outside 0…100 m/s, tolerances ≤ 0,
    /// correction window outside 0…1e-3 m,
    /// fewer than 2 or more than 10 000 iterations, flight time limit ≤ 0.
    pub fn validate(&self) -> Result<()> {
        positive("spacing_m", self.spacing_m)?;
        positive("criterion_m", self.criterion_m)?;
        crate::ranges::MAX_TAKEOFF_SPEED_M_S.check("max_takeoff_speed_m_s", self.max_takeoff_speed_m_s)?;
        positive("speed_tol_m_s", self.speed_tol_m_s)?;
        positive("landing_tol_m", self.landing_tol_m)?;
        within("correction_window_m", self.correction_window_m, 0.0, MAX_CORRECTION_WINDOW_M, " m")?;
        within("max_iterations", self.max_iterations as f64, 2.0, MAX_SHOOTING_ITERATIONS, "")?;
        within("lip_tolerance_m", self.lip_tolerance_m, 0.0, MAX_LIP_TOLERANCE_M, " m")?;
        positive("max_flight_time_s", self.flight.max_flight_time_s)?;
        Ok(())
    }
}

/// Why a station has no landing.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum StationIssue {
    /// No takeoff speed sends a path through the point: it lies on or above
    /// the line of the takeoff ramp through the lip (or at or behind the lip).
    Unreachable,
    /// Reaching the point needs a takeoff faster than the limit.
    NeedsTooMuchSpeed {
        /// The limit, m/s ([`LandingOptions::max_takeoff_speed_m_s`]).
        limit_m_s: f64,
    },
    /// Paths that would reach the point meet the snow upstream of it first
    /// (a bump or a rise in between).
    ShadowedByUpstreamSurface,
    /// The shooting stopped without a flight landing within
    /// [`LandingOptions::landing_tol_m`] of the station.
    NotConverged {
        /// Flights flown.
        flights: usize,
        /// Closest landing, m from the station (signed, positive beyond it);
        /// `None` when no flight landed at all.
        miss_m: Option<f64>,
    },
    /// A flight failed for a reason other than where it landed (e.g. the
    /// integrator's step limit).
    FlightFailed {
        /// The flight's error message.
        message: String,
    },
}

impl StationIssue {
    /// Short machine-readable name, snake_case; this is what the JSON holds.
    pub fn code(&self) -> &'static str {
        match self {
            Self::Unreachable => "unreachable",
            Self::NeedsTooMuchSpeed { .. } => "needs_too_much_speed",
            Self::ShadowedByUpstreamSurface => "shadowed_by_upstream_surface",
            Self::NotConverged { .. } => "not_converged",
            Self::FlightFailed { .. } => "flight_failed",
        }
    }

    /// A sentence for a park manager (same as `Display`).
    pub fn message(&self) -> String {
        self.to_string()
    }
}

impl fmt::Display for StationIssue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Unreachable => write!(
                f,
                "no takeoff can reach this point: it is on or above the line of the takeoff ramp (or behind the lip)"
            ),
            Self::NeedsTooMuchSpeed { limit_m_s } => {
                write!(f, "landing here needs a takeoff faster than {limit_m_s:.1} m/s")
            }
            Self::ShadowedByUpstreamSurface => {
                write!(f, "every path that would reach this point hits the snow earlier, upstream of it")
            }
            Self::NotConverged { flights, miss_m: Some(miss_m) } => write!(
                f,
                "the takeoff-speed search stopped after {flights} flights; the closest landed {miss_m:.2e} m from here"
            ),
            Self::NotConverged { flights, miss_m: None } => {
                write!(f, "the takeoff-speed search stopped after {flights} flights, none of which landed")
            }
            Self::FlightFailed { message } => write!(f, "the flight could not be computed: {message}"),
        }
    }
}

impl Serialize for StationIssue {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(self.code())
    }
}

/// The landing at one station x of the surface. Every `Option` is `None`
/// (JSON `null`) exactly when `reason` is `Some`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Station {
    /// Station x, m from the lip (downhill).
    pub x_m: f64,
    /// Surface height there, m (negative below the lip).
    pub y_m: f64,
    /// No-pop takeoff speed v0 that lands here, m/s (pop is added on top, Eq. 12).
    pub takeoff_speed_m_s: Option<f64>,
    /// Impact speed, m/s.
    pub impact_speed_m_s: Option<f64>,
    /// Angle between the path and the snow at impact, θ_L − θ_J, rad
    /// (positive into the snow; serialized as `landing_angle_deg`, degrees).
    #[serde(rename = "landing_angle_deg", serialize_with = "crate::conventions::serialize_opt_deg")]
    pub landing_angle_rad: Option<f64>,
    /// Equivalent fall height, Eq. 7, m.
    pub efh_m: Option<f64>,
    /// Eq. 8 bound on the absorbed energy, as a height ΔU/(m g), m.
    pub energy_bound_m: Option<f64>,
    /// Time in the air, s.
    pub flight_time_s: Option<f64>,
    /// Why there is no landing, if there is none.
    pub reason: Option<StationIssue>,
    /// Lowest EFH over the plausible surfaces, m ([`survey_efh_profile`]);
    /// equal to `efh_m` on an exact (analytic) surface.
    pub efh_low_m: Option<f64>,
    /// Highest EFH over the plausible surfaces, m; see `efh_low_m`.
    pub efh_high_m: Option<f64>,
    /// Horizontal distance to the nearest surveyed point, m (surveys only).
    pub nearest_survey_point_m: Option<f64>,
}

impl Station {
    fn landed(x_m: f64, y_m: f64, flight: &Flight, friction: f64) -> Self {
        let l = &flight.landing;
        let efh = l.efh_m();
        Self {
            x_m,
            y_m,
            takeoff_speed_m_s: Some(flight.launch.speed_m_s),
            impact_speed_m_s: Some(l.speed_m_s()),
            landing_angle_rad: Some(l.landing_angle_rad()),
            efh_m: Some(efh),
            energy_bound_m: Some(impact::energy_bound_height_m(efh, friction)),
            flight_time_s: Some(flight.flight_time_s()),
            reason: None,
            efh_low_m: Some(efh),
            efh_high_m: Some(efh),
            nearest_survey_point_m: None,
        }
    }

    /// The landing of `flight`, which missed station `x_m` by `miss_m`
    /// (positive beyond), moved onto it to first order: v0 by `dv0_dx`, the
    /// other values by their slope from neighbour `n` (same smooth piece).
    fn corrected(x_m: f64, y_m: f64, flight: &Flight, friction: f64, miss_m: f64, dv0_dx: f64, n: &Station) -> Self {
        let mut s = Self::landed(x_m, y_m, flight, friction);
        let dx = flight.landing.x_m - n.x_m;
        let step = |q: Option<f64>, qn: Option<f64>| match (q, qn) {
            (Some(q), Some(qn)) if dx != 0.0 => Some(q - miss_m * (q - qn) / dx),
            _ => q,
        };
        s.takeoff_speed_m_s = Some(flight.launch.speed_m_s - miss_m * dv0_dx);
        s.impact_speed_m_s = step(s.impact_speed_m_s, n.impact_speed_m_s);
        s.landing_angle_rad = step(s.landing_angle_rad, n.landing_angle_rad);
        s.efh_m = step(s.efh_m, n.efh_m);
        s.energy_bound_m = s.efh_m.map(|e| impact::energy_bound_height_m(e, friction));
        s.flight_time_s = step(s.flight_time_s, n.flight_time_s);
        (s.efh_low_m, s.efh_high_m) = (s.efh_m, s.efh_m);
        s
    }

    fn failed(x_m: f64, y_m: f64, reason: StationIssue) -> Self {
        Self {
            x_m,
            y_m,
            takeoff_speed_m_s: None,
            impact_speed_m_s: None,
            landing_angle_rad: None,
            efh_m: None,
            energy_bound_m: None,
            flight_time_s: None,
            reason: Some(reason),
            efh_low_m: None,
            efh_high_m: None,
            nearest_survey_point_m: None,
        }
    }
}

/// A stretch of the landing where the EFH stays at or below the criterion.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Zone {
    /// Where it starts, m.
    pub start_x_m: f64,
    /// Where it ends, m.
    pub end_x_m: f64,
    /// `end_x_m − start_x_m`, horizontal, m.
    pub length_m: f64,
}

/// EFH along a landing surface.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EfhProfile {
    /// Every station, in increasing x, solved or not.
    pub stations: Vec<Station>,
    /// Soft-landing zones (EFH ≤ criterion), see [`soft_zones`].
    pub soft_zones: Vec<Zone>,
    /// Largest EFH over the solved stations, m; `None` if none was solved.
    pub max_efh_m: Option<f64>,
    /// The soft-landing criterion used, m.
    pub criterion_m: f64,
    /// Takeoff angle θ_T, rad (positive rising; serialized as
    /// `takeoff_deg`, degrees, the flag's name).
    #[serde(rename = "takeoff_deg", serialize_with = "crate::conventions::serialize_deg")]
    pub takeoff_angle_rad: f64,
    /// Pop speed, m/s.
    pub pop_m_s: f64,
    /// True when the flights were the closed-form parabola (no drag).
    pub drag_free: bool,
    /// Flights flown in total (a cost measure).
    pub flights: usize,
}

/// EFH profile of `surface` between `x_from_m` and `x_to_m`, one station
/// every `opts.spacing_m` starting at `x_from_m` (the last station is
/// `x_to_m` itself when the spacing does not divide the range). The rider
/// takes off from the lip at the origin at `takeoff_angle_rad` (positive
/// rising) with pop `pop_m_s` (Eq. 12, m/s, negative for a drop) under
/// `conditions`.
///
/// # Errors
/// Invalid options, conditions, angle (outside ±80°) or pop (outside
/// ±20 m/s); a range that is not finite, reversed or outside the surface;
/// more than [`MAX_STATIONS`] stations; [`Error::LipInsideLandingSurface`] when the lip is
/// below the surface. Stations that cannot be landed on are not errors: they
/// carry a [`StationIssue`].
///
/// # Example
/// ```
/// use parkjump::analysis::landing::{efh_profile, LandingOptions};
/// use parkjump::surfaces::Tabletop;
/// use parkjump::Conditions;
///
/// let t = Tabletop { lip_height_m: 1.5, deck_m: 6.1, landing_pitch_rad: 30f64.to_radians(), landing_length_x_m: 20.0 };
/// let p = efh_profile(&t.profile()?, 20f64.to_radians(), 0.0, &Conditions::drag_free(), 0.2, 26.1, &LandingOptions::default())?;
/// // Landing just past the knuckle is soft, landing far down the slope is not (Fig. 4b).
/// assert!(p.soft_zones[0].start_x_m > 6.0 && p.soft_zones[0].start_x_m < 6.2);
/// assert!((p.soft_zones[0].end_x_m - 14.57).abs() < 0.01);
/// # Ok::<(), parkjump::Error>(())
/// ```
pub fn efh_profile(
    surface: &impl Profile,
    takeoff_angle_rad: f64,
    pop_m_s: f64,
    conditions: &Conditions,
    x_from_m: f64,
    x_to_m: f64,
    opts: &LandingOptions,
) -> Result<EfhProfile> {
    let xs = station_xs(surface, x_from_m, x_to_m, opts)?;
    let mut solver = StationSolver::new(surface, takeoff_angle_rad, pop_m_s, conditions, opts)?;
    let breaks = surface.breakpoints_m();
    let piece = |x: f64| breaks.partition_point(|&b| b < x);
    // Drag shooting starts from the drag-free speed vf(x) (closed form)
    // times the ratio v0/vf extrapolated from the previous stations: vf
    // carries the curvature of v0(x) and its kinks, the ratio is smooth and
    // nearly constant, so the first flight usually lands within micrometres.
    let g = conditions.gravity_m_s2;
    let vf_at = |x: f64| drag_free_speeds_through(x, surface.height_m(x), takeoff_angle_rad, pop_m_s, g)[0];
    let mut history: Vec<(f64, f64)> = Vec::with_capacity(3); // (x, v0 / vf)
    let mut last_piece = usize::MAX;
    let mut stations = Vec::with_capacity(xs.len());
    for x in xs {
        let p = piece(x);
        if p != last_piece {
            // The ratio's slope may change at a kink: keep only the last point.
            let keep = history.len().min(1);
            history.drain(..history.len() - keep);
            last_piece = p;
        }
        let vf = if conditions.is_drag_free() { None } else { vf_at(x) };
        let guess = vf.and_then(|vf| {
            let (r, dr) = extrapolate(&history, x)?;
            let dx = DERIVATIVE_STEP_M * x.max(1.0);
            let dvf = vf_at(x - dx).map(|a| (vf - a) / dx);
            Some((r * vf, dvf.map(|dvf| dr.unwrap_or(0.0) * vf + r * dvf)))
        });
        let neighbour = stations.last().filter(|n: &&Station| piece(n.x_m) == p);
        let st = solver.solve(x, guess, neighbour);
        match (st.takeoff_speed_m_s, vf) {
            (Some(v), Some(vf)) if vf > 0.0 => {
                if history.len() == 3 {
                    history.remove(0);
                }
                history.push((x, v / vf));
            }
            _ => history.clear(),
        }
        stations.push(st);
    }
    let max_efh_m = stations.iter().filter_map(|s| s.efh_m).reduce(f64::max);
    Ok(EfhProfile {
        soft_zones: soft_zones(&stations, opts.criterion_m, &breaks),
        stations,
        max_efh_m,
        criterion_m: opts.criterion_m,
        takeoff_angle_rad,
        pop_m_s,
        drag_free: conditions.is_drag_free(),
        flights: solver.flights,
    })
}

/// The landing at a single station `x_m` (no neighbours to start from).
///
/// # Errors
/// As [`efh_profile`] for the inputs; the station's own failure is its `reason`.
pub fn efh_at(
    surface: &impl Profile,
    takeoff_angle_rad: f64,
    pop_m_s: f64,
    conditions: &Conditions,
    x_m: f64,
    opts: &LandingOptions,
) -> Result<Station> {
    station_xs(surface, x_m, x_m, opts)?;
    let mut solver = StationSolver::new(surface, takeoff_angle_rad, pop_m_s, conditions, opts)?;
    Ok(solver.solve(x_m, None, None))
}

/// EFH along a surveyed landing, with its uncertainty band and the distance
/// of every station to the survey.
///
/// `efh_m` is that of the representation ([`MeasuredProfile`]);
/// `efh_low_m` … `efh_high_m` is the range over the plausible surfaces
/// between the points:
/// - the representation, the straight chords between its node heights,
///   Steffen's monotone cubic through them, and the corner of the end
///   tangents ([`Shape`]): in a gap these differ (that is what the survey
///   cannot say; chord and corner bracket every surface that bends one way
///   in the gap); where the points are dense they coincide;
/// - the first three moved up and down by the survey error
///   ([`SmoothingOptions::survey_sigma_m`](crate::surfaces::SmoothingOptions)),
///   every one flown in full (drag, pop and shadowing included);
/// - the surface angle at each of those landings tilted by twice the
///   surface's slope error from the estimated noise
///   ([`MeasuredProfile::slope_noise`]), through Eq. 7 with the flight's
///   impact velocity.
///
/// A station with no landing on the representation has no band. Each
/// station's `nearest_survey_point_m` is the horizontal distance to the
/// closest surveyed station.
///
/// # Errors
/// As [`efh_profile`].
pub fn survey_efh_profile(
    survey: &MeasuredProfile,
    takeoff_angle_rad: f64,
    pop_m_s: f64,
    conditions: &Conditions,
    x_from_m: f64,
    x_to_m: f64,
    opts: &LandingOptions,
) -> Result<EfhProfile> {
    let mut profile = efh_profile(survey, takeoff_angle_rad, pop_m_s, conditions, x_from_m, x_to_m, opts)?;
    let sigma = survey.options().survey_sigma_m;
    // The raised surfaces may sit one survey error higher at the lip.
    let raised = LandingOptions { lip_tolerance_m: (opts.lip_tolerance_m + sigma).min(1.0), ..*opts };
    let shapes = [survey.variant(Shape::Chord), survey.variant(Shape::Monotone)];
    let mut runs = Vec::with_capacity(8);
    for shape in std::iter::once(survey).chain(shapes.iter()) {
        for dy in [sigma, -sigma] {
            let moved = shape.shifted(dy);
            runs.push((efh_profile(&moved, takeoff_angle_rad, pop_m_s, conditions, x_from_m, x_to_m, &raised)?, moved));
        }
    }
    for shape in shapes.iter().chain(std::iter::once(&survey.variant(Shape::Corner))) {
        let p = efh_profile(shape, takeoff_angle_rad, pop_m_s, conditions, x_from_m, x_to_m, opts)?;
        runs.push((p, shape.clone()));
    }
    profile.flights += runs.iter().map(|r| r.0.flights).sum::<usize>();
    let g = conditions.gravity_m_s2;
    for (i, station) in profile.stations.iter_mut().enumerate() {
        station.nearest_survey_point_m = Some(survey.nearest_station_m(station.x_m));
        let Some(efh) = station.efh_m else { continue };
        let tilt = survey.slope_noise(station.x_m).atan();
        let (mut lo, mut hi) = (efh, efh);
        let candidates = std::iter::once((&*station, survey)).chain(runs.iter().map(|(p, s)| (&p.stations[i], s)));
        for (st, surface) in candidates {
            let (Some(e), Some(v), Some(a)) = (st.efh_m, st.impact_speed_m_s, st.landing_angle_rad) else { continue };
            lo = lo.min(e);
            hi = hi.max(e);
            // Eq. 7 with the surface angle tilted by ±tilt.
            let surface_rad = surface.angle_rad(st.x_m);
            let path_rad = surface_rad - a;
            let (vx, vy) = (v * path_rad.cos(), v * path_rad.sin());
            for d in [-tilt, tilt] {
                let e = impact::efh_m(vx, vy, surface_rad + d, g);
                lo = lo.min(e);
                hi = hi.max(e);
            }
            if a.abs() < tilt {
                lo = 0.0;
            }
        }
        station.efh_low_m = Some(lo);
        station.efh_high_m = Some(hi);
    }
    Ok(profile)
}

/// The flight of a rider taking off at `takeoff_speed_m_s` (no-pop speed,
/// pop added by Eq. 12) over `surface` as the EFH analysis sees it: a
/// surface that starts past the lip has a pit before it, one that starts a
/// little above the lip (within [`LandingOptions::lip_tolerance_m`]) is
/// lowered onto it. Use it to draw the paths of reported stations.
///
/// # Errors
/// As [`efh_profile`] for the inputs; the flight's own errors.
pub fn station_flight(
    surface: &impl Profile,
    takeoff_angle_rad: f64,
    pop_m_s: f64,
    conditions: &Conditions,
    takeoff_speed_m_s: f64,
    opts: &LandingOptions,
) -> Result<Flight> {
    let solver = StationSolver::new(surface, takeoff_angle_rad, pop_m_s, conditions, opts)?;
    fly(&solver.launch(takeoff_speed_m_s), conditions, &solver.surface, &opts.flight)
}

fn station_xs(surface: &impl Profile, x_from_m: f64, x_to_m: f64, opts: &LandingOptions) -> Result<Vec<f64>> {
    opts.validate()?;
    finite("x_from_m", x_from_m)?;
    finite("x_to_m", x_to_m)?;
    let (a, b) = (surface.x_start_m(), surface.x_end_m());
    within("x_from_m", x_from_m, a, b, " m (the surface's extent)")?;
    within("x_to_m", x_to_m, x_from_m, b, " m (from x_from_m to the surface's end)")?;
    let span = x_to_m - x_from_m;
    // The slack keeps a station that rounding would put a hair past the end.
    let steps = (span / opts.spacing_m + ROUNDING_REL).floor();
    if steps >= MAX_STATIONS as f64 {
        return Err(Error::OutOfRange {
            field: "spacing_m",
            value: opts.spacing_m,
            limit: format!("gives more than {MAX_STATIONS} stations over {span} m"),
        });
    }
    let n = steps as usize;
    let mut xs: Vec<f64> = (0..=n).map(|i| x_from_m + i as f64 * opts.spacing_m).collect();
    if x_to_m - xs[n] > ROUNDING_REL * opts.spacing_m.max(1.0) {
        xs.push(x_to_m);
    } else {
        xs[n] = xs[n].min(x_to_m);
    }
    Ok(xs)
}

/// Value and slope at `x` extrapolated from up to three previous (x, value)
/// on the same smooth piece of the surface (quadratic through three).
fn extrapolate(h: &[(f64, f64)], x: f64) -> Option<(f64, Option<f64>)> {
    match *h {
        [] => None,
        [(_, v)] => Some((v, None)),
        [(x0, v0), (x1, v1)] => {
            let s = (v1 - v0) / (x1 - x0);
            Some((v1 + s * (x - x1), Some(s)))
        }
        [(x0, v0), (x1, v1), (x2, v2)] => {
            // Lagrange quadratic through the three points, and its derivative.
            let l0 = (x - x1) * (x - x2) / ((x0 - x1) * (x0 - x2));
            let l1 = (x - x0) * (x - x2) / ((x1 - x0) * (x1 - x2));
            let l2 = (x - x0) * (x - x1) / ((x2 - x0) * (x2 - x1));
            let d0 = (2.0 * x - x1 - x2) / ((x0 - x1) * (x0 - x2));
            let d1 = (2.0 * x - x0 - x2) / ((x1 - x0) * (x1 - x2));
            let d2 = (2.0 * x - x0 - x1) / ((x2 - x0) * (x2 - x1));
            Some((v0 * l0 + v1 * l1 + v2 * l2, Some(v0 * d0 + v1 * d1 + v2 * d2)))
        }
        _ => None,
    }
}

/// Soft-landing zones: maximal runs of consecutive stations whose EFH is at
/// or below `criterion_m` (a station without a landing ends a run). Each end
/// is refined between the last soft station and its hard neighbour: at a
/// surface breakpoint that lies between them or on the hard one (EFH jumps
/// at a kink such as a tabletop's knuckle, so interpolating across it would
/// be wrong), otherwise
/// where the straight line between their EFH values crosses the criterion.
/// A run that ends at an unsolved station or the end of the list ends at its
/// last soft station.
pub fn soft_zones(stations: &[Station], criterion_m: f64, breakpoints_m: &[f64]) -> Vec<Zone> {
    let soft = |s: &Station| s.efh_m.is_some_and(|e| e <= criterion_m);
    let edge = |inside: &Station, outside: Option<&Station>| -> f64 {
        let Some(out) = outside else { return inside.x_m };
        let Some(e_out) = out.efh_m else { return inside.x_m };
        // A kink strictly past the soft station and up to the hard one (a
        // hard station placed on the kink itself, to rounding, counts).
        let slack = ROUNDING_REL * out.x_m.abs().max(1.0);
        let (lo, hi) = if out.x_m > inside.x_m { (inside.x_m, out.x_m + slack) } else { (out.x_m - slack, inside.x_m) };
        let kinks = breakpoints_m.iter().copied().filter(|&b| b > lo && b < hi);
        // The kink nearest the soft station bounds the soft side.
        let nearest = kinks.min_by(|a, b| (a - inside.x_m).abs().total_cmp(&(b - inside.x_m).abs()));
        if let Some(b) = nearest {
            return b;
        }
        let e_in = inside.efh_m.unwrap_or(criterion_m);
        if e_out == e_in {
            return inside.x_m;
        }
        let f = ((criterion_m - e_in) / (e_out - e_in)).clamp(0.0, 1.0);
        inside.x_m + f * (out.x_m - inside.x_m)
    };
    let mut zones = Vec::new();
    let mut i = 0;
    while i < stations.len() {
        if !soft(&stations[i]) {
            i += 1;
            continue;
        }
        let first = i;
        while i + 1 < stations.len() && soft(&stations[i + 1]) {
            i += 1;
        }
        let last = i;
        let start = edge(&stations[first], first.checked_sub(1).map(|j| &stations[j]));
        let end = edge(&stations[last], stations.get(last + 1));
        zones.push(Zone { start_x_m: start, end_x_m: end, length_m: end - start });
        i += 1;
    }
    zones
}

/// Refuses a landing surface that lies `surface_y_m` above the lip at the
/// lip (NaN: none there) when that is more than `tolerance_m`
/// ([`LandingOptions::lip_tolerance_m`]): the rider would start inside the
/// snow.
///
/// # Errors
/// [`Error::LipInsideLandingSurface`].
pub fn check_lip_height(surface_y_m: f64, tolerance_m: f64) -> Result<()> {
    if surface_y_m.is_nan() || surface_y_m > tolerance_m {
        return Err(Error::LipInsideLandingSurface { surface_y_m, tolerance_m });
    }
    Ok(())
}

/// The snow point `p` at `x_m` of a surface `excess_m` (≥ 0) above the lip
/// there, lowered onto it: by the excess at the lip, tapering to nothing over
/// [`LIP_TAPER_M`] (and by all of it behind the lip).
fn onto_lip(mut p: SurfacePoint, x_m: f64, excess_m: f64) -> SurfacePoint {
    if excess_m > 0.0 && x_m < LIP_TAPER_M {
        let f = (1.0 - x_m / LIP_TAPER_M).min(1.0);
        p.y_m -= excess_m * f;
        if x_m >= 0.0 {
            p.slope += excess_m / LIP_TAPER_M;
        }
    }
    p
}

/// A landing surface as a single flight from the lip meets it: where it
/// starts at or before the lip a little above it (within `tolerance_m`, the
/// survey's error: a smoothed survey passes within it of its first point, so
/// a survey whose first point is the lip may lie a few millimetres above it),
/// lowered onto the lip as the EFH analysis lowers it ([`LIP_TAPER_M`]);
/// otherwise as it is. Without it a flight from the lip of such a survey
/// starts below the snow and is refused.
#[derive(Debug, Clone)]
pub struct OntoLip<P: Profile> {
    inner: P,
    excess_m: f64,
}

impl<P: Profile> OntoLip<P> {
    /// `inner`, lowered onto the lip when it lies at most `tolerance_m` above it there.
    ///
    /// # Errors
    /// [`Error::LipInsideLandingSurface`] when it lies higher ([`check_lip_height`]).
    pub fn new(inner: P, tolerance_m: f64) -> Result<Self> {
        let y0 = if inner.x_start_m() <= 0.0 { inner.height_m(0.0) } else { f64::NEG_INFINITY };
        check_lip_height(y0, tolerance_m)?;
        Ok(Self { inner, excess_m: y0.max(0.0) })
    }
    /// How far the surface was lowered at the lip, m (0: not at all).
    pub fn lowered_m(&self) -> f64 {
        self.excess_m
    }
}

impl<P: Profile> Profile for OntoLip<P> {
    fn x_start_m(&self) -> f64 {
        self.inner.x_start_m()
    }
    fn x_end_m(&self) -> f64 {
        self.inner.x_end_m()
    }
    fn eval(&self, x_m: f64) -> SurfacePoint {
        onto_lip(self.inner.eval(x_m), x_m, self.excess_m)
    }
    fn breakpoints_m(&self) -> Vec<f64> {
        self.inner.breakpoints_m()
    }
}

/// The surface the flights see: lengthened by [`END_MARGIN_M`] along its
/// end tangent; before its first x (a survey that starts after the lip) a
/// pit [`FLOOR_DEPTH_M`] below its first point, so that a rider who comes
/// down short meets its first point's face, not an invented surface; and,
/// when it starts at or before the lip a little above it (within
/// [`LandingOptions::lip_tolerance_m`]), lowered by that excess tapering to
/// nothing over [`LIP_TAPER_M`].
#[derive(Debug)]
struct Extended<'a, P: Profile> {
    inner: &'a P,
    end_m: f64,
    /// How far the surface at x = 0 is above the lip (≥ 0), m.
    lip_excess_m: f64,
    /// Its convex kinks ([`Profile::convex_corners`]), once: every flight of
    /// the analysis asks for them, and a survey's band shapes have a
    /// breakpoint at each of thousands of nodes.
    corners: Vec<ConvexCorner>,
}

impl<'a, P: Profile> Extended<'a, P> {
    fn new(inner: &'a P, lip_excess_m: f64) -> Self {
        let mut e = Self { inner, end_m: inner.x_end_m() + END_MARGIN_M, lip_excess_m, corners: Vec::new() };
        e.corners = convex_kinks(&e);
        e
    }
}

impl<P: Profile> Profile for Extended<'_, P> {
    fn x_start_m(&self) -> f64 {
        self.inner.x_start_m()
    }
    fn x_end_m(&self) -> f64 {
        self.end_m
    }
    fn eval(&self, x_m: f64) -> SurfacePoint {
        let start = self.inner.x_start_m();
        if x_m < start && start > 0.0 {
            // The face at `start` is found as a sign change of the height,
            // to rounding on either side of it: a landing there takes the
            // surface angle at the survey's first point.
            let first = self.inner.eval(start);
            return SurfacePoint { y_m: first.y_m - FLOOR_DEPTH_M, slope: first.slope, curvature_per_m: 0.0 };
        }
        onto_lip(self.inner.eval(x_m), x_m, self.lip_excess_m)
    }
    fn breakpoints_m(&self) -> Vec<f64> {
        self.inner.breakpoints_m()
    }
    fn convex_corners(&self) -> std::borrow::Cow<'_, [ConvexCorner]> {
        std::borrow::Cow::Borrowed(&self.corners)
    }
}

/// A solved station: a flight landing on it, or one landing within the
/// correction window and the slope dv0/dx to step it onto the station.
enum Solved {
    Exact(Flight),
    Near { flight: Flight, miss_m: f64, dv0_dx: f64 },
}

/// Result of one trial flight.
enum Shot {
    Landed(Flight),
    /// Past the (extended) end of the surface or beyond the time limit.
    Beyond,
    Failed(Error),
}

/// Solves stations on one surface for one rider.
pub(crate) struct StationSolver<'a, P: Profile> {
    surface: Extended<'a, P>,
    conditions: Conditions,
    takeoff_angle_rad: f64,
    pop_m_s: f64,
    opts: LandingOptions,
    /// Flights flown so far.
    pub(crate) flights: usize,
}

impl<'a, P: Profile> StationSolver<'a, P> {
    /// Validates the rider and the lip.
    pub(crate) fn new(
        surface: &'a P,
        takeoff_angle_rad: f64,
        pop_m_s: f64,
        conditions: &Conditions,
        opts: &LandingOptions,
    ) -> Result<Self> {
        opts.validate()?;
        conditions.validate()?;
        within("takeoff_deg", takeoff_angle_rad.to_degrees(), -MAX_ABS_TAKEOFF_DEG, MAX_ABS_TAKEOFF_DEG, "°")?;
        within("pop_m_s", pop_m_s, -MAX_ABS_POP_M_S, MAX_ABS_POP_M_S, " m/s")?;
        // The start check: only a surface that is there at the lip can put
        // the lip inside the snow; one that starts downhill of it is met by
        // the rider's path (or not) station by station.
        let y0 = if surface.x_start_m() <= 0.0 { surface.height_m(0.0) } else { f64::NEG_INFINITY };
        check_lip_height(y0, opts.lip_tolerance_m)?;
        Ok(Self {
            surface: Extended::new(surface, y0.max(0.0)),
            conditions: *conditions,
            takeoff_angle_rad,
            pop_m_s,
            opts: *opts,
            flights: 0,
        })
    }

    fn launch(&self, v0: f64) -> Launch {
        Launch::from_lip(v0, self.takeoff_angle_rad).with_pop(self.pop_m_s)
    }

    fn shot(&mut self, v0: f64) -> Shot {
        self.flights += 1;
        match fly(&self.launch(v0), &self.conditions, &self.surface, &self.opts.flight) {
            Ok(f) => Shot::Landed(f),
            Err(Error::FlewPastEnd { .. } | Error::NoLanding { .. } | Error::NeverLeavesSnow { .. }) => Shot::Beyond,
            Err(e) => Shot::Failed(e),
        }
    }

    /// True when the path of `f` goes into the snow as it leaves the lip: at
    /// the first look after takeoff that finds it clear of the snow (every
    /// [`SUBMERGED_LOOK_M`] of x, [`SUBMERGED_TOL_M`] either way), it is
    /// below it.
    ///
    /// Why: a landing counts only once the rider has been seen above the
    /// snow. Where the snow rises in front of the lip faster than the path
    /// (a step-up steeper than the takeoff, surveyed from the lip), the path
    /// starts inside it and its first contact from above is where it comes
    /// out the far side and falls back: a "landing" metres behind a wall the
    /// rider has struck. A path that is above the snow at the first look and
    /// later meets it has landed there (the landing search sees that
    /// crossing), so the first look is the only one that can tell, and it is
    /// one evaluation for every flight that clears the lip.
    fn submerged(&self, f: &Flight) -> bool {
        let (x0, x1, t1) = (f.launch.x_m, f.landing.x_m, f.landing.t_s);
        let n = ((x1 - x0) / SUBMERGED_LOOK_M).ceil().clamp(1.0, 1e5) as usize;
        (1..n)
            .map(|k| {
                let p = f.sample_at(t1 * k as f64 / n as f64).position_m;
                p[1] - self.surface.height_m(p[0])
            })
            .find(|h| h.abs() > SUBMERGED_TOL_M)
            .is_some_and(|h| h < 0.0)
    }

    /// True when (x, y) is on or above the ramp line y = x tan θ_T, or at or
    /// behind the lip.
    fn above_ramp_line(&self, x: f64, y: f64) -> bool {
        x <= 0.0 || y >= x * self.takeoff_angle_rad.tan()
    }

    /// Solves station `x`, starting (with drag) from `guess` = (v0, dv0/dx);
    /// `neighbour` is the previous solved station on the same smooth piece of
    /// the surface, if any (it allows the linearised last step).
    pub(crate) fn solve(&mut self, x: f64, guess: Option<(f64, Option<f64>)>, neighbour: Option<&Station>) -> Station {
        let y = self.surface.height_m(x);
        let friction = self.conditions.friction;
        let neighbour = neighbour.filter(|n| n.efh_m.is_some() && n.x_m != x);
        let r = if self.conditions.is_drag_free() {
            self.solve_drag_free(x, y).map(Solved::Exact)
        } else {
            match self.shoot(x, y, guess, neighbour.is_some()) {
                Ok(Solved::Exact(f) | Solved::Near { flight: f, .. }) if self.submerged(&f) => {
                    Err(StationIssue::ShadowedByUpstreamSurface)
                }
                r => r,
            }
        };
        match (r, neighbour) {
            (Ok(Solved::Exact(f)), _) => Station::landed(x, y, &f, friction),
            (Ok(Solved::Near { flight, miss_m, dv0_dx }), Some(n)) => {
                Station::corrected(x, y, &flight, friction, miss_m, dv0_dx, n)
            }
            (Ok(Solved::Near { flight, .. }), None) => Station::landed(x, y, &flight, friction),
            (Err(issue), _) => Station::failed(x, y, issue),
        }
    }

    /// Drag-free: the parabola through (x, y) in closed form, then one flight
    /// on the real surface to check that it lands there first.
    fn solve_drag_free(&mut self, x: f64, y: f64) -> std::result::Result<Flight, StationIssue> {
        if x <= 0.0 {
            return Err(StationIssue::Unreachable);
        }
        let g = self.conditions.gravity_m_s2;
        let speeds = drag_free_speeds_through(x, y, self.takeoff_angle_rad, self.pop_m_s, g);
        let mut any = false;
        for v0 in speeds.into_iter().flatten() {
            any = true;
            if v0 > self.opts.max_takeoff_speed_m_s {
                return Err(StationIssue::NeedsTooMuchSpeed { limit_m_s: self.opts.max_takeoff_speed_m_s });
            }
            match self.shot(v0) {
                Shot::Landed(f) if (f.landing.x_m - x).abs() <= self.opts.landing_tol_m && !self.submerged(&f) => {
                    return Ok(f)
                }
                // A path into a rising surface at the lip hits the snow upstream.
                Shot::Landed(_) | Shot::Beyond | Shot::Failed(Error::StrikesRisingSurface { .. }) => {}
                Shot::Failed(e) => return Err(StationIssue::FlightFailed { message: e.to_string() }),
            }
        }
        if any {
            Err(StationIssue::ShadowedByUpstreamSurface)
        } else {
            Err(StationIssue::Unreachable)
        }
    }

    /// With drag: shoot on m(v0) = x_land(v0) − x with the shared shooting
    /// ([`shoot`]); a flight past the end of the (extended) surface counts
    /// as landing beyond the station.
    fn shoot(
        &mut self,
        x: f64,
        y: f64,
        guess: Option<(f64, Option<f64>)>,
        can_correct: bool,
    ) -> std::result::Result<Solved, StationIssue> {
        if self.above_ramp_line(x, y) && self.pop_m_s <= 0.0 {
            // Drag and gravity only bend a path down from the launch line,
            // which without a positive pop is the ramp line or below it.
            return Err(StationIssue::Unreachable);
        }
        let o = &self.opts;
        let (v_max, tol, window) = (o.max_takeoff_speed_m_s, o.landing_tol_m, o.correction_window_m);
        let g = self.conditions.gravity_m_s2;
        // Without neighbours, the drag-free speed is within a few per cent.
        let (v_start, dv0_dx) = guess.unwrap_or_else(|| {
            let v = drag_free_speeds_through(x, y, self.takeoff_angle_rad, self.pop_m_s, g)
                .into_iter()
                .flatten()
                .next()
                .unwrap_or_else(|| (g * x.abs()).sqrt().max(1.0));
            (v, None)
        });
        let start = Start {
            param: if v_start.is_finite() { v_start } else { v_max },
            slope: dv0_dx.map(f64::recip).filter(|s| s.is_finite() && *s > 0.0),
        };
        let shooting = ShootOptions {
            min: MIN_SPEED_M_S,
            max: v_max,
            max_trials: o.max_iterations,
            growth: BRACKET_GROWTH,
            max_step_factor: MAX_STEP_FACTOR,
            collapse: o.speed_tol_m_s,
        };
        // A miss within the correction window is moved onto the station by
        // the slope, when one is known (from the neighbours or a secant).
        let accept =
            |m: f64, slope: Option<f64>| m.abs() <= tol || (can_correct && m.abs() <= window && slope.is_some());
        // Landing distance grows roughly as v0²: dm/dv0 ≈ 2 x_land / v0.
        let rough_slope = |v: f64, m: f64| 2.0 * (x + m).max(ROUGH_SLOPE_FLOOR_REL * x) / v;
        let trial = |v: f64| match self.shot(v) {
            Shot::Landed(f) => Ok(Trial::Miss(f.landing.x_m - x, f)),
            Shot::Beyond => Ok(Trial::Beyond),
            Shot::Failed(e) => Err(e),
        };
        match shoot(trial, start, accept, rough_slope, &shooting) {
            Ok(h) if h.miss.abs() <= tol => Ok(Solved::Exact(h.value)),
            Ok(h) => Ok(Solved::Near { flight: h.value, miss_m: h.miss, dv0_dx: h.slope.map_or(f64::NAN, f64::recip) }),
            // The path goes into a rising surface at the lip: it hits the snow
            // upstream of the station, as [`Self::submerged`] finds of a path
            // that comes out again.
            Err(Missed::Trial(Error::StrikesRisingSurface { .. })) => Err(StationIssue::ShadowedByUpstreamSurface),
            Err(Missed::Trial(e)) => Err(StationIssue::FlightFailed { message: e.to_string() }),
            Err(Missed::AtMax { .. }) => Err(self.classify_short(x, y)),
            // Even the slowest roll-off lands beyond the station.
            Err(Missed::AtMin { .. }) => Err(StationIssue::Unreachable),
            // The bracket collapsed onto a jump in x_land(v0).
            Err(Missed::Jump { best_miss, .. }) if best_miss.is_nan() || best_miss.abs() > SHADOW_JUMP_M => {
                Err(StationIssue::ShadowedByUpstreamSurface)
            }
            Err(Missed::Jump { best_miss, trials, .. } | Missed::Budget { best_miss, trials, .. }) => {
                Err(StationIssue::NotConverged { flights: trials, miss_m: best_miss.is_finite().then_some(best_miss) })
            }
        }
    }

    /// Even the fastest takeoff lands short of (x, y): is the point out of
    /// reach, too far, or hidden behind the surface upstream?
    fn classify_short(&mut self, x: f64, y: f64) -> StationIssue {
        let v_max = self.opts.max_takeoff_speed_m_s;
        if self.above_ramp_line(x, y) {
            return StationIssue::Unreachable;
        }
        // Fly the fastest takeoff over a deep floor ending at the station:
        // the height where it leaves the floor's end is the free path's
        // height at x.
        let floor = PiecewiseBuilder::new(0.0, y - FLOOR_DEPTH_M, 0.0).line_to_x(x).build();
        let Ok(floor) = floor else { return StationIssue::NeedsTooMuchSpeed { limit_m_s: v_max } };
        self.flights += 1;
        match fly(&self.launch(v_max), &self.conditions, &floor, &self.opts.flight) {
            Err(Error::FlewPastEnd { height_above_m, .. }) if height_above_m > FLOOR_DEPTH_M => {
                StationIssue::ShadowedByUpstreamSurface
            }
            _ => StationIssue::NeedsTooMuchSpeed { limit_m_s: v_max },
        }
    }
}

/// Drag-free no-pop takeoff speeds, m/s, ascending, whose path from the lip
/// (with pop `pop_m_s` added per Eq. 12) passes through (x, y) moving
/// downhill. Without pop this is Eq. 13 inverted (one speed). With pop the
/// launch velocity is (v0 c − vp s, v0 s + vp c); requiring the parabola
/// through (x, y) gives A v0² + B v0 + C = 0 with A = c(y c − x s),
/// B = −vp(y sin 2θ + x cos 2θ), C = vp² s (y s + x c) + g x²/2.
pub fn drag_free_speeds_through(
    x_m: f64,
    y_m: f64,
    takeoff_angle_rad: f64,
    pop_m_s: f64,
    g_m_s2: f64,
) -> [Option<f64>; 2] {
    if x_m.is_nan() || x_m <= 0.0 || !y_m.is_finite() {
        return [None, None];
    }
    if pop_m_s == 0.0 {
        return [impact::takeoff_speed_through_m_s(x_m, y_m, takeoff_angle_rad, g_m_s2), None];
    }
    let (s, c) = takeoff_angle_rad.sin_cos();
    let vp = pop_m_s;
    let a = c * (y_m * c - x_m * s);
    let b = -vp * (y_m * (2.0 * takeoff_angle_rad).sin() + x_m * (2.0 * takeoff_angle_rad).cos());
    let cc = vp * vp * s * (y_m * s + x_m * c) + 0.5 * g_m_s2 * x_m * x_m;
    let mut roots = [None, None];
    if a.abs() < QUADRATIC_DEGENERATE_REL * (x_m.abs() + y_m.abs()) {
        if b != 0.0 {
            roots[0] = Some(-cc / b);
        }
    } else {
        let disc = b * b - 4.0 * a * cc;
        if disc >= 0.0 {
            // Stable quadratic roots.
            let q = -0.5 * (b + b.signum() * disc.sqrt());
            roots[0] = Some(q / a);
            roots[1] = if q != 0.0 { Some(cc / q) } else { None };
        }
    }
    let ok = |v: &f64| v.is_finite() && *v > 0.0 && v * c - vp * s > 0.0;
    let mut r: Vec<f64> = roots.into_iter().flatten().filter(ok).collect();
    r.sort_by(f64::total_cmp);
    [r.first().copied(), r.get(1).copied()]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surfaces::{Piecewise, Tabletop};

    fn tabletop(h: f64, d: f64, tl_deg: f64, len: f64) -> Piecewise {
        Tabletop { lip_height_m: h, deck_m: d, landing_pitch_rad: tl_deg.to_radians(), landing_length_x_m: len }
            .profile()
            .unwrap()
    }

    fn st(x: f64, efh: Option<f64>) -> Station {
        let mut s = Station::failed(x, 0.0, StationIssue::Unreachable);
        if efh.is_some() {
            s.efh_m = efh;
            s.reason = None;
        }
        s
    }

    #[test]
    fn drag_free_no_pop_equals_eq14() {
        // Eq. 14 is the closed form of the same flight: agreement to 1e-9 m.
        let p = tabletop(1.5, 6.1, 30.0, 30.0);
        let tt = 20f64.to_radians();
        let prof = efh_profile(&p, tt, 0.0, &Conditions::drag_free(), 0.2, 36.1, &LandingOptions::default()).unwrap();
        // 0.2, 0.4, …, 36.0 and the end, 36.1.
        assert_eq!(prof.stations.len(), 181);
        for s in &prof.stations {
            let e14 = impact::efh_eq14_m(s.x_m, p.height_m(s.x_m), p.slope(s.x_m), tt).unwrap();
            let e = s.efh_m.unwrap_or_else(|| panic!("x = {}: {:?}", s.x_m, s.reason));
            assert!((e - e14).abs() < 1e-9, "x = {}: flight {e}, Eq. 14 {e14}", s.x_m);
            let v13 = impact::takeoff_speed_through_m_s(s.x_m, s.y_m, tt, 9.81).unwrap();
            assert!((s.takeoff_speed_m_s.unwrap() - v13).abs() < 1e-12);
            // Eq. 8 with μ = 0.04: factor 2 − 0.96² = 1.0784.
            assert!((s.energy_bound_m.unwrap() - 1.0784 * e).abs() < 1e-12);
        }
        // One closed-form flight per station.
        assert_eq!(prof.flights, 181);
    }

    #[test]
    fn drag_free_pop_lands_at_each_station() {
        let p = tabletop(1.5, 6.1, 30.0, 30.0);
        for pop in [-0.8, 0.7, 2.0] {
            let prof =
                efh_profile(&p, 0.35, pop, &Conditions::drag_free(), 0.4, 36.0, &LandingOptions::default()).unwrap();
            for s in &prof.stations {
                let v = s.takeoff_speed_m_s.unwrap_or_else(|| panic!("pop {pop} x {}: {:?}", s.x_m, s.reason));
                let f = fly(
                    &Launch::from_lip(v, 0.35).with_pop(pop),
                    &Conditions::drag_free(),
                    &p,
                    &FlightOptions::default(),
                )
                .unwrap();
                assert!((f.landing.x_m - s.x_m).abs() < 1e-7, "pop {pop}: {} vs {}", f.landing.x_m, s.x_m);
            }
        }
    }

    #[test]
    fn drag_lands_at_every_station_and_needs_more_speed() {
        let p = tabletop(1.5, 9.1, 30.0, 35.9);
        // Checks are flown over a longer landing, so the last station (45 m,
        // the end of `p`) is not the end of the checking surface.
        let long = tabletop(1.5, 9.1, 30.0, 40.0);
        let tt = 20f64.to_radians();
        let o = LandingOptions::default();
        let drag = efh_profile(&p, tt, 0.0, &Conditions::default(), 0.2, 45.0, &o).unwrap();
        let free = efh_profile(&p, tt, 0.0, &Conditions::drag_free(), 0.2, 45.0, &o).unwrap();
        assert_eq!(drag.stations.len(), 225);
        for (d, f) in drag.stations.iter().zip(&free.stations) {
            let v = d.takeoff_speed_m_s.unwrap_or_else(|| panic!("x = {}: {:?}", d.x_m, d.reason));
            let flight = fly(&Launch::from_lip(v, tt), &Conditions::default(), &long, &o.flight).unwrap();
            assert!((flight.landing.x_m - d.x_m).abs() < 1e-6, "x = {}: lands at {}", d.x_m, flight.landing.x_m);
            // Within the linearised step's error (LandingOptions::correction_window_m).
            assert!((flight.landing.efh_m() - d.efh_m.unwrap()).abs() < 1e-7, "x = {}", d.x_m);
            assert!(v > f.takeoff_speed_m_s.unwrap(), "x = {}: drag {v} vs free {:?}", d.x_m, f.takeoff_speed_m_s);
        }
        // Reusing neighbouring stations: most stations take a single flight.
        let per = drag.flights as f64 / drag.stations.len() as f64;
        assert!(per <= 1.5, "{per} flights per station");
        // Without the linearised step every station is a flight within
        // landing_tol_m, at about one more flight per station.
        let exact = LandingOptions { correction_window_m: 0.0, ..o };
        let strict = efh_profile(&p, tt, 0.0, &Conditions::default(), 0.2, 45.0, &exact).unwrap();
        for (s, d) in strict.stations.iter().zip(&drag.stations) {
            let v = s.takeoff_speed_m_s.unwrap();
            let flight = fly(&Launch::from_lip(v, tt), &Conditions::default(), &long, &o.flight).unwrap();
            assert!((flight.landing.x_m - s.x_m).abs() <= o.landing_tol_m, "x = {}", s.x_m);
            assert!((flight.landing.efh_m() - s.efh_m.unwrap()).abs() < 1e-12);
            assert!((s.efh_m.unwrap() - d.efh_m.unwrap()).abs() < 1e-7, "x = {}", s.x_m);
        }
        let per = strict.flights as f64 / strict.stations.len() as f64;
        assert!(per <= 2.5, "{per} flights per station");
    }

    #[test]
    fn drag_with_pop_and_wind_lands_at_every_station() {
        let p = tabletop(1.5, 6.1, 30.0, 30.0);
        let c = Conditions { wind_x_m_s: -4.0, lift_drag_ratio: 0.1, ..Conditions::default() };
        let o = LandingOptions::default();
        let prof = efh_profile(&p, 0.35, 1.0, &c, 0.5, 36.0, &o).unwrap();
        for s in &prof.stations {
            let v = s.takeoff_speed_m_s.unwrap_or_else(|| panic!("x = {}: {:?}", s.x_m, s.reason));
            let f = fly(&Launch::from_lip(v, 0.35).with_pop(1.0), &c, &p, &o.flight).unwrap();
            assert!((f.landing.x_m - s.x_m).abs() < 1e-6);
        }
    }

    /// Lip at 0, a 5 m runway at y = −1, then a 60° wall up to y = 3.33 m at
    /// x = 7.5, above the 20° ramp line (2.73 m there), down again, and a
    /// 20° landing behind it.
    fn hump() -> Piecewise {
        PiecewiseBuilder::new(0.0, -1.0, 0.0)
            .line(5.0)
            .kink_to_angle(60f64.to_radians())
            .line_to_x(7.5) // up to y = −1 + 2.5·tan 60° = 3.33, above the ramp line (2.73 at x = 7.5)
            .kink_to_angle(-60f64.to_radians())
            .line_to_x(10.0)
            .kink_to_angle(-20f64.to_radians())
            .line_to_x(30.0)
            .build()
            .unwrap()
    }

    #[test]
    fn stations_above_paths_or_behind_a_hump_are_reported() {
        let p = hump();
        let tt = 20f64.to_radians();
        for c in [Conditions::drag_free(), Conditions::default()] {
            let o = LandingOptions { spacing_m: 0.5, ..LandingOptions::default() };
            let prof = efh_profile(&p, tt, 0.0, &c, 0.5, 30.0, &o).unwrap();
            assert_eq!(prof.stations.len(), 60, "every station is reported");
            for s in &prof.stations {
                let above = s.y_m >= s.x_m * tt.tan();
                if s.x_m <= 5.0 {
                    assert!(s.efh_m.is_some(), "runway x = {}: {:?}", s.x_m, s.reason);
                } else if above {
                    assert_eq!(s.reason, Some(StationIssue::Unreachable), "x = {}", s.x_m);
                    assert!(s.efh_m.is_none() && s.takeoff_speed_m_s.is_none());
                } else if s.x_m > 7.5 {
                    // Behind the hump: every path hits its face first.
                    assert_eq!(s.reason, Some(StationIssue::ShadowedByUpstreamSurface), "x = {}", s.x_m);
                    assert!(s.efh_m.is_none());
                }
            }
            let unreachable = prof.stations.iter().filter(|s| s.reason == Some(StationIssue::Unreachable)).count();
            assert!(unreachable >= 1, "{unreachable}");
            let msg = StationIssue::ShadowedByUpstreamSurface.to_string();
            assert!(msg.contains("upstream"), "{msg}");
        }
    }

    #[test]
    fn shadow_behind_a_low_hump_is_a_gap_in_reach() {
        // A hump below the ramp line: slow paths hit its face, fast ones clear
        // it; the stations just behind it are shadowed, farther ones landable.
        let p = PiecewiseBuilder::new(0.0, -2.0, 0.0)
            .line(6.0)
            .kink_to_angle(45f64.to_radians())
            .line_to_x(7.0)
            .kink_to_angle(-45f64.to_radians())
            .line_to_x(8.0)
            .kink_to_angle(-30f64.to_radians())
            .line_to_x(30.0)
            .build()
            .unwrap();
        for c in [Conditions::drag_free(), Conditions::default()] {
            let o = LandingOptions { spacing_m: 0.25, ..LandingOptions::default() };
            let prof = efh_profile(&p, 0.35, 0.0, &c, 0.25, 30.0, &o).unwrap();
            let at = |x: f64| prof.stations.iter().find(|s| (s.x_m - x).abs() < 1e-9).unwrap();
            assert_eq!(at(8.5).reason, Some(StationIssue::ShadowedByUpstreamSurface), "{:?}", c.cda_m2);
            assert!(at(6.5).efh_m.is_some(), "{:?}", at(6.5).reason);
            assert!(at(25.0).efh_m.is_some(), "{:?}", at(25.0).reason);
        }
    }

    #[test]
    fn beyond_the_speed_limit_is_reported() {
        // A flat 150 m landing 1.5 m below the lip: 40 m/s carries a drag-free
        // rider about 105 m.
        let p = tabletop(1.5, 150.0, 0.0, 1.0);
        let o = LandingOptions { spacing_m: 5.0, ..LandingOptions::default() };
        for c in [Conditions::drag_free(), Conditions::default()] {
            let prof = efh_profile(&p, 0.35, 0.0, &c, 5.0, 150.0, &o).unwrap();
            let last = prof.stations.last().unwrap();
            assert_eq!(last.reason, Some(StationIssue::NeedsTooMuchSpeed { limit_m_s: 40.0 }));
            assert!(last.to_owned().reason.unwrap().to_string().contains("40.0 m/s"));
            assert!(prof.stations[0].efh_m.is_some());
            // Reachability is monotone: once too far, always too far.
            let first_bad = prof.stations.iter().position(|s| s.efh_m.is_none()).unwrap();
            assert!(prof.stations[first_bad..].iter().all(|s| s.efh_m.is_none()));
            let x_bad = prof.stations[first_bad].x_m;
            if c.is_drag_free() {
                assert!((x_bad - 105.0).abs() <= 5.0, "{x_bad}");
            } else {
                assert!(x_bad < 105.0, "{x_bad}");
            }
        }
    }

    #[test]
    fn soft_zones_on_a_hand_made_sequence() {
        let e = [Some(2.0), Some(1.0), Some(1.2), Some(1.8), None, Some(1.0), Some(1.4), Some(1.5), Some(3.0)];
        let stations: Vec<Station> = e.iter().enumerate().map(|(i, &v)| st(i as f64, v)).collect();
        let z = soft_zones(&stations, 1.5, &[]);
        assert_eq!(z.len(), 2);
        // 2.0 → 1.0 crosses 1.5 half-way; 1.2 → 1.8 crosses at half-way.
        assert!((z[0].start_x_m - 0.5).abs() < 1e-12 && (z[0].end_x_m - 2.5).abs() < 1e-12, "{z:?}");
        assert!((z[0].length_m - 2.0).abs() < 1e-12);
        // After an unsolved station the zone starts at the first soft station;
        // 1.5 is soft (≤); 1.5 → 3.0 crosses at the soft end.
        assert!((z[1].start_x_m - 5.0).abs() < 1e-12 && (z[1].end_x_m - 7.0).abs() < 1e-12, "{z:?}");
        // A kink between a hard and a soft station bounds the zone there.
        let z = soft_zones(&stations, 1.5, &[0.8, 2.2]);
        assert!((z[0].start_x_m - 0.8).abs() < 1e-12 && (z[0].end_x_m - 2.2).abs() < 1e-12, "{z:?}");
        // All soft: one zone over the whole range; none soft: no zone.
        let all: Vec<Station> = (0..4).map(|i| st(i as f64, Some(0.5))).collect();
        assert_eq!(soft_zones(&all, 1.5, &[]), vec![Zone { start_x_m: 0.0, end_x_m: 3.0, length_m: 3.0 }]);
        assert!(soft_zones(&all, 0.4, &[]).is_empty());
    }

    #[test]
    fn bad_input_is_an_error_not_a_panic() {
        let p = tabletop(1.5, 6.1, 30.0, 30.0);
        let c = Conditions::drag_free();
        let o = LandingOptions::default();
        let run = |tt: f64, pop: f64, a: f64, b: f64, o: &LandingOptions| efh_profile(&p, tt, pop, &c, a, b, o);
        assert!(run(f64::NAN, 0.0, 0.2, 10.0, &o).is_err());
        assert!(run(0.35, 50.0, 0.2, 10.0, &o).is_err());
        assert!(run(0.35, 0.0, 10.0, 5.0, &o).is_err());
        assert!(run(0.35, 0.0, 0.2, 1000.0, &o).is_err());
        assert!(run(0.35, 0.0, f64::INFINITY, 10.0, &o).is_err());
        assert!(run(0.35, 0.0, 0.2, 10.0, &LandingOptions { spacing_m: 0.0, ..o }).is_err());
        assert!(run(0.35, 0.0, 0.2, 10.0, &LandingOptions { spacing_m: 1e-9, ..o }).is_err());
        assert!(run(0.35, 0.0, 0.2, 10.0, &LandingOptions { max_iterations: 0, ..o }).is_err());
        assert!(run(0.35, 0.0, 0.2, 10.0, &LandingOptions { max_takeoff_speed_m_s: f64::NAN, ..o }).is_err());
        let e = efh_profile(&p, 0.35, 0.0, &Conditions { mass_kg: -1.0, ..c }, 0.2, 10.0, &o).unwrap_err();
        assert_eq!(e.field(), Some("mass_kg"), "{e}");
        // The lip inside the snow.
        let high = PiecewiseBuilder::new(0.0, 1.0, 0.0).line(10.0).build().unwrap();
        assert!(matches!(efh_profile(&high, 0.35, 0.0, &c, 0.2, 5.0, &o), Err(Error::LipInsideLandingSurface { .. })));
        // A single station at the lip itself is reported, not an error.
        let s = efh_at(&p, 0.35, 0.0, &c, 0.0, &o).unwrap();
        assert_eq!(s.reason, Some(StationIssue::Unreachable));
    }

    #[test]
    fn issues_have_codes_and_messages() {
        // The JSON holds the snake_case code (serde_json is not a dependency
        // of this crate; the CLI's tests check the document itself).
        let all = [
            StationIssue::Unreachable,
            StationIssue::NeedsTooMuchSpeed { limit_m_s: 40.0 },
            StationIssue::ShadowedByUpstreamSurface,
            StationIssue::NotConverged { flights: 60, miss_m: Some(0.01) },
            StationIssue::FlightFailed { message: "step limit".into() },
        ];
        let codes: Vec<&str> = all.iter().map(StationIssue::code).collect();
        assert_eq!(
            codes,
            ["unreachable", "needs_too_much_speed", "shadowed_by_upstream_surface", "not_converged", "flight_failed"]
        );
        assert!(StationIssue::Unreachable.message().contains("above the line of the takeoff ramp"));
        assert!(all[3].message().contains("60 flights"));
        assert!(all[4].message().contains("step limit"));
    }
}

/// The surveys of issue 7, each against Eq. 14 on the exact geometry
/// (drag-free, no pop: Eq. 14 is then the exact EFH of the same flight).
#[cfg(test)]
mod survey_tests {
    use super::*;
    use crate::surfaces::measured::{inclinometer_to_xy, project_enz, SmoothingOptions};
    use crate::test_support::Rng;
    use proptest::prelude::*;

    const TT_DEG: f64 = 20.0;

    fn tt() -> f64 {
        TT_DEG.to_radians()
    }

    fn analyse(points: &[(f64, f64)], from: f64) -> (MeasuredProfile, EfhProfile) {
        let survey = MeasuredProfile::fit(points, &SmoothingOptions::default()).unwrap();
        let to = survey.x_end_m();
        let p = survey_efh_profile(&survey, tt(), 0.0, &Conditions::drag_free(), from, to, &LandingOptions::default())
            .unwrap();
        (survey, p)
    }

    /// Eq. 14 at x on the exact surface y(x), y′(x).
    fn eq14(x: f64, f: &dyn Fn(f64) -> (f64, f64)) -> f64 {
        let (y, s) = f(x);
        impact::efh_eq14_m(x, y, s, tt()).unwrap()
    }

    fn assert_band(p: &EfhProfile) {
        for s in &p.stations {
            if let Some(e) = s.efh_m {
                let (lo, hi) = (s.efh_low_m.unwrap(), s.efh_high_m.unwrap());
                assert!(lo <= e && e <= hi, "x = {}: {lo} ≤ {e} ≤ {hi}", s.x_m);
            }
        }
    }

    /// A smooth landing: a deck 1.5 m below the lip easing into 30° over a
    /// few metres around x = 6: y′ = −tan 30° · (1 + tanh((x − 6)/3))/2.
    fn smooth(x: f64) -> (f64, f64) {
        let t = 30f64.to_radians().tan();
        let u = (x - 6.0) / 3.0;
        // ∫ (1 + tanh u)/2 dx = (x + 3 ln cosh u)/2, zeroed at x = 0.
        let c0 = 3.0 * (2.0f64).cosh().ln();
        let y = -1.5 - t * 0.5 * (x + 3.0 * u.cosh().ln() - c0);
        (y, -t * 0.5 * (1.0 + u.tanh()))
    }

    #[test]
    fn four_point_straight_landing() {
        // Four points 7–20 m apart on a straight 30° landing from 3 m to
        // 40 m: the surface is the line, so the EFH is Eq. 14 to rounding
        // (1e-9 m), and the band is only the ±1 cm survey error (13 mm of
        // EFH at most, at the first station).
        let t = 30f64.to_radians().tan();
        let line = |x: f64| (-1.5 - t * x, -t);
        let pts: Vec<(f64, f64)> = [3.0, 10.0, 30.0, 40.0].iter().map(|&x| (x, line(x).0)).collect();
        let (survey, p) = analyse(&pts, 3.2);
        assert!(survey.report().max_residual_m < 1e-9);
        for s in &p.stations {
            let e = s.efh_m.unwrap_or_else(|| panic!("x = {}: {:?}", s.x_m, s.reason));
            assert!((e - eq14(s.x_m, &line)).abs() < 1e-9, "x = {}: {e} vs {}", s.x_m, eq14(s.x_m, &line));
            assert!(s.efh_high_m.unwrap() - s.efh_low_m.unwrap() < 0.02, "x = {}", s.x_m);
        }
        assert_band(&p);
        // The gaps (7, 20 and 10 m) are all reported; the nearest point to
        // x = 20 is 10 m away.
        assert_eq!(survey.gaps(DEFAULT_GAP_WARNING_M, 3.2, 40.0).len(), 3);
        let at20 = p.stations.iter().find(|s| (s.x_m - 20.0).abs() < 1e-9).unwrap();
        assert!((at20.nearest_survey_point_m.unwrap() - 10.0).abs() < 1e-9);
    }

    #[test]
    fn smooth_landing_with_a_ten_metre_hole() {
        // Points every 0.2 m from 0 to 30 m except none in (3, 13), where
        // the deck eases into the slope. Where
        // the survey is dense the EFH is Eq. 14 within 1 cm (the
        // interpolation error of exact points every 0.2 m is far below);
        // in the hole the exact value lies inside the band, the band opens
        // (wider than anywhere dense), the exact value is within 1 cm of it
        // (the exact curve is one more plausible surface, not one of those
        // the band is taken over), and the gap is reported.
        let pts: Vec<(f64, f64)> = (0..=150)
            .map(|i| 0.2 * i as f64)
            .filter(|&x| !(x > 3.0 + 1e-9 && x < 13.0 - 1e-9))
            .map(|x| (x, smooth(x).0))
            .collect();
        let (survey, p) = analyse(&pts, 0.2);
        let gaps = survey.gaps(DEFAULT_GAP_WARNING_M, 0.2, 30.0);
        assert_eq!(gaps.len(), 1);
        assert!((gaps[0].from_x_m - 3.0).abs() < 1e-9 && (gaps[0].to_x_m - 13.0).abs() < 1e-9);
        let (mut widest_dense, mut widest_hole) = (0.0_f64, 0.0_f64);
        for s in &p.stations {
            let e = s.efh_m.unwrap_or_else(|| panic!("x = {}: {:?}", s.x_m, s.reason));
            let exact = eq14(s.x_m, &smooth);
            let width = s.efh_high_m.unwrap() - s.efh_low_m.unwrap();
            if s.x_m > 3.5 && s.x_m < 12.5 {
                assert!(
                    s.efh_low_m.unwrap() <= exact + 0.05 && exact <= s.efh_high_m.unwrap() + 0.05,
                    "x = {}: exact {exact} outside {:?} … {:?}",
                    s.x_m,
                    s.efh_low_m,
                    s.efh_high_m
                );
                widest_hole = widest_hole.max(width);
            } else if s.x_m < 2.5 || s.x_m > 13.5 {
                assert!((e - exact).abs() < 0.01, "x = {}: {e} vs Eq. 14 {exact}", s.x_m);
                widest_dense = widest_dense.max(width);
            }
        }
        println!("band: dense ≤ {widest_dense:.3} m, in the hole up to {widest_hole:.3} m");
        assert!(widest_hole > 3.0 * widest_dense, "{widest_hole} vs {widest_dense}");
        assert_band(&p);
    }

    #[test]
    fn a_path_that_starts_inside_snow_rising_in_front_of_the_lip_lands_nowhere_behind_it() {
        // Surveyed from the lip: a rise of `rise` m over 4 m, 2 m flat, then
        // 30° down. The oracle is the parabola (Eq. 13) through each station,
        // sampled every mm against the survey: a station is landed only if
        // that path is above the snow from the lip to it. Rising 2 m (26.6°,
        // steeper than the 20° takeoff) every path starts inside the rise and
        // none may land (a helper found landings 8 m behind it, EFH 0.14 m);
        // rising 0.5 m (7°) the paths clear it and the stations past it land.
        for (rise, some_land) in [(2.0, false), (0.5, true)] {
            let mut pts = vec![(0.0, 0.0), (4.0, rise), (5.0, rise), (6.0, rise)];
            pts.extend(
                (1..=60).map(|i| 6.0 + 0.5 * i as f64).map(|x| (x, rise - (x - 6.0) * 30f64.to_radians().tan())),
            );
            let survey = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
            let to = survey.x_end_m();
            for c in [Conditions::drag_free(), Conditions::default()] {
                let p = survey_efh_profile(&survey, tt(), 0.0, &c, 0.2, to, &LandingOptions::default()).unwrap();
                let g = c.gravity_m_s2;
                for s in p.stations.iter().filter(|_| c.is_drag_free()) {
                    let Some(v) = impact::takeoff_speed_through_m_s(s.x_m, s.y_m, tt(), g) else {
                        assert!(s.efh_m.is_none(), "x = {}", s.x_m);
                        continue;
                    };
                    let (vx, vy) = (v * tt().cos(), v * tt().sin());
                    let clear = (1..(s.x_m * 1000.0) as usize).map(|i| i as f64 * 1e-3).all(|x| {
                        let t = x / vx;
                        vy * t - 0.5 * g * t * t > survey.height_m(x) - 1e-3
                    });
                    if !clear {
                        assert!(s.efh_m.is_none(), "rise {rise}, x = {}: landed through the snow", s.x_m);
                    } else if s.x_m > 8.0 {
                        assert!(s.efh_m.is_some(), "rise {rise}, x = {}: {:?}", s.x_m, s.reason);
                    }
                }
                let landed = p.stations.iter().filter(|s| s.efh_m.is_some()).count();
                assert_eq!(landed > 50, some_land, "rise {rise}, drag-free {}: {landed} landed", c.is_drag_free());
            }
        }
    }

    #[test]
    fn onto_lip_lowers_a_survey_within_its_error_and_refuses_one_above_it() {
        let line = |y0: f64| PiecewiseBuilder::new(0.0, y0, -0.5).line_to_x(20.0).build().unwrap();
        let o = OntoLip::new(line(0.002), 0.03).unwrap();
        assert_eq!(o.lowered_m(), 0.002);
        assert_eq!(o.height_m(0.0), 0.0);
        // Tapered: half the excess halfway, none from LIP_TAPER_M on.
        assert!((o.height_m(0.25) - (line(0.002).height_m(0.25) - 0.001)).abs() < 1e-15);
        for x in [LIP_TAPER_M, 1.0, 10.0] {
            assert_eq!(o.height_m(x), line(0.002).height_m(x));
        }
        assert_eq!(OntoLip::new(line(-0.1), 0.03).unwrap().lowered_m(), 0.0);
        assert!(matches!(OntoLip::new(line(0.05), 0.03), Err(Error::LipInsideLandingSurface { .. })));
    }

    #[test]
    fn step_up_landing_above_the_lip() {
        // The landing starts 6 m out, 1 m above the lip, and falls at 1:10
        // to 20 m. A station is reached exactly when the parabola through it
        // (Eq. 13) clears the face, i.e. is above 1 m at x = 6; there the
        // EFH is Eq. 14 of the line to 1e-9 m; elsewhere it is shadowed.
        let line = |x: f64| (1.0 - 0.1 * (x - 6.0), -0.1);
        let pts: Vec<(f64, f64)> = (0..=14).map(|i| 6.0 + i as f64).map(|x| (x, line(x).0)).collect();
        let (_, p) = analyse(&pts, 6.5);
        let mut landed = 0;
        for s in &p.stations {
            let v = impact::takeoff_speed_through_m_s(s.x_m, s.y_m, tt(), 9.81).unwrap();
            let at_face = 6.0 * tt().tan() - 9.81 * 36.0 / (2.0 * (v * tt().cos()).powi(2));
            if at_face > 1.0 + 1e-6 {
                let e = s.efh_m.unwrap_or_else(|| panic!("x = {}: {:?}", s.x_m, s.reason));
                assert!((e - eq14(s.x_m, &line)).abs() < 1e-9, "x = {}", s.x_m);
                landed += 1;
            } else if at_face < 1.0 - 1e-6 {
                assert_eq!(s.reason, Some(StationIssue::ShadowedByUpstreamSurface), "x = {}", s.x_m);
            }
        }
        assert!(landed > p.stations.len() / 2, "{landed} of {}", p.stations.len());
        // A station above the ramp line (a wall at 12 m rising to 8 m) is
        // unreachable with a reason, not an error; stations behind it are
        // shadowed.
        let wall: Vec<(f64, f64)> =
            (0..=14).map(|i| 6.0 + i as f64).map(|x| (x, if x < 12.0 { line(x).0 } else { 8.0 })).collect();
        let (_, p) = analyse(&wall, 6.5);
        let at = |x: f64| p.stations.iter().find(|s| (s.x_m - x).abs() < 1e-9).unwrap();
        assert_eq!(at(14.1).reason, Some(StationIssue::Unreachable), "{:?}", at(14.1));
        assert!(at(14.1).efh_m.is_none() && at(14.1).efh_low_m.is_none());
        let landed_before = p.stations.iter().filter(|s| s.x_m < 11.0 && s.efh_m.is_some()).count();
        assert!(landed_before > 5, "{landed_before}");
    }

    #[test]
    fn rounded_lip_rising_after_the_takeoff_point() {
        // From the lip the snow keeps rising at 10° (below the 20° takeoff)
        // on a convex arc of radius 1 m, peaks 1.5 cm above the lip, and
        // runs into a straight landing tangent to it at x = 1 (−39.5°).
        // Surveyed every 0.1 m. No refusal; beyond 2 m the EFH is Eq. 14
        // within 1 cm (the spline rounds the arc-to-line joint over a few
        // points).
        let s0 = 10f64.to_radians().tan();
        let exact = move |x: f64| {
            if x <= 1.0 {
                (s0 * x - 0.5 * x * x, s0 - x)
            } else {
                (s0 - 0.5 + (s0 - 1.0) * (x - 1.0), s0 - 1.0)
            }
        };
        let pts: Vec<(f64, f64)> = (0..=200).map(|i| 0.1 * i as f64).map(|x| (x, exact(x).0)).collect();
        assert!(pts.iter().any(|p| p.1 > 0.01));
        let (_, p) = analyse(&pts, 0.2);
        for s in p.stations.iter().filter(|s| s.x_m >= 2.0) {
            let e = s.efh_m.unwrap_or_else(|| panic!("x = {}: {:?}", s.x_m, s.reason));
            assert!((e - eq14(s.x_m, &exact)).abs() < 0.01, "x = {}: {e} vs {}", s.x_m, eq14(s.x_m, &exact));
        }
        assert_band(&p);
        // A landing that starts exactly at the lip, flat for 1 m: no refusal.
        let flat: Vec<(f64, f64)> =
            (0..=100).map(|i| 0.1 * i as f64).map(|x| (x, if x < 1.0 { 0.0 } else { 1.0 - x })).collect();
        let (_, p) = analyse(&flat, 0.2);
        // Paths reaching x < 2.75 m on the 45° part meet the flat first.
        assert!(p.stations.iter().filter(|s| s.x_m > 2.9).all(|s| s.efh_m.is_some()));
    }

    #[test]
    fn dense_survey_with_one_centimetre_noise() {
        // The smooth landing every 0.1 m with ±1 cm uniform noise: the
        // surface passes within 1 cm of every point; beyond 1 m from the
        // ends the EFH is Eq. 14 of the exact landing within what a 0.5°
        // error in the surface angle makes of it (the representation's slope
        // accuracy on such noise, see `measured`: Eq. 14's sensitivity
        // 2 EFH / tan(θ_L − θ_J) reaches 25 m/rad far down this landing),
        // plus 1 cm; and the exact value lies within 1 cm of the band.
        for seed in 1..=5u64 {
            let mut rng = Rng::new(seed);
            let pts: Vec<(f64, f64)> =
                (0..=300).map(|i| 0.1 * i as f64).map(|x| (x, smooth(x).0 + 0.01 * rng.unit())).collect();
            let (survey, p) = analyse(&pts, 1.0);
            assert!(survey.report().max_residual_m <= 0.01 + 1e-12, "{:?}", survey.report());
            let (mut worst, mut worst_width) = (0.0_f64, 0.0_f64);
            for s in p.stations.iter().filter(|s| s.x_m < 29.0) {
                let e = s.efh_m.unwrap_or_else(|| panic!("x = {}: {:?}", s.x_m, s.reason));
                let exact = eq14(s.x_m, &smooth);
                worst = worst.max((e - exact).abs());
                // Eq. 14's sensitivity to the surface angle here, m/rad.
                let (y, slope) = smooth(s.x_m);
                let d = 1e-4;
                let tilt = |a: f64| impact::efh_eq14_m(s.x_m, y, (slope.atan() + a).tan(), tt()).unwrap();
                let sens = (tilt(d) - tilt(-d)).abs() / (2.0 * d);
                worst_width = worst_width.max(s.efh_high_m.unwrap() - s.efh_low_m.unwrap());
                assert!(
                    (e - exact).abs() < 0.01 + sens * 0.5f64.to_radians(),
                    "seed {seed} x = {}: {e} vs {exact}",
                    s.x_m
                );
                assert!(
                    s.efh_low_m.unwrap() <= exact + 0.01 && exact <= s.efh_high_m.unwrap() + 0.01,
                    "seed {seed} x = {}: {exact} outside {:?} … {:?}",
                    s.x_m,
                    s.efh_low_m,
                    s.efh_high_m
                );
            }
            println!(
                "seed {seed}: worst |EFH − Eq. 14| {worst:.4} m, widest band {worst_width:.3} m, bandwidth {:.2} m",
                survey.report().smoothing.bandwidth_m
            );
            assert_band(&p);
        }
    }

    /// An inclinometer survey of a dirt jump: 4 m of ramp steepening from 0°
    /// to 20° (angle linear in distance), the lip, a rounded top falling
    /// from 20° to −35° over 2 m, then 12 m at −35°. Readings every
    /// `step_m`; the angle is linear between readings, which the arc
    /// integration of [`inclinometer_to_xy`] follows exactly.
    fn dirt_jump(step_m: f64) -> (Vec<f64>, Vec<f64>) {
        let angle = |s: f64| {
            if s <= 4.0 {
                5.0 * s
            } else if s <= 6.0 {
                20.0 - 27.5 * (s - 4.0)
            } else {
                -35.0
            }
        };
        let n = (18.0 / step_m).round() as usize;
        let d: Vec<f64> = (0..=n).map(|i| i as f64 * step_m).collect();
        let a = d.iter().map(|&s| angle(s)).collect();
        (d, a)
    }

    #[test]
    fn inclinometer_dirt_jump_with_the_lip_inside_the_survey() {
        // Readings every 0.5 m; the lip is reading 9 (s = 4 m), not the
        // first. Shifted so the lip is the origin, the part after it is the
        // landing; the exact geometry is the same integration on 1 mm
        // readings. Slow riders follow the convex top (their stations are
        // shadowed on both); from 4 m on the EFH is Eq. 14 within 1 cm.
        let (d, a) = dirt_jump(0.5);
        let lip_row = 9;
        assert_eq!(d[lip_row - 1], 4.0);
        let xy = inclinometer_to_xy(&d, &a, (0.0, 0.0)).unwrap();
        let lip = xy[lip_row - 1];
        let landing: Vec<(f64, f64)> = xy[lip_row - 1..].iter().map(|p| (p.0 - lip.0, p.1 - lip.1)).collect();
        let takeoff = a[lip_row - 1];
        assert_eq!(takeoff, TT_DEG);
        let (fd, fa) = dirt_jump(0.001);
        let fine = inclinometer_to_xy(&fd, &fa, (0.0, 0.0)).unwrap();
        let fine: Vec<(f64, f64, f64)> = fine
            .iter()
            .zip(&fa)
            .filter(|(p, _)| p.0 >= lip.0 - 1e-9)
            .map(|(p, ang)| (p.0 - lip.0, p.1 - lip.1, ang.to_radians().tan()))
            .collect();
        let exact = |x: f64| {
            let i = fine.partition_point(|p| p.0 < x).clamp(1, fine.len() - 1);
            let (p, q) = (fine[i - 1], fine[i]);
            let t = (x - p.0) / (q.0 - p.0);
            (p.1 + t * (q.1 - p.1), p.2 + t * (q.2 - p.2))
        };
        let (_, p) = analyse(&landing, 0.2);
        for s in p.stations.iter().filter(|s| s.x_m >= 4.0) {
            let e = s.efh_m.unwrap_or_else(|| panic!("x = {}: {:?}", s.x_m, s.reason));
            assert!((e - eq14(s.x_m, &exact)).abs() < 0.01, "x = {}: {e} vs {}", s.x_m, eq14(s.x_m, &exact));
        }
        assert_band(&p);
    }

    #[test]
    fn rotated_into_easting_northing_elevation_gives_the_same_efh() {
        // The dense noisy landing rotated onto a 137° azimuth at
        // (512 300 E, 4 620 100 N, 2 140 m), with ±3 cm of cross-track
        // scatter: projected onto the fitted centre line it gives the x,y
        // survey's EFH to 1 cm at every station.
        let mut rng = Rng(11);
        let pts: Vec<(f64, f64)> =
            (0..=300).map(|i| 0.1 * i as f64).map(|x| (x, smooth(x).0 + 0.01 * rng.unit())).collect();
        let az = 137f64.to_radians();
        let (e0, n0, z0) = (512_300.0, 4_620_100.0, 2140.0);
        let enz: Vec<(f64, f64, f64)> = pts
            .iter()
            .map(|&(x, y)| {
                let c = 0.03 * rng.unit();
                (e0 + x * az.sin() - c * az.cos(), n0 + x * az.cos() + c * az.sin(), z0 + y)
            })
            .collect();
        let proj = project_enz(&enz, None, Some((e0, n0))).unwrap();
        assert!((proj.azimuth_rad.to_degrees() - 137.0).abs() < 0.05, "{}", proj.azimuth_rad);
        assert!(proj.cross_track_max_m < 0.031 && proj.cross_track_rms_m > 0.01, "{proj:?}");
        let projected: Vec<(f64, f64)> = proj.points_m.iter().map(|&(x, z)| (x, z - z0)).collect();
        let (_, a) = analyse(&pts, 1.0);
        let (_, b) = analyse(&projected, 1.0);
        assert_eq!(a.stations.len(), b.stations.len());
        for (s, t) in a.stations.iter().zip(&b.stations) {
            assert!(
                (s.efh_m.unwrap() - t.efh_m.unwrap()).abs() < 0.01,
                "x = {}: {:?} vs {:?}",
                s.x_m,
                s.efh_m,
                t.efh_m
            );
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]
        #[test]
        fn bands_contain_efh_and_the_surface_honours_every_point(
            steps in prop::collection::vec((0.05f64..6.0, -0.8f64..0.1), 3..40),
            sigma in 0.002f64..0.05,
        ) {
            // A random descending landing from 0.5 m past the lip.
            let mut pts = Vec::with_capacity(steps.len());
            let (mut x, mut y) = (0.5, -1.0);
            for (dx, slope) in &steps {
                pts.push((x, y));
                x += dx;
                y += slope * dx;
            }
            let options = SmoothingOptions { survey_sigma_m: sigma, bandwidth_m: None };
            let survey = MeasuredProfile::fit(&pts, &options).unwrap();
            for &(px, py) in &pts {
                prop_assert!((survey.height_m(px) - py).abs() <= sigma * (1.0 + 1e-9),
                    "misses ({px}, {py}) by {}", (survey.height_m(px) - py).abs());
            }
            let o = LandingOptions { spacing_m: 0.5, ..LandingOptions::default() };
            let to = survey.x_end_m();
            if let Ok(p) = survey_efh_profile(&survey, 0.35, 0.0, &Conditions::drag_free(), 0.5, to, &o) {
                for s in &p.stations {
                    if let Some(e) = s.efh_m {
                        prop_assert!(s.efh_low_m.unwrap() <= e && e <= s.efh_high_m.unwrap());
                    } else {
                        prop_assert!(s.efh_low_m.is_none() && s.reason.is_some());
                    }
                }
            }
        }
    }
}
