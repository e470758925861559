//! The profile figures of a run: deflection and pressure ([`profile_svg`]) and moments
//! ([`profile_moments_svg`]) along a line, lifted stretches shaded.

use super::*;
use crate::post::contact::{contact_indicator, indicator_at};
use crate::scene::Units;

/// The abscissa of a profile: `x`, `y`, or distance along it, with its axis label.
pub(super) fn profile_abscissa(p: &ProfileOut) -> (Vec<f64>, String) {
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

/// Intervals of the abscissa `t` where the profile is lifted off: where the contact indicator of
/// the contact map ([`crate::post::contact::contact_indicator`] of `grid`, interpolated at the
/// samples by [`crate::post::contact::indicator_at`]) is negative, with the crossings
/// interpolated linearly between samples. Empty for a grid that fails [`VertexGrid::check`].
pub(super) fn lift_off_bands(t: &[f64], p: &ProfileOut, grid: &VertexGrid) -> Vec<(f64, f64)> {
    let n = t.len().min(p.x.len()).min(p.y.len());
    if n == 0 {
        return Vec::new();
    }
    let indicator = contact_indicator(grid);
    let s: Vec<f64> = (0..n).map(|i| indicator_at(grid, &indicator, p.x[i], p.y[i])).collect();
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

pub(super) fn profile_subtitle(p: &ProfileOut) -> String {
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
/// profile, lifted stretches shaded (the contact indicator of `grid`, the run's vertex grid). See
/// the module docs.
pub fn profile_svg(name: &str, p: &ProfileOut, grid: &VertexGrid) -> String {
    profile_svg_in(name, p, grid, &Units::default())
}

/// The abscissa label of a profile with the length unit after its first word (`x [m]   (along
/// y = 0)`, `distance [m] along the profile from …`).
fn abscissa_label(label: &str, units: &Units) -> String {
    let unit = units.of("length");
    if unit.is_empty() {
        return label.to_string();
    }
    match label.split_once(' ') {
        Some((first, rest)) => format!("{first} [{unit}] {rest}"),
        None => format!("{label} [{unit}]"),
    }
}

/// The y axis of every plot of the deflection `w` along a line: "down is down" (`w` is
/// positive toward the foundation, the axis is inverted, and its label says so).
pub fn deflection_axis(units: &Units) -> Axis {
    Axis::linear(&format!("{}\npositive down ↓ (axis inverted)", units.label("deflection w", "length")))
        .inverted()
}

/// [`profile_svg`] with the axes labelled in `units`.
pub fn profile_svg_in(name: &str, p: &ProfileOut, grid: &VertexGrid, units: &Units) -> String {
    let (t, xlabel) = profile_abscissa(p);
    let xlabel = abscissa_label(&xlabel, units);
    let bands = lift_off_bands(&t, p, grid);
    let band_label = "lift-off".to_string();
    let upper = Panel {
        x: Axis::linear(&xlabel).tight(),
        y: deflection_axis(units),
        series: vec![Series::new("deflection w", &t, &p.w).color(PALETTE[0])],
        bands: bands.clone(),
        band_label: band_label.clone(),
        hlines: vec![0.0],
        legend: LegendPos::Auto,
    };
    let lower = Panel {
        x: Axis::linear(&xlabel).tight(),
        y: Axis::linear(&units.label("contact pressure", "pressure")).with_zero(),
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
pub fn profile_moments_svg(name: &str, p: &ProfileOut, grid: &VertexGrid) -> String {
    profile_moments_svg_in(name, p, grid, &Units::default())
}

/// [`profile_moments_svg`] with the axes labelled in `units`.
pub fn profile_moments_svg_in(name: &str, p: &ProfileOut, grid: &VertexGrid, units: &Units) -> String {
    let (t, xlabel) = profile_abscissa(p);
    let xlabel = abscissa_label(&xlabel, units);
    let bands = lift_off_bands(&t, p, grid);
    let panel = Panel {
        x: Axis::linear(&xlabel).tight(),
        y: Axis::linear(&units.label("moment per unit length", "moment")),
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
