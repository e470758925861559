//! Load cases and combinations (`[[case]]`, `[[combination]]`, src/combinations.rs) and the
//! plate's self-weight (`plate.density`, `gravity`).
//!
//! Scene: tests/data/cases/two_cases.toml — the paper's §3.3 plate (free, side 1, tensionless
//! Winkler k = 0.082944) on an 8 × 8 mesh with two point-load cases, "centre" (P = 1 at the
//! centre) and "offset" (P = 1 at x = 0.25), and two combinations, ULS = 1.35 centre + 1.5
//! offset and offset-only = 1 offset. The offset load lifts part of the plate off, so the
//! problem is genuinely nonlinear.

use tensionless::combinations::{envelope, run_all, CombinationRun, QUANTITIES};
use tensionless::report::RunResult;
use tensionless::run::{run, Options};
use tensionless::scene::{Contact, Load, Scene};

fn two_cases() -> Scene {
    Scene::from_file(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/cases/two_cases.toml")).unwrap()
}

/// The same scene with the given loads as plain `[[load]]`s (no cases).
fn plain(scene: &Scene, loads: Vec<Load>) -> Scene {
    let mut s = scene.clone();
    s.cases.clear();
    s.combinations.clear();
    s.loads = loads;
    s
}

/// Largest |a − b| over every vertex field, probe and summary value, relative to the largest
/// magnitude of the field in `b`.
fn max_relative_difference(a: &RunResult, b: &RunResult) -> f64 {
    let mut worst: f64 = 0.0;
    let mut cmp = |x: &[f64], y: &[f64]| {
        assert_eq!(x.len(), y.len());
        let scale = y.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(f64::MIN_POSITIVE);
        for (p, q) in x.iter().zip(y) {
            worst = worst.max((p - q).abs() / scale);
        }
    };
    let (ga, gb) = (&a.grid, &b.grid);
    for (x, y) in
        [(&ga.w, &gb.w), (&ga.reaction, &gb.reaction), (&ga.mx, &gb.mx), (&ga.my, &gb.my), (&ga.mxy, &gb.mxy)]
    {
        cmp(x, y);
    }
    for (name, p) in &a.probes {
        let q = &b.probes[name];
        cmp(&[p.w, p.reaction, p.mx, p.my, p.mxy], &[q.w, q.reaction, q.mx, q.my, q.mxy]);
    }
    let (sa, sb) = (&a.summary, &b.summary);
    cmp(
        &[sa.max_deflection, sa.min_deflection, sa.max_reaction, sa.total_load, sa.contact_area],
        &[sb.max_deflection, sb.min_deflection, sb.max_reaction, sb.total_load, sb.contact_area],
    );
    worst
}

// Goal: each combination is the same loads run as a plain scene, and the envelope is the
// max/min over those plain runs with the right governing combination.
// Tolerance: 1e-12 relative — the combination's scene is the plain scene (same matrices, same
// pivots), so only round-off in scaling the loads by the factors can differ.
#[test]
fn each_combination_equals_the_plain_scene_and_the_envelope_is_their_extremes() {
    let scene = two_cases();
    let combined = run_all(&scene, &Options::default(), None).unwrap();
    assert_eq!(combined.names(), ["ULS", "offset-only"]);
    let uls = plain(&scene, vec![Load::point(0.0, 0.0, 1.35), Load::point(0.25, 0.0, 1.5)]);
    let offset = plain(&scene, vec![Load::point(0.25, 0.0, 1.0)]);
    let plain_runs = [run(&uls).unwrap(), run(&offset).unwrap()];
    for (c, p) in combined.runs.iter().zip(&plain_runs) {
        let d = max_relative_difference(&c.result, p);
        assert!(d <= 1e-12, "combination {} differs from its plain scene by {d:e}", c.combination.name);
    }
    // envelope per vertex: max/min over the plain runs, governed by the combination attaining it
    let env = &combined.envelope;
    for ((key, field, max), e) in QUANTITIES.iter().zip(&env.vertices) {
        let f = |r: &RunResult| -> Vec<f64> {
            match *field {
                "w" => r.grid.w.clone(),
                "reaction" => r.grid.reaction.clone(),
                "mx" => r.grid.mx.clone(),
                "my" => r.grid.my.clone(),
                _ => r.grid.mxy.clone(),
            }
        };
        let (a, b) = (f(&plain_runs[0]), f(&plain_runs[1]));
        for i in 0..a.len() {
            let want = if *max { a[i].max(b[i]) } else { a[i].min(b[i]) };
            assert!((e.value[i] - want).abs() <= 1e-12 * want.abs().max(1e-300), "{key} at vertex {i}");
            let by = if a[i] == b[i] { 0 } else { usize::from(want != a[i]) };
            let by_value = [a[i], b[i]][e.combination[i]];
            assert!(
                e.combination[i] == by || by_value == want,
                "{key} governed by the wrong combination at {i}"
            );
        }
    }
    // per probe: the centre lifts off under offset-only (w < 0) and is pressed under ULS
    let centre = &env.probes["centre"];
    assert_eq!(centre[0].1, 0, "max w at the centre is ULS's");
    assert_eq!(centre[1].1, 1, "min w at the centre is offset-only's");
    assert!(centre[1].0 < 0.0 && centre[0].0 > 0.0);
    assert_eq!(centre[1].0, combined.runs[1].result.probes["centre"].w);
}

// Goal: show that superposing case results is wrong when the plate lifts off (and right when
// it cannot: a bilateral foundation is linear). Scene: two_cases, ULS = 1.35 centre + 1.5
// offset. Tolerance: the superposition must miss the deflection field by more than 5 % of its
// largest value on the tensionless scene (it misses by tens of percent: the contact zones of
// the cases differ), and match it to 1e-9 on the bilateral one (round-off of two solves).
#[test]
fn superposing_case_results_is_wrong_on_a_lift_off_scene() {
    for (contact, expect_equal) in [(Contact::Tensionless, false), (Contact::Bilateral, true)] {
        let mut scene = two_cases();
        scene.foundation.contact = contact;
        let combined = run_all(&scene, &Options::default(), Some("ULS")).unwrap();
        let uls = &combined.runs[0].result;
        let centre = run(&plain(&scene, vec![Load::point(0.0, 0.0, 1.0)])).unwrap();
        let offset = run(&plain(&scene, vec![Load::point(0.25, 0.0, 1.0)])).unwrap();
        let scale = uls.grid.w.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let miss = (0..uls.grid.w.len())
            .map(|i| (1.35 * centre.grid.w[i] + 1.5 * offset.grid.w[i] - uls.grid.w[i]).abs())
            .fold(0.0f64, f64::max)
            / scale;
        if expect_equal {
            assert!(miss <= 1e-9, "bilateral: superposition should hold, missed by {miss:e}");
        } else {
            assert!(miss > 0.05, "tensionless: superposition should fail, missed by only {miss:e}");
        }
    }
}

// Goal: the envelope of one combination is that combination (no interpolation, no rounding).
#[test]
fn envelope_of_one_combination_is_that_combination() {
    let scene = two_cases();
    let combined = run_all(&scene, &Options::default(), Some("offset-only")).unwrap();
    let runs: Vec<CombinationRun> = combined.runs.clone();
    let env = envelope(&runs);
    assert_eq!(env.vertices[0].value, runs[0].result.grid.w);
    assert_eq!(env.vertices[2].value, runs[0].result.grid.reaction);
    assert!(env.vertices.iter().all(|e| e.combination.iter().all(|&c| c == 0)));
}

// Goal: `plate.density` adds exactly ρ g t · lx ly to the total load, and is the uniform
// pressure ρ g t (same fields as a scene with that [[load]]). Scene: ex33-center with
// ρ = 2.5, g = 9.81 (arbitrary consistent units) besides its point load. Tolerance: the total
// load is a sum of two products (round-off, 4 ε relative); the fields are the same system
// assembled from the same loads, 1e-12.
#[test]
fn self_weight_adds_density_gravity_thickness_area() {
    let text = tensionless::scene::examples::get("ex33-center").unwrap();
    let base = Scene::from_toml_str(text).unwrap();
    let (rho, g) = (2.5, 9.81);
    let with_density = text.replacen("[plate]\n", &format!("[plate]\ndensity = {rho}\n"), 1);
    let with_density = with_density.replacen("[plate]", &format!("gravity = {g}\n\n[plate]"), 1);
    let heavy = Scene::from_toml_str(&with_density).unwrap();
    let p = &base.plate;
    let weight = rho * g * p.thickness * p.lx * p.ly;
    let r = run(&heavy).unwrap();
    let want = 1.0 + weight;
    assert!(
        (r.summary.total_load - want).abs() <= 4.0 * f64::EPSILON * want,
        "{} vs {want}",
        r.summary.total_load
    );
    let explicit = plain(&base, vec![base.loads[0].clone(), Load::uniform(rho * g * p.thickness)]);
    assert_eq!(heavy.self_weight_as_load(), explicit, "the self-weight as an explicit load (used by study)");
    let d = max_relative_difference(&r, &run(&explicit).unwrap());
    assert!(d <= 1e-12, "self-weight differs from the explicit uniform load by {d:e}");
    // the round trip keeps density and gravity
    assert_eq!(Scene::from_toml_str(&heavy.to_toml_string()).unwrap(), heavy);
}

// Goal: the self-weight is a pseudo-case of every combination, factor 1 unless listed.
#[test]
fn self_weight_enters_combinations_with_its_factor() {
    let mut scene = two_cases();
    scene.plate.density = 2.0;
    scene.gravity = 10.0;
    scene.combinations[1].factors.push(("self-weight".into(), 1.35));
    scene.validate().unwrap();
    let w = 2.0 * 10.0 * scene.plate.thickness;
    let combined = run_all(&scene, &Options::default(), None).unwrap();
    let t = |k: usize| combined.runs[k].result.summary.total_load;
    assert!((t(0) - (2.85 + w)).abs() <= 1e-14 * t(0));
    assert!((t(1) - (1.0 + 1.35 * w)).abs() <= 1e-14 * t(1));
}

// Goal: malformed cases and combinations are refused naming the key and the line.
#[test]
fn malformed_cases_and_combinations_are_refused_with_key_and_line() {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/cases/two_cases.toml"))
            .unwrap();
    let cases = [
        (text.replace("centre = 1.35", "centr = 1.35"), "combination[0].factors.centr", "no such case"),
        (text.replace("x = 0.25", "x = 0.75"), "case[1].load[0].x", "inside the plate"),
        (text.replace("name = \"offset\"", "name = \"centre\""), "case[1].name", "duplicate"),
        (
            text.replacen("[[case]]", "[[load]]\nkind = \"uniform\"\npressure = 1.0\n\n[[case]]", 1),
            "load[0]",
            "belongs to a case",
        ),
        (text.replace("[plate]\n", "[plate]\ndensity = 1.0\n"), "gravity", "gravity"),
        (
            text.replace("force = 1.0\n\n[[case]]", "force = 1.0\ncase = 2\n\n[[case]]"),
            "case[0].load[0].case",
            "unknown key",
        ),
    ];
    for (t, key, msg) in cases {
        let e = Scene::from_toml_str(&t).unwrap_err();
        assert_eq!(e.key, key, "{e}");
        assert!(e.message.contains(msg), "{e}");
        if key != "gravity" {
            assert!(e.line.is_some(), "{e}");
        }
    }
    // round trip of a scene with cases and combinations
    let s = two_cases();
    assert_eq!(Scene::from_toml_str(&s.to_toml_string()).unwrap(), s);
}

// Real geometry (issue 23): the combinations of an L-shaped raft on a mesh.size grid share one
// mesh (each case's load points are grid lines of every combination), and the envelope has no
// value off the plate (outside the L's notch), so that the plate's extremes are the runs'
// extremes over the plate.
#[test]
fn combinations_of_an_l_share_one_mesh_and_the_envelope_skips_the_notch() {
    let text = r#"schema = 1
[plate]
theory = "mindlin"
outline = [[0.0, 0.0], [12.0, 0.0], [12.0, 6.0], [6.0, 6.0], [6.0, 12.0], [0.0, 12.0]]
thickness = 0.6
young = 30e9
poisson = 0.2
[mesh]
size = 1.0
[foundation]
model = "winkler"
modulus = 20e6
[[case]]
name = "a"
[[case.load]]
kind = "point"
x = 1.3
y = 1.1
force = 2e6
[[case]]
name = "b"
[[case.load]]
kind = "point"
x = 10.7
y = 2.9
force = 2e6
"#;
    let scene = Scene::from_toml_str(text).unwrap();
    let combined = run_all(&scene, &Options::default(), None).unwrap();
    let grids: Vec<_> = combined.runs.iter().map(|r| (&r.result.grid.xs, &r.result.grid.ys)).collect();
    assert!(grids.windows(2).all(|w| w[0] == w[1]), "one mesh for every combination");
    let g = &combined.runs[0].result.grid;
    assert!(!g.cells.is_empty(), "the L masks the notch");
    let env = &combined.envelope;
    let min_w = QUANTITIES.iter().position(|q| q.0 == "min_w").unwrap();
    for (i, v) in env.vertices[min_w].value.iter().enumerate() {
        assert_eq!(v.is_nan(), !g.vertex_on_plate(i % g.nx(), i / g.nx()), "vertex {i}");
    }
    let lowest =
        env.vertices[min_w].value.iter().copied().filter(|v| !v.is_nan()).fold(f64::INFINITY, f64::min);
    let runs_lowest =
        combined.runs.iter().map(|r| r.result.summary.min_deflection).fold(f64::INFINITY, f64::min);
    assert_eq!(lowest, runs_lowest);
    // the JSON holds null there, and parses
    let json: serde_json::Value = serde_json::from_str(&combined.to_json_string()).unwrap();
    assert!(json["envelope"]["vertices"]["min_w"]["value"].as_array().unwrap().iter().any(|v| v.is_null()));
}
