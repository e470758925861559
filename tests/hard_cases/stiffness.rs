// Extreme relative stiffness: Winkler k = K a⁴/D from 1e-3 to 1e6, half-space γ 0.03…3016.

use crate::support::*;
use tensionless::model::Model;
use tensionless::scene::{examples, FormulationChoice, Load, Scene, Symmetry, Theory};

// SOURCE/GOAL: issue 6 — the paper's §3.3 plate (free, Mindlin, a = 0.5) with the eccentric load
//              of ex33-xp50 (x = 0.25), the foundation swept over nine decades of k = K a⁴/D:
//              from a practically rigid plate on a very soft foundation (k = 1e-3: settlement
//              ≫ bending, M dominated by the rigid modes) to a very flexible one (k = 1e6:
//              radius of relative stiffness a k^(-1/4) ≈ 0.016 < h, a tiny contact zone).
// MESH:        Q8 12 × 12, symmetry auto (half plate).
// PARAMETERS:  E = 10, t = 0.018, ν = 0.25, P = 1 at (0.25, 0); K = k D / a⁴.
// REFERENCE:   formulations 2 and 3 solved directly (round-off ladder, n_c·ε·κ(K) ≥ 1e-8); for k = 1e-3 also
//              the rigid-plate limit: a rigid plate under a resultant at e = 0.25 > L/6 rests on a
//              triangular pressure over 3(L/2 − e) = 0.75, i.e. lifts off for x < −0.25 — the
//              zero of the FEM deflection along y = 0 must be within 1e-3 of x = −0.25: the
//              rigid-body deflection is linear, which the element reproduces exactly, so what is
//              left is the plate's bending, O(k) = 1e-3 relative to the settlement (measured:
//              5e-6).
#[test]
fn winkler_relative_stiffness_sweep() {
    for k in [1e-3, 1.0, 1e3, 1e6] {
        let s = free_plate(Theory::Mindlin, 12, 0.018, k, Symmetry::Auto, &[Load::point(0.25, 0.0, 1.0)]);
        let what = format!("winkler k={k:.0e}");
        let a = analyse_f(&s, FormulationChoice::Auto, &what);
        let mut m = certified(&a, &what);
        let tol = ladder(&mut m, &s, &a);
        let (err, refs) = against_formulations(&s, &a, &[2, 3], &what);
        finish(&format!("Winkler k=Ka⁴/D={k:.0e}, P at x=0.25"), &m, &refs, err, tol);
        // k = 1e6: one node carries the load, the plate may tilt about it — the result says so
        let warned =
            tensionless::run::report(&s, &a).solve.warnings.iter().any(|w| w.contains("rigid-body motion"));
        let restrained = tensionless::run::contact_restrains_rigid_modes(&a.model, &a.system, &a.fields.r);
        assert_eq!(warned, !restrained, "{what}: the non-uniqueness warning follows the rank test");
        assert_eq!(restrained, k < 1e6, "{what}: only the k = 1e6 contact set (one node) leaves a tilt free");
        if k == 1e-3 {
            // the zero of the FEM deflection w_h(x, 0) left of the load (the contact boundary
            // of a Winkler foundation), by bisection on the element interpolation
            let sol = tensionless::post::Solved::new(&a.model, &a.system, &a.fields, true);
            let w = |x: f64| sol.at(x, 0.0).w;
            let (mut lo, mut hi) = (-0.5, 0.25);
            assert!(w(lo) < 0.0 && w(hi) > 0.0, "the left edge must lift, the load point press");
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if w(mid) < 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let x0 = 0.5 * (lo + hi);
            let tol = 1e-3;
            row(
                "Winkler k=1e-3: lift-off line vs rigid plate (x=−0.25)",
                &m,
                "rigid-plate limit",
                (x0 + 0.25).abs(),
                tol,
            );
            assert!((x0 + 0.25).abs() <= tol, "lift-off at x = {x0}, rigid limit −0.25");
        }
    }
}

// SOURCE/GOAL: issue 6 — the paper's §3.2 built-in scenes, Kirchhoff free square plate on a
//              tensionless elastic half-space, relative stiffness γ from 0.03 (practically
//              rigid) to 3016 (very flexible), uniform and central point loads.
// MESH:        the scenes' own: BFS 12 × 12, symmetry xy (quarter plate, one rigid mode).
// REFERENCE:   formulations 1, 2 and 3 solved directly, whether or not the engine needed an LCP
//              (round-off ladder: n_c·ε·κ, at least 1e-8). (Formulation 2 was left out until its
//              free-plate LCP was fixed: see the regression test below.) The half-space flexibility T is dense and, for small
//              γ, dominates P = A K⁻¹Aᵀ + T; for large γ the plate term does.
#[test]
fn half_space_gamma_sweep() {
    for load in ["uniform", "point"] {
        for g in ["0.03", "3", "30", "300", "3016"] {
            let name = format!("ex32-{load}-g{g}");
            let s = Scene::from_toml_str(examples::get(&name).unwrap()).unwrap();
            let a = analyse_f(&s, FormulationChoice::Auto, &name);
            let mut m = certified(&a, &name);
            let tol = ladder(&mut m, &s, &a);
            let (err, refs) = against_formulations(&s, &a, &[1, 2, 3], &name);
            finish(&format!("half-space {name}"), &m, &refs, err, tol);
        }
    }
}

// Regression (was an engine issue): formulation 2's bordered LCP of a free quarter plate
// (order n_c + 2m = 51) of the built-in ex32-point-g3 was not solved: Lemke ended in
// NumericalBreakdown after 70 pivots ("no blocking row, and the basis is numerically singular")
// with the pinned generalized inverse X in P̃ = A X Aᵀ + T, whose entries carry the plate's
// rotation about the pins. Fixed: f2 uses the Moore–Penrose inverse K⁺ = P X P (P the projector
// off the rigid modes). The engine never meets this LCP on this scene (the bilateral solution is
// in compression and the LCP is skipped), so it is built directly.
#[test]
fn f2_free_plate_half_space_lcp_is_solved() {
    let s = Scene::from_toml_str(examples::get("ex32-point-g3").unwrap()).unwrap();
    let model = Model::new(&s);
    let sys = tensionless::assembly::System::assemble(&model, &s);
    let (lcp, _) = tensionless::formulation::f2::build(&model, &sys).expect("F2 LCP");
    let settings = tensionless::lcp::Settings::with_solver(tensionless::lcp::SolverKind::Lemke);
    let sol = tensionless::lcp::solve(&lcp, &settings).unwrap();
    assert_eq!(sol.status, tensionless::lcp::Status::Solved, "{}", sol.info.diagnosis);
}
