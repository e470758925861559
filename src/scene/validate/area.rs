//! The plate's region for the inside tests (outline minus openings) and the polygon checks of
//! outlines, openings and zones.

use super::*;

/// The plate's region for the inside tests: its polygon minus the openings (closed: the
/// outline and the openings' edges belong to the plate).
pub(super) struct PlateArea {
    pub(super) outer: Polygon,
    pub(super) holes: Vec<Polygon>,
    pub(super) tol: f64,
    /// an lx/ly plate (messages give the coordinate ranges)
    pub(super) centred: bool,
    pub(super) bbox: [f64; 4],
}

impl PlateArea {
    pub(super) fn x_ok(&self, x: f64) -> bool {
        x.is_finite() && x >= self.bbox[0] - self.tol && x <= self.bbox[1] + self.tol
    }
    pub(super) fn y_ok(&self, y: f64) -> bool {
        y.is_finite() && y >= self.bbox[2] - self.tol && y <= self.bbox[3] + self.tol
    }
    pub(super) fn x_range(&self) -> String {
        format!("[{}, {}]", fmt_num(self.bbox[0]), fmt_num(self.bbox[1]))
    }
    pub(super) fn y_range(&self) -> String {
        format!("[{}, {}]", fmt_num(self.bbox[2]), fmt_num(self.bbox[3]))
    }
    /// On the plate: inside or on the outline, not strictly inside an opening.
    pub(super) fn covers(&self, p: [f64; 2]) -> bool {
        p[0].is_finite()
            && p[1].is_finite()
            && self.outer.covers(p, self.tol)
            && self.holes.iter().all(|h| h.classify(p, self.tol) != crate::geometry::Location::Inside)
    }
    /// Where a point must be, for the messages.
    pub(super) fn where_(&self) -> String {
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
    pub(super) fn covers_segment(&self, a: [f64; 2], b: [f64; 2]) -> bool {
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
    pub(super) fn rect_on_plate(&self, r: [f64; 4]) -> (f64, f64) {
        let on = self.outer.clipped_area(r) - self.holes.iter().map(|h| h.clipped_area(r)).sum::<f64>();
        (on, (r[1] - r[0]) * (r[3] - r[2]))
    }
    pub(super) fn point(&self, key: &str, p: [f64; 2], what: &str) -> Res {
        if self.covers(p) {
            Ok(())
        } else {
            fail(key, fmt_pair(p), format!("{what} must lie {}", self.where_()))
        }
    }
    /// A point given by two keys `{base}.x`, `{base}.y`: the key that is out of the bounding box,
    /// else the table itself (inside the box but off the plate).
    pub(super) fn xy(&self, base: &str, x: f64, y: f64, what: &str) -> Res {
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
pub(super) fn polygon(key: &str, points: &[[f64; 2]]) -> Result<Polygon, SceneError> {
    Polygon::new(points).map_err(|e| SceneError::new(key, fmt_points(points), e.to_string()))
}

/// A zone's polygon (key `key`), checked, and inside the plate's outline (closed: it may cross
/// an opening, with no effect there).
pub(super) fn zone_polygon(key: &str, points: &[[f64; 2]], outer: &Polygon, tol: f64, what: &str) -> Res {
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
pub(super) fn fmt_points(points: &[[f64; 2]]) -> String {
    crate::truncate::truncate(&crate::scene::write::fmt_points(points), 200)
}
