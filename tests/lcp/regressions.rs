//! LCP regressions from scenes (tests/data/regressions/README.md).
//!
//! SOURCE: the differential fuzz of the engine (class E): formulation 1 of a free Kirchhoff plate
//! is not a P-matrix LCP, and block principal pivoting circled on it for 8063 iterations (14.7 s)
//! before it solved, where Lemke needs 722 pivots (0.23 s).
//! GOAL: BPP stops at its default cap, max(50, ⌈2√n⌉), quickly and says `MaxPivots`; `Auto`
//! hands the problem over and solves it; an explicit `max_pivots` is still honoured.

use std::path::PathBuf;
use std::time::Instant;
use tensionless::lcp::{self, Settings, SolverKind, Status};
use tensionless::scene::Scene;

fn scene_text(name: &str) -> String {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/regressions").join(name);
    std::fs::read_to_string(p).unwrap()
}

#[test]
fn bpp_stops_at_its_cap_on_the_f1_lcp_and_auto_hands_over() {
    let text = scene_text("f1_bpp_timeout.toml");
    assert!(text.contains("formulation = 1") && text.contains("lcp = \"bpp\""));
    // the LCP of formulation 1, built by the engine (solved by Lemke to get there)
    let s = Scene::from_toml_str(&text.replace("lcp = \"bpp\"", "lcp = \"lemke\"")).unwrap();
    let a = tensionless::run::analyse(&s).expect("Lemke solves the scene");
    let lcp = a.outcome.as_ref().and_then(|o| o.lcp.clone()).expect("an LCP was built");
    let n = lcp.n();
    assert_eq!(n, 729);
    let cap = lcp::bpp::default_cap(n);
    assert_eq!(cap, 54);

    let t = Instant::now();
    let bpp = lcp::solve(&lcp, &Settings::with_solver(SolverKind::Bpp)).unwrap();
    let bpp_secs = t.elapsed().as_secs_f64();
    assert_eq!(bpp.status, Status::MaxPivots, "{}", bpp.info.diagnosis);
    assert_eq!(bpp.pivots, cap);

    let t = Instant::now();
    let auto = lcp::solve(&lcp, &Settings::default()).unwrap();
    let auto_secs = t.elapsed().as_secs_f64();
    assert_eq!((auto.status, auto.solver), (Status::Solved, SolverKind::Lemke));
    let t = Instant::now();
    let lemke = lcp::solve(&lcp, &Settings::with_solver(SolverKind::Lemke)).unwrap();
    let lemke_secs = t.elapsed().as_secs_f64();
    assert_eq!(lemke.status, Status::Solved);
    // above auto_lemke_max_n, Auto starts with BPP, which stops at its cap and hands over
    let above = Settings { auto_lemke_max_n: 100, ..Settings::default() };
    let t = Instant::now();
    let chained = lcp::solve(&lcp, &above).unwrap();
    let chained_secs = t.elapsed().as_secs_f64();
    assert_eq!((chained.status, chained.solver), (Status::Solved, SolverKind::Lemke));
    assert_eq!(chained.info.chain(), "bpp: max_pivots → lemke: solved");
    assert_eq!(chained.info.attempts[0].pivots, cap);
    assert_eq!(chained.z, lemke.z, "the same Lemke run");
    eprintln!(
        "order {n}: BPP {} iterations {bpp_secs:.3} s; Lemke {} pivots {lemke_secs:.3} s; auto \
         {auto_secs:.3} s; auto from BPP {chained_secs:.3} s",
        bpp.pivots, lemke.pivots
    );
    assert!(chained_secs < 3.0 * lemke_secs + 2.0, "{chained_secs:.2} s");

    // an explicit cap is honoured (a few iterations past the default)
    let explicit = Settings { max_pivots: Some(cap + 6), ..Settings::with_solver(SolverKind::Bpp) };
    let s = lcp::solve(&lcp, &explicit).unwrap();
    assert_eq!((s.status, s.pivots), (Status::MaxPivots, cap + 6));

    // the scene as written (lcp = "bpp", explicitly): BPP stops at its cap and the engine's
    // fallback chain hands over to Lemke (src/run.rs), quickly, not after 15 s
    let s = Scene::from_toml_str(&text).unwrap();
    let t = Instant::now();
    let a = tensionless::run::analyse(&s).expect("handed over to Lemke and certified");
    assert!(a.reason.contains("fallback") && a.reason.contains("lemke"), "{}", a.reason);
    assert!(t.elapsed().as_secs_f64() < 5.0);
}

/// SOURCE: CI run of stop 17 (2026-12-18), `properties::random_spd_lemke_bpp_clarabel_enumeration_agree`,
/// shrunk by proptest to n = 1, M = a² + 0.05 = 0.5271 (a = −0.6907), q = 6.906e-4.
/// GOAL: clarabel's tolerances are partly absolute (`tol_gap_abs`), so before the QP was put in
/// equilibrated units it stopped at z = 1.357e-9 (gap 9.4e-13 < 1e-12) instead of z = 0, a
/// relative error of 1.04e-6 that failed the certificate (`Inaccurate`). In equilibrated units
/// (‖q̃‖∞ ≈ 1) the answer is certified.
/// TOLERANCE: the certificate's acceptance (`tol_accept` = 1e-9, relative), and z within 1e-9 of
/// its scale q/M: the solution z = 0 is exact and clarabel runs at 1e-12.
#[test]
fn clarabel_solves_a_small_q_lcp_in_equilibrated_units() {
    let a = -0.690689136709374_f64;
    let m = faer::Mat::from_fn(1, 1, |_, _| a * a + 0.05);
    let q = vec![0.0006905997289974766];
    let l = lcp::Lcp::new(m, q.clone()).unwrap();
    let sol = lcp::solve(&l, &Settings::with_solver(SolverKind::Clarabel)).unwrap();
    assert_eq!(sol.status, Status::Solved, "{}", sol.info.diagnosis);
    let scale = q[0] / (a * a + 0.05);
    assert!(sol.z[0].abs() <= 1e-9 * scale, "z = {:e} (scale {scale:e})", sol.z[0]);
    assert!((sol.w[0] - q[0]).abs() <= 1e-9 * q[0]);
}
