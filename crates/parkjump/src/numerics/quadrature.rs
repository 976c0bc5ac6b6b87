//! Quadrature: composite Gauss–Legendre (5 points per panel) for smooth
//! integrands, composite Simpson for integrands with kinks.
//!
//! Written by hand: 20 lines each. Gauss–Legendre is used for smooth
//! integrands (arc lengths, clothoid coordinates, and the snow between the
//! joints of a design), where 5 points on panels ≤ 0.5 m are exact to ~1e-13
//! relative on an analytic piece; Simpson on fine fixed panels where the
//! integrand may kink between the points it is given (the comparison's
//! tabletop snow, where one surface meets another). No crate is worth a
//! dependency for this.

/// Nodes on [−1, 1].
const NODES: [f64; 5] =
    [-0.906_179_845_938_664, -0.538_469_310_105_683, 0.0, 0.538_469_310_105_683, 0.906_179_845_938_664];
/// Weights matching [`NODES`].
const WEIGHTS: [f64; 5] =
    [0.236_926_885_056_189, 0.478_628_670_499_366, 0.568_888_888_888_889, 0.478_628_670_499_366, 0.236_926_885_056_189];

/// The panels of [`gauss_legendre`] on [a, b] no longer than `max_panel`:
/// their number and width, and the x of node k of panel i; `None` when b ≤ a.
fn gauss_legendre_panels(a: f64, b: f64, max_panel: f64) -> Option<(usize, f64, impl Fn(usize, usize) -> f64)> {
    if b <= a {
        return None;
    }
    let n = ((b - a) / max_panel).ceil().max(1.0) as usize;
    let h = (b - a) / n as f64;
    Some((n, h, move |i: usize, k: usize| a + (i as f64 + 0.5) * h + 0.5 * h * NODES[k]))
}

/// ∫_a^b f, with panels no longer than `max_panel`.
pub(crate) fn gauss_legendre(f: impl Fn(f64) -> f64, a: f64, b: f64, max_panel: f64) -> f64 {
    let Some((n, h, node)) = gauss_legendre_panels(a, b, max_panel) else {
        return 0.0;
    };
    let mut sum = 0.0;
    for i in 0..n {
        for (k, w) in WEIGHTS.iter().enumerate() {
            sum += w * f(node(i, k));
        }
    }
    sum * 0.5 * h
}

/// [`gauss_legendre`] of two integrands that share their costly part, all
/// evaluated at once: `f(xs, out)` appends to `out` the pair at each x of
/// `xs` (the nodes, ascending), so that a surface can read its heights
/// along the run ([`crate::surfaces::Profile::heights_ascending_m`]). The
/// same nodes and sums as two calls of [`gauss_legendre`], so the same bits.
pub(crate) fn gauss_legendre_pair_batched(
    a: f64,
    b: f64,
    max_panel: f64,
    f: impl FnOnce(&[f64], &mut Vec<(f64, f64)>),
) -> (f64, f64) {
    let Some((n, h, node)) = gauss_legendre_panels(a, b, max_panel) else {
        return (0.0, 0.0);
    };
    let xs: Vec<f64> = (0..n).flat_map(|i| (0..NODES.len()).map(move |k| (i, k))).map(|(i, k)| node(i, k)).collect();
    let mut v = Vec::with_capacity(xs.len());
    f(&xs, &mut v);
    assert_eq!(v.len(), xs.len(), "one pair per Gauss–Legendre node");
    let (mut s0, mut s1) = (0.0, 0.0);
    for (p, w) in v.iter().zip(WEIGHTS.iter().cycle()) {
        s0 += w * p.0;
        s1 += w * p.1;
    }
    (s0 * 0.5 * h, s1 * 0.5 * h)
}

/// Simpson panels per unit of x: 1 cm panels resolve the kinks of snow-depth
/// integrands (where one surface meets another) to well under a litre per metre.
const SIMPSON_PANELS_PER_UNIT: f64 = 100.0;
/// Cap on Simpson panels, so a huge span cannot allocate time without bound
/// (2·10⁶ panels is 20 km at 1 cm).
const SIMPSON_MAX_PANELS: usize = 2_000_000;

/// Composite Simpson of `f` over [a, b] with 1 cm panels (at least 2, at most
/// [`SIMPSON_MAX_PANELS`]); 0 when b ≤ a.
pub(crate) fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    if b <= a {
        return 0.0;
    }
    let n = (((b - a) * SIMPSON_PANELS_PER_UNIT).ceil() as usize).clamp(2, SIMPSON_MAX_PANELS);
    let n = n + n % 2;
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        s += f(a + h * i as f64) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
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
    fn batched_gauss_legendre_is_gauss_legendre_to_the_bit() {
        let (f, g) = (|x: f64| (x * 3.0).sin(), |x: f64| x.exp() * (x - 1.3));
        for (a, b, panel) in
            [(0.2, 7.31, 0.5), (-4.0, -3.999, 0.5), (1.0, 1.0, 0.5), (2.0, 1.0, 0.5), (0.0, 123.456_789, 0.3)]
        {
            let mut seen = Vec::new();
            let (p, q) = super::gauss_legendre_pair_batched(a, b, panel, |xs, out| {
                seen = xs.to_vec();
                out.extend(xs.iter().map(|&x| (f(x), g(x))));
            });
            assert_eq!(p, super::gauss_legendre(f, a, b, panel), "[{a}, {b}]");
            assert_eq!(q, super::gauss_legendre(g, a, b, panel), "[{a}, {b}]");
            // The nodes are ascending, inside [a, b], five per panel.
            assert!(seen.windows(2).all(|w| w[1] > w[0]) && seen.iter().all(|&x| x > a && x < b));
            assert_eq!(seen.len(), if b > a { 5 * ((b - a) / panel).ceil() as usize } else { 0 });
        }
    }
}
