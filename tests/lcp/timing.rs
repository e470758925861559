//! Ad-hoc timing of Lemke and BPP on random SPD LCPs (not a timed test: `#[ignore]`d, run with
//! `cargo test --release --test lcp timing -- --ignored --nocapture`).
//!
//! Data: `M = AᵀA/n + 0.1·I`, `A` and `q` uniform in [-1, 1) (SplitMix64, seed 7).
#![allow(clippy::needless_range_loop)]
use crate::lcp_support;
use lcp_support::{random_spd, Rng};
use tensionless::lcp::{self, Lcp, Settings, SolverKind, Status};

#[test]
#[ignore]
fn timing_random_spd() {
    faer::set_global_parallelism(faer::Par::Seq);
    for n in [500, 1000] {
        let mut rng = Rng(7);
        let m = random_spd(n, 0.1, &mut rng);
        let q: Vec<f64> = (0..n).map(|_| rng.sym()).collect();
        let lcp = Lcp::new(m, q).unwrap();
        for kind in [SolverKind::Lemke, SolverKind::Bpp] {
            let sol = lcp::solve(&lcp, &Settings::with_solver(kind)).unwrap();
            assert_eq!(sol.status, Status::Solved);
            println!(
                "n = {n:5} {:6}: {:8.4} s, {:4} pivots/iterations, relative error {:.1e}",
                kind.as_str(),
                sol.info.seconds,
                sol.pivots,
                sol.certificate.relative_error
            );
        }
    }
}
