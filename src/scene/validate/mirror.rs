//! Mirror symmetry of supports, loads and columns about x = c or y = c: what an explicit
//! `symmetry` requires and what `"auto"` may exploit.

use super::*;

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
fn mirror_column(col: &crate::scene::Column, along_x: bool, c: f64) -> crate::scene::Column {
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
    let same_column = |a: &crate::scene::Column, b: &crate::scene::Column| {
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
        let twin = |q: &crate::scene::Pile| {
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

pub(super) fn mirror_tolerance(s: &Scene) -> f64 {
    1e-12 * s.plate.lx.abs().max(s.plate.ly.abs())
}

/// Refuses an explicit mirror (about x = c when `along_x`, else y = c) that the geometry, the
/// supports or the loads do not have.
pub(super) fn check_mirror(s: &Scene, layout: &crate::model::Layout, along_x: bool, tol: f64) -> Res {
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
