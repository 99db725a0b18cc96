//! Serving the runs' trained policies: the greedy action of a run's policy (its kept best, else its
//! latest checkpoint: the rule `checkpoint:DIR` follows) for an observation, with the loaded
//! policy cached in memory until the run writes a newer one.
//!
//! A policy may keep state between actions (the arm's warm start filters the error; MTLHRL's
//! high level holds a subgoal for a segment). A request without a session acts from a fresh
//! episode's state, so its answer depends on nothing but the request. A request with a session
//! continues the episode that session's earlier requests began, on the checkpoint it began
//! with, so a client can run a whole episode step by step, as `mtlhrl eval` does in process.
//! The checkpoints are read as their training process may be writing them
//! (`load_live_policy`: never recovered from here, a read the writer's swap overlapped read
//! again).

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use std::time::SystemTime;

use crate::control::Controller;
use crate::error::{Error, Result};
use crate::learn::checkpoint::STATE_FILE;
use crate::runs::RunManager;

/// Most sessions kept at once, over all runs; the least recently used one goes first.
pub const MAX_SESSIONS: usize = 1024;

/// A loaded policy and the checkpoint it came from.
struct Loaded {
    controller: Box<dyn Controller>,
    /// The checkpoint directory it was read from (the run's best, or its latest).
    dir: PathBuf,
    /// The checkpoint's `state.json` modification time when it was loaded.
    stamp: SystemTime,
    /// When a request last used it (sessions only).
    used: u64,
}

/// The policies of a [`RunManager`]'s runs.
pub struct Policies {
    runs: Arc<RunManager>,
    /// One fresh-state policy per run, reset before each request.
    fresh: Mutex<HashMap<String, Loaded>>,
    /// The sessions' policies by (run, session).
    sessions: Mutex<HashMap<(String, String), Loaded>>,
    clock: std::sync::atomic::AtomicU64,
}

/// What to act on.
pub enum Request<'a> {
    /// One observation at time `time`.
    One {
        /// The plant's observation.
        observation: &'a [f64],
        /// The episode time.
        time: f64,
    },
    /// Observations at their times, each from a fresh episode's state.
    Batch {
        /// The plant's observations.
        observations: &'a [Vec<f64>],
        /// Their episode times.
        times: &'a [f64],
    },
}

impl Policies {
    /// The policies of `runs`' runs.
    pub fn new(runs: Arc<RunManager>) -> Self {
        Self {
            runs,
            fresh: Mutex::new(HashMap::new()),
            sessions: Mutex::new(HashMap::new()),
            clock: std::sync::atomic::AtomicU64::new(0),
        }
    }

    /// The run's policy directory: its kept best, else its latest checkpoint.
    fn policy_dir(&self, run: &str) -> Result<PathBuf> {
        self.runs.record(run)?;
        Ok(self.runs.policy_dir(run))
    }

    /// The modification time of the checkpoint's sidecar, if it has one now.
    fn stamp(dir: &std::path::Path) -> Option<SystemTime> {
        std::fs::metadata(dir.join(STATE_FILE))
            .and_then(|m| m.modified())
            .ok()
    }

    /// Whether `loaded` is not the policy in `dir` now: read from another directory (the run
    /// has kept a best since), or from an older checkpoint there.
    fn stale(loaded: &Loaded, dir: &std::path::Path) -> bool {
        loaded.dir != dir || Self::stamp(dir).is_some_and(|s| s != loaded.stamp)
    }

    fn load(run: &str, dir: &std::path::Path) -> Result<Loaded> {
        let (controller, _, stamp) =
            crate::learn::run::load_live_policy(dir).map_err(|e| match e {
                Error::Conflict(_) => Error::Conflict(format!(
                    "run {run} has no checkpoint yet (its first is written at train.checkpoint_every env steps)"
                )),
                other => other,
            })?;
        Ok(Loaded {
            controller,
            dir: dir.to_path_buf(),
            stamp,
            used: 0,
        })
    }

    /// The greedy action(s) of the run's policy; with `session`, continuing that
    /// session's episode on the checkpoint it began with (`reset` starts it over, on the latest).
    pub fn act(
        &self,
        run: &str,
        request: Request<'_>,
        session: Option<&str>,
        reset: bool,
    ) -> Result<Vec<Vec<f64>>> {
        let dir = self.policy_dir(run)?;
        match (session, request) {
            (Some(session), Request::One { observation, time }) => {
                let mut sessions = self.sessions.lock().unwrap_or_else(|e| e.into_inner());
                let key = (run.to_string(), session.to_string());
                let fresh_start = match sessions.get(&key) {
                    None => true,
                    Some(loaded) => reset && Self::stale(loaded, &dir),
                };
                if fresh_start {
                    let mut loaded = Self::load(run, &dir)?;
                    loaded.controller.reset(0);
                    if sessions.len() >= MAX_SESSIONS
                        && !sessions.contains_key(&key)
                        && let Some(oldest) = sessions
                            .iter()
                            .min_by_key(|(_, l)| l.used)
                            .map(|(k, _)| k.clone())
                    {
                        sessions.remove(&oldest);
                    }
                    sessions.insert(key.clone(), loaded);
                } else if reset {
                    sessions.get_mut(&key).expect("present").controller.reset(0);
                }
                let loaded = sessions.get_mut(&key).expect("inserted above");
                loaded.used = self
                    .clock
                    .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                Ok(vec![loaded.controller.act(observation, time)?])
            }
            (Some(_), Request::Batch { .. }) => Err(Error::Config(
                "a session acts on one observation at a time (its episode's next)".into(),
            )),
            (None, request) => {
                let mut fresh = self.fresh.lock().unwrap_or_else(|e| e.into_inner());
                if fresh.get(run).is_none_or(|l| Self::stale(l, &dir)) {
                    fresh.insert(run.to_string(), Self::load(run, &dir)?);
                }
                let controller = &mut fresh.get_mut(run).expect("inserted above").controller;
                match request {
                    Request::One { observation, time } => {
                        controller.reset(0);
                        Ok(vec![controller.act(observation, time)?])
                    }
                    Request::Batch {
                        observations,
                        times,
                    } => controller.act_fresh(observations, times),
                }
            }
        }
    }

    /// Forgets a run's policies (the run was deleted).
    pub fn forget(&self, run: &str) {
        self.fresh
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .remove(run);
        self.sessions
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .retain(|(r, _), _| r != run);
    }
}
