//! What a training run is configured by: the `[train]` section, the typed spec of a run's
//! effective config, and a `train` invocation's request (a new run or a resumed one).

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::control::ControllerConfig;
use crate::error::{Error, Result};
use crate::eval::protocol::EvalConfig;
use crate::learn::agent::{Agent, Algo, AlgoConfig};
use crate::learn::algorithms;
use crate::learn::checkpoint::load_state;
use crate::learn::run::dir::CurvePoint;
use crate::learn::run::state::CheckpointState;
use crate::plant::Plant;

/// Which in-training evaluation's policy a run keeps as its best (`train.keep_best`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "lowercase")]
pub enum KeepBest {
    /// None: the run's policy is its latest.
    #[default]
    None,
    /// The highest mean return (the learner's objective).
    Return,
    /// The lowest mean IAE (the protocol's headline index).
    Iae,
    /// The lowest mean ISE.
    Ise,
}

impl KeepBest {
    /// The measure of `point`, higher better; `None` when nothing is kept (or the measure is
    /// not finite: such an evaluation is never the best).
    pub(super) fn score(self, point: &CurvePoint) -> Option<f64> {
        let score = match self {
            KeepBest::None => None,
            KeepBest::Return => Some(point.eval_return),
            KeepBest::Iae => Some(-point.iae),
            KeepBest::Ise => Some(-point.ise),
        };
        score.filter(|s| s.is_finite())
    }

    /// `score` in the measure's own terms, e.g. "IAE 2.7531".
    pub fn describe(self, score: f64) -> String {
        match self {
            KeepBest::None => String::new(),
            KeepBest::Return => format!("return {score:.4}"),
            KeepBest::Iae => format!("IAE {:.4}", -score),
            KeepBest::Ise => format!("ISE {:.4}", -score),
        }
    }
}

/// The `[train]` section of a run config.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct TrainConfig {
    /// The budget in environment steps (`--set total_steps=N`).
    pub total_steps: u64,
    /// Evaluate every this many env steps (and at the end).
    pub eval_every: u64,
    /// Number of seeds of the in-training evaluations.
    pub eval_seeds: usize,
    /// First seed of the in-training evaluations (seeds `eval_first_seed..` +`eval_seeds`);
    /// with `keep_best` they must lie outside the protocol's seeds `0..eval.seeds`.
    pub eval_first_seed: u64,
    /// Keep the policy of the best in-training evaluation by this measure in the run's `best/`
    /// (as Stable-Baselines3's EvalCallback keeps its best model), updated with each
    /// checkpoint; `checkpoint/` stays the latest.
    pub keep_best: KeepBest,
    /// Write a checkpoint at the first episode end after every this many env steps.
    pub checkpoint_every: u64,
    /// Seed of the networks, the agent's noise and the training episodes (`--seed`).
    pub seed: u64,
    /// Lengths of the training episodes in seconds, cycled over them (episode k runs the k mod
    /// n-th), each ended as the plant's horizon ends one (truncated: the learner bootstraps);
    /// a length beyond the plant's horizon is the horizon. Empty: every episode runs the
    /// plant's horizon. Evaluations always run the plant's horizon.
    pub episode_horizons: Vec<f64>,
}

impl Default for TrainConfig {
    fn default() -> Self {
        Self {
            total_steps: 100_000,
            eval_every: 10_000,
            eval_seeds: 5,
            eval_first_seed: 0,
            keep_best: KeepBest::None,
            checkpoint_every: 10_000,
            seed: 0,
            episode_horizons: Vec::new(),
        }
    }
}

impl TrainConfig {
    /// Checks every field.
    pub fn validate(&self) -> Result<()> {
        if self.total_steps == 0
            || self.eval_every == 0
            || self.checkpoint_every == 0
            || self.eval_seeds == 0
        {
            return Err(Error::Config(
                "train: total_steps, eval_every, checkpoint_every and eval_seeds must be >= 1"
                    .into(),
            ));
        }
        if let Some(bad) = self
            .episode_horizons
            .iter()
            .find(|h| !(h.is_finite() && **h > 0.0))
        {
            return Err(Error::Config(format!(
                "train.episode_horizons: every length must be a finite number of seconds > 0, not {bad}"
            )));
        }
        Ok(())
    }

    /// The seeds of the in-training evaluations.
    pub fn eval_seed_range(&self) -> std::ops::Range<u64> {
        self.eval_first_seed..self.eval_first_seed.saturating_add(self.eval_seeds as u64)
    }

    /// The control steps training episode `episode` runs at most, on a plant of `max_steps`
    /// steps of `dt` seconds.
    pub fn episode_steps(&self, episode: u64, dt: f64, max_steps: usize) -> usize {
        if self.episode_horizons.is_empty() {
            return max_steps;
        }
        let horizon =
            self.episode_horizons[(episode % self.episode_horizons.len() as u64) as usize];
        ((horizon / dt).round() as usize).clamp(1, max_steps)
    }
}

/// Everything a training run is configured by: the effective config, sections typed.
#[derive(Clone, Debug)]
pub struct TrainSpec {
    /// The algorithm.
    pub algo: Algo,
    /// Plant id.
    pub plant: String,
    /// The effective `[plant]` section.
    pub plant_table: toml::Table,
    /// `[train]`.
    pub train: TrainConfig,
    /// `[eval]` (settling threshold, steady window; the in-training evaluations' seeds come
    /// from `train.eval_first_seed` and `train.eval_seeds`).
    pub eval: EvalConfig,
    /// `[controller]`: the reference controller that anchors normalized returns.
    pub controller: ControllerConfig,
    /// The algorithm's own section, typed (a variant's switches applied).
    pub algorithm: Box<dyn AlgoConfig>,
}

impl TrainSpec {
    /// The typed spec of a run config table (missing sections take their defaults). Only the
    /// algorithm's own section is read; another algorithm's section is an error, not ignored.
    pub fn from_table(algo: Algo, plant: &str, table: &toml::Table) -> Result<Self> {
        use crate::config::{from_table, section};
        if let Some(other) = algorithms::ALGORITHMS
            .iter()
            .map(|a| a.section())
            .find(|s| *s != algo.section() && table.contains_key(*s))
        {
            return Err(Error::Config(format!(
                "[{other}] does not apply to --algo {} (its section is [{}])",
                algo.name(),
                algo.section()
            )));
        }
        let spec = Self {
            algo,
            plant: plant.to_string(),
            plant_table: crate::plant::effective_config(plant, &section(table, "plant")?)?,
            train: from_table(&section(table, "train")?)?,
            eval: from_table(&section(table, "eval")?)?,
            controller: from_table(&section(table, "controller")?)?,
            algorithm: algo.config(&section(table, algo.section())?)?,
        };
        spec.train.validate()?;
        spec.eval.validate()?;
        if spec.controller.oracle {
            // Learners see the plant through its nominal model; the oracle law is an anchor.
            return Err(Error::Config(
                "controller.oracle: the oracle law is an evaluation anchor (mtlhrl eval); training warm-starts on the nominal model".into(),
            ));
        }
        let seeds = spec.train.eval_seed_range();
        if spec.train.keep_best != KeepBest::None && seeds.start < spec.eval.seeds as u64 {
            // Chosen on the protocol's own seeds, the best policy's figures there would flatter.
            return Err(Error::Config(format!(
                "train.keep_best chooses on the in-training evaluations' seeds {}..{}, which overlap the protocol's 0..{} (eval.seeds): set train.eval_first_seed to at least {}",
                seeds.start, seeds.end, spec.eval.seeds, spec.eval.seeds
            )));
        }
        Ok(spec)
    }

    /// The effective config, every default filled in (what `config.toml` and the checkpoint
    /// record; the algorithm's own section only).
    pub fn table(&self) -> Result<toml::Table> {
        use crate::config::to_table;
        let mut table = toml::Table::new();
        table.insert("plant".into(), self.plant_table.clone().into());
        table.insert("train".into(), to_table(&self.train)?.into());
        table.insert("eval".into(), to_table(&self.eval)?.into());
        table.insert("controller".into(), to_table(&self.controller)?.into());
        table.insert(self.algo.section().into(), self.algorithm.table()?.into());
        Ok(table)
    }

    /// A fresh agent of this spec for `plant`.
    pub fn new_agent(&self, plant: &dyn Plant) -> Result<Box<dyn Agent>> {
        self.algorithm
            .agent(plant, &self.controller, self.train.seed)
    }

    pub(super) fn eval_config(&self) -> EvalConfig {
        EvalConfig {
            seeds: self.train.eval_seeds,
            // Each held-out seed draws its own parameters: the protocol's fixed draws
            // (`eval.draws`) are for the final evaluation, not for every point of the curve.
            draws: 0,
            ..self.eval.clone()
        }
    }
}

impl PartialEq for TrainSpec {
    /// Two specs are equal when their effective configs are.
    fn eq(&self, other: &Self) -> bool {
        self.algo == other.algo
            && self.plant == other.plant
            && matches!((self.table(), other.table()), (Ok(a), Ok(b)) if a == b)
    }
}

/// `table` with plant `plant`'s training defaults for `algo` on top (none for a plant without
/// a file).
pub(crate) fn with_plant_training(
    mut table: toml::Table,
    plant: &str,
    algo: Algo,
) -> Result<toml::Table> {
    let mut defaults = crate::plant::training_defaults(plant)?;
    defaults.retain(|name, _| name == algo.section() || !algorithms::is_section(name));
    crate::config::overlay(&mut table, defaults);
    Ok(table)
}

/// What a `train` invocation asks for: a new run, or the continuation of one.
#[derive(Clone, Debug, Default)]
pub struct TrainRequest {
    /// The algorithm (a resumed run's, when absent).
    pub algo: Option<Algo>,
    /// Plant id (a resumed run's, when absent).
    pub plant: Option<String>,
    /// Config file (new runs; default: the plant's built-in file with its training defaults,
    /// `configs/training/PLANT.toml`, on top).
    pub config: Option<PathBuf>,
    /// `section.key=value` overrides (`total_steps=N` alone may change on a resume).
    pub overrides: Vec<String>,
    /// `train.seed` (new runs).
    pub seed: Option<u64>,
    /// Output directory (new runs; default `runs/ALGO-PLANT-SEED`).
    pub out: Option<PathBuf>,
    /// The run directory to continue.
    pub resume: Option<PathBuf>,
}

impl TrainRequest {
    /// The spec and run directory this request means: a resumed run's from its checkpoint (the
    /// algorithm and plant, if named, must be the run's; its config can take `--set` budget
    /// changes only, which `train` checks), a new run's from its config file.
    pub fn resolve(&self) -> Result<(TrainSpec, PathBuf)> {
        let (algo, plant, mut table, out) = match &self.resume {
            Some(dir) => {
                let state: CheckpointState = load_state(&dir.join("checkpoint")).map_err(|e| {
                    Error::Config(format!(
                        "{} holds no checkpoint to resume: {e}",
                        dir.display()
                    ))
                })?;
                state.matches(
                    self.algo.unwrap_or(state.algo),
                    self.plant.as_deref().unwrap_or(&state.plant),
                )?;
                if self.config.is_some() || self.seed.is_some() || self.out.is_some() {
                    return Err(Error::Config(
                        "--resume takes its config and directory from the checkpoint (only --set total_steps=N may change)".into(),
                    ));
                }
                let table: toml::Table = state
                    .config
                    .parse()
                    .map_err(|e| Error::Config(format!("the checkpoint's config: {e}")))?;
                (state.algo, state.plant, table, dir.clone())
            }
            None => {
                let missing =
                    |what: &str| Error::Config(format!("{what} is required (or --resume DIR)"));
                let algo = self.algo.ok_or_else(|| missing("--algo"))?;
                let plant = self.plant.clone().ok_or_else(|| missing("--plant"))?;
                let mut table = crate::plant::load_config(&plant, self.config.as_deref())?;
                if self.config.is_none() {
                    table = with_plant_training(table, &plant, algo)?;
                }
                let seed = self.seed.unwrap_or(0);
                let out = self.out.clone().unwrap_or_else(|| {
                    PathBuf::from(format!("runs/{}-{plant}-{seed}", algo.name()))
                });
                (algo, plant, table, out)
            }
        };
        crate::config::apply_overrides(&mut table, &self.overrides)?;
        if let Some(seed) = self.seed {
            crate::config::apply_overrides(&mut table, &[format!("train.seed={seed}")])?;
        }
        Ok((TrainSpec::from_table(algo, &plant, &table)?, out))
    }
}

impl TrainSpec {
    /// Where a checkpoint's config `stored` differs from this spec's, `train.total_steps` aside
    /// (the one key a resumed run may change): each `section.key` with both values. The stored
    /// config is read through the spec's parser first, so a key added since the checkpoint was
    /// written takes its default there instead of counting as a difference.
    pub fn differences_from(&self, stored: &str) -> Result<Vec<String>> {
        let unreadable = |e: String| Error::Config(format!("the checkpoint's config: {e}"));
        let table: toml::Table = stored
            .parse()
            .map_err(|e: toml::de::Error| unreadable(e.to_string()))?;
        let mut stored = TrainSpec::from_table(self.algo, &self.plant, &table)
            .map_err(|e| unreadable(e.to_string()))?;
        stored.train.total_steps = self.train.total_steps;
        let mut differences = Vec::new();
        table_differences("", &stored.table()?, &self.table()?, &mut differences);
        Ok(differences)
    }
}

/// Appends to `out` each key under `prefix` whose value differs between `a` and `b`.
fn table_differences(prefix: &str, a: &toml::Table, b: &toml::Table, out: &mut Vec<String>) {
    let keys: std::collections::BTreeSet<&String> = a.keys().chain(b.keys()).collect();
    for key in keys {
        let path = format!("{prefix}{key}");
        match (a.get(key), b.get(key)) {
            (Some(toml::Value::Table(x)), Some(toml::Value::Table(y))) => {
                table_differences(&format!("{path}."), x, y, out)
            }
            (x, y) if x != y => {
                let show =
                    |v: Option<&toml::Value>| v.map_or("absent".to_string(), |v| v.to_string());
                out.push(format!(
                    "{path} (checkpoint {}, this run {})",
                    show(x),
                    show(y)
                ));
            }
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{from_table, section, to_table};
    use crate::learn::ddpg::DdpgConfig;
    use crate::learn::mtlhrl::MtlhrlConfig;
    use crate::learn::ppo::PpoConfig;
    use crate::learn::sac::SacConfig;

    fn check<T: Default + PartialEq + std::fmt::Debug + Serialize + serde::de::DeserializeOwned>(
        file: &toml::Table,
        name: &str,
    ) {
        let table = section(file, name).unwrap();
        let parsed: T = from_table(&table).unwrap();
        assert_eq!(parsed, T::default(), "[{name}] must say what the code does");
        let mut file_keys: Vec<_> = table.keys().cloned().collect();
        let mut code_keys: Vec<_> = to_table(&T::default()).unwrap().keys().cloned().collect();
        file_keys.sort();
        code_keys.sort();
        assert_eq!(file_keys, code_keys, "[{name}] must list every key");
    }

    #[test]
    fn keep_best_scores_a_higher_return_and_a_lower_iae_or_ise_as_better() {
        let point = |eval_return, iae, ise| CurvePoint {
            env_steps: 0,
            episodes: 0,
            updates: 0,
            eval_return,
            normalized_return: None,
            iae,
            ise,
            diverged: 0,
            stability: None,
            wall_seconds: 0.0,
        };
        let (better, worse) = (point(-1.0, 2.0, 0.5), point(-3.0, 3.0, 0.9));
        for keep in [KeepBest::Return, KeepBest::Iae, KeepBest::Ise] {
            let (a, b) = (keep.score(&better).unwrap(), keep.score(&worse).unwrap());
            assert!(a > b, "{keep:?}: {a} against {b}");
        }
        assert_eq!(KeepBest::None.score(&better), None);
        // A measure that is not a number is never the best.
        assert_eq!(KeepBest::Iae.score(&point(-1.0, f64::NAN, 0.5)), None);
        assert_eq!(KeepBest::Ise.score(&point(-1.0, 2.0, f64::INFINITY)), None);
        let score = KeepBest::Iae.score(&better).unwrap();
        assert_eq!(KeepBest::Iae.describe(score), "IAE 2.0000");
    }

    #[test]
    fn the_documented_training_file_is_the_defaults() {
        let file: toml::Table = include_str!("../../../configs/train.toml").parse().unwrap();
        check::<TrainConfig>(&file, "train");
        check::<SacConfig>(&file, "sac");
        check::<DdpgConfig>(&file, "ddpg");
        check::<PpoConfig>(&file, "ppo");
        check::<MtlhrlConfig>(&file, "mtlhrl");
    }

    /// Every leaf of `file` (a value, or a table of them at any depth) is in `effective`.
    fn assert_holds(effective: &toml::Value, file: &toml::Value, at: &str) {
        match file.as_table() {
            Some(keys) => {
                for (key, value) in keys {
                    let inner = effective
                        .get(key)
                        .unwrap_or_else(|| panic!("{at}.{key}: absent"));
                    assert_holds(inner, value, &format!("{at}.{key}"));
                }
            }
            None => assert_eq!(effective, file, "{at}"),
        }
    }

    #[test]
    fn training_refuses_the_oracle_law_by_name() {
        let request = |overrides: Vec<String>| TrainRequest {
            algo: Some(algorithms::named("sac").unwrap()),
            plant: Some("hyperchaos8d".into()),
            overrides,
            ..Default::default()
        };
        assert!(
            request(vec!["controller.oracle=false".into()])
                .resolve()
                .is_ok()
        );
        let Err(err) = request(vec!["controller.oracle=true".into()]).resolve() else {
            panic!("controller.oracle = true was accepted");
        };
        assert!(err.to_string().contains("controller.oracle"), "{err}");
    }

    #[test]
    fn a_new_run_takes_its_plants_training_defaults_for_its_own_algorithm_only() {
        let plants = crate::plant::PLANTS
            .iter()
            .filter(|p| p.training_defaults.is_some());
        for plant in plants.map(|p| p.id) {
            let file = crate::plant::training_defaults(plant).unwrap();
            for &algo in algorithms::ALGORITHMS {
                let request = TrainRequest {
                    algo: Some(algo),
                    plant: Some(plant.to_string()),
                    ..Default::default()
                };
                // Every key of the file is one the typed spec knows (from_table refuses others).
                let (spec, _) = request.resolve().unwrap();
                let effective = spec.table().unwrap();
                for (name, keys) in &file {
                    if algorithms::is_section(name) && name != algo.section() {
                        continue;
                    }
                    assert_holds(
                        &effective[name.as_str()],
                        keys,
                        &format!("{plant}, {}: {name}", algo.name()),
                    );
                }
                // --set still has the last word.
                let request = TrainRequest {
                    overrides: vec!["total_steps=1234".into()],
                    ..request
                };
                assert_eq!(request.resolve().unwrap().0.train.total_steps, 1234);
            }
        }
    }
}
