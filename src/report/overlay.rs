//! One field along a profile for several results (combinations, sweep points) overlaid
//! against the arc length from the profile's start.

use super::csv::{arc_length, column_quantity};
use super::svg::{line_plot, Axis, Series};
use super::ProfileOut;
use crate::scene::Units;

/// The profile's values of `field`: `w`, `reaction`, `gap`, `mx`, `my` or (any other name)
/// `mxy`.
pub fn profile_field<'a>(p: &'a ProfileOut, field: &str) -> &'a [f64] {
    match field {
        "w" => &p.w,
        "reaction" => &p.reaction,
        "gap" => &p.gap,
        "mx" => &p.mx,
        "my" => &p.my,
        _ => &p.mxy,
    }
}

/// The SVG of `field` along each `(legend, profile)` curve, titled `title`, the axes labelled in
/// `units`. The deflection `w` is drawn as in the profile figures of one run
/// ([`super::svg::profile_svg`]): positive down, on an inverted axis that says so.
pub fn profile_overlay(title: &str, field: &str, curves: &[(String, &ProfileOut)], units: &Units) -> String {
    let series = curves
        .iter()
        .map(|(label, p)| Series::new(label, &arc_length(&p.x, &p.y), profile_field(p, field)))
        .collect();
    let x = Axis::linear(&units.label("arc length from the start", "length"));
    let y = if field == "w" {
        super::svg::deflection_axis(units)
    } else {
        Axis::linear(&units.label(field, column_quantity(field)))
    };
    line_plot(title, x, y, series)
}
