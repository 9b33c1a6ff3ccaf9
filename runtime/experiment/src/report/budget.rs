//! What the wall time is made of: each stage's time per unit of its work, as one thread's time,
//! and whether the whole run fit the pipeline's budget. A run over its budget then says where
//! the time went, from its own figures.

use std::fmt::Write;

use crate::evaluate::PLANNERS;
use crate::schema::Pipeline;
use crate::store::StageTimes;

/// The paragraph after the wall-time table; nothing when no stage was timed here.
pub(super) fn time_per_unit(text: &mut String, pipeline: &Pipeline, stages: &StageTimes) {
    let threads = stages.threads.max(1) as f64;
    // One thread's milliseconds per unit: the stage's seconds on `threads` threads.
    let per = |seconds: f64, units: f64| seconds * threads * 1000.0 / units.max(1.0);
    let (d, e) = (&pipeline.datagen, &pipeline.eval);
    let mut units = Vec::new();
    if stages.datagen_s > 0.0 {
        units.push(format!(
            "{:.0} ms a labelled state ({} states, each task's cost the best of {} candidate plans)",
            per(stages.datagen_s, d.states as f64),
            d.states,
            d.candidates
        ));
    }
    if let (Some(check), true) = (&d.check, stages.label_check_s > 0.0) {
        units.push(format!(
            "{:.0} ms a state labelled again ({} states, {} candidates a task)",
            per(stages.label_check_s, check.states as f64),
            check.states,
            check.candidates
        ));
    }
    if stages.eval_s > 0.0 {
        let tasks = e.trials as f64 * e.tasks as f64;
        units.push(format!(
            "{:.0} ms a task of a trial (its {} planners' decisions of {} candidates each, and its \
             share of the trial's preparation of {} iterations, where both prepared planners start)",
            per(stages.eval_s, tasks),
            PLANNERS.len(),
            e.candidates,
            e.iterations
        ));
    }
    if units.is_empty() {
        return;
    }
    let _ = writeln!(text, "As one thread's time per unit of work: {}.\n", units.join("; "));
    let Some(budget) = pipeline.budget_s else { return };
    let all = stages.datagen_s + stages.label_check_s + stages.train_s + stages.eval_s;
    let (largest, largest_s) = [
        ("datagen", stages.datagen_s),
        ("the label check", stages.label_check_s),
        ("training", stages.train_s),
        ("the evaluation", stages.eval_s),
    ]
    .into_iter()
    .fold(("", 0.0), |best, stage| if stage.1 > best.1 { stage } else { best });
    let verdict = if all <= budget {
        format!("this run took {all:.0} s, within it")
    } else {
        format!(
            "this run took {all:.0} s, {:.1}× the budget: missed. The largest stage, {largest}, \
             took {largest_s:.0} s, {:.0}% of the run",
            all / budget,
            100.0 * largest_s / all
        )
    };
    let _ = writeln!(text, "The pipeline's budget is {budget:.0} s: {verdict}.\n");
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::schema::{DatagenStage, EvalStage, LabelCheckStage, TrainStage};

    fn pipeline(budget_s: Option<f64>) -> Pipeline {
        Pipeline {
            out: "results".into(),
            report: "RESULTS.md".into(),
            datagen: DatagenStage {
                states: 1000,
                candidates: 10,
                retries: 0,
                seed: 0,
                check: Some(LabelCheckStage { states: 50, candidates: 100 }),
            },
            train: TrainStage { epochs: 10, seed: 0 },
            eval: EvalStage {
                trials: 10,
                tasks: 20,
                candidates: 100,
                iterations: 5000,
                scene_seed: 0,
                seed: 0,
                exact_labels: 0,
            },
            budget_s,
        }
    }

    fn stages() -> StageTimes {
        StageTimes {
            datagen_s: 100.0,
            train_s: 10.0,
            eval_s: 40.0,
            label_check_s: 50.0,
            threads: 2,
            cores: 2,
        }
    }

    #[test]
    fn a_run_over_its_budget_says_so_and_names_its_largest_stage() {
        let mut text = String::new();
        time_per_unit(&mut text, &pipeline(Some(100.0)), &stages());
        // 100 s on 2 threads over 1000 states: 200 ms of one thread a state.
        assert!(text.contains("200 ms a labelled state (1000 states"), "{text}");
        assert!(text.contains("2000 ms a state labelled again (50 states, 100 candidates"), "{text}");
        // 40 s on 2 threads over 10 × 20 tasks.
        assert!(text.contains("400 ms a task of a trial (its 4 planners'"), "{text}");
        assert!(text.contains("budget is 100 s: this run took 200 s, 2.0× the budget: missed"), "{text}");
        assert!(text.contains("The largest stage, datagen, took 100 s, 50% of the run"), "{text}");
    }

    #[test]
    fn a_run_within_its_budget_or_with_none_names_no_miss() {
        let mut within = String::new();
        time_per_unit(&mut within, &pipeline(Some(300.0)), &stages());
        assert!(within.contains("this run took 200 s, within it"), "{within}");
        let mut unbudgeted = String::new();
        time_per_unit(&mut unbudgeted, &pipeline(None), &stages());
        assert!(unbudgeted.contains("ms a labelled state") && !unbudgeted.contains("budget"), "{unbudgeted}");
        // A run timed elsewhere (in shards) has nothing to divide.
        let mut untimed = String::new();
        time_per_unit(
            &mut untimed,
            &pipeline(Some(100.0)),
            &StageTimes { threads: 2, cores: 0, ..Default::default() },
        );
        assert!(untimed.is_empty(), "{untimed}");
    }
}
