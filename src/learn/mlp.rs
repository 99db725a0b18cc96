//! Multilayer perceptrons: width, depth and activation configurable.

use burn::module::Module;
use burn::nn::{Linear, LinearConfig};
use burn::tensor::activation;
use burn::tensor::{Device, Tensor};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// A hidden-layer activation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Activation {
    /// max(0, x): the baselines' default.
    #[default]
    Relu,
    /// tanh(x): smooth, bounded (PPO's classic choice).
    Tanh,
    /// log(1 + e^x): smooth, for networks whose derivatives matter (Lyapunov functions).
    Softplus,
}

impl Activation {
    /// Applies the activation.
    pub fn forward<const D: usize>(self, x: Tensor<D>) -> Tensor<D> {
        match self {
            Self::Relu => activation::relu(x),
            Self::Tanh => activation::tanh(x),
            Self::Softplus => activation::softplus(x, 1.0),
        }
    }
}

/// The shape of an MLP's hidden part.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MlpConfig {
    /// Width of every hidden layer.
    pub width: usize,
    /// Number of hidden layers.
    pub depth: usize,
    /// Hidden activation.
    pub activation: Activation,
}

impl Default for MlpConfig {
    fn default() -> Self {
        Self {
            width: 256,
            depth: 2,
            activation: Activation::Relu,
        }
    }
}

impl MlpConfig {
    /// Checks the shape.
    pub fn validate(&self, what: &str) -> Result<()> {
        if self.width == 0 || self.depth == 0 || self.width > 65536 || self.depth > 64 {
            return Err(Error::Config(format!(
                "{what}: width must be in 1..=65536 and depth in 1..=64"
            )));
        }
        Ok(())
    }

    /// An MLP from `inputs` to `outputs` with this hidden shape, initialized on `device` (from
    /// the backend's seeded generator).
    pub fn init(&self, inputs: usize, outputs: usize, device: &Device) -> Mlp {
        let mut sizes = vec![inputs];
        sizes.extend(std::iter::repeat_n(self.width, self.depth));
        sizes.push(outputs);
        let layers = sizes
            .windows(2)
            .map(|w| LinearConfig::new(w[0], w[1]).init(device))
            .collect();
        Mlp {
            layers,
            activation: self.activation,
        }
    }
}

/// An MLP: linear layers with the activation between them, linear output.
#[derive(Module, Debug)]
pub struct Mlp {
    layers: Vec<Linear>,
    #[module(skip)]
    activation: Activation,
}

impl Mlp {
    /// The output for a batch of inputs (`batch x inputs` -> `batch x outputs`).
    pub fn forward(&self, mut x: Tensor<2>) -> Tensor<2> {
        let last = self.layers.len() - 1;
        for (k, layer) in self.layers.iter().enumerate() {
            x = layer.forward(x);
            if k < last {
                x = self.activation.forward(x);
            }
        }
        x
    }
}
