//! Where preparation may put a body: inside what the scene's generator draws from. A neighbour
//! state outside that support is one the estimator never saw in training, and annealing against
//! a learnt estimate finds such states first (blocks pressed against walls where the generator
//! never puts one, estimated below anything true). The rule is the scene's own `(:place …)`
//! form: the body's reference point in the region its `(std/uniform-pose REGION)` draws from,
//! and its `:certifies` condition true.

use atamp_compiler::ir::{Argument, Expression, ObjectId, Placement, VariableType};
use atamp_stdlib::{Region, Value};
use nalgebra::{Point2, Point3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::error::TampError;
use crate::interpret::{coordinates, Bound, Interpreter};
use crate::model::Model;
use crate::state::Situation;

/// The sampler whose region bounds a placement's support.
const UNIFORM_POSE: &str = "std/uniform-pose";

/// The placement rule of one body.
pub struct Support<'m> {
    placement: &'m Placement,
    region: Option<Region>,
}

impl<'m> Support<'m> {
    /// The rule of `object`: the scene's one-variable placement of its pose that covers it, if
    /// there is one (a fixed scene has none, and then only freedom from collision bounds a move).
    pub fn of(
        model: &'m Model,
        object: ObjectId,
        start: &Situation,
    ) -> Result<Option<Support<'m>>, TampError> {
        let Some(placement) = model.scene.placements.iter().find(|p| places(model, p, object)) else {
            return Ok(None);
        };
        let region = match &placement.draw {
            Expression::Call(name, arguments) if name == UNIFORM_POSE && arguments.len() == 1 => {
                // A region is a value of the scene, not a draw: the seed is never used.
                let mut rng = ChaCha8Rng::seed_from_u64(0);
                let binding = [Bound::Object(object)];
                match Interpreter::new(model).evaluate(&arguments[0], &binding, start, &mut rng, None)? {
                    Value::Region(region) => Some(region),
                    _ => None,
                }
            }
            _ => None,
        };
        Ok(Some(Support { placement, region }))
    }

    /// Whether `object` at `pose` (its coordinates, already assigned in `situation`) is where
    /// its placement could have put it.
    pub fn admits(
        &self,
        model: &Model,
        object: ObjectId,
        situation: &Situation,
        pose: &[f64],
        rng: &mut ChaCha8Rng,
    ) -> Result<bool, TampError> {
        let inside = match (&self.region, pose) {
            (Some(Region::Planar(region)), [x, y, ..]) => region.contains_point(&Point2::new(*x, *y)),
            (Some(Region::Spatial(region)), [x, y, z, ..]) => region.contains_point(&Point3::new(*x, *y, *z)),
            _ => true,
        };
        if !inside {
            return Ok(false);
        }
        match &self.placement.certifies {
            Some(certifies) => {
                Interpreter::new(model).truth(certifies, &[Bound::Object(object)], situation, rng)
            }
            None => Ok(true),
        }
    }
}

impl Support<'_> {
    /// `situation` with `object` set down afresh by its placement's draw, if the draw gives a
    /// pose its `:certifies` condition holds for there.
    pub fn redraw(
        &self,
        model: &Model,
        object: ObjectId,
        situation: &Situation,
        rng: &mut ChaCha8Rng,
    ) -> Result<Option<Situation>, TampError> {
        let interpreter = Interpreter::new(model);
        let binding = [Bound::Object(object)];
        let value = interpreter.evaluate(&self.placement.draw, &binding, situation, rng, None)?;
        let Some(pose) = coordinates(&value) else { return Ok(None) };
        let mut next = situation.clone();
        next.assign(model, model.pose, &[object], pose)?;
        let certified = match &self.placement.certifies {
            Some(certifies) => interpreter.truth(certifies, &binding, &next, rng)?,
            None => true,
        };
        Ok(certified.then_some(next))
    }
}

/// Whether `placement` draws `object`'s pose: one variable whose type holds the object, and the
/// placed value `(pose ?b)` of that variable.
fn places(model: &Model, placement: &Placement, object: ObjectId) -> bool {
    let [variable] = placement.variables.as_slice() else { return false };
    let VariableType::Objects(types) = &variable.type_ else { return false };
    let poses_it = matches!(&placement.state, Some((function, arguments))
        if *function == model.pose && arguments.as_slice() == [Argument::Variable(0)]);
    poses_it && model.objects_in(types).contains(&object)
}
