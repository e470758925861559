//! Colour maps of a field over the plate in plan ([`field_map_svg`]): deflection, contact
//! pressure, the bending moments `mx`, `my` and the principal moments `m1 ≥ m2`
//! ([`crate::post::principal`]), each on the full-plate vertex grid.
//!
//! Each grid cell is filled with the colour of the mean of its four vertex values (at most
//! [`MAX_CELLS`] cells per side: finer grids are drawn in blocks of cells), on the scale of
//! [`super::colour_bar`] (sequential for a field of one sign, diverging around zero
//! otherwise; an outlying tail of a singular field clipped and marked on the colour bar). Over the colours: the contact boundary ([`super::contour::contact_boundary`],
//! when the run has a foundation), the applied loads, supports and edge moments
//! ([`super::applied`]). Beside the plate: the colour bar with values, the legend, and the
//! extremes with their positions. Labels carry the scene's `[units]`.

use super::*;
use crate::post::principal::principal_fields;
use crate::post::wood_armer;

/// Most cells drawn per side.
pub const MAX_CELLS: usize = 96;

/// The fields drawn as maps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MapField {
    /// deflection `w`, positive toward the foundation
    Deflection,
    /// contact pressure, positive in compression
    Pressure,
    /// bending moment `mx`
    Mx,
    /// bending moment `my`
    My,
    /// the larger principal moment `m1`
    M1,
    /// the smaller principal moment `m2`
    M2,
    /// Wood–Armer design moment `m*x` of the bottom face ([`crate::post::wood_armer`])
    MxBottom,
    /// Wood–Armer `m*y`, bottom face
    MyBottom,
    /// Wood–Armer `m*x`, top face (hogging magnitude)
    MxTop,
    /// Wood–Armer `m*y`, top face (hogging magnitude)
    MyTop,
    /// bearing utilisation pressure / `foundation.allowable` ([`crate::post::bearing`])
    Utilisation,
}

impl MapField {
    /// Every field, in the order of the report.
    pub const ALL: [MapField; 11] = [
        MapField::Deflection,
        MapField::Pressure,
        MapField::Mx,
        MapField::My,
        MapField::M1,
        MapField::M2,
        MapField::MxBottom,
        MapField::MyBottom,
        MapField::MxTop,
        MapField::MyTop,
        MapField::Utilisation,
    ];

    /// The output file name, `map-KEY.svg`.
    pub fn file_name(self) -> &'static str {
        match self {
            MapField::Deflection => "map-w.svg",
            MapField::Pressure => "map-pressure.svg",
            MapField::Mx => "map-mx.svg",
            MapField::My => "map-my.svg",
            MapField::M1 => "map-m1.svg",
            MapField::M2 => "map-m2.svg",
            MapField::MxBottom => "map-mx-bottom.svg",
            MapField::MyBottom => "map-my-bottom.svg",
            MapField::MxTop => "map-mx-top.svg",
            MapField::MyTop => "map-my-top.svg",
            MapField::Utilisation => "map-utilisation.svg",
        }
    }

    /// What the map shows, for its subtitle.
    pub fn description(self) -> &'static str {
        match self {
            MapField::Deflection => "Deflection w (positive down, toward the foundation)",
            MapField::Pressure => "Contact pressure (positive in compression)",
            MapField::Mx => "Bending moment mx (sagging positive)",
            MapField::My => "Bending moment my (sagging positive)",
            MapField::M1 => "Principal moment m1 (the larger)",
            MapField::M2 => "Principal moment m2 (the smaller)",
            MapField::MxBottom => "Wood–Armer design moment m*x, bottom face (sagging)",
            MapField::MyBottom => "Wood–Armer design moment m*y, bottom face (sagging)",
            MapField::MxTop => "Wood–Armer design moment m*x, top face (hogging magnitude)",
            MapField::MyTop => "Wood–Armer design moment m*y, top face (hogging magnitude)",
            MapField::Utilisation => "Bearing utilisation pressure / allowable (> 1 exceeds it)",
        }
    }

    /// The colour-bar label without unit, and the quantity of its unit ([`crate::scene::Units::of`]).
    fn symbol(self) -> (&'static str, &'static str) {
        match self {
            MapField::Deflection => ("w", "length"),
            MapField::Pressure => ("pressure", "pressure"),
            MapField::Mx => ("mx", "moment"),
            MapField::My => ("my", "moment"),
            MapField::M1 => ("m1", "moment"),
            MapField::M2 => ("m2", "moment"),
            MapField::MxBottom => ("m*x bottom", "moment"),
            MapField::MyBottom => ("m*y bottom", "moment"),
            MapField::MxTop => ("m*x top", "moment"),
            MapField::MyTop => ("m*y top", "moment"),
            MapField::Utilisation => ("utilisation", ""),
        }
    }

    /// The field's vertex values (x fastest).
    pub fn values(self, g: &VertexGrid) -> Vec<f64> {
        match self {
            MapField::Deflection => g.w.clone(),
            MapField::Pressure => g.reaction.clone(),
            MapField::Mx => g.mx.clone(),
            MapField::My => g.my.clone(),
            MapField::M1 => principal_fields(g).0,
            MapField::M2 => principal_fields(g).1,
            MapField::MxBottom => wood_armer::fields(g)[0].clone(),
            MapField::MyBottom => wood_armer::fields(g)[1].clone(),
            MapField::MxTop => wood_armer::fields(g)[2].clone(),
            MapField::MyTop => wood_armer::fields(g)[3].clone(),
            MapField::Utilisation => g.utilisation.clone(),
        }
    }
}

/// The maps of a run: every [`MapField`], without the pressure map when the run has no
/// foundation (nothing to show there) and without the utilisation map when no allowable
/// bearing pressure applies.
pub fn map_fields(r: &RunResult) -> Vec<MapField> {
    MapField::ALL
        .iter()
        .copied()
        .filter(|f| *f != MapField::Pressure || r.model.foundation != "none")
        .filter(|f| *f != MapField::Utilisation || r.grid.utilisation.len() == r.grid.len())
        .collect()
}

/// The largest and smallest finite value and the vertex (x, y) where each occurs.
/// A value and the vertex where it occurs.
type At = (f64, [f64; 2]);

fn extremes(g: &VertexGrid, v: &[f64]) -> Option<(At, At)> {
    let mut best: Option<(At, At)> = None;
    let on_plate = |k: usize| g.nx() < 2 || g.ny() < 2 || g.vertex_on_plate(k % g.nx(), k / g.nx());
    for (k, &x) in v.iter().enumerate().filter(|&(k, x)| x.is_finite() && on_plate(k)) {
        let at = [g.xs[k % g.nx()], g.ys[k / g.nx()]];
        best = Some(match best {
            None => ((x, at), (x, at)),
            Some((hi, lo)) => (if x > hi.0 { (x, at) } else { hi }, if x < lo.0 { (x, at) } else { lo }),
        });
    }
    best
}

/// The values at the vertices of plate cells (all of them without a cell mask): what the
/// colour scale spans (a vertex of no plate cell carries a meaningless 0).
fn plate_values(g: &VertexGrid, v: &[f64]) -> Vec<f64> {
    if g.cells.is_empty() || g.nx() < 2 || g.ny() < 2 {
        return v.to_vec();
    }
    v.iter()
        .enumerate()
        .filter(|&(k, _)| g.vertex_on_plate(k % g.nx(), k / g.nx()))
        .map(|(_, &x)| x)
        .collect()
}

/// One colour rectangle from vertex (i, j) to vertex (i2, j2), the mean of its corner values.
fn cell_rect(s: &mut String, plan: &Plan, g: &VertexGrid, v: &[f64], scale: &ColourScale, ij: [usize; 4]) {
    let [i, j, i2, j2] = ij;
    let corners = [v[g.index(i, j)], v[g.index(i2, j)], v[g.index(i, j2)], v[g.index(i2, j2)]];
    let mean = corners.iter().sum::<f64>() / 4.0;
    let (x0, x1) = (plan.x(g.xs[i]), plan.x(g.xs[i2]));
    let (y0, y1) = (plan.y(g.ys[j2]), plan.y(g.ys[j]));
    let _ = writeln!(
        s,
        r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{}"/>"#,
        px(x0),
        px(y0),
        px(x1 - x0 + 0.3),
        px(y1 - y0 + 0.3),
        scale.colour(mean)
    );
}

/// The colour cells: blocks of `stride` cells, each the mean of its four corner values, each
/// cell its own size (graded grids). Only plate cells are painted ([`VertexGrid::cells`]): a
/// block that is partly plate is drawn cell by cell, its plate cells only.
fn draw_cells(s: &mut String, plan: &Plan, g: &VertexGrid, v: &[f64], scale: &ColourScale) {
    let (nx, ny) = (g.nx(), g.ny());
    let stride = (nx.max(ny) - 1).div_ceil(MAX_CELLS).max(1);
    let _ = writeln!(s, r#"<g shape-rendering="crispEdges">"#);
    let mut j = 0;
    while j + 1 < ny {
        let j2 = (j + stride).min(ny - 1);
        let mut i = 0;
        while i + 1 < nx {
            let i2 = (i + stride).min(nx - 1);
            let plate =
                (j..j2).flat_map(|b| (i..i2).map(move |a| (a, b))).filter(|&(a, b)| g.cell_on_plate(a, b));
            let n_plate = plate.clone().count();
            if n_plate == (i2 - i) * (j2 - j) {
                cell_rect(s, plan, g, v, scale, [i, j, i2, j2]);
            } else {
                for (a, b) in plate {
                    cell_rect(s, plan, g, v, scale, [a, b, a + 1, b + 1]);
                }
            }
            i = i2;
        }
        j = j2;
    }
    s.push_str("</g>\n");
}

/// The colour map of `field` over the plate (see the module docs). Without a valid grid: the
/// plate outline with the loads and a note that there is no field to draw.
pub fn field_map_svg(r: &RunResult, field: MapField) -> String {
    let g = &r.grid;
    let grid_ok = g.check().is_ok();
    let values = if grid_ok { field.values(g) } else { Vec::new() };
    let (scale, clipped) = ColourScale::robust(&if grid_ok { plate_values(g, &values) } else { Vec::new() });
    let (symbol, quantity) = field.symbol();
    let bar_label = r.units.label(symbol, quantity);
    let shape = Shape::of(r);
    let plate = shape.size;
    let with_contact = grid_ok && r.model.foundation != "none";
    let mut entries = Vec::new();
    if with_contact {
        entries.push(Entry::Series {
            name: "contact boundary".into(),
            color: "#000".into(),
            line: true,
            dash: false,
            mark: Mark::None,
            fill: false,
        });
    }
    entries.extend(applied_entries(&r.applied));
    let (lw, lh) = if entries.is_empty() { (0.0, 0.0) } else { legend_size(&entries) };
    let mut stats = Vec::new();
    let at = |p: [f64; 2]| format!("({}, {})", format_number(p[0], 3), format_number(p[1], 3));
    let unit = r.units.suffix(quantity);
    match extremes(g, &values) {
        Some(((hi, phi), (lo, plo))) if grid_ok => {
            stats.push(format!("max {symbol}  {}{unit} at {}", format_number(hi, 4), at(phi)));
            stats.push(format!("min {symbol}  {}{unit} at {}", format_number(lo, 4), at(plo)));
        }
        _ => stats.push("no field on a vertex grid to draw".into()),
    }
    if r.applied.uniform != 0.0 {
        stats.push(format!(
            "uniform pressure  {}{}",
            format_number(r.applied.uniform, 4),
            r.units.suffix("pressure")
        ));
    }
    let (bw, bh) = colour_bar_size(&scale, &clipped, &bar_label);
    let stats_w = stats.iter().map(|t| text_width(t, 12.0)).fold(0.0, f64::max);
    let side_w = (bw + 24.0 + lw).max(stats_w);
    let side_h = bh.max(lh) + 18.0 * stats.len() as f64 + 20.0;
    let subtitle = format!(
        "{} · {} plate {} × {}{}",
        field.description(),
        r.model.theory,
        format_number(plate.0, 4),
        format_number(plate.1, 4),
        r.units.suffix("length"),
    );
    let id_title = format!("{} {}", r.title, field.file_name());
    let (mut s, plan, (sx, sy)) = plan_frame(&r.title, &subtitle, &shape, (side_w, side_h), &r.units);
    let clip = plate_clip(&mut s, &plan, &shape, &id_title);
    plate_outline(&mut s, &plan, &shape, LIFTED_FILL);
    let _ = writeln!(s, r#"<g clip-path="url(#{clip})">"#);
    if grid_ok {
        draw_cells(&mut s, &plan, g, &values, &scale);
    }
    if with_contact {
        let loops = contact_boundary(g);
        if !loops.is_empty() {
            let _ = writeln!(
                s,
                r#"<path d="{}" fill="none" stroke="white" stroke-width="4" stroke-opacity="0.8" stroke-linejoin="round"/><path d="{0}" fill="none" stroke="black" stroke-width="1.6" stroke-linejoin="round"/>"#,
                plan.path(&loops)
            );
        }
    }
    s.push_str("</g>\n");
    plate_border(&mut s, &plan, &shape);
    draw_applied(&mut s, &plan, &r.applied, &r.units, &clip);
    colour_bar(&mut s, sx, sy, &scale, &clipped, &bar_label);
    if !entries.is_empty() {
        let lx = sx + bw + 24.0;
        legend_box(&mut s, lx, sy, &entries);
    }
    let ty = sy + bh.max(lh) + 24.0;
    for (k, t) in stats.iter().enumerate() {
        text(&mut s, sx + 2.0, ty + 18.0 * k as f64, 12.0, "start", "", t);
    }
    s.push_str("</svg>\n");
    s
}
