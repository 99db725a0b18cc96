//! Checkpoint files (DESIGN §5): each network as SafeTensors, each optimizer's state as burn's
//! record bytes, and a JSON sidecar (`state.json`) with the config, counters, generator states
//! and the networks' parameter ids. A checkpoint directory is written beside its final place
//! and renamed into it, so a crash never leaves a half-written checkpoint behind.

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

fn io(path: &Path, e: impl std::fmt::Display) -> Error {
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
    network.save_into(&mut store).map_err(|e| io(&path, e))?;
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
        return Err(io(&path, "missing from the checkpoint"));
    }
    let mut store = SafetensorsStore::from_file(&path);
    let result = network.load_from(&mut store).map_err(|e| io(&path, e))?;
    if !result.is_success() || !result.missing.is_empty() || !result.unused.is_empty() {
        return Err(io(&path, format!("does not fit the network: {result:?}")));
    }
    if ids.len() != parameter_ids(&network).len() {
        return Err(io(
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
            io(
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
        .map_err(|e| io(&path, format!("{e:?}")))?;
    std::fs::write(&path, &bytes[..]).map_err(|e| io(&path, e))
}

/// Loads an optimizer's state from `dir/name.optim` into `optimizer` (built with the same config).
pub fn load_optimizer(
    optimizer: ModuleOptimizer,
    dir: &Path,
    name: &str,
) -> Result<ModuleOptimizer> {
    let path = dir.join(format!("{name}.optim"));
    let bytes = std::fs::read(&path).map_err(|e| io(&path, e))?;
    optimizer
        .from_bytes(burn::tensor::Bytes::from_bytes_vec(bytes))
        .map_err(|e| io(&path, format!("{e:?}")))
}

/// Writes `state` as the sidecar of `dir`.
pub fn save_state<T: Serialize>(state: &T, dir: &Path) -> Result<()> {
    let path = dir.join(STATE_FILE);
    let text = serde_json::to_string_pretty(state).map_err(|e| io(&path, e))?;
    std::fs::write(&path, text).map_err(|e| io(&path, e))
}

/// Reads the sidecar of `dir`.
pub fn load_state<T: DeserializeOwned>(dir: &Path) -> Result<T> {
    let path = dir.join(STATE_FILE);
    let text = std::fs::read_to_string(&path).map_err(|e| io(&path, e))?;
    serde_json::from_str(&text).map_err(|e| io(&path, e))
}

/// Writes a checkpoint with `write` into a fresh directory beside `dir`, then swaps it in: the
/// old checkpoint stays whole until the new one is complete.
pub fn write_atomically(dir: &Path, write: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    let parent = dir.parent().unwrap_or(Path::new("."));
    std::fs::create_dir_all(parent).map_err(|e| io(parent, e))?;
    let name = dir
        .file_name()
        .map_or_else(|| "checkpoint".into(), |n| n.to_string_lossy().to_string());
    let staging: PathBuf = parent.join(format!(".{name}.partial"));
    let old: PathBuf = parent.join(format!(".{name}.old"));
    for stale in [&staging, &old] {
        if stale.exists() {
            std::fs::remove_dir_all(stale).map_err(|e| io(stale, e))?;
        }
    }
    std::fs::create_dir_all(&staging).map_err(|e| io(&staging, e))?;
    write(&staging)?;
    if dir.exists() {
        std::fs::rename(dir, &old).map_err(|e| io(dir, e))?;
    }
    std::fs::rename(&staging, dir).map_err(|e| io(dir, e))?;
    if old.exists() {
        std::fs::remove_dir_all(&old).map_err(|e| io(&old, e))?;
    }
    Ok(())
}
