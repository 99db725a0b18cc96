//! `mtlhrl runs`: the training runs of a running `mtlhrl serve`, from the command line.

use std::time::Duration;

use anyhow::{Context, Result, bail};
use mtlhrl::client::RemoteRuns;
use serde_json::Value;

/// Options of `mtlhrl runs`.
#[derive(clap::Args)]
pub struct RunsArgs {
    #[command(subcommand)]
    command: RunsCommand,
    /// The service.
    #[arg(
        long,
        value_name = "URL",
        default_value = "http://127.0.0.1:8000",
        global = true
    )]
    remote: String,
    /// Bearer token of the service.
    #[arg(long, env = "MTLHRL_TOKEN", global = true)]
    token: Option<String>,
}

#[derive(clap::Subcommand)]
enum RunsCommand {
    /// Submit a training run (what `mtlhrl train` takes); prints it as JSON.
    Submit {
        /// The algorithm (`mtlhrl train --algo`'s names).
        #[arg(long)]
        algo: String,
        /// Plant id.
        #[arg(long)]
        plant: String,
        /// The run's seed.
        #[arg(long)]
        seed: Option<u64>,
        /// The env-step budget (the plant's training default when absent).
        #[arg(long)]
        total_steps: Option<u64>,
        /// Override a config key, e.g. `--set sac.batch_size=128` (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        overrides: Vec<String>,
        #[command(flatten)]
        scenario: super::ScenarioArg,
        /// Then follow it with a progress bar until it ends.
        #[arg(long)]
        watch: bool,
    },
    /// The runs, one line each.
    List {
        /// Only the runs with this status (queued, running, finished, failed, stopped).
        #[arg(long)]
        status: Option<String>,
    },
    /// One run as JSON (status, progress, effective config).
    Show {
        /// Run id.
        id: String,
    },
    /// A progress bar until the run ends; exits non-zero unless it finished.
    Watch {
        /// Run id.
        id: String,
    },
    /// Stop a queued or running run (its checkpoint is kept).
    Stop {
        /// Run id.
        id: String,
    },
    /// Queue a stopped, failed or finished run again from its checkpoint.
    Resume {
        /// Run id.
        id: String,
        /// A larger env-step budget (a finished run needs one).
        #[arg(long)]
        total_steps: Option<u64>,
    },
    /// Stop a run and remove its files.
    Delete {
        /// Run id.
        id: String,
    },
}

fn print_json(value: &Value) -> Result<()> {
    println!("{}", serde_json::to_string_pretty(value)?);
    Ok(())
}

/// Runs the subcommand.
pub fn run(args: RunsArgs) -> Result<()> {
    let runs = RemoteRuns::new(&args.remote, args.token)?;
    match args.command {
        RunsCommand::Submit {
            algo,
            plant,
            seed,
            total_steps,
            overrides,
            scenario,
            watch: follow,
        } => {
            let config: serde_json::Map<String, Value> = scenario
                .before(&plant, &overrides)?
                .iter()
                .map(|o| super::override_member(o))
                .collect::<Result<_>>()?;
            let mut body = serde_json::json!({"algo": algo, "plant": plant, "config": config});
            if let Some(seed) = seed {
                body["seed"] = seed.into();
            }
            if let Some(steps) = total_steps {
                body["total_steps"] = steps.into();
            }
            let run = runs.submit(&body)?;
            if follow {
                let id = run["run_id"].as_str().context("the reply's run_id")?;
                eprintln!("submitted {id}");
                return watch(&runs, id);
            }
            print_json(&run)
        }
        RunsCommand::List { status } => {
            let list = runs.list(status.as_deref())?;
            println!(
                "{:<10} {:<10} {:<22} {:<13} {:>6} {:>23} {:>10}",
                "run", "status", "algo", "plant", "seed", "env steps", "last IAE"
            );
            for run in list["runs"].as_array().into_iter().flatten() {
                let progress = &run["progress"];
                println!(
                    "{:<10} {:<10} {:<22} {:<13} {:>6} {:>23} {:>10}",
                    run["run_id"].as_str().unwrap_or("?"),
                    run["status"].as_str().unwrap_or("?"),
                    run["algo"].as_str().unwrap_or("?"),
                    run["plant"].as_str().unwrap_or("?"),
                    run["seed"],
                    format!("{} / {}", progress["env_steps"], run["total_steps"]),
                    progress["last_iae"]
                        .as_f64()
                        .map_or_else(|| "-".to_string(), |v| format!("{v:.4}")),
                );
            }
            Ok(())
        }
        RunsCommand::Show { id } => print_json(&runs.get(&id)?),
        RunsCommand::Watch { id } => watch(&runs, &id),
        RunsCommand::Stop { id } => print_json(&runs.stop(&id)?),
        RunsCommand::Resume { id, total_steps } => print_json(&runs.resume(&id, total_steps)?),
        RunsCommand::Delete { id } => {
            runs.delete(&id)?;
            eprintln!("deleted {id}");
            Ok(())
        }
    }
}

/// Polls the run twice a second with a progress bar until it ends.
fn watch(runs: &RemoteRuns, id: &str) -> Result<()> {
    let style = indicatif::ProgressStyle::with_template(
        "{elapsed_precise} [{bar:30}] {pos}/{len} env steps | {msg}",
    )?
    .progress_chars("=> ");
    let bar = indicatif::ProgressBar::new(0).with_style(style);
    loop {
        let run = runs.get(id)?;
        let progress = &run["progress"];
        bar.set_length(run["total_steps"].as_u64().unwrap_or(0));
        bar.set_position(progress["env_steps"].as_u64().unwrap_or(0));
        let iae = progress["last_iae"]
            .as_f64()
            .map_or_else(|| "-".to_string(), |v| format!("{v:.4}"));
        let status = run["status"].as_str().unwrap_or("?").to_string();
        bar.set_message(format!("{id} {status} | eval IAE {iae}"));
        match status.as_str() {
            "queued" | "running" => std::thread::sleep(Duration::from_millis(500)),
            "finished" => {
                bar.finish();
                eprintln!(
                    "{id} finished: {} env steps, last IAE {iae}",
                    progress["env_steps"]
                );
                return Ok(());
            }
            other => {
                bar.abandon();
                let error = run["error"].as_str().unwrap_or("");
                bail!("{id} is {other} {error}");
            }
        }
    }
}
