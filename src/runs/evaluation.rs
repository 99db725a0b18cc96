//! Evaluation jobs: the protocol of `mtlhrl eval` (K seeds, the paper's indices) run by the
//! server for a remote client, on a model-based controller or a run's trained policy
//! (`run:ID`, its latest checkpoint), alone or paired seed by seed with another (`against`).
//! One job at a time, in submission order, in a worker thread of the server (an evaluation draws no random numbers of burn's, so it shares the
//! process safely). Each job lives in `DATA/evaluations/ID/`: `job.json` (request, status,
//! error), then `result.json`, exactly the report `mtlhrl eval --format json` prints. A job left
//! unfinished by a stopped server runs again when the next one opens the directory.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result, io_at};
use crate::eval::paired::PairedComparison;
use crate::eval::protocol::evaluate;
use crate::eval::report::EvalOutput;
use crate::eval::run::RunConfig;
use crate::runs::{RunManager, RunStatus, now, toml_value, write_json};

/// Most seeds one job may ask for.
pub const MAX_SEEDS: usize = 200;

/// Most control steps one job may take over all its seeds (200 seeds of the arm's 3000-step
/// episodes are 600 000): a long horizon through `config` cannot hold the one worker for hours.
pub const MAX_STEPS: usize = 2_000_000;

/// Most nominal physics one job may take over all its seeds, seconds (its control steps times
/// the plant's nominal cost of one with its substeps: the terms of `--max-step-ms`), so that
/// `plant.substeps` cannot hold the one worker for hours either.
pub const MAX_PHYSICS_SECONDS: f64 = 120.0;

/// Most jobs queued at once.
pub const MAX_QUEUED: usize = 64;

/// What a client asks for: `controller` on `plant` over `seeds` seeds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvaluationRequest {
    /// The plant id.
    pub plant: String,
    /// `reference`, `pd`, `zero`, ... (`mtlhrl plants`), or `run:ID` (a run's latest checkpoint).
    pub controller: String,
    /// Also this controller (the names of `controller`) on the same seeds: the report's
    /// `paired` then holds IAE, ISE and energy minus its, seed by seed (`mtlhrl eval --against`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub against: Option<String>,
    /// Seeds 0..seeds-1 (the plant file's `eval.seeds` when absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seeds: Option<usize>,
    /// The `[plant]` and `[controller]` keys of the plant's training defaults under `config`
    /// (`mtlhrl eval --training-defaults`).
    #[serde(default)]
    pub training_defaults: bool,
    /// Overrides `section.key: value` of `[plant]`, `[controller]` and `[eval]`.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub config: BTreeMap<String, serde_json::Value>,
}

/// What `job.json` holds.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct EvaluationRecord {
    /// The job's id.
    pub id: String,
    /// What was asked for.
    pub request: EvaluationRequest,
    /// Queued, running, finished or failed.
    pub status: RunStatus,
    /// A failed job's error.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// Submission time, seconds since the Unix epoch.
    pub created: f64,
}

struct State {
    jobs: BTreeMap<u64, EvaluationRecord>,
    /// The jobs whose `job.json` the server could not read when it opened the directory, with
    /// why: reported by `get`, their ids never given out again.
    unreadable: BTreeMap<u64, String>,
    queue: std::collections::VecDeque<u64>,
    next: u64,
}

/// The server's evaluation jobs.
pub struct Evaluations {
    root: PathBuf,
    runs: Arc<RunManager>,
    state: Mutex<State>,
    queued: Condvar,
}

fn number(id: &str) -> Option<u64> {
    id.strip_prefix("eval-")?.parse().ok()
}

impl Evaluations {
    /// The jobs in `data_dir/evaluations` (created if missing), unfinished ones queued again;
    /// one whose record cannot be read is skipped (with a message) and reported by `get`, the
    /// others kept; `runs` resolves `run:ID`. Starts the worker when `work` (a server with `--max-runs 0`
    /// queues jobs without running them, as it does training runs).
    pub fn open(data_dir: &Path, runs: Arc<RunManager>, work: bool) -> Result<Arc<Self>> {
        let root = data_dir.join("evaluations");
        std::fs::create_dir_all(&root).map_err(io_at(&root))?;
        let (mut jobs, mut unreadable) = (BTreeMap::new(), BTreeMap::new());
        for entry in std::fs::read_dir(&root).map_err(io_at(&root))? {
            let dir = entry.map_err(io_at(&root))?.path();
            let file = dir.join("job.json");
            if !file.is_file() {
                continue;
            }
            let read = std::fs::read_to_string(&file)
                .map_err(|e| e.to_string())
                .and_then(|text| {
                    serde_json::from_str::<EvaluationRecord>(&text).map_err(|e| e.to_string())
                });
            // One unreadable record does not keep the server (and every other job) down.
            let mut record = match read {
                Ok(record) => record,
                Err(e) => {
                    tracing::error!(error = %e, "skipping an evaluation whose record cannot be read");
                    eprintln!("mtlhrl serve: skipping {}: {e}", file.display());
                    let name = dir.file_name().map(|n| n.to_string_lossy().to_string());
                    if let Some(n) = name.as_deref().and_then(number) {
                        unreadable.insert(n, e);
                    }
                    continue;
                }
            };
            if record.status == RunStatus::Running {
                record.status = RunStatus::Queued;
            }
            if let Some(n) = number(&record.id) {
                jobs.insert(n, record);
            }
        }
        let queue = jobs
            .iter()
            .filter(|(_, r)| r.status == RunStatus::Queued)
            .map(|(n, _)| *n)
            .collect();
        let last = jobs.keys().chain(unreadable.keys()).max();
        let next = last.map_or(1, |n| n + 1);
        let evaluations = Arc::new(Self {
            root,
            runs,
            state: Mutex::new(State {
                jobs,
                unreadable,
                queue,
                next,
            }),
            queued: Condvar::new(),
        });
        if work {
            let worker = evaluations.clone();
            std::thread::spawn(move || worker.work());
        }
        Ok(evaluations)
    }

    fn lock(&self) -> MutexGuard<'_, State> {
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn dir(&self, id: &str) -> PathBuf {
        self.root.join(id)
    }

    fn persist(&self, record: &EvaluationRecord) -> Result<()> {
        write_json(&self.dir(&record.id), "job.json", record)
    }

    /// The controller `name` (a model-based one, or a run's latest checkpoint).
    fn controller(
        &self,
        name: &str,
        plant: &dyn crate::plant::Plant,
        run: &RunConfig,
    ) -> Result<Box<dyn crate::control::Controller>> {
        self.runs.controller(name, plant, &run.controller)
    }

    /// The job's controllers: its own, then the one it is compared with.
    fn names(request: &EvaluationRequest) -> impl Iterator<Item = &str> {
        std::iter::once(request.controller.as_str()).chain(request.against.as_deref())
    }

    /// The job's effective config.
    fn config(request: &EvaluationRequest) -> Result<RunConfig> {
        super::refuse_paths(crate::plant::entry(&request.plant)?, &request.config)?;
        let overrides = request
            .config
            .iter()
            .map(|(k, v)| Ok(format!("{k}={}", toml_value(k, v)?)))
            .collect::<Result<Vec<_>>>()?;
        if request.seeds.is_some_and(|n| !(1..=MAX_SEEDS).contains(&n)) {
            return Err(Error::Config(format!("seeds must be 1 to {MAX_SEEDS}")));
        }
        let run = RunConfig::load_with(
            &request.plant,
            None,
            &overrides,
            request.seeds,
            request.training_defaults,
        )?;
        if !(1..=MAX_SEEDS).contains(&run.eval.seeds) {
            return Err(Error::Config(format!(
                "eval.seeds must be 1 to {MAX_SEEDS}"
            )));
        }
        Ok(run)
    }

    /// Runs the protocol for `request`: the report `mtlhrl eval --format json` prints.
    fn evaluate(&self, request: &EvaluationRequest) -> Result<serde_json::Value> {
        let run = Self::config(request)?;
        let mut plant = crate::plant::build_plant(&request.plant, &run.plant_table)?;
        let mut controller = self.controller(&request.controller, plant.as_ref(), &run)?;
        let (report, _) = evaluate(
            plant.as_mut(),
            controller.as_mut(),
            &request.controller,
            &run.eval,
        )?;
        let paired = match &request.against {
            Some(name) => {
                let mut law = self.controller(name, plant.as_ref(), &run)?;
                let paired = PairedComparison::against(
                    &report,
                    plant.as_mut(),
                    law.as_mut(),
                    name,
                    &run.eval,
                )?;
                Some(paired)
            }
            None => None,
        };
        let output = EvalOutput {
            report: &report,
            prediction: None,
            paired: paired.as_ref(),
            config: &run.table,
        };
        serde_json::to_value(&output).map_err(|e| Error::Io(format!("serializing the report: {e}")))
    }

    /// Checks `request` (plant, controller, config) and queues it; a bad request changes
    /// nothing.
    pub fn submit(&self, request: EvaluationRequest) -> Result<EvaluationRecord> {
        let run = Self::config(&request)?;
        let plant = crate::plant::build_plant(&request.plant, &run.plant_table)?;
        let controllers = Self::names(&request).count();
        let steps = (run.eval.episodes() * controllers).saturating_mul(plant.spec().max_steps);
        if steps > MAX_STEPS {
            return Err(Error::Config(format!(
                "{controllers} controller(s) over {} episodes ({} seeds, {} draws) of {} steps are {steps} control steps, over the {MAX_STEPS} a job may take",
                run.eval.episodes(),
                run.eval.seeds,
                run.eval.draws.max(1),
                plant.spec().max_steps
            )));
        }
        let step_ns = crate::plant::entry(&request.plant)?.step_ns(plant.spec());
        let seconds = steps as f64 * step_ns / 1e9;
        if seconds > MAX_PHYSICS_SECONDS {
            return Err(Error::Config(format!(
                "{steps} control steps of about {:.1} us of physics each (the plant's {} substeps included) are {seconds:.0} s of physics, over the {MAX_PHYSICS_SECONDS} s a job may take: fewer seeds, a shorter horizon or fewer substeps",
                step_ns / 1e3,
                plant.spec().substeps
            )));
        }
        if request.against.is_some() {
            PairedComparison::check_seeds(run.eval.seeds)?;
        }
        for name in Self::names(&request) {
            match name.strip_prefix("run:") {
                Some(id) => drop(self.runs.policy_of(id, &request.plant)?),
                None => drop(self.controller(name, plant.as_ref(), &run)?),
            }
        }
        let mut state = self.lock();
        if state.queue.len() >= MAX_QUEUED {
            return Err(Error::QueueFull(format!(
                "{} evaluations are queued, the most this service holds ({MAX_QUEUED}): wait for one to finish",
                state.queue.len()
            )));
        }
        let n = state.next;
        let record = EvaluationRecord {
            id: format!("eval-{n}"),
            request,
            status: RunStatus::Queued,
            error: None,
            created: now(),
        };
        self.persist(&record)?;
        state.next += 1;
        state.jobs.insert(n, record.clone());
        state.queue.push_back(n);
        drop(state);
        self.queued.notify_all();
        Ok(record)
    }

    /// A job and, once it has finished, its report.
    pub fn get(&self, id: &str) -> Result<(EvaluationRecord, Option<serde_json::Value>)> {
        let unknown = || Error::UnknownEvaluation(id.to_string());
        let n = number(id).ok_or_else(unknown)?;
        let state = self.lock();
        if let Some(why) = state.unreadable.get(&n) {
            return Err(Error::Conflict(format!(
                "evaluation {id}'s record (job.json) could not be read when the server started ({why}); the server kept every other job"
            )));
        }
        let record = state.jobs.get(&n).cloned().ok_or_else(unknown)?;
        drop(state);
        let result = match record.status {
            RunStatus::Finished => {
                let path = self.dir(id).join("result.json");
                let text = std::fs::read_to_string(&path).map_err(io_at(&path))?;
                Some(
                    serde_json::from_str(&text)
                        .map_err(|e| Error::Io(format!("{}: {e}", path.display())))?,
                )
            }
            _ => None,
        };
        Ok((record, result))
    }

    fn set(&self, n: u64, status: RunStatus, error: Option<String>) {
        let mut state = self.lock();
        if let Some(record) = state.jobs.get_mut(&n) {
            record.status = status;
            record.error = error;
            let record = record.clone();
            if let Err(e) = self.persist(&record) {
                tracing::error!(job = record.id, error = %e, "cannot record an evaluation's status");
            }
        }
    }

    /// Runs the queued jobs one after the other, for the life of the server.
    fn work(self: Arc<Self>) {
        loop {
            let (n, record) = {
                let mut state = self.lock();
                loop {
                    if let Some(n) = state.queue.pop_front() {
                        break (n, state.jobs[&n].clone());
                    }
                    state = self.queued.wait(state).unwrap_or_else(|e| e.into_inner());
                }
            };
            self.set(n, RunStatus::Running, None);
            // A panic in one job fails that job, not the worker (and every job after it).
            let written = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                self.evaluate(&record.request)
                    .and_then(|report| write_json(&self.dir(&record.id), "result.json", &report))
            }))
            .unwrap_or_else(|_| Err(Error::Numerical("the evaluation panicked".into())));
            match written {
                Ok(()) => self.set(n, RunStatus::Finished, None),
                Err(e) => self.set(n, RunStatus::Failed, Some(e.to_string())),
            }
        }
    }
}
