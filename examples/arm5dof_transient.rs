//! How much IAE any controller could take from arm5dof's warm start in its clipped transient:
//! a pattern search over a feedforward torque added to the warm start's law in the first
//! `--blocks` x `--block` control steps, on the noise-free plant, started from zero.
//!
//!     cargo run --release --example arm5dof_transient
//!
//! The arm's initial state and reference are fixed, so a time-indexed torque is a controller
//! like any other on this protocol (a learner sees the time through its observation's error
//! and its rate). The law (the training defaults' computed torque on its observer) still acts
//! every step and is told the torque applied. The objective is the noise-free IAE over the
//! first `--horizon` seconds, long enough that the law has taken over again. The torques found
//! are then evaluated on the protocol itself (noise on, 30 s, `--seeds` evaluation seeds),
//! paired against the law alone (measured in
//! docs/experiments/arm5dof-what-a-controller-could-take-from-the.md).

use anyhow::{Context, Result};
use clap::Parser;
use mtlhrl::control::{Controller, build_controller};
use mtlhrl::eval::metrics::Metrics;
use mtlhrl::eval::paired::PairedComparison;
use mtlhrl::eval::protocol::{evaluate, rollout};
use mtlhrl::eval::run::RunConfig;
use mtlhrl::plant::{BoxSpace, Plant, ResetOptions, build_plant};

/// Options.
#[derive(Parser)]
struct Args {
    /// Control steps each feedforward torque is held for.
    #[arg(long, default_value_t = 5)]
    block: usize,
    /// Number of blocks (the feedforward acts in the first block x blocks steps).
    #[arg(long, default_value_t = 20)]
    blocks: usize,
    /// Seconds of the noise-free objective.
    #[arg(long, default_value_t = 2.0)]
    horizon: f64,
    /// The search's first step, as a fraction of each joint's effort limit.
    #[arg(long, default_value_t = 0.2)]
    step: f64,
    /// Each feedforward torque's bound, as the same fraction (MTLHRL's residual spans
    /// `residual_scale` = 0.2 of it).
    #[arg(long, default_value_t = 1.0)]
    range: f64,
    /// The step it stops at, as the same fraction.
    #[arg(long, default_value_t = 1e-4)]
    tolerance: f64,
    /// The index the search minimizes: the protocol's IAE, or the ISE (what a learner paid the
    /// plant's default squared error cost minimizes).
    #[arg(long, default_value = "iae", value_parser = ["iae", "ise"])]
    index: String,
    /// Search on the noisy plant instead: the objective is the mean IAE over this many seeds
    /// (10 000 on), disjoint from the protocol's evaluation seeds (0 = the noise-free plant).
    #[arg(long, default_value_t = 0)]
    noisy: usize,
    /// Evaluation seeds of the protocol check.
    #[arg(long, default_value_t = 20)]
    seeds: usize,
}

/// The warm start's law plus a torque held per block of steps.
struct Feedforward {
    law: Box<dyn Controller>,
    torques: Vec<Vec<f64>>,
    block: usize,
    dt: f64,
    space: BoxSpace,
}

impl Controller for Feedforward {
    fn reset(&mut self, seed: u64) {
        self.law.reset(seed);
    }

    fn act(&mut self, observation: &[f64], time: f64) -> mtlhrl::Result<Vec<f64>> {
        let mut u = self.law.act(observation, time)?;
        let step = (time / self.dt).round() as usize;
        if let Some(extra) = self.torques.get(step / self.block) {
            for (i, (u, extra)) in u.iter_mut().zip(extra).enumerate() {
                *u = (*u + extra).clamp(self.space.low[i], self.space.high[i]);
            }
            self.law.applied(&u);
        }
        Ok(u)
    }
}

/// The effective config: the arm's plant file with the training defaults' warm start.
fn config(overrides: &[String]) -> Result<RunConfig> {
    Ok(RunConfig::load_with(
        "arm5dof", None, overrides, None, true,
    )?)
}

fn main() -> Result<()> {
    let args = Args::parse();
    let mut overrides = vec![format!("plant.horizon={}", args.horizon)];
    if args.noisy == 0 {
        overrides.extend(
            [
                "plant.process_noise_variance=0",
                "plant.actuator_noise_std=0",
                "plant.sensor_noise_variance=0",
            ]
            .map(String::from),
        );
    }
    let quiet = config(&overrides)?;
    let seeds: Vec<u64> = match args.noisy {
        0 => vec![0],
        n => (10_000..10_000 + n as u64).collect(),
    };
    let mut plant = build_plant("arm5dof", &quiet.plant_table)?;
    let spec = plant.spec().clone();
    let dim = spec.action_space.dim();
    let mut controller = Feedforward {
        law: build_controller("reference", plant.as_ref(), &quiet.controller)?,
        torques: vec![vec![0.0; dim]; args.blocks],
        block: args.block,
        dt: spec.dt,
        space: spec.action_space.clone(),
    };
    let settings = quiet.eval.metric_settings();
    let objective = |c: &mut Feedforward, plant: &mut dyn Plant| -> Result<f64> {
        let mut total = 0.0;
        for &seed in &seeds {
            let trajectory = rollout(plant, c, seed, &ResetOptions::default())?;
            let metrics = Metrics::of(&trajectory, &settings);
            total += if args.index == "ise" {
                metrics.ise
            } else {
                metrics.iae
            };
        }
        Ok(total / seeds.len() as f64)
    };
    let warm = objective(&mut controller, plant.as_mut())?;
    let mut best = warm;
    let (mut step, mut evaluations) = (args.step, 1usize);
    while step > args.tolerance {
        let mut improved = false;
        for k in 0..args.blocks {
            for i in 0..dim {
                for sign in [1.0, -1.0] {
                    let before = controller.torques[k][i];
                    let high = spec.action_space.high[i];
                    let trial =
                        (before + sign * step * high).clamp(-args.range * high, args.range * high);
                    if trial == before {
                        continue;
                    }
                    controller.torques[k][i] = trial;
                    let value = objective(&mut controller, plant.as_mut())?;
                    evaluations += 1;
                    if value < best - 1e-12 {
                        best = value;
                        improved = true;
                        break;
                    }
                    controller.torques[k][i] = before;
                }
            }
        }
        if !improved {
            step /= 2.0;
            eprintln!("step {step:.2e}: {best:.6} after {evaluations} evaluations");
        }
    }
    println!(
        "{} {} of the first {} s: warm start {warm:.6}; pattern search ({evaluations} \
         evaluations) {best:.6}; gain {:.6}",
        match args.noisy {
            0 => "noise-free".to_string(),
            n => format!("mean over {n} noisy seeds, the"),
        },
        args.index.to_uppercase(),
        args.horizon,
        warm - best
    );
    for (k, torques) in controller.torques.iter().enumerate() {
        let row: Vec<String> = torques.iter().map(|u| format!("{u:8.3}")).collect();
        println!(
            "steps {:3}-{:3}: {}",
            k * args.block,
            (k + 1) * args.block - 1,
            row.join(" ")
        );
    }

    // The same torques on the protocol: noise on, the plant file's horizon.
    let protocol = config(&[])?;
    let mut plant = build_plant("arm5dof", &protocol.plant_table)?;
    let mut eval = protocol.eval.clone();
    eval.seeds = args.seeds;
    PairedComparison::check_seeds(eval.seeds)?;
    controller.law = build_controller("reference", plant.as_ref(), &protocol.controller)?;
    let (report, _) = evaluate(plant.as_mut(), &mut controller, "feedforward", &eval)?;
    let mut law = build_controller("reference", plant.as_ref(), &protocol.controller)?;
    let paired =
        PairedComparison::against(&report, plant.as_mut(), law.as_mut(), "warm start", &eval)
            .context("the paired evaluation")?;
    println!("protocol, {} seeds: IAE {:.4}", eval.seeds, report.mean.iae);
    print!("{}", paired.table());
    Ok(())
}
