//! Snow surfaces as functions y(x): the approach, transition, takeoff and
//! landing, analytic or measured.
//!
//! Conventions (see `conventions.md`): x horizontal, positive downhill; y
//! vertical, positive up; SI units. The tangent angle `atan(y')` is negative on
//! a descending surface. Curvature κ = y''/(1+y'²)^{3/2} is positive where the
//! surface is concave up (a transition), where it adds to the normal force.
//!
//! Every surface implements [`Profile`]. Where a flight first crosses a
//! surface from above is found in [`crate::motion::flight`], which refines a
//! sign change of `y_path − y_surface` on the integrator's dense output.

use crate::numerics::quadrature;

mod joined;
pub mod measured;
pub mod offset;
mod piecewise;
mod spline;
pub mod standard;

pub use joined::{JoinedProfile, Line};
pub use measured::{inclinometer_to_xy, project_enz, MeasuredProfile, Shape, SmoothingOptions, SurveyReport};
pub use offset::{mass_centre_at_lip_m, OffsetProfile};
pub use piecewise::{Clothoid, Piecewise, PiecewiseBuilder, Segment, MAX_ANGLE_RAD};
pub use standard::{StandardTakeoff, Tabletop};

/// Height, slope and curvature of a surface at one x.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// y(x), m.
    pub y_m: f64,
    /// dy/dx (dimensionless).
    pub slope: f64,
    /// κ = y''/(1+y'²)^{3/2}, 1/m; positive concave up.
    pub curvature_per_m: f64,
}

impl SurfacePoint {
    /// Tangent angle atan(y'), rad; negative on a descending surface.
    pub fn angle_rad(&self) -> f64 {
        self.slope.atan()
    }
}

/// A convex corner of a surface (a tabletop's knuckle, a lip): near it the
/// surface is the upper arc of the circle of radius `radius_m` round
/// (`x_m`, `y_m`) (radius 0: a kink, the surface bends at the point itself)
/// and lies below the tangents on either side. A path can clip it between
/// two landing checks, so a flight also checks its closest approach to
/// every corner it passes near ([`crate::motion::flight`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConvexCorner {
    /// Centre x, m.
    pub x_m: f64,
    /// Centre y, m.
    pub y_m: f64,
    /// Radius, m (0: a kink; an arc round the snow's corner has the rider
    /// height, at most [`MAX_CORNER_RADIUS_M`], which a flight's search
    /// relies on to find the corners near it in the x-ordered list).
    pub radius_m: f64,
}

/// Largest radius of a [`ConvexCorner`], m: the tallest rider height
/// ([`offset::MAX_RIDER_HEIGHT_M`]).
pub const MAX_CORNER_RADIUS_M: f64 = offset::MAX_RIDER_HEIGHT_M;

/// The corners of `corners` (in x order) whose centre lies within
/// [`MAX_CORNER_RADIUS_M`] of [`lo_m`, `hi_m`]: those that can reach into it,
/// found by bisection, not a walk of the list.
pub(crate) fn corners_near(corners: &[ConvexCorner], lo_m: f64, hi_m: f64) -> &[ConvexCorner] {
    let a = corners.partition_point(|c| c.x_m < lo_m - MAX_CORNER_RADIUS_M);
    let b = corners.partition_point(|c| c.x_m <= hi_m + MAX_CORNER_RADIUS_M);
    &corners[a..b.max(a)]
}

/// Where a surface may bend down, and how steep it is elsewhere
/// ([`Profile::bends`]): what a flight's landing search needs to know to
/// prove the path above the snow between two checks far apart.
///
/// Outside the ranges of `down` the surface must be continuous and a
/// convex function of x (straight, curving up, concave kinks where the
/// slope rises): a path whose own acceleration satisfies
/// y″ − H′(x) x″ ≤ 0 and that moves forward (x′ > 0) then has a height
/// c = y − H(x) above it with c″ = y″ − H″ x′² − H′ x″ ≤ 0, concave in time,
/// so positive between two times at which it is positive
/// ([`crate::motion::flight`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Bends {
    /// Closed x ranges, ascending and disjoint, that hold every place the
    /// surface may bend down or jump: its convex corners' arcs, curved
    /// pieces of unknown sign, cliffs.
    pub down: Vec<BendRange>,
    /// The steepest |dy/dx| of the surface outside `down` (∞: unknown).
    pub max_abs_slope: f64,
}

/// One range of [`Bends::down`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BendRange {
    /// Start x, m.
    pub lo_m: f64,
    /// End x, m.
    pub hi_m: f64,
    /// When one convex corner's arc decides over the range (nothing else
    /// reaches into it above the corner's centre): every
    /// point over the range that lies above the corner's centre and farther
    /// than its radius + [`ARC_CLEARANCE_M`] from it is above the surface
    /// (the arc, and the tangents it meets at its ends).
    pub arc: Option<ConvexCorner>,
}

/// How much farther than a corner's radius a point must be from its centre
/// to count as clear of the arc ([`BendRange::arc`]), m: covers the
/// tangents continuing the arc over a range's margin (a range reaches
/// 1e-6 m past the arc's ends, where a tangent rises above the circle by
/// (1e-6)²/2r, far less than this; the circle of radius r + 1e-6 m rises
/// above it there by at least 1e-6 m) and the rounding of the distance.
pub const ARC_CLEARANCE_M: f64 = 1e-6;

impl Bends {
    /// Nothing known: the whole line may bend down.
    pub fn unknown() -> Self {
        let all = BendRange { lo_m: f64::NEG_INFINITY, hi_m: f64::INFINITY, arc: None };
        Self { down: vec![all], max_abs_slope: f64::INFINITY }
    }
    /// From possibly overlapping, unsorted ranges: sorted, and overlapping
    /// ones merged (a merged range is no corner's arc alone).
    pub fn new(mut ranges: Vec<BendRange>, max_abs_slope: f64) -> Self {
        ranges.sort_by(|a, b| a.lo_m.total_cmp(&b.lo_m));
        let mut down: Vec<BendRange> = Vec::with_capacity(ranges.len());
        for r in ranges {
            match down.last_mut() {
                Some(last) if r.lo_m <= last.hi_m => {
                    last.hi_m = last.hi_m.max(r.hi_m);
                    last.arc = None;
                }
                _ => down.push(r),
            }
        }
        Self { down, max_abs_slope }
    }
}

/// Offset on either side of a breakpoint at which [`Profile::convex_corners`]
/// reads the slopes before and after it, m.
const CORNER_SIDE_M: f64 = 1e-9;

/// Least drop of the slope across a breakpoint that makes it a kink: a
/// smooth joint's slope changes by 2 × [`CORNER_SIDE_M`] × its curvature
/// across the two points read (under 1e-6 for curvatures up to 500 /m, so
/// a smoothed survey's nodes are not kinks), and a path can clip a kink of
/// less by under a micrometre between two checks 0.25 m apart.
const KINK_MIN_SLOPE_DROP: f64 = 1e-6;

/// The kinks among `profile`'s breakpoints where the slope drops (by more
/// than [`KINK_MIN_SLOPE_DROP`]), in x order: [`Profile::convex_corners`] by
/// default (a profile that keeps them, as [`Piecewise`] does, computes them
/// once with this).
pub(crate) fn convex_kinks<P: Profile + ?Sized>(profile: &P) -> Vec<ConvexCorner> {
    profile
        .breakpoints_m()
        .into_iter()
        .filter(|&b| profile.slope(b - CORNER_SIDE_M) - profile.slope(b + CORNER_SIDE_M) > KINK_MIN_SLOPE_DROP)
        .map(|b| ConvexCorner { x_m: b, y_m: profile.height_m(b), radius_m: 0.0 })
        .collect()
}

/// A snow surface given as y(x) over `[x_start_m, x_end_m]`.
///
/// Outside its extent a profile continues along the tangent line at the
/// nearer end (so that root finders bracketing near the ends stay finite);
/// callers that care check the extent.
pub trait Profile: Send + Sync + std::fmt::Debug {
    /// First x of the surface, m.
    fn x_start_m(&self) -> f64;
    /// Last x of the surface, m.
    fn x_end_m(&self) -> f64;
    /// Height, slope and curvature at `x_m`.
    fn eval(&self, x_m: f64) -> SurfacePoint;

    /// Height y(x), m.
    fn height_m(&self, x_m: f64) -> f64 {
        self.eval(x_m).y_m
    }
    /// The surface at `x_m` as the piece that holds `piece_x_m` goes on past
    /// its ends by its own formula (the line, the circle, the clothoid),
    /// where [`Profile::eval`] switches to the next piece or to the end
    /// tangent. A slide integrates each piece on its continuation, so that an
    /// integration stage that looks past a joint sees no jump in curvature
    /// (a jump makes the step-size control creep up to the joint in ever
    /// smaller steps). By default, `eval(x_m)`.
    fn eval_continued(&self, _piece_x_m: f64, x_m: f64) -> SurfacePoint {
        self.eval(x_m)
    }
    /// How far `y_m` is above the surface at `x_m`, m (negative below it):
    /// by default y − height. A surface may answer less where that is
    /// cheaper and the answer stays positive: a flight's landing search asks
    /// mostly where the rider is far above the snow and reads only the sign
    /// there ([`crate::motion::flight`]). At or below the surface the answer
    /// is exact (the landing is refined on it).
    fn clearance_m(&self, x_m: f64, y_m: f64) -> f64 {
        y_m - self.height_m(x_m)
    }
    /// Heights at `xs_m` (ascending, m), one per x appended to `out`: to the
    /// bit [`Profile::height_m`] at each. Profiles made of many pieces
    /// override it to walk their pieces once along the run instead of
    /// searching for the piece of every x (a design's snow accounting reads
    /// about 10 000 heights in order).
    fn heights_ascending_m(&self, xs_m: &[f64], out: &mut Vec<f64>) {
        out.extend(xs_m.iter().map(|&x| self.height_m(x)));
    }
    /// [`Profile::eval`] at `x_m` and the x of the snow point the surface
    /// stands for there: `x_m` itself for the snow (the default); for the
    /// mass-centre surface ([`OffsetProfile`]) the foot point under it, from
    /// the same evaluation. A landing reads both where it touches down. A
    /// profile that wraps a mass-centre surface must forward it (the
    /// default would put the foot under the mass centre).
    fn eval_with_foot(&self, x_m: f64) -> (SurfacePoint, f64) {
        (self.eval(x_m), x_m)
    }
    /// Slope dy/dx.
    fn slope(&self, x_m: f64) -> f64 {
        self.eval(x_m).slope
    }
    /// Tangent angle atan(y'), rad (negative descending).
    fn angle_rad(&self, x_m: f64) -> f64 {
        self.eval(x_m).angle_rad()
    }
    /// Signed curvature, 1/m (positive concave up).
    fn curvature_per_m(&self, x_m: f64) -> f64 {
        self.eval(x_m).curvature_per_m
    }
    /// The straight line this surface is on over all of [`x0_m`, `x1_m`]
    /// (ends may be infinite: the end tangents), when the surface knows it
    /// is one there (a line piece of a [`Piecewise`]); `None` (the default)
    /// says nothing. The mass-centre surface ([`OffsetProfile`]) offsets such
    /// a piece in closed form instead of searching for the foot point at
    /// every height a flight asks for.
    fn straight_between(&self, _x0_m: f64, _x1_m: f64) -> Option<Line> {
        None
    }
    /// Interior x positions (ascending) where slope or curvature may jump:
    /// joints between pieces. Integrators restart there.
    fn breakpoints_m(&self) -> Vec<f64> {
        Vec::new()
    }
    /// The surface's convex corners, in x order. By default the kinks among
    /// [`Self::breakpoints_m`] where the slope drops (the mass-centre
    /// surface, [`OffsetProfile`], has arcs instead, and keeps them).
    fn convex_corners(&self) -> std::borrow::Cow<'_, [ConvexCorner]> {
        std::borrow::Cow::Owned(convex_kinks(self))
    }
    /// Where the surface may bend down ([`Bends`]). By default nothing is
    /// known (the landing search then checks at its even spacing throughout).
    fn bends(&self) -> std::borrow::Cow<'_, Bends> {
        std::borrow::Cow::Owned(Bends::unknown())
    }
    /// Arc length between `x0_m` and `x1_m` (x0 ≤ x1), m: ∫ sqrt(1+y'²) dx by
    /// composite Gauss–Legendre quadrature split at the breakpoints.
    fn arc_length_m(&self, x0_m: f64, x1_m: f64) -> f64 {
        let mut knots = vec![x0_m];
        knots.extend(self.breakpoints_m().into_iter().filter(|&b| b > x0_m && b < x1_m));
        knots.push(x1_m);
        knots.windows(2).map(|w| quadrature::gauss_legendre(|x| self.slope(x).hypot(1.0), w[0], w[1], 0.5)).sum()
    }
}

/// A profile evaluated by `inside` on [a, b] and continued beyond its ends
/// along the tangent line there (the [`Profile`] convention), curvature 0
/// outside: the one end-tangent extension of every surface (piecewise,
/// measured and computed).
pub(crate) fn with_end_tangents(x_m: f64, a: f64, b: f64, inside: impl Fn(f64) -> SurfacePoint) -> SurfacePoint {
    let end = if x_m < a {
        a
    } else if x_m > b {
        b
    } else {
        return inside(x_m);
    };
    let p = inside(end);
    SurfacePoint { y_m: p.y_m + p.slope * (x_m - end), slope: p.slope, curvature_per_m: 0.0 }
}

/// A piece's formula evaluated past its ends (`continued`), unless it has
/// failed there (not finite, or steeper than [`MAX_ANGLE_RAD`]: a circle
/// beyond its vertical tangent, a clothoid or cubic turned too far), then
/// `fallback` (the profile's own value): what [`Profile::eval_continued`]
/// implementations return.
pub(crate) fn continued_or(continued: SurfacePoint, fallback: impl FnOnce() -> SurfacePoint) -> SurfacePoint {
    let p = continued;
    if p.y_m.is_finite() && p.curvature_per_m.is_finite() && p.slope.abs() <= MAX_ANGLE_RAD.tan() {
        p
    } else {
        fallback()
    }
}

/// Profiles behind a reference or a box: every method goes to the pointee,
/// so its overrides (a height without the slope, its straight pieces) are
/// kept. One macro for both, so a method added to [`Profile`] is forwarded
/// by both or neither.
macro_rules! forward_profile {
    ($($pointer:ty),*) => {$(
        impl<P: Profile + ?Sized> Profile for $pointer {
            fn x_start_m(&self) -> f64 {
                (**self).x_start_m()
            }
            fn x_end_m(&self) -> f64 {
                (**self).x_end_m()
            }
            fn eval(&self, x_m: f64) -> SurfacePoint {
                (**self).eval(x_m)
            }
            fn height_m(&self, x_m: f64) -> f64 {
                (**self).height_m(x_m)
            }
            fn heights_ascending_m(&self, xs_m: &[f64], out: &mut Vec<f64>) {
                (**self).heights_ascending_m(xs_m, out)
            }
            fn clearance_m(&self, x_m: f64, y_m: f64) -> f64 {
                (**self).clearance_m(x_m, y_m)
            }
            fn eval_with_foot(&self, x_m: f64) -> (SurfacePoint, f64) {
                (**self).eval_with_foot(x_m)
            }
            fn eval_continued(&self, piece_x_m: f64, x_m: f64) -> SurfacePoint {
                (**self).eval_continued(piece_x_m, x_m)
            }
            fn straight_between(&self, x0_m: f64, x1_m: f64) -> Option<Line> {
                (**self).straight_between(x0_m, x1_m)
            }
            fn breakpoints_m(&self) -> Vec<f64> {
                (**self).breakpoints_m()
            }
            fn convex_corners(&self) -> std::borrow::Cow<'_, [ConvexCorner]> {
                (**self).convex_corners()
            }
            fn bends(&self) -> std::borrow::Cow<'_, Bends> {
                (**self).bends()
            }
            fn arc_length_m(&self, x0_m: f64, x1_m: f64) -> f64 {
                (**self).arc_length_m(x0_m, x1_m)
            }
        }
    )*};
}

forward_profile!(&P, Box<P>);
