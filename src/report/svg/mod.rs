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
//!   contact pressure below, with the lifted stretches of the profile shaded in both (where the
//!   contact indicator of [`crate::post::contact`], the contact map's, is negative). The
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

use super::{ProfileOut, RunResult, VertexGrid};
use crate::post::contact::tension_indicator;
use crate::post::contour::{
    contact_area, contact_boundary, contact_region, plate_boundary, positive_region_boundary_on, tension_area,
};
use std::fmt::Write;

mod figure;
pub use figure::*;
mod format;
pub use format::*;
mod check;
pub use check::{check_tree, check_well_formed};
mod axes;
use axes::*;
mod render;
use render::*;
mod panel;
use panel::*;
mod legend;
use legend::*;
mod profiles;
pub use profiles::*;
mod contact_map;
pub use contact_map::*;
mod applied;
use applied::*;
mod colour_bar;
use colour_bar::*;
mod field_map;
pub use field_map::*;

// ---------------------------------------------------------------------------------------------
// Public plot description
// ---------------------------------------------------------------------------------------------

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::sample::synthetic_result;

    fn assert_well_formed(svg: &str) {
        if let Err(e) = check_well_formed(svg) {
            panic!("{e}");
        }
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
            let svg = profile_svg(name, p, &r.grid);
            assert_well_formed(&svg);
            assert!(svg.contains("positive down"));
            assert!(svg.contains("lift-off"));
            assert_well_formed(&profile_moments_svg(name, p, &r.grid));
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
        let bands = lift_off_bands(&x.x, x, &r.grid);
        assert_eq!(bands.len(), 2);
        assert_eq!(bands[0].0, -0.6);
        assert_eq!(bands[1].1, 0.6);
        assert_well_formed(&profile_svg("empty", &ProfileOut::default(), &VertexGrid::default()));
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
        let (_, tf) = crate::post::contour::tension_area(&b.grid);
        assert!(tf > 0.0, "the synthetic plate lifts somewhere: tension there when bilateral");
        assert!(
            svg_b.contains(TENSION_FILL) && svg_b.contains(&format!("tension fraction  {:.1} %", 100.0 * tf))
        );
        let sets =
            vec![("xp = 0".to_string(), r.summary.contact_boundary.clone()), ("none".to_string(), vec![])];
        assert_well_formed(&contact_curves_svg("Fig. 12", &r, &sets, &r.load_points));
    }
}
