// Silva, Silveira & Gonçalves (2001), §3.1, Figs. 2–5: simply supported beam-like plate on a
// tensionless Winkler foundation under antisymmetric end moments, against the exact beam
// solution (src/analytical/beam_winkler.rs: Hetényi 1946 for the contact stretch, a cubic for
// the lifted one, w = 0 at the lift-off point — the problem the paper compares with the
// "analytical modal solution" of Silveira & Gonçalves 1993).
//
// TEST GOAL: the FEM lift-off point x_c and the deflection converge to the exact Timoshenko
//            beam solution for the paper's Fig. 4 moduli K ∈ {7.168, 71.68, 716.8, 7168};
//            the paper's Fig. 5 trio (tensionless / bilateral / no foundation) agrees too.
// MESH:      nx × 1 eight-node Mindlin elements over a = 10 (x) × b = 1 (y), nx = 20 (the
//            paper's Fig. 1b), 40, 80, 160. ν = 0, so the plate bends cylindrically and is
//            exactly a Timoshenko beam: EI = E b t³/12, S = κ G t b (κ = 5/6, G = E/2),
//            k = K b. (ny = 2 gives the same numbers: `silva2001_ex31_width_mesh_does_not_matter`.)
//
//      M=+100 ⟲ o---o---o--- … ---o---o ⟳ M=−100   lifted on [x_c, 5]: "a non-contact
//             △ |   |   |         |   | △          region near the right edge"
//               o---o---o--- … ---o---o
//
// PARAMETERS: the built-in scene `ex31` (t = 0.4, E = 1e6, ν = 0, simple supports at x = ±5,
//            edge moments +100 at x−, −100 at x+), with the modulus and mesh changed.
// FEM LIFT-OFF POINT: the zero of the FEM deflection w_h(x, 0) along the axis (element
//            interpolation sampled four times per element, Brent's method where it changes
//            sign: post::Solved::lift_off_point, shared with the accuracy study):
//            for a Winkler foundation the gap is −w, so contact ends where w changes sign.
//            Also reported: x_c from the vertex deflections (linear between vertices, the
//            area where w > 0 by report::contour::positive_region_area), and the engine's own
//            contact region x_c = summary.contact_area / b − a/2 (marching squares on the
//            contact indicator, which for tensionless Winkler is the vertex deflection w: the
//            same as the vertex column). Until it was fixed the indicator was r/k̂ − gap, short
//            by a fraction of an element with the consistent interpolation (2.7e-3 of the
//            contact length at nx = 160, K = 71.68); the regression test is
//            `contact_area_consistent_interpolation_is_unbiased` below.
// ERROR MEASURE: |x_c,h − x_c| / (x_c + a/2), relative to the contact length (x_c itself
//            passes near 0 for soft foundations).
// TOLERANCE: mesh-dependent (the reference is exact to 1e-13), at nx = 160, about 3× the largest
//            error observed over the four moduli (2026-12, issue 13; it was 0.5 %, the brief's
//            target, which let a 40× regression pass): lift-off point 3e-4 (observed ≤ 1.03e-4),
//            vertex-w and engine contact regions 1e-3 (≤ 2.98e-4), deflections 1.5e-4 of max |w|
//            (≤ 4.74e-5). The factor 3 covers the oscillation of the error as the discrete
//            contact set gains or loses a node (K = 7.168: 2e-6, 9e-6, 5e-6, 2e-7 over the
//            meshes). Least-squares observed order ≥ 1.4 over 20…160 where
//            the error is above round-off of the contact discretization (K ≥ 71.68). The order
//            is not monotone mesh to mesh: the discrete contact set gains or loses a whole node
//            as x_c moves across the elements, so the constant oscillates (≈ O(h²) overall).
//            (Deflections at x = −2.5, 0, 2.5, 4.5.)

use crate::common::rel;
use tensionless::analytical::beam_winkler::{BeamSolution, TensionlessBeam};
use tensionless::post::Solved;
use tensionless::report::contour::positive_region_area;
use tensionless::scene::{examples, Contact, FoundationModel, Scene};

/// Plate data of the paper's §3.1.
pub const A: f64 = 10.0;
const B: f64 = 1.0;
const T: f64 = 0.4;
const E: f64 = 1.0e6;
const M: f64 = 100.0;
/// The paper's Fig. 4 moduli (Fig. 2, 3: 71.68; Fig. 5: 7168).
pub const MODULI: [f64; 4] = [7.168, 71.68, 716.8, 7168.0];
/// The refinement study.
pub const MESHES: [usize; 4] = [20, 40, 80, 160];

/// The built-in `ex31` scene with another modulus and mesh.
pub fn ex31_scene(kk: f64, nx: usize, ny: usize) -> Scene {
    let mut s = Scene::from_toml_str(examples::get("ex31").unwrap()).unwrap();
    s.foundation.modulus = kk;
    s.mesh.nx = nx;
    s.mesh.ny = ny;
    s
}

/// The exact beam: Euler–Bernoulli, or Timoshenko with Mindlin's κ G t b.
pub fn beam(kk: f64, timoshenko: bool) -> TensionlessBeam {
    let b = TensionlessBeam::plate_strip(A, B, T, E, kk, M);
    if timoshenko {
        b.with_shear(5.0 / 6.0 * (E / 2.0) * T * B)
    } else {
        b
    }
}

/// The exact tensionless Timoshenko solution (the FEM's continuum problem).
pub fn exact(kk: f64) -> BeamSolution {
    beam(kk, true).solve().expect("beam solution")
}

/// One FEM run reduced to what the comparisons need.
pub struct Fem {
    /// zero of the FEM deflection along the axis
    pub xc_w: f64,
    /// the engine's contact region: contact_area / b − a/2
    pub xc_area: f64,
    /// the region where the vertex deflection is positive (linear between vertices)
    pub xc_vertex: f64,
    /// w_h(x, 0) at the requested points
    pub w: Vec<f64>,
    /// vertex x, w and reaction along the edge row y = −b/2 (uniform across the width)
    pub nodes: (Vec<f64>, Vec<f64>, Vec<f64>),
}

/// Run a scene and sample it.
pub fn fem_scene(s: &Scene, xs: &[f64]) -> Fem {
    let a = tensionless::run::analyse(s).expect("ex31 runs");
    let r = tensionless::run::report(s, &a);
    let unilateral = s.foundation.contact == Contact::Tensionless;
    let sol = Solved::new(&a.model, &a.system, &a.fields, unilateral);
    let w = |x: f64| sol.at(x, 0.0).w;
    let g = &r.grid;
    let n = g.xs.len();
    let nodes = (g.xs.clone(), g.w[..n].to_vec(), g.reaction[..n].to_vec());
    // the engine's own definition of the FEM lift-off point (post::Solved::lift_off_point, the
    // one the accuracy study uses): the first sign change of w_h(x, 0), by Brent's method
    let xc_w = if unilateral && s.foundation.model != FoundationModel::None {
        sol.lift_off_point(s.plate.lx, s.mesh.nx)
    } else {
        f64::NAN
    };
    let (area_w, _) = positive_region_area(&g.xs, &g.ys, &g.w);
    Fem {
        xc_w,
        xc_area: r.summary.contact_area / B - A / 2.0,
        xc_vertex: area_w / B - A / 2.0,
        w: xs.iter().map(|&x| w(x)).collect(),
        nodes,
    }
}

/// The tensionless FEM for a modulus and mesh (ny = 1).
pub fn fem(kk: f64, nx: usize, xs: &[f64]) -> Fem {
    fem_scene(&ex31_scene(kk, nx, 1), xs)
}

/// Least-squares slope of log e against log(1/h) (the observed order over a refinement).
pub fn ls_order(n: &[usize], e: &[f64]) -> f64 {
    let xs: Vec<f64> = n.iter().map(|&v| (v as f64).ln()).collect();
    let ys: Vec<f64> = e.iter().map(|v| v.ln()).collect();
    let (mx, my) = (xs.iter().sum::<f64>() / xs.len() as f64, ys.iter().sum::<f64>() / ys.len() as f64);
    let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xs.iter().map(|x| (x - mx).powi(2)).sum();
    -sxy / sxx
}

/// Probe points for deflections.
const PROBES: [f64; 4] = [-2.5, 0.0, 2.5, 4.5];

/// The lift-off point and deflections converge to the exact beam solution; prints the
/// convergence table of VALIDATION.md §2.
#[test]
fn silva2001_ex31_lift_off_converges_to_beam_solution() {
    println!(
        "| K | beam x_c (Timoshenko) | nx | FEM x_c (zero of w) | error | order | vertex-w x_c | error | engine x_c (area) | error | w error at probes |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for kk in MODULI {
        let ex = exact(kk);
        let xc = ex.lift_off_points()[0];
        let len = xc + A / 2.0;
        let wmax = (0..=200).map(|i| ex.w(-5.0 + 0.05 * i as f64).abs()).fold(0.0, f64::max);
        let mut errs = Vec::new();
        let mut prev: Option<f64> = None;
        for nx in MESHES {
            let f = fem(kk, nx, &PROBES);
            let e = (f.xc_w - xc).abs() / len;
            let ea = (f.xc_area - xc).abs() / len;
            let ev = (f.xc_vertex - xc).abs() / len;
            let ew = f.w.iter().zip(PROBES).map(|(w, x)| (w - ex.w(x)).abs()).fold(0.0, f64::max) / wmax;
            let order = prev.map_or("–".to_string(), |p| format!("{:.2}", (p / e).log2()));
            println!(
                "| {kk} | {xc:.6} | {nx} | {:.6} | {e:.2e} | {order} | {:.6} | {ev:.2e} | {:.6} | {ea:.2e} | {ew:.2e} |",
                f.xc_w, f.xc_vertex, f.xc_area
            );
            prev = Some(e);
            errs.push(e);
            if nx == 160 {
                // observed maxima over the four moduli (K = 7168 each): 1.03e-4, 2.98e-4, 2.98e-4,
                // 4.74e-5; tolerances ≈ 3× those (TOLERANCE in the header)
                assert!(e < 3e-4, "K = {kk}: lift-off error {e:.2e} at nx = 160");
                assert!(ev < 1e-3, "K = {kk}: vertex-w contact-region error {ev:.2e} at nx = 160");
                assert!(ea < 1e-3, "K = {kk}: engine contact-region error {ea:.2e} at nx = 160");
                assert!(ew < 1.5e-4, "K = {kk}: deflection error {ew:.2e} of max |w| at nx = 160");
            }
        }
        let p = ls_order(&MESHES, &errs);
        println!("|   | least-squares order {p:.2} | | | | | | | | | |");
        if kk >= 71.68 {
            assert!(p >= 1.4, "K = {kk}: observed order {p:.2}");
        }
    }
}

/// The paper's mesh (20 × 1), K = 71.68 (Figs. 2–3): the lift-off point and the nodal reactions
/// against the exact beam solution (formulations 1–3 agree: tests/verification/silva2001_ex31_table1.rs
/// checks that to 1e-8).
///
/// TOLERANCE: mesh-dependent (20 elements; the reference is exact to 1e-13), each about 1.3–1.4×
/// the observed value (2026-12-22, issue 13; they were 1e-3 and 0.05, which let 2.6× and 1.7×
/// regressions pass), so that a regression of 2× fails; the values are deterministic to
/// round-off, so the margin is for legitimate changes of the discretization, not for noise:
/// lift-off point 5e-4 of the contact length (observed 3.77e-4: x_c −0.67344 vs −0.67181),
/// nodal reactions 0.04 of the largest (observed 2.86e-2: at x = −4.5 the pressure's curvature
/// is not resolved by 0.5-long bilinear pieces).
#[test]
fn silva2001_ex31_paper_mesh_figs_2_3() {
    let ex = exact(71.68);
    let xc = ex.lift_off_points()[0];
    let f = fem(71.68, 20, &PROBES);
    let e = (f.xc_w - xc).abs() / (xc + A / 2.0);
    println!("paper mesh: x_c FEM {:.5} vs beam {xc:.5} ({e:.2e}); engine area x_c {:.5}", f.xc_w, f.xc_area);
    assert!(e < 5e-4, "lift-off error {e:.2e}");
    let (xs, _, r) = &f.nodes;
    let rmax = r.iter().fold(0.0f64, |m, v| m.max(*v));
    // the supports carry no foundation unknown: their reaction is reported as zero
    let err = xs
        .iter()
        .zip(r)
        .filter(|(x, _)| x.abs() < 4.999)
        .map(|(x, r)| (r - ex.reaction(*x)).abs())
        .fold(0.0, f64::max)
        / rmax;
    println!("paper mesh: nodal reaction error {err:.2e} of the largest");
    assert!(err < 0.04, "{err:.2e}");
}

/// The paper's Fig. 5 trio at K = 7168 (tensionless / bilateral / no foundation) on nx = 80:
/// each FEM deflection within 1e-3 of the largest |w| of its exact counterpart.
#[test]
fn silva2001_ex31_fig5_tensionless_bilateral_none() {
    let kk = 7168.0;
    let b = beam(kk, true);
    let xs: Vec<f64> = (0..=40).map(|i| -5.0 + 0.25 * i as f64).collect();
    let (mut tens_w4, mut bil_w4) = (f64::NAN, f64::NAN);
    for (name, exact, scene) in fig5_cases(kk, 80) {
        let f = fem_scene(&scene, &xs);
        match name {
            "tensionless" => tens_w4 = f.w[36],
            "bilateral" => bil_w4 = f.w[36],
            _ => {}
        }
        let wmax = xs.iter().map(|&x| exact.w(x).abs()).fold(0.0, f64::max);
        let err = xs.iter().zip(&f.w).map(|(&x, w)| (w - exact.w(x)).abs()).fold(0.0, f64::max) / wmax;
        println!("Fig. 5, {name}: max |w_h − w| / max |w| = {err:.2e}, max |w| = {wmax:.4e}");
        assert!(err < 1e-3, "{name}: {err:.2e}");
    }
    // the unilateral character matters (the paper's point): the lifted end rises far more —
    // checked on the engine's own tensionless and bilateral runs (x = 4 is sample 36), against
    // the exact solutions' ratio
    let (t, bi) = (b.solve().unwrap(), b.bilateral());
    let exact_ratio = rel(t.w(4.0), bi.w(4.0), 0.0);
    let fem_ratio = rel(tens_w4, bil_w4, 0.0);
    println!("w(4) tensionless vs bilateral: relative difference {fem_ratio:.4} (exact {exact_ratio:.4})");
    assert!(fem_ratio > 1.0, "{fem_ratio:.3}");
}

/// (name, exact solution, scene) of the Fig. 5 trio.
pub fn fig5_cases(kk: f64, nx: usize) -> Vec<(&'static str, BeamSolution, Scene)> {
    let b = beam(kk, true);
    let tens = ex31_scene(kk, nx, 1);
    let mut bil = tens.clone();
    bil.foundation.contact = Contact::Bilateral;
    let mut none = tens.clone();
    none.foundation = tensionless::scene::Foundation::none();
    vec![
        ("tensionless", b.solve().unwrap(), tens),
        ("bilateral", b.bilateral(), bil),
        ("no foundation", b.no_foundation(), none),
    ]
}

/// Shear deformation (Timoshenko vs Euler–Bernoulli, t/a = 0.04): printed for
/// VALIDATION.md §2, and bounded — below 0.2 % of the contact length in x_c and 2 % in
/// the deflection at x = −2.5 (largest at K = 7168, where x = −2.5 is just past lift-off).
#[test]
fn silva2001_ex31_shear_deformation_effect() {
    println!("| K | x_c Euler–Bernoulli | x_c Timoshenko | Δx_c / contact length | FEM x_c (nx = 160) | FEM error / Δx_c | w(−2.5) EB | w(−2.5) Timoshenko | Δw / w |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for kk in MODULI {
        let (eb, ti) = (beam(kk, false).solve().unwrap(), exact(kk));
        let (xe, xt) = (eb.lift_off_points()[0], ti.lift_off_points()[0]);
        let dx = (xe - xt).abs() / (xt + A / 2.0);
        let dw = rel(eb.w(-2.5), ti.w(-2.5), 0.0);
        // the engine resolves the effect: its Mindlin lift-off point is far closer to the
        // Timoshenko beam than the Euler–Bernoulli one is (observed ratios 3e-3, 0.038, 0.13,
        // 0.070 for the four moduli; tolerance 1/3, 2.6× the largest)
        let xf = fem(kk, 160, &[]).xc_w;
        let ratio = (xf - xt).abs() / (xe - xt).abs();
        println!(
            "| {kk} | {xe:.6} | {xt:.6} | {dx:.2e} | {xf:.6} | {ratio:.2e} | {:.6e} | {:.6e} | {dw:.2e} |",
            eb.w(-2.5),
            ti.w(-2.5)
        );
        // the analytic module itself: shear moves x_c by less than 2e-3 of the contact length
        // and w(−2.5) by less than 2 % for these moduli (observed ≤ 1.48e-3 and 1.18e-2)
        assert!(dx < 2e-3 && dw < 0.02, "K = {kk}: {dx:.2e}, {dw:.2e}");
        assert!(ratio < 1.0 / 3.0, "K = {kk}: the FEM misses the shear effect, ratio {ratio:.2e}");
    }
}

/// The header's claim that the strip is a beam: with ν = 0 the plate bends cylindrically, so
/// two elements across the width (ny = 2) give the lift-off point and the deflections of one
/// (ny = 1). K = 71.68, nx = 40. Observed (2026-12): 1.9e-8 of the contact length and 2.7e-8 of
/// max |w| — not round-off: the two meshes' LCPs differ (ny = 2 has twice the contact nodes) and
/// each is solved to the engine's certificate tolerances; tolerance 1e-7, about 4× the
/// observed (the header's former "to 1e-6" was never checked).
#[test]
fn silva2001_ex31_width_mesh_does_not_matter() {
    let (one, two) =
        (fem_scene(&ex31_scene(71.68, 40, 1), &PROBES), fem_scene(&ex31_scene(71.68, 40, 2), &PROBES));
    let len = one.xc_w + A / 2.0;
    let dx = (one.xc_w - two.xc_w).abs() / len;
    let wmax = one.w.iter().fold(0.0f64, |m, w| m.max(w.abs()));
    let dw = one.w.iter().zip(&two.w).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / wmax;
    println!("ny = 1 vs 2: lift-off {dx:.2e} of the contact length, deflection {dw:.2e} of max |w|");
    assert!(dx < 1e-7 && dw < 1e-7, "{dx:.2e}, {dw:.2e}");
}

/// Regression (was an engine issue): with the default consistent interpolation the contact
/// area of the summary was biased by a fraction of an element. ex31, K = 71.68, nx = 160:
/// summary.contact_area was 4.31645 against the exact contact length x_c + 5 = 4.32819
/// (−2.7e-3); the region where the vertex deflection is positive gives 4.32819 (2e-6), and so
/// did the summary with `interpolation = "lumped"`. Cause: report::contour's indicator
/// s = r/k̂ − gap assumed r = k w at contact vertices, but with the consistent T the last contact
/// vertex has r = 0.20 k w. Fixed: for a tensionless Winkler foundation the indicator is the
/// vertex deflection w (VertexGrid::tensionless_winkler). Tolerance 1e-4 of the contact length:
/// the FEM lift-off point itself is 1.0e-5 from the beam's at this mesh (table above).
#[test]
fn contact_area_consistent_interpolation_is_unbiased() {
    let xc = exact(71.68).lift_off_points()[0];
    let s = ex31_scene(71.68, 160, 1);
    let r = tensionless::run::run(&s).unwrap();
    let err = (r.summary.contact_area / B - (xc + A / 2.0)).abs() / (xc + A / 2.0);
    assert!(err < 1e-4, "contact area error {err:.2e} of the contact length");
}

/// Reproduces the paper's Figs. 4 and 5 as docs/figures/ex31_fig4.svg (deformed profiles for
/// K ∈ {7.168, 71.68, 716.8, 7168}: FEM 80 × 1 points, exact Timoshenko beam lines) and
/// docs/figures/ex31_fig5.svg (K = 7168: tensionless, bilateral, no foundation). Run with
/// `cargo test --release --test verification -- --ignored silva2001_ex31_figures`.
#[test]
#[ignore]
fn silva2001_ex31_figures() {
    use tensionless::report::svg::{line_plot, Axis, Mark, Series};
    let xs: Vec<f64> = (0..=40).map(|i| -5.0 + 0.25 * i as f64).collect();
    let fine: Vec<f64> = (0..=400).map(|i| -5.0 + 0.025 * i as f64).collect();
    let mut s4 = Vec::new();
    for kk in [7.168, 71.68, 716.8, 7168.0] {
        let f = fem(kk, 80, &xs);
        let ex = exact(kk);
        let we: Vec<f64> = fine.iter().map(|&x| ex.w(x)).collect();
        s4.push(Series::new(&format!("K = {kk}: exact"), &fine, &we));
        s4.push(Series::new(&format!("K = {kk}: FEM"), &xs, &f.w).marker(Mark::Circle).points_only());
    }
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/figures");
    let svg = line_plot(
        "Fig. 4: deformed profiles, end moments M = ±100",
        Axis::linear("x"),
        Axis::linear("w"),
        s4,
    );
    std::fs::write(format!("{dir}/ex31_fig4.svg"), svg).unwrap();
    let mut s5 = Vec::new();
    for (name, ex, scene) in fig5_cases(7168.0, 80) {
        let f = fem_scene(&scene, &xs);
        let we: Vec<f64> = fine.iter().map(|&x| ex.w(x)).collect();
        s5.push(Series::new(&format!("{name}: exact"), &fine, &we));
        s5.push(Series::new(&format!("{name}: FEM"), &xs, &f.w).marker(Mark::Circle).points_only());
    }
    let svg = line_plot(
        "Fig. 5: K = 7168, tensionless vs bilateral vs none",
        Axis::linear("x"),
        Axis::linear("w"),
        s5,
    );
    std::fs::write(format!("{dir}/ex31_fig5.svg"), svg).unwrap();
}
