//! The paper's Tables 1 and 2, per plant, from a grid's outputs: one row per model-based
//! controller and per algorithm (mean ± std over its training seeds, each seed's value its
//! evaluation-seed mean), the analytic floor where one exists, and the paper's claims in their
//! own columns. Written as Markdown, CSV, JSON and a LaTeX `booktabs` table.

use crate::error::io_at;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::eval::metrics::{EpisodeContacts, Metrics};
use crate::eval::paired::{Difference, Verdict};
use crate::learn::stability::StabilitySummary;
use crate::reproduce::grid::{Plan, Task, TaskKind, warm_start_task};

/// The paper's Tables 1 and 2 (IAE, ISE): its claims, on its own setup, never ours.
const PAPER_CLAIMS: &[(&str, &str, f64, f64)] = &[
    ("hyperchaos8d", "ppo", 12.845, 18.672),
    ("hyperchaos8d", "ddpg", 9.321, 14.105),
    ("hyperchaos8d", "stlhrl", 6.789, 9.456),
    ("hyperchaos8d", "mtlhrl", 3.912, 5.678),
    ("arm5dof", "ppo", 4.512, 7.823),
    ("arm5dof", "ddpg", 3.678, 5.912),
    ("arm5dof", "stlhrl", 2.789, 4.156),
    ("arm5dof", "mtlhrl", 1.623, 2.489),
];

/// A figure's mean and sample standard deviation over the values it summarizes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Stat {
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation (n - 1); `None` for one value.
    pub std: Option<f64>,
    /// The values.
    pub values: Vec<f64>,
}

impl Stat {
    /// The statistic of `values`; `None` when there are none.
    pub fn of(values: Vec<f64>) -> Option<Self> {
        if values.is_empty() {
            return None;
        }
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let std = (values.len() > 1)
            .then(|| (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt());
        Some(Self { mean, std, values })
    }
}

/// What `eval.json` holds that a table needs.
#[derive(Clone, Debug, Deserialize)]
pub struct EvalSummary {
    /// Mean indices over the evaluation seeds.
    pub mean: Metrics,
    /// Their standard deviation over the evaluation seeds.
    pub std: Metrics,
    /// The evaluation seeds.
    pub seeds: Vec<u64>,
    /// Evaluation episodes that diverged.
    pub diverged: usize,
    /// The per-seed results, as far as a table reads them.
    #[serde(default)]
    pub per_seed: Vec<SeedResult>,
}

/// A seed's result in `eval.json`, as far as a table reads it.
#[derive(Clone, Debug, Deserialize)]
pub struct SeedResult {
    /// The evaluation seed.
    pub seed: u64,
    /// Its IAE.
    pub iae: f64,
    /// Its smallest clearance and time in contact (where the plant reports them).
    #[serde(default)]
    pub contacts: Option<EpisodeContacts>,
}

impl EvalSummary {
    /// This evaluation's IAE minus `reference`'s over the seeds both hold.
    fn paired_iae(&self, reference: &EvalSummary) -> Option<Difference> {
        let values = |e: &EvalSummary| -> Vec<(u64, f64)> {
            e.per_seed.iter().map(|s| (s.seed, s.iae)).collect()
        };
        Difference::of(values(self), values(reference))
    }

    /// The smallest clearance over the evaluation seeds and their mean time in contact, when
    /// every seed reports contacts.
    fn contacts(&self) -> Option<(f64, f64)> {
        let seeds: Option<Vec<&EpisodeContacts>> =
            self.per_seed.iter().map(|s| s.contacts.as_ref()).collect();
        let seeds = seeds.filter(|s| !s.is_empty())?;
        let worst = seeds
            .iter()
            .map(|c| c.min_clearance)
            .fold(f64::INFINITY, f64::min);
        let time = seeds.iter().map(|c| c.contact_time).sum::<f64>() / seeds.len() as f64;
        Some((worst, time))
    }
}

/// A task's outputs, as far as they exist.
#[derive(Clone, Debug)]
pub struct TaskOutputs {
    /// `eval.json`.
    pub eval: Option<EvalSummary>,
    /// `stability/stability.json`.
    pub stability: Option<StabilitySummary>,
    /// The last row of `curve.csv`: (env steps, wall seconds).
    pub trained: Option<(f64, f64)>,
    /// The matmul kernels the run was trained with (its checkpoint's record; empty where it
    /// has none).
    pub kernels: Vec<String>,
}

/// The part of a checkpoint's `state.json` the report reads.
#[derive(serde::Deserialize)]
struct Kernels {
    #[serde(default)]
    kernels: Vec<String>,
}

fn read_json<T: serde::de::DeserializeOwned>(path: &Path) -> Result<Option<T>> {
    match std::fs::read_to_string(path) {
        Ok(text) => serde_json::from_str(&text)
            .map(Some)
            .map_err(|e| Error::Config(format!("{}: {e}", path.display()))),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(io_at(path)(e)),
    }
}

impl TaskOutputs {
    /// Reads what task `task` of the grid in `root` has written.
    pub fn read(root: &Path, task: &Task) -> Result<Self> {
        let dir = root.join(&task.dir);
        let trained = match task.kind {
            TaskKind::Run { .. } if dir.join("curve.csv").exists() => {
                crate::learn::run::read_curve(&dir, "iae")
                    .ok()
                    .and_then(|c| c.last().map(|p| (p[0], p[1])))
            }
            _ => None,
        };
        let state = dir
            .join("checkpoint")
            .join(crate::learn::checkpoint::STATE_FILE);
        Ok(Self {
            eval: read_json(&dir.join("eval.json"))?,
            stability: read_json(&dir.join("stability").join("stability.json"))?,
            trained,
            kernels: read_json::<Kernels>(&state)?.map_or_else(Vec::new, |k| k.kernels),
        })
    }
}

/// A row's IAE against its plant's warm start on the same evaluation seeds
/// ([`crate::eval::paired`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PairedDifference {
    /// Each run's mean difference (its IAE minus the warm start's, over the common seeds),
    /// summarized over the runs.
    pub mean: Stat,
    /// Each run's standard error of its mean difference (the seeds' sample deviation over
    /// the square root of their number).
    pub standard_error: Vec<f64>,
    /// Runs whose mean difference is more than
    /// [`SIGNIFICANT`](crate::eval::paired::SIGNIFICANT) standard errors below 0 (a lower IAE
    /// than the warm start's).
    pub below: usize,
    /// Runs whose mean difference is as far above 0.
    pub above: usize,
}

impl PairedDifference {
    fn of(outputs: &[&TaskOutputs], warm_start: Option<&EvalSummary>) -> Option<Self> {
        let warm_start = warm_start?;
        let runs: Vec<Difference> = outputs
            .iter()
            .filter_map(|o| o.eval.as_ref()?.paired_iae(warm_start))
            .collect();
        let count = |verdict| runs.iter().filter(|d| d.verdict == verdict).count();
        Some(Self {
            mean: Stat::of(runs.iter().map(|d| d.mean).collect())?,
            standard_error: runs.iter().map(|d| d.standard_error).collect(),
            below: count(Verdict::Below),
            above: count(Verdict::Above),
        })
    }
}

/// The stability figures of a row: the shares outside the disturbance window where the plant
/// has one (the whole horizon otherwise), and inside it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StabilityFigures {
    /// Share of time points with E[V] at or below its bound.
    pub mean_below_bound: Stat,
    /// Share of visited states with LV + alpha V <= beta.
    pub satisfied: Stat,
    /// The same two inside the disturbance window.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub inside: Option<(Stat, Stat)>,
    /// Paths that diverged, over all runs.
    pub diverged_paths: usize,
    /// Paths, over all runs.
    pub paths: usize,
}

/// What a row is.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RowKind {
    /// A reference controller (± over evaluation seeds).
    ModelBased,
    /// A bound no controller of its kind can beat.
    Analytic,
    /// A learned controller (± over training seeds).
    Learned,
}

/// One row of a plant's table.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Row {
    /// The controller (an algorithm's name, or a reference controller's description).
    pub controller: String,
    /// What it is.
    pub kind: RowKind,
    /// Training runs with an evaluation, and runs the grid holds.
    pub runs: (usize, usize),
    /// IAE.
    pub iae: Option<Stat>,
    /// IAE against the plant's warm start, seed by seed (none for the warm start itself).
    pub paired: Option<PairedDifference>,
    /// ISE.
    pub ise: Option<Stat>,
    /// Control energy.
    pub energy: Option<Stat>,
    /// Settling time of the runs whose every evaluation episode settled.
    pub settling_time: Option<Stat>,
    /// Diverged evaluation episodes, and episodes.
    pub diverged: (usize, usize),
    /// Env steps of training.
    pub env_steps: Option<Stat>,
    /// Wall seconds of training.
    pub wall_seconds: Option<Stat>,
    /// Stability evidence.
    pub stability: Option<StabilityFigures>,
    /// Contacts, where the plant reports them: the smallest clearance over a run's evaluation
    /// seeds, m, and their mean time in contact, s.
    pub contacts: Option<ContactFigures>,
    /// The paper's claimed (IAE, ISE).
    pub paper: Option<(f64, f64)>,
}

/// A row's contact figures (a learned row's over its training seeds).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ContactFigures {
    /// The smallest clearance over the evaluation seeds, m (negative: a penetration).
    pub min_clearance: Stat,
    /// The mean time in contact over the evaluation seeds, s.
    pub contact_time: Stat,
}

impl ContactFigures {
    fn of(outputs: &[&TaskOutputs]) -> Option<Self> {
        let runs: Vec<(f64, f64)> = outputs
            .iter()
            .filter_map(|o| o.eval.as_ref()?.contacts())
            .collect();
        Some(Self {
            min_clearance: Stat::of(runs.iter().map(|r| r.0).collect())?,
            contact_time: Stat::of(runs.iter().map(|r| r.1).collect())?,
        })
    }
}

/// One plant's table.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PlantTable {
    /// Plant id.
    pub plant: String,
    /// Evaluation seeds per controller.
    pub eval_seeds: usize,
    /// Its rows: model-based, analytic, learned.
    pub rows: Vec<Row>,
}

fn stat_of(outputs: &[&TaskOutputs], f: impl Fn(&TaskOutputs) -> Option<f64>) -> Option<Stat> {
    Stat::of(outputs.iter().filter_map(|o| f(o)).collect())
}

fn stability_figures(outputs: &[&TaskOutputs]) -> Option<StabilityFigures> {
    let summaries: Vec<&StabilitySummary> = outputs
        .iter()
        .filter_map(|o| o.stability.as_ref())
        .collect();
    if summaries.is_empty() {
        return None;
    }
    let shares = |f: &dyn Fn(&StabilitySummary) -> f64| {
        Stat::of(summaries.iter().map(|s| f(s)).collect()).expect("one summary at least")
    };
    let split = summaries.iter().all(|s| s.disturbance.is_some());
    let part = |inside: bool, f: fn(&crate::learn::stability::PartShares) -> f64| {
        shares(&|s| {
            let d = s.disturbance.as_ref().expect("checked");
            f(if inside { &d.inside } else { &d.outside })
        })
    };
    Some(if split {
        StabilityFigures {
            mean_below_bound: part(false, |p| p.mean_below_bound),
            satisfied: part(false, |p| p.satisfied),
            inside: Some((
                part(true, |p| p.mean_below_bound),
                part(true, |p| p.satisfied),
            )),
            diverged_paths: summaries.iter().map(|s| s.diverged).sum(),
            paths: summaries.iter().map(|s| s.paths).sum(),
        }
    } else {
        StabilityFigures {
            mean_below_bound: shares(&|s| s.mean_below_bound),
            satisfied: shares(&|s| s.satisfied),
            inside: None,
            diverged_paths: summaries.iter().map(|s| s.diverged).sum(),
            paths: summaries.iter().map(|s| s.paths).sum(),
        }
    })
}

/// The row of one model-based controller: its evaluation-seed spread.
fn anchor_row(task: &Task, outputs: &TaskOutputs, warm_start: Option<&EvalSummary>) -> Row {
    let eval = outputs.eval.as_ref();
    let stat = |mean: fn(&Metrics) -> f64| {
        eval.map(|e| Stat {
            mean: mean(&e.mean),
            std: Some(mean(&e.std)),
            values: vec![mean(&e.mean)],
        })
    };
    Row {
        controller: task.label.clone(),
        kind: RowKind::ModelBased,
        runs: (usize::from(eval.is_some()), 1),
        iae: stat(|m| m.iae),
        paired: PairedDifference::of(&[outputs], warm_start),
        ise: stat(|m| m.ise),
        energy: stat(|m| m.energy),
        settling_time: eval
            .and_then(|e| e.mean.settling_time)
            .and_then(|s| Stat::of(vec![s])),
        diverged: eval.map_or((0, 0), |e| (e.diverged, e.seeds.len())),
        env_steps: None,
        wall_seconds: None,
        stability: None,
        contacts: ContactFigures::of(&[outputs]),
        paper: None,
    }
}

/// The row of one algorithm over its training runs.
fn learned_row(
    plant: &str,
    algo: &str,
    runs: &[(&Task, &TaskOutputs)],
    warm_start: Option<&EvalSummary>,
) -> Row {
    let outputs: Vec<&TaskOutputs> = runs.iter().map(|(_, o)| *o).collect();
    let evaluated: Vec<&TaskOutputs> = outputs
        .iter()
        .copied()
        .filter(|o| o.eval.is_some())
        .collect();
    let metric =
        |f: fn(&Metrics) -> f64| stat_of(&evaluated, |o| o.eval.as_ref().map(|e| f(&e.mean)));
    Row {
        controller: algo.to_string(),
        kind: RowKind::Learned,
        runs: (evaluated.len(), runs.len()),
        iae: metric(|m| m.iae),
        paired: PairedDifference::of(&evaluated, warm_start),
        ise: metric(|m| m.ise),
        energy: metric(|m| m.energy),
        settling_time: stat_of(&evaluated, |o| o.eval.as_ref()?.mean.settling_time),
        diverged: evaluated.iter().fold((0, 0), |(d, n), o| {
            let e = o.eval.as_ref().expect("filtered");
            (d + e.diverged, n + e.seeds.len())
        }),
        env_steps: stat_of(&outputs, |o| o.trained.map(|t| t.0)),
        wall_seconds: stat_of(&outputs, |o| o.trained.map(|t| t.1)),
        stability: stability_figures(&outputs),
        contacts: ContactFigures::of(&evaluated),
        paper: PAPER_CLAIMS
            .iter()
            .find(|(p, a, _, _)| *p == plant && *a == algo)
            .map(|&(_, _, iae, ise)| (iae, ise)),
    }
}

/// The analytic row of a plant, where one exists: hyperchaos8d's one-period noise floor.
fn analytic_row(plant: &str, overrides: &[String]) -> Result<Option<Row>> {
    if plant != crate::plant::hyperchaos::ID {
        return Ok(None);
    }
    let run = crate::eval::run::RunConfig::load(plant, None, overrides, None)?;
    let config: crate::plant::hyperchaos::Hyperchaos8dConfig =
        crate::config::from_table(&run.plant_table)?;
    Ok(Some(Row {
        controller: "floor: one control period of noise, 8 T E|N(0, sigma^2 dt)| (analytic)".into(),
        kind: RowKind::Analytic,
        runs: (0, 0),
        iae: Stat::of(vec![config.one_period_noise_iae()]),
        paired: None,
        ise: None,
        energy: None,
        settling_time: None,
        diverged: (0, 0),
        env_steps: None,
        wall_seconds: None,
        stability: None,
        contacts: None,
        paper: None,
    }))
}

/// Every plant's table of `plan` from its tasks' `outputs` (in the order of `plan.tasks`).
pub fn tables(plan: &Plan, outputs: &[TaskOutputs]) -> Result<Vec<PlantTable>> {
    let eval_set = crate::reproduce::grid::evaluation_overrides(&plan.grid.overrides);
    let mut tables = Vec::new();
    for plant in &plan.grid.plants {
        let of_plant = || {
            plan.tasks
                .iter()
                .zip(outputs)
                .filter(move |(t, _)| &t.plant == plant)
        };
        let warm_name = warm_start_task(plant);
        let warm_start = of_plant()
            .find(|(t, _)| t.name == warm_name)
            .and_then(|(_, o)| o.eval.as_ref());
        let mut rows: Vec<Row> = of_plant()
            .filter(|(t, _)| t.kind == TaskKind::Anchor)
            .map(|(t, o)| anchor_row(t, o, warm_start.filter(|_| t.name != warm_name)))
            .collect();
        rows.extend(analytic_row(plant, &eval_set)?);
        for algo in &plan.grid.algos {
            let runs: Vec<(&Task, &TaskOutputs)> = of_plant()
                .filter(|(t, _)| matches!(&t.kind, TaskKind::Run { algo: a, .. } if a == algo))
                .collect();
            rows.push(learned_row(plant, algo, &runs, warm_start));
        }
        tables.push(PlantTable {
            plant: plant.clone(),
            eval_seeds: plan.eval_seeds,
            rows,
        });
    }
    Ok(tables)
}

/// The decimals a number of this size is shown with: four significant digits or more.
fn decimals(v: f64) -> usize {
    match v.abs() {
        a if a >= 1000.0 => 0,
        a if a >= 100.0 => 1,
        a if a >= 10.0 => 2,
        _ => 4,
    }
}

/// A number with the digits its size needs.
fn number(v: f64) -> String {
    format!("{v:.*}", decimals(v))
}

/// A mean and its deviation, both with the mean's decimals.
fn plus_minus(stat: &Option<Stat>, pm: &str) -> String {
    match stat {
        None => "—".into(),
        Some(Stat {
            mean, std: Some(s), ..
        }) => format!("{mean:.d$}{pm}{s:.d$}", d = decimals(*mean)),
        Some(Stat { mean, .. }) => number(*mean),
    }
}

/// The paired-difference cell: the mean difference ± its spread over runs (a single run: its
/// standard error), and how many runs lie below, above or within 2 standard errors of 0.
fn paired_cell(paired: &Option<PairedDifference>, pm: &str) -> String {
    let Some(p) = paired else {
        return "—".into();
    };
    let d = decimals(p.mean.mean);
    let value = match p.mean.std {
        Some(s) => format!("{:+.d$}{pm}{s:.d$}", p.mean.mean),
        None => format!("{:+.d$} (SE {:.d$})", p.mean.mean, p.standard_error[0]),
    };
    let within = p.standard_error.len() - p.below - p.above;
    let verdict: Vec<String> = [(p.below, "below"), (p.above, "above"), (within, "within")]
        .iter()
        .filter(|(k, _)| *k > 0)
        .map(|(k, word)| format!("{k} {word}"))
        .collect();
    format!("{value}; {}", verdict.join(", "))
}

fn share(stat: &Stat) -> String {
    format!("{:.3}", stat.mean)
}

/// A row's cells for the text tables (Markdown, LaTeX).
fn cells(row: &Row, pm: &str) -> Vec<String> {
    let seeds = match row.kind {
        RowKind::Learned => format!("{} of {}", row.runs.0, row.runs.1),
        _ => "—".into(),
    };
    let diverged = match row.diverged {
        (_, 0) => "—".into(),
        (d, n) => format!("{d} of {n}"),
    };
    let steps = row
        .env_steps
        .as_ref()
        .map_or("—".into(), |s| format!("{:.0}", s.mean));
    let (bound, decrease) = match &row.stability {
        None => ("—".into(), "—".into()),
        Some(s) => match &s.inside {
            None => (share(&s.mean_below_bound), share(&s.satisfied)),
            Some((mean, satisfied)) => (
                format!("{} / {}", share(&s.mean_below_bound), share(mean)),
                format!("{} / {}", share(&s.satisfied), share(satisfied)),
            ),
        },
    };
    let paper = |k: usize| {
        row.paper
            .map_or("—".into(), |p| number(if k == 0 { p.0 } else { p.1 }))
    };
    let contacts = row.contacts.as_ref().map_or("—".into(), |c| {
        format!(
            "{} / {}",
            plus_minus(&Some(c.min_clearance.clone()), pm),
            plus_minus(&Some(c.contact_time.clone()), pm)
        )
    });
    vec![
        row.controller.clone(),
        seeds,
        plus_minus(&row.iae, pm),
        paired_cell(&row.paired, pm),
        plus_minus(&row.ise, pm),
        plus_minus(&row.energy, pm),
        plus_minus(&row.settling_time, pm),
        diverged,
        steps,
        plus_minus(&row.wall_seconds, pm),
        bound,
        decrease,
        contacts,
        paper(0),
        paper(1),
    ]
}

/// The column of the contact figures, shown where some row has them.
const CONTACTS: usize = 12;

const HEADERS: [&str; 15] = [
    "controller",
    "training seeds",
    "IAE",
    "IAE − warm start, paired (runs below / above / within 2 SE)",
    "ISE",
    "energy",
    "settling time [s]",
    "diverged",
    "env steps",
    "training wall time [s]",
    "E[V] ≤ bound",
    "LV + αV ≤ β",
    "min clearance [m] / time in contact [s]",
    "paper's IAE (its claim)",
    "paper's ISE (its claim)",
];

/// The columns of the headline table (README): the indices, divergence, cost, stability and
/// the paper's IAE.
const HEADLINE: [usize; 8] = [0, 2, 4, 7, 9, 10, 11, 13];

/// The columns a paper's table has room for (LaTeX).
const PAPER_COLUMNS: [usize; 8] = [0, 2, 4, 7, 8, 9, 13, 14];

impl PlantTable {
    /// Whether some row reports contacts.
    fn has_contacts(&self) -> bool {
        self.rows.iter().any(|r| r.contacts.is_some())
    }

    /// The Markdown rows (header first) of columns `keep`.
    fn markdown_rows(&self, keep: &[usize]) -> String {
        let header: Vec<&str> = keep.iter().map(|&k| HEADERS[k]).collect();
        let mut out = format!(
            "| {} |\n|{}\n",
            header.join(" | "),
            " --- |".repeat(keep.len())
        );
        for row in &self.rows {
            let cells = cells(row, " ± ");
            let kept: Vec<String> = keep.iter().map(|&k| cells[k].replace('|', "\\|")).collect();
            out.push_str(&format!("| {} |\n", kept.join(" | ")));
        }
        out
    }

    /// The headline table: fewer columns, the same figures (`table-PLANT.headline.md`).
    pub fn headline(&self) -> String {
        self.markdown_rows(&HEADLINE)
    }

    /// The table in Markdown, with a caption that says what ± means.
    pub fn markdown(&self) -> String {
        let keep: Vec<usize> = (0..HEADERS.len())
            .filter(|&k| k != CONTACTS || self.has_contacts())
            .collect();
        let mut out = self.markdown_rows(&keep);
        out.push_str(&format!(
            "\n{}: each learned row's figures are mean ± std over its training seeds, each seed's \
             value its mean over {} evaluation seeds; a model-based row's ± is over the evaluation \
             seeds. Paired: each run's IAE minus the warm start's on the same evaluation seeds \
             (a seed fixes the initial state and every noise stream), its mean over the seeds, \
             then mean ± std over the runs (a model-based row: ± the standard error of its \
             mean), and how many runs lie more than 2 standard errors of their mean below 0, \
             above it, or within. Stability: the share of time points with E[V(e_t)] under its bound and of \
             visited states with LV + αV ≤ β{}.{} The paper's columns are its claims on its own \
             setup, not results of this grid.\n",
            self.plant,
            self.eval_seeds,
            if self
                .rows
                .iter()
                .any(|r| r.stability.as_ref().is_some_and(|s| s.inside.is_some()))
            {
                " (outside / inside the disturbance window)"
            } else {
                ""
            },
            if self.has_contacts() {
                " Contacts (the evaluation's report, plant.contacts = \"report\" unless the \
                 grid sets it: the physics is then the protocol's): the smallest clearance \
                 between the links, the ground and the obstacles over the evaluation seeds \
                 (negative: a penetration that deep) and the mean time in contact."
            } else {
                ""
            }
        ));
        out
    }

    /// The table as CSV, one row per controller, every figure in its own column.
    pub fn csv(&self) -> String {
        let mut out = String::from(
            "plant,controller,kind,runs,runs_planned,iae_mean,iae_std,ise_mean,ise_std,energy_mean,energy_std,settling_time_mean,diverged,episodes,env_steps_mean,wall_seconds_mean,wall_seconds_std,mean_below_bound,satisfied,mean_below_bound_inside,satisfied_inside,paper_iae,paper_ise,min_clearance_mean,min_clearance_std,contact_time_mean,contact_time_std,paired_iae_mean,paired_iae_std,paired_below,paired_above,paired_runs\n",
        );
        let opt = |v: Option<f64>| v.map_or_else(String::new, |v| v.to_string());
        let mean = |s: &Option<Stat>| opt(s.as_ref().map(|s| s.mean));
        let std = |s: &Option<Stat>| opt(s.as_ref().and_then(|s| s.std));
        for row in &self.rows {
            let stability = row.stability.as_ref();
            let contacts = row.contacts.as_ref();
            let paired = row.paired.as_ref();
            let kind = serde_json::to_value(row.kind).expect("a unit enum serializes");
            let fields = [
                self.plant.clone(),
                format!("\"{}\"", row.controller.replace('"', "\"\"")),
                kind.as_str().unwrap_or_default().to_string(),
                row.runs.0.to_string(),
                row.runs.1.to_string(),
                mean(&row.iae),
                std(&row.iae),
                mean(&row.ise),
                std(&row.ise),
                mean(&row.energy),
                std(&row.energy),
                mean(&row.settling_time),
                row.diverged.0.to_string(),
                row.diverged.1.to_string(),
                mean(&row.env_steps),
                mean(&row.wall_seconds),
                std(&row.wall_seconds),
                opt(stability.map(|s| s.mean_below_bound.mean)),
                opt(stability.map(|s| s.satisfied.mean)),
                opt(stability.and_then(|s| s.inside.as_ref()).map(|i| i.0.mean)),
                opt(stability.and_then(|s| s.inside.as_ref()).map(|i| i.1.mean)),
                opt(row.paper.map(|p| p.0)),
                opt(row.paper.map(|p| p.1)),
                mean(&contacts.map(|c| c.min_clearance.clone())),
                std(&contacts.map(|c| c.min_clearance.clone())),
                mean(&contacts.map(|c| c.contact_time.clone())),
                std(&contacts.map(|c| c.contact_time.clone())),
                mean(&paired.map(|p| p.mean.clone())),
                std(&paired.map(|p| p.mean.clone())),
                opt(paired.map(|p| p.below as f64)),
                opt(paired.map(|p| p.above as f64)),
                opt(paired.map(|p| p.standard_error.len() as f64)),
            ];
            out.push_str(&fields.join(","));
            out.push('\n');
        }
        out
    }

    /// The table as a LaTeX `booktabs` table (needs `\usepackage{booktabs}`).
    pub fn latex(&self) -> String {
        let escape = |s: &str| {
            s.replace('\\', "\\textbackslash{}")
                .replace('&', "\\&")
                .replace('%', "\\%")
                .replace('_', "\\_")
                .replace('#', "\\#")
                .replace('^', "\\^{}")
                .replace('|', "\\textbar{}")
                .replace('≤', "$\\le$")
                .replace('α', "$\\alpha$")
                .replace('β', "$\\beta$")
                .replace('—', "--")
        };
        let keep = PAPER_COLUMNS;
        let mut out = format!(
            "\\begin{{table}}[ht]\n\\centering\n\\caption{{{}: mean $\\pm$ std over training seeds ({} evaluation seeds each); the paper's columns are its claims.}}\n\\begin{{tabular}}{{l{}}}\n\\toprule\n",
            escape(&self.plant),
            self.eval_seeds,
            "r".repeat(keep.len() - 1)
        );
        let header: Vec<String> = keep.iter().map(|&k| escape(HEADERS[k])).collect();
        out.push_str(&format!("{} \\\\\n\\midrule\n", header.join(" & ")));
        for row in &self.rows {
            let cells = cells(row, " ± ");
            let kept: Vec<String> = keep
                .iter()
                .map(|&k| escape(&cells[k]).replace(" ± ", " $\\pm$ "))
                .collect();
            out.push_str(&format!("{} \\\\\n", kept.join(" & ")));
        }
        out.push_str("\\bottomrule\n\\end{tabular}\n\\end{table}\n");
        out
    }
}

/// Writes each plant's table into `dir` as `table-PLANT.md`, `.csv`, `.json` and `.tex`, and
/// its headline as `table-PLANT.headline.md`; returns the paths.
pub fn write_tables(dir: &Path, tables: &[PlantTable]) -> Result<Vec<String>> {
    std::fs::create_dir_all(dir).map_err(io_at(dir))?;
    let mut written = Vec::new();
    for table in tables {
        let json = serde_json::to_string_pretty(table).map_err(|e| Error::Io(e.to_string()))?;
        for (ext, text) in [
            ("md", table.markdown()),
            ("headline.md", table.headline()),
            ("csv", table.csv()),
            ("json", json + "\n"),
            ("tex", table.latex()),
        ] {
            let path = dir.join(format!("table-{}.{ext}", table.plant));
            std::fs::write(&path, text).map_err(io_at(&path))?;
            written.push(path.display().to_string());
        }
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stat_is_the_mean_and_the_sample_deviation() {
        let s = Stat::of(vec![2.8613, 2.8513, 2.8597]).unwrap();
        assert!((s.mean - 2.857433).abs() < 1e-6);
        // An earlier grid reported "2.8574 ± 0.0054" over these seeds: the n - 1 deviation.
        assert!((s.std.unwrap() - 0.00537).abs() < 1e-5);
        assert_eq!(Stat::of(vec![1.5]).unwrap().std, None);
        assert!(Stat::of(vec![]).is_none());
    }

    fn row(controller: &str) -> Row {
        Row {
            controller: controller.into(),
            kind: RowKind::Learned,
            runs: (2, 3),
            iae: Stat::of(vec![2.0, 3.0]),
            paired: None,
            ise: Stat::of(vec![1.0, 1.0]),
            energy: None,
            settling_time: None,
            diverged: (1, 40),
            env_steps: Stat::of(vec![1000.0, 1000.0]),
            wall_seconds: Stat::of(vec![10.0, 12.0]),
            stability: None,
            contacts: None,
            paper: Some((3.912, 5.678)),
        }
    }

    #[test]
    fn every_format_carries_the_same_figures() {
        let table = PlantTable {
            plant: "hyperchaos8d".into(),
            eval_seeds: 20,
            rows: vec![row("mtlhrl"), row("a_b & 50% #1")],
        };
        let md = table.markdown();
        assert!(
            md.contains("| mtlhrl | 2 of 3 | 2.5000 ± 0.7071 | — | 1.0000 ± 0.0000 | — |"),
            "{md}"
        );
        assert!(md.contains("| 1 of 40 | 1000 | 11.00 ± 1.41 |"), "{md}");
        let headline = table.headline();
        assert!(
            headline.starts_with("| controller | IAE | ISE | diverged | training wall time [s] |"),
            "{headline}"
        );
        assert!(headline.contains("| mtlhrl | 2.5000 ± 0.7071 | 1.0000 ± 0.0000 | 1 of 40 | 11.00 ± 1.41 | — | — | 3.9120 |"), "{headline}");
        let csv = table.csv();
        let line = csv.lines().nth(1).unwrap();
        assert!(
            line.starts_with("hyperchaos8d,\"mtlhrl\",learned,2,3,2.5,0.7071067811865476,1,0,"),
            "{line}"
        );
        assert!(line.ends_with(",3.912,5.678,,,,,,,,,"), "{line}");
        assert_eq!(
            csv.lines()
                .map(|l| l.matches(',').count())
                .collect::<Vec<_>>()[..2],
            [31, 31]
        );
        // No row reports contacts: no contacts column.
        assert!(!md.contains("clearance"), "{md}");
        let tex = table.latex();
        assert!(
            tex.contains("\\toprule") && tex.contains("\\bottomrule"),
            "{tex}"
        );
        assert!(
            tex.contains("a\\_b \\& 50\\% \\#1 & 2.5000 $\\pm$ 0.7071"),
            "{tex}"
        );
        let json: serde_json::Value = serde_json::to_value(&table).unwrap();
        assert_eq!(json["rows"][0]["iae"]["mean"], 2.5);
        assert_eq!(json["rows"][0]["paper"][0], 3.912);
    }

    #[test]
    fn a_run_reports_its_worst_seed_clearance_and_its_mean_time_in_contact() {
        let eval = |seeds: &[(f64, f64)]| {
            let per_seed: Vec<serde_json::Value> = seeds
                .iter()
                .map(|&(clearance, time)| {
                    serde_json::json!({"seed": 0, "iae": 1.0, "contacts": {"min_clearance": clearance,
                        "between": ["hand", "ground"], "contact_time": time}})
                })
                .collect();
            let metrics = serde_json::json!({"iae": 1.0, "ise": 1.0, "energy": 1.0,
                "peak_u": 1.0, "settling_time": null, "steady_error": 0.0, "return": 0.0});
            let text = serde_json::json!({"mean": metrics, "std": metrics, "seeds": [0, 1],
                "diverged": 0, "per_seed": per_seed});
            TaskOutputs {
                eval: Some(serde_json::from_value(text).unwrap()),
                stability: None,
                trained: None,
                kernels: Vec::new(),
            }
        };
        let runs = [
            eval(&[(-0.5, 14.0), (-0.3, 15.0)]),
            eval(&[(-0.1, 10.0), (0.2, 0.0)]),
        ];
        let figures = ContactFigures::of(&runs.iter().collect::<Vec<_>>()).unwrap();
        // Each run's worst seed (-0.5, -0.1), each run's mean time (14.5, 5.0), then over runs.
        assert_eq!(figures.min_clearance.values, [-0.5, -0.1]);
        assert_eq!(figures.contact_time.values, [14.5, 5.0]);
        let mut with = row("mtlhrl");
        with.contacts = Some(figures);
        let table = PlantTable {
            plant: "arm5dof".into(),
            eval_seeds: 2,
            rows: vec![with, row("ppo")],
        };
        let md = table.markdown();
        assert!(
            md.contains("| min clearance [m] / time in contact [s] |"),
            "{md}"
        );
        assert!(
            md.contains("| -0.3000 ± 0.2828 / 9.7500 ± 6.7175 |"),
            "{md}"
        );
        let csv = table.csv();
        let line = csv.lines().nth(1).unwrap();
        let columns: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
        let first = columns
            .iter()
            .position(|c| *c == "min_clearance_mean")
            .unwrap();
        let figures: Vec<f64> = line.split(',').collect::<Vec<_>>()[first..first + 4]
            .iter()
            .map(|v| v.parse().unwrap())
            .collect();
        // Clearance mean and std, time mean and std (the sample deviations of the two runs).
        for (got, want) in figures
            .iter()
            .zip([-0.3, 0.4 / 2f64.sqrt(), 9.75, 9.5 / 2f64.sqrt()])
        {
            assert!((got - want).abs() < 1e-12, "{line}");
        }
        // A run without contact reports (hyperchaos8d, or an older eval.json) has none.
        let none = eval(&[]);
        assert!(ContactFigures::of(&[&none]).is_none());
    }

    /// An `eval.json` summary with these (seed, IAE) pairs.
    fn evaluation(seeds: &[(u64, f64)]) -> EvalSummary {
        let metrics = serde_json::json!({"iae": 1.0, "ise": 1.0, "energy": 1.0,
            "peak_u": 1.0, "settling_time": null, "steady_error": 0.0, "return": 0.0});
        let per_seed: Vec<serde_json::Value> = seeds
            .iter()
            .map(|&(seed, iae)| serde_json::json!({"seed": seed, "iae": iae}))
            .collect();
        serde_json::from_value(serde_json::json!({"mean": metrics, "std": metrics,
            "seeds": seeds.iter().map(|s| s.0).collect::<Vec<_>>(), "diverged": 0,
            "per_seed": per_seed}))
        .unwrap()
    }

    #[test]
    fn a_row_counts_its_runs_below_above_and_within_the_warm_start() {
        // Difference::of (eval::paired) has the statistics' tests; here a row's summary of its
        // runs and its cell. The warm start spreads by ~1 over seeds; run A is 0.01 below it
        // on every seed (± 0.002), run B the same wobble around it, run C 0.5 above.
        let warm: Vec<(u64, f64)> = (0..20).map(|k| (k, 3.0 + (k as f64 * 1.7).sin())).collect();
        let wobble = |k: u64| 0.002 * (k as f64 * 2.3).cos();
        let shifted = |offset: f64| -> Vec<(u64, f64)> {
            warm.iter()
                .map(|&(k, v)| (k, v + offset + wobble(k)))
                .collect()
        };
        let runs: Vec<TaskOutputs> = [shifted(-0.01), shifted(0.0), shifted(0.5)]
            .iter()
            .map(|seeds| TaskOutputs {
                eval: Some(evaluation(seeds)),
                stability: None,
                trained: None,
                kernels: Vec::new(),
            })
            .collect();
        let warm_start = evaluation(&warm);
        let paired =
            PairedDifference::of(&runs.iter().collect::<Vec<_>>(), Some(&warm_start)).unwrap();
        let mean_wobble = (0..20).map(wobble).sum::<f64>() / 20.0;
        for (got, want) in paired.mean.values.iter().zip([-0.01, 0.0, 0.5]) {
            assert!((got - want - mean_wobble).abs() < 1e-12, "{paired:?}");
        }
        assert_eq!((paired.below, paired.above), (1, 1), "{paired:?}");
        let cell = paired_cell(&Some(paired.clone()), " ± ");
        assert!(cell.ends_with("; 1 below, 1 above, 1 within"), "{cell}");
        // One run (a model-based row): ± is its standard error.
        let one = PairedDifference::of(&[&runs[0]], Some(&warm_start)).unwrap();
        let cell = paired_cell(&Some(one), " ± ");
        assert!(
            cell.starts_with("-0.0") && cell.contains("(SE 0.000"),
            "{cell}"
        );
        assert!(cell.ends_with("; 1 below"), "{cell}");
        // No warm start, or no seed in common: no comparison.
        assert!(PairedDifference::of(&[&runs[0]], None).is_none());
        let elsewhere = TaskOutputs {
            eval: Some(evaluation(&[(40, 1.0), (41, 2.0)])),
            stability: None,
            trained: None,
            kernels: Vec::new(),
        };
        assert!(PairedDifference::of(&[&elsewhere], Some(&warm_start)).is_none());
    }
}
