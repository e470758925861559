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
    let bad = sweep(&scene, &[parse_set("load[3].x=0.1").unwrap()], &SweepOptions::default()).unwrap();
    assert!(bad.points[0].outcome.as_ref().unwrap_err().contains("load"));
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
