//! Siconos numerics LCP collection (siconos/siconos, `numerics/src/LCP/test/data/`, Apache-2.0),
//! copied unchanged into `tests/data/siconos/` (provenance and the per-problem table in its
//! README).
//!
//! GOAL: every file goes through `lcp::read_file` + `lcp::solve`. Each "must solve" problem is
//! `Solved` and certified; the others end `Solved`-and-certified or in a typed status — never a
//! wrong "solved"; `lcp_Pang_isolated_sol_perturbed` (no solution) must NOT be solved. The same
//! is asked of every solver kind that accepts the problem (Auto, Lemke, BPP, and enumeration
//! where n ≤ 12), and enumeration's solution sets are compared with the README's table.
//!
//! TOLERANCES: a `Solved` result must pass the library's acceptance test (relative error
//! ≤ 1e-9) *and* an independent round-off check in the test (`roundoff_multiple ≤ 10`, see
//! `lcp_support`: residual and pair test within 10·n·ε of their scales — what a backward-stable
//! principal solve plus refinement delivers — and negative parts within 10·n·ε·κ∞(M_αα)). Known solutions (hand-derived below) are
//! compared to 1e-12 relative: the problems are tiny and well conditioned.
#![allow(clippy::needless_range_loop)]
use crate::lcp_support;
use lcp_support::roundoff_multiple;
use std::path::PathBuf;
use tensionless::lcp::{self, enumerate, Lcp, Settings, Solution, SolverKind, Status};

#[derive(Debug, Clone, Copy, PartialEq)]
enum Expect {
    /// Lemke must solve
    Solve,
    /// solve, or end in a typed status; never a wrong "solved"
    SolveOrStatus,
    /// no solution: must not be solved
    NoSolution,
}

/// (file, n, what Lemke must do, distinct solutions found by enumeration where n ≤ 12)
/// — the README's table; the solution counts are this project's enumeration (see the README's
/// note on lcp_CPS_1, lcp_CPS_4bis and lcp_Pang_isolated_sol).
const TABLE: &[(&str, usize, Expect, Option<usize>)] = &[
    ("lcp_trivial", 9, Expect::Solve, Some(1)),
    ("lcp_deudeu", 2, Expect::Solve, Some(1)),
    ("lcp_mmc", 26, Expect::Solve, None),
    ("lcp_ortiz", 4, Expect::Solve, Some(1)),
    ("lcp_CPS_1", 2, Expect::Solve, Some(2)),
    ("lcp_CPS_5", 2, Expect::Solve, Some(1)),
    ("lcp_CPS_4", 4, Expect::Solve, Some(1)),
    ("lcp_CPS_4bis", 4, Expect::Solve, Some(1)),
    ("lcp_inf_sol_perturbed", 3, Expect::Solve, Some(1)),
    ("lcp_exp_murty", 6, Expect::Solve, Some(1)),
    ("lcp_exp_murty2", 6, Expect::Solve, Some(1)),
    ("lcp_CPS_2", 3, Expect::SolveOrStatus, Some(1)),
    ("lcp_CPS_3", 4, Expect::SolveOrStatus, Some(3)),
    ("lcp_Pang_isolated_sol", 3, Expect::SolveOrStatus, Some(1)),
    ("lcp_Pang_isolated_sol_perturbed", 3, Expect::NoSolution, Some(0)),
    ("lcp_enum_fails", 9, Expect::SolveOrStatus, Some(1)),
    ("lcp_tobenna", 40, Expect::SolveOrStatus, None),
];

fn path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/siconos").join(format!("{name}.dat"))
}

/// A `Solved` result must be certified (library) and pass the independent round-off check.
fn check_solved(name: &str, lcp: &Lcp, sol: &Solution) {
    assert!(
        sol.certificate.accepts(Settings::default().tol_accept),
        "{name}: solved but certificate {:?}",
        sol.certificate
    );
    let r = roundoff_multiple(lcp, sol);
    assert!(r <= 10.0, "{name}: backward error {r} × n·ε·scale");
}

#[test]
fn siconos_collection_every_file_is_in_the_table() {
    let mut on_disk: Vec<String> = std::fs::read_dir(path("x").parent().unwrap())
        .unwrap()
        .filter_map(|e| {
            let p = e.unwrap().path();
            (p.extension()? == "dat").then(|| p.file_stem().unwrap().to_string_lossy().into())
        })
        .collect();
    on_disk.sort();
    let mut listed: Vec<String> = TABLE.iter().map(|t| t.0.to_string()).collect();
    listed.sort();
    assert_eq!(on_disk, listed);
}

#[test]
fn siconos_collection_lemke() {
    for &(name, n, expect, _) in TABLE {
        let lcp = lcp::read_file(path(name)).unwrap();
        assert_eq!(lcp.n(), n, "{name}");
        let sol = lcp::solve(&lcp, &Settings::with_solver(SolverKind::Lemke)).unwrap();
        assert_eq!(sol.solver, SolverKind::Lemke);
        match expect {
            Expect::Solve => {
                assert_eq!(sol.status, Status::Solved, "{name}: {}", sol.info.diagnosis);
                check_solved(name, &lcp, &sol);
            }
            Expect::SolveOrStatus => {
                if sol.status == Status::Solved {
                    check_solved(name, &lcp, &sol);
                }
            }
            Expect::NoSolution => {
                assert_ne!(sol.status, Status::Solved, "{name}");
                assert_eq!(sol.status, Status::RayTermination, "{name}");
                assert!(sol.info.ray.is_some());
            }
        }
    }
}

#[test]
fn siconos_collection_every_solver_never_wrongly_solved() {
    for &(name, n, expect, _) in TABLE {
        let lcp = lcp::read_file(path(name)).unwrap();
        let mut kinds = vec![SolverKind::Auto, SolverKind::Bpp];
        if n <= enumerate::MAX_N {
            kinds.push(SolverKind::Enumerate);
        }
        for kind in kinds {
            let sol = lcp::solve(&lcp, &Settings::with_solver(kind)).unwrap();
            if sol.status == Status::Solved {
                check_solved(name, &lcp, &sol);
            }
            if expect == Expect::NoSolution {
                assert_ne!(sol.status, Status::Solved, "{name} with {kind}");
            }
            if expect == Expect::Solve && kind == SolverKind::Auto {
                assert_eq!(sol.status, Status::Solved, "{name} with auto");
            }
        }
    }
}

#[test]
fn siconos_collection_enumeration_counts() {
    for &(name, _, _, count) in TABLE {
        let Some(count) = count else { continue };
        let lcp = lcp::read_file(path(name)).unwrap();
        let e = enumerate::enumerate(&lcp, 1e-9).unwrap();
        assert_eq!(e.solutions.len(), count, "{name}: {:?}", e.solutions);
    }
    // lcp_Pang_isolated_sol_perturbed: enumeration finds none but meets singular blocks, so it
    // reports a breakdown rather than claiming infeasibility
    let lcp = lcp::read_file(path("lcp_Pang_isolated_sol_perturbed")).unwrap();
    let sol = lcp::solve(&lcp, &Settings::with_solver(SolverKind::Enumerate)).unwrap();
    assert_eq!(sol.status, Status::NumericalBreakdown);
}

/// Solutions derived by hand (column-major reading of the files).
#[test]
fn siconos_collection_known_solutions() {
    let cases: &[(&str, &[f64])] = &[
        // diag(1..9) z = 1: z_i = 1/i
        ("lcp_trivial", &[1.0, 0.5, 1.0 / 3.0, 0.25, 0.2, 1.0 / 6.0, 1.0 / 7.0, 0.125, 1.0 / 9.0]),
        // [[2,1],[1,2]] z = (5,6): z = (4/3, 7/3)
        ("lcp_deudeu", &[4.0 / 3.0, 7.0 / 3.0]),
        // upper unit triangular with 2s, q = -(2^7 - 2^i): z = 64 e_6 (w_i = 2^i, i < 6)
        ("lcp_exp_murty2", &[0.0, 0.0, 0.0, 0.0, 0.0, 64.0]),
        ("lcp_exp_murty", &[0.0, 0.0, 0.0, 0.0, 0.0, 1.0]),
        // w1 = -z2 - z3, w2 = z1 - 1, w3 = 1 - z1 forces z = (1, 0, 0)
        ("lcp_Pang_isolated_sol", &[1.0, 0.0, 0.0]),
    ];
    for (name, z) in cases {
        let lcp = lcp::read_file(path(name)).unwrap();
        let sol = lcp::solve(&lcp, &Settings::with_solver(SolverKind::Lemke)).unwrap();
        assert_eq!(sol.status, Status::Solved, "{name}");
        let scale = z.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
        for (a, b) in sol.z.iter().zip(z.iter()) {
            assert!((a - b).abs() <= 1e-12 * scale, "{name}: {:?} vs {z:?}", sol.z);
        }
    }
}

#[test]
fn siconos_collection_json_output_shape() {
    let lcp = lcp::read_file(path("lcp_mmc")).unwrap();
    let sol = lcp::solve(&lcp, &Settings::default()).unwrap();
    let v = lcp::solution_json(&sol);
    let keys: Vec<&String> = v.as_object().unwrap().keys().collect();
    let mut expected = ["status", "solver", "n", "pivots", "z", "w", "certificate", "attempts"];
    expected.sort();
    let mut keys: Vec<&str> = keys.iter().map(|s| s.as_str()).collect();
    keys.sort();
    assert_eq!(keys, expected);
    assert_eq!(v["status"], "solved");
    assert_eq!(v["solver"], "lemke");
    assert_eq!(v["n"], 26);
    assert_eq!(v["z"].as_array().unwrap().len(), 26);
    let mut ck: Vec<&str> = v["certificate"].as_object().unwrap().keys().map(|s| s.as_str()).collect();
    ck.sort();
    assert_eq!(ck, ["complementarity", "min_w", "min_z", "residual"]);

    let lcp = lcp::read_file(path("lcp_Pang_isolated_sol_perturbed")).unwrap();
    let sol = lcp::solve(&lcp, &Settings::default()).unwrap();
    let v = lcp::solution_json(&sol);
    assert_eq!(v["status"], "ray_termination");
    assert!(v["z"].is_null() && v["w"].is_null());
    assert!(lcp::summary(&sol).contains("ray"));
}
