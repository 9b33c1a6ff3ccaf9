//! Grounding the IPC corpus (both tiers) beside Fast Downward's translator: ground facts and
//! operators next to FD's SAS+ variables and operators, and the time per problem (parse, check
//! and ground, as FD's translate time includes parsing). Prints figures; asserts nothing about
//! speed.

#[path = "../../tests/support/corpus.rs"]
mod corpus;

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
        for dir in corpus::domain_folders(&root.join(tier)) {
            let folder = dir.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
            let domain_text = std::fs::read_to_string(dir.join("domain.pddl")).unwrap_or_default();
            for problem_path in corpus::pddl_files(&dir).into_iter().filter(|p| !p.ends_with("domain.pddl")) {
                let problem_text = std::fs::read_to_string(&problem_path).unwrap_or_default();
                let start = Instant::now();
                let domain = atamp_lang::parse(&domain_text);
                let problem = atamp_lang::parse(&problem_text);
                let checked = atamp_compiler::check_files(&[
                    (atamp_compiler::FileId(0), &domain.file),
                    (atamp_compiler::FileId(1), &problem.file),
                ]);
                let program = &checked.program;
                let Some(ir_problem) = program.problems.first() else {
                    println!("{folder}: {} did not compile", problem_path.display());
                    continue;
                };
                let task =
                    atamp_compiler::ground::ground(&program.domains[ir_problem.domain as usize], ir_problem);
                let seconds = start.elapsed().as_secs_f64();
                let stem =
                    problem_path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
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
    }
    println!(
        "total: atamp {ours_total:.3} s, FD translate {fd_total:.3} s, ratio {:.3} (target ≤ 0.2)",
        ours_total / fd_total
    );
}
