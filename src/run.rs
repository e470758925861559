//! One analysis end to end: scene → model → assembly → bilateral solve → (formulation → LCP →
//! certificate) → post-processing → [`RunResult`].
//!
//! The engine simulates only what the scene calls for: no foundation matrices without a
//! foundation, no LCP when the contact is bilateral or when the bilateral solution is already in
//! compression everywhere (then it *is* the tensionless solution: $\mathbf r \ge 0$,
//! $\mathbf g = 0$ satisfy eq. 24 exactly), and the smallest symmetric part of the plate. Where
//! the sparse active-set solver is chosen and the same scene on a coarser mesh lifts off, the
//! fine bilateral solve is skipped as well: the active set starts from the coarse contact set
//! ([`coarse`], grid sequencing); the matrix-free half-space path starts its outer loop from
//! the coarse contact set and pressures the same way.

pub mod coarse;
pub mod plausibility;
mod report;

pub use report::{report, report_with};

use crate::assembly::System;
use crate::formulation::condensed::Linear;
use crate::formulation::{self, matrix_free, Fields, Formulation, Outcome};
use crate::lcp::{Settings, SolverKind};
use crate::model::Model;
use crate::report::{CertificateOut, RunResult, Seconds};
use crate::scene::{FormulationChoice, FoundationModel, LcpChoice, Scene};
use crate::sparse::{dot, norm_inf};
use crate::Error;
use std::time::Instant;

pub use crate::certificate::{CERT_BALANCE, CERT_COMPLEMENTARITY, CERT_EQUILIBRIUM, CERT_SIGN};

/// Everything a run computed, before reporting.
pub struct Analysis {
    /// the model (mesh, DOFs, symmetry)
    pub model: Model,
    /// the assembled system (K, R, A, T)
    pub system: System,
    /// the fields (recomputed on the contact set by one sparse solve)
    pub fields: Fields,
    /// the formulation used (None: no LCP)
    pub formulation: Option<Formulation>,
    /// why this formulation (or why no LCP)
    pub reason: String,
    /// the formulation's outcome (the LCP and its solution), when an LCP was solved
    pub outcome: Option<Outcome>,
    /// the engine's certificate, absolute (user units)
    pub certificate: CertificateOut,
    /// the engine's certificate, relative to the problem's scales
    pub relative: CertificateOut,
    /// upward force carried by the supports, full plate
    pub support_reaction: f64,
    /// the global balance of force and moments
    pub balance: crate::report::BalanceOut,
    /// how many of the model's rigid modes the final contact set restrains (None: no rigid
    /// modes, or no LCP): fewer than the modes means the displacement is not unique
    pub rigid_rank: Option<usize>,
    /// time per stage
    pub seconds: Seconds,
    /// the sparse active-set solver's record, when it ran (its answer, or the hand-over)
    pub active_set: Option<formulation::active_set::Info>,
    /// the memory estimate the run was admitted with, and the dense LCP that answered
    /// ([`crate::resources`])
    pub estimate: crate::resources::Estimate,
    /// what the matrix-free half-space solver did, when it solved the scene
    pub matrix_free: Option<matrix_free::Info>,
}

/// LCP solver settings of a scene.
pub fn lcp_settings(scene: &Scene) -> Settings {
    Settings {
        solver: match scene.solver.lcp {
            // (active-set: the reference path after a hand-over chooses its solver as auto does)
            LcpChoice::Auto | LcpChoice::ActiveSet => SolverKind::Auto,
            LcpChoice::Lemke => SolverKind::Lemke,
            LcpChoice::Bpp => SolverKind::Bpp,
        },
        ..Settings::default()
    }
}

/// Options of a run that are not part of the scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// memory budget in bytes ([`crate::resources::default_budget`])
    pub memory_budget: u64,
    /// start the active-set solver from the contact set of a coarser mesh ([`coarse`]) when
    /// there is one (default); `false`: always from the bilateral solution
    pub coarse_start: bool,
    /// sample every node of a Mindlin Q8 mesh into [`RunResult::node_grid`] (default; only the
    /// VTK file reads it, so the command line turns it off without `--out`)
    pub node_grid: bool,
    /// no progress line on stderr (the coarse levels of [`coarse`] run quiet)
    pub quiet: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            memory_budget: crate::resources::default_budget(),
            coarse_start: true,
            node_grid: true,
            quiet: false,
        }
    }
}

/// Which path solves a half-space scene (docs/method/half-space.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HalfSpacePath {
    /// the matrix-free path above [`MATRIX_FREE_MIN_CONTACT`] contact nodes (formulation and
    /// LCP solver on auto, or formulation 2), the dense condensed path otherwise
    #[default]
    Auto,
    /// dense T, condensed onto the contact nodes ([`formulation::condensed`])
    Dense,
    /// T by FFT convolution, pressures by active set + projected CG ([`matrix_free`])
    MatrixFree,
}

/// `auto` solves a half-space matrix-free above this many contact nodes: the dense path holds
/// several n_c² matrices (8 n_c² bytes each: 200 MB at 5000) and its dense factorizations and
/// LCP grow like n_c³, and the matrix-free path was already the faster one at 1024 contact
/// nodes in the same-run benchmark (0.66×; 0.27× at 4096: benches/README-half-space.md).
pub const MATRIX_FREE_MIN_CONTACT: usize = 1000;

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
    // an explicit request is refused by `analyse_on`)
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

/// Run the analysis of a scene (validated first) with default options.
pub fn analyse(scene: &Scene) -> Result<Analysis, Error> {
    analyse_with(scene, &Options::default())
}

/// Run the analysis of a scene (validated first).
pub fn analyse_with(scene: &Scene, options: &Options) -> Result<Analysis, Error> {
    analyse_on(scene, options, HalfSpacePath::Auto)
}

/// Run the analysis of a scene (validated first), a half-space by the given path.
pub fn analyse_on(scene: &Scene, options: &Options, path: HalfSpacePath) -> Result<Analysis, Error> {
    scene.validate()?;
    if scene.has_cases() {
        return Err(Error::Unsupported(
            "a scene with [[case]]s is solved per combination (crate::combinations::run_all)".into(),
        ));
    }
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
    let t0 = Instant::now();
    let mut seconds = Seconds::default();
    let tensionless = scene.is_unilateral();
    // before the model is built: a lower bound from the scene's sizes alone
    let (dofs, nc) = crate::resources::scene_counts(scene);
    // (a scene the matrix-free path will solve holds no n_c² matrix)
    let pre_dense_t = matrix_free_reason(scene, nc as usize, path).is_none();
    let pre = crate::resources::estimate_scene(scene, pre_dense_t);
    let (cx, cy) = crate::model::Layout::count_cells(scene);
    crate::resources::check(
        &format!(
            "a {cx} × {cy} mesh (assembling and factorizing at least {dofs} DOFs and {nc} contact nodes)"
        ),
        pre.assembly + pre.factorization,
        options.memory_budget,
    )?;
    let model = Model::new(scene);
    let free_why = matrix_free_reason(scene, model.contact_nodes.len(), path);
    // the sparse active-set solver (Winkler springs, many contact nodes; refused here, before any
    // solve, when the scene asks for it and cannot use it)
    let sparse = if tensionless {
        formulation::active_set::choose(scene, crate::assembly::contact_unknowns(&model, scene))?
    } else {
        None
    };
    // grid sequencing ([`coarse`]): the same scene on a coarser mesh predicts the first contact
    // set of the sparse paths
    let coarse_wanted = tensionless && options.coarse_start && (free_why.is_some() || sparse.is_some());
    // sparse factorizations alive at once: the active set from a prediction holds one (bordered);
    // a start from the bilateral factorization keeps it beside the next ([`resources::estimate_run`])
    let dense_t = scene.foundation.model == FoundationModel::HalfSpace && free_why.is_none();
    let predicted = sparse.is_some() && coarse_wanted && coarse::coarse_mesh(scene, &model).is_some();
    let factors = if tensionless && !predicted { 2 } else { 1 };
    let est = if free_why.is_some() {
        crate::resources::estimate_matrix_free_model(&model)
    } else {
        crate::resources::estimate_run(&model, dense_t, factors)
    };
    crate::resources::check(
        &format!(
            "assembling and factorizing {} DOFs and {} contact nodes",
            model.n_free,
            model.contact_nodes.len()
        ),
        est.assembly + est.factorization,
        options.memory_budget,
    )?;
    let progress = if options.quiet {
        crate::progress::Progress::quiet()
    } else {
        crate::progress::Progress::for_prediction(crate::resources::predicted_seconds(
            &est,
            factors,
            tensionless,
        ))
    };
    // the coarse levels need only the fine model, so they run on a second thread while the fine
    // system is assembled
    progress.stage(&format!("assembling {} DOFs, {} contact nodes", model.n_free, model.contact_nodes.len()));
    let (system, coarse, t_assembled) = std::thread::scope(|threads| {
        let coarse = coarse_wanted.then(|| threads.spawn(|| coarse::solve(scene, options, &model)));
        let system = System::assemble_with(&model, scene, free_why.is_some());
        let t_assembled = Instant::now();
        if coarse.is_some() {
            progress.stage("predicting the contact set on a coarser mesh");
        }
        let coarse = coarse.and_then(|h| h.join().ok().flatten());
        (system, coarse, t_assembled)
    });
    // the coarse levels' time beyond the assembly (so that the stages add up to the total)
    seconds.warm_start = t_assembled.elapsed().as_secs_f64();
    let prediction = coarse.map(|c| c.predict(&system, &model));
    if tensionless && !model.rigid_modes.is_empty() {
        refuse_if_unsolvable(&model, &system)?;
    }
    seconds.assemble = (t_assembled - t0).as_secs_f64();
    if let (Some(why), Some(op)) = (&free_why, system.T_op.as_deref()) {
        // the first set and pressures from a coarser mesh (grid sequencing, [`coarse`]); from
        // every node when there is no prediction or the solve from it failed
        let pred = prediction;
        progress.stage("matrix-free half-space: active set with projected conjugate gradients");
        let settings = matrix_free::Settings::default();
        let mut start_note = String::new();
        let (fields, info) = match &pred {
            Some(p) => {
                let start = matrix_free::Start { set: &p.set, r: &p.pressures, levels: &p.levels };
                match matrix_free::solve(&model, &system, op, tensionless, Some(start), &settings) {
                    Ok((fields, info)) => {
                        start_note = format!(
                            "; first set ({} of {} nodes) and pressures predicted on coarser meshes ({})",
                            p.set.iter().filter(|&&c| c).count(),
                            p.set.len(),
                            formulation::active_set::Level::describe(&p.levels)
                        );
                        (fields, info)
                    }
                    Err(e) => {
                        start_note = format!(
                            "; from the coarse prediction ({}) it failed ({}), so it started again from every node",
                            formulation::active_set::Level::describe(&p.levels),
                            short(&e)
                        );
                        matrix_free::solve(&model, &system, op, tensionless, None, &settings)?
                    }
                }
            }
            None => matrix_free::solve(&model, &system, op, tensionless, None, &settings)?,
        };
        let reason = format!(
            "{why}: formulation 2 on the pressures (P = A K⁺ Aᵀ + T, K factorized once, T applied by FFT \
             convolution, no n_c² array), primal–dual active set with projected conjugate gradients: {} \
             active set(s), {} CG iterations, {} of {} nodes in contact{start_note}",
            info.outer,
            info.inner,
            info.contact,
            model.contact_nodes.len()
        );
        seconds.lcp = info.setup_seconds + info.solve_seconds;
        let tc = Instant::now();
        let c = crate::certificate::certify(&model, &system, &fields, tensionless)?;
        seconds.certificate = tc.elapsed().as_secs_f64();
        seconds.total = t0.elapsed().as_secs_f64();
        return Ok(Analysis {
            model,
            system,
            fields,
            formulation: tensionless.then_some(Formulation::F2),
            reason,
            outcome: None,
            certificate: c.absolute,
            relative: c.relative,
            support_reaction: c.support_reaction,
            balance: c.balance,
            rigid_rank: None,
            seconds,
            active_set: None,
            estimate: est,
            matrix_free: Some(info),
        });
    }
    let mut rigid_rank = None;
    let mut active_set = None;
    // first from the contact set of a coarser mesh (grid sequencing, [`coarse`]): no bilateral
    // factorization at all; the bilateral start below when there is no prediction or it failed
    let mut warm_failed: Option<String> = None;
    let mut warm = None;
    if let Some(why) = &sparse {
        if let Some(pred) = prediction {
            let start = formulation::active_set::Start::Set(pred.set, pred.levels);
            let (out, log) = try_active_set(&model, &system, start, &mut seconds, &progress)?;
            match out {
                Some((fields, rank, c)) => warm = Some((fields, rank, c, format!("{why}; first contact set: {}", log.start))),
                None => {
                    warm_failed = Some(format!(
                        "from {} the active-set solver ended {} ({}), so it started again from the bilateral solution",
                        log.start,
                        log.status.as_str(),
                        log.diagnosis
                    ))
                }
            }
            active_set = Some(log);
        }
    }
    // (the LCP paths certify their answer to accept it; that certificate is the result's)
    let (fields, formulation, reason, outcome, accepted) = if let Some((fields, rank, c, why)) = warm {
        rigid_rank = (!model.rigid_modes.is_empty()).then_some(rank);
        (fields, Some(Formulation::F2), why, None, Some(c))
    } else {
        if tensionless && factors == 1 {
            // admitted for one factorization (the predicted start): the bilateral start keeps its
            // factorization beside the active set's
            let two = crate::resources::estimate_run(&model, dense_t, 2);
            crate::resources::check(
                &format!(
                    "the bilateral start (the coarse prediction gave none or failed): two factorizations \
                     of {} DOFs and {} contact nodes",
                    model.n_free,
                    model.contact_nodes.len()
                ),
                two.assembly + two.factorization,
                options.memory_budget,
            )?;
        }
        let tf = Instant::now();
        progress.stage("factorizing the bilateral system");
        // a dense T (half-space) is never put inside a sparse factorization: condense onto it
        let dense_t = scene.foundation.model == FoundationModel::HalfSpace;
        let (bil, factor) = Linear::bilateral(&model, &system, dense_t)?;
        seconds.factorize = tf.elapsed().as_secs_f64();
        let r_scale = norm_inf(&bil.r);
        if !tensionless {
            let why = if scene.foundation.model == FoundationModel::None && !scene.piles.is_empty() {
                "piles that pull as they push, no soil: one linear solve"
            } else if scene.foundation.model == FoundationModel::None {
                "no foundation: one linear solve"
            } else {
                "bilateral contact: one linear solve"
            };
            (bil, None, why.to_string(), None, None)
        } else if bil.r.iter().all(|&r| r >= -formulation::polish::SIGN_REL * r_scale) {
            let fields = Fields { r: bil.r.iter().map(|&r| r.max(0.0)).collect(), ..bil };
            let why = "the bilateral solution is in compression everywhere, so it is the tensionless solution: LCP skipped";
            (fields, None, why.to_string(), None, None)
        } else {
            // (the active-set solver is for Winkler foundations, whose factor is always the split one)
            let attempt = match (&sparse, &factor) {
                (Some(why), Linear::Split(split)) => {
                    let start = formulation::active_set::Start::Bilateral(split, &bil);
                    let (out, log) = try_active_set(&model, &system, start, &mut seconds, &progress)?;
                    active_set = Some(log);
                    out.map(|(fields, rank, c)| (fields, rank, c, why.clone()))
                }
                _ => None,
            };
            match attempt {
                Some((fields, rank, c, why)) => {
                    rigid_rank = (!model.rigid_modes.is_empty()).then_some(rank);
                    (fields, Some(Formulation::F2), why, None, Some(c))
                }
                None => {
                    let (first, why) = Formulation::choose(
                        scene.solver.formulation,
                        &model,
                        matches!(factor, Linear::Condensed(_)),
                    );
                    progress.stage(&format!("{first}: building and solving the LCP"));
                    let solved = solve_with_fallback(
                        scene,
                        options,
                        &model,
                        &system,
                        &bil,
                        &factor,
                        first,
                        &est,
                        &mut seconds,
                    )?;
                    rigid_rank = solved.rigid_rank;
                    let mut reason =
                        if solved.log.is_empty() { why } else { format!("{why}; {}", solved.log) };
                    if let Some(log) = &active_set {
                        reason = format!(
                            "the active-set solver ended {} ({}): handed over to the reference path; {reason}",
                            log.status.as_str(),
                            log.diagnosis
                        );
                    }
                    (
                        solved.fields,
                        Some(solved.formulation),
                        reason,
                        Some(solved.outcome),
                        Some(solved.certificate),
                    )
                }
            }
        }
    };
    // a start from a coarse prediction that failed says so before whatever answered instead
    let reason = match warm_failed {
        Some(note) => format!("{note}; {reason}"),
        None => reason,
    };
    let c = match accepted {
        Some(c) => c,
        None => {
            let tc = Instant::now();
            progress.stage("certifying");
            let c = crate::certificate::certify(&model, &system, &fields, tensionless)?;
            seconds.certificate += tc.elapsed().as_secs_f64();
            c
        }
    };
    seconds.total = t0.elapsed().as_secs_f64();
    // the dense LCP that answered, in the estimate reported (the budget was checked for it
    // before it was built: `solve_with_fallback`)
    let mut est = est;
    if let (Some(f), Some(o)) = (formulation, &outcome) {
        let nc = system.weights.len();
        let (order, extra) = (f.order(&model, nc), f.build_workspace(&model, nc));
        est.lcp = match o.solution.as_ref().map(|s| s.solver) {
            Some(SolverKind::Lemke) => crate::resources::lemke_bytes(order, extra),
            _ => crate::resources::lcp_bytes(order, extra),
        };
    }
    Ok(Analysis {
        model,
        system,
        fields,
        formulation,
        reason,
        outcome,
        certificate: c.absolute,
        relative: c.relative,
        support_reaction: c.support_reaction,
        balance: c.balance,
        rigid_rank,
        seconds,
        active_set,
        estimate: est,
        matrix_free: None,
    })
}

/// Run the active-set solver ([`formulation::active_set`]) and certify its answer; `None` (with
/// the solver's record saying why) when it did not reach a certified solution, for the hand-over
/// to the reference path.
#[allow(clippy::type_complexity)]
fn try_active_set(
    model: &Model,
    system: &System,
    start: formulation::active_set::Start,
    seconds: &mut Seconds,
    progress: &crate::progress::Progress,
) -> Result<(Option<(Fields, usize, crate::certificate::Certified)>, formulation::active_set::Info), Error> {
    let settings = formulation::active_set::Settings::default();
    let (out, mut info) = formulation::active_set::solve(model, system, start, &settings, progress)?;
    seconds.lcp += info.factor_seconds + info.solve_seconds;
    let out = match out {
        Some(found) if info.status == formulation::active_set::Status::Solved => found,
        _ => return Ok((None, info)),
    };
    let tc = Instant::now();
    let certified = crate::certificate::certify(model, system, &out.0, true);
    seconds.certificate += tc.elapsed().as_secs_f64();
    match certified {
        Ok(c) => Ok((Some((out.0, out.1, c)), info)),
        Err(e) => {
            info.status = formulation::active_set::Status::NumericalError;
            info.diagnosis = format!("{}; its point was refused: {}", info.diagnosis, short(&e));
            Ok((None, info))
        }
    }
}

/// Refuse, before any solve, a tensionless scene that has no solution: net uplift or no net
/// force, or a load resultant that no compressive pressure of the mesh can balance
/// ([`formulation::existence`]).
fn refuse_if_unsolvable(model: &Model, system: &System) -> Result<(), Error> {
    let ex = formulation::existence::check(model, system);
    if ex.solvable() {
        return Ok(());
    }
    if system.total_load <= 0.0 && translation_is_free(model) {
        // (a zero resultant — couples only, or loads that cancel — is named as such: "net uplift"
        // would be a misleading explanation of it)
        let what = if system.total_load == 0.0 {
            "no net vertical force: the loads' vertical resultant is 0 (couples only, or loads that \
             cancel)"
                .to_string()
        } else {
            format!("net uplift: the loads' vertical resultant is {:.6e}", system.total_load)
        };
        if system.n_soil == 0 {
            return Err(Error::IllPosed(format!(
                "{what}, but it must push the cap onto its piles: compression-only piles cannot pull \
                 a plate that has no supports (let piles pull: tension = true)"
            )));
        }
        return Err(Error::IllPosed(format!(
            "{what}, but it must push the plate onto the foundation: a tensionless foundation \
             cannot pull a plate that has no supports"
        )));
    }
    let at = ex.centre.map_or(String::new(), |c| {
        format!(" (the loads' centre of pressure is at x = {:.6e}, y = {:.6e})", c[0], c[1])
    });
    if system.n_soil == 0 {
        return Err(Error::IllPosed(format!(
            "no compressive forces of the piles can balance the loads{at}: their resultant lies outside \
             the cone of the piles' resultants (relative distance {:.2e}). A cap on compression-only \
             piles needs the loads' centre of pressure inside the polygon of the piles that push: move \
             the load, add piles, or let piles pull (tension = true)",
            ex.distance
        )));
    }
    Err(Error::IllPosed(format!(
        "no compressive contact pressure of this mesh can balance the loads{at}: their resultant lies \
             outside the cone of the nodal pressure resultants (relative distance {:.2e}). For a free \
             plate the centre of pressure must lie inside the polygon of the nodal pressure centroids, \
             h/3 inside every free edge (h the element size): a point load that close to a free edge or \
             corner has no solution on this mesh. Move the load inward, refine the mesh, or add a support",
        ex.distance
    )))
}

/// Whether the vertical translation of the plate is among its rigid modes (no support holds it).
fn translation_is_free(model: &Model) -> bool {
    let t = model.rigid_motion_split([1.0, 0.0, 0.0]).0;
    let n2 = dot(&t, &t);
    let proj: f64 = model.rigid_modes.iter().map(|phi| dot(phi, &t).powi(2)).sum();
    // (a ratio of two squared norms of the same vector: unit-free and independent of n; the
    // translation is either in the span of the rigid modes, ratio 1 to round-off, or far from it)
    n2 > 0.0 && proj >= (1.0 - 1e-9) * n2
}

/// What the fallback chain produced.
struct LcpSolved {
    fields: Fields,
    formulation: Formulation,
    outcome: Outcome,
    rigid_rank: Option<usize>,
    /// the certificate that accepted `fields`
    certificate: crate::certificate::Certified,
    /// the attempts, in order ("formulation 2 + lemke: numerical_breakdown → formulation 3 + lemke: solved")
    log: String,
}

/// Solve the LCP with the chosen formulation and the scene's LCP solver; when that fails — a
/// solver status other than solved, a Lemke ray (not a proof here: the existence test passed),
/// or a refused certificate — hand over to the other pivoting solver, then to the other
/// formulations, and say so. Returns the first certified answer, or an error that lists every
/// attempt.
#[allow(clippy::too_many_arguments)]
fn solve_with_fallback(
    scene: &Scene,
    options: &Options,
    model: &Model,
    system: &System,
    bil: &Fields,
    factor: &Linear,
    first: Formulation,
    est: &crate::resources::Estimate,
    seconds: &mut Seconds,
) -> Result<LcpSolved, Error> {
    let nc = system.weights.len();
    let base = lcp_settings(scene);
    let mut formulations = vec![first];
    formulations
        .extend([Formulation::F3, Formulation::F2, Formulation::F1].into_iter().filter(|&f| f != first));
    let mut log: Vec<String> = Vec::new();
    let mut certificate_failed = false;
    for (k, &f) in formulations.iter().enumerate() {
        let order = f.order(model, nc);
        // Lemke's holding: every solver chain below can end in Lemke
        let need = est.factorization + crate::resources::lemke_bytes(order, f.build_workspace(model, nc));
        if k == 0 {
            crate::resources::check(
                &format!("the dense LCP of {f} (order {order})"),
                need,
                options.memory_budget,
            )?;
        } else if crate::resources::check("", need, options.memory_budget).is_err()
            || (f == Formulation::F1 && order > F1_FALLBACK_MAX_ORDER)
        {
            log.push(format!("{f} skipped (order {order})"));
            continue;
        }
        // `auto` tries BPP on large LCPs; BPP is guaranteed only for P-matrices, and the LCPs of
        // formulation 1 (the split u⁺, u⁻ with zero blocks) and of formulation 2 on a free plate
        // (bordered by the rigid modes) are not: there use Lemke directly.
        let not_p = !f.matrix_class(model).block_pivoting_applies();
        let mut solvers = vec![base.solver];
        let mut note = "";
        match base.solver {
            SolverKind::Auto if not_p && order > base.auto_lemke_max_n => {
                solvers = vec![SolverKind::Lemke];
                note = "LCP solver auto: Lemke (this M is not a P-matrix, which block principal pivoting needs); ";
            }
            SolverKind::Auto => {}
            SolverKind::Lemke if !not_p => solvers.push(SolverKind::Bpp),
            SolverKind::Lemke => {}
            _ => solvers.push(SolverKind::Lemke),
        }
        for solver in solvers {
            let settings = Settings { solver, ..base.clone() };
            let tag = format!("{f} + {solver}");
            let ts = Instant::now();
            let out = f.solve(model, system, factor, bil, &settings);
            // a formulation that failed inside its build or solve: its whole time is attributed
            // to the build (the LCP time is known only for a returned outcome)
            match &out {
                Ok(o) => {
                    seconds.condense += (ts.elapsed().as_secs_f64() - o.lcp_seconds).max(0.0);
                    seconds.lcp += o.lcp_seconds;
                }
                Err(_) => seconds.condense += ts.elapsed().as_secs_f64(),
            }
            let out = match out {
                Ok(o) => o,
                // a formulation refused before any work (size limit, unsupported case): that is
                // the answer to an explicit request; a fallback just skips it
                Err(e @ (Error::Resource(_) | Error::Unsupported(_) | Error::Scene(_))) if k == 0 => {
                    return Err(e)
                }
                Err(e) => {
                    log.push(format!("{tag}: {}", short(&e)));
                    continue;
                }
            };
            let tp = Instant::now();
            let (fields, rank) = formulation::polish(model, system, factor, &out.fields);
            let tc = Instant::now();
            seconds.polish += (tc - tp).as_secs_f64();
            let certified = crate::certificate::certify(model, system, &fields, true);
            seconds.certificate += tc.elapsed().as_secs_f64();
            match certified {
                Ok(certificate) => {
                    let used = out.solution.as_ref().map_or(solver.as_str(), |s| s.solver.as_str());
                    log.push(format!("{tag}: solved by {used}"));
                    let log = if log.len() == 1 {
                        note.trim_end_matches("; ").to_string()
                    } else {
                        format!("fallback: {}", log.join(" → "))
                    };
                    return Ok(LcpSolved {
                        fields,
                        formulation: f,
                        outcome: out,
                        rigid_rank: rank,
                        certificate,
                        log,
                    });
                }
                Err(e) => {
                    certificate_failed = true;
                    log.push(format!("{tag}: {}", short(&e)));
                }
            }
        }
    }
    let msg = format!("no formulation and LCP solver gave a certified answer: {}", log.join(" → "));
    Err(if certificate_failed { Error::Certificate(msg) } else { Error::Unsolved(msg) })
}

/// Formulation 1 is a fallback only up to this LCP order (its dense Lemke costs ≈ 1e-9 n³ s).
const F1_FALLBACK_MAX_ORDER: usize = 2000;

/// A one-line form of an error for the fallback log.
fn short(e: &Error) -> String {
    crate::truncate::truncate(&e.to_string(), 320)
}

/// Whether the nodes in contact (r > [`CERT_SIGN`] · max r) restrain the plate's rigid-body
/// modes Φ: the rows of A Φ at those nodes have full column rank. When they do not (a very flexible free plate
/// carried by one node, say), the reactions are unique but the plate may rotate about the
/// carrying nodes as long as the others stay lifted: the displacements are one of many
/// solutions, all certified.
///
/// A symmetric model of a plate whose vertical translation is free is asked the same question
/// for the *full* plate: its contact set mirrored into every copy must restrain the full plate's
/// translation and both rotations (the symmetric part alone can hide a tilt of the whole plate
/// that breaks the symmetry).
pub fn contact_restrains_rigid_modes(model: &Model, sys: &System, r: &[f64]) -> bool {
    let m = model.rigid_modes.len();
    if m == 0 {
        return true;
    }
    // a pressure below the certificate's sign tolerance (relative to the largest) is zero
    let r_max = norm_inf(r);
    let active: Vec<usize> = (0..r.len()).filter(|&i| r[i] > CERT_SIGN * r_max).collect();
    let rows: Vec<Vec<f64>> = if model.mirror.copies() > 1.0 && translation_is_free(model) {
        // the full plate's motions (1, x, y) at the mirrored images of the active nodes
        let mut rows = Vec::new();
        for &i in &active {
            let p = sys.points[i];
            let a = sys.weights[i];
            for sx in if model.mirror.x { [1.0, -1.0].as_slice() } else { [1.0].as_slice() } {
                for sy in if model.mirror.y { [1.0, -1.0].as_slice() } else { [1.0].as_slice() } {
                    rows.push(vec![a, a * sx * p[0], a * sy * p[1]]);
                }
            }
        }
        rows
    } else {
        let g: Vec<Vec<f64>> = model.rigid_modes.iter().map(|phi| sys.A.mul_vec(phi)).collect();
        active.iter().map(|&i| (0..m).map(|k| g[k][i]).collect()).collect()
    };
    full_column_rank(&rows)
}

/// Rank test of the rows' Gram matrix, Jacobi-scaled, by its smallest eigenvalue.
fn full_column_rank(rows: &[Vec<f64>]) -> bool {
    let m = rows.first().map_or(0, |r| r.len());
    if m == 0 {
        return false;
    }
    let gram = nalgebra::DMatrix::<f64>::from_fn(m, m, |a, b| rows.iter().map(|r| r[a] * r[b]).sum());
    let d: Vec<f64> = (0..m).map(|a| gram[(a, a)].sqrt()).collect();
    if d.contains(&0.0) {
        return false;
    }
    let scaled = nalgebra::DMatrix::<f64>::from_fn(m, m, |a, b| gram[(a, b)] / (d[a] * d[b]));
    let ev = scaled.symmetric_eigenvalues();
    // the Jacobi-scaled Gram matrix has unit diagonal, so ‖·‖ ≤ m: the threshold scales with the
    // order m (rows of dependent columns give λ_min at round-off, ≈ m ε; independent ones give
    // O(1) here) and leaves a margin of 1e-10 / ε ≈ 5e5 above round-off
    ev.iter().copied().fold(f64::INFINITY, f64::min) > 1e-10 * m as f64
}

/// Analyse and report, with default options.
pub fn run(scene: &Scene) -> Result<RunResult, Error> {
    run_with(scene, &Options::default())
}

/// Analyse and report.
pub fn run_with(scene: &Scene, options: &Options) -> Result<RunResult, Error> {
    let t0 = Instant::now();
    let a = analyse_with(scene, options)?;
    let tp = Instant::now();
    let mut r = report_with(scene, &a, options.node_grid);
    r.solve.seconds.post = tp.elapsed().as_secs_f64();
    r.solve.seconds.total = t0.elapsed().as_secs_f64();
    let mib = |b: u64| b as f64 / (1u64 << 20) as f64;
    r.solve.peak_memory_mb = crate::resources::peak_resident_bytes().map(mib);
    r.solve.memory_estimate_mb = Some(mib(a.estimate.total()));
    Ok(r)
}
