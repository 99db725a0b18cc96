//! The pieces the agents share below their interface (`agent.rs`): the critic's input, a policy as a controller, and the off-policy agents' experience (replay,
//! normalization, warm-up) with its config.

use std::path::Path;

use burn::module::Module;
use burn::store::ModuleSnapshot;
use burn::tensor::{Device, Tensor};
use serde::{Deserialize, Serialize};

use crate::control::{Controller, ControllerConfig};
use crate::error::{Error, Result};
use crate::learn::checkpoint::{load_network, named_ids};
use crate::learn::noise::NoiseStream;
use crate::learn::normalize::RunningNorm;
use crate::learn::replay::{PrioritizedConfig, Replay};
use crate::learn::residual::{ActionMap, WarmStart};
use crate::learn::{batch, cpu, values};
use crate::plant::Plant;

/// One environment transition, as the loop hands it to the agent.
#[derive(Clone, Copy, Debug)]
pub struct Transition<'a> {
    /// The observation acted on.
    pub observation: &'a [f64],
    /// The action applied (after the plant's clipping).
    pub action: &'a [f64],
    /// The reward.
    pub reward: f64,
    /// The observation the step ended in.
    pub next_observation: &'a [f64],
    /// The episode terminated (diverged): no bootstrap from `next_observation`.
    pub terminated: bool,
    /// The episode was truncated at its horizon.
    pub truncated: bool,
    /// Simulated time of `observation` (the model's drift may depend on it).
    pub time: f64,
}

impl<'a> Transition<'a> {
    /// The transition of `step`, taken from `observation` at `time` with `action` applied.
    pub fn of(
        observation: &'a [f64],
        time: f64,
        action: &'a [f64],
        step: &'a crate::plant::Step,
    ) -> Self {
        Self {
            observation,
            action,
            reward: step.reward,
            next_observation: &step.observation,
            terminated: step.terminated,
            truncated: step.truncated,
            time,
        }
    }
}

/// A network mapping observations to squashed actions in `[-1, 1]` (its greedy policy).
pub trait Actor: Module + Send + 'static {
    /// Greedy squashed actions for a batch of observations.
    fn greedy(&self, observations: Tensor<2>) -> Tensor<2>;
}

/// A trained actor as a controller: observation -> greedy action in the plant's box (on the
/// base law's action when the actor is a residual).
pub struct PolicyController<A: Actor> {
    actor: A,
    actions: ActionMap,
    obs_dim: usize,
    normalizer: Option<RunningNorm>,
    device: Device,
}

impl<A: Actor> PolicyController<A> {
    /// A controller from an actor (on any device: it is copied to the plain CPU device) and the
    /// map of its outputs to actions.
    pub fn new(actor: &A, actions: ActionMap, obs_dim: usize) -> Self {
        Self {
            actor: actor.valid(),
            actions,
            obs_dim,
            normalizer: None,
            device: cpu(),
        }
    }

    /// Normalizes observations with these (frozen) statistics before the actor sees them.
    pub fn with_normalizer(mut self, normalizer: Option<RunningNorm>) -> Self {
        self.normalizer = normalizer;
        self
    }
}

impl<A: Actor> Controller for PolicyController<A> {
    fn reset(&mut self, seed: u64) {
        self.actions.reset(seed);
    }

    fn act(&mut self, observation: &[f64], time: f64) -> Result<Vec<f64>> {
        crate::error::check_vector("observation", observation, self.obs_dim)?;
        let normalized = self.normalizer.as_ref().map(|n| n.normalize(observation));
        let input = normalized.as_deref().unwrap_or(observation);
        let squashed = values(
            self.actor
                .greedy(batch(input, 1, self.obs_dim, &self.device)),
        )?;
        self.actions.act(observation, time, &squashed)
    }

    /// One forward pass of the actor over every row; the base law (which may hold state, such
    /// as the arm's error filter) from a fresh episode for each.
    fn act_fresh(&mut self, observations: &[Vec<f64>], times: &[f64]) -> Result<Vec<Vec<f64>>> {
        crate::control::check_times(observations, times)?;
        if observations.is_empty() {
            return Ok(vec![]);
        }
        let mut inputs = Vec::with_capacity(observations.len() * self.obs_dim);
        for observation in observations {
            crate::error::check_vector("observation", observation, self.obs_dim)?;
            match &self.normalizer {
                Some(n) => inputs.extend(n.normalize(observation)),
                None => inputs.extend_from_slice(observation),
            }
        }
        let rows = observations.len();
        let squashed = values(
            self.actor
                .greedy(batch(&inputs, rows, self.obs_dim, &self.device)),
        )?;
        observations
            .iter()
            .zip(times)
            .zip(squashed.chunks(squashed.len() / rows))
            .map(|((observation, &time), y)| {
                self.actions.reset(0);
                self.actions.act(observation, time, y)
            })
            .collect()
    }
}

/// The critic's input: observations and squashed actions side by side.
pub fn critic_input(observations: Tensor<2>, squashed_actions: Tensor<2>) -> Tensor<2> {
    Tensor::cat(vec![observations, squashed_actions], 1)
}

/// What an off-policy agent keeps besides its networks: the replay buffer, its noise stream and
/// its counters, with the warm-up of uniform random actions and the schedule of updates.
pub struct Experience {
    /// The replay buffer.
    pub replay: Replay,
    /// Exploration noise, warm-up actions and replay sampling.
    pub noise: NoiseStream,
    /// Transitions recorded.
    pub steps: u64,
    /// Gradient updates made.
    pub updates: u64,
    learning_starts: u64,
    batch_size: usize,
}

/// The layout of the replay's action columns a checkpoint was written with: 2 = the squashed
/// outputs (on the base law where there is one); absent (0) = applied actions, written by
/// builds before warm-started baselines, whose replays this build would misread.
const REPLAY_FORMAT: u32 = 2;

/// The sidecar part of an [`Experience`], with the agent's network ids.
#[derive(Serialize, Deserialize)]
struct ExperienceState {
    steps: u64,
    updates: u64,
    noise: NoiseStream,
    ids: Vec<(String, Vec<u64>)>,
    #[serde(default)]
    replay_format: u32,
}

impl ExperienceState {
    fn parse(state: serde_json::Value, dir: &Path) -> Result<Self> {
        serde_json::from_value(state)
            .map_err(|e| Error::Io(format!("{}: agent state: {e}", dir.display())))
    }
}

/// The hyperparameters every off-policy agent shares (SAC, DDPG, each MTLHRL level): discount,
/// target rate, and the replay. Flattened into each algorithm's section, so the keys stay where
/// they were (`sac.gamma`, `mtlhrl.buffer_size`); each algorithm's `Default` says its own values.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct OffPolicyConfig {
    /// Discount.
    pub gamma: f64,
    /// Polyak rate of the targets.
    pub tau: f64,
    /// Replay batch size.
    pub batch_size: usize,
    /// Replay capacity in transitions.
    pub buffer_size: usize,
    /// Steps of uniform random actions before learning starts.
    pub learning_starts: u64,
    /// Per-parameter gradient norm clip (burn's `GradientClipping::Norm`); none when absent.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grad_clip_norm: Option<f64>,
    /// Prioritized replay; uniform when absent.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub prioritized: Option<PrioritizedConfig>,
}

impl Default for OffPolicyConfig {
    /// SAC's and DDPG's defaults (MTLHRL's `Default` says its own).
    fn default() -> Self {
        Self {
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

impl OffPolicyConfig {
    /// Checks every field; errors name `section`.
    pub fn validate(&self, section: &str) -> Result<()> {
        let fail = |what: &str| Err(Error::Config(format!("{section}: {what}")));
        if !(0.0..=1.0).contains(&self.gamma) || !(0.0..=1.0).contains(&self.tau) {
            return fail("gamma and tau must be in [0, 1]");
        }
        if self.batch_size == 0 || self.buffer_size < self.batch_size {
            return fail("need 1 <= batch_size <= buffer_size");
        }
        if self
            .grad_clip_norm
            .is_some_and(|c| !(c.is_finite() && c > 0.0))
        {
            return fail("grad_clip_norm must be > 0");
        }
        Ok(())
    }

    /// An empty replay and experience counters for `dims` (observation, action) from `seed`.
    pub fn experience(&self, dims: (usize, usize), seed: u64) -> Experience {
        Experience::new(
            dims,
            self.buffer_size,
            self.prioritized.as_ref(),
            self.learning_starts,
            self.batch_size,
            seed,
        )
    }
}

impl Experience {
    /// An empty buffer (prioritized when `prioritized` is given) and a noise stream from `seed`.
    pub fn new(
        dims: (usize, usize),
        capacity: usize,
        prioritized: Option<&PrioritizedConfig>,
        learning_starts: u64,
        batch_size: usize,
        seed: u64,
    ) -> Self {
        let (obs_dim, action_dim) = dims;
        Self {
            replay: match prioritized {
                Some(p) => Replay::prioritized(obs_dim, action_dim, capacity, p.clone()),
                None => Replay::uniform(obs_dim, action_dim, capacity),
            },
            noise: NoiseStream::new(seed),
            steps: 0,
            updates: 0,
            learning_starts,
            batch_size,
        }
    }

    /// While warming up and exploring: `dim` squashed outputs uniform in `[-1, 1]` (the whole
    /// box, or the residual's range on a base law).
    pub fn warm_up_output(&mut self, explore: bool, dim: usize) -> Option<Vec<f64>> {
        if !explore || self.steps >= self.learning_starts {
            return None;
        }
        Some(
            (0..dim)
                .map(|_| rand::RngExt::random_range(self.noise.rng(), -1.0..=1.0))
                .collect(),
        )
    }

    /// Stores a transition; returns whether an update is due (one per step after the warm-up,
    /// once a batch is stored).
    pub fn record(&mut self, t: &Transition<'_>) -> bool {
        self.replay.push(
            t.observation,
            t.action,
            t.reward,
            t.next_observation,
            t.terminated,
        );
        self.steps += 1;
        self.steps >= self.learning_starts && self.replay.len() >= self.batch_size
    }

    /// Stores a transition with its applied action as the squashed output that gives it on the
    /// base `actions` chose it on; returns whether an update is due.
    pub fn record_squashed(&mut self, t: &Transition<'_>, actions: &mut ActionMap) -> Result<bool> {
        let base = actions.take_chosen()?;
        let squashed = actions.squashed(&base, t.action);
        Ok(self.record(&Transition {
            action: &squashed,
            ..*t
        }))
    }

    /// Writes the buffer into `dir` and returns the sidecar state, with the networks' ids.
    pub fn save(&self, dir: &Path, ids: Vec<(String, Vec<u64>)>) -> Result<serde_json::Value> {
        self.replay.save(&dir.join("replay.safetensors"))?;
        let state = ExperienceState {
            steps: self.steps,
            updates: self.updates,
            noise: self.noise.clone(),
            ids,
            replay_format: REPLAY_FORMAT,
        };
        serde_json::to_value(state).map_err(|e| Error::Io(e.to_string()))
    }

    /// Restores the buffer, noise and counters of a checkpoint; returns the networks' ids.
    pub fn restore(
        &mut self,
        dir: &Path,
        state: serde_json::Value,
    ) -> Result<Vec<(String, Vec<u64>)>> {
        let state = ExperienceState::parse(state, dir)?;
        if state.replay_format != REPLAY_FORMAT {
            return Err(Error::Io(format!(
                "{}: replay format {} (this build reads {REPLAY_FORMAT}): the checkpoint was written by an older build; its policy still evaluates, but training cannot resume from it",
                dir.display(),
                state.replay_format
            )));
        }
        self.replay = Replay::load(&dir.join("replay.safetensors"))?;
        self.noise = state.noise;
        self.steps = state.steps;
        self.updates = state.updates;
        Ok(state.ids)
    }

    /// The networks' ids in an off-policy agent's sidecar state.
    pub fn saved_ids(dir: &Path, state: serde_json::Value) -> Result<Vec<(String, Vec<u64>)>> {
        Ok(ExperienceState::parse(state, dir)?.ids)
    }
}

/// The greedy policy of a single-actor off-policy checkpoint (SAC's, DDPG's): `actor`, built in
/// the saved shape, loaded from the checkpoint's network `actor`, its outputs mapped to actions
/// by `warm_start` on `plant`'s reference law (configured by `controllers`).
pub fn checkpoint_policy<A: Actor + ModuleSnapshot>(
    actor: A,
    warm_start: &WarmStart,
    plant: &dyn Plant,
    controllers: &ControllerConfig,
    dir: &Path,
    state: serde_json::Value,
) -> Result<Box<dyn Controller>> {
    let saved = Experience::saved_ids(dir, state)?;
    let actor = load_network(actor, dir, "actor", named_ids(&saved, "actor", dir)?)?;
    Ok(Box::new(PolicyController::new(
        &actor,
        warm_start.action_map(plant, controllers)?,
        plant.spec().observation_space.dim(),
    )))
}
