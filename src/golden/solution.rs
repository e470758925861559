//! The discrete solution block of a golden result file (`discrete`) and the ordering metadata
//! (`model`) that interprets it and the LCP files.
//!
//! The discrete solution of eqs. (23)–(24) on the **modelled part** of the plate is
//! $(\mathbf u, \mathbf r, \mathbf g)$: the nodal vector $\mathbf u$ over every DOF (global
//! DOF $= \text{node}\cdot\text{dofs\_per\_node} + \text{component}$, constrained DOFs 0), the
//! contact pressures $\mathbf r$ and the weighted gaps $\mathbf g = T\mathbf r - A\mathbf u$
//! (eq. 24a) per contact unknown, beside $A\mathbf u$ (the weighted plate deflection, the scale
//! of $\mathbf g$). They are the fields the engine recovered on the final contact set
//! (`Analysis::fields`), from which every reported value is post-processed
//! (docs/method/post-processing.md): a port can check "is my discrete solution right"
//! separately from "is my post-processing right".

use super::*;

/// The ordering block (`model`) of an analysis: `theory`, `element`, `symmetry`, `copies`,
/// `region` `[x0, x1, y0, y1]`, `nx`, `ny` (grid cells of the modelled part), `dofs_per_node`,
/// `dof_names`, `nodes` (`[x, y]` per node id), `grid_x`, `grid_y` (the modelled part's grid
/// lines), `elements` (`[ix, iy]` grid cell per element, in element order: the plate's cells),
/// `element_material` (index into `materials`: young, poisson, thickness per zone material),
/// `element_modulus` (the Winkler modulus under each element, 0 without Winkler soil), `free_dofs` (`[node, component]` per free DOF
/// index), `contact_nodes` (node ids), `contact_vertices` (`[ix, iy]` vertex lattice indices),
/// `contact_weights` (∫Hᵢ dS over the modelled part: gapᵢ = gᵢ / weightᵢ; a pile row's nominal
/// area), `rigid_modes` (their number), `piles` (with piles only: row, element, ξ, η, share,
/// stiffness, area of each). golden/README.md, "Ordering".
pub fn ordering(a: &Analysis) -> Value {
    let m = &a.model;
    let dpn = m.dofs_per_node;
    let nc = a.system.weights.len();
    let mut free_dofs = vec![[0usize, 0usize]; m.n_free];
    for (g, fi) in m.free_index.iter().enumerate() {
        if let Some(i) = fi {
            free_dofs[*i] = [g / dpn, g % dpn];
        }
    }
    let mut vertices = vec![[0usize, 0usize]; nc];
    for (k, c) in m.vertex_contact.iter().enumerate() {
        if let Some(c) = c {
            if let Some(slot) = vertices.get_mut(*c) {
                *slot = [k % (m.nx + 1), k / (m.nx + 1)];
            }
        }
    }
    let mut block = json!({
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
        "grid_x": m.xs.lines,
        "grid_y": m.ys.lines,
        "elements": m.elements.iter().map(|e| [e.ix, e.iy]).collect::<Vec<_>>(),
        "element_material": m.elements.iter().map(|e| e.material).collect::<Vec<_>>(),
        "materials": m.materials.iter().map(|t| json!({"young": t.young, "poisson": t.poisson, "thickness": t.thickness})).collect::<Vec<_>>(),
        "element_modulus": m.elements.iter().map(|e| e.modulus).collect::<Vec<_>>(),
        "free_dofs": free_dofs,
        "contact_nodes": m.contact_nodes,
        "contact_vertices": vertices,
        "contact_weights": a.system.weights,
        "rigid_modes": m.rigid_modes.len(),
    });
    // the piles of the modelled part (only when there are any): which contact unknown each
    // compression-only pile is (rows `contact_nodes.len()..`, after the soil's), where its head
    // couples (element, ξ, η), its share of the pile, the stiffness in the part and the nominal
    // area a_p (its row's weight: A = a_p N_w, T = a_p²/k_part); a pile that pulls too has no row
    // (a spring k_part N_wᵀ N_w in K)
    if !a.system.piles.is_empty() {
        block["piles"] = a
            .system
            .piles
            .iter()
            .map(|p| {
                let site = &m.piles[p.site];
                json!({
                    "pile": site.pile,
                    "row": p.row,
                    "element": site.element,
                    "xi": site.xi,
                    "eta": site.eta,
                    "share": site.share,
                    "stiffness": p.k,
                    "area": p.area,
                })
            })
            .collect::<Vec<_>>()
            .into();
    }
    block
}

/// The `discrete` block of a golden result file: `u` (every DOF of the modelled part, global
/// order, constrained DOFs 0), `r`, `g` and `au` ($A\mathbf u$) per contact unknown, and the
/// ordering block `model` ([`ordering`]).
pub fn discrete_block(a: &Analysis) -> Value {
    let f = &a.fields;
    json!({
        "u": a.model.expand(&f.u),
        "r": f.r,
        "g": f.g,
        "au": a.system.A.mul_vec(&f.u),
        "model": ordering(a),
    })
}

/// A result document with the `discrete` block appended (after the contract's keys, whose
/// order is kept).
#[derive(serde::Serialize)]
struct WithDiscrete<'a> {
    #[serde(flatten)]
    result: &'a RunResult,
    discrete: &'a Value,
}

/// `results/NAME.json` as text: the result JSON of `tensionless run --json` followed by the
/// `discrete` block.
pub fn result_file_text(result: &RunResult, discrete: &Value) -> String {
    report::json::to_pretty_string(&WithDiscrete { result, discrete })
}

/// The component (index into `dof_names`) of every entry of `discrete.u`, and the names, read
/// from a result document's `discrete.model` block (empty when absent).
pub(super) fn u_components(doc: &Value) -> (usize, Vec<String>) {
    let m = &doc["discrete"]["model"];
    let dpn = m["dofs_per_node"].as_u64().unwrap_or(0) as usize;
    let names = m["dof_names"]
        .as_array()
        .map_or(vec![], |a| a.iter().filter_map(|v| v.as_str().map(String::from)).collect());
    (dpn, names)
}
