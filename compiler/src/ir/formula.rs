//! Conditions, effects and expressions of the IR.

use serde::{Deserialize, Serialize};

use super::{FunctionId, ObjectId, PredicateId};

/// An argument of an atom: a variable slot of the enclosing action or axiom, or an object.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Argument {
    /// A variable, by index into the action's or axiom's variables.
    Variable(u32),
    /// An object: a constant in a domain, any object in a problem.
    Object(ObjectId),
}

/// An atom with arguments.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Atom {
    /// The predicate.
    pub predicate: PredicateId,
    /// Its arguments.
    pub arguments: Vec<Argument>,
}

/// A condition.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Condition {
    /// Always true (an empty precondition, `(and)`).
    True,
    /// All of them.
    And(Vec<Condition>),
    /// Any of them.
    Or(Vec<Condition>),
    /// Not this one.
    Not(Box<Condition>),
    /// `(imply A B)`, kept as written; grounding normalises it.
    Imply(Box<Condition>, Box<Condition>),
    /// Some binding of these variables (indices) makes the body true.
    Exists(Vec<u32>, Box<Condition>),
    /// Every binding of these variables makes the body true.
    Forall(Vec<u32>, Box<Condition>),
    /// A fact.
    Atom(Atom),
    /// Two arguments denote the same object.
    Equal(Argument, Argument),
    /// A numeric comparison. Its sides are boxed so that the common variants (atoms, and lists
    /// of conditions) decide the size of every condition: 40 bytes rather than 104.
    Compare(Comparison, Box<Expression>, Box<Expression>),
    /// `(member-of ?x ?cs)` in a task goal: the object is of one of the classes of the subset
    /// task parameter in slot `subset`.
    MemberOf(Argument, u32),
}

/// A numeric comparison operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Comparison {
    /// `=`
    Equal,
    /// `<`
    Less,
    /// `<=`
    LessEqual,
    /// `>`
    Greater,
    /// `>=`
    GreaterEqual,
}

/// One effect of an action: for every binding of `forall`, when `condition` holds, `change`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Effect {
    /// Variables (indices) the effect is universally quantified over, outermost first.
    pub forall: Vec<u32>,
    /// When it applies (`True` for an unconditional effect).
    pub condition: Condition,
    /// What it does.
    pub change: Change,
}

/// What an effect does.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Change {
    /// Makes the atom true.
    Add(Atom),
    /// Makes the atom false.
    Delete(Atom),
    /// Changes a function's value (other than `total-cost`, which becomes the action's cost).
    Assign {
        /// How the value changes.
        operator: Assignment,
        /// The function.
        function: FunctionId,
        /// Its arguments.
        arguments: Vec<Argument>,
        /// The new value, or the amount of change; boxed, as a comparison's sides are, to keep
        /// every effect small.
        value: Box<Expression>,
    },
}

/// How an assignment changes a value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Assignment {
    /// `assign`
    Assign,
    /// `increase`
    Increase,
    /// `decrease`
    Decrease,
    /// `scale-up`
    ScaleUp,
    /// `scale-down`
    ScaleDown,
}

/// A numeric or continuous expression.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Expression {
    /// A number.
    Number(f64),
    /// A function's value at arguments.
    Function(FunctionId, Vec<Argument>),
    /// A variable's value (a continuous parameter, or an object).
    Argument(Argument),
    /// `a + b + …`
    Add(Vec<Expression>),
    /// `a - b`, or `-a` with one operand.
    Subtract(Vec<Expression>),
    /// `a * b * …`
    Multiply(Vec<Expression>),
    /// `a / b`
    Divide(Vec<Expression>),
    /// A stdlib or value-constructor call, by qualified name, with its arguments.
    Call(String, Vec<Expression>),
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A large domain holds hundreds of thousands of conditions and effects: boxing the rare
    /// big variants keeps them small (the 5 MB bench's IR went from 48.8 to 30.7 MB).
    #[test]
    fn conditions_and_effects_stay_small() {
        assert!(std::mem::size_of::<Condition>() <= 40, "{}", std::mem::size_of::<Condition>());
        assert!(std::mem::size_of::<Effect>() <= 104, "{}", std::mem::size_of::<Effect>());
    }
}
