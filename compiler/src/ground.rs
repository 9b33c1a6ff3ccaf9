//! Grounding: from a domain and a problem in the IR to the ground task, by relaxed
//! reachability as Fast Downward's translator does. Facts reachable when deletes are ignored are
//! found by a fixpoint; then every action is instantiated only where its precondition can hold,
//! quantifiers expanded over the finite objects, static facts and static functions folded away,
//! negative preconditions kept. Continuous parameters are not grounded: they stay typed slots
//! for refinement.

mod condition;
mod enumerate;
mod task;

pub use task::*;

use rustc_hash::{FxHashMap as HashMap, FxHashSet as HashSet};

use crate::ir::{self, Argument, Change, ObjectId, PredicateKind, TypeId, VariableType};

/// Grounds `problem` of `domain`.
pub fn ground(domain: &ir::Domain, problem: &ir::Problem) -> GroundTask {
    let mut grounder = Grounder::new(domain, problem);
    grounder.reach_fixpoint();
    grounder.instantiate()
}

/// The state of grounding one problem.
pub(crate) struct Grounder<'a> {
    pub domain: &'a ir::Domain,
    pub problem: &'a ir::Problem,
    /// For each type, the objects within it (its own and its descendants').
    pub members: Vec<Vec<ObjectId>>,
    /// Whether each predicate is static: a fluent no action changes.
    pub is_static: Vec<bool>,
    /// The initial atoms, for static look-ups.
    pub init: HashSet<Fact>,
    /// Initial atoms by predicate, for joins.
    pub init_by_predicate: Vec<Vec<Vec<ObjectId>>>,
    /// Facts reachable ignoring deletes.
    pub reachable: HashSet<Fact>,
    /// Reachable facts by predicate, for joins (a snapshot per round keeps rounds deterministic).
    pub reachable_by_predicate: Vec<Vec<Vec<ObjectId>>>,
    /// A clock that ticks with every newly reached fact.
    pub clock: u64,
    /// For each predicate, the tick of its latest reached fact.
    pub changed: Vec<u64>,
    /// Values of static functions.
    pub static_values: HashMap<(u32, Vec<ObjectId>), f64>,
    /// Registered facts (only in the final pass).
    pub fact_ids: HashMap<Fact, FactId>,
    /// The registered facts by id.
    pub facts: Vec<Fact>,
}

impl<'a> Grounder<'a> {
    fn new(domain: &'a ir::Domain, problem: &'a ir::Problem) -> Grounder<'a> {
        let members = type_members(domain, problem);
        let mut changed = vec![false; domain.predicates.len()];
        let mut assigned = vec![false; domain.functions.len()];
        for action in &domain.actions {
            for effect in &action.effects {
                match &effect.change {
                    Change::Add(atom) | Change::Delete(atom) => changed[atom.predicate.0 as usize] = true,
                    Change::Assign { function, .. } => assigned[function.0 as usize] = true,
                }
            }
        }
        // An observed predicate is set at the start of every task from geometry, so its facts
        // are never folded away as the problem's `:init` has them.
        let is_static = domain
            .predicates
            .iter()
            .zip(&changed)
            .enumerate()
            .map(|(i, (p, changed))| {
                p.kind == PredicateKind::Fluent && !changed && !domain.is_observed(ir::PredicateId(i as u32))
            })
            .collect();
        let mut init = HashSet::default();
        let mut init_by_predicate = vec![Vec::new(); domain.predicates.len()];
        let mut reachable = HashSet::default();
        let mut reachable_by_predicate = vec![Vec::new(); domain.predicates.len()];
        for atom in &problem.init {
            let fact = Fact { predicate: atom.predicate, arguments: atom.arguments.clone() };
            if init.insert(fact.clone()) {
                init_by_predicate[atom.predicate.0 as usize].push(atom.arguments.clone());
                reachable.insert(fact);
                reachable_by_predicate[atom.predicate.0 as usize].push(atom.arguments.clone());
            }
        }
        let static_values = problem
            .values
            .iter()
            .filter(|v| !assigned[v.function.0 as usize])
            .filter_map(|v| match v.value {
                ir::Value::Number(n) => Some(((v.function.0, v.arguments.clone()), n)),
                _ => None,
            })
            .collect();
        Grounder {
            domain,
            problem,
            members,
            is_static,
            init,
            init_by_predicate,
            reachable,
            reachable_by_predicate,
            clock: 1,
            changed: vec![1; domain.predicates.len()],
            static_values,
            fact_ids: HashMap::default(),
            facts: Vec::new(),
        }
    }

    /// Adds a fact to the reachable set, ticking the clock of its predicate if it is new.
    fn reach(&mut self, fact: Fact) {
        if self.reachable.contains(&fact) {
            return;
        }
        let predicate = fact.predicate.0 as usize;
        self.reachable_by_predicate[predicate].push(fact.arguments.clone());
        self.reachable.insert(fact);
        self.clock += 1;
        self.changed[predicate] = self.clock;
    }

    /// Grows the reachable facts until nothing new is reached.
    ///
    /// Facts join the reachable set as soon as they are found, and a schema is evaluated again
    /// only when a predicate it reads has gained a fact since its last evaluation: with nothing
    /// new to read, its bindings and conditions, and so its effects, are unchanged.
    fn reach_fixpoint(&mut self) {
        let domain = self.domain;
        let reads: Vec<Vec<usize>> = domain.actions.iter().map(read_predicates).collect();
        let axiom_reads: Vec<Vec<usize>> =
            domain.axioms.iter().map(|a| predicates_in(&a.body, Vec::new())).collect();
        // A schema is stale when a predicate it reads ticked after it was last evaluated.
        let mut action_seen = vec![0u64; domain.actions.len()];
        let mut axiom_seen = vec![0u64; domain.axioms.len()];
        let stale = |reads: &[usize], seen: u64, changed: &[u64]| {
            seen == 0 || reads.iter().any(|p| changed[*p] > seen)
        };
        loop {
            let mut evaluated = false;
            for (index, action) in domain.actions.iter().enumerate() {
                if !stale(&reads[index], action_seen[index], &self.changed) {
                    continue;
                }
                evaluated = true;
                action_seen[index] = self.clock;
                for binding in self.bindings(&action.variables, action.parameters, &action.precondition) {
                    let precondition =
                        self.ground(&action.variables, &action.precondition, &binding, true, false);
                    if !condition::relaxed_true(&precondition) {
                        continue;
                    }
                    for effect in &action.effects {
                        let Change::Add(atom) = &effect.change else { continue };
                        for inner in self.forall_bindings(&action.variables, &effect.forall, &binding) {
                            let c = self.ground(&action.variables, &effect.condition, &inner, true, false);
                            if condition::relaxed_true(&c) {
                                let fact = self.fact_of(atom, &inner);
                                self.reach(fact);
                            }
                        }
                    }
                }
            }
            for (index, axiom) in domain.axioms.iter().enumerate() {
                if !stale(&axiom_reads[index], axiom_seen[index], &self.changed) {
                    continue;
                }
                evaluated = true;
                axiom_seen[index] = self.clock;
                for binding in self.bindings(&axiom.variables, axiom.parameters, &axiom.body) {
                    let body = self.ground(&axiom.variables, &axiom.body, &binding, true, false);
                    if condition::relaxed_true(&body) {
                        let fact = self.fact_of(&head_atom(axiom), &binding);
                        self.reach(fact);
                    }
                }
            }
            if !evaluated {
                return;
            }
        }
    }

    /// The fact an atom denotes under a binding.
    pub fn fact_of(&self, atom: &ir::Atom, binding: &[Option<ObjectId>]) -> Fact {
        let arguments = atom
            .arguments
            .iter()
            .map(|a| match a {
                Argument::Object(o) => *o,
                Argument::Variable(slot) => {
                    binding.get(*slot as usize).copied().flatten().unwrap_or(ObjectId(0))
                }
            })
            .collect();
        Fact { predicate: atom.predicate, arguments }
    }

    /// The id of a fact, registering it on first sight.
    pub fn register(&mut self, fact: Fact) -> FactId {
        if let Some(id) = self.fact_ids.get(&fact) {
            return *id;
        }
        let id = FactId(self.facts.len() as u32);
        self.facts.push(fact.clone());
        self.fact_ids.insert(fact, id);
        id
    }

    /// Builds the ground task once the reachable facts are known.
    fn instantiate(mut self) -> GroundTask {
        let mut initial = Vec::new();
        for atom in &self.problem.init {
            if !self.is_static[atom.predicate.0 as usize] {
                let id = self.register(Fact { predicate: atom.predicate, arguments: atom.arguments.clone() });
                initial.push(id);
            }
        }
        initial.sort();
        initial.dedup();
        let domain = self.domain;
        let uses_costs = domain.actions.iter().any(|a| a.cost.is_some());
        let mut operators = Vec::new();
        for (index, action) in domain.actions.iter().enumerate() {
            for binding in self.bindings(&action.variables, action.parameters, &action.precondition) {
                if let Some(operator) = self.operator(index as u32, action, &binding, uses_costs) {
                    operators.push(operator);
                }
            }
        }
        let mut axioms = Vec::new();
        for axiom in &domain.axioms {
            for binding in self.bindings(&axiom.variables, axiom.parameters, &axiom.body) {
                let body = self.ground(&axiom.variables, &axiom.body, &binding, true, true);
                if body == GroundCondition::False {
                    continue;
                }
                let fact = self.fact_of(&head_atom(axiom), &binding);
                let head = self.register(fact);
                axioms.push(GroundAxiom { head, body });
            }
        }
        let problem = self.problem;
        let goal_binding = vec![None; problem.goal_variables.len()];
        let goal = self.ground(&problem.goal_variables, &problem.goal, &goal_binding, true, true);
        let goal_relaxed_reachable = condition::relaxed_true(&goal);
        let mut task = GroundTask {
            facts: self.facts,
            initial,
            operators,
            axioms,
            goal,
            goal_relaxed_reachable,
            finite_domain: crate::fdr::FiniteDomain::default(),
        };
        task.finite_domain = crate::fdr::finite_domain(domain, &task);
        task.finite_domain.ranks = crate::fdr::fact_ranks(domain, problem, &task, &task.finite_domain);
        task
    }

    /// Instantiates one action under a binding, or `None` if its precondition cannot hold.
    fn operator(
        &mut self,
        index: u32,
        action: &ir::Action,
        binding: &[Option<ObjectId>],
        uses_costs: bool,
    ) -> Option<Operator> {
        let precondition = self.ground(&action.variables, &action.precondition, binding, true, true);
        if precondition == GroundCondition::False {
            return None;
        }
        let mut effects = Vec::new();
        for effect in &action.effects {
            let atom = match &effect.change {
                Change::Add(atom) | Change::Delete(atom) => atom,
                Change::Assign { .. } => continue,
            };
            let value = matches!(effect.change, Change::Add(_));
            for inner in self.forall_bindings(&action.variables, &effect.forall, binding) {
                let fact = self.fact_of(atom, &inner);
                // Deleting a fact that is never true changes nothing.
                if !value && !self.reachable.contains(&fact) && !self.is_test(atom) {
                    continue;
                }
                let condition = self.ground(&action.variables, &effect.condition, &inner, true, true);
                if condition == GroundCondition::False {
                    continue;
                }
                let fact = self.register(fact);
                effects.push(GroundEffect { condition, fact, value });
            }
        }
        let mut arguments = Vec::new();
        let mut continuous = Vec::new();
        for slot in 0..action.parameters {
            match &action.variables[slot as usize].type_ {
                VariableType::Objects(_) => arguments.push(binding[slot as usize].unwrap_or(ObjectId(0))),
                VariableType::Value(value) => continuous.push((slot, value.clone())),
            }
        }
        let mut name = action.name.clone();
        for argument in &arguments {
            name.push(' ');
            name.push_str(&self.problem.objects[argument.0 as usize].name);
        }
        let (cost, deferred_cost) = match &action.cost {
            None => (if uses_costs { 0.0 } else { 1.0 }, None),
            Some(expression) => match self.evaluate(expression, binding) {
                Some(value) => (value, None),
                None => (0.0, Some(substitute(expression, binding))),
            },
        };
        Some(Operator {
            action: index,
            name,
            arguments,
            continuous,
            precondition,
            effects,
            cost,
            deferred_cost,
        })
    }

    /// Whether an atom's predicate is a geometric test.
    pub fn is_test(&self, atom: &ir::Atom) -> bool {
        self.domain.predicates[atom.predicate.0 as usize].kind == PredicateKind::Test
    }

    /// The value of a numeric expression once static functions are known, if it has one.
    pub fn evaluate(&self, expression: &ir::Expression, binding: &[Option<ObjectId>]) -> Option<f64> {
        use ir::Expression as E;
        let all = |parts: &[E]| parts.iter().map(|p| self.evaluate(p, binding)).collect::<Option<Vec<f64>>>();
        match expression {
            E::Number(n) => Some(*n),
            E::Function(id, arguments) => {
                let objects = arguments
                    .iter()
                    .map(|a| match a {
                        Argument::Object(o) => Some(*o),
                        Argument::Variable(slot) => binding.get(*slot as usize).copied().flatten(),
                    })
                    .collect::<Option<Vec<ObjectId>>>()?;
                self.static_values.get(&(id.0, objects)).copied()
            }
            E::Add(parts) => Some(all(parts)?.iter().sum()),
            E::Multiply(parts) => Some(all(parts)?.iter().product()),
            E::Subtract(parts) => {
                let values = all(parts)?;
                match values.as_slice() {
                    [only] => Some(-only),
                    [first, rest @ ..] => Some(rest.iter().fold(*first, |a, b| a - b)),
                    [] => None,
                }
            }
            // IEEE division: `(/ 1 0)` is infinite, which `plan` and `run` then refuse as a cost,
            // rather than taking it for a cost refinement computes.
            E::Divide(parts) => {
                let values = all(parts)?;
                match values.as_slice() {
                    [a, b] => Some(a / b),
                    _ => None,
                }
            }
            E::Argument(_) | E::Call(..) => None,
        }
    }
}

/// The predicates an action's precondition and effect conditions read.
fn read_predicates(action: &ir::Action) -> Vec<usize> {
    let mut out = predicates_in(&action.precondition, Vec::new());
    for effect in &action.effects {
        out = predicates_in(&effect.condition, out);
    }
    out.sort_unstable();
    out.dedup();
    out
}

/// The predicates of the atoms in a condition, appended to `out`.
fn predicates_in(condition: &ir::Condition, mut out: Vec<usize>) -> Vec<usize> {
    use ir::Condition as C;
    match condition {
        C::And(parts) | C::Or(parts) => {
            for part in parts {
                out = predicates_in(part, out);
            }
        }
        C::Not(inner) | C::Exists(_, inner) | C::Forall(_, inner) => out = predicates_in(inner, out),
        C::Imply(a, b) => out = predicates_in(b, predicates_in(a, out)),
        C::Atom(atom) => out.push(atom.predicate.0 as usize),
        C::True | C::Equal(..) | C::Compare(..) | C::MemberOf(..) => {}
    }
    out
}

/// The head of an axiom as an atom over its first slots.
fn head_atom(axiom: &ir::Axiom) -> ir::Atom {
    ir::Atom {
        predicate: axiom.predicate,
        arguments: (0..axiom.parameters).map(Argument::Variable).collect(),
    }
}

/// An expression with the bound variables replaced by their objects.
fn substitute(expression: &ir::Expression, binding: &[Option<ObjectId>]) -> ir::Expression {
    use ir::Expression as E;
    let argument = |a: &Argument| match a {
        Argument::Variable(slot) => match binding.get(*slot as usize).copied().flatten() {
            Some(object) => Argument::Object(object),
            None => *a,
        },
        Argument::Object(_) => *a,
    };
    let all = |parts: &[E]| parts.iter().map(|p| substitute(p, binding)).collect();
    match expression {
        E::Number(n) => E::Number(*n),
        E::Function(id, arguments) => E::Function(*id, arguments.iter().map(argument).collect()),
        E::Argument(a) => E::Argument(argument(a)),
        E::Add(parts) => E::Add(all(parts)),
        E::Subtract(parts) => E::Subtract(all(parts)),
        E::Multiply(parts) => E::Multiply(all(parts)),
        E::Divide(parts) => E::Divide(all(parts)),
        E::Call(name, parts) => E::Call(name.clone(), all(parts)),
    }
}

/// For each type, the objects within it, in id order.
fn type_members(domain: &ir::Domain, problem: &ir::Problem) -> Vec<Vec<ObjectId>> {
    let n = domain.types.len();
    let is_subtype = |mut pending: Vec<TypeId>, ancestor: TypeId| {
        let mut seen = vec![false; n];
        while let Some(t) = pending.pop() {
            if t == ancestor {
                return true;
            }
            if let Some(slot) = seen.get_mut(t.0 as usize) {
                if !std::mem::replace(slot, true) {
                    pending.extend(domain.types[t.0 as usize].parents.iter().copied());
                }
            }
        }
        false
    };
    (0..n)
        .map(|t| {
            problem
                .objects
                .iter()
                .enumerate()
                .filter(|(_, o)| t == 0 || is_subtype(vec![o.type_], TypeId(t as u32)))
                .map(|(i, _)| ObjectId(i as u32))
                .collect()
        })
        .collect()
}
