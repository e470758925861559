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
//!
//! The path is decided once, before anything is assembled: [`Plan`] ([`mod@plan`]) names the route
//! (matrix-free half-space, linear, sparse active set, or the paper's reference path), the
//! formulation and LCP solver, how T is represented, the symmetry, where the solve starts, and
//! what the memory guard admitted; [`analyse_on`] then executes it top to bottom, and only what
//! the solve itself decides (lift-off, a failed prediction, a hand-over) is added to its reason.

mod active_set;
pub mod coarse;
pub mod plan;
pub mod plausibility;
mod reference;
mod report;
mod rigid;

pub use plan::{Plan, MATRIX_FREE_MIN_CONTACT};
pub use report::{report, report_with};
pub use rigid::contact_restrains_rigid_modes;

use crate::assembly::System;
use crate::certificate::Certified;
use crate::formulation::condensed::Linear;
use crate::formulation::{self, matrix_free, Fields, Formulation, Outcome};
use crate::lcp::{Settings, SolverKind};
use crate::model::Model;
use crate::report::{CertificateOut, RunResult, Seconds};
use crate::scene::{LcpChoice, Scene};
use crate::sparse::norm_inf;
use crate::Error;
use plan::{Flexibility, Route, Start};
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
    /// the path decided before the solve ([`Plan`])
    pub plan: Plan,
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
    /// the matrix-free half-space iterates with the plate modelled on a coarser mesh
    /// ([`coarse::plate`], docs/method/half-space.md) when there is one (default); `false`: the
    /// fine plate in every product
    pub coarse_plate: bool,
    /// sample every node of a Mindlin Q8 mesh into [`RunResult::node_grid`] (default; only the
    /// VTK file reads it, so the command line turns it off without `--out`)
    pub node_grid: bool,
    /// no progress line on stderr (the coarse levels of [`coarse`] run quiet)
    pub quiet: bool,
    /// with `solver.lcp` and `solver.formulation` on auto, a tensionless Winkler scene with more
    /// than this many contact nodes takes the sparse active-set solver
    /// ([`formulation::active_set::choose`]; default
    /// [`formulation::active_set::AUTO_MIN_CONTACT_NODES`]; `--target-error` levels: 0,
    /// [`crate::target_error`] "The route")
    pub sparse_min_contact: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            memory_budget: crate::resources::default_budget(),
            coarse_start: true,
            coarse_plate: true,
            node_grid: true,
            quiet: false,
            sparse_min_contact: formulation::active_set::AUTO_MIN_CONTACT_NODES,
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

/// Run the analysis of a scene (validated first) with default options.
pub fn analyse(scene: &Scene) -> Result<Analysis, Error> {
    analyse_with(scene, &Options::default())
}

/// Run the analysis of a scene (validated first).
pub fn analyse_with(scene: &Scene, options: &Options) -> Result<Analysis, Error> {
    analyse_on(scene, options, HalfSpacePath::Auto)
}

/// The plan of a scene without solving it (`tensionless check`): validated, admitted, its model
/// built, its route decided ([`Plan`]); a scene with cases gives one plan per combination, named.
pub fn plan(scene: &Scene, options: &Options) -> Result<Vec<(Option<String>, Plan)>, Error> {
    scene.validate()?;
    let one = |s: &Scene| -> Result<Plan, Error> {
        Plan::admit(s, options, HalfSpacePath::Auto)?;
        Plan::new(s, &Model::new(s), options, HalfSpacePath::Auto)
    };
    if !scene.has_cases() {
        return Ok(vec![(None, one(scene)?)]);
    }
    scene
        .effective_combinations()
        .iter()
        .map(|c| Ok((Some(c.name.clone()), one(&scene.combination_scene(c))?)))
        .collect()
}

/// What a route produced: the fields, certified.
struct Solved {
    fields: Fields,
    /// the formulation that answered (None: no LCP)
    formulation: Option<Formulation>,
    reason: String,
    outcome: Option<Outcome>,
    /// the certificate that accepted the fields (None: certify them now)
    accepted: Option<Certified>,
    rigid_rank: Option<usize>,
    active_set: Option<formulation::active_set::Info>,
    matrix_free: Option<matrix_free::Info>,
}

impl Solved {
    fn new(fields: Fields, formulation: Option<Formulation>, reason: String) -> Solved {
        Solved {
            fields,
            formulation,
            reason,
            outcome: None,
            accepted: None,
            rigid_rank: None,
            active_set: None,
            matrix_free: None,
        }
    }
}

/// Run the analysis of a scene (validated first), a half-space by the given path: the plan
/// ([`Plan::admit`] on the scene, [`Plan::new`] on its model), then assembly, then the plan's
/// route, then the certificate.
pub fn analyse_on(scene: &Scene, options: &Options, path: HalfSpacePath) -> Result<Analysis, Error> {
    scene.validate()?;
    if scene.has_cases() {
        return Err(Error::Unsupported(
            "a scene with [[case]]s is solved per combination (crate::combinations::run_all)".into(),
        ));
    }
    Plan::admit(scene, options, path)?;
    let t0 = Instant::now();
    let model = Model::new(scene);
    let plan = Plan::new(scene, &model, options, path)?;
    let mut seconds = Seconds::default();
    let progress = if options.quiet {
        crate::progress::Progress::quiet()
    } else {
        crate::progress::Progress::for_prediction(plan.predicted_seconds)
    };
    // the coarse levels need only the fine model, so they run on a second thread while the fine
    // system is assembled
    progress.stage(&format!("assembling {} DOFs, {} contact nodes", model.n_free, model.contact_nodes.len()));
    let (system, coarse, t_assembled) = std::thread::scope(|threads| {
        let coarse = (plan.start == Start::CoarseMesh)
            .then(|| threads.spawn(|| coarse::solve(scene, options, &model)));
        let system = System::assemble_with(&model, scene, plan.flexibility == Flexibility::Fft);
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
    if plan.tensionless && !model.rigid_modes.is_empty() {
        rigid::refuse_if_unsolvable(&model, &system)?;
    }
    seconds.assemble = (t_assembled - t0).as_secs_f64();
    let run = Execution { scene, options, model: &model, system: &system, plan: &plan, progress: &progress };
    let solved = match plan.route {
        plan::Route::MatrixFree => run.matrix_free(prediction, &mut seconds)?,
        _ => run.lcp(prediction, &mut seconds)?,
    };
    let c = match solved.accepted {
        Some(c) => c,
        None => {
            let tc = Instant::now();
            progress.stage("certifying");
            let c = crate::certificate::certify(&model, &system, &solved.fields, plan.tensionless)?;
            seconds.certificate += tc.elapsed().as_secs_f64();
            c
        }
    };
    seconds.total = t0.elapsed().as_secs_f64();
    // the dense LCP that answered, in the estimate reported (the budget was checked for it
    // before it was built: [`reference::solve_with_fallback`])
    let mut est = plan.estimate;
    if let (Some(f), Some(o)) = (solved.formulation, &solved.outcome) {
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
        fields: solved.fields,
        formulation: solved.formulation,
        reason: solved.reason,
        outcome: solved.outcome,
        certificate: c.absolute,
        relative: c.relative,
        support_reaction: c.support_reaction,
        balance: c.balance,
        rigid_rank: solved.rigid_rank,
        seconds,
        active_set: solved.active_set,
        estimate: est,
        matrix_free: solved.matrix_free,
        plan,
    })
}

/// The execution of a plan's route on the assembled system.
struct Execution<'a> {
    scene: &'a Scene,
    options: &'a Options,
    model: &'a Model,
    system: &'a System,
    plan: &'a Plan,
    progress: &'a crate::progress::Progress,
}

impl Execution<'_> {
    /// [`plan::Route::MatrixFree`]: the first set and pressures from a coarser mesh (grid
    /// sequencing, [`coarse`]); from every node when there is no prediction or the solve from it
    /// failed.
    fn matrix_free(
        &self,
        prediction: Option<coarse::Prediction>,
        seconds: &mut Seconds,
    ) -> Result<Solved, Error> {
        let (model, system, tensionless) = (self.model, self.system, self.plan.tensionless);
        let op = system.T_op.as_deref().ok_or_else(|| {
            Error::Unsupported("the matrix-free route needs the FFT operator of a half-space".into())
        })?;
        self.progress.stage("matrix-free half-space: active set with projected conjugate gradients");
        let settings = matrix_free::Settings::default();
        let tp = Instant::now();
        let plate = if self.options.coarse_plate { coarse::plate(self.scene, model, system) } else { None };
        let plate = plate.as_ref();
        let plate_seconds = tp.elapsed().as_secs_f64();
        let mut start_note = String::new();
        let (fields, info) = match &prediction {
            Some(p) => {
                let start = matrix_free::Start { set: &p.set, r: &p.pressures, levels: &p.levels };
                match matrix_free::solve_with(model, system, op, tensionless, Some(start), &settings, plate) {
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
                        matrix_free::solve_with(model, system, op, tensionless, None, &settings, plate)?
                    }
                }
            }
            None => matrix_free::solve_with(model, system, op, tensionless, None, &settings, plate)?,
        };
        let plate_note = match info.coarse_plate {
            Some((nx, ny)) => format!(
                "; the plate of the iterations on the {nx} × {ny} mesh, the fine factor for the refinement \
                 ({} solves with it)",
                info.plate_solves
            ),
            None => String::new(),
        };
        let reason = format!(
            "{}: formulation 2 on the pressures (P = A K⁺ Aᵀ + T, K factorized once, T applied by FFT \
             convolution, no n_c² array), primal–dual active set with projected conjugate gradients: {} \
             active set(s), {} CG iterations, {} of {} nodes in contact{plate_note}{start_note}",
            self.plan.reason,
            info.outer,
            info.inner,
            info.contact,
            model.contact_nodes.len()
        );
        // (the coarse plate's assembly and factorization belong to the set-up)
        let info = matrix_free::Info { setup_seconds: info.setup_seconds + plate_seconds, ..info };
        seconds.lcp = info.setup_seconds + info.solve_seconds;
        let tc = Instant::now();
        let c = crate::certificate::certify(model, system, &fields, tensionless)?;
        seconds.certificate = tc.elapsed().as_secs_f64();
        Ok(Solved {
            accepted: Some(c),
            matrix_free: Some(info),
            ..Solved::new(fields, self.plan.formulation, reason)
        })
    }

    /// [`plan::Route::ActiveSet`] from a coarse prediction, else the bilateral solve; then
    /// [`plan::Route::Linear`] (done), the LCP skipped (in compression everywhere), the active set
    /// from the bilateral solution, or [`plan::Route::Reference`] (also the active set's
    /// hand-over).
    fn lcp(&self, prediction: Option<coarse::Prediction>, seconds: &mut Seconds) -> Result<Solved, Error> {
        let (model, system, plan) = (self.model, self.system, self.plan);
        let mut active_set = None;
        // a start from a coarse prediction that failed says so before whatever answered instead
        let mut warm_failed: Option<String> = None;
        if let (Route::ActiveSet, Some(pred)) = (plan.route, prediction) {
            let start = formulation::active_set::Start::Set(pred.set, pred.levels);
            let (out, log) = active_set::try_active_set(model, system, start, seconds, self.progress)?;
            if let Some((fields, rank, c)) = out {
                let reason = format!("{}; first contact set: {}", plan.reason, log.start);
                return Ok(Solved {
                    accepted: Some(c),
                    rigid_rank: (!model.rigid_modes.is_empty()).then_some(rank),
                    active_set: Some(log),
                    ..Solved::new(fields, Some(Formulation::F2), reason)
                });
            }
            warm_failed = Some(format!(
                "from {} the active-set solver ended {} ({}), so it started again from the bilateral solution",
                log.start,
                log.status.as_str(),
                log.diagnosis
            ));
            active_set = Some(log);
        }
        if plan.tensionless && plan.factorizations == 1 {
            // admitted for one factorization (the predicted start): the bilateral start keeps its
            // factorization beside the active set's
            let two = crate::resources::estimate_run(model, plan.flexibility == Flexibility::Dense, 2);
            crate::resources::check(
                &format!(
                    "the bilateral start (the coarse prediction gave none or failed): two factorizations \
                     of {} DOFs and {} contact nodes",
                    model.n_free,
                    model.contact_nodes.len()
                ),
                two.assembly + two.factorization,
                self.options.memory_budget,
            )?;
        }
        let tf = Instant::now();
        self.progress.stage("factorizing the bilateral system");
        // a dense T (half-space) is never put inside a sparse factorization: condense onto it
        let (bil, factor) = Linear::bilateral(model, system, plan.flexibility == Flexibility::Dense)?;
        seconds.factorize = tf.elapsed().as_secs_f64();
        let prefix = |reason: String| match &warm_failed {
            Some(note) => format!("{note}; {reason}"),
            None => reason,
        };
        if plan.route == Route::Linear {
            return Ok(Solved::new(bil, None, plan.reason.clone()));
        }
        let r_scale = norm_inf(&bil.r);
        if bil.r.iter().all(|&r| r >= -formulation::polish::SIGN_REL * r_scale) {
            let fields = Fields { r: bil.r.iter().map(|&r| r.max(0.0)).collect(), ..bil };
            let why = "the bilateral solution is in compression everywhere, so it is the tensionless solution: LCP skipped";
            return Ok(Solved { active_set, ..Solved::new(fields, None, prefix(why.to_string())) });
        }
        // (the active-set solver is for Winkler foundations, whose factor is always the split one)
        if let (Route::ActiveSet, Linear::Split(split)) = (plan.route, &factor) {
            let start = formulation::active_set::Start::Bilateral(split, &bil);
            let (out, log) = active_set::try_active_set(model, system, start, seconds, self.progress)?;
            if let Some((fields, rank, c)) = out {
                return Ok(Solved {
                    accepted: Some(c),
                    rigid_rank: (!model.rigid_modes.is_empty()).then_some(rank),
                    active_set: Some(log),
                    ..Solved::new(fields, Some(Formulation::F2), prefix(plan.reason.clone()))
                });
            }
            active_set = Some(log);
        }
        // the reference route (or the active set's hand-over to it)
        let (first, why) = plan.reference.clone().ok_or_else(|| {
            Error::Unsupported(format!("the {} route has no LCP to hand over to", plan.route.as_str()))
        })?;
        self.progress.stage(&format!("{first}: building and solving the LCP"));
        let solved = reference::solve_with_fallback(
            self.scene,
            self.options,
            model,
            system,
            &bil,
            &factor,
            first,
            &plan.estimate,
            seconds,
        )?;
        let mut reason = if solved.log.is_empty() { why } else { format!("{why}; {}", solved.log) };
        if let Some(log) = &active_set {
            reason = format!(
                "the active-set solver ended {} ({}): handed over to the reference path; {reason}",
                log.status.as_str(),
                log.diagnosis
            );
        }
        Ok(Solved {
            outcome: Some(solved.outcome),
            accepted: Some(solved.certificate),
            rigid_rank: solved.rigid_rank,
            active_set,
            ..Solved::new(solved.fields, Some(solved.formulation), prefix(reason))
        })
    }
}

/// A one-line form of an error for the fallback log.
fn short(e: &Error) -> String {
    crate::truncate::truncate(&e.to_string(), 320)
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
