//! The graph transformer layer of Shi et al. (2021), as PyTorch Geometric's `TransformerConv`.
//!
//! For a target node `i` with incoming edges `j → i` and per-head width `C`:
//! `q_i = W_q x_i`, `k_j = W_k x_j + W_e e_ji`, `v_j = W_v x_j + W_e e_ji`,
//! `α_ji = softmax_j(q_i · k_j / √C)` over the edges into `i`, and the output is
//! `Σ_j α_ji v_j` per head, heads concatenated (or averaged), plus the root term `W_s x_i`
//! (or, with `beta`, the gated mix `β W_s x_i + (1 − β) · message`). Parameter names and shapes
//! are PyTorch Geometric's, so its `state_dict` loads as it is.

use atamp_estimator::ConvConfig;
use rand_chacha::ChaCha8Rng;
use tch::{nn, Kind, Tensor};

use crate::error::LearnError;
use crate::linear::Linear;

/// One `TransformerConv` layer with its parameters in a `VarStore`.
#[derive(Debug)]
pub struct TransformerConv {
    config: ConvConfig,
    lin_query: Linear,
    lin_key: Linear,
    lin_value: Linear,
    lin_edge: Option<Linear>,
    lin_skip: Linear,
    lin_beta: Option<Linear>,
}

impl TransformerConv {
    /// A layer reading `in_width`-wide node rows and `edge_width`-wide edge rows (no edge
    /// projection where that is 0), its parameters registered under `path` (`lin_query.weight`,
    /// …) and drawn from `rng`.
    pub fn new(
        path: &nn::Path,
        in_width: usize,
        edge_width: usize,
        config: ConvConfig,
        rng: &mut ChaCha8Rng,
    ) -> Result<TransformerConv, LearnError> {
        let inner = config.heads * config.out_channels;
        let beta = config.beta && config.root_weight;
        // PyTorch Geometric creates the layers in this order; keeping it keeps the order in which
        // they draw from `rng` fixed too.
        let lin_key = Linear::new(&(path / "lin_key"), in_width, inner, true, rng)?;
        let lin_query = Linear::new(&(path / "lin_query"), in_width, inner, true, rng)?;
        let lin_value = Linear::new(&(path / "lin_value"), in_width, inner, true, rng)?;
        let lin_edge = match edge_width {
            0 => None,
            _ => Some(Linear::new(&(path / "lin_edge"), edge_width, inner, false, rng)?),
        };
        let output_width = config.output_width();
        // PyTorch Geometric creates `lin_skip` even without `root_weight` (and then ignores it);
        // so does this, so that its parameter lists are the same.
        let lin_skip = Linear::new(&(path / "lin_skip"), in_width, output_width, true, rng)?;
        let lin_beta = match beta {
            true => Some(Linear::new(&(path / "lin_beta"), 3 * output_width, 1, false, rng)?),
            false => None,
        };
        Ok(TransformerConv { config, lin_query, lin_key, lin_value, lin_edge, lin_skip, lin_beta })
    }

    /// The layer's options.
    pub fn config(&self) -> ConvConfig {
        self.config
    }

    /// Node rows `[n, in]`, edge index `[2, e]` (row 0 the sources) and edge rows `[e, edge]`
    /// to output rows `[n, output_width]`.
    pub fn forward(&self, nodes: &Tensor, edge_index: &Tensor, edges: &Tensor) -> Result<Tensor, LearnError> {
        let (heads, channels) = (self.config.heads as i64, self.config.out_channels as i64);
        let n_nodes = nodes.size().first().copied().unwrap_or(0);
        let sources = edge_index.f_get(0)?;
        let targets = edge_index.f_get(1)?;

        let query = self.lin_query.forward(nodes)?.f_view([n_nodes, heads, channels])?;
        let key = self.lin_key.forward(nodes)?.f_view([n_nodes, heads, channels])?;
        let value = self.lin_value.forward(nodes)?.f_view([n_nodes, heads, channels])?;

        let query_i = query.f_index_select(0, &targets)?;
        let mut key_j = key.f_index_select(0, &sources)?;
        let mut value_j = value.f_index_select(0, &sources)?;
        if let Some(lin_edge) = &self.lin_edge {
            // The edge count, not -1: a view of no edges must still know its shape.
            let n_edges = edges.size().first().copied().unwrap_or(0);
            let edge = lin_edge.forward(edges)?.f_view([n_edges, heads, channels])?;
            key_j = key_j.f_add(&edge)?;
            value_j = value_j.f_add(&edge)?;
        }
        let scores = query_i
            .f_mul(&key_j)?
            .f_sum_dim_intlist([-1_i64].as_slice(), false, None::<Kind>)?
            .f_div_scalar((channels as f64).sqrt())?;
        let alpha = segment_softmax(&scores, &targets, n_nodes)?;
        let messages = value_j.f_mul(&alpha.f_unsqueeze(-1)?)?;
        let aggregated = Tensor::f_zeros([n_nodes, heads, channels], (messages.kind(), messages.device()))?
            .f_index_add(0, &targets, &messages)?;
        let mut out = match self.config.concat {
            true => aggregated.f_view([n_nodes, heads * channels])?,
            false => aggregated.f_mean_dim([1_i64].as_slice(), false, None::<Kind>)?,
        };
        if self.config.root_weight {
            let root = self.lin_skip.forward(nodes)?;
            out = match &self.lin_beta {
                Some(lin_beta) => {
                    let gate_input = Tensor::f_cat(&[&out, &root, &out.f_sub(&root)?], -1)?;
                    let beta = lin_beta.forward(&gate_input)?.f_sigmoid()?;
                    // β·root + (1 − β)·out, written as PyTorch Geometric writes it.
                    beta.f_mul(&root)?.f_add(&beta.f_neg()?.f_add_scalar(1.0)?.f_mul(&out)?)?
                }
                None => out.f_add(&root)?,
            };
        }
        Ok(out)
    }
}

/// The softmax of `scores` `[e, heads]` over the edges that share a target, as PyTorch
/// Geometric's `softmax(src, index)`: shifted by the (constant) per-target maximum, with `1e-16`
/// added to each sum.
fn segment_softmax(scores: &Tensor, targets: &Tensor, n_nodes: i64) -> Result<Tensor, LearnError> {
    let size = scores.size();
    let options = (scores.kind(), scores.device());
    let index = targets.f_unsqueeze(1)?.f_expand(size.as_slice(), false)?;
    // tch names `scatter_reduce.two` (the overload with `amax`) `internal_scatter_reduce`; without
    // `include_self`, a target's maximum is that of its scores alone, as in PyTorch Geometric.
    let maxima = Tensor::f_zeros([n_nodes, size[1]], options)?.f_internal_scatter_reduce(
        0,
        &index,
        &scores.f_detach()?,
        "amax",
        false,
    )?;
    let exponentials = scores.f_sub(&maxima.f_index_select(0, targets)?)?.f_exp()?;
    let sums = Tensor::f_zeros([n_nodes, size[1]], options)?
        .f_index_add(0, targets, &exponentials)?
        .f_add_scalar(1e-16)?;
    Ok(exponentials.f_div(&sums.f_index_select(0, targets)?)?)
}
