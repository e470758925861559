//! Diagonal scaling of an LCP, and symmetric Ruiz equilibration.
//!
//! For positive diagonal $D_r, D_c$ and a scalar $\sigma > 0$, LCP$(q, M)$ and
//!
//! $$ \tilde M = D_r M D_c, \qquad \tilde q = \sigma D_r q $$
//!
//! are equivalent under $\tilde z = \sigma D_c^{-1} z$, $\tilde w = \sigma D_r w$ (each pair is
//! scaled by positive factors, so signs and complementarity are untouched). The solvers work on
//! $(\tilde q, \tilde M)$ and report in the caller's units.
//!
//! [`Scaling::equilibrate`] chooses $D_r, D_c$ by Ruiz's iteration (Ruiz 2001, "A scaling
//! algorithm to equilibrate both rows and columns norms in matrices", RAL-TR-2001-034):
//!
//! $$ D_r \leftarrow D_r \operatorname{diag}\bigl(\lVert \tilde M_{i,:}\rVert_\infty^{-1/2}\bigr), \qquad
//!    D_c \leftarrow D_c \operatorname{diag}\bigl(\lVert \tilde M_{:,j}\rVert_\infty^{-1/2}\bigr), $$
//!
//! until every row and column norm is within a factor $2^{1/4}$ of 1 (at most 30 sweeps; a zero
//! row or column keeps its factor). For symmetric $M$ the iteration is symmetric and
//! $D_r = D_c = D$ is enforced exactly: $D M D$ keeps symmetry (and Cholesky), positive
//! (semi)definiteness, copositivity and the P-property. For non-symmetric $M$ the two sides are
//! balanced independently, which also undoes independent row and column units; Lemke's method on
//! $(\tilde q, \tilde M)$ with covering vector $\tilde d$ pivots exactly as on $(q, M)$ with
//! $d = D_r^{-1}\tilde d/\sigma$ (the tableaux are diagonally similar, and the lexicographic
//! comparisons are unchanged), so the guarantees that depend on the class of $M$ (P, PSD,
//! copositive-plus — for any $d > 0$) carry over.
//!
//! Each factor is rounded to a power of two, so forming $\tilde M$, $\tilde q$ and mapping
//! solutions back are exact in floating point. Finally
//! $\sigma = 2^{\mathrm{round}(-\log_2 \lVert D_r q \rVert_\infty)}$, so $\lVert \tilde q \rVert_\infty \approx 1$.
//! This removes the sensitivity "to the relative magnitude of the elements of matrix M" that
//! Silva et al. (2001, §3.1) met with Lemke's method, without asking users to choose units.

use faer::Mat;

/// A diagonal scaling: $\tilde M = \mathrm{diag}(\text{row})\, M\, \mathrm{diag}(\text{col})$,
/// $\tilde q = \text{q\_scale} \cdot \mathrm{diag}(\text{row})\, q$.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Scaling {
    /// row factors $D_r$
    pub row: Vec<f64>,
    /// column factors $D_c$ (equal to `row` when `M` is symmetric)
    pub col: Vec<f64>,
    /// the scalar $\sigma$ applied to $q$
    pub q_scale: f64,
}

impl Scaling {
    /// No scaling.
    pub fn identity(n: usize) -> Scaling {
        Scaling { row: vec![1.0; n], col: vec![1.0; n], q_scale: 1.0 }
    }

    /// Ruiz equilibration of `m` (symmetric when `m` is; power-of-two factors) and the scalar
    /// for `q`.
    pub fn equilibrate(m: &Mat<f64>, q: &[f64]) -> Scaling {
        Self::equilibrate_known(m, q, super::symmetric(m))
    }

    /// The scaling a pivoting solver works in — Ruiz's ([`Self::equilibrate`]) when `equilibrate`,
    /// else none — and whether `lcp`'s M is symmetric, tested once for both.
    pub(crate) fn for_solver(lcp: &super::Lcp, equilibrate: bool) -> (Scaling, bool) {
        let symmetric = lcp.is_symmetric();
        let scaling = if equilibrate {
            Self::equilibrate_known(&lcp.m, &lcp.q, symmetric)
        } else {
            Self::identity(lcp.n())
        };
        (scaling, symmetric)
    }

    /// [`Self::equilibrate`] for a caller that has tested `m`'s symmetry already (`symmetric`:
    /// `m` equals its transpose exactly).
    pub fn equilibrate_known(m: &Mat<f64>, q: &[f64], symmetric: bool) -> Scaling {
        let n = q.len();
        let mut dr = vec![1.0_f64; n];
        let mut dc = vec![1.0_f64; n];
        let mut rn = vec![0.0_f64; n];
        let mut cn = vec![0.0_f64; n];
        for _sweep in 0..30 {
            rn.iter_mut().for_each(|v| *v = 0.0);
            for (j, col) in m.col_iter().enumerate() {
                let col = col.try_as_col_major().expect("an owned Mat is column-major").as_slice();
                cn[j] = sweep_column(col, &dr, dc[j], &mut rn);
            }
            if symmetric {
                cn.copy_from_slice(&rn);
            }
            let worst =
                rn.iter().chain(&cn).filter(|v| **v > 0.0).map(|v| v.log2().abs()).fold(0.0, f64::max);
            if worst <= 0.25 {
                break;
            }
            for i in 0..n {
                if rn[i] > 0.0 {
                    dr[i] /= rn[i].sqrt();
                }
                if cn[i] > 0.0 {
                    dc[i] /= cn[i].sqrt();
                }
            }
        }
        for v in dr.iter_mut().chain(dc.iter_mut()) {
            *v = pow2(*v);
        }
        if symmetric {
            dc.copy_from_slice(&dr);
        }
        let dq = q.iter().zip(&dr).map(|(a, b)| (a * b).abs()).fold(0.0, f64::max);
        let q_scale = if dq > 0.0 { pow2(1.0 / dq) } else { 1.0 };
        Scaling { row: dr, col: dc, q_scale }
    }

    /// $\tilde M = D_r M D_c$.
    pub fn scale_matrix(&self, m: &Mat<f64>) -> Mat<f64> {
        Mat::from_fn(m.nrows(), m.ncols(), |i, j| self.row[i] * m[(i, j)] * self.col[j])
    }

    /// $\tilde M = D_r M D_c$ without a copy: each entry is formed when it is read, with the
    /// same expression as [`Self::scale_matrix`] (exact anyway: the factors are powers of two).
    pub fn view<'a>(&'a self, m: &'a Mat<f64>) -> Scaled<'a> {
        Scaled { m, s: self }
    }

    /// $\tilde q = \sigma D_r q$.
    pub fn scale_q(&self, q: &[f64]) -> Vec<f64> {
        q.iter().zip(&self.row).map(|(v, r)| self.q_scale * r * v).collect()
    }

    /// $z = D_c \tilde z / \sigma$.
    pub fn unscale_z(&self, zt: &[f64]) -> Vec<f64> {
        zt.iter().zip(&self.col).map(|(v, c)| c * v / self.q_scale).collect()
    }

    /// $w = D_r^{-1} \tilde w / \sigma$.
    pub fn unscale_w(&self, wt: &[f64]) -> Vec<f64> {
        wt.iter().zip(&self.row).map(|(v, r)| v / (r * self.q_scale)).collect()
    }
}

/// $\tilde M = D_r M D_c$ read through the unscaled $M$ ([`Scaling::view`]): the pivoting
/// solvers read a column per step and a few principal blocks, never all of $\tilde M$, so an
/// $n^2$ copy is not made.
#[derive(Clone, Copy)]
pub struct Scaled<'a> {
    m: &'a Mat<f64>,
    s: &'a Scaling,
}

impl Scaled<'_> {
    /// $\tilde M_{ij}$.
    #[inline]
    pub fn at(&self, i: usize, j: usize) -> f64 {
        self.s.row[i] * self.m[(i, j)] * self.s.col[j]
    }

    /// Column $j$ of $\tilde M$ into `out` (length n).
    pub fn col_into(&self, j: usize, out: &mut [f64]) {
        let cj = self.s.col[j];
        for ((o, m), r) in out.iter_mut().zip(self.m.col(j).iter()).zip(&self.s.row) {
            *o = r * m * cj;
        }
    }

    /// The order n.
    pub fn n(&self) -> usize {
        self.m.nrows()
    }

    /// $\lVert \tilde M \rVert_\infty$ (largest absolute row sum).
    pub fn norm_inf(&self) -> f64 {
        let n = self.n();
        let mut sums = vec![0.0_f64; n];
        let mut col = vec![0.0; n];
        for j in 0..n {
            self.col_into(j, &mut col);
            sums.iter_mut().zip(&col).for_each(|(s, v)| *s += v.abs());
        }
        sums.into_iter().fold(0.0, f64::max)
    }
}

/// One column of a Ruiz sweep: `a_i = |m_i| · dr_i · dc`, `rn_i ← max(rn_i, a_i)`; returns
/// `max_i a_i`. Four lanes and plain comparisons (the entries are finite: [`super::Lcp::check`]),
/// so it vectorizes; the maxima are those of a scalar loop exactly.
#[inline]
fn sweep_column(col: &[f64], dr: &[f64], dc: f64, rn: &mut [f64]) -> f64 {
    let mut lane = [0.0_f64; 4];
    let mut chunks = col.chunks_exact(4).zip(dr.chunks_exact(4)).zip(rn.chunks_exact_mut(4));
    for ((m, d), r) in &mut chunks {
        for k in 0..4 {
            let a = m[k].abs() * d[k] * dc;
            lane[k] = if a > lane[k] { a } else { lane[k] };
            r[k] = if a > r[k] { a } else { r[k] };
        }
    }
    let tail = col.len() / 4 * 4;
    let mut cmax = lane.iter().fold(0.0_f64, |a, &b| if b > a { b } else { a });
    for i in tail..col.len() {
        let a = col[i].abs() * dr[i] * dc;
        cmax = if a > cmax { a } else { cmax };
        rn[i] = if a > rn[i] { a } else { rn[i] };
    }
    cmax
}

/// The power of two nearest to `v > 0` (in the log sense).
fn pow2(v: f64) -> f64 {
    let e = v.log2().round().clamp(-1000.0, 1000.0);
    2.0_f64.powi(e as i32)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equilibrates_independent_row_and_column_units() {
        // D_r B D_c with D_r = diag(1e6, 1, 1e-6), D_c = diag(1e-6, 1e3, 1): Ruiz must undo both
        // up to powers of two and a balancing diagonal similarity
        let base = faer::mat![[4.0, 1.0, 0.5], [1.0, 3.0, 1.0], [0.5, -1.0, 2.0]];
        let (dr, dc) = ([1e6, 1.0, 1e-6], [1e-6, 1e3, 1.0]);
        let m = Mat::from_fn(3, 3, |i, j| dr[i] * base[(i, j)] * dc[j]);
        let s = Scaling::equilibrate(&m, &[1.0, 1.0, 1.0]);
        let mt = s.scale_matrix(&m);
        let big = (0..3).flat_map(|i| (0..3).map(move |j| (i, j)));
        let max = big.clone().fold(0.0_f64, |a, (i, j)| a.max(mt[(i, j)].abs()));
        let min_diag = (0..3).fold(f64::INFINITY, |a, i| a.min(mt[(i, i)].abs()));
        assert!(max <= 4.0 && min_diag >= 1.0 / 64.0, "{mt:?}");
    }

    #[test]
    fn equilibrates_a_badly_scaled_spd_matrix() {
        // D M D with D = diag(1e5, 1, 1e-4) of an O(1) SPD matrix: Ruiz must undo D up to
        // powers of two, leaving all entries within [2^-2, 2^2] of 1 on the diagonal.
        let base = faer::mat![[2.0, -1.0, 0.0], [-1.0, 2.0, -1.0], [0.0, -1.0, 2.0]];
        let dd = [1e5, 1.0, 1e-4];
        let m = Mat::from_fn(3, 3, |i, j| dd[i] * base[(i, j)] * dd[j]);
        let s = Scaling::equilibrate(&m, &[1.0, -1e3, 1e-7]);
        let mt = s.scale_matrix(&m);
        for i in 0..3 {
            assert!(mt[(i, i)] > 0.25 && mt[(i, i)] <= 4.0, "{:?}", mt);
        }
        assert_eq!(s.row, s.col);
        let qt = s.scale_q(&[1.0, -1e3, 1e-7]);
        let nq = qt.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
        assert!((0.5..=2.0).contains(&nq));
        // round trip is exact (powers of two)
        let z = [3.0, 1e-3, 7e4];
        let zt: Vec<f64> = z.iter().zip(&s.col).map(|(v, c)| s.q_scale * v / c).collect();
        assert_eq!(s.unscale_z(&zt), z.to_vec());
    }
}
