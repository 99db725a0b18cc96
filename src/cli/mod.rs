//! The `mtlhrl` command line: one file per subcommand, each its arguments and a call into the
//! library; the flags several subcommands share are declared once here.

mod bench;
mod curves;
mod eval;
mod plants;
mod reproduce;
mod runs;
mod serve;
mod stability;
mod train;

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand, ValueEnum};

/// Simulation, control and evaluation of the MTLHRL paper's stochastic plants.
#[derive(Parser)]
#[command(name = "mtlhrl", version, about, after_help = EXAMPLES)]
pub struct Cli {
    #[command(subcommand)]
    command: Commands,
}

const EXAMPLES: &str = "Examples:
  mtlhrl serve --bind 127.0.0.1:8000
  mtlhrl plants --format json
  mtlhrl eval --plant hyperchaos8d --controller reference --seeds 20 --format json --predict
  mtlhrl eval --plant hyperchaos8d --controller reference --set plant.process_noise_variance=0 --plot figures/
  mtlhrl eval --plant hyperchaos8d --controller reference --print-config > my.toml
  mtlhrl bench plant --plant hyperchaos8d --compare
  mtlhrl bench plant --plant arm5dof --compare --steps 20000
  mtlhrl bench service --compare
  mtlhrl train --algo sac --plant pendulum --set total_steps=20000 --out runs/sac-pendulum
  mtlhrl train --algo mtlhrl --plant arm5dof --until 10000 --out runs/mtlhrl-arm
  mtlhrl train --resume runs/sac-pendulum
  mtlhrl eval --plant pendulum --controller checkpoint:runs/sac-pendulum
  mtlhrl stability --plant arm5dof --controller checkpoint:runs/mtlhrl-arm --out stability/
  mtlhrl curves runs/mtlhrl-arm runs/ppo-arm --y iae --out figures/
  mtlhrl reproduce --out paper/ --jobs 2
  mtlhrl reproduce --out smoke/ --budget smoke --seeds 1";

#[derive(Subcommand)]
enum Commands {
    /// Serve the plants over HTTP/JSON (the main job): /v1/plants, /v1/envs, /v1/health,
    /// /metrics, /openapi.json.
    Serve(serve::ServeArgs),
    /// List the plants and their specs, and the controllers.
    Plants(plants::PlantsArgs),
    /// Print the service's OpenAPI document (what `GET /openapi.json` serves).
    Openapi,
    /// Train an agent (SAC, DDPG, PPO, MTLHRL, STLHRL or an MTLHRL ablation) on a plant:
    /// learning curve, checkpoints, bit-identical --resume.
    Train(train::TrainArgs),
    /// Evaluate a controller or a trained policy (checkpoint:DIR) over K seeds: IAE, ISE,
    /// energy, peak |u|, settling time, steady error.
    Eval(eval::EvalArgs),
    /// Stability evidence: Monte-Carlo E[V(e_t)] with a 95 % band against V(e0) exp(-alpha t) +
    /// beta / alpha, and the fraction of visited states with LV + alpha V <= beta.
    Stability(stability::StabilityArgs),
    /// Learning curves of training runs side by side: a curve.csv column against env steps
    /// and against wall time.
    Curves(curves::CurvesArgs),
    /// The paper's experiments from one command: every algorithm x plant x training seed
    /// trained, evaluated and examined for stability, with the model-based rows; tables
    /// (Markdown, CSV, JSON, LaTeX), figures and report.md; resumable.
    Reproduce(reproduce::ReproduceArgs),
    /// The training runs of a running `mtlhrl serve`: submit, list, show, watch, stop, resume,
    /// delete.
    Runs(runs::RunsArgs),
    /// Benchmarks.
    Bench {
        #[command(subcommand)]
        what: bench::BenchCommand,
    },
}

/// How a subcommand prints its result.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Format {
    Table,
    Json,
    Csv,
}

/// A run config's source and overrides.
#[derive(clap::Args)]
struct OverrideArgs {
    /// Config file (TOML: [plant], [controller], [eval], and for training [train] and the
    /// algorithm's section); default: the plant's built-in file and every default.
    #[arg(long)]
    config: Option<PathBuf>,
    /// Override a config key, e.g. `--set plant.dt=0.02`, `--set sac.batch_size=128`, or a
    /// bare [train] key `--set total_steps=20000` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    overrides: Vec<String>,
    #[command(flatten)]
    scenario: ScenarioArg,
    /// Print the effective config (every default filled in) as TOML and exit.
    #[arg(long)]
    print_config: bool,
}

impl OverrideArgs {
    /// The scenario's overrides (for `plant`), then the `--set`s.
    fn overrides(&self, plant: &str) -> Result<Vec<String>> {
        self.scenario.before(plant, &self.overrides)
    }

    /// The overrides as the JSON members `{"section.key": value}` the service's job routes
    /// take: each value read as `--set` reads it (a TOML literal, else a string).
    fn members(&self, plant: &str) -> Result<serde_json::Map<String, serde_json::Value>> {
        self.overrides(plant)?
            .iter()
            .map(|o| override_member(o))
            .collect()
    }
}

/// A named parameter-error scenario.
#[derive(clap::Args)]
struct ScenarioArg {
    /// A parameter-error scenario: a built-in name (arm-delay, hyperchaos8d-input-gain;
    /// configs/scenarios/) or a scenario file, its [plant] keys put before the --set overrides.
    #[arg(long, value_name = "NAME|FILE")]
    scenario: Option<String>,
}

impl ScenarioArg {
    /// The scenario named, if any.
    fn load(&self) -> Result<Option<mtlhrl::plant::scenario::Scenario>> {
        Ok(self
            .scenario
            .as_deref()
            .map(mtlhrl::plant::scenario::Scenario::named_or_file)
            .transpose()?)
    }

    /// The scenario's keys as `plant.KEY=VALUE` overrides (checked to be for `plant`), then
    /// `overrides`.
    fn before(&self, plant: &str, overrides: &[String]) -> Result<Vec<String>> {
        before_overrides(self.load()?.as_ref(), &[plant], overrides)
    }
}

/// `scenario`'s keys as `plant.KEY=VALUE` overrides (checked to be for every one of `plants`),
/// then `overrides`.
fn before_overrides(
    scenario: Option<&mtlhrl::plant::scenario::Scenario>,
    plants: &[&str],
    overrides: &[String],
) -> Result<Vec<String>> {
    let mut all = Vec::new();
    if let Some(scenario) = scenario {
        for plant in plants {
            scenario.check_plant(plant)?;
        }
        all = scenario.overrides();
    }
    all.extend_from_slice(overrides);
    Ok(all)
}

/// `KEY=VALUE` as a JSON member (see [`OverrideArgs::members`]).
fn override_member(item: &str) -> Result<(String, serde_json::Value)> {
    let (key, raw) = item
        .split_once('=')
        .with_context(|| format!("--set '{item}': expected key=value"))?;
    let value = mtlhrl::config::parse_value(raw.trim());
    Ok((key.trim().to_string(), serde_json::to_value(value)?))
}

/// The plant and its run config.
#[derive(clap::Args)]
struct ConfigArgs {
    /// Plant id (see `mtlhrl plants`).
    #[arg(long)]
    plant: String,
    #[command(flatten)]
    run: OverrideArgs,
    /// Put the plant's training defaults' [plant] and [controller] keys
    /// (configs/training/PLANT.toml) on top of the config, before --set: the reference is then
    /// the warm-start law of the training runs (its tuned gains).
    #[arg(long)]
    training_defaults: bool,
}

impl ConfigArgs {
    /// The effective config of an evaluation-style run.
    fn load(&self, seeds: Option<usize>) -> Result<mtlhrl::eval::run::RunConfig> {
        Ok(mtlhrl::eval::run::RunConfig::load_with(
            &self.plant,
            self.run.config.as_deref(),
            &self.run.overrides(&self.plant)?,
            seeds,
            self.training_defaults,
        )?)
    }
}

/// Where the plant runs: in process, or on a running `mtlhrl serve`.
#[derive(clap::Args)]
struct RemoteArgs {
    /// Use the plant of a running `mtlhrl serve` at this URL instead of one in process.
    #[arg(long, value_name = "URL")]
    remote: Option<String>,
    /// Bearer token for --remote.
    #[arg(long, env = "MTLHRL_TOKEN")]
    token: Option<String>,
}

impl RemoteArgs {
    /// Plant `id` with this effective `[plant]` table, where these flags say.
    fn plant(&self, id: &str, table: &toml::Table) -> Result<Box<dyn mtlhrl::plant::Plant>> {
        Ok(mtlhrl::client::plant_at(
            self.remote.as_deref(),
            self.token.clone(),
            id,
            table,
        )?)
    }
}

/// Lets a closed stdout end the process quietly, as it does any Unix filter (`mtlhrl plants |
/// head`), instead of a panic in `println!`. Only for the commands whose work is their output:
/// the service and the runs that write files keep Rust's default (a write error, not a signal).
fn quiet_on_closed_pipe() {
    #[cfg(unix)]
    // SAFETY: restoring a signal's default disposition at start-up, before any thread exists.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

/// Runs the subcommand.
pub fn run(cli: Cli) -> Result<()> {
    if matches!(
        cli.command,
        Commands::Plants(_) | Commands::Openapi | Commands::Eval(_) | Commands::Stability(_)
    ) {
        quiet_on_closed_pipe();
    }
    match cli.command {
        Commands::Serve(args) => serve::run(args),
        Commands::Plants(args) => plants::run(&args),
        Commands::Openapi => {
            println!("{}", mtlhrl::api::openapi().to_pretty_json()?);
            Ok(())
        }
        Commands::Train(args) => train::run(args),
        Commands::Eval(args) => eval::run(&args),
        Commands::Stability(args) => stability::run(&args),
        Commands::Curves(args) => curves::run(&args),
        Commands::Reproduce(args) => reproduce::run(&args),
        Commands::Runs(args) => runs::run(args),
        Commands::Bench { what } => bench::run(&what),
    }
}
