//! Arm planning: atamp's RRT-Connect beside the `rrt` crate's `dual_rrt_connect` on the motion
//! bench's shelf and on the outward motions of three picks of the cabinet's plans, from the
//! carry configuration to the pre-grasp. Both planners check the same space: the `rrt` crate's
//! point checks are wrapped so that each checks the whole tree edge it adds, at atamp's
//! resolution, by atamp's edge validator; both extend by the same step, draw samples from the
//! same seeded stream of the space, and are measured in atamp's metric (continuous joints
//! wrapped). The wrapper finds each edge's parent by mirroring the crate's two trees (the crate
//! does not pass it); that bookkeeping is timed and taken off the crate's time.

use std::cell::RefCell;
use std::time::{Duration, Instant};

use atamp_motion::space::{edge_is_valid, ConfigurationSpace};
use atamp_motion::{path_length, plan, Outcome, PlannerOptions};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::fetch::Error;
use crate::stats::median;

/// Each run's time limit.
pub const LIMIT: Duration = Duration::from_secs(10);
/// The crate's iteration limit: more than 10 s allows, so that the time limit decides.
const TRIES: usize = 100_000_000;

/// One run's figures.
pub struct Run {
    pub solved: bool,
    pub seconds: f64,
    pub checks: u64,
    pub length: f64,
    /// The checks the path's own edges take at the space's resolution: what any planner pays
    /// once it has the path.
    pub path_checks: u64,
}

/// The checks of the stepped check along `path`'s edges.
fn path_checks<S: ConfigurationSpace + ?Sized>(space: &S, path: &[Vec<f64>]) -> u64 {
    path.windows(2).map(|edge| space.edge_steps(&edge[0], &edge[1]).max(1) as u64).sum()
}

/// atamp's RRT-Connect until its first solution.
pub fn atamp_run<S: ConfigurationSpace + ?Sized>(
    space: &S,
    start: &[f64],
    goal: &[f64],
    step: f64,
    seed: u64,
    lazy: bool,
) -> Result<Run, Error> {
    let options = PlannerOptions {
        seed,
        step_size: step,
        time_limit: LIMIT,
        max_iterations: usize::MAX,
        shortcut_iterations: 0,
        lazy,
        ..PlannerOptions::default()
    };
    Ok(match plan(space, start, goal, &options)? {
        Outcome::Solved(s) => Run {
            solved: true,
            seconds: s.statistics.time_to_first_solution.as_secs_f64(),
            checks: s.statistics.first_solution_checks,
            length: s.first_length,
            path_checks: path_checks(space, &s.first_path),
        },
        Outcome::Failed(_, statistics) => Run {
            solved: false,
            seconds: statistics.total_time.as_secs_f64(),
            checks: statistics.collision_checks,
            length: f64::NAN,
            path_checks: 0,
        },
    })
}

/// Which of the crate's calls comes next: an extension of tree `a` towards a sample, or the
/// steps of tree `b` connecting to the node just added.
enum Phase {
    Extend,
    Connect,
}

/// The crate's two trees as the wrapper sees them, so that it knows each new node's parent: the
/// node nearest (in the crate's own squared Euclidean distance) to what the tree extends to.
struct Mirror {
    trees: [Vec<Vec<f64>>; 2],
    /// The tree the crate extends towards the sample this iteration; the other connects.
    a: usize,
    phase: Phase,
    towards: Vec<f64>,
    started: bool,
    bookkeeping: Duration,
}

impl Mirror {
    fn nearest(&self, tree: usize) -> Vec<f64> {
        let distance = |q: &Vec<f64>| q.iter().zip(&self.towards).map(|(x, y)| (x - y).powi(2)).sum::<f64>();
        let mut best = &self.trees[tree][0];
        let mut best_distance = distance(best);
        for q in &self.trees[tree][1..] {
            let d = distance(q);
            if d < best_distance {
                (best, best_distance) = (q, d);
            }
        }
        best.clone()
    }
}

/// The `rrt` crate's `dual_rrt_connect`, its point checks made edge checks, until its first
/// solution or the time limit (after which every check fails, so that the crate stops).
pub fn crate_run<S: ConfigurationSpace + ?Sized>(
    space: &S,
    start: &[f64],
    goal: &[f64],
    step: f64,
    seed: u64,
) -> Result<Run, Error> {
    let mirror = RefCell::new(Mirror {
        trees: [vec![start.to_vec()], vec![goal.to_vec()]],
        a: 0,
        phase: Phase::Extend,
        towards: Vec::new(),
        started: false,
        bookkeeping: Duration::ZERO,
    });
    let rng = RefCell::new(ChaCha8Rng::seed_from_u64(seed));
    let failure = RefCell::new(None::<atamp_motion::MotionError>);
    let checks_before = space.collision_checks();
    let began = Instant::now();
    let sample = || {
        let q = space.sample(&mut rng.borrow_mut());
        let mut mirror = mirror.borrow_mut();
        let clock = Instant::now();
        if mirror.started {
            mirror.a = 1 - mirror.a;
        }
        mirror.started = true;
        mirror.phase = Phase::Extend;
        mirror.towards = q.clone();
        mirror.bookkeeping += clock.elapsed();
        q
    };
    let is_free = |q: &[f64]| {
        if began.elapsed() > LIMIT {
            return false;
        }
        let mut mirror = mirror.borrow_mut();
        let clock = Instant::now();
        let tree = match mirror.phase {
            Phase::Extend => mirror.a,
            Phase::Connect => 1 - mirror.a,
        };
        let parent = mirror.nearest(tree);
        mirror.bookkeeping += clock.elapsed();
        let free = match edge_is_valid(space, &parent, q) {
            Ok(free) => free,
            Err(error) => {
                failure.borrow_mut().get_or_insert(error);
                false
            }
        };
        if free {
            let clock = Instant::now();
            mirror.trees[tree].push(q.to_vec());
            if matches!(mirror.phase, Phase::Extend) {
                mirror.phase = Phase::Connect;
                mirror.towards = q.to_vec();
            }
            mirror.bookkeeping += clock.elapsed();
        }
        free
    };
    let found = rrt::dual_rrt_connect(start, goal, is_free, sample, step, TRIES);
    let elapsed = began.elapsed();
    if let Some(error) = failure.into_inner() {
        return Err(error.into());
    }
    let seconds = elapsed.saturating_sub(mirror.borrow().bookkeeping).as_secs_f64();
    let checks = space.collision_checks() - checks_before;
    Ok(match found {
        Ok(mut path) if elapsed <= LIMIT => {
            // The crate's path leaves out the node where its trees met (each half runs from a
            // root to that node's parent): put it back where it adds least, between its two
            // parents.
            let meeting = mirror.borrow().towards.clone();
            let detour = |k: usize| {
                space.distance(&path[k], &meeting) + space.distance(&meeting, &path[k + 1])
                    - space.distance(&path[k], &path[k + 1])
            };
            if let Some(k) =
                (0..path.len().saturating_sub(1)).min_by(|&i, &j| detour(i).total_cmp(&detour(j)))
            {
                path.insert(k + 1, meeting);
            }
            Run {
                solved: true,
                seconds,
                checks,
                length: path_length(space, &path),
                path_checks: path_checks(space, &path),
            }
        }
        _ => Run { solved: false, seconds, checks, length: f64::NAN, path_checks: 0 },
    })
}

/// A table row's figures over the solved runs: how many, and the medians of the time (ms), the
/// checks, the path's own checks and the length.
pub fn summary(runs: &[Run]) -> (usize, f64, f64, f64, f64) {
    let solved: Vec<&Run> = runs.iter().filter(|r| r.solved).collect();
    let median_of =
        |figure: &dyn Fn(&Run) -> f64| median(&solved.iter().map(|r| figure(r)).collect::<Vec<_>>());
    (
        solved.len(),
        median_of(&|r| r.seconds * 1e3),
        median_of(&|r| r.checks as f64),
        median_of(&|r| r.path_checks as f64),
        median_of(&|r| r.length),
    )
}

/// A space made anew for each run, so that its check counter starts at nothing.
type Fresh<'s> = dyn Fn() -> Result<Box<dyn ConfigurationSpace + 's>, Error> + 's;

/// One problem's runs, seed by seed: atamp's as the arm planner runs (lazily), atamp's checking
/// every edge as it grows, and the crate's.
struct Runs {
    lazy: Vec<Run>,
    eager: Vec<Run>,
    peer: Vec<Run>,
}

/// Both planners' runs on one problem over `seeds` seeds.
fn both(seeds: u64, space: &Fresh<'_>, start: &[f64], goal: &[f64], step: f64) -> Result<Runs, Error> {
    let mut runs = Runs { lazy: Vec::new(), eager: Vec::new(), peer: Vec::new() };
    for seed in 0..seeds {
        runs.lazy.push(atamp_run(&*space()?, start, goal, step, seed, true)?);
        runs.eager.push(atamp_run(&*space()?, start, goal, step, seed, false)?);
        runs.peer.push(crate_run(&*space()?, start, goal, step, seed)?);
    }
    Ok(runs)
}

/// The problems, both planners' runs over `seeds` seeds, and the table.
pub fn run(fetch: &crate::fetch::Fetch, seeds: u64) -> Result<serde_json::Value, Error> {
    use atamp_motion::scenes::{shelf_reach, ArmSetup};
    use atamp_motion::{JointSpace, Obstacles};
    let mut rows = Vec::new();
    println!("## Arm planning (first solution within {} s, {seeds} seeds a problem)", LIMIT.as_secs());
    println!();
    println!("| planner | problem | solved | median ms to first solution | median collision checks | median checks of the path's own edges | median path length (rad) |");
    println!("|---|---|---|---|---|---|---|");
    let mut record = |problem: &str, runs: &Runs| {
        for (planner, runs) in [
            ("atamp RRT-Connect (lazy)", &runs.lazy),
            ("atamp RRT-Connect (eager)", &runs.eager),
            ("rrt crate dual_rrt_connect", &runs.peer),
        ] {
            let (solved, ms, checks, path_checks, length) = summary(runs);
            println!("| {planner} | {problem} | {solved}/{} | {ms:.2} | {checks:.0} | {path_checks:.0} | {length:.2} |", runs.len());
            rows.push(serde_json::json!({ "problem": problem, "planner": planner, "solved": solved, "runs": runs.len(), "median_ms": ms, "median_checks": checks, "median_path_checks": path_checks, "median_length": length }));
        }
    };
    // The motion bench's shelf: the seven arm joints on the torso at its lowest, links covered
    // by balls, no self-collision.
    let mount = atamp_robot::Chain::new(&fetch.model, "base_link", "torso_lift_link")?
        .tip_pose(&fetch.model, &[0.0])?;
    let setup = ArmSetup {
        robot: &fetch.model,
        base_link: "torso_lift_link",
        tip_link: "gripper_link",
        mount,
        start: vec![-1.3, 0.0, 0.0, 1.6, 0.0, 1.0, 0.0],
    };
    let (shelf, problem) = shelf_reach(&setup)?;
    let runs = both(
        seeds,
        &|| Ok(Box::new(problem.space(shelf.resolution)?)),
        &shelf.start,
        &shelf.goal,
        shelf.step_size,
    )?;
    record("shelf (7 joints)", &runs);
    // Three picks of the cabinet's fixed scene, the torso and the arm (8 joints), exact
    // primitives, self-collision checked, the picked item left out of the obstacles.
    let (model, situation) = crate::fetch::cabinet_fixed()?;
    for (task, label) in [
        ("(unload (bowl))", "pick from the lower shelf"),
        ("(unload (bottle))", "pick from the upper shelf"),
        ("(load (mug))", "pick from the table"),
    ] {
        let pick = crate::plans::first_pick(&model, &situation, task)?;
        let scene = &pick.situation.scene;
        let arm = scene.robot("fetch")?.arm.as_ref().ok_or("fetch has no arm")?;
        let item = scene.spatial.find(&pick.item).ok_or("the picked item is not in the scene")?;
        let space = || -> Result<Box<dyn ConfigurationSpace + '_>, Error> {
            Ok(Box::new(
                JointSpace::new(
                    &arm.model,
                    &arm.chain,
                    pick.base,
                    &scene.spatial,
                    scene.settings.arm_resolution,
                    Obstacles::all().ignoring(item),
                )?
                .with_self_collision()?,
            ))
        };
        let runs = both(seeds, &space, &pick.start, &pick.goal, scene.settings.planner.step_size)?;
        record(&format!("cabinet: {label} ({})", pick.item), &runs);
    }
    println!();
    Ok(serde_json::Value::Array(rows))
}
