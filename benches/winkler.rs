//! `cargo bench --bench winkler`: bilateral against tensionless Winkler solves, each against one
//! sparse Cholesky of the same K, on the paper's example 3.3 plate (free, Mindlin Q8, central
//! point load, symmetry none) meshed N × N — the Winkler rows of benches/README.md.
//!
//! One run of each a few seconds long does not fit criterion's ten samples, so this harness runs
//! the three in turn (Cholesky, bilateral, tensionless, Cholesky, …) `TENSIONLESS_BENCH_REPEAT`
//! times (default 3) and prints the medians and the same-run ratios of the medians, with the
//! active-set iterations and each analysis's stages. Meshes: `TENSIONLESS_BENCH_MESHES`
//! (default "57,115,166": ≈ 30k, 120k, 250k DOFs).
//!
//! Cholesky row: [`f2::PinnedInverse`] — K with its rigid modes pinned (SPD), symbolic analysis,
//! numeric factorization and one refined solve; the bilateral and tensionless rows: the whole
//! [`analyse`] (model, assembly, factorizations, solve, certificate).
use std::time::Instant;
use tensionless::assembly::System;
use tensionless::formulation::f2;
use tensionless::model::Model;
use tensionless::run::analyse;
use tensionless::scene::Contact;

mod common;
use common::{env_list, ex33};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return;
    }
    faer::set_global_parallelism(faer::Par::Seq);
    let repeat = env_list("TENSIONLESS_BENCH_REPEAT", "3").first().copied().unwrap_or(3).max(1);
    println!("| mesh | DOFs | contact nodes | Cholesky of K (s) | bilateral (s) | tensionless (s) | bilateral / Cholesky | tensionless / Cholesky | tensionless / bilateral | active-set iterations |");
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for n in env_list("TENSIONLESS_BENCH_MESHES", "57,115,166") {
        let bil = ex33(n, Contact::Bilateral);
        let ten = ex33(n, Contact::Tensionless);
        let model = Model::new(&bil);
        let sys = System::assemble(&model, &bil);
        let (mut tc, mut tb, mut tt) = (Vec::new(), Vec::new(), Vec::new());
        let mut iterations = 0;
        for _ in 0..repeat {
            let t = Instant::now();
            let x = f2::PinnedInverse::new(&model, &sys).expect("K pinned is SPD").apply(&sys.R);
            tc.push(t.elapsed().as_secs_f64());
            std::hint::black_box(x);
            let t = Instant::now();
            let a = analyse(&bil).expect("the bilateral plate solves");
            tb.push(t.elapsed().as_secs_f64());
            eprintln!("n = {n} bilateral stages: {:?}", a.seconds);
            drop(a);
            let t = Instant::now();
            let a = analyse(&ten).expect("the tensionless plate solves");
            tt.push(t.elapsed().as_secs_f64());
            iterations = a.active_set.as_ref().map_or(0, |i| i.iterations);
            eprintln!("n = {n} tensionless stages: {:?}; {}", a.seconds, a.reason);
        }
        let (c, b, t) = (median(tc), median(tb), median(tt));
        println!(
            "| {n} × {n} | {} | {} | {c:.3} | {b:.3} | {t:.3} | {:.2} | {:.2} | {:.2} | {iterations} |",
            model.n_free,
            model.contact_nodes.len(),
            b / c,
            t / c,
            t / b
        );
    }
}
