//! Figures that must not mislead (issue 25): checks on the text of the generated SVG and HTML,
//! since what a browser would show is decided by that text. Up and down forces drawn apart,
//! legends off the data, titles inside the figure, a colour scale that the corner singularity
//! of a half-space does not flatten, the envelope's w drawn like the combinations', units and
//! numbers a designer can read.

use tensionless::report::write::output_files;
use tensionless::run::run;
use tensionless::scene::{examples, Scene};

fn example(name: &str) -> String {
    examples::get(name).unwrap_or_else(|| panic!("no built-in scene {name}")).to_string()
}

fn files_of(text: &str) -> Vec<(String, String)> {
    output_files(&run(&Scene::from_toml_str(text).unwrap()).unwrap()).unwrap()
}

fn file<'a>(files: &'a [(String, String)], name: &str) -> &'a str {
    &files.iter().find(|f| f.0 == name).unwrap_or_else(|| panic!("no {name}")).1
}

/// The elements (`<path …/>`, `<circle …/>`) of `svg` with attribute `class="CLASS"`.
fn with_class<'a>(svg: &'a str, class: &str) -> Vec<&'a str> {
    let key = format!("class=\"{class}\"");
    svg.lines().filter(|l| l.contains(&key)).collect()
}

/// The `d` attribute of an SVG element line, as its points relative to the first one (its
/// shape, wherever it is drawn).
fn shape_of(element: &str) -> Vec<(i64, i64)> {
    let d = element.split(" d=\"").nth(1).and_then(|r| r.split('"').next()).unwrap_or("");
    let nums: Vec<f64> =
        d.split(|c: char| c.is_ascii_alphabetic() || c == ' ').filter_map(|t| t.parse().ok()).collect();
    let pts: Vec<(f64, f64)> = nums.chunks(2).filter(|c| c.len() == 2).map(|c| (c[0], c[1])).collect();
    pts.iter()
        .map(|p| (((p.0 - pts[0].0) * 10.0).round() as i64, ((p.1 - pts[0].1) * 10.0).round() as i64))
        .collect()
}

#[test]
fn upward_and_downward_point_loads_are_drawn_apart_with_legend_entries() {
    // Goal: a force lifting the plate must not look like one pressing it (issue 25: "up and
    // down load arrows are drawn alike").
    // Input: ex33-center (free plate, tensionless Winkler, central force 1 down) with a
    // second point load of −0.2 (upward) at (0.3, 0.3); a coarse 8 × 8 mesh (the figure is
    // what is checked, not the numbers).
    // Checked: on the contact map and on every colour map, one marker of class `load-down`
    // and one of class `load-up`, of different shapes (the triangles point opposite ways),
    // and a legend entry for each direction.
    let text = example("ex33-center").replace("nx = 20\nny = 20", "nx = 8\nny = 8")
        + "\n[[load]]\nkind = \"point\"\nx = 0.3\ny = 0.3\nforce = -0.2\n";
    let files = files_of(&text);
    for name in ["contact.svg", "map-w.svg", "map-pressure.svg"] {
        let svg = file(&files, name);
        let (down, up) = (with_class(svg, "load-down"), with_class(svg, "load-up"));
        // one marker on the plate and one in the legend, per direction
        assert_eq!((down.len(), up.len()), (2, 2), "{name}: down {down:?}, up {up:?}");
        assert_ne!(shape_of(down[0]), shape_of(up[0]), "{name}: same shape up and down");
        assert!(svg.contains("force downward") && svg.contains("force upward"), "{name}: legend");
    }
}
