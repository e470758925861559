//! The sparse active-set solver (src/formulation/active_set.rs) against the paper's reference
//! path, formulation 2 / 3 + Lemke (Silva, Silveira & Gonçalves 2001, eqs. 29–35).
//!
//! GOAL: on random small tensionless Winkler scenes — consistent and lumped T, free plates and
//! supported ones, point / patch / uniform loads anywhere including near and on edges and
//! corners (the differential fuzzer's generator, src/fuzz/gen.rs) — the active-set solver
//! returns the same contact set and the same u and r as `formulation = "auto"` (2 for a
//! supported plate, 3 for a free one) with `lcp = "lemke"`.
//!
//! MESH: 2 … 12 elements per side (the generator's default), Mindlin Q8 and Kirchhoff BFS.
//!
//! TOLERANCE: 1e-8 relative (∞-norm of the difference over the ∞-norm of the reference), the
//! issue's requirement. Both answers are the active-set solve of the same saddle-point system
//! on the same contact set (the reference after its polish), factorized differently, so they
//! agree to the round-off of that solve (≈ κ ε); 1e-8 leaves room for κ up to ~1e7. When the
//! final contact set does not restrain the plate's rigid motion the displacement is not unique
//! (the engine warns): there only r is compared.
//!
//! CONTACT SET: nodes with r > `CERT_SIGN` · max r (1e-9, the certificate's sign tolerance).
//!
//! COUNTS: scenes are drawn until 240 of them needed an LCP (the bilateral answer had tension)
//! and were solved by both paths; scenes that either path refuses must be refused by both.

use tensionless::fuzz::gen::{generate, scene_seed, GenOptions};
use tensionless::run::analyse;
use tensionless::scene::{Contact, FormulationChoice, FoundationModel, Interpolation, LcpChoice, Scene};

fn rel_diff(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0_f64, |m, v| m.max(v.abs())).max(f64::MIN_POSITIVE);
    a.iter().zip(b).fold(0.0_f64, |m, (x, y)| m.max((x - y).abs())) / scale
}

/// The same answer, as the tests below define it: the same contact set (r above the certificate's
/// sign tolerance relative to the largest r, as run::contact_restrains_rigid_modes; a degenerate
/// node, r = 0 = g to round-off — seen: 2e-15 against −8e-13 with max r 3.5, constant pressure
/// per element — is on either side), r to 1e-8 relative and u to 1e-8 where `b`'s displacement
/// is unique. `Err` says what differs.
fn same_answer(a: &tensionless::run::Analysis, b: &tensionless::run::Analysis) -> Result<(), String> {
    let set = |r: &[f64]| {
        let rmax = r.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        r.iter().map(|&v| v > tensionless::certificate::CERT_SIGN * rmax).collect::<Vec<_>>()
    };
    if set(&a.fields.r) != set(&b.fields.r) {
        return Err("contact sets differ".into());
    }
    let dr = rel_diff(&a.fields.r, &b.fields.r);
    let unique = b.rigid_rank.is_none_or(|k| k == b.model.rigid_modes.len())
        && tensionless::run::contact_restrains_rigid_modes(&b.model, &b.system, &b.fields.r);
    let du = if unique { rel_diff(&a.fields.u, &b.fields.u) } else { 0.0 };
    if dr > 1e-8 || du > 1e-8 {
        return Err(format!("|Δr| {dr:.2e}, |Δu| {du:.2e}"));
    }
    Ok(())
}

#[test]
fn active_set_equals_lemke_on_random_winkler_scenes() {
    const WANTED: usize = 240;
    let (mut compared, mut free, mut supported, mut consistent, mut lumped) = (0, 0, 0, 0, 0);
    let (mut refused_both, mut iterations_max) = (0, 0);
    let mut failures = Vec::new();
    for index in 0..20_000u64 {
        if compared >= WANTED {
            break;
        }
        let seed = scene_seed(0x5eed_ac71_5e75_0001, index);
        let base: Scene = generate(seed, &GenOptions::default());
        if base.foundation.model != FoundationModel::Winkler
            || base.foundation.contact != Contact::Tensionless
        {
            continue;
        }
        let sparse = base.clone().with_solver(FormulationChoice::Auto, LcpChoice::ActiveSet);
        let reference = base.clone().with_solver(FormulationChoice::Auto, LcpChoice::Lemke);
        let (a, b) = match (analyse(&sparse), analyse(&reference)) {
            (Ok(a), Ok(b)) => (a, b),
            (Err(_), Err(_)) => {
                refused_both += 1;
                continue;
            }
            (Ok(_), Err(e)) => {
                failures
                    .push(format!("{seed:#018x}: the reference failed ({e}) where the active set solved"));
                continue;
            }
            (Err(e), Ok(_)) => {
                failures.push(format!("{seed:#018x}: the active set failed: {e}"));
                continue;
            }
        };
        if b.formulation.is_none() {
            // the bilateral solution was the answer: no LCP, nothing to compare
            assert!(a.active_set.is_none(), "{seed:#018x}: the active-set solver ran without tension");
            continue;
        }
        let info = a.active_set.as_ref().expect("the active-set solver ran");
        if b.outcome.is_none() || a.outcome.is_some() {
            failures.push(format!("{seed:#018x}: the active set handed over ({})", info.diagnosis));
            continue;
        }
        iterations_max = iterations_max.max(info.iterations);
        if let Err(why) = same_answer(&a, &b) {
            failures.push(format!("{seed:#018x}: {why}"));
            continue;
        }
        compared += 1;
        if b.model.rigid_modes.is_empty() {
            supported += 1;
        } else {
            free += 1;
        }
        match base.foundation.interpolation {
            Interpolation::Consistent => consistent += 1,
            Interpolation::Lumped => lumped += 1,
        }
    }
    println!(
        "compared {compared} (free {free}, supported {supported}; consistent {consistent}, lumped {lumped}), \
         refused by both {refused_both}, at most {iterations_max} active-set iterations"
    );
    assert!(failures.is_empty(), "{} failure(s):\n{}", failures.len(), failures.join("\n"));
    assert_eq!(compared, WANTED);
    for (what, n) in
        [("free", free), ("supported", supported), ("consistent", consistent), ("lumped", lumped)]
    {
        assert!(n >= 40, "only {n} {what} scenes among the {compared} compared");
    }
}

/// GOAL: the active set started from the contact set of a coarser mesh (grid sequencing,
/// src/run/coarse.rs, the default) returns the same answer as the active set started from the
/// bilateral solution (`run::Options::coarse_start = false`): the start only chooses where the
/// iteration begins, the LCP's solution is unique in r (and in u when the contact set restrains
/// the rigid motion).
///
/// SCENES: the differential fuzzer's generator with up to 40 elements per side, kept when the
/// coarse level exists (≥ 8 elements per side of the modelled part on the coarse mesh) and the
/// bilateral answer has tension; 24 such scenes, `lcp = "active-set"`.
///
/// TOLERANCE: 1e-8 relative in r and u, as above (two solves of the same saddle-point system on
/// the same contact set, from different factorizations' histories), the same contact set.
#[test]
fn coarse_start_equals_bilateral_start_on_random_winkler_scenes() {
    use tensionless::run::{analyse_with, coarse::coarse_mesh, Options};
    const WANTED: usize = 24;
    let (mut compared, mut predicted, mut fewer) = (0, 0, 0);
    let mut failures = Vec::new();
    let coarse = Options::default();
    let bilateral = Options { coarse_start: false, ..Options::default() };
    for index in 0..20_000u64 {
        if compared >= WANTED {
            break;
        }
        let seed = scene_seed(0xc0a5_5e57_a7e5_0002, index);
        let base: Scene = generate(seed, &GenOptions { max_elements: 40 });
        if base.foundation.model != FoundationModel::Winkler
            || base.foundation.contact != Contact::Tensionless
        {
            continue;
        }
        let scene = base.with_solver(FormulationChoice::Auto, LcpChoice::ActiveSet);
        let model = tensionless::model::Model::new(&scene);
        if scene.validate().is_err() || coarse_mesh(&scene, &model).is_none() {
            continue;
        }
        let (a, b) = match (analyse_with(&scene, &coarse), analyse_with(&scene, &bilateral)) {
            (Ok(a), Ok(b)) => (a, b),
            (Err(_), Err(_)) => continue,
            (a, b) => {
                failures.push(format!("{seed:#018x}: one start failed: {:?} / {:?}", a.err(), b.err()));
                continue;
            }
        };
        if b.formulation.is_none() {
            continue;
        }
        let (ia, ib) = (a.active_set.as_ref().unwrap(), b.active_set.as_ref().unwrap());
        if ia.start.contains("coarser") || ia.start.contains("meshed") {
            predicted += 1;
            fewer += usize::from(ia.iterations <= ib.iterations);
        }
        if let Err(why) = same_answer(&a, &b) {
            failures.push(format!("{seed:#018x}: {why}"));
            continue;
        }
        compared += 1;
    }
    println!("compared {compared}, {predicted} started from a coarse prediction, {fewer} of them with no more iterations");
    assert!(failures.is_empty(), "{} failure(s):\n{}", failures.len(), failures.join("\n"));
    assert_eq!(compared, WANTED);
    // the scenes are kept only where a coarse level exists, so most starts are predictions (a
    // coarse mesh on which nothing lifts off gives none)
    assert!(predicted * 2 >= WANTED, "only {predicted} of {compared} started from a prediction");
}
