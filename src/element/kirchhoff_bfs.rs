//! Kirchhoff Bogner–Fox–Schmit (BFS) rectangle: conforming bicubic Hermite plate element.
//!
//! # Interpolation
//! On $[-1,1]$ the cubic Hermite functions of a node $\xi_i = \pm 1$ (with $a = \xi_i$) are
//!
//! $$ \phi_i(\xi) = \tfrac14\,(2 + 3a\xi - a\xi^3),\qquad
//!    \psi_i(\xi) = \tfrac14\,(-a - \xi + a\xi^2 + \xi^3), $$
//!
//! with $\phi_i(\xi_j)=\delta_{ij}$, $\phi_i'(\xi_j)=0$, $\psi_i(\xi_j)=0$,
//! $\psi_i'(\xi_j)=\delta_{ij}$. In physical coordinates the slope function is scaled,
//! $X^{v}_i(x) = \phi_i(\xi)$, $X^{s}_i(x) = \tfrac{h_x}{2}\psi_i(\xi)$, so that the nodal DOFs are
//! physical derivatives; likewise $Y^{v}_j, Y^{s}_j$ in $y$. The 16 functions are the tensor
//! products
//!
//! $$ w = \sum_{\text{nodes }(i,j)} \big( X^v_i Y^v_j\, w + X^s_i Y^v_j\, w_{,x}
//!        + X^v_i Y^s_j\, w_{,y} + X^s_i Y^s_j\, w_{,xy} \big), $$
//!
//! spanning all bicubics $\xi^p\eta^q$, $p,q\le 3$. Along a side $w$ and the normal slope are
//! cubic and fixed by the side's nodal DOFs, so the element is $C^1$-conforming on rectangles.
//!
//! # Stiffness
//! With $\kappa = -(w_{,xx},\, w_{,yy},\, 2w_{,xy})^\top = B u_e$ and
//! $D_b = D\,[[1,\nu,0],[\nu,1,0],[0,0,(1-\nu)/2]]$, $K = \int B^\top D_b B\,dA$ on the
//! 4×4 Gauss rule, which is exact (the integrand is at most of degree 6 in each variable).
//!
//! # Recovery
//! $m_x = -D(w_{,xx}+\nu w_{,yy})$, $m_y = -D(w_{,yy}+\nu w_{,xx})$,
//! $m_{xy} = -D(1-\nu)w_{,xy}$, and from $q_x = m_{x,x}+m_{xy,y}$, $q_y = m_{xy,x}+m_{y,y}$:
//! $q_x = -D\,\partial_x\nabla^2 w = -D(w_{,xxx}+w_{,xyy})$,
//! $q_y = -D\,\partial_y\nabla^2 w = -D(w_{,xxy}+w_{,yyy})$ (third derivatives of the bicubic,
//! one order less accurate than the moments; exact for cubic deflections).

use super::*;

/// The Bogner–Fox–Schmit conforming bicubic Kirchhoff rectangle.
#[derive(Debug, Clone, Copy, Default)]
pub struct KirchhoffBfs;

const NODES: [(f64, f64); 4] = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];

/// Nodal DOFs: w, w_x, w_y, w_xy.
const DOF_DERIVATIVES: [(u8, u8); 4] = [(0, 0), (1, 0), (0, 1), (1, 1)];

/// Number of element DOFs.
const NDOF: usize = 16;

/// Gauss points per direction for the stiffness (exact).
pub const STIFFNESS_RULE: usize = 4;

/// 1-D cubic Hermite functions on $[-1,1]$ and their ξ-derivatives of order 0..=3.
/// Index `[k][d]`: k = 0 value at ξ=-1, 1 slope at ξ=-1, 2 value at ξ=+1, 3 slope at ξ=+1;
/// d = derivative order.
pub fn hermite_1d(xi: f64) -> [[f64; 4]; 4] {
    let mut h = [[0.0; 4]; 4];
    for (node, a) in [(0usize, -1.0f64), (1, 1.0)] {
        let x2 = xi * xi;
        // value function φ
        h[2 * node] =
            [0.25 * (2.0 + 3.0 * a * xi - a * x2 * xi), 0.75 * a * (1.0 - x2), -1.5 * a * xi, -1.5 * a];
        // slope function ψ
        h[2 * node + 1] = [
            0.25 * (-a - xi + a * x2 + x2 * xi),
            0.25 * (-1.0 + 2.0 * a * xi + 3.0 * x2),
            0.25 * (2.0 * a + 6.0 * xi),
            1.5,
        ];
    }
    h
}

/// Physical 1-D Hermite functions on an interval of length `h`: index `[k][d]` as in
/// [`hermite_1d`], with slope functions scaled by h/2 and derivatives taken in x.
fn hermite_physical(xi: f64, h: f64) -> [[f64; 4]; 4] {
    let mut g = hermite_1d(xi);
    let s = 2.0 / h;
    for (k, row) in g.iter_mut().enumerate() {
        let scale = if k % 2 == 1 { 0.5 * h } else { 1.0 };
        let mut f = scale;
        for v in row.iter_mut() {
            *v *= f;
            f *= s;
        }
    }
    g
}

/// Per element DOF (node-major), the 1-D x and y Hermite indices of its tensor-product
/// shape function.
const fn tensor_index() -> [(usize, usize); NDOF] {
    // x/y node index of the four corners
    let corner = [(0usize, 0usize), (1, 0), (1, 1), (0, 1)];
    // (x slope?, y slope?) of the four DOFs
    let kind = [(0usize, 0usize), (1, 0), (0, 1), (1, 1)];
    let mut out = [(0usize, 0usize); NDOF];
    let mut n = 0;
    while n < 4 {
        let mut d = 0;
        while d < 4 {
            out[4 * n + d] = (2 * corner[n].0 + kind[d].0, 2 * corner[n].1 + kind[d].1);
            d += 1;
        }
        n += 1;
    }
    out
}

const TENSOR: [(usize, usize); NDOF] = tensor_index();

/// Row of the derivative $\partial_x^p\partial_y^q N$ of the 16 shape functions at $(\xi,\eta)$,
/// in physical coordinates ($p, q \le 3$).
pub fn derivative_row(rect: &Rect, xi: f64, eta: f64, p: usize, q: usize) -> [f64; NDOF] {
    let gx = hermite_physical(xi, rect.hx);
    let gy = hermite_physical(eta, rect.hy);
    let mut row = [0.0; NDOF];
    for (i, &(kx, ky)) in TENSOR.iter().enumerate() {
        row[i] = gx[kx][p] * gy[ky][q];
    }
    row
}

/// Curvature matrix $B$ (3×16): $\kappa = -(w_{,xx}, w_{,yy}, 2w_{,xy}) = B u_e$.
fn curvature_b(rect: &Rect, xi: f64, eta: f64) -> DMatrix<f64> {
    let gx = hermite_physical(xi, rect.hx);
    let gy = hermite_physical(eta, rect.hy);
    let mut b = DMatrix::zeros(3, NDOF);
    for (i, &(kx, ky)) in TENSOR.iter().enumerate() {
        b[(0, i)] = -gx[kx][2] * gy[ky][0];
        b[(1, i)] = -gx[kx][0] * gy[ky][2];
        b[(2, i)] = -2.0 * gx[kx][1] * gy[ky][1];
    }
    b
}

impl PlateElement for KirchhoffBfs {
    fn layout(&self) -> &'static NodeLayout {
        &NodeLayout { name: "kirchhoff-bfs", nodes: &NODES, dof_derivatives: &DOF_DERIVATIVES }
    }

    fn stiffness(&self, rect: &Rect, mat: &Material) -> DMatrix<f64> {
        let k = integrate_btdb(rect, STIFFNESS_RULE, NDOF, &mat.bending_moduli(), |xi, eta| {
            curvature_b(rect, xi, eta)
        });
        symmetric_part(k)
    }

    fn w_shape(&self, rect: &Rect, xi: f64, eta: f64) -> DVector<f64> {
        DVector::from_row_slice(&derivative_row(rect, xi, eta, 0, 0))
    }

    /// $\partial_x N$ or $\partial_y N$; along a side the normal slope is the cubic Hermite
    /// interpolation of the side's $(w_{,n}, w_{,nt})$ DOFs, so an edge moment loads those DOFs
    /// with $-n m (h/2,\ \pm h^2/12)$ per node.
    fn slope_shape(&self, rect: &Rect, xi: f64, eta: f64, axis: Axis) -> DVector<f64> {
        let (p, q) = match axis {
            Axis::X => (1, 0),
            Axis::Y => (0, 1),
        };
        DVector::from_row_slice(&derivative_row(rect, xi, eta, p, q))
    }

    fn fields(&self, rect: &Rect, mat: &Material, ue: &[f64], xi: f64, eta: f64) -> PointFields {
        assert_eq!(ue.len(), NDOF, "kirchhoff-bfs element vector has 16 entries");
        let gx = hermite_physical(xi, rect.hx);
        let gy = hermite_physical(eta, rect.hy);
        // derivative (p, q) of w
        let der = |p: usize, q: usize| -> f64 {
            TENSOR.iter().zip(ue).map(|(&(kx, ky), &u)| gx[kx][p] * gy[ky][q] * u).sum()
        };
        let d = mat.flexural_rigidity();
        let (mx, my, mxy) = mat.moments((-der(2, 0), -der(0, 2), -2.0 * der(1, 1)));
        PointFields {
            w: der(0, 0),
            theta_x: der(1, 0),
            theta_y: der(0, 1),
            mx,
            my,
            mxy,
            qx: Some(-d * (der(3, 0) + der(1, 2))),
            qy: Some(-d * (der(2, 1) + der(0, 3))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use proptest::prelude::*;

    fn mat(nu: f64) -> Material {
        Material { young: 1.3e4, poisson: nu, thickness: 0.07, shear_factor: 5.0 / 6.0 }
    }

    fn rigid_modes(rect: &Rect) -> [DVector<f64>; 3] {
        super::test_support::rigid_modes(&KirchhoffBfs, rect)
    }

    /// 1-D Hermite beam matrices on [0, h] for DOFs (v0, s0, v1, s1) in physical slopes:
    /// A2 = ∫H''H'' (beam stiffness), A1 = ∫H'H' (geometric stiffness), A0 = ∫HH (consistent mass).
    /// Closed forms, e.g. Przemieniecki, Theory of Matrix Structural Analysis (1968), §5 and §11.
    fn beam_matrices(h: f64) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
        let h2 = h * h;
        let a2 = DMatrix::from_row_slice(
            4,
            4,
            &[
                12.0,
                6.0 * h,
                -12.0,
                6.0 * h, //
                6.0 * h,
                4.0 * h2,
                -6.0 * h,
                2.0 * h2, //
                -12.0,
                -6.0 * h,
                12.0,
                -6.0 * h, //
                6.0 * h,
                2.0 * h2,
                -6.0 * h,
                4.0 * h2,
            ],
        ) / (h * h2);
        let a1 = DMatrix::from_row_slice(
            4,
            4,
            &[
                36.0,
                3.0 * h,
                -36.0,
                3.0 * h, //
                3.0 * h,
                4.0 * h2,
                -3.0 * h,
                -h2, //
                -36.0,
                -3.0 * h,
                36.0,
                -3.0 * h, //
                3.0 * h,
                -h2,
                -3.0 * h,
                4.0 * h2,
            ],
        ) / (30.0 * h);
        let a0 = DMatrix::from_row_slice(
            4,
            4,
            &[
                156.0,
                22.0 * h,
                54.0,
                -13.0 * h, //
                22.0 * h,
                4.0 * h2,
                13.0 * h,
                -3.0 * h2, //
                54.0,
                13.0 * h,
                156.0,
                -22.0 * h, //
                -13.0 * h,
                -3.0 * h2,
                -22.0 * h,
                4.0 * h2,
            ],
        ) * (h / 420.0);
        (a2, a1, a0)
    }

    // Goal: Hermite functions interpolate: φ_i(ξ_j) = δ_ij, φ_i'(ξ_j) = 0, ψ_i(ξ_j) = 0,
    // ψ_i'(ξ_j) = δ_ij, and the listed 2nd/3rd derivatives match central differences of the
    // 1st/2nd (step 1e-5; cubic ⇒ no truncation error beyond round-off; tolerance 1e-9).
    #[test]
    fn hermite_interpolation_and_derivatives() {
        for (j, xj) in [(0usize, -1.0), (1, 1.0)] {
            let h = hermite_1d(xj);
            for node in 0..2 {
                let d = if node == j { 1.0 } else { 0.0 };
                assert_relative_eq!(h[2 * node][0], d, epsilon = 1e-15);
                assert_relative_eq!(h[2 * node][1], 0.0, epsilon = 1e-15);
                assert_relative_eq!(h[2 * node + 1][0], 0.0, epsilon = 1e-15);
                assert_relative_eq!(h[2 * node + 1][1], d, epsilon = 1e-15);
            }
        }
        let e = 1e-5;
        for &x in &[-0.6, 0.1, 0.93] {
            let (hp, hm, h0) = (hermite_1d(x + e), hermite_1d(x - e), hermite_1d(x));
            for k in 0..4 {
                for d in 0..3 {
                    let fd = (hp[k][d] - hm[k][d]) / (2.0 * e);
                    assert_relative_eq!(h0[k][d + 1], fd, epsilon = 1e-9);
                }
            }
        }
    }

    // Source: closed-form 1-D Hermite integrals (beam_matrices above) — Bogner, Fox & Schmit
    // (1965), the element stiffness is a sum of Kronecker products of 1-D matrices:
    //   K_IJ = D [A2x(a,c) A0y(b,d) + A0x(a,c) A2y(b,d) + 2(1−ν) A1x(a,c) A1y(b,d)
    //            + ν (Cx(a,c) Cy(d,b) + Cx(c,a) Cy(b,d))],
    // with I ↔ (a,b), J ↔ (c,d) the 1-D indices and C = ∫H''H = E − A1 by parts
    // (E(s1,v1) = 1, E(s0,v0) = −1 the boundary term [H'H]).
    // Goal: the 4×4-Gauss stiffness equals this for a non-square element and ν = 0.3.
    // Tolerance: 1e-13 relative to the largest entry (round-off of both evaluations).
    #[test]
    fn bogner_fox_schmit_stiffness_equals_kronecker_closed_form() {
        let rect = Rect { xc: 0.4, yc: -0.3, hx: 1.7, hy: 0.6 };
        let m = mat(0.3);
        let (d, nu) = (m.flexural_rigidity(), m.poisson);
        let (a2x, a1x, a0x) = beam_matrices(rect.hx);
        let (a2y, a1y, a0y) = beam_matrices(rect.hy);
        let mut e = DMatrix::zeros(4, 4);
        e[(3, 2)] = 1.0;
        e[(1, 0)] = -1.0;
        let cx = &e - &a1x;
        let cy = &e - &a1y;
        let mut kc = DMatrix::zeros(NDOF, NDOF);
        for (i, &(a, b)) in TENSOR.iter().enumerate() {
            for (j, &(c, dd)) in TENSOR.iter().enumerate() {
                kc[(i, j)] = d
                    * (a2x[(a, c)] * a0y[(b, dd)]
                        + a0x[(a, c)] * a2y[(b, dd)]
                        + 2.0 * (1.0 - nu) * a1x[(a, c)] * a1y[(b, dd)]
                        + nu * (cx[(a, c)] * cy[(dd, b)] + cx[(c, a)] * cy[(b, dd)]));
            }
        }
        let k = KirchhoffBfs.stiffness(&rect, &m);
        let err = (&k - &kc).amax();
        assert!(err < 1e-13 * k.amax(), "max |K − K_closed| = {err:e}");
    }

    // Goal: K symmetric PSD with exactly three zero eigenvalues (w = 1, x, y) for aspect ratios
    // 1, 4, 1/10 and ν = 0, 0.3, 0.49. Tolerance: zero when |λ| < 1e-12 λ_max (solver error
    // ~ε‖K‖); λ_4 ≥ ~1e-4 λ_max even at aspect 10 (the eigenvalues scale like 1/h⁴ per direction),
    // asserted as λ_4 > 100 × threshold.
    #[test]
    fn free_element_has_exactly_three_rigid_modes() {
        for &(hx, hy) in &[(1.0, 1.0), (2.0, 0.5), (0.1, 1.0)] {
            for &nu in &[0.0, 0.3, 0.49] {
                let rect = Rect { xc: -0.5, yc: 2.0, hx, hy };
                let k = KirchhoffBfs.stiffness(&rect, &mat(nu));
                assert!((&k - k.transpose()).amax() <= 1e-15 * k.amax());
                let case = format!("hx={hx} hy={hy} nu={nu}");
                super::test_support::assert_three_rigid_modes(&KirchhoffBfs, &rect, &k, 1e-12, &case);
            }
        }
    }

    // Source: closed form ∫H dx = (h/2, h²/12, h/2, −h²/12) of the 1-D Hermite functions;
    // the uniform-pressure load is p × their tensor products:
    // w: pA/4, w_x: ±p hx²hy/24, w_y: ±p hx hy²/24, w_xy: ±p hx²hy²/144 (signs +,−,+,−... by corner).
    // Tolerance 1e-15 relative.
    #[test]
    fn uniform_pressure_closed_form() {
        let rect = Rect { xc: 1.0, yc: 0.0, hx: 0.8, hy: 1.4 };
        let p = -2.5;
        let f = KirchhoffBfs.pressure_load(&rect, p, (-1.0, 1.0), (-1.0, 1.0));
        let i1 = |h: f64| [h / 2.0, h * h / 12.0, h / 2.0, -h * h / 12.0];
        let (ix, iy) = (i1(rect.hx), i1(rect.hy));
        for (i, &(a, b)) in TENSOR.iter().enumerate() {
            assert_relative_eq!(f[i], p * ix[a] * iy[b], max_relative = 1e-14);
        }
        assert_relative_eq!(f[0], p * rect.hx * rect.hy / 4.0, max_relative = 1e-14);
        assert_relative_eq!(f[5], -p * rect.hx * rect.hx * rect.hy / 24.0, max_relative = 1e-14);
    }

    // Goal: edge moment load closed form: on side East (n = +1, θn = w_x) the w_x DOFs of nodes 1
    // and 2 get −m hy/2 and the w_xy DOFs ∓ m hy²/12 (node 1 at η = −1: −m·hy²/12, node 2: +m·hy²/12),
    // i.e. −n m ∫(Hermite) ds; similarly for the other sides. Tolerance 1e-15 relative.
    #[test]
    fn edge_moment_load_closed_form() {
        let rect = Rect { xc: 0.0, yc: 0.0, hx: 0.9, hy: 0.4 };
        let m = 1.3;
        // (side, n, [(node, dof along-side slope?)]: normal-derivative DOF, mixed DOF, side length,
        //  node at the start of the side in the increasing tangential coordinate first)
        let cases = [
            (Side::South, -1.0, 2usize, [0usize, 1], rect.hx),
            (Side::North, 1.0, 2, [3, 2], rect.hx),
            (Side::West, -1.0, 1, [0, 3], rect.hy),
            (Side::East, 1.0, 1, [1, 2], rect.hy),
        ];
        for (side, n, dof_n, nodes, h) in cases {
            let f = KirchhoffBfs.edge_moment_load(&rect, side, m);
            let mut g = DVector::zeros(NDOF);
            g[4 * nodes[0] + dof_n] = -n * m * h / 2.0;
            g[4 * nodes[1] + dof_n] = -n * m * h / 2.0;
            g[4 * nodes[0] + 3] = -n * m * h * h / 12.0;
            g[4 * nodes[1] + 3] = n * m * h * h / 12.0;
            assert!((&f - &g).amax() < 1e-15 * m * h, "{side:?}: {f} vs {g}");
        }
    }

    // Goal: fields() reproduces a cubic deflection exactly, w = c1 x³ + c2 x²y + c3 xy² + c4 y³
    // + quadratic, including its third-derivative shear forces qx = −D(6c1 + 2c3),
    // qy = −D(2c2 + 6c4). Tolerance 1e-11 relative (round-off amplified by (2/h)³ factors).
    #[test]
    fn fields_of_exact_cubic_state() {
        let rect = Rect { xc: 0.3, yc: 0.1, hx: 0.6, hy: 0.9 };
        let m = mat(0.25);
        let (d, nu) = (m.flexural_rigidity(), m.poisson);
        let (c1, c2, c3, c4, a, b, c) = (0.2, -0.1, 0.35, 0.05, 0.4, -0.3, 0.15);
        let w = |x: f64, y: f64| {
            c1 * x * x * x
                + c2 * x * x * y
                + c3 * x * y * y
                + c4 * y * y * y
                + a * x * x
                + b * x * y
                + c * y * y
        };
        let wx = |x: f64, y: f64| 3.0 * c1 * x * x + 2.0 * c2 * x * y + c3 * y * y + 2.0 * a * x + b * y;
        let wy = |x: f64, y: f64| c2 * x * x + 2.0 * c3 * x * y + 3.0 * c4 * y * y + b * x + 2.0 * c * y;
        let wxy = |x: f64, y: f64| 2.0 * c2 * x + 2.0 * c3 * y + b;
        let mut ue = vec![0.0; NDOF];
        for (i, &(xi, eta)) in NODES.iter().enumerate() {
            let (x, y) = rect.to_physical(xi, eta);
            ue[4 * i..4 * i + 4].copy_from_slice(&[w(x, y), wx(x, y), wy(x, y), wxy(x, y)]);
        }
        for &(xi, eta) in &[(0.0, 0.0), (0.7, -0.4), (-1.0, 1.0)] {
            let (x, y) = rect.to_physical(xi, eta);
            let f = KirchhoffBfs.fields(&rect, &m, &ue, xi, eta);
            let wxx = 6.0 * c1 * x + 2.0 * c2 * y + 2.0 * a;
            let wyy = 2.0 * c3 * x + 6.0 * c4 * y + 2.0 * c;
            assert_relative_eq!(f.w, w(x, y), epsilon = 1e-14);
            assert_relative_eq!(f.theta_x, wx(x, y), epsilon = 1e-13);
            assert_relative_eq!(f.theta_y, wy(x, y), epsilon = 1e-13);
            assert_relative_eq!(f.mx, -d * (wxx + nu * wyy), epsilon = 1e-11 * d);
            assert_relative_eq!(f.my, -d * (wyy + nu * wxx), epsilon = 1e-11 * d);
            assert_relative_eq!(f.mxy, -d * (1.0 - nu) * wxy(x, y), epsilon = 1e-11 * d);
            assert_relative_eq!(f.qx.unwrap(), -d * (6.0 * c1 + 2.0 * c3), epsilon = 1e-11 * d);
            assert_relative_eq!(f.qy.unwrap(), -d * (2.0 * c2 + 6.0 * c4), epsilon = 1e-11 * d);
        }
    }

    proptest! {
        #![proptest_config(crate::proptest_config::proptest_config(256))]
        // Goal: random rectangles/materials: K symmetric, rigid modes in its kernel, PSD on random
        // vectors, w_shape reproduces any bicubic (here x³y² + x y³) at random points.
        #[test]
        fn random_element_properties(
            hx in 0.05f64..5.0, hy in 0.05f64..5.0, nu in 0.0f64..0.49,
            xc in -3.0f64..3.0, yc in -3.0f64..3.0, xi in -1.0f64..1.0, eta in -1.0f64..1.0,
            x in proptest::collection::vec(-1.0f64..1.0, NDOF),
        ) {
            let rect = Rect { xc, yc, hx, hy };
            let k = KirchhoffBfs.stiffness(&rect, &mat(nu));
            let kmax = k.amax();
            prop_assert!((&k - k.transpose()).amax() <= 1e-15 * kmax);
            for r in rigid_modes(&rect) {
                prop_assert!((&k * r.clone()).amax() <= 1e-11 * kmax * r.amax());
            }
            let xv = DVector::from_vec(x);
            prop_assert!(xv.dot(&(&k * &xv)) >= -1e-12 * kmax * xv.norm_squared());
            // local coordinates keep the test well conditioned
            let f = |u: f64, v: f64| u.powi(3) * v * v + u * v.powi(3);
            let fx = |u: f64, v: f64| 3.0 * u * u * v * v + v.powi(3);
            let fy = |u: f64, v: f64| 2.0 * u.powi(3) * v + 3.0 * u * v * v;
            let fxy = |u: f64, v: f64| 6.0 * u * u * v + 3.0 * v * v;
            let mut ue = DVector::zeros(NDOF);
            for (i, &(a, b)) in NODES.iter().enumerate() {
                let (u, v) = (0.5 * hx * a, 0.5 * hy * b);
                ue[4 * i] = f(u, v);
                ue[4 * i + 1] = fx(u, v);
                ue[4 * i + 2] = fy(u, v);
                ue[4 * i + 3] = fxy(u, v);
            }
            let n = KirchhoffBfs.w_shape(&rect, xi, eta);
            let (u, v) = (0.5 * hx * xi, 0.5 * hy * eta);
            let scale = (0.5 * hx.max(hy)).powi(5);
            prop_assert!((n.dot(&ue) - f(u, v)).abs() <= 1e-13 * scale.max(1e-300) + 1e-15);
        }
    }
}
