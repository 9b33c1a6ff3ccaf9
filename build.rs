//! Inlines the 3-D viewer's bundle, `viewer/dist/viewer.js` (built by `make viewer` with esbuild
//! from npm; never committed), into the binary for `atamp run --render FILE.html`. Without it the
//! build still succeeds and the pages it writes say the bundle is missing.

use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    // The folder is committed (its .gitignore keeps the bundle out), so Cargo can watch it: the
    // bundle appearing or changing rebuilds this crate, and nothing else does.
    println!("cargo:rerun-if-changed=viewer/dist");
    let Some(out) = std::env::var_os("OUT_DIR").map(PathBuf::from) else {
        eprintln!("build.rs: Cargo set no OUT_DIR");
        return ExitCode::FAILURE;
    };
    let bundle = std::fs::read_to_string("viewer/dist/viewer.js").unwrap_or_default();
    if let Err(error) = std::fs::write(out.join("viewer.js"), bundle) {
        eprintln!("build.rs: cannot write {}: {error}", out.join("viewer.js").display());
        return ExitCode::FAILURE;
    }
    ExitCode::SUCCESS
}
