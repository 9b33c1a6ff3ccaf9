//! What an action means for the continuous state, shared by refinement and by the validator
//! that re-checks its plans: whether its sampled values certify in a situation, and what its
//! continuous effects assign.

use atamp_compiler::ground::Operator;
use atamp_compiler::ir::{Action, Argument, Assignment, Change, Condition, VariableType};
use atamp_stdlib::Motion;
use rand_chacha::ChaCha8Rng;

use crate::error::TampError;
use crate::interpret::{coordinates, Bound, Interpreter};
use crate::state::Situation;

/// The binding of an action's variables a ground operator fixes: its discrete parameters.
pub fn operator_binding(action: &Action, operator: &Operator) -> Vec<Bound> {
    let mut binding = vec![Bound::Free; action.variables.len()];
    let mut objects = operator.arguments.iter();
    for (slot, variable) in action.variables.iter().take(action.parameters as usize).enumerate() {
        if let VariableType::Objects(_) = variable.type_ {
            if let Some(o) = objects.next() {
                binding[slot] = Bound::Object(*o);
            }
        }
    }
    binding
}

/// A sampler's own binding for one `:sample` use: its inputs from the action's binding, then
/// its outputs.
pub fn sampler_binding(
    interpreter: &Interpreter<'_>,
    action: &Action,
    sample: usize,
    binding: &[Bound],
) -> Vec<Bound> {
    let sample = &action.samples[sample];
    let sampler = &interpreter.model.domain.samplers[sample.sampler as usize];
    let mut own = vec![Bound::Free; sampler.variables.len()];
    for (slot, argument) in sample.arguments.iter().enumerate() {
        own[slot] = match argument {
            Argument::Object(o) => Bound::Object(*o),
            Argument::Variable(v) => binding.get(*v as usize).cloned().unwrap_or(Bound::Free),
        };
    }
    for (k, output) in sample.outputs.iter().enumerate() {
        own[sampler.inputs as usize + k] = binding.get(*output as usize).cloned().unwrap_or(Bound::Free);
    }
    own
}

/// Whether every sampled value of `binding` satisfies its sampler's `:certifies` in
/// `situation`.
pub fn certified(
    interpreter: &Interpreter<'_>,
    action: &Action,
    binding: &[Bound],
    situation: &Situation,
    rng: &mut ChaCha8Rng,
) -> Result<bool, TampError> {
    for (index, sample) in action.samples.iter().enumerate() {
        let sampler = &interpreter.model.domain.samplers[sample.sampler as usize];
        let Some(certifies) = &sampler.certifies else { continue };
        let own = sampler_binding(interpreter, action, index, binding);
        if !interpreter.truth(certifies, &own, situation, rng)? {
            return Ok(false);
        }
    }
    Ok(true)
}

/// Applies the action's continuous effects to `situation`; values are computed in it too.
pub fn apply_continuous_effects(
    interpreter: &Interpreter<'_>,
    action: &Action,
    binding: &[Bound],
    situation: &mut Situation,
    rng: &mut ChaCha8Rng,
    motion: Option<&Motion>,
) -> Result<(), TampError> {
    let model = interpreter.model;
    for effect in &action.effects {
        let Change::Assign { operator, function, arguments, value } = &effect.change else { continue };
        if !model.domain.functions[function.0 as usize].continuous {
            continue;
        }
        if *operator != Assignment::Assign || !effect.forall.is_empty() || effect.condition != Condition::True
        {
            return Err(TampError::model(
                format!(
                    "action `{}` changes continuous state with a quantified, conditional or relative effect",
                    action.name
                ),
                "write continuous effects as plain `(assign (pose ?o) ?p)`",
            ));
        }
        let targets = interpreter.objects(arguments, binding)?;
        let value = interpreter.evaluate(value, binding, situation, rng, motion)?;
        let coordinates = coordinates(&value).ok_or_else(|| {
            TampError::model("a continuous effect assigns no value", "assign a pose: `(assign (pose ?o) ?p)`")
        })?;
        situation.assign(model, *function, &targets, coordinates)?;
    }
    Ok(())
}
