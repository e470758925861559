//! The engineer's workflow at the command line (issue 12): built-in scene names for `run`,
//! `example --list`, load combinations, `sweep`, the golden check's hint outside the
//! repository, and `--out` over an earlier run.

use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_tensionless"))
}

fn scratch(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("tensionless-workflow-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

// Goal: `run ex31` solves the built-in scene as `study ex31` reads it; `example --list` lists.
#[test]
fn run_accepts_a_built_in_name_and_example_list_lists() {
    let out = bin().args(["run", "ex31"]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stdout).contains("Paper 3.1"));
    let list = bin().args(["example", "--list"]).output().unwrap();
    assert!(list.status.success(), "{}", String::from_utf8_lossy(&list.stderr));
    let plain = bin().arg("example").output().unwrap();
    assert_eq!(list.stdout, plain.stdout);
    assert!(String::from_utf8_lossy(&list.stdout).contains("ex33-center"));
}

// Goal: a scene with cases prints each combination and the envelope; `--combination` picks
// one; an unknown name is refused (exit 2) naming it; --out writes the combined files.
#[test]
fn run_solves_combinations_and_writes_the_envelope() {
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/cases/two_cases.toml");
    let dir = scratch("combos");
    let out = bin().args(["run", scene, "--out"]).arg(&dir).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("== combination ULS") && text.contains("== envelope over 2"), "{text}");
    for f in [
        "result.json",
        "result.vtk",
        "ULS-contact.svg",
        "offset-only-nodes.csv",
        "ULS-profile-x-axis.csv",
        "envelope-profile-x-axis-w.svg",
    ] {
        assert!(dir.join(f).is_file(), "missing {f}");
    }
    let vtk = std::fs::read_to_string(dir.join("result.vtk")).unwrap();
    assert!(vtk.contains("SCALARS w_ULS double") && vtk.contains("SCALARS max_w_combination double"));
    let json = bin().args(["run", scene, "--json", "--combination", "offset-only"]).output().unwrap();
    let v: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    assert_eq!(v["combinations"].as_array().unwrap().len(), 1);
    assert_eq!(v["envelope"]["combinations"][0], "offset-only");
    let bad = bin().args(["run", scene, "--combination", "SLS"]).output().unwrap();
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("SLS"));
    std::fs::remove_dir_all(&dir).unwrap();
}

// Goal: the sweep command writes the table and the overlay plots.
#[test]
fn sweep_command_writes_the_table_and_overlays() {
    let dir = scratch("sweep");
    let out = bin()
        .args(["sweep", "ex33-center", "--set", "foundation.modulus=0.01,0.082944,1", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for f in ["sweep.csv", "sweep.md", "overlay-x-axis-w.svg", "contact-boundaries.svg"] {
        assert!(dir.join(f).is_file(), "missing {f}");
    }
    let csv = std::fs::read_to_string(dir.join("sweep.csv")).unwrap();
    assert_eq!(csv.lines().count(), 4);
    std::fs::remove_dir_all(&dir).unwrap();
}

// Goal: `golden --check` where there is no golden directory says so and hints at --dir.
#[test]
fn golden_check_outside_the_repository_hints_at_dir() {
    let dir = scratch("nogolden");
    std::fs::create_dir_all(&dir).unwrap();
    let out = bin().args(["golden", "--check"]).current_dir(&dir).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("--dir"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

// Goal: `--vtk-z-up` flips the displacement vector of result.vtk.
#[test]
fn vtk_z_up_flips_the_displacement() {
    let (a, b) = (scratch("down"), scratch("up"));
    assert!(bin().args(["run", "ex31", "--out"]).arg(&a).output().unwrap().status.success());
    assert!(bin().args(["run", "ex31", "--vtk-z-up", "--out"]).arg(&b).output().unwrap().status.success());
    let vec = |d: &std::path::Path| -> Vec<String> {
        let t = std::fs::read_to_string(d.join("result.vtk")).unwrap();
        t.lines().skip_while(|l| !l.starts_with("VECTORS")).skip(1).take(3).map(String::from).collect()
    };
    let (down, up) = (vec(&a), vec(&b));
    for (d, u) in down.iter().zip(&up) {
        let z = |s: &str| s.rsplit(' ').next().unwrap().parse::<f64>().unwrap();
        assert_eq!(z(u), -z(d));
    }
    std::fs::remove_dir_all(&a).unwrap();
    std::fs::remove_dir_all(&b).unwrap();
}
