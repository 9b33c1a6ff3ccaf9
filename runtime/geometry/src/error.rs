//! Errors of geometric queries: shapes parry cannot build or query, and names that are unknown.

/// What can go wrong in a geometric query.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeometryError {
    /// A shape's parameters do not describe a solid (a negative radius, a degenerate hull).
    #[error("invalid shape: {reason}")]
    InvalidShape {
        /// Why the shape is invalid.
        reason: String,
    },
    /// parry has no algorithm for this pair of shapes.
    #[error("unsupported shape pair for {query}")]
    UnsupportedPair {
        /// The query that was asked.
        query: &'static str,
    },
    /// A body id that the world does not hold.
    #[error("no body with id {0}")]
    UnknownBody(usize),
    /// A region with no area or volume to sample from.
    #[error("empty region")]
    EmptyRegion,
}
