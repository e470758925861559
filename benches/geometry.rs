//! `cargo bench --bench geometry`: the real-geometry targets of issue 23 — the rows of
//! benches/README.md, section "Raft geometry".
//!
//! 1. `raft-l` (the built-in L-shaped raft, tensionless Winkler, four columns) end to end at
//!    mesh.size = 0.25 m (≈ 1 700 elements) and 0.1 m (≈ 11 000, the active-set path);
//! 2. a 50 × 50 m raft with a 10 × 6 m opening against the 50 × 50 m rectangle, both on
//!    `TENSIONLESS_BENCH_GRID` equal cells a side (default 128; the issue's 512 is
//!    `TENSIONLESS_BENCH_GRID=512` and a Kirchhoff plate, below), the same load per area, whole
//!    analyses, same-run ratio;
//! 3. graded against uniform: raft-l with 0.5 m column footprints meshed by mesh.size = 1 m refined
//!    to 0.0625 m round the columns (benches/scenes/raft-l-columns-graded.toml) against the uniform
//!    0.0625 m mesh (raft-l-columns-uniform.toml): elements, the column deflections and moments,
//!    and the times.
//!
//! Each analysis is run `TENSIONLESS_BENCH_REPEAT` times (default 3) in turn; medians and
//! same-run ratios are printed. Whole analyses in process: `run::run` (model, assembly, solve,
//! certificate, post-processing), as the CLI runs them.
use std::time::Instant;
use tensionless::run::run;
use tensionless::scene::{examples, Scene};

/// The binary's allocator (src/huge_pages.rs), so that in-process times are the CLI's.
#[global_allocator]
static ALLOCATOR: tensionless::huge_pages::HugePages = tensionless::huge_pages::HugePages;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn time(scene: &Scene, repeat: usize) -> (f64, tensionless::result::RunResult) {
    let mut t = Vec::new();
    let mut last = None;
    for _ in 0..repeat {
        let t0 = Instant::now();
        last = Some(run(scene).expect("the bench scene solves"));
        t.push(t0.elapsed().as_secs_f64());
    }
    (median(t), last.expect("repeat ≥ 1"))
}

fn sized(text: &str, size: f64) -> Scene {
    let s = text.replace("size = 0.25", &format!("size = {size}"));
    Scene::from_toml_str(&s).expect("valid")
}

fn square(n: usize, opening: bool, theory: &str, contact: &str) -> Scene {
    let hole = if opening {
        "[[opening]]\noutline = [[20.3125, 21.875], [30.46875, 21.875], [30.46875, 28.125], [20.3125, 28.125]]\n"
    } else {
        ""
    };
    let text = format!(
        r#"schema = 1
title = "50 m raft"
[plate]
theory = "{theory}"
outline = [[0.0, 0.0], [50.0, 0.0], [50.0, 50.0], [0.0, 50.0]]
thickness = 0.8
young = 30e9
poisson = 0.2
{hole}
[mesh]
nx = {n}
ny = {n}
symmetry = "none"
[foundation]
model = "winkler"
modulus = 20e6
contact = "{contact}"
[[load]]
kind = "uniform"
pressure = 10e3
[[load]]
kind = "point"
x = 12.5
y = 12.5
force = 8e6
[[load]]
kind = "point"
x = 37.5
y = 12.5
force = 8e6
"#
    );
    Scene::from_toml_str(&text).expect("valid")
}

fn main() {
    let repeat: usize =
        std::env::var("TENSIONLESS_BENCH_REPEAT").ok().and_then(|v| v.parse().ok()).unwrap_or(3);
    let grid: usize =
        std::env::var("TENSIONLESS_BENCH_GRID").ok().and_then(|v| v.parse().ok()).unwrap_or(128);
    faer::set_global_parallelism(faer::Par::Seq);
    println!("raft geometry benches, {repeat} runs each, medians\n");

    // 1. raft-l
    let text = examples::get("raft-l").expect("built-in");
    println!("| scene | elements | contact nodes | LCP / path | median (s) |");
    println!("|---|---|---|---|---|");
    for size in [0.25, 0.1] {
        let (t, r) = time(&sized(text, size), repeat);
        println!(
            "| raft-l, mesh.size = {size} | {} | {} | {} | {t:.3} |",
            r.model.elements,
            r.model.contact_nodes,
            r.solve.lcp.clone()
        );
    }

    // 2. opening against rectangle, the same grid, each contact law (the two may take different
    // paths: full contact needs no LCP, the coarse level may predict the set)
    let theory = if grid >= 400 { "kirchhoff" } else { "mindlin" };
    for contact in ["tensionless", "bilateral"] {
        let (to, ro) = time(&square(grid, true, theory, contact), repeat);
        let (tr, rr) = time(&square(grid, false, theory, contact), repeat);
        for (what, t, r) in [("with opening", to, &ro), ("rectangle", tr, &rr)] {
            println!(
                "| 50 m raft {what}, {grid}² {theory}, {contact} | {} | {} | {} | {t:.3} |",
                r.model.elements,
                r.model.contact_nodes,
                if r.solve.lcp.is_empty() { "linear solve".to_string() } else { r.solve.lcp.clone() }
            );
        }
        println!("| opening / rectangle ({contact}, same run) | | | | {:.2} |", to / tr);
    }
    println!();

    // 3. graded against uniform
    let graded = Scene::from_file("benches/scenes/raft-l-columns-graded.toml").expect("bench scene");
    let uniform = Scene::from_file("benches/scenes/raft-l-columns-uniform.toml").expect("bench scene");
    let (tg, rg) = time(&graded, repeat);
    let (tu, ru) = time(&uniform, repeat.min(2));
    println!("| column | w graded (mm) | w uniform (mm) | rel. diff | mx graded (kNm/m) | mx uniform | rel. diff |");
    println!("|---|---|---|---|---|---|---|");
    let mut worst: f64 = 0.0;
    for c in ["c1", "c2", "c3", "c4"] {
        let (g, u) = (&rg.probes[c], &ru.probes[c]);
        let (dw, dm) = ((g.w / u.w - 1.0).abs(), (g.mx / u.mx - 1.0).abs());
        worst = worst.max(dw);
        println!(
            "| {c} | {:.5} | {:.5} | {dw:.1e} | {:.2} | {:.2} | {dm:.1e} |",
            g.w * 1e3,
            u.w * 1e3,
            g.mx / 1e3,
            u.mx / 1e3
        );
    }
    println!(
        "\ngraded {} elements, {tg:.3} s; uniform {} elements, {tu:.3} s: element ratio {:.3}, time ratio {:.3}, \
         worst column deflection difference {worst:.1e}",
        rg.model.elements,
        ru.model.elements,
        rg.model.elements as f64 / ru.model.elements as f64,
        tg / tu
    );
}
