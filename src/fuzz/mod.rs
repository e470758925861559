//! A differential fuzzer of the whole engine (`tensionless fuzz`, docs/robustness.md
//! "Differential fuzzer").
//!
//! Each random small scene ([`gen::generate`]) is solved by every LCP formulation (1, 2, 3) ×
//! LCP solver (Lemke, BPP), in its own units and in a second consistent unit system
//! ([`gen::rescale`]): 12 runs through [`run::analyse`] and [`run::report`], each under
//! [`std::panic::catch_unwind`]. A scene is classified as
//!
//! * **agree** — every run returns a certified answer, and the nodal deflections w and nodal
//!   pressures r (converted back to the first units, each relative to its largest magnitude)
//!   agree to [`FIELD_TOL`]; when any run warns that the contact set does not restrain the rigid
//!   motion (non-unique displacements) only r is compared;
//! * **same-error** — every run fails with the same error class (ill-posed, or any other);
//! * **disagree** — anything else: fields beyond the tolerance, some runs certified and others
//!   refused, or different error classes;
//! * **panic** — a run panicked.
//!
//! Orthogonal to these, **off-balance** flags a scene where a certified answer misses the
//! global balance of [`balance::check`] (computed by the fuzzer from the scene's loads and the
//! fields, not from the engine's certificate) by more than [`BALANCE_TOL`], and **slow** one
//! where a run took longer than [`SLOW_SECONDS`]. Every finding can be shrunk (loads, supports
//! and elements removed while the finding persists) and written as a scene file.

pub mod balance;
pub mod gen;

use crate::run;
use crate::scene::{FormulationChoice, LcpChoice, Scene};
use crate::Error;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

pub use balance::Balance;
pub use gen::{generate, rescale, GenOptions, Rng, Units};

/// Agreement of the fields between runs, relative to each field's largest magnitude. Every run
/// ends with the same polish (one sparse factorization on the contact set), so runs that find
/// the same contact set agree to round-off of that solve, ε·κ; the engine's own differential
/// tests observe up to 3e-6 only where κ(K) reaches 1e10 (docs/robustness.md §1), far above the
/// meshes generated here. 1e-6 leaves that headroom and still catches a different contact set,
/// which moves the fields by O(h) of the contact zone, 1e-2 … 1e-1.
pub const FIELD_TOL: f64 = 1e-6;
/// Global balance, relative to the load scale P (force) and P·L (moments). The engine certifies
/// equilibrium to 1e-10; balance is the same equations summed, so a correct answer meets 1e-8
/// with two decades to spare.
pub const BALANCE_TOL: f64 = 1e-8;
/// A run over this many seconds is a "slow" finding.
pub const SLOW_SECONDS: f64 = 20.0;

/// One configuration of a scene's runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Config {
    /// LCP formulation 1, 2 or 3
    pub formulation: u8,
    /// LCP solver
    pub lcp: LcpChoice,
    /// false: the scene's own units; true: the second unit system
    pub scaled: bool,
}

impl Config {
    /// All 12 configurations.
    pub fn all() -> Vec<Config> {
        let mut v = Vec::new();
        for scaled in [false, true] {
            for formulation in [1, 2, 3] {
                for lcp in [LcpChoice::Lemke, LcpChoice::Bpp] {
                    v.push(Config { formulation, lcp, scaled });
                }
            }
        }
        v
    }
    /// "F2 lemke" (+ " scaled").
    pub fn label(&self) -> String {
        format!("F{} {}{}", self.formulation, self.lcp, if self.scaled { " scaled" } else { "" })
    }
    /// The scene with this configuration's solver choices.
    pub fn apply(&self, scene: &Scene) -> Scene {
        let f = FormulationChoice::from_number(self.formulation as i64).expect("1, 2 or 3");
        scene.clone().with_solver(f, self.lcp)
    }
}

/// A certified answer, in the scene's first units.
#[derive(Debug, Clone)]
pub struct Certified {
    /// nodal deflections (every node of the model, constrained ones 0)
    pub w: Vec<f64>,
    /// nodal contact pressures
    pub r: Vec<f64>,
    /// the result warns that the displacements are not unique
    pub nonunique: bool,
    /// the fuzzer's balance check
    pub balance: Balance,
    /// formulation actually used (None: no LCP)
    pub formulation: Option<u8>,
    /// LCP solver actually used
    pub lcp: String,
}

/// What one run returned.
#[derive(Debug, Clone)]
pub enum Outcome {
    /// a certified result
    Certified(Box<Certified>),
    /// a typed refusal
    Failed {
        /// `Error::IllPosed`
        ill_posed: bool,
        /// the variant, for reports
        kind: &'static str,
        /// its message
        message: String,
    },
    /// a panic, with its message
    Panic(String),
    /// not run: the same configuration took over [`SLOW_SECONDS`] in the first units (the slow
    /// finding is recorded once; the second unit system would only double the time)
    Skipped,
}

/// One run.
#[derive(Debug, Clone)]
pub struct RunRecord {
    /// its configuration
    pub config: Config,
    /// wall time, s
    pub seconds: f64,
    /// its outcome
    pub outcome: Outcome,
}

/// The consistency class of a scene.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Class {
    /// all certified and the fields agree
    Agree,
    /// all refused with the same error class
    SameError,
    /// anything else
    Disagree,
    /// some run panicked
    Panic,
}

impl Class {
    /// "agree", "same-error", "disagree", "panic".
    pub fn name(self) -> &'static str {
        match self {
            Class::Agree => "agree",
            Class::SameError => "same-error",
            Class::Disagree => "disagree",
            Class::Panic => "panic",
        }
    }
}

/// Everything the fuzzer learnt about one scene.
#[derive(Debug, Clone)]
pub struct SceneReport {
    /// the scene's seed
    pub seed: u64,
    /// the scene (first units)
    pub scene: Scene,
    /// the second unit system
    pub units: Units,
    /// the runs
    pub runs: Vec<RunRecord>,
    /// the consistency class
    pub class: Class,
    /// what kind of disagreement ([`disagreement_kind`]; "" for the other classes)
    pub kind: &'static str,
    /// why (for disagree: what differs)
    pub detail: String,
    /// largest field disagreement (w, r) between certified runs
    pub deviation: (f64, f64),
    /// some certified run misses the balance
    pub off_balance: bool,
    /// some run took more than [`SLOW_SECONDS`]
    pub slow: bool,
}

impl SceneReport {
    /// The finding classes of this scene (disagree, panic, off-balance, slow), in that order.
    pub fn findings(&self) -> Vec<&'static str> {
        let mut f = Vec::new();
        match self.class {
            Class::Disagree => f.push(match self.kind {
                "fields" => "disagree-fields",
                "units" => "disagree-units",
                "bpp-unsolved" => "disagree-bpp-unsolved",
                "outcome" => "disagree-outcome",
                _ => "disagree-error-class",
            }),
            Class::Panic => f.push("panic"),
            _ => {}
        }
        if self.off_balance {
            f.push("off-balance");
        }
        if self.slow {
            f.push("slow");
        }
        f
    }
}

fn error_kind(e: &Error) -> &'static str {
    match e {
        Error::IllPosed(_) => "ill-posed",
        Error::Certificate(_) => "certificate",
        Error::Unsolved(_) => "unsolved",
        Error::Numerical(_) => "numerical",
        Error::Scene(_) => "scene",
        Error::Resource(_) => "resource",
        _ => "other",
    }
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "(non-string panic payload)".into()
    }
}

/// Run one configuration of a scene (already in its units), converting the fields back by
/// `units` (w / λ_L, r / (λ_F/λ_L²)).
pub fn run_one(scene: &Scene, config: Config, units: Units) -> RunRecord {
    let s = config.apply(scene);
    let t0 = Instant::now();
    let res = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let a = run::analyse(&s)?;
        let result = run::report(&s, &a);
        let balance = balance::check(&s, &a);
        let full = a.model.expand(&a.fields.u);
        let (dpn, wd) = (a.model.dofs_per_node, a.model.element.w_dof());
        let w: Vec<f64> = (0..a.model.nodes.len()).map(|n| full[n * dpn + wd] / units.length).collect();
        let r: Vec<f64> = a.fields.r.iter().map(|r| r / units.pressure()).collect();
        Ok::<_, Error>(Certified {
            w,
            r,
            nonunique: !result.solve.warnings.is_empty(),
            balance,
            formulation: result.solve.formulation,
            lcp: result.solve.lcp.clone(),
        })
    }));
    let seconds = t0.elapsed().as_secs_f64();
    if std::env::var_os("TENSIONLESS_FUZZ_TRACE").is_some() {
        eprintln!(
            "  {} {:.3} s ({} elements, {})",
            config.label(),
            seconds,
            scene.mesh.nx * scene.mesh.ny,
            scene.title
        );
    }
    let outcome = match res {
        Ok(Ok(c)) => Outcome::Certified(Box::new(c)),
        Ok(Err(e)) => Outcome::Failed {
            ill_posed: matches!(e, Error::IllPosed(_)),
            kind: error_kind(&e),
            message: e.to_string(),
        },
        Err(p) => Outcome::Panic(panic_message(&*p)),
    };
    RunRecord { config, seconds, outcome }
}

/// Round-off floors of the field comparison, in the scene's units: 1e-8 of the mean load
/// pressure P/A (for r) and of the plate's bending deflection scale P L²/D (for w). A field that
/// is round-off everywhere (a load carried by a support alone: r ~ 1e-16 P/A) is compared
/// against these, not against its own noise. With the field tolerance 1e-6 the floor admits
/// differences of 1e-14 P/A — ~50 ε, the round-off of a nodal pressure that is zero in exact
/// arithmetic (1e-10 admitted only 1e-16 and flagged 1e-13 P/A noise under corner supports).
pub fn field_floors(scene: &Scene) -> (f64, f64) {
    let p: f64 = scene
        .loads
        .iter()
        .map(|l| match l {
            crate::scene::Load::Point { force, .. } => force.abs(),
            crate::scene::Load::Uniform { pressure } => pressure.abs() * scene.plate.lx * scene.plate.ly,
            crate::scene::Load::Patch { x, y, pressure } => pressure.abs() * (x[1] - x[0]) * (y[1] - y[0]),
            crate::scene::Load::EdgeMoment { moment, .. } => {
                moment.abs() * scene.plate.lx.max(scene.plate.ly)
            }
        })
        .sum();
    let (a, l) = (scene.plate.lx * scene.plate.ly, scene.plate.lx.max(scene.plate.ly));
    (1e-8 * p * l * l / scene.plate.flexural_rigidity(), 1e-8 * p / a)
}

/// `x > tol`, or `x` is NaN.
fn exceeds(x: f64, tol: f64) -> bool {
    x.is_nan() || x > tol
}

/// Largest |a − b| relative to the largest magnitude of either, or to `floor` if that is
/// larger (0 when both vanish; ∞ for different lengths, NaN when a value is not finite).
fn deviation(a: &[f64], b: &[f64], floor: f64) -> f64 {
    if a.len() != b.len() {
        return f64::INFINITY;
    }
    let scale = a.iter().chain(b).fold(floor, |m, v| m.max(v.abs()));
    if a.iter().chain(b).any(|v| !v.is_finite()) {
        return f64::NAN;
    }
    if scale == 0.0 {
        return 0.0;
    }
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / scale
}

/// Classify the runs of one scene.
pub fn classify(seed: u64, scene: Scene, units: Units, all_runs: Vec<RunRecord>) -> SceneReport {
    let runs: Vec<&RunRecord> = all_runs.iter().filter(|r| !matches!(r.outcome, Outcome::Skipped)).collect();
    let off_balance = runs.iter().any(|r| match &r.outcome {
        Outcome::Certified(c) => exceeds(c.balance.worst(), BALANCE_TOL),
        _ => false,
    });
    let slow = runs.iter().any(|r| r.seconds > SLOW_SECONDS);
    let certified: Vec<(&RunRecord, &Certified)> = runs
        .iter()
        .copied()
        .filter_map(|r| if let Outcome::Certified(c) = &r.outcome { Some((r, &**c)) } else { None })
        .collect();
    let mut deviation_wr = (0.0f64, 0.0f64);
    let (class, detail) = if runs.iter().any(|r| matches!(r.outcome, Outcome::Panic(_))) {
        let p = runs
            .iter()
            .find_map(|r| {
                if let Outcome::Panic(m) = &r.outcome {
                    Some((r.config.label(), m.clone()))
                } else {
                    None
                }
            })
            .expect("a panic");
        (Class::Panic, format!("{} panicked: {}", p.0, p.1))
    } else if certified.len() == runs.len() {
        let nonunique = certified.iter().any(|(_, c)| c.nonunique);
        let floors = field_floors(&scene);
        let (_, c0) = certified[0];
        let mut worst = String::new();
        let mut bad = false;
        for (r, c) in &certified[1..] {
            let dw = if nonunique { 0.0 } else { deviation(&c0.w, &c.w, floors.0) };
            let dr = deviation(&c0.r, &c.r, floors.1);
            if !bad && (exceeds(dw, FIELD_TOL) || exceeds(dr, FIELD_TOL)) {
                bad = true;
                worst = format!(
                    "{} vs {}: w differs by {dw:.2e}, r by {dr:.2e} (relative to their maxima; tolerance {FIELD_TOL:.0e})",
                    r.config.label(),
                    certified[0].0.config.label()
                );
            }
            deviation_wr.0 = if dw.is_nan() { f64::NAN } else { deviation_wr.0.max(dw) };
            deviation_wr.1 = if dr.is_nan() { f64::NAN } else { deviation_wr.1.max(dr) };
        }
        if bad {
            (Class::Disagree, worst)
        } else {
            (
                Class::Agree,
                format!(
                    "all certified; w within {:.1e}, r within {:.1e}{}",
                    deviation_wr.0,
                    deviation_wr.1,
                    if nonunique { " (non-unique displacements: r only)" } else { "" }
                ),
            )
        }
    } else if certified.is_empty() {
        let classes: Vec<bool> = runs
            .iter()
            .filter_map(|r| {
                if let Outcome::Failed { ill_posed, .. } = r.outcome {
                    Some(ill_posed)
                } else {
                    None
                }
            })
            .collect();
        let kinds = summarize_kinds(&all_runs);
        if classes.iter().all(|&c| c == classes[0]) {
            (Class::SameError, format!("all refused: {kinds}"))
        } else {
            (Class::Disagree, format!("different error classes: {kinds}"))
        }
    } else {
        (
            Class::Disagree,
            format!(
                "{} of {} runs certified; the others: {}",
                certified.len(),
                runs.len(),
                summarize_kinds(&all_runs)
            ),
        )
    };
    let kind = disagreement_kind(class, &runs, field_floors(&scene));
    SceneReport {
        seed,
        scene,
        units,
        runs: all_runs,
        class,
        kind,
        detail,
        deviation: deviation_wr,
        off_balance,
        slow,
    }
}

/// The kind of a disagreement: `fields` (all certified, fields differ), `units` (fields or
/// outcome differ only between the two unit systems), `bpp-unsolved` (the only difference is
/// that BPP ends unsolved where Lemke proves the LCP infeasible: BPP is guaranteed for
/// P-matrices only and cannot prove infeasibility), `outcome` (certified against refused) or
/// `error-class` (different refusals).
pub fn disagreement_kind(class: Class, runs: &[&RunRecord], floors: (f64, f64)) -> &'static str {
    if class != Class::Disagree {
        return "";
    }
    let sig = |r: &RunRecord| -> String {
        match &r.outcome {
            Outcome::Certified(_) => "certified".into(),
            Outcome::Failed { kind, .. } => kind.to_string(),
            _ => "other".into(),
        }
    };
    let all_certified = runs.iter().all(|r| matches!(r.outcome, Outcome::Certified(_)));
    // the same outcome per configuration within each unit system, different across them?
    let within_agree = |scaled: bool| {
        let v: Vec<String> = runs.iter().filter(|r| r.config.scaled == scaled).map(|r| sig(r)).collect();
        v.windows(2).all(|w| w[0] == w[1])
    };
    if !all_certified && within_agree(false) && within_agree(true) {
        return "units";
    }
    if all_certified {
        // fields: do the base runs agree among themselves?
        let base: Vec<&Certified> = runs
            .iter()
            .filter(|r| !r.config.scaled)
            .filter_map(|r| if let Outcome::Certified(c) = &r.outcome { Some(&**c) } else { None })
            .collect();
        let nonunique = base.iter().any(|c| c.nonunique);
        let base_agree = base.windows(2).all(|w| {
            deviation(&w[0].r, &w[1].r, floors.1) <= FIELD_TOL
                && (nonunique || deviation(&w[0].w, &w[1].w, floors.0) <= FIELD_TOL)
        });
        return if base_agree { "units" } else { "fields" };
    }
    let any_certified = runs.iter().any(|r| matches!(r.outcome, Outcome::Certified(_)));
    if any_certified {
        return "outcome";
    }
    let bpp_only = runs.iter().all(|r| {
        matches!(
            (&r.outcome, r.config.lcp),
            (Outcome::Failed { ill_posed: true, .. }, _)
                | (Outcome::Failed { kind: "unsolved", .. }, LcpChoice::Bpp)
        )
    });
    if bpp_only {
        "bpp-unsolved"
    } else {
        "error-class"
    }
}

fn summarize_kinds(runs: &[RunRecord]) -> String {
    let mut parts: Vec<String> = Vec::new();
    for r in runs {
        if let Outcome::Failed { kind, .. } = &r.outcome {
            parts.push(format!("{} {kind}", r.config.label()));
        }
    }
    parts.join(", ")
}

/// Solve `scene` (first units) in every configuration and classify.
pub fn evaluate(seed: u64, scene: &Scene, units: Units, configs: &[Config]) -> SceneReport {
    let scaled = rescale(scene, units);
    let one = Units { length: 1.0, force: 1.0 };
    let mut runs: Vec<RunRecord> = Vec::with_capacity(configs.len());
    for &c in configs {
        let slow_twin = c.scaled
            && runs.iter().any(|r| r.config == Config { scaled: false, ..c } && r.seconds > SLOW_SECONDS);
        runs.push(if slow_twin {
            RunRecord { config: c, seconds: 0.0, outcome: Outcome::Skipped }
        } else if c.scaled {
            run_one(&scaled, c, units)
        } else {
            run_one(scene, c, one)
        });
    }
    classify(seed, scene.clone(), units, runs)
}

/// The smaller scenes a shrink step tries: one load fewer, one support fewer, one or two
/// elements fewer along an axis, full model instead of auto symmetry.
fn shrink_candidates(s: &Scene) -> Vec<Scene> {
    let mut out = Vec::new();
    if s.loads.len() > 1 {
        for i in 0..s.loads.len() {
            let mut t = s.clone();
            t.loads.remove(i);
            out.push(t);
        }
    }
    for i in 0..s.supports.len() {
        let mut t = s.clone();
        t.supports.remove(i);
        out.push(t);
    }
    for d in [2, 1] {
        if s.mesh.nx >= 2 + d {
            let mut t = s.clone();
            t.mesh.nx -= d;
            out.push(t);
        }
        if s.mesh.ny >= 2 + d {
            let mut t = s.clone();
            t.mesh.ny -= d;
            out.push(t);
        }
    }
    out.retain(|t| t.validate().is_ok());
    out
}

fn has_finding(r: &SceneReport, finding: &str) -> bool {
    r.findings().contains(&finding)
}

/// Greedy shrink: accept the first smaller scene that still shows `finding`, until none does or
/// `budget` evaluations are spent. Returns the smallest report found.
pub fn shrink(report: &SceneReport, finding: &str, budget: usize) -> SceneReport {
    let mut best = report.clone();
    let mut spent = 0;
    let configs: Vec<Config> = report.runs.iter().map(|r| r.config).collect();
    'outer: loop {
        for cand in shrink_candidates(&best.scene) {
            if spent >= budget {
                break 'outer;
            }
            spent += 1;
            let r = evaluate(best.seed, &cand, best.units, &configs);
            if has_finding(&r, finding) {
                best = r;
                continue 'outer;
            }
        }
        break;
    }
    best
}

/// A finding as a scene file: a comment header (class, seed, the runs) and the scene, with the
/// `[solver]` of the first offending run (in that run's units).
pub fn finding_toml(report: &SceneReport, finding: &str) -> String {
    let offending = report.runs.iter().find(|r| match (&r.outcome, finding) {
        (Outcome::Panic(_), "panic") => true,
        (Outcome::Certified(c), "off-balance") => exceeds(c.balance.worst(), BALANCE_TOL),
        (_, "slow") => r.seconds > SLOW_SECONDS,
        (Outcome::Failed { .. }, f) if f.starts_with("disagree") => true,
        _ => false,
    });
    // (a disagreement between certified runs has no offending run: the scene is written in its
    // first units with the solver choices left to the engine; the header lists every run)
    let config = offending.map(|r| r.config);
    let mut o = String::new();
    let _ = writeln!(o, "# fuzz finding: {finding} (scene seed {:#018x})", report.seed);
    let _ = writeln!(o, "# {}", report.detail.replace('\n', " "));
    let _ = writeln!(
        o,
        "# relative stiffness {:.3e}; second unit system λ_L = {:.6e}, λ_F = {:.6e}",
        gen::relative_stiffness(&report.scene),
        report.units.length,
        report.units.force
    );
    let scene = match config {
        Some(c) if c.scaled => {
            let _ =
                writeln!(o, "# written in the second unit system ({}); [solver] = {}", c.label(), c.label());
            c.apply(&rescale(&report.scene, report.units))
        }
        Some(c) => {
            let _ = writeln!(o, "# [solver] = {}", c.label());
            c.apply(&report.scene)
        }
        None => report.scene.clone(),
    };
    let _ = writeln!(o, "# runs:");
    for r in &report.runs {
        let what = match &r.outcome {
            Outcome::Certified(c) => format!(
                "certified (F{} {}), balance force {:.2e}, moments {} / {}, reaction {:.6e} + support {:.6e} of load {:.6e}{}",
                c.formulation.map_or("-".to_string(), |f| f.to_string()),
                c.lcp,
                c.balance.force,
                c.balance.moment_x.map_or("-".into(), |m| format!("{m:.2e}")),
                c.balance.moment_y.map_or("-".into(), |m| format!("{m:.2e}")),
                c.balance.reaction,
                c.balance.support,
                c.balance.load,
                if c.nonunique { ", non-unique displacements" } else { "" }
            ),
            Outcome::Failed { kind, message, .. } => {
                let mut m = message.replace('\n', " ");
                if m.len() > 200 {
                    let cut = (0..=200).rev().find(|&i| m.is_char_boundary(i)).unwrap_or(0);
                    m.truncate(cut);
                    m.push('…');
                }
                format!("{kind}: {m}")
            }
            Outcome::Panic(m) => format!("PANIC: {}", m.replace('\n', " ")),
            Outcome::Skipped => "not run (its first-units twin was slow)".into(),
        };
        let _ = writeln!(o, "#   {:<16} {:>8.3} s  {what}", r.config.label(), r.seconds);
    }
    o.push('\n');
    o.push_str(&scene.to_toml_string());
    o
}

/// Options of a campaign.
#[derive(Debug, Clone)]
pub struct FuzzOptions {
    /// number of scenes
    pub scenes: usize,
    /// campaign seed
    pub seed: u64,
    /// generator options
    pub gen: GenOptions,
    /// worker threads
    pub threads: usize,
    /// shrink budget per finding (evaluations; 0: no shrinking)
    pub shrink: usize,
    /// where finding scenes are written (None: not written)
    pub out: Option<PathBuf>,
    /// print one line per scene on stderr
    pub progress: bool,
}

impl Default for FuzzOptions {
    fn default() -> Self {
        FuzzOptions {
            scenes: 200,
            seed: 1,
            gen: GenOptions::default(),
            threads: 2,
            shrink: 8,
            out: None,
            progress: false,
        }
    }
}

/// The outcome of a campaign.
#[derive(Debug, Clone, Default)]
pub struct Summary {
    /// scenes run
    pub scenes: usize,
    /// runs (scene × configuration)
    pub runs: usize,
    /// certified runs
    pub certified: usize,
    /// certified runs off balance
    pub off_balance_runs: usize,
    /// certified runs off balance by more than 1e-4
    pub off_balance_gross: usize,
    /// scenes per consistency class
    pub agree: usize,
    /// see [`Class::SameError`]
    pub same_error: usize,
    /// see [`Class::Disagree`]
    pub disagree: usize,
    /// see [`Class::Panic`]
    pub panic: usize,
    /// scenes with an off-balance certified answer
    pub off_balance: usize,
    /// scenes with a slow run
    pub slow: usize,
    /// largest balance residual of a certified run
    pub worst_balance: f64,
    /// the slowest run, s, and its label
    pub slowest: (f64, String),
    /// total run time (sum over runs), s
    pub run_seconds: f64,
    /// wall time of the campaign, s
    pub wall_seconds: f64,
    /// finding files written
    pub files: Vec<PathBuf>,
    /// (seed, finding, detail) of every finding
    pub findings: Vec<(u64, &'static str, String)>,
    /// scenes per finding label (`disagree-fields`, `off-balance`, ...)
    pub finding_counts: std::collections::BTreeMap<&'static str, usize>,
}

impl Summary {
    fn add(&mut self, r: &SceneReport) {
        self.scenes += 1;
        self.runs += r.runs.len();
        match r.class {
            Class::Agree => self.agree += 1,
            Class::SameError => self.same_error += 1,
            Class::Disagree => self.disagree += 1,
            Class::Panic => self.panic += 1,
        }
        self.off_balance += r.off_balance as usize;
        for f in r.findings() {
            *self.finding_counts.entry(f).or_default() += 1;
        }
        self.slow += r.slow as usize;
        for run in &r.runs {
            self.run_seconds += run.seconds;
            if run.seconds > self.slowest.0 {
                self.slowest = (run.seconds, format!("{:#018x} {}", r.seed, run.config.label()));
            }
            if let Outcome::Certified(c) = &run.outcome {
                self.certified += 1;
                if exceeds(c.balance.worst(), 1e-4) {
                    self.off_balance_gross += 1;
                }
                let w = c.balance.worst();
                if exceeds(w, BALANCE_TOL) {
                    self.off_balance_runs += 1;
                }
                if w.is_nan() {
                    self.worst_balance = f64::NAN;
                } else if w > self.worst_balance {
                    self.worst_balance = w;
                }
            }
        }
    }

    /// The summary as text.
    pub fn text(&self) -> String {
        let mut o = String::new();
        let _ = writeln!(
            o,
            "{} scenes, {} runs ({} certified) in {:.1} s wall, {:.1} s of runs; slowest run {:.2} s ({})",
            self.scenes,
            self.runs,
            self.certified,
            self.wall_seconds,
            self.run_seconds,
            self.slowest.0,
            self.slowest.1
        );
        let _ = writeln!(o, "class        scenes");
        for (name, n) in [
            ("agree", self.agree),
            ("same-error", self.same_error),
            ("disagree", self.disagree),
            ("panic", self.panic),
            ("off-balance", self.off_balance),
            ("slow", self.slow),
        ] {
            let _ = writeln!(o, "{name:<12} {n:>6}");
        }
        let _ = writeln!(o, "findings by label:");
        for (f, n) in &self.finding_counts {
            let _ = writeln!(o, "  {f:<22} {n:>6}");
        }
        let _ = writeln!(
            o,
            "certified runs off balance (> {BALANCE_TOL:.0e}): {} of {} ({} by more than 1e-4); worst balance residual {:.2e}",
            self.off_balance_runs, self.certified, self.off_balance_gross, self.worst_balance
        );
        for (seed, f, d) in &self.findings {
            let _ = writeln!(o, "{f:<12} {seed:#018x}  {d}");
        }
        for f in &self.files {
            let _ = writeln!(o, "wrote {}", f.display());
        }
        o
    }
}

fn write_finding(dir: &Path, report: &SceneReport, finding: &str) -> std::io::Result<PathBuf> {
    std::fs::create_dir_all(dir)?;
    let path = dir.join(format!("{finding}-{:016x}.toml", report.seed));
    std::fs::write(&path, finding_toml(report, finding))?;
    Ok(path)
}

/// Run a campaign: scenes `0..scenes` of seed `seed`, on `threads` threads (each scene's 12 runs
/// on one thread), shrinking and writing the findings.
pub fn campaign(opts: &FuzzOptions) -> std::io::Result<Summary> {
    let t0 = Instant::now();
    let next = AtomicUsize::new(0);
    type Done = (SceneReport, Vec<PathBuf>);
    let reports: Mutex<Vec<Option<Done>>> = Mutex::new(vec![None; opts.scenes]);
    let configs = Config::all();
    std::thread::scope(|scope| {
        for _ in 0..opts.threads.max(1) {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                if i >= opts.scenes {
                    break;
                }
                let seed = gen::scene_seed(opts.seed, i as u64);
                let scene = generate(seed, &opts.gen);
                let mut rep = evaluate(seed, &scene, Units::random(seed), &configs);
                let findings = rep.findings();
                if let Some(&first) = findings.first() {
                    if opts.shrink > 0 && !rep.slow {
                        rep = shrink(&rep, first, opts.shrink);
                    }
                }
                if opts.progress {
                    let secs: f64 = rep.runs.iter().map(|r| r.seconds).sum();
                    eprintln!(
                        "scene {i:>5} {seed:#018x} {:<10} {:>7.2} s {}{}",
                        rep.class.name(),
                        secs,
                        rep.findings().join(","),
                        if rep.findings().is_empty() { String::new() } else { format!(": {}", rep.detail) }
                    );
                }
                // findings are written as they are found, so an interrupted campaign keeps them
                let mut files = Vec::new();
                if let Some(dir) = &opts.out {
                    for f in rep.findings() {
                        match write_finding(dir, &rep, f) {
                            Ok(p) => files.push(p),
                            Err(e) => eprintln!("error: writing a finding into {}: {e}", dir.display()),
                        }
                    }
                }
                reports.lock().expect("no panic holds the lock")[i] = Some((rep, files));
            });
        }
    });
    let mut summary = Summary::default();
    for (rep, files) in reports.into_inner().expect("no panic holds the lock").into_iter().flatten() {
        summary.add(&rep);
        summary.files.extend(files);
        for f in rep.findings() {
            let detail = if f == "off-balance" {
                let worst = rep
                    .runs
                    .iter()
                    .filter_map(|r| match &r.outcome {
                        Outcome::Certified(c) if exceeds(c.balance.worst(), BALANCE_TOL) => {
                            Some((c.balance.worst(), r.config.label()))
                        }
                        _ => None,
                    })
                    .fold((0.0f64, String::new()), |a, b| if b.0 > a.0 || b.0.is_nan() { b } else { a });
                format!("balance residual {:.2e} ({})", worst.0, worst.1)
            } else if f == "slow" {
                let s = rep.runs.iter().fold((0.0f64, String::new()), |a, r| {
                    if r.seconds > a.0 {
                        (r.seconds, r.config.label())
                    } else {
                        a
                    }
                });
                format!("{:.1} s ({})", s.0, s.1)
            } else {
                rep.detail.clone()
            };
            summary.findings.push((rep.seed, f, detail));
        }
    }
    summary.wall_seconds = t0.elapsed().as_secs_f64();
    Ok(summary)
}

/// Silence the default panic message (the fuzzer reports panics itself) for the duration of `f`.
pub fn with_quiet_panics<T>(f: impl FnOnce() -> T) -> T {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let out = f();
    std::panic::set_hook(previous);
    out
}
