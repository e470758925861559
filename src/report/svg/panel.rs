//! Drawing one [`Panel`] of a [`Figure`] into its pixel rectangle, in painter's order:
//! [`draw_bands`] (shaded x intervals), [`draw_grid`] (grid lines at the ticks and the
//! reference lines), [`draw_series`] (lines, fills and markers, clipped to the panel),
//! [`draw_frame_and_ticks`], [`draw_axis_labels`], and [`place_legend`] (inside, in the corner
//! that covers the fewest drawn points, or outside to the right).

use super::*;

/// Maps data values into the panel's pixels (None for values the axis cannot show).
struct PanelMap<'a> {
    xr: &'a Resolved,
    yr: &'a Resolved,
    r: Rect,
}

impl PanelMap<'_> {
    fn x(&self, v: f64) -> Option<f64> {
        self.xr.frac(v).map(|f| self.r.x + f * self.r.w)
    }

    fn y(&self, v: f64) -> Option<f64> {
        self.yr.frac(v).map(|f| self.r.y + self.r.h - f * self.r.h)
    }
}

fn vline(s: &mut String, x: f64, y0: f64, y1: f64, color: &str, width: f64) {
    draw_line(s, (x, y0), (x, y1), color, width, "");
}

fn hline(s: &mut String, y: f64, x0: f64, x1: f64, color: &str, width: f64) {
    draw_line(s, (x0, y), (x1, y), color, width, "");
}

/// Renders panel `p` into `r` with resolved axes `xr`, `yr`; `show_x` draws the x tick labels
/// and label (off for the upper panels of a shared-x figure); `id` names its clip path.
pub(super) fn render_panel(
    s: &mut String,
    p: &Panel,
    xr: &Resolved,
    yr: &Resolved,
    r: Rect,
    show_x: bool,
    id: &str,
) {
    let map = PanelMap { xr, yr, r };
    let _ = writeln!(
        s,
        r#"<clipPath id="{id}"><rect x="{}" y="{}" width="{}" height="{}"/></clipPath>"#,
        px(r.x),
        px(r.y),
        px(r.w),
        px(r.h)
    );
    draw_bands(s, p, &map);
    draw_grid(s, p, &map);
    draw_series(s, p, &map, id);
    draw_frame_and_ticks(s, &map, show_x);
    draw_axis_labels(s, &map, show_x);
    place_legend(s, p, &map);
}

/// The shaded x intervals of the panel (lift-off stretches), full height.
fn draw_bands(s: &mut String, p: &Panel, m: &PanelMap<'_>) {
    let r = m.r;
    for &(a, b) in &p.bands {
        if let (Some(xa), Some(xb)) = (m.x(a), m.x(b)) {
            let (x0, x1) = (xa.min(xb).max(r.x), xa.max(xb).min(r.x + r.w));
            if x1 > x0 {
                let _ = writeln!(
                    s,
                    r##"<rect x="{}" y="{}" width="{}" height="{}" fill="{BAND}"/>"##,
                    px(x0),
                    px(r.y),
                    px(x1 - x0),
                    px(r.h)
                );
            }
        }
    }
}

/// Grid lines at the major ticks, then the horizontal reference lines.
fn draw_grid(s: &mut String, p: &Panel, m: &PanelMap<'_>) {
    let r = m.r;
    for x in m.xr.ticks.iter().filter_map(|(v, _)| m.x(*v)) {
        vline(s, x, r.y, r.y + r.h, GRID, 1.0);
    }
    for y in m.yr.ticks.iter().filter_map(|(v, _)| m.y(*v)) {
        hline(s, y, r.x, r.x + r.w, GRID, 1.0);
    }
    for y in p.hlines.iter().filter_map(|&v| m.y(v)) {
        hline(s, y, r.x, r.x + r.w, "#888", 1.0);
    }
}

/// The series (fill, line, markers), clipped to the panel; returns every drawn point in pixels
/// (for the legend placement).
fn draw_series(s: &mut String, p: &Panel, m: &PanelMap<'_>, id: &str) -> Vec<(f64, f64)> {
    let r = m.r;
    let _ = writeln!(s, r#"<g clip-path="url(#{id})">"#);
    let mut pix_points: Vec<(f64, f64)> = Vec::new();
    for (k, ser) in p.series.iter().enumerate() {
        let (color, dash) = series_look(k, ser);
        let n = ser.x.len().min(ser.y.len());
        let pts: Vec<Option<(f64, f64)>> = (0..n)
            .map(|i| match (m.x(ser.x[i]), m.y(ser.y[i])) {
                (Some(a), Some(b)) => Some((a, b)),
                _ => None,
            })
            .collect();
        pix_points.extend(pts.iter().flatten().copied());
        let runs: Vec<Vec<(f64, f64)>> = pts
            .split(|p| p.is_none())
            .map(|run| run.iter().flatten().copied().collect::<Vec<_>>())
            .filter(|run| !run.is_empty())
            .collect();
        if ser.fill {
            let base = m.y(0.0).unwrap_or(r.y + r.h).clamp(r.y, r.y + r.h);
            for run in runs.iter().filter(|run| run.len() >= 2) {
                let mut d = format!("M{} {}", px(run[0].0), px(base));
                for &(x, y) in run {
                    let _ = write!(d, "L{} {}", px(x), px(y));
                }
                let _ = write!(d, "L{} {}Z", px(run[run.len() - 1].0), px(base));
                let _ = writeln!(s, r#"<path d="{d}" fill="{color}" fill-opacity="0.18" stroke="none"/>"#);
            }
        }
        if ser.line {
            let da = if dash { r#" stroke-dasharray="6 3""# } else { "" };
            for run in runs.iter().filter(|run| run.len() >= 2) {
                let mut d = String::new();
                for (i, &(x, y)) in run.iter().enumerate() {
                    let _ = write!(d, "{}{} {}", if i == 0 { "M" } else { "L" }, px(x), px(y));
                }
                let _ = writeln!(
                    s,
                    r#"<path d="{d}" fill="none" stroke="{color}" stroke-width="2" stroke-linejoin="round" stroke-linecap="round"{da}/>"#
                );
            }
        }
        for &(x, y) in pts.iter().flatten() {
            marker_svg(s, ser.mark, x, y, &color);
        }
    }
    s.push_str("</g>\n");
    pix_points
}

/// The frame, minor and major ticks, and the tick labels (x labels only when `show_x`).
fn draw_frame_and_ticks(s: &mut String, m: &PanelMap<'_>, show_x: bool) {
    let r = m.r;
    let _ = writeln!(
        s,
        r#"<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="{INK}" stroke-width="1"/>"#,
        px(r.x),
        px(r.y),
        px(r.w),
        px(r.h)
    );
    for x in m.xr.minor.iter().filter_map(|&v| m.x(v)) {
        vline(s, x, r.y + r.h, r.y + r.h + 3.0, INK, 0.8);
    }
    for y in m.yr.minor.iter().filter_map(|&v| m.y(v)) {
        hline(s, y, r.x - 3.0, r.x, INK, 0.8);
    }
    for (v, label) in &m.xr.ticks {
        if let Some(x) = m.x(*v) {
            vline(s, x, r.y + r.h, r.y + r.h + 5.0, INK, 1.0);
            if show_x {
                text(s, x, r.y + r.h + 18.0, 11.0, "middle", "", label);
            }
        }
    }
    for (v, label) in &m.yr.ticks {
        if let Some(y) = m.y(*v) {
            hline(s, y, r.x - 5.0, r.x, INK, 1.0);
            text(s, r.x - 8.0, y + 4.0, 11.0, "end", "", label);
        }
    }
}

/// The x label below the panel (when `show_x`) and the rotated y label left of the tick labels,
/// shrunk to fit the panel height.
fn draw_axis_labels(s: &mut String, m: &PanelMap<'_>, show_x: bool) {
    let (r, xr, yr) = (m.r, m.xr, m.yr);
    if show_x && !xr.label.is_empty() {
        for (k, line) in xr.label.lines().enumerate() {
            let (size, extra) = label_style(k);
            let y = r.y + r.h + 40.0 + 15.0 * k as f64;
            text(s, r.x + r.w / 2.0, y, size, "middle", &extra, line);
        }
    }
    if yr.label.is_empty() {
        return;
    }
    let max_tick_w = yr
        .ticks
        .iter()
        .filter(|(v, _)| m.y(*v).is_some())
        .map(|(_, label)| text_width(label, 11.0))
        .fold(0.0, f64::max);
    let lines: Vec<&str> = yr.label.lines().collect();
    let ly = r.y + r.h / 2.0;
    for (k, line) in lines.iter().enumerate() {
        // the first line outermost, further lines toward the axis
        let lx = r.x - max_tick_w - 22.0 - 15.0 * (lines.len() - 1 - k) as f64;
        let (size, extra) = label_style(k);
        // shrink a long label to fit the panel height, cut it only below 10 px
        let chars = line.chars().count().max(1) as f64;
        let size = (r.h / (0.6 * chars)).clamp(10.0, size).floor();
        let max_chars = (r.h / (size * 0.6)) as usize;
        text(
            s,
            lx,
            ly,
            size,
            "middle",
            &format!(r#" transform="rotate(-90 {} {})"{extra}"#, px(lx), px(ly)),
            &ellipsize(line, max_chars),
        );
    }
}

/// The legend: outside to the right, at the asked corner, or (auto) in the inner corner that
/// covers the fewest of the drawn `points` and samples of the line segments.
fn place_legend(s: &mut String, p: &Panel, m: &PanelMap<'_>) {
    let r = m.r;
    let entries = panel_entries(p);
    if entries.is_empty() || p.legend == LegendPos::Hidden {
        return;
    }
    let (lw, lh) = legend_size(&entries);
    if legend_outside(p, &entries) {
        legend_box(s, r.x + r.w + 14.0, r.y, &entries);
        return;
    }
    let (lx, ly) = match p.legend {
        // the first corner clear of the data (the figure's layout put the legend outside when
        // none is, see [`legend_fits_inside`])
        LegendPos::Auto => free_corner(p, m, lw, lh).unwrap_or((r.x + r.w + 14.0, r.y)),
        pos => {
            let corners = corners(r, lw, lh);
            let c = corners.iter().find(|c| c.0 == pos).unwrap_or(&corners[0]);
            (c.1, c.2)
        }
    };
    legend_box(s, lx, ly, &entries);
}

/// The four inner corners of panel `r` for a `lw` × `lh` legend, 8 px in, as (position, x, y).
fn corners(r: Rect, lw: f64, lh: f64) -> [(LegendPos, f64, f64); 4] {
    let margin = 8.0;
    [
        (LegendPos::TopRight, r.x + r.w - lw - margin, r.y + margin),
        (LegendPos::TopLeft, r.x + margin, r.y + margin),
        (LegendPos::BottomRight, r.x + r.w - lw - margin, r.y + r.h - lh - margin),
        (LegendPos::BottomLeft, r.x + margin, r.y + r.h - lh - margin),
    ]
}

/// The pixel bounding box `[x0, y0, x1, y1]` of the drawn data of `p` (every point the panel can
/// show, and a filled series' zero line), or None when nothing is drawn.
fn data_box(p: &Panel, m: &PanelMap<'_>) -> Option<[f64; 4]> {
    let mut b: Option<[f64; 4]> = None;
    let mut add = |x: f64, y: f64| {
        let (x, y) = (x.clamp(m.r.x, m.r.x + m.r.w), y.clamp(m.r.y, m.r.y + m.r.h));
        b = Some(match b {
            None => [x, y, x, y],
            Some([a, c, d, e]) => [a.min(x), c.min(y), d.max(x), e.max(y)],
        });
    };
    for ser in &p.series {
        let n = ser.x.len().min(ser.y.len());
        let base = if ser.fill { m.y(0.0) } else { None };
        for i in 0..n {
            if let (Some(x), Some(y)) = (m.x(ser.x[i]), m.y(ser.y[i])) {
                add(x, y);
                if let Some(y0) = base {
                    add(x, y0);
                }
            }
        }
    }
    b
}

/// The top-left corner of the first inner corner (top right, top left, bottom right, bottom
/// left) where a `lw` × `lh` legend, with 4 px to spare, does not overlap the data's bounding
/// box ([`data_box`]); None when every corner does.
fn free_corner(p: &Panel, m: &PanelMap<'_>, lw: f64, lh: f64) -> Option<(f64, f64)> {
    let Some([x0, y0, x1, y1]) = data_box(p, m) else {
        let c = corners(m.r, lw, lh)[0];
        return Some((c.1, c.2));
    };
    corners(m.r, lw, lh)
        .into_iter()
        .find(|&(_, x, y)| x - 4.0 > x1 || x + lw + 4.0 < x0 || y - 4.0 > y1 || y + lh + 4.0 < y0)
        .map(|c| (c.1, c.2))
}

/// Whether the legend of `p` (an automatic one, drawn inside) has a corner clear of the data
/// when the panel is `r` with the resolved axes `xr`, `yr`: else the figure puts it outside.
pub(super) fn legend_fits_inside(p: &Panel, xr: &Resolved, yr: &Resolved, r: Rect) -> bool {
    let entries = panel_entries(p);
    if entries.is_empty() || p.legend != LegendPos::Auto {
        return true;
    }
    let (lw, lh) = legend_size(&entries);
    free_corner(p, &PanelMap { xr, yr, r }, lw, lh).is_some()
}
