//! Fuzz target: arbitrary bytes as an estimator model file (a safetensors container with a JSON
//! header), through the readers of runtime/estimator, which take paths: the input is written to
//! one file under the system's temporary folder, made once per process, and read by
//! `read_header`, then by `read_model_file` and `CompiledEstimator::load` against the file's own
//! signature (so that validation goes past the signature check) and against the committed NAMO
//! model's; asserts no panic. No libtorch: runtime/estimator does not link it.

#![no_main]

use std::path::PathBuf;
use std::sync::OnceLock;

use atamp_estimator::{read_header, read_model_file, CompiledEstimator, FeatureSignature};
use libfuzzer_sys::fuzz_target;

/// This process's own file, so that parallel fuzzing jobs do not share it.
fn path() -> &'static PathBuf {
    static PATH: OnceLock<PathBuf> = OnceLock::new();
    PATH.get_or_init(|| {
        let folder = std::env::temp_dir().join(format!("atamp-fuzz-model_file-{}", std::process::id()));
        std::fs::create_dir_all(&folder).unwrap_or_else(|e| panic!("{}: {e}", folder.display()));
        folder.join("model.safetensors")
    })
}

/// The signature of the committed NAMO model, the one a real run expects.
fn namo_signature() -> &'static FeatureSignature {
    static SIGNATURE: OnceLock<FeatureSignature> = OnceLock::new();
    SIGNATURE.get_or_init(|| {
        let committed = concat!(env!("CARGO_MANIFEST_DIR"), "/../domains/namo/results/model.safetensors");
        match read_header(std::path::Path::new(committed)) {
            Ok(header) => header.signature,
            Err(error) => panic!("the committed model does not read: {error}"),
        }
    })
}

fuzz_target!(|bytes: &[u8]| {
    let path = path();
    std::fs::write(path, bytes).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    if let Ok(header) = read_header(path) {
        let _ = read_model_file(path, &header.signature);
        let _ = CompiledEstimator::load(path, &header.signature);
    }
    let _ = CompiledEstimator::load(path, namo_signature());
});
