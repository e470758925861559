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

/// The output files of a scene with cases (every combination and the envelope).
fn combined_files_of(text: &str) -> Vec<(String, String)> {
    let scene = Scene::from_toml_str(text).unwrap();
    let c = tensionless::combinations::run_all(&scene, &tensionless::run::Options::default(), None).unwrap();
    c.output_files().unwrap()
}

/// The y tick labels of the first panel of a figure as `(pixel y, value)`, in the order they
/// are written (a tick label is a `<text … font-size="11" text-anchor="end">` left of the
/// frame; each panel writes its ticks by increasing value, so the first panel's end where the
/// value falls back).
fn first_panel_y_ticks(svg: &str) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    for l in
        svg.lines().filter(|l| l.starts_with("<text") && l.contains(r#"font-size="11" text-anchor="end""#))
    {
        let y: f64 =
            l.split(" y=\"").nth(1).and_then(|r| r.split('"').next()).and_then(|v| v.parse().ok()).unwrap();
        let v: f64 =
            l.split('>').nth(1).and_then(|r| r.split('<').next()).unwrap().replace('−', "-").parse().unwrap();
        if out.last().is_some_and(|p| v <= p.1) {
            break;
        }
        out.push((y, v));
    }
    out
}

#[test]
fn the_envelope_draws_w_positive_down_like_every_combination() {
    // Goal: the envelope's w must read the same way as each combination's profile (issue 25:
    // "the envelope plots w with the opposite sign to the combinations").
    // Input: the built-in piled-raft (two combinations, SLS and wind) and its profile
    // "x-axis".
    // Checked: the y tick values of the envelope's w figure grow downward (inverted axis,
    // positive toward the foundation), as those of SLS-profile-x-axis.svg do, and its label
    // says "positive down".
    let files = combined_files_of(&example("piled-raft"));
    // larger values lower on the page: the pixel y grows with the value
    let down = |ticks: &[(f64, f64)]| ticks.len() >= 2 && ticks.windows(2).all(|w| w[1].0 > w[0].0);
    let combination = first_panel_y_ticks(file(&files, "SLS-profile-x-axis.svg"));
    assert!(down(&combination), "a combination's w axis: {combination:?}");
    let env = file(&files, "envelope-profile-x-axis-w.svg");
    let ticks = first_panel_y_ticks(env);
    assert!(down(&ticks), "the envelope's w axis must grow downward too: {ticks:?}");
    assert!(env.contains("positive down"));
}

#[test]
fn the_envelope_tables_and_figures_carry_the_scene_units() {
    // Goal: the envelope's numbers come with their units (issue 25: "units are missing on the
    // envelope").
    // Input: piled-raft with [units] length = "m", force = "N".
    // Checked: report.html's envelope table names max_w [m], max_reaction [N/m²] and
    // max_mx [N·m/m]; the overlaid figures label their axes with m, N/m², N·m/m; the text
    // summary prints the envelope lines with their unit.
    let text = example("piled-raft") + "\n[units]\nlength = \"m\"\nforce = \"N\"\n";
    let files = combined_files_of(&text);
    let html = file(&files, "report.html");
    for label in ["max_w [m]", "max_reaction [N/m²]", "max_mx [N·m/m]"] {
        assert!(html.contains(label), "report.html: no {label}");
    }
    assert!(file(&files, "envelope-profile-x-axis-w.svg").contains("deflection w [m]"));
    assert!(file(&files, "envelope-profile-x-axis-w.svg").contains("arc length from the start [m]"));
    assert!(file(&files, "envelope-profile-x-axis-reaction.svg").contains("reaction [N/m²]"));
    assert!(file(&files, "envelope-profile-x-axis-mx.svg").contains("mx [N·m/m]"));
    let scene = Scene::from_toml_str(&text).unwrap();
    let c = tensionless::combinations::run_all(&scene, &tensionless::run::Options::default(), None).unwrap();
    let summary = c.summary();
    let line = summary.lines().find(|l| l.starts_with("plate  max_w")).unwrap();
    assert!(line.contains(" m  ("), "{line}");
}

/// `(x, text, font size)` of every bold heading line of an SVG and its viewBox width.
fn headings(svg: &str) -> (f64, Vec<(f64, String, f64)>) {
    let attr = |l: &str, a: &str| -> f64 {
        l.split(&format!(" {a}=\""))
            .nth(1)
            .and_then(|r| r.split('"').next())
            .and_then(|v| v.parse().ok())
            .unwrap()
    };
    let vb = svg.split("viewBox=\"0 0 ").nth(1).and_then(|r| r.split(' ').next()).unwrap().parse().unwrap();
    let lines = svg
        .lines()
        .filter(|l| l.starts_with("<text") && l.contains(r#"font-weight="bold""#))
        .map(|l| {
            let t = l.split('>').nth(1).and_then(|r| r.split('<').next()).unwrap().to_string();
            (attr(l, "x"), t, attr(l, "font-size"))
        })
        .collect();
    (vb, lines)
}

#[test]
fn sweep_figure_titles_fit_inside_the_figure() {
    // Goal: no title runs off the figure (issue 25: "the sweep title is cut off": a wide legend
    // beside the plot moved the plot's centre, where the title was centred, to the left).
    // Input: ex33-center at 4 × 4 swept over three keys (3 × 3 × 2 = 18 points: the overlay
    // legends are long and drawn beside the plot).
    // Checked: in every figure, each centred bold title line, at an estimated 0.62 em per
    // character (DejaVu Sans Bold's average advance; an estimate, not a measurement, so a
    // 12 px margin is kept by the layout and not asked of the test), lies within the viewBox.
    let mut scene = Scene::from_toml_str(&example("ex33-center")).unwrap();
    scene.mesh.nx = 4;
    scene.mesh.ny = 4;
    let keys: Vec<_> =
        ["load[0].x=0,0.1,0.2", "foundation.modulus=0.05,0.1,0.2", "plate.thickness=0.018,0.02"]
            .iter()
            .map(|k| tensionless::sweep::parse_set(k).unwrap())
            .collect();
    let s = tensionless::sweep::run(&scene, &keys, &Default::default()).unwrap();
    let mut checked = 0;
    for (name, svg) in s.figures() {
        let (width, lines) = headings(&svg);
        for (x, t, size) in lines {
            let half = t.chars().count() as f64 * size * 0.62 / 2.0;
            assert!(
                x - half >= 0.0 && x + half <= width,
                "{name}: “{t}” spans {}…{} of 0…{width}",
                x - half,
                x + half
            );
            checked += 1;
        }
    }
    assert!(checked >= 10, "titles checked: {checked}");
}

#[test]
fn a_half_space_pressure_map_clips_the_corner_singularity_and_says_so() {
    // Goal: the corner singularity of a plate on a half-space must not set the colour scale
    // alone (issue 25: "the rest of the plate is one colour").
    // Input: the built-in ex32-uniform-g3 (uniform load, Kirchhoff plate on a half-space,
    // 13 × 13 vertices: the four corners carry the largest pressures).
    // Checked: the pressure map's colour bar is clipped (a `colour-clip` mark, "≥ LIMIT
    // (clipped; max MAX)") with MAX the true largest nodal pressure of the result (formatted
    // as the map formats it, 4 significant digits) and LIMIT at most half of it, so that the
    // rest of the plate gets at least twice the colour resolution; the smooth deflection map
    // is not clipped (its values have no outlying tail).
    let scene = Scene::from_toml_str(&example("ex32-uniform-g3")).unwrap();
    let r = run(&scene).unwrap();
    let files = output_files(&r).unwrap();
    let svg = file(&files, "map-pressure.svg");
    let max = r.grid.reaction.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let label = svg
        .lines()
        .find(|l| l.contains("(clipped; max "))
        .unwrap_or_else(|| panic!("the pressure scale is not marked as clipped"));
    let text = label.split('>').nth(1).and_then(|r| r.split('<').next()).unwrap();
    let want_max = tensionless::report::svg::format_number(max, 4);
    assert!(text.ends_with(&format!("max {want_max})")), "{text} (true max {max})");
    let limit: f64 = text.trim_start_matches("≥ ").split(' ').next().unwrap().parse().unwrap();
    assert!(limit <= 0.5 * max, "clipped at {limit} of {max}");
    // and the rest of the plate is not one colour: at most half of the vertices (on the
    // plate) lie in the scale's lowest tenth (the half-space's edge pressure covers more than
    // 5 % of them, so the 5–95 % clip alone left 84 of 100 interior cells in it)
    let g = &r.grid;
    let on: Vec<f64> =
        (0..g.len()).filter(|&k| g.vertex_on_plate(k % g.nx(), k / g.nx())).map(|k| g.reaction[k]).collect();
    let lo = on.iter().copied().fold(f64::INFINITY, f64::min);
    let low_tenth = on.iter().filter(|&&v| v < lo + 0.1 * (limit - lo)).count();
    assert!(
        2 * low_tenth <= on.len(),
        "{low_tenth} of {} vertices in the lowest tenth of [{lo}, {limit}]",
        on.len()
    );
    assert!(svg.contains("class=\"colour-clip\""));
    assert!(!file(&files, "map-w.svg").contains("clipped"), "w has no outlying tail");
}

/// The numbers of an SVG path's `d` as points.
fn path_points(d: &str) -> Vec<(f64, f64)> {
    let nums: Vec<f64> =
        d.split(|c: char| c.is_ascii_alphabetic() || c == ' ').filter_map(|t| t.parse().ok()).collect();
    nums.chunks(2).filter(|c| c.len() == 2).map(|c| (c[0], c[1])).collect()
}

/// The legend boxes `[x0, y0, x1, y1]` of an SVG (a `<rect … rx="3" fill="white"…>`) and the
/// bounding box of the data drawn in each clipped group (every point of its paths' `d` and its
/// circles' centres), cut to the bounding box of its clip path (what can be seen of it).
fn legends_and_data(svg: &str) -> (Vec<[f64; 4]>, Vec<[f64; 4]>) {
    let attr = |l: &str, a: &str| -> Option<f64> {
        l.split(&format!(" {a}=\"")).nth(1).and_then(|r| r.split('"').next()).and_then(|v| v.parse().ok())
    };
    let mut legends = Vec::new();
    let mut data = Vec::new();
    let mut group: Option<Vec<(f64, f64)>> = None;
    let mut clips: std::collections::HashMap<String, [f64; 4]> = Default::default();
    let mut clip = [f64::NEG_INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::INFINITY];
    for l in svg.lines() {
        if let Some(rest) = l.strip_prefix("<clipPath id=\"") {
            let id = rest.split('"').next().unwrap().to_string();
            let r = rest.split("<rect").nth(1).unwrap_or("");
            let b = match (attr(r, "x"), attr(r, "y"), attr(r, "width"), attr(r, "height")) {
                (Some(x), Some(y), Some(w), Some(h)) => [x, y, x + w, y + h],
                _ => {
                    let d = rest.split(" d=\"").nth(1).and_then(|r| r.split('"').next()).unwrap_or("");
                    let inf = f64::INFINITY;
                    path_points(d).iter().fold([inf, inf, -inf, -inf], |b, p| {
                        [b[0].min(p.0), b[1].min(p.1), b[2].max(p.0), b[3].max(p.1)]
                    })
                }
            };
            clips.insert(id, b);
        }
        if l.starts_with("<rect") && l.contains(r#"rx="3" fill="white""#) {
            let (x, y) = (attr(l, "x").unwrap(), attr(l, "y").unwrap());
            legends.push([x, y, x + attr(l, "width").unwrap(), y + attr(l, "height").unwrap()]);
        } else if let Some(rest) = l.strip_prefix("<g clip-path=\"url(#") {
            let id = rest.split(')').next().unwrap();
            clip = *clips.get(id).unwrap_or_else(|| panic!("no clipPath {id}"));
            group = Some(Vec::new());
        } else if l.starts_with("</g>") {
            if let Some(pts) = group.take().filter(|p| !p.is_empty()) {
                let f = |g: fn(f64, f64) -> f64, k: fn(&(f64, f64)) -> f64, init: f64| {
                    pts.iter().map(k).fold(init, g)
                };
                data.push([
                    f(f64::min, |p| p.0, f64::INFINITY).max(clip[0]),
                    f(f64::min, |p| p.1, f64::INFINITY).max(clip[1]),
                    f(f64::max, |p| p.0, f64::NEG_INFINITY).min(clip[2]),
                    f(f64::max, |p| p.1, f64::NEG_INFINITY).min(clip[3]),
                ]);
            }
        } else if let Some(pts) = group.as_mut() {
            if let Some(d) = l.split(" d=\"").nth(1).and_then(|r| r.split('"').next()) {
                pts.extend(path_points(d));
            }
            if let (Some(x), Some(y)) = (attr(l, "cx"), attr(l, "cy")) {
                pts.push((x, y));
            }
        }
    }
    (legends, data)
}

#[test]
fn legends_do_not_cover_the_plotted_data() {
    // Goal: a legend never hides data (issue 25: "legends cover data").
    // Input: every figure of ex33-center, raft-l and piled-raft (its combinations and
    // envelope overlays) and of a 2-point sweep of ex33-center.
    // Checked: in each figure, no legend box overlaps the bounding box of the data drawn in
    // any clipped group (profile curves and fills, markers, contact lines); the boxes are
    // compared exactly as written (an overlap of any positive area fails).
    let mut figures: Vec<(String, String)> = Vec::new();
    for name in ["ex33-center", "raft-l"] {
        figures.extend(files_of(&example(name)).into_iter().map(|(f, s)| (format!("{name}/{f}"), s)));
    }
    figures.extend(
        combined_files_of(&example("piled-raft")).into_iter().map(|(f, s)| (format!("piled-raft/{f}"), s)),
    );
    let mut scene = Scene::from_toml_str(&example("ex33-center")).unwrap();
    scene.mesh.nx = 6;
    scene.mesh.ny = 6;
    let keys = [tensionless::sweep::parse_set("foundation.modulus=0.05,0.1").unwrap()];
    let s = tensionless::sweep::run(&scene, &keys, &Default::default()).unwrap();
    figures.extend(s.figures().into_iter().map(|(f, s)| (format!("sweep/{f}"), s)));
    let mut checked = 0;
    for (name, svg) in figures.iter().filter(|f| f.0.ends_with(".svg")) {
        let (legends, data) = legends_and_data(svg);
        for l in &legends {
            for d in &data {
                let overlap = l[0] < d[2] && d[0] < l[2] && l[1] < d[3] && d[1] < l[3];
                assert!(!overlap, "{name}: legend {l:?} overlaps the data {d:?}");
                checked += 1;
            }
        }
    }
    assert!(checked > 20, "pairs checked: {checked}");
}

#[test]
fn field_csv_tables_name_their_units_before_the_unchanged_header() {
    // Goal: the CSV tables say in which units their numbers are (issue 25: "units are missing
    // on … the CSV headers"), without renaming the documented columns (docs/scenes.md).
    // Input: ex33-center at 4 × 4, with and without [units] length = "m", force = "kN".
    // Checked: with units, nodes.csv and profile-x-axis.csv open with `# units: ` naming
    // x [m], w [m], reaction [kN/m²], mx [kN·m/m] (and not `contact`, which has none); the
    // next line is the header written without units, byte for byte; without units there is
    // no comment line.
    let text = example("ex33-center").replace("nx = 20\nny = 20", "nx = 4\nny = 4");
    let bare = files_of(&text);
    let with = files_of(&(text.clone() + "\n[units]\nlength = \"m\"\nforce = \"kN\"\n"));
    for name in ["nodes.csv", "profile-x-axis.csv"] {
        let (b, w) = (file(&bare, name), file(&with, name));
        let first = w.lines().next().unwrap();
        assert!(first.starts_with("# units: "), "{name}: {first}");
        for label in ["x [m]", "w [m]", "reaction [kN/m²]", "mx [kN·m/m]"] {
            assert!(first.contains(label), "{name}: no {label} in {first}");
        }
        assert!(!first.contains("contact ["), "{name}: {first}");
        assert_eq!(w.lines().nth(1), b.lines().next(), "{name}: the header is unchanged");
        assert!(!b.starts_with('#'), "{name}: no units line without [units]");
    }
}

#[test]
fn report_tables_print_numbers_without_e_notation_or_breakable_exponents() {
    // Goal: numbers a designer reads print as 0.0123 or 1.5×10⁻⁵, never `1.5e-2`, and an
    // exponent cannot be broken onto the next line (issue 25).
    // Input: piled-raft's combined report.html and ex33-center's (4 × 4).
    // Checked: no table cell holds a number in e-notation (a digit, `e`, an optional sign and
    // a digit); no cell holds a space or a line-break opportunity inside `×10ⁿ` (the factor is
    // written `×10` followed directly by superscript digits); and the typical summary values
    // (of magnitude 10⁻³…10⁵) print in fixed notation.
    let ex33 = example("ex33-center").replace("nx = 20\nny = 20", "nx = 4\nny = 4");
    let pages = [
        file(&combined_files_of(&example("piled-raft")), "report.html").to_string(),
        file(&files_of(&ex33), "report.html").to_string(),
    ];
    for html in &pages {
        // every `<td …>…</td>` (number cells carry class="n")
        let cells: Vec<&str> = html
            .split("<td")
            .skip(1)
            .map(|c| c.split_once('>').unwrap().1.split("</td>").next().unwrap())
            .collect();
        assert!(cells.len() > 20, "cells: {}", cells.len());
        for c in &cells {
            let b = c.as_bytes();
            let e_notation = (1..b.len().saturating_sub(1)).any(|i| {
                b[i] == b'e'
                    && b[i - 1].is_ascii_digit()
                    && (b[i + 1].is_ascii_digit()
                        || (matches!(b[i + 1], b'-' | b'+') && b.get(i + 2).is_some_and(u8::is_ascii_digit)))
            });
            assert!(!e_notation, "e-notation in a table cell: {c}");
            assert!(
                !c.contains("× 10") && !c.contains("×10 ") && !c.contains("10^"),
                "breakable exponent: {c}"
            );
        }
    }
    // the total load of ex33-center is 1 (its point load): fixed notation
    assert!(pages[1].contains("total load</td><td class=\"n\">1</td>"), "total load 1");
}
