//! `mtlhrl curves`: training runs' learning curves side by side, against env steps and wall time.

use std::path::PathBuf;

use anyhow::Result;
use mtlhrl::eval::plot::{log10_curves, plot_learning_curves};
use mtlhrl::learn::run::read_curve;

/// Options of `mtlhrl curves`.
#[derive(clap::Args)]
pub struct CurvesArgs {
    /// Training run directories (each with its curve.csv); each is one line, labelled by its
    /// directory name.
    #[arg(required = true)]
    runs: Vec<PathBuf>,
    /// The curve.csv column to plot: iae, ise, eval_return, normalized_return, diverged,
    /// lyapunov_satisfied, multiplier, mean_lyapunov.
    #[arg(long, default_value = "iae")]
    y: String,
    /// Plot log10 of the values (runs that differ by orders of magnitude).
    #[arg(long)]
    log_y: bool,
    /// Output directory (curves.png, curves.svg).
    #[arg(long)]
    out: PathBuf,
}

/// Reads every run's curve, then draws them.
pub fn run(args: &CurvesArgs) -> Result<()> {
    let curves = args
        .runs
        .iter()
        .map(|dir| {
            let label = dir
                .file_name()
                .map_or_else(|| dir.display().to_string(), |n| n.to_string_lossy().into());
            Ok((label, read_curve(dir, &args.y)?))
        })
        .collect::<Result<Vec<_>>>()?;
    if args.log_y {
        let label = format!("log10({})", args.y);
        plot_learning_curves(&args.out, "curves", &label, &log10_curves(&curves)?)?;
    } else {
        plot_learning_curves(&args.out, "curves", &args.y, &curves)?;
    }
    for ext in ["png", "svg"] {
        println!("wrote {}", args.out.join(format!("curves.{ext}")).display());
    }
    Ok(())
}
