//! Deep deterministic policy gradient (Lillicrap et al. 2016), as CleanRL's
//! `ddpg_continuous_action.py`: a deterministic tanh actor explored with Gaussian action noise,
//! one Q critic, Polyak targets of both, and per environment step (after `learning_starts`
//! random steps) one critic update toward r + gamma (1 - done) Q'(s', mu'(s')) and, every
//! `policy_frequency` updates, one actor update along dQ/da and one Polyak step.

use std::path::Path;

use burn::module::Module;
use burn::optim::{GradientsParams, ModuleOptimizer};
use burn::tensor::Tensor;
use serde::{Deserialize, Serialize};

use crate::control::{Controller, ControllerConfig};
use crate::error::{Error, Result};
use crate::learn::agent::{Agent, Transition, UpdateStats};
use crate::learn::checkpoint::{
    load_network, load_optimizer, named_ids, save_network, save_optimizer,
};
use crate::learn::mlp::{Mlp, MlpConfig};
use crate::learn::off_policy::{
    Actor, Experience, OffPolicyConfig, PolicyController, checkpoint_policy, critic_input,
};
use crate::learn::optim::adam;
use crate::learn::policy::DeterministicPolicy;
use crate::learn::residual::{ActionMap, WarmStart};
use crate::learn::target::{fresh_copy, frozen, polyak_update};
use crate::learn::{autodiff, batch, cpu, scalar, values};
use crate::plant::Plant;

/// The `[ddpg]` section of a training config.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(default)]
pub struct DdpgConfig {
    /// Actor network.
    pub actor: MlpConfig,
    /// Critic network.
    pub critic: MlpConfig,
    /// Actor learning rate (Adam).
    pub actor_lr: f64,
    /// Critic learning rate (Adam).
    pub critic_lr: f64,
    /// Discount, target rate and replay (the keys every off-policy agent has).
    #[serde(flatten)]
    pub off_policy: OffPolicyConfig,
    /// Exploration noise: standard deviation in units of the squashed output (the action box's
    /// half width, or the residual's with a warm start).
    pub exploration_noise: f64,
    /// Critic updates per actor (and target) update.
    pub policy_frequency: u64,
    /// The warm start (`policy_base`, `residual_scale`): none by default.
    #[serde(flatten)]
    pub warm_start: WarmStart,
}

impl Default for DdpgConfig {
    fn default() -> Self {
        Self {
            actor: MlpConfig::default(),
            critic: MlpConfig::default(),
            actor_lr: 1e-3,
            critic_lr: 1e-3,
            off_policy: OffPolicyConfig::default(),
            exploration_noise: 0.1,
            policy_frequency: 2,
            warm_start: WarmStart::NONE,
        }
    }
}

impl DdpgConfig {
    /// Checks every field.
    pub fn validate(&self) -> Result<()> {
        self.actor.validate("ddpg.actor")?;
        self.critic.validate("ddpg.critic")?;
        if [self.actor_lr, self.critic_lr]
            .iter()
            .any(|r| !(r.is_finite() && *r > 0.0))
        {
            return Err(Error::Config("ddpg: learning rates must be > 0".into()));
        }
        if !(self.exploration_noise.is_finite() && self.exploration_noise >= 0.0) {
            return Err(Error::Config("ddpg: exploration_noise must be >= 0".into()));
        }
        if self.policy_frequency == 0 {
            return Err(Error::Config("ddpg: policy_frequency must be >= 1".into()));
        }
        self.warm_start.validate("ddpg")?;
        self.off_policy.validate("ddpg")
    }
}

/// A Q network over (observation, squashed action).
#[derive(Module, Debug)]
pub struct QNetwork {
    net: Mlp,
}

impl QNetwork {
    /// Q values, `n x 1`.
    pub fn forward(&self, input: Tensor<2>) -> Tensor<2> {
        self.net.forward(input)
    }
}

impl Actor for DeterministicPolicy {
    fn greedy(&self, observations: Tensor<2>) -> Tensor<2> {
        self.forward(observations)
    }
}

/// A DDPG agent.
pub struct Ddpg {
    config: DdpgConfig,
    obs_dim: usize,
    action_dim: usize,
    actions: ActionMap,
    actor: DeterministicPolicy,
    actor_target: DeterministicPolicy,
    critic: QNetwork,
    critic_target: QNetwork,
    actor_optimizer: ModuleOptimizer,
    critic_optimizer: ModuleOptimizer,
    experience: Experience,
}

impl Ddpg {
    /// A fresh agent for `plant`, its networks initialized from the backend seeded with
    /// `seed`; `controllers` configures the reference law of a warm start.
    pub fn new(
        config: DdpgConfig,
        plant: &dyn Plant,
        controllers: &ControllerConfig,
        seed: u64,
    ) -> Result<Self> {
        config.validate()?;
        let spec = plant.spec();
        let (obs_dim, action_dim) = (spec.observation_space.dim(), spec.action_space.dim());
        let actions = config.warm_start.action_map(plant, controllers)?;
        crate::learn::seed_backend(seed);
        let device = autodiff();
        let mut actor = DeterministicPolicy::new(&config.actor, obs_dim, action_dim, &device);
        if actions.is_residual() {
            actor = actor.zero_output();
        }
        let critic = QNetwork {
            net: config.critic.init(obs_dim + action_dim, 1, &device),
        };
        Ok(Self {
            actions,
            actor_target: fresh_copy(&actor, &cpu()),
            critic_target: fresh_copy(&critic, &cpu()),
            actor_optimizer: adam(config.off_policy.grad_clip_norm),
            critic_optimizer: adam(config.off_policy.grad_clip_norm),
            experience: config
                .off_policy
                .experience((obs_dim, action_dim), seed ^ 0xDD96_DD96),
            obs_dim,
            action_dim,
            actor,
            critic,
            config,
        })
    }

    /// An agent restored from a checkpoint directory written by [`Agent::save`].
    pub fn load(
        config: DdpgConfig,
        plant: &dyn Plant,
        controllers: &ControllerConfig,
        dir: &Path,
        state: serde_json::Value,
    ) -> Result<Self> {
        let mut agent = Self::new(config, plant, controllers, 0)?;
        let saved = agent.experience.restore(dir, state)?;
        let ids = |name: &str| named_ids(&saved, name, dir);
        agent.actor = load_network(agent.actor, dir, "actor", ids("actor")?)?;
        agent.actor_target = load_network(
            agent.actor_target,
            dir,
            "actor_target",
            ids("actor_target")?,
        )?;
        agent.critic = load_network(agent.critic, dir, "critic", ids("critic")?)?;
        agent.critic_target = load_network(
            agent.critic_target,
            dir,
            "critic_target",
            ids("critic_target")?,
        )?;
        agent.actor_optimizer = load_optimizer(agent.actor_optimizer, dir, "actor")?;
        agent.critic_optimizer = load_optimizer(agent.critic_optimizer, dir, "critic")?;
        Ok(agent)
    }

    /// The greedy policy of a checkpoint, for evaluation.
    pub fn load_policy(
        config: DdpgConfig,
        plant: &dyn Plant,
        controllers: &ControllerConfig,
        dir: &Path,
        state: serde_json::Value,
    ) -> Result<Box<dyn Controller>> {
        let spec = plant.spec();
        let (obs_dim, action_dim) = (spec.observation_space.dim(), spec.action_space.dim());
        let actor = DeterministicPolicy::new(&config.actor, obs_dim, action_dim, &cpu());
        checkpoint_policy(actor, &config.warm_start, plant, controllers, dir, state)
    }

    fn update(&mut self, progress: f64) -> Result<UpdateStats> {
        let (n, o, m) = (
            self.config.off_policy.batch_size,
            self.obs_dim,
            self.action_dim,
        );
        let sample = self
            .experience
            .replay
            .sample(n, progress, self.experience.noise.rng());
        let (device, plain) = (autodiff(), cpu());

        // Critic targets from the target networks, without gradients.
        let next_obs = batch(&sample.next_observations, n, o, &plain);
        let next_actions = self.actor_target.forward(next_obs.clone());
        let next_q = values(
            self.critic_target
                .forward(critic_input(next_obs, next_actions)),
        )?;
        let targets = sample.td_targets(self.config.off_policy.gamma, &next_q);

        let obs = batch(&sample.observations, n, o, &device);
        let actions = batch(&sample.actions, n, m, &device);
        let td = self.critic.forward(critic_input(obs.clone(), actions))
            - batch(&targets, n, 1, &device);
        let priorities = values(td.clone().abs().detach())?;
        let critic_loss = (batch(&sample.weights, n, 1, &device) * td.square()).mean();
        let critic_loss_value = scalar(critic_loss.clone().detach())?;
        let grads = GradientsParams::from_grads(critic_loss.backward(), &self.critic);
        self.critic = self
            .critic_optimizer
            .step(self.config.critic_lr, self.critic.clone(), grads);
        self.experience
            .replay
            .update_priorities(&sample.indices, &priorities);
        self.experience.updates += 1;

        let mut actor_loss_value = f64::NAN;
        if self
            .experience
            .updates
            .is_multiple_of(self.config.policy_frequency)
        {
            let greedy = self.actor.forward(obs.clone());
            let q = frozen(&self.critic).forward(critic_input(obs, greedy.clone()));
            let actor_loss = self.config.warm_start.penalized(q.neg().mean(), greedy);
            actor_loss_value = scalar(actor_loss.clone().detach())?;
            let grads = GradientsParams::from_grads(actor_loss.backward(), &self.actor);
            self.actor = self
                .actor_optimizer
                .step(self.config.actor_lr, self.actor.clone(), grads);
            let tau = self.config.off_policy.tau;
            self.actor_target = polyak_update(self.actor_target.clone(), &self.actor, tau, &plain);
            self.critic_target =
                polyak_update(self.critic_target.clone(), &self.critic, tau, &plain);
        }
        Ok(UpdateStats {
            updates: 1,
            critic_loss: critic_loss_value,
            // No actor update this time: report 0 rather than a NaN.
            actor_loss: if actor_loss_value.is_finite() {
                actor_loss_value
            } else {
                0.0
            },
            extra: 0.0,
        })
    }
}

impl Agent for Ddpg {
    fn act(&mut self, observation: &[f64], time: f64, explore: bool) -> Result<Vec<f64>> {
        crate::error::check_vector("observation", observation, self.obs_dim)?;
        let squashed = match self.experience.warm_up_output(explore, self.action_dim) {
            Some(uniform) => uniform,
            None => {
                let obs = batch(observation, 1, self.obs_dim, &cpu());
                let mut squashed = values(self.actor.valid().forward(obs))?;
                if explore {
                    let sd = self.config.exploration_noise;
                    for (y, z) in squashed
                        .iter_mut()
                        .zip(self.experience.noise.normals(self.action_dim))
                    {
                        *y = (*y + sd * z).clamp(-1.0, 1.0);
                    }
                }
                squashed
            }
        };
        self.actions.choose(observation, time, &squashed)
    }

    fn observe(&mut self, t: &Transition<'_>, progress: f64) -> Result<Option<UpdateStats>> {
        if !self.experience.record_squashed(t, &mut self.actions)? {
            return Ok(None);
        }
        self.update(progress).map(Some)
    }

    fn save(&self, dir: &Path) -> Result<serde_json::Value> {
        let ids = vec![
            save_network(&self.actor, dir, "actor")?,
            save_network(&self.actor_target, dir, "actor_target")?,
            save_network(&self.critic, dir, "critic")?,
            save_network(&self.critic_target, dir, "critic_target")?,
        ];
        save_optimizer(&self.actor_optimizer, dir, "actor")?;
        save_optimizer(&self.critic_optimizer, dir, "critic")?;
        self.experience.save(dir, ids)
    }

    fn policy(&self) -> Result<Box<dyn Controller>> {
        Ok(Box::new(PolicyController::new(
            &self.actor,
            self.actions.try_clone()?,
            self.obs_dim,
        )))
    }

    fn updates(&self) -> u64 {
        self.experience.updates
    }
}

/// Deep deterministic policy gradient: `--algo ddpg`, section `[ddpg]`.
pub const DDPG: crate::learn::agent::Algo =
    crate::learn::agent::Algo(&crate::learn::agent::AlgoEntry {
        name: "ddpg",
        description: "Deep deterministic policy gradient",
        section: "ddpg",
        config_schema: crate::config::schema::<DdpgConfig>,
        config: crate::learn::agent::typed_config::<DdpgConfig>,
    });

crate::learn::agent::spec_only_algo_config!(DdpgConfig, Ddpg);
