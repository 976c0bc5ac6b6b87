//! The rider in the air (Eqs. 9–13): quadratic drag on the air-relative
//! velocity, lift, wind, pop, a sideways component; the landing on any
//! surface located by a sign change of height above the snow, refined by
//! Newton's method on the exact height (numerical flights) or Brent's
//! method (the closed-form parabola).

use crate::conditions::Conditions;
use crate::error::{finite, within, Error, Result};
use crate::impact;
use crate::numerics::ode::{
    integrate_refined, CheckPlan, Crossing, DenseStep, EventHooks, OdeOptions, Stop, MAX_EXTRA_CHECKS,
};
use crate::numerics::root::{bracketed_newton, brent, NewtonFailure};
use crate::ranges::{readable, MAX_ABS_LATERAL_M_S, MAX_ABS_POP_M_S, MAX_ABS_TAKEOFF_DEG, MAX_SPEED_M_S};
use crate::surfaces::{corners_near, Bends, ConvexCorner, Profile, ARC_CLEARANCE_M};

/// Horizontal scan step for the closed-form (drag-free) landing search, m:
/// the path's height above the snow is checked this often before a sign
/// change is refined, and also at each convex corner (a kink, or the path's
/// closest approach to an arc round one), where the path could clip the
/// corner between two checks. A curved surface feature narrower than this
/// that pokes above the path between two checks could be missed (none of
/// the paper's shapes, nor a groomed landing, has one).
pub const DRAG_FREE_SCAN_STEP_M: f64 = 0.25;

/// Width to which the apex time (vertical speed zero) of a numeric flight is
/// refined, s: 1e-12 s is far below the integrator's own error.
const APEX_TIME_TOL_S: f64 = 1e-12;

/// How far below the surface a launch may start before it is an error, m:
/// a launch placed on the surface by a computation sits within rounding
/// (≈1e-12 m at park scale) of it; 1 nm separates that from a real mistake.
const START_DEPTH_TOL_M: f64 = 1e-9;

/// How far below the snow a look before the rider has been seen above it
/// must find the path, and how far above the takeoff line the snow there,
/// for the flight to strike a rising surface ([`Error::StrikesRisingSurface`]),
/// m: far above the flights' own error (atol 1e-9 m, and rounding of a
/// launch placed on the snow), far below a survey's (centimetres); the
/// depth is `analyze`'s own for a path below the snow after takeoff.
const STRIKE_TOL_M: f64 = 1e-6;

/// Width to which a drag-free path's closest approach to a corner's centre
/// is found, m: the path's distance from the centre is at its least there,
/// so a miss of 1 µm changes it by about (1e-6 m)² × the path's curvature
/// relative to the circle's (under 1e-11 m), far below any clip worth
/// finding.
const CLOSEST_APPROACH_TOL_M: f64 = 1e-6;

/// Width to which a drag-free landing x is refined, m (far below any
/// survey's or design's precision; Brent gets there in a few steps).
const LANDING_X_TOL_M: f64 = 1e-12;

/// Settings for a flight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightOptions {
    /// Integrator settings (the state is x, y, z in m and vx, vy, vz in m/s).
    pub ode: OdeOptions,
    /// No landing within this time is [`Error::NoLanding`], s.
    pub max_flight_time_s: f64,
    /// Where the landing search looks for the rider above the snow just
    /// after takeoff, whatever the integration steps there.
    pub leave_checks: LeaveChecks,
}

/// Checks of the height above the snow in the first moments of a flight,
/// before the rider has been seen above it (a landing counts only after
/// that): `count` checks `spacing_s` apart from takeoff.
///
/// Why: a rider who drops off the lip slowly, or pops down, is above the
/// snow only briefly before landing on the deck or the lip's own arc, and
/// the integrator's own checks inside a long first step may fall after
/// that landing; these do not depend on the steps. A single flight uses
/// none: its steps start at milliseconds and grow to about 0.1 s over the
/// first few hundredths of a second, each checked at four points, so its
/// checks there are about 0.03 s apart or closer, where its steps put them.
/// An envelope flight's first step is long: its setting and the reasons
/// for it are [`crate::envelope::run::ENVELOPE_LEAVE_CHECKS`]. A count of 0
/// or a spacing that is not above 0 means none.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LeaveChecks {
    /// Time between two checks, and from takeoff to the first, s.
    pub spacing_s: f64,
    /// How many.
    pub count: usize,
}

impl LeaveChecks {
    /// None: the integrator's own checks alone.
    pub const NONE: Self = Self { spacing_s: 0.0, count: 0 };
}

impl Default for FlightOptions {
    fn default() -> Self {
        Self {
            // rtol 1e-8 and atol 1e-9 m: positions to well under a millimetre
            // over a 30 m flight; event refined to 1e-12 s (≈ 1e-11 m).
            // Four interior checks per step keep the landing search at
            // sub-metre resolution even when steps grow long.
            ode: OdeOptions { rtol: 1e-8, atol: 1e-9, event_samples: 3, max_step: 0.5, ..OdeOptions::default() },
            // A park flight lasts 1–4 s; 30 s is a free fall of over 4 km.
            max_flight_time_s: 30.0,
            leave_checks: LeaveChecks::NONE,
        }
    }
}

/// How the rider leaves the snow. Angles in radians; `takeoff_angle_rad` is
/// the tangent angle of the ramp at the lip (positive rising).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Launch {
    /// Lip x, m.
    pub x_m: f64,
    /// Lip y, m.
    pub y_m: f64,
    /// No-pop speed along the ramp, v0, m/s.
    pub speed_m_s: f64,
    /// Ramp angle at the lip θ_T, rad.
    pub takeoff_angle_rad: f64,
    /// Pop speed v_p normal to the ramp (Eq. 12), m/s; negative is a drop.
    pub pop_m_s: f64,
    /// Sideways takeoff velocity, m/s (perpendicular to the jump's plane).
    pub lateral_m_s: f64,
}

impl Launch {
    /// A no-pop takeoff from the origin.
    pub fn from_lip(speed_m_s: f64, takeoff_angle_rad: f64) -> Self {
        Self { x_m: 0.0, y_m: 0.0, speed_m_s, takeoff_angle_rad, pop_m_s: 0.0, lateral_m_s: 0.0 }
    }
    /// The same with pop `pop_m_s`.
    pub fn with_pop(self, pop_m_s: f64) -> Self {
        Self { pop_m_s, ..self }
    }
    /// Initial velocity (vx, vy, vz), m/s: v0(cos θ_T, sin θ_T) + v_p(−sin θ_T, cos θ_T), lateral.
    pub fn velocity_m_s(&self) -> [f64; 3] {
        self.velocity_from_sin_cos(self.takeoff_angle_rad.sin_cos())
    }
    /// [`Self::velocity_m_s`] from (sin θ_T, cos θ_T) already known.
    fn velocity_from_sin_cos(&self, (s, c): (f64, f64)) -> [f64; 3] {
        [self.speed_m_s * c - self.pop_m_s * s, self.speed_m_s * s + self.pop_m_s * c, self.lateral_m_s]
    }
    /// Eq. 12: speed and direction with pop, (v_{0+p}, θ_{T+p}).
    pub fn with_pop_speed_angle(&self) -> (f64, f64) {
        (self.speed_m_s.hypot(self.pop_m_s), self.takeoff_angle_rad + (self.pop_m_s / self.speed_m_s).atan())
    }
    fn validate(&self) -> Result<()> {
        finite("lip x_m", self.x_m)?;
        finite("lip y_m", self.y_m)?;
        within("speed_m_s", self.speed_m_s, 0.0, MAX_SPEED_M_S, " m/s")?;
        within("takeoff_deg", self.takeoff_angle_rad.to_degrees(), -MAX_ABS_TAKEOFF_DEG, MAX_ABS_TAKEOFF_DEG, "°")?;
        within("pop_m_s", self.pop_m_s, -MAX_ABS_POP_M_S, MAX_ABS_POP_M_S, " m/s")?;
        within("lateral_m_s", self.lateral_m_s, -MAX_ABS_LATERAL_M_S, MAX_ABS_LATERAL_M_S, " m/s")?;
        Ok(())
    }
}

/// Where and how the rider meets the snow.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Landing {
    /// Time since takeoff, s.
    pub t_s: f64,
    /// Landing x, m.
    pub x_m: f64,
    /// Landing y, m.
    pub y_m: f64,
    /// Sideways offset from the centre line, m.
    pub z_m: f64,
    /// Velocity at impact, m/s.
    pub velocity_m_s: [f64; 3],
    /// Tangent angle of the snow at the landing point, rad.
    pub surface_angle_rad: f64,
    /// x of the snow point the landing touches, m: the landing x on the
    /// snow itself; on a mass-centre surface ([`crate::surfaces::offset::OffsetProfile`])
    /// the foot point under the mass centre ([`Profile::eval_with_foot`]).
    pub foot_x_m: f64,
    /// g used, m/s².
    gravity_m_s2: f64,
}

impl Landing {
    /// Impact speed (all three components), m/s.
    pub fn speed_m_s(&self) -> f64 {
        let [a, b, c] = self.velocity_m_s;
        (a * a + b * b + c * c).sqrt()
    }
    /// In-plane speed v_J, m/s.
    pub fn in_plane_speed_m_s(&self) -> f64 {
        self.velocity_m_s[0].hypot(self.velocity_m_s[1])
    }
    /// Flight-path angle θ_J at impact, rad (negative descending).
    pub fn flight_angle_rad(&self) -> f64 {
        self.velocity_m_s[1].atan2(self.velocity_m_s[0])
    }
    /// Angle between the path and the snow, θ_L − θ_J, rad (positive into the snow).
    pub fn landing_angle_rad(&self) -> f64 {
        self.surface_angle_rad - self.flight_angle_rad()
    }
    /// Velocity component into the snow, m/s.
    pub fn normal_speed_m_s(&self) -> f64 {
        impact::normal_speed_m_s(self.velocity_m_s[0], self.velocity_m_s[1], self.surface_angle_rad)
    }
    /// Equivalent fall height, Eq. 7, m.
    pub fn efh_m(&self) -> f64 {
        impact::efh_m(self.velocity_m_s[0], self.velocity_m_s[1], self.surface_angle_rad, self.gravity_m_s2)
    }
}

/// One point of a flight path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightSample {
    /// Time since takeoff, s.
    pub t_s: f64,
    /// Position (x, y, z), m.
    pub position_m: [f64; 3],
    /// Velocity, m/s.
    pub velocity_m_s: [f64; 3],
}

#[derive(Debug, Clone, PartialEq)]
enum Path {
    Parabola { p0: [f64; 3], v0: [f64; 3], g: f64 },
    Numeric { steps: Vec<DenseStep<6>> },
}

/// A flight from takeoff to landing.
#[derive(Debug, Clone, PartialEq)]
pub struct Flight {
    /// How it started.
    pub launch: Launch,
    /// How it ended.
    pub landing: Landing,
    path: Path,
}

impl Flight {
    /// Flight time, s.
    pub fn flight_time_s(&self) -> f64 {
        self.landing.t_s
    }
    /// True when the path is the closed-form parabola (no drag).
    pub fn is_closed_form(&self) -> bool {
        matches!(self.path, Path::Parabola { .. })
    }
    /// State at time `t_s` (clamped to the flight).
    pub fn sample_at(&self, t_s: f64) -> FlightSample {
        let t = t_s.clamp(0.0, self.landing.t_s);
        match &self.path {
            Path::Parabola { p0, v0, g } => FlightSample {
                t_s: t,
                position_m: [p0[0] + v0[0] * t, p0[1] + v0[1] * t - 0.5 * g * t * t, p0[2] + v0[2] * t],
                velocity_m_s: [v0[0], v0[1] - g * t, v0[2]],
            },
            Path::Numeric { steps } => {
                let i = steps.partition_point(|s| s.t1() < t).min(steps.len() - 1);
                let y = steps[i].eval(t);
                FlightSample { t_s: t, position_m: [y[0], y[1], y[2]], velocity_m_s: [y[3], y[4], y[5]] }
            }
        }
    }
    /// `n` (≥ 2) samples evenly spaced in time from takeoff to landing.
    pub fn samples(&self, n: usize) -> Vec<FlightSample> {
        let n = n.max(2);
        (0..n).map(|i| self.sample_at(self.landing.t_s * i as f64 / (n - 1) as f64)).collect()
    }
    /// Highest point of the path: (t_s, x_m, y_m). At takeoff if the path
    /// starts downward.
    pub fn apex(&self) -> (f64, f64, f64) {
        let vy = |t: f64| self.sample_at(t).velocity_m_s[1];
        let t_end = self.landing.t_s;
        let t_apex = if vy(0.0) <= 0.0 {
            0.0
        } else if vy(t_end) >= 0.0 {
            t_end
        } else {
            match &self.path {
                Path::Parabola { v0, g, .. } => v0[1] / g,
                Path::Numeric { .. } => crate::numerics::root::monotone_root(vy, 0.0, t_end, APEX_TIME_TOL_S),
            }
        };
        let s = self.sample_at(t_apex);
        (t_apex, s.position_m[0], s.position_m[1])
    }
    /// Air height (Sec. V): the largest vertical distance between the path and
    /// `surface` during the flight, m, and the x where it occurs.
    ///
    /// # Errors
    /// [`Error::NotANumberInside`] when the gap is not a number at a sampled
    /// time (the path over a part `surface` does not define).
    pub fn air_height_m(&self, surface: &impl Profile) -> Result<(f64, f64)> {
        let gap = |t: f64| {
            let p = self.sample_at(t).position_m;
            p[1] - surface.height_m(p[0])
        };
        let (t, g) =
            crate::numerics::root::maximize(gap, 0.0, self.landing.t_s, 200, "the air height", "s into the flight")?;
        Ok((g, self.sample_at(t).position_m[0]))
    }
}

/// The straight-line distance flown, m: from where the rider leaves the
/// snow, `takeoff_m` (x, y), to where they land on it, `landing_m` (the
/// foot point on the snow), in one frame. Not the jump distance: that is
/// the horizontal x_L of the paper (Eq. 17; `design`'s `jump_length_m`,
/// `inversion --jump-distance-m`), `landing_m.0 − takeoff_m.0`, from the
/// lip the landing x.
pub fn lip_to_landing_m(takeoff_m: (f64, f64), landing_m: (f64, f64)) -> f64 {
    (landing_m.0 - takeoff_m.0).hypot(landing_m.1 - takeoff_m.1)
}

/// Flies `launch` under `conditions` until it lands on `surface`. Uses the
/// closed-form parabola (Eqs. 10–11) when C_dA = 0 (then lift and wind have
/// no effect either), the numerical solution of Eq. 9 otherwise.
///
/// # Errors
/// Invalid conditions or launch; [`Error::StartsBelowSurface`];
/// [`Error::FlewPastEnd`] if the path leaves the surface's extent still in the
/// air; [`Error::NoLanding`] past `max_flight_time_s`.
pub fn fly(launch: &Launch, conditions: &Conditions, surface: &impl Profile, opts: &FlightOptions) -> Result<Flight> {
    if conditions.is_drag_free() {
        conditions.validate()?;
        fly_drag_free(launch, conditions.gravity_m_s2, surface, opts)
    } else {
        fly_numeric(launch, conditions, surface, opts)
    }
}

/// The launch point (`x_m`, `y_m`) is on or above `surface` (to
/// [`START_DEPTH_TOL_M`]).
fn check_start((x_m, y_m): (f64, f64), surface: &impl Profile) -> Result<()> {
    let depth = surface.height_m(x_m) - y_m;
    if depth > START_DEPTH_TOL_M {
        return Err(Error::StartsBelowSurface { x_m, depth_m: depth });
    }
    Ok(())
}

/// The strike of a path not yet seen above the snow since it left the lip of
/// `launch`, at (`x_m`, `y_m`): [`Error::StrikesRisingSurface`] when the
/// path is there more than [`STRIKE_TOL_M`] below `surface`, and the
/// surface more than that above the takeoff line (through the launch point
/// at the ramp's angle). `None` otherwise, and off the surface's extent.
///
/// Why the takeoff line: a rider who takes off on the snow and is at once
/// below it has gone into it. Where the snow there is below the line (it
/// falls away round the lip, or a slow rider pops down onto snow that
/// curves down) the rider rolls over it, which the model flies on under
/// the snow until the path comes out above it and lands as it comes down
/// (or is [`Error::NeverLeavesSnow`]). Where the snow rises above the line,
/// the path cannot come out above it but past the rise: the rider has
/// struck a wall, and a later "landing" behind it would be wrong.
fn strike(launch: &Launch, surface: &(impl Profile + ?Sized), x_m: f64, y_m: f64) -> Option<Error> {
    if !(x_m >= surface.x_start_m() && x_m <= surface.x_end_m()) {
        return None;
    }
    let h = surface.height_m(x_m);
    let depth_m = h - y_m;
    if depth_m.is_nan() || depth_m <= STRIKE_TOL_M {
        return None;
    }
    let above_takeoff_line_m = h - (launch.y_m + (x_m - launch.x_m) * launch.takeoff_angle_rad.tan());
    (above_takeoff_line_m > STRIKE_TOL_M).then_some(Error::StrikesRisingSurface {
        x_m,
        y_m,
        depth_m,
        above_takeoff_line_m,
    })
}

/// Width to which [`strike_onset`] finds where a drag-free path's strike
/// begins, m (far below any survey's precision).
const STRIKE_ONSET_TOL_M: f64 = 1e-9;

/// Where the strike `e` of a drag-free path (height `path_y_m(x)`) at `x1`
/// begins, found by bisection from `x0` (a look before it that found no
/// strike) to [`STRIKE_ONSET_TOL_M`]: the strike at the first x found.
fn strike_onset(
    launch: &Launch,
    surface: &(impl Profile + ?Sized),
    path_y_m: impl Fn(f64) -> f64,
    (x0, x1): (f64, f64),
    e: Error,
) -> Error {
    let (mut lo, mut hi, mut e) = (x0, x1, e);
    while hi - lo > STRIKE_ONSET_TOL_M {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        match strike(launch, surface, mid, path_y_m(mid)) {
            Some(at) => (hi, e) = (mid, at),
            None => lo = mid,
        }
    }
    e
}

/// A numeric flight's watch on the snow before the rider has been seen
/// above it: the landing (event 0) counts only after that, and a strike
/// ([`strike`]) on the way ends the flight.
struct Leaving<'a, P: ?Sized> {
    launch: &'a Launch,
    surface: &'a P,
    /// The earliest time the rider has been seen above the snow, s (infinite
    /// until then): the integrator's arming of the landing. The integrator
    /// looks at a step's end before the checks inside it, so this is a time,
    /// not a flag: a look before it is still before the rider left the snow.
    above_from_s: f64,
    /// The earliest strike found, and its time, s.
    strike: Option<(f64, Error)>,
}

impl<P: Profile + ?Sized> Leaving<'_, P> {
    /// The event functions (landing, end of the surface) at time `t` with
    /// the rider at `s`, whose clearance is `g`, before the rider has been
    /// seen above the snow. A rider who takes off on the snow (to rounding:
    /// `check_start`) is not yet above it: at takeoff the clearance counts as
    /// zero, so the landing is looked for only once the rider has been seen
    /// above the snow, whichever way the rounding of the launch point fell.
    /// Where the path strikes the snow ([`strike`]) the end of the surface
    /// reads −1, elsewhere the distance to it: the integrator stops at the
    /// first check that finds a strike, and its refinement of that crossing
    /// finds where the strike begins, to its event tolerance; the earliest
    /// strike seen is kept.
    #[inline(never)]
    fn events(&mut self, t: f64, s: &[f64; 6], g: f64, to_end_m: f64) -> [f64; 2] {
        if t == 0.0 && g <= START_DEPTH_TOL_M {
            return [g.min(0.0), to_end_m];
        }
        if g > 0.0 {
            self.above_from_s = self.above_from_s.min(t);
            return [g, to_end_m];
        }
        match strike(self.launch, self.surface, s[0], s[1]) {
            Some(e) => {
                if self.strike.as_ref().is_none_or(|(t0, _)| t < *t0) {
                    self.strike = Some((t, e));
                }
                [g, -1.0]
            }
            None => [g, to_end_m],
        }
    }
}

/// The in-air forces per unit mass of Eq. 9 for one rider and air: gravity,
/// drag −η|v−w|(v−w) and lift η|v−w| ρ_ld ẑ×(v−w) on the air-relative
/// velocity (conventions: lift rotated +90° from it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct AirForces {
    /// η = C_dA ρ / (2m), 1/m.
    eta_per_m: f64,
    /// g, m/s².
    gravity_m_s2: f64,
    /// ρ_ld.
    lift_drag_ratio: f64,
    /// Wind (w_x, w_y), m/s.
    wind_m_s: (f64, f64),
}

impl AirForces {
    /// The forces on the rider and air of `c`.
    pub(crate) fn of(c: &Conditions) -> Self {
        Self {
            eta_per_m: c.eta_per_m(),
            gravity_m_s2: c.gravity_m_s2,
            lift_drag_ratio: c.lift_drag_ratio,
            wind_m_s: (c.wind_x_m_s, c.wind_y_m_s),
        }
    }
    /// Eq. 9: the acceleration, m/s², at velocity `v_m_s` (x, y, z):
    /// −g ŷ − η|v−w|[(v−w) − ρ_ld ẑ×(v−w)], with ẑ×(a, b, ·) = (−b, a, 0).
    pub(crate) fn accel_m_s2(&self, v_m_s: [f64; 3]) -> [f64; 3] {
        let (rx, ry, rz) = (v_m_s[0] - self.wind_m_s.0, v_m_s[1] - self.wind_m_s.1, v_m_s[2]);
        let k = self.eta_per_m * (rx * rx + ry * ry + rz * rz).sqrt();
        let ld = self.lift_drag_ratio;
        [-k * (rx + ld * ry), -self.gravity_m_s2 - k * (ry - ld * rx), -k * rz]
    }
}

/// Numerical flight (Eq. 9) whatever the drag: with C_dA = 0 it reproduces the
/// parabola, which the tests use as a check of the integrator.
///
/// # Errors
/// As [`fly`].
pub fn fly_numeric(launch: &Launch, c: &Conditions, surface: &impl Profile, opts: &FlightOptions) -> Result<Flight> {
    c.validate()?;
    let mut steps = Vec::with_capacity(32);
    let landing = numeric_landing(launch, c, surface, opts, |st| steps.push(*st))?;
    // Drop steps past the landing so sampling never extrapolates.
    steps.retain(|s| s.t0 < landing.t_s);
    Ok(Flight { launch: *launch, landing, path: Path::Numeric { steps } })
}

/// The landing alone, as [`fly`] finds it, without keeping the path: what a
/// run of many flights asks (an envelope flies 10⁶ and reads only where and
/// how each lands).
///
/// # Errors
/// As [`fly`].
pub fn land(launch: &Launch, conditions: &Conditions, surface: &impl Profile, opts: &FlightOptions) -> Result<Landing> {
    if conditions.is_drag_free() {
        return fly(launch, conditions, surface, opts).map(|f| f.landing);
    }
    conditions.validate()?;
    numeric_landing(launch, conditions, surface, opts, |_| {})
}

/// Where every flight of a run leaves one lip over one surface: the launch
/// point, its start checked once against the surface (as [`fly`] checks
/// it), and the takeoff angle's sine and cosine. An envelope flies 10⁶
/// flights from a few such lips (one per rider height); checking the same
/// start and taking the same sine for each cost 4 % of a flight's
/// instructions.
#[derive(Debug, Clone)]
pub(crate) struct Lip {
    x_m: f64,
    y_m: f64,
    takeoff_angle_rad: f64,
    sin_cos: (f64, f64),
    /// Why a flight cannot start here (below the snow), if it cannot.
    start: Option<Error>,
}

impl Lip {
    /// The lip at (`x_m`, `y_m`) with the ramp at `takeoff_angle_rad`, over
    /// `surface`.
    pub(crate) fn new(x_m: f64, y_m: f64, takeoff_angle_rad: f64, surface: &impl Profile) -> Self {
        let start = check_start((x_m, y_m), surface).err();
        Self { x_m, y_m, takeoff_angle_rad, sin_cos: takeoff_angle_rad.sin_cos(), start }
    }
    /// The lip with its launch error (a launch below the snow), if it has
    /// one, told as `f` tells it.
    pub(crate) fn map_start_error(mut self, f: impl FnOnce(Error) -> Error) -> Self {
        self.start = self.start.map(f);
        self
    }
    /// Why a flight cannot start here, if it cannot.
    pub(crate) fn start_error(&self) -> Option<&Error> {
        self.start.as_ref()
    }
    /// The launch from this lip at `speed_m_s` with pop and sideways speed.
    pub(crate) fn launch(&self, speed_m_s: f64, pop_m_s: f64, lateral_m_s: f64) -> Launch {
        Launch {
            x_m: self.x_m,
            y_m: self.y_m,
            speed_m_s,
            takeoff_angle_rad: self.takeoff_angle_rad,
            pop_m_s,
            lateral_m_s,
        }
    }
}

/// [`land`] from `lip` (the launch `lip.launch(speed_m_s, pop_m_s,
/// lateral_m_s)`) over the surface `lip` was made for, under conditions the
/// caller has already validated ([`Conditions::validate`]): an envelope
/// validates each rider and air once for its thousands of flights, and
/// checks each lip's start once. The launch itself is still checked.
///
/// # Errors
/// As [`fly`], except for invalid conditions.
pub(crate) fn land_in_valid_conditions(
    lip: &Lip,
    (speed_m_s, pop_m_s, lateral_m_s): (f64, f64, f64),
    conditions: &Conditions,
    surface: &impl Profile,
    opts: &FlightOptions,
) -> Result<Landing> {
    let launch = lip.launch(speed_m_s, pop_m_s, lateral_m_s);
    if conditions.is_drag_free() {
        return land(&launch, conditions, surface, opts);
    }
    debug_assert!(conditions.validate().is_ok());
    launch.validate()?;
    if let Some(e) = &lip.start {
        return Err(e.clone());
    }
    let v = launch.velocity_from_sin_cos(lip.sin_cos);
    landing_from(&launch, v, conditions, surface, opts, |_| {})
}

/// Eq. 9 integrated from the launch to the first downward crossing of the
/// surface, every accepted step handed to `on_step`: the one numerical
/// flight of [`fly_numeric`], [`land`] and [`land_in_valid_conditions`], each
/// of which has checked the conditions (this checks the launch and its
/// start; [`landing_from`] integrates).
fn numeric_landing(
    launch: &Launch,
    c: &Conditions,
    surface: &impl Profile,
    opts: &FlightOptions,
    on_step: impl FnMut(&DenseStep<6>),
) -> Result<Landing> {
    launch.validate()?;
    check_start((launch.x_m, launch.y_m), surface)?;
    landing_from(launch, launch.velocity_m_s(), c, surface, opts, on_step)
}

/// [`numeric_landing`] of a checked launch whose velocity is `v` m/s.
fn landing_from(
    launch: &Launch,
    v: [f64; 3],
    c: &Conditions,
    surface: &impl Profile,
    opts: &FlightOptions,
    on_step: impl FnMut(&DenseStep<6>),
) -> Result<Landing> {
    let air = AirForces::of(c);
    let y0 = [launch.x_m, launch.y_m, 0.0, v[0], v[1], v[2]];
    let x_end = surface.x_end_m();
    let rhs = |_t: f64, s: &[f64; 6]| {
        let a = air.accel_m_s2([s[3], s[4], s[5]]);
        [s[3], s[4], s[5], a[0], a[1], a[2]]
    };
    // The clearance may be less than the height above the snow where the rider
    // is well above it (of the same sign, which is all the landing search reads
    // there); the crossing itself is refined on exact heights.
    // Before the rider has been seen above the snow, [`Leaving::events`];
    // after, one comparison more than the clearance.
    let mut leaving = Leaving { launch, surface, above_from_s: f64::INFINITY, strike: None };
    let events = |t: f64, s: &[f64; 6]| {
        let g = surface.clearance_m(s[0], s[1]);
        if t >= leaving.above_from_s {
            [g, x_end - s[0]]
        } else {
            leaving.events(t, s, g, x_end - s[0])
        }
    };
    let (corners, bends) = (surface.convex_corners(), surface.bends());
    let mut hooks = LandingHooks { surface, corners: &corners, bends: &bends, next_bend: 0, leave: opts.leave_checks };
    let stop = integrate_refined(rhs, 0.0, y0, opts.max_flight_time_s, &opts.ode, events, &mut hooks, on_step)?;
    // A strike counts before the rider has been above the snow (a landing
    // is found only after that, and ends the flight before a later strike).
    if let Some((_, e)) = leaving.strike.filter(|(t, _)| *t < leaving.above_from_s) {
        return Err(e);
    }
    match stop {
        Stop::Event { index: 0, t, y } => {
            let (p, foot_x_m) = surface.eval_with_foot(y[0]);
            Ok(Landing {
                t_s: t,
                x_m: y[0],
                y_m: y[1],
                z_m: y[2],
                velocity_m_s: [y[3], y[4], y[5]],
                surface_angle_rad: p.angle_rad(),
                foot_x_m,
                gravity_m_s2: c.gravity_m_s2,
            })
        }
        Stop::Event { y, .. } => {
            Err(Error::FlewPastEnd { end_x_m: x_end, height_above_m: y[1] - surface.height_m(x_end) })
        }
        Stop::End { y, .. } => Err(time_limit_error(surface, opts.max_flight_time_s, y[0], y[1])),
    }
}

/// A flight still going at the time limit `limit_s`, its mass centre at
/// (`x_m`, `y_m`): below `surface` there, it never left the snow
/// ([`Error::NeverLeavesSnow`]: a flight once above it lands as it comes
/// down); else it has not come down ([`Error::NoLanding`]).
fn time_limit_error(surface: &(impl Profile + ?Sized), limit_s: f64, x_m: f64, y_m: f64) -> Error {
    let depth_m = surface.height_m(x_m) - y_m;
    let over = x_m >= surface.x_start_m() && x_m <= surface.x_end_m();
    if over && depth_m > 0.0 {
        Error::NeverLeavesSnow { limit_s, x_m, y_m, depth_m }
    } else {
        Error::NoLanding { limit_s, x_m, y_m }
    }
}

/// The landing search's own knowledge of the snow: Newton's method for the
/// landing ([`refine_landing`]), a check at the path's closest approach to
/// each convex corner it passes near ([`closest_approach_s`]), and the
/// stretches of a step over snow that cannot bend down, where the height
/// above the snow is concave in time and the evenly spaced checks are not
/// needed ([`quiet_spans`]).
struct LandingHooks<'a, P: ?Sized> {
    surface: &'a P,
    corners: &'a [ConvexCorner],
    bends: &'a Bends,
    /// The first range of `bends.down` not wholly behind the path at the
    /// last ask: a flight moves forward, so it is found from there on.
    next_bend: usize,
    /// The checks before the rider is seen above the snow.
    leave: LeaveChecks,
}

impl<P: Profile + ?Sized> EventHooks<6> for LandingHooks<'_, P> {
    fn refine(&mut self, c: &Crossing<'_, 6>) -> Option<Result<f64>> {
        (c.index == 0).then(|| refine_landing(self.surface, c))
    }
    /// Only the landing (event 0) is looked for between the checks, and only
    /// once the rider has been seen above the snow; before, the even checks
    /// and the [`LeaveChecks`] (times from takeoff, which is t = 0) are what
    /// sees the rider leave it. (The hook is asked only while some event can
    /// cross: before the landing is armed that is event 1, the end of the
    /// surface, armed from takeoff.)
    #[inline]
    fn plan_checks(
        &mut self,
        step: &DenseStep<6>,
        open: &[bool],
        from: f64,
        (y0, y1): (&[f64; 6], &[f64; 6]),
        plan: &mut CheckPlan,
    ) {
        if !open[0] {
            let LeaveChecks { spacing_s, count } = self.leave;
            if count == 0 || spacing_s.is_nan() || spacing_s <= 0.0 {
                return;
            }
            // The checks after `from` and inside the step, at most as many as
            // the plan holds (the hook is asked again after the last, at it:
            // rounding may put `from / spacing` a hair under that check's j,
            // so the candidates start a check earlier and are filtered first).
            let first = (from / spacing_s).floor() as usize;
            for t in (first..=count)
                .map(|j| spacing_s * j as f64)
                .skip_while(|&t| t <= from)
                .take_while(|&t| t < step.t1())
                .take(MAX_EXTRA_CHECKS)
            {
                plan.add_check(t);
            }
            return;
        }
        let ya = if from == step.t0 { *y0 } else { step.eval(from) };
        let down = &self.bends.down;
        // Past the ranges behind x (ascending, disjoint: their ends ascend too).
        if self.next_bend > 0 && down[self.next_bend - 1].hi_m >= ya[0] {
            self.next_bend = down.partition_point(|r| r.hi_m < ya[0]);
        }
        while self.next_bend < down.len() && down[self.next_bend].hi_m < ya[0] {
            self.next_bend += 1;
        }
        if !quiet_spans(self.bends, self.next_bend, step, (from, &ya), y1, plan) {
            corner_checks(self.corners, step, (from, &ya), y1, plan);
        }
    }
}

/// The closest approaches ([`closest_approach_s`]) to the corners the rest
/// of `step` after `ta` (state `ya`; `y1` at its end) passes near, as extra
/// checks. Cheap where no corner lies within the step's x range widened by
/// its radius and by the most the path can bow from its chord over the step.
#[inline]
fn corner_checks(
    corners: &[ConvexCorner],
    step: &DenseStep<6>,
    (ta, ya): (f64, &[f64; 6]),
    y1: &[f64; 6],
    plan: &mut CheckPlan,
) {
    if corners.is_empty() {
        return;
    }
    let (bx, by) = (step.second_derivative_bound(0), step.second_derivative_bound(1));
    // The most the path strays from the chord over the step, m.
    let bow_m = (bx * bx + by * by).sqrt() * step.h * step.h / 8.0;
    let (lo, hi) = (ya[0].min(y1[0]) - bow_m, ya[0].max(y1[0]) + bow_m);
    let near = |c: &&ConvexCorner| c.x_m + c.radius_m >= lo && c.x_m - c.radius_m <= hi;
    let candidates = corners_near(corners, lo, hi).iter();
    for t in candidates.filter(near).filter_map(|c| closest_approach_s(c, step, (ta, ya), y1)) {
        plan.add_check(t);
    }
}

/// The stretches of the rest of `step` after `ta` (state `ya`; `y1` at its
/// end; the ranges of [`Bends::down`] from `first` on end after `ya`'s x)
/// over which the path's height above the snow is concave in time or the
/// path is clear of a corner's arc, as quiet spans; true when they leave no
/// corner of the snow to look at ([`corner_checks`]).
///
/// Why: the height is checked at evenly spaced times so that a path that
/// touches the snow between two checks is not missed; where the height is
/// concave that cannot happen (a concave function positive at two times is
/// positive between them), so a step over straight snow needs its ends
/// checked and nothing between. The bounds: the dense output's x′ lies in
/// [v_min, v_max] and its y″ and |x″| under their Bernstein bounds; the
/// snow's |H′| is at most [`Bends::max_abs_slope`] outside the ranges of
/// [`Bends::down`]. So where y″_max + |H′|_max |x″|_max ≤ 0 and v_min > 0 the
/// height is concave over every stretch the path spends outside the ranges
/// (see [`Bends`]); the time the path may spend inside one, [s_a, s_b], is
/// bounded from x′'s bounds and the two ends' x. Inside a range that is one
/// corner's arc, the path is above the snow if it stays above the corner's
/// centre and outside its circle ([`crate::surfaces::BendRange::arc`]): true if its chord
/// over that time does, by more than the most the path can bow from the
/// chord ([`clear_of_arc`]), and then the whole
/// time is quiet too: at the two moments the path crosses the arc's ends it
/// is above the snow, and concave on either side. Everything else (a path
/// that may slow to a stop, lift that bends it up, a range of unknown
/// shape, a path near a corner) keeps the even checks and the corners'
/// closest approaches.
#[inline]
fn quiet_spans(
    bends: &Bends,
    first: usize,
    step: &DenseStep<6>,
    (ta, ya): (f64, &[f64; 6]),
    y1: &[f64; 6],
    plan: &mut CheckPlan,
) -> bool {
    if !bends.max_abs_slope.is_finite() {
        return false;
    }
    // In θ = (t − t0)/h, the dense output's own variable (the bounds are
    // those in t times h or h², the same signs; no division).
    let (v_min, v_max) = step.rate_range(0);
    let (ay_min, ay_max) = step.second_rate_range(1);
    let (ax_min, ax_max) = step.second_rate_range(0);
    let concave = ay_max + bends.max_abs_slope * ax_min.abs().max(ax_max.abs()) <= 0.0;
    if !(v_min > 0.0 && concave) {
        return false;
    }
    let (xa, x1) = (ya[0], y1[0]);
    let tha = if ta == step.t0 { 0.0 } else { step.theta(ta) };
    let (slow, fast) = (1.0 / v_min, 1.0 / v_max);
    let bow = (ax_min.abs().max(ax_max.abs()) / 8.0, ay_min.abs().max(ay_max.abs()) / 8.0);
    let at = |th: f64| step.t0 + th * step.h;
    // The lowest the path can be for the rest of the step: its lower end less
    // the most it bows from its chord.
    let y_floor = ya[1].min(y1[1]) - bow.1 * (1.0 - tha) * (1.0 - tha);
    // Above the arc's whole circle for the rest of the step, or clear of it
    // while over it (between θ `enter` and `leave`).
    let above = |c: &ConvexCorner| y_floor > c.y_m + c.radius_m + ARC_CLEARANCE_M;
    let mut clear = true;
    let mut start = ta;
    for r in &bends.down[first..] {
        let (sa, sb) = (r.lo_m, r.hi_m);
        if sa > x1 {
            break;
        }
        // The earliest the path can reach sa and the latest it can leave sb.
        let enter = if sa <= xa { tha } else { (tha + (sa - xa) * fast).max(1.0 - (x1 - sa) * slow) }.max(tha);
        let leave = if sb >= x1 { 1.0 } else { (tha + (sb - xa) * slow).min(1.0 - (x1 - sb) * fast) }.min(1.0);
        if r.arc.is_some_and(|c| above(&c) || clear_of_arc(&c, step, (enter, leave), bow)) {
            continue;
        }
        // Any other stretch keeps the even checks, and the corners' closest
        // approaches (a range that is not an arc alone may hold a corner).
        clear = false;
        plan.add_quiet(start, at(enter));
        start = start.max(at(leave));
        if leave >= 1.0 {
            return clear;
        }
    }
    plan.add_quiet(start, step.t1());
    clear
}

/// True when the path of `step` between θ0 and θ1 provably stays above
/// corner `c`'s centre and farther than its radius + [`ARC_CLEARANCE_M`] from
/// it: its lowest y there (the lower end less the most it bows from its
/// chord, |d²y/dθ²|_max/8 × the θ span squared) is above the centre, and
/// the centre is farther from the chord than the radius, the clearance and
/// the most the path strays from the chord (the same bound on both
/// components). `bow` is (|d²x/dθ²|_max, |d²y/dθ²|_max) / 8.
fn clear_of_arc(c: &ConvexCorner, step: &DenseStep<6>, (th0, th1): (f64, f64), bow: (f64, f64)) -> bool {
    let (x0, x1) = (step.component_at(th0, 0), step.component_at(th1, 0));
    let (y0, y1) = (step.component_at(th0, 1), step.component_at(th1, 1));
    let span2 = (th1 - th0) * (th1 - th0);
    let (sx, sy) = (bow.0 * span2, bow.1 * span2);
    if y0.min(y1) - sy <= c.y_m {
        return false;
    }
    // The chord's nearest point to the centre.
    let (dx, dy) = (x1 - x0, y1 - y0);
    let (px, py) = (c.x_m - x0, c.y_m - y0);
    let len2 = dx * dx + dy * dy;
    let u = if len2 > 0.0 { ((px * dx + py * dy) / len2).clamp(0.0, 1.0) } else { 0.0 };
    let (ex, ey) = (px - u * dx, py - u * dy);
    let need = c.radius_m + ARC_CLEARANCE_M + (sx * sx + sy * sy).sqrt();
    ex * ex + ey * ey > need * need
}

/// Width to which [`closest_approach_s`] finds the time of the closest
/// approach, s: a path that clips a corner of radius r by d stays inside it
/// for about 2√(2 r d)/v, which is over 2e-5 s for d ≥ 1e-7 m (r 0.9 m,
/// v 30 m/s), so a check within 1e-5 s of the closest approach sees any
/// clip deeper than that.
const CLOSEST_APPROACH_TOL_S: f64 = 1e-5;

/// Nearer than this beyond a corner's radius, m, the closest approach is
/// checked: rounding's worth over the radius (the path cannot be inside
/// the corner farther out).
const CORNER_NEAR_M: f64 = 1e-9;

/// When, within accepted `step` (from `y0` to `y1`), the landing search
/// must also look at the height above the snow for convex corner `c`, s:
/// at the path's closest approach to the corner's centre, when it is
/// inside the step and the path is there within the corner's radius or
/// below its centre.
///
/// Why: the height above the snow is checked at evenly spaced points; on a
/// straight piece of snow a descending path's height above it is concave in
/// time (gravity bends the path down, the line does not bend), so two
/// checks above the snow prove the path above it between them. Round a
/// convex corner the snow falls away faster than the path (a 0.9 m arc
/// round a knuckle, or a kink), and a path can dip into the corner and out
/// again between two checks: it clips the knuckle, and a landing found
/// further down would be wrong (the checks 0.125 s apart missed clips up
/// to 2.7 cm deep in 0.05 % of the flights of a scan over a tabletop). The
/// path is inside the corner at its closest approach if it is anywhere,
/// and under the snow there if it passes beneath the corner.
fn closest_approach_s(c: &ConvexCorner, step: &DenseStep<6>, (ta, ya): (f64, &[f64; 6]), yb: &[f64; 6]) -> Option<f64> {
    // d/dt ½|p − c|² = (p − c)·v: negative while approaching.
    let rate = |y: &[f64; 6]| (y[0] - c.x_m) * y[3] + (y[1] - c.y_m) * y[4];
    let (fa, fb) = (rate(ya), rate(yb));
    if !(fa < 0.0 && fb > 0.0) {
        return None;
    }
    let t = approach_time_s(c, step, (ta, fa), (step.t1(), fb))?;
    let (dx, dy) = (step.eval_component(t, 0) - c.x_m, step.eval_component(t, 1) - c.y_m);
    let near = c.radius_m + CORNER_NEAR_M;
    (dy < 0.0 || dx * dx + dy * dy <= near * near).then_some(t)
}

/// Most iterations of [`approach_time_s`] (Newton from the secant point
/// takes 2–4; bisection alone would halve a 1 s step to 1e-5 s in 17).
const MAX_APPROACH_ITERATIONS: usize = 60;

/// The time in (`lo`, `hi`) at which the rate (p − c)·v of the path's
/// distance to corner `c` (`fa` < 0 < `fb` at the ends) is zero, to
/// [`CLOSEST_APPROACH_TOL_S`]: [`bracketed_newton`] with the rate's own
/// derivative |v|² + (p − c)·a from the dense output (positive near a
/// closest approach), like [`refine_landing`]; Brent's method, on values
/// alone, cost twice the instructions here. `None` only where the dense
/// output is not a number.
fn approach_time_s(c: &ConvexCorner, step: &DenseStep<6>, (lo, fa): (f64, f64), (hi, fb): (f64, f64)) -> Option<f64> {
    // Newton on −rate (positive at `lo`, falling through zero).
    let minus_rate = |t: f64| {
        let th = step.theta(t);
        let (dx, dy) = (step.component_at(th, 0) - c.x_m, step.component_at(th, 1) - c.y_m);
        let (vx, vy) = (step.component_at(th, 3), step.component_at(th, 4));
        let (ax, ay) = (step.rate_at(th, 3) / step.h, step.rate_at(th, 4) / step.h);
        (-(dx * vx + dy * vy), -(vx * vx + vy * vy + dx * ax + dy * ay))
    };
    let start = lo + (hi - lo) * fa / (fa - fb);
    match bracketed_newton(minus_rate, (lo, hi), start, CLOSEST_APPROACH_TOL_S, MAX_APPROACH_ITERATIONS) {
        Ok(t) => Some(t),
        Err(NewtonFailure::NotANumber(_)) => None,
        Err(NewtonFailure::NoConvergence(lo, hi)) => Some(0.5 * (lo + hi)),
    }
}

/// Most iterations of [`refine_landing`]: bisection alone halves a 0.125 s
/// bracket to 1e-12 s in 37; Newton takes 2–4.
const MAX_REFINE_ITERATIONS: usize = 100;

/// The landing time inside `c`'s bracket (the rider above the snow at its
/// start, at or below it at its end) to `c.tol`: Newton's method on the
/// exact height above the snow g = y − H(x), whose rate is
/// g′ = v_y − H′(x) v_x (the surface's slope and the dense output's velocity:
/// no extra evaluation), kept inside the bracket (a bisection wherever a
/// step would leave it or the path is not descending onto the snow).
///
/// Why by hand, not Brent's method (which [`crate::numerics::ode`] uses for
/// other events): Brent knows only values, and the value at the bracket's
/// start is often the cheap lower bound of [`Profile::clearance_m`]. Over the
/// envelope benchmark's 10⁵ flights Brent took 4.7 evaluations per landing
/// (1.8 k instructions), Newton from the secant point takes 2.9 (0.8 k).
fn refine_landing<P: Profile + ?Sized>(surface: &P, c: &Crossing<'_, 6>) -> Result<f64> {
    let ((lo, hi), (ga, gb)) = (c.times, c.values);
    // ga > 0 ≥ gb: the secant point lies inside the bracket.
    let start = (lo + (hi - lo) * ga / (ga - gb)).clamp(lo, hi);
    let height = |t: f64| {
        let s = c.step.eval(t);
        let p = surface.eval(s[0]);
        (s[1] - p.y_m, s[4] - p.slope * s[3])
    };
    bracketed_newton(height, (lo, hi), start, c.tol, MAX_REFINE_ITERATIONS).map_err(|e| Error::NoSolution {
        what: "landing time",
        reason: match e {
            NewtonFailure::NotANumber(t) => {
                format!("the height above the snow is not a number {} s into the flight", readable(t))
            }
            NewtonFailure::NoConvergence(lo, hi) => format!(
                "no convergence in {MAX_REFINE_ITERATIONS} iterations between {} s and {} s",
                readable(lo),
                readable(hi)
            ),
        },
    })
}

/// The drag-free scan's extra samples round the surface's convex corners.
///
/// Why: between two samples over straight snow the path's height above it
/// is concave in x, so two samples above prove the path above between them.
/// Round a convex corner the snow falls away faster than the path, which
/// can dip into the corner and out again between samples (clip a knuckle or
/// a gap's edge): the corner's kink, and the path's closest approach to an
/// arc's centre, are sampled too (the path is inside the arc there if
/// anywhere, as [`closest_approach_s`] says of a drag flight).
struct CornerSamples<'c> {
    /// In x order.
    corners: &'c [ConvexCorner],
    /// How far from its centre x a corner can matter, m (the largest radius,
    /// with a margin).
    reach_m: f64,
    /// The first corner not yet wholly behind the scan.
    next: usize,
    /// The samples: x, m, and at a kink the snow's height there, m.
    xs: Vec<(f64, Option<f64>)>,
}

impl<'c> CornerSamples<'c> {
    /// For a scan from `x0_m` on (the corners behind it found by bisection).
    /// The reach is the largest radius there is, not the largest there may
    /// be: a survey's polyline has a kink every few millimetres, and each
    /// stretch of the scan then looks at the kinks inside it alone.
    fn new(corners: &'c [ConvexCorner], x0_m: f64) -> Self {
        let next = corners.len() - corners_near(corners, x0_m, f64::INFINITY).len();
        let reach_m = corners.iter().map(|c| c.radius_m).fold(0.0, f64::max) + CORNER_NEAR_M;
        Self { corners, reach_m, next, xs: Vec::new() }
    }

    /// Whether a corner may matter between `xa` and `xb` (the corners
    /// wholly behind `xa` are passed for good).
    fn may_meet(&mut self, xa: f64, xb: f64) -> bool {
        while self.corners.get(self.next).is_some_and(|c| c.x_m + self.reach_m < xa) {
            self.next += 1;
        }
        self.corners.get(self.next).is_some_and(|c| c.x_m - self.reach_m <= xb)
    }

    /// The samples inside (`xa`, `xb`), ascending, after [`Self::may_meet`]
    /// for the same stretch; `nearing(c, x)` is d/dx ½|p(x) − c|² along the
    /// path (negative while it nears corner c).
    fn between(
        &mut self,
        xa: f64,
        xb: f64,
        nearing: impl Fn(&ConvexCorner, f64) -> f64,
    ) -> Result<&[(f64, Option<f64>)]> {
        self.xs.clear();
        for c in self.corners[self.next..].iter().take_while(|c| c.x_m - self.reach_m <= xb) {
            if c.radius_m == 0.0 {
                if c.x_m > xa && c.x_m < xb {
                    self.xs.push((c.x_m, Some(c.y_m)));
                }
            } else {
                let (fa, fb) = (nearing(c, xa), nearing(c, xb));
                if fa < 0.0 && fb > 0.0 {
                    self.xs.push((brent(|x| nearing(c, x), xa, xb, fa, fb, CLOSEST_APPROACH_TOL_M)?, None));
                }
            }
        }
        self.xs.sort_by(|a, b| a.0.total_cmp(&b.0));
        Ok(&self.xs)
    }
}

/// Closed-form drag-free flight (Eqs. 10–11, with pop by Eq. 12) and its
/// landing: the first downward crossing of the surface, found by scanning x
/// every [`DRAG_FREE_SCAN_STEP_M`] and at the surface's convex corners, and
/// refining with Brent's method.
///
/// # Errors
/// As [`fly`]; also a launch that does not move downhill (vx ≤ 0).
pub fn fly_drag_free(launch: &Launch, g: f64, surface: &impl Profile, opts: &FlightOptions) -> Result<Flight> {
    launch.validate()?;
    check_start((launch.x_m, launch.y_m), surface)?;
    let v = launch.velocity_m_s();
    if v[0] <= 0.0 {
        return Err(Error::NoSolution {
            what: "drag-free flight",
            reason: format!("horizontal takeoff velocity {:.3} m/s does not carry the rider downhill", v[0]),
        });
    }
    let (x0, y0) = (launch.x_m, launch.y_m);
    let height = |x: f64| {
        let t = (x - x0) / v[0];
        y0 + v[1] * t - 0.5 * g * t * t
    };
    let gap = |x: f64| height(x) - surface.height_m(x);
    // d/dx ½|p(x) − c|² along the path: negative while it nears corner c.
    let nearing = |c: &ConvexCorner, x: f64| {
        let t = (x - x0) / v[0];
        (x - c.x_m) + (height(x) - c.y_m) * (v[1] - g * t) / v[0]
    };
    // Before the rider is seen above the snow, a look below it may be a strike.
    let not_struck = |armed: bool, (xa, x): (f64, f64), gap_m: f64| {
        if armed || gap_m >= -STRIKE_TOL_M {
            return Ok(());
        }
        strike(launch, surface, x, height(x)).map_or(Ok(()), |e| Err(strike_onset(launch, surface, height, (xa, x), e)))
    };
    let corners = surface.convex_corners();
    let mut samples = CornerSamples::new(&corners, x0);
    let x_end = surface.x_end_m();
    let x_limit = x0 + v[0] * opts.max_flight_time_s;
    let mut xa = x0;
    let mut ga = gap(x0);
    let mut armed = ga > 0.0;
    let mut x_land = None;
    // Until the rider is seen above the snow, also where the leave checks'
    // times put the path (as a numeric flight looks then).
    let (leave, mut next_leave) = (opts.leave_checks, 1);
    let leave_x = |k: usize| (k <= leave.count).then(|| x0 + v[0] * leave.spacing_s * k as f64);
    'scan: while xa < x_end.min(x_limit) {
        let mut xb = (xa + DRAG_FREE_SCAN_STEP_M).min(x_end).min(x_limit);
        if let Some(x) = leave_x(next_leave).filter(|&x| !armed && x < xb) {
            (xb, next_leave) = (x, next_leave + 1);
        }
        let gb = gap(xb);
        // Most stretches are far from every corner: one comparison.
        if samples.may_meet(xa, xb) {
            for &(xs, kink_y) in samples.between(xa, xb, nearing)? {
                // At a kink the snow's height is the corner's own.
                let gs = kink_y.map_or_else(|| gap(xs), |y| height(xs) - y);
                // A path through the corner itself, to rounding (a station
                // aimed at a knuckle), is left to the even samples' bracket,
                // as before the corners were sampled: which side of a kink it
                // lands on is then the same as it was. A path above a kink,
                // once seen above the snow, needs no sample there: the snow
                // is straight between kinks, and the path above at both ends
                // of a straight stretch is above it all along (the bracket
                // of a later crossing then holds that crossing alone). A
                // survey's polyline has a kink every few millimetres.
                if gs.abs() < CORNER_NEAR_M || (kink_y.is_some() && armed && ga > 0.0 && gs > 0.0) {
                    continue;
                }
                if armed && ga > 0.0 && gs <= 0.0 {
                    x_land = Some(brent(gap, xa, xs, ga, gs, LANDING_X_TOL_M)?);
                    break 'scan;
                }
                not_struck(armed, (xa, xs), gs)?;
                armed |= gs > 0.0;
                xa = xs;
                ga = gs;
            }
        }
        if armed && ga > 0.0 && gb <= 0.0 {
            x_land = Some(brent(gap, xa, xb, ga, gb, LANDING_X_TOL_M)?);
            break;
        }
        not_struck(armed, (xa, xb), gb)?;
        armed |= gb > 0.0;
        xa = xb;
        ga = gb;
    }
    let Some(x) = x_land else {
        return if x_limit < x_end {
            Err(time_limit_error(surface, opts.max_flight_time_s, x_limit, height(x_limit)))
        } else {
            Err(Error::FlewPastEnd { end_x_m: x_end, height_above_m: gap(x_end) })
        };
    };
    Ok(parabola_landing(launch, v, g, surface, (x, height(x))))
}

/// The drag-free flight of `launch` (velocity `v` m/s, gravity `g` m/s²)
/// landing on `surface` at (`x`, `y`) m, a point of its parabola.
fn parabola_landing(launch: &Launch, v: [f64; 3], g: f64, surface: &impl Profile, (x, y): (f64, f64)) -> Flight {
    let (x0, y0) = (launch.x_m, launch.y_m);
    let t = (x - x0) / v[0];
    let (p, foot_x_m) = surface.eval_with_foot(x);
    let landing = Landing {
        t_s: t,
        x_m: x,
        y_m: y,
        z_m: v[2] * t,
        velocity_m_s: [v[0], v[1] - g * t, v[2]],
        surface_angle_rad: p.angle_rad(),
        foot_x_m,
        gravity_m_s2: g,
    };
    Flight { launch: *launch, landing, path: Path::Parabola { p0: [x0, y0, 0.0], v0: v, g } }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surfaces::{PiecewiseBuilder, Tabletop};

    fn tabletop() -> crate::surfaces::Piecewise {
        Tabletop { lip_height_m: 1.5, deck_m: 9.1, landing_pitch_rad: 30f64.to_radians(), landing_length_x_m: 80.0 }
            .profile()
            .unwrap()
    }

    #[test]
    fn numeric_drag_free_matches_closed_form_to_a_micrometre() {
        let s = tabletop();
        let c = Conditions::drag_free();
        let opts = FlightOptions::default();
        for v0 in [6.0, 10.0, 14.0, 18.0] {
            let l = Launch::from_lip(v0, 20f64.to_radians()).with_pop(0.7);
            let a = fly_drag_free(&l, c.gravity_m_s2, &s, &opts).unwrap();
            let b = fly_numeric(&l, &c, &s, &opts).unwrap();
            assert!((a.landing.x_m - b.landing.x_m).abs() < 1e-6, "v0 {v0}");
            assert!((a.landing.y_m - b.landing.y_m).abs() < 1e-6);
            assert!((a.landing.efh_m() - b.landing.efh_m()).abs() < 1e-6);
            // The landing point lies on the snow.
            assert!((b.landing.y_m - s.height_m(b.landing.x_m)).abs() < 1e-9);
            // Eq. 7 three ways: the reported EFH, v_J² sin²(θ_J − θ_L)/2g from the
            // reported landing angle, and the reported normal speed.
            let l = b.landing;
            let by_angle = (l.in_plane_speed_m_s() * l.landing_angle_rad().sin()).powi(2) / (2.0 * 9.81);
            assert!((l.efh_m() - by_angle).abs() < 1e-12);
            assert!((l.efh_m() - l.normal_speed_m_s().powi(2) / (2.0 * 9.81)).abs() < 1e-12);
            assert!(l.normal_speed_m_s() > 0.0 && l.landing_angle_rad() > 0.0, "moving into the snow");
            // Mid-flight positions agree too (dense output).
            let t = 0.5 * a.flight_time_s();
            let (pa, pb) = (a.sample_at(t).position_m, b.sample_at(t).position_m);
            assert!((pa[0] - pb[0]).abs() < 1e-6 && (pa[1] - pb[1]).abs() < 1e-6);
        }
    }

    #[test]
    fn drag_free_numeric_landing_time_is_the_closed_form_to_1e_10_s() {
        // Without drag the path is a parabola, which Dormand–Prince and its dense
        // output reproduce to rounding: the landing time is then the refinement's
        // alone, and must be the closed form's to far below the integrator's
        // tolerance, on the deck, at the knuckle and on the landing alike.
        let s = tabletop();
        let (c, opts) = (Conditions::drag_free(), FlightOptions::default());
        let mut at_knuckle = 0;
        for k in 0..=80 {
            let l = Launch::from_lip(6.0 + 0.1 * k as f64, 20f64.to_radians()).with_pop(0.3);
            let (a, b) = (fly_drag_free(&l, 9.81, &s, &opts).unwrap(), fly_numeric(&l, &c, &s, &opts).unwrap());
            assert!(
                (a.landing.t_s - b.landing.t_s).abs() < 1e-10,
                "v0 {}: {} vs {}",
                l.speed_m_s,
                a.landing.t_s,
                b.landing.t_s
            );
            at_knuckle += usize::from((a.landing.x_m - 9.1).abs() < 1.0);
        }
        assert!(at_knuckle >= 3, "the scan lands near the knuckle {at_knuckle} times");
    }

    #[test]
    fn newton_landing_time_is_brents_to_1e_11_s() {
        // The landing refined by Newton on the exact height above the snow (the
        // flight's own refinement) against Brent's method on the same flight
        // (the integrator's default), with drag, lift and wind, across the deck,
        // the knuckle (where the height's slope jumps) and the landing.
        use crate::numerics::ode::integrate;
        let s = tabletop();
        let opts = FlightOptions::default();
        for c in [Conditions::default(), Conditions { lift_drag_ratio: 0.1, wind_x_m_s: -4.0, ..Default::default() }] {
            let air = AirForces::of(&c);
            for k in 0..=60 {
                let l = Launch::from_lip(6.0 + 0.2 * k as f64, 20f64.to_radians()).with_pop(-0.5);
                let v = l.velocity_m_s();
                let rhs = |_t: f64, y: &[f64; 6]| {
                    let a = air.accel_m_s2([y[3], y[4], y[5]]);
                    [y[3], y[4], y[5], a[0], a[1], a[2]]
                };
                let events = |_t: f64, y: &[f64; 6]| [y[1] - s.height_m(y[0])];
                let stop = integrate(rhs, 0.0, [0.0, 0.0, 0.0, v[0], v[1], v[2]], 30.0, &opts.ode, events, |_| {});
                let Ok(Stop::Event { t, .. }) = stop else { panic!("{stop:?}") };
                let newton = land(&l, &c, &s, &opts).unwrap();
                assert!((newton.t_s - t).abs() < 1e-11, "v0 {}: Newton {} vs Brent {t}", l.speed_m_s, newton.t_s);
                assert!((newton.y_m - s.height_m(newton.x_m)).abs() < 1e-9, "on the snow");
            }
        }
    }

    #[test]
    fn land_is_the_landing_of_fly_to_the_bit() {
        // `land` keeps no path; the landing must be the one `fly` reports, with
        // drag (numeric) and without (closed form), and the same errors.
        let s = tabletop();
        let opts = FlightOptions::default();
        for c in [Conditions::default(), Conditions::drag_free()] {
            for v0 in [6.0, 12.0, 18.0] {
                let l = Launch::from_lip(v0, 20f64.to_radians()).with_pop(0.7);
                assert_eq!(land(&l, &c, &s, &opts).unwrap(), fly(&l, &c, &s, &opts).unwrap().landing, "v0 {v0}");
            }
            let too_fast = Launch::from_lip(99.0, 20f64.to_radians());
            let (a, b) = (land(&too_fast, &c, &s, &opts).unwrap_err(), fly(&too_fast, &c, &s, &opts).unwrap_err());
            assert_eq!(a.to_string(), b.to_string());
        }
    }

    #[test]
    fn landing_in_valid_conditions_is_land_to_the_bit() {
        // The envelope's path (conditions checked once, not per flight) finds the
        // same landings as `land`, with drag and without.
        let s = tabletop();
        let opts = FlightOptions::default();
        for c in [
            Conditions::default(),
            Conditions { lift_drag_ratio: 0.1, wind_x_m_s: -3.0, ..Default::default() },
            Conditions::drag_free(),
        ] {
            let lip = Lip::new(0.0, 0.0, 20f64.to_radians(), &s);
            for (v0, pop, side) in [(6.0, 0.0, 0.0), (12.0, -1.5, 0.7), (18.0, 1.2, -2.0)] {
                let l = Launch { lateral_m_s: side, ..Launch::from_lip(v0, 20f64.to_radians()).with_pop(pop) };
                let from_lip = land_in_valid_conditions(&lip, (v0, pop, side), &c, &s, &opts).unwrap();
                assert_eq!(from_lip, land(&l, &c, &s, &opts).unwrap());
            }
        }
    }

    #[test]
    fn a_lip_gives_the_errors_of_land_in_the_same_order() {
        // A lip 0.5 m under the deck, and one at the lip: every flight from the
        // first fails as `land` does (below the snow), a launch out of range
        // fails on its own limit first from either, as `land` checks it first.
        let s = tabletop();
        let (c, opts, th) = (Conditions::default(), FlightOptions::default(), 20f64.to_radians());
        let (under, on) = (Lip::new(2.0, -2.0, th, &s), Lip::new(0.0, 0.0, th, &s));
        for (lip, (x, y)) in [(&under, (2.0, -2.0)), (&on, (0.0, 0.0))] {
            for (v0, pop) in [(12.0, 0.0), (12.0, 25.0), (150.0, 0.0), (f64::NAN, 0.0)] {
                let l = Launch { x_m: x, y_m: y, ..Launch::from_lip(v0, th).with_pop(pop) };
                let expected = land(&l, &c, &s, &opts).map_err(|e| e.to_string());
                let from_lip = land_in_valid_conditions(lip, (v0, pop, 0.0), &c, &s, &opts).map_err(|e| e.to_string());
                assert_eq!(from_lip, expected, "lip ({x}, {y}), {v0} m/s, pop {pop}");
            }
        }
        let e = land_in_valid_conditions(&under, (12.0, 0.0, 0.0), &c, &s, &opts).unwrap_err();
        assert!(matches!(e, Error::StartsBelowSurface { depth_m, .. } if (depth_m - 0.5).abs() < 1e-12), "{e}");
    }

    #[test]
    fn a_landing_on_the_mass_centre_surface_reads_its_foot_point() {
        // The landing's foot is the offset surface's foot under the landing
        // point, to the bit, and its angle that surface's there; on the snow
        // itself the foot is the landing x. (8 m/s lands on the deck, the
        // others on the landing.)
        let th = 20f64.to_radians();
        let snow = tabletop();
        let surface = crate::surfaces::OffsetProfile::behind_lip(&snow, 0.9, th).unwrap();
        let (x0, y0) = crate::surfaces::mass_centre_at_lip_m(0.9, th);
        let o = crate::envelope::EnvelopeOptions::default().flight;
        let mut on_slope = 0;
        for (v0, c) in [(8.0, Conditions::default()), (14.0, Conditions::drag_free()), (18.0, Conditions::default())] {
            let l = land(&Launch { x_m: x0, y_m: y0, ..Launch::from_lip(v0, th) }, &c, &surface, &o).unwrap();
            assert_eq!(l.foot_x_m, surface.foot_x_m(l.x_m), "{v0} m/s");
            assert_eq!(l.surface_angle_rad, surface.angle_rad(l.x_m), "{v0} m/s");
            // On the 30° landing the feet are h sin 30° = 0.45 m behind the mass centre.
            if l.surface_angle_rad < -0.1 {
                assert!((l.x_m - l.foot_x_m - 0.45).abs() < 1e-9, "{v0} m/s: {l:?}");
                on_slope += 1;
            }
            let bare = land(&Launch::from_lip(v0, th), &c, &snow, &o).unwrap();
            assert_eq!(bare.foot_x_m, bare.x_m);
        }
        assert_eq!(on_slope, 2);
    }

    /// `surface` seen through a wrapper: its heights always; its cheap
    /// clearance and its corners only with `aids`; its bends never (every
    /// step is checked at the even spacing): the landing search without the
    /// shortcuts a test compares against.
    #[derive(Debug)]
    struct Plain<'a> {
        surface: &'a dyn Profile,
        aids: bool,
    }

    impl Profile for Plain<'_> {
        fn x_start_m(&self) -> f64 {
            self.surface.x_start_m()
        }
        fn x_end_m(&self) -> f64 {
            self.surface.x_end_m()
        }
        fn eval(&self, x_m: f64) -> crate::surfaces::SurfacePoint {
            self.surface.eval(x_m)
        }
        fn eval_with_foot(&self, x_m: f64) -> (crate::surfaces::SurfacePoint, f64) {
            self.surface.eval_with_foot(x_m)
        }
        fn height_m(&self, x_m: f64) -> f64 {
            self.surface.height_m(x_m)
        }
        fn clearance_m(&self, x_m: f64, y_m: f64) -> f64 {
            if self.aids {
                self.surface.clearance_m(x_m, y_m)
            } else {
                y_m - self.surface.height_m(x_m)
            }
        }
        fn convex_corners(&self) -> std::borrow::Cow<'_, [ConvexCorner]> {
            if self.aids {
                self.surface.convex_corners()
            } else {
                std::borrow::Cow::Owned(Vec::new())
            }
        }
    }

    /// The landing of `l` over `surface`, checked: the one found with the even
    /// checks everywhere (through [`Plain`], which hides the surface's bends)
    /// to the event tolerance, with the same EFH to 1e-4 m, and no sample of
    /// the path before it inside the surface ([`missed_contact`]); `None`
    /// when both fly past the surface's end.
    fn first_contact(l: &Launch, c: &Conditions, surface: &impl Profile, opts: &FlightOptions) -> Option<Landing> {
        let (a, b) = match (fly(l, c, surface, opts), fly(l, c, &Plain { surface, aids: true }, opts)) {
            (Ok(a), Ok(b)) => (a, b),
            (Err(Error::FlewPastEnd { .. }), Err(Error::FlewPastEnd { .. })) => return None,
            other => panic!("{l:?}: {other:?}"),
        };
        let tol = 2.0 * opts.ode.event_tol;
        assert!((a.landing.t_s - b.landing.t_s).abs() <= tol, "{l:?}: {:?} vs {:?}", a.landing, b.landing);
        assert!((a.landing.efh_m() - b.landing.efh_m()).abs() < 1e-4, "{l:?}");
        let miss = missed_contact(&a, surface, 1e-7);
        assert!(miss.is_none(), "{l:?}: contact at {miss:?}, landing at x {:.3}", a.landing.x_m);
        Some(a.landing)
    }

    /// The first time after the rider has been above `surface` that the
    /// flight's own path is more than `depth_m` below it, sampled every 0.1 ms
    /// up to the reported landing: a contact the landing search missed.
    fn missed_contact(f: &Flight, surface: &impl Profile, depth_m: f64) -> Option<(f64, f64)> {
        let mut above = false;
        let n = (f.flight_time_s() / 1e-4) as usize;
        (1..n).map(|i| i as f64 * 1e-4).find_map(|t| {
            let p = f.sample_at(t).position_m;
            let g = p[1] - surface.height_m(p[0]);
            above |= g > depth_m;
            (above && g < -depth_m).then_some((t, p[0]))
        })
    }

    #[test]
    fn a_path_that_clips_the_knuckle_lands_there() {
        // Launches that graze a tabletop's knuckle: the path dips into the arc
        // the mass centre follows round it (rider 0.9 m tall) or under the kink
        // itself (no rider height) and out again above the landing, between two
        // of the landing checks. Each landing must be the first contact: no
        // sample of the flight's own path before it lies inside the snow. The
        // checks alone missed clips up to 2.7 cm deep here, and reported a
        // landing 1–3 m further down.
        let table = tabletop();
        let theta = 20f64.to_radians();
        let envelope = crate::envelope::EnvelopeOptions::default().flight;
        let mut at_knuckle = 0;
        for h in [0.9, 0.0] {
            let surface = crate::surfaces::OffsetProfile::behind_lip(table.clone(), h, theta).unwrap();
            let (x0, y0) = crate::surfaces::mass_centre_at_lip_m(h, theta);
            for opts in [FlightOptions::default(), envelope] {
                for k in 0..24 {
                    let v = 11.4 + 0.05 * k as f64;
                    let pop = -1.5 - 1.1 * (k as f64 / 23.0);
                    let l = Launch { x_m: x0, y_m: y0, ..Launch::from_lip(v, theta).with_pop(pop) };
                    let f = fly(&l, &Conditions::default(), &surface, &opts).unwrap();
                    let miss = missed_contact(&f, &surface, 1e-7);
                    assert!(
                        miss.is_none(),
                        "h {h} v {v:.2} pop {pop:.3}: contact at {miss:?}, landing at x {:.3}",
                        f.landing.x_m
                    );
                    at_knuckle += usize::from((f.landing.x_m - 9.1).abs() < 0.6);
                }
            }
        }
        assert!(at_knuckle >= 8, "{at_knuckle} landings at the knuckle");
        // One clip by name: 12.09 m/s with a 2.125 m/s drop clips the arc at
        // x ≈ 9.3 m, 0.81 s in (found by sampling), not 11 m at 0.95 s.
        let surface = crate::surfaces::OffsetProfile::behind_lip(table, 0.9, theta).unwrap();
        let (x0, y0) = crate::surfaces::mass_centre_at_lip_m(0.9, theta);
        let l = Launch { x_m: x0, y_m: y0, ..Launch::from_lip(12.09, theta).with_pop(-2.125) };
        let f = fly(&l, &Conditions::default(), &surface, &envelope).unwrap();
        assert!((f.landing.x_m - 9.3).abs() < 0.1 && (f.landing.t_s - 0.808).abs() < 0.005, "{:?}", f.landing);
        // On the arc the rider touches the corner: the mass centre is h from it,
        // and the EFH (Eq. 7) is that of the velocity along the contact normal,
        // from the corner (9.1, −1.5) to the mass centre.
        let (nx, ny) = (f.landing.x_m - 9.1, f.landing.y_m + 1.5);
        let d = nx.hypot(ny);
        assert!((d - 0.9).abs() < 1e-6, "{d}");
        let v_n = -(f.landing.velocity_m_s[0] * nx + f.landing.velocity_m_s[1] * ny) / d;
        assert!(
            (f.landing.efh_m() - v_n * v_n / (2.0 * 9.81)).abs() < 1e-6,
            "{} vs {}",
            f.landing.efh_m(),
            v_n * v_n / 19.62
        );
    }

    #[test]
    fn a_drag_free_path_that_clips_a_corner_lands_there() {
        // Drag-free parabolas (closed form) built to pass δ = 0.5–3 mm inside a
        // corner, tangent there to the circle of radius r − δ round it at an
        // angle φ from the vertical where the corner is snow (or δ under a
        // kink, descending at φ): a tabletop's knuckle, a gap's edge, a
        // step-up's edge (φ chosen so that the pop is under 3 m/s); riders
        // 0.9 m tall (arcs) and points (kinks). Through P with slope −tan φ
        // from the lip point L: t² = 2(Δy + Δx tan φ)/g, vx = Δx/t,
        // vy = −vx tan φ + g t. Each landing is the first contact (no sample of
        // the path before it inside the surface), at the clip. The scan alone,
        // every 0.25 m in x without the corners' samples (corners hidden),
        // misses many of these clips, as it did before.
        let (theta, g) = (20f64.to_radians(), 9.81);
        let o = FlightOptions { max_flight_time_s: 30.0, ..FlightOptions::default() };
        let cases = [
            (tabletop(), (9.1, -1.5), (24.0, 29.0)),
            (crate::test_support::gap_landing(), (8.0, -1.0), (22.0, 29.0)),
            (crate::test_support::step_up_landing(), (6.0, 1.5), (-12.0, -2.0)),
        ];
        let (mut clips, mut missed_by_scan) = (0, 0);
        for (snow, (cx, cy), (phi_lo, phi_hi)) in cases {
            for h in [0.9, 0.0] {
                let surface = crate::surfaces::OffsetProfile::behind_lip(snow.clone(), h, theta).unwrap();
                let (x0, y0) = crate::surfaces::mass_centre_at_lip_m(h, theta);
                for k in 0..40 {
                    let phi = (phi_lo + (phi_hi - phi_lo) * (k % 8) as f64 / 7.0).to_radians();
                    let depth = 5e-4 * (1 + k / 8) as f64;
                    // A point rider passes under the kink, a tall one inside the arc.
                    let (px, py) = if h == 0.0 {
                        (cx, cy - depth)
                    } else {
                        (cx + (h - depth) * phi.sin(), cy + (h - depth) * phi.cos())
                    };
                    let (dx, dy) = (px - x0, py - y0);
                    let t = (2.0 * (dy + dx * phi.tan()) / g).sqrt();
                    let (vx, vy) = (dx / t, -dx / t * phi.tan() + g * t);
                    let (speed, pop) = (vx * theta.cos() + vy * theta.sin(), -vx * theta.sin() + vy * theta.cos());
                    let l = Launch { x_m: x0, y_m: y0, ..Launch::from_lip(speed, theta).with_pop(pop) };
                    assert!(l.validate().is_ok() && t.is_finite(), "{l:?}");
                    let f = fly_drag_free(&l, g, &surface, &o).unwrap();
                    let miss = missed_contact(&f, &surface, 1e-7);
                    assert!(miss.is_none(), "h {h} φ {phi:.3} δ {depth}: contact at {miss:?}, landing {:?}", f.landing);
                    assert!((f.landing.x_m - px).abs() < 0.15, "h {h} φ {phi:.3} δ {depth}: {:?} vs {px}", f.landing);
                    clips += 1;
                    let scan = fly_drag_free(&l, g, &Plain { surface: &surface, aids: false }, &o);
                    missed_by_scan += usize::from(scan.is_ok_and(|s| s.landing.x_m > px + 0.15));
                }
            }
        }
        assert_eq!(clips, 240);
        assert!(missed_by_scan >= 40, "the scan alone missed {missed_by_scan} of {clips} clips");
    }

    #[test]
    fn the_quiet_spans_change_no_landing() {
        // Where the path provably stays above the snow between two checks far
        // apart (concave height over straight snow, clear of the knuckle's arc)
        // the even checks are skipped. Over launches from the lip to past the
        // landing's end, with drag, lift and wind: every landing is the one
        // found with the even checks everywhere (a wrapper that hides the
        // surface's bends), to the event tolerance, and no sample of the path
        // before it lies inside the snow.
        let theta = 20f64.to_radians();
        let short = Tabletop {
            lip_height_m: 1.5,
            deck_m: 9.1,
            landing_pitch_rad: 30f64.to_radians(),
            landing_length_x_m: 25.0,
        };
        let surface = crate::surfaces::OffsetProfile::behind_lip(short.profile().unwrap(), 0.9, theta).unwrap();
        assert!(surface.bends().max_abs_slope.is_finite());
        let (x0, y0) = crate::surfaces::mass_centre_at_lip_m(0.9, theta);
        let envelope = crate::envelope::EnvelopeOptions::default().flight;
        let airs = [(0.0, 0.0), (0.3, 0.0), (0.0, 6.0), (0.2, -6.0)];
        let (mut landed, mut far) = (0, 0);
        for opts in [FlightOptions::default(), envelope] {
            for (lift, wind) in airs {
                let c = Conditions { lift_drag_ratio: lift, wind_x_m_s: wind, ..Conditions::default() };
                for k in 0..40 {
                    let v = 6.0 + 0.4 * k as f64;
                    let pop = -2.6 + 3.8 * ((k * 7) % 40) as f64 / 39.0;
                    let l = Launch {
                        x_m: x0,
                        y_m: y0,
                        lateral_m_s: 0.05 * k as f64,
                        ..Launch::from_lip(v, theta).with_pop(pop)
                    };
                    if first_contact(&l, &c, &surface, &opts).is_some() {
                        landed += 1;
                    } else {
                        far += 1;
                    }
                }
            }
        }
        assert!(landed >= 200 && far >= 4, "{landed} landings, {far} past the end");
    }

    #[test]
    fn a_rider_short_of_a_gap_strikes_the_arc_round_its_edge_or_the_face_below() {
        // A gap landing (a 30° line from 8 m past the lip, 1 m below it) behind
        // a 20° lip, h = 0.9, drag-free (the path a parabola in closed form).
        // At 9 m/s the path comes within h of the edge: the landing is on the
        // arc round it, h from the edge, the foot at the edge, the EFH (Eq. 7)
        // that of the velocity along the normal from the edge to the mass
        // centre, and nothing of the path before it lies inside the surface.
        // At 6 m/s it passes under the edge and strikes the face (offset by h,
        // x = 8 − h, leaning back at FACE_SLOPE): the foot is the mass centre's
        // x, short of the landing, and the EFH that of the velocity along the
        // face's normal.
        use crate::surfaces::offset::FACE_SLOPE;
        let (h, theta, g) = (0.9, 20f64.to_radians(), 9.81);
        let surface = crate::surfaces::OffsetProfile::behind_lip(crate::test_support::gap_landing(), h, theta).unwrap();
        let (x0, y0) = crate::surfaces::mass_centre_at_lip_m(h, theta);
        let launch = |v: f64| Launch { x_m: x0, y_m: y0, ..Launch::from_lip(v, theta) };
        let free = |v: f64| land(&launch(v), &Conditions::drag_free(), &surface, &FlightOptions::default()).unwrap();
        let efh_along = |l: &Landing, (nx, ny): (f64, f64)| {
            let v_n = (l.velocity_m_s[0] * nx + l.velocity_m_s[1] * ny) / nx.hypot(ny);
            v_n * v_n / (2.0 * g)
        };
        let edge = free(9.0);
        let (nx, ny) = (edge.x_m - 8.0, edge.y_m + 1.0);
        assert!((nx.hypot(ny) - h).abs() < 1e-9 && edge.foot_x_m == 8.0, "{edge:?}");
        assert!((edge.efh_m() - efh_along(&edge, (nx, ny))).abs() < 1e-9, "{edge:?}");
        let [vx, vy, _] = launch(9.0).velocity_m_s();
        for i in 1..1000 {
            let t = edge.t_s * i as f64 / 1000.0;
            let (x, y) = (x0 + vx * t, y0 + vy * t - 0.5 * g * t * t);
            assert!(y > surface.height_m(x) && (x - 8.0).hypot(y + 1.0) > h, "t = {t}: ({x}, {y})");
        }
        let face = free(6.0);
        let [vx, vy, _] = launch(6.0).velocity_m_s();
        let t = (face.x_m - x0) / vx;
        assert!((face.y_m - (y0 + vy * t - 0.5 * g * t * t)).abs() < 1e-9 && face.y_m < -1.0, "{face:?}");
        assert!((face.x_m - (8.0 - h - (-1.0 - face.y_m) / FACE_SLOPE)).abs() < 1e-9, "{face:?}");
        assert!(face.foot_x_m == face.x_m && face.surface_angle_rad == FACE_SLOPE.atan(), "{face:?}");
        assert!((face.efh_m() - efh_along(&face, (-FACE_SLOPE, 1.0))).abs() < 1e-9, "{face:?}");
    }

    #[test]
    fn over_a_gap_or_a_step_up_every_landing_is_the_first_contact() {
        // Launches from short of the landing's edge to well onto it, with drag,
        // lift and wind, over a gap and a step-up: each landing is the one
        // found with the even checks everywhere (no bends), to the event
        // tolerance, and no sample of the path before it lies inside the
        // surface; some strike the face, some the edge's arc, some land.
        let theta = 20f64.to_radians();
        let envelope = crate::envelope::EnvelopeOptions::default().flight;
        let (mut at_face, mut at_edge, mut on) = (0, 0, 0);
        for (snow, edge_x) in [(crate::test_support::gap_landing(), 8.0), (crate::test_support::step_up_landing(), 6.0)]
        {
            let surface = crate::surfaces::OffsetProfile::behind_lip(snow, 0.9, theta).unwrap();
            let (x0, y0) = crate::surfaces::mass_centre_at_lip_m(0.9, theta);
            for (lift, wind) in [(0.0, 0.0), (0.3, 0.0), (0.0, -6.0)] {
                let c = Conditions { lift_drag_ratio: lift, wind_x_m_s: wind, ..Conditions::default() };
                for k in 0..30 {
                    let v = 6.0 + 0.3 * k as f64;
                    let pop = -1.0 + 2.0 * ((k * 7) % 30) as f64 / 29.0;
                    let l = Launch { x_m: x0, y_m: y0, ..Launch::from_lip(v, theta).with_pop(pop) };
                    let Some(a) = first_contact(&l, &c, &surface, &envelope) else { continue };
                    match a.foot_x_m {
                        f if f < edge_x => at_face += 1,
                        f if f == edge_x => at_edge += 1,
                        _ => on += 1,
                    }
                }
            }
        }
        assert!(at_face >= 40 && at_edge >= 20 && on >= 20, "{at_face} at the face, {at_edge} at the edge, {on} on");
    }

    #[test]
    fn a_rider_on_the_snow_at_takeoff_is_not_yet_above_it() {
        // A launch on the ramp's offset whose rounding puts it a hair above or
        // below the snow behaves the same: a drop off the lip rolls the mass
        // centre into the lip's arc, and no landing is found there.
        let surface = crate::surfaces::OffsetProfile::behind_lip(tabletop(), 0.9, 20f64.to_radians()).unwrap();
        let (x0, y0) = crate::surfaces::mass_centre_at_lip_m(0.9, 20f64.to_radians());
        let o = crate::envelope::EnvelopeOptions::default().flight;
        for dy in [-1e-12, 0.0, 1e-12] {
            let l = Launch { x_m: x0, y_m: y0 + dy, ..Launch::from_lip(9.0, 20f64.to_radians()).with_pop(-2.6) };
            let f = fly(&l, &Conditions::default(), &surface, &o).unwrap();
            assert!(f.landing.t_s > 0.1 && f.landing.x_m > 1.0, "dy {dy}: {:?}", f.landing);
        }
    }

    #[test]
    fn leave_checks_see_a_short_hop_inside_a_long_first_step() {
        // Snow falling at 3° from the lip and a rider leaving it at 3° and
        // 3 m/s: airborne for about 2 v sin 6° / (g cos 3°) = 0.064 s, all of
        // it inside an envelope flight's 0.5 s first step, whose own checks
        // are 0.125 s apart.
        let snow = PiecewiseBuilder::new(0.0, 0.0, (-3f64).to_radians()).line(10.0).build().unwrap();
        let c = Conditions::default();
        let l = Launch::from_lip(3.0, 3f64.to_radians());
        let single = land(&l, &c, &snow, &FlightOptions::default()).unwrap();
        // Drag-free flight time off a slope; the default drag pulls 0.03 m/s²
        // at 3 m/s, a tenth of it across the slope: it moves the time by about
        // 2e-5 s, inside the 1e-3 s allowed.
        let closed_form = 2.0 * 3.0 * 6f64.to_radians().sin() / (c.gravity_m_s2 * 3f64.to_radians().cos());
        assert!((single.t_s - closed_form).abs() < 1e-3, "{} vs {closed_form}", single.t_s);
        let mut o = crate::envelope::EnvelopeOptions::default().flight;
        assert!(o.ode.first_step >= 0.5 && o.leave_checks.spacing_s <= 0.025);
        let seen = land(&l, &c, &snow, &o).unwrap();
        assert!((seen.t_s - single.t_s).abs() < 1e-5, "{} vs {}", seen.t_s, single.t_s);
        // Without them the first look is at 0.125 s, after the touchdown: the
        // rider is never seen above the snow, and this hop is not found.
        o.leave_checks = LeaveChecks::NONE;
        assert!(land(&l, &c, &snow, &o).map_or(true, |m| (m.t_s - single.t_s).abs() > 0.01));
    }

    #[test]
    fn leave_checks_are_all_planned_across_asks() {
        // Multiples of 0.03 whose quotient by 0.03 rounds a hair under their
        // j (0.03 × 11, × 15, …): asked again at such a check (a full plan's
        // last), the hook still plans the next four, and so on to the count,
        // step after step.
        let surface = crate::surfaces::OffsetProfile::behind_lip(tabletop(), 0.9, 20f64.to_radians()).unwrap();
        let (corners, bends) = (surface.convex_corners(), surface.bends());
        let leave = LeaveChecks { spacing_s: 0.03, count: 40 };
        let mut hooks = LandingHooks { surface: &surface, corners: &corners, bends: &bends, next_bend: 0, leave };
        let rhs = |_t: f64, s: &[f64; 6]| [s[3], s[4], s[5], 0.0, -9.81, 0.0];
        let (mut seen, mut ends) = (Vec::new(), Vec::new());
        // Steps 0–0.22 s, then 0.5 s long: the second's first full plan ends at 0.33 s.
        let opts = OdeOptions { first_step: 0.22, max_step: 0.5, ..OdeOptions::default() };
        let _ = crate::numerics::ode::integrate(
            rhs,
            0.0,
            [0.0, 50.0, 0.0, 1.0, 0.0, 0.0],
            1.5,
            &opts,
            |_, _| [1.0],
            |st| {
                ends.push(st.t1());
                let mut from = st.t0;
                loop {
                    let mut plan = CheckPlan::default();
                    hooks.plan_checks(st, &[false, true], from, (&[0.0; 6], &[0.0; 6]), &mut plan);
                    seen.extend_from_slice(plan.extra());
                    // As the integrator: asked again only after a full plan's last.
                    match plan.extra() {
                        &[.., last] if plan.extra().len() == MAX_EXTRA_CHECKS => from = last,
                        _ => break,
                    }
                }
            },
        );
        // A time at a step's end (0.72 s) is that step's own end check.
        let at_end = |t: f64| ends.iter().any(|e: &f64| (e - t).abs() < 1e-12);
        let want: Vec<f64> = (1..=40).map(|j| 0.03 * j as f64).filter(|&t| !at_end(t)).collect();
        assert_eq!(want.len(), 39);
        assert_eq!(seen.len(), want.len(), "{seen:?}");
        for (a, b) in seen.iter().zip(&want) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
    }

    #[test]
    fn the_height_bound_changes_no_landing() {
        // The landing search reads the rider's height above a cheap bound where
        // the rider is above it: the landings must be those found on exact heights
        // alone (a wrapper that hides the cheap clearance), to the event tolerance.
        let rider = crate::surfaces::OffsetProfile::behind_lip(tabletop(), 0.9, 20f64.to_radians()).unwrap();
        let opts = FlightOptions::default();
        let c = Conditions::default();
        for (v0, pop) in [(5.0, 0.0), (9.0, -2.0), (12.0, 1.0), (16.0, 0.5), (20.0, -1.0)] {
            let l = Launch { x_m: -0.31, y_m: 0.85, ..Launch::from_lip(v0, 20f64.to_radians()).with_pop(pop) };
            let (a, b) = (
                land(&l, &c, &rider, &opts).unwrap(),
                land(&l, &c, &Plain { surface: &rider, aids: false }, &opts).unwrap(),
            );
            assert!((a.t_s - b.t_s).abs() < 1e-11, "v0 {v0}: {} vs {}", a.t_s, b.t_s);
            assert!((a.x_m - b.x_m).abs() < 1e-9 && (a.efh_m() - b.efh_m()).abs() < 1e-9, "v0 {v0}");
        }
    }

    #[test]
    fn pop_is_a_rotated_launch() {
        // Eq. 12: v0 → sqrt(v0² + vp²), θT → θT + atan(vp/v0). The popped
        // flight equals a no-pop flight with those values, to rounding.
        let s = tabletop();
        let l = Launch::from_lip(12.0, 20f64.to_radians()).with_pop(1.2);
        let (v, th) = l.with_pop_speed_angle();
        let a = fly_drag_free(&l, 9.81, &s, &FlightOptions::default()).unwrap();
        let b = fly_drag_free(&Launch::from_lip(v, th), 9.81, &s, &FlightOptions::default()).unwrap();
        assert!((a.landing.x_m - b.landing.x_m).abs() < 1e-9);
        assert!((a.landing.efh_m() - b.landing.efh_m()).abs() < 1e-9);
        // Closed form of the rotated parabola: landing on flat ground at the lip
        // height: x = v² sin 2θ / g.
        let flat = PiecewiseBuilder::new(0.0, 0.0, 0.0).line(100.0).build().unwrap();
        let f = fly_drag_free(&l, 9.81, &flat, &FlightOptions::default()).unwrap();
        assert!((f.landing.x_m - v * v * (2.0 * th).sin() / 9.81).abs() < 1e-9);
    }

    #[test]
    fn drag_shortens_the_jump_and_conserves_nothing_it_should_not() {
        let s = tabletop();
        let l = Launch::from_lip(15.0, 20f64.to_radians());
        let free = fly(&l, &Conditions::drag_free(), &s, &FlightOptions::default()).unwrap();
        let drag = fly(&l, &Conditions::default(), &s, &FlightOptions::default()).unwrap();
        assert!(drag.landing.x_m < free.landing.x_m);
        // Energy: with drag, kinetic + potential at landing is below the start.
        let e = |v: f64, y: f64| 0.5 * v * v + 9.81 * y;
        assert!(e(drag.landing.speed_m_s(), drag.landing.y_m) < e(15.0, 0.0));
        assert!((e(free.landing.speed_m_s(), free.landing.y_m) - e(15.0, 0.0)).abs() < 1e-9);
    }

    #[test]
    fn tailwind_lengthens_lift_lengthens_lateral_offset() {
        let s = tabletop();
        let l = Launch { lateral_m_s: 1.0, ..Launch::from_lip(14.0, 20f64.to_radians()) };
        let o = FlightOptions::default();
        let base = fly(&l, &Conditions::default(), &s, &o).unwrap();
        let tail = fly(&l, &Conditions { wind_x_m_s: 5.0, ..Default::default() }, &s, &o).unwrap();
        let lift = fly(&l, &Conditions { lift_drag_ratio: 0.1, ..Default::default() }, &s, &o).unwrap();
        assert!(tail.landing.x_m > base.landing.x_m);
        assert!(lift.landing.x_m > base.landing.x_m);
        // Drag-free sideways offset is exactly vz·t.
        let free = fly(&l, &Conditions::drag_free(), &s, &o).unwrap();
        assert!((free.landing.z_m - free.flight_time_s()).abs() < 1e-12);
        assert!(base.landing.z_m > 0.0 && base.landing.z_m < base.flight_time_s());
    }

    #[test]
    fn apex_and_air_height_closed_form() {
        // Flat landing at the lip's height: apex at v²sin²θ/2g, air height equal.
        let flat = PiecewiseBuilder::new(0.0, 0.0, 0.0).line(100.0).build().unwrap();
        let l = Launch::from_lip(10.0, 30f64.to_radians());
        let f = fly_drag_free(&l, 9.81, &flat, &FlightOptions::default()).unwrap();
        let h = 100.0 * 0.25 / (2.0 * 9.81);
        let (_, _, ya) = f.apex();
        assert!((ya - h).abs() < 1e-12);
        let (air, x_air) = f.air_height_m(&flat).unwrap();
        assert!((air - h).abs() < 1e-9, "{air} vs {h}");
        assert!((x_air - 0.5 * f.landing.x_m).abs() < 1e-3);
    }

    #[test]
    fn a_rider_still_under_the_snow_at_the_time_limit_never_left_it() {
        // Snow going straight on from a 20° lip along the takeoff line (never
        // above it: no strike, [`strike`]): a 3 m/s path bends below it at once
        // and is still below it after 1 s. Drag-free, where the mass centre is
        // and how deep is the parabola's (Eqs. 10–11): g t²/2 below its own
        // launch tangent; with drag it is shorter.
        let wall = PiecewiseBuilder::new(0.0, 0.0, 20f64.to_radians()).line(100.0).build().unwrap();
        let launch = Launch::from_lip(3.0, 20f64.to_radians());
        let opts = FlightOptions { max_flight_time_s: 1.0, ..FlightOptions::default() };
        let c = Conditions::drag_free();
        let Err(Error::NeverLeavesSnow { limit_s, x_m, y_m, depth_m }) = fly(&launch, &c, &wall, &opts) else {
            panic!("expected NeverLeavesSnow")
        };
        let (s, co) = 20f64.to_radians().sin_cos();
        let (x, y) = (3.0 * co, 3.0 * s - 0.5 * c.gravity_m_s2);
        assert_eq!(limit_s, 1.0);
        assert!((x_m - x).abs() < 1e-12 && (y_m - y).abs() < 1e-12, "{x_m} {y_m}");
        assert!((depth_m - (wall.height_m(x) - y)).abs() < 1e-12, "{depth_m}");
        assert!((depth_m - 0.5 * c.gravity_m_s2).abs() < 1e-9, "{depth_m}");
        let Err(Error::NeverLeavesSnow { x_m: xd, depth_m: dd, .. }) =
            fly(&launch, &Conditions::default(), &wall, &opts)
        else {
            panic!("expected NeverLeavesSnow with drag")
        };
        assert!(xd < x_m && dd > 0.0, "{xd} {dd}");
        // The same flight over snow that falls away is still in the air: NoLanding.
        let pit = PiecewiseBuilder::new(0.0, 0.0, (-80f64).to_radians()).line(100.0).build().unwrap();
        assert!(matches!(fly(&launch, &c, &pit, &opts), Err(Error::NoLanding { .. })));
    }

    /// The polyline through `points` (x ascending), m.
    fn polyline(points: &[(f64, f64)]) -> crate::surfaces::Piecewise {
        let angle = |a: (f64, f64), b: (f64, f64)| (b.1 - a.1).atan2(b.0 - a.0);
        let mut b = PiecewiseBuilder::new(points[0].0, points[0].1, angle(points[0], points[1])).line_to_x(points[1].0);
        for w in points[1..].windows(2) {
            b = b.kink_to_angle(angle(w[0], w[1])).line_to_x(w[1].0);
        }
        b.build().unwrap()
    }

    /// A survey through the lip rising at 45°, then 39.8°, steeper than a 20°
    /// takeoff, over a crest at x = 2 m and down: the path from the lip
    /// starts under it and would come out past the crest.
    const WALL: [(f64, f64); 9] = [
        (0.0, 0.0),
        (0.2, 0.2),
        (0.5, 0.45),
        (1.0, 0.6),
        (2.0, 0.7),
        (4.0, 0.5),
        (8.0, -1.0),
        (15.0, -5.0),
        (25.0, -11.0),
    ];

    #[test]
    fn a_path_into_snow_rising_steeper_than_the_takeoff_strikes_it_at_the_lip() {
        // The parabola y = x tan θ − g x²/(2 v² cos²θ) leaves the lip along the
        // 20° line and bends below it, and the first segment y = x is above
        // that line from the lip on: the path is inside the snow from x = 0+.
        // Each flight is refused, and the strike found where it begins: where
        // the depth first exceeds the 1e-6 m tolerance, (1 − tan 20°) x plus
        // the parabola's bend, at x ≈ 1.6e-6 m; drag-free to the onset's
        // 1e-9 m bisection, with drag to the event tolerance (1e-12 s, or an
        // envelope flight's 1e-6 s: 2.5e-5 m at 25 m/s). So within 1e-4 m
        // of the lip in every case. The height and depth are the path's and
        // the polyline's there, and nothing lands behind the crest.
        let wall = polyline(&WALL);
        let th = 20f64.to_radians();
        let o = FlightOptions::default();
        let envelope = crate::envelope::EnvelopeOptions::default().flight;
        for v in [4.0, 8.0, 12.0, 16.0, 25.0] {
            let l = Launch::from_lip(v, th);
            for (c, opts) in
                [(Conditions::drag_free(), &o), (Conditions::default(), &o), (Conditions::default(), &envelope)]
            {
                let e = land(&l, &c, &wall, opts).unwrap_err();
                let Error::StrikesRisingSurface { x_m, y_m, depth_m, above_takeoff_line_m } = e else {
                    panic!("{v} m/s, drag {}: {e}", c.cda_m2)
                };
                assert!(x_m > 1.5e-6 && x_m < 1e-4, "{v} m/s, {opts:?}, {c:?}: x {x_m}");
                assert!(depth_m > STRIKE_TOL_M && depth_m < 1e-4, "{depth_m}");
                let h = wall.height_m(x_m);
                assert!(
                    (depth_m - (h - y_m)).abs() < 1e-12 && (above_takeoff_line_m - (h - x_m * th.tan())).abs() < 1e-12
                );
                // On the first two segments (y = x, then 0.2 + (x − 0.2)/1.2).
                let snow = if x_m <= 0.2 { x_m } else { 0.2 + (x_m - 0.2) / 1.2 };
                assert!((h - snow).abs() < 1e-12, "{h} vs {snow}");
                if c.is_drag_free() {
                    // Eqs. 10–11 at the sample, to rounding.
                    let path = x_m * th.tan() - c.gravity_m_s2 * x_m * x_m / (2.0 * v * v * th.cos().powi(2));
                    // Where the depth is the tolerance: to the bisection's 1e-9 m
                    // times the depth's rate, (1 − tan 20°) at the lip.
                    assert!((y_m - path).abs() < 1e-12, "{x_m}, {y_m}");
                    assert!(depth_m - STRIKE_TOL_M < 1e-9, "{depth_m}");
                }
                // At least the snow's rise over the takeoff line: the path is below that line.
                assert!(depth_m >= above_takeoff_line_m && above_takeoff_line_m > 0.0, "{e}");
                assert_eq!(fly(&l, &c, &wall, opts).unwrap_err().to_string(), e.to_string());
            }
        }
    }

    #[test]
    fn snow_rising_less_steeply_than_the_takeoff_is_landed_on_as_before() {
        // A 10° rise from a 20° lip: the path is above it at once and comes
        // down on it where the parabola meets the line y = x tan α, at
        // x = 2 v² cos²θ (tan θ − tan α)/g (drag-free, to the landing's 1e-12 m
        // refinement and rounding); with drag a little shorter. The 20° line
        // itself (snow on the takeoff line, a rider popping up off it) is
        // landed on too.
        let th = 20f64.to_radians();
        let g = Conditions::drag_free().gravity_m_s2;
        for (alpha_deg, pop) in [(10.0, 0.0), (-5.0, 0.0), (20.0, 0.5)] {
            let alpha = f64::to_radians(alpha_deg);
            let rise = PiecewiseBuilder::new(0.0, 0.0, alpha).line(200.0).build().unwrap();
            for v in [3.0, 8.0, 14.0] {
                let l = Launch::from_lip(v, th).with_pop(pop);
                let (v1, th1) = l.with_pop_speed_angle();
                let x = 2.0 * v1 * v1 * th1.cos().powi(2) * (th1.tan() - alpha.tan()) / g;
                let free = fly(&l, &Conditions::drag_free(), &rise, &FlightOptions::default()).unwrap();
                assert!((free.landing.x_m - x).abs() < 1e-9, "{alpha_deg}°, {v} m/s: {} vs {x}", free.landing.x_m);
                let drag = fly(&l, &Conditions::default(), &rise, &FlightOptions::default()).unwrap();
                assert!(drag.landing.x_m < x && drag.landing.x_m > 0.8 * x, "{alpha_deg}°, {v} m/s");
            }
        }
    }

    #[test]
    fn errors_name_limits() {
        let short = PiecewiseBuilder::new(0.0, -1.0, 0.0).line(3.0).build().unwrap();
        let l = Launch::from_lip(15.0, 20f64.to_radians());
        let o = FlightOptions::default();
        assert!(matches!(fly(&l, &Conditions::default(), &short, &o), Err(Error::FlewPastEnd { .. })));
        assert!(matches!(fly(&l, &Conditions::drag_free(), &short, &o), Err(Error::FlewPastEnd { .. })));
        let above = PiecewiseBuilder::new(0.0, 1.0, 0.0).line(30.0).build().unwrap();
        assert!(matches!(fly(&l, &Conditions::default(), &above, &o), Err(Error::StartsBelowSurface { .. })));
        let quick = FlightOptions { max_flight_time_s: 0.1, ..o };
        let e = fly(&l, &Conditions::default(), &tabletop(), &quick).unwrap_err();
        assert!(matches!(e, Error::NoLanding { limit_s, .. } if limit_s == 0.1), "{e}");
        // Where the rider is at the limit: the parabola's point 0.1 s after
        // takeoff, in closed form and by the integrator.
        let g = Conditions::drag_free().gravity_m_s2;
        let (vx, vy) = (15.0 * 20f64.to_radians().cos(), 15.0 * 20f64.to_radians().sin());
        let at = (0.1 * vx, 0.1 * vy - 0.5 * g * 0.01);
        for (e, tol) in [
            (fly_drag_free(&l, g, &tabletop(), &quick).unwrap_err(), 1e-12),
            (fly_numeric(&l, &Conditions::drag_free(), &tabletop(), &quick).unwrap_err(), 1e-6),
        ] {
            let Error::NoLanding { x_m, y_m, .. } = e else { panic!("{e}") };
            assert!((x_m - at.0).abs() < tol && (y_m - at.1).abs() < tol, "{x_m}, {y_m} vs {at:?}");
        }
        let bad = Launch { speed_m_s: f64::NAN, ..l };
        assert!(fly(&bad, &Conditions::default(), &tabletop(), &o).unwrap_err().field() == Some("speed_m_s"));
    }
}
