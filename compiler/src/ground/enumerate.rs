//! Enumerating the bindings of a schema's parameters worth grounding: a join of its positive
//! top-level precondition atoms against the initial facts (static atoms) and the reachable
//! facts (the rest); parameters no such atom binds range over the objects of their type.

use super::Grounder;
use crate::ir::{self, Argument, ObjectId, PredicateKind, Variable, VariableType};

impl Grounder<'_> {
    /// The bindings of slots `0..parameters` of `variables` that `condition`'s positive
    /// top-level atoms allow; each binding has a cell per variable (quantified ones unbound,
    /// continuous parameters unbound).
    pub fn bindings(
        &self,
        variables: &[Variable],
        parameters: u32,
        condition: &ir::Condition,
    ) -> Vec<Vec<Option<ObjectId>>> {
        let mut atoms = Vec::new();
        top_level_atoms(condition, &mut atoms);
        atoms.retain(|a| self.domain.predicates[a.predicate.0 as usize].kind != PredicateKind::Test);
        // Static atoms first: they are the most selective, and their facts never change.
        atoms.sort_by_key(|a| !self.is_static[a.predicate.0 as usize]);
        let allowed: Vec<Option<Vec<bool>>> = (0..parameters as usize)
            .map(|slot| match &variables[slot].type_ {
                VariableType::Objects(set) => {
                    let mut mask = vec![false; self.problem.objects.len()];
                    for object in self.objects_in(set) {
                        mask[object.0 as usize] = true;
                    }
                    Some(mask)
                }
                VariableType::Value(_) => None,
            })
            .collect();
        let mut out = Vec::new();
        let mut binding = vec![None; variables.len()];
        self.join(&atoms, 0, parameters, &allowed, &mut binding, &mut out);
        out
    }

    fn join(
        &self,
        atoms: &[&ir::Atom],
        index: usize,
        parameters: u32,
        allowed: &[Option<Vec<bool>>],
        binding: &mut Vec<Option<ObjectId>>,
        out: &mut Vec<Vec<Option<ObjectId>>>,
    ) {
        let Some(atom) = atoms.get(index) else {
            self.complete(0, parameters, allowed, binding, out);
            return;
        };
        let predicate = atom.predicate.0 as usize;
        let tuples = if self.is_static[predicate] {
            &self.init_by_predicate[predicate]
        } else {
            &self.reachable_by_predicate[predicate]
        };
        let mut newly_bound = Vec::with_capacity(atom.arguments.len());
        for tuple in tuples {
            newly_bound.clear();
            let mut matches = tuple.len() == atom.arguments.len();
            for (argument, object) in atom.arguments.iter().zip(tuple) {
                if !matches {
                    break;
                }
                match argument {
                    Argument::Object(o) => matches = o == object,
                    Argument::Variable(slot) if *slot < parameters => {
                        let cell = &mut binding[*slot as usize];
                        match cell {
                            Some(bound) => matches = bound == object,
                            None => {
                                let ok = allowed[*slot as usize].as_ref().is_some_and(|mask| {
                                    mask.get(object.0 as usize).copied().unwrap_or(false)
                                });
                                if ok {
                                    *cell = Some(*object);
                                    newly_bound.push(*slot);
                                } else {
                                    matches = false;
                                }
                            }
                        }
                    }
                    Argument::Variable(_) => {}
                }
            }
            if matches {
                self.join(atoms, index + 1, parameters, allowed, binding, out);
            }
            for slot in &newly_bound {
                binding[*slot as usize] = None;
            }
        }
    }

    /// Binds the parameters no atom bound to every allowed object, in slot order.
    fn complete(
        &self,
        slot: u32,
        parameters: u32,
        allowed: &[Option<Vec<bool>>],
        binding: &mut Vec<Option<ObjectId>>,
        out: &mut Vec<Vec<Option<ObjectId>>>,
    ) {
        if slot == parameters {
            out.push(binding.clone());
            return;
        }
        let index = slot as usize;
        match (&binding[index], &allowed[index]) {
            (Some(_), _) | (None, None) => self.complete(slot + 1, parameters, allowed, binding, out),
            (None, Some(mask)) => {
                for (object, ok) in mask.iter().enumerate() {
                    if *ok {
                        binding[index] = Some(ObjectId(object as u32));
                        self.complete(slot + 1, parameters, allowed, binding, out);
                    }
                }
                binding[index] = None;
            }
        }
    }
}

/// The atoms that must hold in every way the condition can hold: those reached from the top
/// through conjunctions only.
fn top_level_atoms<'c>(condition: &'c ir::Condition, out: &mut Vec<&'c ir::Atom>) {
    match condition {
        ir::Condition::And(parts) => {
            for part in parts {
                top_level_atoms(part, out);
            }
        }
        ir::Condition::Atom(atom) => out.push(atom),
        _ => {}
    }
}
