//! What the training loop sees of an algorithm: act, observe (and learn when the algorithm
//! says), save, and hand out its greedy policy as a [`Controller`] for evaluation. The pieces
//! the agents share below this interface are in `off_policy.rs`.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::control::{Controller, ControllerConfig};
use crate::error::Result;

pub use crate::learn::off_policy::Transition;

/// Figures of the updates an `observe` call made (averaged when it made several).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct UpdateStats {
    /// Updates made in this call.
    pub updates: u64,
    /// The critic (or value) loss.
    pub critic_loss: f64,
    /// The actor (policy) loss.
    pub actor_loss: f64,
    /// Algorithm-specific extra figure (SAC: the temperature; PPO: the approximate KL).
    pub extra: f64,
}

/// The stability figures of an evaluation (DESIGN §6), for agents with a Lyapunov function.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StabilityDiagnostics {
    /// Fraction of sampled visited states with LV + decay_rate V <= bound at the greedy action.
    pub satisfied: f64,
    /// The Lagrange multiplier lambda.
    pub multiplier: f64,
    /// Mean V over the sampled states.
    pub mean_value: f64,
}

/// A policy restored from a checkpoint, with its Lyapunov function where it has one.
pub type RestoredPolicy = (
    Box<dyn Controller>,
    Option<crate::learn::lyapunov::NeuralLyapunov>,
);

/// One training algorithm: what `--algo` names, what it is, the config section it reads, and
/// how that section becomes its typed config (which builds and restores its agents). Each
/// algorithm's file defines its own (`sac::SAC`, ...); `algorithms::ALGORITHMS` lists them.
pub struct AlgoEntry {
    /// Its name on the command line, in the API, in checkpoints and in reports.
    pub name: &'static str,
    /// What it is, in one line (`mtlhrl train --help`).
    pub description: &'static str,
    /// Its config section (the MTLHRL variants share `[mtlhrl]`).
    pub section: &'static str,
    /// The JSON Schema of its section: its keys and their types ([`crate::config::schema`]).
    pub config_schema: fn() -> serde_json::Value,
    /// The typed config of its section (missing keys take their defaults; a variant's switches
    /// applied), validated.
    pub config: fn(&toml::Table) -> Result<Box<dyn AlgoConfig>>,
}

/// An algorithm: a handle on its entry, copied, compared and written by its name.
#[derive(Clone, Copy)]
pub struct Algo(pub &'static AlgoEntry);

impl Algo {
    /// Its name on the command line and in reports.
    pub fn name(self) -> &'static str {
        self.0.name
    }

    /// Its config section (the MTLHRL variants share `[mtlhrl]`).
    pub fn section(self) -> &'static str {
        self.0.section
    }

    /// The JSON Schema of its section's keys and their types.
    pub fn config_schema(self) -> serde_json::Value {
        (self.0.config_schema)()
    }

    /// Its typed config from its section `table`, validated.
    pub fn config(self, table: &toml::Table) -> Result<Box<dyn AlgoConfig>> {
        (self.0.config)(table)
    }
}

impl PartialEq for Algo {
    fn eq(&self, other: &Self) -> bool {
        self.name() == other.name()
    }
}

impl Eq for Algo {}

impl std::fmt::Debug for Algo {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl Serialize for Algo {
    fn serialize<S: serde::Serializer>(
        &self,
        serializer: S,
    ) -> std::result::Result<S::Ok, S::Error> {
        serializer.serialize_str(self.name())
    }
}

/// A config section as algorithm config `T`, validated: an [`AlgoEntry`]'s `config` for an
/// algorithm that reads its section as it is.
pub fn typed_config<T: AlgoConfig + Default + Serialize + serde::de::DeserializeOwned + 'static>(
    table: &toml::Table,
) -> Result<Box<dyn AlgoConfig>> {
    let config: T = crate::config::from_section(table)?;
    config.validate()?;
    Ok(Box::new(config))
}

/// An algorithm's typed config section and what the training loop builds from it: a fresh
/// agent, an agent continued from a checkpoint, or the greedy policy alone. Each algorithm's
/// file implements it for its config.
pub trait AlgoConfig: std::fmt::Debug + Send + Sync {
    /// Checks every field.
    fn validate(&self) -> Result<()>;
    /// The section, every key present (the effective config).
    fn table(&self) -> Result<toml::Table>;
    /// A fresh agent for `plant`, seeded with `seed`; `controllers` configures the reference
    /// law a warm-started policy builds on.
    fn agent(
        &self,
        plant: &dyn crate::plant::Plant,
        controllers: &ControllerConfig,
        seed: u64,
    ) -> Result<Box<dyn Agent>>;
    /// The agent saved in checkpoint `dir`, whose sidecar holds `state`.
    fn load_agent(
        &self,
        plant: &dyn crate::plant::Plant,
        controllers: &ControllerConfig,
        dir: &Path,
        state: serde_json::Value,
    ) -> Result<Box<dyn Agent>>;
    /// The greedy policy saved in checkpoint `dir`.
    fn policy(
        &self,
        plant: &dyn crate::plant::Plant,
        controllers: &ControllerConfig,
        dir: &Path,
        state: serde_json::Value,
    ) -> Result<RestoredPolicy>;
    /// The Lyapunov constraint it trains under, for the algorithms that have one.
    fn constraint(&self) -> Option<crate::learn::lyapunov::LyapunovConstraint> {
        None
    }
    /// The update periods of work it does only every few updates (MTLHRL's high level, its
    /// constraint): a benchmark's block of updates is a multiple of each.
    fn update_periods(&self) -> Vec<u64> {
        Vec::new()
    }
    /// A boxed copy.
    fn clone_box(&self) -> Box<dyn AlgoConfig>;
}

/// `AlgoConfig` for an algorithm without a Lyapunov function (SAC, DDPG, PPO):
/// `$agent::{new, load, load_policy}` take `($config, &dyn Plant, &ControllerConfig, ...)`.
macro_rules! spec_only_algo_config {
    ($config:ty, $agent:ident) => {
        impl $crate::learn::agent::AlgoConfig for $config {
            fn validate(&self) -> $crate::error::Result<()> {
                <$config>::validate(self)
            }

            fn table(&self) -> $crate::error::Result<toml::Table> {
                $crate::config::to_table(self)
            }

            fn agent(
                &self,
                plant: &dyn $crate::plant::Plant,
                controllers: &$crate::control::ControllerConfig,
                seed: u64,
            ) -> $crate::error::Result<Box<dyn $crate::learn::agent::Agent>> {
                Ok(Box::new($agent::new(
                    self.clone(),
                    plant,
                    controllers,
                    seed,
                )?))
            }

            fn load_agent(
                &self,
                plant: &dyn $crate::plant::Plant,
                controllers: &$crate::control::ControllerConfig,
                dir: &std::path::Path,
                state: serde_json::Value,
            ) -> $crate::error::Result<Box<dyn $crate::learn::agent::Agent>> {
                Ok(Box::new($agent::load(
                    self.clone(),
                    plant,
                    controllers,
                    dir,
                    state,
                )?))
            }

            fn policy(
                &self,
                plant: &dyn $crate::plant::Plant,
                controllers: &$crate::control::ControllerConfig,
                dir: &std::path::Path,
                state: serde_json::Value,
            ) -> $crate::error::Result<$crate::learn::agent::RestoredPolicy> {
                let policy = $agent::load_policy(self.clone(), plant, controllers, dir, state)?;
                Ok((policy, None))
            }

            fn clone_box(&self) -> Box<dyn $crate::learn::agent::AlgoConfig> {
                Box::new(self.clone())
            }
        }
    };
}

pub(crate) use spec_only_algo_config;

impl Clone for Box<dyn AlgoConfig> {
    fn clone(&self) -> Self {
        self.clone_box()
    }
}

/// A learning algorithm, driven by the training loop one environment step at a time.
pub trait Agent {
    /// The action for `observation` at simulated time `time`: with the algorithm's
    /// exploration when `explore`.
    fn act(&mut self, observation: &[f64], time: f64, explore: bool) -> Result<Vec<f64>>;

    /// Records a transition and learns when the algorithm's schedule says; `progress` in [0, 1]
    /// is the fraction of the training budget spent.
    fn observe(
        &mut self,
        transition: &Transition<'_>,
        progress: f64,
    ) -> Result<Option<UpdateStats>>;

    /// Writes the networks and optimizer states into `dir` and returns the rest of the agent's
    /// state (counters, generators, buffer) for the sidecar.
    fn save(&self, dir: &Path) -> Result<serde_json::Value>;

    /// The greedy policy, on the non-autodiff device, for evaluation.
    fn policy(&self) -> Result<Box<dyn Controller>>;

    /// Gradient updates made so far.
    fn updates(&self) -> u64;

    /// Stability figures at an evaluation; `None` for agents without a Lyapunov function.
    fn diagnostics(&mut self) -> Result<Option<StabilityDiagnostics>> {
        Ok(None)
    }
}

/// One step of training: `agent` acts on `observation` at `time` with its exploration, `plant`
/// applies the action, and the agent observes the transition with the action as the plant
/// applied it; with `cut` the step ends the episode as truncated, as the plant's horizon would
/// (a shorter training episode). Returns the plant's step and the updates the agent made.
pub fn explore_step(
    agent: &mut dyn Agent,
    plant: &mut dyn crate::plant::Plant,
    observation: &[f64],
    time: f64,
    progress: f64,
    cut: bool,
) -> Result<(crate::plant::Step, Option<UpdateStats>)> {
    let action = agent.act(observation, time, true)?;
    let mut step = plant.step(&action)?;
    step.truncated |= cut && !step.terminated;
    let applied = step.info.applied_action.clone().unwrap_or(action);
    let stats = agent.observe(
        &Transition::of(observation, time, &applied, &step),
        progress,
    )?;
    Ok((step, stats))
}
