//! `cargo bench --bench winkler`: bilateral against tensionless Winkler solves, each against one
//! sparse Cholesky of the same K, on the paper's example 3.3 plate (free, Mindlin Q8, central
//! point load, symmetry none) meshed N × N — the Winkler rows of benches/README.md.
//!
//! One run of each a few seconds long does not fit criterion's ten samples, so this harness runs
//! them in turn (the nested-dissection floors, bilateral, tensionless, the floors, …)
//! `TENSIONLESS_BENCH_REPEAT` times (default 3), then the AMD floor as often on its own (its
//! large factor slowed whatever ran after it), and prints the medians and the same-run ratios
//! of the medians, with the active-set iterations and each analysis's stages. Meshes:
//! `TENSIONLESS_BENCH_MESHES` (default "57,115,166": ≈ 30k, 120k, 250k DOFs).
//!
//! Cholesky rows: [`f2::PinnedInverse`] — K with its rigid modes pinned (SPD), symbolic analysis
//! (faer's AMD), numeric factorization and one refined solve; and the same pinned K factorized
//! by [`Ldlt::with_anchors_stacked`] under the engine's nested-dissection ordering (the
//! system's, `System::plate_order`, as the bilateral factorization reads it; K read in place),
//! with one solve ("K, ND": the floor the saddle factorization is compared with), whole on one
//! core and, as the engine factorizes matrices this large, by the halves of the ordering's first
//! cut on two cores (src/factorization/halves.rs). The bilateral and tensionless rows: the whole
//! [`analyse`] (model, assembly, factorizations, solve, certificate).
use std::time::Instant;
use tensionless::assembly::System;
use tensionless::factorization::{Anchors, Ldlt, LeadOrder, LeadOrdering, Stacked};
use tensionless::formulation::f2;
use tensionless::formulation::{contact_w_dofs, pick_pins};
use tensionless::model::Model;
use tensionless::run::analyse;
use tensionless::scene::Contact;

mod common;
use common::{env_list, ex33};

/// The binary's allocator (src/huge_pages.rs), so that in-process times are the CLI's.
#[global_allocator]
static ALLOCATOR: tensionless::huge_pages::HugePages = tensionless::huge_pages::HugePages;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// One factorization of K with its rigid modes pinned, ordered by nested dissection, and one
/// solve with the load; K read in place, as the saddle matrix reads it ([`Stacked`]). `halves`:
/// as the engine factorizes a matrix this large, by the two halves of the ordering's first cut
/// on two cores (src/factorization/halves.rs); else whole, on one core.
fn cholesky_nd(model: &Model, sys: &System, halves: bool) -> Vec<f64> {
    let pins = pick_pins(&model.rigid_modes, &contact_w_dofs(model));
    let nf = sys.K.nrows;
    let mut is_pin = vec![false; nf];
    pins.iter().for_each(|&p| is_pin[p] = true);
    let pin_diag: Vec<(usize, usize, f64)> = pins.iter().map(|&p| (p, p, 1.0)).collect();
    let parts: [&[(usize, usize, f64)]; 1] = [&pin_diag];
    let k = Stacked { n: nf, lead: Some(&sys.K), skip: &is_pin, parts: &parts };
    // the system's ordering of K (System::plate_ordering), as the bilateral factorization reads
    // it; without its first cut, the matrix is factorized whole
    let mut ordering: LeadOrdering = (*sys.plate_ordering(model)).clone();
    if !halves {
        ordering.halves = None;
    }
    let f = Ldlt::with_anchors_stacked(
        k,
        Anchors { n_lead: nf, rows: &[], order: LeadOrder::Given(&ordering) },
        "K pinned",
    )
    .expect("K pinned is SPD");
    let mut b = faer::Mat::from_fn(nf, 1, |i, _| if is_pin[i] { 0.0 } else { sys.R[i] });
    f.solve_mat(&mut b);
    (0..nf).map(|i| b[(i, 0)]).collect()
}

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return;
    }
    faer::set_global_parallelism(faer::Par::Seq);
    let repeat = env_list("TENSIONLESS_BENCH_REPEAT", "3").first().copied().unwrap_or(3).max(1);
    println!("| mesh | DOFs | contact nodes | Cholesky of K, AMD (s) | K, ND, one core (s) | K, ND, halves (s) | bilateral (s) | tensionless (s) | bilateral / K one core | bilateral / K halves | tensionless / K one core | tensionless / K halves | tensionless / bilateral | active-set iterations |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for n in env_list("TENSIONLESS_BENCH_MESHES", "57,115,166") {
        let bil = ex33(n, Contact::Bilateral);
        let ten = ex33(n, Contact::Tensionless);
        let model = Model::new(&bil);
        let sys = System::assemble(&model, &bil);
        let (mut tc, mut tn, mut th, mut tb, mut tt) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let mut iterations = 0;
        for _ in 0..repeat {
            let t = Instant::now();
            std::hint::black_box(cholesky_nd(&model, &sys, false));
            tn.push(t.elapsed().as_secs_f64());
            let t = Instant::now();
            std::hint::black_box(cholesky_nd(&model, &sys, true));
            th.push(t.elapsed().as_secs_f64());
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
        // the AMD factorization last, in a loop of its own: its factor (77 M entries at 100²)
        // left the allocator and the huge pages in a state that slowed every analysis after it
        // by 0.1 s at 100² when it ran in the same loop (bilateral 0.558 against 0.426 s)
        for _ in 0..repeat {
            let t = Instant::now();
            let x = f2::PinnedInverse::new(&model, &sys).expect("K pinned is SPD").apply(&sys.R);
            tc.push(t.elapsed().as_secs_f64());
            std::hint::black_box(x);
        }
        let (c, nd, h, b, t) = (median(tc), median(tn), median(th), median(tb), median(tt));
        println!(
            "| {n} × {n} | {} | {} | {c:.3} | {nd:.3} | {h:.3} | {b:.3} | {t:.3} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {iterations} |",
            model.n_free,
            model.contact_nodes.len(),
            b / nd,
            b / h,
            t / nd,
            t / h,
            t / b
        );
    }
}
