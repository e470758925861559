//! The discrete model of a scene: structured mesh over the modelled (symmetric) part of the
//! plate, node and DOF numbering, constraints (supports, symmetry planes), the contact nodes
//! and the rigid-body modes that the constraints leave.
//!
//! **Mesh.** The modelled region $\lbrack x_0,x_1\rbrack\times\lbrack y_0,y_1\rbrack$ is cut into $n_x \times n_y$ equal
//! rectangles. Nodes live on a lattice of $(r n_x + 1)\times(r n_y + 1)$ points with $r = 2$ for
//! the 8-node serendipity element (lattice points at both odd indices, element centres, are not
//! nodes) and $r = 1$ for the 4-node Bogner–Fox–Schmit element.
//!
//! **Constraints.** Every DOF of a node is a derivative $\partial_x^a \partial_y^b w$ (or the
//! slope standing for it, [`crate::element::PlateElement::dof_derivatives`]). On an edge
//! $x = \text{const}$: a simple (hard) support fixes the DOFs with $a = 0$ (w and its
//! tangential derivatives), a clamped edge fixes all of them; a symmetry plane $x = 0$ fixes the
//! DOFs with $a$ odd. Edges $y = \text{const}$ likewise with $b$.
//!
//! **Contact nodes** are the element vertices whose deflection is free: the contact pressure is
//! interpolated bilinearly on the vertices (the paper, §3.1: "the elastic foundation reaction is
//! interpolated using the nodal points of the vertices of the element"); at a supported vertex
//! the support carries the load.
//!
//! **Rigid-body modes.** The plate's zero-energy motions are spanned by $w = 1$, $w = x$,
//! $w = y$; those compatible with the constraints form $\Phi$ (columns orthonormal over the
//! free DOFs). A free plate has 3, a plate with one symmetry plane 2, a quarter plate 1.

pub mod symmetry;

use crate::element::{for_theory, Material, PlateElement, Rect};
use crate::scene::{Edge, FoundationModel, Scene, SupportKind};
pub use symmetry::Mirror;

/// One element of the mesh.
#[derive(Debug, Clone)]
pub struct Element {
    /// the element's rectangle
    pub rect: Rect,
    /// global node ids in the element's local node order
    pub nodes: Vec<usize>,
    /// element indices (ix, iy) in the modelled region
    pub ix: usize,
    /// element index along y (see `ix`)
    pub iy: usize,
}

/// The discrete model.
pub struct Model {
    /// the plate element of the scene's theory
    pub element: &'static dyn PlateElement,
    /// plate material (E, ν, t, shear factor)
    pub material: Material,
    /// the mirror planes of the modelled part
    pub mirror: Mirror,
    /// modelled region [x0, x1] × [y0, y1]
    pub region: [f64; 4],
    /// elements along x and y in the modelled region
    pub nx: usize,
    /// elements along y in the modelled region (see `nx`)
    pub ny: usize,
    /// element size along x
    pub hx: f64,
    /// element size along y
    pub hy: f64,
    /// node coordinates
    pub nodes: Vec<[f64; 2]>,
    /// the elements, row-major (x fastest)
    pub elements: Vec<Element>,
    /// lattice index → node id
    lattice: Vec<Option<usize>>,
    lattice_r: usize,
    /// DOFs per node (3 for Mindlin: w, θx, θy; 4 for Kirchhoff BFS: w, w_x, w_y, w_xy)
    pub dofs_per_node: usize,
    /// global DOF (node·dpn + k) → free DOF index
    pub free_index: Vec<Option<usize>>,
    /// global DOF → constrained DOF index
    pub fixed_index: Vec<Option<usize>>,
    /// number of free DOFs
    pub n_free: usize,
    /// number of constrained DOFs
    pub n_fixed: usize,
    /// node ids of the contact nodes (vertices with free w); empty without foundation
    pub contact_nodes: Vec<usize>,
    /// vertex lattice (ix, iy) in 0..=nx × 0..=ny → contact index
    pub vertex_contact: Vec<Option<usize>>,
    /// rigid-body modes over the free DOFs, orthonormal columns
    pub rigid_modes: Vec<Vec<f64>>,
    /// the foundation is tensionless Winkler springs: contact exactly where w > 0
    pub tensionless_winkler: bool,
}

impl Model {
    /// Build the model of a (validated) scene.
    pub fn new(scene: &Scene) -> Self {
        let element = for_theory(scene.plate.theory);
        let material = Material {
            young: scene.plate.young,
            poisson: scene.plate.poisson,
            thickness: scene.plate.thickness,
            shear_factor: scene.plate.shear_factor,
        };
        let mirror = symmetry::resolve(scene);
        let (lx, ly) = (scene.plate.lx, scene.plate.ly);
        let (x0, nx) = if mirror.x { (0.0, scene.mesh.nx / 2) } else { (-lx / 2.0, scene.mesh.nx) };
        let (y0, ny) = if mirror.y { (0.0, scene.mesh.ny / 2) } else { (-ly / 2.0, scene.mesh.ny) };
        let region = [x0, lx / 2.0, y0, ly / 2.0];
        let hx = (region[1] - region[0]) / nx as f64;
        let hy = (region[3] - region[2]) / ny as f64;
        let refs = element.node_ref_coords();
        let r = if refs.len() > 4 { 2 } else { 1 };
        let (mx, my) = (r * nx + 1, r * ny + 1);
        // Lattice points that are nodes: those used by some element's local nodes.
        let lat = |ex: usize, ey: usize, xi: f64, eta: f64| -> (usize, usize) {
            let i = ex * r + ((xi + 1.0) * r as f64 / 2.0).round() as usize;
            let j = ey * r + ((eta + 1.0) * r as f64 / 2.0).round() as usize;
            (i, j)
        };
        let mut lattice = vec![None; mx * my];
        let mut nodes = Vec::new();
        let coord = |i: usize, j: usize| [x0 + i as f64 * hx / r as f64, y0 + j as f64 * hy / r as f64];
        // Number nodes row by row (y outer, x inner) for a banded, predictable ordering.
        let mut is_node = vec![false; mx * my];
        for ey in 0..ny {
            for ex in 0..nx {
                for &(xi, eta) in refs {
                    let (i, j) = lat(ex, ey, xi, eta);
                    is_node[j * mx + i] = true;
                }
            }
        }
        for j in 0..my {
            for i in 0..mx {
                if is_node[j * mx + i] {
                    lattice[j * mx + i] = Some(nodes.len());
                    nodes.push(coord(i, j));
                }
            }
        }
        let mut elements = Vec::with_capacity(nx * ny);
        for ey in 0..ny {
            for ex in 0..nx {
                let ids = refs
                    .iter()
                    .map(|&(xi, eta)| {
                        let (i, j) = lat(ex, ey, xi, eta);
                        lattice[j * mx + i].expect("element node is on the lattice")
                    })
                    .collect();
                let rect = Rect { xc: x0 + (ex as f64 + 0.5) * hx, yc: y0 + (ey as f64 + 0.5) * hy, hx, hy };
                elements.push(Element { rect, nodes: ids, ix: ex, iy: ey });
            }
        }
        // Constraints.
        let dpn = element.dofs_per_node();
        let ders = element.dof_derivatives();
        let tol = 1e-9 * hx.min(hy);
        let support = |e: Edge| scene.supports.iter().find(|s| s.edge == e).map(|s| s.kind);
        let mut fixed = vec![false; nodes.len() * dpn];
        for (n, p) in nodes.iter().enumerate() {
            for (k, &(a, b)) in ders.iter().enumerate() {
                let mut fix = false;
                // x = const lines: supports on x∓ edges, symmetry plane x = 0
                let on_xm = (p[0] - (-lx / 2.0)).abs() < tol && !mirror.x;
                let on_xp = (p[0] - lx / 2.0).abs() < tol;
                let on_ym = (p[1] - (-ly / 2.0)).abs() < tol && !mirror.y;
                let on_yp = (p[1] - ly / 2.0).abs() < tol;
                // simple: the DOFs with no derivative across the edge (a = 0 on x = const, b = 0 on
                // y = const); clamped: every DOF
                for (on, edge, simple) in [
                    (on_xm, Edge::XMinus, a == 0),
                    (on_xp, Edge::XPlus, a == 0),
                    (on_ym, Edge::YMinus, b == 0),
                    (on_yp, Edge::YPlus, b == 0),
                ] {
                    if on {
                        match support(edge) {
                            Some(SupportKind::Simple) => fix |= simple,
                            Some(SupportKind::Clamped) => fix = true,
                            None => {}
                        }
                    }
                }
                if mirror.x && p[0].abs() < tol && a % 2 == 1 {
                    fix = true;
                }
                if mirror.y && p[1].abs() < tol && b % 2 == 1 {
                    fix = true;
                }
                fixed[n * dpn + k] = fix;
            }
        }
        let mut free_index = vec![None; fixed.len()];
        let mut fixed_index = vec![None; fixed.len()];
        let (mut n_free, mut n_fixed) = (0, 0);
        for (g, &f) in fixed.iter().enumerate() {
            if f {
                fixed_index[g] = Some(n_fixed);
                n_fixed += 1;
            } else {
                free_index[g] = Some(n_free);
                n_free += 1;
            }
        }
        // Contact nodes: vertices with free w.
        let wd = element.w_dof();
        let mut contact_nodes = Vec::new();
        let mut vertex_contact = vec![None; (nx + 1) * (ny + 1)];
        if scene.foundation.model != FoundationModel::None {
            for iy in 0..=ny {
                for ix in 0..=nx {
                    let n = lattice[(iy * r) * mx + ix * r].expect("vertex is a node");
                    if free_index[n * dpn + wd].is_some() {
                        vertex_contact[iy * (nx + 1) + ix] = Some(contact_nodes.len());
                        contact_nodes.push(n);
                    }
                }
            }
        }
        let mut model = Model {
            element,
            material,
            mirror,
            region,
            nx,
            ny,
            hx,
            hy,
            nodes,
            elements,
            lattice,
            lattice_r: r,
            dofs_per_node: dpn,
            free_index,
            fixed_index,
            n_free,
            n_fixed,
            contact_nodes,
            vertex_contact,
            tensionless_winkler: scene.foundation.model == FoundationModel::Winkler
                && scene.foundation.contact == crate::scene::Contact::Tensionless,
            rigid_modes: Vec::new(),
        };
        model.rigid_modes = model.compute_rigid_modes();
        model
    }

    /// Node id of vertex (ix, iy), 0 ≤ ix ≤ nx, 0 ≤ iy ≤ ny.
    pub fn vertex_node(&self, ix: usize, iy: usize) -> usize {
        let r = self.lattice_r;
        let mx = r * self.nx + 1;
        self.lattice[(iy * r) * mx + ix * r].expect("vertex is a node")
    }

    /// Global DOF numbers of an element, node-major.
    pub fn element_dofs(&self, e: &Element) -> Vec<usize> {
        let dpn = self.dofs_per_node;
        e.nodes.iter().flat_map(|&n| (0..dpn).map(move |k| n * dpn + k)).collect()
    }

    /// The rigid motion `c0 + c1 x + c2 y` evaluated at every global DOF.
    pub fn rigid_motion(&self, c: [f64; 3]) -> Vec<f64> {
        let dpn = self.dofs_per_node;
        let ders = self.element.dof_derivatives();
        let mut u = vec![0.0; self.nodes.len() * dpn];
        for (n, p) in self.nodes.iter().enumerate() {
            for (k, &(a, b)) in ders.iter().enumerate() {
                u[n * dpn + k] = match (a, b) {
                    (0, 0) => c[0] + c[1] * p[0] + c[2] * p[1],
                    (1, 0) => c[1],
                    (0, 1) => c[2],
                    _ => 0.0,
                };
            }
        }
        u
    }

    /// The rigid motion `c0 + c1 x + c2 y` split into its free-DOF and constrained-DOF parts
    /// (the layouts of `K` / `R` and of `K_fixed` / `R_fixed`).
    pub fn rigid_motion_split(&self, c: [f64; 3]) -> (Vec<f64>, Vec<f64>) {
        let phi = self.rigid_motion(c);
        let (mut free, mut fixed) = (vec![0.0; self.n_free], vec![0.0; self.n_fixed]);
        for (g, &p) in phi.iter().enumerate() {
            if let Some(i) = self.free_index[g] {
                free[i] = p;
            }
            if let Some(i) = self.fixed_index[g] {
                fixed[i] = p;
            }
        }
        (free, fixed)
    }

    fn compute_rigid_modes(&self) -> Vec<Vec<f64>> {
        // Columns: the three candidate motions, scaled so that each has unit size over the
        // modelled region (w = 1, w = x/L, w = y/L).
        let l = (self.region[1] - self.region[0]).max(self.region[3] - self.region[2]);
        let cand: Vec<Vec<f64>> = [[1.0, 0.0, 0.0], [0.0, 1.0 / l, 0.0], [0.0, 0.0, 1.0 / l]]
            .iter()
            .map(|&c| self.rigid_motion(c))
            .collect();
        // Constrained rows must vanish: null space of C (n_fixed × 3) via SVD.
        let mut c = nalgebra::DMatrix::<f64>::zeros(self.n_fixed.max(1), 3);
        for (g, fi) in self.fixed_index.iter().enumerate() {
            if let Some(i) = fi {
                for k in 0..3 {
                    c[(*i, k)] = cand[k][g];
                }
            }
        }
        let null: Vec<nalgebra::DVector<f64>> = if self.n_fixed == 0 {
            (0..3).map(|k| nalgebra::DVector::from_fn(3, |i, _| if i == k { 1.0 } else { 0.0 })).collect()
        } else {
            let svd = c.clone().svd(false, true);
            let vt = svd.v_t.expect("requested V");
            let smax = svd.singular_values.max().max(1.0);
            let mut sv: Vec<f64> = svd.singular_values.iter().copied().collect();
            sv.resize(3, 0.0);
            (0..3)
                .filter(|&k| k >= svd.singular_values.len() || sv[k] <= 1e-10 * smax)
                .map(|k| vt.row(k).transpose())
                .collect()
        };
        // Combine and restrict to free DOFs, then Gram–Schmidt.
        let mut modes: Vec<Vec<f64>> = Vec::new();
        for v in null {
            let mut m = vec![0.0; self.n_free];
            for (g, fi) in self.free_index.iter().enumerate() {
                if let Some(i) = fi {
                    m[*i] = (0..3).map(|k| v[k] * cand[k][g]).sum();
                }
            }
            for p in &modes {
                let d: f64 = m.iter().zip(p).map(|(a, b)| a * b).sum();
                m.iter_mut().zip(p).for_each(|(a, b)| *a -= d * b);
            }
            let nrm = m.iter().map(|a| a * a).sum::<f64>().sqrt();
            if nrm > 1e-12 {
                m.iter_mut().for_each(|a| *a /= nrm);
                modes.push(m);
            }
        }
        modes
    }

    /// The element containing a point of the modelled region, and the reference coordinates
    /// (snapped onto the element's sides, [`snap_reference`]). A point on an inter-element side
    /// takes the element with the larger index along x (and y); since the plate elements are
    /// conforming in w, the nodal load of a point load on a side is the same from either element.
    pub fn locate(&self, x: f64, y: f64) -> (usize, f64, f64) {
        let fx = ((x - self.region[0]) / self.hx).floor();
        let fy = ((y - self.region[2]) / self.hy).floor();
        let ix = (fx.max(0.0) as usize).min(self.nx - 1);
        let iy = (fy.max(0.0) as usize).min(self.ny - 1);
        let e = iy * self.nx + ix;
        let (xi, eta) = self.elements[e].rect.to_reference(x, y);
        (e, snap_reference(xi), snap_reference(eta))
    }

    /// Every element whose closed rectangle contains the point (1 inside an element, 2 on an
    /// inter-element side, up to 4 at a vertex), with the point's reference coordinates in each.
    /// Fields that are discontinuous between elements (moments, shears) are averaged over these,
    /// which keeps the reported values independent of the element numbering — and hence of the
    /// symmetry used. "On a side" is [`ON_SIDE`] in units of the element size.
    pub fn locate_all(&self, x: f64, y: f64) -> Vec<(usize, f64, f64)> {
        let fx = (x - self.region[0]) / self.hx;
        let fy = (y - self.region[2]) / self.hy;
        let cand = |f: f64, n: usize| -> Vec<usize> {
            let r = f.round();
            if (f - r).abs() <= ON_SIDE {
                let k = r as i64;
                [k - 1, k].into_iter().filter(|&i| i >= 0 && (i as usize) < n).map(|i| i as usize).collect()
            } else {
                vec![(f.floor().max(0.0) as usize).min(n - 1)]
            }
        };
        let mut out = Vec::with_capacity(4);
        for iy in cand(fy, self.ny) {
            for ix in cand(fx, self.nx) {
                let e = iy * self.nx + ix;
                let (xi, eta) = self.elements[e].rect.to_reference(x, y);
                out.push((e, snap_reference(xi), snap_reference(eta)));
            }
        }
        out
    }

    /// Map a point of the full plate into the modelled region: returns the point and the
    /// parity signs (sx, sy) = −1 where a mirror was applied.
    pub fn fold(&self, x: f64, y: f64) -> ([f64; 2], f64, f64) {
        let (mut px, mut sx) = (x, 1.0);
        let (mut py, mut sy) = (y, 1.0);
        if self.mirror.x && x < 0.0 {
            px = -x;
            sx = -1.0;
        }
        if self.mirror.y && y < 0.0 {
            py = -y;
            sy = -1.0;
        }
        ([px, py], sx, sy)
    }

    /// Free DOF count of the full DOF vector length.
    pub fn n_dofs(&self) -> usize {
        self.nodes.len() * self.dofs_per_node
    }

    /// Expand a free-DOF vector to all DOFs (constrained DOFs are zero).
    pub fn expand(&self, u_free: &[f64]) -> Vec<f64> {
        self.free_index.iter().map(|fi| fi.map_or(0.0, |i| u_free[i])).collect()
    }
}

/// A point within `ON_SIDE` element sizes of an element side lies on it. The scene's
/// coordinates and the generated node coordinates each carry rounding of a few ε·L/h (below
/// 1e-12 for meshes of up to 10⁴ elements a side), so a load typed at a node or on a mesh line,
/// in any unit system, is found exactly there; without the snap a load on a supported edge
/// leaked ~ε of itself into the free nodes, which a soft foundation amplified into deflections
/// that depended on the units (fuzz findings of 2026-12-18, tests/data/regressions/README.md).
pub const ON_SIDE: f64 = 1e-9;

/// A reference coordinate clamped to [−1, 1] and snapped onto ±1 within `2·ON_SIDE` (the
/// reference interval is two element sizes long).
pub fn snap_reference(xi: f64) -> f64 {
    if (xi - 1.0).abs() <= 2.0 * ON_SIDE {
        1.0
    } else if (xi + 1.0).abs() <= 2.0 * ON_SIDE {
        -1.0
    } else {
        xi.clamp(-1.0, 1.0)
    }
}
