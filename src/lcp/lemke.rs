//! Lemke's complementary pivoting method (Lemke 1965; Cottle, Pang & Stone 1992, §4.4 "Scheme I";
//! Murty 1988, ch. 2).
//!
//! With a covering vector $d > 0$ and an artificial variable $z_0$, Lemke pivots on the
//! augmented system
//!
//! $$ I w - \tilde M z - \tilde d z_0 = \tilde q, \qquad w, z, z_0 \ge 0,\quad z^\top w = 0, $$
//!
//! in equilibrated units ([`super::scaling`]: Ruiz, symmetric $D M D$ for symmetric $M$;
//! the path equals Lemke's on $(q, M)$ with covering vector $D_r^{-1}\tilde d$, so the class
//! guarantees are untouched). Start from the basis $\{w\}$ (if $q \ge 0$ that is
//! the solution $z = 0$, $w = q$, and nothing is pivoted). Otherwise $z_0$ enters and the most
//! negative $\tilde q_r / \tilde d_r$ row leaves, making the basis feasible; from then on the
//! *complement* of the variable that just left enters, and the minimum-ratio test picks the row
//! that leaves. The path ends when $z_0$ leaves (the basis is complementary: a solution), when
//! the entering column has no positive entry (a secondary ray), or at the pivot cap.
//!
//! # Tableau
//! $B^{-1}$ is kept by its *active* columns, together with $\bar b = B^{-1}\tilde q$: column $k$
//! of $B^{-1}$ is the unit column $e_k$ until row $k$ is a pivot row (or a start block or a
//! refactorization writes it), so only the others are stored, each contiguous. A pivot on row $r$
//! with entering column $c = B^{-1} a_e$ is the rank-1 update
//! $\text{row}_r \leftarrow \text{row}_r / c_r$, $\text{row}_i \leftarrow \text{row}_i - c_i\,\text{row}_r$,
//! applied column by column to the active columns (row $r$ is zero elsewhere; column $r$ becomes
//! active). The next entering column (the complement of the leaving variable) is
//! $-B^{-1}\tilde M_{:,j}$ for a $z_j$, or column $j$ of $B^{-1}$ for a $w_j$; the matrix–vector
//! product is fused into the update, so a pivot is one pass over the active columns
//! ($\approx 4n\,a$ flops for $a$ of them) and allocates nothing. $\tilde M$ is never copied: its
//! entries are formed from $M$ when read ([`super::Scaled`]), a column per pivot. After a start
//! block the lexicographic rule reads the rows of $B^{-1}B_0$ instead; each pivot records its row
//! operation on them (2n numbers) and a row replays the operations it missed when read
//! (`LexRows`: the same values bit for bit, and a row never read is not stored). Table 1 by
//! formulation 1 (order 632, start block of 302): 69 pivots over at most 371 active columns;
//! whole run 48 → 29 ms against the dense row-major tableau (with K assembled in place).
//!
//! # Ratio test
//! Rows with $c_i > \text{tol\_pivot}\cdot\lVert c\rVert_\infty$ are eligible. Candidates are
//! the rows within a Harris window of the minimum ratio,
//! $\bar b_i / c_i \le \min_k (\bar b_k + \delta)/c_k$, $\delta = \text{tol\_zero}\cdot\max(1, \lVert\bar b\rVert_\infty)$.
//! If $z_0$'s row is a candidate, **$z_0$ leaves** (the point reached is a solution; letting
//! another degenerate row leave instead keeps $z_0$ basic at level 0 and walks on, or cycles).
//! Otherwise the **lexicographic** rule picks the candidate whose row of $B^{-1}/c_i$ is
//! lexicographically smallest; the rows of $[\bar b, B^{-1}]$ then stay lexicographically positive,
//! no basis repeats, and the method terminates on degenerate problems (CPS 1992, §4.9). With
//! `lexicographic = false` the first candidate row is taken instead (may cycle: for tests).
//!
//! # Termination, recompute, certificate
//! On termination with $z_0$ out, the final complementary basis is solved afresh
//! (`principal::point`: a factorization of the principal block plus one step of iterative
//! refinement in the caller's units) and certified; a numerically singular final block or a
//! failed certificate is [`Status::NumericalBreakdown`]. When no row blocks the entering
//! variable, $B$ is first refactored from scratch and the entering column recomputed: a "ray"
//! that disappears was round-off (pivoting continues); one that stays from a *feasible* basis is
//! a secondary ray, reported with the entering variable, the ray direction, a Farkas vector when
//! the ray yields one, and whether the symmetric part of $M$ is PSD (then $M$ is copositive-plus
//! and the ray proves infeasibility: CPS 1992, Thm 4.4.13); one that stays from an *infeasible*
//! basis (a basic value below $-10^{-9}$ relative) is a breakdown, never "unbounded". If the basic
//! values drift below that bound while pivoting, the tableau is refactored; values then within the
//! fresh solve's forward-error bound $16\,\varepsilon\,\kappa_\infty(B)$ of zero are zero; if they
//! are still infeasible beyond it, the path is lost: breakdown.

use super::principal;
use super::{Basic, Info, Lcp, Ray, Scaled, Scaling, Settings, Solution, SolverKind, Status, Var};
use crate::sparse::norm_inf;
use faer::linalg::solvers::{DenseSolveCore, Solve};
use faer::{Mat, Side};

const NONE: usize = usize::MAX;

/// Basic values below `−DRIFT · max(1, ‖b̄‖∞)` mean the tableau drifted (refactor) or the path was
/// lost (breakdown); the Harris window allows at most `tol_zero` per pivot.
///
/// Fixed, not scaled with n: it is already relative to ‖b̄‖∞ and tests one entry at a time, and
/// it is a *trigger* — a refactorization recomputes b̄ = B⁻¹q from scratch, after which the
/// accepted round-off is the order- and conditioning-dependent bound `ROUNDOFF_GAMMA · ε · κ∞(B)`
/// (DRIFT only floors it). 1e-9 sits far above the drift of a well-conditioned tableau over
/// thousands of pivots (≈ pivots · ε · growth ≲ 1e-11 on the golden cases) and far below any
/// violation a certificate would accept as solved.
const DRIFT: f64 = 1e-9;

/// After a fresh factorization, basic values within `ROUNDOFF_GAMMA · ε · κ∞(B)` (relative) of
/// zero are zero to working precision (the forward-error bound of a backward-stable solve).
const ROUNDOFF_GAMMA: f64 = 16.0;

/// Two entries of the lexicographic ratio rows tie when they differ by at most `LEX_TIE_REL`
/// of the larger plus `LEX_TIE_FLOOR` times the rows' ∞-norm. Both are relative to the rows' own
/// magnitudes (unit-free) and compare single entries, not sums over n terms, so they are not
/// scaled with the order: the round-off of one entry of B⁻¹ is set by the basis' conditioning,
/// which the refactorization on [`DRIFT`] bounds, not by n. A tie decided the other way only
/// changes which of two (near-)degenerate rows leaves; the result is certified either way.
const LEX_TIE_REL: f64 = 1e-9;
/// See [`LEX_TIE_REL`].
const LEX_TIE_FLOOR: f64 = 1e-14;

/// A refactored basis whose LU has min |uᵢᵢ| ≤ `SINGULAR_PIVOT_REL` · max |uᵢᵢ| (≈ 45 ε) is
/// numerically singular: a ratio of pivots of one factorization, independent of n and of units.
const SINGULAR_PIVOT_REL: f64 = 1e-14;

/// Runs Lemke's method on `lcp` (already validated).
pub(crate) fn solve(lcp: &Lcp, settings: &Settings) -> Solution {
    let n = lcp.n();
    if lcp.q.iter().all(|v| *v >= 0.0) {
        let info = Info {
            basis: Some(vec![Basic::W; n]),
            diagnosis: "q ≥ 0: z = 0, w = q is the solution (no pivot)".into(),
            ..Info::default()
        };
        return Solution::certified(
            lcp,
            settings,
            Status::Solved,
            Status::NumericalBreakdown,
            vec![0.0; n],
            lcp.q.clone(),
            SolverKind::Lemke,
            0,
            info,
        );
    }
    let (scaling, symmetric) = Scaling::for_solver(lcp, settings.equilibrate);
    let mt = scaling.view(&lcp.m);
    let qt = scaling.scale_q(&lcp.q);
    let mut d = match &settings.covering {
        None => vec![1.0; n],
        Some(d) => d.iter().zip(&scaling.row).map(|(a, r)| a * r).collect(),
    };
    let dmax = norm_inf(&d);
    d.iter_mut().for_each(|v| *v /= dmax);

    let mut t = Tableau::new(mt, &qt, d);
    // the mixed-LCP start: the caller's block of z pivoted in at once (a principal pivot)
    let started = match &settings.start {
        Some(block) if settings.covering.is_none() => t.start_block(block),
        _ => false,
    };
    let cap = settings.pivot_cap(n);
    let mut pivots = 0usize;
    let mut min_pivot = f64::INFINITY;
    let mut refactors = 0usize;
    let mut just_refactored = false;
    let mut entering = Var::Z0;
    t.column(entering);
    // a start basis already feasible is complementary: the solution, without a pivot
    let solved_at_start = started && t.b.iter().all(|v| *v >= 0.0);
    let ending: Ending = if solved_at_start {
        Ending::Solved
    } else {
        loop {
            crate::cancel::check();
            if pivots >= cap {
                break Ending::Cap;
            }
            let first = entering == Var::Z0;
            if !t.c.iter().all(|v| v.is_finite()) {
                break Ending::Breakdown("the entering column became non-finite".into());
            }
            let Some((r, pivot_ratio)) = t.choose_row(first, settings) else {
                if !just_refactored {
                    // confirm on a fresh factorization of the basis before believing a ray
                    if !t.refactor() {
                        break Ending::Breakdown(
                            "no blocking row, and the basis is numerically singular".into(),
                        );
                    }
                    refactors += 1;
                    just_refactored = true;
                    t.column(entering);
                    continue;
                }
                // a ray is only a ray from a feasible basis; otherwise the path was lost
                let scale = norm_inf(&t.b).max(1.0);
                let worst = t.b.iter().fold(0.0_f64, |a, v| a.min(*v));
                if worst < -DRIFT * scale {
                    break Ending::Breakdown(format!(
                        "no blocking row, but the basis is infeasible (a basic variable is \
                     {worst:.3e} relative to {scale:.3e}): the pivot path was lost to round-off"
                    ));
                }
                break Ending::Ray(entering);
            };
            let leaving = t.basis[r];
            let next = match leaving {
                Var::Z0 => None,
                Var::W(i) => Some(Var::Z(i)),
                Var::Z(i) => Some(Var::W(i)),
            };
            t.pivot(r, entering, next);
            pivots += 1;
            just_refactored = false;
            min_pivot = min_pivot.min(pivot_ratio);
            if !t.b.iter().all(|v| v.is_finite()) {
                break Ending::Breakdown("the basic values became non-finite".into());
            }
            let Some(e) = next else {
                break Ending::Solved;
            };
            entering = e;
            let scale = norm_inf(&t.b).max(1.0);
            let worst = t.b.iter().fold(0.0_f64, |a, v| a.min(*v));
            if worst < -DRIFT * scale {
                if !t.refactor() {
                    break Ending::Breakdown(
                        "the basis became singular while pivoting (refactorization failed)".into(),
                    );
                }
                refactors += 1;
                let worst = t.b.iter().fold(0.0_f64, |a, v| a.min(*v));
                let bscale = norm_inf(&t.b).max(1.0);
                let noise = (ROUNDOFF_GAMMA * f64::EPSILON * t.condition()).max(DRIFT);
                if worst >= -noise * bscale {
                    // numerically zero: below the forward-error bound of the fresh solve
                    t.b.iter_mut().for_each(|v| *v = v.max(0.0));
                }
                let worst = t.b.iter().fold(0.0_f64, |a, v| a.min(*v));
                if worst < -DRIFT * bscale {
                    break Ending::Breakdown(format!(
                        "the pivot path lost feasibility: after refactoring, a basic variable is \
                     {worst:.3e} (relative to {scale:.3e}), beyond the round-off bound {noise:.1e} \
                     of the basis (condition {:.1e})",
                        t.condition()
                    ));
                }
                t.column(entering);
            } else if let Some(w @ Var::W(_)) = next {
                t.column(w);
            }
        }
    };

    if started && !matches!(ending, Ending::Solved) {
        // the start block is a guess: a path from it that does not reach a solution (a
        // near-singular basis on the way, as when the guessed contact set leaves a free plate's
        // rigid modes unrestrained; the cap; a ray) is abandoned for the plain path from {w},
        // whose ending — and its ray diagnosis — is the answer
        let why = match &ending {
            Ending::Breakdown(why) => why.clone(),
            Ending::Ray(e) => format!("a ray with {e} entering"),
            _ => format!("the pivot cap ({cap})"),
        };
        let mut sol = solve(lcp, &Settings { start: None, ..settings.clone() });
        sol.pivots += pivots;
        sol.info.diagnosis = format!(
            "the path from the start block of {} z variable(s) ended after {pivots} pivots ({why}); \
             from the basis {{w}}: {}",
            t.start.len(),
            sol.info.diagnosis
        );
        return sol;
    }
    let info = Info {
        scaling: Some(scaling.clone()),
        min_pivot: min_pivot.is_finite().then_some(min_pivot),
        ..Info::default()
    };
    let refac = match (refactors, started) {
        (0, false) => String::new(),
        (0, true) => format!(" from the start block of {} z variable(s)", t.start.len()),
        (k, false) => format!(" ({k} refactorization(s) of the basis)"),
        (k, true) => {
            format!(
                " from the start block of {} z variable(s) ({k} refactorization(s) of the basis)",
                t.start.len()
            )
        }
    };
    match ending {
        Ending::Solved => {
            let basis = t.complementary_basis();
            let p = principal::point(lcp, mt, &qt, &scaling, &basis, symmetric);
            let (claimed, diagnosis) = if p.singular() {
                (
                    Status::NumericalBreakdown,
                    format!(
                        "z0 left the basis after {pivots} pivots{refac}, but the final \
                         complementary basis is numerically singular (pivot ratio {:.1e})",
                        p.pivot_ratio
                    ),
                )
            } else {
                (
                    Status::Solved,
                    format!(
                        "z0 left the basis after {pivots} pivots{refac}; the solution was recomputed \
                         from the final complementary basis (fresh factorization, one refinement step)"
                    ),
                )
            };
            let info = Info { basis: Some(basis), diagnosis, ..info };
            Solution::certified(
                lcp,
                settings,
                claimed,
                Status::NumericalBreakdown,
                p.z,
                p.w,
                SolverKind::Lemke,
                pivots,
                info,
            )
        }
        Ending::Cap => {
            let (z, w) = t.current_point(&scaling);
            Solution::certified(
                lcp,
                settings,
                Status::MaxPivots,
                Status::MaxPivots,
                z,
                w,
                SolverKind::Lemke,
                pivots,
                Info {
                    diagnosis: format!(
                        "stopped at the pivot cap ({cap}) with z0 = {:.3e} still basic{refac}",
                        t.z0_value() / scaling.q_scale
                    ),
                    ..info
                },
            )
        }
        Ending::Breakdown(why) => {
            let (z, w) = t.current_point(&scaling);
            Solution::certified(
                lcp,
                settings,
                Status::NumericalBreakdown,
                Status::NumericalBreakdown,
                z,
                w,
                SolverKind::Lemke,
                pivots,
                Info {
                    diagnosis: format!("numerical breakdown after {pivots} pivots: {why}{refac}"),
                    ..info
                },
            )
        }
        Ending::Ray(entering) => {
            let (z, w) = t.current_point(&scaling);
            let ray = t.ray(lcp, &scaling, entering, settings);
            let diagnosis = ray_diagnosis(&ray, pivots, t.z0_value() / scaling.q_scale);
            Solution::certified(
                lcp,
                settings,
                Status::RayTermination,
                Status::RayTermination,
                z,
                w,
                SolverKind::Lemke,
                pivots,
                Info { ray: Some(ray), diagnosis: format!("{diagnosis}{refac}"), ..info },
            )
        }
    }
}

enum Ending {
    Solved,
    Cap,
    Ray(Var),
    Breakdown(String),
}

/// The tableau: `B⁻¹` by its columns that are not unit columns, the basic values, the basis.
///
/// Column $k$ of $B^{-1}$ is $e_k$ until row $k$ is a pivot row (or a start block or a
/// refactorization writes it): a pivot on row $r$ adds the multiple $-c/c_r$ of row $r$ to
/// the others, and row $r$ is zero outside the columns already written and its own. So only
/// the *active* columns are stored, each contiguous, and a pivot costs one pass over them
/// ($n \times$ their count, not $n^2$): after Table 1's start block of 315 columns, 79 pivots
/// reach 394 of 632. The entries kept are the eager tableau's, bit for bit (the same
/// products and differences); only the entering column's sums run in another order.
struct Tableau<'a> {
    n: usize,
    /// scaled M
    mt: Scaled<'a>,
    qt: &'a [f64],
    /// scaled covering vector
    d: Vec<f64>,
    /// the active columns of `B⁻¹`, `n` entries each, in the order of `active`
    cols: Vec<f64>,
    /// the column index of each stored column
    active: Vec<usize>,
    /// the storage slot of column k, or `NONE` (column k of `B⁻¹` is `e_k`)
    slot: Vec<usize>,
    /// basic values `B⁻¹ q̃`
    b: Vec<f64>,
    /// basic variable of each row
    basis: Vec<Var>,
    row_of_z: Vec<usize>,
    row_z0: usize,
    /// entering column `B⁻¹ a_e`
    c: Vec<f64>,
    /// next entering column, computed during the pivot
    c_next: Vec<f64>,
    /// scratch: a column of `M̃` (contiguous)
    mcol: Vec<f64>,
    /// scratch: two rows of `B⁻¹` for the lexicographic rule of the plain start
    lex_a: Vec<f64>,
    lex_b: Vec<f64>,
    /// the start block F ([`Tableau::start_block`]; empty: the basis {w}); `in_start[j]`:
    /// j ∈ F, so column j of the start basis B₀ is −M̃_{:,j} instead of e_j
    start: Vec<usize>,
    in_start: Vec<bool>,
    /// the transformed tableau `B⁻¹ B₀`, kept only after a start block (for the
    /// lexicographic rule), its rows brought up to date when compared ([`LexRows`])
    ut: Option<LexRows>,
}

/// The rows of the transformed tableau $W = B^{-1}B_0$, updated lazily.
///
/// A pivot on row $r$ with entering column $c$ changes every row of $W$ by the same row
/// operation as $B^{-1}$: $W_r \leftarrow W_r / c_r$, $W_i \leftarrow W_i - c_i W_r'$. Only the
/// lexicographic rule reads $W$, and only the rows of the few candidates of a tied ratio test,
/// so each pivot applies its operation to the pivot row alone and records it ($c$ and the new
/// pivot row $W_r'$); any other row replays the operations it missed, in order, when it is
/// read. A row so replayed has exactly the values (bit for bit) it would have had with every
/// operation applied at once — the same operations on the same numbers in the same order —
/// so the pivot path is unchanged, and a pivot costs one pass over $B^{-1}$ instead of two.
/// The record is bounded by the size of $W$ itself (`n / 2` operations of `2n` numbers); when
/// full, every row is brought up to date and the record emptied. A row never read is not
/// stored (it is still $e_i$): Table 1's 75 pivots read a few dozen of W's 632 rows.
struct LexRows {
    n: usize,
    /// the rows of W; row i holds the operations before `version[i]`; an empty row is still
    /// `e_i` with no operation applied (only while `base == 0`)
    rows: Vec<Vec<f64>>,
    version: Vec<usize>,
    /// the operations `base..base + ops.len()`
    ops: Vec<RowOp>,
    base: usize,
}

/// One pivot's row operation on W: the pivot row's index, the entering column, the new pivot row.
struct RowOp {
    r: usize,
    c: Vec<f64>,
    prow: Vec<f64>,
}

impl LexRows {
    fn identity(n: usize) -> LexRows {
        LexRows { n, rows: vec![Vec::new(); n], version: vec![0; n], ops: Vec::new(), base: 0 }
    }

    fn now(&self) -> usize {
        self.base + self.ops.len()
    }

    /// Row i (current after [`Self::bring`]).
    fn row(&self, i: usize) -> &[f64] {
        &self.rows[i]
    }

    /// Replays on row `i` the operations it missed.
    fn bring(&mut self, i: usize) {
        let n = self.n;
        let now = self.now();
        if self.rows[i].is_empty() {
            debug_assert_eq!(self.base, 0, "rows are stored before the record is first emptied");
            self.rows[i] = vec![0.0; n];
            self.rows[i][i] = 1.0;
        }
        let row = &mut self.rows[i];
        for op in &self.ops[self.version[i] - self.base..] {
            debug_assert_ne!(op.r, i, "a pivot row is current after its pivot");
            let f = op.c[i];
            if f != 0.0 {
                axpy(row, f, &op.prow);
            }
        }
        self.version[i] = now;
    }

    /// The pivot on row `r` with entering column `c` (`inv` = 1 / c_r).
    fn pivot(&mut self, r: usize, c: &[f64], inv: f64) {
        let n = self.n;
        if self.ops.len() >= (n / 2).max(1) {
            (0..n).for_each(|i| self.bring(i));
            self.base = self.now();
            self.ops.clear();
        }
        self.bring(r);
        let prow: Vec<f64> = self.rows[r].iter().map(|x| x * inv).collect();
        self.rows[r].copy_from_slice(&prow);
        self.ops.push(RowOp { r, c: c.to_vec(), prow });
        self.version[r] = self.now();
    }

    /// W about to be replaced (a refactorization writes every row): every row stored, the
    /// record emptied.
    fn reset(&mut self) {
        let n = self.n;
        self.rows.iter_mut().filter(|r| r.is_empty()).for_each(|r| *r = vec![0.0; n]);
        self.base = self.now();
        self.ops.clear();
        self.version.iter_mut().for_each(|v| *v = self.base);
    }
}

impl<'a> Tableau<'a> {
    fn new(mt: Scaled<'a>, qt: &'a [f64], d: Vec<f64>) -> Tableau<'a> {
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
    fn activate(&mut self, k: usize) {
        debug_assert_eq!(self.slot[k], NONE);
        let n = self.n;
        self.slot[k] = self.active.len();
        self.active.push(k);
        let at = self.cols.len();
        self.cols.resize(at + n, 0.0);
        self.cols[at + k] = 1.0;
    }

    /// `out = −B⁻¹ v`: `−v_i` from the unit columns, minus the active columns times their `v_k`.
    fn minus_binv_times(&self, v: &[f64], out: &mut [f64]) {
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
    fn row_into(&self, i: usize, out: &mut Vec<f64>) {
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
    fn start_block(&mut self, block: &[usize]) -> bool {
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
    fn column(&mut self, e: Var) {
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

    /// The ratio test; `None` if no row is eligible (a ray). Returns the row and
    /// `|pivot| / ‖c‖∞`.
    fn choose_row(&mut self, first: bool, settings: &Settings) -> Option<(usize, f64)> {
        let n = self.n;
        // denominators: first step (z0 entering, c = −d̃ < 0) uses −c
        let sgn = if first { -1.0 } else { 1.0 };
        let cmax = norm_inf(&self.c);
        if cmax.is_nan() || cmax <= 0.0 {
            return None;
        }
        let ptol = settings.tol_pivot * cmax;
        let delta = settings.tol_zero * norm_inf(&self.b).max(1.0);
        let mut theta = f64::INFINITY;
        for i in 0..n {
            let s = sgn * self.c[i];
            if s > ptol {
                theta = theta.min((self.b[i] + delta) / s);
            }
        }
        if theta == f64::INFINITY {
            return None;
        }
        let ratio = |c: &[f64], i: usize| c[i].abs() / cmax;
        if !first && self.row_z0 != NONE {
            let r = self.row_z0;
            let s = self.c[r];
            if s > ptol && self.b[r] / s <= theta {
                return Some((r, ratio(&self.c, r)));
            }
        }
        let mut best = NONE;
        for i in 0..n {
            let s = sgn * self.c[i];
            if !(s > ptol && self.b[i] / s <= theta) {
                continue;
            }
            if best == NONE || (settings.lexicographic && self.lex_less(i, best, s, sgn * self.c[best])) {
                best = i;
            }
        }
        Some((best, ratio(&self.c, best)))
    }

    /// Is row `i` of `B⁻¹ / si` lexicographically smaller than row `k` of `B⁻¹ / sk`? Entries
    /// equal to a relative [`LEX_TIE_REL`] (with a floor of [`LEX_TIE_FLOOR`] times the rows' size) tie; a
    /// complete tie (impossible for nonsingular `B` in exact arithmetic) prefers the larger pivot.
    ///
    /// After a start block ([`Self::start_block`]) the rows compared are those of the
    /// transformed tableau $B^{-1}B_0$ (`ut`), as Lemke's rule on the transformed problem
    /// prescribes.
    fn lex_less(&mut self, i: usize, k: usize, si: f64, sk: f64) -> bool {
        let n = self.n;
        let (ri, rk): (&[f64], &[f64]) = match &mut self.ut {
            Some(w) => {
                w.bring(i);
                w.bring(k);
                (w.row(i), w.row(k))
            }
            None => {
                let (mut a, mut b) = (std::mem::take(&mut self.lex_a), std::mem::take(&mut self.lex_b));
                self.row_into(i, &mut a);
                self.row_into(k, &mut b);
                self.lex_a = a;
                self.lex_b = b;
                (&self.lex_a, &self.lex_b)
            }
        };
        let floor = LEX_TIE_FLOOR * (norm_inf(ri) / si).max(norm_inf(rk) / sk);
        for j in 0..n {
            let a = ri[j] / si;
            let b = rk[j] / sk;
            if (a - b).abs() > LEX_TIE_REL * a.abs().max(b.abs()) + floor {
                return a < b;
            }
        }
        si > sk
    }

    /// Pivot on row `r` with entering `e` (column in `self.c`); if `next` is a `z_j`, its column
    /// `−B'⁻¹ M̃_{:,j}` is computed into `self.c` during the same pass over the active columns.
    fn pivot(&mut self, r: usize, e: Var, next: Option<Var>) {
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

    /// Rebuilds `B⁻¹` (every column active) and `b̄` from the basis by a fresh LU; `false` if
    /// `B` is singular.
    fn refactor(&mut self) -> bool {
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
    fn condition(&self) -> f64 {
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

    fn complementary_basis(&self) -> Vec<Basic> {
        self.row_of_z.iter().map(|&r| if r == NONE { Basic::W } else { Basic::Z }).collect()
    }

    fn z0_value(&self) -> f64 {
        if self.row_z0 == NONE {
            0.0
        } else {
            self.b[self.row_z0]
        }
    }

    /// The current basic point in the caller's units (not a solution while z0 is basic).
    fn current_point(&self, s: &Scaling) -> (Vec<f64>, Vec<f64>) {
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

    /// Ray analysis: direction, Farkas vector, PSD test of the symmetric part.
    fn ray(&self, lcp: &Lcp, s: &Scaling, entering: Var, st: &Settings) -> Ray {
        let n = self.n;
        let mut dzt = vec![0.0; n];
        if let Var::Z(j) = entering {
            dzt[j] = 1.0;
        }
        for (r, v) in self.basis.iter().enumerate() {
            if let Var::Z(j) = v {
                dzt[*j] = -self.c[r];
            }
        }
        let mut dz: Vec<f64> = dzt.iter().zip(&s.col).map(|(v, c)| v * c).collect();
        let nz = norm_inf(&dz);
        if nz > 0.0 {
            dz.iter_mut().for_each(|v| *v /= nz);
        }
        let farkas = (nz > 0.0).then(|| farkas(lcp, &dz, st.tol_accept)).flatten();
        let m_psd = Some(symmetric_part_psd(lcp, s));
        Ray { entering, direction_z: dz, farkas, m_psd }
    }
}

/// `y = max(dz, 0)` if it satisfies `Mᵀy ≤ tol·‖M‖₁‖y‖∞` and `qᵀy < −√tol·‖q‖∞‖y‖₁`: then no
/// `z ≥ 0` has `Mz + q ≥ 0`, since `yᵀ(Mz + q) = (Mᵀy)ᵀz + qᵀy < 0` (up to the tolerance).
fn farkas(lcp: &Lcp, dz: &[f64], tol: f64) -> Option<Vec<f64>> {
    let n = lcp.n();
    let y: Vec<f64> = dz.iter().map(|v| v.max(0.0)).collect();
    let ny = norm_inf(&y);
    let y1: f64 = y.iter().sum();
    if ny == 0.0 {
        return None;
    }
    let norm1 = (0..n).map(|j| (0..n).map(|i| lcp.m[(i, j)].abs()).sum::<f64>()).fold(0.0, f64::max);
    for j in 0..n {
        let mty: f64 = (0..n).map(|i| lcp.m[(i, j)] * y[i]).sum();
        if mty > tol * norm1 * ny {
            return None;
        }
    }
    let qty: f64 = lcp.q.iter().zip(&y).map(|(a, b)| a * b).sum();
    (qty < -tol.sqrt() * norm_inf(&lcp.q) * y1).then_some(y)
}

/// Is the symmetric part of `M` positive semidefinite? Tested on `D (M + Mᵀ)/2 D` with
/// `D = (D_r D_c)^{1/2}` (a congruence, so the answer is that of `M`, and well scaled): smallest
/// eigenvalue `≥ −10·n·ε·max|λ|`.
fn symmetric_part_psd(lcp: &Lcp, s: &Scaling) -> bool {
    let n = lcp.n();
    let d: Vec<f64> = (0..n).map(|i| (s.row[i] * s.col[i]).sqrt()).collect();
    let sym = Mat::from_fn(n, n, |i, j| 0.5 * d[i] * (lcp.m[(i, j)] + lcp.m[(j, i)]) * d[j]);
    match sym.self_adjoint_eigenvalues(Side::Lower) {
        Ok(ev) => {
            let big = ev.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
            let tol = 10.0 * n as f64 * f64::EPSILON * big;
            ev.iter().all(|v| *v >= -tol)
        }
        Err(_) => false,
    }
}

fn ray_diagnosis(ray: &Ray, pivots: usize, z0: f64) -> String {
    let head = format!(
        "secondary ray after {pivots} pivots: the entering variable {} is unblocked (z0 = {z0:.3e} \
         still basic)",
        ray.entering
    );
    if ray.farkas.is_some() {
        format!(
            "{head}. The ray gives y ≥ 0 with Mᵀy ≤ 0 and qᵀy < 0 (verified): a Farkas certificate \
             that Mz + q ≥ 0, z ≥ 0 has no solution, so the LCP is infeasible"
        )
    } else if ray.m_psd == Some(true) {
        format!(
            "{head}. M is positive semidefinite, hence copositive-plus, so by Lemke's theorem \
             (Cottle–Pang–Stone 1992, Thm 4.4.13) the ray proves the LCP infeasible (the Farkas \
             vector from the ray did not verify numerically)"
        )
    } else {
        format!(
            "{head}. M is not positive semidefinite and no Farkas certificate was found: outside \
             the classes Lemke's method processes (copositive-plus, P, …) a ray does not prove \
             that the LCP has no solution"
        )
    }
}

/// `row -= f · src`.
#[inline]
fn axpy(row: &mut [f64], f: f64, src: &[f64]) {
    for (r, s) in row.iter_mut().zip(src) {
        *r -= f * s;
    }
}

#[cfg(test)]
mod tests {
    use super::{axpy, LexRows};

    /// GOAL: the lazily updated rows of W ([`LexRows`]) equal, bit for bit, the rows updated
    /// eagerly by every pivot (the claim that keeps Lemke's pivot path unchanged), through
    /// flushes of the record (n = 7: a flush every 3 pivots) and a reset. The pivots are a fixed
    /// pseudo-random sequence of rows and dense entering columns (with zeros, which both skip).
    #[test]
    fn lazy_rows_equal_eager_rows_bit_for_bit() {
        let n = 7;
        let mut seed = 12345u64;
        let mut next = move || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        let mut lazy = LexRows::identity(n);
        let mut eager = vec![0.0; n * n];
        (0..n).for_each(|i| eager[i * n + i] = 1.0);
        for step in 0..40 {
            let r = ((next() + 1.0) * 0.5 * n as f64) as usize % n;
            let mut c: Vec<f64> = (0..n).map(|_| next()).collect();
            c[(r + 1) % n] = 0.0;
            c[r] = 0.5 + next().abs();
            let inv = 1.0 / c[r];
            let prow: Vec<f64> = eager[r * n..(r + 1) * n].iter().map(|x| x * inv).collect();
            for i in 0..n {
                let row = &mut eager[i * n..(i + 1) * n];
                if i == r {
                    row.copy_from_slice(&prow);
                } else if c[i] != 0.0 {
                    axpy(row, c[i], &prow);
                }
            }
            lazy.pivot(r, &c, inv);
            if step == 25 {
                // a refactorization: W rewritten, every row current
                lazy.reset();
                (0..n).for_each(|i| lazy.rows[i].copy_from_slice(&eager[i * n..(i + 1) * n]));
            }
            // read a few rows now and then, as the ratio test does
            if step % 5 == 4 {
                lazy.bring((step / 5) % n);
            }
        }
        for i in 0..n {
            lazy.bring(i);
            let (a, b) = (lazy.row(i), &eager[i * n..(i + 1) * n]);
            assert!(a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits()), "row {i}: {a:?} vs {b:?}");
        }
    }
}
