//! Brent's method for a bracketed scalar root, and Newton's method kept in a
//! bracket for a root whose derivative comes free with its value.
//!
//! Written by hand (≈50 lines) rather than pulling `roots` (last release 2022)
//! or `argmin` (large): it runs inside event location on every flight, where a
//! dependency's generic machinery would cost more than the root itself.

use crate::error::{Error, Result};
use crate::ranges::readable;

/// Iteration cap for [`brent`]: Brent converges superlinearly and bisects at
/// worst, so 200 iterations shrink any f64 bracket to nothing.
pub const MAX_BRENT_ITERATIONS: usize = 200;

/// Finds x in [a, b] with f(x) = 0, given f(a) and f(b) of opposite sign (or
/// one of them zero). Stops when the bracket is narrower than `x_tol`.
///
/// # Errors
/// `NoSolution` when the ends do not bracket a root, a value is NaN, or the
/// bracket has not shrunk to `x_tol` within [`MAX_BRENT_ITERATIONS`] (never
/// the last guess returned as if it had converged).
pub fn brent(mut f: impl FnMut(f64) -> f64, a: f64, b: f64, fa: f64, fb: f64, x_tol: f64) -> Result<f64> {
    if let Some(root) = check_bracket(a, b, fa, fb)? {
        return Ok(root);
    }
    let mut s = BrentState { a, b, c: a, fa, fb, fc: fa, d: b - a, e: b - a };
    for _ in 0..MAX_BRENT_ITERATIONS {
        s.keep_bracket();
        let tol = 2.0 * f64::EPSILON * s.b.abs() + 0.5 * x_tol;
        let m = 0.5 * (s.c - s.b);
        if m.abs() <= tol || s.fb == 0.0 {
            return Ok(s.b);
        }
        s.choose_step(m, tol);
        s.a = s.b;
        s.fa = s.fb;
        s.b += if s.d.abs() > tol { s.d } else { tol.copysign(m) };
        s.fb = f(s.b);
        if s.fb.is_nan() {
            return Err(Error::NoSolution {
                what: "root",
                reason: format!("the function is not a number at x = {}", readable(s.b)),
            });
        }
    }
    Err(Error::NoSolution {
        what: "root",
        reason: format!(
            "no convergence within {MAX_BRENT_ITERATIONS} iterations (bracket [{}, {}], tolerance {})",
            readable(s.b.min(s.c)),
            readable(s.b.max(s.c)),
            readable(x_tol)
        ),
    })
}

/// [`brent`]'s checks of its bracket: `Some` end that is already a root,
/// `None` when [a, b] holds a sign change to refine.
fn check_bracket(a: f64, b: f64, fa: f64, fb: f64) -> Result<Option<f64>> {
    if fa.is_nan() || fb.is_nan() {
        return Err(Error::NoSolution {
            what: "root",
            reason: format!("the function is not a number at an end of [{}, {}]", readable(a), readable(b)),
        });
    }
    if fa == 0.0 {
        return Ok(Some(a));
    }
    if fb == 0.0 {
        return Ok(Some(b));
    }
    if fa.signum() == fb.signum() {
        return Err(Error::NoSolution {
            what: "root",
            reason: format!(
                "[{}, {}] does not bracket a sign change (f = {}, {})",
                readable(a),
                readable(b),
                readable(fa),
                readable(fb)
            ),
        });
    }
    Ok(None)
}

/// Brent's iterate: `b` the best estimate, `c` the other end of the
/// bracket, `a` the previous `b`; `d` the last step and `e` the one before.
struct BrentState {
    a: f64,
    b: f64,
    c: f64,
    fa: f64,
    fb: f64,
    fc: f64,
    d: f64,
    e: f64,
}

impl BrentState {
    /// Keeps the root between `b` and `c`, with `b` the end nearer zero.
    fn keep_bracket(&mut self) {
        if self.fb.signum() == self.fc.signum() {
            self.c = self.a;
            self.fc = self.fa;
            self.d = self.b - self.a;
            self.e = self.d;
        }
        if self.fc.abs() < self.fb.abs() {
            self.a = self.b;
            self.b = self.c;
            self.c = self.a;
            self.fa = self.fb;
            self.fb = self.fc;
            self.fc = self.fa;
        }
    }

    /// Sets the step `d`: inverse quadratic (or secant) interpolation when
    /// it lands well inside the bracket and the steps are shrinking, else
    /// bisection (`m` the half bracket, `tol` the step floor).
    fn choose_step(&mut self, m: f64, tol: f64) {
        let (a, b, c, fa, fb, fc) = (self.a, self.b, self.c, self.fa, self.fb, self.fc);
        if self.e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qa = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((self.e * q).abs()) {
                self.e = self.d;
                self.d = p / q;
                return;
            }
        }
        self.d = m;
        self.e = m;
    }
}

/// Why [`bracketed_newton`] stopped without a root.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NewtonFailure {
    /// The value or its derivative was not a number at this x.
    NotANumber(f64),
    /// No convergence within the iterations; the bracket it had reached.
    NoConvergence(f64, f64),
}

/// The root in [`lo`, `hi`] of a function that is positive at `lo` and ≤ 0
/// at `hi`, to `x_tol`, by Newton's method from `start` on `f(x) = (value,
/// derivative)`, kept in the bracket: a bisection wherever a step would leave
/// it or the function is not falling there. For a root whose derivative is
/// known at no extra cost (a landing's height above the snow, a distance's
/// rate of change along a path): 2–4 evaluations where Brent's method, on
/// values alone, takes about twice as many. Returns at an exact zero, or
/// when a step or the bracket is within `x_tol`.
///
/// # Errors
/// [`NewtonFailure`]: a NaN, or no convergence in `max_iterations` (a
/// bisection halves the bracket each time, so 60 take 1 s to 1e-18 s).
pub fn bracketed_newton(
    mut f: impl FnMut(f64) -> (f64, f64),
    (mut lo, mut hi): (f64, f64),
    start: f64,
    x_tol: f64,
    max_iterations: usize,
) -> std::result::Result<f64, NewtonFailure> {
    let mut x = start;
    for _ in 0..max_iterations {
        let (v, dv) = f(x);
        if v.is_nan() || dv.is_nan() {
            return Err(NewtonFailure::NotANumber(x));
        }
        if v == 0.0 {
            return Ok(x);
        }
        if v > 0.0 {
            lo = x;
        } else {
            hi = x;
        }
        let newton = x - v / dv;
        let next = if dv < 0.0 && newton > lo && newton < hi { newton } else { 0.5 * (lo + hi) };
        if (next - x).abs() <= x_tol || hi - lo <= x_tol {
            return Ok(next);
        }
        x = next;
    }
    Err(NewtonFailure::NoConvergence(lo, hi))
}

/// Bisection steps of [`monotone_root`]'s fallback: 2⁻¹⁰⁰ of any bracket is below f64 resolution.
const BISECTION_STEPS: usize = 100;

/// The crossing of a continuous function that is known to change sign on
/// [a, b] (a monotone quantity along a computed trajectory: distance, x, a
/// decreasing vertical speed), with f(a) < 0 < f(b) or the reverse. Brent
/// first; should it fail (it cannot on finite values, but a NaN inside the
/// bracket would stop it), plain bisection on the sign of f, treating a NaN
/// value as "not yet crossed", so the answer is always a point of the
/// bracket where f was evaluated next to the sign change, never a made-up
/// value.
pub fn monotone_root(f: impl Fn(f64) -> f64, a: f64, b: f64, x_tol: f64) -> f64 {
    let (fa, fb) = (f(a), f(b));
    if let Ok(x) = brent(&f, a, b, fa, fb, x_tol) {
        return x;
    }
    // "Above" is f > 0; NaN counts as not above (not yet crossed).
    let above = |v: f64| v > 0.0;
    let above_at_a = above(fa);
    let (mut lo, mut hi) = (a, b);
    for _ in 0..BISECTION_STEPS {
        let m = 0.5 * (lo + hi);
        if (hi - lo).abs() <= x_tol || m == lo || m == hi {
            break;
        }
        let fm = f(m);
        if above(fm) == above_at_a {
            lo = m;
        } else {
            hi = m;
        }
    }
    0.5 * (lo + hi)
}

/// Golden-section iterations in [`maximize`]: 0.618⁴⁰ ≈ 4e-9 of the sampling interval.
const GOLDEN_ITERATIONS: usize = 40;

/// Largest value of `f` on [a, b]: `samples` evenly spaced evaluations, then a
/// golden-section refinement around the best one. Returns (x, f(x)). Finds the
/// global maximum when no other peak is narrower than the sample spacing;
/// exact for a maximum at an end or at a kink that falls on a sample.
///
/// # Errors
/// [`Error::NotANumberInside`] naming `what` and the x (in `unit`, e.g.
/// "s into the flight") of the first sample
/// (or refinement point) where `f` was not a number: a NaN is never skipped,
/// since the peak might be hiding behind it.
pub fn maximize(
    f: impl Fn(f64) -> f64,
    a: f64,
    b: f64,
    samples: usize,
    what: &'static str,
    unit: &'static str,
) -> Result<(f64, f64)> {
    let eval = |x: f64| {
        let v = f(x);
        if v.is_nan() {
            Err(Error::NotANumberInside { what, at: x, unit })
        } else {
            Ok(v)
        }
    };
    let n = samples.max(2);
    let (mut best_x, mut best) = (a, eval(a)?);
    for i in 1..=n {
        let x = a + (b - a) * i as f64 / n as f64;
        let v = eval(x)?;
        if v > best {
            best = v;
            best_x = x;
        }
    }
    let h = (b - a) / n as f64;
    let (mut lo, mut hi) = ((best_x - h).max(a), (best_x + h).min(b));
    let r = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..GOLDEN_ITERATIONS {
        let (c, d) = (hi - r * (hi - lo), lo + r * (hi - lo));
        if eval(c)? > eval(d)? {
            hi = d;
        } else {
            lo = c;
        }
    }
    let x = 0.5 * (lo + hi);
    let v = eval(x)?;
    Ok(if v > best { (x, v) } else { (best_x, best) })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bracketed_newton_finds_closed_form_roots_and_says_why_not() {
        // cos on [0, 3]: π/2, in a few steps from a poor start.
        let cos = |x: f64| (x.cos(), -x.sin());
        let x = bracketed_newton(cos, (0.0, 3.0), 0.1, 1e-13, 60).unwrap();
        assert!((x - std::f64::consts::FRAC_PI_2).abs() < 1e-12, "{x}");
        // A step that would leave the bracket, or a rising stretch, bisects:
        // 1 − x³ + 0.5 sin(8x) wiggles on [0, 2], root where it falls through 0.
        let wiggle = |x: f64| (1.0 - x.powi(3) + 0.5 * (8.0 * x).sin(), -3.0 * x * x + 4.0 * (8.0 * x).cos());
        let x = bracketed_newton(wiggle, (0.0, 2.0), 1.9, 1e-13, 200).unwrap();
        assert!(wiggle(x).0.abs() < 1e-10, "{x}: {}", wiggle(x).0);
        // An exact zero is returned as it is.
        assert_eq!(bracketed_newton(|x| (1.0 - x, -1.0), (0.0, 2.0), 1.0, 1e-13, 60), Ok(1.0));
        // A NaN, and too few iterations, say so.
        assert_eq!(
            bracketed_newton(|_| (f64::NAN, -1.0), (0.0, 2.0), 0.5, 1e-13, 60),
            Err(NewtonFailure::NotANumber(0.5))
        );
        let slow = bracketed_newton(|x| (1.0 - x * x * x, 0.0), (0.0, 2.0), 0.5, 1e-13, 3);
        assert!(matches!(slow, Err(NewtonFailure::NoConvergence(lo, hi)) if lo < 1.0 && hi > 1.0), "{slow:?}");
    }

    #[test]
    fn monotone_root_survives_a_nan_inside_the_bracket() {
        // x³ − 0.5 with a hole of NaN around 0.2: Brent stops, bisection finds the crossing.
        let f = |x: f64| if (0.19..0.21).contains(&x) { f64::NAN } else { x * x * x - 0.5 };
        let x = monotone_root(f, 0.0, 1.0, 1e-12);
        assert!((x - 0.5f64.cbrt()).abs() < 1e-9, "{x}");
        assert!((monotone_root(|x| x - 0.25, 0.0, 1.0, 1e-12) - 0.25).abs() < 1e-12);
    }

    #[test]
    fn a_root_that_does_not_converge_is_an_error_not_a_guess() {
        // A zero tolerance cannot be met below f64 resolution around a
        // discontinuous sign change at an irrational point within the cap.
        let mut calls = 0;
        let r = brent(
            |x| {
                calls += 1;
                if x < std::f64::consts::FRAC_1_SQRT_2 {
                    -1.0
                } else {
                    1.0
                }
            },
            0.0,
            1.0,
            -1.0,
            1.0,
            0.0,
        );
        // Either it met the (f64-resolution) tolerance or it says it did not: never silent.
        match r {
            Ok(x) => assert!((x - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15, "{x}"),
            Err(e) => assert!(e.to_string().contains("no convergence"), "{e}"),
        }
        assert!(calls <= MAX_BRENT_ITERATIONS);
        let e = brent(|x| x, 1.0, 2.0, 1.0, 2.0, 1e-9).unwrap_err().to_string();
        assert_eq!(e, "root: [1, 2] does not bracket a sign change (f = 1, 2)");
    }

    #[test]
    fn finds_roots_to_tolerance() {
        let f = |x: f64| x * x * x - 2.0 * x - 5.0; // classic, root 2.0945514815423265
        let r = brent(f, 2.0, 3.0, f(2.0), f(3.0), 1e-14).unwrap();
        assert!((r - 2.094_551_481_542_326_5).abs() < 1e-13);
        let g = |x: f64| x.cos() - x;
        let r = brent(g, 0.0, 1.0, g(0.0), g(1.0), 1e-15).unwrap();
        assert!((r - 0.739_085_133_215_160_6).abs() < 1e-14);
    }

    #[test]
    fn maximize_finds_interior_and_end_maxima() {
        let (x, v) = maximize(|x| -(x - 0.3).powi(2) + 2.0, 0.0, 1.0, 20, "test", "s").unwrap();
        assert!((x - 0.3).abs() < 1e-6 && (v - 2.0).abs() < 1e-12);
        let (x, _) = maximize(|x| x, 0.0, 1.0, 20, "test", "s").unwrap();
        assert_eq!(x, 1.0);
    }

    #[test]
    fn a_nan_sample_is_an_error_that_says_where_not_a_skipped_point() {
        // The true peak (at 0.5) sits behind a hole of NaN: skipping it would report 0.45's value.
        let f = |x: f64| if (0.48..0.52).contains(&x) { f64::NAN } else { -(x - 0.5).abs() };
        match maximize(f, 0.0, 1.0, 20, "the air height", "s into the flight") {
            Err(Error::NotANumberInside { what, at, .. }) => {
                assert_eq!(what, "the air height");
                assert!((0.48..0.52).contains(&at), "{at}");
            }
            other => panic!("{other:?}"),
        }
        // NaN only where the refinement looks (between samples 0.45 and 0.5 there is none; here it is at 0.31).
        let g = |x: f64| if (0.305..0.315).contains(&x) { f64::NAN } else { -(x - 0.31).powi(2) };
        assert!(matches!(maximize(g, 0.0, 1.0, 10, "g", "s"), Err(Error::NotANumberInside { .. })));
    }

    #[test]
    fn rejects_non_brackets() {
        let f = |x: f64| x * x + 1.0;
        assert!(brent(f, -1.0, 1.0, 2.0, 2.0, 1e-12).is_err());
    }
}
