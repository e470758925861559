//! The plate–foundation system with the plate's rigid-body motion split off exactly.
//!
//! Every linear solve of the engine — the bilateral problem, the active-set recomputation of an
//! LCP's fields, the condensation of formulation 3 — is a solve with the saddle-point matrix of
//! eqs. (23)–(24) restricted to a set $C$ of contact nodes in contact,
//!
//! $$ S\begin{bmatrix}\mathbf u\\ \mathbf r_C\end{bmatrix}
//!  = \begin{bmatrix}K & A_C^\top\\ A_C & -T_{CC}\end{bmatrix}
//!    \begin{bmatrix}\mathbf u\\ \mathbf r_C\end{bmatrix}
//!  = \begin{bmatrix}\mathbf b_u\\ \mathbf b_r\end{bmatrix}. $$
//!
//! **Why not factor $S$ directly.** For a free plate $K\Phi = 0$ ($\Phi$ the $m$ rigid-body
//! modes), and only the foundation restrains $\Phi$. $S$ is then nonsingular but its condition
//! grows like $\lVert K\rVert / (k L^2)$: a stiff plate or a soft foundation makes the rigid
//! component of $\mathbf u$ — which carries the whole settlement, and through $\mathbf r = T^{-1}A\mathbf u$
//! the whole reaction — wrong by $\varepsilon\kappa$. (The raft of issue 10 at $E = 3\cdot10^{25}$
//! lost 99.9 % of its reaction; a free plate with $kL^4/D = 10^{-12}$ kept 0.15 % of it.) And
//! $\Phi^\top K\mathbf u$, which is zero in exact arithmetic, becomes a sum of cancelling terms
//! far larger than the load.
//!
//! **The split.** Choose $m$ deflection DOFs ("pins", by pivoted Gram–Schmidt on the rows of
//! $\Phi$, so $\Phi$ restricted to them is invertible) and write $\mathbf u = \mathbf v + \Phi\boldsymbol\alpha$
//! with $\mathbf v = 0$ at the pins. Because $K\Phi = 0$ holds *analytically* (every element
//! reproduces rigid motion without strain), $K\mathbf u = K\mathbf v$ and no product $K\Phi$ is
//! ever formed. Keep the rows of eq. (23) off the pins and replace the $m$ pin rows by their
//! combination $\Phi^\top(\cdot)$, in which $K$ cancels exactly — the global balance of the plate:
//!
//! $$ \begin{bmatrix} K_{\rm pin} & A_{C,\rm pin}^\top & 0\\ A_{C,\rm pin} & -T_{CC} & G_C\\
//!    0 & G_C^\top & 0\end{bmatrix}
//!    \begin{bmatrix}\mathbf v\\ \mathbf r_C\\ \boldsymbol\alpha\end{bmatrix}
//!  = \begin{bmatrix}\mathbf b_u|_{\rm pins = 0}\\ \mathbf b_r\\ \Phi^\top\mathbf b_u\end{bmatrix},
//!  \qquad G_C = A_C\Phi . $$
//!
//! The row operation is invertible ($\Phi$ at the pins is), so the solution is that of $S$.
//! $K_{\rm pin}$ ($K$ with the pins' rows and columns replaced by the identity) is positive
//! definite: the leading block $S_0 = \begin{bmatrix}K_{\rm pin} & A_{C,\rm pin}^\top\\
//! A_{C,\rm pin} & -T_{CC}\end{bmatrix}$ is quasi-definite and as well conditioned as a
//! supported plate on the foundation. The border is eliminated by its $m\times m$ Schur complement
//! $C = B^\top S_0^{-1} B$, $B = [0;\,G_C]$: $m + 1$ solves with the factor of $S_0$ and one
//! tiny dense solve. The balance rows are then satisfied to the round-off of the load itself,
//! whatever $\lVert K\rVert/(kL^2)$.
//!
//! When $C$ is singular the contact set does not restrain every rigid mode: the reactions are
//! still unique but the displacement is not. The solve then takes the minimum-norm $\boldsymbol\alpha$
//! (pseudo-inverse of $C$) and [`SplitFactor::rigid_rank`] says how many modes are restrained.
//!
//! For a plate without rigid modes ($m = 0$) this is the plain saddle-point solve; without a
//! foundation it is the Cholesky solve of $K$.

use super::{contact_w_dofs, pick_pins, Fields};
use crate::assembly::System;
use crate::factorization::{Anchors, Ldlt, Pattern, Stacked};
use crate::model::Model;
use crate::sparse::{dot, Factor, Triplets};
use crate::Error;
use faer::Mat;
use std::sync::Arc;

/// The factor of the plate–foundation system on a contact set, with the rigid modes split off.
#[allow(non_snake_case)]
pub struct SplitFactor {
    nf: usize,
    /// contact node → active index
    idx: Vec<Option<usize>>,
    na: usize,
    pins: Vec<usize>,
    /// Φ over the free DOFs (orthonormal columns, the model's rigid modes)
    modes: Vec<Vec<f64>>,
    /// G = A_C Φ, per mode (length na)
    G: Vec<Vec<f64>>,
    f0: Factor,
    /// Y = S₀⁻¹ B, one column per mode
    Y: Mat<f64>,
    /// pseudo-inverse of the Schur complement C = Bᵀ S₀⁻¹ B (m × m)
    c_pinv: nalgebra::DMatrix<f64>,
    rank: usize,
    /// A restricted to the active rows (rows renumbered), for the residuals
    a: Triplets,
    /// T restricted to the active rows and columns
    t: Triplets,
    /// the system's K, shared, for the residuals
    k: Arc<Triplets>,
}

/// What the refactorizations of the masked layout on successive contact sets share
/// ([`SplitFactor::refactor`]): the symbolic analysis and the storage of the previous factor.
/// The matrix is read from the system's K (without its pins) and the contact rows, the only
/// part rebuilt per set — nothing of the size of K or of the factor is allocated.
pub struct Refactor {
    pattern: Pattern,
    buffer: Vec<f64>,
}

impl Refactor {
    /// The workspace for refactorizing `bilateral` (a masked factorization, [`SplitFactor::masked`])
    /// on other contact sets; None when it has no LDLᵀ pattern (no foundation).
    pub fn new(bilateral: &SplitFactor) -> Option<Self> {
        Some(Refactor { pattern: bilateral.pattern()?.clone(), buffer: Vec::new() })
    }

    /// Give back the storage of a factorization no longer needed.
    pub fn recycle(&mut self, f: SplitFactor) {
        if let Factor::Ldlt(l) = f.f0 {
            self.buffer = l.into_buffer();
        }
    }
}

/// One solution of the split system.
#[derive(Debug, Clone)]
pub struct SplitSolution {
    /// the full displacement u = v + Φ α
    pub u: Vec<f64>,
    /// the part of u that K sees (zero at the pins): K u = K v analytically
    pub v: Vec<f64>,
    /// rigid-body amplitudes α (one per model rigid mode)
    pub alpha: Vec<f64>,
    /// contact pressures at the active nodes (active numbering)
    pub r_active: Vec<f64>,
}

impl SplitFactor {
    /// Factorize the system restricted to the contact nodes with `active[i]` (all `true`: the
    /// bilateral system).
    pub fn new(model: &Model, sys: &System, active: &[bool]) -> Result<Self, Error> {
        Self::build(model, sys, active, None, None)
    }

    /// The same system on the contact set `active`, but laid out on *every* contact node, so
    /// that its sparsity pattern does not depend on the set: an inactive node $i$ keeps its row
    /// and column with explicit zeros and the equation $-T_{ii}\,r_i = 0$ (so $r_i = 0$). One
    /// symbolic analysis ([`Self::pattern`]) then serves every contact set; pass it back as
    /// `pattern` to refactorize numerically only. With every node active this is the bilateral
    /// system of [`Self::new`].
    pub fn masked(
        model: &Model,
        sys: &System,
        active: &[bool],
        pattern: Option<&Pattern>,
    ) -> Result<Self, Error> {
        Self::build(model, sys, active, Some(pattern), None)
    }

    /// [`Self::masked`] on the contact set `active`, refactorizing numerically with the
    /// workspace `work` (the symbolic analysis and the leading block of a previous masked
    /// factorization, [`Refactor::new`]); give the factor back with [`Refactor::recycle`] when
    /// it is no longer needed.
    pub fn refactor(
        model: &Model,
        sys: &System,
        active: &[bool],
        work: &mut Refactor,
    ) -> Result<Self, Error> {
        let pattern = work.pattern.clone();
        Self::build(model, sys, active, Some(Some(&pattern)), Some(work))
    }

    /// The symbolic analysis of the factorized matrix (None without a foundation, where K alone
    /// is factorized by Cholesky).
    pub fn pattern(&self) -> Option<&Pattern> {
        match &self.f0 {
            Factor::Ldlt(f) => Some(f.pattern()),
            Factor::Llt { .. } => None,
        }
    }

    /// `masked`: None for the compact layout (rows of the active nodes only), Some(pattern to
    /// reuse, if any) for the layout on every contact node.
    #[allow(non_snake_case)]
    fn build(
        model: &Model,
        sys: &System,
        active: &[bool],
        masked: Option<Option<&Pattern>>,
        work: Option<&mut Refactor>,
    ) -> Result<Self, Error> {
        let nf = sys.K.nrows;
        let mut na = 0;
        let idx: Vec<Option<usize>> = active
            .iter()
            .enumerate()
            .map(|(i, &a)| match masked {
                Some(_) => a.then_some(i),
                None => a.then(|| {
                    na += 1;
                    na - 1
                }),
            })
            .collect();
        let n_active = active.iter().filter(|&&a| a).count();
        if masked.is_some() {
            na = active.len();
        }
        let modes = model.rigid_modes.clone();
        let m = modes.len();
        if n_active == 0 && m > 0 {
            return Err(Error::IllPosed(format!(
                "no node of the plate is in contact with the foundation and its supports leave {m} \
                 rigid-body motion(s) free (translation/rotation): it has no equilibrium; add \
                 supports or a foundation"
            )));
        }
        let pins = if m > 0 { pick_pins(&modes, &contact_w_dofs(model)) } else { Vec::new() };
        let mut is_pin = vec![false; nf];
        pins.iter().for_each(|&p| is_pin[p] = true);
        let mut a = Triplets::new(na, nf);
        let mut t = Triplets::new(na, na);
        if masked.is_some() {
            // every entry kept (the pattern), the inactive ones zeroed; −T_ii r_i = 0 off the set
            a.entries =
                sys.A.entries.iter().map(|&(i, j, v)| (i, j, if active[i] { v } else { 0.0 })).collect();
            t.entries = sys
                .T
                .entries
                .iter()
                .map(|&(i, j, v)| (i, j, if active[i] && active[j] { v } else { 0.0 }))
                .collect();
            let diag = sys.T.diagonal();
            t.entries.extend((0..na).map(|i| (i, i, if active[i] { 0.0 } else { diag[i] })));
        } else {
            a.entries = sys.A.entries.iter().filter_map(|&(i, j, v)| idx[i].map(|i| (i, j, v))).collect();
            t.entries = sys.T.entries.iter().filter_map(|&(i, j, v)| Some((idx[i]?, idx[j]?, v))).collect();
        }
        // the matrix: K without the pins' rows and columns, a unit diagonal at each pin, then
        // the contact rows (one sequence of entries; K is not copied)
        let pin_diag: Vec<(usize, usize, f64)> = pins.iter().map(|&p| (p, p, 1.0)).collect();
        let mut contact = Vec::with_capacity(2 * a.entries.len() + t.entries.len());
        for &(i, j, v) in &a.entries {
            if !is_pin[j] {
                contact.push((nf + i, j, v));
                contact.push((j, nf + i, v));
            }
        }
        for &(i, j, v) in &t.entries {
            contact.push((nf + i, nf + j, -v));
        }
        let parts: [&[(usize, usize, f64)]; 3] = [&sys.K.entries, &pin_diag, &contact];
        let s0 = Stacked { n: nf + na, parts: &parts, skip: &is_pin };
        let what = "plate–foundation matrix [K Aᵀ; A −T] (rigid modes split off)";
        let f0 = if na == 0 {
            let mut k0 = Triplets::new(nf, nf);
            k0.entries.extend(sys.K.entries.iter().copied().filter(|&(i, j, _)| !is_pin[i] && !is_pin[j]));
            k0.entries.extend_from_slice(&pin_diag);
            Factor::cholesky(&k0, "plate stiffness K")?
        } else if let Some(w) = work {
            let buffer = std::mem::take(&mut w.buffer);
            Factor::Ldlt(Box::new(Ldlt::refactor(&w.pattern, s0, buffer, what)?))
        } else if let Some(p) = masked.flatten() {
            Factor::Ldlt(Box::new(Ldlt::refactor(p, s0, Vec::new(), what)?))
        } else {
            // each contact row ordered with the DOFs it couples (factorization::Ldlt::with_anchors):
            // its node's, or its element's for one constant pressure per element
            let dpn = model.dofs_per_node;
            let unknown_of_row: Vec<usize> = match masked {
                Some(_) => (0..na).collect(),
                None => (0..active.len()).filter(|&i| active[i]).collect(),
            };
            let free_dofs = |nodes: &[usize]| -> Vec<usize> {
                nodes
                    .iter()
                    .flat_map(|&n| (0..dpn).filter_map(move |d| model.free_index[n * dpn + d]))
                    .collect()
            };
            let per_element = sys.pressure != crate::scene::Pressure::Bilinear;
            let anchors: Vec<Vec<usize>> = unknown_of_row
                .iter()
                .map(|&c| {
                    if per_element {
                        free_dofs(&model.elements[c].nodes)
                    } else {
                        free_dofs(&[model.contact_nodes[c]])
                    }
                })
                .collect();
            // the plate block by nested dissection of the mesh (each DOF at its node)
            let coords = crate::factorization::nested_dissection::dof_positions(
                &model.nodes,
                dpn,
                &model.free_index,
                nf,
            );
            let anchors = Anchors { n_lead: nf, rows: &anchors, coords: Some(&coords) };
            Factor::Ldlt(Box::new(Ldlt::with_anchors_stacked(s0, anchors, what)?))
        };
        let G: Vec<Vec<f64>> = modes.iter().map(|phi| a.mul_vec(phi)).collect();
        let mut Y = Mat::<f64>::zeros(nf + na, m);
        for (k, g) in G.iter().enumerate() {
            for i in 0..na {
                Y[(nf + i, k)] = g[i];
            }
        }
        f0.solve_mat(&mut Y);
        let C = nalgebra::DMatrix::<f64>::from_fn(m, m, |p, q| {
            let c: f64 = (0..na).map(|i| G[p][i] * Y[(nf + i, q)]).sum();
            let d: f64 = (0..na).map(|i| G[q][i] * Y[(nf + i, p)]).sum();
            0.5 * (c + d)
        });
        let (c_pinv, rank) = pseudo_inverse(&C);
        Ok(Self { nf, idx, na, pins, modes, G, f0, Y, c_pinv, rank, a, t, k: sys.K.clone() })
    }

    /// How many rigid modes the contact set restrains (the rank of C); equal to the number of
    /// modes when the displacement is unique.
    pub fn rigid_rank(&self) -> usize {
        self.rank
    }

    /// The bordered solve, in place on a block of columns: on entry `x` holds the rows off the
    /// pins (pin rows ignored) and the contact rows, `bb[c]` the balance rows of column `c`; on
    /// exit `x` holds [v; r_active] and the return value α per column.
    fn bordered_block(&self, x: &mut Mat<f64>, bb: &[Vec<f64>]) -> Vec<Vec<f64>> {
        let (nf, na, m) = (self.nf, self.na, self.modes.len());
        for c in 0..x.ncols() {
            for &p in &self.pins {
                x[(p, c)] = 0.0;
            }
        }
        self.f0.solve_mat(x);
        // α = C⁺ (Bᵀ x₀ − b_b), x = x₀ − Y α
        (0..x.ncols())
            .map(|c| {
                let rhs: Vec<f64> = (0..m)
                    .map(|k| (0..na).map(|i| self.G[k][i] * x[(nf + i, c)]).sum::<f64>() - bb[c][k])
                    .collect();
                let alpha: Vec<f64> =
                    (0..m).map(|p| (0..m).map(|q| self.c_pinv[(p, q)] * rhs[q]).sum()).collect();
                for (k, &al) in alpha.iter().enumerate() {
                    for i in 0..nf + na {
                        x[(i, c)] -= self.Y[(i, k)] * al;
                    }
                }
                alpha
            })
            .collect()
    }

    /// [`Self::bordered_block`] for one column: rows off the pins `bp`, contact rows `br`,
    /// balance rows `bb`. Returns (v, r_active, α).
    fn bordered(&self, bp: &[f64], br: &[f64], bb: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let (nf, na) = (self.nf, self.na);
        let mut x = Mat::from_fn(nf + na, 1, |i, _| if i < nf { bp[i] } else { br[i - nf] });
        let alpha = self.bordered_block(&mut x, &[bb.to_vec()]).pop().unwrap_or_default();
        let v: Vec<f64> = (0..nf).map(|i| x[(i, 0)]).collect();
        let r: Vec<f64> = (0..na).map(|i| x[(nf + i, 0)]).collect();
        (v, r, alpha)
    }

    fn assemble_u(&self, v: &[f64], alpha: &[f64]) -> Vec<f64> {
        let mut u = v.to_vec();
        for (phi, &al) in self.modes.iter().zip(alpha) {
            u.iter_mut().zip(phi).for_each(|(u, p)| *u += al * p);
        }
        u
    }

    /// Solve $S[\mathbf u; \mathbf r_C] = [\mathbf b_u; \mathbf b_r]$ (`b_r` in active numbering)
    /// with two steps of iterative refinement on the split system, whose residuals are computed
    /// with $K\mathbf v$ (never $K\Phi$).
    pub fn solve(&self, b_u: &[f64], b_r: &[f64]) -> SplitSolution {
        self.solve_steps(b_u, b_r, 2)
    }

    /// [`Self::solve`] with `steps` steps of iterative refinement.
    pub fn solve_steps(&self, b_u: &[f64], b_r: &[f64], steps: usize) -> SplitSolution {
        let bb: Vec<f64> = self.modes.iter().map(|phi| dot(phi, b_u)).collect();
        let (v, r, alpha) = self.bordered(b_u, b_r, &bb);
        self.refine(SplitSolution { u: Vec::new(), v, alpha, r_active: r }, b_u, b_r, steps)
    }

    /// `steps` more steps of iterative refinement of a solution of the same right-hand side:
    /// `solve_steps(b, 1)` refined by one step is `solve_steps(b, 2)`, operation for operation.
    pub fn refine(&self, s: SplitSolution, b_u: &[f64], b_r: &[f64], steps: usize) -> SplitSolution {
        let bb: Vec<f64> = self.modes.iter().map(|phi| dot(phi, b_u)).collect();
        let SplitSolution { mut v, mut alpha, r_active: mut r, .. } = s;
        for _ in 0..steps {
            // residuals of the split system
            let kv = self.k.mul_vec(&v);
            let atr = self.a.tmul_vec(&r);
            let rp: Vec<f64> = (0..self.nf).map(|i| b_u[i] - kv[i] - atr[i]).collect();
            let av = self.a.mul_vec(&v);
            let tr = self.t.mul_vec(&r);
            let rr: Vec<f64> = (0..self.na)
                .map(|i| {
                    let ga: f64 = self.G.iter().zip(&alpha).map(|(g, a)| g[i] * a).sum();
                    b_r[i] - (av[i] + ga - tr[i])
                })
                .collect();
            let rb: Vec<f64> = self.G.iter().zip(&bb).map(|(g, b)| b - dot(g, &r)).collect();
            let (dv, dr, da) = self.bordered(&rp, &rr, &rb);
            v.iter_mut().zip(&dv).for_each(|(a, d)| *a += d);
            r.iter_mut().zip(&dr).for_each(|(a, d)| *a += d);
            alpha.iter_mut().zip(&da).for_each(|(a, d)| *a += d);
        }
        for &p in &self.pins {
            v[p] = 0.0;
        }
        SplitSolution { u: self.assemble_u(&v, &alpha), v, alpha, r_active: r }
    }

    /// Solve for several right-hand sides (columns of `b`, length n_u + n_active), in place;
    /// on return each column holds $[\mathbf u; \mathbf r_C]$ (no refinement: for building
    /// condensed matrices).
    pub fn solve_mat(&self, b: &mut Mat<f64>) {
        let nf = self.nf;
        let bb: Vec<Vec<f64>> = (0..b.ncols())
            .map(|c| self.modes.iter().map(|phi| (0..nf).map(|i| phi[i] * b[(i, c)]).sum()).collect())
            .collect();
        let alpha = self.bordered_block(b, &bb);
        // u = v + Φ α
        for (c, al) in alpha.iter().enumerate() {
            for (phi, &a) in self.modes.iter().zip(al) {
                for i in 0..nf {
                    b[(i, c)] += a * phi[i];
                }
            }
        }
    }

    /// The fields of the solve with the load $R$ and zero gap on the contact set:
    /// $\mathbf r = 0$ off the set, $\mathbf g = T\mathbf r - A\mathbf u$.
    pub fn fields(&self, sys: &System) -> Fields {
        let s = self.solve(&sys.R, &vec![0.0; self.na]);
        self.to_fields(sys, s)
    }

    /// Contact rows of the split system (the active nodes; every contact node when masked).
    pub fn contact_rows(&self) -> usize {
        self.na
    }

    /// Fields of a split solution (reactions scattered to all contact nodes, gap recomputed).
    pub fn to_fields(&self, sys: &System, s: SplitSolution) -> Fields {
        let r: Vec<f64> = self.idx.iter().map(|i| i.map_or(0.0, |i| s.r_active[i])).collect();
        let g = super::gap(sys, &s.u, &r);
        Fields { u: s.u, r, g, elastic: s.v }
    }
}

/// Pseudo-inverse of a small symmetric matrix by its eigendecomposition, eigenvalues below
/// `1e-10 · max |λ| · m` treated as zero; returns it and the numerical rank.
pub(crate) fn pseudo_inverse(c: &nalgebra::DMatrix<f64>) -> (nalgebra::DMatrix<f64>, usize) {
    let m = c.nrows();
    if m == 0 {
        return (nalgebra::DMatrix::zeros(0, 0), 0);
    }
    let eig = c.clone().symmetric_eigen();
    let lmax = eig.eigenvalues.iter().fold(0.0_f64, |a, &l| a.max(l.abs()));
    let tol = 1e-10 * lmax * m as f64;
    let mut p = nalgebra::DMatrix::<f64>::zeros(m, m);
    let mut rank = 0;
    for k in 0..m {
        let l = eig.eigenvalues[k];
        if l.abs() > tol && lmax > 0.0 {
            rank += 1;
            let v = eig.eigenvectors.column(k);
            p += (v * v.transpose()) / l;
        }
    }
    (p, rank)
}
