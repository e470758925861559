//! The outputs follow the plate's shape (issue 23, item 6): an L-shaped outline and a plate
//! with an opening, run end to end on small meshes on tensionless Winkler springs.
//!
//! SOURCE: the engine's own results; the exact numbers are geometric (the plate's area) or
//! follow from a rigid settlement (uniform load on uniform springs: the whole plate in contact).
//! GOAL: `summary.plate_area` is the outline's area minus the openings'; the contact area never
//! exceeds it, and equals it when everything is in contact (fraction 1); the maps stroke the
//! outline and the openings (the boundary of the plate cells) and paint nothing inside an
//! opening; the VTK file has one cell per plate cell (four per element on the Mindlin node
//! grid, which is twice as fine), all quads, on the points of plate cells only; the JSON holds
//! no NaN (written as null) anywhere; the extremes of w are taken over the plate only.
//! MESH: `mesh.size` = 1 (L: 108 elements) and 0.5 (opening).
//! TOLERANCE: areas to 1e-9 relative (sums of element areas, and marching squares of a field
//! positive everywhere: exact up to round-off).

use serde_json::Value;
use tensionless::report::write::output_files;
use tensionless::run::{analyse, report};
use tensionless::scene::Scene;

const L_OUTLINE: &str = "[[0, 0], [12, 0], [12, 6], [6, 6], [6, 12], [0, 12]]";

fn scene(theory: &str, outline: &str, openings: &[&str], size: f64, loads: &str) -> Scene {
    let mut text = format!(
        "schema = 1\ntitle = \"shaped\"\n[plate]\ntheory = \"{theory}\"\noutline = {outline}\n\
         thickness = 0.4\nyoung = 30e9\npoisson = 0.2\n"
    );
    for o in openings {
        text.push_str(&format!("[[opening]]\noutline = {o}\n"));
    }
    text.push_str(&format!(
        "[mesh]\nsize = {size}\n[foundation]\nmodel = \"winkler\"\nmodulus = 4e7\n{loads}"
    ));
    Scene::from_toml_str(&text).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

const UNIFORM: &str = "[[load]]\nkind = \"uniform\"\npressure = 20e3\n";

/// Every number of a JSON value, with its path, and whether any is null where a number was.
fn no_nulls(v: &Value, path: &str, out: &mut Vec<String>) {
    match v {
        Value::Null => out.push(path.to_string()),
        Value::Array(a) => a.iter().enumerate().for_each(|(i, e)| no_nulls(e, &format!("{path}[{i}]"), out)),
        Value::Object(m) => m.iter().for_each(|(k, e)| no_nulls(e, &format!("{path}.{k}"), out)),
        _ => {}
    }
}

struct Run {
    json: Value,
    files: Vec<(String, String)>,
    result: tensionless::report::RunResult,
    plate_cells: usize,
}

fn run(s: &Scene) -> Run {
    let a = analyse(s).expect("certified");
    let r = report(s, &a);
    let files = output_files(&r).unwrap();
    let text = &files.iter().find(|f| f.0 == "result.json").unwrap().1;
    assert!(!text.contains("NaN") && !text.contains("nan"), "no NaN in the JSON");
    let json: Value = serde_json::from_str(text).unwrap();
    let mut nulls = Vec::new();
    no_nulls(&json, "", &mut nulls);
    // solve.formulation is null when no LCP was needed: the one null the contract allows
    nulls.retain(|p| p != ".solve.formulation");
    assert!(nulls.is_empty(), "non-finite numbers at {nulls:?}");
    let g = &r.grid;
    let plate_cells =
        if g.cells.is_empty() { (g.nx() - 1) * (g.ny() - 1) } else { g.cells.iter().filter(|&&c| c).count() };
    Run { json, files, result: r, plate_cells }
}

fn file<'a>(r: &'a Run, name: &str) -> &'a str {
    &r.files.iter().find(|f| f.0 == name).unwrap_or_else(|| panic!("no {name}")).1
}

fn summary(r: &Run, key: &str) -> f64 {
    r.json["summary"][key].as_f64().unwrap_or_else(|| panic!("summary.{key}"))
}

/// The VTK file's cell count and types and its point count; checks they are consistent.
fn vtk_cells(text: &str) -> (usize, usize) {
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[3], "DATASET UNSTRUCTURED_GRID", "a shaped plate is an unstructured grid");
    let count = |kw: &str| -> (usize, usize) {
        let at = lines.iter().position(|l| l.starts_with(kw)).unwrap_or_else(|| panic!("no {kw}"));
        (at, lines[at].split_whitespace().nth(1).unwrap().parse().unwrap())
    };
    let (p_at, points) = count("POINTS ");
    let (c_at, cells) = count("CELLS ");
    let (t_at, types) = count("CELL_TYPES ");
    let (d_at, data) = count("POINT_DATA ");
    assert_eq!(c_at, p_at + points + 1);
    assert_eq!(t_at, c_at + cells + 1);
    assert_eq!(d_at, t_at + types + 1);
    assert_eq!((types, data), (cells, points));
    for l in &lines[c_at + 1..t_at] {
        let ids: Vec<usize> = l.split_whitespace().map(|t| t.parse().unwrap()).collect();
        assert_eq!(ids[0], 4);
        assert!(ids[1..].iter().all(|&k| k < points));
    }
    assert!(lines[t_at + 1..d_at].iter().all(|&l| l == "9"), "VTK_QUAD");
    (cells, points)
}

// Goal: an L under a uniform load on uniform springs is all in contact: contact area = plate
// area = 108, fraction 1, no boundary curve; the maps stroke the L; the Kirchhoff VTK (the
// vertex grid) has one quad per element.
#[test]
fn l_shape_all_in_contact() {
    let r = run(&scene("kirchhoff", L_OUTLINE, &[], 1.0, UNIFORM));
    let plate = summary(&r, "plate_area");
    assert!((plate - 108.0).abs() < 1e-9 * 108.0, "{plate}");
    assert!((summary(&r, "contact_area") - plate).abs() < 1e-9 * plate);
    assert!((summary(&r, "contact_fraction") - 1.0).abs() < 1e-9);
    assert!(r.json["summary"]["contact_boundary"].as_array().unwrap().is_empty());
    // the rigid settlement p/k everywhere on the plate (no meaningless 0 of the outer quadrant)
    let w0 = 20e3 / 4e7;
    for k in ["max_deflection", "min_deflection"] {
        assert!((summary(&r, k) - w0).abs() < 1e-6 * w0, "{k} {}", summary(&r, k));
    }
    assert_eq!(r.plate_cells, 108);
    assert_eq!(r.result.model.elements, 108);
    let (cells, points) = vtk_cells(file(&r, "result.vtk"));
    assert_eq!(cells, 108);
    // 13 × 13 vertices less the 6 × 6 of no plate cell (x, y ∈ {7, …, 12})
    assert_eq!(points, 169 - 36);
    // the L's edge, from the plate cells, in plan pixels: one closed path of six corners
    for name in ["contact.svg", "map-w.svg", "map-mx.svg"] {
        let svg = file(&r, name);
        let path =
            svg.lines().find(|l| l.contains("class=\"plate-outline\"")).unwrap_or_else(|| panic!("{name}"));
        let d = path.split("d=\"").nth(1).unwrap().split('"').next().unwrap();
        assert_eq!(d.matches('L').count(), 6, "{name}: {d}");
        assert_eq!(d.matches('Z').count(), 1, "{name}: {d}");
    }
    assert!(file(&r, "report.html").contains("class=\"plate-outline\""));
    // nodes.csv: the plate's vertices only
    assert_eq!(file(&r, "nodes.csv").lines().count(), 1 + 133);
}

// Goal: a plate with an opening under a uniform load: plate area = outline − opening, all in
// contact; the maps stroke the outline and the opening and paint no cell inside it; the Mindlin
// VTK has four quads per element, none inside the opening.
#[test]
fn opening_all_in_contact() {
    let opening = "[[2, 3], [5, 3], [5, 5], [2, 5]]";
    let r = run(&scene("mindlin", L_OUTLINE, &[opening], 0.5, UNIFORM));
    let plate = summary(&r, "plate_area");
    assert!((plate - (108.0 - 6.0)).abs() < 1e-9 * plate, "{plate}");
    assert!((summary(&r, "contact_area") - plate).abs() < 1e-9 * plate);
    assert!((summary(&r, "contact_fraction") - 1.0).abs() < 1e-9);
    assert_eq!(r.plate_cells, 408);
    let (cells, _) = vtk_cells(file(&r, "result.vtk"));
    assert_eq!(cells, 4 * r.plate_cells, "the Mindlin node grid is twice as fine");
    let svg = file(&r, "map-w.svg");
    let path = svg.lines().find(|l| l.contains("class=\"plate-outline\"")).unwrap();
    assert_eq!(path.matches('Z').count(), 2, "outline and opening: {path}");
    // one colour rectangle per plate cell (the grid is coarser than the map's block size):
    // nothing painted inside the opening or outside the L
    let g = &r.result.grid;
    let inside = |x: f64, y: f64| x > 2.0 && x < 5.0 && y > 3.0 && y < 5.0;
    let block: Vec<&str> = svg
        .lines()
        .skip_while(|l| !l.starts_with("<g shape-rendering=\"crispEdges\">"))
        .skip(1)
        .take_while(|l| !l.starts_with("</g>"))
        .collect();
    assert_eq!(block.len(), r.plate_cells, "colour cells");
    assert!(block.iter().all(|l| l.starts_with("<rect ")));
    for j in 0..g.ny() - 1 {
        for i in 0..g.nx() - 1 {
            let (xc, yc) = (0.5 * (g.xs[i] + g.xs[i + 1]), 0.5 * (g.ys[j] + g.ys[j + 1]));
            assert_eq!(g.cell_on_plate(i, j), !(inside(xc, yc) || (xc > 6.0 && yc > 6.0)), "cell ({i}, {j})");
        }
    }
}

// Goal: a point load beside the opening: partial contact, contact area ≤ plate area, the
// contact boundary's signed areas add up to the contact area and lie on the plate.
#[test]
fn opening_partial_contact() {
    let opening = "[[4, 2], [8, 2], [8, 5], [4, 5]]";
    let load = "[[load]]\nkind = \"point\"\nx = 8.5\ny = 3.5\nforce = 1e6\n";
    let outline = "[[0, 0], [12, 0], [12, 8], [0, 8]]";
    let r = run(&scene("kirchhoff", outline, &[opening], 0.5, load));
    let plate = summary(&r, "plate_area");
    assert!((plate - (96.0 - 12.0)).abs() < 1e-9 * plate);
    let area = summary(&r, "contact_area");
    assert!(area > 0.0 && area < plate, "{area}");
    assert!((summary(&r, "contact_fraction") - area / plate).abs() < 1e-12);
    let loops = &r.result.summary.contact_boundary;
    assert!(!loops.is_empty());
    let signed: f64 = loops.iter().map(|l| tensionless::report::contour::signed_area(l)).sum();
    assert!((signed - area).abs() < 1e-9 * plate, "{signed} vs {area}");
    for p in loops.iter().flatten() {
        let in_opening = p[0] > 4.0 + 1e-9 && p[0] < 8.0 - 1e-9 && p[1] > 2.0 + 1e-9 && p[1] < 5.0 - 1e-9;
        assert!(!in_opening, "boundary point {p:?} inside the opening");
    }
}
