//! Principal bending moments of the moment tensor $\begin{pmatrix} m_x & m_{xy} \\ m_{xy} & m_y \end{pmatrix}$
//! (the moments of the paper's eq. 4 for Kirchhoff, eq. 9 for Mindlin, sagging positive):
//!
//! $$ m_{1,2} = \frac{m_x + m_y}{2} \pm \sqrt{\Big(\frac{m_x - m_y}{2}\Big)^2 + m_{xy}^2}, \qquad m_1 \ge m_2, $$
//!
//! the eigenvalues of the tensor: the largest and smallest normal moment over all directions
//! in the plane at the point. A non-finite input gives non-finite moments.

use crate::result::VertexGrid;

/// `(m1, m2)`, `m1 ≥ m2`, of one point.
pub fn principal_moments(mx: f64, my: f64, mxy: f64) -> (f64, f64) {
    let mean = 0.5 * (mx + my);
    let radius = (0.5 * (mx - my)).hypot(mxy);
    (mean + radius, mean - radius)
}

/// `(m1, m2)` at every vertex of the grid (empty when the moment fields are).
pub fn principal_fields(g: &VertexGrid) -> (Vec<f64>, Vec<f64>) {
    g.mx.iter().zip(&g.my).zip(&g.mxy).map(|((&a, &b), &c)| principal_moments(a, b, c)).unzip()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigenvalues_of_the_moment_tensor() {
        // round-off ladder: a handful of flops on O(1) values, 4 ε
        let tol = 4.0 * f64::EPSILON;
        assert_eq!(principal_moments(2.0, -1.0, 0.0), (2.0, -1.0));
        let (m1, m2) = principal_moments(1.0, 1.0, 0.5);
        assert!((m1 - 1.5).abs() < tol && (m2 - 0.5).abs() < tol);
        // invariants: trace and determinant
        let (mx, my, mxy) = (0.3, -0.7, 0.45);
        let (m1, m2) = principal_moments(mx, my, mxy);
        assert!((m1 + m2 - (mx + my)).abs() < tol);
        assert!((m1 * m2 - (mx * my - mxy * mxy)).abs() < tol);
        assert!(m1 >= m2);
    }
}
