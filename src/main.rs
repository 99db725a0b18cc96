//! The `mtlhrl` command line: plants, evaluation, benchmarks.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand, ValueEnum};

use mtlhrl::bench;
use mtlhrl::config;
use mtlhrl::control::{self, ControllerConfig};
use mtlhrl::eval::plot::plot_evaluation;
use mtlhrl::eval::prediction::predict_hyperchaos_reference;
use mtlhrl::eval::protocol::{EvalConfig, evaluate};
use mtlhrl::eval::report::{self, EvalOutput};
use mtlhrl::learn::train::{Algo, CurvePoint, Observer, ProgressState, RunDir, TrainSpec};
use mtlhrl::plant::{self, hyperchaos};

/// Simulation, control and evaluation of the MTLHRL paper's stochastic plants.
#[derive(Parser)]
#[command(name = "mtlhrl", version, about, after_help = EXAMPLES)]
struct Cli {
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
  mtlhrl train --resume runs/sac-pendulum
  mtlhrl eval --plant pendulum --controller checkpoint:runs/sac-pendulum";

#[derive(Subcommand)]
enum Commands {
    /// Serve both plants over HTTP/JSON (the main job): /v1/plants, /v1/envs, /v1/health, /metrics,
    /// /openapi.json.
    Serve {
        /// Address to bind (loopback by default).
        #[arg(long, default_value = "127.0.0.1:8000")]
        bind: std::net::SocketAddr,
        /// Require `Authorization: Bearer TOKEN` on every route but /v1/health.
        #[arg(long, env = "MTLHRL_TOKEN")]
        token: Option<String>,
        /// Most live plants (a vector env of n counts n).
        #[arg(long, default_value_t = 4096)]
        max_envs: usize,
        /// Envs unused for this many seconds are removed.
        #[arg(long, default_value_t = 600)]
        idle_timeout: u64,
        /// Largest request body, bytes.
        #[arg(long, default_value_t = 8 << 20)]
        max_body_bytes: usize,
        /// Nominal physics one request may cost, milliseconds: one step of an env (all its
        /// sub-envs) or one slice of a model query; envs that would cost more are refused.
        #[arg(long, default_value_t = mtlhrl::api::limits::DEFAULT_MAX_STEP_MS)]
        max_step_ms: f64,
        /// Serve the URDF files in DIR: clients then name one by a relative name in
        /// `config.urdf` (no `..`, no absolute paths, symlinks must stay inside DIR). Without it
        /// the service opens no file a client names.
        #[arg(long, value_name = "DIR")]
        urdf_dir: Option<std::path::PathBuf>,
    },
    /// List the plants and their specs.
    Plants {
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// Print the service's OpenAPI document (what `GET /openapi.json` serves).
    Openapi,
    /// Train an agent (SAC, DDPG, PPO) on a plant: learning curve, checkpoints, --resume.
    Train(TrainArgs),
    /// Evaluate a controller over K seeds: IAE, ISE, energy, peak |u|, settling time, steady error.
    Eval(EvalArgs),
    /// Stability evidence: Monte-Carlo E[V(e_t)] with a 95 % band against V(e0) exp(-alpha t) +
    /// beta / alpha, and the fraction of visited states with LV + alpha V <= beta.
    Stability(StabilityArgs),
    /// Benchmarks.
    Bench {
        #[command(subcommand)]
        what: BenchCommand,
    },
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Format {
    Table,
    Json,
    Csv,
}

/// Where a run's config comes from.
#[derive(clap::Args)]
struct ConfigArgs {
    /// Plant id (see `mtlhrl plants`).
    #[arg(long)]
    plant: String,
    /// Config file (TOML with [plant], [controller], [eval]); default: the plant's built-in file.
    #[arg(long)]
    config: Option<PathBuf>,
    /// Override a config key, e.g. `--set plant.dt=0.02` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    overrides: Vec<String>,
    /// Print the effective config (every default filled in) as TOML and exit.
    #[arg(long)]
    print_config: bool,
}

/// Options of `mtlhrl stability`.
#[derive(clap::Args)]
struct StabilityArgs {
    #[command(flatten)]
    config: ConfigArgs,
    /// Controller: checkpoint:DIR (V from the checkpoint when it has one), or reference, zero,
    /// random (V = the LQR quadratic e^T P e).
    #[arg(long, default_value = "reference")]
    controller: String,
    /// Monte-Carlo paths (seeds 0..N-1).
    #[arg(long, default_value_t = 200)]
    paths: usize,
    /// Check LV + alpha V <= beta at every this-many-th visited state.
    #[arg(long, default_value_t = 10)]
    stride: usize,
    /// alpha of the bound; default: the checkpoint's mtlhrl.decay_rate (0.1).
    #[arg(long)]
    decay_rate: Option<f64>,
    /// beta of the bound; default: the checkpoint's mtlhrl.bound (0.01).
    #[arg(long)]
    bound: Option<f64>,
    /// Output directory (stability.csv, stability.json, stability.png, stability.svg).
    #[arg(long)]
    out: PathBuf,
}

#[derive(clap::Args)]
struct EvalArgs {
    #[command(flatten)]
    config: ConfigArgs,
    /// Controller: reference, zero or random.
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
    /// Evaluate against the plant of a running `mtlhrl serve` at this URL instead of in process.
    #[arg(long, value_name = "URL")]
    remote: Option<String>,
    /// Bearer token for --remote.
    #[arg(long, env = "MTLHRL_TOKEN")]
    token: Option<String>,
    /// Add the analytic Ornstein–Uhlenbeck prediction of IAE, ISE and the stationary spread
    /// (reference controller on hyperchaos8d).
    #[arg(long)]
    predict: bool,
}

/// Options of `mtlhrl train`.
#[derive(clap::Args)]
struct TrainArgs {
    /// The algorithm.
    #[arg(long, value_enum, required_unless_present = "resume")]
    algo: Option<Algo>,
    /// Plant id (see `mtlhrl plants`).
    #[arg(long, required_unless_present = "resume")]
    plant: Option<String>,
    /// Config file (TOML: [plant], [controller], [eval], [train], [sac], [ddpg], [ppo]); default: the
    /// plant's built-in file and every training default.
    #[arg(long)]
    config: Option<PathBuf>,
    /// Override a config key, e.g. `--set total_steps=20000` (a [train] key) or
    /// `--set sac.batch_size=128` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    overrides: Vec<String>,
    /// Print the effective config and exit.
    #[arg(long)]
    print_config: bool,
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
    /// Train against the plant of a running `mtlhrl serve` at this URL.
    #[arg(long, value_name = "URL")]
    remote: Option<String>,
    /// Bearer token for --remote.
    #[arg(long, env = "MTLHRL_TOKEN")]
    token: Option<String>,
}

#[derive(Subcommand)]
enum BenchCommand {
    /// Control steps per second of a plant on one thread (holding the target's equilibrium action).
    Plant(BenchPlantArgs),
    /// HTTP round-trip p50/p99 of single-env steps and env-steps/s through a vector env
    /// (hyperchaos8d), optionally next to a Flask + Gymnasium server (gym-http-api pattern).
    Service(BenchServiceArgs),
    /// Gradient updates/s of each agent at 2x64 and 3x256 (batch 256), optionally next to
    /// PyTorch on one thread, and env-steps/s of the whole training loop.
    Learn(BenchLearnArgs),
    /// Cost of one Lyapunov-loss step (V, LV, backward) per batch against the state dimension,
    /// exact trace and Hutchinson's estimate.
    Generator(BenchGeneratorArgs),
}

/// Options of `mtlhrl bench generator`.
#[derive(clap::Args)]
struct BenchGeneratorArgs {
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

fn bench_generator(args: &BenchGeneratorArgs) -> Result<()> {
    use mtlhrl::bench::generator::generator_cost;
    if args.dims.is_empty() || args.dims.contains(&0) || args.probes == 0 || args.reps == 0 {
        bail!("--dims must be >= 1 each, --probes and --reps >= 1");
    }
    let mut rows = Vec::new();
    for &n in &args.dims {
        for probes in [None, Some(args.probes)] {
            rows.push(generator_cost(n, args.batch, probes, args.reps)?);
        }
    }
    if args.format == Format::Json {
        println!("{}", serde_json::to_string_pretty(&rows)?);
        return Ok(());
    }
    println!("| n | trace | batch | ms per loss step | growth vs previous n |");
    println!("| --- | --- | --- | --- | --- |");
    for (k, row) in rows.iter().enumerate() {
        // Log-log slope against the same trace at the previous dimension.
        let growth = (k >= 2).then(|| {
            let prev = &rows[k - 2];
            (row.milliseconds / prev.milliseconds).ln()
                / (row.state_dim as f64 / prev.state_dim as f64).ln()
        });
        println!(
            "| {} | {} | {} | {:.2} | {} |",
            row.state_dim,
            row.trace,
            row.batch,
            row.milliseconds,
            growth.map_or_else(|| "—".into(), |g| format!("n^{g:.2}"))
        );
    }
    Ok(())
}

/// Options of `mtlhrl bench learn`.
#[derive(clap::Args)]
struct BenchLearnArgs {
    /// Algorithms (repeatable; all when absent).
    #[arg(long, value_enum)]
    algo: Vec<Algo>,
    /// Updates timed per algorithm and size.
    #[arg(long, default_value_t = 200, value_parser = clap::value_parser!(u64).range(1..))]
    updates: u64,
    /// Also run benches/torch_updates.py (needs torch) and report the ratios.
    #[arg(long)]
    compare: bool,
    /// Rounds, each PyTorch then mtlhrl back to back: figures are medians over the rounds and a
    /// ratio the median of the rounds' ratios (this VM's speed drifts by tens of percent).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..=100))]
    rounds: u64,
    /// Python interpreter for --compare.
    #[arg(long, default_value = "python3")]
    python: String,
    /// Env steps of the training-loop figure (0 skips it).
    #[arg(long, default_value_t = 3000)]
    loop_steps: u64,
    /// Output format (table or json).
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
}

fn bench_learn(args: &BenchLearnArgs) -> Result<()> {
    use mtlhrl::bench::learn;
    let algos = if args.algo.is_empty() {
        vec![Algo::Sac, Algo::Ddpg, Algo::Ppo]
    } else {
        args.algo.clone()
    };
    let python = args.compare.then_some(args.python.as_str());
    let rows = learn::compare(&algos, args.updates, args.rounds, python, |round| {
        if args.rounds > 1 {
            eprintln!("round {}/{}", round + 1, args.rounds);
        }
    })?;
    let mut loops = Vec::new();
    if args.loop_steps > 0 {
        for &algo in &algos {
            loops.push((algo.name(), learn::loop_rate(algo, args.loop_steps)?));
        }
    }
    if args.format == Format::Json {
        let out = serde_json::json!({
            "updates_timed": args.updates,
            "rounds": rows,
            "training_loop": loops.iter().map(|(a, (s, u))| serde_json::json!({"algo": a, "env_steps_per_second": s, "updates_per_second": u})).collect::<Vec<_>>(),
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(());
    }
    // Medians over the rounds; a ratio is the median of the rounds' ratios, with its range.
    let ratio = |row: &learn::Comparison, reference: &[f64]| match row.ratio_summary(reference) {
        Some(r) => (
            format!("{:.1}", r.reference),
            format!("{:.2}x [{:.2}-{:.2}]", r.median, r.range.0, r.range.1),
        ),
        None => ("-".into(), "-".into()),
    };
    println!(
        "{:<6} {:>6} {:>10} {:>10} {:>20} {:>10} {:>20}",
        "algo", "size", "updates/s", "torch", "ratio [range]", "frozen", "ratio [range]"
    );
    for row in &rows {
        let (torch, vs_torch) = ratio(row, &row.torch);
        let (frozen, vs_frozen) = ratio(row, &row.torch_frozen);
        println!(
            "{:<6} {:>6} {:>10.1} {:>10} {:>20} {:>10} {:>20}",
            row.algo,
            row.size,
            learn::median(&row.mtlhrl).unwrap_or(f64::NAN),
            torch,
            vs_torch,
            frozen,
            vs_frozen
        );
    }
    for (algo, (steps, updates)) in &loops {
        println!(
            "training loop {algo} (default networks, hyperchaos8d): {steps:.0} env-steps/s, {updates:.1} updates/s"
        );
    }
    Ok(())
}

/// Options of `mtlhrl bench service`.
#[derive(clap::Args)]
struct BenchServiceArgs {
    /// Single-env steps timed.
    #[arg(long, default_value_t = 20_000)]
    steps: usize,
    /// Sub-envs of the vector figure.
    #[arg(long, default_value_t = 256)]
    num_envs: usize,
    /// Vector steps timed.
    #[arg(long, default_value_t = 400)]
    vector_steps: usize,
    /// Also run benches/flask_gym_server.py (needs flask, gymnasium, numpy) and report the ratios.
    #[arg(long)]
    compare: bool,
    /// Single-env steps (and env steps of the vector figure) for the slower Flask run.
    #[arg(long, default_value_t = 2_000)]
    compare_steps: usize,
    /// Python interpreter for --compare.
    #[arg(long, default_value = "python3")]
    python: String,
    /// Output format (table or json).
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
}

fn bench_service(args: &BenchServiceArgs) -> Result<()> {
    use mtlhrl::bench::service;
    let addr = service::start_server()?;
    let ours = service::bench_mtlhrl(addr, args.steps, args.num_envs, args.vector_steps)?;
    let flask = if args.compare {
        let script = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("benches")
            .join("flask_gym_server.py");
        let server = service::start_flask(&args.python, &script)?;
        let vector_steps = (args.compare_steps / args.num_envs).max(2);
        Some(service::bench_gym_http_api(
            server.addr,
            args.compare_steps,
            args.num_envs,
            vector_steps,
        )?)
    } else {
        None
    };
    if args.format == Format::Json {
        let out = serde_json::json!({"mtlhrl": ours, "flask_gym_http_api": flask});
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(());
    }
    let show = |name: &str, f: &service::ServiceFigures| {
        println!(
            "{name}: single-env step round trip p50 {:.1} us, p99 {:.1} us ({} requests); {} envs: {:.0} env-steps/s",
            f.single.p50_us, f.single.p99_us, f.single.requests, f.num_envs, f.env_steps_per_second
        );
    };
    show("mtlhrl serve", &ours);
    if let Some(floor) = &ours.loopback_floor {
        println!(
            "loopback floor (bare TCP echo, same message sizes): p50 {:.1} us, p99 {:.1} us -> mtlhrl p50 is {:.2}x the floor",
            floor.p50_us,
            floor.p99_us,
            ours.single.p50_us / floor.p50_us
        );
    }
    if let Some(flask) = &flask {
        show("flask gym-http-api", flask);
        println!(
            "ratios: p50 {:.1}x lower, p99 {:.1}x lower, env-steps/s {:.0}x higher",
            flask.single.p50_us / ours.single.p50_us,
            flask.single.p99_us / ours.single.p99_us,
            ours.env_steps_per_second / flask.env_steps_per_second
        );
    }
    Ok(())
}

/// The training progress on stderr: a bar with the episode return, the last evaluation's IAE,
/// and updates/s; a line per evaluation, also appended to `train.log`.
struct Progress {
    bar: indicatif::ProgressBar,
    log: PathBuf,
    last_return: Option<f64>,
    last_iae: Option<f64>,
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
        let line = format!(
            "env_steps {} episodes {} updates {}: eval return {:.3}{}, IAE {:.4}, ISE {:.4}, diverged {}, {:.1} s",
            point.env_steps,
            point.episodes,
            point.updates,
            point.eval_return,
            point
                .normalized_return
                .map_or_else(String::new, |n| format!(" (normalized {n:.3})")),
            point.iae,
            point.ise,
            point.diverged,
            point.wall_seconds
        );
        self.bar.println(&line);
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

fn train(args: TrainArgs) -> Result<()> {
    let (algo, plant_id, mut table, out) = match &args.resume {
        Some(dir) => {
            let state: mtlhrl::learn::train::CheckpointState =
                mtlhrl::learn::checkpoint::load_state(&dir.join("checkpoint"))
                    .with_context(|| format!("{} holds no checkpoint to resume", dir.display()))?;
            if args.algo.is_some_and(|a| a != state.algo)
                || args.plant.as_ref().is_some_and(|p| *p != state.plant)
            {
                bail!(
                    "{} is a {} run on {}",
                    dir.display(),
                    state.algo.name(),
                    state.plant
                );
            }
            if args.config.is_some() || args.seed.is_some() {
                bail!(
                    "--resume takes its config from the checkpoint (only --set total_steps=N may change)"
                );
            }
            let table: toml::Table = state.config.parse().context("the checkpoint's config")?;
            (state.algo, state.plant, table, dir.clone())
        }
        None => {
            let (algo, plant_id) = (
                args.algo.context("--algo")?,
                args.plant.clone().context("--plant")?,
            );
            let table = plant::load_config(&plant_id, args.config.as_deref())?;
            let out = args.out.clone().unwrap_or_else(|| {
                PathBuf::from(format!(
                    "runs/{}-{plant_id}-{}",
                    algo.name(),
                    args.seed.unwrap_or(0)
                ))
            });
            (algo, plant_id, table, out)
        }
    };
    config::apply_overrides(&mut table, &args.overrides)?;
    if let Some(seed) = args.seed {
        config::apply_overrides(&mut table, &[format!("train.seed={seed}")])?;
    }
    let spec = TrainSpec::from_table(algo, &plant_id, &table)?;
    if args.print_config {
        print!(
            "{}",
            toml::to_string(&spec.table()?).context("serializing the config")?
        );
        return Ok(());
    }
    let mut plant: Box<dyn plant::Plant> = match &args.remote {
        Some(url) => Box::new(mtlhrl::client::RemotePlant::connect(
            url,
            &plant_id,
            &spec.plant_table,
            args.token.clone(),
        )?),
        None => plant::build_plant(&plant_id, &spec.plant_table)?,
    };
    let mut eval_plant = plant::build_plant(&plant_id, &spec.plant_table)?;
    let bar = indicatif::ProgressBar::new(spec.train.total_steps).with_style(
        indicatif::ProgressStyle::with_template(
            "{elapsed_precise} [{bar:30}] {pos}/{len} env steps, {per_sec} | {msg}",
        )
        .context("progress style")?
        .progress_chars("=> "),
    );
    let mut progress = Progress {
        bar,
        log: out.join("train.log"),
        last_return: None,
        last_iae: None,
    };
    let dir = RunDir { root: out.clone() };
    let outcome = mtlhrl::learn::train::train(
        &spec,
        plant.as_mut(),
        eval_plant.as_mut(),
        &dir,
        args.resume.is_some(),
        args.until,
        &mut progress,
    )?;
    progress.bar.finish_and_clear();
    let state = if outcome.finished {
        "finished"
    } else {
        "stopped (resume with --resume)"
    };
    eprintln!(
        "{state} after {} env steps, {} episodes, {:.1} s; run in {}",
        outcome.progress.env_steps,
        outcome.progress.episodes,
        outcome.progress.wall_seconds,
        out.display()
    );
    if let Some(last) = outcome.last {
        eprintln!(
            "last evaluation: return {:.3}, IAE {:.4}, ISE {:.4} over {} seeds",
            last.eval_return, last.iae, last.ise, spec.train.eval_seeds
        );
    }
    Ok(())
}

/// The effective run config and the typed sections.
struct Run {
    table: toml::Table,
    plant_table: toml::Table,
    controller: ControllerConfig,
    eval: EvalConfig,
}

fn load_run(args: &ConfigArgs, seeds: Option<usize>) -> Result<Run> {
    let mut table = plant::load_config(&args.plant, args.config.as_deref())?;
    config::apply_overrides(&mut table, &args.overrides)?;
    let plant_table = plant::effective_config(&args.plant, &config::section(&table, "plant")?)?;
    let controller: ControllerConfig = config::from_table(&config::section(&table, "controller")?)?;
    let mut eval: EvalConfig = config::from_table(&config::section(&table, "eval")?)?;
    if let Some(seeds) = seeds {
        eval.seeds = seeds;
    }
    eval.validate()?;
    let mut effective = toml::Table::new();
    effective.insert("plant".into(), plant_table.clone().into());
    effective.insert("controller".into(), config::to_table(&controller)?.into());
    effective.insert("eval".into(), config::to_table(&eval)?.into());
    Ok(Run {
        table: effective,
        plant_table,
        controller,
        eval,
    })
}

fn print_config(run: &Run) -> Result<()> {
    print!(
        "{}",
        toml::to_string(&run.table).context("serializing the config")?
    );
    Ok(())
}

fn plants(format: Format) -> Result<()> {
    let specs = plant::default_specs()?;
    match format {
        Format::Json => println!("{}", serde_json::to_string_pretty(&specs)?),
        Format::Table | Format::Csv => {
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
            println!("\ncontrollers for `mtlhrl eval --controller`:");
            for (name, what) in control::CONTROLLERS {
                println!("  {name:<10} {what}");
            }
        }
    }
    Ok(())
}

/// A trained policy's spec and Lyapunov function (when it has one).
type Trained = (TrainSpec, Option<mtlhrl::learn::lyapunov::NeuralLyapunov>);

/// A controller by name (`reference`, `zero`, `random`) or a trained policy
/// (`checkpoint:DIR`, with what it was trained with).
fn load_controller(
    name: &str,
    plant: &dyn plant::Plant,
    run: &Run,
) -> Result<(Box<dyn control::Controller>, Option<Trained>)> {
    match name.strip_prefix("checkpoint:") {
        Some(dir) => {
            let loaded = mtlhrl::learn::train::load_policy(std::path::Path::new(dir))
                .with_context(|| format!("loading the policy in {dir}"))?;
            let id = &plant.spec().id;
            if &loaded.spec.plant != id {
                bail!("{dir} was trained on {}, not {id}", loaded.spec.plant);
            }
            Ok((loaded.policy, Some((loaded.spec, loaded.lyapunov))))
        }
        None => Ok((
            control::build_controller(name, plant, &run.controller)?,
            None,
        )),
    }
}

fn stability(args: StabilityArgs) -> Result<()> {
    use mtlhrl::learn::lyapunov::LinearDesign;
    use mtlhrl::learn::mtlhrl::MtlhrlConfig;
    use mtlhrl::learn::stability::{Certificate, stability, write_stability};
    let run = load_run(&args.config, None)?;
    if args.config.print_config {
        return print_config(&run);
    }
    let mut plant = plant::build_plant(&args.config.plant, &run.plant_table)?;
    let (mut controller, loaded) = load_controller(&args.controller, plant.as_ref(), &run)?;
    let constraint = loaded
        .as_ref()
        .map(|(spec, _)| spec.mtlhrl.clone())
        .unwrap_or_default();
    let certificate = match loaded.and_then(|(_, v)| v) {
        Some(v) => Certificate::Neural(v),
        None => Certificate::Quadratic(LinearDesign::of(
            plant.dynamics().as_ref(),
            &MtlhrlConfig::default().pretrain,
        )?),
    };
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

fn eval(args: EvalArgs) -> Result<()> {
    let run = load_run(&args.config, args.seeds)?;
    if args.config.print_config {
        return print_config(&run);
    }
    let mut plant: Box<dyn plant::Plant> = match &args.remote {
        Some(url) => Box::new(mtlhrl::client::RemotePlant::connect(
            url,
            &args.config.plant,
            &run.plant_table,
            args.token.clone(),
        )?),
        None => plant::build_plant(&args.config.plant, &run.plant_table)?,
    };
    let (mut controller, _) = load_controller(&args.controller, plant.as_ref(), &run)?;
    let (report, trajectories) = evaluate(
        plant.as_mut(),
        controller.as_mut(),
        &args.controller,
        &run.eval,
    )?;
    let prediction = if args.predict {
        if args.config.plant != hyperchaos::ID || args.controller != "reference" {
            bail!("--predict applies to --plant hyperchaos8d --controller reference");
        }
        Some(predict_hyperchaos_reference(
            &config::from_table(&run.plant_table)?,
            &run.controller.feedback_lqr,
        )?)
    } else {
        None
    };
    match args.format {
        Format::Table => print!("{}", report::table(&report, prediction.as_ref())),
        Format::Csv => print!("{}", report::csv(&report)),
        Format::Json => {
            let output = EvalOutput {
                report: &report,
                prediction: prediction.as_ref(),
                config: &run.table,
            };
            println!("{}", serde_json::to_string_pretty(&output)?);
        }
    }
    if let Some(dir) = &args.plot {
        for path in plot_evaluation(dir, &report.plant, &report.controller, &trajectories)? {
            eprintln!("wrote {path}");
        }
    }
    Ok(())
}

/// Options of `mtlhrl bench plant`.
#[derive(clap::Args)]
struct BenchPlantArgs {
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

fn bench_plant(args: &BenchPlantArgs) -> Result<()> {
    let run = load_run(&args.config, None)?;
    if args.config.print_config {
        return print_config(&run);
    }
    let id = args.config.plant.as_str();
    let mut plant = plant::build_plant(id, &run.plant_table)?;
    let action = bench::holding_action(plant.as_ref())?;
    let rust = bench::plant_throughput(plant.as_mut(), &action, args.steps, args.repetitions)?;
    let physics = match id {
        plant::arm::ID => Some(bench::arm_physics_throughput(
            &config::from_table(&run.plant_table)?,
            args.steps / 10,
            args.repetitions,
        )?),
        _ => None,
    };
    let drift_us = bench::drift_cost_us(plant.as_ref(), 20_000)?;
    let reference = if args.compare {
        let (script, _) = bench::reference_script(id)
            .with_context(|| format!("no reference implementation for {id}"))?;
        let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("benches")
            .join(script);
        Some(bench::reference_throughput(
            &args.python,
            &path,
            args.compare_steps,
            args.repetitions,
        )?)
    } else {
        None
    };
    let name = bench::reference_script(id).map_or("reference", |(_, name)| name);
    let ratio = reference
        .as_ref()
        .map(|r| rust.steps_per_second / r.steps_per_second);
    let physics_ratio = match (
        physics,
        reference.as_ref().and_then(|r| r.physics_steps_per_second),
    ) {
        (Some(ours), Some(theirs)) => Some(ours / theirs),
        _ => None,
    };
    if args.format == Format::Json {
        let out = serde_json::json!({
            "plant": id, "rust": rust, "rust_physics_steps_per_second": physics, "drift_us": drift_us,
            "reference": reference, "reference_name": name, "ratio": ratio, "physics_ratio": physics_ratio,
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(());
    }
    println!(
        "{id}: rust {:.0} control steps/s (best of {}; median {:.0}), {:.3} us/step",
        rust.steps_per_second,
        args.repetitions,
        rust.median_steps_per_second,
        1e6 / rust.steps_per_second
    );
    if let Some(physics) = physics {
        println!("{id}: rust physics alone {physics:.0} control steps/s");
    }
    println!("{id}: model drift evaluation {drift_us:.3} us");
    if let (Some(r), Some(ratio)) = (&reference, ratio) {
        println!(
            "{id}: {name} {:.0} control steps/s (best; median {:.0}) -> rust/{name} = {ratio:.2}x",
            r.steps_per_second, r.median_steps_per_second
        );
        if let (Some(theirs), Some(physics_ratio)) = (r.physics_steps_per_second, physics_ratio) {
            println!(
                "{id}: {name} physics alone {theirs:.0} control steps/s -> rust/{name} = {physics_ratio:.2}x"
            );
        }
        if let Some(us) = r.forward_dynamics_us {
            println!("{id}: {name} forward dynamics {us:.3} us (from Python)");
        }
    }
    Ok(())
}

/// mimalloc: the trainer frees and reallocates tensors of hundreds of kB every update, which
/// glibc's allocator keeps returning to the kernel and faulting back in.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() -> std::process::ExitCode {
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env().unwrap_or_else(|_| "warn".into()),
        )
        .with_writer(std::io::stderr)
        .init();
    match run(Cli::parse()) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Commands::Serve {
            bind,
            token,
            max_envs,
            idle_timeout,
            max_body_bytes,
            max_step_ms,
            urdf_dir,
        } => {
            let config = mtlhrl::api::ServeConfig {
                bind,
                token,
                max_plants: max_envs,
                idle_timeout: std::time::Duration::from_secs(idle_timeout),
                max_body_bytes,
                limits: mtlhrl::api::limits::Limits::new(max_step_ms, urdf_dir.as_deref())?,
            };
            let runtime = tokio::runtime::Runtime::new().context("starting the runtime")?;
            runtime
                .block_on(mtlhrl::api::serve(config))
                .context("serving")
        }
        Commands::Plants { format } => plants(format),
        Commands::Openapi => {
            let document = mtlhrl::api::openapi()
                .to_pretty_json()
                .context("serializing the OpenAPI document")?;
            println!("{document}");
            Ok(())
        }
        Commands::Eval(args) => eval(args),
        Commands::Stability(args) => stability(args),
        Commands::Train(args) => train(args),
        Commands::Bench {
            what: BenchCommand::Plant(args),
        } => bench_plant(&args),
        Commands::Bench {
            what: BenchCommand::Service(args),
        } => bench_service(&args),
        Commands::Bench {
            what: BenchCommand::Learn(args),
        } => bench_learn(&args),
        Commands::Bench {
            what: BenchCommand::Generator(args),
        } => bench_generator(&args),
    }
}
