//! `cargo bench --bench half_space`: the half-space rows of benches/README-half-space.md — the
//! dense condensed path against the matrix-free one on the paper's §3.2 scene (`ex32-point-g300`:
//! free slender Kirchhoff plate, central point load, γ = 300, a quarter modelled) meshed N × N
//! (full-plate count, n_c = (N/2 + 1)² contact nodes).
//!
//! One run of each is seconds long, so this harness (as benches/winkler.rs) runs the two in turn
//! (dense, matrix-free, dense, …) `TENSIONLESS_BENCH_REPEAT` times (default 3) and prints the
//! medians, their same-run ratio, the iteration counts and each analysis's stages (stderr).
//! Meshes: `TENSIONLESS_BENCH_HALF_SPACE` (default "62,126": n_c = 1024, 4096); the dense path
//! is skipped above `TENSIONLESS_BENCH_DENSE_MAX` contact nodes (default 5000: its n_c² matrices
//! take 8 n_c² bytes each, 2 GB at 16k). Both rows: the whole [`analyse_on`] (model, assembly,
//! factorization, solve, certificate).
use std::time::Instant;
use tensionless::run::{analyse_on, Analysis, HalfSpacePath, Options};
use tensionless::scene::{examples, Scene};

#[allow(dead_code)] // (ex33: the Winkler benches' scene)
mod common;
use common::env_list;

/// The binary's allocator (src/huge_pages.rs), so that in-process times are the CLI's.
#[global_allocator]
static ALLOCATOR: tensionless::huge_pages::HugePages = tensionless::huge_pages::HugePages;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn g300(n: usize) -> Scene {
    let text = examples::get("ex32-point-g300").expect("built-in scene");
    let text = text.replace("nx = 12", &format!("nx = {n}")).replace("ny = 12", &format!("ny = {n}"));
    let mut s = Scene::from_toml_str(&text).expect("valid scene");
    s.probes.clear();
    s.profiles.clear();
    s
}

fn run(s: &Scene, path: HalfSpacePath, what: &str, n: usize) -> (f64, Analysis) {
    let t = Instant::now();
    let a = analyse_on(s, &Options::default(), path).expect("the half-space plate solves");
    let secs = t.elapsed().as_secs_f64();
    eprintln!("n = {n} {what}: {secs:.3} s, stages {:?}; {}", a.seconds, a.reason);
    (secs, a)
}

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return;
    }
    faer::set_global_parallelism(faer::Par::Seq);
    let repeat = env_list("TENSIONLESS_BENCH_REPEAT", "3").first().copied().unwrap_or(3).max(1);
    let dense_max = env_list("TENSIONLESS_BENCH_DENSE_MAX", "5000").first().copied().unwrap_or(5000);
    println!("| mesh | contact nodes | dense (s) | matrix-free (s) | matrix-free / dense | dense: LCP pivots | matrix-free: active sets, CG iterations |");
    println!("|---|---|---|---|---|---|---|");
    for n in env_list("TENSIONLESS_BENCH_HALF_SPACE", "62,126") {
        let s = g300(n);
        let nc = (n / 2 + 1) * (n / 2 + 1);
        let (mut td, mut tm) = (Vec::new(), Vec::new());
        let (mut pivots, mut iters) = (String::from("—"), String::new());
        for _ in 0..repeat {
            if nc <= dense_max {
                let (secs, a) = run(&s, HalfSpacePath::Dense, "dense", n);
                td.push(secs);
                pivots =
                    a.outcome.as_ref().and_then(|o| o.solution.as_ref()).map_or(0, |s| s.pivots).to_string();
            }
            let (secs, a) = run(&s, HalfSpacePath::MatrixFree, "matrix-free", n);
            tm.push(secs);
            let i = a.matrix_free.as_ref().expect("the matrix-free path was used");
            iters = format!("{}, {}", i.outer, i.inner);
        }
        let m = median(tm);
        let (d, ratio) = if td.is_empty() {
            ("—".to_string(), "—".to_string())
        } else {
            let d = median(td);
            (format!("{d:.3}"), format!("{:.2}", m / d))
        };
        println!("| {n} × {n} (quarter) | {nc} | {d} | {m:.3} | {ratio} | {pivots} | {iters} |");
    }
}
