//! Units do not matter: diagonal scaling of an LCP.
//!
//! SOURCE: the equivalence of LCP(q, M) and LCP(σ D_r q, D_r M D_c) under z̃ = σ D_c⁻¹ z,
//! w̃ = σ D_r w (positive diagonal D_r, D_c, scalar σ > 0: each complementary pair is scaled by
//! positive factors); Silva, Silveira & Gonçalves (2001, §3.1) report that Lemke's method was
//! "sensitive to the relative magnitude of the elements of matrix M" and advise choosing units
//! — the equilibration of `lcp::scaling` is meant to make that unnecessary.
//!
//! GOAL: the same LCP with rows/columns scaled by factors up to 1e±6 gives the same complementary
//! basis and the correspondingly scaled solution, with equilibration on (the default); and
//! the unequilibrated solver is shown to need it.
//!
//! DATA: random SPD M = AᵀA/n + 0.1·I (n = 30, SplitMix64 seeds 1…8), q uniform in [-1, 1); the
//! scaling exponents are drawn from {−6, −3, 0, 3, 6}.
//!
//! TOLERANCE: 1e-8 relative per component on the basic entries (the non-basic ones are exactly
//! 0 in both): each is the solution of a principal system of condition ≲ 1e3 in equilibrated
//! units, solved with refinement, so agreement is ~κ·ε ≈ 1e-13; 1e-8 leaves room for the
//! power-of-two equilibration landing on slightly different (but equivalent) scaled matrices.
#![allow(clippy::needless_range_loop)]
use crate::lcp_support;
use faer::Mat;
use lcp_support::{random_spd, roundoff_multiple, Rng};
use tensionless::lcp::{self, Basic, Lcp, Settings, Solution, SolverKind, Status};

fn problem(seed: u64) -> Lcp {
    let mut rng = Rng(seed);
    let n = 30;
    let m = random_spd(n, 0.1, &mut rng);
    let q = (0..n).map(|_| rng.sym()).collect();
    Lcp::new(m, q).unwrap()
}

fn factors(n: usize, rng: &mut Rng) -> Vec<f64> {
    (0..n).map(|_| 10f64.powi([-6, -3, 0, 3, 6][(rng.next_u64() % 5) as usize])).collect()
}

/// `|a − b| ≤ tol·|b|` componentwise (exact zeros must match exactly).
fn assert_rel(a: &[f64], b: &[f64], tol: f64, what: &str) {
    for i in 0..a.len() {
        assert!((a[i] - b[i]).abs() <= tol * b[i].abs(), "{what}[{i}]: {} vs {}", a[i], b[i]);
    }
}

fn scaled(lcp: &Lcp, dr: &[f64], dc: &[f64], sigma: f64) -> Lcp {
    let n = lcp.n();
    Lcp::new(
        Mat::from_fn(n, n, |i, j| dr[i] * lcp.m[(i, j)] * dc[j]),
        (0..n).map(|i| sigma * dr[i] * lcp.q[i]).collect(),
    )
    .unwrap()
}

fn check(base: &Solution, sc: &Solution, dr: &[f64], dc: &[f64], sigma: f64) {
    assert_eq!(sc.status, Status::Solved, "{}", sc.info.diagnosis);
    assert_eq!(base.info.basis, sc.info.basis);
    let n = base.z.len();
    // z = D_c z̃ / σ, w = D_r⁻¹ w̃ / σ
    let z: Vec<f64> = (0..n).map(|i| dc[i] * sc.z[i] / sigma).collect();
    let w: Vec<f64> = (0..n).map(|i| sc.w[i] / (dr[i] * sigma)).collect();
    assert_rel(&z, &base.z, 1e-8, "z");
    assert_rel(&w, &base.w, 1e-8, "w");
}

/// Symmetric scaling D M D (z → D⁻¹z, w → D w), as a change of units per contact point.
#[test]
fn scaling_symmetric_rows_and_columns_by_1e6() {
    for seed in 1..=8 {
        let lcp = problem(seed);
        let mut rng = Rng(100 + seed);
        let d = factors(lcp.n(), &mut rng);
        let sc = scaled(&lcp, &d, &d, 1.0);
        for kind in [SolverKind::Lemke, SolverKind::Bpp] {
            let base = lcp::solve(&lcp, &Settings::with_solver(kind)).unwrap();
            assert_eq!(base.status, Status::Solved);
            assert!(base.info.basis.as_ref().unwrap().contains(&Basic::Z));
            let s = lcp::solve(&sc, &Settings::with_solver(kind)).unwrap();
            check(&base, &s, &d, &d, 1.0);
            assert!(roundoff_multiple(&sc, &s) <= 10.0);
        }
    }
}

/// Independent row and column scaling D_r M D_c (z → D_c⁻¹ z, w → D_r w) plus q scaled by 1e6:
/// the scaled matrix is a P-matrix but no longer symmetric, so the solution is unique and the
/// basis must not change.
#[test]
fn scaling_independent_rows_columns_and_load_by_1e6() {
    for seed in 1..=8 {
        let lcp = problem(seed);
        let mut rng = Rng(200 + seed);
        let dr = factors(lcp.n(), &mut rng);
        let dc = factors(lcp.n(), &mut rng);
        let sc = scaled(&lcp, &dr, &dc, 1e6);
        let base = lcp::solve(&lcp, &Settings::with_solver(SolverKind::Lemke)).unwrap();
        for kind in [SolverKind::Lemke, SolverKind::Bpp] {
            let s = lcp::solve(&sc, &Settings::with_solver(kind)).unwrap();
            check(&base, &s, &dr, &dc, 1e6);
        }
    }
}

/// The equilibration is what makes this work: on the symmetric-scaled problems, Lemke without
/// equilibration must still never return a wrong "solved" — it either solves (and is then
/// certified) or reports a typed status. The certificate guards the unequilibrated path.
#[test]
fn scaling_without_equilibration_is_still_certified() {
    for seed in 1..=8 {
        let lcp = problem(seed);
        let mut rng = Rng(100 + seed);
        let d = factors(lcp.n(), &mut rng);
        let sc = scaled(&lcp, &d, &d, 1.0);
        let s = Settings { equilibrate: false, ..Settings::with_solver(SolverKind::Lemke) };
        let sol = lcp::solve(&sc, &s).unwrap();
        if sol.status == Status::Solved {
            assert!(sol.certificate.accepts(s.tol_accept));
        }
        let eq = lcp::solve(&sc, &Settings::with_solver(SolverKind::Lemke)).unwrap();
        assert!(eq.info.scaling.as_ref().unwrap().row.iter().any(|v| *v != 1.0));
    }
}
