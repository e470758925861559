//! `cargo bench --bench engine`: the benchmark table of issue 9 (benches/README.md), as
//! criterion medians measured in one run, so that the ratios between rows are same-run ratios.
//!
//! Groups (each a row family of the README; the large Winkler rows are `benches/winkler.rs`,
//! whose runs of seconds each do not fit criterion's ten samples):
//! * `table1`: example 3.1 (the paper's Table 1) end to end by formulations 1, 2 and 3;
//! * `lcp/N`: formulation 2's LCP (P = A K⁻¹ Aᵀ + T, SPD) of the ex33 plate simply supported on
//!   two opposite edges, with N ≈ 1000 / 2000 contact nodes, by Lemke, BPP and clarabel.
//!
//! `TENSIONLESS_BENCH_LCP` (default "1000", add 2000: Lemke ≈ 14 s a run).
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use std::time::Duration;
use tensionless::assembly::System;
use tensionless::formulation::f2;
use tensionless::lcp::{self, Settings, SolverKind};
use tensionless::model::Model;
use tensionless::run::analyse;
use tensionless::scene::{examples, Contact, Edge, FormulationChoice, LcpChoice, Scene, SupportKind};

mod common;
use common::{env_list, ex33};

/// The binary's allocator (src/huge_pages.rs), so that in-process times are the CLI's.
#[global_allocator]
static ALLOCATOR: tensionless::huge_pages::HugePages = tensionless::huge_pages::HugePages;

fn table1(c: &mut Criterion) {
    faer::set_global_parallelism(faer::Par::Seq);
    let base = Scene::from_toml_str(examples::get("ex31").expect("built-in")).expect("valid");
    let mut g = c.benchmark_group("table1");
    g.sample_size(20).warm_up_time(Duration::from_millis(200)).measurement_time(Duration::from_secs(2));
    for (f, choice) in [(1, FormulationChoice::F1), (2, FormulationChoice::F2), (3, FormulationChoice::F3)] {
        let s = base.clone().with_solver(choice, LcpChoice::Lemke);
        g.bench_with_input(BenchmarkId::new("formulation", f), &s, |b, s| {
            b.iter(|| analyse(s).expect("solves"))
        });
    }
    g.finish();
}

fn lcp_solvers(c: &mut Criterion) {
    faer::set_global_parallelism(faer::Par::Seq);
    for nc in env_list("TENSIONLESS_BENCH_LCP", "1000") {
        // contact nodes (n + 1)² ≥ nc
        let n = ((nc as f64).sqrt().ceil() as usize).saturating_sub(1).max(2);
        // two opposite edges simply supported: no rigid mode, so P is SPD (one edge would leave
        // the rotation about it free, and formulation 2's LCP bordered and unsymmetric)
        let s = ex33(n, Contact::Tensionless)
            .with_support(Edge::XMinus, SupportKind::Simple)
            .with_support(Edge::XPlus, SupportKind::Simple);
        let model = Model::new(&s);
        let sys = System::assemble(&model, &s);
        let (lcp, _) = f2::build(&model, &sys).expect("K is SPD with a support");
        let mut g = c.benchmark_group(format!("lcp/{}", lcp.q.len()));
        g.sample_size(10).warm_up_time(Duration::from_millis(1)).measurement_time(Duration::from_secs(1));
        for kind in [SolverKind::Lemke, SolverKind::Bpp, SolverKind::Clarabel] {
            g.bench_function(kind.as_str(), |b| {
                b.iter(|| lcp::solve(&lcp, &Settings::with_solver(kind)).expect("runs"))
            });
        }
        g.finish();
    }
}

criterion_group!(benches, table1, lcp_solvers);
criterion_main!(benches);
