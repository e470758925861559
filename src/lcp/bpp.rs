//! Block principal pivoting for P-matrix LCPs (Kostreva 1978; Júdice & Pires 1994, "A block
//! principal pivoting algorithm for large-scale strictly monotone linear complementarity
//! problems", Comput. Oper. Res. 21(5), 587–596), with Murty's (1974) single principal pivot as
//! the safeguard.
//!
//! A complementary basis is a set $F$ of indices where $z$ is basic. Its point solves
//!
//! $$ \tilde M_{FF} \tilde z_F = -\tilde q_F, \qquad \tilde w_G = \tilde q_G + \tilde M_{GF}\tilde z_F,
//!    \quad G = \bar F, $$
//!
//! (one Cholesky factorization of the principal block when $M$ is symmetric and the block is
//! positive definite, else LU; via `principal::point`, which refines once). The infeasible
//! indices $H = \{i \in F : z_i < 0\} \cup \{i \in G : w_i < 0\}$ (below $-10^{-2}\,$`tol_accept`
//! in equilibrated units, relative to the certificate's scales) are all exchanged between $F$
//! and $G$ at once while $|H|$ keeps decreasing; after `bpp_max_stall` exchanges without a new
//! minimum of $|H|$, only the largest index of $H$ is exchanged (Murty's rule, finite for
//! P-matrices) until $|H|$ drops below its best value again. $H = \emptyset$ is a solution,
//! certified like every result.
//!
//! For a P-matrix (in particular SPD $M$: formulation 2 of a plate without rigid-body modes and
//! formulation 3 when $K$ is positive definite; formulation 1 and the bordered formulation 2
//! of a free plate are not P-matrices, `formulation::MatrixClass`) the method terminates
//! with the unique solution, typically in a handful of block exchanges — each a factorization of
//! a principal block, so about $n^3/3$ flops against Lemke's $\sim 4 n^2$ per pivot times
//! $O(n)$ pivots. For other matrices it may meet a singular block or cycle up to the cap; that is
//! a status ([`Status::NumericalBreakdown`] / [`Status::MaxPivots`]), and `Auto` then hands the
//! problem to Lemke.
//!
//! # The iteration cap
//!
//! Unless [`Settings::max_pivots`] is set, BPP stops after [`default_cap`]`(n)` =
//! max(50, ⌈2√n⌉) iterations. BPP either solves in a handful of iterations or not at all in
//! reasonable time: on the SPD LCPs of the plate formulations it needs 1–12 (docs/accuracy-cost.md,
//! orders up to 2000; random SPD problems of order 500–1000: 4), while on a matrix that is not a
//! P-matrix it can circle for thousands (an order-729 formulation-1 LCP: 8063 iterations, 14.7 s,
//! where Lemke needs 0.23 s). One iteration is a factorization of a principal block, up to
//! n³/3 flops, and Lemke's whole run about 2n³ (≈ n pivots of 2n² each), so the cap of 50 spends
//! at worst about eight Lemke runs before the hand-over (far less when the blocks are smaller
//! than n), and it is more than 4 times the largest count observed; the √n term lets the slowly growing block-exchange counts of Júdice & Pires' large
//! problems through (n = 10⁴: 200).

use super::principal;
use super::{Basic, Info, Lcp, Scaling, Settings, Solution, SolverKind, Status};
use crate::sparse::norm_inf;

/// BPP's default iteration cap for order `n`: max(50, ⌈2√n⌉) (see the module docs).
pub fn default_cap(n: usize) -> usize {
    50.max((2.0 * (n as f64).sqrt()).ceil() as usize)
}

/// Runs block principal pivoting on `lcp` (already validated).
pub(crate) fn solve(lcp: &Lcp, settings: &Settings) -> Solution {
    let n = lcp.n();
    let (scaling, symmetric) = Scaling::for_solver(lcp, settings.equilibrate);
    let mt = scaling.view(&lcp.m);
    let qt = scaling.scale_q(&lcp.q);
    let cap = settings.bpp_cap(n);
    let feas_tol = 1e-2 * settings.tol_accept;
    let nq = norm_inf(&qt);
    let nm = mt.norm_inf().max(f64::MIN_POSITIVE);

    let mut basis = vec![Basic::W; n];
    let mut best = usize::MAX;
    let mut stall = settings.bpp_max_stall;
    let mut murty_steps = 0usize;
    let mut iterations = 0usize;
    let finish = |status: Status, p: principal::Point, basis: Vec<Basic>, it: usize, why: String| {
        let info = Info {
            basis: Some(basis),
            scaling: Some(scaling.clone()),
            min_pivot: Some(p.pivot_ratio),
            diagnosis: why,
            ..Info::default()
        };
        Solution::certified(
            lcp,
            settings,
            status,
            Status::NumericalBreakdown,
            p.z,
            p.w,
            SolverKind::Bpp,
            it,
            info,
        )
    };
    loop {
        crate::cancel::check();
        let p = principal::point(lcp, mt, &qt, &scaling, &basis, symmetric);
        if p.singular() {
            let why = format!(
                "singular principal block after {iterations} block exchanges (pivot ratio \
                 {:.1e}): M is probably not a P-matrix",
                p.pivot_ratio
            );
            return finish(Status::NumericalBreakdown, p, basis, iterations, why);
        }
        // signs are judged in equilibrated units, against the certificate's scales
        let zt: Vec<f64> = (0..n).map(|i| scaling.q_scale * p.z[i] / scaling.col[i]).collect();
        let wt: Vec<f64> = (0..n).map(|i| scaling.q_scale * p.w[i] * scaling.row[i]).collect();
        let nz = norm_inf(&zt);
        let sz = nz.max(nq / nm).max(f64::MIN_POSITIVE);
        let sw = nq.max(nm * nz).max(f64::MIN_POSITIVE);
        let infeasible: Vec<usize> = (0..n)
            .filter(|&i| match basis[i] {
                Basic::Z => zt[i] < -feas_tol * sz,
                Basic::W => wt[i] < -feas_tol * sw,
            })
            .collect();
        if infeasible.is_empty() {
            let why = format!(
                "no infeasible index after {iterations} block exchanges ({murty_steps} of them \
                 single Murty pivots)"
            );
            return finish(Status::Solved, p, basis, iterations, why);
        }
        if iterations >= cap {
            let why = format!("iteration cap ({cap}) reached with {} infeasible indices", infeasible.len());
            return finish(Status::MaxPivots, p, basis, iterations, why);
        }
        iterations += 1;
        let flip = |b: &mut Basic| {
            *b = match *b {
                Basic::Z => Basic::W,
                Basic::W => Basic::Z,
            }
        };
        if infeasible.len() < best {
            best = infeasible.len();
            stall = settings.bpp_max_stall;
            infeasible.iter().for_each(|&i| flip(&mut basis[i]));
        } else if stall > 0 {
            stall -= 1;
            infeasible.iter().for_each(|&i| flip(&mut basis[i]));
        } else {
            murty_steps += 1;
            flip(&mut basis[*infeasible.last().expect("nonempty")]);
        }
    }
}
