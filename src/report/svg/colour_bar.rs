//! Colour scales of the plan maps and their colour bar.
//!
//! * sequential ([`ColourScale::Sequential`], a field of one sign, give or take 1 %): the perceptually uniform
//!   *viridis* ramp, low = dark blue-violet, high = yellow;
//! * diverging ([`ColourScale::Diverging`], a field that changes sign, the smaller side above 1 %
//!   of the larger): blue (negative) – white (0) –
//!   red (positive), on the symmetric range `[−a, a]`, `a = max |v|`, so that white is zero.
//!
//! Both interpolate linearly in sRGB between anchor colours.
//!
//! **Clipping** ([`ColourScale::robust`]). A singular field — the contact pressure of a plate
//! on a half-space at its corners, a moment under a point load — has a few vertices far above
//! the rest; a scale spanning them paints the rest of the plate one colour. So the scale spans
//! the 5th to 95th percentile of the vertex values when the values beyond one of them span more
//! than those between (an outlying tail; a smooth peak, such as the deflection under a point
//! load, spans about half as much and is not clipped), and the colour bar says so: a
//! triangle beyond the clipped end in its colour, labelled `≥ limit (clipped; max value)` (or
//! `≤ … min …`), the true extreme stated. Values beyond the limit get the end colour. A tail
//! thicker than 5 % (the pressure along a half-space plate's whole edge) that still crowds more
//! than half of the values into the scale's lowest tenth lowers the upper limit further, to the
//! highest of the 90th, 85th, … 50th percentiles at which it no longer does.

use super::*;

const VIRIDIS: [[u8; 3]; 9] = [
    [68, 1, 84],
    [71, 44, 122],
    [59, 81, 139],
    [44, 113, 142],
    [33, 144, 141],
    [39, 173, 129],
    [92, 200, 99],
    [170, 220, 50],
    [253, 231, 37],
];
const BLUE_WHITE_RED: [[u8; 3]; 7] = [
    [33, 102, 172],
    [103, 169, 207],
    [209, 229, 240],
    [247, 247, 247],
    [253, 219, 199],
    [239, 138, 98],
    [178, 24, 43],
];

/// What a [`ColourScale::robust`] scale leaves out: the true largest (smallest) value when
/// values above (below) the scale's range were clipped to its end colour.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct Clip {
    pub(super) above: Option<f64>,
    pub(super) below: Option<f64>,
}

/// Height of the mark of a clipped end (its triangle and gap), px.
const CLIP_MARK: f64 = 16.0;

/// The label of a clipped end: `≥ 3.2 (clipped; max 41.7)`.
fn clip_label(limit: f64, extreme: f64, above: bool) -> String {
    let (op, what) = if above { ("≥", "max") } else { ("≤", "min") };
    format!("{op} {} (clipped; {what} {})", format_number(limit, 3), format_number(extreme, 4))
}

/// The colour scale of a map and its value range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum ColourScale {
    Sequential { lo: f64, hi: f64 },
    Diverging { a: f64 },
}

impl ColourScale {
    /// The scale for finite values `v`: diverging when they change sign, else sequential
    /// (a constant field gets a small range around its value).
    pub(super) fn for_values(v: &[f64]) -> ColourScale {
        let (lo, hi) = v
            .iter()
            .filter(|x| x.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
        if !(lo.is_finite() && hi.is_finite()) {
            return ColourScale::Sequential { lo: 0.0, hi: 1.0 };
        }
        // diverging when both signs matter: the smaller side above 1 % of the larger (a field
        // of one sign with round-off of the other stays sequential)
        if lo < 0.0 && hi > 0.0 && lo.abs().min(hi) > 0.01 * lo.abs().max(hi) {
            return ColourScale::Diverging { a: lo.abs().max(hi) };
        }
        if hi - lo <= 1e-12 * hi.abs().max(lo.abs()).max(f64::MIN_POSITIVE) {
            let d = if hi == 0.0 { 1.0 } else { 0.05 * hi.abs() };
            return ColourScale::Sequential { lo: lo - d, hi: hi + d };
        }
        ColourScale::Sequential { lo, hi }
    }

    /// The scale for `v` with outlying tails clipped (see the module docs), and what was
    /// clipped. Fewer than 50 finite values are never clipped (5 % of them, 2 vertices, is not a
    /// tail).
    pub(super) fn robust(v: &[f64]) -> (ColourScale, Clip) {
        let exact = ColourScale::for_values(v);
        let mut f: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
        if f.len() < 50 {
            return (exact, Clip::default());
        }
        f.sort_by(f64::total_cmp);
        let q = |p: f64| f[((f.len() - 1) as f64 * p).round() as usize];
        let (lo, hi) = (f[0], f[f.len() - 1]);
        // a tail is outlying when it spans more than the 90 % of the values between
        let tail = |beyond: f64, body: f64| beyond > body && body > 0.0;
        match exact {
            ColourScale::Diverging { a } => {
                let mut m: Vec<f64> = f.iter().map(|x| x.abs()).collect();
                m.sort_by(f64::total_cmp);
                let qa = m[((m.len() - 1) as f64 * 0.95).round() as usize];
                if !tail(a - qa, qa) {
                    return (exact, Clip::default());
                }
                let clip = Clip { above: (hi > qa).then_some(hi), below: (lo < -qa).then_some(lo) };
                (ColourScale::Diverging { a: qa }, clip)
            }
            ColourScale::Sequential { .. } => {
                let (qlo, qhi) = (q(0.05), q(0.95));
                let (mut top, bottom) = (tail(hi - qhi, qhi - qlo), tail(qlo - lo, qhi - qlo));
                let low = if bottom { qlo } else { lo };
                let mut high = if top { qhi } else { hi };
                // a tail thicker than 5 % (a half-space's whole edge, not only its corners)
                // still crowds the body into the scale's lowest tenth: lower the upper limit to
                // the highest quantile, no lower than the median, at which at most half of the
                // values lie in the lowest tenth
                let crowded = |hi: f64| {
                    let tenth = low + 0.1 * (hi - low);
                    f.iter().filter(|&&x| x < tenth).count() * 2 > f.len()
                };
                if crowded(high) {
                    if let Some(h) =
                        (10..=18).rev().map(|k| q(k as f64 * 0.05)).find(|&h| h > low && !crowded(h))
                    {
                        high = h;
                        top = true;
                    }
                }
                if !(top || bottom) {
                    return (exact, Clip::default());
                }
                let clip = Clip { above: top.then_some(hi), below: bottom.then_some(lo) };
                (ColourScale::for_values(&[low, high]), clip)
            }
        }
    }

    pub(super) fn range(&self) -> (f64, f64) {
        match *self {
            ColourScale::Sequential { lo, hi } => (lo, hi),
            ColourScale::Diverging { a } => (-a, a),
        }
    }

    /// The colour of value `v` as `#rrggbb` (grey for a non-finite value).
    pub(super) fn colour(&self, v: f64) -> String {
        if !v.is_finite() {
            return "#bdbdbd".into();
        }
        let (lo, hi) = self.range();
        let t = ((v - lo) / (hi - lo)).clamp(0.0, 1.0);
        let ramp: &[[u8; 3]] = match self {
            ColourScale::Sequential { .. } => &VIRIDIS,
            ColourScale::Diverging { .. } => &BLUE_WHITE_RED,
        };
        let f = t * (ramp.len() - 1) as f64;
        let k = (f.floor() as usize).min(ramp.len() - 2);
        let u = f - k as f64;
        let c: Vec<u8> = (0..3)
            .map(|i| (ramp[k][i] as f64 + u * (ramp[k + 1][i] as f64 - ramp[k][i] as f64)).round() as u8)
            .collect();
        format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
    }
}

/// Size of the colour bar drawn by [`colour_bar`] (width including tick labels and clip labels,
/// height including its label and clip marks).
pub(super) fn colour_bar_size(scale: &ColourScale, clip: &Clip, label: &str) -> (f64, f64) {
    let r = bar_axis(scale, label);
    let tick_w = r.ticks.iter().map(|t| text_width(&t.1, 11.0)).fold(0.0, f64::max);
    let (lo, hi) = scale.range();
    let clip_w = [clip.above.map(|m| clip_label(hi, m, true)), clip.below.map(|m| clip_label(lo, m, false))]
        .iter()
        .flatten()
        .map(|t| 25.0 + text_width(t, 11.0))
        .fold(0.0, f64::max);
    let marks = CLIP_MARK * (usize::from(clip.above.is_some()) + usize::from(clip.below.is_some())) as f64;
    ((18.0 + 8.0 + tick_w).max(text_width(&r.label, 12.0)).max(clip_w), 22.0 + BAR_HEIGHT + marks)
}

const BAR_HEIGHT: f64 = 220.0;

fn bar_axis(scale: &ColourScale, label: &str) -> Resolved {
    let (lo, hi) = scale.range();
    resolve_linear(&Axis::linear(label).range(lo, hi), &[], 5)
}

/// A triangle of `colour` pointing up (`up`) or down with its base on `y`, and `label` beside.
fn clip_mark(s: &mut String, x: f64, y: f64, up: bool, colour: &str, label: &str) {
    let tip = if up { y - CLIP_MARK + 3.0 } else { y + CLIP_MARK - 3.0 };
    let _ = writeln!(
        s,
        r#"<path class="colour-clip" d="M{} {}L{} {}L{} {}Z" fill="{colour}" stroke="{INK}" stroke-width="0.8"/>"#,
        px(x),
        px(y),
        px(x + 18.0),
        px(y),
        px(x + 9.0),
        px(tip)
    );
    text(s, x + 25.0, (y + tip) / 2.0 + 4.0, 11.0, "start", "", label);
}

/// A vertical colour bar with its top-left corner at (x, y): the label (with the axis's common
/// factor, e.g. `w [m] (×10⁻³)`) above, the ramp in 48 steps, ticks and values on the right,
/// and a mark at each clipped end ([`Clip`]).
pub(super) fn colour_bar(s: &mut String, x: f64, y: f64, scale: &ColourScale, clip: &Clip, label: &str) {
    let r = bar_axis(scale, label);
    text(s, x, y + 12.0, 12.0, "start", "", &r.label);
    let top = y + 22.0 + if clip.above.is_some() { CLIP_MARK } else { 0.0 };
    let (lo, hi) = (r.lo, r.hi);
    if let Some(m) = clip.above {
        clip_mark(s, x, top, true, &scale.colour(hi), &clip_label(hi, m, true));
    }
    if let Some(m) = clip.below {
        clip_mark(s, x, top + BAR_HEIGHT, false, &scale.colour(lo), &clip_label(lo, m, false));
    }
    let steps = 48;
    for k in 0..steps {
        let v = lo + (hi - lo) * (k as f64 + 0.5) / steps as f64;
        let y1 = top + BAR_HEIGHT * (1.0 - (k + 1) as f64 / steps as f64);
        let _ = writeln!(
            s,
            r#"<rect x="{}" y="{}" width="18" height="{}" fill="{}"/>"#,
            px(x),
            px(y1),
            px(BAR_HEIGHT / steps as f64 + 0.4),
            scale.colour(v)
        );
    }
    let _ = writeln!(
        s,
        r#"<rect x="{}" y="{}" width="18" height="{}" fill="none" stroke="{INK}" stroke-width="0.8"/>"#,
        px(x),
        px(top),
        px(BAR_HEIGHT)
    );
    for (v, t) in &r.ticks {
        let f = (v - lo) / (hi - lo);
        if !(-1e-9..=1.0 + 1e-9).contains(&f) {
            continue;
        }
        let ty = top + BAR_HEIGHT * (1.0 - f);
        draw_line(s, (x + 18.0, ty), (x + 22.0, ty), INK, 1.0, "");
        text(s, x + 25.0, ty + 4.0, 11.0, "start", "", t);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scales_and_colours() {
        assert_eq!(ColourScale::for_values(&[-1.0, 3.0]), ColourScale::Diverging { a: 3.0 });
        assert_eq!(ColourScale::for_values(&[-1e-5, 3.0]), ColourScale::Sequential { lo: -1e-5, hi: 3.0 });
        let d = ColourScale::Diverging { a: 2.0 };
        assert_eq!(d.colour(0.0), "#f7f7f7", "white is zero");
        assert_eq!(d.colour(-5.0), "#2166ac");
        assert_eq!(d.colour(2.0), "#b2182b");
        assert_eq!(d.colour(f64::NAN), "#bdbdbd");
        let c = ColourScale::for_values(&[4.0, 4.0]);
        let (lo, hi) = c.range();
        assert!(lo < 4.0 && hi > 4.0);
        assert_eq!(ColourScale::for_values(&[]), ColourScale::Sequential { lo: 0.0, hi: 1.0 });
    }
}
