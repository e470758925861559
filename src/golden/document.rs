//! The golden LCP document of an analysis ([`lcp_document`]: the LCP, its solution and the
//! ordering metadata that interprets it), the unit classes of its indices ([`Layout`]) and the
//! manifest.

use super::*;

/// Names of the DOF components of a node, by element.
pub(super) fn dof_names(element: &str) -> &'static [&'static str] {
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
/// * `model`: the ordering block ([`ordering`]).
pub fn lcp_document(case: &str, a: &Analysis) -> Option<(Value, bool)> {
    let outcome = a.outcome.as_ref()?;
    let lcp = outcome.lcp.as_ref()?;
    let sol = outcome.solution.as_ref()?;
    let f = a.formulation?;
    let nc = a.system.weights.len();
    let (zb, wb) = f.variables(&a.model, nc);
    let json_blocks = |b: Vec<Block>| -> Vec<Value> {
        b.iter()
            .map(|b| json!({ "name": b.name, "start": b.start, "len": b.len, "meaning": b.meaning }))
            .collect()
    };
    let (zb, wb) = (json_blocks(zb), json_blocks(wb));
    let n = lcp.n();
    let rows: Vec<Vec<f64>> = (0..n).map(|i| (0..n).map(|j| lcp.m[(i, j)]).collect()).collect();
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
        "model": ordering(a),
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
pub(super) struct Layout {
    /// class of each z index (columns of M)
    pub(super) z: Vec<String>,
    /// class of each w index (rows of M, entries of q)
    pub(super) w: Vec<String>,
    /// the z and w indices of the contact pressure r and of the weighted gap g
    pub(super) r: Option<(char, usize, usize)>,
    pub(super) g: Option<(char, usize, usize)>,
}

impl Layout {
    pub(super) fn of(doc: &Value) -> Layout {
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
    pub(super) fn scales(&self, doc: &Value) -> (BTreeMap<String, f64>, BTreeMap<String, f64>) {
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
    pub(super) fn contact_and_degenerate(&self, doc: &Value) -> (Vec<usize>, Vec<usize>) {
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
    pub(super) fn degenerate_contact(&self, degenerate: &BTreeSet<usize>) -> BTreeSet<usize> {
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
            if c.matrices.is_some() {
                files.push(format!("matrices/{}.json", c.case.name));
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
        .map(|p| {
            // the engine's own refusal message (or what went wrong instead)
            let reason = match &p.state {
                Ok(m) | Err(m) => m.as_str(),
            };
            json!({ "name": p.name, "reason": reason })
        })
        .collect();
    json!({ "schema": SCHEMA, "cases": cases, "pending": pending })
}
