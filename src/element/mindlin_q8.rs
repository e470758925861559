//! Reissner–Mindlin 8-node serendipity rectangle (Q8), the element of Silva, Silveira &
//! Gonçalves (2001), with an assumed (tied) transverse shear strain against shear locking.
//!
//! # Interpolation
//! Each of the eight nodes (corners 0–3, mid-sides 4–7, see [`PlateElement::node_ref_coords`])
//! carries $(w, \theta_x, \theta_y)$, where $\theta_x,\theta_y$ are the slopes of the normal
//! ($\theta = \nabla w$ in the Kirchhoff limit). All three fields use the same serendipity
//! functions, with $a = \xi\xi_i$, $b = \eta\eta_i$:
//!
//! $$ N_i = \tfrac14 (1+a)(1+b)(a+b-1)\ \text{(corners)},\quad
//!    N_i = \tfrac12 (1-\xi^2)(1+b)\ (\xi_i = 0),\quad
//!    N_i = \tfrac12 (1+a)(1-\eta^2)\ (\eta_i = 0), $$
//!
//! spanning $S = \{1,\xi,\eta,\xi^2,\xi\eta,\eta^2,\xi^2\eta,\xi\eta^2\}$.
//!
//! # Strains, stress resultants
//! $$ \kappa = \begin{pmatrix}\kappa_x\\ \kappa_y\\ \kappa_{xy}\end{pmatrix}
//!   = -\begin{pmatrix}\theta_{x,x}\\ \theta_{y,y}\\ \theta_{x,y}+\theta_{y,x}\end{pmatrix},\qquad
//!   \gamma = \begin{pmatrix} w_{,x}-\theta_x \\ w_{,y}-\theta_y\end{pmatrix}, $$
//! $$ \begin{pmatrix}m_x\\ m_y\\ m_{xy}\end{pmatrix} = D\begin{pmatrix}1&\nu&0\\ \nu&1&0\\
//!   0&0&\tfrac{1-\nu}{2}\end{pmatrix}\kappa,\qquad q = \kappa_s G t\,\bar\gamma . $$
//! Virtual work $\int (\delta\kappa^\top m + \delta\gamma^\top q)\,dA = \int p\,\delta w\,dA$
//! gives, after integration by parts, $q_x = m_{x,x}+m_{xy,y}$, $q_y = m_{xy,x}+m_{y,y}$ and
//! $q_{x,x}+q_{y,y} = -p$: the sign conventions of the crate (sagging moments positive,
//! $w$ and $p$ positive toward the foundation).
//!
//! # Stiffness and locking
//! $K = \int B_b^\top D_b B_b\,dA + \int \bar B_s^\top (\kappa_s G t)\, \bar B_s\,dA$, both on the
//! 3×3 Gauss rule (exact). The bending part is the displacement-based one. The shear strain is
//! replaced by its interpolant $\bar\gamma = \Pi\gamma$ in the space
//!
//! $$ \Gamma_h = \{1,\xi,\eta,\xi\eta,\eta^2\}\ (\text{for }\gamma_x)\ \times\
//!    \{1,\xi,\eta,\xi\eta,\xi^2\}\ (\text{for }\gamma_y), $$
//!
//! the rotated Brezzi–Douglas–Fortin–Marini space of order 2 on the rectangle, fixed by its
//! canonical degrees of freedom: the tangential strain on each side is tied at the side's two
//! Gauss points (i.e. its moments against linears on the side are kept), and the element mean
//! of each component is kept. With $g = 1/\sqrt3$, $L_\pm(s) = \tfrac12(1\pm s/g)$,
//! $E_\pm(s) = \tfrac12(1\pm s)$:
//!
//! $$ \bar\gamma_x(\xi,\eta) = \sum_{i,j=\pm} L_i(\xi)E_j(\eta)\,\gamma_x(ig, j)
//!    + \tfrac32(1-\eta^2)\Big[\langle\gamma_x\rangle - \tfrac14\sum_{i,j=\pm}\gamma_x(ig,j)\Big], $$
//!
//! and $\bar\gamma_y$ likewise with ξ and η exchanged ($\langle\cdot\rangle$ the element mean).
//! Since $\nabla S \subset \Gamma_h$ and $\Pi$ is a projection, $\Pi\nabla w = \nabla w$: pure
//! deflection modes are never constrained, constant shear is reproduced, and the tied tangential
//! strains are shared by neighbouring elements. In a large mesh this leaves about 6 shear
//! constraints per element against 9 DOFs (the 2×2 selective rule imposes 8, the full rule 16),
//! which removes the locking that the test suite shows for selective reduced integration at
//! $a/t \ge 10^3$. The alternatives stay available through [`ShearScheme`].
//!
//! # Recovery
//! [`PlateElement::fields`] evaluates the interpolated $w,\theta$, the moments from $\kappa$ and the
//! shear forces from the assumed strain $\bar\gamma$ (the one the stiffness uses) at the requested
//! point. Moments are most accurate at the 2×2 Gauss points. Shear forces are exact for constant
//! shear and accurate for moderately thick plates; in the thin limit their point values oscillate
//! (the shear is then a Lagrange multiplier of the Kirchhoff constraint) and the element means of
//! [`MindlinQ8::mean_shear_forces`] are the reliable values.

use super::quadrature::gauss_square;
use super::*;

/// The Reissner–Mindlin 8-node serendipity rectangle with assumed shear strains
/// ([`ShearScheme::AssumedStrain`]).
#[derive(Debug, Clone, Copy, Default)]
pub struct MindlinQ8;

/// Discretization of the transverse shear energy. The element ([`PlateElement::stiffness`]) uses
/// [`ShearScheme::AssumedStrain`]; the others are kept for comparison and for the tests that show
/// why they are not used.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShearScheme {
    /// Tied shear strains in the rotated BDFM₂ space (module docs), exactly integrated.
    AssumedStrain,
    /// Displacement-based shear strains on the 2×2 Gauss rule (selective reduced integration):
    /// free of spurious modes but locks for $a/t \gtrsim 10^3$ on practical meshes.
    SelectiveReduced,
    /// Displacement-based shear strains on the 3×3 rule: locks severely.
    Full,
}

/// Reference coordinates of the nodes: corners, then mid-sides S, E, N, W.
const NODES: [(f64, f64); 8] =
    [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0), (0.0, -1.0), (1.0, 0.0), (0.0, 1.0), (-1.0, 0.0)];

/// Nodal DOF derivative orders: w, θx ~ w_x, θy ~ w_y.
const DOF_DERIVATIVES: [(u8, u8); 3] = [(0, 0), (1, 0), (0, 1)];

/// Number of element DOFs.
const NDOF: usize = 24;

/// Gauss points per direction for the bending part and the assumed-strain shear part (exact).
pub const BENDING_RULE: usize = 3;

/// Serendipity shape functions at $(\xi,\eta)$ and their derivatives with respect to ξ and η:
/// returns `(N, N_ξ, N_η)`, in local node order.
pub fn serendipity(xi: f64, eta: f64) -> ([f64; 8], [f64; 8], [f64; 8]) {
    let mut n = [0.0; 8];
    let mut dxi = [0.0; 8];
    let mut deta = [0.0; 8];
    for (i, &(xn, yn)) in NODES.iter().enumerate() {
        if i < 4 {
            let a = xi * xn;
            let b = eta * yn;
            n[i] = 0.25 * (1.0 + a) * (1.0 + b) * (a + b - 1.0);
            dxi[i] = 0.25 * xn * (1.0 + b) * (2.0 * a + b);
            deta[i] = 0.25 * yn * (1.0 + a) * (a + 2.0 * b);
        } else if xn == 0.0 {
            let b = eta * yn;
            n[i] = 0.5 * (1.0 - xi * xi) * (1.0 + b);
            dxi[i] = -xi * (1.0 + b);
            deta[i] = 0.5 * (1.0 - xi * xi) * yn;
        } else {
            let a = xi * xn;
            n[i] = 0.5 * (1.0 + a) * (1.0 - eta * eta);
            dxi[i] = 0.5 * xn * (1.0 - eta * eta);
            deta[i] = -eta * (1.0 + a);
        }
    }
    (n, dxi, deta)
}

/// Shape functions and their physical derivatives $(N, N_{,x}, N_{,y})$.
fn shape_physical(rect: &Rect, xi: f64, eta: f64) -> ([f64; 8], [f64; 8], [f64; 8]) {
    let (n, mut dx, mut dy) = serendipity(xi, eta);
    let sx = 2.0 / rect.hx;
    let sy = 2.0 / rect.hy;
    for i in 0..8 {
        dx[i] *= sx;
        dy[i] *= sy;
    }
    (n, dx, dy)
}

/// Bending strain matrix $B_b$ (3×24): $\kappa = B_b u_e$.
fn bending_b(rect: &Rect, xi: f64, eta: f64) -> DMatrix<f64> {
    let (_, nx, ny) = shape_physical(rect, xi, eta);
    let mut b = DMatrix::zeros(3, NDOF);
    for i in 0..8 {
        b[(0, 3 * i + 1)] = -nx[i];
        b[(1, 3 * i + 2)] = -ny[i];
        b[(2, 3 * i + 1)] = -ny[i];
        b[(2, 3 * i + 2)] = -nx[i];
    }
    b
}

/// Rows of the displacement-based shear strains, $\gamma_x = r_x u_e$, $\gamma_y = r_y u_e$.
fn shear_rows(rect: &Rect, xi: f64, eta: f64) -> ([f64; NDOF], [f64; NDOF]) {
    let (n, nx, ny) = shape_physical(rect, xi, eta);
    let mut rx = [0.0; NDOF];
    let mut ry = [0.0; NDOF];
    for i in 0..8 {
        rx[3 * i] = nx[i];
        rx[3 * i + 1] = -n[i];
        ry[3 * i] = ny[i];
        ry[3 * i + 2] = -n[i];
    }
    (rx, ry)
}

/// Displacement-based shear strain matrix $B_s$ (2×24): $\gamma = B_s u_e$.
fn shear_b(rect: &Rect, xi: f64, eta: f64) -> DMatrix<f64> {
    let (rx, ry) = shear_rows(rect, xi, eta);
    let mut b = DMatrix::zeros(2, NDOF);
    for k in 0..NDOF {
        b[(0, k)] = rx[k];
        b[(1, k)] = ry[k];
    }
    b
}

/// The degrees of freedom of the assumed shear strain of one element, as rows acting on $u_e$:
/// $\gamma_x$ at $(\pm g, \pm 1)$ and $\gamma_y$ at $(\pm 1, \pm g)$ (index `2*i + j` for the
/// signs i of the tangential and j of the normal coordinate), and the element means.
#[derive(Clone)]
struct TiedShear {
    tie_x: [[f64; NDOF]; 4],
    tie_y: [[f64; NDOF]; 4],
    mean_x: [f64; NDOF],
    mean_y: [f64; NDOF],
}

/// Tying abscissa $g = 1/\sqrt 3$ (the side Gauss points).
fn tie_abscissa() -> f64 {
    1.0 / 3f64.sqrt()
}

thread_local! {
    /// The tying rows of the last element size asked for ([`TiedShear::of`]): they depend on the
    /// element's size only, and a uniform mesh has one.
    static LAST_TIED: std::cell::RefCell<Option<((u64, u64), TiedShear)>> = const { std::cell::RefCell::new(None) };
}

impl TiedShear {
    /// [`TiedShear::new`] of an element of `rect`'s size, from a one-entry cache keyed by the
    /// exact size (post-processing samples thousands of points of equal elements).
    fn of(rect: &Rect) -> Self {
        let key = (rect.hx.to_bits(), rect.hy.to_bits());
        LAST_TIED.with(|c| {
            let mut c = c.borrow_mut();
            match &*c {
                Some((k, t)) if *k == key => t.clone(),
                _ => {
                    let t = TiedShear::new(rect);
                    *c = Some((key, t.clone()));
                    t
                }
            }
        })
    }

    fn new(rect: &Rect) -> Self {
        let g = tie_abscissa();
        let mut t = TiedShear {
            tie_x: [[0.0; NDOF]; 4],
            tie_y: [[0.0; NDOF]; 4],
            mean_x: [0.0; NDOF],
            mean_y: [0.0; NDOF],
        };
        for (i, si) in [-g, g].into_iter().enumerate() {
            for (j, sj) in [-1.0, 1.0].into_iter().enumerate() {
                t.tie_x[2 * i + j] = shear_rows(rect, si, sj).0;
                t.tie_y[2 * i + j] = shear_rows(rect, sj, si).1;
            }
        }
        for (x, y, w) in gauss_square(3) {
            let (rx, ry) = shear_rows(rect, x, y);
            for k in 0..NDOF {
                t.mean_x[k] += 0.25 * w * rx[k];
                t.mean_y[k] += 0.25 * w * ry[k];
            }
        }
        t
    }

    /// Assumed strain matrix $\bar B_s$ (2×24) at $(\xi, \eta)$.
    fn b_at(&self, xi: f64, eta: f64) -> DMatrix<f64> {
        let g = tie_abscissa();
        let lin = |s: f64| [0.5 * (1.0 - s / g), 0.5 * (1.0 + s / g)];
        let side = |s: f64| [0.5 * (1.0 - s), 0.5 * (1.0 + s)];
        let (lx, ey, ly, ex) = (lin(xi), side(eta), lin(eta), side(xi));
        let (bub_x, bub_y) = (1.5 * (1.0 - eta * eta), 1.5 * (1.0 - xi * xi));
        let mut b = DMatrix::zeros(2, NDOF);
        for k in 0..NDOF {
            let (mut gx, mut gy, mut sx, mut sy) = (0.0, 0.0, 0.0, 0.0);
            for i in 0..2 {
                for j in 0..2 {
                    let (tx, ty) = (self.tie_x[2 * i + j][k], self.tie_y[2 * i + j][k]);
                    gx += lx[i] * ey[j] * tx;
                    gy += ly[i] * ex[j] * ty;
                    sx += tx;
                    sy += ty;
                }
            }
            b[(0, k)] = gx + bub_x * (self.mean_x[k] - 0.25 * sx);
            b[(1, k)] = gy + bub_y * (self.mean_y[k] - 0.25 * sy);
        }
        b
    }
}

impl MindlinQ8 {
    /// Bending part $K_b = \int B_b^\top D_b B_b\,dA$ on the 3×3 Gauss rule (exact).
    pub fn bending_stiffness(&self, rect: &Rect, mat: &Material) -> DMatrix<f64> {
        integrate_btdb(rect, BENDING_RULE, NDOF, &mat.bending_moduli(), |xi, eta| bending_b(rect, xi, eta))
    }

    /// Assumed shear strain matrix $\bar B_s$ (2×24) at $(\xi,\eta)$: $\bar\gamma = \bar B_s u_e$
    /// (module docs).
    pub fn assumed_shear_matrix(rect: &Rect, xi: f64, eta: f64) -> DMatrix<f64> {
        TiedShear::of(rect).b_at(xi, eta)
    }

    /// Displacement-based shear strain matrix $B_s$ (2×24) at $(\xi,\eta)$:
    /// $\gamma = (w_{,x}-\theta_x, w_{,y}-\theta_y) = B_s u_e$.
    pub fn shear_matrix(rect: &Rect, xi: f64, eta: f64) -> DMatrix<f64> {
        shear_b(rect, xi, eta)
    }

    /// Shear part $K_s = \int B^\top \kappa_s G t\, B\,dA$ with the strain and rule of `scheme`.
    pub fn shear_stiffness(&self, rect: &Rect, mat: &Material, scheme: ShearScheme) -> DMatrix<f64> {
        let s = mat.shear_rigidity();
        let det_j = 0.25 * rect.hx * rect.hy;
        let mut k = DMatrix::zeros(NDOF, NDOF);
        match scheme {
            ShearScheme::AssumedStrain => {
                let tied = TiedShear::of(rect);
                for (xi, eta, w) in gauss_square(3) {
                    let b = tied.b_at(xi, eta);
                    k += b.transpose() * &b * (s * w * det_j);
                }
            }
            ShearScheme::SelectiveReduced | ShearScheme::Full => {
                let n = if scheme == ShearScheme::Full { 3 } else { 2 };
                for (xi, eta, w) in gauss_square(n) {
                    let b = shear_b(rect, xi, eta);
                    k += b.transpose() * &b * (s * w * det_j);
                }
            }
        }
        k
    }

    /// Element stiffness $K_b + K_s$ with the shear treatment `scheme` (exactly symmetric).
    pub fn stiffness_with(&self, rect: &Rect, mat: &Material, scheme: ShearScheme) -> DMatrix<f64> {
        symmetric_part(self.bending_stiffness(rect, mat) + self.shear_stiffness(rect, mat, scheme))
    }

    /// Element means of the shear forces, $\kappa_s G t\,\langle\bar\gamma\rangle$ (equal to
    /// $\kappa_s G t\,\langle\gamma\rangle$ by construction of $\Pi$). In the thin limit the
    /// point values of $\bar\gamma$ oscillate about the exact shear (≈ 5 % of $\max|q|$ at the
    /// 2×2 points of a 16×16 mesh at $a/t = 10^3$), while these means stay within ≈ 0.4 %.
    pub fn mean_shear_forces(&self, rect: &Rect, mat: &Material, ue: &[f64]) -> (f64, f64) {
        assert_eq!(ue.len(), NDOF, "mindlin-q8 element vector has 24 entries");
        let t = TiedShear::of(rect);
        let s = mat.shear_rigidity();
        let dot = |r: &[f64; NDOF]| r.iter().zip(ue).map(|(a, b)| a * b).sum::<f64>();
        (s * dot(&t.mean_x), s * dot(&t.mean_y))
    }

    /// Reference coordinates of the 2×2 Gauss points, $(\pm 1/\sqrt3, \pm 1/\sqrt3)$, where the
    /// moments are most accurate.
    pub fn recovery_points() -> [(f64, f64); 4] {
        let g = tie_abscissa();
        [(-g, -g), (g, -g), (g, g), (-g, g)]
    }
}

impl PlateElement for MindlinQ8 {
    fn layout(&self) -> &'static NodeLayout {
        &NodeLayout { name: "mindlin-q8", nodes: &NODES, dof_derivatives: &DOF_DERIVATIVES }
    }

    /// $K_b + K_s$ with [`ShearScheme::AssumedStrain`].
    fn stiffness(&self, rect: &Rect, mat: &Material) -> DMatrix<f64> {
        self.stiffness_with(rect, mat, ShearScheme::AssumedStrain)
    }

    fn w_shape(&self, _rect: &Rect, xi: f64, eta: f64) -> DVector<f64> {
        serendipity_row(xi, eta, 0)
    }

    /// The serendipity functions on the θx or θy DOFs: an edge moment loads the θn DOF of the
    /// side's three nodes with $-n\,m\,h\,(1/6, 2/3, 1/6)$ (corner, mid-side, corner).
    fn slope_shape(&self, _rect: &Rect, xi: f64, eta: f64, axis: Axis) -> DVector<f64> {
        match axis {
            Axis::X => serendipity_row(xi, eta, 1),
            Axis::Y => serendipity_row(xi, eta, 2),
        }
    }

    fn fields(&self, rect: &Rect, mat: &Material, ue: &[f64], xi: f64, eta: f64) -> PointFields {
        assert_eq!(ue.len(), NDOF, "mindlin-q8 element vector has 24 entries");
        let (n, nx, ny) = shape_physical(rect, xi, eta);
        let (mut w, mut tx, mut ty) = (0.0, 0.0, 0.0);
        let (mut txx, mut txy, mut tyx, mut tyy) = (0.0, 0.0, 0.0, 0.0);
        for i in 0..8 {
            let (wi, txi, tyi) = (ue[3 * i], ue[3 * i + 1], ue[3 * i + 2]);
            w += n[i] * wi;
            tx += n[i] * txi;
            ty += n[i] * tyi;
            txx += nx[i] * txi;
            txy += ny[i] * txi;
            tyx += nx[i] * tyi;
            tyy += ny[i] * tyi;
        }
        let gam = TiedShear::of(rect).b_at(xi, eta) * DVector::from_column_slice(ue);
        let (mx, my, mxy) = mat.moments((-txx, -tyy, -(txy + tyx)));
        let s = mat.shear_rigidity();
        PointFields { w, theta_x: tx, theta_y: ty, mx, my, mxy, qx: Some(s * gam[0]), qy: Some(s * gam[1]) }
    }
}

/// The serendipity functions at $(\xi,\eta)$ placed on DOF `dof` (0 w, 1 θx, 2 θy) of every
/// node: the row interpolating that field.
fn serendipity_row(xi: f64, eta: f64, dof: usize) -> DVector<f64> {
    let (n, _, _) = serendipity(xi, eta);
    let mut row = DVector::zeros(NDOF);
    for i in 0..8 {
        row[3 * i + dof] = n[i];
    }
    row
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use proptest::prelude::*;

    fn mat(t: f64) -> Material {
        Material { young: 210e3, poisson: 0.3, thickness: t, shear_factor: 5.0 / 6.0 }
    }

    /// Rigid modes w = 1, w = x, w = y with the consistent slopes θ = ∇w.
    fn rigid_modes(rect: &Rect) -> [DVector<f64>; 3] {
        super::test_support::rigid_modes(&MindlinQ8, rect)
    }

    // Goal: interpolation properties of the serendipity functions: N_i(ξ_j) = δ_ij, ΣN_i = 1,
    // Σ N_i ξ_i = ξ, Σ N_i ξ_i² η_i = ξ²η (completeness of the 8-term space), and the analytic
    // derivatives agree with central differences (step 1e-6, tolerance 1e-8: O(h²) truncation of a
    // quadratic is zero, so only round-off ~1e-10 remains).
    #[test]
    fn serendipity_interpolation_and_derivatives() {
        for (j, &(xj, yj)) in NODES.iter().enumerate() {
            let (n, _, _) = serendipity(xj, yj);
            for i in 0..8 {
                assert_relative_eq!(n[i], if i == j { 1.0 } else { 0.0 }, epsilon = 1e-15);
            }
        }
        let monomials: [fn(f64, f64) -> f64; 8] = [
            |_, _| 1.0,
            |x, _| x,
            |_, y| y,
            |x, _| x * x,
            |x, y| x * y,
            |_, y| y * y,
            |x, y| x * x * y,
            |x, y| x * y * y,
        ];
        for &(xi, eta) in &[(0.3, -0.7), (-0.9, 0.1), (0.55, 0.55)] {
            let (n, dx, dy) = serendipity(xi, eta);
            for f in monomials {
                let s: f64 = (0..8).map(|i| n[i] * f(NODES[i].0, NODES[i].1)).sum();
                assert_relative_eq!(s, f(xi, eta), epsilon = 1e-14);
            }
            let h = 1e-6;
            let (np, _, _) = serendipity(xi + h, eta);
            let (nm, _, _) = serendipity(xi - h, eta);
            let (nq, _, _) = serendipity(xi, eta + h);
            let (nr, _, _) = serendipity(xi, eta - h);
            for i in 0..8 {
                assert_relative_eq!(dx[i], (np[i] - nm[i]) / (2.0 * h), epsilon = 1e-8);
                assert_relative_eq!(dy[i], (nq[i] - nr[i]) / (2.0 * h), epsilon = 1e-8);
            }
        }
    }

    // Goal: K symmetric, positive semi-definite, with exactly three zero eigenvalues (the rigid
    // modes) for the free element: no spurious zero-energy (hourglass) mode from the 2×2 shear
    // rule. Aspect ratios hx/hy = 1, 4, 1/4 and thickness ratios t/h = 0.5 … 1e-3 (h = longer side).
    // Tolerance: an eigenvalue counts as zero when |λ| < 1e-13 λ_max. A symmetric eigen-solver has
    // absolute error ~ ε‖K‖ ≈ 2e-16 λ_max, and the rigid-mode eigenvalues come out ≤ 1e-16 λ_max;
    // the smallest genuine eigenvalue is a bending one, ~ (t/h)² λ_max (λ_max is a shear
    // eigenvalue): 5e-10 λ_max in the worst case here (aspect 4, t/h = 1e-3). The test also asserts
    // that gap, λ_4 > 100 × threshold, so the count cannot be an accident of the threshold.
    #[test]
    fn free_element_has_exactly_three_rigid_modes() {
        for scheme in [ShearScheme::AssumedStrain, ShearScheme::SelectiveReduced] {
            for &(hx, hy) in &[(1.0, 1.0), (2.0, 0.5), (0.25, 1.0)] {
                for &tr in &[0.5, 0.1, 1e-2, 1e-3] {
                    let rect = Rect { xc: 0.3, yc: -1.1, hx, hy };
                    let t = tr * f64::max(hx, hy);
                    let k = MindlinQ8.stiffness_with(&rect, &mat(t), scheme);
                    if scheme == ShearScheme::AssumedStrain {
                        assert_eq!(k, MindlinQ8.stiffness(&rect, &mat(t)));
                    }
                    assert_eq!(k, k.transpose());
                    let case = format!("{scheme:?} hx={hx} hy={hy} t/h={tr}");
                    super::test_support::assert_three_rigid_modes(&MindlinQ8, &rect, &k, 1e-13, &case);
                }
            }
        }
    }

    // Goal: constraint count of the shear part = rank of K_s. Selective 2×2 rule: 8 (4 points × 2
    // strains); full 3×3 rule: 16, the dimension of the displacement-based strain space
    // (γ = ∇w − θ spans S×S; 18 sampled values are not independent); assumed strain: 10, the
    // dimension of Γ_h (5 + 5). In a mesh the tied side values are shared by two elements, so the
    // assumed strain imposes ≈ 6 constraints per element (docs/method/elements.md).
    // Tolerance: an eigenvalue counts when > 1e-11 of the largest.
    #[test]
    fn shear_rank_per_scheme() {
        let rect = Rect { xc: 0.0, yc: 0.0, hx: 1.0, hy: 0.7 };
        for (scheme, rank) in
            [(ShearScheme::SelectiveReduced, 8), (ShearScheme::Full, 16), (ShearScheme::AssumedStrain, 10)]
        {
            let ks = MindlinQ8.shear_stiffness(&rect, &mat(0.1), scheme);
            let ev = ks.symmetric_eigenvalues();
            let lmax = ev.amax();
            let r = ev.iter().filter(|l| l.abs() > 1e-11 * lmax).count();
            assert_eq!(r, rank, "{scheme:?}");
        }
    }

    // Source: the conditions of Brezzi, Fortin & Stenberg (1991, Math. Models Methods Appl. Sci.
    // 1, 125–151) for mixed-interpolated plate elements: ∇W_h ⊂ Γ_h and Π a projection onto Γ_h.
    // Goal: (a) for any deflection w with θ in Γ_h-compatible form (θx ∈ {1,ξ,η,ξη,η²},
    // θy ∈ {1,ξ,η,ξη,ξ²}) the assumed strain equals the displacement strain everywhere — in
    // particular pure-deflection modes (θ = 0) are never constrained; (b) the tangential assumed
    // strain on a side depends only on the DOFs of that side's three nodes (shared by the
    // neighbour → tangential continuity). Tolerance 1e-13 relative (round-off).
    #[test]
    fn assumed_strain_reproduces_gradients_and_is_side_local() {
        let rect = Rect { xc: 0.2, yc: -0.4, hx: 0.9, hy: 0.6 };
        let mut rng = 0x2545_f491_4f6c_dd1du64;
        let mut rand = || {
            rng ^= rng << 13;
            rng ^= rng >> 7;
            rng ^= rng << 17;
            (rng >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for _ in 0..5 {
            let cw: Vec<f64> = (0..8).map(|_| rand()).collect();
            let cx: Vec<f64> = (0..5).map(|_| rand()).collect();
            let cy: Vec<f64> = (0..5).map(|_| rand()).collect();
            let mut ue = DVector::zeros(NDOF);
            for (i, &(a, b)) in NODES.iter().enumerate() {
                ue[3 * i] = cw[i];
                ue[3 * i + 1] = cx[0] + cx[1] * a + cx[2] * b + cx[3] * a * b + cx[4] * b * b;
                ue[3 * i + 2] = cy[0] + cy[1] * a + cy[2] * b + cy[3] * a * b + cy[4] * a * a;
            }
            for &(xi, eta) in &[(0.3, 0.1), (-0.9, 0.75), (1.0, -1.0), (0.0, 0.5)] {
                let g = MindlinQ8::shear_matrix(&rect, xi, eta) * &ue;
                let gb = MindlinQ8::assumed_shear_matrix(&rect, xi, eta) * &ue;
                assert!((g - gb).amax() < 1e-13 * (1.0 + ue.amax() / rect.hy), "at ({xi},{eta})");
            }
        }
        // side η = +1 (North): nodes 2, 6, 3; perturb all other nodes
        let base = DVector::from_fn(NDOF, |_, _| rand());
        let mut pert = base.clone();
        for node in [0usize, 1, 4, 5, 7] {
            for d in 0..3 {
                pert[3 * node + d] += rand();
            }
        }
        for xi in [-1.0, -0.4, 0.2, 0.8] {
            let b = MindlinQ8::assumed_shear_matrix(&rect, xi, 1.0);
            let (a, c) = ((&b * &base)[0], (&b * &pert)[0]);
            assert!((a - c).abs() < 1e-13 * (1.0 + a.abs()), "γx on η=1 moved: {a} vs {c}");
        }
    }

    // Source: serendipity consistent load (Zienkiewicz & Taylor, The FEM vol. 1, §8: the 8-node
    // element's "negative corner loads"): ∫N_i dA = −A/12 at corners, A/3 at mid-sides.
    // Goal: pressure_load of a full uniform pressure; total = pA. Tolerance 1e-15 relative.
    #[test]
    fn uniform_pressure_corner_minus_twelfth_midside_third() {
        let rect = Rect { xc: 2.0, yc: 1.0, hx: 0.8, hy: 0.5 };
        let p = 3.0;
        let f = MindlinQ8.pressure_load(&rect, p, (-1.0, 1.0), (-1.0, 1.0));
        let a = rect.hx * rect.hy;
        for i in 0..8 {
            let expected = if i < 4 { -p * a / 12.0 } else { p * a / 3.0 };
            assert_relative_eq!(f[3 * i], expected, max_relative = 1e-14);
            assert_eq!(f[3 * i + 1], 0.0);
            assert_eq!(f[3 * i + 2], 0.0);
        }
        assert_relative_eq!(f.sum(), p * a, max_relative = 1e-14);
    }

    // Goal: edge moment load closed form: on side S the θn DOF of its nodes gets −n m h·(1/6, 2/3,
    // 1/6) (∫ of the quadratic side functions), nothing else is loaded. Tolerance 1e-15 relative.
    #[test]
    fn edge_moment_load_closed_form() {
        let rect = Rect { xc: 0.0, yc: 0.0, hx: 0.9, hy: 0.4 };
        let m = 1.7;
        // (side, n, θn dof, side nodes corner-mid-corner, length)
        let cases = [
            (Side::South, -1.0, 2, [0, 4, 1], rect.hx),
            (Side::East, 1.0, 1, [1, 5, 2], rect.hy),
            (Side::North, 1.0, 2, [2, 6, 3], rect.hx),
            (Side::West, -1.0, 1, [3, 7, 0], rect.hy),
        ];
        for (side, n, dof, nodes, h) in cases {
            let f = MindlinQ8.edge_moment_load(&rect, side, m);
            let mut g = DVector::zeros(NDOF);
            for (k, node) in nodes.iter().enumerate() {
                g[3 * node + dof] = -n * m * h * if k == 1 { 2.0 / 3.0 } else { 1.0 / 6.0 };
            }
            assert!((&f - &g).amax() < 1e-15 * m * h, "{side:?}: {f} vs {g}");
        }
    }

    // Goal: fields() on exact element states. A Kirchhoff-compatible quadratic state
    // w = a x² + b xy + c y², θ = ∇w gives constant moments mx = −D(2a + 2νc), my = −D(2c + 2νa),
    // mxy = −D(1−ν) b and zero shear; adding w += g·x (θ unchanged) gives qx = κGt·g.
    // Tolerance 1e-12 relative (round-off of a 24-term sum).
    #[test]
    fn fields_of_exact_quadratic_state() {
        let rect = Rect { xc: 0.7, yc: -0.2, hx: 0.5, hy: 0.8 };
        let m = mat(0.05);
        let (a, b, c, g) = (0.3, -0.2, 0.45, 0.01);
        let mut ue = vec![0.0; NDOF];
        for (i, &(xi, eta)) in NODES.iter().enumerate() {
            let (x, y) = rect.to_physical(xi, eta);
            ue[3 * i] = a * x * x + b * x * y + c * y * y + g * x;
            ue[3 * i + 1] = 2.0 * a * x + b * y;
            ue[3 * i + 2] = b * x + 2.0 * c * y;
        }
        let d = m.flexural_rigidity();
        let nu = m.poisson;
        for &(xi, eta) in &[(0.1, 0.2), (-0.8, 0.9), (1.0, -1.0)] {
            let f = MindlinQ8.fields(&rect, &m, &ue, xi, eta);
            let (x, y) = rect.to_physical(xi, eta);
            let sc = d;
            assert_relative_eq!(f.w, a * x * x + b * x * y + c * y * y + g * x, epsilon = 1e-14);
            assert_relative_eq!(f.theta_x, 2.0 * a * x + b * y, epsilon = 1e-14);
            assert_relative_eq!(f.mx, -d * (2.0 * a + 2.0 * nu * c), epsilon = 1e-12 * sc);
            assert_relative_eq!(f.my, -d * (2.0 * c + 2.0 * nu * a), epsilon = 1e-12 * sc);
            assert_relative_eq!(f.mxy, -d * (1.0 - nu) * b, epsilon = 1e-12 * sc);
            let s = m.shear_rigidity();
            assert_relative_eq!(f.qx.unwrap(), s * g, epsilon = 1e-12 * s * g);
            assert!(f.qy.unwrap().abs() < 1e-12 * s * g);
        }
    }

    proptest! {
        #![proptest_config(crate::proptest_config::proptest_config(256))]
        // Goal: for random rectangles and materials, K is symmetric, annihilates the three rigid
        // modes, w_shape reproduces rigid w, and x Kᵀ x ≥ 0 for random x. Tolerances relative to
        // the largest entry of K (round-off of the Gauss sums).
        #[test]
        fn random_element_properties(
            hx in 0.05f64..5.0, hy in 0.05f64..5.0, tr in 1e-4f64..0.5,
            nu in 0.0f64..0.49, xc in -3.0f64..3.0, yc in -3.0f64..3.0,
            xi in -1.0f64..1.0, eta in -1.0f64..1.0,
            x in proptest::collection::vec(-1.0f64..1.0, NDOF),
        ) {
            let rect = Rect { xc, yc, hx, hy };
            let m = Material { young: 7.0, poisson: nu, thickness: tr * hx.max(hy), shear_factor: 5.0 / 6.0 };
            let k = MindlinQ8.stiffness(&rect, &m);
            let kmax = k.amax();
            prop_assert!((&k - k.transpose()).amax() <= 1e-15 * kmax);
            let (px, py) = rect.to_physical(xi, eta);
            let n = MindlinQ8.w_shape(&rect, xi, eta);
            for (r, w) in rigid_modes(&rect).iter().zip([1.0, px, py]) {
                prop_assert!((&k * r).amax() <= 1e-11 * kmax * r.amax());
                prop_assert!((n.dot(r) - w).abs() <= 1e-13 * (1.0 + w.abs()));
            }
            let xv = DVector::from_vec(x);
            prop_assert!(xv.dot(&(&k * &xv)) >= -1e-12 * kmax * xv.norm_squared());
        }
    }
}
