//! The plate's rigid-body modes Φ (a free plate, or one held by too few supports): before any
//! solve, a tensionless scene whose loads no compressive contact can balance is refused
//! ([`refuse_if_unsolvable`], by [`crate::formulation::existence`]); after it, whether the
//! final contact set restrains Φ ([`contact_restrains_rigid_modes`]: the rows of A Φ at the
//! nodes in contact have full column rank), which decides whether the displacements are unique.

use super::CERT_SIGN;
use crate::assembly::System;
use crate::formulation;
use crate::model::Model;
use crate::sparse::{dot, norm_inf};
use crate::Error;

/// Refuse, before any solve, a tensionless scene that has no solution: net uplift or no net
/// force, or a load resultant that no compressive pressure of the mesh can balance
/// ([`formulation::existence`]).
pub(super) fn refuse_if_unsolvable(model: &Model, system: &System) -> Result<(), Error> {
    let ex = formulation::existence::check(model, system);
    if ex.solvable() {
        return Ok(());
    }
    if system.total_load <= 0.0 && translation_is_free(model) {
        // (a zero resultant — couples only, or loads that cancel — is named as such: "net uplift"
        // would be a misleading explanation of it)
        let what = if system.total_load == 0.0 {
            "no net vertical force: the loads' vertical resultant is 0 (couples only, or loads that \
             cancel)"
                .to_string()
        } else {
            format!("net uplift: the loads' vertical resultant is {:.6e}", system.total_load)
        };
        if system.n_soil == 0 {
            return Err(Error::IllPosed(format!(
                "{what}, but it must push the cap onto its piles: compression-only piles cannot pull \
                 a plate that has no supports (let piles pull: tension = true)"
            )));
        }
        return Err(Error::IllPosed(format!(
            "{what}, but it must push the plate onto the foundation: a tensionless foundation \
             cannot pull a plate that has no supports"
        )));
    }
    let at = ex.centre.map_or(String::new(), |c| {
        format!(" (the loads' centre of pressure is at x = {:.6e}, y = {:.6e})", c[0], c[1])
    });
    if system.n_soil == 0 {
        return Err(Error::IllPosed(format!(
            "no compressive forces of the piles can balance the loads{at}: their resultant lies outside \
             the cone of the piles' resultants (relative distance {:.2e}). A cap on compression-only \
             piles needs the loads' centre of pressure inside the polygon of the piles that push: move \
             the load, add piles, or let piles pull (tension = true)",
            ex.distance
        )));
    }
    Err(Error::IllPosed(format!(
        "no compressive contact pressure of this mesh can balance the loads{at}: their resultant lies \
             outside the cone of the nodal pressure resultants (relative distance {:.2e}). For a free \
             plate the centre of pressure must lie inside the polygon of the nodal pressure centroids, \
             h/3 inside every free edge (h the element size): a point load that close to a free edge or \
             corner has no solution on this mesh. Move the load inward, refine the mesh, or add a support",
        ex.distance
    )))
}

/// Whether the vertical translation of the plate is among its rigid modes (no support holds it).
fn translation_is_free(model: &Model) -> bool {
    let t = model.rigid_motion_split([1.0, 0.0, 0.0]).0;
    let n2 = dot(&t, &t);
    let proj: f64 = model.rigid_modes.iter().map(|phi| dot(phi, &t).powi(2)).sum();
    // (a ratio of two squared norms of the same vector: unit-free and independent of n; the
    // translation is either in the span of the rigid modes, ratio 1 to round-off, or far from it)
    n2 > 0.0 && proj >= (1.0 - 1e-9) * n2
}

/// Whether the nodes in contact (r > [`CERT_SIGN`] · max r) restrain the plate's rigid-body
/// modes Φ: the rows of A Φ at those nodes have full column rank. When they do not (a very flexible free plate
/// carried by one node, say), the reactions are unique but the plate may rotate about the
/// carrying nodes as long as the others stay lifted: the displacements are one of many
/// solutions, all certified.
///
/// A symmetric model of a plate whose vertical translation is free is asked the same question
/// for the *full* plate: its contact set mirrored into every copy must restrain the full plate's
/// translation and both rotations (the symmetric part alone can hide a tilt of the whole plate
/// that breaks the symmetry).
pub fn contact_restrains_rigid_modes(model: &Model, sys: &System, r: &[f64]) -> bool {
    let m = model.rigid_modes.len();
    if m == 0 {
        return true;
    }
    // a pressure below the certificate's sign tolerance (relative to the largest) is zero
    let r_max = norm_inf(r);
    let active: Vec<usize> = (0..r.len()).filter(|&i| r[i] > CERT_SIGN * r_max).collect();
    let rows: Vec<Vec<f64>> = if model.mirror.copies() > 1.0 && translation_is_free(model) {
        // the full plate's motions (1, x, y) at the mirrored images of the active nodes
        let mut rows = Vec::new();
        for &i in &active {
            let p = sys.points[i];
            let a = sys.weights[i];
            for sx in if model.mirror.x { [1.0, -1.0].as_slice() } else { [1.0].as_slice() } {
                for sy in if model.mirror.y { [1.0, -1.0].as_slice() } else { [1.0].as_slice() } {
                    rows.push(vec![a, a * sx * p[0], a * sy * p[1]]);
                }
            }
        }
        rows
    } else {
        let g: Vec<Vec<f64>> = model.rigid_modes.iter().map(|phi| sys.A.mul_vec(phi)).collect();
        active.iter().map(|&i| (0..m).map(|k| g[k][i]).collect()).collect()
    };
    full_column_rank(&rows)
}

/// Rank test of the rows' Gram matrix, Jacobi-scaled, by its smallest eigenvalue.
fn full_column_rank(rows: &[Vec<f64>]) -> bool {
    let m = rows.first().map_or(0, |r| r.len());
    if m == 0 {
        return false;
    }
    let gram = nalgebra::DMatrix::<f64>::from_fn(m, m, |a, b| rows.iter().map(|r| r[a] * r[b]).sum());
    let d: Vec<f64> = (0..m).map(|a| gram[(a, a)].sqrt()).collect();
    if d.contains(&0.0) {
        return false;
    }
    let scaled = nalgebra::DMatrix::<f64>::from_fn(m, m, |a, b| gram[(a, b)] / (d[a] * d[b]));
    let ev = scaled.symmetric_eigenvalues();
    // the Jacobi-scaled Gram matrix has unit diagonal, so ‖·‖ ≤ m: the threshold scales with the
    // order m (rows of dependent columns give λ_min at round-off, ≈ m ε; independent ones give
    // O(1) here) and leaves a margin of 1e-10 / ε ≈ 5e5 above round-off
    ev.iter().copied().fold(f64::INFINITY, f64::min) > 1e-10 * m as f64
}
