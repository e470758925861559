//! Tests of the marching-squares contours, areas and boundaries.

use super::*;

fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n).map(|k| a + (b - a) * k as f64 / (n - 1) as f64).collect()
}

fn field(xs: &[f64], ys: &[f64], f: impl Fn(f64, f64) -> f64) -> Vec<f64> {
    let mut s = Vec::with_capacity(xs.len() * ys.len());
    for &y in ys {
        for &x in xs {
            s.push(f(x, y));
        }
    }
    s
}

/// A grid whose indicator is exactly `w` (Winkler: r = k w⁺, gap = w⁻).
fn winkler_grid(xs: &[f64], ys: &[f64], k: f64, w: impl Fn(f64, f64) -> f64) -> VertexGrid {
    let wv = field(xs, ys, w);
    let n = wv.len();
    VertexGrid {
        xs: xs.to_vec(),
        ys: ys.to_vec(),
        reaction: wv.iter().map(|&w| k * w.max(0.0)).collect(),
        gap: wv.iter().map(|&w| (-w).max(0.0)).collect(),
        in_contact: wv.iter().map(|&w| w > 0.0).collect(),
        w: wv,
        mx: vec![0.0; n],
        my: vec![0.0; n],
        mxy: vec![0.0; n],
        tensionless_winkler: true,
        winkler: true,
        ..Default::default()
    }
}

fn assert_closed(loops: &[Vec<[f64; 2]>]) {
    for l in loops {
        assert!(l.len() >= 4, "loop too short: {l:?}");
        assert_eq!(l.first(), l.last());
        assert!(l.iter().all(|p| p[0].is_finite() && p[1].is_finite()));
    }
}

fn total_signed(loops: &[Vec<[f64; 2]>]) -> f64 {
    loops.iter().map(|l| signed_area(l)).sum()
}

#[test]
fn circular_patch_area_and_radius() {
    let r0 = 0.5;
    let xs = linspace(-1.0, 1.0, 161);
    let g = winkler_grid(&xs, &xs, 1000.0, |x, y| r0 - (x * x + y * y).sqrt());
    let s = contact_indicator(&g);
    let exact = field(&xs, &xs, |x, y| r0 - (x * x + y * y).sqrt());
    for (a, b) in s.iter().zip(&exact) {
        assert!((a - b).abs() < 1e-12, "indicator is w for Winkler");
    }
    let loops = contact_boundary(&g);
    assert_eq!(loops.len(), 1);
    assert_closed(&loops);
    let h = 2.0 / 160.0;
    for p in &loops[0] {
        let r = (p[0] * p[0] + p[1] * p[1]).sqrt();
        // linear interpolation of r along an edge of length h: error ≤ h²/(2 r0)
        assert!((r - r0).abs() <= h * h / (2.0 * r0), "r = {r}");
    }
    let (area, frac) = contact_area(&g);
    let exact_area = std::f64::consts::PI * r0 * r0;
    assert!((area - exact_area).abs() / exact_area < 1e-3, "{area}");
    assert!((frac - area / 4.0).abs() < 1e-15);
    let a_loop = signed_area(&loops[0]);
    assert!(a_loop > 0.0, "counter-clockwise around contact");
    assert!((a_loop - area).abs() < 1e-12);
}

#[test]
fn circular_patch_converges_quadratically() {
    let r0 = 0.37;
    let exact = std::f64::consts::PI * r0 * r0;
    let err = |n: usize| {
        let xs = linspace(-1.0, 1.0, n);
        let s = field(&xs, &xs, |x, y| r0 - (x * x + y * y).sqrt());
        (positive_region_area(&xs, &xs, &s).0 - exact).abs()
    };
    let (e1, e2) = (err(41), err(161));
    assert!(e2 < e1 / 8.0, "{e1} {e2}");
}

#[test]
fn half_plane_is_exact() {
    let xs = linspace(-1.0, 1.0, 11);
    let ys = linspace(-0.5, 0.5, 7);
    let s = field(&xs, &ys, |x, _| x - 0.33);
    let loops = positive_region_boundary(&xs, &ys, &s);
    assert_eq!(loops.len(), 1);
    assert_closed(&loops);
    // the rectangle [0.33, 1] × [-0.5, 0.5] after collinear points are dropped
    assert_eq!(loops[0].len(), 5);
    let a = signed_area(&loops[0]);
    assert!((a - 0.67).abs() < 1e-12, "{a}");
    let (area, frac) = positive_region_area(&xs, &ys, &s);
    assert!((area - 0.67).abs() < 1e-12);
    assert!((frac - 0.335).abs() < 1e-12);
    for p in &loops[0] {
        assert!(((p[0] - 0.33).abs() < 1e-12 || p[0] == 1.0) && p[1].abs() == 0.5);
    }
}

#[test]
fn patch_touching_an_edge_is_closed_along_the_outline() {
    let r0 = 0.5;
    let xs = linspace(-1.0, 1.0, 121);
    let g = winkler_grid(&xs, &xs, 7.0, |x, y| r0 - ((x - 1.0).powi(2) + y * y).sqrt());
    let loops = contact_boundary(&g);
    assert_eq!(loops.len(), 1);
    assert_closed(&loops);
    let on_edge = loops[0].iter().filter(|p| p[0] == 1.0).count();
    assert!(on_edge >= 2, "closed along x = 1");
    let (area, _) = contact_area(&g);
    let exact = std::f64::consts::PI * r0 * r0 / 2.0;
    assert!((area - exact).abs() / exact < 2e-3);
    assert!((signed_area(&loops[0]) - area).abs() < 1e-12);
}

#[test]
fn two_separate_patches() {
    let xs = linspace(-2.0, 2.0, 81);
    let ys = linspace(-1.0, 1.0, 41);
    let g = winkler_grid(&xs, &ys, 1.0, |x, y| {
        let a = 0.5 - ((x + 1.0).powi(2) + y * y).sqrt();
        let b = 0.4 - ((x - 1.0).powi(2) + y * y).sqrt();
        a.max(b)
    });
    let loops = contact_boundary(&g);
    assert_eq!(loops.len(), 2);
    assert_closed(&loops);
    let mut areas: Vec<f64> = loops.iter().map(|l| signed_area(l)).collect();
    areas.sort_by(f64::total_cmp);
    let pi = std::f64::consts::PI;
    assert!((areas[0] - pi * 0.16).abs() < 0.01);
    assert!((areas[1] - pi * 0.25).abs() < 0.01);
    assert!((total_signed(&loops) - contact_area(&g).0).abs() < 1e-12);
}

#[test]
fn lifted_hole_is_clockwise() {
    let xs = linspace(-1.0, 1.0, 41);
    let g = winkler_grid(&xs, &xs, 1.0, |x, y| (x * x + y * y).sqrt() - 0.4);
    let loops = contact_boundary(&g);
    assert_eq!(loops.len(), 2);
    assert_closed(&loops);
    let areas: Vec<f64> = loops.iter().map(|l| signed_area(l)).collect();
    assert!(areas.iter().any(|&a| (a - 4.0).abs() < 1e-12), "outline ccw");
    assert!(areas.iter().any(|&a| a < 0.0), "hole cw");
    assert!((total_signed(&loops) - contact_area(&g).0).abs() < 1e-12);
}

#[test]
fn all_contact_and_all_lifted() {
    let xs = linspace(-1.0, 1.0, 5);
    let g = winkler_grid(&xs, &xs, 3.0, |x, _| 1.0 + x * 0.1);
    assert!(contact_boundary(&g).is_empty());
    let (a, f) = contact_area(&g);
    assert!((a - 4.0).abs() < 1e-12 && (f - 1.0).abs() < 1e-12);
    let fill = positive_region_boundary(&g.xs, &g.ys, &contact_indicator(&g));
    assert_eq!(fill.len(), 1);
    assert_eq!(fill[0].len(), 5, "the outline rectangle");

    let g = winkler_grid(&xs, &xs, 3.0, |x, _| -1.0 - x * 0.1);
    assert!(contact_boundary(&g).is_empty());
    assert_eq!(contact_area(&g), (0.0, 0.0));
    // no load at all: s = 0 everywhere, nothing counts as contact
    let g = winkler_grid(&xs, &xs, 3.0, |_, _| 0.0);
    assert!(contact_boundary(&g).is_empty());
    assert_eq!(contact_area(&g), (0.0, 0.0));
}

#[test]
fn saddle_resolved_by_centre_value() {
    let xs = [0.0, 1.0];
    // corners (0,0), (1,0), (0,1), (1,1) in row-major order: diagonal (0,0)-(1,1) positive
    let joined = [2.0, -1.0, -1.0, 2.0];
    let loops = positive_region_boundary(&xs, &xs, &joined);
    assert_eq!(loops.len(), 1);
    let (a, _) = positive_region_area(&xs, &xs, &joined);
    // hexagon: cell minus two corner triangles with legs 1/3
    assert!((a - (1.0 - 2.0 * 0.5 / 9.0)).abs() < 1e-12);
    assert!((signed_area(&loops[0]) - a).abs() < 1e-12);

    let split = [1.0, -2.0, -2.0, 1.0];
    let loops = positive_region_boundary(&xs, &xs, &split);
    assert_eq!(loops.len(), 2);
    let (a, _) = positive_region_area(&xs, &xs, &split);
    assert!((a - 2.0 * 0.5 / 9.0).abs() < 1e-12);
    assert!((total_signed(&loops) - a).abs() < 1e-12);

    // centre exactly zero: split
    let tie = [1.0, -1.0, -1.0, 1.0];
    assert_eq!(positive_region_boundary(&xs, &xs, &tie).len(), 2);
}

#[test]
fn regions_touching_at_a_vertex_stay_separate() {
    let xs = linspace(0.0, 2.0, 3);
    // checkerboard corners meeting at the centre vertex, which is exactly zero
    let s = [
        1.0, 0.0, -1.0, //
        0.0, 0.0, 0.0, //
        -1.0, 0.0, 1.0,
    ];
    let loops = positive_region_boundary(&xs, &xs, &s);
    assert_eq!(loops.len(), 2);
    assert_closed(&loops);
    for l in &loops {
        assert!((signed_area(l) - 0.5).abs() < 1e-12);
    }
}

#[test]
fn zero_line_along_grid_line_cancels_inside_contact() {
    let xs = linspace(0.0, 3.0, 4);
    // s = 0 on the column x = 1 but positive on both sides: one region, the full plate
    let s = field(&xs, &xs, |x, _| if x == 1.0 { 0.0 } else { 1.0 });
    let loops = positive_region_boundary(&xs, &xs, &s);
    assert_eq!(loops.len(), 1);
    assert!((signed_area(&loops[0]) - 9.0).abs() < 1e-12);
}

/// Tiny deterministic generator for the ragged tests.
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Ragged grid lines: 2 … 10 along each axis, spacings 0.1 … 1.1, x from 0, y from −1.
    fn ragged_lines(&mut self) -> (Vec<f64>, Vec<f64>) {
        let nx = 2 + (self.next() * 9.0) as usize;
        let ny = 2 + (self.next() * 9.0) as usize;
        let mut line = |n: usize, start: f64| {
            let mut v = vec![start];
            for _ in 1..n {
                v.push(v.last().unwrap() + 0.1 + self.next());
            }
            v
        };
        let xs = line(nx, 0.0);
        let ys = line(ny, -1.0);
        (xs, ys)
    }
}

#[test]
fn ragged_fields_give_closed_curves_matching_the_area() {
    let mut rng = Lcg(42);
    for case in 0..300 {
        let (xs, ys) = rng.ragged_lines();
        let (nx, ny) = (xs.len(), ys.len());
        let s: Vec<f64> = (0..nx * ny)
            .map(|_| {
                let u = rng.next();
                if case % 3 == 0 {
                    // many exact zeros and ties
                    (u * 3.0).floor() - 1.0
                } else {
                    u - 0.5
                }
            })
            .collect();
        let loops = positive_region_boundary(&xs, &ys, &s);
        assert_closed(&loops);
        let (area, frac) = positive_region_area(&xs, &ys, &s);
        assert!((0.0..=1.0 + 1e-12).contains(&frac));
        let sum = total_signed(&loops);
        assert!((sum - area).abs() < 1e-9 * (1.0 + area), "case {case}: loops {sum} vs area {area}");
        for l in &loops {
            for p in l {
                assert!(p[0] >= xs[0] && p[0] <= xs[nx - 1]);
                assert!(p[1] >= ys[0] && p[1] <= ys[ny - 1]);
            }
        }
    }
}

/// The L of 12 × 12 without the quadrant x > 6, y > 6, on the unit grid.
fn l_mask(xs: &[f64], ys: &[f64]) -> Vec<bool> {
    let mut cells = Vec::new();
    for j in 0..ys.len() - 1 {
        for i in 0..xs.len() - 1 {
            cells.push(!(xs[i] >= 6.0 && ys[j] >= 6.0));
        }
    }
    cells
}

/// Points of a closed loop (without the closing repeat) as a set, rotated to start at the
/// smallest point, for comparing polygons.
fn canonical(l: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut p = l[..l.len() - 1].to_vec();
    let k = (0..p.len()).min_by(|&a, &b| p[a].partial_cmp(&p[b]).unwrap()).unwrap();
    p.rotate_left(k);
    p
}

// Goal: on an L-shaped mask a half-plane contact field gives the exact clipped area, the
// fraction of the plate cells' area (not the bounding box), one counter-clockwise curve
// closed along the L's outline, and the values of vertices of no plate cell are never read.
#[test]
fn l_shaped_mask_half_plane_is_exact() {
    let xs = linspace(0.0, 12.0, 13);
    let cells = l_mask(&xs, &xs);
    let mut g = winkler_grid(&xs, &xs, 1.0, |x, _| 7.5 - x);
    g.cells = cells.clone();
    // garbage at the vertices of no plate cell: in contact if anyone read them
    for j in 7..13 {
        for i in 7..13 {
            assert!(!g.vertex_on_plate(i, j));
            let k = g.index(i, j);
            (g.w[k], g.reaction[k], g.gap[k]) = (100.0, 100.0, 0.0);
        }
    }
    assert!(g.vertex_on_plate(6, 12) && g.vertex_on_plate(12, 6));
    assert_eq!(plate_area(&g), 108.0);
    let (area, frac) = contact_area(&g);
    // x < 7.5: 7.5 × 6 below y = 6, 6 × 6 above it
    assert!((area - 81.0).abs() < 1e-12, "{area}");
    assert!((frac - 0.75).abs() < 1e-12, "{frac}");
    let loops = contact_boundary(&g);
    assert_eq!(loops.len(), 1);
    assert_closed(&loops);
    assert!((signed_area(&loops[0]) - 81.0).abs() < 1e-12);
    let expect = [[0.0, 0.0], [7.5, 0.0], [7.5, 6.0], [6.0, 6.0], [6.0, 12.0], [0.0, 12.0]];
    let got = canonical(&loops[0]);
    assert_eq!(got.len(), expect.len(), "{got:?}");
    for (a, b) in got.iter().zip(&expect) {
        assert!((a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12, "{got:?}");
    }
    // the same field without the mask: the bounding box's half plane, garbage included
    let s = contact_indicator(&g);
    let (a_full, _) = positive_region_area(&xs, &xs, &s);
    assert!(a_full > 90.0);
    // the plate's own boundary: the L, counter-clockwise
    let b = plate_boundary(&g);
    assert_eq!(b.len(), 1);
    assert_eq!(b[0].len(), 7);
    assert!((signed_area(&b[0]) - 108.0).abs() < 1e-12);
}

// Goal: a square with an opening, all in contact: area = plate area (square minus opening),
// fraction 1, no contact boundary (the module's convention), and the fill region is the
// outline counter-clockwise plus the opening clockwise; on a non-uniform grid, with a
// vertex inside the opening that would be lifted if it were read.
#[test]
fn square_with_opening_all_in_contact() {
    let xs = [0.0, 1.0, 1.5, 2.5, 3.0, 4.0];
    let ys = [0.0, 0.7, 1.5, 2.5, 3.2, 4.0];
    // the opening [1, 2.5] × [0.7, 2.5]: cells i ∈ {1, 2}, j ∈ {1, 2}
    let mut cells = vec![true; 25];
    for (i, j) in [(1, 1), (2, 1), (1, 2), (2, 2)] {
        cells[j * 5 + i] = false;
    }
    let mut g = winkler_grid(&xs, &ys, 2.0, |x, y| 1.0 + 0.01 * x + 0.02 * y);
    g.cells = cells.clone();
    assert!(!g.vertex_on_plate(2, 2));
    let k = g.index(2, 2);
    (g.w[k], g.reaction[k], g.gap[k]) = (-5.0, 0.0, 5.0);
    let hole = 1.5 * 1.8;
    assert!((plate_area(&g) - (16.0 - hole)).abs() < 1e-12);
    let (area, frac) = contact_area(&g);
    assert!((area - (16.0 - hole)).abs() < 1e-12, "{area}");
    assert!((frac - 1.0).abs() < 1e-12);
    assert!(contact_boundary(&g).is_empty(), "all in contact: no curve separates contact from lift-off");
    let fill = positive_region_boundary_on(&xs, &ys, &cells, &contact_indicator(&g));
    assert_eq!(fill.len(), 2);
    assert_closed(&fill);
    let mut areas: Vec<f64> = fill.iter().map(|l| signed_area(l)).collect();
    areas.sort_by(f64::total_cmp);
    assert!((areas[0] + hole).abs() < 1e-12, "opening clockwise: {areas:?}");
    assert!((areas[1] - 16.0).abs() < 1e-12, "outline counter-clockwise: {areas:?}");
    assert!(fill.iter().all(|l| l.len() == 5), "two rectangles: {fill:?}");
    assert_eq!(plate_boundary(&g), fill);
    assert!((total_signed(&fill) - area).abs() < 1e-12);
}

// Goal: a contact region reaching an opening closes along the opening's edge.
#[test]
fn contact_closes_along_an_opening() {
    let xs = [0.0, 1.0, 1.5, 2.5, 3.0, 4.0];
    let ys = [0.0, 0.7, 1.5, 2.5, 3.2, 4.0];
    let mut cells = vec![true; 25];
    for (i, j) in [(1, 1), (2, 1), (1, 2), (2, 2)] {
        cells[j * 5 + i] = false;
    }
    let mut g = winkler_grid(&xs, &ys, 2.0, |x, _| x - 2.0);
    g.cells = cells;
    let k = g.index(2, 2);
    (g.w[k], g.reaction[k], g.gap[k]) = (7.0, 14.0, 0.0);
    let (area, frac) = contact_area(&g);
    // x > 2 minus the opening's part (2, 2.5] × [0.7, 2.5]
    let exact = 8.0 - 0.5 * 1.8;
    assert!((area - exact).abs() < 1e-12, "{area}");
    assert!((frac - exact / (16.0 - 2.7)).abs() < 1e-12);
    let loops = contact_boundary(&g);
    assert_eq!(loops.len(), 1);
    assert_closed(&loops);
    assert!((signed_area(&loops[0]) - exact).abs() < 1e-12);
    let expect =
        [[2.0, 0.0], [4.0, 0.0], [4.0, 4.0], [2.0, 4.0], [2.0, 2.5], [2.5, 2.5], [2.5, 0.7], [2.0, 0.7]];
    let got = canonical(&loops[0]);
    assert_eq!(got.len(), expect.len(), "{got:?}");
    for (a, b) in got.iter().zip(&expect) {
        assert!((a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12, "{got:?}");
    }
    // a point on the opening's edge, and one just inside the opening, read the plate side
    let s = contact_indicator(&g);
    let at = |x, y| crate::post::contact::indicator_at(&g, &s, x, y);
    assert!((at(2.5, 2.0) - 0.5).abs() < 1e-12);
    assert!((at(2.4, 2.0) - 0.5).abs() < 1e-12, "clamped onto the nearest plate cell");
    assert!((at(1.0, 2.0) + 1.0).abs() < 1e-12);
}

// Goal: the tension area of a bilateral grid is clipped to the plate cells too.
#[test]
fn tension_area_on_a_mask() {
    let xs = linspace(0.0, 12.0, 13);
    let mut g = winkler_grid(&xs, &xs, 1.0, |x, _| 7.5 - x);
    g.cells = l_mask(&xs, &xs);
    g.bilateral = true;
    g.winkler = true;
    let (area, frac) = tension_area(&g);
    // x > 7.5, only below y = 6
    assert!((area - 4.5 * 6.0).abs() < 1e-12, "{area}");
    assert!((frac - 27.0 / 108.0).abs() < 1e-12);
}

// Goal: ragged masks give closed curves whose signed areas add up to the area, inside the
// plate; an all-plate mask gives what no mask gives; a mask of the wrong length nothing.
#[test]
fn ragged_masks_give_closed_curves_matching_the_area() {
    let mut rng = Lcg(7);
    for case in 0..200 {
        let (xs, ys) = rng.ragged_lines();
        let (nx, ny) = (xs.len(), ys.len());
        let s: Vec<f64> = (0..nx * ny).map(|_| rng.next() - 0.3).collect();
        let cells: Vec<bool> = (0..(nx - 1) * (ny - 1)).map(|_| rng.next() < 0.7).collect();
        let loops = positive_region_boundary_on(&xs, &ys, &cells, &s);
        assert_closed(&loops);
        let (area, frac) = positive_region_area_on(&xs, &ys, &cells, &s);
        assert!((0.0..=1.0 + 1e-12).contains(&frac), "case {case}: {frac}");
        let sum = total_signed(&loops);
        assert!((sum - area).abs() < 1e-9 * (1.0 + area), "case {case}: loops {sum} vs area {area}");
        let all = vec![true; cells.len()];
        assert_eq!(positive_region_boundary_on(&xs, &ys, &all, &s), positive_region_boundary(&xs, &ys, &s));
        assert_eq!(positive_region_area_on(&xs, &ys, &all, &s).0, positive_region_area(&xs, &ys, &s).0);
        let longer = [cells.clone(), vec![true]].concat();
        assert!(positive_region_boundary_on(&xs, &ys, &longer, &s).is_empty());
        assert_eq!(positive_region_area_on(&xs, &ys, &longer, &s), (0.0, 0.0));
    }
}

#[test]
fn malformed_grids_give_nothing() {
    assert!(positive_region_boundary(&[0.0], &[0.0, 1.0], &[1.0, 1.0]).is_empty());
    assert!(positive_region_boundary(&[0.0, 1.0], &[0.0, 1.0], &[1.0]).is_empty());
    assert!(positive_region_boundary(&[1.0, 0.0], &[0.0, 1.0], &[1.0; 4]).is_empty());
    assert_eq!(contact_area(&VertexGrid::default()), (0.0, 0.0));
    // NaN values count as s = 0 (boundary), never as NaN coordinates
    let s = [1.0, f64::NAN, 1.0, 1.0];
    let l = positive_region_boundary(&[0.0, 1.0], &[0.0, 1.0], &s);
    assert_closed(&l);
}

/// A tensionless half-space's contact edge: inside a disk of radius a the pressure falls like
/// the square root of the distance d to the edge, p = p₀ √(1 − ρ²/a²) ≈ A √d with A = p₀ √(2/a)
/// (Hertz's distribution, K. L. Johnson, *Contact Mechanics*, 1985, ch. 4), and outside it the
/// gap grows like d^{3/2}: g = κ A d^{3/2} is the leading term of the surface displacement of a
/// half-plane under A √(−x) for x < 0, from ∂u/∂x = −(2(1 − ν²)/(πE)) ∫ p(s)/(x − s) ds
/// (Johnson eq. 2.25b), whence κ = 4(1 − ν²)/(3E) (docs/method/post-processing.md §4). The
/// true region is the disk: area π a². The edge law meets both vertex values (p inside, g
/// outside) with these two profiles along the grid line; where the line crosses the edge at an
/// angle θ to its normal, the distances along the line are d/cos θ and the law holds with κ cos θ
/// instead of κ, so the crossing is off by O(h) there: the rule is first order. The linear
/// interpolation between p/k̂ (∝ √d) and −g (∝ d^{3/2}) is first order too, with an error
/// set by k̂ (here 40). Mesh-dependent tolerances: from 64² on the law's error is below
/// 2·10⁻³ and below 1/10 of the linear rule's, and it halves (within 25 %) from 128² to 256²:
/// first order, as derived.
#[test]
fn half_space_edge_law_finds_a_disk_at_first_order() {
    let exact = std::f64::consts::PI * HERTZ_RADIUS * HERTZ_RADIUS;
    let meshes = [64, 128, 256];
    let law: Vec<f64> =
        meshes.iter().map(|&n| (contact_area(&hertz_disk(n)).0 - exact).abs() / exact).collect();
    let linear: Vec<f64> = meshes
        .iter()
        .map(|&n| {
            let g = hertz_disk(n);
            (positive_region_area_on(&g.xs, &g.ys, &g.cells, &contact_indicator(&g)).0 - exact).abs() / exact
        })
        .collect();
    for k in 0..3 {
        assert!(law[k] < 2e-3 && law[k] < linear[k] / 10.0, "law {law:?}, linear {linear:?}");
    }
    assert!((0.375..=0.625).contains(&(law[2] / law[1])), "not first order from 128² to 256²: {law:?}");
    // the boundary is the same construction: its signed areas add up to the area
    let g = hertz_disk(32);
    assert!((total_signed(&contact_boundary(&g)) - contact_area(&g).0).abs() < 1e-12);
}

/// The closed form of [`edge_fraction`] solves (1 − t)^{3/2}/√t = c (the position to a few ε
/// of the edge, over 24 decades of c) and has the limits of the module docs: c = 0 (the lifted vertex on the edge)
/// gives t = 1, c → ∞ gives t → 0.
#[test]
fn edge_fraction_solves_its_cubic() {
    for k in -12..=12 {
        let c = 10f64.powi(k);
        let t = edge_fraction(c);
        let u = 1.0 - t;
        // the cubic u³ + c² u − c² = 0: the root's error, one Newton step, in units of the
        // grid edge (t is the position along it)
        let step = (u * u * u + c * c * u - c * c).abs() / (3.0 * u * u + c * c);
        assert!(step < 4.0 * f64::EPSILON && (0.0..=1.0).contains(&t), "c = {c:e}: t = {t}, off by {step:e}");
    }
    assert_eq!((edge_fraction(0.0), edge_fraction(f64::INFINITY)), (1.0, 0.0));
    // c = 1: (1 − t)^{3/2} = √t
    let t = edge_fraction(1.0);
    assert!(((1.0 - t).powf(1.5) - t.sqrt()).abs() < 1e-15, "{t}");
}

/// The Hertz disk of radius a of [`half_space_edge_law_finds_a_disk_at_first_order`].
const HERTZ_RADIUS: f64 = 0.6;
/// κ of that grid
const HERTZ_KAPPA: f64 = 0.0125;

/// The grid of a tensionless half-space in contact on the Hertz disk (radius
/// [`HERTZ_RADIUS`], p₀ = 2 on [−1, 1]², n × n cells), whose gap outside is κ A d^{3/2}.
fn hertz_disk(n: usize) -> VertexGrid {
    let (a, p0, kappa) = (HERTZ_RADIUS, 2.0, HERTZ_KAPPA);
    let big_a = p0 * (2.0 / a).sqrt();
    let xs = linspace(-1.0, 1.0, n + 1);
    let rho = |x: f64, y: f64| (x * x + y * y).sqrt();
    let p = field(&xs, &xs, |x, y| p0 * (1.0 - (rho(x, y) / a).powi(2)).max(0.0).sqrt());
    let g = field(&xs, &xs, |x, y| kappa * big_a * (rho(x, y) - a).max(0.0).powf(1.5));
    let w: Vec<f64> = p.iter().zip(&g).map(|(p, g)| p / 40.0 - g).collect();
    let n = w.len();
    VertexGrid {
        xs: xs.clone(),
        ys: xs,
        in_contact: p.iter().map(|&p| p > 0.0).collect(),
        reaction: p,
        gap: g,
        w,
        mx: vec![0.0; n],
        my: vec![0.0; n],
        mxy: vec![0.0; n],
        edge_compliance: kappa,
        ..Default::default()
    }
}

/// The point rule agrees with the boundary on every cell edge: on each edge of the Hertz disk's
/// 32² grid that the boundary crosses, the point indicator changes sign at the boundary's
/// crossing (positive 10⁻⁹ of the edge before it on the contact side, negative after), with
/// the half-space's edge law, which is not where the linear interpolant vanishes.
#[test]
fn point_rule_changes_state_where_the_boundary_crosses_each_edge() {
    let g = hertz_disk(32);
    let s = contact_indicator(&g);
    let (nx, ny) = (g.xs.len(), g.ys.len());
    let mut crossed = 0;
    let mut moved = 0;
    for j in 0..ny {
        for i in 0..nx {
            for (hi, along_x) in [((i + 1, j), true), ((i, j + 1), false)] {
                if hi.0 >= nx || hi.1 >= ny {
                    continue;
                }
                let (a, b) = (s[j * nx + i], s[hi.1 * nx + hi.0]);
                if (a > 0.0) == (b > 0.0) {
                    continue;
                }
                crossed += 1;
                let t = edge_crossing(&g, &s, (i, j), hi);
                moved += usize::from((t - a / (a - b)).abs() > 1e-3);
                let at = |t: f64| {
                    let (x, y) = if along_x {
                        (g.xs[i] + t * (g.xs[i + 1] - g.xs[i]), g.ys[j])
                    } else {
                        (g.xs[i], g.ys[j] + t * (g.ys[j + 1] - g.ys[j]))
                    };
                    crate::post::contact::indicator_at(&g, &s, x, y)
                };
                let (before, after) = (at(t - 1e-9), at(t + 1e-9));
                let inside_first = a > 0.0;
                assert!(
                    (before > 0.0) == inside_first && (after > 0.0) != inside_first,
                    "edge ({i}, {j})→{hi:?}: crossing {t}, indicator {before:e} / {after:e}"
                );
            }
        }
    }
    assert!(crossed > 40 && moved > crossed / 2, "{crossed} crossed edges, {moved} moved by the law");
}
