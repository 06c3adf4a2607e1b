//! The article's similarity of two bar-velocity curves (its eq. 26, corrected): each curve
//! resampled to a fixed number of points over its normalised time, constrained dynamic time
//! warping in a Sakoe–Chiba band, SI = N/(D + N), a permutation test of SI, and a model's
//! curve compared with a measured one region by region.
//!
//! The definitions, pinned so that another implementation gives the same numbers:
//! - resampling: `points` samples at normalised times k/(points − 1), k = 0 … points − 1,
//!   of the series' time span, by linear interpolation between its samples;
//! - cDTW: cells (i, j), 0 ≤ i, j < N, with |i − j| ≤ w, w = ⌊window · N⌋; cost |aᵢ − bⱼ|;
//!   D(0, 0) = |a₀ − b₀|; D(i, j) = |aᵢ − bⱼ| + min(D(i−1, j−1), D(i−1, j), D(i, j−1)) over the
//!   neighbours inside the band (steps (1, 1), (1, 0), (0, 1), each of weight 1); the distance
//!   is D(N−1, N−1) and the path the one that ends there, taking on ties the diagonal, then
//!   (i−1, j), then (i, j−1); its length is its number of cells;
//! - SI = N/(D + N), 1 for identical curves, falling towards 0 as they part (the article
//!   prints (1 − D)/(D + L), which gives 1/L for identical curves: `docs/reproduction.md`);
//! - the permutation test: the second series' resampled values shuffled `shuffles` times
//!   (ChaCha8 from `seed`, Fisher–Yates), SI of each shuffle against the first; p is the share
//!   of the shuffles whose SI is at least the observed one (the observed pair not counted
//!   among them).

mod cdtw;
mod compare;
mod series;

pub use cdtw::{Alignment, cdtw, resample, similarity};
pub use compare::{Comparison, REGIONS, Score, Settings, compare, score};
pub use series::{SeriesError, read_series};

use rand::SeedableRng;
use rand::seq::SliceRandom;

/// A permutation test's outcome.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Permutation {
    pub shuffles: usize,
    pub seed: u64,
    /// How many shuffles had an SI at least the observed one, and their share.
    pub at_least: usize,
    pub p: f64,
}

/// The permutation test of SI(a, b) with `b`'s values shuffled (both resampled already).
pub fn permutation_test(
    a: &[f64],
    b: &[f64],
    band: usize,
    shuffles: usize,
    seed: u64,
) -> Permutation {
    let observed = similarity(cdtw(a, b, band).distance, a.len());
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut shuffled = b.to_vec();
    let mut at_least = 0;
    for _ in 0..shuffles {
        shuffled.shuffle(&mut rng);
        if similarity(cdtw(a, &shuffled, band).distance, a.len()) >= observed {
            at_least += 1;
        }
    }
    Permutation {
        shuffles,
        seed,
        at_least,
        p: if shuffles == 0 {
            f64::NAN
        } else {
            at_least as f64 / shuffles as f64
        },
    }
}
