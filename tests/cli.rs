//! End-to-end tests of the `atamp` binary: exit codes, output formats, and hostile input.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A scratch folder unique to one test, emptied first.
fn scratch(test: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli").join(test);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn write(dir: &Path, name: &str, contents: impl AsRef<[u8]>) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, contents).unwrap();
    path
}

fn atamp(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_atamp")).args(arguments).output().unwrap()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

fn fixture(path: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path).display().to_string()
}

const DOMAIN: &str =
    "(define (domain d) (:requirements :strips) (:predicates (p)) (:action a :effect (p)))\n";
const PROBLEM: &str = "(define (problem q) (:domain d) (:init) (:goal (p)))\n";

#[test]
fn clean_files_exit_zero() {
    let dir = scratch("clean_files_exit_zero");
    let domain = write(&dir, "domain.pddl", DOMAIN);
    let problem = write(&dir, "p01.pddl", PROBLEM);
    let output = atamp(&["check", domain.to_str().unwrap(), problem.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    assert!(stderr(&output).contains("checked 2 files: 0 errors, 0 warnings"), "{}", stderr(&output));
}

#[test]
fn an_error_exits_thirty_with_code_and_position() {
    let dir = scratch("an_error_exits_thirty_with_code_and_position");
    let file = write(&dir, "bad.pddl", "(define (domain d)\n  (:predicats (p)))\n");
    let output = atamp(&["check", file.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(30));
    let text = stderr(&output);
    assert!(
        text.contains(&format!("{}:2:4: error[atamp::parse::unknown_section]", file.display())),
        "{text}"
    );
    assert!(text.contains("help: did you mean `:predicates`?"), "{text}");
}

#[test]
fn warnings_never_change_the_exit_code() {
    let dir = scratch("warnings_never_change_the_exit_code");
    let file = write(&dir, "d.pddl", "(define (domain d) (:requirements :strps) (:predicates (p)))\n");
    let output = atamp(&["check", file.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(0));
    assert!(stderr(&output).contains("warning[atamp::parse::unknown_requirement]"), "{}", stderr(&output));
}

#[test]
fn a_problem_alone_warns_about_its_missing_domain() {
    let dir = scratch("a_problem_alone_warns_about_its_missing_domain");
    let problem = write(&dir, "p01.pddl", PROBLEM);
    let output = atamp(&["check", problem.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(0));
    assert!(stderr(&output).contains("warning[atamp::link::missing_domain]"), "{}", stderr(&output));
}

#[test]
fn json_format_gives_file_line_column_and_code() {
    let dir = scratch("json_format_gives_file_line_column_and_code");
    let file =
        write(&dir, "bad.pddl", "(define (domain d)\n  (:predicates (p))\n  (:action a :effect (not)))\n");
    let output = atamp(&["check", "--format", "json", file.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(30));
    let document: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let first = &document["diagnostics"][0];
    assert_eq!(first["file"], file.display().to_string());
    assert_eq!(first["line"], 3);
    assert_eq!(first["column"], 26);
    assert_eq!(first["code"], "atamp::parse::syntax");
    assert_eq!(first["severity"], "error");
    assert_eq!(document["errors"], 1);
}

#[test]
fn every_independent_error_is_reported_in_one_run() {
    let dir = scratch("every_independent_error_is_reported_in_one_run");
    let file = write(
        &dir,
        "bad.atamp",
        "(define (domain d)\n  (:predicats (p))\n  (:action a :parameters (?x - ) :effect (p))\n  (:shape robot (disk)))\n(define (problem q) (:domain d) (:objects 1x) (:goal (p)))\n",
    );
    let output = atamp(&["check", "--format", "json", file.to_str().unwrap()]);
    let document: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let lines: Vec<i64> =
        document["diagnostics"].as_array().unwrap().iter().map(|d| d["line"].as_i64().unwrap()).collect();
    assert_eq!(lines, [2, 3, 4, 5]);
}

#[test]
fn invalid_utf8_and_nul_bytes_are_errors_with_positions() {
    let dir = scratch("invalid_utf8_and_nul_bytes_are_errors_with_positions");
    let utf8 = write(&dir, "utf8.pddl", b"(define (domain d)\n (:predicates (p\xc3)))\n");
    let nul = write(&dir, "nul.pddl", b"(define (domain d)\n (:predicates (p)\x00))\n");
    let output = atamp(&["check", utf8.to_str().unwrap(), nul.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(30));
    let text = stderr(&output);
    assert!(text.contains(&format!("{}:2:17: error[atamp::parse::invalid_utf8]", utf8.display())), "{text}");
    assert!(text.contains(&format!("{}:2:18: error[atamp::parse::nul_byte]", nul.display())), "{text}");
}

#[test]
fn binary_garbage_never_crashes() {
    let dir = scratch("binary_garbage_never_crashes");
    let bytes: Vec<u8> = (0..20_000u32).map(|i| (i.wrapping_mul(2_654_435_761) >> 13) as u8).collect();
    let file = write(&dir, "garbage.pddl", bytes);
    let output = atamp(&["check", file.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(30), "{}", stderr(&output));
}

#[test]
fn deep_nesting_is_an_error_not_a_stack_overflow() {
    let dir = scratch("deep_nesting_is_an_error_not_a_stack_overflow");
    let deep = format!(
        "(define (domain d) (:action a :precondition {}(p){}))",
        "(and ".repeat(100_000),
        ")".repeat(100_000)
    );
    let file = write(&dir, "deep.pddl", deep);
    let output = atamp(&["check", file.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(30));
    assert!(stderr(&output).contains("atamp::parse::nesting_too_deep"), "{}", stderr(&output));
}

#[test]
fn ten_megabytes_of_parentheses_are_rejected() {
    let dir = scratch("ten_megabytes_of_parentheses_are_rejected");
    let opens = write(&dir, "opens.pddl", "(".repeat(10 << 20));
    let pairs = write(&dir, "pairs.pddl", "()".repeat(5 << 20));
    let closes = write(&dir, "closes.pddl", ")".repeat(10 << 20));
    for file in [opens, pairs, closes] {
        let output = atamp(&["check", "--format", "json", file.to_str().unwrap()]);
        assert_eq!(output.status.code(), Some(30), "{}", file.display());
        let document: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
        // The parser stops after a bounded number of errors instead of reporting millions.
        assert!(document["diagnostics"].as_array().unwrap().len() <= 102, "{}", file.display());
    }
}

#[test]
fn folders_are_searched_for_sources() {
    let output = atamp(&["check", &fixture("domains"), &fixture("tests/fixtures")]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    assert!(stderr(&output).contains("0 errors, 0 warnings"), "{}", stderr(&output));
}

#[test]
fn an_unreadable_path_is_an_error() {
    let output = atamp(&["check", "/nonexistent/atamp/file.pddl"]);
    assert_eq!(output.status.code(), Some(30));
    assert!(stderr(&output).contains("atamp::io::unreadable"), "{}", stderr(&output));
}

#[test]
fn fmt_rewrites_in_place_and_check_reports() {
    let dir = scratch("fmt_rewrites_in_place_and_check_reports");
    let file =
        write(&dir, "d.pddl", "(define (domain d)   (:predicates (p)) ; trailing\n (:action a :effect (p)))");
    let path = file.to_str().unwrap();
    let check = atamp(&["fmt", "--check", path]);
    assert_eq!(check.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&check.stdout).contains("would reformat"));
    assert_eq!(std::fs::read_to_string(&file).unwrap().lines().count(), 2, "--check changed the file");
    let format = atamp(&["fmt", path]);
    assert_eq!(format.status.code(), Some(0), "{}", stderr(&format));
    let formatted = std::fs::read_to_string(&file).unwrap();
    assert_eq!(
        formatted,
        "(define (domain d)\n  (:predicates (p)) ; trailing\n  (:action a\n    :effect (p)))\n"
    );
    assert_eq!(atamp(&["fmt", "--check", path]).status.code(), Some(0));
}

#[test]
fn fmt_leaves_a_broken_file_alone() {
    let dir = scratch("fmt_leaves_a_broken_file_alone");
    let source = "(define (domain d) (:predicats (p)))";
    let file = write(&dir, "d.pddl", source);
    let output = atamp(&["fmt", file.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(30));
    assert_eq!(std::fs::read_to_string(&file).unwrap(), source);
}

#[test]
fn shipped_files_are_formatted() {
    let output =
        atamp(&["fmt", "--check", &fixture("domains"), &fixture("stdlib"), &fixture("tests/fixtures/pddl")]);
    assert_eq!(output.status.code(), Some(0), "{}", String::from_utf8_lossy(&output.stdout));
}

#[test]
fn emit_ir_prints_ron_that_reads_back() {
    let output = atamp(&[
        "check",
        "--emit",
        "ir",
        &fixture("tests/fixtures/pddl/towers/domain.pddl"),
        &fixture("tests/fixtures/pddl/towers/p01.pddl"),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let text = String::from_utf8(output.stdout).unwrap();
    let program: atamp_compiler::ir::Program = ron::from_str(&text).unwrap();
    assert_eq!(program.version, atamp_compiler::ir::IR_VERSION);
    assert_eq!(program.domains[0].name, "towers");
    assert_eq!(program.problems[0].name, "towers-p01");
}

#[test]
fn a_type_error_exits_thirty_with_its_position() {
    let dir = scratch("a_type_error_exits_thirty_with_its_position");
    let file = write(
        &dir,
        "d.pddl",
        "(define (domain d)\n  (:types block room)\n  (:predicates (in ?b - block))\n  (:action a :parameters (?r - room) :effect (in ?r)))\n",
    );
    let output = atamp(&["check", file.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(30));
    let text = stderr(&output);
    assert!(text.contains(&format!("{}:4:50: error[atamp::types::argument_type]", file.display())), "{text}");
}

#[test]
fn stats_prints_ground_figures() {
    let output = atamp(&["check", "--stats", &fixture("tests/fixtures/pddl/delivery")]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let text = String::from_utf8(output.stdout).unwrap();
    assert!(
        text.starts_with("delivery/delivery-p01: 11 facts, 18 operators, 0 axioms, grounded in "),
        "{text}"
    );
    // The finite-domain variables: each parcel is at a place or in the truck (4 values), the
    // truck at one of three places.
    let second = text.lines().nth(1).unwrap_or_default();
    assert_eq!(
        second,
        "  3 variables (3 the goal depends on) from 3 mutex groups of 1 invariant; sizes 4×2 3"
    );
    assert_eq!(
        text.lines().nth(2),
        Some(
            "  9 landmarks (lama-first's generator) and 16 orderings: 8 greedy-necessary, 6 natural, \
             2 reasonable"
        )
    );
}

#[test]
fn relative_imports_are_read_from_disk_and_their_errors_named_by_file() {
    let dir = scratch("relative_imports_are_read_from_disk_and_their_errors_named_by_file");
    std::fs::create_dir_all(dir.join("modules")).unwrap();
    write(
        &dir,
        "modules/lab.atamp",
        "(define (module lab/grippers)\n  (:builtin (grasp-ok ?o - object) - bool :doc \"ok\"))\n",
    );
    write(&dir, "modules/broken.atamp", "(define (module lab/broken)\n  (:builtin (f ?x - thing) - real))\n");
    let good = write(
        &dir,
        "good.atamp",
        "(define (domain d) (:import \"modules/lab.atamp\") (:types block) (:test (g ?b - block) (lab/grasp-ok ?b)))\n",
    );
    let output = atamp(&["check", good.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let bad = write(&dir, "bad.atamp", "(define (domain d) (:import \"modules/broken.atamp\"))\n");
    let output = atamp(&["check", bad.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(30));
    let text = stderr(&output);
    assert!(text.contains("modules/broken.atamp:2:21: error[atamp::stdlib::invalid_signature]"), "{text}");
}

#[test]
fn plan_writes_a_validated_ipc_plan_and_validate_accepts_it() {
    let dir = scratch("plan_writes_a_validated_ipc_plan_and_validate_accepts_it");
    let domain = fixture("tests/fixtures/pddl/delivery/domain.pddl");
    let problem = fixture("tests/fixtures/pddl/delivery/p01.pddl");
    let plan_file = dir.join("plan");
    let output = atamp(&["plan", &domain, &problem, "--plan-file", plan_file.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let plan = std::fs::read_to_string(&plan_file).unwrap();
    assert!(plan.starts_with("(drive t1 "), "{plan}");
    assert!(plan.trim_end().ends_with("(general cost)"), "{plan}");
    let output = atamp(&["validate", &domain, &problem, plan_file.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    assert!(String::from_utf8_lossy(&output.stdout).starts_with("plan valid: "));
}

#[test]
fn one_file_holding_the_domain_and_its_problem_plans() {
    let dir = scratch("one_file_holding_the_domain_and_its_problem_plans");
    let domain = std::fs::read_to_string(fixture("tests/fixtures/pddl/delivery/domain.pddl")).unwrap();
    let problem = std::fs::read_to_string(fixture("tests/fixtures/pddl/delivery/p01.pddl")).unwrap();
    let both = write(&dir, "both.pddl", format!("{domain}\n{problem}"));
    let output = atamp(&["plan", both.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    assert!(String::from_utf8_lossy(&output.stdout).starts_with("(drive t1 "));
    // A domain alone has nothing to plan: a coded error, not a usage message.
    let alone = write(&dir, "domain.pddl", domain);
    let output = atamp(&["plan", alone.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(30));
    assert!(
        stderr(&output).contains("error[atamp::plan::no_problem]: expected one problem in the file, found 0")
    );
}

#[test]
fn validate_rejects_a_bad_plan_with_its_line() {
    let dir = scratch("validate_rejects_a_bad_plan_with_its_line");
    let plan = write(&dir, "plan", "(drive t1 hq a)\n(unload p1 t1 a)\n");
    let output = atamp(&[
        "validate",
        &fixture("tests/fixtures/pddl/delivery/domain.pddl"),
        &fixture("tests/fixtures/pddl/delivery/p01.pddl"),
        plan.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(31));
    assert!(stderr(&output).contains(":2:1: error[atamp::plan::invalid]: step 2"), "{}", stderr(&output));
    // The message names the literal that fails: the truck holds no `p1`.
    assert!(
        stderr(&output).contains("its precondition fails: `(in p1 t1)` does not hold"),
        "{}",
        stderr(&output)
    );
}

#[test]
fn plan_exit_codes_for_unsolvable_problems() {
    let dir = scratch("plan_exit_codes_for_unsolvable_problems");
    let domain = write(
        &dir,
        "domain.pddl",
        "(define (domain d) (:predicates (s) (p) (q) (never)) (:action a :precondition (s) :effect (and (p) (not (s)))) (:action b :precondition (and (s) (p)) :effect (q)))",
    );
    let exhausted = write(&dir, "p1.pddl", "(define (problem x) (:domain d) (:init (s)) (:goal (q)))");
    let unreachable = write(&dir, "p2.pddl", "(define (problem y) (:domain d) (:init (s)) (:goal (never)))");
    let domain = domain.to_str().unwrap();
    assert_eq!(atamp(&["plan", domain, exhausted.to_str().unwrap()]).status.code(), Some(11));
    assert_eq!(atamp(&["plan", domain, unreachable.to_str().unwrap()]).status.code(), Some(10));
    let broken = write(&dir, "p3.pddl", "(define (problem z) (:domain d) (:goal (nope)))");
    assert_eq!(atamp(&["plan", domain, broken.to_str().unwrap()]).status.code(), Some(30));
}

#[test]
fn plan_exit_codes_for_limits() {
    let domain = fixture("tests/fixtures/pddl/delivery/domain.pddl");
    let problem = fixture("tests/fixtures/pddl/delivery/p01.pddl");
    // A nanosecond is used up by grounding (a limit of 0 is a usage error: see tests/inputs.rs).
    let output = atamp(&["plan", &domain, &problem, "--time-limit", "1e-9"]);
    assert_eq!(output.status.code(), Some(20), "{}", stderr(&output));
    assert!(stderr(&output).contains("time limit"), "{}", stderr(&output));
    // Any process takes more than one megabyte.
    let output = atamp(&["plan", &domain, &problem, "--memory-limit", "1"]);
    assert_eq!(output.status.code(), Some(21), "{}", stderr(&output));
    assert!(stderr(&output).contains("memory limit of 1 MB"), "{}", stderr(&output));
}

#[test]
fn plan_search_strings_choose_the_engine() {
    let domain = fixture("tests/fixtures/pddl/delivery/domain.pddl");
    let problem = fixture("tests/fixtures/pddl/delivery/p01.pddl");
    let output = atamp(&["plan", &domain, &problem, "--search", "astar(lmcut())", "--format", "json"]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let document: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(document["status"], "solved");
    assert_eq!(document["search"], "astar(lmcut())");
    assert_eq!(document["cost"], 15.0);
    assert_eq!(document["plan"].as_array().map(Vec::len), Some(7));
    assert!(document["statistics"]["expanded"].as_u64().is_some_and(|n| n > 0), "{document}");
    // The default is lama-first, and the same run prints the same bytes.
    let first = atamp(&["plan", &domain, &problem]);
    let second = atamp(&["plan", &domain, &problem]);
    assert_eq!(first.status.code(), Some(0));
    assert_eq!(first.stdout, second.stdout);
    let json = atamp(&["plan", &domain, &problem, "--format", "json"]);
    let document: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    assert!(document["search"].as_str().is_some_and(|s| s.starts_with("lazy_gbfs([ff(cost_type=one)")));
}

#[test]
fn plan_rejects_a_bad_search_string_with_its_position() {
    let domain = fixture("tests/fixtures/pddl/delivery/domain.pddl");
    let problem = fixture("tests/fixtures/pddl/delivery/p01.pddl");
    let output = atamp(&["plan", &domain, &problem, "--search", "lazy_gbfs(ff(), prefered=ff())"]);
    assert_eq!(output.status.code(), Some(30));
    let text = stderr(&output);
    assert!(text.contains("error[atamp::search::option]: `lazy_gbfs` has no option `prefered`"), "{text}");
    assert!(text.contains("--> --search:1:17"), "{text}");
    assert!(text.contains("help: its options are evals, preferred"), "{text}");
    // A character of several bytes where the error is: reported, not a panic.
    let output = atamp(&["plan", &domain, &problem, "--search", "astar(é)"]);
    assert_eq!(output.status.code(), Some(30), "{}", stderr(&output));
    assert!(stderr(&output).contains("--> --search:1:7"), "{}", stderr(&output));
}

#[test]
fn help_search_lists_every_component_and_alias() {
    let output = atamp(&["plan", "--help-search"]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let text = String::from_utf8_lossy(&output.stdout);
    for needle in
        ["lazy_gbfs(evals, preferred=[]", "astar(eval, cost_type=normal)", "lmcut(", "lmcount(", "lama-first"]
    {
        assert!(text.contains(needle), "missing {needle}:\n{text}");
    }
}

#[test]
fn a_robots_missing_urdf_is_reported_at_its_path_and_a_present_one_checks() {
    let dir = scratch("a_robots_missing_urdf_is_reported_at_its_path_and_a_present_one_checks");
    let robot = |urdf: &str| {
        format!("(define (domain d) (:types robot)\n  (:robot r (:urdf \"{urdf}\") (:base pose2)))\n")
    };
    let file = write(&dir, "d.atamp", robot("robots/r.urdf"));
    let output = atamp(&["check", file.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(30), "{}", stderr(&output));
    let text = stderr(&output);
    assert!(
        text.contains(&format!("{}:2:20: error[atamp::resolve::missing_file]", file.display()))
            && text.contains("cannot find `robots/r.urdf`")
            && text.contains("relative to the folder of the file that declares it"),
        "{text}"
    );
    // The path is the declaring file's folder's: the same file found from there checks.
    std::fs::create_dir_all(dir.join("robots")).unwrap();
    write(&dir, "robots/r.urdf", "<robot name=\"r\"><link name=\"base_link\"/></robot>");
    let output = atamp(&["check", file.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
}
