//! Regression scenes of issue 14 (tests/data/regressions/README.md: found by a differential fuzz
//! of the engine, 2026-12-17): certified answers off balance, false "no solution", non-unique
//! fields without a warning, solver breakdowns.
//!
//! Goal: every scene either gives a certified answer that balances — total foundation reaction
//! plus support reaction equal to the total load, and both moments about the centroid zero —
//! or is refused with a typed error that says why; and the *same* outcome for every
//! formulation × LCP solver that accepts the scene, and in every consistent unit system.
//!
//! Tolerances: the issue's 1e-8 relative for the force (the summary's totals, computed
//! independently of the certificate) and 1e-8 of P·L for the moments (the certificate's
//! balance along the rigid rotations). Both are round-off measures: the balance rows are
//! solved exactly (rigid modes split off, `formulation::rigid_split`), so a correct answer
//! meets them at ~1e-15; the old defects missed them by 1e-4 … 1 (README table). Agreement
//! between configurations: reactions to 1e-8 of their maximum (two routes through one discrete
//! problem: round-off rung of the ladder, docs/robustness.md).

use tensionless::run::{analyse, report, Analysis};
use tensionless::scene::{FormulationChoice, LcpChoice, Scene};
use tensionless::Error;

fn scene(name: &str) -> Scene {
    let path = format!("{}/tests/data/regressions/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    Scene::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The outcome of one configuration: a balanced certified answer (its reactions, sorted by
/// contact node) or the error class.
#[derive(Debug)]
enum Outcome {
    Balanced { r: Vec<f64>, warnings: Vec<String>, contact_fraction: f64 },
    Refused(&'static str, String),
}

fn class(e: &Error) -> &'static str {
    match e {
        Error::IllPosed(_) => "ill-posed",
        Error::Resource(_) => "resource",
        Error::Certificate(_) => "certificate",
        Error::Unsolved(_) => "unsolved",
        _ => "other",
    }
}

fn balanced(s: &Scene, a: &Analysis) -> Outcome {
    let res = report(s, a);
    let sum = &res.summary;
    let force = (sum.total_reaction + sum.support_reaction - sum.total_load).abs();
    assert!(
        force <= 1e-8 * sum.total_load.abs().max(a.balance.total_load_scale),
        "{}: certified but off balance: reaction {} + supports {} for a load {}",
        s.title,
        sum.total_reaction,
        sum.support_reaction,
        sum.total_load
    );
    let pl = a.balance.total_load_scale * a.balance.length_scale;
    for m in [a.balance.moment_x, a.balance.moment_y].into_iter().flatten() {
        assert!(
            m.abs() <= 1e-8 * pl,
            "{}: certified but moments off balance: {m:e} of P·L = {pl:e}",
            s.title
        );
    }
    Outcome::Balanced {
        r: a.fields.r.clone(),
        warnings: res.solve.warnings.clone(),
        contact_fraction: sum.contact_fraction,
    }
}

fn outcome(s: &Scene) -> Outcome {
    match analyse(s) {
        Ok(a) => balanced(s, &a),
        Err(e) => Outcome::Refused(class(&e), e.to_string()),
    }
}

/// Every formulation × solver the scene accepts gives the same outcome as the scene's own
/// configuration. Returns that outcome.
fn same_for_every_configuration(name: &str, formulations: &[FormulationChoice]) -> Outcome {
    let base = scene(name);
    let reference = outcome(&base);
    for &f in formulations {
        for l in [LcpChoice::Auto, LcpChoice::Lemke] {
            let mut s = base.clone();
            s.solver.formulation = f;
            s.solver.lcp = l;
            let o = outcome(&s);
            match (&reference, &o) {
                (Outcome::Balanced { r: r0, .. }, Outcome::Balanced { r, .. }) => {
                    let rmax = r0.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
                    let d = r0.iter().zip(r).fold(0.0_f64, |a, (x, y)| a.max((x - y).abs()));
                    assert!(d <= 1e-8 * rmax, "{name} {f:?}/{l:?}: reactions differ by {d:e} of {rmax:e}");
                }
                (_, Outcome::Refused("resource", _)) => {} // formulation 1's size limit
                (Outcome::Refused(c0, _), Outcome::Refused(c, m)) => {
                    assert_eq!(c0, c, "{name} {f:?}/{l:?}: {m}")
                }
                _ => panic!("{name} {f:?}/{l:?}: {o:?} but the scene's own configuration gave {reference:?}"),
            }
        }
    }
    reference
}

const ALL: [FormulationChoice; 4] =
    [FormulationChoice::Auto, FormulationChoice::F1, FormulationChoice::F2, FormulationChoice::F3];

// Class A: a point load 1.1e-3 from a free edge — closer than h/3 — has no solution on the mesh
// (the existence test of formulation::existence); it used to be certified with reaction/load 1.114.
#[test]
fn class_a_edge_load_is_refused_as_ill_posed() {
    match same_for_every_configuration("edge_load_certified_unbalanced", &ALL) {
        Outcome::Refused("ill-posed", m) => assert!(m.contains("h/3"), "{m}"),
        o => panic!("{o:?}"),
    }
}

// Class A′: one scene in three unit sets used to give a ray, 1.149 and 0.786: now the same refusal.
#[test]
fn class_a_prime_same_outcome_in_every_unit_system() {
    for name in ["unit_dependence_base", "unit_dependence_scaled_a", "unit_dependence_scaled_b"] {
        match same_for_every_configuration(name, &ALL) {
            Outcome::Refused("ill-posed", _) => {}
            o => panic!("{name}: {o:?}"),
        }
    }
}

// Class B: very soft foundations and huge thicknesses under free plates, certified with
// reactions of 0.0015, −9.7e-5, 1.1e-49 of the load: now balanced to round-off.
#[test]
fn class_b_soft_foundations_and_stiff_plates_balance() {
    for name in [
        "balance_false_certificate",
        "balance_false_certificate_bilateral",
        "balance_soft_thin_mindlin",
        "huge_thickness_balance",
        "huge_thickness_bilateral_negative_reaction",
    ] {
        match same_for_every_configuration(name, &ALL) {
            Outcome::Balanced { .. } => {}
            o => panic!("{name}: {o:?}"),
        }
    }
}

// Class C: k·L⁴/D = 1e-9, load well inside: used to be "proved" unsolvable by a Lemke ray.
#[test]
fn class_c_solvable_scene_is_solved() {
    match same_for_every_configuration("secondary_ray_on_solvable", &ALL) {
        Outcome::Balanced { .. } => {}
        o => panic!("{o:?}"),
    }
}

// Class D: the contact set does not restrain the plate's tilt: the displacement is not unique,
// and the result must say so (both for the full model and the quarter).
#[test]
fn class_d_non_unique_displacement_is_warned() {
    for name in ["nonunique_no_warning_none", "nonunique_no_warning_xy"] {
        match outcome(&scene(name)) {
            Outcome::Balanced { warnings, .. } => {
                assert!(warnings.iter().any(|w| w.contains("rigid-body motion")), "{name}: {warnings:?}")
            }
            o => panic!("{name}: {o:?}"),
        }
    }
}

// Classes E/F/G: solver breakdowns and refused certificates hand over to another solver or
// formulation, and every configuration ends with the same balanced answer (or the same refusal).
#[test]
fn classes_e_f_g_solver_failures_hand_over() {
    for name in ["f1_bpp_breakdown", "f2_lemke_breakdown_f3_ok", "f2_lemke_cert_refused_f3_ok"] {
        match same_for_every_configuration(name, &ALL) {
            Outcome::Balanced { .. } => {}
            o => panic!("{name}: {o:?}"),
        }
    }
    // the load resultant of this one lies outside the pressure cone: refused by every configuration
    match same_for_every_configuration("f1_bpp_timeout_others_fail_fast", &ALL) {
        Outcome::Refused("ill-posed", _) => {}
        o => panic!("{o:?}"),
    }
}

// Class H: a plate that does not move (the supports carry the load, |w| < 2e-19) had contact
// fraction 1.0 with symmetry none and 0.0 with xy: one defined value, the same for both.
#[test]
fn class_h_contact_fraction_of_a_plate_that_does_not_move() {
    let cf: Vec<f64> = ["contact_fraction_zero_field_none", "contact_fraction_zero_field_xy"]
        .iter()
        .map(|name| match outcome(&scene(name)) {
            Outcome::Balanced { contact_fraction, .. } => contact_fraction,
            o => panic!("{name}: {o:?}"),
        })
        .collect();
    assert_eq!(cf[0], cf[1], "symmetry none vs xy");
    assert_eq!(cf[0], 0.0, "no pressure anywhere: no contact");
}

// Found by the engine's own differential fuzzer (5000 scenes, seed 5000, ≤ 6 elements per side):
// a slender (L/t ≈ 600) plate clamped on one edge, on a very soft Winkler foundation, in the
// fuzzer's second unit system. The support reaction R_f − K_f v − A_fᵀ r sums terms ~3e6 times
// the load, so its round-off (64 ε Σ|terms| = 4e-8 of the load) exceeds 1e-8: the summary totals
// miss the load by 1.1e-8, which is the arithmetic, not the solution. The certificate accepts it
// only within that stated allowance (solve.balance.roundoff_floor), and every configuration
// agrees.
#[test]
fn fuzz_finding_support_sum_roundoff_is_within_its_allowance() {
    let s = scene("support_roundoff_clamped_slender");
    let a = analyse(&s).expect("certified");
    let b = a.balance;
    assert!(b.roundoff_floor > 1e-8, "the allowance this case is about: {:e}", b.roundoff_floor);
    assert!(b.force.abs() <= 1e-9 * b.total_load_scale + b.roundoff_floor * b.total_load_scale);
    assert!(b.relative <= tensionless::certificate::CERT_BALANCE);
    // and no configuration disagrees (reactions to 1e-8 of their maximum)
    for f in ALL {
        let mut c = s.clone();
        c.solver.formulation = f;
        let r = analyse(&c).expect("certified").fields.r;
        let rmax = a.fields.r.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let d = r.iter().zip(&a.fields.r).fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
        assert!(d <= 1e-8 * rmax, "{f:?}: {d:e}");
    }
}

// Issue 10, item 2 ("the raft"): formulation 2 + Lemke on a free 6 m × 4 m raft broke down after
// 8 pivots — after refactoring the basis (κ∞ ≈ 5e8 in equilibrated units) a basic value was
// −1.2e-6 relative, inside the forward-error bound of the fresh solve, and Lemke called the path
// lost. Now such values are zero to working precision (lcp::lemke, ROUNDOFF_GAMMA): formulation
// 2 itself solves it (439 pivots), no hand-over, and the answer equals formulation 3's to 1e-8
// (u relative to max |u|, r relative to max r: two routes through one discrete problem, each
// recomputed on its contact set by the same active-set solve, so they agree to round-off; 1e-8
// is the issue's bound).
#[test]
fn issue_10_raft_formulation_2_with_lemke_is_solved_by_formulation_2() {
    let s = scene("raft_f2_lemke");
    let a = analyse(&s).expect("certified");
    assert_eq!(a.formulation, Some(tensionless::formulation::Formulation::F2), "{}", a.reason);
    assert!(!a.reason.contains("fallback"), "{}", a.reason);
    let sol = a.outcome.as_ref().and_then(|o| o.solution.as_ref()).expect("an LCP was solved");
    assert_eq!(sol.solver, tensionless::lcp::SolverKind::Lemke);
    let mut s3 = s.clone();
    s3.solver.formulation = FormulationChoice::F3;
    let b = analyse(&s3).expect("certified");
    let rel = |x: &[f64], y: &[f64]| {
        let m = y.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
        x.iter().zip(y).fold(0.0_f64, |a, (p, q)| a.max((p - q).abs())) / m
    };
    assert!(rel(&a.fields.u, &b.fields.u) <= 1e-8, "u: {:e}", rel(&a.fields.u, &b.fields.u));
    assert!(rel(&a.fields.r, &b.fields.r) <= 1e-8, "r: {:e}", rel(&a.fields.r, &b.fields.r));
    // and the default solver choice for formulation 2 agrees too
    let mut sd = s.clone();
    sd.solver.lcp = LcpChoice::Auto;
    let d = analyse(&sd).expect("certified");
    assert_eq!(d.formulation, Some(tensionless::formulation::Formulation::F2), "{}", d.reason);
    assert!(rel(&d.fields.r, &b.fields.r) <= 1e-8);
}

// Fuzz findings of 2026-12-18 (`tensionless fuzz --scenes 6000 --seed 123456 --max-elements 6`,
// tests/data/regressions/README.md): a point load exactly on a simply supported edge, on a soft
// foundation (k·L⁴/D ≈ 1e-3). In the fuzzer's second unit system the load's reference coordinate
// came out 1 − O(ε) instead of 1, ~ε of the load reached free nodes, and the soft foundation
// turned that into deflections up to 2.2e-5 of max |w| that depended on the units. Now points
// within `model::ON_SIDE` of an element side are snapped onto it. The test reruns the fuzzer's
// own classifier on each shrunk scene with the scene's second unit system (Units::random of the
// seed in the file name): all 12 runs (F1/F2/F3 × Lemke/BPP × two unit systems) must agree to
// the fuzzer's field tolerance (1e-6 relative, with the round-off floors of
// fuzz::field_floors), as every other scene of that campaign did.
#[test]
fn fuzz_finding_load_on_a_supported_edge_is_unit_independent() {
    use tensionless::fuzz::{evaluate, Class, Config, Units};
    for seed in ["8e71486631fe2eb1", "df7952a135579789", "d1383e3b65c68557"] {
        let s = scene(&format!("load_on_support_units_{seed}"));
        let seed = u64::from_str_radix(seed, 16).unwrap();
        let report = evaluate(seed, &s, Units::random(seed), &Config::all());
        assert_ne!(report.class, Class::Disagree, "{seed:x}: {} {}", report.kind, report.detail);
    }
}
// Fuzz findings of 2026-12-18 once the generator drew `foundation.pressure = "constant"` and
// `"constant-collocation"` (`tensionless fuzz --scenes 1000 --seed 777 --max-elements 6`: 124 of
// 1000 scenes panicked): with one pressure unknown per element, the ordering of the saddle
// matrix looked up each contact row's anchor DOFs as if the row were a contact *node*
// (`model.contact_nodes[c]`), out of bounds when supports leave fewer contact vertices than
// elements (here a 2 × 2 plate supported on all four edges). Now a per-element row is anchored
// to its element's DOFs. And the fuzzer's own balance check integrated every pressure as
// vertex-bilinear (same out-of-bounds, or a wrong balance). GOAL: all 12 runs certified and in
// agreement (the fuzzer's classifier and tolerances, docs/robustness.md §6).
#[test]
fn fuzz_finding_constant_pressure_on_a_supported_plate_is_solved() {
    use tensionless::fuzz::{evaluate, Class, Config, Units};
    let s = scene("constant_pressure_supported_panic");
    let seed = 0x52aa56b7b86a3783u64;
    let report = evaluate(seed, &s, Units::random(seed), &Config::all());
    assert_eq!(report.class, Class::Agree, "{}: {}", report.kind, report.detail);
}
