//! A fully connected layer, `y = x · Wᵀ + b`, initialised as PyTorch's `nn.Linear`.

use super::ops::layer;
use super::{Activation, Matrix, NnError, Tape, Var};
use crate::rng::uniform;
use rand_core::Rng;

/// A fully connected layer with weights stored out x in, as PyTorch stores them.
#[derive(Debug, Clone, PartialEq)]
pub struct Linear {
    weight: Matrix,
    bias: Matrix,
}

impl Linear {
    /// A layer from `inputs` to `outputs` features with PyTorch's default initialisation: every
    /// weight, then every bias, uniform in ±1/√`inputs` (`kaiming_uniform_(a=√5)` works out to
    /// that bound), drawn from `rng` row by row.
    pub fn new<R: Rng + ?Sized>(
        inputs: usize,
        outputs: usize,
        rng: &mut R,
    ) -> Result<Self, NnError> {
        if inputs == 0 || outputs == 0 {
            return Err(NnError::BadLayerSizes);
        }
        let bound = 1.0 / libm::sqrt(inputs as f64);
        let weight = Matrix::from_fn(outputs, inputs, |_, _| uniform(rng, -bound, bound));
        let bias = Matrix::from_fn(1, outputs, |_, _| uniform(rng, -bound, bound));
        Ok(Self { weight, bias })
    }

    /// A layer from a weight matrix (out x in) and a bias row (1 x out).
    pub fn from_parts(weight: Matrix, bias: Matrix) -> Result<Self, NnError> {
        if weight.rows() == 0 || weight.cols() == 0 {
            return Err(NnError::BadLayerSizes);
        }
        if bias.shape() != (1, weight.rows()) {
            return Err(NnError::ShapeMismatch {
                op: "linear bias",
                left: weight.shape(),
                right: bias.shape(),
            });
        }
        Ok(Self { weight, bias })
    }

    /// The number of input features.
    pub fn inputs(&self) -> usize {
        self.weight.cols()
    }

    /// The number of output features.
    pub fn outputs(&self) -> usize {
        self.weight.rows()
    }

    /// The weights, out x in.
    pub fn weight(&self) -> &Matrix {
        &self.weight
    }

    /// The bias, 1 x out.
    pub fn bias(&self) -> &Matrix {
        &self.bias
    }

    /// The weights and the bias, for an optimiser to update in place.
    pub fn params_mut(&mut self) -> [&mut Matrix; 2] {
        [&mut self.weight, &mut self.bias]
    }

    /// Records `activation(x · Wᵀ + b)` on `tape` and returns (output, weight node, bias node).
    pub fn record(
        &self,
        tape: &mut Tape,
        x: Var,
        activation: Activation,
    ) -> Result<(Var, Var, Var), NnError> {
        let w = tape.parameter(&self.weight);
        let b = tape.parameter(&self.bias);
        Ok((tape.layer(x, w, b, activation)?, w, b))
    }

    /// `activation(x · Wᵀ + b)` into `out` without a tape (inference), the same numbers as
    /// [`record`](Self::record); `x` must have `inputs` columns.
    pub(crate) fn apply(
        &self,
        x: &Matrix,
        activation: Activation,
        out: &mut Matrix,
        scratch: &mut alloc::vec::Vec<f64>,
    ) {
        out.reshape_for_overwrite(x.rows(), self.outputs());
        layer::forward(x, &self.weight, &self.bias, activation, out, scratch);
    }
}
