//! The project's one stable hash, the canonical byte encoding keys are written in, and the one
//! way seeds are derived from seeds.
//!
//! Everything here is a fixed, published algorithm written out in this crate, never `std`'s
//! `DefaultHasher` (whose algorithm the standard library may change in any release): a digest,
//! a memo key's seed or a derived seed is the same on every machine, build and Rust version, and
//! tests pin them to constants. The family is FNV-1a 64 (see [`fnv`] for why), and it is the only
//! one: file digests, key hashes and seed derivation all go through [`StableHasher`].
//!
//! A hash is never a key on its own: 64 bits can collide. Maps store the canonical bytes
//! ([`KeyBytes`]) and compare them exactly; the hash only seeds what a key's answer draws.

pub mod encode;
pub mod fnv;
pub mod seed;

pub use encode::{KeyBytes, KeyWriter};
pub use fnv::{digest_hex, stable_hash, StableHasher};
pub use seed::derive_seed;
