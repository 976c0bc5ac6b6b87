//! What the two constant-EFH surfaces share, written once: the drag-free one
//! ([`crate::design::efh_surface`], Eq. 20) and the one with drag
//! ([`crate::design::drag_surface`]) differ only in their slope field (how
//! the tangent angle at (x, y) is found) and in what they keep to answer
//! queries. Everything else lives here: the backward integration from the
//! boundary point to the edge of the funnel into the singular point and the
//! forward continuation, the stored steps
//! ([`Step`]), the extent and why it ends ([`SurfaceExtent`]), and one set
//! of accessors and one [`Profile`] implementation for both
//! ([`ConstantEfhSurface`]).

use std::f64::consts::FRAC_PI_2;
use std::fmt::Debug;

use super::efh_surface::{EdgeReason, EfhSurfaceSpec, ForwardEnd, MAX_FORWARD_PITCH_RAD, MAX_POINTS};
use crate::error::{finite, Error, Result};
use crate::numerics::ode::{integrate, DenseStep, OdeOptions, Stop};
use crate::numerics::root::brent;
use crate::surfaces::{Profile, SurfacePoint};

/// Both surfaces stop the backward integration when the tangent argument
/// comes within this of π/2 (the surface would turn vertical and overhang),
/// rad; slopes are evaluated with the argument kept this far short of ±π/2
/// so that trial stages stay finite.
pub const OVERTURN_MARGIN_RAD: f64 = 1e-6;

/// Both surfaces stop when they come this close to the ramp line
/// y = x tanθ_T, m: on the line the required takeoff speed is infinite.
pub const RAMP_LINE_MARGIN_M: f64 = 1e-9;

/// Root-finding width for [`ConstantEfhSurface::x_where_angle_reaches`], m.
const ANGLE_X_TOL_M: f64 = 1e-12;

/// The extent of a computed constant-EFH surface, lip frame, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceExtent {
    pub(crate) edge_x_m: f64,
    pub(crate) edge_y_m: f64,
    pub(crate) edge_reason: EdgeReason,
    pub(crate) end_x_m: f64,
    pub(crate) end_y_m: f64,
    pub(crate) forward_end: Option<ForwardEnd>,
}

impl SurfaceExtent {
    /// x where the backward integration stopped (the start of the surface), m.
    pub fn edge_x_m(&self) -> f64 {
        self.edge_x_m
    }
    /// y there, m (close to −h at the singular point).
    pub fn edge_y_m(&self) -> f64 {
        self.edge_y_m
    }
    /// Why the backward integration stopped there.
    pub fn edge_reason(&self) -> EdgeReason {
        self.edge_reason
    }
    /// Last x of the surface, m: x_F, or where the forward continuation ended.
    pub fn end_x_m(&self) -> f64 {
        self.end_x_m
    }
    /// y at [`Self::end_x_m`], m.
    pub fn end_y_m(&self) -> f64 {
        self.end_y_m
    }
    /// How the forward continuation ended (`None` if none was asked for).
    pub fn forward_end(&self) -> Option<ForwardEnd> {
        self.forward_end
    }
    /// Whether `x_m` lies on the surface (edge to end).
    pub fn contains(&self, x_m: f64) -> bool {
        (self.edge_x_m..=self.end_x_m).contains(&x_m)
    }
}

/// Nodes (in the step's unit interval) at which each step's quartic is sampled.
const NODES: [f64; 5] = [0.0, 0.25, 0.5, 0.75, 1.0];

/// One accepted integration step of a surface, y(x) on [x_lo, x_hi], m: the
/// integrator's continuous extension (a quartic, see
/// [`crate::numerics::ode::DenseStep`]) refitted exactly onto the step in
/// Newton form on s = (x − x_lo)/(x_hi − x_lo) at five nodes, so that y, y'
/// and y'' are exact polynomial evaluations whichever way (t = x or t = −x)
/// the step was integrated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    x_lo: f64,
    x_hi: f64,
    d: [f64; 5],
}

impl Step {
    /// Refits `step` (in t = ±x, `backward` for t = −x) onto [x_lo, x_hi].
    fn fit(step: &DenseStep<1>, backward: bool, x_lo: f64, x_hi: f64) -> Self {
        let w = x_hi - x_lo;
        let mut d = NODES.map(|s| {
            let x = x_lo + s * w;
            step.eval(if backward { -x } else { x })[0]
        });
        for j in 1..5 {
            for i in (j..5).rev() {
                d[i] = (d[i] - d[i - 1]) / (NODES[i] - NODES[i - j]);
            }
        }
        Self { x_lo, x_hi, d }
    }

    /// Start of the step, m.
    pub fn x_lo(&self) -> f64 {
        self.x_lo
    }

    /// End of the step, m.
    pub fn x_hi(&self) -> f64 {
        self.x_hi
    }

    /// y at x, m.
    pub fn height_m(&self, x: f64) -> f64 {
        let s = (x - self.x_lo) / (self.x_hi - self.x_lo);
        let mut p = self.d[4];
        for k in (0..4).rev() {
            p = p * (s - NODES[k]) + self.d[k];
        }
        p
    }

    /// (y, y', y'') at x.
    pub fn eval(&self, x: f64) -> (f64, f64, f64) {
        let w = self.x_hi - self.x_lo;
        let s = (x - self.x_lo) / w;
        let (mut p, mut dp, mut ddp) = (self.d[4], 0.0, 0.0);
        for k in (0..4).rev() {
            let u = s - NODES[k];
            ddp = ddp * u + 2.0 * dp;
            dp = dp * u + p;
            p = p * u + self.d[k];
        }
        (p, dp / w, ddp / (w * w))
    }
}

/// What makes a constant-EFH surface drag-free or not: its specification and
/// how it evaluates a point from the step covering it. Implemented by
/// [`crate::design::efh_surface::DragFree`] and
/// [`crate::design::drag_surface::WithDrag`].
pub trait SurfaceKind: Debug + Clone + Send + Sync {
    /// What the surface is designed from.
    type Spec: Debug + Clone + PartialEq;
    /// The specification.
    fn spec(&self) -> &Self::Spec;
    /// Its drag-free part: θ_T, h, the boundary point, g.
    fn base(&self) -> &EfhSurfaceSpec;
    /// Height, slope and curvature at `x_m` inside the extent, from the step
    /// covering it.
    fn point(&self, step: &Step, x_m: f64) -> SurfacePoint;
    /// No-pop takeoff speed whose flight lands at (`x_m`, `y_m`) on the
    /// surface, m/s; `None` if there is none.
    fn takeoff_speed_through_m_s(&self, x_m: f64, y_m: f64) -> Option<f64>;
}

/// A constant-EFH landing surface y_L(x) over [edge, end], m, lip frame;
/// implements [`Profile`]. `K` says whether it is Eq. 20's
/// ([`crate::design::EfhSurface`]) or the one with drag
/// ([`crate::design::DragEfhSurface`]). Outside [edge, end] it continues
/// along the end tangents, as every [`Profile`] does; the extent's accessors
/// (`edge_x_m()`, `end_x_m()`, …) come through `Deref` to [`SurfaceExtent`].
#[derive(Debug, Clone)]
pub struct ConstantEfhSurface<K: SurfaceKind> {
    pub(crate) kind: K,
    pub(crate) steps: Vec<Step>,
    pub(crate) extent: SurfaceExtent,
}

impl<K: SurfaceKind> ConstantEfhSurface<K> {
    /// The specification it was designed from.
    pub fn spec(&self) -> &K::Spec {
        self.kind.spec()
    }

    /// The stored integration steps, ascending in x.
    pub fn steps(&self) -> &[Step] {
        &self.steps
    }

    /// No-pop takeoff speed (the design rider's pop, if any, added on top,
    /// Eq. 12) whose flight lands at `x_m` on this surface, m/s: Eq. 13 for
    /// the drag-free surface, a shooting for the one with drag; `None`
    /// outside [edge, end] or where there is none.
    pub fn takeoff_speed_m_s(&self, x_m: f64) -> Option<f64> {
        if !self.extent.contains(x_m) {
            return None;
        }
        self.kind.takeoff_speed_through_m_s(x_m, self.height_m(x_m))
    }

    /// Points (x, y), m, at x = edge, edge + `spacing_m`, edge + 2·`spacing_m`, …
    /// (all short of the end) and then the end itself. A non-positive or
    /// non-finite spacing gives just the two ends; the spacing is widened if
    /// it would give more than [`MAX_POINTS`] points.
    pub fn points(&self, spacing_m: f64) -> Vec<(f64, f64)> {
        let (a, b) = (self.extent.edge_x_m, self.extent.end_x_m);
        let span = b - a;
        let mut dx = if spacing_m.is_finite() && spacing_m > 0.0 { spacing_m } else { span };
        let most = (MAX_POINTS - 1) as f64;
        if span / dx > most {
            dx = span / most;
        }
        // i·dx < span for i < ceil(span/dx), so every interior x is short of b;
        // the cap guards against ceil rounding up past MAX_POINTS − 1.
        let n = ((span / dx).ceil() as usize).min(MAX_POINTS - 1);
        (0..n).map(|i| a + dx * i as f64).chain(std::iter::once(b)).map(|x| (x, self.height_m(x))).collect()
    }

    /// First x, m, where the surface descends at pitch `pitch_rad` (rad,
    /// positive downhill; e.g. 30° for the grooming limit), i.e. where the
    /// slope equals −tan(pitch). The surface steepens monotonically with x
    /// (Sec. V), so beyond this x it is steeper. Returns the edge if the
    /// surface is already at least that steep there, and `None` if it never
    /// gets that steep within its extent; otherwise Brent on the first step
    /// where the sign changes.
    ///
    /// # Errors
    /// [`Error::NotFinite`]/[`Error::OutOfRange`] (`buildable_pitch_deg`) for
    /// a pitch that is not finite or not in (−90°, 90°): never a silent
    /// "never that steep".
    pub fn x_where_angle_reaches(&self, pitch_rad: f64) -> Result<Option<f64>> {
        let deg = finite("buildable_pitch_deg", pitch_rad.to_degrees())?;
        if deg.abs() >= 90.0 {
            return Err(Error::OutOfRange {
                field: "buildable_pitch_deg",
                value: deg,
                limit: "must be between -90° and 90° (exclusive)".into(),
            });
        }
        let target = -pitch_rad.tan();
        let g = |x: f64| self.slope(x) - target;
        let edge = self.extent.edge_x_m;
        let g0 = g(edge);
        if g0 <= 0.0 {
            return Ok(Some(edge));
        }
        let mut lo = (edge, g0);
        for s in &self.steps {
            let hi = (s.x_hi, g(s.x_hi));
            if hi.1 <= 0.0 {
                return brent(g, lo.0, hi.0, lo.1, hi.1, ANGLE_X_TOL_M).map(Some);
            }
            lo = hi;
        }
        Ok(None)
    }

    /// The step covering `x` (clamped to the extent).
    fn step(&self, x: f64) -> &Step {
        let i = self.steps.partition_point(|p| p.x_hi < x).min(self.steps.len() - 1);
        &self.steps[i]
    }
}

impl<K: SurfaceKind> std::ops::Deref for ConstantEfhSurface<K> {
    type Target = SurfaceExtent;
    fn deref(&self) -> &SurfaceExtent {
        &self.extent
    }
}

impl<K: SurfaceKind> Profile for ConstantEfhSurface<K> {
    fn x_start_m(&self) -> f64 {
        self.extent.edge_x_m
    }
    fn x_end_m(&self) -> f64 {
        self.extent.end_x_m
    }
    fn eval(&self, x_m: f64) -> SurfacePoint {
        let (a, b) = (self.extent.edge_x_m, self.extent.end_x_m);
        crate::surfaces::with_end_tangents(x_m, a, b, |x| self.kind.point(self.step(x), x))
    }
    /// The step's polynomial alone inside the extent (no slope or
    /// curvature, which for Eq. 20 cost an arctangent, an arcsine and a
    /// tangent): flights and snow integrals ask only for heights. Every
    /// kind's `point` takes its height from the same polynomial.
    fn height_m(&self, x_m: f64) -> f64 {
        if (self.extent.edge_x_m..=self.extent.end_x_m).contains(&x_m) {
            self.step(x_m).height_m(x_m)
        } else {
            self.eval(x_m).y_m
        }
    }
    /// The step of each x found by walking forward from the last one's.
    fn heights_ascending_m(&self, xs_m: &[f64], out: &mut Vec<f64>) {
        let last = self.steps.len() - 1;
        let mut i = 0;
        out.extend(xs_m.iter().map(|&x| {
            if !(self.extent.edge_x_m..=self.extent.end_x_m).contains(&x) {
                return self.height_m(x);
            }
            while i < last && self.steps[i].x_hi < x {
                i += 1;
            }
            self.steps[i].height_m(x)
        }));
    }
    /// The knots of an EFH table h(x) inside the extent (where dh/dx jumps).
    fn breakpoints_m(&self) -> Vec<f64> {
        let (a, b) = (self.extent.edge_x_m, self.extent.end_x_m);
        self.kind.base().efh.knots_m().into_iter().filter(|&k| k > a && k < b).collect()
    }
}

/// The slope field a constant-EFH surface integrates, y' = tan A(x, y) with
/// A the tangent argument θ_J + asin √(h / energy height). The driver
/// [`integrate_surface`] calls these from the integrator's right-hand side,
/// events and step callback.
pub(crate) trait SlopeField {
    /// The tangent argument A at (x, y), rad (NaN where it cannot be found,
    /// which stops the integration).
    fn tangent_argument(&self, x: f64, y: f64) -> f64;
    /// Energy height v_J²/2g of the landing at (x, y), m (NaN as above): the
    /// surface meets the limit curve through the singular point where h
    /// reaches it.
    fn energy_height_m(&self, x: f64, y: f64) -> f64;
    /// Called after each accepted step that ends at `x` (the drag surface
    /// keeps its warm starts there).
    fn step_done(&self, _x: f64) {}
    /// Called before the forward continuation starts from the boundary point.
    fn restart_at_boundary(&self) {}

    /// y' = tan A, with A kept short of ±π/2 so trial stages stay finite.
    fn slope(&self, x: f64, y: f64) -> f64 {
        slope_of(self.tangent_argument(x, y))
    }
}

/// tan of a tangent argument, kept short of ±π/2 so trial stages stay finite.
pub(crate) fn slope_of(arg: f64) -> f64 {
    arg.clamp(-FRAC_PI_2 + OVERTURN_MARGIN_RAD, FRAC_PI_2 - OVERTURN_MARGIN_RAD).tan()
}

/// The three edges of a surface at (x, y), each > 0 on the usable side (the
/// integrator's events fire on > 0 → ≤ 0): [singular point (h/E reaches
/// 1 − margin; E ≤ 0 counts as past it), ramp line, overturn]. NaN from the
/// field stays NaN.
fn edges(field: &impl SlopeField, base: &EfhSurfaceSpec, limits: Limits, x: f64, y: f64) -> [f64; 3] {
    let e = field.energy_height_m(x, y);
    let singular = if e > 0.0 || e.is_nan() { 1.0 - base.efh.at(x) / e - limits.singular_margin } else { -1.0 };
    [
        singular,
        x * limits.tan_t - y - RAMP_LINE_MARGIN_M,
        FRAC_PI_2 - OVERTURN_MARGIN_RAD - field.tangent_argument(x, y),
    ]
}

/// Where a surface's integration may end and how close to each edge it stops.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Limits {
    /// Closest approach to the lip, m: the backward integration ends here at the latest.
    pub x_lip_min_m: f64,
    /// The backward integration stops where h / energy height ≥ 1 − this.
    pub singular_margin: f64,
    /// tan θ_T.
    pub tan_t: f64,
}

/// Integrates a surface of `field` through the boundary point of `base`:
/// backward (t = −x) toward the lip until the first edge ([`EdgeReason`]),
/// then, if `base.forward_to_x_m` is set, forward from x_F until there or
/// until the surface is steeper than [`MAX_FORWARD_PITCH_RAD`]
/// ([`ForwardEnd`]). Backward because neighbouring solutions converge toward
/// the lip (see [`crate::design::efh_surface`]).
///
/// # Errors
/// [`Error::EfhTooLargeAtBoundary`], [`Error::BoundaryAboveRampLine`] or
/// [`Error::SurfaceVerticalAtBoundary`] when the boundary point is already
/// at an edge (the integrator disarms events that start ≤ 0, so such a point
/// must be refused, not integrated through); the integrator's errors;
/// [`Error::NoSolution`] if the backward integration produced no step.
pub(crate) fn integrate_surface(
    field: &impl SlopeField,
    base: &EfhSurfaceSpec,
    ode: &OdeOptions,
    limits: Limits,
) -> Result<(Vec<Step>, SurfaceExtent)> {
    check_boundary(field, base, limits)?;
    let (mut steps, edge_x_m, edge_y_m, edge_reason) = integrate_backward(field, base, ode, limits)?;
    let (xf, yf) = (base.end_x_m, base.end_y_m);
    let (end_x_m, end_y_m, forward_end) = match base.forward_to_x_m {
        None => (xf, yf, None),
        // Already steeper than 89° at x_F: nothing to continue.
        Some(_) if field.tangent_argument(xf, yf) <= -MAX_FORWARD_PITCH_RAD => (xf, yf, Some(ForwardEnd::TooSteep)),
        Some(x_to) => {
            field.restart_at_boundary();
            let (fwd, x, y, how) = integrate_forward(field, base, x_to, ode, limits)?;
            steps.extend(fwd);
            (x, y, Some(how))
        }
    };
    Ok((steps, SurfaceExtent { edge_x_m, edge_y_m, edge_reason, end_x_m, end_y_m, forward_end }))
}

/// Refuses a boundary point already at an edge, naming which.
pub(crate) fn check_boundary(field: &impl SlopeField, base: &EfhSurfaceSpec, limits: Limits) -> Result<()> {
    let (x_m, y_m) = (base.end_x_m, base.end_y_m);
    let [singular, ramp, overturn] = edges(field, base, limits, x_m, y_m);
    let efh_m = base.efh.at(x_m);
    if singular.is_nan() || singular <= 0.0 {
        let energy_height_m = field.energy_height_m(x_m, y_m);
        return Err(Error::EfhTooLargeAtBoundary { efh_m, x_m, y_m, energy_height_m });
    }
    if ramp.is_nan() || ramp <= 0.0 {
        return Err(Error::BoundaryAboveRampLine {
            x_m,
            y_m,
            ramp_y_m: x_m * limits.tan_t,
            takeoff_angle_rad: base.takeoff_angle_rad,
        });
    }
    if overturn.is_nan() || overturn <= 0.0 {
        let tangent_angle_rad = field.tangent_argument(x_m, y_m);
        return Err(Error::SurfaceVerticalAtBoundary { x_m, y_m, efh_m, tangent_angle_rad });
    }
    Ok(())
}

/// The backward integration from (x_F, y_F): its steps (ascending, the first
/// clipped at the edge) and the edge.
fn integrate_backward(
    field: &impl SlopeField,
    base: &EfhSurfaceSpec,
    ode: &OdeOptions,
    limits: Limits,
) -> Result<(Vec<Step>, f64, f64, EdgeReason)> {
    let (xf, yf) = (base.end_x_m, base.end_y_m);
    // t = −x runs from −x_F up to −x_lip_min; dy/dt = −y'(x).
    let mut raw: Vec<DenseStep<1>> = Vec::new();
    let stop = integrate::<1, 3>(
        |t, y| [-field.slope(-t, y[0])],
        -xf,
        [yf],
        -limits.x_lip_min_m,
        ode,
        |t, y| edges(field, base, limits, -t, y[0]),
        |s| {
            raw.push(*s);
            field.step_done(-s.t1());
        },
    )?;
    let (edge_x, edge_y, reason) = match stop {
        Stop::End { t, y } => (-t, y[0], EdgeReason::NearLip),
        Stop::Event { index, t, y } => {
            let reason = match index {
                0 => EdgeReason::SingularPoint,
                1 => EdgeReason::RampLine,
                _ => EdgeReason::Overturned,
            };
            (-t, y[0], reason)
        }
    };
    // The last step was cut by the event: clip it at the edge.
    let steps: Vec<Step> = raw
        .iter()
        .rev()
        .map(|s| (s, (-s.t1()).max(edge_x), -s.t0))
        .filter(|(_, lo, hi)| hi > lo)
        .map(|(s, lo, hi)| Step::fit(s, true, lo, hi))
        .collect();
    if steps.is_empty() {
        return Err(Error::NoSolution {
            what: "constant-EFH surface",
            reason: format!(
                "the backward integration from ({xf} m, {yf} m) stopped at once ({reason:?} at x = {edge_x} m)"
            ),
        });
    }
    Ok((steps, edge_x, edge_y, reason))
}

/// The forward continuation from (x_F, y_F) toward `x_to`: its steps (the
/// last clipped where it ended) and where and why it ended.
fn integrate_forward(
    field: &impl SlopeField,
    base: &EfhSurfaceSpec,
    x_to: f64,
    ode: &OdeOptions,
    limits: Limits,
) -> Result<(Vec<Step>, f64, f64, ForwardEnd)> {
    let steep = -MAX_FORWARD_PITCH_RAD;
    let mut raw: Vec<DenseStep<1>> = Vec::new();
    let stop = integrate::<1, 4>(
        |x, y| [field.slope(x, y[0])],
        base.end_x_m,
        [base.end_y_m],
        x_to,
        ode,
        |x, y| {
            let [s, r, o] = edges(field, base, limits, x, y[0]);
            [field.tangent_argument(x, y[0]) - steep, s, r, o]
        },
        |s| {
            raw.push(*s);
            field.step_done(s.t1());
        },
    )?;
    let (x, y, how) = match stop {
        Stop::End { t, y } => (t, y[0], ForwardEnd::Reached),
        Stop::Event { index, t, y } => {
            let how = match index {
                0 => ForwardEnd::TooSteep,
                1 => ForwardEnd::SingularPoint,
                2 => ForwardEnd::RampLine,
                _ => ForwardEnd::Overturned,
            };
            (t, y[0], how)
        }
    };
    let steps = raw
        .iter()
        .map(|s| (s, s.t0, s.t1().min(x)))
        .filter(|(_, lo, hi)| hi > lo)
        .map(|(s, lo, hi)| Step::fit(s, false, lo, hi))
        .collect();
    Ok((steps, x, y, how))
}
