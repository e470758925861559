// Silva, Silveira & Gonçalves (2001), §3.1 and Table 1: simply supported beam-like plate on a
// tensionless Winkler foundation, antisymmetric end moments.
//
// TEST GOAL: the three formulations on the paper's own mesh give the LCP orders of Table 1
//            (632 / 38 / 38) and the same solution; their times are printed for VALIDATION.md
//            (never asserted: timings are measurements, not specifications).
// MESH:      20 × 1 eight-node Mindlin elements over a = 10 (x) × b = 1 (y), as Fig. 1(b):
//
//      M=+100 ⟲ o---o---o--- … ---o---o ⟳ M=−100
//             △ |   |   |         |   | △      simple supports at x = ±5 (w = 0, θy = 0 at the
//               o---o---o--- … ---o---o        3 nodes of each end: 12 constrained DOFs)
//
//            103 nodes × 3 DOFs − 12 = 297 free DOFs; 42 vertices − 4 supported = 38 contact
//            nodes; formulation 1: 2·297 + 38 = 632.
// PARAMETERS: t = 0.4, E = 1e6, ν = 0, K = 71.68, end moments ±100 (built-in scene `ex31`).
// TOLERANCE: orders exact; fields agree to 1e-8 relative (round-off of the condensations,
//            the same ladder rung as tests/engine/formulations.rs).

use crate::common::rel_vec;
use tensionless::scene::{examples, FormulationChoice, Scene};

#[test]
fn silva2001_ex31_table1_orders_and_agreement() {
    let base = Scene::from_toml_str(examples::get("ex31").unwrap()).unwrap();
    let mut rows = Vec::new();
    let mut profiles = Vec::new();
    for (f, choice, order) in
        [(1, FormulationChoice::F1, 632), (2, FormulationChoice::F2, 38), (3, FormulationChoice::F3, 38)]
    {
        let mut s = base.clone();
        s.solver.formulation = choice;
        let r = tensionless::run::run(&s).expect("ex31 runs");
        assert_eq!(r.solve.formulation, Some(f));
        assert_eq!(r.solve.lcp_order, order, "formulation {f}: LCP order");
        assert_eq!(r.model.contact_nodes, 38);
        assert_eq!(r.model.dofs, 297);
        rows.push(format!(
            "| {f} | {} | {} | {:.4} | {:.4} |",
            r.solve.lcp_order, r.solve.pivots, r.solve.seconds.lcp, r.solve.seconds.total
        ));
        profiles.push(r.profiles.values().next().unwrap().clone());
    }
    for k in [0, 2] {
        assert!(rel_vec(&profiles[k].w, &profiles[1].w, 0.0) < 1e-8, "F{} w", k + 1);
        assert!(rel_vec(&profiles[k].reaction, &profiles[1].reaction, 0.0) < 1e-8, "F{} reaction", k + 1);
    }
    println!("| formulation | LCP order | pivots | LCP s | total s |\n|---|---|---|---|---|");
    for r in rows {
        println!("{r}");
    }
}

// GOAL: formulation 1's Lemke reaches the solution on the path from its start block (the
//       bilateral solution's signs of u and its compressed reactions, src/formulation/f1.rs),
//       without starting again from the basis {w}. The answer is certified either way; what
//       this guards is the cost: the plain path takes 592 pivots, the start path 69. A
//       displacement at the bilateral solve's round-off has no sign and is left out of the block
//       (Table 1: 13 DOFs zero by symmetry); with one of them (2e-16 of the largest u) given the
//       sign its rounding happened to have, the start path met a numerically singular basis at
//       pivot 83 and the run took 675 pivots.
// MESH, PARAMETERS: as above (built-in scene `ex31`), formulation 1, `lcp = "lemke"`.
// TOLERANCE: none (a path property): the start path ends in a solution, in fewer pivots than
//            the plain path's 592.
#[test]
fn silva2001_ex31_formulation1_lemke_stays_on_its_start_path() {
    use tensionless::scene::LcpChoice;
    let s = Scene::from_toml_str(examples::get("ex31").unwrap())
        .unwrap()
        .with_solver(FormulationChoice::F1, LcpChoice::Lemke);
    let a = tensionless::run::analyse(&s).expect("ex31 runs");
    let sol = a.outcome.as_ref().and_then(|o| o.solution.as_ref()).expect("formulation 1 solves an LCP");
    let why = &sol.info.diagnosis;
    assert!(why.starts_with("z0 left the basis") && why.contains("from the start block"), "{why}");
    assert!(sol.pivots < 592, "{} pivots: {why}", sol.pivots);
    println!("{} pivots: {why}", sol.pivots);
}
