//! The qualitative measure of an experiment (`blocking` in `experiment.ron`): after each task of
//! one kind, the share of the bodies some atom selects that stand in the way of a body of
//! another type. The cabinet's reads "of the items in the cabinet after a load, how many block
//! an item of another class", the paper's claim that anticipatory plans load items where they do
//! not block the next task's.

use atamp_compiler::ir::ObjectId;
use atamp_keys::derive_seed;
use atamp_tamp::facts::Atom;
use atamp_tamp::task::TaskInstance;
use atamp_tamp::{Model, Situation, TampError};

use crate::schema::Blocking;

/// One argument of an atom pattern.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Slot {
    /// The body counted.
    X,
    /// The body it may be in the way of.
    Y,
    /// A fixed object.
    Object(ObjectId),
}

/// `(in ?x cabinet)`, read.
#[derive(Clone, Debug, PartialEq)]
struct Pattern {
    predicate: String,
    slots: Vec<Slot>,
}

/// A [`Blocking`] resolved against a model: the task it follows, the atoms, and the objects
/// `?x` and `?y` range over (those of the predicates' parameter types).
#[derive(Clone, Debug, PartialEq)]
pub struct BlockingMeasure {
    task: usize,
    among: Pattern,
    test: Pattern,
    xs: Vec<ObjectId>,
    ys: Vec<ObjectId>,
}

/// What one end state held: how many bodies were counted, and how many of them were in the way.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Blocked {
    /// Bodies for which `among` held.
    pub counted: usize,
    /// Those of them in the way of a body of another type.
    pub blocking: usize,
}

impl BlockingMeasure {
    /// Resolves `blocking` in `model`, reporting a task, predicate or object it does not have.
    pub fn resolve(model: &Model, blocking: &Blocking) -> Result<BlockingMeasure, TampError> {
        let tasks = model.tasks.as_ref().map(|d| d.tasks.as_slice()).unwrap_or_default();
        let task = tasks.iter().position(|t| t.name == blocking.after).ok_or_else(|| {
            TampError::model(
                format!(
                    "`blocking.after` names `{}`, which is not a task of the distribution",
                    blocking.after
                ),
                "name one of the `(:task …)` forms of the domain's tasks",
            )
        })?;
        let among = pattern(model, &blocking.among)?;
        let test = pattern(model, &blocking.test)?;
        let xs = ranged(model, &among, Slot::X, "among")?;
        let ys = ranged(model, &test, Slot::Y, "test")?;
        Ok(BlockingMeasure { task, among, test, xs, ys })
    }

    /// Whether `instance` is a task whose end state is measured.
    pub fn follows(&self, instance: &TaskInstance) -> bool {
        instance.task == self.task
    }

    /// Counts in `situation`; tests that draw draw from streams of `seed`, one per question.
    pub fn measure(&self, model: &Model, situation: &Situation, seed: u64) -> Result<Blocked, TampError> {
        let mut blocked = Blocked { counted: 0, blocking: 0 };
        let mut question = 0u64;
        let mut holds = |pattern: &Pattern, x: ObjectId, y: ObjectId| {
            question += 1;
            let arguments = pattern
                .slots
                .iter()
                .map(|slot| match slot {
                    Slot::X => x,
                    Slot::Y => y,
                    Slot::Object(o) => *o,
                })
                .collect();
            Atom::new(model, &pattern.predicate, arguments)?.holds(
                model,
                situation,
                derive_seed(seed, question),
            )
        };
        for &x in &self.xs {
            if !holds(&self.among, x, x)? {
                continue;
            }
            blocked.counted += 1;
            let type_of = |o: ObjectId| model.scene.objects[o.0 as usize].type_;
            for &y in self.ys.iter().filter(|&&y| type_of(y) != type_of(x)) {
                if holds(&self.test, x, y)? {
                    blocked.blocking += 1;
                    break;
                }
            }
        }
        Ok(blocked)
    }
}

/// Reads `(name ?x object …)`, checking the predicate and its arity.
fn pattern(model: &Model, text: &str) -> Result<Pattern, TampError> {
    let inner = text.trim().strip_prefix('(').and_then(|t| t.strip_suffix(')'));
    let mut words = inner.unwrap_or("").split_whitespace();
    let Some(predicate) = words.next() else {
        return Err(TampError::model(
            format!("`{text}` is not an atom"),
            "write it as the domain writes one: `(in ?x cabinet)`",
        ));
    };
    let slots = words
        .map(|word| match word {
            "?x" => Ok(Slot::X),
            "?y" => Ok(Slot::Y),
            name => model.object(name).map(Slot::Object).ok_or_else(|| {
                TampError::model(
                    format!("`{text}` names `{name}`, which is no object of the scene"),
                    "use `?x`, `?y` or an object's name",
                )
            }),
        })
        .collect::<Result<Vec<Slot>, TampError>>()?;
    let predicate = predicate.to_ascii_lowercase();
    // Checks that the predicate is observed or tested and takes as many arguments.
    Atom::new(model, &predicate, vec![ObjectId(0); slots.len()])?;
    Ok(Pattern { predicate, slots })
}

/// The objects of the type of the parameter `slot` fills in `pattern`.
fn ranged(model: &Model, pattern: &Pattern, slot: Slot, field: &str) -> Result<Vec<ObjectId>, TampError> {
    let predicate = model.domain.predicates.iter().find(|p| p.name == pattern.predicate);
    let position = pattern.slots.iter().position(|s| *s == slot);
    match (predicate, position) {
        (Some(predicate), Some(position)) => Ok(model.objects_in(&predicate.parameters[position])),
        _ => Err(TampError::model(
            format!("`blocking.{field}` has no `{}`", if slot == Slot::X { "?x" } else { "?y" }),
            "write `among` over `?x` and `test` over `?x` and `?y`: `(obstructs ?x ?y)`",
        )),
    }
}
