//! One field along a profile for several results (combinations, sweep points) overlaid
//! against the arc length from the profile's start.

use super::csv::arc_length;
use super::svg::{line_plot, Axis, Series};
use super::ProfileOut;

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

/// The SVG of `field` along each `(legend, profile)` curve, titled `title`.
pub fn profile_overlay(title: &str, field: &str, curves: &[(String, &ProfileOut)]) -> String {
    let series = curves
        .iter()
        .map(|(label, p)| Series::new(label, &arc_length(&p.x, &p.y), profile_field(p, field)))
        .collect();
    line_plot(title, Axis::linear("arc length from the start"), Axis::linear(field), series)
}
