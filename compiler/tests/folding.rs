//! Names compare ignoring ASCII case, by the key each name folds once when it is built: a domain
//! spelling one name several ways resolves, diagnostics still show the spelling written, and no
//! code of `atamp-lang` or `atamp-compiler` lower-cases text anywhere but `atamp_lang::fold`.

use std::path::{Path, PathBuf};

use atamp_compiler::{check_files, FileId};
use atamp_lang::ast::{Name, Variable};
use atamp_lang::report::{render, SourceFile, Style};
use atamp_lang::Span;

/// One domain and problem that spell every name (domain, type, predicate, action, variable,
/// object, requirement) in more than one case.
const MIXED: &str = "(define (domain Blocks) (:requirements :STRIPS :Typing) (:types Block)
  (:predicates (On ?x - BLOCK ?y - block) (CLEAR ?x - Block))
  (:action Move :parameters (?X - block ?y - Block)
    :precondition (and (clear ?x) (ON ?X ?Y))
    :effect (and (not (On ?x ?Y)) (Clear ?y))))
(define (problem P) (:domain BLOCKS) (:objects A b - BLOCK) (:init (on a B) (Clear A)) (:goal (CLEAR b)))";

fn rendered(src: &str) -> Vec<String> {
    let parsed = atamp_lang::parse(src);
    assert!(!parsed.has_errors(), "case does not parse: {:#?}", parsed.errors);
    let checked = check_files(&[(FileId(0), &parsed.file)]);
    let file = SourceFile::new("case.atamp", src.as_bytes());
    checked.errors.iter().map(|error| render(error, &file, Style::Plain)).collect()
}

#[test]
fn names_spelt_in_several_cases_resolve_to_one_folded_name() {
    let parsed = atamp_lang::parse(MIXED);
    assert!(!parsed.has_errors(), "{:#?}", parsed.errors);
    let checked = check_files(&[(FileId(0), &parsed.file)]);
    assert!(checked.errors.is_empty(), "{:#?}", checked.errors);
    let domain = &checked.program.domains[0];
    assert_eq!(domain.name, "blocks");
    assert_eq!(domain.types.iter().map(|t| t.name.as_str()).collect::<Vec<_>>(), ["object", "block"]);
    assert_eq!(domain.predicates.iter().map(|p| p.name.as_str()).collect::<Vec<_>>(), ["on", "clear"]);
    assert_eq!(domain.actions[0].name, "move");
    assert_eq!(domain.actions[0].variables.iter().map(|v| v.name.as_str()).collect::<Vec<_>>(), ["x", "y"]);
    let problem = &checked.program.problems[0];
    assert_eq!((problem.name.as_str(), problem.domain), ("p", 0));
    assert_eq!(problem.objects.iter().map(|o| o.name.as_str()).collect::<Vec<_>>(), ["a", "b"]);
}

#[test]
fn diagnostics_show_the_spelling_written_not_the_key() {
    let duplicate = rendered(
        "(define (domain d) (:predicates (p)) (:action Move :effect (p)) (:action MOVE :effect (not (p))))",
    );
    assert_eq!(duplicate.len(), 1, "{duplicate:#?}");
    assert!(duplicate[0].contains("`MOVE`") && !duplicate[0].contains("`move`"), "{}", duplicate[0]);
    let unknown = rendered(
        "(define (domain d) (:predicates (Holding ?x)) (:action a :parameters (?X) :precondition (HODLING ?x) :effect (holding ?x)))",
    );
    assert_eq!(unknown.len(), 1, "{unknown:#?}");
    assert!(unknown[0].contains("`HODLING`"), "{}", unknown[0]);
}

#[test]
fn keys_are_folded_once_and_debug_output_shows_only_text_and_span() {
    let name = Name::new("MoVe".to_string(), Span::new(3, 7));
    assert_eq!((name.text.as_str(), name.key()), ("MoVe", "move"));
    assert_eq!(format!("{name:?}"), "Name { text: \"MoVe\", span: Span { start: 3, end: 7 } }");
    let variable = Variable::new("X".to_string(), Span::new(0, 2));
    assert_eq!(variable.key(), "x");
    assert_eq!(format!("{variable:?}"), "Variable { text: \"X\", span: Span { start: 0, end: 2 } }");
    // Equality stays by text (and spans never count), as before names had keys.
    assert_ne!(name, Name::new("move".to_string(), Span::new(3, 7)));
    assert_eq!(name, Name::new("MoVe".to_string(), Span::new(9, 13)));
}

/// Every `.rs` file under `dir`, sorted, so that failures list files in a stable order.
fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    let mut pending = vec![dir.to_path_buf()];
    while let Some(current) = pending.pop() {
        for entry in std::fs::read_dir(&current).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                pending.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                files.push(path);
            }
        }
    }
    files.sort();
    files
}

#[test]
fn only_the_folding_function_lowercases_text_in_lang_and_compiler() {
    let compiler = Path::new(env!("CARGO_MANIFEST_DIR"));
    let lang = compiler.join("../lang/src");
    let fold_file = lang.join("fold.rs");
    let mut found = Vec::new();
    for dir in [lang.clone(), compiler.join("src")] {
        let files = rust_files(&dir);
        assert!(files.len() > 10, "too few sources found under {}", dir.display());
        for path in files {
            let text = std::fs::read_to_string(&path).unwrap();
            for (index, line) in text.lines().enumerate() {
                let folds = ["to_ascii_lowercase", "make_ascii_lowercase", "to_lowercase"];
                if folds.iter().any(|f| line.contains(f)) {
                    found.push((path.clone(), index + 1, line.trim().to_string()));
                }
            }
        }
    }
    // The one allowed call is the body of `fold` itself.
    let fold_source = std::fs::read_to_string(&fold_file).unwrap();
    let body_start = fold_source.find("pub fn fold(").expect("`fold` is defined in lang/src/fold.rs");
    let body_end = body_start + fold_source[body_start..].find("\n}\n").expect("`fold` ends");
    let body_lines = fold_source[..body_start].lines().count() + 1..=fold_source[..body_end].lines().count();
    let outside: Vec<_> =
        found.iter().filter(|(path, line, _)| *path != fold_file || !body_lines.contains(line)).collect();
    assert!(outside.is_empty(), "lower-case names with `atamp_lang::fold` or `Name::key`: {outside:#?}");
    assert_eq!(found.len(), 1, "`fold` itself lower-cases: {found:#?}");
}
