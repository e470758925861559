//! Rendering a [`Figure`]: the SVG document, headings, markers and the layout of the panels
//! (each panel is drawn by [`super::panel::render_panel`]).

use super::*;

/// A pixel rectangle.
#[derive(Debug, Clone, Copy)]
pub(super) struct Rect {
    pub(super) x: f64,
    pub(super) y: f64,
    pub(super) w: f64,
    pub(super) h: f64,
}

pub(super) fn svg_open(s: &mut String, w: f64, h: f64) {
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="{FONT}" font-size="12" fill="{INK}">"#,
        w = px(w),
        h = px(h)
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
}

pub(super) fn text(s: &mut String, x: f64, y: f64, size: f64, anchor: &str, extra: &str, t: &str) {
    let _ = writeln!(
        s,
        r#"<text x="{}" y="{}" font-size="{}" text-anchor="{anchor}"{extra}>{}</text>"#,
        px(x),
        px(y),
        size,
        esc(t)
    );
}

/// Word-wraps a title into at most `max_lines` lines of `max_chars`, the last one cut with "…".
pub(super) fn wrap(s: &str, max_chars: usize, max_lines: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut cur = String::new();
    for word in s.split_whitespace() {
        let len = cur.chars().count() + word.chars().count() + usize::from(!cur.is_empty());
        if !cur.is_empty() && len > max_chars {
            lines.push(std::mem::take(&mut cur));
        }
        if !cur.is_empty() {
            cur.push(' ');
        }
        cur.push_str(word);
    }
    if !cur.is_empty() {
        lines.push(cur);
    }
    if lines.len() > max_lines {
        let rest = lines[max_lines - 1..].join(" ");
        lines.truncate(max_lines - 1);
        lines.push(rest);
    }
    lines.into_iter().map(|l| ellipsize(&l, max_chars)).collect()
}

/// Title (bold, wrapped to two lines) and subtitle (grey) of a figure `width` px wide.
pub(super) struct Heading {
    pub(super) title: Vec<String>,
    pub(super) subtitle: Vec<String>,
    width: f64,
}

/// Space kept free at each side of a heading line, px.
const HEADING_MARGIN: f64 = 12.0;
/// Estimated advance of a bold character, em (DejaVu Sans Bold averages ≈ 0.62 em; the regular
/// face's 0.6 em is [`text_width`]'s).
const BOLD_EM: f64 = 0.62;

impl Heading {
    pub(super) fn new(title: &str, subtitle: &str, width: f64) -> Self {
        let free = (width - 2.0 * HEADING_MARGIN).max(60.0);
        Heading {
            title: wrap(title, (free / (15.0 * BOLD_EM)) as usize, 2),
            subtitle: wrap(subtitle, (free / (12.0 * 0.6)) as usize, 1),
            width,
        }
    }

    /// Height taken above the plot area, including the margins.
    pub(super) fn height(&self) -> f64 {
        14.0 + 20.0 * self.title.len() as f64
            + if self.title.is_empty() { 0.0 } else { 4.0 }
            + 17.0 * self.subtitle.len() as f64
            + 12.0
    }

    /// Draws the heading centred on `cx` (the plot area's centre), each line moved toward the
    /// middle as far as needed to stay inside the figure (a wide legend beside the plot moves
    /// the plot's centre left: centred there, a long title would run off the left edge).
    pub(super) fn draw(&self, s: &mut String, cx: f64) {
        let at = |w: f64| {
            let (lo, hi) = (HEADING_MARGIN + w / 2.0, self.width - HEADING_MARGIN - w / 2.0);
            if lo > hi {
                self.width / 2.0
            } else {
                cx.clamp(lo, hi)
            }
        };
        let mut y = 14.0;
        for line in &self.title {
            y += 20.0;
            let x = at(line.chars().count() as f64 * 15.0 * BOLD_EM);
            text(s, x, y - 4.0, 15.0, "middle", r#" font-weight="bold""#, line);
        }
        if !self.title.is_empty() {
            y += 4.0;
        }
        for line in &self.subtitle {
            y += 17.0;
            let x = at(text_width(line, 12.0));
            text(s, x, y - 3.0, 12.0, "middle", &format!(r#" fill="{MUTED}""#), line);
        }
    }
}

/// A short stable id prefix from the document title, so that several figures inlined in one
/// HTML page do not share clip-path ids.
pub(super) fn id_prefix(title: &str) -> String {
    let mut h: u32 = 2166136261;
    for b in title.bytes() {
        h = (h ^ b as u32).wrapping_mul(16777619);
    }
    format!("tl{:06x}", h & 0xffffff)
}

pub(super) fn marker_svg(s: &mut String, m: Mark, x: f64, y: f64, color: &str) {
    let r = 3.4;
    let stroke = r#" stroke="white" stroke-width="0.8""#;
    match m {
        Mark::None => {}
        Mark::Circle => {
            let _ = writeln!(s, r#"<circle cx="{}" cy="{}" r="{r}" fill="{color}"{stroke}/>"#, px(x), px(y));
        }
        Mark::Ring => {
            let _ = writeln!(
                s,
                r#"<circle cx="{}" cy="{}" r="{r}" fill="white" stroke="{color}" stroke-width="1.5"/>"#,
                px(x),
                px(y)
            );
        }
        Mark::Square => {
            let _ = writeln!(
                s,
                r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{color}"{stroke}/>"#,
                px(x - r),
                px(y - r),
                px(2.0 * r),
                px(2.0 * r)
            );
        }
        Mark::Triangle => {
            let q = r * 1.2;
            let _ = writeln!(
                s,
                r#"<path d="M{} {}L{} {}L{} {}Z" fill="{color}"{stroke}/>"#,
                px(x),
                px(y - q),
                px(x + q),
                px(y + 0.75 * q),
                px(x - q),
                px(y + 0.75 * q)
            );
        }
        Mark::Diamond => {
            let q = r * 1.3;
            let _ = writeln!(
                s,
                r#"<path d="M{} {}L{} {}L{} {}L{} {}Z" fill="{color}"{stroke}/>"#,
                px(x),
                px(y - q),
                px(x + q),
                px(y),
                px(x),
                px(y + q),
                px(x - q),
                px(y)
            );
        }
    }
}

impl Figure {
    /// Renders the figure as a standalone SVG document.
    pub fn to_svg(&self) -> String {
        let n = self.panels.len().max(1);
        let x_target = ((self.width - 120.0) / 80.0).clamp(3.0, 10.0) as usize;
        // ---- axes
        let xdata = |p: &Panel| -> Vec<f64> {
            let mut v: Vec<f64> = p.series.iter().flat_map(|s| s.x.iter().copied()).collect();
            v.extend(p.bands.iter().flat_map(|b| [b.0, b.1]));
            v
        };
        let shared_x = if self.share_x && !self.panels.is_empty() {
            let all: Vec<f64> = self.panels.iter().flat_map(xdata).collect();
            let bottom = &self.panels[self.panels.len() - 1];
            Some(resolve(&bottom.x, &all, x_target))
        } else {
            None
        };
        let xs: Vec<Resolved> = self
            .panels
            .iter()
            .map(|p| match &shared_x {
                Some(r) => r.clone(),
                None => resolve(&p.x, &xdata(p), x_target),
            })
            .collect();
        let target_y = if self.panel_height < 200.0 { 4 } else { 6 };
        let ys: Vec<Resolved> = self
            .panels
            .iter()
            .map(|p| {
                let mut d: Vec<f64> = p
                    .series
                    .iter()
                    .flat_map(|s| {
                        let m = s.x.len().min(s.y.len());
                        s.y[..m].to_vec()
                    })
                    .collect();
                d.extend(p.hlines.iter().copied());
                if p.series.iter().any(|s| s.fill) && p.y.scale == Scale::Linear {
                    d.push(0.0);
                }
                resolve(&p.y, &d, target_y)
            })
            .collect();
        // ---- layout
        let tick_w =
            ys.iter().flat_map(|r| r.ticks.iter().map(|t| text_width(&t.1, 11.0))).fold(0.0, f64::max);
        let extra_lines = ys.iter().map(|r| r.label.lines().count().saturating_sub(1)).max().unwrap_or(0);
        let left = (tick_w + 42.0 + 15.0 * extra_lines as f64).max(64.0);
        let width = self.width.max(240.0);
        let ph = self.panel_height.max(60.0);
        // legends outside the plot: those asked so, and those with no inner corner clear of
        // the data (checked at the plot width left by the others, then again at the width
        // left once they are out, which can only be narrower)
        let mut outside: Vec<bool> =
            self.panels.iter().map(|p| legend_outside(p, &panel_entries(p))).collect();
        let right_of = |outside: &[bool]| {
            24.0 + self
                .panels
                .iter()
                .zip(outside)
                .filter(|(_, &o)| o)
                .map(|(p, _)| legend_size(&panel_entries(p)).0 + 14.0)
                .fold(0.0, f64::max)
        };
        for _ in 0..2 {
            let pw = width - left - right_of(&outside);
            for (k, p) in self.panels.iter().enumerate() {
                let r = Rect { x: left, y: 0.0, w: pw, h: ph };
                outside[k] = outside[k] || !legend_fits_inside(p, &xs[k], &ys[k], r);
            }
        }
        let right = right_of(&outside);
        let heading = Heading::new(&self.title, &self.subtitle, width);
        let top = heading.height();
        let gap = if self.share_x { 16.0 } else { 62.0 };
        let x_lines = self.panels.last().map(|p| p.x.label.lines().count().max(1)).unwrap_or(1);
        let bottom = 54.0 + 15.0 * (x_lines - 1) as f64;
        let height = top + n as f64 * ph + (n - 1) as f64 * gap + bottom;
        let pw = width - left - right;

        let mut s = String::new();
        svg_open(&mut s, width, height);
        let _ = writeln!(s, "<title>{}</title>", esc(&self.title));
        heading.draw(&mut s, left + pw / 2.0);
        let prefix = id_prefix(&self.title);
        for (k, p) in self.panels.iter().enumerate() {
            let rect = Rect { x: left, y: top + k as f64 * (ph + gap), w: pw, h: ph };
            let show_x = !self.share_x || k + 1 == self.panels.len();
            render_panel(&mut s, p, &xs[k], &ys[k], rect, show_x, &format!("{prefix}-{k}"));
        }
        s.push_str("</svg>\n");
        s
    }
}

/// Colour and dashing of the k-th series: palette colours, dashed on the second round.
pub(super) fn series_look(k: usize, s: &Series) -> (String, bool) {
    let color = s.color.clone().unwrap_or_else(|| PALETTE[k % PALETTE.len()].to_string());
    (color, s.dash || (s.color.is_none() && k >= PALETTE.len()))
}

/// The legend entries of a panel: named series, then the band label.
pub(super) fn panel_entries(p: &Panel) -> Vec<Entry> {
    let mut entries: Vec<Entry> = p
        .series
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.name.is_empty())
        .map(|(k, s)| {
            let (color, dash) = series_look(k, s);
            Entry::Series { name: s.name.clone(), color, line: s.line, dash, mark: s.mark, fill: s.fill }
        })
        .collect();
    if !p.band_label.is_empty() && !p.bands.is_empty() {
        entries.push(Entry::Swatch {
            name: p.band_label.clone(),
            fill: BAND.into(),
            stroke: "#c9c9c9".into(),
        });
    }
    entries
}

pub(super) fn legend_outside(p: &Panel, entries: &[Entry]) -> bool {
    !entries.is_empty()
        && (p.legend == LegendPos::Outside
            || (p.legend == LegendPos::Auto && entries.len() > LEGEND_INSIDE_MAX))
}
