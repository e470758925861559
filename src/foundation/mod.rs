//! Foundation models: the coupling matrix $A$ (eq. 21) and the flexibility matrix $T$ (eq. 22).
//!
//! The contact pressure is interpolated bilinearly on the element vertices,
//! $r_b = H_b\, \mathbf r$ (eq. 19), and the plate deflection by the element's own
//! shape functions, $w = N_w \mathbf u$ (eq. 18). Then
//!
//! $$ A = \sum_e \int_{\Omega_e} H_b^\top N_w \, dS \quad (21), \qquad
//!    T = \sum_e \int_{\Omega_e} H_b^\top D_b H_b \, dS \quad (22), $$
//!
//! so that $A\mathbf u$ is the plate deflection and $T\mathbf r$ the foundation settlement,
//! both weighted by the pressure shape functions, and the discrete gap is
//! $\mathbf g = T\mathbf r - A\mathbf u$ (eq. 24a).
//!
//! The pressure interpolation and hence $A$ are the same for every foundation model; only $T$
//! differs:
//!
//! * [`winkler`]: $D_b = 1/k$ pointwise; consistent $T$ (eq. 22) or its row-sum lumping.
//! * [`half_space`]: the Boussinesq kernel, Galerkin $T$ on a uniform grid;
//!   [`half_space_cells`] on arbitrary (graded, masked) cells; [`half_space_fft`] matrix-free.
//!
//! [`element_pressure`] replaces (19) by one constant pressure per element (Galerkin or
//! collocated at the element centres), for both foundations (`foundation.pressure`).

pub mod element_pressure;
pub mod half_space;
pub mod half_space_cells;
pub mod half_space_fft;
pub mod winkler;

use crate::element::{quadrature, PlateElement, Rect};
use nalgebra::DMatrix;

/// Bilinear vertex shape functions at a reference point (corner order 0..3).
pub fn bilinear(xi: f64, eta: f64) -> [f64; 4] {
    [
        0.25 * (1.0 - xi) * (1.0 - eta),
        0.25 * (1.0 + xi) * (1.0 - eta),
        0.25 * (1.0 + xi) * (1.0 + eta),
        0.25 * (1.0 - xi) * (1.0 + eta),
    ]
}

/// Element coupling matrix $A_e = \int H_b^\top N_w\,dS$ (4 × element DOFs), eq. (21).
pub fn coupling(element: &dyn PlateElement, rect: &Rect) -> DMatrix<f64> {
    let ndof = element.node_ref_coords().len() * element.dofs_per_node();
    let mut a = DMatrix::zeros(4, ndof);
    let jac = 0.25 * rect.hx * rect.hy;
    // bicubic (BFS) or biquadratic (Q8) times bilinear: degree ≤ 4 per direction, so a
    // 4-point Gauss rule (exact to degree 7) integrates it exactly.
    for (xi, eta, wq) in quadrature::gauss_square(4) {
        let h = bilinear(xi, eta);
        let n = element.w_shape(rect, xi, eta);
        for i in 0..4 {
            for j in 0..ndof {
                a[(i, j)] += h[i] * n[j] * wq * jac;
            }
        }
    }
    a
}
