//! `run --estimate-error` (issue 12, item 7) on the paper's §3.3 plate (ex33-center).
//!
//! Goal: the estimate of the 20 × 20 run, from the 10 × 10 (and 5 × 5) meshes, brackets the
//! 64 × 64 values of the contact area and the corner deflection: |f₆₄ − f₂₀| ≤ GCI₂₀. The
//! 64 × 64 mesh stands in for the mesh limit (its own distance to the limit is 1.3e-3 of the
//! contact area and 9e-4 of the corner deflection, docs/accuracy-cost.md, far below the GCI).
//! The Mindlin deflection under the point load (the centre probe, the summary's maximum) has no
//! mesh limit: flagged, never estimated.
//! Mesh: the scene's 20 × 20 (quarter model by symmetry), coarse 10 × 10 and 5 × 5; 64 × 64.
//! Tolerance: none beyond the bracket itself (an inequality between two computed numbers).
//! A bare Richardson correction (p = 2, no safety factor) would not bracket here: 10 → 20 is
//! not yet asymptotic (the contact area goes 0.1928, 0.1908, then 0.1931 at 64).

use tensionless::estimate::estimate_error;
use tensionless::run::{run_with, Options};
use tensionless::scene::{examples, Scene};

fn ex33(n: usize) -> Scene {
    let mut s = Scene::from_toml_str(examples::get("ex33-center").unwrap()).unwrap();
    s.mesh.nx = n;
    s.mesh.ny = n;
    s
}

#[test]
fn ex33_center_estimate_brackets_the_64_mesh() {
    let options = Options::default();
    let scene = ex33(20);
    let fine = run_with(&scene, &options).unwrap();
    let reference = run_with(&ex33(64), &options).unwrap();
    let truth = |name: &str| match name {
        "summary.contact_area" => reference.summary.contact_area,
        "probe.corner.w" => reference.probes["corner"].w,
        _ => unreachable!(),
    };
    for levels in [2, 3] {
        let e = estimate_error(&scene, &fine, &options, levels).unwrap();
        assert_eq!(e.meshes.len(), levels);
        assert_eq!(e.meshes[1], [10, 10]);
        for name in ["summary.contact_area", "probe.corner.w"] {
            let q = e.quantities.iter().find(|q| q.name == name).unwrap();
            let err = q.error.unwrap_or_else(|| panic!("{name} not estimated: {q:?}"));
            let miss = (truth(name) - q.values[0]).abs();
            assert!(
                miss <= err,
                "{levels} levels, {name}: |f64 − f20| = {miss:.3e} > estimate {err:.3e} ({q:?})"
            );
            // the estimate is an estimate, not a blanket: within 5× of the actual distance
            assert!(err <= 5.0 * miss, "{levels} levels, {name}: estimate {err:.3e} vs actual {miss:.3e}");
            assert!(!q.order_source.is_empty());
        }
        for name in ["probe.centre.w", "summary.max_deflection", "probe.centre.mx"] {
            let q = e.quantities.iter().find(|q| q.name == name).unwrap();
            assert_eq!((q.error, q.limit), (None, None), "{name}");
            assert!(q.note.contains("no mesh limit"), "{name}: {}", q.note);
        }
    }
    // the estimate goes into the JSON, the summary and the report
    let mut r = fine.clone();
    r.error_estimate = Some(estimate_error(&scene, &fine, &options, 2).unwrap());
    let json = tensionless::report::json::to_json(&r);
    assert!(json["error_estimate"]["quantities"].as_array().is_some_and(|a| !a.is_empty()));
    assert!(tensionless::report::json::to_json(&fine).get("error_estimate").is_none());
    let text = tensionless::report::text::summary(&r);
    assert!(text.contains("summary.contact_area") && text.contains("not estimated"), "{text}");
    let html = tensionless::report::html::run_report_html(&r, &[]);
    assert!(html.contains("Discretization error estimate") && html.contains("probe.corner.w"));
}

#[test]
fn a_mesh_that_cannot_be_halved_is_refused() {
    let scene = ex33(10);
    let fine = run_with(&scene, &Options::default()).unwrap();
    let e = estimate_error(&scene, &fine, &Options::default(), 3).unwrap_err();
    assert!(e.to_string().contains("multiple of 4"), "{e}");
    let e = estimate_error(&scene, &fine, &Options::default(), 4).unwrap_err();
    assert!(e.to_string().contains("2 or 3"), "{e}");
}
