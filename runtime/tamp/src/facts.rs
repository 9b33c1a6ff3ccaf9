//! The truth of one atom of an observed or tested predicate where a situation stands, by the
//! body the domain gives it: what measures of a plan's end state ask (after loading the
//! cabinet, which items stand in front of another's grasp) without grounding a task.

use atamp_compiler::ir::ObjectId;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::error::TampError;
use crate::interpret::{Bound, Interpreter};
use crate::model::Model;
use crate::state::Situation;

/// An atom written as a domain's user writes one, `(obstructs mug1 bowl2)`, resolved.
#[derive(Clone, Debug, PartialEq)]
pub struct Atom {
    /// Index of its predicate's `(:observe …)` or `(:test …)` in the domain.
    definition: Definition,
    /// Its arguments.
    pub arguments: Vec<ObjectId>,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Definition {
    Observed(usize),
    Tested(usize),
}

impl Atom {
    /// The atom of predicate `name` over `arguments`, if the predicate is observed or tested
    /// and takes that many arguments.
    pub fn new(model: &Model, name: &str, arguments: Vec<ObjectId>) -> Result<Atom, TampError> {
        let predicate = model.domain.predicates.iter().position(|p| p.name == name).ok_or_else(|| {
            TampError::model(
                format!("domain `{}` has no predicate `{name}`", model.domain.name),
                "name one of its `(:observe …)` or `(:test …)` predicates",
            )
        })?;
        let find = |defs: &[atamp_compiler::ir::TestDef]| {
            defs.iter().position(|d| d.predicate.0 as usize == predicate)
        };
        let definition = match (find(&model.domain.observations), find(&model.domain.tests)) {
            (Some(i), _) => Definition::Observed(i),
            (None, Some(i)) => Definition::Tested(i),
            (None, None) => {
                return Err(TampError::model(
                    format!(
                        "`{name}` is neither observed nor tested: nothing decides it from where bodies are"
                    ),
                    "name a predicate the domain defines with `(:observe …)` or `(:test …)`",
                ))
            }
        };
        let wanted = model.domain.predicates[predicate].parameters.len();
        if arguments.len() != wanted {
            return Err(TampError::model(
                format!("`{name}` takes {wanted} arguments, not {}", arguments.len()),
                "give one object per parameter",
            ));
        }
        Ok(Atom { definition, arguments })
    }

    /// Whether the atom holds in `situation`; a test that draws (IK restarts) draws from `seed`.
    pub fn holds(&self, model: &Model, situation: &Situation, seed: u64) -> Result<bool, TampError> {
        let definition = match self.definition {
            Definition::Observed(i) => &model.domain.observations[i],
            Definition::Tested(i) => &model.domain.tests[i],
        };
        let mut binding = vec![Bound::Free; definition.variables.len()];
        for (slot, object) in self.arguments.iter().enumerate() {
            binding[slot] = Bound::Object(*object);
        }
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        Interpreter::new(model).truth(&definition.body, &binding, situation, &mut rng)
    }
}
