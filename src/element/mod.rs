//! Plate finite elements on axis-aligned rectangles.
//!
//! Every element maps the reference square $(\xi,\eta)\in[-1,1]^2$ onto the rectangle
//! $x = x_c + \tfrac{h_x}{2}\xi$, $y = y_c + \tfrac{h_y}{2}\eta$ (constant Jacobian).
//! Sign conventions (SCENES.md): $w$ positive toward the foundation, sagging moments positive,
//! $m_x = -D(w_{xx} + \nu w_{yy})$, $m_y = -D(w_{yy}+\nu w_{xx})$, $m_{xy} = -D(1-\nu) w_{xy}$,
//! $q_x = \partial_x m_x + \partial_y m_{xy}$, $q_y = \partial_x m_{xy} + \partial_y m_y$.
//!
//! * [`mindlin_q8`]: Reissner–Mindlin 8-node serendipity (the paper's element), nodal DOFs
//!   $(w, \theta_x, \theta_y)$ where $\theta_x \approx w_{,x}$, $\theta_y \approx w_{,y}$ are the
//!   slopes of the normal (so the Kirchhoff limit is $\theta = \nabla w$).
//! * [`kirchhoff_bfs`]: Bogner–Fox–Schmit conforming bicubic rectangle, nodal DOFs
//!   $(w, w_{,x}, w_{,y}, w_{,xy})$.

pub mod kirchhoff_bfs;
pub mod mindlin_q8;
pub mod quadrature;

use nalgebra::{DMatrix, DVector};

/// Plate material and section.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Young's modulus E.
    pub young: f64,
    /// Poisson's ratio ν.
    pub poisson: f64,
    /// Plate thickness t.
    pub thickness: f64,
    /// Shear correction factor κ (Mindlin only), default 5/6.
    pub shear_factor: f64,
}

impl Material {
    /// Flexural rigidity $D = E t^3 / (12 (1-\nu^2))$.
    pub fn flexural_rigidity(&self) -> f64 {
        crate::scene::flexural_rigidity(self.young, self.thickness, self.poisson)
    }
    /// Shear rigidity $\kappa G t$ with $G = E / (2(1+\nu))$.
    pub fn shear_rigidity(&self) -> f64 {
        self.shear_factor * self.young / (2.0 * (1.0 + self.poisson)) * self.thickness
    }
}

/// Geometry of one rectangular element: centre and full side lengths.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rect {
    /// x of the centre.
    pub xc: f64,
    /// y of the centre.
    pub yc: f64,
    /// Full side length along x.
    pub hx: f64,
    /// Full side length along y.
    pub hy: f64,
}

impl Rect {
    /// Physical point of a reference point.
    pub fn to_physical(&self, xi: f64, eta: f64) -> (f64, f64) {
        (self.xc + 0.5 * self.hx * xi, self.yc + 0.5 * self.hy * eta)
    }
    /// Reference point of a physical point.
    pub fn to_reference(&self, x: f64, y: f64) -> (f64, f64) {
        (2.0 * (x - self.xc) / self.hx, 2.0 * (y - self.yc) / self.hy)
    }
}

/// A side of the reference square.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Side {
    /// $\eta = -1$
    South,
    /// $\xi = +1$
    East,
    /// $\eta = +1$
    North,
    /// $\xi = -1$
    West,
}

/// Fields at one point of an element, in the conventions of the module docs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PointFields {
    /// Deflection, positive toward the foundation.
    pub w: f64,
    /// slope along x ($w_{,x}$ for Kirchhoff, $\theta_x$ for Mindlin)
    pub theta_x: f64,
    /// slope along y
    pub theta_y: f64,
    /// Bending moment $m_x$ (sagging positive).
    pub mx: f64,
    /// Bending moment $m_y$ (sagging positive).
    pub my: f64,
    /// Twisting moment $m_{xy}$.
    pub mxy: f64,
    /// transverse shear forces; `None` where the element does not provide them
    pub qx: Option<f64>,
    /// transverse shear force $q_y$; `None` where the element does not provide it
    pub qy: Option<f64>,
}

/// What a plate element provides to assembly and post-processing.
/// Element DOF vectors are node-major: `[node0 dofs..., node1 dofs..., ...]`.
pub trait PlateElement: Sync {
    /// Short name, e.g. "mindlin-q8".
    fn name(&self) -> &'static str;
    /// Reference coordinates of the element nodes, in local node order.
    /// Corners come first: 0 (-1,-1), 1 (1,-1), 2 (1,1), 3 (-1,1); then any mid-side nodes.
    fn node_ref_coords(&self) -> &'static [(f64, f64)];
    /// DOFs per node.
    fn dofs_per_node(&self) -> usize;
    /// Index (within a node's DOFs) of the deflection w, and of the slopes θx and θy
    /// (used by supports and symmetry planes).
    fn w_dof(&self) -> usize {
        0
    }
    /// For each DOF of a node: which derivative of w it is, as (order in x, order in y)
    /// for Kirchhoff (w=(0,0), w_x=(1,0), w_y=(0,1), w_xy=(1,1)); Mindlin uses
    /// (0,0), (1,0), (0,1) for w, θx, θy. Boundary conditions are derived from this.
    fn dof_derivatives(&self) -> &'static [(u8, u8)];
    /// Element stiffness (bending + transverse shear where applicable).
    fn stiffness(&self, rect: &Rect, mat: &Material) -> DMatrix<f64>;
    /// Row of shape functions interpolating w at a reference point: $w = N_w(\xi,\eta)\, u_e$.
    fn w_shape(&self, rect: &Rect, xi: f64, eta: f64) -> DVector<f64>;
    /// Consistent nodal load of a uniform pressure `p` acting on the part
    /// $[\xi_0,\xi_1]\times[\eta_0,\eta_1]$ of the element (a patch clipped to the element).
    fn pressure_load(&self, rect: &Rect, p: f64, xi: (f64, f64), eta: (f64, f64)) -> DVector<f64>;
    /// Consistent nodal load of a distributed boundary moment `m` (sagging-positive value of the
    /// normal moment it imposes) along the side `side` of the element: virtual work
    /// $\delta W = -\int n\, m\, \delta\theta_n\, ds$ with n = ±1 the outward normal component.
    fn edge_moment_load(&self, rect: &Rect, side: Side, m: f64) -> DVector<f64>;
    /// Fields at a reference point from the element DOF vector.
    fn fields(&self, rect: &Rect, mat: &Material, ue: &[f64], xi: f64, eta: f64) -> PointFields;
}

/// The element for a plate theory.
pub fn for_theory(theory: crate::scene::Theory) -> &'static dyn PlateElement {
    match theory {
        crate::scene::Theory::Mindlin => &mindlin_q8::MindlinQ8,
        crate::scene::Theory::Kirchhoff => &kirchhoff_bfs::KirchhoffBfs,
    }
}
