//! The canonical byte encoding of keys: fixed-width little-endian integers, reals as their bit
//! patterns, strings and sequences with a length prefix, so that two different sequences of
//! writes never give the same bytes. [`KeyBytes`] keeps the bytes (a map key compared exactly);
//! [`crate::StableHasher`] hashes the same writes without keeping them.

use crate::fnv::stable_hash;

/// Something canonical pieces are written to: the one required method takes raw bytes, every
/// other writes a self-delimiting piece through it.
pub trait KeyWriter {
    /// Writes `bytes` as they are, with no length: for a whole file, or a piece of fixed width.
    fn write_bytes(&mut self, bytes: &[u8]);

    /// Writes one byte: an enum's variant tag.
    fn write_u8(&mut self, value: u8) {
        self.write_bytes(&[value]);
    }

    /// Writes a `u64` as 8 little-endian bytes.
    fn write_u64(&mut self, value: u64) {
        self.write_bytes(&value.to_le_bytes());
    }

    /// Writes a `usize` as a `u64`, so keys are the same on 32- and 64-bit machines.
    fn write_usize(&mut self, value: usize) {
        self.write_u64(value as u64);
    }

    /// Writes a truth value as one byte, 0 or 1.
    fn write_bool(&mut self, value: bool) {
        self.write_u8(u8::from(value));
    }

    /// Writes a real as its IEEE-754 bit pattern: `0.0` and `-0.0` differ, which costs at most a
    /// memo miss, never a wrong answer, since builtins compute on the bits.
    fn write_f64(&mut self, value: f64) {
        self.write_u64(value.to_bits());
    }

    /// Writes a string as its byte length, then its UTF-8 bytes.
    fn write_str(&mut self, value: &str) {
        self.write_usize(value.len());
        self.write_bytes(value.as_bytes());
    }

    /// Writes reals as their count, then each one's bit pattern.
    fn write_f64s(&mut self, values: &[f64]) {
        self.write_usize(values.len());
        values.iter().for_each(|x| self.write_f64(*x));
    }
}

/// A key's canonical bytes: equal keys are equal bytes, so a map over them is exact, and
/// [`KeyBytes::stable_hash`] is the same on every machine and Rust version.
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct KeyBytes {
    bytes: Vec<u8>,
}

impl KeyBytes {
    /// An empty key.
    pub fn new() -> KeyBytes {
        KeyBytes::default()
    }

    /// The bytes written so far.
    pub fn as_bytes(&self) -> &[u8] {
        &self.bytes
    }

    /// The stable hash (FNV-1a 64) of the bytes, the same as a [`crate::StableHasher`] fed the
    /// same writes.
    pub fn stable_hash(&self) -> u64 {
        stable_hash(&self.bytes)
    }
}

impl KeyWriter for KeyBytes {
    fn write_bytes(&mut self, bytes: &[u8]) {
        self.bytes.extend_from_slice(bytes);
    }
}
