//! `mtlhrl stability`: Monte-Carlo E[V(e_t)] against the Lyapunov bound.

use std::path::PathBuf;

use anyhow::{Context, Result};
use mtlhrl::learn::run::load_controller;
use mtlhrl::learn::stability::{Certificate, stability, write_stability};

use super::ConfigArgs;

/// Options of `mtlhrl stability`.
#[derive(clap::Args)]
pub struct StabilityArgs {
    #[command(flatten)]
    config: ConfigArgs,
    /// Controller: checkpoint:DIR (V from the checkpoint when it has one), or reference, zero,
    /// random (V = a quadratic e^T P e, see --quadratic).
    #[arg(long, default_value = "reference")]
    controller: String,
    /// V where the controller has no neural one: e^T P e with A_cl^T P + P A_cl = -I for the
    /// closed loop of the LQR of the plant's linearization (lqr), or for the controller's own
    /// linear closed loop (own-loop: a model-based law's; refused for a controller with none in
    /// closed form, such as a trained policy).
    #[arg(long, value_enum, default_value_t = Quadratic::Lqr)]
    quadratic: Quadratic,
    /// Monte-Carlo paths (seeds 0..N-1).
    #[arg(long, default_value_t = 200)]
    paths: usize,
    /// Check LV + alpha V <= beta at every this-many-th visited state.
    #[arg(long, default_value_t = 10)]
    stride: usize,
    /// alpha of the bound; default: the checkpoint's mtlhrl.decay_rate, 0.1 (the paper's) without one.
    #[arg(long)]
    decay_rate: Option<f64>,
    /// beta of the bound; default: the checkpoint's mtlhrl.bound (hyperchaos8d's training
    /// defaults: 0.05), 0.01 (the paper's) without one.
    #[arg(long)]
    bound: Option<f64>,
    /// Output directory (stability.csv, stability.json, stability.png, stability.svg).
    #[arg(long)]
    out: PathBuf,
}

/// The closed loop whose quadratic stands in for a V the controller lacks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Quadratic {
    /// The LQR's: one yardstick for every controller.
    Lqr,
    /// The controller's own linear closed loop.
    OwnLoop,
}

/// Runs the paths, prints the summary, writes the files.
pub fn run(args: &StabilityArgs) -> Result<()> {
    let run = args.config.load(None)?;
    if args.config.run.print_config {
        print!("{}", run.toml()?);
        return Ok(());
    }
    let mut plant = mtlhrl::plant::build_plant(&args.config.plant, &run.plant_table)?;
    let (mut controller, trained) =
        load_controller(&args.controller, plant.as_ref(), &run.controller)?;
    let own_loop = match args.quadratic {
        Quadratic::Lqr => None,
        Quadratic::OwnLoop => Some(controller.linear_closed_loop().with_context(|| {
            format!(
                "--quadratic own-loop: the controller {} reports no linear closed loop (use \
                 --quadratic lqr)",
                args.controller
            )
        })?),
    };
    let (certificate, constraint) = Certificate::of(trained, plant.dynamics().as_ref(), own_loop)?;
    let rates = (
        args.decay_rate.unwrap_or(constraint.decay_rate),
        args.bound.unwrap_or(constraint.bound),
    );
    let (points, mut summary) = stability(
        plant.as_mut(),
        controller.as_mut(),
        &certificate,
        rates,
        args.paths,
        args.stride,
    )?;
    summary.controller = args.controller.clone();
    let written = write_stability(&args.out, &points, &summary)?;
    println!("{}", serde_json::to_string_pretty(&summary)?);
    for path in written {
        eprintln!("wrote {path}");
    }
    Ok(())
}
