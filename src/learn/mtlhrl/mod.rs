//! MTLHRL (the paper's §3 and Algorithm 1; DESIGN §5 for the choices where the paper is vague):
//! a two-level hierarchy of soft actor-critics, constrained by a neural Lyapunov function V of
//! the error state through a Lagrangian, with two-timescale step sizes.
//!
//! * **Hierarchy** (`hierarchy`): every `high_period` steps (T_h) the high level picks an output
//!   h in `[-1, 1]^k` on the observation. `subgoal` (default, HIRO-style): h is an error-space
//!   point, the subgoal `g = subgoal_range h` (h = 0: converge) stays fixed for the segment, the low
//!   level sees `g - e` and is rewarded `r - subgoal_weight |e' - g|^2 dt` besides the task
//!   reward, and outputs the whole action. `split` (the paper's `u = [pi_h, pi_l]`): h is the
//!   first `split_high_dims` action components, held for the segment, and the low level outputs
//!   the rest. `none`: no high level. The high level learns from SMDP transitions: the
//!   discounted task reward of the segment, bootstrapped with the high-level discount Gamma.
//! * **Lyapunov constraint** (`lyapunov_constraint`): with LV the generator along the model's
//!   drift f and diffusion sigma, the low actor minimizes its soft loss plus
//!   `lambda E[max(0, LV + decay_rate V - bound)]`, V minimizes `E[max(0, ...)^2]` (plus a
//!   scale term keeping V on the pretrained `e^T P e` scale, so `bound` keeps its meaning), and
//!   lambda follows projected dual ascent on [0, `max_multiplier`]: with `signed_dual_step` on
//!   the mean normalized slack `s / (|LV| + decay_rate V + bound)`, `s = LV + decay_rate V -
//!   bound`, which lies in [-1, 1] whatever V's units and is negative where the constraint
//!   holds, so lambda falls again once it does; without, on the mean hinge, which never falls
//!   (so lambda only climbs to its cap). The drift at the policy's action is
//!   `f(e, u_s) + B(e, u_s) (u - u_s)` from the stored action u_s: exact for control-affine
//!   plants (both here), and differentiable in the policy's action; sigma is taken at u_s.
//!   V is pretrained on the linearization before learning starts.
//! * **Timescales** (`multiscale`): the low actor-critic, V and lambda are updated every step
//!   on the fast schedules, the high level on the slow one, every T_h steps (or every step with
//!   `high_every_step`). Without `multiscale` every learner shares the low level's schedule.
//! * **Trust region**: after each actor step the mean KL to the pre-step policy is kept
//!   `<= kl_limit` by a backtracking line search on the step.
//! * **Prioritized replay** on |TD error| + `violation_priority` times the hinge.
//!
//! The error state is what the model reads off an observation ([`Dynamics::observed_error`]);
//! the low replay stores, per row, the observation, the low level's goal input, the error state
//! and the time (the model's drift depends on it through the reference).

use std::path::Path;
use std::sync::Arc;

use burn::module::Module;
use burn::optim::{GradientsParams, ModuleOptimizer};
use burn::tensor::{Device, Tensor};
use serde::{Deserialize, Serialize};

use crate::control::{Controller, ControllerConfig};
use crate::error::{Error, Result};
use crate::learn::agent::{
    Agent, AlgoConfig, RestoredPolicy, StabilityDiagnostics, Transition, UpdateStats,
};
use crate::learn::checkpoint::{
    load_network, load_optimizer, named_ids, save_network, save_optimizer,
};
use crate::learn::lyapunov::{LinearDesign, NeuralLyapunov, PretrainReport};
use crate::learn::noise::NoiseStream;
use crate::learn::normalize::RunningNorm;
use crate::learn::off_policy::Experience;
use crate::learn::optim::adam;
use crate::learn::policy::{GaussianPolicy, Sample};
use crate::learn::replay::Replay;
use crate::learn::residual::ActionMap;
use crate::learn::soft::{CriticStep, SoftActorCritic, SoftShape};
use crate::learn::{autodiff, batch, cpu, values};
use crate::model::Dynamics;
use crate::plant::PlantSpec;

mod config;
mod constraint;
mod controller;
mod layout;

pub use config::{
    Hierarchy, MTLHRL, MtlhrlConfig, NO_HIERARCHY, NO_LYAPUNOV, NO_MULTISCALE, STLHRL,
};
use constraint::{ModelTerms, dual_step, line_search, lyapunov_generator};
pub use controller::HierarchicalController;
use layout::{
    EpisodeMemory, Hold, Layout, Rows, Segment, normalized, observed_error, repeat, segment_due,
};

/// What a checkpoint's sidecar holds besides the low level's [`Experience`].
#[derive(Serialize, Deserialize)]
struct SavedState {
    experience: serde_json::Value,
    multiplier: f64,
    high_updates: u64,
    pretrain: Option<PretrainReport>,
    observation_norm: Option<RunningNorm>,
}

impl SavedState {
    fn parse(state: serde_json::Value, dir: &Path) -> Result<Self> {
        serde_json::from_value(state)
            .map_err(|e| Error::Io(format!("{}: agent state: {e}", dir.display())))
    }
}

/// An MTLHRL agent; see the module docs.
pub struct Mtlhrl {
    config: MtlhrlConfig,
    layout: Layout,
    actions: ActionMap,
    dt: f64,
    model: Arc<dyn Dynamics>,
    low: SoftActorCritic,
    high: Option<SoftActorCritic>,
    lyapunov: Option<(NeuralLyapunov, ModuleOptimizer)>,
    design: LinearDesign,
    pretrain: Option<PretrainReport>,
    multiplier: f64,
    experience: Experience,
    high_replay: Replay,
    high_updates: u64,
    segment: Option<Segment>,
    hold: Option<Hold>,
    observation_norm: Option<RunningNorm>,
    memory: EpisodeMemory,
}

/// A low-level update's sampled rows, split as the low level reads them.
struct LowRows {
    sample: crate::learn::replay::Batch,
    /// The low level's normalized inputs, `rows x low_inputs`.
    inputs: Vec<f64>,
    errors: Vec<f64>,
    times: Vec<f64>,
    bases: Vec<f64>,
}

/// What V's and lambda's steps take from the Lagrangian term: V's generator at the policy's
/// action, and per row the constraint's violation, slack and V.
type LyapunovTerms = (
    crate::learn::lyapunov::Generator,
    Vec<f64>,
    Vec<f64>,
    Vec<f64>,
);

impl Mtlhrl {
    /// A fresh agent for `spec` with `model`'s f and sigma; V is pretrained (when the
    /// constraint is on) before the first step.
    pub fn new(
        config: MtlhrlConfig,
        spec: &PlantSpec,
        model: Arc<dyn Dynamics>,
        controllers: &ControllerConfig,
        seed: u64,
    ) -> Result<Self> {
        let mut agent = Self::build(config, spec, model, controllers, seed)?;
        if let Some((v, _)) = agent.lyapunov.take() {
            let (v, report) = v.pretrain(
                &agent.design,
                &agent.config.pretrain,
                &mut agent.experience.noise,
            )?;
            agent.pretrain = Some(report);
            agent.lyapunov = Some((v, adam(agent.config.off_policy.grad_clip_norm)));
        }
        Ok(agent)
    }

    /// The networks in their initial state, V not pretrained.
    fn build(
        config: MtlhrlConfig,
        spec: &PlantSpec,
        model: Arc<dyn Dynamics>,
        controllers: &ControllerConfig,
        seed: u64,
    ) -> Result<Self> {
        config.validate()?;
        let layout = Layout::of(&config, spec, model.as_ref())?;
        crate::learn::seed_backend(seed);
        let actions = ActionMap::new(
            config.warm_start.policy_base,
            config.warm_start.residual_scale,
            model.clone(),
            spec,
            controllers,
        )?;
        let design = LinearDesign::of(
            model.as_ref(),
            &config.pretrain,
            actions.linear_closed_loop(),
        )?;
        let (low, high) = Self::learners(&config, &layout, actions.is_residual());
        let lyapunov = if config.lyapunov_constraint {
            let v = NeuralLyapunov::new(&config.lyapunov, layout.state_dim, &autodiff())?;
            Some((v, adam(config.off_policy.grad_clip_norm)))
        } else {
            None
        };
        let low_row = layout.row();
        let high_replay = Self::high_replay(&config, &layout);
        Ok(Self {
            actions,
            dt: spec.dt,
            experience: config
                .off_policy
                .experience((low_row, layout.low_dim), seed ^ 0x4D71_4831),
            multiplier: config.initial_multiplier,
            model,
            low,
            high,
            lyapunov,
            design,
            pretrain: None,
            high_replay,
            high_updates: 0,
            segment: None,
            hold: None,
            observation_norm: config
                .normalize_observations
                .then(|| RunningNorm::new(layout.normalized_dim(), 10.0)),
            memory: EpisodeMemory::new(&config, &layout, spec)?,
            layout,
            config,
        })
    }

    /// The two levels' soft actor-critics (the high one only with a hierarchy), a residual
    /// policy's actors starting at y = 0: the reference law, and subgoals of 0 (converge).
    fn learners(
        config: &MtlhrlConfig,
        layout: &Layout,
        residual: bool,
    ) -> (SoftActorCritic, Option<SoftActorCritic>) {
        let shape = |inputs, actions| SoftShape {
            actor: &config.actor,
            critic: &config.critic,
            inputs,
            actions,
            initial_alpha: config.initial_alpha,
            grad_clip_norm: config.off_policy.grad_clip_norm,
        };
        let start = |mut learner: SoftActorCritic| {
            if residual {
                learner.actor = learner.actor.zero_output();
            }
            learner
        };
        let low = start(SoftActorCritic::new(&shape(
            layout.low_inputs(),
            layout.low_dim,
        )));
        let high = (layout.hierarchy != Hierarchy::None).then(|| {
            start(SoftActorCritic::new(&shape(
                layout.obs_dim,
                layout.high_dim,
            )))
        });
        (low, high)
    }

    /// The high level's replay of SMDP transitions.
    fn high_replay(config: &MtlhrlConfig, layout: &Layout) -> Replay {
        match &config.off_policy.prioritized {
            Some(p) => Replay::prioritized(
                layout.obs_dim,
                layout.high_dim.max(1),
                config.off_policy.buffer_size,
                p.clone(),
            ),
            None => Replay::uniform(
                layout.obs_dim,
                layout.high_dim.max(1),
                config.off_policy.buffer_size,
            ),
        }
    }

    /// An agent restored from a checkpoint directory written by [`Agent::save`].
    pub fn load(
        config: MtlhrlConfig,
        spec: &PlantSpec,
        model: Arc<dyn Dynamics>,
        controllers: &ControllerConfig,
        dir: &Path,
        state: serde_json::Value,
    ) -> Result<Self> {
        let mut agent = Self::build(config, spec, model, controllers, 0)?;
        let state = SavedState::parse(state, dir)?;
        let ids = agent.experience.restore(dir, state.experience)?;
        agent.low = agent.low.load(dir, "low_", &ids)?;
        if let Some(high) = agent.high.take() {
            agent.high = Some(high.load(dir, "high_", &ids)?);
            agent.high_replay = Replay::load(&dir.join("high_replay.safetensors"))?;
        }
        if let Some((v, optimizer)) = agent.lyapunov.take() {
            let v = load_network(v, dir, "lyapunov", named_ids(&ids, "lyapunov", dir)?)?;
            agent.lyapunov = Some((v, load_optimizer(optimizer, dir, "lyapunov")?));
        }
        agent.multiplier = state.multiplier;
        agent.high_updates = state.high_updates;
        agent.pretrain = state.pretrain;
        agent.observation_norm = state.observation_norm;
        Ok(agent)
    }

    /// The greedy hierarchical policy of a checkpoint, and its Lyapunov function (when it has
    /// one), for evaluation and `mtlhrl stability`: the actors and V only, not the replay.
    pub fn load_policy(
        config: MtlhrlConfig,
        spec: &PlantSpec,
        model: Arc<dyn Dynamics>,
        controllers: &ControllerConfig,
        dir: &Path,
        state: serde_json::Value,
    ) -> Result<(Box<dyn Controller>, Option<NeuralLyapunov>)> {
        let mut agent = Self::build(config, spec, model, controllers, 0)?;
        let state = SavedState::parse(state, dir)?;
        let ids = Experience::saved_ids(dir, state.experience)?;
        let actor = |net: &GaussianPolicy, name: &str| {
            load_network(net.clone(), dir, name, named_ids(&ids, name, dir)?)
        };
        agent.low.actor = actor(&agent.low.actor, "low_actor")?;
        if let Some(high) = agent.high.as_mut() {
            high.actor = actor(&high.actor, "high_actor")?;
        }
        agent.observation_norm = state.observation_norm;
        let v = match agent.lyapunov.take() {
            Some((v, _)) => {
                let v = load_network(v, dir, "lyapunov", named_ids(&ids, "lyapunov", dir)?)?;
                Some(v.valid())
            }
            None => None,
        };
        Ok((agent.policy()?, v))
    }

    /// The report of V's pretraining (`None` without the constraint).
    pub fn pretrain_report(&self) -> Option<&PretrainReport> {
        self.pretrain.as_ref()
    }

    fn error_of(&self, observation: &[f64]) -> Result<Vec<f64>> {
        observed_error(self.model.as_ref(), observation)
    }

    /// Uniform squashed values in `[-1, 1]^k`.
    fn uniform(&mut self, k: usize) -> Vec<f64> {
        (0..k)
            .map(|_| rand::RngExt::random_range(self.experience.noise.rng(), -1.0..=1.0))
            .collect()
    }

    /// A squashed output of `learner` at `input`: sampled or greedy.
    fn output(
        learner: &SoftActorCritic,
        input: &[f64],
        noise: Option<&mut NoiseStream>,
    ) -> Result<Vec<f64>> {
        let plain = cpu();
        let actor = learner.actor.valid();
        let x = batch(input, 1, input.len(), &plain);
        let y = match noise {
            Some(noise) => {
                actor
                    .sample(x, noise.tensor(1, learner.actions, &plain))
                    .squashed
            }
            None => crate::learn::off_policy::Actor::greedy(&actor, x),
        };
        values(y)
    }

    /// f, B^T and sigma's columns at a batch of (error, action, time) points, the model
    /// queried in f64.
    fn model_terms(&self, errors: &[f64], actions: &[f64], times: &[f64]) -> Result<ModelTerms> {
        let (n, m) = (self.layout.state_dim, self.layout.action_dim);
        let rows = times.len();
        let d = self.model.noise_dim();
        let mut terms = ModelTerms {
            rows,
            state_dim: n,
            action_dim: m,
            drift: Vec::with_capacity(rows * n),
            input_t: Vec::with_capacity(rows * m * n),
            sigma: vec![Vec::with_capacity(rows * n); d],
        };
        for k in 0..rows {
            let (e, u, t) = (
                &errors[k * n..(k + 1) * n],
                &actions[k * m..(k + 1) * m],
                times[k],
            );
            terms.drift.extend(self.model.drift(t, e, u)?.iter());
            // nalgebra stores B column-major, which is B^T row-major: entry (j, i) = B[i, j].
            terms
                .input_t
                .extend(self.model.input_matrix(t, e, u)?.iter());
            let s = self.model.diffusion(t, e, u)?;
            for (j, column) in terms.sigma.iter_mut().enumerate() {
                column.extend(s.column(j).iter());
            }
        }
        let mut all = terms
            .drift
            .iter()
            .chain(&terms.input_t)
            .chain(terms.sigma.iter().flatten());
        if all.any(|v| !v.is_finite()) {
            return Err(Error::Numerical(
                "the model's drift or diffusion is not finite at a replayed state".into(),
            ));
        }
        Ok(terms)
    }

    /// The constraint's slack `LV + decay_rate V - bound` per row (> 0: violated).
    fn slack(&self, generator: &crate::learn::lyapunov::Generator) -> Tensor<2> {
        (generator.lv() + generator.value.clone().mul_scalar(self.config.decay_rate))
            .sub_scalar(self.config.bound)
    }

    /// One low-level update (critic, actor with the Lagrangian term and the trust region,
    /// temperature, V, lambda, targets).
    /// One low-level update: the critic's step, the actor's with the Lagrangian term through
    /// the model's drift, the trust region and temperature, then V's and lambda's steps and the
    /// replay's priorities, in that order (the noise stream's draws follow it).
    fn low_update(&mut self, progress: f64) -> Result<UpdateStats> {
        let k = self.experience.updates;
        let (low_lr, lyapunov_lr) = if self.config.multiscale {
            (self.config.low_lr.at(k), self.config.lyapunov_lr.at(k))
        } else {
            (self.config.low_lr.at(k), self.config.low_lr.at(k))
        };
        let rows = self.low_rows(progress);
        let critic = self.low_critic_step(&rows, low_lr)?;
        // During the critics' burn-in the actor does not step, and no actor graph is built: a
        // graph never backpropagated stays in burn's graph store and slows every later
        // backward pass.
        let moves = self.actors_move();
        let before = self.low.actor.valid();
        let actor_device = if moves { autodiff() } else { cpu() };
        let (policy_sample, actor_loss) =
            self.low_actor_loss(&rows, moves, &before, &actor_device)?;
        let constrained = k.is_multiple_of(self.config.lyapunov_period) && self.lyapunov.is_some();
        let (actor_loss, lyapunov_terms) = if constrained {
            self.lagrangian_term(&rows, &policy_sample, actor_loss, moves, &actor_device)?
        } else {
            (actor_loss, None)
        };
        let (actor_loss, kl) =
            self.low_actor_step(&rows, actor_loss, &before, &policy_sample, low_lr)?;
        let mut priorities = critic.td.clone();
        if let Some(terms) = lyapunov_terms {
            self.lyapunov_and_dual_step(&rows, terms, lyapunov_lr, &mut priorities)?;
        }
        self.experience
            .replay
            .update_priorities(&rows.sample.indices, &priorities);
        self.low.polyak(self.config.off_policy.tau);
        self.experience.updates += 1;
        Ok(UpdateStats {
            updates: 1,
            critic_loss: critic.loss,
            actor_loss,
            extra: kl,
        })
    }

    /// A low-level batch from the replay, split as the low level reads it.
    fn low_rows(&mut self, progress: f64) -> LowRows {
        let l = &self.layout;
        let sample = self.experience.replay.sample(
            self.config.off_policy.batch_size,
            progress,
            self.experience.noise.rng(),
        );
        let Rows {
            inputs,
            errors,
            times,
            bases,
        } = l.split_rows(&sample.observations);
        let inputs = self.inputs(inputs, self.layout.low_inputs());
        LowRows {
            sample,
            inputs,
            errors,
            times,
            bases,
        }
    }

    /// The low critic's step towards the soft targets of the rows' next observations.
    fn low_critic_step(&mut self, rows: &LowRows, low_lr: f64) -> Result<CriticStep> {
        let l = self.layout.clone();
        let (n, inputs) = (self.config.off_policy.batch_size, l.low_inputs());
        let (device, plain) = (autodiff(), cpu());
        let sample = &rows.sample;
        let next_inputs = batch(
            &self.inputs(l.columns(&sample.next_observations, 0, inputs), inputs),
            n,
            inputs,
            &plain,
        );
        let soft_next = self.low.soft_next_value(
            next_inputs,
            self.experience.noise.tensor(n, l.low_dim, &plain),
        )?;
        // A transition spans action_repeat steps (an episode's last one may be shorter; it is
        // discounted as a whole one).
        let discount = self
            .config
            .off_policy
            .gamma
            .powi(self.config.action_repeat as i32);
        let targets = sample.td_targets(discount, &soft_next);
        // The replay stores the low level's squashed outputs.
        self.low.critic_step(
            batch(&rows.inputs, n, inputs, &device),
            batch(&sample.actions, n, l.low_dim, &device),
            batch(&targets, n, 1, &device),
            batch(&sample.weights, n, 1, &device),
            low_lr,
        )
    }

    /// The policy's sample at the rows and, once the actors move, the soft actor loss (with the
    /// warm start's penalty) on `device`.
    fn low_actor_loss(
        &mut self,
        rows: &LowRows,
        moves: bool,
        before: &GaussianPolicy,
        device: &Device,
    ) -> Result<(Sample, Option<Tensor<1>>)> {
        let (n, inputs, low_dim) = (
            self.config.off_policy.batch_size,
            self.layout.low_inputs(),
            self.layout.low_dim,
        );
        let noise = self.experience.noise.tensor(n, low_dim, device);
        let x = batch(&rows.inputs, n, inputs, device);
        if !moves {
            return Ok((before.sample(x, noise), None));
        }
        let (sample, q) = self.low.policy_value(x, noise);
        let loss = self.low.soft_actor_terms(&sample, q)?.mean();
        let loss = self.config.warm_start.penalized(loss, sample.mean.clone());
        Ok((sample, Some(loss)))
    }

    /// lambda E[hinge] (and the descent term) added to the actor's loss through the model's
    /// drift at the policy's action, and the constraint's terms for V's and lambda's steps.
    ///
    /// f is affine in u and sigma is taken at the stored action u_s, so at the policy's action
    /// u_p = u_s + du the slack is s(u_p) = LV + decay V - bound with f + B du, and its gradient
    /// for the actor is g . d(du), g = grad V^T B: V's generator is taken once, at u_p (with V's
    /// graph, for V's step), and the actor's term is first order (cheap).
    fn lagrangian_term(
        &mut self,
        rows: &LowRows,
        policy_sample: &Sample,
        actor_loss: Option<Tensor<1>>,
        moves: bool,
        actor_device: &Device,
    ) -> Result<(Option<Tensor<1>>, Option<LyapunovTerms>)> {
        let l = self.layout.clone();
        let n = self.config.off_policy.batch_size;
        let stored =
            self.stored_actions(&rows.sample.observations, &rows.bases, &rows.sample.actions);
        let terms = self.model_terms(&rows.errors, &stored, &rows.times)?;
        // The hinge's term weighs lambda times the slack: at lambda = 0 (where the dual step
        // keeps it while the constraint holds) and without the descent term it adds exactly
        // nothing to the actor's gradient, so neither the term's graph nor V's gradient is
        // built.
        let descent = self.config.lyapunov_descent;
        let actor_term = moves && (self.multiplier > 0.0 || descent > 0.0);
        let squashed = if actor_term {
            policy_sample.squashed.clone()
        } else {
            policy_sample.squashed.clone().detach()
        };
        let policy_action = self.policy_action(
            &rows.sample.observations,
            &rows.bases,
            squashed,
            actor_device,
        );
        let du = policy_action - batch(&stored, n, l.action_dim, actor_device);
        let shift = du.clone().detach();
        let (gradient, generator) =
            self.generator_at(rows, &terms, &values(shift.clone())?, actor_term)?;
        let value = values(generator.value.clone().detach())?;
        let at_policy = values(self.slack(&generator).detach())?;
        let actor_loss = match (actor_loss, gradient) {
            (Some(loss), Some(gradient)) => {
                let gain = batch(&terms.along_input(&gradient), n, l.action_dim, actor_device);
                // du - shift is 0 with du's gradient: the slack keeps its value at u_p.
                let slack =
                    batch(&at_policy, n, 1, actor_device) + ((du - shift) * gain).sum_dim(1);
                let hinge = slack.clone().clamp_min(0.0).mean();
                let mut loss = loss + hinge.mul_scalar(self.multiplier);
                if descent > 0.0 {
                    // E[LV] / E[V], with E[LV] = E[slack] + bound - decay_rate E[V]: the same
                    // gradient, in units of V's mean (a per-row LV / V would weigh the
                    // noise-dominated states near the target most).
                    let mean_value = value.iter().sum::<f64>() / n as f64;
                    let rate = slack.mean().div_scalar(mean_value.max(1e-12));
                    loss = loss + rate.mul_scalar(descent);
                }
                Some(loss)
            }
            (loss, _) => loss,
        };
        let violation = at_policy.iter().map(|s| s.max(0.0)).collect::<Vec<_>>();
        Ok((actor_loss, Some((generator, violation, at_policy, value))))
    }

    /// V's gradient at the rows' errors (where the actor's term needs it) and V's generator
    /// with the drift shifted by the policy's action change `shift`.
    fn generator_at(
        &mut self,
        rows: &LowRows,
        terms: &ModelTerms,
        shift: &[f64],
        actor_term: bool,
    ) -> Result<(Option<Vec<f64>>, crate::learn::lyapunov::Generator)> {
        let (n, state_dim) = (self.config.off_policy.batch_size, self.layout.state_dim);
        let (device, plain) = (autodiff(), cpu());
        let (v, _) = self.lyapunov.as_ref().expect("the constraint is on");
        // V's gradient is taken before the generator's graph exists: its backward pass then
        // has less to sweep.
        let gradient = if actor_term {
            Some(values(v.gradient(batch(
                &rows.errors,
                n,
                state_dim,
                &plain,
            ))?)?)
        } else {
            None
        };
        let generator = lyapunov_generator(
            v,
            (
                batch(&rows.errors, n, state_dim, &device),
                batch(&terms.drift_shifted(shift), n, state_dim, &device),
                &terms.sigma(&device),
            ),
            self.config.hutchinson_probes,
            &mut self.experience.noise,
        )?;
        Ok((gradient, generator))
    }

    /// The actor's step once the actors move (the actors wait for the critics to learn the
    /// warm-start policy's values first: the loss and KL figures are 0 until then), its trust
    /// region and the temperature's step: the loss and the KL.
    fn low_actor_step(
        &mut self,
        rows: &LowRows,
        actor_loss: Option<Tensor<1>>,
        before: &GaussianPolicy,
        policy_sample: &Sample,
        low_lr: f64,
    ) -> Result<(f64, f64)> {
        let Some(loss) = actor_loss else {
            return Ok((0.0, 0.0));
        };
        let (n, inputs, low_dim) = (
            self.config.off_policy.batch_size,
            self.layout.low_inputs(),
            self.layout.low_dim,
        );
        let loss = self.low.actor_step(loss, low_lr)?;
        let kl = self.trust_region(
            before,
            &policy_sample.distribution,
            &rows.inputs,
            inputs,
            false,
        )?;
        let mean_log_prob = values(policy_sample.log_prob.clone().detach())?
            .iter()
            .sum::<f64>()
            / n as f64;
        self.low
            .temperature_step(mean_log_prob, -(low_dim as f64), self.config.alpha_lr)?;
        Ok((loss, kl))
    }

    /// V's step on the constraint's hinge and scale terms, lambda's dual step, and the rows'
    /// priorities raised by their violations.
    fn lyapunov_and_dual_step(
        &mut self,
        rows: &LowRows,
        (generator, violation, slack, value): LyapunovTerms,
        lyapunov_lr: f64,
        priorities: &mut [f64],
    ) -> Result<()> {
        let n = self.config.off_policy.batch_size;
        let k = self.experience.updates;
        let (v, mut optimizer) = self.lyapunov.take().expect("the constraint is on");
        let quadratic: Vec<f64> = rows
            .errors
            .chunks(self.layout.state_dim)
            .map(|e| self.design.quadratic(e))
            .collect();
        let scale = quadratic.iter().sum::<f64>() / n as f64;
        let v_loss = self.slack(&generator).clamp_min(0.0).square().mean()
            + (generator
                .value
                .mean()
                .div_scalar(scale.max(1e-12))
                .sub_scalar(1.0))
            .square()
            .mul_scalar(self.config.scale_weight);
        let grads = GradientsParams::from_grads(v_loss.backward(), &v);
        let v = optimizer.step(lyapunov_lr, v, grads);
        self.lyapunov = Some((v, optimizer));
        self.multiplier = dual_step(
            &self.config,
            self.multiplier,
            self.config.dual_lr.at(k),
            &slack,
            &value,
        );
        for (p, h) in priorities.iter_mut().zip(&violation) {
            *p += self.config.violation_priority * h;
        }
        Ok(())
    }

    /// Network inputs from rows whose leading components are observations: those normalized.
    fn inputs(&self, rows: Vec<f64>, width: usize) -> Vec<f64> {
        normalized(self.observation_norm.as_ref(), rows, width)
    }

    /// Whether the critic burn-in is over (the actors step).
    fn actors_move(&self) -> bool {
        self.experience.updates >= self.config.actor_delay
    }

    /// The stored rows' whole actions in plant units, from their base actions and the low
    /// level's squashed outputs (split: the high part is in the goal input), clipped into the
    /// box as the plant applied them.
    fn stored_actions(&self, rows: &[f64], bases: &[f64], low: &[f64]) -> Vec<f64> {
        let l = &self.layout;
        rows.chunks(l.row())
            .zip(bases.chunks(l.action_dim))
            .zip(low.chunks(l.low_dim))
            .flat_map(|((row, base), low)| {
                let high = match l.hierarchy {
                    Hierarchy::Split => &row[l.obs_dim..l.obs_dim + l.high_dim],
                    _ => &[],
                };
                self.actions.action(base, &l.compose(high, low))
            })
            .collect()
    }

    /// The whole action (plant units, before the box's clip) with the low level's part from
    /// `low_squashed`, a tensor on `device` that keeps the policy's graph.
    fn policy_action(
        &self,
        rows: &[f64],
        bases: &[f64],
        low_squashed: Tensor<2>,
        device: &Device,
    ) -> Tensor<2> {
        let l = &self.layout;
        let n = low_squashed.dims()[0];
        let squashed = match l.hierarchy {
            Hierarchy::Split => {
                let high = l.columns(rows, l.obs_dim, l.high_dim);
                Tensor::cat(vec![batch(&high, n, l.high_dim, device), low_squashed], 1)
            }
            _ => low_squashed,
        };
        squashed * batch(&repeat(self.actions.width(), n), n, l.action_dim, device)
            + batch(bases, n, l.action_dim, device)
    }

    /// Keeps the last actor step's mean KL to `before` within `kl_limit` by shrinking the step
    /// ([`line_search`]); returns the KL of the step kept. `reference` is `before`'s
    /// distribution at `inputs`, from the sample the step's loss was built on.
    fn trust_region(
        &mut self,
        before: &GaussianPolicy,
        (mean, log_std): &(Tensor<2>, Tensor<2>),
        inputs: &[f64],
        width: usize,
        high: bool,
    ) -> Result<f64> {
        let learner = if high {
            self.high.as_mut().expect("a high level")
        } else {
            &mut self.low
        };
        let x = batch(inputs, inputs.len() / width, width, &cpu());
        let plain = |t: &Tensor<2>| Tensor::<2>::from_data(t.clone().detach().into_data(), &cpu());
        let (actor, divergence) = line_search(
            learner.actor.clone(),
            before,
            (plain(mean), plain(log_std)),
            &x,
            self.config.kl_limit,
            self.config.line_search_steps,
        )?;
        learner.actor = actor;
        Ok(divergence)
    }

    /// One high-level update on SMDP segments.
    fn high_update(&mut self, progress: f64) -> Result<()> {
        let (rows, o, h) = (
            self.config.high_batch_size,
            self.layout.obs_dim,
            self.layout.high_dim,
        );
        let lr = if self.config.multiscale {
            self.config.high_lr.at(self.high_updates)
        } else {
            self.config.low_lr.at(self.experience.updates)
        };
        let sample = self
            .high_replay
            .sample(rows, progress, self.experience.noise.rng());
        let (device, plain) = (autodiff(), cpu());
        let moves = self.actors_move();
        let observations = self.inputs(sample.observations.clone(), o);
        let next_observations = self.inputs(sample.next_observations.clone(), o);
        let high = self.high.as_mut().expect("a high level");
        let soft_next = high.soft_next_value(
            batch(&next_observations, rows, o, &plain),
            self.experience.noise.tensor(rows, h, &plain),
        )?;
        let targets = sample.td_targets(self.config.high_gamma, &soft_next);
        let obs = batch(&observations, rows, o, &device);
        let critic = high.critic_step(
            obs.clone(),
            batch(&sample.actions, rows, h, &device),
            batch(&targets, rows, 1, &device),
            batch(&sample.weights, rows, 1, &device),
            lr,
        )?;
        let before = high.actor.valid();
        let reference = if moves {
            let (policy_sample, q) =
                high.policy_value(obs, self.experience.noise.tensor(rows, h, &device));
            let loss = high.soft_actor_terms(&policy_sample, q)?.mean();
            high.actor_step(loss, lr)?;
            let mean_log_prob =
                values(policy_sample.log_prob.detach())?.iter().sum::<f64>() / rows as f64;
            high.temperature_step(mean_log_prob, -(h as f64), self.config.alpha_lr)?;
            Some(policy_sample.distribution)
        } else {
            None
        };
        high.polyak(self.config.off_policy.tau);
        self.high_replay
            .update_priorities(&sample.indices, &critic.td);
        if let Some(reference) = reference {
            self.trust_region(&before, &reference, &observations, o, true)?;
        }
        self.high_updates += 1;
        Ok(())
    }

    /// The stability figures on `rows` replayed states at the greedy policy's actions.
    pub fn diagnostics(&mut self, rows: usize) -> Result<Option<StabilityDiagnostics>> {
        if self.lyapunov.is_none() || self.experience.replay.is_empty() {
            return Ok(None);
        }
        let (hinge, value) = self.greedy_hinge(rows)?;
        Ok(Some(StabilityDiagnostics {
            satisfied: hinge.iter().filter(|h| **h <= 0.0).count() as f64 / rows as f64,
            multiplier: self.multiplier,
            mean_value: value.iter().sum::<f64>() / rows as f64,
        }))
    }

    /// `max(0, LV + decay_rate V - bound)` and V at the greedy actions on `rows` replayed states
    /// (drawn from a generator of their own, seeded by the update count).
    fn greedy_hinge(&mut self, rows: usize) -> Result<(Vec<f64>, Vec<f64>)> {
        let l = self.layout.clone();
        let inputs = l.low_inputs();
        // A generator of its own, so evaluating leaves the training's streams alone.
        let mut rng = <rand_xoshiro::Xoshiro256PlusPlus as rand::SeedableRng>::seed_from_u64(
            self.experience.updates,
        );
        let sample = self
            .experience
            .replay
            .transitions
            .sample_uniform(rows, &mut rng);
        let plain = cpu();
        let Rows {
            inputs: input_rows,
            errors,
            times,
            bases,
        } = l.split_rows(&sample.observations);
        let input_rows = self.inputs(input_rows, inputs);
        let low = crate::learn::off_policy::Actor::greedy(
            &self.low.actor.valid(),
            batch(&input_rows, rows, inputs, &plain),
        );
        let action = values(self.policy_action(&sample.observations, &bases, low, &plain))?;
        let terms = self.model_terms(&errors, &action, &times)?;
        let (v, _) = self.lyapunov.as_ref().expect("checked");
        let generator = v.valid().generator(
            batch(&errors, rows, l.state_dim, &plain),
            terms.drift(&plain),
            &terms.sigma(&plain),
        )?;
        let hinge = values(self.slack(&generator).clamp_min(0.0))?;
        Ok((hinge, values(generator.value)?))
    }
    /// Adds step `t` to the low level's held action (its goal fixed over the step; the reward
    /// less the subgoal miss); when the hold ends (after `action_repeat` steps or at the
    /// episode's end) records it as one transition. Returns whether a low-level update is due.
    /// `now` and `next` are the step's network observations and error states, before and after.
    fn hold_low_step(
        &mut self,
        t: &Transition<'_>,
        (observation, e): (&[f64], &[f64]),
        (next_observation, next_e): (&[f64], &[f64]),
    ) -> Result<bool> {
        let l = self.layout.clone();
        let ended = t.terminated || t.truncated;
        // (The next row's base is never read: next rows feed only the critic's bootstrap
        // input.)
        let base = self.actions.take_chosen()?;
        let row_of = |observation: &[f64], e: &[f64], time: f64, base: &[f64]| -> Vec<f64> {
            let mut row = observation.to_vec();
            row.extend(l.goal_input(e, self.segment.as_ref()));
            row.extend_from_slice(e);
            row.push(time);
            row.extend_from_slice(base);
            row
        };
        let next_time = t.time + self.dt;
        let mut reward = t.reward;
        if let (Hierarchy::Subgoal, Some(segment)) = (l.hierarchy, self.segment.as_ref()) {
            let miss: f64 = segment
                .subgoal
                .iter()
                .zip(next_e)
                .map(|(g, e)| (g - e) * (g - e))
                .sum();
            reward -= self.config.subgoal_weight * miss * self.dt;
        }
        let hold = self
            .hold
            .as_mut()
            .expect("the act of this step holds an output");
        if hold.first.is_none() {
            let row = row_of(observation, e, t.time, &base);
            let low = self.actions.squashed(&base, t.action)[l.action_dim - l.low_dim..].to_vec();
            hold.first = Some((row, low, t.time));
        }
        hold.reward += hold.discount * reward;
        hold.discount *= self.config.off_policy.gamma;
        hold.steps += 1;
        if hold.steps < self.config.action_repeat && !ended {
            return Ok(false);
        }
        let hold = self.hold.take().expect("checked");
        let (row, low_action, time) = hold.first.expect("set at the first step");
        let next_row = row_of(
            next_observation,
            next_e,
            next_time,
            &vec![0.0; l.action_dim],
        );
        Ok(self.experience.record(&Transition {
            observation: &row,
            action: &low_action,
            reward: hold.reward,
            next_observation: &next_row,
            terminated: t.terminated,
            truncated: t.truncated,
            time,
        }))
    }

    /// Adds step `t` to the high level's SMDP transition, which closes (into the high replay)
    /// after T_h steps or at the episode's end. Returns whether it closed.
    fn advance_segment(&mut self, t: &Transition<'_>, next_observation: &[f64]) -> bool {
        let ended = t.terminated || t.truncated;
        let Some(segment) = self.segment.as_mut() else {
            return false;
        };
        segment.reward += segment.discount * t.reward;
        segment.discount *= self.config.off_policy.gamma;
        segment.steps += 1;
        if segment.steps < self.layout.high_period && !ended {
            return false;
        }
        self.high_replay.push(
            &segment.observation,
            &segment.output,
            segment.reward,
            next_observation,
            t.terminated,
        );
        if ended {
            self.segment = None;
        }
        true
    }
}

impl Agent for Mtlhrl {
    fn act(&mut self, plant_observation: &[f64], time: f64, explore: bool) -> Result<Vec<f64>> {
        crate::error::check_vector("observation", plant_observation, self.layout.plant_obs_dim)?;
        let e = self.error_of(plant_observation)?;
        let observation =
            &self
                .layout
                .observation_input(plant_observation, time, self.memory.inputs());
        // Both levels' networks see the same normalized observation.
        let network_observation = self.inputs(observation.to_vec(), self.layout.obs_dim);
        let warming = explore && self.experience.steps < self.config.off_policy.learning_starts;
        if self.high.is_some() && segment_due(self.segment.as_ref(), self.layout.high_period) {
            let output = if warming {
                self.uniform(self.layout.high_dim)
            } else {
                let noise = explore.then_some(&mut self.experience.noise);
                let high = self.high.as_ref().expect("checked");
                Self::output(high, &network_observation, noise)?
            };
            self.segment = Some(Segment::open(&self.layout, observation, output));
        }
        let low = match self.hold.as_ref() {
            Some(hold) if hold.steps < self.config.action_repeat => hold.output.clone(),
            _ => {
                let mut input = network_observation;
                input.extend(self.layout.goal_input(&e, self.segment.as_ref()));
                let low = if warming {
                    self.uniform(self.layout.low_dim)
                } else {
                    let noise = explore.then_some(&mut self.experience.noise);
                    Self::output(&self.low, &input, noise)?
                };
                self.hold = Some(Hold {
                    output: low.clone(),
                    first: None,
                    reward: 0.0,
                    discount: 1.0,
                    steps: 0,
                });
                low
            }
        };
        let high = self
            .segment
            .as_ref()
            .map(|s| s.output.clone())
            .unwrap_or_default();
        let output = self.layout.compose(&high, &low);
        self.actions.choose(plant_observation, time, &output)
    }

    fn observe(&mut self, t: &Transition<'_>, progress: f64) -> Result<Option<UpdateStats>> {
        let (e, next_e) = (
            self.error_of(t.observation)?,
            self.error_of(t.next_observation)?,
        );
        let observation =
            self.layout
                .observation_input(t.observation, t.time, self.memory.inputs());
        self.memory
            .update(self.model.as_ref(), t.time, (&e, t.action, &next_e))?;
        let next_observation = self.layout.observation_input(
            t.next_observation,
            t.time + self.dt,
            self.memory.inputs(),
        );
        if t.terminated || t.truncated {
            self.memory.reset();
        }
        let due = self.hold_low_step(t, (&observation, &e), (&next_observation, &next_e))?;
        let segment_closed = self.advance_segment(t, &next_observation);
        if let Some(norm) = self.observation_norm.as_mut() {
            norm.update(&observation[..self.layout.normalized_dim()], 1);
        }
        if !due {
            return Ok(None);
        }
        let stats = self.low_update(progress)?;
        let high_due = if self.config.high_every_step {
            true
        } else {
            segment_closed
        };
        if self.high.is_some() && high_due && self.high_replay.len() >= self.config.high_batch_size
        {
            self.high_update(progress)?;
        }
        Ok(Some(stats))
    }

    fn save(&self, dir: &Path) -> Result<serde_json::Value> {
        let mut ids = self.low.save(dir, "low_")?;
        if let Some(high) = &self.high {
            ids.extend(high.save(dir, "high_")?);
            self.high_replay
                .save(&dir.join("high_replay.safetensors"))?;
        }
        if let Some((v, optimizer)) = &self.lyapunov {
            ids.push(save_network(v, dir, "lyapunov")?);
            save_optimizer(optimizer, dir, "lyapunov")?;
        }
        let state = SavedState {
            experience: self.experience.save(dir, ids)?,
            multiplier: self.multiplier,
            high_updates: self.high_updates,
            pretrain: self.pretrain.clone(),
            observation_norm: self.observation_norm.clone(),
        };
        serde_json::to_value(state).map_err(|e| Error::Io(e.to_string()))
    }

    fn policy(&self) -> Result<Box<dyn Controller>> {
        Ok(Box::new(HierarchicalController {
            model: self.model.clone(),
            layout: self.layout.clone(),
            actions: self.actions.try_clone()?,
            low: self.low.actor.valid(),
            high: self.high.as_ref().map(|h| h.actor.valid()),
            segment: None,
            held: None,
            action_repeat: self.config.action_repeat,
            observation_norm: self.observation_norm.clone(),
            memory: self.memory.clone(),
            last_step: None,
        }))
    }

    fn updates(&self) -> u64 {
        self.experience.updates
    }

    fn diagnostics(&mut self) -> Result<Option<StabilityDiagnostics>> {
        Mtlhrl::diagnostics(self, 1024)
    }
}

impl AlgoConfig for MtlhrlConfig {
    fn validate(&self) -> Result<()> {
        MtlhrlConfig::validate(self)
    }

    fn table(&self) -> Result<toml::Table> {
        crate::config::to_table(self)
    }

    fn agent(
        &self,
        plant: &dyn crate::plant::Plant,
        controllers: &ControllerConfig,
        seed: u64,
    ) -> Result<Box<dyn Agent>> {
        let agent = Mtlhrl::new(
            self.clone(),
            plant.spec(),
            plant.dynamics(),
            controllers,
            seed,
        )?;
        Ok(Box::new(agent))
    }

    fn load_agent(
        &self,
        plant: &dyn crate::plant::Plant,
        controllers: &ControllerConfig,
        dir: &Path,
        state: serde_json::Value,
    ) -> Result<Box<dyn Agent>> {
        let (spec, model) = (plant.spec(), plant.dynamics());
        let agent = Mtlhrl::load(self.clone(), spec, model, controllers, dir, state)?;
        Ok(Box::new(agent))
    }

    fn policy(
        &self,
        plant: &dyn crate::plant::Plant,
        controllers: &ControllerConfig,
        dir: &Path,
        state: serde_json::Value,
    ) -> Result<RestoredPolicy> {
        let (spec, model) = (plant.spec(), plant.dynamics());
        Mtlhrl::load_policy(self.clone(), spec, model, controllers, dir, state)
    }

    fn update_periods(&self) -> Vec<u64> {
        vec![self.high_period as u64, self.lyapunov_period]
    }

    fn constraint(&self) -> Option<crate::learn::lyapunov::LyapunovConstraint> {
        Some(crate::learn::lyapunov::LyapunovConstraint {
            decay_rate: self.decay_rate,
            bound: self.bound,
        })
    }

    fn clone_box(&self) -> Box<dyn AlgoConfig> {
        Box::new(self.clone())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learn::agent::explore_step;
    use crate::learn::lyapunov::{LyapunovConfig, PretrainConfig};
    use crate::learn::mlp::MlpConfig;
    use crate::learn::off_policy::OffPolicyConfig;
    use crate::learn::residual::WarmStart;
    use crate::learn::scalar;
    use crate::learn::seed_backend;
    use crate::learn::target::{flat_parameters, interpolate};
    use crate::plant::{Plant, ResetOptions};

    /// Slacks of a batch that violates the constraint everywhere (one row by a million, in V's
    /// units), the same batch holding it everywhere, and V there.
    const VIOLATED: [f64; 4] = [0.5, 3.0, 0.2, 1e6];
    const HELD: [f64; 4] = [-0.5, -3.0, -0.2, -1e6];
    const VALUE: [f64; 4] = [1.0, 2.0, 0.5, 4.0];

    #[test]
    fn the_signed_dual_step_rises_falls_and_stays_in_its_box() {
        // Lambda rises under violation, falls where the constraint holds, stays in
        // [0, max_multiplier].
        let config = MtlhrlConfig {
            max_multiplier: 2.0,
            ..Default::default()
        };
        assert!(config.signed_dual_step, "the signed step is the default");
        let rise = dual_step(&config, 1.0, 0.1, &VIOLATED, &VALUE);
        let fall = dual_step(&config, 1.0, 0.1, &HELD, &VALUE);
        // Each row's normalized slack lies in [-1, 1]: a step moves lambda by at most its size,
        // however large the violation is in V's units.
        assert!(1.0 < rise && rise <= 1.1 + 1e-12, "{rise}");
        assert!((0.9 - 1e-12..1.0).contains(&fall), "{fall}");
        // Projected onto [0, max_multiplier]: long runs of either end exactly at a bound.
        let (mut up, mut down) = (1.0, 1.0);
        for _ in 0..100 {
            up = dual_step(&config, up, 0.5, &VIOLATED, &VALUE);
            down = dual_step(&config, down, 0.5, &HELD, &VALUE);
            assert!((0.0..=2.0).contains(&up) && (0.0..=2.0).contains(&down));
        }
        assert_eq!((up, down), (2.0, 0.0));
        // The normalization has no units: with bound = 0, V and LV a thousand times larger give
        // the same step.
        let unitless = MtlhrlConfig {
            bound: 0.0,
            ..config.clone()
        };
        let scaled = |x: &[f64]| x.iter().map(|v| 1000.0 * v).collect::<Vec<_>>();
        let mixed = [0.5, -3.0, 0.2, -1.0];
        let a = dual_step(&unitless, 1.0, 0.1, &mixed, &VALUE);
        let b = dual_step(
            &unitless,
            1.0,
            0.1,
            &scaled(&mixed[..]),
            &scaled(&VALUE[..]),
        );
        assert!((a - b).abs() <= 1e-12, "{a} {b}");
        // The paper's halving applies after the projection.
        let halving = MtlhrlConfig {
            halve_multiplier_on_violation: true,
            ..config.clone()
        };
        assert_eq!(dual_step(&halving, 1.0, 0.1, &VIOLATED, &VALUE), rise / 2.0);
        // Slacks that are not numbers, or infinite, move lambda by at most the step either way.
        let broken = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 0.0];
        let step = dual_step(&config, 1.0, 0.1, &broken, &VALUE);
        assert!((0.9..=1.1).contains(&step), "{step}");
    }

    #[test]
    fn the_dual_step_is_its_formula_on_worked_values() {
        // alpha = 0.1, beta = 0.05; rows (s, V) = (0.5, 1) and (-0.3, 2): LV = s + beta - alpha V
        // = 0.45 and -0.45, scales |LV| + alpha |V| + beta = 0.6 and 0.7, so the signed step's
        // direction is (0.5 / 0.6 - 0.3 / 0.7) / 2 = 17 / 84, the hinge's (0.5 + 0) / 2.
        let config = MtlhrlConfig {
            decay_rate: 0.1,
            bound: 0.05,
            max_multiplier: 10.0,
            halve_multiplier_on_violation: false,
            ..Default::default()
        };
        let (slack, value) = ([0.5, -0.3], [1.0, 2.0]);
        let signed = dual_step(&config, 1.0, 0.1, &slack, &value);
        assert!(
            (signed - (1.0 + 0.1 * 17.0 / 84.0)).abs() < 1e-12,
            "{signed}"
        );
        let hinge = MtlhrlConfig {
            signed_dual_step: false,
            ..config
        };
        let step = dual_step(&hinge, 1.0, 0.1, &slack, &value);
        assert!((step - 1.025).abs() < 1e-12, "{step}");
    }

    #[test]
    fn the_hinge_dual_step_never_lowers_lambda() {
        // Why the signed step exists: on the hinge, lambda can only climb, and one large
        // violation in V's units sends it to the cap in a single step.
        let config = MtlhrlConfig {
            signed_dual_step: false,
            max_multiplier: 2.0,
            ..Default::default()
        };
        assert_eq!(dual_step(&config, 1.0, 0.1, &HELD, &VALUE), 1.0);
        assert_eq!(dual_step(&config, 1.0, 0.1, &VIOLATED, &VALUE), 2.0);
    }

    /// A 16-wide network of the default depth and activation, for quick agents.
    fn narrow() -> MlpConfig {
        MlpConfig {
            width: 16,
            ..Default::default()
        }
    }

    #[test]
    fn a_fresh_residual_agent_acts_as_the_reference_law() {
        // The warm start: zero output layers make the first greedy policy the reference
        // controller bit for bit, on both plants and with every hierarchy.
        for (plant, hierarchy, model_error_input, action_history) in [
            ("hyperchaos8d", Hierarchy::Subgoal, false, 0),
            ("hyperchaos8d", Hierarchy::None, true, 0),
            ("arm5dof", Hierarchy::Subgoal, true, 2),
            ("arm5dof", Hierarchy::Split, false, 1),
        ] {
            let mut plant = crate::plant::build_plant(plant, &toml::Table::new()).unwrap();
            let config = MtlhrlConfig {
                hierarchy,
                model_error_input,
                action_history,
                actor: narrow(),
                critic: narrow(),
                lyapunov_constraint: false,
                ..Default::default()
            };
            let controllers = ControllerConfig::default();
            let agent =
                Mtlhrl::new(config, plant.spec(), plant.dynamics(), &controllers, 1).unwrap();
            let mut policy = agent.policy().unwrap();
            let mut reference =
                crate::control::build_controller("reference", plant.as_ref(), &controllers)
                    .unwrap();
            let reset = plant.reset(Some(4), &ResetOptions::default()).unwrap();
            let (mut observation, mut time) = (reset.observation, reset.info.time);
            for _ in 0..30 {
                let action = policy.act(&observation, time).unwrap();
                assert_eq!(action, reference.act(&observation, time).unwrap());
                let next = plant.step(&action).unwrap();
                (observation, time) = (next.observation, next.info.time);
            }
        }
    }

    #[test]
    fn the_model_error_input_is_what_the_nominal_model_misses() {
        // hyperchaos8d without noise under the reference law: with the plant's input gain at 2
        // the model misses -(2 - 1) u of de/dt, and the filtered residual follows the filtered
        // -u; at 1 only the one-step discretization of the drift is left.
        let filtered_miss = |gain: f64| {
            let mut table = toml::Table::new();
            table.insert("process_noise_variance".into(), 0.0.into());
            table.insert("input_gain".into(), gain.into());
            let mut plant = crate::plant::build_plant("hyperchaos8d", &table).unwrap();
            let config = MtlhrlConfig {
                model_error_input: true,
                ..Default::default()
            };
            let spec = plant.spec().clone();
            let model = plant.dynamics();
            let layout = Layout::of(&config, &spec, model.as_ref()).unwrap();
            let mut filter = EpisodeMemory::new(&config, &layout, &spec).unwrap();
            let mut law = crate::control::build_controller(
                "reference",
                plant.as_ref(),
                &ControllerConfig::default(),
            )
            .unwrap();
            let reset = plant.reset(Some(1), &ResetOptions::default()).unwrap();
            let (mut observation, mut time) = (reset.observation, reset.info.time);
            let a = spec.dt / (config.model_error_time_constant + spec.dt);
            let mut mean_action = vec![0.0; 8];
            for _ in 0..300 {
                let u = law.act(&observation, time).unwrap();
                let next = plant.step(&u).unwrap();
                let (e, next_e) = (
                    model.observed_error(&observation).unwrap(),
                    model.observed_error(&next.observation).unwrap(),
                );
                filter
                    .update(model.as_ref(), time, (&e, &u, &next_e))
                    .unwrap();
                for (m, u) in mean_action.iter_mut().zip(&u) {
                    *m += a * (u - *m);
                }
                (observation, time) = (next.observation, next.info.time);
            }
            let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
            let miss: Vec<f64> = filter
                .inputs()
                .iter()
                .zip(&mean_action)
                .map(|(d, u)| d + (gain - 1.0) * u)
                .collect();
            (norm(&miss), norm(filter.inputs()), norm(&mean_action))
        };
        // Without process noise the plant's substeps follow the model's drift exactly: what
        // is left is rounding (1e-12 of a filtered action of ~70).
        let (miss, estimate, action) = filtered_miss(2.0);
        assert!(
            miss < 1e-9 * action && estimate > 0.5 * action,
            "{miss} {estimate} {action}"
        );
        let (_, estimate, action) = filtered_miss(1.0);
        assert!(estimate < 1e-9 * action, "{estimate} {action}");
    }

    #[test]
    fn the_action_history_is_the_last_actions_over_their_bounds_oldest_first() {
        let plant = crate::plant::build_plant("arm5dof", &toml::Table::new()).unwrap();
        let config = MtlhrlConfig {
            model_error_input: true,
            action_history: 2,
            ..Default::default()
        };
        let spec = plant.spec().clone();
        let model = plant.dynamics();
        let layout = Layout::of(&config, &spec, model.as_ref()).unwrap();
        assert_eq!(layout.obs_dim, 20 + 10 + 2 * 5);
        let mut memory = EpisodeMemory::new(&config, &layout, &spec).unwrap();
        assert_eq!(memory.inputs(), vec![0.0; 20]);
        let e = vec![0.1; 10];
        let efforts = &spec.action_space.high;
        let (first, second, third): (Vec<f64>, Vec<f64>, Vec<f64>) = (
            efforts.iter().map(|h| 0.5 * h).collect(),
            efforts.iter().map(|h| -h).collect(),
            vec![0.0; 5],
        );
        for u in [&first, &second, &third] {
            memory.update(model.as_ref(), 0.0, (&e, u, &e)).unwrap();
        }
        // The two latest, over the efforts (symmetric bounds: the centre is 0).
        let history: Vec<f64> = [vec![-1.0; 5], vec![0.0; 5]].concat();
        assert_eq!(memory.inputs()[10..], history);
        memory.reset();
        assert_eq!(memory.inputs(), vec![0.0; 20]);
    }

    #[test]
    fn a_repeated_action_is_held_and_learned_from_as_one_transition() {
        let repeat = 3;
        let config = MtlhrlConfig {
            hierarchy: Hierarchy::None,
            warm_start: WarmStart::NONE,
            action_repeat: repeat,
            lyapunov_constraint: false,
            ..Default::default()
        };
        let mut plant = crate::plant::build_plant("pendulum", &toml::Table::new()).unwrap();
        let controllers = ControllerConfig::default();
        let mut agent =
            Mtlhrl::new(config, plant.spec(), plant.dynamics(), &controllers, 2).unwrap();
        // The greedy policy (random output layer, no base): one action per `repeat` steps,
        // whatever the observations in between.
        let mut policy = agent.policy().unwrap();
        let actions: Vec<Vec<f64>> = (0..7)
            .map(|k| {
                let th = 0.4 * k as f64;
                policy
                    .act(&[th.cos(), th.sin(), 0.3 * k as f64], 0.0)
                    .unwrap()
            })
            .collect();
        for k in 0..7 {
            let same = actions[k] == actions[k - k % repeat];
            assert!(same, "step {k}");
        }
        assert_ne!(actions[0], actions[3]);
        // Training: 200-step episodes record ceil(200 / 3) transitions each, the held action
        // every step of a hold.
        for episode in 0..2 {
            let reset = plant
                .reset(Some(episode), &ResetOptions::default())
                .unwrap();
            let (mut observation, mut time) = (reset.observation, reset.info.time);
            let mut held = Vec::new();
            for k in 0.. {
                let (step, _) =
                    explore_step(&mut agent, plant.as_mut(), &observation, time, 0.0, false)
                        .unwrap();
                // No base and a box the outputs never leave: applied = chosen.
                let action = step.info.applied_action.clone().unwrap();
                if k % repeat == 0 {
                    held = action.clone();
                }
                assert_eq!(action, held, "step {k}");
                if step.truncated {
                    break;
                }
                (observation, time) = (step.observation, step.info.time);
            }
        }
        assert_eq!(
            agent.experience.replay.len(),
            2 * 200_usize.div_ceil(repeat)
        );
    }

    /// A small one-level agent with the constraint on every `period`-th update, learning from
    /// the first 20 transitions on with its actor moving.
    /// A fresh agent of `config` on plant `plant` (its built-in config), seeded with `seed`.
    fn agent_on(plant: &str, config: MtlhrlConfig, seed: u64) -> (Mtlhrl, Box<dyn Plant>) {
        let plant = crate::plant::build_plant(plant, &toml::Table::new()).unwrap();
        let agent = Mtlhrl::new(
            config,
            plant.spec(),
            plant.dynamics(),
            &ControllerConfig::default(),
            seed,
        )
        .unwrap();
        (agent, plant)
    }

    fn small_constrained(period: u64) -> MtlhrlConfig {
        MtlhrlConfig {
            hierarchy: Hierarchy::None,
            lyapunov_period: period,
            actor: narrow(),
            critic: narrow(),
            lyapunov: LyapunovConfig {
                features: MlpConfig {
                    width: 16,
                    ..LyapunovConfig::default().features
                },
                ..Default::default()
            },
            pretrain: PretrainConfig {
                steps: 20,
                ..Default::default()
            },
            actor_delay: 0,
            off_policy: OffPolicyConfig {
                batch_size: 16,
                learning_starts: 20,
                ..MtlhrlConfig::default().off_policy
            },
            high_batch_size: 8,
            ..Default::default()
        }
    }

    #[test]
    fn with_a_lyapunov_period_v_and_lambda_step_on_every_nth_update_only() {
        let period = 3;
        let config = small_constrained(period);
        let mut plant = crate::plant::build_plant("hyperchaos8d", &toml::Table::new()).unwrap();
        let controllers = ControllerConfig::default();
        let mut agent =
            Mtlhrl::new(config, plant.spec(), plant.dynamics(), &controllers, 5).unwrap();
        let reset = plant.reset(Some(1), &ResetOptions::default()).unwrap();
        let (mut observation, mut time) = (reset.observation, reset.info.time);
        let v_of = |agent: &Mtlhrl| flat_parameters(&agent.lyapunov.as_ref().unwrap().0);
        let (mut v, mut multiplier) = (v_of(&agent), agent.multiplier);
        let mut steps_of_v = Vec::new();
        while agent.experience.updates < 12 {
            let before = agent.experience.updates;
            let (step, _) =
                explore_step(&mut agent, plant.as_mut(), &observation, time, 0.0, false).unwrap();
            if agent.experience.updates > before {
                let now = v_of(&agent);
                if now != v {
                    steps_of_v.push(before);
                }
                // lambda moves only with V (it may also stay put at a bound of its box).
                assert!(
                    now != v || agent.multiplier == multiplier,
                    "update {before}"
                );
                (v, multiplier) = (now, agent.multiplier);
            }
            (observation, time) = (step.observation, step.info.time);
        }
        assert_eq!(steps_of_v, vec![0, 3, 6, 9]);
    }

    #[test]
    fn the_constraint_s_actor_term_moves_the_actor_only_with_lambda_above_zero_or_the_descent_term()
    {
        // decay_rate = 100 makes the slack LV + decay V - bound positive wherever V is not
        // small, so the hinge has rows to act on.
        let config = MtlhrlConfig {
            decay_rate: 100.0,
            ..small_constrained(1)
        };
        let mut plant = crate::plant::build_plant("hyperchaos8d", &toml::Table::new()).unwrap();
        let controllers = ControllerConfig::default();
        let mut agent = Mtlhrl::new(
            config.clone(),
            plant.spec(),
            plant.dynamics(),
            &controllers,
            6,
        )
        .unwrap();
        let reset = plant.reset(Some(2), &ResetOptions::default()).unwrap();
        let (mut observation, mut time) = (reset.observation, reset.info.time);
        while agent.experience.updates < 2 {
            let (step, _) =
                explore_step(&mut agent, plant.as_mut(), &observation, time, 0.0, false).unwrap();
            (observation, time) = (step.observation, step.info.time);
        }
        // Two copies of one agent (through a checkpoint: no second draw from burn's global
        // RNG), one update each on the same sample, at lambda = 0 and at lambda = 50.
        let dir = std::env::temp_dir().join(format!("mtlhrl-actor-term-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let state = agent.save(&dir).unwrap();
        let stepped = |multiplier: f64, descent: f64| {
            let mut copy = Mtlhrl::load(
                MtlhrlConfig {
                    lyapunov_descent: descent,
                    ..config.clone()
                },
                plant.spec(),
                plant.dynamics(),
                &controllers,
                &dir,
                state.clone(),
            )
            .unwrap();
            copy.multiplier = multiplier;
            copy.low_update(0.5).unwrap();
            let (hinge, _) = copy.greedy_hinge(64).unwrap();
            (
                flat_parameters(&copy.low.actor),
                hinge.iter().sum::<f64>() / 64.0,
            )
        };
        let ((free, free_hinge), (held, held_hinge)) = (stepped(0.0, 0.0), stepped(50.0, 0.0));
        let ((again, _), (descending, _)) = (stepped(0.0, 0.0), stepped(0.0, 1.0));
        // The term's direction: the constrained step lowers the violation at the greedy actions
        // below the free step's (measured: mean hinge 2.88025 against 2.88046; with the term's
        // sign flipped 2.88938 against 2.88922).
        assert!(held_hinge < free_hinge, "{held_hinge} against {free_hinge}");
        std::fs::remove_dir_all(&dir).ok();
        assert_eq!(free, again, "an update is a function of the agent's state");
        assert_ne!(
            free, held,
            "lambda = 50 adds the hinge's gradient to the actor's"
        );
        assert_ne!(
            free, descending,
            "the descent term moves the actor at lambda = 0"
        );
    }

    fn small_policy(seed: u64, device: &Device) -> GaussianPolicy {
        seed_backend(seed);
        let config = MlpConfig {
            width: 16,
            depth: 2,
            ..Default::default()
        };
        GaussianPolicy::new(&config, 3, 2, device)
    }

    /// The fraction f with `actor = before + f (stepped - before)`, checked on every parameter.
    fn fraction_on_segment(
        actor: &GaussianPolicy,
        before: &GaussianPolicy,
        stepped: &GaussianPolicy,
    ) -> f64 {
        let (a, b, s) = (
            flat_parameters(actor),
            flat_parameters(before),
            flat_parameters(stepped),
        );
        let widest = (0..b.len())
            .max_by(|&i, &j| (s[i] - b[i]).abs().total_cmp(&(s[j] - b[j]).abs()))
            .expect("parameters");
        let f = (a[widest] - b[widest]) / (s[widest] - b[widest]);
        for (k, ((a, b), s)) in a.iter().zip(&b).zip(&s).enumerate() {
            let on_segment = b + f * (s - b);
            assert!(
                (a - on_segment).abs() <= 1e-5 * (1.0 + b.abs() + s.abs()),
                "parameter {k}: {a} is not on the segment at {f}"
            );
        }
        f
    }

    #[test]
    fn the_line_search_keeps_every_step_within_the_kl_limit() {
        let before = small_policy(21, &cpu());
        let inputs: Vec<f64> = (0..24).map(|k| (0.37 * k as f64).sin()).collect();
        let x = batch(&inputs, 8, 3, &cpu());
        let kl = |actor: &GaussianPolicy| {
            scalar(actor.valid().kl_divergence(&before, x.clone()).mean()).unwrap()
        };
        // A long step (to another network) and a short one (a thousandth of the way).
        let stepped = small_policy(22, &autodiff());
        let full = kl(&stepped);
        assert!(full > 0.0, "{full}");
        let point = |fraction: f64| interpolate(stepped.clone(), &before, fraction, &autodiff());
        let reference = || before.distribution(x.clone());

        // Without a limit the step stands, with its KL.
        let (kept, divergence) =
            line_search(stepped.clone(), &before, reference(), &x, None, 10).unwrap();
        assert_eq!(flat_parameters(&kept), flat_parameters(&stepped));
        assert_eq!(divergence, full);
        // A step within the limit stands unchanged.
        let short = point(1e-3);
        let (kept, divergence) = line_search(
            short.clone(),
            &before,
            reference(),
            &x,
            Some(full / 100.0),
            10,
        )
        .unwrap();
        assert_eq!(flat_parameters(&kept), flat_parameters(&short));
        assert!(divergence <= full / 100.0);

        for limit in [2.0 * full, full / 3.0, full / 100.0, full / 1e4, full / 1e8] {
            for steps in [0, 3, 10] {
                let (kept, divergence) = line_search(
                    stepped.clone(),
                    &before,
                    reference(),
                    &x,
                    Some(limit),
                    steps,
                )
                .unwrap();
                let case = format!("limit {limit:e}, {steps} tries");
                assert!(divergence <= limit, "{case}: KL {divergence}");
                // The KL it reports is the kept actor's.
                let actual = kl(&kept);
                assert!(
                    (divergence - actual).abs() <= 1e-6 * actual.max(1e-12),
                    "{case}: reported {divergence}, actual {actual}"
                );
                // The fractions of the step it tries: each at most half the last, and
                // 0.9 sqrt(limit / KL) of it when that is smaller.
                let mut tried = vec![1.0];
                while tried.len() <= steps {
                    let last = *tried.last().expect("the step itself");
                    let beyond = kl(&point(last));
                    if beyond <= limit {
                        break;
                    }
                    let quadratic = 0.9 * (limit / beyond).sqrt();
                    tried.push(last * quadratic.min(0.5));
                }
                // The kept actor is one of them (or no step) ...
                let f = fraction_on_segment(&kept, &before, &stepped);
                let nearest = (0..=tried.len())
                    .min_by(|&a, &b| {
                        let at = |j: usize| tried.get(j).copied().unwrap_or(0.0);
                        (at(a) - f).abs().total_cmp(&(at(b) - f).abs())
                    })
                    .expect("candidates");
                let at = tried.get(nearest).copied().unwrap_or(0.0);
                assert!((f - at).abs() <= 1e-3 * at + 1e-6, "{case}: at {f}");
                // ... and the first within the limit: every one tried before was beyond it.
                for &earlier in &tried[..nearest.min(tried.len())] {
                    assert!(kl(&point(earlier)) > limit, "{case}: shrank too far");
                }
            }
        }
    }

    #[test]
    fn training_keeps_every_actor_step_within_the_kl_limit_and_lambda_in_its_box() {
        let limit = 1e-4;
        let network = MlpConfig {
            width: 16,
            depth: 2,
            ..Default::default()
        };
        let config = MtlhrlConfig {
            actor: network.clone(),
            critic: network,
            lyapunov: LyapunovConfig {
                features: MlpConfig {
                    width: 8,
                    ..LyapunovConfig::default().features
                },
                feature_dim: 4,
                ..Default::default()
            },
            pretrain: PretrainConfig {
                steps: 10,
                batch_size: 32,
                ..Default::default()
            },
            kl_limit: Some(limit),
            max_multiplier: 2.0,
            high_batch_size: 4,
            off_policy: OffPolicyConfig {
                batch_size: 16,
                buffer_size: 1000,
                learning_starts: 32,
                ..MtlhrlConfig::default().off_policy
            },
            ..Default::default()
        };
        let (mut agent, mut plant) = agent_on("pendulum", config, 3);
        let reset = plant.reset(Some(0), &ResetOptions::default()).unwrap();
        let (mut observation, mut time) = (reset.observation, reset.info.time);
        let mut updates = 0;
        for _ in 0..96 {
            let (step, stats) =
                explore_step(&mut agent, plant.as_mut(), &observation, time, 0.5, false).unwrap();
            if let Some(stats) = stats {
                updates += 1;
                // The low actor's step: UpdateStats::extra is the KL of the step kept.
                assert!(stats.extra <= limit, "update {updates}: KL {}", stats.extra);
            }
            assert!(
                (0.0..=2.0).contains(&agent.multiplier),
                "{}",
                agent.multiplier
            );
            (observation, time) = (step.observation, step.info.time);
        }
        assert!(updates >= 60, "{updates} updates");
    }

    #[test]
    fn training_under_violation_raises_lambda_and_without_it_leaves_lambda_at_zero() {
        // decay_rate = 100 puts LV + decay_rate V - bound above 0 wherever V is not small, so
        // the dual steps of a training run must raise lambda from 0; at decay_rate = 1e-6 the
        // condition holds almost everywhere and the signed steps keep lambda at its floor.
        let multipliers = |decay_rate: f64| {
            let config = MtlhrlConfig {
                decay_rate,
                initial_multiplier: 0.0,
                ..small_constrained(1)
            };
            let (mut agent, mut plant) = agent_on("hyperchaos8d", config, 4);
            assert_eq!(agent.multiplier, 0.0);
            let reset = plant.reset(Some(1), &ResetOptions::default()).unwrap();
            let (mut observation, mut time) = (reset.observation, reset.info.time);
            let mut seen = vec![];
            while agent.experience.updates < 20 {
                let (step, stats) =
                    explore_step(&mut agent, plant.as_mut(), &observation, time, 0.5, false)
                        .unwrap();
                if stats.is_some() {
                    seen.push(agent.multiplier);
                }
                (observation, time) = (step.observation, step.info.time);
            }
            seen
        };
        let violated = multipliers(100.0);
        assert!(*violated.last().unwrap() > 0.0, "{violated:?}");
        assert!(
            violated.windows(2).filter(|w| w[1] > w[0]).count() >= 10,
            "{violated:?}"
        );
        let held = multipliers(1e-6);
        assert!(held.iter().all(|m| *m < 1e-3), "{held:?}");
    }
}
