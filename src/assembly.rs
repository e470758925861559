//! Assembly of the discrete plate–foundation system of a model:
//!
//! $$ \bar J_1 = \tfrac12 \mathbf u^\top K \mathbf u - \tfrac12 \mathbf r^\top T \mathbf r
//!    + \mathbf r^\top A \mathbf u - \mathbf u^\top R \qquad (20) $$
//!
//! * $K$ — plate stiffness over the free DOFs, by its lower triangle in compressed columns,
//!   assembled in place (`src/assembly/stiffness.rs`), and its rows at the constrained DOFs (triplets, for the
//!   support reactions); its nested-dissection ordering starts on a thread of its own as soon
//!   as K is assembled ([`PlateOrder`]);
//! * $R$ — consistent nodal loads of the part of the scene's loads inside the modelled region
//!   (a point load on a symmetry plane counts half per plane);
//! * $A$ — coupling matrix (eq. 21), $n_c \times n_{free}$ (and its constrained columns);
//! * $T$ — foundation flexibility (eq. 22), $n_c\times n_c$: sparse for Winkler
//!   ([`winkler`]), dense for the elastic half-space ([`half_space`], stored as a full set of
//!   triplets so that every formulation uses one code path).
//!
//! Nothing is assembled that the scene does not call for: no $A$, $T$ without a foundation.

use crate::element::Side;
use crate::foundation::{element_pressure, half_space, half_space_cells, half_space_fft, winkler};
use crate::model::Model;
use crate::scene::{Edge, FoundationModel, Load, Pressure, Scene};
use crate::sparse::{SymLower, Triplets};
use nalgebra::DVector;
use std::sync::Arc;

mod loads;
mod stiffness;

pub use loads::element_load;
use loads::scene_loads;

/// The assembled system.
#[allow(non_snake_case)]
pub struct System {
    /// stiffness, free × free, by its lower triangle ([`SymLower`], assembled in place:
    /// `assembly/stiffness.rs`); shared, not copied, by the factorizations that keep it for
    /// their residuals ([`crate::formulation::rigid_split`])
    pub K: Arc<SymLower>,
    /// ‖K‖∞ ([`SymLower::norm_inf`]), the scale of equilibrium residuals; computed once here
    /// (a pass over K that the certificate and every factorization's backward error would
    /// otherwise repeat)
    pub K_norm: f64,
    /// the plate block's fill-reducing ordering, computed in the background from K
    /// ([`PlateOrder`]); the sparse factorizations of the plate–foundation matrix read it
    pub plate_order: PlateOrder,
    /// stiffness rows of the constrained DOFs, fixed × free
    pub K_fixed: Triplets,
    /// loads on the free DOFs
    pub R: Vec<f64>,
    /// loads on the constrained DOFs
    pub R_fixed: Vec<f64>,
    /// coupling, contact × free (eq. 21)
    pub A: Triplets,
    /// coupling columns of the constrained DOFs, contact × fixed
    pub A_fixed: Triplets,
    /// flexibility, contact × contact (eq. 22); no entries when `T_op` holds it
    pub T: Triplets,
    /// the half-space flexibility applied matrix-free (FFT convolution,
    /// [`half_space_fft`]); `None`: `T` holds the matrix
    pub T_op: Option<Box<half_space_fft::FftFlexibility>>,
    /// ∫ H_i dS over the modelled region: the tributary area of each contact node (the
    /// element area for one constant pressure per element)
    pub weights: Vec<f64>,
    /// the pressure discretization: bilinear on the vertices (the contact unknowns are
    /// `Model::contact_nodes`) or constant per element (the unknowns are `Model::elements`)
    pub pressure: Pressure,
    /// position of each contact unknown (its vertex, or its element's centre)
    pub points: Vec<[f64; 2]>,
    /// the number of soil contact unknowns: rows `0..n_soil` of A and T are the soil's, rows
    /// `n_soil..` the compression-only piles' ([`Self::piles`])
    pub n_soil: usize,
    /// the piles of the modelled part, each a row of A and T (compression only) or a spring in K
    /// (bilateral) — docs/method/piles.md
    pub piles: Vec<PileRow>,
    /// total vertical load on the FULL plate (from the scene)
    pub total_load: f64,
    /// total vertical load on the modelled part
    pub model_load: f64,
    /// the half-space's edge compliance $\kappa = 4(1-\nu_s^2)/(3E_s)$: at a smooth edge of
    /// the contact a pressure $A\sqrt d$ inside leaves the gap $\kappa A d^{3/2}$ outside
    /// (docs/method/post-processing.md §4); the contact boundary's crossings follow it
    /// ([`crate::post::contour`]). Only for a tensionless half-space: 0 for a bilateral one
    /// (no free contact edge), for Winkler springs and without soil
    pub edge_compliance: f64,
}

/// A pile of the modelled part as the system holds it. Its head deflection is
/// $w_p = N_w(\xi_p, \eta_p)\,\mathbf u_e$ (the element's own interpolation at the head, so a
/// head between nodes is coupled consistently); its stiffness in the part is $k_p = s\,k$ with s
/// the part's share ([`crate::model::PileSite::share`]).
///
/// * compression only: contact unknown $n_{soil} + j$ with the unknown $r = F/a_p$ (the force
///   over the nominal area $a_p$, the area of the element at the head, so that it is a
///   pressure like the soil's, in every unit system), coupling row $a_p N_w$ in $A$, flexibility
///   $T = a_p^2/k_p$ and weight $a_p$: eq. (24) row by row says $F = k_p w_p$ in contact,
///   $F = 0 \le$ and $w_p \le 0$ lifted off;
/// * bilateral: $k_p N_w^\top N_w$ added to the element's stiffness (no contact unknown).
#[derive(Debug, Clone)]
pub struct PileRow {
    /// index into `Model::piles`
    pub site: usize,
    /// the contact unknown (row of A and T) of a compression-only pile; `None` for a spring in K
    pub row: Option<usize>,
    /// the nominal area $a_p$ (the weight of its row)
    pub area: f64,
    /// the stiffness in the modelled part, $s\,k$
    pub k: f64,
    /// $N_w$ at the head over the free DOFs (index, value)
    pub free: Vec<(usize, f64)>,
    /// $N_w$ at the head over the constrained DOFs (index, value)
    pub fixed: Vec<(usize, f64)>,
}

impl PileRow {
    /// The head deflection $w_p = N_w \mathbf u$ (constrained DOFs are zero).
    pub fn deflection(&self, u: &[f64]) -> f64 {
        self.free.iter().map(|&(j, v)| v * u[j]).sum()
    }
    /// The pile's force in the modelled part: $a_p r$ (compression only, from the contact
    /// unknowns `r`) or $k_p w_p$ (a spring, from the free DOFs `u`).
    pub fn force(&self, u: &[f64], r: &[f64]) -> f64 {
        match self.row {
            Some(i) => self.area * r[i],
            None => self.k * self.deflection(u),
        }
    }
}

/// The nested-dissection ordering of the plate's DOFs ([`crate::factorization::plate_order`]),
/// computed from the mesh alone — its node graph, not K's entries — on a thread of its own that
/// starts before K is assembled and so runs while K, A, T and the loads are; read by every sparse
/// factorization of the plate–foundation matrix on this system (the bilateral one, each fresh
/// active-set factorization, formulation 2's Schur complement). Only a scene with a foundation
/// starts it; without one (or without a thread) it is computed when first asked for.
pub struct PlateOrder(std::sync::Mutex<OrderState>);

/// The thread while it runs, then its ordering.
#[derive(Default)]
struct OrderState {
    running: Option<std::thread::JoinHandle<crate::factorization::LeadOrdering>>,
    done: Option<Arc<crate::factorization::LeadOrdering>>,
}

impl PlateOrder {
    /// Starts the ordering of `model`'s mesh on a thread of its own (none if no thread can be
    /// started: [`Self::get`] then computes it).
    fn start(model: &Model) -> Self {
        let mesh = dissection_mesh(model);
        let job = move || crate::factorization::plate_order(&mesh);
        let running = std::thread::Builder::new().name("plate order".into()).spawn(job).ok();
        Self(std::sync::Mutex::new(OrderState { running, done: None }))
    }

    /// Not started (a scene without a foundation).
    fn none() -> Self {
        Self(std::sync::Mutex::new(OrderState::default()))
    }

    /// The ordering of `model`'s mesh (the system's), waiting for its thread if it still runs,
    /// computed here if none ran or it failed.
    pub fn get(&self, model: &Model) -> Arc<crate::factorization::LeadOrdering> {
        let mut state = self.0.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(handle) = state.running.take() {
            state.done = handle.join().ok().map(Arc::new);
        }
        state
            .done
            .get_or_insert_with(|| Arc::new(crate::factorization::plate_order(&dissection_mesh(model))))
            .clone()
    }
}

/// `model`'s mesh as the nested dissection reads it (a copy of its node lists, positions and
/// free DOF numbers, for the ordering's thread).
fn dissection_mesh(model: &Model) -> crate::factorization::nested_dissection::Mesh {
    crate::factorization::nested_dissection::Mesh {
        element_nodes: model.elements.iter().flat_map(|e| e.nodes.iter().copied()).collect(),
        nodes_per_element: model.elements.first().map_or(0, |e| e.nodes.len()),
        coords: model.nodes.clone(),
        dofs_per_node: model.dofs_per_node,
        free_index: model.free_index.clone(),
        n_free: model.n_free,
    }
}

/// Total vertical load of a scene on the full plate (the self-weight included), from the scene's
/// geometry: [`self_weight_load`] plus [`applied_load`]. Independent of the symmetry used, so
/// that the certificate's balance compares the modelled part's loads with it.
pub fn total_load(scene: &Scene) -> f64 {
    self_weight_load(scene) + applied_load(scene)
}

/// The plate's self-weight on the full plate: ρ g t times the plate's area (outline minus
/// openings), or, for zoned plates, cell by cell on the full grid ([`crate::model::layout`]).
pub fn self_weight_load(scene: &Scene) -> f64 {
    if scene.zones.iter().any(|z| z.density.is_some() || z.thickness.is_some()) && scene.gravity > 0.0 {
        let layout = crate::model::Layout::new(scene).expect("a validated scene has a layout");
        let (nx, ny) = layout.size();
        let mut w = 0.0;
        for iy in 0..ny {
            for ix in 0..nx {
                let c = layout.cell(ix, iy);
                if c.active {
                    let m = &layout.materials[c.material];
                    w += m.density * scene.gravity * m.thickness * layout.x.width(ix) * layout.y.width(iy);
                }
            }
        }
        w
    } else {
        scene.self_weight().map_or(0.0, |l| match l {
            Load::Uniform { pressure } => pressure * scene.plate_area(),
            _ => 0.0,
        })
    }
}

/// The resultant of the scene's loads and columns on the full plate (no self-weight): a
/// uniform pressure times the plate's area, a patch's pressure times the area of the patch
/// that is plate (polygon clipping), a line load's mean times its length.
pub fn applied_load(scene: &Scene) -> f64 {
    let (outer, holes) = scene.region();
    let on_plate =
        |rect: [f64; 4]| outer.clipped_area(rect) - holes.iter().map(|h| h.clipped_area(rect)).sum::<f64>();
    scene
        .loads
        .iter()
        .map(|l| match l {
            Load::Point { force, .. } => *force,
            Load::Uniform { pressure } => pressure * scene.plate_area(),
            Load::Patch { x, y, pressure } => pressure * on_plate([x[0], x[1], y[0], y[1]]),
            Load::EdgeMoment { .. } => 0.0,
            Load::Line { from, to, force } => {
                0.5 * (force[0] + force[1]) * (to[0] - from[0]).hypot(to[1] - from[1])
            }
        })
        .sum::<f64>()
        + scene.columns.iter().map(|c| c.force).sum::<f64>()
}

/// The number of contact unknowns (the rows of A and T): the soil's ([`soil_unknowns`]) and
/// one per compression-only pile of the modelled part.
pub fn contact_unknowns(model: &Model, scene: &Scene) -> usize {
    soil_unknowns(model, scene) + model.piles.iter().filter(|p| !p.tension).count()
}

/// The soil's contact unknowns (without the piles'): the contact nodes, or the elements for one
/// constant pressure per element, none without a foundation.
pub fn soil_unknowns(model: &Model, scene: &Scene) -> usize {
    match scene.foundation.model {
        FoundationModel::None => model.contact_nodes.len(),
        _ if scene.foundation.pressure != Pressure::Bilinear => model.elements.len(),
        _ => model.contact_nodes.len(),
    }
}

impl System {
    /// The plate block's ordering for a factorization of this system's plate–foundation matrix
    /// (`model` is the system's): [`PlateOrder::get`].
    pub fn plate_ordering(&self, model: &Model) -> Arc<crate::factorization::LeadOrdering> {
        self.plate_order.get(model)
    }

    /// The displacement scale of the contact nodes: max |(A u)ᵢ / ∫Hᵢ|, the largest nodal
    /// plate deflection seen by the foundation. Gaps are measured against it (never against
    /// the gaps alone: with the plate in contact everywhere they are round-off).
    pub fn nodal_deflection_max(&self, u: &[f64]) -> f64 {
        let au = self.A.mul_vec(u);
        au.iter().zip(&self.weights).map(|(v, a)| (v / a).abs()).fold(0.0, f64::max)
    }

    /// The nodes whose DOFs contact unknown `c` couples: its vertex, its element's nodes (one
    /// pressure per element), or the nodes of the element at a pile's head.
    pub fn row_nodes(&self, model: &Model, c: usize) -> Vec<usize> {
        if c >= self.n_soil {
            let p = self.piles.iter().find(|p| p.row == Some(c)).expect("a pile row");
            return model.elements[model.piles[p.site].element].nodes.clone();
        }
        if self.pressure != Pressure::Bilinear {
            model.elements[c].nodes.clone()
        } else {
            vec![model.contact_nodes[c]]
        }
    }

    /// The force of every pile of the modelled part (in `Model::piles` order) from the fields
    /// `u` (free DOFs) and `r` (contact unknowns).
    pub fn pile_forces(&self, u: &[f64], r: &[f64]) -> Vec<f64> {
        self.piles.iter().map(|p| p.force(u, r)).collect()
    }

    /// $T\mathbf r$, by the stored matrix or the matrix-free operator.
    pub fn t_mul(&self, r: &[f64]) -> Vec<f64> {
        match &self.T_op {
            Some(op) => op.apply(r),
            None => self.T.mul_vec(r),
        }
    }

    /// Assemble K, R (and A, T when the scene has a foundation).
    pub fn assemble(model: &Model, scene: &Scene) -> Self {
        Self::assemble_with(model, scene, false)
    }

    /// As [`Self::assemble`]; with `matrix_free`, a half-space $T$ is not stored but applied by
    /// FFT convolution ([`half_space_fft`], $O(n_c)$ memory).
    pub fn assemble_with(model: &Model, scene: &Scene, matrix_free: bool) -> Self {
        let el = model.element;
        let nf = model.n_free;
        let found = scene.foundation.model;
        let pressure =
            if found == FoundationModel::None { Pressure::Bilinear } else { scene.foundation.pressure };
        let per_element = pressure != Pressure::Bilinear;
        let nc = contact_unknowns(model, scene);
        let n_soil = soil_unknowns(model, scene);
        let piles = pile_rows(model, n_soil);
        let mut a = Triplets::new(nc, nf);
        let mut a_fixed = Triplets::new(nc, model.n_fixed);
        let mut t = Triplets::new(nc, nc);
        let mut weights = vec![0.0; nc];
        let mut f_all = vec![0.0; model.n_dofs()];
        // the ordering needs only the mesh: it runs while K is assembled (not for the matrix-free
        // path, whose one factorization of K is ordered by AMD: formulation::f2::PinnedInverse)
        let plate_order = if nc > 0 && nf > 0 { PlateOrder::start(model) } else { PlateOrder::none() };
        // Element matrices: one per distinct (rectangle size, material) — a uniform mesh of one
        // material has a single one, a graded mesh one per spacing pair.
        let stiff = ElementCache::new(model, |e| el.stiffness(&e.rect, model.material_of(e)), true);
        // a bilateral pile adds k_p N_wᵀ N_w to the stiffness of the element at its head
        let mut with_springs: std::collections::HashMap<usize, nalgebra::DMatrix<f64>> =
            std::collections::HashMap::new();
        for p in piles.iter().filter(|p| p.row.is_none()) {
            let site = &model.piles[p.site];
            let n = el.w_shape(&model.elements[site.element].rect, site.xi, site.eta);
            let ke = with_springs.entry(site.element).or_insert_with(|| stiff.get(site.element).clone());
            *ke += &n * n.transpose() * p.k;
        }
        let (k, k_fixed) =
            stiffness::assemble(model, &|e| with_springs.get(&e).unwrap_or_else(|| stiff.get(e)));
        drop(stiff);
        drop(with_springs);
        let k = Arc::new(k);
        // The pressure interpolation, hence A, is the same for every foundation; T per element
        // only for Winkler (the half-space T is dense and global).
        let ae_bil = (found != FoundationModel::None && !per_element)
            .then(|| ElementCache::new(model, |e| crate::foundation::coupling(el, &e.rect), false));
        // one constant pressure per element (src/foundation/element_pressure.rs)
        let collocation = pressure == Pressure::ConstantCollocation;
        let ae_const = (found != FoundationModel::None && per_element).then(|| {
            ElementCache::new(
                model,
                |e| {
                    let v = element_pressure::coupling(el, &e.rect, collocation);
                    nalgebra::DMatrix::from_column_slice(v.len(), 1, v.as_slice())
                },
                false,
            )
        });
        // every element adds at most 4 · its DOFs entries to A: reserved once, so that the list
        // is not regrown (each regrowth copies and faults in a fresh array)
        let n_el = model.elements.len();
        let el_dofs = model.elements.first().map_or(0, |e| e.nodes.len() * model.dofs_per_node);
        if ae_const.is_some() {
            a.entries.reserve(n_el * el_dofs);
        }
        for (ie, e) in model.elements.iter().enumerate() {
            let dofs = model.element_dofs(e);
            if let Some(cache) = &ae_const {
                let ae = cache.get(ie);
                let area = e.rect.hx * e.rect.hy;
                weights[ie] = area;
                for (lj, &gj) in dofs.iter().enumerate() {
                    if let Some(j) = model.free_index[gj] {
                        a.push(ie, j, ae[lj]);
                    } else if let Some(j) = model.fixed_index[gj] {
                        a_fixed.push(ie, j, ae[lj]);
                    }
                }
                if found == FoundationModel::Winkler {
                    t.push(ie, ie, area / e.modulus);
                }
            }
            if let Some(cache) = &ae_bil {
                let ae = cache.get(ie);
                let te = (found == FoundationModel::Winkler)
                    .then(|| winkler::flexibility(&e.rect, e.modulus, scene.foundation.interpolation));
                // vertex contact indices of the element's corners (local nodes 0..3)
                let corners: Vec<Option<usize>> = (0..4)
                    .map(|c| {
                        let (ix, iy) = match c {
                            0 => (e.ix, e.iy),
                            1 => (e.ix + 1, e.iy),
                            2 => (e.ix + 1, e.iy + 1),
                            _ => (e.ix, e.iy + 1),
                        };
                        model.vertex_contact[iy * (model.nx + 1) + ix]
                    })
                    .collect();
                let area = e.rect.hx * e.rect.hy;
                for (c, ci) in corners.iter().enumerate() {
                    let Some(ci) = *ci else { continue };
                    weights[ci] += 0.25 * area;
                    for (lj, &gj) in dofs.iter().enumerate() {
                        let v = ae[(c, lj)];
                        // (the free columns: row by row after this loop, `coupling_rows`)
                        if let (None, Some(j)) = (model.free_index[gj], model.fixed_index[gj]) {
                            a_fixed.push(ci, j, v);
                        }
                    }
                    if let Some(te) = &te {
                        for (d, cj) in corners.iter().enumerate() {
                            if let Some(cj) = *cj {
                                t.push(ci, cj, te[(c, d)]);
                            }
                        }
                    }
                }
            }
        }
        if let Some(cache) = &ae_bil {
            // (room for the compression-only piles' rows, pushed below)
            let pile_entries = piles.iter().filter(|p| p.row.is_some()).map(|p| p.free.len()).sum();
            coupling_rows(model, cache, pile_entries, &mut a);
        }
        let mut t_op = None;
        if found == FoundationModel::HalfSpace && n_soil > 0 {
            // Galerkin T of the Boussinesq kernel (eq. 22), with the mirror images of the modelled
            // part: on a full equally spaced grid by its element-offset table
            // (src/foundation/half_space.rs), on an equally spaced grid with cells that are not
            // plate (an outline, openings) by the FFT over the cell mask (matrix-free) or the
            // cells' pair sum, on a graded grid by the pair sum over the plate cells of any two
            // sizes (src/foundation/half_space_cells.rs; docs/method/half-space.md).
            let (young, poisson) = (scene.foundation.young, scene.foundation.poisson);
            let full_uniform = model.is_uniform() && model.is_full_grid();
            let mirror_at =
                (model.mirror.x.then_some(model.mirror.cx), model.mirror.y.then_some(model.mirror.cy));
            let tm = if model.is_uniform() && (matrix_free || full_uniform) {
                let (hx, hy) = (model.xs.width(0), model.ys.width(0));
                let grid = half_space::VertexGridSpec {
                    x0: model.region[0],
                    y0: model.region[2],
                    hx,
                    hy,
                    nx: model.nx,
                    ny: model.ny,
                };
                let mirror = (model.mirror.x, model.mirror.y);
                let active: Vec<bool> = model.cell_element.iter().map(|c| c.is_some()).collect();
                let vertices = half_space::contact_vertices(&model.vertex_contact);
                let surface = half_space::Surface::new(&grid, young, poisson, mirror, &vertices);
                let surface = if full_uniform { surface } else { surface.with_active(&active) };
                if matrix_free {
                    // the vertex-bilinear pressure only (run::matrix_free_reason)
                    t_op = Some(Box::new(half_space_fft::FftFlexibility::new(&surface)));
                    None
                } else if per_element {
                    // one constant pressure per element (src/foundation/element_pressure.rs)
                    Some(element_pressure::half_space_flexibility(
                        &grid,
                        young,
                        poisson,
                        model.mirror.x,
                        model.mirror.y,
                        pressure == Pressure::ConstantCollocation,
                    ))
                } else {
                    Some(half_space::flexibility(&surface))
                }
            } else if per_element {
                // the validation refused collocation on a graded grid (it is not symmetric there)
                let rects: Vec<[f64; 4]> = model.elements.iter().map(|e| element_box(model, e)).collect();
                Some(element_pressure::half_space_flexibility_cells(
                    &rects,
                    young,
                    poisson,
                    mirror_at.0,
                    mirror_at.1,
                    pressure == Pressure::ConstantCollocation,
                ))
            } else {
                let cells: Vec<half_space_cells::PressureCell> = model
                    .elements
                    .iter()
                    .map(|e| half_space_cells::PressureCell {
                        rect: element_box(model, e),
                        corners: std::array::from_fn(|c| {
                            let (dx, dy) = [(0, 0), (1, 0), (1, 1), (0, 1)][c];
                            model.vertex_contact[(e.iy + dy) * (model.nx + 1) + e.ix + dx]
                        }),
                    })
                    .collect();
                Some(half_space_cells::flexibility_cells(
                    &cells,
                    n_soil,
                    young,
                    poisson,
                    mirror_at.0,
                    mirror_at.1,
                ))
            };
            if let Some(tm) = tm {
                t.entries.reserve(n_soil * n_soil);
                for j in 0..n_soil {
                    for i in 0..n_soil {
                        t.push(i, j, tm[(i, j)]);
                    }
                }
            }
        }
        // The compression-only piles: rows n_soil.. of A and T (after the soil's, dense or not).
        for p in &piles {
            let Some(i) = p.row else { continue };
            for &(j, v) in &p.free {
                a.push(i, j, p.area * v);
            }
            for &(j, v) in &p.fixed {
                a_fixed.push(i, j, p.area * v);
            }
            t.push(i, i, p.area * p.area / p.k);
            weights[i] = p.area;
        }
        // Loads.
        let model_load = scene_loads(model, scene, &mut |e, fe| {
            for (l, g) in model.element_dofs(&model.elements[e]).into_iter().enumerate() {
                f_all[g] += fe[l];
            }
        });
        let mut r = vec![0.0; nf];
        let mut r_fixed = vec![0.0; model.n_fixed];
        for (g, &v) in f_all.iter().enumerate() {
            if let Some(i) = model.free_index[g] {
                r[i] += v;
            } else if let Some(i) = model.fixed_index[g] {
                r_fixed[i] += v;
            }
        }
        let edge_compliance = if found == FoundationModel::HalfSpace && n_soil > 0 && scene.is_unilateral() {
            let (young, poisson) = (scene.foundation.young, scene.foundation.poisson);
            4.0 * (1.0 - poisson * poisson) / (3.0 * young)
        } else {
            0.0
        };
        System {
            edge_compliance,
            K_norm: k.norm_inf(),
            K: k,
            plate_order,
            K_fixed: k_fixed,
            R: r,
            R_fixed: r_fixed,
            A: a,
            A_fixed: a_fixed,
            T: t,
            T_op: t_op,
            weights,
            pressure,
            points: {
                let mut pts: Vec<[f64; 2]> = if per_element {
                    model.elements.iter().map(|e| [e.rect.xc, e.rect.yc]).collect()
                } else {
                    model.contact_nodes.iter().map(|&n| model.nodes[n]).collect()
                };
                pts.truncate(n_soil);
                pts.extend(piles.iter().filter(|p| p.row.is_some()).map(|p| model.piles[p.site].at));
                pts
            },
            n_soil,
            piles,
            total_load: total_load(scene),
            model_load,
        }
    }
}

/// The free columns of the bilinear coupling $A$ (eq. 21), row by row: row $i$ (the contact
/// vertex $i$) sums $\int H_i N_j$ over the up to four elements that have the vertex as a
/// corner, each column once. (Pushed per element, a column shared by the elements around the
/// vertex came once per element: 4.2 M entries for 2.4 M at the 256² plate, summed only on
/// conversion, 24 bytes each.) `extra`: room for entries pushed after these.
fn coupling_rows(model: &Model, cache: &ElementCache, extra: usize, a: &mut Triplets) {
    // the element with the vertex as its corner c sits at the vertex minus the corner's offset;
    // visited in the elements' order (row by row: corners 2, 3, 1, 0), so that each entry is
    // summed in the order the per-element assembly summed it
    const CORNERS: [(usize, (usize, usize)); 4] = [(2, (1, 1)), (3, (0, 1)), (1, (1, 0)), (0, (0, 0))];
    let (nx, ny) = (model.nx, model.ny);
    let around = |ix: usize, iy: usize| {
        CORNERS.iter().filter_map(move |&(c, (dx, dy))| {
            let (ex, ey) = (ix.checked_sub(dx)?, iy.checked_sub(dy)?);
            (ex < nx && ey < ny).then_some(())?;
            model.cell_element[ey * nx + ex].map(|ie| (c, ie))
        })
    };
    let vertices = || {
        (0..=ny)
            .flat_map(move |iy| (0..=nx).map(move |ix| (ix, iy)))
            .filter_map(|(ix, iy)| model.vertex_contact[iy * (nx + 1) + ix].map(|ci| (ci, ix, iy)))
    };
    // the exact length first (the distinct nodes around each vertex), so that the list is
    // allocated once
    let mut nodes: Vec<usize> = Vec::new();
    let mut len = 0;
    for (_, ix, iy) in vertices() {
        nodes.clear();
        around(ix, iy).for_each(|(_, ie)| nodes.extend_from_slice(&model.elements[ie].nodes));
        nodes.sort_unstable();
        nodes.dedup();
        len += nodes.len() * model.dofs_per_node;
    }
    a.entries.reserve_exact(len + extra);
    let mut row: Vec<(usize, f64)> = Vec::new();
    for (ci, ix, iy) in vertices() {
        row.clear();
        for (c, ie) in around(ix, iy) {
            let ae = cache.get(ie);
            for (lj, &gj) in model.element_dofs(&model.elements[ie]).iter().enumerate() {
                // (a zero contribution is dropped, as `Triplets::push` drops it)
                if let (Some(j), v) = (model.free_index[gj], ae[(c, lj)]) {
                    if v != 0.0 {
                        row.push((j, v));
                    }
                }
            }
        }
        row.sort_by_key(|&(j, _)| j);
        let mut k = 0;
        while k < row.len() {
            let (j, mut v) = row[k];
            k += 1;
            while k < row.len() && row[k].0 == j {
                v += row[k].1;
                k += 1;
            }
            // (kept when the contributions cancel: every position an element touches, as the
            // golden matrices record it)
            a.entries.push((ci, j, v));
        }
    }
}

/// The piles of the modelled part as rows of the system ([`PileRow`]): the compression-only
/// ones numbered from `n_soil` on in scene order.
fn pile_rows(model: &Model, n_soil: usize) -> Vec<PileRow> {
    let mut next = n_soil;
    model
        .piles
        .iter()
        .enumerate()
        .map(|(site, p)| {
            let e = &model.elements[p.element];
            let n = model.element.w_shape(&e.rect, p.xi, p.eta);
            let (mut free, mut fixed) = (Vec::new(), Vec::new());
            for (l, g) in model.element_dofs(e).into_iter().enumerate() {
                if n[l] == 0.0 {
                    continue;
                }
                if let Some(j) = model.free_index[g] {
                    free.push((j, n[l]));
                } else if let Some(j) = model.fixed_index[g] {
                    fixed.push((j, n[l]));
                }
            }
            let row = (!p.tension).then(|| {
                next += 1;
                next - 1
            });
            PileRow { site, row, area: e.rect.hx * e.rect.hy, k: p.share * p.stiffness, free, fixed }
        })
        .collect()
}

/// An element's rectangle `[x0, x1, y0, y1]` from its grid lines (exactly the lines, so that
/// neighbouring cells share their sides bit for bit).
fn element_box(model: &Model, e: &crate::model::Element) -> [f64; 4] {
    [
        model.xs.lattice(e.ix, 1),
        model.xs.lattice(e.ix + 1, 1),
        model.ys.lattice(e.iy, 1),
        model.ys.lattice(e.iy + 1, 1),
    ]
}

/// Element matrices computed once per distinct key — the element's side lengths (bit for bit)
/// and, for the stiffness, its material — and shared by every element with that key.
struct ElementCache {
    matrices: Vec<nalgebra::DMatrix<f64>>,
    of: Vec<usize>,
}

impl ElementCache {
    fn new(
        model: &Model,
        make: impl Fn(&crate::model::Element) -> nalgebra::DMatrix<f64>,
        by_material: bool,
    ) -> Self {
        let mut keys: std::collections::HashMap<(u64, u64, usize), usize> = std::collections::HashMap::new();
        let mut matrices = Vec::new();
        let of = model
            .elements
            .iter()
            .map(|e| {
                let key =
                    (e.rect.hx.to_bits(), e.rect.hy.to_bits(), if by_material { e.material } else { 0 });
                *keys.entry(key).or_insert_with(|| {
                    matrices.push(make(e));
                    matrices.len() - 1
                })
            })
            .collect();
        ElementCache { matrices, of }
    }

    fn get(&self, e: usize) -> &nalgebra::DMatrix<f64> {
        &self.matrices[self.of[e]]
    }
}
