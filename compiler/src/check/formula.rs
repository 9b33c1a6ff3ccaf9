//! Checking conditions, effects and expressions against a domain's symbols, and lowering them
//! to the IR: every name resolved, every argument's type and every arity checked.

use std::collections::BTreeMap;

use atamp_lang::ast;

use super::reporter::{suggest, Reporter};
use super::requirements::Usage;
use super::scope::Scope;
use super::symbols::DomainSymbols;
use crate::diagnostic::{CompileErrorKind, NameKind};
use crate::ir::{self, Argument, ObjectId, PredicateKind, TypeId, TypeSet, ValueType, VariableType};
use crate::stdlib::{stdlib, Kind};

/// What a checked expression evaluates to.
#[derive(Clone, Debug, PartialEq)]
pub enum ExpressionType {
    /// A number.
    Number,
    /// A continuous value.
    Value(ValueType),
    /// An object of these types.
    Object(TypeSet),
    /// A region.
    Region,
    /// The name of an object type.
    Type,
    /// A word a builtin interprets.
    Word,
    /// A truth value.
    Bool,
    /// A motion to plan.
    Motion,
    /// Not known here (a pose of either dimension, a string).
    Unknown,
}

impl ExpressionType {
    /// Words for messages.
    pub fn words(&self) -> String {
        match self {
            ExpressionType::Number => "a number".into(),
            ExpressionType::Value(ValueType::Pose2) => "a `pose2`".into(),
            ExpressionType::Value(ValueType::Pose3) => "a `pose3`".into(),
            ExpressionType::Value(ValueType::Conf) => "a `conf`".into(),
            ExpressionType::Value(_) => "a value".into(),
            ExpressionType::Object(_) => "an object".into(),
            ExpressionType::Region => "a region".into(),
            ExpressionType::Type => "a type name".into(),
            ExpressionType::Word => "a word".into(),
            ExpressionType::Bool => "a truth value".into(),
            ExpressionType::Motion => "a motion".into(),
            ExpressionType::Unknown => "unknown".into(),
        }
    }

    /// Whether a value of this type may stand where `kind` is expected.
    pub fn fits(&self, kind: Kind) -> bool {
        matches!(
            (self, kind),
            (ExpressionType::Unknown, _)
                | (ExpressionType::Object(_), Kind::Object)
                | (ExpressionType::Number, Kind::Real)
                | (ExpressionType::Value(ValueType::Pose2), Kind::Pose2 | Kind::Pose)
                | (ExpressionType::Value(ValueType::Pose3), Kind::Pose3 | Kind::Pose)
                | (ExpressionType::Value(ValueType::Conf), Kind::Conf)
                | (ExpressionType::Value(ValueType::Number), Kind::Real)
                | (ExpressionType::Region, Kind::Region)
                | (ExpressionType::Type, Kind::Type | Kind::Word)
                | (ExpressionType::Word, Kind::Word)
                | (ExpressionType::Bool, Kind::Bool)
                | (ExpressionType::Motion, Kind::Motion)
        )
    }
}

/// The expression type a builtin's result kind gives.
pub fn result_type(kind: Kind) -> ExpressionType {
    match kind {
        Kind::Real => ExpressionType::Number,
        Kind::Pose2 => ExpressionType::Value(ValueType::Pose2),
        Kind::Pose3 => ExpressionType::Value(ValueType::Pose3),
        Kind::Conf => ExpressionType::Value(ValueType::Conf),
        Kind::Object => ExpressionType::Object(TypeSet(vec![TypeId(0)])),
        Kind::Region => ExpressionType::Region,
        Kind::Type | Kind::Word => ExpressionType::Word,
        Kind::Bool => ExpressionType::Bool,
        Kind::Motion => ExpressionType::Motion,
        Kind::Pose => ExpressionType::Unknown,
    }
}

/// Where formulas are being checked, and what they may refer to.
pub struct Context<'a, 'e> {
    /// The domain's symbols.
    pub symbols: &'a DomainSymbols,
    /// The domain's predicates.
    pub predicates: &'a [ir::Predicate],
    /// The domain's functions.
    pub functions: &'a [ir::Function],
    /// Objects by name: the constants in a domain, every object in a problem.
    pub objects: &'a BTreeMap<String, ObjectId>,
    /// The type of each object, by id.
    pub object_types: &'a [TypeId],
    /// Variables in scope.
    pub scope: Scope,
    /// Where diagnostics go.
    pub reporter: &'a mut Reporter<'e>,
    /// `Some(place)` where variables may not appear (`:init`, a problem's goal).
    pub ground_only: Option<&'static str>,
    /// What the formulas use, for the requirements check.
    pub usage: &'a mut Usage,
    /// Whether a precondition is being checked (for requirement usage).
    pub in_precondition: bool,
    /// Slots of task parameters that range over subsets of classes, which `member-of` tests.
    pub subset_variables: Vec<u32>,
    /// The stdlib modules in scope; `None` where every module is (definitions other than
    /// domains).
    pub imports: Option<&'a [String]>,
    /// Builtins imported from files, by the name they are called by.
    pub local_builtins: &'a BTreeMap<String, crate::stdlib::Signature>,
}

impl Context<'_, '_> {
    fn unknown(&mut self, kind: NameKind, name: &ast::Name, candidates: Vec<&str>) {
        let suggestion = suggest(&name.text, candidates.into_iter());
        let actually = self.symbols.kind_of(name.key()).filter(|k| *k != kind);
        self.reporter.error(
            CompileErrorKind::Unknown { kind, name: name.text.clone(), suggestion, actually },
            name.span,
        );
    }

    /// Resolves a term, checking it against the parameter type `expected` of `callee`.
    pub fn argument(&mut self, term: &ast::Term, expected: &TypeSet, callee: &str) -> Argument {
        match term {
            ast::Term::Variable(variable) => {
                if let Some(place) = self.ground_only {
                    self.reporter.error(
                        CompileErrorKind::VariableNotAllowed { name: variable.text.clone(), place },
                        variable.span,
                    );
                    return Argument::Object(ObjectId(0));
                }
                let Some(slot) = self.scope.lookup(variable.key()) else {
                    let suggestion = suggest(&variable.text, self.scope.visible_names());
                    self.reporter.error(
                        CompileErrorKind::Unknown {
                            kind: NameKind::Variable,
                            name: format!("?{}", variable.text),
                            suggestion: suggestion.map(|s| format!("?{s}")),
                            actually: None,
                        },
                        variable.span,
                    );
                    return Argument::Variable(0);
                };
                if let VariableType::Objects(types) = &self.scope.variables[slot as usize].type_ {
                    if !self.symbols.types.overlaps(types, expected) {
                        let found = self.symbols.types.describe(types);
                        let expected = self.symbols.types.describe(expected);
                        self.reporter.error(
                            CompileErrorKind::ArgumentType {
                                argument: format!("?{}", variable.text),
                                found,
                                expected,
                                callee: callee.to_string(),
                            },
                            variable.span,
                        );
                    }
                }
                Argument::Variable(slot)
            }
            ast::Term::Name(name) => {
                let Some(&id) = self.objects.get(name.key()) else {
                    let candidates = self.objects.keys().map(String::as_str).collect();
                    self.unknown(NameKind::Object, name, candidates);
                    return Argument::Object(ObjectId(0));
                };
                let type_ = self.object_types.get(id.0 as usize).copied().unwrap_or(TypeId(0));
                let set = TypeSet(vec![type_]);
                if !self.symbols.types.within(&set, expected) {
                    self.reporter.error(
                        CompileErrorKind::ArgumentType {
                            argument: name.text.clone(),
                            found: self.symbols.types.describe(&set),
                            expected: self.symbols.types.describe(expected),
                            callee: callee.to_string(),
                        },
                        name.span,
                    );
                }
                Argument::Object(id)
            }
        }
    }

    /// Checks an atom's predicate, arity and argument types.
    pub fn atom(&mut self, atom: &ast::Atom) -> Option<(ir::Atom, PredicateKind)> {
        let Some(&id) = self.symbols.predicates.get(atom.predicate.key()) else {
            let candidates = self.symbols.predicates.keys().map(String::as_str).collect();
            self.unknown(NameKind::Predicate, &atom.predicate, candidates);
            return None;
        };
        let predicate = &self.predicates[id.0 as usize];
        let (parameters, kind) = (predicate.parameters.clone(), predicate.kind);
        if parameters.len() != atom.arguments.len() {
            self.reporter.error(
                CompileErrorKind::Arity {
                    kind: NameKind::Predicate,
                    name: atom.predicate.text.clone(),
                    expected: parameters.len(),
                    found: atom.arguments.len(),
                },
                atom.span,
            );
            return None;
        }
        let arguments = atom
            .arguments
            .iter()
            .zip(&parameters)
            .map(|(term, expected)| self.argument(term, expected, &atom.predicate.text))
            .collect();
        Some((ir::Atom { predicate: id, arguments }, kind))
    }

    /// `(member-of ?x ?cs)` in a task goal: `?x` is an object, `?cs` a subset parameter. The
    /// task distribution expands it when it enumerates the subsets.
    fn member_of(&mut self, atom: &ast::Atom) -> ir::Condition {
        if atom.arguments.len() != 2 {
            self.reporter.error(
                CompileErrorKind::Arity {
                    kind: NameKind::Predicate,
                    name: atom.predicate.text.clone(),
                    expected: 2,
                    found: atom.arguments.len(),
                },
                atom.span,
            );
            return ir::Condition::True;
        }
        let object = self.argument(&atom.arguments[0], &TypeSet(vec![TypeId(0)]), "member-of");
        let subset = match &atom.arguments[1] {
            ast::Term::Variable(v) => {
                self.scope.lookup(v.key()).filter(|s| self.subset_variables.contains(s))
            }
            ast::Term::Name(_) => None,
        };
        match subset {
            Some(slot) => ir::Condition::MemberOf(object, slot),
            None => {
                self.reporter.error(
                    CompileErrorKind::NotASubset { argument: describe_term(&atom.arguments[1]) },
                    atom.arguments[1].span(),
                );
                ir::Condition::True
            }
        }
    }

    /// Flattens an effect into `out`, each part with its enclosing `forall` variables and `when`
    /// condition; increases of `total-cost` go to `costs` instead.
    pub fn effect(
        &mut self,
        effect: &ast::Effect,
        forall: &[u32],
        condition: &ir::Condition,
        out: &mut Vec<ir::Effect>,
        costs: &mut Vec<ir::Expression>,
    ) {
        use ast::Effect as E;
        match effect {
            E::And(parts, _) => {
                for part in parts {
                    self.effect(part, forall, condition, out, costs);
                }
            }
            E::Forall(variables, body, _) => {
                self.usage.conditional_effects = true;
                let mark = self.scope.mark();
                let slots = self.scope.declare(variables, &self.symbols.types, self.reporter);
                let mut inner = forall.to_vec();
                inner.extend(slots);
                self.effect(body, &inner, condition, out, costs);
                self.scope.restore(mark);
            }
            E::When(when, body, _) => {
                self.usage.conditional_effects = true;
                let checked = self.condition(when);
                let combined = match condition {
                    ir::Condition::True => checked,
                    outer => ir::Condition::And(vec![outer.clone(), checked]),
                };
                self.effect(body, forall, &combined, out, costs);
            }
            E::Add(atom) | E::Delete(atom, _) => {
                let Some((checked, kind)) = self.atom(atom) else { return };
                let adds = matches!(effect, E::Add(_));
                match kind {
                    PredicateKind::Derived => self.reporter.error(
                        CompileErrorKind::DerivedInEffect { name: atom.predicate.text.clone() },
                        atom.span,
                    ),
                    PredicateKind::Test if adds => self.reporter.error(
                        CompileErrorKind::TestNotFluent { name: atom.predicate.text.clone() },
                        atom.span,
                    ),
                    _ => {}
                }
                let change = if adds { ir::Change::Add(checked) } else { ir::Change::Delete(checked) };
                out.push(ir::Effect { forall: forall.to_vec(), condition: condition.clone(), change });
            }
            E::Numeric(operator, target, value, span) => {
                self.numeric_effect(*operator, target, value, *span, forall, condition, out, costs)
            }
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn numeric_effect(
        &mut self,
        operator: ast::Assignment,
        target: &ast::FunctionTerm,
        value: &ast::Expression,
        span: atamp_lang::Span,
        forall: &[u32],
        condition: &ir::Condition,
        out: &mut Vec<ir::Effect>,
        costs: &mut Vec<ir::Expression>,
    ) {
        let key = target.function.key();
        let Some((id, function, arguments)) = self.function_target(target) else { return };
        let (lowered, found) = self.expression(value);
        let expected = value_expression_type(&function.value);
        let compatible = match (&expected, &found) {
            (_, ExpressionType::Unknown) => true,
            (ExpressionType::Object(a), ExpressionType::Object(b)) => self.symbols.types.overlaps(a, b),
            (a, b) => a == b,
        };
        if !compatible {
            self.reporter.error(
                CompileErrorKind::ValueType {
                    function: target.function.text.clone(),
                    expected: describe_type(&expected, &self.symbols.types),
                    found: describe_type(&found, &self.symbols.types),
                },
                span,
            );
        }
        if key == "total-cost" && operator == ast::Assignment::Increase && arguments.is_empty() {
            self.usage.action_costs = true;
            check_cost_sign(value, self);
            costs.push(lowered);
            return;
        }
        // Changing a function's value other than the cost is what makes a domain numeric.
        self.usage.numeric |= !function.continuous;
        let operator = match operator {
            ast::Assignment::Assign => ir::Assignment::Assign,
            ast::Assignment::Increase => ir::Assignment::Increase,
            ast::Assignment::Decrease => ir::Assignment::Decrease,
            ast::Assignment::ScaleUp => ir::Assignment::ScaleUp,
            ast::Assignment::ScaleDown => ir::Assignment::ScaleDown,
        };
        out.push(ir::Effect {
            forall: forall.to_vec(),
            condition: condition.clone(),
            change: ir::Change::Assign { operator, function: id, arguments, value: Box::new(lowered) },
        });
    }

    /// Resolves `(FUNCTION ARG…)` where a value is set: the function, its declaration, and its
    /// arguments checked against its parameters.
    pub fn function_target(
        &mut self,
        target: &ast::FunctionTerm,
    ) -> Option<(ir::FunctionId, ir::Function, Vec<Argument>)> {
        let Some(&id) = self.symbols.functions.get(target.function.key()) else {
            let candidates = self.symbols.functions.keys().map(String::as_str).collect();
            self.unknown(NameKind::Function, &target.function, candidates);
            return None;
        };
        let function = self.functions[id.0 as usize].clone();
        if function.parameters.len() != target.arguments.len() {
            self.reporter.error(
                CompileErrorKind::Arity {
                    kind: NameKind::Function,
                    name: target.function.text.clone(),
                    expected: function.parameters.len(),
                    found: target.arguments.len(),
                },
                target.span,
            );
            return None;
        }
        let arguments = target
            .arguments
            .iter()
            .zip(&function.parameters)
            .map(|(term, expected)| self.argument(term, expected, &target.function.text))
            .collect();
        Some((id, function, arguments))
    }

    /// Checks a condition.
    pub fn condition(&mut self, condition: &ast::Condition) -> ir::Condition {
        use ast::Condition as C;
        match condition {
            C::And(parts, _) => ir::Condition::And(parts.iter().map(|p| self.condition(p)).collect()),
            C::Or(parts, _) => {
                self.usage.disjunction |= self.in_precondition;
                ir::Condition::Or(parts.iter().map(|p| self.condition(p)).collect())
            }
            C::Not(inner, _) => {
                self.usage.negation |= self.in_precondition;
                ir::Condition::Not(Box::new(self.condition(inner)))
            }
            C::Imply(antecedent, consequent, _) => {
                self.usage.disjunction |= self.in_precondition;
                ir::Condition::Imply(
                    Box::new(self.condition(antecedent)),
                    Box::new(self.condition(consequent)),
                )
            }
            C::Exists(variables, body, _) | C::Forall(variables, body, _) => {
                let exists = matches!(condition, C::Exists(..));
                if self.in_precondition {
                    if exists {
                        self.usage.existential = true;
                    } else {
                        self.usage.universal = true;
                    }
                }
                self.usage.typing |= variables.iter().any(|g| g.type_.is_some());
                let mark = self.scope.mark();
                let was_ground = self.ground_only.take();
                let slots = self.scope.declare(variables, &self.symbols.types, self.reporter);
                let body = Box::new(self.condition(body));
                self.ground_only = was_ground;
                self.scope.restore(mark);
                if exists {
                    ir::Condition::Exists(slots, body)
                } else {
                    ir::Condition::Forall(slots, body)
                }
            }
            C::Compare(operator, left, right, span) => self.comparison(*operator, left, right, *span),
            C::Atom(atom)
                if atom.predicate.is("member-of") && !self.symbols.predicates.contains_key("member-of") =>
            {
                self.member_of(atom)
            }
            C::Atom(atom) => match self.atom(atom) {
                Some((atom, _)) => ir::Condition::Atom(atom),
                None => ir::Condition::True,
            },
        }
    }

    fn comparison(
        &mut self,
        operator: ast::Comparison,
        left: &ast::Expression,
        right: &ast::Expression,
        span: atamp_lang::Span,
    ) -> ir::Condition {
        // `(= ?x ?y)` and `(= ?x c)` compare objects; everything else compares numbers.
        let as_term = |e: &ast::Expression| match e {
            ast::Expression::Variable(v) => Some(ast::Term::Variable(v.clone())),
            ast::Expression::Name(n) => Some(ast::Term::Name(n.clone())),
            _ => None,
        };
        if operator == ast::Comparison::Equal {
            if let (Some(a), Some(b)) = (as_term(left), as_term(right)) {
                self.usage.equality = true;
                let any = TypeSet(vec![TypeId(0)]);
                let a = self.argument(&a, &any, "=");
                let b = self.argument(&b, &any, "=");
                return ir::Condition::Equal(a, b);
            }
        }
        self.usage.numeric = true;
        let (left_ir, left_type) = self.expression(left);
        let (right_ir, right_type) = self.expression(right);
        for (t, side) in [(&left_type, left), (&right_type, right)] {
            if !matches!(t, ExpressionType::Number | ExpressionType::Unknown) {
                self.reporter
                    .error(CompileErrorKind::NotNumeric { expression: describe_ast(side) }, side.span());
            }
        }
        let _ = span;
        let (left, right) = (left_ir, right_ir);
        let operator = match operator {
            ast::Comparison::Equal => ir::Comparison::Equal,
            ast::Comparison::Less => ir::Comparison::Less,
            ast::Comparison::LessEqual => ir::Comparison::LessEqual,
            ast::Comparison::Greater => ir::Comparison::Greater,
            ast::Comparison::GreaterEqual => ir::Comparison::GreaterEqual,
        };
        ir::Condition::Compare(operator, Box::new(left), Box::new(right))
    }

    /// Checks an expression and says what it evaluates to.
    pub fn expression(&mut self, expression: &ast::Expression) -> (ir::Expression, ExpressionType) {
        use ast::Expression as E;
        match expression {
            E::Number(n) => (ir::Expression::Number(n.value), ExpressionType::Number),
            E::String(_) => (ir::Expression::Call("string".into(), Vec::new()), ExpressionType::Unknown),
            E::Variable(v) => {
                let term = ast::Term::Variable(v.clone());
                let argument = self.argument(&term, &TypeSet(vec![TypeId(0)]), "expression");
                let type_ = match argument {
                    Argument::Variable(slot) => {
                        match &self.scope.variables.get(slot as usize).map(|v| v.type_.clone()) {
                            Some(VariableType::Value(value)) => value_expression_type(value),
                            Some(VariableType::Objects(set)) => ExpressionType::Object(set.clone()),
                            None => ExpressionType::Unknown,
                        }
                    }
                    Argument::Object(_) => ExpressionType::Unknown,
                };
                (ir::Expression::Argument(argument), type_)
            }
            E::Name(name) => self.name_expression(name),
            E::Arithmetic(operator, operands, span) => {
                let mut lowered = Vec::new();
                for operand in operands {
                    let (e, t) = self.expression(operand);
                    if !matches!(t, ExpressionType::Number | ExpressionType::Unknown) {
                        let expression = describe_ast(operand);
                        self.reporter.error(CompileErrorKind::NotNumeric { expression }, operand.span());
                    }
                    lowered.push(e);
                }
                let _ = span;
                let e = match operator {
                    ast::ArithmeticOperator::Add => ir::Expression::Add(lowered),
                    ast::ArithmeticOperator::Subtract => ir::Expression::Subtract(lowered),
                    ast::ArithmeticOperator::Multiply => ir::Expression::Multiply(lowered),
                    ast::ArithmeticOperator::Divide => ir::Expression::Divide(lowered),
                };
                (e, ExpressionType::Number)
            }
            E::Call(call) => self.call(call),
        }
    }

    /// A bare name in an expression: an object, a region, or a zero-argument function.
    fn name_expression(&mut self, name: &ast::Name) -> (ir::Expression, ExpressionType) {
        let key = name.key();
        if let Some(&id) = self.objects.get(key) {
            let type_ = self.object_types.get(id.0 as usize).copied().unwrap_or(TypeId(0));
            return (
                ir::Expression::Argument(Argument::Object(id)),
                ExpressionType::Object(TypeSet(vec![type_])),
            );
        }
        if self.symbols.regions.contains_key(key) {
            return (ir::Expression::Call(format!("region:{key}"), Vec::new()), ExpressionType::Region);
        }
        if self.symbols.types.lookup(key).is_some() {
            return (ir::Expression::Call(format!("type:{key}"), Vec::new()), ExpressionType::Type);
        }
        if let Some(&id) = self.symbols.functions.get(key) {
            // Some IPC files write `total-cost` without parentheses.
            let value = self.functions[id.0 as usize].value.clone();
            return (ir::Expression::Function(id, Vec::new()), value_expression_type(&value));
        }
        // Option values such as `same-class` are words the stdlib interprets.
        (ir::Expression::Call(format!("word:{key}"), Vec::new()), ExpressionType::Word)
    }

    /// A call: a function or state variable, a region family, a value constructor, or a stdlib
    /// builtin (checked against its declaration once the stdlib declares it).
    fn call(&mut self, call: &ast::Call) -> (ir::Expression, ExpressionType) {
        let key = call.function.key();
        if let Some(&id) = self.symbols.functions.get(key) {
            let function = self.functions[id.0 as usize].clone();
            if function.parameters.len() != call.arguments.len() {
                self.reporter.error(
                    CompileErrorKind::Arity {
                        kind: NameKind::Function,
                        name: call.function.text.clone(),
                        expected: function.parameters.len(),
                        found: call.arguments.len(),
                    },
                    call.span,
                );
                return (ir::Expression::Function(id, Vec::new()), value_expression_type(&function.value));
            }
            let mut arguments = Vec::new();
            for (argument, expected) in call.arguments.iter().zip(&function.parameters) {
                match expression_term(argument) {
                    Some(term) => arguments.push(self.argument(&term, expected, &call.function.text)),
                    None => {
                        self.reporter.error(
                            CompileErrorKind::ArgumentType {
                                argument: describe_ast(argument),
                                found: "an expression".into(),
                                expected: self.symbols.types.describe(expected),
                                callee: call.function.text.clone(),
                            },
                            argument.span(),
                        );
                    }
                }
            }
            return (ir::Expression::Function(id, arguments), value_expression_type(&function.value));
        }
        let typed: Vec<(ir::Expression, ExpressionType)> =
            call.arguments.iter().map(|a| self.expression(a)).collect();
        // Options keep their keys: `:ignore same-class` is `(option:ignore same-class)`.
        let options: Vec<ir::Expression> = call
            .options
            .iter()
            .filter_map(|o| {
                let value = self.expression(o.value.as_ref()?).0;
                Some(ir::Expression::Call(format!("option:{}", o.key.key()), vec![value]))
            })
            .collect();
        let type_ = match key {
            "pose2" | "pose3" => {
                let dimension = if key == "pose2" { 3 } else { 6 };
                if typed.len() != dimension {
                    self.reporter.error(
                        CompileErrorKind::Arity {
                            kind: NameKind::Function,
                            name: call.function.text.clone(),
                            expected: dimension,
                            found: typed.len(),
                        },
                        call.span,
                    );
                }
                for ((_, t), argument) in typed.iter().zip(&call.arguments) {
                    if !t.fits(Kind::Real) {
                        self.reporter.error(
                            CompileErrorKind::NotNumeric { expression: describe_ast(argument) },
                            argument.span(),
                        );
                    }
                }
                let value = if key == "pose2" { ValueType::Pose2 } else { ValueType::Pose3 };
                ExpressionType::Value(value)
            }
            _ if self.symbols.regions.contains_key(key) => {
                let expected = self.symbols.regions.get(key).map_or(0, Vec::len);
                if expected != typed.len() {
                    self.reporter.error(
                        CompileErrorKind::Arity {
                            kind: NameKind::Region,
                            name: call.function.text.clone(),
                            expected,
                            found: typed.len(),
                        },
                        call.span,
                    );
                }
                ExpressionType::Region
            }
            _ if key.contains('/') => self.builtin_call(call, key, &typed),
            _ => {
                let candidates = self.symbols.functions.keys().map(String::as_str).collect();
                self.unknown(NameKind::Function, &call.function, candidates);
                ExpressionType::Unknown
            }
        };
        let mut all: Vec<ir::Expression> = typed.into_iter().map(|(e, _)| e).collect();
        all.extend(options);
        // A region family's call names the region, as a bare region does, so that no builtin
        // of the same name answers it.
        let name = match &type_ {
            ExpressionType::Region if self.symbols.regions.contains_key(key) => format!("region:{key}"),
            _ => key.to_string(),
        };
        (ir::Expression::Call(name, all), type_)
    }

    /// Checks a call of a stdlib builtin against its declared signature.
    fn builtin_call(
        &mut self,
        call: &ast::Call,
        key: &str,
        typed: &[(ir::Expression, ExpressionType)],
    ) -> ExpressionType {
        let stdlib = stdlib();
        if let Some(signature) = self.local_builtins.get(key) {
            // A builtin imported from a file: in scope by its import.
            let signature = signature.clone();
            return self.check_builtin_arguments(call, &signature, typed);
        }
        let Some(signature) = stdlib.builtins.get(key) else {
            let candidates = stdlib.builtins.keys().chain(self.local_builtins.keys()).map(String::as_str);
            let suggestion = suggest(&call.function.text, candidates);
            self.reporter.error(
                CompileErrorKind::Unknown {
                    kind: NameKind::Builtin,
                    name: call.function.text.clone(),
                    suggestion,
                    actually: None,
                },
                call.function.span,
            );
            return ExpressionType::Unknown;
        };
        if let Some(imports) = self.imports {
            if !imports.iter().any(|m| m.eq_ignore_ascii_case(&signature.module)) {
                self.reporter.error(
                    CompileErrorKind::NotImported {
                        builtin: call.function.text.clone(),
                        module: signature.module.clone(),
                    },
                    call.function.span,
                );
            }
        }
        self.check_builtin_arguments(call, signature, typed)
    }

    /// Checks a builtin call's arity, argument kinds and options; returns its result type.
    fn check_builtin_arguments(
        &mut self,
        call: &ast::Call,
        signature: &crate::stdlib::Signature,
        typed: &[(ir::Expression, ExpressionType)],
    ) -> ExpressionType {
        if signature.parameters.len() != typed.len() {
            self.reporter.error(
                CompileErrorKind::Arity {
                    kind: NameKind::Builtin,
                    name: call.function.text.clone(),
                    expected: signature.parameters.len(),
                    found: typed.len(),
                },
                call.span,
            );
        } else {
            for (((_, found), kinds), argument) in
                typed.iter().zip(&signature.parameters).zip(&call.arguments)
            {
                if !kinds.iter().any(|k| found.fits(*k)) {
                    let expected: Vec<&str> = kinds.iter().map(|k| k.word()).collect();
                    self.reporter.error(
                        CompileErrorKind::ExpressionKind {
                            expected: expected.join(" or "),
                            found: found.words(),
                            place: "this argument",
                        },
                        argument.span(),
                    );
                }
            }
        }
        for option in &call.options {
            if !signature.options.iter().any(|o| option.key.is(o)) {
                self.reporter.error(
                    CompileErrorKind::UnknownOption {
                        option: option.key.text.clone(),
                        builtin: call.function.text.clone(),
                        accepted: signature.options.clone(),
                    },
                    option.span,
                );
            }
        }
        result_type(signature.result)
    }

    /// Checks that an expression is of `kind` where `place` needs it.
    pub fn expect(
        &mut self,
        expression: &ast::Expression,
        kind: Kind,
        place: &'static str,
    ) -> ir::Expression {
        let (lowered, found) = self.expression(expression);
        if !found.fits(kind) {
            self.reporter.error(
                CompileErrorKind::ExpressionKind {
                    expected: kind.word().to_string(),
                    found: found.words(),
                    place,
                },
                expression.span(),
            );
        }
        lowered
    }
}

/// Reports a cost that is a negative number literal.
pub fn check_cost_sign(cost: &ast::Expression, context: &mut Context<'_, '_>) {
    if let ast::Expression::Number(n) = cost {
        if n.value < 0.0 {
            context.reporter.error(CompileErrorKind::NegativeCost { cost: n.text.clone() }, n.span);
        }
    }
}

/// Words for an expression type.
fn describe_type(type_: &ExpressionType, types: &super::types::TypeTable) -> String {
    match type_ {
        ExpressionType::Object(set) => format!("an object of type {}", types.describe(set)),
        other => other.words(),
    }
}

fn describe_term(term: &ast::Term) -> String {
    match term {
        ast::Term::Variable(v) => format!("?{}", v.text),
        ast::Term::Name(n) => n.text.clone(),
    }
}

/// The expression type of a value type.
pub fn value_expression_type(value: &ValueType) -> ExpressionType {
    match value {
        ValueType::Number => ExpressionType::Number,
        ValueType::Object(t) => ExpressionType::Object(TypeSet(vec![*t])),
        other => ExpressionType::Value(other.clone()),
    }
}

/// An expression that is a plain term, as a term.
pub fn expression_term(expression: &ast::Expression) -> Option<ast::Term> {
    match expression {
        ast::Expression::Variable(v) => Some(ast::Term::Variable(v.clone())),
        ast::Expression::Name(n) => Some(ast::Term::Name(n.clone())),
        _ => None,
    }
}

/// A short rendering of an AST expression for messages.
pub fn describe_ast(expression: &ast::Expression) -> String {
    match expression {
        ast::Expression::Number(n) => n.text.clone(),
        ast::Expression::Variable(v) => format!("?{}", v.text),
        ast::Expression::Name(n) => n.text.clone(),
        ast::Expression::String(s) => format!("\"{}\"", s.value),
        ast::Expression::Call(c) => format!("({} …)", c.function.text),
        ast::Expression::Arithmetic(..) => "(… arithmetic …)".into(),
    }
}
