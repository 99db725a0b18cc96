//! Checkpoint files (DESIGN §5): each network as SafeTensors, each optimizer's state as burn's
//! record bytes, and a JSON sidecar (`state.json`) with the config, counters, generator states
//! and the networks' parameter ids. A checkpoint directory is written beside its final place
//! and renamed into it, so a crash never leaves a half-written checkpoint behind (nor, with
//! [`recover`], none at all).

use crate::error::io_at;
use std::path::{Path, PathBuf};

use burn::module::{Module, ModuleMapper, Param, ParamId};
use burn::optim::ModuleOptimizer;
use burn::store::{ModuleSnapshot, SafetensorsStore};
use burn::tensor::Tensor;
use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::error::{Error, Result};
use crate::learn::target::parameter_ids;

/// The sidecar's file name.
pub const STATE_FILE: &str = "state.json";

/// A file that was read or written but whose contents do not fit (a record, a state).
fn bad_file(path: &Path, e: impl std::fmt::Display) -> Error {
    Error::Io(format!("{}: {e}", path.display()))
}

/// Writes `network` to `dir/name.safetensors`; returns its name and parameter ids (for the
/// sidecar).
pub fn save_network<M: Module + ModuleSnapshot>(
    network: &M,
    dir: &Path,
    name: &str,
) -> Result<(String, Vec<u64>)> {
    let path = dir.join(format!("{name}.safetensors"));
    let mut store = SafetensorsStore::from_file(&path);
    network
        .save_into(&mut store)
        .map_err(|e| bad_file(&path, e))?;
    let ids = parameter_ids(network).iter().map(|id| id.val()).collect();
    Ok((name.to_string(), ids))
}

/// Loads `dir/name.safetensors` into `network` (built with the same shape) and gives its
/// parameters the saved ids, so optimizer state saved with them applies again.
pub fn load_network<M: Module + ModuleSnapshot>(
    mut network: M,
    dir: &Path,
    name: &str,
    ids: &[u64],
) -> Result<M> {
    let path = dir.join(format!("{name}.safetensors"));
    if !path.is_file() {
        return Err(bad_file(&path, "missing from the checkpoint"));
    }
    let mut store = SafetensorsStore::from_file(&path);
    let result = network
        .load_from(&mut store)
        .map_err(|e| bad_file(&path, e))?;
    if !result.is_success() || !result.missing.is_empty() || !result.unused.is_empty() {
        return Err(bad_file(
            &path,
            format!("does not fit the network: {result:?}"),
        ));
    }
    if ids.len() != parameter_ids(&network).len() {
        return Err(bad_file(
            &path,
            "parameter ids in state.json do not fit the network",
        ));
    }
    struct Reid<'a>(std::slice::Iter<'a, u64>);
    impl ModuleMapper for Reid<'_> {
        fn map_float<const D: usize>(&mut self, param: Param<Tensor<D>>) -> Param<Tensor<D>> {
            let (_, value, mapper) = param.consume();
            let id = ParamId::from(*self.0.next().expect("counted above"));
            Param::from_mapped_value(id, value, mapper)
        }
    }
    Ok(network.map(&mut Reid(ids.iter())))
}

/// The ids saved for network `name` among a sidecar's `(name, ids)` pairs.
pub fn named_ids<'a>(ids: &'a [(String, Vec<u64>)], name: &str, dir: &Path) -> Result<&'a [u64]> {
    ids.iter()
        .find(|(n, _)| n == name)
        .map(|(_, ids)| ids.as_slice())
        .ok_or_else(|| {
            bad_file(
                &dir.join(STATE_FILE),
                format!("no parameter ids for {name}"),
            )
        })
}

/// Writes an optimizer's state to `dir/name.optim`.
pub fn save_optimizer(optimizer: &ModuleOptimizer, dir: &Path, name: &str) -> Result<()> {
    let path = dir.join(format!("{name}.optim"));
    let bytes = optimizer
        .into_bytes()
        .map_err(|e| bad_file(&path, format!("{e:?}")))?;
    std::fs::write(&path, &bytes[..]).map_err(io_at(&path))
}

/// Loads an optimizer's state from `dir/name.optim` into `optimizer` (built with the same config).
pub fn load_optimizer(
    optimizer: ModuleOptimizer,
    dir: &Path,
    name: &str,
) -> Result<ModuleOptimizer> {
    let path = dir.join(format!("{name}.optim"));
    let bytes = std::fs::read(&path).map_err(io_at(&path))?;
    optimizer
        .from_bytes(burn::tensor::Bytes::from_bytes_vec(bytes))
        .map_err(|e| bad_file(&path, format!("{e:?}")))
}

/// Writes `state` as the sidecar of `dir`.
pub fn save_state<T: Serialize>(state: &T, dir: &Path) -> Result<()> {
    let path = dir.join(STATE_FILE);
    let text = serde_json::to_string_pretty(state).map_err(|e| bad_file(&path, e))?;
    std::fs::write(&path, text).map_err(io_at(&path))
}

/// Reads the sidecar of `dir`, first putting back the previous checkpoint if a write was cut off
/// while `dir` was moved aside ([`recover`]).
pub fn load_state<T: DeserializeOwned>(dir: &Path) -> Result<T> {
    recover(dir)?;
    read_state(dir)
}

/// Reads the sidecar of `dir` as it is, recovering nothing: for a checkpoint that another
/// process, its writer, may be swapping right now (a recovery there would undo its swap).
pub fn read_state<T: DeserializeOwned>(dir: &Path) -> Result<T> {
    let path = dir.join(STATE_FILE);
    let text = std::fs::read_to_string(&path).map_err(io_at(&path))?;
    serde_json::from_str(&text).map_err(|e| bad_file(&path, e))
}

/// The staging directory and the previous checkpoint's place beside checkpoint `dir`:
/// `.NAME.partial` and `.NAME.old`.
fn siblings(dir: &Path) -> (PathBuf, PathBuf) {
    let parent = dir.parent().unwrap_or(Path::new("."));
    let name = dir
        .file_name()
        .map_or_else(|| "checkpoint".into(), |n| n.to_string_lossy().to_string());
    (
        parent.join(format!(".{name}.partial")),
        parent.join(format!(".{name}.old")),
    )
}

/// Whether checkpoint `dir` is there, or being swapped for a newer one (its previous copy
/// aside, the new one not yet in): a reader that waits for the swap finds it.
pub fn is_present(dir: &Path) -> bool {
    dir.is_dir() || siblings(dir).1.is_dir()
}

/// Puts the previous checkpoint back at `dir` when a write stopped between moving it aside and
/// moving the new one in (only `.NAME.old` is there); returns whether it did. Without this a run
/// killed at that moment would have no checkpoint, and its next write would delete the old one.
pub fn recover(dir: &Path) -> Result<bool> {
    let (_, old) = siblings(dir);
    if dir.exists() || !old.is_dir() {
        return Ok(false);
    }
    std::fs::rename(&old, dir).map_err(io_at(&old))?;
    Ok(true)
}

/// The points of [`write_atomically`] after which a crash is simulated in its tests.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Stage {
    /// The new checkpoint is complete in the staging directory.
    Staged,
    /// The previous checkpoint is moved aside.
    MovedAside,
    /// The new checkpoint is in place; the previous one is not yet deleted.
    SwappedIn,
}

/// Writes a checkpoint with `write` into a fresh directory beside `dir`, then swaps it in: the
/// old checkpoint stays whole until the new one is complete, and a crash at any point leaves
/// one whole checkpoint (the old one put back by [`recover`], or the new one).
pub fn write_atomically(dir: &Path, write: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    write_stopping_after(dir, write, None)
}

/// [`write_atomically`], returning early after `stop` as a crash there would.
fn write_stopping_after(
    dir: &Path,
    write: impl FnOnce(&Path) -> Result<()>,
    stop: Option<Stage>,
) -> Result<()> {
    recover(dir)?;
    let (staging, old) = siblings(dir);
    let parent = dir.parent().unwrap_or(Path::new("."));
    std::fs::create_dir_all(parent).map_err(io_at(parent))?;
    for stale in [&staging, &old] {
        if stale.exists() {
            std::fs::remove_dir_all(stale).map_err(io_at(stale))?;
        }
    }
    std::fs::create_dir_all(&staging).map_err(io_at(&staging))?;
    write(&staging)?;
    if stop == Some(Stage::Staged) {
        return Ok(());
    }
    swap_in(dir, &staging, stop)
}

/// Moves the whole checkpoint directory `source` to `dir`, replacing the one there: `source`
/// stays whole until it is renamed into place, so a crash at any point leaves it to be moved
/// again, and `dir` whole or put back by [`recover`].
pub fn move_in(dir: &Path, source: &Path) -> Result<()> {
    recover(dir)?;
    let (_, old) = siblings(dir);
    if old.exists() {
        std::fs::remove_dir_all(&old).map_err(io_at(&old))?;
    }
    swap_in(dir, source, None)
}

/// The swap of both writes: `dir` aside, `source` in, the old one deleted.
fn swap_in(dir: &Path, source: &Path, stop: Option<Stage>) -> Result<()> {
    let (_, old) = siblings(dir);
    if dir.exists() {
        std::fs::rename(dir, &old).map_err(io_at(dir))?;
    }
    if stop == Some(Stage::MovedAside) {
        return Ok(());
    }
    std::fs::rename(source, dir).map_err(io_at(dir))?;
    if stop == Some(Stage::SwappedIn) {
        return Ok(());
    }
    if old.exists() {
        std::fs::remove_dir_all(&old).map_err(io_at(&old))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write_version(version: u64) -> impl FnOnce(&Path) -> Result<()> {
        move |staging| {
            std::fs::write(staging.join("weights.bin"), vec![version as u8; 64])
                .map_err(|e| bad_file(staging, e))?;
            save_state(&version, staging)
        }
    }

    /// The checkpoint's version and whether its other file agrees with it (a whole checkpoint).
    fn read_version(dir: &Path) -> (u64, bool) {
        let version: u64 = load_state(dir).expect("a checkpoint");
        let weights = std::fs::read(dir.join("weights.bin")).expect("its weights");
        (version, weights == vec![version as u8; 64])
    }

    #[test]
    fn a_crash_at_any_point_of_a_write_leaves_one_whole_checkpoint() {
        let root = std::env::temp_dir().join(format!("mtlhrl-ckpt-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        let dir = root.join("checkpoint");
        write_atomically(&dir, write_version(1)).unwrap();
        for stage in [Stage::Staged, Stage::MovedAside, Stage::SwappedIn] {
            write_atomically(&dir, write_version(1)).unwrap();
            write_stopping_after(&dir, write_version(2), Some(stage)).unwrap();
            // Before the swap the old checkpoint is what a resume finds (put back if it was
            // moved aside), after it the new one.
            let want = if stage == Stage::SwappedIn { 2 } else { 1 };
            assert_eq!(read_version(&dir), (want, true), "crash after {stage:?}");
            // The next write goes through and leaves nothing beside the checkpoint.
            write_atomically(&dir, write_version(3)).unwrap();
            assert_eq!(read_version(&dir), (3, true), "after {stage:?}");
            let mut entries: Vec<_> = std::fs::read_dir(&root)
                .unwrap()
                .map(|e| e.unwrap().file_name())
                .collect();
            entries.sort();
            assert_eq!(entries, vec!["checkpoint"], "after {stage:?}");
        }
        // A write that fails half-way leaves the previous checkpoint as it was.
        let failed = write_atomically(&dir, |staging| {
            std::fs::write(staging.join("weights.bin"), [9u8; 8]).map_err(io_at(staging))?;
            Err(Error::Io("disk full".into()))
        });
        assert!(failed.is_err());
        assert_eq!(read_version(&dir), (3, true));
        std::fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn a_checkpoint_moved_in_survives_a_crash_mid_move_and_moves_in_on_the_retry() {
        let root = std::env::temp_dir().join(format!("mtlhrl-ckpt-move-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        let (dir, source) = (root.join("best"), root.join("pending"));
        write_atomically(&dir, write_version(1)).unwrap();
        write_atomically(&source, write_version(2)).unwrap();
        // A crash after the old one went aside: it is put back, and the source is still whole.
        swap_in(&dir, &source, Some(Stage::MovedAside)).unwrap();
        assert!(recover(&dir).unwrap());
        assert_eq!(read_version(&dir), (1, true));
        assert_eq!(read_version(&source), (2, true));
        move_in(&dir, &source).unwrap();
        assert_eq!(read_version(&dir), (2, true));
        let entries: Vec<_> = std::fs::read_dir(&root)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(entries, vec!["best"]);
        std::fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn recovery_leaves_a_present_checkpoint_alone() {
        let root = std::env::temp_dir().join(format!("mtlhrl-ckpt-alone-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        let dir = root.join("checkpoint");
        // Nothing at all: nothing to recover, and loading says so.
        assert!(!recover(&dir).unwrap());
        assert!(load_state::<u64>(&dir).is_err());
        write_atomically(&dir, write_version(4)).unwrap();
        assert!(!recover(&dir).unwrap());
        assert_eq!(read_version(&dir), (4, true));
        std::fs::remove_dir_all(&root).unwrap();
    }
}
