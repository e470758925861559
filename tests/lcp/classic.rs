//! Classic LCPs with known answers, from `tests/data/lcp/` (each file carries its provenance after
//! `q`), read through `lcp::read_file`. One test per source; each opens with its citation, goal,
//! data and tolerance.
//!
//! Floudas et al. (1999), *Handbook of Test Problems in Local and Global Optimization*, ch. 10
//! (LCP test problems) is not included: its data could not be reconstructed here with
//! confidence from a citable copy.
#![allow(clippy::needless_range_loop)]
use crate::lcp_support;
use lcp_support::roundoff_multiple;
use std::path::PathBuf;
use tensionless::lcp::{self, Lcp, Settings, SolverKind, Status, Var};

fn read(name: &str) -> Lcp {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/lcp").join(name);
    lcp::read_file(p).unwrap()
}

fn lemke() -> Settings {
    Settings::with_solver(SolverKind::Lemke)
}

/// Murty (1988), *Linear Complementarity, Linear and Nonlinear Programming*, ch. 6: the
/// exponential example, order 8 (`murty_1988_ch6_exponential_n8.dat`).
///
/// GOAL: Lemke solves it and returns the known answer; the pivot count is exponential.
/// DATA: M unit upper triangular with 2s above the diagonal, q_i = −(2⁹ − 2^i).
/// ANSWER: z = 256·e₈, w = (2, 4, …, 128, 0) by back substitution (integers).
/// TOLERANCE: exact to 1e-13 relative — integer data, triangular principal block, refinement.
/// The pivot count 2⁸ = 256 is the count we observe (a regression guard), consistent with
/// Murty's result that the count doubles with n; BPP (a P-matrix method) must agree.
#[test]
fn murty_1988_ch6_exponential_example_n8() {
    let lcp = read("murty_1988_ch6_exponential_n8.dat");
    let z_ref = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 256.0];
    let w_ref = [2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 0.0];
    for kind in [SolverKind::Lemke, SolverKind::Bpp, SolverKind::Enumerate] {
        let sol = lcp::solve(&lcp, &Settings::with_solver(kind)).unwrap();
        assert_eq!(sol.status, Status::Solved, "{kind}");
        for i in 0..8 {
            assert!((sol.z[i] - z_ref[i]).abs() <= 1e-13 * 256.0, "{kind}: {:?}", sol.z);
            assert!((sol.w[i] - w_ref[i]).abs() <= 1e-13 * 256.0, "{kind}: {:?}", sol.w);
        }
        if kind == SolverKind::Lemke {
            assert_eq!(sol.pivots, 256);
        }
    }
}

/// Murty (1988), ch. 6: the same family generated for n = 1…10 (the n = 6 member is Siconos'
/// `lcp_exp_murty2.dat`, checked here entry by entry against the formula).
///
/// GOAL: the pivot count of lexicographic Lemke with d = e is 2ⁿ for every n (observed; Murty
/// proves exponential growth), and the answer is z = 2ⁿ eₙ.
/// TOLERANCE: 1e-13 relative on the answer (integer data).
#[test]
fn murty_1988_ch6_exponential_family_pivot_count() {
    let family = |n: usize| {
        let rows: Vec<Vec<f64>> = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| match j.cmp(&i) {
                        std::cmp::Ordering::Equal => 1.0,
                        std::cmp::Ordering::Greater => 2.0,
                        std::cmp::Ordering::Less => 0.0,
                    })
                    .collect()
            })
            .collect();
        let q = (1..=n).map(|i| -((1u64 << (n + 1)) as f64 - (1u64 << i) as f64)).collect();
        Lcp::from_rows(&rows, q).unwrap()
    };
    let six = lcp::read_file(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/siconos/lcp_exp_murty2.dat"),
    )
    .unwrap();
    let gen = family(6);
    assert_eq!(six.q, gen.q);
    assert_eq!(six.m, gen.m);
    for n in 1..=10 {
        let sol = lcp::solve(&family(n), &lemke()).unwrap();
        assert_eq!(sol.status, Status::Solved);
        assert_eq!(sol.pivots, 1 << n, "n = {n}");
        let top = (1u64 << n) as f64;
        assert!((sol.z[n - 1] - top).abs() <= 1e-13 * top);
        assert!(sol.z[..n - 1].iter().all(|v| *v == 0.0));
    }
}

/// Cottle, Pang & Stone (1992), Example 4.4.16's matrix M = [[1, −1], [−1, 1]] (PSD) with
/// q = (−1, −1) (`psd_infeasible_cps_ex_4_4_16_matrix.dat`).
///
/// GOAL: infeasible LCP with a copositive-plus matrix ⇒ Lemke must end in a secondary ray
/// (CPS Thm 4.4.13), report the entering variable, find M PSD, and extract the Farkas vector
/// y ∝ (1, 1) (w₁ + w₂ = −2 for every z). clarabel (symmetric PSD M) must report the QP
/// unbounded, i.e. `Infeasible`.
/// TOLERANCE: the Farkas vector's direction to 1e-12 (a 2×2 integer problem).
#[test]
fn cps_1992_ex_4_4_16_matrix_infeasible_ray() {
    let lcp = read("psd_infeasible_cps_ex_4_4_16_matrix.dat");
    let sol = lcp::solve(&lcp, &lemke()).unwrap();
    assert_eq!(sol.status, Status::RayTermination, "{}", sol.info.diagnosis);
    let ray = sol.info.ray.as_ref().unwrap();
    assert!(matches!(ray.entering, Var::Z(_)));
    assert_eq!(ray.m_psd, Some(true));
    let y = ray.farkas.as_ref().expect("a Farkas vector");
    assert!((y[0] - y[1]).abs() <= 1e-12 * y[0].abs() && y[0] > 0.0);
    assert!(sol.info.diagnosis.contains("infeasible"));
    let qp = lcp::solve(&lcp, &Settings::with_solver(SolverKind::Clarabel)).unwrap();
    assert_eq!(qp.status, Status::Infeasible, "{}", qp.info.diagnosis);
}

/// Murty (1988) §1.2 / Cottle, Pang & Stone (1992) §1.2: the LCP of a linear program,
/// M = [[0, −Aᵀ], [A, 0]], q = (c, −b), for min x₁ s.t. x₁ ≥ 1, −x₁ ≥ 0 (`lp_infeasible_kkt.dat`).
///
/// GOAL: M is skew-symmetric (PSD, copositive-plus) and the LP is infeasible ⇒ secondary ray
/// with a verified Farkas vector y ∝ (0, 1, 1); never "solved", never "breakdown".
/// TOLERANCE: Farkas vector entries to 1e-12 (integer data).
#[test]
fn murty_1988_sec_1_2_infeasible_lp_ray() {
    let lcp = read("lp_infeasible_kkt.dat");
    for equilibrate in [true, false] {
        let s = Settings { equilibrate, ..lemke() };
        let sol = lcp::solve(&lcp, &s).unwrap();
        assert_eq!(sol.status, Status::RayTermination, "{}", sol.info.diagnosis);
        let ray = sol.info.ray.as_ref().unwrap();
        assert_eq!(ray.m_psd, Some(true));
        let y = ray.farkas.as_ref().expect("a Farkas vector");
        assert!(y[0].abs() <= 1e-12 && (y[1] - y[2]).abs() <= 1e-12 && y[1] > 0.0);
    }
}

/// Constructed degenerate P-matrix LCP (`cycling_plain_rule_p3.dat`; the exact rational trace of
/// the cycle is in the file).
///
/// GOAL: with the plain minimum-ratio rule (first row among ties) Lemke cycles: it hits the
/// pivot cap — 100 and 10 000 pivots alike, far above the 35 bases a 3×3 problem has, so a
/// basis repeats; with the lexicographic rule it solves in 4 pivots, giving the unique solution
/// z = (11, 5, 9)/26.
/// TOLERANCE: 1e-14 relative on z (a 3×3 solve of an integer system with det 26).
#[test]
fn constructed_cycling_example_plain_rule_cycles_lexicographic_solves() {
    let lcp = read("cycling_plain_rule_p3.dat");
    for equilibrate in [true, false] {
        for cap in [100, 10_000] {
            let plain = Settings { lexicographic: false, max_pivots: Some(cap), equilibrate, ..lemke() };
            let sol = lcp::solve(&lcp, &plain).unwrap();
            assert_eq!(sol.status, Status::MaxPivots);
            assert_eq!(sol.pivots, cap);
            assert!(sol.info.diagnosis.contains("z0"));
        }
        let lex = Settings { equilibrate, ..lemke() };
        let sol = lcp::solve(&lcp, &lex).unwrap();
        assert_eq!(sol.status, Status::Solved);
        assert_eq!(sol.pivots, 4);
        let z_ref = [11.0 / 26.0, 5.0 / 26.0, 9.0 / 26.0];
        for i in 0..3 {
            assert!((sol.z[i] - z_ref[i]).abs() <= 1e-14, "{:?}", sol.z);
        }
    }
}

/// Constructed tie between z₀ and another row (`z0_tie_unit_triangular.dat`; trace in the file).
///
/// GOAL: at pivot 3 both z₁ and z₀ block at the same ratio; z₀ must leave, ending in 3 pivots
/// with the doubly degenerate solution z = (0, 1), w = (0, 0). (A code whose lexicographic
/// tie-break lets z₁ leave keeps z₀ basic at level 0 and takes a 4th pivot.)
/// TOLERANCE: exact (integers; 1e-15 absolute).
#[test]
fn constructed_z0_tie_z0_leaves() {
    let lcp = read("z0_tie_unit_triangular.dat");
    let sol = lcp::solve(&lcp, &lemke()).unwrap();
    assert_eq!(sol.status, Status::Solved);
    assert_eq!(sol.pivots, 3);
    assert!(sol.z[0].abs() <= 1e-15 && (sol.z[1] - 1.0).abs() <= 1e-15);
    assert!(sol.w.iter().all(|v| v.abs() <= 1e-15));
}

/// Regression for a known defect of public Lemke codes: an early exit that returns `z = 0` with
/// `w = q` although some `q_i < 0` (a tolerance on the "q ≥ 0" test).
///
/// GOAL: with M = I and q = (1, −t) the only solution is z = (0, t). Lemke's trivial exit is the
/// exact test `q ≥ 0`, so even t = 1e-300 is pivoted and returned exactly, with `w ≥ 0`
/// exactly. (BPP's sign test has a relative tolerance of 1e-11 by design — a `w` of −1e-300
/// passes the certificate to 1e-300 — so it is checked with t = 1e-6.)
/// TOLERANCE: exact — one pivot on a unit diagonal, power-of-two scaling.
#[test]
fn regression_no_early_exit_with_negative_w() {
    let eye = [vec![1.0, 0.0], vec![0.0, 1.0]];
    for (kind, t) in [(SolverKind::Lemke, 1e-300), (SolverKind::Lemke, 1e-6), (SolverKind::Bpp, 1e-6)] {
        let lcp = Lcp::from_rows(&eye, vec![1.0, -t]).unwrap();
        let sol = lcp::solve(&lcp, &Settings::with_solver(kind)).unwrap();
        assert_eq!(sol.status, Status::Solved);
        assert_eq!(sol.z, vec![0.0, t], "{kind}");
        assert!(sol.w.iter().all(|v| *v >= 0.0), "{kind}");
    }
}

/// Regression for accepting an inaccurate result silently.
///
/// GOAL: with an acceptance tolerance below what double precision can reach (1e-30), a result
/// whose certificate shows round-off must NOT be reported `Solved`: Lemke and BPP say
/// `NumericalBreakdown` and the diagnosis says why; clarabel says `Inaccurate`.
/// DATA: Siconos lcp_mmc (entries ~1e5; its certificate's relative error is ~1e-16, not 0).
#[test]
fn regression_inaccurate_result_is_not_solved() {
    let lcp =
        lcp::read_file(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/siconos/lcp_mmc.dat"))
            .unwrap();
    let ok = lcp::solve(&lcp, &lemke()).unwrap();
    assert_eq!(ok.status, Status::Solved);
    assert!(roundoff_multiple(&lcp, &ok) <= 10.0);
    assert!(ok.certificate.relative_error > 1e-30);
    for (kind, expect) in [
        (SolverKind::Lemke, Status::NumericalBreakdown),
        (SolverKind::Bpp, Status::NumericalBreakdown),
        (SolverKind::Clarabel, Status::Inaccurate),
    ] {
        let s = Settings { tol_accept: 1e-30, ..Settings::with_solver(kind) };
        let sol = lcp::solve(&lcp, &s).unwrap();
        assert_eq!(sol.status, expect, "{kind}");
        assert!(sol.info.diagnosis.contains("certificate fails"), "{kind}");
    }
}
