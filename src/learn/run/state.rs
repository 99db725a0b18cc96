//! What a checkpoint's sidecar holds besides the agent's networks: the run's algorithm,
//! plant, effective config and counters.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::learn::agent::Algo;

/// The sidecar of a checkpoint.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CheckpointState {
    /// The algorithm.
    pub algo: Algo,
    /// Plant id.
    pub plant: String,
    /// The effective config (TOML text).
    pub config: String,
    /// Where the run stands.
    pub progress: ProgressState,
    /// The agent's own state.
    pub agent: serde_json::Value,
    /// The matmul kernels ([`crate::learn::matmul_kernel`]) of the machines that trained the
    /// run, in the order they joined it (empty where the checkpoint predates the record).
    #[serde(default)]
    pub kernels: Vec<String>,
}

impl CheckpointState {
    /// Whether this checkpoint is a run of `algo` on `plant`; an error that says what it is
    /// when not.
    pub fn matches(&self, algo: Algo, plant: &str) -> Result<()> {
        if self.algo == algo && self.plant == plant {
            return Ok(());
        }
        Err(Error::Config(format!(
            "the checkpoint is {} on {}, not {} on {plant}",
            self.algo.name(),
            self.plant,
            algo.name()
        )))
    }
}

/// Counters of a run.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ProgressState {
    /// Environment steps taken.
    pub env_steps: u64,
    /// Training episodes finished.
    pub episodes: u64,
    /// Seconds spent training, over all sessions of the run.
    pub wall_seconds: f64,
    /// The next evaluation's env step.
    pub next_eval: u64,
    /// The next checkpoint's env step.
    pub next_checkpoint: u64,
    /// Returns of the anchors of normalized returns on the evaluation seeds: (random, reference).
    pub anchors: Option<(f64, f64)>,
    /// With `train.keep_best`, the best in-training evaluation so far: (env steps, its score:
    /// the mean return, or minus the mean IAE or ISE).
    #[serde(default)]
    pub best: Option<(u64, f64)>,
}
