//! The tableau of Lemke's method: $B^{-1}$ by its *active* columns (column $k$ is the unit
//! column $e_k$ until row $k$ is a pivot row), the basic values $\bar b = B^{-1}\tilde q$, the
//! basis; the pivot (a rank-1 update fused with the next entering column) and the mixed-LCP start
//! block (a principal pivot on $\tilde M_{FF}$).

use super::lex_rows::LexRows;
use crate::lcp::{Basic, Scaled, Scaling, Var};
use faer::linalg::solvers::DenseSolveCore;
use faer::Mat;

/// "no slot / no row".
pub(super) const NONE: usize = usize::MAX;

/// A refactored basis whose LU has min |uᵢᵢ| ≤ `SINGULAR_PIVOT_REL` · max |uᵢᵢ| (≈ 45 ε) is
/// numerically singular: a ratio of pivots of one factorization, independent of n and of units.
pub(super) const SINGULAR_PIVOT_REL: f64 = 1e-14;

/// The tableau: `B⁻¹` by its columns that are not unit columns, the basic values, the basis.
///
/// Column $k$ of $B^{-1}$ is $e_k$ until row $k$ is a pivot row (or a start block or a
/// refactorization writes it): a pivot on row $r$ adds the multiple $-c/c_r$ of row $r$ to
/// the others, and row $r$ is zero outside the columns already written and its own. So only
/// the *active* columns are stored, each contiguous, and a pivot costs one pass over them
/// ($n \times$ their count, not $n^2$): after Table 1's start block of 315 columns, 79 pivots
/// reach 394 of 632. The entries kept are the eager tableau's, bit for bit (the same
/// products and differences); only the entering column's sums run in another order.
pub(super) struct Tableau<'a> {
    pub(super) n: usize,
    /// scaled M
    pub(super) mt: Scaled<'a>,
    pub(super) qt: &'a [f64],
    /// scaled covering vector
    pub(super) d: Vec<f64>,
    /// the active columns of `B⁻¹`, `n` entries each, in the order of `active`
    pub(super) cols: Vec<f64>,
    /// the column index of each stored column
    pub(super) active: Vec<usize>,
    /// the storage slot of column k, or `NONE` (column k of `B⁻¹` is `e_k`)
    pub(super) slot: Vec<usize>,
    /// basic values `B⁻¹ q̃`
    pub(super) b: Vec<f64>,
    /// basic variable of each row
    pub(super) basis: Vec<Var>,
    pub(super) row_of_z: Vec<usize>,
    pub(super) row_z0: usize,
    /// entering column `B⁻¹ a_e`
    pub(super) c: Vec<f64>,
    /// next entering column, computed during the pivot
    pub(super) c_next: Vec<f64>,
    /// scratch: a column of `M̃` (contiguous)
    pub(super) mcol: Vec<f64>,
    /// scratch: two rows of `B⁻¹` for the lexicographic rule of the plain start
    pub(super) lex_a: Vec<f64>,
    pub(super) lex_b: Vec<f64>,
    /// the start block F ([`Tableau::start_block`]; empty: the basis {w}); `in_start[j]`:
    /// j ∈ F, so column j of the start basis B₀ is −M̃_{:,j} instead of e_j
    pub(super) start: Vec<usize>,
    pub(super) in_start: Vec<bool>,
    /// the transformed tableau `B⁻¹ B₀`, kept only after a start block (for the
    /// lexicographic rule), its rows brought up to date when compared ([`LexRows`])
    pub(super) ut: Option<LexRows>,
}

impl<'a> Tableau<'a> {
    pub(super) fn new(mt: Scaled<'a>, qt: &'a [f64], d: Vec<f64>) -> Tableau<'a> {
        let n = qt.len();
        Tableau {
            n,
            mt,
            qt,
            d,
            // reserved, not touched: only the columns that become active are written
            cols: Vec::with_capacity(n * n),
            active: Vec::new(),
            slot: vec![NONE; n],
            b: qt.to_vec(),
            basis: (0..n).map(Var::W).collect(),
            row_of_z: vec![NONE; n],
            row_z0: NONE,
            c: vec![0.0; n],
            c_next: vec![0.0; n],
            mcol: vec![0.0; n],
            lex_a: Vec::new(),
            lex_b: Vec::new(),
            start: Vec::new(),
            in_start: vec![false; n],
            ut: None,
        }
    }

    /// Stores column k of `B⁻¹` (still `e_k`) as an active column.
    pub(super) fn activate(&mut self, k: usize) {
        debug_assert_eq!(self.slot[k], NONE);
        let n = self.n;
        self.slot[k] = self.active.len();
        self.active.push(k);
        let at = self.cols.len();
        self.cols.resize(at + n, 0.0);
        self.cols[at + k] = 1.0;
    }

    /// `out = −B⁻¹ v`: `−v_i` from the unit columns, minus the active columns times their `v_k`.
    pub(super) fn minus_binv_times(&self, v: &[f64], out: &mut [f64]) {
        let n = self.n;
        for (i, o) in out.iter_mut().enumerate() {
            *o = if self.slot[i] == NONE { -v[i] } else { 0.0 };
        }
        for (col, &k) in self.cols.chunks_exact(n).zip(&self.active) {
            let f = v[k];
            if f != 0.0 {
                out.iter_mut().zip(col).for_each(|(o, x)| *o -= x * f);
            }
        }
    }

    /// Row i of `B⁻¹` into `out`.
    pub(super) fn row_into(&self, i: usize, out: &mut Vec<f64>) {
        let n = self.n;
        out.clear();
        out.extend((0..n).map(|k| match self.slot[k] {
            NONE => f64::from(u8::from(i == k)),
            s => self.cols[s * n + i],
        }));
    }

    /// The mixed-LCP start: pivot the variables $z_F$ of `block` into the basis at once, each
    /// in place of its complement $w_j$ — the principal pivot on $\tilde M_{FF}$. With
    /// $N$ the other rows, $P = -\tilde M_{FF}$ and $Q = -\tilde M_{NF}$ the start basis and its
    /// inverse are
    ///
    /// $$ B_0 = \begin{bmatrix} P & 0\\ Q & I\end{bmatrix},\qquad
    ///    B_0^{-1} = \begin{bmatrix} P^{-1} & 0\\ -QP^{-1} & I\end{bmatrix}
    ///    \quad\text{(rows and columns } F, N\text{)}, $$
    ///
    /// one dense LU of order |F| and one product, instead of |F| pivots of order n each; the
    /// columns F of $B_0^{-1}$ are the active ones, the columns N stay unit columns.
    /// Lemke's method then runs on the principal pivot transform
    /// $(B_0^{-1}\tilde q, \ldots)$ of the LCP, whose class it keeps (a principal pivot
    /// transform of a positive semidefinite matrix is positive semidefinite: Cottle, Pang &
    /// Stone 1992, §4.1), from that transform's basis {w}: the covering vector is all ones *in
    /// the transformed problem*, $\tilde d = B_0\mathbf 1$, and the lexicographic rule compares
    /// the rows of $B^{-1}B_0$ (the transformed tableau, [`Self::lex_less`]), so the anti-cycling
    /// argument is the one of the plain start (the transformed tableau $B^{-1}B_0$ takes the same
    /// row operations as $B^{-1}$, applied to a row only when the rule reads it: [`LexRows`]). `false` (and the basis {w} kept) when
    /// $\tilde M_{FF}$ is numerically singular (pivot ratio of its LU ≤ [`SINGULAR_PIVOT_REL`])
    /// or the block has a repeated or out-of-range index.
    pub(super) fn start_block(&mut self, block: &[usize]) -> bool {
        let n = self.n;
        let f = block.len();
        let mut in_start = vec![false; n];
        for &j in block {
            if j >= n || in_start[j] {
                return false;
            }
            in_start[j] = true;
        }
        if f == 0 {
            return false;
        }
        let rest: Vec<usize> = (0..n).filter(|&i| !in_start[i]).collect();
        let mt = self.mt;
        let p = Mat::from_fn(f, f, |a, b| -mt.at(block[a], block[b]));
        let lu = p.partial_piv_lu();
        let udiag = lu.U();
        let dmax = (0..f).fold(0.0_f64, |a, i| a.max(udiag[(i, i)].abs()));
        let dmin = (0..f).fold(f64::INFINITY, |a, i| a.min(udiag[(i, i)].abs()));
        if dmin.is_nan() || dmin <= SINGULAR_PIVOT_REL * dmax {
            return false;
        }
        let pinv = lu.inverse();
        // −Q P⁻¹ = M̃_{NF} P⁻¹
        let mnf = Mat::from_fn(rest.len(), f, |a, b| mt.at(rest[a], block[b]));
        let qp = &mnf * &pinv;
        if !(pinv.col_iter().all(|c| c.iter().all(|v| v.is_finite()))
            && qp.col_iter().all(|c| c.iter().all(|v| v.is_finite())))
        {
            return false;
        }
        // the columns F of B₀⁻¹: P⁻¹ on the rows F, M̃_{NF} P⁻¹ on the rows N
        self.cols.clear();
        self.active.clear();
        self.slot.iter_mut().for_each(|s| *s = NONE);
        for (b, &k) in block.iter().enumerate() {
            self.slot[k] = b;
            self.active.push(k);
            let at = self.cols.len();
            self.cols.resize(at + n, 0.0);
            let col = &mut self.cols[at..];
            for (&i, v) in block.iter().zip(pinv.col(b).iter()) {
                col[i] = *v;
            }
            for (&i, v) in rest.iter().zip(qp.col(b).iter()) {
                col[i] = *v;
            }
        }
        let mut b = vec![0.0; n];
        self.minus_binv_times(self.qt, &mut b);
        self.b = b.into_iter().map(|v| -v).collect();
        // d̃ = B₀ 1: −M̃_{:,F} 1 + 1_N
        let mut d = vec![0.0; n];
        for &k in block {
            mt.col_into(k, &mut self.mcol);
            d.iter_mut().zip(&self.mcol).for_each(|(d, m)| *d -= m);
        }
        for &i in &rest {
            d[i] += 1.0;
        }
        self.d = d;
        for &j in block {
            self.basis[j] = Var::Z(j);
            self.row_of_z[j] = j;
        }
        self.ut = Some(LexRows::identity(n));
        self.start = block.to_vec();
        self.in_start = in_start;
        true
    }

    /// Sets `c = B⁻¹ a_e` for the entering variable from scratch (`O(n ×` active columns`)`).
    pub(super) fn column(&mut self, e: Var) {
        let n = self.n;
        let mut c = std::mem::take(&mut self.c);
        match e {
            Var::W(j) => match self.slot[j] {
                NONE => {
                    c.iter_mut().for_each(|v| *v = 0.0);
                    c[j] = 1.0;
                }
                s => c.copy_from_slice(&self.cols[s * n..(s + 1) * n]),
            },
            Var::Z(j) => {
                self.mt.col_into(j, &mut self.mcol);
                self.minus_binv_times(&self.mcol, &mut c);
            }
            Var::Z0 => self.minus_binv_times(&self.d, &mut c),
        }
        self.c = c;
    }

    /// Pivot on row `r` with entering `e` (column in `self.c`); if `next` is a `z_j`, its column
    /// `−B'⁻¹ M̃_{:,j}` is computed into `self.c` during the same pass over the active columns.
    pub(super) fn pivot(&mut self, r: usize, e: Var, next: Option<Var>) {
        let n = self.n;
        let inv = 1.0 / self.c[r];
        if let Some(w) = &mut self.ut {
            // the transformed tableau B⁻¹B₀: the same row operation, recorded ([`LexRows`])
            w.pivot(r, &self.c, inv);
        }
        if self.slot[r] == NONE {
            // row r's unit entry spreads into column r
            self.activate(r);
        }
        let br = self.b[r] * inv;
        for (i, (b, c)) in self.b.iter_mut().zip(&self.c).enumerate() {
            if i != r && *c != 0.0 {
                *b -= c * br;
            }
        }
        self.b[r] = br;
        let fused = match next {
            Some(Var::Z(j)) => {
                self.mt.col_into(j, &mut self.mcol);
                for (i, o) in self.c_next.iter_mut().enumerate() {
                    *o = if self.slot[i] == NONE { -self.mcol[i] } else { 0.0 };
                }
                true
            }
            _ => false,
        };
        // row r of B⁻¹ is zero outside the active columns: new row r = row r / c_r, every
        // other row i loses c_i times it, one active column at a time
        let (c_lo, c_hi) = (&self.c[..r], &self.c[r + 1..]);
        for (col, &k) in self.cols.chunks_exact_mut(n).zip(&self.active) {
            let f = col[r] * inv;
            let (lo, rest) = col.split_at_mut(r);
            let (mid, hi) = rest.split_at_mut(1);
            if f != 0.0 {
                lo.iter_mut().zip(c_lo).for_each(|(x, c)| *x -= c * f);
                hi.iter_mut().zip(c_hi).for_each(|(x, c)| *x -= c * f);
            }
            mid[0] = f;
            if fused {
                let m = self.mcol[k];
                if m != 0.0 {
                    self.c_next.iter_mut().zip(col.iter()).for_each(|(o, x)| *o -= x * m);
                }
            }
        }
        // basis bookkeeping
        match self.basis[r] {
            Var::Z(j) => self.row_of_z[j] = NONE,
            Var::Z0 => self.row_z0 = NONE,
            Var::W(_) => {}
        }
        self.basis[r] = e;
        match e {
            Var::Z(j) => self.row_of_z[j] = r,
            Var::Z0 => self.row_z0 = r,
            Var::W(_) => {}
        }
        if fused {
            std::mem::swap(&mut self.c, &mut self.c_next);
        }
    }

    pub(super) fn complementary_basis(&self) -> Vec<Basic> {
        self.row_of_z.iter().map(|&r| if r == NONE { Basic::W } else { Basic::Z }).collect()
    }

    pub(super) fn z0_value(&self) -> f64 {
        if self.row_z0 == NONE {
            0.0
        } else {
            self.b[self.row_z0]
        }
    }

    /// The current basic point in the caller's units (not a solution while z0 is basic).
    pub(super) fn current_point(&self, s: &Scaling) -> (Vec<f64>, Vec<f64>) {
        let n = self.n;
        let mut zt = vec![0.0; n];
        let mut wt = vec![0.0; n];
        for (r, v) in self.basis.iter().enumerate() {
            match v {
                Var::Z(j) => zt[*j] = self.b[r],
                Var::W(j) => wt[*j] = self.b[r],
                Var::Z0 => {}
            }
        }
        (s.unscale_z(&zt), s.unscale_w(&wt))
    }
}
