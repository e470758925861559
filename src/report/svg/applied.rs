//! What is applied to the plate and how it is held, drawn on a plan view ([`Plan`]): patch
//! loads (dashed, lightly filled rectangles), point loads and column forces (a
//! triangle pointing the way the force acts: filled red downward, toward the foundation; hollow
//! blue upward), supported
//! edges (a green bar outside the edge; clamped edges hatched), edge moments (a purple dashed
//! line further out, labelled with the moment), walls (brown lines), columns (grey footprints,
//! named) and piles (blue discs; hollow where lifted off), with their legend entries.

use super::*;
use crate::result::Applied;

pub(super) const SUPPORT: &str = "#2ca02c";
pub(super) const EDGE_MOMENT: &str = "#7b3294";
pub(super) const PATCH: &str = "#d62728";
pub(super) const WALL: &str = "#8c564b";
pub(super) const COLUMN: &str = "#1f1f1f";
pub(super) const PILE: &str = "#1f77b4";

/// The pixel segment of `edge` (`x-`, `x+`, `y-`, `y+`) moved `off` px outward, and its outward
/// normal in pixels.
/// A pixel segment `(x0, y0, x1, y1)` and a pixel direction `(nx, ny)`.
type Segment = ((f64, f64, f64, f64), (f64, f64));

fn edge_segment(plan: &Plan, edge: &str, off: f64) -> Option<Segment> {
    let (x0, x1, y0, y1) = (plan.r.x, plan.r.x + plan.r.w, plan.r.y, plan.r.y + plan.r.h);
    Some(match edge {
        "x-" => ((x0 - off, y0, x0 - off, y1), (-1.0, 0.0)),
        "x+" => ((x1 + off, y0, x1 + off, y1), (1.0, 0.0)),
        "y-" => ((x0, y1 + off, x1, y1 + off), (0.0, 1.0)),
        "y+" => ((x0, y0 - off, x1, y0 - off), (0.0, -1.0)),
        _ => return None,
    })
}

/// A supported line from `a` to `b` (plan coordinates), hatched every 8 px when clamped with the
/// hatch `tick(cx, cy) = [x0, y0, x1, y1]` at each point of the line.
fn draw_support(
    s: &mut String,
    a: (f64, f64),
    b: (f64, f64),
    clamped: bool,
    tick: &dyn Fn(f64, f64) -> [f64; 4],
) {
    draw_line(s, a, b, SUPPORT, 4.0, "");
    if !clamped {
        return;
    }
    let len = (b.0 - a.0).hypot(b.1 - a.1);
    let n = (len / 8.0).floor() as usize;
    let mut d = String::new();
    for k in 0..=n {
        let t = k as f64 / n.max(1) as f64;
        let [x0, y0, x1, y1] = tick(a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
        let _ = write!(d, "M{} {}L{} {}", px(x0), px(y0), px(x1), px(y1));
    }
    let _ = writeln!(s, r#"<path d="{d}" stroke="{SUPPORT}" stroke-width="1.2" fill="none"/>"#);
}

/// Draws the patches, supports and edge moments, then the point loads on top.
/// The patches are drawn inside the plate's clip path `clip` (nothing over an opening or outside
/// an outline: a patch acts on the part of it that is plate).
pub(super) fn draw_applied(
    s: &mut String,
    plan: &Plan,
    a: &Applied,
    units: &crate::scene::Units,
    clip: &str,
) {
    if !a.patches.is_empty() {
        let _ = writeln!(s, r#"<g clip-path="url(#{clip})">"#);
    }
    for (x, y, _) in &a.patches {
        if !(x.iter().chain(y).all(|v| v.is_finite())) {
            continue;
        }
        let (px0, px1) = (plan.x(x[0]), plan.x(x[1]));
        let (py0, py1) = (plan.y(y[1]), plan.y(y[0]));
        let _ = writeln!(
            s,
            r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{PATCH}" fill-opacity="0.12" stroke="{PATCH}" stroke-width="1.5" stroke-dasharray="5 3"/>"#,
            px(px0),
            px(py0),
            px((px1 - px0).max(1.0)),
            px((py1 - py0).max(1.0))
        );
    }
    if !a.patches.is_empty() {
        s.push_str("</g>\n");
    }
    for (edge, kind) in &a.supports {
        let Some(((x0, y0, x1, y1), (nx, ny))) = edge_segment(plan, edge, 3.0) else { continue };
        // hatches outward from the side
        let tick = |cx: f64, cy: f64| {
            [cx + 2.0 * nx, cy + 2.0 * ny, cx + 7.0 * nx + 4.0 * ny.abs(), cy + 7.0 * ny + 4.0 * nx.abs()]
        };
        draw_support(s, (x0, y0), (x1, y1), kind == "clamped", &tick);
    }
    // supported stretches of an outline: on the outline itself, hatched across when clamped
    for (from, to, kind) in &a.stretches {
        if !(from.iter().chain(to).all(|v| v.is_finite())) {
            continue;
        }
        let (x0, y0, x1, y1) = (plan.x(from[0]), plan.y(from[1]), plan.x(to[0]), plan.y(to[1]));
        let len = (x1 - x0).hypot(y1 - y0).max(1e-9);
        let (nx, ny) = (-(y1 - y0) / len, (x1 - x0) / len);
        let tick = |cx: f64, cy: f64| [cx - 5.0 * nx, cy - 5.0 * ny, cx + 5.0 * nx, cy + 5.0 * ny];
        draw_support(s, (x0, y0), (x1, y1), kind == "clamped", &tick);
    }
    for (edge, m) in &a.edge_moments {
        let Some(((x0, y0, x1, y1), (nx, ny))) = edge_segment(plan, edge, 12.0) else { continue };
        draw_line(s, (x0, y0), (x1, y1), EDGE_MOMENT, 2.0, r#" stroke-dasharray="7 3""#);
        let (cx, cy) = (0.5 * (x0 + x1) + 9.0 * nx, 0.5 * (y0 + y1) + 9.0 * ny + 4.0);
        let anchor = if nx < 0.0 {
            "end"
        } else if nx > 0.0 {
            "start"
        } else {
            "middle"
        };
        let label = format!("M = {}{}", format_number(*m, 3), units.suffix("moment"));
        text(s, cx, cy, 10.0, anchor, &format!(r#" fill="{EDGE_MOMENT}""#), &label);
    }
    // walls: a thick line along the load
    for (from, to, _) in &a.lines {
        if from.iter().chain(to).all(|v| v.is_finite()) {
            draw_line(s, (plan.x(from[0]), plan.y(from[1])), (plan.x(to[0]), plan.y(to[1])), WALL, 4.0, "");
        }
    }
    // piles: a blue disc in compression (or pulling too), a hollow ring where it has lifted off
    for (_, [x, y], active) in &a.piles {
        if x.is_finite() && y.is_finite() {
            let fill = if *active { PILE } else { "white" };
            let _ = writeln!(
                s,
                r#"<circle cx="{}" cy="{}" r="4.5" fill="{fill}" stroke="{PILE}" stroke-width="1.8"/>"#,
                px(plan.x(*x)),
                px(plan.y(*y))
            );
        }
    }
    // columns: the footprint (at least 8 px) with the column's name
    for (name, [x, y], fp, _) in &a.columns {
        if !(x.is_finite() && y.is_finite() && fp.iter().all(|v| v.is_finite())) {
            continue;
        }
        let (x0, x1) = (plan.x(fp[0]), plan.x(fp[1]));
        let (y0, y1) = (plan.y(fp[3]), plan.y(fp[2]));
        let (cx, cy) = (plan.x(*x), plan.y(*y));
        let (w, h) = ((x1 - x0).max(8.0), (y1 - y0).max(8.0));
        let _ = writeln!(
            s,
            r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{COLUMN}" fill-opacity="0.25" stroke="{COLUMN}" stroke-width="1.5"/>"#,
            px(cx - w / 2.0),
            px(cy - h / 2.0),
            px(w),
            px(h)
        );
        text(s, cx + w / 2.0 + 3.0, cy - h / 2.0 - 2.0, 9.0, "start", &format!(r#" fill="{COLUMN}""#), name);
    }
    // the column forces and point loads, each marked the way it acts
    let forces = a.columns.iter().map(|c| (c.1, c.3)).chain(a.points.iter().copied());
    for ([x, y], force) in forces.filter(|(_, f)| *f != 0.0) {
        if x.is_finite() && y.is_finite() {
            load_marker(s, plan.x(x), plan.y(y), LoadDir::of(force));
        }
    }
}

/// Legend entries for what [`draw_applied`] draws (only the kinds present), the force
/// directions last.
pub(super) fn applied_entries(a: &Applied) -> Vec<Entry> {
    let line = |name: &str, color: &str, dash: bool| Entry::Series {
        name: name.into(),
        color: color.into(),
        line: true,
        dash,
        mark: Mark::None,
        fill: false,
    };
    let mut e = Vec::new();
    if !a.patches.is_empty() {
        e.push(Entry::Swatch { name: "patch load".into(), fill: "#f6d0d0".into(), stroke: PATCH.into() });
    }
    let kinds = || a.supports.iter().map(|s| s.1.as_str()).chain(a.stretches.iter().map(|s| s.2.as_str()));
    if kinds().any(|k| k == "simple") {
        e.push(line("simple support", SUPPORT, false));
    }
    if kinds().any(|k| k == "clamped") {
        e.push(line("clamped support (hatched)", SUPPORT, false));
    }
    if !a.edge_moments.is_empty() {
        e.push(line("edge moment", EDGE_MOMENT, true));
    }
    if !a.lines.is_empty() {
        e.push(line("wall (line load)", WALL, false));
    }
    if !a.columns.is_empty() {
        e.push(Entry::Swatch {
            name: "column (footprint)".into(),
            fill: "#bcbcbc".into(),
            stroke: COLUMN.into(),
        });
    }
    if a.piles.iter().any(|p| p.2) {
        e.push(Entry::Swatch { name: "pile".into(), fill: PILE.into(), stroke: PILE.into() });
    }
    if a.piles.iter().any(|p| !p.2) {
        e.push(Entry::Swatch { name: "pile lifted off".into(), fill: "white".into(), stroke: PILE.into() });
    }
    let forces = || a.columns.iter().map(|c| c.3).chain(a.points.iter().map(|p| p.1)).filter(|f| *f != 0.0);
    for dir in [LoadDir::Down, LoadDir::Up] {
        if forces().any(|f| LoadDir::of(f) == dir) {
            e.push(Entry::Load(dir));
        }
    }
    e
}
