//! Soft actor-critic with automatic entropy tuning (Haarnoja et al. 2018, "SAC and
//! applications"), as CleanRL's `sac_continuous_action.py` and Stable-Baselines3's `SAC`: twin
//! Q critics with Polyak targets, a tanh-squashed Gaussian actor, and a learned temperature
//! alpha that drives the policy's entropy toward `-action_dim`.
//!
//! Per environment step, after `learning_starts` random steps: one critic update on a replay
//! batch (targets from the target critics and a fresh next-action sample), one actor update
//! through the updated critics, one temperature update, one Polyak step.

use std::path::Path;

use burn::module::Module;
use burn::tensor::Tensor;
use serde::{Deserialize, Serialize};

use crate::control::{Controller, ControllerConfig};
use crate::error::{Error, Result};
use crate::learn::agent::{Agent, Transition, UpdateStats};
use crate::learn::mlp::MlpConfig;
use crate::learn::off_policy::{
    Actor, Experience, OffPolicyConfig, PolicyController, checkpoint_policy,
};
use crate::learn::policy::GaussianPolicy;
use crate::learn::residual::{ActionMap, WarmStart};
use crate::learn::soft::{SoftActorCritic, SoftShape};
use crate::learn::{autodiff, batch, cpu, values};
use crate::plant::Plant;

/// The `[sac]` section of a training config.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(default)]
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
    /// The warm start (`policy_base`, `residual_scale`): none by default.
    #[serde(flatten)]
    pub warm_start: WarmStart,
    /// Discount, target rate and replay (the keys every off-policy agent has).
    #[serde(flatten)]
    pub off_policy: OffPolicyConfig,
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
            warm_start: WarmStart::NONE,
            off_policy: OffPolicyConfig::default(),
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
        if self.target_entropy.is_some_and(|h| !h.is_finite()) {
            return Err(Error::Config(
                "sac.target_entropy must be a finite number (nats)".into(),
            ));
        }
        self.warm_start.validate("sac")?;
        self.off_policy.validate("sac")
    }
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
    actions: ActionMap,
    target_entropy: f64,
    learner: SoftActorCritic,
    experience: Experience,
}

impl Sac {
    /// A fresh agent for `plant`, its networks initialized from the backend seeded with
    /// `seed`; `controllers` configures the reference law of a warm start.
    pub fn new(
        config: SacConfig,
        plant: &dyn Plant,
        controllers: &ControllerConfig,
        seed: u64,
    ) -> Result<Self> {
        config.validate()?;
        let spec = plant.spec();
        let (obs_dim, action_dim) = (spec.observation_space.dim(), spec.action_space.dim());
        let actions = config.warm_start.action_map(plant, controllers)?;
        crate::learn::seed_backend(seed);
        let mut learner = SoftActorCritic::new(&SoftShape {
            actor: &config.actor,
            critic: &config.critic,
            inputs: obs_dim,
            actions: action_dim,
            initial_alpha: config.initial_alpha,
            grad_clip_norm: config.off_policy.grad_clip_norm,
        });
        if actions.is_residual() {
            learner.actor = learner.actor.zero_output();
        }
        Ok(Self {
            target_entropy: config.target_entropy.unwrap_or(-(action_dim as f64)),
            experience: config
                .off_policy
                .experience((obs_dim, action_dim), seed ^ 0x5AC0_5AC0),
            obs_dim,
            actions,
            learner,
            config,
        })
    }

    /// An agent restored from a checkpoint directory written by [`Agent::save`].
    pub fn load(
        config: SacConfig,
        plant: &dyn Plant,
        controllers: &ControllerConfig,
        dir: &Path,
        state: serde_json::Value,
    ) -> Result<Self> {
        let mut agent = Self::new(config, plant, controllers, 0)?;
        let saved = agent.experience.restore(dir, state)?;
        agent.learner = agent.learner.load(dir, "", &saved)?;
        Ok(agent)
    }

    /// The greedy policy of a checkpoint, for evaluation.
    pub fn load_policy(
        config: SacConfig,
        plant: &dyn Plant,
        controllers: &ControllerConfig,
        dir: &Path,
        state: serde_json::Value,
    ) -> Result<Box<dyn Controller>> {
        let spec = plant.spec();
        let (obs_dim, action_dim) = (spec.observation_space.dim(), spec.action_space.dim());
        let actor = GaussianPolicy::new(&config.actor, obs_dim, action_dim, &cpu());
        checkpoint_policy(actor, &config.warm_start, plant, controllers, dir, state)
    }

    fn update(&mut self, progress: f64) -> Result<UpdateStats> {
        let (n, o, m) = (
            self.config.off_policy.batch_size,
            self.obs_dim,
            self.learner.actions,
        );
        let sample = self
            .experience
            .replay
            .sample(n, progress, self.experience.noise.rng());
        let (device, plain) = (autodiff(), cpu());

        // Critic targets, without gradients: r + gamma (1 - done) (min Q'(s', a') - alpha log pi(a'|s')).
        let next_obs = batch(&sample.next_observations, n, o, &plain);
        let soft_next = self
            .learner
            .soft_next_value(next_obs, self.experience.noise.tensor(n, m, &plain))?;
        let targets = sample.td_targets(self.config.off_policy.gamma, &soft_next);

        // Critic step on the importance-weighted squared TD errors of both critics.
        let obs = batch(&sample.observations, n, o, &device);
        let actions = batch(&sample.actions, n, m, &device);
        let critic = self.learner.critic_step(
            obs.clone(),
            actions,
            batch(&targets, n, 1, &device),
            batch(&sample.weights, n, 1, &device),
            self.config.critic_lr,
        )?;
        self.experience
            .replay
            .update_priorities(&sample.indices, &critic.td);

        // Actor step: minimize alpha log pi(a|s) - min Q(s, a) with a reparameterized sample.
        let (policy_sample, q) = self
            .learner
            .policy_value(obs, self.experience.noise.tensor(n, m, &device));
        let actor_loss = self.learner.soft_actor_terms(&policy_sample, q)?.mean();
        let actor_loss = self
            .config
            .warm_start
            .penalized(actor_loss, policy_sample.mean.clone());
        let actor_loss = self.learner.actor_step(actor_loss, self.config.actor_lr)?;

        // Temperature step: minimize -log alpha (log pi + target entropy).
        let mean_log_prob = values(policy_sample.log_prob.detach())?.iter().sum::<f64>() / n as f64;
        let alpha = self.learner.alpha()?;
        self.learner
            .temperature_step(mean_log_prob, self.target_entropy, self.config.alpha_lr)?;

        self.learner.polyak(self.config.off_policy.tau);
        self.experience.updates += 1;
        Ok(UpdateStats {
            updates: 1,
            critic_loss: critic.loss,
            actor_loss,
            extra: alpha,
        })
    }
}

impl Agent for Sac {
    fn act(&mut self, observation: &[f64], time: f64, explore: bool) -> Result<Vec<f64>> {
        crate::error::check_vector("observation", observation, self.obs_dim)?;
        let m = self.learner.actions;
        let squashed = match self.experience.warm_up_output(explore, m) {
            Some(uniform) => uniform,
            None => {
                let plain = cpu();
                let obs = batch(observation, 1, self.obs_dim, &plain);
                let actor = self.learner.actor.valid();
                values(if explore {
                    let noise = self.experience.noise.tensor(1, m, &plain);
                    actor.sample(obs, noise).squashed
                } else {
                    actor.greedy(obs)
                })?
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
        let ids = self.learner.save(dir, "")?;
        self.experience.save(dir, ids)
    }

    fn policy(&self) -> Result<Box<dyn Controller>> {
        Ok(Box::new(PolicyController::new(
            &self.learner.actor,
            self.actions.try_clone()?,
            self.obs_dim,
        )))
    }

    fn updates(&self) -> u64 {
        self.experience.updates
    }
}

/// Soft actor-critic: `--algo sac`, section `[sac]`.
pub const SAC: crate::learn::agent::Algo =
    crate::learn::agent::Algo(&crate::learn::agent::AlgoEntry {
        name: "sac",
        description: "Soft actor-critic",
        section: "sac",
        config_schema: crate::config::schema::<SacConfig>,
        config: crate::learn::agent::typed_config::<SacConfig>,
    });

crate::learn::agent::spec_only_algo_config!(SacConfig, Sac);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rate_or_temperature_that_is_not_a_positive_number_is_refused() {
        assert!(SacConfig::default().validate().is_ok());
        // 0 is refused (a rate of 0 never learns, an alpha of 0 has no log), and so are a
        // negative rate, NaN and infinity, each field on its own.
        for bad in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
            let fields: [fn(&mut SacConfig) -> &mut f64; 4] = [
                |c| &mut c.actor_lr,
                |c| &mut c.critic_lr,
                |c| &mut c.alpha_lr,
                |c| &mut c.initial_alpha,
            ];
            for (field, of) in fields.iter().enumerate() {
                let mut config = SacConfig::default();
                *of(&mut config) = bad;
                let err = config.validate().unwrap_err().to_string();
                assert!(
                    err.contains("sac: learning rates"),
                    "{field} = {bad}: {err}"
                );
            }
        }
        for bad in [f64::NAN, f64::INFINITY] {
            let config = SacConfig {
                target_entropy: Some(bad),
                ..SacConfig::default()
            };
            let err = config.validate().unwrap_err().to_string();
            assert!(err.contains("sac.target_entropy"), "{err}");
        }
        let any_entropy = SacConfig {
            target_entropy: Some(-3.5),
            ..SacConfig::default()
        };
        assert!(any_entropy.validate().is_ok());
    }

    #[test]
    fn the_nested_sections_are_checked_under_their_names() {
        let mut config = SacConfig::default();
        config.critic.width = 0;
        let err = config.validate().unwrap_err().to_string();
        assert!(err.contains("sac.critic"), "{err}");
        let mut config = SacConfig::default();
        config.actor.depth = 0;
        let err = config.validate().unwrap_err().to_string();
        assert!(err.contains("sac.actor"), "{err}");
        let mut config = SacConfig::default();
        config.off_policy.tau = 1.5;
        let err = config.validate().unwrap_err().to_string();
        assert!(err.contains("sac: gamma and tau"), "{err}");
        let mut config = SacConfig::default();
        config.warm_start.residual_scale = -1.0;
        assert!(config.validate().is_err());
    }

    #[test]
    fn it_updates_once_per_transition_from_learning_starts_on() {
        use crate::learn::agent::AlgoConfig;
        let mut plant = crate::plant::build_plant("pendulum", &toml::Table::new()).unwrap();
        let mut config = SacConfig::default();
        config.actor.width = 8;
        config.critic.width = 8;
        config.off_policy.batch_size = 4;
        config.off_policy.learning_starts = 6;
        let mut agent = config
            .agent(plant.as_ref(), &ControllerConfig::default(), 0)
            .unwrap();
        let mut observation = plant
            .reset(Some(0), &Default::default())
            .unwrap()
            .observation;
        let dt = plant.spec().dt;
        for k in 1..=10_u64 {
            let time = (k - 1) as f64 * dt;
            let action = agent.act(&observation, time, true).unwrap();
            let step = plant.step(&action).unwrap();
            let transition =
                crate::learn::off_policy::Transition::of(&observation, time, &action, &step);
            let stats = agent.observe(&transition, 0.0).unwrap();
            // The 6th transition is the first after learning_starts = 6 recorded ones (and the
            // batch of 4 is there by then): one update each from there on.
            assert_eq!(stats.is_some(), k >= 6, "transition {k}");
            if let Some(stats) = stats {
                assert_eq!(stats.updates, 1);
                assert!(stats.critic_loss > 0.0, "{stats:?}");
            }
            assert_eq!(agent.updates(), k.saturating_sub(5), "transition {k}");
            observation = step.observation;
        }
    }
}
