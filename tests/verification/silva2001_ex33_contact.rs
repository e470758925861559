// Silva, Silveira & Gonçalves (2001), §3.3, Figs. 12–13: free square plate on a tensionless
// Winkler foundation under a point load; the contact region for a central load against the
// paper (r = 0.48, k^¼ r = 2.72), Celep (1988: k^¼ r = 2.76), Akbarov & Kocatürk (1997:
// r = 0.49) and our analytic references (src/analytical/infinite_plate.rs): the infinite plate
// (Weitsman 1970: R/ℓ = 2.84892) and the free circular plates inscribed in the square
// (b = a) and of equal area (b = 2a/√π), which bracket the square.
//
// TEST GOAL: (1) the contact radius of the §3.3 plate converges under refinement and lies
//            inside the circular-plate bracket; the paper's, Celep's values are compared with
//            explained tolerances; (2) plates larger relative to ℓ = (D/K)^¼ approach the
//            infinite-plate radius; (3) the paper's Fig. 12–13 trends for x_p = 0 … 0.9.
// MESH:      n × n eight-node Mindlin (or BFS Kirchhoff) elements over the full plate,
//            symmetry auto (a quarter for the central load, a half otherwise). The paper's
//            mesh: 50 elements on half the plate (Fig. 11b) = 10 × 10 over the full plate.
//
//            y   free edges, 2a = 1
//            ^ +---------+
//            | |  .---.  |   contact disc r < R (≈ circle), lifted outside
//            | | (  P  ) |
//            | |  '---'  |
//            | +---------+--> x
//
// PARAMETERS: the built-in scenes ex33-* (E = 10, t = 0.018, ν = 0.25, D = 5.184e-6, the
//            paper's "K = 1000" read as k = K a⁴/D with a = 0.5: modulus 0.082944, so
//            ℓ = a / k^¼ = 0.0889 and k^¼ r = R/ℓ).
// CONTACT RADIUS: r = sqrt(area/π)/a with the area where the vertex deflection is positive
//            (report::contour::positive_region_area on grid.w: for a Winkler foundation the gap
//            is −w). The engine's summary.contact_area is printed too; since the contact
//            indicator of a tensionless Winkler grid is w itself it is the same area (it was
//            biased low by a fraction of an element before: 10 % on the paper's mesh; see
//            silva2001_ex31_beam::contact_area_consistent_interpolation_is_unbiased). Also
//            printed: the zeros of w along +x and along the
//            diagonal (the curve is "practically a circle": they differ by 0.4 %).
// TOLERANCE: mesh: 0.2 % between n = 40 and 60. Analytic bracket ± 0.2 % (mesh). Paper
//            2.72: 3.5 % — the printed r = 0.48 is 3.2 % below the converged 0.496 (k^¼ r 2.5 %); the paper
//            used 50 elements (h = 1.1 ℓ) and does not say how the curve was drawn (its nodes in
//            contact?); (the engine's former, biased area gave 0.480 on a 20 × 20 mesh). Celep
//            2.76 (Galerkin, a few terms): 1.5 %. Akbarov & Kocatürk 0.49: 1.5 %. Infinite plate:
//            the Richardson extrapolation (R = R∞ − C a⁻², ℓ-resolution fixed) within 0.5 %.

use tensionless::analytical::beam_winkler::brent;
use tensionless::analytical::infinite_plate::PointLoadPlate;
use tensionless::post::Solved;
use tensionless::report::contour::{positive_region_area, positive_region_boundary, signed_area};
use tensionless::scene::{examples, Scene, Theory};

/// Half side a (x_p = X_p / a).
pub const A: f64 = 0.5;
/// The paper's dimensionless modulus k = K a⁴/D.
pub const K_DIM: f64 = 1000.0;
/// The built-in scenes of Figs. 12–13 and their x_p.
pub const LOADS: [(&str, f64); 5] =
    [("ex33-center", 0.0), ("ex33-xp25", 0.25), ("ex33-xp50", 0.5), ("ex33-xp75", 0.75), ("ex33-xp90", 0.9)];
/// Meshes of the radius study (10 = the paper's 50 half-plate elements).
pub const MESHES: [usize; 4] = [10, 20, 40, 60];

/// k^¼.
pub fn k4() -> f64 {
    K_DIM.powf(0.25)
}

/// A built-in ex33 scene on an n × n mesh.
pub fn ex33_scene(name: &str, n: usize, theory: Theory) -> Scene {
    let mut s = Scene::from_toml_str(examples::get(name).unwrap()).unwrap();
    s.mesh.nx = n;
    s.mesh.ny = n;
    s.plate.theory = theory;
    s
}

/// R/ℓ of the infinite plate.
pub fn infinite_rho() -> f64 {
    PointLoadPlate::infinite(1.0, 1.0, 1.0, 0.25).solve().unwrap().rho
}

/// R/ℓ of the free circular plate of radius b = `b_over_a` · a, for a/ℓ = k^¼.
pub fn circle_rho(b_over_a: f64, a_over_l: f64) -> f64 {
    PointLoadPlate::circular(1.0, 1.0, 1.0, 0.25, b_over_a * a_over_l).solve().unwrap().rho
}

/// What one run gives for the contact region.
pub struct Run33 {
    /// sqrt(area/π)/a, area where the vertex deflection is positive
    pub r_w: f64,
    /// the same from the engine's summary.contact_area
    pub r_engine: f64,
    /// zero of w along +x from the load, / a
    pub r_x: f64,
    /// zero of w along the diagonal from the centre, / a (central load only)
    pub r_diag: f64,
    /// contact boundary curves from the vertex deflection
    pub boundary: Vec<Vec<[f64; 2]>>,
    /// x of the centroid of the contact region
    pub centroid_x: f64,
    /// area where w > 0
    pub area: f64,
    /// largest lift (−min w)
    pub lift: f64,
    /// w along the x axis at `xs`
    pub w_axis: Vec<f64>,
    /// load position
    pub xp: f64,
}

/// Run one scene; `xs` are the x-axis sample points.
pub fn run33(s: &Scene, xs: &[f64]) -> Run33 {
    let an = tensionless::run::analyse(s).expect("ex33 runs");
    let r = tensionless::run::report(s, &an);
    let sol = Solved::new(&an.model, &an.system, &an.fields, true);
    let g = &r.grid;
    let (area, _) = positive_region_area(&g.xs, &g.ys, &g.w);
    let boundary = positive_region_boundary(&g.xs, &g.ys, &g.w);
    let xp = r.load_points[0][0];
    let zero = |f: &dyn Fn(f64) -> f64, hi: f64| {
        if f(hi) < 0.0 {
            brent(f, 1e-3, hi, 1e-12, 200).unwrap_or(f64::NAN)
        } else {
            f64::NAN
        }
    };
    let r_x = zero(&|t| sol.at(xp + t, 0.0).w, A - xp - 1e-9) / A;
    let c = std::f64::consts::FRAC_1_SQRT_2;
    let r_diag = if xp == 0.0 { zero(&|t| sol.at(c * t, c * t).w, A / c - 1e-9) / A } else { f64::NAN };
    // centroid of the union of the curves (each CCW around contact)
    let (mut ax, mut at) = (0.0, 0.0);
    for l in &boundary {
        for p in l.windows(2) {
            let cr = p[0][0] * p[1][1] - p[1][0] * p[0][1];
            ax += (p[0][0] + p[1][0]) * cr;
        }
        at += signed_area(l);
    }
    let pi = std::f64::consts::PI;
    Run33 {
        r_w: (area / pi).sqrt() / A,
        r_engine: (r.summary.contact_area / pi).sqrt() / A,
        r_x,
        r_diag,
        boundary,
        centroid_x: ax / (6.0 * at),
        area,
        lift: -r.summary.min_deflection,
        w_axis: xs.iter().map(|&x| sol.at(x, 0.0).w).collect(),
        xp,
    }
}

/// Central load: the contact radius converges, lies in the circular-plate bracket, and is
/// compared with the paper, Celep and Akbarov & Kocatürk. Prints the table of
/// VALIDATION.md §3.
#[test]
fn silva2001_ex33_central_load_contact_radius() {
    let k4 = k4();
    let (inscribed, equal_area) = (circle_rho(1.0, k4), circle_rho(2.0 / std::f64::consts::PI.sqrt(), k4));
    println!(
        "references: paper 0.48 / 2.72, Celep 2.76, Akbarov & Kocatürk 0.49, infinite plate {:.5}, \
         free circle b = a {inscribed:.5}, b = 2a/√π {equal_area:.5}",
        infinite_rho()
    );
    println!("| theory | n | r (w > 0) | k^¼ r | r (engine area) | k^¼ r | r along x | r along diagonal |");
    println!("|---|---|---|---|---|---|---|---|");
    let mut last = Vec::new();
    for (theory, meshes) in [(Theory::Mindlin, &MESHES[..]), (Theory::Kirchhoff, &MESHES[3..])] {
        for &n in meshes {
            let r = run33(&ex33_scene("ex33-center", n, theory), &[]);
            println!(
                "| {} | {n} | {:.4} | {:.4} | {:.4} | {:.4} | {:.4} | {:.4} |",
                theory.as_str(),
                r.r_w,
                r.r_w * k4,
                r.r_engine,
                r.r_engine * k4,
                r.r_x,
                r.r_diag
            );
            last.push(r);
        }
    }
    let (m40, m60, k60) = (&last[2], &last[3], &last[4]);
    let rho = m60.r_w * k4;
    assert!((m60.r_w - m40.r_w).abs() < 0.002 * m60.r_w, "mesh: {} vs {}", m60.r_w, m40.r_w);
    assert!(rho > inscribed * 0.998 && rho < equal_area * 1.002, "k^¼ r = {rho} outside the circle bracket");
    assert!((k60.r_w - m60.r_w).abs() < 0.002 * m60.r_w, "shear effect {} vs {}", k60.r_w, m60.r_w);
    assert!((m60.r_x - m60.r_diag).abs() < 0.01 * m60.r_x, "not round: {} vs {}", m60.r_x, m60.r_diag);
    assert!((rho - 2.72).abs() < 0.035 * 2.72, "paper: {rho}");
    assert!((rho - 2.76).abs() < 0.015 * 2.76, "Celep: {rho}");
    assert!((m60.r_w - 0.49).abs() < 0.015 * 0.49, "Akbarov & Kocatürk: {}", m60.r_w);
}

/// Plates larger relative to ℓ (k = 1000 s⁴, i.e. a/ℓ = 5.62 s, same elements per ℓ: n = 40 s,
/// Kirchhoff like the reference) approach the infinite plate: R = R∞ − C (ℓ/a)² (the
/// circular plates do exactly this) extrapolated from s = 1, 2 lands within 0.5 % of 2.84892,
/// and each plate is within 0.5 % of its inscribed free circular plate.
#[test]
fn silva2001_ex33_large_plate_approaches_infinite_plate() {
    let inf = infinite_rho();
    let mut rows = Vec::new();
    for s in [1.0f64, 2.0] {
        let mut sc = ex33_scene("ex33-center", (40.0 * s) as usize, Theory::Kirchhoff);
        sc.foundation.modulus *= s.powi(4);
        let a_over_l = k4() * s;
        let r = run33(&sc, &[]);
        let rho = r.r_w * a_over_l;
        let circ = circle_rho(1.0, a_over_l);
        println!(
            "a/ℓ = {a_over_l:.3}: FEM R/ℓ = {rho:.4} ({:+.2} % of ∞), free circle b = a {circ:.4}, ∞ {inf:.5}",
            100.0 * (rho / inf - 1.0)
        );
        assert!((rho - circ).abs() < 0.005 * circ, "a/ℓ = {a_over_l}: {rho} vs circle {circ}");
        rows.push(rho);
    }
    let extrapolated = (4.0 * rows[1] - rows[0]) / 3.0;
    println!(
        "extrapolated R∞/ℓ = {extrapolated:.4} vs {inf:.5} ({:+.2} %)",
        100.0 * (extrapolated / inf - 1.0)
    );
    assert!((extrapolated - inf).abs() < 0.005 * inf);
    assert!((rows[1] - inf).abs() < 0.0075 * inf);
}

/// Figs. 12–13 trends (n = 20): the contact region follows the load (its centroid moves
/// toward +x), shrinks as the load nears the edge, and the lift-off grows ("the contact area
/// changes its shape and decreases rapidly, while the lift-off displacements increase").
#[test]
fn silva2001_ex33_load_positions_figs_12_13() {
    let runs: Vec<Run33> =
        LOADS.iter().map(|(name, _)| run33(&ex33_scene(name, 20, Theory::Mindlin), &[])).collect();
    println!("| x_p | contact area / plate | centroid x / a | r (w > 0) | max lift |");
    println!("|---|---|---|---|---|");
    for (r, (_, xp)) in runs.iter().zip(LOADS) {
        assert!((r.xp - xp * A).abs() < 1e-12);
        println!("| {xp} | {:.4} | {:.4} | {:.4} | {:.4e} |", r.area, r.centroid_x / A, r.r_w, r.lift);
    }
    for p in runs.windows(2) {
        assert!(p[1].centroid_x > p[0].centroid_x, "centroid does not follow the load");
        assert!(p[1].lift > p[0].lift, "lift does not grow");
    }
    assert!(runs[4].area < 0.6 * runs[0].area, "near the edge the contact area must shrink");
}

/// Reproduces the paper's Figs. 12–13 as docs/figures/ex33_fig12.svg (contact boundaries for
/// x_p ∈ {0, 0.25, 0.5, 0.75, 0.9}, y_p = 0) and docs/figures/ex33_fig13.svg (deflection
/// w D/(P a²) along the x axis), Mindlin, 40 × 40 full mesh. Run with
/// `cargo test --release --test verification -- --ignored silva2001_ex33_figures`.
#[test]
#[ignore]
fn silva2001_ex33_figures() {
    use tensionless::report::svg::{contact_curves_svg, line_plot, Axis, Series};
    let xs: Vec<f64> = (0..=80).map(|i| -A + 2.0 * A * i as f64 / 80.0).collect();
    let (mut sets, mut series, mut loads) = (Vec::new(), Vec::new(), Vec::new());
    for (name, xp) in LOADS {
        let s = ex33_scene(name, 40, Theory::Mindlin);
        let d = s.plate.young * s.plate.thickness.powi(3) / (12.0 * (1.0 - s.plate.poisson.powi(2)));
        let p = tensionless::assembly::total_load(&s);
        let r = run33(&s, &xs);
        sets.push((format!("x_p = {xp}"), r.boundary.clone()));
        loads.push([r.xp, 0.0]);
        let x: Vec<f64> = xs.iter().map(|v| v / A).collect();
        let w: Vec<f64> = r.w_axis.iter().map(|v| v * d / (p * A * A)).collect();
        series.push(Series::new(&format!("x_p = {xp}"), &x, &w));
    }
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/figures");
    // the plate drawn: the first scene's (the same square for every load position)
    let first = tensionless::run::run(&ex33_scene(LOADS[0].0, 40, Theory::Mindlin)).unwrap();
    let svg = contact_curves_svg(
        "Fig. 12: contact boundaries, k = 1000, load at (x_p, 0) (40 × 40 Mindlin)",
        &first,
        &sets,
        &loads,
    );
    std::fs::write(format!("{dir}/ex33_fig12.svg"), svg).unwrap();
    let svg = line_plot(
        "Fig. 13: deflection along the x axis, k = 1000 (40 × 40 Mindlin)",
        Axis::linear("x / a"),
        Axis::linear("w D / (P a²)"),
        series,
    );
    std::fs::write(format!("{dir}/ex33_fig13.svg"), svg).unwrap();
}
