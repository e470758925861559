//! Does the tensionless problem have a solution? The exact test, before any LCP is built.
//!
//! For a plate whose supports leave rigid-body modes $\Phi$ free ($m$ columns, $K\Phi = 0$),
//! eq. (23) is solvable for $\mathbf u$ only if the reactions balance the load along every
//! rigid mode: $\Phi^\top A^\top\mathbf r = \Phi^\top R$. With $\mathbf r \ge 0$ this asks that the
//! load's resultant $\mathbf b = \Phi^\top R$ lie in the cone spanned by the resultants
//! $\mathbf g_i = (A\Phi)_{i\cdot}^\top$ of the individual nodal pressures:
//!
//! $$ \exists\,\mathbf r \ge 0:\ G^\top\mathbf r = \mathbf b,\qquad G = A\Phi . $$
//!
//! The LCPs of formulations 1–3 are monotone (positive semi-definite, with the rigid-mode
//! border of formulation 2 skew), so for them feasibility implies solvability: this test is
//! the whole existence question. For a free plate ($\Phi$ = translation and the two
//! rotations) it says that the load's centre of pressure must lie in the convex hull of the
//! centroids $\int H_i\,\mathbf x / \!\int H_i$ of the nodal pressure shape functions — a polygon
//! $h/3$ inside the free edges for the vertex-bilinear pressure. A point load closer than that to
//! a free edge has no solution on that mesh (docs/robustness.md, "ill-posed scenes").
//!
//! The test is a nonnegative least-squares problem $\min_{\mathbf r\ge0}\lVert G^\top\mathbf r - \mathbf b\rVert$
//! of $m \le 3$ rows (Lawson–Hanson active set: at most a few passive columns), on unit-scaled
//! columns so that it does not depend on the units. Then a secondary ray of Lemke on a problem
//! that passed it is a numerical failure, not a proof, and the engine hands over to another
//! solver or formulation instead of declaring the scene unsolvable.

use crate::assembly::System;
use crate::model::Model;
use crate::sparse::dot;

/// Relative distance of the load's resultant from the cone above which the scene is refused
/// (unit-scaled resultants; far above the NNLS round-off, ~ n_c ε).
pub const OUTSIDE_TOLERANCE: f64 = 1e-9;

/// The result of the test.
#[derive(Debug, Clone, PartialEq)]
pub struct Existence {
    /// ‖Gᵀ r − b‖ / ‖b‖ at the best r ≥ 0 (0 when b is in the cone)
    pub distance: f64,
    /// the load's centre of pressure (x̄, ȳ) when the modes are the free plate's three
    pub centre: Option<[f64; 2]>,
}

impl Existence {
    /// Whether a compressive reaction can balance the loads.
    pub fn solvable(&self) -> bool {
        self.distance <= OUTSIDE_TOLERANCE
    }
}

/// Run the test for a model with rigid modes (trivially solvable without).
#[allow(non_snake_case)]
pub fn check(model: &Model, sys: &System) -> Existence {
    let m = model.rigid_modes.len();
    if m == 0 {
        return Existence { distance: 0.0, centre: None };
    }
    let G: Vec<Vec<f64>> = model.rigid_modes.iter().map(|phi| sys.A.mul_vec(phi)).collect();
    let b: Vec<f64> =
        model.rigid_modes.iter().map(|phi| phi.iter().zip(&sys.R).map(|(a, r)| a * r).sum()).collect();
    let nc = sys.T.nrows;
    // Whiten by the Gram matrix of the nodal resultants, W = (G^T G)^{-1/2}: the test then does
    // not depend on the basis of the rigid modes (which the units of the rotation DOFs change).
    let gram = nalgebra::DMatrix::<f64>::from_fn(m, m, |p, q| (0..nc).map(|i| G[p][i] * G[q][i]).sum());
    let eig = gram.symmetric_eigen();
    let lmax = eig.eigenvalues.iter().fold(0.0_f64, |a, &l| a.max(l));
    let mut w = nalgebra::DMatrix::<f64>::zeros(m, m);
    for k in 0..m {
        let l = eig.eigenvalues[k];
        if l > 1e-14 * lmax {
            let v = eig.eigenvectors.column(k);
            w += (v * v.transpose()) / l.sqrt();
        }
    }
    let whiten = |c: &[f64]| -> Vec<f64> { (0..m).map(|p| (0..m).map(|q| w[(p, q)] * c[q]).sum()).collect() };
    let b = whiten(&b);
    // unit columns (each node's resultant) and unit b
    let cols: Vec<Vec<f64>> = (0..nc)
        .filter_map(|i| {
            let c: Vec<f64> = whiten(&(0..m).map(|k| G[k][i]).collect::<Vec<_>>());
            let n = c.iter().map(|v| v * v).sum::<f64>().sqrt();
            (n > 0.0).then(|| c.iter().map(|v| v / n).collect())
        })
        .collect();
    let bn = b.iter().map(|v| v * v).sum::<f64>().sqrt();
    let centre = (m == 3 && model.mirror.copies() == 1.0).then(|| {
        // Φ = orthonormalized (1, x/L, y/L): recover the centre from the unnormalized motions
        let work = |c: [f64; 3]| dot(&model.rigid_motion_split(c).0, &sys.R);
        let p = work([1.0, 0.0, 0.0]);
        [work([0.0, 1.0, 0.0]) / p, work([0.0, 0.0, 1.0]) / p]
    });
    if bn == 0.0 {
        return Existence { distance: 0.0, centre };
    }
    let bu: Vec<f64> = b.iter().map(|v| v / bn).collect();
    Existence { distance: nnls_distance(&cols, &bu), centre }
}

/// Lawson–Hanson NNLS for min ‖Σ cᵢ xᵢ − b‖, x ≥ 0, with few rows; returns the residual norm.
fn nnls_distance(cols: &[Vec<f64>], b: &[f64]) -> f64 {
    let m = b.len();
    let n = cols.len();
    let mut x = vec![0.0; n];
    let mut passive: Vec<usize> = Vec::new();
    let resid = |x: &[f64]| -> Vec<f64> {
        let mut r = b.to_vec();
        for (j, c) in cols.iter().enumerate() {
            if x[j] != 0.0 {
                for k in 0..m {
                    r[k] -= c[k] * x[j];
                }
            }
        }
        r
    };
    let tol = 1e-13;
    for _outer in 0..(3 * n + 10) {
        let r = resid(&x);
        // most positive gradient among the active (zero) variables
        let best = (0..n)
            .filter(|j| !passive.contains(j))
            .map(|j| (j, cols[j].iter().zip(&r).map(|(c, r)| c * r).sum::<f64>()))
            .fold(None, |acc: Option<(usize, f64)>, (j, w)| match acc {
                Some((_, bw)) if bw >= w => acc,
                _ => Some((j, w)),
            });
        match best {
            Some((j, w)) if w > tol => passive.push(j),
            _ => break,
        }
        // inner loop: least squares on the passive set, back off to keep x ≥ 0
        loop {
            let z = least_squares(cols, &passive, b);
            if z.iter().all(|&v| v > 0.0) {
                for (k, &j) in passive.iter().enumerate() {
                    x[j] = z[k];
                }
                break;
            }
            let mut alpha = f64::INFINITY;
            for (k, &j) in passive.iter().enumerate() {
                if z[k] <= 0.0 {
                    alpha = alpha.min(x[j] / (x[j] - z[k]));
                }
            }
            for (k, &j) in passive.iter().enumerate() {
                x[j] += alpha * (z[k] - x[j]);
            }
            passive.retain(|&j| x[j] > 1e-15);
            for j in 0..n {
                if !passive.contains(&j) {
                    x[j] = 0.0;
                }
            }
            if passive.is_empty() {
                break;
            }
        }
    }
    resid(&x).iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// Least-squares coefficients of b on the columns `set` (normal equations by SVD: tiny sizes).
fn least_squares(cols: &[Vec<f64>], set: &[usize], b: &[f64]) -> Vec<f64> {
    let m = b.len();
    let a = nalgebra::DMatrix::<f64>::from_fn(m, set.len(), |i, k| cols[set[k]][i]);
    let bv = nalgebra::DVector::<f64>::from_column_slice(b);
    let svd = a.svd(true, true);
    match svd.solve(&bv, 1e-12) {
        Ok(z) => z.iter().copied().collect(),
        Err(_) => vec![0.0; set.len()],
    }
}

#[cfg(test)]
mod tests {
    use super::nnls_distance;

    #[test]
    fn nnls_inside_and_outside_a_triangle() {
        // homogeneous coordinates (1, x, y) of the triangle (0,0), (1,0), (0,1)
        let cols = vec![vec![1.0, 0.0, 0.0], vec![1.0, 1.0, 0.0], vec![1.0, 0.0, 1.0]];
        let unit = |v: [f64; 3]| {
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            vec![v[0] / n, v[1] / n, v[2] / n]
        };
        assert!(nnls_distance(&cols, &unit([1.0, 0.25, 0.25])) < 1e-14);
        assert!(nnls_distance(&cols, &unit([1.0, 0.9, 0.9])) > 1e-2);
        assert!(nnls_distance(&cols, &unit([1.0, -0.01, 0.5])) > 1e-3);
    }

    #[test]
    fn nnls_near_the_end_of_a_segment() {
        // 2-D cone of (1, x_i), x_i from −0.5 + h/3 to 0.5 − h/3: b = (1, 0.5 − 0.34 h) is inside
        let h = 1.0 / 12.0;
        let unit = |v: [f64; 2]| {
            let n = (v[0] * v[0] + v[1] * v[1]).sqrt();
            vec![v[0] / n, v[1] / n]
        };
        let cols: Vec<Vec<f64>> = (0..=12)
            .map(|i| {
                let x = (-0.5 + i as f64 * h).clamp(-0.5 + h / 3.0, 0.5 - h / 3.0);
                unit([1.0, x])
            })
            .collect();
        let d_in = nnls_distance(&cols, &unit([1.0, 0.5 - 0.34 * h]));
        let d_out = nnls_distance(&cols, &unit([1.0, 0.5 - 0.32 * h]));
        assert!(d_in < 1e-14, "{d_in:e}");
        assert!(d_out > 1e-6, "{d_out:e}");
    }
}
