//! FNV-1a 64, the project's stable hash: [`stable_hash`] of bytes, [`StableHasher`] to feed it
//! piece by piece, and [`digest_hex`] for file digests.
//!
//! Why FNV-1a 64 and not a stronger mix: it is published (Fowler, Noll and Vo; the test vectors
//! in this crate's tests come from the reference implementation), five lines long, and already
//! what the evaluation's model digests were written with, so switching those to this crate keeps
//! the digest of identical bytes unchanged. Its weakness, little avalanche into the low bits,
//! does not matter here: every hash that seeds randomness goes through `ChaCha8Rng::seed_from_u64`,
//! which expands any `u64` through PCG32 into a ChaCha key, so distinct hashes give independent
//! streams; what the project needs is that hashes be stable and rarely equal, and keys never
//! rely on them being distinct (see [`crate::KeyBytes`]).

use crate::encode::KeyWriter;

/// FNV-1a 64's offset basis: the hash of no bytes.
const OFFSET_BASIS: u64 = 0xcbf2_9ce4_8422_2325;

/// FNV-1a 64's prime, 2^40 + 2^8 + 0xb3.
const PRIME: u64 = 0x0100_0000_01b3;

/// A running FNV-1a 64 hash. Deliberately not a `std::hash::Hasher`: `Hash` implementations
/// write platform-sized integers and unspecified separators, so a value's `Hash` is not a stable
/// encoding; callers write canonical pieces through [`KeyWriter`] instead.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StableHasher {
    state: u64,
}

impl StableHasher {
    /// A hasher that has seen no bytes.
    pub const fn new() -> StableHasher {
        StableHasher { state: OFFSET_BASIS }
    }

    /// The hash of every byte written so far.
    pub const fn finish(&self) -> u64 {
        self.state
    }
}

impl Default for StableHasher {
    fn default() -> Self {
        StableHasher::new()
    }
}

impl KeyWriter for StableHasher {
    fn write_bytes(&mut self, bytes: &[u8]) {
        for byte in bytes {
            self.state = (self.state ^ u64::from(*byte)).wrapping_mul(PRIME);
        }
    }
}

/// The FNV-1a 64 hash of `bytes`.
pub fn stable_hash(bytes: &[u8]) -> u64 {
    let mut hasher = StableHasher::new();
    hasher.write_bytes(bytes);
    hasher.finish()
}

/// The FNV-1a 64 digest of `bytes` as 16 lowercase hex digits (a file's digest: pass its bytes).
pub fn digest_hex(bytes: &[u8]) -> String {
    format!("{:016x}", stable_hash(bytes))
}
