//! The bearing check against an allowable pressure $q_a$ (`foundation.allowable`): the
//! utilisation
//!
//! $$ u(x, y) = p(x, y) / q_a $$
//!
//! of the contact pressure p on the full plate's vertex grid (the certified bilinear field of
//! eq. 19 at the vertices, or the patch means with one pressure per element, as the pressure
//! map shows; 0 where the plate has lifted off), its largest value and where, and the area
//! where $u > 1$: the region $u - 1 > 0$ measured by marching squares on the plate cells
//! ([`crate::post::contour::positive_region_area_on`]), the linear interpolation of the
//! vertex values along each cell edge, as the contact area is measured.
//!
//! A peak pressure at a re-entrant corner or under a point load grows as the mesh is refined
//! (the half-space's edge singularity, the Winkler point-load peak): the largest utilisation is
//! then a mesh-dependent number and the area exceeding the allowable the quantity to read.

use crate::result::{BearingOut, VertexGrid};

/// The utilisation field $p / q_a$ (empty without an allowable or without a pressure field).
pub fn utilisation(g: &VertexGrid, allowable: Option<f64>) -> Vec<f64> {
    match allowable {
        Some(q) if q > 0.0 => g.reaction.iter().map(|p| p / q).collect(),
        _ => Vec::new(),
    }
}

/// The check of a grid whose `utilisation` is set (None when it is empty).
pub fn results(g: &VertexGrid, allowable: Option<f64>) -> Option<BearingOut> {
    let q = allowable?;
    if g.utilisation.len() != g.len() || g.is_empty() {
        return None;
    }
    let (max_utilisation, at) = super::design::max_on_plate(g, &g.utilisation)?;
    let over: Vec<f64> = g.utilisation.iter().map(|u| u - 1.0).collect();
    let (area_exceeding, fraction_exceeding) =
        super::contour::positive_region_area_on(&g.xs, &g.ys, &g.cells, &over);
    Some(BearingOut {
        allowable: q,
        max_utilisation,
        at,
        max_pressure: max_utilisation * q,
        area_exceeding,
        fraction_exceeding,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 2 × 1 cell grid (x = 0, 1, 2; y = 0, 1) with the pressure linear in x: p = 50, 150, 250
    /// on the three vertex columns and q_a = 100. Hand derivation: u = 0.5, 1.5, 2.5; u − 1 > 0
    /// for x > 0.5 (linear between 0.5 and 1.5 on the first cell), so the area exceeding is
    /// 1.5 · 1 of the plate's 2; the largest u is 2.5 at (2, 0) (the first vertex in grid order
    /// of the two at x = 2). All values are exact in binary but the crossing point, which
    /// marching squares computes by one division: round-off, 4 ε.
    #[test]
    fn utilisation_peak_and_area_exceeding_match_the_hand_derivation() {
        let mut g = VertexGrid {
            xs: vec![0.0, 1.0, 2.0],
            ys: vec![0.0, 1.0],
            reaction: vec![50.0, 150.0, 250.0, 50.0, 150.0, 250.0],
            ..Default::default()
        };
        g.utilisation = utilisation(&g, Some(100.0));
        assert_eq!(g.utilisation, vec![0.5, 1.5, 2.5, 0.5, 1.5, 2.5]);
        let b = results(&g, Some(100.0)).unwrap();
        assert_eq!((b.max_utilisation, b.at, b.max_pressure), (2.5, [2.0, 0.0], 250.0));
        assert!((b.area_exceeding - 1.5).abs() <= 4.0 * f64::EPSILON);
        assert!((b.fraction_exceeding - 0.75).abs() <= 4.0 * f64::EPSILON);
        assert!(results(&g, None).is_none());
        assert!(utilisation(&g, None).is_empty());
    }
}
