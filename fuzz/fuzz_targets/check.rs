//! Fuzz target: arbitrary bytes as one file through `atamp_compiler::compile` (parse, imports,
//! check) and every problem of the program through grounding; asserts no panic, and that
//! grounding terminates (within libFuzzer's time and memory limits) whenever compiling reports
//! no error.
//!
//! Grounding is exponential in the arity of a schema by nature (n objects, k parameters:
//! n^k bindings), so a program whose plain bound on bindings exceeds [`MAX_BINDINGS`] is
//! compiled but not grounded: a slow grounding of such a program is the task's size, not a bug.

#![no_main]

use atamp_compiler::ir::{Domain, Problem, Variable, VariableType};
use atamp_compiler::MemorySources;
use libfuzzer_sys::fuzz_target;

/// The most bindings of all schemas' object variables together that a fuzzed program may have
/// and still be grounded.
const MAX_BINDINGS: f64 = 1e6;

fuzz_target!(|bytes: &[u8]| {
    let text = String::from_utf8_lossy(bytes);
    let mut sources = MemorySources::new();
    let root = sources.add("input.atamp", &text);
    let compiled = atamp_compiler::compile(&[root], &mut sources);
    if compiled.has_errors() {
        return;
    }
    let program = &compiled.program;
    for problem in &program.problems {
        let Some(domain) = program.domains.get(problem.domain as usize) else {
            panic!("problem `{}` names domain {} of {}", problem.name, problem.domain, program.domains.len());
        };
        if binding_bound(domain, problem) > MAX_BINDINGS {
            continue;
        }
        let task = atamp_compiler::ground::ground(domain, problem);
        // Touch the result so that grounding is not optimised away.
        std::hint::black_box(task.facts.len() + task.operators.len() + task.axioms.len());
    }
});

/// An upper bound on the bindings grounding may enumerate: for each action, axiom and the goal,
/// the number of objects to the power of its object-typed variables (quantified ones included).
fn binding_bound(domain: &Domain, problem: &Problem) -> f64 {
    let objects = problem.objects.len().max(1) as f64;
    let schema = |variables: &[Variable]| {
        let object_variables =
            variables.iter().filter(|v| matches!(v.type_, VariableType::Objects(_))).count();
        objects.powi(object_variables.min(1000) as i32)
    };
    let actions: f64 = domain.actions.iter().map(|a| schema(&a.variables)).sum();
    let axioms: f64 = domain.axioms.iter().map(|a| schema(&a.variables)).sum();
    actions + axioms + schema(&problem.goal_variables)
}
