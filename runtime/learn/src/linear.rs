//! Fully-connected layers whose parameters start from the crate's seeded generator.

use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use tch::{nn, Tensor};

use crate::error::LearnError;

/// `y = x Wᵀ + b`, with `weight` `[out, in]` and an optional `bias` `[out]`, as `torch.nn.Linear`.
#[derive(Debug)]
pub(crate) struct Linear {
    weight: Tensor,
    bias: Option<Tensor>,
}

impl Linear {
    /// Registers `weight` (and `bias`) under `path`, drawn uniformly from `±1/√in` as PyTorch's
    /// and PyTorch Geometric's `Linear` initialise them, but from `rng` rather than libtorch's
    /// global generator, so that models built at once on several threads stay reproducible.
    pub fn new(
        path: &nn::Path,
        in_width: usize,
        out_width: usize,
        bias: bool,
        rng: &mut ChaCha8Rng,
    ) -> Result<Linear, LearnError> {
        let bound = 1.0 / (in_width.max(1) as f32).sqrt();
        let weight = path.f_var_copy("weight", &uniform(&[out_width, in_width], bound, rng)?)?;
        let bias = match bias {
            true => Some(path.f_var_copy("bias", &uniform(&[out_width], bound, rng)?)?),
            false => None,
        };
        Ok(Linear { weight, bias })
    }

    /// Applies the layer to the rows of `input`.
    pub fn forward(&self, input: &Tensor) -> Result<Tensor, LearnError> {
        Ok(input.f_linear(&self.weight, self.bias.as_ref())?)
    }
}

fn uniform(shape: &[usize], bound: f32, rng: &mut ChaCha8Rng) -> Result<Tensor, LearnError> {
    let values: Vec<f32> = (0..shape.iter().product()).map(|_| rng.random_range(-bound..=bound)).collect();
    let shape: Vec<i64> = shape.iter().map(|&dim| dim as i64).collect();
    Ok(Tensor::f_from_slice(&values)?.f_view(shape.as_slice())?)
}
