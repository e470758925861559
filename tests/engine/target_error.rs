//! `run --target-error` (issue 28 item 3): the engine chooses the mesh.
//!
//! SOURCE: Roache's grid convergence index on the last three meshes of a halving sequence
//! (src/target_error.rs, src/estimate.rs; P. J. Roache, ASME J. Fluids Eng. 116 (1994) 405).
//!
//! GOAL: (1) the chosen mesh meets the target where it matters — against the solution on the
//! mesh 2× finer, every targeted quantity differs from the chosen mesh's by at most the target
//! (relative, as the engine measures it); (2) a target the memory budget cannot reach is
//! refused with the quantity that stops it; (3) the target is parsed as a fraction or a
//! percentage and refused out of range, naming the flag.
//!
//! SCENES: ex31 (§3.1, the beam-like plate on a tensionless Winkler soil, end moments; Mindlin),
//! and ex32-uniform-g30 (§3.2, a Kirchhoff plate on a tensionless half-space, uniform load).
//! TOLERANCE: the target itself (2 %): the GCI with F_s = 1.25 is meant to bound the error of
//! the chosen mesh; the 2× finer solution is an independent, finer reference.

use tensionless::run::Options;
use tensionless::scene::Scene;
use tensionless::target_error::{parse_target, run_to_target};

fn example(name: &str) -> Scene {
    Scene::from_toml_str(tensionless::scene::examples::get(name).expect("built-in scene"))
        .expect("valid scene")
}

fn quiet() -> Options {
    Options { quiet: true, ..Options::default() }
}

/// Runs `name` to `target`, then solves the mesh 2× finer and compares every targeted quantity.
fn meets_target_against_a_finer_mesh(name: &str, target: f64) {
    let scene = example(name);
    let (r, record) = run_to_target(&scene, &quiet(), target).unwrap_or_else(|e| panic!("{name}: {e}"));
    let [nx, ny] = record.chosen;
    assert_eq!((r.model.nx, r.model.ny), (Some(nx), Some(ny)), "{name}: the result names the chosen mesh");
    assert!(
        record.meshes.len() >= 3 && record.quantities.iter().all(|q| q.relative <= target),
        "{name}: {record:?}"
    );
    let mut finer = scene.clone();
    finer.mesh.nx = 2 * nx;
    finer.mesh.ny = 2 * ny;
    let f = tensionless::run::run_with(&finer, &quiet()).expect("the 2× finer mesh solves");
    for q in &record.quantities {
        let reference = tensionless::estimate::value_of(&f, &q.name).expect("the same quantity");
        // relative to the engine's scale of the quantity: max(|value|, its class scale)
        let achieved = (reference - q.value).abs() / q.scale;
        println!(
            "{name} {nx}×{ny}: {} = {:.6e}, 2× finer {reference:.6e}: {:.3} % (estimated {:.3} %)",
            q.name,
            q.value,
            100.0 * achieved,
            100.0 * q.relative
        );
        assert!(
            achieved <= target,
            "{name}: {} moved by {:.3} % on the 2× finer mesh, target {:.3} %",
            q.name,
            100.0 * achieved,
            100.0 * target
        );
    }
}

#[test]
fn target_error_is_met_against_the_2x_finer_mesh_ex31() {
    meets_target_against_a_finer_mesh("ex31", 0.02);
}

#[test]
fn target_error_is_met_against_the_2x_finer_mesh_ex32_uniform() {
    meets_target_against_a_finer_mesh("ex32-uniform-g30", 0.02);
}

#[test]
fn an_unreachable_target_is_refused_naming_the_quantity() {
    // 1e-5 on a 24 MiB budget: the guard ends the sequence long before
    let options = Options { memory_budget: 24 << 20, ..quiet() };
    let e = run_to_target(&example("ex31"), &options, 1e-5).expect_err("unreachable");
    let msg = e.to_string();
    assert!(matches!(e, tensionless::Error::Resource(_)), "{msg}");
    assert!(msg.contains("not reached") && (msg.contains("summary.") || msg.contains("probe.")), "{msg}");
}

#[test]
fn the_target_is_a_fraction_or_a_percentage_in_range() {
    assert_eq!(parse_target("0.5%").unwrap(), 0.005);
    assert_eq!(parse_target("0.02").unwrap(), 0.02);
    for bad in ["abc", "0", "150%", "-1%", "NaN"] {
        let e = parse_target(bad).expect_err(bad);
        assert!(matches!(&e, tensionless::Error::Scene(s) if s.key == "--target-error"), "{bad}: {e}");
    }
}
