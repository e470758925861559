//! Text in figures: escaping, width estimates, ellipsis and the number formats of tick labels
//! ([`format_number`]).

pub(super) const FONT: &str = "DejaVu Sans, Helvetica, Arial, sans-serif";
pub(super) const INK: &str = "#222";
pub(super) const GRID: &str = "#e6e6e6";
pub(super) const MUTED: &str = "#666";
/// fill of shaded x intervals (lift-off)
pub(super) const BAND: &str = "#ececec";

/// Escapes text for SVG character data and attribute values.
pub(super) fn esc(s: &str) -> String {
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
pub(super) fn text_width(s: &str, size: f64) -> f64 {
    s.chars().count() as f64 * size * 0.6
}

/// Cuts a string to at most `max` characters, ending it with "…" when cut.
pub(super) fn ellipsize(s: &str, max: usize) -> String {
    crate::truncate::fit(s, max)
}

/// Pixel coordinate, two decimals.
pub(super) fn px(v: f64) -> String {
    let r = (v * 100.0).round() / 100.0;
    if r == r.trunc() {
        format!("{}", r as i64)
    } else {
        format!("{r}")
    }
}

/// One `<line>` from `a` to `b` (pixels) with `stroke` and `stroke-width`; `extra` is appended to
/// the attributes as written (e.g. `r#" stroke-dasharray="6 3""#`, or "").
pub(super) fn draw_line(s: &mut String, a: (f64, f64), b: (f64, f64), color: &str, width: f64, extra: &str) {
    use std::fmt::Write;
    let _ = writeln!(
        s,
        r#"<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="{color}" stroke-width="{width}"{extra}/>"#,
        px(a.0),
        px(a.1),
        px(b.0),
        px(b.1)
    );
}

/// `n` in superscript digits (`10⁻³`'s exponent), with a superscript minus.
pub fn superscript(n: i32) -> String {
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
pub(super) fn minus(s: String) -> String {
    match s.strip_prefix('-') {
        Some(rest) => format!("−{rest}"),
        None => s,
    }
}

/// Smallest number of decimals that represents `step` (≤ 9).
pub(super) fn decimals_for(step: f64) -> usize {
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
