//! The design outputs of one run ([`crate::result::DesignOut`]): the largest Wood–Armer design
//! moment of each face and direction over the plate ([`super::wood_armer`]), the bearing check
//! against `foundation.allowable` ([`super::bearing`]) and the differential settlement between
//! the columns or, without columns, the probes ([`super::settlement`]). Every value is read off
//! fields the run already computed (the vertex grid, the columns' and probes' w): nothing here
//! is solved again.

use crate::result::{ColumnOut, DesignOut, ExtremeAt, ProbeOut, VertexGrid};
use crate::scene::Scene;
use std::collections::BTreeMap;

/// The largest finite value of `v` over the vertices of plate cells and the vertex `[x, y]`
/// where it occurs (the first in grid order on a tie); None when there is none.
pub fn max_on_plate(g: &VertexGrid, v: &[f64]) -> Option<(f64, [f64; 2])> {
    let mut best: Option<(f64, [f64; 2])> = None;
    if g.nx() < 2 || g.ny() < 2 || v.len() != g.len() {
        return None;
    }
    for (k, &x) in v.iter().enumerate() {
        let (i, j) = (k % g.nx(), k / g.nx());
        if !x.is_finite() || !g.vertex_on_plate(i, j) {
            continue;
        }
        if best.is_none_or(|b| x > b.0) {
            best = Some((x, [g.xs[i], g.ys[j]]));
        }
    }
    best
}

/// The design outputs of a run of `scene` (a plain scene: a combination's allowable already
/// filtered by its group, [`Scene::combination_scene`]) from its vertex grid (with its
/// `utilisation` set), probes and columns.
pub fn results(
    scene: &Scene,
    grid: &VertexGrid,
    probes: &BTreeMap<String, ProbeOut>,
    columns: &[(String, ColumnOut)],
) -> DesignOut {
    let fields = super::wood_armer::fields(grid);
    let wood_armer = super::wood_armer::FIELDS
        .iter()
        .zip(&fields)
        .filter_map(|(key, v)| {
            let (max, at) = max_on_plate(grid, v)?;
            Some((key.to_string(), ExtremeAt { max, at }))
        })
        .collect();
    let bearing = super::bearing::results(grid, scene.foundation.allowable);
    // the columns in scene order, else the probes in scene order
    let settlement = if columns.is_empty() {
        let pts: Vec<(String, [f64; 2], f64)> = scene
            .probes
            .iter()
            .filter_map(|p| Some((p.name.clone(), [p.x, p.y], probes.get(&p.name)?.w)))
            .collect();
        super::settlement::results("probes", &pts)
    } else {
        let pts: Vec<(String, [f64; 2], f64)> = columns.iter().map(|(n, c)| (n.clone(), c.at, c.w)).collect();
        super::settlement::results("columns", &pts)
    };
    DesignOut { wood_armer, bearing, settlement }
}
