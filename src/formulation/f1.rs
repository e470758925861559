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

use super::{gap, Fields, Outcome};
use crate::assembly::System;
use crate::lcp::{Lcp, Settings, Solution};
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
    for &(i, j, v) in &sys.K.entries {
        M[(i, j)] += v;
        M[(i, nf + j)] -= v;
        M[(nf + i, j)] -= v;
        M[(nf + i, nf + j)] += v;
    }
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

/// Solve by formulation 1.
pub fn solve(sys: &System, settings: &Settings) -> Result<Outcome, Error> {
    let recover = |sol: &Solution, ()| {
        let nf = sys.K.nrows;
        let u: Vec<f64> = (0..nf).map(|i| sol.z[i] - sol.z[nf + i]).collect();
        let r = sol.z[2 * nf..].to_vec();
        let g = gap(sys, &u, &r);
        Fields { elastic: u.clone(), u, r, g }
    };
    Outcome::of("formulation 1", settings, || Ok((build(sys)?, ())), recover)
}
