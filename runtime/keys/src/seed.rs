//! Seeds derived from seeds: the `index`-th independent stream of a seeded computation
//! (candidate `i` of a decision, state `s` of a dataset, trial `t` of an evaluation).

use crate::encode::KeyWriter;
use crate::fnv::StableHasher;

/// The seed of stream `index` under `seed`: the stable hash of the two as 8 little-endian bytes
/// each. Distinct pairs give distinct seeds but for a 2^-64 chance, and every consumer seeds
/// ChaCha8 from it, so adjacent indices give unrelated streams.
pub fn derive_seed(seed: u64, index: u64) -> u64 {
    let mut hasher = StableHasher::new();
    hasher.write_u64(seed);
    hasher.write_u64(index);
    hasher.finish()
}
