//! A trained policy from its checkpoint: for `eval`, `stability`, `checkpoint:DIR` and the
//! service's runs (which read a checkpoint while its training process may write it).

use std::path::Path;

use crate::control::{self, Controller, ControllerConfig};
use crate::error::{Error, Result};
use crate::learn::checkpoint::load_state;
use crate::learn::run::spec::TrainSpec;
use crate::learn::run::state::CheckpointState;
use crate::plant::Plant;

/// A trained policy's spec and Lyapunov function, as its checkpoint holds them.
pub struct Trained {
    /// The spec it was trained with.
    pub spec: TrainSpec,
    /// Its Lyapunov function (MTLHRL variants with the constraint).
    pub lyapunov: Option<crate::learn::lyapunov::NeuralLyapunov>,
}

/// A controller by name for `plant`: a reference or baseline controller (`reference`, `pd`,
/// `zero`, `random`, ...) or a trained policy (`checkpoint:DIR`, with what it was trained with;
/// it must have been trained on this plant).
pub fn load_controller(
    name: &str,
    plant: &dyn Plant,
    controllers: &ControllerConfig,
) -> Result<(Box<dyn Controller>, Option<Trained>)> {
    let Some(dir) = name.strip_prefix("checkpoint:") else {
        return Ok((control::build_controller(name, plant, controllers)?, None));
    };
    let (policy, trained) = load_policy(Path::new(dir))?;
    let id = &plant.spec().id;
    if &trained.spec.plant != id {
        return Err(Error::Config(format!(
            "{dir} was trained on {}, not {id}",
            trained.spec.plant
        )));
    }
    Ok((policy, Some(trained)))
}

/// The greedy policy of a checkpoint directory (a run's `checkpoint/` or `best/`), or of a run
/// directory: its `best/` when it kept one (`train.keep_best`), else its `checkpoint/`; with
/// the spec it was trained with and its Lyapunov function if it has one.
pub fn load_policy(dir: &Path) -> Result<(Box<dyn Controller>, Trained)> {
    let dir = if dir.join(crate::learn::checkpoint::STATE_FILE).is_file() {
        dir.to_path_buf()
    } else {
        crate::learn::run::RunDir {
            root: dir.to_path_buf(),
        }
        .policy()
    };
    policy_of(&dir, load_state(&dir)?)
}

/// The greedy policy of checkpoint `dir` while its training process may be writing it (the
/// service's runs): nothing is recovered (that is the writer's job, and a recovery would undo
/// its swap), and a read that a swap overlapped, seen by the sidecar's modification time, is
/// read again. Returns the time of the checkpoint it read.
pub fn load_live_policy(
    dir: &Path,
) -> Result<(Box<dyn Controller>, Trained, std::time::SystemTime)> {
    let stamp = || {
        std::fs::metadata(dir.join(crate::learn::checkpoint::STATE_FILE))
            .and_then(|m| m.modified())
            .ok()
    };
    // The swap is two renames; a second covers it many times over.
    for _ in 0..50 {
        if let Some(before) = stamp() {
            let loaded = crate::learn::checkpoint::read_state(dir).and_then(|s| policy_of(dir, s));
            if stamp() == Some(before) {
                let (policy, trained) = loaded?;
                return Ok((policy, trained, before));
            }
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    Err(Error::Conflict(format!(
        "{} has no checkpoint to read now (none written yet, or one being written)",
        dir.display()
    )))
}

/// The policy a checkpoint's sidecar `state` describes, its networks read from `dir`.
fn policy_of(dir: &Path, state: CheckpointState) -> Result<(Box<dyn Controller>, Trained)> {
    let dir = dir.to_path_buf();
    let table: toml::Table = state
        .config
        .parse()
        .map_err(|e| Error::Config(format!("{}: config: {e}", dir.display())))?;
    let spec = TrainSpec::from_table(state.algo, &state.plant, &table)?;
    let plant = crate::plant::build_plant(&spec.plant, &spec.plant_table)?;
    let (policy, lyapunov) =
        spec.algorithm
            .policy(plant.as_ref(), &spec.controller, &dir, state.agent)?;
    Ok((policy, Trained { spec, lyapunov }))
}
