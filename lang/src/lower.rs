//! Lowering: from pest's parse tree to the AST. Each function is named after the grammar rule it
//! lowers (`lower_action` for `action`) and dispatches on `pair.as_rule()`.
//!
//! The grammar guarantees the shape of every pair, so the fallbacks here (an empty name, a
//! skipped pair) are never reached; they exist so that a grammar change shows up as a wrong
//! tree in a test, never as a panic on a user's file.

mod condition;
mod definitions;
mod domain;
mod problem;

pub use domain::KNOWN_REQUIREMENTS;

use pest::iterators::Pair;

use crate::ast::*;
use crate::diagnostic::ParseError;
use crate::grammar::Rule;
use crate::span::Span;

/// What lowering needs besides the pairs: where the parsed slice starts in the file, and
/// where to put the diagnostics lowering itself finds (duplicate keys, unknown flags).
pub(crate) struct Lowerer<'e> {
    /// Byte offset of the parsed slice within the file.
    pub offset: usize,
    /// Diagnostics found while lowering.
    pub errors: &'e mut Vec<ParseError>,
}

impl Lowerer<'_> {
    /// The file span of a pair.
    pub fn span(&self, pair: &Pair<'_, Rule>) -> Span {
        let span = pair.as_span();
        Span::new(span.start() + self.offset, span.end() + self.offset)
    }

    /// A name from a `name` or `qualified_name` pair.
    pub fn name(&self, pair: &Pair<'_, Rule>) -> Name {
        Name::new(pair.as_str().to_string(), self.span(pair))
    }

    /// A variable from a `variable` pair.
    pub fn variable(&self, pair: &Pair<'_, Rule>) -> Variable {
        Variable::new(pair.as_str().trim_start_matches('?').to_string(), self.span(pair))
    }

    /// A number from a `number` pair.
    pub fn number(&self, pair: &Pair<'_, Rule>) -> Number {
        let text = pair.as_str();
        Number { value: text.parse().unwrap_or(f64::NAN), text: text.to_string(), span: self.span(pair) }
    }

    /// A string from a `string` pair.
    pub fn string(&self, pair: &Pair<'_, Rule>) -> StringLiteral {
        let text = pair.as_str();
        let value = text.strip_prefix('"').and_then(|t| t.strip_suffix('"')).unwrap_or(text);
        StringLiteral { value: value.to_string(), span: self.span(pair) }
    }

    /// A name standing in for one the grammar guarantees but the tree lacks.
    pub fn missing_name(&self, parent: &Pair<'_, Rule>) -> Name {
        let span = self.span(parent);
        Name::new(String::new(), Span::new(span.start, span.start))
    }

    /// The first `name` child of `pair`, or a placeholder.
    pub fn first_name(&self, pair: &Pair<'_, Rule>) -> Name {
        children(pair)
            .find(|p| matches!(p.as_rule(), Rule::name | Rule::qualified_name))
            .map_or_else(|| self.missing_name(pair), |p| self.name(&p))
    }

    /// `term`: a variable or a name.
    pub fn lower_term(&self, pair: &Pair<'_, Rule>) -> Term {
        match pair.as_rule() {
            Rule::variable => Term::Variable(self.variable(pair)),
            _ => Term::Name(self.name(pair)),
        }
    }

    /// `type_ref`
    pub fn lower_type_ref(&self, pair: &Pair<'_, Rule>) -> TypeRef {
        match children(pair).next() {
            Some(inner) if inner.as_rule() == Rule::either_type => TypeRef::Either {
                types: children(&inner).map(|p| self.name(&p)).collect(),
                span: self.span(&inner),
            },
            Some(inner) => TypeRef::Name(self.name(&inner)),
            None => TypeRef::Name(self.missing_name(pair)),
        }
    }

    /// `type_suffix`, when `pair` is one.
    fn type_of_suffix(&self, pair: &Pair<'_, Rule>) -> Option<TypeRef> {
        children(pair).next().map(|inner| self.lower_type_ref(&inner))
    }

    /// `name_group`
    pub fn lower_name_group(&self, pair: &Pair<'_, Rule>) -> TypedGroup<Name> {
        let mut items = Vec::new();
        let mut type_ = None;
        for child in children(pair) {
            match child.as_rule() {
                Rule::name => items.push(self.name(&child)),
                Rule::type_suffix => type_ = self.type_of_suffix(&child),
                _ => {}
            }
        }
        TypedGroup { items, type_, span: self.span(pair) }
    }

    /// `typed_names`
    pub fn lower_typed_names(&self, pair: &Pair<'_, Rule>) -> TypedNames {
        children(pair).map(|group| self.lower_name_group(&group)).collect()
    }

    /// `variable_group`
    pub fn lower_variable_group(&self, pair: &Pair<'_, Rule>) -> TypedGroup<Variable> {
        let mut items = Vec::new();
        let mut type_ = None;
        for child in children(pair) {
            match child.as_rule() {
                Rule::variable => items.push(self.variable(&child)),
                Rule::type_suffix => type_ = self.type_of_suffix(&child),
                _ => {}
            }
        }
        TypedGroup { items, type_, span: self.span(pair) }
    }

    /// `typed_variables`
    pub fn lower_typed_variables(&self, pair: &Pair<'_, Rule>) -> TypedVariables {
        children(pair).map(|group| self.lower_variable_group(&group)).collect()
    }

    /// The `typed_variables` child of `pair`, or an empty list.
    pub fn typed_variables_in(&self, pair: &Pair<'_, Rule>) -> TypedVariables {
        children(pair)
            .find(|p| p.as_rule() == Rule::typed_variables)
            .map(|p| self.lower_typed_variables(&p))
            .unwrap_or_default()
    }

    /// `atom_skeleton`
    pub fn lower_atom_skeleton(&self, pair: &Pair<'_, Rule>) -> AtomSkeleton {
        AtomSkeleton {
            name: self.first_name(pair),
            parameters: self.typed_variables_in(pair),
            span: self.span(pair),
        }
    }

    /// `function_group`
    pub fn lower_function_group(&self, pair: &Pair<'_, Rule>) -> FunctionGroup {
        let mut functions = Vec::new();
        let mut value_type = None;
        for child in children(pair) {
            match child.as_rule() {
                Rule::atom_skeleton => functions.push(self.lower_atom_skeleton(&child)),
                Rule::value_type => value_type = Some(self.first_name(&child)),
                _ => {}
            }
        }
        FunctionGroup { functions, value_type, span: self.span(pair) }
    }

    /// `domain_ref`: the name in `(:domain NAME)`.
    pub fn lower_domain_ref(&self, pair: &Pair<'_, Rule>) -> Name {
        self.first_name(pair)
    }
}

/// The children of `pair` without its keyword tokens, which carry no information once the
/// rule itself is known.
pub(crate) fn children<'i>(pair: &Pair<'i, Rule>) -> impl Iterator<Item = Pair<'i, Rule>> {
    pair.clone().into_inner().filter(|p| crate::pest_error::keyword_text(p.as_rule()).is_none())
}
