//! `mtlhrl bench`: plant, service, trainer and generator benchmarks, each next to its
//! reference implementation on the same machine.

use anyhow::Result;
use mtlhrl::bench::{self, CompareWith, generator, learn, service};
use mtlhrl::learn::agent::Algo;
use mtlhrl::learn::{ddpg::DDPG, ppo::PPO, sac::SAC};

use super::{ConfigArgs, Format};

/// The benchmarks.
#[derive(clap::Subcommand)]
pub enum BenchCommand {
    /// Control steps per second of a plant on one thread (holding the target's equilibrium action).
    Plant(BenchPlantArgs),
    /// HTTP round-trip p50/p99 of single-env steps and env-steps/s through a vector env
    /// (hyperchaos8d), and of the policy route (one observation, batches), optionally next to a
    /// Flask + Gymnasium server (gym-http-api pattern) and a Flask + PyTorch policy server.
    Service(BenchServiceArgs),
    /// Gradient updates/s of each agent at 2x64 and 3x256 (batch 256), optionally next to
    /// PyTorch on one thread, and env-steps/s of the whole training loop.
    Learn(BenchLearnArgs),
    /// Cost of one Lyapunov-loss step (V, LV, backward) per batch against the state dimension,
    /// exact trace and Hutchinson's estimate.
    Generator(BenchGeneratorArgs),
}

/// Runs the benchmark and prints its report.
pub fn run(command: &BenchCommand) -> Result<()> {
    match command {
        BenchCommand::Plant(args) => plant(args),
        BenchCommand::Service(args) => {
            let sizes = service::ServiceRun {
                steps: args.steps,
                num_envs: args.num_envs,
                vector_steps: args.vector_steps,
                compare_steps: args.compare_steps,
                policy: service::PolicyRun {
                    train_steps: args.policy_train_steps,
                    requests: args.policy_requests as usize,
                    batch_size: args.batch_size as usize,
                    batches: args.batches as usize,
                },
            };
            let report = service::report(sizes, args.compare.then_some(args.python.as_str()))?;
            print(args.format, &report, || report.text())
        }
        BenchCommand::Learn(args) => learn(args),
        BenchCommand::Generator(args) => {
            let rows = generator::costs(&args.dims, args.batch, args.probes, args.reps)?;
            print(args.format, &rows, || generator::table(&rows))
        }
    }
}

/// Prints `value` as JSON, or `text()` for a table.
fn print(
    format: Format,
    value: &impl serde::Serialize,
    text: impl FnOnce() -> String,
) -> Result<()> {
    match format {
        Format::Json => println!("{}", serde_json::to_string_pretty(value)?),
        Format::Table | Format::Csv => print!("{}", text()),
    }
    Ok(())
}

/// Options of `mtlhrl bench plant`.
#[derive(clap::Args)]
pub struct BenchPlantArgs {
    #[command(flatten)]
    config: ConfigArgs,
    /// Control steps per repetition.
    #[arg(long, default_value_t = 200_000)]
    steps: u64,
    /// Repetitions (best and median are reported).
    #[arg(long, default_value_t = 5)]
    repetitions: usize,
    /// Also run the plant's reference implementation in benches/ (NumPy for hyperchaos8d,
    /// MuJoCo for arm5dof) and report the ratios.
    #[arg(long)]
    compare: bool,
    /// Steps per repetition for the reference run.
    #[arg(long, default_value_t = 5_000)]
    compare_steps: u64,
    /// Python interpreter with the reference's packages (numpy; mujoco).
    #[arg(long, default_value = "python3")]
    python: String,
    /// Output format (table or json).
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
}

fn plant(args: &BenchPlantArgs) -> Result<()> {
    let run = args.config.load(None)?;
    if args.config.run.print_config {
        print!("{}", run.toml()?);
        return Ok(());
    }
    let compare = args.compare.then(|| CompareWith {
        python: &args.python,
        steps: args.compare_steps,
    });
    let report = bench::plant_report(
        &args.config.plant,
        &run.plant_table,
        args.steps,
        args.repetitions,
        compare,
    )?;
    print(args.format, &report, || report.text())
}

/// Options of `mtlhrl bench service`.
#[derive(clap::Args)]
pub struct BenchServiceArgs {
    /// Single-env steps timed.
    #[arg(long, default_value_t = 20_000)]
    steps: usize,
    /// Sub-envs of the vector figure.
    #[arg(long, default_value_t = 256)]
    num_envs: usize,
    /// Vector steps timed.
    #[arg(long, default_value_t = 400)]
    vector_steps: usize,
    /// Env steps of the short SAC and MTLHRL runs whose policies the policy route serves.
    #[arg(long, default_value_t = 2_000, value_parser = clap::value_parser!(u64).range(1..))]
    policy_train_steps: u64,
    /// Single-observation policy requests timed.
    #[arg(long, default_value_t = 5_000, value_parser = clap::value_parser!(u64).range(1..))]
    policy_requests: u64,
    /// Rows of each batch policy request.
    #[arg(long, default_value_t = 256, value_parser = clap::value_parser!(u64).range(1..=4096))]
    batch_size: u64,
    /// Batch policy requests timed.
    #[arg(long, default_value_t = 500, value_parser = clap::value_parser!(u64).range(1..))]
    batches: u64,
    /// Also run benches/flask_gym_server.py (needs flask, gymnasium, numpy) and
    /// benches/flask_torch_policy.py (flask, torch) and report the ratios.
    #[arg(long)]
    compare: bool,
    /// Single-env steps (and env steps of the vector figure) for the slower Flask run; also the
    /// Flask policy server's single requests (and ten times its batch requests).
    #[arg(long, default_value_t = 2_000)]
    compare_steps: usize,
    /// Python interpreter for --compare.
    #[arg(long, default_value = "python3")]
    python: String,
    /// Output format (table or json).
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
}

/// Options of `mtlhrl bench learn`.
#[derive(clap::Args)]
pub struct BenchLearnArgs {
    /// Algorithms (repeatable; SAC, DDPG and PPO when absent).
    #[arg(long, value_enum)]
    algo: Vec<Algo>,
    /// Updates timed per algorithm and size.
    #[arg(long, default_value_t = 400, value_parser = clap::value_parser!(u64).range(1..))]
    updates: u64,
    /// Also run benches/torch_updates.py (needs torch) and report the ratios.
    #[arg(long)]
    compare: bool,
    /// Rounds, each PyTorch then mtlhrl (its agents in turns) back to back: figures are medians
    /// over the rounds and a ratio the median of the rounds' ratios (this VM's speed drifts by
    /// tens of percent).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..=100))]
    rounds: u64,
    /// Python interpreter for --compare.
    #[arg(long, default_value = "python3")]
    python: String,
    /// Env steps of the training-loop figure (0 skips it).
    #[arg(long, default_value_t = 3000)]
    loop_steps: u64,
    /// `section.key=value` over the benchmark's config (hyperchaos8d's training defaults with
    /// the sizes benchmarked), e.g. `mtlhrl.lyapunov_period=1` (repeatable); an algorithm's
    /// section applies to that algorithm only (and is refused when none benchmarked reads it).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    overrides: Vec<String>,
    /// Output format (table or json).
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
}

fn learn(args: &BenchLearnArgs) -> Result<()> {
    let algos = if args.algo.is_empty() {
        vec![SAC, DDPG, PPO]
    } else {
        args.algo.clone()
    };
    let python = args.compare.then_some(args.python.as_str());
    let rounds = args.rounds;
    // The figures depend on it (docs/benchmarks.md: AVX-512 against AVX2).
    eprintln!("matmul kernel: {}", mtlhrl::learn::matmul_kernel());
    let report = learn::report(
        &algos,
        args.updates,
        rounds,
        python,
        args.loop_steps,
        &args.overrides,
        |round| {
            if rounds > 1 {
                eprintln!("round {}/{rounds}", round + 1);
            }
        },
    )?;
    print(args.format, &report.json(), || report.text())
}

/// Options of `mtlhrl bench generator`.
#[derive(clap::Args)]
pub struct BenchGeneratorArgs {
    /// State dimensions (comma-separated).
    #[arg(long, value_delimiter = ',', default_value = "8,10,64,256")]
    dims: Vec<usize>,
    /// Hutchinson probes.
    #[arg(long, default_value_t = 4)]
    probes: usize,
    /// Batch rows.
    #[arg(long, default_value_t = 256)]
    batch: usize,
    /// Timed repetitions per figure (the median is reported).
    #[arg(long, default_value_t = 5)]
    reps: usize,
    /// Output format (table or json).
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
}
