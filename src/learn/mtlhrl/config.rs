//! The `[mtlhrl]` section: every hyperparameter and switch of MTLHRL and its variants, with
//! the paper's defaults where it gives them (DESIGN §5 for the rest).

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::learn::agent::{Algo, AlgoEntry};
use crate::learn::lyapunov::{LyapunovConfig, PretrainConfig};
use crate::learn::mlp::MlpConfig;
use crate::learn::off_policy::OffPolicyConfig;
use crate::learn::replay::PrioritizedConfig;
use crate::learn::residual::WarmStart;
use crate::learn::schedule::Schedule;

/// How the levels share the control.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum Hierarchy {
    /// HIRO-style error-space subgoals.
    Subgoal,
    /// The paper-literal split of the action vector.
    Split,
    /// One level.
    None,
}

/// The `[mtlhrl]` section of a training config.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(default)]
pub struct MtlhrlConfig {
    /// How the levels share the control.
    pub hierarchy: Hierarchy,
    /// The warm start: `policy_base` (a residual on the reference law by default),
    /// `residual_scale` and `residual_penalty` (in the low actor's loss).
    #[serde(flatten)]
    pub warm_start: WarmStart,
    /// T_h: control steps per high-level decision.
    pub high_period: usize,
    /// Subgoals are the error-space points `subgoal_range h`, h in [-1, 1]^n (h = 0: converge).
    pub subgoal_range: f64,
    /// Weight of the low level's subgoal penalty `|e' - g|^2 dt`.
    pub subgoal_weight: f64,
    /// With `split`: how many leading action components the high level sets.
    pub split_high_dims: usize,
    /// The Lyapunov constraint (off: no V, no lambda).
    pub lyapunov_constraint: bool,
    /// Two timescales (off: every learner on the low level's schedule).
    pub multiscale: bool,
    /// Update the high level every step instead of every T_h steps.
    pub high_every_step: bool,
    /// Each actor network (both levels).
    pub actor: MlpConfig,
    /// Each critic network (both levels).
    pub critic: MlpConfig,
    /// The Lyapunov function's shape.
    pub lyapunov: LyapunovConfig,
    /// Pretraining of V on the linearization.
    pub pretrain: PretrainConfig,
    /// Hutchinson probes for the generator's trace; the exact trace when absent.
    pub hutchinson_probes: Option<usize>,
    /// The constraint (its term in the low actor's loss, V's step, lambda's step) is taken on
    /// every this-many-th low-level update only; 1: on every one.
    pub lyapunov_period: u64,
    /// The constraint's decay rate (the paper's alpha in LV + alpha V <= beta).
    pub decay_rate: f64,
    /// The constraint's bound (the paper's beta).
    pub bound: f64,
    /// Step sizes of the low actor and critic (the paper's alpha_k).
    pub low_lr: Schedule,
    /// Step sizes of V (the paper's beta_k).
    pub lyapunov_lr: Schedule,
    /// Step sizes of the high actor and critic (the paper's gamma_k).
    pub high_lr: Schedule,
    /// Step sizes of the dual ascent on lambda (the paper's alpha_k^lambda).
    pub dual_lr: Schedule,
    /// lambda at the start.
    pub initial_multiplier: f64,
    /// The dual ascent projects lambda onto [0, max_multiplier] (the hinge is unbounded while a
    /// run diverges; an unbounded lambda then swamps the actor's loss for good).
    pub max_multiplier: f64,
    /// The paper's rule: halve lambda when more than 10 % of a batch violates the constraint.
    pub halve_multiplier_on_violation: bool,
    /// The dual step follows the batch's mean normalized slack, signed (lambda falls where the
    /// constraint holds), instead of its mean hinge (which can only raise lambda).
    pub signed_dual_step: bool,
    /// Weight of V's decrease rate E[LV] / E[V] at the policy's action in the low actor's loss,
    /// whatever lambda: the model's gradient of how fast V falls (grad V^T B along the action),
    /// where the critic's gradient is weak; 0: off. Taken on the constraint's updates.
    pub lyapunov_descent: f64,
    /// Weight of the term holding mean V at the mean of the pretrained e^T P e.
    pub scale_weight: f64,
    /// The low level holds each output for this many control steps (the reference law under it
    /// still acts every step) and learns from the held steps as one transition: at a fine
    /// control period one step's action barely moves the state, so its effect on Q is below
    /// the critic's noise.
    pub action_repeat: usize,
    /// Both levels' networks also see the time, as `t / horizon` (the arm's disturbance window
    /// is a function of time its observation does not reveal).
    pub time_input: bool,
    /// Both levels' networks also see the model's error: the observed error's one-step change
    /// less the model's prediction `f(e, u) dt`, per unit time, low-pass filtered with
    /// `model_error_time_constant` (0 at each episode's start). Under parameter error it is
    /// what the nominal model misses — an actuator's gain times u, a delayed torque — which a
    /// memoryless policy cannot otherwise see.
    pub model_error_input: bool,
    /// The filter's time constant, s (> 0).
    pub model_error_time_constant: f64,
    /// Both levels' networks also see the last this many applied actions (each component over
    /// its bound's half-width, oldest first, 0 before the episode's first): on a plant whose
    /// torque arrives late, the commands still on their way are part of its state.
    pub action_history: usize,
    /// Running observation normalization of both levels' network inputs (the statistics are
    /// saved in checkpoints and frozen into the greedy policy).
    pub normalize_observations: bool,
    /// Critic burn-in: low-level updates before either actor takes a step (the critics first
    /// learn the values of the warm-start policy they will improve on).
    pub actor_delay: u64,
    /// Trust region: the largest mean KL of an actor step; none when absent.
    pub kl_limit: Option<f64>,
    /// Tries of the backtracking line search (each shrinks the step at least by half) before
    /// the step is dropped.
    pub line_search_steps: usize,
    /// Discount, target rate and replay (the keys every off-policy agent has).
    #[serde(flatten)]
    pub off_policy: OffPolicyConfig,
    /// Discount of the high level (per segment, the paper's Gamma).
    pub high_gamma: f64,
    /// Initial temperature of both levels.
    pub initial_alpha: f64,
    /// Temperature learning rate (Adam on log alpha).
    pub alpha_lr: f64,
    /// High-level replay batch.
    pub high_batch_size: usize,
    /// Weight of the constraint violation in the low level's priorities.
    pub violation_priority: f64,
}

impl Default for MtlhrlConfig {
    fn default() -> Self {
        // The paper's rates, with k counted in blocks of 1000 updates (DESIGN §5).
        let blocks = |initial, power| Schedule::Blocks {
            initial,
            block: 1000,
            power,
        };
        Self {
            hierarchy: Hierarchy::Subgoal,
            warm_start: WarmStart::REFERENCE,
            high_period: 10,
            subgoal_range: 0.5,
            subgoal_weight: 0.1,
            split_high_dims: 1,
            lyapunov_constraint: true,
            multiscale: true,
            high_every_step: false,
            // 2 x 64: the generator's cost per update leaves 2 x 256 networks ~25 env steps/s
            // on two cores, too few for the training defaults' budgets (docs/results.md).
            actor: MlpConfig {
                width: 64,
                ..Default::default()
            },
            critic: MlpConfig {
                width: 64,
                ..Default::default()
            },
            lyapunov: LyapunovConfig::default(),
            pretrain: PretrainConfig::default(),
            hutchinson_probes: None,
            lyapunov_period: 1,
            decay_rate: 0.1,
            bound: 0.01,
            low_lr: blocks(1e-3, 0.8),
            lyapunov_lr: blocks(5e-4, 0.9),
            high_lr: blocks(1e-4, 1.0),
            dual_lr: blocks(0.1, 0.6),
            initial_multiplier: 1.0,
            max_multiplier: 100.0,
            halve_multiplier_on_violation: false,
            signed_dual_step: true,
            lyapunov_descent: 0.0,
            scale_weight: 1.0,
            action_repeat: 1,
            time_input: false,
            model_error_input: false,
            model_error_time_constant: 0.1,
            action_history: 0,
            normalize_observations: true,
            actor_delay: 2000,
            kl_limit: Some(0.01),
            line_search_steps: 10,
            off_policy: OffPolicyConfig {
                gamma: 0.99,
                tau: 0.005,
                batch_size: 256,
                buffer_size: 100_000,
                learning_starts: 1000,
                grad_clip_norm: Some(1.0),
                prioritized: Some(PrioritizedConfig::default()),
            },
            high_gamma: 0.9,
            initial_alpha: 0.1,
            alpha_lr: 1e-3,
            high_batch_size: 64,
            violation_priority: 1.0,
        }
    }
}

impl MtlhrlConfig {
    /// Checks every field.
    pub fn validate(&self) -> Result<()> {
        self.actor.validate("mtlhrl.actor")?;
        self.critic.validate("mtlhrl.critic")?;
        self.pretrain.validate()?;
        for (name, s) in [
            ("low_lr", &self.low_lr),
            ("lyapunov_lr", &self.lyapunov_lr),
            ("high_lr", &self.high_lr),
            ("dual_lr", &self.dual_lr),
        ] {
            s.validate(&format!("mtlhrl.{name}"))?;
        }
        let fail = |what: &str| Err(Error::Config(format!("mtlhrl: {what}")));
        if self.high_period == 0 || self.high_period > 100_000 {
            return fail("high_period must be in 1..=100000");
        }
        if self.action_history > 100 {
            return fail("action_history must be in 0..=100");
        }
        let tau = self.model_error_time_constant;
        if !(tau.is_finite() && tau > 0.0 && tau <= 1e3) {
            return fail("model_error_time_constant must be in (0, 1e3] s");
        }
        if self.action_repeat == 0 || self.action_repeat > 1000 {
            return fail("action_repeat must be in 1..=1000");
        }
        self.warm_start.validate("mtlhrl")?;
        let positive = [
            self.subgoal_range,
            self.decay_rate,
            self.initial_alpha,
            self.alpha_lr,
        ];
        if positive.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
            return fail("subgoal_range, decay_rate, initial_alpha and alpha_lr must be > 0");
        }
        let non_negative = [
            self.subgoal_weight,
            self.bound,
            self.initial_multiplier,
            self.max_multiplier,
            self.scale_weight,
            self.violation_priority,
            self.lyapunov_descent,
        ];
        if non_negative.iter().any(|v| !(v.is_finite() && *v >= 0.0)) {
            return fail(
                "subgoal_weight, bound, initial_multiplier, max_multiplier, scale_weight, violation_priority and lyapunov_descent must be >= 0",
            );
        }
        if self.kl_limit.is_some_and(|d| !(d.is_finite() && d > 0.0)) {
            return fail("kl_limit must be > 0");
        }
        if !(0.0..=1.0).contains(&self.high_gamma) {
            return fail("high_gamma must be in [0, 1]");
        }
        if self.high_batch_size == 0 || self.off_policy.buffer_size < self.high_batch_size {
            return fail("need 1 <= high_batch_size <= buffer_size");
        }
        if self.lyapunov_period == 0 || self.lyapunov_period > 1000 {
            return fail("lyapunov_period must be in 1..=1000");
        }
        if self.hutchinson_probes == Some(0) {
            return fail("hutchinson_probes must be >= 1 (or absent for the exact trace)");
        }
        self.off_policy.validate("mtlhrl")
    }
}
/// `[mtlhrl]` with a variant's `switches` fixed, whatever the section says.
fn variant(
    table: &toml::Table,
    switches: fn(&mut MtlhrlConfig),
) -> Result<Box<dyn crate::learn::agent::AlgoConfig>> {
    let mut config: MtlhrlConfig = crate::config::from_section(table)?;
    switches(&mut config);
    config.validate()?;
    Ok(Box::new(config))
}

/// MTLHRL as configured: `--algo mtlhrl`.
pub const MTLHRL: Algo = Algo(&AlgoEntry {
    name: "mtlhrl",
    description: "MTLHRL: hierarchical, multi-timescale, Lyapunov-constrained (the `[mtlhrl]` defaults)",
    section: "mtlhrl",
    config_schema: crate::config::schema::<MtlhrlConfig>,
    config: crate::learn::agent::typed_config::<MtlhrlConfig>,
});

/// The single-timescale variant (the paper's STLHRL).
pub const STLHRL: Algo = Algo(&AlgoEntry {
    name: "stlhrl",
    description: "Single-timescale variant: every learner on one schedule, the high level updated every step",
    section: "mtlhrl",
    config_schema: crate::config::schema::<MtlhrlConfig>,
    config: |t| {
        variant(t, |c| {
            c.multiscale = false;
            c.high_every_step = true;
        })
    },
});

/// The ablation without the hierarchy.
pub const NO_HIERARCHY: Algo = Algo(&AlgoEntry {
    name: "mtlhrl-no-hierarchy",
    description: "Ablation: one level (no hierarchy)",
    section: "mtlhrl",
    config_schema: crate::config::schema::<MtlhrlConfig>,
    config: |t| variant(t, |c| c.hierarchy = Hierarchy::None),
});

/// The ablation without the Lyapunov constraint.
pub const NO_LYAPUNOV: Algo = Algo(&AlgoEntry {
    name: "mtlhrl-no-lyapunov",
    description: "Ablation: no Lyapunov constraint",
    section: "mtlhrl",
    config_schema: crate::config::schema::<MtlhrlConfig>,
    config: |t| variant(t, |c| c.lyapunov_constraint = false),
});

/// The ablation on one timescale.
pub const NO_MULTISCALE: Algo = Algo(&AlgoEntry {
    name: "mtlhrl-no-multiscale",
    description: "Ablation: one timescale (the high level still updated every T_h steps)",
    section: "mtlhrl",
    config_schema: crate::config::schema::<MtlhrlConfig>,
    config: |t| variant(t, |c| c.multiscale = false),
});
