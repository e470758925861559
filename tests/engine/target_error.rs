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
fn meets_target_against_a_finer_mesh(name: &str, target: f64) -> tensionless::target_error::TargetOut {
    meets_target_with(name, target, tensionless::target_error::Sequence::Auto)
}

/// [`meets_target_against_a_finer_mesh`] with the sequence `sequence`; returns the record.
fn meets_target_with(
    name: &str,
    target: f64,
    sequence: tensionless::target_error::Sequence,
) -> tensionless::target_error::TargetOut {
    let scene = example(name);
    let (r, record) = tensionless::target_error::run_to_target_with(&scene, &quiet(), target, sequence)
        .unwrap_or_else(|e| panic!("{name}: {e}"));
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
    record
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
fn target_error_by_the_contraction_is_met_against_the_2x_finer_mesh_ex33() {
    // ex33-center (§3.3: a free Mindlin plate on a tensionless Winkler soil, central point
    // load; the corner lifts off), uniform sequence, 1 %: the lifted corner's deflection and the
    // contact area converge faster than the band allows on 8², 16², 32² (p̂ = 4.2 and 3.6 >
    // 1.1 · 2), so three meshes give no number; the four meshes 4² … 32² contract (ratios 0.47,
    // 0.055 and 0.24, 0.08 per halving) and the contraction bound 1.25 |d₁| (ρ* = 1/2, p_lo = 1)
    // is 0.78 % and 0.20 %. Measured against the 2× finer mesh (64²) the corner moved 0.19 %.
    // Time: 0.2 s in --release (load ≈ 7).
    let record = meets_target_with("ex33-center", 0.01, tensionless::target_error::Sequence::Uniform);
    assert_eq!(record.chosen, [32, 32], "{record:?}");
    assert!(record.quantities.iter().any(|q| q.order_source == "geometric"), "{record:?}");
}

// ---------------------------------------------------------------------------------------------
// The bound of a sequence (src/target_error.rs `combine`, src/estimate.rs `geometric`) on
// values given in closed form, so that the true error is known exactly.
//
// DERIVATION: on h = 1/64, 1/32, 1/16, 1/8 (finest first) the differences d_j = f_j − f_{j+1}
// of f(h) = f∞ + c h^p contract by exactly ρ = 2^−p, and the true error of the finest value is
// the series' remainder |d₁| ρ/(1 − ρ). The band is the tensionless contact's [1, 2].
// TOLERANCE: 1e-12 relative (a few operations on numbers of order 1).

const H: [f64; 4] = [1.0 / 64.0, 1.0 / 32.0, 1.0 / 16.0, 1.0 / 8.0];
const BAND: [f64; 2] = [1.0, 2.0];

#[test]
fn differences_that_do_not_shrink_get_no_bound() {
    // f = 1 + c·log₂(1/(8h)) with c = 0.002: every halving adds c, the behaviour of a
    // log-singular value (a Mindlin deflection under a point load), which has no limit, so no
    // finite bound is true. The two-grid GCI of the finest pair, F_s |d₁|/(2^p_lo − 1) = 3c =
    // 0.6 %, is below a 1 % target: the rule without the shrinking test stopped here. Growing
    // differences (0.5 c · 1.5^k toward the fine end: 3|d₁| = 0.51 %) likewise. And tiny ones
    // that grow tenfold per halving, the contact area of ex32-point-g30 on 4² … 32² (the whole
    // plate to 10⁻⁶ until the corners lift off from 64² on, 0.16 % below: 3|d₁| would be
    // 5·10⁻⁶): above the noise floor (10⁻⁸ of the scale), so refused too. Each gets no number
    // and says why. Time: < 1 ms.
    use tensionless::target_error::{sequence_estimate, NOISE_FLOOR};
    let c = 0.002;
    let constant: Vec<f64> = H.iter().map(|h| 1.0 + c * (1.0 / (8.0 * h)).log2()).collect();
    let growing: Vec<f64> = (0..4).map(|k| 1.0 + 0.5 * c * (1.5_f64.powi(4 - k) - 1.0)).collect();
    let area = vec![4.0 - 7.13e-6, 4.0 - 6.08e-7, 4.0 - 4.64e-8, 4.0];
    for (f, scale) in [(constant, 1.0), (growing, 1.0), (area, 4.0)] {
        let two = tensionless::estimate::estimate(&H[..2], &f[..2], BAND, 1e-14);
        assert!(two.error.unwrap() < 0.01 * scale, "the two-grid GCI alone would meet 1 %: {two:?}");
        let q = sequence_estimate(&H, &f, BAND, NOISE_FLOOR * scale);
        assert_eq!((q.status.as_str(), q.error), ("not in the asymptotic range", None), "{f:?}: {q:?}");
        assert!(q.note.contains("do not shrink"), "{}", q.note);
    }
}

#[test]
fn a_slow_contraction_is_bounded_by_its_measured_ratio() {
    // f = 1 + h^0.3: p̂ = 0.3 < 0.9 p_lo, outside the band; the differences contract by
    // ρ = 2^−0.3 = 0.812, slower than p_lo allows, and the true error is |d₁| ρ/(1 − ρ) = 4.3 |d₁|
    // — above the two-grid GCI 3 |d₁|. The contraction bound takes the measured ρ: F_s = 1.25
    // times the true error, exactly. Time: < 1 ms.
    let f: Vec<f64> = H.iter().map(|h| 1.0 + h.powf(0.3)).collect();
    let q = tensionless::target_error::sequence_estimate(&H, &f, BAND, 0.0);
    let truth = f[0] - 1.0;
    assert_eq!((q.status.as_str(), q.order_source.as_str()), ("estimated", "geometric"), "{q:?}");
    assert!((q.error.unwrap() - 1.25 * truth).abs() <= 1e-12 * truth, "{q:?}, true {truth}");
    assert!(3.0 * (f[1] - f[0]) < truth, "the two-grid GCI would be too small here");
    assert!((q.order.unwrap() - 0.3).abs() < 1e-9, "{q:?}");
}

#[test]
fn a_fast_contraction_is_bounded_at_the_slowest_order_and_a_sign_change_is_not_a_contraction() {
    // f = 1 + h³: p̂ = 3 > 1.1 · 2, outside the band; the differences contract by 1/8, but the
    // bound takes ρ* = max(1/8, 2^−p_lo) = 1/2: 1.25 |d₁| (the three-mesh GCI with p = p_lo),
    // ≥ the true error |d₁|/7. With the sign of the coarsest difference flipped
    // (f₄ = 1 + h₃³ − 3 (h₄³ − h₃³)), the four values show no monotone contraction and the
    // two-grid GCI is used (the last two differences shrink). Time: < 1 ms.
    let f: Vec<f64> = H.iter().map(|h| 1.0 + h.powi(3)).collect();
    let q = tensionless::target_error::sequence_estimate(&H, &f, BAND, 0.0);
    let d1 = f[1] - f[0];
    assert_eq!(q.order_source, "geometric", "{q:?}");
    assert!((q.error.unwrap() - 1.25 * d1).abs() <= 1e-12 * d1 && q.error.unwrap() >= f[0] - 1.0, "{q:?}");
    let mut g = f.clone();
    g[3] = f[2] - 3.0 * (f[3] - f[2]);
    let q = tensionless::target_error::sequence_estimate(&H, &g, BAND, 0.0);
    assert_eq!(q.order_source, "documented", "{q:?}");
    assert!((q.error.unwrap() - 3.0 * d1).abs() <= 1e-12 * d1, "{q:?}");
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

// ---------------------------------------------------------------------------------------------
// The graded sequence (issue 28 item 3): two halvings, then the bands where w, pressure and
// moments change most (src/grading.rs, Dörfler θ = 0.6) and where the targeted quantities sit.
//
// SCENE: the column raft of the frontier study (docs/studies/graded-frontier/raft-columns.toml:
// 12 × 8 m, t = 0.25 m, Mindlin, tensionless Winkler k = 50 MN/m³, four 2 MN columns on 0.5 m
// footprints; a probe at column c4's axis, where the footprint moments converge). It lifts off
// between the columns and at the edges (74 % in contact).
// REFERENCE: the uniform 192 × 128 mesh (h = 1/16 m, finer than every cell of the chosen graded
// mesh away from the bands; its own distance to the 384 × 256 mesh is below 0.3 % for every
// quantity, docs/accuracy-cost.md), so the test measures the achieved error, not the estimate.
// TOLERANCE: the target (2 %), relative to the engine's scale of each quantity.

fn column_raft() -> Scene {
    Scene::from_toml_str(include_str!("../../docs/studies/graded-frontier/raft-columns.toml"))
        .expect("valid scene")
}

#[test]
fn graded_target_error_is_met_against_a_much_finer_mesh_column_raft() {
    use tensionless::target_error::{run_to_target_with, Sequence};
    let scene = column_raft();
    let target = 0.02;
    let (r, record) = run_to_target_with(&scene, &quiet(), target, Sequence::Auto).expect("reached");
    assert_eq!(record.sequence, "graded", "auto takes the graded sequence for columns on Winkler");
    assert!(record.mesh.size.is_some() && record.mesh.refine.iter().any(|b| b.axis != Default::default()));
    assert_eq!((r.model.nx, r.model.ny), (Some(record.chosen[0]), Some(record.chosen[1])));
    let mut fine = scene.clone();
    (fine.mesh.nx, fine.mesh.ny) = (192, 128);
    let f = tensionless::run::run_with(&fine, &quiet()).expect("the reference solves");
    assert!(!record.quantities.is_empty());
    for q in &record.quantities {
        let reference = tensionless::estimate::value_of(&f, &q.name).expect("the same quantity");
        let achieved = (reference - q.value).abs() / q.scale;
        println!(
            "column raft {:?}: {} = {:.6e}, 192 × 128: {reference:.6e}: {:.3} % (estimated {:.3} %)",
            record.chosen,
            q.name,
            q.value,
            100.0 * achieved,
            100.0 * q.relative
        );
        assert!(achieved <= target, "{}: {:.3} % against 192 × 128, target 2 %", q.name, 100.0 * achieved);
    }
    // the re-run of the reported mesh gives the reported values: the chosen mesh is reproducible
    let mut again = scene.clone();
    again.mesh = record.mesh.clone();
    let a = tensionless::run::run_with(&again, &quiet()).expect("the chosen mesh solves");
    assert_eq!(a.summary.max_deflection, r.summary.max_deflection);
}

#[test]
fn the_indicator_marks_the_bands_of_the_load() {
    // ex33 with its point load moved off the centre to (0.2, −0.1) of the unit plate (a Mindlin
    // plate on a tensionless Winkler soil): two graded levels (8 and 16 sizes per side), then
    // the Dörfler bands of their change. The load's vertex lies in a marked x-band and a marked
    // y-band; the opposite side's bands at the mirror position of the load are not marked
    // (the marking follows the load, not the plate's centre).
    use tensionless::scene::{Load, Mesh, RefineAxis};
    let mut scene = example("ex33-center");
    let (lx, ly) = (0.2, -0.1);
    for l in &mut scene.loads {
        if let Load::Point { x, y, .. } = l {
            (*x, *y) = (lx, ly);
        }
    }
    let level = |size: f64| {
        let mut s = scene.clone();
        s.mesh = Mesh::sized(size);
        tensionless::run::run_with(&s, &quiet()).expect("solves")
    };
    let (coarse, fine) = (level(1.0 / 8.0), level(1.0 / 16.0));
    let bands = tensionless::grading::next_bands(
        &fine.grid,
        &coarse.grid,
        tensionless::grading::DORFLER_FRACTION,
        &[],
    );
    let covers = |axis: RefineAxis, t: f64| {
        bands.iter().filter(|b| b.axis == axis).any(|b| {
            let k = if axis == RefineAxis::X { 0 } else { 1 };
            let (lo, hi) = (b.outline[0][k].min(b.outline[2][k]), b.outline[0][k].max(b.outline[2][k]));
            lo - 1e-12 <= t && t <= hi + 1e-12
        })
    };
    println!("{bands:?}");
    assert!(covers(RefineAxis::X, lx) && covers(RefineAxis::Y, ly), "the load's bands: {bands:?}");
    assert!(!covers(RefineAxis::X, -lx - 0.1) && !covers(RefineAxis::Y, -ly + 0.2), "{bands:?}");
}

#[test]
fn an_unreachable_graded_target_is_refused_naming_the_quantity() {
    use tensionless::target_error::{run_to_target_with, Sequence};
    let options = Options { memory_budget: 24 << 20, ..quiet() };
    let e = run_to_target_with(&column_raft(), &options, 1e-5, Sequence::Graded).expect_err("unreachable");
    let msg = e.to_string();
    assert!(matches!(e, tensionless::Error::Resource(_)), "{msg}");
    assert!(msg.contains("not reached") && (msg.contains("summary.") || msg.contains("probe.")), "{msg}");
}

#[test]
fn a_refine_band_refines_one_axis_and_round_trips() {
    // `[[mesh.refine]] axis = "x"` (the bands the graded sequence writes): on a 4 × 2 plate of
    // mesh.size 0.5 a band x ∈ [0, 1] of size 0.125 gives 8 cells there and leaves every y
    // cell at 0.5 (axis "both" would refine y over the outline's y-extent too). The writer keeps
    // the key (the chosen mesh of `target_error.mesh` is a scene's [mesh] table), and an unknown
    // axis is refused naming the key.
    let text = |axis: &str| {
        format!(
            "schema = 1\n[plate]\ntheory = \"kirchhoff\"\nlx = 4.0\nly = 2.0\nthickness = 0.1\nyoung = 1e9\npoisson = 0.2\n\
             [mesh]\nsize = 0.5\n[[mesh.refine]]\noutline = [[0.0, -1.0], [1.0, -1.0], [1.0, 1.0], [0.0, 1.0]]\n\
             size = 0.125\naxis = \"{axis}\"\n[foundation]\nmodel = \"winkler\"\nmodulus = 1e6\n\
             [[load]]\nkind = \"uniform\"\npressure = 1.0\n"
        )
    };
    let scene = Scene::from_toml_str(&text("x")).expect("valid");
    let (x, y) = tensionless::model::Layout::axes(&scene).expect("grid");
    let inside = (0..x.cells()).filter(|&i| x.lines[i] >= -1e-12 && x.lines[i + 1] <= 1.0 + 1e-12).count();
    assert_eq!(inside, 8, "{:?}", x.lines);
    assert!((0..y.cells()).all(|j| (y.width(j) - 0.5).abs() < 1e-12), "{:?}", y.lines);
    let again = Scene::from_toml_str(&scene.to_toml_string()).expect("round trip");
    assert_eq!(again.mesh.refine, scene.mesh.refine);
    let e = Scene::from_toml_str(&text("z")).expect_err("unknown axis");
    assert!(e.to_string().contains("axis"), "{e}");
}

/// The route of a sequence (src/target_error.rs, "The route"): on a tensionless Winkler scene
/// whose `solver.lcp` and `solver.formulation` are `auto`, every level takes the sparse
/// active-set solver — ex33-center's levels have at most 289 contact nodes, where a plain run
/// takes Lemke on the dense condensed LCP — and `solve.reason` says why; an explicit
/// `lcp = "lemke"` keeps the reference path on every level. Both choose the same mesh, and
/// their answers agree to the solvers' certified accuracy (1e-9 of the largest deflection:
/// both certificates hold the answers to ~1e-12 of their scales).
#[test]
fn a_target_error_sequence_takes_the_sparse_route_unless_the_scene_chooses() {
    use tensionless::scene::LcpChoice;
    use tensionless::target_error::{run_to_target_with, Sequence};
    let scene = example("ex33-center");
    let (sparse, out) = run_to_target_with(&scene, &quiet(), 0.01, Sequence::Uniform).expect("1 % reached");
    assert_eq!(sparse.solve.lcp, "active-set", "{}", sparse.solve.reason);
    assert!(sparse.solve.reason.contains("a --target-error level"), "{}", sparse.solve.reason);
    let mut chosen = scene.clone();
    chosen.solver.lcp = LcpChoice::Lemke;
    let (lemke, out_lemke) =
        run_to_target_with(&chosen, &quiet(), 0.01, Sequence::Uniform).expect("1 % reached");
    assert_eq!(lemke.solve.lcp, "lemke", "{}", lemke.solve.reason);
    assert_eq!(out.chosen, out_lemke.chosen);
    let (a, b) = (sparse.summary.max_deflection, lemke.summary.max_deflection);
    assert!((a - b).abs() <= 1e-9 * a.abs(), "{a} vs {b}");
}
