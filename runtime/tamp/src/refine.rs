//! The refinement loop: skeletons from the classical planner, each step refined in the current
//! situation (samplers bind continuous parameters, the motion is planned, the cost computed);
//! a step that cannot be refined has its precondition's tests decided on the scene, the true
//! ones become facts, and the planner replans from the state the refined prefix reached.

use std::collections::hash_map::Entry;
use std::collections::HashMap;
use std::sync::Arc;
use std::time::{Duration, Instant};

use atamp_compiler::ground::{FactId, GroundCondition, GroundTask, Operator};
use atamp_compiler::ir::{Expression, PredicateKind};
use atamp_keys::derive_seed;
use atamp_search::{Limits, Outcome, PreparedSearch, SearchSpec, SearchTask, State};
use atamp_stdlib::{Motion, MotionKind, Settings, Value};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::action::{apply_continuous_effects, certified, operator_binding, sampler_binding};
use crate::deferred::{complete, DeferredMotion};
use crate::error::TampError;
use crate::interpret::{coordinates, Bound, Interpreter};
use crate::model::Model;
use crate::observe::observed_initial_state;
use crate::plan::{
    CarriedRecord, MotionRecord, MovedPart, NoPlan, NoPlanReason, SkeletonAttempt, Solve, Step, StepFailure,
    TampPlan,
};
use crate::state::Situation;
use crate::task::{ground_instance, TaskInstance};

/// The stream of a solve's seed its route variant is drawn from (apart from the solve's own
/// random stream, so the variant changes no other draw).
const ROUTE_VARIANT_STREAM: u64 = 0x0072_6f75_7465;
/// The stream of a solve's seed its arm paths are planned from, once the plan is refined.
const ARM_PATH_STREAM: u64 = 0x0061_726d;

/// How hard refinement tries.
#[derive(Clone, Debug)]
pub struct Options {
    /// The classical planner's search (a registry string).
    pub search: String,
    /// Skeletons per solve before giving up.
    pub max_skeletons: usize,
    /// Attempts per step: each draws every sampler afresh and plans the motion again.
    pub samples_per_step: usize,
    /// Times refinement steps back to before one step that drew samples (a base pose, a spot),
    /// to draw it again, when a later step fails and no test says why; 0 (the default): it
    /// refines again from the start at once. Off by default: on NAMO's evaluation, 4 made
    /// labelling 1.9 times as slow and left more tasks without a plan (facts learned after the
    /// step stepped back over can be stale where it is drawn again, and each step back spends a
    /// skeleton), for the same costs.
    pub step_backs: usize,
    /// Draws a sampler makes per attempt before it counts as exhausted.
    pub draws_per_sample: usize,
    /// Wall-clock limit of one solve. Results do not depend on it unless it runs out.
    pub time_limit: Duration,
    /// How many route variants solves draw from (each solve one, by its seed): where several
    /// sets of bodies, equally many, clear the way, solves of different variants may move
    /// different sets, so a decision's candidates differ in which bodies they move. 1: every
    /// solve names the shortest route's bodies.
    pub route_variants: usize,
    /// The builtins' settings: motion resolution, planner budget, attempts.
    pub settings: Settings,
}

impl Default for Options {
    fn default() -> Self {
        let mut settings = Settings::default();
        // A failing drive runs out its whole budget, but drives are memoised per world state, so
        // a decision pays it once: 1000 iterations find most narrow routes (300 moved blocks in
        // 45% of random NAMO tasks where 33% need it, 1000 in 39%). Only iterations, never
        // time, end a search, so results are the same on any machine.
        settings.planner.max_iterations = 1000;
        settings.planner.time_limit = Duration::from_secs(3600);
        settings.planner.shortcut_iterations = 30;
        settings.attempts = 16;
        Options {
            // The relaxation without negations: the committed evaluations of the cabinet and
            // the Fetch domain were planned with it, and the negations' relaxation enumerates
            // other skeletons there (on cabinet sequences it changes which plans a decision
            // finds), so moving to it waits for those evaluations to be rerun. So does moving to
            // Fast Downward's ties in the relaxation (`fd_ties`), for the same reason.
            search:
                "lazy_gbfs(ff(negations=false, fd_ties=false), preferred=ff(negations=false, fd_ties=false))"
                    .to_string(),
            max_skeletons: 12,
            samples_per_step: 4,
            step_backs: 0,
            draws_per_sample: 100,
            time_limit: Duration::from_secs(10),
            route_variants: 8,
            settings,
        }
    }
}

/// Solves tasks of one model; keeps each task's ground task, and its classical search's
/// heuristics, between solves.
pub struct Planner<'m> {
    model: &'m Model,
    interpreter: Interpreter<'m>,
    options: Options,
    search: SearchSpec,
    /// Each task's search, on its ground task (taken out while a solve of it runs).
    searches: HashMap<TaskInstance, PreparedSearch>,
}

/// What refining one step gave: the step, the situation after it, and its arm motion if the
/// path waits to be planned.
enum StepOutcome {
    Refined(Step, Box<Situation>, Option<Box<Motion>>),
    Failed(StepFailure, Vec<FactId>),
}

/// What the classical planner gave for a skeleton from a state.
enum Skeleton {
    /// A skeleton: ground operators in order (none when the state already satisfies the goal).
    Found(Vec<u32>),
    /// The planner proved that no skeleton exists from the state.
    Unsolvable,
    /// The time left ran out first.
    LimitReached,
}

/// Tests decided on the scene: the true ones as facts, and both kinds as text.
struct Decided {
    learned: Vec<FactId>,
    true_tests: Vec<String>,
    false_tests: Vec<String>,
}

impl<'m> Planner<'m> {
    /// A planner for `model`.
    pub fn new(model: &'m Model, options: Options) -> Result<Planner<'m>, TampError> {
        let search = atamp_search::parse_search(&options.search).map_err(|e| {
            TampError::model(
                format!("bad search `{}`: {}", options.search, e.message),
                "see `atamp plan --help-search`",
            )
        })?;
        Ok(Planner { model, interpreter: Interpreter::new(model), options, search, searches: HashMap::new() })
    }

    /// The model.
    pub fn model(&self) -> &'m Model {
        self.model
    }

    /// The options.
    pub fn options(&self) -> &Options {
        &self.options
    }

    /// The ground task of an instance, grounded once and shared by every solve.
    pub fn ground(&mut self, instance: &TaskInstance) -> Result<Arc<GroundTask>, TampError> {
        Ok(Arc::clone(self.prepared(instance)?.task()))
    }

    /// The search of an instance's task, made on first use.
    fn prepared(&mut self, instance: &TaskInstance) -> Result<&mut PreparedSearch, TampError> {
        match self.searches.entry(instance.clone()) {
            Entry::Occupied(entry) => Ok(entry.into_mut()),
            Entry::Vacant(entry) => Ok(entry.insert(new_search(self.model, &self.search, instance)?)),
        }
    }

    /// Solves `instance` from `start`; `seed` decides every random choice. Arm paths are planned
    /// once the rest of the plan is refined ([`Planner::candidate`], then
    /// [`crate::deferred::complete`]).
    pub fn solve(
        &mut self,
        start: &Situation,
        instance: &TaskInstance,
        seed: u64,
    ) -> Result<Solve, TampError> {
        let mut solved = self.candidate(start, instance, seed)?;
        if let Solve::Plan(plan) = &mut solved {
            if !complete(self, plan, derive_seed(seed, ARM_PATH_STREAM))? {
                return Ok(Solve::NoPlan(NoPlan::arm_paths(plan.task.clone())));
            }
        }
        Ok(solved)
    }

    /// A candidate plan for `instance` from `start`: refined in full but for its arm paths,
    /// whose grasps and approaches are checked and whose paths are left in
    /// [`TampPlan::deferred`] for [`crate::deferred::complete`] (a decision plans them only for
    /// the candidate it keeps).
    pub fn candidate(
        &mut self,
        start: &Situation,
        instance: &TaskInstance,
        seed: u64,
    ) -> Result<Solve, TampError> {
        // The search leaves the map while it runs (the solve borrows the planner) and comes back
        // for the next solve of the task.
        let mut search = match self.searches.remove(instance) {
            Some(search) => search,
            None => new_search(self.model, &self.search, instance)?,
        };
        let solved = self.solve_with(&mut search, start, instance, seed);
        self.searches.insert(instance.clone(), search);
        solved
    }

    /// [`Planner::solve`], with the task's search taken out of the planner.
    fn solve_with(
        &self,
        search: &mut PreparedSearch,
        start: &Situation,
        instance: &TaskInstance,
        seed: u64,
    ) -> Result<Solve, TampError> {
        let began = Instant::now();
        let ground = Arc::clone(search.task());
        let task_name = instance.describe(self.model);
        let search_task = SearchTask::new(&ground);
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut symbolic = observed_initial_state(self.model, &ground, &search_task, start)?;
        let route_variant =
            derive_seed(seed, ROUTE_VARIANT_STREAM) % self.options.route_variants.max(1) as u64;
        // The start, as this solve's candidate sees it: under its route variant.
        let from_start = || {
            let mut situation = start.clone();
            situation.scene.route_variant = route_variant;
            situation.scene.settings.defer_arm_paths = true;
            situation
        };
        let mut situation = from_start();
        let mut steps: Vec<Step> = Vec::new();
        let mut deferred: Vec<DeferredMotion> = Vec::new();
        let mut pending: Vec<String> = Vec::new();
        let mut retracted: Vec<String> = Vec::new();
        let mut asserted: Vec<String> = Vec::new();
        let mut skeletons: Vec<SkeletonAttempt> = Vec::new();
        let mut redecisions = 0;
        // The symbolic state and the facts pending and retracted before the first refined step:
        // where a failure that no new fact explains starts again.
        let mut restart: Option<(State, Vec<String>, Vec<String>)> = None;
        // Where refinement steps back to when a step fails unexplained: before each refined step
        // that drew samples, and the facts learned since then (kept across the step back).
        let mut checkpoints: Vec<Checkpoint> = Vec::new();
        let mut learned_log: Vec<FactId> = Vec::new();
        let mut backtracks: HashMap<usize, usize> = HashMap::new();
        let no_plan = |reason, skeletons, asserted| {
            Ok(Solve::NoPlan(NoPlan { task: task_name.clone(), reason, skeletons, asserted }))
        };
        while skeletons.len() < self.options.max_skeletons {
            let remaining = self.options.time_limit.saturating_sub(began.elapsed());
            if remaining.is_zero() {
                return no_plan(NoPlanReason::TimeLimit, skeletons, asserted);
            }
            let operators = match self.skeleton(search, &search_task, &symbolic, remaining) {
                Skeleton::Found(operators) => operators,
                Skeleton::LimitReached => return no_plan(NoPlanReason::TimeLimit, skeletons, asserted),
                Skeleton::Unsolvable => {
                    // Facts asserted earlier may no longer hold where the robot and the blocks
                    // are now: decide them again, and replan if any is gone.
                    redecisions += 1;
                    let forgotten = if redecisions > self.options.max_skeletons {
                        Vec::new()
                    } else {
                        self.forget_stale(&ground, &mut symbolic, &situation, &mut rng)?
                    };
                    if forgotten.is_empty() {
                        return no_plan(NoPlanReason::SymbolicallyUnsolvable, skeletons, asserted);
                    }
                    for fact in forgotten {
                        let text = fact_text(self.model, &ground, fact);
                        // A fact asserted and retracted before any step was refined cancels out.
                        match pending.iter().position(|p| *p == text) {
                            Some(i) => {
                                pending.remove(i);
                            }
                            None => retracted.push(text),
                        }
                    }
                    search_task.derive(&mut symbolic);
                    continue;
                }
            };
            let actions = operators.iter().map(|o| ground.operators[*o as usize].name.clone()).collect();
            skeletons.push(SkeletonAttempt { actions, failure: None });
            let mut failed = false;
            if steps.is_empty() {
                restart = Some((symbolic.clone(), pending.clone(), retracted.clone()));
            }
            for (index, operator) in operators.iter().enumerate() {
                let operator = &ground.operators[*operator as usize];
                let draws = !self.model.domain.actions[operator.action as usize].samples.is_empty();
                let before = (draws && self.options.step_backs > 0).then(|| Checkpoint {
                    steps: steps.len(),
                    deferred: deferred.len(),
                    learned: learned_log.len(),
                    symbolic: symbolic.clone(),
                    situation: situation.clone(),
                });
                match self.refine_step(&ground, operator, index, &situation, &mut rng)? {
                    StepOutcome::Refined(mut step, next, arm) => {
                        checkpoints.extend(before);
                        if let Some(motion) = arm {
                            let before = situation.clone();
                            deferred.push(DeferredMotion { step: steps.len(), motion: *motion, before });
                        }
                        step.asserted = std::mem::take(&mut pending);
                        step.retracted = std::mem::take(&mut retracted);
                        symbolic = search_task.apply(operator, &symbolic);
                        situation = *next;
                        steps.push(step);
                    }
                    StepOutcome::Failed(failure, learned) => {
                        // Facts the state already holds explain nothing new.
                        let learned: Vec<FactId> =
                            learned.into_iter().filter(|f| !symbolic.holds(*f)).collect();
                        let explained = !learned.is_empty();
                        for fact in learned {
                            symbolic.set(fact, true);
                            learned_log.push(fact);
                            let text = fact_text(self.model, &ground, fact);
                            pending.push(text.clone());
                            asserted.push(text);
                        }
                        search_task.derive(&mut symbolic);
                        if let Some(last) = skeletons.last_mut() {
                            last.failure = Some(failure);
                        }
                        if !explained {
                            // No new test explains the failure, but a step before it drew where
                            // the robot stands or a body goes, and this one may fail because of
                            // where (an item out of reach from the base pose drawn, a block set
                            // down in the way of the next one's carry): step back to before the
                            // latest such step and draw it again, keeping what was learned since,
                            // a few times at each depth; then refine again from the start.
                            if let Some(checkpoint) =
                                step_back(&mut checkpoints, &mut backtracks, self.options.step_backs)
                            {
                                let mut facts = Vec::new();
                                let mut gone = Vec::new();
                                for undone in steps.drain(checkpoint.steps..) {
                                    facts.extend(undone.asserted);
                                    gone.extend(undone.retracted);
                                }
                                facts.append(&mut pending);
                                gone.append(&mut retracted);
                                (pending, retracted) = (facts, gone);
                                deferred.truncate(checkpoint.deferred);
                                symbolic = checkpoint.symbolic;
                                for fact in &learned_log[checkpoint.learned..] {
                                    symbolic.set(*fact, true);
                                }
                                search_task.derive(&mut symbolic);
                                situation = checkpoint.situation;
                                failed = true;
                                break;
                            }
                            let Some((state, facts, gone)) = restart.clone().filter(|_| !steps.is_empty())
                            else {
                                return no_plan(NoPlanReason::Unexplained, skeletons, asserted);
                            };
                            steps.clear();
                            deferred.clear();
                            checkpoints.clear();
                            learned_log.clear();
                            backtracks.clear();
                            (symbolic, pending, retracted) = (state, facts, gone);
                            situation = from_start();
                        }
                        failed = true;
                        break;
                    }
                }
            }
            if !failed && search_task.is_goal(&symbolic) {
                // An empty sum of floats is -0.0; a plan of no steps costs 0.
                let cost = steps.iter().map(|s| s.cost).sum::<f64>() + 0.0;
                return Ok(Solve::Plan(TampPlan {
                    task: task_name,
                    steps,
                    cost,
                    skeletons: skeletons.len(),
                    route_variant,
                    start: start.state.clone(),
                    end: situation.state,
                    deferred,
                }));
            }
        }
        no_plan(NoPlanReason::SkeletonLimit(self.options.max_skeletons), skeletons, asserted)
    }

    /// A skeleton from `state`, searched on the ground task itself (no copy per replan).
    fn skeleton(
        &self,
        search: &mut PreparedSearch,
        search_task: &SearchTask<'_>,
        state: &State,
        remaining: Duration,
    ) -> Skeleton {
        if search_task.is_goal(state) {
            return Skeleton::Found(Vec::new());
        }
        let (outcome, _) = search.run_from(state, &Limits::time(remaining));
        match outcome {
            Outcome::Solved(plan) => Skeleton::Found(plan.operators),
            Outcome::Unsolvable => Skeleton::Unsolvable,
            Outcome::Limit(_) => Skeleton::LimitReached,
        }
    }

    /// Refines one ground step in `situation`.
    fn refine_step(
        &self,
        ground: &GroundTask,
        operator: &Operator,
        index: usize,
        situation: &Situation,
        rng: &mut ChaCha8Rng,
    ) -> Result<StepOutcome, TampError> {
        let model = self.model;
        let action = &model.domain.actions[operator.action as usize];
        let binding = operator_binding(action, operator);
        let mut failure = StepFailure { step: operator.name.clone(), index, ..StepFailure::default() };
        // A motion that uses no sampled value is planned first, so that values are drawn where
        // the robot will stand (a block's new spot beside the robot that moved it).
        let sampled: Vec<u32> = action.samples.iter().flat_map(|s| s.outputs.iter().copied()).collect();
        let motion_first = action.motion.as_ref().is_some_and(|m| !mentions(m, &sampled));
        for _ in 0..self.options.samples_per_step.max(1) {
            failure.attempts += 1;
            let mut attempt = binding.clone();
            if !motion_first {
                if let Some(sampler) = self.draw_samples(action, &mut attempt, situation, rng)? {
                    if !failure.exhausted_samplers.contains(&sampler) {
                        failure.exhausted_samplers.push(sampler);
                    }
                    continue;
                }
            }
            let mut next = situation.clone();
            let motion = match &action.motion {
                Some(expression) => {
                    match self.interpreter.evaluate(expression, &attempt, situation, rng, None)? {
                        Value::Motion(motion) => {
                            let body = self.moved_body(expression, &attempt)?;
                            // A base motion leaves the robot where its path ends (x, y, yaw);
                            // an arm motion moves no body's pose.
                            let ends = motion.path.last().filter(|_| motion.kind == MotionKind::Base);
                            if let (Some(last), Some(robot)) = (ends, model.object(&body)) {
                                next.assign(model, model.pose, &[robot], model.pose_on_floor(last))?;
                            }
                            // An arm motion that picks an item up leaves it in the gripper.
                            if motion.kind == MotionKind::Arm {
                                next.after_arm_motion(&body, &motion);
                            }
                            Some((motion, body))
                        }
                        _ => {
                            failure.motion_failures += 1;
                            // A motion to sampled values may fail for the values alone (a carry
                            // to a spot it cannot reach straight): draw again before the tests
                            // are asked to explain it.
                            if !motion_first && failure.attempts < self.options.samples_per_step.max(1) {
                                continue;
                            }
                            let Decided { learned, true_tests, false_tests } =
                                self.decide_tests(ground, &operator.precondition, situation, rng)?;
                            failure.true_tests = true_tests;
                            failure.false_tests = false_tests;
                            if !learned.is_empty() {
                                return Ok(StepOutcome::Failed(failure, learned));
                            }
                            continue;
                        }
                    }
                }
                None => None,
            };
            if motion_first {
                if let Some(sampler) = self.draw_samples(action, &mut attempt, &next, rng)? {
                    if !failure.exhausted_samplers.contains(&sampler) {
                        failure.exhausted_samplers.push(sampler);
                    }
                    continue;
                }
            } else if !certified(&self.interpreter, action, &attempt, &next, rng)? {
                // The sampled values must still certify where the motion left the robot.
                failure.uncertified_after_motion += 1;
                continue;
            }
            let motion_value = motion.as_ref().map(|(m, _)| m);
            apply_continuous_effects(&self.interpreter, action, &attempt, &mut next, rng, motion_value)?;
            let cost = match &action.cost {
                Some(cost) => self.interpreter.number(cost, &attempt, situation, rng, motion_value)?,
                None => operator.cost,
            };
            if !cost.is_finite() || cost < 0.0 {
                return Err(TampError::BadCost { action: operator.name.clone(), cost });
            }
            let values = action
                .variables
                .iter()
                .zip(&attempt)
                .filter_map(|(v, b)| match b {
                    Bound::Value(value) => coordinates(value).map(|c| (v.name.clone(), c)),
                    _ => None,
                })
                .collect();
            let pending =
                motion.as_ref().filter(|(m, _)| m.pending.is_some()).map(|(m, _)| Box::new(m.clone()));
            let motion = motion.map(|(m, body)| MotionRecord {
                body,
                kind: match m.kind {
                    MotionKind::Base => MovedPart::Base,
                    MotionKind::Arm => MovedPart::Arm,
                },
                carried: m.carried.as_deref().map(CarriedRecord::of),
                path: m.path,
                length: m.length,
            });
            let step = Step {
                action: operator.name.clone(),
                values,
                motion,
                cost,
                asserted: Vec::new(),
                retracted: Vec::new(),
            };
            return Ok(StepOutcome::Refined(step, Box::new(next), pending));
        }
        if failure.true_tests.is_empty() && failure.false_tests.is_empty() {
            let Decided { true_tests, false_tests, .. } =
                self.decide_tests(ground, &operator.precondition, situation, rng)?;
            failure.true_tests = true_tests;
            failure.false_tests = false_tests;
        }
        Ok(StepOutcome::Failed(failure, Vec::new()))
    }

    /// Draws every sampler of `action` into `binding`; the name of the first that found no
    /// certified value, if one did not.
    fn draw_samples(
        &self,
        action: &atamp_compiler::ir::Action,
        binding: &mut [Bound],
        situation: &Situation,
        rng: &mut ChaCha8Rng,
    ) -> Result<Option<String>, TampError> {
        for (index, sample) in action.samples.iter().enumerate() {
            let sampler = &self.model.domain.samplers[sample.sampler as usize];
            let mut own = sampler_binding(&self.interpreter, action, index, binding);
            let Some(draw) = &sampler.draw else {
                return Err(TampError::model(
                    format!("sampler `{}` has no `:draw`", sampler.name),
                    "add `:draw (std/uniform-pose REGION)`",
                ));
            };
            let mut found = false;
            for _ in 0..self.options.draws_per_sample.max(1) {
                let value = self.interpreter.evaluate(draw, &own, situation, rng, None)?;
                for (k, output) in sample.outputs.iter().enumerate() {
                    own[sampler.inputs as usize + k] = Bound::Value(value.clone());
                    binding[*output as usize] = Bound::Value(value.clone());
                }
                let certified = match &sampler.certifies {
                    Some(c) => self.interpreter.truth(c, &own, situation, rng)?,
                    None => true,
                };
                if certified {
                    found = true;
                    break;
                }
            }
            if !found {
                return Ok(Some(sampler.name.clone()));
            }
        }
        Ok(None)
    }

    /// The body a motion moves: the object its call names first.
    fn moved_body(&self, motion: &Expression, binding: &[Bound]) -> Result<String, TampError> {
        if let Expression::Call(_, arguments) = motion {
            if let Some(Expression::Argument(argument)) = arguments.first() {
                if let Ok(objects) = self.interpreter.objects(std::slice::from_ref(argument), binding) {
                    return Ok(self.model.name(objects[0]).to_string());
                }
            }
        }
        Ok(self.model.name(self.model.robot()).to_string())
    }

    /// Sets false every test fact of `state` the scene no longer makes true; which.
    fn forget_stale(
        &self,
        ground: &GroundTask,
        state: &mut State,
        situation: &Situation,
        rng: &mut ChaCha8Rng,
    ) -> Result<Vec<FactId>, TampError> {
        let held: Vec<FactId> = state.facts().collect();
        let mut forgotten = Vec::new();
        for fact in held {
            let predicate = ground.facts[fact.0 as usize].predicate;
            if self.model.domain.predicates[predicate.0 as usize].kind != PredicateKind::Test {
                continue;
            }
            if !self.test_holds(ground, fact, situation, rng)? {
                state.set(fact, false);
                forgotten.push(fact);
            }
        }
        Ok(forgotten)
    }

    /// Whether a test fact holds in `situation`, by its test's body.
    fn test_holds(
        &self,
        ground: &GroundTask,
        fact: FactId,
        situation: &Situation,
        rng: &mut ChaCha8Rng,
    ) -> Result<bool, TampError> {
        let fact = &ground.facts[fact.0 as usize];
        let Some(test) = self.model.domain.tests.iter().find(|t| t.predicate == fact.predicate) else {
            return Ok(false);
        };
        let mut binding = vec![Bound::Free; test.variables.len()];
        for (slot, o) in fact.arguments.iter().enumerate() {
            binding[slot] = Bound::Object(*o);
        }
        self.interpreter.truth(&test.body, &binding, situation, rng)
    }

    /// Decides the tests `precondition` mentions on the scene: the true ones (as facts and as
    /// text) and the false ones (as text).
    fn decide_tests(
        &self,
        ground: &GroundTask,
        precondition: &GroundCondition,
        situation: &Situation,
        rng: &mut ChaCha8Rng,
    ) -> Result<Decided, TampError> {
        let mut facts = Vec::new();
        collect_facts(precondition, &mut facts);
        let (mut learned, mut true_tests, mut false_tests) = (Vec::new(), Vec::new(), Vec::new());
        for fact_id in facts {
            let fact = &ground.facts[fact_id.0 as usize];
            if self.model.domain.predicates[fact.predicate.0 as usize].kind != PredicateKind::Test {
                continue;
            }
            if !self.model.domain.tests.iter().any(|t| t.predicate == fact.predicate) {
                continue;
            }
            let text = fact_text(self.model, ground, fact_id);
            if self.test_holds(ground, fact_id, situation, rng)? {
                learned.push(fact_id);
                true_tests.push(text);
            } else {
                false_tests.push(text);
            }
        }
        Ok(Decided { learned, true_tests, false_tests })
    }
}

/// The refinement before a step that drew samples: what stepping back to it restores.
struct Checkpoint {
    /// Steps refined before it.
    steps: usize,
    /// Arm motions deferred before it.
    deferred: usize,
    /// Facts learned before it (a prefix of the solve's log).
    learned: usize,
    /// The symbolic state before it.
    symbolic: State,
    /// The situation before it.
    situation: Situation,
}

/// The checkpoint to step back to after an unexplained failure: the latest, until it has been
/// stepped back to `tries` times, then the one before it; none once every one is spent.
fn step_back(
    checkpoints: &mut Vec<Checkpoint>,
    backtracks: &mut HashMap<usize, usize>,
    tries: usize,
) -> Option<Checkpoint> {
    while let Some(checkpoint) = checkpoints.pop() {
        let count = backtracks.entry(checkpoint.steps).or_insert(0);
        if *count < tries {
            *count += 1;
            return Some(checkpoint);
        }
    }
    None
}

/// Whether an expression reads any of the variable slots `slots`.
fn mentions(expression: &Expression, slots: &[u32]) -> bool {
    match expression {
        Expression::Argument(atamp_compiler::ir::Argument::Variable(v)) => slots.contains(v),
        Expression::Function(_, arguments) => arguments
            .iter()
            .any(|a| matches!(a, atamp_compiler::ir::Argument::Variable(v) if slots.contains(v))),
        Expression::Add(parts)
        | Expression::Subtract(parts)
        | Expression::Multiply(parts)
        | Expression::Divide(parts)
        | Expression::Call(_, parts) => parts.iter().any(|p| mentions(p, slots)),
        Expression::Number(_) | Expression::Argument(_) => false,
    }
}

/// The facts a condition mentions, each once, in order.
fn collect_facts(condition: &GroundCondition, out: &mut Vec<FactId>) {
    match condition {
        GroundCondition::Literal(fact, _) => {
            if !out.contains(fact) {
                out.push(*fact);
            }
        }
        GroundCondition::And(parts) | GroundCondition::Or(parts) => {
            parts.iter().for_each(|p| collect_facts(p, out));
        }
        GroundCondition::True | GroundCondition::False => {}
    }
}

/// A fact as written: `(in-way b4 b2)`.
pub fn fact_text(model: &Model, ground: &GroundTask, fact: FactId) -> String {
    let fact = &ground.facts[fact.0 as usize];
    let mut words = vec![model.domain.predicates[fact.predicate.0 as usize].name.clone()];
    words.extend(fact.arguments.iter().map(|o| model.name(*o).to_string()));
    format!("({})", words.join(" "))
}

/// A search of `instance`'s task, ground afresh, as `spec` says.
fn new_search(
    model: &Model,
    spec: &SearchSpec,
    instance: &TaskInstance,
) -> Result<PreparedSearch, TampError> {
    Ok(PreparedSearch::new(Arc::new(ground_instance(model, instance)?), spec.clone()))
}
