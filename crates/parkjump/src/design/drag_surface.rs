//! Constant-EFH landing surfaces *with air drag* (Sec. V): the analogue of
//! Eq. 20 when the flight obeys Eq. 9 (quadratic drag on the air-relative
//! velocity, lift and wind from [`Conditions`], pop by Eq. 12).
//!
//! Conventions as in [`super::efh_surface`]: origin at the takeoff lip, x
//! horizontal and positive downhill, y positive up (a landing below the lip
//! has y < 0), SI units, angles in radians, θ_T positive for a ramp rising
//! toward the lip.
//!
//! # The equation
//! A rider landing at (x, y) with in-plane speed v_J and flight-path angle
//! θ_J (negative descending) on a surface of angle θ_L has EFH
//! v_J² sin²(θ_J − θ_L) / 2g. Asking for EFH = h(x) and taking the surface
//! *less steep* than the path (the branch of Eq. 20's + asin) gives
//!
//! y' = tan θ_L(x, y),  θ_L = θ_J + asin √(2 g h / v_J²),
//!
//! which is Eq. 20 when there is no drag (then v_J²/2g = E(x, y)). With drag
//! (θ_J, v_J) have no closed form: they belong to the drag flight from the lip
//! whose takeoff speed v₀ makes it pass through (x, y), found by shooting
//! ("these velocities must be calculated numerically with a shooting
//! technique", Sec. V). As for Eq. 20 the surface is integrated *backward*
//! from the boundary point (x_F, y_F) with the Dormand–Prince integrator of
//! [`crate::numerics::ode`], substituting t = −x.
//!
//! # The shooting
//! A trial flight is Eq. 9 in the jump's plane (state x, y, vx, vy; the same
//! right-hand side as [`crate::motion::flight::fly_numeric`], checked against
//! it in the tests) integrated in time until the first of two events:
//! the path reaches the *vertical line* x = x_P (x(t) is monotone), or it
//! falls through the height y_P before getting there. The miss is then
//! (y − y_P) + s (x_P − x), s = vy/vx: the height error at x_P in the first
//! case, and its first-order extension in the second, so it is continuous
//! (and C¹ at its zero) in v₀, and too-slow trial flights end early instead
//! of flying on for the whole time limit. For points below the ramp line the
//! miss increases with v₀.
//!
//! The root is found by the shared shooting ([`crate::numerics::shoot`], a
//! safeguarded secant). The first guess is the Eq. 13
//! speed of the point times the ratio v₀ / v_Eq13, extrapolated linearly in x
//! from the last two solves: the ratio is smooth and close to 1 (drag adds a
//! few per cent, growing with x), and the backward integration's stage
//! points lie close together, so the first flight usually passes within
//! micrometres. The first slope is the drag-free ∂y/∂v₀ = 2(x tanθ_T − y)/v₀
//! corrected by the previous solve's ratio of true to drag-free slope. Steps
//! that leave the bracket bisect, unbracketed steps at most double or halve
//! v₀, and every solve is capped at [`DragSurfaceOptions::max_shots`] flights
//! and [`DragSurfaceOptions::max_takeoff_speed_m_s`]. On the Fig. 9 surface
//! 93 % of the solves take two flights (the guess and one secant step), and
//! the design takes about 1 200 flights in all: 4.4 ms in release on a
//! 2-core x86_64, against 76 µs for the Eq. 20 surface
//! (`benches/design_surface.rs`).
//!
//! # Where the surface starts
//! As for Eq. 20, the family funnels into the neighbourhood of (0, −h): the
//! backward integration ends where 2gh/v_J² reaches 1 − [`SINGULAR_MARGIN`]
//! (a landing there has only h of energy height, [`EdgeReason::SingularPoint`](super::efh_surface::EdgeReason::SingularPoint)),
//! where the surface would reach the ramp line or overturn, or at
//! [`X_LIP_MIN_M`] ([`EdgeReason::NearLip`](super::efh_surface::EdgeReason::NearLip)).
//!
//! # What a [`Profile`] query costs
//! Heights, slopes and curvatures come from the integrator's continuous
//! extension (a quartic per step), refitted exactly onto each step's
//! [x_lo, x_hi]. Its derivative equals the right-hand side (the shooting
//! slope) *exactly* at every step end and is continuous across steps, and
//! between step ends it agrees with the shooting slope to ~1e-7 (measured in
//! the tests). The shooting slope itself is [`DragEfhSurface::slope_from_field`].
//! The quartic is used for `Profile::eval` because
//! [`crate::analysis::landing::efh_profile`] evaluates the surface tens of
//! times per trial flight: a shooting per evaluation would make every
//! analysis flight a hundred times dearer. The curvature is the quartic's
//! second derivative, κ = y''/(1+y'²)^{3/2}, accurate to about the local
//! error over the step length squared; it is checked in the tests against a
//! central difference of the shooting slope along the surface's tangent
//! (y'' = ∂f/∂x + f ∂f/∂y).

use std::cell::{Cell, RefCell};

use super::efh_surface::{EfhSurface, EfhSurfaceSpec, EfhTarget, SINGULAR_MARGIN};
use crate::conditions::Conditions;
use crate::design::extent::{integrate_surface, slope_of, ConstantEfhSurface, Limits, SlopeField, Step, SurfaceKind};
use crate::error::{finite, positive, within, Error, Result};
use crate::impact;
use crate::motion::flight::AirForces;
use crate::motion::flight::FlightOptions;
use crate::numerics::ode::{integrate, OdeOptions, Stop};
use crate::numerics::root::maximize;
use crate::numerics::shoot::{shoot, Missed, ShootOptions, Start, Trial};
use crate::ranges::{MAX_ABS_POP_M_S, MAX_ABS_TAKEOFF_DEG, MAX_SPEED_M_S};
use crate::surfaces::{Profile, SurfacePoint};

/// Closest approach to the lip, m: the backward integration ends here at the
/// latest. Larger than Eq. 20's 1e-6 m because each step there needs a
/// shooting for a takeoff of a few mm/s; 0.1 mm is far inside any groomable
/// detail.
pub const X_LIP_MIN_M: f64 = 1e-4;

/// Slowest trial takeoff, m/s (above the pop's `v_p tanθ_T`, below which the
/// popped rider would not move downhill). The points next to the lip need a
/// few mm/s.
const MIN_SPEED_M_S: f64 = 1e-7;

/// An unbracketed secant step changes v₀ by at most this factor (up or down).
const STEP_FACTOR: f64 = 2.0;

/// A bracket narrower than this fraction of v₀ with the miss still above
/// tolerance means the miss jumps (no smooth root): an error, not a loop.
const SPEED_REL_TOL: f64 = 1e-14;

/// Two solves closer than this in x, m, do not update the warm start's
/// ratio rate (the difference quotient would be mostly shooting noise).
const RATE_MIN_DX_M: f64 = 1e-4;

/// Samples of |Δy| over the common range in
/// [`DragEfhSurface::max_difference_from_m`] before the largest is refined
/// by golden section (heights are cheap, so be generous).
const DIFFERENCE_SAMPLES: usize = 4000;

/// Most integration steps [`DragSurfaceOptions::validate`] accepts (a
/// typo guard: a flight takes hundreds).
const MAX_ODE_STEPS: f64 = 1e9;

/// Most shots per point [`DragSurfaceOptions::validate`] accepts (a typo
/// guard: a point takes a handful).
const MAX_SHOTS: f64 = 10_000.0;

/// Relative margin above v_p tanθ_T for the slowest trial with pop, so that
/// rounding cannot put the trial exactly at the speed where the popped rider
/// leaves the lip vertically.
const UPHILL_MARGIN_REL: f64 = 1e-9;

/// Floor of the drag-free ∂y/∂v₀ numerator as a fraction of x, for points
/// above the ramp line (reachable only with pop), where 2(x tanθ − y)
/// would be zero or negative and give the secant no direction.
const D_FREE_FLOOR_REL: f64 = 1e-3;

/// The miss, m, given to a rider still moving uphill in x at the time limit:
/// larger than any real miss, so the shooting reads "far too slow".
const UPHILL_MISS_M: f64 = 1e6;

/// First trial speed, m/s (capped by the search's fastest), when the warm
/// start has no finite guess: a mid-range park speed.
const FALLBACK_GUESS_M_S: f64 = 10.0;

/// The warm start's ratio of the drag to the drag-free ∂y/∂v₀ is kept
/// within [1/this, this]: drag changes the slope by tens of per cent, so a
/// ratio outside is noise of a nearly failed solve.
const DRATIO_MAX: f64 = 10.0;

/// What to design: the drag-free specification (θ_T, h, boundary point,
/// optional forward continuation, g) plus the rider and air, and the pop.
#[derive(Debug, Clone, PartialEq)]
pub struct DragEfhSurfaceSpec {
    /// θ_T (rad), h (m), (x_F, y_F) (m), `forward_to_x_m` and g (m/s²), as for
    /// Eq. 20. `base.gravity_m_s2` must equal `conditions.gravity_m_s2`.
    pub base: EfhSurfaceSpec,
    /// Mass, C_dA, ρ, lift-to-drag ratio and wind of the design rider (friction
    /// is not used: the rider is in the air).
    pub conditions: Conditions,
    /// Pop v_p of the design rider, m/s (Eq. 12; 0 for the paper's design
    /// rider, negative for a drop), within ±20 m/s.
    pub pop_m_s: f64,
}

impl DragEfhSurfaceSpec {
    /// Checks the inputs that need no flight (the boundary point's
    /// reachability and EFH are checked by [`constant_efh_surface_with_drag`]).
    ///
    /// # Errors
    /// * [`Error::NotFinite`] for any NaN/infinite number;
    /// * [`Error::OutOfRange`]: θ_T outside (0°, 60°], an invalid h or h(x)
    ///   table, x_F ≤ 0, g ≤ 0 or different from the conditions' g,
    ///   `forward_to_x_m` ≤ x_F, pop outside ±20 m/s, invalid conditions;
    /// * [`Error::BoundaryAboveRampLine`]: without pop, a boundary point on or
    ///   above the ramp line (no takeoff speed reaches it, with or without drag).
    pub fn validate(&self) -> Result<()> {
        let b = &self.base;
        b.validate_inputs()?;
        self.conditions.validate()?;
        if b.gravity_m_s2 != self.conditions.gravity_m_s2 {
            return Err(Error::OutOfRange {
                field: "gravity_m_s2",
                value: b.gravity_m_s2,
                limit: format!("must equal the conditions' g = {} m/s²", self.conditions.gravity_m_s2),
            });
        }
        within("pop_m_s", self.pop_m_s, -MAX_ABS_POP_M_S, MAX_ABS_POP_M_S, " m/s")?;
        if self.pop_m_s == 0.0 {
            b.check_below_ramp_line()?;
        }
        Ok(())
    }
}

/// Tolerances and limits of [`constant_efh_surface_with_drag`]; the one home
/// of every number the design iterates on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DragSurfaceOptions {
    /// The backward (and forward) integration of the surface, in x (m).
    /// Default rtol 1e-8, atol 1e-9 m, events to 1e-10 m, at most 20 000
    /// steps: the surface to ~1e-7 m, far below what snow can be shaped to.
    pub ode: OdeOptions,
    /// A shooting stops when the trial path passes within this height of the
    /// point, m. Default 1e-9: the resulting error in v₀ (≲ 1e-9 m/s) and in
    /// the slope field (≲ 1e-9) is below the surface integration's tolerance.
    pub shooting_tol: f64,
    /// Most trial flights per shooting. Default 40 (a warm-started solve
    /// takes 2, rarely 3; from a cold start about 5).
    pub max_shots: usize,
    /// Fastest takeoff tried, m/s; a point that needs more is
    /// [`Error::PointOutOfReach`]. Default 40 (as
    /// [`crate::analysis::landing::LandingOptions`]); at most 100.
    pub max_takeoff_speed_m_s: f64,
    /// Each trial flight (time integration, s). Default rtol 1e-9, atol
    /// 1e-10, the crossing of x = x_P located to 1e-13 s, 30 s limit. The
    /// flight is smooth and nearly a parabola (which DP5 integrates exactly),
    /// so the actual error is far below the tolerance: tightening to 1e-10
    /// moves the Fig. 9 drag surface by 1e-11 m (and costs 40 % more), so the
    /// secant sees a miss that is smooth well below `shooting_tol`.
    pub flight: FlightOptions,
}

impl Default for DragSurfaceOptions {
    fn default() -> Self {
        Self {
            ode: OdeOptions { rtol: 1e-8, atol: 1e-9, event_tol: 1e-10, max_steps: 20_000, ..OdeOptions::default() },
            shooting_tol: 1e-9,
            max_shots: 40,
            max_takeoff_speed_m_s: 40.0,
            flight: FlightOptions {
                ode: OdeOptions { rtol: 1e-9, atol: 1e-10, event_tol: 1e-13, ..OdeOptions::default() },
                ..FlightOptions::default()
            },
        }
    }
}

impl DragSurfaceOptions {
    /// Checks every field.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] / [`Error::NotFinite`] naming the field: a
    /// tolerance ≤ 0, fewer than 2 or more than 10 000 shots, a speed limit
    /// outside (0, 100] m/s, a flight-time limit ≤ 0, no integration steps.
    pub fn validate(&self) -> Result<()> {
        positive("ode.rtol", self.ode.rtol)?;
        positive("ode.atol", self.ode.atol)?;
        positive("ode.event_tol", self.ode.event_tol)?;
        within("ode.max_steps", self.ode.max_steps as f64, 1.0, MAX_ODE_STEPS, "")?;
        positive("shooting_tol", self.shooting_tol)?;
        within("max_shots", self.max_shots as f64, 2.0, MAX_SHOTS, "")?;
        positive("max_takeoff_speed_m_s", self.max_takeoff_speed_m_s)?;
        within("max_takeoff_speed_m_s", self.max_takeoff_speed_m_s, 0.0, MAX_SPEED_M_S, " m/s")?;
        positive("flight.ode.rtol", self.flight.ode.rtol)?;
        positive("flight.ode.atol", self.flight.ode.atol)?;
        positive("max_flight_time_s", self.flight.max_flight_time_s)?;
        Ok(())
    }
}

/// The drag flight through one point, from [`takeoff_through_with_drag`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PassThrough {
    /// No-pop takeoff speed v₀ along the ramp, m/s (the pop is added on top).
    pub takeoff_speed_m_s: f64,
    /// In-plane speed v_J at the point, m/s.
    pub speed_m_s: f64,
    /// Flight-path angle θ_J at the point, rad (negative descending).
    pub flight_angle_rad: f64,
    /// Trial flights the shooting took.
    pub shots: usize,
}

/// Warm start of a shooting: the previous solve's x and v₀, v₀'s ratio to
/// the Eq. 13 speed of its point and that ratio's x-rate (from the last two
/// solves), and the ratio of its miss slope ∂miss/∂v₀ to the drag-free one.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Warm {
    x: f64,
    v0: f64,
    ratio: f64,
    ratio_dx: f64,
    dratio: f64,
}

/// A solved shooting: v₀ and the velocity (vx, vy) at the point, m/s.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Shot {
    v0: f64,
    vx: f64,
    vy: f64,
}

/// Everything a trial flight needs, copied out of the spec and options.
#[derive(Debug, Clone, Copy)]
struct Shooter {
    sin_t: f64,
    cos_t: f64,
    tan_t: f64,
    pop: f64,
    g: f64,
    air: AirForces,
    flight: FlightOptions,
    tol: f64,
    max_shots: usize,
    v_min: f64,
    v_max: f64,
}

impl Shooter {
    fn new(takeoff_angle_rad: f64, pop_m_s: f64, c: &Conditions, opts: &DragSurfaceOptions) -> Self {
        let (sin_t, cos_t) = takeoff_angle_rad.sin_cos();
        let tan_t = sin_t / cos_t;
        // A popped rider slower than v_p tanθ_T leaves the lip moving uphill.
        let v_min =
            if pop_m_s > 0.0 { pop_m_s * tan_t * (1.0 + UPHILL_MARGIN_REL) + MIN_SPEED_M_S } else { MIN_SPEED_M_S };
        Self {
            sin_t,
            cos_t,
            tan_t,
            pop: pop_m_s,
            g: c.gravity_m_s2,
            air: AirForces::of(c),
            flight: opts.flight,
            tol: opts.shooting_tol,
            max_shots: opts.max_shots,
            v_min,
            v_max: opts.max_takeoff_speed_m_s,
        }
    }

    /// Eq. 13 speed (no drag, no pop) through (x, y), m/s; `None` on or above
    /// the ramp line.
    fn v_eq13(&self, x: f64, y: f64) -> Option<f64> {
        impact::takeoff_speed_through_m_s(x, y, self.sin_t.atan2(self.cos_t), self.g)
    }

    /// Drag-free ∂y(x_P)/∂v₀ at the solution, m/(m/s): g x²/(v³cos²θ) =
    /// 2(x tanθ − y)/v (floored for points above the ramp line, reachable
    /// only with pop).
    fn d_free(&self, x: f64, y: f64, v: f64) -> f64 {
        (2.0 * (x * self.tan_t - y)).max(D_FREE_FLOOR_REL * x) / v
    }

    /// One trial flight with takeoff speed `v0`: the miss at (x_p, y_p), m
    /// (see the module docs), and the velocity where the flight stopped.
    ///
    /// The right-hand side is Eq. 9 in the plane, the one
    /// [`crate::motion::flight::fly_numeric`] integrates.
    fn miss(&self, v0: f64, x_p: f64, y_p: f64) -> Result<(f64, f64, f64)> {
        let vx0 = v0 * self.cos_t - self.pop * self.sin_t;
        let vy0 = v0 * self.sin_t + self.pop * self.cos_t;
        let rhs = |_t: f64, s: &[f64; 4]| {
            let a = self.air.accel_m_s2([s[2], s[3], 0.0]);
            [s[2], s[3], a[0], a[1]]
        };
        // Events fire on > 0 → ≤ 0: reaching the vertical line, falling through y_P.
        let events = |_t: f64, s: &[f64; 4]| [x_p - s[0], s[1] - y_p];
        let stop =
            integrate(rhs, 0.0, [0.0, 0.0, vx0, vy0], self.flight.max_flight_time_s, &self.flight.ode, events, |_| {})?;
        let s = match stop {
            Stop::Event { y, .. } | Stop::End { y, .. } => y,
        };
        // At x = x_P the second term vanishes; otherwise it extends the path
        // along its tangent to x_P (a rider still moving uphill in x at the
        // time limit counts as far too slow).
        let ext = if s[2] > 0.0 { s[3] / s[2] * (x_p - s[0]) } else { -UPHILL_MISS_M };
        Ok((s[1] - y_p + ext, s[2], s[3]))
    }

    /// The takeoff speed whose drag flight passes through (x, y), by the
    /// shared shooting ([`shoot`]) from `warm`; returns the shot, the new warm
    /// start and the number of flights.
    fn solve(&self, x: f64, y: f64, warm: Warm) -> Result<(Shot, Warm, usize)> {
        let vref = self.v_eq13(x, y);
        let guess = match vref {
            Some(vr) if warm.ratio.is_finite() => (warm.ratio + warm.ratio_dx * (x - warm.x)) * vr,
            _ => warm.v0,
        };
        let v =
            if guess.is_finite() { guess.clamp(self.v_min, self.v_max) } else { self.v_max.min(FALLBACK_GUESS_M_S) };
        let dr = if warm.dratio.is_finite() { warm.dratio.clamp(1.0 / DRATIO_MAX, DRATIO_MAX) } else { 1.0 };
        let start = Start { param: v, slope: Some(dr * self.d_free(x, y, v)) };
        let opts = ShootOptions {
            min: self.v_min,
            max: self.v_max,
            max_trials: self.max_shots,
            growth: STEP_FACTOR,
            max_step_factor: STEP_FACTOR,
            collapse: SPEED_REL_TOL * self.v_max,
        };
        let trial = |v: f64| self.miss(v, x, y).map(|(r, vx, vy)| Trial::Miss(r, (vx, vy)));
        let hit = shoot(trial, start, |r, _| r.abs() <= self.tol, |v, _| self.d_free(x, y, v), &opts)
            .map_err(|e| self.missed(x, y, e))?;
        let (v, (vx, vy)) = (hit.param, hit.value);
        let d = hit.slope.unwrap_or_else(|| self.d_free(x, y, v));
        let ratio = vref.map_or(f64::NAN, |vr| v / vr);
        // The ratio's x-rate from this solve and the previous one, if they are
        // far enough apart in x for the difference to mean something.
        let ratio_dx = if (x - warm.x).abs() > RATE_MIN_DX_M && (ratio - warm.ratio).is_finite() {
            (ratio - warm.ratio) / (x - warm.x)
        } else {
            warm.ratio_dx
        };
        let warm = Warm { x, v0: v, ratio, ratio_dx, dratio: d / self.d_free(x, y, v) };
        Ok((Shot { v0: v, vx, vy }, warm, hit.trials))
    }

    /// A shooting that ended without a path through (x_m, y_m), as an error with its values.
    fn missed(&self, x_m: f64, y_m: f64, e: Missed<Error>) -> Error {
        match e {
            Missed::Trial(e) => e,
            Missed::AtMax { miss } => {
                Error::PointOutOfReach { x_m, y_m, max_takeoff_speed_m_s: self.v_max, short_by_m: -miss }
            }
            Missed::AtMin { .. } => Error::PointAboveSlowestPath { x_m, y_m, min_takeoff_speed_m_s: self.v_min },
            Missed::Jump { param, best_miss, .. } => {
                Error::PathJumpsAcrossPoint { x_m, y_m, takeoff_speed_m_s: param, miss_m: best_miss }
            }
            Missed::Budget { param, best_miss, trials } => {
                Error::ShootingDidNotConverge { x_m, y_m, trials, takeoff_speed_m_s: param, miss_m: best_miss }
            }
        }
    }
}

/// The drag flight from the lip at `takeoff_angle_rad` (rad, positive rising)
/// with pop `pop_m_s` (m/s) under `conditions` that passes through
/// (`x_m`, `y_m`) (m, from the lip): its takeoff speed and its speed and
/// angle there, by the shooting of the module docs (cold start from the
/// Eq. 13 speed). Tolerances from `opts`.
///
/// # Errors
/// Invalid options or conditions; x ≤ 0 or a non-finite point
/// ([`Error::OutOfRange`] / [`Error::NotFinite`]); [`Error::PointOutOfReach`] if
/// no takeoff up to `opts.max_takeoff_speed_m_s` reaches the point;
/// [`Error::ShootingDidNotConverge`] if the shooting does not converge within
/// `opts.max_shots` flights; [`Error::PathJumpsAcrossPoint`] if the path
/// height there jumps with the takeoff speed.
pub fn takeoff_through_with_drag(
    x_m: f64,
    y_m: f64,
    takeoff_angle_rad: f64,
    pop_m_s: f64,
    conditions: &Conditions,
    opts: &DragSurfaceOptions,
) -> Result<PassThrough> {
    opts.validate()?;
    conditions.validate()?;
    positive("x_m", x_m)?;
    finite("y_m", y_m)?;
    within(
        "takeoff_deg",
        finite("takeoff_angle_rad", takeoff_angle_rad)?.to_degrees(),
        -MAX_ABS_TAKEOFF_DEG,
        MAX_ABS_TAKEOFF_DEG,
        "°",
    )?;
    within("pop_m_s", pop_m_s, -MAX_ABS_POP_M_S, MAX_ABS_POP_M_S, " m/s")?;
    let sh = Shooter::new(takeoff_angle_rad, pop_m_s, conditions, opts);
    let (shot, _, shots) = sh.solve(x_m, y_m, cold_start(&sh, x_m, y_m))?;
    Ok(PassThrough {
        takeoff_speed_m_s: shot.v0,
        speed_m_s: shot.vx.hypot(shot.vy),
        flight_angle_rad: shot.vy.atan2(shot.vx),
        shots,
    })
}

fn cold_start(sh: &Shooter, x: f64, y: f64) -> Warm {
    let v0 = sh.v_eq13(x, y).unwrap_or(10.0);
    Warm { x, v0, ratio: 1.0, ratio_dx: 0.0, dratio: 1.0 }
}

/// The drag shooting at one point, with what the surface equation needs.
#[derive(Debug, Clone, Copy)]
struct Local {
    shot: Shot,
    /// v_J²/2g at the point, m.
    energy_height_m: f64,
    /// θ_J + asin √min(2gh/v_J², 1), rad: the surface tangent angle.
    arg: f64,
}

fn local(shot: Shot, h: f64, g: f64) -> Local {
    let v2 = shot.vx * shot.vx + shot.vy * shot.vy;
    let ratio = if v2 > 0.0 { 2.0 * g * h / v2 } else { f64::INFINITY };
    let arg = shot.vy.atan2(shot.vx) + ratio.clamp(0.0, 1.0).sqrt().asin();
    Local { shot, energy_height_m: v2 / (2.0 * g), arg }
}

/// The slope field y' = tan θ_L(x, y) during an integration: the warm start,
/// a one-entry memo and the warm starts kept at step ends live in cells
/// because the integrator's right-hand side, event function and step
/// callback all read them; a shooting failure is parked in `error` and
/// surfaces as NaN, which stops the integration.
struct Field<'a> {
    sh: Shooter,
    efh: &'a EfhTarget,
    warm: Cell<Warm>,
    boundary_warm: Cell<Warm>,
    memo: Cell<Option<(f64, f64, Local)>>,
    knots: RefCell<Vec<(f64, Warm)>>,
    shots: Cell<usize>,
    error: RefCell<Option<Error>>,
}

impl Field<'_> {
    fn at(&self, x: f64, y: f64) -> Result<Local> {
        if let Some((mx, my, l)) = self.memo.get() {
            if mx == x && my == y {
                return Ok(l);
            }
        }
        let (shot, warm, n) = self.sh.solve(x, y, self.warm.get())?;
        self.warm.set(warm);
        self.shots.set(self.shots.get() + n);
        let l = local(shot, self.efh.at(x), self.sh.g);
        self.memo.set(Some((x, y, l)));
        Ok(l)
    }

    /// The shooting at (x, y), or `None` with its error parked.
    fn parked(&self, x: f64, y: f64) -> Option<Local> {
        self.at(x, y)
            .map_err(|e| {
                self.error.borrow_mut().get_or_insert(e);
            })
            .ok()
    }

    /// The parked shooting error if there is one, else `e`.
    fn explain(&self, e: Error) -> Error {
        self.error.borrow_mut().take().unwrap_or(e)
    }
}

impl SlopeField for Field<'_> {
    fn tangent_argument(&self, x: f64, y: f64) -> f64 {
        self.parked(x, y).map_or(f64::NAN, |l| l.arg)
    }
    fn energy_height_m(&self, x: f64, y: f64) -> f64 {
        self.parked(x, y).map_or(f64::NAN, |l| l.energy_height_m)
    }
    /// The last right-hand side of a DP5 step is at its end: the warm start
    /// now belongs to x.
    fn step_done(&self, x: f64) {
        self.knots.borrow_mut().push((x, self.warm.get()));
    }
    fn restart_at_boundary(&self) {
        self.warm.set(self.boundary_warm.get());
    }
}

/// The kind of [`ConstantEfhSurface`] designed for a rider with drag: its
/// heights, slopes and curvature come from the steps' quartics (see the
/// module docs); queries that need the flight shoot from the warm starts
/// kept at every step end.
#[derive(Debug, Clone)]
pub struct WithDrag {
    spec: DragEfhSurfaceSpec,
    opts: DragSurfaceOptions,
    /// (x, warm start) at every step end, ascending x: queries that shoot
    /// start from the nearest.
    knots: Vec<(f64, Warm)>,
    shots: usize,
}

/// A constant-EFH landing surface for a rider *with drag*, built by
/// [`constant_efh_surface_with_drag`].
pub type DragEfhSurface = ConstantEfhSurface<WithDrag>;

impl WithDrag {
    /// Warm start for a shooting at x: the ratios interpolated between the
    /// neighbouring step ends.
    fn warm_at(&self, x: f64) -> Warm {
        let k = &self.knots;
        let i = k.partition_point(|p| p.0 < x).clamp(1, k.len().max(2) - 1);
        let (Some(a), Some(b)) = (k.get(i - 1), k.get(i)) else {
            return k.first().map_or(Warm { x, v0: 10.0, ratio: 1.0, ratio_dx: 0.0, dratio: 1.0 }, |p| p.1);
        };
        let f = if b.0 > a.0 { ((x - a.0) / (b.0 - a.0)).clamp(0.0, 1.0) } else { 0.0 };
        let mix = |p: f64, q: f64| p + f * (q - p);
        // The interpolation already follows the ratio's x-dependence.
        Warm {
            x,
            v0: mix(a.1.v0, b.1.v0),
            ratio: mix(a.1.ratio, b.1.ratio),
            ratio_dx: 0.0,
            dratio: mix(a.1.dratio, b.1.dratio),
        }
    }

    /// The shooting through (x, y) from the nearest warm start.
    fn shoot(&self, x: f64, y: f64) -> Result<Local> {
        let sh = Shooter::new(self.spec.base.takeoff_angle_rad, self.spec.pop_m_s, &self.spec.conditions, &self.opts);
        let (shot, _, _) = sh.solve(x, y, self.warm_at(x))?;
        Ok(local(shot, self.spec.base.efh.at(x), sh.g))
    }
}

impl SurfaceKind for WithDrag {
    type Spec = DragEfhSurfaceSpec;
    fn spec(&self) -> &DragEfhSurfaceSpec {
        &self.spec
    }
    fn base(&self) -> &EfhSurfaceSpec {
        &self.spec.base
    }
    /// The step's quartic: y, y' and κ = y''/(1+y'²)^{3/2}.
    fn point(&self, step: &Step, x: f64) -> SurfacePoint {
        let (y, dy, ddy) = step.eval(x);
        SurfacePoint { y_m: y, slope: dy, curvature_per_m: ddy / (1.0 + dy * dy).powf(1.5) }
    }
    /// By shooting; `None` if the shooting fails.
    fn takeoff_speed_through_m_s(&self, x_m: f64, y_m: f64) -> Option<f64> {
        self.shoot(x_m, y_m).ok().map(|l| l.shot.v0)
    }
}

/// Designs a constant-EFH landing surface for a rider with drag (and lift,
/// wind and pop as given): integrates y' = tan(θ_J + asin √(2gh/v_J²))
/// backward from (x_F, y_F) toward the lip, with (θ_J, v_J) of the drag
/// flight through each point found by shooting, until the edge
/// ([`EdgeReason`](super::efh_surface::EdgeReason)); then, if `forward_to_x_m` is set, forward from x_F until
/// there or until the surface is steeper than 89° ([`ForwardEnd`](super::efh_surface::ForwardEnd)).
///
/// # Example
/// The Fig. 9 boundary (θ_T = 25°, h = 1 m, through (40 m, −10 m)) for the
/// paper's Sec. III.B rider.
/// ```
/// use parkjump::design::drag_surface::*;
/// use parkjump::design::efh_surface::{EdgeReason, EfhSurfaceSpec, EfhTarget};
/// use parkjump::surfaces::Profile;
/// use parkjump::Conditions;
///
/// let spec = DragEfhSurfaceSpec {
///     base: EfhSurfaceSpec {
///         takeoff_angle_rad: 25f64.to_radians(),
///         efh: EfhTarget::Constant(1.0),
///         end_x_m: 40.0,
///         end_y_m: -10.0,
///         forward_to_x_m: None,
///         gravity_m_s2: 9.81,
///     },
///     conditions: Conditions::default(),
///     pop_m_s: 0.0,
/// };
/// let surface = constant_efh_surface_with_drag(&spec, &DragSurfaceOptions::default())?;
/// assert_eq!(surface.edge_reason(), EdgeReason::SingularPoint);
/// // The drag flight that lands at x = 20 m meets the snow with EFH = 1 m.
/// let x = 20.0;
/// let p = takeoff_through_with_drag(x, surface.height_m(x), spec.base.takeoff_angle_rad, 0.0,
///                                   &spec.conditions, &DragSurfaceOptions::default())?;
/// let efh = p.speed_m_s.powi(2) * (p.flight_angle_rad - surface.angle_rad(x)).sin().powi(2) / (2.0 * 9.81);
/// assert!((efh - 1.0).abs() < 1e-6);
/// # Ok::<(), parkjump::Error>(())
/// ```
///
/// # Errors
/// As [`DragEfhSurfaceSpec::validate`] and [`DragSurfaceOptions::validate`];
/// [`Error::PointOutOfReach`] if no takeoff up to the speed limit reaches
/// the boundary point; [`Error::EfhTooLargeAtBoundary`] if h ≥ v_J²/2g
/// there (no surface angle gives that much EFH);
/// [`Error::SurfaceVerticalAtBoundary`] if the surface would already be
/// vertical there; any shooting
/// failure during the integration (naming the point); [`Error::StepLimit`]
/// past `opts.ode.max_steps`.
pub fn constant_efh_surface_with_drag(spec: &DragEfhSurfaceSpec, opts: &DragSurfaceOptions) -> Result<DragEfhSurface> {
    opts.validate()?;
    spec.validate()?;
    let b = &spec.base;
    let sh = Shooter::new(b.takeoff_angle_rad, spec.pop_m_s, &spec.conditions, opts);
    let (xf, yf) = (b.end_x_m, b.end_y_m);
    let cold = cold_start(&sh, xf, yf);
    let field = Field {
        sh,
        efh: &b.efh,
        warm: Cell::new(cold),
        boundary_warm: Cell::new(cold),
        memo: Cell::new(None),
        knots: RefCell::new(Vec::new()),
        shots: Cell::new(0),
        error: RefCell::new(None),
    };
    // The boundary point must be reachable (this error names it and the
    // speed limit); its edges are checked by the shared driver.
    field.at(xf, yf)?;
    field.boundary_warm.set(field.warm.get());
    field.step_done(xf);
    let limits = Limits { x_lip_min_m: X_LIP_MIN_M, singular_margin: SINGULAR_MARGIN, tan_t: sh.tan_t };
    let (steps, extent) = integrate_surface(&field, b, &opts.ode, limits).map_err(|e| field.explain(e))?;
    let mut knots = field.knots.take();
    knots.retain(|k| extent.contains(k.0));
    knots.sort_by(|p, q| p.0.total_cmp(&q.0));
    let kind = WithDrag { spec: spec.clone(), opts: *opts, knots, shots: field.shots.get() };
    Ok(ConstantEfhSurface { kind, steps, extent })
}

impl DragEfhSurface {
    /// The options it was designed with (queries that shoot use them too).
    pub fn options(&self) -> &DragSurfaceOptions {
        &self.kind.opts
    }
    /// Trial flights the design took (a cost measure).
    pub fn shots(&self) -> usize {
        self.kind.shots
    }

    /// The surface equation's own slope at (x, y(x)): tan(θ_J + asin √(2gh/v_J²))
    /// with the drag flight found by shooting (dimensionless). [`Profile::slope`]
    /// (the continuous extension's derivative) equals it at every step end
    /// and agrees with it to ~1e-7 in between (measured; largest near the edge).
    ///
    /// # Errors
    /// [`Error::OutsideProfile`] outside [edge, end]; a shooting failure.
    pub fn slope_from_field(&self, x_m: f64) -> Result<f64> {
        if !self.extent.contains(x_m) {
            return Err(Error::OutsideProfile { x_m, start_m: self.extent.edge_x_m, end_m: self.extent.end_x_m });
        }
        Ok(slope_of(self.kind.shoot(x_m, self.height_m(x_m))?.arg))
    }

    /// Largest height difference |y_drag(x) − y_other(x)|, m, over the x-range
    /// both surfaces cover, and the x where it occurs, m: sampled at
    /// 4000 evenly spaced x and refined by golden section
    /// around the largest sample ([`maximize`]).
    ///
    /// # Errors
    /// [`Error::NoSolution`] when the x-ranges do not overlap;
    /// [`Error::NotANumberInside`] when a height is not a number at a sample.
    pub fn max_difference_from_m(&self, other: &EfhSurface) -> Result<(f64, f64)> {
        let a = self.extent.edge_x_m.max(other.edge_x_m());
        let b = self.extent.end_x_m.min(other.end_x_m());
        if a.is_nan() || b.is_nan() || b < a {
            return Err(Error::NoSolution {
                what: "difference between the surfaces",
                reason: format!("they cover no common x (the one with drag from {a:.2} m to {b:.2} m)"),
            });
        }
        let diff = |x: f64| (self.height_m(x) - other.height_m(x)).abs();
        let (x, d) = maximize(diff, a, b, DIFFERENCE_SAMPLES, "the difference between the surfaces", "m from the lip")?;
        Ok((d, x))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::landing::{efh_profile, LandingOptions};
    use crate::conditions::G_M_S2;
    use crate::design::efh_surface::tests::spec as base;
    use crate::design::efh_surface::{constant_efh_surface, EdgeReason, ForwardEnd};
    use crate::motion::flight::Launch;

    fn deg(d: f64) -> f64 {
        d.to_radians()
    }

    /// The Fig. 9 boundary with the paper's Sec. III.B rider (m 75 kg,
    /// C_dA 0.557 m², ρ 0.90 kg/m³).
    fn fig9_drag() -> DragEfhSurfaceSpec {
        DragEfhSurfaceSpec { base: base(25.0, 1.0, 40.0, -10.0), conditions: Conditions::default(), pop_m_s: 0.0 }
    }

    fn designed(spec: &DragEfhSurfaceSpec) -> DragEfhSurface {
        constant_efh_surface_with_drag(spec, &DragSurfaceOptions::default()).expect("design")
    }

    /// EFH along `s` by [`efh_profile`] (its own flights, with `c` and `pop`),
    /// stations every `spacing` m from a metre past the edge to x_F.
    fn efh_along(s: &impl Profile, edge_x: f64, pop: f64, c: &Conditions, spacing: f64) -> Vec<(f64, f64)> {
        let lo = LandingOptions { spacing_m: spacing, ..LandingOptions::default() };
        let p = efh_profile(s, deg(25.0), pop, c, edge_x + 1.0, 40.0, &lo).expect("profile");
        p.stations
            .iter()
            .map(|st| (st.x_m, st.efh_m.unwrap_or_else(|| panic!("x = {}: {:?}", st.x_m, st.reason))))
            .collect()
    }

    #[test]
    fn without_drag_it_is_the_eq20_surface() {
        // Same boundary, C_dA = 0: the shooting machinery must reproduce
        // Eq. 20. Both integrations carry ~1e-8 relative error; the shooting
        // adds ≲ 1e-9 to the slope field. Measured max |Δy| 1.7e-8 m, held
        // to the brief's 1e-6 m.
        let spec = DragEfhSurfaceSpec { conditions: Conditions::drag_free(), ..fig9_drag() };
        let s = designed(&spec);
        let tight = OdeOptions { rtol: 1e-10, atol: 1e-12, ..OdeOptions::default() };
        let free = constant_efh_surface(&spec.base, &tight).unwrap();
        let (dy, at) = s.max_difference_from_m(&free).unwrap();
        assert!(dy < 1e-6, "max |Δy| = {dy} m at x = {at} m");
        assert_eq!(s.edge_reason(), free.edge_reason());
        assert!((s.edge_x_m() - free.edge_x_m()).abs() < 1e-4, "edges {} vs {}", s.edge_x_m(), free.edge_x_m());
        // Takeoff speeds: Eq. 13 (closed form) vs the shooting, to 1e-7 m/s.
        for x in [2.0, 10.0, 25.0, 40.0] {
            let (a, b) = (s.takeoff_speed_m_s(x).unwrap(), free.takeoff_speed_m_s(x).unwrap());
            assert!((a - b).abs() < 1e-7, "x = {x}: {a} vs {b} m/s");
        }
    }

    #[test]
    fn with_drag_the_design_efh_is_met_and_eq20_is_not() {
        // Fig. 9 boundary, Sec. III.B rider. efh_profile flies its own drag
        // flights (fly_numeric, time-parametrised, landing on the surface)
        // and finds EFH = h to the surface's accuracy: the continuous
        // extension's slope is within ~1e-7 of the field between step ends
        // and ∂EFH/∂θ_L = v_J² sin 2(θ_J − θ_L)/2g ≲ 2√(h v_J²/2g) ≈ 10 m, so
        // ≲ 1e-6 m; measured 2.2e-7 m. Held to the brief's 1e-3 m.
        let spec = fig9_drag();
        let s = designed(&spec);
        assert_eq!(s.edge_reason(), EdgeReason::SingularPoint);
        let c = spec.conditions;
        for (x, e) in efh_along(&s, s.edge_x_m(), 0.0, &c, 1.0) {
            assert!((e - 1.0).abs() < 1e-3, "drag surface, x = {x}: EFH {e} m");
        }
        // The drag-free Eq. 20 surface with the same boundary, flown with
        // drag: drag slows and steepens the landing, so EFH drifts from
        // 0.995 m (x ≈ 5 m) to 1.231 m at x_F — "modest" (Fig. 11b). Held
        // to (0.1, 0.4) m for the largest departure.
        let free = constant_efh_surface(&spec.base, &OdeOptions::default()).unwrap();
        let along = efh_along(&free, s.edge_x_m(), 0.0, &c, 1.0);
        let (x_worst, e_worst) =
            along.iter().copied().max_by(|a, b| (a.1 - 1.0).abs().total_cmp(&(b.1 - 1.0).abs())).unwrap();
        assert!(
            (0.1..0.4).contains(&(e_worst - 1.0).abs()),
            "Eq. 20 surface with drag: EFH {e_worst} at x = {x_worst}"
        );
        assert!((x_worst - 40.0).abs() < 1e-9, "largest departure at x = {x_worst}, expected at x_F");
        // "These differ only marginally" (Sec. V): the drag surface sits
        // 0.217 m above the Eq. 20 one at most, at x ≈ 25.5 m (both pass
        // through (40, −10)). Held to (0.1, 0.4) m.
        let (dy, at) = s.max_difference_from_m(&free).unwrap();
        assert!((0.1..0.4).contains(&dy) && at > 10.0 && at < 40.0, "max |Δy| = {dy} m at x = {at} m");
        assert!(s.height_m(at) > free.height_m(at), "the drag surface is the higher one");
    }

    #[test]
    fn pop_lift_and_headwind_round_trip() {
        // A design rider with pop 1.2 m/s, lift-to-drag 0.1 and a 3 m/s
        // headwind: checks that the shooting's Eq. 9 (lift, wind, pop signs)
        // is fly_numeric's. Measured 2.0e-7 m; held to 1e-3 m.
        let c = Conditions { lift_drag_ratio: 0.1, wind_x_m_s: -3.0, ..Conditions::default() };
        let spec = DragEfhSurfaceSpec { conditions: c, pop_m_s: 1.2, ..fig9_drag() };
        let s = designed(&spec);
        for (x, e) in efh_along(&s, s.edge_x_m(), 1.2, &c, 2.0) {
            assert!((e - 1.0).abs() < 1e-3, "x = {x}: EFH {e} m");
        }
    }

    #[test]
    fn slopes_curvature_and_speeds_are_consistent() {
        let s = designed(&fig9_drag());
        let opts = DragSurfaceOptions::default();
        let c = Conditions::default();
        let mut x = s.edge_x_m() + 0.01;
        while x < 40.0 {
            // Continuous extension vs the shooting slope: measured ≤ 6.4e-8
            // (largest near the edge, where steps are short and y'' large).
            let (sl, field) = (s.slope(x), s.slope_from_field(x).unwrap());
            assert!((sl - field).abs() < 1e-6, "x = {x}: slope {sl} vs field {field}");
            // Curvature vs a ±1 mm central difference of the field along the
            // tangent: truncation ~1e-9, shooting noise ~1e-9/1e-3; the
            // quartic's y'' error is the local error over h², measured
            // ≤ 4.6e-6 1/m (on |κ| ≈ 0.01–0.04 1/m) from 0.1 m past the edge.
            if x > s.edge_x_m() + 0.1 {
                let d = 1e-3;
                let y = s.height_m(x);
                let f = |dx: f64| slope_of(field_arg(&s, x + dx, y + dx * sl));
                let k_fd = (f(d) - f(-d)) / (2.0 * d) / (1.0 + sl * sl).powf(1.5);
                let k = s.curvature_per_m(x);
                assert!((k - k_fd).abs() < 1e-4, "x = {x}: κ {k} vs differenced {k_fd}");
                assert!(k < 0.0, "x = {x}: κ {k} ≥ 0 (the surface should be convex)");
            }
            x += 0.37;
        }
        // The takeoff speed that lands at x, flown by fly() onto the surface,
        // lands at x (independent integrator set-up and landing search):
        // measured within 2.4e-7 m (fly()'s default rtol 1e-8, stretched in x
        // by the shallow angle between path and snow), held to 1e-6 m; EFH
        // within 8e-8 m, held to 1e-5 m. The cold-start shooting agrees with
        // the surface's warm-started one to 2e-10 m/s, held to 1e-8 m/s.
        for x in [2.0, 10.0, 25.0, 39.0] {
            let v0 = s.takeoff_speed_m_s(x).unwrap();
            let p = takeoff_through_with_drag(x, s.height_m(x), deg(25.0), 0.0, &c, &opts).unwrap();
            assert!((p.takeoff_speed_m_s - v0).abs() < 1e-8, "x = {x}: {v0} vs {}", p.takeoff_speed_m_s);
            let f = crate::motion::flight::fly(&Launch::from_lip(v0, deg(25.0)), &c, &s, &FlightOptions::default())
                .unwrap();
            assert!((f.landing.x_m - x).abs() < 1e-6, "x = {x}: fly() lands at {}", f.landing.x_m);
            let e = f.landing.efh_m();
            assert!((e - 1.0).abs() < 1e-5, "x = {x}: EFH {e}");
        }
        assert_eq!(s.takeoff_speed_m_s(41.0), None);
        assert!(matches!(s.slope_from_field(0.1), Err(Error::OutsideProfile { .. })));
    }

    #[test]
    fn edges_like_eq20() {
        // θ_T = 10°: one member meets the limit curve near the lip, one
        // passes under (0, −h) and runs to X_LIP_MIN_M, as for Eq. 20.
        let spec = DragEfhSurfaceSpec { base: base(10.0, 1.0, 30.0, -6.0), ..fig9_drag() };
        let s = designed(&spec);
        assert_eq!(s.edge_reason(), EdgeReason::SingularPoint);
        assert!(s.edge_x_m() < 0.1 && (s.edge_y_m() + 1.0).abs() < 0.02, "({}, {})", s.edge_x_m(), s.edge_y_m());
        let spec = DragEfhSurfaceSpec { base: base(10.0, 1.5, 30.0, -12.0), ..fig9_drag() };
        let s = designed(&spec);
        assert_eq!(s.edge_reason(), EdgeReason::NearLip);
        assert_eq!(s.edge_x_m(), X_LIP_MIN_M);
        // At the Fig. 9 edge, 2gh/v_J² sits at 1 − SINGULAR_MARGIN to the
        // event tolerance (1e-10 m in x, where d(ratio)/dx is O(1)).
        let s = designed(&fig9_drag());
        let p = takeoff_through_with_drag(
            s.edge_x_m(),
            s.edge_y_m(),
            deg(25.0),
            0.0,
            &Conditions::default(),
            &DragSurfaceOptions::default(),
        )
        .unwrap();
        let ratio = 2.0 * G_M_S2 * 1.0 / (p.speed_m_s * p.speed_m_s);
        assert!((1.0 - ratio).abs() < 1e-6, "2gh/v_J² = {ratio} at the edge");
    }

    #[test]
    fn forward_continuation_and_speed_limit() {
        // 40 → 60 m is reached with EFH = h (measured 2e-7 m, held to 1e-5).
        let mut spec = fig9_drag();
        spec.base.forward_to_x_m = Some(60.0);
        let s = designed(&spec);
        assert_eq!((s.forward_end(), s.end_x_m()), (Some(ForwardEnd::Reached), 60.0));
        let c = Conditions::default();
        for x in [45.0, 59.0] {
            let p = takeoff_through_with_drag(x, s.height_m(x), deg(25.0), 0.0, &c, &DragSurfaceOptions::default())
                .unwrap();
            let e = p.speed_m_s.powi(2) * (p.flight_angle_rad - s.angle_rad(x)).sin().powi(2) / (2.0 * G_M_S2);
            assert!((e - 1.0).abs() < 1e-5, "x = {x}: EFH {e}");
        }
        // Far forward the surface needs more than 40 m/s: an error naming the
        // limit, not a loop.
        spec.base.forward_to_x_m = Some(1e4);
        let e = constant_efh_surface_with_drag(&spec, &DragSurfaceOptions::default()).unwrap_err();
        assert!(matches!(e, Error::PointOutOfReach { max_takeoff_speed_m_s: 40.0, x_m, .. } if x_m > 40.0), "{e}");
    }

    fn err_of(spec: &DragEfhSurfaceSpec) -> Error {
        constant_efh_surface_with_drag(spec, &DragSurfaceOptions::default()).expect_err("should fail")
    }

    #[test]
    fn bad_input_is_an_error_naming_the_value() {
        let with = |b: EfhSurfaceSpec| DragEfhSurfaceSpec { base: b, ..fig9_drag() };
        let e = err_of(&with(base(25.0, 0.0, 40.0, -10.0)));
        assert!(matches!(e, Error::OutOfRange { value, .. } if value == 0.0), "{e}");
        let e = err_of(&with(base(25.0, -1.0, 40.0, -10.0)));
        assert!(matches!(e, Error::OutOfRange { value, .. } if value == -1.0), "{e}");
        let e = err_of(&with(base(25.0, f64::NAN, 40.0, -10.0)));
        assert!(matches!(e, Error::NotFinite { .. }), "{e}");
        let e = err_of(&with(base(25.0, 1.0, 40.0, f64::NAN)));
        assert!(matches!(e, Error::NotFinite { field: "end_y_m", .. }), "{e}");
        let e = err_of(&with(base(f64::NAN, 1.0, 40.0, -10.0)));
        assert!(matches!(e, Error::NotFinite { field: "takeoff_angle_rad", .. }), "{e}");
        let e = err_of(&with(base(70.0, 1.0, 40.0, -10.0)));
        assert!(matches!(e, Error::OutOfRange { field: "takeoff_angle_rad", value, .. } if value == deg(70.0)), "{e}");
        // Above the ramp line (y = 30 tan 25° = 13.99 m).
        let e = err_of(&with(base(25.0, 1.0, 30.0, 20.0)));
        match e {
            Error::BoundaryAboveRampLine { x_m, y_m, ramp_y_m, .. } => {
                assert!(x_m == 30.0 && y_m == 20.0 && (ramp_y_m - 30.0 * 25f64.to_radians().tan()).abs() < 1e-12);
            }
            e => panic!("{e}"),
        }
        // h too large for the drag landing at (30, −6): v_J²/2g = 17.85 m,
        // below the drag-free E = 19.7 m (drag slows the rider).
        let e = err_of(&with(base(25.0, 25.0, 30.0, -6.0)));
        assert!(
            matches!(e, Error::EfhTooLargeAtBoundary { efh_m: 25.0, energy_height_m, .. } if (17.0..19.7).contains(&energy_height_m)),
            "{e}"
        );
        // Not reachable within the speed limit: (40, −10) needs ~19.3 m/s.
        let slow = DragSurfaceOptions { max_takeoff_speed_m_s: 12.0, ..DragSurfaceOptions::default() };
        let e = constant_efh_surface_with_drag(&fig9_drag(), &slow).unwrap_err();
        assert!(
            matches!(e, Error::PointOutOfReach { x_m: 40.0, y_m: -10.0, max_takeoff_speed_m_s: 12.0, short_by_m } if short_by_m > 0.0),
            "{e}"
        );
        // Inconsistent g, bad pop, bad rider, bad options.
        let e = err_of(&with(EfhSurfaceSpec { gravity_m_s2: 9.8, ..fig9_drag().base }));
        assert!(matches!(e, Error::OutOfRange { field: "gravity_m_s2", value, .. } if value == 9.8), "{e}");
        let e = err_of(&DragEfhSurfaceSpec { pop_m_s: 30.0, ..fig9_drag() });
        assert!(matches!(e, Error::OutOfRange { field: "pop_m_s", .. }), "{e}");
        let e = err_of(&DragEfhSurfaceSpec {
            conditions: Conditions { mass_kg: 0.0, ..Conditions::default() },
            ..fig9_drag()
        });
        assert_eq!(e.field(), Some("mass_kg"), "{e}");
        let bad = DragSurfaceOptions { shooting_tol: f64::NAN, ..DragSurfaceOptions::default() };
        assert!(constant_efh_surface_with_drag(&fig9_drag(), &bad).unwrap_err().field() == Some("shooting_tol"));
        // Every loop is bounded: the step cap and the shot cap are errors.
        let few = DragSurfaceOptions {
            ode: OdeOptions { max_steps: 5, ..DragSurfaceOptions::default().ode },
            ..DragSurfaceOptions::default()
        };
        let e = constant_efh_surface_with_drag(&fig9_drag(), &few).unwrap_err();
        assert!(matches!(e, Error::StepLimit { max_steps: 5, .. }), "{e}");
        let two = DragSurfaceOptions { max_shots: 2, ..DragSurfaceOptions::default() };
        let e = takeoff_through_with_drag(40.0, -10.0, deg(25.0), 0.0, &Conditions::default(), &two).unwrap_err();
        assert!(matches!(e, Error::ShootingDidNotConverge { trials: 2, x_m: 40.0, .. }), "{e}");
        let o = DragSurfaceOptions::default();
        let e = takeoff_through_with_drag(0.0, -1.0, deg(25.0), 0.0, &Conditions::default(), &o).unwrap_err();
        assert!(matches!(e, Error::OutOfRange { field: "x_m", .. }), "{e}");
    }

    #[test]
    fn profile_points_and_thirty_degrees() {
        let s = designed(&fig9_drag());
        assert_eq!((s.x_start_m(), s.x_end_m()), (s.edge_x_m(), 40.0));
        assert!((s.height_m(40.0) + 10.0).abs() < 1e-12);
        let pts = s.points(0.5);
        assert_eq!(pts.first().unwrap().0, s.edge_x_m());
        assert_eq!(*pts.last().unwrap(), (40.0, s.height_m(40.0)));
        assert_eq!(pts.len(), ((40.0 - s.edge_x_m()) / 0.5).ceil() as usize + 1);
        assert_eq!(s.points(f64::NAN).len(), 2);
        assert!(s.points(1e-300).len() <= super::super::efh_surface::MAX_POINTS);
        // Outside the extent: the end tangents.
        let p = s.eval(45.0);
        assert!((p.y_m - (-10.0 + 5.0 * s.slope(40.0))).abs() < 1e-12);
        // Continuous across step ends (the extension is C¹ there).
        for w in s.steps().windows(2) {
            let (a, b) = (w[0].eval(w[0].x_hi()), w[1].eval(w[1].x_lo()));
            assert!((a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-9, "at x = {}: {a:?} vs {b:?}", w[0].x_hi());
        }
        let x30 = s.x_where_angle_reaches(deg(30.0)).unwrap().expect("reaches 30°");
        assert!((s.slope(x30) + deg(30.0).tan()).abs() < 1e-9 && x30 > 10.0 && x30 < 40.0, "{x30}");
        // The pitch argument's checks are the shared accessor's, tested on Eq. 20's surface.
        assert_eq!(s.x_where_angle_reaches(deg(60.0)).unwrap(), None);
    }

    /// The tangent argument of the field at an arbitrary (x, y), rad.
    fn field_arg(s: &DragEfhSurface, x: f64, y: f64) -> f64 {
        s.kind.shoot(x, y).unwrap().arg
    }
}
