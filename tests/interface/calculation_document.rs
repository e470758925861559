//! The calculation document (issue 25, Deliver 2, 3, 5 and the rough edges the lead fixed):
//! the input echo in the result JSON and report.html, the plausibility warnings, the header
//! line and A4 print rules, figure captions, explicit combination factors, distinct files for
//! combinations whose names sanitize alike, and the certificate line stated relative first.
//!
//! Every expectation is derived from the scene's own numbers (the thickness, the loads, the
//! mesh) or from a definition (SHA-256 of the file's bytes, the rule's threshold): none is a
//! snapshot of today's output. Each test failed before the change it protects (no `input`, no
//! `plausibility:` warning, no `@page`, one file per sanitized name, the certificate line in
//! absolute numbers only).

use std::collections::BTreeSet;
use tensionless::combinations::run_all;
use tensionless::report::json::to_json;
use tensionless::report::write::output_files;
use tensionless::run::{run, Options};
use tensionless::scene::Scene;

/// A plausible raft in kN and m: 10 × 10 m, t = 0.5 m, C30 concrete (E = 3·10⁷ kN/m²,
/// ρ = 2.5 t/m³, g = 9.81 m/s²: 12.3 kPa self-weight), Winkler k = 2·10⁴ kN/m³, a floor load
/// of 20 kPa, 20 × 20 Mindlin elements (h = 0.5 m = t). Its settlement ≈ (20 + 12.3)/2·10⁴ =
/// 1.6 mm: every rule holds.
fn raft(thickness: f64, density: f64, n: usize, theory: &str, modulus: f64) -> String {
    format!(
        r#"
schema = 1
title = "plausible raft"
gravity = 9.81
[units]
length = "m"
force = "kN"
[plate]
theory = "{theory}"
lx = 10.0
ly = 10.0
thickness = {thickness}
young = 3.0e7
poisson = 0.2
density = {density}
[mesh]
nx = {n}
ny = {n}
[foundation]
model = "winkler"
modulus = {modulus}
[[load]]
kind = "uniform"
pressure = 20.0
"#
    )
}

fn plausibility(text: &str) -> Vec<String> {
    let r = run(&Scene::from_toml_str(text).unwrap()).unwrap();
    r.solve.warnings.into_iter().filter(|w| w.starts_with("plausibility:")).collect()
}

fn has(ws: &[String], what: &str) -> bool {
    ws.iter().any(|w| w.contains(what) && w.contains("(rule"))
}

#[test]
fn a_plausible_raft_draws_no_plausibility_warning() {
    let ws = plausibility(&raft(0.5, 2.5, 20, "mindlin", 2.0e4));
    assert!(ws.is_empty(), "{ws:#?}");
}

#[test]
fn each_plausibility_rule_fires_with_its_number() {
    // a 1 mm raft: a free plate under a uniform load on uniform springs translates, w = q/k =
    // (20 + 2.5 · 9.81 · 0.001)/2·10⁴ = 1.00123 mm > t = 1 mm; and h/t = 0.5/0.001 = 500 > 20
    let ws = plausibility(&raft(0.001, 2.5, 20, "mindlin", 2.0e4));
    assert!(has(&ws, "|w| = 0.00100123 m exceeds the plate's thickness t = 0.001 m"), "{ws:#?}");
    assert!(has(&ws, "the largest element side is 500.0× the plate's thickness"), "{ws:#?}");
    // the density in kg/m³ with forces in kN: ρ g t = 2500 · 9.81 · 0.5 = 12262.5 kN/m² (> 250 kPa),
    // ρ g = 24525 kN/m³ (> 100), and the self-weight 1.226·10⁶ kN is 613× the 2000 kN floor load
    let ws = plausibility(&raft(0.5, 2500.0, 20, "mindlin", 2.0e4));
    assert!(has(&ws, "ρ g t = 12262.5 kN/m²"), "{ws:#?}");
    assert!(has(&ws, "the unit weight ρ g = 24525 kN/m³"), "{ws:#?}");
    assert!(has(&ws, "is 613× the applied loads 2000 kN"), "{ws:#?}");
    // a 2 × 2 mesh (and h = 5 m = 10 t)
    let ws = plausibility(&raft(0.5, 2.5, 2, "mindlin", 2.0e4));
    assert!(has(&ws, "the mesh has 2 × 2 elements over the plate"), "{ws:#?}");
    // Kirchhoff elements of h = 0.1 m on a 1 m plate: h/t = 0.1 < 1/5
    let ws = plausibility(&raft(1.0, 2.5, 100, "kirchhoff", 2.0e4));
    assert!(has(&ws, "the smallest element side is 0.100× the plate's thickness"), "{ws:#?}");
    // soft soil: w ≈ (20 + 24.5)/64 = 0.70 m, above span/50 = 0.2 m, below t = 1 m
    let ws = plausibility(&raft(1.0, 2.5, 20, "mindlin", 64.0));
    assert!(has(&ws, "exceeds span/50 = 0.2 m"), "{ws:#?}");
    // the paper's §3.3 free plate under its central point load bears on a near circle of radius
    // r = 0.48 a (a = 0.5, the half side; §3.3, Fig. 12): π (0.24)² = 0.18 of the unit plate,
    // so about 82 % lifts off, far above the rule's 50 % (measured here: 80.9 %)
    let ex33 = tensionless::scene::examples::get("ex33-center").unwrap();
    let ws = plausibility(&ex33.replace("nx = 20", "nx = 10").replace("ny = 20", "ny = 10"));
    assert!(has(&ws, "of the plate lifts off the foundation"), "{ws:#?}");
}

#[test]
fn the_input_echo_writes_every_default_out() {
    // a zone that sets only the density, a foundation without interpolation or pressure, a
    // combination that leaves a case out and does not name the self-weight
    let text = r#"
schema = 1
title = "echo"
gravity = 9.81
[plate]
theory = "mindlin"
lx = 4.0
ly = 4.0
thickness = 0.3
young = 3.0e7
poisson = 0.2
density = 2.5
[[zone]]
outline = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]
density = 3.0
[mesh]
nx = 8
ny = 8
[foundation]
model = "winkler"
modulus = 1.0e4
[[case]]
name = "dead"
[[case.load]]
kind = "uniform"
pressure = 10.0
[[case]]
name = "live"
[[case.load]]
kind = "uniform"
pressure = 5.0
[[combination]]
name = "only dead"
factors = { dead = 1.35 }
"#;
    let scene = Scene::from_toml_str(text).unwrap();
    let c = run_all(&scene, &Options::default(), None).unwrap();
    let doc = c.to_json();
    let input = &doc["input"];
    assert_eq!(input["foundation"]["interpolation"], "consistent");
    assert_eq!(input["foundation"]["pressure"], "bilinear");
    assert_eq!(input["foundation"]["contact"], "tensionless");
    assert_eq!(input["zone"][0]["thickness"], 0.3, "a zone's thickness is the plate's");
    assert_eq!(input["zone"][0]["young"], 3.0e7);
    assert_eq!(input["mesh"]["symmetry"], "auto");
    assert_eq!(input["solver"]["formulation"], "auto");
    let factors = input["combination"][0]["factors"].as_array().unwrap();
    let pairs: Vec<(String, f64)> =
        factors.iter().map(|p| (p[0].as_str().unwrap().to_string(), p[1].as_f64().unwrap())).collect();
    assert_eq!(
        pairs,
        vec![("dead".into(), 1.35), ("live".into(), 0.0), ("self-weight".into(), 1.0)],
        "every factor written out, the implicit self-weight 1 included"
    );
    assert_eq!(input["quantities"]["plate.thickness"], "length");
    assert_eq!(input["quantities"]["foundation.modulus"], "modulus");
    // the reports show the explicit factors too
    assert!(c.summary().contains("== combination only dead: 1.35 × dead + 0 × live + 1 × self-weight"));
    let html = c.report_html(&[]);
    assert!(html.contains("1.35 × dead + 0 × live + 1 × self-weight"));
    for section in ["Plate ([plate])", "Plate zones", "Foundation ([foundation])", "Load cases ([[case]])"] {
        assert!(html.contains(section), "no input table {section}");
    }
    // the runs inside carry no echo of their own (the document has one)
    assert!(doc["combinations"][0]["result"].get("input").is_none());
}

#[test]
fn the_echo_names_units_from_the_units_table() {
    let r = run(&Scene::from_toml_str(&raft(0.5, 2.5, 8, "mindlin", 2.0e4)).unwrap()).unwrap();
    let doc = to_json(&r);
    let u = &doc["input"]["units"];
    assert_eq!(u["pressure"], "kN/m²");
    assert_eq!(u["modulus"], "kN/m³");
    assert_eq!(u["acceleration"], "m/s²");
    let html = output_files(&r).unwrap().into_iter().find(|f| f.0 == "report.html").unwrap().1;
    assert!(html.contains("<td>20000 kN/m³</td>"), "the modulus with its unit in the input table");
}

#[test]
fn the_cli_records_the_scene_files_sha256_in_the_result_and_the_report_header() {
    use sha2::{Digest, Sha256};
    let dir = std::env::temp_dir().join(format!("tl-doc-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("raft.toml");
    let text = raft(0.5, 2.5, 8, "mindlin", 2.0e4);
    std::fs::write(&file, &text).unwrap();
    let expected: String = Sha256::digest(text.as_bytes()).iter().map(|b| format!("{b:02x}")).collect();
    let out = dir.join("out");
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_tensionless"))
        .args(["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    assert!(status.status.success(), "{}", String::from_utf8_lossy(&status.stderr));
    let doc: serde_json::Value = serde_json::from_slice(&status.stdout).unwrap();
    assert_eq!(doc["input"]["source"]["sha256"], expected.as_str());
    assert_eq!(doc["input"]["source"]["bytes"], text.len());
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    let header = html.split("<p class=\"header\">").nth(1).unwrap().split("</p>").next().unwrap();
    assert!(header.contains(&expected), "{header}");
    assert!(header.contains(concat!("tensionless ", env!("CARGO_PKG_VERSION"))), "{header}");
    assert!(header.contains(" UTC"), "{header}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn report_html_prints_on_a4_with_captions_and_warnings_first() {
    let text = tensionless::scene::examples::get("ex33-center").unwrap();
    let r = run(&Scene::from_toml_str(text).unwrap()).unwrap();
    let files = output_files(&r).unwrap();
    let html = &files.iter().find(|f| f.0 == "report.html").unwrap().1;
    assert!(html.contains("@page{size:A4"), "A4 page rule");
    assert!(html.contains("@media print"), "print rules");
    assert!(html.contains("counter(page)"), "page numbers");
    // the warnings (ex33's point load at least) come before the first section
    let warn = html.find("class=\"warnbox\"").expect("a warning box");
    assert!(warn < html.find("<h2").unwrap(), "warnings open the report");
    // every figure has a caption that says what it shows, not only its file name
    let figures = files.iter().filter(|f| f.0.ends_with(".svg")).count();
    let captions: Vec<&str> =
        html.split("<figcaption>").skip(1).map(|c| c.split("</figcaption>").next().unwrap()).collect();
    assert_eq!(captions.len(), figures);
    for c in &captions {
        let text = c.split("<span").next().unwrap().trim();
        assert!(text.len() > 12 && !text.ends_with(".svg"), "caption {c:?}");
    }
}

#[test]
fn combinations_whose_names_sanitize_alike_get_distinct_files_and_vtk_arrays() {
    let text = r#"
schema = 1
[plate]
theory = "kirchhoff"
lx = 1.0
ly = 1.0
thickness = 0.05
young = 1000.0
poisson = 0.3
[mesh]
nx = 4
ny = 4
[foundation]
model = "winkler"
modulus = 100.0
[[case]]
name = "q"
[[case.load]]
kind = "uniform"
pressure = 1.0
[[combination]]
name = "a b"
factors = { q = 1.0 }
[[combination]]
name = "a_b"
factors = { q = 2.0 }
"#;
    let c = run_all(&Scene::from_toml_str(text).unwrap(), &Options::default(), None).unwrap();
    let files = c.output_files().unwrap();
    let names: BTreeSet<&str> = files.iter().map(|f| f.0.as_str()).collect();
    assert_eq!(names.len(), files.len(), "a file name written twice");
    assert_eq!(c.tags(), vec!["a_b".to_string(), "a_b-2".to_string()]);
    let vtk = c.to_vtk().unwrap();
    let arrays: Vec<&str> = vtk.lines().filter_map(|l| l.strip_prefix("SCALARS ")).collect();
    let distinct: BTreeSet<&str> = arrays.iter().map(|l| l.split(' ').next().unwrap()).collect();
    assert_eq!(distinct.len(), arrays.len(), "a VTK array name written twice");
}

#[test]
fn the_certificate_line_states_the_relative_checks_against_their_thresholds() {
    // a 1 µm plate: absolute residuals in the scene's units are O(1) beside w ≈ 1e14, the
    // relative ones (what the certificate checks) round-off
    let text = tensionless::scene::examples::get("ex33-center")
        .unwrap()
        .replace("thickness = 0.018", "thickness = 1e-6");
    let r = run(&Scene::from_toml_str(&text).unwrap()).unwrap();
    let s = tensionless::report::text::summary(&r);
    let line = s.lines().find(|l| l.starts_with("certified")).unwrap();
    assert!(line.starts_with("certified relative complementarity"), "{line}");
    assert!(line.contains("(≤ 1e-9)") && line.contains("in the scene's units"), "{line}");
    assert!(r.solve.certificate_relative.complementarity <= 1e-9);
}
