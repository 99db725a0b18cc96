//! Policies with action bounds: a deterministic one (DDPG: `tanh` of an MLP, scaled to the action
//! box) and a tanh-squashed Gaussian (SAC: reparameterized samples and their exact
//! log-densities). Noise comes in as a tensor drawn by the caller from its own seeded stream, so
//! a run's randomness is all in generators a checkpoint can save.

use burn::module::Module;
use burn::tensor::{Device, Tensor};

use crate::learn::mlp::{Mlp, MlpConfig};
use crate::plant::BoxSpace;

/// Maps `[-1, 1]` to an action box: `a = center + half_width * y`.
#[derive(Clone, Debug, PartialEq)]
pub struct ActionScale {
    /// Box centers.
    pub center: Vec<f64>,
    /// Box half widths.
    pub half_width: Vec<f64>,
}

impl ActionScale {
    /// The scale of a bounded space (every component finite).
    pub fn of(space: &BoxSpace) -> crate::Result<Self> {
        if space.low.iter().chain(&space.high).any(|v| !v.is_finite()) {
            return Err(crate::Error::Config(
                "learning needs a bounded action space".into(),
            ));
        }
        Ok(Self {
            center: space
                .low
                .iter()
                .zip(&space.high)
                .map(|(l, h)| 0.5 * (l + h))
                .collect(),
            half_width: space
                .low
                .iter()
                .zip(&space.high)
                .map(|(l, h)| 0.5 * (h - l))
                .collect(),
        })
    }
}

/// A deterministic policy: `y = tanh(MLP(obs))` in `[-1, 1]^m`.
#[derive(Module, Debug)]
pub struct DeterministicPolicy {
    net: Mlp,
}

impl DeterministicPolicy {
    /// A policy from `obs_dim` to `action_dim`.
    pub fn new(config: &MlpConfig, obs_dim: usize, action_dim: usize, device: &Device) -> Self {
        Self {
            net: config.init(obs_dim, action_dim, device),
        }
    }

    /// Squashed actions for a batch of observations.
    pub fn forward(&self, observations: Tensor<2>) -> Tensor<2> {
        self.net.forward(observations).tanh()
    }

    /// The same policy with its output layer zero: `y = 0` everywhere until it learns.
    pub fn zero_output(self) -> Self {
        Self {
            net: self.net.zero_output(),
        }
    }
}

/// Bounds of the Gaussian's log standard deviation (CleanRL's SAC).
const LOG_STD_MIN: f64 = -5.0;
const LOG_STD_MAX: f64 = 2.0;

/// A tanh-squashed Gaussian policy: `u ~ N(mu(obs), sigma(obs)^2)`, `y = tanh(u)`.
#[derive(Module, Debug)]
pub struct GaussianPolicy {
    net: Mlp,
    #[module(skip)]
    action_dim: usize,
}

/// A reparameterized sample of a [`GaussianPolicy`].
pub struct Sample {
    /// Squashed actions `y = tanh(u)`, `n x m`.
    pub squashed: Tensor<2>,
    /// log pi(y | obs) of each row, `n x 1`, including the tanh correction.
    pub log_prob: Tensor<2>,
    /// `tanh(mu)`: the policy's deterministic (evaluation) action.
    pub mean: Tensor<2>,
    /// The pre-squash `(mu, log sigma)` the sample was drawn from (a trust region's reference
    /// for the step this sample's loss takes).
    pub distribution: (Tensor<2>, Tensor<2>),
}

impl GaussianPolicy {
    /// A policy from `obs_dim` to `action_dim`.
    pub fn new(config: &MlpConfig, obs_dim: usize, action_dim: usize, device: &Device) -> Self {
        Self {
            net: config.init(obs_dim, 2 * action_dim, device),
            action_dim,
        }
    }

    /// The same policy with a zero output layer: mean 0 (a greedy output of exactly 0) and log
    /// standard deviation at the middle of its range (sigma = e^-1.5 ~ 0.22) at every input.
    pub fn zero_output(self) -> Self {
        Self {
            net: self.net.zero_output(),
            action_dim: self.action_dim,
        }
    }

    /// Mean and log standard deviation of the pre-squash Gaussian.
    pub fn distribution(&self, observations: Tensor<2>) -> (Tensor<2>, Tensor<2>) {
        let out = self.net.forward(observations);
        let m = self.action_dim;
        let mean = out.clone().narrow(1, 0, m);
        // tanh into [LOG_STD_MIN, LOG_STD_MAX]: smooth, unlike a clamp.
        let log_std = out
            .narrow(1, m, m)
            .tanh()
            .add_scalar(1.0)
            .mul_scalar(0.5 * (LOG_STD_MAX - LOG_STD_MIN))
            .add_scalar(LOG_STD_MIN);
        (mean, log_std)
    }

    /// KL(self || other) of the pre-squash Gaussians per row, `n x 1` (the squash is a
    /// bijection, so this is also the KL of the squashed policies).
    pub fn kl_divergence(&self, other: &Self, observations: Tensor<2>) -> Tensor<2> {
        let theirs = other.distribution(observations.clone());
        self.kl_to(theirs, observations)
    }

    /// KL(self || other) per row as [`Self::kl_divergence`], with other's `(mean, log_std)` at
    /// `observations` given (a line search compares many candidates to one policy).
    pub fn kl_to(
        &self,
        (other_mean, other_log_std): (Tensor<2>, Tensor<2>),
        observations: Tensor<2>,
    ) -> Tensor<2> {
        let (mean, log_std) = self.distribution(observations);
        let variance_ratio = (log_std.clone() - other_log_std.clone())
            .mul_scalar(2.0)
            .exp();
        let shift = (mean - other_mean).square() / other_log_std.clone().mul_scalar(2.0).exp();
        ((other_log_std - log_std) + (variance_ratio + shift).mul_scalar(0.5) - 0.5).sum_dim(1)
    }

    /// `u = mu + sigma * noise` squashed, with its log-density; `noise` is standard normal,
    /// `n x m`.
    pub fn sample(&self, observations: Tensor<2>, noise: Tensor<2>) -> Sample {
        let (mean, log_std) = self.distribution(observations);
        let distribution = (mean.clone(), log_std.clone());
        let u = mean.clone() + log_std.clone().exp() * noise.clone();
        let squashed = u.tanh();
        // log N(u; mu, sigma) = -noise^2 / 2 - log sigma - log(2 pi) / 2, minus
        // log(1 - tanh(u)^2) for the squash (1e-6 keeps the log finite at |y| -> 1).
        let log_two_pi = (2.0 * std::f64::consts::PI).ln();
        let gaussian = noise.square().mul_scalar(-0.5) - log_std - log_two_pi / 2.0;
        let correction = squashed.clone().square().neg().add_scalar(1.0 + 1e-6).log();
        let log_prob = (gaussian - correction).sum_dim(1);
        Sample {
            squashed,
            log_prob,
            mean: mean.tanh(),
            distribution,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learn::noise::NoiseStream;
    use crate::learn::{autodiff, batch, cpu, seed_backend, values};

    #[test]
    fn the_squashed_gaussian_log_density_integrates_to_one() {
        // One action dim: integrate pi(y) over y in (-1, 1) numerically via the change of
        // variables; the density must integrate to 1 within the quadrature error.
        seed_backend(1);
        let policy = GaussianPolicy::new(&MlpConfig::default(), 2, 1, &cpu());
        let n = 4001;
        let noise: Vec<f64> = (0..n)
            .map(|k| -6.0 + 12.0 * k as f64 / (n - 1) as f64)
            .collect();
        let obs: Vec<f64> = (0..n).flat_map(|_| [0.3, -0.7]).collect();
        let sample = policy.sample(batch(&obs, n, 2, &cpu()), batch(&noise, n, 1, &cpu()));
        let y = values(sample.squashed).unwrap();
        let log_p = values(sample.log_prob).unwrap();
        // Trapezoid rule in y (monotone in the noise).
        let integral: f64 = (1..n)
            .map(|k| 0.5 * (log_p[k].exp() + log_p[k - 1].exp()) * (y[k] - y[k - 1]))
            .sum();
        // The tails beyond 6 sigma hold 2e-9 of the mass; the 1e-6 in the correction and f32
        // arithmetic cost a few 1e-4 at most.
        assert!((integral - 1.0).abs() < 2e-3, "{integral}");
    }

    #[test]
    fn a_training_sample_carries_the_distribution_of_the_policy_it_came_from() {
        // The trust region takes its reference, the pre-step policy at the batch, from the
        // training sample instead of a second forward pass: the two must agree bit for bit.
        seed_backend(4);
        let policy = GaussianPolicy::new(&MlpConfig::default(), 3, 2, &autodiff());
        let x: Vec<f64> = (0..15).map(|k| (0.7 * k as f64).cos()).collect();
        let noise: Vec<f64> = (0..10).map(|k| (1.3 * k as f64).sin()).collect();
        let sample = policy.sample(
            batch(&x, 5, 3, &autodiff()),
            batch(&noise, 5, 2, &autodiff()),
        );
        let (mean, log_std) = policy.valid().distribution(batch(&x, 5, 3, &cpu()));
        assert_eq!(
            values(sample.distribution.0).unwrap(),
            values(mean).unwrap()
        );
        assert_eq!(
            values(sample.distribution.1).unwrap(),
            values(log_std).unwrap()
        );
    }

    #[test]
    fn the_analytic_kl_matches_a_monte_carlo_estimate() {
        // KL(p || q) = E_p[log p(u) - log q(u)] for the pre-squash Gaussians of two networks,
        // sampled in f64 from their means and standard deviations at a few observations: the
        // formula, its sum over action dimensions and its direction (the samples are p's).
        let config = MlpConfig {
            width: 16,
            depth: 2,
            ..Default::default()
        };
        seed_backend(5);
        let p = GaussianPolicy::new(&config, 3, 2, &cpu());
        seed_backend(6);
        let q = GaussianPolicy::new(&config, 3, 2, &cpu());
        let (rows, m, draws) = (4, 2, 200_000);
        let obs: Vec<f64> = (0..rows * 3).map(|k| (0.7 * k as f64).cos()).collect();
        let x = || batch(&obs, rows, 3, &cpu());
        let analytic = values(p.kl_divergence(&q, x())).unwrap();
        let (mean_p, log_std_p) = p.distribution(x());
        let (mean_q, log_std_q) = q.distribution(x());
        let [mu_p, ls_p, mu_q, ls_q] =
            [mean_p, log_std_p, mean_q, log_std_q].map(|t| values(t).unwrap());
        let mut noise = NoiseStream::new(9);
        for (r, analytic) in analytic.iter().enumerate() {
            let z = noise.normals(draws * m);
            let log_ratios: Vec<f64> = z
                .chunks(m)
                .map(|z| {
                    (0..m)
                        .map(|j| {
                            let i = r * m + j;
                            let u = mu_p[i] + ls_p[i].exp() * z[j];
                            let w = (u - mu_q[i]) / ls_q[i].exp();
                            -0.5 * z[j] * z[j] - ls_p[i] + 0.5 * w * w + ls_q[i]
                        })
                        .sum::<f64>()
                })
                .collect();
            let n = draws as f64;
            let estimate = log_ratios.iter().sum::<f64>() / n;
            let variance = log_ratios
                .iter()
                .map(|l| (l - estimate).powi(2))
                .sum::<f64>()
                / (n - 1.0);
            let standard_error = (variance / n).sqrt();
            // Five standard errors, plus f32 rounding of the analytic value.
            let tolerance = 5.0 * standard_error + 1e-4 * (1.0 + estimate.abs());
            assert!(
                (analytic - estimate).abs() <= tolerance,
                "row {r}: analytic {analytic} against Monte Carlo {estimate} +- {standard_error}"
            );
        }
    }

    #[test]
    fn an_action_scale_is_the_box_center_and_half_width() {
        let scale = ActionScale::of(&BoxSpace::uniform(2, -2.0, 4.0)).unwrap();
        assert_eq!(
            (scale.center, scale.half_width),
            (vec![1.0; 2], vec![3.0; 2])
        );
        assert!(ActionScale::of(&BoxSpace::uniform(1, f64::NEG_INFINITY, 0.0)).is_err());
    }
}
