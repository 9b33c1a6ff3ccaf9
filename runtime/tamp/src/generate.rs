//! Random scenes from a scene's `(:place …)` forms: each placed object's value is drawn until
//! it certifies, objects in id order, so that every body placed sees the ones before it. The
//! scene seed alone decides the result.

use atamp_compiler::ir::{Argument, ObjectId, VariableType};
use atamp_stdlib::Settings;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::error::TampError;
use crate::interpret::{coordinates, Bound, Interpreter};
use crate::model::Model;
use crate::state::{ContinuousState, Situation};

/// Where a scene starts: drawn from `seed` when it places bodies at random (a generator), else
/// its explicit values alone.
pub fn start(model: &Model, seed: u64, settings: &Settings) -> Result<Situation, TampError> {
    if model.scene.placements.is_empty() {
        Situation::new(model, ContinuousState::from_scene(&model.scene, &model.domain), settings)
    } else {
        generate(model, seed, settings)
    }
}

/// The scene's explicit values, with every placement drawn from `seed`.
pub fn generate(model: &Model, seed: u64, settings: &Settings) -> Result<Situation, TampError> {
    let mut situation =
        Situation::new(model, ContinuousState::from_scene(&model.scene, &model.domain), settings)?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let interpreter = Interpreter::new(model);
    for placement in &model.scene.placements {
        let Some((function, arguments)) = &placement.state else { continue };
        for binding in bindings(model, &placement.variables) {
            let objects = interpreter.objects(arguments, &binding)?;
            let mut placed = false;
            // `:attempts 0` still draws once: a placement never leaves a body without a value.
            let attempts = placement.attempts.max(1);
            for _ in 0..attempts {
                let drawn = interpreter.evaluate(&placement.draw, &binding, &situation, &mut rng, None)?;
                let value = coordinates(&drawn).ok_or_else(|| {
                    TampError::model(
                        format!("a placement's `:draw` gave {}, not a value", drawn.kind_word()),
                        "draw poses with a sampler such as `(std/uniform-pose floor)`",
                    )
                })?;
                situation.assign(model, *function, &objects, value)?;
                let certified = match &placement.certifies {
                    Some(certifies) => interpreter.truth(certifies, &binding, &situation, &mut rng)?,
                    None => true,
                };
                if certified {
                    placed = true;
                    break;
                }
            }
            if !placed {
                let names: Vec<&str> = objects.iter().map(|o| model.name(*o)).collect();
                return Err(TampError::model(
                    format!(
                        "scene `{}`: no draw for {} certified in {attempts} attempt{}",
                        model.scene.name,
                        names.join(" "),
                        if attempts == 1 { "" } else { "s" }
                    ),
                    "give the placement more `:attempts`, a larger region, or fewer or smaller bodies",
                ));
            }
        }
    }
    Ok(situation)
}

/// Every binding of a placement's variables to objects of their types, in id order.
fn bindings(model: &Model, variables: &[atamp_compiler::ir::Variable]) -> Vec<Vec<Bound>> {
    let mut out = vec![Vec::new()];
    for variable in variables {
        let objects: Vec<ObjectId> = match &variable.type_ {
            VariableType::Objects(set) => model.objects_in(set),
            VariableType::Value(_) => Vec::new(),
        };
        out = out
            .into_iter()
            .flat_map(|partial| {
                objects.iter().map(move |o| {
                    let mut extended = partial.clone();
                    extended.push(Bound::Object(*o));
                    extended
                })
            })
            .collect();
    }
    out
}

/// The object an argument names under a binding, if it names one.
pub fn bound_object(argument: &Argument, binding: &[Bound]) -> Option<ObjectId> {
    match argument {
        Argument::Object(o) => Some(*o),
        Argument::Variable(slot) => match binding.get(*slot as usize) {
            Some(Bound::Object(o)) => Some(*o),
            _ => None,
        },
    }
}
