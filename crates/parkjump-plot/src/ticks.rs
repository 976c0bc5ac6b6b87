//! "Nice" axis ticks: steps of 1, 2 or 5 × 10^k, labelled without float noise.

/// Largest number of decimals a tick label gets, so a pathological range
/// cannot produce an absurdly long label.
const MAX_DECIMALS: i32 = 12;

/// Upper bound on the requested tick count, to bound work and output size.
const MAX_TICKS: usize = 50;

/// Tick positions for one axis, in data units.
#[derive(Debug, Clone, PartialEq)]
pub struct Ticks {
    /// Distance between neighbouring ticks (data units): 1, 2 or 5 × 10^k.
    pub step: f64,
    /// Tick positions inside the (possibly widened) range, ascending. Each is
    /// an integer multiple of `step`.
    pub values: Vec<f64>,
    /// Decimals needed to print every value exactly at this step.
    pub decimals: usize,
}

impl Ticks {
    /// The labels of [`Ticks::values`], e.g. `["0", "0.5", "1"]`.
    pub fn labels(&self) -> Vec<String> {
        self.values.iter().map(|&v| format_with_decimals(v, self.decimals)).collect()
    }
}

/// Widens a zero-width (or reversed) range so it can be drawn: `[v, v]`
/// becomes `[v - d, v + d]` with `d = 10 % of |v|`, or `d = 1` for `v = 0`.
/// Non-finite bounds give `[0, 1]`.
pub fn widen_degenerate(lo: f64, hi: f64) -> (f64, f64) {
    if !lo.is_finite() || !hi.is_finite() {
        return (0.0, 1.0);
    }
    let (lo, hi) = if lo <= hi { (lo, hi) } else { (hi, lo) };
    let scale = lo.abs().max(hi.abs());
    if hi - lo > scale * 1e-12 {
        return (lo, hi);
    }
    let d = if scale == 0.0 { 1.0 } else { scale * 0.1 };
    (lo - d, hi + d)
}

/// Ticks for the range `[lo, hi]` with a step of 1, 2 or 5 × 10^k chosen so
/// there are about `target` intervals (at most `target`, at least one
/// tick in any non-degenerate range). Ticks lie inside the range and cover it
/// to within one step at each end. A degenerate range is first widened with
/// [`widen_degenerate`].
pub fn nice_ticks(lo: f64, hi: f64, target: usize) -> Ticks {
    let (lo, hi) = widen_degenerate(lo, hi);
    let target = target.clamp(1, MAX_TICKS) as f64;
    let raw = (hi - lo) / target;
    let k = raw.log10().floor() as i32;
    let norm = raw / 10f64.powi(k);
    let (nice, k) = if norm <= 1.0 + 1e-9 {
        (1.0, k)
    } else if norm <= 2.0 + 1e-9 {
        (2.0, k)
    } else if norm <= 5.0 + 1e-9 {
        (5.0, k)
    } else {
        (1.0, k + 1)
    };
    // Multiples of step are computed as integer × nice / 10^-k for negative
    // k (division by an exact power of ten) so 3 × 0.1 is 0.3, not
    // 0.30000000000000004.
    let at = |i: f64| {
        if k < 0 {
            i * nice / 10f64.powi(-k)
        } else {
            i * nice * 10f64.powi(k)
        }
    };
    let step = at(1.0);
    let slack = 1e-9;
    let first = (lo / step - slack).ceil();
    let last = (hi / step + slack).floor();
    let mut values = Vec::new();
    let mut i = first;
    while i <= last && values.len() <= MAX_TICKS * 2 {
        let v = at(i);
        values.push(if v == 0.0 { 0.0 } else { v });
        i += 1.0;
    }
    let decimals = (-k).clamp(0, MAX_DECIMALS) as usize;
    Ticks { step, values, decimals }
}

/// Formats a tick value with exactly enough decimals for `step`
/// (e.g. step 0.5 → `"0.5"` and `"1.0"`, step 10 → `"10"`), never `"-0"`.
/// All labels of one axis thus have the same number of decimals.
pub fn format_tick(value: f64, step: f64) -> String {
    let k = if step.is_finite() && step > 0.0 {
        // Steps are 1, 2 or 5 × 10^k, so floor(log10) is k; the small bias
        // guards against 0.1 being stored as 0.09999….
        (step.log10() + 1e-9).floor() as i32
    } else {
        0
    };
    format_with_decimals(value, (-k).clamp(0, MAX_DECIMALS) as usize)
}

fn format_with_decimals(value: f64, decimals: usize) -> String {
    let s = format!("{value:.decimals$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Mantissa of a step: must be 1, 2 or 5.
    fn mantissa(step: f64) -> f64 {
        let k = (step.log10() + 1e-9).floor();
        step / 10f64.powf(k)
    }

    fn check_covering(lo: f64, hi: f64, target: usize) -> Ticks {
        let t = nice_ticks(lo, hi, target);
        let m = mantissa(t.step);
        assert!(
            [1.0, 2.0, 5.0].iter().any(|n| (m - n).abs() < 1e-9),
            "step {} for [{lo}, {hi}] is not 1, 2 or 5 × 10^k",
            t.step
        );
        let (wlo, whi) = widen_degenerate(lo, hi);
        let first = *t.values.first().expect("at least one tick");
        let last = *t.values.last().expect("at least one tick");
        let eps = t.step * 1e-6;
        assert!(first >= wlo - eps && last <= whi + eps, "ticks {:?} leave [{wlo}, {whi}]", t.values);
        assert!(first - wlo < t.step + eps, "gap below first tick in {:?}", t.values);
        assert!(whi - last < t.step + eps, "gap above last tick in {:?}", t.values);
        assert!(t.values.len() >= 2, "too few ticks {:?}", t.values);
        assert!(t.values.len() <= target + 1, "too many ticks {:?}", t.values);
        for v in &t.values {
            let q = v / t.step;
            assert!((q - q.round()).abs() < 1e-6, "{v} is not a multiple of {}", t.step);
        }
        t
    }

    #[test]
    fn unit_range() {
        let t = check_covering(0.0, 1.0, 5);
        // One number of decimals per axis, so labels line up.
        assert_eq!(t.labels(), ["0.0", "0.2", "0.4", "0.6", "0.8", "1.0"]);
    }

    #[test]
    fn mixed_sign_range() {
        let t = check_covering(-12.3, 47.8, 5);
        assert_eq!(t.step, 20.0);
        assert_eq!(t.labels(), ["0", "20", "40"]);
        let t = check_covering(-12.3, 47.8, 8);
        assert_eq!(t.labels(), ["-10", "0", "10", "20", "30", "40"]);
    }

    #[test]
    fn tiny_range() {
        let t = check_covering(1e-3, 2e-3, 5);
        assert_eq!(t.labels(), ["0.0010", "0.0012", "0.0014", "0.0016", "0.0018", "0.0020"]);
    }

    #[test]
    fn zero_width_range_is_widened() {
        let t = check_covering(5.0, 5.0, 4);
        assert!(t.values.contains(&5.0), "{:?}", t.values);
        let t = check_covering(0.0, 0.0, 4);
        assert!(t.values.contains(&0.0), "{:?}", t.values);
    }

    #[test]
    fn reversed_and_non_finite_ranges_do_not_panic() {
        check_covering(10.0, -10.0, 5);
        let t = nice_ticks(f64::NAN, 1.0, 5);
        assert!(!t.values.is_empty());
    }

    #[test]
    fn labels_have_no_float_noise() {
        let t = nice_ticks(0.0, 0.9, 9);
        assert_eq!(t.labels()[3], "0.3");
        assert_eq!(format_tick(0.30000000000000004, 0.1), "0.3");
        assert_eq!(format_tick(0.5, 0.5), "0.5");
        assert_eq!(format_tick(10.0, 10.0), "10");
        assert_eq!(format_tick(-0.0, 1.0), "0");
        assert_eq!(format_tick(-1e-17, 0.2), "0.0");
        assert_eq!(format_tick(2.0, 0.5), "2.0");
    }
}
