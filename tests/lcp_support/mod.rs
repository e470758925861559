//! Shared helpers of the `lcp_*` test binaries: a tiny deterministic generator, random matrix
//! families, and the round-off acceptance check the tests state their tolerances against.
#![allow(dead_code)]

use faer::Mat;
use tensionless::lcp::{Basic, Lcp, Solution};

/// SplitMix64 (Steele, Lea & Flood 2014): the fuzzer's generator, shared.
pub use tensionless::fuzz::gen::Rng;

/// `M = AᵀA / n + shift·I` with `A` uniform in [-1, 1): SPD for `shift > 0`.
pub fn random_spd(n: usize, shift: f64, rng: &mut Rng) -> Mat<f64> {
    let a = Mat::from_fn(n, n, |_, _| rng.sym());
    let mut m = a.transpose() * &a;
    for i in 0..n {
        for j in 0..n {
            m[(i, j)] /= n as f64;
        }
        m[(i, i)] += shift;
    }
    m
}

/// `‖M‖∞` (maximum absolute row sum).
pub fn norm_inf(m: &Mat<f64>) -> f64 {
    (0..m.nrows()).map(|i| (0..m.ncols()).map(|j| m[(i, j)].abs()).sum::<f64>()).fold(0.0, f64::max)
}

/// `κ∞(M_αα)` of the `z`-basic block of `sol`'s final basis (1 for an empty block, ∞ when the
/// result has no basis).
pub fn basis_condition(lcp: &Lcp, sol: &Solution) -> f64 {
    use faer::linalg::solvers::DenseSolveCore;
    let Some(basis) = &sol.info.basis else {
        return f64::INFINITY;
    };
    let alpha: Vec<usize> = (0..lcp.n()).filter(|&i| basis[i] == Basic::Z).collect();
    if alpha.is_empty() {
        return 1.0;
    }
    let k = alpha.len();
    let a = Mat::from_fn(k, k, |r, c| lcp.m[(alpha[r], alpha[c])]);
    let inv = a.partial_piv_lu().inverse();
    norm_inf(&a) * norm_inf(&inv)
}

/// The round-off check of a `Solved` result from a complementary basis, recomputed here from
/// `z`, `w` and the data (independently of the library's certificate), as a multiple of
/// `n·ε`:
/// * backward quantities — `‖w − (q + Mz)‖∞ / s_w` and the pair test
///   `maxᵢ min(|zᵢ|/s_z, |wᵢ|/s_w)` — against `n·ε`;
/// * forward quantities — the negative parts `(−min z)⁺/s_z`, `(−min w)⁺/s_w`, which on a
///   degenerate basic variable (true value 0) are the forward error of the principal solve —
///   against `n·ε·κ∞(M_αα)`,
///
/// with `s_z = max(‖z‖∞, ‖q‖∞/‖M‖∞)` and `s_w = ‖q‖∞ + ‖M‖∞‖z‖∞`. Returns the larger multiple
/// (tests assert `≤ 10`).
pub fn roundoff_multiple(lcp: &Lcp, sol: &Solution) -> f64 {
    let n = lcp.n();
    if n == 0 {
        return 0.0;
    }
    let inf = |v: &[f64]| v.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    let nm = norm_inf(&lcp.m);
    let nz = inf(&sol.z);
    let nq = inf(&lcp.q);
    let sz = if nm > 0.0 { nz.max(nq / nm) } else { nz };
    let sw = nq + nm * nz;
    let (sz, sw) = (if sz > 0.0 { sz } else { 1.0 }, if sw > 0.0 { sw } else { 1.0 });
    let unit = n as f64 * f64::EPSILON;
    let wz = lcp.w_of(&sol.z);
    let mut backward = 0.0_f64;
    for i in 0..n {
        backward = backward.max((sol.w[i] - wz[i]).abs() / sw);
        backward = backward.max((sol.z[i].abs() / sz).min(sol.w[i].abs() / sw));
    }
    let minz = sol.z.iter().fold(0.0_f64, |a, v| a.min(*v));
    let minw = sol.w.iter().fold(0.0_f64, |a, v| a.min(*v));
    let forward = (-minz / sz).max(-minw / sw);
    let kappa = basis_condition(lcp, sol);
    (backward / unit).max(if forward > 0.0 { forward / (unit * kappa) } else { 0.0 })
}
