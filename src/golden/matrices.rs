//! Golden intermediate data (`matrices/NAME.json`) of the small port cases: the element
//! matrices of one element, and the assembled system of eq. (20) as sparse triplets.
//!
//! * **Element** (docs/method/elements.md, foundations.md): the stiffness $K_e$, the consistent
//!   load vector $R_e$ of the scene's loads on that element, the coupling block
//!   $A_e = \int_{\Omega_e} H_b^\top N_w\,dS$ (eq. 21, 4 × element DOFs, corner order 0..3),
//!   the Winkler flexibility blocks $T_e = \frac1k\int_{\Omega_e} H_b^\top H_b\,dS$ (eq. 22,
//!   consistent) and its lumping, and the coupling rows of one constant pressure per element
//!   (Galerkin $\int N_w\,dS$ and collocated $|\Omega_e|\,N_w(\text{centre})$). The element is
//!   the one holding the first point load (`Model::locate`), else element 0; every element of a
//!   mesh is the same rectangle, so these blocks are those of every element.
//! * **Assembled** ($n_u$ free DOFs, $n_c$ contact nodes, the order of the `model` block of the
//!   result file): $K$ ($n_u\times n_u$), $R$ ($n_u$), $A$ ($n_c\times n_u$), $T$
//!   ($n_c\times n_c$), each matrix as its nonzero pattern `[i, j, value]` sorted by (i, j),
//!   duplicates of the element scatter summed in element order.

use super::*;
use crate::assembly::element_load;
use crate::foundation::{self, element_pressure, winkler};
use crate::scene::{FoundationModel, Interpolation, Load};
use crate::sparse::Triplets;

/// The port cases with a matrices file, and whether it holds the assembled system too.
pub const MATRICES: &[(&str, bool)] =
    &[("kirchhoff-free-4x4", true), ("navier-bilateral-8x8", true), ("mindlin-lumped-4x4", false)];

/// A dense matrix as rows.
fn rows(m: &nalgebra::DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows()).map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect()).collect()
}

/// A sparse matrix as `[i, j, value]` rows sorted by (i, j), duplicates summed.
pub fn triplets(t: &Triplets) -> Vec<Value> {
    let mut sum: BTreeMap<(usize, usize), f64> = BTreeMap::new();
    for &(i, j, v) in &t.entries {
        *sum.entry((i, j)).or_insert(0.0) += v;
    }
    sum.into_iter().map(|((i, j), v)| json!([i, j, v])).collect()
}

/// The element block of a case (see the module docs).
fn element_block(scene: &Scene, a: &Analysis) -> Value {
    let m = &a.model;
    let el = m.element;
    let e = scene
        .loads
        .iter()
        .find_map(|l| match l {
            Load::Point { x, y, .. } => Some(m.locate(*x, *y).0),
            _ => None,
        })
        .unwrap_or(0);
    let elem = &m.elements[e];
    let r = &elem.rect;
    let mat = m.material_of(&m.elements[e]);
    let mut doc = json!({
        "element": el.name(),
        "index": e,
        "ix": elem.ix,
        "iy": elem.iy,
        "rect": { "xc": r.xc, "yc": r.yc, "hx": r.hx, "hy": r.hy },
        "material": {
            "young": mat.young,
            "poisson": mat.poisson,
            "thickness": mat.thickness,
            "shear_factor": mat.shear_factor,
        },
        "nodes": elem.nodes,
        "ref_coords": el.node_ref_coords().iter().map(|&(x, y)| [x, y]).collect::<Vec<_>>(),
        "dofs_per_node": m.dofs_per_node,
        "dof_names": dof_names(el.name()),
        "dofs": m.element_dofs(elem),
        "Ke": rows(&el.stiffness(r, mat)),
        "Re": element_load(m, scene, e).as_slice(),
        "Ae": rows(&foundation::coupling(el, r)),
        "Ae_constant": element_pressure::coupling(el, r, false).as_slice(),
        "Ae_constant_collocation": element_pressure::coupling(el, r, true).as_slice(),
    });
    if scene.foundation.model == FoundationModel::Winkler {
        let k = scene.foundation.modulus;
        let te = |i| {
            let t = winkler::flexibility(r, k, i);
            (0..4).map(|a| (0..4).map(|b| t[(a, b)]).collect::<Vec<f64>>()).collect::<Vec<_>>()
        };
        let obj = doc.as_object_mut().expect("object");
        obj.insert("modulus".into(), json!(k));
        obj.insert("Te_consistent".into(), json!(te(Interpolation::Consistent)));
        obj.insert("Te_lumped".into(), json!(te(Interpolation::Lumped)));
    }
    doc
}

/// The golden matrices document of a case: `{schema, case, element, assembled?}` (see the
/// module docs and golden/README.md); `assembled` with `n_free`, `n_contact`, `components`
/// (the DOF component of each free DOF), `K`, `R`, `A`, `T`.
pub fn matrices_document(case: &str, scene: &Scene, a: &Analysis, assembled: bool) -> Value {
    let mut doc = json!({ "schema": SCHEMA, "case": case, "element": element_block(scene, a) });
    if assembled {
        let m = &a.model;
        let s = &a.system;
        let mut comps = vec![0usize; m.n_free];
        for (g, fi) in m.free_index.iter().enumerate() {
            if let Some(i) = fi {
                comps[*i] = g % m.dofs_per_node;
            }
        }
        doc.as_object_mut().expect("object").insert(
            "assembled".into(),
            json!({
                "n_free": m.n_free,
                "n_contact": s.weights.len(),
                "dof_names": dof_names(m.element.name()),
                "components": comps,
                "K": triplets(&s.K.to_triplets()),
                "R": s.R,
                "A": triplets(&s.A),
                "T": triplets(&s.T),
            }),
        );
    }
    doc
}

/// The rule for a path of a matrices document, given the regenerated document (for the DOF
/// component of each index). Each block is compared relative to its largest entry of the same
/// unit class: DOF component × DOF component for K, component for R and the columns of A, one
/// class for T.
pub(super) fn matrices_rule(p: &[Seg], doc: &Value) -> Rule {
    let rel = |class: String, family: &str| Rule::Relative { tol: tol::MATRIX, class, family: family.into() };
    let names = |v: &Value| -> Vec<String> {
        v["dof_names"]
            .as_array()
            .map_or(vec![], |a| a.iter().filter_map(|s| s.as_str().map(String::from)).collect())
    };
    let name = |n: &[String], c: usize| n.get(c).cloned().unwrap_or_else(|| "?".into());
    match (key_at(p, 0), key_at(p, 1)) {
        ("element", key) => {
            let e = &doc["element"];
            let (n, dpn) = (names(e), e["dofs_per_node"].as_u64().unwrap_or(1).max(1) as usize);
            let comp = |i: Option<usize>| name(&n, i.unwrap_or(0) % dpn);
            match key {
                "Ke" => rel(format!("Ke[{}][{}]", comp(index_at(p, 2)), comp(index_at(p, 3))), "Ke"),
                "Re" => rel(format!("Re[{}]", comp(index_at(p, 2))), "Re"),
                "Ae" => rel(format!("Ae[{}]", comp(index_at(p, 3))), "Ae"),
                "Ae_constant" | "Ae_constant_collocation" => {
                    rel(format!("{key}[{}]", comp(index_at(p, 2))), "Ae_constant")
                }
                "Te_consistent" | "Te_lumped" => rel(key.into(), "Te"),
                // the scene's numbers and the mesh geometry: a few roundings
                "rect" | "material" | "modulus" => {
                    let class = if key == "material" {
                        format!("element.material.{}", key_at(p, 2))
                    } else {
                        format!("element.{key}")
                    };
                    Rule::Relative { tol: tol::GEOMETRY, class, family: "element.parameters".into() }
                }
                _ => Rule::Exact,
            }
        }
        ("assembled", key) => {
            let s = &doc["assembled"];
            let n = names(s);
            let comps: Vec<usize> = s["components"]
                .as_array()
                .map_or(vec![], |a| a.iter().map(|c| c.as_u64().unwrap_or(0) as usize).collect());
            let comp = |i: Option<u64>| name(&n, i.and_then(|i| comps.get(i as usize)).copied().unwrap_or(0));
            // a triplet's value (its third entry); its indices are compared exactly
            let entry = |k: &str| -> Option<(Option<u64>, Option<u64>)> {
                let t = index_at(p, 2)?;
                (index_at(p, 3) == Some(2)).then(|| (s[k][t][0].as_u64(), s[k][t][1].as_u64()))
            };
            match key {
                "K" => match entry("K") {
                    Some((i, j)) => rel(format!("K[{}][{}]", comp(i), comp(j)), "K"),
                    None => Rule::Exact,
                },
                "A" => match entry("A") {
                    Some((_, j)) => rel(format!("A[{}]", comp(j)), "A"),
                    None => Rule::Exact,
                },
                "T" => match entry("T") {
                    Some(_) => rel("T".into(), "T"),
                    None => Rule::Exact,
                },
                "R" => rel(format!("R[{}]", comp(index_at(p, 2).map(|i| i as u64))), "R"),
                _ => Rule::Exact,
            }
        }
        _ => Rule::Exact,
    }
}

/// Compare a matrices document `candidate` ([`matrices_document`], or a port's file of the same
/// schema) with the golden text. Returns the file's row and its per-family maxima.
pub fn compare_matrices_text(file: &str, text: &str, candidate: &Value) -> (FileReport, Vec<ClassMax>) {
    let golden: Value = match serde_json::from_str(text) {
        Ok(v) => v,
        Err(e) => return (error_row(file, FileStatus::Error, format!("invalid JSON: {e}")), vec![]),
    };
    let rule = |p: &[Seg]| matrices_rule(p, candidate);
    Cmp::new(file, "matrices", &rule).run(&golden, candidate)
}
