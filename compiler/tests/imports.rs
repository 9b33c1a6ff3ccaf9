//! Relative imports, read through an in-memory source provider: builtins of imported modules
//! are callable by their module's prefix; missing files, cycles, non-module files, syntax errors
//! in imported files and clashing builtins are reported against the right file; imported modules
//! are checked by the same path as a root's own.

use atamp_compiler::{compile, Diagnostic, MemorySources};

const MODULE: &str = r#"(define (module lab/grippers) (:builtin (grasp-ok ?o - object) - bool :doc "ok"))"#;

fn codes(compiled: &atamp_compiler::Compiled) -> Vec<(usize, String)> {
    compiled
        .diagnostics
        .iter()
        .map(|d| {
            let code = match d {
                Diagnostic::Parse(_, e) => e.code().to_string(),
                Diagnostic::Compile(e) => e.code().to_string(),
            };
            (d.file().0, code)
        })
        .collect()
}

fn domain(import: &str, body: &str) -> String {
    format!("(define (domain d) (:import {import}) (:types block) {body})")
}

#[test]
fn imported_builtins_are_called_by_their_prefix() {
    let mut sources = MemorySources::new();
    let root = sources.add(
        "lab/domain.atamp",
        &domain(r#""modules/grippers.atamp""#, "(:test (graspable ?b - block) (lab/grasp-ok ?b))"),
    );
    sources.add("lab/modules/grippers.atamp", MODULE);
    let compiled = compile(&[root], &mut sources);
    assert!(compiled.diagnostics.is_empty(), "{:#?}", compiled.diagnostics);
    assert_eq!(compiled.program.domains.len(), 1);
}

#[test]
fn calls_of_imported_builtins_are_checked() {
    let mut sources = MemorySources::new();
    let root = sources
        .add("d.atamp", &domain(r#""m.atamp""#, "(:test (graspable ?b - block) (lab/grasp-ok ?b ?b))"));
    sources.add("m.atamp", MODULE);
    assert_eq!(codes(&compile(&[root], &mut sources)), [(0, "atamp::types::arity".to_string())]);
}

#[test]
fn a_missing_file_is_an_unresolved_import() {
    let mut sources = MemorySources::new();
    let root = sources.add("d.atamp", &domain(r#""nowhere.atamp""#, ""));
    assert_eq!(
        codes(&compile(&[root], &mut sources)),
        [(0, "atamp::resolve::unresolved_import".to_string())]
    );
}

#[test]
fn import_cycles_are_reported_where_they_close() {
    let mut sources = MemorySources::new();
    let root = sources.add("d.atamp", &domain(r#""a.atamp""#, ""));
    sources.add("a.atamp", r#"(define (module lab/a) (:import "b.atamp"))"#);
    sources.add("b.atamp", r#"(define (module lab/b) (:import "a.atamp"))"#);
    assert_eq!(codes(&compile(&[root], &mut sources)), [(2, "atamp::resolve::import_cycle".to_string())]);
}

#[test]
fn an_imported_file_must_hold_modules_only() {
    let mut sources = MemorySources::new();
    let root = sources.add("d.atamp", &domain(r#""other.atamp""#, ""));
    sources.add("other.atamp", "(define (domain other) (:predicates (p)))");
    assert_eq!(
        codes(&compile(&[root], &mut sources)),
        [(0, "atamp::resolve::import_not_a_module".to_string())]
    );
}

#[test]
fn syntax_errors_of_an_imported_file_are_its_own() {
    let mut sources = MemorySources::new();
    let root = sources.add("d.atamp", &domain(r#""broken.atamp""#, ""));
    sources.add("broken.atamp", "(define (module lab/x) (:builtin (f ?x - object) - real)");
    assert_eq!(codes(&compile(&[root], &mut sources)), [(1, "atamp::parse::unclosed_paren".to_string())]);
}

#[test]
fn two_imports_bringing_one_name_clash() {
    let mut sources = MemorySources::new();
    let root = sources.add("d.atamp", &domain(r#""a.atamp" "b.atamp""#, ""));
    sources.add("a.atamp", r#"(define (module lab/a) (:builtin (f) - real :doc "a"))"#);
    sources.add("b.atamp", r#"(define (module lab/b) (:builtin (f) - real :doc "b"))"#);
    assert_eq!(
        codes(&compile(&[root], &mut sources)),
        [(0, "atamp::resolve::duplicate_builtin".to_string())]
    );
}

#[test]
fn a_file_imported_twice_is_read_once() {
    let mut sources = MemorySources::new();
    let root = sources
        .add("d.atamp", &domain(r#""m.atamp" "./m.atamp""#, "(:test (g ?b - block) (lab/grasp-ok ?b))"));
    sources.add("m.atamp", MODULE);
    let compiled = compile(&[root], &mut sources);
    assert!(compiled.diagnostics.is_empty(), "{:#?}", compiled.diagnostics);
}

#[test]
fn syntax_errors_in_a_root_stop_checking() {
    let mut sources = MemorySources::new();
    let root = sources.add("d.atamp", "(define (domain d) (:predicats (p)))");
    let compiled = compile(&[root], &mut sources);
    assert_eq!(codes(&compiled), [(0, "atamp::parse::unknown_section".to_string())]);
    assert!(compiled.program.domains.is_empty());
}

#[test]
fn imported_and_root_modules_are_checked_alike() {
    const BAD: &str = r#"(define (module lab/bad) (:builtin (f ?x - shoe) - real :doc "f") (:builtin (f) - real :doc "again"))"#;
    let mut sources = MemorySources::new();
    let root = sources.add("d.atamp", &domain(r#""bad.atamp""#, ""));
    sources.add("bad.atamp", BAD);
    let imported = codes(&compile(&[root], &mut sources));
    let mut sources = MemorySources::new();
    let root = sources.add("bad.atamp", BAD);
    let direct = codes(&compile(&[root], &mut sources));
    let expected = ["atamp::stdlib::invalid_signature", "atamp::resolve::duplicate_builtin"];
    assert_eq!(imported.iter().map(|(_, code)| code.as_str()).collect::<Vec<_>>(), expected);
    assert_eq!(
        imported.iter().map(|(_, code)| code.as_str()).collect::<Vec<_>>(),
        direct.iter().map(|(_, code)| code.as_str()).collect::<Vec<_>>()
    );
    assert!(imported.iter().all(|(file, _)| *file == 1), "{imported:?}");
}

#[test]
fn a_cycle_through_a_module_checked_on_its_own_is_reported() {
    let mut sources = MemorySources::new();
    let a = sources.add(
        "lab/a.atamp",
        r#"(define (module lab/a) (:import "b.atamp") (:builtin (fa ?x - object) - real :doc "a"))"#,
    );
    sources.add(
        "lab/b.atamp",
        r#"(define (module lab/b) (:import "a.atamp") (:builtin (fb ?x - object) - real :doc "b"))"#,
    );
    let compiled = compile(&[a], &mut sources);
    assert_eq!(codes(&compiled), [(1, "atamp::resolve::import_cycle".to_string())]);
}
