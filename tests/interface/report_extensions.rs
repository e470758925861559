//! Result keys added by issue 10 (items 3, 5, 6 and class H of the differential-fuzz
//! regressions): the tension zone of a bilateral foundation, ν = 0.5 for the half-space, the
//! rigid-plate settlement of a rectangle, and a contact fraction that does not count round-off
//! deflections as contact. The keys are documented in docs/scenes.md.

use tensionless::assembly::System;
use tensionless::foundation::half_space;
use tensionless::model::Model;
use tensionless::report::RunResult;
use tensionless::run::run;
use tensionless::scene::{examples, Contact, Scene, Symmetry};

fn example(name: &str) -> Scene {
    Scene::from_toml_str(examples::get(name).unwrap()).unwrap()
}

fn regression(name: &str) -> Scene {
    let path = format!("{}/tests/data/regressions/{name}", env!("CARGO_MANIFEST_DIR"));
    Scene::from_file(&path).unwrap()
}

// ---------------------------------------------------------------------------------------------
// Item 3: bilateral results show the tension.

/// Goal: ex33 on a bilateral Winkler foundation reports its tensile reactions: a negative
/// `min_reaction` (the −0.435 of the issue), a tension zone of positive area (where w < 0),
/// shown in the text summary, the VTK and the contact map; the same scene tensionless reports
/// `min_reaction` ≥ 0 and no tension.
#[test]
fn ex33_bilateral_reports_the_tension_zone() {
    let mut s = example("ex33-center");
    s.foundation.contact = Contact::Bilateral;
    let r = run(&s).unwrap();
    let u = &r.summary;
    println!(
        "ex33 bilateral: min reaction {:.6}, tension area {:.6} ({:.2} %), contact fraction {:.6}",
        u.min_reaction,
        u.tension_area,
        100.0 * u.tension_fraction,
        u.contact_fraction
    );
    assert!((u.min_reaction + 0.4352).abs() < 1e-3, "min reaction {}", u.min_reaction);
    assert!(u.tension_area > 0.0 && u.tension_area < 1.0);
    assert!((u.tension_fraction - u.tension_area / (s.plate.lx * s.plate.ly)).abs() < 1e-14);
    // the tension zone is where the deflection is negative: every lifted vertex is inside it
    let g = &r.grid;
    let t = tensionless::report::contour::tension_indicator(g);
    for (k, (tk, wk)) in t.iter().zip(&g.w).enumerate() {
        assert_eq!(*tk > 0.0, *wk < 0.0, "vertex {k}: w = {wk}");
    }
    // the bilateral foundation is attached everywhere: contact everywhere it carries pressure
    assert!((u.contact_fraction - 1.0).abs() < 1e-12);
    // reports
    let text = tensionless::report::text::summary(&r);
    assert!(text.contains("tension   area") && text.contains("min -4.35"), "{text}");
    let vtk = tensionless::report::vtk::to_vtk(g, "t", Default::default()).unwrap();
    assert!(vtk.contains("SCALARS tension double 1") && vtk.contains("SCALARS tension_indicator double 1"));
    let svg = tensionless::report::svg::contact_map_svg(&r);
    assert!(svg.contains("tension fraction"), "tension zone on the map");
    let json = tensionless::report::json::to_json(&r);
    assert!(json["summary"]["min_reaction"].as_f64().unwrap() < 0.0);
    assert!(json["summary"]["tension_area"].as_f64().unwrap() > 0.0);

    let tl = run(&example("ex33-center")).unwrap();
    assert_eq!(tl.summary.min_reaction, 0.0);
    assert_eq!((tl.summary.tension_area, tl.summary.tension_fraction), (0.0, 0.0));
    assert!(!tensionless::report::svg::contact_map_svg(&tl).contains("tension fraction"));
}

/// Goal: a bilateral half-space reads the tension zone from the reaction's sign.
#[test]
fn bilateral_half_space_tension_is_the_negative_reaction() {
    let mut s = example("ex32-point-g300");
    s.foundation.contact = Contact::Bilateral;
    let r = run(&s).unwrap();
    let g = &r.grid;
    let t = tensionless::report::contour::tension_indicator(g);
    let negative = g.reaction.iter().filter(|&&x| x < 0.0).count();
    println!(
        "ex32-point-g300 bilateral: min reaction {:.4e}, tension fraction {:.4}, {negative} vertices with r < 0",
        r.summary.min_reaction, r.summary.tension_fraction
    );
    assert!(negative > 0 && r.summary.min_reaction < 0.0 && r.summary.tension_fraction > 0.0);
    for (tk, rk) in t.iter().zip(&g.reaction) {
        assert_eq!(*tk > 0.0, *rk < 0.0);
    }
}

// ---------------------------------------------------------------------------------------------
// Item 5: ν = 0.5 for the half-space.

/// Goal: ν_b = 0.5 (undrained clay) is accepted for the half-space (not for the plate, and not
/// beyond 0.5), and Boussinesq's T ∝ (1 − ν_b²) holds exactly: the rigid-punch settlement at
/// ν_b = 0.5 is 0.75 × the one at ν_b = 0, and the whole solution at (E_b, 0.5) equals the one at
/// (E_b / 0.75, 0).
#[test]
fn half_space_poisson_one_half() {
    let base = example("ex32-uniform-g30");
    let with = |young: f64, nu: f64| {
        let mut s = base.clone();
        s.foundation.young = young;
        s.foundation.poisson = nu;
        s
    };
    let e = base.foundation.young;
    let half = run(&with(e, 0.5)).unwrap();
    let zero = run(&with(e, 0.0)).unwrap();
    let (hh, hz) = (half.model.half_space.unwrap(), zero.model.half_space.unwrap());
    let ratio = hh.rigid_punch_settlement / hz.rigid_punch_settlement;
    println!("rigid punch settlement ν = 0.5 / ν = 0: {ratio:.15}");
    assert!((ratio - 0.75).abs() < 1e-12);
    assert!((hh.rigid_settlement / hz.rigid_settlement - 0.75).abs() < 1e-14, "eq. 37");
    // the same half-space stiffness E/(1 − ν²): the same solution
    let same = run(&with(e / 0.75, 0.0)).unwrap();
    let d = half.grid.w.iter().zip(&same.grid.w).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    let scale = half.grid.w.iter().fold(0.0f64, |a, &v| a.max(v.abs()));
    println!("max |w(E, 0.5) − w(E/0.75, 0)| = {d:.2e} of {scale:.3e}");
    assert!(d <= 1e-9 * scale);
    // still refused: ν > 0.5 or < 0 for the half-space, ν = 0.5 for the plate
    for nu in [0.5000001, -0.01] {
        let err = with(e, nu).validate().unwrap_err();
        assert_eq!(err.key, "foundation.poisson");
        assert!(err.message.contains("0 ≤ ν ≤ 0.5"), "{}", err.message);
    }
    let mut plate = with(e, 0.5);
    plate.plate.poisson = 0.5;
    assert_eq!(plate.validate().unwrap_err().key, "plate.poisson");
}

// ---------------------------------------------------------------------------------------------
// Item 6: γ and W_r for rectangles.

/// The rigid-punch coefficient c = W E_b √A / ((1 − ν_b²) P) of the engine's own T on a free
/// lx × ly plate meshed nx × ny (quarter model), A = lx ly; for a square √A = 2a = B, so c is
/// the coefficient of eq. (37) (0.913 there).
fn punch_coefficient(lx: f64, ly: f64, nx: usize, ny: usize) -> f64 {
    let mut s = example("ex32-uniform-g30");
    s.plate.lx = lx;
    s.plate.ly = ly;
    s.mesh.nx = nx;
    s.mesh.ny = ny;
    s.mesh.symmetry = Symmetry::Xy;
    let model = Model::new(&s);
    let sys = System::assemble(&model, &s);
    let k = half_space::rigid_punch_stiffness(&sys.T, &sys.weights, model.mirror.copies());
    let (e, nu) = (s.foundation.young, s.foundation.poisson);
    e * (lx * ly).sqrt() / ((1.0 - nu * nu) * k)
}

/// Goal: the punch of the engine's T on the square, at three meshes, against eq. (37). The
/// discrete coefficient decreases monotonically at order ≈ 1 toward 0.8678 (the converged value
/// of this T, docs/method/foundations.md §5.8), not toward eq. (37)'s 0.913: the gap to 0.913
/// is the approximate constant of Gorbunov-Possadov's solution, not a discretization error.
/// Tolerances from the observed convergence: the Richardson limit lies within the last
/// difference of the sequence of 0.86783.
#[test]
fn rigid_punch_on_the_square_converges() {
    let meshes = [8usize, 16, 32];
    let cs: Vec<f64> = meshes.iter().map(|&n| punch_coefficient(2.0, 2.0, n, n)).collect();
    for (n, c) in meshes.iter().zip(&cs) {
        println!("square {n:>2} × {n:<2}: c_h = {c:.6}, c_h / 0.913 = {:.5}", c / 0.913);
    }
    assert!(cs.windows(2).all(|w| w[1] < w[0]), "monotone decrease");
    let (d1, d2) = (cs[0] - cs[1], cs[1] - cs[2]);
    let p = (d1 / d2).log2();
    let rich = cs[2] - d2 / (2f64.powf(p) - 1.0);
    println!("observed order {p:.3}, Richardson limit {rich:.5} (eq. 37: 0.913)");
    assert!((0.8..1.2).contains(&p), "order {p}");
    assert!((rich - 0.86783).abs() < d2, "Richardson {rich} vs 0.86783 (last difference {d2:.2e})");
    assert!(0.913 - cs[2] > 10.0 * d2, "eq. 37 is not the limit of this T");
    // the result reports eq. (37) for the square and the punch beside it
    let r = run(&example("ex32-uniform-g30")).unwrap();
    let h = r.model.half_space.unwrap();
    assert_eq!(h.rigid_settlement_definition, "eq37");
    assert_eq!(h.half_side, 1.0);
    let c12 = punch_coefficient(2.0, 2.0, 12, 12);
    let w_punch = c12 * (1.0 - 0.15f64.powi(2)) * r.summary.total_load / (2.0 * 9.384221078538808);
    assert!((h.rigid_punch_settlement / w_punch - 1.0).abs() < 1e-12);
}

/// Goal: the rectangle's rigid settlement. No tabulated coefficient was sourced, so three
/// checks that hold for the exact punch: the square limit (an aspect ratio of 1 + 1e-9 gives the
/// square's punch), the coefficient c = W E √A/((1 − ν²) P) decreases with the aspect ratio at a
/// fixed area (an elongated punch is stiffer for its area: its capacitance grows), and stays
/// below the disk of the same area, c = √π/2 = 0.8862 (Pólya–Szegő: the disk has the least
/// capacitance for a given area; the Galerkin c_h converges from above, so this holds on the
/// meshes used only because they are fine enough — asserted, not assumed). The result of a
/// rectangle reports the punch, a = √(lx ly)/2 and `rigid_settlement_definition = "punch"`.
#[test]
fn rigid_punch_of_rectangles() {
    let h = 1.0 / 8.0; // element side, the same for every plate
    let mut cs = Vec::new();
    for aspect in [1.0f64, 2.0, 4.0] {
        let (lx, ly) = (2.0 * aspect.sqrt(), 2.0 / aspect.sqrt());
        let (nx, ny) = ((lx / h).round() as usize, (ly / h).round() as usize);
        let (nx, ny) = (nx + nx % 2, ny + ny % 2);
        let c = punch_coefficient(lx, ly, nx, ny);
        println!("aspect {aspect}: {lx:.4} × {ly:.4} on {nx} × {ny}: c = {c:.5}");
        cs.push(c);
    }
    assert!(cs.windows(2).all(|w| w[1] < w[0]), "stiffer per area when elongated: {cs:?}");
    assert!(cs.iter().all(|&c| c < std::f64::consts::PI.sqrt() / 2.0), "below the disk: {cs:?}");
    // square limit
    let (a, b) = (punch_coefficient(2.0, 2.0, 16, 16), punch_coefficient(2.0, 2.0 * (1.0 + 1e-9), 16, 16));
    assert!((a - b).abs() < 1e-8 * a);
    // the result
    let mut s = example("ex32-uniform-g30");
    s.plate.lx = 4.0;
    s.mesh.nx = 24;
    let r: RunResult = run(&s).unwrap();
    let info = r.model.half_space.unwrap();
    println!("4 × 2 plate: {info:?}");
    assert_eq!(info.rigid_settlement_definition, "punch");
    assert_eq!(info.rigid_settlement, info.rigid_punch_settlement);
    assert!((info.half_side - 8f64.sqrt() / 2.0).abs() < 1e-15);
    let d = r.grid.w.iter().fold(0.0f64, |a, &v| a.max(v));
    assert!(d > 0.0 && info.rigid_settlement > 0.0);
}

// ---------------------------------------------------------------------------------------------
// Class H: round-off deflections are not contact.

/// Goal: the class H scenes (a plate whose load goes entirely into its clamped edges: |w| <
/// 2e-19) give the same contact fraction, 0, with symmetry none and xy (they gave 1.0 and 0.0):
/// a vertex is in contact only when its indicator exceeds ε · n times the displacement scale,
/// which includes the foundation's settlement under the load (docs/scenes.md).
#[test]
fn class_h_round_off_deflection_is_not_contact() {
    let mut fractions = Vec::new();
    for f in ["contact_fraction_zero_field_none.toml", "contact_fraction_zero_field_xy.toml"] {
        let r = run(&regression(f)).unwrap();
        let w = r.grid.w.iter().fold(0.0f64, |a, &v| a.max(v.abs()));
        println!(
            "{f}: symmetry {}, max |w| {w:.2e}, contact fraction {}, tension fraction {}, contact vertices {}",
            r.model.symmetry,
            r.summary.contact_fraction,
            r.summary.tension_fraction,
            r.grid.in_contact.iter().filter(|&&c| c).count()
        );
        assert!(w < 1e-18);
        assert!(r.summary.contact_boundary.is_empty());
        assert_eq!(r.summary.tension_fraction, 0.0);
        // the vertex flags agree with the fraction: none is in contact, the clamped edges'
        // vertices (no foundation node, indicator 0) included (post::contact: one indicator)
        let g = &r.grid;
        for k in 0..g.len() {
            assert!(!g.in_contact[k], "vertex {k}");
        }
        fractions.push(r.summary.contact_fraction);
    }
    assert_eq!(fractions, vec![0.0, 0.0]);
}
