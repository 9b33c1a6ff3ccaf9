//! The interpreter of the IR's continuous expressions: state variables, value constructors,
//! regions, arithmetic and stdlib builtin calls, evaluated in a situation under a binding of
//! an action's (or test's, or sampler's) variables.

use atamp_compiler::ir::{self, Argument, Expression, FunctionId, ObjectId};
use atamp_geometry::{pose2, pose3, yaw_of};
use atamp_stdlib::{Context, Motion, Region, Value};
use rand_chacha::ChaCha8Rng;

use crate::error::TampError;
use crate::model::Model;
use crate::regions::{literal_region, union};
use crate::state::Situation;

/// What a variable is bound to.
#[derive(Clone, Debug, PartialEq)]
pub enum Bound {
    /// An object.
    Object(ObjectId),
    /// A continuous value drawn by a sampler.
    Value(Value),
    /// Nothing yet.
    Free,
}

/// Evaluates expressions of one model.
pub struct Interpreter<'m> {
    /// The model.
    pub model: &'m Model,
}

impl<'m> Interpreter<'m> {
    /// The interpreter of `model`.
    pub fn new(model: &'m Model) -> Interpreter<'m> {
        Interpreter { model }
    }

    /// The value of `expression` in `situation`; `motion` is the motion the action being
    /// refined has planned (what `std/path-length` measures).
    pub fn evaluate(
        &self,
        expression: &Expression,
        binding: &[Bound],
        situation: &Situation,
        rng: &mut ChaCha8Rng,
        motion: Option<&Motion>,
    ) -> Result<Value, TampError> {
        Ok(match expression {
            Expression::Number(n) => Value::Real(*n),
            Expression::Argument(argument) => self.argument(argument, binding)?,
            Expression::Function(function, arguments) => {
                let objects = self.objects(arguments, binding)?;
                self.state_value(*function, &objects, situation)?
            }
            Expression::Add(parts)
            | Expression::Multiply(parts)
            | Expression::Subtract(parts)
            | Expression::Divide(parts) => {
                let mut numbers = Vec::with_capacity(parts.len());
                for part in parts {
                    numbers.push(self.number(part, binding, situation, rng, motion)?);
                }
                Value::Real(arithmetic(expression, &numbers))
            }
            Expression::Call(name, arguments) => {
                self.call(name, arguments, binding, situation, rng, motion)?
            }
        })
    }

    /// The value of a numeric expression.
    pub fn number(
        &self,
        expression: &Expression,
        binding: &[Bound],
        situation: &Situation,
        rng: &mut ChaCha8Rng,
        motion: Option<&Motion>,
    ) -> Result<f64, TampError> {
        match self.evaluate(expression, binding, situation, rng, motion)? {
            Value::Real(x) => Ok(x),
            other => Err(TampError::model(
                format!("expected a number, the expression gave {}", other.kind_word()),
                "costs and arithmetic take numbers: `(+ 200 (std/path-length))`",
            )),
        }
    }

    /// The truth of a boolean expression.
    pub fn truth(
        &self,
        expression: &Expression,
        binding: &[Bound],
        situation: &Situation,
        rng: &mut ChaCha8Rng,
    ) -> Result<bool, TampError> {
        match self.evaluate(expression, binding, situation, rng, None)? {
            Value::Bool(b) => Ok(b),
            Value::Nothing => Ok(false),
            other => Err(TampError::model(
                format!("expected a truth value, the expression gave {}", other.kind_word()),
                "tests and `:certifies` take boolean builtins such as `std/collision-free`",
            )),
        }
    }

    /// Objects bound to arguments.
    pub fn objects(&self, arguments: &[Argument], binding: &[Bound]) -> Result<Vec<ObjectId>, TampError> {
        arguments
            .iter()
            .map(|a| match a {
                Argument::Object(o) => Ok(*o),
                Argument::Variable(slot) => match binding.get(*slot as usize) {
                    Some(Bound::Object(o)) => Ok(*o),
                    _ => Err(TampError::model(
                        format!("variable slot {slot} is not bound to an object"),
                        "state variables take objects as arguments",
                    )),
                },
            })
            .collect()
    }

    fn argument(&self, argument: &Argument, binding: &[Bound]) -> Result<Value, TampError> {
        match argument {
            Argument::Object(o) => Ok(Value::Object(self.model.name(*o).to_string())),
            Argument::Variable(slot) => match binding.get(*slot as usize) {
                Some(Bound::Object(o)) => Ok(Value::Object(self.model.name(*o).to_string())),
                Some(Bound::Value(v)) => Ok(v.clone()),
                _ => Err(TampError::model(
                    format!("variable slot {slot} is used before a sampler binds it"),
                    "bind every continuous parameter with `:sample (?p SAMPLER …)`",
                )),
            },
        }
    }

    /// A state variable's value: a pose, or a number from the scene's `:init`.
    fn state_value(
        &self,
        function: FunctionId,
        objects: &[ObjectId],
        situation: &Situation,
    ) -> Result<Value, TampError> {
        let declared = &self.model.domain.functions[function.0 as usize];
        let name = || {
            let arguments: Vec<&str> = objects.iter().map(|o| self.model.name(*o)).collect();
            format!("({} {})", declared.name, arguments.join(" "))
        };
        if let Some(value) = situation.state.get(function, objects) {
            return Ok(match declared.value {
                atamp_compiler::ir::ValueType::Pose2 | atamp_compiler::ir::ValueType::Pose3 => {
                    pose_value(declared.value.clone(), value)
                }
                atamp_compiler::ir::ValueType::Number => Value::Real(value.first().copied().unwrap_or(0.0)),
                _ => Value::Vector(value.to_vec()),
            });
        }
        for value in &self.model.scene.values {
            if value.function == function && value.arguments == objects {
                if let atamp_compiler::ir::Value::Number(n) = value.value {
                    return Ok(Value::Real(n));
                }
            }
        }
        Err(TampError::model(
            format!("{} has no value in scene `{}`", name(), self.model.scene.name),
            format!("give it one in the scene's `:init`: `(= {} …)`, or a `(:place …)`", name()),
        ))
    }

    /// The region `name` of `arguments`: a plain region, a family's case for the arguments'
    /// objects (`(inside ?c)` with `?c` the cabinet is the case `(inside cabinet)`), else the
    /// family computed for any object (`(:region (near ?o - item) (CALL …))`), its body
    /// evaluated with the family's variables bound to the arguments.
    fn region(
        &self,
        name: &str,
        arguments: &[Expression],
        binding: &[Bound],
        situation: &Situation,
        rng: &mut ChaCha8Rng,
        motion: Option<&Motion>,
    ) -> Result<Value, TampError> {
        let mut objects = Vec::with_capacity(arguments.len());
        for argument in arguments {
            match self.evaluate(argument, binding, situation, rng, motion)? {
                Value::Object(object) => objects.push(object),
                other => {
                    return Err(TampError::model(
                        format!("region `{name}` takes objects, and was given {other:?}"),
                        "pass a region family's parameters as objects",
                    ))
                }
            }
        }
        let constants: Vec<Option<String>> = objects.iter().cloned().map(Some).collect();
        let key = ir::region_case(name, &constants);
        if let Some(region) = self.model.regions.get(&key) {
            return Ok(Value::Region(region.clone()));
        }
        let computed = self.model.domain.regions.iter().find(|r| {
            r.name == name
                && r.arguments.len() == objects.len()
                && r.arguments.iter().zip(&objects).all(|(a, o)| a.as_ref().is_none_or(|c| c == o))
        });
        if let Some(ir::RegionDef { body, arguments: parameters, .. }) = computed {
            // The family's variables are its slots, in the order written; constants take none.
            let mut bound = Vec::new();
            for (parameter, object) in parameters.iter().zip(&objects) {
                if parameter.is_none() {
                    let id = self.model.object(object).ok_or_else(|| {
                        TampError::model(
                            format!("region `{key}` names no object `{object}`"),
                            "check the object's name",
                        )
                    })?;
                    bound.push(Bound::Object(id));
                }
            }
            return Ok(Value::Region(self.region_of(body, &bound, situation, rng, motion)?));
        }
        Err(TampError::model(
            format!("no region `{key}`"),
            "declare it as `(:region NAME (rect X-MIN Y-MIN X-MAX Y-MAX))` or `(box …)`, a family's case \
             as `(:region (NAME CONSTANT…) (rect …))`, or a family as `(:region (NAME ?x - TYPE) (CALL …))`",
        ))
    }

    /// The region a region's body covers, its calls evaluated under `bound`.
    fn region_of(
        &self,
        body: &ir::RegionSpec,
        bound: &[Bound],
        situation: &Situation,
        rng: &mut ChaCha8Rng,
        motion: Option<&Motion>,
    ) -> Result<Region, TampError> {
        match body {
            ir::RegionSpec::Call(call) => match self.evaluate(call, bound, situation, rng, motion)? {
                Value::Region(region) => Ok(region),
                other => Err(TampError::model(
                    format!("a region's body computed {}, not a region", other.kind_word()),
                    "compute regions with builtins that return one, such as `(std/around ?o 0.5)`",
                )),
            },
            ir::RegionSpec::Union(parts) => {
                let parts = parts.iter().map(|part| self.region_of(part, bound, situation, rng, motion));
                union(parts.collect::<Result<_, _>>()?)
            }
            literal => literal_region(literal).unwrap_or_else(|| {
                Err(TampError::model(
                    "a region literal is neither a rect nor a box",
                    "write `(rect …)` or `(box …)`",
                ))
            }),
        }
    }

    fn call(
        &self,
        name: &str,
        arguments: &[Expression],
        binding: &[Bound],
        situation: &Situation,
        rng: &mut ChaCha8Rng,
        motion: Option<&Motion>,
    ) -> Result<Value, TampError> {
        if let Some(region) = name.strip_prefix("region:") {
            return self.region(region, arguments, binding, situation, rng, motion);
        }
        if let Some(type_) = name.strip_prefix("type:") {
            return Ok(Value::Type(type_.to_string()));
        }
        if let Some(word) = name.strip_prefix("word:") {
            return Ok(Value::Word(word.to_string()));
        }
        let mut values = Vec::with_capacity(arguments.len());
        let mut options = Vec::new();
        for argument in arguments {
            if let Expression::Call(option, inner) = argument {
                if let (Some(key), [value]) = (option.strip_prefix("option:"), inner.as_slice()) {
                    options.push((key.to_string(), self.evaluate(value, binding, situation, rng, motion)?));
                    continue;
                }
            }
            values.push(self.evaluate(argument, binding, situation, rng, motion)?);
        }
        // A pose constructor's coordinates, 0 where one is missing.
        let c = |i: usize| match values.get(i) {
            Some(Value::Real(x)) => *x,
            _ => 0.0,
        };
        match name {
            "pose2" => Ok(Value::Pose2(pose2(c(0), c(1), c(2)))),
            "pose3" => Ok(Value::Pose3(pose3(c(0), c(1), c(2), c(3), c(4), c(5)))),
            _ => {
                let mut context = Context { scene: &situation.scene, rng, motion };
                Ok(atamp_stdlib::call(name, &mut context, &values, &options)?)
            }
        }
    }
}

/// The pose a state's coordinates stand for (the inverse of [`coordinates`]), 0 where one is
/// missing; a value of another type is its coordinates.
pub fn pose_value(type_: atamp_compiler::ir::ValueType, value: &[f64]) -> Value {
    let c = |i: usize| value.get(i).copied().unwrap_or(0.0);
    match type_ {
        atamp_compiler::ir::ValueType::Pose2 => Value::Pose2(pose2(c(0), c(1), c(2))),
        atamp_compiler::ir::ValueType::Pose3 => Value::Pose3(pose3(c(0), c(1), c(2), c(3), c(4), c(5))),
        _ => Value::Vector(value.to_vec()),
    }
}

/// The coordinates of a pose value, as state stores them: x, y and yaw of a `pose2`; x, y, z,
/// roll, pitch and yaw of a `pose3`, as `(pose3 …)` is written.
pub fn coordinates(value: &Value) -> Option<Vec<f64>> {
    match value {
        Value::Pose2(p) => Some(vec![p.translation.x, p.translation.y, yaw_of(p)]),
        Value::Pose3(p) => {
            let (roll, pitch, yaw) = p.rotation.euler_angles();
            let t = p.translation.vector;
            Some(vec![t.x, t.y, t.z, roll, pitch, yaw])
        }
        Value::Real(x) => Some(vec![*x]),
        Value::Conf(q) | Value::Vector(q) => Some(q.clone()),
        _ => None,
    }
}

fn arithmetic(expression: &Expression, numbers: &[f64]) -> f64 {
    match expression {
        Expression::Add(_) => numbers.iter().sum(),
        Expression::Multiply(_) => numbers.iter().product(),
        Expression::Subtract(_) => match numbers {
            [only] => -only,
            [first, rest @ ..] => first - rest.iter().sum::<f64>(),
            [] => 0.0,
        },
        Expression::Divide(_) => match numbers {
            [first, rest @ ..] => rest.iter().fold(*first, |acc, x| acc / x),
            [] => 0.0,
        },
        _ => 0.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pose3s_coordinates_are_as_written() {
        // Upright, as placements draw them, and tilted: read back as (pose3 x y z roll pitch yaw).
        for written in [[0.4, 0.9, 1.05, 0.0, 0.0, 2.5], [1.0, -2.0, 0.3, 0.2, -0.4, -1.0]] {
            let [x, y, z, roll, pitch, yaw] = written;
            let Some(read) = coordinates(&Value::Pose3(pose3(x, y, z, roll, pitch, yaw))) else {
                panic!("a pose3 has coordinates")
            };
            assert!(read.iter().zip(written).all(|(a, b)| (a - b).abs() < 1e-12), "{read:?} for {written:?}");
        }
        assert_eq!(coordinates(&Value::Pose2(pose2(1.0, 2.0, 0.5))), Some(vec![1.0, 2.0, 0.5]));
    }
}
