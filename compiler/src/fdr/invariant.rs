//! Invariant synthesis on the lifted domain: candidate sets of atoms of which at most one is
//! true for each binding of the invariant's parameters, proved by showing every action
//! *balanced* (each add of an atom of an instance comes with a delete of an atom of the same
//! instance that was true before) and never *too heavy* (two adds to one instance), and refined
//! by the deletes of an action that refutes them, after Helmert (2009) and Fast Downward's
//! translator. The proofs are syntactic: where they cannot show balance, the candidate is
//! refuted, so a proved invariant holds, at the cost of missing a few that would.

use std::collections::{BTreeSet, VecDeque};

use crate::ir::{self, Argument, Atom, Change, Condition, PredicateId, PredicateKind};

/// The most candidates synthesis tries; beyond it, it keeps the invariants proved so far (Fast
/// Downward stops at 100,000 or 300 s; candidates here are few per predicate, so this bound is
/// reached only on domains whose refinements multiply).
const MAX_CANDIDATES: usize = 10_000;

/// The atoms of one predicate within an invariant.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Part {
    /// The predicate.
    pub predicate: PredicateId,
    /// For each parameter of the invariant, the argument position that holds it.
    pub order: Vec<usize>,
    /// The argument position left free (counted over), if any.
    pub counted: Option<usize>,
}

impl Part {
    /// The invariant's parameters that an atom of this part's predicate stands for.
    pub fn parameters<T: Copy>(&self, arguments: &[T]) -> Vec<T> {
        self.order.iter().map(|position| arguments[*position]).collect()
    }
}

/// A candidate or proved invariant: at most one atom of its parts is true for each binding of
/// its parameters. Parts are sorted by predicate, one per predicate.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Invariant {
    /// Its parts.
    pub parts: Vec<Part>,
}

impl Invariant {
    /// The part of `predicate`, if the invariant has one.
    pub fn part(&self, predicate: PredicateId) -> Option<&Part> {
        self.parts.iter().find(|p| p.predicate == predicate)
    }

    fn with(&self, part: Part) -> Invariant {
        let mut parts = self.parts.clone();
        parts.push(part);
        parts.sort();
        Invariant { parts }
    }
}

/// One add or delete effect, as the proofs read it.
struct EffectView<'a> {
    forall: &'a [u32],
    condition: &'a Condition,
    /// The positive atoms of the condition's top-level conjunction, collected once.
    condition_atoms: Vec<&'a Atom>,
    atom: &'a Atom,
    add: bool,
}

/// What the proofs need of an action: the atoms its precondition requires, the arguments it
/// requires to differ, and its add and delete effects.
struct ActionView<'a> {
    required: Vec<&'a Atom>,
    distinct: Vec<(Argument, Argument)>,
    effects: Vec<EffectView<'a>>,
    /// For each variable, the types an object bound to it may have.
    kinds: Vec<Vec<bool>>,
    /// The same for the domain's constants.
    constant_kinds: &'a [Vec<bool>],
}

/// For each type, the types an object of it may have: itself and its descendants.
fn descendants(domain: &ir::Domain) -> Vec<Vec<bool>> {
    let count = domain.types.len();
    let mut below = vec![vec![false; count]; count];
    for (t, row) in below.iter_mut().enumerate() {
        row[t] = true;
    }
    // Parents come before children or not: iterate to a fixed point (type graphs are small).
    let mut changed = true;
    while changed {
        changed = false;
        for child in 0..count {
            for parent in domain.types[child].parents.iter().map(|p| p.0 as usize) {
                let inherited = below[child].clone();
                for (mine, theirs) in below[parent].iter_mut().zip(inherited) {
                    if theirs && !*mine {
                        *mine = true;
                        changed = true;
                    }
                }
            }
        }
    }
    below
}

impl<'a> ActionView<'a> {
    fn new(action: &'a ir::Action, below: &[Vec<bool>], constant_kinds: &'a [Vec<bool>]) -> ActionView<'a> {
        let all = vec![true; below.len()];
        let kinds = action
            .variables
            .iter()
            .map(|variable| match &variable.type_ {
                ir::VariableType::Objects(set) => (0..below.len())
                    .map(|t| set.0.iter().any(|s| below.get(s.0 as usize).is_some_and(|row| row[t])))
                    .collect(),
                _ => all.clone(),
            })
            .collect();
        let mut required = Vec::new();
        let mut distinct = Vec::new();
        conjuncts(&action.precondition, &mut required, &mut distinct);
        let effects = action
            .effects
            .iter()
            .filter_map(|effect| {
                let (atom, add) = match &effect.change {
                    Change::Add(atom) => (atom, true),
                    Change::Delete(atom) => (atom, false),
                    Change::Assign { .. } => return None,
                };
                let mut condition_atoms = Vec::new();
                conjuncts(&effect.condition, &mut condition_atoms, &mut Vec::new());
                Some(EffectView {
                    forall: &effect.forall,
                    condition: &effect.condition,
                    condition_atoms,
                    atom,
                    add,
                })
            })
            .collect();
        ActionView { required, distinct, effects, kinds, constant_kinds }
    }

    /// The types an object that `term` denotes may have.
    fn kinds_of(&self, term: Term) -> Option<&[bool]> {
        match term {
            Term::Variable(v, _) => self.kinds.get(v as usize).map(Vec::as_slice),
            Term::Object(o) => self.constant_kinds.get(o.0 as usize).map(Vec::as_slice),
        }
    }

    /// Whether `atom` is surely true when `effect` applies: the precondition or the effect's
    /// own condition requires it.
    fn true_before(&self, effect: &EffectView, atom: &Atom) -> bool {
        self.required.iter().chain(&effect.condition_atoms).any(|required| *required == atom)
    }
}

/// Collects the positive atoms and the inequalities of a condition's top-level conjunction.
fn conjuncts<'a>(
    condition: &'a Condition,
    atoms: &mut Vec<&'a Atom>,
    distinct: &mut Vec<(Argument, Argument)>,
) {
    match condition {
        Condition::And(parts) => parts.iter().for_each(|part| conjuncts(part, atoms, distinct)),
        Condition::Atom(atom) => atoms.push(atom),
        Condition::Not(inner) => {
            if let Condition::Equal(a, b) = inner.as_ref() {
                distinct.push((*a, *b));
            }
        }
        _ => {}
    }
}

/// Whether a delete can balance an add: it happens whenever the add does (unconditional, or on
/// the same condition, for the same quantified bindings).
fn deletes_with(delete: &EffectView, add: &EffectView) -> bool {
    !delete.add
        && (delete.forall.is_empty() || delete.forall == add.forall)
        && (*delete.condition == Condition::True || delete.condition == add.condition)
}

/// Every invariant of `domain` that synthesis proves, sorted.
pub fn synthesise(domain: &ir::Domain) -> Vec<Invariant> {
    let below = descendants(domain);
    let constant_kinds: Vec<Vec<bool>> = domain
        .constants
        .iter()
        .map(|c| (0..below.len()).map(|t| t == c.type_.0 as usize).collect())
        .collect();
    let actions: Vec<ActionView> =
        domain.actions.iter().map(|a| ActionView::new(a, &below, &constant_kinds)).collect();
    let fluents: BTreeSet<PredicateId> = actions
        .iter()
        .flat_map(|a| a.effects.iter().map(|e| e.atom.predicate))
        .filter(|p| domain.predicates[p.0 as usize].kind == PredicateKind::Fluent)
        .collect();
    let mut queue = VecDeque::new();
    let mut seen = BTreeSet::new();
    for predicate in fluents {
        let arity = domain.predicates[predicate.0 as usize].parameters.len();
        let counted = std::iter::once(None).chain((0..arity).map(Some));
        for counted in counted {
            let order = (0..arity).filter(|p| Some(*p) != counted).collect();
            let candidate = Invariant { parts: vec![Part { predicate, order, counted }] };
            if seen.insert(candidate.clone()) {
                queue.push_back(candidate);
            }
        }
    }
    let mut proved = Vec::new();
    let mut tried = 0;
    while let Some(candidate) = queue.pop_front() {
        tried += 1;
        if tried > MAX_CANDIDATES {
            break;
        }
        match check(&candidate, &actions) {
            Ok(()) => proved.push(candidate),
            Err(refinements) => {
                for refined in refinements {
                    if seen.insert(refined.clone()) {
                        queue.push_back(refined);
                    }
                }
            }
        }
    }
    proved.sort();
    proved
}

/// Proves `invariant` against every action, or returns the refinements of the first add effect
/// that refutes it (none when an action is too heavy: no part added makes it lighter).
fn check(invariant: &Invariant, actions: &[ActionView]) -> Result<(), Vec<Invariant>> {
    for action in actions {
        if too_heavy(invariant, action) {
            return Err(Vec::new());
        }
        for add in action.effects.iter().filter(|e| e.add) {
            let Some(part) = invariant.part(add.atom.predicate) else { continue };
            if !balanced(invariant, part, add, action) {
                return Err(refinements(invariant, part, add, action));
            }
        }
    }
    Ok(())
}

/// Whether `add` leaves its instance's count as it was: its atom was true already, or the
/// action deletes an atom of the same instance that was true.
fn balanced(invariant: &Invariant, part: &Part, add: &EffectView, action: &ActionView) -> bool {
    if action.true_before(add, add.atom) {
        return true;
    }
    let parameters = part.parameters(&add.atom.arguments);
    action.effects.iter().filter(|delete| deletes_with(delete, add)).any(|delete| {
        invariant.part(delete.atom.predicate).is_some_and(|other| {
            other.parameters(&delete.atom.arguments) == parameters && action.true_before(add, delete.atom)
        })
    })
}

/// The invariant with one more part, for each delete of the action that would balance `add`
/// if its predicate were in the invariant.
fn refinements(invariant: &Invariant, part: &Part, add: &EffectView, action: &ActionView) -> Vec<Invariant> {
    let parameters = part.parameters(&add.atom.arguments);
    let mut out = Vec::new();
    for delete in action.effects.iter().filter(|delete| deletes_with(delete, add)) {
        if invariant.part(delete.atom.predicate).is_some() || !action.true_before(add, delete.atom) {
            continue;
        }
        let arguments = &delete.atom.arguments;
        let mut order = Vec::new();
        for parameter in &parameters {
            match (0..arguments.len()).find(|p| arguments[*p] == *parameter && !order.contains(p)) {
                Some(position) => order.push(position),
                None => break,
            }
        }
        let left: Vec<usize> = (0..arguments.len()).filter(|p| !order.contains(p)).collect();
        if order.len() == parameters.len() && left.len() <= 1 {
            out.push(invariant.with(Part {
                predicate: delete.atom.predicate,
                order,
                counted: left.first().copied(),
            }));
        }
    }
    out
}

/// Whether the action may add two different atoms of one instance: two add effects (or one,
/// quantified, for two bindings) whose parameters can be equal while their atoms differ.
fn too_heavy(invariant: &Invariant, action: &ActionView) -> bool {
    let adds: Vec<&EffectView> =
        action.effects.iter().filter(|e| e.add && invariant.part(e.atom.predicate).is_some()).collect();
    for (i, first) in adds.iter().enumerate() {
        let quantified = first
            .atom
            .arguments
            .iter()
            .any(|a| matches!(a, Argument::Variable(v) if first.forall.contains(v)));
        for (j, second) in adds.iter().enumerate().skip(i) {
            if i == j && !quantified {
                continue;
            }
            if may_collide(invariant, action, first, second) {
                return true;
            }
        }
    }
    false
}

/// A term of the unification: a variable of the action (or of the second effect's renamed
/// quantified variables), or an object.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Term {
    Variable(u32, bool),
    Object(ir::ObjectId),
}

impl Term {
    /// An argument of the action as written (not renamed).
    fn of(argument: &Argument) -> Term {
        match argument {
            Argument::Variable(v) => Term::Variable(*v, false),
            Argument::Object(o) => Term::Object(*o),
        }
    }
}

/// Whether `first` and `second` (its quantified variables renamed apart) can add atoms of one
/// instance that differ, under the action's inequalities.
fn may_collide(invariant: &Invariant, action: &ActionView, first: &EffectView, second: &EffectView) -> bool {
    let term = |argument: &Argument, effect: &EffectView, renamed: bool| match argument {
        Argument::Variable(v) => Term::Variable(*v, renamed && effect.forall.contains(v)),
        Argument::Object(o) => Term::Object(*o),
    };
    let first_terms: Vec<Term> = first.atom.arguments.iter().map(|a| term(a, first, false)).collect();
    let second_terms: Vec<Term> = second.atom.arguments.iter().map(|a| term(a, second, true)).collect();
    let mut classes = Classes::default();
    let (Some(p1), Some(p2)) = (invariant.part(first.atom.predicate), invariant.part(second.atom.predicate))
    else {
        return false;
    };
    for (a, b) in p1.parameters(&first_terms).into_iter().zip(p2.parameters(&second_terms)) {
        classes.merge(a, b);
    }
    if !classes.consistent(action) || precondition_breaks(invariant, action, &classes) {
        return false;
    }
    first.atom.predicate != second.atom.predicate
        || first_terms.iter().zip(&second_terms).any(|(a, b)| !classes.same(*a, *b))
}

/// Whether, under the equalities of `classes`, the precondition requires two atoms of one
/// instance that are surely different: no state the proof reasons about (each obeys the
/// invariant, by induction) has them both, so the action never applies so bound.
fn precondition_breaks(invariant: &Invariant, action: &ActionView, classes: &Classes) -> bool {
    let terms = |atom: &Atom| -> Vec<Term> { atom.arguments.iter().map(Term::of).collect() };
    let in_invariant: Vec<(&Part, Vec<Term>, PredicateId)> = action
        .required
        .iter()
        .filter_map(|atom| invariant.part(atom.predicate).map(|part| (part, terms(atom), atom.predicate)))
        .collect();
    in_invariant.iter().enumerate().any(|(i, (part_a, a, predicate_a))| {
        in_invariant[i + 1..].iter().any(|(part_b, b, predicate_b)| {
            let one_instance =
                part_a.parameters(a).into_iter().zip(part_b.parameters(b)).all(|(x, y)| classes.same(x, y));
            let different = predicate_a != predicate_b
                || a.iter().zip(b).any(|(x, y)| classes.surely_apart(*x, *y, action));
            one_instance && different
        })
    })
}

/// Equivalence classes of terms, for unification by hand (tasks have few variables per action).
#[derive(Default)]
struct Classes {
    members: Vec<Vec<Term>>,
}

impl Classes {
    fn find(&self, term: Term) -> Option<usize> {
        self.members.iter().position(|class| class.contains(&term))
    }

    fn merge(&mut self, a: Term, b: Term) {
        match (self.find(a), self.find(b)) {
            (Some(x), Some(y)) if x == y => {}
            (Some(x), Some(y)) => {
                let moved = self.members.remove(x.max(y));
                self.members[x.min(y)].extend(moved);
            }
            (Some(x), None) => self.members[x].push(b),
            (None, Some(y)) => self.members[y].push(a),
            (None, None) => self.members.push(if a == b { vec![a] } else { vec![a, b] }),
        }
    }

    fn same(&self, a: Term, b: Term) -> bool {
        a == b || self.find(a).is_some_and(|x| Some(x) == self.find(b))
    }

    /// Whether `a` and `b` can never denote one object: two different objects, or a pair the
    /// precondition requires to differ, as the classes stand.
    fn surely_apart(&self, a: Term, b: Term, action: &ActionView) -> bool {
        if self.same(a, b) {
            return false;
        }
        let object = |t: Term| match t {
            Term::Object(o) => Some(o),
            Term::Variable(..) => self.find(t).and_then(|class| {
                self.members[class].iter().find_map(|m| match m {
                    Term::Object(o) => Some(*o),
                    Term::Variable(..) => None,
                })
            }),
        };
        matches!((object(a), object(b)), (Some(x), Some(y)) if x != y)
            || action.distinct.iter().any(|(x, y)| {
                let (x, y) = (Term::of(x), Term::of(y));
                (self.same(x, a) && self.same(y, b)) || (self.same(x, b) && self.same(y, a))
            })
    }

    /// No class holds two objects, two arguments the precondition requires to differ, or terms
    /// of types no object has in common (a `player` and a `stone`).
    fn consistent(&self, action: &ActionView) -> bool {
        let objects_apart = self
            .members
            .iter()
            .all(|class| class.iter().filter(|t| matches!(t, Term::Object(_))).count() <= 1);
        let typed = self.members.iter().all(|class| {
            let kinds: Vec<&[bool]> = class.iter().filter_map(|t| action.kinds_of(*t)).collect();
            let width = kinds.first().map_or(0, |k| k.len());
            kinds.is_empty() || (0..width).any(|t| kinds.iter().all(|k| k.get(t).copied().unwrap_or(false)))
        });
        objects_apart && typed && action.distinct.iter().all(|(a, b)| !self.same(Term::of(a), Term::of(b)))
    }
}
