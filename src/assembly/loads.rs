//! The load vector R (eq. 20): consistent nodal loads of the scene's loads inside the modelled
//! region (point, uniform, patch, edge moment, line, column footprint or point force and couple,
//! self-weight), element by element; a point load on a symmetry plane counts half per plane.

use super::*;

/// The consistent load vector of element `e` (local DOF order): the sum of what every load of
/// the scene (the self-weight included) puts on that element, as assembled into $R$. For the
/// golden element data (src/golden/matrices.rs).
pub fn element_load(model: &Model, scene: &Scene, e: usize) -> DVector<f64> {
    let n = model.element.node_ref_coords().len() * model.dofs_per_node;
    let mut out = DVector::zeros(n);
    scene_loads(model, scene, &mut |k, fe| {
        if k == e {
            out += fe;
        }
    });
    out
}

/// Hand every load of the scene — its `[[load]]`s, its columns, the self-weight — element by
/// element to `sink` (the one pass both $R$ and [`element_load`] read); returns their vertical
/// resultant on the modelled part.
pub(super) fn scene_loads(model: &Model, scene: &Scene, sink: &mut dyn FnMut(usize, &DVector<f64>)) -> f64 {
    let mut total = 0.0;
    for load in scene.loads.iter() {
        total += add_load(model, load, sink);
    }
    for column in &scene.columns {
        total += add_column(model, column, sink);
    }
    total + add_self_weight(model, scene, sink)
}

/// The self-weight ρ g t of each element's material as a uniform pressure on it; returns its
/// resultant on the modelled part.
fn add_self_weight(model: &Model, scene: &Scene, sink: &mut dyn FnMut(usize, &DVector<f64>)) -> f64 {
    if scene.gravity <= 0.0 {
        return 0.0;
    }
    let mut total = 0.0;
    for (e, elem) in model.elements.iter().enumerate() {
        let p = model.densities[elem.material] * scene.gravity * model.material_of(elem).thickness;
        if p != 0.0 {
            sink(e, &model.element.pressure_load(&elem.rect, p, (-1.0, 1.0), (-1.0, 1.0)));
            total += p * elem.rect.hx * elem.rect.hy;
        }
    }
    total
}

/// Hand one load's consistent nodal forces, element by element (element index, element load
/// vector), to `sink`; returns its vertical resultant on the modelled part.
fn add_load(model: &Model, load: &Load, sink: &mut dyn FnMut(usize, &DVector<f64>)) -> f64 {
    let el = model.element;
    let tol = 1e-9 * model.h_min();
    match load {
        Load::Point { x, y, force } => {
            // (a mirror image of a load that is applied in the modelled part adds nothing)
            let Some(factor) = model.mirror.share(*x, *y, tol) else { return 0.0 };
            let (e, xi, eta) = model.locate(*x, *y);
            let n = el.w_shape(&model.elements[e].rect, xi, eta);
            sink(e, &(n * (force * factor)));
            force * factor
        }
        Load::Uniform { pressure } => {
            let mut area = 0.0;
            for (e, elem) in model.elements.iter().enumerate() {
                sink(e, &el.pressure_load(&elem.rect, *pressure, (-1.0, 1.0), (-1.0, 1.0)));
                area += elem.rect.hx * elem.rect.hy;
            }
            pressure * area
        }
        Load::Patch { x, y, pressure } => {
            let mut total = 0.0;
            for (e, elem) in model.elements.iter().enumerate() {
                let r = &elem.rect;
                let (ex0, ex1) = (r.xc - r.hx / 2.0, r.xc + r.hx / 2.0);
                let (ey0, ey1) = (r.yc - r.hy / 2.0, r.yc + r.hy / 2.0);
                let (cx0, cx1) = (x[0].max(ex0), x[1].min(ex1));
                let (cy0, cy1) = (y[0].max(ey0), y[1].min(ey1));
                if cx1 - cx0 <= tol || cy1 - cy0 <= tol {
                    continue;
                }
                let (xi0, eta0) = r.to_reference(cx0, cy0);
                let (xi1, eta1) = r.to_reference(cx1, cy1);
                sink(e, &el.pressure_load(r, *pressure, (xi0, xi1), (eta0, eta1)));
                total += pressure * (cx1 - cx0) * (cy1 - cy0);
            }
            total
        }
        Load::Line { from, to, force } => add_line(model, *from, *to, *force, sink),
        Load::EdgeMoment { edge, moment } => {
            let (side, pick): (Side, Box<dyn Fn(usize, usize) -> bool>) = match edge {
                Edge::XPlus => (Side::East, Box::new(|ix, _| ix == model.nx - 1)),
                Edge::XMinus if !model.mirror.x => (Side::West, Box::new(|ix, _| ix == 0)),
                Edge::YPlus => (Side::North, Box::new(|_, iy| iy == model.ny - 1)),
                Edge::YMinus if !model.mirror.y => (Side::South, Box::new(|_, iy| iy == 0)),
                _ => return 0.0, // mirrored away: its image on the opposite edge is applied
            };
            for (e, elem) in model.elements.iter().enumerate() {
                if pick(elem.ix, elem.iy) {
                    sink(e, &el.edge_moment_load(&elem.rect, side, *moment));
                }
            }
            0.0
        }
    }
}

/// The consistent load of a line load (a wall) from `a` to `b`, `force` per unit length linear
/// from `force[0]` at `a` to `force[1]` at `b`: the segment is cut at every grid line of the
/// modelled part, and each piece, lying in one element (the one [`Model::locate`] gives its
/// middle: a piece along an element side is counted once), adds
/// $f_e = \int N_w^\top f(s)\,ds$ on the 4-point Gauss rule along it — exact, as $N_w$ restricted to
/// a straight line is of degree ≤ 6 (bicubic BFS; ≤ 3 for Q8) and $f$ linear. A piece on a
/// mirror plane counts half; pieces in the mirrored-away part none (their images are modelled).
/// Returns the resultant on the modelled part.
fn add_line(
    model: &Model,
    a: [f64; 2],
    b: [f64; 2],
    force: [f64; 2],
    sink: &mut dyn FnMut(usize, &DVector<f64>),
) -> f64 {
    let d = [b[0] - a[0], b[1] - a[1]];
    let len = d[0].hypot(d[1]);
    let tol = 1e-9 * model.h_min();
    let mut ts = vec![0.0, 1.0];
    for (axis, lines) in [(0, &model.xs.lines), (1, &model.ys.lines)] {
        if d[axis] == 0.0 {
            continue;
        }
        for &c in lines.iter() {
            let t = (c - a[axis]) / d[axis];
            if t > 0.0 && t < 1.0 {
                ts.push(t);
            }
        }
    }
    ts.sort_by(f64::total_cmp);
    ts.dedup();
    let [x0, x1, y0, y1] = model.region;
    let at = |t: f64| [a[0] + t * d[0], a[1] + t * d[1]];
    let mut total = 0.0;
    for w in ts.windows(2) {
        let (t0, t1) = (w[0], w[1]);
        if (t1 - t0) * len <= tol {
            continue;
        }
        let mid = at(0.5 * (t0 + t1));
        if mid[0] < x0 - tol || mid[0] > x1 + tol || mid[1] < y0 - tol || mid[1] > y1 + tol {
            continue; // in the mirrored-away part
        }
        let Some(share) = model.mirror.share(mid[0], mid[1], tol) else { continue };
        let (e, _, _) = model.locate(mid[0], mid[1]);
        let rect = &model.elements[e].rect;
        let mut fe = DVector::zeros(model.element.node_ref_coords().len() * model.dofs_per_node);
        for (t, wt) in crate::element::quadrature::gauss_interval(4, t0, t1) {
            let p = at(t);
            let (xi, eta) = rect.to_reference(p[0], p[1]);
            let (xi, eta) = (crate::model::snap_reference(xi), crate::model::snap_reference(eta));
            let f = force[0] + t * (force[1] - force[0]);
            fe += model.element.w_shape(rect, xi, eta) * (f * wt * len * share);
        }
        sink(e, &fe);
        let (f0, f1) = (force[0] + t0 * (force[1] - force[0]), force[0] + t1 * (force[1] - force[0]));
        total += 0.5 * (f0 + f1) * (t1 - t0) * len * share;
    }
    total
}

/// The consistent load of a column ([`crate::scene::Column`]); returns its vertical resultant on
/// the modelled part.
///
/// * With a footprint $b_x \times b_y$ centred at $(x_c, y_c)$: the pressure
///   $q = F/(b_x b_y) + 12 M_x (x - x_c)/(b_x^3 b_y) + 12 M_y (y - y_c)/(b_x b_y^3)$ (resultant F,
///   first moments $M_x$, $M_y$) on the part of the footprint in each element,
///   $f_e = \int N_w^\top q\,dA$ on the 3 × 3 Gauss rule mapped onto that part (exact: $N_w q$ is at
///   most of degree 4 in each variable).
/// * Without one: the force at its point as a point load, and the couple by virtual work —
///   moving the force by $e$ toward +x does the work $F\,w(x_c + e) \approx F w + (F e)\,w_{,x}$, so
///   a base moment $M_x$ does $M_x \theta_x$: $f_e = M_x N_{\theta_x}^\top + M_y N_{\theta_y}^\top$ at the
///   point ([`crate::element::PlateElement::slope_shape`]: the slope dofs of the BFS element, the
///   rotations of the Mindlin one).
fn add_column(model: &Model, c: &crate::scene::Column, sink: &mut dyn FnMut(usize, &DVector<f64>)) -> f64 {
    let el = model.element;
    let tol = 1e-9 * model.h_min();
    let [mx, my] = c.moment;
    let Some([bx, by]) = c.size else {
        let Some(share) = model.mirror.share(c.at[0], c.at[1], tol) else { return 0.0 };
        let (e, xi, eta) = model.locate(c.at[0], c.at[1]);
        let rect = &model.elements[e].rect;
        let mut fe = el.w_shape(rect, xi, eta) * c.force;
        if mx != 0.0 {
            fe += el.slope_shape(rect, xi, eta, crate::element::Axis::X) * mx;
        }
        if my != 0.0 {
            fe += el.slope_shape(rect, xi, eta, crate::element::Axis::Y) * my;
        }
        sink(e, &(fe * share));
        return c.force * share;
    };
    let [fx0, fx1, fy0, fy1] = c.footprint();
    let q0 = c.force / (bx * by);
    let gx = 12.0 * mx / (bx.powi(3) * by);
    let gy = 12.0 * my / (bx * by.powi(3));
    let q = |x: f64, y: f64| q0 + gx * (x - c.at[0]) + gy * (y - c.at[1]);
    let mut total = 0.0;
    for (e, elem) in model.elements.iter().enumerate() {
        let r = &elem.rect;
        let (cx0, cx1) = (fx0.max(r.xc - r.hx / 2.0), fx1.min(r.xc + r.hx / 2.0));
        let (cy0, cy1) = (fy0.max(r.yc - r.hy / 2.0), fy1.min(r.yc + r.hy / 2.0));
        if cx1 - cx0 <= tol || cy1 - cy0 <= tol {
            continue;
        }
        let (xi0, eta0) = r.to_reference(cx0, cy0);
        let (xi1, eta1) = r.to_reference(cx1, cy1);
        let det_j = 0.25 * r.hx * r.hy;
        let mut fe = DVector::zeros(el.node_ref_coords().len() * model.dofs_per_node);
        for (xi, eta, w) in crate::element::quadrature::gauss_rectangle(3, (xi0, xi1), (eta0, eta1)) {
            let (x, y) = r.to_physical(xi, eta);
            fe += el.w_shape(r, xi, eta) * (q(x, y) * w * det_j);
        }
        sink(e, &fe);
        // ∫q over the part: q (linear) at the part's centre times its area
        total += q(0.5 * (cx0 + cx1), 0.5 * (cy0 + cy1)) * (cx1 - cx0) * (cy1 - cy0);
    }
    total
}
