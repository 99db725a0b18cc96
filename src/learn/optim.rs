//! Optimizer pieces: Adam as PyTorch configures it, and clipping by the global gradient norm
//! (PyTorch's `clip_grad_norm_`, which burn's per-parameter clipping is not).

use burn::module::{Module, ModuleVisitor, Param};
use burn::optim::grad_clipping::GradientClippingConfig;
use burn::optim::{AdamConfig, GradientsParams, ModuleOptimizer};
use burn::tensor::Tensor;

use crate::error::Result;

/// Adam with PyTorch's epsilon (1e-8; burn's default is 1e-5) and an optional per-parameter
/// gradient norm clip.
pub fn adam(clip_norm: Option<f64>) -> ModuleOptimizer {
    AdamConfig::new()
        .with_epsilon(1e-8)
        .with_grad_clipping(clip_norm.map(|c| GradientClippingConfig::Norm(c as f32)))
        .init()
}

/// Scales all of `module`'s gradients by `min(1, max_norm / |g|)`, `|g|` the norm of all of
/// them together; returns `|g|` before clipping.
pub fn clip_global_norm<M: Module>(
    grads: &mut GradientsParams,
    module: &M,
    max_norm: f64,
) -> Result<f64> {
    struct SquaredNorm<'a> {
        grads: &'a GradientsParams,
        sum: Tensor<1>,
    }
    impl ModuleVisitor for SquaredNorm<'_> {
        fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<D>>) {
            if let Some(g) = self.grads.get::<D>(param.id) {
                self.sum = self.sum.clone() + g.square().sum();
            }
        }
    }
    struct Scale<'a> {
        grads: &'a mut GradientsParams,
        factor: f64,
    }
    impl ModuleVisitor for Scale<'_> {
        fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<D>>) {
            if let Some(g) = self.grads.remove::<D>(param.id) {
                self.grads
                    .register::<D>(param.id, g.mul_scalar(self.factor));
            }
        }
    }
    let device = crate::learn::cpu();
    let mut squared = SquaredNorm {
        grads,
        sum: Tensor::zeros([1], &device),
    };
    module.visit(&mut squared);
    let norm = crate::learn::scalar(squared.sum)?.sqrt();
    if norm.is_finite() && norm > max_norm {
        let mut scale = Scale {
            grads,
            factor: max_norm / (norm + 1e-6),
        };
        module.visit(&mut scale);
    }
    Ok(norm)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learn::mlp::MlpConfig;
    use crate::learn::{autodiff, batch, seed_backend};

    #[test]
    fn global_clipping_scales_every_gradient_to_the_norm() {
        seed_backend(5);
        let net = MlpConfig {
            width: 8,
            depth: 1,
            ..Default::default()
        }
        .init(2, 1, &autodiff());
        let loss = net
            .forward(batch(&[3.0, -4.0], 1, 2, &autodiff()))
            .square()
            .sum()
            .mul_scalar(100.0);
        let mut grads = GradientsParams::from_grads(loss.backward(), &net);
        let before = clip_global_norm(&mut grads, &net, f64::INFINITY).unwrap();
        assert!(before > 1.0, "{before}");
        clip_global_norm(&mut grads, &net, 0.5).unwrap();
        let after = clip_global_norm(&mut grads, &net, f64::INFINITY).unwrap();
        // f32 sums over a few dozen entries: a relative 1e-5.
        assert!((after - 0.5).abs() < 1e-5, "{after}");
    }
}
