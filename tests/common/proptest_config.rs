//! The proptest configuration of the spec check, one definition for the unit tests (included by
//! `src/lib.rs` under `cfg(test)`) and the integration tests (`tests/common`, `tests/lcp.rs`).
//!
//! DETERMINISM: every run draws the same cases (a fixed seed), so a red CI run is a regression,
//! not a new draw; `PROPTEST_RNG_SEED=N` draws others and `PROPTEST_CASES=M` changes the count
//! (for example `PROPTEST_RNG_SEED=7 PROPTEST_CASES=5000 cargo test --release --test lcp
//! properties`). Failures found so far are replayed first from the `*.proptest-regressions`
//! files next to the tests.

use proptest::test_runner::{Config, RngSeed};

/// The spec check's seed (the date this configuration was introduced).
pub const SEED: u64 = 20_261_218;

/// `cases` cases (or `PROPTEST_CASES`), the fixed [`SEED`] unless `PROPTEST_RNG_SEED` is set.
pub fn proptest_config(cases: u32) -> Config {
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(cases);
    let mut c = Config { cases, ..Config::default() };
    if std::env::var_os("PROPTEST_RNG_SEED").is_none() {
        c.rng_seed = RngSeed::Fixed(SEED);
    }
    c
}
