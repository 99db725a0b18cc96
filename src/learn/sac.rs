//! Soft actor-critic with automatic entropy tuning (Haarnoja et al. 2018, "SAC and
//! applications"), as CleanRL's `sac_continuous_action.py` and Stable-Baselines3's `SAC`: twin
//! Q critics with Polyak targets, a tanh-squashed Gaussian actor, and a learned temperature
//! alpha that drives the policy's entropy toward `-action_dim`.
//!
//! Per environment step, after `learning_starts` random steps: one critic update on a replay
//! batch (targets from the target critics and a fresh next-action sample), one actor update
//! through the updated critics, one temperature update, one Polyak step.

use std::path::Path;

use burn::module::{Module, Param};
use burn::optim::{GradientsParams, ModuleOptimizer};
use burn::tensor::Tensor;
use serde::{Deserialize, Serialize};

use crate::control::Controller;
use crate::error::{Error, Result};
use crate::learn::agent::{
    Actor, Agent, Experience, PolicyController, Transition, UpdateStats, critic_input,
};
use crate::learn::checkpoint::{
    load_network, load_optimizer, named_ids, save_network, save_optimizer,
};
use crate::learn::mlp::{Mlp, MlpConfig};
use crate::learn::optim::adam;
use crate::learn::policy::{ActionScale, GaussianPolicy};
use crate::learn::replay::PrioritizedConfig;
use crate::learn::target::{fresh_copy, polyak_update};
use crate::learn::{autodiff, batch, cpu, scalar, values};
use crate::plant::PlantSpec;

/// The `[sac]` section of a training config.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SacConfig {
    /// Actor network.
    pub actor: MlpConfig,
    /// Each critic network.
    pub critic: MlpConfig,
    /// Actor learning rate (Adam).
    pub actor_lr: f64,
    /// Critic learning rate (Adam).
    pub critic_lr: f64,
    /// Temperature learning rate (Adam, on log alpha).
    pub alpha_lr: f64,
    /// Initial temperature alpha.
    pub initial_alpha: f64,
    /// Target entropy; `-action_dim` when absent.
    pub target_entropy: Option<f64>,
    /// Discount.
    pub gamma: f64,
    /// Polyak rate of the target critics.
    pub tau: f64,
    /// Replay batch size.
    pub batch_size: usize,
    /// Replay capacity in transitions.
    pub buffer_size: usize,
    /// Steps of uniform random actions before learning starts.
    pub learning_starts: u64,
    /// Per-parameter gradient norm clip (burn's `GradientClipping::Norm`); none when absent.
    pub grad_clip_norm: Option<f64>,
    /// Prioritized replay on |TD error|; uniform when absent.
    pub prioritized: Option<PrioritizedConfig>,
}

impl Default for SacConfig {
    fn default() -> Self {
        Self {
            actor: MlpConfig::default(),
            critic: MlpConfig::default(),
            actor_lr: 1e-3,
            critic_lr: 1e-3,
            alpha_lr: 1e-3,
            initial_alpha: 1.0,
            target_entropy: None,
            gamma: 0.99,
            tau: 0.005,
            batch_size: 256,
            buffer_size: 1_000_000,
            learning_starts: 1000,
            grad_clip_norm: None,
            prioritized: None,
        }
    }
}

impl SacConfig {
    /// Checks every field.
    pub fn validate(&self) -> Result<()> {
        self.actor.validate("sac.actor")?;
        self.critic.validate("sac.critic")?;
        let rates = [
            self.actor_lr,
            self.critic_lr,
            self.alpha_lr,
            self.initial_alpha,
        ];
        if rates.iter().any(|r| !(r.is_finite() && *r > 0.0)) {
            return Err(Error::Config(
                "sac: learning rates and initial_alpha must be > 0".into(),
            ));
        }
        if !(0.0..=1.0).contains(&self.gamma) || !(0.0..=1.0).contains(&self.tau) {
            return Err(Error::Config("sac: gamma and tau must be in [0, 1]".into()));
        }
        if self.batch_size == 0 || self.buffer_size < self.batch_size {
            return Err(Error::Config(
                "sac: need 1 <= batch_size <= buffer_size".into(),
            ));
        }
        Ok(())
    }
}

/// Two Q networks over (observation, squashed action).
#[derive(Module, Debug)]
pub struct TwinQ {
    q1: Mlp,
    q2: Mlp,
}

impl TwinQ {
    fn new(config: &MlpConfig, inputs: usize, device: &burn::tensor::Device) -> Self {
        Self {
            q1: config.init(inputs, 1, device),
            q2: config.init(inputs, 1, device),
        }
    }

    /// Both critics' values, `n x 1` each.
    pub fn forward(&self, input: Tensor<2>) -> (Tensor<2>, Tensor<2>) {
        (self.q1.forward(input.clone()), self.q2.forward(input))
    }
}

/// The learned temperature, as log alpha.
#[derive(Module, Debug)]
pub struct Temperature {
    log_alpha: Param<Tensor<1>>,
}

impl Actor for GaussianPolicy {
    fn greedy(&self, observations: Tensor<2>) -> Tensor<2> {
        self.distribution(observations).0.tanh()
    }
}

/// A SAC agent.
pub struct Sac {
    config: SacConfig,
    obs_dim: usize,
    action_dim: usize,
    scale: ActionScale,
    target_entropy: f64,
    actor: GaussianPolicy,
    critic: TwinQ,
    critic_target: TwinQ,
    temperature: Temperature,
    actor_optimizer: ModuleOptimizer,
    critic_optimizer: ModuleOptimizer,
    alpha_optimizer: ModuleOptimizer,
    experience: Experience,
}

impl Sac {
    /// A fresh agent for `spec`, its networks initialized from the backend seeded with `seed`.
    pub fn new(config: SacConfig, spec: &PlantSpec, seed: u64) -> Result<Self> {
        config.validate()?;
        let (obs_dim, action_dim) = (spec.observation_space.dim(), spec.action_space.dim());
        let scale = ActionScale::of(&spec.action_space)?;
        crate::learn::seed_backend(seed);
        let device = autodiff();
        let actor = GaussianPolicy::new(&config.actor, obs_dim, action_dim, &device);
        let critic = TwinQ::new(&config.critic, obs_dim + action_dim, &device);
        let critic_target = fresh_copy(&critic, &cpu());
        let log_alpha = Tensor::<1>::from_floats([config.initial_alpha.ln() as f32], &device);
        let temperature = Temperature {
            log_alpha: Param::from_tensor(log_alpha),
        };
        Ok(Self {
            target_entropy: config.target_entropy.unwrap_or(-(action_dim as f64)),
            actor_optimizer: adam(config.grad_clip_norm),
            critic_optimizer: adam(config.grad_clip_norm),
            alpha_optimizer: adam(None),
            experience: Experience::new(
                (obs_dim, action_dim),
                config.buffer_size,
                config.prioritized.as_ref(),
                config.learning_starts,
                config.batch_size,
                seed ^ 0x5AC0_5AC0,
            ),
            obs_dim,
            action_dim,
            scale,
            actor,
            critic,
            critic_target,
            temperature,
            config,
        })
    }

    /// An agent restored from a checkpoint directory written by [`Agent::save`].
    pub fn load(
        config: SacConfig,
        spec: &PlantSpec,
        dir: &Path,
        state: serde_json::Value,
    ) -> Result<Self> {
        let mut agent = Self::new(config, spec, 0)?;
        let saved = agent.experience.restore(dir, state)?;
        let ids = |name: &str| named_ids(&saved, name, dir);
        agent.actor = load_network(agent.actor, dir, "actor", ids("actor")?)?;
        agent.critic = load_network(agent.critic, dir, "critic", ids("critic")?)?;
        agent.critic_target = load_network(
            agent.critic_target,
            dir,
            "critic_target",
            ids("critic_target")?,
        )?;
        agent.temperature =
            load_network(agent.temperature, dir, "temperature", ids("temperature")?)?;
        agent.actor_optimizer = load_optimizer(agent.actor_optimizer, dir, "actor")?;
        agent.critic_optimizer = load_optimizer(agent.critic_optimizer, dir, "critic")?;
        agent.alpha_optimizer = load_optimizer(agent.alpha_optimizer, dir, "temperature")?;
        Ok(agent)
    }

    /// The greedy policy of a checkpoint, for evaluation.
    pub fn load_policy(
        config: SacConfig,
        spec: &PlantSpec,
        dir: &Path,
        state: serde_json::Value,
    ) -> Result<Box<dyn Controller>> {
        let (obs_dim, action_dim) = (spec.observation_space.dim(), spec.action_space.dim());
        let actor = GaussianPolicy::new(&config.actor, obs_dim, action_dim, &cpu());
        let saved = Experience::saved_ids(dir, state)?;
        let ids = named_ids(&saved, "actor", dir)?;
        let actor = load_network(actor, dir, "actor", ids)?;
        Ok(Box::new(PolicyController::new(
            &actor,
            ActionScale::of(&spec.action_space)?,
            obs_dim,
        )))
    }

    fn alpha(&self) -> Result<f64> {
        Ok(scalar(self.temperature.log_alpha.val().detach())?.exp())
    }

    fn update(&mut self, progress: f64) -> Result<UpdateStats> {
        let (n, o, m) = (self.config.batch_size, self.obs_dim, self.action_dim);
        let sample = self
            .experience
            .replay
            .sample(n, progress, self.experience.noise.rng());
        let (device, plain) = (autodiff(), cpu());
        let alpha = self.alpha()?;

        // Critic targets, without gradients: r + gamma (1 - done) (min Q'(s', a') - alpha log pi(a'|s')).
        let next_obs = batch(&sample.next_observations, n, o, &plain);
        let next = self
            .actor
            .valid()
            .sample(next_obs.clone(), self.experience.noise.tensor(n, m, &plain));
        let (tq1, tq2) = self
            .critic_target
            .forward(critic_input(next_obs, next.squashed));
        let soft_next = values(tq1.min_pair(tq2) - next.log_prob.mul_scalar(alpha))?;
        let targets: Vec<f64> = (0..n)
            .map(|k| {
                sample.rewards[k] + self.config.gamma * (1.0 - sample.terminals[k]) * soft_next[k]
            })
            .collect();

        // Critic step on the importance-weighted squared TD errors of both critics.
        let obs = batch(&sample.observations, n, o, &device);
        let actions = batch(&self.scale.to_squashed(&sample.actions), n, m, &device);
        let (q1, q2) = self.critic.forward(critic_input(obs.clone(), actions));
        let targets = batch(&targets, n, 1, &device);
        let weights = batch(&sample.weights, n, 1, &device);
        let td1 = q1 - targets.clone();
        let td2 = q2 - targets;
        let priorities = values(td1.clone().abs().detach())?;
        let critic_loss = (weights * (td1.square() + td2.square())).mean();
        let critic_loss_value = scalar(critic_loss.clone().detach())?;
        let grads = GradientsParams::from_grads(critic_loss.backward(), &self.critic);
        self.critic = self
            .critic_optimizer
            .step(self.config.critic_lr, self.critic.clone(), grads);
        self.experience
            .replay
            .update_priorities(&sample.indices, &priorities);

        // Actor step: minimize alpha log pi(a|s) - min Q(s, a) with a reparameterized sample.
        let policy_sample = self
            .actor
            .sample(obs.clone(), self.experience.noise.tensor(n, m, &device));
        let (q1, q2) = self
            .critic
            .forward(critic_input(obs, policy_sample.squashed));
        let actor_loss =
            (policy_sample.log_prob.clone().mul_scalar(alpha) - q1.min_pair(q2)).mean();
        let actor_loss_value = scalar(actor_loss.clone().detach())?;
        let grads = GradientsParams::from_grads(actor_loss.backward(), &self.actor);
        self.actor = self
            .actor_optimizer
            .step(self.config.actor_lr, self.actor.clone(), grads);

        // Temperature step: minimize -log alpha (log pi + target entropy).
        let mean_log_prob = values(policy_sample.log_prob.detach())?.iter().sum::<f64>() / n as f64;
        let alpha_loss = self
            .temperature
            .log_alpha
            .val()
            .mul_scalar(-(mean_log_prob + self.target_entropy))
            .sum();
        let grads = GradientsParams::from_grads(alpha_loss.backward(), &self.temperature);
        self.temperature =
            self.alpha_optimizer
                .step(self.config.alpha_lr, self.temperature.clone(), grads);

        self.critic_target = polyak_update(
            self.critic_target.clone(),
            &self.critic,
            self.config.tau,
            &plain,
        );
        self.experience.updates += 1;
        Ok(UpdateStats {
            updates: 1,
            critic_loss: critic_loss_value,
            actor_loss: actor_loss_value,
            extra: alpha,
        })
    }
}

impl Agent for Sac {
    fn act(&mut self, observation: &[f64], explore: bool) -> Result<Vec<f64>> {
        crate::error::check_vector("observation", observation, self.obs_dim)?;
        if let Some(action) = self.experience.warm_up_action(explore, &self.scale) {
            return Ok(action);
        }
        let plain = cpu();
        let obs = batch(observation, 1, self.obs_dim, &plain);
        let actor = self.actor.valid();
        let squashed = if explore {
            actor
                .sample(
                    obs,
                    self.experience.noise.tensor(1, self.action_dim, &plain),
                )
                .squashed
        } else {
            actor.greedy(obs)
        };
        Ok(self.scale.to_action(&values(squashed)?))
    }

    fn observe(&mut self, t: &Transition<'_>, progress: f64) -> Result<Option<UpdateStats>> {
        if !self.experience.record(t) {
            return Ok(None);
        }
        self.update(progress).map(Some)
    }

    fn save(&self, dir: &Path) -> Result<serde_json::Value> {
        let ids = vec![
            save_network(&self.actor, dir, "actor")?,
            save_network(&self.critic, dir, "critic")?,
            save_network(&self.critic_target, dir, "critic_target")?,
            save_network(&self.temperature, dir, "temperature")?,
        ];
        save_optimizer(&self.actor_optimizer, dir, "actor")?;
        save_optimizer(&self.critic_optimizer, dir, "critic")?;
        save_optimizer(&self.alpha_optimizer, dir, "temperature")?;
        self.experience.save(dir, ids)
    }

    fn policy(&self) -> Result<Box<dyn Controller>> {
        Ok(Box::new(PolicyController::new(
            &self.actor,
            self.scale.clone(),
            self.obs_dim,
        )))
    }

    fn updates(&self) -> u64 {
        self.experience.updates
    }
}
