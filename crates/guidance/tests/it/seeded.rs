//! The proptest configuration of these tests: a fixed seed, so that CI tests the same
//! inputs on every run.

use proptest::test_runner::{Config, RngSeed};

/// `cases` cases from a fixed seed (no flaky CI) and no regression files written into the
/// source tree; `PROPTEST_RNG_SEED=<u64>` (and `PROPTEST_CASES=<n>`) explore other inputs.
pub fn config(cases: u32) -> Config {
    let default = Config::default();
    let rng_seed = match default.rng_seed {
        RngSeed::Random => RngSeed::Fixed(0x5eed_2026),
        fixed => fixed,
    };
    Config {
        cases,
        rng_seed,
        failure_persistence: None,
        ..default
    }
}
