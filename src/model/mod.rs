//! The discrete model of a scene: the mesh over the modelled (symmetric) part of the plate,
//! node and DOF numbering, constraints (supports, symmetry planes), the contact nodes and the
//! rigid-body modes that the constraints leave.
//!
//! **Mesh.** The plate's grid ([`layout`]: $n_x \times n_y$ equal cells over its bounding box, or
//! the graded lines of `mesh.size`) restricted to the modelled part — for a mirror plane
//! $x = c_x$ the cells with $x \ge c_x$. The elements are the grid cells that are plate (inside
//! the outline, outside the openings), each with its zone's material and soil modulus. Nodes
//! live on a lattice of $(r n_x + 1)\times(r n_y + 1)$ points with $r = 2$ for the 8-node
//! serendipity element (lattice points at both odd indices, element centres, are not nodes) and
//! $r = 1$ for the 4-node Bogner–Fox–Schmit element; only the points some element uses are nodes.
//! A tensor grid keeps every element a rectangle and the mesh conforming (no hanging nodes), for
//! BFS as for Q8; an opening's edge or a re-entrant corner is an ordinary free boundary.
//!
//! **Constraints.** Every DOF of a node is a derivative $\partial_x^a \partial_y^b w$ (or the
//! slope standing for it, [`crate::element::PlateElement::dof_derivatives`]). On a supported
//! stretch along $x = \text{const}$: a simple (hard) support fixes the DOFs with $a = 0$ (w and
//! its tangential derivatives), a clamped one all of them; a symmetry plane $x = c_x$ fixes the
//! DOFs with $a$ odd. Stretches along $y = \text{const}$ likewise with $b$. An `edge = "x-"`
//! support of an `lx`/`ly` plate is the stretch along that side.
//!
//! **Contact nodes** are the element vertices whose deflection is free: the contact pressure is
//! interpolated bilinearly on the vertices (the paper, §3.1: "the elastic foundation reaction is
//! interpolated using the nodal points of the vertices of the element"); at a supported vertex
//! the support carries the load.
//!
//! **Rigid-body modes.** The plate's zero-energy motions are spanned by $w = 1$, $w = x$,
//! $w = y$; those compatible with the constraints form $\Phi$ (columns orthonormal over the
//! free DOFs). A free plate has 3, a plate with one symmetry plane 2, a quarter plate 1.

pub mod layout;
pub mod symmetry;

use crate::element::{for_theory, Material, PlateElement, Rect};
use crate::scene::{Edge, FoundationModel, Scene, SupportAt, SupportKind};
pub use layout::{Axis, Layout};
pub use symmetry::Mirror;

/// One element of the mesh.
#[derive(Debug, Clone)]
pub struct Element {
    /// the element's rectangle
    pub rect: Rect,
    /// global node ids in the element's local node order
    pub nodes: Vec<usize>,
    /// element indices (ix, iy) in the modelled region's grid
    pub ix: usize,
    /// element index along y (see `ix`)
    pub iy: usize,
    /// index into [`Model::materials`]
    pub material: usize,
    /// Winkler modulus under the element (0 without a Winkler foundation)
    pub modulus: f64,
}

/// The discrete model.
pub struct Model {
    /// the plate element of the scene's theory
    pub element: &'static dyn PlateElement,
    /// the plate's own material (E, ν, t, shear factor), `materials[0]`
    pub material: Material,
    /// the distinct materials of the zones; 0 is the plate's own
    pub materials: Vec<Material>,
    /// the density of each material
    pub densities: Vec<f64>,
    /// the mirror planes of the modelled part
    pub mirror: Mirror,
    /// bounding box of the modelled region [x0, x1, y0, y1]
    pub region: [f64; 4],
    /// grid cells along x and y in the modelled region
    pub nx: usize,
    /// grid cells along y in the modelled region (see `nx`)
    pub ny: usize,
    /// the modelled region's grid lines along x
    pub xs: Axis,
    /// the modelled region's grid lines along y
    pub ys: Axis,
    /// grid cell (iy·nx + ix) → element index, `None` outside the plate or in an opening
    pub cell_element: Vec<Option<usize>>,
    /// node coordinates
    pub nodes: Vec<[f64; 2]>,
    /// the elements, row-major (x fastest), plate cells only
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
    /// the piles whose heads stand on the modelled part, in scene order (docs/method/piles.md)
    pub piles: Vec<PileSite>,
}

/// A pile head on the modelled part of the plate: where it couples to the mesh and which share
/// of the pile the part holds (½ on a mirror plane, ¼ on two).
#[derive(Debug, Clone, PartialEq)]
pub struct PileSite {
    /// index into the scene's `piles`
    pub pile: usize,
    /// the head's position
    pub at: [f64; 2],
    /// the share of the pile in the modelled part ([`Mirror::share`])
    pub share: f64,
    /// the pile's full axial stiffness
    pub stiffness: f64,
    /// bilateral (also in tension)
    pub tension: bool,
    /// the element the head lies in (the last of [`Model::hits`]: the largest index on a node or
    /// a side), and its reference coordinates there
    pub element: usize,
    /// ξ in that element
    pub xi: f64,
    /// η in that element
    pub eta: f64,
}

/// The supported stretches of a scene as segments (an `edge` support of an lx/ly plate is its
/// side) with their kind.
pub fn support_segments(scene: &Scene) -> Vec<([f64; 2], [f64; 2], SupportKind)> {
    let (hx, hy) = (scene.plate.lx / 2.0, scene.plate.ly / 2.0);
    scene
        .supports
        .iter()
        .map(|s| {
            let (a, b) = match s.at {
                SupportAt::Stretch { from, to } => (from, to),
                SupportAt::Edge(Edge::XMinus) => ([-hx, -hy], [-hx, hy]),
                SupportAt::Edge(Edge::XPlus) => ([hx, -hy], [hx, hy]),
                SupportAt::Edge(Edge::YMinus) => ([-hx, -hy], [hx, -hy]),
                SupportAt::Edge(Edge::YPlus) => ([-hx, hy], [hx, hy]),
            };
            (a, b, s.kind)
        })
        .collect()
}

impl Model {
    /// Build the model of a (validated) scene.
    pub fn new(scene: &Scene) -> Self {
        let layout = Layout::new(scene).expect("a validated scene has a layout");
        Self::with_layout(scene, &layout)
    }

    /// Build the model of a (validated) scene from its layout ([`Layout::new`]).
    pub fn with_layout(scene: &Scene, layout: &Layout) -> Self {
        let element = for_theory(scene.plate.theory);
        let shear_factor = scene.plate.shear_factor;
        let materials: Vec<Material> = layout
            .materials
            .iter()
            .map(|m| Material { young: m.young, poisson: m.poisson, thickness: m.thickness, shear_factor })
            .collect();
        let densities: Vec<f64> = layout.materials.iter().map(|m| m.density).collect();
        let material = materials[0];
        let mirror = symmetry::resolve(scene, layout);
        // the modelled part of each axis: from the mirror plane on, or whole
        let part = |axis: &Axis, mirrored: bool, c: f64, hi: f64| -> (Axis, usize) {
            let n = axis.cells();
            if !mirrored {
                return (axis.clone(), 0);
            }
            let first = n / 2;
            match axis.uniform {
                Some(_) => (Axis::uniform(c, hi, n - first), first),
                None => {
                    let mut lines = axis.lines[first..].to_vec();
                    lines[0] = c;
                    (Axis::graded(lines), first)
                }
            }
        };
        // (the half ends at the bounding box's edge, lx/2 for an lx/ly plate: the mesh of every
        // earlier version bit for bit)
        let (xs, ix0) = part(&layout.x, mirror.x, mirror.cx, layout.bbox[1]);
        let (ys, iy0) = part(&layout.y, mirror.y, mirror.cy, layout.bbox[3]);
        let (nx, ny) = (xs.cells(), ys.cells());
        let region = [xs.lines[0], xs.lines[nx], ys.lines[0], ys.lines[ny]];
        let refs = element.node_ref_coords();
        let r = if refs.len() > 4 { 2 } else { 1 };
        let (mx, my) = (r * nx + 1, r * ny + 1);
        // Lattice points that are nodes: those used by some element's local nodes.
        let lat = |ex: usize, ey: usize, xi: f64, eta: f64| -> (usize, usize) {
            let i = ex * r + ((xi + 1.0) * r as f64 / 2.0).round() as usize;
            let j = ey * r + ((eta + 1.0) * r as f64 / 2.0).round() as usize;
            (i, j)
        };
        let cell = |ex: usize, ey: usize| layout.cell(ex + ix0, ey + iy0);
        let mut lattice = vec![None; mx * my];
        let mut nodes = Vec::new();
        // Number nodes row by row (y outer, x inner) for a banded, predictable ordering.
        let mut is_node = vec![false; mx * my];
        for ey in 0..ny {
            for ex in 0..nx {
                if !cell(ex, ey).active {
                    continue;
                }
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
                    nodes.push([xs.lattice(i, r), ys.lattice(j, r)]);
                }
            }
        }
        let mut elements = Vec::with_capacity(nx * ny);
        let mut cell_element = vec![None; nx * ny];
        for ey in 0..ny {
            for ex in 0..nx {
                let c = cell(ex, ey);
                if !c.active {
                    continue;
                }
                let ids = refs
                    .iter()
                    .map(|&(xi, eta)| {
                        let (i, j) = lat(ex, ey, xi, eta);
                        lattice[j * mx + i].expect("element node is on the lattice")
                    })
                    .collect();
                let rect = Rect { xc: xs.centre(ex), yc: ys.centre(ey), hx: xs.width(ex), hy: ys.width(ey) };
                cell_element[ey * nx + ex] = Some(elements.len());
                elements.push(Element {
                    rect,
                    nodes: ids,
                    ix: ex,
                    iy: ey,
                    material: c.material,
                    modulus: c.modulus,
                });
            }
        }
        // Constraints.
        let dpn = element.dofs_per_node();
        let ders = element.dof_derivatives();
        let tol = 1e-9 * xs.min_width().min(ys.min_width());
        // a node on a supported stretch: within the validation's tolerance of it (1e-9 of the
        // plate's extent; breakpoints closer than that are merged, so no two nodes are)
        let extent = (layout.bbox[1] - layout.bbox[0]).max(layout.bbox[3] - layout.bbox[2]);
        let support_tol = 1e-9 * extent;
        let segments = support_segments(scene);
        let mut fixed = vec![false; nodes.len() * dpn];
        for (n, p) in nodes.iter().enumerate() {
            for (k, &(a, b)) in ders.iter().enumerate() {
                let mut fix = false;
                // simple: the DOFs with no derivative across the stretch (a = 0 on x = const,
                // b = 0 on y = const); clamped: every DOF
                for &(s0, s1, kind) in &segments {
                    if crate::geometry::polygon::distance_to_segment(*p, s0, s1) > support_tol {
                        continue;
                    }
                    let along_y = (s0[0] - s1[0]).abs() <= (s0[1] - s1[1]).abs();
                    match kind {
                        SupportKind::Simple => fix |= if along_y { a == 0 } else { b == 0 },
                        SupportKind::Clamped => fix = true,
                    }
                }
                if mirror.x && (p[0] - mirror.cx).abs() < tol && a % 2 == 1 {
                    fix = true;
                }
                if mirror.y && (p[1] - mirror.cy).abs() < tol && b % 2 == 1 {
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
                    let Some(n) = lattice[(iy * r) * mx + ix * r] else { continue };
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
            materials,
            densities,
            mirror,
            region,
            nx,
            ny,
            xs,
            ys,
            cell_element,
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
            piles: Vec::new(),
        };
        let tol = 1e-9 * model.h_min();
        model.piles = scene
            .piles
            .iter()
            .enumerate()
            .filter_map(|(i, p)| {
                let share = mirror.share(p.at[0], p.at[1], tol)?;
                // the last of the elements whose closed rectangle holds the head (snapped onto
                // their sides within ON_SIDE): the same element in every unit system, and on a
                // node or a side the one of larger index, as the docs say
                let (element, xi, eta) = *model.hits(p.at[0], p.at[1]).last().expect("hits is never empty");
                Some(PileSite {
                    pile: i,
                    at: p.at,
                    share,
                    stiffness: p.stiffness,
                    tension: p.tension,
                    element,
                    xi,
                    eta,
                })
            })
            .collect();
        model.rigid_modes = model.compute_rigid_modes();
        model
    }

    /// The full plate's centre: the mirror planes where used, else the modelled region's middle
    /// (0, 0 for an lx/ly plate); the reference point of the rigid motions and the balance's
    /// moments.
    pub fn centre(&self) -> [f64; 2] {
        [
            if self.mirror.x { self.mirror.cx } else { 0.5 * (self.region[0] + self.region[1]) },
            if self.mirror.y { self.mirror.cy } else { 0.5 * (self.region[2] + self.region[3]) },
        ]
    }

    /// The material of an element.
    pub fn material_of(&self, e: &Element) -> &Material {
        &self.materials[e.material]
    }

    /// The smallest element side: the length scale of geometric tolerances.
    pub fn h_min(&self) -> f64 {
        self.xs.min_width().min(self.ys.min_width())
    }

    /// Whether the grid lines are equally spaced along both axes (every element the same
    /// rectangle; zones may still change materials and soils): the half-space's convolution
    /// structure holds (offset table, FFT).
    pub fn is_uniform(&self) -> bool {
        self.xs.uniform.is_some() && self.ys.uniform.is_some()
    }

    /// Whether every grid cell of the modelled part is an element (no opening, a rectangle).
    pub fn is_full_grid(&self) -> bool {
        self.elements.len() == self.nx * self.ny
    }

    /// The full plate's grid lines along x and y (the modelled part's mirrored about the
    /// symmetry planes), and which of its cells are plate (row-major, x fastest).
    pub fn full_grid(&self) -> (Vec<f64>, Vec<f64>, Vec<bool>) {
        let xs = self.xs.full_lines(self.mirror.x);
        let ys = self.ys.full_lines(self.mirror.y);
        let mut cells = Vec::with_capacity((xs.len() - 1) * (ys.len() - 1));
        for j in 0..ys.len() - 1 {
            for i in 0..xs.len() - 1 {
                let ([px, py], _, _) = self.fold(0.5 * (xs[i] + xs[i + 1]), 0.5 * (ys[j] + ys[j + 1]));
                let (ix, _) = self.xs.locate(px);
                let (iy, _) = self.ys.locate(py);
                cells.push(self.element_at(ix, iy).is_some());
            }
        }
        (xs, ys, cells)
    }

    /// The element of grid cell (ix, iy), if that cell is plate.
    pub fn element_at(&self, ix: usize, iy: usize) -> Option<usize> {
        if ix < self.nx && iy < self.ny {
            self.cell_element[iy * self.nx + ix]
        } else {
            None
        }
    }

    /// Node id of vertex (ix, iy), 0 ≤ ix ≤ nx, 0 ≤ iy ≤ ny; `None` where no element has that
    /// vertex (outside the plate, inside an opening).
    pub fn vertex_node(&self, ix: usize, iy: usize) -> Option<usize> {
        let r = self.lattice_r;
        let mx = r * self.nx + 1;
        self.lattice[(iy * r) * mx + ix * r]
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
        // modelled region (w = 1, w = (x − x_c)/L, w = (y − y_c)/L about the full plate's centre,
        // so that a raft far from the origin keeps its digits; x_c = 0 for an lx/ly plate).
        let l = (self.region[1] - self.region[0]).max(self.region[3] - self.region[2]);
        let [xc, yc] = self.centre();
        let cand: Vec<Vec<f64>> = [[1.0, 0.0, 0.0], [-xc / l, 1.0 / l, 0.0], [-yc / l, 0.0, 1.0 / l]]
            .iter()
            .map(|&c| self.rigid_motion(c))
            .collect();
        // Constrained rows must vanish: null space of C (n_fixed × 3) via SVD; so must the
        // deflection at a pile that pulls as it pushes (a bilateral spring in K: docs/method/piles.md).
        let springs: Vec<&PileSite> = self.piles.iter().filter(|p| p.tension).collect();
        let rows = self.n_fixed + springs.len();
        // (at least 3 rows, zero-padded, so that the SVD's V is the full 3 × 3 basis)
        let mut c = nalgebra::DMatrix::<f64>::zeros(rows.max(3), 3);
        for (g, fi) in self.fixed_index.iter().enumerate() {
            if let Some(i) = fi {
                for k in 0..3 {
                    c[(*i, k)] = cand[k][g];
                }
            }
        }
        for (j, p) in springs.iter().enumerate() {
            let w = [1.0, (p.at[0] - xc) / l, (p.at[1] - yc) / l];
            for k in 0..3 {
                c[(self.n_fixed + j, k)] = w[k];
            }
        }
        let null: Vec<nalgebra::DVector<f64>> = if rows == 0 {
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
    /// takes the element with the larger index along x (and y) among the plate's elements there;
    /// since the plate elements are conforming in w, the nodal load of a point load on a side is
    /// the same from either element.
    pub fn locate(&self, x: f64, y: f64) -> (usize, f64, f64) {
        // the floor cell of the uniform mesh first (what a point on a side has always taken)
        let (ix, _) = self.xs.locate(x);
        let (iy, _) = self.ys.locate(y);
        if let Some(e) = self.element_at(ix, iy) {
            let (xi, eta) = self.elements[e].rect.to_reference(x, y);
            return (e, snap_reference(xi), snap_reference(eta));
        }
        let hits = self.locate_all(x, y);
        match hits.last() {
            Some(&h) => h,
            None => {
                // not on the plate (a point the validation let through only by its tolerance):
                // the nearest element
                let e = (0..self.elements.len())
                    .min_by(|&a, &b| {
                        let d = |e: usize| {
                            let r = &self.elements[e].rect;
                            ((x - r.xc).abs() - r.hx / 2.0)
                                .max(0.0)
                                .hypot(((y - r.yc).abs() - r.hy / 2.0).max(0.0))
                        };
                        d(a).total_cmp(&d(b))
                    })
                    .expect("a model has elements");
                let (xi, eta) = self.elements[e].rect.to_reference(x, y);
                (e, snap_reference(xi), snap_reference(eta))
            }
        }
    }

    /// Every element whose closed rectangle contains the point (1 inside an element, 2 on an
    /// inter-element side, up to 4 at a vertex; fewer on the outline or an opening's edge), with
    /// the point's reference coordinates in each, in increasing cell order. Fields that are
    /// discontinuous between elements (moments, shears) are averaged over these, which keeps the
    /// reported values independent of the element numbering — and hence of the symmetry used.
    /// "On a side" is [`ON_SIDE`] in units of the element size.
    pub fn locate_all(&self, x: f64, y: f64) -> Vec<(usize, f64, f64)> {
        let cand = |axis: &Axis, v: f64| -> Vec<usize> {
            let n = axis.cells();
            let (i, f) = axis.locate(v);
            let r = f.round();
            if (f - r).abs() <= ON_SIDE {
                let k = r as i64;
                [k - 1, k].into_iter().filter(|&i| i >= 0 && (i as usize) < n).map(|i| i as usize).collect()
            } else {
                vec![i]
            }
        };
        let mut out = Vec::with_capacity(4);
        for iy in cand(&self.ys, y) {
            for ix in cand(&self.xs, x) {
                if let Some(e) = self.element_at(ix, iy) {
                    let (xi, eta) = self.elements[e].rect.to_reference(x, y);
                    out.push((e, snap_reference(xi), snap_reference(eta)));
                }
            }
        }
        out
    }

    /// [`Self::locate_all`], or the nearest element ([`Self::locate`]) for a point that lies off
    /// every element by no more than the scene's tolerance: never empty.
    pub fn hits(&self, x: f64, y: f64) -> Vec<(usize, f64, f64)> {
        let hits = self.locate_all(x, y);
        if hits.is_empty() {
            vec![self.locate(x, y)]
        } else {
            hits
        }
    }

    /// Map a point of the full plate into the modelled region: returns the point and the
    /// parity signs (sx, sy) = −1 where a mirror was applied.
    pub fn fold(&self, x: f64, y: f64) -> ([f64; 2], f64, f64) {
        let (mut px, mut sx) = (x, 1.0);
        let (mut py, mut sy) = (y, 1.0);
        if self.mirror.x && x < self.mirror.cx {
            px = 2.0 * self.mirror.cx - x;
            sx = -1.0;
        }
        if self.mirror.y && y < self.mirror.cy {
            py = 2.0 * self.mirror.cy - y;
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
