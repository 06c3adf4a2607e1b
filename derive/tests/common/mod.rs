//! What several test files share.

use proptest::test_runner::{Config, RngSeed};

/// `cases` cases from a fixed seed, so CI runs the same cases every time; set
/// `PROPTEST_RNG_SEED` and `PROPTEST_CASES` to search further.
pub fn proptest_config(cases: u32, seed: u64) -> Config {
    let default = Config::default();
    let rng_seed = match default.rng_seed {
        RngSeed::Random => RngSeed::Fixed(seed),
        fixed => fixed,
    };
    let cases = if std::env::var_os("PROPTEST_CASES").is_some() {
        default.cases
    } else {
        cases
    };
    Config {
        cases,
        rng_seed,
        ..default
    }
}
