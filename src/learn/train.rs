//! The training loop (`mtlhrl train`): one plant, one agent, stepped one transition at a time;
//! evaluations with the K-seed protocol on a separate plant, a learning-curve CSV, an episode
//! log, a progress bar, and atomic checkpoints from which `--resume` continues bit for bit.
//!
//! Checkpoints are taken at episode boundaries only (the plant's own state never needs saving):
//! every `checkpoint_every` env steps the next episode end writes one, and `until` stops a run
//! at the first episode end at or after that many env steps, with a checkpoint. Training
//! episode k is reset with seed `1_000_000 (seed + 1) + k`, disjoint from the evaluation seeds
//! 0..K-1.

use crate::error::io_at;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

use serde::{Deserialize, Serialize};

use crate::control::{self, Controller, ControllerConfig};
use crate::error::{Error, Result};
use crate::eval::protocol::{EvalConfig, evaluate_seeds};
use crate::learn::agent::{Agent, AlgoConfig, StabilityDiagnostics, explore_step};
use crate::learn::checkpoint::{load_state, move_in, save_state, write_atomically};
use crate::learn::ddpg::DdpgConfig;
use crate::learn::mtlhrl::{Hierarchy, MtlhrlConfig};
use crate::learn::ppo::PpoConfig;
use crate::learn::sac::SacConfig;
use crate::plant::{Plant, ResetOptions};

/// The algorithms `mtlhrl train --algo` knows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum Algo {
    /// Soft actor-critic.
    Sac,
    /// Deep deterministic policy gradient.
    Ddpg,
    /// Proximal policy optimization.
    Ppo,
    /// MTLHRL: hierarchical, multi-timescale, Lyapunov-constrained (the `[mtlhrl]` defaults).
    Mtlhrl,
    /// Single-timescale variant: every learner on one schedule, the high level updated every step.
    Stlhrl,
    /// Ablation: one level (no hierarchy).
    MtlhrlNoHierarchy,
    /// Ablation: no Lyapunov constraint.
    MtlhrlNoLyapunov,
    /// Ablation: one timescale (the high level still updated every T_h steps).
    MtlhrlNoMultiscale,
}

/// One training algorithm: what `--algo` names, the config section it reads, and how that
/// section becomes its typed config (which builds and restores its agents). A new algorithm is
/// one entry here, a variant of `Algo`, and its own file implementing `AlgoConfig`.
pub struct AlgoEntry {
    /// The algorithm.
    pub algo: Algo,
    /// Its name on the command line and in reports.
    pub name: &'static str,
    /// Its config section (the MTLHRL variants share `[mtlhrl]`).
    pub section: &'static str,
    /// The typed config of its section (missing keys take their defaults; a variant's switches
    /// applied), validated.
    pub config: fn(&toml::Table) -> Result<Box<dyn AlgoConfig>>,
}

/// A config section as algorithm config `T`, validated.
fn typed<T: AlgoConfig + Default + Serialize + serde::de::DeserializeOwned + 'static>(
    table: &toml::Table,
) -> Result<Box<dyn AlgoConfig>> {
    let config: T = crate::config::from_section(table)?;
    config.validate()?;
    Ok(Box::new(config))
}

/// `[mtlhrl]` with a variant's switches fixed, whatever the section says.
fn mtlhrl_variant(
    table: &toml::Table,
    switches: fn(&mut MtlhrlConfig),
) -> Result<Box<dyn AlgoConfig>> {
    let mut config: MtlhrlConfig = crate::config::from_section(table)?;
    switches(&mut config);
    config.validate()?;
    Ok(Box::new(config))
}

/// The algorithms `mtlhrl train --algo` knows.
pub const ALGORITHMS: &[AlgoEntry] = &[
    AlgoEntry {
        algo: Algo::Sac,
        name: "sac",
        section: "sac",
        config: typed::<SacConfig>,
    },
    AlgoEntry {
        algo: Algo::Ddpg,
        name: "ddpg",
        section: "ddpg",
        config: typed::<DdpgConfig>,
    },
    AlgoEntry {
        algo: Algo::Ppo,
        name: "ppo",
        section: "ppo",
        config: typed::<PpoConfig>,
    },
    AlgoEntry {
        algo: Algo::Mtlhrl,
        name: "mtlhrl",
        section: "mtlhrl",
        config: typed::<MtlhrlConfig>,
    },
    AlgoEntry {
        algo: Algo::Stlhrl,
        name: "stlhrl",
        section: "mtlhrl",
        config: |t| {
            mtlhrl_variant(t, |c| {
                c.multiscale = false;
                c.high_every_step = true;
            })
        },
    },
    AlgoEntry {
        algo: Algo::MtlhrlNoHierarchy,
        name: "mtlhrl-no-hierarchy",
        section: "mtlhrl",
        config: |t| mtlhrl_variant(t, |c| c.hierarchy = Hierarchy::None),
    },
    AlgoEntry {
        algo: Algo::MtlhrlNoLyapunov,
        name: "mtlhrl-no-lyapunov",
        section: "mtlhrl",
        config: |t| mtlhrl_variant(t, |c| c.lyapunov_constraint = false),
    },
    AlgoEntry {
        algo: Algo::MtlhrlNoMultiscale,
        name: "mtlhrl-no-multiscale",
        section: "mtlhrl",
        config: |t| mtlhrl_variant(t, |c| c.multiscale = false),
    },
];

impl Algo {
    /// Its registry entry.
    pub fn entry(self) -> &'static AlgoEntry {
        ALGORITHMS
            .iter()
            .find(|e| e.algo == self)
            .expect("every algorithm has an entry")
    }

    /// The algorithm's name on the command line and in reports.
    pub fn name(self) -> &'static str {
        self.entry().name
    }

    /// The algorithm's config section (the MTLHRL variants share `[mtlhrl]`).
    pub fn section(self) -> &'static str {
        self.entry().section
    }

    /// Whether this is MTLHRL or one of its variants.
    pub fn is_mtlhrl(self) -> bool {
        self.section() == "mtlhrl"
    }
}

/// Which in-training evaluation's policy a run keeps as its best (`train.keep_best`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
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
    fn score(self, point: &CurvePoint) -> Option<f64> {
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
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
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
        let entry = algo.entry();
        if let Some(other) = ALGORITHMS
            .iter()
            .map(|e| e.section)
            .find(|s| *s != entry.section && table.contains_key(*s))
        {
            return Err(Error::Config(format!(
                "[{other}] does not apply to --algo {} (its section is [{}])",
                entry.name, entry.section
            )));
        }
        let spec = Self {
            algo,
            plant: plant.to_string(),
            plant_table: crate::plant::effective_config(plant, &section(table, "plant")?)?,
            train: from_table(&section(table, "train")?)?,
            eval: from_table(&section(table, "eval")?)?,
            controller: from_table(&section(table, "controller")?)?,
            algorithm: (entry.config)(&section(table, entry.section)?)?,
        };
        spec.train.validate()?;
        spec.eval.validate()?;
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

    fn eval_config(&self) -> EvalConfig {
        EvalConfig {
            seeds: self.train.eval_seeds,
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

/// One evaluation: a row of the learning curve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CurvePoint {
    /// Env steps at the evaluation.
    pub env_steps: u64,
    /// Training episodes finished.
    pub episodes: u64,
    /// Gradient updates made.
    pub updates: u64,
    /// Mean evaluation return of the greedy policy.
    pub eval_return: f64,
    /// (return - random) / (reference - random), when both anchors exist.
    pub normalized_return: Option<f64>,
    /// Mean IAE over the evaluation seeds.
    pub iae: f64,
    /// Mean ISE over the evaluation seeds.
    pub ise: f64,
    /// Evaluation episodes that diverged.
    pub diverged: usize,
    /// Stability figures (agents with a Lyapunov function).
    pub stability: Option<StabilityDiagnostics>,
    /// Wall time in seconds since the run began (over all its sessions).
    pub wall_seconds: f64,
}

/// The outcome of [`train`].
#[derive(Clone, Debug)]
pub struct TrainOutcome {
    /// Where the run stands at the end.
    pub progress: ProgressState,
    /// The last evaluation.
    pub last: Option<CurvePoint>,
    /// Whether the budget was spent (false when `until` stopped the run early).
    pub finished: bool,
}

/// Where a run writes.
pub struct RunDir {
    /// The output directory.
    pub root: PathBuf,
}

const CURVE_HEADER: &str = "env_steps,episodes,updates,eval_return,normalized_return,iae,ise,diverged,wall_seconds,lyapunov_satisfied,multiplier,mean_lyapunov";
const EPISODE_HEADER: &str = "episode,env_steps,return,length";

/// The learning curve of the run in `dir` (its `curve.csv`): (env steps, wall seconds, the
/// `column`) at each evaluation; evaluations without a finite value there (an empty
/// `normalized_return`) are left out.
pub fn read_curve(dir: &Path, column: &str) -> Result<Vec<[f64; 3]>> {
    let path = dir.join("curve.csv");
    let text = std::fs::read_to_string(&path).map_err(|e| {
        Error::Io(format!(
            "{}: {e} (a training run's directory holds curve.csv)",
            path.display()
        ))
    })?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let index = |name: &str| {
        header.iter().position(|h| *h == name).ok_or_else(|| {
            Error::Config(format!(
                "{} has no column '{name}'; it has: {}",
                path.display(),
                header.join(", ")
            ))
        })
    };
    let columns = [index("env_steps")?, index("wall_seconds")?, index(column)?];
    let mut points = Vec::new();
    for (row, line) in lines.enumerate() {
        let cells: Vec<&str> = line.split(',').collect();
        let value = |k: usize| cells.get(k).and_then(|c| c.parse::<f64>().ok());
        let [steps, wall, y] = columns.map(value);
        match (steps, wall) {
            (Some(steps), Some(wall)) if steps.is_finite() && wall.is_finite() => {
                if let Some(y) = y.filter(|y| y.is_finite()) {
                    points.push([steps, wall, y]);
                }
            }
            _ => {
                return Err(Error::Config(format!(
                    "{}: row {} has no env_steps or wall_seconds",
                    path.display(),
                    row + 2
                )));
            }
        }
    }
    if points.is_empty() {
        return Err(Error::Config(format!(
            "{}: no evaluation with a value of '{column}'",
            path.display()
        )));
    }
    Ok(points)
}

impl RunDir {
    /// The checkpoint directory.
    pub fn checkpoint(&self) -> PathBuf {
        self.root.join("checkpoint")
    }

    /// The best policy's checkpoint directory (`train.keep_best`).
    pub fn best(&self) -> PathBuf {
        self.root.join("best")
    }

    /// A best policy found since the last checkpoint: it becomes `best/` with the next
    /// checkpoint, which records it, and is dropped by a resume from an earlier one.
    fn best_pending(&self) -> PathBuf {
        self.root.join(".best.pending")
    }

    /// Moves the pending best policy, if any, to `best/` (a crash mid-move leaves the pending
    /// one in place for the resume to move again).
    fn promote_best(&self) -> Result<()> {
        let pending = self.best_pending();
        if !pending.is_dir() {
            return Ok(());
        }
        move_in(&self.best(), &pending)
    }

    fn file(&self, name: &str) -> PathBuf {
        self.root.join(name)
    }

    /// Keeps the rows of a CSV up to `env_steps` (column `column`), dropping what a run wrote
    /// after its last checkpoint; creates the file with its header if absent.
    fn trim_csv(&self, name: &str, header: &str, column: usize, env_steps: u64) -> Result<()> {
        let path = self.file(name);
        let text = std::fs::read_to_string(&path).unwrap_or_default();
        let mut out = format!("{header}\n");
        for line in text.lines().skip(1) {
            let steps: Option<u64> = line.split(',').nth(column).and_then(|v| v.parse().ok());
            if steps.is_some_and(|s| s <= env_steps) {
                out.push_str(line);
                out.push('\n');
            }
        }
        std::fs::write(&path, out).map_err(io_at(&path))
    }

    fn append(&self, name: &str, line: &str) -> Result<()> {
        let path = self.file(name);
        let mut file = std::fs::OpenOptions::new()
            .append(true)
            .create(true)
            .open(&path)
            .map_err(io_at(&path))?;
        writeln!(file, "{line}").map_err(io_at(&path))
    }
}

fn cell(v: Option<f64>) -> String {
    v.map_or_else(String::new, |v| format!("{v}"))
}

/// Where a checkpoint's config differs from `spec`'s, `train.total_steps` aside (the one key a
/// resumed run may change): each `section.key` with both values. The stored config is read
/// through the spec's parser first, so a key added since the checkpoint was written takes its
/// default there instead of counting as a difference.
fn config_differences(spec: &TrainSpec, stored: &str) -> Result<Vec<String>> {
    let unreadable = |e: String| Error::Config(format!("the checkpoint's config: {e}"));
    let table: toml::Table = stored
        .parse()
        .map_err(|e: toml::de::Error| unreadable(e.to_string()))?;
    let mut stored = TrainSpec::from_table(spec.algo, &spec.plant, &table)
        .map_err(|e| unreadable(e.to_string()))?;
    stored.train.total_steps = spec.train.total_steps;
    let mut differences = Vec::new();
    table_differences("", &stored.table()?, &spec.table()?, &mut differences);
    Ok(differences)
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

/// Removes directory `dir` and what it holds.
fn remove_dir(dir: &Path) -> Result<()> {
    std::fs::remove_dir_all(dir).map_err(io_at(dir))
}

/// The seed of training episode `k`.
pub fn episode_seed(seed: u64, k: u64) -> u64 {
    1_000_000u64
        .wrapping_mul(seed.wrapping_add(1))
        .wrapping_add(k)
}

/// Mean evaluation return of a controller on the evaluation seeds.
fn mean_return(
    plant: &mut dyn Plant,
    controller: &mut dyn Controller,
    config: &EvalConfig,
    seeds: std::ops::Range<u64>,
) -> Result<f64> {
    Ok(evaluate_seeds(plant, controller, "anchor", config, seeds)?
        .0
        .mean
        .episode_return)
}

/// The anchors of normalized returns: uniform random actions and the plant's reference
/// controller, when it has one that beats them.
fn anchors(spec: &TrainSpec, plant: &mut dyn Plant) -> Result<Option<(f64, f64)>> {
    let config = spec.eval_config();
    let Ok(mut reference) = control::build_controller("reference", plant, &spec.controller) else {
        return Ok(None);
    };
    let mut random = control::build_controller("random", plant, &spec.controller)?;
    let seeds = spec.train.eval_seed_range();
    let random = mean_return(plant, random.as_mut(), &config, seeds.clone())?;
    let reference = mean_return(plant, reference.as_mut(), &config, seeds)?;
    // A "reference" no better than random actions (the pendulum's torque-limited computed
    // torque cannot swing up) anchors nothing.
    Ok((reference > random + 1e-12).then_some((random, reference)))
}

/// Observes the run: the progress bar and the log lines.
pub trait Observer {
    /// After every env step.
    fn step(
        &mut self,
        progress: &ProgressState,
        episode_return: Option<f64>,
        updates_per_second: f64,
    );
    /// After every evaluation.
    fn evaluated(&mut self, point: &CurvePoint);
    /// A note on the run for its log (a resume on another machine's kernels).
    fn note(&mut self, line: &str);
}

/// Trains `spec` on `plant` (evaluating on `eval_plant`), writing into `dir`; resumes from
/// `dir`'s checkpoint when `resume`. Stops at the budget, or at the first episode end at or
/// after `until` env steps.
pub fn train(
    spec: &TrainSpec,
    plant: &mut dyn Plant,
    eval_plant: &mut dyn Plant,
    dir: &RunDir,
    resume: bool,
    until: Option<u64>,
    observer: &mut dyn Observer,
) -> Result<TrainOutcome> {
    std::fs::create_dir_all(&dir.root).map_err(io_at(&dir.root))?;
    let config_text = toml::to_string(&spec.table()?).map_err(|e| Error::Config(e.to_string()))?;
    let kernel = crate::learn::matmul_kernel();
    let mut kernels = vec![kernel.to_string()];
    let (mut agent, mut progress) = if resume {
        let state: CheckpointState = load_state(&dir.checkpoint())?;
        state.matches(spec.algo, &spec.plant)?;
        let differences = config_differences(spec, &state.config)?;
        if !differences.is_empty() {
            return Err(Error::Config(format!(
                "the checkpoint's config differs from this run's at {}; only train.total_steps may change on --resume",
                differences.join(", ")
            )));
        }
        std::fs::write(dir.file("config.toml"), &config_text).map_err(io_at(&dir.root))?;
        let agent =
            spec.algorithm
                .load_agent(plant, &spec.controller, &dir.checkpoint(), state.agent)?;
        dir.trim_csv("curve.csv", CURVE_HEADER, 0, state.progress.env_steps)?;
        dir.trim_csv("episodes.csv", EPISODE_HEADER, 1, state.progress.env_steps)?;
        // A best policy pending at the stop is this checkpoint's if the checkpoint records it
        // (the stop came between the two writes); otherwise it is from after the checkpoint,
        // and the run finds it again, bit for bit, or not at all (a changed budget).
        if dir.best_pending().is_dir() {
            let pending: CheckpointState = load_state(&dir.best_pending())?;
            if pending.progress.best.is_some() && pending.progress.best == state.progress.best {
                dir.promote_best()?;
            } else {
                remove_dir(&dir.best_pending())?;
            }
        }
        if !state.kernels.is_empty() && !state.kernels.iter().any(|k| k == kernel) {
            observer.note(&format!(
                "note: the checkpoint was trained with the {} matmul kernel, this machine has the {kernel}: the run goes on, but not bit for bit as it would have there",
                state.kernels.join(" and ")
            ));
        }
        kernels = state.kernels;
        if !kernels.iter().any(|k| k == kernel) {
            kernels.push(kernel.to_string());
        }
        (agent, state.progress)
    } else {
        if dir.checkpoint().exists() {
            return Err(Error::Config(format!(
                "{} already holds a run: --resume it, or choose another --out",
                dir.root.display()
            )));
        }
        std::fs::write(dir.file("config.toml"), &config_text).map_err(io_at(&dir.root))?;
        dir.trim_csv("curve.csv", CURVE_HEADER, 0, 0)?;
        dir.trim_csv("episodes.csv", EPISODE_HEADER, 1, 0)?;
        // Left by a run stopped before its first checkpoint.
        if dir.best_pending().is_dir() {
            remove_dir(&dir.best_pending())?;
        }
        let progress = ProgressState {
            next_eval: spec.train.eval_every,
            next_checkpoint: spec.train.checkpoint_every,
            anchors: anchors(spec, eval_plant)?,
            ..Default::default()
        };
        (spec.new_agent(plant)?, progress)
    };

    let total = spec.train.total_steps;
    let session_start = Instant::now();
    let wall_before = progress.wall_seconds;
    let updates_before = agent.updates();
    let mut last = None;
    let save_to = |target: &Path, agent: &dyn Agent, progress: &ProgressState| -> Result<()> {
        write_atomically(target, |staging| {
            let state = CheckpointState {
                algo: spec.algo,
                plant: spec.plant.clone(),
                config: config_text.clone(),
                progress: progress.clone(),
                agent: agent.save(staging)?,
                kernels: kernels.clone(),
            };
            save_state(&state, staging)
        })
    };
    let write_checkpoint = |agent: &dyn Agent, progress: &ProgressState| -> Result<()> {
        save_to(&dir.checkpoint(), agent, progress)?;
        dir.promote_best()
    };
    let evaluate_now = |agent: &mut dyn Agent,
                        progress: &ProgressState,
                        eval_plant: &mut dyn Plant|
     -> Result<CurvePoint> {
        let mut policy = agent.policy()?;
        let (report, _) = evaluate_seeds(
            eval_plant,
            policy.as_mut(),
            spec.algo.name(),
            &spec.eval_config(),
            spec.train.eval_seed_range(),
        )?;
        let eval_return = report.mean.episode_return;
        let point = CurvePoint {
            env_steps: progress.env_steps,
            episodes: progress.episodes,
            updates: agent.updates(),
            eval_return,
            normalized_return: progress
                .anchors
                .map(|(random, reference)| (eval_return - random) / (reference - random)),
            iae: report.mean.iae,
            ise: report.mean.ise,
            diverged: report.diverged,
            wall_seconds: progress.wall_seconds,
            stability: agent.diagnostics()?,
        };
        let stability = point.stability.as_ref();
        dir.append(
            "curve.csv",
            &format!(
                "{},{},{},{},{},{},{},{},{:.3},{},{},{}",
                point.env_steps,
                point.episodes,
                point.updates,
                point.eval_return,
                cell(point.normalized_return),
                point.iae,
                point.ise,
                point.diverged,
                point.wall_seconds,
                cell(stability.map(|s| s.satisfied)),
                cell(stability.map(|s| s.multiplier)),
                cell(stability.map(|s| s.mean_value)),
            ),
        )?;
        Ok(point)
    };

    'episodes: while progress.env_steps < total {
        if until.is_some_and(|u| progress.env_steps >= u) {
            break;
        }
        let reset = plant.reset(
            Some(episode_seed(spec.train.seed, progress.episodes)),
            &ResetOptions::default(),
        )?;
        let (mut observation, mut episode_return, mut length) = (reset.observation, 0.0, 0u64);
        let mut time = reset.info.time;
        let episode_steps =
            spec.train
                .episode_steps(progress.episodes, plant.spec().dt, plant.spec().max_steps)
                as u64;
        loop {
            let fraction = progress.env_steps as f64 / total as f64;
            let cut = length + 1 >= episode_steps;
            let (step, _) = explore_step(agent.as_mut(), plant, &observation, time, fraction, cut)?;
            progress.env_steps += 1;
            length += 1;
            episode_return += step.reward;
            progress.wall_seconds = wall_before + session_start.elapsed().as_secs_f64();
            let rate = (agent.updates() - updates_before) as f64
                / session_start.elapsed().as_secs_f64().max(1e-9);
            let ended = step.terminated || step.truncated;
            if ended {
                progress.episodes += 1;
                dir.append(
                    "episodes.csv",
                    &format!(
                        "{},{},{},{}",
                        progress.episodes, progress.env_steps, episode_return, length
                    ),
                )?;
            }
            observer.step(&progress, ended.then_some(episode_return), rate);
            if progress.env_steps >= progress.next_eval || progress.env_steps == total {
                let point = evaluate_now(agent.as_mut(), &progress, eval_plant)?;
                if let Some(score) = spec.train.keep_best.score(&point)
                    && progress.best.is_none_or(|(_, best)| score > best)
                {
                    progress.best = Some((point.env_steps, score));
                    save_to(&dir.best_pending(), agent.as_ref(), &progress)?;
                }
                observer.evaluated(&point);
                last = Some(point);
                progress.next_eval += spec.train.eval_every;
            }
            if progress.env_steps == total && !ended {
                // The budget ends mid-episode: the final checkpoint is taken here. (Extending
                // the budget on --resume then starts a new episode: the plant's state is not
                // saved.)
                write_checkpoint(agent.as_ref(), &progress)?;
                break 'episodes;
            }
            if ended {
                break;
            }
            observation = step.observation;
            time = step.info.time;
        }
        let stopping =
            progress.env_steps >= total || until.is_some_and(|u| progress.env_steps >= u);
        if progress.env_steps >= progress.next_checkpoint || stopping {
            while progress.next_checkpoint <= progress.env_steps {
                progress.next_checkpoint += spec.train.checkpoint_every;
            }
            write_checkpoint(agent.as_ref(), &progress)?;
        }
    }
    Ok(TrainOutcome {
        finished: progress.env_steps >= total,
        progress,
        last,
    })
}

/// `table` with plant `plant`'s training defaults for `algo` on top (none for a plant without
/// a file).
pub(crate) fn with_plant_training(
    mut table: toml::Table,
    plant: &str,
    algo: Algo,
) -> Result<toml::Table> {
    let mut defaults = crate::plant::training_defaults(plant)?;
    defaults
        .retain(|name, _| name == algo.section() || ALGORITHMS.iter().all(|e| e.section != name));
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

/// A trained policy's spec and Lyapunov function, as its checkpoint holds them.
pub struct Trained {
    /// The spec it was trained with.
    pub spec: TrainSpec,
    /// Its Lyapunov function (MTLHRL variants with the constraint).
    pub lyapunov: Option<crate::learn::lyapunov::NeuralLyapunov>,
}

/// A controller by name for `plant`: a reference or baseline controller (`reference`, `pd`,
/// `zero`, `random`, ...) or a trained policy (`checkpoint:DIR`, with what it was trained with;
/// it must have been trained on this plant).
pub fn load_controller(
    name: &str,
    plant: &dyn Plant,
    controllers: &ControllerConfig,
) -> Result<(Box<dyn Controller>, Option<Trained>)> {
    let Some(dir) = name.strip_prefix("checkpoint:") else {
        return Ok((control::build_controller(name, plant, controllers)?, None));
    };
    let (policy, trained) = load_policy(Path::new(dir))?;
    let id = &plant.spec().id;
    if &trained.spec.plant != id {
        return Err(Error::Config(format!(
            "{dir} was trained on {}, not {id}",
            trained.spec.plant
        )));
    }
    Ok((policy, Some(trained)))
}

/// The greedy policy of a checkpoint directory (a run's `checkpoint/` or `best/`), or of a run
/// directory: its `best/` when it kept one (`train.keep_best`), else its `checkpoint/`; with
/// the spec it was trained with and its Lyapunov function if it has one.
pub fn load_policy(dir: &Path) -> Result<(Box<dyn Controller>, Trained)> {
    let dir = if dir.join(crate::learn::checkpoint::STATE_FILE).is_file() {
        dir.to_path_buf()
    } else if dir.join("best").is_dir() {
        dir.join("best")
    } else {
        dir.join("checkpoint")
    };
    policy_of(&dir, load_state(&dir)?)
}

/// The greedy policy of checkpoint `dir` while its training process may be writing it (the
/// service's runs): nothing is recovered (that is the writer's job, and a recovery would undo
/// its swap), and a read that a swap overlapped, seen by the sidecar's modification time, is
/// read again. Returns the time of the checkpoint it read.
pub fn load_live_policy(
    dir: &Path,
) -> Result<(Box<dyn Controller>, Trained, std::time::SystemTime)> {
    let stamp = || {
        std::fs::metadata(dir.join(crate::learn::checkpoint::STATE_FILE))
            .and_then(|m| m.modified())
            .ok()
    };
    // The swap is two renames; a second covers it many times over.
    for _ in 0..50 {
        if let Some(before) = stamp() {
            let loaded = crate::learn::checkpoint::read_state(dir).and_then(|s| policy_of(dir, s));
            if stamp() == Some(before) {
                let (policy, trained) = loaded?;
                return Ok((policy, trained, before));
            }
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    Err(Error::Conflict(format!(
        "{} has no checkpoint to read now (none written yet, or one being written)",
        dir.display()
    )))
}

/// The policy a checkpoint's sidecar `state` describes, its networks read from `dir`.
fn policy_of(dir: &Path, state: CheckpointState) -> Result<(Box<dyn Controller>, Trained)> {
    let dir = dir.to_path_buf();
    let table: toml::Table = state
        .config
        .parse()
        .map_err(|e| Error::Config(format!("{}: config: {e}", dir.display())))?;
    let spec = TrainSpec::from_table(state.algo, &state.plant, &table)?;
    let plant = crate::plant::build_plant(&spec.plant, &spec.plant_table)?;
    let (policy, lyapunov) =
        spec.algorithm
            .policy(plant.as_ref(), &spec.controller, &dir, state.agent)?;
    Ok((policy, Trained { spec, lyapunov }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{from_table, section, to_table};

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
    fn the_documented_training_file_is_the_defaults() {
        let file: toml::Table = include_str!("../../configs/train.toml").parse().unwrap();
        check::<TrainConfig>(&file, "train");
        check::<SacConfig>(&file, "sac");
        check::<DdpgConfig>(&file, "ddpg");
        check::<PpoConfig>(&file, "ppo");
        check::<MtlhrlConfig>(&file, "mtlhrl");
    }

    #[test]
    fn a_curve_reads_its_columns_by_name_and_leaves_out_evaluations_without_a_value() {
        let dir = std::env::temp_dir().join(format!("mtlhrl-read-curve-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(
            dir.join("curve.csv"),
            format!("{CURVE_HEADER}\n5000,5,1,-5.3,,5.3,1.2,0,24.5,,,\n10000,10,2,-3.0,0.9,3.0,0.6,0,56.9,,,\n"),
        )
        .unwrap();
        assert_eq!(
            read_curve(&dir, "iae").unwrap(),
            vec![[5000.0, 24.5, 5.3], [10000.0, 56.9, 3.0]]
        );
        assert_eq!(
            read_curve(&dir, "normalized_return").unwrap(),
            vec![[10000.0, 56.9, 0.9]]
        );
        assert!(read_curve(&dir, "lyapunov_satisfied").is_err());
        std::fs::remove_dir_all(&dir).unwrap();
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
    fn a_new_run_takes_its_plants_training_defaults_for_its_own_algorithm_only() {
        let plants = crate::plant::PLANTS
            .iter()
            .filter(|p| p.training_defaults.is_some());
        for plant in plants.map(|p| p.id) {
            let file = crate::plant::training_defaults(plant).unwrap();
            for entry in ALGORITHMS {
                let request = TrainRequest {
                    algo: Some(entry.algo),
                    plant: Some(plant.to_string()),
                    ..Default::default()
                };
                // Every key of the file is one the typed spec knows (from_table refuses others).
                let (spec, _) = request.resolve().unwrap();
                let effective = spec.table().unwrap();
                for (name, keys) in &file {
                    if ALGORITHMS.iter().any(|e| e.section == name) && name != entry.section {
                        continue;
                    }
                    assert_holds(
                        &effective[name.as_str()],
                        keys,
                        &format!("{plant}, {}: {name}", entry.name),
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
