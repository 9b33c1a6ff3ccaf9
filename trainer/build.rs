//! Gives `atamp-train` an absolute run path to libtorch, which it links through `atamp-learn`.
//!
//! Link arguments from a library's build script reach only that library's own targets, so
//! `atamp-learn` hands the folder of libtorch's shared libraries on as
//! `DEP_ATAMP_LEARN_LIBTORCH_LIB` (its `links` metadata), which cargo shows to the build script of
//! every package that depends on it directly: this one. Without that dependency the variable is
//! unset and nothing is added.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-env-changed=DEP_ATAMP_LEARN_LIBTORCH_LIB");
    if let Some(lib_dir) = std::env::var_os("DEP_ATAMP_LEARN_LIBTORCH_LIB") {
        println!("cargo:rustc-link-arg=-Wl,-rpath,{}", std::path::Path::new(&lib_dir).display());
    }
}
