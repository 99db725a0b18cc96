//! Proximal policy optimization (Schulman et al. 2017), as CleanRL's `ppo_continuous_action.py`:
//! a Gaussian policy with a state-independent log standard deviation and a separate value
//! network, rollouts of `rollout_steps` transitions, GAE, and `epochs` passes of shuffled
//! minibatches on the clipped surrogate plus the (clipped) value loss, with the global gradient
//! norm clipped, the learning rate annealed to 0, and an optional KL early stop (an epoch loop
//! ends once the approximate KL passes `target_kl`). Observations and rewards are normalized by
//! running statistics as Gymnasium's `NormalizeObservation` / `NormalizeReward` wrappers do.
//!
//! The policy acts in the box's normalized units y (action = center + half_width clip(y, -1, 1)),
//! and its log-densities are of the unclipped y.

use std::path::Path;

use burn::module::{Module, Param};
use burn::optim::{GradientsParams, ModuleOptimizer};
use burn::tensor::{Device, Tensor};
use rand::seq::SliceRandom;
use serde::{Deserialize, Serialize};

use crate::control::{Controller, ControllerConfig};
use crate::error::{Error, Result};
use crate::learn::agent::{Agent, Transition, UpdateStats};
use crate::learn::checkpoint::{
    load_network, load_optimizer, named_ids, save_network, save_optimizer,
};
use crate::learn::gae::{GaeStep, gae};
use crate::learn::mlp::{Activation, Mlp, MlpConfig};
use crate::learn::noise::NoiseStream;
use crate::learn::normalize::RunningNorm;
use crate::learn::off_policy::{Actor, PolicyController};
use crate::learn::optim::{adam, clip_global_norm};
use crate::learn::residual::{ActionMap, WarmStart};
use crate::learn::{autodiff, batch, cpu, scalar, values};
use crate::plant::Plant;

/// The `[ppo]` section of a training config.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(default)]
pub struct PpoConfig {
    /// Policy mean network.
    pub actor: MlpConfig,
    /// Value network.
    pub critic: MlpConfig,
    /// Adam learning rate at the start.
    pub learning_rate: f64,
    /// Anneal the learning rate linearly to 0 over the budget.
    pub anneal_lr: bool,
    /// Transitions per rollout.
    pub rollout_steps: usize,
    /// Minibatches per epoch.
    pub minibatches: usize,
    /// Passes over each rollout.
    pub epochs: usize,
    /// Discount.
    pub gamma: f64,
    /// GAE lambda.
    pub gae_lambda: f64,
    /// Surrogate clip range.
    pub clip: f64,
    /// Clip the value loss around the rollout's values too.
    pub clip_value_loss: bool,
    /// Entropy bonus coefficient.
    pub entropy_coef: f64,
    /// Value loss coefficient.
    pub value_coef: f64,
    /// Global gradient norm clip.
    pub max_grad_norm: f64,
    /// Stop a rollout's epochs once the approximate KL exceeds this; never when absent.
    pub target_kl: Option<f64>,
    /// Normalize advantages per minibatch.
    pub normalize_advantages: bool,
    /// Normalize observations by running statistics.
    pub normalize_observations: bool,
    /// Scale rewards by the running standard deviation of the discounted return.
    pub normalize_rewards: bool,
    /// Initial log standard deviation of the policy (in normalized action units).
    pub initial_log_std: f64,
    /// The warm start (`policy_base`, `residual_scale`): none by default.
    #[serde(flatten)]
    pub warm_start: WarmStart,
}

impl Default for PpoConfig {
    fn default() -> Self {
        let tanh64 = MlpConfig {
            width: 64,
            depth: 2,
            activation: Activation::Tanh,
        };
        Self {
            actor: tanh64.clone(),
            critic: tanh64,
            learning_rate: 3e-4,
            anneal_lr: true,
            rollout_steps: 2048,
            minibatches: 32,
            epochs: 10,
            gamma: 0.99,
            gae_lambda: 0.95,
            clip: 0.2,
            clip_value_loss: true,
            entropy_coef: 0.0,
            value_coef: 0.5,
            max_grad_norm: 0.5,
            target_kl: None,
            normalize_advantages: true,
            normalize_observations: true,
            normalize_rewards: true,
            initial_log_std: 0.0,
            warm_start: WarmStart::NONE,
        }
    }
}

impl PpoConfig {
    /// Checks every field.
    pub fn validate(&self) -> Result<()> {
        self.actor.validate("ppo.actor")?;
        self.critic.validate("ppo.critic")?;
        let bad = |what: &str| Err(Error::Config(format!("ppo: {what}")));
        if !(self.learning_rate.is_finite() && self.learning_rate > 0.0) {
            return bad("learning_rate must be > 0");
        }
        if self.rollout_steps < 2
            || self.minibatches == 0
            || self.minibatches > self.rollout_steps
            || self.epochs == 0
        {
            return bad("need rollout_steps >= 2, 1 <= minibatches <= rollout_steps, epochs >= 1");
        }
        if !(0.0..=1.0).contains(&self.gamma) || !(0.0..=1.0).contains(&self.gae_lambda) {
            return bad("gamma and gae_lambda must be in [0, 1]");
        }
        let nonneg = [
            self.clip,
            self.entropy_coef,
            self.value_coef,
            self.max_grad_norm,
        ];
        if nonneg.iter().any(|v| !(v.is_finite() && *v >= 0.0))
            || self.target_kl.is_some_and(|k| k.is_nan() || k <= 0.0)
        {
            return bad(
                "clip, entropy_coef, value_coef, max_grad_norm must be >= 0 and target_kl > 0",
            );
        }
        if !self.initial_log_std.is_finite() {
            return bad("initial_log_std must be finite");
        }
        self.warm_start.validate("ppo")
    }
}

/// The policy mean, its log standard deviation, and the value network.
#[derive(Module, Debug)]
pub struct ActorCritic {
    actor: Mlp,
    log_std: Param<Tensor<2>>,
    critic: Mlp,
}

impl ActorCritic {
    fn new(config: &PpoConfig, obs_dim: usize, action_dim: usize, device: &Device) -> Self {
        let log_std =
            Tensor::<2>::zeros([1, action_dim], device).add_scalar(config.initial_log_std);
        Self {
            actor: config.actor.init(obs_dim, action_dim, device),
            log_std: Param::from_tensor(log_std),
            critic: config.critic.init(obs_dim, 1, device),
        }
    }

    /// log N(y; mu(obs), sigma^2) per row, `n x 1`, and the means mu(obs).
    fn log_prob(&self, observations: Tensor<2>, y: Tensor<2>) -> (Tensor<2>, Tensor<2>) {
        let mean = self.actor.forward(observations);
        let [n, _] = mean.dims();
        let log_std = self.log_std.val().expand([n as i64, -1]);
        let z = (y - mean.clone()) / log_std.clone().exp();
        let log_two_pi = (2.0 * std::f64::consts::PI).ln();
        let log_prob = (z.square().mul_scalar(-0.5) - log_std - log_two_pi / 2.0).sum_dim(1);
        (log_prob, mean)
    }

    /// V(obs), `n x 1`.
    fn value(&self, observations: Tensor<2>) -> Tensor<2> {
        self.critic.forward(observations)
    }
}

impl Actor for ActorCritic {
    fn greedy(&self, observations: Tensor<2>) -> Tensor<2> {
        self.actor.forward(observations).clamp(-1.0, 1.0)
    }
}

/// The transitions of the current rollout, normalized as the networks see them.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
struct Rollout {
    observations: Vec<f64>,
    next_observations: Vec<f64>,
    samples: Vec<f64>,
    log_probs: Vec<f64>,
    rewards: Vec<f64>,
    terminated: Vec<bool>,
    ended: Vec<bool>,
}

impl Rollout {
    fn len(&self) -> usize {
        self.rewards.len()
    }
}

/// What the last exploring `act` drew, for the `observe` that follows.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Pending {
    observation: Vec<f64>,
    sample: Vec<f64>,
    log_prob: f64,
}

/// What the sidecar keeps of a PPO agent.
#[derive(Serialize, Deserialize)]
struct PpoState {
    steps: u64,
    updates: u64,
    noise: NoiseStream,
    observation_norm: Option<RunningNorm>,
    return_norm: Option<(RunningNorm, f64)>,
    rollout: Rollout,
    ids: Vec<(String, Vec<u64>)>,
}

/// A PPO agent.
pub struct Ppo {
    config: PpoConfig,
    obs_dim: usize,
    action_dim: usize,
    actions: ActionMap,
    model: ActorCritic,
    optimizer: ModuleOptimizer,
    observation_norm: Option<RunningNorm>,
    /// Running statistics of the discounted return (only its variance is used: the clip is
    /// moot, and finite so the state stays JSON), and the return itself.
    return_norm: Option<(RunningNorm, f64)>,
    rollout: Rollout,
    pending: Option<Pending>,
    noise: NoiseStream,
    steps: u64,
    updates: u64,
}

impl Ppo {
    /// A fresh agent for `plant`, its networks initialized from the backend seeded with
    /// `seed`; `controllers` configures the reference law of a warm start.
    pub fn new(
        config: PpoConfig,
        plant: &dyn Plant,
        controllers: &ControllerConfig,
        seed: u64,
    ) -> Result<Self> {
        config.validate()?;
        let spec = plant.spec();
        let (obs_dim, action_dim) = (spec.observation_space.dim(), spec.action_space.dim());
        let actions = config.warm_start.action_map(plant, controllers)?;
        crate::learn::seed_backend(seed);
        let mut model = ActorCritic::new(&config, obs_dim, action_dim, &autodiff());
        if actions.is_residual() {
            model.actor = model.actor.zero_output();
        }
        Ok(Self {
            actions,
            model,
            optimizer: adam(None),
            observation_norm: config
                .normalize_observations
                .then(|| RunningNorm::new(obs_dim, 10.0)),
            return_norm: config
                .normalize_rewards
                .then(|| (RunningNorm::new(1, f64::MAX), 0.0)),
            rollout: Rollout::default(),
            pending: None,
            noise: NoiseStream::new(seed ^ 0x9909_9909),
            steps: 0,
            updates: 0,
            obs_dim,
            action_dim,
            config,
        })
    }

    /// An agent restored from a checkpoint directory written by [`Agent::save`].
    pub fn load(
        config: PpoConfig,
        plant: &dyn Plant,
        controllers: &ControllerConfig,
        dir: &Path,
        state: serde_json::Value,
    ) -> Result<Self> {
        let mut agent = Self::new(config, plant, controllers, 0)?;
        let state: PpoState = serde_json::from_value(state)
            .map_err(|e| Error::Io(format!("{}: PPO state: {e}", dir.display())))?;
        agent.model = load_network(
            agent.model,
            dir,
            "model",
            named_ids(&state.ids, "model", dir)?,
        )?;
        agent.optimizer = load_optimizer(agent.optimizer, dir, "model")?;
        agent.noise = state.noise;
        agent.observation_norm = state.observation_norm;
        agent.return_norm = state.return_norm;
        agent.rollout = state.rollout;
        agent.steps = state.steps;
        agent.updates = state.updates;
        Ok(agent)
    }

    /// The greedy policy of a checkpoint, for evaluation.
    pub fn load_policy(
        config: PpoConfig,
        plant: &dyn Plant,
        controllers: &ControllerConfig,
        dir: &Path,
        state: serde_json::Value,
    ) -> Result<Box<dyn Controller>> {
        let spec = plant.spec();
        let (obs_dim, action_dim) = (spec.observation_space.dim(), spec.action_space.dim());
        let model = ActorCritic::new(&config, obs_dim, action_dim, &cpu());
        let state: PpoState = serde_json::from_value(state)
            .map_err(|e| Error::Io(format!("{}: PPO state: {e}", dir.display())))?;
        let model = load_network(model, dir, "model", named_ids(&state.ids, "model", dir)?)?;
        let actions = config.warm_start.action_map(plant, controllers)?;
        let controller =
            PolicyController::new(&model, actions, obs_dim).with_normalizer(state.observation_norm);
        Ok(Box::new(controller))
    }

    /// Learns from the full rollout, then clears it.
    fn update(&mut self, progress: f64) -> Result<UpdateStats> {
        let n = self.rollout.len();
        let targets = self.targets()?;
        let lr = if self.config.anneal_lr {
            self.config.learning_rate * (1.0 - progress).max(0.0)
        } else {
            self.config.learning_rate
        };
        let minibatch = n / self.config.minibatches;
        let mut order: Vec<usize> = (0..n).collect();
        let (mut sums, mut count) = ([0.0f64; 3], 0.0f64);
        'epochs: for _ in 0..self.config.epochs {
            order.shuffle(self.noise.rng());
            for chunk in order.chunks(minibatch).filter(|c| c.len() == minibatch) {
                let [value_loss, policy_loss, approx_kl] =
                    self.minibatch_step(chunk, &targets, lr)?;
                sums[0] += value_loss;
                sums[1] += policy_loss;
                sums[2] += approx_kl;
                count += 1.0;
                if self.config.target_kl.is_some_and(|k| approx_kl > k) {
                    break 'epochs;
                }
            }
        }
        self.rollout = Rollout::default();
        Ok(UpdateStats {
            updates: count as u64,
            critic_loss: sums[0] / count.max(1.0),
            actor_loss: sums[1] / count.max(1.0),
            extra: sums[2] / count.max(1.0),
        })
    }

    /// The rollout's GAE advantages and returns, with the values they start from.
    fn targets(&self) -> Result<Targets> {
        let (n, o) = (self.rollout.len(), self.obs_dim);
        let plain = cpu();
        let frozen = self.model.valid();
        let values_now = values(frozen.value(batch(&self.rollout.observations, n, o, &plain)))?;
        let values_next =
            values(frozen.value(batch(&self.rollout.next_observations, n, o, &plain)))?;
        let steps: Vec<GaeStep> = (0..n)
            .map(|k| GaeStep {
                reward: self.rollout.rewards[k],
                value: values_now[k],
                next_value: values_next[k],
                terminated: self.rollout.terminated[k],
                episode_end: self.rollout.ended[k],
            })
            .collect();
        let (advantages, returns) = gae(&steps, self.config.gamma, self.config.gae_lambda);
        Ok(Targets {
            advantages,
            returns,
            values: values_now,
        })
    }

    /// One gradient step on the rollout's rows `chunk` (the clipped surrogate, the value loss,
    /// the entropy bonus) at learning rate `lr`. Returns the value loss, the policy loss and
    /// the approximate KL.
    fn minibatch_step(&mut self, chunk: &[usize], targets: &Targets, lr: f64) -> Result<[f64; 3]> {
        let (o, m, minibatch) = (self.obs_dim, self.action_dim, chunk.len());
        let device = autodiff();
        let rows = |data: &[f64], width: usize| -> Vec<f64> {
            chunk
                .iter()
                .flat_map(|&k| data[k * width..(k + 1) * width].iter().copied())
                .collect()
        };
        let obs = batch(&rows(&self.rollout.observations, o), minibatch, o, &device);
        let samples = batch(&rows(&self.rollout.samples, m), minibatch, m, &device);
        let old_log_prob = batch(&rows(&self.rollout.log_probs, 1), minibatch, 1, &device);
        let mut adv = rows(&targets.advantages, 1);
        if self.config.normalize_advantages {
            let mean = adv.iter().sum::<f64>() / minibatch as f64;
            let sd = (adv.iter().map(|a| (a - mean).powi(2)).sum::<f64>()
                / (minibatch as f64 - 1.0).max(1.0))
            .sqrt();
            adv.iter_mut().for_each(|a| *a = (*a - mean) / (sd + 1e-8));
        }
        let adv = batch(&adv, minibatch, 1, &device);
        let ret = batch(&rows(&targets.returns, 1), minibatch, 1, &device);
        let old_value = batch(&rows(&targets.values, 1), minibatch, 1, &device);

        let (log_prob, mean) = self.model.log_prob(obs.clone(), samples);
        let log_ratio = log_prob - old_log_prob;
        let ratio = log_ratio.clone().exp();
        let clip = self.config.clip;
        let surrogate = (adv.clone().neg() * ratio.clone())
            .max_pair(adv.neg() * ratio.clone().clamp(1.0 - clip, 1.0 + clip));
        let policy_loss = self.config.warm_start.penalized(surrogate.mean(), mean);
        let value = self.model.value(obs);
        let value_loss = if self.config.clip_value_loss {
            let clipped = old_value.clone() + (value.clone() - old_value).clamp(-clip, clip);
            (value - ret.clone())
                .square()
                .max_pair((clipped - ret).square())
                .mean()
                .mul_scalar(0.5)
        } else {
            (value - ret).square().mean().mul_scalar(0.5)
        };
        // Entropy of the Gaussian: sum(log sigma) + m/2 (1 + log 2 pi).
        let entropy = self.model.log_std.val().sum();
        let loss = policy_loss.clone() + value_loss.clone().mul_scalar(self.config.value_coef)
            - entropy.mul_scalar(self.config.entropy_coef);
        let approx_kl = scalar(((ratio - 1.0) - log_ratio).mean().detach())?;
        let figures = [
            scalar(value_loss.detach())?,
            scalar(policy_loss.detach())?,
            approx_kl,
        ];
        let mut grads = GradientsParams::from_grads(loss.backward(), &self.model);
        clip_global_norm(&mut grads, &self.model, self.config.max_grad_norm)?;
        self.model = self.optimizer.step(lr, self.model.clone(), grads);
        self.updates += 1;
        Ok(figures)
    }
}

/// What PPO's minibatch steps fit: per rollout row, the advantage, the return and the value
/// it was estimated from (the clipped value loss's anchor).
struct Targets {
    advantages: Vec<f64>,
    returns: Vec<f64>,
    values: Vec<f64>,
}

impl Agent for Ppo {
    fn act(&mut self, observation: &[f64], time: f64, explore: bool) -> Result<Vec<f64>> {
        crate::error::check_vector("observation", observation, self.obs_dim)?;
        if explore && let Some(norm) = &mut self.observation_norm {
            norm.update(observation, 1);
        }
        let normalized = match &self.observation_norm {
            Some(norm) => norm.normalize(observation),
            None => observation.to_vec(),
        };
        let plain = cpu();
        let model = self.model.valid();
        let obs = batch(&normalized, 1, self.obs_dim, &plain);
        if !explore {
            return self
                .actions
                .act(observation, time, &values(model.greedy(obs))?);
        }
        let mean = values(model.actor.forward(obs))?;
        let log_std = values(model.log_std.val())?;
        let z = self.noise.normals(self.action_dim);
        let sample: Vec<f64> = (0..self.action_dim)
            .map(|k| mean[k] + log_std[k].exp() * z[k])
            .collect();
        let log_two_pi = (2.0 * std::f64::consts::PI).ln();
        let log_prob = (0..self.action_dim)
            .map(|k| -0.5 * z[k] * z[k] - log_std[k] - log_two_pi / 2.0)
            .sum();
        let clipped: Vec<f64> = sample.iter().map(|y| y.clamp(-1.0, 1.0)).collect();
        self.pending = Some(Pending {
            observation: normalized,
            sample,
            log_prob,
        });
        self.actions.act(observation, time, &clipped)
    }

    fn observe(&mut self, t: &Transition<'_>, progress: f64) -> Result<Option<UpdateStats>> {
        let pending = self.pending.take().ok_or_else(|| {
            Error::Config("PPO observes only transitions it chose with an exploring act".into())
        })?;
        let next = match &self.observation_norm {
            Some(norm) => norm.normalize(t.next_observation),
            None => t.next_observation.to_vec(),
        };
        let ended = t.terminated || t.truncated;
        let reward = match &mut self.return_norm {
            Some((norm, running)) => {
                *running = *running * self.config.gamma + t.reward;
                norm.update(&[*running], 1);
                if ended {
                    *running = 0.0;
                }
                (t.reward / (norm.var()[0] + 1e-8).sqrt()).clamp(-10.0, 10.0)
            }
            None => t.reward,
        };
        let r = &mut self.rollout;
        r.observations.extend_from_slice(&pending.observation);
        r.next_observations.extend_from_slice(&next);
        r.samples.extend_from_slice(&pending.sample);
        r.log_probs.push(pending.log_prob);
        r.rewards.push(reward);
        r.terminated.push(t.terminated);
        r.ended.push(ended);
        self.steps += 1;
        if self.rollout.len() < self.config.rollout_steps {
            return Ok(None);
        }
        self.update(progress).map(Some)
    }

    fn save(&self, dir: &Path) -> Result<serde_json::Value> {
        let ids = vec![save_network(&self.model, dir, "model")?];
        save_optimizer(&self.optimizer, dir, "model")?;
        let state = PpoState {
            steps: self.steps,
            updates: self.updates,
            noise: self.noise.clone(),
            observation_norm: self.observation_norm.clone(),
            return_norm: self.return_norm.clone(),
            rollout: self.rollout.clone(),
            ids,
        };
        serde_json::to_value(state).map_err(|e| Error::Io(e.to_string()))
    }

    fn policy(&self) -> Result<Box<dyn Controller>> {
        let controller =
            PolicyController::new(&self.model, self.actions.try_clone()?, self.obs_dim)
                .with_normalizer(self.observation_norm.clone());
        Ok(Box::new(controller))
    }

    fn updates(&self) -> u64 {
        self.updates
    }
}

/// Proximal policy optimization: `--algo ppo`, section `[ppo]`.
pub const PPO: crate::learn::agent::Algo =
    crate::learn::agent::Algo(&crate::learn::agent::AlgoEntry {
        name: "ppo",
        description: "Proximal policy optimization",
        section: "ppo",
        config_schema: crate::config::schema::<PpoConfig>,
        config: crate::learn::agent::typed_config::<PpoConfig>,
    });

crate::learn::agent::spec_only_algo_config!(PpoConfig, Ppo);
