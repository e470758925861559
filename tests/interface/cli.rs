//! The command-line interface as a user meets it: the README's main command, the result JSON
//! shape of SCENES.md, examples, check, lcp, and errors (non-zero exit, no output files).

use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_tensionless"))
}

#[test]
fn run_default_scene_prints_a_summary() {
    let out = bin().arg("run").output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let s = String::from_utf8(out.stdout).unwrap();
    assert!(s.contains("formulation") && s.contains("contact") && s.contains("certified"), "{s}");
}

#[test]
fn run_json_has_the_result_shape() {
    let dir = std::env::temp_dir().join(format!("tensionless-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scene = dir.join("s.toml");
    let text = String::from_utf8(bin().args(["example", "ex33-xp50"]).output().unwrap().stdout).unwrap();
    std::fs::write(&scene, text).unwrap();
    let out = bin().arg("run").arg("--json").arg(&scene).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // one JSON document and one newline, as result.json is written (not two: a reader that
    // splits documents on blank lines would see an empty one)
    assert!(
        out.stdout.ends_with(b"}\n"),
        "the output ends {:?}",
        &out.stdout[out.stdout.len().saturating_sub(3)..]
    );
    for key in ["schema", "title", "model", "solve", "summary", "probes", "profiles"] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    for key in [
        "theory",
        "foundation",
        "contact",
        "symmetry",
        "elements",
        "nodes",
        "dofs",
        "contact_nodes",
        "effects",
    ] {
        assert!(v["model"].get(key).is_some(), "missing model.{key}");
    }
    for key in ["formulation", "lcp", "lcp_order", "pivots", "certificate", "seconds"] {
        assert!(v["solve"].get(key).is_some(), "missing solve.{key}");
    }
    for key in ["complementarity", "min_w", "min_z", "equilibrium"] {
        assert!(v["solve"]["certificate"].get(key).is_some(), "missing certificate.{key}");
    }
    for key in [
        "max_deflection",
        "min_deflection",
        "max_reaction",
        "total_load",
        "total_reaction",
        "contact_area",
        "contact_fraction",
        "contact_boundary",
    ] {
        assert!(v["summary"].get(key).is_some(), "missing summary.{key}");
    }
    let centre = &v["probes"]["centre"];
    for key in ["x", "y", "w", "reaction", "gap", "in_contact", "mx", "my", "mxy", "qx", "qy"] {
        assert!(centre.get(key).is_some(), "missing probe.{key}");
    }
    assert_eq!(v["model"]["symmetry"], "y");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn ill_posed_scene_fails_without_output_files() {
    let dir = std::env::temp_dir().join(format!("tensionless-cli-bad-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let scene = dir.join("uplift.toml");
    let text = String::from_utf8(bin().args(["example", "ex33-center"]).output().unwrap().stdout).unwrap();
    std::fs::write(&scene, text.replace("force = 1.0", "force = -1.0")).unwrap();
    let out_dir = dir.join("out");
    let out = bin().arg("run").arg(&scene).arg("--out").arg(&out_dir).output().unwrap();
    assert_eq!(out.status.code(), Some(3), "ill-posed: exit 3");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("uplift"), "{err}");
    assert!(!out_dir.exists(), "no output directory on failure");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn check_and_example_and_lcp() {
    let out = bin().args(["example"]).output().unwrap();
    assert!(String::from_utf8_lossy(&out.stdout).contains("ex31"));
    let out = bin().args(["example", "nope"]).output().unwrap();
    assert!(!out.status.success());
    let out = bin()
        .args(["lcp", "--json", concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/siconos/lcp_deudeu.dat")])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["status"], "solved");
    let out = bin().args(["check", "/nonexistent.toml"]).output().unwrap();
    assert!(!out.status.success());
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("tensionless-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn example(name: &str) -> String {
    String::from_utf8(bin().args(["example", name]).output().unwrap().stdout).unwrap()
}

fn data(rel: &str) -> String {
    format!("{}/tests/data/{rel}", env!("CARGO_MANIFEST_DIR"))
}

/// The exit codes of README.md ("Exit codes"), one command per code.
#[test]
fn exit_codes_distinguish_the_kinds_of_failure() {
    let dir = scratch("codes");
    let code = |args: &[&str]| bin().args(args).output().unwrap().status.code();
    let write = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p.to_string_lossy().into_owned()
    };
    // 0: success
    assert_eq!(code(&["lcp", &data("siconos/lcp_deudeu.dat")]), Some(0));
    // 1: I/O
    assert_eq!(code(&["check", "/nonexistent/scene.toml"]), Some(1));
    assert_eq!(code(&["lcp", "/nonexistent/problem.dat"]), Some(1));
    // 2: invalid scene, LCP file or command line
    let bad = write("bad.toml", &example("ex33-center").replace("nx = ", "nx = 0 #"));
    assert_eq!(code(&["check", &bad]), Some(2));
    assert_eq!(code(&["run", &bad]), Some(2));
    assert_eq!(code(&["frobnicate"]), Some(2));
    assert_eq!(code(&["lcp", "--solver", "simplex", &data("siconos/lcp_deudeu.dat")]), Some(2));
    let extra = write("extra.json", "{\"M\": [[1]], \"q\": [-1], \"colour\": 1}");
    assert_eq!(code(&["lcp", &extra]), Some(2));
    // 3: no solution (ill-posed scene; an LCP proved infeasible)
    let uplift = write("uplift.toml", &example("ex33-center").replace("force = 1.0", "force = -1.0"));
    assert_eq!(code(&["run", &uplift]), Some(3));
    let infeasible = write("infeasible.json", "{\"M\": [[0]], \"q\": [-1]}");
    assert_eq!(code(&["lcp", &infeasible]), Some(3));
    // 4: solver failure (nothing solves, nothing proves)
    assert_eq!(code(&["lcp", &data("siconos/lcp_Pang_isolated_sol_perturbed.dat")]), Some(4));
    // (a scene whose requested BPP stops at its cap is handed over to Lemke by the engine's
    // fallback chain and solved: exit 0, src/run.rs `solve_with_fallback`)
    assert_eq!(code(&["run", &data("regressions/f1_bpp_timeout.toml")]), Some(0));
    // 5: resource refusal
    assert_eq!(code(&["run", "--memory-mb", "0.001"]), Some(5));
    let _ = std::fs::remove_dir_all(&dir);
}

/// `tensionless lcp` on CPS Example 4.4.23: Lemke's ray (M indefinite: no proof) is handed to
/// BPP, which solves; the chain is in the output. An LCP that is not solved exits non-zero.
#[test]
fn lcp_auto_falls_back_and_unsolved_exits_non_zero() {
    let out = bin().args(["lcp", &data("siconos/lcp_CPS_3.dat")]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("solved by bpp") && text.contains("auto: lemke: ray_termination → bpp: solved"),
        "{text}"
    );
    let out = bin().args(["lcp", "--json", &data("siconos/lcp_CPS_3.dat")]).output().unwrap();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["status"], "solved");
    assert_eq!(v["attempts"][0]["solver"], "lemke");
    assert_eq!(v["attempts"][0]["status"], "ray_termination");
    assert_eq!(v["attempts"][1]["solver"], "bpp");
    // asked for explicitly, Lemke alone does not solve it: exit 4, the result still printed
    let out =
        bin().args(["lcp", "--json", "--solver", "lemke", &data("siconos/lcp_CPS_3.dat")]).output().unwrap();
    assert_eq!(out.status.code(), Some(4));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["status"], "ray_termination");
    assert!(String::from_utf8_lossy(&out.stderr).contains("ray_termination by lemke"));
}

/// A scene whose profile name cannot be a file name is refused by `check` and by `run` before
/// the solve, and `run --out` then creates nothing — not even the missing parent directories.
#[test]
fn long_profile_name_is_refused_at_check_and_nothing_is_written() {
    let dir = scratch("longname");
    let scene = dir.join("long.toml");
    let long = "p".repeat(300);
    let text = example("ex33-center");
    assert!(text.contains("name = \"x-axis\""));
    std::fs::write(&scene, text.replace("name = \"x-axis\"", &format!("name = \"{long}\""))).unwrap();
    let out = bin().arg("check").arg(&scene).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("profile[0].name") && err.contains("line "), "{err}");
    let out_dir = dir.join("missing").join("out");
    let out = bin().arg("run").arg(&scene).arg("--out").arg(&out_dir).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let left: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(left, [std::ffi::OsString::from("long.toml")], "nothing created");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `tensionless check` prints the plan each solve would execute, without solving: for a scene
/// with cases one line per combination, each naming its route (piled-raft: the service
/// combination's 441 contact unknowns take the reference path, the wind combination, without
/// the x mirror, has more than 800 and takes the sparse active set).
#[test]
fn check_prints_the_plan_of_every_combination() {
    let dir = scratch("check-plan");
    let scene = dir.join("piled-raft.toml");
    std::fs::write(&scene, example("piled-raft")).unwrap();
    let out = bin().arg("check").arg(&scene).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let s = String::from_utf8(out.stdout).unwrap();
    assert!(s.contains("valid scene"), "{s}");
    assert!(s.contains("plan (SLS): route reference"), "{s}");
    assert!(s.contains("plan (wind): route active_set"), "{s}");
    assert!(s.contains("start coarse_mesh"), "{s}");
}
