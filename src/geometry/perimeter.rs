//! The basic control perimeter of punching under a column (EN 1992-1-1 §6.4.2) and the integral
//! of a contact-pressure field over the region it encloses.
//!
//! **Region.** For a rectangular footprint $[x_0, x_1] \times [y_0, y_1]$ with sides
//! $b_x = x_1 - x_0 \ge 0$, $b_y = y_1 - y_0 \ge 0$ (both zero for a point column), the basic
//! control perimeter lies at distance $a$ from the footprint (EN 1992-1-1: $a = 2d$). The
//! *control region* is the closed set of points within $a$ of the footprint (its Minkowski sum
//! with a disc of radius $a$): the footprint, four rectangles of depth $a$ along its sides and
//! four quarter discs of radius $a$ at its corners, which overlap only on their boundaries. So
//!
//! $$ A = b_x b_y + 2a(b_x + b_y) + \pi a^2, \qquad u_1 = 2(b_x + b_y) + 2\pi a, $$
//!
//! and the region is symmetric about the footprint's centre $(x_c, y_c)$, which is therefore its
//! centroid: $\int x\,dA = A x_c$, $\int y\,dA = A y_c$.
//!
//! **Field.** The pressure is given on a rectilinear grid (lines strictly increasing, not
//! necessarily equally spaced), some of whose cells may be missing (openings, cells off the
//! plate), either bilinear in each cell (values at the vertices) or constant per cell. It is
//! zero on missing cells and outside the grid. [`integrate`] returns $\int p\,dA$ and the area
//! over the region intersected with the existing cells.
//!
//! **Rectangles** (the footprint and the four strips). Each cell is clipped to each rectangle;
//! on a rectangle a bilinear $p = c_0 + c_1 s + c_2 t + c_3 s t$ ($s$, $t$ the cell's local
//! coordinates) integrates to its area times its value at the rectangle's centre (the mean of
//! $st$ over a rectangle is the product of the means of $s$ and $t$): exact to round-off.
//!
//! **Quarter discs.** In the quadrant's frame $u = \pm(x - x_k) \ge 0$, $v = \pm(y - y_k) \ge 0$
//! about the corner $(x_k, y_k)$, a cell clipped to $[0, a]^2$ is $[u_0, u_1] \times [v_0, v_1]$.
//! Where $u \le u_c = \sqrt{a^2 - v_1^2}$ the circle passes above the cell, so that part is the
//! whole rectangle $[u_0, \min(u_1, u_c)] \times [v_0, v_1]$ (exact as above). The rest,
//! $u \in [\max(u_0, u_c), \min(u_1, u_e)]$ with $u_e = \sqrt{a^2 - v_0^2}$, has
//! $v \in [v_0, \sqrt{a^2 - u^2}]$: the inner integral in $v$ of a function linear in $v$ is
//! exact (length times the value at the midpoint), and the outer one is taken in the angle
//! $u = a \sin\theta$,
//!
//! $$ \int g\bigl(u, \sqrt{a^2 - u^2}\bigr)\,du = \int g(a\sin\theta, a\cos\theta)\,a\cos\theta\,d\theta, $$
//!
//! where the square root (singular in slope at $u = a$) has become $a\cos\theta$ and the
//! integrand is a trigonometric polynomial of degree at most 4. [`GAUSS_POINTS`]-point
//! Gauss–Legendre on an interval of at most $\pi/2$ leaves an error bound below $10^{-30}$ of
//! the integrand's scale: the quarter discs are exact to round-off as well. The angles at the
//! ends are taken from both coordinates of the end point on the circle
//! ($\theta = \operatorname{atan2}(u, v)$, with $a^2 - u^2$ formed as $(a - u)(a + u)$), which
//! stays accurate where the circle is nearly tangent to a grid line.
//!
//! **Point values** (pile forces): [`sum_points`] adds the values of the points in the closed
//! region, with a tolerance of $10^{-9}(a + \max(b_x, b_y))$.
//!
//! **Degenerate input.** $a = 0$ leaves the footprint; a point footprint with $a > 0$ is a disc.
//! A region with a coordinate that is not finite, a negative distance or a reversed footprint,
//! and a grid whose lines are not finite and strictly increasing or whose slices have the wrong
//! lengths, give NaN; a grid with fewer than two lines along an axis has no cells and gives 0.

use std::f64::consts::PI;
use std::sync::OnceLock;

/// The number of Gauss–Legendre points on each curved piece of a quarter disc.
pub const GAUSS_POINTS: usize = 20;

/// The region within [`ControlRegion::distance`] of a rectangular column footprint: the area enclosed by
/// the basic control perimeter $u_1$ of EN 1992-1-1 §6.4.2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlRegion {
    /// The column footprint `[x0, x1, y0, y1]` (x0 ≤ x1, y0 ≤ y1; equal for a point column).
    pub footprint: [f64; 4],
    /// The distance $a \ge 0$ of the control perimeter from the footprint (EN 1992-1-1: $2d$).
    pub distance: f64,
}

impl ControlRegion {
    /// The enclosed area $b_x b_y + 2a(b_x + b_y) + \pi a^2$.
    pub fn area(&self) -> f64 {
        let (bx, by, a) = self.sides();
        bx * by + 2.0 * a * (bx + by) + PI * a * a
    }

    /// The length of the control perimeter $u_1 = 2(b_x + b_y) + 2\pi a$.
    pub fn perimeter(&self) -> f64 {
        let (bx, by, a) = self.sides();
        2.0 * (bx + by) + 2.0 * PI * a
    }

    /// Whether the closed region contains `p` (distance to the footprint at most $a$, exactly);
    /// false for a point that is not finite and for an invalid region.
    pub fn contains(&self, p: [f64; 2]) -> bool {
        self.within(p, 0.0)
    }

    /// The bounding box `[x0 − a, x1 + a, y0 − a, y1 + a]`.
    pub fn bbox(&self) -> [f64; 4] {
        let ([x0, x1, y0, y1], a) = (self.footprint, self.distance);
        [x0 - a, x1 + a, y0 - a, y1 + a]
    }

    /// `(b_x, b_y, a)`.
    fn sides(&self) -> (f64, f64, f64) {
        let [x0, x1, y0, y1] = self.footprint;
        (x1 - x0, y1 - y0, self.distance)
    }

    /// Finite coordinates, x0 ≤ x1, y0 ≤ y1, a ≥ 0.
    fn valid(&self) -> bool {
        let [x0, x1, y0, y1] = self.footprint;
        self.footprint.iter().all(|v| v.is_finite())
            && self.distance.is_finite()
            && x0 <= x1
            && y0 <= y1
            && self.distance >= 0.0
    }

    /// Whether `p` lies within `a + tol` of the footprint.
    fn within(&self, p: [f64; 2], tol: f64) -> bool {
        if !(self.valid() && p[0].is_finite() && p[1].is_finite()) {
            return false;
        }
        let [x0, x1, y0, y1] = self.footprint;
        let dx = (x0 - p[0]).max(p[0] - x1).max(0.0);
        let dy = (y0 - p[1]).max(p[1] - y1).max(0.0);
        dx.hypot(dy) <= self.distance + tol
    }

    /// The five rectangles `[x0, x1, y0, y1]`: footprint, left, right, bottom and top strips.
    fn rectangles(&self) -> [[f64; 4]; 5] {
        let ([x0, x1, y0, y1], a) = (self.footprint, self.distance);
        [
            [x0, x1, y0, y1],
            [x0 - a, x0, y0, y1],
            [x1, x1 + a, y0, y1],
            [x0, x1, y0 - a, y0],
            [x0, x1, y1, y1 + a],
        ]
    }

    /// The four quarter discs: centre and the signs of the quadrant `(σx, σy)`.
    fn corners(&self) -> [([f64; 2], f64, f64); 4] {
        let [x0, x1, y0, y1] = self.footprint;
        [([x0, y0], -1.0, -1.0), ([x1, y0], 1.0, -1.0), ([x0, y1], -1.0, 1.0), ([x1, y1], 1.0, 1.0)]
    }
}

/// How a [`GridField`] gives its values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FieldKind<'a> {
    /// Values at the grid vertices, index `j * xs.len() + i`; bilinear inside each cell.
    Bilinear(&'a [f64]),
    /// One value per cell, index `j * (xs.len() - 1) + i`; constant inside each cell.
    PerCell(&'a [f64]),
}

/// A pressure field on a rectilinear grid, zero on missing cells and outside the grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridField<'a> {
    /// The grid lines along x, strictly increasing.
    pub xs: &'a [f64],
    /// The grid lines along y, strictly increasing.
    pub ys: &'a [f64],
    /// Which cells exist, index `j * (xs.len() - 1) + i` (x fastest); empty: all cells exist.
    pub cells: &'a [bool],
    /// The values.
    pub kind: FieldKind<'a>,
}

/// `(∫ p dA, area)` over the control region intersected with the existing cells of the grid:
/// the rectangles exactly, the quarter discs by the angle substitution and [`GAUSS_POINTS`]-point
/// Gauss–Legendre (module doc), both to round-off. NaN for an invalid region or grid, 0 for a
/// grid without cells.
pub fn integrate(field: &GridField, region: &ControlRegion) -> (f64, f64) {
    let nan = (f64::NAN, f64::NAN);
    if !region.valid() {
        return nan;
    }
    let (xs, ys) = (field.xs, field.ys);
    if xs.len() < 2 || ys.len() < 2 {
        return (0.0, 0.0);
    }
    let (nx, ny) = (xs.len() - 1, ys.len() - 1);
    let lines_ok = |l: &[f64]| l.iter().all(|v| v.is_finite()) && l.windows(2).all(|w| w[0] < w[1]);
    let values_ok = match field.kind {
        FieldKind::Bilinear(v) => v.len() == xs.len() * ys.len(),
        FieldKind::PerCell(v) => v.len() == nx * ny,
    };
    if !(lines_ok(xs)
        && lines_ok(ys)
        && values_ok
        && (field.cells.is_empty() || field.cells.len() == nx * ny))
    {
        return nan;
    }
    let exists = |i: usize, j: usize| field.cells.is_empty() || field.cells[j * nx + i];
    let cell = |i: usize, j: usize| {
        let c = match field.kind {
            FieldKind::Bilinear(v) => {
                let at = |i: usize, j: usize| v[j * xs.len() + i];
                let (f00, f10, f01, f11) = (at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1));
                [f00, f10 - f00, f01 - f00, f11 - f10 - f01 + f00]
            }
            FieldKind::PerCell(v) => [v[j * nx + i], 0.0, 0.0, 0.0],
        };
        Cell { x: xs[i], y: ys[j], hx: xs[i + 1] - xs[i], hy: ys[j + 1] - ys[j], c }
    };
    // the cells [first, last) along one axis that can meet the interval [lo, hi]
    let span = |l: &[f64], lo: f64, hi: f64| {
        (l.partition_point(|&v| v <= lo).saturating_sub(1), l.partition_point(|&v| v < hi).min(l.len() - 1))
    };
    let (mut integral, mut area) = (Sum::default(), Sum::default());

    for r in region.rectangles() {
        if !(r[1] > r[0] && r[3] > r[2]) {
            continue;
        }
        let ((i0, i1), (j0, j1)) = (span(xs, r[0], r[1]), span(ys, r[2], r[3]));
        for j in j0..j1 {
            for i in i0..i1 {
                let (x0, x1) = (xs[i].max(r[0]), xs[i + 1].min(r[1]));
                let (y0, y1) = (ys[j].max(r[2]), ys[j + 1].min(r[3]));
                if !(x1 > x0 && y1 > y0 && exists(i, j)) {
                    continue;
                }
                let w = (x1 - x0) * (y1 - y0);
                integral.add(w * cell(i, j).at(0.5 * (x0 + x1), 0.5 * (y0 + y1)));
                area.add(w);
            }
        }
    }

    let a = region.distance;
    if a > 0.0 {
        let rule = gauss_legendre();
        for ([cx, cy], sx, sy) in region.corners() {
            let (xlo, xhi) = if sx > 0.0 { (cx, cx + a) } else { (cx - a, cx) };
            let (ylo, yhi) = if sy > 0.0 { (cy, cy + a) } else { (cy - a, cy) };
            let ((i0, i1), (j0, j1)) = (span(xs, xlo, xhi), span(ys, ylo, yhi));
            // the quadrant's frame back to the plane
            let to_x = |u: f64| cx + sx * u;
            let to_y = |v: f64| cy + sy * v;
            for j in j0..j1 {
                for i in i0..i1 {
                    let (ua, ub) =
                        if sx > 0.0 { (xs[i] - cx, xs[i + 1] - cx) } else { (cx - xs[i + 1], cx - xs[i]) };
                    let (va, vb) =
                        if sy > 0.0 { (ys[j] - cy, ys[j + 1] - cy) } else { (cy - ys[j + 1], cy - ys[j]) };
                    let (u0, u1) = (ua.max(0.0), ub.min(a));
                    let (v0, v1) = (va.max(0.0), vb.min(a));
                    if !(u1 > u0 && v1 > v0 && u0.hypot(v0) < a && exists(i, j)) {
                        continue;
                    }
                    let f = cell(i, j);
                    // below the circle over the whole height [v0, v1]: a rectangle
                    let uc = ((a - v1) * (a + v1)).sqrt();
                    let um = u1.min(uc);
                    if um > u0 {
                        let w = (um - u0) * (v1 - v0);
                        integral.add(w * f.at(to_x(0.5 * (u0 + um)), to_y(0.5 * (v0 + v1))));
                        area.add(w);
                    }
                    // under the arc: v in [v0, a cos θ], u = a sin θ
                    let ue = ((a - v0) * (a + v0)).sqrt();
                    let (us, uf) = (u0.max(uc), u1.min(ue));
                    if uf > us {
                        let on_circle = |u: f64| u.atan2(((a - u) * (a + u)).sqrt());
                        let ts = if u0 > uc { on_circle(u0) } else { uc.atan2(v1) };
                        let te = if u1 < ue { on_circle(u1) } else { ue.atan2(v0) };
                        let (mid, half) = (0.5 * (ts + te), 0.5 * (te - ts));
                        let (mut pint, mut aint) = (0.0, 0.0);
                        for &(xi, w) in rule {
                            let (sin, cos) = (mid + half * xi).sin_cos();
                            let top = a * cos;
                            let dv = (top - v0).max(0.0) * w * a * cos;
                            pint += dv * f.at(to_x(a * sin), to_y(0.5 * (v0 + top)));
                            aint += dv;
                        }
                        integral.add(half * pint);
                        area.add(half * aint);
                    }
                }
            }
        }
    }
    (integral.value(), area.value())
}

/// The sum of the values of the points in the closed region, within a tolerance of
/// $10^{-9}(a + \max(b_x, b_y))$ (pile forces inside the control perimeter). Points that are not
/// finite are not in the region; NaN for an invalid region.
pub fn sum_points(points: &[([f64; 2], f64)], region: &ControlRegion) -> f64 {
    if !region.valid() {
        return f64::NAN;
    }
    let (bx, by, a) = region.sides();
    let tol = 1e-9 * (a + bx.max(by));
    let mut s = Sum::default();
    for &(p, v) in points {
        if region.within(p, tol) {
            s.add(v);
        }
    }
    s.value()
}

/// One cell's field $c_0 + c_1 s + c_2 t + c_3 s t$ in its local coordinates
/// $s = (x - x_i)/h_x$, $t = (y - y_j)/h_y$.
struct Cell {
    x: f64,
    y: f64,
    hx: f64,
    hy: f64,
    c: [f64; 4],
}

impl Cell {
    fn at(&self, x: f64, y: f64) -> f64 {
        let (s, t) = ((x - self.x) / self.hx, (y - self.y) / self.hy);
        self.c[0] + self.c[1] * s + (self.c[2] + self.c[3] * s) * t
    }
}

/// Neumaier's compensated sum: the sum over many cells stays at round-off of the total.
#[derive(Default)]
struct Sum {
    s: f64,
    c: f64,
}

impl Sum {
    fn add(&mut self, v: f64) {
        let t = self.s + v;
        self.c += if self.s.abs() >= v.abs() { (self.s - t) + v } else { (v - t) + self.s };
        self.s = t;
    }

    fn value(&self) -> f64 {
        self.s + self.c
    }
}

/// The [`GAUSS_POINTS`]-point Gauss–Legendre rule on [−1, 1], `(node, weight)`: the roots of
/// $P_n$ by Newton's method from Tricomi's estimate, weights $2 / ((1 - x^2) P_n'(x)^2)$.
fn gauss_legendre() -> &'static [(f64, f64); GAUSS_POINTS] {
    static RULE: OnceLock<[(f64, f64); GAUSS_POINTS]> = OnceLock::new();
    RULE.get_or_init(|| {
        let n = GAUSS_POINTS;
        // P_n(x) and P_n'(x) by the three-term recurrence
        let legendre = |x: f64| {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let k = k as f64;
                let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                (p0, p1) = (p1, p2);
            }
            (p1, n as f64 * (x * p1 - p0) / (x * x - 1.0))
        };
        let mut rule = [(0.0, 0.0); GAUSS_POINTS];
        for i in 0..n.div_ceil(2) {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            for _ in 0..100 {
                let (p, dp) = legendre(x);
                let dx = p / dp;
                x -= dx;
                if dx.abs() <= 1e-16 {
                    break;
                }
            }
            let (_, dp) = legendre(x);
            let w = 2.0 / ((1.0 - x * x) * dp * dp);
            rule[i] = (-x, w);
            rule[n - 1 - i] = (x, w);
        }
        rule
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `n` equally spaced lines from `lo` to `hi`.
    fn uniform(lo: f64, hi: f64, n: usize) -> Vec<f64> {
        (0..n).map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64).collect()
    }

    /// `n` lines from `lo` to `hi`, each spacing `ratio` times the previous one.
    fn graded(lo: f64, hi: f64, n: usize, ratio: f64) -> Vec<f64> {
        let steps: Vec<f64> = (0..n - 1).map(|k| ratio.powi(k as i32)).collect();
        let total: f64 = steps.iter().sum();
        let mut lines = vec![lo];
        let mut acc = 0.0;
        for s in &steps[..n - 2] {
            acc += s;
            lines.push(lo + (hi - lo) * acc / total);
        }
        lines.push(hi);
        lines
    }

    /// The vertex values of `f` on the grid `xs × ys` (x fastest).
    fn at_vertices(xs: &[f64], ys: &[f64], f: impl Fn(f64, f64) -> f64) -> Vec<f64> {
        ys.iter().flat_map(|&y| xs.iter().map(move |&x| (x, y))).map(|(x, y)| f(x, y)).collect()
    }

    fn rel(got: f64, want: f64) -> f64 {
        (got - want).abs() / want.abs()
    }

    fn bilinear<'a>(xs: &'a [f64], ys: &'a [f64], v: &'a [f64]) -> GridField<'a> {
        GridField { xs, ys, cells: &[], kind: FieldKind::Bilinear(v) }
    }

    #[test]
    fn gauss_rule_is_exact_to_degree_39() {
        // An n-point Gauss–Legendre rule integrates polynomials of degree 2n − 1 exactly:
        // ∫ x^k over [−1, 1] is 2/(k + 1) for even k, 0 for odd k. The nodes come from Newton's
        // method, so the sums are at round-off: 1e-14 on values of order 1 (a few ulps times
        // the 20 terms).
        let rule = gauss_legendre();
        for k in 0..2 * GAUSS_POINTS {
            let got: f64 = rule.iter().map(|&(x, w)| w * x.powi(k as i32)).sum();
            let want = if k % 2 == 0 { 2.0 / (k as f64 + 1.0) } else { 0.0 };
            assert!((got - want).abs() < 1e-14, "degree {k}: {got} vs {want}");
        }
        assert!(
            rule.windows(2).all(|w| w[0].0 < w[1].0) && rule.iter().all(|&(x, w)| x.abs() < 1.0 && w > 0.0)
        );
    }

    #[test]
    fn unit_field_integrates_to_the_rounded_rectangle_area() {
        // p ≡ 1: both returned values are the area bx·by + 2a(bx + by) + πa² of the region (the
        // Minkowski sum of the footprint with a disc). The rectangles are exact and the quarter
        // discs are at round-off (module doc), so 1e-12 relative leaves a margin of about 1000
        // over the compensated sum of a few hundred cells. Grids: uniform, graded (lines not
        // aligned with the region), binary-aligned (lines through the footprint's edges and the
        // circle's centres, the circle tangent to lines), and a point footprint (πa²).
        let column = ControlRegion { footprint: [0.3, 0.7, -0.2, 0.4], distance: 0.45 };
        let point = ControlRegion { footprint: [0.5, 0.5, 0.1, 0.1], distance: 0.3 };
        let aligned = ControlRegion { footprint: [0.25, 0.75, 0.5, 1.0], distance: 0.375 };
        let grids = [
            (uniform(-1.0, 2.0, 37), uniform(-1.5, 1.5, 41)),
            (graded(-0.9, 1.7, 23, 1.13), graded(-1.2, 1.6, 31, 0.91)),
            (uniform(-1.0, 2.0, 25), uniform(-1.0, 2.0, 25)),
        ];
        for region in [column, point, aligned] {
            let (bx, by, a) = region.sides();
            let want = bx * by + 2.0 * a * (bx + by) + PI * a * a;
            assert!(rel(region.area(), want) < 1e-15);
            for (xs, ys) in &grids {
                let ones = vec![1.0; xs.len() * ys.len()];
                let (p, area) = integrate(&bilinear(xs, ys, &ones), &region);
                assert!(rel(p, want) < 1e-12 && rel(area, want) < 1e-12, "{region:?}: {p}, {area} vs {want}");
            }
        }
    }

    #[test]
    fn linear_field_integrates_to_the_first_moments() {
        // p = c0 + c1 x + c2 y is bilinear, so the grid represents it exactly and its integral
        // is c0·A + c1·Sx + c2·Sy. The region is symmetric about the footprint's centre
        // (xc, yc), its centroid, so Sx = A·xc, Sy = A·yc (module doc). Round-off only: 1e-12
        // relative. The footprint is off the origin so that the moments are not zero.
        let (c0, c1, c2) = (3.0, -0.7, 1.3);
        let region = ControlRegion { footprint: [2.0, 2.5, 1.0, 1.8], distance: 0.6 };
        let (xc, yc, area) = (2.25, 1.4, region.area());
        let want = c0 * area + c1 * area * xc + c2 * area * yc;
        for (xs, ys) in [
            (graded(1.0, 3.5, 29, 1.07), graded(0.1, 2.9, 19, 0.93)),
            (uniform(1.2, 3.3, 8), uniform(0.3, 2.5, 5)),
        ] {
            let v = at_vertices(&xs, &ys, |x, y| c0 + c1 * x + c2 * y);
            let (p, a) = integrate(&bilinear(&xs, &ys, &v), &region);
            assert!(rel(p, want) < 1e-12, "{p} vs {want}");
            assert!(rel(a, area) < 1e-12);
        }
    }

    #[test]
    fn xy_field_integrates_to_the_product_of_the_centre() {
        // p = x·y is bilinear (the grid represents it exactly, mixed term included). About the
        // centre (xc, yc) the region has both mirror symmetries, so ∫(x − xc)(y − yc) dA = 0 and
        // ∫xy dA = A·xc·yc: 0 for a region centred at the origin. The grids are not symmetric,
        // so the zero is not a cancellation built into the grid. Tolerance 1e-12 times the
        // integral's scale ∫|xy| dA ≤ A·max|x|·max|y|.
        let centred = ControlRegion { footprint: [-0.4, 0.4, -0.25, 0.25], distance: 0.5 };
        let shifted = ControlRegion { footprint: [0.6, 1.4, 0.75, 1.25], distance: 0.5 };
        for (region, xc, yc) in [(centred, 0.0, 0.0), (shifted, 1.0, 1.0)] {
            let b = region.bbox();
            let scale = region.area() * b[0].abs().max(b[1].abs()) * b[2].abs().max(b[3].abs());
            let want = region.area() * xc * yc;
            let (xs, ys) =
                (graded(b[0] - 0.4, b[1] + 0.1, 27, 1.09), graded(b[2] - 0.05, b[3] + 0.6, 33, 0.95));
            let v = at_vertices(&xs, &ys, |x, y| x * y);
            let (p, _) = integrate(&bilinear(&xs, &ys, &v), &region);
            assert!((p - want).abs() < 1e-12 * scale, "{p} vs {want}");
        }
    }

    #[test]
    fn missing_cells_remove_their_overlap() {
        // Footprint [0, 1]², a = 0.5, grid step 0.25. Hole 1: the cells x ∈ [−1, 0], y ∈ [0, 1],
        // which contain the whole left strip [−0.5, 0] × [0, 1] and nothing else of the region
        // (the quarter discs lie at y < 0 or y > 1); hole 2: the cell [0.5, 0.75] × [0.25, 0.5]
        // inside the footprint. So the area loses 0.5 + 1/16 and the integral of a linear field
        // loses the areas times the field at the two rectangles' centres (exact for a linear
        // field). Round-off only: 1e-12 relative.
        let region = ControlRegion { footprint: [0.0, 1.0, 0.0, 1.0], distance: 0.5 };
        let (xs, ys) = (uniform(-1.5, 2.5, 17), uniform(-1.5, 2.5, 17));
        let nx = xs.len() - 1;
        let mut cells = vec![true; nx * (ys.len() - 1)];
        for j in 0..ys.len() - 1 {
            for i in 0..nx {
                let (xm, ym) = (0.5 * (xs[i] + xs[i + 1]), 0.5 * (ys[j] + ys[j + 1]));
                let strip = (-1.0..0.0).contains(&xm) && (0.0..1.0).contains(&ym);
                let inner = (0.5..0.75).contains(&xm) && (0.25..0.5).contains(&ym);
                if strip || inner {
                    cells[j * nx + i] = false;
                }
            }
        }
        assert_eq!(cells.iter().filter(|&&c| !c).count(), 4 * 4 + 1);
        let p = |x: f64, y: f64| 2.0 + 0.5 * x - 0.3 * y;
        let v = at_vertices(&xs, &ys, p);
        let field = GridField { xs: &xs, ys: &ys, cells: &cells, kind: FieldKind::Bilinear(&v) };
        let (got, area) = integrate(&field, &region);
        let want_area = region.area() - 0.5 - 0.0625;
        let want = region.area() * p(0.5, 0.5) - 0.5 * p(-0.25, 0.5) - 0.0625 * p(0.625, 0.375);
        assert!(rel(area, want_area) < 1e-12, "{area} vs {want_area}");
        assert!(rel(got, want) < 1e-12, "{got} vs {want}");
    }

    #[test]
    fn per_cell_constants_weight_the_clipped_cell_areas() {
        // Footprint [0, 2]², a = 1; lines at the integers from −2 to 4 and at x = −0.5. Every
        // cell is inside the region, outside it, or holds a known part of a quarter disc: the
        // right discs lie in one cell each (π/4), the left ones are cut at u = 0.5 from their
        // centres into the circular segment ∫_{0.5}^{1} √(1 − u²) du = π/6 − √3/8 and the rest
        // π/12 + √3/8. Values differ from cell to cell, so a cell counted with another's
        // weight would show. Round-off only: 1e-12 relative.
        let region = ControlRegion { footprint: [0.0, 2.0, 0.0, 2.0], distance: 1.0 };
        let xs = [-2.0, -1.0, -0.5, 0.0, 1.0, 2.0, 3.0, 4.0];
        let ys = [-2.0, -1.0, 0.0, 1.0, 2.0, 3.0, 4.0];
        let (nx, ny) = (xs.len() - 1, ys.len() - 1);
        let value = |i: usize, j: usize| 1.0 + i as f64 + 7.0 * j as f64;
        let values: Vec<f64> = (0..ny).flat_map(|j| (0..nx).map(move |i| value(i, j))).collect();
        let segment = PI / 6.0 - 3f64.sqrt() / 8.0;
        // the part of cell [x0, x1] × [y0, y1] in the region, by hand
        let part = |x0: f64, x1: f64, y0: f64, y1: f64| -> f64 {
            let full = (x1 - x0) * (y1 - y0);
            let within = |lo: f64, hi: f64, a: f64, b: f64| a >= lo && b <= hi;
            if (within(-1.0, 3.0, x0, x1) && within(0.0, 2.0, y0, y1))
                || (within(0.0, 2.0, x0, x1) && within(-1.0, 3.0, y0, y1))
            {
                return full; // inside the cross of the footprint and the strips
            }
            let corner_y = (y0, y1) == (-1.0, 0.0) || (y0, y1) == (2.0, 3.0);
            match (x0, x1) {
                (2.0, 3.0) if corner_y => PI / 4.0,
                (-1.0, -0.5) if corner_y => segment,
                (-0.5, 0.0) if corner_y => PI / 4.0 - segment,
                _ => 0.0,
            }
        };
        let mut want = 0.0;
        let mut want_area = 0.0;
        for j in 0..ny {
            for i in 0..nx {
                let w = part(xs[i], xs[i + 1], ys[j], ys[j + 1]);
                want += value(i, j) * w;
                want_area += w;
            }
        }
        assert!(rel(want_area, region.area()) < 1e-15);
        let field = GridField { xs: &xs, ys: &ys, cells: &[], kind: FieldKind::PerCell(&values) };
        let (got, area) = integrate(&field, &region);
        assert!(rel(got, want) < 1e-12, "{got} vs {want}");
        assert!(rel(area, want_area) < 1e-12);
    }

    #[test]
    fn region_beyond_the_grid_counts_only_the_grid() {
        // A column near the plate's edge x = 0: footprint [0.2, 0.6] × [2, 3], a = 0.5, grid
        // [0, 4]². Of the left strip 0.2 × 1 remains, of each left quarter disc the part within
        // 0.2 of its centre, ∫_0^{0.2} √(a² − u²) du = (w√(a² − w²) + a²·asin(w/a))/2 at w = 0.2;
        // everything else is whole. Round-off only: 1e-12 relative. A region entirely off the
        // grid gives 0.
        let region = ControlRegion { footprint: [0.2, 0.6, 2.0, 3.0], distance: 0.5 };
        let (bx, by, a, w): (f64, f64, f64, f64) = (0.4, 1.0, 0.5, 0.2);
        let cut = 0.5 * (w * (a * a - w * w).sqrt() + a * a * (w / a).asin());
        let want = bx * by + a * by + w * by + 2.0 * a * bx + 0.5 * PI * a * a + 2.0 * cut;
        let (xs, ys) = (graded(0.0, 4.0, 41, 1.04), uniform(0.0, 4.0, 33));
        let ones = vec![1.0; xs.len() * ys.len()];
        let (p, area) = integrate(&bilinear(&xs, &ys, &ones), &region);
        assert!(rel(p, want) < 1e-12 && rel(area, want) < 1e-12, "{p}, {area} vs {want}");
        let away = ControlRegion { footprint: [-3.0, -2.0, 1.0, 2.0], distance: 0.5 };
        assert_eq!(integrate(&bilinear(&xs, &ys, &ones), &away), (0.0, 0.0));
    }

    #[test]
    fn perimeter_containment_bbox_and_point_sums() {
        // u1 = 2(bx + by) + 2πa (EN 1992-1-1 Fig. 6.13 for a rectangular column), to 1e-15
        // relative (one formula, a few roundings). Containment is closed and exact: with a = 5
        // the corner point (x1 + 3, y1 + 4) is at distance hypot(3, 4) = 5 exactly. The point
        // sum takes a pile on the perimeter within 1e-9·(a + max side) and skips one 1e-6
        // outside and a NaN position.
        let region = ControlRegion { footprint: [1.0, 3.0, -1.0, 0.0], distance: 5.0 };
        assert!(rel(region.perimeter(), 2.0 * 3.0 + 10.0 * PI) < 1e-15);
        assert_eq!(region.bbox(), [-4.0, 8.0, -6.0, 5.0]);
        assert!(region.contains([2.0, -0.5]));
        assert!(region.contains([8.0, -0.5]) && !region.contains([8.0 + 1e-12, -0.5]));
        assert!(region.contains([6.0, 4.0]) && !region.contains([6.0, 4.0 + 1e-12]));
        assert!(!region.contains([7.9, 4.9]), "inside the bounding box, outside the quarter disc");
        assert!(region.contains([-4.0, -1.0]) && region.contains([2.0, -6.0]));
        assert!(!region.contains([f64::NAN, 0.0]));
        let piles = [
            ([2.0, -0.5], 100.0),
            ([6.0, 4.0 + 1e-9], 10.0),
            ([8.0 + 1e-6, -0.5], 1000.0),
            ([f64::NAN, 0.0], 1e4),
            ([20.0, 20.0], 1e5),
        ];
        assert_eq!(sum_points(&piles, &region), 110.0);
        let point = ControlRegion { footprint: [0.0, 0.0, 0.0, 0.0], distance: 1.0 };
        assert!(rel(point.perimeter(), 2.0 * PI) < 1e-15 && rel(point.area(), PI) < 1e-15);
        assert!(point.contains([0.0, -1.0]) && point.contains([0.6, 0.0]) && !point.contains([0.75, 0.75]));
    }

    #[test]
    fn degenerate_inputs_do_not_panic() {
        // a = 0 leaves the footprint (exact: one rectangle per cell, 1e-12 relative); a region
        // or grid that is not a valid one gives NaN; a grid without cells gives 0.
        let (xs, ys) = (uniform(-1.0, 3.0, 9), uniform(-1.0, 3.0, 9));
        let ones = vec![1.0; xs.len() * ys.len()];
        let field = bilinear(&xs, &ys, &ones);
        let bare = ControlRegion { footprint: [0.1, 1.3, 0.2, 0.9], distance: 0.0 };
        let (p, area) = integrate(&field, &bare);
        assert!(rel(p, 1.2 * 0.7) < 1e-12 && rel(area, 1.2 * 0.7) < 1e-12);
        let point = ControlRegion { footprint: [0.5, 0.5, 0.5, 0.5], distance: 0.0 };
        assert_eq!(integrate(&field, &point), (0.0, 0.0));
        for bad in [
            ControlRegion { footprint: [0.0, 1.0, 0.0, 1.0], distance: f64::NAN },
            ControlRegion { footprint: [0.0, 1.0, 0.0, 1.0], distance: -0.1 },
            ControlRegion { footprint: [0.0, f64::INFINITY, 0.0, 1.0], distance: 0.5 },
            ControlRegion { footprint: [1.0, 0.0, 0.0, 1.0], distance: 0.5 },
            ControlRegion { footprint: [0.0, 1.0, 0.0, 1.0], distance: f64::INFINITY },
        ] {
            let (p, area) = integrate(&field, &bad);
            assert!(p.is_nan() && area.is_nan(), "{bad:?}");
            assert!(sum_points(&[([0.5, 0.5], 1.0)], &bad).is_nan());
            assert!(!bad.contains([0.5, 0.5]));
        }
        let region = ControlRegion { footprint: [0.0, 1.0, 0.0, 1.0], distance: 0.5 };
        assert_eq!(integrate(&bilinear(&[], &[], &[]), &region), (0.0, 0.0));
        assert_eq!(integrate(&bilinear(&[0.0], &[0.0, 1.0], &[1.0, 1.0]), &region), (0.0, 0.0));
        let short = &ones[1..];
        let descending = [1.0, 0.0];
        let nan_line = [0.0, f64::NAN, 2.0];
        for broken in [
            bilinear(&xs, &ys, short),
            GridField { xs: &xs, ys: &ys, cells: &[true; 3], kind: FieldKind::Bilinear(&ones) },
            GridField { xs: &xs, ys: &ys, cells: &[], kind: FieldKind::PerCell(&ones) },
            bilinear(&descending, &[0.0, 1.0], &[1.0; 4]),
            bilinear(&nan_line, &[0.0, 1.0], &[1.0; 6]),
        ] {
            let (p, area) = integrate(&broken, &region);
            assert!(p.is_nan() && area.is_nan());
        }
        assert_eq!(sum_points(&[], &region), 0.0);
    }

    #[test]
    fn random_grids_keep_the_moments_to_round_off() {
        // 500 random regions (point, line and rectangular footprints, a log-uniform over 0.01 to
        // 1) on random unsorted-then-sorted grids (2 to 62 lines per axis, so the circles cross
        // lines anywhere, from many cells per quarter disc to none), field p = 1 + 0.3x − 0.2y +
        // 0.1xy. By the two mirror symmetries about the centre (xc, yc), ∫p dA = A·p(xc, yc).
        // Measured worst: 8e-15 relative; asserted 1e-12 relative.
        let mut rng = crate::fuzz::gen::Rng::new(0x5eed_c0de);
        let p = |x: f64, y: f64| 1.0 + 0.3 * x - 0.2 * y + 0.1 * x * y;
        for _ in 0..500 {
            let (x0, y0) = (rng.uniform(0.0, 2.0), rng.uniform(0.0, 2.0));
            let bx = if rng.chance(0.2) { 0.0 } else { rng.unit() };
            let by = if rng.chance(0.2) { 0.0 } else { rng.unit() };
            let region =
                ControlRegion { footprint: [x0, x0 + bx, y0, y0 + by], distance: rng.log_uniform(0.01, 1.0) };
            let lines = |rng: &mut crate::fuzz::gen::Rng| {
                let n = rng.int(0, 60);
                let mut l: Vec<f64> = (0..n).map(|_| rng.uniform(-1.5, 4.5)).chain([-1.5, 4.5]).collect();
                l.sort_by(f64::total_cmp);
                l.dedup();
                l
            };
            let (xs, ys) = (lines(&mut rng), lines(&mut rng));
            let v = at_vertices(&xs, &ys, p);
            let (got, area) = integrate(&bilinear(&xs, &ys, &v), &region);
            let want = region.area() * p(x0 + 0.5 * bx, y0 + 0.5 * by);
            assert!(rel(area, region.area()) < 1e-12, "{region:?}: {area} vs {}", region.area());
            assert!(rel(got, want) < 1e-12, "{region:?}: {got} vs {want}");
        }
    }
}
