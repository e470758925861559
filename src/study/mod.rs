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
//! | lcp | the LCP solver; for the sparse paths (active set, matrix-free) their iterations (`solve.seconds.lcp`) and the coarse levels that predicted their start (`solve.seconds.warm_start`) |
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

use crate::analytical::beam_winkler::{BeamSolution, TensionlessBeam};
use crate::analytical::navier::NavierPlate;
use crate::formulation::{f1, Formulation};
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

mod reference;
pub use reference::*;
mod quantities;
use quantities::*;
mod driver;
pub use driver::*;
mod budget;
use budget::*;
mod errors;
use errors::*;
mod notes;
use notes::*;
mod progress;
use progress::*;
mod timing;
use timing::*;
mod render;
pub use render::*;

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
    /// time times the square of the ratio (the dense condensed matrix); after a run that took a
    /// scalable path (sparse active set, matrix-free half-space) its total time times the 1.5th
    /// power of the ratio (src/study/budget.rs)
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

impl StageTimes {
    /// The stage times in the column order of the study's tables (Markdown `assemble s` …
    /// `total s`, CSV `assemble_s` … `total_s`).
    pub fn columns(&self) -> [f64; 6] {
        [self.assemble, self.build, self.lcp, self.other, self.post, self.total]
    }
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
