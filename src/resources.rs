//! Memory guard: a scene is sized before anything large is allocated, and refused with the
//! estimate when it would exceed the budget — never attempted until the machine runs out.
//!
//! Estimates (bytes, 8 per `f64`):
//! * assembly: the lower triangle of $K$ (at most $n_e\, n_{de}^2/2$ entries of 17 bytes while
//!   assembled), the node graph of its nested-dissection ordering (at most $n_e\, n_{ne}^2$
//!   entries of 8, $n_{ne}$ nodes per element),
//!   the triplets of $A$ and $T$ (24 bytes per entry) and the pairs they are compressed
//!   through (16); for an elastic half-space $T$ is dense: its $n_c^2$ triplets and pairs (the
//!   dense matrix they are copied from, 8 bytes per entry, is freed before the pairs exist);
//! * sparse factorization: the fill of the $LDL^\top$ factor of the saddle matrix under nested
//!   dissection,
//!   $n \cdot k(\log_2 n - c)$ entries ([`factor_entries_per_row`], measured), 8 bytes each
//!   per factorization alive at once (two for a tensionless scene: they share one symbolic
//!   analysis) plus a fifth of that once (the numeric workspace, [`FACTOR_WORKSPACE`]); a
//!   dense $T$ adds its dense block;
//! * LCP: the dense $M$ ($n^2$), the solver's working matrix ($n^2$) and its equilibrated copy
//!   ($n^2$), plus the dense right-hand-side blocks of the condensation.
//!
//! The budget is half of the machine's physical memory (`/proc/meminfo`, else 8 GiB), or the
//! value of the environment variable `TENSIONLESS_MEMORY_MB`, or `--memory-mb` on the command line.

use crate::model::Model;
use crate::Error;

/// Bytes the engine may use.
pub fn default_budget() -> u64 {
    if let Some(mb) = std::env::var("TENSIONLESS_MEMORY_MB").ok().and_then(|v| v.trim().parse::<f64>().ok()) {
        if mb > 0.0 {
            return (mb * 1024.0 * 1024.0) as u64;
        }
    }
    let total = std::fs::read_to_string("/proc/meminfo").ok().and_then(|s| {
        s.lines()
            .find(|l| l.starts_with("MemTotal:"))
            .and_then(|l| l.split_whitespace().nth(1))
            .and_then(|kb| kb.parse::<u64>().ok())
            .map(|kb| kb * 1024)
    });
    total.map_or(8 << 30, |t| t / 2)
}

/// Estimated memory of the stages of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// bytes of the assembly (triplets, dense half-space T)
    pub assembly: u64,
    /// bytes of the sparse factorization
    pub factorization: u64,
    /// dense LCP of the chosen formulation (0 when no LCP is needed)
    pub lcp: u64,
}

/// The resident memory of the process before the analysis allocates anything (the binary, the
/// standard library's and the allocator's buffers, the main thread's stack): Table 1 by
/// formulation 3 peaks at 7.6 MiB in all, formulation 2 at 8.4 MiB, the embedded default scene
/// at 12 MiB; so 8 MiB. Without it the estimate of the default scene was half its peak.
pub const PROCESS_BYTES: u64 = 8 << 20;

impl Estimate {
    /// Sum of the stages and the process itself ([`PROCESS_BYTES`]).
    pub fn total(&self) -> u64 {
        self.assembly + self.factorization + self.lcp + PROCESS_BYTES
    }
}

fn gb(b: u64) -> f64 {
    b as f64 / (1u64 << 30) as f64
}

/// The sizes an estimate needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Counts {
    /// elements of the modelled part
    pub elements: u64,
    /// DOFs per element
    pub element_dofs: u64,
    /// DOFs per node (3 Mindlin, 4 Kirchhoff BFS)
    pub dofs_per_node: u64,
    /// free DOFs
    pub dofs: u64,
    /// contact nodes
    pub contact_nodes: u64,
}

/// Entries per row of the sparse factor L of the saddle matrix of order `n` (the plate ordered
/// by nested dissection of the mesh, each contact row after its node:
/// [`crate::factorization::Ldlt::with_anchors`]), fitted on the paper's square plates (ex33,
/// full, symmetry none, every contact node in the set — the largest factor of a run):
/// $k\,(\log_2 n - c)$ with $k = 16.5$, $c = 3.3$ for Mindlin Q8 (measured 211 / 239 / 264 /
/// 267 at n = 101k / 275k / 629k / 1.09M, 280 at 1.09M as two halves,
/// [`crate::factorization::halves`]; the fit 220 / 244 / 263 / 277) and $k = 20.5$, $c = 5.9$
/// for Kirchhoff BFS (measured 193 / 233 at n = 51k / 202k; the fit 199 / 240). Before issue 28
/// the rule was $28(\log_2 n - 7.5)$ for both, fitted under AMD: 1.3× the factor at 1.09M.
pub fn factor_entries_per_row(n: u64, dofs_per_node: u64) -> f64 {
    let (k, c) = if dofs_per_node == 3 { (16.5, 3.3) } else { (20.5, 5.9) };
    (k * ((n.max(2) as f64).log2() - c)).max(2.0 * dofs_per_node as f64).min(n as f64)
}

/// The numeric factorization's workspace (faer's supernodal $LDL^\top$: the update matrices of
/// the largest fronts) as a fraction of the factor's values: 375 MB beside 1.88 GB at ex33
/// 330² (heaptrack, issue 28), so a fifth.
pub const FACTOR_WORKSPACE: f64 = 0.2;

/// Estimate of the assembly and factorizations from the sizes; `dense_t` when the foundation's
/// flexibility matrix is dense (elastic half-space), `factors` the sparse factorizations alive
/// at once (1 bilateral or without foundation; 2 for a tensionless scene: the bilateral one and
/// the active-set or polish one).
pub fn estimate_counts(c: &Counts, dense_t: bool, factors: u64) -> Estimate {
    let (ne, nde, nc) = (c.elements, c.element_dofs, c.contact_nodes);
    let n = c.dofs + nc;
    // K's lower triangle (at most half the element entries: row 8 + value 8 + a mark 1 byte
    // while assembled, src/assembly/stiffness.rs), the plate ordering's node graph (each
    // element's node pairs, both directions, 8 bytes each) and its copy of the element node
    // lists, A and T triplets (24) and the saddle compression's pairs of them (16)
    let npe = nde / c.dofs_per_node.max(1);
    let graph = ne * npe * npe * 8 + ne * npe * 8;
    let mut assembly = ne * nde * nde / 2 * 17 + graph + ne * 4 * nde * (24 + 16) + ne * 16 * 24;
    // per factor: L's values (8 bytes per entry), the compressed lower triangle, the rigid-mode
    // columns Y; once (the factors share their symbolic analysis): the supernodal workspace
    // ([`FACTOR_WORKSPACE`]) and L's row indices (a supernode's rows are stored once for all
    // its columns: 38 MB at 330², counted in the workspace's margin)
    let fill = (n as f64 * factor_entries_per_row(n, c.dofs_per_node)) as u64;
    let workspace = (fill as f64 * 8.0 * FACTOR_WORKSPACE) as u64;
    let mut factorization = fill * 8 * factors + workspace + factors * (ne * nde * nde * 8 + n * 8 * 8);
    if dense_t {
        // its triplets (24 bytes per entry) and the pairs they are compressed through (16); the
        // dense matrix they are copied from (8) is freed before the pairs exist
        assembly += nc * nc * (24 + 16);
        // the condensation's dense Schur complement becomes the LCP's M (counted there,
        // [`lcp_bytes`]); beyond it only its workspace (W = L_tt |D_tt|^½, 8 bytes per entry)
        factorization += factors * nc * nc * 8;
    }
    Estimate { assembly, factorization, lcp: 0 }
}

/// Entries per row of the factor $L$ of a free plate's pinned $K$ under the mesh's nested
/// dissection (the matrix-free half-space path's one factorization, as two halves:
/// [`crate::formulation::f2::PinnedInverse`]): $16.3\,(\log_2 n - 5.7)$ for Kirchhoff BFS
/// (measured on ex32-point-g300's full square plate: 127.5 / 168.2 / 200.4 / 233.4 at n = 16.9k
/// / 66.6k / 264k / 1.05M DOFs; the fit 136 / 168 / 201 / 233) and $16.3\,(\log_2 n - 5.55)$ for
/// Mindlin Q8 (157.1 / 189.4 at 37.6k / 149k). The orderings are deterministic, so these are
/// properties of the meshes, not of the machine. (Under AMD, before issue 28's sixth pass:
/// 15.9 (log₂ n − 6.2) for BFS, 231 M entries at 512² against 246 M now.)
pub fn nd_fill_per_row(n: u64, dofs_per_node: u64) -> f64 {
    let l = (n.max(2) as f64).log2();
    let k = if dofs_per_node == 4 { 16.3 * (l - 5.7) } else { 16.3 * (l - 5.55) };
    k.max(2.0 * dofs_per_node as f64).min(n as f64)
}

/// Estimate of a run by the matrix-free half-space path ([`crate::formulation::matrix_free`]):
/// no $n_c^2$ array and one sparse factorization, so [`estimate_counts`]'s terms do not apply
/// (they assume the saddle matrix's $LDL^\top$ and two factorizations alive: 2.6× the measured
/// peak at 256² before issue 28). `full_cells` are the full plate's grid cells (the FFT grid
/// covers the mirrored parts too). The peak is the fine factorization's; bytes of what is alive
/// then (heaptrack at 256² and 512², issue 28's sixth pass):
/// * **assembly** (what the system holds through the solve): [`MATRIX_FREE_FIXED`]; $K$'s
///   compressed lower triangle,
///   16 per entry ($18.5$ entries per DOF for Kirchhoff BFS — a row couples the 9 nodes' 36 DOFs
///   of a regular grid —, 23 for Mindlin Q8, measured 22.4–22.6); $A$'s triplets, each entry once
///   (24 bytes; 30 entries per contact node for BFS, 21 for Q8, measured 29.5–29.9 and 20.5); the
///   FFT operator, 448 per full cell (its kernel spectra, 10 of the padded $2f_x \times 2f_y$
///   grid's on half the frequencies at 16 bytes per complex value, 320, and the transform buffers
///   alive before the first product); 32 vectors of $n_f + n_c$ values (the model, the
///   iteration's, the refinement's, the fields);
/// * **factorization**: the two halves' copies of the pinned $K$ (22 per lower entry: the
///   separator's columns in both) and $L$, 9.6 per entry of [`nd_fill_per_row`] (8 for its
///   values, the rest the symbolic structure and the numeric workspace; measured 9.4 at 256²,
///   9.6 at 512²);
/// * **the coarse plate** of the iteration's operator
///   ([`crate::formulation::matrix_free_coarse::CoarsePlate`], held through the fine
///   factorization): $1/16$ of the factorization's bytes (a mesh 4 times coarser; the 2 times
///   coarser one is chosen only on meshes whose side is at most $8\ell$, small ones).
///
/// Measured peak (whole process, `peak_memory_mb`) against this estimate on ex32-point-g300's
/// full plate, MiB (issue 28, sixth pass; benches/README-half-space.md): see the table there.
/// Before it (the AMD factor, a copy of the pinned K, A's duplicated triplets and their column
/// copy, the 16 full kernel spectra): 256² 1089 / 1182, 512² 4361–4371 / 5094.
pub fn estimate_matrix_free(c: &Counts, full_cells: u64) -> Estimate {
    let (nf, nc) = (c.dofs, c.contact_nodes);
    let bfs = c.dofs_per_node == 4;
    let lower = (nf as f64 * if bfs { 18.5 } else { 23.0 }) as u64;
    let a_per_node = if bfs { 30 } else { 21 };
    let fill = (nf as f64 * nd_fill_per_row(nf, c.dofs_per_node)) as u64;
    let assembly =
        MATRIX_FREE_FIXED + 16 * lower + 24 * a_per_node * nc + 448 * full_cells + 32 * 8 * (nf + nc);
    let factorization = 22 * lower + (9.6 * fill as f64) as u64;
    // Q8 meshes: nested dissection's fill moves by ±8 % between sizes around the fitted law
    // (ex32-point-g300 as Mindlin, full plates: this estimate with a sixteenth over the factor
    // was 0.96, 0.93, 1.03 of the peak at 64², 128², 160²; with a fifth 0.97, 1.01, 1.12;
    // issue 28), so their factor and workspace get a fifth more
    let factorization = factorization + factorization / if bfs { 16 } else { 5 };
    Estimate { assembly, factorization, lcp: 0 }
}

/// What the matrix-free path's process holds beyond its arrays and [`PROCESS_BYTES`] (the
/// threads' stacks, the FFT plans, pages the allocator keeps): the resident peak less the heap's
/// peak (heaptrack) was 35 MiB at 128², the estimate without it 22–27 MiB short of the peak at
/// 64² and 128² (issue 28, sixth pass).
pub const MATRIX_FREE_FIXED: u64 = 24 << 20;

/// [`estimate_matrix_free`] of a model.
pub fn estimate_matrix_free_model(model: &Model) -> Estimate {
    let copies = (if model.mirror.x { 2 } else { 1 }) * (if model.mirror.y { 2 } else { 1 });
    estimate_matrix_free(&model_counts(model), model.elements.len() as u64 * copies)
}

fn model_counts(model: &Model) -> Counts {
    Counts {
        elements: model.elements.len() as u64,
        element_dofs: (model.element.node_ref_coords().len() * model.dofs_per_node) as u64,
        dofs_per_node: model.dofs_per_node as u64,
        dofs: model.n_free as u64,
        contact_nodes: model.contact_nodes.len() as u64,
    }
}

/// Estimate the assembly and one factorization of a model ([`estimate_counts`]).
pub fn estimate_model(model: &Model, dense_t: bool) -> Estimate {
    estimate_run(model, dense_t, 1)
}

/// Estimate the assembly and factorizations of a run on a model with `factors` sparse
/// factorizations alive at once ([`estimate_counts`]): 2 for a tensionless run that starts from
/// the bilateral factorization (it stays alive while the LCP path or the active set factorizes
/// a contact set), 1 for a bilateral run and for the active set started from a coarse
/// prediction (one factorization, bordered by the nodes that change side; [`crate::run`]
/// checks the budget for a second one before it falls back to the bilateral start).
pub fn estimate_run(model: &Model, dense_t: bool, factors: u64) -> Estimate {
    estimate_counts(&model_counts(model), dense_t, factors)
}

/// The sizes of a scene's model, a lower bound from the scene alone: the full plate's counts
/// divided by the largest reduction its symmetry setting allows (4 for `auto` and `xy`).
fn scene_sizes(scene: &crate::scene::Scene) -> Counts {
    use crate::scene::{FoundationModel, Symmetry, Theory};
    // the grid's cells (the layout: outline, openings, `mesh.size`), the plate's share of them
    let (nx, ny, plate) = match crate::model::Layout::new(scene) {
        Ok(l) => {
            let (nx, ny) = l.size();
            (nx as u64, ny as u64, l.active_cells() as u64)
        }
        Err(_) => (scene.mesh.nx as u64, scene.mesh.ny as u64, (scene.mesh.nx * scene.mesh.ny) as u64),
    };
    let reduction = match scene.mesh.symmetry {
        Symmetry::None => 1,
        Symmetry::X | Symmetry::Y => 2,
        Symmetry::Xy | Symmetry::Auto => 4,
    };
    // a lower bound on an outline with openings: the grid's counts scaled by the plate's cells
    let share = |v: u64| (v * plate).checked_div(nx * ny).unwrap_or(v);
    let vertices = (nx + 1) * (ny + 1);
    let (dofs_per_node, nodes, element_nodes) = match scene.plate.theory {
        Theory::Mindlin => (3, (2 * nx + 1) * (ny + 1) + (nx + 1) * ny, 8),
        Theory::Kirchhoff => (4, vertices, 4),
    };
    let foundation = scene.foundation.model != FoundationModel::None;
    Counts {
        elements: plate / reduction,
        element_dofs: element_nodes * dofs_per_node,
        dofs_per_node,
        dofs: share(nodes) * dofs_per_node / reduction,
        contact_nodes: if foundation { share(vertices) / reduction } else { 0 },
    }
}

/// A lower bound of [`estimate_run`] from the scene alone (`scene_sizes`), for the refusal of
/// a scene far over the budget before any large allocation (a 2000 × 2000 mesh's model alone
/// takes gigabytes). `dense_t`: a half-space scene solved by the dense path (false: the
/// matrix-free one, [`crate::run`], or another foundation).
pub fn estimate_scene(scene: &crate::scene::Scene, dense_t: bool) -> Estimate {
    let c = scene_sizes(scene);
    let half_space = scene.foundation.model == crate::scene::FoundationModel::HalfSpace;
    if half_space && !dense_t {
        // the matrix-free path; the FFT grid is the full plate's, whatever the symmetry
        let (nx, ny) = crate::model::Layout::count_cells(scene);
        return estimate_matrix_free(&c, (nx * ny) as u64);
    }
    let dense_t = dense_t && half_space;
    // one factorization: the least any run of the scene holds (how many more is decided once
    // the model is known, [`estimate_run`])
    estimate_counts(&c, dense_t, 1)
}

/// The (lower-bound) DOFs and contact nodes [`estimate_scene`] assumed, for messages.
pub fn scene_counts(scene: &crate::scene::Scene) -> (u64, u64) {
    let c = scene_sizes(scene);
    (c.dofs, c.contact_nodes)
}

/// Dense LCP of order `n` with `extra` further dense entries (condensation blocks): M and two
/// n × n arrays, 8 bytes each (block principal pivoting's copy of a principal block and its
/// factorization; the equilibrated M is read through M, not copied; Lemke holds more:
/// [`lemke_bytes`]).
pub fn lcp_bytes(n: usize, extra: usize) -> u64 {
    let n = n as u64;
    3 * n * n * 8 + extra as u64 * 8
}

/// [`lcp_bytes`] for Lemke's method: six n × n arrays at most — M, the tableau's active columns,
/// the lexicographic rows after a start block and their record, and a refactorization's LU and
/// inverse (or the final block's copy and LU); the equilibrated M is read through M, not copied
/// (Table 1 by formulation 1, order 632: 7 MiB above the process, 2.2 n² · 8, as most rows of W
/// are never stored and a third of the tableau's columns stay unit columns).
pub fn lemke_bytes(n: usize, extra: usize) -> u64 {
    lcp_bytes(n, extra) + 3 * (n as u64).pow(2) * 8
}

/// Refuse when an estimate exceeds the budget.
pub fn check(what: &str, bytes: u64, budget: u64) -> Result<(), Error> {
    if bytes > budget {
        return Err(Error::Resource(format!(
            "{what} would need about {:.2} GiB, more than the memory budget of {:.2} GiB \
             (set TENSIONLESS_MEMORY_MB or --memory-mb to change it; a coarser mesh or a symmetric \
             scene needs less)",
            gb(bytes),
            gb(budget)
        )));
    }
    Ok(())
}

/// Peak resident memory of this process so far (`VmHWM` of /proc/self/status), bytes; None where
/// the OS does not report it.
pub fn peak_resident_bytes() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let kb = s.lines().find(|l| l.starts_with("VmHWM:"))?.split_whitespace().nth(1)?.parse::<u64>().ok()?;
    Some(kb * 1024)
}

/// A rough prediction of a run's seconds from its estimate, for the progress display only
/// ([`crate::progress`]): one sparse factorization costs about 4e-8 s per factor entry on the
/// 2-core machines of docs/accuracy-cost.md (ex33 at 80 × 80, 27 M entries: 1 to 4 s depending
/// on the load), and the tensionless solve about six of them.
pub fn predicted_seconds(e: &Estimate, factors: u64, tensionless: bool) -> f64 {
    // factorization bytes are 8 per factor entry and per factorization alive, plus the
    // workspace (the compressed matrices beside them are neglected: a rough prediction)
    let entries = e.factorization as f64 / (8.0 * (factors.max(1) as f64 + FACTOR_WORKSPACE));
    entries * 4e-8 * if tensionless { 6.0 } else { 1.0 }
}
