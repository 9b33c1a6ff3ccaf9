//! Lowering of problems and scenes: objects, initial facts and values, goals, metrics and
//! random placements.

use pest::iterators::Pair;

use super::{children, Lowerer};
use crate::ast::*;
use crate::grammar::Rule;

impl Lowerer<'_> {
    /// Any `problem_section` alternative.
    pub fn lower_problem_section(&mut self, pair: &Pair<'_, Rule>) -> Option<ProblemSection> {
        let span = self.span(pair);
        let section = match pair.as_rule() {
            Rule::domain_ref => ProblemSection::Domain(self.lower_domain_ref(pair), span),
            Rule::requirements => ProblemSection::Requirements(self.lower_requirements(pair), span),
            Rule::objects => ProblemSection::Objects(self.typed_names_in(pair), span),
            Rule::init => ProblemSection::Init(self.lower_init(pair), span),
            Rule::goal => ProblemSection::Goal(
                children(pair)
                    .next()
                    .map_or_else(|| Condition::And(Vec::new(), span), |p| self.lower_condition(&p)),
                span,
            ),
            Rule::metric => {
                let mut parts = children(pair);
                let optimization = match parts.next().and_then(|p| p.into_inner().next()) {
                    Some(keyword) if keyword.as_rule() == Rule::kw_maximize => Optimization::Maximize,
                    _ => Optimization::Minimize,
                };
                let expression = parts
                    .next()
                    .map_or_else(|| Expression::Name(self.missing_name(pair)), |p| self.lower_expression(&p));
                ProblemSection::Metric(optimization, expression, span)
            }
            _ => return None,
        };
        Some(section)
    }

    /// `init`
    pub fn lower_init(&self, pair: &Pair<'_, Rule>) -> Vec<InitElement> {
        children(pair)
            .map(|element| match element.as_rule() {
                Rule::init_value => {
                    let mut parts = children(&element);
                    let target = parts.next().map(|p| self.lower_function_term(&p));
                    let value = parts.next().map(|p| self.lower_expression(&p));
                    match (target, value) {
                        (Some(target), Some(value)) => InitElement::Value(target, value, self.span(&element)),
                        _ => InitElement::Fact(self.lower_atom(&element)),
                    }
                }
                _ => InitElement::Fact(self.lower_atom(&element)),
            })
            .collect()
    }

    /// Any `scene_section` alternative.
    pub fn lower_scene_section(&mut self, pair: &Pair<'_, Rule>) -> Option<SceneSection> {
        let span = self.span(pair);
        let section = match pair.as_rule() {
            Rule::domain_ref => SceneSection::Domain(self.lower_domain_ref(pair), span),
            Rule::objects => SceneSection::Objects(self.typed_names_in(pair), span),
            Rule::init => SceneSection::Init(self.lower_init(pair), span),
            Rule::place => SceneSection::Place(self.lower_place(pair)),
            _ => return None,
        };
        Some(section)
    }

    /// `place`
    fn lower_place(&mut self, pair: &Pair<'_, Rule>) -> Placement {
        let mut placement = Placement {
            variables: self.typed_variables_in(pair),
            state: None,
            draw: None,
            certifies: None,
            attempts: None,
            span: self.span(pair),
        };
        let mut seen = Vec::new();
        for key in children(pair).filter(|p| p.as_rule() != Rule::typed_variables) {
            if seen.contains(&key.as_rule()) {
                let text = key.as_str().split_whitespace().next().unwrap_or_default().to_string();
                let start = self.span(&key).start;
                self.errors.push(crate::diagnostic::ParseError::new(
                    crate::diagnostic::ParseErrorKind::DuplicateKey { key: text.clone(), form: ":place" },
                    crate::span::Span::new(start, start + text.len()),
                ));
            }
            seen.push(key.as_rule());
            let Some(value) = children(&key).next() else { continue };
            match key.as_rule() {
                Rule::place_state_key => placement.state = Some(self.lower_function_term(&value)),
                Rule::draw_key => placement.draw = Some(self.lower_expression(&value)),
                Rule::certifies_key => placement.certifies = Some(self.lower_expression(&value)),
                Rule::attempts_key => placement.attempts = Some(self.number(&value)),
                _ => {}
            }
        }
        if placement.state.is_none() {
            self.missing_key(pair, ":state", ":place");
        }
        if placement.draw.is_none() {
            self.missing_key(pair, ":draw", ":place");
        }
        placement
    }
}
