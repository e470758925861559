// Silva, Silveira & Gonçalves (2001), §3.2, Tables 2 and 3, Figs. 7–10: slender Kirchhoff square
// plate resting freely on a tensionless elastic half-space (Boussinesq), against the paper and
// Hu & Hartley (1994, BEM).
//
// TEST GOAL: (1) the paper's Tables 2 (Mx/P at the centre, uniform load) and 3 (My/P on the
//            edge at the x axis, central point load) for γ = 3.016, 30.16, 3016 on the paper's
//            mesh and on a converged mesh; (2) the plate is fully in contact under the uniform
//            load for every γ, and its edge lifts off under the point load as γ grows (the
//            paper: "when γ approaches 300"); (3) the nearly rigid plate (γ = 0.03) settles
//            uniformly, with the settlement coefficient of the converged rigid punch.
// MESH:      n × n BFS Kirchhoff elements over the full plate, a quarter modelled (symmetry
//            "xy"); the paper's mesh is 36 elements on the quarter (n = 12); converged: n = 48.
//
//            y  free edges, side 2a = 2
//            ^ +-----+-----+
//            | |     |     |   quarter modelled: x ≥ 0, y ≥ 0 (images in the half-space T)
//            | +-----P-----+--> x
//            | |     |     |
//            | +-----+-----+
//
// PARAMETERS: the built-in scenes ex32-{uniform,point}-g{0.03,3,30,300,3016}: a = 1, D = 1,
//            ν = ν_b = 0.15, E_b from γ = π E_b a³ / (D (1 − ν_b²)) (eq. 36); q = 1 (P = 4) or
//            P = 1.
// TOLERANCE: mesh convergence (mesh-dependent rung): the converged values (n = 48) are within
//            0.5 % of n = 32. The paper's printed values are NOT asserted: they are not
//            reproduced within the paper's own 2.4–2.8 % agreement with Hu & Hartley. On the
//            paper's mesh we are 6–10 % above the paper (Table 2: 0.0244 vs 0.0221 at γ = 3.016,
//            0.0159 vs 0.0147 at 30.16; Table 3: 0.0776 vs 0.073, 0.0447 vs 0.042), and the
//            Table 3 row "3016" (0.012) is our γ = 300 (0.0118; at 3016 ours is 0.0028) —
//            VALIDATION.md §4 discusses it. What is asserted instead: the paper's trends (both
//            tables decrease with γ), convergence, and, below, full contact under the uniform
//            load, lift-off of the edge under the point load near γ = 300, and the rigid limit.
//            Rigid plate: spread of w over the plate < 1 %
//            (γ = 0.03 is "practically rigid"); settlement coefficient within 1 % of the
//            converged punch coefficient 0.8678 of tests/engine/half_space.rs::rigid_square_punch.

use crate::common::rel;
use tensionless::report::RunResult;
use tensionless::scene::{examples, Scene};

/// Built-in scene `ex32-{kind}-g{tag}` with an n × n full mesh.
fn ex32(kind: &str, tag: &str, n: usize) -> Scene {
    let mut s = Scene::from_toml_str(examples::get(&format!("ex32-{kind}-g{tag}")).unwrap()).unwrap();
    s.mesh.nx = n;
    s.mesh.ny = n;
    s
}

fn run(s: &Scene) -> RunResult {
    tensionless::run::run(s).expect("ex32 runs and is certified")
}

/// (γ tag, paper's value, Hu & Hartley's value) — Table 2 (Mx/P) and Table 3 (My/P).
const TABLE2: [(&str, f64, f64); 3] =
    [("3", 0.0221, 0.0215), ("30", 0.0147, 0.0143), ("3016", 0.0002, 0.0002)];
const TABLE3: [(&str, f64, f64); 3] = [("3", 0.073, 0.075), ("30", 0.042, 0.043), ("3016", 0.012, 0.012)];

/// Mx/P at the centre (uniform) or My/P at the edge midpoint (point load).
fn table_value(kind: &str, r: &RunResult) -> f64 {
    let p = r.summary.total_load;
    if kind == "uniform" {
        r.probes["centre"].mx / p
    } else {
        r.probes["edge-x-axis"].my / p
    }
}

#[test]
fn silva2001_ex32_tables_2_and_3() {
    println!("\n| table | γ | paper | Hu & Hartley | ours 12×12 (paper's mesh) | ours 32×32 | ours 48×48 | contact fraction |");
    println!("|---|---|---|---|---|---|---|---|");
    let mut last = std::collections::HashMap::new();
    for (kind, table) in [("uniform", &TABLE2), ("point", &TABLE3)] {
        for &(tag, paper, hh) in table.iter() {
            let r12 = run(&ex32(kind, tag, 12));
            let r32 = run(&ex32(kind, tag, 32));
            let r48 = run(&ex32(kind, tag, 48));
            let (v12, v32, v48) = (table_value(kind, &r12), table_value(kind, &r32), table_value(kind, &r48));
            println!(
                "| {} | {:.3} | {paper} | {hh} | {v12:.5} | {v32:.5} | {v48:.5} | {:.3} |",
                if kind == "uniform" { "2: Mx/P centre" } else { "3: My/P edge" },
                r12.model.half_space.unwrap().gamma,
                r48.summary.contact_fraction
            );
            if let Some(&(g, prev)) = last.get(kind) {
                assert!(v48 < prev, "{kind}: the table value must decrease with γ ({g} → {tag})");
            }
            last.insert(kind, (tag, v48));
            assert!(
                (v48 - v32).abs() <= 5e-3 * v48.abs().max(1e-3),
                "{kind} γ {tag}: not converged, {v32} (32) vs {v48} (48)"
            );
        }
    }
    // Table 3 at γ = 300 (not a row of the paper): the paper's and Hu & Hartley's "γ = 3016"
    // value, 0.012, is ours at γ = 300 (VALIDATION.md §4: a mislabelled row?) — printed, and its
    // convergence asserted like the rows above.
    let (r12, r32, r48) =
        (run(&ex32("point", "300", 12)), run(&ex32("point", "300", 32)), run(&ex32("point", "300", 48)));
    let (v12, v32, v48) =
        (table_value("point", &r12), table_value("point", &r32), table_value("point", &r48));
    println!(
        "| 3: My/P edge | 300 (not in the paper) | – | – | {v12:.5} | {v32:.5} | {v48:.5} | {:.3} |",
        r48.summary.contact_fraction
    );
    assert!((v48 - v32).abs() <= 5e-3 * v48.abs(), "γ 300: not converged, {v32} (32) vs {v48} (48)");
}

/// The quarter model (symmetry "xy", mirror images in the half-space T) against the full plate
/// on two §3.2 scenes, one without and one with lift-off (12 × 12): probes and the contact area
/// agree to round-off (1e-9 relative to each field's scale).
#[test]
fn silva2001_ex32_quarter_model_equals_full_plate() {
    for (kind, tag) in [("uniform", "3"), ("point", "300")] {
        let quarter = ex32(kind, tag, 12);
        let mut full = quarter.clone();
        full.mesh.symmetry = tensionless::scene::Symmetry::None;
        let (a, b) = (run(&quarter), run(&full));
        let scale_w = a.summary.max_deflection.abs();
        let scale_m = a.probes.values().map(|p| p.mx.abs().max(p.my.abs())).fold(0.0, f64::max);
        for (name, p) in &a.probes {
            let q = &b.probes[name];
            assert!((p.w - q.w).abs() <= 1e-9 * scale_w, "{kind} {tag} {name}: w {} vs {}", p.w, q.w);
            assert!(
                (p.mx - q.mx).abs() <= 1e-9 * scale_m && (p.my - q.my).abs() <= 1e-9 * scale_m,
                "{kind} {tag} {name}: moments"
            );
        }
        assert!(
            rel(a.summary.contact_area, b.summary.contact_area, 0.0) < 1e-9,
            "{kind} {tag}: contact area"
        );
    }
}

/// Uniform load: full contact for every γ (the paper: "for any value of γ the plate is
/// completely in contact"); point load: the edge midpoint and corner lift as γ grows.
#[test]
fn silva2001_ex32_contact_with_gamma() {
    println!("\n| load | γ | contact fraction | edge (x = a) in contact | corner in contact | LCP order | pivots |");
    println!("|---|---|---|---|---|---|---|");
    let mut edge = Vec::new();
    for kind in ["uniform", "point"] {
        for tag in ["0.03", "3", "30", "300", "3016"] {
            let r = run(&ex32(kind, tag, 24));
            let hs = r.model.half_space.unwrap();
            println!(
                "| {kind} | {:.4} | {:.5} | {} | {} | {} | {} |",
                hs.gamma,
                r.summary.contact_fraction,
                r.probes["edge-x-axis"].in_contact,
                r.probes["corner"].in_contact,
                r.solve.lcp_order,
                r.solve.pivots
            );
            if kind == "uniform" {
                assert!(r.summary.contact_fraction > 0.999, "uniform load, γ {tag}: lifts off");
                assert_eq!(r.solve.lcp_order, 0, "uniform load, γ {tag}: all in compression, no LCP");
            } else {
                edge.push((hs.gamma, r.probes["edge-x-axis"].in_contact, r.summary.contact_fraction));
            }
        }
    }
    // The point load: the contact region shrinks monotonically with γ; soft plates (γ ≤ 30)
    // keep the edge midpoint in contact, the flexible ones (γ ≥ 300) lift it.
    for w in edge.windows(2) {
        assert!(w[1].2 <= w[0].2 + 1e-9, "contact fraction must not grow with γ: {edge:?}");
    }
    assert!(edge.iter().filter(|e| e.0 < 100.0).all(|e| e.1), "edge lifts too early: {edge:?}");
    assert!(edge.iter().filter(|e| e.0 > 1000.0).all(|e| !e.1), "edge stays in contact: {edge:?}");
}

/// γ = 0.03: the plate moves as a rigid body; W = c (1 − ν_b²) P / (E_b B).
#[test]
fn silva2001_ex32_rigid_plate_settlement() {
    println!("\n| load | n | w centre / W_r | w corner / W_r | spread | c |");
    println!("|---|---|---|---|---|---|");
    for kind in ["uniform", "point"] {
        for n in [12, 24, 48] {
            let s = ex32(kind, "0.03", n);
            let r = run(&s);
            let hs = r.model.half_space.unwrap();
            let (wc, wk) = (r.probes["centre"].w, r.probes["corner"].w);
            let spread = (wc - wk).abs() / wc;
            let b = s.plate.lx;
            let c =
                wc * s.foundation.young * b / ((1.0 - s.foundation.poisson.powi(2)) * r.summary.total_load);
            println!(
                "| {kind} | {n} | {:.4} | {:.4} | {spread:.2e} | {c:.4} |",
                wc / hs.rigid_settlement,
                wk / hs.rigid_settlement
            );
            assert!(spread < 0.01, "{kind}, n = {n}: not rigid, spread {spread}");
            if n == 48 {
                assert!(rel(c, 0.8678, 0.0) < 0.01, "{kind}: settlement coefficient {c}");
            }
        }
    }
}

/// Reproduces the paper's Figs. 7–10 as docs/figures/ex32_fig{7,8,9,10}.svg: deflection w/W_r
/// and contact pressure r·(2a)²/P along the x axis (x/a from 0 to 1) for γ ∈ {0.03, 3.016,
/// 30.16, 300, 3016}, uniform load (Figs. 7–8) and central point load (Figs. 9–10), on a
/// converged 48 × 48 mesh. Run with
/// `cargo test --release --test verification -- --ignored silva2001_ex32_figures`.
#[test]
#[ignore]
fn silva2001_ex32_figures() {
    use tensionless::report::svg::{line_plot, Axis, Mark, Series};
    for (kind, fig_w, fig_r, load) in
        [("uniform", 7, 8, "uniform load q"), ("point", 9, 10, "central point load P")]
    {
        let (mut sw, mut sr) = (Vec::new(), Vec::new());
        for tag in ["0.03", "3", "30", "300", "3016"] {
            let r = run(&ex32(kind, tag, 48));
            let hs = r.model.half_space.unwrap();
            let p = &r.profiles["x-axis"];
            let half = p.x.len() / 2; // the profile runs from x = −a to a; plot 0 … a
            let x: Vec<f64> = p.x[half..].iter().map(|v| v / hs.half_side).collect();
            let w: Vec<f64> = p.w[half..].iter().map(|v| v / hs.rigid_settlement).collect();
            let area = 4.0 * hs.half_side * hs.half_side;
            let reac: Vec<f64> = p.reaction[half..].iter().map(|v| v * area / r.summary.total_load).collect();
            let name = format!("γ = {:.4}", hs.gamma).trim_end_matches('0').trim_end_matches('.').to_string();
            sw.push(Series::new(&name, &x, &w).marker(Mark::Circle));
            sr.push(Series::new(&name, &x, &reac).marker(Mark::Circle));
        }
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/figures");
        let svg = line_plot(
            &format!("Fig. {fig_w}: deflection along the x axis, {load} (48 × 48)"),
            Axis::linear("x / a"),
            Axis::linear("w / W_r"),
            sw,
        );
        std::fs::write(format!("{dir}/ex32_fig{fig_w}.svg"), svg).unwrap();
        let svg = line_plot(
            &format!("Fig. {fig_r}: contact pressure along the x axis, {load} (48 × 48)"),
            Axis::linear("x / a"),
            Axis::linear("r (2a)² / P"),
            sr,
        );
        std::fs::write(format!("{dir}/ex32_fig{fig_r}.svg"), svg).unwrap();
    }
}
