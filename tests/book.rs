//! The book's promises: every `atamp` snippet parses (snippets marked `atamp,error` must not,
//! and `atamp,check-error` ones must parse but fail checking),
//! and every diagnostic code the code base can emit is documented on the diagnostics page.

use std::path::{Path, PathBuf};

/// Every file under `folder` whose name ends in `.extension`, in sorted order.
fn files_under(folder: &Path, extension: &str) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut pending = vec![folder.to_path_buf()];
    while let Some(dir) = pending.pop() {
        for entry in std::fs::read_dir(&dir).unwrap().flatten() {
            let path = entry.path();
            if path.is_dir() {
                pending.push(path);
            } else if path.extension().is_some_and(|e| e == extension) {
                found.push(path);
            }
        }
    }
    found.sort();
    found
}

fn book_pages() -> Vec<PathBuf> {
    files_under(&Path::new(env!("CARGO_MANIFEST_DIR")).join("book/src"), "md")
}

/// The fenced code blocks of a page: (info string, body, line of the fence).
fn code_blocks(text: &str) -> Vec<(String, String, usize)> {
    let mut blocks = Vec::new();
    let mut current: Option<(String, String, usize)> = None;
    for (number, line) in text.lines().enumerate() {
        match (&mut current, line.strip_prefix("```")) {
            (None, Some(info)) => current = Some((info.trim().to_string(), String::new(), number + 1)),
            (Some(_), Some(_)) => blocks.extend(current.take()),
            (Some((_, body, _)), None) => {
                body.push_str(line);
                body.push('\n');
            }
            (None, None) => {}
        }
    }
    blocks
}

#[test]
fn every_atamp_snippet_parses_as_marked() {
    let mut checked = 0;
    for page in book_pages() {
        let text = std::fs::read_to_string(&page).unwrap();
        for (info, body, line) in code_blocks(&text) {
            let (expect_error, expect_check_error) = match info.as_str() {
                "atamp" => (false, false),
                "atamp,error" => (true, false),
                "atamp,check-error" => (false, true),
                _ => continue,
            };
            let parsed = atamp_lang::parse(&body);
            let place = format!("{}:{line}", page.display());
            if expect_check_error {
                assert!(!parsed.has_errors(), "{place}: `atamp,check-error` snippet does not parse");
                let checked = atamp_compiler::check_files(&[(atamp_compiler::FileId(0), &parsed.file)]);
                assert!(checked.has_errors(), "{place}: `atamp,check-error` snippet checks cleanly");
            } else if expect_error {
                assert!(parsed.has_errors(), "{place}: snippet marked `atamp,error` parses cleanly");
            } else {
                assert!(
                    parsed.errors.iter().all(|e| e.severity() != atamp_lang::Severity::Error),
                    "{place}: {:#?}",
                    parsed.errors
                );
                assert!(!parsed.file.definitions.is_empty(), "{place}: snippet defines nothing");
            }
            checked += 1;
        }
    }
    assert!(checked >= 30, "only {checked} snippets found");
}

/// The diagnostic codes written out in full in a source file's strings: `"atamp::group::name"`
/// or `error[atamp::group::name]` (Rust paths such as `atamp::cli` are not codes).
fn written_codes(text: &str) -> Vec<String> {
    let mut codes = Vec::new();
    for (at, _) in text.match_indices("atamp::") {
        if !matches!(text[..at].chars().next_back(), Some('"' | '[')) {
            continue;
        }
        let code: String =
            text[at..].chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '_' || *c == ':').collect();
        if code.matches("::").count() >= 2 && !code.ends_with(':') {
            codes.push(code);
        }
    }
    codes
}

#[test]
fn every_diagnostic_code_is_documented() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let page = std::fs::read_to_string(root.join("book/src/reference/diagnostics.md")).unwrap();
    let mut codes = Vec::new();
    let mut sources: Vec<PathBuf> =
        ["lang/src/diagnostic.rs", "compiler/src/diagnostic.rs"].iter().map(|s| root.join(s)).collect();
    // Every command's codes are written out in full where the error is made.
    for folder in ["src", "runtime/experiment/src", "runtime/tamp/src"] {
        sources.extend(files_under(&root.join(folder), "rs"));
    }
    for source in &sources {
        let text = std::fs::read_to_string(source).unwrap();
        codes.extend(written_codes(&text));
    }
    assert!(codes.iter().any(|code| code == "atamp::train::features"), "found only {codes:?}");
    assert!(codes.len() >= 20, "found only {codes:?}");
    let missing: Vec<_> = codes.iter().filter(|code| !page.contains(&format!("`{code}`"))).collect();
    assert!(missing.is_empty(), "undocumented codes: {missing:?}");
}

#[test]
fn every_stdlib_builtin_is_documented() {
    let page =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("book/src/reference/stdlib.md"))
            .unwrap();
    let stdlib = atamp_compiler::stdlib::stdlib();
    assert!(stdlib.builtins.len() >= 15);
    for (name, signature) in &stdlib.builtins {
        assert!(
            page.contains(&format!("`({name} ")) || page.contains(&format!("`({name})`")),
            "{name} is not on the stdlib page"
        );
        assert!(page.contains(&format!("## `{}`", signature.module)), "{} has no section", signature.module);
        assert!(!signature.doc.is_empty(), "{name} has no :doc");
    }
}
