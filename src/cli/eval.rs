//! `mtlhrl eval`: a controller or a trained policy over K seeds, with the paper's indices.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use mtlhrl::eval::paired::PairedComparison;
use mtlhrl::eval::plot::plot_evaluation;
use mtlhrl::eval::prediction::{OuPrediction, predict_hyperchaos_reference};
use mtlhrl::eval::protocol::evaluate;
use mtlhrl::eval::report::{self, EvalOutput};
use mtlhrl::eval::run::RunConfig;
use mtlhrl::learn::run::load_controller;
use mtlhrl::plant::hyperchaos;

use super::{ConfigArgs, Format, RemoteArgs};

/// Options of `mtlhrl eval`.
#[derive(clap::Args)]
pub struct EvalArgs {
    #[command(flatten)]
    config: ConfigArgs,
    /// Controller: reference, feedback_lqr, computed_torque, pd, zero, random (see `mtlhrl
    /// plants`), checkpoint:DIR (a policy `mtlhrl train` wrote), or run:ID (a run of the
    /// service at --remote: the service evaluates its latest checkpoint).
    #[arg(long, default_value = "reference")]
    controller: String,
    /// Number of seeds (0..N-1); overrides eval.seeds.
    #[arg(long)]
    seeds: Option<usize>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// Write figures (PNG and SVG) into this directory.
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Write the first seed's trajectory to this CSV file (t, tracked states, references,
    /// errors, actions, disturbed).
    #[arg(long, value_name = "FILE")]
    trajectory: Option<PathBuf>,
    #[command(flatten)]
    remote: RemoteArgs,
    /// Add the analytic Ornstein–Uhlenbeck prediction of IAE, ISE and the stationary spread
    /// (reference controller on hyperchaos8d).
    #[arg(long)]
    predict: bool,
    /// Also evaluate this controller (the names of --controller) on the same seeds, and report
    /// IAE, ISE and energy minus its, seed by seed (the seeds share their noise): mean ±
    /// standard error, and whether it lies more than 2 standard errors below or above 0.
    #[arg(long, value_name = "CONTROLLER")]
    against: Option<String>,
}

/// The OU prediction, with `--predict` (it exists for hyperchaos8d's reference controller).
fn prediction(args: &EvalArgs, run: &RunConfig) -> Result<Option<OuPrediction>> {
    if !args.predict {
        return Ok(None);
    }
    if args.config.plant != hyperchaos::ID || args.controller != "reference" {
        bail!("--predict applies to --plant hyperchaos8d --controller reference");
    }
    Ok(Some(predict_hyperchaos_reference(
        &mtlhrl::config::from_table(&run.plant_table)?,
        &run.controller.feedback_lqr,
    )?))
}

/// Prints a report in the chosen format.
fn print_report(args: &EvalArgs, output: &EvalOutput<'_>) -> Result<()> {
    match args.format {
        Format::Table => {
            print!("{}", report::table(output.report, output.prediction));
            if let Some(paired) = output.paired {
                print!("{}", paired.table());
            }
        }
        Format::Csv => print!("{}", report::csv(output.report)),
        Format::Json => println!("{}", serde_json::to_string_pretty(output)?),
    }
    Ok(())
}

/// `--controller run:ID`: the service at --remote evaluates the run's policy.
fn run_on_service(args: &EvalArgs, run: &str) -> Result<()> {
    let Some(url) = args.remote.remote.as_deref() else {
        bail!("--controller run:{run} names a run of a `mtlhrl serve`: give --remote URL");
    };
    if args.config.run.config.is_some()
        || args.plot.is_some()
        || args.trajectory.is_some()
        || args.predict
        || args.against.is_some()
        || args.config.run.print_config
    {
        bail!(
            "with --controller run:ID only --plant, --seeds, --training-defaults, --set, --scenario and --format apply"
        );
    }
    let mut body = serde_json::json!({
        "plant": args.config.plant,
        "controller": args.controller,
        "config": args.config.run.members(&args.config.plant)?,
    });
    if let Some(seeds) = args.seeds {
        body["seeds"] = seeds.into();
    }
    if args.config.training_defaults {
        body["training_defaults"] = true.into();
    }
    let result =
        mtlhrl::client::RemoteRuns::new(url, args.remote.token.clone())?.evaluate(&body)?;
    let report: mtlhrl::eval::protocol::EvalReport =
        serde_json::from_value(result.clone()).context("reading the service's report")?;
    let config: toml::Table =
        serde_json::from_value(result["config"].clone()).context("reading the report's config")?;
    print_report(
        args,
        &EvalOutput {
            report: &report,
            prediction: None,
            paired: None,
            config: &config,
        },
    )
}

/// Evaluates and prints the report; writes the figures with `--plot`.
pub fn run(args: &EvalArgs) -> Result<()> {
    if let Some(run) = args.controller.strip_prefix("run:") {
        return run_on_service(args, run);
    }
    let run = args.config.load(args.seeds)?;
    if args.config.run.print_config {
        print!("{}", run.toml()?);
        return Ok(());
    }
    if args.against.is_some() {
        if args.format == Format::Csv {
            bail!("--against reports in --format table or json");
        }
        PairedComparison::check_seeds(run.eval.seeds)?;
    }
    let id = &args.config.plant;
    let mut plant = args.remote.plant(id, &run.plant_table)?;
    let (mut controller, _) = load_controller(&args.controller, plant.as_ref(), &run.controller)?;
    // The compared controller is loaded before anything runs, so a bad name costs nothing.
    let mut against = match &args.against {
        Some(name) => Some((
            name,
            load_controller(name, plant.as_ref(), &run.controller)
                .with_context(|| format!("--against {name}"))?
                .0,
        )),
        None => None,
    };
    let (report, trajectories) = evaluate(
        plant.as_mut(),
        controller.as_mut(),
        &args.controller,
        &run.eval,
    )?;
    let paired = match against.as_mut() {
        Some((name, law)) => Some(PairedComparison::against(
            &report,
            plant.as_mut(),
            law.as_mut(),
            name,
            &run.eval,
        )?),
        None => None,
    };
    let prediction = prediction(args, &run)?;
    print_report(
        args,
        &EvalOutput {
            report: &report,
            prediction: prediction.as_ref(),
            paired: paired.as_ref(),
            config: &run.table,
        },
    )?;
    if let Some(path) = &args.trajectory {
        let first = trajectories.first().context("no trajectory to write")?;
        std::fs::write(path, first.to_csv())
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    if let Some(dir) = &args.plot {
        for path in plot_evaluation(dir, &report.plant, &report.controller, &trajectories)? {
            eprintln!("wrote {path}");
        }
    }
    Ok(())
}
