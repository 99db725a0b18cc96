//! The live environments of the service: sessions by id, each behind its own lock (steps on one
//! env are serialized, steps on different envs run in parallel), with a limit on live plants and
//! reaping of idle sessions.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::{Duration, Instant};

use axum::http::StatusCode;

use crate::api::error::ApiError;
use crate::plant::Plant;
use crate::plant::vector::VectorEnv;

/// A single env or a vector of them.
pub enum Env {
    /// One plant, Gymnasium `Env` semantics (no autoreset).
    Single(Box<dyn Plant>),
    /// A vector env with an autoreset mode.
    Vector(VectorEnv),
}

impl Env {
    /// Plants in this env.
    pub fn plants(&self) -> usize {
        match self {
            Env::Single(_) => 1,
            Env::Vector(v) => v.len(),
        }
    }
}

/// One env and its bookkeeping.
pub struct Session {
    /// The env.
    pub env: Env,
    /// When a request last used it.
    pub last_used: Instant,
    /// Nominal physics cost of one step, nanoseconds (where it runs: see `limits`).
    pub step_cost_ns: f64,
}

/// A shared handle to one session.
pub type SessionHandle = Arc<Mutex<Session>>;

/// All sessions, each with its plant count (kept beside the handle, so that counting plants
/// never waits on a session that is stepping).
pub struct EnvStore {
    sessions: Mutex<HashMap<String, (usize, SessionHandle)>>,
    max_plants: usize,
}

/// Locks a mutex, recovering the data if a panicking holder poisoned it (a plant step never
/// leaves a half-updated state visible: it either completes or returns an error first).
pub fn lock<T>(mutex: &Mutex<T>) -> MutexGuard<'_, T> {
    mutex
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

impl EnvStore {
    /// A store admitting at most `max_plants` live plants (a vector env of n counts n).
    pub fn new(max_plants: usize) -> Self {
        Self {
            sessions: Mutex::new(HashMap::new()),
            max_plants,
        }
    }

    /// Live plants across all sessions.
    pub fn live_plants(&self) -> usize {
        lock(&self.sessions)
            .values()
            .map(|(plants, _)| plants)
            .sum()
    }

    /// Number of sessions.
    pub fn len(&self) -> usize {
        lock(&self.sessions).len()
    }

    /// Whether there are no sessions.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// 429 when `plants` more would exceed the limit now: checked before an env is built, so a
    /// request at the limit costs no physics set-up (`insert` checks again, atomically).
    pub fn check_room(&self, plants: usize) -> Result<(), ApiError> {
        let live = self.live_plants();
        self.room(live, plants)
    }

    fn room(&self, live: usize, plants: usize) -> Result<(), ApiError> {
        if live + plants > self.max_plants {
            return Err(ApiError::new(
                StatusCode::TOO_MANY_REQUESTS,
                "too_many_envs",
                format!(
                    "{live} plants live, {plants} more would exceed the limit of {}",
                    self.max_plants
                ),
            ));
        }
        Ok(())
    }

    /// Adds an env whose step costs `step_cost_ns` nominally and returns its new id; 429 when
    /// it would exceed the limit.
    pub fn insert(&self, env: Env, step_cost_ns: f64) -> Result<String, ApiError> {
        let mut sessions = lock(&self.sessions);
        let live: usize = sessions.values().map(|(plants, _)| plants).sum();
        let plants = env.plants();
        self.room(live, plants)?;
        let id = loop {
            let candidate = format!("{:016x}", rand::random::<u64>());
            if !sessions.contains_key(&candidate) {
                break candidate;
            }
        };
        let session = Arc::new(Mutex::new(Session {
            env,
            last_used: Instant::now(),
            step_cost_ns,
        }));
        sessions.insert(id.clone(), (plants, session));
        Ok(id)
    }

    /// The session with this id.
    pub fn get(&self, id: &str) -> Result<SessionHandle, ApiError> {
        lock(&self.sessions)
            .get(id)
            .map(|(_, s)| s.clone())
            .ok_or_else(|| ApiError::unknown_env(id))
    }

    /// Removes a session.
    pub fn remove(&self, id: &str) -> Result<(), ApiError> {
        lock(&self.sessions)
            .remove(id)
            .map(|_| ())
            .ok_or_else(|| ApiError::unknown_env(id))
    }

    /// Removes the sessions unused for longer than `idle`, skipping any in use right now.
    /// Returns how many were removed.
    pub fn reap(&self, idle: Duration) -> usize {
        let mut sessions = lock(&self.sessions);
        let before = sessions.len();
        sessions.retain(|_, (_, s)| match s.try_lock() {
            Ok(session) => session.last_used.elapsed() <= idle,
            Err(_) => true,
        });
        before - sessions.len()
    }
}

/// Most distinct (plant, config) models the cache keeps; past it, it starts afresh.
const MAX_CACHED_MODELS: usize = 64;

/// Plant models by (plant id, config), so that a remote trainer's model query per step does not
/// rebuild the model (for the arm: parse the URDF) every time.
#[derive(Default)]
pub struct ModelCache {
    models: Mutex<HashMap<(String, String), Arc<dyn crate::model::Dynamics>>>,
}

impl ModelCache {
    /// The model of `plant` with `config`, built on first use.
    pub fn get(
        &self,
        plant: &str,
        config: &toml::Table,
    ) -> crate::Result<Arc<dyn crate::model::Dynamics>> {
        let key = (plant.to_string(), config.to_string());
        if let Some(model) = lock(&self.models).get(&key) {
            return Ok(model.clone());
        }
        let model = crate::plant::build_model(plant, config)?;
        let mut models = lock(&self.models);
        if models.len() >= MAX_CACHED_MODELS {
            models.clear();
        }
        models.insert(key, model.clone());
        Ok(model)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env() -> Env {
        Env::Single(
            crate::plant::build_plant("hyperchaos8d", &toml::Table::new()).expect("default plant"),
        )
    }

    #[test]
    fn idle_sessions_are_reaped_and_busy_ones_kept() {
        let store = EnvStore::new(10);
        let (idle, busy) = (
            store.insert(env(), 0.0).expect("in the store"),
            store.insert(env(), 0.0).expect("in the store"),
        );
        assert_eq!(
            store.reap(Duration::from_secs(60)),
            0,
            "nothing is idle for a minute yet"
        );
        std::thread::sleep(Duration::from_millis(20));
        let handle = store.get(&busy).expect("in the store");
        let _in_use = lock(&handle);
        assert_eq!(store.reap(Duration::from_millis(5)), 1);
        assert!(store.get(&idle).is_err() && store.get(&busy).is_ok());
        assert_eq!(
            store.live_plants(),
            1,
            "counting does not wait on the busy session"
        );
    }

    #[test]
    fn the_plant_limit_counts_vector_envs_by_size() {
        let store = EnvStore::new(2);
        store.insert(env(), 0.0).expect("in the store");
        store.insert(env(), 0.0).expect("in the store");
        let err = store.insert(env(), 0.0).expect_err("refused");
        assert_eq!(
            (err.status, err.code),
            (StatusCode::TOO_MANY_REQUESTS, "too_many_envs")
        );
        assert_eq!(store.len(), 2);
        let err = store.check_room(1).expect_err("no room");
        assert_eq!(err.code, "too_many_envs");
        assert!(EnvStore::new(3).check_room(3).is_ok());
    }
}
