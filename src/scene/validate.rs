//! [`Scene::validate`]: ranges, counts, names, and combinations that mean nothing physically.
//! Errors name the dotted key of the scene file (`load[2].x`); their value is written the way
//! [`Scene::to_toml_string`] writes it and their line is `None` (the parser puts the line back).

use std::collections::HashMap;

use super::write::{fmt_num, fmt_pair, fmt_str};
use super::{
    Edge, FoundationModel, Load, Scene, SceneError, Support, SupportAt, SupportKind, Symmetry, Theory,
    DERIVED_LIMIT, MAX_ELEMENTS_PER_AXIS, MAX_ITEMS, MAX_NAME_BYTES, MAX_PROFILE_POINTS, SCHEMA,
};
use crate::geometry::Polygon;

type Res = Result<(), SceneError>;

fn fail(key: impl Into<String>, value: impl Into<String>, message: impl Into<String>) -> Res {
    Err(SceneError::new(key, value, message))
}

/// [`fail`] for the other validation files of the module.
pub(crate) fn fail_key(key: impl Into<String>, value: impl Into<String>, message: impl Into<String>) -> Res {
    fail(key, value, message)
}

fn positive(key: &str, v: f64, what: &str) -> Res {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        fail(key, fmt_num(v), format!("{what} must be a finite number > 0"))
    }
}

fn nonzero(key: &str, v: f64, what: &str) -> Res {
    if v.is_finite() && v != 0.0 {
        Ok(())
    } else {
        fail(key, fmt_num(v), format!("{what} must be a finite number ≠ 0"))
    }
}

fn poisson(key: &str, v: f64, what: &str) -> Res {
    if v.is_finite() && (0.0..0.5).contains(&v) {
        Ok(())
    } else {
        fail(
            key,
            fmt_num(v),
            format!(
                "{what} must satisfy 0 ≤ ν < 0.5 (ν = 0.5 is incompressible, the stiffness \
                 1/(1 − 2ν) is infinite; negative ν is refused too)"
            ),
        )
    }
}

/// The half-space's Poisson's ratio: 0 ≤ ν ≤ 0.5. Boussinesq's surface settlement needs only
/// (1 − ν²)/(π E), finite at ν = 0.5 (undrained clay).
fn half_space_poisson(key: &str, v: f64) -> Res {
    if v.is_finite() && (0.0..=0.5).contains(&v) {
        Ok(())
    } else {
        fail(
            key,
            fmt_num(v),
            "the half-space's Poisson's ratio must satisfy 0 ≤ ν ≤ 0.5 (its surface settlement \
             depends on 1 − ν² only; ν = 0.5 is the incompressible, undrained limit; negative ν \
             is refused)"
                .to_string(),
        )
    }
}

fn count(key: &str, n: usize, lo: usize, hi: usize, what: &str) -> Res {
    if (lo..=hi).contains(&n) {
        Ok(())
    } else {
        fail(key, n.to_string(), format!("{what} must be an integer between {lo} and {hi}"))
    }
}

/// A probe or profile name: non-empty, at most [`MAX_NAME_BYTES`] bytes, no control characters
/// (profile names become file names; characters outside `A–Z a–z 0–9 . _ -` are replaced there).
pub(crate) fn name(key: &str, v: &str, what: &str) -> Res {
    if v.trim().is_empty() {
        return fail(key, fmt_str(v), format!("a {what} needs a non-empty name"));
    }
    if v.len() > MAX_NAME_BYTES {
        return fail(
            key,
            fmt_str(v),
            format!(
                "the {what} name is {} bytes long; at most {MAX_NAME_BYTES} are allowed (it is \
                 used in output file names)",
                v.len()
            ),
        );
    }
    if let Some(c) = v.chars().find(|c| c.is_control()) {
        return fail(
            key,
            fmt_str(v),
            format!("the {what} name contains the control character {c:?}; use printable characters"),
        );
    }
    Ok(())
}

/// A derived quantity `value` (named `what`, computed as `formula`) must be finite with a
/// magnitude in `[1/DERIVED_LIMIT, DERIVED_LIMIT]`. `inputs` are the keys it is computed from
/// with their values and exponents in the formula; the error names the key that moves the
/// result furthest from 1 (|exponent · log₁₀ value| largest).
fn derived(value: f64, what: &str, formula: &str, inputs: &[(&str, f64, f64)]) -> Res {
    let m = value.abs();
    if m.is_finite() && (1.0 / DERIVED_LIMIT..=DERIVED_LIMIT).contains(&m) {
        return Ok(());
    }
    let weight = |(_, v, e): &(&str, f64, f64)| (e * v.abs().log10()).abs();
    let (key, v, _) = inputs
        .iter()
        .copied()
        .max_by(|a, b| weight(a).total_cmp(&weight(b)))
        .expect("a derived quantity has inputs");
    let listed: Vec<String> = inputs.iter().map(|(k, v, _)| format!("{k} = {}", fmt_num(*v))).collect();
    fail(
        key,
        fmt_num(v),
        format!(
            "{what} {formula} = {value:e} (from {}) is not representable for the solver: it must \
             be finite with a magnitude between {:e} and {:e}; choose units that bring the values \
             closer to 1",
            listed.join(", "),
            1.0 / DERIVED_LIMIT,
            DERIVED_LIMIT
        ),
    )
}

/// The derived quantities of [`derived`], for a scene whose individual values passed.
fn check_derived(s: &Scene, hx: f64, hy: f64, layout: &crate::model::Layout) -> Res {
    let p = &s.plate;
    let (lx, ly) = (p.lx, p.ly);
    // every zone's rigidity representable too
    for m in layout.materials.iter().skip(1) {
        let d = super::flexural_rigidity(m.young, m.thickness, m.poisson);
        let et = [("zone.young", m.young, 1.0), ("zone.thickness", m.thickness, 3.0)];
        derived(d, "the flexural rigidity of a zone", "D = E t³/(12(1 − ν²))", &et)?;
        derived(d / hx.min(hy).powi(2), "the element bending stiffness of a zone", "D/h²", &et)?;
    }
    let (t, e, nu) = (p.thickness, p.young, p.poisson);
    let geo = [("plate.lx", lx, 1.0), ("plate.ly", ly, 1.0)];
    derived(lx * ly, "the plate area", "lx·ly", &geo)?;
    derived(hx * hy, "the element area", "(lx/nx)·(ly/ny)", &geo)?;
    let d = super::flexural_rigidity(e, t, nu);
    let et = [("plate.young", e, 1.0), ("plate.thickness", t, 3.0)];
    derived(d, "the flexural rigidity", "D = E t³/(12(1 − ν²))", &et)?;
    let h2 = hx.min(hy).powi(2);
    derived(d / h2, "the element bending stiffness", "D/h²", &[et[0], et[1], ("plate.lx", lx, 2.0)])?;
    if p.theory == Theory::Mindlin {
        let shear = p.shear_factor * e / (2.0 * (1.0 + nu)) * t;
        derived(
            shear,
            "the shear stiffness",
            "κ G t = κ E t/(2(1 + ν))",
            &[("plate.young", e, 1.0), ("plate.thickness", t, 1.0)],
        )?;
    }
    let f = &s.foundation;
    match f.model {
        FoundationModel::Winkler => {
            let k = [("foundation.modulus", f.modulus, 1.0), ("plate.lx", lx, 2.0)];
            derived(f.modulus * hx * hy, "the foundation stiffness of an element", "k·hx·hy", &k)?;
            derived(f.modulus * lx * ly, "the foundation stiffness of the plate", "k·lx·ly", &k)?;
        }
        FoundationModel::HalfSpace => {
            let es = f.young / (1.0 - f.poisson * f.poisson);
            let k = [("foundation.young", f.young, 1.0), ("plate.lx", lx, 1.0)];
            derived(es * hx.min(hy), "the half-space stiffness of an element", "E_s h/(1 − ν_s²)", &k)?;
            derived(es * lx.max(ly), "the half-space stiffness of the plate", "E_s L/(1 − ν_s²)", &k)?;
        }
        FoundationModel::None => {}
    }
    if let Some(Load::Uniform { pressure }) = s.self_weight() {
        derived(
            pressure * lx * ly,
            "the self-weight of the plate",
            "ρ g t·lx·ly",
            &[("plate.density", p.density, 1.0), ("gravity", s.gravity, 1.0), ("plate.lx", lx, 2.0)],
        )?;
    }
    for (i, load) in s.loads.iter().enumerate() {
        let k = |f: &str| format!("load[{i}].{f}");
        match *load {
            Load::Point { force, .. } => {
                derived(force, "the point force", "P", &[(&k("force"), force, 1.0)])?;
            }
            Load::Uniform { pressure } => derived(
                pressure * lx * ly,
                "the resultant of the uniform pressure",
                "p·lx·ly",
                &[(&k("pressure"), pressure, 1.0), ("plate.lx", lx, 2.0)],
            )?,
            Load::Patch { x, y, pressure } => derived(
                pressure * (x[1] - x[0]) * (y[1] - y[0]),
                "the resultant of the patch pressure",
                "p·(x1 − x0)·(y1 − y0)",
                &[(&k("pressure"), pressure, 1.0), (&k("x"), x[1] - x[0], 2.0)],
            )?,
            Load::EdgeMoment { edge, moment } => {
                let (len_key, len) = if matches!(edge, Edge::XMinus | Edge::XPlus) {
                    ("plate.ly", ly)
                } else {
                    ("plate.lx", lx)
                };
                derived(
                    moment * len,
                    "the resultant of the edge moment",
                    "m·(edge length)",
                    &[(&k("moment"), moment, 1.0), (len_key, len, 1.0)],
                )?
            }
            Load::Line { from, to, force } => {
                let len = (to[0] - from[0]).hypot(to[1] - from[1]);
                let f = force[0].abs().max(force[1].abs());
                derived(
                    f * len,
                    "the resultant of the line load",
                    "f·(line length)",
                    &[(&k("force"), f, 1.0), (&k("to"), len, 1.0)],
                )?
            }
        }
    }
    for (i, c) in s.columns.iter().enumerate() {
        if c.force != 0.0 {
            derived(c.force, "the column force", "F", &[(&format!("column[{i}].force"), c.force, 1.0)])?;
        }
    }
    for (i, pile) in s.piles.iter().enumerate() {
        derived(
            pile.stiffness,
            "the pile stiffness",
            "k",
            &[(&format!("pile[{i}].stiffness"), pile.stiffness, 1.0)],
        )?;
    }
    Ok(())
}

/// The plate's region for the inside tests: its polygon minus the openings (closed: the
/// outline and the openings' edges belong to the plate).
struct PlateArea {
    outer: Polygon,
    holes: Vec<Polygon>,
    tol: f64,
    /// an lx/ly plate (messages give the coordinate ranges)
    centred: bool,
    bbox: [f64; 4],
}

impl PlateArea {
    fn x_ok(&self, x: f64) -> bool {
        x.is_finite() && x >= self.bbox[0] - self.tol && x <= self.bbox[1] + self.tol
    }
    fn y_ok(&self, y: f64) -> bool {
        y.is_finite() && y >= self.bbox[2] - self.tol && y <= self.bbox[3] + self.tol
    }
    fn x_range(&self) -> String {
        format!("[{}, {}]", fmt_num(self.bbox[0]), fmt_num(self.bbox[1]))
    }
    fn y_range(&self) -> String {
        format!("[{}, {}]", fmt_num(self.bbox[2]), fmt_num(self.bbox[3]))
    }
    /// On the plate: inside or on the outline, not strictly inside an opening.
    fn covers(&self, p: [f64; 2]) -> bool {
        p[0].is_finite()
            && p[1].is_finite()
            && self.outer.covers(p, self.tol)
            && self.holes.iter().all(|h| h.classify(p, self.tol) != crate::geometry::Location::Inside)
    }
    /// Where a point must be, for the messages.
    fn where_(&self) -> String {
        if self.centred && self.holes.is_empty() {
            format!("inside the plate: x in {}, y in {}", self.x_range(), self.y_range())
        } else if self.holes.is_empty() {
            "on the plate: inside plate.outline (or on it)".to_string()
        } else {
            "on the plate: inside its outline (or on it) and not inside an opening (its edge is fine)"
                .to_string()
        }
    }
    /// Whether the whole segment a → b lies on the plate: its end points and the middle of
    /// every piece between its crossings with the outline's and the openings' edges are on it
    /// (exact for the rectilinear polygons, whatever the segment's direction).
    fn covers_segment(&self, a: [f64; 2], b: [f64; 2]) -> bool {
        let mut ts = vec![0.0, 1.0];
        let d = [b[0] - a[0], b[1] - a[1]];
        for poly in std::iter::once(&self.outer).chain(&self.holes) {
            for (p, q) in poly.edges() {
                // the segment's parameter where it crosses the edge's line
                let t = if p[0] == q[0] && d[0] != 0.0 {
                    (p[0] - a[0]) / d[0]
                } else if p[1] == q[1] && d[1] != 0.0 {
                    (p[1] - a[1]) / d[1]
                } else {
                    continue;
                };
                if t > 0.0 && t < 1.0 {
                    ts.push(t);
                }
            }
        }
        ts.sort_by(f64::total_cmp);
        self.covers(a)
            && self.covers(b)
            && ts.windows(2).all(|w| {
                let t = 0.5 * (w[0] + w[1]);
                self.covers([a[0] + t * d[0], a[1] + t * d[1]])
            })
    }
    /// The part of the rectangle `[x0, x1, y0, y1]` that is plate, and its area.
    fn rect_on_plate(&self, r: [f64; 4]) -> (f64, f64) {
        let on = self.outer.clipped_area(r) - self.holes.iter().map(|h| h.clipped_area(r)).sum::<f64>();
        (on, (r[1] - r[0]) * (r[3] - r[2]))
    }
    fn point(&self, key: &str, p: [f64; 2], what: &str) -> Res {
        if self.covers(p) {
            Ok(())
        } else {
            fail(key, fmt_pair(p), format!("{what} must lie {}", self.where_()))
        }
    }
    /// A point given by two keys `{base}.x`, `{base}.y`: the key that is out of the bounding box,
    /// else the table itself (inside the box but off the plate).
    fn xy(&self, base: &str, x: f64, y: f64, what: &str) -> Res {
        if !self.x_ok(x) {
            return fail(
                format!("{base}.x"),
                fmt_num(x),
                format!("{what} must lie inside the plate: x in {}", self.x_range()),
            );
        }
        if !self.y_ok(y) {
            return fail(
                format!("{base}.y"),
                fmt_num(y),
                format!("{what} must lie inside the plate: y in {}", self.y_range()),
            );
        }
        if !self.covers([x, y]) {
            // the table is at fault, not one of its keys: no single value to quote
            return fail(
                base,
                "",
                format!("{what} at (x, y) = {} must lie {}", fmt_pair([x, y]), self.where_()),
            );
        }
        Ok(())
    }
}

/// A polygon key's vertices, checked.
fn polygon(key: &str, points: &[[f64; 2]]) -> Result<Polygon, SceneError> {
    Polygon::new(points).map_err(|e| SceneError::new(key, fmt_points(points), e.to_string()))
}

/// A zone's polygon (key `key`), checked, and inside the plate's outline (closed: it may cross
/// an opening, with no effect there).
fn zone_polygon(key: &str, points: &[[f64; 2]], outer: &Polygon, tol: f64, what: &str) -> Res {
    if polygon(key, points)?.inside(outer, tol) {
        Ok(())
    } else {
        fail(
            key,
            fmt_points(points),
            format!("{what} must lie inside the plate's outline (it may cross an opening)"),
        )
    }
}

/// Vertices as a scene file writes them (shortened for a message).
fn fmt_points(points: &[[f64; 2]]) -> String {
    crate::truncate::truncate(&super::write::fmt_points(points), 200)
}

/// The mirror of a load about x = c (`along_x`) or y = c.
fn mirror(load: &Load, along_x: bool, c: f64) -> Load {
    let m = |v: f64| 2.0 * c - v;
    match *load {
        Load::Point { x, y, force } if along_x => Load::Point { x: m(x), y, force },
        Load::Point { x, y, force } => Load::Point { x, y: m(y), force },
        Load::Uniform { pressure } => Load::Uniform { pressure },
        Load::Patch { x, y, pressure } if along_x => Load::Patch { x: [m(x[1]), m(x[0])], y, pressure },
        Load::Patch { x, y, pressure } => Load::Patch { x, y: [m(y[1]), m(y[0])], pressure },
        Load::EdgeMoment { edge, moment } => {
            Load::EdgeMoment { edge: if along_x { edge.mirror_x() } else { edge.mirror_y() }, moment }
        }
        Load::Line { from, to, force } => {
            let mp = |p: [f64; 2]| if along_x { [m(p[0]), p[1]] } else { [p[0], m(p[1])] };
            Load::Line { from: mp(from), to: mp(to), force }
        }
    }
}

/// The mirror of a column about x = c (`along_x`) or y = c: its base moment about the mirrored
/// axis changes sign.
fn mirror_column(col: &super::Column, along_x: bool, c: f64) -> super::Column {
    let mut m = col.clone();
    if along_x {
        m.at[0] = 2.0 * c - col.at[0];
        m.moment[0] = -col.moment[0];
    } else {
        m.at[1] = 2.0 * c - col.at[1];
        m.moment[1] = -col.moment[1];
    }
    m
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn rel_close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs())
}

fn same_load(a: &Load, b: &Load, tol: f64) -> bool {
    match (a, b) {
        (Load::Point { x, y, force }, Load::Point { x: x2, y: y2, force: f2 }) => {
            close(*x, *x2, tol) && close(*y, *y2, tol) && rel_close(*force, *f2)
        }
        (Load::Uniform { pressure }, Load::Uniform { pressure: p2 }) => rel_close(*pressure, *p2),
        (Load::Patch { x, y, pressure }, Load::Patch { x: x2, y: y2, pressure: p2 }) => {
            close(x[0], x2[0], tol)
                && close(x[1], x2[1], tol)
                && close(y[0], y2[0], tol)
                && close(y[1], y2[1], tol)
                && rel_close(*pressure, *p2)
        }
        (Load::EdgeMoment { edge, moment }, Load::EdgeMoment { edge: e2, moment: m2 }) => {
            edge == e2 && rel_close(*moment, *m2)
        }
        (Load::Line { from, to, force }, Load::Line { from: f2, to: t2, force: g2 }) => {
            let eq = |p: [f64; 2], q: [f64; 2]| close(p[0], q[0], tol) && close(p[1], q[1], tol);
            (eq(*from, *f2) && eq(*to, *t2) && rel_close(force[0], g2[0]) && rel_close(force[1], g2[1]))
                || (eq(*from, *t2)
                    && eq(*to, *f2)
                    && rel_close(force[0], g2[1])
                    && rel_close(force[1], g2[0]))
        }
        _ => false,
    }
}

fn describe(load: &Load) -> String {
    match load {
        Load::Point { x, y, force } => {
            format!("point load {} at x = {}, y = {}", fmt_num(*force), fmt_num(*x), fmt_num(*y))
        }
        Load::Uniform { pressure } => format!("uniform pressure {}", fmt_num(*pressure)),
        Load::Patch { x, y, pressure } => {
            format!("patch pressure {} on x = {}, y = {}", fmt_num(*pressure), fmt_pair(*x), fmt_pair(*y))
        }
        Load::EdgeMoment { edge, moment } => {
            format!("edge moment {} on edge {edge}", fmt_num(*moment))
        }
        Load::Line { from, to, force } => format!(
            "line load {} from {} to {}",
            if force[0] == force[1] { fmt_num(force[0]) } else { fmt_pair(*force) },
            fmt_pair(*from),
            fmt_pair(*to)
        ),
    }
}

/// The mirror of a support about x = c (`along_x`) or y = c.
fn mirror_support(sup: &Support, along_x: bool, c: f64) -> SupportAt {
    let m = |p: [f64; 2]| if along_x { [2.0 * c - p[0], p[1]] } else { [p[0], 2.0 * c - p[1]] };
    match sup.at {
        SupportAt::Edge(e) => SupportAt::Edge(if along_x { e.mirror_x() } else { e.mirror_y() }),
        SupportAt::Stretch { from, to } => SupportAt::Stretch { from: m(from), to: m(to) },
    }
}

fn same_place(a: &SupportAt, b: &SupportAt, tol: f64) -> bool {
    let eq = |p: [f64; 2], q: [f64; 2]| close(p[0], q[0], tol) && close(p[1], q[1], tol);
    match (a, b) {
        (SupportAt::Edge(e), SupportAt::Edge(f)) => e == f,
        (SupportAt::Stretch { from: a0, to: a1 }, SupportAt::Stretch { from: b0, to: b1 }) => {
            (eq(*a0, *b0) && eq(*a1, *b1)) || (eq(*a0, *b1) && eq(*a1, *b0))
        }
        _ => false,
    }
}

fn describe_support(sup: &Support) -> String {
    match sup.at {
        SupportAt::Edge(e) => format!("{e} {}", sup.kind),
        SupportAt::Stretch { from, to } => {
            format!("{} from {} to {}", sup.kind, fmt_pair(from), fmt_pair(to))
        }
    }
}

/// The first support or load that has no mirror image about x = c (`along_x`) or y = c.
fn mirror_violation(s: &Scene, along_x: bool, c: f64, tol: f64) -> Option<String> {
    for (i, sup) in s.supports.iter().enumerate() {
        let m = mirror_support(sup, along_x, c);
        if !s.supports.iter().any(|o| same_place(&o.at, &m, tol) && o.kind == sup.kind) {
            let image = Support { at: m, kind: sup.kind };
            return Some(format!(
                "support[{i}] ({}) has no mirror image ({})",
                describe_support(sup),
                describe_support(&image)
            ));
        }
    }
    // The loads, as a multiset, must equal their mirror images.
    let mut used = vec![false; s.loads.len()];
    for (i, load) in s.loads.iter().enumerate() {
        let m = mirror(load, along_x, c);
        match (0..s.loads.len()).find(|&j| !used[j] && same_load(&s.loads[j], &m, tol)) {
            Some(j) => used[j] = true,
            None => {
                return Some(format!("load[{i}] ({}) has no mirror image ({})", describe(load), describe(&m)))
            }
        }
    }
    // columns: the mirror image at the mirrored place with the same force and footprint and
    // the mirrored moment (any name)
    let same_column = |a: &super::Column, b: &super::Column| {
        close(a.at[0], b.at[0], tol)
            && close(a.at[1], b.at[1], tol)
            && a.size == b.size
            && rel_close(a.force, b.force)
            && rel_close(a.moment[0], b.moment[0])
            && rel_close(a.moment[1], b.moment[1])
    };
    let mut used = vec![false; s.columns.len()];
    for (i, col) in s.columns.iter().enumerate() {
        let m = mirror_column(col, along_x, c);
        match (0..s.columns.len()).find(|&j| !used[j] && same_column(&s.columns[j], &m)) {
            Some(j) => used[j] = true,
            None => {
                let _ = i;
                return Some(format!(
                    "column \"{}\" (force {}, moment {} at {}) has no mirror image",
                    col.name,
                    fmt_num(col.force),
                    fmt_pair(col.moment),
                    fmt_pair(col.at)
                ));
            }
        }
    }
    // piles: the same pile at the mirrored place
    let mut used = vec![false; s.piles.len()];
    for (i, p) in s.piles.iter().enumerate() {
        let at = if along_x { [2.0 * c - p.at[0], p.at[1]] } else { [p.at[0], 2.0 * c - p.at[1]] };
        let twin = |q: &super::Pile| {
            close(q.at[0], at[0], tol)
                && close(q.at[1], at[1], tol)
                && rel_close(q.stiffness, p.stiffness)
                && q.tension == p.tension
        };
        match (0..s.piles.len()).find(|&j| !used[j] && twin(&s.piles[j])) {
            Some(j) => used[j] = true,
            None => {
                return Some(format!(
                    "pile[{i}] (\"{}\", stiffness {} at {}) has no mirror image",
                    p.name,
                    fmt_num(p.stiffness),
                    fmt_pair(p.at)
                ))
            }
        }
    }
    None
}

fn mirror_tolerance(s: &Scene) -> f64 {
    1e-12 * s.plate.lx.abs().max(s.plate.ly.abs())
}

/// Refuses an explicit mirror (about x = c when `along_x`, else y = c) that the geometry, the
/// supports or the loads do not have.
fn check_mirror(s: &Scene, layout: &crate::model::Layout, along_x: bool, tol: f64) -> Res {
    let c = if along_x { layout.centre[0] } else { layout.centre[1] };
    let geometric = if along_x { layout.symmetric.0 } else { layout.symmetric.1 };
    let why = if geometric {
        mirror_violation(s, along_x, c, tol)
    } else {
        Some(
            if s.has_outline()
                || !s.openings.is_empty()
                || !s.zones.is_empty()
                || !s.foundation.zones.is_empty()
                || s.mesh.size.is_some()
            {
                "the geometry (outline, openings, zones and the grid through their corners) is not"
                    .to_string()
            } else {
                "the mesh is not".to_string()
            },
        )
    };
    match why {
        None => Ok(()),
        Some(why) => {
            let sym = s.mesh.symmetry;
            let plane = format!("{} = {}", if along_x { "x" } else { "y" }, fmt_num(c));
            fail(
                "mesh.symmetry",
                fmt_str(sym.as_str()),
                format!(
                    "symmetry = \"{sym}\" mirrors the plate about {plane}, but {why}; use \
                     symmetry = \"auto\" (which models the smallest part the scene allows) or \
                     \"none\""
                ),
            )
        }
    }
}

impl Scene {
    /// Whether the supports and loads are mirror-symmetric about the plane x = 0 (what an
    /// explicit `symmetry = "x"` requires, and what `"auto"` may exploit when `nx` is even).
    /// Coordinates are compared to 10⁻¹² of the plate size, magnitudes to 10⁻¹² relative.
    pub fn symmetric_about_x0(&self) -> bool {
        self.mirror_violation(true, 0.0).is_none()
    }

    /// Whether the supports and loads are mirror-symmetric about the plane y = 0 (see
    /// [`Scene::symmetric_about_x0`]).
    pub fn symmetric_about_y0(&self) -> bool {
        self.mirror_violation(false, 0.0).is_none()
    }

    /// The first support or load without a mirror image about x = c (`along_x`) or y = c, as a
    /// sentence; `None` when they are all symmetric (the geometry is the layout's business,
    /// [`crate::model::layout`]).
    pub fn mirror_violation(&self, along_x: bool, c: f64) -> Option<String> {
        mirror_violation(self, along_x, c, mirror_tolerance(self))
    }
}

impl Scene {
    /// `[[column]]`s and `[[pile]]`s: unique names, on the plate (a footprint wholly on it),
    /// finite values, something applied; piles apart, positive stiffness and capacities.
    fn validate_columns_and_piles(&self, bounds: &PlateArea) -> Res {
        let s = self;
        for (what, n) in [("column", s.columns.len()), ("pile", s.piles.len())] {
            if n > MAX_ITEMS {
                return fail(what, "", format!("at most {MAX_ITEMS} [[{what}]] tables are allowed"));
            }
        }
        let mut names: HashMap<&str, usize> = HashMap::new();
        for (i, c) in s.columns.iter().enumerate() {
            let k = |f: &str| format!("column[{i}].{f}");
            name(&k("name"), &c.name, "column")?;
            if let Some(j) = names.insert(&c.name, i) {
                return fail(
                    k("name"),
                    fmt_str(&c.name),
                    format!("duplicate column name, already used by column[{j}]; names must be unique"),
                );
            }
            bounds.point(&k("at"), c.at, "the column")?;
            if let Some(b) = c.size {
                if !(b[0].is_finite() && b[1].is_finite() && b[0] > 0.0 && b[1] > 0.0) {
                    return fail(
                        k("size"),
                        fmt_pair(b),
                        "the footprint [bx, by] needs two finite sizes > 0 (omit `size` for a point column)",
                    );
                }
                let (on, all) = bounds.rect_on_plate(c.footprint());
                if on.is_nan() || on < all * (1.0 - 1e-12) {
                    return fail(
                        k("size"),
                        fmt_pair(b),
                        format!(
                            "the footprint {} × {} centred at {} reaches off the plate (outside the outline \
                             or into an opening): it must lie wholly on the plate",
                            fmt_num(b[0]),
                            fmt_num(b[1]),
                            fmt_pair(c.at)
                        ),
                    );
                }
            }
            if !c.force.is_finite() {
                return fail(k("force"), fmt_num(c.force), "the column force must be a finite number");
            }
            if !(c.moment[0].is_finite() && c.moment[1].is_finite()) {
                return fail(k("moment"), fmt_pair(c.moment), "the base moments must be finite numbers");
            }
            if c.force == 0.0 && c.moment == [0.0, 0.0] {
                return fail(
                    k("force"),
                    fmt_num(c.force),
                    "the column applies nothing: give a non-zero force or moment (a moment alone, a \
                     couple, is allowed)",
                );
            }
        }
        let mut names: HashMap<&str, usize> = HashMap::new();
        for (i, p) in s.piles.iter().enumerate() {
            let k = |f: &str| format!("pile[{i}].{f}");
            name(&k("name"), &p.name, "pile")?;
            if let Some(j) = names.insert(&p.name, i) {
                return fail(
                    k("name"),
                    fmt_str(&p.name),
                    format!("duplicate pile name, already used by pile[{j}]; names must be unique"),
                );
            }
            bounds.point(&k("at"), p.at, "the pile")?;
            if let Some(j) = s.piles[..i].iter().position(|q| {
                (q.at[0] - p.at[0]).abs() <= bounds.tol && (q.at[1] - p.at[1]).abs() <= bounds.tol
            }) {
                return fail(
                    k("at"),
                    fmt_pair(p.at),
                    format!("pile[{j}] stands at the same point: two piles need two positions (or give one pile their summed stiffness)"),
                );
            }
            positive(&k("stiffness"), p.stiffness, "the pile's axial stiffness")?;
            if !p.tension
                && s.foundation.model != FoundationModel::None
                && s.foundation.contact == crate::scene::Contact::Bilateral
            {
                // (the value as written: none when `tension` is left at its default; the parser
                // puts back a written `false`)
                return fail(
                    k("tension"),
                    "",
                    "a compression-only pile is a unilateral contact, but foundation.contact = \"bilateral\" \
                     makes the soil pull too: set tension = true on the piles, or contact = \"tensionless\"",
                );
            }
            if let Some(c) = p.capacity {
                positive(&k("capacity"), c, "the pile's compression capacity")?;
            }
            if let Some(c) = p.tension_capacity {
                if !p.tension {
                    return fail(
                        k("tension_capacity"),
                        fmt_num(c),
                        "a compression-only pile (tension = false, the default) carries no tension: set \
                         tension = true or remove tension_capacity",
                    );
                }
                positive(&k("tension_capacity"), c, "the pile's tension capacity")?;
            }
        }
        if let Some(d) = s.design.punching_distance {
            positive("design.punching_distance", d, "the punching control perimeter's distance")?;
        }
        if let Some(a) = s.foundation.allowable {
            positive("foundation.allowable", a, "the allowable bearing pressure")?;
            if s.foundation.model == FoundationModel::None {
                return fail(
                    "foundation.allowable",
                    fmt_num(a),
                    "an allowable bearing pressure needs a foundation (model = \"none\" has no soil)",
                );
            }
        }
        if let (Some(g), false) = (&s.foundation.allowable_group, s.has_cases()) {
            return fail(
                "foundation.allowable_group",
                fmt_str(g),
                "a scene without [[case]]s has no combinations and no groups: remove \
                 allowable_group (the allowable then applies to the one load set)",
            );
        }
        Ok(())
    }

    /// Checks a scene (also one built in code): schema 1; positive, finite sizes and moduli;
    /// 0 ≤ ν < 0.5; Mindlin shear factor in (0, 1]; 1 ≤ nx, ny ≤ 2000, even along an axis an
    /// explicit symmetry halves; a foundation that can hold the plate or supports that can
    /// (a plate without foundation needs a clamped edge or two simply supported ones); each edge
    /// supported at most once; at least one load, every load inside the plate with a finite,
    /// non-zero magnitude, no edge moment on a clamped edge; probes and profiles inside the
    /// plate with unique, non-empty names of at most 100 bytes without control characters;
    /// profiles with 2 to 10 000 points and distinct endpoints; derived quantities (flexural
    /// rigidity D, D/h², Mindlin shear stiffness, plate and element areas, foundation stiffness of
    /// an element and of the plate, load resultants) finite with magnitudes in 1e±150
    /// ([`super::DERIVED_LIMIT`]), the error naming the input key that moves them furthest; an
    /// explicit symmetry only when supports and loads have it.
    ///
    /// Fields that do not apply (the Kirchhoff `shear_factor`, foundation fields of another
    /// model) are ignored. The error's `line` is `None`; [`Scene::from_toml_str`] fills it in.
    pub fn validate(&self) -> Result<(), SceneError> {
        let s = self;
        s.units.validate()?;
        if s.schema != SCHEMA {
            return fail(
                "schema",
                s.schema.to_string(),
                format!("unsupported schema; this engine reads schema = {SCHEMA}"),
            );
        }

        // [plate]
        let p = &s.plate;
        if p.outline.is_empty() {
            positive("plate.lx", p.lx, "the plate size along x")?;
            positive("plate.ly", p.ly, "the plate size along y")?;
        }
        positive("plate.thickness", p.thickness, "the plate thickness")?;
        positive("plate.young", p.young, "the plate's Young's modulus")?;
        poisson("plate.poisson", p.poisson, "the plate's Poisson's ratio")?;
        if p.theory == Theory::Mindlin
            && !(p.shear_factor.is_finite() && p.shear_factor > 0.0 && p.shear_factor <= 1.0)
        {
            return fail(
                "plate.shear_factor",
                fmt_num(p.shear_factor),
                "the shear correction factor must be in (0, 1] (default 5/6)",
            );
        }
        if !(p.density.is_finite() && p.density >= 0.0) {
            return fail(
                "plate.density",
                fmt_num(p.density),
                "the plate's density must be a finite number ≥ 0",
            );
        }
        if p.density > 0.0 {
            positive("gravity", s.gravity, "with plate.density, the acceleration of gravity")?;
        } else if s.gravity != 0.0 && !s.has_self_weight() {
            return fail(
                "gravity",
                fmt_num(s.gravity),
                "gravity applies only to a plate with a density: set plate.density or remove gravity",
            );
        }
        if !s.cases.is_empty() || !s.combinations.is_empty() {
            return s.validate_cases();
        }
        // the shape: outline, openings, zones, refine outlines
        let outer = if p.outline.is_empty() {
            Polygon::rectangle(-p.lx / 2.0, p.lx / 2.0, -p.ly / 2.0, p.ly / 2.0)
        } else {
            polygon("plate.outline", &p.outline)?
        };
        let bbox = outer.bbox();
        let extent = (bbox[1] - bbox[0]).max(bbox[3] - bbox[2]);
        let gtol = 1e-9 * extent;
        let mut holes: Vec<Polygon> = Vec::with_capacity(s.openings.len());
        for (i, o) in s.openings.iter().enumerate() {
            let key = format!("opening[{i}].outline");
            let h = polygon(&key, &o.outline)?;
            let touches_outline = h.edges().any(|e| {
                outer.edges().any(|f| {
                    let d = |q: [f64; 2], a: [f64; 2], b: [f64; 2]| {
                        crate::geometry::polygon::distance_to_segment(q, a, b)
                    };
                    d(e.0, f.0, f.1) <= gtol
                        || d(e.1, f.0, f.1) <= gtol
                        || d(f.0, e.0, e.1) <= gtol
                        || d(f.1, e.0, e.1) <= gtol
                })
            });
            if !h.inside(&outer, gtol) || touches_outline {
                return fail(
                    key,
                    fmt_points(&o.outline),
                    "an opening must lie strictly inside the plate's outline, touching it nowhere \
                     (a notch that reaches the edge is part of the outline: draw it there)",
                );
            }
            if let Some(j) = holes.iter().position(|g| g.meets(&h, gtol)) {
                return fail(
                    key,
                    fmt_points(&o.outline),
                    format!("the opening crosses or touches opening[{j}]: openings must be apart (merge them into one outline if they meet)"),
                );
            }
            holes.push(h);
        }
        for (i, z) in s.zones.iter().enumerate() {
            let k = |f: &str| format!("zone[{i}].{f}");
            zone_polygon(&k("outline"), &z.outline, &outer, gtol, "a zone")?;
            if z.thickness.is_none() && z.young.is_none() && z.poisson.is_none() && z.density.is_none() {
                return fail(
                    k("outline"),
                    fmt_points(&z.outline),
                    "the zone sets nothing: give at least one of thickness, young, poisson, density",
                );
            }
            if let Some(t) = z.thickness {
                positive(&k("thickness"), t, "the zone's thickness")?;
            }
            if let Some(e) = z.young {
                positive(&k("young"), e, "the zone's Young's modulus")?;
            }
            if let Some(nu) = z.poisson {
                poisson(&k("poisson"), nu, "the zone's Poisson's ratio")?;
            }
            if let Some(d) = z.density {
                if !(d.is_finite() && d >= 0.0) {
                    return fail(k("density"), fmt_num(d), "the zone's density must be a finite number ≥ 0");
                }
                if d > 0.0 && !(s.gravity.is_finite() && s.gravity > 0.0) {
                    return fail(
                        k("density"),
                        fmt_num(d),
                        "a density needs the top-level `gravity` (e.g. gravity = 9.81 for kg/m³, m and N)",
                    );
                }
            }
        }
        for (i, z) in s.foundation.zones.iter().enumerate() {
            let k = |f: &str| format!("foundation.zone[{i}].{f}");
            if s.foundation.model != FoundationModel::Winkler {
                return fail(
                    k("outline"),
                    fmt_points(&z.outline),
                    "[[foundation.zone]] sets a Winkler modulus: it applies to model = \"winkler\" only",
                );
            }
            zone_polygon(&k("outline"), &z.outline, &outer, gtol, "a foundation zone")?;
            match z.modulus {
                None => {
                    return fail(
                        k("outline"),
                        fmt_points(&z.outline),
                        "the foundation zone sets nothing: give its modulus",
                    )
                }
                Some(m) => positive(&k("modulus"), m, "the zone's Winkler modulus")?,
            }
        }
        let area = PlateArea {
            outer,
            holes,
            tol: mirror_tolerance(s).max(1e-12 * extent),
            centred: p.outline.is_empty(),
            bbox,
        };
        let bounds = &area;

        // [mesh]
        let m = &s.mesh;
        match m.size {
            Some(h) => {
                if m.nx != 0 || m.ny != 0 {
                    return fail(
                        "mesh.size",
                        fmt_num(h),
                        "`size` and nx, ny both set the mesh: give one of them",
                    );
                }
                if !(h.is_finite() && h > 0.0) {
                    return fail(
                        "mesh.size",
                        fmt_num(h),
                        "the target element size must be a finite number > 0",
                    );
                }
                for (i, r) in m.refine.iter().enumerate() {
                    let k = |f: &str| format!("mesh.refine[{i}].{f}");
                    let rp = polygon(&k("outline"), &r.outline)?;
                    if !(r.size.is_finite() && r.size > 0.0) {
                        return fail(
                            k("size"),
                            fmt_num(r.size),
                            "the target element size must be a finite number > 0",
                        );
                    }
                    let b = rp.bbox();
                    if b[1] < bbox[0] || b[0] > bbox[1] || b[3] < bbox[2] || b[2] > bbox[3] {
                        return fail(
                            k("outline"),
                            fmt_points(&r.outline),
                            "the refined region lies outside the plate",
                        );
                    }
                }
                // the grid's size before any work: the lines are counted per axis (1-D, cheap)
                // and refused beyond MAX_ELEMENTS_PER_AXIS before any is built
                crate::model::Layout::axes(s).map_err(|e| SceneError::new(e.key, e.value, e.message))?;
            }
            None => {
                if !m.refine.is_empty() {
                    return fail(
                        "mesh.refine",
                        "",
                        "[[mesh.refine]] grades a mesh given by `size`: set mesh.size instead of nx, ny",
                    );
                }
                count("mesh.nx", m.nx, 1, MAX_ELEMENTS_PER_AXIS, "the number of elements along x")?;
                count("mesh.ny", m.ny, 1, MAX_ELEMENTS_PER_AXIS, "the number of elements along y")?;
                for (key, n, mirrors, half) in [
                    ("mesh.nx", m.nx, m.symmetry.mirrors_x(), "x ≥ 0"),
                    ("mesh.ny", m.ny, m.symmetry.mirrors_y(), "y ≥ 0"),
                ] {
                    if mirrors && n % 2 != 0 {
                        return fail(
                            key,
                            n.to_string(),
                            format!(
                                "must be even with symmetry = \"{}\", which models the half {half} \
                                 (or use symmetry = \"auto\", which halves only even counts)",
                                m.symmetry
                            ),
                        );
                    }
                }
            }
        }

        // [foundation]
        let f = &s.foundation;
        match f.model {
            FoundationModel::Winkler => {
                positive("foundation.modulus", f.modulus, "the Winkler modulus")?;
            }
            FoundationModel::HalfSpace => {
                positive("foundation.young", f.young, "the half-space's Young's modulus")?;
                half_space_poisson("foundation.poisson", f.poisson)?;
                if f.interpolation != crate::scene::Interpolation::Consistent {
                    return fail(
                        "foundation.interpolation",
                        fmt_str(f.interpolation.as_str()),
                        "applies to model = \"winkler\" only: the half-space flexibility is the \
                         consistent (Galerkin) one",
                    );
                }
            }
            FoundationModel::None => {}
        }

        // [[support]]
        let mut seen: HashMap<Edge, usize> = HashMap::new();
        for (i, sup) in s.supports.iter().enumerate() {
            match sup.at {
                SupportAt::Edge(edge) => {
                    if s.has_outline() {
                        return fail(
                            format!("support[{i}].edge"),
                            fmt_str(edge.as_str()),
                            "`edge` names a side of an lx × ly plate; on a plate.outline give the \
                             supported stretch by `from` and `to` (points on the outline)",
                        );
                    }
                    if let Some(j) = seen.insert(edge, i) {
                        return fail(
                            format!("support[{i}].edge"),
                            fmt_str(edge.as_str()),
                            format!("edge \"{edge}\" is already supported by support[{j}]; each edge at most once"),
                        );
                    }
                }
                SupportAt::Stretch { from, to } => {
                    let k = format!("support[{i}].to");
                    let straight = (from[0] == to[0]) != (from[1] == to[1]);
                    if !straight {
                        return fail(
                            k,
                            fmt_pair(to),
                            format!(
                                "a supported stretch runs along one straight, axis-parallel part of the outline: \
                                 from {} to {} is {} (use one [[support]] per straight stretch)",
                                fmt_pair(from),
                                fmt_pair(to),
                                if from == to { "a single point" } else { "not parallel to x or y" }
                            ),
                        );
                    }
                    if !area.outer.segment_on_boundary(from, to, gtol) {
                        return fail(
                            k,
                            fmt_pair(to),
                            format!(
                                "the stretch from {} to {} is not on the plate's outline (supports hold the \
                                 outer boundary; an opening's edges are free)",
                                fmt_pair(from),
                                fmt_pair(to)
                            ),
                        );
                    }
                }
            }
        }
        if f.model == FoundationModel::None && s.piles.is_empty() {
            if s.supports.is_empty() {
                return fail(
                    "foundation.model",
                    fmt_str("none"),
                    "a free plate without foundation has no equilibrium: add a [[support]], \
                     [[pile]]s or a foundation",
                );
            }
            let clamped = s.supports.iter().any(|x| x.kind == SupportKind::Clamped);
            if !clamped && s.supports.len() == 1 {
                let (key, value) = match s.supports[0].at {
                    SupportAt::Edge(e) => ("support[0].edge", fmt_str(e.as_str())),
                    SupportAt::Stretch { to, .. } => ("support[0].to", fmt_pair(to)),
                };
                return fail(
                    key,
                    value,
                    "a plate without foundation on a single simply supported edge is a \
                     mechanism (it rotates about that edge): add a support or a foundation",
                );
            }
        }

        // [[load]]
        if s.loads.is_empty() && s.columns.is_empty() && !s.has_self_weight() {
            return fail("load", "", "at least one [[load]] or [[column]] (or a plate.density) is required");
        }
        if s.loads.len() > MAX_ITEMS {
            return fail("load", "", format!("at most {MAX_ITEMS} [[load]] tables are allowed"));
        }
        for (i, load) in s.loads.iter().enumerate() {
            let k = |f: &str| format!("load[{i}].{f}");
            match *load {
                Load::Point { x, y, force } => {
                    bounds.xy(&format!("load[{i}]"), x, y, "the point load")?;
                    nonzero(&k("force"), force, "the force")?;
                }
                Load::Uniform { pressure } => nonzero(&k("pressure"), pressure, "the pressure")?,
                Load::Patch { x, y, pressure } => {
                    for (name, r, ok, range) in [
                        ("x", x, bounds.x_ok(x[0]) && bounds.x_ok(x[1]), bounds.x_range()),
                        ("y", y, bounds.y_ok(y[0]) && bounds.y_ok(y[1]), bounds.y_range()),
                    ] {
                        if r[0].partial_cmp(&r[1]) != Some(std::cmp::Ordering::Less) {
                            return fail(
                                k(name),
                                fmt_pair(r),
                                format!(
                                    "the patch needs {name}0 < {name}1 (write [{name}0, {name}1] \
                                     in increasing order, finite, of non-zero width)"
                                ),
                            );
                        }
                        if !ok {
                            return fail(
                                k(name),
                                fmt_pair(r),
                                format!("the patch must lie inside the plate: {name} in {range}"),
                            );
                        }
                    }
                    // a patch must cover some of the plate (not only an opening or a notch)
                    let on_plate = area.outer.clipped_area([x[0], x[1], y[0], y[1]])
                        - area.holes.iter().map(|h| h.clipped_area([x[0], x[1], y[0], y[1]])).sum::<f64>();
                    if on_plate.is_nan() || on_plate <= 1e-12 * (x[1] - x[0]) * (y[1] - y[0]) {
                        return fail(
                            k("x"),
                            fmt_pair(x),
                            "the patch covers no part of the plate (it lies in an opening or outside the \
                             outline): it would apply no load",
                        );
                    }
                    nonzero(&k("pressure"), pressure, "the pressure")?;
                }
                Load::Line { from, to, force } => {
                    bounds.point(&k("from"), from, "the line load's start point")?;
                    bounds.point(&k("to"), to, "the line load's end point")?;
                    if from == to {
                        return fail(
                            k("to"),
                            fmt_pair(to),
                            "a line load needs two distinct points: `to` equals `from` (a zero length \
                             line carries no load; use a point load)",
                        );
                    }
                    if !bounds.covers_segment(from, to) {
                        return fail(
                            k("to"),
                            fmt_pair(to),
                            format!(
                                "the line from {} to {} leaves the plate (it crosses an opening or a notch): \
                                 a wall stands on the plate; split it at the opening",
                                fmt_pair(from),
                                fmt_pair(to)
                            ),
                        );
                    }
                    if !(force[0].is_finite() && force[1].is_finite()) || force == [0.0, 0.0] {
                        return fail(
                            k("force"),
                            if force[0] == force[1] { fmt_num(force[0]) } else { fmt_pair(force) },
                            "the force per unit length must be finite and not zero at both ends",
                        );
                    }
                }
                Load::EdgeMoment { edge, moment } => {
                    nonzero(&k("moment"), moment, "the edge moment")?;
                    if s.has_outline() {
                        return fail(
                            k("edge"),
                            fmt_str(edge.as_str()),
                            "an edge moment acts along a side of an lx × ly plate; a plate.outline has no \
                             named sides (not supported on outlines yet)",
                        );
                    }
                    if s.supports.iter().any(|x| x.edge_of() == Some(edge) && x.kind == SupportKind::Clamped)
                    {
                        return fail(
                            k("edge"),
                            fmt_str(edge.as_str()),
                            "an edge moment on a clamped edge does nothing (the clamp takes it): \
                             use a simply supported or free edge",
                        );
                    }
                }
            }
        }

        s.validate_columns_and_piles(bounds)?;

        // [[probe]]
        if s.probes.len() > MAX_ITEMS {
            return fail("probe", "", format!("at most {MAX_ITEMS} [[probe]] tables are allowed"));
        }
        let mut names: HashMap<&str, usize> = HashMap::new();
        for (i, pr) in s.probes.iter().enumerate() {
            name(&format!("probe[{i}].name"), &pr.name, "probe")?;
            if let Some(j) = names.insert(&pr.name, i) {
                return fail(
                    format!("probe[{i}].name"),
                    fmt_str(&pr.name),
                    format!("duplicate probe name, already used by probe[{j}]; names must be unique"),
                );
            }
            bounds.xy(&format!("probe[{i}]"), pr.x, pr.y, "the probe")?;
        }

        // [[profile]]
        if s.profiles.len() > MAX_ITEMS {
            return fail("profile", "", format!("at most {MAX_ITEMS} [[profile]] tables are allowed"));
        }
        let mut names: HashMap<&str, usize> = HashMap::new();
        for (i, pr) in s.profiles.iter().enumerate() {
            let k = |f: &str| format!("profile[{i}].{f}");
            name(&k("name"), &pr.name, "profile")?;
            if let Some(j) = names.insert(&pr.name, i) {
                return fail(
                    k("name"),
                    fmt_str(&pr.name),
                    format!("duplicate profile name, already used by profile[{j}]; names must be unique"),
                );
            }
            bounds.point(&k("from"), pr.from, "the start point")?;
            bounds.point(&k("to"), pr.to, "the end point")?;
            if pr.from == pr.to {
                return fail(
                    k("to"),
                    fmt_pair(pr.to),
                    "the end point must differ from the start point (`from`)",
                );
            }
            count(&k("points"), pr.points, 2, MAX_PROFILE_POINTS, "the number of profile points")?;
            // every sample point on the plate (a profile may not cross an opening or a notch)
            for j in 0..pr.points {
                let t = j as f64 / (pr.points - 1) as f64;
                let q = [pr.from[0] + t * (pr.to[0] - pr.from[0]), pr.from[1] + t * (pr.to[1] - pr.from[1])];
                if !bounds.covers(q) {
                    return fail(
                        k("to"),
                        fmt_pair(pr.to),
                        format!(
                            "the profile's point {j} at {} is off the plate (outside the outline or inside an \
                             opening); a profile must run on the plate: split it, or move its ends",
                            fmt_pair(q)
                        ),
                    );
                }
            }
        }

        // The layout: corners on the nx/ny grid, the grid's cell sizes for the derived checks.
        let layout =
            crate::model::layout::Layout::new(s).map_err(|e| SceneError::new(e.key, e.value, e.message))?;
        if layout.active_cells() == 0 {
            return fail("mesh", "", "the mesh has no element on the plate");
        }
        if f.model == FoundationModel::HalfSpace
            && f.pressure == crate::scene::Pressure::ConstantCollocation
            && (layout.x.uniform.is_none() || layout.y.uniform.is_none())
        {
            return fail(
                "foundation.pressure",
                fmt_str(f.pressure.as_str()),
                "centre collocation of the half-space is symmetric only on equal elements, and this \
                 mesh.size grid is graded: use pressure = \"constant\" (Galerkin) or \"bilinear\", or an \
                 equally spaced grid (nx, ny)",
            );
        }

        // Derived quantities (rigidities, element stiffnesses, load resultants) representable.
        check_derived(s, layout.x.min_width(), layout.y.min_width(), &layout)?;

        // An explicit symmetry must be a symmetry of the geometry, the supports and the loads.
        if s.mesh.symmetry != Symmetry::Auto {
            if s.mesh.symmetry.mirrors_x() {
                check_mirror(s, &layout, true, bounds.tol)?;
            }
            if s.mesh.symmetry.mirrors_y() {
                check_mirror(s, &layout, false, bounds.tol)?;
            }
        }
        Ok(())
    }
}
