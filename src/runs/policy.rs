//! Serving the runs' trained policies: the greedy action of a run's latest checkpoint for an
//! observation, with the loaded policy cached in memory until the run writes a newer checkpoint.
//!
//! A policy may keep state between actions (the arm's warm start filters the error; MTLHRL's
//! high level holds a subgoal for a segment). A request without a session acts from a fresh
//! episode's state, so its answer depends on nothing but the request. A request with a session
//! continues the episode that session's earlier requests began, so a client can run a whole
//! episode step by step, as `mtlhrl eval` does in process.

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

    /// The run's checkpoint directory and its stamp, or why it has none yet.
    fn checkpoint(&self, run: &str) -> Result<(PathBuf, SystemTime)> {
        self.runs.get(run)?;
        let dir = self.runs.root().join(run).join("train").join("checkpoint");
        let stamp = std::fs::metadata(dir.join(STATE_FILE))
            .and_then(|m| m.modified())
            .map_err(|_| {
                Error::Conflict(format!(
                    "run {run} has no checkpoint yet (its first is written at train.checkpoint_every env steps)"
                ))
            })?;
        Ok((dir, stamp))
    }

    fn load(&self, dir: &std::path::Path, stamp: SystemTime) -> Result<Loaded> {
        let (controller, _) = crate::learn::train::load_policy(dir)?;
        Ok(Loaded {
            controller,
            stamp,
            used: 0,
        })
    }

    /// The greedy action(s) of the run's latest checkpoint; with `session`, continuing that
    /// session's episode (`reset` starts it over).
    pub fn act(
        &self,
        run: &str,
        request: Request<'_>,
        session: Option<&str>,
        reset: bool,
    ) -> Result<Vec<Vec<f64>>> {
        let (dir, stamp) = self.checkpoint(run)?;
        match (session, request) {
            (Some(session), Request::One { observation, time }) => {
                let mut sessions = self.sessions.lock().unwrap_or_else(|e| e.into_inner());
                let key = (run.to_string(), session.to_string());
                let stale = sessions.get(&key).is_none_or(|l| l.stamp != stamp);
                if stale {
                    if sessions.len() >= MAX_SESSIONS
                        && let Some(oldest) = sessions
                            .iter()
                            .min_by_key(|(_, l)| l.used)
                            .map(|(k, _)| k.clone())
                    {
                        sessions.remove(&oldest);
                    }
                    let mut loaded = self.load(&dir, stamp)?;
                    loaded.controller.reset(0);
                    sessions.insert(key.clone(), loaded);
                }
                let loaded = sessions.get_mut(&key).expect("inserted above");
                loaded.used = self
                    .clock
                    .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                if reset && !stale {
                    loaded.controller.reset(0);
                }
                Ok(vec![loaded.controller.act(observation, time)?])
            }
            (Some(_), Request::Batch { .. }) => Err(Error::Config(
                "a session acts on one observation at a time (its episode's next)".into(),
            )),
            (None, request) => {
                let mut fresh = self.fresh.lock().unwrap_or_else(|e| e.into_inner());
                if fresh.get(run).is_none_or(|l| l.stamp != stamp) {
                    fresh.insert(run.to_string(), self.load(&dir, stamp)?);
                }
                let loaded = fresh.get_mut(run).expect("inserted above");
                let mut act = |observation: &[f64], time: f64| {
                    loaded.controller.reset(0);
                    loaded.controller.act(observation, time)
                };
                match request {
                    Request::One { observation, time } => Ok(vec![act(observation, time)?]),
                    Request::Batch {
                        observations,
                        times,
                    } => observations
                        .iter()
                        .zip(times)
                        .map(|(o, &t)| act(o, t))
                        .collect(),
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
