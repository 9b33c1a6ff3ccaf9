//! Featurisation: a situation as the graph a `(define (features …))` definition describes, in
//! plain numbers (row-major `f32` matrices and an edge index) with the signature naming its
//! columns. The learning crate turns these into tensors; nothing here links libtorch.
//!
//! Nodes are the objects of the `:nodes` variable's types and the `:include`d ones, in object id
//! order. Edges join every ordered pair of distinct nodes whose source lies in the first `:edges`
//! variable's types and target in the second's, so a symmetric relation appears in both
//! directions: a `TransformerConv` layer aggregates the messages *into* each node, and every node
//! hears from every other. Edge `k` runs from `sources[k]` to `targets[k]`, sources in node
//! order and, for each, targets in node order. Every feature is a stdlib builtin evaluated with
//! the node (slot 0) or the edge's ends (slots 0 and 1) bound, and fills the width the compiler
//! gave it: a number one column, a vector or pose its coordinates.

use atamp_compiler::ir::{self, Argument, Expression, ObjectId, VariableType};
use atamp_stdlib::Value;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::error::TampError;
use crate::interpret::{Bound, Interpreter};
use crate::model::Model;
use crate::state::Situation;

/// One named block of columns.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Column {
    /// The feature's name: its call as written, `(std/distance ?x robot)`, with ` #2`, ` #3` …
    /// after a call that appears again.
    pub name: String,
    /// How many columns it fills.
    pub width: usize,
}

/// The names and widths of a featurisation's node and edge columns, in order.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Signature {
    /// The blocks of a node row, left to right.
    pub node_features: Vec<Column>,
    /// The blocks of an edge row, left to right.
    pub edge_features: Vec<Column>,
}

impl Signature {
    /// The width of a node row.
    pub fn node_width(&self) -> usize {
        self.node_features.iter().map(|c| c.width).sum()
    }

    /// The width of an edge row.
    pub fn edge_width(&self) -> usize {
        self.edge_features.iter().map(|c| c.width).sum()
    }
}

/// A featurised situation: row-major node and edge matrices and the edge index.
#[derive(Clone, Debug, PartialEq)]
pub struct FeatureGraph {
    /// The object of each node row, in id order.
    pub nodes: Vec<ObjectId>,
    /// Columns of a node row.
    pub node_width: usize,
    /// `nodes.len() × node_width` values, row-major.
    pub node_features: Vec<f32>,
    /// Columns of an edge row.
    pub edge_width: usize,
    /// Each edge's source, a node row.
    pub sources: Vec<i64>,
    /// Each edge's target, a node row.
    pub targets: Vec<i64>,
    /// `sources.len() × edge_width` values, row-major.
    pub edge_features: Vec<f32>,
}

impl FeatureGraph {
    /// The number of edges.
    pub fn n_edges(&self) -> usize {
        self.sources.len()
    }

    /// The row of node `index`.
    pub fn node_row(&self, index: usize) -> &[f32] {
        let start = (index * self.node_width).min(self.node_features.len());
        let end = (start + self.node_width).min(self.node_features.len());
        &self.node_features[start..end]
    }

    /// The row of edge `index`.
    pub fn edge_row(&self, index: usize) -> &[f32] {
        let start = (index * self.edge_width).min(self.edge_features.len());
        let end = (start + self.edge_width).min(self.edge_features.len());
        &self.edge_features[start..end]
    }

    /// The index of the edge from node row `source` to node row `target`, if there is one.
    pub fn edge(&self, source: usize, target: usize) -> Option<usize> {
        (0..self.n_edges()).find(|&k| self.sources[k] == source as i64 && self.targets[k] == target as i64)
    }
}

/// The featurisation of `domain` called `name`, or its first when `name` is `None`.
pub fn find<'p>(
    program: &'p ir::Program,
    domain: u32,
    name: Option<&str>,
) -> Result<&'p ir::Featurisation, TampError> {
    let domain_name = program.domains.get(domain as usize).map_or("?", |d| d.name.as_str());
    let mut of_domain = program.featurisations.iter().filter(|f| f.domain == domain);
    match name {
        None => of_domain.next().ok_or_else(|| {
            TampError::model(
                format!("domain `{domain_name}` has no featurisation"),
                "add `(define (features NAME) (:domain D) (:nodes (?x - TYPE) …) (:edges (?x ?y - TYPE) …))`",
            )
        }),
        Some(name) => {
            let wanted = name.to_ascii_lowercase();
            let names: Vec<String> = of_domain.clone().map(|f| format!("`{}`", f.name)).collect();
            of_domain.find(|f| f.name == wanted).ok_or_else(|| {
                TampError::model(
                    format!("domain `{domain_name}` has no featurisation `{name}`"),
                    match names.is_empty() {
                        true => "the domain's files define no `(define (features …))`".to_string(),
                        false => format!("its featurisations are {}", names.join(", ")),
                    },
                )
            })
        }
    }
}

/// The signature of a featurisation: each feature's call as written, with its width.
pub fn signature(domain: &ir::Domain, featurisation: &ir::Featurisation) -> Signature {
    let columns = |features: &[ir::Feature], variables: &[ir::Variable]| {
        let mut columns: Vec<Column> = Vec::with_capacity(features.len());
        for feature in features {
            let call = Expression::Call(feature.builtin.clone(), feature.arguments.clone());
            let text = expression_text(&call, domain, variables);
            let repeats =
                columns.iter().filter(|c| c.name == text || c.name.starts_with(&format!("{text} #"))).count();
            let name = match repeats {
                0 => text,
                n => format!("{text} #{}", n + 1),
            };
            columns.push(Column { name, width: feature.width as usize });
        }
        columns
    };
    Signature {
        node_features: columns(&featurisation.node_features, &featurisation.node_variables),
        edge_features: columns(&featurisation.edge_features, &featurisation.edge_variables),
    }
}

/// The node objects of a featurisation in a model's scene, in id order.
pub fn node_objects(model: &Model, featurisation: &ir::Featurisation) -> Result<Vec<ObjectId>, TampError> {
    let types = match featurisation.node_variables.as_slice() {
        [] => None,
        [variable] => match &variable.type_ {
            VariableType::Objects(set) => Some(set),
            VariableType::Value(_) => {
                return Err(shape_error(
                    featurisation,
                    format!("its node variable `?{}` is not an object", variable.name),
                ))
            }
        },
        _ => {
            return Err(shape_error(
                featurisation,
                format!(
                    "`:nodes` declares {} variables, one is expected",
                    featurisation.node_variables.len()
                ),
            ))
        }
    };
    let nodes: Vec<ObjectId> = (0..model.scene.objects.len() as u32)
        .map(ObjectId)
        .filter(|o| {
            types.is_some_and(|set| model.in_types(*o, set)) || featurisation.node_include.contains(o)
        })
        .collect();
    if nodes.is_empty() {
        return Err(TampError::model(
            format!("featurisation `{}` has no nodes in scene `{}`", featurisation.name, model.scene.name),
            "give `:nodes` a variable whose type the scene has objects of, or `:include` some",
        ));
    }
    Ok(nodes)
}

/// Featurises `situation`: the node matrix, the edges and the edge matrix.
pub fn featurise(
    model: &Model,
    featurisation: &ir::Featurisation,
    situation: &Situation,
) -> Result<FeatureGraph, TampError> {
    let nodes = node_objects(model, featurisation)?;
    let edge_types = match featurisation.edge_variables.as_slice() {
        [] if featurisation.edge_features.is_empty() => None,
        [source, target] => {
            Some((object_types(featurisation, source)?, object_types(featurisation, target)?))
        }
        other => {
            return Err(shape_error(
                featurisation,
                format!("`:edges` declares {} variables, two (source and target) are expected", other.len()),
            ))
        }
    };
    let interpreter = Interpreter::new(model);
    // Features are functions of the situation; the generator only satisfies the signature.
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let signature = signature(&model.domain, featurisation);
    let node_width = featurisation.node_width as usize;
    let mut node_features = Vec::with_capacity(nodes.len() * node_width);
    for &node in &nodes {
        let binding = [Bound::Object(node)];
        for (feature, column) in featurisation.node_features.iter().zip(&signature.node_features) {
            let value = evaluate(&interpreter, feature, &binding, situation, &mut rng)?;
            fill(&mut node_features, &value, column, featurisation, model, &[node])?;
        }
    }
    let edge_width = featurisation.edge_width as usize;
    let (mut sources, mut targets, mut edge_features) = (Vec::new(), Vec::new(), Vec::new());
    if let Some((source_types, target_types)) = edge_types {
        for (i, &source) in nodes.iter().enumerate() {
            if !model.in_types(source, source_types) {
                continue;
            }
            for (j, &target) in nodes.iter().enumerate() {
                if i == j || !model.in_types(target, target_types) {
                    continue;
                }
                sources.push(i as i64);
                targets.push(j as i64);
                let binding = [Bound::Object(source), Bound::Object(target)];
                for (feature, column) in featurisation.edge_features.iter().zip(&signature.edge_features) {
                    let value = evaluate(&interpreter, feature, &binding, situation, &mut rng)?;
                    fill(&mut edge_features, &value, column, featurisation, model, &[source, target])?;
                }
            }
        }
    }
    Ok(FeatureGraph { nodes, node_width, node_features, edge_width, sources, targets, edge_features })
}

fn object_types<'f>(
    featurisation: &ir::Featurisation,
    variable: &'f ir::Variable,
) -> Result<&'f ir::TypeSet, TampError> {
    match &variable.type_ {
        VariableType::Objects(set) => Ok(set),
        VariableType::Value(_) => Err(shape_error(
            featurisation,
            format!("its edge variable `?{}` is not an object", variable.name),
        )),
    }
}

fn shape_error(featurisation: &ir::Featurisation, message: String) -> TampError {
    TampError::model(
        format!("featurisation `{}`: {message}", featurisation.name),
        "write `(:nodes (?x - TYPE) FEATURE…)` and `(:edges (?x ?y - TYPE) FEATURE…)`",
    )
}

fn evaluate(
    interpreter: &Interpreter<'_>,
    feature: &ir::Feature,
    binding: &[Bound],
    situation: &Situation,
    rng: &mut ChaCha8Rng,
) -> Result<Value, TampError> {
    let call = Expression::Call(feature.builtin.clone(), feature.arguments.clone());
    interpreter.evaluate(&call, binding, situation, rng, None)
}

/// Appends a feature's value to a row, checking that it fills exactly the feature's width.
fn fill(
    row: &mut Vec<f32>,
    value: &Value,
    column: &Column,
    featurisation: &ir::Featurisation,
    model: &Model,
    objects: &[ObjectId],
) -> Result<(), TampError> {
    let at = || objects.iter().map(|o| format!("`{}`", model.name(*o))).collect::<Vec<_>>().join(" to ");
    let numbers: Vec<f64> =
        match value {
            Value::Real(x) => vec![*x],
            Value::Bool(b) => vec![if *b { 1.0 } else { 0.0 }],
            Value::Vector(v) | Value::Conf(v) => v.clone(),
            Value::Pose2(_) => crate::interpret::coordinates(value).unwrap_or_default(),
            other => return Err(TampError::model(
                format!(
                    "feature `{}` of featurisation `{}` gave {} for {}, not numbers",
                    column.name,
                    featurisation.name,
                    other.kind_word(),
                    at()
                ),
                "features are stdlib builtins with a `:width` that give numbers, as those of `std/features`",
            )),
        };
    if numbers.len() != column.width {
        return Err(TampError::model(
            format!(
                "feature `{}` of featurisation `{}` gave {} columns for {}, but its width is {}",
                column.name,
                featurisation.name,
                numbers.len(),
                at(),
                column.width
            ),
            "the builtin's implementation disagrees with the `:width` its stdlib module declares: report it",
        ));
    }
    row.extend(numbers.iter().map(|x| *x as f32));
    Ok(())
}

/// An expression as `.atamp` text: variables by name, objects by name, options as keywords.
fn expression_text(expression: &Expression, domain: &ir::Domain, variables: &[ir::Variable]) -> String {
    let text = |e: &Expression| expression_text(e, domain, variables);
    let list = |head: &str, parts: &[Expression]| {
        let mut out = format!("({head}");
        for part in parts {
            out.push(' ');
            out.push_str(&text(part));
        }
        out.push(')');
        out
    };
    match expression {
        Expression::Number(n) => format!("{n}"),
        Expression::Argument(argument) => argument_text(argument, domain, variables),
        Expression::Function(function, arguments) => {
            let name = domain.functions.get(function.0 as usize).map_or("?", |f| f.name.as_str());
            let mut out = format!("({name}");
            for argument in arguments {
                out.push(' ');
                out.push_str(&argument_text(argument, domain, variables));
            }
            out.push(')');
            out
        }
        Expression::Add(parts) => list("+", parts),
        Expression::Subtract(parts) => list("-", parts),
        Expression::Multiply(parts) => list("*", parts),
        Expression::Divide(parts) => list("/", parts),
        Expression::Call(name, arguments) => {
            for prefix in ["type:", "word:", "region:"] {
                if let Some(word) = name.strip_prefix(prefix) {
                    // A region family's call keeps its arguments: `(inside ?c)`.
                    return if arguments.is_empty() { word.to_string() } else { list(word, arguments) };
                }
            }
            if let (Some(key), [value]) = (name.strip_prefix("option:"), arguments.as_slice()) {
                return format!(":{key} {}", text(value));
            }
            list(name, arguments)
        }
    }
}

fn argument_text(argument: &Argument, domain: &ir::Domain, variables: &[ir::Variable]) -> String {
    match argument {
        Argument::Variable(slot) => {
            variables.get(*slot as usize).map_or_else(|| format!("?{slot}"), |v| format!("?{}", v.name))
        }
        Argument::Object(object) => domain
            .constants
            .get(object.0 as usize)
            .map_or_else(|| format!("#{}", object.0), |c| c.name.clone()),
    }
}
