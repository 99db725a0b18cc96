//! One soft actor-critic learner (Haarnoja et al. 2018): a tanh-squashed Gaussian actor, twin Q
//! critics with a fresh-copy Polyak target, and a learned temperature. SAC is one of these; each
//! level of MTLHRL's hierarchy is another, with its own inputs, rates and extra actor terms.
//! The agents own the replay, the noise and the schedule; this owns networks and optimizers.

use std::path::Path;

use burn::module::{Module, Param};
use burn::optim::{GradientsParams, ModuleOptimizer};
use burn::tensor::{Device, Tensor};

use crate::error::Result;
use crate::learn::checkpoint::{
    load_network, load_optimizer, named_ids, save_network, save_optimizer,
};
use crate::learn::mlp::{Mlp, MlpConfig};
use crate::learn::off_policy::critic_input;
use crate::learn::optim::adam;
use crate::learn::policy::{GaussianPolicy, Sample};
use crate::learn::target::{fresh_copy, frozen, polyak_update};
use crate::learn::{autodiff, cpu, scalar, values};

/// Two Q networks over (input, squashed action).
#[derive(Module, Debug)]
pub struct TwinQ {
    q1: Mlp,
    q2: Mlp,
}

impl TwinQ {
    fn new(config: &MlpConfig, inputs: usize, device: &Device) -> Self {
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

/// The shape of a soft actor-critic learner.
pub struct SoftShape<'a> {
    /// Actor network.
    pub actor: &'a MlpConfig,
    /// Each critic network.
    pub critic: &'a MlpConfig,
    /// Dimension of the networks' input (observation, and whatever the agent appends).
    pub inputs: usize,
    /// Dimension of the squashed action.
    pub actions: usize,
    /// Initial temperature.
    pub initial_alpha: f64,
    /// Per-parameter gradient norm clip of the actor and the critics.
    pub grad_clip_norm: Option<f64>,
}

/// The result of a critic step.
pub struct CriticStep {
    /// The importance-weighted TD loss.
    pub loss: f64,
    /// |TD error| of the first critic per row (new priorities).
    pub td: Vec<f64>,
}

/// A soft actor-critic learner; see the module docs.
pub struct SoftActorCritic {
    /// The squashed Gaussian policy (autodiff device).
    pub actor: GaussianPolicy,
    critic: TwinQ,
    critic_target: TwinQ,
    temperature: Temperature,
    actor_optimizer: ModuleOptimizer,
    critic_optimizer: ModuleOptimizer,
    alpha_optimizer: ModuleOptimizer,
    /// Dimension of the squashed action.
    pub actions: usize,
}

impl SoftActorCritic {
    /// Fresh networks (from the backend's seeded generator, in the order actor, critics).
    pub fn new(shape: &SoftShape<'_>) -> Self {
        let device = autodiff();
        let actor = GaussianPolicy::new(shape.actor, shape.inputs, shape.actions, &device);
        let critic = TwinQ::new(shape.critic, shape.inputs + shape.actions, &device);
        let critic_target = fresh_copy(&critic, &cpu());
        let log_alpha = Tensor::<1>::from_floats([shape.initial_alpha.ln() as f32], &device);
        Self {
            actor,
            critic,
            critic_target,
            temperature: Temperature {
                log_alpha: Param::from_tensor(log_alpha),
            },
            actor_optimizer: adam(shape.grad_clip_norm),
            critic_optimizer: adam(shape.grad_clip_norm),
            alpha_optimizer: adam(None),
            actions: shape.actions,
        }
    }

    /// The temperature alpha.
    pub fn alpha(&self) -> Result<f64> {
        Ok(scalar(self.temperature.log_alpha.val().detach())?.exp())
    }

    /// `min Q'(s', a') - alpha log pi(a'|s')` at a fresh next-action sample, without gradients
    /// (`next_inputs` and `noise` on the plain device).
    pub fn soft_next_value(&self, next_inputs: Tensor<2>, noise: Tensor<2>) -> Result<Vec<f64>> {
        let alpha = self.alpha()?;
        let next = self.actor.valid().sample(next_inputs.clone(), noise);
        let (tq1, tq2) = self
            .critic_target
            .forward(critic_input(next_inputs, next.squashed));
        values(tq1.min_pair(tq2) - next.log_prob.mul_scalar(alpha))
    }

    /// One critic step on the importance-weighted squared TD errors of both critics (tensors
    /// on the autodiff device; `squashed_actions` in `[-1, 1]`).
    pub fn critic_step(
        &mut self,
        inputs: Tensor<2>,
        squashed_actions: Tensor<2>,
        targets: Tensor<2>,
        weights: Tensor<2>,
        lr: f64,
    ) -> Result<CriticStep> {
        let (q1, q2) = self.critic.forward(critic_input(inputs, squashed_actions));
        let td1 = q1 - targets.clone();
        let td2 = q2 - targets;
        let td = values(td1.clone().abs().detach())?;
        let loss = (weights * (td1.square() + td2.square())).mean();
        let loss_value = scalar(loss.clone().detach())?;
        let grads = GradientsParams::from_grads(loss.backward(), &self.critic);
        self.critic = self.critic_optimizer.step(lr, self.critic.clone(), grads);
        Ok(CriticStep {
            loss: loss_value,
            td,
        })
    }

    /// A reparameterized policy sample at `inputs` and `min Q(inputs, sample)` through the
    /// current critics: the pieces of an actor loss.
    pub fn policy_value(&self, inputs: Tensor<2>, noise: Tensor<2>) -> (Sample, Tensor<2>) {
        let sample = self.actor.sample(inputs.clone(), noise);
        // Frozen critics: their weight gradients would be a third of this backward pass.
        let (q1, q2) = frozen(&self.critic).forward(critic_input(inputs, sample.squashed.clone()));
        (sample, q1.min_pair(q2))
    }

    /// The soft actor loss `alpha log pi - min Q` of a [`Self::policy_value`] result, per row.
    pub fn soft_actor_terms(&self, sample: &Sample, q: Tensor<2>) -> Result<Tensor<2>> {
        Ok(sample.log_prob.clone().mul_scalar(self.alpha()?) - q)
    }

    /// One actor step on `loss` (a scalar built from the actor's outputs).
    pub fn actor_step(&mut self, loss: Tensor<1>, lr: f64) -> Result<f64> {
        let value = scalar(loss.clone().detach())?;
        let grads = GradientsParams::from_grads(loss.backward(), &self.actor);
        self.actor = self.actor_optimizer.step(lr, self.actor.clone(), grads);
        Ok(value)
    }

    /// One temperature step driving the policy's entropy toward `target_entropy`, given the
    /// batch mean of log pi; returns the new alpha.
    pub fn temperature_step(
        &mut self,
        mean_log_prob: f64,
        target_entropy: f64,
        lr: f64,
    ) -> Result<f64> {
        let loss = self
            .temperature
            .log_alpha
            .val()
            .mul_scalar(-(mean_log_prob + target_entropy))
            .sum();
        let grads = GradientsParams::from_grads(loss.backward(), &self.temperature);
        self.temperature = self
            .alpha_optimizer
            .step(lr, self.temperature.clone(), grads);
        self.alpha()
    }

    /// One Polyak step of the target critics.
    pub fn polyak(&mut self, tau: f64) {
        self.critic_target = polyak_update(self.critic_target.clone(), &self.critic, tau, &cpu());
    }

    /// Writes networks and optimizer states as `{prefix}actor`, `{prefix}critic`, ...; returns
    /// the networks' (name, ids).
    pub fn save(&self, dir: &Path, prefix: &str) -> Result<Vec<(String, Vec<u64>)>> {
        let name = |n: &str| format!("{prefix}{n}");
        let ids = vec![
            save_network(&self.actor, dir, &name("actor"))?,
            save_network(&self.critic, dir, &name("critic"))?,
            save_network(&self.critic_target, dir, &name("critic_target"))?,
            save_network(&self.temperature, dir, &name("temperature"))?,
        ];
        save_optimizer(&self.actor_optimizer, dir, &name("actor"))?;
        save_optimizer(&self.critic_optimizer, dir, &name("critic"))?;
        save_optimizer(&self.alpha_optimizer, dir, &name("temperature"))?;
        Ok(ids)
    }

    /// Restores what [`Self::save`] wrote, with the saved parameter ids.
    pub fn load(mut self, dir: &Path, prefix: &str, ids: &[(String, Vec<u64>)]) -> Result<Self> {
        let name = |n: &str| format!("{prefix}{n}");
        let id = |n: &str| named_ids(ids, &name(n), dir);
        self.actor = load_network(self.actor, dir, &name("actor"), id("actor")?)?;
        self.critic = load_network(self.critic, dir, &name("critic"), id("critic")?)?;
        self.critic_target = load_network(
            self.critic_target,
            dir,
            &name("critic_target"),
            id("critic_target")?,
        )?;
        self.temperature = load_network(
            self.temperature,
            dir,
            &name("temperature"),
            id("temperature")?,
        )?;
        self.actor_optimizer = load_optimizer(self.actor_optimizer, dir, &name("actor"))?;
        self.critic_optimizer = load_optimizer(self.critic_optimizer, dir, &name("critic"))?;
        self.alpha_optimizer = load_optimizer(self.alpha_optimizer, dir, &name("temperature"))?;
        Ok(self)
    }
}
