//! Formulation 3, eqs. (32)–(35), by static condensation onto the contact nodes.
//!
//! The paper condenses the plate onto the contact DOFs and writes, with a diagonal foundation
//! stiffness $K_b$ and nodal contact, $\mathbf u_b = (K+K_b)^{-1}R + (K+K_b)^{-1}K\,\mathbf z$
//! (34), $\mathbf z = \mathbf u_b - \mathbf u$ the gap, $\mathbf w = \mathbf u_b$. For the mixed
//! discretization of eqs. (20)–(24) (pressure on the vertices, consistent $T$) we condense the
//! saddle-point system instead: from
//! $S\,[\mathbf u;\mathbf r] = [R; -\mathbf g]$, $S = \begin{bmatrix}K & A^\top\\A & -T\end{bmatrix}$,
//!
//! $$ \mathbf r = \mathbf r_{\rm bil} + M\mathbf g,\qquad M = -\big(S^{-1}\big)_{rr}, $$
//!
//! the LCP $w = \mathbf r$ (reaction), $z = \mathbf g$ (gap), $q = \mathbf r_{\rm bil}$ — the
//! bilateral reactions. When $K$ is invertible $M = (A K^{-1} A^\top + T)^{-1} = P^{-1}$: this is
//! formulation 2 inverted, and for a lumped Winkler foundation and nodal contact it is the paper's
//! eq. (34) with $w$ rescaled by the positive diagonal $K_b$ (which leaves the LCP's solutions
//! unchanged). For a free plate $M$ is positive *semi*-definite with null space $A\Phi$ — no
//! special treatment is needed: $K$ is never inverted. Each column of $M$ costs one solve with
//! the factor of $S$ that the bilateral solve already computed — with the rigid modes split off
//! ([`super::rigid_split`]), so that $M$ stays accurate however stiff the plate is relative to
//! the foundation (factoring $S$ whole, a free plate with $kL^4/D = 10^{-9}$ got an $M$ so
//! perturbed that Lemke ended on a false "no solution" ray).

use super::rigid_split::SplitFactor;
use super::{condense, Fields, Outcome};
use crate::assembly::System;
use crate::lcp::{Lcp, Settings, Solution};
use crate::Error;
use faer::Mat;

/// Build the LCP from the factor of S and the bilateral reactions.
#[allow(non_snake_case)]
pub fn build(sys: &System, s: &SplitFactor, r_bilateral: &[f64]) -> Result<Lcp, Error> {
    let nf = sys.K.nrows;
    let nc = sys.T.nrows;
    // M = −(S⁻¹)_rr: column c solves S x = e_{n_u + c}
    let M = condense(nc, |c0, c1| {
        let mut rhs = Mat::<f64>::zeros(nf + nc, c1 - c0);
        for c in c0..c1 {
            rhs[(nf + c, c - c0)] = 1.0;
        }
        s.solve_mat(&mut rhs);
        Mat::from_fn(nc, c1 - c0, |i, k| -rhs[(nf + i, k)])
    });
    Ok(Lcp::new(M, r_bilateral.to_vec())?)
}

/// Solve by formulation 3.
pub fn solve(
    sys: &System,
    s: &SplitFactor,
    bilateral: &Fields,
    settings: &Settings,
) -> Result<Outcome, Error> {
    let recover = |sol: &Solution, ()| {
        // the plate under the gap z: S [u; r] = [R; −g]
        let g = sol.z.clone();
        let minus_g: Vec<f64> = g.iter().map(|v| -v).collect();
        let x = s.solve(&sys.R, &minus_g);
        Fields { u: x.u, r: sol.w.clone(), g, elastic: x.v }
    };
    Outcome::of("formulation 3", settings, || Ok((build(sys, s, &bilateral.r)?, ())), recover)
}
