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

/// Parses and checks one corpus folder (a domain and its problems) together.
fn check_folder(dir: &std::path::Path) -> (atamp_compiler::Checked, Vec<String>) {
    let files = corpus::pddl_files(dir);
    let parsed: Vec<_> =
        files.iter().map(|p| atamp_lang::parse(&std::fs::read_to_string(p).unwrap())).collect();
    let with_ids: Vec<_> =
        parsed.iter().enumerate().map(|(i, p)| (atamp_compiler::FileId(i), &p.file)).collect();
    let names = files.iter().map(|p| p.display().to_string()).collect();
    (atamp_compiler::check_files(&with_ids), names)
}

#[test]
fn every_ipc_domain_and_problem_type_checks() {
    let Some(root) = corpus::require("every_ipc_domain_and_problem_type_checks") else { return };
    let mut failures = Vec::new();
    let mut problems = 0;
    let mut problem_files = 0;
    for tier in ["ipc", "ipc-tier2"] {
        for dir in corpus::domain_folders(&root.join(tier)) {
            let (checked, names) = check_folder(&dir);
            problem_files += names.iter().filter(|n| !n.ends_with("domain.pddl")).count();
            problems += checked.program.problems.len();
            for error in checked.errors.iter().filter(|e| e.severity() == atamp_lang::Severity::Error) {
                failures.push(format!("{}: {} ({})", names[error.file.0], error, error.code()));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert_eq!(problems, problem_files, "some problems did not compile");
    assert!(problems >= 80);
}

#[test]
fn ir_of_a_few_ipc_domains_is_pinned() {
    let Some(root) = corpus::require("ir_of_a_few_ipc_domains_is_pinned") else { return };
    for name in ["blocks", "gripper", "miconic-simpleadl", "elevators-opt08-strips"] {
        let dir = root.join("ipc").join(name);
        let domain = atamp_lang::parse(&std::fs::read_to_string(dir.join("domain.pddl")).unwrap());
        let problem = atamp_lang::parse(&std::fs::read_to_string(dir.join("p01.pddl")).unwrap());
        let checked = atamp_compiler::check_files(&[
            (atamp_compiler::FileId(0), &domain.file),
            (atamp_compiler::FileId(1), &problem.file),
        ]);
        assert!(!checked.has_errors(), "{name}: {:?}", checked.errors);
        let ir = ron::ser::to_string_pretty(&checked.program, ron::ser::PrettyConfig::new()).unwrap();
        insta::assert_snapshot!(format!("ipc_ir_{name}"), ir);
    }
}

#[test]
fn every_ipc_problem_grounds_with_a_reachable_goal() {
    let Some(root) = corpus::require("every_ipc_problem_grounds_with_a_reachable_goal") else { return };
    let mut failures = Vec::new();
    for tier in ["ipc", "ipc-tier2"] {
        for dir in corpus::domain_folders(&root.join(tier)) {
            let (checked, _) = check_folder(&dir);
            for problem in &checked.program.problems {
                let domain = &checked.program.domains[problem.domain as usize];
                let task = atamp_compiler::ground::ground(domain, problem);
                if !task.goal_relaxed_reachable || task.operators.is_empty() {
                    failures.push(format!(
                        "{}: {} does not ground to a solvable task",
                        dir.display(),
                        problem.name
                    ));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn atamp_check_of_the_corpus_folders_is_clean() {
    let Some(root) = corpus::require("atamp_check_of_the_corpus_folders_is_clean") else { return };
    // Each domain folder is its own unit, though several hold domains of the same name.
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_atamp"))
        .args(["check", "--format", "json"])
        .arg(root.join("ipc"))
        .arg(root.join("ipc-tier2"))
        .output()
        .unwrap();
    let document: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(document["errors"], 0, "{document}");
    assert_eq!(output.status.code(), Some(0));
}

#[test]
fn lama_first_solves_every_tier1_problem_with_a_valid_plan() {
    let Some(root) = corpus::require("lama_first_solves_every_tier1_problem_with_a_valid_plan") else {
        return;
    };
    let lama = atamp_search::parse_search("lama-first").unwrap();
    let mut failures = Vec::new();
    for dir in corpus::domain_folders(&root.join("ipc")) {
        let (checked, _) = check_folder(&dir);
        for problem in &checked.program.problems {
            let task =
                atamp_compiler::ground::ground(&checked.program.domains[problem.domain as usize], problem);
            let limits = atamp_search::Limits::time(std::time::Duration::from_secs(60));
            match atamp_search::run(&task, &lama, &limits).0 {
                atamp_search::Outcome::Solved(plan) => {
                    let steps = atamp_validate::parse_plan(&plan.ipc_text(&task)).unwrap();
                    if atamp_validate::validate(&task, &steps).map(|v| v.cost) != Ok(plan.cost) {
                        failures.push(format!("{}/{}: plan does not validate", dir.display(), problem.name));
                    }
                    let domain = &checked.program.domains[problem.domain as usize];
                    if atamp_validate::validate_lifted(domain, problem, &steps).map(|v| v.cost)
                        != Ok(plan.cost)
                    {
                        failures.push(format!(
                            "{}/{}: plan does not validate lifted",
                            dir.display(),
                            problem.name
                        ));
                    }
                }
                other => failures.push(format!("{}/{}: {other:?}", dir.display(), problem.name)),
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn astar_lmcut_matches_known_optimal_costs() {
    let Some(root) = corpus::require("astar_lmcut_matches_known_optimal_costs") else { return };
    let lmcut = atamp_search::parse_search("astar(lmcut())").unwrap();
    let table = std::fs::read_to_string(root.join("ipc/optimal-costs.tsv")).unwrap();
    let mut lines = table.lines();
    let header: Vec<&str> = lines.next().unwrap().split('\t').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (domain_column, problem_column, cost_column) =
        (column("domain"), column("problem"), column("opt_cost"));
    let (mut checked, mut mismatches) = (0, Vec::new());
    for line in lines {
        let cells: Vec<&str> = line.split('\t').collect();
        let Ok(optimal) = cells[cost_column].parse::<f64>() else { continue };
        let dir = root.join("ipc").join(cells[domain_column]);
        let domain = atamp_lang::parse(&std::fs::read_to_string(dir.join("domain.pddl")).unwrap());
        let problem = atamp_lang::parse(
            &std::fs::read_to_string(dir.join(format!("{}.pddl", cells[problem_column]))).unwrap(),
        );
        let compiled = atamp_compiler::check_files(&[
            (atamp_compiler::FileId(0), &domain.file),
            (atamp_compiler::FileId(1), &problem.file),
        ]);
        let program = &compiled.program;
        let task = atamp_compiler::ground::ground(&program.domains[0], &program.problems[0]);
        // Small budgets: this checks optimality where A* finishes quickly; the peer bench
        // measures coverage.
        let limits = atamp_search::Limits::time(std::time::Duration::from_secs(2));
        let (outcome, _) = atamp_search::run(&task, &lmcut, &limits);
        if let atamp_search::Outcome::Solved(plan) = outcome {
            checked += 1;
            if plan.cost != optimal {
                mismatches.push(format!(
                    "{}/{}: {} != {optimal}",
                    cells[domain_column], cells[problem_column], plan.cost
                ));
            }
        }
    }
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
    use std::io::Write as _;
    let _ =
        writeln!(std::io::stderr().lock(), "astar(lmcut()) matched the optimal cost on {checked} problems");
    // 62 on a quiet machine; the margin absorbs a loaded one.
    assert!(checked >= 50, "only {checked} problems solved optimally within the budget");
}
