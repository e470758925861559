//! Axis resolution: "nice" ticks (1, 2, 5 × 10ᵏ) on linear axes, decades on log axes, and the
//! common factor of the tick labels.

use super::*;

/// An axis ready to draw.
#[derive(Debug, Clone)]
pub(super) struct Resolved {
    pub(super) scale: Scale,
    pub(super) inverted: bool,
    pub(super) lo: f64,
    pub(super) hi: f64,
    /// labelled ticks
    pub(super) ticks: Vec<(f64, String)>,
    /// unlabelled minor ticks (log axes)
    pub(super) minor: Vec<f64>,
    /// axis label with the common factor, if any
    pub(super) label: String,
}

impl Resolved {
    /// Fraction 0..1 along the axis, `None` when the value cannot be placed.
    pub(super) fn frac(&self, v: f64) -> Option<f64> {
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

pub(super) fn nice_step(span: f64, target: usize) -> f64 {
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

pub(super) fn resolve(axis: &Axis, data: &[f64], target: usize) -> Resolved {
    match axis.scale {
        Scale::Linear => resolve_linear(axis, data, target),
        Scale::Log => resolve_log(axis, data),
    }
}

pub(super) fn resolve_linear(axis: &Axis, data: &[f64], target: usize) -> Resolved {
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

pub(super) fn log_label(v: f64, plain: bool) -> String {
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

pub(super) fn resolve_log(axis: &Axis, data: &[f64]) -> Resolved {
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
