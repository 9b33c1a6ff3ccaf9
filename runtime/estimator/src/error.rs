//! The one error type of `atamp-estimator`: bad graphs, mismatched signatures, bad options, bad
//! model files.

use std::path::PathBuf;

use crate::signature::SignatureMismatch;

/// Everything that can go wrong with graphs, options and model files, libtorch aside (that is
/// `atamp-learn`'s `LearnError`, which wraps this one).
#[derive(Debug, thiserror::Error)]
pub enum EstimatorError {
    /// A graph without nodes has no mean to pool.
    #[error("a graph needs at least one node")]
    EmptyGraph,
    /// A flat feature buffer is not `rows × width` values.
    #[error("{what} have {len} values, not {rows} rows of width {width}")]
    FeatureShape {
        /// Which buffer: `node features` or `edge features`.
        what: &'static str,
        /// The number of values given.
        len: usize,
        /// The number of rows expected (nodes or edges).
        rows: usize,
        /// The width of one row.
        width: usize,
    },
    /// The two rows of an edge index differ in length.
    #[error("the edge index has {sources} sources but {targets} targets")]
    EdgeIndexShape {
        /// The length of row 0.
        sources: usize,
        /// The length of row 1.
        targets: usize,
    },
    /// An edge names a node the graph does not have.
    #[error("edge {edge} refers to node {node}, but the graph has {n_nodes} nodes")]
    EdgeOutOfRange {
        /// The edge's position in the edge index.
        edge: usize,
        /// The node it names.
        node: i64,
        /// The graph's number of nodes.
        n_nodes: usize,
    },
    /// A label is NaN or infinite.
    #[error("graph {graph} has the non-finite label {label}")]
    NonFiniteLabel {
        /// The graph's position in the dataset.
        graph: usize,
        /// The label.
        label: f64,
    },
    /// A graph's widths are not those of the signature it is used with.
    #[error(
        "graph {graph} has node width {node_width} and edge width {edge_width}, \
         but the signature says {expected_node_width} and {expected_edge_width}"
    )]
    GraphWidth {
        /// The graph's position in the dataset or batch.
        graph: usize,
        /// The graph's node width.
        node_width: usize,
        /// The graph's edge width.
        edge_width: usize,
        /// The signature's node width.
        expected_node_width: usize,
        /// The signature's edge width.
        expected_edge_width: usize,
    },
    /// Training needs at least two graphs: one to learn from and one to hold out.
    #[error("a dataset of {n_graphs} graphs is too small to train on: it needs at least 2")]
    DatasetTooSmall {
        /// The number of graphs.
        n_graphs: usize,
    },
    /// A training or model option is out of range.
    #[error("option `{name}` is {value}, but {requirement}")]
    InvalidOption {
        /// The option's name.
        name: &'static str,
        /// Its value, shown.
        value: String,
        /// What it must be.
        requirement: &'static str,
    },
    /// A model file's signature is not the one the caller featurises with.
    #[error(transparent)]
    SignatureMismatch(#[from] SignatureMismatch),
    /// Reading or writing a model file failed.
    #[error("cannot {action} model file `{path}`: {source}")]
    Io {
        /// `read` or `write`.
        action: &'static str,
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A model file is not one `atamp-learn` wrote, or is damaged.
    #[error("`{path}` is not a readable estimator model file: {problem}")]
    ModelFormat {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        problem: ModelFormatProblem,
    },
    /// Parameters handed to [`crate::CompiledEstimator::from_parameters`] (or `atamp-learn`'s
    /// `Estimator::set_parameters`) do not fit the architecture.
    #[error("the parameters do not fit the architecture: {0}")]
    Parameters(ModelFormatProblem),
}

/// What is wrong with a model file that cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum ModelFormatProblem {
    /// The safetensors container itself is damaged.
    #[error("{0}")]
    Container(String),
    /// The container has no estimator header in its metadata.
    #[error("it has no `{key}` metadata")]
    MissingHeader {
        /// The metadata key looked for.
        key: &'static str,
    },
    /// The header is not valid JSON of the expected shape.
    #[error("its header does not parse: {0}")]
    Header(String),
    /// The file is of a format version this build does not read.
    #[error("it has format version {found}, but this build reads version {expected}")]
    Version {
        /// The version in the file.
        found: u32,
        /// The version this build reads and writes.
        expected: u32,
    },
    /// The label map or its floor cannot give labels: a non-finite number, or a scale or
    /// sharpness that is not positive.
    #[error(
        "its label map (offset {offset}, scale {scale}) and floor ({floor}, sharpness {sharpness}) \
         need finite numbers and a positive scale and sharpness"
    )]
    LabelMap {
        /// The label map's offset.
        offset: f64,
        /// The label map's scale.
        scale: f64,
        /// The lowest label.
        floor: f64,
        /// The floor's sharpness.
        sharpness: f64,
    },
    /// A parameter the architecture needs is absent.
    #[error("it lacks the parameter `{name}`")]
    MissingParameter {
        /// The parameter's name.
        name: String,
    },
    /// A parameter the architecture does not have is present.
    #[error("it has the unknown parameter `{name}`")]
    UnknownParameter {
        /// The parameter's name.
        name: String,
    },
    /// A parameter has the wrong shape.
    #[error("parameter `{name}` has shape {found:?}, but the architecture needs {expected:?}")]
    ParameterShape {
        /// The parameter's name.
        name: String,
        /// The shape stored.
        found: Vec<usize>,
        /// The shape needed.
        expected: Vec<i64>,
    },
    /// A parameter is stored with another element type than `F32`.
    #[error("parameter `{name}` is stored as {dtype}, not F32")]
    ParameterType {
        /// The parameter's name.
        name: String,
        /// The element type stored.
        dtype: String,
    },
}
