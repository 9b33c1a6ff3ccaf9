//! Tasks: the instances of a task distribution (one per binding of a task's parameters: an
//! object of a type, or a non-empty subset of classes), read from text such as `(reach b3)` or
//! `(load (mug bowl))`, drawn by weight, and turned into ground tasks for the classical planner
//! over the scene's objects.

use atamp_compiler::ground::{ground, GroundTask};
use atamp_compiler::ir::{self, Argument, Condition, Expression, ObjectId, TaskParameter, TypeId};
use rand::RngExt;

use crate::error::TampError;
use crate::model::Model;

/// One task of a distribution with its parameters bound.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct TaskInstance {
    /// The task's index in its distribution.
    pub task: usize,
    /// What is bound to its parameters, in parameter order.
    pub arguments: Vec<TaskArgument>,
}

/// What a task parameter is bound to.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum TaskArgument {
    /// An object of the parameter's type.
    Object(ObjectId),
    /// A non-empty subset of a `(subset-of …)` parameter's classes, in the order written there.
    Classes(Vec<TypeId>),
}

impl TaskArgument {
    /// The object bound, for an object parameter.
    pub fn object(&self) -> Option<ObjectId> {
        match self {
            TaskArgument::Object(object) => Some(*object),
            TaskArgument::Classes(_) => None,
        }
    }

    /// The argument as written: an object's name, or the classes in parentheses.
    fn describe(&self, model: &Model) -> String {
        match self {
            TaskArgument::Object(object) => model.name(*object).to_string(),
            TaskArgument::Classes(classes) => {
                let names: Vec<&str> = classes.iter().map(|c| model.type_name(*c)).collect();
                format!("({})", names.join(" "))
            }
        }
    }
}

impl TaskInstance {
    /// The instance as written: `(reach b3)`, `(load (mug bowl))`.
    pub fn describe(&self, model: &Model) -> String {
        let name = model.tasks.as_ref().and_then(|d| d.tasks.get(self.task)).map_or("?", |t| t.name.as_str());
        let mut words = vec![name.to_string()];
        words.extend(self.arguments.iter().map(|a| a.describe(model)));
        format!("({})", words.join(" "))
    }

    /// The object bound to the first parameter, if that parameter takes an object.
    pub fn first_object(&self) -> Option<ObjectId> {
        self.arguments.first().and_then(TaskArgument::object)
    }
}

/// The non-empty subsets of `classes`, each in the order written: by the binary count of their
/// members, the first class the lowest bit, so `(a b c)` gives a, b, a b, c, a c, b c, a b c.
fn subsets(classes: &[TypeId]) -> Vec<Vec<TypeId>> {
    (1u64..1 << classes.len())
        .map(|mask| classes.iter().enumerate().filter(|(i, _)| mask >> i & 1 == 1).map(|(_, c)| *c).collect())
        .collect()
}

fn distribution(model: &Model) -> Result<&ir::TaskDistribution, TampError> {
    model.tasks.as_ref().ok_or_else(|| {
        TampError::model(
            format!("domain `{}` has no task distribution", model.domain.name),
            "add `(define (tasks NAME) (:domain D) (:task (NAME ?x - TYPE) :goal …))`",
        )
    })
}

/// Every instance of the distribution with its weight, in task order and then object order.
pub fn instances(model: &Model) -> Result<Vec<(TaskInstance, f64)>, TampError> {
    let distribution = distribution(model)?;
    let mut out = Vec::new();
    for (index, task) in distribution.tasks.iter().enumerate() {
        let mut bindings: Vec<Vec<TaskArgument>> = vec![Vec::new()];
        for parameter in &task.parameters {
            let choices: Vec<TaskArgument> = match parameter {
                TaskParameter::Objects(set) => {
                    model.objects_in(set).into_iter().map(TaskArgument::Object).collect()
                }
                TaskParameter::SubsetOf(classes) => {
                    subsets(classes).into_iter().map(TaskArgument::Classes).collect()
                }
            };
            bindings = bindings
                .into_iter()
                .flat_map(|b| {
                    choices.iter().map(move |choice| {
                        let mut extended = b.clone();
                        extended.push(choice.clone());
                        extended
                    })
                })
                .collect();
        }
        for arguments in bindings {
            out.push((TaskInstance { task: index, arguments }, task.weight));
        }
    }
    Ok(out)
}

/// An instance drawn in proportion to its weight.
pub fn draw(instances: &[(TaskInstance, f64)], rng: &mut impl rand::Rng) -> Option<TaskInstance> {
    let total: f64 = instances.iter().map(|(_, w)| w).sum();
    if instances.is_empty() || total <= 0.0 {
        return None;
    }
    let mut x = rng.random_range(0.0..total);
    for (instance, weight) in instances {
        if x < *weight {
            return Some(instance.clone());
        }
        x -= weight;
    }
    instances.last().map(|(i, _)| i.clone())
}

/// One argument as written after a task's name: a word, or a parenthesised group of words.
#[derive(Debug, PartialEq)]
enum Written {
    Word(String),
    Group(Vec<String>),
}

/// The words of `text`, lower-cased, with the outer parentheses (if any) removed and each
/// parenthesised group kept as one argument: `(load (mug bowl))` gives `load` and the group.
fn split_task_text(text: &str) -> Result<Vec<Written>, TampError> {
    let unbalanced = || {
        TampError::model(
            format!("the task `{}` has unbalanced parentheses", text.trim()),
            "write it as `(TASK ARGUMENT…)`, a subset of classes in parentheses: `(load (mug bowl))`",
        )
    };
    let mut trimmed = text.trim();
    if let Some(inner) = trimmed.strip_prefix('(').and_then(|t| t.strip_suffix(')')) {
        trimmed = inner;
    }
    let spaced = trimmed.replace('(', " ( ").replace(')', " ) ");
    let mut out = Vec::new();
    let mut group: Option<Vec<String>> = None;
    for word in spaced.split_whitespace().map(str::to_ascii_lowercase) {
        match (word.as_str(), group.as_mut()) {
            ("(", None) => group = Some(Vec::new()),
            (")", Some(_)) => out.extend(group.take().map(Written::Group)),
            ("(" | ")", _) => return Err(unbalanced()),
            (_, Some(words)) => words.push(word),
            (_, None) => out.push(Written::Word(word)),
        }
    }
    match group {
        Some(_) => Err(unbalanced()),
        None => Ok(out),
    }
}

/// The instance `text` names: `(reach b3)`, `reach b3`, `(load (mug bowl))`, `load mug`.
pub fn parse(model: &Model, text: &str) -> Result<TaskInstance, TampError> {
    let distribution = distribution(model)?;
    let words = split_task_text(text)?;
    let names: Vec<&str> = distribution.tasks.iter().map(|t| t.name.as_str()).collect();
    let Some((Written::Word(name), written)) = words.split_first() else {
        return Err(TampError::model(
            "the task is empty or does not start with its name",
            format!("name a task: one of {}", names.join(", ")),
        ));
    };
    let index = distribution.tasks.iter().position(|t| t.name == *name).ok_or_else(|| {
        TampError::model(
            format!("no task `{name}` in distribution `{}`", distribution.name),
            format!("the tasks are: {}", names.join(", ")),
        )
    })?;
    let task = &distribution.tasks[index];
    if written.len() != task.parameters.len() {
        return Err(TampError::model(
            format!(
                "task `{}` takes {} arguments, {} given",
                task.name,
                task.parameters.len(),
                written.len()
            ),
            format!(
                "write it as `({} {})`",
                task.name,
                task.variables
                    .iter()
                    .take(task.parameters.len())
                    .map(|v| format!("?{}", v.name))
                    .collect::<Vec<_>>()
                    .join(" ")
            ),
        ));
    }
    let arguments = written
        .iter()
        .zip(&task.parameters)
        .map(|(argument, parameter)| match parameter {
            TaskParameter::Objects(set) => object_argument(model, &task.name, argument, set),
            TaskParameter::SubsetOf(classes) => classes_argument(model, &task.name, argument, classes),
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(TaskInstance { task: index, arguments })
}

/// An object parameter's argument: one object of the scene, of the parameter's type.
fn object_argument(
    model: &Model,
    task: &str,
    argument: &Written,
    set: &ir::TypeSet,
) -> Result<TaskArgument, TampError> {
    let Written::Word(word) = argument else {
        return Err(TampError::model(
            format!("task `{task}` takes an object there, not a group in parentheses"),
            "name one object of the scene",
        ));
    };
    let object = model.object(word).ok_or_else(|| {
        TampError::model(
            format!("no object `{word}` in scene `{}`", model.scene.name),
            format!(
                "the objects are: {}",
                model.scene.objects.iter().map(|o| o.name.as_str()).collect::<Vec<_>>().join(", ")
            ),
        )
    })?;
    if !model.in_types(object, set) {
        return Err(TampError::model(
            format!("`{word}` is not of the type task `{task}` takes"),
            "give an object of the parameter's type",
        ));
    }
    Ok(TaskArgument::Object(object))
}

/// A `(subset-of …)` parameter's argument: one class, or classes in parentheses, each one of
/// the parameter's, none twice; kept in the parameter's order, so that `(bowl mug)` and
/// `(mug bowl)` are the same instance.
fn classes_argument(
    model: &Model,
    task: &str,
    argument: &Written,
    classes: &[TypeId],
) -> Result<TaskArgument, TampError> {
    let words = match argument {
        Written::Word(word) => std::slice::from_ref(word),
        Written::Group(words) => words.as_slice(),
    };
    let allowed: Vec<&str> = classes.iter().map(|c| model.type_name(*c)).collect();
    let help =
        || format!("give one or more of {} in parentheses: `({})`", allowed.join(", "), allowed.join(" "));
    if words.is_empty() {
        return Err(TampError::model(format!("task `{task}` takes a non-empty set of classes"), help()));
    }
    let mut chosen = vec![false; classes.len()];
    for word in words {
        let Some(position) = allowed.iter().position(|name| name == word) else {
            return Err(TampError::model(
                format!("`{word}` is not one of the classes task `{task}` ranges over"),
                help(),
            ));
        };
        if std::mem::replace(&mut chosen[position], true) {
            return Err(TampError::model(format!("class `{word}` is given twice"), help()));
        }
    }
    let subset = classes.iter().zip(&chosen).filter(|(_, chosen)| **chosen).map(|(c, _)| *c).collect();
    Ok(TaskArgument::Classes(subset))
}

/// The ground task of an instance: the scene's objects and facts (every atom of an observed
/// predicate possible: see [`crate::observe`]), the task's goal.
pub fn ground_instance(model: &Model, instance: &TaskInstance) -> Result<GroundTask, TampError> {
    let task = &distribution(model)?.tasks[instance.task];
    let problem = ir::Problem {
        name: instance.describe(model),
        domain: model.scene.domain,
        objects: model.scene.objects.clone(),
        init: crate::observe::grounding_init(model),
        values: model.scene.values.clone(),
        goal: substitute(model, &task.goal, &instance.arguments),
        goal_variables: task.variables.clone(),
        metric: None,
    };
    Ok(ground(&model.domain, &problem))
}

/// The objects the ground goal of an instance names, in id order: the bodies a task is about,
/// so that a plan moving any other has moved it out of the way.
pub fn goal_objects(model: &Model, instance: &TaskInstance) -> Result<Vec<ObjectId>, TampError> {
    fn literals(condition: &atamp_compiler::ground::GroundCondition, out: &mut Vec<usize>) {
        use atamp_compiler::ground::GroundCondition::*;
        match condition {
            True | False => {}
            Literal(fact, _) => out.push(fact.0 as usize),
            And(parts) | Or(parts) => parts.iter().for_each(|part| literals(part, out)),
        }
    }
    let ground = ground_instance(model, instance)?;
    let mut facts = Vec::new();
    literals(&ground.goal, &mut facts);
    let mut objects: Vec<ObjectId> =
        facts.iter().flat_map(|&f| ground.facts[f].arguments.iter().copied()).collect();
    objects.sort_unstable();
    objects.dedup();
    Ok(objects)
}

/// `condition` with the task parameters (slots `0..arguments.len()`) replaced by what is bound
/// to them: an object for an object parameter; and `(member-of ?x ?cs)`, for a subset `?cs`,
/// by whether `?x` is of one of its classes (for a quantified `?x`, a disjunction of equalities
/// with the scene's objects of those classes, which grounding decides per binding).
fn substitute(model: &Model, condition: &Condition, arguments: &[TaskArgument]) -> Condition {
    let argument = |a: &Argument| bind(a, arguments);
    let all = |parts: &[Condition]| parts.iter().map(|p| substitute(model, p, arguments)).collect();
    match condition {
        Condition::True => Condition::True,
        Condition::And(parts) => Condition::And(all(parts)),
        Condition::Or(parts) => Condition::Or(all(parts)),
        Condition::Not(inner) => Condition::Not(Box::new(substitute(model, inner, arguments))),
        Condition::Imply(a, b) => Condition::Imply(
            Box::new(substitute(model, a, arguments)),
            Box::new(substitute(model, b, arguments)),
        ),
        Condition::Exists(vars, body) => {
            Condition::Exists(vars.clone(), Box::new(substitute(model, body, arguments)))
        }
        Condition::Forall(vars, body) => {
            Condition::Forall(vars.clone(), Box::new(substitute(model, body, arguments)))
        }
        Condition::Atom(atom) => Condition::Atom(ir::Atom {
            predicate: atom.predicate,
            arguments: atom.arguments.iter().map(argument).collect(),
        }),
        Condition::Equal(a, b) => Condition::Equal(argument(a), argument(b)),
        Condition::Compare(op, a, b) => Condition::Compare(
            *op,
            Box::new(substitute_expression(a, arguments)),
            Box::new(substitute_expression(b, arguments)),
        ),
        Condition::MemberOf(a, subset) => match arguments.get(*subset as usize) {
            Some(TaskArgument::Classes(classes)) => membership(model, argument(a), classes),
            _ => Condition::MemberOf(argument(a), *subset),
        },
    }
}

/// Whether `x` is of one of `classes`, as a condition grounding decides.
fn membership(model: &Model, x: Argument, classes: &[TypeId]) -> Condition {
    let set = ir::TypeSet(classes.to_vec());
    match x {
        Argument::Object(object) => match model.in_types(object, &set) {
            true => Condition::True,
            false => Condition::Not(Box::new(Condition::True)),
        },
        Argument::Variable(_) => Condition::Or(
            model.objects_in(&set).into_iter().map(|o| Condition::Equal(x, Argument::Object(o))).collect(),
        ),
    }
}

/// A task parameter's slot replaced by the object bound to it; anything else as it is.
fn bind(a: &Argument, arguments: &[TaskArgument]) -> Argument {
    match a {
        Argument::Variable(slot) => match arguments.get(*slot as usize) {
            Some(TaskArgument::Object(object)) => Argument::Object(*object),
            _ => *a,
        },
        other => *other,
    }
}

fn substitute_expression(expression: &Expression, arguments: &[TaskArgument]) -> Expression {
    let all = |parts: &[Expression]| parts.iter().map(|p| substitute_expression(p, arguments)).collect();
    let argument = |a: &Argument| bind(a, arguments);
    match expression {
        Expression::Number(n) => Expression::Number(*n),
        Expression::Function(f, args) => Expression::Function(*f, args.iter().map(argument).collect()),
        Expression::Argument(a) => Expression::Argument(argument(a)),
        Expression::Add(p) => Expression::Add(all(p)),
        Expression::Subtract(p) => Expression::Subtract(all(p)),
        Expression::Multiply(p) => Expression::Multiply(all(p)),
        Expression::Divide(p) => Expression::Divide(all(p)),
        Expression::Call(name, p) => Expression::Call(name.clone(), all(p)),
    }
}
