//! Hand-written SVG figures: profiles, the contact map, and a generic line plot.
//!
//! Everything here returns a complete, standalone SVG document as a `String` (white
//! background, fonts `DejaVu Sans, Helvetica, Arial, sans-serif`, sizes in px). No external
//! resources, no scripts; the output renders the same in browsers, `rsvg-convert` and Inkscape.
//!
//! # The figures of a run
//!
//! * [`profile_svg`]: two panels sharing the abscissa, deflection `w` on top (axis **inverted**,
//!   "down is down": `w` is positive toward the foundation, and the label says so) and the
//!   contact pressure below, with the lifted stretches of the profile shaded in both. The
//!   abscissa is `x` (or `y`) when the profile runs along that axis, else the distance along the
//!   profile from its first point. [`profile_moments_svg`] draws `mx`, `my`, `mxy` the same way.
//! * [`contact_map_svg`]: the plate to scale in plan (x right, y up, i.e. seen from the
//!   foundation side), the contact region filled from the marching-squares polygons of
//!   [`super::contour`], the contact boundary stroked, load points marked, a legend and the
//!   contact fraction (beside the plate, or below it when the plate is more than twice as long
//!   as wide). Both axes use the same tick step. [`contact_curves_svg`] overlays several sets of boundary curves on one
//!   plate (e.g. the paper's Fig. 12, boundaries for several load positions).
//!
//! # The generic line plot (for studies and validation figures)
//!
//! A [`Figure`] is a title plus one or more stacked [`Panel`]s; each panel has an x and a y
//! [`Axis`] (linear or [`Scale::Log`], optionally inverted or with fixed limits) and any number
//! of named [`Series`] (line and/or markers, dashed, filled to zero). Panels may share the x
//! axis ([`Figure::share_x`]). [`line_plot`] is the one-panel shortcut:
//!
//! ```
//! use tensionless::report::svg::{line_plot, Axis, Mark, Series};
//! let n = [10.0, 20.0, 40.0, 80.0];
//! let err = [3e-2, 8e-3, 2.1e-3, 5e-4];
//! let svg = line_plot(
//!     "Convergence of the central deflection",
//!     Axis::log("elements per side"),
//!     Axis::log("relative error"),
//!     vec![
//!         Series::new("Mindlin Q8", &n, &err).marker(Mark::Circle),
//!         Series::new("O(h²)", &n, &[3e-2, 7.5e-3, 1.875e-3, 4.7e-4]).dashed(),
//!     ],
//! );
//! assert!(svg.starts_with("<svg"));
//! ```
//!
//! Axes choose "nice" ticks (1, 2, 5 × 10ᵏ; decades on log axes, with 2 and 5 between them
//! when the range is short). Tick labels use a common factor shown in the axis label, e.g.
//! `w (×10⁻³)`, when the numbers are very small or very large, and a true minus sign. Points
//! that cannot be drawn (non-finite, or ≤ 0 on a log axis) break the line. The legend goes to
//! the inner corner that hides the fewest data points.

use super::contour::{contact_area, contact_boundary, contact_fill_loops, tension_area, tension_fill_loops};
use super::{ProfileOut, RunResult};
use std::fmt::Write;

// ---------------------------------------------------------------------------------------------
// Public plot description
// ---------------------------------------------------------------------------------------------

/// Axis scale.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Scale {
    /// linear
    #[default]
    Linear,
    /// base-10 logarithmic (only positive values are drawn)
    Log,
}

/// One axis of a panel.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Axis {
    /// label, with units if any (a common tick factor is appended automatically)
    pub label: String,
    /// linear or logarithmic
    pub scale: Scale,
    /// values increase downward (y) or leftward (x)
    pub inverted: bool,
    /// fixed limits `(lo, hi)`; automatic from the data when `None`
    pub range: Option<(f64, f64)>,
    /// automatic range is widened to include 0 (linear axes)
    pub include_zero: bool,
    /// automatic range is the exact data extent, without the 5 % margin
    pub tight: bool,
}

impl Axis {
    /// A linear axis with automatic range.
    pub fn linear(label: &str) -> Self {
        Axis { label: label.to_string(), ..Axis::default() }
    }

    /// A logarithmic axis with automatic range.
    pub fn log(label: &str) -> Self {
        Axis { label: label.to_string(), scale: Scale::Log, ..Axis::default() }
    }

    /// Inverted (values grow downward on a y axis, leftward on an x axis).
    pub fn inverted(mut self) -> Self {
        self.inverted = true;
        self
    }

    /// Fixed limits.
    pub fn range(mut self, lo: f64, hi: f64) -> Self {
        self.range = Some((lo, hi));
        self
    }

    /// Automatic range always includes zero.
    pub fn with_zero(mut self) -> Self {
        self.include_zero = true;
        self
    }

    /// Automatic range is the exact data extent.
    pub fn tight(mut self) -> Self {
        self.tight = true;
        self
    }
}

/// Marker drawn at each data point of a series.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Mark {
    /// no marker
    #[default]
    None,
    /// filled circle
    Circle,
    /// filled square
    Square,
    /// filled triangle (apex up)
    Triangle,
    /// filled diamond
    Diamond,
    /// open circle
    Ring,
}

/// One named data series.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// legend text; an empty name keeps the series out of the legend
    pub name: String,
    /// abscissae
    pub x: Vec<f64>,
    /// ordinates (same length as `x`; extra values of the longer one are ignored)
    pub y: Vec<f64>,
    /// draw the connecting line
    pub line: bool,
    /// dashed line
    pub dash: bool,
    /// marker at each point
    pub mark: Mark,
    /// CSS colour; the palette colour of the series' position when `None`
    pub color: Option<String>,
    /// shade the area between the curve and y = 0
    pub fill: bool,
}

impl Series {
    /// A solid line series with no markers.
    pub fn new(name: &str, x: &[f64], y: &[f64]) -> Self {
        Series {
            name: name.to_string(),
            x: x.to_vec(),
            y: y.to_vec(),
            line: true,
            dash: false,
            mark: Mark::None,
            color: None,
            fill: false,
        }
    }

    /// Adds markers.
    pub fn marker(mut self, m: Mark) -> Self {
        self.mark = m;
        self
    }

    /// Markers only, no line (circles unless another marker was set).
    pub fn points_only(mut self) -> Self {
        self.line = false;
        if self.mark == Mark::None {
            self.mark = Mark::Circle;
        }
        self
    }

    /// Dashed line.
    pub fn dashed(mut self) -> Self {
        self.dash = true;
        self
    }

    /// Fixed colour (any CSS colour).
    pub fn color(mut self, c: &str) -> Self {
        self.color = Some(c.to_string());
        self
    }

    /// Shade the area between the curve and zero.
    pub fn filled(mut self) -> Self {
        self.fill = true;
        self
    }
}

/// Where the legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LegendPos {
    /// the inner corner hiding the fewest data points
    #[default]
    Auto,
    /// top right, inside the plot area
    TopRight,
    /// top left
    TopLeft,
    /// bottom right
    BottomRight,
    /// bottom left
    BottomLeft,
    /// outside, to the right of the plot area (what `Auto` does for more than
    /// [`LEGEND_INSIDE_MAX`] entries)
    Outside,
    /// no legend
    Hidden,
}

/// One plot area with its axes.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Panel {
    /// x axis (ignored for all but the bottom panel's labels when the figure shares x)
    pub x: Axis,
    /// y axis
    pub y: Axis,
    /// data
    pub series: Vec<Series>,
    /// shaded x intervals `(from, to)`, e.g. lift-off stretches
    pub bands: Vec<(f64, f64)>,
    /// legend text of the bands (no legend entry when empty)
    pub band_label: String,
    /// horizontal reference lines at these y values
    pub hlines: Vec<f64>,
    /// legend placement
    pub legend: LegendPos,
}

impl Panel {
    /// A panel with these axes and no data yet.
    pub fn new(x: Axis, y: Axis) -> Self {
        Panel { x, y, ..Panel::default() }
    }

    /// Adds a series.
    pub fn with(mut self, s: Series) -> Self {
        self.series.push(s);
        self
    }
}

/// A titled stack of panels: the unit every SVG of this module is drawn from.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// bold title above the panels
    pub title: String,
    /// grey line under the title (empty for none)
    pub subtitle: String,
    /// total width in px
    pub width: f64,
    /// height of each panel's plot area in px
    pub panel_height: f64,
    /// panels, top to bottom
    pub panels: Vec<Panel>,
    /// one x range for all panels; tick labels and x label only under the bottom one
    pub share_x: bool,
}

impl Default for Figure {
    fn default() -> Self {
        Figure {
            title: String::new(),
            subtitle: String::new(),
            width: 720.0,
            panel_height: 300.0,
            panels: Vec::new(),
            share_x: false,
        }
    }
}

/// Largest legend that `LegendPos::Auto` places inside the plot area.
pub const LEGEND_INSIDE_MAX: usize = 5;

/// Series colours, in order (Okabe–Ito, colour-blind safe, without the yellow).
pub const PALETTE: [&str; 7] = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"];

/// One-panel line plot: the generic helper for studies and validation figures (see the module
/// docs for an example). Equivalent to a [`Figure`] with one [`Panel`].
pub fn line_plot(title: &str, x: Axis, y: Axis, series: Vec<Series>) -> String {
    Figure {
        title: title.to_string(),
        panels: vec![Panel { x, y, series, ..Panel::default() }],
        ..Figure::default()
    }
    .to_svg()
}

// ---------------------------------------------------------------------------------------------
// Text and number formatting
// ---------------------------------------------------------------------------------------------

const FONT: &str = "DejaVu Sans, Helvetica, Arial, sans-serif";
const INK: &str = "#222";
const GRID: &str = "#e6e6e6";
const MUTED: &str = "#666";
/// fill of shaded x intervals (lift-off)
const BAND: &str = "#ececec";

/// Escapes text for SVG character data and attribute values.
fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&#39;"),
            c if c.is_control() => o.push(' '),
            c => o.push(c),
        }
    }
    o
}

/// Rough rendered width of a string in px (DejaVu Sans averages ≈ 0.6 em).
fn text_width(s: &str, size: f64) -> f64 {
    s.chars().count() as f64 * size * 0.6
}

/// Cuts a string to at most `max` characters, ending it with "…" when cut.
fn ellipsize(s: &str, max: usize) -> String {
    if s.chars().count() <= max {
        s.to_string()
    } else {
        let t: String = s.chars().take(max.saturating_sub(1)).collect();
        let mut t = t.trim_end().to_string();
        t.push('…');
        t
    }
}

/// Pixel coordinate, two decimals.
fn px(v: f64) -> String {
    let r = (v * 100.0).round() / 100.0;
    if r == r.trunc() {
        format!("{}", r as i64)
    } else {
        format!("{r}")
    }
}

fn superscript(n: i32) -> String {
    const D: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut s = String::new();
    if n < 0 {
        s.push('⁻');
    }
    for c in n.unsigned_abs().to_string().chars() {
        s.push(D[c as usize - '0' as usize]);
    }
    s
}

/// Replaces a leading '-' with a true minus sign.
fn minus(s: String) -> String {
    match s.strip_prefix('-') {
        Some(rest) => format!("−{rest}"),
        None => s,
    }
}

/// Smallest number of decimals that represents `step` (≤ 9).
fn decimals_for(step: f64) -> usize {
    for d in 0..10 {
        let m = step * 10f64.powi(d as i32);
        if (m - m.round()).abs() < 1e-6 * m.abs().max(1.0) {
            return d;
        }
    }
    9
}

/// A number for text in a figure: up to `sig` significant digits, trailing zeros dropped,
/// scientific with a ×10ᵏ factor when very large or small, true minus sign.
pub fn format_number(v: f64, sig: usize) -> String {
    if !v.is_finite() {
        return if v.is_nan() {
            "NaN".into()
        } else if v > 0.0 {
            "∞".into()
        } else {
            "−∞".into()
        };
    }
    if v == 0.0 {
        return "0".into();
    }
    let e = v.abs().log10().floor() as i32;
    let sig = sig.max(1);
    if (-3..5).contains(&e) {
        let d = (sig as i32 - 1 - e).max(0) as usize;
        let s = format!("{v:.d$}");
        let s = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s };
        minus(s)
    } else {
        let m = v / 10f64.powi(e);
        let d = sig - 1;
        let ms = format!("{m:.d$}");
        let ms =
            if ms.contains('.') { ms.trim_end_matches('0').trim_end_matches('.').to_string() } else { ms };
        // rounding may give 10.0
        let (ms, e) = if ms == "10" || ms == "-10" {
            (if m < 0.0 { "-1" } else { "1" }.to_string(), e + 1)
        } else {
            (ms, e)
        };
        minus(format!("{ms}×10{}", superscript(e)))
    }
}

// ---------------------------------------------------------------------------------------------
// Axis resolution: range, ticks, labels
// ---------------------------------------------------------------------------------------------

/// An axis ready to draw.
#[derive(Debug, Clone)]
struct Resolved {
    scale: Scale,
    inverted: bool,
    lo: f64,
    hi: f64,
    /// labelled ticks
    ticks: Vec<(f64, String)>,
    /// unlabelled minor ticks (log axes)
    minor: Vec<f64>,
    /// axis label with the common factor, if any
    label: String,
}

impl Resolved {
    /// Fraction 0..1 along the axis, `None` when the value cannot be placed.
    fn frac(&self, v: f64) -> Option<f64> {
        if !v.is_finite() {
            return None;
        }
        let f = match self.scale {
            Scale::Linear => (v - self.lo) / (self.hi - self.lo),
            Scale::Log => {
                if v <= 0.0 {
                    return None;
                }
                (v.log10() - self.lo.log10()) / (self.hi.log10() - self.lo.log10())
            }
        };
        Some(if self.inverted { 1.0 - f } else { f })
    }
}

fn nice_step(span: f64, target: usize) -> f64 {
    let raw = span / target.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let m = raw / mag;
    let nice = if m < 1.5 {
        1.0
    } else if m < 3.0 {
        2.0
    } else if m < 7.0 {
        5.0
    } else {
        10.0
    };
    nice * mag
}

fn resolve(axis: &Axis, data: &[f64], target: usize) -> Resolved {
    match axis.scale {
        Scale::Linear => resolve_linear(axis, data, target),
        Scale::Log => resolve_log(axis, data),
    }
}

fn resolve_linear(axis: &Axis, data: &[f64], target: usize) -> Resolved {
    let (mut lo, mut hi) = match axis.range {
        Some((a, b)) if a.is_finite() && b.is_finite() && a != b => (a.min(b), a.max(b)),
        _ => {
            let mut lo = f64::INFINITY;
            let mut hi = f64::NEG_INFINITY;
            for &v in data.iter().filter(|v| v.is_finite()) {
                lo = lo.min(v);
                hi = hi.max(v);
            }
            if !lo.is_finite() {
                (lo, hi) = (0.0, 1.0);
            }
            if axis.include_zero {
                lo = lo.min(0.0);
                hi = hi.max(0.0);
            }
            if hi - lo <= 1e-300_f64.max(1e-12 * hi.abs().max(lo.abs())) {
                let d = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
                (lo, hi) = if axis.include_zero && lo == 0.0 {
                    (0.0, 1.0) // an all-zero non-negative quantity: keep zero on the frame
                } else {
                    (lo - d, hi + d)
                };
            } else if !axis.tight {
                let pad = 0.05 * (hi - lo);
                // do not pad below an included zero: a zero baseline stays on the frame
                if !(axis.include_zero && lo == 0.0) {
                    lo -= pad;
                }
                if !(axis.include_zero && hi == 0.0) {
                    hi += pad;
                }
            }
            (lo, hi)
        }
    };
    if lo > hi {
        std::mem::swap(&mut lo, &mut hi);
    }
    let step = nice_step(hi - lo, target);
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    let values: Vec<f64> = (first..=last)
        .map(|k| {
            let v = k as f64 * step;
            if v.abs() < step * 1e-9 {
                0.0
            } else {
                v
            }
        })
        .collect();
    let maxabs = values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let exp = if maxabs > 0.0 { maxabs.log10().floor() as i32 } else { 0 };
    let (factor, label) = if !(-2..4).contains(&exp) {
        let f = format!(" (×10{})", superscript(exp));
        let label = match axis.label.split_once('\n') {
            Some((first, rest)) => format!("{first}{f}\n{rest}"),
            None => format!("{}{f}", axis.label),
        };
        (10f64.powi(exp), label)
    } else {
        (1.0, axis.label.clone())
    };
    let d = decimals_for(step / factor);
    let ticks = values
        .iter()
        .map(|&v| {
            let t = format!("{:.d$}", v / factor);
            // no "−0" for a zero that rounding left negative
            let t = if t.chars().all(|c| matches!(c, '0' | '.' | '-')) { t.replace('-', "") } else { t };
            (v, minus(t))
        })
        .collect();
    Resolved { scale: Scale::Linear, inverted: axis.inverted, lo, hi, ticks, minor: Vec::new(), label }
}

fn log_label(v: f64, plain: bool) -> String {
    if plain {
        format_number(v, 3)
    } else {
        let e = v.log10().round() as i32;
        let m = v / 10f64.powi(e);
        if (m - 1.0).abs() < 1e-9 {
            format!("10{}", superscript(e))
        } else {
            let e = v.log10().floor() as i32;
            let m = v / 10f64.powi(e);
            format!("{}×10{}", format_number(m, 2), superscript(e))
        }
    }
}

fn resolve_log(axis: &Axis, data: &[f64]) -> Resolved {
    let (lo, hi) = match axis.range {
        Some((a, b)) if a > 0.0 && b > 0.0 && a.is_finite() && b.is_finite() && a != b => {
            (a.min(b), a.max(b))
        }
        _ => {
            let mut lo = f64::INFINITY;
            let mut hi = f64::NEG_INFINITY;
            for &v in data.iter().filter(|v| v.is_finite() && **v > 0.0) {
                lo = lo.min(v);
                hi = hi.max(v);
            }
            if !lo.is_finite() {
                (lo, hi) = (1.0, 10.0);
            }
            let (mut l, mut h) = (lo.log10(), hi.log10());
            if h - l < 1e-9 {
                l -= 0.5;
                h += 0.5;
            } else if !axis.tight {
                let pad = 0.05 * (h - l);
                l -= pad;
                h += pad;
            }
            (10f64.powf(l), 10f64.powf(h))
        }
    };
    let (l, h) = (lo.log10(), hi.log10());
    let d0 = l.floor() as i32;
    let d1 = h.ceil() as i32;
    let decades_inside = (d0..=d1)
        .filter(|&e| {
            let v = 10f64.powi(e);
            v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9)
        })
        .count();
    let plain = d0 >= -3 && d1 <= 4;
    let every = ((d1 - d0) as f64 / 8.0).ceil().max(1.0) as i32;
    let mut ticks = Vec::new();
    let mut minor = Vec::new();
    let inside = |v: f64| v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9);
    for e in d0..=d1 {
        let base = 10f64.powi(e);
        if inside(base) && (e - d0) % every == 0 {
            ticks.push((base, log_label(base, plain)));
        } else if inside(base) {
            minor.push(base);
        }
        for m in 2..10 {
            let v = m as f64 * base;
            if !inside(v) {
                continue;
            }
            if (decades_inside < 2 || h - l < 2.2) && (m == 2 || m == 5) {
                ticks.push((v, log_label(v, plain)));
            } else if every == 1 {
                minor.push(v);
            }
        }
    }
    if ticks.len() < 2 {
        // very short range: fall back to linear-looking ticks on the log axis
        let lin = resolve_linear(&Axis::linear("").range(lo, hi), &[], 4);
        ticks =
            lin.ticks.into_iter().filter(|(v, _)| *v > 0.0).map(|(v, _)| (v, format_number(v, 3))).collect();
        minor.clear();
    }
    Resolved { scale: Scale::Log, inverted: axis.inverted, lo, hi, ticks, minor, label: axis.label.clone() }
}

// ---------------------------------------------------------------------------------------------
// Figure rendering
// ---------------------------------------------------------------------------------------------

/// A pixel rectangle.
#[derive(Debug, Clone, Copy)]
struct Rect {
    x: f64,
    y: f64,
    w: f64,
    h: f64,
}

fn svg_open(s: &mut String, w: f64, h: f64) {
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="{FONT}" font-size="12" fill="{INK}">"#,
        w = px(w),
        h = px(h)
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
}

fn text(s: &mut String, x: f64, y: f64, size: f64, anchor: &str, extra: &str, t: &str) {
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
fn wrap(s: &str, max_chars: usize, max_lines: usize) -> Vec<String> {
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
struct Heading {
    title: Vec<String>,
    subtitle: Vec<String>,
}

impl Heading {
    fn new(title: &str, subtitle: &str, width: f64) -> Self {
        Heading {
            title: wrap(title, (width / (15.0 * 0.62)) as usize, 2),
            subtitle: wrap(subtitle, (width / (12.0 * 0.6)) as usize, 1),
        }
    }

    /// Height taken above the plot area, including the margins.
    fn height(&self) -> f64 {
        14.0 + 20.0 * self.title.len() as f64
            + if self.title.is_empty() { 0.0 } else { 4.0 }
            + 17.0 * self.subtitle.len() as f64
            + 12.0
    }

    /// Draws the heading centred on `cx`.
    fn draw(&self, s: &mut String, cx: f64) {
        let mut y = 14.0;
        for line in &self.title {
            y += 20.0;
            text(s, cx, y - 4.0, 15.0, "middle", r#" font-weight="bold""#, line);
        }
        if !self.title.is_empty() {
            y += 4.0;
        }
        for line in &self.subtitle {
            y += 17.0;
            text(s, cx, y - 3.0, 12.0, "middle", &format!(r#" fill="{MUTED}""#), line);
        }
    }
}

/// A short stable id prefix from the document title, so that several figures inlined in one
/// HTML page do not share clip-path ids.
fn id_prefix(title: &str) -> String {
    let mut h: u32 = 2166136261;
    for b in title.bytes() {
        h = (h ^ b as u32).wrapping_mul(16777619);
    }
    format!("tl{:06x}", h & 0xffffff)
}

fn marker_svg(s: &mut String, m: Mark, x: f64, y: f64, color: &str) {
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

/// A legend entry.
enum Entry {
    Series { name: String, color: String, line: bool, dash: bool, mark: Mark, fill: bool },
    Swatch { name: String, fill: String, stroke: String },
}

impl Entry {
    fn name(&self) -> &str {
        match self {
            Entry::Series { name, .. } | Entry::Swatch { name, .. } => name,
        }
    }
}

/// Draws a legend box with its top-left corner at (x, y).
fn legend_box(s: &mut String, x: f64, y: f64, entries: &[Entry]) {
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
                    let _ = writeln!(
                        s,
                        r#"<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="{color}" stroke-width="2"{da}/>"#,
                        px(x0),
                        px(cy),
                        px(x1),
                        px(cy)
                    );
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
        }
        text(s, x1 + 8.0, cy + 4.0, 12.0, "start", "", e.name());
    }
}

/// Font size and extra attributes of line `k` of an axis label: the first line is the label,
/// further lines are a smaller grey note.
fn label_style(k: usize) -> (f64, String) {
    if k == 0 {
        (13.0, String::new())
    } else {
        (11.0, format!(r#" fill="{MUTED}""#))
    }
}

fn legend_size(entries: &[Entry]) -> (f64, f64) {
    let tw = entries.iter().map(|e| text_width(e.name(), 12.0)).fold(0.0, f64::max);
    (tw + 56.0, 18.0 * entries.len() as f64 + 10.0)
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
        let right = 24.0
            + self
                .panels
                .iter()
                .map(|p| {
                    let e = panel_entries(p);
                    if legend_outside(p, &e) {
                        legend_size(&e).0 + 14.0
                    } else {
                        0.0
                    }
                })
                .fold(0.0, f64::max);
        let width = self.width.max(240.0);
        let heading = Heading::new(&self.title, &self.subtitle, width);
        let top = heading.height();
        let gap = if self.share_x { 16.0 } else { 62.0 };
        let x_lines = self.panels.last().map(|p| p.x.label.lines().count().max(1)).unwrap_or(1);
        let bottom = 54.0 + 15.0 * (x_lines - 1) as f64;
        let ph = self.panel_height.max(60.0);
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
fn series_look(k: usize, s: &Series) -> (String, bool) {
    let color = s.color.clone().unwrap_or_else(|| PALETTE[k % PALETTE.len()].to_string());
    (color, s.dash || (s.color.is_none() && k >= PALETTE.len()))
}

/// The legend entries of a panel: named series, then the band label.
fn panel_entries(p: &Panel) -> Vec<Entry> {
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

fn legend_outside(p: &Panel, entries: &[Entry]) -> bool {
    !entries.is_empty()
        && (p.legend == LegendPos::Outside
            || (p.legend == LegendPos::Auto && entries.len() > LEGEND_INSIDE_MAX))
}

fn render_panel(s: &mut String, p: &Panel, xr: &Resolved, yr: &Resolved, r: Rect, show_x: bool, id: &str) {
    let mx = |v: f64| xr.frac(v).map(|f| r.x + f * r.w);
    let my = |v: f64| yr.frac(v).map(|f| r.y + r.h - f * r.h);
    let _ = writeln!(
        s,
        r#"<clipPath id="{id}"><rect x="{}" y="{}" width="{}" height="{}"/></clipPath>"#,
        px(r.x),
        px(r.y),
        px(r.w),
        px(r.h)
    );
    // bands
    for &(a, b) in &p.bands {
        if let (Some(xa), Some(xb)) = (mx(a), mx(b)) {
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
    // grid
    for (v, _) in &xr.ticks {
        if let Some(x) = mx(*v) {
            let _ = writeln!(
                s,
                r#"<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="{GRID}" stroke-width="1"/>"#,
                px(x),
                px(r.y),
                px(r.y + r.h)
            );
        }
    }
    for (v, _) in &yr.ticks {
        if let Some(y) = my(*v) {
            let _ = writeln!(
                s,
                r#"<line x1="{1}" y1="{0}" x2="{2}" y2="{0}" stroke="{GRID}" stroke-width="1"/>"#,
                px(y),
                px(r.x),
                px(r.x + r.w)
            );
        }
    }
    // reference lines
    for &v in &p.hlines {
        if let Some(y) = my(v) {
            let _ = writeln!(
                s,
                r##"<line x1="{1}" y1="{0}" x2="{2}" y2="{0}" stroke="#888" stroke-width="1"/>"##,
                px(y),
                px(r.x),
                px(r.x + r.w)
            );
        }
    }
    // series
    let _ = writeln!(s, r#"<g clip-path="url(#{id})">"#);
    let mut pix_points: Vec<(f64, f64)> = Vec::new();
    for (k, ser) in p.series.iter().enumerate() {
        let (color, dash) = series_look(k, ser);
        let m = ser.x.len().min(ser.y.len());
        let pts: Vec<Option<(f64, f64)>> = (0..m)
            .map(|i| match (mx(ser.x[i]), my(ser.y[i])) {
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
            let base = my(0.0).unwrap_or(r.y + r.h).clamp(r.y, r.y + r.h);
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
    // frame
    let _ = writeln!(
        s,
        r#"<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="{INK}" stroke-width="1"/>"#,
        px(r.x),
        px(r.y),
        px(r.w),
        px(r.h)
    );
    // ticks and labels
    for &v in &xr.minor {
        if let Some(x) = mx(v) {
            let _ = writeln!(
                s,
                r#"<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="{INK}" stroke-width="0.8"/>"#,
                px(x),
                px(r.y + r.h),
                px(r.y + r.h + 3.0)
            );
        }
    }
    for &v in &yr.minor {
        if let Some(y) = my(v) {
            let _ = writeln!(
                s,
                r#"<line x1="{1}" y1="{0}" x2="{2}" y2="{0}" stroke="{INK}" stroke-width="0.8"/>"#,
                px(y),
                px(r.x - 3.0),
                px(r.x)
            );
        }
    }
    for (v, label) in &xr.ticks {
        if let Some(x) = mx(*v) {
            let _ = writeln!(
                s,
                r#"<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="{INK}" stroke-width="1"/>"#,
                px(x),
                px(r.y + r.h),
                px(r.y + r.h + 5.0)
            );
            if show_x {
                text(s, x, r.y + r.h + 18.0, 11.0, "middle", "", label);
            }
        }
    }
    let mut max_tick_w: f64 = 0.0;
    for (v, label) in &yr.ticks {
        if let Some(y) = my(*v) {
            let _ = writeln!(
                s,
                r#"<line x1="{1}" y1="{0}" x2="{2}" y2="{0}" stroke="{INK}" stroke-width="1"/>"#,
                px(y),
                px(r.x - 5.0),
                px(r.x)
            );
            text(s, r.x - 8.0, y + 4.0, 11.0, "end", "", label);
            max_tick_w = max_tick_w.max(text_width(label, 11.0));
        }
    }
    if show_x && !xr.label.is_empty() {
        for (k, line) in xr.label.lines().enumerate() {
            let (size, extra) = label_style(k);
            let y = r.y + r.h + 40.0 + 15.0 * k as f64;
            text(s, r.x + r.w / 2.0, y, size, "middle", &extra, line);
        }
    }
    if !yr.label.is_empty() {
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
    // legend
    let entries = panel_entries(p);
    if entries.is_empty() || p.legend == LegendPos::Hidden {
        return;
    }
    let (lw, lh) = legend_size(&entries);
    if legend_outside(p, &entries) {
        legend_box(s, r.x + r.w + 14.0, r.y, &entries);
        return;
    }
    let m = 8.0;
    let corners = [
        (LegendPos::TopRight, r.x + r.w - lw - m, r.y + m),
        (LegendPos::TopLeft, r.x + m, r.y + m),
        (LegendPos::BottomRight, r.x + r.w - lw - m, r.y + r.h - lh - m),
        (LegendPos::BottomLeft, r.x + m, r.y + r.h - lh - m),
    ];
    let (_, lx, ly) = match p.legend {
        LegendPos::Auto => {
            // fewest covered points; sample line segments too so that lines are avoided
            let mut dense = pix_points.clone();
            for ser in &p.series {
                let m = ser.x.len().min(ser.y.len());
                for i in 1..m {
                    if let (Some(a), Some(b), Some(c), Some(d)) =
                        (mx(ser.x[i - 1]), my(ser.y[i - 1]), mx(ser.x[i]), my(ser.y[i]))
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

// ---------------------------------------------------------------------------------------------
// Profiles
// ---------------------------------------------------------------------------------------------

/// The abscissa of a profile: `x`, `y`, or distance along it, with its axis label.
fn profile_abscissa(p: &ProfileOut) -> (Vec<f64>, String) {
    let n = p.x.len().min(p.y.len());
    if n == 0 {
        return (Vec::new(), "x".into());
    }
    let span = |v: &[f64]| {
        v.iter().fold(f64::NEG_INFINITY, |m, &a| m.max(a)) - v.iter().fold(f64::INFINITY, |m, &a| m.min(a))
    };
    let (sx, sy) = (span(&p.x[..n]), span(&p.y[..n]));
    let scale = sx.abs().max(sy.abs()).max(1e-300);
    if sy <= 1e-12 * scale {
        (p.x[..n].to_vec(), format!("x   (along y = {})", format_number(p.y[0], 4)))
    } else if sx <= 1e-12 * scale {
        (p.y[..n].to_vec(), format!("y   (along x = {})", format_number(p.x[0], 4)))
    } else {
        let mut d = vec![0.0];
        for i in 1..n {
            let (dx, dy) = (p.x[i] - p.x[i - 1], p.y[i] - p.y[i - 1]);
            d.push(d[i - 1] + (dx * dx + dy * dy).sqrt());
        }
        (
            d,
            format!(
                "distance along the profile from ({}, {})",
                format_number(p.x[0], 4),
                format_number(p.y[0], 4)
            ),
        )
    }
}

/// Intervals of the abscissa where the profile is lifted off (same indicator as the contact
/// map, interpolated linearly between samples).
fn lift_off_bands(t: &[f64], p: &ProfileOut) -> Vec<(f64, f64)> {
    let n = t.len().min(p.reaction.len()).min(p.gap.len()).min(p.w.len());
    if n == 0 {
        return Vec::new();
    }
    let fin = |v: f64| if v.is_finite() { v } else { 0.0 };
    let (mut sr, mut sw, mut mr, mut mg) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for i in 0..n {
        let r = fin(p.reaction[i]).abs();
        if r > 0.0 {
            sr += r;
            sw += fin(p.w[i]).abs();
        }
        mr = mr.max(r);
        mg = mg.max(fin(p.gap[i]));
    }
    let k = if sr > 0.0 && sw > 0.0 {
        sr / sw
    } else if mr > 0.0 && mg > 0.0 {
        mr / mg
    } else {
        mr.max(1.0)
    };
    let s: Vec<f64> = (0..n).map(|i| fin(p.reaction[i]).abs() / k - fin(p.gap[i])).collect();
    let lifted = |v: f64| v < 0.0;
    let mut bands = Vec::new();
    let mut start: Option<f64> = if lifted(s[0]) { Some(t[0]) } else { None };
    for i in 1..n {
        let (a, b) = (s[i - 1], s[i]);
        if lifted(a) != lifted(b) {
            let f = a / (a - b);
            let tc = t[i - 1] + f * (t[i] - t[i - 1]);
            match start.take() {
                Some(t0) => bands.push((t0, tc)),
                None => start = Some(tc),
            }
        }
    }
    if let Some(t0) = start {
        bands.push((t0, t[n - 1]));
    }
    bands
}

fn profile_subtitle(p: &ProfileOut) -> String {
    let n = p.x.len().min(p.y.len());
    if n == 0 {
        return "no points".into();
    }
    format!(
        "from ({}, {}) to ({}, {}), {} points",
        format_number(p.x[0], 4),
        format_number(p.y[0], 4),
        format_number(p.x[n - 1], 4),
        format_number(p.y[n - 1], 4),
        n
    )
}

/// Deflection (top, axis inverted: positive down) and contact pressure (bottom) along one
/// profile, lifted stretches shaded. See the module docs.
pub fn profile_svg(name: &str, p: &ProfileOut) -> String {
    let (t, xlabel) = profile_abscissa(p);
    let bands = lift_off_bands(&t, p);
    let band_label = "lift-off".to_string();
    let upper = Panel {
        x: Axis::linear(&xlabel).tight(),
        y: Axis::linear("deflection w\npositive down ↓ (axis inverted)").inverted(),
        series: vec![Series::new("deflection w", &t, &p.w).color(PALETTE[0])],
        bands: bands.clone(),
        band_label: band_label.clone(),
        hlines: vec![0.0],
        legend: LegendPos::Auto,
    };
    let lower = Panel {
        x: Axis::linear(&xlabel).tight(),
        y: Axis::linear("contact pressure").with_zero(),
        series: std::iter::once(
            Series::new("reaction (compression)", &t, &p.reaction).color(PALETTE[1]).filled(),
        )
        .chain((p.reaction_mean.len() == t.len()).then(|| {
            Series::new("patch mean (post-processed)", &t, &p.reaction_mean).color(PALETTE[2]).dashed()
        }))
        .collect(),
        bands,
        band_label,
        hlines: vec![0.0],
        legend: LegendPos::Auto,
    };
    Figure {
        title: format!("Profile “{name}”: deflection and contact pressure"),
        subtitle: profile_subtitle(p),
        panel_height: 230.0,
        panels: vec![upper, lower],
        share_x: true,
        ..Figure::default()
    }
    .to_svg()
}

/// Bending moments `mx`, `my` and twisting moment `mxy` along one profile (sagging positive).
pub fn profile_moments_svg(name: &str, p: &ProfileOut) -> String {
    let (t, xlabel) = profile_abscissa(p);
    let bands = lift_off_bands(&t, p);
    let panel = Panel {
        x: Axis::linear(&xlabel).tight(),
        y: Axis::linear("moment per unit length"),
        series: vec![
            Series::new("mx", &t, &p.mx).color(PALETTE[0]),
            Series::new("my", &t, &p.my).color(PALETTE[1]),
            Series::new("mxy", &t, &p.mxy).color(PALETTE[2]).dashed(),
        ],
        bands,
        band_label: "lift-off".into(),
        hlines: vec![0.0],
        legend: LegendPos::Auto,
    };
    Figure {
        title: format!("Profile “{name}”: moments (sagging positive)"),
        subtitle: profile_subtitle(p),
        panels: vec![panel],
        ..Figure::default()
    }
    .to_svg()
}

// ---------------------------------------------------------------------------------------------
// Contact map
// ---------------------------------------------------------------------------------------------

const CONTACT_FILL: &str = "#a6cee3";
const CONTACT_EDGE: &str = "#1f4e79";
const LIFTED_FILL: &str = "#f4f4f4";
const TENSION_FILL: &str = "#fdae61";
const TENSION_EDGE: &str = "#d95f02";
const LOAD: &str = "#d62728";

/// Plan-view frame of a plate drawing: maps plate coordinates into a pixel rectangle.
struct Plan {
    r: Rect,
    hx: f64,
    hy: f64,
    k: f64,
}

impl Plan {
    fn x(&self, x: f64) -> f64 {
        self.r.x + (x + self.hx) * self.k
    }

    fn y(&self, y: f64) -> f64 {
        self.r.y + (self.hy - y) * self.k
    }

    fn path(&self, loops: &[Vec<[f64; 2]>]) -> String {
        let mut d = String::new();
        for l in loops {
            for (i, p) in l.iter().enumerate() {
                if !(p[0].is_finite() && p[1].is_finite()) {
                    continue;
                }
                let _ =
                    write!(d, "{}{} {}", if i == 0 { "M" } else { "L" }, px(self.x(p[0])), px(self.y(p[1])));
            }
            d.push('Z');
        }
        d
    }
}

/// The common part of the plan-view figures: heading, plate to scale with ticks and axis labels,
/// and room for a side block of size `side` (legend, notes) to the right of the plate, or below
/// it for plates more than twice as long as wide. Returns the document so far, the plan mapping
/// and the top-left corner of the side block.
fn plan_frame(
    title: &str,
    subtitle: &str,
    plate: (f64, f64),
    side: (f64, f64),
) -> (String, Plan, (f64, f64)) {
    let valid = |v: f64| v.is_finite() && v > 0.0;
    let lx = if valid(plate.0) { plate.0 } else { 1.0 };
    let ly = if valid(plate.1) { plate.1 } else { 1.0 };
    // elongated plates get the width, with the legend below them
    let below = lx / ly > 2.0;
    let (maxw, maxh) = if below { (700.0, 440.0) } else { (520.0, 440.0) };
    let k = (maxw / lx).min(maxh / ly);
    let (pw, ph) = (lx * k, ly * k);
    // the same tick spacing on both axes: one step for the longer side's count
    let long = pw.max(ph);
    let target = ((long / 55.0) as usize).clamp(2, 12);
    let step_axis = resolve_linear(&Axis::linear("").range(-lx.max(ly) / 2.0, lx.max(ly) / 2.0), &[], target);
    let step = step_axis.ticks.windows(2).map(|w| w[1].0 - w[0].0).next().unwrap_or(1.0);
    let ticks_for = |h: f64, label: &str| {
        let n = ((2.0 * h) / step).round().max(1.0) as usize;
        resolve_linear(&Axis::linear(label).range(-h, h), &[], n.max(1))
    };
    let mut xr = ticks_for(lx / 2.0, "x");
    let mut yr = ticks_for(ly / 2.0, "y");
    for r in [&mut xr, &mut yr] {
        if r.ticks.len() < 2 {
            *r = resolve_linear(&Axis::linear(&r.label).range(r.lo, r.hi), &[], 2);
        }
    }
    let tick_w = yr.ticks.iter().map(|t| text_width(&t.1, 11.0)).fold(0.0, f64::max);
    let left = tick_w + 40.0;
    let width0 =
        if below { (left + pw + 28.0).max(left + side.0 + 20.0) } else { left + pw + 28.0 + side.0 + 20.0 };
    let width = width0.max(480.0);
    let heading = Heading::new(title, subtitle, width);
    let top = heading.height() + 2.0;
    let (side_x, side_y) = if below { (left, top + ph + 62.0) } else { (left + pw + 28.0, top) };
    let height = (top + ph + 58.0).max(side_y + side.1 + 16.0);
    let mut s = String::new();
    svg_open(&mut s, width, height);
    let _ = writeln!(s, "<title>{}</title>", esc(title));
    heading.draw(&mut s, width / 2.0);
    let plan = Plan { r: Rect { x: left, y: top, w: pw, h: ph }, hx: lx / 2.0, hy: ly / 2.0, k };
    // ticks (outside the plate), labels
    for (v, label) in &xr.ticks {
        let x = plan.x(*v);
        let y0 = top + ph;
        let _ = writeln!(
            s,
            r#"<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="{INK}" stroke-width="1"/>"#,
            px(x),
            px(y0 + 4.0),
            px(y0 + 9.0)
        );
        text(&mut s, x, y0 + 22.0, 11.0, "middle", "", label);
    }
    for (v, label) in &yr.ticks {
        let y = plan.y(*v);
        let _ = writeln!(
            s,
            r#"<line x1="{1}" y1="{0}" x2="{2}" y2="{0}" stroke="{INK}" stroke-width="1"/>"#,
            px(y),
            px(left - 9.0),
            px(left - 4.0)
        );
        text(&mut s, left - 12.0, y + 4.0, 11.0, "end", "", label);
    }
    text(&mut s, left + pw / 2.0, top + ph + 44.0, 13.0, "middle", "", &xr.label);
    text(&mut s, left - tick_w - 22.0, top + ph / 2.0 + 4.0, 13.0, "middle", "", &yr.label);
    (s, plan, (side_x, side_y))
}

fn plate_outline(s: &mut String, plan: &Plan, fill: &str) {
    let _ = writeln!(
        s,
        r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{fill}" stroke="none"/>"#,
        px(plan.r.x),
        px(plan.r.y),
        px(plan.r.w),
        px(plan.r.h)
    );
}

fn plate_border(s: &mut String, plan: &Plan) {
    let _ = writeln!(
        s,
        r#"<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="{INK}" stroke-width="1.5"/>"#,
        px(plan.r.x),
        px(plan.r.y),
        px(plan.r.w),
        px(plan.r.h)
    );
}

fn load_marker(s: &mut String, x: f64, y: f64) {
    let _ = writeln!(
        s,
        r#"<circle cx="{0}" cy="{1}" r="5.5" fill="{LOAD}" stroke="white" stroke-width="1.2"/><path d="M{2} {1}H{3}M{0} {4}V{5}" stroke="white" stroke-width="1.2"/>"#,
        px(x),
        px(y),
        px(x - 3.2),
        px(x + 3.2),
        px(y - 3.2),
        px(y + 3.2)
    );
}

/// The contact map of a run: plate to scale, contact region filled, boundary stroked, load
/// points marked, legend and contact fraction. Drawn from `r.grid` when it is valid (region and
/// fraction from [`super::contour`]), else from `r.summary.contact_boundary` and
/// `r.summary.contact_fraction`. The plate is `r.plate`, or the grid's extent when `r.plate` is
/// not set; it is assumed centred on the origin.
pub fn contact_map_svg(r: &RunResult) -> String {
    let grid_ok = r.grid.check().is_ok();
    let (fill_loops, stroke_loops, area, fraction) = if grid_ok {
        let (a, f) = contact_area(&r.grid);
        (contact_fill_loops(&r.grid), contact_boundary(&r.grid), a, f)
    } else {
        (
            r.summary.contact_boundary.clone(),
            r.summary.contact_boundary.clone(),
            r.summary.contact_area,
            r.summary.contact_fraction,
        )
    };
    // the tension zone of a bilateral foundation (drawn over the contact region)
    let bilateral = r.model.contact == "bilateral" && r.model.contact_nodes > 0;
    let (tension_loops, tension_fraction) = if !bilateral {
        (Vec::new(), 0.0)
    } else if grid_ok {
        (tension_fill_loops(&r.grid), tension_area(&r.grid).1)
    } else {
        (Vec::new(), r.summary.tension_fraction)
    };
    // the plate size, or the grid's extent when the result has none
    let valid = |v: f64| v.is_finite() && v > 0.0;
    let plate = if valid(r.plate.0) && valid(r.plate.1) {
        r.plate
    } else if grid_ok {
        let g = &r.grid;
        (g.xs[g.nx() - 1] - g.xs[0], g.ys[g.ny() - 1] - g.ys[0])
    } else {
        (1.0, 1.0)
    };
    let subtitle = format!(
        "Contact map · {} plate {} × {}, {} foundation, {} contact",
        r.model.theory,
        format_number(plate.0, 4),
        format_number(plate.1, 4),
        r.model.foundation,
        r.model.contact
    );
    let mut entries = vec![
        Entry::Swatch { name: "contact".into(), fill: CONTACT_FILL.into(), stroke: CONTACT_EDGE.into() },
        Entry::Swatch { name: "lift-off".into(), fill: LIFTED_FILL.into(), stroke: "#bbb".into() },
        Entry::Series {
            name: "contact boundary".into(),
            color: CONTACT_EDGE.into(),
            line: true,
            dash: false,
            mark: Mark::None,
            fill: false,
        },
    ];
    if bilateral {
        entries.insert(
            1,
            Entry::Swatch {
                name: "tension (r < 0)".into(),
                fill: TENSION_FILL.into(),
                stroke: TENSION_EDGE.into(),
            },
        );
    }
    if !r.load_points.is_empty() {
        entries.push(Entry::Swatch { name: "load point".into(), fill: "none".into(), stroke: "none".into() });
    }
    let (lw, lh) = legend_size(&entries);
    let mut stats = vec![
        format!("contact fraction  {:.1} %", 100.0 * fraction),
        format!("contact area  {}", format_number(area, 4)),
        format!("{} boundary curve{}", stroke_loops.len(), if stroke_loops.len() == 1 { "" } else { "s" }),
    ];
    if bilateral {
        stats.push(format!("tension fraction  {:.1} %", 100.0 * tension_fraction));
        stats.push(format!("min reaction  {}", format_number(r.summary.min_reaction, 4)));
    }
    let stats_w = stats.iter().map(|t| text_width(t, 12.0)).fold(0.0, f64::max);
    let side = (lw.max(stats_w), lh + 18.0 * stats.len() as f64 + 16.0);
    let (mut s, plan, (lx, top)) = plan_frame(&r.title, &subtitle, plate, side);
    let clip = format!("{}-plate", id_prefix(&r.title));
    let _ = writeln!(
        s,
        r#"<clipPath id="{clip}"><rect x="{}" y="{}" width="{}" height="{}"/></clipPath>"#,
        px(plan.r.x - 1.0),
        px(plan.r.y - 1.0),
        px(plan.r.w + 2.0),
        px(plan.r.h + 2.0)
    );
    plate_outline(&mut s, &plan, LIFTED_FILL);
    let _ = writeln!(s, r#"<g clip-path="url(#{clip})">"#);
    if !fill_loops.is_empty() {
        let _ = writeln!(
            s,
            r#"<path d="{}" fill="{CONTACT_FILL}" fill-rule="nonzero" stroke="none"/>"#,
            plan.path(&fill_loops)
        );
    }
    if !tension_loops.is_empty() {
        let _ = writeln!(
            s,
            r#"<path d="{}" fill="{TENSION_FILL}" fill-rule="nonzero" stroke="{TENSION_EDGE}" stroke-width="1.2" stroke-linejoin="round"/>"#,
            plan.path(&tension_loops)
        );
    }
    // faint element grid
    if grid_ok && r.grid.nx() <= 121 && r.grid.ny() <= 121 {
        let mut d = String::new();
        for &x in &r.grid.xs[1..r.grid.nx() - 1] {
            let _ = write!(d, "M{} {}V{}", px(plan.x(x)), px(plan.r.y), px(plan.r.y + plan.r.h));
        }
        for &y in &r.grid.ys[1..r.grid.ny() - 1] {
            let _ = write!(d, "M{} {}H{}", px(plan.r.x), px(plan.y(y)), px(plan.r.x + plan.r.w));
        }
        let _ = writeln!(
            s,
            r#"<path d="{d}" stroke="black" stroke-opacity="0.07" stroke-width="0.7" fill="none"/>"#
        );
    }
    if !stroke_loops.is_empty() {
        let _ = writeln!(
            s,
            r#"<path d="{}" fill="none" stroke="{CONTACT_EDGE}" stroke-width="2" stroke-linejoin="round"/>"#,
            plan.path(&stroke_loops)
        );
    }
    s.push_str("</g>\n");
    plate_border(&mut s, &plan);
    for p in &r.load_points {
        if p[0].is_finite() && p[1].is_finite() {
            load_marker(&mut s, plan.x(p[0]), plan.y(p[1]));
        }
    }
    // legend at the right of the plate
    legend_box(&mut s, lx, top, &entries);
    if !r.load_points.is_empty() {
        let k = entries.len() - 1;
        load_marker(&mut s, lx + 23.0, top + 14.0 + 18.0 * k as f64);
    }
    for (k, t) in stats.iter().enumerate() {
        text(&mut s, lx + 2.0, top + lh + 24.0 + 18.0 * k as f64, 12.0, "start", "", t);
    }
    s.push_str("</svg>\n");
    s
}

/// Several sets of contact boundary curves on one plate outline, one colour per set, with a
/// legend (e.g. the boundaries for several load positions, the paper's Fig. 12). Load points,
/// if any, are marked.
pub fn contact_curves_svg(
    title: &str,
    plate: (f64, f64),
    sets: &[(String, Vec<Vec<[f64; 2]>>)],
    load_points: &[[f64; 2]],
) -> String {
    let mut entries: Vec<Entry> = sets
        .iter()
        .enumerate()
        .map(|(k, (name, _))| Entry::Series {
            name: name.clone(),
            color: PALETTE[k % PALETTE.len()].into(),
            line: true,
            dash: k >= PALETTE.len(),
            mark: Mark::None,
            fill: false,
        })
        .collect();
    if !load_points.is_empty() {
        entries.push(Entry::Swatch { name: "load point".into(), fill: "none".into(), stroke: "none".into() });
    }
    let (mut s, plan, (lx, top)) = plan_frame(title, "", plate, legend_size(&entries));
    let clip = format!("{}-plate", id_prefix(title));
    let _ = writeln!(
        s,
        r#"<clipPath id="{clip}"><rect x="{}" y="{}" width="{}" height="{}"/></clipPath>"#,
        px(plan.r.x - 1.0),
        px(plan.r.y - 1.0),
        px(plan.r.w + 2.0),
        px(plan.r.h + 2.0)
    );
    plate_outline(&mut s, &plan, "white");
    let _ = writeln!(s, r#"<g clip-path="url(#{clip})">"#);
    for (k, (_, loops)) in sets.iter().enumerate() {
        let da = if k >= PALETTE.len() { r#" stroke-dasharray="6 3""# } else { "" };
        let _ = writeln!(
            s,
            r#"<path d="{}" fill="none" stroke="{}" stroke-width="2" stroke-linejoin="round"{da}/>"#,
            plan.path(loops),
            PALETTE[k % PALETTE.len()]
        );
    }
    s.push_str("</g>\n");
    plate_border(&mut s, &plan);
    for p in load_points {
        if p[0].is_finite() && p[1].is_finite() {
            load_marker(&mut s, plan.x(p[0]), plan.y(p[1]));
        }
    }
    if !entries.is_empty() {
        legend_box(&mut s, lx, top, &entries);
        if !load_points.is_empty() {
            let k = entries.len() - 1;
            load_marker(&mut s, lx + 23.0, top + 14.0 + 18.0 * k as f64);
        }
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::sample::synthetic_result;

    /// Well-formedness check without an XML crate: balanced tags, no raw `&`/`<` in text.
    fn assert_well_formed(svg: &str) {
        assert!(svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
        assert!(svg.trim_end().ends_with("</svg>"));
        let mut stack: Vec<String> = Vec::new();
        let mut rest = svg;
        while let Some(i) = rest.find('<') {
            let text = &rest[..i];
            for (k, _) in text.match_indices('&') {
                let ent = &text[k..];
                assert!(
                    ["&amp;", "&lt;", "&gt;", "&quot;", "&#39;"].iter().any(|e| ent.starts_with(e)),
                    "raw & in text"
                );
            }
            let j = rest[i..].find('>').expect("unclosed tag") + i;
            let tag = &rest[i + 1..j];
            assert!(!tag.contains('<'), "'<' inside a tag: {tag}");
            if let Some(name) = tag.strip_prefix('/') {
                assert_eq!(stack.pop().as_deref(), Some(name), "mismatched </{name}>");
            } else if !tag.ends_with('/') {
                let name = tag.split_whitespace().next().unwrap().to_string();
                stack.push(name);
            }
            rest = &rest[j + 1..];
        }
        assert!(stack.is_empty(), "unclosed: {stack:?}");
        assert!(!svg.contains("NaN\"") && !svg.contains("inf\""), "non-finite coordinate");
    }

    #[test]
    fn nice_ticks_and_labels() {
        let r = resolve_linear(&Axis::linear("x").range(-0.6, 0.6), &[], 6);
        let labels: Vec<&str> = r.ticks.iter().map(|t| t.1.as_str()).collect();
        assert_eq!(labels, ["−0.6", "−0.4", "−0.2", "0.0", "0.2", "0.4", "0.6"]);
        let r = resolve_linear(&Axis::linear("w"), &[-6e-4, 1.8e-3], 6);
        assert!(r.label.contains("×10⁻³"), "{}", r.label);
        assert!(r.ticks.iter().any(|t| t.0 == 0.0 && t.1.trim_end_matches(['0', '.']).is_empty()));
        assert!(r.ticks.iter().any(|t| t.1 == "1.5" || t.1 == "1.0"));
        let r = resolve_linear(&Axis::linear("big"), &[0.0, 2.5e6], 6);
        assert!(r.label.contains("×10⁶"));
        let r = resolve_linear(&Axis::linear("flat"), &[3.0, 3.0], 6);
        assert!(r.lo < 3.0 && r.hi > 3.0 && r.ticks.len() >= 2);
    }

    #[test]
    fn log_ticks() {
        let r = resolve_log(&Axis::log("e"), &[1e-8, 1e-2]);
        let labels: Vec<&str> = r.ticks.iter().map(|t| t.1.as_str()).collect();
        assert!(labels.contains(&"10⁻⁸") && labels.contains(&"10⁻²"), "{labels:?}");
        assert!(!r.minor.is_empty());
        let r = resolve_log(&Axis::log("n"), &[10.0, 80.0]);
        let labels: Vec<&str> = r.ticks.iter().map(|t| t.1.as_str()).collect();
        assert!(labels.contains(&"20") && labels.contains(&"50"), "{labels:?}");
        let r = resolve_log(&Axis::log("short"), &[1.1, 1.3]);
        assert!(r.ticks.len() >= 2);
    }

    #[test]
    fn titles_wrap_to_two_lines() {
        assert_eq!(wrap("a bb ccc", 4, 2), ["a bb", "ccc"]);
        assert_eq!(wrap("one two three four", 7, 2), ["one two", "three…"]);
        assert_eq!(wrap("", 10, 2), Vec::<String>::new());
        assert_eq!(wrap("averyveryverylongword", 6, 2), ["avery…"]);
    }

    #[test]
    fn number_formatting() {
        assert_eq!(format_number(0.0, 3), "0");
        assert_eq!(format_number(0.31361, 3), "0.314");
        assert_eq!(format_number(-12.0, 3), "−12");
        assert_eq!(format_number(1.5e-5, 3), "1.5×10⁻⁵");
        assert_eq!(format_number(9.9999e7, 3), "1×10⁸");
        assert_eq!(format_number(f64::NAN, 3), "NaN");
        assert_eq!(superscript(-12), "⁻¹²");
    }

    #[test]
    fn line_plot_is_well_formed_with_odd_data() {
        let svg = line_plot(
            "Error <vs> time & size",
            Axis::log("time [s]"),
            Axis::log("error"),
            vec![
                Series::new("a & b", &[1e-3, 1e-2, 0.0, 1.0], &[1e-6, f64::NAN, 1e-3, 1e-1])
                    .marker(Mark::Square),
                Series::new("", &[], &[]),
                Series::new("c", &[1.0], &[2.0]).points_only(),
            ],
        );
        assert_well_formed(&svg);
        assert!(svg.contains("Error &lt;vs&gt; time &amp; size"));
        assert!(svg.contains("a &amp; b"));
        let empty = line_plot("", Axis::linear(""), Axis::linear(""), vec![]);
        assert_well_formed(&empty);
    }

    #[test]
    fn profile_figures() {
        let r = synthetic_result();
        for (name, p) in &r.profiles {
            let svg = profile_svg(name, p);
            assert_well_formed(&svg);
            assert!(svg.contains("positive down"));
            assert!(svg.contains("lift-off"));
            assert_well_formed(&profile_moments_svg(name, p));
        }
        let x = &r.profiles["x-axis"];
        let (t, label) = profile_abscissa(x);
        assert_eq!(t, x.x);
        assert!(label.starts_with('x'));
        let (_, label) = profile_abscissa(&r.profiles["y-axis"]);
        assert!(label.starts_with('y'));
        let (t, label) = profile_abscissa(&r.profiles["diagonal"]);
        assert!(label.starts_with("distance"));
        assert!((t[t.len() - 1] - (1.2f64.powi(2) + 1.0).sqrt()).abs() < 1e-12);
        // two lifted stretches at both ends of the x axis
        let bands = lift_off_bands(&x.x, x);
        assert_eq!(bands.len(), 2);
        assert_eq!(bands[0].0, -0.6);
        assert_eq!(bands[1].1, 0.6);
        assert_well_formed(&profile_svg("empty", &ProfileOut::default()));
    }

    #[test]
    fn contact_map_and_curves() {
        let r = synthetic_result();
        let svg = contact_map_svg(&r);
        assert_well_formed(&svg);
        assert!(svg.contains("contact fraction"));
        assert!(svg.contains(&format!("{:.1} %", 100.0 * r.summary.contact_fraction)));
        let mut broken = r.clone();
        broken.grid = Default::default();
        assert_well_formed(&contact_map_svg(&broken));
        assert!(!svg.contains(TENSION_FILL), "no tension zone on a tensionless map");
        // a bilateral result with a tension zone: drawn and counted
        let mut b = r.clone();
        b.model.contact = "bilateral".into();
        b.grid.bilateral = true;
        b.grid.winkler = true;
        b.summary.min_reaction = -0.5;
        let svg_b = contact_map_svg(&b);
        assert_well_formed(&svg_b);
        let (_, tf) = crate::report::contour::tension_area(&b.grid);
        assert!(tf > 0.0, "the synthetic plate lifts somewhere: tension there when bilateral");
        assert!(
            svg_b.contains(TENSION_FILL) && svg_b.contains(&format!("tension fraction  {:.1} %", 100.0 * tf))
        );
        let sets =
            vec![("xp = 0".to_string(), r.summary.contact_boundary.clone()), ("none".to_string(), vec![])];
        assert_well_formed(&contact_curves_svg("Fig. 12", r.plate, &sets, &r.load_points));
    }
}
