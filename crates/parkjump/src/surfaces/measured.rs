//! Measured profiles: a surveyed y(x) turned into a surface whose height,
//! slope and curvature are continuous and usable by the sliding model.
//!
//! Survey points are noisy (≈1 cm), and curvature is a second derivative, so
//! interpolating the points directly turns the noise into curvature garbage
//! (see `ecosystem.md`, "Measured profiles"). Instead, [`MeasuredProfile::fit`]
//!
//! 1. merges points with the same x into one *station* (mean y),
//! 2. fits a weighted (Epanechnikov) local quadratic to the stations around each
//!    station, which gives a smoothed y, y′ and y″ there, and
//! 3. interpolates the smoothed height, slope and y″ between stations
//!    (cubic Hermite, cubic Hermite, linear; see `eval_piece` for why not one
//!    quintic Hermite), so height, slope and curvature are continuous and
//!    [`Profile::eval`] is a binary search plus a few polynomials (O(log n)).
//!
//! The window is chosen in [`SmoothingOptions`]; the trade-off is noise
//! against sharpness: a knuckle or a lip edge is rounded over about one
//! half-window.
//!
//! [`inclinometer_to_xy`] converts a survey taken as (distance along the
//! surface, surface angle) into (x, y) points for [`MeasuredProfile::fit`].
//!
//! Conventions (`conventions.md`): x horizontal, positive downhill; y up; SI
//! metres. Curvature κ = y″/(1+y′²)^{3/2}, positive concave up.

use super::{Profile, SurfacePoint};
use crate::error::{finite, positive, Error, Result};
use serde::{Deserialize, Serialize};

/// Survey points whose x differ by at most this much are one station, m.
/// Far below any survey resolution (mm), far above f64 rounding of survey
/// coordinates (≈1e-10 m at 1 km).
pub const DUPLICATE_X_TOL_M: f64 = 1e-9;

/// Where the `min_points`-th nearest station sits inside a widened window, as
/// a fraction of its half width: at u = 0.8 the weight 1 − u² is still 0.36,
/// so every one of the `min_points` stations really takes part in the fit.
const MIN_POINTS_REACH: f64 = 0.8;

/// Perpendicular scatter (relative to the points' spread) below which
/// [`MeasuredProfile::fit_circle_radius_m`] calls points collinear: 1e-12 is
/// a few thousand f64 roundings, i.e. a radius more than ≈1e11 chords.
const COLLINEAR_REL_TOL: f64 = 1e-12;

/// Steepest survey angle accepted by [`inclinometer_to_xy`], degrees: at 89°
/// x still advances by 1.7 % of the distance; beyond, y(x) is meaningless.
pub const MAX_SURVEY_ANGLE_DEG: f64 = 89.0;

/// How a measured profile is smoothed: the half width of the local quadratic
/// fits and the least number of stations in any one fit.
///
/// # Default
///
/// `half_window_m = 2.5`, `min_points = 7`.
///
/// Survey data come as points every 0.1–1 m with about 1 cm of noise. The
/// local quadratic's curvature error has two parts: noise, which falls like
/// σ/(h²·√N) for half window h and N points in it (so like h^{-5/2} at fixed
/// spacing), and bias, which grows like (h/R)² on an arc of radius R; the
/// slope has a bias of order h²y‴ where the curvature changes. Measured on
/// the acceptance case (R = 10 m, points every 0.1 m, ±1 cm uniform noise,
/// 50 seeds, worst |error| anywhere at least one half-window from the ends):
///
/// | half window | κ bias (no noise) | worst κ error | worst slope error |
/// |---|---|---|---|
/// | 1.5 m | 0.6 % | 14.6 % | 0.39° |
/// | 2.0 m | 1.0 % | 7.5 % | 0.37° |
/// | 2.5 m | 1.4 % | 4.4 % | 0.43° |
/// | 3.0 m | 1.9 % | 3.8 % | 0.47° |
///
/// ±2.5 m is the smallest window that keeps curvature within 5 % everywhere
/// on such a survey (a 5 % error in κ is 5 % of the κv² term of the normal
/// force in a transition); ±2 m would keep knuckles and lip edges sharper
/// (they are rounded over about one half-window) but lets single-spot
/// curvature errors reach 7–8 %. Denser or cleaner surveys can use a smaller
/// window; for sparse surveys (1 m spacing) `min_points` widens the window
/// automatically.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SmoothingOptions {
    /// Half width of the local fit window around each station, m (> 0).
    /// Stations farther than this get zero weight; the weight falls with
    /// |x − xᵢ| / half_window as 1 − u². Default 2.5 m.
    pub half_window_m: f64,
    /// Least number of stations (≥ 3) in any local fit, counting the station
    /// itself. Where fewer fall within `half_window_m` (sparse survey, the
    /// ends) the window widens until this many take part. Capped at the
    /// number of stations. Default 7.
    pub min_points: usize,
}

impl Default for SmoothingOptions {
    /// ±2.5 m window, at least 7 stations per fit (see the type's docs).
    fn default() -> Self {
        Self { half_window_m: 2.5, min_points: 7 }
    }
}

impl SmoothingOptions {
    /// Checks the options.
    ///
    /// # Errors
    /// `half_window_m` not finite or not > 0; `min_points` < 3.
    pub fn validate(&self) -> Result<()> {
        positive("half_window_m", self.half_window_m)?;
        if self.min_points < 3 {
            return Err(Error::OutOfRange {
                field: "min_points",
                value: self.min_points as f64,
                limit: "must be at least 3 (a quadratic needs three points)".into(),
            });
        }
        Ok(())
    }
}

/// Smoothed height, slope and second derivative at one station.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Jet {
    /// y, m.
    y_m: f64,
    /// y′.
    d1: f64,
    /// y″, 1/m.
    d2_per_m: f64,
}

/// A surface measured as (x, y) points, smoothed by local quadratic fits at
/// each station and interpolated between them (height, slope and curvature
/// continuous).
///
/// The slope and curvature are the local fits' own estimates, interpolated;
/// they are not re-derived from the interpolated height, so d(height)/dx can
/// differ from [`Profile::slope`] by the fit's slope bias (≲0.3° on a 10 m
/// transition with the default window).
///
/// Between the first and last station the smoothing is that of
/// [`SmoothingOptions`]; within one half-window of either end the fit window
/// is one-sided, so slope and especially curvature are less accurate there
/// (the curvature's noise roughly quadruples at the very end point). Outside
/// the stations the profile continues along the tangent line at the nearer
/// end, with zero curvature.
///
/// # Example
/// ```
/// use parkjump::surfaces::measured::{MeasuredProfile, SmoothingOptions};
/// use parkjump::surfaces::Profile;
/// // A 10 m radius transition surveyed every 0.1 m.
/// let points: Vec<(f64, f64)> = (0..=120)
///     .map(|i| {
///         let x = 0.1 * i as f64;
///         (x, 10.0 - (100.0 - (x - 6.0) * (x - 6.0)).sqrt())
///     })
///     .collect();
/// let profile = MeasuredProfile::fit(&points, &SmoothingOptions::default()).unwrap();
/// assert!((profile.curvature_per_m(6.0) - 0.1).abs() < 0.002);
/// assert!(profile.slope(6.0).abs() < 1e-6);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredProfile {
    /// Distinct station x, ascending, m.
    stations_m: Vec<f64>,
    /// Stations with their raw (mean) y, m.
    raw_m: Vec<(f64, f64)>,
    /// Smoothed y, y′, y″ at each station.
    jets: Vec<Jet>,
    options: SmoothingOptions,
}

impl MeasuredProfile {
    /// Smooths surveyed points into a profile.
    ///
    /// `points_m` are (x, y) in metres, x not decreasing. Spacing may be
    /// irregular. Points whose x are equal (within [`DUPLICATE_X_TOL_M`]) are
    /// merged into one station at the first of their x with the mean of their
    /// y; a vertical step in a survey (two y at one x) thus becomes one
    /// station at the mid height, and a steep stretch after smoothing.
    ///
    /// # Errors
    /// - [`Error::InvalidProfile`] naming the 1-based row of a non-finite x
    ///   or y, or when a local fit fails (values so large they overflow);
    /// - [`Error::XDecreasing`] with the 1-based row of the first point whose
    ///   x is less than the previous point's (by more than
    ///   [`DUPLICATE_X_TOL_M`]);
    /// - [`Error::TooFewPoints`] with fewer than 3 distinct stations;
    /// - [`Error::NotFinite`] / [`Error::OutOfRange`] for invalid `options`.
    pub fn fit(points_m: &[(f64, f64)], options: &SmoothingOptions) -> Result<Self> {
        options.validate()?;
        let raw_m = merge_stations(points_m)?;
        if raw_m.len() < 3 {
            return Err(Error::TooFewPoints { needed: 3, got: raw_m.len() });
        }
        let jets = (0..raw_m.len()).map(|i| local_quadratic(&raw_m, i, options)).collect::<Result<Vec<_>>>()?;
        Ok(Self { stations_m: raw_m.iter().map(|p| p.0).collect(), raw_m, jets, options: *options })
    }

    /// Distinct station x, ascending, m.
    pub fn stations_m(&self) -> &[f64] {
        &self.stations_m
    }

    /// The merged stations as (x, raw mean y), m, before smoothing.
    pub fn raw_points_m(&self) -> &[(f64, f64)] {
        &self.raw_m
    }

    /// The smoothing the profile was fitted with.
    pub fn options(&self) -> &SmoothingOptions {
        &self.options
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
        let pts: Vec<(f64, f64)> = self.raw_m.iter().copied().filter(|&(x, _)| x >= x0_m && x <= x1_m).collect();
        if pts.len() < 3 {
            return Err(Error::TooFewPoints { needed: 3, got: pts.len() });
        }
        kasa_signed_radius(&pts).ok_or_else(|| Error::InvalidProfile {
            reason: format!("the circle fit between x = {x0_m} m and {x1_m} m is degenerate"),
        })
    }

    /// Height, slope and curvature between stations `i` and `i + 1`.
    ///
    /// Each smoothed quantity is interpolated on its own: height by the cubic
    /// Hermite through the stations' (y, y′), slope by the cubic Hermite
    /// through their (y′, y″), y″ linearly. All three are continuous, and
    /// each is, at every x, as accurate as the local fits at the stations.
    ///
    /// Why not one quintic Hermite through (y, y′, y″): the local fits at
    /// neighbouring stations are separate estimates whose y, y′ and y″
    /// disagree slightly (the quadratic's slope bias is O(h²y‴), and the
    /// noise in y′ is not the derivative of the noise in y). Over an interval
    /// Δx a C² interpolant turns a height mismatch δ into a y″ error of order
    /// 60δ/Δx²: on a 10 m circle surveyed every 0.1 m it gave curvature
    /// errors of 180 % without noise and 400 % with ±1 cm. Interpolating the
    /// estimates separately leaves that mismatch where it belongs, as a slope
    /// that differs from d(height)/dx by the local fit's own bias (≲0.3° with
    /// the default window on a 10 m transition; see the tests).
    fn eval_piece(&self, i: usize, x_m: f64) -> SurfacePoint {
        let (x0, x1) = (self.stations_m[i], self.stations_m[i + 1]);
        let (a, b) = (self.jets[i], self.jets[i + 1]);
        let h = x1 - x0;
        let t = (x_m - x0) / h;
        let y_m = cubic_hermite(t, h, a.y_m, a.d1, b.y_m, b.d1);
        let slope = cubic_hermite(t, h, a.d1, a.d2_per_m, b.d1, b.d2_per_m);
        let d2 = a.d2_per_m + t * (b.d2_per_m - a.d2_per_m);
        SurfacePoint { y_m, slope, curvature_per_m: curvature(slope, d2) }
    }
}

/// Cubic Hermite on an interval of length `h` at `t` ∈ [0, 1]: value `f0`,
/// derivative `d0` at the start, `f1`, `d1` at the end.
fn cubic_hermite(t: f64, h: f64, f0: f64, d0: f64, f1: f64, d1: f64) -> f64 {
    let df = f1 - f0;
    let (m0, m1) = (h * d0, h * d1);
    // f0 + m0 t + (3Δ − 2m0 − m1) t² + (m0 + m1 − 2Δ) t³
    f0 + t * (m0 + t * ((3.0 * df - 2.0 * m0 - m1) + t * (m0 + m1 - 2.0 * df)))
}

impl Profile for MeasuredProfile {
    fn x_start_m(&self) -> f64 {
        self.stations_m[0]
    }

    fn x_end_m(&self) -> f64 {
        self.stations_m[self.stations_m.len() - 1]
    }

    fn eval(&self, x_m: f64) -> SurfacePoint {
        let n = self.stations_m.len();
        let tangent = |i: usize| {
            let jet = self.jets[i];
            SurfacePoint { y_m: jet.y_m + jet.d1 * (x_m - self.stations_m[i]), slope: jet.d1, curvature_per_m: 0.0 }
        };
        if x_m < self.stations_m[0] {
            return tangent(0);
        }
        if x_m > self.stations_m[n - 1] {
            return tangent(n - 1);
        }
        // First station > x, minus one; NaN gives 0 and evaluates to NaN.
        let i = self.stations_m.partition_point(|&s| s <= x_m).saturating_sub(1).min(n - 2);
        self.eval_piece(i, x_m)
    }
}

/// κ = y″/(1+y′²)^{3/2}, 1/m.
fn curvature(slope: f64, d2_per_m: f64) -> f64 {
    let q = 1.0 + slope * slope;
    d2_per_m / (q * q.sqrt())
}

/// Validates the rows and merges equal x into stations (x, mean y).
fn merge_stations(points_m: &[(f64, f64)]) -> Result<Vec<(f64, f64)>> {
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(points_m.len());
    // (sum of y, count) of the station being collected.
    let mut acc = (0.0, 0usize);
    let mut previous_x: Option<f64> = None;
    for (index, &(x, y)) in points_m.iter().enumerate() {
        let row = index + 1;
        for (name, value) in [("x", x), ("y", y)] {
            if !value.is_finite() {
                return Err(Error::InvalidProfile {
                    reason: format!("row {row}: {name} = {value} m is not a finite number"),
                });
            }
        }
        match out.last_mut() {
            Some(last) if (x - last.0).abs() <= DUPLICATE_X_TOL_M => {
                acc = (acc.0 + y, acc.1 + 1);
                last.1 = acc.0 / acc.1 as f64;
            }
            Some(last) if x < last.0 => {
                return Err(Error::XDecreasing { row, x_m: x, previous_x_m: previous_x.unwrap_or(last.0) });
            }
            _ => {
                out.push((x, y));
                acc = (y, 1);
            }
        }
        previous_x = Some(x);
    }
    Ok(out)
}

/// Epanechnikov-weighted sums for a quadratic fit in scaled, centred u.
///
/// Epanechnikov (1 − u²) rather than tricube: the fits are only made at the
/// stations and the interpolation supplies the continuity, so the weight
/// need not be smooth, and it gives about 20 % less curvature noise than
/// tricube for the same window (measured: ±2 m, 9.5 % vs 7.5 % worst case on
/// the acceptance circle).
#[derive(Default)]
struct Moments {
    /// Σ w u^k, k = 0..4.
    s: [f64; 5],
    /// Σ w u^k Δy, k = 0..2.
    t: [f64; 3],
}

impl Moments {
    fn add(&mut self, u: f64, dy: f64) {
        let w = 1.0 - u * u;
        let u2 = u * u;
        self.s[0] += w;
        self.s[1] += w * u;
        self.s[2] += w * u2;
        self.s[3] += w * u2 * u;
        self.s[4] += w * u2 * u2;
        self.t[0] += w * dy;
        self.t[1] += w * u * dy;
        self.t[2] += w * u2 * dy;
    }
}

/// Smoothed y, y′, y″ at station `i` from a weighted local quadratic fit.
fn local_quadratic(raw: &[(f64, f64)], i: usize, options: &SmoothingOptions) -> Result<Jet> {
    let n = raw.len();
    let (xi, yi) = raw[i];
    // Distance to the min_points-th nearest station (counting station i).
    let (mut lo, mut hi, mut reach) = (i, i, 0.0_f64);
    for _ in 1..options.min_points.min(n) {
        let left = (lo > 0).then(|| xi - raw[lo - 1].0);
        let right = (hi + 1 < n).then(|| raw[hi + 1].0 - xi);
        let take_left = match (left, right) {
            (Some(l), Some(r)) => l <= r,
            (Some(_), None) => true,
            (None, Some(_)) => false,
            (None, None) => break,
        };
        if take_left {
            lo -= 1;
            reach = reach.max(xi - raw[lo].0);
        } else {
            hi += 1;
            reach = reach.max(raw[hi].0 - xi);
        }
    }
    let radius = options.half_window_m.max(reach / MIN_POINTS_REACH);
    // Centre on the station (x and y) and scale x by the window so the 3×3
    // normal equations have entries of order one.
    let mut m = Moments::default();
    for &(x, y) in raw[..=i].iter().rev().take_while(|p| xi - p.0 < radius) {
        m.add((x - xi) / radius, y - yi);
    }
    for &(x, y) in raw[i + 1..].iter().take_while(|p| p.0 - xi < radius) {
        m.add((x - xi) / radius, y - yi);
    }
    let s = m.s;
    let normal = [[s[0], s[1], s[2]], [s[1], s[2], s[3]], [s[2], s[3], s[4]]];
    let jet = solve3(normal, m.t).map(|c| Jet {
        y_m: yi + c[0],
        d1: c[1] / radius,
        d2_per_m: 2.0 * c[2] / (radius * radius),
    });
    match jet {
        Some(j) if j.y_m.is_finite() && j.d1.is_finite() && j.d2_per_m.is_finite() => Ok(j),
        _ => {
            Err(Error::InvalidProfile { reason: format!("the local fit around x = {xi} m failed (values too large?)") })
        }
    }
}

/// Solves a 3×3 system by Gaussian elimination with partial pivoting.
///
/// Written by hand: it is called once per station with a matrix whose
/// condition number is modest (tens in the interior, ~10³ for a one-sided
/// window) because x is centred and scaled, and a linear-algebra dependency
/// in the core crate is not worth twelve lines. Returns `None` when singular.
fn solve3(mut a: [[f64; 3]; 3], mut b: [f64; 3]) -> Option<[f64; 3]> {
    let scale = a.iter().flatten().fold(0.0_f64, |m, v| m.max(v.abs()));
    if !(scale.is_finite() && scale > 0.0) {
        return None;
    }
    for col in 0..3 {
        let pivot = (col..3).max_by(|&p, &q| a[p][col].abs().total_cmp(&a[q][col].abs()))?;
        if a[pivot][col].abs() <= f64::EPSILON * scale {
            return None;
        }
        a.swap(col, pivot);
        b.swap(col, pivot);
        let (pivot_row, rest) = a.split_at_mut(col + 1);
        let pivot_row = pivot_row[col];
        for (offset, row) in rest.iter_mut().enumerate() {
            let f = row[col] / pivot_row[col];
            for (v, p) in row.iter_mut().zip(pivot_row).skip(col) {
                *v -= f * p;
            }
            b[col + 1 + offset] -= f * b[col];
        }
    }
    let mut x = [0.0; 3];
    for row in (0..3).rev() {
        let tail: f64 = (row + 1..3).map(|k| a[row][k] * x[k]).sum();
        x[row] = (b[row] - tail) / a[row][row];
    }
    Some(x)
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

/// sin(z)/z, with its series below 1e-4 (error < z⁴/120 ≈ 1e-18).
fn sinc(z: f64) -> f64 {
    if z.abs() < 1e-4 {
        1.0 - z * z / 6.0
    } else {
        z.sin() / z
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// xorshift64*: a tiny deterministic PRNG for survey noise.
    struct Rng(u64);

    impl Rng {
        fn new(seed: u64) -> Self {
            Self(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
        }
        /// Uniform in [−1, 1).
        fn unit(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            let r = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
            (r >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        }
    }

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
    /// 0.01 m grid at least one half-window from the ends.
    fn circle_errors(points: &[(f64, f64)], options: &SmoothingOptions) -> (f64, f64) {
        let p = MeasuredProfile::fit(points, options).unwrap();
        let (mut curv, mut slope) = (0.0_f64, 0.0_f64);
        let h = options.half_window_m;
        let steps = ((12.0 - 2.0 * h) / 0.01).round() as usize;
        for k in 0..=steps {
            let x = h + 0.01 * k as f64;
            let e = p.eval(x);
            curv = curv.max((e.curvature_per_m - 0.1).abs() / 0.1);
            let exact_deg = circle(x).1.atan().to_degrees();
            slope = slope.max((e.angle_rad().to_degrees() - exact_deg).abs());
        }
        (curv, slope)
    }

    #[test]
    fn noisy_circle_acceptance() {
        // Acceptance: ±1 cm uniform noise every 0.1 m on R = 10 m, default
        // smoothing: κ within 5 % of 0.1/m and slope within 0.5° one
        // half-window away from the ends, on a 0.01 m grid (between stations
        // too). The worst case over these seeds is printed: ≈4 % for κ (1.4 %
        // bias plus noise, σ_κ ≈ 1 %, taken at its maximum over ≈1000
        // correlated points per seed) and ≈0.4° for the slope (mostly the
        // deterministic h²y‴ bias where the circle is steepest).
        let options = SmoothingOptions::default();
        let (mut worst_curv, mut worst_slope) = (0.0_f64, 0.0_f64);
        for seed in 1..=20 {
            let (c, s) = circle_errors(&noisy_circle(seed, 0.01), &options);
            assert!(c < 0.05, "seed {seed}: curvature error {:.2} %", 100.0 * c);
            assert!(s < 0.5, "seed {seed}: slope error {s:.3}°");
            worst_curv = worst_curv.max(c);
            worst_slope = worst_slope.max(s);
        }
        println!(
            "noisy circle, default smoothing, 20 seeds: max curvature error {:.2} %, max slope error {:.4}°",
            100.0 * worst_curv,
            worst_slope
        );
    }

    #[test]
    fn noise_free_circle_bias_is_small() {
        // Without noise only the smoothing bias remains: ≈(h/R)²/5 in y″ at
        // the bottom (1.4 % measured in κ with h = 2.5 m), and a slope bias
        // of order h²y‴/10 where the circle steepens (0.3° measured).
        let (c, s) = circle_errors(&noisy_circle(1, 0.0), &SmoothingOptions::default());
        println!("noise-free circle: κ bias {:.2} %, slope bias {s:.3}°", 100.0 * c);
        assert!(c < 0.02, "curvature bias {:.3} %", 100.0 * c);
        assert!(s < 0.4, "slope bias {s}°");
    }

    #[test]
    fn straight_line_is_exact() {
        // A quadratic fit reproduces a line exactly; only rounding (≈1e-14)
        // remains, so 1e-9 is generous. Uneven spacing on purpose.
        let pts: Vec<(f64, f64)> = (0..40)
            .map(|i| {
                let x = 0.3 * i as f64 + 0.05 * ((i * 7) % 5) as f64;
                (x, 2.0 - 0.45 * x)
            })
            .collect();
        let p = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
        for k in 0..=120 {
            let x = p.x_start_m() + (p.x_end_m() - p.x_start_m()) * k as f64 / 120.0;
            let e = p.eval(x);
            assert!((e.slope + 0.45).abs() < 1e-9, "slope {} at {x}", e.slope);
            assert!(e.curvature_per_m.abs() < 1e-9, "curvature {} at {x}", e.curvature_per_m);
            assert!((e.y_m - (2.0 - 0.45 * x)).abs() < 1e-9);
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
        // A parabola is reproduced exactly by the local quadratic, even at
        // the one-sided ends: slope 3 at x = 3.
        assert!((end.slope - 3.0).abs() < 1e-9);
    }

    #[test]
    fn duplicates_are_merged_to_the_mean() {
        let pts = [(0.0, 0.0), (1.0, 1.0), (1.0, 3.0), (1.0 + 1e-10, 2.0), (2.0, 0.0), (3.0, 1.0)];
        let p = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
        assert_eq!(p.stations_m(), &[0.0, 1.0, 2.0, 3.0]);
        assert_eq!(p.raw_points_m()[1], (1.0, 2.0));
        // A vertical step: finite, steep, no panic.
        let step = [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (2.0, -1.0), (3.0, -1.0), (4.0, -1.0)];
        let p = MeasuredProfile::fit(&step, &SmoothingOptions { half_window_m: 1.0, min_points: 3 }).unwrap();
        assert_eq!(p.raw_points_m()[2], (2.0, -0.5));
        let e = p.eval(2.0);
        assert!(e.slope < -0.3 && e.y_m.is_finite() && e.curvature_per_m.is_finite());
    }

    #[test]
    fn uneven_spacing_on_a_parabola() {
        // y = x²/20 has y″ = 0.1 exactly; a local quadratic reproduces it
        // whatever the spacing, so only rounding remains (1e-9).
        let xs = [0.0, 0.05, 0.4, 0.45, 1.3, 2.0, 2.1, 2.15, 3.7, 4.0, 5.5, 5.6, 7.0, 8.8, 9.0];
        let pts: Vec<(f64, f64)> = xs.iter().map(|&x| (x, x * x / 20.0)).collect();
        let p = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
        for k in 0..=90 {
            let x = 0.1 * k as f64;
            let e = p.eval(x);
            let exact = curvature(x / 10.0, 0.1);
            assert!((e.curvature_per_m - exact).abs() < 1e-9, "κ {} vs {exact} at {x}", e.curvature_per_m);
            assert!((e.slope - x / 10.0).abs() < 1e-9);
        }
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
        let err = MeasuredProfile::fit(&[(0.0, 0.0), (1.0, 0.0), (1.0, 2.0)], &o).unwrap_err();
        assert_eq!(err, Error::TooFewPoints { needed: 3, got: 2 });
        assert!(MeasuredProfile::fit(&[], &o).is_err());
        let bad = SmoothingOptions { half_window_m: 0.0, ..o };
        assert!(matches!(
            MeasuredProfile::fit(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)], &bad),
            Err(Error::OutOfRange { .. })
        ));
        let bad = SmoothingOptions { min_points: 2, ..o };
        assert!(matches!(
            MeasuredProfile::fit(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)], &bad),
            Err(Error::OutOfRange { .. })
        ));
        let bad = SmoothingOptions { half_window_m: f64::NAN, ..o };
        assert!(matches!(
            MeasuredProfile::fit(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)], &bad),
            Err(Error::NotFinite { .. })
        ));
    }

    #[test]
    fn pieces_join_continuously() {
        // Left and right pieces evaluated exactly at a station agree to
        // rounding (every interpolant passes through the station's y, y′,
        // y″ from both sides); 1e-9 is many roundings of order-one values.
        let pts = noisy_circle(7, 0.01);
        let p = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
        for k in 1..p.stations_m().len() - 1 {
            let x = p.stations_m()[k];
            let (l, r) = (p.eval_piece(k - 1, x), p.eval_piece(k, x));
            assert!((l.y_m - r.y_m).abs() < 1e-9, "y jumps at {x}");
            assert!((l.slope - r.slope).abs() < 1e-9, "slope jumps at {x}");
            assert!((l.curvature_per_m - r.curvature_per_m).abs() < 1e-8, "κ jumps at {x}");
        }
        // And through the public eval just either side of a station.
        let x = p.stations_m()[60];
        let (l, r) = (p.eval(x - 1e-9), p.eval(x + 1e-9));
        assert!((l.curvature_per_m - r.curvature_per_m).abs() < 1e-6);
        assert!((l.slope - r.slope).abs() < 1e-8);
    }

    #[test]
    fn no_panics_on_awkward_inputs() {
        let o = SmoothingOptions::default();
        // Three points only.
        let p = MeasuredProfile::fit(&[(0.0, 0.0), (1.0, 1.0), (2.0, 0.0)], &o).unwrap();
        assert!((p.curvature_per_m(1.0) + 2.0).abs() < 1e-9); // y = 2x − x², y″ = −2 at the top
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

    #[test]
    #[ignore = "prints the accuracy of several windows; run with --ignored --nocapture"]
    fn window_study() {
        for h in [1.5, 2.0, 2.5, 3.0] {
            let o = SmoothingOptions { half_window_m: h, min_points: 7 };
            let (mut c, mut s) = (0.0_f64, 0.0_f64);
            for seed in 1..=50 {
                let (ci, si) = circle_errors(&noisy_circle(seed, 0.01), &o);
                c = c.max(ci);
                s = s.max(si);
            }
            let (bias, _) = circle_errors(&noisy_circle(1, 0.0), &o);
            println!(
                "h = {h} m: bias {:.2} %, max κ error {:.2} %, max slope error {:.4}°",
                100.0 * bias,
                100.0 * c,
                s
            );
        }
    }
}
