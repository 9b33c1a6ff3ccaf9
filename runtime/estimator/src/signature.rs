//! Featurisation signatures: the names and widths of the features a model reads, in order.
//!
//! A model is only meaningful for inputs featurised the way its training data was, so the
//! signature travels in the model file and loading compares it with the caller's, feature by
//! feature.

use serde::{Deserialize, Serialize};

/// One named block of columns in a node or edge feature vector.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Feature {
    /// The feature's name, as the featuriser calls it.
    pub name: String,
    /// How many columns it takes.
    pub width: usize,
}

impl Feature {
    /// A feature of the given name and width.
    pub fn new(name: impl Into<String>, width: usize) -> Feature {
        Feature { name: name.into(), width }
    }
}

/// The features of a node row and of an edge row, in column order.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct FeatureSignature {
    /// The blocks of a node's row, left to right.
    pub node_features: Vec<Feature>,
    /// The blocks of an edge's row, left to right.
    pub edge_features: Vec<Feature>,
}

/// Nodes or edges, for naming which half of a signature differs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FeatureSide {
    /// The node features.
    Node,
    /// The edge features.
    Edge,
}

impl std::fmt::Display for FeatureSide {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            FeatureSide::Node => "node",
            FeatureSide::Edge => "edge",
        })
    }
}

/// The first place where a model's signature and the expected one part.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum SignatureMismatch {
    /// The same position holds features of another name or width.
    #[error(
        "the model's {side} feature {index} is `{}` of width {}, but `{}` of width {} is expected",
        found.name, found.width, expected.name, expected.width
    )]
    Differs {
        /// Nodes or edges.
        side: FeatureSide,
        /// The position in the list.
        index: usize,
        /// What the model has there.
        found: Feature,
        /// What the caller expects there.
        expected: Feature,
    },
    /// The model lacks a feature the caller has.
    #[error("the model has no {side} feature `{}` (of width {}) at position {index}", expected.name, expected.width)]
    Missing {
        /// Nodes or edges.
        side: FeatureSide,
        /// The position in the caller's list.
        index: usize,
        /// The caller's feature.
        expected: Feature,
    },
    /// The model has a feature the caller lacks.
    #[error("the model has the extra {side} feature `{}` (of width {}) at position {index}", found.name, found.width)]
    Extra {
        /// Nodes or edges.
        side: FeatureSide,
        /// The position in the model's list.
        index: usize,
        /// The model's feature.
        found: Feature,
    },
}

impl FeatureSignature {
    /// A signature from node and edge feature lists.
    pub fn new(node_features: Vec<Feature>, edge_features: Vec<Feature>) -> FeatureSignature {
        FeatureSignature { node_features, edge_features }
    }

    /// The width of a node row: the sum of the node features' widths.
    pub fn node_width(&self) -> usize {
        self.node_features.iter().map(|feature| feature.width).sum()
    }

    /// The width of an edge row: the sum of the edge features' widths.
    pub fn edge_width(&self) -> usize {
        self.edge_features.iter().map(|feature| feature.width).sum()
    }

    /// Compares `self` (a model's signature) with `expected`, naming the first difference.
    pub fn check(&self, expected: &FeatureSignature) -> Result<(), SignatureMismatch> {
        check_side(FeatureSide::Node, &self.node_features, &expected.node_features)?;
        check_side(FeatureSide::Edge, &self.edge_features, &expected.edge_features)
    }
}

fn check_side(side: FeatureSide, found: &[Feature], expected: &[Feature]) -> Result<(), SignatureMismatch> {
    for index in 0..found.len().max(expected.len()) {
        match (found.get(index), expected.get(index)) {
            (Some(found), Some(expected)) if found != expected => {
                return Err(SignatureMismatch::Differs {
                    side,
                    index,
                    found: found.clone(),
                    expected: expected.clone(),
                });
            }
            (None, Some(expected)) => {
                return Err(SignatureMismatch::Missing { side, index, expected: expected.clone() });
            }
            (Some(found), None) => {
                return Err(SignatureMismatch::Extra { side, index, found: found.clone() });
            }
            _ => {}
        }
    }
    Ok(())
}
