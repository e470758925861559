//! The certificate of a candidate solution and the acceptance test — defined once, used by every
//! solver (as Siconos' `lcp_compute_error` is).
//!
//! For a candidate $(z, w)$ of LCP$(q, M)$, in the caller's units:
//!
//! $$
//! \begin{aligned}
//! \text{complementarity} &= \lVert \min(z, w) \rVert_\infty, &
//! \text{residual} &= \lVert w - (q + M z) \rVert_\infty, \\
//! \text{min\_z} &= \min_i z_i, \quad \text{min\_w} = \min_i w_i, &
//! \text{max\_product} &= \max_i |z_i w_i|.
//! \end{aligned}
//! $$
//!
//! `z` and `w` carry different units (for a plate: a reaction and a gap), and a dense LCP can be
//! badly scaled row by row, so the acceptance test is computed in **equilibrated units**: with the
//! two-sided Ruiz scaling $\tilde M = D_r M D_c$ of [`super::scaling`] (the one the solvers use),
//! $\tilde q = D_r q$, $\tilde z = D_c^{-1} z$, $\tilde w = D_r w$ (power-of-two factors: exact),
//! each quantity is measured against its own scale,
//!
//! $$ s_z = \max\Bigl(\lVert \tilde z \rVert_\infty,\ \frac{\lVert \tilde q \rVert_\infty}{\lVert \tilde M \rVert_\infty}\Bigr), \qquad
//!    s_w = \max\bigl(\lVert \tilde q \rVert_\infty,\ \lVert \tilde M \rVert_\infty \lVert \tilde z \rVert_\infty\bigr) $$
//!
//! ($\lVert\cdot\rVert_\infty$ of a matrix: the maximum absolute row sum, so $s_w$ bounds every term
//! that makes up $\tilde w$; $\lVert \tilde q\rVert/\lVert \tilde M\rVert$ is the size of $\tilde z$
//! the data imply, which keeps a near-zero $z$ from being judged against itself; a zero scale is
//! replaced by 1), combined into one unit-free number
//!
//! $$ e = \max\Bigl( \frac{(-\min_i \tilde z_i)^+}{s_z},\ \frac{(-\min_i \tilde w_i)^+}{s_w},\
//!        \frac{\lVert \tilde w - \tilde q - \tilde M \tilde z \rVert_\infty}{s_w},\
//!        \max_i \min\Bigl(\frac{|\tilde z_i|}{s_z}, \frac{|\tilde w_i|}{s_w}\Bigr) \Bigr). $$
//!
//! $e$ is a normwise backward error of the equilibrated problem (how far its data must move for
//! $\max(z, 0)$ to be exact), and because the equilibration undoes diagonal scalings, $e$ does not
//! depend on the units of the caller's rows, columns or load (up to the power-of-two rounding of
//! the factors). In raw units a normwise test would let badly scaled rows through unchecked; a
//! componentwise one would flag the round-off of degenerate variables in rows whose data vanish.
//!
//! A backward error is not enough when $z$ is huge: near a singular principal block, round-off
//! produces $z$ of size $\lVert q\rVert/(\varepsilon\lVert M\rVert)$ that is exact for a matrix one
//! ulp away, while its $w$ is meaningless in the units of $q$. So the certificate also records
//! the **amplification**
//!
//! $$ a = \frac{\lVert \tilde M\rVert_\infty \lVert \tilde z\rVert_\infty}{\lVert \tilde q\rVert_\infty}
//!    \quad (a = 0 \text{ when } q = 0;\ a \le \kappa_\infty(\tilde M_{\alpha\alpha}) \text{ at a basic solution}), $$
//!
//! the factor by which round-off in $\tilde w$ exceeds $\varepsilon \lVert \tilde q\rVert_\infty$.
//!
//! A result is **accepted** when $e \le$ `tol_accept` (default $10^{-9}$) **and**
//! $\varepsilon\, a \le 10^{-6}$ ([`MAX_AMPLIFICATION`] $\approx 4.5\cdot10^{9}$): $z$ and $w$ are
//! nonnegative, $w$ satisfies its defining equation, and in every pair at least one member
//! vanishes, each to a relative $10^{-9}$ of its scale, and the round-off in $w$ is below a
//! millionth of the data. A NaN anywhere makes $e$ NaN, which is never accepted.
//!
//! The reported fields ‖min(z, w)‖∞, min z, min w, max|zᵢwᵢ| and ‖w − (q + Mz)‖∞ are plain, in
//! the caller's units, for people to read; the decision uses $e$ and $a$.

use super::{Certificate, Lcp, Scaling};
use crate::sparse::norm_inf;

/// Largest accepted amplification (see the module docs): $10^{-6}/\varepsilon$.
pub const MAX_AMPLIFICATION: f64 = 1e-6 / f64::EPSILON;

/// Computes the [`Certificate`] of `(z, w)` for `lcp` (lengths must be `n`).
pub fn certify(lcp: &Lcp, z: &[f64], w: &[f64]) -> Certificate {
    certify_with(lcp, z, w, None)
}

/// [`certify`], reusing the Ruiz scaling a solver already computed (only its row and column
/// factors are used).
pub(crate) fn certify_with(lcp: &Lcp, z: &[f64], w: &[f64], scaling: Option<&Scaling>) -> Certificate {
    let n = lcp.n();
    assert_eq!(z.len(), n, "certify: z has the wrong length");
    assert_eq!(w.len(), n, "certify: w has the wrong length");
    if n == 0 {
        return Certificate::default();
    }
    let wz = lcp.w_of(z);
    let mut c = Certificate { min_z: f64::INFINITY, min_w: f64::INFINITY, ..Certificate::default() };
    for i in 0..n {
        c.complementarity = nan_max(c.complementarity, z[i].min(w[i]).abs());
        c.min_z = nan_min(c.min_z, z[i]);
        c.min_w = nan_min(c.min_w, w[i]);
        c.max_product = nan_max(c.max_product, (z[i] * w[i]).abs());
        c.residual = nan_max(c.residual, (w[i] - wz[i]).abs());
    }
    let own;
    let s = match scaling {
        Some(s) => s,
        None => {
            own = Scaling::equilibrate(&lcp.m, &lcp.q);
            &own
        }
    };
    // equilibrated quantities (exact: power-of-two factors)
    let zt: Vec<f64> = (0..n).map(|j| z[j] / s.col[j]).collect();
    let wt: Vec<f64> = (0..n).map(|i| w[i] * s.row[i]).collect();
    let rt: Vec<f64> = (0..n).map(|i| (w[i] - wz[i]) * s.row[i]).collect();
    let nq = (0..n).fold(0.0_f64, |a, i| a.max((lcp.q[i] * s.row[i]).abs()));
    let nm = (0..n)
        .map(|i| (0..n).map(|j| (s.row[i] * lcp.m[(i, j)] * s.col[j]).abs()).sum::<f64>())
        .fold(0.0, f64::max);
    let nz = norm_inf(&zt);
    let sz = nz.max(if nm > 0.0 { nq / nm } else { 0.0 });
    let sw = nq.max(nm * nz);
    let sz = if sz > 0.0 { sz } else { 1.0 };
    let sw = if sw > 0.0 { sw } else { 1.0 };
    let mut e = 0.0_f64;
    for i in 0..n {
        e = nan_max(e, (-zt[i]).max(0.0) / sz);
        e = nan_max(e, (-wt[i]).max(0.0) / sw);
        e = nan_max(e, rt[i].abs() / sw);
        let pair = (zt[i].abs() / sz).min(wt[i].abs() / sw);
        e = if zt[i].is_nan() || wt[i].is_nan() { f64::NAN } else { nan_max(e, pair) };
    }
    c.relative_error = e;
    c.amplification = if nq > 0.0 { nm * nz / nq } else { 0.0 };
    c
}

/// max that propagates NaN (f64::max drops it).
fn nan_max(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.max(b)
    }
}

fn nan_min(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.min(b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::mat;

    #[test]
    fn exact_solution_has_zero_error() {
        let lcp = Lcp::new(mat![[2.0, 1.0], [1.0, 2.0]], vec![-5.0, 6.0]).unwrap();
        // z = (2.5, 0), w = (0, 8.5)
        let c = certify(&lcp, &[2.5, 0.0], &[0.0, 8.5]);
        assert_eq!(c.relative_error, 0.0);
        assert_eq!(c.complementarity, 0.0);
        assert!(c.amplification > 0.0 && c.amplification < 10.0);
        assert!(c.accepts(1e-12));
    }

    #[test]
    fn wrong_candidates_fail() {
        let lcp = Lcp::new(mat![[1.0]], vec![-1.0]).unwrap();
        // infeasible w, not complementary, residual wrong, NaN
        assert!(!certify(&lcp, &[0.0], &[-1.0]).accepts(1e-9));
        assert!(!certify(&lcp, &[2.0], &[1.0]).accepts(1e-9));
        assert!(!certify(&lcp, &[1.0], &[0.5]).accepts(1e-9));
        assert!(!certify(&lcp, &[f64::NAN], &[0.0]).accepts(1e-9));
        assert!(certify(&lcp, &[1.0], &[0.0]).accepts(0.0));
        // a tiny z is judged against the terms of w, not against itself
        let ok = Lcp::new(mat![[1.0]], vec![1.0]).unwrap();
        assert!(certify(&ok, &[1e-12], &[1.0]).accepts(1e-9));
        // a huge z (amplification 2e12 > MAX_AMPLIFICATION) is refused even with e = 0: on the
        // solution ray z = (t + 1, t) of this singular M, w's round-off would be ε·2t·‖q‖
        let sing = Lcp::new(mat![[1.0, -1.0], [-1.0, 1.0]], vec![-1.0, 1.0]).unwrap();
        let c = certify(&sing, &[1e12 + 1.0, 1e12], &[0.0, 0.0]);
        assert_eq!(c.relative_error, 0.0);
        assert!(!c.accepts(1e-9));
        assert!(certify(&sing, &[1.0, 0.0], &[0.0, 0.0]).accepts(0.0));
    }

    #[test]
    fn error_is_invariant_under_diagonal_scaling() {
        // a slightly wrong candidate, then the same with rows × (1e6, 1e-6), columns × (1e-3, 1e3)
        let m = mat![[2.0, 1.0], [1.0, 3.0]];
        let lcp = Lcp::new(m.clone(), vec![-1.0, -1.0]).unwrap();
        let (z, w) = ([0.4 + 1e-12, 0.2], [0.0, -3e-12]);
        let e0 = certify(&lcp, &z, &w).relative_error;
        let (dr, dc) = ([1e6, 1e-6], [1e-3, 1e3]);
        let ms = faer::Mat::from_fn(2, 2, |i, j| dr[i] * m[(i, j)] * dc[j]);
        let ls = Lcp::new(ms, vec![-dr[0], -dr[1]]).unwrap();
        let zs = [z[0] / dc[0], z[1] / dc[1]];
        let ws = [w[0] * dr[0], w[1] * dr[1]];
        let e1 = certify(&ls, &zs, &ws).relative_error;
        // the equilibration recovers the same scaled problem up to power-of-two factors
        assert!(e0 > 1e-13 && e1 <= 4.0 * e0 && e0 <= 4.0 * e1, "{e0} vs {e1}");
    }
}
