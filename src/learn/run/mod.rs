//! The training loop (`mtlhrl train`): one plant, one agent, stepped one transition at a time;
//! evaluations with the K-seed protocol on a separate plant, a learning-curve CSV, an episode
//! log, a progress bar, and atomic checkpoints from which `--resume` continues bit for bit.
//!
//! Checkpoints are taken at episode boundaries only (the plant's own state never needs saving):
//! every `checkpoint_every` env steps the next episode end writes one, and `until` stops a run
//! at the first episode end at or after that many env steps, with a checkpoint. Training
//! episode k is reset with seed `1_000_000 (seed + 1) + k`, disjoint from the evaluation seeds
//! 0..K-1.

pub mod dir;
pub mod policy;
pub mod spec;
pub mod state;

use std::path::Path;
use std::time::Instant;

use crate::control::{self, Controller};
use crate::error::{Error, Result, io_at};
use crate::eval::protocol::{EvalConfig, evaluate_seeds};
use crate::learn::agent::{Agent, explore_step};
use crate::learn::checkpoint::{load_state, save_state, write_atomically};
use crate::plant::{Plant, ResetOptions};

pub use dir::{CurvePoint, RunDir, read_curve};
pub use policy::{Trained, load_controller, load_live_policy, load_policy};
pub use spec::{KeepBest, TrainConfig, TrainRequest, TrainSpec};
pub use state::{CheckpointState, ProgressState};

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
    let mut run = if resume {
        Session::resume(spec, plant, dir, config_text, observer)?
    } else {
        Session::start(spec, plant, eval_plant, dir, config_text)?
    };
    let total = spec.train.total_steps;
    let stopping = |progress: &ProgressState| {
        progress.env_steps >= total || until.is_some_and(|u| progress.env_steps >= u)
    };
    let mut last = None;
    while !stopping(&run.progress) {
        if run.episode(plant, eval_plant, observer, &mut last)? == EpisodeEnd::Budget {
            break;
        }
        let progress = &mut run.progress;
        if progress.env_steps >= progress.next_checkpoint || stopping(progress) {
            while progress.next_checkpoint <= progress.env_steps {
                progress.next_checkpoint += spec.train.checkpoint_every;
            }
            run.checkpoint()?;
        }
    }
    Ok(TrainOutcome {
        finished: run.progress.env_steps >= total,
        progress: run.progress,
        last,
    })
}

/// How a training episode ended.
#[derive(PartialEq)]
enum EpisodeEnd {
    /// The plant ended it (terminated, or truncated at its horizon or the episode's length).
    Plant,
    /// The budget ran out mid-episode; the run's final checkpoint is written.
    Budget,
}

/// One session of a run: its agent and counters, and what its checkpoints record.
struct Session<'a> {
    spec: &'a TrainSpec,
    dir: &'a RunDir,
    /// The effective config, as `config.toml` and the checkpoints hold it.
    config_text: String,
    /// The matmul kernels of the machines that trained the run, in the order they joined it.
    kernels: Vec<String>,
    agent: Box<dyn Agent>,
    progress: ProgressState,
    started: Instant,
    /// Wall seconds and updates of the sessions before this one.
    wall_before: f64,
    updates_before: u64,
}

impl<'a> Session<'a> {
    fn new(
        (spec, dir, config_text): (&'a TrainSpec, &'a RunDir, String),
        kernels: Vec<String>,
        agent: Box<dyn Agent>,
        progress: ProgressState,
    ) -> Self {
        Self {
            wall_before: progress.wall_seconds,
            updates_before: agent.updates(),
            started: Instant::now(),
            spec,
            dir,
            config_text,
            kernels,
            agent,
            progress,
        }
    }

    /// A new run in `dir`, which must hold none: its anchors measured, a fresh agent.
    fn start(
        spec: &'a TrainSpec,
        plant: &mut dyn Plant,
        eval_plant: &mut dyn Plant,
        dir: &'a RunDir,
        config_text: String,
    ) -> Result<Self> {
        if dir.checkpoint().exists() {
            return Err(Error::Config(format!(
                "{} already holds a run: --resume it, or choose another --out",
                dir.root.display()
            )));
        }
        dir.write_config(&config_text)?;
        dir.keep_logs_until(0)?;
        // Left by a run stopped before its first checkpoint.
        dir.discard_pending_best()?;
        let progress = ProgressState {
            next_eval: spec.train.eval_every,
            next_checkpoint: spec.train.checkpoint_every,
            anchors: anchors(spec, eval_plant)?,
            ..Default::default()
        };
        let kernels = vec![crate::learn::matmul_kernel().to_string()];
        let agent = spec.new_agent(plant)?;
        Ok(Self::new(
            (spec, dir, config_text),
            kernels,
            agent,
            progress,
        ))
    }

    /// The run in `dir` from its checkpoint, which must be of `spec` (only the budget may
    /// differ); what the run wrote after the checkpoint is dropped.
    fn resume(
        spec: &'a TrainSpec,
        plant: &mut dyn Plant,
        dir: &'a RunDir,
        config_text: String,
        observer: &mut dyn Observer,
    ) -> Result<Self> {
        let state: CheckpointState = load_state(&dir.checkpoint())?;
        state.matches(spec.algo, &spec.plant)?;
        let differences = spec.differences_from(&state.config)?;
        if !differences.is_empty() {
            return Err(Error::Config(format!(
                "the checkpoint's config differs from this run's at {}; only train.total_steps may change on --resume",
                differences.join(", ")
            )));
        }
        dir.write_config(&config_text)?;
        let agent =
            spec.algorithm
                .load_agent(plant, &spec.controller, &dir.checkpoint(), state.agent)?;
        dir.keep_logs_until(state.progress.env_steps)?;
        dir.settle_pending_best(state.progress.best)?;
        let kernel = crate::learn::matmul_kernel();
        let mut kernels = state.kernels;
        if !kernels.is_empty() && !kernels.iter().any(|k| k == kernel) {
            observer.note(&format!(
                "note: the checkpoint was trained with the {} matmul kernel, this machine has the {kernel}: the run goes on, but not bit for bit as it would have there",
                kernels.join(" and ")
            ));
        }
        if !kernels.iter().any(|k| k == kernel) {
            kernels.push(kernel.to_string());
        }
        Ok(Self::new(
            (spec, dir, config_text),
            kernels,
            agent,
            state.progress,
        ))
    }

    /// Writes the agent and the counters as a checkpoint in `target`, atomically.
    fn save_to(&self, target: &Path) -> Result<()> {
        write_atomically(target, |staging| {
            let state = CheckpointState {
                algo: self.spec.algo,
                plant: self.spec.plant.clone(),
                config: self.config_text.clone(),
                progress: self.progress.clone(),
                agent: self.agent.save(staging)?,
                kernels: self.kernels.clone(),
            };
            save_state(&state, staging)
        })
    }

    /// The run's checkpoint, and the best policy found since the last one moved to `best/`.
    fn checkpoint(&self) -> Result<()> {
        self.save_to(&self.dir.checkpoint())?;
        self.dir.promote_best()
    }

    /// One training episode (seeded by its index), with the evaluations that fall due in it.
    fn episode(
        &mut self,
        plant: &mut dyn Plant,
        eval_plant: &mut dyn Plant,
        observer: &mut dyn Observer,
        last: &mut Option<CurvePoint>,
    ) -> Result<EpisodeEnd> {
        let (spec, total) = (self.spec, self.spec.train.total_steps);
        let seed = episode_seed(spec.train.seed, self.progress.episodes);
        let reset = plant.reset(Some(seed), &ResetOptions::default())?;
        let (mut observation, mut time) = (reset.observation, reset.info.time);
        let (mut episode_return, mut length) = (0.0, 0u64);
        let (dt, max_steps) = (plant.spec().dt, plant.spec().max_steps);
        let episode_steps =
            spec.train
                .episode_steps(self.progress.episodes, dt, max_steps) as u64;
        loop {
            let fraction = self.progress.env_steps as f64 / total as f64;
            let cut = length + 1 >= episode_steps;
            let (step, _) = explore_step(
                self.agent.as_mut(),
                plant,
                &observation,
                time,
                fraction,
                cut,
            )?;
            self.progress.env_steps += 1;
            length += 1;
            episode_return += step.reward;
            let elapsed = self.started.elapsed().as_secs_f64();
            self.progress.wall_seconds = self.wall_before + elapsed;
            let rate = (self.agent.updates() - self.updates_before) as f64 / elapsed.max(1e-9);
            let ended = step.terminated || step.truncated;
            if ended {
                self.progress.episodes += 1;
                self.dir
                    .append_episode(&self.progress, episode_return, length)?;
            }
            observer.step(&self.progress, ended.then_some(episode_return), rate);
            if self.progress.env_steps >= self.progress.next_eval
                || self.progress.env_steps == total
            {
                let point = self.evaluate(eval_plant)?;
                observer.evaluated(&point);
                *last = Some(point);
                self.progress.next_eval += spec.train.eval_every;
            }
            if self.progress.env_steps == total && !ended {
                // The budget ends mid-episode: the final checkpoint is taken here. (Extending
                // the budget on --resume then starts a new episode: the plant's state is not
                // saved.)
                self.checkpoint()?;
                return Ok(EpisodeEnd::Budget);
            }
            if ended {
                return Ok(EpisodeEnd::Plant);
            }
            observation = step.observation;
            time = step.info.time;
        }
    }

    /// Evaluates the greedy policy on the in-training evaluations' seeds, adds the point to
    /// the learning curve, and keeps the policy as the pending best when it is
    /// (`train.keep_best`).
    fn evaluate(&mut self, eval_plant: &mut dyn Plant) -> Result<CurvePoint> {
        let spec = self.spec;
        let mut policy = self.agent.policy()?;
        let (report, _) = evaluate_seeds(
            eval_plant,
            policy.as_mut(),
            spec.algo.name(),
            &spec.eval_config(),
            spec.train.eval_seed_range(),
        )?;
        let eval_return = report.mean.episode_return;
        let point = CurvePoint {
            env_steps: self.progress.env_steps,
            episodes: self.progress.episodes,
            updates: self.agent.updates(),
            eval_return,
            normalized_return: self
                .progress
                .anchors
                .map(|(random, reference)| (eval_return - random) / (reference - random)),
            iae: report.mean.iae,
            ise: report.mean.ise,
            diverged: report.diverged,
            wall_seconds: self.progress.wall_seconds,
            stability: self.agent.diagnostics()?,
        };
        self.dir.append_curve(&point)?;
        if let Some(score) = spec.train.keep_best.score(&point)
            && self.progress.best.is_none_or(|(_, best)| score > best)
        {
            self.progress.best = Some((point.env_steps, score));
            self.save_to(&self.dir.best_pending())?;
        }
        Ok(point)
    }
}
