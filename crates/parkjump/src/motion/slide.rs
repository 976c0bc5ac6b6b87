//! The rider on the snow (Eqs. 1, 2, 4, 5): gravity, kinetic friction on the
//! normal force including the curvature term, quadratic drag on the
//! air-relative velocity. The motion is one-dimensional along the surface.
//!
//! State in time: x (m), speed v (m/s), arc length s (m):
//! dx/dt = v cos α, ds/dt = v,
//! dv/dt = −g sin α − μ N/m − η|v t̂ − w|(v − w·t̂),
//! N/m = g cos α + κ v² − η|v t̂ − w| (w·n̂),
//! with α = atan y'(x), t̂ = (cos α, sin α), n̂ = (−sin α, cos α) the outward
//! normal. Integrating in time (not x) keeps the equations regular at a
//! start from rest. The rider leaves the snow where N would turn negative;
//! stopping before the end is an error that says where.

use super::flight::{fly, FlightOptions, Launch};
use crate::conditions::Conditions;
use crate::error::{within, Error, Result};
use crate::numerics::ode::{integrate, DenseStep, OdeOptions, Stop};
use crate::ranges::{MAX_ROWS, MAX_SPEED_M_S};
use crate::surfaces::Profile;

/// Width to which the time of a sample (a distance or x along the slide) is
/// refined, s: 1e-12 s is far below the integrator's own error.
const SAMPLE_TIME_TOL_S: f64 = 1e-12;

/// A regular sample closer than this to the end of the slide, m, is the
/// end itself (rounding of the distance), so the end is not listed twice.
const END_SAMPLE_TOL_M: f64 = 1e-9;

/// Surface breakpoints within this of the slide's start or end, m, are that
/// start or end (rounding), not a knot of their own: no zero-length phases.
const KNOT_MARGIN_M: f64 = 1e-12;

/// Bisection steps on the missing start speed of a rider who stops: 40
/// halvings of a bracket within 0…100 m/s leave under 1e-10 m/s.
const START_SPEED_BISECTIONS: usize = 40;

/// Settings for a slide.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlideOptions {
    /// Integrator settings (state x in m, v in m/s, s in m; time in s).
    pub ode: OdeOptions,
    /// Longest time on the snow before giving up, s.
    pub max_time_s: f64,
    /// Most slide–flight–slide phases in [`ride`] (a bumpy profile taken fast).
    pub max_phases: usize,
}

impl Default for SlideOptions {
    fn default() -> Self {
        Self {
            // rtol 1e-10: energy conserved to ~1e-9 relative on curved profiles (the
            // test asks 1e-8; at rtol 1e-9 the drift reaches 9e-8).
            ode: OdeOptions { rtol: 1e-10, atol: 1e-10, event_samples: 1, ..OdeOptions::default() },
            // Ten minutes on the snow: longer than any park run at a crawl.
            max_time_s: 600.0,
            // Up to ten flights over bumps between eleven slides.
            max_phases: 21,
        }
    }
}

/// One point of a slide.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SlideSample {
    /// Horizontal position, m.
    pub x_m: f64,
    /// Height, m.
    pub y_m: f64,
    /// Distance along the surface from the start, m.
    pub s_m: f64,
    /// Time from the start, s.
    pub t_s: f64,
    /// Speed, m/s.
    pub speed_m_s: f64,
    /// Radial (centripetal) acceleration v²κ, in g (signed: + in a transition).
    pub radial_accel_g: f64,
    /// Total normal acceleration N/(m g) = (g cos α + v²κ − wind term)/g, in g.
    pub normal_accel_g: f64,
}

/// How a slide ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SlideEnd {
    /// Reached the end of the profile.
    ReachedEnd,
    /// Left the snow where the normal force vanished (a convex knuckle taken fast).
    LeftSnow,
}

/// A completed slide: dense in time, with the event that ended it.
#[derive(Debug, Clone, PartialEq)]
pub struct Slide {
    steps: Vec<DenseStep<3>>,
    /// Why it ended.
    pub end: SlideEnd,
    /// Final sample.
    pub last: SlideSample,
    conditions: Conditions,
}

impl Slide {
    /// Speed at the end, m/s.
    pub fn end_speed_m_s(&self) -> f64 {
        self.last.speed_m_s
    }
    /// Time on the snow, s.
    pub fn duration_s(&self) -> f64 {
        self.last.t_s
    }
    /// Raw state (x, v, s) at time t (clamped).
    fn state(&self, t: f64) -> [f64; 3] {
        let t = t.clamp(0.0, self.last.t_s);
        // The last step that starts by t: a step that crossed a knot runs past
        // the event that ended its piece (on the piece's continuation), and the
        // next piece's steps hold the slide from there.
        let i = self.steps.partition_point(|s| s.t0 <= t).saturating_sub(1);
        match self.steps.get(i) {
            Some(s) => s.eval(t),
            None => [self.last.x_m, self.last.speed_m_s, self.last.s_m],
        }
    }
    /// The sample at time `t_s`, evaluated on `profile` (the one slid on).
    pub fn sample_at_time(&self, profile: &impl Profile, t_s: f64) -> SlideSample {
        let [x, v, s] = self.state(t_s);
        sample(profile, &self.conditions, t_s.clamp(0.0, self.last.t_s), x, v, s)
    }
    /// Time at which the rider passes `x_m` (clamped to the slide).
    pub fn time_at_x(&self, x_m: f64) -> f64 {
        let (t0, t1) = (0.0, self.last.t_s);
        let f = |t: f64| self.state(t)[0] - x_m;
        let (f0, f1) = (f(t0), f(t1));
        if f0 >= 0.0 {
            return t0;
        }
        if f1 <= 0.0 {
            return t1;
        }
        crate::numerics::root::monotone_root(f, t0, t1, SAMPLE_TIME_TOL_S)
    }
    /// Samples every `spacing_m` of distance along the surface, plus the end.
    pub fn samples_every_m(&self, profile: &impl Profile, spacing_m: f64) -> Vec<SlideSample> {
        let total = self.last.s_m;
        let n = if spacing_m > 0.0 { (total / spacing_m).floor() as usize } else { 0 }.min(MAX_ROWS);
        let mut out = Vec::with_capacity(n + 2);
        for i in 0..=n {
            let target = i as f64 * spacing_m;
            let f = |t: f64| self.state(t)[2] - target;
            let t = if i == 0 {
                0.0
            } else {
                crate::numerics::root::monotone_root(f, 0.0, self.last.t_s, SAMPLE_TIME_TOL_S)
            };
            out.push(self.sample_at_time(profile, t));
        }
        if out.last().is_none_or(|s| s.s_m < total - END_SAMPLE_TOL_M) {
            out.push(self.last);
        }
        out
    }
    /// Largest value of `f(sample)` for x in [x0, x1], with the sample where it
    /// occurs: 400 samples in time and a golden-section refinement. `None`
    /// when the slide does not cross [x0, x1] (it ends before x0, or x1 ≤ x0).
    ///
    /// # Errors
    /// [`Error::NotANumberInside`] naming `what` when `f` is not a number at
    /// a sampled time (never skipped: the peak could be there).
    pub fn peak_between(
        &self,
        profile: &impl Profile,
        x0_m: f64,
        x1_m: f64,
        what: &'static str,
        f: impl Fn(&SlideSample) -> f64,
    ) -> Result<Option<SlideSample>> {
        let (ta, tb) = (self.time_at_x(x0_m), self.time_at_x(x1_m));
        if tb <= ta {
            return Ok(None);
        }
        let val = |t: f64| f(&self.sample_at_time(profile, t));
        let (t, _) = crate::numerics::root::maximize(val, ta, tb, 400, what, "s into the slide")?;
        Ok(Some(self.sample_at_time(profile, t)))
    }
}

fn sample(p: &impl Profile, c: &Conditions, t: f64, x: f64, v: f64, s: f64) -> SlideSample {
    let sp = p.eval(x);
    let (sin_a, cos_a) = sin_cos_of_slope(sp.slope);
    let g = c.gravity_m_s2;
    let n = normal_per_mass(c, sin_a, cos_a, sp.curvature_per_m, v);
    SlideSample {
        x_m: x,
        y_m: sp.y_m,
        s_m: s,
        t_s: t,
        speed_m_s: v,
        radial_accel_g: v * v * sp.curvature_per_m / g,
        normal_accel_g: n / g,
    }
}

/// (sin α, cos α) of the tangent angle α = atan(slope), without the
/// trigonometric calls (this sits in the slide's right-hand side).
fn sin_cos_of_slope(slope: f64) -> (f64, f64) {
    // No overflow: profiles are limited to 89° (slope < 58).
    let c = 1.0 / (1.0 + slope * slope).sqrt();
    (slope * c, c)
}

/// N/m, m/s² (Eq. 4 with the wind's normal drag component).
fn normal_per_mass(c: &Conditions, sin_a: f64, cos_a: f64, kappa: f64, v: f64) -> f64 {
    let eta = c.eta_per_m();
    let (rx, ry) = (v * cos_a - c.wind_x_m_s, v * sin_a - c.wind_y_m_s);
    let w_n = -c.wind_x_m_s * sin_a + c.wind_y_m_s * cos_a;
    c.gravity_m_s2 * cos_a + kappa * v * v - eta * (rx * rx + ry * ry).sqrt() * w_n
}

/// Tangential acceleration dv/dt, m/s².
fn tangential_accel(c: &Conditions, sin_a: f64, cos_a: f64, kappa: f64, v: f64) -> f64 {
    let eta = c.eta_per_m();
    let (rx, ry) = (v * cos_a - c.wind_x_m_s, v * sin_a - c.wind_y_m_s);
    let w_t = c.wind_x_m_s * cos_a + c.wind_y_m_s * sin_a;
    let n = normal_per_mass(c, sin_a, cos_a, kappa, v).max(0.0);
    -c.gravity_m_s2 * sin_a - c.friction * n - eta * (rx * rx + ry * ry).sqrt() * (v - w_t)
}

enum Outcome {
    /// Reached the last knot on the snow.
    Reached(SlidePrefix),
    LeftSnow(Slide),
    Stopped {
        x_m: f64,
        s_m: f64,
    },
}

/// A slide stopped at a joint of the profile it ran on, to be continued
/// ([`continue_slide`]) on profiles that differ from that one only after
/// it: a takeoff ramp of another length after the same approach and
/// transition. The continued slide is the one a whole [`slide`] on the
/// other profile gives, to the bit, provided the other profile agrees with
/// the first wherever this part of the slide evaluated it.
#[derive(Debug, Clone)]
pub(crate) struct SlidePrefix {
    t_s: f64,
    /// x, v, s at the joint.
    state: [f64; 3],
    steps: Vec<DenseStep<3>>,
}

impl SlidePrefix {
    /// Speed at the joint it stopped at, m/s.
    pub(crate) fn end_speed_m_s(&self) -> f64 {
        self.state[1]
    }
    fn into_slide(self, p: &impl Profile, c: &Conditions) -> Slide {
        let [x, v, s] = self.state;
        let last = sample(p, c, self.t_s, x, v, s);
        Slide { steps: self.steps, end: SlideEnd::ReachedEnd, last, conditions: *c }
    }
}

/// The knots a slide from `x0` integrates between: the start, the profile's
/// joints after it, the end.
fn knots(p: &impl Profile, x0: f64) -> Vec<f64> {
    let x_end = p.x_end_m();
    let mut knots: Vec<f64> = vec![x0];
    knots.extend(p.breakpoints_m().into_iter().filter(|&b| b > x0 + KNOT_MARGIN_M && b < x_end - KNOT_MARGIN_M));
    knots.push(x_end);
    knots
}

/// Integrates from `start` (t, and the state x, v, s at `knots[0]`) piece
/// by piece to the last of `knots`, appending to `steps`.
fn run(
    p: &impl Profile,
    start: (f64, [f64; 3]),
    mut steps: Vec<DenseStep<3>>,
    knots: &[f64],
    c: &Conditions,
    opts: &SlideOptions,
) -> Result<Outcome> {
    let (mut t, mut state) = start;
    for w in knots.windows(2) {
        let (a, b) = (w[0], w[1]);
        // The piece is integrated on its own formula, continued past its ends:
        // past the knot it ends at (a smooth right-hand side up to the event
        // that stops there), and at the knot it starts from, where `eval`
        // would give the piece before it (a jump in curvature at the first
        // stage of every step that starts there).
        let inset = 0.5 * (b - a).min(KNOT_MARGIN_M);
        let eval = |x: f64| {
            if x > b {
                return p.eval_continued(b - inset, x);
            }
            if x <= a {
                return p.eval_continued(a + inset, x);
            }
            p.eval(x)
        };
        let rhs = |_t: f64, y: &[f64; 3]| {
            let sp = eval(y[0]);
            let (sin_a, cos_a) = sin_cos_of_slope(sp.slope);
            let v = y[1];
            [v * cos_a, tangential_accel(c, sin_a, cos_a, sp.curvature_per_m, v), v]
        };
        let events = |_t: f64, y: &[f64; 3]| {
            let sp = eval(y[0]);
            let (sin_a, cos_a) = sin_cos_of_slope(sp.slope);
            [b - y[0], y[1], normal_per_mass(c, sin_a, cos_a, sp.curvature_per_m, y[1])]
        };
        let remaining = opts.max_time_s - t;
        if remaining <= 0.0 {
            return Err(Error::StepLimit { max_steps: opts.ode.max_steps, at: t });
        }
        // After a knot, the step that crossed it is the first guess: the
        // integrator's own guess from the state alone starts microseconds
        // short and takes five or six steps to grow back.
        let ode = match steps.last() {
            Some(last) if opts.ode.first_step == 0.0 => OdeOptions { first_step: last.h, ..opts.ode },
            _ => opts.ode,
        };
        let stop = integrate(rhs, t, state, t + remaining, &ode, events, |s| {
            steps.push(*s);
        })?;
        match stop {
            Stop::Event { index: 0, t: te, y } => {
                t = te;
                state = [b, y[1], y[2]];
            }
            Stop::Event { index: 1, y, .. } => return Ok(Outcome::Stopped { x_m: y[0], s_m: y[2] }),
            Stop::Event { t: te, y, .. } => {
                steps.retain(|s| s.t0 < te);
                let last = sample(p, c, te, y[0], y[1], y[2]);
                return Ok(Outcome::LeftSnow(Slide { steps, end: SlideEnd::LeftSnow, last, conditions: *c }));
            }
            Stop::End { .. } => {
                return Err(Error::NoSolution {
                    what: "slide",
                    reason: format!("still on the snow after {} s (time limit)", opts.max_time_s),
                })
            }
        }
        steps.retain(|s| s.t0 < t);
    }
    Ok(Outcome::Reached(SlidePrefix { t_s: t, state, steps }))
}

/// Slides from rest or `start_speed_m_s` at `start_x_m` up to the last
/// joint of `profile` (the start of its last piece) and stops there.
/// `None` when the profile has no joint after the start, or the rider stops
/// or leaves the snow before it (a whole [`slide`] says what happens then).
///
/// # Errors
/// As [`slide`].
pub(crate) fn slide_to_last_joint(
    profile: &impl Profile,
    start_x_m: f64,
    start_speed_m_s: f64,
    c: &Conditions,
    opts: &SlideOptions,
) -> Result<Option<SlidePrefix>> {
    check_start(profile, start_x_m, start_speed_m_s, c)?;
    let mut k = knots(profile, start_x_m);
    k.pop();
    if k.len() < 2 {
        return Ok(None);
    }
    match run(profile, (0.0, [start_x_m, start_speed_m_s, 0.0]), Vec::with_capacity(64), &k, c, opts)? {
        Outcome::Reached(p) => Ok(Some(p)),
        _ => Ok(None),
    }
}

/// How a [`continue_slide`] ended.
pub(crate) enum Continued {
    /// The whole slide, as [`slide`] on the profile would return it.
    Done(Slide),
    /// The rider stopped (where [`slide`] would return [`Error::RiderStops`]).
    Stopped,
}

/// Continues `prefix` on `profile` from its joint to the end: the slide a
/// whole [`slide`] on `profile` gives, bit for bit, when `profile` is the
/// one the prefix ran on up to that joint (the caller's promise; the prefix
/// read the profile nowhere past the joint: its stages there saw the piece
/// before it continued, [`Profile::eval_continued`]). `None` when the joint
/// is not before the end of `profile`: slide the whole profile instead.
///
/// # Errors
/// As [`slide`], except that a stop is [`Continued::Stopped`].
pub(crate) fn continue_slide(
    profile: &impl Profile,
    prefix: &SlidePrefix,
    c: &Conditions,
    opts: &SlideOptions,
) -> Result<Option<Continued>> {
    let end = profile.x_end_m();
    if prefix.state[0] >= end - KNOT_MARGIN_M {
        return Ok(None);
    }
    let k = knots(profile, prefix.state[0]);
    match run(profile, (prefix.t_s, prefix.state), prefix.steps.clone(), &k, c, opts)? {
        Outcome::Reached(p) => Ok(Some(Continued::Done(p.into_slide(profile, c)))),
        Outcome::LeftSnow(s) => Ok(Some(Continued::Done(s))),
        Outcome::Stopped { .. } => Ok(Some(Continued::Stopped)),
    }
}

/// The checks of a slide's start: valid conditions and start speed, a start
/// on the profile, and (from rest) a slope steep enough to start on.
fn check_start(profile: &impl Profile, start_x_m: f64, start_speed_m_s: f64, c: &Conditions) -> Result<()> {
    c.validate()?;
    within("start_speed_m_s", start_speed_m_s, 0.0, MAX_SPEED_M_S, " m/s")?;
    let (a, b) = (profile.x_start_m(), profile.x_end_m());
    if !(a..b).contains(&start_x_m) {
        return Err(Error::OutsideProfile { x_m: start_x_m, start_m: a, end_m: b });
    }
    if start_speed_m_s == 0.0 {
        let sp = profile.eval(start_x_m);
        let (sin_a, cos_a) = sin_cos_of_slope(sp.slope);
        if tangential_accel(c, sin_a, cos_a, sp.curvature_per_m, 0.0) <= 0.0 {
            return Err(Error::CannotStart {
                x_m: start_x_m,
                pitch_rad: -sp.slope.atan(),
                friction_angle_rad: c.friction.atan(),
            });
        }
    }
    Ok(())
}

/// Slides from `start_x_m` at `start_speed_m_s` (0 = from rest) to the end of
/// `profile`, or until the rider leaves the snow.
///
/// # Errors
/// Invalid conditions; [`Error::CannotStart`] from rest on too shallow a
/// slope; [`Error::RiderStops`] with where and how much start speed was
/// missing; time or step limits.
pub fn slide(
    profile: &impl Profile,
    start_x_m: f64,
    start_speed_m_s: f64,
    c: &Conditions,
    opts: &SlideOptions,
) -> Result<Slide> {
    check_start(profile, start_x_m, start_speed_m_s, c)?;
    let b = profile.x_end_m();
    let k = knots(profile, start_x_m);
    let whole = |v: f64| run(profile, (0.0, [start_x_m, v, 0.0]), Vec::with_capacity(64), &k, c, opts);
    match whole(start_speed_m_s)? {
        Outcome::Reached(p) => Ok(p.into_slide(profile, c)),
        Outcome::LeftSnow(s) => Ok(s),
        Outcome::Stopped { x_m, s_m } => {
            // Bisect on the start speed (see START_SPEED_BISECTIONS).
            let reaches = |v: f64| !matches!(whole(v), Ok(Outcome::Stopped { .. }) | Err(_));
            let (mut lo, mut hi) = (start_speed_m_s, (start_speed_m_s * 2.0).max(1.0));
            while !reaches(hi) && hi < MAX_SPEED_M_S {
                lo = hi;
                hi *= 2.0;
            }
            for _ in 0..START_SPEED_BISECTIONS {
                let mid = 0.5 * (lo + hi);
                if reaches(mid) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            Err(Error::RiderStops {
                x_m,
                distance_m: s_m,
                short_of_end_m: profile.arc_length_m(x_m, b),
                end_x_m: b,
                missing_speed_m_s: hi - start_speed_m_s,
            })
        }
    }
}

/// One phase of a [`Ride`].
#[derive(Debug, Clone, PartialEq)]
pub enum Phase {
    /// On the snow.
    Slide(Slide),
    /// In the air after leaving the snow, until landing back on the same profile.
    Flight(super::flight::Flight),
}

/// A run down a profile that may leave the snow over knuckles and land again.
#[derive(Debug, Clone, PartialEq)]
pub struct Ride {
    /// The phases in order.
    pub phases: Vec<Phase>,
}

/// Slides, and wherever the rider leaves the snow, flies and lands on the same
/// profile (keeping the velocity component along the snow, losing the normal
/// one: the landing's EFH is on the flight phase), up to `max_phases` phases.
///
/// # Errors
/// As [`slide`] and [`fly`]; too many phases.
pub fn ride(
    profile: &impl Profile,
    start_x_m: f64,
    start_speed_m_s: f64,
    c: &Conditions,
    opts: &SlideOptions,
    flight: &FlightOptions,
) -> Result<Ride> {
    let mut phases = Vec::new();
    let (mut x, mut v) = (start_x_m, start_speed_m_s);
    while phases.len() < opts.max_phases {
        let s = slide(profile, x, v, c, opts)?;
        let end = s.end;
        let last = s.last;
        phases.push(Phase::Slide(s));
        if end == SlideEnd::ReachedEnd {
            return Ok(Ride { phases });
        }
        let launch = Launch {
            x_m: last.x_m,
            y_m: last.y_m,
            speed_m_s: last.speed_m_s,
            takeoff_angle_rad: profile.angle_rad(last.x_m),
            pop_m_s: 0.0,
            lateral_m_s: 0.0,
        };
        let f = fly(&launch, c, profile, flight)?;
        let l = f.landing;
        let (sa, ca) = l.surface_angle_rad.sin_cos();
        x = l.x_m;
        v = (l.velocity_m_s[0] * ca + l.velocity_m_s[1] * sa).max(0.0);
        phases.push(Phase::Flight(f));
        if x >= profile.x_end_m() {
            return Ok(Ride { phases });
        }
    }
    Err(Error::NoSolution {
        what: "ride",
        reason: format!("more than {} slide/flight phases (a very bumpy profile)", opts.max_phases),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surfaces::{PiecewiseBuilder, StandardTakeoff};

    fn deg(d: f64) -> f64 {
        d.to_radians()
    }

    #[test]
    fn straight_slope_matches_closed_form() {
        // v² = (a/η)(1 − e^{−2ηs}), relative 1e-6 (integrator runs at 1e-10).
        for (pitch, mu) in [(15.0, 0.04), (15.0, 0.12), (25.0, 0.08)] {
            let c = Conditions { friction: mu, ..Default::default() };
            let p = PiecewiseBuilder::new(0.0, 0.0, -deg(pitch)).line(150.0).build().unwrap();
            let s = slide(&p, 0.0, 0.0, &c, &SlideOptions::default()).unwrap();
            let exact = c.straight_slope_speed_sq(deg(pitch), 0.0, 150.0).sqrt();
            assert!((s.end_speed_m_s() / exact - 1.0).abs() < 1e-6, "{pitch} {mu}");
            assert!((s.last.s_m - 150.0).abs() < 1e-6);
            for smp in s.samples_every_m(&p, 10.0) {
                let e = c.straight_slope_speed_sq(deg(pitch), 0.0, smp.s_m).sqrt();
                assert!((smp.speed_m_s - e).abs() <= 1e-6 * e.max(1.0), "s={}", smp.s_m);
            }
        }
    }

    #[test]
    fn joints_cost_no_creeping_steps() {
        // Each piece is integrated on its own formula past its ends, so a step
        // that reaches over a joint (line → circle → line: curvature jumps of
        // 1/15 m⁻¹) is not cut down again and again: 100 m of approach, the
        // transition and the ramp take 48 steps (75 when the steps saw the next
        // piece: 20-odd of them crept up to each joint, some shorter than 1 µs).
        let geo = StandardTakeoff {
            approach_pitch_rad: deg(15.0),
            approach_length_m: 100.0,
            radius_m: 15.0,
            takeoff_angle_rad: deg(25.0),
            takeoff_length_m: 4.0,
        };
        let c = Conditions { friction: 0.04, ..Default::default() };
        let s = slide(&geo.profile().unwrap(), 0.0, 0.0, &c, &SlideOptions::default()).unwrap();
        assert!(s.steps.len() <= 55, "{} steps", s.steps.len());
        // None shorter than a millisecond after the start from rest (three steps).
        assert!(s.steps[3..].iter().all(|st| st.h > 1e-3), "{:?}", s.steps.iter().map(|st| st.h).collect::<Vec<_>>());
    }

    #[test]
    fn energy_conserved_without_friction_and_drag() {
        let c = Conditions { friction: 0.0, cda_m2: 0.0, ..Default::default() };
        let p = PiecewiseBuilder::new(0.0, 0.0, -deg(25.0))
            .line(20.0)
            .clothoid(5.0, 1.0 / 12.0)
            .arc_to_angle(12.0, deg(5.0))
            .clothoid(5.0, 0.0)
            .line(3.0)
            .build()
            .unwrap();
        let s = slide(&p, 0.0, 0.0, &c, &SlideOptions::default()).unwrap();
        for smp in s.samples_every_m(&p, 0.5) {
            let e = 0.5 * smp.speed_m_s.powi(2) + 9.81 * smp.y_m;
            assert!(e.abs() <= 1e-8 * 9.81 * 20.0, "energy drift {e} at x={}", smp.x_m);
        }
    }

    #[test]
    fn a_slide_continued_from_a_joint_is_the_whole_slide() {
        // Slid to the ramp of a 6 m takeoff, continued onto 4 m and 5 m ramps:
        // the same slide, to the bit, as sliding the shorter takeoffs whole.
        let geo = |takeoff_length_m| StandardTakeoff {
            approach_pitch_rad: deg(15.0),
            approach_length_m: 60.0,
            radius_m: 15.0,
            takeoff_angle_rad: deg(20.0),
            takeoff_length_m,
        };
        let (c, o) = (Conditions::default(), SlideOptions::default());
        let prefix = slide_to_last_joint(&geo(6.0).profile().unwrap(), 0.0, 0.0, &c, &o).unwrap().unwrap();
        assert_eq!(prefix.state[0], geo(6.0).transition_x_range_m().1);
        // Past the joint the prefix saw the transition's own circle, never the
        // ramp, so even a 1 cm ramp continues it.
        for l in [0.01, 4.0, 5.0] {
            let p = geo(l).profile().unwrap();
            let Some(Continued::Done(s)) = continue_slide(&p, &prefix, &c, &o).unwrap() else { panic!("continued") };
            assert_eq!(s, slide(&p, 0.0, 0.0, &c, &o).unwrap(), "ramp {l} m");
        }
        // A profile that ends before the joint is not continued.
        let shorter = StandardTakeoff { approach_length_m: 30.0, ..geo(4.0) };
        assert!(continue_slide(&shorter.profile().unwrap(), &prefix, &c, &o).unwrap().is_none());
    }

    #[test]
    fn curvature_adds_to_normal_force_in_a_transition() {
        // The classic sign bug: friction on a transition uses g cos α + κv².
        let geo = StandardTakeoff {
            approach_pitch_rad: deg(15.0),
            approach_length_m: 60.0,
            radius_m: 15.0,
            takeoff_angle_rad: deg(20.0),
            takeoff_length_m: 4.0,
        };
        let p = geo.profile().unwrap();
        let c = Conditions::default();
        let s = slide(&p, 0.0, 0.0, &c, &SlideOptions::default()).unwrap();
        let (x0, x1) = geo.transition_x_range_m();
        let mid = s.sample_at_time(&p, s.time_at_x(0.5 * (x0 + x1)));
        let expected_normal = p.angle_rad(mid.x_m).cos() + mid.speed_m_s.powi(2) / 15.0 / 9.81;
        assert!((mid.normal_accel_g - expected_normal).abs() < 1e-9);
        assert!((mid.radial_accel_g - mid.speed_m_s.powi(2) / 15.0 / 9.81).abs() < 1e-9);
        // Friction energy loss over the transition exceeds the κ = 0 estimate.
        let flat_loss = c.friction * 9.81 * p.arc_length_m(x0, x1);
        let before = s.sample_at_time(&p, s.time_at_x(x0));
        let after = s.sample_at_time(&p, s.time_at_x(x1));
        let drag_free_gain = 9.81 * (before.y_m - after.y_m);
        let loss = drag_free_gain - 0.5 * (after.speed_m_s.powi(2) - before.speed_m_s.powi(2));
        assert!(loss > flat_loss, "loss {loss} vs {flat_loss}");
    }

    #[test]
    fn stops_with_missing_speed_and_cannot_start() {
        let p = PiecewiseBuilder::new(0.0, 0.0, -deg(10.0))
            .line(5.0)
            .arc_to_angle(5.0, deg(30.0))
            .line(30.0)
            .build()
            .unwrap();
        let e = slide(&p, 0.0, 0.0, &Conditions::default(), &SlideOptions::default()).unwrap_err();
        let Error::RiderStops { missing_speed_m_s, x_m, distance_m, short_of_end_m, .. } = e else { panic!("{e}") };
        assert!(missing_speed_m_s > 1.0 && x_m > 5.0);
        // From the start plus short of the end is the whole surface: 5 m, the
        // arc R·Δθ = 5 m × 40°, 30 m (arc length and slide both to 1e-6 m).
        let whole = 5.0 + 5.0 * deg(40.0) + 30.0;
        assert!((distance_m + short_of_end_m - whole).abs() < 1e-6, "{distance_m} + {short_of_end_m} vs {whole}");
        assert!(e
            .to_string()
            .starts_with(&format!("the rider stops {distance_m:.2} m along the surface from the start")));
        // With exactly the missing speed, the rider makes it.
        assert!(slide(&p, 0.0, missing_speed_m_s + 1e-6, &Conditions::default(), &SlideOptions::default()).is_ok());
        let flat = PiecewiseBuilder::new(0.0, 0.0, -deg(1.0)).line(10.0).build().unwrap();
        let e = slide(&flat, 0.0, 0.0, &Conditions { friction: 0.1, ..Default::default() }, &SlideOptions::default());
        assert!(matches!(e, Err(Error::CannotStart { .. })));
    }

    #[test]
    fn fast_knuckle_leaves_the_snow_where_closed_form_says_and_lands_again() {
        // Frictionless, drag-free rider entering a convex arc of radius R at v0
        // from a flat: v² = v0² + 2gR(1 − cos α), and N = 0 where
        // g cos α = v²/R, i.e. cos α = (v0²/(gR) + 2)/3.
        let (r, v0) = (10.0, 8.0);
        let p = PiecewiseBuilder::new(0.0, 0.0, 0.0).line(5.0).arc_to_angle(r, deg(-60.0)).line(60.0).build().unwrap();
        let c = Conditions { friction: 0.0, ..Conditions::drag_free() };
        let s = slide(&p, 0.0, v0, &c, &SlideOptions::default()).unwrap();
        assert_eq!(s.end, SlideEnd::LeftSnow);
        let expect = ((v0 * v0 / (9.81 * r) + 2.0) / 3.0).acos();
        assert!((p.angle_rad(s.last.x_m).abs() - expect).abs() < 1e-6);
        assert!(s.last.normal_accel_g.abs() < 1e-8);
        let r = ride(&p, 0.0, v0, &c, &SlideOptions::default(), &FlightOptions::default()).unwrap();
        assert!(r.phases.len() >= 3);
        let Phase::Flight(f) = &r.phases[1] else { panic!() };
        assert!(f.landing.x_m > s.last.x_m);
    }
}
