//! The parser: text in, `(File, diagnostics)` out, never failing as a whole.
//!
//! A linear scan (`cst`) finds the top-level forms; pest parses each form with the grammar.
//! When a form does not parse, its header and each section are parsed on their own, so that
//! every independent error of the file is reported in one run.

use pest::Parser as _;

use crate::ast::*;
use crate::cst::{self, Item, ItemKind, Tree};
use crate::diagnostic::{closest, DefinitionKind, ParseError, ParseErrorKind, Severity, MAX_ERRORS};
use crate::grammar::{AtampParser, Rule};
use crate::lower::{children, Lowerer};
use crate::pest_error;
use crate::span::Span;

/// What parsing a file produced: the syntax tree of everything that parsed, the lossless tree
/// the formatter prints, and every diagnostic.
#[derive(Debug)]
pub struct Parsed {
    /// The definitions that parsed (whole, or with their broken sections left out).
    pub file: File,
    /// The lossless s-expression tree of the file.
    pub tree: Tree,
    /// Every diagnostic, in source order.
    pub errors: Vec<ParseError>,
}

impl Parsed {
    /// Whether any diagnostic is an error (warnings do not count).
    pub fn has_errors(&self) -> bool {
        self.errors.iter().any(|e| e.severity() == Severity::Error)
    }
}

/// What parsing a file for checking produced: the syntax tree and every diagnostic, without
/// the lossless tree, which only the formatter needs.
#[derive(Debug)]
pub struct Syntax {
    /// The definitions that parsed (whole, or with their broken sections left out).
    pub file: File,
    /// Every diagnostic, in source order.
    pub errors: Vec<ParseError>,
}

impl Syntax {
    /// Whether any diagnostic is an error (warnings do not count).
    pub fn has_errors(&self) -> bool {
        self.errors.iter().any(|e| e.severity() == Severity::Error)
    }
}

/// Whether parsing keeps the lossless tree or frees each section's part of it once lowered.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Keep {
    Tree,
    SyntaxOnly,
}

/// Parses raw bytes: checks that they are UTF-8 first, so that a binary file gets a diagnostic
/// with a position rather than a failure.
pub fn parse_bytes(bytes: &[u8]) -> Parsed {
    match std::str::from_utf8(bytes) {
        Ok(src) => parse(src),
        Err(error) => {
            Parsed { file: File::default(), tree: Tree::default(), errors: vec![utf8_error(bytes, &error)] }
        }
    }
}

/// [`parse_bytes`] for checking: the same syntax tree and diagnostics, but each section's part
/// of the lossless tree is freed as soon as it is lowered, so a large file never holds both trees
/// whole at once.
pub fn parse_syntax_bytes(bytes: &[u8]) -> Syntax {
    match std::str::from_utf8(bytes) {
        Ok(src) => {
            let (file, _, errors) = parse_keeping(src, Keep::SyntaxOnly);
            Syntax { file, errors }
        }
        Err(error) => Syntax { file: File::default(), errors: vec![utf8_error(bytes, &error)] },
    }
}

/// The diagnostic for bytes that are not UTF-8, at the first bad byte.
fn utf8_error(bytes: &[u8], error: &std::str::Utf8Error) -> ParseError {
    let start = error.valid_up_to();
    let end = start + error.error_len().unwrap_or(bytes.len() - start).max(1);
    ParseError::new(ParseErrorKind::InvalidUtf8, Span::new(start, end.min(bytes.len())))
}

/// Parses one file's text.
pub fn parse(src: &str) -> Parsed {
    let (file, tree, errors) = parse_keeping(src, Keep::Tree);
    Parsed { file, tree, errors }
}

fn parse_keeping(src: &str, keep: Keep) -> (File, Tree, Vec<ParseError>) {
    let mut errors = Vec::new();
    let mut tree = cst::scan(src, &mut errors);
    let mut file = File::default();
    let mut saw_form = !errors.is_empty();
    for item in &mut tree.items {
        if item.is_comment() {
            continue;
        }
        saw_form = true;
        if count_errors(&errors) >= MAX_ERRORS {
            if !errors.iter().any(|e| matches!(e.kind, ParseErrorKind::TooManyErrors { .. })) {
                errors.push(ParseError::new(ParseErrorKind::TooManyErrors { limit: MAX_ERRORS }, item.span));
            }
            break;
        }
        if let Some(definition) = parse_form(src, item, &mut errors, keep) {
            file.definitions.push(definition);
        }
    }
    if !saw_form {
        errors.push(ParseError::new(ParseErrorKind::EmptyFile, Span::new(0, 0)));
    }
    errors.sort_by_key(|e| (e.span.start, e.span.end));
    if keep == Keep::SyntaxOnly {
        tree = Tree::default();
    }
    (file, tree, errors)
}

fn count_errors(errors: &[ParseError]) -> usize {
    errors.iter().filter(|e| e.severity() == Severity::Error).count()
}

/// The source text of an item.
fn text<'s>(src: &'s str, item: &Item) -> &'s str {
    src.get(item.span.start..item.span.end).unwrap_or_default()
}

/// The non-comment children of a list item.
fn significant(item: &Item) -> Vec<&Item> {
    item.children().map(|c| c.iter().filter(|i| !i.is_comment()).collect()).unwrap_or_default()
}

/// A short description of an item for messages: `` `word` `` or `` `(head …)` ``.
fn describe(src: &str, item: &Item) -> String {
    match &item.kind {
        ItemKind::List(_) => match significant(item).first() {
            Some(head) if matches!(head.kind, ItemKind::Atom) => {
                let head: String = text(src, head).chars().take(40).collect();
                format!("`({head} …)`")
            }
            _ => "a list".to_string(),
        },
        _ => {
            let shown: String = text(src, item).chars().take(40).collect();
            format!("`{shown}`")
        }
    }
}

/// Parses one top-level form, recovering at its sections when it does not parse whole.
fn parse_form(src: &str, item: &mut Item, errors: &mut Vec<ParseError>, keep: Keep) -> Option<Definition> {
    let kind = definition_kind(src, item, errors)?;
    if let Some(definition) = parse_by_parts(src, item, kind, errors, keep) {
        return Some(definition);
    }
    let form_text = text(src, item);
    let offset = item.span.start;
    let mut own_errors = Vec::new();
    if let Ok(mut pairs) = AtampParser::parse(Rule::definition_only, form_text) {
        let definition = pairs.next().and_then(|only| children(&only).next()).and_then(|pair| {
            let mut lowerer = Lowerer { offset, errors: &mut own_errors };
            lower_definition(&mut lowerer, kind, &pair)
        });
        errors.append(&mut own_errors);
        return definition;
    }
    let parts = significant(item);
    recover(src, item, kind, &parts, errors)
}

/// The kind of definition a top-level form's header names, or an error when the form is not
/// `(define (KIND NAME) …)` with a known kind.
fn definition_kind(src: &str, item: &Item, errors: &mut Vec<ParseError>) -> Option<DefinitionKind> {
    let parts = significant(item);
    let is_define = matches!(item.kind, ItemKind::List(_))
        && parts.first().is_some_and(|head| text(src, head).eq_ignore_ascii_case("define"));
    if !is_define {
        let found = describe(src, item);
        errors.push(ParseError::new(ParseErrorKind::ExpectedDefine { found }, item.span));
        return None;
    }
    let Some(header) = parts.get(1) else {
        let kind = ParseErrorKind::Syntax {
            expected: vec!["`(domain NAME)`, `(problem NAME)` or another definition header".into()],
            found: "`)`".into(),
            form_shape: crate::shapes::shape_of("define"),
        };
        errors.push(ParseError::new(kind, Span::new(item.span.end - 1, item.span.end)));
        return None;
    };
    let kind_word = significant(header).first().map(|w| text(src, w)).unwrap_or_default();
    let kind = DefinitionKind::from_keyword(kind_word);
    if kind.is_none() {
        let keywords: Vec<&str> = DefinitionKind::ALL.iter().map(|k| k.keyword()).collect();
        let (found, span) = match significant(header).first() {
            Some(word) if matches!(word.kind, ItemKind::Atom) => (kind_word.to_string(), word.span),
            _ => (describe(src, header), header.span),
        };
        let suggestion = closest(&found, &keywords);
        errors.push(ParseError::new(ParseErrorKind::UnknownDefinitionKind { found, suggestion }, span));
    }
    kind
}

/// Parses a form part by part: its header, then each section straight from the tree where
/// `direct` covers it, else with pest's rule for one section. Only one section's pest pairs are
/// alive at a time, rather than a whole domain's; with [`Keep::SyntaxOnly`], each section's part
/// of the lossless tree is freed once lowered. `None` when a part does not parse: the form is
/// then parsed whole (and recovered from) as before, so its diagnostics are the grammar's.
///
/// The parts of a form are separated by nothing but spaces and comments, as the grammar's
/// `WHITESPACE` and `COMMENT` read them, except for NUL bytes, which the scan steps over: a
/// form holding one is left to the whole parse.
fn parse_by_parts(
    src: &str,
    form: &mut Item,
    kind: DefinitionKind,
    errors: &mut Vec<ParseError>,
    keep: Keep,
) -> Option<Definition> {
    if text(src, form).as_bytes().contains(&0) {
        return None;
    }
    let sections: Vec<usize> = match &form.kind {
        ItemKind::List(children) => {
            children.iter().enumerate().filter(|(_, c)| !c.is_comment()).map(|(i, _)| i).collect()
        }
        _ => return None,
    };
    let header = form.children().and_then(|children| children.get(*sections.get(1)?))?;
    let name = header_name(src, kind, header)?;
    let mut definition = empty_definition(kind, name, form.span);
    reserve_sections(&mut definition, sections.len().saturating_sub(2));
    let mut own_errors = Vec::new();
    let mut freed = false;
    for &index in sections.iter().skip(2) {
        let section = form.children().and_then(|children| children.get(index))?;
        if !add_section_by_itself(src, &mut definition, section, kind, &mut own_errors) {
            if freed {
                // The whole parse and the recovery read every section: give the form back its
                // lossless tree.
                *form = cst::rescan_form(src, form.span)?;
            }
            return None;
        }
        if keep == Keep::SyntaxOnly {
            if let ItemKind::List(children) = &mut form.kind {
                if let Some(ItemKind::List(grandchildren)) = children.get_mut(index).map(|c| &mut c.kind) {
                    *grandchildren = Vec::new();
                    freed = true;
                }
            }
        }
    }
    errors.append(&mut own_errors);
    Some(definition)
}

/// Lowers one section into `definition`, from the tree where `direct` covers it, else with
/// pest's rule for a section of `kind`; false when it does not parse on its own.
fn add_section_by_itself(
    src: &str,
    definition: &mut Definition,
    section: &Item,
    kind: DefinitionKind,
    errors: &mut Vec<ParseError>,
) -> bool {
    if add_direct_section(src, definition, section, errors) {
        return true;
    }
    let (_, section_rule) = recovery_rules(kind);
    let Ok(mut pairs) = AtampParser::parse(section_rule, text(src, section)) else { return false };
    let Some(only) = pairs.next() else { return false };
    let mut lowerer = Lowerer { offset: section.span.start, errors };
    for pair in children(&only).filter(|pair| pair.as_rule() != Rule::EOI) {
        add_section(&mut lowerer, definition, &pair);
    }
    true
}

/// Room for `n` sections, so that a domain of thousands of actions is not copied as its
/// vector of sections doubles.
fn reserve_sections(definition: &mut Definition, n: usize) {
    match definition {
        Definition::Domain(domain) => domain.sections.reserve_exact(n),
        Definition::Problem(problem) => problem.sections.reserve_exact(n),
        Definition::Scene(scene) => scene.sections.reserve_exact(n),
        _ => {}
    }
}

/// The name in a header `(KIND NAME)` whose keyword the caller has read: a `name`, or a
/// `qualified_name` for modules, as the header rules say.
fn header_name(src: &str, kind: DefinitionKind, header: &Item) -> Option<Name> {
    let words = significant(header);
    let [_, name] = words.as_slice() else { return None };
    let text = src.get(name.span.start..name.span.end).filter(|_| matches!(name.kind, ItemKind::Atom))?;
    let valid = match kind {
        DefinitionKind::Module => crate::direct::is_qualified_name(text),
        _ => crate::direct::is_name(text),
    };
    valid.then(|| Name::new(text.to_string(), name.span))
}

/// Lowers `section` into `definition` straight from the tree; false when `direct` does not
/// cover it (and nothing was added).
fn add_direct_section(
    src: &str,
    definition: &mut Definition,
    section: &Item,
    errors: &mut Vec<ParseError>,
) -> bool {
    match definition {
        Definition::Domain(domain) => crate::direct::domain_section(src, section, errors)
            .map(|lowered| domain.sections.push(lowered))
            .is_some(),
        Definition::Problem(problem) => crate::direct::problem_section(src, section, errors)
            .map(|lowered| problem.sections.push(lowered))
            .is_some(),
        _ => false,
    }
}

/// Lowers a whole definition that parsed.
fn lower_definition(
    lowerer: &mut Lowerer<'_>,
    kind: DefinitionKind,
    pair: &pest::iterators::Pair<'_, Rule>,
) -> Option<Definition> {
    let mut parts = children(pair);
    let header = parts.next()?;
    let name = lowerer.first_name(&header);
    let span = lowerer.span(pair);
    let mut definition = empty_definition(kind, name, span);
    for section in parts {
        add_section(lowerer, &mut definition, &section);
    }
    Some(definition)
}

/// A definition of `kind` with no sections yet.
fn empty_definition(kind: DefinitionKind, name: Name, span: Span) -> Definition {
    match kind {
        DefinitionKind::Domain => Definition::Domain(Domain { name, sections: Vec::new(), span }),
        DefinitionKind::Problem => Definition::Problem(Problem { name, sections: Vec::new(), span }),
        DefinitionKind::Tasks => {
            Definition::Tasks(TaskDistribution { name, domain: None, tasks: Vec::new(), span })
        }
        DefinitionKind::Features => Definition::Features(Featurisation {
            name,
            domain: None,
            nodes: Vec::new(),
            edges: Vec::new(),
            span,
        }),
        DefinitionKind::Scene => Definition::Scene(Scene { name, sections: Vec::new(), span }),
        DefinitionKind::Module => {
            Definition::Module(Module { name, imports: Vec::new(), builtins: Vec::new(), span })
        }
    }
}

/// Lowers one section pair into `definition`.
fn add_section(
    lowerer: &mut Lowerer<'_>,
    definition: &mut Definition,
    pair: &pest::iterators::Pair<'_, Rule>,
) {
    match definition {
        Definition::Domain(domain) => {
            if let Some(section) = lowerer.lower_domain_section(pair) {
                domain.sections.push(section);
            }
        }
        Definition::Problem(problem) => {
            if let Some(section) = lowerer.lower_problem_section(pair) {
                problem.sections.push(section);
            }
        }
        Definition::Tasks(tasks) => lowerer.lower_tasks_section(pair, tasks),
        Definition::Features(features) => lowerer.lower_features_section(pair, features),
        Definition::Scene(scene) => {
            if let Some(section) = lowerer.lower_scene_section(pair) {
                scene.sections.push(section);
            }
        }
        Definition::Module(module) => match pair.as_rule() {
            Rule::builtin => module.builtins.push(lowerer.lower_builtin(pair)),
            Rule::import => module.imports.extend(lowerer.lower_import(pair)),
            _ => {}
        },
    }
}

/// Parses `text` with pest's error detail on, which tracks literal tokens such as `)` and so
/// gives better messages at a cost only worth paying once a form is known to be broken. The
/// setting is process-wide, so the lock keeps concurrent recoveries from switching it off
/// under one another (a clean parse that sees it on is merely slower).
fn parse_detailed(
    rule: Rule,
    text: &str,
) -> Result<pest::iterators::Pairs<'_, Rule>, Box<pest::error::Error<Rule>>> {
    static DETAIL: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _guard = DETAIL.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    pest::set_error_detail(true);
    let result = AtampParser::parse(rule, text).map_err(Box::new);
    pest::set_error_detail(false);
    result
}

/// The rules that parse a header and a section of `kind` on their own.
fn recovery_rules(kind: DefinitionKind) -> (Rule, Rule) {
    match kind {
        DefinitionKind::Domain => (Rule::domain_head_only, Rule::domain_section_only),
        DefinitionKind::Problem => (Rule::problem_head_only, Rule::problem_section_only),
        DefinitionKind::Tasks => (Rule::tasks_head_only, Rule::tasks_section_only),
        DefinitionKind::Features => (Rule::features_head_only, Rule::features_section_only),
        DefinitionKind::Scene => (Rule::scene_head_only, Rule::scene_section_only),
        DefinitionKind::Module => (Rule::module_head_only, Rule::module_section_only),
    }
}

/// Parses the header and each section of a form that did not parse whole, reporting each
/// broken part and keeping the rest.
fn recover(
    src: &str,
    item: &Item,
    kind: DefinitionKind,
    parts: &[&Item],
    errors: &mut Vec<ParseError>,
) -> Option<Definition> {
    let (head_rule, section_rule) = recovery_rules(kind);
    let before = errors.len();
    let header = parts[1];
    let head_text = src.get(item.span.start..header.span.end).unwrap_or_default();
    let mut lowered_errors = Vec::new();
    let name = match parse_detailed(head_rule, head_text) {
        Ok(pairs) => {
            let lowerer = Lowerer { offset: item.span.start, errors: &mut lowered_errors };
            pairs.flatten().find(|p| p.as_rule() == Rule::name).map(|p| lowerer.name(&p))
        }
        Err(error) => {
            errors.push(pest_error::convert(&error, src, item.span.start, item));
            None
        }
    };
    let name = name.unwrap_or(Name::new(String::new(), header.span));
    let mut definition = empty_definition(kind, name, item.span);

    for section in &parts[2..] {
        if count_errors(errors) >= MAX_ERRORS {
            break;
        }
        let head = significant(section).first().map(|h| text(src, h)).unwrap_or_default();
        if !matches!(section.kind, ItemKind::List(_)) || !head.starts_with(':') {
            errors.push(ParseError::new(ParseErrorKind::ExpectedSection { definition: kind }, section.span));
            continue;
        }
        if !kind.sections().iter().any(|s| s.eq_ignore_ascii_case(head)) {
            let head_item = significant(section).first().map_or(section.span, |h| h.span);
            errors.push(ParseError::new(
                ParseErrorKind::UnknownSection {
                    found: head.to_string(),
                    definition: kind,
                    suggestion: closest(head, kind.sections()),
                },
                head_item,
            ));
            continue;
        }
        match parse_detailed(section_rule, text(src, section)) {
            Ok(mut pairs) => {
                let mut lowerer = Lowerer { offset: section.span.start, errors: &mut lowered_errors };
                if let Some(pair) = pairs.next().and_then(|only| children(&only).next()) {
                    add_section(&mut lowerer, &mut definition, &pair);
                }
            }
            Err(error) => errors.push(pest_error::convert(&error, src, section.span.start, item)),
        }
    }
    errors.append(&mut lowered_errors);
    if errors.len() == before {
        // Every part parsed on its own although the whole did not: report the whole form's
        // error rather than saying nothing.
        if let Err(error) = parse_detailed(Rule::definition_only, text(src, item)) {
            errors.push(pest_error::convert(&error, src, item.span.start, item));
        }
    }
    Some(definition)
}
