//! Decide once, then run (issue 27 item 4): the plan built before anything is assembled
//! ([`tensionless::run::Plan`]) is the path the run takes.
//!
//! GOAL: on one scene per route — the paper's reference path (ex33-center: a free plate, so
//! formulation 3), the same scene with bilateral contact (no LCP), the L-shaped raft (more than
//! 800 contact nodes on Winkler springs: the sparse active set from a coarse mesh's contact set),
//! the §3.2 half-space by its dense condensed T and, requested, by FFT — the plan's route,
//! formulation, representation of T, symmetry and start are what the run's records show: the
//! solver record that exists (`active_set`, `matrix_free`, an LCP outcome or none), the formulation
//! that answered, `solve.reason` beginning with the plan's reason, and the memory the run was
//! admitted with equal to the plan's estimate (bit for bit: one computation). A route the scene
//! asks for and cannot use is refused by the plan, before any solve, with the same error from
//! `run::plan` (what `tensionless check` prints) as from `run::analyse`.
//!
//! No tolerances: every comparison is of discrete choices or of the same number.

use tensionless::formulation::Formulation;
use tensionless::run::plan::{Flexibility, Route, Start};
use tensionless::run::{analyse_on, HalfSpacePath, Options};
use tensionless::scene::Scene;

fn example(name: &str, edit: impl Fn(String) -> String) -> Scene {
    let text = tensionless::scene::examples::get(name).expect("built-in scene");
    Scene::from_toml_str(&edit(text.to_string())).expect("valid scene")
}

fn quiet() -> Options {
    Options { quiet: true, ..Options::default() }
}

/// Runs `scene` on `path`, checks that the run followed its plan, and returns the analysis.
fn runs_as_planned(name: &str, scene: &Scene, path: HalfSpacePath) -> tensionless::run::Analysis {
    let a = analyse_on(scene, &quiet(), path).unwrap_or_else(|e| panic!("{name}: {e}"));
    let p = &a.plan;
    let plans = tensionless::run::plan(scene, &quiet()).expect("the plan of a valid scene");
    if path == HalfSpacePath::Auto {
        assert_eq!(plans.len(), 1, "{name}: one plan without cases");
        assert_eq!(&plans[0].1, p, "{name}: `check` plans what `run` executes");
    }
    assert!(
        a.reason.contains(&p.reason),
        "{name}: solve.reason {:?} omits the plan's reason {:?}",
        a.reason,
        p.reason
    );
    assert_eq!(
        (a.estimate.assembly, a.estimate.factorization),
        (p.estimate.assembly, p.estimate.factorization),
        "{name}: the run is admitted with the plan's estimate"
    );
    assert_eq!(p.symmetry, a.model.mirror.name(), "{name}: the plan's symmetry is the model's");
    assert_eq!(a.matrix_free.is_some(), p.route == Route::MatrixFree, "{name}: matrix-free record");
    assert_eq!(a.active_set.is_some(), p.route == Route::ActiveSet, "{name}: active-set record");
    assert_eq!(a.system.T_op.is_some(), p.flexibility == Flexibility::Fft, "{name}: T by FFT");
    if p.route == Route::Linear {
        assert!(a.formulation.is_none() && a.outcome.is_none() && !p.tensionless, "{name}: no LCP");
    }
    a
}

#[test]
fn the_plan_is_the_path_the_run_takes_on_every_route() {
    // the paper's §3.3 plate: free, so formulation 3 on auto; a quarter by symmetry
    let s = example("ex33-center", |t| t);
    let a = runs_as_planned("ex33-center", &s, HalfSpacePath::Auto);
    let p = &a.plan;
    assert_eq!(
        (p.route, p.flexibility, p.start, p.factorizations),
        (Route::Reference, Flexibility::Sparse, Start::Bilateral, 2)
    );
    assert_eq!((p.formulation, p.symmetry), (Some(Formulation::F3), "xy"));
    assert_eq!(a.formulation, p.formulation, "no fallback on the paper's scene");
    assert!(a.outcome.is_some(), "the plate lifts off: an LCP was solved");

    // the same plate, bilateral: one linear solve
    let s = example("ex33-center", |t| t.replace("contact = \"tensionless\"", "contact = \"bilateral\""));
    let a = runs_as_planned("ex33-center bilateral", &s, HalfSpacePath::Auto);
    assert_eq!((a.plan.route, a.plan.start, a.plan.factorizations), (Route::Linear, Start::None, 1));

    // a real raft with 1825 contact nodes on Winkler springs: the sparse active set, started
    // from the contact set of the same raft on coarser meshes, one factorization admitted
    let s = example("raft-l", |t| t);
    let a = runs_as_planned("raft-l", &s, HalfSpacePath::Auto);
    let p = &a.plan;
    assert_eq!(
        (p.route, p.start, p.factorizations, p.formulation),
        (Route::ActiveSet, Start::CoarseMesh, 1, Some(Formulation::F2))
    );
    assert_eq!(a.formulation, Some(Formulation::F2));

    // the §3.2 half-space: the dense condensed T below 1000 contact nodes, FFT when requested
    let s = example("ex32-point-g300", |t| t);
    let a = runs_as_planned("ex32-point-g300 dense", &s, HalfSpacePath::Auto);
    assert_eq!((a.plan.route, a.plan.flexibility), (Route::Reference, Flexibility::Dense));
    let a = runs_as_planned("ex32-point-g300 matrix-free", &s, HalfSpacePath::MatrixFree);
    assert_eq!(
        (a.plan.route, a.plan.flexibility, a.plan.formulation),
        (Route::MatrixFree, Flexibility::Fft, Some(Formulation::F2))
    );
}

#[test]
fn a_route_the_scene_cannot_use_is_refused_by_the_plan_before_any_solve() {
    // the sparse active-set solver needs Winkler springs (a sparse T)
    let s = example("ex32-point-g300", |t| format!("{t}\n[solver]\nlcp = \"active-set\"\n"));
    let planned = tensionless::run::plan(&s, &quiet()).expect_err("refused by the plan");
    let Err(run) = tensionless::run::analyse_with(&s, &quiet()) else {
        panic!("the run solved a refused scene")
    };
    assert!(matches!(planned, tensionless::Error::Unsupported(_)), "{planned}");
    assert_eq!(planned.to_string(), run.to_string());
    assert!(planned.to_string().contains("foundation.model = \"winkler\""), "{planned}");
}
