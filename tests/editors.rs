//! The book shows the editor setups that `scripts/editors-test.sh` runs: its editors page
//! includes each file under `editors/` rather than a copy, and each file starts `atamp lsp`.

use std::path::{Path, PathBuf};

/// The book's fragment with the Neovim, Emacs and Helix sections (included by `editors.md`).
const BOOK_FRAGMENT: &str = "book/src/tutorial/editors-clients.md";

/// The script that runs the setups in the editors themselves.
const EDITORS_TEST: &str = "scripts/editors-test.sh";

/// Each setup file, with the text by which it gives `lsp` as the argument of the `atamp` it
/// starts, written as that file's language writes a command line.
const SETUPS: [(&str, &str); 3] = [
    ("editors/neovim/atamp.lua", "{ 'atamp', 'lsp' }"),
    ("editors/emacs/atamp-eglot.el", "(list atamp-lsp-program \"lsp\")"),
    ("editors/helix/languages.toml", "command = \"atamp\"\nargs = [\"lsp\"]"),
];

fn repo_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|error| panic!("{}: {error}", path.display()))
}

/// The paths of the fragment's `{{#include PATH}}` directives, resolved as mdBook resolves
/// them (from the including file's folder) and made canonical.
fn included_files(fragment: &Path) -> Vec<PathBuf> {
    let fragment_dir = fragment.parent().unwrap();
    let text = read(fragment);
    text.split("{{#include ")
        .skip(1)
        .map(|rest| {
            let directive = &rest[..rest.find("}}").expect("an unclosed {{#include")];
            // mdBook allows `PATH:ANCHOR` and `PATH:START:END`; the file is what is checked here.
            let path = directive.trim().split(':').next().unwrap();
            let resolved = fragment_dir.join(path);
            resolved.canonicalize().unwrap_or_else(|error| panic!("{BOOK_FRAGMENT} includes {path}: {error}"))
        })
        .collect()
}

#[test]
fn the_book_includes_each_setup_file_itself() {
    let root = repo_root();
    let included = included_files(&root.join(BOOK_FRAGMENT));
    for (setup, _) in SETUPS {
        let setup_path = root.join(setup).canonicalize().unwrap();
        assert!(
            included.contains(&setup_path),
            "{BOOK_FRAGMENT} does not {{{{#include}}}} {setup}; it includes {included:?}"
        );
    }
}

#[test]
fn the_editors_test_runs_each_setup_file() {
    let script = read(&repo_root().join(EDITORS_TEST));
    for (setup, _) in SETUPS {
        assert!(script.contains(setup), "{EDITORS_TEST} never names {setup}");
    }
}

#[test]
fn each_setup_file_starts_atamp_lsp() {
    for (setup, server_command) in SETUPS {
        let text = read(&repo_root().join(setup));
        assert!(text.contains(server_command), "{setup} does not start the server as `{server_command}`");
    }
}
