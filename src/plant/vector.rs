//! A vector of independent plants stepped together, with Gymnasium's autoreset modes
//! (`gymnasium.vector.AutoresetMode`):
//!
//! * `next_step` (the default): a sub-env that ended is reset by the *next* step, which ignores
//!   its action and returns its first observation with reward 0 and both flags false;
//! * `same_step`: a sub-env that ends is reset in the same step; its final observation and info
//!   are returned beside the new first observation;
//! * `disabled`: nothing is reset automatically; stepping an ended sub-env is an error until a
//!   reset (of all, or of a masked subset) starts it again.
//!
//! Seeds: a reset with seed s seeds sub-env i with s + i; automatic resets continue the streams,
//! so a vector run is determined by its reset seed and actions.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::plant::{Plant, PlantSpec, ResetOptions, StepInfo};

/// When ended sub-envs restart.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum AutoresetMode {
    /// Reset on the step after the one that ended the episode.
    #[default]
    NextStep,
    /// Reset within the step that ended the episode.
    SameStep,
    /// Never reset automatically.
    Disabled,
}

/// One sub-env's part of a vector step.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SubStep {
    /// Observation (after an automatic reset: the new episode's first).
    pub observation: Vec<f64>,
    /// Reward (0 for a `next_step` reset step).
    pub reward: f64,
    /// The episode diverged in this step.
    pub terminated: bool,
    /// The episode reached its horizon in this step.
    pub truncated: bool,
    /// Info, with the autoreset fields.
    pub info: VectorInfo,
}

/// One sub-env's info in a vector step: its `StepInfo`, whether it was reset automatically, and
/// in `same_step` mode the episode's final observation and info.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct VectorInfo {
    /// The sub-env's info.
    #[serde(flatten)]
    pub info: StepInfo,
    /// This step was an automatic reset.
    pub autoreset: bool,
    /// `same_step`: the observation the episode ended with.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub final_observation: Option<Vec<f64>>,
    /// `same_step`: the info the episode ended with.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub final_info: Option<StepInfo>,
}

impl VectorInfo {
    /// The info of a step that did not reset.
    fn plain(info: StepInfo) -> Self {
        Self {
            info,
            autoreset: false,
            final_observation: None,
            final_info: None,
        }
    }
}

/// A vector of plants of one kind.
pub struct VectorEnv {
    plants: Vec<Box<dyn Plant>>,
    mode: AutoresetMode,
    /// Whether each sub-env's episode has ended (and, in `next_step`, awaits its reset step).
    ended: Vec<bool>,
    /// Whether each sub-env has been reset at least once.
    started: Vec<bool>,
}

impl VectorEnv {
    /// A vector of `plants` (at least one, all with the same spec).
    pub fn new(plants: Vec<Box<dyn Plant>>, mode: AutoresetMode) -> Result<Self> {
        let Some(first) = plants.first() else {
            return Err(Error::Config("num_envs must be at least 1".into()));
        };
        if plants.iter().any(|p| p.spec() != first.spec()) {
            return Err(Error::Config("all sub-envs must share one spec".into()));
        }
        let n = plants.len();
        Ok(Self {
            plants,
            mode,
            ended: vec![false; n],
            started: vec![false; n],
        })
    }

    /// Number of sub-envs.
    pub fn len(&self) -> usize {
        self.plants.len()
    }

    /// Always false: a vector env has at least one sub-env.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The sub-envs' spec.
    pub fn spec(&self) -> &PlantSpec {
        self.plants[0].spec()
    }

    /// The autoreset mode.
    pub fn mode(&self) -> AutoresetMode {
        self.mode
    }

    /// Resets the sub-envs selected by `mask` (all when `None`); seed s gives sub-env i seed s + i.
    /// Returns the (observation, info) of every selected sub-env, in order.
    pub fn reset(
        &mut self,
        seed: Option<u64>,
        options: &ResetOptions,
        mask: Option<&[bool]>,
    ) -> Result<Vec<(usize, Vec<f64>, StepInfo)>> {
        if let Some(mask) = mask
            && mask.len() != self.len()
        {
            return Err(Error::Shape {
                what: "reset_mask",
                got: mask.len(),
                want: self.len(),
            });
        }
        let selected: Vec<usize> = (0..self.len())
            .filter(|i| mask.is_none_or(|m| m[*i]))
            .collect();
        // The options are the same for every sub-env, so bad ones fail at the first selected
        // sub-env, whose reset checks them before changing anything.
        let mut out = Vec::with_capacity(selected.len());
        for i in selected {
            let reset = self.plants[i].reset(seed.map(|s| s.wrapping_add(i as u64)), options)?;
            self.ended[i] = false;
            self.started[i] = true;
            out.push((i, reset.observation, reset.info));
        }
        Ok(out)
    }

    /// Steps every sub-env with its row of `actions`. All rows are checked before any sub-env
    /// moves, so a bad request changes nothing.
    pub fn step(&mut self, actions: &[Vec<f64>]) -> Result<Vec<SubStep>> {
        if actions.len() != self.len() {
            return Err(Error::Shape {
                what: "actions (rows)",
                got: actions.len(),
                want: self.len(),
            });
        }
        for (i, row) in actions.iter().enumerate() {
            if !self.started[i] {
                return Err(Error::NeedsReset {
                    reason: "a sub-env was never reset",
                });
            }
            if self.mode == AutoresetMode::NextStep && self.ended[i] {
                continue; // ignored: this step resets the sub-env
            }
            if self.mode == AutoresetMode::Disabled && self.ended[i] {
                return Err(Error::NeedsReset {
                    reason: "a sub-env ended and autoreset is disabled; reset it",
                });
            }
            crate::plant::apply_action_bounds(self.spec(), row).map_err(|e| match e {
                Error::Shape { got, want, .. } => Error::Shape {
                    what: "action row",
                    got,
                    want,
                },
                other => other,
            })?;
        }
        let mut out = Vec::with_capacity(self.len());
        for (i, row) in actions.iter().enumerate() {
            let plant = &mut self.plants[i];
            if self.mode == AutoresetMode::NextStep && self.ended[i] {
                let reset = plant.reset(None, &ResetOptions::default())?;
                self.ended[i] = false;
                out.push(SubStep {
                    observation: reset.observation,
                    reward: 0.0,
                    terminated: false,
                    truncated: false,
                    info: VectorInfo {
                        autoreset: true,
                        ..VectorInfo::plain(reset.info)
                    },
                });
                continue;
            }
            let step = plant.step(row)?;
            let ended = step.terminated || step.truncated;
            if ended && self.mode == AutoresetMode::SameStep {
                let reset = plant.reset(None, &ResetOptions::default())?;
                out.push(SubStep {
                    observation: reset.observation,
                    reward: step.reward,
                    terminated: step.terminated,
                    truncated: step.truncated,
                    info: VectorInfo {
                        info: reset.info,
                        autoreset: true,
                        final_observation: Some(step.observation),
                        final_info: Some(step.info),
                    },
                });
                continue;
            }
            self.ended[i] = ended;
            out.push(SubStep {
                observation: step.observation,
                reward: step.reward,
                terminated: step.terminated,
                truncated: step.truncated,
                info: VectorInfo::plain(step.info),
            });
        }
        Ok(out)
    }

    /// The current info of every sub-env.
    pub fn infos(&self) -> Result<Vec<StepInfo>> {
        self.plants.iter().map(|p| p.info()).collect()
    }
}
