//! The order Fast Downward's translator gives a task's finite-domain variables and their
//! values (its `variable_order.py`): the causal graph's strongly connected components in
//! topological order, each component ordered by a greedy pass that drops the lightest arcs
//! (goal variables last), then only the variables the goal depends on. Values follow their
//! atoms' order (predicate name, then object names). The order decides nothing about which
//! plans exist; it decides which of equally good choices a search meets first, and on sokoban
//! and parking the relaxed exploration's ties broken in this order are what make h_FF's relaxed
//! plans Fast Downward's (see `book/src/bench/classical.md`).

use std::collections::{BTreeMap, VecDeque};

use super::groups::FiniteDomain;
use super::relevance::{changed_variables, facts_of};
use crate::ground::{FactId, GroundCondition, GroundTask};
use crate::ir;

/// An arc added to the weight of an arc into a goal variable inside a component, so that goal
/// variables come last in it (as the translator's `MaxDAG` puts them).
const GOAL_BONUS: i64 = 100_000;

/// The rank of each fact's value in Fast Downward's order (variables in causal-graph order,
/// values in atom order, a variable's extra value for "none of those" after its facts), or
/// `u32::MAX` for a fact of a variable the translator would drop (constant, or irrelevant to
/// the goal).
pub fn fact_ranks(
    domain: &ir::Domain,
    problem: &ir::Problem,
    task: &GroundTask,
    fdr: &FiniteDomain,
) -> Vec<u32> {
    let name = |fact: &FactId| {
        let fact = &task.facts[fact.0 as usize];
        let predicate = domain.predicates[fact.predicate.0 as usize].name.as_str();
        let objects: Vec<&str> =
            fact.arguments.iter().map(|o| problem.objects[o.0 as usize].name.as_str()).collect();
        (predicate, objects)
    };
    // The translator numbers its variables in the order of their atoms, each variable's sorted.
    let values: Vec<Vec<FactId>> = fdr
        .variables
        .iter()
        .map(|variable| {
            let mut values = variable.facts.clone();
            values.sort_by_cached_key(&name);
            values
        })
        .collect();
    let mut initial: Vec<usize> = (0..fdr.variables.len()).collect();
    initial.sort_by_cached_key(|v| values[*v].iter().map(&name).collect::<Vec<_>>());
    let mut ranks = vec![u32::MAX; task.facts.len()];
    let mut next = 0u32;
    for variable in variable_order(task, fdr, &initial) {
        let variable = variable as usize;
        for &fact in &values[variable] {
            ranks[fact.0 as usize] = next;
            next += 1;
        }
        next += u32::from(fdr.variables[variable].none_of_those);
    }
    ranks
}

/// The variables the goal depends on, in Fast Downward's order, from the translator's first
/// numbering of them, `initial` (a permutation of the variables: Tarjan's search starts from
/// each in this order, and ties in a component fall to the earlier).
pub fn variable_order(task: &GroundTask, fdr: &FiniteDomain, initial: &[usize]) -> Vec<u32> {
    let count = fdr.variables.len();
    let mut position = vec![0; count];
    for (at, variable) in initial.iter().enumerate() {
        position[*variable] = at;
    }
    // The graph is over positions in `initial`, as the translator's is over its numbers.
    let at = |variable: usize| position[variable];
    let changed = changed_variables(task, &fdr.value_of, count);
    let graph = causal_graph(task, fdr, &|v| changed[v], &at);
    let mut goal = vec![false; count];
    for variable in goal_variables(task, fdr) {
        goal[at(variable)] = true;
    }
    let mut order = Vec::with_capacity(count);
    for component in components(&graph) {
        if component.len() == 1 {
            order.push(component[0]);
        } else {
            order.extend(acyclic_order(&graph, &component, &goal));
        }
    }
    let order = order.into_iter().map(|p| initial[p]);
    order.filter(|v| fdr.relevant[*v]).map(|v| v as u32).collect()
}

/// The weighted causal graph over the variables some effect changes: for each effect, arcs from
/// the operator's precondition variables (one per precondition variable left alone, one per
/// effect on a precondition variable, as the translator counts its prevail and pre-post
/// conditions) and the effect's condition variables to the variable it changes; for each axiom,
/// from its body's variables to its head's.
/// Nodes are variables as `at` numbers them; only variables `changed` says some effect changes
/// take part (the translator has dropped the others by then).
fn causal_graph(
    task: &GroundTask,
    fdr: &FiniteDomain,
    changed: &dyn Fn(usize) -> bool,
    at: &dyn Fn(usize) -> usize,
) -> Vec<BTreeMap<usize, i64>> {
    let variable = |fact: FactId| fdr.value_of[fact.0 as usize].0 as usize;
    let mut graph = vec![BTreeMap::new(); fdr.variables.len()];
    let mut add = |source: usize, target: usize| {
        if source != target && changed(source) && changed(target) {
            *graph[at(source)].entry(at(target)).or_insert(0) += 1;
        }
    };
    for operator in &task.operators {
        let mut before = Vec::new();
        facts_of(&operator.precondition, &mut before);
        let mut preconditions: Vec<usize> = before.into_iter().map(variable).collect();
        preconditions.sort_unstable();
        preconditions.dedup();
        // One pre-post condition per changed variable and effect condition, as the translator
        // merges a variable's add and delete.
        let mut effects: Vec<(usize, &GroundCondition)> = Vec::new();
        for effect in &operator.effects {
            let entry = (variable(effect.fact), &effect.condition);
            if !effects.contains(&entry) {
                effects.push(entry);
            }
        }
        let changes = |v: &usize| effects.iter().any(|(target, _)| target == v);
        let mut sources: Vec<usize> = preconditions.iter().copied().filter(|v| !changes(v)).collect();
        sources.extend(
            effects.iter().map(|(target, _)| *target).filter(|t| preconditions.binary_search(t).is_ok()),
        );
        for (target, condition) in &effects {
            let mut condition_facts = Vec::new();
            facts_of(condition, &mut condition_facts);
            for source in sources.iter().copied().chain(condition_facts.into_iter().map(variable)) {
                add(source, *target);
            }
        }
    }
    for axiom in &task.axioms {
        let mut body = Vec::new();
        facts_of(&axiom.body, &mut body);
        let mut sources: Vec<usize> = body.into_iter().map(variable).collect();
        sources.sort_unstable();
        sources.dedup();
        for source in sources {
            add(source, variable(axiom.head));
        }
    }
    graph
}

/// The variables of the goal's facts.
fn goal_variables(task: &GroundTask, fdr: &FiniteDomain) -> Vec<usize> {
    let mut facts = Vec::new();
    facts_of(&task.goal, &mut facts);
    facts.into_iter().map(|fact| fdr.value_of[fact.0 as usize].0 as usize).collect()
}

/// The strongly connected components in topological order (Tarjan's algorithm from each
/// variable in turn, successors in increasing order, each component in the order its variables
/// were put on the stack), as the translator's `sccs.py` finds them.
fn components(graph: &[BTreeMap<usize, i64>]) -> Vec<Vec<usize>> {
    let count = graph.len();
    let mut index = vec![usize::MAX; count];
    let mut lowlink = vec![0; count];
    let mut on_stack = vec![false; count];
    let mut stack = Vec::new();
    let mut found = Vec::new();
    let mut next = 0;
    let successors: Vec<Vec<usize>> = graph.iter().map(|arcs| arcs.keys().copied().collect()).collect();
    for root in 0..count {
        if index[root] != usize::MAX {
            continue;
        }
        // (vertex, next successor to look at)
        let mut frames = vec![(root, 0usize)];
        index[root] = next;
        lowlink[root] = next;
        next += 1;
        stack.push(root);
        on_stack[root] = true;
        while let Some(&mut (vertex, ref mut position)) = frames.last_mut() {
            if let Some(&successor) = successors[vertex].get(*position) {
                *position += 1;
                if index[successor] == usize::MAX {
                    index[successor] = next;
                    lowlink[successor] = next;
                    next += 1;
                    stack.push(successor);
                    on_stack[successor] = true;
                    frames.push((successor, 0));
                } else if on_stack[successor] {
                    lowlink[vertex] = lowlink[vertex].min(index[successor]);
                }
                continue;
            }
            frames.pop();
            if let Some(&(parent, _)) = frames.last() {
                lowlink[parent] = lowlink[parent].min(lowlink[vertex]);
            }
            if lowlink[vertex] == index[vertex] {
                let start = stack.iter().rposition(|v| *v == vertex).unwrap_or(0);
                let component: Vec<usize> = stack.drain(start..).collect();
                for v in &component {
                    on_stack[*v] = false;
                }
                found.push(component);
            }
        }
    }
    found.reverse();
    found
}

/// A component's variables in the translator's `MaxDAG` order: repeatedly the variable with the
/// least weight of arcs coming in from variables not yet placed (ties to the one queued first
/// at that weight, queued in the component's order), arcs into goal variables counting
/// [`GOAL_BONUS`] more and never losing it.
fn acyclic_order(graph: &[BTreeMap<usize, i64>], component: &[usize], goal: &[bool]) -> Vec<usize> {
    let inside = |v: &usize| component.contains(v);
    // Each variable's arcs within the component; an arc into a goal variable is listed twice,
    // once with the bonus, which is never taken off again.
    let arcs = |v: usize| {
        graph[v].iter().filter(move |(t, _)| inside(t)).flat_map(move |(&t, &w)| {
            let bonus = goal[t].then_some((t, GOAL_BONUS + w));
            bonus.into_iter().chain(std::iter::once((t, w)))
        })
    };
    let mut incoming: BTreeMap<usize, i64> = component.iter().map(|v| (*v, 0)).collect();
    for &v in component {
        for (target, weight) in arcs(v) {
            *incoming.entry(target).or_insert(0) += weight;
        }
    }
    let mut queued: BTreeMap<i64, VecDeque<usize>> = BTreeMap::new();
    for v in component {
        queued.entry(incoming[v]).or_default().push_back(*v);
    }
    let mut done = vec![false; graph.len()];
    let mut order = Vec::with_capacity(component.len());
    while let Some(mut lightest) = queued.first_entry() {
        let weight = *lightest.key();
        let entries = lightest.get_mut();
        // Entries left behind when a variable's weight dropped are skipped; the last one is
        // taken even so, as the translator's loop takes it.
        let mut chosen = None;
        while let Some(v) = entries.pop_front() {
            chosen = Some(v);
            if !done[v] && weight <= incoming[&v] {
                break;
            }
        }
        if entries.is_empty() {
            lightest.remove();
        }
        let Some(v) = chosen.filter(|v| !done[*v]) else { continue };
        done[v] = true;
        order.push(v);
        for (target, weight) in arcs(v) {
            let weight = weight % GOAL_BONUS;
            if done[target] || weight == 0 {
                continue;
            }
            let lowered = incoming[&target] - weight;
            incoming.insert(target, lowered);
            queued.entry(lowered).or_default().push_back(target);
        }
    }
    order
}
