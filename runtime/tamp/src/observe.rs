//! Observed predicates: fluents whose truth at the start of every task is computed from the
//! continuous state (`(:observe (in ?i ?c) (std/inside ?i (inside ?c)))`), so that a generated
//! scene, and each task of a sequence, starts with facts that agree with where things are.
//! Grounding sees every atom of an observed predicate as possible; each solve and each
//! validation sets the initial state's facts of them by observing its start.

use atamp_compiler::ground::GroundTask;
use atamp_compiler::ir::{self, ObjectId};
use atamp_search::{SearchTask, State};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::error::TampError;
use crate::interpret::{Bound, Interpreter};
use crate::model::Model;
use crate::state::Situation;

/// The scene's `:init` for grounding: its facts of unobserved predicates, and every atom of
/// each observed predicate over the scene's objects of its parameters' types (which the start
/// of each task decides).
pub fn grounding_init(model: &Model) -> Vec<ir::GroundAtom> {
    let mut init: Vec<ir::GroundAtom> =
        model.scene.init.iter().filter(|a| !model.domain.is_observed(a.predicate)).cloned().collect();
    for observation in &model.domain.observations {
        let parameters = &model.domain.predicates[observation.predicate.0 as usize].parameters;
        let mut tuples: Vec<Vec<ObjectId>> = vec![Vec::new()];
        for set in parameters {
            let objects = model.objects_in(set);
            tuples = tuples
                .into_iter()
                .flat_map(|tuple| {
                    objects.iter().map(move |o| {
                        let mut longer = tuple.clone();
                        longer.push(*o);
                        longer
                    })
                })
                .collect();
        }
        init.extend(
            tuples
                .into_iter()
                .map(|arguments| ir::GroundAtom { predicate: observation.predicate, arguments }),
        );
    }
    init
}

/// The initial state of `ground` where the task starts in `situation`: the ground task's
/// initial facts, with every fact of an observed predicate set to what its observation finds,
/// and the derived facts that follow.
pub fn observed_initial_state(
    model: &Model,
    ground: &GroundTask,
    search: &SearchTask<'_>,
    situation: &Situation,
) -> Result<State, TampError> {
    let mut state = search.initial_state();
    if model.domain.observations.is_empty() {
        return Ok(state);
    }
    let interpreter = Interpreter::new(model);
    // Observations are geometric questions that draw nothing; a fixed stream keeps them
    // deterministic all the same.
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    for (index, fact) in ground.facts.iter().enumerate() {
        let Some(observation) = model.domain.observations.iter().find(|o| o.predicate == fact.predicate)
        else {
            continue;
        };
        let mut binding = vec![Bound::Free; observation.variables.len()];
        for (slot, object) in fact.arguments.iter().enumerate() {
            binding[slot] = Bound::Object(*object);
        }
        let holds = interpreter.truth(&observation.body, &binding, situation, &mut rng)?;
        state.set(atamp_compiler::ground::FactId(index as u32), holds);
    }
    search.derive(&mut state);
    Ok(state)
}
