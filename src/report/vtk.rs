//! Legacy ASCII VTK (`.vtk`, "DataFile Version 3.0") of the [`VertexGrid`], for ParaView/VisIt.
//!
//! The file is a `STRUCTURED_GRID` of `nx × ny × 1` points in the plate's own axes (x, y in the
//! mid-plane, z toward the foundation, so the plate lies at z = 0). `POINT_DATA` carries
//!
//! | array | kind | meaning |
//! |---|---|---|
//! | `w` | scalar | deflection, positive toward the foundation |
//! | `reaction` | scalar | contact pressure, positive in compression |
//! | `gap` | scalar | lift-off, positive where lifted |
//! | `contact` | scalar (0/1) | the engine's contact flag |
//! | `contact_indicator` | scalar | the signed indicator of [`super::contour`] (> 0 contact); contour it at 0 to get the contact boundary |
//! | `tension` | scalar (0/1) | 1 where a bilateral foundation pulls the plate (tension indicator > 0); all 0 for a tensionless foundation |
//! | `tension_indicator` | scalar | the signed tension indicator of [`crate::post::contact::tension_indicator`] (> 0 tension: −w for Winkler springs, −r/k̂ for a half-space); contour it at 0 to get the tension zone |
//! | `mx`, `my`, `mxy` | scalar | bending and twisting moments per unit length |
//! | `mx_bottom`, `my_bottom`, `mx_top`, `my_top` | scalar | Wood–Armer design moments ([`crate::post::wood_armer`]; top as hogging magnitudes) |
//! | `utilisation` | scalar | contact pressure / `foundation.allowable` (only when an allowable applies) |
//! | `displacement` | vector | `(0, 0, w)`: apply *Warp By Vector* for the deformed shape; with [`VtkOptions::z_up`] (`run --vtk-z-up`) `(0, 0, −w)`, so the plate sags *down* in ParaView's default view |
//!
//! With [`VtkOptions::warp`] set, the points themselves are displaced to `z = warp · w` instead
//! (a ready-warped copy; `w` is along +z, toward the foundation, so flip the camera or use a
//! negative factor to see "down" as down, or set [`VtkOptions::z_up`]).
//!
//! **A plate that is not its bounding box** (an L-shaped outline, openings: the grid has a cell
//! mask, [`VertexGrid::cells`]) is written as an `UNSTRUCTURED_GRID` instead: the points are the
//! vertices of plate cells only (x fastest, the vertices of no plate cell skipped), and one
//! `VTK_QUAD` (type 9) per plate cell, corners counter-clockwise — no cell inside an opening or
//! outside the outline. `POINT_DATA` is the same, on those points. A grid without a mask (every
//! rectangle) is written exactly as before.
//!
//! The grid written by `run --out` holds every node of the mesh: for Kirchhoff elements the
//! element vertices, for Mindlin Q8 elements the grid twice as fine (`RunResult::node_grid`,
//! `post::Solved::node_grid`) — vertices, mid-side nodes (where `w` is the nodal value) and the
//! element centres (interpolated; Q8 has no centre node). The per-combination VTK of a scene with
//! load cases stays on the vertex grid.
//!
//! Numbers are written with Rust's shortest round-trip formatting (plain for 10⁻⁴ ≤ |v| < 10⁶,
//! else with an exponent, `2.5e-7`); non-finite values are written
//! as `nan`, `inf`, `-inf`, which VTK's legacy reader parses (as ParaView ≥ 5.10 does). The title
//! line is stripped of line breaks and cut to 255 bytes as the format requires.

use super::VertexGrid;
use crate::post::contour::{contact_indicator, tension_indicator};
use std::fmt::Write;

/// Options for [`to_vtk`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VtkOptions {
    /// when set, points are placed at `z = warp · w` rather than `z = 0`
    pub warp: Option<f64>,
    /// z up (away from the foundation) instead of the scene's z toward it: `displacement` is
    /// `(0, 0, −w)` and a warped copy sits at `z = −warp · w`; `w` itself keeps its sign
    pub z_up: bool,
}

/// The grid as a legacy ASCII VTK structured grid (see the module docs). Returns an error
/// message when the grid fails [`VertexGrid::check`].
pub fn to_vtk(grid: &VertexGrid, title: &str, opts: VtkOptions) -> Result<String, String> {
    grid.check()?;
    let n = grid.len();
    let mut s = String::with_capacity(n * 200);
    let mut title: String = title.chars().map(|c| if c.is_control() { ' ' } else { c }).collect();
    if title.trim().is_empty() {
        title = "tensionless result".into();
    }
    while title.len() > 255 {
        title.pop();
    }
    let _ = writeln!(s, "# vtk DataFile Version 3.0");
    let _ = writeln!(s, "{title}");
    let _ = writeln!(s, "ASCII");
    // the points written: every vertex, or those of plate cells (then an unstructured grid)
    let shaped = !grid.cells.is_empty();
    let kept = grid.plate_vertices();
    let np = kept.len();
    if shaped {
        let _ = writeln!(s, "DATASET UNSTRUCTURED_GRID");
    } else {
        let _ = writeln!(s, "DATASET STRUCTURED_GRID");
        let _ = writeln!(s, "DIMENSIONS {} {} 1", grid.nx(), grid.ny());
    }
    let _ = writeln!(s, "POINTS {np} double");
    let up = if opts.z_up { -1.0 } else { 1.0 };
    for &k in &kept {
        let (i, j) = (k % grid.nx(), k / grid.nx());
        let z = match opts.warp {
            Some(f) => f * grid.w[k] * up,
            None => 0.0,
        };
        let _ = writeln!(s, "{} {} {}", num(grid.xs[i]), num(grid.ys[j]), num(z));
    }
    if shaped {
        let quads = grid.plate_quads();
        let _ = writeln!(s, "CELLS {} {}", quads.len(), 5 * quads.len());
        for q in &quads {
            let _ = writeln!(s, "4 {} {} {} {}", q[0], q[1], q[2], q[3]);
        }
        let _ = writeln!(s, "CELL_TYPES {}", quads.len());
        for _ in &quads {
            let _ = writeln!(s, "{VTK_QUAD}");
        }
    }
    let _ = writeln!(s, "POINT_DATA {np}");
    let pick = |v: &[f64]| -> Vec<f64> { kept.iter().map(|&k| v[k]).collect() };
    let contact: Vec<f64> = grid.in_contact.iter().map(|&c| if c { 1.0 } else { 0.0 }).collect();
    let indicator = contact_indicator(grid);
    let t_indicator = tension_indicator(grid);
    let tension: Vec<f64> = t_indicator.iter().map(|&t| if t > 0.0 { 1.0 } else { 0.0 }).collect();
    let scalars: [(&str, &[f64]); 10] = [
        ("w", &grid.w),
        ("reaction", &grid.reaction),
        ("gap", &grid.gap),
        ("contact", &contact),
        ("contact_indicator", &indicator),
        ("tension", &tension),
        ("tension_indicator", &t_indicator),
        ("mx", &grid.mx),
        ("my", &grid.my),
        ("mxy", &grid.mxy),
    ];
    for (name, values) in scalars {
        let _ = writeln!(s, "SCALARS {name} double 1");
        let _ = writeln!(s, "LOOKUP_TABLE default");
        write_rows(&mut s, &pick(values));
    }
    // the design fields: the Wood–Armer moments, and the bearing utilisation when an
    // allowable applies
    let design = crate::post::wood_armer::fields(grid);
    let mut extra: Vec<(&str, &[f64])> =
        crate::post::wood_armer::FIELDS.iter().copied().zip(design.iter().map(|v| v.as_slice())).collect();
    if grid.utilisation.len() == n {
        extra.push(("utilisation", &grid.utilisation));
    }
    for (name, values) in extra {
        let _ = writeln!(s, "SCALARS {name} double 1");
        let _ = writeln!(s, "LOOKUP_TABLE default");
        write_rows(&mut s, &pick(values));
    }
    let _ = writeln!(s, "VECTORS displacement double");
    for &k in &kept {
        let _ = writeln!(s, "0 0 {}", num(grid.w[k] * up));
    }
    Ok(s)
}

/// The VTK cell type of a (linear) quadrilateral.
const VTK_QUAD: u8 = 9;

/// Values, nine to a line.
pub(crate) fn write_rows(s: &mut String, values: &[f64]) {
    for row in values.chunks(9) {
        let line: Vec<String> = row.iter().map(|&v| num(v)).collect();
        let _ = writeln!(s, "{}", line.join(" "));
    }
}

/// A number as VTK's reader expects it.
pub(crate) fn num(v: f64) -> String {
    if v.is_nan() {
        "nan".into()
    } else if v.is_infinite() {
        if v > 0.0 { "inf" } else { "-inf" }.into()
    } else if v == 0.0 {
        "0".into()
    } else if (1e-4..1e6).contains(&v.abs()) {
        format!("{v}")
    } else {
        let e = format!("{v:e}");
        match e.strip_suffix("e0") {
            Some(m) => m.to_string(),
            None => e,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::sample::synthetic_result;

    /// A minimal reader for what [`to_vtk`] writes: header, dimensions (structured) or cells
    /// (unstructured), points and arrays.
    struct Parsed {
        dims: [usize; 3],
        points: Vec<[f64; 3]>,
        cells: Vec<Vec<usize>>,
        cell_types: Vec<u8>,
        scalars: Vec<(String, Vec<f64>)>,
        vectors: Vec<(String, Vec<[f64; 3]>)>,
    }

    fn parse(text: &str) -> Parsed {
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("# vtk DataFile Version 3.0"));
        let _title = lines.next().unwrap();
        assert_eq!(lines.next(), Some("ASCII"));
        let dataset = lines.next().unwrap();
        let structured = match dataset {
            "DATASET STRUCTURED_GRID" => true,
            "DATASET UNSTRUCTURED_GRID" => false,
            other => panic!("dataset {other}"),
        };
        let toks: Vec<&str> = lines.flat_map(|l| l.split_whitespace()).collect();
        let mut t = toks.into_iter();
        let mut next = || t.next().expect("unexpected end of file");
        let mut dims = [0; 3];
        if structured {
            assert_eq!(next(), "DIMENSIONS");
            dims = [(); 3].map(|_| next().parse::<usize>().unwrap());
        }
        assert_eq!(next(), "POINTS");
        let np: usize = next().parse().unwrap();
        assert_eq!(next(), "double");
        let f = |s: &str| s.parse::<f64>().unwrap();
        let mut points = Vec::new();
        for _ in 0..np {
            points.push([f(next()), f(next()), f(next())]);
        }
        let (mut cells, mut cell_types) = (Vec::new(), Vec::new());
        if !structured {
            assert_eq!(next(), "CELLS");
            let nc: usize = next().parse().unwrap();
            let size: usize = next().parse().unwrap();
            let mut read = 0;
            for _ in 0..nc {
                let k: usize = next().parse().unwrap();
                let c: Vec<usize> = (0..k).map(|_| next().parse().unwrap()).collect();
                assert!(c.iter().all(|&p| p < np), "a cell's point out of range");
                read += k + 1;
                cells.push(c);
            }
            assert_eq!(read, size, "CELLS size");
            assert_eq!(next(), "CELL_TYPES");
            assert_eq!(next().parse::<usize>().unwrap(), nc);
            cell_types = (0..nc).map(|_| next().parse().unwrap()).collect();
        }
        assert_eq!(next(), "POINT_DATA");
        let nd: usize = next().parse().unwrap();
        assert_eq!(nd, np);
        let (mut scalars, mut vectors) = (Vec::new(), Vec::new());
        loop {
            let kw = match next() {
                "END" => break,
                k => k,
            };
            let name = next().to_string();
            assert_eq!(next(), "double");
            if kw == "SCALARS" {
                assert_eq!(next(), "1");
                assert_eq!(next(), "LOOKUP_TABLE");
                assert_eq!(next(), "default");
                scalars.push((name, (0..nd).map(|_| f(next())).collect()));
            } else {
                assert_eq!(kw, "VECTORS");
                vectors.push((name, (0..nd).map(|_| [f(next()), f(next()), f(next())]).collect()));
                break;
            }
        }
        if !vectors.is_empty() {
            assert_eq!(next(), "END", "nothing after the last array");
        }
        Parsed { dims, points, cells, cell_types, scalars, vectors }
    }

    // Goal: a grid with a cell mask (an opening) is an unstructured grid of one quad per plate
    // cell, on the vertices of plate cells only, every array one value per point; the same grid
    // without the mask stays the structured grid.
    #[test]
    fn shaped_grid_writes_plate_cells_only() {
        let r = synthetic_result();
        let mut g = r.grid.clone();
        let (cx, cy) = (g.nx() - 1, g.ny() - 1);
        // an opening of 3 × 2 cells (one vertex inside it) and a notch at the corner cell
        let mut cells = vec![true; cx * cy];
        for (i, j) in [(5, 5), (6, 5), (7, 5), (5, 6), (6, 6), (7, 6), (0, 0)] {
            cells[j * cx + i] = false;
        }
        g.cells = cells;
        let text = to_vtk(&g, "opening", VtkOptions::default()).unwrap();
        let p = parse(&format!("{text} END"));
        assert_eq!(p.cells.len(), cx * cy - 7);
        assert!(p.cell_types.iter().all(|&t| t == 9));
        // points: all but the corner vertex (0, 0) and the two inside the opening
        assert_eq!(p.points.len(), g.len() - 3);
        assert!(!p.points.iter().any(|q| q[0] == g.xs[6] && q[1] == g.ys[6]));
        assert!(!p.points.iter().any(|q| q[0] == g.xs[0] && q[1] == g.ys[0]));
        for (_, v) in &p.scalars {
            assert_eq!(v.len(), p.points.len());
        }
        // every quad is a plate cell, counter-clockwise, of its own point coordinates
        for c in &p.cells {
            let q: Vec<[f64; 3]> = c.iter().map(|&k| p.points[k]).collect();
            assert!(q[0][1] == q[1][1] && q[1][0] == q[2][0] && q[2][1] == q[3][1] && q[3][0] == q[0][0]);
            assert!(q[1][0] > q[0][0] && q[2][1] > q[1][1]);
            let i = g.xs.iter().position(|&x| x == q[0][0]).unwrap();
            let j = g.ys.iter().position(|&y| y == q[0][1]).unwrap();
            assert!(g.cell_on_plate(i, j));
        }
        // the values travel with their points
        let w = &p.scalars[0].1;
        let k = g.index(3, 4);
        let at = p.points.iter().position(|q| q[0] == g.xs[3] && q[1] == g.ys[4]).unwrap();
        assert_eq!(w[at], g.w[k]);
        assert_eq!(p.vectors[0].1[at], [0.0, 0.0, g.w[k]]);
        // no mask: the structured grid, unchanged
        assert_eq!(to_vtk(&r.grid, "t", VtkOptions::default()), {
            let mut h = g.clone();
            h.cells.clear();
            to_vtk(&h, "t", VtkOptions::default())
        });
        assert!(to_vtk(&r.grid, "t", VtkOptions::default()).unwrap().contains("STRUCTURED_GRID\nDIMENSIONS"));
    }

    #[test]
    fn header_counts_and_values_parse_back() {
        let r = synthetic_result();
        let g = &r.grid;
        let text = to_vtk(g, &r.title, VtkOptions::default()).unwrap();
        let p = parse(&format!("{text} END"));
        assert_eq!(p.dims, [g.nx(), g.ny(), 1]);
        assert_eq!(p.points.len(), g.len());
        let names: Vec<&str> = p.scalars.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(
            names,
            [
                "w",
                "reaction",
                "gap",
                "contact",
                "contact_indicator",
                "tension",
                "tension_indicator",
                "mx",
                "my",
                "mxy",
                "mx_bottom",
                "my_bottom",
                "mx_top",
                "my_top"
            ]
        );
        assert_eq!(p.vectors.len(), 1);
        // the design fields: those of crate::post::wood_armer at every vertex
        assert_eq!(p.scalars[10].1, crate::post::wood_armer::fields(g)[0]);
        // round trip, x fastest
        let k = g.index(3, 5);
        assert_eq!(p.points[k], [g.xs[3], g.ys[5], 0.0]);
        assert_eq!(p.scalars[0].1[k], g.w[k]);
        assert_eq!(p.scalars[8].1, g.my);
        // a tensionless grid has no tension zone
        assert!(p.scalars[5].1.iter().chain(&p.scalars[6].1).all(|&t| t == 0.0));
        let contact = &p.scalars[3].1;
        for (c, &b) in contact.iter().zip(&g.in_contact) {
            assert_eq!(*c, if b { 1.0 } else { 0.0 });
        }
        assert_eq!(p.vectors[0].1[k], [0.0, 0.0, g.w[k]]);
    }

    #[test]
    fn warped_copy_and_odd_values() {
        let mut r = synthetic_result();
        r.grid.w[0] = f64::NAN;
        r.grid.mx[1] = f64::INFINITY;
        let text =
            to_vtk(&r.grid, "two\nlines", VtkOptions { warp: Some(100.0), ..Default::default() }).unwrap();
        assert_eq!(text.lines().nth(1), Some("two lines"));
        assert!(text.contains("\nnan "));
        let p = parse(&format!("{text} END"));
        let k = r.grid.index(2, 2);
        assert_eq!(p.points[k][2], 100.0 * r.grid.w[k]);
        assert!(p.scalars[7].1[1].is_infinite());
    }

    // Goal: z up flips the displacement vector and a warped copy, never the w field itself.
    #[test]
    fn z_up_flips_the_displacement_not_w() {
        let r = synthetic_result();
        let k = r.grid.index(2, 2);
        let down = to_vtk(&r.grid, "t", VtkOptions::default()).unwrap();
        let up = to_vtk(&r.grid, "t", VtkOptions { z_up: true, warp: Some(2.0) }).unwrap();
        let (pd, pu) = (parse(&format!("{down} END")), parse(&format!("{up} END")));
        assert_eq!(pu.points[k][2], -2.0 * r.grid.w[k]);
        assert_eq!(pu.scalars[0], pd.scalars[0], "w keeps its sign");
        let vec_line =
            |t: &str| t.lines().skip_while(|l| !l.starts_with("VECTORS")).nth(k + 1).unwrap().to_string();
        assert_eq!(vec_line(&up), format!("0 0 {}", num(-r.grid.w[k])));
        assert_eq!(vec_line(&down), format!("0 0 {}", num(r.grid.w[k])));
    }

    #[test]
    fn malformed_grid_is_refused() {
        let mut g = synthetic_result().grid;
        g.gap.pop();
        assert!(to_vtk(&g, "x", VtkOptions::default()).unwrap_err().contains("gap"));
    }

    #[test]
    fn number_format() {
        assert_eq!(num(0.0), "0");
        assert_eq!(num(1.5), "1.5");
        assert_eq!(num(-2.5e-7), "-2.5e-7");
        assert_eq!(num(1234.0), "1234");
        assert_eq!(num(-0.55), "-0.55");
        assert_eq!(num(2.5e7), "2.5e7");
        assert_eq!(2.5e7, "2.5e7".parse::<f64>().unwrap());
    }
}
