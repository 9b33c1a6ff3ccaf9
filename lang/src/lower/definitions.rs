//! Lowering of task distributions and graph featurisations.

use pest::iterators::Pair;

use super::{children, Lowerer};
use crate::ast::*;
use crate::grammar::Rule;

impl Lowerer<'_> {
    /// Adds one `tasks_section` to `tasks`.
    pub fn lower_tasks_section(&mut self, pair: &Pair<'_, Rule>, tasks: &mut TaskDistribution) {
        match pair.as_rule() {
            Rule::domain_ref => tasks.domain = Some(self.lower_domain_ref(pair)),
            Rule::task_decl => tasks.tasks.push(self.lower_task_decl(pair)),
            _ => {}
        }
    }

    /// `task_decl`
    fn lower_task_decl(&mut self, pair: &Pair<'_, Rule>) -> TaskDecl {
        let mut task = TaskDecl {
            name: self.missing_name(pair),
            parameters: Vec::new(),
            goal: None,
            weight: None,
            span: self.span(pair),
        };
        let mut seen = Vec::new();
        for part in children(pair) {
            match part.as_rule() {
                Rule::task_signature => {
                    let mut pieces = children(&part);
                    if let Some(name) = pieces.next() {
                        task.name = self.name(&name);
                    }
                    task.parameters = pieces.map(|g| self.lower_task_parameter_group(&g)).collect();
                }
                Rule::goal_key | Rule::weight_key => {
                    if seen.contains(&part.as_rule()) {
                        let text = if part.as_rule() == Rule::goal_key { ":goal" } else { ":weight" };
                        let start = self.span(&part).start;
                        self.errors.push(crate::diagnostic::ParseError::new(
                            crate::diagnostic::ParseErrorKind::DuplicateKey {
                                key: text.to_string(),
                                form: ":task",
                            },
                            crate::span::Span::new(start, start + text.len()),
                        ));
                    }
                    seen.push(part.as_rule());
                    let Some(value) = children(&part).next() else { continue };
                    if part.as_rule() == Rule::goal_key {
                        task.goal = Some(self.lower_condition(&value));
                    } else {
                        task.weight = Some(self.number(&value));
                    }
                }
                _ => {}
            }
        }
        if task.goal.is_none() {
            self.missing_key(pair, ":goal", ":task");
        }
        task
    }

    /// `task_parameter_group`
    fn lower_task_parameter_group(&self, pair: &Pair<'_, Rule>) -> TaskParameterGroup {
        let mut variables = Vec::new();
        let mut type_ = None;
        for part in children(pair) {
            match part.as_rule() {
                Rule::variable => variables.push(self.variable(&part)),
                Rule::subset_type => {
                    type_ = Some(TaskParameterType::SubsetOf(
                        children(&part).map(|n| self.name(&n)).collect(),
                        self.span(&part),
                    ));
                }
                Rule::type_ref => type_ = Some(TaskParameterType::Type(self.lower_type_ref(&part))),
                _ => {}
            }
        }
        TaskParameterGroup { variables, type_, span: self.span(pair) }
    }

    /// Adds one `features_section` to `features`.
    pub fn lower_features_section(&mut self, pair: &Pair<'_, Rule>, features: &mut Featurisation) {
        match pair.as_rule() {
            Rule::domain_ref => features.domain = Some(self.lower_domain_ref(pair)),
            Rule::nodes => {
                let mut set = NodeSet {
                    variables: self.typed_variables_in(pair),
                    include: Vec::new(),
                    features: Vec::new(),
                    span: self.span(pair),
                };
                for part in children(pair) {
                    match part.as_rule() {
                        Rule::include_key => set.include = children(&part).map(|n| self.name(&n)).collect(),
                        Rule::call => set.features.push(self.lower_call(&part)),
                        _ => {}
                    }
                }
                features.nodes.push(set);
            }
            Rule::edges => features.edges.push(EdgeSet {
                variables: self.typed_variables_in(pair),
                features: children(pair)
                    .filter(|p| p.as_rule() == Rule::call)
                    .map(|p| self.lower_call(&p))
                    .collect(),
                span: self.span(pair),
            }),
            _ => {}
        }
    }
}

impl Lowerer<'_> {
    /// `builtin`
    pub fn lower_builtin(&self, pair: &Pair<'_, Rule>) -> Builtin {
        let mut builtin = Builtin {
            signature: AtomSkeleton {
                name: self.missing_name(pair),
                parameters: Vec::new(),
                span: self.span(pair),
            },
            result: None,
            width: None,
            options: Vec::new(),
            doc: None,
            span: self.span(pair),
        };
        for part in children(pair) {
            match part.as_rule() {
                Rule::atom_skeleton => builtin.signature = self.lower_atom_skeleton(&part),
                Rule::value_type => builtin.result = Some(self.first_name(&part)),
                Rule::width_key => builtin.width = children(&part).next().map(|n| self.lower_expression(&n)),
                Rule::options_key => builtin.options = children(&part).map(|n| self.name(&n)).collect(),
                Rule::doc_key => builtin.doc = children(&part).next().map(|s| self.string(&s)),
                _ => {}
            }
        }
        builtin
    }
}
