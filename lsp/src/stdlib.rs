//! The embedded stdlib modules as files: indexed with every unit under paths of their own, and
//! written out on demand so that "go to definition" on a builtin opens its declaration, as
//! rust-analyzer opens the standard library's sources.

use std::path::PathBuf;

/// Where the module `name` (`std/samplers`) is shown: under the system's temporary folder, in a
/// folder of this atamp version, so that two versions never share one.
pub fn path_of(name: &str) -> PathBuf {
    let mut path = std::env::temp_dir().join(format!("atamp-stdlib-{}", env!("CARGO_PKG_VERSION")));
    for part in name.split('/') {
        path.push(part);
    }
    path.set_extension("atamp");
    path
}

/// Writes the module `name` to [`path_of`] if it is not there with the embedded text, so an
/// editor can open it. Returns whether the file now holds it.
pub fn materialise(name: &str) -> bool {
    let Some((_, text)) = atamp_compiler::stdlib::MODULES.iter().find(|(module, _)| *module == name) else {
        return false;
    };
    let path = path_of(name);
    if std::fs::read_to_string(&path).is_ok_and(|on_disk| on_disk == *text) {
        return true;
    }
    let written = path.parent().is_some_and(|folder| std::fs::create_dir_all(folder).is_ok())
        && std::fs::write(&path, text).is_ok();
    written
}

/// The module whose [`path_of`] is `path`, if any.
pub fn module_at(path: &std::path::Path) -> Option<&'static str> {
    atamp_compiler::stdlib::MODULES.iter().map(|(name, _)| *name).find(|name| path_of(name) == path)
}
