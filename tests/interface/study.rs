//! The accuracy–cost study (`src/study/`, `tensionless study`): on small meshes it produces
//! the tables and the figures, its errors fall with refinement, its references are the right
//! ones (the exact beam for §3.1, Navier for a simply supported bilateral plate, Richardson
//! otherwise), the CSV parses and the SVG is well-formed; and the command on the paper's
//! example 3.3 writes the table and the frontier plot. No assertion is made on any time.

use crate::common;

use std::process::Command;
use tensionless::scene::{FormulationChoice, LcpChoice, Scene};
use tensionless::study::{self, Reference, StudyOptions, StudyReport};

fn builtin(name: &str) -> Scene {
    Scene::from_toml_str(tensionless::scene::examples::get(name).expect("built-in scene")).expect("scene")
}

fn options(meshes: &[usize], formulations: &[FormulationChoice], solvers: &[LcpChoice]) -> StudyOptions {
    StudyOptions {
        meshes: meshes.to_vec(),
        formulations: formulations.to_vec(),
        solvers: solvers.to_vec(),
        repeats: 1,
        ..Default::default()
    }
}

/// A simply supported Kirchhoff square (side 1, D = 1, ν = 0.3) on a bilateral Winkler
/// foundation k L⁴/D = 100 under a uniform load: the Navier series is exact.
fn navier_scene() -> Scene {
    let text = common::navier_scene("kirchhoff", 4, 100.0, 0.01)
        + "[[probe]]\nname = \"off-centre\"\nx = 0.25\ny = 0.125\n";
    Scene::from_toml_str(&text).expect("Navier scene")
}

/// Split one CSV line (RFC 4180 quoting, no embedded newlines in our files).
fn csv_split(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            ('"', true) => quoted = false,
            ('"', false) if cur.is_empty() => quoted = true,
            (',', false) => out.push(std::mem::take(&mut cur)),
            (c, _) => cur.push(c),
        }
    }
    assert!(!quoted, "unterminated quote in {line}");
    out.push(cur);
    out
}

/// Parse the CSV into a header and rows of equal width.
fn parse_csv(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = text.lines();
    let header = csv_split(lines.next().expect("a header"));
    let rows: Vec<Vec<String>> = lines.map(csv_split).collect();
    for r in &rows {
        assert_eq!(r.len(), header.len(), "a CSV row of the wrong width: {r:?}");
    }
    (header, rows)
}

/// The library's well-formedness check of its SVG figures.
fn assert_well_formed_svg(svg: &str) {
    if let Err(e) = tensionless::report::svg::check_well_formed(svg) {
        panic!("{e}");
    }
}

/// The max error of the first solved run at each mesh, coarse to fine.
fn max_errors_by_mesh(r: &StudyReport) -> Vec<(usize, f64)> {
    let mut out: Vec<(usize, f64)> = Vec::new();
    for row in &r.rows {
        if let Some(s) = &row.solved {
            if !out.iter().any(|(n, _)| *n == row.n) {
                out.push((row.n, s.max_error().expect("a max error")));
            }
        }
    }
    out
}

#[test]
fn ex31_study_tables_beam_reference_and_falling_errors() {
    use FormulationChoice::*;
    let r = study::run(
        &builtin("ex31"),
        &options(&[4, 8, 16], &[F1, F2, F3], &[LcpChoice::Lemke, LcpChoice::Bpp]),
    )
    .expect("study");
    assert_eq!(r.rows.len(), 3 * 3 * 2, "one row per mesh, formulation and solver");
    // every quantity has the exact beam as its reference, the lift-off point included
    assert!(r.quantities.iter().all(|q| q.source == Reference::Beam), "{:?}", r.quantities);
    assert!(r.quantities.iter().any(|q| q.name == "lift_off.x"));
    // all formulations and solvers solve the same discrete problem
    for n in [4, 8, 16] {
        let runs: Vec<_> =
            r.rows.iter().filter(|row| row.n == n).filter_map(|row| row.solved.as_ref()).collect();
        assert_eq!(runs.len(), 6, "n = {n}: every combination solves ex31");
        for s in &runs[1..] {
            for (a, b) in s.values.iter().zip(&runs[0].values) {
                assert!((a - b).abs() <= 1e-8 * b.abs().max(1e-6), "n = {n}: {a} vs {b}");
            }
        }
        // the LCP orders: formulation 1 = 2 · DOFs + contact nodes, 2 and 3 = contact nodes
        for row in r.rows.iter().filter(|row| row.n == n) {
            let s = row.solved.as_ref().expect("solved");
            let want = if row.formulation == F1 { 2 * s.dofs + s.contact_nodes } else { s.contact_nodes };
            assert_eq!(s.lcp_order, want, "n = {n}, {:?}", row.formulation);
            assert!(s.pivots > 0);
        }
    }
    let errs = max_errors_by_mesh(&r);
    assert_eq!(errs.len(), 3);
    assert!(errs[0].1 > errs[1].1 && errs[1].1 > errs[2].1, "max error falls with refinement: {errs:?}");
    assert!(errs[2].1 < 0.05, "{errs:?}");
    // the Markdown has the cost and error tables with their columns
    let md = r.markdown();
    for col in [
        "| n | mesh | F | solver | part | DOFs | contact nodes | LCP order | pivots | assemble s | build s | LCP s |",
        "other s | post s | total s | runs | note |",
        "## Relative errors",
        "| n | F | solver | max error | centre.w |",
        "beam on Winkler foundation (exact)",
    ] {
        assert!(md.contains(col), "missing {col:?} in\n{md}");
    }
    // the CSV parses, with one row per study row and the error columns filled
    let (header, rows) = parse_csv(&r.csv());
    assert_eq!(rows.len(), r.rows.len());
    for col in [
        "n",
        "formulation",
        "solver",
        "dofs",
        "contact_nodes",
        "lcp_order",
        "pivots",
        "assemble_s",
        "build_s",
        "lcp_s",
        "post_s",
        "total_s",
        "max_error",
        "centre.w",
        "centre.w_error",
        "lift_off.x_error",
    ] {
        assert!(header.iter().any(|h| h == col), "CSV column {col} missing: {header:?}");
    }
    let ci = header.iter().position(|h| h == "max_error").unwrap();
    for row in &rows {
        let e: f64 = row[ci].parse().expect("max_error is a number");
        assert!(e.is_finite() && e >= 0.0);
    }
    // the figures are well-formed SVG with one line per formulation / solver
    let frontier = r.frontier_svg();
    assert_well_formed_svg(&frontier);
    for label in ["F1 / lemke", "F2 / bpp", "F3 / lemke"] {
        assert!(frontier.contains(label), "frontier legend lacks {label}");
    }
    assert_well_formed_svg(&r.convergence_svg());
}

#[test]
fn navier_reference_gives_the_expected_order_and_richardson_agrees() {
    let scene = navier_scene();
    let r = study::run(&scene, &options(&[4, 8, 16, 32], &[FormulationChoice::F3], &[LcpChoice::Lemke]))
        .expect("study");
    // bilateral contact: no LCP, one row per mesh stands for every combination
    assert!(r.rows.iter().all(|row| row.solved.as_ref().is_some_and(|s| s.formulation.is_none())));
    let q = |name: &str| r.quantities.iter().position(|q| q.name == name).unwrap_or_else(|| panic!("{name}"));
    for name in ["centre.w", "centre.reaction", "centre.mx", "off-centre.w", "max_deflection"] {
        let quantity = &r.quantities[q(name)];
        assert_eq!(quantity.source, Reference::Navier, "{name}");
    }
    // the conforming Bogner–Fox–Schmit rectangle: w converges at O(h⁴) at the nodes (the
    // centre is a node on every mesh), the moment at O(h²)
    let order_w = r.quantities[q("centre.w")].observed_order.expect("an observed order for centre.w");
    assert!((order_w - 4.0).abs() < 0.6, "centre.w order {order_w}");
    let order_m = r.quantities[q("centre.mx")].observed_order.expect("an observed order for centre.mx");
    assert!((order_m - 2.0).abs() < 0.5, "centre.mx order {order_m}");
    // the reaction is the nodal pressure of the bilinear contact field (src/post/mod.rs), O(h²)
    // against k w of the series even at a node
    let order_r = r.quantities[q("centre.reaction")].observed_order.unwrap();
    assert!((order_r - 2.0).abs() < 0.5, "reaction order {order_r}\n{}", r.markdown());
    // errors fall with refinement, quantity by quantity
    let solved: Vec<_> = r.rows.iter().filter_map(|row| row.solved.as_ref()).collect();
    assert_eq!(solved.len(), 4);
    for (qi, quantity) in r.quantities.iter().enumerate() {
        let e: Vec<f64> = solved.iter().map(|s| s.errors[qi].expect("an error")).collect();
        assert!(e.windows(2).all(|w| w[0] > w[1]), "{}: {e:?}", quantity.name);
    }
    // Richardson on the same values (what the study uses without an exact reference) observes
    // the same order (from n = 8, 16, 32) and extrapolates to the series value much better
    // than the finest mesh
    let h = [0.25, 0.125, 0.0625, 0.03125];
    let qi = q("centre.mx");
    let f: Vec<f64> = solved.iter().map(|s| s.values[qi]).collect();
    let (f_inf, p, observed) = study::richardson(&h, &f, 0.0).expect("asymptotic");
    assert!(observed);
    assert!((p - 2.0).abs() < 0.5, "Richardson order {p}");
    let exact = r.quantities[qi].reference.unwrap();
    assert!(
        (f_inf - exact).abs() < 0.2 * (f[2] - exact).abs(),
        "f_inf {f_inf}, exact {exact}, finest {}",
        f[2]
    );
}

#[test]
fn richardson_reference_on_a_point_load_scene() {
    // ex33-center: no analytic reference; Richardson for what converges, none for what the
    // point load makes singular (the Mindlin deflection and moment under the load)
    let r = study::run(
        &builtin("ex33-center"),
        &options(&[4, 8, 16], &[FormulationChoice::F3], &[LcpChoice::Lemke, LcpChoice::Bpp]),
    )
    .expect("study");
    let get = |name: &str| r.quantities.iter().find(|q| q.name == name).unwrap_or_else(|| panic!("{name}"));
    match &get("contact_area").source {
        Reference::Richardson { meshes, order, observed } => {
            assert_eq!(meshes, &vec![4, 8, 16]);
            assert!(*observed && *order > 0.5, "order {order}");
        }
        other => panic!("contact_area reference: {other:?}"),
    }
    // the corner lifts off on every mesh: its reaction is exactly zero, mesh-independent
    assert_eq!(get("corner.reaction").source, Reference::MeshIndependent);
    let errs = max_errors_by_mesh(&r);
    assert!(errs.windows(2).all(|w| w[0].1 > w[1].1), "{errs:?}");
    assert_well_formed_svg(&r.frontier_svg());
    parse_csv(&r.csv());
}

#[test]
fn cli_study_on_example_33_writes_the_table_and_the_frontier() {
    let dir = std::env::temp_dir().join(format!("tensionless-study-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = Command::new(env!("CARGO_BIN_EXE_tensionless"))
        .args([
            "study",
            "ex33-center",
            "--meshes",
            "4,8,16",
            "--formulations",
            "2,3",
            "--solvers",
            "lemke,bpp",
        ])
        .args(["--repeats", "1", "--out"])
        .arg(&dir)
        .output()
        .expect("run tensionless");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert!(stdout.contains("# Accuracy–cost study") && stdout.contains("| LCP order |"), "{stdout}");
    // progress on stderr: one line per combination (not a terminal here)
    assert!(stderr.contains("[1/12]") && stderr.contains("[12/12]"), "{stderr}");
    for f in ["study.md", "study.csv", "study_frontier.svg", "study_convergence.svg"] {
        assert!(dir.join(f).is_file(), "{f} not written");
    }
    let md = std::fs::read_to_string(dir.join("study.md")).unwrap();
    assert!(md.contains("| 16 | 16×16 | F3 | lemke | xy |"), "{md}");
    // formulation 2 with BPP on a free plate (not a P-matrix: nothing guarantees BPP) is a row
    // either way: solved and certified, or with its reason — never a failure of the study
    assert!(md.contains("| F2 | bpp |"), "{md}");
    let (header, rows) = parse_csv(&std::fs::read_to_string(dir.join("study.csv")).unwrap());
    assert_eq!(rows.len(), 12);
    assert!(header.iter().any(|h| h == "contact_area_error"));
    let svg = std::fs::read_to_string(dir.join("study_frontier.svg")).unwrap();
    assert_well_formed_svg(&svg);
    assert!(svg.contains("F3 / lemke") && svg.contains("F2 / lemke"));
    assert!(svg.contains("Accuracy–cost frontier") && svg.contains("n = 4, 8, 16"));
    let _ = std::fs::remove_dir_all(&dir);
}
