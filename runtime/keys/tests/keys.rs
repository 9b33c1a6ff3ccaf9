//! The stable hash pinned to published and recorded constants (so no Rust release, platform or
//! refactoring can change a digest or a seed silently), the encoding's self-delimiting pieces,
//! and derived seeds.

use atamp_keys::{derive_seed, digest_hex, stable_hash, KeyBytes, KeyWriter, StableHasher};

#[test]
fn the_hash_is_fnv_1a_64_on_its_published_test_vectors() {
    // From the reference implementation's test suite (Fowler, Noll, Vo).
    assert_eq!(stable_hash(b""), 0xcbf2_9ce4_8422_2325);
    assert_eq!(stable_hash(b"a"), 0xaf63_dc4c_8601_ec8c);
    assert_eq!(stable_hash(b"foobar"), 0x8594_4171_f739_67e8);
}

#[test]
fn a_file_digest_is_sixteen_hex_digits_of_the_same_hash() {
    assert_eq!(digest_hex(b""), "cbf29ce484222325");
    assert_eq!(digest_hex(b"foobar"), "85944171f73967e8");
    // The fold the evaluation's model digests were written with before this crate existed.
    let bytes = b"model file bytes";
    let old = bytes
        .iter()
        .fold(0xcbf2_9ce4_8422_2325_u64, |h, b| (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3));
    assert_eq!(digest_hex(bytes), format!("{old:016x}"));
}

#[test]
fn derived_seeds_are_pinned() {
    assert_eq!(derive_seed(0, 0), 9_808_874_869_469_701_221);
    assert_eq!(derive_seed(42, 7), 16_532_379_192_158_078_952);
    assert_eq!(derive_seed(u64::MAX, 1), 6_418_352_043_000_981_436);
    assert_eq!(derive_seed(42, 7), derive_seed(42, 7));
}

#[test]
fn derived_seeds_differ_by_seed_and_by_index() {
    let mut seeds: Vec<u64> = (0..4).flat_map(|s| (0..1000).map(move |i| derive_seed(s, i))).collect();
    seeds.sort_unstable();
    seeds.dedup();
    assert_eq!(seeds.len(), 4000);
    assert_ne!(derive_seed(1, 2), derive_seed(2, 1));
}

#[test]
fn a_key_hashes_as_a_hasher_fed_the_same_writes() {
    let write = |w: &mut dyn KeyWriter| {
        w.write_str("std/base-to");
        w.write_f64(1.5);
    };
    let mut key = KeyBytes::new();
    write(&mut key);
    let mut hasher = StableHasher::new();
    write(&mut hasher);
    assert_eq!(key.stable_hash(), hasher.finish());
    // Length 11 as a u64, the name, then 1.5's bits: recorded once.
    assert_eq!(key.stable_hash(), 11_313_101_994_357_881_036);
    assert_eq!(key.as_bytes().len(), 8 + 11 + 8);
}

#[test]
fn length_prefixes_keep_pieces_apart() {
    let key = |pieces: &[&str]| {
        let mut key = KeyBytes::new();
        pieces.iter().for_each(|p| key.write_str(p));
        key
    };
    assert_ne!(key(&["ab", "c"]), key(&["a", "bc"]));
    let reals = |values: &[&[f64]]| {
        let mut key = KeyBytes::new();
        values.iter().for_each(|v| key.write_f64s(v));
        key
    };
    assert_ne!(reals(&[&[1.0, 2.0], &[]]), reals(&[&[1.0], &[2.0]]));
}

#[test]
fn reals_are_keyed_by_their_bits() {
    let key = |x: f64| {
        let mut key = KeyBytes::new();
        key.write_f64(x);
        key
    };
    assert_eq!(key(0.1 + 0.2), key(0.1 + 0.2));
    assert_ne!(key(0.1 + 0.2), key(0.3));
    assert_ne!(key(0.0), key(-0.0));
}
