//! `run --target-error E`: accuracy on request. The engine chooses the mesh.
//!
//! # The sequence
//! The scene is solved on a sequence of meshes, each with half the element size of the one
//! before: uniform grids $n_0, 2n_0, 4n_0, \ldots$ elements along x ([`START_CELLS`] first, the
//! aspect ratio kept as `--estimate-error` keeps it), or a graded `mesh.size` grid whose target
//! sizes (and every `mesh.refine` size) are halved per level, starting from 4× the scene's. From
//! the third level on, every reported quantity of the finest mesh gets Roache's grid
//! convergence index from the last three ([`crate::estimate`], three levels, $F_s = 1.25$,
//! the observed order tested against the problem's band): the run stops at the first mesh on
//! which every targeted quantity is **estimated** with
//!
//! $$ \frac{U}{\max(|f_1|,\ s)} \le E, $$
//!
//! $U$ its estimated error (below), $f_1$ its value there and $s$ the scale of its class (the
//! largest |deflection| for deflections, the largest reaction for reactions, the largest probe
//! moment for moments, the plate's area for the contact area), or **mesh-independent**;
//! otherwise the mesh is refined again. The error is measured in units of the governing value
//! of its kind: a moment at a free corner, zero in the limit, is not asked for digits the
//! largest moment does not have.
//!
//! # The estimate
//! Per quantity ([`combine`]), with $d_j = f_j - f_{j+1}$ the differences of its values on the
//! last refinements where it sits (finest first):
//!
//! 1. the last three meshes **in the asymptotic range** ([`crate::estimate`]): Roache's GCI,
//!    $F_s = 1.25$, $p = \min(\hat p, p_{lo})$ (order source `observed`);
//! 2. else, from the fourth mesh on, **the contraction of the differences**
//!    ([`estimate::geometric`]): when $d_1, d_2, d_3$ have one sign and
//!    $|d_1| < |d_2| < |d_3|$, the remainder of the geometric series with the worst of the two
//!    measured ratios (and never faster than $r^{-p_{lo}}$), $U = 1.25\,|d_1|\,\rho^*/(1-\rho^*)$
//!    (`geometric`; derivation in [`crate::estimate`]). It takes precedence over the
//!    two-grid GCI: where the data measure a contraction slower than $p_{lo}$ allows, the
//!    two-grid GCI's assumed order is contradicted and its bar too small (a series with
//!    $p = 0.3$: true error $4.3\,|d_1|$, two-grid GCI $3\,|d_1|$; tests/engine/target_error.rs);
//! 3. else Roache's **two-grid GCI** of the finest pair, $F_s = 3$ with the problem's lowest
//!    documented order $p_{lo}$ (`documented`), **unless the differences do not shrink**:
//!    every difference among the last four values at least as large as the one before
//!    ($|d_1| \ge |d_2| \ge |d_3|$, or $|d_1| \ge |d_2|$ with three values) and one of them
//!    above the noise floor ([`NOISE_FLOOR`] of the quantity's scale: the solver's). A
//!    series whose differences do not shrink shows no convergence — constant differences are
//!    the mark of a log-singular value, $f = f_0 + c\log(1/h)$, which has no limit — and the
//!    two-grid GCI $3|d_1|$ would be a finite bar for an unbounded error: the quantity gets no
//!    number and the mesh is refined again. A single larger difference after two that shrank
//!    (a summary extreme moving to another vertex: ex31's smallest deflection at 64 × 3) keeps
//!    the two-grid GCI: Roache's fallback to the theoretical order with $F_s = 3$ when the
//!    observed one is unreasonable — "the preferred approach would be to continue the grid
//!    convergence study with additional grids until reasonable values of $p_{RE}$ were
//!    obtained" (P. J. Roache, "Discussion: Factors of safety for Richardson extrapolation",
//!    ASME J. Fluids Eng. 133 (2011) 115501), which is what the refusal does where the
//!    differences show no convergence at all.
//!    The floor is not tied to the target: ex32-point-g30's contact area stays at the whole
//!    plate to within $10^{-6}$ on 4² … 32² (its differences growing tenfold per halving) and
//!    lifts off only from 64² on, 0.16 % below; a floor of 1 % of the target exempted that
//!    growth and gave it a bar of $5 \cdot 10^{-6}$ against the true 0.16 %.
//!
//! Measured (docs/accuracy-cost.md): ex33-center, uniform, 1 %: 64² → 32² (the lifted
//! corner's deflection, 1.25 |d₁| = 0.78 %, moved 0.19 % on 64²); ex32-point-g300: 256² with
//! the linear contact boundary (its contact area's differences, 0.31 %, 0.40 %, 0.31 % of the
//! plate from 32² to 256², showed no contraction), 128² since the half-space's edge law
//! ([`crate::post::contour`]: 1.00, 0.50, 0.27, 0.12 % from 16² to 256²), now stopped by the
//! centre pressure's two-grid GCI.
//!
//! # The graded sequence
//! With `--mesh-sequence graded` (the default for a scene with concentrated forces or columns
//! on a Winkler foundation or none, below) the first two levels are `mesh.size` grids of
//! [`START_CELLS`] and twice as many target sizes along the longer side (a `mesh.size` scene:
//! 4× and 2× its sizes), and every further level is the one before plus the bands that
//! [`crate::grading`] marks from the change of w, pressure and moments between the last two
//! levels (Dörfler's bulk criterion, θ = [`crate::grading::DORFLER_FRACTION`]): only the
//! cell columns and rows that carry most of the change are halved, as `[[mesh.refine]]`
//! bands (`axis = "x"` / `"y"`), so the mesh goes through scene → model as any graded scene.
//! When nothing is marked, or the bands add no cell, the level halves every size instead.
//!
//! **The estimate on a graded sequence.** Only part of the mesh is refined, so there is no one
//! ratio $h_2/h_1$. Each quantity is measured on every level by the cells where it sits
//! ([`crate::grading::local_size`] at [`estimate::location`]: a probe, a summary extreme's
//! vertex, the cells the contact boundary crosses), and Roache's GCI and the three-level
//! observed order take these local sizes ([`crate::study::richardson`] allows any ratios).
//! The ratio of element counts, $\sqrt{N_1/N_2}$, is not used: a quantity whose place was not
//! refined barely changes and would get a bar too small (measured on ex33-center:
//! docs/method/grading.md §4). A quantity whose place was not refined between the two finest
//! levels gets no estimate, and the marking always refines the places of the targeted
//! quantities, so it does not stay so.
//!
//! **Which sequence.** `auto` takes the graded one for a scene with a point load, a column or a
//! pile on a Winkler foundation (or none): its error concentrates at the concentrated forces,
//! where bands pay. The half-space keeps the uniform sequence: equal cells keep its FFT
//! (matrix-free) path, which a graded grid loses (a dense operator of order n_c²). A smooth load
//! keeps it too: its error is spread over the plate and the marking would take nearly every
//! band. `--mesh-sequence uniform` or `graded` chooses; `target_error.sequence` says which ran.
//!
//! # The route
//! A sequence is solved for its answer at the accuracy asked, not as the paper's reference
//! computation, so on a tensionless Winkler foundation whose scene leaves the route to the
//! engine (`solver.lcp` and `solver.formulation` on `auto`) every level takes the sparse
//! active-set solver (docs/method/active-set.md; certified as any other answer), whatever its
//! size ([`crate::run::Options::sparse_min_contact`] = 0); a plain run takes it only above
//! [`crate::formulation::active_set::AUTO_MIN_CONTACT_NODES`] contact nodes and keeps Lemke on
//! the dense condensed LCP below. The levels of ex33-center are 4² … 32² (quarter plate, up to
//! 289 contact nodes), where the dense route's condensation (n_c sparse solves) and Lemke cost
//! more than the whole active-set solve: its uniform 1 % sequence takes 2.8× the 16² alone
//! instead of 5.0× (docs/accuracy-cost.md). An explicit `solver.lcp` (`"lemke"`, …) keeps it
//! on every level; `solve.reason` says which ran.
//!
//! # What is targeted
//! The quantities of `--estimate-error` (the summary's extremes and contact area, every
//! probe's w, reaction, mx, my) except those without a mesh limit — a moment, or a Mindlin
//! deflection, under a concentrated force; a moment at a re-entrant corner of the plate; the
//! half-space pressure at an edge — which no
//! mesh makes converge: they are reported as excluded, with the reason, and do not stop the
//! run.
//!
//! # Refusal
//! When the next mesh is refused by the memory guard (or fails to solve) before every
//! quantity is met, the run is refused with [`Error::Resource`] naming the quantity with the
//! largest estimated error (or the one not yet in the asymptotic range) and the mesh that
//! would be needed. Nothing is written.

use crate::estimate::{self, ESTIMATED, MESH_INDEPENDENT, NO_MESH_LIMIT};
use crate::named::named_enum;
use crate::report::{ErrorEstimate, QuantityError, RunResult};
use crate::run::Options;
use crate::scene::{FoundationModel, Load, Mesh, Scene, SceneError};
use crate::Error;
use serde::Serialize;
use std::time::Instant;

/// Elements along x of the first uniform mesh of the sequence.
pub const START_CELLS: usize = 4;

/// Levels (from the first) at which a mesh that does not solve restarts the sequence instead of
/// ending it: the coarsest meshes may be too coarse for the scene.
pub const RESTART_LEVELS: usize = 3;

/// A relative error below this is beyond what the certificate's round-off lets one claim.
pub const MIN_TARGET: f64 = 1e-6;

/// Which meshes `--target-error` solves (`--mesh-sequence`, module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Sequence {
    /// graded for concentrated forces or columns off the half-space, else uniform
    #[default]
    Auto,
    /// every size halved per level
    Uniform,
    /// two halvings, then the bands the indicator marks ([`crate::grading`])
    Graded,
}
named_enum!(Sequence { Auto => "auto", Uniform => "uniform", Graded => "graded" });

impl Sequence {
    /// Parses `--mesh-sequence`, or a [`SceneError`] naming the flag.
    pub fn parse(text: &str) -> Result<Sequence, Error> {
        Sequence::from_name(text.trim()).ok_or_else(|| {
            Error::Scene(SceneError::new("--mesh-sequence", text, "one of \"auto\", \"uniform\", \"graded\""))
        })
    }

    /// The sequence `auto` stands for on `scene` (module docs, "Which sequence").
    pub fn resolve(self, scene: &Scene) -> Sequence {
        match self {
            Sequence::Auto => {
                let concentrated = !scene.columns.is_empty()
                    || !scene.piles.is_empty()
                    || scene.loads.iter().any(|l| matches!(l, Load::Point { .. }));
                if concentrated && scene.foundation.model != FoundationModel::HalfSpace {
                    Sequence::Graded
                } else {
                    Sequence::Uniform
                }
            }
            s => s,
        }
    }
}

/// `target_error` of the result JSON: the target, the meshes tried, the chosen one, and per
/// quantity its estimated relative error on it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TargetOut {
    /// the relative target E
    pub target: f64,
    /// the meshes solved, coarsest first: elements along x and y
    pub meshes: Vec<[usize; 2]>,
    /// the chosen mesh (the last of `meshes`)
    pub chosen: [usize; 2],
    /// `uniform` or `graded`: the sequence that ran (module docs)
    pub sequence: String,
    /// the chosen mesh as a scene's `[mesh]` table (with the graded sequence: its `size` and
    /// every `[[mesh.refine]]` band), so that the chosen mesh can be run again
    pub mesh: Mesh,
    /// the wall time of each level's run, s (same order as `meshes`)
    pub seconds: Vec<f64>,
    /// every targeted quantity: its name, value, estimated error, relative error and status
    pub quantities: Vec<TargetQuantity>,
    /// quantities without a mesh limit, with the reason (not targeted)
    pub excluded: Vec<[String; 2]>,
}

/// One targeted quantity on the chosen mesh.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TargetQuantity {
    /// `summary.max_deflection`, `probe.NAME.w`, … (as in `error_estimate`)
    pub name: String,
    /// its value on the chosen mesh
    pub value: f64,
    /// the estimated error: the GCI or the contraction bound (0 when mesh-independent)
    pub error: f64,
    /// `observed` (three meshes, F_s = 1.25), `geometric` (the contraction of four meshes'
    /// differences, F_s = 1.25), `documented` (the finest pair, F_s = 3) or `mesh-independent`
    pub order_source: String,
    /// the error relative to `scale`
    pub relative: f64,
    /// max(|value|, its class scale): what the error is relative to
    pub scale: f64,
}

/// Parses `0.5%` or `0.005` (a fraction) into a relative target, or a [`SceneError`] on
/// `--target-error`.
pub fn parse_target(text: &str) -> Result<f64, Error> {
    let bad = |m: &str| Error::Scene(SceneError::new("--target-error", text, m));
    let t = text.trim();
    let (num, scale) = match t.strip_suffix('%') {
        Some(n) => (n.trim(), 0.01),
        None => (t, 1.0),
    };
    let v: f64 =
        num.parse().map_err(|_| bad("a relative error: a fraction (0.005) or a percentage (0.5%)"))?;
    let v = v * scale;
    if !(v.is_finite() && (MIN_TARGET..1.0).contains(&v)) {
        return Err(bad(&format!("the relative error must lie in [{MIN_TARGET:e}, 1)")));
    }
    Ok(v)
}

/// The scene of level `k` of the uniform sequence (module docs): from 4× the scene's sizes or
/// [`START_CELLS`] elements, halved per level.
fn level_scene(scene: &Scene, k: usize) -> Scene {
    estimate::resized(scene, 4.0 / (1usize << k) as f64, START_CELLS << k)
}

/// Level `k` of the graded sequence before any band: `level_scene` of a `mesh.size` scene, or
/// the scene as a `mesh.size` grid of `START_CELLS · 2^k` sizes along its longer side.
fn graded_base(scene: &Scene, k: usize) -> Scene {
    if scene.mesh.size.is_some() {
        return level_scene(scene, k);
    }
    let b = scene.region().0.bbox();
    let extent = (b[1] - b[0]).max(b[3] - b[2]);
    let mut s = scene.clone();
    s.mesh = Mesh { symmetry: scene.mesh.symmetry, ..Mesh::sized(extent / (START_CELLS << k) as f64) };
    s
}

/// The next graded level after `last` (solved as `fine`, the level before as `coarse`): `last`
/// with the bands [`crate::grading::next_bands`] marks; every size halved when they add no cell.
fn graded_next(last: &Scene, fine: &RunResult, coarse: &RunResult, focus: &[[f64; 2]]) -> Scene {
    let mut s = last.clone();
    let theta = crate::grading::DORFLER_FRACTION;
    s.mesh.refine.extend(crate::grading::next_bands(&fine.grid, &coarse.grid, theta, focus));
    let count = |s: &Scene| {
        let (nx, ny) = crate::model::Layout::count_cells(s);
        nx * ny
    };
    if count(&s) <= count(last) {
        return estimate::resized(last, 0.5, 0);
    }
    s
}

/// The mesh sizes (finest first) the quantity `name` of `levels[0]` is measured by: $1/n_x$ on
/// the uniform sequence (its exact halving per axis), the cells where it sits on the graded
/// one (module docs).
fn sizes(sequence: Sequence, levels: &[&RunResult], meshes: &[[usize; 2]], name: &str) -> Vec<f64> {
    match sequence {
        Sequence::Graded => {
            let at = estimate::location(levels[0], name);
            levels.iter().map(|r| crate::grading::local_size(&r.grid, &at)).collect()
        }
        _ => meshes.iter().map(|m| 1.0 / m[0] as f64).collect(),
    }
}

/// The values of `name` on `runs` (finest first, sizes `h`), each level that did not refine
/// where the quantity sits (the same size as the next coarser level) folded into the finer
/// one: the sizes and values of the refinements it saw.
fn refined_series(h: &[f64], runs: &[&RunResult], name: &str) -> (Vec<f64>, Vec<f64>) {
    let (mut hs, mut fs) = (Vec::new(), Vec::new());
    for (k, r) in runs.iter().enumerate() {
        let Some(v) = estimate::value_of(r, name) else { break };
        if hs.last().is_some_and(|&last: &f64| h[k] <= last * (1.0 + 1e-9)) {
            continue;
        }
        hs.push(h[k]);
        fs.push(v);
    }
    (hs, fs)
}

/// The scale of a quantity's class on a result (module docs).
fn class_scale(r: &RunResult, name: &str) -> f64 {
    let s = &r.summary;
    let field = name.rsplit('.').next().unwrap_or("");
    match field {
        "w" | "max_deflection" | "min_deflection" => s.max_deflection.abs().max(s.min_deflection.abs()),
        "reaction" | "max_reaction" => s.max_reaction.abs(),
        "mx" | "my" => r.probes.values().flat_map(|p| [p.mx.abs(), p.my.abs()]).fold(0.0, f64::max),
        "contact_area" => s.plate_area,
        _ => 0.0,
    }
}

/// What a quantity's error is relative to: max(|f₁|, its class scale) — the governing value
/// of its kind (module docs).
fn scale(q: &QuantityError, r: &RunResult) -> f64 {
    q.values.first().copied().unwrap_or(0.0).abs().max(class_scale(r, &q.name))
}

/// The quantity's relative error, or None when it is not (yet) estimated.
fn relative(q: &QuantityError, r: &RunResult) -> Option<f64> {
    match q.status.as_str() {
        MESH_INDEPENDENT => Some(0.0),
        ESTIMATED => {
            let d = scale(q, r);
            q.error.map(|e| if d > 0.0 { e / d } else { 0.0 })
        }
        _ => None,
    }
}

/// Differences below this fraction of the quantity's scale need not shrink before the two-grid
/// GCI is taken (module docs, "The estimate"): ten times the certificate's tolerances
/// ([`crate::certificate::CERT_COMPLEMENTARITY`]), the solver's noise rather than the mesh's.
pub const NOISE_FLOOR: f64 = 1e-8;

/// Each quantity's estimate on the sequence (module docs, "The estimate"), from its three-mesh
/// estimate `q3`, its two-mesh estimate `q2`, and its values `f` on the last refinements
/// where it sits (sizes `h`, finest first; band of orders `band`): `q3` when the three meshes
/// are in the asymptotic range (or agree, or say why not); else the contraction of the last
/// four values' differences ([`estimate::geometric`]) when they show one; else Roache's
/// two-grid GCI `q2` (F_s = 3, the problem's lowest documented order) unless every difference
/// of the last four values is at least as large as the one before and above `noise` (absolute);
/// else no number.
pub fn combine(
    q3: QuantityError,
    q2: QuantityError,
    h: &[f64],
    f: &[f64],
    band: [f64; 2],
    noise: f64,
) -> QuantityError {
    if q3.status != estimate::NOT_ASYMPTOTIC {
        return q3;
    }
    let tiny = 1e-10 * f.iter().fold(0.0_f64, |a, v| a.max(v.abs())).max(f64::MIN_POSITIVE);
    if let Some(q4) = estimate::geometric(h, f, band, tiny) {
        return QuantityError {
            name: q3.name.clone(),
            note: format!("three meshes: {}; {}", q3.note, q4.note),
            ..q4
        };
    }
    if q2.status != ESTIMATED {
        return q3;
    }
    let d: Vec<f64> = f.windows(2).take(3).map(|w| (w[0] - w[1]).abs()).collect();
    let grows = d.len() >= 2 && d.windows(2).all(|w| w[0] >= w[1]);
    if grows && d.iter().fold(0.0_f64, |a, &x| a.max(x)) > noise {
        return QuantityError {
            note: format!("three meshes: {}; the differences do not shrink: no bound", q3.note),
            ..q3
        };
    }
    QuantityError { note: format!("three meshes: {}; two-grid GCI of the finest pair", q3.note), ..q2 }
}

/// [`combine`] for a quantity given only by its values on a uniform halving sequence (`f`,
/// finest first, on sizes `h`): its three- and two-mesh estimates from [`estimate::estimate`],
/// without the scene's checks for quantities without a mesh limit. `noise` is absolute.
pub fn sequence_estimate(h: &[f64], f: &[f64], band: [f64; 2], noise: f64) -> QuantityError {
    let tiny = 1e-10 * f.iter().fold(0.0_f64, |a, v| a.max(v.abs())).max(f64::MIN_POSITIVE);
    let n3 = f.len().min(3);
    let q3 = estimate::estimate(&h[..n3], &f[..n3], band, tiny);
    let q2 = estimate::estimate(&h[..2.min(f.len())], &f[..2.min(f.len())], band, tiny);
    combine(q3, q2, h, f, band, noise)
}

/// The worst unmet quantity of an estimate, as a sentence (None: every quantity met).
fn unmet(e: &ErrorEstimate, r: &RunResult, target: f64) -> Option<String> {
    let mut worst: Option<(f64, String)> = None;
    for q in e.quantities.iter().filter(|q| q.status != NO_MESH_LIMIT) {
        let (rank, why) = match relative(q, r) {
            Some(rel) if rel <= target => continue,
            Some(rel) => (
                rel,
                format!(
                    "{} has an estimated error of {:.3} % (target {:.3} %)",
                    q.name,
                    100.0 * rel,
                    100.0 * target
                ),
            ),
            None => (f64::INFINITY, format!("{} is {} ({})", q.name, q.status, q.note)),
        };
        if worst.as_ref().is_none_or(|(w, _)| rank > *w) {
            worst = Some((rank, why));
        }
    }
    worst.map(|(_, why)| why)
}

/// [`run_to_target_with`] with the sequence `auto`.
pub fn run_to_target(scene: &Scene, options: &Options, target: f64) -> Result<(RunResult, TargetOut), Error> {
    run_to_target_with(scene, options, target, Sequence::Auto)
}

/// Solves `scene` on a sequence of meshes (uniform halving or graded, module docs) until the
/// estimated error of every targeted quantity is at most `target` (relative), and returns the
/// finest run with its estimate and the [`TargetOut`] record. A scene with cases is refused:
/// choose a combination.
pub fn run_to_target_with(
    scene: &Scene,
    options: &Options,
    target: f64,
    sequence: Sequence,
) -> Result<(RunResult, TargetOut), Error> {
    scene.validate()?;
    let sequence = sequence.resolve(scene);
    if scene.has_cases() {
        return Err(Error::Unsupported(
            "--target-error chooses one mesh for one load set: a scene with [[case]]s is run per \
             combination with --combination NAME"
                .into(),
        ));
    }
    let mut results: Vec<RunResult> = Vec::new();
    let mut meshes: Vec<[usize; 2]> = Vec::new();
    let mut seconds = Vec::new();
    let mut last_unmet = String::from("no quantity estimated yet (three meshes are needed)");
    let mut last: Option<Scene> = None;
    let mut focus: Vec<[f64; 2]> = Vec::new();
    for k in 0.. {
        let n = results.len();
        let s = match (sequence, &last) {
            (Sequence::Graded, Some(l)) if n >= 2 => graded_next(l, &results[n - 1], &results[n - 2], &focus),
            (Sequence::Graded, _) => graded_base(scene, k),
            _ => level_scene(scene, k),
        };
        let (nx, ny) = crate::model::Layout::count_cells(&s);
        let t0 = Instant::now();
        let r = match crate::run::run_with(&s, &Options { quiet: true, sparse_min_contact: 0, ..*options }) {
            Ok(r) => r,
            // a mesh too coarse for the scene (a load too close to a free edge for its elements,
            // an outline's corner off the grid): the sequence starts again from the next one
            Err(e) if k < RESTART_LEVELS && !matches!(e, Error::Resource(_)) => {
                results.clear();
                meshes.clear();
                seconds.clear();
                last = None;
                continue;
            }
            Err(e) => {
                return Err(Error::Resource(format!(
                    "--target-error {:.3} % not reached: {last_unmet} on the {} mesh, and the next \
                     mesh, {nx} × {ny}, was refused: {e}",
                    100.0 * target,
                    meshes.last().map_or("first".to_string(), |m| format!("{} × {}", m[0], m[1]))
                )))
            }
        };
        seconds.push(t0.elapsed().as_secs_f64());
        let mut r = r;
        r.model.nx = Some(nx);
        r.model.ny = Some(ny);
        meshes.push([nx, ny]);
        results.push(r);
        last = Some(s.clone());
        if results.len() < 3 {
            continue;
        }
        let n = results.len();
        let fine = &results[n - 1];
        let coarse = [results[n - 2].clone(), results[n - 3].clone()];
        let levels = [meshes[n - 1], meshes[n - 2], meshes[n - 3]];
        let runs = [fine, &coarse[0], &coarse[1]];
        let h = |name: &str| sizes(sequence, &runs, &levels, name);
        // every level's value of a quantity at its own size, a level that did not refine where
        // it sits folded into the finer one (the graded sequence): the series of differences
        let all: Vec<&RunResult> = results.iter().rev().collect();
        let all_meshes: Vec<[usize; 2]> = meshes.iter().rev().copied().collect();
        let three = estimate::estimate_sized(&s, fine, &coarse, &levels, &h, "");
        let two = estimate::estimate_sized(&s, fine, &coarse[..1], &levels[..2], &h, "");
        let quantities = three
            .quantities
            .into_iter()
            .zip(two.quantities)
            .map(|(q3, q2)| {
                let (hs, fs) = refined_series(&sizes(sequence, &all, &all_meshes, &q3.name), &all, &q3.name);
                let band = estimate::order_band(&s, q3.name.rsplit('.').next().unwrap_or(""));
                let noise = NOISE_FLOOR * scale(&q3, fine);
                combine(q3, q2, &hs, &fs, band, noise)
            })
            .collect();
        let e = ErrorEstimate { meshes: three.meshes, quantities };
        match unmet(&e, fine, target) {
            Some(why) => {
                last_unmet = why;
                focus = e
                    .quantities
                    .iter()
                    .filter(|q| q.status != NO_MESH_LIMIT)
                    .flat_map(|q| estimate::location(fine, &q.name))
                    .collect();
            }
            None => {
                let mut fine = results.pop().expect("the finest run");
                let quantities = e
                    .quantities
                    .iter()
                    .filter(|q| q.status != NO_MESH_LIMIT)
                    .map(|q| TargetQuantity {
                        name: q.name.clone(),
                        value: q.values[0],
                        error: q.error.unwrap_or(0.0),
                        order_source: q.order_source.clone(),
                        relative: relative(q, &fine).unwrap_or(0.0),
                        scale: scale(q, &fine),
                    })
                    .collect();
                let excluded = e
                    .quantities
                    .iter()
                    .filter(|q| q.status == NO_MESH_LIMIT)
                    .map(|q| [q.name.clone(), q.note.clone()])
                    .collect();
                fine.error_estimate = Some(e);
                let out = TargetOut {
                    target,
                    chosen: [nx, ny],
                    sequence: sequence.to_string(),
                    mesh: s.mesh.clone(),
                    meshes,
                    seconds,
                    quantities,
                    excluded,
                };
                return Ok((fine, out));
            }
        }
    }
    unreachable!("the loop returns")
}
