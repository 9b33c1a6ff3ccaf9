//! The formatter: canonical, idempotent, comment-preserving, and meaning-preserving.

use atamp_lang::cst::{Item, ItemKind};
use atamp_lang::fmt::{count_comments, format};

fn repository_file(path: &str) -> String {
    let full = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path);
    std::fs::read_to_string(&full).unwrap_or_else(|e| panic!("{}: {e}", full.display()))
}

/// The atoms and strings of `src` in order: everything but layout and comments.
fn tokens(src: &str) -> Vec<String> {
    fn walk(src: &str, items: &[Item], out: &mut Vec<String>) {
        for item in items {
            match &item.kind {
                ItemKind::List(children) => {
                    out.push("(".into());
                    walk(src, children, out);
                    out.push(")".into());
                }
                ItemKind::Comment { .. } => {}
                _ => out.push(src[item.span.start..item.span.end].to_string()),
            }
        }
    }
    let parsed = atamp_lang::parse(src);
    let mut out = Vec::new();
    walk(src, &parsed.tree.items, &mut out);
    out
}

/// Formats `src` and checks every promise of the formatter on it.
fn check_round_trip(name: &str, src: &str) -> String {
    let formatted = format(src).unwrap_or_else(|e| panic!("{name}: {e:?}"));
    assert_eq!(format(&formatted).unwrap(), formatted, "{name}: fmt is not idempotent");
    assert_eq!(atamp_lang::parse(&formatted).file, atamp_lang::parse(src).file, "{name}: tree changed");
    assert_eq!(tokens(&formatted), tokens(src), "{name}: tokens changed");
    let before = count_comments(&atamp_lang::parse(src).tree.items);
    let after = count_comments(&atamp_lang::parse(&formatted).tree.items);
    assert_eq!(before, after, "{name}: comments lost");
    formatted
}

#[test]
fn comments_in_every_position_survive() {
    let src = repository_file("tests/fixtures/comments/everywhere.atamp");
    let formatted = check_round_trip("everywhere.atamp", &src);
    assert_eq!(count_comments(&atamp_lang::parse(&src).tree.items), 25);
    for n in 1..=25 {
        let marker = format!("; {n} ");
        let found = formatted
            .lines()
            .filter(|line| line.contains(&marker) || line.ends_with(&format!("; {n}")))
            .count();
        assert_eq!(found, 1, "comment {n} appears {found} times in:\n{formatted}");
    }
}

#[test]
fn shipped_domains_and_fixtures_round_trip() {
    for path in [
        "domains/namo/namo.atamp",
        "domains/cabinet/cabinet.atamp",
        "domains/cabinet/front-and-back.atamp",
        "tests/fixtures/pddl/delivery/domain.pddl",
        "tests/fixtures/pddl/delivery/p01.pddl",
        "tests/fixtures/pddl/elevator-adl/domain.pddl",
        "tests/fixtures/pddl/elevator-adl/p01.pddl",
        "tests/fixtures/pddl/towers/domain.pddl",
        "tests/fixtures/pddl/towers/p01.pddl",
    ] {
        check_round_trip(path, &repository_file(path));
    }
}

#[test]
fn layout_is_canonical() {
    let messy = "(DEFINE   (domain d)(:predicates(p ?x)(q))\n\n\n\n(:action a :parameters (?x) :precondition (and (p ?x)(q)) :effect (not (q))))";
    let expected = "(DEFINE (domain d)\n  (:predicates (p ?x) (q))\n\n  (:action a\n    :parameters (?x)\n    :precondition (and (p ?x) (q))\n    :effect (not (q))))\n";
    assert_eq!(check_round_trip("messy", messy), expected);
}

#[test]
fn long_lists_break_and_typed_groups_stay_together() {
    let objects: Vec<String> = (0..40).map(|i| format!("obj{i}")).collect();
    let src = format!(
        "(define (problem p) (:domain d) (:objects {} - thing r1 r2 - robot) (:goal (and)))",
        objects.join(" ")
    );
    let formatted = check_round_trip("long", &src);
    assert!(formatted.lines().all(|line| line.chars().count() <= 100), "{formatted}");
    assert!(formatted.contains("\n    r1 r2 - robot)"), "{formatted}");
}

#[test]
fn formatting_a_broken_file_is_refused() {
    assert!(matches!(
        format("(define (domain d) (:predicats))"),
        Err(atamp_lang::fmt::FormatError::Syntax(_))
    ));
}

#[test]
fn empty_and_comment_only_files() {
    assert_eq!(format("").unwrap(), "");
    assert_eq!(format("; only a comment   \n\n").unwrap(), "; only a comment\n");
}
