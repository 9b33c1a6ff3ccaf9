//! Grounding the IPC corpus (both tiers) beside Fast Downward's translator: ground facts and
//! operators next to FD's SAS+ variables and operators, and the time per problem (parse, check
//! and ground, as FD's translate time includes parsing). Prints figures; asserts nothing about
//! speed.

#[path = "../../tests/support/corpus.rs"]
mod corpus;
#[path = "support/tier.rs"]
mod tier;

use std::collections::BTreeMap;
use std::path::Path;
use std::time::Instant;

/// FD's lama-first rows by (domain folder, problem): (sas_vars, sas_ops, translate_s).
fn fd_rows(tier: &Path) -> BTreeMap<(String, String), (String, String, f64)> {
    let vars = corpus::fd_column(tier, "sas_vars");
    let ops = corpus::fd_column(tier, "sas_ops");
    let translate = corpus::fd_column(tier, "translate_s");
    vars.into_iter()
        .map(|(key, v)| {
            let o = ops.get(&key).cloned().unwrap_or_default();
            let t = translate.get(&key).and_then(|t| t.parse().ok()).unwrap_or(f64::NAN);
            (key, (v, o, t))
        })
        .collect()
}

fn main() {
    let Some(root) = corpus::require("ground_corpus bench") else { return };
    println!(
        "{:<28} {:<5} {:>8} {:>9} {:>8} | {:>8} {:>9} {:>9} | {:>7}",
        "domain", "prob", "facts", "ops", "atamp_s", "fd_vars", "fd_ops", "fd_tr_s", "ratio"
    );
    let (mut ours_total, mut fd_total) = (0.0f64, 0.0f64);
    for tier in ["ipc", "ipc-tier2"] {
        let fd = fd_rows(&root.join(tier));
        for problem in tier::problems(&root.join(tier)) {
            let start = Instant::now();
            let program = tier::compile(&problem);
            let Some(ir_problem) = program.problems.first() else {
                println!("{}: {} did not compile", problem.folder, problem.path.display());
                continue;
            };
            let task =
                atamp_compiler::ground::ground(&program.domains[ir_problem.domain as usize], ir_problem);
            let seconds = start.elapsed().as_secs_f64();
            let (folder, stem) = (&problem.folder, &problem.stem);
            let (vars, ops, translate) = fd.get(&(folder.clone(), stem.clone())).cloned().unwrap_or((
                "-".into(),
                "-".into(),
                f64::NAN,
            ));
            ours_total += seconds;
            if translate.is_finite() {
                fd_total += translate;
            }
            println!(
                "{:<28} {:<5} {:>8} {:>9} {:>8.4} | {:>8} {:>9} {:>9.3} | {:>7.3}",
                format!("{tier}/{folder}"),
                stem,
                task.facts.len(),
                task.operators.len(),
                seconds,
                vars,
                ops,
                translate,
                seconds / translate
            );
        }
    }
    println!(
        "total: atamp {ours_total:.3} s, FD translate {fd_total:.3} s, ratio {:.3} (target ≤ 0.2)",
        ours_total / fd_total
    );
}
