//! Gauss–Legendre quadrature on $[-1,1]$, on sub-intervals and on the reference square.
//!
//! The $n$-point rule
//!
//! $$ \int_{-1}^{1} f(\xi)\,d\xi \approx \sum_{k=1}^{n} w_k f(\xi_k) $$
//!
//! takes the nodes $\xi_k$ as the roots of the Legendre polynomial $P_n$ and the weights
//! $w_k = 2 / \big((1-\xi_k^2)\,P_n'(\xi_k)^2\big)$; it is exact for polynomials of degree
//! $\le 2n-1$. The roots are found by Newton's method from the Chebyshev-like guess
//! $\cos\!\big(\pi (k - 1/4)/(n + 1/2)\big)$, with $P_n$ and $P_n'$ from the three-term
//! recurrence $k P_k = (2k-1)\xi P_{k-1} - (k-1) P_{k-2}$; the iteration converges to
//! round-off in a handful of steps for every $n$ used here.
//!
//! On an interval $\[a,b\]$ the rule is mapped affinely: $x_k = \tfrac{a+b}{2} + \tfrac{b-a}{2}\xi_k$,
//! weights $\tfrac{b-a}{2} w_k$. On the square the tensor product of two 1-D rules is used.

/// Nodes and weights `(ξ_k, w_k)` of the `n`-point Gauss–Legendre rule on $[-1,1]$, in increasing
/// order of ξ. Exact for polynomials of degree $\le 2n-1$.
///
/// # Panics
/// If `n == 0`.
pub fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    assert!(n > 0, "a Gauss rule needs at least one point");
    // the element rules (n ≤ 16) are computed once: post-processing asks for them per point
    static SMALL: [std::sync::OnceLock<Vec<(f64, f64)>>; 17] = [const { std::sync::OnceLock::new() }; 17];
    match SMALL.get(n) {
        Some(cell) => cell.get_or_init(|| newton_rule(n)).clone(),
        None => newton_rule(n),
    }
}

/// The rule of [`gauss_legendre`] by Newton's iteration on the roots of $P_n$.
fn newton_rule(n: usize) -> Vec<(f64, f64)> {
    let mut rule = vec![(0.0, 0.0); n];
    // Roots are symmetric: compute the positive half (and the middle one for odd n).
    for k in 0..n.div_ceil(2) {
        let mut x = (std::f64::consts::PI * (k as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (p, d) = legendre_and_derivative(n, x);
            dp = d;
            let dx = p / d;
            x -= dx;
            if dx.abs() <= 1e-16 * x.abs().max(1.0) {
                break;
            }
        }
        let (_, d) = legendre_and_derivative(n, x);
        if d != 0.0 {
            dp = d;
        }
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        rule[k] = (-x, w);
        rule[n - 1 - k] = (x, w);
    }
    if n % 2 == 1 {
        rule[n / 2].0 = 0.0;
    }
    rule
}

/// $P_n(x)$ and $P_n'(x)$ by the three-term recurrence.
fn legendre_and_derivative(n: usize, x: f64) -> (f64, f64) {
    let mut p0 = 1.0;
    let mut p1 = x;
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let kf = k as f64;
        let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
        p0 = p1;
        p1 = p2;
    }
    // P_n' = n (x P_n - P_{n-1}) / (x^2 - 1), valid away from x = ±1 (roots are interior).
    let d = n as f64 * (x * p1 - p0) / (x * x - 1.0);
    (p1, d)
}

/// The `n`-point Gauss rule mapped onto $\[a, b\]$: points and weights including the
/// Jacobian $(b-a)/2$, in increasing order of x (that of [`gauss_legendre`]: the element
/// matrices sum their terms in this order). Exact for polynomials of degree $\le 2n-1$ on
/// $\[a,b\]$.
pub fn gauss_interval(n: usize, a: f64, b: f64) -> Vec<(f64, f64)> {
    let mid = 0.5 * (a + b);
    let half = 0.5 * (b - a);
    gauss_legendre(n).into_iter().map(|(x, w)| (mid + half * x, half * w)).collect()
}

/// Tensor-product rule on the reference square $[-1,1]^2$: `(ξ, η, weight)` with `n×n` points.
pub fn gauss_square(n: usize) -> Vec<(f64, f64, f64)> {
    gauss_rectangle(n, (-1.0, 1.0), (-1.0, 1.0))
}

/// Tensor-product `n×n` rule on the sub-rectangle $[\xi_0,\xi_1]\times[\eta_0,\eta_1]$ of the
/// reference square: `(ξ, η, weight)`, weights include the sub-rectangle's Jacobian
/// (so they sum to $(\xi_1-\xi_0)(\eta_1-\eta_0)$). Exact for polynomials of degree
/// $\le 2n-1$ in each variable.
pub fn gauss_rectangle(n: usize, xi: (f64, f64), eta: (f64, f64)) -> Vec<(f64, f64, f64)> {
    let gx = gauss_interval(n, xi.0, xi.1);
    let gy = gauss_interval(n, eta.0, eta.1);
    let mut out = Vec::with_capacity(n * n);
    for &(y, wy) in &gy {
        for &(x, wx) in &gx {
            out.push((x, y, wx * wy));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    // Source: Abramowitz & Stegun (1964), Table 25.4 (Gauss–Legendre abscissas and weights).
    // Goal: the Newton-computed rules reproduce the closed forms for n = 1..4.
    // Tolerance: 1e-15 absolute — the values are O(1) and computed to round-off.
    #[test]
    fn abramowitz_stegun_25_4_closed_forms() {
        let r1 = gauss_legendre(1);
        assert_relative_eq!(r1[0].0, 0.0, epsilon = 1e-15);
        assert_relative_eq!(r1[0].1, 2.0, epsilon = 1e-15);
        let r2 = gauss_legendre(2);
        let g = 1.0 / 3f64.sqrt();
        assert_relative_eq!(r2[0].0, -g, epsilon = 1e-15);
        assert_relative_eq!(r2[1].0, g, epsilon = 1e-15);
        assert_relative_eq!(r2[0].1, 1.0, epsilon = 1e-15);
        let r3 = gauss_legendre(3);
        let g3 = (0.6f64).sqrt();
        assert_relative_eq!(r3[0].0, -g3, epsilon = 1e-15);
        assert_relative_eq!(r3[1].0, 0.0, epsilon = 1e-15);
        assert_relative_eq!(r3[0].1, 5.0 / 9.0, epsilon = 1e-15);
        assert_relative_eq!(r3[1].1, 8.0 / 9.0, epsilon = 1e-15);
        let r4 = gauss_legendre(4);
        let s = (6.0f64 / 5.0).sqrt();
        let x_in = ((3.0 - 2.0 * s) / 7.0).sqrt();
        let x_out = ((3.0 + 2.0 * s) / 7.0).sqrt();
        let w_in = (18.0 + 30f64.sqrt()) / 36.0;
        let w_out = (18.0 - 30f64.sqrt()) / 36.0;
        assert_relative_eq!(r4[0].0, -x_out, epsilon = 1e-15);
        assert_relative_eq!(r4[1].0, -x_in, epsilon = 1e-15);
        assert_relative_eq!(r4[0].1, w_out, epsilon = 1e-15);
        assert_relative_eq!(r4[1].1, w_in, epsilon = 1e-15);
    }

    // Source: Abramowitz & Stegun (1964), 25.4.30 (error of Gauss–Legendre quadrature):
    // ∫f − Σ w_k f(ξ_k) = 2^{2n+1} (n!)^4 / ((2n+1) ((2n)!)^3) · f^{(2n)}(ζ).
    // Goal: exactness of the n-point rule for all monomials of degree <= 2n-1, and for ξ^{2n}
    // exactly the error above (f^{(2n)} = (2n)! constant), for n = 1..12, on [-1,1].
    // Tolerance: 1e-14 absolute (sums of O(1) terms).
    #[test]
    fn exact_to_degree_2n_minus_1() {
        let fact = |k: usize| (1..=k).map(|i| i as f64).product::<f64>();
        for n in 1..=12 {
            let rule = gauss_legendre(n);
            let wsum: f64 = rule.iter().map(|r| r.1).sum();
            assert_relative_eq!(wsum, 2.0, epsilon = 1e-14);
            for k in 0..=(2 * n) {
                let q: f64 = rule.iter().map(|&(x, w)| w * x.powi(k as i32)).sum();
                let exact = if k % 2 == 0 { 2.0 / (k as f64 + 1.0) } else { 0.0 };
                let expected_error = if k < 2 * n {
                    0.0
                } else {
                    2f64.powi(2 * n as i32 + 1) * fact(n).powi(4) / ((2 * n + 1) as f64 * fact(2 * n).powi(3))
                        * fact(2 * n)
                };
                let err = exact - q;
                assert!(
                    (err - expected_error).abs() < 1e-14,
                    "n={n} k={k}: error {err:e}, expected {expected_error:e}"
                );
            }
        }
    }

    // Source: Abramowitz & Stegun (1964), 25.4.29: the weight of the node x_i of the n-point
    // rule is w_i = 2 / ((1 − x_i²) [P_n'(x_i)]²).
    // Goal: each weight is that formula evaluated at the node the rule returns — not at the
    // Newton iterate before the last step (cargo-mutants on newton_rule, issue 27: keeping the
    // previous step's derivative moves the weights from n = 4 on, by up to 450 ulp at n = 48, which the
    // moment tests above do not see).
    // Tolerance: none — the same function on the same node gives the same bits (for odd n the
    // middle node is set to 0 after its weight is taken at the converged value, ≤ 1e-16 from 0,
    // where P_n' is stationary: compared at 4 ulp).
    // The mapped rule keeps the order of the reference rule, bit for bit x = (a+b)/2 +
    // (b−a)/2·ξ: its points increase from a to b (the rule is symmetric, so a rule mapped
    // the other way round integrates the same to round-off, and only the order tells them
    // apart; the element matrices sum in this order).
    #[test]
    fn interval_rule_is_the_affine_map_in_increasing_order() {
        for n in 1..=20 {
            for (a, b) in [(-1.0, 1.0), (0.0, 1.0), (2.5, 7.25), (-3.0, -0.5)] {
                let rule = gauss_interval(n, a, b);
                let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
                for (&(x, w), &(xi, wi)) in rule.iter().zip(&gauss_legendre(n)) {
                    assert_eq!((x, w), (mid + half * xi, half * wi), "n = {n} on [{a}, {b}]");
                }
                assert!(rule.windows(2).all(|p| p[0].0 < p[1].0), "n = {n} on [{a}, {b}]: not increasing");
                assert!(rule.iter().all(|&(x, _)| a < x && x < b));
            }
        }
    }

    #[test]
    fn weights_are_a_s_25_4_29_at_the_returned_nodes() {
        for n in 1..=64 {
            let rule = gauss_legendre(n);
            for (i, &(x, w)) in rule.iter().enumerate() {
                let (_, d) = legendre_and_derivative(n, x);
                let want = 2.0 / ((1.0 - x * x) * d * d);
                if n % 2 == 1 && i == n / 2 {
                    // P_n is odd for odd n: its middle root is 0, its own mirror image, exactly
                    assert_eq!(x, 0.0, "n={n}: the middle node");
                    assert!((w - want).abs() <= 4.0 * f64::EPSILON * want, "n={n} middle: {w:e} vs {want:e}");
                } else {
                    assert_eq!(w, want, "n={n} i={i}: the weight at the returned node");
                }
            }
        }
    }

    // Goal: the mapped rules integrate polynomials on sub-intervals / sub-rectangles exactly.
    // ∫_a^b x^3 dx = (b^4 - a^4)/4 with the 2-point rule; ∫∫ x^3 y^2 with the 2x2 rule.
    #[test]
    fn mapped_rules_exact() {
        let (a, b) = (-0.3, 0.7);
        let q: f64 = gauss_interval(2, a, b).iter().map(|&(x, w)| w * x.powi(3)).sum();
        assert_relative_eq!(q, (b.powi(4) - a.powi(4)) / 4.0, epsilon = 1e-15);
        let q2: f64 =
            gauss_rectangle(2, (a, b), (-1.0, 0.25)).iter().map(|&(x, y, w)| w * x.powi(3) * y * y).sum();
        let ex = (b.powi(4) - a.powi(4)) / 4.0 * (0.25f64.powi(3) + 1.0) / 3.0;
        assert_relative_eq!(q2, ex, epsilon = 1e-15);
        let wsum: f64 = gauss_square(3).iter().map(|r| r.2).sum();
        assert_relative_eq!(wsum, 4.0, epsilon = 1e-14);
    }
}
