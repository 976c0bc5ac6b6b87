//! Dormand–Prince 5(4) with dense output and event location.
//!
//! Why by hand: the systems here are tiny (1–6 states) and hot (a sweep runs
//! 10⁵ flights). A probe of ODE crates on a 2-core machine (December
//! 2026) measured this integrator at 1.75 µs per drag flight with 7e-8 m impact error, against
//! 4.8 µs for the `ode_solvers` crate (no event location) and a built-in
//! event in another crate that stopped 0.17 m above the surface. The tableau
//! is data (consts below); the tests check it against closed forms (decay,
//! oscillator, free fall, drag projectile straight down and sideways) and an
//! RK4 reference whose order 4 they verify (it replaced a cross-check against
//! `ode_solvers`' Dopri5, which agreed with it to 1e-8 m and pulled in
//! nalgebra for one test).
//!
//! Events follow nyx-space: a sign change of an event function between two
//! accepted steps, refined by Brent's method on the dense output (or by the
//! caller's own method, [`integrate_refined`]).

// Index loops over several same-length arrays read more clearly than zips here.
#![allow(clippy::needless_range_loop)]

use crate::error::{Error, Result};
use crate::numerics::root::brent;

/// Smallest step relative to the span (or |t|) before a rejected step counts
/// as stalled: ~50 ulp of f64, below which t + h no longer moves reliably.
const MIN_RELATIVE_STEP: f64 = 1e-14;

/// Error-control and limit settings for one integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OdeOptions {
    /// Relative tolerance per component.
    pub rtol: f64,
    /// Absolute tolerance per component (in the state's units).
    pub atol: f64,
    /// First trial step (in the independent variable's unit); 0 = automatic.
    pub first_step: f64,
    /// Largest step allowed; 0 = no limit.
    pub max_step: f64,
    /// Accepted+rejected step cap; exceeding it is [`Error::StepLimit`].
    pub max_steps: usize,
    /// Width to which event times are refined.
    pub event_tol: f64,
    /// Extra points inside each accepted step, evenly spaced, at which the
    /// event functions are also checked on the dense output, so that a
    /// crossing that enters and leaves within one long step is not missed.
    pub event_samples: usize,
    /// Longest time between two event checks inside an accepted step (in the
    /// independent variable's unit); 0 = no limit. A longer step is checked at
    /// more evenly spaced points than `event_samples` gives, so the error
    /// control alone sets the step length while a crossing narrower than
    /// this spacing is still looked for as often.
    pub event_spacing: f64,
}

impl Default for OdeOptions {
    /// rtol 1e-9 and atol 1e-10 (states in m and m/s: sub-micrometre over a
    /// park flight or slide), events refined to 1e-12, no step limits, and
    /// 100 000 steps (a flight takes tens, a long slide a few thousand: the
    /// cap only stops a runaway integration).
    fn default() -> Self {
        Self {
            rtol: 1e-9,
            atol: 1e-10,
            first_step: 0.0,
            max_step: 0.0,
            max_steps: 100_000,
            event_tol: 1e-12,
            event_samples: 0,
            event_spacing: 0.0,
        }
    }
}

// Dormand–Prince 5(4) tableau (Hairer, Nørsett & Wanner, Table II.5.2).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Error estimate coefficients b − b̂.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Dense output (Hairer's `contd5`).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// Step-size safety factor and growth bounds (standard values for DP5).
const SAFETY: f64 = 0.9;
const FAC_MIN: f64 = 0.2;
const FAC_MAX: f64 = 10.0;
/// Exponent of the error norm in the step-size update, −1/(q + 1) with q = 4
/// the order of the embedded error estimate.
const ERROR_EXPONENT: f64 = -0.2;

/// One accepted step with its 4th-order continuous extension.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DenseStep<const N: usize> {
    /// Start of the step.
    pub t0: f64,
    /// Step length.
    pub h: f64,
    r: [[f64; N]; 5],
}

impl<const N: usize> DenseStep<N> {
    /// End of the step.
    pub fn t1(&self) -> f64 {
        self.t0 + self.h
    }
    /// The largest |d²y_i/dt²| of the dense output over the step: its second
    /// derivative is a quadratic in θ = (t − t0)/h, whose Bernstein
    /// coefficients on [0, 1] bound it (a quadratic lies in their hull).
    pub fn second_derivative_bound(&self, i: usize) -> f64 {
        let (lo, hi) = self.second_rate_range(i);
        lo.abs().max(hi.abs()) / (self.h * self.h)
    }
    /// The least and greatest d²y_i/dθ² of the dense output over the step
    /// (θ = (t − t0)/h: no division): y = r0 + r1 θ + r2 θ(1−θ) +
    /// r3 θ²(1−θ) + r4 θ²(1−θ)², whose second derivative in θ is a + bθ + cθ² with
    /// a = −2r2 + 2r3 + 2r4, b = −6r3 − 12r4, c = 12r4; a quadratic on [0, 1]
    /// lies between the least and greatest of its Bernstein coefficients a,
    /// a + b/2, a + b + c.
    pub fn second_rate_range(&self, i: usize) -> (f64, f64) {
        let r = |k: usize| self.r[k][i];
        let b0 = -2.0 * r(2) + 2.0 * r(3) + 2.0 * r(4);
        let b1 = -2.0 * r(2) - r(3) - 4.0 * r(4);
        let b2 = -2.0 * r(2) - 4.0 * r(3) + 2.0 * r(4);
        (lesser(lesser(b0, b1), b2), greater(greater(b0, b1), b2))
    }
    /// The least and greatest dy_i/dθ of the dense output over the step: the
    /// cubic a0 + a1θ + a2θ² + a3θ³ with a0 = r1 + r2, a1 = −2r2 + 2r3 + 2r4,
    /// a2 = −3r3 − 6r4, a3 = 4r4, which lies between the least and greatest of
    /// its Bernstein coefficients a0, a0 + a1/3, a0 + (2a1 + a2)/3,
    /// a0 + a1 + a2 + a3.
    pub fn rate_range(&self, i: usize) -> (f64, f64) {
        let r = |k: usize| self.r[k][i];
        let a0 = r(1) + r(2);
        let a1 = -2.0 * r(2) + 2.0 * r(3) + 2.0 * r(4);
        let a2 = -3.0 * r(3) - 6.0 * r(4);
        let a3 = 4.0 * r(4);
        let third = 1.0 / 3.0;
        let (b1, b2, b3) = (a0 + a1 * third, a0 + (2.0 * a1 + a2) * third, a0 + a1 + a2 + a3);
        (lesser(lesser(a0, b1), lesser(b2, b3)), greater(greater(a0, b1), greater(b2, b3)))
    }
    /// Component `i` of the state at `t` within the step (as [`Self::eval`]).
    pub fn eval_component(&self, t: f64, i: usize) -> f64 {
        self.component_at(self.theta(t), i)
    }
    /// θ = (t − t0)/h, the dense output's variable (0 at the step's start, 1
    /// at its end), for several components at one time without a division
    /// each ([`Self::component_at`], [`Self::rate_at`]).
    #[inline]
    pub fn theta(&self, t: f64) -> f64 {
        (t - self.t0) / self.h
    }
    /// Component `i` of the dense output at θ.
    #[inline]
    pub fn component_at(&self, th: f64, i: usize) -> f64 {
        let r = &self.r;
        let th1 = 1.0 - th;
        r[0][i] + th * (r[1][i] + th1 * (r[2][i] + th * (r[3][i] + th1 * r[4][i])))
    }
    /// d/dθ of component `i` of the dense output at θ (÷ h for d/dt: of the
    /// polynomial itself, so for a velocity component the acceleration it
    /// implies).
    #[inline]
    pub fn rate_at(&self, th: f64, i: usize) -> f64 {
        let r = &self.r;
        // d/dθ of r0 + r1 θ + r2 (θ − θ²) + r3 (θ² − θ³) + r4 (θ² − 2θ³ + θ⁴).
        r[1][i]
            + r[2][i] * (1.0 - 2.0 * th)
            + r[3][i] * th * (2.0 - 3.0 * th)
            + r[4][i] * th * (2.0 - th * (6.0 - 4.0 * th))
    }
    /// State at `t` within the step (extrapolates outside it).
    pub fn eval(&self, t: f64) -> [f64; N] {
        let th = self.theta(t);
        let mut y = [0.0; N];
        for i in 0..N {
            y[i] = self.component_at(th, i);
        }
        y
    }
}

/// The lesser of two numbers by one comparison (a NaN gives `b`): the
/// Bernstein bounds are taken on finite dense coefficients (a NaN stops the
/// integration before a step is accepted), where `f64::min`'s NaN handling
/// costs more than the comparison.
#[inline(always)]
fn lesser(a: f64, b: f64) -> f64 {
    if a < b {
        a
    } else {
        b
    }
}

/// The greater of two numbers by one comparison (see [`lesser`]).
#[inline(always)]
fn greater(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

/// How an integration ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stop<const N: usize> {
    /// Reached the end of the interval.
    End {
        /// Final value of the independent variable.
        t: f64,
        /// Final state.
        y: [f64; N],
    },
    /// Event function `index` went from > 0 to ≤ 0 at `t`.
    Event {
        /// Which event function.
        index: usize,
        /// Where (refined).
        t: f64,
        /// State there (dense output).
        y: [f64; N],
    },
}

/// Integrates y' = f(t, y) from `t0` to `t_end` (> t0), stopping at the first
/// event: a component of `events(t, y)` that is > 0 at the previous accepted
/// point and ≤ 0 at the next. Event components that start ≤ 0 are disarmed
/// until they have been > 0 once. Each accepted step is passed to `on_step`
/// (for recording trajectories); return value is how it ended.
///
/// # Errors
/// [`Error::StepLimit`] after `max_steps`; [`Error::NoSolution`] if the
/// derivative turns NaN, or the span is empty, reversed or not finite, or
/// the initial state is not finite (never an `Ok` that integrated nothing).
pub fn integrate<const N: usize, const M: usize>(
    f: impl FnMut(f64, &[f64; N]) -> [f64; N],
    t0: f64,
    y0: [f64; N],
    t_end: f64,
    opts: &OdeOptions,
    events: impl FnMut(f64, &[f64; N]) -> [f64; M],
    on_step: impl FnMut(&DenseStep<N>),
) -> Result<Stop<N>> {
    integrate_refined(f, t0, y0, t_end, opts, events, &mut NoHooks, on_step)
}

/// What a caller knows of its event functions that the integrator does not
/// ([`integrate_refined`]); both hooks are optional.
pub trait EventHooks<const N: usize> {
    /// Refines `crossing` itself: `Some` (the event's time, or an error), or
    /// `None` for Brent's method on the dense output.
    fn refine(&mut self, _crossing: &Crossing<'_, N>) -> Option<Result<f64>> {
        None
    }
    /// The rest of accepted `step` (from state `y0` to `y1`) after `from`,
    /// as the caller knows it, written into `plan`: times at which the
    /// events must also be checked, where they could go ≤ 0 and back between
    /// two of the evenly spaced checks (a flight: its closest approach to a
    /// corner of the snow); and quiet spans, within which the evenly spaced
    /// checks are not needed (a flight over snow under which its height is
    /// concave in time). Asked at the first check of a step from which a
    /// crossing would count (an armed component positive: `open[i]` for
    /// event function `i`), again when another component can cross, and
    /// again after the last check time of a full answer. Nothing by default.
    fn plan_checks(
        &mut self,
        _step: &DenseStep<N>,
        _open: &[bool],
        _from: f64,
        _ends: (&[f64; N], &[f64; N]),
        _plan: &mut CheckPlan,
    ) {
    }
}

/// Most extra check times in one [`CheckPlan`] (a step that needs more
/// asks again after them).
pub const MAX_EXTRA_CHECKS: usize = 4;

/// Most quiet spans in one [`CheckPlan`] (more are dropped: the evenly
/// spaced checks go on there).
pub const MAX_QUIET_SPANS: usize = 4;

/// What an [`EventHooks::plan_checks`] answer adds to the evenly spaced
/// checks of the rest of a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckPlan {
    extra: [f64; MAX_EXTRA_CHECKS],
    n_extra: usize,
    quiet: [(f64, f64); MAX_QUIET_SPANS],
    n_quiet: usize,
}

impl Default for CheckPlan {
    fn default() -> Self {
        Self { extra: [0.0; MAX_EXTRA_CHECKS], n_extra: 0, quiet: [(0.0, 0.0); MAX_QUIET_SPANS], n_quiet: 0 }
    }
}

impl CheckPlan {
    /// Also checks the events at `t`; of more than [`MAX_EXTRA_CHECKS`] times
    /// the earliest are kept (the hook is asked again after the last of them).
    pub fn add_check(&mut self, t: f64) {
        let n = self.n_extra;
        let mut i = n.min(MAX_EXTRA_CHECKS - 1);
        if n == MAX_EXTRA_CHECKS && t >= self.extra[i] {
            return;
        }
        while i > 0 && self.extra[i - 1] > t {
            self.extra[i] = self.extra[i - 1];
            i -= 1;
        }
        self.extra[i] = t;
        self.n_extra = (n + 1).min(MAX_EXTRA_CHECKS);
    }
    /// A quiet span from `a` to `b` (after the spans already added; an empty
    /// one, or one past [`MAX_QUIET_SPANS`], is dropped): between any two
    /// checks inside it, every event function armed and positive at the first
    /// that is positive at the second stayed positive in between (the
    /// caller's proof; the evenly spaced checks inside it are skipped, its
    /// ends and the extra checks are kept).
    pub fn add_quiet(&mut self, a: f64, b: f64) {
        let after = self.n_quiet == 0 || a >= self.quiet[self.n_quiet - 1].1;
        if a < b && after && self.n_quiet < MAX_QUIET_SPANS {
            self.quiet[self.n_quiet] = (a, b);
            self.n_quiet += 1;
        }
    }
    /// The extra check times, ascending.
    pub fn extra(&self) -> &[f64] {
        &self.extra[..self.n_extra]
    }
    /// The quiet spans, ascending.
    pub fn quiet(&self) -> &[(f64, f64)] {
        &self.quiet[..self.n_quiet]
    }
}

/// No hooks: Brent's method, no extra checks.
pub struct NoHooks;

impl<const N: usize> EventHooks<N> for NoHooks {}

/// A sign change of event function `index` inside accepted `step`: > 0
/// (`values.0`) at `times.0`, ≤ 0 (`values.1`) at `times.1`, for a caller
/// that refines it itself ([`integrate_refined`]).
#[derive(Debug, Clone, Copy)]
pub struct Crossing<'a, const N: usize> {
    /// Which event function.
    pub index: usize,
    /// The step holding it (its dense output).
    pub step: &'a DenseStep<N>,
    /// The bracket's ends.
    pub times: (f64, f64),
    /// The event function there.
    pub values: (f64, f64),
    /// The width to refine to ([`OdeOptions::event_tol`]).
    pub tol: f64,
}

/// [`integrate`], with the caller's [`EventHooks`]: crossings refined by
/// `hooks.refine` where it answers (`Some`: the event's time, or an
/// error), by Brent's method on the dense output where it answers `None`
/// (a caller that knows its event function's derivative refines in fewer
/// evaluations: a flight's landing, Newton); and the events checked as
/// `hooks.plan_checks` plans it (also at its extra times, not at the even
/// ones inside its quiet spans).
///
/// # Errors
/// As [`integrate`], and any error `hooks.refine` returns.
#[allow(clippy::too_many_arguments)]
pub fn integrate_refined<const N: usize, const M: usize>(
    mut f: impl FnMut(f64, &[f64; N]) -> [f64; N],
    t0: f64,
    y0: [f64; N],
    t_end: f64,
    opts: &OdeOptions,
    mut events: impl FnMut(f64, &[f64; N]) -> [f64; M],
    hooks: &mut impl EventHooks<N>,
    mut on_step: impl FnMut(&DenseStep<N>),
) -> Result<Stop<N>> {
    check_span(t0, &y0, t_end)?;
    let span = t_end - t0;
    let mut t = t0;
    let mut y = y0;
    let mut k1 = f(t, &y);
    check_nan(&k1, t)?;
    let mut g_prev = events(t, &y);
    let mut armed = g_prev.map(|g| g > 0.0);
    let max_step = if opts.max_step > 0.0 { opts.max_step } else { span };
    let mut h = if opts.first_step > 0.0 { opts.first_step } else { initial_step(&y, &k1, span, opts) };
    h = h.min(max_step).min(span);
    let mut steps = 0usize;
    loop {
        steps += 1;
        if steps > opts.max_steps {
            return Err(Error::StepLimit { max_steps: opts.max_steps, at: t });
        }
        let last = t + h >= t_end;
        if last {
            h = t_end - t;
        }
        let (y_new, k7, err, dense_k) = dp_step(&mut f, t, &y, &k1, h, opts);
        if err.is_nan() {
            return Err(Error::NoSolution { what: "integration", reason: format!("NaN in the state near t = {t}") });
        }
        if err <= 1.0 {
            let t_new = if last { t_end } else { t + h };
            let step = dense(t, h, &y, &y_new, &k1, &k7, &dense_k);
            on_step(&step);
            let g_new = events(t_new, &y_new);
            if let Some((index, te)) =
                first_event(&mut events, hooks, &step, (&y, &y_new), t_new, (g_prev, g_new), &mut armed, opts)?
            {
                return Ok(Stop::Event { index, t: te, y: step.eval(te) });
            }
            if last {
                return Ok(Stop::End { t: t_end, y: y_new });
            }
            t = t_new;
            y = y_new;
            k1 = k7;
            g_prev = g_new;
            h = next_step(h, err, max_step);
        } else {
            let fac = (SAFETY * err.powf(ERROR_EXPONENT)).clamp(FAC_MIN, 1.0);
            h *= fac;
            if h.abs() < MIN_RELATIVE_STEP * span.max(t.abs()) {
                return Err(Error::StepSizeUnderflow { step: h, at: t });
            }
        }
    }
}

/// The step after an accepted step `h` with error norm `err` (≤ 1): h ×
/// 0.9 err^(−1/5), grown at most tenfold and at most to `max_step`. Where
/// the error is so small that the growth reaches a bound anyway (err ≤
/// (0.9/growth)⁵: a first step, a step capped at `max_step`), the bound is
/// taken without the power, which costs more than the rest of the step
/// control; otherwise the power decides, as it always did.
fn next_step(h: f64, err: f64, max_step: f64) -> f64 {
    let growth = FAC_MAX.min(max_step / h);
    let ratio = SAFETY / growth;
    let r2 = ratio * ratio;
    if err <= r2 * r2 * ratio {
        return if h * FAC_MAX <= max_step { h * FAC_MAX } else { max_step };
    }
    (h * (SAFETY * inverse_fifth_root(err)).clamp(FAC_MIN, FAC_MAX)).min(max_step)
}

/// x^(−1/5) for a positive finite x (the step controller's
/// err^[`ERROR_EXPONENT`]), to 2.6e-6 relative, never above it by more
/// than rounding.
///
/// Why by hand: `powf` is a general power (a logarithm and an exponential
/// with their special cases) and cost 4 % of an envelope flight's
/// instructions here, where the step controller asks for this one power at
/// nearly every step. Instead: a first guess from the bits (the bits of a
/// positive float are close to 2⁵² (log₂ x + 1023), so those of x^(−1/5) are
/// close to (6 · 1023 · 2⁵² − bits(x))/5: within 7.3 %), then Newton's method
/// on y⁻⁵ = x, y ← y (6 − x y⁵)/5, whose relative error goes e → −3e²
/// and higher powers (so from the first step on it is below the root):
/// 7.3e-2, 1.7e-2, 8e-4, 2.6e-6 in [`INVERSE_FIFTH_ROOT_STEPS`] steps.
/// Tested from 1e-300 to 1e300.
fn inverse_fifth_root(x: f64) -> f64 {
    // (6K − b)/5 as K + (K − b)/5, in signed integers (K = 1023 · 2⁵², b < 2⁶³).
    const K: i64 = 1023 << 52;
    let mut y = f64::from_bits((K + (K - x.to_bits() as i64) / 5) as u64);
    for _ in 0..INVERSE_FIFTH_ROOT_STEPS {
        let y2 = y * y;
        y *= (6.0 - x * y2 * y2 * y) * 0.2;
    }
    y
}

/// Newton steps of [`inverse_fifth_root`] (see there): three, to 2.6e-6.
///
/// Why not to the last bit (six steps): the power sets the next step's
/// length, which the error control needs only to well inside its own 10 %
/// safety factor ([`SAFETY`]); a step shorter by a few parts in 10⁶ moves an
/// envelope's landings by about 1e-11 m (the bench space's extreme EFHs by
/// 7e-11 m and 3e-11 m, its pass counts not at all). Each step is a chain of
/// five dependent multiplications, so the three dropped were about 4 % of
/// an envelope flight's time, though 0.7 % of its instructions.
const INVERSE_FIFTH_ROOT_STEPS: usize = 3;

/// [`integrate`]'s checks of its span and start: finite, and the end after the start.
fn check_span<const N: usize>(t0: f64, y0: &[f64; N], t_end: f64) -> Result<()> {
    let span = t_end - t0;
    if !span.is_finite() || y0.iter().any(|v| !v.is_finite()) {
        return Err(Error::NoSolution {
            what: "integration",
            reason: format!(
                "the span {} to {} or the initial state is not a finite number",
                crate::ranges::readable(t0),
                crate::ranges::readable(t_end)
            ),
        });
    }
    if span <= 0.0 {
        return Err(Error::NoSolution {
            what: "integration",
            reason: format!(
                "an empty span: the end {} is not after the start {}",
                crate::ranges::readable(t_end),
                crate::ranges::readable(t0)
            ),
        });
    }
    Ok(())
}

/// The earliest event in the accepted `step` (from `y0` to `y1`, ending
/// at `t_new`; the event functions are `g_prev` at its start and `g_new`
/// at its end): the first stretch between two checks in which an armed
/// component goes from positive to ≤ 0, refined by `hooks.refine` or else by
/// Brent on the dense output. The checks: the step's `event_samples + 1` or
/// [`sub_intervals`] evenly spaced sub-intervals, except inside the quiet
/// spans of `hooks.plan_checks` (whose ends are checked), and the extra
/// times it asks for. Arms every component that is positive at a check on
/// the way.
#[allow(clippy::too_many_arguments)]
#[inline(never)]
fn first_event<const N: usize, const M: usize>(
    events: &mut impl FnMut(f64, &[f64; N]) -> [f64; M],
    hooks: &mut impl EventHooks<N>,
    step: &DenseStep<N>,
    (y0, y1): (&[f64; N], &[f64; N]),
    t_new: f64,
    (g_prev, g_new): ([f64; M], [f64; M]),
    armed: &mut [bool; M],
    opts: &OdeOptions,
) -> Result<Option<(usize, f64)>> {
    let (t, h) = (step.t0, step.h);
    let mut plan = CheckPlan::default();
    // When the hook was last asked (never: NaN), which components could
    // cross then; the next extra check and quiet span of its answer.
    let (mut asked_at, mut asked_open, mut k, mut q) = (f64::NAN, [false; M], 0, 0);
    let mut all_asked = false;
    if (0..M).all(|i| armed[i] && g_prev[i] > 0.0) {
        // Every component can cross from the step's start: the hook is asked
        // there (as the loop below would), and where its answer is one quiet
        // span over the whole step (a flight high above straight snow), the
        // step's ends are its only checks.
        (asked_at, asked_open, all_asked) = (t, [true; M], true);
        hooks.plan_checks(step, &asked_open, t, (y0, y1), &mut plan);
        if plan.n_extra == 0 && plan.n_quiet == 1 && plan.quiet[0].0 <= t && plan.quiet[0].1 >= t_new {
            return crossing(events, hooks, step, (t, g_prev), (t_new, g_new), armed, opts);
        }
    }
    let n_sub = sub_intervals(h, opts);
    let dt = h / n_sub as f64;
    let grid = |j: usize| if j >= n_sub { t_new } else { t + dt * j as f64 };
    let (mut ta, mut ga) = (t, g_prev);
    // The next evenly spaced check.
    let mut j = 1;
    while ta < t_new {
        while k < plan.n_extra && plan.extra[k] <= ta {
            k += 1;
        }
        // Asked at the first check from which a crossing would count, again
        // when another component can cross, and past the last time of a full
        // answer (there may be more). A component can cross from a check
        // where it is positive (it is armed there too).
        let again = k == plan.n_extra && plan.n_extra == MAX_EXTRA_CHECKS && ta > asked_at;
        if !all_asked || again {
            let open: [bool; M] = std::array::from_fn(|i| armed[i] && ga[i] > 0.0);
            if (0..M).any(|i| open[i] && !asked_open[i]) || (again && open.contains(&true)) {
                (asked_at, asked_open) = (ta, open);
                all_asked = !asked_open.contains(&false);
                plan = CheckPlan::default();
                hooks.plan_checks(step, &open, ta, (y0, y1), &mut plan);
                (k, q) = (0, 0);
            }
        }
        while k < plan.n_extra && plan.extra[k] <= ta {
            k += 1;
        }
        while q < plan.n_quiet && plan.quiet[q].1 <= ta {
            q += 1;
        }
        while j < n_sub && grid(j) <= ta {
            j += 1;
        }
        // Inside a quiet span: on to its end; else to the next even check
        // or the start of the next quiet span; an extra check before either.
        let mut tn = match plan.quiet().get(q) {
            Some(&(a, b)) if a <= ta => b.min(t_new),
            Some(&(a, _)) => grid(j).min(a),
            None => grid(j),
        };
        if k < plan.n_extra && plan.extra[k] < tn {
            tn = plan.extra[k];
        }
        let gn = if tn >= t_new { g_new } else { events(tn, &step.eval(tn)) };
        if let Some(e) = crossing(events, hooks, step, (ta, ga), (tn, gn), armed, opts)? {
            return Ok(Some(e));
        }
        (ta, ga) = (tn, gn);
    }
    Ok(None)
}

/// The earliest event between two checks `a` and `b` (time, event
/// functions) of `step`, if an armed component crosses from positive to
/// ≤ 0 there; arms every component positive at `b`.
#[inline(always)]
fn crossing<const N: usize, const M: usize>(
    events: &mut impl FnMut(f64, &[f64; N]) -> [f64; M],
    hooks: &mut impl EventHooks<N>,
    step: &DenseStep<N>,
    (ta, ga): (f64, [f64; M]),
    (tb, gb): (f64, [f64; M]),
    armed: &mut [bool; M],
    opts: &OdeOptions,
) -> Result<Option<(usize, f64)>> {
    let mut first: Option<(usize, f64)> = None;
    for i in 0..M {
        if armed[i] && ga[i] > 0.0 && gb[i] <= 0.0 {
            let crossing = Crossing { index: i, step, times: (ta, tb), values: (ga[i], gb[i]), tol: opts.event_tol };
            let te = match hooks.refine(&crossing) {
                Some(te) => te?,
                None => brent(|tt| events(tt, &step.eval(tt))[i], ta, tb, ga[i], gb[i], opts.event_tol)?,
            };
            if first.is_none_or(|(_, tf)| te < tf) {
                first = Some((i, te));
            }
        }
        if gb[i] > 0.0 {
            armed[i] = true;
        }
    }
    Ok(first)
}

/// How many sub-intervals of a step `h` long the event functions are checked
/// over: `event_samples + 1`, more where `event_spacing` asks for it.
fn sub_intervals(h: f64, opts: &OdeOptions) -> usize {
    let by_count = opts.event_samples + 1;
    if opts.event_spacing > 0.0 {
        // A step is never longer than the span, so this is finite; the cap only
        // keeps a tiny spacing from asking for an absurd number of checks.
        let by_spacing = (h.abs() / opts.event_spacing).ceil().min(MAX_SUB_INTERVALS as f64) as usize;
        by_count.max(by_spacing)
    } else {
        by_count
    }
}

/// Most sub-intervals one step is checked over, whatever `event_spacing`.
const MAX_SUB_INTERVALS: usize = 10_000;

fn check_nan<const N: usize>(k: &[f64; N], t: f64) -> Result<()> {
    if k.iter().any(|v| v.is_nan()) {
        Err(Error::NoSolution { what: "integration", reason: format!("NaN derivative at t = {t}") })
    } else {
        Ok(())
    }
}

/// [`initial_step`]: a squared scaled norm of y or y′ below this (Hairer's
/// 1e-5 on the norm) is too small for ‖y‖/‖y′‖ to mean a time scale.
const TINY_SCALED_NORM_SQ: f64 = 1e-10;
/// [`initial_step`]'s first step, as a fraction of the span, when y or y′ is
/// too small to give a time scale (Hairer's 1e-6).
const FALLBACK_FIRST_STEP_REL: f64 = 1e-6;
/// [`initial_step`]: the first step is this fraction of the time scale
/// ‖y‖/‖y′‖, so that an explicit Euler step would change y by about 1 %.
const FIRST_STEP_FACTOR: f64 = 0.01;
/// [`initial_step`]'s bounds as fractions of the span: not so small that
/// error control needs many growth steps (×10 each) to reach a useful size,
/// not so large that the first trial step is likely rejected.
const MIN_FIRST_STEP_REL: f64 = 1e-9;
/// Upper bound of [`initial_step`]: see [`MIN_FIRST_STEP_REL`].
const MAX_FIRST_STEP_REL: f64 = 0.1;

/// Hairer's starting-step heuristic, simplified: h = 0.01·‖y‖/‖y'‖ bounded by the span.
fn initial_step<const N: usize>(y: &[f64; N], k: &[f64; N], span: f64, opts: &OdeOptions) -> f64 {
    let mut d0 = 0.0;
    let mut d1 = 0.0;
    for i in 0..N {
        let sc = opts.atol + opts.rtol * y[i].abs();
        d0 += (y[i] / sc).powi(2);
        d1 += (k[i] / sc).powi(2);
    }
    let h = if d0 < TINY_SCALED_NORM_SQ || d1 < TINY_SCALED_NORM_SQ {
        FALLBACK_FIRST_STEP_REL * span
    } else {
        FIRST_STEP_FACTOR * (d0 / d1).sqrt()
    };
    h.clamp(MIN_FIRST_STEP_REL * span, MAX_FIRST_STEP_REL * span)
}

type DenseK<const N: usize> = [[f64; N]; 4]; // k3, k4, k5, k6

fn dp_step<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &[f64; N],
    k1: &[f64; N],
    h: f64,
    opts: &OdeOptions,
) -> ([f64; N], [f64; N], f64, DenseK<N>) {
    let mut yt = [0.0; N];
    for i in 0..N {
        yt[i] = y[i] + h * A21 * k1[i];
    }
    let k2 = f(t + C2 * h, &yt);
    for i in 0..N {
        yt[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]);
    }
    let k3 = f(t + C3 * h, &yt);
    for i in 0..N {
        yt[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
    }
    let k4 = f(t + C4 * h, &yt);
    for i in 0..N {
        yt[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
    }
    let k5 = f(t + C5 * h, &yt);
    for i in 0..N {
        yt[i] = y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
    }
    let k6 = f(t + h, &yt);
    let mut y_new = [0.0; N];
    for i in 0..N {
        y_new[i] = y[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]);
    }
    let k7 = f(t + h, &y_new);
    let mut err = 0.0;
    for i in 0..N {
        let e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
        let sc = opts.atol + opts.rtol * y[i].abs().max(y_new[i].abs());
        err += (e / sc).powi(2);
    }
    err = (err / N as f64).sqrt();
    (y_new, k7, err, [k3, k4, k5, k6])
}

fn dense<const N: usize>(
    t: f64,
    h: f64,
    y: &[f64; N],
    y_new: &[f64; N],
    k1: &[f64; N],
    k7: &[f64; N],
    k: &DenseK<N>,
) -> DenseStep<N> {
    let [k3, k4, k5, k6] = k;
    let mut r = [[0.0; N]; 5];
    for i in 0..N {
        let ydiff = y_new[i] - y[i];
        let bspl = h * k1[i] - ydiff;
        r[0][i] = y[i];
        r[1][i] = ydiff;
        r[2][i] = bspl;
        r[3][i] = ydiff - h * k7[i] - bspl;
        r[4][i] = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
    }
    DenseStep { t0: t, h, r }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// How close [`inverse_fifth_root`] is to x^(−1/5), relative: its three
    /// Newton steps' 2.6e-6 at worst (over 2 × 10⁵ random x), with room.
    const INVERSE_FIFTH_ROOT_REL_TOL: f64 = 3e-6;

    #[test]
    fn the_step_controllers_power_is_the_inverse_fifth_root_from_below() {
        // y is powf's x^(−1/5) to the stated tolerance, and never above it
        // (beyond rounding): the controller's step is never the longer one.
        for i in 0..=6000 {
            let x = 10f64.powf(-300.0 + 0.1 * i as f64) * (1.0 + 0.37 * ((i * 7) % 10) as f64 / 10.0);
            let y = inverse_fifth_root(x);
            let p = x.powf(ERROR_EXPONENT);
            let rel = (y - p) / p;
            assert!(rel.abs() < INVERSE_FIFTH_ROOT_REL_TOL, "{x}: {y} vs powf {p}");
            assert!(rel < 1e-14, "{x}: {y} above powf {p}");
        }
    }

    #[test]
    fn empty_reversed_or_nan_spans_are_errors() {
        let opts = OdeOptions::default();
        let run =
            |t0: f64, t1: f64, y0: f64| integrate(|_, y: &[f64; 1]| [-y[0]], t0, [y0], t1, &opts, |_, _| [1.0], |_| {});
        for (t0, t1, y0, needle) in [
            (1.0, 1.0, 1.0, "empty span"),
            (2.0, 1.0, 1.0, "empty span"),
            (0.0, f64::NAN, 1.0, "not a finite number"),
            (0.0, f64::INFINITY, 1.0, "not a finite number"),
            (0.0, 1.0, f64::NAN, "not a finite number"),
        ] {
            let e = run(t0, t1, y0).unwrap_err();
            assert!(matches!(e, Error::NoSolution { what: "integration", .. }), "{e}");
            assert!(e.to_string().contains(needle), "{e}");
        }
    }

    #[test]
    fn exponential_decay_to_tolerance() {
        let opts = OdeOptions::default();
        let stop = integrate(|_, y: &[f64; 1]| [-y[0]], 0.0, [1.0], 5.0, &opts, |_, _| [1.0], |_| {}).unwrap();
        let Stop::End { y, .. } = stop else { panic!() };
        assert!((y[0] - (-5f64).exp()).abs() < 1e-10, "{}", y[0]);
    }

    #[test]
    fn dense_output_is_accurate_inside_steps() {
        // Harmonic oscillator: dense output of 4th order should track cos t
        // to ~1e-7 at rtol 1e-9 (dense order is one below the method's).
        let opts = OdeOptions { rtol: 1e-9, atol: 1e-12, ..Default::default() };
        let mut worst: f64 = 0.0;
        integrate(
            |_, y: &[f64; 2]| [y[1], -y[0]],
            0.0,
            [1.0, 0.0],
            10.0,
            &opts,
            |_, _| [1.0],
            |s| {
                for j in 1..10 {
                    let t = s.t0 + s.h * j as f64 / 10.0;
                    worst = worst.max((s.eval(t)[0] - t.cos()).abs());
                }
            },
        )
        .unwrap();
        assert!(worst < 1e-7, "{worst}");
    }

    #[test]
    fn event_located_precisely() {
        // Free fall from 10 m: y = 10 − g t²/2 hits 0 at t = sqrt(20/g).
        let g = 9.81;
        let opts = OdeOptions::default();
        let stop =
            integrate(|_, y: &[f64; 2]| [y[1], -g], 0.0, [10.0, 0.0], 10.0, &opts, |_, y| [y[0]], |_| {}).unwrap();
        let Stop::Event { t, y, index } = stop else { panic!("{stop:?}") };
        assert_eq!(index, 0);
        assert!((t - (20.0 / g).sqrt()).abs() < 1e-10);
        assert!(y[0].abs() < 1e-9);
    }

    /// A test hook: asks for the quiet spans `spans` and the check times
    /// `times` after `from`, only once the first event can cross when
    /// `first_only`; counts how often it is asked.
    struct Times {
        times: Vec<f64>,
        spans: Vec<(f64, f64)>,
        first_only: bool,
        asked: usize,
    }

    impl Times {
        fn new(times: &[f64]) -> Self {
            Self { times: times.to_vec(), spans: Vec::new(), first_only: false, asked: 0 }
        }
    }

    impl EventHooks<1> for Times {
        fn plan_checks(
            &mut self,
            _step: &DenseStep<1>,
            open: &[bool],
            from: f64,
            _ends: (&[f64; 1], &[f64; 1]),
            plan: &mut CheckPlan,
        ) {
            self.asked += 1;
            if self.first_only && !open[0] {
                return;
            }
            for &(a, b) in &self.spans {
                plan.add_quiet(a, b);
            }
            for &t in self.times.iter().filter(|&&t| t > from) {
                plan.add_check(t);
            }
        }
    }

    /// y' = 1 from 0 over one whole 2 s step (integrated exactly, so
    /// accepted whole), with `events` and `hooks`.
    fn one_long_step<const M: usize>(
        events: impl FnMut(f64, &[f64; 1]) -> [f64; M],
        samples: usize,
        hooks: &mut impl EventHooks<1>,
    ) -> Stop<1> {
        let opts = OdeOptions { first_step: 2.0, max_step: 2.0, event_samples: samples, ..Default::default() };
        integrate_refined(|_, _: &[f64; 1]| [1.0], 0.0, [0.0], 2.0, &opts, events, hooks, |_| {}).unwrap()
    }

    #[test]
    fn an_extra_check_finds_a_dip_between_two_checks() {
        // The step is checked at its ends alone; the event dips ≤ 0 only on
        // (0.9, 1.1). A hook that asks for a check at the dip's middle finds
        // it, at its start; without the hook the dip is missed. A hook answer
        // outside the step is ignored.
        let dip = |_: f64, y: &[f64; 1]| [(y[0] - 1.0).powi(2) - 0.01];
        let Stop::Event { t, .. } = one_long_step(dip, 0, &mut Times::new(&[1.0])) else { panic!("not found") };
        assert!((t - 0.9).abs() < 1e-11, "{t}");
        assert!(matches!(one_long_step(dip, 0, &mut NoHooks), Stop::End { .. }));
        assert!(matches!(one_long_step(dip, 0, &mut Times::new(&[7.0])), Stop::End { .. }));
    }

    #[test]
    fn a_step_with_more_extra_checks_than_an_answer_holds_gets_them_all() {
        // Six places to look in the step, the dip (≤ 0 on (1.49, 1.51)) at the
        // last: the hook answers four at a time, the earliest after `from`, and
        // is asked again past the fourth.
        let mut hooks = Times::new(&[0.2, 0.4, 0.6, 0.8, 1.0, 1.5]);
        let dip = |_: f64, y: &[f64; 1]| [(y[0] - 1.5).powi(2) - 1e-4];
        let Stop::Event { t, .. } = one_long_step(dip, 0, &mut hooks) else { panic!("the dip was not found") };
        assert!((t - 1.49).abs() < 1e-11, "{t}");
        assert_eq!(hooks.asked, 2, "asked once, and once more past the fourth");
    }

    #[test]
    fn a_quiet_span_skips_the_even_checks_but_not_its_ends_or_the_extra_checks() {
        // Checks at 0.5, 1 and 1.5 s; the event dips ≤ 0 only on (0.9, 1.1),
        // where the check at 1 s finds it. A quiet span over the whole step
        // skips that check and the dip goes unseen (the hook's promise was
        // false); one that ends at 1 s has its end checked; an extra check at
        // 1 s inside the quiet span is kept; a quiet span that does not cover
        // 1 s changes nothing. A span out of order or empty is dropped.
        let dip = |_: f64, y: &[f64; 1]| [(y[0] - 1.0).powi(2) - 0.01];
        let run = |spans: &[(f64, f64)], times: &[f64]| {
            one_long_step(dip, 3, &mut Times { spans: spans.to_vec(), ..Times::new(times) })
        };
        let found = |stop: Stop<1>| match stop {
            Stop::Event { t, .. } => (t - 0.9).abs() < 1e-11,
            Stop::End { .. } => false,
        };
        assert!(found(run(&[], &[])));
        assert!(!found(run(&[(0.0, 2.0)], &[])));
        assert!(found(run(&[(0.0, 1.0)], &[])));
        assert!(found(run(&[(0.0, 2.0)], &[1.0])));
        assert!(found(run(&[(0.0, 0.8), (1.2, 2.0)], &[])));
        assert!(found(run(&[(1.2, 2.0), (0.0, 2.0)], &[])), "the second span starts before the first ends");
        assert!(found(run(&[(1.5, 1.5)], &[])));
        let mut plan = CheckPlan::default();
        for i in 0..6 {
            plan.add_quiet(i as f64, i as f64 + 0.5);
        }
        assert_eq!(plan.quiet().len(), MAX_QUIET_SPANS);
    }

    #[test]
    fn the_hook_is_asked_again_when_another_event_can_cross() {
        // Two events, the step checked at 0.5, 1 and 1.5 s: the second is
        // positive throughout, the first below zero until after 0.25 s and then
        // dips below again only at 1.25 s. A hook that answers for the first
        // event alone, once it can cross, is asked again when it can (at the
        // 0.5 s check) and its dip is found.
        let events = |_: f64, y: &[f64; 1]| {
            let dip = y[0] < 0.25 || (y[0] - 1.25).abs() < 0.01;
            [if dip { -1.0 } else { 1.0 }, 1.0]
        };
        let mut hooks = Times { first_only: true, ..Times::new(&[1.25]) };
        let Stop::Event { index: 0, t, .. } = one_long_step(events, 3, &mut hooks) else { panic!("not found") };
        assert!(t > 1.0 && t <= 1.25, "{t}");
        assert_eq!(hooks.asked, 2, "at takeoff for the second event, at 0.5 s for the first");
    }

    #[test]
    fn the_dense_outputs_derivatives_are_the_motions() {
        // Free fall y'' = −g is integrated exactly (a quadratic), so the dense
        // output is the motion itself: its second-derivative bound is g, the
        // derivative of the velocity component −g, of the position the velocity.
        let g = 9.81;
        let mut steps = Vec::new();
        let opts = OdeOptions { first_step: 0.7, max_step: 0.7, ..Default::default() };
        integrate(|_, y: &[f64; 2]| [y[1], -g], 0.0, [0.0, 3.0], 2.0, &opts, |_, _| [1.0], |s| steps.push(*s)).unwrap();
        assert!(steps.len() >= 3);
        for s in &steps {
            assert!((s.second_derivative_bound(0) - g).abs() < 1e-9, "{}", s.second_derivative_bound(0));
            assert!(s.second_derivative_bound(1).abs() < 1e-9);
            // y″ = −g throughout; y′ = 3 − g t, from its value at the start to the end's.
            let (lo, hi) = s.second_rate_range(0);
            let (lo, hi) = (lo / (s.h * s.h), hi / (s.h * s.h));
            assert!((lo + g).abs() < 1e-9 && (hi + g).abs() < 1e-9, "{lo} {hi}");
            let (lo, hi) = s.rate_range(0);
            let (lo, hi) = (lo / s.h, hi / s.h);
            assert!((lo - (3.0 - g * s.t1())).abs() < 1e-9 && (hi - (3.0 - g * s.t0)).abs() < 1e-9, "{lo} {hi}");
            for k in 0..=4 {
                let t = s.t0 + s.h * k as f64 / 4.0;
                assert!((s.rate_at(s.theta(t), 1) / s.h + g).abs() < 1e-9);
                assert!((s.rate_at(s.theta(t), 0) / s.h - (3.0 - g * t)).abs() < 1e-9);
                assert!((s.eval_component(t, 0) - s.eval(t)[0]).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn event_spacing_finds_a_dip_inside_one_long_step() {
        // y' = 1 is integrated exactly, so a 2 s step is accepted whole. The event
        // (y − 0.5)² − 0.01 is ≤ 0 only on (0.4, 0.6): checked at the step's ends
        // alone (no interior samples) the dip is missed; with checks at most
        // 0.125 s apart it is found, at its start, to the event tolerance.
        let run = |event_spacing: f64| {
            let opts = OdeOptions { first_step: 2.0, max_step: 2.0, event_spacing, ..Default::default() };
            integrate(|_, _: &[f64; 1]| [1.0], 0.0, [0.0], 2.0, &opts, |_, y| [(y[0] - 0.5).powi(2) - 0.01], |_| {})
                .unwrap()
        };
        assert!(matches!(run(0.0), Stop::End { .. }));
        let Stop::Event { t, .. } = run(0.125) else { panic!("the dip was not found") };
        assert!((t - 0.4).abs() < 1e-11, "{t}");
        // The spacing sets the number of checks: 2 s / 0.125 s = 16 sub-intervals,
        // never fewer than event_samples + 1.
        let o = OdeOptions { event_spacing: 0.125, event_samples: 3, ..Default::default() };
        assert_eq!((sub_intervals(2.0, &o), sub_intervals(0.1, &o), sub_intervals(0.3, &o)), (16, 4, 4));
    }

    #[test]
    fn next_step_takes_the_bound_only_where_the_power_would_reach_it() {
        let by_power =
            |h: f64, err: f64, max: f64| (h * (SAFETY * err.powf(ERROR_EXPONENT)).clamp(FAC_MIN, FAC_MAX)).min(max);
        // Tiny errors: grown tenfold, or to the cap; an exact step grows tenfold too.
        assert_eq!(next_step(0.01, 1e-12, 1.0), by_power(0.01, 1e-12, 1.0));
        assert_eq!(next_step(0.5, 1e-12, 1.0), 1.0);
        assert_eq!(next_step(0.01, 0.0, 1.0), 0.1);
        // Elsewhere the power decides: across errors and steps the two agree to
        // the power's tolerance (at the threshold itself the power's error may
        // pick the bound).
        for h in [1e-3, 0.05, 0.1, 0.3, 0.7, 1.0] {
            for k in 0..200 {
                let err = 10f64.powf(-12.0 + 12.0 * k as f64 / 199.0);
                let (a, b) = (next_step(h, err, 1.0), by_power(h, err, 1.0));
                assert!((a - b).abs() <= INVERSE_FIFTH_ROOT_REL_TOL * b, "h {h} err {err}: {a} vs {b}");
            }
        }
    }

    #[test]
    fn step_limit_is_an_error() {
        let opts = OdeOptions { max_steps: 3, ..Default::default() };
        let r = integrate(|_, y: &[f64; 1]| [y[0].cos() * 100.0], 0.0, [0.0], 100.0, &opts, |_, _| [1.0], |_| {});
        assert!(matches!(r, Err(Error::StepLimit { max_steps: 3, .. })));
    }

    /// A point mass with quadratic drag η (1/m) under gravity g (m/s²): state (x, y, vₓ, v_y).
    fn drag_projectile(eta: f64, g: f64) -> impl Fn(f64, &[f64; 4]) -> [f64; 4] {
        move |_, y| {
            let v = y[2].hypot(y[3]);
            [y[2], y[3], -eta * v * y[2], -g - eta * v * y[3]]
        }
    }

    /// Classical fixed-step RK4 (order 4), written out independently of the
    /// Dormand–Prince tableau, as a reference whose order is checked below.
    fn rk4<const N: usize>(f: impl Fn(f64, &[f64; N]) -> [f64; N], y0: [f64; N], t_end: f64, steps: usize) -> [f64; N] {
        let h = t_end / steps as f64;
        let mut y = y0;
        let axpy = |y: &[f64; N], a: f64, k: &[f64; N]| -> [f64; N] { std::array::from_fn(|i| y[i] + a * k[i]) };
        for n in 0..steps {
            let t = n as f64 * h;
            let k1 = f(t, &y);
            let k2 = f(t + h / 2.0, &axpy(&y, h / 2.0, &k1));
            let k3 = f(t + h / 2.0, &axpy(&y, h / 2.0, &k2));
            let k4 = f(t + h, &axpy(&y, h, &k3));
            y = std::array::from_fn(|i| y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        }
        y
    }

    #[test]
    fn agrees_with_an_rk4_reference() {
        // A drag projectile has no closed form in 2-D: the reference is RK4,
        // first shown to converge at its order 4 on this very problem (halving
        // the step divides the error by 2⁴ = 16), then run at h = 1e-4 s,
        // where its error (≈ the 50→100-step difference × (50/20000)⁴) is far
        // below 1e-10.
        let f = drag_projectile(0.0033, 9.81);
        let y0 = [0.0, 0.0, 14.0, 5.0];
        let (y50, y100, y200) = (rk4(&f, y0, 2.0, 50), rk4(&f, y0, 2.0, 100), rk4(&f, y0, 2.0, 200));
        let reference = rk4(&f, y0, 2.0, 20_000);
        for i in 0..4 {
            let ratio = (y50[i] - y100[i]) / (y100[i] - y200[i]);
            assert!((ratio - 16.0).abs() < 1.0, "component {i}: RK4 error ratio {ratio}, expected 16 (order 4)");
            let bound = (y50[i] - y100[i]).abs() * (50.0f64 / 20_000.0).powi(4);
            assert!(bound < 1e-10, "component {i}: reference error bound {bound}");
        }
        let opts = OdeOptions { rtol: 1e-11, atol: 1e-11, ..Default::default() };
        let stop = integrate(&f, 0.0, y0, 2.0, &opts, |_, _| [1.0], |_| {}).unwrap();
        let Stop::End { y, .. } = stop else { panic!("{stop:?}") };
        for i in 0..4 {
            assert!((y[i] - reference[i]).abs() < 1e-8, "component {i}: {} vs RK4 {}", y[i], reference[i]);
        }
        // The value pinned by the earlier cross-check against ode_solvers' Dopri5.
        assert!((y[0] - 26.713_204_890_201).abs() < 1e-8, "x(2) = {}", y[0]);
    }

    #[test]
    fn drag_projectile_closed_forms() {
        // The same right-hand side where it has closed forms (η = 0.0033 1/m):
        // * straight down from rest: v = −v_t tanh(g t / v_t),
        //   y = −(v_t²/g) ln cosh(g t / v_t), v_t = sqrt(g/η);
        // * horizontal without gravity: v = v₀/(1 + η v₀ t), x = ln(1 + η v₀ t)/η.
        let (eta, g, t_end): (f64, f64, f64) = (0.0033, 9.81, 3.0);
        let opts = OdeOptions { rtol: 1e-11, atol: 1e-11, ..Default::default() };
        let vt = (g / eta).sqrt();
        let stop = integrate(drag_projectile(eta, g), 0.0, [0.0; 4], t_end, &opts, |_, _| [1.0], |_| {}).unwrap();
        let Stop::End { y, .. } = stop else { panic!("{stop:?}") };
        let tau = g * t_end / vt;
        assert!((y[3] + vt * tau.tanh()).abs() < 1e-8, "v_y = {}", y[3]);
        assert!((y[1] + vt * vt / g * tau.cosh().ln()).abs() < 1e-8, "y = {}", y[1]);
        assert_eq!(y[0], 0.0);

        let v0 = 20.0;
        let stop =
            integrate(drag_projectile(eta, 0.0), 0.0, [0.0, 0.0, v0, 0.0], t_end, &opts, |_, _| [1.0], |_| {}).unwrap();
        let Stop::End { y, .. } = stop else { panic!("{stop:?}") };
        let w = 1.0 + eta * v0 * t_end;
        assert!((y[2] - v0 / w).abs() < 1e-8, "v_x = {}", y[2]);
        assert!((y[0] - w.ln() / eta).abs() < 1e-8, "x = {}", y[0]);
    }
}
