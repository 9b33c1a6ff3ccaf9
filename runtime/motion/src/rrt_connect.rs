//! RRT-Connect (Kuffner & LaValle 2000): two trees, rooted at the start and the goal, take turns
//! extending one step towards a random sample and then greedily connecting the other tree to the
//! new node; a path exists once they meet. Goal bias makes a fraction of the samples the other
//! tree's root. Every random draw comes from one ChaCha8 stream seeded by the options.
//!
//! Lazily (`PlannerOptions::lazy`), a tree's new edge is checked only at a few points, and the
//! edges of a path are checked in full once the trees meet on it, as Lazy PRM defers them
//! (Bohlin & Kavraki 2000): most edges of the trees never lie on the path, and an edge that fails
//! is cut from its tree with everything grown past it, so the search goes on around it.

use std::time::{Duration, Instant};

use atamp_geometry::BodyId;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::error::MotionError;
use crate::path::{discretise, path_length};
use crate::shortcut::shortcut;
use crate::space::{edge_is_valid, Conf, ConfigurationSpace};

/// The planner's settings.
#[derive(Clone, Debug, PartialEq)]
pub struct PlannerOptions {
    /// The seed of every random choice.
    pub seed: u64,
    /// The probability that a sample is the other tree's root.
    pub goal_bias: f64,
    /// The longest extension, in the space's metric.
    pub step_size: f64,
    /// Extensions before giving up.
    pub max_iterations: usize,
    /// Wall-clock time before giving up.
    pub time_limit: Duration,
    /// Shortcut attempts on the first solution; 0 keeps it as found.
    pub shortcut_iterations: usize,
    /// Check the trees' edges at a few points as they grow, and in full only where a path between
    /// the trees runs along them.
    pub lazy: bool,
}

impl Default for PlannerOptions {
    fn default() -> Self {
        PlannerOptions {
            seed: 0,
            goal_bias: 0.05,
            step_size: 0.5,
            max_iterations: 100_000,
            time_limit: Duration::from_secs(10),
            shortcut_iterations: 100,
            lazy: false,
        }
    }
}

/// What a planning call cost.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Statistics {
    /// Extensions of either tree.
    pub iterations: usize,
    /// Nodes in both trees.
    pub nodes: usize,
    /// Collision checks, shortcutting included.
    pub collision_checks: u64,
    /// Collision checks until the trees met.
    pub first_solution_checks: u64,
    /// Time until the trees met.
    pub time_to_first_solution: Duration,
    /// Time including shortcutting.
    pub total_time: Duration,
}

/// A found path.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    /// The path after shortcutting, start first.
    pub path: Vec<Conf>,
    /// Its length: the motion's cost.
    pub length: f64,
    /// The path as the trees found it.
    pub first_path: Vec<Conf>,
    /// Its length.
    pub first_length: f64,
    /// What it cost.
    pub statistics: Statistics,
}

/// Why no path was found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Failure {
    /// The start configuration is in collision.
    InvalidStart,
    /// The goal configuration is in collision.
    InvalidGoal,
    /// The iteration limit was reached.
    IterationLimit,
    /// The time limit was reached.
    TimeLimit,
}

/// The result of planning.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// A path.
    Solved(Solution),
    /// None, with the reason and the cost.
    Failed(Failure, Statistics),
}

impl Outcome {
    /// The solution, if any.
    pub fn solution(&self) -> Option<&Solution> {
        match self {
            Outcome::Solved(solution) => Some(solution),
            Outcome::Failed(..) => None,
        }
    }
}

struct Tree {
    nodes: Vec<Conf>,
    parents: Vec<usize>,
    /// Whether each node is still in the tree: a lazy search cuts the nodes past an edge that
    /// failed its check.
    alive: Vec<bool>,
    /// Whether the edge from each node's parent to it is known free.
    checked: Vec<bool>,
}

impl Tree {
    fn rooted(root: Conf) -> Tree {
        Tree { nodes: vec![root], parents: vec![0], alive: vec![true], checked: vec![true] }
    }

    fn nearest<S: ConfigurationSpace + ?Sized>(&self, space: &S, q: &[f64]) -> usize {
        let mut best = (0, f64::INFINITY);
        for (i, node) in self.nodes.iter().enumerate() {
            if !self.alive[i] {
                continue;
            }
            let d = space.distance(node, q);
            if d < best.1 {
                best = (i, d);
            }
        }
        best.0
    }

    fn add(&mut self, q: Conf, parent: usize, checked: bool) -> usize {
        self.nodes.push(q);
        self.parents.push(parent);
        self.alive.push(true);
        self.checked.push(checked);
        self.nodes.len() - 1
    }

    /// Removes node `i` and every node grown from it (a node's parent comes before it).
    fn cut(&mut self, i: usize) {
        self.alive[i] = false;
        for j in i + 1..self.nodes.len() {
            if !self.alive[self.parents[j]] {
                self.alive[j] = false;
            }
        }
    }

    /// Checks the unchecked edges from the root to node `i`, root first; cuts the tree at the
    /// first that fails and says so.
    fn verify<S: ConfigurationSpace + ?Sized>(&mut self, space: &S, i: usize) -> Result<bool, MotionError> {
        let mut chain = vec![i];
        while let Some(&last) = chain.last() {
            if last == 0 {
                break;
            }
            chain.push(self.parents[last]);
        }
        for &node in chain.iter().rev() {
            if self.checked[node] {
                continue;
            }
            if !edge_is_valid(space, &self.nodes[self.parents[node]], &self.nodes[node])? {
                self.cut(node);
                return Ok(false);
            }
            self.checked[node] = true;
        }
        Ok(true)
    }

    /// The configurations from the root to node `i`.
    fn path_to(&self, mut i: usize) -> Vec<Conf> {
        let mut path = vec![self.nodes[i].clone()];
        while i != 0 {
            i = self.parents[i];
            path.push(self.nodes[i].clone());
        }
        path.reverse();
        path
    }
}

enum Extension {
    Trapped,
    Advanced(usize),
    Reached(usize),
}

/// Where a lazy search checks a new edge, as fractions of the way along it: its new end, then a
/// coarse bisection (the midpoint, the quarter points). An edge through an obstacle mostly fails
/// at one of them, so few such edges reach a path to fail its full check there, while the checks
/// at the space's resolution are left to the edges a path runs along. On the robot bench
/// (book/src/bench/robot.md) checking the end alone made the trees grow through the shelves'
/// boards, and eighths as well cost more checks than they saved.
const LAZY_PROBES: [f64; 4] = [1.0, 0.5, 0.25, 0.75];

/// Whether the edge from `a` to `b` is free at the lazy probes.
fn probes_free<S: ConfigurationSpace + ?Sized>(space: &S, a: &[f64], b: &[f64]) -> Result<bool, MotionError> {
    for t in LAZY_PROBES {
        if !space.is_valid(&space.interpolate(a, b, t))? {
            return Ok(false);
        }
    }
    Ok(true)
}

/// One step from the tree's nearest node towards `q`: the edge checked in full, or lazily at the
/// probes.
fn extend<S: ConfigurationSpace + ?Sized>(
    space: &S,
    tree: &mut Tree,
    q: &[f64],
    step: f64,
    lazy: bool,
) -> Result<Extension, MotionError> {
    let near = tree.nearest(space, q);
    let d = space.distance(&tree.nodes[near], q);
    let reaches = d <= step;
    let new = if reaches { q.to_vec() } else { space.interpolate(&tree.nodes[near], q, step / d) };
    let free = if lazy {
        probes_free(space, &tree.nodes[near], &new)?
    } else {
        edge_is_valid(space, &tree.nodes[near], &new)?
    };
    if !free {
        return Ok(Extension::Trapped);
    }
    let index = tree.add(new, near, !lazy);
    Ok(if reaches { Extension::Reached(index) } else { Extension::Advanced(index) })
}

/// Plans a path from `start` to `goal` with RRT-Connect, then shortcuts it.
pub fn plan<S: ConfigurationSpace + ?Sized>(
    space: &S,
    start: &[f64],
    goal: &[f64],
    options: &PlannerOptions,
) -> Result<Outcome, MotionError> {
    let began = Instant::now();
    let checks_before = space.collision_checks();
    for q in [start, goal] {
        if q.len() != space.dimension() {
            return Err(MotionError::WrongDimension { expected: space.dimension(), got: q.len() });
        }
    }
    let statistics = |iterations: usize, nodes: usize| Statistics {
        iterations,
        nodes,
        collision_checks: space.collision_checks() - checks_before,
        first_solution_checks: 0,
        time_to_first_solution: Duration::ZERO,
        total_time: began.elapsed(),
    };
    if !space.is_valid(start)? {
        return Ok(Outcome::Failed(Failure::InvalidStart, statistics(0, 0)));
    }
    if !space.is_valid(goal)? {
        return Ok(Outcome::Failed(Failure::InvalidGoal, statistics(0, 0)));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(options.seed);
    // `a` is the tree that extends this iteration; `a_is_start` says which one it is.
    let (mut a, mut b) = (Tree::rooted(start.to_vec()), Tree::rooted(goal.to_vec()));
    let mut a_is_start = true;
    for iteration in 0..options.max_iterations {
        if began.elapsed() >= options.time_limit {
            return Ok(Outcome::Failed(
                Failure::TimeLimit,
                statistics(iteration, a.nodes.len() + b.nodes.len()),
            ));
        }
        let target = if rng.random_bool(options.goal_bias.clamp(0.0, 1.0)) {
            b.nodes[0].clone()
        } else {
            space.sample(&mut rng)
        };
        let new = match extend(space, &mut a, &target, options.step_size, options.lazy)? {
            Extension::Trapped => None,
            Extension::Advanced(i) | Extension::Reached(i) => Some(i),
        };
        if let Some(new) = new {
            let q_new = a.nodes[new].clone();
            // Connect: keep stepping the other tree towards the new node while it advances.
            let met = loop {
                match extend(space, &mut b, &q_new, options.step_size, options.lazy)? {
                    Extension::Advanced(_) => continue,
                    Extension::Reached(i) => break Some(i),
                    Extension::Trapped => break None,
                }
            };
            // Lazily, the path is a path once its edges pass: each tree checks its half, and a
            // failed edge leaves the trees cut and the search going on.
            let met = match met {
                Some(met) if options.lazy => (a.verify(space, new)? && b.verify(space, met)?).then_some(met),
                met => met,
            };
            if let Some(met) = met {
                let mut from_a = a.path_to(new);
                let mut from_b = b.path_to(met);
                from_b.pop(); // the meeting configuration, already last in `from_a`
                from_b.reverse();
                from_a.extend(from_b);
                if !a_is_start {
                    from_a.reverse();
                }
                let time_to_first_solution = began.elapsed();
                let first_solution_checks = space.collision_checks() - checks_before;
                let first_length = path_length(space, &from_a);
                let path = shortcut(space, &from_a, options.shortcut_iterations, &mut rng)?;
                let mut stats = statistics(iteration + 1, a.nodes.len() + b.nodes.len());
                stats.time_to_first_solution = time_to_first_solution;
                stats.first_solution_checks = first_solution_checks;
                return Ok(Outcome::Solved(Solution {
                    length: path_length(space, &path),
                    path,
                    first_length,
                    first_path: from_a,
                    statistics: stats,
                }));
            }
        }
        std::mem::swap(&mut a, &mut b);
        a_is_start = !a_is_start;
    }
    Ok(Outcome::Failed(
        Failure::IterationLimit,
        statistics(options.max_iterations, a.nodes.len() + b.nodes.len()),
    ))
}

/// Plans as [`plan`] in a space that ignores movable bodies (built with
/// [`Obstacles::fixed_only`](crate::Obstacles::fixed_only)), and reports the movable bodies the
/// found path passes through, in id order: the bodies that would have to move for it.
pub fn plan_ignoring_movable<S: ConfigurationSpace + ?Sized>(
    space: &S,
    start: &[f64],
    goal: &[f64],
    options: &PlannerOptions,
) -> Result<(Outcome, Vec<BodyId>), MotionError> {
    let outcome = plan(space, start, goal, options)?;
    let mut obstructions = Vec::new();
    if let Some(solution) = outcome.solution() {
        for q in discretise(space, &solution.path) {
            for id in space.movable_collisions(&q)? {
                if !obstructions.contains(&id) {
                    obstructions.push(id);
                }
            }
        }
    }
    obstructions.sort_unstable();
    Ok((outcome, obstructions))
}
