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
//! | `results/NAME.json` | its result JSON (SCENES.md "Result JSON"), `solve.seconds` zeroed |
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

/// Schema version of the golden LCP and manifest files.
pub const SCHEMA: u32 = 1;

/// The tolerances of [`check`]; `golden/README.md` gives the reasons, and
/// `tests/golden.rs::tolerances_hold_under_a_change_of_units` measures the round-off they must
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

/// Kirchhoff free plate 4 × 4 with lift-off (formulation 3 by auto).
const KIRCHHOFF_FREE_4X4: &str = r#"# Golden case for ports: the smallest interesting tensionless problem.
# A free square Kirchhoff plate (Bogner-Fox-Schmit element, 4 DOFs per node: w, w_x, w_y, w_xy)
# on a tensionless Winkler foundation with the consistent flexibility T (eq. 22), a point load
# off every symmetry line and inside an element (tests the consistent point-load vector), full
# plate modelled (symmetry "none"), so the node numbering is the plain lattice.
# Plate of the paper's section 3.3 (side 1, E = 10, t = 0.018, nu = 0.25, D = 5.184e-6) with a
# softer foundation k = K a^4 / D = 100 (a = 0.5): about 40 % of the plate stays in contact.
# Free plate: 3 rigid-body modes, so "auto" picks formulation 3 (order n_c = 25).
schema = 1
title = "Golden: Kirchhoff free plate 4 x 4, tensionless Winkler, eccentric point load"

[plate]
theory = "kirchhoff"
lx = 1.0
ly = 1.0
thickness = 0.018
young = 10.0
poisson = 0.25

[mesh]
nx = 4
ny = 4
symmetry = "none"

[foundation]
model = "winkler"
modulus = 0.0082944
contact = "tensionless"

[[load]]
kind = "point"
x = 0.2
y = -0.1
force = 1.0

[[probe]]
name = "load"
x = 0.2
y = -0.1

[[probe]]
name = "corner"
x = -0.5
y = 0.5

[[profile]]
name = "x-axis"
from = [-0.5, 0.0]
to = [0.5, 0.0]
points = 9

[[profile]]
name = "diagonal"
from = [-0.5, 0.5]
to = [0.5, -0.5]
points = 9
"#;

/// The same with formulation 1.
const KIRCHHOFF_FREE_4X4_F1: &str = r#"# Golden case for ports: formulation 1 (eqs. 25-28) on a small mesh.
# The scene of kirchhoff-free-4x4 with the formulation forced to 1: variables (u+, u-, r),
# order 2 n_u + n_c = 2 * 100 + 25 = 225, M non-symmetric (positive semi-definite). Its result
# must equal that of kirchhoff-free-4x4 (formulation 3) to the result tolerance: only the
# solve section differs.
schema = 1
title = "Golden: Kirchhoff free plate 4 x 4, tensionless Winkler, eccentric point load"

[plate]
theory = "kirchhoff"
lx = 1.0
ly = 1.0
thickness = 0.018
young = 10.0
poisson = 0.25

[mesh]
nx = 4
ny = 4
symmetry = "none"

[foundation]
model = "winkler"
modulus = 0.0082944
contact = "tensionless"

[[load]]
kind = "point"
x = 0.2
y = -0.1
force = 1.0

[[probe]]
name = "load"
x = 0.2
y = -0.1

[[probe]]
name = "corner"
x = -0.5
y = 0.5

[[profile]]
name = "x-axis"
from = [-0.5, 0.0]
to = [0.5, 0.0]
points = 9

[[profile]]
name = "diagonal"
from = [-0.5, 0.5]
to = [0.5, -0.5]
points = 9

[solver]
formulation = 1
"#;

/// Navier-like bilateral plate (no LCP).
const NAVIER_BILATERAL_8X8: &str = r#"# Golden case for ports: the linear part alone (no LCP).
# A simply supported square Kirchhoff plate (all four edges, w = 0 and the tangential slope
# fixed) on a BILATERAL Winkler foundation under a uniform pressure: the Navier problem of
# Timoshenko & Woinowsky-Krieger (1959) section 30 with the foundation term of section 41
# (src/analytical/navier.rs has the series). One sparse solve of the bilateral saddle-point
# system [K A^T; A -T]; no formulation, no LCP file. Full plate modelled (symmetry "none").
# D = E t^3 / (12 (1 - nu^2)) = 1 with t = 0.1, nu = 0.3, E = 10920; k = K L^4 / D = 100.
schema = 1
title = "Golden: simply supported Kirchhoff plate 8 x 8 on bilateral Winkler, uniform load"

[plate]
theory = "kirchhoff"
lx = 1.0
ly = 1.0
thickness = 0.1
young = 10920.0
poisson = 0.3

[mesh]
nx = 8
ny = 8
symmetry = "none"

[foundation]
model = "winkler"
modulus = 100.0
contact = "bilateral"

[[support]]
edge = "x-"
kind = "simple"

[[support]]
edge = "x+"
kind = "simple"

[[support]]
edge = "y-"
kind = "simple"

[[support]]
edge = "y+"
kind = "simple"

[[load]]
kind = "uniform"
pressure = 1.0

[[probe]]
name = "centre"
x = 0.0
y = 0.0

[[probe]]
name = "off"
x = 0.3
y = -0.2

[[profile]]
name = "x-axis"
from = [-0.5, 0.0]
to = [0.5, 0.0]
points = 17
"#;

/// Mindlin Q8 free plate with the lumped foundation.
const MINDLIN_LUMPED_4X4: &str = r#"# Golden case for ports: the lumped (diagonal) Winkler flexibility and the Mindlin element.
# The plate, load and foundation modulus of kirchhoff-free-4x4, but Reissner-Mindlin (8-node
# serendipity, 3 DOFs per node: w, theta_x, theta_y; the element centre is not a node) and
# foundation.interpolation = "lumped" (T diagonal, T_ii = integral of H_i / K). Free plate:
# formulation 3 by auto, order n_c = 25.
schema = 1
title = "Golden: Mindlin free plate 4 x 4, lumped tensionless Winkler, eccentric point load"

[plate]
theory = "mindlin"
lx = 1.0
ly = 1.0
thickness = 0.018
young = 10.0
poisson = 0.25

[mesh]
nx = 4
ny = 4
symmetry = "none"

[foundation]
model = "winkler"
modulus = 0.0082944
interpolation = "lumped"
contact = "tensionless"

[[load]]
kind = "point"
x = 0.2
y = -0.1
force = 1.0

[[probe]]
name = "load"
x = 0.2
y = -0.1

[[probe]]
name = "corner"
x = -0.5
y = 0.5

[[profile]]
name = "x-axis"
from = [-0.5, 0.0]
to = [0.5, 0.0]
points = 9

[[profile]]
name = "diagonal"
from = [-0.5, 0.5]
to = [0.5, -0.5]
points = 9
"#;

const CASES: &[Case] = &[
    Case {
        name: "ex31",
        benchmark: true,
        purpose: "paper §3.1: simply supported beam-like plate, end moments, formulation 2 (order 38)",
        source: Source::Example("ex31"),
    },
    Case {
        name: "ex33-center",
        benchmark: true,
        purpose: "paper §3.3: free square plate, central load, quarter model, formulation 3",
        source: Source::Example("ex33-center"),
    },
    Case {
        name: "ex33-xp50",
        benchmark: true,
        purpose: "paper §3.3: free square plate, load at x_p = 0.50, half model, formulation 3",
        source: Source::Example("ex33-xp50"),
    },
    Case {
        name: "ex33-xp90",
        benchmark: true,
        purpose: "paper §3.3: free square plate, load at x_p = 0.90, half model, formulation 3",
        source: Source::Example("ex33-xp90"),
    },
    Case {
        name: "ex32-uniform-g30",
        benchmark: true,
        purpose: "paper §3.2: free Kirchhoff plate on the half-space, γ = 30.16, uniform load, full contact (no LCP)",
        source: Source::Example("ex32-uniform-g30"),
    },
    Case {
        name: "ex32-point-g300",
        benchmark: true,
        purpose: "paper §3.2: free Kirchhoff plate on the half-space, γ = 300, central load, the edge lifts off, formulation 3",
        source: Source::Example("ex32-point-g300"),
    },
    Case {
        name: "kirchhoff-free-4x4",
        benchmark: false,
        purpose: "port: Kirchhoff BFS free plate with lift-off, full model, formulation 3 (order 25)",
        source: Source::Toml(KIRCHHOFF_FREE_4X4),
    },
    Case {
        name: "kirchhoff-free-4x4-f1",
        benchmark: false,
        purpose: "port: the same with formulation 1 (order 225); same result as kirchhoff-free-4x4",
        source: Source::Toml(KIRCHHOFF_FREE_4X4_F1),
    },
    Case {
        name: "mindlin-lumped-4x4",
        benchmark: false,
        purpose: "port: Mindlin Q8 free plate, lumped Winkler flexibility, formulation 3 (order 25)",
        source: Source::Toml(MINDLIN_LUMPED_4X4),
    },
    Case {
        name: "navier-bilateral-8x8",
        benchmark: false,
        purpose: "port: simply supported Kirchhoff plate on bilateral Winkler, uniform load, no LCP",
        source: Source::Toml(NAVIER_BILATERAL_8X8),
    },
];

/// Benchmark scenes that the engine cannot run yet: listed in the manifest as pending, no
/// files. When the engine starts running one, [`check`] fails and asks for it to become a case.
/// (Empty since the half-space foundation landed.)
pub const PENDING: &[&str] = &[];

/// Every golden case, benchmarks first.
pub fn cases() -> &'static [Case] {
    CASES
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
    let result_text = report::json::to_json_string(&result);
    let (lcp, degenerate) = match lcp_document(case.name, &analysis) {
        Some((doc, degenerate)) => (Some(doc), degenerate),
        None => (None, false),
    };
    Ok(Generated { case: *case, scene, result, result_text, lcp, degenerate })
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
                Ok(_) => Err("now runs: make it a golden case (src/golden.rs) and run `tensionless \
                              golden --write`"
                    .into()),
            };
            PendingRun { name, state }
        })
        .collect();
    Ok(Generation { cases, pending })
}

/// Names of the DOF components of a node, by element.
fn dof_names(element: &str) -> &'static [&'static str] {
    match element {
        "kirchhoff-bfs" => &["w", "w_x", "w_y", "w_xy"],
        _ => &["w", "theta_x", "theta_y"],
    }
}

/// The golden LCP document of an analysis that built an LCP, and whether its solution is
/// degenerate. Keys (see golden/README.md):
///
/// * `schema`, `case`, `formulation`, `n`;
/// * `variables`: `{z: [block...], w: [block...]}`, each block `{name, start, len, meaning}`
///   naming what the entries `start..start+len` of `z` (or `w` and the rows of `M`, `q`) are;
/// * `M` (rows), `q`, and the solution `status`, `solver`, `pivots`, `z`, `w`, `basis`
///   (`"z"`/`"w"` per index: which one is basic), `scaling` (`{row, col, q_scale}` or `null`);
/// * `contact`: the contact nodes (indices into `model.contact_nodes`) with a positive reaction;
///   `degenerate`: the LCP indices where `zᵢ` and `wᵢ` are both zero to [`tol::DEGENERATE`];
/// * `model`: `theory`, `element`, `symmetry`, `copies`, `region` `[x0, x1, y0, y1]`, `nx`,
///   `ny` (elements of the modelled part), `dofs_per_node`, `dof_names`, `nodes` (`[x, y]` per
///   node id), `free_dofs` (`[node, component]` per free DOF index), `contact_nodes` (node ids),
///   `contact_vertices` (`[ix, iy]` vertex lattice indices), `contact_weights` (∫Hᵢ dS over the
///   modelled part: gapᵢ = gᵢ / weightᵢ), `rigid_modes` (their number).
pub fn lcp_document(case: &str, a: &Analysis) -> Option<(Value, bool)> {
    let outcome = a.outcome.as_ref()?;
    let lcp = outcome.lcp.as_ref()?;
    let sol = outcome.solution.as_ref()?;
    let f = a.formulation?;
    let m = &a.model;
    let nf = m.n_free;
    let nc = m.contact_nodes.len();
    let nr = m.rigid_modes.len();
    let (zb, wb) = f.variables(m);
    let json_blocks = |b: Vec<Block>| -> Vec<Value> {
        b.iter().map(|b| json!({ "name": b.name, "start": b.start, "len": b.len, "meaning": b.meaning })).collect()
    };
    let (zb, wb) = (json_blocks(zb), json_blocks(wb));
    let n = lcp.n();
    let rows: Vec<Vec<f64>> = (0..n).map(|i| (0..n).map(|j| lcp.m[(i, j)]).collect()).collect();
    let dpn = m.dofs_per_node;
    let free_dofs: Vec<[usize; 2]> = {
        let mut v = vec![[0, 0]; nf];
        for (g, fi) in m.free_index.iter().enumerate() {
            if let Some(i) = fi {
                v[*i] = [g / dpn, g % dpn];
            }
        }
        v
    };
    let mut vertices = vec![[0usize, 0usize]; nc];
    for (k, c) in m.vertex_contact.iter().enumerate() {
        if let Some(c) = c {
            vertices[*c] = [k % (m.nx + 1), k / (m.nx + 1)];
        }
    }
    let basis: Option<Vec<&str>> =
        sol.info.basis.as_ref().map(|b| b.iter().map(|v| if *v == Basic::Z { "z" } else { "w" }).collect());
    let mut doc = json!({
        "schema": SCHEMA,
        "case": case,
        "formulation": f.number(),
        "n": n,
        "variables": { "z": zb, "w": wb },
        "M": rows,
        "q": lcp.q,
        "status": sol.status.as_str(),
        "solver": sol.solver.as_str(),
        "pivots": sol.pivots,
        "z": sol.z,
        "w": sol.w,
        "basis": basis,
        "scaling": sol.info.scaling.as_ref().map(|s| json!({ "row": s.row, "col": s.col, "q_scale": s.q_scale })),
        "model": {
            "theory": if m.element.name() == "kirchhoff-bfs" { "kirchhoff" } else { "mindlin" },
            "element": m.element.name(),
            "symmetry": m.mirror.name(),
            "copies": m.mirror.copies(),
            "region": m.region,
            "nx": m.nx,
            "ny": m.ny,
            "dofs_per_node": dpn,
            "dof_names": dof_names(m.element.name()),
            "nodes": m.nodes,
            "free_dofs": free_dofs,
            "contact_nodes": m.contact_nodes,
            "contact_vertices": vertices,
            "contact_weights": a.system.weights,
            "rigid_modes": nr,
        },
    });
    let layout = Layout::of(&doc);
    let (contact, degenerate) = layout.contact_and_degenerate(&doc);
    let obj = doc.as_object_mut().expect("object");
    let is_degenerate = !degenerate.is_empty();
    obj.insert("contact".into(), json!(contact));
    obj.insert("degenerate".into(), json!(degenerate));
    Some((doc, is_degenerate))
}

/// The unit classes of an LCP document's indices, from its `variables` and `model` blocks.
/// An index of a block over plate DOFs (`u_plus`, `u_minus`, `equilibrium`, …) is classed by
/// the block and the DOF component (`u_plus.w`, `u_plus.theta_x`, …), any other by its block.
#[derive(Debug, Clone, Default)]
struct Layout {
    /// class of each z index (columns of M)
    z: Vec<String>,
    /// class of each w index (rows of M, entries of q)
    w: Vec<String>,
    /// the z and w indices of the contact pressure r and of the weighted gap g
    r: Option<(char, usize, usize)>,
    g: Option<(char, usize, usize)>,
}

impl Layout {
    fn of(doc: &Value) -> Layout {
        let n = doc["n"].as_u64().unwrap_or(0) as usize;
        let names: Vec<&str> = doc["model"]["dof_names"]
            .as_array()
            .map_or(vec![], |a| a.iter().filter_map(Value::as_str).collect());
        let comps: Vec<usize> = doc["model"]["free_dofs"]
            .as_array()
            .map_or(vec![], |a| a.iter().map(|p| p[1].as_u64().unwrap_or(0) as usize).collect());
        let mut out = Layout { z: vec![String::new(); n], w: vec![String::new(); n], r: None, g: None };
        for (side, key) in [('z', "z"), ('w', "w")] {
            let Some(blocks) = doc["variables"][key].as_array() else { continue };
            for b in blocks {
                let name = b["name"].as_str().unwrap_or("?");
                let start = b["start"].as_u64().unwrap_or(0) as usize;
                let len = b["len"].as_u64().unwrap_or(0) as usize;
                let per_dof = PER_DOF_BLOCKS.contains(&name);
                for k in 0..len {
                    let class = if per_dof {
                        let c = comps.get(k).copied().unwrap_or(0);
                        format!("{name}.{}", names.get(c).copied().unwrap_or("?"))
                    } else {
                        name.to_string()
                    };
                    let v = if side == 'z' { &mut out.z } else { &mut out.w };
                    if let Some(slot) = v.get_mut(start + k) {
                        *slot = class;
                    }
                }
                match name {
                    "r" => out.r = Some((side, start, len)),
                    "g" => out.g = Some((side, start, len)),
                    _ => {}
                }
            }
        }
        out
    }

    /// Scales of z classes (max |z|) and of w classes (max |w|, |q|).
    fn scales(&self, doc: &Value) -> (BTreeMap<String, f64>, BTreeMap<String, f64>) {
        let mut sz = BTreeMap::new();
        let mut sw = BTreeMap::new();
        let get = |k: &str| -> Vec<f64> {
            doc[k].as_array().map_or(vec![], |a| a.iter().map(|v| v.as_f64().unwrap_or(0.0)).collect())
        };
        let (z, w, q) = (get("z"), get("w"), get("q"));
        for (i, c) in self.z.iter().enumerate() {
            let e = sz.entry(c.clone()).or_insert(0.0f64);
            *e = e.max(z.get(i).copied().unwrap_or(0.0).abs());
        }
        for (i, c) in self.w.iter().enumerate() {
            let e = sw.entry(c.clone()).or_insert(0.0f64);
            *e = e.max(w.get(i).copied().unwrap_or(0.0).abs()).max(q.get(i).copied().unwrap_or(0.0).abs());
        }
        (sz, sw)
    }

    /// The contact nodes with a positive reaction (beyond the degeneracy threshold), and the
    /// degenerate LCP indices.
    fn contact_and_degenerate(&self, doc: &Value) -> (Vec<usize>, Vec<usize>) {
        let (sz, sw) = self.scales(doc);
        let get = |k: &str| -> Vec<f64> {
            doc[k].as_array().map_or(vec![], |a| a.iter().map(|v| v.as_f64().unwrap_or(0.0)).collect())
        };
        let (z, w) = (get("z"), get("w"));
        let small = |v: f64, s: f64| v <= tol::DEGENERATE * s;
        let degenerate: Vec<usize> = (0..z.len().min(w.len()))
            .filter(|&i| small(z[i], sz[&self.z[i]]) && small(w[i], sw[&self.w[i]]))
            .collect();
        let contact = match self.r {
            Some((side, start, len)) => {
                let (v, s) = if side == 'z' { (&z, &sz) } else { (&w, &sw) };
                let classes = if side == 'z' { &self.z } else { &self.w };
                (0..len).filter(|&k| !small(v[start + k], s[&classes[start + k]])).collect()
            }
            None => vec![],
        };
        (contact, degenerate)
    }

    /// Contact-node indices whose LCP pair (r, g) is degenerate.
    fn degenerate_contact(&self, degenerate: &BTreeSet<usize>) -> BTreeSet<usize> {
        let mut out = BTreeSet::new();
        for (side, start, len) in [self.r, self.g].into_iter().flatten() {
            let _ = side;
            for k in 0..len {
                if degenerate.contains(&(start + k)) {
                    out.insert(k);
                }
            }
        }
        out
    }
}

/// The manifest: `{schema, cases: [{name, benchmark, purpose, files, formulation, lcp_order,
/// contact_nodes}], pending: [{name, reason}]}`.
pub fn manifest(g: &Generation) -> Value {
    let cases: Vec<Value> = g
        .cases
        .iter()
        .map(|c| {
            let mut files =
                vec![format!("scenes/{}.toml", c.case.name), format!("results/{}.json", c.case.name)];
            if c.lcp.is_some() {
                files.push(format!("lcp/{}.json", c.case.name));
            }
            json!({
                "name": c.case.name,
                "benchmark": c.case.benchmark,
                "purpose": c.case.purpose,
                "files": files,
                "formulation": c.result.solve.formulation,
                "lcp_order": c.result.solve.lcp_order,
                "contact_nodes": c.result.model.contact_nodes,
            })
        })
        .collect();
    let pending: Vec<Value> = g
        .pending
        .iter()
        .map(|p| json!({ "name": p.name, "reason": "half-space foundation not implemented yet (the engine refuses it as unsupported)" }))
        .collect();
    json!({ "schema": SCHEMA, "cases": cases, "pending": pending })
}

/// Scalars per line in the compact arrays of [`pretty`].
const PER_LINE: usize = 8;

/// Deterministic pretty JSON: objects with sorted keys, one per line; arrays of scalars on
/// compact lines of `PER_LINE` values; arrays of containers one element per line (arrays of
/// short scalar arrays, like `[x, y]` points, `PER_LINE` per line). Ends with a newline.
pub fn pretty(v: &Value) -> String {
    let mut s = String::new();
    write_value(&mut s, v, 0);
    s.push('\n');
    s
}

fn is_scalar(v: &Value) -> bool {
    !matches!(v, Value::Array(_) | Value::Object(_))
}

fn indent(s: &mut String, depth: usize) {
    s.push('\n');
    for _ in 0..depth {
        s.push_str("  ");
    }
}

fn write_value(s: &mut String, v: &Value, depth: usize) {
    match v {
        Value::Object(m) => {
            if m.is_empty() {
                s.push_str("{}");
                return;
            }
            s.push('{');
            let keys: BTreeSet<&String> = m.keys().collect();
            for (k, key) in keys.into_iter().enumerate() {
                if k > 0 {
                    s.push(',');
                }
                indent(s, depth + 1);
                s.push_str(&Value::String(key.clone()).to_string());
                s.push_str(": ");
                write_value(s, &m[key], depth + 1);
            }
            indent(s, depth);
            s.push('}');
        }
        Value::Array(a) if a.is_empty() => s.push_str("[]"),
        Value::Array(a) if a.iter().all(is_scalar) => {
            s.push('[');
            for (k, e) in a.iter().enumerate() {
                if k > 0 {
                    s.push(',');
                    if k % PER_LINE == 0 {
                        indent(s, depth + 1);
                    } else {
                        s.push(' ');
                    }
                }
                s.push_str(&e.to_string());
            }
            s.push(']');
        }
        Value::Array(a) => {
            let short =
                a.iter().all(|e| matches!(e, Value::Array(x) if x.len() <= 4 && x.iter().all(is_scalar)));
            s.push('[');
            for (k, e) in a.iter().enumerate() {
                if k > 0 {
                    s.push(',');
                }
                if !short || k % PER_LINE == 0 {
                    indent(s, depth + 1);
                } else {
                    s.push(' ');
                }
                write_value(s, e, depth + 1);
            }
            indent(s, depth);
            s.push(']');
        }
        _ => s.push_str(&v.to_string()),
    }
}

// ---------------------------------------------------------------------------------------------
// Writing

fn io_err(context: String) -> impl FnOnce(std::io::Error) -> Error {
    move |source| Error::Io { context, source }
}

/// The files of a generation, as (path relative to the golden directory, contents).
pub fn files(g: &Generation) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for c in &g.cases {
        out.push((format!("scenes/{}.toml", c.case.name), c.case.toml().to_string()));
        out.push((format!("results/{}.json", c.case.name), c.result_text.clone()));
        if let Some(t) = c.lcp_text() {
            out.push((format!("lcp/{}.json", c.case.name), t));
        }
    }
    out.push(("manifest.json".into(), pretty(&manifest(g))));
    out
}

/// Subdirectories of the golden directory that [`write()`] owns: every file in them is expected.
pub const SUBDIRS: &[&str] = &["scenes", "results", "lcp"];

/// Files in the owned subdirectories (relative paths, sorted).
fn existing_files(dir: &Path) -> Result<BTreeSet<String>, Error> {
    let mut out = BTreeSet::new();
    for sub in SUBDIRS {
        let d = dir.join(sub);
        if !d.is_dir() {
            continue;
        }
        for e in std::fs::read_dir(&d).map_err(io_err(format!("listing {}", d.display())))? {
            let e = e.map_err(io_err(format!("listing {}", d.display())))?;
            if e.path().is_file() {
                out.insert(format!("{sub}/{}", e.file_name().to_string_lossy()));
            }
        }
    }
    Ok(out)
}

/// Regenerate every golden file into `dir` (creating it and its subdirectories), remove files
/// of the owned subdirectories ([`SUBDIRS`]) that no case produces, and return the paths
/// written. `README.md` and anything else at the top level are left alone.
pub fn write(dir: &Path) -> Result<Vec<PathBuf>, Error> {
    let g = generate_all()?;
    write_generation(dir, &g)
}

/// [`write()`] with an existing generation.
pub fn write_generation(dir: &Path, g: &Generation) -> Result<Vec<PathBuf>, Error> {
    for sub in SUBDIRS {
        let d = dir.join(sub);
        std::fs::create_dir_all(&d).map_err(io_err(format!("creating {}", d.display())))?;
    }
    let files = files(g);
    let expected: BTreeSet<String> = files.iter().map(|(p, _)| p.clone()).collect();
    for stale in existing_files(dir)?.difference(&expected) {
        let p = dir.join(stale);
        std::fs::remove_file(&p).map_err(io_err(format!("removing {}", p.display())))?;
    }
    let mut written = Vec::new();
    for (rel, text) in files {
        let p = dir.join(&rel);
        std::fs::write(&p, text).map_err(io_err(format!("writing {}", p.display())))?;
        written.push(p);
    }
    Ok(written)
}

// ---------------------------------------------------------------------------------------------
// Comparison rules

/// How one JSON leaf (or subtree) is compared.
#[derive(Debug, Clone, PartialEq)]
pub enum Rule {
    /// equal values (strings, integers, booleans, structure; floats bit for bit)
    Exact,
    /// `|fresh − golden| ≤ tol · scale`, `scale` the largest magnitude of `class` in either
    /// document
    Relative {
        /// the tolerance
        tol: f64,
        /// the scale class
        class: String,
        /// the field family the report's class table lists it under (`deflection`, `M`,
        /// `z.g`, …)
        family: String,
    },
    /// exact unless the problem (or this index) is degenerate, then not compared
    ExactUnlessDegenerate,
    /// not compared (timings, round-off diagnostics, derived lists); the reason
    Ignored(&'static str),
}

/// A path segment.
#[derive(Debug, Clone, PartialEq)]
enum Seg {
    Key(String),
    Index(usize),
}

fn path_string(p: &[Seg]) -> String {
    let mut s = String::new();
    for seg in p {
        match seg {
            Seg::Key(k) => {
                if !s.is_empty() {
                    s.push('.');
                }
                s.push_str(k);
            }
            Seg::Index(i) => {
                let _ = write!(s, "[{i}]");
            }
        }
    }
    s
}

fn key_at(p: &[Seg], i: usize) -> &str {
    match p.get(i) {
        Some(Seg::Key(k)) => k,
        _ => "",
    }
}

fn index_at(p: &[Seg], i: usize) -> Option<usize> {
    match p.get(i) {
        Some(Seg::Index(k)) => Some(*k),
        _ => None,
    }
}

/// The rule for a path of a result JSON.
fn result_rule(p: &[Seg]) -> Rule {
    let rel = |class: &str| Rule::Relative { tol: tol::RESULT, class: class.into(), family: class.into() };
    match key_at(p, 0) {
        "solve" => match key_at(p, 1) {
            "seconds" => Rule::Ignored("timings (zeroed in golden files)"),
            "certificate" | "certificate_relative" | "balance" => Rule::Ignored("round-off diagnostics"),
            "pivots" => Rule::ExactUnlessDegenerate,
            _ => Rule::Exact,
        },
        "summary" => match key_at(p, 1) {
            "max_deflection" | "min_deflection" => rel("deflection"),
            "max_reaction" | "min_reaction" => rel("reaction"),
            "total_load" | "total_reaction" | "support_reaction" => rel("force"),
            "contact_area" | "tension_area" => rel("area"),
            "contact_fraction" | "tension_fraction" => rel("fraction"),
            "contact_boundary" => rel("coordinate"),
            _ => Rule::Exact,
        },
        "probes" | "profiles" => match key_at(p, 2) {
            "w" | "gap" => rel("deflection"),
            "reaction" => rel("reaction"),
            "mx" | "my" | "mxy" => rel("moment"),
            "qx" | "qy" => {
                Rule::Relative { tol: tol::RESULT_SHEAR, class: "shear".into(), family: "shear".into() }
            }
            "x" | "y" => rel("coordinate"),
            _ => Rule::Exact,
        },
        "model" if key_at(p, 1) == "half_space" => match key_at(p, 2) {
            "half_side" => rel("coordinate"),
            "rigid_settlement" | "rigid_punch_settlement" => rel("deflection"),
            "rigid_settlement_definition" => Rule::Exact,
            _ => rel("parameter"), // gamma: computed from the scene's numbers
        },
        _ => Rule::Exact,
    }
}

/// The rule for a path of an LCP document, given its layout.
fn lcp_rule(p: &[Seg], layout: &Layout) -> Rule {
    let class_of = |v: &[String], i: Option<usize>| i.and_then(|i| v.get(i)).cloned().unwrap_or_default();
    // the block name of a class (`u_plus.w` → `u_plus`)
    let block = |c: &str| c.split('.').next().unwrap_or("").to_string();
    let rel = |tol: f64, class: String, family: String| Rule::Relative { tol, class, family };
    match key_at(p, 0) {
        "M" => rel(
            tol::LCP_DATA,
            format!("M[{}][{}]", class_of(&layout.w, index_at(p, 1)), class_of(&layout.z, index_at(p, 2))),
            "M".into(),
        ),
        "q" | "w" => {
            let c = class_of(&layout.w, index_at(p, 1));
            let t = if key_at(p, 0) == "q" { tol::LCP_DATA } else { tol::LCP_SOLUTION };
            rel(t, format!("w.{c}"), format!("{}.{}", key_at(p, 0), block(&c)))
        }
        "z" => {
            let c = class_of(&layout.z, index_at(p, 1));
            rel(tol::LCP_SOLUTION, format!("z.{c}"), format!("z.{}", block(&c)))
        }
        "basis" | "pivots" => Rule::ExactUnlessDegenerate,
        "degenerate" => Rule::Ignored("derived from z and w"),
        "model" => match key_at(p, 1) {
            "nodes" | "region" => rel(tol::GEOMETRY, "model.nodes".into(), "model.nodes".into()),
            "contact_weights" => {
                rel(tol::GEOMETRY, "model.contact_weights".into(), "model.contact_weights".into())
            }
            _ => Rule::Exact,
        },
        _ => Rule::Exact,
    }
}

// ---------------------------------------------------------------------------------------------
// Report

/// The worst deviation found in a file, or one beyond tolerance.
#[derive(Debug, Clone, PartialEq)]
pub struct Deviation {
    /// JSON path (`profiles.x-axis.w[3]`, `M[4][7]`), or a description for structure
    pub path: String,
    /// golden value as text
    pub golden: String,
    /// regenerated value as text
    pub fresh: String,
    /// `|fresh − golden| / scale` (∞ for a structural or exact-rule difference)
    pub deviation: f64,
    /// the tolerance at that path (0 for exact rules)
    pub tolerance: f64,
}

/// Outcome of one file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileStatus {
    /// every value within tolerance
    Pass,
    /// some value beyond tolerance, or a structural difference
    Fail,
    /// expected but absent
    Missing,
    /// present but no case produces it
    Extra,
    /// the file could not be read or parsed, or the case could not be regenerated
    Error,
}

/// One row of the report.
#[derive(Debug, Clone)]
pub struct FileReport {
    /// path relative to the golden directory
    pub file: String,
    /// outcome
    pub status: FileStatus,
    /// number of values compared
    pub compared: usize,
    /// largest `deviation / tolerance` among the toleranced values, with its deviation
    pub worst: Option<Deviation>,
    /// differences beyond tolerance (at most [`MAX_LISTED`] kept; `failures_total` counts all)
    pub failures: Vec<Deviation>,
    /// number of differences beyond tolerance
    pub failures_total: usize,
    /// free text (an error message, what was skipped)
    pub note: String,
}

/// Differences kept per file in [`FileReport::failures`].
pub const MAX_LISTED: usize = 8;

/// Largest deviation per scale class across all files.
#[derive(Debug, Clone, PartialEq)]
pub struct ClassMax {
    /// the class, prefixed by the file kind (`result.deflection`, `lcp.z.g`, …)
    pub class: String,
    /// largest relative deviation
    pub deviation: f64,
    /// its tolerance
    pub tolerance: f64,
    /// values compared
    pub compared: usize,
}

/// The report of [`check`].
#[derive(Debug, Clone, Default)]
pub struct Report {
    /// one row per expected or extra file
    pub files: Vec<FileReport>,
    /// largest deviation per class
    pub classes: Vec<ClassMax>,
    /// problems that are not about one file (a pending scene that now runs)
    pub problems: Vec<String>,
    /// notes (pending scenes still refused as expected)
    pub notes: Vec<String>,
}

impl Report {
    /// `true` when every file passed and there is no problem.
    pub fn passed(&self) -> bool {
        self.problems.is_empty() && self.files.iter().all(|f| f.status == FileStatus::Pass)
    }

    /// The files that did not pass.
    pub fn failed(&self) -> Vec<&FileReport> {
        self.files.iter().filter(|f| f.status != FileStatus::Pass).collect()
    }

    /// The report as text: a table of files with their largest deviation, a table of the
    /// largest deviation per field class, then the differences and problems.
    pub fn table(&self) -> String {
        let mut s = String::new();
        let w = self.files.iter().map(|f| f.file.len()).max().unwrap_or(4).max(4);
        let _ = writeln!(
            s,
            "{:<w$}  {:<7}  {:>8}  {:>10}  {:>8}  worst at",
            "file", "status", "values", "max dev", "tol"
        );
        for f in &self.files {
            let status = match f.status {
                FileStatus::Pass => "ok",
                FileStatus::Fail => "FAIL",
                FileStatus::Missing => "MISSING",
                FileStatus::Extra => "EXTRA",
                FileStatus::Error => "ERROR",
            };
            let (dev, tolerance, at) = match &f.worst {
                Some(d) => (fmt_dev(d.deviation), fmt_dev(d.tolerance), d.path.clone()),
                None => ("-".into(), "-".into(), String::new()),
            };
            let _ = writeln!(
                s,
                "{:<w$}  {status:<7}  {:>8}  {dev:>10}  {tolerance:>8}  {at}",
                f.file, f.compared
            );
        }
        if !self.classes.is_empty() {
            let cw = self.classes.iter().map(|c| c.class.len()).max().unwrap_or(5).max(5);
            let _ = writeln!(s, "\n{:<cw$}  {:>8}  {:>10}  {:>8}", "class", "values", "max dev", "tol");
            for c in &self.classes {
                let _ = writeln!(
                    s,
                    "{:<cw$}  {:>8}  {:>10}  {:>8}",
                    c.class,
                    c.compared,
                    fmt_dev(c.deviation),
                    fmt_dev(c.tolerance)
                );
            }
        }
        for f in self.failed() {
            let _ = writeln!(
                s,
                "\n{}: {:?}{}",
                f.file,
                f.status,
                if f.note.is_empty() { String::new() } else { format!(" ({})", f.note) }
            );
            for d in &f.failures {
                let _ = writeln!(
                    s,
                    "  {}: golden {} fresh {} (deviation {} > tolerance {})",
                    d.path,
                    d.golden,
                    d.fresh,
                    fmt_dev(d.deviation),
                    fmt_dev(d.tolerance)
                );
            }
            if f.failures_total > f.failures.len() {
                let _ = writeln!(s, "  … {} more", f.failures_total - f.failures.len());
            }
        }
        for n in &self.notes {
            let _ = writeln!(s, "\nnote: {n}");
        }
        for p in &self.problems {
            let _ = writeln!(s, "\nproblem: {p}");
        }
        let bad = self.failed().len();
        let _ = writeln!(
            s,
            "\n{}: {} files, {} not passing, {} other problems",
            if self.passed() { "golden check passed" } else { "golden check FAILED" },
            self.files.len(),
            bad,
            self.problems.len()
        );
        s
    }
}

fn fmt_dev(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.is_infinite() {
        "inf".into()
    } else {
        format!("{v:.2e}")
    }
}

/// Accumulates the comparison of one file.
struct Cmp<'a> {
    file: FileReport,
    rule: &'a dyn Fn(&[Seg]) -> Rule,
    scales: BTreeMap<String, f64>,
    /// degenerate problem: `ExactUnlessDegenerate` leaves are skipped unless indexed …
    degenerate_problem: bool,
    /// … and indexed ones (`basis[i]`) are skipped for these indices
    degenerate_index: BTreeSet<usize>,
    prefix: &'static str,
    classes: BTreeMap<String, ClassMax>,
    worst_ratio: f64,
}

impl<'a> Cmp<'a> {
    fn new(file: &str, prefix: &'static str, rule: &'a dyn Fn(&[Seg]) -> Rule) -> Self {
        Cmp {
            file: FileReport {
                file: file.into(),
                status: FileStatus::Pass,
                compared: 0,
                worst: None,
                failures: vec![],
                failures_total: 0,
                note: String::new(),
            },
            rule,
            scales: BTreeMap::new(),
            degenerate_problem: false,
            degenerate_index: BTreeSet::new(),
            prefix,
            classes: BTreeMap::new(),
            worst_ratio: -1.0,
        }
    }

    fn collect_scales(&mut self, v: &Value, path: &mut Vec<Seg>) {
        match v {
            Value::Object(m) => {
                for (k, e) in m {
                    path.push(Seg::Key(k.clone()));
                    self.collect_scales(e, path);
                    path.pop();
                }
            }
            Value::Array(a) => {
                for (i, e) in a.iter().enumerate() {
                    path.push(Seg::Index(i));
                    self.collect_scales(e, path);
                    path.pop();
                }
            }
            Value::Number(n) => {
                if let Rule::Relative { class, .. } = (self.rule)(path) {
                    let e = self.scales.entry(class).or_insert(0.0);
                    *e = e.max(n.as_f64().unwrap_or(0.0).abs());
                }
            }
            _ => {}
        }
    }

    fn fail(&mut self, d: Deviation) {
        self.file.status = FileStatus::Fail;
        self.file.failures_total += 1;
        if self.file.failures.len() < MAX_LISTED {
            self.file.failures.push(d);
        }
    }

    fn structure(&mut self, path: &[Seg], golden: &Value, fresh: &Value, what: &str) {
        self.fail(Deviation {
            path: format!("{} ({what})", path_string(path)),
            golden: short(golden),
            fresh: short(fresh),
            deviation: f64::INFINITY,
            tolerance: 0.0,
        });
    }

    fn compare(&mut self, golden: &Value, fresh: &Value, path: &mut Vec<Seg>) {
        let rule = (self.rule)(path);
        if let Rule::Ignored(_) = rule {
            return;
        }
        if rule == Rule::ExactUnlessDegenerate && is_scalar(golden) && is_scalar(fresh) {
            let indexed = path.iter().rev().find_map(|s| if let Seg::Index(i) = s { Some(*i) } else { None });
            let skip = match indexed {
                Some(i) => self.degenerate_index.contains(&i),
                None => self.degenerate_problem,
            };
            if skip {
                return;
            }
        }
        match (golden, fresh) {
            (Value::Object(a), Value::Object(b)) => {
                for k in a.keys().chain(b.keys().filter(|k| !a.contains_key(*k))).collect::<BTreeSet<_>>() {
                    path.push(Seg::Key(k.clone()));
                    match (a.get(k), b.get(k)) {
                        (Some(x), Some(y)) => self.compare(x, y, path),
                        (Some(x), None) => {
                            if !matches!((self.rule)(path), Rule::Ignored(_)) {
                                self.structure(
                                    path,
                                    x,
                                    &Value::Null,
                                    "key missing in the regenerated document",
                                )
                            }
                        }
                        (None, Some(y)) => {
                            if !matches!((self.rule)(path), Rule::Ignored(_)) {
                                self.structure(path, &Value::Null, y, "key missing in the golden file")
                            }
                        }
                        (None, None) => {}
                    }
                    path.pop();
                }
            }
            (Value::Array(a), Value::Array(b)) => {
                if a.len() != b.len() {
                    let what =
                        format!("array length {} in the golden file, {} regenerated", a.len(), b.len());
                    self.structure(path, golden, fresh, &what);
                    return;
                }
                for (i, (x, y)) in a.iter().zip(b).enumerate() {
                    path.push(Seg::Index(i));
                    self.compare(x, y, path);
                    path.pop();
                }
            }
            (Value::Number(x), Value::Number(y)) => {
                self.file.compared += 1;
                let (x, y) = (x.as_f64().unwrap_or(f64::NAN), y.as_f64().unwrap_or(f64::NAN));
                match rule {
                    Rule::Relative { tol, class, family } => {
                        let scale = self.scales.get(&class).copied().unwrap_or(0.0);
                        let diff = (x - y).abs();
                        let dev = if diff == 0.0 {
                            0.0
                        } else if scale > 0.0 {
                            diff / scale
                        } else {
                            f64::INFINITY
                        };
                        let key = format!("{}.{family}", self.prefix);
                        let c = self.classes.entry(key.clone()).or_insert(ClassMax {
                            class: key,
                            deviation: 0.0,
                            tolerance: tol,
                            compared: 0,
                        });
                        c.compared += 1;
                        c.deviation = c.deviation.max(dev);
                        let d = Deviation {
                            path: path_string(path),
                            golden: x.to_string(),
                            fresh: y.to_string(),
                            deviation: dev,
                            tolerance: tol,
                        };
                        let ratio = dev / tol;
                        if ratio > self.worst_ratio && dev > 0.0 {
                            self.worst_ratio = ratio;
                            self.file.worst = Some(d.clone());
                        }
                        if dev.is_nan() || tol.is_nan() || dev > tol {
                            self.fail(d);
                        }
                    }
                    _ => {
                        if x != y {
                            self.fail(Deviation {
                                path: path_string(path),
                                golden: x.to_string(),
                                fresh: y.to_string(),
                                deviation: f64::INFINITY,
                                tolerance: 0.0,
                            });
                        }
                    }
                }
            }
            (a, b) => {
                let same_kind = std::mem::discriminant(a) == std::mem::discriminant(b);
                if !is_scalar(a) || !is_scalar(b) || !same_kind {
                    self.structure(path, a, b, "different JSON types");
                } else {
                    self.file.compared += 1;
                    if a != b {
                        self.fail(Deviation {
                            path: path_string(path),
                            golden: short(a),
                            fresh: short(b),
                            deviation: f64::INFINITY,
                            tolerance: 0.0,
                        });
                    }
                }
            }
        }
    }

    fn run(mut self, golden: &Value, fresh: &Value) -> (FileReport, Vec<ClassMax>) {
        self.collect_scales(golden, &mut vec![]);
        self.collect_scales(fresh, &mut vec![]);
        self.compare(golden, fresh, &mut vec![]);
        (self.file, self.classes.into_values().collect())
    }
}

fn short(v: &Value) -> String {
    let s = v.to_string();
    if s.chars().count() > 60 {
        format!("{}…", s.chars().take(60).collect::<String>())
    } else {
        s
    }
}

fn error_row(file: &str, status: FileStatus, note: String) -> FileReport {
    FileReport {
        file: file.into(),
        status,
        compared: 0,
        worst: None,
        failures: vec![],
        failures_total: 0,
        note,
    }
}

/// Compare a result JSON `candidate` (a regenerated case, or a port's output) with the golden
/// text, by the rules of golden/README.md; `degenerate`: the candidate's LCP is degenerate, so
/// `solve.pivots` is not compared. Returns the file's row and its per-family maxima.
pub fn compare_result_text(
    file: &str,
    golden: &str,
    candidate: &str,
    degenerate: bool,
) -> (FileReport, Vec<ClassMax>) {
    let parse = |t: &str, what: &str| {
        serde_json::from_str::<Value>(t).map_err(|e| format!("{what}: invalid JSON: {e}"))
    };
    let (golden, fresh) = match (parse(golden, "golden file"), parse(candidate, "candidate")) {
        (Ok(g), Ok(f)) => (g, f),
        (Err(e), _) | (_, Err(e)) => return (error_row(file, FileStatus::Error, e), vec![]),
    };
    let rule = result_rule;
    let mut cmp = Cmp::new(file, "result", &rule);
    cmp.degenerate_problem = degenerate;
    cmp.run(&golden, &fresh)
}

/// Compare an LCP document `candidate` ([`lcp_document`], or a port's file of the same schema)
/// with the golden text, by the rules of golden/README.md. Returns the file's row and its
/// per-family maxima.
pub fn compare_lcp_text(file: &str, text: &str, candidate: &Value) -> (FileReport, Vec<ClassMax>) {
    let fresh = candidate;
    let mut golden: Value = match serde_json::from_str(text) {
        Ok(v) => v,
        Err(e) => return (error_row(file, FileStatus::Error, format!("invalid JSON: {e}")), vec![]),
    };
    let mut fresh = fresh.clone();
    let layout = Layout::of(&fresh);
    let indices = |v: &Value, k: &str| -> BTreeSet<usize> {
        v[k].as_array()
            .map_or(BTreeSet::new(), |a| a.iter().filter_map(|x| x.as_u64()).map(|x| x as usize).collect())
    };
    let degenerate: BTreeSet<usize> =
        indices(&golden, "degenerate").union(&indices(&fresh, "degenerate")).copied().collect();
    // the contact set: compared as a set, leaving out contact nodes whose pair is degenerate
    let skip = layout.degenerate_contact(&degenerate);
    let (gc, fc) = (indices(&golden, "contact"), indices(&fresh, "contact"));
    let differ: Vec<usize> = gc.symmetric_difference(&fc).filter(|k| !skip.contains(k)).copied().collect();
    for v in [&mut golden, &mut fresh] {
        if let Some(o) = v.as_object_mut() {
            o.remove("contact");
        }
    }
    let rule = |p: &[Seg]| lcp_rule(p, &layout);
    let mut cmp = Cmp::new(file, "lcp", &rule);
    cmp.degenerate_problem = !degenerate.is_empty();
    cmp.degenerate_index = degenerate.clone();
    let (mut row, classes) = cmp.run(&golden, &fresh);
    row.compared += 1;
    if !differ.is_empty() {
        row.status = FileStatus::Fail;
        row.failures_total += 1;
        row.failures.insert(
            0,
            Deviation {
                path: "contact".into(),
                golden: format!("{gc:?}"),
                fresh: format!("{fc:?}"),
                deviation: f64::INFINITY,
                tolerance: 0.0,
            },
        );
        row.failures.truncate(MAX_LISTED);
    }
    if !degenerate.is_empty() {
        row.note = format!(
            "{} degenerate indices: their basis entries and the pivot count not compared",
            degenerate.len()
        );
    }
    (row, classes)
}

/// Check the golden directory `dir` against a fresh regeneration of every case.
pub fn check(dir: &Path) -> Result<Report, Error> {
    let g = generate_all()?;
    check_generation(dir, &g)
}

/// [`check`] with an existing generation (tests regenerate once and check several directories).
pub fn check_generation(dir: &Path, g: &Generation) -> Result<Report, Error> {
    let mut report = Report::default();
    let mut classes: BTreeMap<String, ClassMax> = BTreeMap::new();
    let mut merge = |cs: Vec<ClassMax>| {
        for c in cs {
            let e = classes.entry(c.class.clone()).or_insert(ClassMax {
                deviation: 0.0,
                compared: 0,
                ..c.clone()
            });
            e.deviation = e.deviation.max(c.deviation);
            e.compared += c.compared;
        }
    };
    let expected: BTreeSet<String> = files(g).into_iter().map(|(p, _)| p).collect();
    let present = existing_files(dir)?;
    let read = |rel: &str| -> Result<Option<String>, Error> {
        let p = dir.join(rel);
        match std::fs::read_to_string(&p) {
            Ok(t) => Ok(Some(t)),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
            Err(e) => Err(Error::Io { context: format!("reading {}", p.display()), source: e }),
        }
    };
    for c in &g.cases {
        let name = c.case.name;
        // scene: parsed and compared as a Scene
        let rel = format!("scenes/{name}.toml");
        report.files.push(match read(&rel)? {
            None => error_row(&rel, FileStatus::Missing, String::new()),
            Some(t) => match Scene::from_toml_str(&t) {
                Err(e) => error_row(&rel, FileStatus::Error, format!("does not parse: {e}")),
                Ok(s) if s == c.scene => {
                    FileReport { compared: 1, ..error_row(&rel, FileStatus::Pass, String::new()) }
                }
                Ok(_) => FileReport {
                    compared: 1,
                    failures_total: 1,
                    failures: vec![Deviation {
                        path: "scene".into(),
                        golden: "the file's scene".into(),
                        fresh: format!("the case's scene ({})", c.case.name),
                        deviation: f64::INFINITY,
                        tolerance: 0.0,
                    }],
                    ..error_row(&rel, FileStatus::Fail, "the scene differs from the case's scene".into())
                },
            },
        });
        let rel = format!("results/{name}.json");
        match read(&rel)? {
            None => report.files.push(error_row(&rel, FileStatus::Missing, String::new())),
            Some(t) => {
                let (row, cs) = compare_result_text(&rel, &t, &c.result_text, c.degenerate);
                merge(cs);
                report.files.push(row);
            }
        }
        if let Some(doc) = &c.lcp {
            let rel = format!("lcp/{name}.json");
            match read(&rel)? {
                None => report.files.push(error_row(&rel, FileStatus::Missing, String::new())),
                Some(t) => {
                    let (row, cs) = compare_lcp_text(&rel, &t, doc);
                    merge(cs);
                    report.files.push(row);
                }
            }
        }
    }
    // manifest: exact
    let rel = "manifest.json";
    let fresh = manifest(g);
    report.files.push(match read(rel)? {
        None => error_row(rel, FileStatus::Missing, String::new()),
        Some(t) => match serde_json::from_str::<Value>(&t) {
            Err(e) => error_row(rel, FileStatus::Error, format!("invalid JSON: {e}")),
            Ok(golden) => {
                let rule = |_: &[Seg]| Rule::Exact;
                Cmp::new(rel, "manifest", &rule).run(&golden, &fresh).0
            }
        },
    });
    for extra in present.difference(&expected) {
        report.files.push(error_row(extra, FileStatus::Extra, "no golden case produces this file".into()));
    }
    for p in &g.pending {
        match &p.state {
            Ok(m) => {
                report.notes.push(format!("pending scene {}: still refused as unsupported ({m})", p.name))
            }
            Err(m) => report.problems.push(format!("pending scene {}: {m}", p.name)),
        }
    }
    report.classes = classes.into_values().collect();
    Ok(report)
}
