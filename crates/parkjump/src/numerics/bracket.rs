//! Bracketing before iterating: scan an interval for the first sign change
//! of a function, then refine it (Brent, or bisection that keeps a side).
//!
//! The design searches use these instead of assuming that the ends of their
//! interval bracket a root: a function that is undefined (NaN) on part of the
//! interval, or that changes sign more than once, still gives its first root.

use super::root::brent;
use crate::error::Result;

/// A bracket [a, b] with f(a) and f(b) of opposite signs (or one of them 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bracket {
    /// Left end.
    pub a: f64,
    /// f(a).
    pub fa: f64,
    /// Right end.
    pub b: f64,
    /// f(b).
    pub fb: f64,
}

/// The first sign change of `f` from `from` toward `to` (either order), over
/// `steps` equal steps. NaN samples are skipped (a bracket is formed only
/// between two finite values, so it never straddles an undefined stretch);
/// `None` when no two consecutive finite samples change sign.
pub fn first_sign_change(f: impl Fn(f64) -> f64, from: f64, to: f64, steps: usize) -> Option<Bracket> {
    let n = steps.max(1);
    let mut prev: Option<(f64, f64)> = None;
    for i in 0..=n {
        let x = from + (to - from) * i as f64 / n as f64;
        let fx = f(x);
        if fx.is_nan() {
            prev = None;
            continue;
        }
        if let Some((px, pf)) = prev {
            if pf == 0.0 || pf.signum() != fx.signum() {
                let (a, fa, b, fb) = if px <= x { (px, pf, x, fx) } else { (x, fx, px, pf) };
                return Some(Bracket { a, fa, b, fb });
            }
        }
        prev = Some((x, fx));
    }
    None
}

/// Number of steps of length at most `step` that cover [a, b] (at least 1).
pub fn steps_of(a: f64, b: f64, step: f64) -> usize {
    ((b - a).abs() / step).ceil().clamp(1.0, MAX_SCAN_STEPS as f64) as usize
}

/// Most steps a scan takes (bounds the work of a tiny step on a long interval).
pub const MAX_SCAN_STEPS: usize = 1_000_000;

/// The first root of `f` from `from` toward `to`: [`first_sign_change`]
/// with steps of at most `step`, then Brent to `x_tol`. `Ok(None)` when there
/// is no sign change.
///
/// # Errors
/// Brent's, when `f` turns NaN inside the bracket.
pub fn first_root(f: impl Fn(f64) -> f64, from: f64, to: f64, step: f64, x_tol: f64) -> Result<Option<f64>> {
    match first_sign_change(&f, from, to, steps_of(from, to, step)) {
        Some(b) => brent(&f, b.a, b.b, b.fa, b.fb, x_tol).map(Some),
        None => Ok(None),
    }
}

/// Bisection of `bracket` down to `x_tol`, returning the end where `f` is
/// ≥ 0: for a root at the edge of where a quantity is defined or admissible,
/// the caller needs a point on the admissible side, not merely near it.
pub fn bisect_to_non_negative(f: impl Fn(f64) -> f64, bracket: Bracket, x_tol: f64) -> f64 {
    // `good` is the end where f ≥ 0, `bad` the other; halve toward the root.
    let (mut good, mut bad) = if bracket.fa >= 0.0 { (bracket.a, bracket.b) } else { (bracket.b, bracket.a) };
    while (bad - good).abs() > x_tol {
        let m = 0.5 * (good + bad);
        if f(m) >= 0.0 {
            good = m;
        } else {
            bad = m;
        }
    }
    good
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_first_root_past_an_undefined_stretch() {
        // sqrt(x − 1) − 0.5 is NaN below 1 and has one root at 1.25; cos has more.
        let f = |x: f64| (x - 1.0).sqrt() - 0.5;
        let r = first_root(f, 0.0, 3.0, 0.1, 1e-12).unwrap().unwrap();
        assert!((r - 1.25).abs() < 1e-10);
        let r = first_root(f64::cos, 0.0, 10.0, 0.5, 1e-12).unwrap().unwrap();
        assert!((r - std::f64::consts::FRAC_PI_2).abs() < 1e-10);
        // Scanning downward finds the root nearest the start: 5π/2.
        let r = first_root(f64::cos, 10.0, 0.0, 0.5, 1e-12).unwrap().unwrap();
        assert!((r - 2.5 * std::f64::consts::PI).abs() < 1e-10);
        assert_eq!(first_root(|x: f64| x * x + 1.0, -1.0, 1.0, 0.1, 1e-12).unwrap(), None);
    }

    #[test]
    fn bisection_ends_on_the_admissible_side() {
        // 1 − x² ≥ 0 up to 1 and NaN-free; the answer must not exceed 1.
        let f = |x: f64| 1.0 - x * x;
        let b = first_sign_change(f, 0.5, 2.0, 3).unwrap();
        let x = bisect_to_non_negative(f, b, 1e-13);
        assert!(f(x) >= 0.0 && (x - 1.0).abs() < 1e-12);
        // From the other side: √(x − 1) − 0 admissible from x ≥ 1.
        let g = |x: f64| if x >= 1.0 { 0.0 + (x - 1.0) } else { -1.0 };
        let b = Bracket { a: 0.0, fa: -1.0, b: 2.0, fb: 1.0 };
        let x = bisect_to_non_negative(g, b, 1e-13);
        assert!(g(x) >= 0.0 && (x - 1.0).abs() < 1e-12);
    }
}
