//! Lowering of domains: the PDDL sections and atamp's extension sections.

use pest::iterators::Pair;

use super::{children, Lowerer};
use crate::ast::*;
use crate::diagnostic::{closest, ParseError, ParseErrorKind};
use crate::grammar::Rule;

/// The requirement flags atamp knows: PDDL's (those of LANGUAGE.md, plus the ones IPC files
/// commonly declare). Unknown flags are warnings, never errors, as in Fast Downward.
pub const KNOWN_REQUIREMENTS: &[&str] = &[
    ":strips",
    ":typing",
    ":negative-preconditions",
    ":disjunctive-preconditions",
    ":equality",
    ":existential-preconditions",
    ":universal-preconditions",
    ":quantified-preconditions",
    ":conditional-effects",
    ":adl",
    ":action-costs",
    ":derived-predicates",
    ":numeric-fluents",
    ":fluents",
    ":object-fluents",
];

impl Lowerer<'_> {
    /// Any `domain_section` alternative.
    pub fn lower_domain_section(&mut self, pair: &Pair<'_, Rule>) -> Option<DomainSection> {
        let span = self.span(pair);
        let section = match pair.as_rule() {
            Rule::requirements => DomainSection::Requirements(self.lower_requirements(pair), span),
            Rule::types => DomainSection::Types(self.typed_names_in(pair), span),
            Rule::constants => DomainSection::Constants(self.typed_names_in(pair), span),
            Rule::predicates => DomainSection::Predicates(
                children(pair).map(|p| self.lower_atom_skeleton(&p)).collect(),
                span,
            ),
            Rule::functions => DomainSection::Functions(
                children(pair).map(|p| self.lower_function_group(&p)).collect(),
                span,
            ),
            Rule::state => {
                DomainSection::State(children(pair).map(|p| self.lower_function_group(&p)).collect(), span)
            }
            Rule::action => DomainSection::Action(self.lower_action(pair)),
            Rule::derived => DomainSection::Derived(self.lower_derived(pair)),
            Rule::import => DomainSection::Import(self.lower_import(pair), span),
            Rule::robot => DomainSection::Robot(self.lower_robot(pair)),
            Rule::shape_decl => DomainSection::Shape(self.lower_shape_decl(pair)),
            Rule::region_decl => DomainSection::Region(self.lower_region_decl(pair)),
            Rule::workspace => {
                let body = children(pair).next().map(|p| self.lower_region_body(&p))?;
                DomainSection::Workspace(body, span)
            }
            Rule::test_decl => DomainSection::Test(self.lower_test_decl(pair)),
            Rule::observe_decl => DomainSection::Observe(self.lower_test_decl(pair)),
            Rule::sampler => DomainSection::Sampler(self.lower_sampler(pair)),
            _ => return None,
        };
        Some(section)
    }

    /// The `typed_names` child of `pair`.
    pub fn typed_names_in(&self, pair: &Pair<'_, Rule>) -> TypedNames {
        children(pair)
            .find(|p| p.as_rule() == Rule::typed_names)
            .map(|p| self.lower_typed_names(&p))
            .unwrap_or_default()
    }

    /// `requirements`; unknown flags become warnings.
    pub fn lower_requirements(&mut self, pair: &Pair<'_, Rule>) -> Vec<Requirement> {
        let mut flags = Vec::new();
        for flag in children(pair) {
            let text = flag.as_str().to_string();
            let span = self.span(&flag);
            if !KNOWN_REQUIREMENTS.iter().any(|known| known.eq_ignore_ascii_case(&text)) {
                let suggestion = closest(&text, KNOWN_REQUIREMENTS);
                self.errors.push(ParseError::new(
                    ParseErrorKind::UnknownRequirement { found: text.clone(), suggestion },
                    span,
                ));
            }
            flags.push(Requirement { text, span });
        }
        flags
    }

    /// Reports a key given twice in one form.
    fn check_duplicate(&mut self, seen: &mut Vec<Rule>, key: &Pair<'_, Rule>, form: &'static str) {
        let rule = key.as_rule();
        if seen.contains(&rule) {
            let key_text = key.as_str().split_whitespace().next().unwrap_or_default().to_string();
            let key_span = self.span(key);
            let end = key_span.start + key_text.len();
            self.errors.push(ParseError::new(
                ParseErrorKind::DuplicateKey { key: key_text, form },
                crate::span::Span::new(key_span.start, end),
            ));
        } else {
            seen.push(rule);
        }
    }

    /// `action`
    pub fn lower_action(&mut self, pair: &Pair<'_, Rule>) -> Action {
        let mut action = Action {
            name: self.first_name(pair),
            parameters: Vec::new(),
            precondition: None,
            effect: None,
            samples: Vec::new(),
            motion: None,
            cost: None,
            span: self.span(pair),
        };
        let mut seen = Vec::new();
        for key in children(pair).skip(1) {
            if key.as_rule() != Rule::sample_key {
                self.check_duplicate(&mut seen, &key, ":action");
            }
            let value = children(&key).next();
            match (key.as_rule(), value) {
                (Rule::parameters_key, Some(v)) => action.parameters = self.lower_typed_variables(&v),
                (Rule::precondition_key, Some(v)) if v.as_rule() != Rule::empty_list => {
                    action.precondition = Some(self.lower_condition(&v));
                }
                (Rule::effect_key, Some(v)) if v.as_rule() != Rule::empty_list => {
                    action.effect = Some(self.lower_effect(&v));
                }
                (Rule::sample_key, Some(v)) => action.samples.push(self.lower_sample_binding(&v)),
                (Rule::motion_key, Some(v)) => action.motion = Some(self.lower_expression(&v)),
                (Rule::cost_key, Some(v)) => action.cost = Some(self.lower_expression(&v)),
                _ => {}
            }
        }
        action
    }

    /// `sample_binding`
    fn lower_sample_binding(&self, pair: &Pair<'_, Rule>) -> SampleBinding {
        let mut outputs = Vec::new();
        let mut sampler = None;
        let mut arguments = Vec::new();
        for part in children(pair) {
            match (part.as_rule(), &sampler) {
                (Rule::variable, None) => outputs.push(self.variable(&part)),
                (Rule::name, None) => sampler = Some(self.name(&part)),
                _ => arguments.push(self.lower_term(&part)),
            }
        }
        SampleBinding {
            outputs,
            sampler: sampler.unwrap_or_else(|| self.missing_name(pair)),
            arguments,
            span: self.span(pair),
        }
    }

    /// `derived`
    fn lower_derived(&self, pair: &Pair<'_, Rule>) -> Derived {
        let mut parts = children(pair);
        let head = parts.next().map(|p| self.lower_atom_skeleton(&p));
        let condition = parts.next().map(|p| self.lower_condition(&p));
        Derived {
            head: head.unwrap_or_else(|| AtomSkeleton {
                name: self.missing_name(pair),
                parameters: Vec::new(),
                span: self.span(pair),
            }),
            condition: condition.unwrap_or_else(|| Condition::And(Vec::new(), self.span(pair))),
            span: self.span(pair),
        }
    }

    /// `import`
    pub fn lower_import(&self, pair: &Pair<'_, Rule>) -> Vec<ModulePath> {
        children(pair)
            .filter_map(|path| children(&path).next())
            .map(|inner| match inner.as_rule() {
                Rule::string => ModulePath::File(self.string(&inner)),
                _ => ModulePath::Module(self.name(&inner)),
            })
            .collect()
    }

    /// `robot`
    fn lower_robot(&mut self, pair: &Pair<'_, Rule>) -> Robot {
        let mut robot = Robot {
            name: self.first_name(pair),
            urdf: None,
            base: None,
            arm: None,
            carry: None,
            span: self.span(pair),
        };
        let mut seen = Vec::new();
        for option in children(pair).skip(1) {
            self.check_duplicate(&mut seen, &option, ":robot");
            let mut values = children(&option);
            match option.as_rule() {
                Rule::robot_urdf => robot.urdf = values.next().map(|v| self.string(&v)),
                Rule::robot_base => robot.base = values.next().map(|v| self.name(&v)),
                Rule::robot_arm => {
                    if let (Some(from), Some(to)) = (values.next(), values.next()) {
                        robot.arm = Some((self.name(&from), self.name(&to)));
                    }
                }
                Rule::robot_carry => robot.carry = Some(values.map(|v| self.number(&v)).collect()),
                _ => {}
            }
        }
        robot
    }

    /// `shape_decl`
    fn lower_shape_decl(&self, pair: &Pair<'_, Rule>) -> ShapeDecl {
        let mut parts = children(pair);
        let target = parts.next().map_or_else(|| self.missing_name(pair), |p| self.name(&p));
        let shape = match parts.next() {
            Some(p) => self.lower_shape(&p),
            None => Shape::Box(Vec::new(), self.span(pair)),
        };
        ShapeDecl { target, shape, span: self.span(pair) }
    }

    /// `shape`
    fn lower_shape(&self, pair: &Pair<'_, Rule>) -> Shape {
        let inner = match pair.as_rule() {
            Rule::shape => children(pair).next().unwrap_or_else(|| pair.clone()),
            _ => pair.clone(),
        };
        let span = self.span(&inner);
        let numbers: Vec<Number> =
            children(&inner).filter(|p| p.as_rule() == Rule::number).map(|p| self.number(&p)).collect();
        let first_two = || {
            let mut it = numbers.iter().cloned();
            let zero = || Number { value: 0.0, text: "0".into(), span };
            (it.next().unwrap_or_else(zero), it.next().unwrap_or_else(zero))
        };
        match inner.as_rule() {
            Rule::disk => {
                let (radius, _) = first_two();
                Shape::Disk(radius, span)
            }
            Rule::cylinder => {
                let (radius, height) = first_two();
                Shape::Cylinder(radius, height, span)
            }
            Rule::capsule => {
                let (radius, height) = first_two();
                Shape::Capsule(radius, height, span)
            }
            Rule::hull => Shape::Hull(
                children(&inner).map(|point| children(&point).map(|n| self.number(&n)).collect()).collect(),
                span,
            ),
            Rule::compound => Shape::Compound(
                children(&inner)
                    .filter_map(|part| {
                        let mut pieces = children(&part);
                        let pose = self.lower_pose_literal(&pieces.next()?);
                        let shape = self.lower_shape(&pieces.next()?);
                        Some((pose, shape))
                    })
                    .collect(),
                span,
            ),
            Rule::link_shape => {
                let mut names = children(&inner);
                let robot = names.next().map_or_else(|| self.missing_name(&inner), |p| self.name(&p));
                let link = names.next().map_or_else(|| self.missing_name(&inner), |p| self.name(&p));
                Shape::Link(robot, link, span)
            }
            _ => Shape::Box(numbers, span),
        }
    }

    /// `pose_literal`
    fn lower_pose_literal(&self, pair: &Pair<'_, Rule>) -> PoseLiteral {
        let mut parts = pair.clone().into_inner();
        let kind = parts.next().map_or_else(|| self.missing_name(pair), |p| self.name(&p));
        PoseLiteral { kind, values: parts.map(|p| self.number(&p)).collect(), span: self.span(pair) }
    }

    /// `region_decl`
    fn lower_region_decl(&self, pair: &Pair<'_, Rule>) -> RegionDecl {
        let mut parts = children(pair);
        let mut name = self.missing_name(pair);
        let mut parameters = Vec::new();
        if let Some(target) = parts.next() {
            for (i, part) in children(&target).enumerate() {
                match part.as_rule() {
                    Rule::name if i == 0 => name = self.name(&part),
                    Rule::name => parameters.push(RegionArgument::Constant(self.name(&part))),
                    _ => parameters.push(RegionArgument::Variables(self.lower_variable_group(&part))),
                }
            }
        }
        let body = match parts.next() {
            Some(p) => self.lower_region_body(&p),
            None => RegionBody::Call(Call {
                function: self.missing_name(pair),
                arguments: Vec::new(),
                options: Vec::new(),
                span: self.span(pair),
            }),
        };
        RegionDecl { name, parameters, body, span: self.span(pair) }
    }

    /// `region_body`
    fn lower_region_body(&self, pair: &Pair<'_, Rule>) -> RegionBody {
        let inner = children(pair).next().unwrap_or_else(|| pair.clone());
        let span = self.span(&inner);
        let numbers: Vec<Number> =
            children(&inner).filter(|p| p.as_rule() == Rule::number).map(|p| self.number(&p)).collect();
        match inner.as_rule() {
            Rule::rect => match <[Number; 4]>::try_from(numbers) {
                Ok(corners) => RegionBody::Rect(corners, span),
                Err(_) => RegionBody::Call(self.lower_call(&inner)),
            },
            Rule::box_region => match <[Number; 6]>::try_from(numbers) {
                Ok(corners) => RegionBody::Box(corners, span),
                Err(_) => RegionBody::Call(self.lower_call(&inner)),
            },
            Rule::union_region => {
                RegionBody::Union(children(&inner).map(|part| self.lower_region_body(&part)).collect(), span)
            }
            _ => RegionBody::Call(self.lower_call(&inner)),
        }
    }

    /// `test_decl`
    fn lower_test_decl(&self, pair: &Pair<'_, Rule>) -> TestDecl {
        let mut parts = children(pair);
        let head = parts.next().map(|p| self.lower_atom_skeleton(&p));
        let body = parts.next().map(|p| self.lower_expression(&p));
        TestDecl {
            head: head.unwrap_or_else(|| AtomSkeleton {
                name: self.missing_name(pair),
                parameters: Vec::new(),
                span: self.span(pair),
            }),
            body: body.unwrap_or_else(|| Expression::Name(self.missing_name(pair))),
            span: self.span(pair),
        }
    }

    /// `sampler`
    fn lower_sampler(&mut self, pair: &Pair<'_, Rule>) -> Sampler {
        let mut sampler = Sampler {
            name: self.first_name(pair),
            inputs: Vec::new(),
            outputs: Vec::new(),
            draw: None,
            certifies: None,
            span: self.span(pair),
        };
        let mut seen = Vec::new();
        for key in children(pair).skip(1) {
            self.check_duplicate(&mut seen, &key, ":sampler");
            let Some(value) = children(&key).next() else { continue };
            match key.as_rule() {
                Rule::inputs_key => sampler.inputs = self.lower_typed_variables(&value),
                Rule::outputs_key => sampler.outputs = self.lower_typed_variables(&value),
                Rule::draw_key => sampler.draw = Some(self.lower_expression(&value)),
                Rule::certifies_key => sampler.certifies = Some(self.lower_expression(&value)),
                _ => {}
            }
        }
        if sampler.draw.is_none() {
            self.missing_key(pair, ":draw", ":sampler");
        }
        sampler
    }

    /// Reports a key a form cannot do without, pointing at the form's head.
    pub fn missing_key(&mut self, form: &Pair<'_, Rule>, key: &'static str, form_name: &'static str) {
        let span = self.span(form);
        let head_end = (span.start + 1 + form_name.len()).min(span.end);
        self.errors.push(ParseError::new(
            ParseErrorKind::MissingKey { key, form: form_name },
            crate::span::Span::new(span.start, head_end),
        ));
    }
}
