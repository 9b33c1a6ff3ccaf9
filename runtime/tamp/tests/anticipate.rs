//! The exact anticipatory cost on NAMO: the label is the probability-weighted sum of the task
//! costs it records (a task without a plan at the penalty), an open scene's is far below a
//! walled one's, and more candidates never raise a task's cost. (Datasets of labelled states
//! are `atamp-experiment`'s, and tested there.)

mod support;

use support::{fixed_start, model, Result, NAMO, OPEN, WALL};

use atamp_tamp::anticipate::{exact_vap, Label, Labelling};
use atamp_tamp::{Model, Options, Planner};

fn label(model: &Model, candidates: usize, seed: u64, penalty: f64) -> Result<Label> {
    retried(model, Labelling { candidates, retries: 0, penalty }, seed)
}

fn retried(model: &Model, labelling: Labelling, seed: u64) -> Result<Label> {
    let start = fixed_start(model)?;
    let mut planner = Planner::new(model, Options::default())?;
    Ok(exact_vap(&mut planner, &start, &labelling, seed)?)
}

/// The label's own definition, recomputed from what it records.
fn weighted_sum(label: &Label, penalty: f64) -> f64 {
    label.tasks.iter().map(|t| t.probability * t.cost.unwrap_or(penalty)).sum()
}

#[test]
fn the_label_is_the_weighted_sum_of_its_task_costs_and_a_wall_costs_far_more() -> Result {
    let open = label(&model(NAMO, OPEN)?, 2, 7, 1000.0)?;
    let wall = label(&model(NAMO, WALL)?, 2, 7, 1000.0)?;
    for label in [&open, &wall] {
        // NAMO's distribution is uniform over its ten blocks.
        assert_eq!(label.tasks.len(), 10);
        assert!(label.tasks.iter().all(|t| (t.probability - 0.1).abs() < 1e-12 && t.cost.is_some()));
        assert!((label.v_ap - weighted_sum(label, 1000.0)).abs() < 1e-9, "{label:?}");
    }
    assert_eq!(open.tasks[9].task, "(reach b10)");
    // Behind the wall, b10 costs two blocks moved at 200 each and more; in the open nothing moves.
    let b10 = wall.tasks[9].cost.ok_or("no plan for b10")?;
    assert!(b10 > 400.0, "{b10}");
    assert!(wall.v_ap > open.v_ap + 30.0, "open {} wall {}", open.v_ap, wall.v_ap);
    assert!(wall.v_ap > 3.0 * open.v_ap, "open {} wall {}", open.v_ap, wall.v_ap);
    Ok(())
}

#[test]
fn a_task_without_a_plan_is_recorded_as_none_and_counts_at_the_penalty() -> Result {
    // Blocks moved not at all (every spot where the block stands): b10 cannot be reached.
    let cramped = NAMO.replace("(std/near-pose ?o 1.5 floor)", "(std/near-pose ?o 0 floor)");
    assert_ne!(cramped, NAMO);
    let model = model(&cramped, WALL)?;
    let low = label(&model, 1, 3, 1000.0)?;
    let high = label(&model, 1, 3, 5000.0)?;
    let b10 = &low.tasks[9];
    assert_eq!((b10.task.as_str(), b10.cost), ("(reach b10)", None));
    assert!((low.v_ap - weighted_sum(&low, 1000.0)).abs() < 1e-9);
    assert!((high.v_ap - weighted_sum(&high, 5000.0)).abs() < 1e-9);
    // Only the penalty changed: the unsolved tasks' share of it is the whole difference.
    let unsolved: f64 = low.tasks.iter().filter(|t| t.cost.is_none()).map(|t| t.probability).sum();
    assert!(unsolved >= 0.1 - 1e-12);
    assert!((high.v_ap - low.v_ap - unsolved * 4000.0).abs() < 1e-6, "{} {}", low.v_ap, high.v_ap);
    Ok(())
}

#[test]
fn retries_solve_again_only_the_tasks_without_a_plan() -> Result {
    // b10 cannot be reached at all, so every round fails it; the other tasks found a plan in the
    // first round and keep its cost, whatever the rounds after would have drawn.
    let cramped = NAMO.replace("(std/near-pose ?o 1.5 floor)", "(std/near-pose ?o 0 floor)");
    let model = model(&cramped, WALL)?;
    let once = retried(&model, Labelling { candidates: 1, retries: 0, penalty: 1000.0 }, 3)?;
    let thrice = retried(&model, Labelling { candidates: 1, retries: 2, penalty: 1000.0 }, 3)?;
    assert_eq!(thrice.tasks[9].cost, None);
    for (a, b) in once.tasks.iter().zip(&thrice.tasks) {
        match a.cost {
            Some(cost) => assert_eq!(b.cost, Some(cost), "{}", a.task),
            None => assert!(b.cost.is_none() || a.task != "(reach b10)", "{}", a.task),
        }
    }
    assert!(thrice.v_ap <= once.v_ap + 1e-9, "{} {}", once.v_ap, thrice.v_ap);
    Ok(())
}

#[test]
fn more_candidates_never_raise_a_task_cost() -> Result {
    // Candidate k's seed does not depend on how many candidates there are: the best of three
    // includes the best of one.
    let model = model(NAMO, WALL)?;
    let one = label(&model, 1, 11, 1000.0)?;
    let three = label(&model, 3, 11, 1000.0)?;
    for (a, b) in one.tasks.iter().zip(&three.tasks) {
        let (Some(a), Some(b)) = (a.cost, b.cost) else { return Err("a task without a plan".into()) };
        assert!(b <= a + 1e-12, "{a} {b}");
    }
    Ok(())
}
