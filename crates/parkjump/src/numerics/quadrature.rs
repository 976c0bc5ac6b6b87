//! Quadrature: composite Gauss–Legendre (5 points per panel) for smooth
//! integrands, composite Simpson for integrands with kinks.
//!
//! Written by hand: 20 lines each. Gauss–Legendre is used for arc lengths and
//! clothoid coordinates of smooth integrands, where 5 points on panels ≤ 0.5 m
//! are exact to ~1e-13 relative; Simpson on fine fixed panels for snow depths,
//! whose integrands have kinks where one surface meets another. No crate is
//! worth a dependency for this.

/// Nodes on [−1, 1].
const NODES: [f64; 5] =
    [-0.906_179_845_938_664, -0.538_469_310_105_683, 0.0, 0.538_469_310_105_683, 0.906_179_845_938_664];
/// Weights matching [`NODES`].
const WEIGHTS: [f64; 5] =
    [0.236_926_885_056_189, 0.478_628_670_499_366, 0.568_888_888_888_889, 0.478_628_670_499_366, 0.236_926_885_056_189];

/// ∫_a^b f, with panels no longer than `max_panel`.
pub(crate) fn gauss_legendre(f: impl Fn(f64) -> f64, a: f64, b: f64, max_panel: f64) -> f64 {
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

/// Simpson panels per unit of x: 1 cm panels resolve the kinks of snow-depth
/// integrands (where one surface meets another) to well under a litre per metre.
const SIMPSON_PANELS_PER_UNIT: f64 = 100.0;
/// Cap on Simpson panels, so a huge span cannot allocate time without bound
/// (2·10⁶ panels is 20 km at 1 cm).
const SIMPSON_MAX_PANELS: usize = 2_000_000;

/// The panels of [`simpson`] on [a, b]: 1 cm wide or narrower, an even
/// number n (at least 2, at most [`SIMPSON_MAX_PANELS`]) of width h, and
/// node i's x (a + i h; b itself for the last); `None` when b ≤ a.
fn simpson_panels(a: f64, b: f64) -> Option<(usize, f64, impl Fn(usize) -> f64)> {
    if b <= a {
        return None;
    }
    let n = (((b - a) * SIMPSON_PANELS_PER_UNIT).ceil() as usize).clamp(2, SIMPSON_MAX_PANELS);
    let n = n + n % 2;
    let h = (b - a) / n as f64;
    Some((n, h, move |i: usize| if i == n { b } else { a + h * i as f64 }))
}

/// The composite Simpson sums of two integrands from their values at nodes
/// 0..=n (`value(i)`), panels of width h: ends first, then the weights 4, 2,
/// 4, …, in node order (one order, so every caller gets the same bits).
fn simpson_sums(n: usize, h: f64, mut value: impl FnMut(usize) -> (f64, f64)) -> (f64, f64) {
    let (fa, fb) = (value(0), value(n));
    let (mut s0, mut s1) = (fa.0 + fb.0, fa.1 + fb.1);
    for i in 1..n {
        let w = if i % 2 == 1 { 4.0 } else { 2.0 };
        let v = value(i);
        s0 += v.0 * w;
        s1 += v.1 * w;
    }
    (s0 * h / 3.0, s1 * h / 3.0)
}

/// Composite Simpson of `f` over [a, b] with 1 cm panels (at least 2, at most
/// [`SIMPSON_MAX_PANELS`]); 0 when b ≤ a.
pub(crate) fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    simpson_pair(|x| (f(x), 0.0), a, b).0
}

/// [`simpson`] of two integrands that share their costly part, each node
/// evaluated once: `f(x)` returns both values (the snow depth and depth ×
/// width). The same panels and the same arithmetic as two calls of
/// [`simpson`], so the same bits, for half the evaluations.
pub(crate) fn simpson_pair(f: impl Fn(f64) -> (f64, f64), a: f64, b: f64) -> (f64, f64) {
    simpson_panels(a, b).map_or((0.0, 0.0), |(n, h, node)| simpson_sums(n, h, |i| f(node(i))))
}

/// [`simpson_pair`] with the integrands evaluated all at once: `f(xs, out)`
/// appends to `out` the pair at each x of `xs` (the nodes, ascending, a
/// first and b last), so that a surface can read its heights along the run
/// ([`crate::surfaces::Profile::heights_ascending_m`]). The same nodes and
/// the same sums, so the same bits.
pub(crate) fn simpson_pair_batched(a: f64, b: f64, f: impl FnOnce(&[f64], &mut Vec<(f64, f64)>)) -> (f64, f64) {
    let Some((n, h, node)) = simpson_panels(a, b) else {
        return (0.0, 0.0);
    };
    let xs: Vec<f64> = (0..=n).map(node).collect();
    let mut v = Vec::with_capacity(n + 1);
    f(&xs, &mut v);
    assert_eq!(v.len(), n + 1, "one pair per Simpson node");
    simpson_sums(n, h, |i| v[i])
}

#[cfg(test)]
mod tests {
    #[test]
    fn exact_for_polynomials_and_smooth() {
        // 5-point GL is exact for degree 9.
        let v = super::gauss_legendre(|x| x.powi(9) + 3.0 * x * x, 0.0, 2.0, 10.0);
        assert!((v - (102.4 + 8.0)).abs() < 1e-11, "{v}");
        let s = super::gauss_legendre(f64::sin, 0.0, std::f64::consts::PI, 0.5);
        assert!((s - 2.0).abs() < 1e-13);
    }

    #[test]
    fn simpson_exact_for_cubics() {
        // Simpson's rule is exact for polynomials of degree ≤ 3.
        let v = super::simpson(|x| x * x * x - x, 0.0, 2.0);
        assert!((v - 2.0).abs() < 1e-12, "{v}");
        assert_eq!(super::simpson(|x| x, 1.0, 1.0), 0.0);
    }

    #[test]
    fn simpson_pair_is_two_simpsons_to_the_bit() {
        let (f, g) = (|x: f64| (x * 3.0).sin().abs(), |x: f64| x.exp() * (x - 1.3).abs());
        let (a, b) = (0.2, 7.31);
        let (p, q) = super::simpson_pair(|x| (f(x), g(x)), a, b);
        assert_eq!(p, super::simpson(f, a, b));
        assert_eq!(q, super::simpson(g, a, b));
        assert_eq!(super::simpson_pair(|x| (x, x), 1.0, 1.0), (0.0, 0.0));
    }

    #[test]
    fn batched_simpson_is_simpson_to_the_bit() {
        let f = |x: f64| ((x * 3.0).sin().abs(), x.exp() * (x - 1.3).abs());
        for (a, b) in [(0.2, 7.31), (-4.0, -3.999), (1.0, 1.0), (2.0, 1.0), (0.0, 123.456_789)] {
            let mut seen = Vec::new();
            let batched = super::simpson_pair_batched(a, b, |xs, out| {
                seen = xs.to_vec();
                out.extend(xs.iter().map(|&x| f(x)));
            });
            assert_eq!(batched, super::simpson_pair(f, a, b), "[{a}, {b}]");
            if b > a {
                // The nodes run from a to b exactly, ascending, 1 cm apart or closer.
                assert_eq!((seen[0], *seen.last().unwrap()), (a, b));
                assert!(seen.windows(2).all(|w| w[1] > w[0] && w[1] - w[0] <= 0.01 + 1e-12));
            } else {
                assert!(seen.is_empty());
            }
        }
    }
}
