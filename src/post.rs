//! Post-processing: fields anywhere on the full plate from the solved model.
//!
//! * deflection, slopes, moments and shear forces are interpolated from the element fields
//!   ([`crate::element::PlateElement::fields`]) at the point's reference coordinates — not
//!   taken from the nearest node;
//! * the contact pressure is the bilinear vertex interpolation $r_b = H_b\mathbf r$ (eq. 19);
//! * the gap at a contact node is the weighted gap divided by the node's tributary area,
//!   $\hat g_i = g_i / \int H_i\,dS$, interpolated the same way; it is exactly zero where the
//!   LCP put the node in contact;
//! * a point of a mirrored part takes the mirrored value, with the sign of the odd fields
//!   ($\theta_x, m_{xy}, q_x$ odd in $x$; $\theta_y, m_{xy}, q_y$ odd in $y$).

use crate::assembly::System;
use crate::element::PointFields;
use crate::formulation::Fields;
use crate::foundation::bilinear;
use crate::model::Model;
use crate::report::{ProbeOut, ProfileOut, VertexGrid};
use crate::scene::{Contact, FoundationModel, Scene};

/// Nodal results ready for interpolation.
pub struct Solved<'a> {
    /// the model solved
    pub model: &'a Model,
    /// all DOFs (constrained ones zero)
    pub u: Vec<f64>,
    /// contact pressure per contact node
    pub r: Vec<f64>,
    /// nodal gap per contact node
    pub gap: Vec<f64>,
    r_max: f64,
    g_max: f64,
    /// pressures at or below this are round-off: not contact (see [`Solved::indicator`])
    r_roundoff: f64,
    /// the foundation is bilateral
    bilateral: bool,
    /// the foundation is Winkler springs (known for sure only through [`Solved::for_scene`];
    /// [`Solved::new`] knows it for a tensionless foundation only)
    winkler: bool,
    /// [`VertexGrid::settlement_scale`]
    settlement_scale: f64,
}

/// The foundation's settlement under the load spread uniformly over the plate,
/// $S_f = (F/A)\,\max_i (T\mathbf 1)_i/\!\int H_i$ with $F$ the larger of |total load| and the
/// total |reaction|, $A$ the plate area ($1/k$ per unit pressure for Winkler springs, the mean
/// Boussinesq settlement for a half-space): a displacement scale that does not vanish when the
/// plate does not move (its load carried by the supports). 0 without foundation.
pub fn settlement_scale(model: &Model, sys: &System, r: &[f64]) -> f64 {
    if sys.weights.is_empty() {
        return 0.0;
    }
    let copies = model.mirror.copies();
    let row = sys.t_mul(&vec![1.0; sys.weights.len()]);
    let per_pressure = row.iter().zip(&sys.weights).map(|(t, a)| t / a).fold(0.0f64, f64::max);
    let reaction: f64 = r.iter().zip(&sys.weights).map(|(r, a)| (r * a).abs()).sum::<f64>() * copies;
    let force = sys.total_load.abs().max(reaction);
    let area = (model.region[1] - model.region[0]) * (model.region[3] - model.region[2]) * copies;
    let s = force / area * per_pressure;
    if s.is_finite() {
        s
    } else {
        0.0
    }
}

impl<'a> Solved<'a> {
    /// `unilateral`: tensionless contact. For a bilateral foundation the gap is zero by
    /// construction (the computed one is round-off) and every point where the foundation
    /// carries pressure is in contact.
    pub fn new(model: &'a Model, sys: &System, f: &Fields, unilateral: bool) -> Self {
        Self::build(model, sys, f, unilateral, model.tensionless_winkler)
    }

    /// As [`Solved::new`], for the scene the model was built from (which says whether a
    /// bilateral foundation is Winkler springs: its tension zone is then `w < 0`).
    pub fn for_scene(scene: &Scene, model: &'a Model, sys: &System, f: &Fields) -> Self {
        let unilateral = scene.foundation.contact == Contact::Tensionless;
        Self::build(model, sys, f, unilateral, scene.foundation.model == FoundationModel::Winkler)
    }

    fn build(model: &'a Model, sys: &System, f: &Fields, unilateral: bool, winkler: bool) -> Self {
        let gap: Vec<f64> = if unilateral {
            f.g.iter().zip(&sys.weights).map(|(g, a)| g / a).collect()
        } else {
            vec![0.0; f.g.len()]
        };
        let r_max = f.r.iter().fold(0.0f64, |a, &v| a.max(v));
        // gaps against the displacement scale (System::nodal_deflection_max): a gap that is
        // round-off of a plate in contact must not count as a lift-off
        let g_max = gap.iter().fold(0.0f64, |a, &v| a.max(v));
        let g_max = if g_max > 0.0 { g_max.max(sys.nodal_deflection_max(&f.u)) } else { 0.0 };
        // round-off of the pressures: ε · n times the larger of the largest |r| and the mean
        // pressure F/A of [`settlement_scale`] (the contour's rule, in pressure units)
        let copies = model.mirror.copies();
        let area = (model.region[1] - model.region[0]) * (model.region[3] - model.region[2]) * copies;
        let reaction: f64 = f.r.iter().zip(&sys.weights).map(|(r, a)| (r * a).abs()).sum::<f64>() * copies;
        let p_scale = f.r.iter().fold(sys.total_load.abs().max(reaction) / area, |a, &v| a.max(v.abs()));
        let n_full = (f.r.len() as f64 * copies).max(1.0);
        let r_roundoff =
            if p_scale.is_finite() { crate::report::contour::ROUNDOFF * n_full * p_scale } else { 0.0 };
        Solved {
            model,
            u: model.expand(&f.u),
            r: f.r.clone(),
            gap,
            r_max,
            g_max,
            r_roundoff,
            bilateral: !unilateral && !model.contact_nodes.is_empty(),
            winkler,
            settlement_scale: settlement_scale(model, sys, &f.r),
        }
    }

    /// The full-plate vertex grid with w, reaction and gap only (moments zero, contact flags
    /// unset), and the contact index of each vertex.
    fn contact_grid(
        &self,
        lx: f64,
        ly: f64,
        full_nx: usize,
        full_ny: usize,
    ) -> (VertexGrid, Vec<Option<usize>>) {
        let m = self.model;
        let xs: Vec<f64> = (0..=full_nx).map(|i| -lx / 2.0 + lx * i as f64 / full_nx as f64).collect();
        let ys: Vec<f64> = (0..=full_ny).map(|j| -ly / 2.0 + ly * j as f64 / full_ny as f64).collect();
        let n = xs.len() * ys.len();
        let mut g = VertexGrid {
            xs: xs.clone(),
            ys: ys.clone(),
            tensionless_winkler: m.tensionless_winkler,
            winkler: self.winkler,
            bilateral: self.bilateral,
            settlement_scale: self.settlement_scale,
            in_contact: vec![false; n],
            mx: vec![0.0; n],
            my: vec![0.0; n],
            mxy: vec![0.0; n],
            ..Default::default()
        };
        let mut contact = Vec::with_capacity(n);
        let wd = m.element.w_dof();
        for &y in &ys {
            for &x in &xs {
                let (ix, iy) = self.vertex_of(x, y);
                let node = m.vertex_node(ix, iy);
                let c = m.vertex_contact[iy * (m.nx + 1) + ix];
                g.w.push(self.u[node * m.dofs_per_node + wd]);
                g.reaction.push(c.map_or(0.0, |c| self.r[c]));
                g.gap.push(c.map_or(0.0, |c| self.gap[c]));
                contact.push(c);
            }
        }
        (g, contact)
    }

    /// Lattice position, in the modelled part, of the full-plate vertex at (x, y).
    fn vertex_of(&self, x: f64, y: f64) -> (usize, usize) {
        let m = self.model;
        let ([px, py], _, _) = m.fold(x, y);
        let ix = (((px - m.region[0]) / m.hx).round().max(0.0) as usize).min(m.nx);
        let iy = (((py - m.region[2]) / m.hy).round().max(0.0) as usize).min(m.ny);
        (ix, iy)
    }

    /// Signed contact indicator at a contact node: ≥ 0 in contact, < 0 lifted off — the LCP's
    /// discrete contact set: $r_i/r_{max} - \hat g_i/g_{max}$. When nothing has lifted off (or the
    /// contact is bilateral) a node is in contact when it carries a pressure above round-off
    /// (`r_roundoff`): a plate whose load goes entirely into its supports touches nothing.
    fn indicator(&self, c: usize) -> f64 {
        if self.g_max == 0.0 {
            return if self.r[c].abs() > self.r_roundoff { 1.0 } else { -1.0 };
        }
        let rs = if self.r_max > 0.0 { self.r[c] / self.r_max } else { 0.0 };
        let gs = if self.g_max > 0.0 { self.gap[c] / self.g_max } else { 0.0 };
        rs - gs
    }

    /// Contact index of an element corner.
    fn corner_contact(&self, e: usize, c: usize) -> Option<usize> {
        let el = &self.model.elements[e];
        let (ix, iy) = match c {
            0 => (el.ix, el.iy),
            1 => (el.ix + 1, el.iy),
            2 => (el.ix + 1, el.iy + 1),
            _ => (el.ix, el.iy + 1),
        };
        self.model.vertex_contact[iy * (self.model.nx + 1) + ix]
    }

    /// Every field at a point of the full plate (element fields averaged over the elements that
    /// share the point when it lies on an element side or vertex).
    pub fn at(&self, x: f64, y: f64) -> ProbeOut {
        let m = self.model;
        let ([px, py], sx, sy) = m.fold(x, y);
        let hits = m.locate_all(px, py);
        let mut f = PointFields::default();
        let (mut qx, mut qy) = (Some(0.0), Some(0.0));
        for &(e, xi, eta) in &hits {
            let el = &m.elements[e];
            let ue: Vec<f64> = m.element_dofs(el).iter().map(|&g| self.u[g]).collect();
            let fe = m.element.fields(&el.rect, &m.material, &ue, xi, eta);
            f.w += fe.w;
            f.mx += fe.mx;
            f.my += fe.my;
            f.mxy += fe.mxy;
            qx = qx.zip(fe.qx).map(|(a, b)| a + b);
            qy = qy.zip(fe.qy).map(|(a, b)| a + b);
        }
        let k = hits.len() as f64;
        // on a symmetry plane the odd fields vanish (the average with the mirror element)
        let tol = 1e-9 * m.hx.min(m.hy);
        let (on_x, on_y) = (m.mirror.x && px.abs() <= tol, m.mirror.y && py.abs() <= tol);
        if on_x || on_y {
            f.mxy = 0.0;
        }
        if on_x {
            qx = qx.map(|_| 0.0);
        }
        if on_y {
            qy = qy.map(|_| 0.0);
        }
        // pressure and gap are continuous (bilinear on the vertices): any one element will do
        let (e, xi, eta) = hits[0];
        let h = bilinear(xi, eta);
        let (mut reaction, mut gap, mut ind, mut any) = (0.0, 0.0, 0.0, false);
        for c in 0..4 {
            if let Some(ci) = self.corner_contact(e, c) {
                reaction += h[c] * self.r[ci];
                gap += h[c] * self.gap[ci];
                ind += h[c] * self.indicator(ci);
                any = true;
            }
        }
        ProbeOut {
            x,
            y,
            w: f.w / k,
            reaction,
            gap,
            in_contact: any && ind >= 0.0,
            mx: f.mx / k,
            my: f.my / k,
            mxy: f.mxy / k * sx * sy,
            qx: qx.map(|v| v / k * sx),
            qy: qy.map(|v| v / k * sy),
        }
    }

    /// Fields at equally spaced points along a segment.
    pub fn profile(&self, from: [f64; 2], to: [f64; 2], points: usize) -> ProfileOut {
        let mut p = ProfileOut::default();
        for k in 0..points {
            let t = k as f64 / (points - 1) as f64;
            let (x, y) = (from[0] + t * (to[0] - from[0]), from[1] + t * (to[1] - from[1]));
            let f = self.at(x, y);
            p.x.push(x);
            p.y.push(y);
            p.w.push(f.w);
            p.reaction.push(f.reaction);
            p.gap.push(f.gap);
            p.mx.push(f.mx);
            p.my.push(f.my);
            p.mxy.push(f.mxy);
        }
        p
    }

    /// Nodal fields on the full plate's vertex grid (moments averaged over the adjacent
    /// elements of the modelled part; contact values at supported vertices are zero; the
    /// contact flag is the LCP's contact set of [`Solved::indicator`], true at supported
    /// vertices).
    pub fn vertex_grid(&self, lx: f64, ly: f64, full_nx: usize, full_ny: usize) -> VertexGrid {
        let m = self.model;
        let (mut g, contact) = self.contact_grid(lx, ly, full_nx, full_ny);
        g.mx.clear();
        g.my.clear();
        g.mxy.clear();
        for &y in &g.ys {
            for &x in &g.xs {
                let ([px, py], sx, sy) = m.fold(x, y);
                let (ix, iy) = self.vertex_of(x, y);
                // moments: average over the elements sharing the vertex
                let (mut mx, mut my, mut mxy, mut cnt) = (0.0, 0.0, 0.0, 0.0);
                for (ex, xi) in [(ix.wrapping_sub(1), 1.0), (ix, -1.0)] {
                    for (ey, eta) in [(iy.wrapping_sub(1), 1.0), (iy, -1.0)] {
                        if ex < m.nx && ey < m.ny {
                            let el = &m.elements[ey * m.nx + ex];
                            let ue: Vec<f64> = m.element_dofs(el).iter().map(|&d| self.u[d]).collect();
                            let f = m.element.fields(&el.rect, &m.material, &ue, xi, eta);
                            mx += f.mx;
                            my += f.my;
                            mxy += f.mxy;
                            cnt += 1.0;
                        }
                    }
                }
                g.mx.push(mx / cnt);
                g.my.push(my / cnt);
                let on_plane = (m.mirror.x && px.abs() < 0.5 * m.hx) || (m.mirror.y && py.abs() < 0.5 * m.hy);
                g.mxy.push(if on_plane { 0.0 } else { mxy / cnt * sx * sy });
            }
        }
        g.in_contact = contact.iter().map(|c| c.is_none_or(|c| self.indicator(c) >= 0.0)).collect();
        g
    }
}
