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
//! $$ \frac{\mathrm{GCI}}{\max(|f_1|,\ s)} \le E, $$
//!
//! (the three meshes' GCI when they are in the asymptotic range, $F_s = 1.25$; otherwise
//! Roache's two-grid GCI of the finest pair, $F_s = 3$ with the problem's lowest documented
//! order $p_{lo}$ — the slowest convergence it allows, so a bound that holds outside the
//! asymptotic range too), $f_1$ its value there and $s$ the scale of its class (the largest |deflection| for
//! deflections, the largest reaction for reactions, the largest probe moment for moments, the
//! plate's area for the contact area), or **mesh-independent**; otherwise the mesh is refined
//! again. The error is measured in units of the governing value of its kind: a moment at a
//! free corner, zero in the limit, is not asked for digits the largest moment does not have.
//!
//! # What is targeted
//! The quantities of `--estimate-error` (the summary's extremes and contact area, every
//! probe's w, reaction, mx, my) except those without a mesh limit — a moment, or a Mindlin
//! deflection, under a concentrated force; the half-space pressure at an edge — which no
//! mesh makes converge: they are reported as excluded, with the reason, and do not stop the
//! run.
//!
//! # Refusal
//! When the next mesh is refused by the memory guard (or fails to solve) before every
//! quantity is met, the run is refused with [`Error::Resource`] naming the quantity with the
//! largest estimated error (or the one not yet in the asymptotic range) and the mesh that
//! would be needed. Nothing is written.

use crate::estimate::{self, ESTIMATED, MESH_INDEPENDENT, NO_MESH_LIMIT};
use crate::report::{ErrorEstimate, QuantityError, RunResult};
use crate::run::Options;
use crate::scene::{Scene, SceneError};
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
    /// the GCI (0 when mesh-independent)
    pub error: f64,
    /// `observed` (three meshes, F_s = 1.25), `documented` (the finest pair, F_s = 3) or
    /// `mesh-independent`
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

/// The scene of level `k` of the sequence (module docs): from 4× the scene's sizes or
/// [`START_CELLS`] elements, halved per level.
fn level_scene(scene: &Scene, k: usize) -> Scene {
    estimate::resized(scene, 4.0 / (1usize << k) as f64, START_CELLS << k)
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

/// Each quantity's estimate from three meshes when they are in the asymptotic range (or agree),
/// else Roache's two-grid GCI of the finest pair (F_s = 3, the problem's lowest documented
/// order: a bound that assumes the slowest convergence the problem allows).
fn merged(three: ErrorEstimate, two: ErrorEstimate) -> ErrorEstimate {
    let quantities = three
        .quantities
        .into_iter()
        .zip(two.quantities)
        .map(|(q3, q2)| {
            if q3.status == estimate::NOT_ASYMPTOTIC && q2.status == ESTIMATED {
                QuantityError {
                    note: format!("three meshes: {}; two-grid GCI of the finest pair", q3.note),
                    ..q2
                }
            } else {
                q3
            }
        })
        .collect();
    ErrorEstimate { meshes: three.meshes, quantities }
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

/// Solves `scene` on meshes of halving size until the estimated error of every targeted
/// quantity is at most `target` (relative), and returns the finest run with its estimate and
/// the [`TargetOut`] record (module docs). A scene with cases is refused: choose a combination.
pub fn run_to_target(scene: &Scene, options: &Options, target: f64) -> Result<(RunResult, TargetOut), Error> {
    scene.validate()?;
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
    for k in 0.. {
        let s = level_scene(scene, k);
        let (nx, ny) = crate::model::Layout::count_cells(&s);
        let t0 = Instant::now();
        let r = match crate::run::run_with(&s, &Options { quiet: true, ..*options }) {
            Ok(r) => r,
            // a mesh too coarse for the scene (a load too close to a free edge for its elements,
            // an outline's corner off the grid): the sequence starts again from the next one
            Err(e) if k < RESTART_LEVELS && !matches!(e, Error::Resource(_)) => {
                results.clear();
                meshes.clear();
                seconds.clear();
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
        if results.len() < 3 {
            continue;
        }
        let n = results.len();
        let fine = &results[n - 1];
        let coarse = [results[n - 2].clone(), results[n - 3].clone()];
        let levels = [meshes[n - 1], meshes[n - 2], meshes[n - 3]];
        let e = merged(
            estimate::estimate_from(&s, fine, &coarse, &levels, ""),
            estimate::estimate_from(&s, fine, &coarse[..1], &levels[..2], ""),
        );
        match unmet(&e, fine, target) {
            Some(why) => last_unmet = why,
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
                let out = TargetOut { target, chosen: [nx, ny], meshes, seconds, quantities, excluded };
                return Ok((fine, out));
            }
        }
    }
    unreachable!("the loop returns")
}
