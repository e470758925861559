//! Property tests on random LCPs (proptest, 64 cases per property).
//!
//! DETERMINISM: the spec check draws the same cases on every run (a fixed seed,
//! tests/common/proptest_config.rs), so a red CI run is a regression, not a new draw; `PROPTEST_RNG_SEED=N PROPTEST_CASES=M cargo
//! test --release --test lcp properties` explores other draws (done for 60 × 64 fresh seeds
//! per property on 2026-12-18 with no failure after the clarabel scaling fix). Failures found so
//! far are replayed first from `properties.proptest-regressions`.
//!
//! SOURCES of the guarantees checked: Cottle, Pang & Stone (1992), *The Linear Complementarity
//! Problem*: Thm 3.3.7 (P-matrix ⇔ unique solution for every q), Thm 4.4.13 (copositive-plus M:
//! Lemke ends in a solution or in a secondary ray that proves infeasibility), §4.9
//! (lexicographic degeneracy resolution); symmetric PSD M: the QP min ½zᵀMz + qᵀz, z ≥ 0 has the
//! LCP as its KKT system, and w = Mz + q is the same at every solution.
//!
//! FAMILIES (entries of A, q uniform in [-1, 1)):
//! * SPD: M = AᵀA + 0.05 I;
//! * PSD rank-deficient: M = BᵀB, B of size ⌈n/2⌉ × n (random q: feasible or not; and q built
//!   from a chosen solution, always feasible);
//! * P-matrices, non-symmetric: strictly row-diagonally-dominant with positive diagonal, and unit
//!   upper triangular (all principal minors 1);
//! * degenerate: integer diagonally dominant M and an integer solution (z*, w*) in which some
//!   pairs are *both* zero, q = w* − M z* (integers, so ratio ties are exact).
//!
//! TOLERANCES (the ladder):
//! * round-off — every `Solved` result (`roundoff_multiple ≤ 10`, recomputed in the test from
//!   z, w and the data): the backward quantities ‖w − (q + Mz)‖∞/s_w and the pair test
//!   maxᵢ min(|zᵢ|/s_z, |wᵢ|/s_w) within 10·n·ε, what a backward-stable principal solve with
//!   one refinement step delivers; the negative parts of z and w (nonzero only on degenerate
//!   basic variables, whose true value is 0, so they are forward errors) within
//!   10·n·ε·κ∞(M_αα) of their scales (s_z = max(‖z‖∞, ‖q‖∞/‖M‖∞), s_w = ‖q‖∞ + ‖M‖∞‖z‖∞);
//! * exact algebra — degenerate instances have integer solutions; z and w must match them to
//!   `1e-12·max(1, ‖z*‖∞, ‖w*‖∞)` (M is diagonally dominant, condition number ≤ ~10);
//! * solver tolerance — Lemke vs clarabel: z within `1e-6·s_z`, w within `1e-6·s_w`, with
//!   s_z = max(‖z‖∞, ‖q‖∞/‖M‖∞), s_w = max(‖q‖∞, ‖M‖∞ s_z): clarabel is run at 1e-12 gap and
//!   feasibility tolerances, and an interior point converges to a strictly complementary
//!   solution only to about the square root of those;
//! * combinatorial — on non-degenerate instances (continuous random data) the complementary
//!   basis of Lemke, BPP and enumeration must be identical.
#![allow(clippy::needless_range_loop)]
use crate::lcp_support;
use faer::Mat;
use lcp_support::{norm_inf, roundoff_multiple};
use proptest::collection::vec;
use proptest::prelude::*;
use tensionless::lcp::{self, enumerate, Basic, Lcp, Settings, Solution, SolverKind, Status};

fn solve(lcp: &Lcp, kind: SolverKind) -> Solution {
    lcp::solve(lcp, &Settings::with_solver(kind)).unwrap()
}

/// `(n, A entries (n²), q entries (n))`.
fn data(nmin: usize, nmax: usize) -> impl Strategy<Value = (usize, Vec<f64>, Vec<f64>)> {
    (nmin..=nmax).prop_flat_map(|n| (Just(n), vec(-1.0f64..1.0, n * n), vec(-1.0f64..1.0, n)))
}

fn spd(n: usize, a: &[f64]) -> Mat<f64> {
    let a = Mat::from_fn(n, n, |i, j| a[i * n + j]);
    let mut m = a.transpose() * &a;
    for i in 0..n {
        m[(i, i)] += 0.05;
    }
    m
}

fn psd_rank_deficient(n: usize, a: &[f64]) -> Mat<f64> {
    let k = n.div_ceil(2);
    let b = Mat::from_fn(k, n, |i, j| a[i * n + j]);
    b.transpose() * &b
}

fn diag_dominant(n: usize, a: &[f64]) -> Mat<f64> {
    let mut m = Mat::from_fn(n, n, |i, j| a[i * n + j]);
    for i in 0..n {
        let off: f64 = (0..n).filter(|&j| j != i).map(|j| m[(i, j)].abs()).sum();
        m[(i, i)] = off + 0.1 + m[(i, i)].abs();
    }
    m
}

fn unit_triangular(n: usize, a: &[f64]) -> Mat<f64> {
    Mat::from_fn(n, n, |i, j| match j.cmp(&i) {
        std::cmp::Ordering::Equal => 1.0,
        std::cmp::Ordering::Greater => 2.0 * a[i * n + j],
        std::cmp::Ordering::Less => 0.0,
    })
}

fn inf(v: &[f64]) -> f64 {
    v.iter().fold(0.0_f64, |a, x| a.max(x.abs()))
}

fn assert_roundoff(lcp: &Lcp, sol: &Solution) -> Result<(), TestCaseError> {
    prop_assert_eq!(sol.status, Status::Solved, "{}", sol.info.diagnosis);
    let r = roundoff_multiple(lcp, sol);
    prop_assert!(
        r <= 10.0,
        "backward error {} × n·ε·scale: {:?} {:?} {}",
        r,
        sol.certificate,
        sol.info.min_pivot,
        sol.info.diagnosis
    );
    Ok(())
}

/// z and w of two results agree to `tol` relative (scales in the module docs).
/// (Skipped for q = 0, whose answer z = 0 offers no scale.)
fn assert_close(lcp: &Lcp, a: &Solution, b: &Solution, tol: f64) -> Result<(), TestCaseError> {
    if inf(&lcp.q) == 0.0 {
        return Ok(());
    }
    let nm = norm_inf(&lcp.m);
    let sz = inf(&a.z).max(inf(&lcp.q) / nm);
    let sw = inf(&lcp.q).max(nm * sz);
    for i in 0..lcp.n() {
        prop_assert!(
            (a.z[i] - b.z[i]).abs() <= tol * sz,
            "z[{}]: {} vs {} ({} {} / {} {})",
            i,
            a.z[i],
            b.z[i],
            a.status,
            a.info.diagnosis,
            b.status,
            b.info.diagnosis
        );
        prop_assert!((a.w[i] - b.w[i]).abs() <= tol * sw, "w[{}]: {} vs {}", i, a.w[i], b.w[i]);
    }
    Ok(())
}

/// A (non-symmetric) P-matrix LCP: unique solution, so Lemke and BPP are certified to round-off,
/// end in the same basis, and (n ≤ 8) in enumeration's.
fn check_p_matrix(lcp: &Lcp) -> Result<(), TestCaseError> {
    let lem = solve(lcp, SolverKind::Lemke);
    assert_roundoff(lcp, &lem)?;
    let bpp = solve(lcp, SolverKind::Bpp);
    assert_roundoff(lcp, &bpp)?;
    prop_assert_eq!(&lem.info.basis, &bpp.info.basis);
    if lcp.n() <= 8 {
        assert_same_basis_as_enumeration(lcp, &lem)?;
    }
    Ok(())
}

/// Lemke's basis equals enumeration's unique solution's basis (n ≤ 12, non-degenerate data).
fn assert_same_basis_as_enumeration(lcp: &Lcp, sol: &Solution) -> Result<(), TestCaseError> {
    let e = enumerate::enumerate(lcp, 1e-9).unwrap();
    prop_assert_eq!(e.solutions.len(), 1);
    prop_assert_eq!(sol.info.basis.as_ref().unwrap(), &e.solutions[0].basis);
    Ok(())
}

proptest! {
    #![proptest_config(crate::proptest_config::proptest_config(64))]

    /// SPD: Lemke, BPP, clarabel and enumeration agree.
    #[test]
    fn random_spd_lemke_bpp_clarabel_enumeration_agree((n, a, q) in data(1, 10)) {
        let lcp = Lcp::new(spd(n, &a), q).unwrap();
        let lem = solve(&lcp, SolverKind::Lemke);
        assert_roundoff(&lcp, &lem)?;
        let bpp = solve(&lcp, SolverKind::Bpp);
        assert_roundoff(&lcp, &bpp)?;
        prop_assert_eq!(&lem.info.basis, &bpp.info.basis);
        let qp = solve(&lcp, SolverKind::Clarabel);
        // clarabel at 1e-12 occasionally misses our 1e-9 acceptance (seen: 2e-8): Inaccurate
        prop_assert!(matches!(qp.status, Status::Solved | Status::Inaccurate), "{}", qp.info.diagnosis);
        assert_close(&lcp, &lem, &qp, 1e-6)?;
        if n <= 8 {
            assert_same_basis_as_enumeration(&lcp, &lem)?;
        }
    }

    /// SPD with a random covering vector d > 0: still solved, same basis as with d = e
    /// (the solution is unique).
    #[test]
    fn random_spd_random_covering_vector((n, a, q) in data(1, 10), d in vec(0.01f64..10.0, 10)) {
        let lcp = Lcp::new(spd(n, &a), q).unwrap();
        let s = Settings { covering: Some(d[..n].to_vec()), ..Settings::with_solver(SolverKind::Lemke) };
        let sol = lcp::solve(&lcp, &s).unwrap();
        assert_roundoff(&lcp, &sol)?;
        let ref_ = solve(&lcp, SolverKind::Lemke);
        prop_assert_eq!(&sol.info.basis, &ref_.info.basis);
    }

    /// PSD, rank-deficient, random q: Lemke solves or ends in a ray that (M being PSD, hence
    /// copositive-plus) proves infeasibility; enumeration agrees on solvability; where solved,
    /// w agrees with clarabel's (w is unique for symmetric PSD M).
    #[test]
    fn random_psd_rank_deficient_solution_or_proof_of_infeasibility((n, a, q) in data(2, 10)) {
        let lcp = Lcp::new(psd_rank_deficient(n, &a), q).unwrap();
        let lem = solve(&lcp, SolverKind::Lemke);
        match lem.status {
            Status::Solved => {
                assert_roundoff(&lcp, &lem)?;
                let qp = solve(&lcp, SolverKind::Clarabel);
                if qp.status == Status::Solved && inf(&lcp.q) > 0.0 {
                    let nm = norm_inf(&lcp.m);
                    let sw = inf(&lcp.q).max(nm * inf(&lem.z));
                    for i in 0..n {
                        prop_assert!((lem.w[i] - qp.w[i]).abs() <= 1e-6 * sw, "w {:?} vs {:?}, z {:?} vs {:?} {}", lem.w, qp.w, lem.z, qp.z, qp.info.diagnosis);
                    }
                }
            }
            Status::RayTermination => {
                let ray = lem.info.ray.as_ref().unwrap();
                prop_assert_eq!(ray.m_psd, Some(true));
                if n <= 8 {
                    let e = enumerate::enumerate(&lcp, 1e-9).unwrap();
                    prop_assert!(e.solutions.is_empty(), "ray but enumeration solved: M={:?} q={:?} enum={:?} lemke={}", lcp.m, lcp.q, e.solutions, lem.info.diagnosis);
                }
            }
            other => prop_assert!(false, "unexpected status {:?}: {}", other, lem.info.diagnosis),
        }
    }

    /// PSD, rank-deficient, q built from a chosen solution (feasible): Lemke must solve
    /// (CPS Thm 4.4.13), and w equals the constructed w* (unique for symmetric PSD M).
    #[test]
    fn random_psd_rank_deficient_feasible_is_solved(
        (n, a, _q) in data(2, 10),
        pattern in vec(0u8..3, 10),
        vals in vec(0.1f64..2.0, 10),
    ) {
        let m = psd_rank_deficient(n, &a);
        let z: Vec<f64> = (0..n).map(|i| if pattern[i] == 0 { vals[i] } else { 0.0 }).collect();
        let mz: Vec<f64> = (0..n).map(|i| (0..n).map(|j| m[(i, j)] * z[j]).sum()).collect();
        let w: Vec<f64> = (0..n).map(|i| if pattern[i] == 1 { vals[i] } else { 0.0 }).collect();
        let q: Vec<f64> = (0..n).map(|i| w[i] - mz[i]).collect();
        let lcp = Lcp::new(m, q).unwrap();
        let lem = solve(&lcp, SolverKind::Lemke);
        assert_roundoff(&lcp, &lem)?;
        let sw = inf(&lcp.q).max(norm_inf(&lcp.m) * inf(&z)).max(inf(&w));
        for i in 0..n {
            prop_assert!((lem.w[i] - w[i]).abs() <= 1e-9 * sw, "w[{}] {} vs {}", i, lem.w[i], w[i]);
        }
    }

    /// Non-symmetric P-matrices (diagonally dominant): unique solution; Lemke, BPP and
    /// enumeration find the same basis.
    #[test]
    fn random_p_matrix_diagonally_dominant((n, a, q) in data(1, 10)) {
        check_p_matrix(&Lcp::new(diag_dominant(n, &a), q).unwrap())?;
    }

    /// Non-symmetric P-matrices (unit upper triangular with entries up to ±2: far from
    /// diagonally dominant): as above.
    #[test]
    fn random_p_matrix_unit_triangular((n, a, q) in data(1, 10)) {
        check_p_matrix(&Lcp::new(unit_triangular(n, &a), q).unwrap())?;
    }

    /// Degenerate: integer P-matrix, integer solution with doubly-zero pairs, exact ratio ties.
    /// Lemke (lexicographic), BPP and enumeration all return (z*, w*).
    #[test]
    fn random_degenerate_integer_p_matrix(
        n in 2usize..=8,
        off in vec(-2i32..=2, 64),
        pattern in vec(0u8..3, 8),
        vals in vec(1i32..=3, 8),
    ) {
        let mut m = Mat::from_fn(n, n, |i, j| off[i * 8 + j] as f64);
        for i in 0..n {
            let s: f64 = (0..n).filter(|&j| j != i).map(|j| m[(i, j)].abs()).sum();
            m[(i, i)] = s + 1.0;
        }
        // pattern: 0 → z_i > 0, 1 → w_i > 0, 2 → both zero (degenerate)
        let z: Vec<f64> = (0..n).map(|i| if pattern[i] == 0 { vals[i] as f64 } else { 0.0 }).collect();
        let w: Vec<f64> = (0..n).map(|i| if pattern[i] == 1 { vals[i] as f64 } else { 0.0 }).collect();
        let q: Vec<f64> = (0..n).map(|i| w[i] - (0..n).map(|j| m[(i, j)] * z[j]).sum::<f64>()).collect();
        let lcp = Lcp::new(m, q).unwrap();
        let scale = 1.0_f64.max(inf(&z)).max(inf(&w));
        for kind in [SolverKind::Lemke, SolverKind::Bpp, SolverKind::Enumerate] {
            let sol = solve(&lcp, kind);
            assert_roundoff(&lcp, &sol)?;
            for i in 0..n {
                prop_assert!((sol.z[i] - z[i]).abs() <= 1e-12 * scale, "{}: z {:?} vs {:?}", kind, sol.z, z);
                prop_assert!((sol.w[i] - w[i]).abs() <= 1e-12 * scale, "{}: w {:?} vs {:?}", kind, sol.w, w);
            }
        }
        let e = enumerate::enumerate(&lcp, 1e-9).unwrap();
        prop_assert_eq!(e.solutions.len(), 1, "{:?} {:?} {:?}", lcp.m, lcp.q, e.solutions);
        let doubly_zero = pattern[..n].iter().filter(|p| **p == 2).count();
        // each doubly-zero pair can be z- or w-basic: 2^k bases give the one solution
        prop_assert_eq!(e.solutions[0].bases, 1 << doubly_zero);
        // Lemke's basis is one of them: it agrees with z* on every non-degenerate index
        let lem = solve(&lcp, SolverKind::Lemke);
        let basis = lem.info.basis.unwrap();
        for i in 0..n {
            match pattern[i] {
                0 => prop_assert_eq!(basis[i], Basic::Z),
                1 => prop_assert_eq!(basis[i], Basic::W),
                _ => {}
            }
        }
    }
}
