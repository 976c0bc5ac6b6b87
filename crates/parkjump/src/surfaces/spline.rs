//! Numerics behind [`super::measured`]: the weighted cubic smoothing spline
//! (Reinsch's algorithm), its generalised cross-validation score, and
//! Steffen's monotone slopes.
//!
//! Written by hand rather than taken from a crate: the work is one
//! pentadiagonal LDLᵀ factorisation (about 40 lines), and what the survey
//! representation needs around it is not offered together by any crate this
//! project tried (`csaps` 0.5 has no weights-per-point reweighting and no
//! GCV score): the factor is reused for the trace of the
//! influence matrix (Hutchinson & de Hoog 1985), which GCV needs, in O(n).
//!
//! Notation (Green & Silverman 1994, ch. 2): knots t₀ < … < t_{n−1},
//! hᵢ = tᵢ₊₁ − tᵢ; Q is n × (n−2) with column j touching knots j, j+1, j+2
//! with 1/hⱼ, −1/hⱼ − 1/hⱼ₊₁, 1/hⱼ₊₁; R is (n−2) × (n−2) tridiagonal with
//! (hⱼ + hⱼ₊₁)/3 on the diagonal and hⱼ₊₁/6 beside it. The spline g that
//! minimises Σ wᵢ (yᵢ − gᵢ)² + α ∫ g″² has knot second derivatives γ with
//! (R + α Qᵀ W⁻¹ Q) γ = Qᵀ y and values g = y − α W⁻¹ Q γ.

/// A fitted cubic spline in Hermite form: value and slope at each knot.
#[derive(Debug, Clone)]
pub(crate) struct Fit {
    /// Values gᵢ at the knots.
    pub values: Vec<f64>,
    /// Slopes g′ᵢ at the knots.
    pub slopes: Vec<f64>,
    /// tr(I − H) (the residual degrees of freedom), when asked for.
    pub residual_dof: Option<f64>,
}

/// The spline's band: Qᵀ W⁻¹ Q (pentadiagonal: diagonal and two
/// super-diagonals) for knots `x` and weights `w`.
fn qtwq(x: &[f64], w: &[f64]) -> [Vec<f64>; 3] {
    let n = x.len();
    let m = n - 2;
    let h = |i: usize| x[i + 1] - x[i];
    let abc = |j: usize| (1.0 / h(j), -1.0 / h(j) - 1.0 / h(j + 1), 1.0 / h(j + 1));
    let mut b0 = vec![0.0; m];
    let mut b1 = vec![0.0; m];
    let mut b2 = vec![0.0; m];
    for j in 0..m {
        let (a, b, c) = abc(j);
        b0[j] = a * a / w[j] + b * b / w[j + 1] + c * c / w[j + 2];
        if j + 1 < m {
            let (a1, b1n, _) = abc(j + 1);
            b1[j] = b * a1 / w[j + 1] + c * b1n / w[j + 2];
        }
        if j + 2 < m {
            let (a2, _, _) = abc(j + 2);
            b2[j] = c * a2 / w[j + 2];
        }
    }
    [b0, b1, b2]
}

/// Weighted smoothing spline through (x, y) with weights `w` (> 0) and
/// penalty `alpha` (≥ 0; 0 interpolates). `x` strictly increasing, n ≥ 2.
/// With `trace`, also tr(I − H) for GCV. Returns `None` when the
/// factorisation breaks down (a non-positive pivot: values far too large or
/// knots far too close for f64).
pub(crate) fn smoothing_spline(x: &[f64], y: &[f64], w: &[f64], alpha: f64, trace: bool) -> Option<Fit> {
    let n = x.len();
    if n == 2 {
        let s = (y[1] - y[0]) / (x[1] - x[0]);
        return Some(Fit { values: y.to_vec(), slopes: vec![s, s], residual_dof: trace.then_some(0.0) });
    }
    let m = n - 2;
    let h = |i: usize| x[i + 1] - x[i];
    let band = qtwq(x, w);
    let ldl = Ldl::factor(x, &band, alpha)?;
    // Qᵀ y, then the inner knots' second derivatives.
    let qty = (0..m).map(|j| (y[j + 1] - y[j]) / h(j) - (y[j + 2] - y[j + 1]) / h(j + 1)).map(|v| -v).collect();
    let gamma_inner = ldl.solve(qty);
    // Second derivatives at all knots (natural ends).
    let mut gamma = vec![0.0; n];
    gamma[1..=m].copy_from_slice(&gamma_inner);
    let values = smoothed_values(x, y, w, alpha, &gamma_inner);
    let slopes = knot_slopes(x, &values, &gamma);
    if !values.iter().chain(&slopes).all(|v| v.is_finite()) {
        return None;
    }
    let residual_dof = trace.then(|| ldl.residual_dof(alpha, &band));
    Some(Fit { values, slopes, residual_dof })
}

/// A = R + α B factorised as L D Lᵀ, L unit lower with sub-diagonals `e`, `f`.
struct Ldl {
    d: Vec<f64>,
    e: Vec<f64>,
    f: Vec<f64>,
}

impl Ldl {
    /// Factorises R + α `band` for knots `x`; `None` at a non-positive pivot.
    fn factor(x: &[f64], band: &[Vec<f64>; 3], alpha: f64) -> Option<Self> {
        let [b0, b1, b2] = band;
        let m = x.len() - 2;
        let h = |i: usize| x[i + 1] - x[i];
        let mut d = vec![0.0; m];
        let mut e = vec![0.0; m];
        let mut f = vec![0.0; m];
        for j in 0..m {
            let a0 = (h(j) + h(j + 1)) / 3.0 + alpha * b0[j];
            let a1 = if j + 1 < m { h(j + 1) / 6.0 + alpha * b1[j] } else { 0.0 };
            let a2 = if j + 2 < m { alpha * b2[j] } else { 0.0 };
            let mut dj = a0;
            if j >= 1 {
                dj -= e[j - 1] * e[j - 1] * d[j - 1];
            }
            if j >= 2 {
                dj -= f[j - 2] * f[j - 2] * d[j - 2];
            }
            if !(dj.is_finite() && dj > 0.0) {
                return None;
            }
            d[j] = dj;
            let mut ej = a1;
            if j >= 1 {
                ej -= f[j - 1] * e[j - 1] * d[j - 1];
            }
            e[j] = ej / dj;
            f[j] = a2 / dj;
        }
        Some(Self { d, e, f })
    }

    /// A⁻¹ `z`: forward substitution, diagonal, back substitution.
    fn solve(&self, mut z: Vec<f64>) -> Vec<f64> {
        let (d, e, f) = (&self.d, &self.e, &self.f);
        let m = d.len();
        for j in 0..m {
            if j >= 1 {
                z[j] -= e[j - 1] * z[j - 1];
            }
            if j >= 2 {
                z[j] -= f[j - 2] * z[j - 2];
            }
        }
        for j in 0..m {
            z[j] /= d[j];
        }
        for j in (0..m).rev() {
            if j + 1 < m {
                z[j] -= e[j] * z[j + 1];
            }
            if j + 2 < m {
                z[j] -= f[j] * z[j + 2];
            }
        }
        z
    }

    /// tr(I − H) = α tr(A⁻¹ B) = α Σ over the band of Σ ∘ B, with the band
    /// Σ of A⁻¹ from Takahashi's recurrences on L D Lᵀ.
    fn residual_dof(&self, alpha: f64, band: &[Vec<f64>; 3]) -> f64 {
        let (d, e, f) = (&self.d, &self.e, &self.f);
        let [b0, b1, b2] = band;
        let m = d.len();
        let (mut s0, mut s1, mut s2) = (vec![0.0; m + 2], vec![0.0; m + 2], vec![0.0; m + 2]);
        for j in (0..m).rev() {
            s2[j] = -e[j] * s1[j + 1] - f[j] * s0[j + 2];
            s1[j] = -e[j] * s0[j + 1] - f[j] * s1[j + 1];
            s0[j] = 1.0 / d[j] - e[j] * s1[j] - f[j] * s2[j];
        }
        alpha * (0..m).map(|j| s0[j] * b0[j] + 2.0 * s1[j] * b1[j] + 2.0 * s2[j] * b2[j]).sum::<f64>()
    }
}

/// The spline's knot values g = y − α W⁻¹ Q γ (`gamma_inner`: γ at the inner knots).
fn smoothed_values(x: &[f64], y: &[f64], w: &[f64], alpha: f64, gamma_inner: &[f64]) -> Vec<f64> {
    let m = gamma_inner.len();
    let h = |i: usize| x[i + 1] - x[i];
    let mut values = y.to_vec();
    if alpha > 0.0 {
        for (i, v) in values.iter_mut().enumerate() {
            let mut qg = 0.0;
            if i >= 2 {
                qg += gamma_inner[i - 2] / h(i - 1);
            }
            if i >= 1 && i - 1 < m {
                qg += gamma_inner[i - 1] * (-1.0 / h(i - 1) - 1.0 / h(i));
            }
            if i < m {
                qg += gamma_inner[i] / h(i);
            }
            *v -= alpha * qg / w[i];
        }
    }
    values
}

/// The cubic's slopes at the knots from its values and second derivatives `gamma`.
fn knot_slopes(x: &[f64], values: &[f64], gamma: &[f64]) -> Vec<f64> {
    let n = x.len();
    let h = |i: usize| x[i + 1] - x[i];
    let mut slopes = vec![0.0; n];
    for i in 0..n - 1 {
        slopes[i] = (values[i + 1] - values[i]) / h(i) - h(i) * (2.0 * gamma[i] + gamma[i + 1]) / 6.0;
    }
    slopes[n - 1] = (values[n - 1] - values[n - 2]) / h(n - 2) + h(n - 2) * (gamma[n - 2] + 2.0 * gamma[n - 1]) / 6.0;
    slopes
}

/// Steffen's (1990) monotone slopes for the values `y` at knots `x`: the
/// cubic Hermite interpolant with these slopes is monotone on every interval
/// and has its extrema only at knots (no overshoot); n ≥ 2.
pub(crate) fn steffen_slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let s = |i: usize| (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
    if n == 2 {
        return vec![s(0), s(0)];
    }
    let sign = |v: f64| {
        if v > 0.0 {
            1.0
        } else if v < 0.0 {
            -1.0
        } else {
            0.0
        }
    };
    let mut m = vec![0.0; n];
    for i in 1..n - 1 {
        let (h0, h1) = (x[i] - x[i - 1], x[i + 1] - x[i]);
        let (s0, s1) = (s(i - 1), s(i));
        let p = (s0 * h1 + s1 * h0) / (h0 + h1);
        m[i] = (sign(s0) + sign(s1)) * s0.abs().min(s1.abs()).min(0.5 * p.abs());
    }
    let end = |s0: f64, s1: f64, h0: f64, h1: f64| {
        let p = s0 * (1.0 + h0 / (h0 + h1)) - s1 * h0 / (h0 + h1);
        if p * s0 <= 0.0 {
            0.0
        } else if p.abs() > 2.0 * s0.abs() {
            2.0 * s0
        } else {
            p
        }
    };
    m[0] = end(s(0), s(1), x[1] - x[0], x[2] - x[1]);
    m[n - 1] = end(s(n - 2), s(n - 3), x[n - 1] - x[n - 2], x[n - 2] - x[n - 3]);
    m
}

/// Value, first and second derivative of the cubic Hermite on [x0, x0 + h]
/// with values f0, f1 and slopes d0, d1, at x0 + t h.
pub(crate) fn hermite(t: f64, h: f64, f0: f64, d0: f64, f1: f64, d1: f64) -> (f64, f64, f64) {
    let df = f1 - f0;
    let (m0, m1) = (h * d0, h * d1);
    let c2 = 3.0 * df - 2.0 * m0 - m1;
    let c3 = m0 + m1 - 2.0 * df;
    let y = f0 + t * (m0 + t * (c2 + t * c3));
    let dy = (m0 + t * (2.0 * c2 + 3.0 * t * c3)) / h;
    let d2y = (2.0 * c2 + 6.0 * t * c3) / (h * h);
    (y, dy, d2y)
}

/// [`overshoot`]: the quadratic p′ whose leading coefficient is below this
/// fraction of the others' is linear (a few ulps: dividing by it would only
/// amplify rounding).
const QUADRATIC_DEGENERATE_REL: f64 = 1e-14;

/// How far the cubic Hermite on one interval goes beyond the range of its
/// end values (0 when it stays within it).
pub(crate) fn overshoot(h: f64, f0: f64, d0: f64, f1: f64, d1: f64) -> f64 {
    let df = f1 - f0;
    let (m0, m1) = (h * d0, h * d1);
    let c2 = 3.0 * df - 2.0 * m0 - m1;
    let c3 = m0 + m1 - 2.0 * df;
    // p′(t) = m0 + 2 c2 t + 3 c3 t².
    let (a, b, c) = (3.0 * c3, 2.0 * c2, m0);
    let mut ts = [f64::NAN; 2];
    if a.abs() <= QUADRATIC_DEGENERATE_REL * (b.abs() + c.abs()) {
        if b != 0.0 {
            ts[0] = -c / b;
        }
    } else {
        let disc = b * b - 4.0 * a * c;
        if disc >= 0.0 {
            let q = -0.5 * (b + b.signum() * disc.sqrt());
            ts[0] = q / a;
            if q != 0.0 {
                ts[1] = c / q;
            }
        }
    }
    let (lo, hi) = (f0.min(f1), f0.max(f1));
    ts.iter()
        .filter(|t| **t > 0.0 && **t < 1.0)
        .map(|&t| {
            let y = f0 + t * (m0 + t * (c2 + t * c3));
            (y - hi).max(lo - y).max(0.0)
        })
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolating_spline_reproduces_a_cubic_with_natural_ends() {
        // α = 0 interpolates; on a straight line the natural spline is the
        // line (γ = 0), exactly to rounding.
        let x = [0.0, 0.7, 1.1, 2.5, 4.0, 4.2];
        let y: Vec<f64> = x.iter().map(|v| 3.0 - 0.4 * v).collect();
        let fit = smoothing_spline(&x, &y, &[1.0; 6], 0.0, true).unwrap();
        for (i, v) in fit.values.iter().enumerate() {
            assert!((v - y[i]).abs() < 1e-12);
            assert!((fit.slopes[i] + 0.4).abs() < 1e-12);
        }
        assert!(fit.residual_dof.unwrap().abs() < 1e-12);
    }

    #[test]
    fn huge_penalty_gives_the_least_squares_line_and_two_dof() {
        // α → ∞ leaves the weighted least-squares line; tr(H) → 2.
        let x: Vec<f64> = (0..20).map(|i| i as f64 * 0.5).collect();
        let y: Vec<f64> = x.iter().map(|v| (v * 1.3).sin()).collect();
        let w = vec![1.0; 20];
        let fit = smoothing_spline(&x, &y, &w, 1e7, true).unwrap();
        let n = 20.0;
        let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
        let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - mx) * (b - my)).sum();
        let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
        let slope = sxy / sxx;
        for (i, v) in fit.values.iter().enumerate() {
            assert!((v - (my + slope * (x[i] - mx))).abs() < 1e-4, "{i}");
        }
        assert!((fit.residual_dof.unwrap() - 18.0).abs() < 1e-3, "{:?}", fit.residual_dof);
    }

    #[test]
    fn trace_matches_a_brute_force_influence_matrix() {
        // tr(I − H) from the band of A⁻¹ against the influence matrix built
        // column by column (fit of each unit vector): equal to rounding.
        let x = [0.0, 0.3, 0.9, 1.0, 1.8, 2.6, 3.1, 4.0];
        let w = [1.0, 2.0, 1.0, 0.5, 1.0, 3.0, 1.0, 1.0];
        let alpha = 0.37;
        let fit = smoothing_spline(&x, &[0.0; 8], &w, alpha, true).unwrap();
        let mut tr_h = 0.0;
        for k in 0..8 {
            let mut e = [0.0; 8];
            e[k] = 1.0;
            tr_h += smoothing_spline(&x, &e, &w, alpha, false).unwrap().values[k];
        }
        assert!((fit.residual_dof.unwrap() - (8.0 - tr_h)).abs() < 1e-10, "{:?} vs {}", fit.residual_dof, 8.0 - tr_h);
    }

    #[test]
    fn steffen_never_overshoots() {
        let x = [0.0, 1.0, 1.5, 7.0, 8.0, 20.0];
        let y = [0.0, -0.1, -0.1, -3.0, -3.6, -4.0];
        let m = steffen_slopes(&x, &y);
        for i in 0..5 {
            assert_eq!(overshoot(x[i + 1] - x[i], y[i], m[i], y[i + 1], m[i + 1]), 0.0, "interval {i}");
        }
        // A flat pair gives zero slopes at both of its knots.
        assert_eq!((m[1], m[2]), (0.0, 0.0));
    }

    #[test]
    fn overshoot_of_a_bulging_cubic() {
        // f0 = f1 = 0 with slopes +1, −1 on h = 1: p = t − t², peak 1/4.
        assert!((overshoot(1.0, 0.0, 1.0, 0.0, -1.0) - 0.25).abs() < 1e-12);
        assert_eq!(overshoot(1.0, 0.0, 1.0, 1.0, 1.0), 0.0);
    }
}
