//! A fixed-seed slice of the differential fuzzer (`tensionless fuzz`, docs/robustness.md
//! "Differential fuzzer"): 200 random small scenes (2 … 4 elements per side, to stay within a
//! minute on two cores), each solved by formulations 1, 2, 3 × Lemke, BPP in two unit systems.
//! No run may panic, no certified answer may miss the global balance, and every scene must
//! agree (all certified with the same fields, or all refused with the same error class).

use tensionless::fuzz::{self, FuzzOptions, GenOptions};

#[test]
fn fuzz_slice_agrees_and_balances() {
    faer::set_global_parallelism(faer::Par::Seq);
    let opts = FuzzOptions {
        scenes: 200,
        seed: 20261217,
        gen: GenOptions { max_elements: 4 },
        threads: 2,
        shrink: 0,
        out: None,
        progress: false,
    };
    let s = fuzz::with_quiet_panics(|| fuzz::campaign(&opts)).expect("nothing is written");
    println!("{}", s.text());
    assert_eq!(s.scenes, 200);
    assert_eq!(s.panic, 0, "panics:\n{}", s.text());
    assert_eq!(s.off_balance, 0, "certified answers off balance:\n{}", s.text());
    assert_eq!(s.disagree, 0, "disagreements:\n{}", s.text());
}

/// The generator is reproducible and produces valid scenes, and the unit change is consistent
/// (a cheap check that always runs).
#[test]
fn generator_is_reproducible_and_valid() {
    for i in 0..200 {
        let seed = fuzz::gen::scene_seed(7, i);
        let a = fuzz::generate(seed, &GenOptions::default());
        let b = fuzz::generate(seed, &GenOptions::default());
        assert_eq!(a, b);
        a.validate().expect("generated scenes are valid");
        assert!((2..=12).contains(&a.mesh.nx) && (2..=12).contains(&a.mesh.ny));
        let scaled = fuzz::rescale(&a, fuzz::Units::random(seed));
        scaled.validate().expect("rescaled scenes are valid");
        // the text form round-trips, so a finding file reproduces the scene
        let text = a.to_toml_string();
        assert_eq!(tensionless::scene::Scene::from_toml_str(&text).expect("parses"), a.normalized());
    }
}
