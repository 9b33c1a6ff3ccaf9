//! Lowering of conditions, effects and expressions.

use pest::iterators::Pair;

use super::{children, Lowerer};
use crate::ast::*;
use crate::grammar::Rule;

impl Lowerer<'_> {
    /// `condition`
    pub fn lower_condition(&self, pair: &Pair<'_, Rule>) -> Condition {
        let inner = match pair.as_rule() {
            Rule::condition => children(pair).next(),
            _ => Some(pair.clone()),
        };
        let Some(inner) = inner else {
            return Condition::And(Vec::new(), self.span(pair));
        };
        let span = self.span(&inner);
        let mut parts = children(&inner);
        match inner.as_rule() {
            Rule::and_condition => Condition::And(parts.map(|p| self.lower_condition(&p)).collect(), span),
            Rule::or_condition => Condition::Or(parts.map(|p| self.lower_condition(&p)).collect(), span),
            Rule::not_condition => Condition::Not(Box::new(self.next_condition(&mut parts, &inner)), span),
            Rule::imply_condition => {
                let antecedent = self.next_condition(&mut parts, &inner);
                let consequent = self.next_condition(&mut parts, &inner);
                Condition::Imply(Box::new(antecedent), Box::new(consequent), span)
            }
            Rule::exists_condition | Rule::forall_condition => {
                let variables = parts.next().map(|p| self.lower_typed_variables(&p)).unwrap_or_default();
                let body = Box::new(self.next_condition(&mut parts, &inner));
                if inner.as_rule() == Rule::exists_condition {
                    Condition::Exists(variables, body, span)
                } else {
                    Condition::Forall(variables, body, span)
                }
            }
            Rule::comparison => {
                let operator = match parts.next().map(|p| p.as_str().to_string()).as_deref() {
                    Some("<") => Comparison::Less,
                    Some("<=") => Comparison::LessEqual,
                    Some(">") => Comparison::Greater,
                    Some(">=") => Comparison::GreaterEqual,
                    _ => Comparison::Equal,
                };
                let left = self.next_expression(&mut parts, &inner);
                let right = self.next_expression(&mut parts, &inner);
                Condition::Compare(operator, Box::new(left), Box::new(right), span)
            }
            _ => Condition::Atom(self.lower_atom(&inner)),
        }
    }

    fn next_condition<'i>(
        &self,
        parts: &mut impl Iterator<Item = Pair<'i, Rule>>,
        parent: &Pair<'i, Rule>,
    ) -> Condition {
        match parts.next() {
            Some(p) => self.lower_condition(&p),
            None => Condition::And(Vec::new(), self.span(parent)),
        }
    }

    /// `atom`
    pub fn lower_atom(&self, pair: &Pair<'_, Rule>) -> Atom {
        let mut parts = children(pair);
        let predicate = parts.next().map_or_else(|| self.missing_name(pair), |p| self.name(&p));
        Atom { predicate, arguments: parts.map(|p| self.lower_term(&p)).collect(), span: self.span(pair) }
    }

    /// `effect`
    pub fn lower_effect(&self, pair: &Pair<'_, Rule>) -> Effect {
        let inner = match pair.as_rule() {
            Rule::effect => children(pair).next(),
            _ => Some(pair.clone()),
        };
        let Some(inner) = inner else {
            return Effect::And(Vec::new(), self.span(pair));
        };
        let span = self.span(&inner);
        let mut parts = children(&inner);
        match inner.as_rule() {
            Rule::and_effect => Effect::And(parts.map(|p| self.lower_effect(&p)).collect(), span),
            Rule::forall_effect => {
                let variables = parts.next().map(|p| self.lower_typed_variables(&p)).unwrap_or_default();
                let body = self.next_effect(&mut parts, &inner);
                Effect::Forall(variables, Box::new(body), span)
            }
            Rule::when_effect => {
                let condition = self.next_condition(&mut parts, &inner);
                let body = self.next_effect(&mut parts, &inner);
                Effect::When(condition, Box::new(body), span)
            }
            Rule::not_effect => {
                let atom = parts.next().map_or_else(
                    || Atom { predicate: self.missing_name(&inner), arguments: Vec::new(), span },
                    |p| self.lower_atom(&p),
                );
                Effect::Delete(atom, span)
            }
            Rule::numeric_effect => {
                let operator =
                    parts.next().and_then(|p| p.into_inner().next()).map_or(Assignment::Assign, |keyword| {
                        match keyword.as_rule() {
                            Rule::kw_increase => Assignment::Increase,
                            Rule::kw_decrease => Assignment::Decrease,
                            Rule::kw_scale_up => Assignment::ScaleUp,
                            Rule::kw_scale_down => Assignment::ScaleDown,
                            _ => Assignment::Assign,
                        }
                    });
                let target = match parts.next() {
                    Some(p) => self.lower_function_term(&p),
                    None => self.empty_function_term(&inner),
                };
                let value = self.next_expression(&mut parts, &inner);
                Effect::Numeric(operator, Box::new(target), value, span)
            }
            _ => Effect::Add(self.lower_atom(&inner)),
        }
    }

    fn next_effect<'i>(
        &self,
        parts: &mut impl Iterator<Item = Pair<'i, Rule>>,
        parent: &Pair<'i, Rule>,
    ) -> Effect {
        match parts.next() {
            Some(p) => self.lower_effect(&p),
            None => Effect::And(Vec::new(), self.span(parent)),
        }
    }

    /// `function_term`
    pub fn lower_function_term(&self, pair: &Pair<'_, Rule>) -> FunctionTerm {
        let mut parts = children(pair);
        let function = parts.next().map_or_else(|| self.missing_name(pair), |p| self.name(&p));
        FunctionTerm {
            function,
            arguments: parts.map(|p| self.lower_term(&p)).collect(),
            parenthesised: pair.as_str().starts_with('('),
            span: self.span(pair),
        }
    }

    fn empty_function_term(&self, parent: &Pair<'_, Rule>) -> FunctionTerm {
        FunctionTerm {
            function: self.missing_name(parent),
            arguments: Vec::new(),
            parenthesised: true,
            span: self.span(parent),
        }
    }

    /// `expression`
    pub fn lower_expression(&self, pair: &Pair<'_, Rule>) -> Expression {
        let inner = match pair.as_rule() {
            Rule::expression => children(pair).next(),
            _ => Some(pair.clone()),
        };
        let Some(inner) = inner else {
            return Expression::Name(self.missing_name(pair));
        };
        match inner.as_rule() {
            Rule::number => Expression::Number(self.number(&inner)),
            Rule::variable => Expression::Variable(self.variable(&inner)),
            Rule::string => Expression::String(self.string(&inner)),
            Rule::arithmetic => {
                let mut parts = children(&inner);
                let operator = match parts.next().map(|p| p.as_str().to_string()).as_deref() {
                    Some("+") => ArithmeticOperator::Add,
                    Some("-") => ArithmeticOperator::Subtract,
                    Some("*") => ArithmeticOperator::Multiply,
                    _ => ArithmeticOperator::Divide,
                };
                let operands = parts.map(|p| self.lower_expression(&p)).collect();
                Expression::Arithmetic(operator, operands, self.span(&inner))
            }
            Rule::call => Expression::Call(Box::new(self.lower_call(&inner))),
            _ => Expression::Name(self.name(&inner)),
        }
    }

    fn next_expression<'i>(
        &self,
        parts: &mut impl Iterator<Item = Pair<'i, Rule>>,
        parent: &Pair<'i, Rule>,
    ) -> Expression {
        match parts.next() {
            Some(p) => self.lower_expression(&p),
            None => Expression::Name(self.missing_name(parent)),
        }
    }

    /// `call`
    pub fn lower_call(&self, pair: &Pair<'_, Rule>) -> Call {
        let mut parts = children(pair);
        let function = parts.next().map_or_else(|| self.missing_name(pair), |p| self.name(&p));
        let mut arguments = Vec::new();
        let mut options = Vec::new();
        for part in parts {
            match part.as_rule() {
                Rule::keyword_argument => options.push(self.lower_keyword_argument(&part)),
                _ => arguments.push(self.lower_expression(&part)),
            }
        }
        Call { function, arguments, options, span: self.span(pair) }
    }

    /// `keyword_argument`
    fn lower_keyword_argument(&self, pair: &Pair<'_, Rule>) -> KeywordArgument {
        let mut parts = children(pair);
        let key = parts.next().map_or_else(
            || self.missing_name(pair),
            |p| Name::new(p.as_str().trim_start_matches(':').to_string(), self.span(&p)),
        );
        let value = parts.next().map(|p| self.lower_expression(&p));
        KeywordArgument { key, value, span: self.span(pair) }
    }
}
