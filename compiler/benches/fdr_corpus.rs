//! The finite-domain representation on every IPC tier beside Fast Downward's translator: our
//! variables, and those the goal depends on, next to FD's `sas_vars` per problem (FD keeps only
//! the variables the goal depends on), the time synthesis and the cover take, and per tier how
//! many problems have as few variables as FD or fewer. Prints figures; asserts nothing.

#[path = "../../tests/support/corpus.rs"]
mod corpus;
#[path = "support/tier.rs"]
mod tier;

use std::time::Instant;

fn main() {
    let Some(root) = corpus::require("fdr_corpus bench") else { return };
    println!(
        "{:<36} {:<5} {:>7} {:>6} {:>8} {:>8} {:>9}",
        "domain", "prob", "facts", "all", "relevant", "fd", "fdr_ms"
    );
    for tier in ["ipc", "ipc-tier2", "ipc-wide"] {
        let fd = corpus::fd_column(&root.join(tier), "sas_vars");
        let (mut problems, mut equal, mut fewer, mut more, mut seconds) = (0, 0, 0, 0, 0.0);
        for problem in tier::problems(&root.join(tier)) {
            let program = tier::compile(&problem);
            let Some(ir_problem) = program.problems.first() else { continue };
            let ir_domain = &program.domains[ir_problem.domain as usize];
            let task = atamp_compiler::ground::ground(ir_domain, ir_problem);
            let start = Instant::now();
            let fdr = atamp_compiler::fdr::finite_domain(ir_domain, &task);
            let elapsed = start.elapsed().as_secs_f64();
            seconds += elapsed;
            let (folder, stem) = (&problem.folder, &problem.stem);
            let theirs = fd.get(&(folder.clone(), stem.clone())).and_then(|v| v.parse::<usize>().ok());
            let ours = fdr.relevant_count();
            problems += 1;
            match theirs {
                Some(theirs) if ours == theirs => equal += 1,
                Some(theirs) if ours < theirs => fewer += 1,
                Some(_) => more += 1,
                None => {}
            }
            println!(
                "{:<36} {:<5} {:>7} {:>6} {:>8} {:>8} {:>9.2}",
                format!("{tier}/{folder}"),
                stem,
                task.facts.len(),
                fdr.variables.len(),
                ours,
                theirs.map_or("-".to_string(), |t| t.to_string()),
                elapsed * 1e3
            );
        }
        println!(
            "{tier}: {problems} problems; variables as FD's {equal}, fewer {fewer}, more {more}; \
             finite-domain time {seconds:.2} s in all"
        );
    }
}
