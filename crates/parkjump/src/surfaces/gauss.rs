//! Composite Gauss–Legendre quadrature (5 points per panel).
//!
//! Written by hand: 20 lines, used for arc lengths and clothoid coordinates of
//! smooth integrands where 5-point Gauss–Legendre on panels ≤ 0.5 m is exact
//! to ~1e-13 relative; no crate is worth a dependency for this.

/// Nodes on [−1, 1].
const NODES: [f64; 5] =
    [-0.906_179_845_938_664, -0.538_469_310_105_683, 0.0, 0.538_469_310_105_683, 0.906_179_845_938_664];
/// Weights matching [`NODES`].
const WEIGHTS: [f64; 5] =
    [0.236_926_885_056_189, 0.478_628_670_499_366, 0.568_888_888_888_889, 0.478_628_670_499_366, 0.236_926_885_056_189];

/// ∫_a^b f, with panels no longer than `max_panel`.
pub(crate) fn integrate(f: impl Fn(f64) -> f64, a: f64, b: f64, max_panel: f64) -> f64 {
    if b <= a {
        return 0.0;
    }
    let n = ((b - a) / max_panel).ceil().max(1.0) as usize;
    let h = (b - a) / n as f64;
    let mut sum = 0.0;
    for i in 0..n {
        let mid = a + (i as f64 + 0.5) * h;
        for (t, w) in NODES.iter().zip(WEIGHTS) {
            sum += w * f(mid + 0.5 * h * t);
        }
    }
    sum * 0.5 * h
}

#[cfg(test)]
mod tests {
    #[test]
    fn exact_for_polynomials_and_smooth() {
        // 5-point GL is exact for degree 9.
        let v = super::integrate(|x| x.powi(9) + 3.0 * x * x, 0.0, 2.0, 10.0);
        assert!((v - (102.4 + 8.0)).abs() < 1e-11, "{v}");
        let s = super::integrate(f64::sin, 0.0, std::f64::consts::PI, 0.5);
        assert!((s - 2.0).abs() < 1e-13);
    }
}
