//! Post-processing: fields anywhere on the full plate from the solved model.
//!
//! * deflection, slopes, moments and shear forces are interpolated from the element fields
//!   ([`crate::element::PlateElement::fields`]) at the point's reference coordinates — not
//!   taken from the nearest node;
//! * the contact pressure is the bilinear vertex interpolation $r_b = H_b\mathbf r$ (eq. 19);
//! * the gap at a contact node is the weighted gap divided by the node's tributary area,
//!   $\hat g_i = g_i / \int H_i\,dS$, interpolated the same way; it is exactly zero where the
//!   LCP put the node in contact;
//! * sampled pressure and gap are complementary: a point is in contact where the interpolated
//!   contact indicator is $> 0$ (strictly: $s = 0$ is the contact boundary, not contact;
//!   src/post/contact.rs); there the gap is 0 and the pressure is (19), elsewhere the
//!   pressure is 0 and the gap is the interpolated $\hat g$ (docs/method/foundations.md §4.1);
//! * a point of a mirrored part takes the mirrored value, with the sign of the odd fields
//!   ($\theta_x, m_{xy}, q_x$ odd in $x$; $\theta_y, m_{xy}, q_y$ odd in $y$).

//!
//! [`piles`] reports each pile's force and head deflection, [`columns`] what each column applies
//! and meets (the punching load over its control perimeter).
//! [`contact`] defines the contact indicator that every output uses; [`contour`] draws its zero
//! line and measures its positive region (marching squares); [`principal`] gives the principal
//! moments of the maps. [`design`] gathers the engineer's view: the Wood–Armer design moments
//! ([`wood_armer`]), the bearing utilisation against `foundation.allowable` ([`bearing`]) and
//! the differential settlement between columns or probes ([`settlement`]).

pub mod bearing;
pub mod columns;
pub mod contact;
pub mod contour;
pub mod design;
pub mod piles;
pub mod principal;
pub mod settlement;
pub mod wood_armer;

use crate::analytical::beam_winkler::brent;
use crate::assembly::System;
use crate::element::PointFields;
use crate::formulation::Fields;
use crate::foundation::bilinear;
use crate::model::Model;
use crate::result::{ProbeOut, ProfileOut, VertexGrid};
use crate::scene::{FoundationModel, Scene};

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
    /// the foundation is bilateral
    bilateral: bool,
    /// the foundation is Winkler springs (known for sure only through [`Solved::for_scene`];
    /// [`Solved::new`] knows it for a tensionless foundation only)
    winkler: bool,
    /// [`VertexGrid::settlement_scale`]
    settlement_scale: f64,
    /// [`VertexGrid::edge_compliance`]
    edge_compliance: f64,
    /// one constant pressure per element: `r` and `gap` are per element (`Model::elements`)
    per_element: bool,
    /// [`Solved::patch_means`] (post-processed pressure, per vertex of the modelled part)
    patch_mean: Vec<f64>,
    /// the full-plate vertex grid of w, reaction and gap, and its contact indicator
    /// ([`contact::contact_indicator`]), which decides every point's contact flag
    contact: (VertexGrid, Vec<f64>),
}

/// The foundation's settlement under the load spread uniformly over the plate,
/// $S_f = (F/A)\,\max_i (T\mathbf 1)_i/\!\int H_i$ with $F$ the larger of |total load| and the
/// total |reaction|, $A$ the plate area ($1/k$ per unit pressure for Winkler springs, the mean
/// Boussinesq settlement for a half-space): a displacement scale that does not vanish when the
/// plate does not move (its load carried by the supports). 0 without foundation.
pub fn settlement_scale(model: &Model, sys: &System, r: &[f64]) -> f64 {
    if sys.n_soil == 0 {
        return 0.0;
    }
    let copies = model.mirror.copies();
    // the soil's rows (a pile's flexibility is not the soil's)
    let mut ones = vec![0.0; sys.weights.len()];
    ones[..sys.n_soil].iter_mut().for_each(|v| *v = 1.0);
    let row = sys.t_mul(&ones);
    let per_pressure = row[..sys.n_soil].iter().zip(&sys.weights).map(|(t, a)| t / a).fold(0.0f64, f64::max);
    let reaction: f64 = r.iter().zip(&sys.weights).map(|(r, a)| (r * a).abs()).sum::<f64>() * copies;
    let force = sys.total_load.abs().max(reaction);
    let area: f64 = model.elements.iter().map(|e| e.rect.hx * e.rect.hy).sum::<f64>() * copies;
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
        let unilateral = scene.is_unilateral();
        Self::build(model, sys, f, unilateral, scene.foundation.model == FoundationModel::Winkler)
    }

    fn build(model: &'a Model, sys: &System, f: &Fields, unilateral: bool, winkler: bool) -> Self {
        let gap: Vec<f64> = if unilateral {
            f.g.iter().zip(&sys.weights).map(|(g, a)| g / a).collect()
        } else {
            vec![0.0; f.g.len()]
        };
        let mut s = Solved {
            model,
            u: model.expand(&f.u),
            r: f.r.clone(),
            gap,
            bilateral: !unilateral && !model.contact_nodes.is_empty(),
            winkler,
            settlement_scale: settlement_scale(model, sys, &f.r),
            edge_compliance: sys.edge_compliance,
            per_element: sys.pressure != crate::scene::Pressure::Bilinear,
            patch_mean: Vec::new(),
            contact: (VertexGrid::default(), Vec::new()),
        };
        if !s.r.is_empty() {
            s.patch_mean = s.patch_means();
        }
        // the full plate: the modelled part mirrored
        let grid = s.contact_grid();
        let indicator = contact::contact_indicator(&grid);
        s.contact = (grid, indicator);
        s
    }

    /// The full-plate vertex grid with w, reaction and gap only (moments zero, contact flags
    /// unset). With one pressure per element the vertex values are the means over the adjacent
    /// elements of the modelled part (a post-processed field, for maps, VTK and the indicator).
    fn contact_grid(&self) -> VertexGrid {
        let m = self.model;
        let (xs, ys, cells) = m.full_grid();
        let n = xs.len() * ys.len();
        let mut g = VertexGrid {
            xs: xs.clone(),
            ys: ys.clone(),
            cells: if cells.iter().all(|&c| c) { Vec::new() } else { cells },
            tensionless_winkler: m.tensionless_winkler,
            winkler: self.winkler,
            bilateral: self.bilateral,
            settlement_scale: self.settlement_scale,
            edge_compliance: self.edge_compliance,
            in_contact: vec![false; n],
            mx: vec![0.0; n],
            my: vec![0.0; n],
            mxy: vec![0.0; n],
            ..Default::default()
        };
        let wd = m.element.w_dof();
        for &y in &ys {
            for &x in &xs {
                let (ix, iy) = self.vertex_of(x, y);
                let Some(node) = m.vertex_node(ix, iy) else {
                    // not a vertex of the plate (outside its outline, inside an opening)
                    g.w.push(0.0);
                    g.reaction.push(0.0);
                    g.gap.push(0.0);
                    continue;
                };
                g.w.push(self.u[node * m.dofs_per_node + wd]);
                if self.per_element {
                    let adj = self.adjacent_elements(ix, iy);
                    let mean =
                        |f: &dyn Fn(usize) -> f64| adj.iter().map(|&e| f(e)).sum::<f64>() / adj.len() as f64;
                    g.reaction.push(mean(&|e| self.r[e]));
                    g.gap.push(mean(&|e| self.gap[e]));
                    continue;
                }
                let c = m.vertex_contact[iy * (m.nx + 1) + ix];
                g.reaction.push(c.map_or(0.0, |c| self.r[c]));
                g.gap.push(c.map_or(0.0, |c| self.gap[c]));
            }
        }
        g
    }

    /// The element mean $\bar r_e = \int_e r_b\,dS/|e|$ of the certified pressure: the mean of
    /// the four corner values for the bilinear field (a supported corner carries 0), the
    /// element's own value for one pressure per element.
    fn element_mean(&self, e: usize) -> f64 {
        if self.per_element {
            self.r[e]
        } else {
            (0..4).filter_map(|c| self.corner_contact(e, c)).map(|c| self.r[c]).sum::<f64>() / 4.0
        }
    }

    /// The patch means $\tilde r_v = \sum_{e\ni v}\int_e r_b / \sum_{e \ni v}|e|$ of every vertex
    /// of the modelled part (lattice order): the certified pressure averaged over the elements
    /// that share the vertex (docs/method/foundations.md §6.3).
    fn patch_means(&self) -> Vec<f64> {
        let m = self.model;
        let mut out = Vec::with_capacity((m.nx + 1) * (m.ny + 1));
        for iy in 0..=m.ny {
            for ix in 0..=m.nx {
                let adj = self.adjacent_elements(ix, iy);
                out.push(if adj.is_empty() {
                    0.0
                } else {
                    adj.iter().map(|&e| self.element_mean(e)).sum::<f64>() / adj.len() as f64
                });
            }
        }
        out
    }

    /// The elements of the modelled part that share the vertex (ix, iy).
    fn adjacent_elements(&self, ix: usize, iy: usize) -> Vec<usize> {
        let m = self.model;
        let mut out = Vec::with_capacity(4);
        for ex in [ix.wrapping_sub(1), ix] {
            for ey in [iy.wrapping_sub(1), iy] {
                if let Some(e) = m.element_at(ex, ey) {
                    out.push(e);
                }
            }
        }
        out
    }

    /// Lattice position, in the modelled part, of the full-plate vertex at (x, y).
    fn vertex_of(&self, x: f64, y: f64) -> (usize, usize) {
        let m = self.model;
        let ([px, py], _, _) = m.fold(x, y);
        (m.xs.nearest_line(px), m.ys.nearest_line(py))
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

    /// Whether a point is in contact and its contact pressure ([`Self::at`]'s `in_contact` and
    /// `reaction`), without the plate's fields: what a coarse level's prediction reads at every
    /// fine contact point ([`crate::run::coarse`]).
    pub fn contact_at(&self, x: f64, y: f64) -> (bool, f64) {
        let ([px, py], _, _) = self.model.fold(x, y);
        let hits = self.model.hits(px, py);
        let (reaction, _, _, in_contact) = self.contact_fields(x, y, &hits);
        (in_contact, reaction)
    }

    /// (reaction, reaction_mean, gap, in_contact) at a point lying in the elements `hits`
    /// (element, ξ, η of the folded point).
    fn contact_fields(&self, x: f64, y: f64, hits: &[(usize, f64, f64)]) -> (f64, f64, f64, bool) {
        let m = self.model;
        let k = hits.len() as f64;
        // pressure and gap are continuous (bilinear on the vertices): any one element will do;
        // one constant per element: the mean over the elements sharing the point
        let (e, xi, eta) = hits[0];
        let h = bilinear(xi, eta);
        let (mut reaction, mut gap) = (0.0, 0.0);
        let reaction_mean = {
            let el = &m.elements[e];
            let v = |c: usize| {
                let (dx, dy) = [(0, 0), (1, 0), (1, 1), (0, 1)][c];
                (el.iy + dy) * (m.nx + 1) + el.ix + dx
            };
            (0..4).map(|c| h[c] * self.patch_mean.get(v(c)).copied().unwrap_or(0.0)).sum::<f64>()
        };
        if self.per_element {
            for &(e, _, _) in hits {
                reaction += self.r[e] / k;
                gap += self.gap[e] / k;
            }
        }
        for c in (0..4).filter(|_| !self.per_element) {
            if let Some(ci) = self.corner_contact(e, c) {
                reaction += h[c] * self.r[ci];
                gap += h[c] * self.gap[ci];
            }
        }
        // The sampled pressure and gap are complementary, like the nodal ones: eq. (19) inside
        // the contact region of the one contact indicator ([`contact::in_contact_at`]), the
        // interpolated nodal gap outside it (docs/method/foundations.md §4.1). Interpolating both
        // across the contact boundary would smear pressure into the lifted zone (and gap into the
        // contact zone) over one element.
        let (grid, indicator) = &self.contact;
        let in_contact = !self.r.is_empty() && contact::in_contact_at(grid, indicator, x, y);
        if in_contact {
            (reaction, reaction_mean, 0.0, true)
        } else {
            (0.0, 0.0, gap, false)
        }
    }

    /// Every field at a point of the full plate (element fields averaged over the elements that
    /// share the point when it lies on an element side or vertex).
    pub fn at(&self, x: f64, y: f64) -> ProbeOut {
        let m = self.model;
        let ([px, py], sx, sy) = m.fold(x, y);
        let hits = m.hits(px, py);
        let mut f = PointFields::default();
        let (mut qx, mut qy) = (Some(0.0), Some(0.0));
        for &(e, xi, eta) in &hits {
            let el = &m.elements[e];
            let ue: Vec<f64> = m.element_dofs(el).iter().map(|&g| self.u[g]).collect();
            let fe = m.element.fields(&el.rect, m.material_of(el), &ue, xi, eta);
            f.w += fe.w;
            f.mx += fe.mx;
            f.my += fe.my;
            f.mxy += fe.mxy;
            qx = qx.zip(fe.qx).map(|(a, b)| a + b);
            qy = qy.zip(fe.qy).map(|(a, b)| a + b);
        }
        let k = hits.len() as f64;
        // on a symmetry plane the odd fields vanish (the average with the mirror element)
        let tol = 1e-9 * m.h_min();
        let (on_x, on_y) =
            (m.mirror.x && (px - m.mirror.cx).abs() <= tol, m.mirror.y && (py - m.mirror.cy).abs() <= tol);
        if on_x || on_y {
            f.mxy = 0.0;
        }
        if on_x {
            qx = qx.map(|_| 0.0);
        }
        if on_y {
            qy = qy.map(|_| 0.0);
        }
        let (reaction, reaction_mean, gap, in_contact) = self.contact_fields(x, y, &hits);
        ProbeOut {
            x,
            y,
            w: f.w / k,
            reaction,
            reaction_mean,
            gap,
            in_contact,
            mx: f.mx / k,
            my: f.my / k,
            mxy: f.mxy / k * sx * sy,
            qx: qx.map(|v| v / k * sx),
            qy: qy.map(|v| v / k * sy),
        }
    }

    /// The lift-off point of a beam-like solution (the paper's §3.1): the first sign change of
    /// the deflection w_h(x, 0) along the axis of a plate of length `lx` meshed with `nx`
    /// elements along it (element interpolation sampled four times per element, then Brent's
    /// method to 1e-14 lx), NaN when w keeps its sign.
    pub fn lift_off_point(&self, lx: f64, nx: usize) -> f64 {
        let m = 4 * nx.max(1);
        let xs: Vec<f64> = (1..m).map(|i| -lx / 2.0 + lx * i as f64 / m as f64).collect();
        let w = |x: f64| self.at(x, 0.0).w;
        let ws: Vec<f64> = xs.iter().map(|&x| w(x)).collect();
        for i in 0..xs.len().saturating_sub(1) {
            if ws[i] == 0.0 {
                return xs[i];
            }
            if ws[i].signum() != ws[i + 1].signum() {
                return brent(w, xs[i], xs[i + 1], 1e-14 * lx, 200).unwrap_or(f64::NAN);
            }
        }
        f64::NAN
    }

    /// The slopes $(\theta_x, \theta_y)$ at a point of the full plate (averaged over the elements
    /// sharing it; odd under their own mirror, zero on it).
    pub fn slopes(&self, x: f64, y: f64) -> [f64; 2] {
        let m = self.model;
        let ([px, py], sx, sy) = m.fold(x, y);
        let hits = m.hits(px, py);
        let (mut tx, mut ty) = (0.0, 0.0);
        for &(e, xi, eta) in &hits {
            let el = &m.elements[e];
            let ue: Vec<f64> = m.element_dofs(el).iter().map(|&g| self.u[g]).collect();
            let f = m.element.fields(&el.rect, m.material_of(el), &ue, xi, eta);
            tx += f.theta_x;
            ty += f.theta_y;
        }
        let k = hits.len() as f64;
        let tol = 1e-9 * m.h_min();
        let on_x = m.mirror.x && (px - m.mirror.cx).abs() <= tol;
        let on_y = m.mirror.y && (py - m.mirror.cy).abs() <= tol;
        [if on_x { 0.0 } else { tx / k * sx }, if on_y { 0.0 } else { ty / k * sy }]
    }

    /// The model the fields belong to.
    pub fn model(&self) -> &Model {
        self.model
    }

    /// The contact pressure on the full plate's grid as an integrable field
    /// ([`crate::geometry::perimeter::GridField`]): bilinear on the vertices (the vertex grid's
    /// reaction), or one constant per cell for one pressure per element.
    pub fn pressure_cells(&self) -> Option<Vec<f64>> {
        if !self.per_element {
            return None;
        }
        let m = self.model;
        let (xs, ys, _) = m.full_grid();
        let mut out = Vec::with_capacity((xs.len() - 1) * (ys.len() - 1));
        for j in 0..ys.len() - 1 {
            for i in 0..xs.len() - 1 {
                let ([px, py], _, _) = m.fold(0.5 * (xs[i] + xs[i + 1]), 0.5 * (ys[j] + ys[j + 1]));
                let (ix, _) = m.xs.locate(px);
                let (iy, _) = m.ys.locate(py);
                out.push(m.element_at(ix, iy).map_or(0.0, |e| self.r.get(e).copied().unwrap_or(0.0)));
            }
        }
        Some(out)
    }

    /// Fields at equally spaced points along a segment.
    pub fn profile(&self, from: [f64; 2], to: [f64; 2], points: usize) -> ProfileOut {
        let mut p = ProfileOut::default();
        for k in 0..points {
            let t = k as f64 / (points - 1) as f64;
            let (x, y) = (from[0] + t * (to[0] - from[0]), from[1] + t * (to[1] - from[1]));
            p.push(&self.at(x, y));
        }
        p
    }

    /// Nodal fields on the full plate's vertex grid (moments averaged over the adjacent
    /// elements of the modelled part; contact values at supported vertices are zero; the
    /// contact flag is `s > 0` of the contact indicator, [`contact::in_contact`], false at
    /// supported vertices).
    pub fn vertex_grid(&self) -> VertexGrid {
        let m = self.model;
        let mut g = self.contact_grid();
        g.mx.clear();
        g.my.clear();
        g.mxy.clear();
        g.qx.clear();
        g.qy.clear();
        for &y in &g.ys {
            for &x in &g.xs {
                let ([px, py], sx, sy) = m.fold(x, y);
                let (ix, iy) = self.vertex_of(x, y);
                // moments: average over the elements sharing the vertex
                let (mut mx, mut my, mut mxy, mut cnt) = (0.0, 0.0, 0.0, 0.0f64);
                let (mut qx, mut qy) = (Some(0.0), Some(0.0));
                for (ex, xi) in [(ix.wrapping_sub(1), 1.0), (ix, -1.0)] {
                    for (ey, eta) in [(iy.wrapping_sub(1), 1.0), (iy, -1.0)] {
                        if let Some(e) = m.element_at(ex, ey) {
                            let el = &m.elements[e];
                            let ue: Vec<f64> = m.element_dofs(el).iter().map(|&d| self.u[d]).collect();
                            let f = m.element.fields(&el.rect, m.material_of(el), &ue, xi, eta);
                            mx += f.mx;
                            my += f.my;
                            mxy += f.mxy;
                            qx = qx.zip(f.qx).map(|(a, b)| a + b);
                            qy = qy.zip(f.qy).map(|(a, b)| a + b);
                            cnt += 1.0;
                        }
                    }
                }
                let cnt = cnt.max(1.0); // 0 off the plate: the moments stay 0
                g.mx.push(mx / cnt);
                g.my.push(my / cnt);
                let half = 0.5 * m.h_min();
                let on_x = m.mirror.x && (px - m.mirror.cx).abs() < half;
                let on_y = m.mirror.y && (py - m.mirror.cy).abs() < half;
                g.mxy.push(if on_x || on_y { 0.0 } else { mxy / cnt * sx * sy });
                // shear forces (Mindlin): odd under the mirror of their own axis, zero on it
                if let (Some(qx), Some(qy)) = (qx, qy) {
                    g.qx.push(if on_x { 0.0 } else { qx / cnt * sx });
                    g.qy.push(if on_y { 0.0 } else { qy / cnt * sy });
                }
            }
        }
        g.in_contact = contact::in_contact(&contact::contact_indicator(&g));
        g
    }

    /// Every field on a structured grid `refine` times finer than the vertex grid, sampled by
    /// [`Self::at`] (shared points averaged, pressure and gap as a complementary pair). With
    /// `refine = 2` and Mindlin Q8 elements its points are all the element nodes — vertices and
    /// mid-side nodes, where `w` is the nodal value — plus the element centres, where the fields
    /// are interpolated (Q8 has no centre node). The contact flag is the one indicator's, as on
    /// the vertex grid. For the VTK file ([`crate::report::vtk`]).
    pub fn node_grid(&self, refine: usize) -> VertexGrid {
        let (fx, fy, cells) = self.model.full_grid();
        let sub = |l: &[f64]| -> Vec<f64> {
            let mut out = vec![l[0]];
            for w in l.windows(2) {
                for k in 1..=refine {
                    out.push(if k == refine {
                        w[1]
                    } else {
                        w[0] + (w[1] - w[0]) * k as f64 / refine as f64
                    });
                }
            }
            out
        };
        let (xs, ys) = (sub(&fx), sub(&fy));
        let fine_cells = if cells.iter().all(|&c| c) {
            Vec::new()
        } else {
            let nfx = fx.len() - 1;
            let (nx, ny) = (xs.len() - 1, ys.len() - 1);
            (0..nx * ny).map(|k| cells[(k / nx / refine) * nfx + (k % nx) / refine]).collect()
        };
        let mut g = VertexGrid {
            xs: xs.clone(),
            ys: ys.clone(),
            cells: fine_cells,
            tensionless_winkler: self.model.tensionless_winkler,
            winkler: self.winkler,
            bilateral: self.bilateral,
            settlement_scale: self.settlement_scale,
            edge_compliance: self.edge_compliance,
            ..Default::default()
        };
        // points off the plate (a vertex of no plate cell) carry zeros
        let r0 = &self.model.elements[0].rect;
        let shear = self.at(r0.xc, r0.yc).qx.is_some().then_some(0.0);
        let off_plate = ProbeOut { qx: shear, qy: shear, ..ProbeOut::default() };
        for (j, &y) in ys.iter().enumerate() {
            for (i, &x) in xs.iter().enumerate() {
                let p = if g.vertex_on_plate(i, j) { self.at(x, y) } else { off_plate.clone() };
                g.push_sample(&p);
                if let (Some(qx), Some(qy)) = (p.qx, p.qy) {
                    g.qx.push(qx);
                    g.qy.push(qy);
                }
            }
        }
        g.in_contact = contact::in_contact(&contact::contact_indicator(&g));
        g
    }
}
/// Contact area, contact fraction and the contact boundary curves of a vertex grid
/// ([`contour`]: marching squares on the signed contact indicator).
pub fn contact_summary(grid: &VertexGrid) -> (f64, f64, Vec<Vec<[f64; 2]>>) {
    let (area, fraction) = contour::contact_area(grid);
    (area, fraction, contour::contact_boundary(grid))
}

/// Tension area and tension fraction of a vertex grid of a bilateral foundation
/// ([`contour::tension_area`]); `(0, 0)` for a tensionless one.
pub fn tension_summary(grid: &VertexGrid) -> (f64, f64) {
    contour::tension_area(grid)
}
