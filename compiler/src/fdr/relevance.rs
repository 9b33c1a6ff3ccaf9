//! Which variables matter to the goal: the ancestors of the goal's variables in the causal
//! graph (arcs from an operator's precondition and effect-condition variables to each variable
//! it changes; from an axiom's body to its head), leaving out variables no operator changes, as
//! Fast Downward's translator keeps only these. A variable outside them can be dropped without
//! changing which plans reach the goal.

use crate::ground::{FactId, GroundCondition, GroundTask};

/// For each of `variables` variables, whether the goal depends on it; `value_of` maps each
/// fact to its variable.
pub fn relevant_variables(task: &GroundTask, value_of: &[(u32, u32)], variables: usize) -> Vec<bool> {
    let variable = |fact: FactId| value_of[fact.0 as usize].0 as usize;
    let mut parents: Vec<Vec<usize>> = vec![Vec::new(); variables];
    for operator in &task.operators {
        let mut before = Vec::new();
        facts_of(&operator.precondition, &mut before);
        for effect in &operator.effects {
            let target = variable(effect.fact);
            let mut condition = Vec::new();
            facts_of(&effect.condition, &mut condition);
            let sources = before.iter().chain(&condition).map(|f| variable(*f));
            parents[target].extend(sources.filter(|s| *s != target));
        }
    }
    for axiom in &task.axioms {
        let mut body = Vec::new();
        facts_of(&axiom.body, &mut body);
        let head = variable(axiom.head);
        parents[head].extend(body.into_iter().map(variable).filter(|s| *s != head));
    }
    for list in &mut parents {
        list.sort_unstable();
        list.dedup();
    }
    let changes = changed_variables(task, value_of, variables);
    let mut relevant = vec![false; variables];
    let mut goal = Vec::new();
    facts_of(&task.goal, &mut goal);
    let mut pending: Vec<usize> = goal.into_iter().map(variable).collect();
    while let Some(next) = pending.pop() {
        if changes[next] && !std::mem::replace(&mut relevant[next], true) {
            pending.extend(parents[next].iter().copied().filter(|p| !relevant[*p]));
        }
    }
    relevant
}

/// For each variable, whether some effect changes it: a variable whose facts no effect changes
/// from their initial values is a constant, which Fast Downward's translator drops.
pub(super) fn changed_variables(task: &GroundTask, value_of: &[(u32, u32)], variables: usize) -> Vec<bool> {
    let variable = |fact: FactId| value_of[fact.0 as usize].0 as usize;
    let mut initially = vec![false; task.facts.len()];
    for fact in &task.initial {
        initially[fact.0 as usize] = true;
    }
    // A delete that an unconditional add of the same fact overrides changes nothing.
    let mut changes = vec![false; variables];
    for operator in &task.operators {
        let overridden = |fact: FactId| {
            operator.effects.iter().any(|e| e.fact == fact && e.value && e.condition == GroundCondition::True)
        };
        for effect in &operator.effects {
            let differs = effect.value != initially[effect.fact.0 as usize];
            if differs && (effect.value || !overridden(effect.fact)) {
                changes[variable(effect.fact)] = true;
            }
        }
    }
    for axiom in &task.axioms {
        changes[variable(axiom.head)] = true;
    }
    changes
}

/// Every fact a condition mentions, positively or negatively.
pub(super) fn facts_of(condition: &GroundCondition, out: &mut Vec<FactId>) {
    match condition {
        GroundCondition::True | GroundCondition::False => {}
        GroundCondition::Literal(fact, _) => out.push(*fact),
        GroundCondition::And(parts) | GroundCondition::Or(parts) => {
            parts.iter().for_each(|part| facts_of(part, out))
        }
    }
}
