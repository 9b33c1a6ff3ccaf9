//! Fuzz target: arbitrary bytes as a dataset part and as a dataset manifest, read by the
//! readers `atamp train` and a resumed `atamp datagen` use (`DatasetPart::read`,
//! `Manifest::read`, `read_dataset`), which take paths: the input is written to one folder under
//! the system's temporary folder, made once per process; asserts no panic.

#![no_main]

use std::path::PathBuf;
use std::sync::OnceLock;

use atamp_experiment::dataset::{part_path, read_dataset, DatasetPart, Manifest, MANIFEST_FILE};
use libfuzzer_sys::fuzz_target;

/// This process's own folder, so that parallel fuzzing jobs do not share files.
fn folder() -> &'static PathBuf {
    static FOLDER: OnceLock<PathBuf> = OnceLock::new();
    FOLDER.get_or_init(|| {
        let folder = std::env::temp_dir().join(format!("atamp-fuzz-dataset_part-{}", std::process::id()));
        std::fs::create_dir_all(&folder).unwrap_or_else(|e| panic!("{}: {e}", folder.display()));
        folder
    })
}

fuzz_target!(|bytes: &[u8]| {
    let folder = folder();
    let part = part_path(folder, 0);
    std::fs::write(&part, bytes).unwrap_or_else(|e| panic!("{}: {e}", part.display()));
    let manifest = folder.join(MANIFEST_FILE);
    std::fs::write(&manifest, bytes).unwrap_or_else(|e| panic!("{}: {e}", manifest.display()));
    let _ = DatasetPart::read(&part);
    let _ = Manifest::read(folder);
    let _ = read_dataset(folder);
});
