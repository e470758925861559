//! `cargo bench --bench piles`: the columns-and-piles target of issue 24 — the rows of
//! benches/README.md, section "Columns and piles (issue 24)".
//!
//! The scene is benches/scenes/piled-raft-30.toml: a 30 × 30 m Mindlin raft (0.8 m), 36 columns
//! on footprints with base moments, two walls, 100 compression-only piles, tensionless Winkler
//! soil; at mesh.size = 0.25 m (120 × 120 elements) the issue asks for < 2 s end to end.
//!
//! 1. the piled raft end to end at each mesh.size of `TENSIONLESS_BENCH_SIZES` (default
//!    `0.5,0.25,0.125`; 0.25 is the issue's), with the active-set iterations of the fine mesh
//!    and of each coarse level that predicted its first contact set (grid sequencing, the
//!    default path);
//! 2. the same raft with the piles removed (soil alone: the same loads and the same mesh, the
//!    pile heads kept as grid lines), run in turn with it: the same-run ratio of what the piles
//!    cost;
//! 3. both again from the bilateral start (`Options::coarse_start = false`): the active-set
//!    iteration count without the coarse prediction (the measure of "mesh-independent" in
//!    benches/README.md's Winkler table), and the same-run ratio of what the prediction saves.
//!
//! Also printed: the stage medians of `solve.seconds` and `solve.active_set` (where the time
//! goes) and the coarse levels of each piled run (their elements against the fine mesh's).
//!
//! Each analysis is run `TENSIONLESS_BENCH_REPEAT` times (default 3), the four variants of a
//! mesh in turn (piles and soil alone, each by both starts); medians and same-run ratios are
//! printed as markdown tables, never asserted. Whole analyses in process, as
//! `tensionless run SCENE --json` runs them (`run::run_with` with the command line's options:
//! model, assembly, coarse levels, solve, certificate, post-processing). The default sizes take
//! about 3 minutes on a quiet 2-core machine, most of it the 0.125 m rows (521k DOFs, the
//! bilateral start ≈ 20–25 s a run).
use std::time::Instant;
use tensionless::result::RunResult;
use tensionless::run::{run_with, Options};
use tensionless::scene::Scene;

/// The binary's allocator (src/huge_pages.rs), so that in-process times are the CLI's.
#[global_allocator]
static ALLOCATOR: tensionless::huge_pages::HugePages = tensionless::huge_pages::HugePages;

const SCENE: &str = "benches/scenes/piled-raft-30.toml";

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The mesh.size values of `TENSIONLESS_BENCH_SIZES` (comma-separated), else 0.5, 0.25, 0.125.
fn sizes() -> Vec<f64> {
    std::env::var("TENSIONLESS_BENCH_SIZES")
        .unwrap_or_else(|_| "0.5,0.25,0.125".into())
        .split(',')
        .filter_map(|s| s.trim().parse().ok())
        .filter(|h: &f64| *h > 0.0)
        .collect()
}

/// The bench scene at mesh.size `h`, with its piles or without them (soil alone: the same loads,
/// and the pile heads pinned as grid lines so that the mesh is the same).
fn scene(base: &Scene, h: f64, piles: bool) -> Scene {
    let mut s = base.clone();
    s.mesh.size = Some(h);
    if !piles {
        s.mesh.pinned = s.piles.iter().map(|p| p.at).collect();
        s.piles.clear();
    }
    s.validate().expect("the bench scene stays valid");
    s
}

/// One analysis, timed from outside (`run_with`'s own `solve.seconds.total` is the same clock
/// started a few instructions later).
fn once(scene: &Scene, options: &Options) -> (f64, RunResult) {
    let t0 = Instant::now();
    let r = run_with(scene, options).expect("the bench scene solves");
    (t0.elapsed().as_secs_f64(), r)
}

/// The active-set iterations: the fine mesh's, then each coarse level's (coarsest last, as
/// `nx×ny: iterations`).
fn iterations(r: &RunResult) -> String {
    match &r.solve.active_set {
        None => format!("— ({})", if r.solve.lcp.is_empty() { "linear solve" } else { &r.solve.lcp }),
        Some(a) => {
            let levels: Vec<String> = a
                .coarse_levels
                .iter()
                .rev()
                .map(|l| format!("{}×{}: {}", l.nx, l.ny, l.iterations))
                .collect();
            if levels.is_empty() {
                format!("{}", a.iterations)
            } else {
                format!("{} ({})", a.iterations, levels.join(", "))
            }
        }
    }
}

fn infeasible(r: &RunResult) -> String {
    r.solve.active_set.as_ref().map_or("—".into(), |a| format!("{:?}", a.infeasible))
}

fn lifted(r: &RunResult) -> String {
    if r.piles.is_empty() {
        return "—".into();
    }
    let n = r.piles.values().filter(|p| !p.active).count();
    format!("{n} of {}", r.piles.len())
}

/// A stage's seconds in a result.
type Stage = (&'static str, fn(&RunResult) -> f64);

/// The stage medians of several runs.
fn stage_medians(runs: &[RunResult]) -> Vec<(&'static str, f64)> {
    let pick: [Stage; 9] = [
        ("assemble", |r| r.solve.seconds.assemble),
        ("coarse levels (warm_start)", |r| r.solve.seconds.warm_start),
        ("factorize (bilateral)", |r| r.solve.seconds.factorize),
        ("lcp", |r| r.solve.seconds.lcp),
        ("— of which fine factorizations and bordered updates", |r| {
            r.solve.active_set.as_ref().map_or(0.0, |a| a.factor_seconds)
        }),
        ("— of which fine solves", |r| r.solve.active_set.as_ref().map_or(0.0, |a| a.solve_seconds)),
        ("certificate", |r| r.solve.seconds.certificate),
        ("post", |r| r.solve.seconds.post),
        ("total", |r| r.solve.seconds.total),
    ];
    pick.iter().map(|(name, f)| (*name, median(runs.iter().map(f).collect()))).collect()
}

fn main() {
    let repeat: usize =
        std::env::var("TENSIONLESS_BENCH_REPEAT").ok().and_then(|v| v.parse().ok()).unwrap_or(3).max(1);
    faer::set_global_parallelism(faer::Par::Seq);
    // the command line's options for `tensionless run SCENE --json` (no --out: no node grid)
    let options = Options { node_grid: false, quiet: true, ..Options::default() };
    let bilateral = Options { coarse_start: false, ..options };
    let base = Scene::from_file(SCENE).expect("bench scene");
    println!("piled raft 30 × 30 m ({SCENE}), {repeat} runs each, medians\n");

    // every mesh: [piles, soil alone] × [coarse start, bilateral start], in turn
    struct Row {
        h: f64,
        /// median seconds, in the order of `variants`
        t: [f64; 4],
        /// each variant's runs
        runs: [Vec<RunResult>; 4],
    }
    let variants = [(true, &options), (false, &options), (true, &bilateral), (false, &bilateral)];
    let mut rows = Vec::new();
    for h in sizes() {
        let scenes = [scene(&base, h, true), scene(&base, h, false)];
        let mut times: [Vec<f64>; 4] = Default::default();
        let mut runs: [Vec<RunResult>; 4] = Default::default();
        for _ in 0..repeat {
            for (v, (piles, opts)) in variants.iter().enumerate() {
                let (t, r) = once(&scenes[usize::from(!*piles)], opts);
                times[v].push(t);
                runs[v].push(r);
            }
        }
        let t = times.map(median);
        rows.push(Row { h, t, runs });
    }
    let last = |row: &Row, v: usize| -> RunResult { row.runs[v].last().expect("repeat ≥ 1").clone() };

    // 1 and 2: the default path, with piles and without
    println!(
        "| mesh.size (m) | elements | DOFs | contact nodes + piles | piles lifted off | contact fraction | \
         active-set iterations, fine (coarse levels) | infeasible nodes | factorizations + updates | \
         with piles (s) | soil alone (s) | piles / soil alone |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    for row in &rows {
        let r = last(row, 0);
        let a = r.solve.active_set.as_ref();
        println!(
            "| {} | {} | {} | {} + {} | {} | {:.4} | {} | {} | {} | {:.3} | {:.3} | {:.2} |",
            row.h,
            r.model.elements,
            r.model.dofs,
            r.model.contact_nodes,
            r.model.piles.unwrap_or(0),
            lifted(&r),
            r.summary.contact_fraction,
            iterations(&r),
            infeasible(&r),
            a.map_or("—".into(), |a| format!("{} + {}", a.factorizations, a.updates)),
            row.t[0],
            row.t[1],
            row.t[0] / row.t[1]
        );
    }
    println!("\nsoil alone (the same loads, no piles):\n");
    println!(
        "| mesh.size (m) | elements | contact fraction | active-set iterations, fine (coarse levels) | \
         infeasible nodes | max deflection (mm) |"
    );
    println!("|---|---|---|---|---|---|");
    for row in &rows {
        let r = last(row, 1);
        println!(
            "| {} | {} | {:.4} | {} | {} | {:.2} |",
            row.h,
            r.model.elements,
            r.summary.contact_fraction,
            iterations(&r),
            infeasible(&r),
            r.summary.max_deflection * 1e3
        );
    }

    // where the time goes (`solve.seconds`, `solve.active_set`), medians stage by stage
    println!("\nstages (s; medians of each stage, so they need not add up to the total):\n");
    let stages: Vec<(String, Vec<(&str, f64)>)> = rows
        .iter()
        .flat_map(|row| {
            [(0, "piles"), (1, "soil alone")]
                .map(|(v, what)| (format!("mesh.size {}, {what}", row.h), stage_medians(&row.runs[v])))
        })
        .collect();
    let header: Vec<&str> = stages.iter().map(|(h, _)| h.as_str()).collect();
    println!("| stage | {} |", header.join(" | "));
    println!("|---|{}", "---|".repeat(stages.len()));
    let names: Vec<&str> = stages.first().map_or(Vec::new(), |(_, s)| s.iter().map(|(n, _)| *n).collect());
    for (i, name) in names.iter().enumerate() {
        let cells: Vec<String> = stages.iter().map(|(_, s)| format!("{:.3}", s[i].1)).collect();
        println!("| {name} | {} |", cells.join(" | "));
    }

    // the coarse levels of grid sequencing: each mesh.size doubled, the forced grid lines kept
    println!(
        "\ncoarse levels of the piled raft (its last run; seconds cumulative, coarser levels included):\n"
    );
    println!("| mesh.size (m) | fine elements | level | elements | / fine | iterations | s |");
    println!("|---|---|---|---|---|---|---|");
    for row in &rows {
        let r = last(row, 0);
        let fine = r.model.elements;
        for l in r.solve.active_set.iter().flat_map(|a| a.coarse_levels.iter().rev()) {
            let e = l.nx * l.ny;
            println!(
                "| {} | {fine} | {}×{} | {e} | {:.2} | {} | {:.3} |",
                row.h,
                l.nx,
                l.ny,
                e as f64 / fine as f64,
                l.iterations,
                l.seconds
            );
        }
    }

    // 3. from the bilateral start (no coarse prediction)
    println!("\nfrom the bilateral start (coarse_start = false), against the default path (same run):\n");
    println!(
        "| mesh.size (m) | piles | active-set iterations | infeasible nodes | factorizations + updates | \
         bilateral start (s) | default path (s) | bilateral start / default |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for row in &rows {
        for (v, what) in [(2, "100"), (3, "none")] {
            let r = last(row, v);
            let a = r.solve.active_set.as_ref();
            println!(
                "| {} | {what} | {} | {} | {} | {:.3} | {:.3} | {:.2} |",
                row.h,
                iterations(&r),
                infeasible(&r),
                a.map_or("—".into(), |a| format!("{} + {}", a.factorizations, a.updates)),
                row.t[v],
                row.t[v - 2],
                row.t[v] / row.t[v - 2]
            );
        }
    }
}
