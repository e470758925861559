//! The result of one run: the types of the result JSON of SCENES.md (schema 1) plus the
//! full-plate vertex grid the plots need. The engine ([`crate::run`], [`crate::post`]) fills
//! them; [`crate::report`] writes them as JSON, VTK, SVG and text.

use crate::scene::{Load, Scene, Units};
use serde::Serialize;
use std::collections::BTreeMap;

/// `model` section of the result JSON.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ModelInfo {
    /// plate theory: "mindlin" | "kirchhoff"
    pub theory: String,
    /// foundation model: "winkler" | "half-space" | "none"
    pub foundation: String,
    /// "tensionless" | "bilateral"
    pub contact: String,
    /// the symmetric part actually modelled: "none" | "x" | "y" | "xy"
    pub symmetry: String,
    /// elements of the modelled part
    pub elements: usize,
    /// nodes of the modelled part
    pub nodes: usize,
    /// degrees of freedom of the modelled part
    pub dofs: usize,
    /// nodes where the foundation reacts (the LCP unknowns)
    pub contact_nodes: usize,
    /// piles on the modelled part (present when the scene has piles); a compression-only pile
    /// is one more LCP unknown beside the contact nodes
    #[serde(skip_serializing_if = "Option::is_none")]
    pub piles: Option<usize>,
    /// physical effects in the model, e.g. "plate bending", "unilateral contact"
    pub effects: Vec<String>,
    /// elastic half-space scenes only: the dimensionless numbers of the paper's §3.2
    /// (extension of the result contract, docs/scenes.md)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub half_space: Option<HalfSpaceInfo>,
}

/// `model.half_space`: relative stiffness and reference settlement of a plate on an elastic
/// half-space (Gorbunov-Possadov & Serebrjanyi 1961, as used by the paper's §3.2).
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct HalfSpaceInfo {
    /// half side $a$ used in eq. (36): $l_x/2$ for a square, $\sqrt{l_x l_y}/2$ (the half side
    /// of the square of the same area) for a rectangle
    pub half_side: f64,
    /// eq. (36): $\gamma = \pi E_b a^3 / (D (1-\nu_b^2))$; the plate counts as rigid for
    /// $\gamma \le 8$
    pub gamma: f64,
    /// the settlement of a rigid plate under the total load $P$ (the normalisation of Figs. 7
    /// and 9): eq. (37), $W_r = 0.913 (1-\nu_b^2) P / (2 a E_b)$, for a square plate; the rigid
    /// punch of the engine's own $T$ ([`rigid_punch_settlement`](Self::rigid_punch_settlement))
    /// for a rectangle
    pub rigid_settlement: f64,
    /// extension: which definition `rigid_settlement` is: `"eq37"` (square) or `"punch"`
    /// (rectangle)
    pub rigid_settlement_definition: &'static str,
    /// extension: the rigid-punch settlement of the engine's own flexibility matrix,
    /// $W = P / K$ with $K$ the force per unit uniform settlement of the plate's contact nodes
    /// ($T\mathbf r = \mathbf w$, $K$ = copies · $\mathbf w^\top\mathbf r$); it converges to
    /// $0.8678 (1-\nu_b^2) P/(2 a E_b)$ for a square (docs/method/foundations.md §5.8)
    pub rigid_punch_settlement: f64,
}

/// `solve.certificate`: the engine's a-posteriori check of the solution against the plate
/// problem, eqs. (23)–(24) (`certificate`; definitions, norms and scales in
/// docs/method/verification.md).
#[derive(Debug, Clone, Copy, Serialize, PartialEq, Default)]
pub struct CertificateOut {
    /// complementarity of the plate problem: max |rᵢ ĝᵢ| (tensionless), max |ĝᵢ| (bilateral)
    pub complementarity: f64,
    /// smallest nodal gap min(0, min ĝᵢ), ĝᵢ = gᵢ / ∫Hᵢ (0 for a bilateral foundation): the
    /// contract's name, whatever the formulation (in formulation 3's LCP, w is the reaction)
    pub min_w: f64,
    /// smallest nodal contact pressure min(0, min rᵢ) (0 for a bilateral foundation): the
    /// contract's name, whatever the formulation (in formulation 3's LCP, z is the gap)
    pub min_z: f64,
    /// equilibrium residual ‖K v + Aᵀ r − R‖∞ of the recovered plate fields
    pub equilibrium: f64,
    /// (extension) the same number as `min_z`, named after the plate problem
    pub min_reaction: f64,
    /// (extension) the same number as `min_w`, named after the plate problem
    pub min_gap: f64,
}

/// `solve.balance` (extension): the global balance of the whole plate — loads against foundation
/// pressure plus support reactions — along each rigid motion the model can represent
/// (see `certificate`).
#[derive(Debug, Clone, Copy, Serialize, PartialEq, Default)]
pub struct BalanceOut {
    /// vertical force: load − foundation − supports (user units, full plate)
    pub force: f64,
    /// moment about the y axis through the centroid (the work along w = x); absent when a
    /// symmetry plane balances it
    #[serde(skip_serializing_if = "Option::is_none")]
    pub moment_y: Option<f64>,
    /// moment about the x axis through the centroid (the work along w = y); absent when a
    /// symmetry plane balances it
    #[serde(skip_serializing_if = "Option::is_none")]
    pub moment_x: Option<f64>,
    /// the load's own scale P_s = Σ|R_w| (full plate)
    pub total_load_scale: f64,
    /// the length scale L of the moments (the longer side)
    pub length_scale: f64,
    /// the largest of |force| / (P_s + floor/1e-9) and |moment| / (P_s L + floor/1e-9): ≤ 1e-9
    /// means balanced to 1e-9 of the load plus the support sum's round-off
    pub relative: f64,
    /// the support sum's round-off allowance 64 ε Σ|support terms|, relative to P_s (P_s L)
    pub roundoff_floor: f64,
}

/// `solve.seconds`: wall-clock timings per stage; the stages add up to `total` (to within the
/// few bookkeeping instructions between them).
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct Seconds {
    /// model, memory estimate, assembly of K, R, A, T and the existence test, s
    pub assemble: f64,
    /// extension: the bilateral factorization and solve (rigid modes split off), s
    pub factorize: f64,
    /// extension: building the formulation's LCP (condensation, P, its factorizations), every
    /// attempt of the fallback chain, s
    pub condense: f64,
    /// LCP solve time (the pivoting solver's, or the active-set solver's iterations), s
    pub lcp: f64,
    /// extension: the analysis of the same scene on a coarser mesh that predicts the
    /// active-set solver's first contact set (grid sequencing, [`crate::run::coarse`]), s
    pub warm_start: f64,
    /// extension: the active-set recomputation of the fields on the LCP's contact set, s
    pub polish: f64,
    /// extension: the certificates (of every attempt and the final one), s
    pub certificate: f64,
    /// extension: post-processing into the result (probes, profiles, grid, contact boundary);
    /// zero when only the analysis ran ([`crate::run::analyse`]), s
    pub post: f64,
    /// total run time, s
    pub total: f64,
}

impl Seconds {
    /// The sum of the stages (everything but `total`).
    pub fn stages(&self) -> f64 {
        self.assemble
            + self.factorize
            + self.condense
            + self.warm_start
            + self.lcp
            + self.polish
            + self.certificate
            + self.post
    }
}

/// `solve.active_set` (extension): what the sparse active-set solver did
/// ([`crate::formulation::active_set`]).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ActiveSetOut {
    /// "solved" | "max_iterations" | "numerical_error"
    pub status: String,
    /// iterations after the first contact set (each a bordered update or a fresh factorization)
    pub iterations: usize,
    /// how many were single (Murty) pivots
    pub murty_steps: usize,
    /// infeasible nodes at each point, the warm start's first
    pub infeasible: Vec<usize>,
    /// extension: where the iteration started (the bilateral solution's compressed nodes, or
    /// the contact set of a coarser mesh), a sentence
    pub start: String,
    /// extension: the coarse levels that predicted the first contact set, coarsest first
    /// (empty: the bilateral start)
    pub coarse_levels: Vec<CoarseLevelOut>,
    /// extension: seconds of `solve.seconds.lcp` in the fine numeric factorizations and the
    /// bordered updates of the sets in between (the first factorization with its symbolic
    /// analysis when the start was predicted)
    pub factor_seconds: f64,
    /// extension: sparse factorizations of the fine system (the sets in between were solved
    /// by bordering the last one, `updates`)
    pub factorizations: usize,
    /// extension: fine contact sets solved by bordering the last factorization with the nodes
    /// added and removed since (docs/method/active-set.md §2.2)
    pub updates: usize,
    /// extension: seconds of `solve.seconds.lcp` in the fine solves, refinement and sign checks
    pub solve_seconds: f64,
}

/// `solve.matrix_free` (extension): what the matrix-free half-space solver did
/// ([`crate::formulation::matrix_free`]).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct MatrixFreeOut {
    /// "solved" (a run that did not solve is an error, never a result)
    pub status: String,
    /// contact sets tried (outer iterations)
    pub active_sets: usize,
    /// conjugate-gradient iterations over all inner solves, the refinement corrections'
    /// included (`solve.pivots`)
    pub cg_iterations: usize,
    /// products with P̃ = A K⁺ Aᵀ + T (each a solve with K's factor and an FFT convolution of T):
    /// the CG iterations plus the residual replacements, the inner solves' starts and one
    /// gap per contact set
    pub operator_products: usize,
    /// nodes in contact at the end
    pub contact_nodes: usize,
    /// seconds of `solve.seconds.lcp` in the set-up: K's factorization, the FFT kernels, the
    /// rigid modes' border
    pub setup_seconds: f64,
    /// seconds of `solve.seconds.lcp` in the iterations
    pub solve_seconds: f64,
    /// the coarse levels that predicted the first contact set, coarsest first (empty: started
    /// from every node)
    pub coarse_levels: Vec<CoarseLevelOut>,
}

/// One coarse level of `solve.active_set.coarse_levels` or `solve.matrix_free.coarse_levels`
/// (extension).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct CoarseLevelOut {
    /// full-plate elements along x
    pub nx: usize,
    /// full-plate elements along y
    pub ny: usize,
    /// the active-set iterations on that mesh
    pub iterations: usize,
    /// wall time of that level's analysis, the coarser levels below it included, s (they run
    /// on a second thread while the next finer system is assembled: see `solve.seconds.warm_start`)
    pub seconds: f64,
}

/// `solve` section.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct SolveInfo {
    /// 1 | 2 | 3, or null when no LCP was needed
    pub formulation: Option<u8>,
    /// "lemke" | "bpp" | "none" (bilateral / skipped)
    pub lcp: String,
    /// order n of the LCP
    pub lcp_order: usize,
    /// pivots (or iterations) of the LCP solver
    pub pivots: usize,
    /// a-posteriori check of the solution
    pub certificate: CertificateOut,
    /// timings
    pub seconds: Seconds,
    /// extension: why this formulation, or why no LCP was built
    pub reason: String,
    /// extension: the certificate relative to its scales (complementarity / (max r ·
    /// displacement scale), min reaction / max r, min gap / displacement scale, equilibrium as a
    /// backward error; the displacement scale is the larger of the largest gap and the largest
    /// nodal deflection)
    pub certificate_relative: CertificateOut,
    /// extension: the global balance of force and moments (see [`BalanceOut`])
    pub balance: BalanceOut,
    /// extension: what the user should know about a certified answer (absent when empty): e.g.
    /// that the contact set does not restrain the plate's rigid-body motion, so the reactions
    /// are unique but the displacements are one of many solutions
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub warnings: Vec<String>,
    /// extension: the sparse active-set solver's record (absent when it did not run)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub active_set: Option<ActiveSetOut>,
    /// extension: the matrix-free half-space solver's record (absent when it did not run)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub matrix_free: Option<MatrixFreeOut>,
    /// extension: peak resident memory of the process (VmHWM of /proc/self/status), MiB; set by
    /// [`crate::run::run_with`] (absent where the OS does not report it, and from
    /// [`crate::run::report`] alone, which golden files use)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub peak_memory_mb: Option<f64>,
    /// extension: the memory estimate the run was admitted with ([`crate::resources`]), MiB;
    /// set by [`crate::run::run_with`] like `peak_memory_mb`
    #[serde(skip_serializing_if = "Option::is_none")]
    pub memory_estimate_mb: Option<f64>,
}

/// `summary` section.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct Summary {
    /// largest w (toward the foundation)
    pub max_deflection: f64,
    /// smallest w (most negative: largest lift)
    pub min_deflection: f64,
    /// largest contact pressure
    pub max_reaction: f64,
    /// resultant of the applied loads, full plate
    pub total_load: f64,
    /// resultant of the contact pressure, full plate
    pub total_reaction: f64,
    /// area in contact, full plate
    pub contact_area: f64,
    /// contact area / plate area
    pub contact_fraction: f64,
    /// closed polylines separating contact from lift-off, full plate
    pub contact_boundary: Vec<Vec<[f64; 2]>>,
    /// extension: upward force carried by the supports (total_load = total_reaction +
    /// support_reaction)
    pub support_reaction: f64,
    /// extension: smallest contact pressure (negative where a bilateral foundation pulls the
    /// plate; ≥ 0 for a tensionless foundation; 0 without foundation)
    pub min_reaction: f64,
    /// extension: area where a bilateral foundation is in tension (marching squares on the
    /// tension indicator, [`crate::post::contour::tension_area`]); 0 for a tensionless foundation
    pub tension_area: f64,
    /// extension: tension area / plate area
    pub tension_fraction: f64,
    /// the plate's area: the outline's minus the openings' (the sum of the model's element
    /// areas, times the mirror copies of a symmetric model); the denominator of
    /// `contact_fraction` and `tension_fraction`
    pub plate_area: f64,
    /// the force the piles carry, full plate (present when the scene has piles);
    /// `soil_load + pile_load = total_reaction`
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pile_load: Option<f64>,
    /// the force the soil carries, full plate (present when the scene has piles)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub soil_load: Option<f64>,
}

/// What a column applies and what it meets (`columns.<name>`; docs/method/columns-and-piles.md).
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct ColumnOut {
    /// the column's axis `[x, y]`
    pub at: [f64; 2],
    /// the footprint `[bx, by]` (absent: a point column)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub size: Option<[f64; 2]>,
    /// the force applied (after the combination's factors), onto the foundation
    pub force: f64,
    /// the base moments applied `[mx, my]` (toward +x, toward +y)
    pub moment: [f64; 2],
    /// the deflection at the axis
    pub w: f64,
    /// the slopes at the axis `[θx, θy]` (w_,x and w_,y; Mindlin: the rotations of the normal)
    pub rotation: [f64; 2],
    /// the mean soil pressure under the footprint (the pressure at the axis for a point column)
    pub mean_pressure: f64,
    /// the plate's moments averaged over the footprint `[mx, my, mxy]` (absent for a point
    /// column, whose peak moment grows without bound as the mesh is refined)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub footprint_moments: Option<[f64; 3]>,
    /// the plate's moments at the footprint's faces, each averaged along its face:
    /// `[mx at x = x0, mx at x = x1, my at y = y0, my at y = y1]` (absent for a point column)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub face_moments: Option<[f64; 4]>,
    /// the punching load V = F − (soil reaction + pile forces inside the control perimeter)
    pub punching_load: f64,
    /// how the punching load was obtained
    pub punching: PunchingOut,
}

/// The control perimeter of a column's punching check (EN 1992-1-1 §6.4.2, §6.4.4).
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct PunchingOut {
    /// the perimeter's distance from the footprint (`design.punching_distance`, or 2 d with
    /// d = 0.9 t of the plate at the column)
    pub distance: f64,
    /// where `distance` came from: `design.punching_distance` or `2 d, d = 0.9 t`
    pub distance_source: String,
    /// the perimeter's length u₁ = 2 (bx + by) + 2 π a (the full one: a perimeter that reaches
    /// off the plate is not shortened here)
    pub perimeter: f64,
    /// the area of the control region that is plate
    pub area: f64,
    /// the soil reaction inside the control region
    pub soil_reaction: f64,
    /// the forces of the piles whose heads are inside it
    pub pile_load: f64,
}

/// `design` (the engineer's view, docs/scenes.md "Design outputs"): Wood–Armer design moments,
/// bearing utilisation and differential settlement of one run.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct DesignOut {
    /// the largest Wood–Armer design moment of each face and direction over the plate
    /// ([`crate::post::wood_armer`]), keyed `mx_bottom`, `my_bottom`, `mx_top`, `my_top` (top:
    /// hogging magnitudes); empty without a vertex grid
    pub wood_armer: BTreeMap<String, ExtremeAt>,
    /// the bearing check against `foundation.allowable` (absent when no allowable applies to
    /// this run: none given, or the combination is not in `foundation.allowable_group`)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bearing: Option<BearingOut>,
    /// the differential settlement between the columns, or without columns between the probes
    /// (absent with fewer than two)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub settlement: Option<SettlementOut>,
}

/// A largest value over the plate and the vertex where it occurs (the first in grid order on a
/// tie).
#[derive(Debug, Clone, Copy, Serialize, PartialEq, Default)]
pub struct ExtremeAt {
    /// the value
    pub max: f64,
    /// the vertex `[x, y]`
    pub at: [f64; 2],
}

/// `design.bearing`: the contact pressure against the allowable bearing pressure
/// ([`crate::post::bearing`]).
#[derive(Debug, Clone, Copy, Serialize, PartialEq, Default)]
pub struct BearingOut {
    /// `foundation.allowable`, the scene's pressure units
    pub allowable: f64,
    /// the largest utilisation pressure / allowable over the plate's vertices
    pub max_utilisation: f64,
    /// where it occurs `[x, y]`
    pub at: [f64; 2],
    /// the pressure there
    pub max_pressure: f64,
    /// the area where the utilisation exceeds 1 (marching squares on utilisation − 1)
    pub area_exceeding: f64,
    /// that area / the plate's area
    pub fraction_exceeding: f64,
}

/// `design.settlement`: the differential settlement between named points
/// ([`crate::post::settlement`]).
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct SettlementOut {
    /// `"columns"` (their `w`) or `"probes"` (their `w`, when the scene has no columns)
    pub between: String,
    /// the pair with the largest |Δw|
    pub max_difference: SettlementPair,
    /// the pair with the largest angular distortion |Δw| / L
    pub max_distortion: SettlementPair,
}

/// Two points' differential settlement.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct SettlementPair {
    /// the two names, in scene order
    pub between: [String; 2],
    /// |w_a − w_b|
    pub difference: f64,
    /// their distance L in plan
    pub distance: f64,
    /// the angular distortion |w_a − w_b| / L
    pub distortion: f64,
}

/// A pile's answer (`piles.<name>`).
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct PileOut {
    /// the head's position `[x, y]`
    pub at: [f64; 2],
    /// the axial force, positive in compression
    pub force: f64,
    /// the head deflection (positive toward the foundation: a compressed pile has w > 0)
    pub w: f64,
    /// carries force: always for a pile with `tension = true`; for a compression-only pile,
    /// force > 0 (false means force exactly 0: it has lifted off)
    pub active: bool,
    /// force / capacity in compression, −force / tension_capacity in tension (absent when that
    /// capacity is not given)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub utilisation: Option<f64>,
    /// the pile's axial stiffness
    pub stiffness: f64,
    /// whether it also pulls
    pub tension: bool,
}

/// Every field at one point.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct ProbeOut {
    /// probe x
    pub x: f64,
    /// probe y
    pub y: f64,
    /// deflection, positive toward the foundation
    pub w: f64,
    /// contact pressure, positive in compression
    pub reaction: f64,
    /// post-processed: the patch mean of the contact pressure (the certified field averaged
    /// over the elements around each vertex, interpolated bilinearly; docs/method/foundations.md
    /// §6.3); 0 where lifted
    pub reaction_mean: f64,
    /// lift-off, positive where lifted
    pub gap: f64,
    /// the point is in contact
    pub in_contact: bool,
    /// bending moment mx (sagging positive)
    pub mx: f64,
    /// bending moment my (sagging positive)
    pub my: f64,
    /// twisting moment mxy
    pub mxy: f64,
    /// shear force qx (absent for Kirchhoff plates)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub qx: Option<f64>,
    /// shear force qy (absent for Kirchhoff plates)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub qy: Option<f64>,
}

/// Every field along a line.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct ProfileOut {
    /// x of each point
    pub x: Vec<f64>,
    /// y of each point
    pub y: Vec<f64>,
    /// deflection, positive toward the foundation
    pub w: Vec<f64>,
    /// contact pressure, positive in compression
    pub reaction: Vec<f64>,
    /// post-processed: the patch mean of the contact pressure (as [`ProbeOut::reaction_mean`])
    pub reaction_mean: Vec<f64>,
    /// lift-off, positive where lifted
    pub gap: Vec<f64>,
    /// bending moment mx (sagging positive)
    pub mx: Vec<f64>,
    /// bending moment my (sagging positive)
    pub my: Vec<f64>,
    /// twisting moment mxy
    pub mxy: Vec<f64>,
    /// the contact flag of each point, as the probes' `in_contact` (for the CSV table; not in
    /// the JSON)
    #[serde(skip)]
    pub in_contact: Vec<bool>,
    /// shear forces qx (empty when the element gives none; for the CSV table, not in the JSON)
    #[serde(skip)]
    pub qx: Vec<f64>,
    /// see `qx`
    #[serde(skip)]
    pub qy: Vec<f64>,
}

impl ProfileOut {
    /// Append one point's fields.
    pub fn push(&mut self, p: &ProbeOut) {
        self.x.push(p.x);
        self.y.push(p.y);
        self.w.push(p.w);
        self.reaction.push(p.reaction);
        self.reaction_mean.push(p.reaction_mean);
        self.gap.push(p.gap);
        self.mx.push(p.mx);
        self.my.push(p.my);
        self.mxy.push(p.mxy);
        self.in_contact.push(p.in_contact);
        self.qx.extend(p.qx);
        self.qy.extend(p.qy);
    }
}

/// Nodal fields on the full-plate grid of element vertices (for VTK and the contact map).
/// Grid is `xs.len() × ys.len()`, values row-major with x fastest: index = j * xs.len() + i.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct VertexGrid {
    /// vertex x coordinates, strictly increasing, over the plate's bounding box
    pub xs: Vec<f64>,
    /// vertex y coordinates, strictly increasing, over the plate's bounding box
    pub ys: Vec<f64>,
    /// which cells (row-major, x fastest, `(nx − 1)(ny − 1)` of them) are plate; empty when
    /// every cell is (a rectangle without openings). Values at vertices of no plate cell are 0
    /// and mean nothing: areas, contours and maps skip the cells that are not plate.
    pub cells: Vec<bool>,
    /// deflection, positive toward the foundation
    pub w: Vec<f64>,
    /// contact pressure, positive in compression
    pub reaction: Vec<f64>,
    /// distance to the foundation surface, positive where lifted
    pub gap: Vec<f64>,
    /// the engine's contact flag per vertex
    pub in_contact: Vec<bool>,
    /// bending moment mx (sagging positive)
    pub mx: Vec<f64>,
    /// bending moment my (sagging positive)
    pub my: Vec<f64>,
    /// twisting moment mxy
    pub mxy: Vec<f64>,
    /// the bearing utilisation pressure / `foundation.allowable` per vertex (empty when no
    /// allowable applies; [`crate::post::bearing`])
    pub utilisation: Vec<f64>,
    /// transverse shear forces qx, qy (empty when the element gives none)
    pub qx: Vec<f64>,
    /// see `qx`
    pub qy: Vec<f64>,
    /// the foundation is tensionless Winkler springs: the contact indicator is the deflection
    /// `w` itself (contact exactly where w > 0; [`crate::post::contour`])
    pub tensionless_winkler: bool,
    /// the foundation is Winkler springs (tensionless or bilateral): the continuum reaction is
    /// `k w`, so a bilateral foundation is in tension exactly where `w < 0` ([`crate::post::contact`])
    pub winkler: bool,
    /// the foundation is bilateral (it reacts in tension too): the tension zone of
    /// [`crate::post::contour::tension_area`] is defined only then
    pub bilateral: bool,
    /// a displacement scale of the problem that does not vanish with the solution (the
    /// foundation's settlement under the load spread uniformly over the plate); with the
    /// grid's own largest |w| and gap it sets the round-off threshold of the contact indicator
    /// ([`crate::post::contact::contact_indicator`]). 0: use the grid's own values only
    pub settlement_scale: f64,
}

impl VertexGrid {
    /// Append one sample point's w, reaction, gap, contact flag and moments (x fastest; the
    /// shear forces, when wanted, are pushed by the caller).
    pub fn push_sample(&mut self, p: &ProbeOut) {
        self.w.push(p.w);
        self.reaction.push(p.reaction);
        self.gap.push(p.gap);
        self.in_contact.push(p.in_contact);
        self.mx.push(p.mx);
        self.my.push(p.my);
        self.mxy.push(p.mxy);
    }

    /// Whether cell (i, j) (between vertices i, i + 1 and j, j + 1) is plate.
    pub fn cell_on_plate(&self, i: usize, j: usize) -> bool {
        self.cells.is_empty() || self.cells.get(j * (self.xs.len() - 1) + i).copied().unwrap_or(false)
    }

    /// Whether vertex (i, j) belongs to some plate cell.
    pub fn vertex_on_plate(&self, i: usize, j: usize) -> bool {
        if self.cells.is_empty() {
            return true;
        }
        let (nx, ny) = (self.xs.len() - 1, self.ys.len() - 1);
        [(i.wrapping_sub(1), j.wrapping_sub(1)), (i, j.wrapping_sub(1)), (i.wrapping_sub(1), j), (i, j)]
            .iter()
            .any(|&(a, b)| a < nx && b < ny && self.cell_on_plate(a, b))
    }

    /// Number of vertices along x.
    pub fn nx(&self) -> usize {
        self.xs.len()
    }

    /// Number of vertices along y.
    pub fn ny(&self) -> usize {
        self.ys.len()
    }

    /// Number of vertices, `nx · ny`.
    pub fn len(&self) -> usize {
        self.xs.len() * self.ys.len()
    }

    /// True when the grid has no vertex.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Index of vertex `(i, j)` in the value vectors (x fastest).
    pub fn index(&self, i: usize, j: usize) -> usize {
        j * self.xs.len() + i
    }

    /// Checks the shape: at least 2 × 2 vertices, finite strictly increasing coordinates, and
    /// every value vector of length `nx · ny`. Values themselves may be non-finite.
    pub fn check(&self) -> Result<(), String> {
        for (name, v) in [("xs", &self.xs), ("ys", &self.ys)] {
            if v.len() < 2 {
                return Err(format!("vertex grid: {name} has {} coordinates, need ≥ 2", v.len()));
            }
            if !v.iter().all(|c| c.is_finite()) || !v.windows(2).all(|p| p[0] < p[1]) {
                return Err(format!("vertex grid: {name} must be finite and strictly increasing"));
            }
        }
        let cells = (self.nx() - 1) * (self.ny() - 1);
        if !self.cells.is_empty() && self.cells.len() != cells {
            return Err(format!("vertex grid: cells has {} entries, expected {cells}", self.cells.len()));
        }
        let n = self.len();
        let lens = [
            ("w", self.w.len()),
            ("reaction", self.reaction.len()),
            ("gap", self.gap.len()),
            ("in_contact", self.in_contact.len()),
            ("mx", self.mx.len()),
            ("my", self.my.len()),
            ("mxy", self.mxy.len()),
        ];
        for (name, len) in lens {
            if len != n {
                return Err(format!(
                    "vertex grid: {name} has {len} values, expected {n} = {} × {}",
                    self.nx(),
                    self.ny()
                ));
            }
        }
        Ok(())
    }
}

/// The whole result of one run: what the JSON holds plus the grids the plots need.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct RunResult {
    /// result schema version (1)
    pub schema: u32,
    /// the scene title
    pub title: String,
    /// `model` section
    pub model: ModelInfo,
    /// `solve` section
    pub solve: SolveInfo,
    /// `summary` section
    pub summary: Summary,
    /// probe name → every field at that point
    pub probes: BTreeMap<String, ProbeOut>,
    /// profile name → every field along that line
    pub profiles: BTreeMap<String, ProfileOut>,
    /// column name → what it applies and meets (present when the scene has columns)
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub columns: BTreeMap<String, ColumnOut>,
    /// pile name → its force and head deflection (present when the scene has piles)
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub piles: BTreeMap<String, PileOut>,
    /// the design outputs ([`DesignOut`]; absent from results built without them)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub design: Option<DesignOut>,
    /// nodal fields on the full-plate vertex grid, for VTK and the contact map (not part of
    /// the JSON)
    #[serde(skip)]
    pub grid: VertexGrid,
    /// the fields at every node of the mesh, for the VTK file: for Mindlin Q8 elements the
    /// grid of vertices, mid-side nodes and element centres (`Solved::node_grid`); empty when
    /// the vertex grid holds every node (Kirchhoff) (not part of the JSON)
    #[serde(skip)]
    pub node_grid: VertexGrid,
    /// plate size `(lx, ly)`, for plots (not part of the JSON): the bounding box of an outline
    #[serde(skip)]
    pub plate: (f64, f64),
    /// the lower-left corner `(x0, y0)` of the plate's bounding box, for plots: `(−lx/2, −ly/2)`
    /// for an lx × ly scene, the outline's smallest x and y otherwise (not part of the JSON)
    #[serde(skip)]
    pub plate_origin: [f64; 2],
    /// positions of the point loads, for plots (not part of the JSON)
    #[serde(skip)]
    pub load_points: Vec<[f64; 2]>,
    /// what is applied and how the plate is held, for the plan maps (not part of the JSON)
    #[serde(skip)]
    pub applied: Applied,
    /// the scene's `[units]` names (labels only); in the JSON only when the scene names some
    #[serde(skip_serializing_if = "Units::is_empty")]
    pub units: Units,
    /// the discretization error estimate of `run --estimate-error` (in the JSON only then)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error_estimate: Option<ErrorEstimate>,
    /// the input echo ([`crate::report::input`]): the scene as read, every default explicit,
    /// with `source` (file name and SHA-256) when the caller knows the file; `None` inside a
    /// combined document, which carries one for the whole scene
    #[serde(skip_serializing_if = "Option::is_none")]
    pub input: Option<crate::report::input::Echo>,
}

/// The estimated discretization error of a run (`run --estimate-error`): the scene solved
/// again on coarser meshes, and Richardson extrapolation per quantity (docs/scenes.md,
/// "Is my mesh fine enough?").
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct ErrorEstimate {
    /// elements per side along x of each mesh, the run's own first, then coarser
    pub meshes: Vec<[usize; 2]>,
    /// one entry per summary quantity and probe value
    pub quantities: Vec<QuantityError>,
}

/// The error estimate of one quantity (src/estimate.rs: Roache's GCI, or a refusal).
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct QuantityError {
    /// `summary.contact_area`, `summary.max_deflection`, `probe.NAME.w`, …
    pub name: String,
    /// the value on each mesh of [`ErrorEstimate::meshes`] (the run's own first)
    pub values: Vec<f64>,
    /// the Richardson mesh limit: only with an observed order in the asymptotic range (and the
    /// value itself when mesh-independent); None otherwise
    pub limit: Option<f64>,
    /// the estimated error of the run's value: Roache's GCI = F_s |f₂ − f₁|/(rᵖ − 1) (None when
    /// the quantity gets no number)
    pub error: Option<f64>,
    /// the order p used in the GCI (None without a number; infinite when the values agree)
    pub order: Option<f64>,
    /// `observed` (three meshes, in the asymptotic range), `documented` (two meshes: the
    /// problem's documented order), `mesh-independent`, or `not estimated`
    pub order_source: String,
    /// why the quantity is not estimated, or a caveat (empty when none)
    pub note: String,
    /// `estimated`, `not in the asymptotic range`, `mesh-independent`, `no mesh limit` or
    /// `not estimated` (fewer than two meshes)
    pub status: String,
    /// the bar [value − error, value + error] (None without a number)
    pub interval: Option<[f64; 2]>,
    /// the GCI's safety factor F_s: 1.25 with an observed order, 3 with the documented one
    pub safety_factor: Option<f64>,
    /// the order the three meshes show, also when it is out of range (None with two meshes, a
    /// sign change of the differences, or values that agree)
    pub observed_order: Option<f64>,
}

/// The loads and supports of a scene as the plan maps draw them (full-plate coordinates).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Applied {
    /// point loads: position and force
    pub points: Vec<([f64; 2], f64)>,
    /// patch loads: x range, y range, pressure
    pub patches: Vec<([f64; 2], [f64; 2], f64)>,
    /// the uniform pressure over the whole plate (the `uniform` loads and the self-weight)
    pub uniform: f64,
    /// supported edges: edge (`x-`, `x+`, `y-`, `y+`) and kind (`simple`, `clamped`)
    pub supports: Vec<(String, String)>,
    /// supported stretches of an outline (`from`, `to`) and their kind
    pub stretches: Vec<([f64; 2], [f64; 2], String)>,
    /// edge moments: edge and moment per unit length
    pub edge_moments: Vec<(String, f64)>,
    /// line loads (walls): from, to, force per unit length at each end
    pub lines: Vec<([f64; 2], [f64; 2], [f64; 2])>,
    /// columns: name, axis, footprint `[x0, x1, y0, y1]` (a point for a point column), force
    pub columns: Vec<(String, [f64; 2], [f64; 4], f64)>,
    /// piles: name, head position, whether it carries force (set from the answer; `true`
    /// from the scene alone)
    pub piles: Vec<(String, [f64; 2], bool)>,
}

impl Applied {
    /// The loads (with the plate's self-weight as a uniform pressure) and supports of `scene`.
    pub fn from_scene(scene: &Scene) -> Applied {
        let mut a = Applied {
            uniform: scene.plate.density * scene.gravity * scene.plate.thickness,
            ..Applied::default()
        };
        for l in &scene.loads {
            match l {
                Load::Point { x, y, force } => a.points.push(([*x, *y], *force)),
                Load::Uniform { pressure } => a.uniform += pressure,
                Load::Patch { x, y, pressure } => a.patches.push((*x, *y, *pressure)),
                Load::EdgeMoment { edge, moment } => a.edge_moments.push((edge.to_string(), *moment)),
                Load::Line { from, to, force } => a.lines.push((*from, *to, *force)),
            }
        }
        a.columns = scene.columns.iter().map(|c| (c.name.clone(), c.at, c.footprint(), c.force)).collect();
        a.piles = scene.piles.iter().map(|p| (p.name.clone(), p.at, true)).collect();
        for s in &scene.supports {
            match s.at {
                crate::scene::SupportAt::Edge(e) => a.supports.push((e.to_string(), s.kind.to_string())),
                crate::scene::SupportAt::Stretch { from, to } => {
                    a.stretches.push((from, to, s.kind.to_string()))
                }
            }
        }
        a
    }
}
