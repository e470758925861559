//! Golden files for ports: versioned scenes, their result JSON and the LCP each one builds,
//! regenerated and compared field by field with documented tolerances.
//!
//! A *case* is one scene ([`cases`]): the paper's benchmark scenes (built-in examples) and a few
//! small scenes made for ports (each isolating one feature: a Kirchhoff free plate with
//! lift-off, a bilateral Navier-like plate, a lumped foundation, formulation 1). For each case
//! the golden directory holds
//!
//! | file | content |
//! |---|---|
//! | `scenes/NAME.toml` | the scene (schema 1) |
//! | `results/NAME.json` | its result JSON (SCENES.md "Result JSON"), `solve.seconds` zeroed, and the discrete solution `discrete` ([`discrete_block`]) |
//! | `matrices/NAME.json` | the small port cases ([`MATRICES`]): one element's matrices and the assembled K, R, A, T as triplets ([`matrices_document`]) |
//! | `lcp/NAME.json` | when an LCP is built: `M`, `q`, `z`, `w`, basis, pivots, scaling, formulation and the ordering metadata that interprets `z` ([`lcp_document`]) |
//! | `manifest.json` | the list of cases and pending scenes ([`manifest`]) |
//!
//! [`write()`] regenerates the files; [`check`] regenerates every case in memory and compares it
//! with the files, rule by rule ([`Rule`], tolerances in [`tol`]), and reports missing and
//! extra files. `golden/README.md` documents the schemas, the node / DOF / contact-node
//! ordering and the tolerances with their reasons.
//!
//! ```no_run
//! let report = tensionless::golden::check(std::path::Path::new("golden")).unwrap();
//! print!("{}", report.table());
//! assert!(report.passed());
//! ```
//!
//! Output is deterministic: no timings (`solve.seconds` is zeroed), object keys sorted in the
//! LCP and manifest files, floats in shortest round-trip form (serde_json), so the same engine
//! writes the same bytes.

use crate::formulation::kind::{Block, PER_DOF_BLOCKS};
use crate::lcp::Basic;
use crate::report::{self, RunResult, Seconds};
use crate::run::{self, Analysis};
use crate::scene::{examples, Scene};
use crate::Error;
use serde_json::{json, Value};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

mod cases;
pub use cases::*;
mod document;
pub use document::*;
mod io;
pub use io::*;
mod compare;
pub use compare::*;
mod rules;
pub use rules::*;
mod solution;
pub use solution::*;
mod matrices;
pub use matrices::*;

/// Schema version of the golden LCP and manifest files.
pub const SCHEMA: u32 = 1;

/// The tolerances of [`check`]; `golden/README.md` gives the reasons, and
/// `tests/interface/golden.rs::tolerances_hold_under_a_change_of_units` measures the round-off they must
/// admit (every case solved in other units and mapped back).
pub mod tol {
    /// Result fields (deflection, gap, reaction, moments, forces, areas, contact boundary
    /// coordinates): `|fresh − golden|` relative to the largest magnitude of the same field
    /// family in the file. Measured under a change of units: ≤ 1e-10.
    pub const RESULT: f64 = 1e-8;
    /// Transverse shear forces `qx`, `qy` (relative to the largest shear): the Mindlin element
    /// recovers them as κGt·(∇w − θ), a difference of nearly equal slopes (cancellation grows
    /// like (L/t)²). Measured under a change of units: ≤ 6e-10.
    pub const RESULT_SHEAR: f64 = 1e-7;
    /// LCP data `M` and `q`: relative to the largest magnitude of the same unit class (block)
    /// of `M` or `q`. Measured under a change of units: ≤ 1.3e-12.
    pub const LCP_DATA: f64 = 1e-9;
    /// LCP solution `z` and `w`: relative to the largest magnitude of the same unit class.
    /// Lemke's solution is amplified by the conditioning of the principal block (a free
    /// plate's lifted part is nearly a rigid motion); measured under a change of units:
    /// ≤ 1.1e-9.
    pub const LCP_SOLUTION: f64 = 1e-7;
    /// Element matrices and the assembled K, R, A, T (`matrices/NAME.json`): relative to the
    /// largest magnitude of the same block and unit class. Round-off ladder: an element entry is
    /// a Gauss sum of at most 25 products of a few shape-function factors, an assembled entry
    /// the sum of at most 4 element entries, so a different arithmetic path moves it by
    /// ~n·ε ≈ 1e-14 of the block's largest entry; measured under a change of units: ≤ 1.4e-15
    /// (the `tolerances_hold_under_a_change_of_units` test prints it).
    pub const MATRIX: f64 = 1e-12;
    /// Mesh geometry in the LCP metadata (node coordinates, contact weights ∫Hᵢ): relative to
    /// the largest magnitude. Measured: ≤ 4e-16.
    pub const GEOMETRY: f64 = 1e-12;
    /// An LCP index is *degenerate* when both `zᵢ` and `wᵢ` are at most this, relative to
    /// their class scale: within the solution tolerance of zero both, so which one is basic is
    /// decided by round-off; its basis entry and contact flag, and the pivot count of the whole
    /// problem, are then not compared. Equal to [`LCP_SOLUTION`].
    pub const DEGENERATE: f64 = LCP_SOLUTION;
}

/// Where a case's scene comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// a built-in scene of [`examples`] (a paper benchmark), by name
    Example(&'static str),
    /// a scene made for ports, as TOML text (with comments saying what it isolates)
    Toml(&'static str),
}

/// One golden case.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Case {
    /// file stem of its golden files
    pub name: &'static str,
    /// `true` for the paper's benchmark scenes, `false` for the small scenes made for ports
    pub benchmark: bool,
    /// what the case is for
    pub purpose: &'static str,
    /// the scene
    pub source: Source,
}

impl Case {
    /// The scene's TOML text, as written to `scenes/NAME.toml`.
    pub fn toml(&self) -> &'static str {
        match self.source {
            Source::Example(n) => examples::get(n).expect("golden case names a built-in scene"),
            Source::Toml(t) => t,
        }
    }

    /// The parsed scene.
    pub fn scene(&self) -> Result<Scene, Error> {
        Ok(Scene::from_toml_str(self.toml())?)
    }
}

/// One case regenerated in memory: exactly what [`write()`] puts in the files.
#[derive(Debug, Clone)]
pub struct Generated {
    /// the case
    pub case: Case,
    /// the scene
    pub scene: Scene,
    /// the full run result (with `solve.seconds` zeroed); its `grid` feeds the snapshots
    pub result: RunResult,
    /// `results/NAME.json` as text
    pub result_text: String,
    /// the golden LCP document, when an LCP was built
    pub lcp: Option<Value>,
    /// the golden matrices document ([`matrices_document`]), for the cases of [`MATRICES`]
    pub matrices: Option<Value>,
    /// the LCP solution has a degenerate index ([`tol::DEGENERATE`]): pivots are not compared
    pub degenerate: bool,
}

impl Generated {
    /// `lcp/NAME.json` as text, when there is an LCP.
    pub fn lcp_text(&self) -> Option<String> {
        self.lcp.as_ref().map(pretty)
    }
}

/// What [`generate_all`] found for a pending scene.
#[derive(Debug, Clone)]
pub struct PendingRun {
    /// the built-in scene
    pub name: &'static str,
    /// `Ok(message)` when the engine refuses it as unsupported (the expected state), `Err`
    /// with what happened otherwise (it ran, or failed differently)
    pub state: Result<String, String>,
}

/// Everything regenerated: the cases and the pending scenes.
#[derive(Debug, Clone)]
pub struct Generation {
    /// one per [`cases`] entry, in order
    pub cases: Vec<Generated>,
    /// one per [`PENDING`] entry, in order
    pub pending: Vec<PendingRun>,
}

/// Regenerate one case: analyse, report, zero the timings, build the LCP document.
pub fn generate(case: &Case) -> Result<Generated, Error> {
    let scene = case.scene()?;
    let analysis = run::analyse(&scene)?;
    let mut result = run::report(&scene, &analysis);
    result.solve.seconds = Seconds::default();
    let result_text = result_file_text(&result, &discrete_block(&analysis));
    let (lcp, degenerate) = match lcp_document(case.name, &analysis) {
        Some((doc, degenerate)) => (Some(doc), degenerate),
        None => (None, false),
    };
    let matrices = MATRICES
        .iter()
        .find(|(n, _)| *n == case.name)
        .map(|&(_, assembled)| matrices_document(case.name, &scene, &analysis, assembled));
    Ok(Generated { case: *case, scene, result, result_text, lcp, matrices, degenerate })
}

/// Regenerate every case and try every pending scene.
pub fn generate_all() -> Result<Generation, Error> {
    let cases = cases().iter().map(generate).collect::<Result<Vec<_>, _>>()?;
    let pending = PENDING
        .iter()
        .map(|&name| {
            let text = examples::get(name).expect("pending scenes are built-in");
            let state = match Scene::from_toml_str(text).map_err(Error::from).and_then(|s| run::analyse(&s)) {
                Err(Error::Unsupported(m)) => Ok(m),
                Err(e) => Err(format!("fails with an error other than \"not supported\": {e}")),
                Ok(_) => Err("now runs: make it a golden case (src/golden/cases.rs) and run `tensionless \
                              golden --write`"
                    .into()),
            };
            PendingRun { name, state }
        })
        .collect();
    Ok(Generation { cases, pending })
}
