//! Document symbols: the file's definitions, each with its sections and the names they declare
//! (actions, predicates, types, tasks, …), for an editor's outline.

use lsp_types::{DocumentSymbol, SymbolKind};

use atamp_lang::ast::*;
use atamp_lang::Span;

use crate::workspace::SourceFile;

/// The outline of `source`.
#[allow(deprecated)] // `DocumentSymbol::deprecated` must be written, though the protocol deprecates it.
pub fn outline(source: &SourceFile) -> Vec<DocumentSymbol> {
    let symbol = |name: &str,
                  detail: Option<String>,
                  kind: SymbolKind,
                  form: Span,
                  selection: Span,
                  children: Vec<DocumentSymbol>| {
        DocumentSymbol {
            name: name.to_string(),
            detail,
            kind,
            tags: None,
            deprecated: None,
            range: source.lines.range(&source.text, form),
            selection_range: source.lines.range(&source.text, selection),
            children: (!children.is_empty()).then_some(children),
        }
    };
    let names = |groups: &TypedNames, kind: SymbolKind| -> Vec<DocumentSymbol> {
        groups
            .iter()
            .flat_map(|group| group.items.iter().map(move |item| (group, item)))
            .map(|(group, item)| {
                let detail = group.type_.as_ref().map(|t| match t {
                    TypeRef::Name(n) => n.text.clone(),
                    TypeRef::Either { .. } => "either".to_string(),
                });
                symbol(&item.text, detail, kind, item.span, item.span, Vec::new())
            })
            .collect()
    };
    let mut outline = Vec::new();
    for definition in &source.parsed.file.definitions {
        let name = definition.name();
        let mut children = Vec::new();
        match definition {
            Definition::Domain(domain) => {
                for section in &domain.sections {
                    match section {
                        DomainSection::Types(groups, span) => {
                            children.push(symbol(
                                ":types",
                                None,
                                SymbolKind::NAMESPACE,
                                *span,
                                *span,
                                names(groups, SymbolKind::CLASS),
                            ));
                        }
                        DomainSection::Constants(groups, span) => {
                            children.push(symbol(
                                ":constants",
                                None,
                                SymbolKind::NAMESPACE,
                                *span,
                                *span,
                                names(groups, SymbolKind::CONSTANT),
                            ));
                        }
                        DomainSection::Predicates(skeletons, span) => {
                            let predicates = skeletons
                                .iter()
                                .map(|s| {
                                    symbol(
                                        &s.name.text,
                                        None,
                                        SymbolKind::FUNCTION,
                                        s.span,
                                        s.name.span,
                                        Vec::new(),
                                    )
                                })
                                .collect();
                            children.push(symbol(
                                ":predicates",
                                None,
                                SymbolKind::NAMESPACE,
                                *span,
                                *span,
                                predicates,
                            ));
                        }
                        DomainSection::Functions(groups, span) | DomainSection::State(groups, span) => {
                            let keyword = if matches!(section, DomainSection::State(..)) {
                                ":state"
                            } else {
                                ":functions"
                            };
                            let functions = groups
                                .iter()
                                .flat_map(|g| &g.functions)
                                .map(|s| {
                                    symbol(
                                        &s.name.text,
                                        None,
                                        SymbolKind::FIELD,
                                        s.span,
                                        s.name.span,
                                        Vec::new(),
                                    )
                                })
                                .collect();
                            children.push(symbol(
                                keyword,
                                None,
                                SymbolKind::NAMESPACE,
                                *span,
                                *span,
                                functions,
                            ));
                        }
                        DomainSection::Action(action) => {
                            children.push(symbol(
                                &action.name.text,
                                Some(":action".into()),
                                SymbolKind::METHOD,
                                action.span,
                                action.name.span,
                                Vec::new(),
                            ));
                        }
                        DomainSection::Derived(derived) => {
                            children.push(symbol(
                                &derived.head.name.text,
                                Some(":derived".into()),
                                SymbolKind::FUNCTION,
                                derived.span,
                                derived.head.name.span,
                                Vec::new(),
                            ));
                        }
                        DomainSection::Observe(observation) => {
                            children.push(symbol(
                                &observation.head.name.text,
                                Some(":observe".into()),
                                SymbolKind::EVENT,
                                observation.span,
                                observation.head.name.span,
                                Vec::new(),
                            ));
                        }
                        DomainSection::Test(test) => {
                            children.push(symbol(
                                &test.head.name.text,
                                Some(":test".into()),
                                SymbolKind::FUNCTION,
                                test.span,
                                test.head.name.span,
                                Vec::new(),
                            ));
                        }
                        DomainSection::Sampler(sampler) => {
                            children.push(symbol(
                                &sampler.name.text,
                                Some(":sampler".into()),
                                SymbolKind::FUNCTION,
                                sampler.span,
                                sampler.name.span,
                                Vec::new(),
                            ));
                        }
                        DomainSection::Region(region) => {
                            children.push(symbol(
                                &region.name.text,
                                Some(":region".into()),
                                SymbolKind::OBJECT,
                                region.span,
                                region.name.span,
                                Vec::new(),
                            ));
                        }
                        DomainSection::Robot(robot) => {
                            children.push(symbol(
                                &robot.name.text,
                                Some(":robot".into()),
                                SymbolKind::OBJECT,
                                robot.span,
                                robot.name.span,
                                Vec::new(),
                            ));
                        }
                        DomainSection::Requirements(_, span) => children.push(symbol(
                            ":requirements",
                            None,
                            SymbolKind::KEY,
                            *span,
                            *span,
                            Vec::new(),
                        )),
                        DomainSection::Import(_, span) => {
                            children.push(symbol(":import", None, SymbolKind::KEY, *span, *span, Vec::new()))
                        }
                        DomainSection::Workspace(_, span) => children.push(symbol(
                            ":workspace",
                            None,
                            SymbolKind::KEY,
                            *span,
                            *span,
                            Vec::new(),
                        )),
                        DomainSection::Shape(shape) => {
                            children.push(symbol(
                                &shape.target.text,
                                Some(":shape".into()),
                                SymbolKind::PROPERTY,
                                shape.span,
                                shape.target.span,
                                Vec::new(),
                            ));
                        }
                    }
                }
            }
            Definition::Problem(problem) => {
                for section in &problem.sections {
                    match section {
                        ProblemSection::Objects(groups, span) => {
                            children.push(symbol(
                                ":objects",
                                None,
                                SymbolKind::NAMESPACE,
                                *span,
                                *span,
                                names(groups, SymbolKind::CONSTANT),
                            ));
                        }
                        ProblemSection::Init(_, span) => {
                            children.push(symbol(":init", None, SymbolKind::KEY, *span, *span, Vec::new()))
                        }
                        ProblemSection::Goal(_, span) => {
                            children.push(symbol(":goal", None, SymbolKind::KEY, *span, *span, Vec::new()))
                        }
                        ProblemSection::Metric(_, _, span) => {
                            children.push(symbol(":metric", None, SymbolKind::KEY, *span, *span, Vec::new()))
                        }
                        ProblemSection::Domain(..) | ProblemSection::Requirements(..) => {}
                    }
                }
            }
            Definition::Tasks(tasks) => {
                for task in &tasks.tasks {
                    children.push(symbol(
                        &task.name.text,
                        Some(":task".into()),
                        SymbolKind::EVENT,
                        task.span,
                        task.name.span,
                        Vec::new(),
                    ));
                }
            }
            Definition::Scene(scene) => {
                for section in &scene.sections {
                    match section {
                        SceneSection::Objects(groups, span) => {
                            children.push(symbol(
                                ":objects",
                                None,
                                SymbolKind::NAMESPACE,
                                *span,
                                *span,
                                names(groups, SymbolKind::CONSTANT),
                            ));
                        }
                        SceneSection::Init(_, span) => {
                            children.push(symbol(":init", None, SymbolKind::KEY, *span, *span, Vec::new()))
                        }
                        SceneSection::Place(place) => children.push(symbol(
                            ":place",
                            None,
                            SymbolKind::KEY,
                            place.span,
                            place.span,
                            Vec::new(),
                        )),
                        SceneSection::Domain(..) => {}
                    }
                }
            }
            Definition::Features(features) => {
                for nodes in &features.nodes {
                    children.push(symbol(
                        ":nodes",
                        None,
                        SymbolKind::KEY,
                        nodes.span,
                        nodes.span,
                        Vec::new(),
                    ));
                }
                for edges in &features.edges {
                    children.push(symbol(
                        ":edges",
                        None,
                        SymbolKind::KEY,
                        edges.span,
                        edges.span,
                        Vec::new(),
                    ));
                }
            }
            Definition::Module(module) => {
                for builtin in &module.builtins {
                    let name = &builtin.signature.name;
                    children.push(symbol(
                        &name.text,
                        Some(":builtin".into()),
                        SymbolKind::FUNCTION,
                        builtin.span,
                        name.span,
                        Vec::new(),
                    ));
                }
            }
        }
        outline.push(symbol(
            &name.text,
            Some(definition.keyword().to_string()),
            SymbolKind::MODULE,
            definition.span(),
            name.span,
            children,
        ));
    }
    outline
}
