//! `mtlhrl reproduce`: the paper's grid of runs, a local pool of workers with a progress
//! display, and the report.

use std::collections::HashMap;
use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use indicatif::{MultiProgress, ProgressBar, ProgressStyle};
use mtlhrl::reproduce::grid::{Plan, Task};
use mtlhrl::reproduce::run::{PoolEvent, env_steps, run_task, run_tasks};
use mtlhrl::reproduce::{GridRequest, command_line, prepare, report};

/// Options of `mtlhrl reproduce`.
#[derive(clap::Args)]
pub struct ReproduceArgs {
    /// The grid's directory (grid.toml, plan.json, runs/, anchors/, tables/, figures/,
    /// report.md, report.html). A directory that holds a grid continues it; more --seeds (or
    /// --plants / --algos extending its lists) grow it, keeping the runs done.
    #[arg(long)]
    out: PathBuf,
    /// Plants, comma-separated (default: hyperchaos8d,arm5dof, or the --scenario's plants).
    #[arg(long, value_delimiter = ',')]
    plants: Option<Vec<String>>,
    /// Algorithms, comma-separated (default: all eight `mtlhrl train --algo` names).
    #[arg(long, value_delimiter = ',')]
    algos: Option<Vec<String>>,
    /// Training seeds per algorithm and plant (default 3).
    #[arg(long)]
    seeds: Option<u64>,
    /// smoke, default, paper (configs/reproduce.toml), or a number of env steps per run
    /// (default: default).
    #[arg(long)]
    budget: Option<String>,
    /// An override for every run (`--set plant.dt=0.02`; an algorithm section's keys reach its
    /// algorithms only; repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    overrides: Vec<String>,
    #[command(flatten)]
    scenario: super::ScenarioArg,
    /// Training processes at once (default: the number of cores).
    #[arg(long)]
    jobs: Option<usize>,
    /// Write grid.toml and plan.json, print the plan (JSON) and exit: what an external
    /// executor (e.g. the Python package's Ray runner) runs.
    #[arg(long, conflicts_with_all = ["task", "report_only"])]
    plan: bool,
    /// Run one task of the plan (its name) and exit: each executor's unit of work.
    #[arg(long, value_name = "NAME", conflicts_with = "report_only")]
    task: Option<String>,
    /// Build the tables, figures and report from what the grid holds, without running.
    #[arg(long)]
    report_only: bool,
}

/// Runs what the options ask for.
pub fn run(args: &ReproduceArgs) -> Result<()> {
    let scenario = args.scenario.load()?;
    let plants = (args.plants.clone()).or_else(|| scenario.as_ref().map(|s| s.plants.clone()));
    let grid: Vec<&str> = plants.iter().flatten().map(String::as_str).collect();
    let overrides = super::before_overrides(scenario.as_ref(), &grid, &args.overrides)?;
    let request = GridRequest {
        plants,
        algos: args.algos.clone(),
        seeds: args.seeds,
        budget: args.budget.clone(),
        overrides: (!overrides.is_empty()).then_some(overrides),
    };
    let plan = prepare(&args.out, &request)?;
    if args.plan {
        println!("{}", serde_json::to_string_pretty(&plan)?);
        return Ok(());
    }
    let exe = std::env::current_exe().context("cannot find the mtlhrl binary")?;
    if let Some(name) = &args.task {
        let Some(task) = plan.tasks.iter().find(|t| &t.name == name) else {
            let names: Vec<&str> = plan.tasks.iter().map(|t| t.name.as_str()).collect();
            bail!(
                "no task '{name}' in {}; the tasks are {}",
                args.out.display(),
                names.join(", ")
            );
        };
        return Ok(run_task(&exe, &args.out, task)?);
    }
    let failed = if args.report_only {
        0
    } else {
        run_pool(&exe, args, &plan)?
    };
    let written = report::write_report(&args.out, &plan, &command_line(&args.out, &plan.grid))?;
    eprintln!(
        "wrote {} files; the report: {}",
        written.len(),
        args.out.join("report.md").display()
    );
    if failed > 0 {
        bail!(
            "{failed} task(s) failed (their log.txt says why); run the same command again to retry them"
        );
    }
    Ok(())
}

/// Runs the grid's pending tasks on `--jobs` workers with a progress display (runs done of
/// all, env steps with an ETA, a bar per running run); returns how many failed.
fn run_pool(exe: &std::path::Path, args: &ReproduceArgs, plan: &Plan) -> Result<usize> {
    let root = &args.out;
    let pending: Vec<&Task> = plan.tasks.iter().filter(|t| !t.done(root)).collect();
    let total_tasks = plan.tasks.len();
    let mut done_tasks = total_tasks - pending.len();
    let jobs = args.jobs.unwrap_or_else(|| {
        std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
    });
    if jobs == 0 {
        bail!("--jobs must be at least 1");
    }
    eprintln!(
        "{}: {} of {total_tasks} tasks to run, {jobs} at a time",
        root.display(),
        pending.len()
    );
    let multi = MultiProgress::new();
    let all_steps: u64 = plan.tasks.iter().map(Task::budget).sum();
    let mut finished_steps: u64 = plan
        .tasks
        .iter()
        .filter(|t| t.done(root))
        .map(Task::budget)
        .sum();
    let overall = multi.add(
        ProgressBar::new(all_steps.max(1)).with_style(
            ProgressStyle::with_template(
                "{elapsed_precise} [{bar:30}] {percent:>3}% of the env steps, ETA {eta} | {msg}",
            )?
            .progress_chars("=> "),
        ),
    );
    let run_style = ProgressStyle::with_template("  {prefix:36} [{bar:20}] {pos}/{len} {msg}")?
        .progress_chars("=> ");
    let mut bars: HashMap<String, ProgressBar> = HashMap::new();
    let mut failed = 0;
    let mut observe = |event: PoolEvent| match event {
        PoolEvent::Started(task) => {
            let bar = multi.add(
                ProgressBar::new(task.budget().max(1))
                    .with_style(run_style.clone())
                    .with_prefix(task.name.clone()),
            );
            bars.insert(task.name.clone(), bar);
        }
        PoolEvent::Finished(task, took, result) => {
            if let Some(bar) = bars.remove(&task.name) {
                bar.finish_and_clear();
                multi.remove(&bar);
            }
            done_tasks += 1;
            finished_steps += task.budget();
            let line = match result {
                Ok(()) => format!(
                    "done {} in {:.1} s ({done_tasks}/{total_tasks})",
                    task.name,
                    took.as_secs_f64()
                ),
                Err(e) => {
                    failed += 1;
                    format!("FAILED {}: {e}", task.name)
                }
            };
            multi.suspend(|| eprintln!("{line}"));
        }
        PoolEvent::Tick(running) => {
            let mut steps = finished_steps;
            for task in running {
                let now = env_steps(root, task).min(task.budget());
                steps += now;
                if let Some(bar) = bars.get(&task.name) {
                    bar.set_position(now);
                    let stage = if now >= task.budget() {
                        "evaluating"
                    } else {
                        "env steps"
                    };
                    bar.set_message(stage);
                }
            }
            overall.set_position(steps.min(all_steps));
            overall.set_message(format!(
                "{done_tasks}/{total_tasks} tasks done, {failed} failed"
            ));
        }
    };
    let results = run_tasks(exe, root, &pending, jobs, &mut observe);
    overall.finish_and_clear();
    debug_assert_eq!(results.iter().filter(|r| r.is_err()).count(), failed);
    Ok(failed)
}
