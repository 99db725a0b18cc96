//! The training daemon's runs (DESIGN §4; issue #16): training runs submitted to `mtlhrl serve`.
//! Each run lives in its own directory under the data dir and trains as a child process of the
//! `mtlhrl` binary (`train --out`, then `train --resume` from its checkpoint: one run per
//! process, because burn's generator is global), at most `max_runs` at once, the rest queued in
//! submission order. Every transition is written to the run's `run.json` before it is reported,
//! so a server restarted after any stop, `kill -9` included, lists every run and requeues the
//! unfinished ones, which resume from their last checkpoint and end bit for bit as an
//! uninterrupted run would.
//!
//! Layout: `DATA/runs/ID/run.json` (the request, the status, the error), `DATA/runs/ID/log.txt`
//! (the children's output), `DATA/runs/ID/train/` (the training run: `config.toml`,
//! `curve.csv`, `episodes.csv`, `checkpoint/`).

pub mod evaluation;
pub mod policy;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result, io_at};
use crate::learn::checkpoint;
use crate::learn::run::TrainRequest;

/// Most env steps one run may take (its `total_steps`, also on a resume).
pub const MAX_RUN_STEPS: u64 = 10_000_000;
/// Most nominal physics one run may take, seconds (its `total_steps` times the plant's nominal
/// cost of a control step with its substeps: the terms of `--max-step-ms`).
pub const MAX_RUN_PHYSICS_SECONDS: f64 = 4.0 * 3600.0;
/// The largest seed a run takes: `train.seed` is a TOML integer (below 2^63), and this is the
/// largest double below that, so that the document's `maximum` states it exactly.
pub const MAX_SEED: u64 = 9_223_372_036_854_774_784;
/// Most runs queued at once (submitted or resumed and not yet started).
pub const MAX_QUEUED_RUNS: usize = 64;

/// What a client asks for: a training run of `algo` on `plant`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunRequest {
    /// The algorithm, as `mtlhrl train --algo` names it (`sac`, `mtlhrl-no-lyapunov`, ...).
    pub algo: String,
    /// The plant id.
    pub plant: String,
    /// The run's seed (`train.seed`; 0 when absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// Overrides `section.key: value`, as `mtlhrl train --set section.key=value` takes them
    /// (a key without a section is a `[train]` key).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub config: BTreeMap<String, serde_json::Value>,
    /// The env-step budget (`train.total_steps`; the plant's training default when absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub total_steps: Option<u64>,
}

impl RunRequest {
    /// The request as `mtlhrl train` arguments after `--out DIR`, checked: a known algorithm and
    /// plant, scalar or array values, and a config `train` accepts (the same resolution it
    /// makes, so a bad config is refused here and not after the run is queued). Returns them
    /// with the run's effective spec.
    fn train_args(&self) -> Result<(Vec<String>, crate::learn::run::TrainSpec)> {
        let algo = crate::learn::algorithms::named(&self.algo)?;
        if let Some(seed) = self.seed.filter(|s| *s > MAX_SEED) {
            return Err(Error::Config(format!(
                "seed: {seed} is over {MAX_SEED} (train.seed is a TOML integer, below 2^63)"
            )));
        }
        let entry = crate::plant::entry(&self.plant)?;
        refuse_paths(entry, &self.config)?;
        let mut overrides = Vec::new();
        for (key, value) in &self.config {
            if key.is_empty()
                || !key
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '.')
            {
                return Err(Error::Config(format!(
                    "config key '{key}': expected section.name (letters, digits, '_')"
                )));
            }
            overrides.push(format!("{key}={}", toml_value(key, value)?));
        }
        if let Some(steps) = self.total_steps {
            overrides.push(format!("train.total_steps={steps}"));
        }
        let request = TrainRequest {
            algo: Some(algo),
            plant: Some(self.plant.clone()),
            config: None,
            overrides: overrides.clone(),
            seed: self.seed,
            out: None,
            resume: None,
        };
        let (spec, _) = request.resolve()?;
        let mut args = vec![
            "--algo".to_string(),
            algo.name().to_string(),
            "--plant".to_string(),
            self.plant.clone(),
            "--seed".to_string(),
            self.seed.unwrap_or(0).to_string(),
        ];
        for o in overrides {
            args.extend(["--set".to_string(), o]);
        }
        Ok((args, spec))
    }

    /// The request checked as [`RunRequest::train_args`] does and its budget within the
    /// service's bounds (what a submission or a resume must pass; a queued run starting needs
    /// neither again). Returns the budget.
    fn checked_budget(&self) -> Result<u64> {
        let (_, spec) = self.train_args()?;
        let plant = crate::plant::build_plant(&spec.plant, &spec.plant_table)?;
        let step_ns = crate::plant::entry(&spec.plant)?.step_ns(plant.spec());
        check_budget(spec.train.total_steps, step_ns)?;
        Ok(spec.train.total_steps)
    }
}

/// Refuses a budget of `total_steps` env steps of `step_ns` nominal physics each over the
/// service's bounds ([`MAX_RUN_STEPS`], [`MAX_RUN_PHYSICS_SECONDS`]), naming the bound.
fn check_budget(total_steps: u64, step_ns: f64) -> Result<()> {
    if total_steps > MAX_RUN_STEPS {
        return Err(Error::Config(format!(
            "total_steps: {total_steps} env steps, over the {MAX_RUN_STEPS} a run may take on this service"
        )));
    }
    let seconds = total_steps as f64 * step_ns / 1e9;
    if seconds > MAX_RUN_PHYSICS_SECONDS {
        return Err(Error::Config(format!(
            "total_steps: {total_steps} env steps of about {:.1} us of physics each (the plant's substeps included) are {seconds:.0} s of physics, over the {MAX_RUN_PHYSICS_SECONDS} s a run may take on this service: at most {} env steps with these settings",
            step_ns / 1e3,
            (MAX_RUN_PHYSICS_SECONDS * 1e9 / step_ns).floor()
        )));
    }
    Ok(())
}

/// Refuses overrides of the plant's path keys (the arm's `urdf`): the service opens no file a
/// client names for a run or an evaluation (the env routes serve them from `--urdf-dir` only).
pub(crate) fn refuse_paths(
    entry: &crate::plant::PlantEntry,
    config: &BTreeMap<String, serde_json::Value>,
) -> Result<()> {
    match config.keys().find(|k| {
        k.strip_prefix("plant.")
            .is_some_and(|key| entry.path_keys.contains(&key))
    }) {
        Some(key) => Err(Error::Config(format!(
            "{key}: runs and evaluations use the plant file's {}; the service opens no path a client names",
            key.trim_start_matches("plant.")
        ))),
        None => Ok(()),
    }
}

/// A JSON override value as the TOML literal `--set` parses.
pub(crate) fn toml_value(key: &str, value: &serde_json::Value) -> Result<String> {
    let bad = || {
        Error::Config(format!(
            "config '{key}': a value must be a number, a boolean, a string or an array of them"
        ))
    };
    let converted: toml::Value = match value {
        serde_json::Value::Null | serde_json::Value::Object(_) => return Err(bad()),
        other => {
            let mut other = other.clone();
            crate::config::integral_numbers(&mut other);
            serde_json::from_value(other).map_err(|_| bad())?
        }
    };
    if let toml::Value::Array(items) = &converted
        && items.iter().any(|v| v.is_table() || v.is_array())
    {
        return Err(bad());
    }
    Ok(converted.to_string())
}

/// Where a run stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum RunStatus {
    /// Waiting for a free slot.
    Queued,
    /// Training.
    Running,
    /// Trained to its budget.
    Finished,
    /// Ended with an error (its `error` says which).
    Failed,
    /// Stopped by a client; `resume` continues it.
    Stopped,
}

impl RunStatus {
    /// Queued or running.
    pub fn active(self) -> bool {
        matches!(self, Self::Queued | Self::Running)
    }
}

/// What `run.json` holds: everything about a run but its training files.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RunRecord {
    /// The run's id (its directory's name).
    pub id: String,
    /// What was asked for.
    pub request: RunRequest,
    /// The effective env-step budget (raised by `resume`).
    pub total_steps: u64,
    /// Where it stands.
    pub status: RunStatus,
    /// A failed run's error.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// Submission time, seconds since the Unix epoch.
    pub created: f64,
}

/// A run's progress, read from its training files.
#[derive(Clone, Debug, Default, Serialize, utoipa::ToSchema)]
pub struct RunProgress {
    /// Env steps at the last finished episode or evaluation.
    pub env_steps: u64,
    /// Finished episodes.
    pub episodes: u64,
    /// Updates per second over the run so far (at the last evaluation).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub updates_per_second: Option<f64>,
    /// The last evaluation's IAE.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub last_iae: Option<f64>,
    /// The last evaluation's return.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub last_return: Option<f64>,
    /// Seconds left at the rate of the run so far (running runs only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub eta_seconds: Option<f64>,
}

/// One point of a run's learning curve (a row of its `curve.csv`, by column name).
pub type CurveRow = BTreeMap<String, serde_json::Value>;

/// A run as the routes report it.
#[derive(Clone, Debug)]
pub struct RunView {
    /// What `run.json` holds.
    pub record: RunRecord,
    /// Its progress.
    pub progress: RunProgress,
}

/// A running run's child process.
struct Running {
    child: Child,
}

struct State {
    runs: BTreeMap<String, RunRecord>,
    /// Queued run ids, first to start first.
    queue: std::collections::VecDeque<String>,
    running: BTreeMap<String, Running>,
    next_id: u64,
    shutting_down: bool,
}

/// The daemon's runs: the store on disk and the scheduler that trains them.
pub struct RunManager {
    root: PathBuf,
    exe: PathBuf,
    max_runs: usize,
    state: Mutex<State>,
    changed: Condvar,
}

/// The file under `runs/` holding the next run id's number.
const NEXT_ID: &str = "next_id.json";

/// The prefix of a deleted run's directory until its files are removed.
const TRASH: &str = ".deleted-";

pub(crate) fn now() -> f64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64())
}

/// Writes `value` as JSON to `dir/name` (creating `dir`) through a temporary file and a rename:
/// a reader (or a restarted server) sees the old file or the new one, never a part.
pub(crate) fn write_json(dir: &Path, name: &str, value: &impl Serialize) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(io_at(dir))?;
    let json = serde_json::to_vec_pretty(value)
        .map_err(|e| Error::Io(format!("serializing {}: {e}", dir.join(name).display())))?;
    let (path, tmp) = (dir.join(name), dir.join(format!("{name}.partial")));
    let mut file = std::fs::File::create(&tmp).map_err(io_at(&tmp))?;
    std::io::Write::write_all(&mut file, &json).map_err(io_at(&tmp))?;
    // On the disk before the rename, and the rename itself after it: a power cut leaves the
    // old file or the new one.
    file.sync_all().map_err(io_at(&tmp))?;
    std::fs::rename(&tmp, &path).map_err(io_at(&path))?;
    std::fs::File::open(dir)
        .and_then(|d| d.sync_all())
        .map_err(io_at(dir))
}

impl RunManager {
    /// The runs in `data_dir` (created if missing), trained by the `mtlhrl` binary `exe`, at
    /// most `max_runs` at once. Runs that were queued or running when the last server stopped
    /// are queued again, oldest first. Call [`Self::start`] to begin training them.
    pub fn open(data_dir: &Path, exe: PathBuf, max_runs: usize) -> Result<Arc<Self>> {
        let root = data_dir.join("runs");
        std::fs::create_dir_all(&root).map_err(io_at(&root))?;
        let mut runs = BTreeMap::new();
        let mut next_id = 1;
        let mut requeued = Vec::new();
        for entry in std::fs::read_dir(&root).map_err(io_at(&root))? {
            let dir = entry.map_err(io_at(&root))?.path();
            if dir
                .file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with(TRASH))
            {
                // A delete the last server did not finish.
                let _ = std::fs::remove_dir_all(&dir);
                continue;
            }
            let file = dir.join("run.json");
            if !file.is_file() {
                continue;
            }
            let read = std::fs::read_to_string(&file)
                .map_err(io_at(&file))
                .and_then(|text| {
                    serde_json::from_str::<RunRecord>(&text)
                        .map_err(|e| Error::Io(format!("{}: {e}", file.display())))
                });
            // One unreadable record does not keep the server (and every other run) down.
            let mut record = match read {
                Ok(record) => record,
                Err(e) => {
                    tracing::error!(error = %e, "skipping a run whose record cannot be read");
                    eprintln!("mtlhrl serve: skipping {}: {e}", dir.display());
                    continue;
                }
            };
            if let Some(n) = number(&record.id) {
                next_id = next_id.max(n + 1);
            }
            if record.status == RunStatus::Running {
                record.status = RunStatus::Queued;
                requeued.push(record.clone());
            }
            runs.insert(record.id.clone(), record);
        }
        // Ids are never given out twice, not even those of deleted runs (an evaluation of
        // `run:ID` must not find another run under its id).
        if let Ok(text) = std::fs::read_to_string(root.join(NEXT_ID))
            && let Ok(n) = text.trim().parse::<u64>()
        {
            next_id = next_id.max(n);
        }
        let mut queue: Vec<&RunRecord> = runs
            .values()
            .filter(|r| r.status == RunStatus::Queued)
            .collect();
        queue.sort_by_key(|r| number(&r.id));
        let queue = queue.iter().map(|r| r.id.clone()).collect();
        let manager = Arc::new(Self {
            root,
            exe,
            max_runs,
            state: Mutex::new(State {
                runs,
                queue,
                running: BTreeMap::new(),
                next_id,
                shutting_down: false,
            }),
            changed: Condvar::new(),
        });
        for record in &requeued {
            manager.persist(record)?;
        }
        Ok(manager)
    }

    /// Starts the scheduler thread.
    pub fn start(self: &Arc<Self>) {
        let manager = self.clone();
        std::thread::spawn(move || manager.schedule());
    }

    /// Where the runs live.
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// The controller `name` for `plant`: a model-based one with `config`, or `run:ID`, run
    /// ID's policy ([`RunDir::policy`](crate::learn::run::RunDir::policy): its kept best, else its
    /// latest checkpoint) read as its training process may be writing it (`load_live_policy`).
    pub fn controller(
        &self,
        name: &str,
        plant: &dyn crate::plant::Plant,
        config: &crate::control::ControllerConfig,
    ) -> Result<Box<dyn crate::control::Controller>> {
        match name.strip_prefix("run:") {
            Some(id) => {
                let dir = self.policy_of(id, &plant.spec().id)?;
                Ok(crate::learn::run::load_live_policy(&dir)?.0)
            }
            None => crate::control::build_controller(name, plant, config),
        }
    }

    /// The policy directory of run `id` ([`RunManager::policy_dir`]), which must exist, have
    /// written a checkpoint, and be of `plant`.
    pub fn policy_of(&self, id: &str, plant: &str) -> Result<PathBuf> {
        let trained_on = self.record(id)?.request.plant;
        if trained_on != plant {
            return Err(Error::Config(format!(
                "run {id} was trained on {trained_on}, not {plant}"
            )));
        }
        let checkpoint = self.checkpoint_dir(id);
        if !checkpoint
            .join(crate::learn::checkpoint::STATE_FILE)
            .is_file()
        {
            return Err(Error::Conflict(format!("run {id} has no checkpoint yet")));
        }
        Ok(self.policy_dir(id))
    }

    fn lock(&self) -> MutexGuard<'_, State> {
        // A panic while holding the lock leaves plain data behind; go on with it.
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn dir(&self, id: &str) -> PathBuf {
        self.root.join(id)
    }

    /// Run `id`'s training directory (its `mtlhrl train --out`).
    fn train_dir(&self, id: &str) -> PathBuf {
        self.dir(id).join("train")
    }

    /// Run `id`'s checkpoint directory (which may not exist yet).
    pub fn checkpoint_dir(&self, id: &str) -> PathBuf {
        self.train_dir(id).join("checkpoint")
    }

    /// Run `id`'s policy: its kept best when it keeps one, else its latest checkpoint (the rule
    /// of [`RunDir::policy`](crate::learn::run::RunDir::policy), which `checkpoint:DIR` follows).
    pub fn policy_dir(&self, id: &str) -> PathBuf {
        crate::learn::run::RunDir {
            root: self.train_dir(id),
        }
        .policy()
    }

    fn persist(&self, record: &RunRecord) -> Result<()> {
        write_json(&self.dir(&record.id), "run.json", record)
    }

    /// Checks `request` and queues it as a new run; a bad request changes nothing.
    pub fn submit(&self, request: RunRequest) -> Result<RunView> {
        let total_steps = request.checked_budget()?;
        let mut state = self.lock();
        Self::check_queue(&state)?;
        let id = format!("run-{}", state.next_id);
        let record = RunRecord {
            id: id.clone(),
            request,
            total_steps,
            status: RunStatus::Queued,
            error: None,
            created: now(),
        };
        write_json(&self.root, NEXT_ID, &(state.next_id + 1))?;
        self.persist(&record)?;
        state.next_id += 1;
        state.runs.insert(id.clone(), record.clone());
        state.queue.push_back(id);
        drop(state);
        self.changed.notify_all();
        Ok(self.view(record))
    }

    /// Refuses another queued run when [`MAX_QUEUED_RUNS`] wait already.
    fn check_queue(state: &State) -> Result<()> {
        if state.queue.len() >= MAX_QUEUED_RUNS {
            return Err(Error::QueueFull(format!(
                "{} runs are queued, the most this service holds ({MAX_QUEUED_RUNS}): wait for one to start, or stop one",
                state.queue.len()
            )));
        }
        Ok(())
    }

    fn unknown(id: &str) -> Error {
        Error::UnknownRun(id.to_string())
    }

    /// Every run, oldest first, those with `status` only when given.
    pub fn list(&self, status: Option<RunStatus>) -> Vec<RunView> {
        let mut records: Vec<RunRecord> = self
            .lock()
            .runs
            .values()
            .filter(|r| status.is_none_or(|s| r.status == s))
            .cloned()
            .collect();
        records.sort_by_key(|r| number(&r.id));
        records.into_iter().map(|r| self.view(r)).collect()
    }

    /// One run's record, without reading its training files.
    pub fn record(&self, id: &str) -> Result<RunRecord> {
        self.lock()
            .runs
            .get(id)
            .cloned()
            .ok_or_else(|| Self::unknown(id))
    }

    /// One run.
    pub fn get(&self, id: &str) -> Result<RunView> {
        Ok(self.view(self.record(id)?))
    }

    /// One run and its learning curve, the curve read once for both.
    pub fn snapshot(&self, id: &str) -> Result<(RunView, Vec<CurveRow>)> {
        let record = self.record(id)?;
        let train = self.train_dir(id);
        let curve =
            parse_csv(&std::fs::read_to_string(train.join("curve.csv")).unwrap_or_default());
        let progress = progress(&train, &record, &curve);
        Ok((RunView { record, progress }, curve))
    }

    fn view(&self, record: RunRecord) -> RunView {
        let train = self.train_dir(&record.id);
        let curve =
            parse_csv(&std::fs::read_to_string(train.join("curve.csv")).unwrap_or_default());
        let progress = progress(&train, &record, &curve);
        RunView { record, progress }
    }

    /// The run's effective config (its `config.toml`), once its training has started.
    pub fn effective_config(&self, id: &str) -> Result<Option<toml::Table>> {
        self.record(id)?;
        let path = self.train_dir(id).join("config.toml");
        match std::fs::read_to_string(&path) {
            Ok(text) => text
                .parse()
                .map(Some)
                .map_err(|e| Error::Io(format!("{}: {e}", path.display()))),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
            Err(e) => Err(io_at(&path)(e)),
        }
    }

    /// The run's learning curve so far (its evaluations), as the CSV text `curve.csv` holds.
    pub fn curve_csv(&self, id: &str) -> Result<String> {
        self.record(id)?;
        let path = self.train_dir(id).join("curve.csv");
        match std::fs::read_to_string(&path) {
            Ok(text) => Ok(text),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(String::new()),
            Err(e) => Err(io_at(&path)(e)),
        }
    }

    /// The run's learning curve as rows of named values.
    pub fn curve(&self, id: &str) -> Result<Vec<CurveRow>> {
        Ok(parse_csv(&self.curve_csv(id)?))
    }

    /// Stops a queued or running run (its checkpoint stays; `resume` continues from it).
    pub fn stop(&self, id: &str) -> Result<RunView> {
        let mut state = self.lock();
        let record = state.runs.get(id).ok_or_else(|| Self::unknown(id))?;
        match record.status {
            RunStatus::Queued => {
                state.queue.retain(|q| q != id);
                self.set_status(&mut state, id, RunStatus::Stopped, None)?;
            }
            RunStatus::Running => {
                if let Some(mut running) = state.running.remove(id) {
                    // A run that ended since its watcher last looked keeps how it ended.
                    if let Ok(Some(code)) = running.child.try_wait() {
                        let (status, error) = self.outcome(id, Ok(code));
                        self.set_status(&mut state, id, status, error)?;
                        let record = state.runs[id].clone();
                        drop(state);
                        self.changed.notify_all();
                        return Ok(self.view(record));
                    }
                    // The checkpoint writes are crash-safe: a kill at any moment leaves one
                    // whole checkpoint, which `resume` continues from.
                    let _ = running.child.kill();
                    let _ = running.child.wait();
                }
                self.set_status(&mut state, id, RunStatus::Stopped, None)?;
            }
            other => {
                return Err(Error::Conflict(format!(
                    "run {id} is {}: only a queued or running run can be stopped",
                    status_name(other)
                )));
            }
        }
        let record = state.runs[id].clone();
        drop(state);
        Ok(self.view(record))
    }

    /// Queues a stopped, failed or finished run again, with a larger budget when given (a
    /// finished run needs one).
    pub fn resume(&self, id: &str, total_steps: Option<u64>) -> Result<RunView> {
        let mut state = self.lock();
        let record = state.runs.get(id).ok_or_else(|| Self::unknown(id))?;
        if record.status.active() {
            return Err(Error::Conflict(format!(
                "run {id} is {} already",
                status_name(record.status)
            )));
        }
        let steps = total_steps.unwrap_or(record.total_steps);
        if steps < record.total_steps {
            return Err(Error::Config(format!(
                "total_steps {steps} is below the run's budget {}",
                record.total_steps
            )));
        }
        if record.status == RunStatus::Finished && steps == record.total_steps {
            return Err(Error::Conflict(format!(
                "run {id} is finished at its budget of {steps} env steps: resume it with a larger total_steps"
            )));
        }
        // The larger budget within the service's bounds, as a new run's.
        RunRequest {
            total_steps: Some(steps),
            ..record.request.clone()
        }
        .checked_budget()?;
        Self::check_queue(&state)?;
        let mut record = record.clone();
        record.total_steps = steps;
        record.status = RunStatus::Queued;
        record.error = None;
        self.persist(&record)?;
        state.runs.insert(id.to_string(), record.clone());
        state.queue.push_back(id.to_string());
        drop(state);
        self.changed.notify_all();
        Ok(self.view(record))
    }

    /// Stops the run if it runs and removes it with its files.
    pub fn delete(&self, id: &str) -> Result<()> {
        let mut state = self.lock();
        if !state.runs.contains_key(id) {
            return Err(Self::unknown(id));
        }
        // Out of sight in one rename (a crash leaves the run whole or gone, never half a
        // checkpoint beside its record), then removed outside the lock.
        let dir = self.dir(id);
        let trash = self.root.join(format!("{TRASH}{id}"));
        std::fs::rename(&dir, &trash).map_err(io_at(&dir))?;
        state.queue.retain(|q| q != id);
        if let Some(mut running) = state.running.remove(id) {
            let _ = running.child.kill();
            let _ = running.child.wait();
        }
        state.runs.remove(id);
        drop(state);
        std::fs::remove_dir_all(&trash).map_err(io_at(&trash))
    }

    /// Whether [`Self::shutdown`] was called (the event streams end then).
    pub fn shutting_down(&self) -> bool {
        self.lock().shutting_down
    }

    /// Kills the running children (their runs stay `running` on disk, so the next server
    /// resumes them) and stops the scheduler.
    pub fn shutdown(&self) {
        let mut state = self.lock();
        state.shutting_down = true;
        for running in state.running.values_mut() {
            let _ = running.child.kill();
            let _ = running.child.wait();
        }
        drop(state);
        self.changed.notify_all();
    }

    fn set_status(
        &self,
        state: &mut State,
        id: &str,
        status: RunStatus,
        error: Option<String>,
    ) -> Result<()> {
        let Some(record) = state.runs.get(id) else {
            return Ok(());
        };
        // On disk first: a status that cannot be written is not reported, nor held in memory.
        let mut record = record.clone();
        record.status = status;
        record.error = error;
        self.persist(&record)?;
        state.runs.insert(id.to_string(), record);
        Ok(())
    }

    /// Starts queued runs while slots are free, until shutdown.
    fn schedule(self: Arc<Self>) {
        let mut state = self.lock();
        loop {
            if state.shutting_down {
                return;
            }
            while state.running.len() < self.max_runs {
                let Some(id) = state.queue.pop_front() else {
                    break;
                };
                if let Err(e) = self.launch(&mut state, &id) {
                    let _ =
                        self.set_status(&mut state, &id, RunStatus::Failed, Some(e.to_string()));
                }
            }
            state = self
                .changed
                .wait_timeout(state, Duration::from_secs(1))
                .map(|(s, _)| s)
                .unwrap_or_else(|e| e.into_inner().0);
        }
    }

    /// Spawns the run's `train` (fresh, or `--resume` from its checkpoint) and a thread that
    /// waits for it.
    fn launch(self: &Arc<Self>, state: &mut State, id: &str) -> Result<()> {
        let record = state
            .runs
            .get(id)
            .cloned()
            .ok_or_else(|| Self::unknown(id))?;
        let dir = self.dir(id);
        let checkpoint_dir = self.checkpoint_dir(id);
        checkpoint::recover(&checkpoint_dir)?;
        let resume = checkpoint_dir.join(checkpoint::STATE_FILE).is_file();
        let mut args = vec!["train".to_string()];
        if resume {
            args.extend([
                "--resume".to_string(),
                "train".to_string(),
                "--set".to_string(),
                format!("train.total_steps={}", record.total_steps),
            ]);
        } else {
            let (train_args, _) = record.request.train_args()?;
            args.extend(["--out".to_string(), "train".to_string()]);
            args.extend(train_args);
            args.extend([
                "--set".to_string(),
                format!("train.total_steps={}", record.total_steps),
            ]);
        }
        let log_path = dir.join("log.txt");
        let mut log = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&log_path)
            .map_err(io_at(&log_path))?;
        std::io::Write::write_all(
            &mut log,
            format!("$ mtlhrl {}\n", args.join(" ")).as_bytes(),
        )
        .map_err(io_at(&log_path))?;
        let mut command = Command::new(&self.exe);
        command
            .args(&args)
            .current_dir(&dir)
            .stdin(Stdio::null())
            .stdout(Stdio::from(log.try_clone().map_err(io_at(&log_path))?))
            .stderr(Stdio::from(log));
        die_with_parent(&mut command);
        let child = command
            .spawn()
            .map_err(|e| crate::error::io_on(format!("cannot start {}", self.exe.display()), e))?;
        if let Err(e) = self.set_status(state, id, RunStatus::Running, None) {
            // No run may train that its record does not say runs.
            let mut child = child;
            let _ = child.kill();
            let _ = child.wait();
            return Err(e);
        }
        state.running.insert(id.to_string(), Running { child });
        let manager = self.clone();
        let id = id.to_string();
        std::thread::spawn(move || manager.watch(&id));
        Ok(())
    }

    /// Waits for a run's child and records how it ended.
    fn watch(&self, id: &str) {
        loop {
            let mut state = self.lock();
            let Some(running) = state.running.get_mut(id) else {
                return; // stopped or deleted
            };
            let (status, error) = match running.child.try_wait() {
                Ok(None) => {
                    drop(state);
                    std::thread::sleep(Duration::from_millis(100));
                    continue;
                }
                Ok(Some(code)) => self.outcome(id, Ok(code)),
                Err(e) => self.outcome(id, Err(e)),
            };
            state.running.remove(id);
            if state.shutting_down {
                return;
            }
            if let Err(e) = self.set_status(&mut state, id, status, error) {
                tracing::error!(run = id, error = %e, "cannot record the run's end");
            }
            drop(state);
            self.changed.notify_all();
            return;
        }
    }

    /// How a run whose child exited (or could not be waited for) ended.
    fn outcome(
        &self,
        id: &str,
        exit: std::io::Result<std::process::ExitStatus>,
    ) -> (RunStatus, Option<String>) {
        match exit {
            Ok(code) if code.success() => (RunStatus::Finished, None),
            Ok(code) => (RunStatus::Failed, Some(self.failure(id, code))),
            Err(e) => (RunStatus::Failed, Some(format!("waiting for the run: {e}"))),
        }
    }

    /// A failed run's error: its last `error:` line (what `mtlhrl` prints), or its exit status.
    fn failure(&self, id: &str, code: std::process::ExitStatus) -> String {
        let log = std::fs::read_to_string(self.dir(id).join("log.txt")).unwrap_or_default();
        log.lines()
            .rev()
            .find_map(|l| {
                l.strip_prefix("Error: ")
                    .or_else(|| l.strip_prefix("error: "))
            })
            .map_or_else(|| format!("training exited with {code}"), str::to_string)
    }
}

fn status_name(status: RunStatus) -> &'static str {
    match status {
        RunStatus::Queued => "queued",
        RunStatus::Running => "running",
        RunStatus::Finished => "finished",
        RunStatus::Failed => "failed",
        RunStatus::Stopped => "stopped",
    }
}

/// The number in a run id `run-N`.
fn number(id: &str) -> Option<u64> {
    id.strip_prefix("run-")?.parse().ok()
}

/// Makes the child die with this process (Linux), so that a killed server leaves no run
/// writing behind it for the next server to race.
fn die_with_parent(command: &mut Command) {
    #[cfg(target_os = "linux")]
    {
        use std::os::unix::process::CommandExt;
        // SAFETY: prctl is async-signal-safe.
        unsafe {
            command.pre_exec(|| {
                libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL);
                Ok(())
            });
        }
    }
    #[cfg(not(target_os = "linux"))]
    let _ = command;
}

/// Rows of a CSV with a header line, numbers as numbers, empty cells as null.
fn parse_csv(text: &str) -> Vec<CurveRow> {
    // A last line without its newline may still be being written.
    let complete = match text.rfind('\n') {
        Some(end) => &text[..=end],
        None => "",
    };
    let mut lines = complete.lines();
    let Some(header) = lines.next() else {
        return Vec::new();
    };
    let columns: Vec<&str> = header.split(',').collect();
    lines
        .filter(|l| !l.is_empty())
        .map(|line| {
            columns
                .iter()
                .zip(line.split(','))
                .map(|(c, v)| {
                    let value = if v.is_empty() {
                        serde_json::Value::Null
                    } else if let Ok(n) = v.parse::<u64>() {
                        n.into()
                    } else if let Some(f) = v.parse::<f64>().ok().filter(|f| f.is_finite()) {
                        f.into()
                    } else {
                        v.into()
                    };
                    (c.to_string(), value)
                })
                .collect()
        })
        .collect()
}

/// A run's progress from its `episodes.csv` and its curve (`curve.csv`'s rows).
fn progress(train: &Path, record: &RunRecord, curve: &[CurveRow]) -> RunProgress {
    let episodes = std::fs::read_to_string(train.join("episodes.csv")).unwrap_or_default();
    let (episodes, env_steps) = episodes
        .lines()
        .rev()
        .find_map(|line| {
            let mut cells = line.split(',');
            Some((cells.next()?.parse().ok()?, cells.next()?.parse().ok()?))
        })
        .unwrap_or((0, 0));
    let last = curve.last();
    let number = |key: &str| last.and_then(|row| row.get(key)?.as_f64());
    let updates_per_second = match (number("updates"), number("wall_seconds")) {
        (Some(u), Some(w)) if w > 0.0 => Some(u / w),
        _ => None,
    };
    let eta_seconds = match (record.status, number("env_steps"), number("wall_seconds")) {
        (RunStatus::Running, Some(steps), Some(wall)) if steps > 0.0 => {
            Some((record.total_steps as f64 - steps).max(0.0) * wall / steps)
        }
        _ => None,
    };
    RunProgress {
        // The last evaluation can be past the last episode's end (a run ends at its budget,
        // mid-episode).
        env_steps: env_steps.max(number("env_steps").map_or(0, |s| s as u64)),
        episodes,
        updates_per_second,
        last_iae: number("iae"),
        last_return: number("eval_return"),
        eta_seconds,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_overrides_become_the_toml_literals_set_parses() {
        let literal = |v: serde_json::Value| toml_value("k", &v);
        assert_eq!(literal(serde_json::json!(3)).unwrap(), "3");
        assert_eq!(literal(serde_json::json!(0.25)).unwrap(), "0.25");
        assert_eq!(literal(serde_json::json!(true)).unwrap(), "true");
        assert_eq!(literal(serde_json::json!("a \"b\"")).unwrap(), "'a \"b\"'");
        assert_eq!(literal(serde_json::json!([1, 2])).unwrap(), "[1, 2]");
        for bad in [
            serde_json::json!(null),
            serde_json::json!({"a": 1}),
            serde_json::json!([[1]]),
        ] {
            assert!(literal(bad).is_err());
        }
    }

    #[test]
    fn a_bad_request_is_refused_and_leaves_no_run() {
        let dir = std::env::temp_dir().join(format!("mtlhrl-runs-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let manager = RunManager::open(&dir, PathBuf::from("/nonexistent"), 1).unwrap();
        let request = |algo: &str, plant: &str, key: &str| RunRequest {
            algo: algo.into(),
            plant: plant.into(),
            seed: None,
            config: [(key.to_string(), serde_json::json!(1))]
                .into_iter()
                .collect(),
            total_steps: Some(100),
        };
        for (algo, plant, key, says) in [
            ("sax", "pendulum", "train.eval_seeds", "unknown algorithm"),
            ("sac", "pendulum2", "train.eval_seeds", "pendulum2"),
            ("sac", "pendulum", "sac.no_such_key", "no_such_key"),
            ("sac", "pendulum", "train.eval_seeds=0", "config key"),
        ] {
            let e = manager.submit(request(algo, plant, key)).unwrap_err();
            assert!(e.to_string().contains(says), "{e}");
        }
        assert!(manager.list(None).is_empty());
        assert_eq!(std::fs::read_dir(manager.root()).unwrap().count(), 0);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_curve_row_still_being_written_is_not_read() {
        let rows = parse_csv("env_steps,iae\n500,2.5\n1000,2.");
        assert_eq!(rows.len(), 1);
        assert_eq!(rows[0]["iae"], serde_json::json!(2.5));
        assert!(parse_csv("env_steps,iae").is_empty());
    }

    #[test]
    fn a_reopened_store_requeues_what_was_running_in_order() {
        let dir = std::env::temp_dir().join(format!("mtlhrl-runs-reopen-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let manager = RunManager::open(&dir, PathBuf::from("/nonexistent"), 1).unwrap();
        let request = RunRequest {
            algo: "sac".into(),
            plant: "pendulum".into(),
            seed: Some(1),
            config: BTreeMap::new(),
            total_steps: Some(500),
        };
        for _ in 0..3 {
            manager.submit(request.clone()).unwrap();
        }
        manager.stop("run-2").unwrap();
        // As a server killed with run-1 running leaves it.
        let mut state = manager.lock();
        manager
            .set_status(&mut state, "run-1", RunStatus::Running, None)
            .unwrap();
        drop(state);
        let reopened = RunManager::open(&dir, PathBuf::from("/nonexistent"), 1).unwrap();
        let statuses: Vec<(String, RunStatus)> = reopened
            .list(None)
            .into_iter()
            .map(|v| (v.record.id, v.record.status))
            .collect();
        assert_eq!(
            statuses,
            [
                ("run-1".to_string(), RunStatus::Queued),
                ("run-2".to_string(), RunStatus::Stopped),
                ("run-3".to_string(), RunStatus::Queued),
            ]
        );
        assert_eq!(reopened.lock().queue, ["run-1", "run-3"]);
        assert_eq!(reopened.lock().next_id, 4);
        // A deleted run's id is not given out again, not even after a restart.
        reopened.delete("run-3").unwrap();
        let reopened = RunManager::open(&dir, PathBuf::from("/nonexistent"), 1).unwrap();
        assert_eq!(reopened.submit(request.clone()).unwrap().record.id, "run-4");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
