//! Multilayer perceptrons: width, depth and activation configurable.

use burn::module::Module;
use burn::nn::{Linear, LinearConfig};
use burn::tensor::activation;
use burn::tensor::{Device, Tensor};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// A hidden-layer activation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum Activation {
    /// max(0, x): the baselines' default.
    #[default]
    Relu,
    /// tanh(x): smooth, bounded (PPO's classic choice).
    Tanh,
    /// log(1 + e^x): smooth, for networks whose derivatives matter (Lyapunov functions).
    Softplus,
    /// (x + sqrt(x^2 + 4)) / 2 (Barron 2021, "Squareplus"): a smooth rectifier with softplus's
    /// shape, from a square root where softplus takes an exponential and a logarithm (one libm
    /// call each per element on burn-flex; docs/benchmarks.md).
    Squareplus,
}

/// Squareplus's b (Barron's default): squareplus(0) = sqrt(b) / 2 = 1, and it nears x and 0 as
/// b / 4|x| away from 0 (softplus: exponentially).
const SQUAREPLUS_B: f64 = 4.0;

impl Activation {
    /// Applies the activation.
    pub fn forward<const D: usize>(self, x: Tensor<D>) -> Tensor<D> {
        match self {
            Self::Relu => activation::relu(x),
            Self::Tanh => activation::tanh(x),
            Self::Softplus => softplus(x),
            Self::Squareplus => squareplus(x).0,
        }
    }

    /// The activation with its first and second derivatives at `z`; `None` for ReLU, whose
    /// second derivative does not exist where it matters.
    pub fn with_derivatives(self, z: Tensor<2>) -> Option<(Tensor<2>, Tensor<2>, Tensor<2>)> {
        match self {
            Self::Relu => None,
            Self::Tanh => {
                let a = z.tanh();
                let first = a.clone().square().neg().add_scalar(1.0);
                let second = a.clone().mul_scalar(-2.0) * first.clone();
                Some((a, first, second))
            }
            Self::Softplus => {
                let s = activation::sigmoid(z.clone());
                let second = s.clone() * s.clone().neg().add_scalar(1.0);
                Some((softplus(z), s, second))
            }
            Self::Squareplus => {
                // r = sqrt(z^2 + b): f = (z + r) / 2, f' = (1 + z / r) / 2, f'' = b / (2 r^3).
                let (value, root) = squareplus(z.clone());
                let first = (z / root.clone()).add_scalar(1.0).mul_scalar(0.5);
                let second = (root.clone() * root.clone() * root)
                    .recip()
                    .mul_scalar(SQUAREPLUS_B / 2.0);
                Some((value, first, second))
            }
        }
    }
}

/// Squareplus `(x + r) / 2` with its common term `r = sqrt(x^2 + b)`, which the derivatives reuse.
fn squareplus<const D: usize>(x: Tensor<D>) -> (Tensor<D>, Tensor<D>) {
    let root = x.clone().square().add_scalar(SQUAREPLUS_B).sqrt();
    ((x + root.clone()).mul_scalar(0.5), root)
}

/// `log(1 + e^x) = -log_sigmoid(-x)`: burn's `softplus` takes seven tensor ops (a threshold
/// mask, exp, log1p, scalings), each a pass over the tensor and a node in the autodiff graph;
/// `log_sigmoid` is one fused, stable op with a one-op backward.
fn softplus<const D: usize>(x: Tensor<D>) -> Tensor<D> {
    activation::log_sigmoid(x.neg()).neg()
}

/// The shape of an MLP's hidden part.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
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
    /// The same network with its output layer's weights and biases zero (parameter ids kept):
    /// its output is 0 everywhere until it learns, while the hidden layers stay random so that
    /// the output layer's gradients are not zero.
    pub fn zero_output(mut self) -> Self {
        if let Some(last) = self.layers.pop() {
            let weight = last.weight.map(zeroed);
            let bias = last.bias.map(|b| b.map(zeroed));
            self.layers.push(Linear { weight, bias });
        }
        self
    }
}

/// Zeros of `t`'s shape, tracked for gradients as `t` was (a fresh tensor is not).
fn zeroed<const D: usize>(t: Tensor<D>) -> Tensor<D> {
    let tracked = t.is_require_grad();
    t.zeros_like().set_require_grad(tracked)
}

/// The output of a feature map with its first directional derivatives along each of a set of
/// input directions, stacked on a leading axis (so that what is done with every direction is
/// one tensor op, not one per direction), and the sum of its second directional derivatives
/// along all but the first `linear` of them (V's generator needs the second derivatives only
/// summed, as a trace, and none along the drift).
pub struct Tangents {
    /// The output, `batch x outputs`.
    pub value: Tensor<2>,
    /// D_d out for every direction d, `directions x batch x outputs`.
    pub first: Tensor<3>,
    /// The sum over the directions after the first `linear` of D_d^2 out, `batch x outputs`.
    pub second: Tensor<2>,
}

impl Mlp {
    /// The output, its first derivatives along `directions` (at least one; each `batch x
    /// inputs`, one direction per row) and the sum of its second derivatives along all but the
    /// first `linear` of them, by forward-mode tangent propagation written as ordinary tensor
    /// ops: through `z = x W + b`, `z' = x' W` and `S' = S W` for the sum S of second
    /// derivatives; through `a = act(z)`, `a' = act'(z) z'` and `S'' = act''(z) sum_d z'_d^2 +
    /// act'(z) S'` (each direction's `a'' = act''(z) z'^2 + act'(z) z''` is linear in z'', so
    /// the sum travels as one `batch x width` tensor, not one per direction). So reverse-mode
    /// autodiff differentiates the derivatives for the parameters. The first derivatives
    /// travel stacked as one `(k batch) x width` tensor, so each layer costs one matmul per
    /// order whatever their number (an autodiff graph node per op is the dominant cost at these
    /// sizes). `None` for ReLU.
    pub fn forward_tangents(
        &self,
        mut x: Tensor<2>,
        directions: &[Tensor<2>],
        linear: usize,
    ) -> Option<Tangents> {
        let k = directions.len();
        assert!(k > 0, "forward_tangents needs at least one direction");
        let rows = x.dims()[0];
        let mut first = Tensor::cat(directions.to_vec(), 0);
        // The first layer is affine: its second derivative is 0.
        let mut second: Option<Tensor<2>> = None;
        let last = self.layers.len() - 1;
        for (index, layer) in self.layers.iter().enumerate() {
            let weight = layer.weight.val();
            x = layer.forward(x);
            first = first.matmul(weight.clone());
            second = second.map(|s| s.matmul(weight.clone()));
            if index < last {
                let (a, d1, d2) = self.activation.with_derivatives(x)?;
                x = a;
                let width = first.dims()[1];
                let f = first.reshape([k, rows, width]);
                if k > linear {
                    let squares = f
                        .clone()
                        .narrow(0, linear, k - linear)
                        .square()
                        .sum_dim(0)
                        .reshape([rows, width]);
                    let curvature = d2 * squares;
                    second = Some(match second.take() {
                        Some(s) => curvature + d1.clone() * s,
                        None => curvature,
                    });
                }
                // act'(z) is per row: the directions share it by broadcasting over the
                // direction axis, not through k copies.
                first = (d1.unsqueeze_dim::<3>(0) * f).reshape([k * rows, width]);
            }
        }
        let outputs = first.dims()[1];
        let second = second.unwrap_or_else(|| x.zeros_like());
        Some(Tangents {
            value: x,
            first: first.reshape([k, rows, outputs]),
            second,
        })
    }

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learn::{autodiff, batch, cpu, seed_backend, values};
    use burn::optim::{AdamConfig, GradientsParams};

    #[test]
    fn smooth_activations_and_their_derivatives_are_exact_and_finite_over_the_whole_range() {
        let xs = [-120.0, -30.0, -5.0, -0.5, 0.0, 0.5, 5.0, 30.0, 120.0];
        // (activation, f, f', f'') in f64; tolerances for f32 arithmetic: softplus is one
        // fused op (a few ulps); squareplus's (x + sqrt(x^2 + b)) / 2 cancels for x << 0, where
        // its value is ~b / 4|x|, so its error there is a few ulps of |x| (1e-5 at x = -120).
        type Exact = fn(f64) -> f64;
        let cases: [(Activation, Exact, Exact, Exact, f64); 2] = [
            (
                Activation::Softplus,
                // ln(1 + e^x) = max(x, 0) + ln(1 + e^-|x|).
                |x| x.max(0.0) + (-x.abs()).exp().ln_1p(),
                |x| 1.0 / (1.0 + (-x).exp()),
                |x| {
                    let s = 1.0 / (1.0 + (-x).exp());
                    s * (1.0 - s)
                },
                1e-7,
            ),
            (
                Activation::Squareplus,
                |x| (x + (x * x + SQUAREPLUS_B).sqrt()) / 2.0,
                |x| (1.0 + x / (x * x + SQUAREPLUS_B).sqrt()) / 2.0,
                |x| SQUAREPLUS_B / (2.0 * (x * x + SQUAREPLUS_B).powf(1.5)),
                2e-5,
            ),
        ];
        let device = autodiff();
        for (activation, f, d1_exact, d2_exact, floor) in cases {
            let (a, d1, d2) = activation
                .with_derivatives(batch(&xs, 1, xs.len(), &device))
                .expect("a smooth activation");
            let (a, d1, d2) = (values(a).unwrap(), values(d1).unwrap(), values(d2).unwrap());
            let forward = values(activation.forward(batch(&xs, 1, xs.len(), &device))).unwrap();
            let near = |got: f64, want: f64| (got - want).abs() <= 1e-6 * want.abs() + floor;
            for (k, x) in xs.iter().enumerate() {
                let case = format!("{activation:?} at {x}");
                assert!(near(a[k], f(*x)), "{case}: {} against {}", a[k], f(*x));
                assert_eq!(a[k], forward[k], "{case}: forward and with_derivatives");
                assert!(
                    near(d1[k], d1_exact(*x)),
                    "{case}: f' {} against {}",
                    d1[k],
                    d1_exact(*x)
                );
                assert!(
                    near(d2[k], d2_exact(*x)),
                    "{case}: f'' {} against {}",
                    d2[k],
                    d2_exact(*x)
                );
            }
            // The gradient through it is finite at both tails and a slope in [0, 1] (burn's
            // threshold softplus masks a saturated branch; neither form here has one).
            let x = batch(&xs, 1, xs.len(), &device).require_grad();
            let grads = activation.forward(x.clone()).sum().backward();
            let g = values(x.grad(&grads).unwrap()).unwrap();
            assert!(
                g.iter().all(|g| g.is_finite() && (0.0..=1.0).contains(g)),
                "{activation:?}: {g:?}"
            );
        }
    }

    #[test]
    fn the_summed_second_tangents_are_the_sum_of_each_curved_direction_s_own() {
        seed_backend(3);
        let device = cpu();
        let net = MlpConfig {
            width: 16,
            depth: 2,
            activation: Activation::Squareplus,
        }
        .init(3, 4, &device);
        let (rows, n) = (5, 3);
        let draw = |k: usize| -> Tensor<2> {
            let v: Vec<f64> = (0..rows * n)
                .map(|i| ((i * 7 + k * 13) % 11) as f64 / 5.0 - 1.0)
                .collect();
            batch(&v, rows, n, &device)
        };
        let (x, drift, a, b) = (draw(0), draw(1), draw(2), draw(3));
        let alone = |d: &Tensor<2>| {
            net.forward_tangents(x.clone(), std::slice::from_ref(d), 0)
                .expect("smooth")
        };
        let all = net
            .forward_tangents(x.clone(), &[drift.clone(), a.clone(), b.clone()], 1)
            .expect("smooth");
        let (got, single_a, single_b) = (
            values(all.second).unwrap(),
            values(alone(&a).second).unwrap(),
            values(alone(&b).second).unwrap(),
        );
        // The same terms summed in another order: f32 rounding, a few ulps of the terms.
        for k in 0..got.len() {
            let want = single_a[k] + single_b[k];
            let scale = single_a[k].abs() + single_b[k].abs() + 1e-6;
            assert!(
                (got[k] - want).abs() <= 1e-5 * scale,
                "{k}: {} vs {want}",
                got[k]
            );
        }
        // The drift (linear) direction's first tangent is its own, and it adds no curvature.
        let first = values(all.first.narrow(0, 0, 1).reshape([rows, 4])).unwrap();
        let own = values(alone(&drift).first.reshape([rows, 4])).unwrap();
        for (g, w) in first.iter().zip(&own) {
            assert!((g - w).abs() <= 1e-6 * (1.0 + w.abs()), "{g} vs {w}");
        }
        let flat = net
            .forward_tangents(x.clone(), &[drift, a], 2)
            .expect("smooth");
        assert!(values(flat.second).unwrap().iter().all(|s| *s == 0.0));
    }

    #[test]
    fn a_zeroed_output_layer_outputs_zero_and_still_learns() {
        seed_backend(2);
        let device = autodiff();
        let net = MlpConfig {
            width: 8,
            ..Default::default()
        }
        .init(3, 2, &device)
        .zero_output();
        let x = || batch(&[0.5, -1.0, 2.0, 0.1, 0.2, -0.3], 2, 3, &device);
        assert_eq!(values(net.forward(x())).unwrap(), vec![0.0; 4]);
        // One (burn's own) Adam step on |out - 1|^2 must move the output: the zeroed layer's
        // parameters are still trainable (a fresh zero tensor is not tracked unless marked).
        let loss = net.forward(x()).sub_scalar(1.0).square().mean();
        let grads = GradientsParams::from_grads(loss.backward(), &net);
        let net = AdamConfig::new().init().step(1e-2, net, grads);
        let out = values(net.forward(x())).unwrap();
        assert!(out.iter().all(|y| *y > 1e-3), "{out:?}");
    }
}
