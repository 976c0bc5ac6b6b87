//! Constant-EFH landing surfaces: Eq. 20 ("safe slope differential equation")
//! integrated backward from a boundary condition, and Eq. 14 to check any
//! landing surface.
//!
//! Conventions: origin at the takeoff lip, x horizontal and positive downhill,
//! y positive up (a landing below the lip has y < 0), SI units, angles in
//! radians. θ_T (`takeoff_angle_rad`) is positive for a ramp rising toward the
//! lip. A jumper leaving the lip at speed v₀ and angle θ_T without drag follows
//! Eq. 13, y = x tanθ_T − g x² / (2 v₀² cos²θ_T), and reaches a point (x, y)
//! with
//!
//! * path slope `2y/x − tanθ_T` (the landing angle θ_J = atan of it),
//! * speed²/2g = E(x, y) = x² / (4 cos²θ_T (x tanθ_T − y)) − y (energy height),
//!
//! so the equivalent fall height on a surface of slope y' is
//! E sin²(θ_J − atan y') (Eq. 14, [`impact::efh_eq14_m`]). Solving that for y'
//! gives Eq. 20, y' = tan(θ_J + asin √(h/E)), which does not contain g or v₀:
//! a surface satisfying it gives every drag-free landing the same EFH h.
//!
//! # Why backward, and where the surface starts
//! Eq. 20 is a first-order ODE with one free boundary value y_L(x_F), so it
//! has a one-parameter family of solutions (the "leaves of a book" of
//! Figs. 7–8). Toward the lip the leaves crowd together near the "singular
//! point" (0, −h): integrated *backward* from (x_F, y_F) neighbouring
//! solutions converge, so errors shrink, whereas integrated forward from near
//! the lip they fan out and the problem is ill-conditioned (ref. 22 of the
//! paper).
//!
//! Through (0, −h) runs the limit curve E(x, y) = h (close to the lip,
//! y + h ≈ x² / (4 cos²θ_T h)). On it a landing has only h of energy height,
//! EFH = h needs a landing perpendicular to the path, and the arcsine's
//! derivative is infinite; above it every landing has EFH < h whatever the
//! surface does. The backward integration therefore ends where the surface
//! meets that curve ([`EdgeReason::SingularPoint`]) or, if it passes just
//! below (0, −h), at the lip itself ([`EdgeReason::NearLip`]). For the
//! paper's books (x_F = 30 m, y_F from −12 to −6 m) the edges lie within
//! 0.04 m of the lip at θ_T = 10° and at x = 0.45–0.73 m, 0.05–0.09 m above
//! −h, at θ_T = 25°. Between the lip and the edge the designer may join
//! the two with any surface that stays above the limit curve: drag-free
//! landings there have EFH < h whatever the surface angle.
//!
//! Curvature is computed analytically by differentiating Eq. 20 along the
//! solution (y'' = ∂f/∂x + ∂f/∂y·f): a central difference of the slope would
//! amplify the dense output's ~1e-10 m error by 1/step², and near the edge
//! y'' grows like 1/√(1 − h/E), which a fixed difference step straddles.

use crate::design::extent::{
    check_boundary, integrate_surface, slope_of, ConstantEfhSurface, Limits, SlopeField, Step, SurfaceKind,
    RAMP_LINE_MARGIN_M,
};
use crate::error::{finite, positive, Error, Result};
use crate::impact;
use crate::numerics::ode::OdeOptions;
use crate::surfaces::SurfacePoint;

/// Largest takeoff angle accepted, rad (60°): steeper ramps are outside the
/// paper's design range and the funnel near the lip becomes extremely narrow.
pub const MAX_TAKEOFF_ANGLE_RAD: f64 = std::f64::consts::FRAC_PI_3;

/// The backward integration stops when h/E ≥ 1 − this: at h/E = 1 the
/// arcsine has an infinite derivative (the limit curve E = h through the
/// singular point). 1e-9 puts the edge nanometres from that curve while
/// keeping y'' ∝ 1/√(1 − h/E) finite: the curvature at the edge is large
/// but bounded (−117 1/m on the Fig. 9 surface, against −0.04 1/m a metre
/// further on).
pub const SINGULAR_MARGIN: f64 = 1e-9;

/// Closest approach to the lip, m: x = 0 divides in Eq. 20, so the backward
/// integration ends here at the latest.
const X_LIP_MIN_M: f64 = 1e-6;

/// Forward continuation stops where the surface is steeper than this, rad
/// (89°, as for any y(x) profile: y(x) cannot represent a vertical wall).
pub const MAX_FORWARD_PITCH_RAD: f64 = 89.0 * std::f64::consts::PI / 180.0;

/// Largest number of points [`EfhSurface::points`] returns (guards against a
/// tiny spacing allocating without bound).
pub const MAX_POINTS: usize = 1_000_000;

/// The design equivalent fall height h, m, as a constant or a function of x.
#[derive(Debug, Clone, PartialEq)]
pub enum EfhTarget {
    /// The same h everywhere, m (> 0).
    Constant(f64),
    /// Knots (x_m, h_m) with x strictly increasing and h > 0: h is interpolated
    /// linearly between knots and held at the first/last value before/after
    /// them. Eq. 20 with h(x) gives EFH = h(x) at each x (Sec. V: "h could in
    /// fact be a (smooth) function of x"); kinks at the knots make the
    /// curvature jump there (reported as [`Profile::breakpoints_m`](crate::surfaces::Profile::breakpoints_m)).
    Table(Vec<(f64, f64)>),
}

impl EfhTarget {
    /// h at `x_m`, m (see the variants for interpolation and extrapolation).
    pub fn at(&self, x_m: f64) -> f64 {
        self.value_and_slope(x_m).0
    }

    /// (h, dh/dx) at `x_m`; the slope is that of the knot interval to the right
    /// of a knot, 0 outside the table.
    fn value_and_slope(&self, x_m: f64) -> (f64, f64) {
        match self {
            Self::Constant(h) => (*h, 0.0),
            Self::Table(k) => {
                let (Some(first), Some(last)) = (k.first(), k.last()) else { return (f64::NAN, 0.0) };
                if x_m <= first.0 {
                    return (first.1, 0.0);
                }
                if x_m >= last.0 {
                    return (last.1, 0.0);
                }
                // First knot with x > x_m; 1 ≤ i ≤ len − 1 here.
                let i = k.partition_point(|p| p.0 <= x_m);
                let (a, b) = (k[i - 1], k[i]);
                let s = (b.1 - a.1) / (b.0 - a.0);
                (a.1 + s * (x_m - a.0), s)
            }
        }
    }

    /// Checks finiteness, h > 0 and strictly increasing x.
    ///
    /// # Errors
    /// [`Error::NotFinite`] / [`Error::OutOfRange`] naming the knot and value;
    /// an empty table is [`Error::InvalidProfile`].
    pub fn validate(&self) -> Result<()> {
        match self {
            Self::Constant(h) => positive("equivalent fall height h_m", *h).map(|_| ()),
            Self::Table(k) => {
                if k.is_empty() {
                    return Err(Error::InvalidProfile { reason: "the EFH table h(x) has no knots".into() });
                }
                for (i, &(x, h)) in k.iter().enumerate() {
                    finite("EFH table x_m", x)?;
                    positive("EFH table h_m", h)?;
                    if i > 0 && x <= k[i - 1].0 {
                        return Err(Error::OutOfRange {
                            field: "EFH table x_m",
                            value: x,
                            limit: format!("knot {} must lie beyond the previous knot at x = {} m", i + 1, k[i - 1].0),
                        });
                    }
                }
                Ok(())
            }
        }
    }

    /// Knot x positions (where dh/dx jumps), m.
    pub(crate) fn knots_m(&self) -> Vec<f64> {
        match self {
            Self::Constant(_) => Vec::new(),
            Self::Table(k) => k.iter().map(|p| p.0).collect(),
        }
    }
}

/// What to design: the takeoff angle, the EFH, and the boundary condition
/// (x_F, y_L(x_F)) the surface must pass through.
#[derive(Debug, Clone, PartialEq)]
pub struct EfhSurfaceSpec {
    /// θ_T, rad, positive rising; must be in (0, 60°].
    pub takeoff_angle_rad: f64,
    /// Design EFH h, m.
    pub efh: EfhTarget,
    /// x_F, m (> 0): the terminal point of the backward integration.
    pub end_x_m: f64,
    /// y_L(x_F), m (negative below the lip); must lie below the ramp line
    /// y = x tanθ_T and low enough that E(x_F, y_F) > h.
    pub end_y_m: f64,
    /// Continue the surface forward from x_F to this x, m (> x_F), or `None`.
    pub forward_to_x_m: Option<f64>,
    /// g, m/s²; Eq. 20 does not depend on it, takeoff speeds do.
    pub gravity_m_s2: f64,
}

impl EfhSurfaceSpec {
    /// The checks both constant-EFH surfaces share (the drag surface's spec
    /// holds this one as its `base`): θ_T, h, the boundary point, g and the
    /// forward end. Returns (θ_T, x_F, y_F).
    ///
    /// # Errors
    /// As [`Self::validate`], without the checks that depend on the model.
    pub(crate) fn validate_inputs(&self) -> Result<(f64, f64, f64)> {
        let t = finite("takeoff_angle_rad", self.takeoff_angle_rad)?;
        if !(t > 0.0 && t <= MAX_TAKEOFF_ANGLE_RAD) {
            return Err(Error::OutOfRange {
                field: "takeoff_angle_rad",
                value: t,
                limit: format!("the takeoff angle {:.3}° must be above 0° and at most 60°", t.to_degrees()),
            });
        }
        self.efh.validate()?;
        let x = positive("end_x_m", self.end_x_m)?;
        let y = finite("end_y_m", self.end_y_m)?;
        positive("gravity_m_s2", self.gravity_m_s2)?;
        if let Some(xf) = self.forward_to_x_m {
            finite("forward_to_x_m", xf)?;
            if xf <= x {
                return Err(Error::OutOfRange {
                    field: "forward_to_x_m",
                    value: xf,
                    limit: format!("must be beyond the boundary point x_F = {x} m"),
                });
            }
        }
        Ok((t, x, y))
    }

    /// The boundary point must lie below the ramp line (x tanθ_T − y > 0): no
    /// jump without pop reaches a point on or above it, with or without drag.
    ///
    /// # Errors
    /// [`Error::BoundaryAboveRampLine`].
    pub(crate) fn check_below_ramp_line(&self) -> Result<()> {
        let ramp_y_m = self.end_x_m * self.takeoff_angle_rad.tan();
        if ramp_y_m - self.end_y_m <= 0.0 {
            return Err(Error::BoundaryAboveRampLine {
                x_m: self.end_x_m,
                y_m: self.end_y_m,
                ramp_y_m,
                takeoff_angle_rad: self.takeoff_angle_rad,
            });
        }
        Ok(())
    }

    /// Checks the inputs and that a constant-EFH surface can pass through the
    /// boundary point.
    ///
    /// # Errors
    /// * [`Error::NotFinite`] for any NaN/infinite number;
    /// * [`Error::OutOfRange`]: θ_T outside (0°, 60°], h ≤ 0, x_F ≤ 0,
    ///   g ≤ 0, `forward_to_x_m` ≤ x_F;
    /// * [`Error::BoundaryAboveRampLine`]: the boundary point is on or above
    ///   the ramp line (x tanθ_T − y ≤ 0);
    /// * [`Error::EfhTooLargeAtBoundary`]: h(x_F) ≥ E(x_F, y_F) to within
    ///   [`SINGULAR_MARGIN`] (√(h/E) ≥ 1, the arcsine of Eq. 20 is
    ///   undefined: the point is at or past the edge of the funnel);
    /// * [`Error::SurfaceVerticalAtBoundary`]: the surface there would
    ///   already be vertical.
    pub fn validate(&self) -> Result<()> {
        let (t, _, _) = self.validate_inputs()?;
        self.check_below_ramp_line()?;
        let kind = DragFree { spec: self.clone(), tan_t: t.tan(), cos2_t: t.cos().powi(2) };
        check_boundary(&kind, self, Self::limits(t))
    }

    /// Where Eq. 20's integration ends and how close to each edge it stops.
    fn limits(takeoff_angle_rad: f64) -> Limits {
        Limits { x_lip_min_m: X_LIP_MIN_M, singular_margin: SINGULAR_MARGIN, tan_t: takeoff_angle_rad.tan() }
    }
}

/// Which condition ended the backward integration toward the lip.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum EdgeReason {
    /// h/E reached 1 − [`SINGULAR_MARGIN`]: the surface met the limit curve
    /// E(x, y) = h through the singular point (0, −h), the usual outcome
    /// (see the module docs).
    SingularPoint,
    /// The surface reached the ramp line y = x tanθ_T.
    RampLine,
    /// The Eq. 20 tangent argument reached π/2 (the surface would overhang).
    Overturned,
    /// x reached the closest allowed approach to the lip (1e-6 m) with
    /// h/E still below 1: the surface passes just below (0, −h).
    NearLip,
}

/// How the forward continuation past x_F ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum ForwardEnd {
    /// Reached `forward_to_x_m`.
    Reached,
    /// The surface turned steeper than [`MAX_FORWARD_PITCH_RAD`] (89°).
    TooSteep,
    /// h(x)/E reached 1 (possible only with an increasing h(x) table).
    SingularPoint,
    /// The surface reached the ramp line.
    RampLine,
    /// The Eq. 20 tangent argument reached π/2 (the surface would overhang;
    /// possible only with a steeply increasing h(x) table).
    Overturned,
}

/// The drag-free kind of [`ConstantEfhSurface`]: Eq. 20's slope field.
/// Heights come from the integrator's dense output; slopes from Eq. 20 at
/// (x, y(x)) (so Eq. 14 gives h back to rounding), curvature from Eq. 20
/// differentiated analytically along the solution.
#[derive(Debug, Clone)]
pub struct DragFree {
    spec: EfhSurfaceSpec,
    tan_t: f64,
    cos2_t: f64,
}

/// A constant-EFH landing surface by Eq. 20 (no drag), built by
/// [`constant_efh_surface`].
pub type EfhSurface = ConstantEfhSurface<DragFree>;

/// E(x, y) = x²/(4cos²θ (x tanθ − y)) − y: the landing speed²/2g of the
/// drag-free jump through (x, y), m. Guarded for the integrator's trial stages
/// (x and x tanθ − y floored), which events keep away from the guards.
fn energy_height_m(x: f64, y: f64, tan_t: f64, cos2_t: f64) -> f64 {
    let x = x.max(X_LIP_MIN_M);
    impact::energy_height_from_rise_m(x, y, (x * tan_t - y).max(RAMP_LINE_MARGIN_M), cos2_t)
}

/// h/E clamped to [0, 1] (E ≤ 0 counts as 1): the arcsine stays defined in
/// trial stages that overshoot the edge.
fn efh_ratio(x: f64, y: f64, h: f64, tan_t: f64, cos2_t: f64) -> f64 {
    let e = energy_height_m(x, y, tan_t, cos2_t);
    if e > 0.0 {
        (h / e).clamp(0.0, 1.0)
    } else {
        1.0
    }
}

/// The Eq. 20 tangent argument θ_J + asin √(h/E), rad.
fn tangent_argument(x: f64, y: f64, h: f64, tan_t: f64, cos2_t: f64) -> f64 {
    let x = x.max(X_LIP_MIN_M);
    impact::path_angle_through_rad(x, y, tan_t) + efh_ratio(x, y, h, tan_t, cos2_t).sqrt().asin()
}

/// Eq. 20 at one point of a solution, each part computed once: the
/// surface's slope and curvature need E, h/E and the tangent argument A,
/// and evaluating the curvature through the slope, [`efh_ratio`] and
/// [`energy_height_m`] separately repeated the arctangent, the arcsine and
/// the energy height (the design's hottest function). Same arithmetic, same bits.
struct Eq20Point {
    /// x floored at [`X_LIP_MIN_M`], m.
    x: f64,
    y: f64,
    h: f64,
    /// E(x, y), m.
    e: f64,
    /// h/E clamped to [0, 1] (E ≤ 0 counts as 1).
    r: f64,
    /// The tangent argument A = θ_J + asin √(h/E), rad.
    a: f64,
    /// y' = tan A, with A kept short of ±π/2.
    slope: f64,
}

impl Eq20Point {
    fn at(x: f64, y: f64, h: f64, tan_t: f64, cos2_t: f64) -> Self {
        let x = x.max(X_LIP_MIN_M);
        let e = energy_height_m(x, y, tan_t, cos2_t);
        let r = if e > 0.0 { (h / e).clamp(0.0, 1.0) } else { 1.0 };
        let a = impact::path_angle_through_rad(x, y, tan_t) + r.sqrt().asin();
        Self { x, y, h, e, r, a, slope: slope_of(a) }
    }

    /// dA/dx along a solution of Eq. 20, 1/m, with `h_slope` = dh/dx.
    /// y'' = (1 + y'²) dA/dx and κ = cos A · dA/dx.
    fn argument_rate(&self, h_slope: f64, tan_t: f64, cos2_t: f64) -> f64 {
        let Self { x, y, h, e, r, slope: f, .. } = *self;
        let u = 2.0 * y / x - tan_t;
        let du = 2.0 * (f - y / x) / x;
        let dphi = du / (1.0 + u * u);
        let d = (x * tan_t - y).max(RAMP_LINE_MARGIN_M);
        let dd = tan_t - f;
        let de = (2.0 * x * d - x * x * dd) / (4.0 * cos2_t * d * d) - f;
        let dr = (h_slope * e - h * de) / (e * e);
        // dψ/dr = 1/(2√r √(1−r)); floors keep it finite at the (excluded) limits.
        let dpsi = dr / (2.0 * r.max(f64::MIN_POSITIVE).sqrt() * (1.0 - r).max(f64::EPSILON).sqrt());
        dphi + dpsi
    }
}

/// Designs a constant-EFH landing surface: integrates Eq. 20 backward from
/// (x_F, y_F) toward the lip until the edge of the funnel into the singular
/// point (0, −h) (or another [`EdgeReason`]), then, if `forward_to_x_m` is
/// set, forward from x_F until there or until the surface is steeper than 89°
/// ([`ForwardEnd`]). Backward because the solutions converge toward the lip
/// (see the module docs). Tolerances and the step cap come from `opts`.
///
/// # Example
/// The Fig. 9 surface: θ_T = 25°, h = 1 m, through (40 m, −10 m).
/// ```
/// use parkjump::design::efh_surface::*;
/// use parkjump::numerics::ode::OdeOptions;
/// use parkjump::surfaces::Profile;
///
/// let spec = EfhSurfaceSpec {
///     takeoff_angle_rad: 25f64.to_radians(),
///     efh: EfhTarget::Constant(1.0),
///     end_x_m: 40.0,
///     end_y_m: -10.0,
///     forward_to_x_m: None,
///     gravity_m_s2: 9.81,
/// };
/// let surface = constant_efh_surface(&spec, &OdeOptions::default())?;
/// assert_eq!(surface.edge_reason(), EdgeReason::SingularPoint);
/// let x = 20.0;
/// let p = surface.eval(x);
/// let h = parkjump::impact::efh_eq14_m(x, p.y_m, p.slope, spec.takeoff_angle_rad).unwrap();
/// assert!((h - 1.0).abs() < 1e-9);
/// // Beyond this x the surface is too steep to groom without a winch.
/// let x30 = surface.x_where_angle_reaches(30f64.to_radians())?.expect("the surface reaches 30°");
/// assert!(x30 > 20.0 && x30 < 40.0);
/// # Ok::<(), parkjump::Error>(())
/// ```
///
/// # Errors
/// As [`EfhSurfaceSpec::validate`]; [`Error::StepLimit`] if either
/// integration needs more than `opts.max_steps` steps; [`Error::NoSolution`]
/// if the integration produced no step or a NaN.
pub fn constant_efh_surface(spec: &EfhSurfaceSpec, opts: &OdeOptions) -> Result<EfhSurface> {
    spec.validate()?;
    let t = spec.takeoff_angle_rad;
    let kind = DragFree { spec: spec.clone(), tan_t: t.tan(), cos2_t: t.cos().powi(2) };
    let (steps, extent) = integrate_surface(&kind, spec, opts, EfhSurfaceSpec::limits(t))?;
    Ok(ConstantEfhSurface { kind, steps, extent })
}

/// The "leaves of a book" of Figs. 7–8: `count` constant-EFH surfaces for one
/// θ_T (rad) and h (m), with boundary conditions at x_F = `end_x_m` and y_F
/// evenly spaced over `end_y_range_m` (m, both ends included; one surface at
/// the midpoint if `count` = 1). The paper uses x_F = 30 m, y_F from −12 to
/// −6 m. Returned in the order of the range (first end first).
///
/// # Errors
/// `count` = 0 ([`Error::OutOfRange`]); any member's error from
/// [`constant_efh_surface`].
pub fn efh_surface_family(
    takeoff_angle_rad: f64,
    h_m: f64,
    end_x_m: f64,
    end_y_range_m: (f64, f64),
    count: usize,
    gravity_m_s2: f64,
    opts: &OdeOptions,
) -> Result<Vec<EfhSurface>> {
    if count == 0 {
        return Err(Error::OutOfRange {
            field: "family count",
            value: 0.0,
            limit: "at least one surface must be asked for".into(),
        });
    }
    let (a, b) = (finite("end_y_range_m.0", end_y_range_m.0)?, finite("end_y_range_m.1", end_y_range_m.1)?);
    (0..count)
        .map(|i| {
            let f = if count == 1 { 0.5 } else { i as f64 / (count - 1) as f64 };
            let spec = EfhSurfaceSpec {
                takeoff_angle_rad,
                efh: EfhTarget::Constant(h_m),
                end_x_m,
                end_y_m: a + (b - a) * f,
                forward_to_x_m: None,
                gravity_m_s2,
            };
            constant_efh_surface(&spec, opts)
        })
        .collect()
}

impl SlopeField for DragFree {
    fn tangent_argument(&self, x: f64, y: f64) -> f64 {
        tangent_argument(x, y, self.spec.efh.at(x), self.tan_t, self.cos2_t)
    }
    fn energy_height_m(&self, x: f64, y: f64) -> f64 {
        energy_height_m(x, y, self.tan_t, self.cos2_t)
    }
}

impl SurfaceKind for DragFree {
    type Spec = EfhSurfaceSpec;
    fn spec(&self) -> &EfhSurfaceSpec {
        &self.spec
    }
    fn base(&self) -> &EfhSurfaceSpec {
        &self.spec
    }
    /// Height from the step; slope from Eq. 20 at (x, y(x)); curvature
    /// κ = cos A · dA/dx from Eq. 20 differentiated along the solution.
    fn point(&self, step: &Step, x: f64) -> SurfacePoint {
        let y = step.height_m(x);
        let (h, dh) = self.spec.efh.value_and_slope(x);
        let p = Eq20Point::at(x, y, h, self.tan_t, self.cos2_t);
        let curvature = p.a.cos() * p.argument_rate(dh, self.tan_t, self.cos2_t);
        SurfacePoint { y_m: y, slope: p.slope, curvature_per_m: curvature }
    }
    /// Eq. 13 inverted, with the spec's g.
    fn takeoff_speed_through_m_s(&self, x_m: f64, y_m: f64) -> Option<f64> {
        impact::takeoff_speed_through_m_s(x_m, y_m, self.spec.takeoff_angle_rad, self.spec.gravity_m_s2)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::conditions::G_M_S2;
    use crate::numerics::root::brent;
    use crate::surfaces::Profile;

    fn deg(d: f64) -> f64 {
        d.to_radians()
    }

    /// Tight tolerances for the accuracy tests (the default is 1e-9).
    fn tight() -> OdeOptions {
        OdeOptions { rtol: 1e-10, atol: 1e-12, ..Default::default() }
    }

    /// θ_T (degrees), constant h, (x_F, y_F), no forward continuation, standard g.
    pub(crate) fn spec(theta_deg: f64, h: f64, x_f: f64, y_f: f64) -> EfhSurfaceSpec {
        EfhSurfaceSpec {
            takeoff_angle_rad: deg(theta_deg),
            efh: EfhTarget::Constant(h),
            end_x_m: x_f,
            end_y_m: y_f,
            forward_to_x_m: None,
            gravity_m_s2: G_M_S2,
        }
    }

    /// The paper's Fig. 9 surface: θ_T = 25°, h = 1 m, through (40 m, −10 m).
    fn fig9() -> EfhSurfaceSpec {
        spec(25.0, 1.0, 40.0, -10.0)
    }

    /// Stations every 0.5 m from just after the edge to x_F (inclusive).
    fn stations(s: &EfhSurface) -> Vec<f64> {
        let mut xs = vec![s.edge_x_m() + 1e-6];
        let mut x = (s.edge_x_m() / 0.5).floor() * 0.5 + 0.5;
        while x <= s.spec().end_x_m {
            xs.push(x);
            x += 0.5;
        }
        xs
    }

    /// EFH of a closed-form drag-free flight (Eqs. 10–11, not Eq. 14) landing
    /// at x on `s`: (v·n)²/2g with n the unit normal from the surface slope.
    fn efh_by_flight(s: &EfhSurface, x: f64) -> f64 {
        let th = s.spec().takeoff_angle_rad;
        let g = s.spec().gravity_m_s2;
        let p = s.eval(x);
        let v0 = impact::takeoff_speed_through_m_s(x, p.y_m, th, g).unwrap();
        let t = x / (v0 * th.cos());
        // The flight does pass through the surface point (Eq. 11).
        let y_flight = v0 * th.sin() * t - 0.5 * g * t * t;
        assert!((y_flight - p.y_m).abs() < 1e-9, "flight misses the surface at x = {x}: {y_flight} vs {}", p.y_m);
        let (vx, vy) = (v0 * th.cos(), v0 * th.sin() - g * t);
        let norm = p.slope.hypot(1.0);
        let v_n = (-p.slope * vx + vy) / norm;
        v_n * v_n / (2.0 * g)
    }

    #[test]
    fn round_trip_eq14_gives_the_design_efh() {
        // Two checks per station. (a) Eq. 14 with the surface's own slope
        // (Eq. 20 at the dense-output height): Eq. 14 inverts Eq. 20, so only
        // rounding remains (measured 8e-16 m). (b) Eq. 14 with the slope taken
        // by a central difference (±1 mm) of the *stored heights*: this checks
        // that the integrated y(x) actually satisfies Eq. 20. Its error budget:
        // dense-output height error ~rtol·|y| ≈ 1e-9 m over 2 mm gives 5e-7 in
        // slope, times ∂EFH/∂θ_L = E sin 2(θ_J − θ_L) ≲ 2√(hE) ≈ 10 m; measured
        // 4e-9 m (θ_T = 25°) and 6e-9 m (θ_T = 10°). Both held to 1e-6 m.
        for (sp, h) in [(fig9(), 1.0), (spec(10.0, 1.5, 40.0, -10.0), 1.5)] {
            let s = constant_efh_surface(&sp, &tight()).unwrap();
            for x in stations(&s) {
                let p = s.eval(x);
                let e = impact::efh_eq14_m(x, p.y_m, p.slope, sp.takeoff_angle_rad).unwrap();
                assert!((e - h).abs() < 1e-6, "θ_T = {}°, x = {x}: EFH {e} vs {h}", sp.takeoff_angle_rad.to_degrees());
                let d = 1e-3;
                if x - d > s.edge_x_m() + 0.1 && x + d < s.x_end_m() {
                    let slope_fd = (s.height_m(x + d) - s.height_m(x - d)) / (2.0 * d);
                    let e = impact::efh_eq14_m(x, p.y_m, slope_fd, sp.takeoff_angle_rad).unwrap();
                    assert!((e - h).abs() < 1e-6, "x = {x}: EFH from differenced heights {e} vs {h}");
                }
            }
        }
    }

    #[test]
    fn closed_form_flights_land_with_the_design_efh() {
        // Independent of Eq. 14: v₀ from Eq. 13, landing velocity from
        // Eq. 10, EFH = (v·n)²/2g with n from the surface slope. Measured
        // agreement 3e-15 m; 1e-6 m leaves room for any platform's libm.
        for (sp, h) in [(fig9(), 1.0), (spec(10.0, 1.5, 40.0, -10.0), 1.5)] {
            let s = constant_efh_surface(&sp, &tight()).unwrap();
            for x in [s.edge_x_m() + 0.01, 1.0, 2.0, 5.0, 10.0, 15.0, 20.0, 30.0, 40.0] {
                let e = efh_by_flight(&s, x);
                assert!((e - h).abs() < 1e-6, "x = {x}: flight EFH {e} vs {h}");
            }
        }
    }

    #[test]
    fn variable_efh_table_is_followed() {
        // h rises linearly from 0.5 m at x = 5 m to 1.5 m at x = 35 m, held
        // beyond. The kinks at the knots make y'' jump there, which the
        // step control resolves; 1e-5 m covers the dense output near them
        // (both checks measure below 1e-12 m since the slope is Eq. 20's).
        let table = EfhTarget::Table(vec![(5.0, 0.5), (35.0, 1.5)]);
        assert_eq!(table.at(0.0), 0.5);
        assert_eq!(table.at(20.0), 1.0);
        assert_eq!(table.at(99.0), 1.5);
        let sp = EfhSurfaceSpec { efh: table, ..fig9() };
        let s = constant_efh_surface(&sp, &tight()).unwrap();
        assert_eq!(s.breakpoints_m(), vec![5.0, 35.0]);
        for x in stations(&s) {
            let p = s.eval(x);
            let want = sp.efh.at(x);
            let e = impact::efh_eq14_m(x, p.y_m, p.slope, sp.takeoff_angle_rad).unwrap();
            assert!((e - want).abs() < 1e-5, "x = {x}: Eq. 14 EFH {e} vs h(x) = {want}");
            let e = efh_by_flight(&s, x);
            assert!((e - want).abs() < 1e-5, "x = {x}: flight EFH {e} vs h(x) = {want}");
        }
        // The funnel near the lip is that of h(0) = 0.5 m.
        assert!((s.edge_y_m() + 0.5).abs() < 0.1, "edge ({}, {})", s.edge_x_m(), s.edge_y_m());
    }

    #[test]
    fn family_funnels_into_the_singular_point_and_steepens() {
        // What the math gives: the backward integration ends where the
        // surface meets the limit curve E(x, y) = h, which passes through
        // (0, −h) with y + h ≈ x²/(4cos²θ_T h) (close to the lip). At θ_T = 10°
        // the surfaces meet it within 0.04 m of the lip, or pass just under
        // (0, −h) (by ≤ 0.015 m) and run to the lip; at θ_T = 25° they meet it
        // at x = 0.45–0.73 m, 0.05–0.093 m above −h (the "rounder" family of
        // Sec. V). Hence 0.75 m in x and 0.1 m in y, and the edge on the curve
        // to the event's margin.
        for (theta, h) in [(10.0, 1.0), (10.0, 1.5), (25.0, 1.0), (25.0, 1.5)] {
            let fam =
                efh_surface_family(deg(theta), h, 30.0, (-12.0, -6.0), 7, G_M_S2, &OdeOptions::default()).unwrap();
            assert_eq!(fam.len(), 7);
            for s in &fam {
                let (xe, ye) = (s.edge_x_m(), s.edge_y_m());
                let what = format!("θ_T = {theta}°, h = {h}, y_F = {}: edge ({xe}, {ye})", s.spec().end_y_m);
                assert!(xe < 0.75 && (ye + h).abs() < 0.1, "{what}");
                match s.edge_reason() {
                    EdgeReason::SingularPoint => {
                        let th = deg(theta);
                        let e = energy_height_m(xe, ye, th.tan(), th.cos().powi(2));
                        assert!((1.0 - h / e - SINGULAR_MARGIN).abs() < 1e-11, "{what}: h/E = {}", h / e);
                    }
                    EdgeReason::NearLip => assert!(xe <= 1.001 * X_LIP_MIN_M && (ye + h).abs() < 0.02, "{what}"),
                    other => panic!("{what}: unexpected {other:?}"),
                }
                // Slope decreasing with x (Sec. V: "monotonically decreasing slope").
                let mut prev = s.slope(xe);
                let mut x = xe + 0.05;
                while x <= 30.0 {
                    let sl = s.slope(x);
                    assert!(sl < prev, "{what}: slope {sl} at x = {x} not below {prev}");
                    assert!(s.curvature_per_m(x) < 0.0, "{what}: κ ≥ 0 at x = {x}");
                    prev = sl;
                    x += 0.05;
                }
            }
        }
    }

    #[test]
    fn thirty_degree_point() {
        // Brent on the slope to 1e-12 m: the slope there matches −tan 30°
        // to ~1e-12 (the slope changes by ~0.02 per m); held to 1e-6.
        let s = constant_efh_surface(&fig9(), &tight()).unwrap();
        let x30 = s.x_where_angle_reaches(deg(30.0)).unwrap().expect("reaches 30°");
        assert!((s.slope(x30) + deg(30.0).tan()).abs() < 1e-6, "slope {} at x = {x30}", s.slope(x30));
        assert!(s.slope(x30 - 0.1) > -deg(30.0).tan());
        assert!(x30 > s.edge_x_m() && x30 < 40.0, "{x30}");
        // Never as steep as 60° before x_F; shallower than the edge is the edge.
        assert_eq!(s.x_where_angle_reaches(deg(60.0)).unwrap(), None);
        assert_eq!(s.x_where_angle_reaches(deg(-60.0)).unwrap(), Some(s.edge_x_m()));
        assert!(matches!(
            s.x_where_angle_reaches(f64::NAN),
            Err(Error::NotFinite { field: "buildable_pitch_deg", .. })
        ));
        assert!(s.x_where_angle_reaches(deg(90.0)).is_err());
    }

    #[test]
    fn analytic_curvature_matches_differenced_slope() {
        // Central difference (±1 mm) of the tangent angle divided by the arc
        // element: truncation ~κ''·δ²/6 and rounding ~1e-16/1e-3; measured
        // 3e-8 1/m (θ_T = 25°), held to 1e-6 1/m away from the edge, where
        // κ ∝ 1/√(1 − h/E) is steep.
        let s = constant_efh_surface(&fig9(), &tight()).unwrap();
        let d = 1e-3;
        for x in [1.0, 2.0, 5.0, 10.0, 20.0, 30.0, 39.0] {
            let k_fd = (s.angle_rad(x + d) - s.angle_rad(x - d)) / (2.0 * d) / s.slope(x).hypot(1.0);
            let k = s.curvature_per_m(x);
            assert!((k - k_fd).abs() < 1e-6, "x = {x}: κ {k} vs differenced {k_fd}");
        }
    }

    #[test]
    fn paper_jump_speeds_figs_7_and_8() {
        // Figs. 7–8 quote a 26 m jump at 18.9 m/s (θ_T = 10°) and 15.35 m/s
        // (θ_T = 25°). Eq. 13 gives exactly these speeds for a landing at
        // (26 m, −5.0 m) — to the quoted precision (±0.05 m/s and ±0.005 m/s
        // correspond to ±0.05 m and ±0.011 m in y) — so that is where the
        // figures' uppermost paths land.
        let quoted = |theta: f64| {
            crate::paper::paper_number(&crate::paper::Quantity::TakeoffSpeedThrough {
                x_m: 26.0,
                y_m: -5.0,
                takeoff_angle_rad: deg(theta),
            })
        };
        let v10 = impact::takeoff_speed_through_m_s(26.0, -5.0, deg(10.0), G_M_S2).unwrap();
        let v25 = impact::takeoff_speed_through_m_s(26.0, -5.0, deg(25.0), G_M_S2).unwrap();
        assert!((v10 - quoted(10.0)).abs() < 0.05, "{v10}");
        assert!((v25 - quoted(25.0)).abs() < 0.005, "{v25}");
        // (26, −5) is not on the uppermost member (y_F = −6) of the h = 1 m
        // books: there y_L(26) is about −4.1 m (θ_T = 25°) and the 26 m jump
        // needs 15.79 m/s (19.16 m/s at θ_T = 10°). It is on a member inside
        // the range: y_F ≈ −7.17 m (θ_T = 25°) and −6.34 m (θ_T = 10°).
        for (theta, v_top, yf_through) in [(10.0, 19.16, -6.34), (25.0, 15.79, -7.17)] {
            let v_quoted = quoted(theta);
            let fam =
                efh_surface_family(deg(theta), 1.0, 30.0, (-12.0, -6.0), 7, G_M_S2, &OdeOptions::default()).unwrap();
            let speeds: Vec<f64> = fam.iter().map(|s| s.takeoff_speed_m_s(26.0).unwrap()).collect();
            // Lower members need less speed to reach x = 26 m (larger
            // x tanθ_T − y in Eq. 13), so the speeds rise toward the top one.
            assert!(speeds.windows(2).all(|w| w[0] < w[1]), "{speeds:?}");
            let top = *speeds.last().unwrap();
            assert!((top - v_top).abs() < 0.01, "θ_T = {theta}°: top member needs {top} m/s");
            assert!(speeds[0] < v_quoted && v_quoted < top, "θ_T = {theta}°: {v_quoted} outside {speeds:?}");
            let miss = |yf: f64| {
                constant_efh_surface(&spec(theta, 1.0, 30.0, yf), &OdeOptions::default()).unwrap().height_m(26.0) + 5.0
            };
            let yf = brent(miss, -12.0, -6.0, miss(-12.0), miss(-6.0), 1e-6).unwrap();
            assert!((yf - yf_through).abs() < 0.01, "θ_T = {theta}°: member through (26, −5) has y_F = {yf}");
        }
    }

    #[test]
    fn forward_continuation_stops_cleanly_at_89_degrees() {
        // The surface steepens toward vertical as x grows; 89° is reached near
        // x = 8.55 km for the Fig. 9 surface.
        let sp = EfhSurfaceSpec { forward_to_x_m: Some(1e5), ..fig9() };
        let s = constant_efh_surface(&sp, &OdeOptions::default()).unwrap();
        assert_eq!(s.forward_end(), Some(ForwardEnd::TooSteep));
        assert!(s.end_x_m() > 40.0 && s.end_x_m() < 1e5);
        assert!((s.angle_rad(s.end_x_m()) + MAX_FORWARD_PITCH_RAD).abs() < 1e-9, "{}", s.angle_rad(s.end_x_m()));
        // Already steeper than 89° at x_F (far below a 1 m jump): no continuation.
        let sp = EfhSurfaceSpec { forward_to_x_m: Some(2.0), ..spec(25.0, 1.0, 1.0, -1e4) };
        let s = constant_efh_surface(&sp, &OdeOptions::default()).unwrap();
        assert_eq!((s.forward_end(), s.x_end_m()), (Some(ForwardEnd::TooSteep), 1.0));
        // A modest continuation is reached and keeps the design EFH.
        let sp = EfhSurfaceSpec { forward_to_x_m: Some(60.0), ..fig9() };
        let s = constant_efh_surface(&sp, &tight()).unwrap();
        assert_eq!(s.forward_end(), Some(ForwardEnd::Reached));
        assert_eq!(s.x_end_m(), 60.0);
        for x in [40.0, 40.5, 45.0, 50.0, 59.9] {
            assert!((efh_by_flight(&s, x) - 1.0).abs() < 1e-6, "x = {x}");
            let d = 1e-3;
            let slope_fd = (s.height_m(x + d) - s.height_m(x - d)) / (2.0 * d);
            assert!((slope_fd - s.slope(x)).abs() < 1e-6, "x = {x}: {slope_fd} vs {}", s.slope(x));
        }
    }

    fn err_of(sp: EfhSurfaceSpec) -> Error {
        constant_efh_surface(&sp, &OdeOptions::default()).expect_err("should fail")
    }

    #[test]
    fn bad_input_is_an_error_naming_the_value() {
        let e = err_of(EfhSurfaceSpec { efh: EfhTarget::Constant(0.0), ..fig9() });
        assert!(matches!(e, Error::OutOfRange { value, .. } if value == 0.0), "{e}");
        let e = err_of(EfhSurfaceSpec { efh: EfhTarget::Constant(-1.0), ..fig9() });
        assert!(matches!(e, Error::OutOfRange { value, .. } if value == -1.0), "{e}");
        // E(30, −6) at 25° is 19.7 m: h = 25 m cannot be met.
        let e = err_of(spec(25.0, 25.0, 30.0, -6.0));
        match e {
            Error::EfhTooLargeAtBoundary { efh_m, x_m, y_m, energy_height_m } => {
                assert_eq!((efh_m, x_m, y_m), (25.0, 30.0, -6.0));
                assert!((energy_height_m - 19.7).abs() < 0.05, "E = {energy_height_m}");
            }
            e => panic!("{e}"),
        }
        for theta in [0.0, 70.0, -5.0] {
            let e = err_of(spec(theta, 1.0, 30.0, -6.0));
            assert!(matches!(e, Error::OutOfRange { field: "takeoff_angle_rad", .. }), "{e}");
            assert!(e.to_string().contains(&format!("{:.3}°", theta)), "{e}");
        }
        let e = err_of(spec(25.0, 1.0, 30.0, f64::NAN));
        assert!(matches!(e, Error::NotFinite { field: "end_y_m", .. }), "{e}");
        let e = err_of(spec(25.0, f64::NAN, 30.0, -6.0));
        assert!(matches!(e, Error::NotFinite { .. }), "{e}");
        let e = err_of(EfhSurfaceSpec { takeoff_angle_rad: f64::NAN, ..fig9() });
        assert!(matches!(e, Error::NotFinite { field: "takeoff_angle_rad", .. }), "{e}");
        let e = err_of(spec(25.0, 1.0, 0.0, -6.0));
        assert!(matches!(e, Error::OutOfRange { field: "end_x_m", .. }), "{e}");
        // Above the ramp line (y = 30 tan 25° = 13.99 m).
        let e = err_of(spec(25.0, 1.0, 30.0, 20.0));
        match e {
            Error::BoundaryAboveRampLine { x_m, y_m, ramp_y_m, .. } => {
                assert!(x_m == 30.0 && y_m == 20.0 && (ramp_y_m - 30.0 * 25f64.to_radians().tan()).abs() < 1e-12);
            }
            e => panic!("{e}"),
        }
        let e = err_of(EfhSurfaceSpec { forward_to_x_m: Some(30.0), ..fig9() });
        assert!(matches!(e, Error::OutOfRange { field: "forward_to_x_m", .. }), "{e}");
        let e = err_of(EfhSurfaceSpec { gravity_m_s2: 0.0, ..fig9() });
        assert!(matches!(e, Error::OutOfRange { field: "gravity_m_s2", .. }), "{e}");
        // Tables: empty, non-increasing x, h ≤ 0.
        let e = err_of(EfhSurfaceSpec { efh: EfhTarget::Table(vec![]), ..fig9() });
        assert!(matches!(e, Error::InvalidProfile { .. }), "{e}");
        let e = err_of(EfhSurfaceSpec { efh: EfhTarget::Table(vec![(5.0, 1.0), (5.0, 1.2)]), ..fig9() });
        assert!(matches!(e, Error::OutOfRange { field: "EFH table x_m", value, .. } if value == 5.0), "{e}");
        let e = err_of(EfhSurfaceSpec { efh: EfhTarget::Table(vec![(5.0, 1.0), (9.0, -0.5)]), ..fig9() });
        assert!(matches!(e, Error::OutOfRange { field: "EFH table h_m", value, .. } if value == -0.5), "{e}");
        // On the limit curve to within the edge margin: refused, not integrated through.
        let th = deg(25.0);
        let e_max = energy_height_m(30.0, -6.0, th.tan(), th.cos().powi(2));
        let e = err_of(spec(25.0, e_max * (1.0 - 1e-12), 30.0, -6.0));
        assert!(matches!(e, Error::EfhTooLargeAtBoundary { efh_m, .. } if efh_m < e_max), "{e}");
        let e = efh_surface_family(deg(25.0), 1.0, 30.0, (-12.0, -6.0), 0, G_M_S2, &OdeOptions::default());
        assert!(e.is_err());
        // The step cap is an error, not a hang.
        let few = OdeOptions { max_steps: 5, ..Default::default() };
        let e = constant_efh_surface(&fig9(), &few).expect_err("5 steps are not enough");
        assert!(matches!(e, Error::StepLimit { max_steps: 5, .. }), "{e}");
    }

    #[test]
    fn closed_forms_refuse_unreachable_points() {
        assert_eq!(impact::efh_eq14_m(0.0, -1.0, 0.0, deg(20.0)), None);
        assert_eq!(impact::efh_eq14_m(-1.0, -1.0, 0.0, deg(20.0)), None);
        assert_eq!(impact::efh_eq14_m(10.0, 10.0, 0.0, deg(20.0)), None); // above the ramp line
        assert_eq!(impact::efh_eq14_m(f64::NAN, -1.0, 0.0, deg(20.0)), None);
        assert_eq!(impact::takeoff_speed_through_m_s(10.0, 10.0, deg(20.0), G_M_S2), None);
        assert_eq!(impact::takeoff_speed_through_m_s(10.0, -1.0, deg(20.0), 0.0), None);
        assert_eq!(impact::takeoff_speed_through_m_s(0.0, -1.0, deg(20.0), G_M_S2), None);
        // Flat landing 1 m below a flat lip, dropped from rest: EFH → h as x → 0 is
        // the singular point; a horizontal takeoff over flat ground 1 m down has
        // EFH = fall height 1 m exactly (v_y² / 2g = 1 m).
        let e = impact::efh_eq14_m(5.0, -1.0, 0.0, 0.0).unwrap();
        assert!((e - 1.0).abs() < 1e-12, "{e}");
    }

    #[test]
    fn profile_and_points() {
        let s = constant_efh_surface(&fig9(), &OdeOptions::default()).unwrap();
        assert_eq!(s.x_start_m(), s.edge_x_m());
        assert_eq!(s.x_end_m(), 40.0);
        assert!((s.height_m(40.0) + 10.0).abs() < 1e-12);
        let pts = s.points(0.5);
        assert_eq!(pts.first().unwrap().0, s.edge_x_m());
        assert_eq!(*pts.last().unwrap(), (40.0, s.height_m(40.0)));
        assert!(pts.windows(2).all(|w| w[1].0 > w[0].0 && w[1].0 - w[0].0 <= 0.5 + 1e-12));
        assert_eq!(pts.len(), ((40.0 - s.edge_x_m()) / 0.5).ceil() as usize + 1);
        assert_eq!(s.points(f64::NAN).len(), 2);
        assert_eq!(s.points(-1.0).len(), 2);
        assert!(s.points(1e-300).len() <= MAX_POINTS);
        // Outside the extent: the end tangents.
        let p = s.eval(45.0);
        assert!((p.y_m - (-10.0 + 5.0 * s.slope(40.0))).abs() < 1e-12);
        // Arc length exceeds the chord.
        let chord = (40.0 - s.edge_x_m()).hypot(-10.0 - s.edge_y_m());
        assert!(s.arc_length_m(s.edge_x_m(), 40.0) > chord);
        // The height-only path (no Eq. 20 slope) is the height of `eval`, to the bit,
        // inside, at the ends and outside; and so through a joined, shifted profile.
        let mut j = crate::surfaces::JoinedProfile::new();
        j.push(s.edge_x_m() + 3.0, 43.0, 3.0, -2.0, std::sync::Arc::new(s.clone()));
        for i in -20..=900 {
            let x = s.edge_x_m() + 0.05 * i as f64;
            assert_eq!(s.height_m(x), s.eval(x).y_m, "x = {x}");
            assert_eq!(j.height_m(x + 3.0), j.eval(x + 3.0).y_m, "x = {x}");
        }
    }
}
