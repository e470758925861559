//! The grid lines of a graded rectilinear mesh along one axis (`mesh.size`, `[[mesh.refine]]`).
//!
//! **Rule.** Given the *breakpoints* $b_0 < b_1 < \dots < b_m$ (every coordinate a grid line
//! must pass through: the corners of the outline, openings, zones and refine outlines, the
//! points and patch edges of loads), a target size $h$ and refine ranges
//! $([\ell_k, u_k], h_k)$:
//!
//! 1. breakpoints closer than $10^{-9}$ of the extent are merged (the first one is kept);
//! 2. each interval $[b_i, b_{i+1}]$ gets the target $H_i = \min(h, \min\{h_k : [b_i, b_{i+1}]
//!    \subseteq [\ell_k, u_k]\})$ and $n_i = \lceil (b_{i+1}-b_i)/H_i \rceil$ equal cells
//!    (so every spacing is $\le H_i \le h$);
//! 3. **2 : 1 balance**: while two neighbouring cells have lengths in a ratio above 2, the
//!    longer one is halved. The result is the coarsest refinement of step 2 in which
//!    neighbouring spacings differ by at most a factor 2 (a cell is only ever split when it is
//!    more than twice a neighbour, and splitting never makes a ratio worse elsewhere); a small
//!    interval next to a long one grades away geometrically (… h/4, h/2, h, h …) instead of
//!    forcing its size on the whole interval.
//!
//! A refine range acts along its axis only: the grid is a tensor product, so a `[[mesh.refine]]`
//! outline refines the x-spacing over its x-extent and the y-spacing over its y-extent, across
//! the whole plate (a band in each direction).
//!
//! **Symmetry.** When the scene is symmetric about $x = c$, the lines are built on $[c, b_m]$
//! from the breakpoints $\ge c$ (with $c$ one of them) and mirrored exactly, so that the full
//! grid is symmetric to the last bit and the half grid is its right half.

/// The grid lines through `breaks` (any order; must span the axis: its smallest and largest
/// values are the ends) with target size `size` and the refine ranges `(lo, hi, size)`; with
/// `mirror = Some(c)` the lines are symmetric about `c` (the breakpoints must be). `None` when
/// the grid would have more than `max_cells` cells: counted before any line is built (step 2's
/// count is a sum of ceilings) and again after each balancing sweep, so a size far too small is
/// refused in microseconds, not by exhausting memory.
pub fn graded_lines(
    breaks: &[f64],
    size: f64,
    refine: &[(f64, f64, f64)],
    mirror: Option<f64>,
    max_cells: usize,
) -> Option<Vec<f64>> {
    let mut b: Vec<f64> = breaks.iter().copied().filter(|v| v.is_finite()).collect();
    b.sort_by(f64::total_cmp);
    let (lo, hi) = (b[0], b[b.len() - 1]);
    let tol = 1e-9 * (hi - lo);
    if let Some(c) = mirror {
        b.retain(|&v| v >= c + tol);
        b.insert(0, c);
    }
    let mut merged: Vec<f64> = Vec::with_capacity(b.len());
    for v in b {
        if merged.last().is_none_or(|&l| v - l > tol) {
            merged.push(v);
        }
    }
    // step 2: equal cells per interval (counted first)
    let count = |a: f64, z: f64| -> f64 {
        let mid = 0.5 * (a + z);
        let target = refine.iter().filter(|r| mid >= r.0 && mid <= r.1).map(|r| r.2).fold(size, f64::min);
        ((z - a) / target * (1.0 - 1e-12)).ceil().max(1.0)
    };
    let factor = if mirror.is_some() { 2.0 } else { 1.0 };
    let total: f64 = merged.windows(2).map(|w| count(w[0], w[1])).sum::<f64>() * factor;
    if total.is_nan() || total > max_cells as f64 {
        return None;
    }
    let mut cells: Vec<f64> = Vec::new(); // lengths
    let mut lines: Vec<f64> = vec![merged[0]];
    for w in merged.windows(2) {
        let (a, z) = (w[0], w[1]);
        let n = count(a, z) as usize;
        for k in 1..=n {
            let x = if k == n { z } else { a + (z - a) * k as f64 / n as f64 };
            lines.push(x);
        }
    }
    // step 3: 2:1 balance, by halving the longer of two neighbours
    loop {
        cells.clear();
        cells.extend(lines.windows(2).map(|w| w[1] - w[0]));
        let mut split = vec![false; cells.len()];
        let mut any = false;
        for i in 0..cells.len() {
            let too_long = |j: usize| cells[i] > 2.0 * cells[j] * (1.0 + 1e-9);
            if (i > 0 && too_long(i - 1)) || (i + 1 < cells.len() && too_long(i + 1)) {
                split[i] = true;
                any = true;
            }
        }
        if !any {
            break;
        }
        if (cells.len() + split.iter().filter(|&&s| s).count()) as f64 * factor > max_cells as f64 {
            return None;
        }
        let mut next = Vec::with_capacity(lines.len() * 2);
        next.push(lines[0]);
        for i in 0..cells.len() {
            if split[i] {
                next.push(0.5 * (lines[i] + lines[i + 1]));
            }
            next.push(lines[i + 1]);
        }
        lines = next;
    }
    Some(match mirror {
        Some(c) => {
            let mut full: Vec<f64> = lines[1..].iter().rev().map(|&x| 2.0 * c - x).collect();
            full.extend(lines);
            full
        }
        None => lines,
    })
}

/// Whether the lines are equally spaced (to 10⁻¹² of the extent).
pub fn is_uniform(lines: &[f64]) -> bool {
    let n = lines.len() - 1;
    let (a, z) = (lines[0], lines[n]);
    let h = (z - a) / n as f64;
    lines.iter().enumerate().all(|(i, &x)| (x - (a + i as f64 * h)).abs() <= 1e-12 * (z - a))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ratios_ok(lines: &[f64]) -> bool {
        lines.windows(3).all(|w| {
            let (a, b) = (w[1] - w[0], w[2] - w[1]);
            a.max(b) <= 2.0 * a.min(b) * (1.0 + 1e-9)
        })
    }

    #[test]
    fn uniform_when_nothing_forces_grading() {
        let l = graded_lines(&[-5.0, 5.0], 0.25, &[], None, 1000).unwrap();
        assert_eq!(l.len(), 41);
        assert!(is_uniform(&l));
        // exactly divisible: no extra cell from round-off
        let l = graded_lines(&[0.0, 0.3], 0.1, &[], None, 1000).unwrap();
        assert_eq!(l.len(), 4);
    }

    #[test]
    fn passes_through_breakpoints_with_spacing_below_size_and_ratio_two() {
        let breaks = [0.0, 0.01, 3.3, 7.0, 12.0];
        let l = graded_lines(&breaks, 0.5, &[], None, 1000).unwrap();
        for b in breaks {
            assert!(l.contains(&b), "{b} missing");
        }
        assert!(l.windows(2).all(|w| w[1] - w[0] <= 0.5 + 1e-12));
        assert!(ratios_ok(&l));
        // the small interval grades away instead of refining everything: far fewer lines than
        // 12 / 0.01
        assert!(l.len() < 60, "{} lines", l.len());
    }

    #[test]
    fn refine_ranges_and_mirror() {
        let l = graded_lines(&[0.0, 4.0, 6.0, 10.0], 1.0, &[(4.0, 6.0, 0.1)], None, 1000).unwrap();
        let inside: Vec<f64> =
            l.windows(2).filter(|w| w[0] >= 4.0 && w[1] <= 6.0).map(|w| w[1] - w[0]).collect();
        assert!(inside.iter().all(|&h| h <= 0.1 + 1e-12));
        assert!(ratios_ok(&l));
        let m = graded_lines(
            &[0.0, 1.0, 9.0, 10.0, 5.0],
            0.7,
            &[(0.0, 1.0, 0.1), (9.0, 10.0, 0.1)],
            Some(5.0),
            1000,
        )
        .unwrap();
        let n = m.len();
        for i in 0..n {
            assert_eq!(m[i] - 5.0, 5.0 - m[n - 1 - i], "line {i}");
        }
        // far too small a size is refused before any line is built
        assert!(graded_lines(&[0.0, 10.0], 1e-12, &[], None, 2000).is_none());
        assert!(graded_lines(&[0.0, 10.0], 0.01, &[], None, 2000).is_some());
        assert!(ratios_ok(&m));
    }
}
