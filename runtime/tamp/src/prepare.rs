//! Preparation (the paper's Algorithm 2): before any task arrives, simulated annealing over the
//! scene's movable bodies towards a state of low estimated anticipatory cost. A neighbour moves
//! one movable body by a bounded step to a pose free of every other body and inside what the
//! scene's generator could have drawn (`support.rs`; the robot stays where it is); in a spatial
//! scene it sets the body down afresh by the generator's own draw, certified as the generator
//! certifies it. It is accepted when it lowers the estimate, or with probability e^(−Δ/T) otherwise,
//! the temperature falling by a constant factor each iteration. The best state visited wins. As
//! in the paper, the effort of carrying out the preparation is not counted: the prepared state
//! is where the task sequence starts.

use atamp_compiler::ir::ObjectId;
use atamp_geometry::pose2;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::error::TampError;
use crate::model::Model;
use crate::state::{ContinuousState, Situation};

mod support;

use support::Support;

/// How the annealing runs.
#[derive(Clone, Debug)]
pub struct AnnealOptions {
    /// Iterations (proposals).
    pub iterations: usize,
    /// The temperature of the first iteration.
    pub initial_temperature: f64,
    /// The factor the temperature is multiplied by after each iteration.
    pub cooling: f64,
    /// The largest displacement of a body in one proposal, along x and along y (m).
    pub step: f64,
    /// The largest turn of a body in one proposal (rad).
    pub turn: f64,
    /// Draws for a free neighbour before an iteration passes without a proposal.
    pub attempts: usize,
}

impl Default for AnnealOptions {
    fn default() -> Self {
        AnnealOptions {
            iterations: 5000,
            initial_temperature: 1000.0,
            cooling: 0.95,
            step: 0.5,
            turn: std::f64::consts::FRAC_PI_4,
            attempts: 32,
        }
    }
}

/// What preparation found.
#[derive(Clone, Debug)]
pub struct Prepared {
    /// The best state visited.
    pub state: ContinuousState,
    /// Its estimated anticipatory cost.
    pub value: f64,
    /// The start state's.
    pub start_value: f64,
    /// Proposals accepted.
    pub accepted: usize,
    /// The best value after each iteration.
    pub best_trace: Vec<f64>,
}

/// Anneals from `start`; `estimate` gives a situation's estimated anticipatory cost.
pub fn prepare(
    model: &Model,
    start: &Situation,
    options: &AnnealOptions,
    seed: u64,
    estimate: &mut dyn FnMut(&Situation) -> Result<f64, TampError>,
) -> Result<Prepared, TampError> {
    let movable: Vec<ObjectId> = (0..model.scene.objects.len() as u32)
        .map(ObjectId)
        .filter(|o| model.movable[o.0 as usize] && (start.body(*o).is_some() || start.solid(*o).is_some()))
        .collect();
    if movable.is_empty() {
        return Err(TampError::model(
            format!("scene `{}` has no movable body to prepare", model.scene.name),
            "preparation moves bodies whose pose an action assigns, as NAMO's blocks",
        ));
    }
    let supports = movable.iter().map(|o| Support::of(model, *o, start)).collect::<Result<Vec<_>, _>>()?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut current = start.clone();
    let mut current_value = estimate(&current)?;
    let start_value = current_value;
    let (mut best, mut best_value) = (current.state.clone(), current_value);
    let mut temperature = options.initial_temperature;
    let (mut accepted, mut best_trace) = (0, Vec::with_capacity(options.iterations));
    for _ in 0..options.iterations {
        if let Some(neighbour) = neighbour(model, &current, &movable, &supports, options, &mut rng)? {
            let value = estimate(&neighbour)?;
            let delta = value - current_value;
            let accept = delta <= 0.0
                || (temperature > 0.0 && rng.random_range(0.0..1.0) < (-delta / temperature).exp());
            if accept {
                (current, current_value) = (neighbour, value);
                accepted += 1;
                if current_value < best_value {
                    (best, best_value) = (current.state.clone(), current_value);
                }
            }
        }
        temperature *= options.cooling;
        best_trace.push(best_value);
    }
    Ok(Prepared { state: best, value: best_value, start_value, accepted, best_trace })
}

/// One movable body moved by a bounded random step to a free pose its placement rule admits
/// (`supports[i]` is `movable[i]`'s), if a draw finds one.
fn neighbour(
    model: &Model,
    current: &Situation,
    movable: &[ObjectId],
    supports: &[Option<Support<'_>>],
    options: &AnnealOptions,
    rng: &mut ChaCha8Rng,
) -> Result<Option<Situation>, TampError> {
    let index = rng.random_range(0..movable.len());
    let (object, support) = (movable[index], supports.get(index).and_then(Option::as_ref));
    if model.spatial {
        // A body in space is set down afresh where the scene's generator could have put it:
        // a random step of a pose3 would leave it floating or sunk into its shelf.
        let Some(support) = support else { return Ok(None) };
        for _ in 0..options.attempts.max(1) {
            if let Some(next) = support.redraw(model, object, current, rng)? {
                return Ok(Some(next));
            }
        }
        return Ok(None);
    }
    let (Some(id), Some(pose)) = (current.body(object), current.state.get(model.pose, &[object])) else {
        return Ok(None);
    };
    let world = &current.scene.planar;
    let probe = &world.body(id)?.probe;
    for _ in 0..options.attempts.max(1) {
        let candidate = vec![
            pose[0] + rng.random_range(-options.step..=options.step),
            pose[1] + rng.random_range(-options.step..=options.step),
            pose.get(2).copied().unwrap_or(0.0) + rng.random_range(-options.turn..=options.turn),
        ];
        let at = pose2(candidate[0], candidate[1], candidate[2]);
        // Free of every other body, walls and robot included, by the motion checks' contact distance.
        if world.within(probe, &at, atamp_motion::se2::CONTACT, |other, _| other != id)?.is_empty() {
            let mut next = current.clone();
            next.assign(model, model.pose, &[object], candidate.clone())?;
            match support {
                Some(support) if !support.admits(model, object, &next, &candidate, rng)? => continue,
                _ => return Ok(Some(next)),
            }
        }
    }
    Ok(None)
}

/// A scene file holding `state`: the scene's objects and facts, every value explicit, named
/// `name`, with `comment` lines above it.
pub fn scene_text(model: &Model, state: &ContinuousState, name: &str, comment: &[String]) -> String {
    let mut text = String::new();
    for line in comment {
        text.push_str(&format!(";; {line}\n"));
    }
    text.push_str(&format!("(define (scene {name})\n  (:domain {})\n", model.domain.name));
    let constants = model.domain.constants.len();
    let mut groups: Vec<(String, Vec<&str>)> = Vec::new();
    for object in model.scene.objects.iter().skip(constants) {
        let type_ = model.type_name(object.type_).to_string();
        match groups.last_mut() {
            Some((t, names)) if *t == type_ => names.push(&object.name),
            _ => groups.push((type_, vec![&object.name])),
        }
    }
    if !groups.is_empty() {
        let listed: Vec<String> =
            groups.iter().map(|(t, names)| format!("{} - {t}", names.join(" "))).collect();
        text.push_str(&format!("  (:objects {})\n", listed.join(" ")));
    }
    text.push_str("  (:init");
    // Observed facts are left out: each task observes them where the prepared scene has
    // things.
    for atom in model.scene.init.iter().filter(|a| !model.domain.is_observed(a.predicate)) {
        let mut words = vec![model.domain.predicates[atom.predicate.0 as usize].name.clone()];
        words.extend(atom.arguments.iter().map(|o| model.name(*o).to_string()));
        text.push_str(&format!("\n    ({})", words.join(" ")));
    }
    for value in state.named(model) {
        let head = std::iter::once(value.function.clone())
            .chain(value.arguments.iter().cloned())
            .collect::<Vec<_>>();
        let numbers: Vec<String> = value.value.iter().map(|x| format!("{x}")).collect();
        let spatial = model
            .domain
            .functions
            .iter()
            .any(|f| f.name == value.function && f.value == atamp_compiler::ir::ValueType::Pose3);
        let written = match numbers.as_slice() {
            [one] => one.clone(),
            _ => format!("({} {})", if spatial { "pose3" } else { "pose2" }, numbers.join(" ")),
        };
        text.push_str(&format!("\n    (= ({}) {written})", head.join(" ")));
    }
    text.push_str("))\n");
    text
}
