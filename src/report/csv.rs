//! Fields as tables: `nodes.csv` (every vertex of the full plate's grid) and one
//! `profile-NAME.csv` per profile, written by `run --out` next to the JSON.
//!
//! `nodes.csv` columns: `x, y, w, reaction, gap, contact, mx, my, mxy` (on a plate that is not
//! its bounding box — a cell mask, [`VertexGrid::cells`] — only the vertices of plate cells:
//! none outside the outline or inside an opening) and, when the element
//! gives shear forces (Mindlin; the Kirchhoff BFS element's third derivatives too, as the
//! probes' `qx`, `qy`), `qx, qy` — the values of the VTK file ([`super::vtk`]), vertex by vertex with x fastest;
//! then the Wood–Armer design moments `mx_bottom, my_bottom, mx_top, my_top`
//! ([`crate::post::wood_armer`]) and, when an allowable bearing pressure applies, `utilisation`
//! ([`crate::post::bearing`]);
//! `contact` is the engine's contact flag (1/0). A profile's columns: `s` (the arc length from
//! its start), `x, y, w, reaction, gap, contact, mx, my, mxy` (and `qx, qy` as above) — the
//! JSON's profile values. Numbers are written in Rust's shortest round-trip form, so the
//! tables parse back to exactly the result's values; non-finite values are `nan`, `inf`,
//! `-inf`.
//!
//! **Units.** When the scene names its units (`[units]`), the table opens with one comment line
//! before the header, `# units: x [m], y [m], w [m], reaction [kN/m²], …` ([`units_comment`]:
//! each column whose unit is named); without `[units]` there is no such line. The header's
//! names stay as documented, so a reader that skips `#` lines (or one that never sees a
//! scene with units) reads the same columns.

use super::{ProfileOut, VertexGrid};
use crate::scene::Units;
use std::fmt::Write;

fn cell(v: f64) -> String {
    if v.is_nan() {
        "nan".into()
    } else {
        format!("{v}")
    }
}

/// Writes a header and rows of columns (all of the same length) as CSV.
fn table(names: &[&str], columns: &[Vec<f64>]) -> String {
    let n = columns.first().map_or(0, |c| c.len());
    let mut s = String::with_capacity(n * 16 * names.len() + 64);
    let _ = writeln!(s, "{}", names.join(","));
    for i in 0..n {
        let row: Vec<String> = columns.iter().map(|c| cell(c[i])).collect();
        let _ = writeln!(s, "{}", row.join(","));
    }
    s
}

fn flags(v: &[bool]) -> Vec<f64> {
    v.iter().map(|&c| f64::from(u8::from(c))).collect()
}

/// `nodes.csv` of a vertex grid (see the module docs).
pub fn nodes_csv(g: &VertexGrid) -> String {
    let (names, cols) = nodes_columns(g);
    table(&names, &cols)
}

/// The columns of [`nodes_csv`] (names and values, on the vertices of plate cells, x
/// fastest; `contact` as 1/0), for callers that want the numbers rather than the text (the
/// Python package's nodal arrays).
pub fn nodes_columns(g: &VertexGrid) -> (Vec<&'static str>, Vec<Vec<f64>>) {
    let n = g.len();
    let x: Vec<f64> = (0..n).map(|k| g.xs[k % g.nx()]).collect();
    let y: Vec<f64> = (0..n).map(|k| g.ys[k / g.nx()]).collect();
    let mut names = vec!["x", "y", "w", "reaction", "gap", "contact", "mx", "my", "mxy"];
    let mut cols = vec![
        x,
        y,
        g.w.clone(),
        g.reaction.clone(),
        g.gap.clone(),
        flags(&g.in_contact),
        g.mx.clone(),
        g.my.clone(),
        g.mxy.clone(),
    ];
    if g.qx.len() == n && g.qy.len() == n {
        names.extend(["qx", "qy"]);
        cols.extend([g.qx.clone(), g.qy.clone()]);
    }
    // the design fields, last: the Wood–Armer moments and, when an allowable applies, the
    // bearing utilisation
    if g.mx.len() == n {
        names.extend(crate::post::wood_armer::FIELDS);
        cols.extend(crate::post::wood_armer::fields(g));
    }
    if g.utilisation.len() == n {
        names.push("utilisation");
        cols.push(g.utilisation.clone());
    }
    if !g.cells.is_empty() && g.nx() >= 2 && g.ny() >= 2 {
        // a plate that is not its bounding box: the vertices of plate cells only
        let keep = g.plate_vertices();
        for c in &mut cols {
            *c = keep.iter().map(|&k| c[k]).collect();
        }
    }
    (names, cols)
}

/// One profile as CSV (see the module docs).
pub fn profile_csv(p: &ProfileOut) -> String {
    let n = p.x.len();
    let s = arc_length(&p.x, &p.y);
    let contact = if p.in_contact.len() == n { flags(&p.in_contact) } else { vec![f64::NAN; n] };
    let mut names = vec!["s", "x", "y", "w", "reaction", "gap", "contact", "mx", "my", "mxy"];
    let mut cols = vec![
        s,
        p.x.clone(),
        p.y.clone(),
        p.w.clone(),
        p.reaction.clone(),
        p.gap.clone(),
        contact,
        p.mx.clone(),
        p.my.clone(),
        p.mxy.clone(),
    ];
    if p.qx.len() == n && p.qy.len() == n && n > 0 {
        names.extend(["qx", "qy"]);
        cols.extend([p.qx.clone(), p.qy.clone()]);
    }
    table(&names, &cols)
}

/// The quantity of a field or column by name, for its unit ([`Units::of`]): coordinates, arc
/// length, `w` and `gap` are lengths, `reaction` a pressure, `mx`, `my`, `mxy` moments, `qx`,
/// `qy` shears; anything else (`contact`, …) has none.
pub fn column_quantity(name: &str) -> &'static str {
    match name {
        "x" | "y" | "s" | "w" | "gap" => "length",
        "reaction" => "pressure",
        "mx" | "my" | "mxy" => "moment",
        "qx" | "qy" => "shear",
        _ => "",
    }
}

/// The `# units: NAME [UNIT], …` line (with its newline) for the columns `names` whose unit
/// `unit(name)` is not empty; "" when none is (see the module docs).
pub fn units_comment<'a>(names: impl IntoIterator<Item = &'a str>, unit: impl Fn(&str) -> String) -> String {
    let cells: Vec<String> = names
        .into_iter()
        .filter_map(|n| {
            let u = unit(n);
            (!u.is_empty()).then(|| format!("{n} [{u}]"))
        })
        .collect();
    if cells.is_empty() {
        String::new()
    } else {
        format!("# units: {}\n", cells.join(", "))
    }
}

/// `csv` (a table of this module) opened by its [`units_comment`] in `units`.
pub fn with_units(csv: String, units: &Units) -> String {
    let header = csv.lines().next().unwrap_or("");
    let comment = units_comment(header.split(','), |n| units.of(column_quantity(n)));
    comment + &csv
}

/// Cumulative distance along the points.
pub fn arc_length(x: &[f64], y: &[f64]) -> Vec<f64> {
    let mut s = Vec::with_capacity(x.len());
    let mut acc = 0.0;
    for i in 0..x.len() {
        if i > 0 {
            acc += (x[i] - x[i - 1]).hypot(y[i] - y[i - 1]);
        }
        s.push(acc);
    }
    s
}
