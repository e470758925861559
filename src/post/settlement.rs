//! Differential settlement between named points (the columns, or without columns the probes):
//! over every pair (a, b),
//!
//! $$ \Delta w_{ab} = |w_a - w_b|, \qquad \beta_{ab} = \Delta w_{ab} / L_{ab}, $$
//!
//! with $L_{ab}$ their distance in plan; reported are the pair with the largest $\Delta w$ and
//! the pair with the largest angular distortion β (Skempton & MacDonald 1956; Burland & Wroth
//! 1975 call β the relative rotation between adjacent points, whose usual limits are of the
//! order 1/500 for framed buildings — a limit is the designer's, not the engine's). Points at
//! the same place (L = 0) give no distortion. Every pair is examined: O(n²) for n points
//! (n ≤ [`crate::scene::MAX_ITEMS`]).

use crate::result::{SettlementOut, SettlementPair};

/// The pairs of `points` (name, position, w) with the largest difference and the largest
/// distortion (the first in scene order on a tie); None with fewer than two points.
pub fn results(between: &str, points: &[(String, [f64; 2], f64)]) -> Option<SettlementOut> {
    if points.len() < 2 {
        return None;
    }
    let mut diff: Option<SettlementPair> = None;
    let mut dist: Option<SettlementPair> = None;
    for (i, (na, pa, wa)) in points.iter().enumerate() {
        for (nb, pb, wb) in &points[i + 1..] {
            let difference = (wa - wb).abs();
            let distance = (pa[0] - pb[0]).hypot(pa[1] - pb[1]);
            let distortion = if distance > 0.0 { difference / distance } else { 0.0 };
            let pair = SettlementPair { between: [na.clone(), nb.clone()], difference, distance, distortion };
            if diff.as_ref().is_none_or(|d| difference > d.difference) {
                diff = Some(pair.clone());
            }
            if dist.as_ref().is_none_or(|d| distortion > d.distortion) {
                dist = Some(pair);
            }
        }
    }
    Some(SettlementOut { between: between.to_string(), max_difference: diff?, max_distortion: dist? })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three points: A (0, 0) w = 10, B (3, 4) w = 4, C (30, 40) w = 0. Hand derivation: the
    /// pairs' Δw are AB 6, AC 10, BC 4 and their L 5, 50, 45; the largest Δw is AC (10 over
    /// 50), the largest distortion AB (6/5 = 1.2, against 0.2 and 4/45). Exact but the
    /// quotients, compared to round-off (one division, 1 ε relative).
    #[test]
    fn largest_difference_and_largest_distortion_are_different_pairs() {
        let p = |n: &str, x: f64, y: f64, w: f64| (n.to_string(), [x, y], w);
        let pts = [p("A", 0.0, 0.0, 10.0), p("B", 3.0, 4.0, 4.0), p("C", 30.0, 40.0, 0.0)];
        let s = results("columns", &pts).unwrap();
        assert_eq!(s.between, "columns");
        assert_eq!(s.max_difference.between, ["A".to_string(), "C".to_string()]);
        assert_eq!((s.max_difference.difference, s.max_difference.distance), (10.0, 50.0));
        assert_eq!(s.max_distortion.between, ["A".to_string(), "B".to_string()]);
        assert!((s.max_distortion.distortion - 1.2).abs() <= 1.2 * f64::EPSILON);
        assert!(results("probes", &pts[..1]).is_none());
        // two points at one place: a difference, no distortion
        let same = [p("A", 1.0, 1.0, 2.0), p("B", 1.0, 1.0, 5.0)];
        let s = results("probes", &same).unwrap();
        assert_eq!((s.max_difference.difference, s.max_distortion.distortion), (3.0, 0.0));
    }
}
