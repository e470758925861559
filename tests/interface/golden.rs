//! The golden files of `golden/` (golden/README.md) against the engine.
//!
//! TEST GOAL: the committed golden files are what the engine computes, within the documented
//!            tolerances (`golden_files_match_the_engine`); the check really checks (a value
//!            perturbed beyond tolerance, a missing and an extra file fail it, a perturbation at
//!            round-off level does not); the tolerances are wide enough for another arithmetic
//!            path (a run of each small case in other units, mapped back, passes the same
//!            comparison); the files say what golden/README.md says (contact-node ordering,
//!            formulation 1 = formulation 3, the LCP files solve back with `tensionless lcp`).
//!
//! The cases are regenerated once per test binary ([`generation`]).

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use tensionless::golden::{self, FileStatus, Generation};
use tensionless::scene::Scene;

fn generation() -> &'static Generation {
    static G: OnceLock<Generation> = OnceLock::new();
    G.get_or_init(|| golden::generate_all().expect("every golden case runs"))
}

fn repo_golden() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("golden")
}

/// A fresh copy of the repository's golden directory under the system temp directory.
fn temp_copy(tag: &str) -> PathBuf {
    let dst = std::env::temp_dir().join(format!("tensionless-golden-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dst);
    copy_dir(&repo_golden(), &dst);
    dst
}

fn copy_dir(src: &Path, dst: &Path) {
    std::fs::create_dir_all(dst).unwrap();
    for e in std::fs::read_dir(src).unwrap() {
        let e = e.unwrap();
        let to = dst.join(e.file_name());
        if e.path().is_dir() {
            copy_dir(&e.path(), &to);
        } else {
            std::fs::copy(e.path(), &to).unwrap();
        }
    }
}

fn read_json(p: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

fn status_of<'a>(r: &'a golden::Report, file: &str) -> &'a golden::FileReport {
    r.files.iter().find(|f| f.file == file).unwrap_or_else(|| panic!("no row for {file}\n{}", r.table()))
}

#[test]
fn golden_files_match_the_engine() {
    let report = golden::check_generation(&repo_golden(), generation()).unwrap();
    assert!(
        report.passed(),
        "golden/ differs from the engine; if the change is intended, run \
         `cargo run --release -- golden --write` and review the diff\n{}",
        report.table()
    );
    // every case has its scene and result, and an LCP file exactly when it builds an LCP
    for c in &generation().cases {
        assert!(report.files.iter().any(|f| f.file == format!("results/{}.json", c.case.name)));
        let has_lcp = report.files.iter().any(|f| f.file == format!("lcp/{}.json", c.case.name));
        assert_eq!(has_lcp, c.result.solve.formulation.is_some(), "{}", c.case.name);
    }
}

#[test]
fn a_value_perturbed_beyond_tolerance_fails_the_check() {
    let dir = temp_copy("perturbed");
    // one result value, relative 1e-6 (100 × the tolerance)
    let p = dir.join("results/ex33-center.json");
    let mut v = read_json(&p);
    let w = v["summary"]["max_deflection"].as_f64().unwrap();
    v["summary"]["max_deflection"] = (w * (1.0 + 1e-6)).into();
    std::fs::write(&p, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    // one LCP solution value, relative 1e-6 of its class maximum
    let p = dir.join("lcp/kirchhoff-free-4x4.json");
    let mut l = read_json(&p);
    let zmax = l["z"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap().abs()).fold(0.0, f64::max);
    let z3 = l["z"][3].as_f64().unwrap();
    l["z"][3] = (z3 + 1e-6 * zmax).into();
    std::fs::write(&p, serde_json::to_string(&l).unwrap()).unwrap();

    let report = golden::check_generation(&dir, generation()).unwrap();
    assert!(!report.passed(), "{}", report.table());
    let r = status_of(&report, "results/ex33-center.json");
    assert_eq!(r.status, FileStatus::Fail);
    assert_eq!(r.failures[0].path, "summary.max_deflection", "{}", report.table());
    assert!(r.failures[0].deviation > 1e-7);
    let l = status_of(&report, "lcp/kirchhoff-free-4x4.json");
    assert_eq!(l.status, FileStatus::Fail);
    assert_eq!(l.failures[0].path, "z[3]");
    // everything else still passes
    assert_eq!(report.failed().len(), 2, "{}", report.table());
    let table = report.table();
    assert!(table.contains("summary.max_deflection") && table.contains("FAILED"), "{table}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_perturbation_at_round_off_level_passes() {
    let dir = temp_copy("roundoff");
    let p = dir.join("results/ex31.json");
    let mut v = read_json(&p);
    for k in 0..v["profiles"]["axis"]["w"].as_array().unwrap().len() {
        let w = v["profiles"]["axis"]["w"][k].as_f64().unwrap();
        v["profiles"]["axis"]["w"][k] = (w * (1.0 + 1e-12)).into();
    }
    std::fs::write(&p, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    let report = golden::check_generation(&dir, generation()).unwrap();
    assert!(report.passed(), "{}", report.table());
    let worst = status_of(&report, "results/ex31.json").worst.clone().expect("a non-zero deviation");
    assert!(worst.deviation > 0.0 && worst.deviation < 1e-11, "{worst:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn missing_extra_and_changed_files_fail_the_check() {
    let dir = temp_copy("files");
    std::fs::remove_file(dir.join("lcp/ex31.json")).unwrap();
    std::fs::write(dir.join("results/stray.json"), "{}\n").unwrap();
    // a scene that is not the case's scene any more
    let p = dir.join("scenes/navier-bilateral-8x8.toml");
    let t = std::fs::read_to_string(&p).unwrap().replace("modulus = 100.0", "modulus = 101.0");
    std::fs::write(&p, t).unwrap();
    // a structural change: a profile one point shorter
    let p = dir.join("results/mindlin-lumped-4x4.json");
    let mut v = read_json(&p);
    v["profiles"]["x-axis"]["mx"].as_array_mut().unwrap().pop();
    std::fs::write(&p, serde_json::to_string(&v).unwrap()).unwrap();

    let report = golden::check_generation(&dir, generation()).unwrap();
    assert!(!report.passed());
    assert_eq!(status_of(&report, "lcp/ex31.json").status, FileStatus::Missing);
    assert_eq!(status_of(&report, "results/stray.json").status, FileStatus::Extra);
    assert_eq!(status_of(&report, "scenes/navier-bilateral-8x8.toml").status, FileStatus::Fail);
    let s = status_of(&report, "results/mindlin-lumped-4x4.json");
    assert_eq!(s.status, FileStatus::Fail);
    assert!(s.failures[0].path.starts_with("profiles.x-axis.mx (array length"), "{:?}", s.failures);
    assert_eq!(report.failed().len(), 4, "{}", report.table());

    // write repairs it: the stray file is removed, the rest regenerated, and the check passes
    golden::write_generation(&dir, generation()).unwrap();
    assert!(!dir.join("results/stray.json").exists());
    let report = golden::check_generation(&dir, generation()).unwrap();
    assert!(report.passed(), "{}", report.table());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn write_is_deterministic() {
    let g = generation();
    let again = golden::generate_all().unwrap();
    assert_eq!(golden::files(g), golden::files(&again), "two generations wrote different bytes");
    for (path, text) in golden::files(g) {
        assert!(!text.contains("NaN") && text.ends_with('\n'), "{path}");
        if path.starts_with("results/") {
            let v: Value = serde_json::from_str(&text).unwrap();
            for k in ["assemble", "lcp", "total"] {
                assert_eq!(v["solve"]["seconds"][k], 0.0, "{path}: solve.seconds.{k} is not zeroed");
            }
        }
    }
}

/// The LCP files are LCP files: `tensionless lcp` reads them, and solving them again gives the
/// stored solution.
#[test]
fn golden_lcp_files_solve_back() {
    for c in &generation().cases {
        let Some(doc) = &c.lcp else { continue };
        let p = repo_golden().join(format!("lcp/{}.json", c.case.name));
        let lcp = tensionless::lcp::read_file(&p).unwrap();
        assert_eq!(lcp.n() as u64, doc["n"].as_u64().unwrap());
        let sol = tensionless::lcp::solve(&lcp, &tensionless::lcp::Settings::default()).unwrap();
        assert_eq!(sol.status, tensionless::lcp::Status::Solved, "{}", c.case.name);
        let stored: Vec<f64> = doc["z"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
        let zmax = stored.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let dev = sol.z.iter().zip(&stored).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / zmax;
        // formulation 1's u⁺/u⁻ split is unique only up to the degenerate pairs: compare r
        let tol = if doc["formulation"] == 1 { f64::INFINITY } else { golden::tol::LCP_SOLUTION };
        assert!(dev <= tol, "{}: z deviates by {dev:e}", c.case.name);
    }
}

/// golden/README.md: contact nodes are the vertices with free w, in lattice order (iy outer, ix
/// inner) over the modelled part; `model.nodes` gives their coordinates, which are the grid
/// lines `model.grid_x[ix]`, `model.grid_y[iy]` (equally spaced from `region` for nx/ny grids).
#[test]
fn contact_node_ordering_is_as_documented() {
    for c in &generation().cases {
        let Some(doc) = &c.lcp else { continue };
        let m = &doc["model"];
        let region: Vec<f64> = m["region"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
        let (nx, ny) = (m["nx"].as_u64().unwrap() as f64, m["ny"].as_u64().unwrap() as f64);
        let (hx, hy) = ((region[1] - region[0]) / nx, (region[3] - region[2]) / ny);
        let lines =
            |k: &str| -> Vec<f64> { m[k].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect() };
        let (gx, gy) = (lines("grid_x"), lines("grid_y"));
        let uniform = |g: &[f64], h: f64, x0: f64| {
            g.iter().enumerate().all(|(i, &v)| (v - (x0 + i as f64 * h)).abs() < 1e-12)
        };
        let (ux, uy) = (uniform(&gx, hx, region[0]), uniform(&gy, hy, region[2]));
        let verts = m["contact_vertices"].as_array().unwrap();
        let nodes = m["contact_nodes"].as_array().unwrap();
        let mut prev = None;
        for (v, n) in verts.iter().zip(nodes) {
            let (ix, iy) = (v[0].as_u64().unwrap(), v[1].as_u64().unwrap());
            assert!(prev < Some((iy, ix)), "{}: contact vertices not in (iy, ix) order", c.case.name);
            prev = Some((iy, ix));
            let xy = &m["nodes"][n.as_u64().unwrap() as usize];
            let (x, y) = (xy[0].as_f64().unwrap(), xy[1].as_f64().unwrap());
            assert!(x == gx[ix as usize] && y == gy[iy as usize], "{}: node off its grid lines", c.case.name);
            if ux && uy {
                assert!(
                    (x - (region[0] + ix as f64 * hx)).abs() < 1e-12
                        && (y - (region[2] + iy as f64 * hy)).abs() < 1e-12
                );
            }
        }
        // node ids increase row by row: y outer, x inner
        let xy: Vec<(f64, f64)> = m["nodes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
            .collect();
        assert!(
            xy.windows(2).all(|w| w[0].1 < w[1].1 || (w[0].1 == w[1].1 && w[0].0 < w[1].0)),
            "{}",
            c.case.name
        );
        assert_eq!(doc["model"]["free_dofs"].as_array().unwrap().len(), c.result.model.dofs);
    }
}

/// Formulations 1 and 3 solve the same problem: the results of kirchhoff-free-4x4 and
/// kirchhoff-free-4x4-f1 agree to the result tolerance outside the solve section.
#[test]
fn formulation_1_and_3_give_the_same_result() {
    let get = |n: &str| generation().cases.iter().find(|c| c.case.name == n).unwrap();
    let (a, b) = (get("kirchhoff-free-4x4"), get("kirchhoff-free-4x4-f1"));
    let strip = |t: &str| {
        let mut v: Value = serde_json::from_str(t).unwrap();
        v.as_object_mut().unwrap().remove("solve");
        v.to_string()
    };
    let (row, _) =
        golden::compare_result_text("f3-vs-f1", &strip(&a.result_text), &strip(&b.result_text), true);
    assert_eq!(row.status, FileStatus::Pass, "{row:?}");
    assert_eq!(a.result.solve.formulation, Some(3));
    assert_eq!(b.result.solve.formulation, Some(1));
    let contact = |c: &golden::Generated| c.lcp.as_ref().unwrap()["contact"].clone();
    assert_eq!(contact(a), contact(b));
}

// ---------------------------------------------------------------------------------------------
// Tolerances against another arithmetic path: the same scene in other units.

/// Length and force factors of the unit change (neither a power of two, so every operation
/// rounds differently).
const L: f64 = 3.7;
const F: f64 = 1234.5;

/// The scene in the units of lengths × L, forces × F: the fuzzer's consistent change of units
/// ([`tensionless::fuzz::rescale`]: geometry, moduli, pressures, loads, probes, profiles).
fn scaled_scene(s: &Scene) -> Scene {
    tensionless::fuzz::rescale(s, tensionless::fuzz::Units { length: L, force: F })
}

/// Divide every number of `v` by the unit factor its path says.
fn unscale(v: &mut Value, factor: &dyn Fn(&[String]) -> Option<f64>, path: &mut Vec<String>) {
    match v {
        Value::Object(m) => {
            for (k, e) in m.iter_mut() {
                path.push(k.clone());
                unscale(e, factor, path);
                path.pop();
            }
        }
        Value::Array(a) => {
            for (i, e) in a.iter_mut().enumerate() {
                path.push(format!("{i}"));
                unscale(e, factor, path);
                path.pop();
            }
        }
        Value::Number(n) => {
            if let (Some(f), Some(x)) = (factor(path), n.as_f64()) {
                if n.is_f64() {
                    *v = (x / f).into();
                }
            }
        }
        _ => {}
    }
}

/// Length exponent of a DOF component (w: length, slopes: 1, w_xy: 1 / length).
fn dof_length(dof: &str) -> i32 {
    match dof {
        "w" => 1,
        "w_xy" => -1,
        _ => 0, // slopes
    }
}

/// The unit factor of a path of the `discrete` block (`u` by its DOF component, given the
/// component names per DOF of a node).
fn discrete_factor(p: &[String], names: &[String]) -> Option<f64> {
    let key = |i: usize| p.get(i).map(String::as_str).unwrap_or("");
    match key(1) {
        "u" => {
            let k: usize = key(2).parse().ok()?;
            Some(L.powi(dof_length(&names[k % names.len()])))
        }
        "r" => Some(F / (L * L)),
        "g" | "au" => Some(L * L * L),
        "model" => model_factor(&p[2..]),
        _ => None,
    }
}

/// The unit of a path inside an ordering block (`model`): coordinates, weights, the zones'
/// materials and soil moduli.
fn model_factor(p: &[String]) -> Option<f64> {
    let key = |i: usize| p.get(i).map(String::as_str).unwrap_or("");
    match key(0) {
        "nodes" | "region" | "grid_x" | "grid_y" => Some(L),
        "contact_weights" => Some(L * L),
        "element_modulus" => Some(F / (L * L * L)),
        "piles" => match key(2) {
            "stiffness" => Some(F / L),
            "area" => Some(L * L),
            _ => None,
        },
        "materials" => match key(2) {
            "young" => Some(F / (L * L)),
            "thickness" => Some(L),
            _ => None,
        },
        _ => None,
    }
}

fn result_factor(p: &[String]) -> Option<f64> {
    let key = |i: usize| p.get(i).map(String::as_str).unwrap_or("");
    let by_name = |k: &str| match k {
        "w" | "gap" | "x" | "y" => Some(L),
        "reaction" | "reaction_mean" => Some(F / (L * L)),
        "mx" | "my" | "mxy" => Some(F),
        "qx" | "qy" => Some(F / L),
        _ => None,
    };
    match key(0) {
        "summary" => match key(1) {
            "max_deflection" | "min_deflection" | "contact_boundary" => Some(L),
            "max_reaction" | "min_reaction" => Some(F / (L * L)),
            "total_load" | "total_reaction" | "support_reaction" | "pile_load" | "soil_load" => Some(F),
            "contact_area" | "tension_area" | "plate_area" => Some(L * L),
            _ => None,
        },
        "probes" | "profiles" => by_name(key(2)),
        "columns" => match key(2) {
            "at" | "size" | "w" => Some(L),
            "force" | "punching_load" => Some(F),
            "moment" => Some(F * L),
            "mean_pressure" => Some(F / (L * L)),
            "footprint_moments" | "face_moments" => Some(F),
            "punching" => match key(3) {
                "distance" | "perimeter" => Some(L),
                "area" => Some(L * L),
                "soil_reaction" | "pile_load" => Some(F),
                _ => None,
            },
            _ => None, // rotation: a slope
        },
        "piles" => match key(2) {
            "at" | "w" => Some(L),
            "force" => Some(F),
            "stiffness" => Some(F / L),
            _ => None, // utilisation
        },
        // design.* (docs/scenes.md, "Design outputs"): moments per length scale as a force
        "design" => match (key(1), key(3)) {
            ("wood_armer", "max") => Some(F),
            (_, "at") => Some(L),
            ("bearing", _) => match key(2) {
                "allowable" | "max_pressure" => Some(F / (L * L)),
                "area_exceeding" => Some(L * L),
                "at" => Some(L),
                _ => None, // utilisation, fraction
            },
            ("settlement", "difference" | "distance") => Some(L),
            _ => None, // distortion: a slope; names
        },
        "model" if key(1) == "half_space" => match key(2) {
            "half_side" | "rigid_settlement" | "rigid_punch_settlement" => Some(L),
            _ => None, // gamma: dimensionless
        },
        _ => None,
    }
}

/// Units (exponents of length and force) of an LCP class, from the variable blocks.
fn class_units(block: &str, dof: &str) -> (i32, i32) {
    let dof_len = dof_length(dof);
    match block {
        "g" => (3, 0),
        "r" => (-2, 1),
        "u_plus" | "u_minus" => (dof_len, 0),
        // generalized forces conjugate to the DOF: force × length / (DOF length units)
        "equilibrium" | "equilibrium_neg" => (1 - dof_len, 1),
        other => panic!("no units for the LCP block {other}"),
    }
}

/// Units (exponents of length and force) of each entry of z and of w.
type UnitsZW = (Vec<(i32, i32)>, Vec<(i32, i32)>);

fn lcp_units(doc: &Value) -> UnitsZW {
    let n = doc["n"].as_u64().unwrap() as usize;
    let names: Vec<&str> =
        doc["model"]["dof_names"].as_array().unwrap().iter().map(|x| x.as_str().unwrap()).collect();
    let comps: Vec<usize> = doc["model"]["free_dofs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p[1].as_u64().unwrap() as usize)
        .collect();
    let side = |key: &str| {
        let mut out = vec![(0, 0); n];
        for b in doc["variables"][key].as_array().unwrap() {
            let (name, start, len) = (
                b["name"].as_str().unwrap(),
                b["start"].as_u64().unwrap() as usize,
                b["len"].as_u64().unwrap() as usize,
            );
            for k in 0..len {
                let dof = comps.get(k).map_or("w", |&c| names[c]);
                out[start + k] = class_units(name, dof);
            }
        }
        out
    };
    (side("z"), side("w"))
}

fn unit(e: (i32, i32)) -> f64 {
    L.powi(e.0) * F.powi(e.1)
}

/// Map a matrices document of the scaled scene back to the golden units: an entry of K or Ke
/// (row DOF i, column DOF j) has units force · length^(1 − dᵢ − dⱼ), of R force · length^(1 − dᵢ),
/// of A length^(3 − dⱼ), of T length⁵ / force (dᵢ the length exponent of the DOF).
fn unscale_matrices(doc: &mut Value) {
    let names = |v: &Value| -> Vec<i32> {
        v["dof_names"].as_array().unwrap().iter().map(|x| dof_length(x.as_str().unwrap())).collect()
    };
    let e = &mut doc["element"];
    let (d, dpn) = (names(e), e["dofs_per_node"].as_u64().unwrap() as usize);
    let dl = |i: usize| d[i % dpn];
    let n = e["dofs"].as_array().unwrap().len();
    for i in 0..n {
        for j in 0..n {
            let x = e["Ke"][i][j].as_f64().unwrap();
            e["Ke"][i][j] = (x / unit((1 - dl(i) - dl(j), 1))).into();
        }
        let x = e["Re"][i].as_f64().unwrap();
        e["Re"][i] = (x / unit((1 - dl(i), 1))).into();
        for k in ["Ae_constant", "Ae_constant_collocation"] {
            let x = e[k][i].as_f64().unwrap();
            e[k][i] = (x / unit((3 - dl(i), 0))).into();
        }
        for c in 0..4 {
            let x = e["Ae"][c][i].as_f64().unwrap();
            e["Ae"][c][i] = (x / unit((3 - dl(i), 0))).into();
        }
    }
    for k in ["Te_consistent", "Te_lumped"] {
        for a in 0..4 {
            for b in 0..4 {
                let x = e[k][a][b].as_f64().unwrap();
                e[k][a][b] = (x / unit((5, -1))).into();
            }
        }
    }
    for k in ["xc", "yc", "hx", "hy"] {
        let x = e["rect"][k].as_f64().unwrap();
        e["rect"][k] = (x / L).into();
    }
    for k in ["young", "thickness", "modulus"] {
        let (el, f) = match k {
            "young" => (&mut e["material"][k], F / (L * L)),
            "thickness" => (&mut e["material"][k], L),
            _ => (&mut e[k], F / (L * L * L)),
        };
        *el = (el.as_f64().unwrap() / f).into();
    }
    if doc.get("assembled").is_none() {
        return;
    }
    let s = &mut doc["assembled"];
    let d = names(s);
    let comps: Vec<usize> =
        s["components"].as_array().unwrap().iter().map(|c| c.as_u64().unwrap() as usize).collect();
    let dl = |i: &Value| d[comps[i.as_u64().unwrap() as usize]];
    for (key, units) in [("K", 0), ("A", 1), ("T", 2)] {
        for t in s[key].as_array_mut().unwrap() {
            let e = match units {
                0 => (1 - dl(&t[0]) - dl(&t[1]), 1),
                1 => (3 - dl(&t[1]), 0),
                _ => (5, -1),
            };
            t[2] = (t[2].as_f64().unwrap() / unit(e)).into();
        }
    }
    for i in 0..comps.len() {
        let x = s["R"][i].as_f64().unwrap();
        s["R"][i] = (x / unit((1 - d[comps[i]], 1))).into();
    }
}

/// Each small case (and two benchmarks) in other units, mapped back, passes the golden
/// comparison: the tolerances admit the round-off of a different arithmetic path. Prints the
/// largest deviation per field family (the numbers behind golden/README.md's margins).
#[test]
fn tolerances_hold_under_a_change_of_units() {
    let mut worst: std::collections::BTreeMap<String, f64> = Default::default();
    for c in &generation().cases {
        let scene = scaled_scene(&c.scene);
        let a = tensionless::run::analyse(&scene).unwrap();
        let mut r = tensionless::run::report(&scene, &a);
        r.solve.seconds = Default::default();
        let text = golden::result_file_text(&r, &golden::discrete_block(&a));
        let mut v: Value = serde_json::from_str(&text).unwrap();
        let names: Vec<String> = v["discrete"]["model"]["dof_names"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_str().unwrap().to_string())
            .collect();
        let factor = |p: &[String]| {
            if p.first().map(String::as_str) == Some("discrete") {
                discrete_factor(p, &names)
            } else {
                result_factor(p)
            }
        };
        unscale(&mut v, &factor, &mut vec![]);
        let (row, classes) =
            golden::compare_result_text(c.case.name, &c.result_text, &v.to_string(), c.degenerate);
        assert_eq!(row.status, FileStatus::Pass, "{}: {:?}", c.case.name, row.failures);
        for cl in classes {
            if std::env::var("GOLDEN_VERBOSE").is_ok() {
                println!("  {} {} {:.2e} worst {:?}", c.case.name, cl.class, cl.deviation, row.worst);
            }
            let e = worst.entry(cl.class).or_insert(0.0);
            *e = e.max(cl.deviation);
        }
        if let Some(golden_doc) = &c.matrices {
            let assembled = golden_doc.get("assembled").is_some();
            let mut doc = golden::matrices_document(c.case.name, &scene, &a, assembled);
            unscale_matrices(&mut doc);
            let (row, classes) =
                golden::compare_matrices_text(c.case.name, &golden::pretty(golden_doc), &doc);
            assert_eq!(row.status, FileStatus::Pass, "{} matrices: {:?}", c.case.name, row.failures);
            for cl in classes {
                let e = worst.entry(cl.class).or_insert(0.0);
                *e = e.max(cl.deviation);
            }
        }
        if let Some(golden_doc) = &c.lcp {
            let (mut doc, _) = golden::lcp_document(c.case.name, &a).unwrap();
            let (zu, wu) = lcp_units(&doc);
            let n = zu.len();
            for i in 0..n {
                for j in 0..n {
                    let x = doc["M"][i][j].as_f64().unwrap();
                    doc["M"][i][j] = (x / unit((wu[i].0 - zu[j].0, wu[i].1 - zu[j].1))).into();
                }
                for (k, u) in [("z", zu[i]), ("w", wu[i]), ("q", wu[i])] {
                    let x = doc[k][i].as_f64().unwrap();
                    doc[k][i] = (x / unit(u)).into();
                }
            }
            unscale(&mut doc["model"], &|p: &[String]| model_factor(p), &mut vec![]);
            // the equilibration factors are powers of two chosen from the magnitudes: they
            // change with the units by design
            doc["scaling"] = golden_doc["scaling"].clone();
            let text = golden::pretty(golden_doc);
            let (row, classes) = golden::compare_lcp_text(c.case.name, &text, &doc);
            assert_eq!(row.status, FileStatus::Pass, "{} LCP: {:?}", c.case.name, row.failures);
            for cl in classes {
                if std::env::var("GOLDEN_VERBOSE").is_ok() {
                    println!("  {} {} {:.2e} worst {:?}", c.case.name, cl.class, cl.deviation, row.worst);
                }
                let e = worst.entry(cl.class).or_insert(0.0);
                *e = e.max(cl.deviation);
            }
        }
    }
    for (k, v) in &worst {
        println!("{k:<28} {v:.2e}");
    }
}

// ---------------------------------------------------------------------------------------------
// The golden files are self-consistent: what a port compares step by step fits together.

fn floats(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

/// `y = M x` for a matrix stored as `[i, j, v]` triplets with `rows` rows (`transpose`: Mᵀ x).
fn triplet_mul(t: &Value, rows: usize, x: &[f64], transpose: bool) -> Vec<f64> {
    let mut y = vec![0.0; rows];
    for e in t.as_array().unwrap() {
        let (i, j, v) =
            (e[0].as_u64().unwrap() as usize, e[1].as_u64().unwrap() as usize, e[2].as_f64().unwrap());
        if transpose {
            y[j] += v * x[i];
        } else {
            y[i] += v * x[j];
        }
    }
    y
}

fn max_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}

/// golden/README.md, "Porting order": from the golden files alone (the assembled K, R, A, T of
/// `matrices/`, the discrete solution of `results/`), the solution satisfies eq. (23)
/// K u + Aᵀ r = R as a normwise backward error below the certificate's 1e-10 (the
/// documented scale ‖K‖∞‖u‖∞ + max(‖Aᵀ1‖∞, ‖A‖∞)‖r‖∞ + ‖R‖∞), the stored `au` and `g` are
/// A u and T r − A u (eq. 24a) to round-off (10³ ε of max |A u|: a sum of at most 16 products
/// per row), and r ≥ 0, ĝ ≥ 0 to the certificate's sign threshold 1e-9. The element block's
/// stiffness is symmetric and its load vector carries the element's share of the load.
#[test]
fn golden_discrete_solution_satisfies_the_golden_system() {
    for (name, assembled) in golden::MATRICES {
        let res = read_json(&repo_golden().join(format!("results/{name}.json")));
        let mat = read_json(&repo_golden().join(format!("matrices/{name}.json")));
        let d = &res["discrete"];
        let m = &d["model"];
        // u over the free DOFs, in the order of `free_dofs`
        let u_all = floats(&d["u"]);
        let dpn = m["dofs_per_node"].as_u64().unwrap() as usize;
        let u: Vec<f64> = m["free_dofs"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| u_all[p[0].as_u64().unwrap() as usize * dpn + p[1].as_u64().unwrap() as usize])
            .collect();
        assert_eq!(u_all.len(), m["nodes"].as_array().unwrap().len() * dpn, "{name}: u is the full vector");
        let (r, g, au) = (floats(&d["r"]), floats(&d["g"]), floats(&d["au"]));
        assert_eq!(r.len(), m["contact_nodes"].as_array().unwrap().len());
        let e = &mat["element"];
        let ke = e["Ke"].as_array().unwrap();
        for (i, row) in ke.iter().enumerate() {
            for (j, v) in floats(row).iter().enumerate() {
                let vt = ke[j][i].as_f64().unwrap();
                assert!((v - vt).abs() <= 1e-14 * v.abs().max(vt.abs()).max(1.0), "{name}: Ke not symmetric");
            }
        }
        if !assembled {
            continue;
        }
        let s = &mat["assembled"];
        let (nf, nc) = (s["n_free"].as_u64().unwrap() as usize, s["n_contact"].as_u64().unwrap() as usize);
        assert_eq!((nf, nc), (u.len(), r.len()), "{name}");
        let ku = triplet_mul(&s["K"], nf, &u, false);
        let atr = triplet_mul(&s["A"], nf, &r, true);
        let rhs = floats(&s["R"]);
        let res_eq: Vec<f64> = (0..nf).map(|i| ku[i] + atr[i] - rhs[i]).collect();
        let mut k_norm = vec![0.0; nf];
        for t in s["K"].as_array().unwrap() {
            k_norm[t[0].as_u64().unwrap() as usize] += t[2].as_f64().unwrap().abs();
        }
        let mut a_rows = vec![0.0; nc];
        for t in s["A"].as_array().unwrap() {
            a_rows[t[0].as_u64().unwrap() as usize] += t[2].as_f64().unwrap().abs();
        }
        let a_cols = triplet_mul(&s["A"], nf, &vec![1.0; nc], true);
        let scale = max_abs(&k_norm) * max_abs(&u)
            + max_abs(&a_cols).max(max_abs(&a_rows)) * max_abs(&r)
            + max_abs(&rhs);
        let backward = max_abs(&res_eq) / scale;
        assert!(backward <= 1e-10, "{name}: equilibrium backward error {backward:e}");
        let au2 = triplet_mul(&s["A"], nc, &u, false);
        let tr = triplet_mul(&s["T"], nc, &r, false);
        let g_scale = max_abs(&au);
        for i in 0..nc {
            assert!((au2[i] - au[i]).abs() <= 1e3 * f64::EPSILON * g_scale, "{name}: au[{i}]");
            assert!((tr[i] - au[i] - g[i]).abs() <= 1e3 * f64::EPSILON * g_scale, "{name}: g[{i}]");
        }
        let weights = floats(&m["contact_weights"]);
        let gap: Vec<f64> = g.iter().zip(&weights).map(|(g, a)| g / a).collect();
        let r_min = r.iter().copied().fold(f64::INFINITY, f64::min);
        let gap_scale =
            max_abs(&gap).max(au.iter().zip(&weights).map(|(v, a)| (v / a).abs()).fold(0.0, f64::max));
        assert!(r_min >= -1e-9 * max_abs(&r), "{name}: min r {r_min:e}");
        if res["model"]["contact"] == "tensionless" {
            let g_min = gap.iter().copied().fold(f64::INFINITY, f64::min);
            assert!(g_min >= -1e-9 * gap_scale, "{name}: min gap {g_min:e}");
        }
        // the element's load vector carries its share of the load: the w rows of the shape
        // functions are a partition of unity, so Σ Re_w is the point load inside the element
        // (kirchhoff-free-4x4) or p·|Ωe|, the total over the element count (uniform load)
        let re_w: f64 = floats(&e["Re"]).iter().step_by(dpn).sum();
        let total = res["summary"]["total_load"].as_f64().unwrap();
        let elements = res["model"]["elements"].as_f64().unwrap();
        let share = if *name == "kirchhoff-free-4x4" { total } else { total / elements };
        assert!((re_w - share).abs() <= 1e-13 * total.abs(), "{name}: Σ Re_w = {re_w}, expected {share}");
    }
}

/// Issue 27: a port reads the `discrete` block of every result file from golden/README.md
/// alone, so every key of that block and of its ordering block (`discrete.model`) must be
/// described there, in the sections on the files (`results/NAME.json` … the ordering block,
/// before `manifest.json`), as a code span `` `key` ``. Fails when a key is added to the
/// block without its description.
#[test]
fn every_discrete_block_key_is_described_in_the_golden_readme() {
    let readme = std::fs::read_to_string(repo_golden().join("README.md")).unwrap();
    let from = readme.find("### `results/NAME.json`").expect("the results section");
    let to = readme.find("### `manifest.json`").expect("the manifest section");
    let files_part = &readme[from..to];
    let mut missing = Vec::new();
    for entry in std::fs::read_dir(repo_golden().join("results")).unwrap() {
        let path = entry.unwrap().path();
        let doc = read_json(&path);
        let discrete =
            doc["discrete"].as_object().unwrap_or_else(|| panic!("{}: no discrete block", path.display()));
        let model = discrete["model"].as_object().expect("discrete.model");
        for key in discrete.keys().chain(model.keys()) {
            if !files_part.contains(&format!("`{key}`")) {
                missing.push(format!("{}: {key}", path.file_name().unwrap().to_string_lossy()));
            }
        }
    }
    assert!(missing.is_empty(), "keys of the discrete block not described in golden/README.md: {missing:?}");
}
