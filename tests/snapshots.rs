//! Review snapshots (insta) of every benchmark scene and every golden case: the model sizes,
//! the formulation, the LCP order and pivot count, the summary, the probes, the extremes of
//! every profile column and the contact map, so that any change of engine behaviour shows up
//! as a diff of `tests/snapshots/*.snap` in review.
//!
//! Numbers are printed with at most 6 significant digits and never finer than 1e-7 of the
//! largest magnitude of their field family (deflection, reaction, moment, shear, force), so
//! a value at 1e-3 of its family's maximum keeps 4 digits and round-off around zero prints as
//! `0`. Six digits are far beyond what the meshes resolve physically (the 20 × 20 benchmarks
//! are converged to about three digits), yet far above round-off: the discrete solution is
//! reproducible to ~1e-10 of each family's maximum (measured by solving every case in other
//! units, tests/interface/golden.rs), 1000× below the last printed digit, so a snapshot changes only when
//! the discrete problem or its solution does (a value sitting exactly on a rounding boundary
//! aside). The golden files (`golden/`, `tensionless golden --check`) compare every value to
//! its tolerance; these snapshots are the readable summary of the same runs.
//!
//! Update after an intended change with `INSTA_UPDATE=always cargo test --test snapshots` (or
//! `cargo insta review`), then review the diff.

use serde_json::Value;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use tensionless::golden::{self, Case, Generated, Source};

/// Field family of a result key (the families of golden/README.md).
fn family(key: &str) -> Option<&'static str> {
    Some(match key {
        "w" | "gap" | "max_deflection" | "min_deflection" => "deflection",
        "reaction" | "max_reaction" => "reaction",
        "mx" | "my" | "mxy" => "moment",
        "qx" | "qy" => "shear",
        "total_load" | "total_reaction" | "support_reaction" => "force",
        _ => return None,
    })
}

fn collect_scales(v: &Value, key: &str, out: &mut BTreeMap<&'static str, f64>) {
    match v {
        Value::Object(m) => m.iter().for_each(|(k, e)| collect_scales(e, k, out)),
        Value::Array(a) => a.iter().for_each(|e| collect_scales(e, key, out)),
        Value::Number(n) => {
            if let Some(f) = family(key) {
                let e = out.entry(f).or_insert(0.0);
                *e = e.max(n.as_f64().unwrap_or(0.0).abs());
            }
        }
        _ => {}
    }
}

/// At most 6 significant digits, and no digit finer than 1e-7 of `scale` (the largest
/// magnitude of the value's field family): a value below 1e-7 of it prints as `0`, one at 1e-3
/// of it with 4 digits. Round-off (~1e-10 of the scale) stays 1000× below the last digit.
fn num(v: f64, scale: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    if v == 0.0 || scale <= 0.0 {
        return "0".into();
    }
    let digits = 7 + v.abs().log10().floor() as i64 - scale.log10().floor() as i64;
    if digits <= 0 {
        return "0".into();
    }
    format!("{:.*e}", (digits.min(6) - 1) as usize, v)
}

/// The readable digest of one generated case.
fn digest(g: &Generated) -> String {
    let r = &g.result;
    let v: Value = serde_json::from_str(&g.result_text).unwrap();
    let mut scales = BTreeMap::new();
    collect_scales(&v, "", &mut scales);
    let sc = |key: &str| family(key).and_then(|f| scales.get(f)).copied().unwrap_or(0.0);
    let n = |key: &str, x: f64| num(x, sc(key));
    let mut s = String::new();
    let m = &r.model;
    let _ = writeln!(s, "title: {}", r.title);
    let _ = writeln!(
        s,
        "model: {} / {} / {}, symmetry {}, {} elements, {} nodes, {} dofs, {} contact nodes",
        m.theory, m.foundation, m.contact, m.symmetry, m.elements, m.nodes, m.dofs, m.contact_nodes
    );
    let _ = writeln!(s, "effects: {}", m.effects.join(", "));
    let so = &r.solve;
    let formulation = so.formulation.map_or("none".to_string(), |f| f.to_string());
    let _ = writeln!(
        s,
        "solve: formulation {formulation}, lcp {}, order {}, pivots {}",
        so.lcp, so.lcp_order, so.pivots
    );
    if let Some(doc) = &g.lcp {
        let len = |k: &str| doc[k].as_array().map_or(0, Vec::len);
        let _ = writeln!(
            s,
            "lcp: {} of {} contact nodes with positive reaction, {} degenerate indices",
            len("contact"),
            m.contact_nodes,
            len("degenerate")
        );
    }
    let su = &r.summary;
    let _ = writeln!(s, "summary:");
    for (k, x) in [
        ("max_deflection", su.max_deflection),
        ("min_deflection", su.min_deflection),
        ("max_reaction", su.max_reaction),
        ("total_load", su.total_load),
        ("total_reaction", su.total_reaction),
        ("support_reaction", su.support_reaction),
    ] {
        let _ = writeln!(s, "  {k:<18} {}", n(k, x));
    }
    let _ = writeln!(s, "  {:<18} {}", "contact_area", num(su.contact_area, su.contact_area));
    let _ = writeln!(s, "  {:<18} {}", "contact_fraction", num(su.contact_fraction, 1.0));
    let points: Vec<usize> = su.contact_boundary.iter().map(Vec::len).collect();
    let _ = writeln!(s, "  contact_boundary   {} curves, points {points:?}", points.len());
    let _ = writeln!(s, "probes:");
    for (name, p) in &r.probes {
        let mut line = format!(
            "  {name} ({}, {}): w {} reaction {} gap {} in_contact {} mx {} my {} mxy {}",
            p.x,
            p.y,
            n("w", p.w),
            n("reaction", p.reaction),
            n("gap", p.gap),
            p.in_contact,
            n("mx", p.mx),
            n("my", p.my),
            n("mxy", p.mxy)
        );
        if let (Some(qx), Some(qy)) = (p.qx, p.qy) {
            let _ = write!(line, " qx {} qy {}", n("qx", qx), n("qy", qy));
        }
        let _ = writeln!(s, "{line}");
    }
    let _ = writeln!(s, "profiles (min / max):");
    for (name, p) in &r.profiles {
        let _ = writeln!(s, "  {name} ({} points):", p.x.len());
        for (k, col) in [
            ("w", &p.w),
            ("reaction", &p.reaction),
            ("gap", &p.gap),
            ("mx", &p.mx),
            ("my", &p.my),
            ("mxy", &p.mxy),
        ] {
            let lo = col.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = col.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let _ = writeln!(s, "    {k:<8} {} / {}", n(k, lo), n(k, hi));
        }
    }
    let grid = &r.grid;
    let shaped = if grid.cells.is_empty() { "" } else { ", blank off the plate" };
    let _ = writeln!(
        s,
        "contact map ({} x {} vertices, y up; # contact, . lift-off{shaped}):",
        grid.nx(),
        grid.ny()
    );
    for j in (0..grid.ny()).rev() {
        let row: String = (0..grid.nx())
            .map(|i| match (grid.vertex_on_plate(i, j), grid.in_contact[grid.index(i, j)]) {
                (false, _) => ' ',
                (true, true) => '#',
                (true, false) => '.',
            })
            .collect();
        let _ = writeln!(s, "  {row}");
    }
    s
}

/// The golden case of that name, or the built-in example (benchmarks without golden files).
fn case(name: &'static str) -> Case {
    golden::cases().iter().find(|c| c.name == name).copied().unwrap_or(Case {
        name,
        benchmark: true,
        purpose: "benchmark",
        source: Source::Example(name),
    })
}

fn snapshot(name: &'static str) {
    let c = case(name);
    let scene = c.scene().unwrap_or_else(|e| panic!("{name}: {e}"));
    if !scene.has_cases() {
        let g = golden::generate(&c).unwrap_or_else(|e| panic!("{name}: {e}"));
        insta::assert_snapshot!(name, digest(&g));
        return;
    }
    // a scene with load cases: one snapshot per combination, each solved as its own plain scene
    for combination in scene.effective_combinations() {
        let text: &'static str =
            Box::leak(scene.combination_scene(&combination).to_toml_string().into_boxed_str());
        let plain = Case { source: Source::Toml(text), ..c };
        let g = golden::generate(&plain).unwrap_or_else(|e| panic!("{name} {}: {e}", combination.name));
        insta::assert_snapshot!(format!("{name}.{}", combination.name), digest(&g));
    }
}

macro_rules! snapshots {
    ($($test:ident => $name:expr),* $(,)?) => {
        $(
            #[test]
            fn $test() {
                snapshot($name);
            }
        )*
        /// The names of the snapshot tests above, in order.
        const SNAPSHOTTED: &[&str] = &[$($name),*];
    };
}

snapshots! {
    ex31 => "ex31",
    ex33_center => "ex33-center",
    ex33_xp25 => "ex33-xp25",
    ex33_xp50 => "ex33-xp50",
    ex33_xp75 => "ex33-xp75",
    ex33_xp90 => "ex33-xp90",
    kirchhoff_free_4x4 => "kirchhoff-free-4x4",
    kirchhoff_free_4x4_f1 => "kirchhoff-free-4x4-f1",
    mindlin_lumped_4x4 => "mindlin-lumped-4x4",
    navier_bilateral_8x8 => "navier-bilateral-8x8",
    ex32_uniform_g0_03 => "ex32-uniform-g0.03",
    ex32_uniform_g3 => "ex32-uniform-g3",
    ex32_uniform_g30 => "ex32-uniform-g30",
    ex32_uniform_g300 => "ex32-uniform-g300",
    ex32_uniform_g3016 => "ex32-uniform-g3016",
    ex32_point_g0_03 => "ex32-point-g0.03",
    ex32_point_g3 => "ex32-point-g3",
    ex32_point_g30 => "ex32-point-g30",
    ex32_point_g300 => "ex32-point-g300",
    ex32_point_g3016 => "ex32-point-g3016",
    raft_l => "raft-l",
    raft_opening => "raft-opening",
    kirchhoff_l_graded => "kirchhoff-l-graded",
    mindlin_opening => "mindlin-opening",
    piled_raft => "piled-raft",
    kirchhoff_cap_piles => "kirchhoff-cap-piles",
    piled_raft_wind => "piled-raft-wind",
}

/// Every built-in scene and every golden case has a snapshot test (or is pending), so a new
/// one cannot be forgotten here: the list checked is the one the `snapshots!` macro generated
/// the tests from, not a copy of it.
#[test]
fn every_built_in_scene_is_covered() {
    for (name, _) in tensionless::scene::examples::list() {
        assert!(
            SNAPSHOTTED.contains(name) || golden::PENDING.contains(name),
            "built-in scene {name} has no snapshot and is not pending"
        );
    }
    for c in golden::cases() {
        assert!(SNAPSHOTTED.contains(&c.name), "golden case {} has no snapshot", c.name);
    }
    let mut names = SNAPSHOTTED.to_vec();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), SNAPSHOTTED.len(), "a snapshot is listed twice");
}
