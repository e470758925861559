//! The Winkler element flexibility $T_e$ (eq. 22) against its closed form.
//!
//! SOURCE: eq. (22) of Silva, Silveira & Gonçalves (2001) with $D_b = 1/k$:
//! $T_e = \frac1k\int_{\Omega_e} H_b^\top H_b\,dS$, $H_b$ the bilinear vertex functions
//! (docs/method/foundations.md §2). On a rectangle $h_x \times h_y$ each $H_i$ is a product
//! $\ell_a(x)\,\ell_b(y)$ of 1-D linear hat functions, so the integral factors into the 1-D
//! linear-element "mass" matrices $\int_0^h \ell_a\ell_b\,dx = \frac h6\,(1 + \delta_{ab})$
//! (Zienkiewicz & Taylor, *The Finite Element Method* vol. 1, the consistent mass matrix of the
//! two-node bar; Hughes 2000, §7.3):
//!
//! $$ (T_e)_{ij} = \frac{h_x h_y}{36\,k}\,(1 + \delta_{\xi_i\xi_j})(1 + \delta_{\eta_i\eta_j}), $$
//!
//! i.e. 4 on the diagonal, 2 between vertices on a common side, 1 across the diagonal. The
//! lumped form is the diagonal of its row sums, $\frac{h_x h_y}{4k}$ (docs/method/foundations.md:
//! "row-sum lumping").
//!
//! GOAL: protect the consistent flexibility from being replaced by the lumped diagonal (or a
//! wrong factor, or a wrong vertex pairing): the two differ in every entry, and before this test
//! only whole-scene integration tests noticed (issue 27).
//!
//! TOLERANCE: 4 ε relative: each entry is one product and one division of exactly
//! representable integers by `36 k` (the closed form is evaluated the same way), so only the
//! last bit can differ.

use tensionless::element::quadrature::gauss_square;
use tensionless::element::Rect;
use tensionless::foundation::{bilinear, winkler};
use tensionless::scene::Interpolation;

/// Reference coordinates of the four vertices, in the corner order of `foundation::bilinear`
/// (and of the element modules): 0 (−1, −1), 1 (1, −1), 2 (1, 1), 3 (−1, 1).
const CORNERS: [(f64, f64); 4] = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];

fn rects() -> [(Rect, f64); 3] {
    [
        (Rect { xc: 0.0, yc: 0.0, hx: 1.0, hy: 1.0 }, 1.0),
        (Rect { xc: 3.1, yc: -0.7, hx: 0.25, hy: 1.5 }, 71.68),
        (Rect { xc: -12.0, yc: 40.0, hx: 2.0, hy: 0.125 }, 3.0e7),
    ]
}

#[test]
fn consistent_winkler_flexibility_is_the_bilinear_mass_matrix_over_k() {
    for (rect, k) in rects() {
        let t = winkler::flexibility(&rect, k, Interpolation::Consistent);
        let scale = rect.hx * rect.hy / (36.0 * k);
        for i in 0..4 {
            for j in 0..4 {
                let fx = if CORNERS[i].0 == CORNERS[j].0 { 2.0 } else { 1.0 };
                let fy = if CORNERS[i].1 == CORNERS[j].1 { 2.0 } else { 1.0 };
                let exact = fx * fy * rect.hx * rect.hy / (36.0 * k);
                assert!(
                    (t[(i, j)] - exact).abs() <= 4.0 * f64::EPSILON * exact,
                    "T[{i}][{j}] = {} vs h_x h_y (1 + δξ)(1 + δη)/(36 k) = {exact} ({}·scale)",
                    t[(i, j)],
                    fx * fy
                );
            }
        }
        // and it is the integral itself: ∫ H_i H_j dA / k on the 2 × 2 Gauss rule (exact for
        // the biquadratic integrand), an evaluation independent of the closed form's algebra
        let jac = 0.25 * rect.hx * rect.hy;
        for i in 0..4 {
            for j in 0..4 {
                let integral: f64 = gauss_square(2)
                    .into_iter()
                    .map(|(xi, eta, w)| bilinear(xi, eta)[i] * bilinear(xi, eta)[j] * w * jac / k)
                    .sum();
                assert!(
                    (t[(i, j)] - integral).abs() <= 16.0 * f64::EPSILON * 4.0 * scale,
                    "T[{i}][{j}] = {} vs ∫ H_i H_j dA / k = {integral}",
                    t[(i, j)]
                );
            }
        }
    }
}

// The lumped flexibility is the diagonal of the consistent one's row sums: equal row sums (so
// both transmit a uniform settlement exactly, foundations.md §2) but no coupling.
#[test]
fn lumped_winkler_flexibility_is_the_row_sum_diagonal_of_the_consistent_one() {
    for (rect, k) in rects() {
        let c = winkler::flexibility(&rect, k, Interpolation::Consistent);
        let l = winkler::flexibility(&rect, k, Interpolation::Lumped);
        let area = rect.hx * rect.hy;
        for i in 0..4 {
            let row: f64 = (0..4).map(|j| c[(i, j)]).sum();
            assert!((row - area / (4.0 * k)).abs() <= 8.0 * f64::EPSILON * row, "row sum {i}: {row}");
            for j in 0..4 {
                let exact = if i == j { area / (4.0 * k) } else { 0.0 };
                assert!((l[(i, j)] - exact).abs() <= 4.0 * f64::EPSILON * exact, "lumped T[{i}][{j}]");
            }
        }
    }
}
