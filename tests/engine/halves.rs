//! The factorization by halves on two cores (src/factorization/halves.rs) against the whole
//! factorization, on a plate large enough to be split, through the binary (its switch
//! `TENSIONLESS_HALVES=0` is read once per process).

use std::process::Command;

/// The result JSON of `tensionless run --json` on `scene`, with `TENSIONLESS_HALVES=halves`.
fn run(scene: &std::path::Path, halves: &str) -> serde_json::Value {
    let out = Command::new(env!("CARGO_BIN_EXE_tensionless"))
        .args(["run", "--json"])
        .arg(scene)
        .env("TENSIONLESS_HALVES", halves)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

/// Every field of every profile as (profile.field, values, scale): the scale of a field is the
/// largest value of its family along the same profile (w and the gap: w's; the moments: all
/// three's; the reactions: the reaction's), so that a field zero by symmetry (the twisting
/// moment on an axis, the gap of a bilateral plate) is measured against what is not.
fn profile_fields(v: &serde_json::Value) -> Vec<(String, Vec<f64>, f64)> {
    let families: [&[&str]; 3] = [&["w", "gap"], &["mx", "my", "mxy"], &["reaction", "reaction_mean"]];
    let mut out = Vec::new();
    for (name, p) in v["profiles"].as_object().expect("profiles") {
        let field = |f: &str| -> Vec<f64> {
            p[f].as_array().map_or(Vec::new(), |a| a.iter().filter_map(|x| x.as_f64()).collect())
        };
        for family in families {
            let scale = family.iter().flat_map(|f| field(f)).fold(0.0_f64, |m, v| m.max(v.abs()));
            for f in family {
                out.push((format!("{name}.{f}"), field(f), scale));
            }
        }
    }
    out
}

/// GOAL: the halves give the whole factorization's answer, bilateral and tensionless.
/// Source: Silva, Silveira & Gonçalves (2001), §3.3 (ex33-center: free Mindlin Q8 plate on a
/// Winkler foundation, central point load), full plate 60 × 60 (symmetry "none"): 33 123 plate
/// DOFs and 3721 contact rows, above MIN_ROWS = 30 000, so the default run factorizes the two
/// halves of the first cut (the middle line: 121 nodes) on two cores and
/// `TENSIONLESS_HALVES=0` the whole matrix. Compared: every profile field (w, gap, moments,
/// reactions) relative to its family's largest value ([`profile_fields`]), and the fraction of
/// the plate in contact. Tolerance 1e-9: the two are the same elimination but for the order in which the
/// separator's Schur complement is summed (round-off); the certificates of both are at 1e-14,
/// and this free plate's rigid split leaves a condition of about 1e4–1e5 in what remains, so
/// their answers may differ by ~1e-11; 1e-9 leaves a margin without admitting a wrong solve
/// (a wrong separator row moves the answer by O(1)).
#[test]
fn halves_give_the_whole_factorizations_answer() {
    let dir = std::env::temp_dir().join(format!("tensionless-halves-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let base = tensionless::scene::examples::get("ex33-center").unwrap();
    for contact in ["bilateral", "tensionless"] {
        let text = base
            .replace("nx = 20", "nx = 60")
            .replace("ny = 20", "ny = 60")
            .replace("symmetry = \"auto\"", "symmetry = \"none\"")
            .replace("contact = \"tensionless\"", &format!("contact = \"{contact}\""));
        let scene = dir.join(format!("{contact}.toml"));
        std::fs::write(&scene, text).unwrap();
        let (whole, halves) = (run(&scene, "0"), run(&scene, "1"));
        let rows =
            whole["model"]["dofs"].as_u64().unwrap() + whole["model"]["contact_nodes"].as_u64().unwrap();
        assert!(rows >= 30_000, "{rows} rows: below MIN_ROWS, not split");
        // the contact fraction is integrated from the fields (its boundary is interpolated): the
        // same tolerance
        let frac = |v: &serde_json::Value| v["summary"]["contact_fraction"].as_f64().unwrap();
        let (cw, ch) = (frac(&whole), frac(&halves));
        assert!((cw - ch).abs() <= 1e-9 * cw, "{contact} contact fraction {cw} / {ch}");
        let (fw, fh) = (profile_fields(&whole), profile_fields(&halves));
        assert!(fw.iter().any(|f| !f.1.is_empty()));
        for ((path, a, scale), (_, b, _)) in fw.iter().zip(&fh) {
            assert_eq!(a.len(), b.len(), "{path}");
            let diff = a.iter().zip(b).fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
            let rel = diff / scale;
            println!("{contact} {path}: {rel:.2e}");
            assert!(rel <= 1e-9, "{contact} {path}: {rel:e}");
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}
