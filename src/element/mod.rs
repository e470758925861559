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
use quadrature::{gauss_interval, gauss_rectangle, gauss_square};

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
    /// Bending constitutive matrix $D_b = D\,[[1,\nu,0],[\nu,1,0],[0,0,(1-\nu)/2]]$, with
    /// $m = D_b\,\kappa$ for the curvatures $\kappa = (\kappa_x, \kappa_y, \kappa_{xy})$
    /// ($\kappa_{xy}$ the engineering twist, $-2w_{,xy}$ in the Kirchhoff limit).
    pub fn bending_moduli(&self) -> DMatrix<f64> {
        let d = self.flexural_rigidity();
        let nu = self.poisson;
        DMatrix::from_row_slice(3, 3, &[d, d * nu, 0.0, d * nu, d, 0.0, 0.0, 0.0, d * (1.0 - nu) / 2.0])
    }
    /// Moments $(m_x, m_y, m_{xy}) = D_b\,\kappa$ of the curvatures `(kx, ky, kxy)`
    /// (see [`Material::bending_moduli`]).
    pub fn moments(&self, (kx, ky, kxy): (f64, f64, f64)) -> (f64, f64, f64) {
        let d = self.flexural_rigidity();
        let nu = self.poisson;
        (d * (kx + nu * ky), d * (ky + nu * kx), d * (1.0 - nu) / 2.0 * kxy)
    }
}

/// $\int_e B^\top D\, B\,dA$ on the `rule`×`rule` Gauss rule ($dA = \tfrac{h_x h_y}{4}\,d\xi\,d\eta$),
/// for a strain matrix `b(ξ, η)` with `ndof` columns.
pub fn integrate_btdb(
    rect: &Rect,
    rule: usize,
    ndof: usize,
    d: &DMatrix<f64>,
    b: impl Fn(f64, f64) -> DMatrix<f64>,
) -> DMatrix<f64> {
    let det_j = 0.25 * rect.hx * rect.hy;
    let mut k = DMatrix::zeros(ndof, ndof);
    for (xi, eta, w) in gauss_square(rule) {
        let b = b(xi, eta);
        k += b.transpose() * d * &b * (w * det_j);
    }
    k
}

/// $\tfrac12 (K + K^\top)$: an element matrix made exactly symmetric.
pub fn symmetric_part(k: DMatrix<f64>) -> DMatrix<f64> {
    let kt = k.transpose();
    (k + kt) * 0.5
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

impl Side {
    /// The outward normal's component along its axis, ±1.
    pub fn outward(self) -> f64 {
        match self {
            Side::South | Side::West => -1.0,
            Side::North | Side::East => 1.0,
        }
    }
    /// The axis of the outward normal: x for East and West, y for South and North.
    pub fn normal_axis(self) -> Axis {
        match self {
            Side::East | Side::West => Axis::X,
            Side::South | Side::North => Axis::Y,
        }
    }
    /// Reference point at the parameter $s \in [-1, 1]$ along the side.
    pub fn point(self, s: f64) -> (f64, f64) {
        match self.normal_axis() {
            Axis::X => (self.outward(), s),
            Axis::Y => (s, self.outward()),
        }
    }
    /// Physical length of the side.
    pub fn length(self, rect: &Rect) -> f64 {
        match self.normal_axis() {
            Axis::X => rect.hy,
            Axis::Y => rect.hx,
        }
    }
}

/// A coordinate axis of the plate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    /// x
    X,
    /// y
    Y,
}

/// Where the DOFs of a node sit and what they are: the data that assembly, supports and output
/// read from an element type.
#[derive(Debug)]
pub struct NodeLayout {
    /// Short name, e.g. "mindlin-q8".
    pub name: &'static str,
    /// Reference coordinates of the element nodes, in local node order (see
    /// [`PlateElement::node_ref_coords`]).
    pub nodes: &'static [(f64, f64)],
    /// For each DOF of a node, which derivative of w it is (see
    /// [`PlateElement::dof_derivatives`]); its length is the number of DOFs per node.
    pub dof_derivatives: &'static [(u8, u8)],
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
    /// Name, nodes and nodal DOFs of the element type.
    fn layout(&self) -> &'static NodeLayout;
    /// Short name, e.g. "mindlin-q8".
    fn name(&self) -> &'static str {
        self.layout().name
    }
    /// Reference coordinates of the element nodes, in local node order.
    /// Corners come first: 0 (-1,-1), 1 (1,-1), 2 (1,1), 3 (-1,1); then any mid-side nodes.
    fn node_ref_coords(&self) -> &'static [(f64, f64)] {
        self.layout().nodes
    }
    /// DOFs per node.
    fn dofs_per_node(&self) -> usize {
        self.layout().dof_derivatives.len()
    }
    /// Index (within a node's DOFs) of the deflection w, and of the slopes θx and θy
    /// (used by supports and symmetry planes).
    fn w_dof(&self) -> usize {
        0
    }
    /// For each DOF of a node: which derivative of w it is, as (order in x, order in y)
    /// for Kirchhoff (w=(0,0), w_x=(1,0), w_y=(0,1), w_xy=(1,1)); Mindlin uses
    /// (0,0), (1,0), (0,1) for w, θx, θy. Boundary conditions are derived from this.
    fn dof_derivatives(&self) -> &'static [(u8, u8)] {
        self.layout().dof_derivatives
    }
    /// Element stiffness (bending + transverse shear where applicable).
    fn stiffness(&self, rect: &Rect, mat: &Material) -> DMatrix<f64>;
    /// Row of shape functions interpolating w at a reference point: $w = N_w(\xi,\eta)\, u_e$.
    fn w_shape(&self, rect: &Rect, xi: f64, eta: f64) -> DVector<f64>;
    /// Row of shape functions interpolating the slope along `axis` at a reference point:
    /// $\theta_x = N_{\theta_x} u_e$ ($w_{,x}$ for Kirchhoff, the rotation θx for Mindlin).
    fn slope_shape(&self, rect: &Rect, xi: f64, eta: f64, axis: Axis) -> DVector<f64>;
    /// Consistent nodal load of a uniform pressure `p` acting on the part
    /// $[\xi_0,\xi_1]\times[\eta_0,\eta_1]$ of the element (a patch clipped to the element):
    /// $f = p\int N_w^\top dA$ on the 2×2 Gauss rule mapped onto the part, exact for elements whose
    /// $N_w$ is at most cubic in each variable (both elements here).
    fn pressure_load(&self, rect: &Rect, p: f64, xi: (f64, f64), eta: (f64, f64)) -> DVector<f64> {
        let det_j = 0.25 * rect.hx * rect.hy;
        let mut f = DVector::zeros(self.node_ref_coords().len() * self.dofs_per_node());
        for (x, y, w) in gauss_rectangle(2, xi, eta) {
            let row = self.w_shape(rect, x, y);
            for i in 0..f.len() {
                f[i] += p * row[i] * w * det_j;
            }
        }
        f
    }
    /// Consistent nodal load of a distributed boundary moment `m` (sagging-positive value of the
    /// normal moment it imposes) along the side `side` of the element: virtual work
    /// $\delta W = -\int n\, m\, \delta\theta_n\, ds$ with n = ±1 the outward normal component,
    /// so $f = -n\,m\int_{\text{side}} N_{\theta_n}^\top ds$ on the 3-point Gauss rule (exact for a
    /// normal slope at most quintic along the side).
    fn edge_moment_load(&self, rect: &Rect, side: Side, m: f64) -> DVector<f64> {
        let (sign, len) = (side.outward(), side.length(rect));
        let mut f = DVector::zeros(self.node_ref_coords().len() * self.dofs_per_node());
        for (s, w) in gauss_interval(3, -1.0, 1.0) {
            let (xi, eta) = side.point(s);
            let row = self.slope_shape(rect, xi, eta, side.normal_axis());
            for i in 0..f.len() {
                f[i] += -sign * m * row[i] * w * 0.5 * len;
            }
        }
        f
    }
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

/// Checks shared by the unit tests of the elements.
#[cfg(test)]
pub(crate) mod test_support {
    use super::{PlateElement, Rect};
    use nalgebra::{DMatrix, DVector};

    /// The rigid modes w = 1, w = x, w = y with their slopes (DOFs 1 and 2 of a node are the
    /// slopes along x and y for both elements; any further DOF, such as $w_{,xy}$, is 0).
    pub fn rigid_modes(el: &dyn PlateElement, rect: &Rect) -> [DVector<f64>; 3] {
        let nd = el.dofs_per_node();
        let n = nd * el.node_ref_coords().len();
        let mut r = [DVector::zeros(n), DVector::zeros(n), DVector::zeros(n)];
        for (i, &(xi, eta)) in el.node_ref_coords().iter().enumerate() {
            let (x, y) = rect.to_physical(xi, eta);
            r[0][nd * i] = 1.0;
            r[1][nd * i] = x;
            r[1][nd * i + 1] = 1.0;
            r[2][nd * i] = y;
            r[2][nd * i + 2] = 1.0;
        }
        r
    }

    /// Asserts that the free element's stiffness `k` is positive semi-definite with exactly three
    /// zero eigenvalues (|λ| < `zero` λ_max), a genuine gap after them (λ_4 > 100 × the threshold)
    /// and the rigid modes in its kernel (‖K r‖∞ ≤ 1e-12 λ_max ‖r‖∞). `case` names the case in the
    /// messages.
    pub fn assert_three_rigid_modes(
        el: &dyn PlateElement,
        rect: &Rect,
        k: &DMatrix<f64>,
        zero: f64,
        case: &str,
    ) {
        let mut ev: Vec<f64> = k.clone().symmetric_eigenvalues().iter().copied().collect();
        ev.sort_by(|a, b| a.partial_cmp(b).unwrap());
        let lmax = ev[ev.len() - 1];
        let tol = zero * lmax;
        eprintln!(
            "{case}: zeros/λmax {:.1e} {:.1e} {:.1e}, λ4/λmax {:.2e}",
            ev[0] / lmax,
            ev[1] / lmax,
            ev[2] / lmax,
            ev[3] / lmax
        );
        assert!(ev[0] > -tol, "{case}: negative eigenvalue {} (λmax {lmax})", ev[0]);
        let zeros = ev.iter().filter(|l| l.abs() < tol).count();
        assert_eq!(zeros, 3, "{case}: eigenvalues {ev:?}");
        assert!(ev[3] > 1e2 * tol, "{case}: gap too small: {}", ev[3] / lmax);
        for r in rigid_modes(el, rect) {
            assert!((k * &r).amax() <= 1e-12 * lmax * r.amax(), "{case}: rigid mode not in the kernel");
        }
    }

    /// Simpson's rule on [a,b] (exact for cubics): an integration rule independent of Gauss.
    fn simpson(a: f64, b: f64) -> [(f64, f64); 3] {
        let h = b - a;
        [(a, h / 6.0), (0.5 * (a + b), 2.0 * h / 3.0), (b, h / 6.0)]
    }

    // Goal: the partial-patch load of [`PlateElement::pressure_load`] = ∫ N_w p dA over a
    // sub-rectangle, checked with Simpson's rule (exact for an N_w at most cubic in each variable:
    // bicubic BFS, quadratic Q8; independent of the Gauss code), and additivity over a partition
    // (in x for BFS, in x and y for Q8). Tolerance 1e-14 relative to p·A.
    #[test]
    fn partial_pressure_load_matches_simpson_and_is_additive() {
        let kirchhoff = (
            &super::kirchhoff_bfs::KirchhoffBfs as &dyn PlateElement,
            Rect { xc: 0.0, yc: 0.5, hx: 2.0, hy: 0.5 },
            1.5,
            ((-0.2, 0.9), (-0.75, 0.4)),
            vec![((-1.0, 0.5), (-1.0, 1.0)), ((0.5, 1.0), (-1.0, 1.0))],
        );
        let mindlin = (
            &super::mindlin_q8::MindlinQ8 as &dyn PlateElement,
            Rect { xc: -0.4, yc: 0.9, hx: 1.3, hy: 0.6 },
            2.0,
            ((-0.35, 0.8), (-1.0, 0.15)),
            vec![
                ((-1.0, 0.2), (-1.0, -0.3)),
                ((0.2, 1.0), (-1.0, -0.3)),
                ((-1.0, 0.2), (-0.3, 1.0)),
                ((0.2, 1.0), (-0.3, 1.0)),
            ],
        );
        for (el, rect, p, (xi, eta), partition) in [kirchhoff, mindlin] {
            let f = el.pressure_load(&rect, p, xi, eta);
            let det_j = 0.25 * rect.hx * rect.hy;
            let mut g = DVector::zeros(f.len());
            for (x, wx) in simpson(xi.0, xi.1) {
                for (y, wy) in simpson(eta.0, eta.1) {
                    g += el.w_shape(&rect, x, y) * (p * wx * wy * det_j);
                }
            }
            let scale = p * rect.hx * rect.hy;
            assert!((&f - &g).amax() < 1e-14 * scale, "{}", el.name());
            let full = el.pressure_load(&rect, p, (-1.0, 1.0), (-1.0, 1.0));
            let parts = partition
                .iter()
                .fold(DVector::zeros(f.len()), |acc, &(a, b)| acc + el.pressure_load(&rect, p, a, b));
            assert!((&full - &parts).amax() < 1e-14 * scale, "{}", el.name());
        }
    }
}
