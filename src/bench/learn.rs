//! `mtlhrl bench learn`: gradient updates per second of each agent at the paper's network size
//! (3 x 256) and a small one (2 x 64), batch 256, obs and action dimension 8 (hyperchaos8d),
//! next to the same updates in PyTorch on one thread (`benches/torch_updates.py`); and the
//! env-steps/s of the whole training loop.

use std::time::Instant;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::learn::agent::Algo;
use crate::learn::agent::{Agent, Transition};
use crate::learn::algorithms::ALGORITHMS;
use crate::learn::run::spec::with_plant_training;
use crate::learn::run::{Observer, RunDir, TrainSpec};
use crate::learn::{ddpg::DDPG, ppo::PPO, sac::SAC};
use crate::plant::Plant;

/// One figure of the update benchmark.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct UpdateRate {
    /// Algorithm.
    pub algo: String,
    /// Hidden layers, "depth x width".
    pub size: String,
    /// Gradient updates timed.
    pub updates: u64,
    /// Updates per second: updates over the time they took together.
    pub updates_per_second: f64,
    /// One over the median, over blocks of [`block_length`] consecutive updates, of an update's mean
    /// time in the block: what the update costs when nothing else on the machine interferes (a
    /// shared VM's hiccups only ever slow an update down, and they would move the mean by tens
    /// of percent from run to run).
    pub median_updates_per_second: f64,
    /// The median, over the turns of [`update_rates`], of this algorithm's mean time per update
    /// in its block over SAC's in the same turn: what an update costs in SAC updates (None
    /// without SAC in the benchmark).
    pub cost_to_sac: Option<f64>,
}

/// The least common multiple of `a` and `b`.
fn lcm(a: u64, b: u64) -> u64 {
    let (mut x, mut y) = (a, b);
    while y != 0 {
        (x, y) = (y, x % y);
    }
    a / x * b
}

/// Updates per block of the median figure: work done every few updates (MTLHRL's high level
/// every `high_period` steps and its constraint every `lyapunov_period`-th update) counts in
/// full in each block's mean and as often in every block, the block being a multiple of 20 and
/// of both periods (80 on hyperchaos8d's training defaults: 10 and 16); a PPO call (a whole
/// update phase) is a block.
fn block_length(spec: &TrainSpec) -> u64 {
    spec.algorithm.update_periods().into_iter().fold(20, lcm)
}

/// The algorithm section an override sets, if it names one (`mtlhrl.kl_limit=0.1` → mtlhrl).
fn algorithm_section(item: &str) -> Option<&'static str> {
    let section = item.split(['.', '=']).next()?.trim();
    ALGORITHMS
        .iter()
        .map(|a| a.section())
        .find(|s| *s == section)
}

/// The overrides that apply to `algo`: those of its own section and of the shared ones
/// (`plant`, `train`, ...), so that `--set mtlhrl.x=...` tunes MTLHRL beside an untouched SAC.
fn overrides_for(algo: Algo, overrides: &[String]) -> Vec<String> {
    overrides
        .iter()
        .filter(|item| algorithm_section(item).is_none_or(|s| s == algo.section()))
        .cloned()
        .collect()
}

/// Refuses an override of an algorithm section that none of `algos` reads (it would be
/// silently dropped).
fn check_overrides(algos: &[Algo], overrides: &[String]) -> Result<()> {
    match overrides.iter().find(|item| {
        algorithm_section(item).is_some_and(|s| algos.iter().all(|a| a.section() != s))
    }) {
        Some(item) => Err(Error::Config(format!(
            "--set '{item}' applies to none of the benchmarked algorithms"
        ))),
        None => Ok(()),
    }
}

/// The sizes benchmarked: (label, depth, width).
pub const SIZES: [(&str, usize, usize); 2] = [("2x64", 2, 64), ("3x256", 3, 256)];

/// The spec of the update benchmark: hyperchaos8d's training defaults (what `mtlhrl train
/// --plant hyperchaos8d` runs), networks `depth x width`, batch (PPO: minibatch) 256, learning
/// from the first full batch, DDPG's actor updated every step (as the PyTorch script), then
/// the caller's `overrides` that apply to `algo` ([`overrides_for`]).
fn bench_spec(algo: Algo, depth: usize, width: usize, overrides: &[String]) -> Result<TrainSpec> {
    let name = algo.section();
    let plant = crate::plant::hyperchaos::ID;
    let mut table = with_plant_training(crate::plant::load_config(plant, None)?, plant, algo)?;
    let mut ours = vec![];
    for net in ["actor", "critic"] {
        ours.push(format!("{name}.{net}.width={width}"));
        ours.push(format!("{name}.{net}.depth={depth}"));
    }
    if algo == PPO {
        ours.push("ppo.rollout_steps=2048".into());
        ours.push("ppo.minibatches=8".into());
    } else {
        ours.push(format!("{name}.batch_size=256"));
        ours.push(format!("{name}.learning_starts=256"));
    }
    if name == "mtlhrl" {
        // Pretraining V happens once, before learning, and during the critics' burn-in the
        // actors stand still: the cost timed is the steady state's, every actor stepping (as
        // SAC's), both levels learning from the first timed update (the high level starts once
        // it holds high_batch_size = 64 segments of high_period = 10 steps).
        ours.push("mtlhrl.pretrain.steps=0".into());
        ours.push("mtlhrl.actor_delay=0".into());
        ours.push("mtlhrl.learning_starts=640".into());
    }
    if algo == DDPG {
        ours.push("ddpg.policy_frequency=1".into());
    }
    ours.extend(overrides_for(algo, overrides));
    crate::config::apply_overrides(&mut table, &ours)?;
    TrainSpec::from_table(algo, plant, &table)
}

/// One agent fed with its own plant's transitions under its exploring policy (random ones
/// would do for the networks' cost, but MTLHRL's trust region backtracks on them: its KL per
/// actor step reached 7.5 on random transitions, against a median of 5e-5 and a maximum of
/// 0.007 in an arm5dof training run), timed while it updates.
struct UpdateTimer {
    plant: Box<dyn Plant>,
    agent: Box<dyn Agent>,
    observation: Vec<f64>,
    time: f64,
    episode: u64,
}

impl UpdateTimer {
    fn new(spec: &TrainSpec) -> Result<Self> {
        let mut plant = crate::plant::build_plant(&spec.plant, &spec.plant_table)?;
        let agent = spec.new_agent(plant.as_ref())?;
        let reset = plant.reset(Some(0), &Default::default())?;
        Ok(Self {
            plant,
            agent,
            observation: reset.observation,
            time: reset.info.time,
            episode: 0,
        })
    }

    /// Steps on until the agent has made at least `updates` updates; returns the seconds its
    /// updating calls took (acting, the plant and the calls that only store are not timed) and
    /// the updates they made.
    fn run(&mut self, updates: u64) -> Result<(f64, u64)> {
        let (mut seconds, mut made) = (0.0, 0);
        while made < updates {
            let action = self.agent.act(&self.observation, self.time, true)?;
            let step = self.plant.step(&action)?;
            let applied = step.info.applied_action.clone().unwrap_or(action);
            let transition = Transition::of(&self.observation, self.time, &applied, &step);
            let before = self.agent.updates();
            let start = Instant::now();
            self.agent.observe(&transition, 0.5)?;
            let elapsed = start.elapsed().as_secs_f64();
            let new = self.agent.updates() - before;
            if new > 0 {
                seconds += elapsed;
                made += new;
            }
            if step.terminated || step.truncated {
                self.episode += 1;
                let reset = self.plant.reset(Some(self.episode), &Default::default())?;
                (self.observation, self.time) = (reset.observation, reset.info.time);
            } else {
                (self.observation, self.time) = (step.observation, step.info.time);
            }
        }
        Ok((seconds, made))
    }
}

/// Updates per second of each of `algos` at `depth x width`, over at least `updates` updates
/// each. The algorithms take turns, a block of updates each (a multiple of every one's
/// [`block_length`]), so that the machine's slower and faster minutes fall on all of them
/// alike; with SAC among them, each one's cost per update is also given relative to SAC's in
/// the same turns.
pub fn update_rates(
    algos: &[Algo],
    depth: usize,
    width: usize,
    updates: u64,
    overrides: &[String],
) -> Result<Vec<UpdateRate>> {
    let specs = algos
        .iter()
        .map(|&algo| bench_spec(algo, depth, width, overrides))
        .collect::<Result<Vec<_>>>()?;
    let block = specs.iter().map(block_length).fold(1, lcm);
    let mut timers = specs
        .iter()
        .map(UpdateTimer::new)
        .collect::<Result<Vec<_>>>()?;
    // The first updating call warms caches and allocators up.
    for timer in &mut timers {
        timer.run(1)?;
    }
    // Per algorithm: the mean seconds per update of each of its blocks, and the totals.
    let mut blocks = vec![Vec::new(); algos.len()];
    let mut totals = vec![(0.0, 0u64); algos.len()];
    while totals.iter().any(|&(_, made)| made < updates) {
        for (i, timer) in timers.iter_mut().enumerate() {
            let (seconds, made) = timer.run(block)?;
            blocks[i].push(seconds / made as f64);
            totals[i] = (totals[i].0 + seconds, totals[i].1 + made);
        }
    }
    let sac = algos.iter().position(|&a| a == SAC);
    Ok(algos
        .iter()
        .enumerate()
        .map(|(i, algo)| UpdateRate {
            algo: algo.name().into(),
            size: format!("{depth}x{width}"),
            updates: totals[i].1,
            updates_per_second: totals[i].1 as f64 / totals[i].0,
            median_updates_per_second: median(&blocks[i]).map_or(f64::NAN, |t| 1.0 / t),
            cost_to_sac: sac.and_then(|s| {
                let turns: Vec<f64> = blocks[i]
                    .iter()
                    .zip(&blocks[s])
                    .map(|(a, b)| a / b)
                    .collect();
                median(&turns)
            }),
        })
        .collect())
}

struct Quiet;

impl Observer for Quiet {
    fn step(&mut self, _: &crate::learn::run::ProgressState, _: Option<f64>, _: f64) {}
    fn evaluated(&mut self, _: &crate::learn::run::CurvePoint) {}
    fn note(&mut self, _: &str) {}
}

/// Env-steps/s of the whole training loop (act, plant step, observe and learn, CSV logging) of
/// `algo` with hyperchaos8d's training defaults (its default networks) for `steps` env steps,
/// learning from the first full batch, then `overrides`. Returns (env steps/s, updates/s).
pub fn loop_rate(algo: Algo, steps: u64, overrides: &[String]) -> Result<(f64, f64)> {
    let name = algo.section();
    let plant = crate::plant::hyperchaos::ID;
    let mut table = with_plant_training(crate::plant::load_config(plant, None)?, plant, algo)?;
    let mut ours = vec![
        format!("train.total_steps={steps}"),
        format!("train.eval_every={}", steps * 10),
        format!("train.checkpoint_every={}", steps * 10),
    ];
    if algo != PPO {
        ours.push(format!("{name}.learning_starts=256"));
    }
    ours.extend(overrides_for(algo, overrides));
    crate::config::apply_overrides(&mut table, &ours)?;
    let spec = TrainSpec::from_table(algo, plant, &table)?;
    let mut plant = crate::plant::build_plant(&spec.plant, &spec.plant_table)?;
    let mut eval_plant = crate::plant::build_plant(&spec.plant, &spec.plant_table)?;
    let root =
        std::env::temp_dir().join(format!("mtlhrl-bench-loop-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    let dir = RunDir { root: root.clone() };
    let start = Instant::now();
    let outcome = crate::learn::run::train(
        &spec,
        plant.as_mut(),
        eval_plant.as_mut(),
        &dir,
        false,
        None,
        &mut Quiet,
    );
    let seconds = start.elapsed().as_secs_f64();
    let _ = std::fs::remove_dir_all(&root);
    let outcome = outcome?;
    let updates = outcome.last.map_or(0, |p| p.updates);
    Ok((
        outcome.progress.env_steps as f64 / seconds,
        updates as f64 / seconds,
    ))
}

/// The algorithms `benches/torch_updates.py` writes.
const TORCH_ALGOS: [Algo; 3] = [SAC, DDPG, PPO];

/// Every round's figures of one algorithm at one size.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Comparison {
    /// Algorithm.
    pub algo: String,
    /// Hidden layers, "depth x width".
    pub size: String,
    /// mtlhrl's median updates/s (see [`UpdateRate`]), one per round.
    pub mtlhrl: Vec<f64>,
    /// PyTorch's median updates/s of the same update, written as CleanRL writes it, one per
    /// round (empty without a Python to run).
    pub torch: Vec<f64>,
    /// PyTorch's median updates/s with the critics frozen during the actor step (SAC, DDPG),
    /// one per round: the stricter reference.
    pub torch_frozen: Vec<f64>,
    /// An update's cost in SAC updates (see [`UpdateRate::cost_to_sac`]), one per round (empty
    /// without SAC in the benchmark).
    pub cost_to_sac: Vec<f64>,
}

/// A reference's figure and mtlhrl's ratio to it over the rounds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RatioSummary {
    /// The reference's median updates/s.
    pub reference: f64,
    /// The median of the rounds' ratios.
    pub median: f64,
    /// The smallest and largest of the rounds' ratios.
    pub range: (f64, f64),
}

impl Comparison {
    /// mtlhrl over `reference`, round by round (each pair measured back to back, so the
    /// machine's slower and faster minutes largely cancel in the ratio).
    pub fn ratios(&self, reference: &[f64]) -> Vec<f64> {
        self.mtlhrl
            .iter()
            .zip(reference)
            .map(|(ours, theirs)| ours / theirs)
            .collect()
    }

    /// The summary of [`Self::ratios`] against `reference`; None without reference figures.
    pub fn ratio_summary(&self, reference: &[f64]) -> Option<RatioSummary> {
        let (median_ratio, range) = median_range(&self.ratios(reference))?;
        Some(RatioSummary {
            reference: median(reference)?,
            median: median_ratio,
            range,
        })
    }
}

/// The median of `values` with their smallest and largest; None when empty.
fn median_range(values: &[f64]) -> Option<(f64, (f64, f64))> {
    let range = values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(*v), hi.max(*v))
        });
    Some((median(values)?, range))
}

/// The median of `values` (the upper one of an even count); None when empty.
pub fn median(values: &[f64]) -> Option<f64> {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted.get(sorted.len() / 2).copied()
}

/// `rounds` rounds, each PyTorch's updates (when `python` is given, for the algorithms it
/// writes) and then mtlhrl's ([`update_rates`]: the algorithms in turns at each size),
/// `updates` timed per algorithm and size; `progress` hears each round's start.
pub fn compare(
    algos: &[Algo],
    updates: u64,
    rounds: u64,
    python: Option<&str>,
    overrides: &[String],
    mut progress: impl FnMut(u64),
) -> Result<Vec<Comparison>> {
    let mut rows: Vec<Comparison> = algos
        .iter()
        .flat_map(|algo| {
            SIZES.iter().map(|(label, _, _)| Comparison {
                algo: algo.name().into(),
                size: (*label).into(),
                mtlhrl: vec![],
                torch: vec![],
                torch_frozen: vec![],
                cost_to_sac: vec![],
            })
        })
        .collect();
    let torch_algos: Vec<&str> = algos
        .iter()
        .filter(|a| TORCH_ALGOS.contains(a))
        .map(|a| a.name())
        .collect();
    for round in 0..rounds.max(1) {
        progress(round);
        let torch = match python {
            Some(python) if !torch_algos.is_empty() => {
                Some(torch_rates(python, updates, &torch_algos)?)
            }
            _ => None,
        };
        for (s, (label, depth, width)) in SIZES.into_iter().enumerate() {
            let rates = update_rates(algos, depth, width, updates, overrides)?;
            for (a, (algo, rate)) in algos.iter().zip(rates).enumerate() {
                let row = &mut rows[a * SIZES.len() + s];
                row.mtlhrl.push(rate.median_updates_per_second);
                row.cost_to_sac.extend(rate.cost_to_sac);
                let figure = |name: &str| {
                    torch.as_ref().and_then(|t| {
                        t["median_updates_per_second"][format!("{name}/{label}")].as_f64()
                    })
                };
                row.torch.extend(figure(algo.name()));
                row.torch_frozen
                    .extend(figure(&format!("{}-frozen", algo.name())));
            }
        }
    }
    Ok(rows)
}

/// Runs `benches/torch_updates.py` with `python` for `algos` and returns its figures by
/// "algo/size".
pub fn torch_rates(python: &str, updates: u64, algos: &[&str]) -> Result<serde_json::Value> {
    let script = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/torch_updates.py");
    let out = std::process::Command::new(python)
        .arg(&script)
        .args(["--updates", &updates.to_string()])
        .args(["--algos", &algos.join(",")])
        .output()
        .map_err(|e| crate::error::io_on(format!("cannot run {python} {}", script.display()), e))?;
    if !out.status.success() {
        return Err(crate::Error::Io(format!(
            "{} failed: {}",
            script.display(),
            String::from_utf8_lossy(&out.stderr)
        )));
    }
    serde_json::from_slice(&out.stdout).map_err(|e| Error::Io(format!("{}: {e}", script.display())))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learn::mtlhrl;

    #[test]
    fn ratios_pair_rounds_and_summaries_take_medians() {
        let row = Comparison {
            algo: "sac".into(),
            size: "3x256".into(),
            mtlhrl: vec![60.0, 40.0, 66.0],
            torch: vec![50.0, 32.0, 44.0],
            torch_frozen: vec![],
            cost_to_sac: vec![],
        };
        // Round by round: 1.2, 1.25, 1.5 — not the ratio of the medians (60 / 44 = 1.36).
        assert_eq!(row.ratios(&row.torch), vec![1.2, 1.25, 1.5]);
        let summary = row.ratio_summary(&row.torch).unwrap();
        assert_eq!(summary.reference, 44.0);
        assert_eq!(summary.median, 1.25);
        assert_eq!(summary.range, (1.2, 1.5));
        assert_eq!(row.ratio_summary(&row.torch_frozen), None);
        // An even count takes the upper middle value.
        assert_eq!(median(&[3.0, 1.0, 4.0, 2.0]), Some(3.0));
        assert_eq!(median(&[]), None);
    }

    #[test]
    fn an_algorithm_takes_its_own_and_the_shared_overrides_and_a_stray_one_is_refused() {
        let overrides: Vec<String> = [
            "mtlhrl.initial_multiplier=0",
            "sac.tau=0.01",
            "plant.dt=0.01",
        ]
        .map(String::from)
        .into();
        assert_eq!(
            overrides_for(SAC, &overrides),
            ["sac.tau=0.01", "plant.dt=0.01"]
        );
        // The variants read [mtlhrl].
        assert_eq!(
            overrides_for(mtlhrl::STLHRL, &overrides),
            ["mtlhrl.initial_multiplier=0", "plant.dt=0.01"]
        );
        assert!(check_overrides(&[SAC, mtlhrl::MTLHRL], &overrides).is_ok());
        let refused = check_overrides(&[mtlhrl::MTLHRL], &overrides)
            .unwrap_err()
            .to_string();
        assert!(
            refused.contains("'sac.tau=0.01' applies to none"),
            "{refused}"
        );
    }

    #[test]
    fn algorithms_take_turns_in_whole_blocks_and_costs_are_in_sac_updates() {
        let rates = update_rates(&[mtlhrl::MTLHRL, SAC], 2, 64, 100, &[]).unwrap();
        // Turns of one block of 80 (hyperchaos8d's MTLHRL block) each until both made 100:
        // two turns, 160 updates each.
        assert_eq!(rates[0].updates, 160);
        assert_eq!(rates[1].updates, 160);
        assert_eq!(rates[1].cost_to_sac, Some(1.0));
        let cost = rates[0].cost_to_sac.unwrap();
        assert!(cost.is_finite() && cost > 0.0, "{cost}");
        let alone = update_rates(&[DDPG], 2, 64, 10, &[]).unwrap();
        assert_eq!(alone[0].updates, 20);
        assert_eq!(alone[0].cost_to_sac, None);
    }

    #[test]
    fn a_block_holds_every_periodic_update_as_often_as_any_other() {
        let block = |algo, set: &[&str]| {
            let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
            block_length(&bench_spec(algo, 2, 64, &set).unwrap())
        };
        // hyperchaos8d's defaults: the high level every 10 steps, the constraint every 16th.
        assert_eq!(block(mtlhrl::MTLHRL, &[]), 80);
        assert_eq!(block(mtlhrl::MTLHRL, &["mtlhrl.lyapunov_period=1"]), 20);
        assert_eq!(block(mtlhrl::MTLHRL, &["mtlhrl.lyapunov_period=7"]), 140);
        assert_eq!(block(SAC, &[]), 20);
    }
}

/// What `mtlhrl bench learn` measures: every round's update rates next to PyTorch, and the
/// training loop's env-steps/s per algorithm.
#[derive(Clone, Debug, PartialEq)]
pub struct LearnReport {
    /// Updates timed per algorithm and size.
    pub updates_timed: u64,
    /// Every algorithm and size, every round.
    pub rounds: Vec<Comparison>,
    /// (algorithm, env-steps/s, updates/s) of the training loop.
    pub training_loop: Vec<(&'static str, f64, f64)>,
}

/// `rounds` rounds of [`compare`] and the training loop's rate over `loop_steps` env steps
/// (none for 0) for each of `algos`.
pub fn report(
    algos: &[Algo],
    updates: u64,
    rounds: u64,
    python: Option<&str>,
    loop_steps: u64,
    overrides: &[String],
    progress: impl FnMut(u64),
) -> Result<LearnReport> {
    check_overrides(algos, overrides)?;
    let comparisons = compare(algos, updates, rounds, python, overrides, progress)?;
    let mut training_loop = Vec::new();
    if loop_steps > 0 {
        for &algo in algos {
            let (steps, updates) = loop_rate(algo, loop_steps, overrides)?;
            training_loop.push((algo.name(), steps, updates));
        }
    }
    Ok(LearnReport {
        updates_timed: updates,
        rounds: comparisons,
        training_loop,
    })
}

impl LearnReport {
    /// The report as JSON (every round's figures).
    pub fn json(&self) -> serde_json::Value {
        serde_json::json!({
            "updates_timed": self.updates_timed,
            "rounds": self.rounds,
            "training_loop": self.training_loop.iter().map(|(a, s, u)| serde_json::json!(
                {"algo": a, "env_steps_per_second": s, "updates_per_second": u})).collect::<Vec<_>>(),
        })
    }

    /// The report as a table: medians over the rounds; a ratio is the median of the rounds'
    /// ratios, with its range.
    pub fn text(&self) -> String {
        let ratio = |row: &Comparison, reference: &[f64]| match row.ratio_summary(reference) {
            Some(r) => (
                format!("{:.1}", r.reference),
                format!("{:.2}x [{:.2}-{:.2}]", r.median, r.range.0, r.range.1),
            ),
            None => ("-".into(), "-".into()),
        };
        let mut out = format!(
            "{:<6} {:>6} {:>10} {:>10} {:>20} {:>10} {:>20} {:>20}\n",
            "algo",
            "size",
            "updates/s",
            "torch",
            "ratio [range]",
            "frozen",
            "ratio [range]",
            "cost/SAC [range]"
        );
        for row in &self.rounds {
            let (torch, vs_torch) = ratio(row, &row.torch);
            let (frozen, vs_frozen) = ratio(row, &row.torch_frozen);
            let ours = median(&row.mtlhrl).map_or_else(|| "-".into(), |m| format!("{m:.1}"));
            let cost = median_range(&row.cost_to_sac).map_or_else(
                || "-".into(),
                |(m, (lo, hi))| format!("{m:.2}x [{lo:.2}-{hi:.2}]"),
            );
            out += &format!(
                "{:<6} {:>6} {:>10} {:>10} {:>20} {:>10} {:>20} {:>20}\n",
                row.algo, row.size, ours, torch, vs_torch, frozen, vs_frozen, cost
            );
        }
        for (algo, steps, updates) in &self.training_loop {
            out += &format!(
                "training loop {algo} (default networks, hyperchaos8d): {steps:.0} env-steps/s, {updates:.1} updates/s\n"
            );
        }
        out
    }
}
