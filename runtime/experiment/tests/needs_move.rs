//! The share of tasks that geometry alone demanded a block moved for: recorded per task in each
//! planner's run, summarised over the tasks the question applies to, absent (not zero) for
//! trials recorded before it was.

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
