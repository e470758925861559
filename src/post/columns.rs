//! Each column's answer: what it applies (after the combination's factors), how the plate moves
//! under it, the soil pressure under its footprint, and the **punching load** of EN 1992-1-1
//! §6.4.4 for foundations,
//!
//! $$ V = F - \Big(\int_{A_{crit}} p\,dA + \sum_{\text{piles in } A_{crit}} F_p\Big), $$
//!
//! the column force less what the soil and the piles give back inside the control region
//! $A_{crit}$: the points within the distance a of the footprint (the basic control perimeter
//! of §6.4.2 at a = 2d; `design.punching_distance` sets a, default 2 d with the effective depth
//! d = 0.9 t of the plate at the column). The pressure is integrated exactly over the region's
//! rectangles and to round-off over its quarter discs ([`crate::geometry::perimeter`]); only
//! plate counts (a region reaching off the plate or into an opening meets no soil there). The
//! perimeter's length $u_1 = 2(b_x + b_y) + 2\pi a$ is the full one: the shortening of §6.4.2(3)
//! near an edge is the designer's call.
//!
//! Under a point column the plate's moment grows without bound as the mesh is refined (the
//! Kirchhoff moment under a point force is logarithmic), so its peak is no design value; with
//! a footprint the moments converge and `footprint_moments` — the plate's moments averaged over
//! the footprint, by the 3 × 3 Gauss rule on each element's part of it — are the values to use
//! (docs/method/columns-and-piles.md); so are `face_moments`, the normal moments at the
//! footprint's four faces averaged along each — the design section of a column base.

use crate::element::quadrature::gauss_rectangle;
use crate::geometry::perimeter::{self, ControlRegion, FieldKind, GridField};
use crate::post::Solved;
use crate::result::{ColumnOut, PileOut, PunchingOut, VertexGrid};
use crate::scene::{Column, Scene};

/// The effective depth's share of the thickness, d = 0.9 t.
pub const DEPTH_RATIO: f64 = 0.9;
/// The control perimeter's distance in effective depths, a = 2 d (EN 1992-1-1 §6.4.2(1)).
pub const PERIMETER_DEPTHS: f64 = 2.0;

/// The answer for every column of the scene, in scene order, with its name; `piles`: the
/// scene's piles' answers ([`super::piles::results`]), `grid`: the full plate's vertex grid.
pub fn results(
    scene: &Scene,
    s: &Solved<'_>,
    grid: &VertexGrid,
    piles: &[(String, PileOut)],
) -> Vec<(String, ColumnOut)> {
    let cells = s.pressure_cells();
    let field = GridField {
        xs: &grid.xs,
        ys: &grid.ys,
        cells: &grid.cells,
        kind: match &cells {
            Some(c) => FieldKind::PerCell(c),
            None => FieldKind::Bilinear(&grid.reaction),
        },
    };
    let pile_points: Vec<([f64; 2], f64)> = piles.iter().map(|(_, p)| (p.at, p.force)).collect();
    scene.columns.iter().map(|c| (c.name.clone(), one(scene, s, &field, &pile_points, c))).collect()
}

fn one(
    scene: &Scene,
    s: &Solved<'_>,
    field: &GridField<'_>,
    piles: &[([f64; 2], f64)],
    c: &Column,
) -> ColumnOut {
    let m = s.model();
    let [x, y] = c.at;
    let probe = s.at(x, y);
    let footprint = c.footprint();
    // the plate's thickness at the column (a zone may thicken it)
    let ([px, py], _, _) = m.fold(x, y);
    let (e, _, _) = m.locate(px, py);
    let t = m.material_of(&m.elements[e]).thickness;
    let (distance, distance_source) = match scene.design.punching_distance {
        Some(a) => (a, "design.punching_distance".to_string()),
        None => (PERIMETER_DEPTHS * DEPTH_RATIO * t, "2 d, d = 0.9 t".to_string()),
    };
    let region = ControlRegion { footprint, distance };
    let (soil_reaction, area) = perimeter::integrate(field, &region);
    let pile_load = perimeter::sum_points(piles, &region);
    let (mean_pressure, footprint_moments) = match c.size {
        Some([bx, by]) => {
            let under = ControlRegion { footprint, distance: 0.0 };
            let (p, _) = perimeter::integrate(field, &under);
            (p / (bx * by), Some(mean_moments(s, footprint)))
        }
        None => (probe.reaction, None),
    };
    let face_moments = c.size.map(|_| face_moments(s, footprint));
    ColumnOut {
        at: c.at,
        size: c.size,
        force: c.force,
        moment: c.moment,
        w: probe.w,
        rotation: s.slopes(x, y),
        mean_pressure,
        footprint_moments,
        face_moments,
        punching_load: c.force - soil_reaction - pile_load,
        punching: PunchingOut {
            distance,
            distance_source,
            perimeter: region.perimeter(),
            area,
            soil_reaction,
            pile_load,
        },
    }
}

/// The normal moments at the four faces of the footprint `[x0, x1, y0, y1]`, each averaged along
/// its face: $m_x$ on $x = x_0$ and $x = x_1$, $m_y$ on $y = y_0$ and $y = y_1$ (the 3-point Gauss
/// rule on each grid cell's piece of the face; the fields sampled as the probes are, so a face on
/// an element side takes the mean of the two elements).
fn face_moments(s: &Solved<'_>, r: [f64; 4]) -> [f64; 4] {
    let m = s.model();
    let (xs, ys, _) = m.full_grid();
    let along = |lines: &[f64], lo: f64, hi: f64, at: &dyn Fn(f64) -> f64| -> f64 {
        let mut cuts: Vec<f64> = std::iter::once(lo)
            .chain(lines.iter().copied().filter(|&l| l > lo && l < hi))
            .chain(std::iter::once(hi))
            .collect();
        cuts.dedup();
        let mut sum = 0.0;
        for w in cuts.windows(2) {
            for (t, wt) in crate::element::quadrature::gauss_interval(3, w[0], w[1]) {
                sum += at(t) * wt;
            }
        }
        sum / (hi - lo)
    };
    [
        along(&ys, r[2], r[3], &|y| s.at(r[0], y).mx),
        along(&ys, r[2], r[3], &|y| s.at(r[1], y).mx),
        along(&xs, r[0], r[1], &|x| s.at(x, r[2]).my),
        along(&xs, r[0], r[1], &|x| s.at(x, r[3]).my),
    ]
}

/// The plate's moments $(m_x, m_y, m_{xy})$ averaged over the rectangle `[x0, x1, y0, y1]`: the
/// 3 × 3 Gauss rule on each grid cell's part of it, the fields sampled as the probes are.
fn mean_moments(s: &Solved<'_>, r: [f64; 4]) -> [f64; 3] {
    let m = s.model();
    let (xs, ys, _) = m.full_grid();
    let cuts = |lines: &[f64], lo: f64, hi: f64| -> Vec<f64> {
        let mut v: Vec<f64> = std::iter::once(lo)
            .chain(lines.iter().copied().filter(|&l| l > lo && l < hi))
            .chain(std::iter::once(hi))
            .collect();
        v.dedup();
        v
    };
    let (cx, cy) = (cuts(&xs, r[0], r[1]), cuts(&ys, r[2], r[3]));
    let (mut sum, mut area) = ([0.0; 3], 0.0);
    for wy in cy.windows(2) {
        for wx in cx.windows(2) {
            let a = 0.25 * (wx[1] - wx[0]) * (wy[1] - wy[0]);
            for (xi, eta, w) in gauss_rectangle(3, (-1.0, 1.0), (-1.0, 1.0)) {
                let x = 0.5 * (wx[0] + wx[1]) + 0.5 * (wx[1] - wx[0]) * xi;
                let y = 0.5 * (wy[0] + wy[1]) + 0.5 * (wy[1] - wy[0]) * eta;
                let p = s.at(x, y);
                sum[0] += p.mx * w * a;
                sum[1] += p.my * w * a;
                sum[2] += p.mxy * w * a;
                area += w * a;
            }
        }
    }
    sum.map(|v| v / area)
}
