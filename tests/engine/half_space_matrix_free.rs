//! Issue 9, item 3(b): the matrix-free half-space path (src/formulation/matrix_free.rs: T by FFT
//! convolution, formulation 2's LCP on the pressures by a primal–dual active set with projected
//! conjugate gradients) against the dense condensed path (src/formulation/condensed.rs,
//! formulation 3 + the LCP solver + the active-set polish).
//!
//! Goal: the same solution — reactions and displacements to 1e-8 relative to their maxima, the
//! same contact set — on moderate grids: the paper's §3.2 scene (free Kirchhoff plate, central
//! point load, γ = 300) on quarter meshes 12 × 12 and 24 × 24 (full-plate count), γ = 30 with
//! an off-centre load on the full plate (symmetry none: three rigid modes), a Mindlin plate
//! under a patch load, and a bilateral contact.
//!
//! Tolerance 1e-8: the matrix-free inner solves stop at a gap residual of 1e-13 of ‖H̃‖ and both
//! paths are certified to 1e-9; the difference is that of two certified solutions of a problem
//! whose reactions have a condition number of about 1e4 (measured differences ≤ 1e-10, printed
//! with `--nocapture`).

use tensionless::run::{analyse_on, HalfSpacePath, Options};
use tensionless::scene::Scene;

fn g300(n: usize, extra: &str) -> Scene {
    let text = tensionless::scene::examples::get("ex32-point-g300").expect("built-in scene");
    let text = text.replace("nx = 12", &format!("nx = {n}")).replace("ny = 12", &format!("ny = {n}"));
    let text = format!("{text}{extra}");
    Scene::from_toml_str(&text).expect("valid scene")
}

fn rel(a: &[f64], b: &[f64]) -> f64 {
    let s = b.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / s
}

fn compare(name: &str, scene: &Scene) {
    let o = Options::default();
    let d = analyse_on(scene, &o, HalfSpacePath::Dense).expect("dense path solves");
    let m = analyse_on(scene, &o, HalfSpacePath::MatrixFree).expect("matrix-free path solves");
    assert!(m.matrix_free.is_some() && d.matrix_free.is_none(), "{name}: the paths requested were used");
    let (dr, du) = (rel(&m.fields.r, &d.fields.r), rel(&m.fields.u, &d.fields.u));
    let r_max = d.fields.r.iter().fold(0.0_f64, |a, &v| a.max(v));
    let set = |r: &[f64]| r.iter().map(|&v| v > 1e-9 * r_max).collect::<Vec<_>>();
    let info = m.matrix_free.as_ref().unwrap();
    println!(
        "{name}: n_c {}, reactions {dr:.2e}, displacements {du:.2e}; {} active sets, {} CG iterations",
        d.fields.r.len(),
        info.outer,
        info.inner
    );
    assert!(dr <= 1e-8 && du <= 1e-8, "{name}: reactions differ by {dr:e}, displacements by {du:e}");
    assert_eq!(set(&m.fields.r), set(&d.fields.r), "{name}: the contact sets differ");
}

#[test]
fn matrix_free_equals_dense_paper_scene_quarter() {
    compare("ex32-point-g300 12×12", &g300(12, ""));
    compare("ex32-point-g300 24×24", &g300(24, ""));
}

#[test]
fn matrix_free_equals_dense_full_plate_off_centre() {
    let mut s = g300(16, "");
    s.mesh.symmetry = tensionless::scene::Symmetry::None;
    s.foundation.young /= 10.0; // γ = 30
    if let tensionless::scene::Load::Point { x, y, .. } = &mut s.loads[0] {
        *x = 0.3;
        *y = -0.2;
    }
    compare("full plate, γ = 30, load at (0.3, −0.2)", &s);
}

#[test]
fn matrix_free_equals_dense_mindlin_patch_and_bilateral() {
    let mut s = g300(16, "");
    s.plate.theory = tensionless::scene::Theory::Mindlin;
    s.plate.thickness = 0.2;
    s.plate.young /= 1000.0; // D unchanged
    s.loads = vec![tensionless::scene::Load::Patch { x: [-0.25, 0.25], y: [-0.25, 0.25], pressure: 4.0 }];
    compare("Mindlin, central patch", &s);
    s.foundation.contact = tensionless::scene::Contact::Bilateral;
    compare("Mindlin, central patch, bilateral", &s);
}
