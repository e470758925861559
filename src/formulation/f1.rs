//! Formulation 1, eqs. (25)–(28): plate displacements and contact pressures.
//!
//! Split the free plate DOFs into non-negative parts, $\mathbf u = \mathbf u^+ - \mathbf u^-$
//! (**erratum**: eq. 25 prints $\mathbf u = \mathbf u^+ + \mathbf u^-$, but the blocks of eq. 28
//! need the difference), and write equilibrium (23) as the pair of inequalities
//! $\mathbf z_2 = K\mathbf u + A^\top\mathbf r - R \ge 0$, $\mathbf z_3 = -\mathbf z_2 \ge 0$.
//! With the gap $\mathbf z_1 = T\mathbf r - A\mathbf u$:
//!
//! $$ \underbrace{\begin{bmatrix}\mathbf z_2\\ \mathbf z_3\\ \mathbf z_1\end{bmatrix}}_{w}
//!  = \underbrace{\begin{bmatrix} K & -K & A^\top \\ -K & K & -A^\top \\ -A & A & T\end{bmatrix}}_{M}
//!    \underbrace{\begin{bmatrix}\mathbf u^+\\ \mathbf u^-\\ \mathbf r\end{bmatrix}}_{z}
//!  + \underbrace{\begin{bmatrix}-R\\ R\\ 0\end{bmatrix}}_{q} \qquad (26), (28). $$
//!
//! $M + M^\top = \operatorname{diag}\big(\begin{bmatrix}2K & -2K\\ -2K & 2K\end{bmatrix}, 2T\big)
//! \succeq 0$: $M$ is positive semi-definite (copositive-plus), so Lemke's method either solves
//! it or proves it infeasible. It works for free plates as it stands ($K$ is never inverted).
//! Order $2n_u + n_c$, dense: only for small meshes (the paper's example 3.1: 632).
//!
//! **Lemke's start.** The displacements are free variables split in two, so a solution has
//! one of $u^+_i, u^-_i$ basic for every DOF (both would make the basis singular: their columns
//! of eq. 28 are opposite) and $\mathbf z_2 = \mathbf z_3 = 0$. Reaching that from the basis
//! {w} costs at least one pivot of order $2n_u + n_c$ per DOF (592 of Table 1's 632 pivots). This
//! formulation therefore hands Lemke a start block ([`crate::lcp::Settings::start`]): for each
//! DOF $u^+_i$ or $u^-_i$ by the sign of the bilateral displacement, and $r_j$ where the
//! bilateral reaction is compressive, all pivoted in at once (a principal pivot on that block
//! of $M$, the mixed-LCP start). Lemke's method then runs from there with its covering vector,
//! lexicographic rule and certificate as from {w}; only the pivots that correct the guessed
//! signs and contact set remain. The bilateral solve is only a guess: a sign it gets wrong
//! costs pivots, never accuracy. A displacement at the solve's round-off has no sign, and its
//! DOF is left out of the block (both of its $w$ stay basic, at level 0, as they may in a
//! solution where $u_i = 0$): Table 1 has 13 such DOFs, zero by the symmetry of the loading,
//! and one of them, at 2e-16 of the largest u, took either sign with the summation order of K —
//! with one sign the path met a numerically singular basis at pivot 83 and Lemke started again
//! from {w} (675 pivots in all); without them, 69 pivots from a block of 302.

use super::{gap, Fields, Outcome};
use crate::assembly::System;
use crate::factorization::Ldlt;
use crate::lcp::{Lcp, Settings, Solution};
use crate::sparse::Triplets;
use crate::Error;
use faer::Mat;

/// Largest LCP order formulation 1 accepts (dense M of ~128 MB; Lemke ~1e-9·n³ s ≈ 1 min).
pub const MAX_ORDER: usize = 4000;

/// Build the LCP of eq. (28).
#[allow(non_snake_case)]
pub fn build(sys: &System) -> Result<Lcp, Error> {
    let nf = sys.K.nrows;
    let nc = sys.T.nrows;
    let n = 2 * nf + nc;
    if n > MAX_ORDER {
        return Err(Error::Resource(format!(
            "formulation 1 would be a dense LCP of order {n} ({:.0} MB for M, Lemke ≈ {:.0} s); \
             the limit is {MAX_ORDER}: use formulation 2 or 3, or a coarser mesh",
            (n * n * 8) as f64 / 1e6,
            1e-9 * (n as f64).powi(3)
        )));
    }
    let mut M = Mat::<f64>::zeros(n, n);
    sys.K.for_each(|i, j, v| {
        M[(i, j)] += v;
        M[(i, nf + j)] -= v;
        M[(nf + i, j)] -= v;
        M[(nf + i, nf + j)] += v;
    });
    for &(i, j, v) in &sys.A.entries {
        // A is nc × nf: Aᵀ in rows 0..nf, columns 2nf..
        M[(j, 2 * nf + i)] += v;
        M[(nf + j, 2 * nf + i)] -= v;
        M[(2 * nf + i, j)] -= v;
        M[(2 * nf + i, nf + j)] += v;
    }
    for &(i, j, v) in &sys.T.entries {
        M[(2 * nf + i, 2 * nf + j)] += v;
    }
    let mut q = vec![0.0; n];
    for i in 0..nf {
        q[i] = -sys.R[i];
        q[nf + i] = sys.R[i];
    }
    Ok(Lcp::new(M, q)?)
}

/// Displacements within `SIGN_NOISE · ε · ‖u‖∞` of zero in the bilateral solve are round-off:
/// the solve's error is some ε‖u‖∞ times its growth, so below that the sign is noise (64: above
/// the 32 ε of Table 1's zero rotation, far below any displacement that is not zero).
const SIGN_NOISE: f64 = 64.0;

/// Lemke's start block for the LCP of eq. (28) (module doc): the variables basic in the
/// bilateral solution $[K\ A^\top;\ A\ -T][\mathbf u; \mathbf r] = [R; 0]$ (one sparse
/// $LDL^\top$, [`Ldlt`]): $u^+_i$ (index i) where $u_i > 0$, $u^-_i$ (index $n_u + i$) where
/// $u_i < 0$, neither where $|u_i|$ is round-off ([`SIGN_NOISE`]),
/// and $r_j$ (index $2n_u + j$) where $r_j > 0$. None when that system cannot be factorized (the
/// start is then Lemke's plain one).
fn start_block(sys: &System) -> Option<Vec<usize>> {
    let (nf, nc) = (sys.K.nrows, sys.T.nrows);
    let mut s = Triplets::new(nf + nc, nf + nc);
    s.entries.reserve(sys.K.nnz());
    sys.K.for_each_lower(|i, j, v| s.entries.push((i, j, v)));
    for &(i, j, v) in &sys.A.entries {
        s.entries.push((nf + i, j, v));
        s.entries.push((j, nf + i, v));
    }
    s.entries.extend(sys.T.entries.iter().map(|&(i, j, v)| (nf + i, nf + j, -v)));
    let f = Ldlt::new(&s, "formulation 1's start: the bilateral matrix [K Aᵀ; A −T]").ok()?;
    let mut x = Mat::from_fn(nf + nc, 1, |i, _| if i < nf { sys.R[i] } else { 0.0 });
    f.solve_mat(&mut x);
    if !x.col(0).iter().all(|v| v.is_finite()) {
        return None;
    }
    // a displacement at the round-off of the solve has no sign: its DOF is left out (both of its
    // w basic, at level 0; Table 1 has one, a rotation of 2e-16 relative to the largest u, whose
    // sign the summation order of K decides)
    let umax = (0..nf).fold(0.0_f64, |m, i| m.max(x[(i, 0)].abs()));
    let noise = SIGN_NOISE * f64::EPSILON * umax;
    let mut block: Vec<usize> = (0..nf)
        .filter(|&i| x[(i, 0)].abs() > noise)
        .map(|i| if x[(i, 0)] > 0.0 { i } else { nf + i })
        .collect();
    block.extend((0..nc).filter(|&j| x[(nf + j, 0)] > 0.0).map(|j| 2 * nf + j));
    Some(block)
}

/// Solve by formulation 1 (with Lemke's start block of the module doc unless `settings` gives
/// a start or a covering vector).
pub fn solve(sys: &System, settings: &Settings) -> Result<Outcome, Error> {
    let mut settings = settings.clone();
    if settings.start.is_none() && settings.covering.is_none() {
        settings.start = start_block(sys);
    }
    let settings = &settings;
    let recover = |sol: &Solution, ()| {
        let nf = sys.K.nrows;
        let u: Vec<f64> = (0..nf).map(|i| sol.z[i] - sol.z[nf + i]).collect();
        let r = sol.z[2 * nf..].to_vec();
        let g = gap(sys, &u, &r);
        Fields { elastic: u.clone(), u, r, g }
    };
    Outcome::of("formulation 1", settings, || Ok((build(sys)?, ())), recover)
}
