//! The formulation as a type: which of the paper's three LCPs, and everything that depends on
//! the choice — its order, the class of its matrix (which decides the solvers that apply), the
//! meaning of its variables, how to build and solve it.
//!
//! | | variables $z$ / $w$ | order | $M$ |
//! |---|---|---|---|
//! | [`Formulation::F1`], eqs. (25)–(28) | $(\mathbf u^+, \mathbf u^-, \mathbf r)$ / (equilibrium, −equilibrium, $\mathbf g$) | $2n_u + n_c$ | $M + M^\top \succeq 0$ with zero blocks: not a P-matrix |
//! | [`Formulation::F2`], eqs. (29)–(31) | $\mathbf r\,(, \boldsymbol\alpha^+, \boldsymbol\alpha^-)$ / $\mathbf g\,(,$ rigid balance$)$ | $n_c + 2m$ | SPD $P$; bordered by $G = A\Phi$ (not a P-matrix) when $m > 0$ |
//! | [`Formulation::F3`], eqs. (32)–(35) | $\mathbf g$ / $\mathbf r$ | $n_c$ | symmetric positive (semi-)definite |
//!
//! ($n_u$ free plate DOFs, $n_c$ contact nodes, $m$ rigid-body modes.) No code outside this file
//! matches on formulation numbers: the scene's number becomes a [`Formulation`] here, and the
//! result's number comes from [`Formulation::number`].

use super::condensed::{self, Linear};
use super::{f1, f2, f3, Fields, Outcome};
use crate::assembly::System;
use crate::lcp::Settings;
use crate::model::Model;
use crate::scene::FormulationChoice;
use crate::Error;

/// One of the paper's three LCP formulations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Formulation {
    /// Formulation 1, eqs. (25)–(28): plate displacements (split u = u⁺ − u⁻) and pressures.
    F1,
    /// Formulation 2, eqs. (29)–(31): contact pressures, M = P = A K⁻¹ Aᵀ + T.
    F2,
    /// Formulation 3, eqs. (32)–(35), by condensation: z the gap, w the reaction.
    F3,
}

/// What the theory guarantees of an LCP matrix, and so which solvers apply.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MatrixClass {
    /// symmetric positive (semi-)definite: Lemke and block principal pivoting both apply
    SymmetricPositive,
    /// $M + M^\top \succeq 0$ (copositive-plus) with zero diagonal blocks, so not a P-matrix:
    /// Lemke solves it or proves it infeasible; block principal pivoting is not guaranteed
    CopositivePlus,
}

impl MatrixClass {
    /// Whether block principal pivoting is guaranteed (it needs a P-matrix).
    pub fn block_pivoting_applies(self) -> bool {
        self == MatrixClass::SymmetricPositive
    }
}

/// A block of LCP variables: entries `start..start + len` of `z` (or of `w` and the rows of
/// `M`, `q`) and what they are.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Block {
    /// short name (`u_plus`, `r`, `g`, …)
    pub name: &'static str,
    /// first index
    pub start: usize,
    /// number of entries
    pub len: usize,
    /// what the entries are
    pub meaning: &'static str,
    /// whether the entries run over the free plate DOFs (one per DOF, in DOF order)
    pub per_dof: bool,
}

const R_MEANING: &str = "nodal contact pressure at the contact nodes";
const G_MEANING: &str = "weighted gap g = T r - A u at the contact nodes";

fn block(name: &'static str, start: usize, len: usize, meaning: &'static str) -> Block {
    Block { name, start, len, meaning, per_dof: false }
}

fn dof_block(name: &'static str, start: usize, len: usize, meaning: &'static str) -> Block {
    debug_assert!(PER_DOF_BLOCKS.contains(&name));
    Block { name, start, len, meaning, per_dof: true }
}

/// The names of the blocks that run over the free plate DOFs (formulation 1's).
pub const PER_DOF_BLOCKS: [&str; 4] = ["u_plus", "u_minus", "equilibrium", "equilibrium_neg"];

impl Formulation {
    /// The three, in the paper's order.
    pub const ALL: [Formulation; 3] = [Formulation::F1, Formulation::F2, Formulation::F3];

    /// The paper's number, 1, 2 or 3 (the result's `solve.formulation`).
    pub fn number(self) -> u8 {
        match self {
            Formulation::F1 => 1,
            Formulation::F2 => 2,
            Formulation::F3 => 3,
        }
    }

    /// The formulation a scene asks for (`None`: auto).
    pub fn from_choice(choice: FormulationChoice) -> Option<Formulation> {
        match choice {
            FormulationChoice::Auto => None,
            FormulationChoice::F1 => Some(Formulation::F1),
            FormulationChoice::F2 => Some(Formulation::F2),
            FormulationChoice::F3 => Some(Formulation::F3),
        }
    }

    /// The one `auto` picks: formulation 2 when K is positive definite (the paper's most robust,
    /// §3.1), else formulation 3 (condensation with the factor already computed, K never
    /// inverted).
    pub fn auto(model: &Model) -> Formulation {
        if model.rigid_modes.is_empty() {
            Formulation::F2
        } else {
            Formulation::F3
        }
    }

    /// The formulation of a choice, and why; `condensed`: the run's factor is the condensed
    /// operator of a half-space ([`Linear::Condensed`]), from which formulation 3 is built.
    pub fn choose(choice: FormulationChoice, model: &Model, condensed: bool) -> (Formulation, String) {
        if let Some(f) = Formulation::from_choice(choice) {
            return (f, format!("formulation {} requested", f.number()));
        }
        let f = Formulation::auto(model);
        let why = match f {
            Formulation::F3 if condensed => format!(
                "auto: the plate has {} rigid-body mode(s), so formulation 3 (M = P̃⁻¹ − Y C⁺ Yᵀ from the condensed half-space operator P̃ = A K⁺ Aᵀ + T: K factorized once with the rigid modes pinned, P̃ by dense Cholesky; order n_c)",
                model.rigid_modes.len()
            ),
            Formulation::F3 => format!(
                "auto: the plate has {} rigid-body mode(s), so formulation 3 (condensation onto the contact nodes with the factor of the bilateral system already computed; order n_c, K never inverted)",
                model.rigid_modes.len()
            ),
            Formulation::F1 | Formulation::F2 => "auto: K is positive definite, so formulation 2 (P = A K⁻¹ Aᵀ + T, order n_c; the paper's most robust, §3.1)".into(),
        };
        (f, why)
    }

    /// The order of its LCP on a model with `nc` contact-pressure unknowns
    /// (`System::weights.len()`: the contact nodes, or the elements with one pressure per element).
    pub fn order(self, model: &Model, nc: usize) -> usize {
        match self {
            Formulation::F1 => 2 * model.n_free + nc,
            Formulation::F2 => nc + 2 * model.rigid_modes.len(),
            Formulation::F3 => nc,
        }
    }

    /// Values (f64) the build holds besides M: formulation 2's Schur complement
    /// ([`super::f2::contact_matrix`]) the trailing front of its factor, its copy $W$ and the
    /// complement, $\frac52 n_c^2$; formulation 3's condensation solves [`super::BLOCK`] columns
    /// of length n_u + n_c at a time. `nc` as in [`Formulation::order`].
    pub fn build_workspace(self, model: &Model, nc: usize) -> usize {
        match self {
            Formulation::F1 => 0,
            Formulation::F2 => 5 * nc * nc / 2,
            Formulation::F3 => (model.n_free + nc) * nc.min(super::BLOCK),
        }
    }

    /// The class of its matrix on a model.
    pub fn matrix_class(self, model: &Model) -> MatrixClass {
        match self {
            Formulation::F1 => MatrixClass::CopositivePlus,
            Formulation::F2 if !model.rigid_modes.is_empty() => MatrixClass::CopositivePlus,
            Formulation::F2 | Formulation::F3 => MatrixClass::SymmetricPositive,
        }
    }

    /// What the entries of z and of w are (golden LCP files, diagnostics).
    /// `nc` as in [`Formulation::order`].
    pub fn variables(self, model: &Model, nc: usize) -> (Vec<Block>, Vec<Block>) {
        let nf = model.n_free;
        let nr = model.rigid_modes.len();
        match self {
            Formulation::F1 => (
                vec![
                    dof_block("u_plus", 0, nf, "positive part of the free plate DOFs, u = u_plus - u_minus"),
                    dof_block("u_minus", nf, nf, "negative part of the free plate DOFs"),
                    block("r", 2 * nf, nc, R_MEANING),
                ],
                vec![
                    dof_block("equilibrium", 0, nf, "K u + A^T r - R (zero at a solution)"),
                    dof_block("equilibrium_neg", nf, nf, "-(K u + A^T r - R)"),
                    block("g", 2 * nf, nc, G_MEANING),
                ],
            ),
            Formulation::F2 => {
                let mut z = vec![block("r", 0, nc, R_MEANING)];
                let mut w = vec![block("g", 0, nc, G_MEANING)];
                if nr > 0 {
                    z.push(block("alpha_plus", nc, nr, "positive part of the rigid-body amplitudes"));
                    z.push(block("alpha_minus", nc + nr, nr, "negative part of the rigid-body amplitudes"));
                    w.push(block("rigid_balance", nc, nr, "G^T r - Phi^T R (zero at a solution)"));
                    w.push(block("rigid_balance_neg", nc + nr, nr, "-(G^T r - Phi^T R)"));
                }
                (z, w)
            }
            Formulation::F3 => (vec![block("g", 0, nc, G_MEANING)], vec![block("r", 0, nc, R_MEANING)]),
        }
    }

    /// Build its LCP, solve it with `settings` and recover the fields. `factor` and `bilateral`
    /// are the bilateral solve's factor and fields (formulation 3 condenses with them); with a
    /// half-space the factor is the condensed one ([`Linear::Condensed`]: K factorized once, the
    /// dense P̃ = A K⁺ Aᵀ + T), and formulations 2 and 3 are built from it.
    pub fn solve(
        self,
        model: &Model,
        system: &System,
        factor: &Linear,
        bilateral: &Fields,
        settings: &Settings,
    ) -> Result<Outcome, Error> {
        match (self, factor) {
            (Formulation::F1, _) => f1::solve(system, settings),
            (Formulation::F2, Linear::Split(_)) => f2::solve(model, system, settings),
            (Formulation::F2, Linear::Condensed(c)) => condensed::solve_f2(model, system, c, settings),
            (Formulation::F3, Linear::Split(s)) => f3::solve(system, s, bilateral, settings),
            (Formulation::F3, Linear::Condensed(c)) => condensed::solve_f3(system, c, bilateral, settings),
        }
    }
}

impl std::fmt::Display for Formulation {
    /// `formulation 1`, `formulation 2` or `formulation 3`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "formulation {}", self.number())
    }
}
