//! What accuracy costs: one scene solved on a ladder of meshes, by each requested LCP
//! formulation and solver, with the cost of every stage and the error of the quantities of
//! interest against a reference.
//!
//! [`run()`] takes a [`Scene`] and [`StudyOptions`] and returns a [`StudyReport`]; the report
//! renders as Markdown ([`StudyReport::markdown`]), CSV ([`StudyReport::csv`]) and two SVG
//! figures ([`StudyReport::frontier_svg`]: error against time, the accuracy–cost frontier;
//! [`StudyReport::convergence_svg`]: error against mesh). `tensionless study` is a thin layer
//! over it; [`write_files`] writes everything into a directory atomically.
//!
//! # Meshes
//!
//! For each `n` of [`StudyOptions::meshes`] the scene is solved with `mesh.nx = n` and
//! `mesh.ny = max(1, round(n · ny₀ / nx₀))`, where `nx₀ × ny₀` is the scene's own mesh: the
//! element aspect ratio of the scene is kept (for the paper's 20 × 1 strip of §3.1 the strip
//! stays one element wide up to n = 29). When the scene asks for an explicit mirror symmetry
//! the count along the mirrored axis is rounded up to an even number. `mesh.symmetry = "auto"`
//! halves only even counts, so even `n` let a symmetric scene use its smallest part.
//!
//! # Costs
//!
//! Per run, from [`crate::run::Analysis`] and [`crate::formulation::Outcome`] (wall clock):
//!
//! | column | what |
//! |---|---|
//! | assemble | model (mesh, DOFs, rigid modes) and assembly of K, R, A, T |
//! | build | building the LCP: formulation 1 fills the dense M; 2 factorizes K and condenses, P = A K⁻¹ Aᵀ + T; 3 condenses with the factor of the bilateral system |
//! | lcp | the LCP solver |
//! | other | total − assemble − build − lcp: the bilateral factorization and solve, the recovery of the plate fields, the active-set polish and the physical certificate |
//! | post | [`crate::run::report`]: probes, profiles, vertex grid, contact area and boundary |
//!
//! Each column is the median over [`StudyOptions::repeats`] runs (a run slower than
//! [`StudyOptions::repeat_limit_seconds`] is timed once). Timings are measurements, never
//! specifications.
//!
//! # Quantities of interest and their references
//!
//! For every probe of the scene: `NAME.w`, `NAME.reaction` (with a foundation) and `NAME.mx`;
//! and the summary values `max_deflection` and `contact_area` (tensionless contact only).
//!
//! * **Navier** — a rectangle simply supported on all four edges under uniform pressure only,
//!   on no foundation or a Winkler foundation that is bilateral (or tensionless with a Navier
//!   deflection that is nowhere negative, so that the bilateral solution is the tensionless
//!   one): the double series of [`crate::analytical::navier`] (with the shear term for a
//!   Mindlin plate) is the exact reference; reaction = k·w; `max_deflection` is the series'
//!   maximum on a 41 × 41 grid; the contact area is the whole plate.
//! * **Richardson** — otherwise, from the three finest meshes that solved ($h = 1/n$): the
//!   observed order $p$ solves $(f_1 - f_2)/(f_2 - f_3) = (h_1^p - h_2^p)/(h_2^p - h_3^p)$ and
//!   $f_\infty = f_3 + (f_3 - f_2)\,h_3^p/(h_2^p - h_3^p)$ ([`richardson`]). With two meshes
//!   only, $p = 2$ is assumed. No reference is taken (and no error reported) when the
//!   differences change sign (not yet asymptotic), or when $p < 0.5$ (the quantity converges
//!   too slowly to extrapolate, or diverges: e.g. the moment under a point load, which is
//!   logarithmically singular); a quantity whose three values agree to 1e-10 of its scale is
//!   mesh-independent and its finest value is the reference.
//!
//! All formulations solve the same discrete problem (they agree to round-off), so each mesh's
//! values come from the first run at that mesh that solved.
//!
//! Errors are relative: $|f - f_{\rm ref}| / \max(|f_{\rm ref}|, s)$ with the floor $s$ the
//! scale of the field on the finest mesh (w: max |w| over the vertex grid; reaction: max
//! reaction; mx: max |mx| over the vertex grid; contact area: 10⁻³ of the plate area), so a
//! quantity that vanishes (a lifted probe's reaction) is measured against its field. The
//! **max error** of a run is the largest error over the quantities that have a reference: the
//! frontier plots it against the total time.
//!
//! Combinations the engine refuses — formulation 1 above [`crate::formulation::f1::MAX_ORDER`],
//! the memory guard, a solver that does not solve this LCP class — become rows with a note, not
//! failures. [`run()`] fails only when the scene is invalid, or when no run solved at all (then
//! with the first run's error, e.g. [`Error::IllPosed`]).

use crate::analytical::beam_winkler::{brent, BeamSolution, TensionlessBeam};
use crate::analytical::navier::NavierPlate;
use crate::formulation::f1;
use crate::model::Model;
use crate::post::Solved;
use crate::report::svg::{Axis, Figure, LegendPos, Mark, Panel, Series};
use crate::report::RunResult;
use crate::run::{self, Analysis};
use crate::scene::{
    Contact, Edge, FormulationChoice, FoundationModel, LcpChoice, Load, Scene, SupportKind, Theory,
};
use crate::Error;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What to study.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyOptions {
    /// elements along x (`mesh.nx`) of each mesh; `ny` follows the scene's ratio (module docs)
    pub meshes: Vec<usize>,
    /// formulations to compare (1, 2, 3 or auto)
    pub formulations: Vec<FormulationChoice>,
    /// LCP solvers to compare
    pub solvers: Vec<LcpChoice>,
    /// runs per combination; each stage's time is the median (≥ 1)
    pub repeats: usize,
    /// a run slower than this is not repeated (seconds)
    pub repeat_limit_seconds: f64,
    /// a combination is skipped on a mesh where its predicted time exceeds this (seconds): the
    /// LCP time on the previous mesh times the fourth power of the ratio of LCP orders (a dense
    /// pivot costs O(order²) and the pivots grow with the order; measured on formulation 1 of
    /// ex33 and ex32, the growth is close to the fourth power), plus the rest of that run's
    /// time times the square of the ratio (the dense condensed matrix)
    pub time_limit_seconds: f64,
    /// the engine's memory budget in bytes ([`crate::resources::default_budget`])
    pub memory_budget: u64,
    /// print one progress line per run on stderr
    pub progress: bool,
}

impl Default for StudyOptions {
    /// Meshes 4, 8, 16, 32, 64; formulations 1, 2, 3; Lemke and BPP; 3 repeats (10 s limit), 20 s
    /// predicted-time limit;
    /// the default memory budget; no progress output.
    fn default() -> Self {
        StudyOptions {
            meshes: vec![4, 8, 16, 32, 64],
            formulations: vec![FormulationChoice::F1, FormulationChoice::F2, FormulationChoice::F3],
            solvers: vec![LcpChoice::Lemke, LcpChoice::Bpp],
            repeats: 3,
            repeat_limit_seconds: 10.0,
            time_limit_seconds: 20.0,
            memory_budget: crate::resources::default_budget(),
            progress: false,
        }
    }
}

/// Wall-clock seconds of the stages of one run (medians over the repeats; see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StageTimes {
    /// model and assembly
    pub assemble: f64,
    /// building the LCP (0 without LCP)
    pub build: f64,
    /// the LCP solver (0 without LCP)
    pub lcp: f64,
    /// bilateral solve, recovery, polish, certificate
    pub other: f64,
    /// post-processing ([`crate::run::report`])
    pub post: f64,
    /// analysis plus post-processing
    pub total: f64,
}

/// One row of the study: a mesh, a formulation and a solver.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyRow {
    /// the mesh parameter n (`mesh.nx`)
    pub n: usize,
    /// elements along x and y over the full plate
    pub nx: usize,
    /// elements along y over the full plate
    pub ny: usize,
    /// the formulation asked for
    pub formulation: FormulationChoice,
    /// the solver asked for
    pub solver: LcpChoice,
    /// `None` when the run did not solve (see `note`)
    pub solved: Option<SolvedRun>,
    /// why the run was skipped or failed, or remarks (fallbacks, LCP skipped)
    pub note: String,
}

/// What a solved run measured.
#[derive(Debug, Clone, PartialEq)]
pub struct SolvedRun {
    /// the symmetric part modelled ("none", "x", "y", "xy")
    pub symmetry: String,
    /// free DOFs of the modelled part
    pub dofs: usize,
    /// contact nodes of the modelled part
    pub contact_nodes: usize,
    /// the formulation used (`None`: no LCP was needed)
    pub formulation: Option<u8>,
    /// the solver that produced the LCP solution ("none" without LCP)
    pub solver: String,
    /// LCP order (0 without LCP)
    pub lcp_order: usize,
    /// Lemke pivots or BPP iterations (0 without LCP)
    pub pivots: usize,
    /// stage times
    pub times: StageTimes,
    /// how many runs were timed
    pub repeats: usize,
    /// the value of each quantity of interest ([`StudyReport::quantities`] order)
    pub values: Vec<f64>,
    /// the relative error of each quantity (None: no reference)
    pub errors: Vec<Option<f64>>,
    /// the physical certificate, relative (src/run.rs)
    pub certificate: crate::report::CertificateOut,
}

impl SolvedRun {
    /// The largest error over the quantities that have a reference.
    pub fn max_error(&self) -> Option<f64> {
        self.errors.iter().flatten().copied().fold(None, |m: Option<f64>, e| Some(m.map_or(e, |m| m.max(e))))
    }
}

/// Where a quantity's reference comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum Reference {
    /// the Navier double series (exact)
    Navier,
    /// the exact Timoshenko (Mindlin) or Euler–Bernoulli (Kirchhoff) beam on a tensionless,
    /// bilateral or no Winkler foundation ([`crate::analytical::beam_winkler`])
    Beam,
    /// Richardson extrapolation from these meshes with this order (`observed`: from three
    /// meshes; otherwise assumed)
    Richardson {
        /// mesh parameters n used
        meshes: Vec<usize>,
        /// the order p
        order: f64,
        /// whether p was observed (three meshes) or assumed (two)
        observed: bool,
    },
    /// the values agree to round-off on the finest meshes: the finest is the reference
    MeshIndependent,
    /// no reference; the reason
    None(String),
}

/// A quantity of interest.
#[derive(Debug, Clone, PartialEq)]
pub struct Quantity {
    /// `PROBE.w`, `PROBE.reaction`, `PROBE.mx`, `max_deflection` or `contact_area`
    pub name: String,
    /// the reference value (None when there is none)
    pub reference: Option<f64>,
    /// where it comes from
    pub source: Reference,
    /// the floor of the relative error (module docs)
    pub scale: f64,
    /// the order of convergence observed from the errors of the two finest meshes, when the
    /// reference is independent of them (an exact reference: Navier or the beam)
    pub observed_order: Option<f64>,
}

/// The result of a study.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyReport {
    /// the scene's title
    pub title: String,
    /// one line describing the scene (theory, foundation, contact, loads)
    pub scene: String,
    /// how ny follows n
    pub mesh_rule: String,
    /// runs per combination
    pub repeats: usize,
    /// the quantities of interest
    pub quantities: Vec<Quantity>,
    /// the runs, by mesh, then formulation, then solver
    pub rows: Vec<StudyRow>,
    /// remarks on the whole study
    pub notes: Vec<String>,
}

/// The mesh (nx, ny) of a study's mesh parameter `n` for a scene (module docs).
pub fn mesh_for(scene: &Scene, n: usize) -> (usize, usize) {
    let (nx0, ny0) = (scene.mesh.nx.max(1), scene.mesh.ny.max(1));
    let mut ny = ((n as f64) * ny0 as f64 / nx0 as f64).round().max(1.0) as usize;
    let mut nx = n.max(1);
    if scene.mesh.symmetry.mirrors_y() && ny % 2 == 1 {
        ny += 1;
    }
    if scene.mesh.symmetry.mirrors_x() && nx % 2 == 1 {
        nx += 1;
    }
    (nx, ny)
}

/// Richardson extrapolation of values `f` on mesh sizes `h` (coarse to fine, the last two or
/// three used): `Some((f_inf, order, observed))`, or `Err(reason)` when the values are not in
/// the asymptotic range (module docs). `tiny` is the absolute size below which two values are
/// taken as equal.
pub fn richardson(h: &[f64], f: &[f64], tiny: f64) -> Result<(f64, f64, bool), String> {
    let k = h.len().min(f.len());
    if k < 2 {
        return Err("fewer than two meshes solved".into());
    }
    if k == 2 {
        let (h1, h2, f1, f2) = (h[0], h[1], f[0], f[1]);
        if (f1 - f2).abs() <= tiny {
            return Ok((f2, f64::INFINITY, false));
        }
        let p = 2.0;
        let c = h2.powf(p) / (h1.powf(p) - h2.powf(p));
        return Ok((f2 + (f2 - f1) * c, p, false));
    }
    let (h1, h2, h3) = (h[k - 3], h[k - 2], h[k - 1]);
    let (f1, f2, f3) = (f[k - 3], f[k - 2], f[k - 1]);
    let (e12, e23) = (f1 - f2, f2 - f3);
    if e12.abs() <= tiny && e23.abs() <= tiny {
        return Ok((f3, f64::INFINITY, true));
    }
    if e12 * e23 <= 0.0 {
        return Err(format!(
            "the differences between the three finest meshes change sign ({e12:.3e}, {e23:.3e}): not asymptotic yet"
        ));
    }
    let rho = e12 / e23;
    let g = |p: f64| (h1.powf(p) - h2.powf(p)) / (h2.powf(p) - h3.powf(p));
    // g increases with p; bracket the root in [-8, 16]
    let (mut lo, mut hi) = (-8.0_f64, 16.0_f64);
    if rho <= g(lo) || rho >= g(hi) {
        return Err(format!("the ratio of successive differences {rho:.3e} gives no order in [−8, 16]"));
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid) < rho {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let p = 0.5 * (lo + hi);
    if p < 0.5 {
        return Err(format!(
            "observed order {p:.2} < 0.5: converges too slowly to extrapolate, or diverges (a singular quantity?)"
        ));
    }
    let c = h3.powf(p) / (h2.powf(p) - h3.powf(p));
    Ok((f3 + (f3 - f2) * c, p, true))
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    let n = v.len();
    if n == 0 {
        0.0
    } else if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// The quantity names of a scene, in report order; `lift_off`: the scene is a beam with one
/// lift-off point (the quantity `lift_off.x`).
fn quantity_names(scene: &Scene, lift_off: bool) -> Vec<String> {
    let with_foundation = scene.foundation.model != FoundationModel::None;
    let mut names = Vec::new();
    for p in &scene.probes {
        names.push(format!("{}.w", p.name));
        if with_foundation {
            names.push(format!("{}.reaction", p.name));
        }
        names.push(format!("{}.mx", p.name));
    }
    names.push("max_deflection".into());
    if with_foundation && scene.foundation.contact == Contact::Tensionless {
        names.push("contact_area".into());
    }
    if lift_off {
        names.push("lift_off.x".into());
    }
    names
}

fn quantity_values(scene: &Scene, a: &Analysis, r: &RunResult, lift_off: bool) -> Vec<f64> {
    let with_foundation = scene.foundation.model != FoundationModel::None;
    let mut v = Vec::new();
    for p in &scene.probes {
        let o = &r.probes[&p.name];
        v.push(o.w);
        if with_foundation {
            v.push(o.reaction);
        }
        v.push(o.mx);
    }
    v.push(r.summary.max_deflection);
    if with_foundation && scene.foundation.contact == Contact::Tensionless {
        v.push(r.summary.contact_area);
    }
    if lift_off {
        v.push(fem_lift_off(scene, a));
    }
    v
}

/// The lift-off point of a beam-like FEM solution: the first sign change of the deflection
/// w_h(x, 0) along the axis (element interpolation, four samples per element, then Brent's
/// method), NaN when w keeps its sign.
fn fem_lift_off(scene: &Scene, a: &Analysis) -> f64 {
    let s = Solved::new(&a.model, &a.system, &a.fields, true);
    let lx = scene.plate.lx;
    let m = 4 * scene.mesh.nx.max(1);
    let xs: Vec<f64> = (1..m).map(|i| -lx / 2.0 + lx * i as f64 / m as f64).collect();
    let w = |x: f64| s.at(x, 0.0).w;
    let ws: Vec<f64> = xs.iter().map(|&x| w(x)).collect();
    for i in 0..xs.len().saturating_sub(1) {
        if ws[i] == 0.0 {
            return xs[i];
        }
        if ws[i].signum() != ws[i + 1].signum() {
            return brent(w, xs[i], xs[i + 1], 1e-14 * lx, 200).unwrap_or(f64::NAN);
        }
    }
    f64::NAN
}

/// Floors of the relative errors, from the finest run (module docs).
fn quantity_scales(scene: &Scene, names: &[String], r: &RunResult) -> Vec<f64> {
    let amax = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let w = amax(&r.grid.w).max(r.summary.max_deflection.abs());
    let reac = r.summary.max_reaction.abs();
    let mx = amax(&r.grid.mx);
    let area = 1e-3 * scene.plate.lx * scene.plate.ly;
    let contact_length = r.summary.contact_area / scene.plate.ly;
    names
        .iter()
        .map(|n| {
            let s = if n.ends_with(".w") || n == "max_deflection" {
                w
            } else if n.ends_with(".reaction") {
                reac
            } else if n.ends_with(".mx") {
                mx
            } else if n == "lift_off.x" {
                if contact_length > 0.0 {
                    contact_length
                } else {
                    scene.plate.lx / 2.0
                }
            } else {
                area
            };
            if s > 0.0 {
                s
            } else {
                f64::MIN_POSITIVE
            }
        })
        .collect()
}

/// The exact beam solution of a scene that is a beam (module docs): a rectangle with ν = 0,
/// simply supported on its x-edges only, free along y, loaded by edge moments on the x-edges
/// only, on no foundation or a Winkler one. With ν = 0 such a plate bends cylindrically and is
/// exactly an Euler–Bernoulli (Kirchhoff) or Timoshenko (Mindlin, S = κ G t b) beam with
/// EI = D b, k = K b, end moments m b.
pub fn beam_reference(scene: &Scene) -> Option<BeamSolution> {
    let p = &scene.plate;
    if p.poisson != 0.0 {
        return None;
    }
    let has = |e: Edge| scene.supports.iter().any(|s| s.edge == e && s.kind == SupportKind::Simple);
    if scene.supports.len() != 2 || !has(Edge::XMinus) || !has(Edge::XPlus) {
        return None;
    }
    let (mut ml, mut mr) = (0.0, 0.0);
    for l in &scene.loads {
        match l {
            Load::EdgeMoment { edge: Edge::XMinus, moment } => ml += moment,
            Load::EdgeMoment { edge: Edge::XPlus, moment } => mr += moment,
            _ => return None,
        }
    }
    let b = p.ly;
    let k = match scene.foundation.model {
        FoundationModel::None => 0.0,
        FoundationModel::Winkler => scene.foundation.modulus * b,
        FoundationModel::HalfSpace => return None,
    };
    let ei = p.flexural_rigidity() * b;
    let mut beam = TensionlessBeam::euler_bernoulli(p.lx, ei, k, ml * b, mr * b);
    if p.theory == Theory::Mindlin {
        let s = p.shear_factor * p.young / (2.0 * (1.0 + p.poisson)) * p.thickness * b;
        // the closed form covers the oscillatory case only (beam_winkler::wavenumbers)
        if k > 0.0 && k / (2.0 * s) >= (k / ei).sqrt() {
            return None;
        }
        beam = beam.with_shear(s);
    }
    match (scene.foundation.model, scene.foundation.contact) {
        (FoundationModel::None, _) => Some(beam.no_foundation()),
        (_, Contact::Bilateral) => Some(beam.bilateral()),
        _ => beam.solve().ok(),
    }
}

/// The beam's reference values of the quantities.
fn beam_values(scene: &Scene, sol: &BeamSolution, lift_off: bool) -> Vec<f64> {
    let with_foundation = scene.foundation.model != FoundationModel::None;
    let b = scene.plate.ly;
    let lx = scene.plate.lx;
    let mut v = Vec::new();
    for pr in &scene.probes {
        v.push(sol.w(pr.x));
        if with_foundation {
            v.push(sol.reaction(pr.x) / b);
        }
        v.push(sol.moment(pr.x) / b);
    }
    // the maximum deflection: a fine sample, then a parabola through the best three
    let m = 20_000;
    let xs: Vec<f64> = (0..=m).map(|i| -lx / 2.0 + lx * i as f64 / m as f64).collect();
    let ws: Vec<f64> = xs.iter().map(|&x| sol.w(x)).collect();
    let (i, _) =
        ws.iter().enumerate().fold((0, f64::NEG_INFINITY), |b, (i, &w)| if w > b.1 { (i, w) } else { b });
    let mut wmax = ws[i];
    if i > 0 && i < m {
        let (a, c) = (ws[i - 1], ws[i + 1]);
        let den = a - 2.0 * ws[i] + c;
        if den < 0.0 {
            let t = 0.5 * (a - c) / den;
            wmax = wmax.max(sol.w(xs[i] + t * lx / m as f64));
        }
    }
    v.push(wmax);
    if with_foundation && scene.foundation.contact == Contact::Tensionless {
        v.push(sol.zones.iter().filter(|z| z.contact).map(|z| (z.b - z.a) * b).sum());
    }
    if lift_off {
        v.push(sol.lift_off_points()[0]);
    }
    v
}

/// The Navier reference values of the quantities, when the scene is one the series solves.
fn navier_reference(scene: &Scene) -> Option<Vec<f64>> {
    let all_simple = [Edge::XMinus, Edge::XPlus, Edge::YMinus, Edge::YPlus]
        .iter()
        .all(|e| scene.supports.iter().any(|s| s.edge == *e && s.kind == SupportKind::Simple));
    if !all_simple || scene.supports.len() != 4 {
        return None;
    }
    let mut q = 0.0;
    for l in &scene.loads {
        match l {
            Load::Uniform { pressure } => q += pressure,
            _ => return None,
        }
    }
    let k = match scene.foundation.model {
        FoundationModel::None => 0.0,
        FoundationModel::Winkler => scene.foundation.modulus,
        FoundationModel::HalfSpace => return None,
    };
    let p = &scene.plate;
    let shear = match p.theory {
        Theory::Kirchhoff => f64::INFINITY,
        Theory::Mindlin => p.shear_factor * p.young / (2.0 * (1.0 + p.poisson)) * p.thickness,
    };
    let np = NavierPlate { a: p.lx, b: p.ly, d: p.flexural_rigidity(), poisson: p.poisson, k, q, shear };
    // the maximum of w over a grid through the centre; for a tensionless foundation the series
    // is the tensionless solution only where it is nowhere negative
    let mut wmax = f64::NEG_INFINITY;
    let mut wmin = f64::INFINITY;
    for j in 0..=40 {
        for i in 0..=40 {
            let x = -p.lx / 2.0 + p.lx * i as f64 / 40.0;
            let y = -p.ly / 2.0 + p.ly * j as f64 / 40.0;
            let w = np.at(x, y, 201).w;
            wmax = wmax.max(w);
            wmin = wmin.min(w);
        }
    }
    let tensionless = k > 0.0 && scene.foundation.contact == Contact::Tensionless;
    if tensionless && wmin < -1e-12 * wmax.abs() {
        return None;
    }
    let mut v = Vec::new();
    for pr in &scene.probes {
        let c = np.at(pr.x, pr.y, 2001);
        v.push(c.w);
        if k > 0.0 {
            v.push(k * c.w);
        }
        v.push(c.mx);
    }
    v.push(np.at(0.0, 0.0, 2001).w.max(wmax));
    if tensionless {
        v.push(p.lx * p.ly);
    }
    Some(v)
}

/// One sentence describing the scene.
fn describe(scene: &Scene) -> String {
    let p = &scene.plate;
    let f = &scene.foundation;
    let found = match f.model {
        FoundationModel::None => "no foundation".to_string(),
        FoundationModel::Winkler => {
            let kbar = f.modulus * (p.lx.max(p.ly) / 2.0).powi(4) / p.flexural_rigidity();
            format!(
                "{} Winkler foundation k = {} (k a⁴/D = {:.4} with a = half the longer side), {} interpolation",
                f.contact,
                crate::report::svg::format_number(f.modulus, 6),
                kbar,
                f.interpolation
            )
        }
        FoundationModel::HalfSpace => format!("{} half-space", f.contact),
    };
    let supports = if scene.supports.is_empty() {
        "free edges".to_string()
    } else {
        scene.supports.iter().map(|s| format!("{} {}", s.edge, s.kind)).collect::<Vec<_>>().join(", ")
    };
    let loads: Vec<String> = scene
        .loads
        .iter()
        .map(|l| match l {
            Load::Point { x, y, force } => format!("point {force} at ({x}, {y})"),
            Load::Uniform { pressure } => format!("uniform {pressure}"),
            Load::Patch { x, y, pressure } => format!("patch {pressure} on {x:?} × {y:?}"),
            Load::EdgeMoment { edge, moment } => format!("edge moment {moment} on {edge}"),
        })
        .collect();
    format!(
        "{} plate {} × {}, t = {}, E = {}, ν = {}; {}; {}; loads: {}",
        p.theory,
        p.lx,
        p.ly,
        p.thickness,
        crate::report::svg::format_number(p.young, 6),
        p.poisson,
        supports,
        found,
        loads.join(", ")
    )
}

fn formulation_label(f: FormulationChoice) -> String {
    match f.number() {
        Some(n) => format!("F{n}"),
        None => "auto".into(),
    }
}

/// One timed run: analysis and report.
fn timed(scene: &Scene, options: &run::Options) -> Result<(Analysis, RunResult, f64), Error> {
    let a = run::analyse_with(scene, options)?;
    let t1 = Instant::now();
    let r = run::report(scene, &a);
    let post = t1.elapsed().as_secs_f64();
    Ok((a, r, post))
}

/// The LCP order each formulation would build on a model (F2 borders P with two columns per
/// rigid-body mode; auto picks F2 for a positive definite K, else F3).
fn predicted_order(model: &Model, f: FormulationChoice) -> usize {
    let nc = model.contact_nodes.len();
    let m = model.rigid_modes.len();
    match f {
        FormulationChoice::F1 => 2 * model.n_free + nc,
        FormulationChoice::F2 => nc + 2 * m,
        FormulationChoice::F3 | FormulationChoice::Auto => nc,
    }
}

/// The progress indicator on stderr: an in-place bar on a terminal, one line per run otherwise.
struct Progress {
    on: bool,
    tty: bool,
    total: usize,
}

impl Progress {
    fn new(on: bool, total: usize) -> Self {
        use std::io::IsTerminal;
        Progress { on, tty: on && std::io::stderr().is_terminal(), total }
    }

    fn bar(&self, k: usize) -> String {
        let width = 20;
        let full = (k * width).checked_div(self.total).unwrap_or(width);
        format!("[{}{}] {k}/{}", "#".repeat(full), ".".repeat(width - full), self.total)
    }

    /// Run `k` (1-based) starts.
    fn start(&self, k: usize, what: &str) {
        if self.tty {
            use std::io::Write;
            eprint!("\r\x1b[2K{} {what} …", self.bar(k - 1));
            let _ = std::io::stderr().flush();
        }
    }

    /// Run `k` ended with `result`.
    fn done(&self, k: usize, what: &str, result: &str) {
        if self.tty {
            use std::io::Write;
            let mut line = format!("{} {what}: {result}", self.bar(k));
            if line.chars().count() > 150 {
                line = line.chars().take(149).collect::<String>() + "…";
            }
            eprint!("\r\x1b[2K{line}");
            let _ = std::io::stderr().flush();
        } else if self.on {
            eprintln!("[{k}/{}] {what}: {result}", self.total);
        }
    }

    fn finish(&self) {
        if self.tty {
            eprintln!();
        }
    }
}

/// Run the study (module docs). Fails only for an invalid scene or options, or when no run
/// solved.
pub fn run(scene: &Scene, options: &StudyOptions) -> Result<StudyReport, Error> {
    scene.validate()?;
    // the analytic references read the loads: the self-weight is one of them
    let scene = &scene.self_weight_as_load();
    let bad = |what: &str| {
        Err(Error::Scene(crate::scene::SceneError::new("study", "", format!("study options: {what}"))))
    };
    if options.meshes.is_empty() || options.meshes.contains(&0) {
        return bad("--meshes needs at least one positive element count");
    }
    if options.formulations.is_empty() || options.solvers.is_empty() {
        return bad("at least one formulation and one solver are needed");
    }
    let mut meshes = options.meshes.clone();
    meshes.sort_unstable();
    meshes.dedup();
    let beam = beam_reference(scene);
    let lift_off = beam.as_ref().is_some_and(|b| b.lift_off_points().len() == 1);
    let names = quantity_names(scene, lift_off);
    let run_options = run::Options { memory_budget: options.memory_budget };
    let combos: Vec<(FormulationChoice, LcpChoice)> =
        options.formulations.iter().flat_map(|&f| options.solvers.iter().map(move |&s| (f, s))).collect();
    let total = meshes.len() * combos.len();
    let progress = Progress::new(options.progress, total);
    let mut rows = Vec::new();
    let mut notes = Vec::new();
    let mut first_error: Option<Error> = None;
    // per mesh: the values of the first solved run, and its result (for scales)
    let mut per_mesh: Vec<(usize, Vec<f64>, RunResult)> = Vec::new();
    let mut k = 0;
    // per combination: (LCP order, total seconds) of its last solved run
    let mut last: Vec<Option<(usize, f64, f64)>> = vec![None; combos.len()];
    for &n in &meshes {
        let (nx, ny) = mesh_for(scene, n);
        let mut s = scene.clone();
        s.mesh.nx = nx;
        s.mesh.ny = ny;
        let mut no_lcp = false;
        let model = Model::new(&s);
        for (ci, &(f, solver)) in combos.iter().enumerate() {
            k += 1;
            let mut row = StudyRow { n, nx, ny, formulation: f, solver, solved: None, note: String::new() };
            let what = format!("n = {n} ({nx}×{ny}), {}, {solver}", formulation_label(f));
            if no_lcp {
                // the first run at this mesh needed no LCP: every combination is that same run
                progress.done(k, &what, "no LCP: the same run as the first at this mesh");
                continue;
            }
            let mut sc = s.clone();
            sc.solver.formulation = f;
            sc.solver.lcp = solver;
            let want = predicted_order(&model, f);
            let refusal = if f == FormulationChoice::F1 && want > f1::MAX_ORDER {
                Some(format!(
                    "refused: formulation 1 would be a dense LCP of order {want} (limit {}, f1::MAX_ORDER)",
                    f1::MAX_ORDER
                ))
            } else {
                last[ci].and_then(|(o, t, lcp): (usize, f64, f64)| {
                    let ratio = want as f64 / o.max(1) as f64;
                    let predicted = lcp * ratio.powi(4) + (t - lcp).max(0.0) * ratio.powi(2);
                    (predicted > options.time_limit_seconds).then(|| {
                        format!(
                            "skipped: predicted {predicted:.0} s (the previous mesh's LCP {lcp:.2} s × (order {want} / {o})⁴ \
                             + the rest {:.2} s × (order ratio)²) > the {} s limit",
                            (t - lcp).max(0.0),
                            options.time_limit_seconds
                        )
                    })
                })
            };
            if let Some(why) = refusal {
                progress.done(k, &what, &why);
                row.note = why;
                rows.push(row);
                continue;
            }
            progress.start(k, &what);
            let mut times: Vec<StageTimes> = Vec::new();
            let mut outcome = None;
            for rep in 0..options.repeats.max(1) {
                match timed(&sc, &run_options) {
                    Ok((a, r, post)) => {
                        let out = a.outcome.as_ref();
                        let build = out.map_or(0.0, |o| o.build_seconds);
                        let lcp = out.map_or(0.0, |o| o.lcp_seconds);
                        let t = StageTimes {
                            assemble: a.seconds.assemble,
                            build,
                            lcp,
                            other: (a.seconds.total - a.seconds.assemble - build - lcp).max(0.0),
                            post,
                            total: a.seconds.total + post,
                        };
                        times.push(t);
                        let slow = t.total > options.repeat_limit_seconds;
                        if rep == 0 {
                            outcome = Some((a, r));
                        }
                        if slow {
                            break;
                        }
                    }
                    Err(e) => {
                        row.note = format!("{}: {e}", error_kind(&e));
                        if solver == LcpChoice::Bpp
                            && f == FormulationChoice::F2
                            && !model.rigid_modes.is_empty()
                        {
                            row.note.push_str(&format!(
                                " (expected: formulation 2 of a plate with {} rigid-body mode(s) borders P with \
                                 their columns, a zero diagonal block, so its M is not a P-matrix, which block \
                                 principal pivoting needs; Lemke processes it)",
                                model.rigid_modes.len()
                            ));
                        }
                        if first_error.is_none() {
                            first_error = Some(e);
                        }
                        break;
                    }
                }
            }
            let Some((a, r)) = outcome else {
                progress.done(k, &what, &row.note);
                rows.push(row);
                continue;
            };
            let med = |g: fn(&StageTimes) -> f64| median(&mut times.iter().map(g).collect::<Vec<_>>());
            let t = StageTimes {
                assemble: med(|t| t.assemble),
                build: med(|t| t.build),
                lcp: med(|t| t.lcp),
                other: med(|t| t.other),
                post: med(|t| t.post),
                total: med(|t| t.total),
            };
            let values = quantity_values(&sc, &a, &r, lift_off);
            // what run::report already extracted from the analysis
            let (solver_used, order, pivots) = (r.solve.lcp.clone(), r.solve.lcp_order, r.solve.pivots);
            if let Some(fb) =
                a.outcome.as_ref().and_then(|o| o.solution.as_ref()).and_then(|s| s.info.fallback.as_ref())
            {
                row.note =
                    format!("{} ended {} after {} iterations; fell back", fb.solver, fb.status, fb.pivots);
            }
            if a.formulation.is_none() {
                no_lcp = true;
                row.note =
                    "no LCP needed (one linear solve); the same run for every formulation and solver".into();
            }
            progress.done(k, &what, &format!("LCP order {order}, {pivots} pivots, {:.3} s", t.total));
            last[ci] = Some((want.max(1), t.total, t.lcp));
            if !per_mesh.iter().any(|(m, _, _)| *m == n) {
                per_mesh.push((n, values.clone(), r.clone()));
            }
            row.solved = Some(SolvedRun {
                symmetry: a.model.mirror.name().to_string(),
                dofs: a.model.n_free,
                contact_nodes: a.model.contact_nodes.len(),
                formulation: a.formulation,
                solver: solver_used,
                lcp_order: order,
                pivots,
                times: t,
                repeats: times.len(),
                values,
                errors: Vec::new(),
                certificate: a.relative,
            });
            rows.push(row);
        }
    }
    progress.finish();
    if per_mesh.is_empty() {
        return Err(first_error.unwrap_or_else(|| Error::Unsolved("no run of the study solved".into())));
    }
    // references
    let finest = &per_mesh.last().expect("non-empty").2;
    let scales = quantity_scales(scene, &names, finest);
    let navier = navier_reference(scene);
    let exact = match (&navier, &beam) {
        (Some(v), _) => Some((v.clone(), Reference::Navier)),
        (None, Some(b)) => Some((beam_values(scene, b, lift_off), Reference::Beam)),
        (None, None) => None,
    };
    let mut quantities = Vec::new();
    for (qi, name) in names.iter().enumerate() {
        let scale = scales[qi];
        let (reference, source) = match &exact {
            Some((v, src)) => (Some(v[qi]), src.clone()),
            None => {
                let h: Vec<f64> = per_mesh.iter().map(|(n, _, _)| 1.0 / *n as f64).collect();
                let f: Vec<f64> = per_mesh.iter().map(|(_, v, _)| v[qi]).collect();
                if f.iter().any(|v| !v.is_finite()) {
                    quantities.push(Quantity {
                        name: name.clone(),
                        reference: None,
                        source: Reference::None("not defined on every mesh".into()),
                        scale,
                        observed_order: None,
                    });
                    continue;
                }
                let used: Vec<usize> =
                    per_mesh.iter().rev().take(3.min(per_mesh.len())).rev().map(|(n, _, _)| *n).collect();
                match richardson(&h, &f, 1e-10 * scale) {
                    Ok((fi, p, _)) if p.is_infinite() => (Some(fi), Reference::MeshIndependent),
                    Ok((fi, p, observed)) => {
                        (Some(fi), Reference::Richardson { meshes: used, order: p, observed })
                    }
                    Err(why) => (None, Reference::None(why)),
                }
            }
        };
        quantities.push(Quantity { name: name.clone(), reference, source, scale, observed_order: None });
    }
    for row in rows.iter_mut() {
        if let Some(s) = row.solved.as_mut() {
            s.errors = quantities
                .iter()
                .zip(&s.values)
                .map(|(q, v)| {
                    q.reference.filter(|_| v.is_finite()).map(|r| (v - r).abs() / r.abs().max(q.scale))
                })
                .collect();
        }
    }
    // observed order from the errors against an exact reference (two finest meshes)
    for (qi, q) in quantities.iter_mut().enumerate() {
        if !q.source.is_exact() || per_mesh.len() < 2 {
            continue;
        }
        let r = q.reference.expect("an exact reference has values");
        let m = per_mesh.len();
        let (n1, v1) = (per_mesh[m - 2].0 as f64, per_mesh[m - 2].1[qi]);
        let (n2, v2) = (per_mesh[m - 1].0 as f64, per_mesh[m - 1].1[qi]);
        let (e1, e2) = ((v1 - r).abs(), (v2 - r).abs());
        if e1 > 0.0 && e2 > 0.0 && e2 > 1e-13 * r.abs().max(q.scale) && e1.is_finite() && e2.is_finite() {
            q.observed_order = Some((e1 / e2).ln() / (n2 / n1).ln());
        }
    }
    let (nx0, ny0) = (scene.mesh.nx, scene.mesh.ny);
    let mesh_rule = format!(
        "nx = n, ny = max(1, round(n · {ny0}/{nx0})) (the scene's own {nx0} × {ny0} mesh ratio){}",
        if scene.mesh.symmetry.mirrors_x() || scene.mesh.symmetry.mirrors_y() {
            ", rounded up to even along a mirrored axis"
        } else {
            ""
        }
    );
    if rows.iter().any(|r| r.solved.as_ref().is_some_and(|s| s.formulation.is_none())) {
        notes.push(
            "Some meshes needed no LCP (bilateral contact, no foundation, or a bilateral solution in \
             compression everywhere): one row per mesh stands for every formulation and solver."
                .into(),
        );
    }
    match exact.as_ref().map(|e| &e.1) {
        Some(Reference::Navier) => notes.push(
            "Reference: the Navier double series (simply supported rectangle, uniform load; src/analytical/navier.rs)."
                .into(),
        ),
        Some(_) => {
            let b = beam.as_ref().expect("the beam reference");
            notes.push(format!(
                "Reference: the exact {} beam (ν = 0: the plate bends cylindrically; EI = D b, k = K b; \
                 src/analytical/beam_winkler.rs){}. `lift_off.x` is the first sign change of the FEM \
                 deflection w_h(x, 0) along the axis; its error is relative to the length of the contact stretch.",
                if b.beam.shear.is_finite() { "Timoshenko (S = κ G t b)" } else { "Euler–Bernoulli" },
                match b.lift_off_points().as_slice() {
                    [x] => format!(", lift-off point x_c = {x:.6}"),
                    _ => String::new(),
                }
            ));
        }
        None => {}
    }
    Ok(StudyReport {
        title: scene.title.clone(),
        scene: describe(scene),
        mesh_rule,
        repeats: options.repeats.max(1),
        quantities,
        rows,
        notes,
    })
}

fn error_kind(e: &Error) -> &'static str {
    match e {
        Error::Scene(_) => "invalid scene",
        Error::Lcp(_) => "LCP data",
        Error::IllPosed(_) => "ill-posed",
        Error::Certificate(_) => "certificate failed",
        Error::Unsolved(_) => "not solved",
        Error::Unsupported(_) => "unsupported",
        Error::Resource(_) => "refused",
        Error::Numerical(_) => "numerical failure",
        Error::Io { .. } => "I/O",
    }
}

/// A number with 3 significant digits, in plain or scientific notation.
fn sig(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if (1e-3..1e5).contains(&a) {
        let d = (2 - a.log10().floor() as i32).max(0) as usize;
        format!("{v:.d$}")
    } else {
        format!("{v:.2e}")
    }
}

fn opt_sig(v: Option<f64>) -> String {
    v.map_or("–".into(), sig)
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

impl Reference {
    /// An analytic reference, independent of the meshes.
    pub fn is_exact(&self) -> bool {
        matches!(self, Reference::Navier | Reference::Beam)
    }

    /// A short description for the tables.
    pub fn describe(&self) -> String {
        match self {
            Reference::Navier => "Navier series (exact)".into(),
            Reference::Beam => "beam on Winkler foundation (exact)".into(),
            Reference::Richardson { meshes, order, observed } => format!(
                "Richardson from n = {}, {} order {:.2}",
                meshes.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(", "),
                if *observed { "observed" } else { "assumed" },
                order
            ),
            Reference::MeshIndependent => "mesh-independent (finest value)".into(),
            Reference::None(why) => format!("none: {why}"),
        }
    }
}

impl StudyReport {
    /// The scene title cut to fit a figure's subtitle.
    fn short_title(&self) -> String {
        let t = if self.title.is_empty() { "scene" } else { self.title.as_str() };
        if t.chars().count() > 52 {
            t.chars().take(51).collect::<String>() + "…"
        } else {
            t.to_string()
        }
    }

    /// The mesh parameters of the study, e.g. "4, 8, 16".
    fn mesh_list(&self) -> String {
        let mut ns: Vec<usize> = self.rows.iter().map(|r| r.n).collect();
        ns.dedup();
        ns.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(", ")
    }

    /// The solved rows grouped by (formulation asked, solver asked), in first-seen order.
    fn series(&self) -> Vec<(String, Vec<&StudyRow>)> {
        let mut out: Vec<(String, Vec<&StudyRow>)> = Vec::new();
        for r in &self.rows {
            let Some(s) = &r.solved else { continue };
            let label = match s.formulation {
                None => "no LCP".to_string(),
                Some(_) => format!("{} / {}", formulation_label(r.formulation), r.solver),
            };
            match out.iter_mut().find(|(l, _)| *l == label) {
                Some((_, v)) => v.push(r),
                None => out.push((label, vec![r])),
            }
        }
        out
    }

    /// Header and rule of a per-quantity table: n, F, solver, one `first` column, then one
    /// column per quantity of interest.
    fn quantity_table_head(&self, first: &str) -> String {
        let mut head = format!("| n | F | solver | {first} |");
        let mut rule = String::from("|---|---|---|---|");
        for q in &self.quantities {
            let _ = write!(head, " {} |", q.name);
            rule.push_str("---|");
        }
        format!("{head}\n{rule}")
    }

    /// The Markdown report: scene, references, a cost table and an error table, notes.
    pub fn markdown(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "# Accuracy–cost study: {}\n",
            if self.title.is_empty() { "scene" } else { &self.title }
        );
        let _ = writeln!(s, "* scene: {}", self.scene);
        let _ = writeln!(s, "* meshes: {}", self.mesh_rule);
        let _ = writeln!(
            s,
            "* times: wall clock, median of {} run(s) per row (slow runs timed once: see the `runs` column)\n",
            self.repeats
        );
        let _ = writeln!(s, "## Quantities of interest\n");
        let _ = writeln!(s, "| quantity | reference value | source | error floor | order from errors |");
        let _ = writeln!(s, "|---|---|---|---|---|");
        for q in &self.quantities {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} |",
                q.name,
                q.reference.map_or("–".into(), |v| format!("{v:.6e}")),
                q.source.describe(),
                sig(q.scale),
                opt_sig(q.observed_order)
            );
        }
        let _ = writeln!(s, "\n## Cost\n");
        let _ = writeln!(
            s,
            "| n | mesh | F | solver | part | DOFs | contact nodes | LCP order | pivots | assemble s | build s | LCP s | other s | post s | total s | runs | note |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
        for r in &self.rows {
            let head = format!(
                "| {} | {}×{} | {} | {} |",
                r.n,
                r.nx,
                r.ny,
                formulation_label(r.formulation),
                r.solver
            );
            match &r.solved {
                Some(v) => {
                    let t = &v.times;
                    let _ = writeln!(
                        s,
                        "{head} {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                        v.symmetry,
                        v.dofs,
                        v.contact_nodes,
                        v.lcp_order,
                        v.pivots,
                        sig(t.assemble),
                        sig(t.build),
                        sig(t.lcp),
                        sig(t.other),
                        sig(t.post),
                        sig(t.total),
                        v.repeats,
                        if v.solver != "none" && v.solver != r.solver.as_str() {
                            format!("solved by {}; {}", v.solver, r.note)
                        } else {
                            r.note.clone()
                        }
                    );
                }
                None => {
                    let _ = writeln!(s, "{head} | | | | | | | | | | | | {} |", r.note.replace('|', "/"));
                }
            }
        }
        let _ = writeln!(s, "\n## Relative errors\n");
        let _ = writeln!(s, "{}", self.quantity_table_head("max error"));
        for r in &self.rows {
            let Some(v) = &r.solved else { continue };
            let _ = write!(
                s,
                "| {} | {} | {} | {} |",
                r.n,
                formulation_label(r.formulation),
                r.solver,
                opt_sig(v.max_error())
            );
            for e in &v.errors {
                let _ = write!(s, " {} |", opt_sig(*e));
            }
            s.push('\n');
        }
        let _ = writeln!(s, "\n## Values\n");
        let _ =
            writeln!(s, "{}", self.quantity_table_head("rel. certificate (compl., min r, min gap, equil.)"));
        for r in &self.rows {
            let Some(v) = &r.solved else { continue };
            let c = &v.certificate;
            let _ = write!(
                s,
                "| {} | {} | {} | {:.1e}, {:.1e}, {:.1e}, {:.1e} |",
                r.n,
                formulation_label(r.formulation),
                r.solver,
                c.complementarity,
                c.min_z,
                c.min_w,
                c.equilibrium
            );
            for x in &v.values {
                let _ = write!(s, " {x:.6e} |");
            }
            s.push('\n');
        }
        if !self.notes.is_empty() {
            let _ = writeln!(s, "\n## Notes\n");
            for n in &self.notes {
                let _ = writeln!(s, "* {n}");
            }
        }
        s
    }

    /// One CSV line per row (header first): mesh, formulation, solver, sizes, times, then the
    /// value and error of every quantity, the relative certificate and the note.
    pub fn csv(&self) -> String {
        let mut s = String::from(
            "n,nx,ny,formulation,solver,solved,part,dofs,contact_nodes,formulation_used,solver_used,lcp_order,pivots,\
             assemble_s,build_s,lcp_s,other_s,post_s,total_s,runs,max_error",
        );
        for q in &self.quantities {
            let _ = write!(s, ",{0},{0}_error", csv_field(&q.name));
        }
        s.push_str(",cert_complementarity,cert_min_r,cert_min_gap,cert_equilibrium,note\n");
        for r in &self.rows {
            let _ = write!(s, "{},{},{},{},{}", r.n, r.nx, r.ny, formulation_label(r.formulation), r.solver);
            match &r.solved {
                Some(v) => {
                    let t = &v.times;
                    let _ = write!(
                        s,
                        ",true,{},{},{},{},{},{},{},{:e},{:e},{:e},{:e},{:e},{:e},{},{}",
                        v.symmetry,
                        v.dofs,
                        v.contact_nodes,
                        v.formulation.map_or("none".into(), |f| f.to_string()),
                        v.solver,
                        v.lcp_order,
                        v.pivots,
                        t.assemble,
                        t.build,
                        t.lcp,
                        t.other,
                        t.post,
                        t.total,
                        v.repeats,
                        v.max_error().map_or(String::new(), |e| format!("{e:e}"))
                    );
                    for (x, e) in v.values.iter().zip(&v.errors) {
                        let _ = write!(s, ",{x:e},{}", e.map_or(String::new(), |e| format!("{e:e}")));
                    }
                    let c = &v.certificate;
                    let _ =
                        write!(s, ",{:e},{:e},{:e},{:e}", c.complementarity, c.min_z, c.min_w, c.equilibrium);
                }
                None => {
                    s.push_str(",false");
                    s.push_str(&",".repeat(15));
                    s.push_str(&",".repeat(2 * self.quantities.len() + 4));
                }
            }
            let _ = writeln!(s, ",{}", csv_field(&r.note));
        }
        s
    }

    /// The accuracy–cost frontier: max relative error against total time per run, log–log,
    /// one line per formulation / solver through its meshes.
    pub fn frontier_svg(&self) -> String {
        let marks = [Mark::Circle, Mark::Square, Mark::Triangle, Mark::Diamond, Mark::Ring];
        let mut panel = Panel::new(
            Axis::log("total time per run (s)"),
            Axis::log("max relative error over the quantities of interest"),
        );
        panel.legend = LegendPos::Auto;
        for (i, (label, rows)) in self.series().into_iter().enumerate() {
            let pts: Vec<(f64, f64)> = rows
                .iter()
                .filter_map(|r| {
                    let v = r.solved.as_ref()?;
                    Some((v.times.total, v.max_error()?))
                })
                .filter(|(t, e)| *t > 0.0 && *e > 0.0)
                .collect();
            if pts.is_empty() {
                continue;
            }
            let x: Vec<f64> = pts.iter().map(|p| p.0).collect();
            let y: Vec<f64> = pts.iter().map(|p| p.1).collect();
            panel.series.push(Series::new(&label, &x, &y).marker(marks[i % marks.len()]));
        }
        Figure {
            title: "Accuracy–cost frontier".into(),
            subtitle: format!("{} · one point per mesh, n = {}", self.short_title(), self.mesh_list()),
            panels: vec![panel],
            ..Figure::default()
        }
        .to_svg()
    }

    /// Error of each quantity of interest against the mesh parameter n, log–log, from the first
    /// solved run at each mesh.
    pub fn convergence_svg(&self) -> String {
        let marks = [Mark::Circle, Mark::Square, Mark::Triangle, Mark::Diamond, Mark::Ring];
        let mut panel = Panel::new(Axis::log("elements along x, n"), Axis::log("relative error"));
        let mut seen: Vec<usize> = Vec::new();
        let mut firsts: Vec<&SolvedRun> = Vec::new();
        for r in &self.rows {
            if let Some(v) = &r.solved {
                if !seen.contains(&r.n) {
                    seen.push(r.n);
                    firsts.push(v);
                }
            }
        }
        for (qi, q) in self.quantities.iter().enumerate() {
            if q.reference.is_none() {
                continue;
            }
            let pts: Vec<(f64, f64)> = seen
                .iter()
                .zip(&firsts)
                .filter_map(|(n, v)| v.errors[qi].map(|e| (*n as f64, e)))
                .filter(|(_, e)| *e > 0.0)
                .collect();
            if pts.is_empty() {
                continue;
            }
            let x: Vec<f64> = pts.iter().map(|p| p.0).collect();
            let y: Vec<f64> = pts.iter().map(|p| p.1).collect();
            panel.series.push(Series::new(&q.name, &x, &y).marker(marks[qi % marks.len()]));
        }
        Figure {
            title: "Convergence of the quantities of interest".into(),
            subtitle: format!("{} · first solved run per mesh", self.short_title()),
            panels: vec![panel],
            ..Figure::default()
        }
        .to_svg()
    }

    /// Every output file as (name, content): `study.md`, `study.csv`, `study_frontier.svg`,
    /// `study_convergence.svg`.
    pub fn files(&self) -> Vec<(String, String)> {
        vec![
            ("study.md".into(), self.markdown()),
            ("study.csv".into(), self.csv()),
            ("study_frontier.svg".into(), self.frontier_svg()),
            ("study_convergence.svg".into(), self.convergence_svg()),
        ]
    }
}

/// Write [`StudyReport::files`] into `dir`: rendered in memory, written into a fresh temporary
/// directory beside (or inside) `dir`, then moved into place by `rename`, so a failure leaves
/// no half-written file behind. Returns the final paths.
pub fn write_files(report: &StudyReport, dir: &Path) -> std::io::Result<Vec<PathBuf>> {
    use std::io::Write;
    let files = report.files();
    let exists = dir.is_dir();
    if dir.exists() && !exists {
        return Err(std::io::Error::new(
            std::io::ErrorKind::AlreadyExists,
            format!("{} exists and is not a directory", dir.display()),
        ));
    }
    let parent = if exists {
        dir.to_path_buf()
    } else {
        match dir.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        }
    };
    std::fs::create_dir_all(&parent)?;
    let stamp =
        std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos());
    let tmp = parent.join(format!(".study-tmp-{}-{stamp}", std::process::id()));
    std::fs::create_dir(&tmp)?;
    let staged = (|| -> std::io::Result<()> {
        for (name, text) in &files {
            let mut f = std::fs::File::create(tmp.join(name))?;
            f.write_all(text.as_bytes())?;
            f.sync_all()?;
        }
        Ok(())
    })();
    if let Err(e) = staged {
        let _ = std::fs::remove_dir_all(&tmp);
        return Err(e);
    }
    let finals: Vec<PathBuf> = files.iter().map(|(n, _)| dir.join(n)).collect();
    let moved = if exists {
        files.iter().try_for_each(|(n, _)| std::fs::rename(tmp.join(n), dir.join(n)))
    } else {
        std::fs::rename(&tmp, dir)
    };
    let _ = std::fs::remove_dir_all(&tmp);
    moved.map(|_| finals)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn richardson_recovers_a_known_order() {
        // f(h) = 1 + 3 h^2 on h = 1/8, 1/16, 1/32
        let h = [1.0 / 8.0, 1.0 / 16.0, 1.0 / 32.0];
        let f: Vec<f64> = h.iter().map(|h| 1.0 + 3.0 * h * h).collect();
        let (fi, p, observed) = richardson(&h, &f, 1e-15).unwrap();
        assert!(observed);
        assert!((p - 2.0).abs() < 1e-9, "p = {p}");
        assert!((fi - 1.0).abs() < 1e-12, "f_inf = {fi}");
        // non-uniform ratios: h = 1/6, 1/10, 1/24, order 1.5
        let h = [1.0 / 6.0, 1.0 / 10.0, 1.0 / 24.0];
        let f: Vec<f64> = h.iter().map(|h: &f64| 2.0 - h.powf(1.5)).collect();
        let (fi, p, _) = richardson(&h, &f, 1e-15).unwrap();
        assert!((p - 1.5).abs() < 1e-9 && (fi - 2.0).abs() < 1e-12);
        // oscillation and divergence are refused
        assert!(richardson(&[0.5, 0.25, 0.125], &[1.0, 2.0, 1.5], 1e-15).is_err());
        let log: Vec<f64> = [0.5f64, 0.25, 0.125].iter().map(|h| -h.ln()).collect();
        assert!(richardson(&[0.5, 0.25, 0.125], &log, 1e-15).is_err());
        // constant values are mesh-independent
        let (fi, p, _) = richardson(&[0.5, 0.25, 0.125], &[2.0, 2.0, 2.0], 1e-12).unwrap();
        assert!(fi == 2.0 && p.is_infinite());
    }

    #[test]
    fn mesh_rule_keeps_the_ratio() {
        let s = Scene::from_toml_str(crate::scene::examples::get("ex31").unwrap()).unwrap();
        assert_eq!(mesh_for(&s, 20), (20, 1));
        assert_eq!(mesh_for(&s, 64), (64, 3));
        assert_eq!(mesh_for(&s, 4), (4, 1));
        let s = Scene::from_toml_str(crate::scene::examples::get("ex33-center").unwrap()).unwrap();
        assert_eq!(mesh_for(&s, 16), (16, 16));
    }
}
