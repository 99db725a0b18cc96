//! `mtlhrl plants`: the plants, their specs, the shipped robots, and the controllers.

use anyhow::Result;

use super::Format;

/// Options of `mtlhrl plants`.
#[derive(clap::Args)]
pub struct PlantsArgs {
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
}

/// Prints every plant's spec at its default config.
pub fn run(args: &PlantsArgs) -> Result<()> {
    let specs = mtlhrl::plant::default_specs()?;
    if args.format == Format::Json {
        println!("{}", serde_json::to_string_pretty(&specs)?);
        return Ok(());
    }
    println!(
        "{:<14} {:>5} {:>6} {:>7} {:>8} {:>8}  description",
        "plant", "obs", "action", "dt", "substeps", "horizon"
    );
    for s in &specs {
        println!(
            "{:<14} {:>5} {:>6} {:>7} {:>8} {:>8}  {}",
            s.id,
            s.observation_space.dim(),
            s.action_space.dim(),
            s.dt,
            s.substeps,
            s.horizon,
            s.description
        );
    }
    println!("\nrobots for `--plant arm --set plant.robot=NAME` (GET /v1/robots, docs/robots.md):");
    for robot in mtlhrl::plant::arm::robots::ROBOTS {
        let arm = robot.description(&Default::default())?;
        println!(
            "  {:<10} {} joints  {}",
            robot.name,
            arm.dof(),
            robot.description
        );
    }
    println!("\ncontrollers for `mtlhrl eval --controller`:");
    for entry in mtlhrl::control::CONTROLLERS {
        println!("  {:<15} {}", entry.name, entry.description);
    }
    Ok(())
}
