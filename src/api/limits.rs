//! What the service accepts from the network beyond the plants' own validation: no config key
//! names a path on the server as the client spells it (URDF files are served by name from
//! `--urdf-dir`), and the work one request can buy is bounded — episode length, batch sizes, and
//! a per-request physics budget counted in the plants' nominal substep costs. The command line
//! goes through none of this: a local user may ask for more than a remote one.

use std::path::{Component, Path, PathBuf};

use axum::http::StatusCode;
use serde_json::Value;

use crate::api::error::ApiError;
use crate::plant::{PlantEntry, PlantSpec};

/// Most sub-envs in one vector env.
pub const MAX_VECTOR: usize = 4096;
/// Most points in one model query.
pub const MAX_MODEL_BATCH: usize = 4096;
/// Most control steps in one episode of a served env (`horizon / dt`, or `max_steps`).
pub const MAX_EPISODE_STEPS: usize = 10_000_000;
/// Most URDF files `GET /v1/urdf-files` lists.
pub const MAX_LISTED_URDF: usize = 1000;
/// Default of `--max-step-ms`.
pub const DEFAULT_MAX_STEP_MS: f64 = 10.0;
/// A single env whose nominal step costs at most this steps on the request's own thread (the
/// blocking pool's hand-off costs more than the step); a costlier one goes to the pool, so that
/// no async worker is held up.
const INLINE_STEP_NS: f64 = 200_000.0;

/// The service's limits on what a request may ask for.
#[derive(Clone, Debug)]
pub struct Limits {
    /// Nominal physics one request may cost, milliseconds: one step of an env (all its
    /// sub-envs), or one blocking slice of a model query.
    pub max_step_ms: f64,
    /// The directory (canonical) whose URDF files clients may name; `None`: clients name none.
    pub urdf_dir: Option<PathBuf>,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_step_ms: DEFAULT_MAX_STEP_MS,
            urdf_dir: None,
        }
    }
}

fn invalid_config(message: String) -> ApiError {
    ApiError::new(StatusCode::UNPROCESSABLE_ENTITY, "invalid_config", message)
}

/// A client's config overrides as a `[plant]` table, with path-valued keys resolved inside the
/// URDF directory.
pub struct NetworkConfig {
    /// The table to build the plant or model from.
    pub table: toml::Table,
    /// (resolved path, the name the client gave) for each path key, to say errors in the
    /// client's terms.
    names: Vec<(String, String)>,
}

impl NetworkConfig {
    /// `error` with every resolved path replaced by the name the client gave: replies never
    /// show where the server keeps its files.
    pub fn in_client_terms(&self, mut error: ApiError) -> ApiError {
        for (resolved, name) in &self.names {
            error.message = error.message.replace(resolved, name);
        }
        error
    }
}

impl Limits {
    /// Limits with `--max-step-ms` and `--urdf-dir` (canonicalized here, so that a later check
    /// compares canonical paths).
    pub fn new(max_step_ms: f64, urdf_dir: Option<&Path>) -> std::io::Result<Self> {
        if !(max_step_ms.is_finite() && max_step_ms > 0.0) {
            return Err(std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                "--max-step-ms must be a positive number of milliseconds",
            ));
        }
        let urdf_dir = urdf_dir
            .map(|dir| {
                let canonical = dir.canonicalize().map_err(|e| {
                    std::io::Error::new(e.kind(), format!("--urdf-dir {}: {e}", dir.display()))
                })?;
                if canonical.is_dir() {
                    Ok(canonical)
                } else {
                    Err(std::io::Error::new(
                        std::io::ErrorKind::InvalidInput,
                        format!("--urdf-dir {}: not a directory", dir.display()),
                    ))
                }
            })
            .transpose()?;
        Ok(Self {
            max_step_ms,
            urdf_dir,
        })
    }

    /// The overrides a client sent for `plant`, checked: path keys only by name inside the URDF
    /// directory.
    pub fn config(
        &self,
        plant: &PlantEntry,
        config: Option<serde_json::Map<String, Value>>,
    ) -> Result<NetworkConfig, ApiError> {
        let mut config = config.unwrap_or_default();
        let mut names = Vec::new();
        for key in plant.path_keys {
            if let Some(value) = config.get_mut(*key) {
                let name = value.as_str().map(str::to_string).ok_or_else(|| {
                    invalid_config(format!("config.{key}: must be a file name (a string)"))
                })?;
                let resolved = self.resolve(key, &name)?;
                self.check_named_files(plant, key, &name, &resolved)?;
                *value = Value::String(resolved.clone());
                names.push((resolved, name));
            }
        }
        if let (Some(dir), false) = (&self.urdf_dir, names.is_empty()) {
            // Mesh errors name files beside the URDF: shown relative to the directory.
            names.push((format!("{}/", dir.display()), String::new()));
        }
        let mut config = Value::Object(config);
        crate::config::integral_numbers(&mut config);
        let table = serde::Deserialize::deserialize(config)
            .map_err(|e: serde_json::Error| invalid_config(format!("config: {e}")))?;
        Ok(NetworkConfig { table, names })
    }

    /// The URDF files clients may name: every `*.urdf` file under the URDF directory (at most
    /// [`MAX_LISTED_URDF`], 8 directories deep, none reached through a link that leaves it), by
    /// its name relative to the directory, sorted; none without a directory.
    pub fn urdf_files(&self) -> Vec<String> {
        let Some(dir) = &self.urdf_dir else {
            return Vec::new();
        };
        let mut found = Vec::new();
        let mut frontier = vec![(dir.clone(), 0)];
        while let Some((at, depth)) = frontier.pop() {
            let Ok(entries) = std::fs::read_dir(&at) else {
                continue;
            };
            for entry in entries.flatten() {
                let Ok(path) = entry.path().canonicalize() else {
                    continue;
                };
                if !path.starts_with(dir) {
                    continue;
                }
                if path.is_dir() && depth < 8 {
                    frontier.push((path, depth + 1));
                } else if path.is_file() && path.extension().is_some_and(|e| e == "urdf") {
                    // Named as a client names it: the entry's own path, not a link's target.
                    if let Ok(name) = entry.path().strip_prefix(dir) {
                        found.push(name.to_string_lossy().into_owned());
                    }
                }
            }
        }
        found.sort();
        found.dedup();
        found.truncate(MAX_LISTED_URDF);
        found
    }

    /// The canonical path of file `name` inside the URDF directory.
    fn resolve(&self, key: &str, name: &str) -> Result<String, ApiError> {
        let Some(dir) = &self.urdf_dir else {
            return Err(invalid_config(format!(
                "config.{key}: this server opens no file a client names; it serves URDF files by \
                 name when started with --urdf-dir DIR"
            )));
        };
        let relative = Path::new(name);
        let plain = !name.is_empty()
            && relative
                .components()
                .all(|c| matches!(c, Component::Normal(_)));
        if !plain {
            return Err(invalid_config(format!(
                "config.{key}: '{name}' must be a relative name inside the URDF directory, \
                 without '..', '.' or a leading '/'"
            )));
        }
        let missing = || {
            invalid_config(format!(
                "config.{key}: no file '{name}' in the URDF directory"
            ))
        };
        let resolved = dir.join(relative).canonicalize().map_err(|_| missing())?;
        if !resolved.starts_with(dir) {
            return Err(invalid_config(format!(
                "config.{key}: '{name}' resolves outside the URDF directory"
            )));
        }
        if !resolved.is_file() {
            return Err(missing());
        }
        Ok(resolved.to_string_lossy().into_owned())
    }

    /// Refuses the file `name` (resolved at `resolved`) when a file it names (a URDF's mesh)
    /// lies outside the URDF directory or is missing: no served file reads another elsewhere.
    fn check_named_files(
        &self,
        plant: &PlantEntry,
        key: &str,
        name: &str,
        resolved: &str,
    ) -> Result<(), ApiError> {
        let Some(dir) = &self.urdf_dir else {
            return Ok(());
        };
        let files = (plant.named_files)(key, Path::new(resolved)).map_err(|e| {
            let message = e.to_string().replace(resolved, name);
            invalid_config(format!(
                "config.{key}: {}",
                message.replace(&format!("{}/", dir.display()), "")
            ))
        })?;
        for (mesh, path) in files {
            let inside = path
                .canonicalize()
                .is_ok_and(|p| p.starts_with(dir) && p.is_file());
            if !inside {
                return Err(invalid_config(format!(
                    "config.{key}: '{name}' names the mesh '{mesh}', which is not a file inside \
                     the URDF directory (a served URDF reads only files beside it: no '..', \
                     absolute or file:// name that leaves the directory)"
                )));
            }
        }
        Ok(())
    }

    /// Checks that an env of `plants` sub-envs with this spec stays within the limits: the
    /// episode length, and the nominal cost of one step against `max_step_ms`; the cost, in
    /// nanoseconds, when it does.
    pub fn check_env(
        &self,
        plant: &PlantEntry,
        spec: &PlantSpec,
        plants: usize,
    ) -> Result<f64, ApiError> {
        if spec.max_steps > MAX_EPISODE_STEPS {
            return Err(invalid_config(format!(
                "config: an episode of {} control steps ({}) exceeds the service's limit of \
                 {MAX_EPISODE_STEPS}",
                spec.max_steps, plant.episode_keys
            )));
        }
        let budget_ns = self.max_step_ms * 1e6;
        let substep_ns = plant.substep_ns * (plant.cost_scale)(spec.action_space.dim());
        let cost_ns = plants as f64 * spec.substeps as f64 * substep_ns;
        if cost_ns > budget_ns {
            let per_env = spec.substeps as f64 * substep_ns;
            let max_substeps = (budget_ns / (plants as f64 * substep_ns)).floor();
            let max_envs = (budget_ns / per_env).floor();
            let key = if plants > 1 {
                "substeps / num_envs"
            } else {
                "substeps"
            };
            return Err(invalid_config(format!(
                "config.{key}: one step would cost about {:.1} ms of physics ({plants} env(s) x {} \
                 substeps x {:.2} us per {} substep), over the service's per-request budget of \
                 {} ms (--max-step-ms): at most {max_substeps} substeps at num_envs = {plants}, or \
                 at most {max_envs} envs at substeps = {}",
                cost_ns / 1e6,
                spec.substeps,
                substep_ns / 1e3,
                plant.id,
                self.max_step_ms,
                spec.substeps,
            )));
        }
        Ok(cost_ns)
    }

    /// How many model-query points of a plant of `inputs` inputs one blocking slice evaluates:
    /// the budget's worth, at least 1.
    pub fn model_slice(&self, plant: &PlantEntry, inputs: usize) -> usize {
        let point_ns = plant.model_point_ns * (plant.cost_scale)(inputs).powi(2);
        ((self.max_step_ms * 1e6 / point_ns).floor() as usize).clamp(1, MAX_MODEL_BATCH)
    }
}

/// Whether a single env with this nominal step cost steps on the request's own thread.
pub fn steps_inline(step_cost_ns: f64) -> bool {
    step_cost_ns <= INLINE_STEP_NS
}
