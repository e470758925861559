//! The point of a complementary basis, computed afresh: with $\alpha = \{i : z_i \text{ basic}\}$,
//!
//! $$ \tilde M_{\alpha\alpha} \tilde z_\alpha = -\tilde q_\alpha,\qquad
//!    z = D_c \tilde z / \sigma, $$
//!
//! factored once (Cholesky when `M` is symmetric and the block is positive definite, else LU with
//! partial pivoting, via faer) in the equilibrated units, followed by one step of iterative
//! refinement whose residual $r = -q_\alpha - M_{\alpha\alpha} z_\alpha$ is formed in the
//! caller's units; then $w_{\bar\alpha} = q_{\bar\alpha} + M_{\bar\alpha\alpha} z_\alpha$ and
//! $w_\alpha = 0$, $z_{\bar\alpha} = 0$ exactly. Lemke, BPP and enumeration all end here, so the
//! reported solution never carries the round-off accumulated along a pivot path.

use super::{Basic, Lcp, Scaled, Scaling};
use faer::linalg::solvers::Solve;
use faer::{Mat, Side};

/// A principal block whose pivot ratio is below this is numerically singular: its point is not
/// trusted even if its certificate passes (a singular block with an inconsistent right-hand side
/// yields a huge `z` whose residual is small *relative to* `‖M‖‖z‖`).
pub(crate) const SINGULAR_PIVOT_RATIO: f64 = 8.0 * f64::EPSILON;

/// A recomputed complementary point.
pub(crate) struct Point {
    pub z: Vec<f64>,
    pub w: Vec<f64>,
    /// smallest `|u_ii| / max_j |u_jj|` of the factorization (1 for an empty block); a proxy for
    /// the reciprocal condition of the principal block
    pub pivot_ratio: f64,
}

impl Point {
    /// The principal block was numerically singular (or the point is not finite).
    pub fn singular(&self) -> bool {
        self.pivot_ratio.is_nan()
            || self.pivot_ratio < SINGULAR_PIVOT_RATIO
            || !self.z.iter().chain(&self.w).all(|v| v.is_finite())
    }
}

/// Solves the complementary system of `basis`. `mt` is the scaled matrix
/// `scaling.row[i] · M[i][j] · scaling.col[j]` ([`Scaling::view`]), `qt` the scaled `q`.
pub(crate) fn point(
    lcp: &Lcp,
    mt: Scaled<'_>,
    qt: &[f64],
    scaling: &Scaling,
    basis: &[Basic],
    symmetric: bool,
) -> Point {
    let n = lcp.n();
    let alpha: Vec<usize> = (0..n).filter(|&i| basis[i] == Basic::Z).collect();
    let k = alpha.len();
    let mut z = vec![0.0; n];
    if k > 0 {
        let a = Mat::from_fn(k, k, |r, c| mt.at(alpha[r], alpha[c]));
        let mut rhs = Mat::from_fn(k, 1, |r, _| -qt[alpha[r]]);
        let (solver, pivot_ratio) = Factor::new(&a, symmetric);
        solver.solve(&mut rhs);
        for (r, &i) in alpha.iter().enumerate() {
            z[i] = scaling.col[i] * rhs[(r, 0)] / scaling.q_scale;
        }
        // one step of iterative refinement, residual in the caller's units
        let mut res = Mat::from_fn(k, 1, |r, _| {
            let i = alpha[r];
            let mut s = -lcp.q[i];
            for &j in &alpha {
                s -= lcp.m[(i, j)] * z[j];
            }
            scaling.q_scale * scaling.row[i] * s
        });
        solver.solve(&mut res);
        for (r, &i) in alpha.iter().enumerate() {
            z[i] += scaling.col[i] * res[(r, 0)] / scaling.q_scale;
        }
        let w = w_of_basis(lcp, &z, basis);
        return Point { z, w, pivot_ratio };
    }
    let w = w_of_basis(lcp, &z, basis);
    Point { z, w, pivot_ratio: 1.0 }
}

/// `w = q + M z` on the `w`-basic rows, exactly 0 on the `z`-basic rows.
fn w_of_basis(lcp: &Lcp, z: &[f64], basis: &[Basic]) -> Vec<f64> {
    let mut w = lcp.w_of(z);
    for (wi, b) in w.iter_mut().zip(basis) {
        if *b == Basic::Z {
            *wi = 0.0;
        }
    }
    w
}

/// A factorization of a principal block.
pub(crate) enum Factor {
    Llt(faer::linalg::solvers::Llt<f64>),
    Lu(faer::linalg::solvers::PartialPivLu<f64>),
}

impl Factor {
    /// Cholesky if `symmetric` and it succeeds, else partial-pivoting LU; with the pivot ratio.
    pub(crate) fn new(a: &Mat<f64>, symmetric: bool) -> (Factor, f64) {
        if symmetric {
            if let Ok(llt) = a.llt(Side::Lower) {
                let l = llt.L();
                let d: Vec<f64> = (0..a.nrows()).map(|i| l[(i, i)] * l[(i, i)]).collect();
                return (Factor::Llt(llt), ratio(&d));
            }
        }
        let lu = a.partial_piv_lu();
        let u = lu.U();
        let d: Vec<f64> = (0..a.nrows()).map(|i| u[(i, i)]).collect();
        (Factor::Lu(lu), ratio(&d))
    }

    /// Solves in place.
    pub(crate) fn solve(&self, rhs: &mut Mat<f64>) {
        match self {
            Factor::Llt(f) => f.solve_in_place(rhs.as_mut()),
            Factor::Lu(f) => f.solve_in_place(rhs.as_mut()),
        }
    }
}

fn ratio(d: &[f64]) -> f64 {
    let max = d.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
    let min = d.iter().fold(f64::INFINITY, |a, v| a.min(v.abs()));
    if max > 0.0 && max.is_finite() {
        min / max
    } else {
        0.0
    }
}
