//! Plants: the controlled stochastic systems, all behind one contract with Gymnasium semantics.
//!
//! `reset(seed, options) -> (observation, info)` and
//! `step(action) -> (observation, reward, terminated, truncated, info)`, where `terminated` means
//! the state diverged and `truncated` that the horizon was reached. Errors, rewards and metrics are
//! computed on the true state; the observation is what a controller may see. No NaN or infinity
//! ever leaves a plant: a step that would produce one ends the episode as diverged instead.

pub mod arm;
pub mod episode;
pub mod hyperchaos;
pub mod noise;
pub mod pendulum;
pub mod sde;
pub mod vector;

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::model::Dynamics;

/// A box-shaped space of `f64` vectors, as Gymnasium's `Box`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct BoxSpace {
    /// Tensor shape (a single dimension for every plant here).
    pub shape: Vec<usize>,
    /// Lower bound per component; `null` in JSON stands for minus infinity.
    #[serde(
        serialize_with = "json_safe_bounds::serialize",
        deserialize_with = "json_safe_bounds::low"
    )]
    #[schema(value_type = Vec<Option<f64>>)]
    pub low: Vec<f64>,
    /// Upper bound per component; `null` in JSON stands for plus infinity.
    #[serde(
        serialize_with = "json_safe_bounds::serialize",
        deserialize_with = "json_safe_bounds::high"
    )]
    #[schema(value_type = Vec<Option<f64>>)]
    pub high: Vec<f64>,
    /// Element type, always `"float64"`.
    pub dtype: String,
}

impl BoxSpace {
    /// A space of `n` components, each in `[low, high]`.
    pub fn uniform(n: usize, low: f64, high: f64) -> Self {
        Self {
            shape: vec![n],
            low: vec![low; n],
            high: vec![high; n],
            dtype: "float64".into(),
        }
    }

    /// Number of components.
    pub fn dim(&self) -> usize {
        self.low.len()
    }
}

/// JSON has no infinities: unbounded components are written as `null`, and a `null` is read
/// back as the infinity its field stands for.
mod json_safe_bounds {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(values: &[f64], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(values.iter().map(|v| v.is_finite().then_some(*v)))
    }

    fn read<'de, D: Deserializer<'de>>(d: D, infinity: f64) -> Result<Vec<f64>, D::Error> {
        let raw: Vec<Option<f64>> = Vec::deserialize(d)?;
        Ok(raw.into_iter().map(|v| v.unwrap_or(infinity)).collect())
    }

    pub fn low<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
        read(d, f64::NEG_INFINITY)
    }

    pub fn high<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
        read(d, f64::INFINITY)
    }
}

/// What a plant does with an action component outside the action space.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ActionBounds {
    /// Clip to the bounds and report the applied action (the default).
    #[default]
    Clip,
    /// Refuse the step with [`Error::ActionOutOfBounds`].
    Reject,
}

/// One noise source of a plant, as published in its spec.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct NoiseSource {
    /// Name of the source, also naming its RNG stream.
    pub name: String,
    /// How it enters the plant.
    pub description: String,
    /// Its scale (a standard deviation, per the description).
    pub scale: f64,
}

/// Everything a client needs to know about a plant before using it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct PlantSpec {
    /// Plant id, as used on the command line and in the API.
    pub id: String,
    /// One line on what the plant is.
    pub description: String,
    /// The observation space.
    pub observation_space: BoxSpace,
    /// The action space.
    pub action_space: BoxSpace,
    /// Dimension of the true state reported in `info.state`.
    pub state_dim: usize,
    /// Control period in seconds.
    pub dt: f64,
    /// Integrator substeps per control period.
    pub substeps: usize,
    /// Episode length in seconds.
    pub horizon: f64,
    /// Episode length in control steps (`horizon / dt`, rounded).
    pub max_steps: usize,
    /// What happens to out-of-bounds actions.
    pub action_bounds: ActionBounds,
    /// The noise sources, each with its own RNG stream.
    pub noise: Vec<NoiseSource>,
}

/// Options of a reset, beyond the seed.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ResetOptions {
    /// Start from this true state instead of the configured initial state.
    #[serde(default)]
    pub initial_state: Option<Vec<f64>>,
}

/// What a plant reports with every observation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct StepInfo {
    /// Simulated time in seconds.
    pub time: f64,
    /// Control steps taken in this episode.
    pub step: usize,
    /// The true state.
    pub state: Vec<f64>,
    /// The reference (target) at this time, in the coordinates of `state` it is compared with.
    pub reference: Vec<f64>,
    /// The true tracking error `reference - state` (on the tracked components).
    pub error: Vec<f64>,
    /// The noise-free action actually applied in the last step (after clipping); `None` after reset.
    pub applied_action: Option<Vec<f64>>,
    /// Whether the last action was clipped to the action space.
    pub action_clipped: bool,
    /// Whether the external disturbance is active at this time.
    pub disturbance_active: bool,
    /// Whether the state diverged (non-finite or beyond the configured bound).
    pub diverged: bool,
    /// The seed the noise streams of this episode were drawn from; `None` when a reset without
    /// a seed continued the previous streams.
    pub episode_seed: Option<u64>,
}

/// The result of [`Plant::reset`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct Reset {
    /// The first observation.
    pub observation: Vec<f64>,
    /// The info at time zero.
    pub info: StepInfo,
}

/// The result of [`Plant::step`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct Step {
    /// The observation after the step.
    pub observation: Vec<f64>,
    /// The reward of the transition, on the true state.
    pub reward: f64,
    /// The state diverged: the episode is over and must be reset.
    pub terminated: bool,
    /// The horizon was reached: the episode is over and must be reset.
    pub truncated: bool,
    /// The info after the step.
    pub info: StepInfo,
}

/// A controlled stochastic system with Gymnasium semantics.
///
/// Implementations must be deterministic: the same seed and the same actions give a bit-identical
/// trajectory. A step that fails leaves the plant exactly as it was.
pub trait Plant: Send {
    /// The plant's spec (spaces, timing, noise).
    fn spec(&self) -> &PlantSpec;

    /// Starts an episode. `Some(seed)` reseeds every noise stream; `None` continues the
    /// streams of the previous episode (or seeds them from OS entropy the first time).
    fn reset(&mut self, seed: Option<u64>, options: &ResetOptions) -> Result<Reset>;

    /// Applies `action` for one control period.
    fn step(&mut self, action: &[f64]) -> Result<Step>;

    /// The current info (true state, reference, error, time); an error before the first reset.
    fn info(&self) -> Result<StepInfo>;

    /// The plant's analytic model, in the error coordinates the controllers and the Lyapunov
    /// function work in.
    fn dynamics(&self) -> Arc<dyn Dynamics>;
}

/// Checks an action against a spec: shape, finiteness, and bounds (clipping or rejecting).
/// Returns the applied action and whether it was clipped.
pub fn apply_action_bounds(spec: &PlantSpec, action: &[f64]) -> Result<(Vec<f64>, bool)> {
    let space = &spec.action_space;
    crate::error::check_vector("action", action, space.dim())?;
    let mut applied = action.to_vec();
    let mut clipped = false;
    for (index, u) in applied.iter_mut().enumerate() {
        let (low, high) = (space.low[index], space.high[index]);
        if *u < low || *u > high {
            if spec.action_bounds == ActionBounds::Reject {
                return Err(Error::ActionOutOfBounds {
                    index,
                    value: *u,
                    low,
                    high,
                });
            }
            *u = u.clamp(low, high);
            clipped = true;
        }
    }
    Ok((applied, clipped))
}

/// The reward of both plants (DESIGN §5): `-(|e|^2 + rho |u / u_max|^2) dt`, with `e` the true
/// tracking error, `u` the applied action and `u_max` the action space's upper bounds.
pub fn tracking_reward(
    error: &[f64],
    action: &[f64],
    action_high: &[f64],
    action_cost: f64,
    dt: f64,
) -> f64 {
    let error_sq: f64 = error.iter().map(|e| e * e).sum();
    let action_sq: f64 = action
        .iter()
        .zip(action_high)
        .map(|(u, m)| (u / m).powi(2))
        .sum();
    -(error_sq + action_cost * action_sq) * dt
}

/// The plants this build knows, with one line on each.
pub const PLANTS: &[(&str, &str)] = &[
    (hyperchaos::ID, hyperchaos::DESCRIPTION),
    (arm::ID, arm::DESCRIPTION),
    (pendulum::ID, pendulum::DESCRIPTION),
];

/// Builds a plant by id from its config table (the `[plant]` section of a config file;
/// missing keys take their defaults, unknown keys are an error).
pub fn build_plant(id: &str, config: &toml::Table) -> Result<Box<dyn Plant>> {
    match id {
        hyperchaos::ID => Ok(Box::new(hyperchaos::Hyperchaos8d::new(
            crate::config::from_table(config)?,
        )?)),
        arm::ID => Ok(Box::new(arm::Arm5dof::new(crate::config::from_table(
            config,
        )?)?)),
        pendulum::ID => Ok(Box::new(pendulum::Pendulum::new(
            crate::config::from_table(config)?,
        )?)),
        other => Err(Error::UnknownPlant(other.to_string())),
    }
}

/// Builds only a plant's analytic model (no simulation), for model queries.
pub fn build_model(id: &str, config: &toml::Table) -> Result<Arc<dyn Dynamics>> {
    match id {
        hyperchaos::ID => {
            let config: hyperchaos::Hyperchaos8dConfig = crate::config::from_table(config)?;
            config.validate()?;
            Ok(Arc::new(hyperchaos::Hyperchaos8dModel::new(&config)))
        }
        arm::ID => Ok(Arc::new(arm::ArmModel::new(&crate::config::from_table(
            config,
        )?)?)),
        pendulum::ID => {
            let config: pendulum::PendulumConfig = crate::config::from_table(config)?;
            config.validate()?;
            Ok(Arc::new(pendulum::PendulumModel))
        }
        other => Err(Error::UnknownPlant(other.to_string())),
    }
}

/// The effective `[plant]` section: `config` with every default filled in (validated).
pub fn effective_config(id: &str, config: &toml::Table) -> Result<toml::Table> {
    match id {
        hyperchaos::ID => {
            let typed: hyperchaos::Hyperchaos8dConfig = crate::config::from_table(config)?;
            typed.validate()?;
            crate::config::to_table(&typed)
        }
        arm::ID => {
            let typed: arm::Arm5dofConfig = crate::config::from_table(config)?;
            typed.description()?;
            typed.validate()?;
            crate::config::to_table(&typed)
        }
        pendulum::ID => {
            let typed: pendulum::PendulumConfig = crate::config::from_table(config)?;
            typed.validate()?;
            crate::config::to_table(&typed)
        }
        other => Err(Error::UnknownPlant(other.to_string())),
    }
}

/// The default config file of a plant, with every parameter documented.
pub fn default_config_text(id: &str) -> Result<&'static str> {
    match id {
        hyperchaos::ID => Ok(include_str!("../../configs/hyperchaos8d.toml")),
        arm::ID => Ok(include_str!("../../configs/arm5dof.toml")),
        pendulum::ID => Ok(include_str!("../../configs/pendulum.toml")),
        other => Err(Error::UnknownPlant(other.to_string())),
    }
}
