//! What the compiler's corpus benches share: every problem of a tier, each compiled with its
//! domain folder's `domain.pddl`.

use std::path::{Path, PathBuf};

use super::corpus;

/// One problem of a tier: its domain folder's name, its file and its stem. (Each bench that
/// includes this file uses some of the fields.)
#[allow(dead_code)]
pub struct TierProblem {
    /// The domain folder's name.
    pub folder: String,
    /// The problem file.
    pub path: PathBuf,
    /// The file's name without `.pddl`.
    pub stem: String,
    /// The domain's text.
    pub domain_text: String,
    /// The problem's text.
    pub problem_text: String,
}

/// Every problem of `tier`, in folder and file order.
pub fn problems(tier: &Path) -> Vec<TierProblem> {
    let mut out = Vec::new();
    for dir in corpus::domain_folders(tier) {
        let folder = dir.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        let domain_text = std::fs::read_to_string(dir.join("domain.pddl")).unwrap_or_default();
        for path in corpus::pddl_files(&dir).into_iter().filter(|p| !p.ends_with("domain.pddl")) {
            let problem_text = std::fs::read_to_string(&path).unwrap_or_default();
            let stem = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
            out.push(TierProblem {
                folder: folder.clone(),
                path,
                stem,
                domain_text: domain_text.clone(),
                problem_text,
            });
        }
    }
    out
}

/// The problem parsed and checked with its domain (errors and all: a bench reports what did
/// not compile by the program's lack of problems).
pub fn compile(problem: &TierProblem) -> atamp_compiler::ir::Program {
    let domain = atamp_lang::parse(&problem.domain_text);
    let parsed = atamp_lang::parse(&problem.problem_text);
    let checked = atamp_compiler::check_files(&[
        (atamp_compiler::FileId(0), &domain.file),
        (atamp_compiler::FileId(1), &parsed.file),
    ]);
    checked.program
}
