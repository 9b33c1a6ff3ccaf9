//! The IPC corpus: every file parses without a diagnostic, and formatting round-trips.

mod support;

use support::corpus;

#[test]
fn every_ipc_file_parses_cleanly() {
    let Some(root) = corpus::require("every_ipc_file_parses_cleanly") else { return };
    let files = corpus::all(&root);
    assert!(files.len() >= 80, "only {} corpus files under {}", files.len(), root.display());
    let mut failures = Vec::new();
    for path in &files {
        let bytes = std::fs::read(path).unwrap();
        let parsed = atamp_lang::parse_bytes(&bytes);
        if !parsed.errors.is_empty() || parsed.file.definitions.len() != 1 {
            failures.push(format!("{}: {:?}", path.display(), parsed.errors));
        }
    }
    assert!(failures.is_empty(), "{} files failed:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn every_ipc_file_round_trips_through_fmt() {
    let Some(root) = corpus::require("every_ipc_file_round_trips_through_fmt") else { return };
    let mut failures = Vec::new();
    for path in corpus::all(&root) {
        let src = std::fs::read_to_string(&path).unwrap();
        let original = atamp_lang::parse(&src);
        match atamp_lang::fmt::format(&src) {
            Ok(formatted) => {
                let again = atamp_lang::fmt::format(&formatted).unwrap();
                let reparsed = atamp_lang::parse(&formatted);
                let comments = |p: &atamp_lang::Parsed| atamp_lang::fmt::count_comments(&p.tree.items);
                if again != formatted
                    || reparsed.file != original.file
                    || comments(&reparsed) != comments(&original)
                {
                    failures.push(format!("{}: round trip differs", path.display()));
                }
            }
            Err(error) => failures.push(format!("{}: {error:?}", path.display())),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
