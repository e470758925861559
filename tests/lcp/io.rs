//! File formats of `lcp::io`: Siconos `.dat` and JSON in, result JSON and golden LCP files out.
//!
//! SOURCES: the Siconos format as documented in `tests/data/siconos/README.md`
//! (`linearComplementarity_newFromFile`, column-major); the JSON shapes of `shared/SCENES.md`
//! ("Raw LCP files").
//!
//! GOAL: both formats read to the same problem; a golden file written by `write_json` reads back
//! bit for bit and its stored solution is reproduced; malformed files are `Err(Read)` naming the
//! file and, for `.dat`, the line.
//!
//! TOLERANCES: exact for M and q (serde_json writes shortest round-trip floats); the golden
//! solution to 1e-14 relative (same code, same data: only a changed algorithm may move it).
#![allow(clippy::needless_range_loop)]
use std::path::PathBuf;
use tensionless::lcp::{self, LcpError, Settings, SolverKind, Status};

fn data(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(rel)
}

fn temp(name: &str, text: &str) -> PathBuf {
    let p = std::env::temp_dir().join(format!("tensionless_lcp_{}_{name}", std::process::id()));
    std::fs::write(&p, text).unwrap();
    p
}

fn read_err(name: &str, text: &str) -> String {
    match lcp::read_file(temp(name, text)) {
        Err(LcpError::Read { path, message }) => {
            assert!(path.contains(name));
            message
        }
        other => panic!("{name}: expected a read error, got {other:?}"),
    }
}

#[test]
fn io_dat_is_column_major_and_json_is_row_major() {
    // lcp_ortiz.dat's "lines" are columns: its first line (3, -1, 0, 0) is column 0
    let dat = lcp::read_file(data("siconos/lcp_ortiz.dat")).unwrap();
    assert_eq!((dat.m[(0, 0)], dat.m[(1, 0)], dat.m[(0, 1)]), (3.0, -1.0, 1.0));
    let rows: Vec<Vec<f64>> = (0..4).map(|i| (0..4).map(|j| dat.m[(i, j)]).collect()).collect();
    let json =
        serde_json::json!({ "M": rows, "q": dat.q, "provenance": "the keys write_json writes are ignored" });
    let back = lcp::read_file(temp("ortiz.json", &json.to_string())).unwrap();
    assert_eq!(back.m, dat.m);
    assert_eq!(back.q, dat.q);
}

#[test]
fn io_golden_file_round_trip() {
    let lcp = lcp::read_file(data("siconos/lcp_mmc.dat")).unwrap();
    let sol = lcp::solve(&lcp, &Settings::with_solver(SolverKind::Lemke)).unwrap();
    let v = lcp::write_json(&lcp, Some(&sol));
    for key in ["M", "q", "z", "w", "basis", "pivots", "scaling", "status", "solver", "certificate"] {
        assert!(v.get(key).is_some(), "{key}");
    }
    assert_eq!(v["basis"][0], "z");
    let back = lcp::read_file(temp("mmc.json", &serde_json::to_string_pretty(&v).unwrap())).unwrap();
    assert_eq!(back.m, lcp.m);
    assert_eq!(back.q, lcp.q);
    let problem_only = lcp::write_json(&lcp, None);
    assert_eq!(problem_only.as_object().unwrap().len(), 2);
}

/// `tests/data/lcp/ortiz_golden.json`: Siconos lcp_ortiz (see `tests/data/siconos/README.md`)
/// written by `write_json` with its Lemke solution, plus a `provenance` key.
#[test]
fn io_golden_ortiz_is_reproduced() {
    let path = data("lcp/ortiz_golden.json");
    let lcp = lcp::read_file(&path).unwrap();
    let dat = lcp::read_file(data("siconos/lcp_ortiz.dat")).unwrap();
    assert_eq!(lcp.m, dat.m);
    assert_eq!(lcp.q, dat.q);
    let golden: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let sol = lcp::solve(&lcp, &Settings::with_solver(SolverKind::Lemke)).unwrap();
    assert_eq!(sol.status, Status::Solved);
    assert_eq!(sol.pivots as u64, golden["pivots"].as_u64().unwrap());
    let now = lcp::write_json(&lcp, Some(&sol));
    assert_eq!(now["basis"], golden["basis"]);
    for key in ["z", "w"] {
        let a = now[key].as_array().unwrap();
        let b = golden[key].as_array().unwrap();
        for (x, y) in a.iter().zip(b) {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!((x - y).abs() <= 1e-14 * y.abs().max(1.0), "{key}: {x} vs {y}");
        }
    }
}

#[test]
#[ignore]
fn io_write_golden_ortiz() {
    // regenerates tests/data/lcp/ortiz_golden.json (run with --ignored after a deliberate change)
    let lcp = lcp::read_file(data("siconos/lcp_ortiz.dat")).unwrap();
    let sol = lcp::solve(&lcp, &Settings::with_solver(SolverKind::Lemke)).unwrap();
    let mut v = lcp::write_json(&lcp, Some(&sol));
    v.as_object_mut().unwrap().insert(
        "provenance".into(),
        serde_json::json!(
            "Siconos numerics lcp_ortiz.dat (siconos/siconos numerics/src/LCP/test/data, \
             Apache-2.0), solved by tensionless lcp (Lemke); regenerate with \
             `cargo test --release --test lcp -- --ignored io_write_golden_ortiz`"
        ),
    );
    std::fs::write(data("lcp/ortiz_golden.json"), serde_json::to_string_pretty(&v).unwrap() + "\n").unwrap();
}

#[test]
fn io_malformed_files_are_read_errors() {
    assert!(read_err("short.dat", "2 0 2 2 2 2 1 0 0 1 -1").contains("unexpected end of file"));
    assert!(read_err("sparse.dat", "2\n1 2 2 2 2").contains("line 2"));
    assert!(read_err("word.dat", "2 0 2 2 2 2\n1 x 0 1\n-1 -1").contains("line 2"));
    assert!(read_err("size.dat", "2 0 3 3 3 3").contains("n = 2"));
    assert!(read_err("nan.dat", "1 0 1 1 1 1 NaN -1").contains("not finite"));
    assert!(read_err("noq.json", r#"{"M": [[1]]}"#).contains("\"q\""));
    assert!(read_err("ragged.json", r#"{"M": [[1, 2], [3]], "q": [1, 2]}"#).contains("row 1"));
    assert!(read_err("text.json", r#"{"M": [[1, "a"]], "q": [1]}"#).contains("M[0][1]"));
    assert!(read_err("bad.json", "{ not json").contains("invalid JSON"));
    // unknown keys are refused, naming the key and its line, as in scenes
    let e = read_err("extra.json", "{\"M\": [[1]],\n \"q\": [-1],\n \"colour\": 3}");
    assert!(e.contains("line 3") && e.contains("unknown key \"colour\""), "{e}");
    // the keys write_json writes are allowed
    let lcp = lcp::read_file(data("siconos/lcp_ortiz.dat")).unwrap();
    let sol = lcp::solve(&lcp, &Settings::default()).unwrap();
    let mut v = lcp::write_json(&lcp, Some(&sol));
    v["attempts"] = lcp::solution_json(&sol)["attempts"].clone();
    v["provenance"] = serde_json::json!("test");
    let back = lcp::read_file(temp("roundtrip.json", &v.to_string())).unwrap();
    assert_eq!(back.q, lcp.q);
    match lcp::read_file("/nonexistent/dir/x.dat") {
        Err(LcpError::Io { path, .. }) => assert!(path.contains("x.dat")),
        other => panic!("{other:?}"),
    }
}

#[test]
fn io_summary_mentions_status_solver_and_certificate() {
    let lcp = lcp::read_file(data("siconos/lcp_deudeu.dat")).unwrap();
    let sol = lcp::solve(&lcp, &Settings::default()).unwrap();
    let text = lcp::summary(&sol);
    assert!(text.contains("solved by lemke"));
    assert!(text.contains("‖min(z,w)‖∞"));
    let v = lcp::solution_json(&sol);
    assert_eq!(v["pivots"], sol.pivots);
    assert_eq!(v["certificate"]["residual"], sol.certificate.residual);
}
