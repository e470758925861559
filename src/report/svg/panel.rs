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
    let points = draw_series(s, p, &map, id);
    draw_frame_and_ticks(s, &map, show_x);
    draw_axis_labels(s, &map, show_x);
    place_legend(s, p, &map, points);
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
fn place_legend(s: &mut String, p: &Panel, m: &PanelMap<'_>, points: Vec<(f64, f64)>) {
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
    let margin = 8.0;
    let corners = [
        (LegendPos::TopRight, r.x + r.w - lw - margin, r.y + margin),
        (LegendPos::TopLeft, r.x + margin, r.y + margin),
        (LegendPos::BottomRight, r.x + r.w - lw - margin, r.y + r.h - lh - margin),
        (LegendPos::BottomLeft, r.x + margin, r.y + r.h - lh - margin),
    ];
    let (_, lx, ly) = match p.legend {
        LegendPos::Auto => {
            // fewest covered points; sample line segments too so that lines are avoided
            let mut dense = points;
            for ser in &p.series {
                let n = ser.x.len().min(ser.y.len());
                for i in 1..n {
                    if let (Some(a), Some(b), Some(c), Some(d)) =
                        (m.x(ser.x[i - 1]), m.y(ser.y[i - 1]), m.x(ser.x[i]), m.y(ser.y[i]))
                    {
                        for t in [0.25, 0.5, 0.75] {
                            dense.push((a + t * (c - a), b + t * (d - b)));
                        }
                    }
                }
            }
            let cover = |x: f64, y: f64| {
                dense
                    .iter()
                    .filter(|&&(a, b)| a >= x - 4.0 && a <= x + lw + 4.0 && b >= y - 4.0 && b <= y + lh + 4.0)
                    .count()
            };
            let mut best = corners[0];
            let mut best_n = usize::MAX;
            for c in corners {
                let n = cover(c.1, c.2);
                if n < best_n {
                    best = c;
                    best_n = n;
                }
            }
            best
        }
        pos => *corners.iter().find(|c| c.0 == pos).unwrap_or(&corners[0]),
    };
    legend_box(s, lx, ly, &entries);
}
