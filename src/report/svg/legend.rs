//! Legends: entries, the boxed legend and its size.

use super::*;

/// A legend entry.
pub(super) enum Entry {
    Series {
        name: String,
        color: String,
        line: bool,
        dash: bool,
        mark: Mark,
        fill: bool,
    },
    Swatch {
        name: String,
        fill: String,
        stroke: String,
    },
    /// a point force (or column force) acting in a direction, drawn with its load marker
    Load(LoadDir),
}

/// Which way a point force acts: down (toward the foundation, force > 0) or up.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum LoadDir {
    Down,
    Up,
}

impl LoadDir {
    /// The direction of a force (positive toward the foundation).
    pub(super) fn of(force: f64) -> LoadDir {
        if force < 0.0 {
            LoadDir::Up
        } else {
            LoadDir::Down
        }
    }
}

impl Entry {
    pub(super) fn name(&self) -> &str {
        match self {
            Entry::Series { name, .. } | Entry::Swatch { name, .. } => name,
            Entry::Load(LoadDir::Down) => "force downward (toward the foundation)",
            Entry::Load(LoadDir::Up) => "force upward (away from the foundation)",
        }
    }
}

/// Draws a legend box with its top-left corner at (x, y).
pub(super) fn legend_box(s: &mut String, x: f64, y: f64, entries: &[Entry]) {
    let (w, h) = legend_size(entries);
    let _ = writeln!(
        s,
        r##"<rect x="{}" y="{}" width="{}" height="{}" rx="3" fill="white" fill-opacity="0.9" stroke="#c8c8c8" stroke-width="0.8"/>"##,
        px(x),
        px(y),
        px(w),
        px(h)
    );
    for (k, e) in entries.iter().enumerate() {
        let cy = y + 14.0 + 18.0 * k as f64;
        let (x0, x1) = (x + 10.0, x + 36.0);
        match e {
            Entry::Series { color, line, dash, mark, fill, .. } => {
                if *fill {
                    let _ = writeln!(
                        s,
                        r#"<rect x="{}" y="{}" width="{}" height="8" fill="{color}" fill-opacity="0.18"/>"#,
                        px(x0),
                        px(cy),
                        px(x1 - x0)
                    );
                }
                if *line {
                    let da = if *dash { r#" stroke-dasharray="6 3""# } else { "" };
                    draw_line(s, (x0, cy), (x1, cy), color, 2.0, da);
                }
                marker_svg(s, *mark, (x0 + x1) / 2.0, cy, color);
            }
            Entry::Swatch { fill, stroke, .. } => {
                let _ = writeln!(
                    s,
                    r#"<rect x="{}" y="{}" width="{}" height="11" fill="{fill}" stroke="{stroke}" stroke-width="0.8"/>"#,
                    px(x0),
                    px(cy - 5.5),
                    px(x1 - x0)
                );
            }
            Entry::Load(dir) => load_marker(s, (x0 + x1) / 2.0, cy, *dir),
        }
        text(s, x1 + 8.0, cy + 4.0, 12.0, "start", "", e.name());
    }
}

/// Font size and extra attributes of line `k` of an axis label: the first line is the label,
/// further lines are a smaller grey note.
pub(super) fn label_style(k: usize) -> (f64, String) {
    if k == 0 {
        (13.0, String::new())
    } else {
        (11.0, format!(r#" fill="{MUTED}""#))
    }
}

pub(super) fn legend_size(entries: &[Entry]) -> (f64, f64) {
    let tw = entries.iter().map(|e| text_width(e.name(), 12.0)).fold(0.0, f64::max);
    (tw + 56.0, 18.0 * entries.len() as f64 + 10.0)
}
