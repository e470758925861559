//! The `lcp` API contract: malformed input is the only `Err`; settings are validated; `Auto`
//! picks Lemke while cheap and BPP above, falling back to Lemke and saying so; every result
//! names its solver and carries its info.
//!
//! SOURCE: the module's own documentation (`src/lcp/mod.rs`), modelled on clarabel's
//! settings / status / info split.
//! TOLERANCE: none needed except where stated — these are statuses, errors and bookkeeping.
#![allow(clippy::needless_range_loop)]
use std::path::PathBuf;
use tensionless::lcp::{self, Lcp, LcpError, Settings, SolverKind, Status};

fn siconos(name: &str) -> Lcp {
    lcp::read_file(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/siconos").join(format!("{name}.dat")),
    )
    .unwrap()
}

#[test]
fn api_malformed_input_is_an_error() {
    let m = faer::Mat::<f64>::zeros(2, 3);
    assert!(matches!(Lcp::new(m, vec![1.0, 2.0]), Err(LcpError::Dimension(_))));
    let m = faer::mat![[1.0, f64::NAN], [0.0, 1.0]];
    assert!(matches!(Lcp::new(m, vec![1.0, 2.0]), Err(LcpError::NotFinite(_))));
    // public fields: solve() checks again
    let bad = Lcp { m: faer::Mat::zeros(2, 2), q: vec![1.0] };
    assert!(matches!(lcp::solve(&bad, &Settings::default()), Err(LcpError::Dimension(_))));
}

#[test]
fn api_settings_are_validated() {
    assert!(Settings::default().validate().is_ok());
    let lcp = siconos("lcp_deudeu");
    for s in [
        Settings { tol_accept: 0.0, ..Settings::default() },
        Settings { tol_pivot: f64::NAN, ..Settings::default() },
        Settings { tol_zero: 1.5, ..Settings::default() },
        Settings { max_pivots: Some(0), ..Settings::default() },
        Settings { covering: Some(vec![1.0, 0.0]), ..Settings::default() },
        Settings { covering: Some(vec![1.0, 1.0, 1.0]), ..Settings::default() },
        // the open interval's end itself (a tolerance of 1 accepts anything)
        Settings { tol_accept: 1.0, ..Settings::default() },
        // a start block (formulation 1's) repeating an index, or past the LCP's n = 2
        Settings { start: Some(vec![0, 0]), ..Settings::default() },
        Settings { start: Some(vec![2]), ..Settings::default() },
    ] {
        assert!(matches!(lcp::solve(&lcp, &s), Err(LcpError::Settings(_))), "{s:?}");
    }
    // solvers that cannot take the problem
    let ortiz = siconos("lcp_ortiz"); // non-symmetric
    assert!(matches!(
        lcp::solve(&ortiz, &Settings::with_solver(SolverKind::Clarabel)),
        Err(LcpError::Settings(_))
    ));
    let big = Lcp::new(faer::Mat::identity(13, 13), vec![-1.0; 13]).unwrap();
    assert!(matches!(
        lcp::solve(&big, &Settings::with_solver(SolverKind::Enumerate)),
        Err(LcpError::Settings(_))
    ));
}

#[test]
fn api_solver_kind_names() {
    for k in
        [SolverKind::Auto, SolverKind::Lemke, SolverKind::Bpp, SolverKind::Clarabel, SolverKind::Enumerate]
    {
        assert_eq!(k.as_str().parse::<SolverKind>().unwrap(), k);
        assert_eq!(serde_json::to_value(k).unwrap(), k.as_str());
    }
    assert!("simplex".parse::<SolverKind>().is_err());
    assert_eq!(serde_json::to_value(Status::RayTermination).unwrap(), "ray_termination");
}

#[test]
fn api_auto_uses_lemke_while_cheap_then_bpp_then_falls_back() {
    let spd = siconos("lcp_mmc");
    let s = lcp::solve(&spd, &Settings::default()).unwrap();
    assert_eq!((s.status, s.solver), (Status::Solved, SolverKind::Lemke));
    let above = Settings { auto_lemke_max_n: 10, ..Settings::default() };
    let s = lcp::solve(&spd, &above).unwrap();
    assert_eq!((s.status, s.solver), (Status::Solved, SolverKind::Bpp));
    assert!(s.info.fallback.is_none());
    // CPS Example 4.4.7: indefinite M; BPP meets a singular block, Lemke solves
    let cps2 = siconos("lcp_CPS_2");
    let above = Settings { auto_lemke_max_n: 0, ..Settings::default() };
    let s = lcp::solve(&cps2, &above).unwrap();
    assert_eq!((s.status, s.solver), (Status::Solved, SolverKind::Lemke));
    let f = s.info.fallback.as_ref().expect("the BPP attempt is recorded");
    assert_eq!(f.solver, SolverKind::Bpp);
    assert_ne!(f.status, Status::Solved);
    assert!(lcp::summary(&s).contains("fallback"));
}

#[test]
fn api_info_is_filled_in() {
    let lcp = siconos("lcp_mmc");
    let s = lcp::solve(&lcp, &Settings::with_solver(SolverKind::Lemke)).unwrap();
    let basis = s.info.basis.as_ref().unwrap();
    assert_eq!(basis.len(), 26);
    let sc = s.info.scaling.as_ref().unwrap();
    assert_eq!(sc.row, sc.col); // symmetric M: symmetric equilibration
    assert!(sc.row.iter().all(|v| v.log2().fract() == 0.0)); // powers of two
    assert!(s.info.min_pivot.unwrap() > 0.0);
    assert!(s.info.seconds > 0.0);
    assert!(s.info.ray.is_none());
    assert!(!s.info.diagnosis.is_empty());
    assert_eq!(s.pivots, 23);
}

#[test]
fn api_empty_and_trivial_problems() {
    let empty = Lcp::new(faer::Mat::zeros(0, 0), vec![]).unwrap();
    for k in [SolverKind::Lemke, SolverKind::Bpp, SolverKind::Enumerate, SolverKind::Clarabel] {
        let s = lcp::solve(&empty, &Settings::with_solver(k)).unwrap();
        assert_eq!(s.status, Status::Solved, "{k}");
        assert!(s.z.is_empty());
    }
    // q ≥ 0: z = 0, w = q, no pivot
    let lcp = Lcp::new(faer::mat![[1.0, 2.0], [3.0, -4.0]], vec![0.0, 5.0]).unwrap();
    let s = lcp::solve(&lcp, &Settings::default()).unwrap();
    assert_eq!((s.status, s.pivots), (Status::Solved, 0));
    assert_eq!((s.z, s.w), (vec![0.0, 0.0], vec![0.0, 5.0]));
}

/// `Auto` is a chain: any status but `Solved` hands over. CPS Example 4.4.23 (a bimatrix game,
/// M neither PSD nor copositive-plus): Lemke ends on a secondary ray that proves nothing, BPP
/// solves (`tensionless lcp lcp_CPS_3.dat` ended in ray_termination before the chain).
#[test]
fn api_auto_hands_a_ray_on_an_indefinite_matrix_to_bpp() {
    let cps3 = siconos("lcp_CPS_3");
    let s = lcp::solve(&cps3, &Settings::default()).unwrap();
    assert_eq!((s.status, s.solver), (Status::Solved, SolverKind::Bpp));
    let tried: Vec<(SolverKind, Status)> = s.info.attempts.iter().map(|a| (a.solver, a.status)).collect();
    assert_eq!(tried, [(SolverKind::Lemke, Status::RayTermination), (SolverKind::Bpp, Status::Solved)]);
    assert_eq!(s.info.chain(), "lemke: ray_termination → bpp: solved");
    let f = s.info.fallback.as_ref().expect("the Lemke attempt is recorded");
    assert_eq!((f.solver, f.status), (SolverKind::Lemke, Status::RayTermination));
    assert!(lcp::summary(&s).contains("auto: lemke: ray_termination → bpp: solved"));
    let v = lcp::solution_json(&s);
    assert_eq!(v["attempts"][0]["status"], "ray_termination");
    assert_eq!(v["attempts"][1]["solver"], "bpp");
    // an explicit solver is not chained
    let s = lcp::solve(&cps3, &Settings::with_solver(SolverKind::Lemke)).unwrap();
    assert_eq!(s.status, Status::RayTermination);
    assert!(s.info.attempts.is_empty() && s.info.fallback.is_none());
}

/// When nothing solves, every solver was tried (clarabel last, for a symmetric M) and the most
/// informative status is returned: Lemke's ray, with its proof.
#[test]
fn api_auto_returns_lemke_ray_when_nothing_solves() {
    // M = 0, q = −1: no z ≥ 0 gives w ≥ 0 (PSD M; the ray's Farkas vector verifies)
    let infeasible = Lcp::from_rows(&[vec![0.0]], vec![-1.0]).unwrap();
    let s = lcp::solve(&infeasible, &Settings::default()).unwrap();
    assert_eq!((s.status, s.solver), (Status::RayTermination, SolverKind::Lemke));
    assert!(s.info.ray.as_ref().is_some_and(|r| r.farkas.is_some()));
    let tried: Vec<SolverKind> = s.info.attempts.iter().map(|a| a.solver).collect();
    assert_eq!(tried, [SolverKind::Lemke, SolverKind::Bpp, SolverKind::Clarabel]);
    assert_eq!(s.info.attempts[2].status, Status::Infeasible);
    assert_eq!(s.info.fallback.as_ref().map(|f| f.solver), Some(SolverKind::Bpp));
    // a non-symmetric M is not handed to clarabel
    let cps3 = siconos("lcp_CPS_3");
    assert!(!cps3.is_symmetric());
    let above = Settings { auto_lemke_max_n: 0, ..Settings::default() };
    let s = lcp::solve(&cps3, &above).unwrap();
    assert_eq!(s.info.attempts[0].solver, SolverKind::Bpp);
    assert!(s.info.attempts.iter().all(|a| a.solver != SolverKind::Clarabel));
}

/// BPP's default iteration cap is max(50, ⌈2√n⌉); an explicit `max_pivots` overrides it.
#[test]
fn api_bpp_cap_default_and_explicit() {
    assert_eq!(lcp::bpp::default_cap(1), 50);
    assert_eq!(lcp::bpp::default_cap(729), 54);
    assert_eq!(lcp::bpp::default_cap(10_000), 200);
    let s = Settings::default();
    assert_eq!(s.bpp_cap(729), 54);
    assert_eq!(s.pivot_cap(729), 50 * 729 + 1000);
    let s = Settings { max_pivots: Some(9000), ..Settings::default() };
    assert_eq!(s.bpp_cap(729), 9000);
}

/// `Lcp::is_symmetric` (it picks the symmetric paths: the equilibration's and the QP
/// cross-check's) compares every pair m_ij, m_ji, also those that the 32 × 32 tiles of its scan
/// put outside the first tile row and column: a symmetric 70 × 70 matrix is symmetric, and one
/// entry changed anywhere off the diagonal — in the first tile, in the last, across two tiles —
/// makes it not. (A scan whose tiles stopped at the first row of tiles passed every other
/// test: the LCPs they test have n ≤ 32 or are asymmetric in the first rows.)
#[test]
fn api_symmetry_is_checked_over_every_tile() {
    let n = 70;
    let sym = |i: usize, j: usize| 1.0 / (1.0 + (i + j) as f64) + if i == j { n as f64 } else { 0.0 };
    let m = |flip: Option<(usize, usize)>| {
        faer::Mat::from_fn(n, n, |i, j| sym(i, j) + if flip == Some((i, j)) { 1e-3 } else { 0.0 })
    };
    assert!(Lcp::new(m(None), vec![-1.0; n]).unwrap().is_symmetric());
    for at in [(3, 17), (17, 3), (40, 50), (50, 40), (65, 69), (10, 60), (60, 10), (33, 31)] {
        let lcp = Lcp::new(m(Some(at)), vec![-1.0; n]).unwrap();
        assert!(!lcp.is_symmetric(), "m{at:?} changed, still called symmetric");
    }
}

/// The names of Lemke's variables as the diagnoses print them ("the blocking variable w[3]"):
/// `w[i]`, `z[i]` and the artificial `z0`.
#[test]
fn api_variables_are_named_as_the_diagnoses_print_them() {
    use tensionless::lcp::Var;
    assert_eq!([Var::W(3).to_string(), Var::Z(0).to_string(), Var::Z0.to_string()], ["w[3]", "z[0]", "z0"]);
}

/// BPP reports what its info promises (src/lcp/mod.rs `Info`): the equilibration it used, the
/// smallest pivot ratio of its final principal factorization (in (0, 1]: |u_ii| / max |u_jj|)
/// and a diagnosis, also when it solves.
#[test]
fn api_bpp_reports_its_scaling_pivot_and_diagnosis() {
    let lcp = Lcp::from_rows(
        &[vec![4.0, 1.0, 0.0], vec![1.0, 3.0, 1.0], vec![0.0, 1.0, 2.0]],
        vec![-1.0, -2.0, 1.0],
    )
    .unwrap();
    let sol = lcp::solve(&lcp, &Settings::with_solver(SolverKind::Bpp)).unwrap();
    assert_eq!(sol.status, Status::Solved);
    assert!(sol.info.scaling.is_some(), "{:?}", sol.info);
    let p = sol.info.min_pivot.expect("BPP's smallest pivot ratio");
    assert!(p > 0.0 && p <= 1.0, "{p}");
    assert!(!sol.info.diagnosis.is_empty(), "{:?}", sol.info);
}
