//! What the search tests share: the PDDL fixtures of `tests/fixtures/pddl`, compiled and grounded.

use atamp_compiler::ground::{ground, GroundTask};
use atamp_compiler::{compile, MemorySources};

/// The ground task of fixture `name`'s `domain.pddl` and `p01.pddl`.
pub fn fixture_task(name: &str) -> GroundTask {
    let read = |file: &str| {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../tests/fixtures/pddl")
            .join(name)
            .join(file);
        std::fs::read_to_string(path).unwrap()
    };
    let mut sources = MemorySources::new();
    let roots =
        [sources.add("domain.pddl", &read("domain.pddl")), sources.add("p01.pddl", &read("p01.pddl"))];
    let compiled = compile(&roots, &mut sources);
    assert!(!compiled.has_errors(), "{:#?}", compiled.diagnostics);
    ground(&compiled.program.domains[0], &compiled.program.problems[0])
}
