//! A secondary ray: its direction in $z$, a Farkas vector $y \ge 0$ with $M^\top y \le 0$,
//! $q^\top y < 0$ when the ray yields one, and whether the symmetric part of $M$ is PSD (then
//! the ray proves infeasibility: Cottle, Pang & Stone 1992, Thm 4.4.13).

use super::tableau::Tableau;
use crate::lcp::{Lcp, Ray, Scaling, Settings, Var};
use crate::sparse::norm_inf;
use faer::{Mat, Side};

impl Tableau<'_> {
    /// Ray analysis: direction, Farkas vector, PSD test of the symmetric part.
    pub(super) fn ray(&self, lcp: &Lcp, s: &Scaling, entering: Var, st: &Settings) -> Ray {
        let n = self.n;
        let mut dzt = vec![0.0; n];
        if let Var::Z(j) = entering {
            dzt[j] = 1.0;
        }
        for (r, v) in self.basis.iter().enumerate() {
            if let Var::Z(j) = v {
                dzt[*j] = -self.c[r];
            }
        }
        let mut dz: Vec<f64> = dzt.iter().zip(&s.col).map(|(v, c)| v * c).collect();
        let nz = norm_inf(&dz);
        if nz > 0.0 {
            dz.iter_mut().for_each(|v| *v /= nz);
        }
        let farkas = (nz > 0.0).then(|| farkas(lcp, &dz, st.tol_accept)).flatten();
        let m_psd = Some(symmetric_part_psd(lcp, s));
        Ray { entering, direction_z: dz, farkas, m_psd }
    }
}

/// `y = max(dz, 0)` if it satisfies `Mᵀy ≤ tol·‖M‖₁‖y‖∞` and `qᵀy < −√tol·‖q‖∞‖y‖₁`: then no
/// `z ≥ 0` has `Mz + q ≥ 0`, since `yᵀ(Mz + q) = (Mᵀy)ᵀz + qᵀy < 0` (up to the tolerance).
fn farkas(lcp: &Lcp, dz: &[f64], tol: f64) -> Option<Vec<f64>> {
    let n = lcp.n();
    let y: Vec<f64> = dz.iter().map(|v| v.max(0.0)).collect();
    let ny = norm_inf(&y);
    let y1: f64 = y.iter().sum();
    if ny == 0.0 {
        return None;
    }
    let norm1 = (0..n).map(|j| (0..n).map(|i| lcp.m[(i, j)].abs()).sum::<f64>()).fold(0.0, f64::max);
    for j in 0..n {
        let mty: f64 = (0..n).map(|i| lcp.m[(i, j)] * y[i]).sum();
        if mty > tol * norm1 * ny {
            return None;
        }
    }
    let qty: f64 = lcp.q.iter().zip(&y).map(|(a, b)| a * b).sum();
    (qty < -tol.sqrt() * norm_inf(&lcp.q) * y1).then_some(y)
}

/// Is the symmetric part of `M` positive semidefinite? Tested on `D (M + Mᵀ)/2 D` with
/// `D = (D_r D_c)^{1/2}` (a congruence, so the answer is that of `M`, and well scaled): smallest
/// eigenvalue `≥ −10·n·ε·max|λ|`.
fn symmetric_part_psd(lcp: &Lcp, s: &Scaling) -> bool {
    let n = lcp.n();
    let d: Vec<f64> = (0..n).map(|i| (s.row[i] * s.col[i]).sqrt()).collect();
    let sym = Mat::from_fn(n, n, |i, j| 0.5 * d[i] * (lcp.m[(i, j)] + lcp.m[(j, i)]) * d[j]);
    match sym.self_adjoint_eigenvalues(Side::Lower) {
        Ok(ev) => {
            let big = ev.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
            let tol = 10.0 * n as f64 * f64::EPSILON * big;
            ev.iter().all(|v| *v >= -tol)
        }
        Err(_) => false,
    }
}

pub(super) fn ray_diagnosis(ray: &Ray, pivots: usize, z0: f64) -> String {
    let head = format!(
        "secondary ray after {pivots} pivots: the entering variable {} is unblocked (z0 = {z0:.3e} \
         still basic)",
        ray.entering
    );
    if ray.farkas.is_some() {
        format!(
            "{head}. The ray gives y ≥ 0 with Mᵀy ≤ 0 and qᵀy < 0 (verified): a Farkas certificate \
             that Mz + q ≥ 0, z ≥ 0 has no solution, so the LCP is infeasible"
        )
    } else if ray.m_psd == Some(true) {
        format!(
            "{head}. M is positive semidefinite, hence copositive-plus, so by Lemke's theorem \
             (Cottle–Pang–Stone 1992, Thm 4.4.13) the ray proves the LCP infeasible (the Farkas \
             vector from the ray did not verify numerically)"
        )
    } else {
        format!(
            "{head}. M is not positive semidefinite and no Farkas certificate was found: outside \
             the classes Lemke's method processes (copositive-plus, P, …) a ray does not prove \
             that the LCP has no solution"
        )
    }
}
