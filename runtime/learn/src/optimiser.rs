//! Optimisers written on tensors, as `torch.optim` defines them with its default settings.
//!
//! The rule itself ([`Optimiser`]) is plain data in `atamp-estimator`, recorded in model files.
//! tch has no AdaGrad, and its optimisers panic on libtorch errors; these few lines return them.

use atamp_estimator::Optimiser;
use tch::{Kind, Tensor};

use crate::error::LearnError;

const ADAGRAD_EPS: f64 = 1e-10;
const ADAM_BETAS: (f64, f64) = (0.9, 0.999);
const ADAM_EPS: f64 = 1e-8;

/// An optimiser's state for a fixed list of parameters.
pub(crate) struct OptimiserState {
    rule: Optimiser,
    learning_rate: f64,
    parameters: Vec<Tensor>,
    /// AdaGrad's sum of squares, or Adam's first moments.
    first: Vec<Tensor>,
    /// Adam's second moments.
    second: Vec<Tensor>,
    steps: i32,
}

impl OptimiserState {
    /// Zero state for `parameters` (the same tensors, in the same order, at every step).
    pub fn new(
        rule: Optimiser,
        learning_rate: f64,
        parameters: Vec<Tensor>,
    ) -> Result<OptimiserState, LearnError> {
        let zeros = |parameters: &[Tensor]| -> Result<Vec<Tensor>, LearnError> {
            parameters.iter().map(|parameter| Ok(parameter.f_zeros_like()?.f_detach()?)).collect()
        };
        let first = zeros(&parameters)?;
        let second = match rule {
            Optimiser::Adam => zeros(&parameters)?,
            Optimiser::Adagrad | Optimiser::Sgd => Vec::new(),
        };
        Ok(OptimiserState { rule, learning_rate, parameters, first, second, steps: 0 })
    }

    /// Clears every parameter's gradient.
    pub fn zero_grad(&mut self) -> Result<(), LearnError> {
        for parameter in &self.parameters {
            let mut grad = parameter.f_grad()?;
            if grad.defined() {
                let _ = grad.f_detach_()?.f_zero_()?;
            }
        }
        Ok(())
    }

    /// One update from the gradients the last backward pass left. (The in-place operations
    /// return their target again, which is dropped.)
    pub fn step(&mut self) -> Result<(), LearnError> {
        self.steps += 1;
        let _guard = tch::no_grad_guard();
        for (index, parameter) in self.parameters.iter_mut().enumerate() {
            let grad = parameter.f_grad()?;
            if !grad.defined() {
                continue;
            }
            let update = match self.rule {
                Optimiser::Sgd => grad.f_mul_scalar(self.learning_rate)?,
                Optimiser::Adagrad => {
                    let sum = &mut self.first[index];
                    let _ = sum.f_add_(&grad.f_mul(&grad)?)?;
                    let denominator = sum.f_sqrt()?.f_add_scalar(ADAGRAD_EPS)?;
                    grad.f_div(&denominator)?.f_mul_scalar(self.learning_rate)?
                }
                Optimiser::Adam => {
                    let (beta1, beta2) = ADAM_BETAS;
                    let first = &mut self.first[index];
                    let _ = first.f_mul_scalar_(beta1)?.f_add_(&grad.f_mul_scalar(1.0 - beta1)?)?;
                    let second = &mut self.second[index];
                    let _ = second
                        .f_mul_scalar_(beta2)?
                        .f_add_(&grad.f_mul(&grad)?.f_mul_scalar(1.0 - beta2)?)?;
                    let correction1 = 1.0 - beta1.powi(self.steps);
                    let correction2 = 1.0 - beta2.powi(self.steps);
                    let denominator =
                        second.f_sqrt()?.f_div_scalar(correction2.sqrt())?.f_add_scalar(ADAM_EPS)?;
                    first.f_div(&denominator)?.f_mul_scalar(self.learning_rate / correction1)?
                }
            };
            let _ = parameter.f_sub_(&update.f_to_kind(Kind::Float)?)?;
        }
        Ok(())
    }
}
