//! The errors of a study's runs against the references: relative,
//! |f − f_ref| / max(|f_ref|, s) with s the quantity's floor ([`Quantity::scale`]); and the
//! order of convergence observed from the errors of the two finest meshes, p = ln(e₁/e₂) /
//! ln(n₂/n₁), where the reference is exact (module docs of [`super`]).

use super::*;

/// Fills the errors of every solved row.
pub(super) fn fill_errors(rows: &mut [StudyRow], quantities: &[Quantity]) {
    for s in rows.iter_mut().filter_map(|r| r.solved.as_mut()) {
        s.errors = quantities
            .iter()
            .zip(&s.values)
            .map(|(q, v)| q.reference.filter(|_| v.is_finite()).map(|r| (v - r).abs() / r.abs().max(q.scale)))
            .collect();
    }
}

/// Sets the observed order of the quantities with an exact reference (two finest meshes; none
/// when an error is zero, not finite, or at round-off, 1e-13 of the quantity's size).
pub(super) fn observed_orders(quantities: &mut [Quantity], per_mesh: &[MeshValues]) {
    let m = per_mesh.len();
    if m < 2 {
        return;
    }
    for (qi, q) in quantities.iter_mut().enumerate() {
        if !q.source.is_exact() {
            continue;
        }
        let r = q.reference.expect("an exact reference has values");
        let (n1, v1) = (per_mesh[m - 2].n as f64, per_mesh[m - 2].values[qi]);
        let (n2, v2) = (per_mesh[m - 1].n as f64, per_mesh[m - 1].values[qi]);
        let (e1, e2) = ((v1 - r).abs(), (v2 - r).abs());
        if e1 > 0.0 && e2 > 0.0 && e2 > 1e-13 * r.abs().max(q.scale) && e1.is_finite() && e2.is_finite() {
            q.observed_order = Some((e1 / e2).ln() / (n2 / n1).ln());
        }
    }
}
