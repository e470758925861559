//! The sparse tensionless solver: block principal pivoting (a primal–dual active-set method)
//! on the full sparse plate–foundation system, with no dense contact matrix.
//!
//! Formulation 2's LCP (eqs. 29–31) in the reactions, $\mathbf g = P\mathbf r - H \ge 0 \perp
//! \mathbf r \ge 0$ with $P = AK^{-1}A^\top + T$, is never formed. For a guess $C$ of the contact
//! set, the principal-pivoting point ($\mathbf g_C = 0$, $\mathbf r_{\bar C} = 0$) is the
//! solution of the saddle-point system of eqs. (23)–(24) restricted to $C$,
//!
//! $$ \begin{bmatrix}K & A_C^\top\\ A_C & -T_{CC}\end{bmatrix}
//!    \begin{bmatrix}\mathbf u\\ \mathbf r_C\end{bmatrix} = \begin{bmatrix}R\\ 0\end{bmatrix},
//!    \qquad \mathbf g_{\bar C} = T_{\bar C C}\mathbf r_C - A_{\bar C}\mathbf u , $$
//!
//! because eliminating $\mathbf u$ gives $P_{CC}\mathbf r_C = H_C$ — so each iteration is one
//! sparse solve, with the plate's rigid modes split off exactly (a free plate's balance rows
//! $\Phi^\top$ are part of every solve, which is formulation 2's bordered LCP for free plates
//! without its $\boldsymbol\alpha^\pm$ split). The system of a set is the last
//! $LDL^\top$ factorization bordered by the nodes added and removed since
//! ([`SplitFactor::update`], a dense Schur complement of their count), or, when they are more
//! than [`SplitFactor::border_limit`], a new factorization of the set, the base of the next
//! borders (docs/method/active-set.md §3). The point of an intermediate set is computed with one
//! step of iterative refinement (its signs only choose the next exchange), a point that looks
//! feasible with the two steps of every other solve before it is accepted.
//!
//! **The iteration** (Kostreva 1978; Júdice & Pires 1994; the same rules as [`crate::lcp::bpp`]):
//! start from a given set ([`Start`]: the contact set of a coarser mesh, [`crate::run::coarse`])
//! or the bilateral solution's compressed nodes $C_0 = \{i : r^{\rm bil}_i > 0\}$; at
//! the point of $C_k$ find the infeasible nodes
//! $H = \{i\in C: r_i < 0\}\cup\{i\notin C: g_i < 0\}$ (signs judged against the certificate's
//! scales, [`Settings::sign_tol`]); $H = \emptyset$ is the solution; otherwise exchange all of
//! $H$ between $C$ and $\bar C$ while $|H|$ reaches new minima, up to [`Settings::max_stall`]
//! times without one, then only the largest index of $H$ (Murty's single principal pivot,
//! finite for the P-matrix $P$ of a supported plate) until $|H|$ drops below its best value.
//! Exchanging all of $H$ is the primal–dual active-set step of Hintermüller, Ito & Kunisch
//! (2003), i.e. a semismooth Newton step on $\min(\mathbf r, \mathbf g) = 0$ — the method of
//! deal.II's step-41; docs/method/active-set.md derives it.
//!
//! **Termination** is guaranteed by the cap [`Settings::max_iterations`]; reaching it, or
//! meeting a contact set that leaves the plate without equilibrium, is a status, and the caller
//! ([`crate::run`]) then hands the problem over to the condensed LCP (formulation 3 + Lemke)
//! when that fits in memory. The answer is certified by [`crate::certificate`] like every other
//! path.

use super::rigid_split::{BorderCache, SplitFactor};
use super::Fields;
use crate::assembly::System;
use crate::certificate::CERT_SIGN;
use crate::model::Model;
use crate::sparse::norm_inf;
use crate::Error;
use std::time::Instant;

/// Settings of the active-set solver.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// iteration cap (0: [`default_cap`] of the number of contact nodes)
    pub max_iterations: usize,
    /// block exchanges without a new minimum of |H| before single (Murty) pivots
    pub max_stall: usize,
    /// a reaction (gap) is negative when below −`sign_tol` times the certificate's reaction
    /// (displacement) scale; 100× tighter than the certificate's [`CERT_SIGN`], so that an
    /// accepted point passes it with margin
    pub sign_tol: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings { max_iterations: 0, max_stall: 3, sign_tol: 1e-2 * CERT_SIGN }
    }
}

impl Settings {
    /// Check the settings.
    pub fn validate(&self) -> Result<(), Error> {
        if !(self.sign_tol > 0.0 && self.sign_tol < 1e-3) {
            return Err(Error::Numerical(format!(
                "active-set settings: sign_tol = {} must be in (0, 1e-3)",
                self.sign_tol
            )));
        }
        Ok(())
    }
}

/// The default cap for `n` contact nodes: max(50, ⌈2√n⌉), as for [`crate::lcp::bpp`] (each
/// iteration here costs one sparse refactorization, about one bilateral solve).
pub fn default_cap(n: usize) -> usize {
    50.max((2.0 * (n as f64).sqrt()).ceil() as usize)
}

/// How the solver ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// no infeasible node: the point solves the LCP
    Solved,
    /// the iteration cap was reached
    MaxIterations,
    /// a contact set left the plate without equilibrium, or a factorization failed
    NumericalError,
}

impl Status {
    /// Name used in the result.
    pub fn as_str(&self) -> &'static str {
        match self {
            Status::Solved => "solved",
            Status::MaxIterations => "max_iterations",
            Status::NumericalError => "numerical_error",
        }
    }
}

/// What the solver did.
#[derive(Debug, Clone, PartialEq)]
pub struct Info {
    /// final status
    pub status: Status,
    /// iterations (one refactorization each; 0: the warm start was the solution)
    pub iterations: usize,
    /// how many of them were single Murty pivots
    pub murty_steps: usize,
    /// |H| at each point, starting with the warm start's
    pub infeasible: Vec<usize>,
    /// nodes in contact at the end
    pub contact: usize,
    /// seconds in factorizations and bordered updates
    pub factor_seconds: f64,
    /// sparse factorizations made (0 when every set was bordered from the start's)
    pub factorizations: usize,
    /// sets solved by bordering the last factorization ([`SplitFactor::update`])
    pub updates: usize,
    /// seconds in solves and sign checks
    pub solve_seconds: f64,
    /// a sentence on how it ended
    pub diagnosis: String,
    /// where the iteration started ([`Start`]), a sentence
    pub start: String,
    /// the coarse levels of a predicted start, coarsest first (empty: the bilateral start)
    pub levels: Vec<Level>,
}

/// Where the iteration starts.
pub enum Start<'a> {
    /// the bilateral factorization (whose symbolic analysis is reused) and its fields: the
    /// first set is the bilateral solution's compressed nodes
    Bilateral(&'a SplitFactor, &'a Fields),
    /// a predicted contact set (one flag per contact node; [`crate::run::coarse`] predicts it
    /// from coarser meshes, listed coarsest first): the first factorization makes the symbolic
    /// analysis, the others reuse it
    Set(Vec<bool>, Vec<Level>),
}

/// One coarse level of a predicted start ([`Start::Set`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Level {
    /// the coarse mesh (full-plate element counts)
    pub mesh: (usize, usize),
    /// the active-set iterations on it (a dense level's LCP pivots)
    pub iterations: usize,
    /// wall time of its analysis, the coarser levels it started from included, s
    pub seconds: f64,
}

impl Level {
    /// Levels in words, coarsest first ("32 × 32: 12 iteration(s), …").
    pub fn describe(levels: &[Level]) -> String {
        levels
            .iter()
            .map(|l| format!("{} × {}: {} iteration(s)", l.mesh.0, l.mesh.1, l.iterations))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// Solve the tensionless problem from `start`. Returns the fields of the last point (the
/// solution when the status is [`Status::Solved`]) and the rigid rank of its contact set
/// ([`SplitFactor::rigid_rank`]), with the info.
pub fn solve(
    model: &Model,
    sys: &System,
    start: Start,
    settings: &Settings,
    progress: &crate::progress::Progress,
) -> Result<(Option<(Fields, usize)>, Info), Error> {
    settings.validate()?;
    let nc = sys.T.nrows;
    let cap = if settings.max_iterations == 0 { default_cap(nc) } else { settings.max_iterations };
    // the factor the next sets are bordered from ([`SplitFactor::update`]) and the border
    // columns met so far (None until a first factorization exists)
    let (mut base, mut active, levels) = match start {
        Start::Bilateral(bilateral, bil) => {
            let mut set: Vec<bool> = bil.r.iter().map(|&r| r > 0.0).collect();
            // a start with no node in contact leaves a free plate's rigid modes without
            // equilibrium (the bilateral solution pulls everywhere: the load hangs on piles that
            // pull, say): start from the node the bilateral solution pulls least instead
            if !model.rigid_modes.is_empty() && !set.iter().any(|&a| a) {
                if let Some(i) = (0..bil.r.len()).max_by(|&a, &b| bil.r[a].total_cmp(&bil.r[b])) {
                    set[i] = true;
                }
            }
            (Some(bilateral.clone()), set, Vec::new())
        }
        Start::Set(set, levels) => (None, set, levels),
    };
    let mut cache = BorderCache::default();
    let start = match levels.last() {
        None => "the bilateral solution's compressed nodes".to_string(),
        Some(last) => format!(
            "the contact set of the same scene meshed {} × {} ({} of {nc} contact nodes; coarse levels {})",
            last.mesh.0,
            last.mesh.1,
            active.iter().filter(|&&a| a).count(),
            Level::describe(&levels)
        ),
    };
    if active.len() != nc {
        return Err(Error::Numerical(format!(
            "active set: a start of {} flags for {nc} contact nodes",
            active.len()
        )));
    }
    let mut info = Info {
        status: Status::NumericalError,
        iterations: 0,
        murty_steps: 0,
        infeasible: Vec::new(),
        contact: 0,
        factor_seconds: 0.0,
        factorizations: 0,
        updates: 0,
        solve_seconds: 0.0,
        diagnosis: String::new(),
        start,
        levels,
    };
    let (mut best, mut stall) = (usize::MAX, settings.max_stall);
    loop {
        progress.stage(&format!(
            "active set: iteration {}, {} nodes in contact, infeasible before: {:?}",
            info.iterations,
            active.iter().filter(|&&a| a).count(),
            info.infeasible.last()
        ));
        let t0 = Instant::now();
        // the set's system: bordered from the last factorization while the border is small
        // enough, else factorized afresh (and then the base of the next borders)
        // a new factorization of the set: the last base is not bordered from again, so it is
        // freed first and two factors of this system are never held at once (a bilateral
        // start's factor stays: its caller keeps it for a hand-over)
        let fresh = |base: &mut Option<SplitFactor>, cache: &mut BorderCache| {
            drop(base.take());
            cache.clear();
            SplitFactor::new(model, sys, &active)
        };
        let bordered = base.as_ref().and_then(|b| {
            let size = b.border_size(&active);
            (size <= b.border_limit()).then(|| b.update(model, sys, &active, &mut cache).ok()).flatten()
        });
        let factor = match bordered {
            Some(f) => {
                info.updates += 1;
                f
            }
            None => match fresh(&mut base, &mut cache) {
                Ok(f) => {
                    info.factorizations += 1;
                    base = Some(f.clone());
                    f
                }
                Err(e) => {
                    info.diagnosis = format!("iteration {}: {e}", info.iterations);
                    return Ok((None, info));
                }
            },
        };
        let t1 = Instant::now();
        info.factor_seconds += (t1 - t0).as_secs_f64();
        // one step of iterative refinement decides the exchanges; a point that looks feasible
        // gets the second step of every other solve ([`SplitFactor::solve`]) before it is judged
        let zero = vec![0.0; factor.contact_rows()];
        let s1 = factor.solve_load(sys, 1);
        let mut f = factor.to_fields(sys, s1.clone());
        let mut h = infeasible(sys, &f, &active, settings.sign_tol);
        if h.is_empty() {
            f = factor.to_fields(sys, factor.refine(s1, &sys.R, &zero, 1));
            h = infeasible(sys, &f, &active, settings.sign_tol);
        }
        info.solve_seconds += t1.elapsed().as_secs_f64();
        info.infeasible.push(h.len());
        if h.is_empty() {
            info.status = Status::Solved;
            info.contact = active.iter().filter(|&&a| a).count();
            info.diagnosis = format!(
                "no infeasible node after {} iteration(s) ({} of them single Murty pivots); {} of {nc} \
                 nodes in contact",
                info.iterations, info.murty_steps, info.contact
            );
            let fields = Fields { r: f.r.iter().map(|&r| r.max(0.0)).collect(), ..f };
            return Ok((Some((fields, factor.rigid_rank())), info));
        }
        if info.iterations >= cap {
            info.status = Status::MaxIterations;
            info.diagnosis = format!("iteration cap ({cap}) reached with {} infeasible node(s)", h.len());
            return Ok((Some((f, factor.rigid_rank())), info));
        }
        info.iterations += 1;
        drop(factor);
        if h.len() < best {
            best = h.len();
            stall = settings.max_stall;
            h.iter().for_each(|&i| active[i] = !active[i]);
        } else if stall > 0 {
            stall -= 1;
            h.iter().for_each(|&i| active[i] = !active[i]);
        } else {
            info.murty_steps += 1;
            if let Some(&i) = h.last() {
                active[i] = !active[i];
            }
        }
    }
}

/// The infeasible nodes of a point, in increasing order: a negative reaction on the set, a
/// negative gap off it, judged against the certificate's scales (reactions against the
/// largest, gaps per unit area against the larger of the largest gap and the largest nodal
/// deflection).
fn infeasible(sys: &System, f: &Fields, active: &[bool], tol: f64) -> Vec<usize> {
    let r_max = norm_inf(&f.r);
    let gap: Vec<f64> = f.g.iter().zip(&sys.weights).map(|(g, a)| g / a).collect();
    let g_max = norm_inf(&gap).max(sys.nodal_deflection_max(&f.u));
    (0..active.len())
        .filter(|&i| if active[i] { f.r[i] < -tol * r_max } else { gap[i] < -tol * g_max })
        .collect()
}

/// Above this many contact nodes `solver.lcp = "auto"` (with `formulation = "auto"`) takes the
/// active-set solver on a Winkler foundation: the dense LCP of order n_c costs n_c² memory and
/// its condensation n_c sparse solves, while Lemke stays the cheap reference below
/// (the same size as [`crate::lcp::Settings::auto_lemke_max_n`]).
pub const AUTO_MIN_CONTACT_NODES: usize = 800;

/// Whether a scene is solved by the active-set solver, and why (None: the paper's
/// formulations and Lemke). On auto it is above `min_contact` contact nodes
/// ([`AUTO_MIN_CONTACT_NODES`] for a run, 0 for a `--target-error` level). An explicit
/// `solver.lcp = "active-set"` that the scene cannot use is refused, naming the keys.
pub fn choose(scene: &crate::scene::Scene, nc: usize, min_contact: usize) -> Result<Option<String>, Error> {
    use crate::scene::{FormulationChoice, FoundationModel, LcpChoice};
    let winkler = scene.foundation.model == FoundationModel::Winkler;
    let formulation_ok = matches!(scene.solver.formulation, FormulationChoice::Auto | FormulationChoice::F2);
    match scene.solver.lcp {
        LcpChoice::ActiveSet if !winkler => Err(Error::Unsupported(format!(
            "solver.lcp = \"active-set\" needs foundation.model = \"winkler\" (a sparse T); this \
             scene has foundation.model = \"{}\": use lcp = \"auto\", \"lemke\" or \"bpp\"",
            scene.foundation.model
        ))),
        LcpChoice::ActiveSet if !formulation_ok => Err(Error::Unsupported(format!(
            "solver.lcp = \"active-set\" solves formulation 2's LCP on the sparse system; \
             solver.formulation = {} asks for another: use formulation = \"auto\" or 2",
            scene.solver.formulation
        ))),
        LcpChoice::ActiveSet => Ok(Some(
            "lcp active-set requested: formulation 2's LCP solved on the sparse system by block principal \
             pivoting (one sparse LDLᵀ factorization, bordered by the nodes that change side)"
                .into(),
        )),
        LcpChoice::Auto
            if winkler && scene.solver.formulation == FormulationChoice::Auto && nc > min_contact =>
        {
            let why = if min_contact < AUTO_MIN_CONTACT_NODES {
                format!("auto, a --target-error level ({nc} contact nodes on a Winkler foundation)")
            } else {
                format!("auto: {nc} contact nodes on a Winkler foundation (more than {min_contact})")
            };
            Ok(Some(format!(
                "{why}: formulation 2's LCP solved on the sparse system by the active-set solver (no dense \
                 n_c × n_c matrix; one sparse LDLᵀ factorization, bordered by the nodes that change side)"
            )))
        }
        _ => Ok(None),
    }
}
