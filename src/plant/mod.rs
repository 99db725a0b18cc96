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
pub mod randomization;
pub mod scenario;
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
    /// The config keys in which the plant differs from its model (parameter error, fixed or
    /// drawn at every reset): what the model, and every law built on it, does not know.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub unmodelled: Vec<String>,
}

/// Options of a reset, beyond the seed.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ResetOptions {
    /// Start from this true state instead of the configured initial state.
    #[serde(default)]
    pub initial_state: Option<Vec<f64>>,
    /// A randomized plant draws this episode's parameters from this seed's stream instead of
    /// the episode seed's (the same draw at every such reset: an evaluation's fixed draws); a
    /// plant without parameter error ignores it.
    #[serde(default)]
    pub parameter_seed: Option<u64>,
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
    /// The clearance of a plant that reports its contacts (arm5dof's `contacts = "report"`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contacts: Option<ContactReport>,
    /// A randomized plant's true parameters in this episode, drawn at its reset, by name (the
    /// model keeps the nominal ones; the spec's `unmodelled` names the config keys).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub parameters: Option<std::collections::BTreeMap<String, Vec<f64>>>,
}

/// The contacts a plant reports with every observation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct ContactReport {
    /// The smallest signed distance between shapes that may touch, m: the gap, or minus the
    /// deepest penetration when some overlap (0: touching).
    pub clearance: f64,
    /// The closest pair: two links, or a link and `ground`.
    pub between: [String; 2],
    /// Steps of this episode that ended with some pair in contact (clearance <= 0).
    pub steps_in_contact: usize,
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

    /// The model of this episode's true plant, its drawn parameters included (the plant's own
    /// [`Plant::dynamics`] where nothing is randomized): what an oracle law acts on.
    fn true_dynamics(&self) -> Arc<dyn Dynamics> {
        self.dynamics()
    }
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

/// How the reward charges the tracking error.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ErrorCost {
    /// `|e|_2^2` (DESIGN §5): the reward's return is minus the ISE.
    #[default]
    Squared,
    /// `|e|_1`: the return is minus the IAE, which weighs the small steady errors a squared
    /// cost all but ignores.
    Absolute,
}

/// The reward of both plants (DESIGN §5): `-(c(e) + rho |u / u_max|^2) dt`, with `e` the true
/// tracking error, `c` the [`ErrorCost`], `u` the applied action and `u_max` the action space's
/// upper bounds.
pub fn tracking_reward(
    error: &[f64],
    error_cost: ErrorCost,
    action: &[f64],
    action_high: &[f64],
    action_cost: f64,
    dt: f64,
) -> f64 {
    let error_sq: f64 = match error_cost {
        ErrorCost::Squared => error.iter().map(|e| e * e).sum(),
        ErrorCost::Absolute => error.iter().map(|e| e.abs()).sum(),
    };
    let action_sq: f64 = action
        .iter()
        .zip(action_high)
        .map(|(u, m)| (u / m).powi(2))
        .sum();
    -(error_sq + action_cost * action_sq) * dt
}

/// Checks the timing keys both integrated plants' configs have (`dt`, `substeps`, `horizon`),
/// with the same messages: a positive control period, at least one substep, and a horizon of
/// at least one period.
pub fn check_timing(dt: f64, substeps: usize, horizon: f64) -> Result<()> {
    let bad = |field: &str, why: &str| Err(Error::Config(format!("{field}: {why}")));
    if !(dt.is_finite() && dt > 0.0) {
        return bad("dt", "must be a positive number of seconds");
    }
    if substeps == 0 {
        return bad("substeps", "must be at least 1");
    }
    if !(horizon.is_finite() && horizon >= dt) {
        return bad("horizon", "must be at least one control period");
    }
    Ok(())
}

/// Files a file names, as written and where they resolve.
pub type NamedFiles = Vec<(String, std::path::PathBuf)>;

/// One plant this build knows: what listing, configuring, building and serving it needs. A new
/// plant is one entry here plus its own module.
pub struct PlantEntry {
    /// Plant id, as used on the command line and in the API.
    pub id: &'static str,
    /// One line on what the plant is.
    pub description: &'static str,
    /// The plant's config file (`configs/ID.toml`), every parameter documented.
    pub default_config: &'static str,
    /// The plant's training defaults (`configs/training/ID.toml`: `[plant]`, `[controller]`
    /// and `[train]` keys and algorithm sections that new training runs take on top of the
    /// config file, as RL Zoo's per-environment hyperparameters), where it has them.
    pub training_defaults: Option<&'static str>,
    /// The built-in robot description (URDF) the plant is simulated from, where it has one.
    pub urdf: Option<&'static str>,
    /// `[plant]` keys whose values name files on this machine (the service never opens such a
    /// path as a client spells it).
    pub path_keys: &'static [&'static str],
    /// The files that the file given by a path key (the key, the path) names in turn (a URDF's
    /// meshes), as written and where they resolve: a server serves a file only if these lie
    /// beside it.
    pub named_files: fn(&str, &std::path::Path) -> Result<NamedFiles>,
    /// The `[plant]` keys that set the episode's length, as error messages name them.
    pub episode_keys: &'static str,
    /// Nominal single-core cost of one integrator substep of one env, nanoseconds (measured with
    /// `mtlhrl bench plant`, rounded up): what the service's per-request work budget counts.
    pub substep_ns: f64,
    /// Nominal cost of one point of a model query (drift, diffusion and Jacobians), nanoseconds.
    pub model_point_ns: f64,
    /// The factor on `substep_ns` for a plant of this many inputs (1 but for the arms, whose
    /// cost grows with the joints); a model point costs its square (Jacobians by differences).
    pub cost_scale: fn(usize) -> f64,
    /// Builds the plant from its `[plant]` table (missing keys take their defaults, unknown
    /// keys are an error).
    pub build: fn(&toml::Table) -> Result<Box<dyn Plant>>,
    /// Builds only the analytic model (no simulation), for model queries.
    pub model: fn(&toml::Table) -> Result<Arc<dyn Dynamics>>,
    /// The effective `[plant]` section: every default filled in, validated.
    pub effective_config: fn(&toml::Table) -> Result<toml::Table>,
    /// The JSON Schema of the `[plant]` table: its keys and their types ([`crate::config::schema`]).
    pub config_schema: fn() -> serde_json::Value,
}

impl PlantEntry {
    /// Nominal single-core cost of one control step (every substep) of one env of `spec`,
    /// nanoseconds: what the service's work budgets count.
    pub fn step_ns(&self, spec: &PlantSpec) -> f64 {
        spec.substeps as f64 * self.substep_ns * (self.cost_scale)(spec.action_space.dim())
    }
}

/// The plants this build knows.
pub const PLANTS: &[PlantEntry] = &[
    hyperchaos::ENTRY,
    arm::ENTRY,
    arm::GENERIC_ENTRY,
    pendulum::ENTRY,
];

/// The registry entry of plant `id`.
pub fn entry(id: &str) -> Result<&'static PlantEntry> {
    PLANTS
        .iter()
        .find(|p| p.id == id)
        .ok_or_else(|| Error::UnknownPlant(id.to_string()))
}

/// Builds a plant by id from its config table (the `[plant]` section of a config file;
/// missing keys take their defaults, unknown keys are an error).
pub fn build_plant(id: &str, config: &toml::Table) -> Result<Box<dyn Plant>> {
    (entry(id)?.build)(config)
}

/// Builds only a plant's analytic model (no simulation), for model queries.
pub fn build_model(id: &str, config: &toml::Table) -> Result<Arc<dyn Dynamics>> {
    (entry(id)?.model)(config)
}

/// The effective `[plant]` section: `config` with every default filled in (validated).
pub fn effective_config(id: &str, config: &toml::Table) -> Result<toml::Table> {
    (entry(id)?.effective_config)(config)
}

/// The specs of every plant at its default config.
pub fn default_specs() -> Result<Vec<PlantSpec>> {
    PLANTS
        .iter()
        .map(|p| (p.build)(&toml::Table::new()).map(|plant| plant.spec().clone()))
        .collect()
}

/// Reads a run config: the file at `path`, else the plant's built-in config file.
pub fn load_config(id: &str, path: Option<&std::path::Path>) -> Result<toml::Table> {
    let entry = entry(id)?;
    crate::config::load(path, &format!("built-in {id} config"), entry.default_config)
}

/// Plant `id`'s training defaults as a table (empty where it has none).
pub fn training_defaults(id: &str) -> Result<toml::Table> {
    match entry(id)?.training_defaults {
        Some(text) => text.parse().map_err(|e: toml::de::Error| {
            crate::error::Error::Config(format!("built-in {id} training defaults: {e}"))
        }),
        None => Ok(toml::Table::new()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{from_table, section, to_table};
    use serde::de::DeserializeOwned;

    fn check_file<T: DeserializeOwned + Serialize + Default + PartialEq + std::fmt::Debug>(
        plant: &str,
        defaults: T,
    ) {
        let table = load_config(plant, None).unwrap();
        let from_file: T = from_table(&section(&table, "plant").unwrap()).unwrap();
        assert_eq!(
            from_file, defaults,
            "{plant}: the file must say what the code does"
        );
        let file_keys: Vec<_> = section(&table, "plant").unwrap().keys().cloned().collect();
        let all_keys: Vec<_> = to_table(&defaults).unwrap().keys().cloned().collect();
        assert_eq!(
            file_keys, all_keys,
            "{plant}: the file must list every plant parameter"
        );
        let controllers: crate::control::ControllerConfig =
            from_table(&section(&table, "controller").unwrap()).unwrap();
        assert_eq!(
            controllers,
            Default::default(),
            "{plant}: controller defaults"
        );
    }

    /// Values for a key whose default is `default`: mostly of its type, near it or at the
    /// extremes that break code (0, NaN, infinities, huge), sometimes of another type or length.
    fn toml_value(default: &toml::Value) -> proptest::strategy::BoxedStrategy<toml::Value> {
        use proptest::prelude::*;
        use toml::Value as V;
        let float = |x: f64| {
            prop_oneof![
                3 => (-3.0..3.0f64).prop_map(move |k| V::Float(x * k)),
                1 => prop::sample::select(vec![0.0, -0.0, 1e-300, 1e300, -1e300, f64::NAN, f64::INFINITY])
                    .prop_map(V::Float),
                1 => any::<f64>().prop_map(V::Float),
            ]
        };
        let other = prop_oneof![
            any::<i64>().prop_map(V::Integer),
            any::<bool>().prop_map(V::Boolean),
            Just(V::String("/etc/passwd".into())),
            prop::collection::vec(any::<f64>().prop_map(V::Float), 0..12).prop_map(V::Array),
        ];
        let typed = match default {
            V::Float(x) => float(*x).boxed(),
            V::Integer(i) => {
                let i = *i;
                prop_oneof![3 => (0..=2 * i + 10).prop_map(V::Integer), 1 => any::<i64>().prop_map(V::Integer)]
                    .boxed()
            }
            V::Array(items) => {
                let x = items.first().and_then(toml::Value::as_float).unwrap_or(1.0);
                prop::collection::vec(float(x), items.len())
                    .prop_map(V::Array)
                    .boxed()
            }
            V::String(_) => prop::sample::select(vec!["clip", "reject", "", "urdf/arm5dof.urdf"])
                .prop_map(|s| V::String(s.into()))
                .boxed(),
            _ => other.clone().boxed(),
        };
        prop_oneof![6 => typed, 1 => other].boxed()
    }

    #[test]
    fn arbitrary_configs_build_a_plant_or_name_the_problem_and_never_yield_nan() {
        use proptest::prelude::*;
        use proptest::test_runner::{Config, RngSeed, TestRunner};
        let mut runner = TestRunner::new(Config {
            cases: 300,
            rng_seed: RngSeed::Fixed(7),
            failure_persistence: None,
            ..Config::default()
        });
        let plants = prop::sample::select(PLANTS.iter().map(|p| p.id).collect::<Vec<_>>());
        let built = std::cell::Cell::new(0);
        let stepped = std::cell::Cell::new(0);
        let cases = plants.prop_flat_map(|id| {
            let defaults = effective_config(id, &toml::Table::new()).expect("defaults");
            let keys: Vec<(String, toml::Value)> = defaults.into_iter().collect();
            let entry = prop::sample::select(keys)
                .prop_flat_map(|(key, default)| (Just(key), toml_value(&default)));
            (Just(id), prop::collection::vec(entry, 1..4))
        });
        runner
            .run(&cases, |(id, overrides)| {
                let table: toml::Table = overrides.into_iter().collect();
                let mut plant = match build_plant(id, &table) {
                    Ok(plant) => plant,
                    Err(Error::Config(_) | Error::Urdf(_)) => return Ok(()),
                    Err(other) => panic!("{id} {table}: not a config error: {other:?}"),
                };
                built.set(built.get() + 1);
                // Step only what is cheap: the command line allows any work.
                if plant.spec().substeps > 10_000 {
                    return Ok(());
                }
                let reset = plant.reset(Some(0), &ResetOptions::default());
                let Ok(reset) = reset else { return Ok(()) };
                assert!(
                    reset.observation.iter().all(|v| v.is_finite()),
                    "{id} {table}"
                );
                let action = vec![1.0; plant.spec().action_space.dim()];
                if let Ok(step) = plant.step(&action) {
                    stepped.set(stepped.get() + 1);
                    prop_assert!(
                        step.observation.iter().all(|v| v.is_finite()) && step.reward.is_finite(),
                        "{id} {table}: {step:?}"
                    );
                }
                Ok(())
            })
            .unwrap();
        // Both sides are reached: plants built and stepped from odd configs, not only refusals.
        assert!(
            built.get() >= 30 && stepped.get() >= 20,
            "{} built, {} stepped",
            built.get(),
            stepped.get()
        );
    }

    #[test]
    fn the_absolute_error_cost_charges_the_true_error_by_its_1_norm() {
        // Same seed, same actions: the two costs see the same trajectory, and each step's
        // reward is -(c(e) + rho |u/u_max|^2) dt on the error the info reports.
        let run = |cost: &str| {
            let config: toml::Table = format!("error_cost = \"{cost}\"").parse().unwrap();
            let mut plant = build_plant("hyperchaos8d", &config).unwrap();
            plant.reset(Some(5), &ResetOptions::default()).unwrap();
            (0..20)
                .map(|k| {
                    let step = plant.step(&[k as f64 - 10.0; 8]).unwrap();
                    (
                        step.reward,
                        step.info.error.clone(),
                        step.info.state.clone(),
                    )
                })
                .collect::<Vec<_>>()
        };
        let (squared, absolute) = (run("squared"), run("absolute"));
        for (k, ((r2, e2, x2), (r1, e1, x1))) in squared.iter().zip(&absolute).enumerate() {
            assert_eq!((x1, e1), (x2, e2), "step {k}: the cost changes no state");
            let action = (k as f64 - 10.0) / 100.0;
            let action_term = 0.01 * 8.0 * action * action;
            let l1: f64 = e1.iter().map(|e| e.abs()).sum();
            let l2: f64 = e1.iter().map(|e| e * e).sum();
            assert!(
                (r1 + (l1 + action_term) * 0.01).abs() < 1e-12,
                "step {k}: {r1}"
            );
            assert!(
                (r2 + (l2 + action_term) * 0.01).abs() < 1e-12,
                "step {k}: {r2}"
            );
        }
    }

    #[test]
    fn the_documented_files_are_the_defaults() {
        // configs/*.toml document every field; they must say what the code does.
        check_file("hyperchaos8d", hyperchaos::Hyperchaos8dConfig::default());
        check_file("arm5dof", arm::ArmConfig::default());
        check_file("arm", arm::ArmConfig::generic());
        check_file("pendulum", pendulum::PendulumConfig::default());
    }
}
