//! The grid of `mtlhrl reproduce` and its plan: which runs (algorithm × plant × training seed)
//! and model-based rows it holds, and the `mtlhrl` commands each is made of. The plan is data
//! (`plan.json`), so that any executor — the local `--jobs` pool, a Ray cluster — runs the same
//! commands; every path in it is relative to the grid's directory.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::learn::agent::Algo;
use crate::learn::algorithms::{self, ALGORITHMS};

/// The built-in budgets (`configs/reproduce.toml`).
const BUDGETS: &str = include_str!("../../configs/reproduce.toml");

/// The plants a grid covers by default: the paper's two.
pub const PAPER_PLANTS: &[&str] = &["hyperchaos8d", "arm5dof"];

/// What a grid is: its plants, algorithms, training seeds, budget and overrides. Saved as
/// `grid.toml` in the grid's directory; a later command there continues the same grid.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Grid {
    /// Plant ids.
    pub plants: Vec<String>,
    /// Algorithm names (`mtlhrl train --algo`).
    pub algos: Vec<String>,
    /// Training seeds 0..seeds-1.
    pub seeds: u64,
    /// `smoke`, `default`, `paper`, or a number of env steps for every run.
    pub budget: String,
    /// `--set` overrides for every run (an algorithm section's keys only for its algorithms).
    pub overrides: Vec<String>,
}

impl Grid {
    /// Whether this grid is `stored` or holds it whole: the same budget and overrides (every
    /// run done keeps its meaning), at least its seeds, and its plants and algorithms in its
    /// order followed by any new ones (the report's rows keep theirs).
    pub fn grows(&self, stored: &Grid) -> bool {
        self.budget == stored.budget
            && self.overrides == stored.overrides
            && self.seeds >= stored.seeds
            && self.plants.starts_with(&stored.plants)
            && self.algos.starts_with(&stored.algos)
    }
}

impl Default for Grid {
    fn default() -> Self {
        Self {
            plants: PAPER_PLANTS.iter().map(|p| p.to_string()).collect(),
            algos: ALGORITHMS.iter().map(|a| a.name().to_string()).collect(),
            seeds: 3,
            budget: "default".into(),
            overrides: Vec::new(),
        }
    }
}

/// One budget of `configs/reproduce.toml`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct BudgetTable {
    eval_seeds: usize,
    stability_paths: usize,
    set: Vec<String>,
    /// Plant → algorithm name (or `default`) → env steps.
    steps: BTreeMap<String, BTreeMap<String, u64>>,
}

/// An algorithm's overrides under every budget.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct AlgoTable {
    set: Vec<String>,
}

/// `configs/reproduce.toml`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct BudgetFile {
    budget: BTreeMap<String, BudgetTable>,
    algo: BTreeMap<String, AlgoTable>,
}

/// A model-based row of a plant's table: a reference controller at the plant file's gains or
/// at its tuned ones (the warm starts of the training defaults, `configs/training/`).
struct AnchorRow {
    plant: &'static str,
    slug: &'static str,
    label: &'static str,
    set: &'static [&'static str],
}

/// The slug of each plant's anchor that is its training defaults' warm start: the row every
/// other row is compared with, seed by seed.
const WARM_START: &str = "reference-tuned";

/// The name of `plant`'s warm-start anchor task.
pub fn warm_start_task(plant: &str) -> String {
    format!("anchor-{plant}-{WARM_START}")
}

const ANCHORS: &[AnchorRow] = &[
    AnchorRow {
        plant: "hyperchaos8d",
        slug: "reference",
        label: "reference: feedback linearization + LQR, R = 0.01 (plant file)",
        set: &[],
    },
    AnchorRow {
        plant: "hyperchaos8d",
        slug: "reference-continuous",
        label: "reference, tuned in continuous time: LQR R = 1e-4",
        set: &["controller.feedback_lqr.action_weight=0.0001"],
    },
    AnchorRow {
        plant: "hyperchaos8d",
        slug: WARM_START,
        label: "reference, tuned: LQR on the held action, R = 1e-6 (MTLHRL's warm start)",
        set: &[
            "controller.feedback_lqr.action_weight=0.000001",
            "controller.feedback_lqr.design=\"sampled\"",
        ],
    },
    AnchorRow {
        plant: "arm5dof",
        slug: "reference",
        label: "reference: computed torque, omega = 10, zeta = 1 (plant file)",
        set: &[],
    },
    AnchorRow {
        plant: "arm5dof",
        slug: WARM_START,
        label: "reference, tuned: computed torque on a Kalman filter's estimate, omega = 30, zeta = 1.5 (MTLHRL's warm start)",
        set: &[
            "controller.computed_torque.natural_frequency=30",
            "controller.computed_torque.damping_ratio=1.5",
            "controller.computed_torque.observer.enabled=true",
        ],
    },
    AnchorRow {
        plant: "arm",
        slug: "reference",
        label: "reference: computed torque, omega = 10, zeta = 1 (plant file)",
        set: &[],
    },
    AnchorRow {
        plant: "arm",
        slug: WARM_START,
        label: "reference, tuned: computed torque on a Kalman filter's estimate, omega = 20, zeta = 1 (MTLHRL's warm start)",
        set: &[
            "controller.computed_torque.natural_frequency=20",
            "controller.computed_torque.damping_ratio=1",
            "controller.computed_torque.observer.enabled=true",
        ],
    },
];

/// What a task is.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum TaskKind {
    /// A training run, its evaluation and its stability evidence.
    Run {
        /// Algorithm name.
        algo: String,
        /// Training seed.
        seed: u64,
        /// Its budget in env steps.
        total_steps: u64,
    },
    /// A model-based controller's evaluation.
    Anchor,
}

/// One `mtlhrl` command of a task.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Step {
    /// `train`, `eval` or `stability`.
    pub name: String,
    /// The command's arguments (after the binary), run in the grid's directory.
    pub args: Vec<String>,
    /// The arguments instead of `args` when `resume_when` exists (a training run's checkpoint).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub resume: Option<Vec<String>>,
    /// The path whose presence `resume` needs.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub resume_when: Option<String>,
    /// The step is done when this path exists. The command writes `OUTPUT.partial` (its stdout
    /// there when `stdout`, else the path its arguments name), renamed to it on success, so
    /// that a present output is a whole one. A step without one (training) always runs:
    /// resuming a finished run changes nothing.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub output: Option<String>,
    /// The command's stdout is its output.
    #[serde(default)]
    pub stdout: bool,
}

/// A unit of work of the grid: one (algorithm, plant, seed) run or one model-based row. It is
/// idempotent: run again, it skips the steps whose outputs exist and resumes training from its
/// checkpoint (which is how an interrupted or retried task goes on).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Task {
    /// Its name (`ALGO-PLANT-sSEED`, `anchor-PLANT-NAME`), unique in the grid.
    pub name: String,
    /// Plant id.
    pub plant: String,
    /// Its row in the plant's table.
    pub label: String,
    /// What it is.
    #[serde(flatten)]
    pub kind: TaskKind,
    /// Its directory, relative to the grid's.
    pub dir: String,
    /// Its commands, in order.
    pub steps: Vec<Step>,
}

impl Task {
    /// The step a run of this task starts at: the one after the last whose output exists.
    pub fn first_pending(&self, root: &std::path::Path) -> usize {
        self.steps
            .iter()
            .rposition(|s| s.output.as_ref().is_some_and(|o| root.join(o).exists()))
            .map_or(0, |k| k + 1)
    }

    /// Its training budget in env steps (0 for a model-based row).
    pub fn budget(&self) -> u64 {
        match self.kind {
            TaskKind::Run { total_steps, .. } => total_steps,
            TaskKind::Anchor => 0,
        }
    }

    /// Whether every step's output exists.
    pub fn done(&self, root: &std::path::Path) -> bool {
        self.first_pending(root) == self.steps.len()
    }
}

/// The grid's tasks and the settings they were planned with.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    /// The grid.
    pub grid: Grid,
    /// Evaluation seeds of every evaluation.
    pub eval_seeds: usize,
    /// Monte-Carlo paths of every stability run.
    pub stability_paths: usize,
    /// The tasks: the model-based rows, then the runs (plant, algorithm, seed).
    pub tasks: Vec<Task>,
}

/// An override's section (`[train]` for a bare key).
fn section_of(item: &str) -> &str {
    let key = item.split_once('=').map_or(item, |(k, _)| k).trim();
    key.split_once('.').map_or("train", |(s, _)| s)
}

/// Whether an override applies to a run of `algo`: an algorithm section's keys only to the
/// algorithms that read it, every other key to all.
fn applies_to(item: &str, algo: Algo) -> bool {
    let section = section_of(item);
    !algorithms::is_section(section) || section == algo.section()
}

/// The overrides an evaluation of the grid's plant takes from the grid's: `[plant]` and
/// `[eval]` keys (a trained policy's controller and algorithm come from its checkpoint).
/// Whether `plant` under `overrides` differs from its model (a parameter error set).
fn randomized(plant: &str, overrides: &[String]) -> Result<bool> {
    let config = crate::eval::run::RunConfig::load(plant, None, overrides, None)?;
    let built = crate::plant::build_plant(plant, &config.plant_table)?;
    Ok(!built.spec().unmodelled.is_empty())
}

pub(crate) fn evaluation_overrides(overrides: &[String]) -> Vec<String> {
    overrides
        .iter()
        .filter(|o| matches!(section_of(o), "plant" | "eval"))
        .cloned()
        .collect()
}

fn sets(overrides: &[String]) -> Vec<String> {
    overrides
        .iter()
        .flat_map(|o| ["--set".to_string(), o.clone()])
        .collect()
}

fn strings(items: &[&str]) -> Vec<String> {
    items.iter().map(|s| s.to_string()).collect()
}

/// What every evaluation of a plant sets before the grid's overrides: the arm reports its
/// contacts (its physics unchanged, so the indices are the protocol's) for the tables' clearance
/// column.
const EVALUATION_REPORTS: [(&str, &str); 1] = [(crate::plant::arm::ID, "plant.contacts=report")];

/// The evaluation step of a controller into `dir`: `eval.json` and seed 0's trajectory.
fn eval_step(plant: &str, controller: &str, dir: &str, seeds: usize, set: &[String]) -> Step {
    let mut args = strings(&["eval", "--plant", plant, "--controller", controller]);
    args.extend(strings(&[
        "--seeds",
        &seeds.to_string(),
        "--format",
        "json",
    ]));
    args.extend(strings(&["--trajectory", &format!("{dir}/trajectory.csv")]));
    let reports = EVALUATION_REPORTS
        .iter()
        .filter(|(p, _)| *p == plant)
        .map(|(_, set)| set.to_string());
    args.extend(sets(
        &reports.chain(set.iter().cloned()).collect::<Vec<_>>(),
    ));
    Step {
        name: "eval".into(),
        args,
        resume: None,
        resume_when: None,
        output: Some(format!("{dir}/eval.json")),
        stdout: true,
    }
}

impl Grid {
    /// Checks the grid: known plants and algorithms, at least one of each, a known budget.
    pub fn validate(&self) -> Result<()> {
        if self.plants.is_empty() || self.algos.is_empty() || self.seeds == 0 {
            return Err(Error::Config(
                "a grid needs at least one plant, one algorithm and one seed".into(),
            ));
        }
        for plant in &self.plants {
            crate::plant::entry(plant)?;
        }
        for name in &self.algos {
            algorithms::named(name)?;
        }
        for (list, what) in [(&self.plants, "plant"), (&self.algos, "algorithm")] {
            let mut sorted = list.clone();
            sorted.sort();
            sorted.dedup();
            if sorted.len() != list.len() {
                return Err(Error::Config(format!("a {what} is named twice: {list:?}")));
            }
        }
        self.budget_table(&budget_file()?)?;
        Ok(())
    }

    /// The budget's table in `file` (a number: `default`'s with every run at that many steps).
    fn budget_table(&self, file: &BudgetFile) -> Result<(BudgetTable, Option<u64>)> {
        let (name, steps) = match self.budget.parse::<u64>() {
            Ok(0) => return Err(Error::Config("--budget N needs N >= 1 env steps".into())),
            Ok(n) => ("default", Some(n)),
            Err(_) => (self.budget.as_str(), None),
        };
        let names: Vec<&String> = file.budget.keys().collect();
        let table = file.budget.get(name).cloned().ok_or_else(|| {
            Error::Config(format!(
                "unknown budget '{name}': one of {names:?}, or a number of env steps"
            ))
        })?;
        Ok((table, steps))
    }

    /// The tasks of this grid, with their commands.
    pub fn plan(&self) -> Result<Plan> {
        self.validate()?;
        let file = budget_file()?;
        let (budget, fixed_steps) = self.budget_table(&file)?;
        let eval_set = evaluation_overrides(&self.overrides);
        let mut tasks = Vec::new();
        for plant in &self.plants {
            for anchor in ANCHORS.iter().filter(|a| a.plant == plant) {
                let name = format!("anchor-{plant}-{}", anchor.slug);
                let dir = format!("anchors/{name}");
                let mut set = strings(anchor.set);
                set.extend(eval_set.iter().cloned());
                tasks.push(Task {
                    name,
                    plant: plant.clone(),
                    label: anchor.label.into(),
                    kind: TaskKind::Anchor,
                    steps: vec![eval_step(plant, "reference", &dir, budget.eval_seeds, &set)],
                    dir,
                });
                // Under parameter error, the warm start's law on each episode's true plant too:
                // what a perfect model would give it.
                if anchor.slug == WARM_START && randomized(plant, &eval_set)? {
                    let name = format!("anchor-{plant}-oracle");
                    let dir = format!("anchors/{name}");
                    set.push("controller.oracle=true".into());
                    tasks.push(Task {
                        name,
                        plant: plant.clone(),
                        label: "oracle: the warm start's law on each episode's true plant".into(),
                        kind: TaskKind::Anchor,
                        steps: vec![eval_step(plant, "reference", &dir, budget.eval_seeds, &set)],
                        dir,
                    });
                }
            }
        }
        for plant in &self.plants {
            let plant_steps = budget.steps.get(plant.as_str());
            for name in &self.algos {
                let algo = algorithms::named(name)?;
                let total_steps = match fixed_steps {
                    Some(n) => n,
                    None => plant_steps
                        .and_then(|s| s.get(name).or_else(|| s.get("default")))
                        .copied()
                        .ok_or_else(|| {
                            Error::Config(format!(
                                "budget '{}' has no steps for {plant}",
                                self.budget
                            ))
                        })?,
                };
                let mut train_set = vec![format!("total_steps={total_steps}")];
                train_set.extend(budget.set.iter().cloned());
                train_set.extend(
                    file.algo
                        .get(name)
                        .map(|a| a.set.clone())
                        .unwrap_or_default(),
                );
                train_set.extend(self.overrides.iter().cloned());
                train_set.retain(|o| applies_to(o, algo));
                for seed in 0..self.seeds {
                    let name = format!("{name}-{plant}-s{seed}");
                    let dir = format!("runs/{name}");
                    let checkpoint = format!("checkpoint:{dir}");
                    let mut args = strings(&["train", "--algo", algo.name(), "--plant", plant]);
                    args.extend(strings(&["--seed", &seed.to_string(), "--out", &dir]));
                    args.extend(sets(&train_set));
                    let train = Step {
                        name: "train".into(),
                        args,
                        resume: Some(strings(&["train", "--resume", &dir])),
                        resume_when: Some(format!("{dir}/checkpoint")),
                        output: None,
                        stdout: false,
                    };
                    let eval = eval_step(plant, &checkpoint, &dir, budget.eval_seeds, &eval_set);
                    let mut args = strings(&["stability", "--plant", plant]);
                    args.extend(strings(&["--controller", &checkpoint]));
                    args.extend(strings(&["--paths", &budget.stability_paths.to_string()]));
                    args.extend(strings(&["--out", &format!("{dir}/stability.partial")]));
                    args.extend(sets(&eval_set));
                    let stability = Step {
                        name: "stability".into(),
                        args,
                        resume: None,
                        resume_when: None,
                        output: Some(format!("{dir}/stability")),
                        stdout: false,
                    };
                    tasks.push(Task {
                        name,
                        plant: plant.clone(),
                        label: algo.name().into(),
                        kind: TaskKind::Run {
                            algo: algo.name().into(),
                            seed,
                            total_steps,
                        },
                        dir,
                        steps: vec![train, eval, stability],
                    });
                }
            }
        }
        Ok(Plan {
            grid: self.clone(),
            eval_seeds: budget.eval_seeds,
            stability_paths: budget.stability_paths,
            tasks,
        })
    }
}

/// The built-in budgets, parsed.
fn budget_file() -> Result<BudgetFile> {
    toml::from_str(BUDGETS).map_err(|e| Error::Config(format!("configs/reproduce.toml: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_warm_start_anchor_is_its_plant_s_training_defaults_law() {
        use crate::eval::run::RunConfig;
        for anchor in ANCHORS.iter().filter(|a| a.slug == WARM_START) {
            let plant = anchor.plant;
            let set: Vec<String> = anchor.set.iter().map(|s| s.to_string()).collect();
            let anchored = RunConfig::load(plant, None, &set, None).unwrap();
            let trained = RunConfig::load_with(plant, None, &[], None, true).unwrap();
            assert_eq!(anchored.controller, trained.controller, "{plant}");
            // And the law differs from the plant file's, so the comparison has teeth.
            let plain = RunConfig::load(plant, None, &[], None).unwrap();
            assert_ne!(plain.controller, trained.controller, "{plant}");
        }
    }

    fn arg_after<'a>(step: &'a Step, flag: &str) -> Vec<&'a str> {
        step.args
            .windows(2)
            .filter(|w| w[0] == flag)
            .map(|w| w[1].as_str())
            .collect()
    }

    #[test]
    fn the_default_grid_is_every_algorithm_on_both_plants_with_the_model_based_rows() {
        let plan = Grid::default().plan().unwrap();
        let runs = plan
            .tasks
            .iter()
            .filter(|t| matches!(t.kind, TaskKind::Run { .. }));
        assert_eq!(runs.count(), 8 * 2 * 3);
        // The model-based rows: three on hyperchaos8d (the plant file's LQR, the continuous
        // and the sampled tuned ones), two on the arm.
        assert_eq!(plan.tasks.len(), 8 * 2 * 3 + 5);
        let mut names: Vec<&str> = plan.tasks.iter().map(|t| t.name.as_str()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), plan.tasks.len(), "task names are unique");
        assert_eq!((plan.eval_seeds, plan.stability_paths), (20, 200));
        // Each plant's rows are compared with its warm start, which the plan must hold.
        for plant in PAPER_PLANTS {
            let warm = plan.tasks.iter().find(|t| t.name == warm_start_task(plant));
            assert!(
                warm.is_some_and(|t| t.kind == TaskKind::Anchor && t.label.contains("warm start")),
                "{plant}"
            );
        }
    }

    #[test]
    fn a_grid_under_parameter_error_adds_the_oracle_row_of_its_warm_start() {
        let grid = |overrides: &[&str]| Grid {
            plants: vec!["hyperchaos8d".into()],
            overrides: strings(overrides),
            ..Grid::default()
        };
        let oracle = |plan: &Plan| {
            plan.tasks
                .iter()
                .find(|t| t.name == "anchor-hyperchaos8d-oracle")
                .cloned()
        };
        assert!(oracle(&grid(&[]).plan().unwrap()).is_none());
        // A nominal value set is no parameter error.
        assert!(oracle(&grid(&["plant.input_gain=1.0"]).plan().unwrap()).is_none());
        let plan = grid(&["plant.input_gain=[1.0,2.0]"]).plan().unwrap();
        let task = oracle(&plan).expect("the oracle row");
        let warm = plan
            .tasks
            .iter()
            .find(|t| t.name == warm_start_task("hyperchaos8d"))
            .unwrap();
        let mut expected = arg_after(&warm.steps[0], "--set");
        expected.push("controller.oracle=true");
        assert_eq!(arg_after(&task.steps[0], "--set"), expected);
        assert!(expected.contains(&"plant.input_gain=[1.0,2.0]"));
    }

    #[test]
    fn budgets_give_each_algorithm_its_steps_and_sections_reach_only_their_algorithms() {
        let grid = Grid {
            overrides: vec![
                "ppo.clip=0.1".into(),
                "plant.dt=0.01".into(),
                "seed=9".into(),
            ],
            ..Grid::default()
        };
        let plan = grid.plan().unwrap();
        let task = |name: &str| plan.tasks.iter().find(|t| t.name == name).unwrap();
        let sets = |name: &str| arg_after(&task(name).steps[0], "--set");
        let ppo = sets("ppo-arm5dof-s1");
        assert_eq!(ppo[0], "total_steps=300000");
        assert!(ppo.contains(&"ppo.clip=0.1") && ppo.contains(&"eval_every=100000"));
        let sac = sets("sac-hyperchaos8d-s0");
        assert_eq!(sac[0], "total_steps=30000");
        assert!(sac.contains(&"sac.actor.width=64") && !sac.contains(&"ppo.clip=0.1"));
        assert_eq!(
            sets("mtlhrl-no-lyapunov-arm5dof-s2")[0],
            "total_steps=60000"
        );
        // The command's --set comes last, so it has the last word.
        assert_eq!(sac.last(), Some(&"seed=9"));
        // Evaluations take the plant's keys only, after the arm's contact report.
        let eval = &task("ppo-arm5dof-s1").steps[1];
        assert_eq!(
            arg_after(eval, "--set"),
            vec!["plant.contacts=report", "plant.dt=0.01"]
        );
        assert_eq!(
            arg_after(eval, "--controller"),
            vec!["checkpoint:runs/ppo-arm5dof-s1"]
        );
        let eval = &task("ppo-hyperchaos8d-s1").steps[1];
        assert_eq!(arg_after(eval, "--set"), vec!["plant.dt=0.01"]);
        let number = Grid {
            budget: "1234".into(),
            ..Grid::default()
        };
        let plan = number.plan().unwrap();
        assert!(plan.tasks.iter().all(|t| match t.kind {
            TaskKind::Run { total_steps, .. } => total_steps == 1234,
            TaskKind::Anchor => true,
        }));
    }

    #[test]
    fn a_bad_grid_is_refused_by_name() {
        let cases = [
            (
                Grid {
                    algos: vec!["td3".into()],
                    ..Grid::default()
                },
                "td3",
            ),
            (
                Grid {
                    plants: vec!["cartpole".into()],
                    ..Grid::default()
                },
                "cartpole",
            ),
            (
                Grid {
                    budget: "huge".into(),
                    ..Grid::default()
                },
                "huge",
            ),
            (
                Grid {
                    budget: "0".into(),
                    ..Grid::default()
                },
                "N >= 1",
            ),
            (
                Grid {
                    seeds: 0,
                    ..Grid::default()
                },
                "one seed",
            ),
            (
                Grid {
                    algos: vec!["ppo".into(), "ppo".into()],
                    ..Grid::default()
                },
                "twice",
            ),
        ];
        for (grid, word) in cases {
            let err = grid.plan().unwrap_err().to_string();
            assert!(err.contains(word), "{err}");
        }
    }

    #[test]
    fn a_task_starts_after_its_last_finished_step() {
        let plan = Grid::default().plan().unwrap();
        let task = plan
            .tasks
            .iter()
            .find(|t| t.name == "mtlhrl-arm5dof-s0")
            .unwrap();
        let root = std::env::temp_dir().join(format!("mtlhrl-grid-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        std::fs::create_dir_all(root.join(&task.dir)).unwrap();
        assert_eq!(task.first_pending(&root), 0);
        std::fs::write(root.join(&task.dir).join("eval.json"), "{}").unwrap();
        assert_eq!(task.first_pending(&root), 2);
        std::fs::create_dir(root.join(&task.dir).join("stability")).unwrap();
        assert!(task.done(&root));
        std::fs::remove_dir_all(&root).unwrap();
    }
}
