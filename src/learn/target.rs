//! Target networks done right (DESIGN §8): a target is a *fresh* module with its own parameter
//! ids and copied values on the non-autodiff device, and a Polyak update reads detached values,
//! so the target never shares optimizer state with the online network and never grows an
//! autodiff graph. Both traps are pinned by the tests below. And a frozen view: a network a
//! loss differentiates through without training it.

use burn::module::{Module, ModuleMapper, ModuleVisitor, Param, ParamId};
use burn::tensor::{Device, Tensor, TensorData};

/// The float parameters' values of `module`, in visiting order, detached.
fn parameter_values<M: Module>(module: &M) -> Vec<TensorData> {
    struct Collect(Vec<TensorData>);
    impl ModuleVisitor for Collect {
        fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<D>>) {
            self.0.push(param.val().detach().into_data());
        }
    }
    let mut collect = Collect(Vec::new());
    module.visit(&mut collect);
    collect.0
}

/// Maps every float parameter of a module, in visiting order, to `tau * online + (1 - tau) *
/// old` re-created on `device` (`tau = None`: the online value, under a fresh id).
struct Blend<'a> {
    online: std::vec::IntoIter<TensorData>,
    device: &'a Device,
    tau: Option<f64>,
    /// Blended parameters require gradients (an online network's, on the autodiff device).
    trainable: bool,
}

impl ModuleMapper for Blend<'_> {
    fn map_float<const D: usize>(&mut self, param: Param<Tensor<D>>) -> Param<Tensor<D>> {
        let online = self
            .online
            .next()
            .expect("online and target modules have the same parameters");
        let online = Tensor::<D>::from_data(online, self.device);
        let (id, old, _) = param.consume();
        match self.tau {
            None => Param::initialized(ParamId::new(), online),
            Some(tau) => {
                let old = Tensor::<D>::from_data(old.into_data(), self.device);
                let blended = old.mul_scalar(1.0 - tau) + online.mul_scalar(tau);
                let blended = if self.trainable {
                    blended.require_grad()
                } else {
                    blended
                };
                Param::initialized(id, blended)
            }
        }
    }
}

/// A target network for `online`: the same values, fresh parameter ids, on `device` (the
/// non-autodiff CPU device), untracked.
pub fn fresh_copy<M: Module + Clone>(online: &M, device: &Device) -> M {
    let mut mapper = Blend {
        online: parameter_values(online).into_iter(),
        device,
        tau: None,
        trainable: false,
    };
    online.clone().map(&mut mapper)
}

/// The Polyak update `target <- tau * online + (1 - tau) * target` (tau in [0, 1]).
pub fn polyak_update<M: Module>(target: M, online: &M, tau: f64, device: &Device) -> M {
    let mut mapper = Blend {
        online: parameter_values(online).into_iter(),
        device,
        tau: Some(tau),
        trainable: false,
    };
    target.map(&mut mapper)
}

/// A point on the segment of an online network's update: `start + fraction (stepped - start)`,
/// under `stepped`'s parameter ids (so its optimizer state still applies), trainable on
/// `device` (a trust region's backtracking line search).
pub fn interpolate<M: Module>(stepped: M, start: &M, fraction: f64, device: &Device) -> M {
    let mut mapper = Blend {
        online: parameter_values(start).into_iter(),
        device,
        tau: Some(1.0 - fraction),
        trainable: true,
    };
    stepped.map(&mut mapper)
}

/// `network` with its parameters untracked (same values, same ids): gradients still flow
/// through it to its inputs, but none is computed for its weights. An actor's loss through the
/// critic needs only the critic's input gradient; tracking the critic's parameters would cost a
/// weight-gradient matmul per layer that the actor step then discards.
pub fn frozen<M: Module + Clone>(network: &M) -> M {
    network.clone().no_grad()
}

/// The float parameters' ids of `module`, in visiting order.
pub fn parameter_ids<M: Module>(module: &M) -> Vec<ParamId> {
    struct Ids(Vec<ParamId>);
    impl ModuleVisitor for Ids {
        fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<D>>) {
            self.0.push(param.id);
        }
    }
    let mut ids = Ids(Vec::new());
    module.visit(&mut ids);
    ids.0
}

/// All float parameter values of `module`, flattened and concatenated, as f64.
pub fn flat_parameters<M: Module>(module: &M) -> Vec<f64> {
    parameter_values(module)
        .into_iter()
        .flat_map(|d| d.convert::<f64>().try_into_vec::<f64>().unwrap_or_default())
        .collect()
}

#[cfg(test)]
mod tests {
    use burn::optim::{AdamConfig, GradientsParams};

    use super::*;
    use crate::learn::mlp::MlpConfig;
    use crate::learn::{autodiff, batch, cpu, seed_backend};

    fn online() -> crate::learn::mlp::Mlp {
        seed_backend(3);
        MlpConfig {
            width: 16,
            depth: 2,
            ..Default::default()
        }
        .init(3, 2, &autodiff())
    }

    #[test]
    fn a_fresh_copy_has_the_values_but_not_the_identity_and_does_not_follow_training() {
        let mut net = online();
        let target = fresh_copy(&net, &cpu());
        assert_eq!(flat_parameters(&target), flat_parameters(&net));
        let (net_ids, target_ids) = (parameter_ids(&net), parameter_ids(&target));
        assert!(net_ids.iter().all(|id| !target_ids.contains(id)));
        // Train the online net: the target must not move (a `clone()` target shares parameter
        // ids with it, and so the optimizer's state and updates).
        let before = flat_parameters(&target);
        let mut optimizer = AdamConfig::new().init();
        for _ in 0..3 {
            let x = batch(&[0.1, -0.2, 0.3, 1.0, 0.5, -0.5], 2, 3, &autodiff());
            let loss = net.forward(x).square().mean();
            let grads = GradientsParams::from_grads(loss.backward(), &net);
            net = optimizer.step(1e-2, net, grads);
        }
        assert_ne!(
            flat_parameters(&net),
            before,
            "training moved the online net"
        );
        assert_eq!(flat_parameters(&target), before);
    }

    #[test]
    fn a_frozen_network_passes_input_gradients_but_computes_none_for_itself() {
        let net = online();
        let x = || batch(&[0.1, -0.2, 0.3, 1.0, 0.5, -0.5], 2, 3, &autodiff()).require_grad();
        let (x_tracked, x_frozen) = (x(), x());
        let tracked = net.forward(x_tracked.clone()).square().sum().backward();
        let through_frozen = frozen(&net)
            .forward(x_frozen.clone())
            .square()
            .sum()
            .backward();
        // The same input gradient, bit for bit: the actor's update does not change.
        let input_gradient = |x: &Tensor<2>, grads| {
            crate::learn::values(x.grad(grads).expect("the input is tracked")).unwrap()
        };
        assert_eq!(
            input_gradient(&x_frozen, &through_frozen),
            input_gradient(&x_tracked, &tracked)
        );
        assert!(!GradientsParams::from_grads(tracked, &net).is_empty());
        assert!(
            GradientsParams::from_grads(through_frozen, &net).is_empty(),
            "a frozen network's weights got gradients"
        );
        // The online network itself still trains: freezing works on a copy.
        let loss = net.forward(x()).square().sum();
        assert!(!GradientsParams::from_grads(loss.backward(), &net).is_empty());
    }

    #[test]
    fn polyak_blends_exactly_and_leaves_no_graph_behind() {
        let net = online();
        let mut target = fresh_copy(&net, &cpu());
        // Move the target away, then blend halfway back.
        let shifted = polyak_update(target.clone(), &net, 0.0, &cpu());
        assert_eq!(flat_parameters(&shifted), flat_parameters(&target));
        let zero = MlpConfig {
            width: 16,
            depth: 2,
            ..Default::default()
        }
        .init(3, 2, &cpu());
        let zero = polyak_update(zero, &net, 1.0, &cpu());
        assert_eq!(flat_parameters(&zero), flat_parameters(&net));
        let other = {
            seed_backend(99);
            MlpConfig {
                width: 16,
                depth: 2,
                ..Default::default()
            }
            .init(3, 2, &cpu())
        };
        let (a, b) = (flat_parameters(&other), flat_parameters(&net));
        let half = flat_parameters(&polyak_update(other, &net, 0.5, &cpu()));
        for ((h, a), b) in half.iter().zip(&a).zip(&b) {
            assert!((h - 0.5 * (a + b)).abs() <= 1e-6 * (1.0 + a.abs() + b.abs()));
        }
        // Many updates from an autodiff online net: every target parameter stays a plain,
        // untracked tensor on the non-autodiff device (a tracked one would chain every update
        // into one growing graph).
        for _ in 0..50 {
            target = polyak_update(target, &net, 0.005, &cpu());
        }
        struct Untracked(bool);
        impl ModuleVisitor for Untracked {
            fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<D>>) {
                let value = param.val();
                self.0 &= !value.is_require_grad() && !value.device().is_autodiff();
            }
        }
        let mut check = Untracked(true);
        target.visit(&mut check);
        assert!(
            check.0,
            "a target parameter is tracked or lives on the autodiff device"
        );
    }
}
