//! `mtlhrl train`: a training run with a progress bar, or the continuation of one.

use std::path::PathBuf;

use anyhow::{Context, Result};
use mtlhrl::learn::agent::Algo;
use mtlhrl::learn::run::{
    CurvePoint, Observer, ProgressState, RunDir, TrainOutcome, TrainRequest, TrainSpec,
};

use super::{OverrideArgs, RemoteArgs};

/// Options of `mtlhrl train`.
#[derive(clap::Args)]
pub struct TrainArgs {
    /// The algorithm.
    #[arg(long, value_enum, required_unless_present = "resume")]
    algo: Option<Algo>,
    /// Plant id (see `mtlhrl plants`).
    #[arg(long, required_unless_present = "resume")]
    plant: Option<String>,
    #[command(flatten)]
    run: OverrideArgs,
    /// Output directory (config.toml, curve.csv, episodes.csv, train.log, checkpoint/).
    #[arg(long, conflicts_with = "resume")]
    out: Option<PathBuf>,
    /// Seed of the networks, the exploration and the training episodes (train.seed).
    #[arg(long)]
    seed: Option<u64>,
    /// Continue the run in DIR from its checkpoint, bit for bit (only --set total_steps=N may
    /// change its config).
    #[arg(long, value_name = "DIR")]
    resume: Option<PathBuf>,
    /// Stop at the first episode end at or after this many env steps, with a checkpoint.
    #[arg(long, value_name = "STEPS")]
    until: Option<u64>,
    #[command(flatten)]
    remote: RemoteArgs,
}

/// Trains (or prints the effective config), then says where the run stands.
pub fn run(args: TrainArgs) -> Result<()> {
    let overrides = match (&args.plant, &args.run.scenario.scenario) {
        (Some(plant), _) => args.run.overrides(plant)?,
        (None, Some(_)) => anyhow::bail!("--scenario: a resumed run keeps its own plant"),
        (None, None) => args.run.overrides.clone(),
    };
    let request = TrainRequest {
        algo: args.algo,
        plant: args.plant,
        config: args.run.config,
        overrides,
        seed: args.seed,
        out: args.out,
        resume: args.resume,
    };
    let (spec, out) = request.resolve()?;
    if args.run.print_config {
        // Its output is the whole work here (`mtlhrl train ... --print-config | head`).
        super::quiet_on_closed_pipe();
        print!(
            "{}",
            toml::to_string(&spec.table()?).context("serializing the config")?
        );
        return Ok(());
    }
    let mut plant = args.remote.plant(&spec.plant, &spec.plant_table)?;
    let mut eval_plant = mtlhrl::plant::build_plant(&spec.plant, &spec.plant_table)?;
    let mut progress = Progress::new(spec.train.total_steps, out.join("train.log"))?;
    let dir = RunDir { root: out.clone() };
    let outcome = mtlhrl::learn::run::train(
        &spec,
        plant.as_mut(),
        eval_plant.as_mut(),
        &dir,
        request.resume.is_some(),
        args.until,
        &mut progress,
    )?;
    progress.bar.finish_and_clear();
    say_where_it_stands(&outcome, &spec, &out);
    Ok(())
}

/// The run's end on stderr: finished or stopped, its counters, the last evaluation and the
/// best one kept (`train.keep_best`).
fn say_where_it_stands(outcome: &TrainOutcome, spec: &TrainSpec, out: &std::path::Path) {
    let state = if outcome.finished {
        "finished"
    } else {
        "stopped (resume with --resume)"
    };
    let p = &outcome.progress;
    eprintln!(
        "{state} after {} env steps, {} episodes, {:.1} s; run in {}",
        p.env_steps,
        p.episodes,
        p.wall_seconds,
        out.display()
    );
    if let Some(last) = &outcome.last {
        eprintln!(
            "last evaluation: return {:.3}, IAE {:.4}, ISE {:.4} over {} seeds",
            last.eval_return, last.iae, last.ise, spec.train.eval_seeds
        );
    }
    if let Some((steps, score)) = p.best {
        eprintln!(
            "best evaluation: {} at {steps} env steps; its policy in {}",
            spec.train.keep_best.describe(score),
            out.join("best").display()
        );
    }
}

/// The training progress on stderr: a bar with the episode return, the last evaluation's IAE,
/// and updates/s; a line per evaluation (and per note), also appended to `train.log`.
struct Progress {
    bar: indicatif::ProgressBar,
    log: PathBuf,
    last_return: Option<f64>,
    last_iae: Option<f64>,
}

impl Progress {
    fn new(total_steps: u64, log: PathBuf) -> Result<Self> {
        let style = indicatif::ProgressStyle::with_template(
            "{elapsed_precise} [{bar:30}] {pos}/{len} env steps, {per_sec} | {msg}",
        )
        .context("progress style")?
        .progress_chars("=> ");
        Ok(Self {
            bar: indicatif::ProgressBar::new(total_steps).with_style(style),
            log,
            last_return: None,
            last_iae: None,
        })
    }

    /// Appends `line` to `train.log`, warning on the bar where it cannot.
    fn append(&self, line: &str) {
        let appended = std::fs::OpenOptions::new()
            .append(true)
            .create(true)
            .open(&self.log)
            .and_then(|mut f| std::io::Write::write_all(&mut f, format!("{line}\n").as_bytes()));
        if let Err(e) = appended {
            self.bar
                .println(format!("warning: cannot write {}: {e}", self.log.display()));
        }
    }
}

impl Observer for Progress {
    fn step(
        &mut self,
        progress: &ProgressState,
        episode_return: Option<f64>,
        updates_per_second: f64,
    ) {
        self.last_return = episode_return.or(self.last_return);
        self.bar.set_position(progress.env_steps);
        if progress.env_steps.is_multiple_of(100) || episode_return.is_some() {
            let show = |v: Option<f64>| v.map_or_else(|| "-".to_string(), |v| format!("{v:.2}"));
            self.bar.set_message(format!(
                "episode {} return {} | eval IAE {} | {updates_per_second:.0} updates/s",
                progress.episodes,
                show(self.last_return),
                show(self.last_iae)
            ));
        }
    }

    fn evaluated(&mut self, point: &CurvePoint) {
        self.last_iae = Some(point.iae);
        let normalized = point
            .normalized_return
            .map_or_else(String::new, |n| format!(" (normalized {n:.3})"));
        let line = format!(
            "env_steps {} episodes {} updates {}: eval return {:.3}{normalized}, IAE {:.4}, ISE {:.4}, diverged {}, {:.1} s",
            point.env_steps,
            point.episodes,
            point.updates,
            point.eval_return,
            point.iae,
            point.ise,
            point.diverged,
            point.wall_seconds
        );
        self.bar.println(&line);
        self.append(&line);
    }

    fn note(&mut self, line: &str) {
        // On stderr even without a terminal, where the bar hides its own lines.
        self.bar.suspend(|| eprintln!("{line}"));
        self.append(line);
    }
}
