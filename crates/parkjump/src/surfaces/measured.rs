//! Measured profiles: a surveyed y(x) turned into a surface that honours the
//! survey, with height, slope and curvature from one representation.
//!
//! # What the representation promises
//!
//! 1. **It passes within the survey's error of every surveyed station**
//!    ([`SmoothingOptions::survey_sigma_m`], default 1 cm, read as the bound
//!    on each point's error: the true surface is one of the surfaces that
//!    pass within it, so ours is too). Points at one x are one station at
//!    their mean.
//! 2. **Dense noisy surveys are smoothed, by an amount chosen from the
//!    data**; **sparse surveys are interpolated**. Both come from one
//!    method: a weighted cubic smoothing spline (Reinsch 1967) whose penalty
//!    is chosen by generalised cross-validation (GCV, Craven & Wahba 1979).
//!    GCV needs no noise level: on points every 0.1 m with ±1 cm noise it
//!    picks an equivalent smoothing bandwidth of about a metre; on exact
//!    points, or points metres apart, the best prediction is the points
//!    themselves and it picks (nearly) interpolation. The chosen bandwidth,
//!    the noise estimate and the residuals are reported ([`SurveyReport`]).
//! 3. **No bump or dip the points do not show.** Wherever the spline on an
//!    interval between two stations would leave the range of its two end
//!    values by more than the survey error (the classic overshoot of an
//!    interpolating spline across a gap), the slopes at both ends are
//!    replaced by Steffen's (1990) monotone slopes, which keep that cubic
//!    within its end values; neighbouring intervals are re-checked.
//! 4. **Slope and curvature come from the same piecewise cubic** as the
//!    height: y, y′ and y″ are those of one cubic Hermite per interval
//!    (C² where the spline is kept, C¹ at a node whose slope was limited;
//!    such nodes are [`Profile::breakpoints_m`]).
//! 5. **Cost linear in the number of points.** The spline is one
//!    pentadiagonal factorisation; GCV reuses it for the trace of the
//!    influence matrix (Hutchinson & de Hoog 1985). The spline has at most
//!    [`MAX_NODES`] nodes (bin means on denser surveys), so GCV and every
//!    refit cost the same whatever the survey; each honour-the-points pass
//!    checks every station once (a binary search among the nodes).
//!    Evaluation is a binary search and one cubic.
//!
//! The honour-the-points step: after the GCV fit, every station the spline
//! misses by more than the survey error gets a larger weight and the spline
//! is refitted, at most [`MAX_REWEIGHT_PASSES`] times; if that does not
//! converge, the spline interpolates the stations (and the report says so).
//! A survey of more than [`MAX_NODES`] stations is represented on bin means
//! (the decimation the scale requires); every station is still checked, and
//! where a bin's own points spread over more than twice the survey error
//! (scan noise at the error bound) the best refit is kept and the report's
//! `max_residual_m` and `farthest_points` say by how much it misses.
//!
//! # Why not the local quadratic used before
//!
//! A windowed local quadratic needs several points per window: on a 4-point
//! survey the window becomes the whole survey and the surface passes a metre
//! from the points; across a 10 m hole it bulges; and its cost grows with the
//! points per window. Interpolating splines amplify noise (a spline through
//! points every 0.1 m with ±1 cm noise has curvature noise of the order of
//! 0.01 m / (0.1 m)² = 1 /m); the smoothing spline with a data-chosen penalty and the
//! honour/overshoot constraints keeps the good half of each.
//!
//! Accuracy, measured (tests below): a 10 m radius surveyed every 0.1 m with
//! ±1 cm noise gives slope within 0.4° and curvature within about 20 %
//! (the local quadratic reached 5 % in curvature with a ±2.5 m window, but
//! failed the sparse and gapped surveys above; a cubic smoothing spline's
//! bias shrinks curvature like b⁴ y⁗, so its curvature is its weak part: in
//! the normal force of a slide, 20 % of κv² with μ = 0.04 changes the
//! friction deceleration by well under 0.1 m/s²). Exact points are
//! interpolated: 0.15 % in curvature on the same circle.
//!
//! [`inclinometer_to_xy`] converts a survey taken as (distance along the
//! surface, surface angle) into (x, y) points for [`MeasuredProfile::fit`];
//! [`project_enz`] projects 3-D (easting, northing, elevation) points onto
//! the jump's centre line.
//!
//! Conventions (`conventions.md`): x horizontal, positive downhill; y up; SI
//! metres. Curvature κ = y″/(1+y′²)^{3/2}, positive concave up.

use super::spline::{hermite, overshoot, smoothing_spline, steffen_slopes};
use super::{Profile, SurfacePoint};
use crate::error::{finite, positive, Error, Result};
use serde::{Deserialize, Serialize};

/// Survey points whose x differ by at most this much are one station, m.
/// Far below any survey resolution (mm), far above f64 rounding of survey
/// coordinates (≈1e-10 m at 1 km).
pub const DUPLICATE_X_TOL_M: f64 = 1e-9;

/// Perpendicular scatter (relative to the points' spread) below which
/// [`MeasuredProfile::fit_circle_radius_m`] calls points collinear: 1e-12 is
/// a few thousand f64 roundings, i.e. a radius more than ≈1e11 chords.
const COLLINEAR_REL_TOL: f64 = 1e-12;

/// Steepest survey angle accepted by [`inclinometer_to_xy`], degrees: at 89°
/// x still advances by 1.7 % of the distance; beyond, y(x) is meaningless.
pub const MAX_SURVEY_ANGLE_DEG: f64 = 89.0;

/// Most stations the GCV search works on; larger surveys are searched on an
/// even subset. 20 000 stations keep the search (≈40 fits) under ≈0.1 s,
/// and a survey that dense has hundreds of points per smoothing bandwidth in
/// the subset too, so the chosen bandwidth does not depend on the subset.
pub const GCV_MAX_STATIONS: usize = 20_000;

/// Most refits that raise the weights of stations the spline misses by more
/// than the survey error. Each pass at least doubles those weights; 40
/// passes is a factor 10¹² (an interpolation in all but name).
pub const MAX_REWEIGHT_PASSES: usize = 40;

/// Most nodes of the representation. A survey with more stations is
/// represented on the means of bins of equal count (the first and last
/// station kept as nodes), and every station is still checked against the
/// survey error: 20 000 nodes over a 100 m landing are 5 mm apart, far finer
/// than any smoothing bandwidth (tens of centimetres), and they keep the
/// penalised system well conditioned ((b/Δ)⁴ stays below ≈10¹⁰) where a
/// laser scan's 0.1 mm spacing would not.
pub const MAX_NODES: usize = 20_000;

/// Refits without fewer violating nodes after which the honour-the-points
/// step stops: on a binned survey whose bins spread over more than twice the
/// survey error no weight can help, and 5 passes are ≈0.2 s on 10⁶ points.
const REWEIGHT_STALL_PASSES: usize = 5;

/// A node the surface misses by more than σ has its weight raised to aim
/// this far inside the bound (0.8 σ), so that the next refit is unlikely to
/// land just outside it again.
const REWEIGHT_AIM_SIGMAS: f64 = 0.8;
/// Least factor a missed node's weight grows by per refit (doubling), so
/// that a node just outside σ still moves the fit.
const REWEIGHT_MIN_FACTOR: f64 = 2.0;

/// Points listed in [`SurveyReport::farthest_points`].
pub const FARTHEST_POINTS: usize = 5;

/// Bandwidths searched by GCV, as multiples of the median station spacing:
/// from 1/20 of a spacing (interpolation, in effect) to 300 spacings (the
/// penalised system's condition number grows like (b/Δ)⁴: at 300 it is
/// ≈10¹⁰, leaving six digits in the fit).
const BANDWIDTH_RANGE_SPACINGS: (f64, f64) = (0.05, 300.0);

/// Grid points of the coarse GCV scan (log-spaced over the range), before a
/// golden-section refinement around the best.
const GCV_GRID: usize = 24;

/// Golden-section steps refining the GCV minimum: the bracket shrinks by
/// 0.618 per step, 20 steps leave ≈1e-4 of the grid cell in log b.
const GCV_REFINE_STEPS: usize = 20;

/// Stations within this many bandwidths of either end are left out of the
/// GCV score (see [`gcv_bandwidth`]): the natural spline's end bias decays
/// like e^{−d/(√2 b)}, to 12 % at 3 b.
const END_BANDWIDTHS: f64 = 3.0;

/// A survey with at least this many stations whose noise would tilt the
/// chord between neighbours by more than [`DENSE_CHORD_SLOPE_NOISE`] is
/// "dense and noisy": its bandwidth is at least
/// [`DENSE_MIN_BANDWIDTH_SPACINGS`] spacings. Measured on a 10 m radius
/// surveyed every 0.1 m with ±1 cm noise (tests): GCV alone picks 0.23–0.37 m
/// and the worst slope error ranges 0.3–0.8°; from 0.4 m up it stays below
/// 0.5° (curvature ≈15 %).
const DENSE_MIN_STATIONS: usize = 30;
/// See [`DENSE_MIN_STATIONS`]: 0.5° of chord slope noise, √2 σ̂ / Δ.
const DENSE_CHORD_SLOPE_NOISE: f64 = 0.0087;
/// See [`DENSE_MIN_STATIONS`].
const DENSE_MIN_BANDWIDTH_SPACINGS: f64 = 4.0;

/// Normal-consistency factor of the median absolute deviation (1/Φ⁻¹(3/4)).
const MAD_TO_SIGMA: f64 = 1.482_6;

/// How a measured profile is represented.
///
/// # Default
///
/// `survey_sigma_m = 0.01` (1 cm: a tape and level, a total station or an
/// RTK GNSS rover all measure heights to about that), `bandwidth_m = None`
/// (chosen by GCV).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SmoothingOptions {
    /// The survey's error bound, m (> 0): the surface passes within this of
    /// every surveyed station. Also the largest bump or dip between two
    /// stations that the representation may show beyond their heights.
    pub survey_sigma_m: f64,
    /// Smoothing bandwidth, m (> 0), instead of the one GCV picks: the
    /// width of the smoothing spline's equivalent kernel, b = (α/(w ρ))^{1/4}
    /// for penalty α and ρ stations per metre. A station is still honoured
    /// to `survey_sigma_m`.
    pub bandwidth_m: Option<f64>,
}

impl Default for SmoothingOptions {
    /// 1 cm survey error, bandwidth chosen from the data.
    fn default() -> Self {
        Self { survey_sigma_m: 0.01, bandwidth_m: None }
    }
}

impl SmoothingOptions {
    /// Checks the options.
    ///
    /// # Errors
    /// `survey_sigma_m` or `bandwidth_m` not finite or not > 0.
    pub fn validate(&self) -> Result<()> {
        positive("survey_sigma_m", self.survey_sigma_m)?;
        if let Some(b) = self.bandwidth_m {
            positive("bandwidth_m", b)?;
        }
        Ok(())
    }
}

/// How the spline's penalty was set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SmoothingChoice {
    /// By generalised cross-validation on the data.
    Gcv,
    /// Given ([`SmoothingOptions::bandwidth_m`]).
    Given,
    /// None: the stations are interpolated (two stations, or the
    /// honour-the-points refits did not converge).
    Interpolated,
}

/// The smoothing a profile was built with.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SmoothingUsed {
    /// How the penalty was chosen.
    pub chosen_by: SmoothingChoice,
    /// Equivalent kernel bandwidth, m (0 when interpolated).
    pub bandwidth_m: f64,
    /// Nodes whose weight was raised so the surface passes within the
    /// survey error of their stations.
    pub reweighted_stations: usize,
    /// Nodes whose slope was replaced by Steffen's monotone slope to stop an
    /// overshoot between stations.
    pub shape_limited_nodes: usize,
    /// Nodes of the representation: the stations, or on a survey with more
    /// than [`MAX_NODES`] stations the means of bins of equal count.
    pub nodes: usize,
}

/// An interval of x without survey points, or the extent of a survey, m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Span {
    /// Start, m.
    pub from_x_m: f64,
    /// End, m.
    pub to_x_m: f64,
    /// `to_x_m − from_x_m`, m.
    pub length_m: f64,
}

impl Span {
    fn new(from_x_m: f64, to_x_m: f64) -> Self {
        Self { from_x_m, to_x_m, length_m: to_x_m - from_x_m }
    }
}

/// A surveyed point and how far the surface passes from it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PointResidual {
    /// 1-based position of the point in the input (map it to a file row).
    pub point: usize,
    /// The point, m.
    pub x_m: f64,
    /// The point, m.
    pub y_m: f64,
    /// Surface height at `x_m`, m.
    pub surface_y_m: f64,
    /// `y_m − surface_y_m`, m.
    pub residual_m: f64,
}

/// What the survey is and how it was represented.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SurveyReport {
    /// Input points.
    pub points: usize,
    /// Distinct stations (points at one x merged).
    pub stations: usize,
    /// Median distance between neighbouring stations, m.
    pub median_spacing_m: f64,
    /// The longest interval without a station.
    pub largest_gap: Span,
    /// Noise of the heights estimated from the data, m: a robust (median)
    /// estimate from third differences of neighbouring
    /// stations (zero on any quadratic; the idea of Gasser, Sroka &
    /// Jennen-Steinmetz 1986 one order higher). On sparse surveys it also
    /// measures the shape between the points and is then an upper bound.
    pub estimated_noise_m: f64,
    /// The survey error the surface honours, m.
    pub survey_sigma_m: f64,
    /// The smoothing.
    pub smoothing: SmoothingUsed,
    /// Root mean square of the point residuals, m.
    pub residual_rms_m: f64,
    /// Largest |residual| over the points, m.
    pub max_residual_m: f64,
    /// The points the surface passes farthest from, largest first (at most
    /// [`FARTHEST_POINTS`]).
    pub farthest_points: Vec<PointResidual>,
    /// The x the survey covers.
    pub extent: Span,
    /// Of the stations where several points share one x, the one whose
    /// heights differ most (`None`: no x repeats). Its points are merged to
    /// their mean: a height over x cannot hold a vertical face, so a step
    /// surveyed as its top and foot at one x becomes a point halfway up.
    pub widest_duplicate: Option<DuplicateSpread>,
}

/// Points at one x and how far apart their heights are.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DuplicateSpread {
    /// The x, m.
    pub x_m: f64,
    /// 1-based position in the input of the first of the points.
    pub first_point: usize,
    /// How many points share the x.
    pub points: usize,
    /// Highest less lowest of their heights, m.
    pub spread_m: f64,
    /// Their mean height (the station's), m.
    pub mean_y_m: f64,
}

impl DuplicateSpread {
    /// True when the heights differ by more than surveys with error
    /// `survey_sigma_m` explain: 3 standard deviations of the difference of
    /// two independent readings, 3 √2 σ (two re-shots of one point 1 cm
    /// apart by a 1 cm survey are not worth a word; a 0.5 m step is).
    pub fn exceeds(&self, survey_sigma_m: f64) -> bool {
        self.spread_m > 3.0 * std::f64::consts::SQRT_2 * survey_sigma_m
    }
}

/// Which surface between the stations [`MeasuredProfile::variant`] returns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// The representation itself.
    Surface,
    /// Straight lines between the node heights.
    Chord,
    /// Steffen's monotone cubic through the node heights (no extremum
    /// between nodes).
    Monotone,
    /// Between two nodes, the tangent lines of the representation at both
    /// ends, up to where they meet (the chord where they do not meet
    /// between the nodes). With the chord it brackets every surface that
    /// bends one way only between the nodes and leaves and arrives with the
    /// surveyed slopes: the extreme shapes a gap can hide.
    Corner,
}

/// How the surface runs between two nodes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Lines {
    /// The cubic Hermite (the representation, or the monotone variant).
    Cubic,
    /// The chord.
    Chord,
    /// The end tangents up to their intersection.
    Corner,
}

/// A surface measured as (x, y) points, represented as a piecewise cubic
/// that honours the points (see the module docs).
///
/// Outside the stations the profile continues along the tangent line at the
/// nearer end, with zero curvature.
///
/// # Example
/// ```
/// use parkjump::surfaces::measured::{MeasuredProfile, SmoothingOptions};
/// use parkjump::surfaces::Profile;
/// // Four points of a straight 30° landing, 7 to 20 m apart.
/// let t = -(30f64.to_radians().tan());
/// let points: Vec<(f64, f64)> = [0.0, 7.0, 20.0, 30.0].iter().map(|&x| (x, t * x)).collect();
/// let profile = MeasuredProfile::fit(&points, &SmoothingOptions::default()).unwrap();
/// assert!((profile.slope(12.0) - t).abs() < 1e-9);
/// assert!((profile.height_m(12.0) - 12.0 * t).abs() < 1e-9);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredProfile {
    /// Distinct station x, ascending, m.
    stations_m: Vec<f64>,
    /// Station mean y, m.
    raw_y_m: Vec<f64>,
    /// Node x of the representation, m: the stations, or bin means of them
    /// on a survey with more than [`MAX_NODES`] stations (first and last
    /// station kept).
    node_x_m: Vec<f64>,
    /// Node heights of the representation, m (within the survey error of `raw_y_m`).
    node_y_m: Vec<f64>,
    /// Node slopes.
    node_slope: Vec<f64>,
    /// Straight lines (or corners) between nodes instead of cubics.
    lines: Lines,
    /// Interior nodes where y″ may jump, m.
    breaks_m: Vec<f64>,
    options: SmoothingOptions,
    report: SurveyReport,
}

impl MeasuredProfile {
    /// Represents surveyed points as a surface.
    ///
    /// `points_m` are (x, y) in metres, x not decreasing. Spacing may be
    /// irregular. Points whose x are equal (within [`DUPLICATE_X_TOL_M`]) are
    /// merged into one station at the first of their x with the mean of their
    /// y (and a weight of their number); a vertical step in a survey (two y
    /// at one x) thus becomes one station at the mid height.
    ///
    /// # Errors
    /// - [`Error::InvalidProfile`] naming the 1-based row of a non-finite x
    ///   or y, or when the spline cannot be computed (values so large they
    ///   overflow);
    /// - [`Error::XDecreasing`] with the 1-based row of the first point whose
    ///   x is less than the previous point's (by more than
    ///   [`DUPLICATE_X_TOL_M`]);
    /// - [`Error::TooFewPoints`] with fewer than 2 distinct stations;
    /// - [`Error::NotFinite`] / [`Error::OutOfRange`] for invalid `options`.
    pub fn fit(points_m: &[(f64, f64)], options: &SmoothingOptions) -> Result<Self> {
        options.validate()?;
        let (merged, widest_duplicate) = merge_stations(points_m)?;
        let n = merged.x.len();
        if n < 2 {
            return Err(Error::TooFewPoints { needed: 2, got: n });
        }
        let mut spacings: Vec<f64> = merged.x.windows(2).map(|p| p[1] - p[0]).collect();
        let (gap_at, _) = spacings.iter().enumerate().fold((0, 0.0), |b, (i, &h)| if h > b.1 { (i, h) } else { b });
        let largest_gap = Span::new(merged.x[gap_at], merged.x[gap_at + 1]);
        let median_spacing_m = median(&mut spacings);
        let noise = noise_estimate(&merged.x, &merged.y);
        // The nodes: the stations, or on a very dense survey their means over
        // bins of equal count (see MAX_NODES).
        let (nodes, bin_of) = bin_stations(&merged, MAX_NODES);
        let x = &nodes.x;
        let nn = x.len();
        let mut node_spacings: Vec<f64> = x.windows(2).map(|p| p[1] - p[0]).collect();
        let node_spacing_m = median(&mut node_spacings);
        let sigma = options.survey_sigma_m;
        let (choice, bandwidth_m) = choose_bandwidth(&nodes, node_spacing_m, noise, median_spacing_m, options);
        let honoured = match choice {
            SmoothingChoice::Interpolated => None,
            _ => honour_stations(&merged, &nodes, &bin_of, bandwidth_m.powi(4) / node_spacing_m, sigma)?,
        };
        let (choice, bandwidth_m, fit, reweighted) = match honoured {
            Some((fit, reweighted)) => (choice, bandwidth_m, fit, reweighted),
            None => (SmoothingChoice::Interpolated, 0.0, fit_spline(&nodes, 0.0)?, vec![false; nn]),
        };
        let node_y_m = fit.values;
        let mut node_slope = fit.slopes;
        let limited = limit_overshoot(x, &node_y_m, &mut node_slope, sigma);
        let breaks_m: Vec<f64> =
            limited.iter().enumerate().filter(|&(i, &l)| l && i > 0 && i + 1 < nn).map(|(i, _)| x[i]).collect();
        let smoothing = SmoothingUsed {
            chosen_by: choice,
            bandwidth_m,
            reweighted_stations: reweighted.iter().filter(|&&r| r).count(),
            shape_limited_nodes: limited.iter().filter(|&&l| l).count(),
            nodes: nn,
        };
        let residuals = Residuals::of(points_m, |at| {
            super::with_end_tangents(at, x[0], x[nn - 1], |at| {
                cubic_piece(x, &node_y_m, &node_slope, piece_index(x, at), at)
            })
            .y_m
        });
        let extent = Span::new(merged.x[0], merged.x[n - 1]);
        Ok(Self {
            stations_m: merged.x,
            raw_y_m: merged.y,
            node_x_m: nodes.x,
            node_y_m,
            node_slope,
            lines: Lines::Cubic,
            breaks_m,
            options: *options,
            report: SurveyReport {
                points: points_m.len(),
                stations: n,
                median_spacing_m,
                largest_gap,
                estimated_noise_m: noise,
                survey_sigma_m: sigma,
                smoothing,
                residual_rms_m: residuals.rms_m,
                max_residual_m: residuals.max_m,
                farthest_points: residuals.farthest,
                extent,
                widest_duplicate,
            },
        })
    }

    /// Distinct station x, ascending, m.
    pub fn stations_m(&self) -> &[f64] {
        &self.stations_m
    }

    /// The merged stations as (x, mean surveyed y), m.
    pub fn raw_points_m(&self) -> Vec<(f64, f64)> {
        self.stations_m.iter().copied().zip(self.raw_y_m.iter().copied()).collect()
    }

    /// The options the profile was built with.
    pub fn options(&self) -> &SmoothingOptions {
        &self.options
    }

    /// The survey report: spacing, gaps, noise, smoothing, residuals.
    pub fn report(&self) -> &SurveyReport {
        &self.report
    }

    /// The same survey with another surface between the node heights (for
    /// the EFH band): see [`Shape`]. Nodes, report and options are kept.
    pub fn variant(&self, shape: Shape) -> Self {
        let mut v = self.clone();
        let interior = || self.node_x_m[1..self.node_x_m.len() - 1].to_vec();
        match shape {
            Shape::Surface => {}
            Shape::Chord => {
                v.lines = Lines::Chord;
                v.breaks_m = interior();
            }
            Shape::Corner => {
                v.lines = Lines::Corner;
                let mut b = interior();
                b.extend((0..self.node_x_m.len() - 1).filter_map(|i| self.corner_x(i)));
                b.sort_by(f64::total_cmp);
                v.breaks_m = b;
            }
            Shape::Monotone => {
                v.node_slope = steffen_slopes(&self.node_x_m, &self.node_y_m);
                v.breaks_m = interior();
            }
        }
        v
    }

    /// The surface moved up by `dy_m` (down if negative), m.
    pub fn shifted(&self, dy_m: f64) -> Self {
        let mut v = self.clone();
        v.node_y_m.iter_mut().for_each(|y| *y += dy_m);
        v.raw_y_m.iter_mut().for_each(|y| *y += dy_m);
        v
    }

    /// Horizontal distance from `x_m` to the nearest station, m.
    pub fn nearest_station_m(&self, x_m: f64) -> f64 {
        let s = &self.stations_m;
        let i = s.partition_point(|&v| v < x_m);
        let right = s.get(i).map_or(f64::INFINITY, |v| v - x_m);
        let left = i.checked_sub(1).map_or(f64::INFINITY, |j| x_m - s[j]);
        left.min(right)
    }

    /// Intervals between neighbouring stations longer than `min_length_m`
    /// that overlap `[from_x_m, to_x_m]`, in increasing x.
    pub fn gaps(&self, min_length_m: f64, from_x_m: f64, to_x_m: f64) -> Vec<Span> {
        self.stations_m
            .windows(2)
            .filter(|p| p[1] - p[0] > min_length_m && p[1] > from_x_m && p[0] < to_x_m)
            .map(|p| Span::new(p[0], p[1]))
            .collect()
    }

    /// Slope uncertainty of the surface at `x_m` from the estimated survey
    /// noise σ̂: the slope between two points one smoothing bandwidth b apart,
    /// each off by σ̂, √2 σ̂ / b, and never more than the chord's √2 σ̂ / h
    /// over the interval of length h around `x_m` (interpolated surveys).
    /// Conservative on purpose: the equivalent-kernel standard error,
    /// σ̂ √(∫K′²/(ρ b³)), is about a fifth of it, but misses the local
    /// bends of the honour-the-points refits and the smoothing bias, and the
    /// measured slope errors (0.35° on a 10 m radius with ±1 cm noise) are
    /// of this size.
    pub fn slope_noise(&self, x_m: f64) -> f64 {
        let s = &self.stations_m;
        let n = s.len();
        let i = s.partition_point(|&v| v <= x_m).saturating_sub(1).min(n - 2);
        let h = s[i + 1] - s[i];
        let b = self.report.smoothing.bandwidth_m;
        std::f64::consts::SQRT_2 * self.report.estimated_noise_m / b.max(h)
    }

    /// Signed radius of curvature, m, of the circle fitted by algebraic
    /// (Kåsa) least squares to the raw stations with `x0_m ≤ x ≤ x1_m`:
    /// positive when the points are concave up (centre above), negative when
    /// concave down. Used e.g. to fit the radius over the last stretch before
    /// a lip.
    ///
    /// Returns `f64::INFINITY` when the points are collinear (perpendicular
    /// scatter below 1e-12 of their spread). Noisy points on a nearly
    /// straight stretch give a large radius of either sign. Kåsa's fit is
    /// biased toward small radii when the noise is comparable to the arc's
    /// sagitta (chord²/8R); use a stretch whose sagitta is many times the
    /// survey noise.
    ///
    /// # Errors
    /// [`Error::NotFinite`] / [`Error::OutOfRange`] for bounds that are not
    /// finite or not increasing; [`Error::TooFewPoints`] when fewer than 3
    /// stations lie in the range.
    pub fn fit_circle_radius_m(&self, x0_m: f64, x1_m: f64) -> Result<f64> {
        finite("x0_m", x0_m)?;
        finite("x1_m", x1_m)?;
        if x1_m <= x0_m {
            return Err(Error::OutOfRange {
                field: "x1_m",
                value: x1_m,
                limit: format!("must be greater than x0_m = {x0_m} m"),
            });
        }
        let pts: Vec<(f64, f64)> = self.raw_points_m().into_iter().filter(|&(x, _)| x >= x0_m && x <= x1_m).collect();
        if pts.len() < 3 {
            return Err(Error::TooFewPoints { needed: 3, got: pts.len() });
        }
        kasa_signed_radius(&pts).ok_or_else(|| Error::InvalidProfile {
            reason: format!("the circle fit between x = {x0_m} m and {x1_m} m is degenerate"),
        })
    }

    /// Where the end tangents of interval `i` meet, if strictly inside it.
    fn corner_x(&self, i: usize) -> Option<f64> {
        let (x0, x1) = (self.node_x_m[i], self.node_x_m[i + 1]);
        let (y0, y1) = (self.node_y_m[i], self.node_y_m[i + 1]);
        let (m0, m1) = (self.node_slope[i], self.node_slope[i + 1]);
        let xc = (y1 - y0 - m1 * x1 + m0 * x0) / (m0 - m1);
        (xc.is_finite() && xc > x0 && xc < x1).then_some(xc)
    }

    /// Height, slope and curvature on interval `i` (stations i, i + 1).
    fn eval_piece(&self, i: usize, x_m: f64) -> SurfacePoint {
        let (x0, x1) = (self.node_x_m[i], self.node_x_m[i + 1]);
        let (y0, y1) = (self.node_y_m[i], self.node_y_m[i + 1]);
        let h = x1 - x0;
        let t = (x_m - x0) / h;
        let chord = || {
            let slope = (y1 - y0) / h;
            SurfacePoint { y_m: y0 + t * (y1 - y0), slope, curvature_per_m: 0.0 }
        };
        match self.lines {
            Lines::Cubic => cubic_piece(&self.node_x_m, &self.node_y_m, &self.node_slope, i, x_m),
            Lines::Chord => chord(),
            Lines::Corner => {
                let Some(xc) = self.corner_x(i) else { return chord() };
                let (xa, ya, m) =
                    if x_m < xc { (x0, y0, self.node_slope[i]) } else { (x1, y1, self.node_slope[i + 1]) };
                SurfacePoint { y_m: ya + m * (x_m - xa), slope: m, curvature_per_m: 0.0 }
            }
        }
    }
}

impl Profile for MeasuredProfile {
    fn x_start_m(&self) -> f64 {
        self.node_x_m[0]
    }

    fn x_end_m(&self) -> f64 {
        self.node_x_m[self.node_x_m.len() - 1]
    }

    fn eval(&self, x_m: f64) -> SurfacePoint {
        let n = self.node_x_m.len();
        super::with_end_tangents(x_m, self.node_x_m[0], self.node_x_m[n - 1], |x| {
            self.eval_piece(piece_index(&self.node_x_m, x), x)
        })
    }

    fn breakpoints_m(&self) -> Vec<f64> {
        self.breaks_m.clone()
    }

    /// The cubic of the interval holding `piece_x_m`, continued (the
    /// profile's value where it turns too steep).
    fn eval_continued(&self, piece_x_m: f64, x_m: f64) -> SurfacePoint {
        let n = self.node_x_m.len();
        if !(self.node_x_m[0]..=self.node_x_m[n - 1]).contains(&piece_x_m) {
            return self.eval(x_m);
        }
        super::continued_or(self.eval_piece(piece_index(&self.node_x_m, piece_x_m), x_m), || self.eval(x_m))
    }
}

/// κ = y″/(1+y′²)^{3/2}, 1/m.
fn curvature(slope: f64, d2_per_m: f64) -> f64 {
    let q = 1.0 + slope * slope;
    d2_per_m / (q * q.sqrt())
}

/// Median of a non-empty slice (reorders it).
fn median(v: &mut [f64]) -> f64 {
    let mid = v.len() / 2;
    let (_, m, _) = v.select_nth_unstable_by(mid, f64::total_cmp);
    *m
}

/// Robust noise estimate, m (see [`SurveyReport::estimated_noise_m`]): the
/// normalised third divided difference of each four neighbouring stations,
/// Σ cₖ yₖ / √(Σ cₖ²) with cₖ = 1/Πⱼ≠ₖ(xₖ − xⱼ), which is zero on any
/// quadratic (so a transition's curvature does not count as noise) and has
/// the noise's variance on white noise; then the normal-consistent median
/// absolute value. 0 with fewer than four stations.
fn noise_estimate(x: &[f64], y: &[f64]) -> f64 {
    if x.len() < 4 {
        return 0.0;
    }
    let mut r: Vec<f64> = (0..x.len() - 3)
        .map(|i| {
            let (mut num, mut den) = (0.0, 0.0);
            for k in i..i + 4 {
                let c: f64 = (i..i + 4).filter(|&j| j != k).map(|j| x[k] - x[j]).product::<f64>().recip();
                num += c * y[k];
                den += c * c;
            }
            (num / den.sqrt()).abs()
        })
        .collect();
    MAD_TO_SIGMA * median(&mut r)
}

/// The bandwidth, m, that minimises the GCV score of the weighted
/// smoothing spline, searched over [`BANDWIDTH_RANGE_SPACINGS`] on at most
/// [`GCV_MAX_STATIONS`] stations.
fn gcv_bandwidth(x: &[f64], y: &[f64], w: &[f64], spacing_m: f64) -> f64 {
    let n = x.len();
    let stride = n.div_ceil(GCV_MAX_STATIONS).max(1);
    let (xs, ys, ws): (Vec<f64>, Vec<f64>, Vec<f64>) = if stride == 1 {
        (x.to_vec(), y.to_vec(), w.to_vec())
    } else {
        let idx: Vec<usize> =
            (0..n).step_by(stride).chain((!(n - 1).is_multiple_of(stride)).then_some(n - 1)).collect();
        (idx.iter().map(|&i| x[i]).collect(), idx.iter().map(|&i| y[i]).collect(), idx.iter().map(|&i| w[i]).collect())
    };
    // The subset is `stride` times sparser: the same bandwidth needs a
    // penalty `stride` times smaller (α = b⁴ w ρ).
    let sub_spacing = spacing_m * stride as f64;
    let m = xs.len() as f64;
    let (first, last) = (xs[0], xs[xs.len() - 1]);
    let score = |log_b: f64| -> f64 {
        let b = log_b.exp();
        let alpha = b.powi(4) / sub_spacing;
        // The natural end conditions (y″ = 0) bias the fit within a few
        // bandwidths of each end, and that bias would drive GCV to tiny
        // bandwidths on any curved survey; score the stations beyond
        // END_BANDWIDTHS bandwidths of the ends (the honour-the-points
        // step takes care of the ends), or all when that leaves too few.
        let inner = |x: f64| x - first > END_BANDWIDTHS * b && last - x > END_BANDWIDTHS * b;
        let count = xs.iter().filter(|&&x| inner(x)).count();
        let keep = |x: f64| 2 * count < xs.len() || inner(x);
        match smoothing_spline(&xs, &ys, &ws, alpha, true) {
            Some(f) => {
                let (mut rss, mut wsum) = (0.0, 0.0);
                for i in (0..xs.len()).filter(|&i| keep(xs[i])) {
                    rss += ws[i] * (ys[i] - f.values[i]).powi(2);
                    wsum += ws[i];
                }
                let rss = rss / wsum;
                let dof = f.residual_dof.unwrap_or(0.0) / m;
                if dof > 0.0 {
                    rss / (dof * dof)
                } else {
                    f64::INFINITY
                }
            }
            None => f64::INFINITY,
        }
    };
    let (lo, hi) = ((BANDWIDTH_RANGE_SPACINGS.0 * spacing_m).ln(), (BANDWIDTH_RANGE_SPACINGS.1 * spacing_m).ln());
    let grid: Vec<(f64, f64)> =
        (0..GCV_GRID).map(|k| lo + (hi - lo) * k as f64 / (GCV_GRID - 1) as f64).map(|lb| (lb, score(lb))).collect();
    let best = (0..GCV_GRID).min_by(|&a, &b| grid[a].1.total_cmp(&grid[b].1)).unwrap_or(0);
    if !grid[best].1.is_finite() {
        // No finite score anywhere: exact data on a line (zero residuals)
        // or degenerate; the smallest bandwidth is as good as any.
        return lo.exp();
    }
    let (mut a, mut b) = (grid[best.saturating_sub(1)].0, grid[(best + 1).min(GCV_GRID - 1)].0);
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    let (mut c, mut d) = (b - phi * (b - a), a + phi * (b - a));
    let (mut fc, mut fd) = (score(c), score(d));
    for _ in 0..GCV_REFINE_STEPS {
        if fc <= fd {
            b = d;
            d = c;
            fd = fc;
            c = b - phi * (b - a);
            fc = score(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + phi * (b - a);
            fd = score(d);
        }
    }
    let refined = if fc <= fd { (c, fc) } else { (d, fd) };
    if refined.1 <= grid[best].1 {
        refined.0.exp()
    } else {
        grid[best].0.exp()
    }
}

/// Replaces node slopes by Steffen's where an interval's cubic leaves the
/// range of its end values by more than `tolerance_m`; returns which nodes
/// were changed. Each node changes at most once, so this ends after at most
/// n passes over a work list (in practice one or two per gap).
fn limit_overshoot(x: &[f64], y: &[f64], slopes: &mut [f64], tolerance_m: f64) -> Vec<bool> {
    let n = x.len();
    let mut limited = vec![false; n];
    let steffen = steffen_slopes(x, y);
    let bad = |s: &[f64], i: usize| overshoot(x[i + 1] - x[i], y[i], s[i], y[i + 1], s[i + 1]) > tolerance_m;
    let mut work: Vec<usize> = (0..n - 1).filter(|&i| bad(slopes, i)).collect();
    while let Some(i) = work.pop() {
        if !bad(slopes, i) {
            continue;
        }
        for k in [i, i + 1] {
            if !limited[k] {
                limited[k] = true;
                slopes[k] = steffen[k];
                // The neighbouring interval shares this node: re-check it.
                if k == i && i > 0 {
                    work.push(i - 1);
                }
                if k == i + 1 && i + 1 < n - 1 {
                    work.push(i + 1);
                }
            }
        }
    }
    limited
}

/// Groups `m`'s stations into at most `max` nodes of about equal count (the
/// first and last station alone), at their weighted mean x and y with the
/// summed weight; returns the nodes and the node of each station. With no
/// more than `max` stations, the stations themselves.
fn bin_stations(m: &Merged, max: usize) -> (Merged, impl Fn(usize) -> usize) {
    let n = m.x.len();
    let interior = n.saturating_sub(2);
    let per = if n <= max { 1 } else { interior.div_ceil(max.saturating_sub(2).max(1)) };
    let node = move |i: usize| {
        if per == 1 || i == 0 {
            i
        } else if i == n - 1 {
            (n - 2).div_ceil(per) + 1
        } else {
            (i - 1) / per + 1
        }
    };
    if per == 1 {
        return (Merged { x: m.x.clone(), y: m.y.clone(), w: m.w.clone() }, node);
    }
    let count = node(n - 1) + 1;
    let mut b = Merged { x: vec![0.0; count], y: vec![0.0; count], w: vec![0.0; count] };
    for i in 0..n {
        let k = node(i);
        b.x[k] += m.w[i] * m.x[i];
        b.y[k] += m.w[i] * m.y[i];
        b.w[k] += m.w[i];
    }
    for k in 0..count {
        b.x[k] /= b.w[k];
        b.y[k] /= b.w[k];
    }
    (b, node)
}

/// How the penalty is chosen for `nodes` (median spacing `node_spacing_m`;
/// `noise_m` the estimated noise, `median_spacing_m` the stations' median
/// spacing): interpolated with two nodes, the given bandwidth, or GCV's
/// (floored on a dense noisy survey); with the bandwidth, m.
fn choose_bandwidth(
    nodes: &Merged,
    node_spacing_m: f64,
    noise_m: f64,
    median_spacing_m: f64,
    options: &SmoothingOptions,
) -> (SmoothingChoice, f64) {
    let nn = nodes.x.len();
    match options.bandwidth_m {
        _ if nn == 2 => (SmoothingChoice::Interpolated, 0.0),
        Some(b) => (SmoothingChoice::Given, b),
        None => {
            let mut b = gcv_bandwidth(&nodes.x, &nodes.y, &nodes.w, node_spacing_m);
            // GCV's choice scatters by a factor of two between noise
            // draws; on a dense noisy survey a bandwidth of a couple of
            // spacings leaves the slope noisy: floor it there.
            let dense_noisy = nn >= DENSE_MIN_STATIONS
                && std::f64::consts::SQRT_2 * noise_m / median_spacing_m > DENSE_CHORD_SLOPE_NOISE;
            if dense_noisy {
                b = b.max(DENSE_MIN_BANDWIDTH_SPACINGS * node_spacing_m);
            }
            (SmoothingChoice::Gcv, b)
        }
    }
}

/// The smoothing spline through `nodes` with their own weights and penalty `alpha`.
fn fit_spline(nodes: &Merged, alpha: f64) -> Result<super::spline::Fit> {
    smoothing_spline(&nodes.x, &nodes.y, &nodes.w, alpha, false).ok_or_else(spline_failed)
}

fn spline_failed() -> Error {
    Error::InvalidProfile {
        reason:
            "the survey's spline could not be computed (values too large, or stations too close for their heights?)"
                .into(),
    }
}

/// Fits the spline with penalty `alpha`, then raises the weight of every
/// node whose stations (`bin_of` gives a station's node) the surface misses
/// by more than `sigma_m` until none is: the fit and which nodes were
/// reweighted. `None` when the refits do not get there (the caller then
/// interpolates), except on a binned survey, whose best fit is kept.
fn honour_stations(
    merged: &Merged,
    nodes: &Merged,
    bin_of: &impl Fn(usize) -> usize,
    alpha: f64,
    sigma_m: f64,
) -> Result<Option<(super::spline::Fit, Vec<bool>)>> {
    let (x, y) = (&nodes.x, &nodes.y);
    let nn = x.len();
    let binned = nn < merged.x.len();
    let mut weights = nodes.w.clone();
    let mut reweighted = vec![false; nn];
    // (violating nodes, passes since that number last fell, the fit)
    let mut best: Option<(usize, usize, super::spline::Fit)> = None;
    for _ in 0..=MAX_REWEIGHT_PASSES {
        let f = smoothing_spline(x, y, &weights, alpha, false).ok_or_else(spline_failed)?;
        let mut worst = vec![0.0_f64; nn];
        for (i, (&sx, &sy)) in merged.x.iter().zip(&merged.y).enumerate() {
            let k = bin_of(i);
            let miss = (sy - eval_nodes(x, &f.values, &f.slopes, sx)).abs();
            worst[k] = worst[k].max(miss);
        }
        let mut out = 0;
        for k in 0..nn {
            if worst[k] > sigma_m {
                out += 1;
                reweighted[k] = true;
                weights[k] *= (worst[k] / (REWEIGHT_AIM_SIGMAS * sigma_m)).powi(2).max(REWEIGHT_MIN_FACTOR);
            }
        }
        if out == 0 {
            return Ok(Some((f, reweighted)));
        }
        // A bin whose own stations spread over more than 2σ cannot
        // be honoured by any surface: stop when the refits stop
        // helping and keep the best (the report gives the misses).
        best = match best {
            Some((b, _, _)) if out < b => Some((out, 0, f)),
            Some((b, stall, bf)) => Some((b, stall + 1, bf)),
            None => Some((out, 0, f)),
        };
        if binned && best.as_ref().is_some_and(|b| b.1 >= REWEIGHT_STALL_PASSES) {
            break;
        }
    }
    Ok(best.filter(|_| binned).map(|(_, _, f)| (f, reweighted)))
}

/// The residuals of the input points from a surface.
struct Residuals {
    rms_m: f64,
    max_m: f64,
    /// The [`FARTHEST_POINTS`] farthest, largest first.
    farthest: Vec<PointResidual>,
}

impl Residuals {
    /// Residuals of every point of `points_m` from the surface of height `height_m(x)`.
    fn of(points_m: &[(f64, f64)], height_m: impl Fn(f64) -> f64) -> Self {
        let mut sum2 = 0.0;
        let mut far: Vec<PointResidual> = Vec::with_capacity(FARTHEST_POINTS + 1);
        for (i, &(x, y)) in points_m.iter().enumerate() {
            let s = height_m(x);
            let r = y - s;
            sum2 += r * r;
            if far.len() < FARTHEST_POINTS || r.abs() > far[far.len() - 1].residual_m.abs() {
                far.push(PointResidual { point: i + 1, x_m: x, y_m: y, surface_y_m: s, residual_m: r });
                far.sort_by(|a, b| b.residual_m.abs().total_cmp(&a.residual_m.abs()));
                far.truncate(FARTHEST_POINTS);
            }
        }
        Self {
            rms_m: (sum2 / points_m.len().max(1) as f64).sqrt(),
            max_m: far.first().map_or(0.0, |p| p.residual_m.abs()),
            farthest: far,
        }
    }
}

/// Height, slope and curvature at `at` of piece `i` of the cubic Hermite
/// through nodes `x` with values `y` and slopes `m`.
fn cubic_piece(x: &[f64], y: &[f64], m: &[f64], i: usize, at: f64) -> SurfacePoint {
    let h = x[i + 1] - x[i];
    let (y_m, slope, d2) = hermite((at - x[i]) / h, h, y[i], m[i], y[i + 1], m[i + 1]);
    SurfacePoint { y_m, slope, curvature_per_m: curvature(slope, d2) }
}

/// The piece of nodes `x` that holds `at`: the first node > `at`, minus one,
/// within the pieces (a NaN gives 0 and evaluates to NaN).
fn piece_index(x: &[f64], at: f64) -> usize {
    x.partition_point(|&v| v <= at).saturating_sub(1).min(x.len() - 2)
}

/// The cubic Hermite through nodes `x` with values `y` and slopes `m`, at
/// `at` (binary search; the end tangents outside).
fn eval_nodes(x: &[f64], y: &[f64], m: &[f64], at: f64) -> f64 {
    let i = piece_index(x, at);
    let h = x[i + 1] - x[i];
    hermite((at - x[i]) / h, h, y[i], m[i], y[i + 1], m[i + 1]).0
}

/// Stations: distinct x, mean y, number of points (the weight).
struct Merged {
    x: Vec<f64>,
    y: Vec<f64>,
    w: Vec<f64>,
}

/// Validates the rows and merges equal x into stations; with them, the
/// station whose points' heights differ most, if any x repeats.
fn merge_stations(points_m: &[(f64, f64)]) -> Result<(Merged, Option<DuplicateSpread>)> {
    let mut m = Merged { x: Vec::with_capacity(points_m.len()), y: Vec::with_capacity(points_m.len()), w: Vec::new() };
    let mut widest: Option<DuplicateSpread> = None;
    // The current station's sum of heights, lowest and highest, first point.
    let (mut sum, mut lo, mut hi, mut first) = (0.0, 0.0f64, 0.0f64, 0);
    for (index, &(x, y)) in points_m.iter().enumerate() {
        let row = index + 1;
        for (name, value) in [("x", x), ("y", y)] {
            if !value.is_finite() {
                return Err(Error::InvalidProfile {
                    reason: format!("row {row}: {name} = {value} m is not a finite number"),
                });
            }
        }
        match m.x.last() {
            Some(&last) if (x - last).abs() <= DUPLICATE_X_TOL_M => {
                let k = m.w.len() - 1;
                m.w[k] += 1.0;
                sum += y;
                m.y[k] = sum / m.w[k];
                (lo, hi) = (lo.min(y), hi.max(y));
                if widest.is_none_or(|w| hi - lo > w.spread_m) {
                    let points = m.w[k] as usize;
                    widest = Some(DuplicateSpread {
                        x_m: m.x[k],
                        first_point: first,
                        points,
                        spread_m: hi - lo,
                        mean_y_m: m.y[k],
                    });
                } else if let Some(w) = widest.as_mut().filter(|w| w.first_point == first) {
                    // More points at the widest station: its count and mean.
                    (w.points, w.mean_y_m) = (m.w[k] as usize, m.y[k]);
                }
            }
            Some(&last) if x < last => {
                let previous_x_m = points_m[index - 1].0;
                return Err(Error::XDecreasing { row, x_m: x, previous_x_m });
            }
            _ => {
                m.x.push(x);
                m.y.push(y);
                m.w.push(1.0);
                (sum, lo, hi, first) = (y, y, y, row);
            }
        }
    }
    Ok((m, widest))
}

/// A 3-D survey projected onto the jump's centre line.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Projection {
    /// (distance along the centre line, elevation), m, in input order.
    #[serde(skip)]
    pub points_m: Vec<(f64, f64)>,
    /// Azimuth of the centre line, rad clockwise from north in [0, 2π) (the
    /// direction of travel, downhill; serialized as `azimuth_deg`, degrees).
    #[serde(rename = "azimuth_deg", serialize_with = "crate::conventions::serialize_deg")]
    pub azimuth_rad: f64,
    /// Whether the azimuth was fitted (principal axis of the points) rather
    /// than given.
    pub fitted: bool,
    /// Root mean square distance of the points from the centre line, m.
    pub cross_track_rms_m: f64,
    /// Largest distance of a point from the centre line, m.
    pub cross_track_max_m: f64,
    /// 1-based input position of that point.
    pub cross_track_max_point: usize,
}

/// Projects (easting, northing, elevation) points, m, onto a centre line
/// through `origin_en_m` (the lip's easting and northing, or the first point
/// when `None`), with azimuth `azimuth_rad` (rad clockwise from north,
/// the direction of travel) or, when `None`, the principal axis of the
/// points' horizontal positions, oriented from the first point toward the
/// last. The distance along the line becomes x (0 at the origin), the
/// elevation y.
///
/// # Errors
/// [`Error::TooFewPoints`] with fewer than 2 points; [`Error::InvalidProfile`]
/// naming the 1-based point of a non-finite value, or when the points'
/// horizontal positions coincide and no azimuth is given;
/// [`Error::NotFinite`] for a non-finite azimuth.
pub fn project_enz(
    points: &[(f64, f64, f64)],
    azimuth_rad: Option<f64>,
    origin_en_m: Option<(f64, f64)>,
) -> Result<Projection> {
    if points.len() < 2 {
        return Err(Error::TooFewPoints { needed: 2, got: points.len() });
    }
    for (i, p) in points.iter().enumerate() {
        for (name, v) in [("easting", p.0), ("northing", p.1), ("elevation", p.2)] {
            if !v.is_finite() {
                return Err(Error::InvalidProfile {
                    reason: format!("point {}: {name} = {v} m is not a finite number", i + 1),
                });
            }
        }
    }
    let n = points.len() as f64;
    let (me, mn) = (points.iter().map(|p| p.0).sum::<f64>() / n, points.iter().map(|p| p.1).sum::<f64>() / n);
    let (dir, fitted) = match azimuth_rad {
        Some(r) => {
            finite("azimuth_deg", r.to_degrees())?;
            ((r.sin(), r.cos()), false)
        }
        None => {
            let (mut cee, mut cen, mut cnn) = (0.0, 0.0, 0.0);
            for p in points {
                let (de, dn) = (p.0 - me, p.1 - mn);
                cee += de * de;
                cen += de * dn;
                cnn += dn * dn;
            }
            if cee + cnn <= 0.0 {
                return Err(Error::InvalidProfile {
                    reason: "all points have the same easting and northing: give the centre line's azimuth".into(),
                });
            }
            let phi = 0.5 * (2.0 * cen).atan2(cee - cnn);
            let (mut de, mut dn) = (phi.cos(), phi.sin());
            let (first, last) = (points[0], points[points.len() - 1]);
            if de * (last.0 - first.0) + dn * (last.1 - first.1) < 0.0 {
                de = -de;
                dn = -dn;
            }
            ((de, dn), true)
        }
    };
    // Along-line distances from the origin; cross-track distances from the
    // line through the origin when one is given, else through the centroid
    // (where a fitted line passes).
    let origin = origin_en_m.unwrap_or((points[0].0, points[0].1));
    let through = origin_en_m.unwrap_or((me, mn));
    let mut out = Vec::with_capacity(points.len());
    let (mut sum2, mut worst, mut worst_at) = (0.0, 0.0_f64, 1);
    for (i, p) in points.iter().enumerate() {
        let along = (p.0 - origin.0) * dir.0 + (p.1 - origin.1) * dir.1;
        let across = -(p.0 - through.0) * dir.1 + (p.1 - through.1) * dir.0;
        sum2 += across * across;
        if across.abs() > worst {
            worst = across.abs();
            worst_at = i + 1;
        }
        out.push((along, p.2));
    }
    Ok(Projection {
        points_m: out,
        azimuth_rad: dir.0.atan2(dir.1).rem_euclid(std::f64::consts::TAU),
        fitted,
        cross_track_rms_m: (sum2 / n).sqrt(),
        cross_track_max_m: worst,
        cross_track_max_point: worst_at,
    })
}

/// Kåsa circle fit: minimises Σ (x² + y² + D x + E y + F)². Returns the
/// signed radius (positive concave up), `INFINITY` for collinear points,
/// `None` if the numbers overflow.
///
/// Centred and scaled, the normal equations decouple: F = −mean(z) with
/// z = u² + v², and in the points' principal axes (p along, q across) D′ =
/// −Σzp/Σp², E′ = −Σzq/Σq², where Σq² is summed directly from the
/// perpendicular offsets (no cancellation for nearly straight stretches).
fn kasa_signed_radius(pts: &[(f64, f64)]) -> Option<f64> {
    let n = pts.len() as f64;
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let scale = pts.iter().fold(0.0_f64, |m, p| m.max((p.0 - mx).hypot(p.1 - my)));
    if !(scale.is_finite() && scale > 0.0) {
        return None;
    }
    let uv: Vec<(f64, f64)> = pts.iter().map(|p| ((p.0 - mx) / scale, (p.1 - my) / scale)).collect();
    let (cuu, cuv, cvv) = uv.iter().fold((0.0, 0.0, 0.0), |(a, b, c), &(u, v)| (a + u * u, b + u * v, c + v * v));
    // Principal axis; φ ∈ (−π/2, π/2] so the axis points toward +x and the
    // normal (−sin φ, cos φ) is on the left of travel in +x: a centre on the
    // positive-q side means the surface turns left, i.e. concave up.
    let phi = 0.5 * (2.0 * cuv).atan2(cuu - cvv);
    let (sin, cos) = phi.sin_cos();
    let (mut spp, mut sqq, mut szp, mut szq, mut sz, mut max_q) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0_f64);
    for &(u, v) in &uv {
        let p = cos * u + sin * v;
        let q = -sin * u + cos * v;
        let z = u * u + v * v;
        spp += p * p;
        sqq += q * q;
        szp += z * p;
        szq += z * q;
        sz += z;
        max_q = max_q.max(q.abs());
    }
    if max_q <= COLLINEAR_REL_TOL {
        return Some(f64::INFINITY);
    }
    let pc = 0.5 * szp / spp;
    let qc = 0.5 * szq / sqq;
    let r = (pc * pc + qc * qc + sz / n).sqrt() * scale;
    r.is_finite().then(|| if qc >= 0.0 { r } else { -r })
}

/// Converts an inclinometer survey into (x, y) points, m.
///
/// `distance_m[i]` is the distance along the surface from the survey's start
/// and `angle_deg[i]` the surface angle there, degrees from horizontal,
/// positive where the surface rises toward +x (a landing reads negative).
/// Between readings the angle is taken to vary linearly with distance, i.e.
/// the surface is a circular arc, integrated exactly: with Δs, θ_mid and Δθ
/// the interval's length, mean and change of angle, Δx = Δs cos θ_mid ·
/// sinc(Δθ/2) and Δy = Δs sin θ_mid · sinc(Δθ/2). The first point is
/// `start_m`; readings at equal distance (within [`DUPLICATE_X_TOL_M`]) are
/// merged with their mean angle, giving one point per distinct distance.
///
/// # Errors
/// [`Error::InvalidProfile`] when the slices differ in length, a value is not
/// finite (naming the 1-based row), or a distance is less than the previous
/// one (naming the row); [`Error::OutOfRange`] naming the row when
/// |angle| ≥ [`MAX_SURVEY_ANGLE_DEG`]; [`Error::NotFinite`] for a non-finite
/// `start_m`; [`Error::TooFewPoints`] with fewer than 2 distinct distances.
///
/// # Example
/// ```
/// use parkjump::surfaces::measured::inclinometer_to_xy;
/// // 10 m of a straight 20° landing.
/// let xy = inclinometer_to_xy(&[0.0, 10.0], &[-20.0, -20.0], (0.0, 0.0)).unwrap();
/// let (x, y) = xy[1];
/// assert!((x - 10.0 * 20f64.to_radians().cos()).abs() < 1e-12);
/// assert!((y + 10.0 * 20f64.to_radians().sin()).abs() < 1e-12);
/// ```
pub fn inclinometer_to_xy(distance_m: &[f64], angle_deg: &[f64], start_m: (f64, f64)) -> Result<Vec<(f64, f64)>> {
    if distance_m.len() != angle_deg.len() {
        return Err(Error::InvalidProfile {
            reason: format!("the survey has {} distances but {} angles", distance_m.len(), angle_deg.len()),
        });
    }
    finite("start x", start_m.0)?;
    finite("start y", start_m.1)?;
    // (distance, sum of angles in degrees, count) per distinct distance.
    let mut stations: Vec<(f64, f64, usize)> = Vec::with_capacity(distance_m.len());
    for (index, (&s, &a)) in distance_m.iter().zip(angle_deg).enumerate() {
        let row = index + 1;
        for (name, value, unit) in [("distance", s, " m"), ("angle", a, "°")] {
            if !value.is_finite() {
                return Err(Error::InvalidProfile {
                    reason: format!("survey row {row}: {name} = {value}{unit} is not a finite number"),
                });
            }
        }
        if a.abs() >= MAX_SURVEY_ANGLE_DEG {
            return Err(Error::OutOfRange {
                field: "angle_deg",
                value: a,
                limit: format!(
                    "survey row {row}: must be strictly between −{MAX_SURVEY_ANGLE_DEG}° and {MAX_SURVEY_ANGLE_DEG}°"
                ),
            });
        }
        match stations.last_mut() {
            Some(last) if (s - last.0).abs() <= DUPLICATE_X_TOL_M => {
                last.1 += a;
                last.2 += 1;
            }
            Some(_) if s < distance_m[index - 1] => {
                return Err(Error::InvalidProfile {
                    reason: format!(
                        "survey row {row}: distance {s} m is less than the previous distance {} m (distances must not decrease)",
                        distance_m[index - 1]
                    ),
                });
            }
            _ => stations.push((s, a, 1)),
        }
    }
    if stations.len() < 2 {
        return Err(Error::TooFewPoints { needed: 2, got: stations.len() });
    }
    let mut out = Vec::with_capacity(stations.len());
    let (mut x, mut y) = start_m;
    out.push((x, y));
    for w in stations.windows(2) {
        let ds = w[1].0 - w[0].0;
        let th0 = (w[0].1 / w[0].2 as f64).to_radians();
        let th1 = (w[1].1 / w[1].2 as f64).to_radians();
        let chord = ds * sinc(0.5 * (th1 - th0));
        let mid = 0.5 * (th0 + th1);
        x += chord * mid.cos();
        y += chord * mid.sin();
        out.push((x, y));
    }
    Ok(out)
}

/// Below this |z| [`sinc`] uses its series 1 − z²/6 (error < z⁴/120 ≈ 1e-18,
/// where the quotient sin z / z would lose digits to cancellation).
const SINC_SERIES_BELOW: f64 = 1e-4;

/// sin(z)/z, with its series below [`SINC_SERIES_BELOW`].
fn sinc(z: f64) -> f64 {
    if z.abs() < SINC_SERIES_BELOW {
        1.0 - z * z / 6.0
    } else {
        z.sin() / z
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::Rng;

    /// Concave-up circle of radius 10 m, lowest at x = 6: y, slope.
    fn circle(x: f64) -> (f64, f64) {
        let d = x - 6.0;
        let root = (100.0 - d * d).sqrt();
        (10.0 - root, d / root)
    }

    fn noisy_circle(seed: u64, noise_m: f64) -> Vec<(f64, f64)> {
        let mut rng = Rng::new(seed);
        (0..=120)
            .map(|i| {
                let x = 0.1 * i as f64;
                (x, circle(x).0 + noise_m * rng.unit())
            })
            .collect()
    }

    /// Worst relative curvature error and worst slope error (degrees) on a
    /// 0.01 m grid at least `margin_m` from the ends.
    fn circle_errors(points: &[(f64, f64)], options: &SmoothingOptions, margin_m: f64) -> (f64, f64) {
        let p = MeasuredProfile::fit(points, options).unwrap();
        let (mut curv, mut slope) = (0.0_f64, 0.0_f64);
        let steps = ((12.0 - 2.0 * margin_m) / 0.01).round() as usize;
        for k in 0..=steps {
            let x = margin_m + 0.01 * k as f64;
            let e = p.eval(x);
            curv = curv.max((e.curvature_per_m - 0.1).abs() / 0.1);
            let exact_deg = circle(x).1.atan().to_degrees();
            slope = slope.max((e.angle_rad().to_degrees() - exact_deg).abs());
        }
        (curv, slope)
    }

    /// Every station within the survey error (the representation's promise).
    fn assert_honours(p: &MeasuredProfile) {
        let sigma = p.options().survey_sigma_m;
        for (x, y) in p.raw_points_m() {
            let miss = (p.height_m(x) - y).abs();
            assert!(miss <= sigma * (1.0 + 1e-9), "misses ({x}, {y}) by {miss} m > {sigma} m");
        }
    }

    #[test]
    fn noisy_circle_acceptance() {
        // ±1 cm uniform noise every 0.1 m on R = 10 m, bandwidth by GCV
        // (floored at 4 spacings, see DENSE_MIN_STATIONS): every point
        // honoured to 1 cm; slope within 0.5° and curvature within 25 % at
        // least 2 m from the ends (measured over these seeds: 0.39° and
        // 20 %; the cubic smoothing spline shrinks curvature, so its
        // curvature is the weak part).
        let options = SmoothingOptions::default();
        let (mut worst_curv, mut worst_slope, mut b) = (0.0_f64, 0.0_f64, Vec::new());
        for seed in 1..=20 {
            let pts = noisy_circle(seed, 0.01);
            let p = MeasuredProfile::fit(&pts, &options).unwrap();
            assert_honours(&p);
            b.push(p.report().smoothing.bandwidth_m);
            assert_eq!(p.report().smoothing.chosen_by, SmoothingChoice::Gcv);
            // The noise estimate: uniform ±1 cm has σ = 0.577 cm.
            let noise = p.report().estimated_noise_m;
            // The MAD is normal-consistent; on uniform noise it reads high
            // (0.74 cm for a single uniform), so 0.45–0.85 cm.
            assert!(noise > 0.0045 && noise < 0.0085, "seed {seed}: noise {noise}");
            let (c, s) = circle_errors(&pts, &options, 2.0);
            assert!(c < 0.25, "seed {seed}: curvature error {:.2} %", 100.0 * c);
            assert!(s < 0.5, "seed {seed}: slope error {s:.3}°");
            worst_curv = worst_curv.max(c);
            worst_slope = worst_slope.max(s);
        }
        println!(
            "noisy circle, GCV: max curvature error {:.2} %, max slope error {:.4}°, bandwidths {b:.2?} m",
            100.0 * worst_curv,
            worst_slope
        );
    }

    #[test]
    fn noise_free_circle_is_nearly_interpolated() {
        // Exact points: GCV picks a bandwidth below a spacing or two, and
        // the interpolating spline's error on R = 10 m sampled every 0.1 m
        // is far below a millimetre in height and 0.5 % in curvature.
        let pts = noisy_circle(1, 0.0);
        let p = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
        assert!(p.report().smoothing.bandwidth_m < 0.3, "{:?}", p.report().smoothing);
        let (c, s) = circle_errors(&pts, &SmoothingOptions::default(), 0.5);
        println!("noise-free circle: κ error {:.3} %, slope error {s:.4}°", 100.0 * c);
        assert!(c < 0.01, "curvature error {:.3} %", 100.0 * c);
        assert!(s < 0.01, "slope error {s}°");
    }

    #[test]
    fn straight_line_is_exact() {
        // A line has no spline penalty: reproduced exactly whatever the
        // smoothing, to rounding (1e-9 covers it). Uneven spacing on purpose.
        let pts: Vec<(f64, f64)> = (0..40)
            .map(|i| {
                let x = 0.3 * i as f64 + 0.05 * ((i * 7) % 5) as f64;
                (x, 2.0 - 0.45 * x)
            })
            .collect();
        for options in [SmoothingOptions::default(), SmoothingOptions { bandwidth_m: Some(3.0), ..Default::default() }]
        {
            let p = MeasuredProfile::fit(&pts, &options).unwrap();
            for k in 0..=120 {
                let x = p.x_start_m() + (p.x_end_m() - p.x_start_m()) * k as f64 / 120.0;
                let e = p.eval(x);
                assert!((e.slope + 0.45).abs() < 1e-9, "slope {} at {x}", e.slope);
                assert!(e.curvature_per_m.abs() < 1e-9, "curvature {} at {x}", e.curvature_per_m);
                assert!((e.y_m - (2.0 - 0.45 * x)).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn outside_extent_follows_the_end_tangents() {
        let pts: Vec<(f64, f64)> = (0..=30).map(|i| (0.1 * i as f64, 0.5 * (0.1 * i as f64).powi(2))).collect();
        let p = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
        let end = p.eval(p.x_end_m());
        let beyond = p.eval(p.x_end_m() + 2.0);
        assert_eq!(beyond.slope, end.slope);
        assert_eq!(beyond.curvature_per_m, 0.0);
        assert!((beyond.y_m - (end.y_m + 2.0 * end.slope)).abs() < 1e-12);
        let start = p.eval(p.x_start_m());
        let before = p.eval(p.x_start_m() - 1.0);
        assert!((before.y_m - (start.y_m - start.slope)).abs() < 1e-12);
        // Slope 3 at x = 3 to a few per cent (natural end conditions).
        assert!((end.slope - 3.0).abs() < 0.1, "{}", end.slope);
    }

    #[test]
    fn duplicates_are_merged_to_the_mean() {
        let pts = [(0.0, 0.0), (1.0, 1.0), (1.0, 3.0), (1.0 + 1e-10, 2.0), (2.0, 0.0), (3.0, 1.0)];
        let p = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
        assert_eq!(p.stations_m(), &[0.0, 1.0, 2.0, 3.0]);
        assert_eq!(p.raw_points_m()[1], (1.0, 2.0));
        // The three points at x = 1 (rows 2–4) are 2 m apart in height.
        let w = p.report().widest_duplicate.unwrap();
        assert_eq!((w.x_m, w.first_point, w.points, w.spread_m, w.mean_y_m), (1.0, 2, 3, 2.0, 2.0), "{w:?}");
        assert!(w.exceeds(0.01) && !w.exceeds(1.0));
        assert_honours(&p);
        // A vertical step: finite, steep, no panic; the farthest points are
        // the step's top and foot, 0.5 m from the mid height.
        let step = [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (2.0, -1.0), (3.0, -1.0), (4.0, -1.0)];
        let p = MeasuredProfile::fit(&step, &SmoothingOptions::default()).unwrap();
        assert_eq!(p.raw_points_m()[2], (2.0, -0.5));
        let w = p.report().widest_duplicate.unwrap();
        assert_eq!((w.x_m, w.first_point, w.points, w.spread_m, w.mean_y_m), (2.0, 3, 2, 1.0, -0.5), "{w:?}");
        // Re-shots 1 cm apart at two stations: within a 1 cm survey's error;
        // the wider of the two is reported.
        let shots = [(0.0, 0.0), (0.0, 0.01), (1.0, 0.0), (2.0, 0.0), (2.0, 0.004), (2.0, -0.012), (3.0, 0.0)];
        let w = MeasuredProfile::fit(&shots, &SmoothingOptions::default()).unwrap().report().widest_duplicate.unwrap();
        assert_eq!((w.first_point, w.points), (4, 3), "{w:?}");
        assert!((w.spread_m - 0.016).abs() < 1e-12 && (w.mean_y_m + 0.008 / 3.0).abs() < 1e-12, "{w:?}");
        assert!(!w.exceeds(0.01));
        let none = MeasuredProfile::fit(&[(0.0, 0.0), (1.0, 0.0), (2.0, 1.0)], &SmoothingOptions::default()).unwrap();
        assert_eq!(none.report().widest_duplicate, None);
        let e = p.eval(2.0);
        assert!(e.slope < -0.3 && e.y_m.is_finite() && e.curvature_per_m.is_finite());
        let far = &p.report().farthest_points;
        assert!((far[0].residual_m.abs() - 0.5).abs() < 0.011, "{far:?}");
        assert!([3, 4].contains(&far[0].point) && [3, 4].contains(&far[1].point), "{far:?}");
    }

    #[test]
    fn sparse_survey_is_interpolated_without_overshoot() {
        // Four points of a landing: a 6 m deck at −1.5 m, knuckle, 30°
        // slope; 2–12 m apart. The surface passes through them (within
        // 1 cm) and never leaves the range of neighbouring heights by more
        // than 1 cm (a natural interpolating spline dips under the deck).
        let t = 30f64.to_radians().tan();
        let pts = [(0.0, -1.5), (6.0, -1.5), (8.0, -1.5 - 2.0 * t), (20.0, -1.5 - 14.0 * t)];
        let p = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
        assert_honours(&p);
        for w in pts.windows(2) {
            let (lo, hi) = (w[0].1.min(w[1].1), w[0].1.max(w[1].1));
            for k in 0..=200 {
                let x = w[0].0 + (w[1].0 - w[0].0) * k as f64 / 200.0;
                let y = p.height_m(x);
                assert!(y <= hi + 0.01 && y >= lo - 0.01, "x = {x}: {y} outside {lo} … {hi}");
            }
        }
        let natural =
            super::super::spline::smoothing_spline(&pts.map(|q| q.0), &pts.map(|q| q.1), &[1.0; 4], 0.0, false)
                .unwrap();
        let bulge = super::super::spline::overshoot(6.0, pts[0].1, natural.slopes[0], pts[1].1, natural.slopes[1]);
        assert!(bulge > 0.1, "the unconstrained spline would overshoot by {bulge} m");
        assert!(p.report().smoothing.shape_limited_nodes >= 1);
        assert_eq!(p.gaps(2.0, 0.0, 20.0).len(), 2);
        assert_eq!(p.report().largest_gap, Span::new(8.0, 20.0));
        assert!((p.nearest_station_m(10.0) - 2.0).abs() < 1e-12);
    }

    #[test]
    fn a_smooth_survey_has_no_kinks_and_its_chords_have_one_at_each_node() {
        // A concave-down survey (y = −0.05 x²) every 0.5 m: the smoothed surface
        // is smooth at its nodes (its slope changes there only by its curvature
        // across the 2 nm read), so no node is a convex corner a flight must
        // check; the chords between the nodes kink down at every interior node.
        let pts: Vec<(f64, f64)> = (0..41).map(|i| 0.5 * i as f64).map(|x| (x, -0.05 * x * x)).collect();
        let p = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
        assert!(p.convex_corners().is_empty(), "{:?}", &p.convex_corners()[..3]);
        let chord = p.variant(Shape::Chord);
        let kinks = chord.convex_corners();
        assert_eq!(kinks.len(), chord.breakpoints_m().len());
        assert!(kinks.iter().all(|c| c.radius_m == 0.0 && (c.y_m - chord.height_m(c.x_m)).abs() < 1e-12));
    }

    #[test]
    fn variants_share_the_nodes() {
        let pts: Vec<(f64, f64)> = [0.0, 3.0, 4.0, 12.0, 13.0].iter().map(|&x: &f64| (x, -0.05 * x * x)).collect();
        let p = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
        let chord = p.variant(Shape::Chord);
        let mono = p.variant(Shape::Monotone);
        let corner = p.variant(Shape::Corner);
        for &x in p.stations_m() {
            assert!((corner.height_m(x) - p.height_m(x)).abs() < 1e-12);
            assert!((chord.height_m(x) - p.height_m(x)).abs() < 1e-12);
            assert!((mono.height_m(x) - p.height_m(x)).abs() < 1e-12);
        }
        // Chord: straight between nodes.
        let mid = chord.height_m(8.0);
        assert!((mid - 0.5 * (p.height_m(4.0) + p.height_m(12.0))).abs() < 1e-12);
        assert!((chord.slope(8.0) - (p.height_m(12.0) - p.height_m(4.0)) / 8.0).abs() < 1e-12);
        assert!((p.shifted(0.01).height_m(8.0) - p.height_m(8.0) - 0.01).abs() < 1e-12);
        // Corner: the end tangents; this parabola's tangents at 4 and 12
        // meet at 8 (exactly, for a parabola), 1.6 m below the chord. The
        // spline's node slopes are within 2 % of the parabola's.
        let xc = corner.breakpoints_m().into_iter().find(|&b| b > 4.0 && b < 12.0).unwrap();
        assert!((xc - 8.0).abs() < 0.2, "{xc}");
        assert!((corner.slope(5.0) - p.slope(4.0)).abs() < 1e-12);
        assert!((corner.slope(11.0) - p.slope(12.0)).abs() < 1e-12);
    }

    #[test]
    fn bad_rows_are_named() {
        let o = SmoothingOptions::default();
        let err = MeasuredProfile::fit(&[(0.0, 0.0), (1.0, 0.0), (0.5, 0.0), (2.0, 0.0)], &o).unwrap_err();
        assert_eq!(err, Error::XDecreasing { row: 3, x_m: 0.5, previous_x_m: 1.0 });
        let err = MeasuredProfile::fit(&[(0.0, 0.0), (1.0, f64::NAN), (2.0, 0.0)], &o).unwrap_err();
        assert!(matches!(&err, Error::InvalidProfile { reason } if reason.contains("row 2")), "{err}");
        let err = MeasuredProfile::fit(&[(0.0, 0.0), (1.0, 0.0), (f64::INFINITY, 0.0)], &o).unwrap_err();
        assert!(matches!(&err, Error::InvalidProfile { reason } if reason.contains("row 3")), "{err}");
        let err = MeasuredProfile::fit(&[(1.0, 0.0), (1.0, 2.0)], &o).unwrap_err();
        assert_eq!(err, Error::TooFewPoints { needed: 2, got: 1 });
        // Two stations are a line.
        let p = MeasuredProfile::fit(&[(0.0, 0.0), (2.0, -1.0)], &o).unwrap();
        assert_eq!(p.slope(1.0), -0.5);
        assert!(MeasuredProfile::fit(&[], &o).is_err());
        let bad = SmoothingOptions { survey_sigma_m: 0.0, ..o };
        assert!(matches!(
            MeasuredProfile::fit(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)], &bad),
            Err(Error::OutOfRange { .. })
        ));
        let bad = SmoothingOptions { bandwidth_m: Some(-1.0), ..o };
        assert!(matches!(
            MeasuredProfile::fit(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)], &bad),
            Err(Error::OutOfRange { .. })
        ));
        let bad = SmoothingOptions { bandwidth_m: Some(f64::NAN), ..o };
        assert!(matches!(
            MeasuredProfile::fit(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)], &bad),
            Err(Error::NotFinite { .. })
        ));
    }

    #[test]
    fn pieces_join_continuously() {
        // Left and right pieces at a station agree to rounding in y and y′
        // (shared node values and slopes), and in y″ where the spline was
        // kept (C²): 1e-8 is many roundings of order-one values over 0.1 m.
        let pts = noisy_circle(7, 0.01);
        let p = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
        assert!(p.breakpoints_m().is_empty(), "{:?}", p.breakpoints_m());
        for k in 1..p.stations_m().len() - 1 {
            let x = p.stations_m()[k];
            let (l, r) = (p.eval_piece(k - 1, x), p.eval_piece(k, x));
            assert!((l.y_m - r.y_m).abs() < 1e-9, "y jumps at {x}");
            assert!((l.slope - r.slope).abs() < 1e-9, "slope jumps at {x}");
            assert!((l.curvature_per_m - r.curvature_per_m).abs() < 1e-6, "κ jumps at {x}");
        }
    }

    #[test]
    fn no_panics_on_awkward_inputs() {
        let o = SmoothingOptions::default();
        // Three points only.
        let p = MeasuredProfile::fit(&[(0.0, 0.0), (1.0, 1.0), (2.0, 0.0)], &o).unwrap();
        assert!(p.height_m(1.0) <= 1.01 && p.height_m(0.5) > 0.0);
        // Huge spacing.
        let p = MeasuredProfile::fit(&[(0.0, 0.0), (1e5, -3e4), (3e5, -5e4), (1e6, -1e5)], &o).unwrap();
        for x in [-1e6, 0.0, 5e4, 2e5, 9e5, 2e6] {
            let e = p.eval(x);
            assert!(e.y_m.is_finite() && e.slope.is_finite() && e.curvature_per_m.is_finite());
        }
        // All-equal y.
        let flat: Vec<(f64, f64)> = (0..10).map(|i| (i as f64, 1.5)).collect();
        let p = MeasuredProfile::fit(&flat, &o).unwrap();
        assert_eq!(p.eval(4.3), SurfacePoint { y_m: 1.5, slope: 0.0, curvature_per_m: 0.0 });
        // Nearly coincident stations (just above the merge tolerance).
        let p = MeasuredProfile::fit(&[(0.0, 0.0), (1e-8, 0.0), (1.0, 1.0), (2.0, 0.0)], &o);
        if let Ok(p) = p {
            let _ = p.eval(0.5);
        }
        // NaN query: NaN out, no panic.
        assert!(p_nan_free_eval());
        // Values that overflow the sums give an error (or a finite fit), not a panic.
        let _ = MeasuredProfile::fit(&[(0.0, 1e308), (1.0, -1e308), (2.0, 1e308)], &o);
        assert!(p_circle_fit_bad_range());
    }

    fn p_nan_free_eval() -> bool {
        let p = MeasuredProfile::fit(&[(0.0, 0.0), (1.0, 1.0), (2.0, 0.0)], &SmoothingOptions::default()).unwrap();
        p.eval(f64::NAN).y_m.is_nan()
    }

    fn p_circle_fit_bad_range() -> bool {
        let p = MeasuredProfile::fit(&[(0.0, 0.0), (1.0, 1.0), (2.0, 0.0)], &SmoothingOptions::default()).unwrap();
        matches!(p.fit_circle_radius_m(0.5, 1.5), Err(Error::TooFewPoints { needed: 3, got: 1 }))
            && p.fit_circle_radius_m(1.0, 0.0).is_err()
            && p.fit_circle_radius_m(f64::NAN, 1.0).is_err()
    }

    #[test]
    fn circle_fit_recovers_radius_and_sign() {
        // R = 8.1 m over 3 m of x ending where the slope is 0 (a transition
        // bottoming out), points every 0.1 m with ±1 mm noise (a total
        // station): the quadratic-curvature noise estimate σ ≈ 0.3 % puts the
        // 1 % limit beyond 3σ. (With ±1 cm noise the same 3 m gives ≈±3 %:
        // the sagitta is only 14 cm.)
        let r = 8.1;
        for seed in 1..=10 {
            let mut rng = Rng::new(seed);
            let pts: Vec<(f64, f64)> = (0..=60)
                .map(|i| {
                    let x = 0.1 * i as f64;
                    let d = x - 6.0;
                    (x, r - (r * r - d * d).sqrt() + 0.001 * rng.unit())
                })
                .collect();
            let p = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
            let fitted = p.fit_circle_radius_m(3.0, 6.0).unwrap();
            assert!((fitted - r).abs() / r < 0.01, "seed {seed}: R = {fitted}");
            let flipped: Vec<(f64, f64)> = pts.iter().map(|&(x, y)| (x, -y)).collect();
            let q = MeasuredProfile::fit(&flipped, &SmoothingOptions::default()).unwrap();
            let fitted = q.fit_circle_radius_m(3.0, 6.0).unwrap();
            assert!((fitted + r).abs() / r < 0.01, "seed {seed}: concave down R = {fitted}");
        }
        // Noise-free: exact to rounding.
        let pts: Vec<(f64, f64)> =
            (0..=30).map(|i| (0.1 * i as f64, r - (r * r - (0.1 * i as f64).powi(2)).sqrt())).collect();
        let p = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
        assert!((p.fit_circle_radius_m(0.0, 3.0).unwrap() - r).abs() < 1e-9);
        // Collinear points: infinite radius.
        let line: Vec<(f64, f64)> = (0..10).map(|i| (i as f64, 3.0 - 0.7 * i as f64)).collect();
        let p = MeasuredProfile::fit(&line, &SmoothingOptions::default()).unwrap();
        assert_eq!(p.fit_circle_radius_m(0.0, 9.0).unwrap(), f64::INFINITY);
    }

    #[test]
    fn inclinometer_circle_and_line() {
        // A circle of radius 12 m traversed from −30° to +20° with 40 readings
        // (angle exactly linear in s), so the arc-by-arc integration is exact;
        // 1e-9 m covers rounding over 40 steps.
        let radius = 12.0;
        let th0 = (-30.0_f64).to_radians();
        let n = 40;
        let s: Vec<f64> = (0..=n).map(|i| i as f64 * 50f64.to_radians() * radius / n as f64).collect();
        let a: Vec<f64> = s.iter().map(|&si| (th0 + si / radius).to_degrees()).collect();
        let xy = inclinometer_to_xy(&s, &a, (1.0, 2.0)).unwrap();
        // Centre above the first point, on its left normal.
        let (cx, cy) = (1.0 - radius * th0.sin(), 2.0 + radius * th0.cos());
        for (k, &(x, y)) in xy.iter().enumerate() {
            let th = th0 + s[k] / radius;
            assert!((x - (cx + radius * th.sin())).abs() < 1e-9, "x at {k}");
            assert!((y - (cy - radius * th.cos())).abs() < 1e-9, "y at {k}");
        }
        // Straight line at −15° with a duplicated reading.
        let xy = inclinometer_to_xy(&[0.0, 2.0, 2.0, 5.0], &[-15.0, -14.0, -16.0, -15.0], (0.0, 0.0)).unwrap();
        assert_eq!(xy.len(), 3);
        let (c, sn) = ((-15f64).to_radians().cos(), (-15f64).to_radians().sin());
        assert!((xy[2].0 - 5.0 * c).abs() < 1e-12 && (xy[2].1 - 5.0 * sn).abs() < 1e-12);
    }

    #[test]
    fn inclinometer_errors_name_rows() {
        let err = inclinometer_to_xy(&[0.0, 1.0], &[0.0], (0.0, 0.0)).unwrap_err();
        assert!(matches!(err, Error::InvalidProfile { .. }));
        let err = inclinometer_to_xy(&[0.0, 1.0, 0.5], &[0.0, 0.0, 0.0], (0.0, 0.0)).unwrap_err();
        assert!(matches!(&err, Error::InvalidProfile { reason } if reason.contains("row 3")), "{err}");
        let err = inclinometer_to_xy(&[0.0, 1.0, 2.0], &[0.0, f64::NAN, 0.0], (0.0, 0.0)).unwrap_err();
        assert!(matches!(&err, Error::InvalidProfile { reason } if reason.contains("row 2")), "{err}");
        let err = inclinometer_to_xy(&[0.0, 1.0, 2.0], &[0.0, 10.0, -89.0], (0.0, 0.0)).unwrap_err();
        assert!(matches!(&err, Error::OutOfRange { limit, .. } if limit.contains("row 3")), "{err}");
        let err = inclinometer_to_xy(&[1.0, 1.0], &[0.0, 0.0], (0.0, 0.0)).unwrap_err();
        assert_eq!(err, Error::TooFewPoints { needed: 2, got: 1 });
        assert!(inclinometer_to_xy(&[0.0, 1.0], &[0.0, 0.0], (f64::NAN, 0.0)).is_err());
    }
}
