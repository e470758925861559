//! Decide once, then run: the path a scene takes through the engine is one value, [`Plan`],
//! built from the scene and its model before anything is assembled, and then executed top to
//! bottom ([`super::analyse_on`]).
//!
//! The choice, in order (the first that applies):
//!
//! | route | when | T | LCP |
//! |---|---|---|---|
//! | [`Route::MatrixFree`] | a half-space on equally spaced grid lines with the vertex-bilinear pressure, no piles, more than [`MATRIX_FREE_MIN_CONTACT`] contact nodes with formulation and solver on auto (or the path requested) | by FFT convolution, never stored | formulation 2 on the pressures: primal–dual active set with projected CG |
//! | [`Route::Linear`] | bilateral contact, no foundation, or piles that pull as they push | any | none: one linear solve |
//! | [`Route::ActiveSet`] | Winkler, formulation 2, more than `active_set::AUTO_MIN_CONTACT_NODES` contact nodes on auto (or `lcp = "active-set"`) | sparse, inside K | formulation 2 on the sparse system by block principal pivoting; hand-over to the reference route when it fails |
//! | [`Route::Reference`] | everything else | sparse (Winkler) or dense n_c² (half-space, condensed) | the paper's: the bilateral solve, then — if it lifts off — the dense LCP of the chosen formulation by the chosen solver, with the fallback chain |
//!
//! The plan also fixes what the memory guard admits: the sparse factorizations alive at once
//! (one when the active set starts from a coarse mesh's contact set, two when a tensionless run
//! starts from the bilateral factorization), the estimate ([`crate::resources`]) and the
//! predicted time. What only the solve can tell — whether the bilateral solution lifts off,
//! whether the coarse prediction or the active set succeeds — is run-time, and the execution
//! reports it after the plan's reason in `solve.reason`.
//!
//! New paths (geometry-specific solvers, piles, a target error) plug in here: a new [`Route`],
//! its rule in [`Plan::new`], its execution in [`super::analyse_on`].

use super::{HalfSpacePath, Options};
use crate::formulation::{self, Formulation};
use crate::lcp::SolverKind;
use crate::model::Model;
use crate::resources::Estimate;
use crate::scene::{FormulationChoice, FoundationModel, LcpChoice, Scene};
use crate::Error;

/// `auto` solves a half-space matrix-free above this many contact nodes: the dense path holds
/// several n_c² matrices (8 n_c² bytes each: 200 MB at 5000) and its dense factorizations and
/// LCP grow like n_c³, and the matrix-free path was already the faster one at 1024 contact
/// nodes in the same-run benchmark (0.66×; 0.27× at 4096: benches/README-half-space.md).
pub const MATRIX_FREE_MIN_CONTACT: usize = 1000;

/// The solver route of a scene.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Route {
    /// no LCP: bilateral contact, no foundation, or piles that pull as they push
    Linear,
    /// the half-space with T by FFT: active set + projected CG on the pressures
    MatrixFree,
    /// Winkler: formulation 2's LCP on the sparse system (hand-over to [`Route::Reference`])
    ActiveSet,
    /// the paper's path: bilateral solve, then the dense LCP of a formulation when it lifts off
    Reference,
}

impl Route {
    /// "linear" | "matrix_free" | "active_set" | "reference" (the result's `solve.plan.route`)
    pub fn as_str(self) -> &'static str {
        match self {
            Route::Linear => "linear",
            Route::MatrixFree => "matrix_free",
            Route::ActiveSet => "active_set",
            Route::Reference => "reference",
        }
    }
}

/// How the foundation's flexibility T enters the system.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flexibility {
    /// no soil (supports or piles only)
    None,
    /// Winkler springs: sparse, assembled into the plate's matrix
    Sparse,
    /// an elastic half-space, dense n_c × n_c, condensed onto the contact nodes
    Dense,
    /// an elastic half-space applied by FFT convolution on the grid, never stored
    Fft,
}

impl Flexibility {
    /// "none" | "sparse" | "dense" | "fft" (the result's `solve.plan.flexibility`)
    pub fn as_str(self) -> &'static str {
        match self {
            Flexibility::None => "none",
            Flexibility::Sparse => "sparse",
            Flexibility::Dense => "dense",
            Flexibility::Fft => "fft",
        }
    }
}

/// Where a tensionless solve starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// not tensionless: nothing to start
    None,
    /// from the bilateral solution (and its factorization)
    Bilateral,
    /// from the contact set (and pressures) of the same scene on coarser meshes
    /// ([`super::coarse`]); from the bilateral solution (active set) or every node (matrix-free)
    /// when there is none or it fails
    CoarseMesh,
}

impl Start {
    /// "none" | "bilateral" | "coarse_mesh" (the result's `solve.plan.start`)
    pub fn as_str(self) -> &'static str {
        match self {
            Start::None => "none",
            Start::Bilateral => "bilateral",
            Start::CoarseMesh => "coarse_mesh",
        }
    }
}

/// The path of one analysis, decided before anything is assembled.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// the solver route
    pub route: Route,
    /// compression-only contact (soil or piles)
    pub tensionless: bool,
    /// the LCP formulation the route solves first (`None`: no LCP); the reference route's
    /// fallbacks may end in another one, which `solve.formulation` reports
    pub formulation: Option<Formulation>,
    /// the LCP solver asked for ([`super::lcp_settings`])
    pub solver: SolverKind,
    /// how T is represented
    pub flexibility: Flexibility,
    /// the symmetry used: "none" | "x" | "y" | "xy" (the part of the plate modelled)
    pub symmetry: &'static str,
    /// where the tensionless solve starts
    pub start: Start,
    /// sparse factorizations alive at once ([`crate::resources::estimate_run`])
    pub factorizations: u64,
    /// the order of the first formulation's dense LCP, when the route may build one
    pub lcp_order: Option<usize>,
    /// the memory the run is admitted with (assembly and factorizations; the dense LCP is
    /// checked when it is built, by the reference route's fallback chain)
    pub estimate: Estimate,
    /// the rough prediction of the run's seconds ([`crate::resources::predicted_seconds`])
    pub predicted_seconds: f64,
    /// why this route — for the reference route, why its formulation (the head of
    /// `solve.reason`)
    pub reason: String,
    /// the reference route's first formulation and why (the reference route, and the active
    /// set's hand-over to it)
    pub reference: Option<(Formulation, String)>,
}

impl Plan {
    /// Refuse, from the scene alone and before the model is built, a request no route can serve
    /// and a scene far over the memory budget (a lower bound of the model's sizes).
    pub fn admit(scene: &Scene, options: &Options, path: HalfSpacePath) -> Result<(), Error> {
        if path == HalfSpacePath::MatrixFree && !scene.piles.is_empty() {
            return Err(Error::Unsupported(
                "the matrix-free half-space path applies the soil's flexibility by FFT and has no pile \
                 rows: a scene with [[pile]]s takes the dense half-space path (or Winkler soil)"
                    .into(),
            ));
        }
        if path == HalfSpacePath::MatrixFree && scene.foundation.model == FoundationModel::HalfSpace {
            let (ax, ay) = crate::model::Layout::axes(scene).map_err(|e| Error::Unsupported(e.message))?;
            if ax.uniform.is_none() || ay.uniform.is_none() {
                return Err(Error::Unsupported(
                    "the matrix-free half-space path convolves by FFT, which needs equally spaced grid lines; \
                     this mesh.size grid is graded (the dense half-space path takes it): give nx, ny, or a \
                     size that divides every distance between corners"
                        .into(),
                ));
            }
        }
        let (dofs, nc) = crate::resources::scene_counts(scene);
        // (a scene the matrix-free path will solve holds no n_c² matrix)
        let dense_t = matrix_free_reason(scene, nc as usize, path).is_none();
        let pre = crate::resources::estimate_scene(scene, dense_t);
        let (cx, cy) = crate::model::Layout::count_cells(scene);
        crate::resources::check(
            &format!(
                "a {cx} × {cy} mesh (assembling and factorizing at least {dofs} DOFs and {nc} contact nodes)"
            ),
            pre.assembly + pre.factorization,
            options.memory_budget,
        )
    }

    /// The plan of a scene on its model; refuses (before any solve) a route the scene asks for
    /// and cannot use, and a run over the memory budget.
    pub fn new(scene: &Scene, model: &Model, options: &Options, path: HalfSpacePath) -> Result<Plan, Error> {
        let tensionless = scene.is_unilateral();
        let half_space = scene.foundation.model == FoundationModel::HalfSpace;
        let free = matrix_free_reason(scene, model.contact_nodes.len(), path);
        let nc = crate::assembly::contact_unknowns(model, scene);
        // the sparse active-set solver (refused here when the scene asks for it and cannot use it)
        let sparse = if tensionless {
            formulation::active_set::choose(scene, nc, options.sparse_min_contact)?
        } else {
            None
        };
        let (route, reason) = match (free, sparse) {
            (Some(why), _) => (Route::MatrixFree, why),
            (None, _) if !tensionless => (Route::Linear, linear_reason(scene).into()),
            (None, Some(why)) => (Route::ActiveSet, why),
            (None, None) => (Route::Reference, String::new()),
        };
        let flexibility = match scene.foundation.model {
            FoundationModel::None => Flexibility::None,
            FoundationModel::Winkler => Flexibility::Sparse,
            FoundationModel::HalfSpace if route == Route::MatrixFree => Flexibility::Fft,
            FoundationModel::HalfSpace => Flexibility::Dense,
        };
        // grid sequencing ([`super::coarse`]): the same scene on a coarser mesh predicts the
        // first contact set of the sparse routes
        let coarse = tensionless
            && options.coarse_start
            && matches!(route, Route::MatrixFree | Route::ActiveSet)
            && super::coarse::coarse_mesh(scene, model).is_some();
        let start = match (tensionless, coarse) {
            (false, _) => Start::None,
            (true, true) => Start::CoarseMesh,
            (true, false) => Start::Bilateral,
        };
        // the active set from a prediction holds one (bordered) factorization; a start from the
        // bilateral factorization keeps it beside the next
        let factorizations = if tensionless && !(route == Route::ActiveSet && coarse) { 2 } else { 1 };
        let estimate = match route {
            // one plate factor, K, A, the FFT operator and the vectors (no n_c² array)
            Route::MatrixFree => crate::resources::estimate_matrix_free_model(model),
            _ => crate::resources::estimate_run(model, flexibility == Flexibility::Dense, factorizations),
        };
        crate::resources::check(
            &format!(
                "assembling and factorizing {} DOFs and {} contact nodes",
                model.n_free,
                model.contact_nodes.len()
            ),
            estimate.assembly + estimate.factorization,
            options.memory_budget,
        )?;
        // the reference route's first formulation (the active set hands over to it); a dense T
        // is condensed onto the contact nodes ([`crate::formulation::condensed::Linear`])
        let first = matches!(route, Route::Reference | Route::ActiveSet)
            .then(|| Formulation::choose(scene.solver.formulation, model, half_space));
        let lcp_order = first.as_ref().map(|(f, _)| f.order(model, nc));
        let (formulation, reason) = match (route, &first) {
            (Route::Reference, Some((f, why))) => (Some(*f), why.clone()),
            (Route::Linear, _) => (None, reason),
            _ => (tensionless.then_some(Formulation::F2), reason),
        };
        Ok(Plan {
            route,
            tensionless,
            formulation,
            solver: super::lcp_settings(scene).solver,
            flexibility,
            symmetry: model.mirror.name(),
            start,
            factorizations,
            lcp_order,
            predicted_seconds: crate::resources::predicted_seconds(&estimate, factorizations, tensionless),
            estimate,
            reason,
            reference: first,
        })
    }

    /// The result's `solve.plan`.
    pub fn out(&self) -> crate::report::PlanOut {
        crate::report::PlanOut {
            route: self.route.as_str().into(),
            formulation: self.formulation.map(Formulation::number),
            lcp: self.solver.as_str().into(),
            flexibility: self.flexibility.as_str().into(),
            symmetry: self.symmetry.into(),
            start: self.start.as_str().into(),
            factorizations: self.factorizations,
            lcp_order: self.lcp_order,
            memory_estimate_mb: self.estimate.total() as f64 / (1u64 << 20) as f64,
            predicted_seconds: self.predicted_seconds,
            reason: self.reason.clone(),
        }
    }

    /// One line for `tensionless check` and the report: the route and what it predicts.
    pub fn describe(&self) -> String {
        let mib = |b: u64| b as f64 / (1u64 << 20) as f64;
        let lcp = match (self.route, self.formulation, self.lcp_order) {
            (Route::Reference, Some(f), Some(n)) => {
                format!(", {f} (a dense LCP of order {n} if the bilateral solution lifts off)")
            }
            (Route::ActiveSet, Some(f), Some(n)) => {
                format!(", {f} on the sparse system (a dense LCP of order {n} only on a hand-over)")
            }
            (Route::MatrixFree, Some(f), _) => format!(", {f} on the pressures"),
            _ => String::new(),
        };
        format!(
            "route {}{lcp}, T {}, symmetry {}, start {}, {} factorization(s); predicted {:.2} MiB, ~{:.2} s",
            self.route.as_str(),
            self.flexibility.as_str(),
            self.symmetry,
            self.start.as_str(),
            self.factorizations,
            mib(self.estimate.total()),
            self.predicted_seconds
        )
    }
}

/// Why a run needs no LCP.
fn linear_reason(scene: &Scene) -> &'static str {
    if scene.foundation.model == FoundationModel::None && !scene.piles.is_empty() {
        "piles that pull as they push, no soil: one linear solve"
    } else if scene.foundation.model == FoundationModel::None {
        "no foundation: one linear solve"
    } else {
        "bilateral contact: one linear solve"
    }
}

/// Whether (and why) a scene is solved by the matrix-free half-space path.
/// `nc`: the model's contact nodes (or, before the model is built, the lower bound of
/// [`crate::resources::scene_counts`]: a scene over the threshold by it is over it by the model).
fn matrix_free_reason(scene: &Scene, nc: usize, path: HalfSpacePath) -> Option<String> {
    // the FFT kernels are those of the vertex-bilinear pressure
    if scene.foundation.model != FoundationModel::HalfSpace
        || nc == 0
        || scene.foundation.pressure != crate::scene::Pressure::Bilinear
        || !scene.piles.is_empty()
    {
        return None;
    }
    let auto_solver = matches!(scene.solver.formulation, FormulationChoice::Auto | FormulationChoice::F2)
        && scene.solver.lcp == LcpChoice::Auto;
    // the FFT convolution needs equally spaced grid lines (a graded grid takes the dense T;
    // an explicit request is refused by [`Plan::admit`])
    let (ax, ay) = match crate::model::Layout::axes(scene) {
        Ok(a) => a,
        Err(_) => return None,
    };
    if (ax.uniform.is_none() || ay.uniform.is_none()) && path != HalfSpacePath::MatrixFree {
        return None;
    }
    match path {
        HalfSpacePath::Dense => None,
        HalfSpacePath::MatrixFree => Some("matrix-free half-space path requested".into()),
        HalfSpacePath::Auto if auto_solver && nc > MATRIX_FREE_MIN_CONTACT => Some(format!(
            "auto: {nc} contact nodes > {MATRIX_FREE_MIN_CONTACT} on a half-space, so the matrix-free path \
             (the dense one holds n_c² matrices and grows like n_c³)"
        )),
        HalfSpacePath::Auto => None,
    }
}
