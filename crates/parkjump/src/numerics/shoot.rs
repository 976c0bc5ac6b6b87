//! Shooting: the parameter p (a takeoff speed) whose trial (a flight) hits a
//! target, for a miss m(p) that increases with p (a faster takeoff lands
//! farther or passes higher). The one solver behind every "find the takeoff
//! speed that lands here" of the library: the EFH analysis with drag
//! ([`crate::analysis::landing`]) and the constant-EFH surface with drag
//! ([`crate::design::drag_surface`]).
//!
//! A safeguarded secant, written by hand because each trial is a whole flight
//! and the callers start within micrometres of the answer: a general root
//! finder would spend flights bracketing what a secant step from a good
//! guess and slope hits at once. The iteration keeps the best known
//! parameters on either side of the root (`lo`: miss < 0, `hi`: miss > 0, or
//! a trial so far beyond that it gives no number, [`Trial::Beyond`]). Each
//! step is a secant step (Newton with the caller's slope at first); a step
//! that is not finite or leaves the bracket bisects it once both sides are
//! known, and otherwise grows or shrinks the parameter by
//! [`ShootOptions::growth`]; unbracketed secant steps change it by at most
//! [`ShootOptions::max_step_factor`]. Every shooting ends: on a trial the
//! caller accepts, at a bound of the parameter, when the bracket collapses
//! with the miss still large (the miss jumps there), or at the trial budget.

/// Limits of a shooting; each caller documents its values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShootOptions {
    /// Smallest parameter tried.
    pub min: f64,
    /// Largest parameter tried.
    pub max: f64,
    /// Most trials, the first included.
    pub max_trials: usize,
    /// Factor by which an unbracketed step grows or shrinks the parameter
    /// when the secant step is unusable (> 1).
    pub growth: f64,
    /// An unbracketed secant step changes the parameter by at most this factor (> 1).
    pub max_step_factor: f64,
    /// A bracket narrower than this (in the parameter's unit) with no
    /// accepted trial means the miss jumps across zero there.
    pub collapse: f64,
}

/// What one trial gave.
#[derive(Debug, Clone, PartialEq)]
pub enum Trial<T> {
    /// The signed miss (positive: past the target) and what the trial produced.
    Miss(f64, T),
    /// So far past the target that there is no number (counts as a positive miss).
    Beyond,
}

/// Where to start: a parameter and, if known, the slope dm/dp there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Start {
    /// First parameter tried (clamped to the bounds).
    pub param: f64,
    /// dm/dp at the answer, if the caller knows it (from neighbouring solves);
    /// `None` lets [`shoot`] use its `rough_slope` for the first step.
    pub slope: Option<f64>,
}

/// An accepted trial.
#[derive(Debug, Clone, PartialEq)]
pub struct Hit<T> {
    /// Its parameter.
    pub param: f64,
    /// Its miss.
    pub miss: f64,
    /// What it produced.
    pub value: T,
    /// The latest slope dm/dp: the caller's or a secant's (`None` if neither
    /// was available yet).
    pub slope: Option<f64>,
    /// Trials taken.
    pub trials: usize,
}

/// Why a shooting ended without an accepted trial.
#[derive(Debug, Clone, PartialEq)]
pub enum Missed<E> {
    /// A trial failed; its error.
    Trial(E),
    /// Even the largest parameter falls short (its miss, < 0).
    AtMax {
        /// Miss of the trial at [`ShootOptions::max`].
        miss: f64,
    },
    /// Even the smallest parameter overshoots (its miss, > 0, or +∞ for [`Trial::Beyond`]).
    AtMin {
        /// Miss of the trial at [`ShootOptions::min`].
        miss: f64,
    },
    /// The bracket collapsed below [`ShootOptions::collapse`] without an
    /// accepted trial: the miss jumps across zero near `param`.
    Jump {
        /// Where.
        param: f64,
        /// The smallest miss seen (NaN if none was finite).
        best_miss: f64,
        /// Trials taken.
        trials: usize,
    },
    /// [`ShootOptions::max_trials`] reached.
    Budget {
        /// The last parameter tried.
        param: f64,
        /// The smallest miss seen (NaN if none was finite).
        best_miss: f64,
        /// Trials taken.
        trials: usize,
    },
}

/// The bracket and the latest trial of a shooting.
struct State {
    /// Largest parameter known to fall short (miss < 0).
    lo: Option<f64>,
    /// Smallest parameter known to overshoot (miss > 0 or beyond).
    hi: Option<f64>,
    /// The latest trial (parameter, miss; +∞ beyond).
    at: (f64, f64),
    /// dm/dp: the caller's, then from secants.
    slope: Option<f64>,
    /// Smallest |miss| seen, signed (NaN if none).
    best_miss: f64,
    trials: usize,
}

impl State {
    fn note(&mut self, p: f64, miss: f64) {
        if let Some((p0, m0)) = Some(self.at).filter(|_| self.trials > 1) {
            let s = (miss - m0) / (p - p0);
            if s.is_finite() && s > 0.0 {
                self.slope = Some(s);
            }
        }
        if miss < 0.0 {
            self.lo = Some(self.lo.map_or(p, |l| l.max(p)));
        } else {
            self.hi = Some(self.hi.map_or(p, |h| h.min(p)));
        }
        if miss.is_finite() && (self.best_miss.is_nan() || miss.abs() < self.best_miss.abs()) {
            self.best_miss = miss;
        }
        self.at = (p, miss);
    }

    /// The next parameter, or why there is none.
    fn next<E>(&self, rough_slope: &impl Fn(f64, f64) -> f64, o: &ShootOptions) -> Result<f64, Missed<E>> {
        let (p, m) = self.at;
        let (a, b) = (self.lo.unwrap_or(o.min), self.hi.unwrap_or(o.max));
        let slope = self.slope.unwrap_or_else(|| rough_slope(p, m));
        let secant = p - m / slope;
        let bracketed = self.lo.is_some() && self.hi.is_some();
        let mut q = if slope > 0.0 && secant.is_finite() && secant > a && secant < b {
            if bracketed {
                secant
            } else {
                secant.clamp(p / o.max_step_factor, p * o.max_step_factor)
            }
        } else if bracketed {
            0.5 * (a + b)
        } else if m < 0.0 {
            a * o.growth
        } else {
            b / o.growth
        };
        q = q.clamp(o.min, o.max);
        if q == p || (bracketed && b - a <= o.collapse) {
            return Err(if bracketed {
                Missed::Jump { param: p, best_miss: self.best_miss, trials: self.trials }
            } else if m < 0.0 {
                Missed::AtMax { miss: m }
            } else {
                Missed::AtMin { miss: m }
            });
        }
        Ok(q)
    }
}

/// Shoots for the parameter whose trial the caller accepts, from `start`.
///
/// `trial(p)` flies the trial at p; `accept(miss, slope)` says whether a
/// trial with that (finite) miss is good enough, given the current slope
/// dm/dp if one is known; `rough_slope(p, miss)` estimates dm/dp at a trial
/// when neither the caller nor a secant has given one (used only to aim the
/// next step).
///
/// # Errors
/// [`Missed`]: a trial's error, a bound reached, a jump or the budget.
pub fn shoot<T, E>(
    mut trial: impl FnMut(f64) -> Result<Trial<T>, E>,
    start: Start,
    accept: impl Fn(f64, Option<f64>) -> bool,
    rough_slope: impl Fn(f64, f64) -> f64,
    o: &ShootOptions,
) -> Result<Hit<T>, Missed<E>> {
    let mut p = start.param.clamp(o.min, o.max);
    let mut st = State { lo: None, hi: None, at: (p, f64::NAN), slope: start.slope, best_miss: f64::NAN, trials: 0 };
    loop {
        if st.trials >= o.max_trials {
            return Err(Missed::Budget { param: p, best_miss: st.best_miss, trials: st.trials });
        }
        st.trials += 1;
        match trial(p).map_err(Missed::Trial)? {
            Trial::Miss(miss, value) => {
                st.note(p, miss);
                if accept(miss, st.slope) {
                    return Ok(Hit { param: p, miss, value, slope: st.slope, trials: st.trials });
                }
            }
            Trial::Beyond => st.note(p, f64::INFINITY),
        }
        p = st.next(&rough_slope, o)?;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn opts() -> ShootOptions {
        ShootOptions { min: 1e-3, max: 40.0, max_trials: 60, growth: 1.15, max_step_factor: 2.0, collapse: 1e-12 }
    }

    /// A parabola's range x = v² sin 2θ / g at θ = 45°: the speed landing at 30 m.
    #[test]
    fn finds_the_speed_of_a_closed_form_range() {
        let range = |v: f64| v * v / 9.81;
        let r = shoot(
            |v| Ok::<_, ()>(Trial::Miss(range(v) - 30.0, v)),
            Start { param: 5.0, slope: None },
            |m, _| m.abs() < 1e-10,
            |v, m| 2.0 * (30.0 + m) / v,
            &opts(),
        )
        .unwrap();
        assert!((r.param - (30.0f64 * 9.81).sqrt()).abs() < 1e-9, "{r:?}");
        assert!(r.trials < 12, "{} trials", r.trials);
        // Started at the answer with its slope: one trial.
        let v = (30.0f64 * 9.81).sqrt();
        let r = shoot(
            |v| Ok::<_, ()>(Trial::Miss(range(v) - 30.0, ())),
            Start { param: v, slope: Some(2.0 * v / 9.81) },
            |m, _| m.abs() < 1e-9,
            |_, _| f64::NAN,
            &opts(),
        )
        .unwrap();
        assert_eq!(r.trials, 1);
    }

    #[test]
    fn beyond_trials_and_bounds_and_jumps_end_the_shooting() {
        // Past 20 the trial gives no number: the root at 10 is still found.
        let f = |v: f64| if v > 20.0 { Trial::Beyond } else { Trial::Miss(v - 10.0, ()) };
        let r = shoot(
            |v| Ok::<_, ()>(f(v)),
            Start { param: 39.0, slope: None },
            |m, _| m.abs() < 1e-12,
            |_, _| 1.0,
            &opts(),
        );
        assert!((r.unwrap().param - 10.0).abs() < 1e-12);
        // Out of reach above and below.
        let short = shoot(
            |v| Ok::<_, ()>(Trial::Miss(v - 100.0, ())),
            Start { param: 5.0, slope: None },
            |m, _| m.abs() < 1e-9,
            |_, _| 1.0,
            &opts(),
        );
        assert!(matches!(short, Err(Missed::AtMax { miss }) if miss == -60.0), "{short:?}");
        let long = shoot(
            |v| Ok::<_, ()>(Trial::Miss(v + 1.0, ())),
            Start { param: 0.002, slope: None },
            |m, _| m.abs() < 1e-9,
            |_, _| 1.0,
            &opts(),
        );
        assert!(matches!(long, Err(Missed::AtMin { .. })), "{long:?}");
        // A step in the miss: the bracket collapses onto it.
        let step = shoot(
            |v| Ok::<_, ()>(Trial::Miss(if v < 7.0 { -1.0 } else { 1.0 }, ())),
            Start { param: 5.0, slope: None },
            |m, _| m.abs() < 1e-9,
            |_, _| 1.0,
            &opts(),
        );
        assert!(matches!(step, Err(Missed::Jump { param, .. }) if (param - 7.0).abs() < 1e-9), "{step:?}");
        // The budget, and a failing trial.
        let few = ShootOptions { max_trials: 3, ..opts() };
        let slow = shoot(
            |v| Ok::<_, ()>(Trial::Miss(v.powi(9) - 1e9, ())),
            Start { param: 1.0, slope: None },
            |m, _| m.abs() < 1e-9,
            |_, _| 1e-9,
            &few,
        );
        assert!(matches!(slow, Err(Missed::Budget { trials: 3, .. })), "{slow:?}");
        let failed =
            shoot(|_| Err::<Trial<()>, _>("boom"), Start { param: 1.0, slope: None }, |_, _| true, |_, _| 1.0, &opts());
        assert_eq!(failed, Err(Missed::Trial("boom")));
    }
}
