//! Grounding a condition under a binding: quantifiers expanded over the objects, `imply`
//! rewritten, negations pushed to the facts, static facts, equalities and static comparisons
//! decided, and facts that are never reachable folded to their value.

use super::{GroundCondition, Grounder};
use crate::ir::{self, Argument, Comparison, ObjectId, PredicateKind, Variable, VariableType};

/// Whether a ground condition can hold when deletes are ignored: every literal left is one that
/// can be true (positive literals were kept only for reachable facts; negative ones always can).
pub fn relaxed_true(condition: &GroundCondition) -> bool {
    match condition {
        GroundCondition::True | GroundCondition::Literal(..) => true,
        GroundCondition::False => false,
        GroundCondition::And(parts) => parts.iter().all(relaxed_true),
        GroundCondition::Or(parts) => parts.iter().any(relaxed_true),
    }
}

/// A conjunction, simplified.
fn and(parts: Vec<GroundCondition>) -> GroundCondition {
    let mut out = Vec::new();
    for part in parts {
        match part {
            GroundCondition::True => {}
            GroundCondition::False => return GroundCondition::False,
            GroundCondition::And(inner) => out.extend(inner),
            other => out.push(other),
        }
    }
    match out.len() {
        0 => GroundCondition::True,
        1 => out.pop().unwrap_or(GroundCondition::True),
        _ => GroundCondition::And(out),
    }
}

/// A disjunction, simplified.
fn or(parts: Vec<GroundCondition>) -> GroundCondition {
    let mut out = Vec::new();
    for part in parts {
        match part {
            GroundCondition::False => {}
            GroundCondition::True => return GroundCondition::True,
            GroundCondition::Or(inner) => out.extend(inner),
            other => out.push(other),
        }
    }
    match out.len() {
        0 => GroundCondition::False,
        1 => out.pop().unwrap_or(GroundCondition::False),
        _ => GroundCondition::Or(out),
    }
}

fn constant(value: bool) -> GroundCondition {
    if value {
        GroundCondition::True
    } else {
        GroundCondition::False
    }
}

impl Grounder<'_> {
    /// Grounds `condition` under `binding`, as it is (`positive`) or negated. With `register`,
    /// the facts left in the result get ids; without, literals carry a placeholder id (the
    /// fixpoint only asks whether the result can hold).
    pub fn ground(
        &mut self,
        variables: &[Variable],
        condition: &ir::Condition,
        binding: &[Option<ObjectId>],
        positive: bool,
        register: bool,
    ) -> GroundCondition {
        use ir::Condition as C;
        let combine = |parts: Vec<GroundCondition>, conjunction: bool| {
            if conjunction {
                and(parts)
            } else {
                or(parts)
            }
        };
        match condition {
            C::True => constant(positive),
            C::And(parts) | C::Or(parts) => {
                let conjunction = matches!(condition, C::And(_)) == positive;
                let grounded =
                    parts.iter().map(|p| self.ground(variables, p, binding, positive, register)).collect();
                combine(grounded, conjunction)
            }
            C::Not(inner) => self.ground(variables, inner, binding, !positive, register),
            C::Imply(antecedent, consequent) => {
                // a → b is ¬a ∨ b; negated, a ∧ ¬b.
                let a = self.ground(variables, antecedent, binding, !positive, register);
                let b = self.ground(variables, consequent, binding, positive, register);
                combine(vec![a, b], !positive)
            }
            C::Exists(slots, body) | C::Forall(slots, body) => {
                let conjunction = matches!(condition, C::Forall(..)) == positive;
                let mut parts = Vec::new();
                for inner in self.forall_bindings(variables, slots, binding) {
                    let part = self.ground(variables, body, &inner, positive, register);
                    // Short-circuit: one false conjunct or one true disjunct decides.
                    let decided = if conjunction {
                        part == GroundCondition::False
                    } else {
                        part == GroundCondition::True
                    };
                    parts.push(part);
                    if decided {
                        break;
                    }
                }
                combine(parts, conjunction)
            }
            C::Atom(atom) => self.ground_atom(atom, binding, positive, register),
            // Only task goals test class membership, and tasks are expanded before grounding.
            C::MemberOf(..) => GroundCondition::True,
            C::Equal(a, b) => {
                let object = |x: &Argument| match x {
                    Argument::Object(o) => Some(*o),
                    Argument::Variable(slot) => binding.get(*slot as usize).copied().flatten(),
                };
                match (object(a), object(b)) {
                    (Some(x), Some(y)) => constant((x == y) == positive),
                    _ => GroundCondition::True,
                }
            }
            C::Compare(operator, left, right) => {
                match (self.evaluate(left, binding), self.evaluate(right, binding)) {
                    (Some(l), Some(r)) => {
                        let holds = match operator {
                            Comparison::Equal => l == r,
                            Comparison::Less => l < r,
                            Comparison::LessEqual => l <= r,
                            Comparison::Greater => l > r,
                            Comparison::GreaterEqual => l >= r,
                        };
                        constant(holds == positive)
                    }
                    // Comparisons over changing or continuous values are decided during search or
                    // refinement; grounding stays optimistic.
                    _ => GroundCondition::True,
                }
            }
        }
    }

    fn ground_atom(
        &mut self,
        atom: &ir::Atom,
        binding: &[Option<ObjectId>],
        positive: bool,
        register: bool,
    ) -> GroundCondition {
        let fact = self.fact_of(atom, binding);
        let predicate = atom.predicate.0 as usize;
        if self.is_static[predicate] {
            return constant(self.init.contains(&fact) == positive);
        }
        let kind = self.domain.predicates[predicate].kind;
        // Tests start false and become facts only when refinement fails, so they are always
        // kept; other facts that are never reachable are decided now.
        if kind != PredicateKind::Test && !self.reachable.contains(&fact) {
            return constant(!positive);
        }
        let id = if register { self.register(fact) } else { super::FactId(u32::MAX) };
        GroundCondition::Literal(id, positive)
    }

    /// Every extension of `binding` to the slots `slots`, over the objects of their types.
    pub fn forall_bindings(
        &self,
        variables: &[Variable],
        slots: &[u32],
        binding: &[Option<ObjectId>],
    ) -> Vec<Vec<Option<ObjectId>>> {
        let mut out = vec![binding.to_vec()];
        for slot in slots {
            let candidates = match variables.get(*slot as usize).map(|v| &v.type_) {
                Some(VariableType::Objects(set)) => self.objects_in(set),
                _ => Vec::new(),
            };
            let mut next = Vec::with_capacity(out.len() * candidates.len());
            for partial in &out {
                for object in &candidates {
                    let mut extended = partial.clone();
                    if let Some(cell) = extended.get_mut(*slot as usize) {
                        *cell = Some(*object);
                    }
                    next.push(extended);
                }
            }
            out = next;
        }
        out
    }

    /// The objects within a type set, in id order.
    pub fn objects_in(&self, set: &ir::TypeSet) -> Vec<ObjectId> {
        let mut objects: Vec<ObjectId> =
            set.0.iter().flat_map(|t| self.members.get(t.0 as usize).cloned().unwrap_or_default()).collect();
        objects.sort();
        objects.dedup();
        objects
    }
}
