//! `report.html` and the colour maps (issue 12, items 4 and 5): for every built-in scene the
//! outputs of `--out` include `report.html` and the maps, every figure is well-formed, the page
//! is well-formed, holds every figure of the run inline and needs nothing from elsewhere; a run
//! without a foundation draws deflection and moment maps and no contact map; `[units]` label
//! the axes, colour bars, tables and summary lines.

use tensionless::report::html::{check_html_well_formed, check_offline, figure_id};
use tensionless::report::svg::check_well_formed;
use tensionless::report::write::output_files;
use tensionless::run::run;
use tensionless::scene::{examples, Scene};

fn files_of(scene: &Scene) -> Vec<(String, String)> {
    output_files(&run(scene).unwrap()).unwrap()
}

fn check_files(name: &str, files: &[(String, String)]) {
    let html =
        &files.iter().find(|f| f.0 == "report.html").unwrap_or_else(|| panic!("{name}: no report.html")).1;
    check_html_well_formed(html).unwrap_or_else(|e| panic!("{name}: report.html: {e}"));
    check_offline(html).unwrap_or_else(|e| panic!("{name}: report.html: {e}"));
    for (file, svg) in files.iter().filter(|f| f.0.ends_with(".svg")) {
        check_well_formed(svg).unwrap_or_else(|e| panic!("{name}: {file}: {e}"));
        assert!(html.contains(&format!("id=\"{}\"", figure_id(file))), "{name}: {file} not in report.html");
    }
    for section in ["Scene and model", "Solve and certificate", "Summary"] {
        assert!(html.contains(&format!("<h2>{section}</h2>")), "{name}: no {section}");
    }
    // the document's parts (each printed from a new page)
    for part in ["Input", "Results", "Figures"] {
        assert!(html.contains(&format!("\">{part}</h2>")), "{name}: no part {part}");
    }
    for map in ["map-w.svg", "map-mx.svg", "map-my.svg", "map-m1.svg", "map-m2.svg"] {
        assert!(files.iter().any(|f| f.0 == map), "{name}: no {map}");
    }
}

#[test]
fn every_built_in_scene_has_a_well_formed_report_and_maps() {
    for (name, _) in examples::list() {
        let scene = Scene::from_toml_str(examples::get(name).unwrap()).unwrap();
        // a scene with load cases: its first combination as the plain scene it is solved as
        // (the combined report is tests/interface/combinations.rs's)
        let scene = match scene.effective_combinations().first() {
            Some(c) => scene.combination_scene(c),
            None => scene,
        };
        let files = files_of(&scene);
        check_files(name, &files);
        let has = |f: &str| files.iter().any(|x| x.0 == f);
        assert!(has("contact.svg") && has("map-pressure.svg"), "{name}: a foundation, so a contact map");
        let html = &files.iter().find(|f| f.0 == "report.html").unwrap().1;
        if !scene.probes.is_empty() {
            assert!(html.contains("<h2>Probes</h2>"), "{name}");
        }
    }
}

#[test]
fn a_run_without_foundation_draws_deflection_and_moment_maps() {
    let text = examples::get("ex33-center").unwrap().replace(
        "[foundation]\nmodel = \"winkler\"\nmodulus = 0.082944\ncontact = \"tensionless\"",
        "[foundation]\nmodel = \"none\"\n\n[[support]]\nedge = \"x-\"\nkind = \"clamped\"\n\n[[support]]\nedge = \"x+\"\nkind = \"simple\"",
    );
    let scene = Scene::from_toml_str(&text).unwrap();
    let files = files_of(&scene);
    check_files("no foundation", &files);
    assert!(!files.iter().any(|f| f.0 == "contact.svg" || f.0 == "map-pressure.svg"));
    let w = &files.iter().find(|f| f.0 == "map-w.svg").unwrap().1;
    // the supports are drawn and named in the legend; no contact boundary without a foundation
    assert!(w.contains("simple support") && w.contains("clamped support"));
    assert!(!w.contains("contact boundary"));
}

#[test]
fn units_label_axes_colour_bars_tables_and_summary() {
    let base = examples::get("ex33-center").unwrap();
    let with_patch = format!(
        "{base}\n[[load]]\nkind = \"patch\"\nx = [0.1, 0.3]\ny = [-0.1, 0.1]\npressure = 2.0\n\n[units]\nlength = \"m\"\nforce = \"kN\"\n"
    );
    let scene = Scene::from_toml_str(&with_patch).unwrap();
    assert_eq!(scene.units, tensionless::scene::Units::new("m", "kN"));
    // the scene writer keeps the table
    assert_eq!(Scene::from_toml_str(&scene.to_toml_string()).unwrap(), scene);
    let r = run(&scene).unwrap();
    let files = output_files(&r).unwrap();
    let get = |f: &str| &files.iter().find(|x| x.0 == f).unwrap().1;
    assert!(get("map-w.svg").contains("w [m]") && get("map-w.svg").contains("x [m]"));
    assert!(get("map-pressure.svg").contains("pressure [kN/m²]"));
    assert!(get("map-mx.svg").contains("mx [kN·m/m]"));
    assert!(get("map-w.svg").contains("patch load"), "the patch is drawn and named");
    assert!(get("contact.svg").contains("y [m]") && get("contact.svg").contains(" m²"));
    assert!(get("profile-x-axis.svg").contains("[m]"));
    let html = get("report.html");
    assert!(html.contains("w [m]") && html.contains("contact area [m²]") && html.contains("total load [kN]"));
    let text = tensionless::report::text::summary(&r);
    assert!(text.contains("of load 1.000000e0 kN") || text.contains(" kN"), "{text}");
    assert!(text.contains(" m²"), "{text}");
    let json = tensionless::report::json::to_json(&r);
    assert_eq!(json["units"]["force"], "kN");
    // without the table: no unit anywhere, no `units` key
    let plain = run(&Scene::from_toml_str(base).unwrap()).unwrap();
    let plain_files = output_files(&plain).unwrap();
    let w = &plain_files.iter().find(|x| x.0 == "map-w.svg").unwrap().1;
    assert!(!w.contains("[m]"));
    assert!(tensionless::report::json::to_json(&plain).get("units").is_none());
    // a bad unit is a typed error naming the key and line
    let bad = format!("{base}\n[units]\nlength = 3\n");
    let e = Scene::from_toml_str(&bad).unwrap_err();
    assert_eq!(e.key, "units.length");
    assert!(e.line.is_some());
}

#[test]
fn a_scene_with_combinations_has_one_report_with_the_envelope() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/cases/two_cases.toml");
    let scene = Scene::from_file(path).unwrap();
    let combined = tensionless::combinations::run_all(&scene, &Default::default(), None).unwrap();
    let files = combined.output_files().unwrap();
    assert_eq!(
        files.iter().filter(|f| f.0.ends_with("report.html")).count(),
        1,
        "one page, not one per combination"
    );
    let html = &files.iter().find(|f| f.0 == "report.html").unwrap().1;
    check_html_well_formed(html).unwrap();
    check_offline(html).unwrap();
    assert!(html.contains("<h2>Envelope over the plate</h2>") && html.contains("governing combination"));
    for name in combined.names() {
        assert!(html.contains(&format!("<h2>{name}: Summary</h2>")), "{name}");
        assert!(files.iter().any(|f| f.0 == format!("{name}-map-w.svg")), "{name}: no map");
    }
    for (file, svg) in files.iter().filter(|f| f.0.ends_with(".svg")) {
        check_well_formed(svg).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert!(html.contains(&format!("id=\"{}\"", figure_id(file))), "{file} not in report.html");
    }
}

#[test]
fn run_estimate_error_writes_the_estimate_into_json_summary_and_report() {
    let dir = std::env::temp_dir().join(format!("tensionless-report-html-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let bin = env!("CARGO_BIN_EXE_tensionless");
    let out = std::process::Command::new(bin)
        .args(["run", "ex33-center", "--estimate-error", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("error     estimate from the meshes 20 × 20, 10 × 10"), "{text}");
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(html.contains("Discretization error estimate"));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("result.json")).unwrap()).unwrap();
    assert_eq!(json["error_estimate"]["meshes"][1][0], 10);
    // three levels: 20 × 20, 10 × 10 and 5 × 5
    let three = std::process::Command::new(bin)
        .args(["run", "ex33-center", "--estimate-error", "3", "--json"])
        .output()
        .unwrap();
    assert!(three.status.success(), "{}", String::from_utf8_lossy(&three.stderr));
    let v: serde_json::Value = serde_json::from_slice(&three.stdout).unwrap();
    assert_eq!(v["error_estimate"]["meshes"].as_array().unwrap().len(), 3);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Issue 25 ("`--estimate-error` refuse[s] scenes with cases"): each combination gets its own
/// estimate, from its own plain scene (all of them, or the one chosen with `--combination`),
/// in the JSON, the text summary and report.html; a mesh that cannot be halved is refused
/// before any solve. (Before: every scene with cases was refused as unsupported.)
#[test]
fn run_estimate_error_on_a_scene_with_cases_estimates_each_combination() {
    let dir = std::env::temp_dir().join(format!("tensionless-estimate-cases-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let scene = |nx: usize| {
        format!(
            "schema = 1\ntitle = \"cases\"\n[plate]\ntheory = \"mindlin\"\nlx = 1.0\nly = 1.0\n\
             thickness = 0.018\nyoung = 10.0\npoisson = 0.25\n[mesh]\nnx = {nx}\nny = {nx}\n\
             [foundation]\nmodel = \"winkler\"\nmodulus = 0.082944\ncontact = \"tensionless\"\n\
             [[case]]\nname = \"dead\"\n[[case.load]]\nkind = \"uniform\"\npressure = 1.0\n\
             [[case]]\nname = \"live\"\n[[case.load]]\nkind = \"patch\"\nx = [0.0, 0.5]\n\
             y = [-0.5, 0.5]\npressure = 2.0\n\
             [[combination]]\nname = \"SLS\"\nfactors = {{ dead = 1.0, live = 1.0 }}\n\
             [[combination]]\nname = \"ULS\"\nfactors = {{ dead = 1.35, live = 1.5 }}\n\
             [[probe]]\nname = \"corner\"\nx = -0.5\ny = 0.5\n"
        )
    };
    let file = dir.join("cases.toml");
    std::fs::write(&file, scene(8)).unwrap();
    let bin = env!("CARGO_BIN_EXE_tensionless");
    let run =
        |args: &[&str]| std::process::Command::new(bin).arg("run").arg(&file).args(args).output().unwrap();
    let out = run(&["--estimate-error", "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let combinations = v["combinations"].as_array().unwrap();
    assert_eq!(combinations.len(), 2);
    for c in combinations {
        let e = &c["result"]["error_estimate"];
        assert_eq!(e["meshes"][1][0], 4, "{}", c["name"]);
        let q = e["quantities"].as_array().unwrap();
        assert!(q.iter().any(|q| q["name"] == "probe.corner.w" && q["status"].is_string()), "{e}");
    }
    // the two combinations differ, so do their estimates: each from its own scene
    let corner = |c: &serde_json::Value| {
        c["result"]["error_estimate"]["quantities"]
            .as_array()
            .unwrap()
            .iter()
            .find(|q| q["name"] == "probe.corner.w")
            .unwrap()["values"]
            .clone()
    };
    assert_ne!(corner(&combinations[0]), corner(&combinations[1]));
    // one combination, its summary says the estimate
    let out = run(&["--estimate-error", "--combination", "ULS"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(text.matches("error     estimate from the meshes 8 × 8, 4 × 4").count(), 1, "{text}");
    assert!(text.contains("== combination ULS") && !text.contains("== combination SLS"), "{text}");
    // report.html has each combination's estimate
    let out_dir = dir.join("out");
    let out = run(&["--estimate-error", "--out", out_dir.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let html = std::fs::read_to_string(out_dir.join("report.html")).unwrap();
    assert_eq!(html.matches("Discretization error estimate").count(), 2);
    // 3 levels on nx = 10: refused before any work, naming the flag and the value
    std::fs::write(&file, scene(10)).unwrap();
    let out = run(&["--estimate-error", "3"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--estimate-error") && err.contains("multiple of 4"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Issue 25 ("figures that mislead"): in a report of combinations every embedded figure
/// defined its clip paths under the same ids, so a browser clipped later figures by an earlier
/// one's rectangle. Every `id` of the page must be defined once, and every `url(#…)` reference
/// must name an id that is defined.
#[test]
fn ids_are_unique_across_the_figures_of_a_combined_report() {
    let scene = Scene::from_toml_str(examples::get("piled-raft").unwrap()).unwrap();
    let combined =
        tensionless::combinations::run_all(&scene, &tensionless::run::Options::default(), None).unwrap();
    let files = combined.output_files().unwrap();
    let html = &files.iter().find(|f| f.0 == "report.html").expect("report.html").1;
    let values = |key: &str, close: char| -> Vec<String> {
        html.match_indices(key)
            .filter_map(|(at, _)| {
                let tail = &html[at + key.len()..];
                tail.find(close).map(|end| tail[..end].to_string())
            })
            .collect()
    };
    let ids = values(" id=\"", '"');
    let mut seen = std::collections::HashSet::new();
    let repeated: Vec<&String> = ids.iter().filter(|v| !seen.insert(v.as_str())).collect();
    assert!(ids.len() > 20, "the report embeds figures with clip paths: {} ids", ids.len());
    assert!(repeated.is_empty(), "ids defined more than once: {repeated:?}");
    for r in values("url(#", ')') {
        assert!(seen.contains(r.as_str()), "url(#{r}) names no element of the page");
    }
}
