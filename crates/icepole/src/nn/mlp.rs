//! A multilayer perceptron: [`Linear`] layers with ReLU between them (none after the last).

use super::{Activation, Linear, Matrix, NnError, Tape, Var};
use alloc::vec::Vec;
use rand_core::Rng;

/// A stack of [`Linear`] layers with a ReLU after every layer but the last, such as the lesson's
/// 4-24-48-2 Q-network.
#[derive(Debug, Clone, PartialEq)]
pub struct Mlp {
    layers: Vec<Linear>,
}

/// Reusable buffers for [`Mlp::predict`], so inference allocates nothing after the first call.
#[derive(Debug, Clone, Default)]
pub struct Activations {
    current: Matrix,
    next: Matrix,
    scratch: Vec<f64>,
}

impl Mlp {
    /// A network with layer sizes `sizes` (input first, output last), each layer initialised
    /// as PyTorch's `nn.Linear` from `rng`, first layer first.
    pub fn new<R: Rng + ?Sized>(sizes: &[usize], rng: &mut R) -> Result<Self, NnError> {
        if sizes.len() < 2 || sizes.contains(&0) {
            return Err(NnError::BadLayerSizes);
        }
        let layers = sizes
            .windows(2)
            .map(|w| Linear::new(w[0], w[1], rng))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self { layers })
    }

    /// A network from layers whose sizes chain (each layer's inputs = the previous outputs).
    pub fn from_layers(layers: Vec<Linear>) -> Result<Self, NnError> {
        if layers.is_empty() {
            return Err(NnError::BadLayerSizes);
        }
        for pair in layers.windows(2) {
            if pair[0].outputs() != pair[1].inputs() {
                return Err(NnError::ShapeMismatch {
                    op: "mlp layers",
                    left: pair[0].weight().shape(),
                    right: pair[1].weight().shape(),
                });
            }
        }
        Ok(Self { layers })
    }

    /// The layer sizes, input first.
    pub fn sizes(&self) -> Vec<usize> {
        let mut sizes = Vec::with_capacity(self.layers.len() + 1);
        sizes.push(self.inputs());
        sizes.extend(self.layers.iter().map(Linear::outputs));
        sizes
    }

    /// The number of input features.
    pub fn inputs(&self) -> usize {
        self.layers[0].inputs()
    }

    /// The number of outputs.
    pub fn outputs(&self) -> usize {
        self.layers[self.layers.len() - 1].outputs()
    }

    /// The layers, first first.
    pub fn layers(&self) -> &[Linear] {
        &self.layers
    }

    /// The number of trainable numbers.
    pub fn parameter_count(&self) -> usize {
        self.layers
            .iter()
            .map(|l| (l.inputs() + 1) * l.outputs())
            .sum()
    }

    /// Every weight and bias in order (layer 0 weight, layer 0 bias, layer 1 weight, ...).
    pub fn params_mut(&mut self) -> impl Iterator<Item = &mut Matrix> {
        self.layers.iter_mut().flat_map(Linear::params_mut)
    }

    /// Whether every weight and bias is finite.
    pub fn is_finite(&self) -> bool {
        self.layers
            .iter()
            .all(|l| l.weight().is_finite() && l.bias().is_finite())
    }

    /// Records the forward pass of `x` on `tape` and returns the output node. `params` is
    /// cleared and filled with the parameter nodes in [`params_mut`](Self::params_mut) order.
    pub fn record(&self, tape: &mut Tape, x: Var, params: &mut Vec<Var>) -> Result<Var, NnError> {
        params.clear();
        let mut h = x;
        for (i, layer) in self.layers.iter().enumerate() {
            let (y, w, b) = layer.record(tape, h, self.activation_after(i))?;
            params.extend([w, b]);
            h = y;
        }
        Ok(h)
    }

    /// The outputs for the rows of `x` (batch x inputs) without a tape, in `buffers`.
    pub fn predict<'a>(
        &self,
        x: &Matrix,
        buffers: &'a mut Activations,
    ) -> Result<&'a Matrix, NnError> {
        if x.cols() != self.inputs() {
            return Err(NnError::ShapeMismatch {
                op: "mlp predict",
                left: x.shape(),
                right: (x.rows(), self.inputs()),
            });
        }
        for (i, layer) in self.layers.iter().enumerate() {
            let activation = self.activation_after(i);
            if i == 0 {
                layer.apply(x, activation, &mut buffers.current, &mut buffers.scratch);
            } else {
                let (input, out) = (&buffers.current, &mut buffers.next);
                layer.apply(input, activation, out, &mut buffers.scratch);
                core::mem::swap(&mut buffers.current, &mut buffers.next);
            }
        }
        Ok(&buffers.current)
    }

    /// Copies every weight of `source` into this network (a target network's hard update).
    pub fn copy_params_from(&mut self, source: &Mlp) -> Result<(), NnError> {
        self.soft_update_from(source, 1.0)
    }

    /// θ ← τ·θ_source + (1 - τ)·θ for every weight (Polyak averaging; τ = 1 copies).
    pub fn soft_update_from(&mut self, source: &Mlp, tau: f64) -> Result<(), NnError> {
        if self.sizes() != source.sizes() {
            return Err(NnError::BadWeights(alloc::format!(
                "cannot update a {:?} network from a {:?} one",
                self.sizes(),
                source.sizes()
            )));
        }
        let mut source = source.clone_params();
        for p in self.params_mut() {
            let s = source.next().unwrap_or(&[]);
            if tau == 1.0 {
                p.as_mut_slice().copy_from_slice(s);
            } else {
                p.as_mut_slice()
                    .iter_mut()
                    .zip(s)
                    .for_each(|(t, s)| *t = tau * s + (1.0 - tau) * *t);
            }
        }
        Ok(())
    }

    /// A ReLU after every layer but the last.
    fn activation_after(&self, layer: usize) -> Activation {
        if layer + 1 < self.layers.len() {
            Activation::Relu
        } else {
            Activation::Identity
        }
    }

    fn clone_params(&self) -> impl Iterator<Item = &[f64]> {
        self.layers
            .iter()
            .flat_map(|l| [l.weight().as_slice(), l.bias().as_slice()])
    }
}
