//! Analytic profiles built from straight lines, circular arcs and clothoids
//! joined end to end.

use super::{Line, Profile, SurfacePoint};
use crate::error::{finite, positive, Error, Result};
use crate::numerics::quadrature;

/// Steepest tangent angle a y(x) piece may reach, rad (89°): a y(x)
/// description cannot represent a vertical wall.
pub const MAX_ANGLE_RAD: f64 = 89.0 * std::f64::consts::PI / 180.0;

/// Clothoid table panel length, m: 5-point Gauss–Legendre on 0.25 m panels of
/// cos/sin of a quadratic angle is exact to ~1e-15 m.
const CLOTHOID_PANEL_M: f64 = 0.25;
/// Newton iterations cap when inverting x(s) on a clothoid (quadratic
/// convergence from a first-order guess needs 3–4).
const CLOTHOID_NEWTON_MAX: usize = 30;
/// Newton step below which x(s) on a clothoid counts as inverted, m (the
/// table's quadrature is exact to ~1e-15 m; 1e-13 m is a few ulps at 100 m).
const CLOTHOID_NEWTON_TOL_M: f64 = 1e-13;
/// Largest gap in x between one segment's end and the next one's start, m:
/// a builder's computed ends agree to rounding; more is a broken profile.
const JOIN_X_TOL_M: f64 = 1e-9;
/// Largest jump in height where two segments join, m: an arc or clothoid's
/// end height comes from a quadrature (exact to ~1e-12 m); a micrometre
/// step is no surface a rider feels, a larger one is a broken profile.
const JOIN_Y_TOL_M: f64 = 1e-6;

/// One analytic piece of a [`Piecewise`] profile.
#[derive(Debug, Clone, PartialEq)]
pub enum Segment {
    /// Straight line from (x0, y0) to x1 with slope dy/dx.
    Line {
        /// Start x, m.
        x0: f64,
        /// Start y, m.
        y0: f64,
        /// End x, m.
        x1: f64,
        /// dy/dx.
        slope: f64,
    },
    /// Circular arc of `radius` about (xc, yc) between x0 and x1: concave up
    /// (below the centre) or concave down (above it).
    Arc {
        /// Start x, m.
        x0: f64,
        /// End x, m.
        x1: f64,
        /// Centre x, m.
        xc: f64,
        /// Centre y, m.
        yc: f64,
        /// Radius, m.
        radius: f64,
        /// True for a transition-like arc (κ = +1/R).
        concave_up: bool,
    },
    /// Clothoid (curvature linear in arc length).
    Clothoid(Clothoid),
}

/// A clothoid piece: θ(s) = θ₀ + κ₀ s + (κ₁ − κ₀) s² / (2L), 0 ≤ s ≤ L.
#[derive(Debug, Clone, PartialEq)]
pub struct Clothoid {
    angle0_rad: f64,
    k0_per_m: f64,
    k1_per_m: f64,
    length_m: f64,
    /// Knots (s, x, y) every [`CLOTHOID_PANEL_M`].
    knots: Vec<(f64, f64, f64)>,
}

impl Clothoid {
    fn new(start: (f64, f64), angle0_rad: f64, k0_per_m: f64, k1_per_m: f64, length_m: f64) -> Result<Self> {
        positive("clothoid length_m", length_m)?;
        finite("clothoid curvature", k0_per_m)?;
        finite("clothoid curvature", k1_per_m)?;
        let mut c = Self { angle0_rad, k0_per_m, k1_per_m, length_m, knots: Vec::new() };
        // Extreme angles occur at the ends or at the vertex of the quadratic.
        let mut extremes = vec![c.angle(0.0), c.angle(length_m)];
        if k1_per_m != k0_per_m {
            let s_v = -k0_per_m * length_m / (k1_per_m - k0_per_m);
            if (0.0..=length_m).contains(&s_v) {
                extremes.push(c.angle(s_v));
            }
        }
        if let Some(a) = extremes.into_iter().find(|a| a.abs() >= MAX_ANGLE_RAD) {
            return Err(Error::InvalidProfile {
                reason: format!("a clothoid would turn to {:.1}°, steeper than 89°", a.to_degrees()),
            });
        }
        let n = (length_m / CLOTHOID_PANEL_M).ceil().max(1.0) as usize;
        let (mut x, mut y) = start;
        c.knots.push((0.0, x, y));
        for i in 0..n {
            let (sa, sb) = (length_m * i as f64 / n as f64, length_m * (i + 1) as f64 / n as f64);
            x += quadrature::gauss_legendre(|s| c.angle(s).cos(), sa, sb, 1.0);
            y += quadrature::gauss_legendre(|s| c.angle(s).sin(), sa, sb, 1.0);
            c.knots.push((sb, x, y));
        }
        Ok(c)
    }
    fn angle(&self, s: f64) -> f64 {
        self.angle0_rad + self.k0_per_m * s + 0.5 * (self.k1_per_m - self.k0_per_m) * s * s / self.length_m
    }
    fn curvature(&self, s: f64) -> f64 {
        self.k0_per_m + (self.k1_per_m - self.k0_per_m) * s / self.length_m
    }
    fn x0(&self) -> f64 {
        self.knots[0].1
    }
    fn x1(&self) -> f64 {
        self.knots[self.knots.len() - 1].1
    }
    fn end(&self) -> (f64, f64) {
        let k = self.knots[self.knots.len() - 1];
        (k.1, k.2)
    }
    /// Arc length s at horizontal position x, and the knot it is measured from.
    fn s_at(&self, x: f64) -> (f64, usize) {
        let i = match self.knots.binary_search_by(|k| k.1.total_cmp(&x)) {
            Ok(i) => i,
            Err(i) => i.saturating_sub(1),
        }
        .min(self.knots.len() - 2);
        let (si, xi, _) = self.knots[i];
        let mut s = si + (x - xi) / self.angle(si).cos();
        for _ in 0..CLOTHOID_NEWTON_MAX {
            let fx = xi + quadrature::gauss_legendre(|u| self.angle(u).cos(), si, s, 1.0) - x;
            let ds = fx / self.angle(s).cos();
            s -= ds;
            if ds.abs() < CLOTHOID_NEWTON_TOL_M {
                break;
            }
        }
        (s.clamp(0.0, self.length_m), i)
    }
}

impl Segment {
    fn x0(&self) -> f64 {
        match self {
            Segment::Line { x0, .. } | Segment::Arc { x0, .. } => *x0,
            Segment::Clothoid(c) => c.x0(),
        }
    }
    fn x1(&self) -> f64 {
        match self {
            Segment::Line { x1, .. } | Segment::Arc { x1, .. } => *x1,
            Segment::Clothoid(c) => c.x1(),
        }
    }
    fn eval(&self, x: f64) -> SurfacePoint {
        match self {
            Segment::Line { x0, y0, slope, .. } => {
                SurfacePoint { y_m: y0 + slope * (x - x0), slope: *slope, curvature_per_m: 0.0 }
            }
            Segment::Arc { xc, yc, radius, concave_up, .. } => {
                let dx = x - xc;
                let root = (radius * radius - dx * dx).max(0.0).sqrt();
                if *concave_up {
                    SurfacePoint { y_m: yc - root, slope: dx / root, curvature_per_m: 1.0 / radius }
                } else {
                    SurfacePoint { y_m: yc + root, slope: -dx / root, curvature_per_m: -1.0 / radius }
                }
            }
            Segment::Clothoid(c) => {
                let (s, i) = c.s_at(x);
                let (si, _, yi) = c.knots[i];
                let y = yi + quadrature::gauss_legendre(|u| c.angle(u).sin(), si, s, 1.0);
                SurfacePoint { y_m: y, slope: c.angle(s).tan(), curvature_per_m: c.curvature(s) }
            }
        }
    }
    /// Height alone (no slope division, no clothoid tangent), m: the same
    /// arithmetic as [`Self::eval`]'s `y_m`.
    fn height_m(&self, x: f64) -> f64 {
        match self {
            Segment::Line { x0, y0, slope, .. } => y0 + slope * (x - x0),
            Segment::Arc { xc, yc, radius, concave_up, .. } => {
                let dx = x - xc;
                let root = (radius * radius - dx * dx).max(0.0).sqrt();
                if *concave_up {
                    yc - root
                } else {
                    yc + root
                }
            }
            Segment::Clothoid(_) => self.eval(x).y_m,
        }
    }
    /// Arc length from the segment's start to x, m.
    fn arc_length_to(&self, x: f64) -> f64 {
        match self {
            Segment::Line { x0, slope, .. } => (x - x0) * slope.hypot(1.0),
            Segment::Arc { x0, xc, radius, concave_up, .. } => {
                let a = |xx: f64| ((xx - xc) / radius).clamp(-1.0, 1.0).asin();
                let d = radius * (a(x) - a(*x0));
                if *concave_up {
                    d
                } else {
                    d.abs()
                }
            }
            Segment::Clothoid(c) => c.s_at(x).0,
        }
    }
}

/// A profile made of [`Segment`]s, contiguous in x and continuous in height.
/// Slope is continuous where the builder joined pieces tangentially; a
/// deliberate kink (a tabletop knuckle) comes from [`PiecewiseBuilder::kink_to_angle`].
#[derive(Debug, Clone, PartialEq)]
pub struct Piecewise {
    segments: Vec<Segment>,
    /// Its convex kinks ([`Profile::convex_corners`]), once: every flight
    /// over it asks for them.
    corners: Vec<super::ConvexCorner>,
}

impl Piecewise {
    /// Builds from segments, checking they are contiguous in x and height.
    ///
    /// # Errors
    /// `InvalidProfile` for an empty list, a gap, an overlap or a height step.
    pub fn from_segments(segments: Vec<Segment>) -> Result<Self> {
        if segments.is_empty() {
            return Err(Error::InvalidProfile { reason: "no segments".into() });
        }
        for (i, w) in segments.windows(2).enumerate() {
            let (a, b) = (&w[0], &w[1]);
            if (a.x1() - b.x0()).abs() > JOIN_X_TOL_M {
                return Err(Error::InvalidProfile {
                    reason: format!(
                        "segment {} ends at x = {} m but segment {} starts at x = {} m",
                        i + 1,
                        a.x1(),
                        i + 2,
                        b.x0()
                    ),
                });
            }
            let (ya, yb) = (a.eval(a.x1()).y_m, b.eval(b.x0()).y_m);
            if (ya - yb).abs() > JOIN_Y_TOL_M {
                return Err(Error::InvalidProfile {
                    reason: format!("height jumps from {ya} m to {yb} m at x = {} m", a.x1()),
                });
            }
        }
        if let Some(s) = segments.iter().find(|s| s.x1().is_nan() || s.x1() <= s.x0()) {
            return Err(Error::InvalidProfile {
                reason: format!(
                    "a part of it has no length (from x = {} m to x = {} m)",
                    crate::ranges::readable(s.x0()),
                    crate::ranges::readable(s.x1())
                ),
            });
        }
        let mut profile = Self { segments, corners: Vec::new() };
        profile.corners = super::convex_kinks(&profile);
        Ok(profile)
    }
    /// The pieces.
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }
    fn index(&self, x: f64) -> usize {
        self.segments.partition_point(|s| s.x1() < x).min(self.segments.len() - 1)
    }
    /// End point (x, y), m.
    pub fn end_point_m(&self) -> (f64, f64) {
        let x = self.x_end_m();
        (x, self.height_m(x))
    }
}

impl Profile for Piecewise {
    fn x_start_m(&self) -> f64 {
        self.segments[0].x0()
    }
    fn x_end_m(&self) -> f64 {
        self.segments[self.segments.len() - 1].x1()
    }
    fn eval(&self, x_m: f64) -> SurfacePoint {
        super::with_end_tangents(x_m, self.x_start_m(), self.x_end_m(), |x| self.segments[self.index(x)].eval(x))
    }
    /// Straight where one line segment covers [x0, x1] (beyond the ends,
    /// where the profile follows its end tangents, the end segment's line).
    fn straight_between(&self, x0_m: f64, x1_m: f64) -> Option<Line> {
        let i = self.index(x0_m);
        if i != self.index(x1_m) {
            return None;
        }
        match self.segments[i] {
            Segment::Line { x0, y0, x1, slope } => Some(Line { x0, x1, y0, slope }),
            _ => None,
        }
    }
    fn height_m(&self, x_m: f64) -> f64 {
        if x_m < self.x_start_m() || x_m > self.x_end_m() {
            return self.eval(x_m).y_m;
        }
        self.segments[self.index(x_m)].height_m(x_m)
    }
    /// The segment's own formula: a line, the whole circle, the clothoid
    /// with its curvature still linear in arc length.
    /// Far past its ends a piece's formula can fail (a circle beyond its
    /// vertical tangent, a clothoid turned past 89°): there, the profile's
    /// own value.
    fn eval_continued(&self, piece_x_m: f64, x_m: f64) -> SurfacePoint {
        if !(self.x_start_m()..=self.x_end_m()).contains(&piece_x_m) {
            return self.eval(x_m);
        }
        super::continued_or(self.segments[self.index(piece_x_m)].eval(x_m), || self.eval(x_m))
    }
    /// The segment of each x found by walking forward from the last one's.
    fn heights_ascending_m(&self, xs_m: &[f64], out: &mut Vec<f64>) {
        let (a, b, last) = (self.x_start_m(), self.x_end_m(), self.segments.len() - 1);
        let mut i = 0;
        out.extend(xs_m.iter().map(|&x| {
            if !(a..=b).contains(&x) {
                return self.height_m(x);
            }
            while i < last && self.segments[i].x1() < x {
                i += 1;
            }
            self.segments[i].height_m(x)
        }));
    }
    fn breakpoints_m(&self) -> Vec<f64> {
        self.segments.iter().skip(1).map(Segment::x0).collect()
    }
    fn convex_corners(&self) -> std::borrow::Cow<'_, [super::ConvexCorner]> {
        std::borrow::Cow::Borrowed(&self.corners)
    }
    fn arc_length_m(&self, x0_m: f64, x1_m: f64) -> f64 {
        let (x0_m, x1_m) = (x0_m.max(self.x_start_m()), x1_m.min(self.x_end_m()));
        if x1_m <= x0_m {
            return 0.0;
        }
        self.segments
            .iter()
            .filter(|s| s.x1() > x0_m && s.x0() < x1_m)
            .map(|s| s.arc_length_to(x1_m.min(s.x1())) - s.arc_length_to(x0_m.max(s.x0())))
            .sum()
    }
}

/// Builds a [`Piecewise`] profile like a pen: start somewhere with a heading,
/// then draw lines, arcs and clothoids, each starting where and in the
/// direction the previous one ended.
///
/// Angles are tangent angles in radians (negative descending). Errors are
/// collected and reported by [`PiecewiseBuilder::build`].
#[derive(Debug, Clone)]
pub struct PiecewiseBuilder {
    segments: Vec<Segment>,
    point: (f64, f64),
    angle_rad: f64,
    curvature_per_m: f64,
    error: Option<Error>,
}

impl PiecewiseBuilder {
    /// Starts at (x, y) m heading at `angle_rad`.
    pub fn new(x_m: f64, y_m: f64, angle_rad: f64) -> Self {
        let mut b = Self { segments: Vec::new(), point: (x_m, y_m), angle_rad, curvature_per_m: 0.0, error: None };
        b.check(finite("start x_m", x_m).and(finite("start y_m", y_m)).and(finite("start angle", angle_rad)));
        if angle_rad.abs() >= MAX_ANGLE_RAD {
            b.fail(Error::InvalidProfile {
                reason: format!("start angle {:.1}° is too steep", angle_rad.to_degrees()),
            });
        }
        b
    }
    fn check<T>(&mut self, r: Result<T>) {
        if let Err(e) = r {
            self.fail(e);
        }
    }
    fn fail(&mut self, e: Error) {
        self.error.get_or_insert(e);
    }
    /// Current end point (x, y), m.
    pub fn point_m(&self) -> (f64, f64) {
        self.point
    }
    /// Current tangent angle, rad.
    pub fn angle_rad(&self) -> f64 {
        self.angle_rad
    }
    /// A straight piece of `length_m` measured along the surface.
    pub fn line(mut self, length_m: f64) -> Self {
        self.check(positive("line length_m", length_m));
        if self.error.is_some() {
            return self;
        }
        let (x0, y0) = self.point;
        let x1 = x0 + length_m * self.angle_rad.cos();
        self.segments.push(Segment::Line { x0, y0, x1, slope: self.angle_rad.tan() });
        self.point = (x1, y0 + length_m * self.angle_rad.sin());
        self.curvature_per_m = 0.0;
        self
    }
    /// A straight piece to horizontal position `x_end_m`.
    pub fn line_to_x(self, x_end_m: f64) -> Self {
        let dx = x_end_m - self.point.0;
        let len = dx / self.angle_rad.cos();
        if dx.is_nan() || dx <= 0.0 {
            let mut s = self;
            s.fail(Error::InvalidProfile {
                reason: format!("line_to_x: x = {x_end_m} m is not after {} m", s.point.0),
            });
            return s;
        }
        self.line(len)
    }
    /// A circular arc of `radius_m` turning the heading to `end_angle_rad`
    /// (up if larger than the current angle: concave up).
    pub fn arc_to_angle(mut self, radius_m: f64, end_angle_rad: f64) -> Self {
        self.check(positive("arc radius_m", radius_m));
        self.check(finite("arc end angle", end_angle_rad));
        if end_angle_rad.abs() >= MAX_ANGLE_RAD {
            self.fail(Error::InvalidProfile {
                reason: format!("arc end angle {:.1}° is too steep", end_angle_rad.to_degrees()),
            });
        }
        if self.error.is_some() || end_angle_rad == self.angle_rad {
            return self;
        }
        let (x0, y0) = self.point;
        let (a0, a1) = (self.angle_rad, end_angle_rad);
        let up = a1 > a0;
        let (xc, yc, x1, y1) = if up {
            let (xc, yc) = (x0 - radius_m * a0.sin(), y0 + radius_m * a0.cos());
            (xc, yc, xc + radius_m * a1.sin(), yc - radius_m * a1.cos())
        } else {
            let (xc, yc) = (x0 + radius_m * a0.sin(), y0 - radius_m * a0.cos());
            (xc, yc, xc - radius_m * a1.sin(), yc + radius_m * a1.cos())
        };
        self.segments.push(Segment::Arc { x0, x1, xc, yc, radius: radius_m, concave_up: up });
        self.point = (x1, y1);
        self.angle_rad = a1;
        self.curvature_per_m = if up { 1.0 / radius_m } else { -1.0 / radius_m };
        self
    }
    /// A clothoid of `length_m` along which the curvature goes linearly from
    /// the current curvature to `end_curvature_per_m`.
    pub fn clothoid(mut self, length_m: f64, end_curvature_per_m: f64) -> Self {
        if self.error.is_some() {
            return self;
        }
        match Clothoid::new(self.point, self.angle_rad, self.curvature_per_m, end_curvature_per_m, length_m) {
            Ok(c) => {
                self.point = c.end();
                self.angle_rad = c.angle(length_m);
                self.curvature_per_m = end_curvature_per_m;
                self.segments.push(Segment::Clothoid(c));
            }
            Err(e) => self.fail(e),
        }
        self
    }
    /// Sets a new heading without moving: a deliberate slope discontinuity
    /// (e.g. the knuckle of a tabletop).
    pub fn kink_to_angle(mut self, angle_rad: f64) -> Self {
        self.check(finite("kink angle", angle_rad));
        if angle_rad.abs() >= MAX_ANGLE_RAD {
            self.fail(Error::InvalidProfile { reason: format!("angle {:.1}° is too steep", angle_rad.to_degrees()) });
        }
        self.angle_rad = angle_rad;
        self.curvature_per_m = 0.0;
        self
    }
    /// Finishes the profile.
    ///
    /// # Errors
    /// The first error met while drawing, or `InvalidProfile` if nothing was drawn.
    pub fn build(self) -> Result<Piecewise> {
        if let Some(e) = self.error {
            return Err(e);
        }
        Piecewise::from_segments(self.segments)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn deg(d: f64) -> f64 {
        d.to_radians()
    }

    #[test]
    fn line_arc_line_is_tangent_continuous() {
        let p = PiecewiseBuilder::new(0.0, 0.0, deg(-15.0))
            .line(20.0)
            .arc_to_angle(15.0, deg(20.0))
            .line(4.0)
            .build()
            .unwrap();
        for b in p.breakpoints_m() {
            let (l, r) = (p.eval(b - 1e-9), p.eval(b + 1e-9));
            assert!((l.y_m - r.y_m).abs() < 1e-8);
            assert!((l.slope - r.slope).abs() < 1e-6, "slope jump at {b}");
        }
        // Curvature on the arc is 1/R, zero on lines.
        let mid = 0.5 * (p.breakpoints_m()[0] + p.breakpoints_m()[1]);
        assert!((p.curvature_per_m(mid) - 1.0 / 15.0).abs() < 1e-12);
        assert_eq!(p.curvature_per_m(1.0), 0.0);
        // Arc length: 20 + R·Δθ + 4.
        let total = p.arc_length_m(p.x_start_m(), p.x_end_m());
        let expect = 24.0 + 15.0 * deg(35.0);
        assert!((total - expect).abs() < 1e-9, "{total} vs {expect}");
        // Same by quadrature through the trait default.
        let q = crate::numerics::quadrature::gauss_legendre(|x| p.slope(x).hypot(1.0), 0.0, p.breakpoints_m()[0], 0.5);
        assert!((q - 20.0).abs() < 1e-9);
    }

    #[test]
    fn concave_down_arc_has_negative_curvature() {
        let p = PiecewiseBuilder::new(0.0, 0.0, 0.0).arc_to_angle(10.0, deg(-30.0)).build().unwrap();
        assert!((p.curvature_per_m(1.0) + 0.1).abs() < 1e-12);
        let (x1, y1) = p.end_point_m();
        assert!((x1 - 10.0 * deg(30.0).sin()).abs() < 1e-12);
        assert!((y1 + 10.0 * (1.0 - deg(30.0).cos())).abs() < 1e-12);
        assert!((p.angle_rad(x1) + deg(30.0)).abs() < 1e-9);
    }

    #[test]
    fn clothoid_geometry_against_closed_forms() {
        // A zero-curvature clothoid is a line.
        let p = PiecewiseBuilder::new(0.0, 0.0, deg(-10.0)).clothoid(5.0, 0.0).build().unwrap();
        let (x1, y1) = p.end_point_m();
        assert!((x1 - 5.0 * deg(10.0).cos()).abs() < 1e-12 && (y1 + 5.0 * deg(10.0).sin()).abs() < 1e-12);
        // Clothoid from 0 to κ1 over L turns by κ1 L / 2, curvature linear in s.
        let (l, k1) = (6.0, 0.1);
        let p = PiecewiseBuilder::new(0.0, 0.0, 0.0).clothoid(l, k1).build().unwrap();
        let x_end = p.x_end_m();
        assert!((p.angle_rad(x_end) - k1 * l / 2.0).abs() < 1e-10);
        assert!((p.curvature_per_m(x_end) - k1).abs() < 1e-10);
        assert!((p.arc_length_m(0.0, x_end) - l).abs() < 1e-10);
        // Fresnel series with a = k1/L: x = s − a²s⁵/40 + a⁴s⁹/3456 − …,
        // y = as³/6 − a³s⁷/336 + a⁵s¹¹/42240 − …; the next terms are < 1e-6 m here.
        let a = k1 / l;
        let x_series = l - a.powi(2) * l.powi(5) / 40.0 + a.powi(4) * l.powi(9) / 3456.0;
        let y_series = a * l.powi(3) / 6.0 - a.powi(3) * l.powi(7) / 336.0 + a.powi(5) * l.powi(11) / 42240.0;
        assert!((x_end - x_series).abs() < 1e-6, "{x_end} vs {x_series}");
        assert!((p.height_m(x_end) - y_series).abs() < 1e-6);
    }

    #[test]
    fn clothoid_circle_clothoid_is_curvature_continuous() {
        let k = 1.0 / 20.0;
        let p = PiecewiseBuilder::new(0.0, 0.0, deg(-15.0))
            .clothoid(5.0, k)
            .arc_to_angle(20.0, deg(10.0))
            .clothoid(5.0, 0.0)
            .build()
            .unwrap();
        for b in p.breakpoints_m() {
            let (l, r) = (p.eval(b - 1e-7), p.eval(b + 1e-7));
            assert!((l.curvature_per_m - r.curvature_per_m).abs() < 1e-6, "κ jump at {b}");
            assert!((l.slope - r.slope).abs() < 1e-6);
        }
        let end_angle = p.angle_rad(p.x_end_m()).to_degrees();
        assert!((end_angle - (10.0 + 5.0 * k / 2.0 * 180.0 / std::f64::consts::PI)).abs() < 1e-6);
    }

    #[test]
    fn bad_pieces_are_errors() {
        assert!(PiecewiseBuilder::new(0.0, 0.0, 0.0).line(-1.0).build().is_err());
        assert!(PiecewiseBuilder::new(0.0, 0.0, 0.0).arc_to_angle(5.0, deg(95.0)).build().is_err());
        assert!(PiecewiseBuilder::new(0.0, 0.0, 0.0).clothoid(50.0, 1.0).build().is_err());
        assert!(PiecewiseBuilder::new(f64::NAN, 0.0, 0.0).line(1.0).build().is_err());
        assert!(PiecewiseBuilder::new(0.0, 0.0, 0.0).build().is_err());
    }
}
