//! Checking: resolves names and types across parsed files and builds the typed IR, reporting
//! every error it finds in one run.

mod domain;
mod formula;
mod module;
mod problem;
pub mod reporter;
mod requirements;
mod scope;
mod symbols;
mod types;
mod vocabulary;

use atamp_lang::ast::{Definition, File};
use atamp_lang::Severity;

use crate::diagnostic::{CompileError, CompileErrorKind, FileId, NameKind};
use crate::imports::Imports;
use crate::ir::{self, Program};

pub use reporter::{suggest, Reporter};
pub use symbols::DomainSymbols;

/// What checking produced: the IR of everything that checked, and every diagnostic.
#[derive(Debug)]
pub struct Checked {
    /// The typed IR.
    pub program: Program,
    /// Every diagnostic, grouped by file in the order found.
    pub errors: Vec<CompileError>,
}

impl Checked {
    /// Whether any diagnostic is an error.
    pub fn has_errors(&self) -> bool {
        self.errors.iter().any(|e| e.severity() == Severity::Error)
    }
}

/// Checks a set of parsed files together: domains first, then every definition that refers to
/// one. Definitions whose domain is missing are checked on their own as far as possible.
/// Relative imports need a source provider: use [`crate::compile`] for files that have them.
pub fn check_files(files: &[(FileId, &File)]) -> Checked {
    check_files_with(files, None)
}

/// [`check_files`] with what [`crate::imports::resolve_imports`] found: the builtins each domain
/// imports, and the imported files, whose modules are checked here beside the roots' own.
pub fn check_files_with(files: &[(FileId, &File)], imports: Option<&Imports>) -> Checked {
    let mut errors = Vec::new();
    let imported_files =
        imports.into_iter().flat_map(|i| i.files.iter().map(|(file, parsed)| (*file, parsed)));
    for (file, parsed) in imported_files.chain(files.iter().copied()) {
        let mut reporter = Reporter::new(file, &mut errors);
        for definition in &parsed.definitions {
            if let Definition::Module(module) = definition {
                module::check_module(module, &mut reporter);
            }
        }
    }
    let imported = imports.map(|i| &i.builtins);
    let mut program = Program {
        version: ir::IR_VERSION,
        domains: Vec::new(),
        problems: Vec::new(),
        featurisations: Vec::new(),
        task_distributions: Vec::new(),
        scenes: Vec::new(),
    };
    let mut symbols: Vec<DomainSymbols> = Vec::new();
    for (file, parsed) in files {
        for definition in &parsed.definitions {
            let Definition::Domain(domain) = definition else { continue };
            let mut reporter = Reporter::new(*file, &mut errors);
            if program.domains.iter().any(|d| d.name == domain.name.key()) {
                reporter.error(
                    CompileErrorKind::Duplicate { kind: NameKind::Domain, name: domain.name.text.clone() },
                    domain.name.span,
                );
                continue;
            }
            let local = imported.map(|i| i.get(domain.name.key()).cloned().unwrap_or_default());
            let (ir_domain, table) = domain::check_domain(domain, local.as_ref(), &mut reporter);
            program.domains.push(ir_domain);
            symbols.push(table);
        }
    }
    // Problems may share a name across files (all of barman's are `prob`) but not in one file.
    let mut definition_names: Vec<(String, &'static str, String, FileId)> = Vec::new();
    for (file, parsed) in files {
        for definition in &parsed.definitions {
            let mut reporter = Reporter::new(*file, &mut errors);
            if !matches!(definition, Definition::Domain(_)) {
                let kind = definition.keyword();
                let key = (definition.name().key().to_string(), kind, domain_of(definition), *file);
                if definition_names.contains(&key) {
                    reporter.error(
                        CompileErrorKind::Duplicate {
                            kind: NameKind::Definition,
                            name: definition.name().text.clone(),
                        },
                        definition.name().span,
                    );
                    continue;
                }
                definition_names.push(key);
            }
            if matches!(definition, Definition::Module(_)) {
                continue;
            }
            problem::check_definition(
                definition,
                &program.domains,
                &symbols,
                problem::Outputs {
                    problems: &mut program.problems,
                    featurisations: &mut program.featurisations,
                    task_distributions: &mut program.task_distributions,
                    scenes: &mut program.scenes,
                },
                &mut reporter,
            );
        }
    }
    Checked { program, errors }
}

/// The folded name of the domain a definition refers to, or empty.
fn domain_of(definition: &Definition) -> String {
    let name = match definition {
        Definition::Domain(d) => Some(&d.name),
        Definition::Problem(p) => p.domain(),
        Definition::Tasks(t) => t.domain.as_ref(),
        Definition::Features(f) => f.domain.as_ref(),
        Definition::Scene(s) => s.sections.iter().find_map(|section| match section {
            atamp_lang::ast::SceneSection::Domain(name, _) => Some(name),
            _ => None,
        }),
        Definition::Module(_) => None,
    };
    name.map(|n| n.key().to_string()).unwrap_or_default()
}
