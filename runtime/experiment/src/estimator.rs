//! The trained estimator behind `atamp-tamp`'s estimate callbacks, the one place its featurised
//! graphs meet the estimator's: converting graphs and signatures, loading a model file for a
//! domain's featurisation, and the estimates Algorithm 1 and preparation ask for, all on the
//! plain-Rust forward pass (no libtorch).

use std::path::Path;

use atamp_compiler::ir::{self, Program};
use atamp_estimator::{CompiledEstimator, EstimatorError, FeatureSignature, Graph};
use atamp_tamp::featurise::{self, FeatureGraph, Signature};
use atamp_tamp::{ContinuousState, Model, Options, Situation, TampError, TampPlan};

/// A featurised situation as `atamp-learn` takes it.
pub fn learn_graph(graph: FeatureGraph, label: f64) -> Result<Graph, EstimatorError> {
    Graph::new(
        graph.node_width,
        graph.node_features,
        graph.edge_width,
        [graph.sources, graph.targets],
        graph.edge_features,
        label,
    )
}

/// A featurisation's signature as model files record it.
pub fn learn_signature(signature: &Signature) -> FeatureSignature {
    let features = |columns: &[featurise::Column]| {
        columns.iter().map(|c| atamp_estimator::Feature::new(c.name.clone(), c.width)).collect()
    };
    FeatureSignature::new(features(&signature.node_features), features(&signature.edge_features))
}

/// A model file loaded for a domain's featurisation: what `--anticipatory` estimates with.
pub struct Anticipation<'p> {
    estimator: CompiledEstimator,
    featurisation: &'p ir::Featurisation,
}

impl<'p> Anticipation<'p> {
    /// Loads `path`, checking its signature against the domain's featurisation (the first of
    /// the domain, or `name`): a mismatch names the differing feature.
    pub fn load(
        program: &'p Program,
        model: &Model,
        path: &Path,
        name: Option<&str>,
    ) -> Result<Anticipation<'p>, TampError> {
        let domain = program.domains.iter().position(|d| d.name == model.domain.name).unwrap_or(0) as u32;
        let featurisation = featurise::find(program, domain, name)?;
        let expected = learn_signature(&featurise::signature(&model.domain, featurisation));
        let estimator = CompiledEstimator::load(path, &expected).map_err(|error| {
            TampError::model(
                // The estimator's error names the file already.
                error.to_string(),
                "train a model on this domain's featurisation: `atamp train DATA --domain DOMAIN --out MODEL`",
            )
        })?;
        if let Some(trained) = estimator.origin().domain.as_deref().filter(|d| *d != model.domain.name) {
            return Err(TampError::model(
                format!(
                    "model file {} was trained for domain `{trained}`, not `{}`",
                    path.display(),
                    model.domain.name
                ),
                "train a model on this domain: `atamp train DATA --domain DOMAIN --out MODEL`",
            ));
        }
        Ok(Anticipation { estimator, featurisation })
    }

    /// The estimated future cost of each plan's final state. Candidates often end in the same
    /// state (every candidate of a task that moves nothing does): each distinct state is
    /// featurised and estimated once.
    pub fn estimate(&self, model: &Model, plans: &[TampPlan]) -> Result<Vec<f64>, TampError> {
        let settings = Options::default().settings;
        let mut distinct: Vec<&ContinuousState> = Vec::new();
        let mut which = Vec::with_capacity(plans.len());
        for plan in plans {
            match distinct.iter().position(|state| **state == plan.end) {
                Some(index) => which.push(index),
                None => {
                    which.push(distinct.len());
                    distinct.push(&plan.end);
                }
            }
        }
        let situations = distinct
            .iter()
            .map(|state| Situation::new(model, (*state).clone(), &settings))
            .collect::<Result<Vec<_>, _>>()?;
        let estimates = self.estimate_situations(model, &situations)?;
        Ok(which.into_iter().map(|index| estimates[index]).collect())
    }

    /// The estimated anticipatory cost of each situation.
    pub fn estimate_situations(
        &self,
        model: &Model,
        situations: &[Situation],
    ) -> Result<Vec<f64>, TampError> {
        let mut graphs = Vec::with_capacity(situations.len());
        for situation in situations {
            let graph = featurise::featurise(model, self.featurisation, situation)?;
            graphs.push(learn_graph(graph, 0.0).map_err(learn_error)?);
        }
        self.estimator.predict_batch(&graphs).map_err(learn_error)
    }

    /// The estimated anticipatory cost of one situation (preparation asks thousands of times in
    /// a row).
    pub fn estimate_one(&self, model: &Model, situation: &Situation) -> Result<f64, TampError> {
        let graph = featurise::featurise(model, self.featurisation, situation)?;
        self.estimator.predict(&learn_graph(graph, 0.0).map_err(learn_error)?).map_err(learn_error)
    }
}

fn learn_error(error: EstimatorError) -> TampError {
    TampError::model(
        format!("the estimator failed: {error}"),
        "check the model file with `atamp train` again",
    )
}
