//! Refactorization: $B$ rebuilt from the basis and inverted by a fresh LU (partial pivoting),
//! $\bar b = B^{-1}\tilde q$ solved afresh; used when the basic values drift below zero and to
//! confirm a ray. Also $\kappa_\infty(B)$, which bounds the round-off of the fresh solve.

use super::tableau::{Tableau, NONE, SINGULAR_PIVOT_REL};
use crate::lcp::Var;
use faer::linalg::solvers::{DenseSolveCore, Solve};
use faer::Mat;

impl Tableau<'_> {
    /// Rebuilds `B⁻¹` (every column active) and `b̄` from the basis by a fresh LU; `false` if
    /// `B` is singular.
    pub(super) fn refactor(&mut self) -> bool {
        let n = self.n;
        let mt = self.mt;
        let bmat = Mat::from_fn(n, n, |i, k| match self.basis[k] {
            Var::W(j) => {
                if i == j {
                    1.0
                } else {
                    0.0
                }
            }
            Var::Z(j) => -mt.at(i, j),
            Var::Z0 => -self.d[i],
        });
        let lu = bmat.partial_piv_lu();
        drop(bmat);
        let udiag = lu.U();
        let dmax = (0..n).fold(0.0_f64, |a, i| a.max(udiag[(i, i)].abs()));
        let dmin = (0..n).fold(f64::INFINITY, |a, i| a.min(udiag[(i, i)].abs()));
        if dmin.is_nan() || dmin <= SINGULAR_PIVOT_REL * dmax {
            return false;
        }
        let inv = lu.inverse();
        self.cols.clear();
        for k in 0..n {
            self.cols.extend(inv.col(k).iter());
            self.slot[k] = k;
        }
        self.active = (0..n).collect();
        if let Some(w) = &mut self.ut {
            // B⁻¹B₀: column k of B₀ is e_k, or −M̃_{:,k} in the start block
            w.reset();
            for k in 0..n {
                if self.in_start[k] {
                    mt.col_into(k, &mut self.mcol);
                }
                for i in 0..n {
                    w.rows[i][k] = if self.in_start[k] {
                        -(0..n).map(|l| inv[(i, l)] * self.mcol[l]).sum::<f64>()
                    } else {
                        inv[(i, k)]
                    };
                }
            }
        }
        let mut rhs = Mat::from_fn(n, 1, |i, _| self.qt[i]);
        lu.solve_in_place(rhs.as_mut());
        for i in 0..n {
            self.b[i] = rhs[(i, 0)];
        }
        self.b.iter().all(|v| v.is_finite())
    }

    /// ‖B‖∞ ‖B⁻¹‖∞ of the current basis.
    pub(super) fn condition(&self) -> f64 {
        let n = self.n;
        // row sums of |B|: ‖B‖∞
        let mut bnorm = vec![0.0_f64; n];
        for var in &self.basis {
            match *var {
                Var::W(j) => bnorm[j] += 1.0,
                Var::Z(j) => (0..n).for_each(|i| bnorm[i] += self.mt.at(i, j).abs()),
                Var::Z0 => (0..n).for_each(|i| bnorm[i] += self.d[i].abs()),
            }
        }
        let b = bnorm.iter().fold(0.0_f64, |a, v| a.max(*v));
        // row sums of |B⁻¹|: the unit columns add 1 to their own row
        let mut inorm: Vec<f64> = self.slot.iter().map(|&s| if s == NONE { 1.0 } else { 0.0 }).collect();
        for col in self.cols.chunks_exact(n) {
            inorm.iter_mut().zip(col).for_each(|(s, v)| *s += v.abs());
        }
        b * inorm.iter().fold(0.0_f64, |a, v| a.max(*v))
    }
}
