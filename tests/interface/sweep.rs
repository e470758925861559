//! `tensionless sweep` (src/sweep/): points of the cartesian product of `--set` value lists,
//! each a complete certified run; the table, the overlays and the scalar-vs-key figures.

use tensionless::run::run;
use tensionless::scene::{examples, Scene};
use tensionless::sweep::{parse_set, product, run as sweep, SweepOptions};

fn ex33() -> Scene {
    Scene::from_toml_str(examples::get("ex33-center").unwrap()).unwrap()
}

// Goal: the command, `sweep ex33-center --set foundation.modulus=0.01,0.082944,1`:
// the row for 0.082944 (the scene's own modulus) equals the plain run, and the table and the
// overlay plots are written. Scene: ex33-center (20 × 20). Tolerance: exact — the point's scene
// goes through TOML and back, which round-trips every f64 (shortest round-trip formatting), so
// it is the same scene, solved by the same code.
#[test]
fn sweep_row_at_the_scene_value_equals_the_plain_run() {
    let scene = ex33();
    let keys = vec![parse_set("foundation.modulus=0.01,0.082944,1").unwrap()];
    let s = sweep(&scene, &keys, &SweepOptions { threads: 2, ..Default::default() }).unwrap();
    assert_eq!(s.points.len(), 3);
    let plain = run(&scene).unwrap();
    let point = s.points[1].outcome.as_ref().unwrap();
    assert_eq!(s.points[1].values, [0.082944]);
    assert_eq!(point.grid.w, plain.grid.w);
    assert_eq!(point.summary.contact_area, plain.summary.contact_area);
    assert_eq!(point.probes["centre"].w, plain.probes["centre"].w);
    // the CSV row carries the plain run's numbers
    let csv = s.csv();
    let row: Vec<&str> = csv.lines().nth(2).unwrap().split(',').collect();
    assert_eq!(row[0], "0.082944");
    assert_eq!(row[1].parse::<f64>().unwrap(), plain.summary.contact_fraction);
    assert_eq!(row[3].parse::<f64>().unwrap(), plain.summary.max_deflection);
    assert_eq!(row.last().unwrap(), &"", "a certified point has no error");
    // a softer foundation has a larger contact zone (paper §3.3: contact grows as k falls)
    let frac = |i: usize| s.points[i].outcome.as_ref().unwrap().summary.contact_fraction;
    assert!(frac(0) > frac(1) && frac(1) > frac(2));
    // files: table, an overlay per profile and field, a scalar-vs-key plot per scalar
    let files = s.output_files();
    let names: Vec<&str> = files.iter().map(|f| f.0.as_str()).collect();
    for want in [
        "sweep.csv",
        "sweep.md",
        "overlay-x-axis-w.svg",
        "overlay-x-axis-reaction.svg",
        "foundation.modulus-vs-contact_fraction.svg",
    ] {
        assert!(names.contains(&want), "missing {want} in {names:?}");
    }
    for (name, svg) in files.iter().filter(|f| f.0.ends_with(".svg")) {
        assert!(svg.contains("<svg") && svg.trim_end().ends_with("</svg>"), "{name} is not a complete SVG");
    }
    let overlay = &files.iter().find(|f| f.0 == "overlay-x-axis-w.svg").unwrap().1;
    assert!(overlay.contains("foundation.modulus=0.082944"), "the overlay's legend names each point");
}

// Goal: a failed point is a row with its error, not an abort; the other points are solved.
// Scene: ex33-center at 4 × 4 with modulus −1 (refused by validation) and 0.082944.
#[test]
fn a_failed_point_is_a_row_with_its_error() {
    let mut scene = ex33();
    scene.mesh.nx = 4;
    scene.mesh.ny = 4;
    let keys = vec![parse_set("foundation.modulus=-1,0.082944").unwrap()];
    let s = sweep(&scene, &keys, &SweepOptions::default()).unwrap();
    let err = s.points[0].outcome.as_ref().unwrap_err();
    assert!(err.contains("foundation.modulus"), "{err}");
    assert!(s.points[1].outcome.is_ok());
    let csv = s.csv();
    assert!(csv.lines().nth(1).unwrap().contains("foundation.modulus"), "{csv}");
    // an integer key takes integral values only; a key the scene does not have is named
    let bad = sweep(&scene, &[parse_set("mesh.nx=4.5").unwrap()], &SweepOptions::default()).unwrap();
    assert!(bad.points[0].outcome.as_ref().unwrap_err().contains("integer"));
    // (a key the scene does not have refuses the sweep: `a_key_the_scene_cannot_hold_…`)
    let bad = sweep(&scene, &[parse_set("load[3].x=0.1").unwrap()], &SweepOptions::default()).unwrap_err();
    assert!(bad.to_string().contains("load"), "{bad}");
}

// Goal: a key the scene cannot hold fails at every point, so the sweep is refused before any
// point is solved, with a scene error naming the key (issue 25: "`sweep` with an unknown key
// exits 0"). Input: ex33-center with `foundation.modlus` (a misspelling), `foo.bar` (no
// such table), `load[3].x` (no such element). Checked: the library returns Error::Scene naming
// `--set` and the key; the CLI exits 2 (a scene error) and prints the key on stderr.
#[test]
fn a_key_the_scene_cannot_hold_refuses_the_sweep() {
    let scene = ex33();
    for key in ["foundation.modlus", "foo.bar", "load[3].x"] {
        let e = sweep(&scene, &[parse_set(&format!("{key}=1")).unwrap()], &SweepOptions::default())
            .expect_err(key);
        match e {
            tensionless::Error::Scene(e) => assert_eq!((e.key.as_str(), e.value.as_str()), ("--set", key)),
            e => panic!("{key}: not a scene error: {e}"),
        }
    }
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_tensionless"))
        .args(["sweep", "ex33-center", "--set", "foundation.modlus=1"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2), "{}", String::from_utf8_lossy(&out.stdout));
    assert!(String::from_utf8_lossy(&out.stderr).contains("foundation.modlus"));
}

// Goal: an error of a swept variant names the user's file, not the regenerated TOML (issue 25).
// Input: ex33-center's own text as the source; swept plate.lx = 0.5 (then the probe "corner"
// at x = 0.5 lies outside the plate) and foundation.modulus = −1 (refused).
// Checked: the probe's error names the line of `x = 0.5` in the user's text (found by search,
// not hard-coded); the swept key's error names no line and gives the --set value.
#[test]
fn errors_of_a_swept_scene_name_the_users_lines_and_the_set_argument() {
    let text = examples::get("ex33-center").unwrap();
    let mut scene = Scene::from_toml_str(text).unwrap();
    scene.mesh.nx = 4;
    scene.mesh.ny = 4;
    let options = SweepOptions { source: Some(text.to_string()), ..Default::default() };
    let s = sweep(&scene, &[parse_set("plate.lx=0.5").unwrap()], &options).unwrap();
    let err = s.points[0].outcome.as_ref().unwrap_err();
    let corner = text.find("name = \"corner\"").unwrap();
    let line =
        text[..corner].lines().count() + 1 + text[corner..].lines().position(|l| l == "x = 0.5").unwrap();
    assert!(err.starts_with(&format!("line {line}: probe[1].x")), "want line {line}: {err}");
    let s = sweep(&scene, &[parse_set("foundation.modulus=-1").unwrap()], &options).unwrap();
    let err = s.points[0].outcome.as_ref().unwrap_err();
    assert!(!err.starts_with("line"), "{err}");
    assert!(err.contains("--set foundation.modulus=-1"), "{err}");
}

// Goal: a scene with [[case]]s is swept combination by combination (issue 25: "`sweep` refuses
// scenes with cases"). Input: piled-raft (combinations SLS and wind) with foundation.modulus
// at its own value and twice it. Checked: 2 × 2 rows, a `combination` column naming SLS,
// wind in file order; the row at the scene's own value equals that combination's plain run
// exactly (the variant goes through TOML and back, which round-trips every f64).
#[test]
fn a_scene_with_cases_is_swept_one_row_per_point_and_combination() {
    let scene = Scene::from_toml_str(examples::get("piled-raft").unwrap()).unwrap();
    let k = scene.foundation.modulus;
    let set = format!(
        "foundation.modulus={},{}",
        tensionless::scene::fmt_value(k),
        tensionless::scene::fmt_value(2.0 * k)
    );
    let s = sweep(&scene, &[parse_set(&set).unwrap()], &SweepOptions { threads: 2, ..Default::default() })
        .unwrap();
    let names: Vec<Option<&str>> = s.points.iter().map(|p| p.combination.as_deref()).collect();
    assert_eq!(names, [Some("SLS"), Some("wind"), Some("SLS"), Some("wind")]);
    assert_eq!(s.header()[1], "combination");
    assert_eq!(s.rows()[1][1], "wind");
    let wind = scene.effective_combinations().into_iter().find(|c| c.name == "wind").unwrap();
    let plain = run(&scene.combination_scene(&wind)).unwrap();
    let point = s.points[1].outcome.as_ref().unwrap();
    assert_eq!(point.grid.w, plain.grid.w);
}

// Goal: the sweep's tables carry the scene's units (issue 25: "units are missing on … the
// sweep tables"). Input: ex33-center at 4 × 4 with [units] length = "m", force = "kN".
// Checked: sweep.md's header names max_w [m], max_reaction [kN/m²], max_abs_mx [kN·m/m],
// plate.thickness [m]; sweep.csv opens with a `# units:` line naming the same, and after it
// the header is the documented one (the same as without units).
#[test]
fn the_sweep_tables_carry_the_scene_units() {
    let text = examples::get("ex33-center").unwrap().replace("nx = 20\nny = 20", "nx = 4\nny = 4");
    let plain = Scene::from_toml_str(&text).unwrap();
    let with = Scene::from_toml_str(&(text + "\n[units]\nlength = \"m\"\nforce = \"kN\"\n")).unwrap();
    let keys = [parse_set("plate.thickness=0.018").unwrap()];
    let s = sweep(&with, &keys, &SweepOptions::default()).unwrap();
    let md = s.markdown();
    for label in
        ["plate.thickness [m]", "max_w [m]", "max_reaction [kN/m²]", "max_abs_mx [kN·m/m]", "seconds [s]"]
    {
        assert!(md.contains(label), "sweep.md: no {label}\n{md}");
    }
    let csv = s.csv();
    let first = csv.lines().next().unwrap();
    assert!(first.starts_with("# units: ") && first.contains("max_w [m]"), "{first}");
    let bare = sweep(&plain, &keys, &SweepOptions::default()).unwrap().csv();
    assert_eq!(csv.lines().nth(1), bare.lines().next(), "the header is unchanged");
}

// Goal: value lists and ranges parse as documented; the product has the last key fastest.
// Tolerance: exact (the range's end is STOP itself; interior values are one multiply-add).
#[test]
fn set_lists_ranges_and_the_cartesian_product() {
    assert_eq!(parse_set("a.b=0:1:5").unwrap().values, [0.0, 0.25, 0.5, 0.75, 1.0]);
    assert_eq!(parse_set("load[0].x=0.1,0.2").unwrap().values, [0.1, 0.2]);
    for bad in ["nokey", "=1", "a=", "a=1:2", "a=1:2:1", "a=x", "a=inf"] {
        assert!(parse_set(bad).is_err(), "{bad} should be refused");
    }
    let keys = [parse_set("a=1,2").unwrap(), parse_set("b=3,4,5").unwrap()];
    let p = product(&keys);
    assert_eq!(p.len(), 6);
    assert_eq!(p[0], [1.0, 3.0]);
    assert_eq!(p[1], [1.0, 4.0]);
    assert_eq!(p[5], [2.0, 5.0]);
}
