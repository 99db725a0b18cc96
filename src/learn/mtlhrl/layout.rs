//! The shapes the two levels work in: network inputs, replay rows, the high level's segments
//! and the low level's held outputs.

use crate::error::{Error, Result};
use crate::learn::normalize::RunningNorm;
use crate::learn::policy::ActionScale;
use crate::model::Dynamics;
use crate::plant::PlantSpec;

use super::{Hierarchy, MtlhrlConfig};

/// The high level's open segment.
pub(super) struct Segment {
    pub(super) observation: Vec<f64>,
    pub(super) output: Vec<f64>,
    /// Subgoal mode: the absolute error-space subgoal.
    pub(super) subgoal: Vec<f64>,
    pub(super) reward: f64,
    pub(super) discount: f64,
    pub(super) steps: usize,
}

impl Segment {
    /// A segment starting at `observation` (error `e`) with the high level's `output`.
    pub(super) fn open(layout: &Layout, observation: &[f64], output: Vec<f64>) -> Self {
        Self {
            observation: observation.to_vec(),
            subgoal: layout.subgoal(&output),
            output,
            reward: 0.0,
            discount: 1.0,
            steps: 0,
        }
    }
}

/// The low level's held output and the transition it accumulates.
pub(super) struct Hold {
    /// The squashed output held.
    pub(super) output: Vec<f64>,
    /// The replay row of the first held step and the output stored for it (the applied
    /// action's, clipping included).
    pub(super) first: Option<(Vec<f64>, Vec<f64>, f64)>,
    pub(super) reward: f64,
    pub(super) discount: f64,
    pub(super) steps: usize,
}

/// The shapes the two levels work in.
#[derive(Clone, Debug)]
pub(super) struct Layout {
    /// Dimension of the plant's observation.
    pub(super) plant_obs_dim: usize,
    /// Dimension of the networks' observation: the plant's, the episode's memory, and
    /// `t / horizon` with `time_input`.
    pub(super) obs_dim: usize,
    /// Dimension of the episode's memory input: the model's error (the error state's
    /// dimension, with `model_error_input`) and `action_history` actions.
    pub(super) memory_dim: usize,
    /// `1 / horizon` with `time_input`.
    pub(super) time_scale: Option<f64>,
    /// Dimension of the error state (the observation's leading components).
    pub(super) state_dim: usize,
    pub(super) action_dim: usize,
    /// Dimension of the high level's output (0 without a hierarchy).
    pub(super) high_dim: usize,
    /// Dimension of the low level's output.
    pub(super) low_dim: usize,
    pub(super) hierarchy: Hierarchy,
    pub(super) subgoal_range: f64,
    pub(super) high_period: usize,
}

impl Layout {
    pub(super) fn of(
        config: &MtlhrlConfig,
        spec: &PlantSpec,
        model: &dyn Dynamics,
    ) -> Result<Self> {
        let (obs_dim, action_dim) = (spec.observation_space.dim(), spec.action_space.dim());
        let state_dim = model.state_dim();
        let observed = model.observed_error(&vec![0.0; obs_dim]);
        if observed.is_none_or(|e| e.len() != state_dim) || model.action_dim() != action_dim {
            return Err(Error::Config(format!(
                "mtlhrl needs a plant whose observations reveal the model's error state; {} does not",
                spec.id
            )));
        }
        let memory_dim = if config.model_error_input {
            state_dim
        } else {
            0
        } + config.action_history * action_dim;
        let (high_dim, low_dim) = match config.hierarchy {
            Hierarchy::Subgoal => (state_dim, action_dim),
            Hierarchy::Split => {
                let k = config.split_high_dims;
                if k == 0 || k >= action_dim {
                    return Err(Error::Config(format!(
                        "mtlhrl.split_high_dims must be in 1..{action_dim} for {}",
                        spec.id
                    )));
                }
                (k, action_dim - k)
            }
            Hierarchy::None => (0, action_dim),
        };
        Ok(Self {
            plant_obs_dim: obs_dim,
            obs_dim: obs_dim + usize::from(config.time_input) + memory_dim,
            memory_dim,
            time_scale: config.time_input.then(|| 1.0 / spec.horizon),
            state_dim,
            action_dim,
            high_dim,
            low_dim,
            hierarchy: config.hierarchy,
            subgoal_range: config.subgoal_range,
            high_period: config.high_period,
        })
    }

    /// The networks' observation of a plant observation at `time` with the episode's
    /// `memory` ([`EpisodeMemory::inputs`]).
    pub(super) fn observation_input(
        &self,
        observation: &[f64],
        time: f64,
        memory: &[f64],
    ) -> Vec<f64> {
        let mut input = observation.to_vec();
        input.extend_from_slice(memory);
        input.extend(self.time_scale.map(|s| time * s));
        input
    }

    /// The leading columns of the networks' observation that the running norm normalizes:
    /// the plant's observation and the episode's memory.
    pub(super) fn normalized_dim(&self) -> usize {
        self.plant_obs_dim + self.memory_dim
    }

    /// The low level's network input: observation and goal input.
    pub(super) fn low_inputs(&self) -> usize {
        self.obs_dim + self.high_dim
    }

    /// A low replay row: network input, error state, time, base action.
    pub(super) fn row(&self) -> usize {
        self.low_inputs() + self.state_dim + 1 + self.action_dim
    }

    /// Columns `from..from + width` of every row of `rows`, row-major.
    pub(super) fn columns(&self, rows: &[f64], from: usize, width: usize) -> Vec<f64> {
        rows.chunks(self.row())
            .flat_map(|r| r[from..from + width].iter().copied())
            .collect()
    }

    /// The network inputs, error states, times and base actions of a batch of rows.
    pub(super) fn split_rows(&self, rows: &[f64]) -> Rows {
        let inputs = self.low_inputs();
        Rows {
            inputs: self.columns(rows, 0, inputs),
            errors: self.columns(rows, inputs, self.state_dim),
            times: self.columns(rows, inputs + self.state_dim, 1),
            bases: self.columns(rows, inputs + self.state_dim + 1, self.action_dim),
        }
    }

    /// The goal input of the low level at error `e`: `g - e` (subgoal) or the high output
    /// (split).
    pub(super) fn goal_input(&self, e: &[f64], segment: Option<&Segment>) -> Vec<f64> {
        match (self.hierarchy, segment) {
            (Hierarchy::Subgoal, Some(s)) => s.subgoal.iter().zip(e).map(|(g, e)| g - e).collect(),
            (Hierarchy::Split, Some(s)) => s.output.clone(),
            _ => Vec::new(),
        }
    }

    /// The subgoal of a high output.
    pub(super) fn subgoal(&self, output: &[f64]) -> Vec<f64> {
        match self.hierarchy {
            Hierarchy::Subgoal => output.iter().map(|h| self.subgoal_range * h).collect(),
            _ => Vec::new(),
        }
    }

    /// The whole squashed action from the levels' squashed outputs.
    pub(super) fn compose(&self, high: &[f64], low: &[f64]) -> Vec<f64> {
        match self.hierarchy {
            Hierarchy::Split => high.iter().chain(low).copied().collect(),
            _ => low.to_vec(),
        }
    }
}

/// The columns of a batch of low replay rows.
pub(super) struct Rows {
    pub(super) inputs: Vec<f64>,
    pub(super) errors: Vec<f64>,
    pub(super) times: Vec<f64>,
    pub(super) bases: Vec<f64>,
}

/// What the networks remember of the episode (`model_error_input`, `action_history`): the
/// model's error `r = (e' - e) / dt - f(t, e, u)` of each step, low-pass filtered
/// (`d <- d + a (r - d)`, `a = dt / (tau + dt)`), and the last actions, each component over its
/// bound's half-width, oldest first; all 0 at the episode's start.
#[derive(Clone, Debug)]
pub(super) struct EpisodeMemory {
    /// The filter's gain a (none without `model_error_input`).
    gain: Option<f64>,
    /// The control period, s.
    dt: f64,
    /// The model's error estimate, then the action history.
    inputs: Vec<f64>,
    /// Where the action history starts in `inputs`.
    history_from: usize,
    /// The action box the history is scaled by.
    scale: ActionScale,
}

impl EpisodeMemory {
    pub(super) fn new(config: &MtlhrlConfig, layout: &Layout, spec: &PlantSpec) -> Result<Self> {
        let tau = config.model_error_time_constant;
        let dt = spec.dt;
        Ok(Self {
            gain: config.model_error_input.then(|| dt / (tau + dt)),
            dt,
            inputs: vec![0.0; layout.memory_dim],
            history_from: layout.memory_dim - config.action_history * layout.action_dim,
            scale: ActionScale::of(&spec.action_space)?,
        })
    }

    /// The networks' inputs now (empty with neither key).
    pub(super) fn inputs(&self) -> &[f64] {
        &self.inputs
    }

    /// Starts an episode: everything at 0.
    pub(super) fn reset(&mut self) {
        self.inputs.fill(0.0);
    }

    /// Takes in the step from error `e` at `time` under action `u` to `next_e`, a control
    /// period later.
    pub(super) fn update(
        &mut self,
        model: &dyn Dynamics,
        time: f64,
        (e, u, next_e): (&[f64], &[f64], &[f64]),
    ) -> Result<()> {
        let dt = self.dt;
        if let Some(gain) = self.gain {
            let drift = model.drift(time, e, u)?;
            for (i, d) in self.inputs[..self.history_from].iter_mut().enumerate() {
                let residual = (next_e[i] - e[i]) / dt - drift[i];
                *d += gain * (residual - *d);
            }
        }
        let history = &mut self.inputs[self.history_from..];
        if !history.is_empty() {
            let m = u.len();
            history.rotate_left(m);
            let newest = history.len() - m;
            for (i, slot) in history[newest..].iter_mut().enumerate() {
                *slot = (u[i] - self.scale.center[i]) / self.scale.half_width[i];
            }
        }
        Ok(())
    }
}

/// A new high output is due: no segment open, or it has run T_h steps.
pub(super) fn segment_due(segment: Option<&Segment>, period: usize) -> bool {
    segment.is_none_or(|s| s.steps >= period)
}

/// The error state an observation reveals (checked by [`Layout::of`] for the plant).
pub(super) fn observed_error(model: &dyn Dynamics, observation: &[f64]) -> Result<Vec<f64>> {
    model
        .observed_error(observation)
        .ok_or_else(|| Error::Config("the observation does not reveal the error state".into()))
}

/// `rows` (each `width` wide, observations first) with the observations normalized by `norm`.
pub(super) fn normalized(norm: Option<&RunningNorm>, rows: Vec<f64>, width: usize) -> Vec<f64> {
    match norm {
        Some(norm) => norm.normalize_leading(rows, width),
        None => rows,
    }
}

pub(super) fn repeat(row: &[f64], n: usize) -> Vec<f64> {
    row.iter().copied().cycle().take(row.len() * n).collect()
}
