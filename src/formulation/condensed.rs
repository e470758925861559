//! The contact problem condensed onto the contact nodes, for a **dense** foundation flexibility
//! $T$ (the elastic half-space): $K$ is factorized once by sparse Cholesky, everything else is
//! dense linear algebra of order $n_c$ — never a dense block inside a sparse factorization.
//!
//! **The condensed operator.** Eliminating $\mathbf u$ from eq. (23) with the generalized
//! inverse $K^+$ of formulation 2 ([`super::f2::PinnedInverse`]: $K$ with $m$ deflection DOFs
//! pinned, sparse Cholesky, projected onto the complement of the rigid modes $\Phi$),
//! $\mathbf u = K^+(R - A^\top\mathbf r) + \Phi\boldsymbol\alpha$ with the balance
//! $G^\top\mathbf r = \Phi^\top R$, $G = A\Phi$, turns the gap of eq. (24) into
//!
//! $$ \mathbf g = \tilde P\mathbf r - \tilde H - G\boldsymbol\alpha,\qquad
//!    \tilde P = A K^+ A^\top + T \ (\text{eq. 31}),\quad \tilde H = A K^+ R . $$
//!
//! $\tilde P$ is symmetric positive definite ($T$ is, and $AK^+A^\top \succeq 0$). It is the
//! Schur complement of one sparse $LDL^\top$ of $[K_{\rm pin}\ A^\top;\ A\ -\operatorname{diag}T]$
//! with the contact rows last, plus a rank-$2m$ correction for the rigid modes
//! ([`super::f2::contact_matrix`]) — not $n_c$ solves against dense right-hand sides.
//!
//! **Solve on a contact set $C$** (the bilateral problem: $C$ = every contact node; the
//! active-set "polish" of an LCP: its contact set). With $\mathbf r = 0$ off $C$ and
//! $\mathbf g_C = 0$:
//!
//! $$ \begin{bmatrix}\tilde P_{CC} & -G_C\\ G_C^\top & 0\end{bmatrix}
//!    \begin{bmatrix}\mathbf r_C\\ \boldsymbol\alpha\end{bmatrix}
//!  = \begin{bmatrix}\tilde H_C\\ \Phi^\top R\end{bmatrix}: $$
//!
//! one dense Cholesky factorization $\tilde P_{CC} = LL^\top$ ($|C|^3/3$ flops), $Y = \tilde
//! P_{CC}^{-1}G_C$, the $m\times m$ Schur complement $C_m = G_C^\top Y$ (its pseudo-inverse when
//! the set does not restrain every rigid mode, as in [`super::rigid_split`]), and
//! $\boldsymbol\alpha = C_m^+(\Phi^\top R - G_C^\top\tilde P_{CC}^{-1}\tilde H_C)$,
//! $\mathbf r_C = \tilde P_{CC}^{-1}(\tilde H_C + G_C\boldsymbol\alpha)$. Two steps of
//! iterative refinement use the *physical* residuals — the gap $\mathbf g_C = T\mathbf r -
//! A\mathbf u$ with $\mathbf u$ recovered through the refined $K^+$, and the balance
//! $\Phi^\top R - G_C^\top\mathbf r_C$ — so the fields are accurate to the round-off of $K$, $A$,
//! $T$, not to that of the condensation.
//!
//! **Formulation 3's matrix** is the same elimination with the gap as the unknown:
//! $M = -(S^{-1})_{rr} = \tilde P^{-1} - Y C_m^+ Y^\top$ (all contact nodes), $q =
//! \mathbf r_{\rm bil}$ (docs/method/formulations.md); formulation 2's is $\tilde P$ bordered by
//! $\pm G$ ([`super::f2`]).
//!
//! This replaces, for the half-space, the sparse LU of $\begin{bmatrix}K & A^\top\\ A &
//! -T\end{bmatrix}$ whose dense $n_c^2$ block made the fill-reducing ordering alone cost 61 % of
//! a 55 s run (issue 9).

use super::f2::PinnedInverse;
use super::rigid_split::SplitFactor;
use super::{gap, solve_lcp, Fields, Outcome};
use crate::assembly::System;
use crate::lcp::{Lcp, Settings};
use crate::model::Model;
use crate::sparse::dot;
use crate::Error;
use faer::linalg::solvers::{DenseSolveCore, Solve};
use faer::{Mat, Side};

/// The condensed contact problem: $K^+$ (sparse Cholesky), $\tilde P$, $\tilde H$, $G$.
#[allow(non_snake_case)]
pub struct Condensed {
    /// the generalized inverse K⁺ (pinned sparse Cholesky, rigid modes projected out)
    pub X: PinnedInverse,
    /// P̃ = A K⁺ Aᵀ + T, n_c × n_c, symmetric positive definite
    pub P: Mat<f64>,
    /// H̃ = A K⁺ R
    pub H: Vec<f64>,
    /// G = A Φ, one vector per rigid mode
    pub G: Vec<Vec<f64>>,
    /// Φᵀ R, one per rigid mode
    pub phi_r: Vec<f64>,
    modes: Vec<Vec<f64>>,
    /// the factor over every contact node (the bilateral set), kept for formulation 3
    full: Option<BlockFactor>,
}

/// A dense Cholesky factor of a principal block of $\tilde P$ with its rigid-mode border.
struct BlockFactor {
    llt: faer::linalg::solvers::Llt<f64>,
    /// active indices (contact numbering)
    idx: Vec<usize>,
    /// Y = P̃_CC⁻¹ G_C, |C| × m
    y: Mat<f64>,
    /// pseudo-inverse of C_m = G_Cᵀ Y
    c_pinv: nalgebra::DMatrix<f64>,
    rank: usize,
}

impl Condensed {
    /// Factorize K (sparse Cholesky, rigid modes pinned) and form $\tilde P$, $\tilde H$, $G$.
    #[allow(non_snake_case)]
    pub fn new(model: &Model, sys: &System) -> Result<Self, Error> {
        let X = PinnedInverse::new(model, sys)?;
        let P = super::f2::contact_matrix(model, sys, &X)?;
        let H = sys.A.mul_vec(&X.apply(&sys.R));
        let G: Vec<Vec<f64>> = model.rigid_modes.iter().map(|phi| sys.A.mul_vec(phi)).collect();
        let phi_r = model.rigid_modes.iter().map(|phi| dot(phi, &sys.R)).collect();
        let mut c = Condensed { X, P, H, G, phi_r, modes: model.rigid_modes.clone(), full: None };
        c.full = Some(c.factor((0..sys.T.nrows).collect())?);
        Ok(c)
    }

    fn factor(&self, idx: Vec<usize>) -> Result<BlockFactor, Error> {
        let n = idx.len();
        let m = self.G.len();
        let block = Mat::from_fn(n, n, |i, j| self.P[(idx[i], idx[j])]);
        let llt = block.llt(Side::Lower).map_err(|e| {
            Error::Numerical(format!(
                "condensed contact matrix P = A K⁺ Aᵀ + T on {n} contact nodes is not positive \
                 definite (dense Cholesky failed: {e:?})"
            ))
        })?;
        let g = Mat::from_fn(n, m, |i, k| self.G[k][idx[i]]);
        let y = llt.solve(&g);
        let c = nalgebra::DMatrix::<f64>::from_fn(m, m, |p, q| {
            let a: f64 = (0..n).map(|i| g[(i, p)] * y[(i, q)]).sum();
            let b: f64 = (0..n).map(|i| g[(i, q)] * y[(i, p)]).sum();
            0.5 * (a + b)
        });
        let (c_pinv, rank) = super::rigid_split::pseudo_inverse(&c);
        Ok(BlockFactor { llt, idx, y, c_pinv, rank })
    }

    /// The bordered solve on the block: $\tilde P_{CC}\mathbf r - G_C\boldsymbol\alpha =
    /// \mathbf h$, $G_C^\top\mathbf r = \mathbf b$.
    fn bordered(&self, f: &BlockFactor, h: &[f64], b: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let n = f.idx.len();
        let m = self.G.len();
        let y0 = f.llt.solve(Mat::from_fn(n, 1, |i, _| h[i]));
        let rhs: Vec<f64> =
            (0..m).map(|k| b[k] - (0..n).map(|i| self.G[k][f.idx[i]] * y0[(i, 0)]).sum::<f64>()).collect();
        let alpha: Vec<f64> = (0..m).map(|p| (0..m).map(|q| f.c_pinv[(p, q)] * rhs[q]).sum()).collect();
        let r = (0..n).map(|i| y0[(i, 0)] + (0..m).map(|k| f.y[(i, k)] * alpha[k]).sum::<f64>()).collect();
        (r, alpha)
    }

    fn assemble_u(&self, v: &[f64], alpha: &[f64]) -> Vec<f64> {
        let mut u = v.to_vec();
        for (phi, &a) in self.modes.iter().zip(alpha) {
            u.iter_mut().zip(phi).for_each(|(u, p)| *u += a * p);
        }
        u
    }

    /// Displacements of pressures `r` (all contact nodes) and rigid amplitudes `alpha`:
    /// (u, elastic part) with elastic = K⁺(R − Aᵀ r).
    pub fn displacement(&self, sys: &System, r: &[f64], alpha: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let atr = sys.A.tmul_vec(r);
        let f: Vec<f64> = sys.R.iter().zip(&atr).map(|(a, b)| a - b).collect();
        let elastic = self.X.apply(&f);
        (self.assemble_u(&elastic, alpha), elastic)
    }

    /// Solve the contact problem on the set `active` (reactions zero off it, gaps zero on it)
    /// with two steps of refinement on the physical residuals; returns the fields and the
    /// number of rigid modes the set restrains.
    pub fn active_set_solve(&self, sys: &System, active: &[bool]) -> Result<(Fields, usize), Error> {
        let idx: Vec<usize> = (0..active.len()).filter(|&i| active[i]).collect();
        let m = self.G.len();
        if idx.is_empty() && m > 0 {
            return Err(Error::IllPosed(format!(
                "no node of the plate is in contact with the foundation and its supports leave {m} \
                 rigid-body motion(s) free (translation/rotation): it has no equilibrium; add \
                 supports or a foundation"
            )));
        }
        let nc = active.len();
        let own;
        let f = match &self.full {
            Some(full) if idx.len() == full.idx.len() => full,
            _ => {
                own = self.factor(idx)?;
                &own
            }
        };
        let h: Vec<f64> = f.idx.iter().map(|&i| self.H[i]).collect();
        let (rc, mut alpha) = self.bordered(f, &h, &self.phi_r);
        let mut r = vec![0.0; nc];
        f.idx.iter().zip(&rc).for_each(|(&i, &v)| r[i] = v);
        let (_, mut v) = self.displacement(sys, &r, &alpha);
        let nf = v.len();
        for _ in 0..2 {
            // residuals of the full system, with u kept as an unknown: equilibrium
            // ρ = R − K v − Aᵀ r (K v: never K Φ) and the gap on the set
            let u = self.assemble_u(&v, &alpha);
            let g = gap(sys, &u, &r);
            let kv = sys.K.mul_vec(&v);
            let atr = sys.A.tmul_vec(&r);
            let rho: Vec<f64> = (0..nf).map(|i| sys.R[i] - kv[i] - atr[i]).collect();
            // δu = K⁺(ρ − Aᵀ δr) + Φ δα with P̃ δr − G δα = A K⁺ ρ − g, G_Cᵀ δr = Φᵀ R − G_Cᵀ r
            let xrho = self.X.apply(&rho);
            let axrho = sys.A.mul_vec(&xrho);
            let h: Vec<f64> = f.idx.iter().map(|&i| axrho[i] - g[i]).collect();
            // the balance residual Φᵀ R − G_Cᵀ r directly: Φᵀ K v = 0 analytically, and its
            // floating-point value is a sum of cancelling terms far larger than the load
            let b: Vec<f64> = (0..m)
                .map(|k| self.phi_r[k] - f.idx.iter().map(|&i| self.G[k][i] * r[i]).sum::<f64>())
                .collect();
            let (dr, da) = self.bordered(f, &h, &b);
            let mut drf = vec![0.0; nc];
            f.idx.iter().zip(&dr).for_each(|(&i, &d)| drf[i] = d);
            let atdr = sys.A.tmul_vec(&drf);
            let xatdr = self.X.apply(&atdr);
            for i in 0..nf {
                v[i] += xrho[i] - xatdr[i];
            }
            r.iter_mut().zip(&drf).for_each(|(a, d)| *a += d);
            alpha.iter_mut().zip(&da).for_each(|(a, d)| *a += d);
        }
        let u = self.assemble_u(&v, &alpha);
        let elastic = v;
        let g = gap(sys, &u, &r);
        Ok((Fields { u, r, g, elastic }, f.rank))
    }

    /// Formulation 3's LCP matrix $M = \tilde P^{-1} - Y C_m^+ Y^\top$ (symmetrised).
    pub fn f3_matrix(&self) -> Result<Mat<f64>, Error> {
        let nc = self.P.nrows();
        let own;
        let f = match &self.full {
            Some(full) => full,
            None => {
                own = self.factor((0..nc).collect())?;
                &own
            }
        };
        let mut inv = f.llt.inverse();
        let m = self.G.len();
        if m > 0 {
            // Y C⁺ Yᵀ: (nc × m)(m × m)(m × nc)
            let yc = Mat::from_fn(nc, m, |i, q| (0..m).map(|p| f.y[(i, p)] * f.c_pinv[(p, q)]).sum::<f64>());
            for j in 0..nc {
                for i in 0..nc {
                    let v: f64 = (0..m).map(|q| yc[(i, q)] * f.y[(j, q)]).sum();
                    inv[(i, j)] -= v;
                }
            }
        }
        Ok(Mat::from_fn(nc, nc, |i, j| 0.5 * (inv[(i, j)] + inv[(j, i)])))
    }

    /// Fields of formulation 3's LCP solution: reactions `r` (its w), gaps `g` (its z). The
    /// rigid amplitudes are the least-squares solution of $G\boldsymbol\alpha = \tilde P\mathbf r
    /// - \tilde H - \mathbf g$; the gap is then recomputed from the fields.
    pub fn recover(&self, sys: &System, r: &[f64], g: &[f64]) -> Fields {
        let nc = r.len();
        let m = self.G.len();
        let pr: Vec<f64> = (0..nc).map(|i| (0..nc).map(|j| self.P[(i, j)] * r[j]).sum::<f64>()).collect();
        let rhs: Vec<f64> = (0..nc).map(|i| pr[i] - self.H[i] - g[i]).collect();
        let gg = nalgebra::DMatrix::<f64>::from_fn(m, m, |p, q| dot(&self.G[p], &self.G[q]));
        let gb = nalgebra::DVector::<f64>::from_fn(m, |p, _| dot(&self.G[p], &rhs));
        let alpha: Vec<f64> = if m == 0 {
            Vec::new()
        } else {
            gg.lu().solve(&gb).map_or(vec![0.0; m], |a| a.iter().copied().collect())
        };
        let (u, elastic) = self.displacement(sys, r, &alpha);
        let g = gap(sys, &u, r);
        Fields { u, r: r.to_vec(), g, elastic }
    }
}

/// Formulation 2 on the condensed operator: $\tilde P$ bordered by the rigid modes.
pub fn solve_f2(model: &Model, sys: &System, c: &Condensed, settings: &Settings) -> Result<Outcome, Error> {
    let t0 = std::time::Instant::now();
    let lcp = super::f2::bordered_lcp(model, sys, c.P.clone(), &c.H)?;
    super::f2::solve_built(model, sys, lcp, &c.X, t0.elapsed().as_secs_f64(), settings)
}

/// Formulation 3 on the condensed operator: $M = -(S^{-1})_{rr}$ by dense Cholesky
/// ([`Condensed::f3_matrix`]), $q$ the bilateral reactions.
pub fn solve_f3(
    sys: &System,
    c: &Condensed,
    bilateral: &Fields,
    settings: &Settings,
) -> Result<Outcome, Error> {
    let t0 = std::time::Instant::now();
    let lcp = Lcp::new(c.f3_matrix()?, bilateral.r.clone())?;
    let build_seconds = t0.elapsed().as_secs_f64();
    let (sol, lcp_seconds) = solve_lcp(&lcp, settings, "formulation 3")?;
    let fields = c.recover(sys, &sol.w, &sol.z);
    Ok(Outcome { fields, lcp: Some(lcp), solution: Some(sol), build_seconds, lcp_seconds })
}

/// The linear solver of a run's contact problems: the sparse saddle-point factor with the rigid
/// modes split off ([`super::rigid_split`], sparse $T$: Winkler), or the condensed dense
/// operator of this module (dense $T$: the half-space).
pub enum Linear {
    /// sparse factor of [K Aᵀ; A −T] (rigid modes split off)
    Split(Box<SplitFactor>),
    /// K factorized once, dense P̃ = A K⁺ Aᵀ + T
    Condensed(Box<Condensed>),
}

impl Linear {
    /// The bilateral solve (every contact node in contact), by the condensed operator when
    /// `condense` (a dense $T$ with contact nodes), else by [`super::bilateral`].
    pub fn bilateral(model: &Model, sys: &System, condense: bool) -> Result<(Fields, Linear), Error> {
        if condense && sys.T.nrows > 0 {
            let c = Condensed::new(model, sys)?;
            let (fields, _) = c.active_set_solve(sys, &vec![true; sys.T.nrows])?;
            Ok((fields, Linear::Condensed(Box::new(c))))
        } else {
            let (fields, f) = super::bilateral::solve(model, sys)?;
            Ok((fields, Linear::Split(Box::new(f))))
        }
    }

    /// The active-set solve on the contact set `active` ([`super::active_set_solve`]).
    pub fn active_set_solve(
        &self,
        model: &Model,
        sys: &System,
        active: &[bool],
    ) -> Result<(Fields, usize), Error> {
        match self {
            Linear::Split(_) => super::active_set_solve(model, sys, active),
            Linear::Condensed(c) => c.active_set_solve(sys, active),
        }
    }
}
