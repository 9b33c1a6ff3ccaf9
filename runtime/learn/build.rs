//! Gives this crate's test binaries a run path to libtorch and hands the folder on to dependents.
//!
//! torch-sys finds libtorch's shared libraries but no binary learns where they are: link arguments
//! from a library's build script reach only that package's own targets. So this script, whose
//! package depends on torch-sys directly, reads torch-sys's `DEP_TCH_LIBTORCH_LIB`, adds an
//! absolute run path for the binaries of this package (its tests), and re-exports the folder as
//! `DEP_ATAMP_LEARN_LIBTORCH_LIB` for the build script of every binary crate that links this one.

use std::env;
use std::path::PathBuf;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-env-changed=DEP_TCH_LIBTORCH_LIB");
    let Some(lib_dir) = env::var_os("DEP_TCH_LIBTORCH_LIB").map(PathBuf::from) else {
        println!("cargo:warning=torch-sys reported no libtorch folder; binaries will need LD_LIBRARY_PATH");
        return;
    };
    // The folder scripts/setup-torch.sh lays out is a link into the Python package; the real
    // path keeps the libraries' own `$ORIGIN` run paths (to the CUDA wheels) meaning what they say.
    let lib_dir = std::fs::canonicalize(&lib_dir).unwrap_or(lib_dir);
    println!("cargo:rustc-link-arg=-Wl,-rpath,{}", lib_dir.display());
    println!("cargo:libtorch_lib={}", lib_dir.display());
}
