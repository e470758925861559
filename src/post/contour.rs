//! Contact boundary and contact area by marching squares on the vertex grid, from the
//! signed indicators of [`super::contact`] (contact is `s > 0`, lift-off `s ≤ 0`).
//!
//! # Marching squares, one polygon set per cell
//!
//! In each grid cell the region `s > 0` is approximated by the polygon through its contact
//! corners and the points where the cell edges cross the contact edge (below: where `s`,
//! linear along the edge, is zero; on a tensionless half-space the edge's own law).
//! The ambiguous *saddle* cell (two opposite corners in contact, the other two lifted) is
//! resolved by the cell-centre value `(s₀+s₁+s₂+s₃)/4`: positive joins the two contact corners
//! into one hexagon, otherwise they are two separate triangles. The same polygons give both
//! the area ([`contact_area`], [`positive_region_area`]) and the boundary
//! ([`contact_boundary`], [`positive_region_boundary`]), so the two always agree: the sum of the
//! signed areas ([`signed_area`]) of the returned curves equals the area, to round-off.
//!
//! The boundary is the boundary of the union of the cell polygons: the directed polygon edges
//! of all cells are collected and edges shared by two neighbouring cells (which run in opposite
//! directions) cancel. What remains is the interior contact curve *plus* the parts of the plate
//! outline that are in contact, so curves reaching the outline are closed along it. The
//! remaining edges are chained into closed polylines; where two contact regions touch at a
//! single vertex, the walk takes the leftmost turn, so touching regions give separate curves.
//!
//! # Where an edge crosses
//!
//! On a grid edge from a vertex in contact ($s > 0$) to a lifted one, the crossing is where
//! `s`, linear along the edge, is zero — for a Winkler foundation, whose indicator is the
//! deflection, smooth across the contact edge. A **tensionless half-space** is not linear
//! there: at a smooth edge of a contact whose extent is free the pressure vanishes like the
//! square root of the distance d inside, $p \approx A\sqrt d$, and the gap grows like its 3/2
//! power outside; the half-plane's surface displacement under $A\sqrt{-x}$ ($x < 0$), from
//! $\partial u/\partial x = -\frac{2(1-\nu^2)}{\pi E}\int p(s)/(x-s)\,ds$ (K. L. Johnson,
//! *Contact Mechanics*, 1985, eq. 2.25b), has the leading term $g \approx \kappa A d^{3/2}$,
//! $\kappa = 4(1-\nu_s^2)/(3E_s)$ ([`crate::assembly::System::edge_compliance`]). The
//! crossing is where these two profiles take the contact vertex's pressure p and the lifted
//! vertex's gap g, at the fraction t of the edge (length h) from the contact vertex:
//! $(1-t)^{3/2}/\sqrt t = g/(\kappa p h)$, in closed form by [`edge_fraction`]. The linear
//! rule between $p/\hat k$ ($\propto\sqrt d$) and $-g$ ($\propto d^{3/2}$) put the crossing
//! next to the lifted vertex whatever its distance, so the area moved erratically by O(h)
//! as the mesh was refined (ex32-point-g300: 0.31 %, 0.40 %, 0.31 % of the plate per halving
//! from 32² to 256², no contraction); with the law it contracts (1.00 %, 0.50 %, 0.27 %, 0.12 %
//! from 16² to 256²; docs/accuracy-cost.md). It is first order: the distances are along the
//! grid line, and where the line crosses the edge at an angle θ to its normal the profiles
//! hold with κ cos θ (tests: a Hertz disk). Where p or g is not positive and finite, the
//! crossing is linear.
//!
//! # Plates that are not rectangles
//!
//! A grid with a cell mask ([`VertexGrid::cells`]: an L-shaped outline, openings) is treated
//! as the union of its plate cells: only they contribute polygons, so the area is clipped to
//! the plate, the fraction is relative to the plate cells' area (not the bounding box), and a
//! contact region reaching the outline or an opening's edge is closed along that edge (the
//! boundary of the plate cells generalises the grid border). Vertices of no plate cell are
//! never read. [`plate_boundary`] is that boundary itself: the outline counter-clockwise, each
//! opening clockwise. Without a mask every cell is plate and nothing changes.
//!
//! # What is returned
//!
//! Every polyline is closed (first point == last point) and oriented with the contact region on
//! its left: **counter-clockwise around contact**, hence clockwise around a lifted hole inside a
//! contact region. Points collinear along a grid line are dropped. When no vertex of a plate
//! cell is lifted (the whole plate in contact) [`contact_boundary`] returns an **empty list**: there is no curve
//! separating contact from lift-off ([`positive_region_boundary`] returns the outline instead,
//! [`positive_region_boundary_on`] the outline and the openings).
//! When nothing is in contact the list is empty as well. A grid that fails
//! [`VertexGrid::check`] gives an empty list and zero area.

pub use super::contact::{contact_indicator, displacement_scale, tension_indicator, ROUNDOFF};
use crate::result::VertexGrid;
use std::collections::BTreeMap;

/// A point of the marching-squares construction, named by where it lives so that two cells
/// sharing an edge produce bit-identical points.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
enum Key {
    /// grid vertex (i, j)
    V(usize, usize),
    /// crossing on the horizontal edge (i, j)–(i+1, j)
    H(usize, usize),
    /// crossing on the vertical edge (i, j)–(i, j+1)
    E(usize, usize),
}

/// A scalar field on a rectilinear grid, values row-major with x fastest, over the grid cells
/// that are plate.
struct Field<'a> {
    xs: &'a [f64],
    ys: &'a [f64],
    /// which cells are plate (row-major, x fastest); empty: every cell
    cells: &'a [bool],
    s: Vec<f64>,
    /// the half-space's edge law at the crossings (module docs, "Where an edge crosses");
    /// `None`: linear crossings
    edge: Option<EdgeLaw<'a>>,
}

impl<'a> Field<'a> {
    /// `None` when the sizes disagree, a direction has fewer than two coordinates, the
    /// coordinates are not finite and strictly increasing, or a non-empty cell mask does not
    /// have `(nx − 1)(ny − 1)` entries.
    fn new(xs: &'a [f64], ys: &'a [f64], cells: &'a [bool], s: &[f64]) -> Option<Self> {
        let ok_axis =
            |v: &[f64]| v.len() >= 2 && v.iter().all(|c| c.is_finite()) && v.windows(2).all(|p| p[0] < p[1]);
        if !ok_axis(xs) || !ok_axis(ys) || s.len() != xs.len() * ys.len() {
            return None;
        }
        if !cells.is_empty() && cells.len() != (xs.len() - 1) * (ys.len() - 1) {
            return None;
        }
        let s = s.iter().map(|&v| if v.is_finite() { v } else { 0.0 }).collect();
        Some(Field { xs, ys, cells, s, edge: None })
    }

    /// The same field with the half-space's edge law at its crossings.
    fn with_edge_law(self, edge: EdgeLaw<'a>) -> Self {
        Field { edge: Some(edge), ..self }
    }

    /// Whether cell (i, j) is plate.
    fn on_plate(&self, i: usize, j: usize) -> bool {
        self.cells.is_empty() || self.cells[j * (self.nx() - 1) + i]
    }

    /// The plate cells (i, j), row by row, x fastest.
    fn plate_cells(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        (0..self.ny() - 1)
            .flat_map(move |j| (0..self.nx() - 1).map(move |i| (i, j)))
            .filter(|&(i, j)| self.on_plate(i, j))
    }

    fn nx(&self) -> usize {
        self.xs.len()
    }

    fn ny(&self) -> usize {
        self.ys.len()
    }

    fn at(&self, i: usize, j: usize) -> f64 {
        self.s[j * self.nx() + i]
    }

    fn inside(&self, c: (usize, usize)) -> bool {
        self.at(c.0, c.1) > 0.0
    }

    /// Zero crossing on the edge between two grid-adjacent vertices, exactly one of which is
    /// inside. Always evaluated from the lower-index vertex so both cells agree.
    fn crossing(&self, a: (usize, usize), b: (usize, usize)) -> Key {
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        let t = self.fraction(lo, hi);
        if t <= 0.0 {
            Key::V(lo.0, lo.1)
        } else if t >= 1.0 {
            Key::V(hi.0, hi.1)
        } else if lo.1 == hi.1 {
            Key::H(lo.0, lo.1)
        } else {
            Key::E(lo.0, lo.1)
        }
    }

    /// Where `s` crosses zero on the grid edge `lo`–`hi` (`hi` the next vertex along x or y,
    /// exactly one of the two inside), as the fraction of the way from `lo` to `hi`: the zero
    /// of the linear interpolant, or, with the edge law, where a pressure $A\sqrt d$ from the
    /// edge inside and the gap $\kappa A d^{3/2}$ outside take the contact vertex's pressure
    /// and the lifted vertex's gap ([`edge_fraction`]; linear where either is not positive).
    /// A function of the edge alone, so the two cells that share it agree bit for bit.
    fn fraction(&self, lo: (usize, usize), hi: (usize, usize)) -> f64 {
        crossing_fraction(self.xs, self.ys, &self.s, self.edge, lo, hi)
    }

    /// Coordinates of a key (crossings recomputed from the canonical edge direction).
    fn point(&self, k: Key) -> [f64; 2] {
        match k {
            Key::V(i, j) => [self.xs[i], self.ys[j]],
            Key::H(i, j) => {
                let t = self.fraction((i, j), (i + 1, j));
                [self.xs[i] + t * (self.xs[i + 1] - self.xs[i]), self.ys[j]]
            }
            Key::E(i, j) => {
                let t = self.fraction((i, j), (i, j + 1));
                [self.xs[i], self.ys[j] + t * (self.ys[j + 1] - self.ys[j])]
            }
        }
    }

    /// The counter-clockwise polygons of `s > 0` in cell (i, j) (zero, one or two of them).
    fn cell_polygons(&self, i: usize, j: usize) -> Vec<Vec<Key>> {
        let c = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
        let inside = c.map(|v| self.inside(v));
        let count = inside.iter().filter(|&&b| b).count();
        if count == 0 {
            return Vec::new();
        }
        let saddle = count == 2 && inside[0] == inside[2];
        let mut polys = Vec::new();
        if saddle {
            let centre = c.iter().map(|&(a, b)| self.at(a, b)).sum::<f64>() / 4.0;
            if centre > 0.0 {
                polys.push(self.walk(&c, &inside));
            } else {
                for k in 0..4 {
                    if inside[k] {
                        let next = self.crossing(c[k], c[(k + 1) % 4]);
                        let prev = self.crossing(c[(k + 3) % 4], c[k]);
                        polys.push(vec![Key::V(c[k].0, c[k].1), next, prev]);
                    }
                }
            }
        } else {
            polys.push(self.walk(&c, &inside));
        }
        polys.into_iter().map(dedup_cyclic).filter(|p| p.len() >= 3).collect()
    }

    /// Walk the cell corners counter-clockwise, emitting inside corners and crossings.
    fn walk(&self, c: &[(usize, usize); 4], inside: &[bool; 4]) -> Vec<Key> {
        let mut poly = Vec::with_capacity(6);
        for k in 0..4 {
            let n = (k + 1) % 4;
            if inside[k] {
                poly.push(Key::V(c[k].0, c[k].1));
            }
            if inside[k] != inside[n] {
                poly.push(self.crossing(c[k], c[n]));
            }
        }
        poly
    }

    /// Every vertex of a plate cell is positive (with no plate cell: false).
    fn all_positive(&self) -> bool {
        if self.cells.is_empty() {
            return self.s.iter().all(|&v| v > 0.0);
        }
        let mut any = false;
        for (i, j) in self.plate_cells() {
            any = true;
            if [(i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)].iter().any(|&c| !self.inside(c)) {
                return false;
            }
        }
        any
    }

    fn area(&self) -> f64 {
        let mut area = 0.0;
        for (i, j) in self.plate_cells() {
            for p in self.cell_polygons(i, j) {
                let pts: Vec<[f64; 2]> = p.iter().map(|&k| self.point(k)).collect();
                area += shoelace(&pts);
            }
        }
        area
    }

    /// The area of `s > 0` and its fraction of the plate's area ((0, 0) without a plate cell).
    fn area_and_fraction(&self) -> (f64, f64) {
        let (a, plate) = (self.area(), self.plate_area());
        if plate > 0.0 {
            (a, a / plate)
        } else {
            (0.0, 0.0)
        }
    }

    /// The plate's area: the bounding rectangle without a cell mask, else the sum of the
    /// plate cells' areas.
    fn plate_area(&self) -> f64 {
        if self.cells.is_empty() {
            return (self.xs[self.nx() - 1] - self.xs[0]) * (self.ys[self.ny() - 1] - self.ys[0]);
        }
        self.plate_cells().map(|(i, j)| (self.xs[i + 1] - self.xs[i]) * (self.ys[j + 1] - self.ys[j])).sum()
    }

    fn loops(&self) -> Vec<Vec<[f64; 2]>> {
        // Directed edges of all plate cells' polygons; opposite pairs cancel.
        let mut edges: BTreeMap<(Key, Key), usize> = BTreeMap::new();
        for (i, j) in self.plate_cells() {
            for p in self.cell_polygons(i, j) {
                for k in 0..p.len() {
                    let (a, b) = (p[k], p[(k + 1) % p.len()]);
                    match edges.get_mut(&(b, a)) {
                        Some(n) if *n > 0 => *n -= 1,
                        _ => *edges.entry((a, b)).or_insert(0) += 1,
                    }
                }
            }
        }
        let mut out: BTreeMap<Key, Vec<Key>> = BTreeMap::new();
        let mut remaining = 0usize;
        for (&(a, b), &n) in &edges {
            for _ in 0..n {
                out.entry(a).or_default().push(b);
                remaining += 1;
            }
        }
        let mut loops = Vec::new();
        while remaining > 0 {
            let start = match out.iter().find(|(_, v)| !v.is_empty()) {
                Some((&k, _)) => k,
                None => break,
            };
            let mut keys = vec![start];
            let mut prev = start;
            let mut cur = out.get_mut(&start).map(|v| v.remove(0)).unwrap_or(start);
            remaining -= 1;
            while cur != start {
                keys.push(cur);
                let next = {
                    let cands = match out.get_mut(&cur) {
                        Some(v) if !v.is_empty() => v,
                        _ => break, // cannot happen: in- and out-degrees balance
                    };
                    let idx = if cands.len() == 1 { 0 } else { self.leftmost(prev, cur, cands) };
                    cands.remove(idx)
                };
                remaining -= 1;
                prev = cur;
                cur = next;
            }
            let mut pts: Vec<[f64; 2]> = keys.iter().map(|&k| self.point(k)).collect();
            simplify_axis_collinear(&mut pts);
            if pts.len() >= 3 {
                pts.push(pts[0]);
                loops.push(pts);
            }
        }
        loops
    }

    /// Index of the candidate making the largest left turn after the move prev → cur.
    fn leftmost(&self, prev: Key, cur: Key, cands: &[Key]) -> usize {
        let (p, c) = (self.point(prev), self.point(cur));
        let din = [c[0] - p[0], c[1] - p[1]];
        let mut best = (f64::NEG_INFINITY, 0);
        for (idx, &k) in cands.iter().enumerate() {
            let q = self.point(k);
            let d = [q[0] - c[0], q[1] - c[1]];
            let ang = (din[0] * d[1] - din[1] * d[0]).atan2(din[0] * d[0] + din[1] * d[1]);
            if ang > best.0 {
                best = (ang, idx);
            }
        }
        best.1
    }
}

fn dedup_cyclic(mut p: Vec<Key>) -> Vec<Key> {
    p.dedup();
    while p.len() > 1 && p.first() == p.last() {
        p.pop();
    }
    p
}

/// Drop points that lie on a straight axis-parallel run between their neighbours (open,
/// cyclic list). Geometry is unchanged.
fn simplify_axis_collinear(pts: &mut Vec<[f64; 2]>) {
    let between = |u: f64, v: f64, w: f64| (u <= v && v <= w) || (w <= v && v <= u);
    let redundant = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        (a[0] == b[0] && b[0] == c[0] && between(a[1], b[1], c[1]))
            || (a[1] == b[1] && b[1] == c[1] && between(a[0], b[0], c[0]))
    };
    while pts.len() > 3 {
        let n = pts.len();
        let mut keep: Vec<[f64; 2]> = Vec::with_capacity(n);
        for k in 0..n {
            let a = keep.last().copied().unwrap_or(pts[n - 1]);
            if !redundant(a, pts[k], pts[(k + 1) % n]) {
                keep.push(pts[k]);
            }
        }
        if keep.len() == n || keep.len() < 3 {
            break;
        }
        *pts = keep;
    }
}

fn shoelace(pts: &[[f64; 2]]) -> f64 {
    let n = pts.len();
    let mut a = 0.0;
    for k in 0..n {
        let p = pts[k];
        let q = pts[(k + 1) % n];
        a += p[0] * q[1] - q[0] * p[1];
    }
    0.5 * a
}

/// Signed area of a polygon (shoelace formula): positive when counter-clockwise. A closing
/// repeat of the first point is allowed and changes nothing.
pub fn signed_area(poly: &[[f64; 2]]) -> f64 {
    shoelace(poly)
}

/// Tension area (region `t > 0` of [`tension_indicator`], marching-squares polygons of the
/// plate cells) and tension fraction (area / plate area). `(0, 0)` for a tensionless
/// foundation and for a malformed grid.
pub fn tension_area(grid: &VertexGrid) -> (f64, f64) {
    let t = tension_indicator(grid);
    positive_region_area_on(&grid.xs, &grid.ys, &grid.cells, &t)
}

/// Closed boundary curves of the region `s > 0` of a field on a rectilinear grid
/// (`xs`, `ys` strictly increasing, `s` row-major with x fastest). Counter-clockwise around the
/// positive region, closed along the grid outline where the region reaches it; a field
/// positive everywhere gives the outline itself. Empty for malformed input. On the
/// [`contact_indicator`] or [`tension_indicator`] of a grid: the polygons that fill the contact
/// or tension region of a map (non-zero or even-odd rule). Every cell counts as plate: for a
/// grid with a cell mask see [`positive_region_boundary_on`].
pub fn positive_region_boundary(xs: &[f64], ys: &[f64], s: &[f64]) -> Vec<Vec<[f64; 2]>> {
    positive_region_boundary_on(xs, ys, &[], s)
}

/// [`positive_region_boundary`] over the plate cells only (`cells` row-major, x fastest,
/// `(nx − 1)(ny − 1)` entries; empty: every cell, as [`VertexGrid::cells`]): the region is
/// clipped to the plate, and where it reaches the plate's edge — its outline or an opening's
/// edge — the curve closes along that edge. A field positive on every plate cell gives the
/// boundary of the plate cells ([`plate_boundary`]). Vertices of no plate cell are never read.
/// Empty for malformed input (a mask of another length included).
pub fn positive_region_boundary_on(xs: &[f64], ys: &[f64], cells: &[bool], s: &[f64]) -> Vec<Vec<[f64; 2]>> {
    match Field::new(xs, ys, cells, s) {
        Some(f) => f.loops(),
        None => Vec::new(),
    }
}

/// Area of the region `s > 0` (marching-squares cell polygons) and its fraction of the grid's
/// bounding rectangle. `(0, 0)` for malformed input. For a grid with a cell mask see
/// [`positive_region_area_on`].
pub fn positive_region_area(xs: &[f64], ys: &[f64], s: &[f64]) -> (f64, f64) {
    positive_region_area_on(xs, ys, &[], s)
}

/// [`positive_region_area`] over the plate cells only (`cells` as in
/// [`positive_region_boundary_on`]), and its fraction of the plate cells' area (the bounding
/// rectangle's when `cells` is empty). `(0, 0)` for malformed input and for a mask without a
/// plate cell.
pub fn positive_region_area_on(xs: &[f64], ys: &[f64], cells: &[bool], s: &[f64]) -> (f64, f64) {
    Field::new(xs, ys, cells, s).map_or((0.0, 0.0), |f| f.area_and_fraction())
}

/// The area of the plate of a vertex grid: the sum of its plate cells' areas (the bounding
/// rectangle's without a cell mask). 0 for a malformed grid.
pub fn plate_area(grid: &VertexGrid) -> f64 {
    match Field::new(&grid.xs, &grid.ys, &grid.cells, &vec![0.0; grid.len()]) {
        Some(f) => f.plate_area(),
        None => 0.0,
    }
}

/// The boundary of the plate cells of a vertex grid, closed polylines (first point == last
/// point): the outline counter-clockwise, each opening clockwise (the plate on the left, as
/// every curve of this module), collinear points dropped. Without a cell mask: the grid's
/// bounding rectangle. Empty for a malformed grid. What the maps draw as the plate's edge.
pub fn plate_boundary(grid: &VertexGrid) -> Vec<Vec<[f64; 2]>> {
    if grid.xs.len() < 2 || grid.ys.len() < 2 {
        return Vec::new();
    }
    positive_region_boundary_on(&grid.xs, &grid.ys, &grid.cells, &vec![1.0; grid.len()])
}

/// The values the half-space's edge law reads ([`VertexGrid::edge_compliance`]).
#[derive(Debug, Clone, Copy)]
struct EdgeLaw<'a> {
    /// pressure per vertex (the contact side)
    reaction: &'a [f64],
    /// gap per vertex (the lifted side)
    gap: &'a [f64],
    /// κ = 4(1 − ν_s²)/(3E_s)
    kappa: f64,
}

/// Where a smooth contact edge lies on a grid edge of length h from a vertex in contact with
/// pressure p to a lifted one with gap g, as the fraction t of the way from the contact
/// vertex, given $c = g/(\kappa p h)$: with the pressure $A\sqrt{d}$ at the distance d inside
/// the edge and the gap $\kappa A d^{3/2}$ outside, $p = A\sqrt{th}$ and $g = \kappa A
/// ((1-t)h)^{3/2}$, so $(1-t)^{3/2}/\sqrt t = c$; with $u = 1 - t$ that is the cubic $u^3 +
/// c^2u - c^2 = 0$, whose one real root is $u = \frac{2c}{\sqrt3}\sinh\big(\tfrac13
/// \operatorname{arsinh}\tfrac{3\sqrt3}{2c}\big)$ (the hyperbolic form of Cardano's formula,
/// without cancellation for any c > 0). c = 0 (the lifted vertex on the edge): t = 1; c → ∞: t
/// → 0. Always in [0, 1].
pub fn edge_fraction(c: f64) -> f64 {
    if c.is_nan() || c <= 0.0 {
        return 1.0;
    }
    if c == f64::INFINITY {
        return 0.0;
    }
    let sqrt3 = 3f64.sqrt();
    let u = 2.0 * c / sqrt3 * ((1.5 * sqrt3 / c).asinh() / 3.0).sinh();
    (1.0 - u).clamp(0.0, 1.0)
}

/// [`Field::fraction`] on the vertex values `s` of a grid with vertex coordinates `xs`, `ys`
/// (row-major, x fastest), with or without the edge law.
fn crossing_fraction(
    xs: &[f64],
    ys: &[f64],
    s: &[f64],
    law: Option<EdgeLaw<'_>>,
    lo: (usize, usize),
    hi: (usize, usize),
) -> f64 {
    let k = |v: (usize, usize)| v.1 * xs.len() + v.0;
    let (s0, s1) = (s[k(lo)], s[k(hi)]);
    let linear = s0 / (s0 - s1);
    let Some(law) = law else { return linear };
    let (inside, out) = if s0 > 0.0 { (lo, hi) } else { (hi, lo) };
    let (p, g) = (law.reaction[k(inside)], law.gap[k(out)]);
    let h = (xs[hi.0] - xs[lo.0]) + (ys[hi.1] - ys[lo.1]);
    if !(p > 0.0 && g >= 0.0 && p.is_finite() && g.is_finite()) {
        return linear;
    }
    // the edge's distance from the contact vertex, as a fraction of the edge
    let t = edge_fraction(g / (law.kappa * p * h));
    if inside == lo {
        t
    } else {
        1.0 - t
    }
}

/// The edge law a grid's contact boundary follows: a tensionless half-space's
/// ([`VertexGrid::edge_compliance`] > 0, set for nothing else); `None` (linear crossings)
/// otherwise.
fn edge_law(grid: &VertexGrid) -> Option<EdgeLaw<'_>> {
    (grid.edge_compliance > 0.0).then_some(EdgeLaw {
        reaction: &grid.reaction,
        gap: &grid.gap,
        kappa: grid.edge_compliance,
    })
}

/// Where the contact boundary crosses the grid edge from vertex `lo` to `hi` (the next vertex
/// along x or y; exactly one of the two with `s > 0`), as the fraction of the way from `lo`:
/// the crossing of [`contact_boundary`] and [`contact_area`] on that edge, for the grid's
/// [`contact_indicator`] `s`. The point rule ([`super::contact::indicator_at`]) reads it, so a
/// point on a cell edge changes state exactly there.
pub fn edge_crossing(grid: &VertexGrid, s: &[f64], lo: (usize, usize), hi: (usize, usize)) -> f64 {
    crossing_fraction(&grid.xs, &grid.ys, s, edge_law(grid), lo, hi)
}

/// The field of a grid's contact indicator, with the half-space's edge law when the
/// foundation is a tensionless half-space (a Winkler foundation's indicator w is smooth across
/// the edge: linear crossings). `None` for a malformed grid.
fn contact_field(grid: &VertexGrid) -> Option<Field<'_>> {
    let f = Field::new(&grid.xs, &grid.ys, &grid.cells, &contact_indicator(grid))?;
    Some(match edge_law(grid) {
        Some(law) => f.with_edge_law(law),
        None => f,
    })
}

/// Closed polylines separating contact from lift-off on the full plate, counter-clockwise around
/// contact (clockwise around lifted holes), first point == last point; where contact reaches
/// the plate's edge (its outline or an opening's edge) they close along it. Empty when the
/// whole plate is in contact, when nothing is, and for a malformed grid. Only the plate cells
/// ([`VertexGrid::cells`]) are read. See the module docs.
pub fn contact_boundary(grid: &VertexGrid) -> Vec<Vec<[f64; 2]>> {
    match contact_field(grid) {
        Some(f) if !f.all_positive() => f.loops(),
        _ => Vec::new(),
    }
}

/// The contact region of a grid as closed polylines that fill it (non-zero or even-odd rule):
/// the curves of [`contact_boundary`], and the plate's boundary when the whole plate is in
/// contact. What the contact map fills. Empty for a malformed grid.
pub fn contact_region(grid: &VertexGrid) -> Vec<Vec<[f64; 2]>> {
    contact_field(grid).map(|f| f.loops()).unwrap_or_default()
}

/// Contact area (region `s > 0`, marching-squares polygons of the plate cells) and contact
/// fraction (area / plate area, the plate cells' area), consistent with [`contact_boundary`]:
/// the signed areas of the curves add up to the area (the all-contact case gives the full
/// plate area and fraction 1).
pub fn contact_area(grid: &VertexGrid) -> (f64, f64) {
    contact_field(grid).map_or((0.0, 0.0), |f| f.area_and_fraction())
}

#[cfg(test)]
mod tests;
