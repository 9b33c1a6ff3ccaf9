//! What a trial records per task beside its cost, and how the summary reads it: the share of
//! tasks that geometry alone demanded a block moved for (over the tasks the question applies
//! to, absent, not zero, for trials recorded before it was); the bodies moved out of the way
//! (written only where they differ from the bodies moved); the blocking measure's counts.

use atamp_experiment::blocking::Blocked;
use atamp_experiment::evaluate::{PlannerRecord, PreparedRecord, TrialRecord};
use atamp_experiment::summary::summarise;

type Result<T = ()> = std::result::Result<T, Box<dyn std::error::Error>>;

fn trial(needs_move: Vec<Option<bool>>) -> TrialRecord {
    let tasks = needs_move.len();
    let record = |planner: &str| PlannerRecord {
        planner: planner.to_string(),
        costs: vec![Some(10.0); tasks],
        moved: vec![0; tasks],
        needs_move: needs_move.clone(),
        aside: None,
        blocked: Vec::new(),
        states: Vec::new(),
    };
    TrialRecord {
        trial: 0,
        scene_seed: 1,
        sequence_seed: 2,
        prepare_seed: 3,
        tasks: vec!["(reach b1)".to_string(); tasks],
        prepared: PreparedRecord { start_estimate: 1.0, estimate: 0.5, accepted: 0, exact: None },
        planners: ["Myopic", "AntTAMP", "Prep+Myopic", "Prep+AntTAMP"].map(record).to_vec(),
    }
}

#[test]
fn the_share_counts_only_tasks_the_question_applies_to() -> Result {
    let a = trial(vec![Some(true), Some(false), None]);
    let b = trial(vec![Some(true), Some(false)]);
    let summary = summarise(&[&a, &b]);
    let myopic = summary.planner("Myopic").ok_or("Myopic did not run")?;
    assert_eq!(myopic.needs_move_fraction, Some(0.5));
    Ok(())
}

#[test]
fn trials_recorded_before_the_field_read_back_without_it() -> Result {
    let old = trial(Vec::new());
    let text = ron::to_string(&old)?;
    let without = text.replace(",needs_move:[]", "");
    assert_ne!(without, text, "the field is written: {text}");
    let read: TrialRecord = ron::from_str(&without)?;
    assert_eq!(read, old);
    assert_eq!(summarise(&[&read]).planner("Myopic").and_then(|p| p.needs_move_fraction), None);
    Ok(())
}

#[test]
fn bodies_moved_out_of_the_way_are_written_only_where_they_differ_from_the_bodies_moved() -> Result {
    let plain = trial(vec![None, None]);
    let text = ron::to_string(&plain)?;
    assert!(!text.contains("aside") && !text.contains("blocked"), "{text}");
    let summary = summarise(&[&plain]);
    let myopic = summary.planner("Myopic").ok_or("Myopic did not run")?;
    assert_eq!((myopic.no_move_fraction, myopic.no_aside_fraction, myopic.blocking), (1.0, None, None));

    // Both tasks move two items; only the second moves one its goal does not name.
    let mut loaded = trial(vec![None, None]);
    for run in &mut loaded.planners {
        run.moved = vec![2, 2];
        run.aside = Some(vec![0, 1]);
        run.blocked = vec![Some(Blocked { counted: 3, blocking: 1 }), None];
    }
    let read: TrialRecord = ron::from_str(&ron::to_string(&loaded)?)?;
    assert_eq!(read, loaded);
    let summary = summarise(&[&read, &read]);
    let myopic = summary.planner("Myopic").ok_or("Myopic did not run")?;
    assert_eq!(myopic.no_move_fraction, 0.0);
    assert_eq!(myopic.no_aside_fraction, Some(0.5));
    assert_eq!(myopic.blocking, Some((2, 6)));
    Ok(())
}
