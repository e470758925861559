//! The contact indicator: one definition of "in contact", used by every output — the probes'
//! and the vertex grid's `in_contact` flags (JSON, VTK, the snapshot maps), the contact area,
//! fraction and boundary of [`super::contour`] and the lift-off bands of the profile figures.
//!
//! Every vertex of the [`VertexGrid`] gets a signed value `s` ([`contact_indicator`]):
//!
//! $$ s_i = \frac{|r_i|}{\hat k} - g_i, \qquad
//!    \hat k = \frac{\sum_{|r_j|>0} |r_j|}{\sum_{|r_j|>0} |w_j|}, $$
//!
//! with `r` the contact pressure (`reaction`), `g` the `gap` and `k̂` a secant foundation
//! stiffness estimated from the grid itself (the elastic half-space, and any grid not marked
//! otherwise). For a tensionless Winkler foundation ([`VertexGrid::tensionless_winkler`]) the
//! continuum problem is in contact exactly where `w > 0`, and `s` is the deflection `w` itself,
//! so the boundary is the zero line of the linearly interpolated deflection. (The formula above
//! gives `w` only when `r = k w` at every contact vertex — the lumped interpolation. With the
//! consistent one the nodal pressure of the last contact vertex is a fraction of `k w`, which
//! moved the zero toward that vertex and biased the contact area by a fraction of an element:
//! −2.7e-3 of the contact length on example 3.1, K = 71.68, 160 elements.) When `k̂` cannot be formed (no deflection
//! under the contact nodes) the reaction is scaled so that `max |r| / k̂ = max g`, and failing
//! that `k̂ = max |r|`. Tension reactions (a bilateral foundation) count as contact, which is what
//! they are: `|r|` is used.
//!
//! **Round-off is not contact.** A value with `|s| ≤ ε · n · S` ([`ROUNDOFF`], n the number of
//! vertices, S = [`displacement_scale`]: the largest |w|, the largest gap and the foundation's
//! settlement under the load, [`VertexGrid::settlement_scale`]) is set to 0, so a plate that does
//! not move has no contact, whichever part of it was modelled. The **tension indicator**
//! ([`tension_indicator`], bilateral foundations only) is `−w` for Winkler springs and `−r/k̂`
//! for a half-space, with the same rule; [`super::contour::tension_area`] is its positive region.
//!
//! **Contact is `s > 0`; `s ≤ 0` is lift-off.** A vertex with `s = 0` exactly (no pressure and no
//! gap) lies on the boundary: interpolation along a cell edge puts the crossing on that vertex.
//! Non-finite `s` (a NaN in the grid) is treated as `s = 0`.
//!
//! **At a vertex** the flag is `s > 0` ([`in_contact`]); **at any other point** it is the bilinear
//! interpolant of the vertex values over the grid cell that holds the point, `> 0`
//! ([`in_contact_at`]), with the cell's local coordinates mapped along each edge the contact
//! boundary crosses so that the interpolant's zero on that edge is the boundary's crossing
//! ([`indicator_at`]; for Winkler springs the map is the identity: along a cell edge the
//! bilinear interpolant is the linear interpolation of marching squares), so on a cell edge a
//! probe changes state exactly where the contact boundary crosses that edge. **Supported vertices** (w = 0 imposed, no foundation node: pressure and gap
//! zero) have `s = 0`: they lie on the contact boundary, pressed by nothing, and are *not* in
//! contact — as for the area, to which they add nothing. (Before, the vertex flags took a
//! second, nodal indicator that counted them in contact, so a plate carried by its clamped
//! edges showed contact vertices with a contact fraction of 0.)

use crate::result::VertexGrid;

/// Relative round-off threshold of the indicators: a vertex whose indicator is within
/// `ROUNDOFF · n · S` of zero (n the number of grid vertices, S the displacement scale of
/// [`displacement_scale`]) counts as exactly zero — on the boundary, neither contact nor
/// lift-off (nor tension).
pub const ROUNDOFF: f64 = f64::EPSILON;

/// The displacement scale S of the round-off threshold: the largest of the grid's largest
/// |w|, its largest gap and [`VertexGrid::settlement_scale`] (the foundation's settlement
/// under the load spread over the plate, a scale that does not vanish when the plate does not
/// move). Non-finite values are ignored.
pub fn displacement_scale(grid: &VertexGrid) -> f64 {
    let fin = |v: f64| if v.is_finite() { v.abs() } else { 0.0 };
    let s = grid.w.iter().chain(&grid.gap).fold(0.0f64, |a, &v| a.max(fin(v)));
    s.max(fin(grid.settlement_scale))
}

/// The secant foundation stiffness k̂ of the module docs (reaction per unit deflection,
/// estimated from the grid), with its fallbacks.
fn secant_stiffness(grid: &VertexGrid) -> f64 {
    let fin = |v: f64| if v.is_finite() { v } else { 0.0 };
    let (mut sum_r, mut sum_w, mut max_r, mut max_g) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for k in 0..grid.len() {
        let r = fin(grid.reaction[k]).abs();
        if r > 0.0 {
            sum_r += r;
            sum_w += fin(grid.w[k]).abs();
        }
        max_r = max_r.max(r);
        max_g = max_g.max(fin(grid.gap[k]));
    }
    if sum_r > 0.0 && sum_w > 0.0 && (sum_r / sum_w).is_finite() {
        sum_r / sum_w
    } else if max_r > 0.0 && max_g > 0.0 {
        max_r / max_g
    } else if max_r > 0.0 {
        max_r
    } else {
        1.0
    }
}

/// Zero the values within the round-off threshold of zero (see [`ROUNDOFF`]).
fn drop_roundoff(grid: &VertexGrid, mut s: Vec<f64>) -> Vec<f64> {
    let tau = ROUNDOFF * grid.len() as f64 * displacement_scale(grid);
    for v in &mut s {
        if v.abs() <= tau {
            *v = 0.0;
        }
    }
    s
}

/// The signed contact indicator of the module docs, one value per grid vertex
/// (`s > 0` contact, `s ≤ 0` lift-off; for a tensionless Winkler foundation `s = w`), with
/// values within the round-off threshold of zero set to zero ([`ROUNDOFF`]): a plate that
/// does not move (|w| at round-off of the settlement scale) is not in contact anywhere.
/// Returns an empty vector when the grid fails [`VertexGrid::check`].
pub fn contact_indicator(grid: &VertexGrid) -> Vec<f64> {
    if grid.check().is_err() {
        return Vec::new();
    }
    let fin = |v: f64| if v.is_finite() { v } else { 0.0 };
    if grid.tensionless_winkler {
        return drop_roundoff(grid, grid.w.iter().map(|&w| fin(w)).collect());
    }
    let k_hat = secant_stiffness(grid);
    let s = (0..grid.len())
        .map(|k| {
            let (r, g) = (grid.reaction[k], grid.gap[k]);
            if r.is_finite() && g.is_finite() {
                r.abs() / k_hat - g
            } else {
                0.0
            }
        })
        .collect();
    drop_roundoff(grid, s)
}

/// The signed tension indicator, one value per grid vertex (`t > 0` where the foundation
/// pulls the plate): for a bilateral Winkler foundation `t = −w` (the continuum reaction is
/// `k w`, the same reading of the grid as the contact indicator `s = w` of a tensionless
/// one), for a bilateral half-space `t = −r / k̂` (the reaction's sign, scaled to a
/// displacement like the contact indicator); zero everywhere for a tensionless foundation
/// (it cannot pull). Round-off is dropped as in [`contact_indicator`]. Empty for a grid that
/// fails [`VertexGrid::check`].
pub fn tension_indicator(grid: &VertexGrid) -> Vec<f64> {
    if grid.check().is_err() {
        return Vec::new();
    }
    if !grid.bilateral {
        return vec![0.0; grid.len()];
    }
    let fin = |v: f64| if v.is_finite() { v } else { 0.0 };
    let t = if grid.winkler {
        grid.w.iter().map(|&w| -fin(w)).collect()
    } else {
        let k_hat = secant_stiffness(grid);
        grid.reaction.iter().map(|&r| -fin(r) / k_hat).collect()
    };
    drop_roundoff(grid, t)
}

/// The vertex flags of the indicator: `s > 0` (empty when the grid fails [`VertexGrid::check`]).
pub fn in_contact(s: &[f64]) -> Vec<bool> {
    s.iter().map(|&v| v > 0.0).collect()
}

/// Whether the point (x, y) of the plate is in contact: [`indicator_at`] is positive (false for
/// an empty or malformed `s`).
pub fn in_contact_at(grid: &VertexGrid, s: &[f64], x: f64, y: f64) -> bool {
    indicator_at(grid, s, x, y) > 0.0
}

/// The indicator at the point (x, y) of the plate: the bilinear interpolant of the vertex
/// indicator `s` ([`contact_indicator`] of `grid`) over the cell that holds the point, in local
/// coordinates that each crossed cell edge maps piecewise linearly so that the interpolant
/// vanishes on that edge where the contact boundary crosses it
/// ([`super::contour::edge_crossing`]; for Winkler springs that is the linear zero, and the
/// map is the identity), blended bilinearly between opposite edges. Points
/// outside the grid are clamped onto it; 0 (the boundary: not in contact) for an empty or
/// malformed `s`. On a grid with a cell mask ([`VertexGrid::cells`]) the cell is a plate cell:
/// a point on the edge between a plate cell and an opening (or the outside of the outline)
/// reads the plate cell, and a point off the plate the nearest plate cell around it, clamped
/// onto it, so the meaningless values of vertices of no plate cell never bleed in.
pub fn indicator_at(grid: &VertexGrid, s: &[f64], x: f64, y: f64) -> f64 {
    let (nx, ny) = (grid.nx(), grid.ny());
    if nx < 2 || ny < 2 || s.len() != nx * ny {
        return 0.0;
    }
    let cell = |c: &[f64], v: f64| -> (usize, f64) {
        let i = c.partition_point(|&t| t <= v).clamp(1, c.len() - 1) - 1;
        let t = ((v - c[i]) / (c[i + 1] - c[i])).clamp(0.0, 1.0);
        (i, t)
    };
    let ((mut i, mut tx), (mut j, mut ty)) = (cell(&grid.xs, x), cell(&grid.ys, y));
    if !grid.cell_on_plate(i, j) {
        if let Some((a, b)) = nearest_plate_cell(grid, i, j, x, y) {
            let local = |c: &[f64], k: usize, v: f64| ((v - c[k]) / (c[k + 1] - c[k])).clamp(0.0, 1.0);
            (i, j, tx, ty) = (a, b, local(&grid.xs, a, x), local(&grid.ys, b, y));
        }
    }
    let v = |a: usize, b: usize| s[grid.index(a, b)];
    // the cell's local coordinates moved along each crossed edge so that the interpolant's
    // zero there is the contact boundary's crossing (`edge_crossing`: the linear zero itself
    // for Winkler springs, the half-space's edge law otherwise), blended across the cell
    let along = |t: f64, lo: (usize, usize), hi: (usize, usize)| {
        let (a, b) = (v(lo.0, lo.1), v(hi.0, hi.1));
        if (a > 0.0) == (b > 0.0) {
            return t;
        }
        let (linear, at) = (a / (a - b), super::contour::edge_crossing(grid, s, lo, hi));
        if !(at > 0.0 && at < 1.0) || at == linear {
            return t;
        }
        if t <= at {
            t * linear / at
        } else {
            linear + (t - at) * (1.0 - linear) / (1.0 - at)
        }
    };
    let (tx, ty) = (
        (1.0 - ty) * along(tx, (i, j), (i + 1, j)) + ty * along(tx, (i, j + 1), (i + 1, j + 1)),
        (1.0 - tx) * along(ty, (i, j), (i, j + 1)) + tx * along(ty, (i + 1, j), (i + 1, j + 1)),
    );
    (1.0 - tx) * (1.0 - ty) * v(i, j)
        + tx * (1.0 - ty) * v(i + 1, j)
        + tx * ty * v(i + 1, j + 1)
        + (1.0 - tx) * ty * v(i, j + 1)
}

/// The plate cell among the 3 × 3 cells around cell (i, j) nearest to (x, y) (distance to its
/// closed rectangle; the first in row order on a tie), if any.
fn nearest_plate_cell(grid: &VertexGrid, i: usize, j: usize, x: f64, y: f64) -> Option<(usize, usize)> {
    let (cx, cy) = (grid.nx() - 1, grid.ny() - 1);
    let gap = |lo: f64, hi: f64, v: f64| (lo - v).max(v - hi).max(0.0);
    let mut best: Option<(f64, (usize, usize))> = None;
    for b in j.saturating_sub(1)..(j + 2).min(cy) {
        for a in i.saturating_sub(1)..(i + 2).min(cx) {
            if !grid.cell_on_plate(a, b) {
                continue;
            }
            let d = gap(grid.xs[a], grid.xs[a + 1], x).hypot(gap(grid.ys[b], grid.ys[b + 1], y));
            if best.is_none_or(|(bd, _)| d < bd) {
                best = Some((d, (a, b)));
            }
        }
    }
    best.map(|(_, c)| c)
}
