//! Tasks: the instances of a task distribution (one per binding of a task's parameters), read
//! from text such as `(reach b3)`, drawn by weight, and turned into ground tasks for the
//! classical planner over the scene's objects.

use atamp_compiler::ground::{ground, GroundTask};
use atamp_compiler::ir::{self, Argument, Condition, Expression, ObjectId, TaskParameter};
use rand::RngExt;

use crate::error::TampError;
use crate::model::Model;

/// One task of a distribution with its parameters bound.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct TaskInstance {
    /// The task's index in its distribution.
    pub task: usize,
    /// The objects bound to its parameters.
    pub arguments: Vec<ObjectId>,
}

impl TaskInstance {
    /// The instance as written: `(reach b3)`.
    pub fn describe(&self, model: &Model) -> String {
        let name = model.tasks.as_ref().and_then(|d| d.tasks.get(self.task)).map_or("?", |t| t.name.as_str());
        let mut words = vec![name.to_string()];
        words.extend(self.arguments.iter().map(|o| model.name(*o).to_string()));
        format!("({})", words.join(" "))
    }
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
        let mut bindings: Vec<Vec<ObjectId>> = vec![Vec::new()];
        for parameter in &task.parameters {
            let TaskParameter::Objects(set) = parameter else {
                return Err(TampError::model(
                    format!(
                        "task `{}` ranges over subsets of classes, which refinement does not draw yet",
                        task.name
                    ),
                    "give its parameters object types",
                ));
            };
            let objects = model.objects_in(set);
            bindings = bindings
                .into_iter()
                .flat_map(|b| {
                    objects.iter().map(move |o| {
                        let mut extended = b.clone();
                        extended.push(*o);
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

/// The instance `text` names: `(reach b3)`, or `reach b3`.
pub fn parse(model: &Model, text: &str) -> Result<TaskInstance, TampError> {
    let distribution = distribution(model)?;
    let inner = text.trim().trim_start_matches('(').trim_end_matches(')');
    let words: Vec<String> = inner.split_whitespace().map(str::to_ascii_lowercase).collect();
    let names: Vec<&str> = distribution.tasks.iter().map(|t| t.name.as_str()).collect();
    let Some((name, objects)) = words.split_first() else {
        return Err(TampError::model(
            "the task is empty",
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
    if objects.len() != task.parameters.len() {
        return Err(TampError::model(
            format!(
                "task `{}` takes {} arguments, {} given",
                task.name,
                task.parameters.len(),
                objects.len()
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
    let mut arguments = Vec::new();
    for (word, parameter) in objects.iter().zip(&task.parameters) {
        let object = model.object(word).ok_or_else(|| {
            TampError::model(
                format!("no object `{word}` in scene `{}`", model.scene.name),
                format!(
                    "the objects are: {}",
                    model.scene.objects.iter().map(|o| o.name.as_str()).collect::<Vec<_>>().join(", ")
                ),
            )
        })?;
        if let TaskParameter::Objects(set) = parameter {
            if !model.in_types(object, set) {
                return Err(TampError::model(
                    format!("`{word}` is not of the type task `{}` takes", task.name),
                    "give an object of the parameter's type",
                ));
            }
        }
        arguments.push(object);
    }
    Ok(TaskInstance { task: index, arguments })
}

/// The ground task of an instance: the scene's objects and facts, the task's goal.
pub fn ground_instance(model: &Model, instance: &TaskInstance) -> Result<GroundTask, TampError> {
    let task = &distribution(model)?.tasks[instance.task];
    let problem = ir::Problem {
        name: instance.describe(model),
        domain: model.scene.domain,
        objects: model.scene.objects.clone(),
        init: model.scene.init.clone(),
        values: model.scene.values.clone(),
        goal: substitute(&task.goal, &instance.arguments),
        goal_variables: task.variables.clone(),
        metric: None,
    };
    Ok(ground(&model.domain, &problem))
}

/// `condition` with the task parameters (slots `0..objects.len()`) replaced by objects.
fn substitute(condition: &Condition, objects: &[ObjectId]) -> Condition {
    let argument = |a: &Argument| match a {
        Argument::Variable(slot) if (*slot as usize) < objects.len() => {
            Argument::Object(objects[*slot as usize])
        }
        other => *other,
    };
    let all = |parts: &[Condition]| parts.iter().map(|p| substitute(p, objects)).collect();
    match condition {
        Condition::True => Condition::True,
        Condition::And(parts) => Condition::And(all(parts)),
        Condition::Or(parts) => Condition::Or(all(parts)),
        Condition::Not(inner) => Condition::Not(Box::new(substitute(inner, objects))),
        Condition::Imply(a, b) => {
            Condition::Imply(Box::new(substitute(a, objects)), Box::new(substitute(b, objects)))
        }
        Condition::Exists(vars, body) => Condition::Exists(vars.clone(), Box::new(substitute(body, objects))),
        Condition::Forall(vars, body) => Condition::Forall(vars.clone(), Box::new(substitute(body, objects))),
        Condition::Atom(atom) => Condition::Atom(ir::Atom {
            predicate: atom.predicate,
            arguments: atom.arguments.iter().map(argument).collect(),
        }),
        Condition::Equal(a, b) => Condition::Equal(argument(a), argument(b)),
        Condition::Compare(op, a, b) => Condition::Compare(
            *op,
            Box::new(substitute_expression(a, objects)),
            Box::new(substitute_expression(b, objects)),
        ),
        Condition::MemberOf(a, subset) => Condition::MemberOf(argument(a), *subset),
    }
}

fn substitute_expression(expression: &Expression, objects: &[ObjectId]) -> Expression {
    let all = |parts: &[Expression]| parts.iter().map(|p| substitute_expression(p, objects)).collect();
    let argument = |a: &Argument| match a {
        Argument::Variable(slot) if (*slot as usize) < objects.len() => {
            Argument::Object(objects[*slot as usize])
        }
        other => *other,
    };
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
