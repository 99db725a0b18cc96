//! Episode bookkeeping shared by the plants: where an episode stands (never reset, running,
//! terminated, truncated), its step counter, and the seed its noise streams came from.

use crate::error::{Error, Result};
use crate::plant::noise::entropy_seed;

/// Where an episode stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Phase {
    NeverReset,
    Running,
    Terminated,
    Truncated,
}

/// The state of a plant's current episode.
#[derive(Clone, Debug)]
pub struct Episode {
    phase: Phase,
    /// Control steps taken.
    pub step: usize,
    /// The seed the streams were drawn from; `None` when a reset continued them.
    pub seed: Option<u64>,
}

impl Default for Episode {
    fn default() -> Self {
        Self {
            phase: Phase::NeverReset,
            step: 0,
            seed: None,
        }
    }
}

impl Episode {
    /// Starts an episode. Returns the seed to reseed the noise streams with: the given one, or
    /// one from OS entropy at the very first reset; `None` to continue the streams.
    pub fn begin(&mut self, seed: Option<u64>) -> Option<u64> {
        let reseed = match (seed, self.phase) {
            (Some(seed), _) => Some(seed),
            (None, Phase::NeverReset) => Some(entropy_seed()),
            (None, _) => None,
        };
        *self = Self {
            phase: Phase::Running,
            step: 0,
            seed: reseed,
        };
        reseed
    }

    /// An error unless the episode can take a step.
    pub fn check_running(&self) -> Result<()> {
        match self.phase {
            Phase::Running => Ok(()),
            Phase::NeverReset => Err(Error::NeedsReset {
                reason: "the plant was never reset",
            }),
            Phase::Terminated => Err(Error::NeedsReset {
                reason: "the episode terminated (diverged)",
            }),
            Phase::Truncated => Err(Error::NeedsReset {
                reason: "the episode reached its horizon",
            }),
        }
    }

    /// An error if the plant was never reset (so it has no state to report).
    pub fn check_started(&self) -> Result<()> {
        match self.phase {
            Phase::NeverReset => Err(Error::NeedsReset {
                reason: "the plant was never reset",
            }),
            _ => Ok(()),
        }
    }

    /// Counts a step and returns `(terminated, truncated)`: terminated if it `diverged`,
    /// truncated at `max_steps`.
    pub fn end_step(&mut self, diverged: bool, max_steps: usize) -> (bool, bool) {
        self.step += 1;
        let truncated = self.step >= max_steps;
        self.phase = if diverged {
            Phase::Terminated
        } else if truncated {
            Phase::Truncated
        } else {
            Phase::Running
        };
        (diverged, truncated)
    }
}
