//! A run's directory: its learning curve (`curve.csv`), episode log (`episodes.csv`), and
//! where its checkpoint and best policy live.

use std::io::Write;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result, io_at};
use crate::learn::agent::StabilityDiagnostics;
use crate::learn::checkpoint::{load_state, move_in};
use crate::learn::run::state::{CheckpointState, ProgressState};

/// One evaluation: a row of the learning curve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CurvePoint {
    /// Env steps at the evaluation.
    pub env_steps: u64,
    /// Training episodes finished.
    pub episodes: u64,
    /// Gradient updates made.
    pub updates: u64,
    /// Mean evaluation return of the greedy policy.
    pub eval_return: f64,
    /// (return - random) / (reference - random), when both anchors exist.
    pub normalized_return: Option<f64>,
    /// Mean IAE over the evaluation seeds.
    pub iae: f64,
    /// Mean ISE over the evaluation seeds.
    pub ise: f64,
    /// Evaluation episodes that diverged.
    pub diverged: usize,
    /// Stability figures (agents with a Lyapunov function).
    pub stability: Option<StabilityDiagnostics>,
    /// Wall time in seconds since the run began (over all its sessions).
    pub wall_seconds: f64,
}

/// Where a run writes.
pub struct RunDir {
    /// The output directory.
    pub root: PathBuf,
}

pub(crate) const CURVE_HEADER: &str = "env_steps,episodes,updates,eval_return,normalized_return,iae,ise,diverged,wall_seconds,lyapunov_satisfied,multiplier,mean_lyapunov";
const EPISODE_HEADER: &str = "episode,env_steps,return,length";

/// The learning curve of the run in `dir` (its `curve.csv`): (env steps, wall seconds, the
/// `column`) at each evaluation; evaluations without a finite value there (an empty
/// `normalized_return`) are left out.
pub fn read_curve(dir: &Path, column: &str) -> Result<Vec<[f64; 3]>> {
    let path = dir.join("curve.csv");
    let text = std::fs::read_to_string(&path).map_err(|e| {
        Error::Io(format!(
            "{}: {e} (a training run's directory holds curve.csv)",
            path.display()
        ))
    })?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let index = |name: &str| {
        header.iter().position(|h| *h == name).ok_or_else(|| {
            Error::Config(format!(
                "{} has no column '{name}'; it has: {}",
                path.display(),
                header.join(", ")
            ))
        })
    };
    let columns = [index("env_steps")?, index("wall_seconds")?, index(column)?];
    let mut points = Vec::new();
    for (row, line) in lines.enumerate() {
        let cells: Vec<&str> = line.split(',').collect();
        let value = |k: usize| cells.get(k).and_then(|c| c.parse::<f64>().ok());
        let [steps, wall, y] = columns.map(value);
        match (steps, wall) {
            (Some(steps), Some(wall)) if steps.is_finite() && wall.is_finite() => {
                if let Some(y) = y.filter(|y| y.is_finite()) {
                    points.push([steps, wall, y]);
                }
            }
            _ => {
                return Err(Error::Config(format!(
                    "{}: row {} has no env_steps or wall_seconds",
                    path.display(),
                    row + 2
                )));
            }
        }
    }
    if points.is_empty() {
        return Err(Error::Config(format!(
            "{}: no evaluation with a value of '{column}'",
            path.display()
        )));
    }
    Ok(points)
}

impl RunDir {
    /// The checkpoint directory.
    pub fn checkpoint(&self) -> PathBuf {
        self.root.join("checkpoint")
    }

    /// The best policy's checkpoint directory (`train.keep_best`).
    pub fn best(&self) -> PathBuf {
        self.root.join("best")
    }

    /// The run's policy, by the one rule that `checkpoint:DIR` on a run directory, a daemon
    /// run's `run:ID` and its `act` route all follow: its kept best (`train.keep_best`) when it
    /// has one, else its latest checkpoint. A best policy being swapped for a newer one counts
    /// as kept (the reader waits for the swap).
    pub fn policy(&self) -> PathBuf {
        if crate::learn::checkpoint::is_present(&self.best()) {
            self.best()
        } else {
            self.checkpoint()
        }
    }

    /// A best policy found since the last checkpoint: it becomes `best/` with the next
    /// checkpoint, which records it, and is dropped by a resume from an earlier one.
    pub(super) fn best_pending(&self) -> PathBuf {
        self.root.join(".best.pending")
    }

    /// Moves the pending best policy, if any, to `best/` (a crash mid-move leaves the pending
    /// one in place for the resume to move again).
    pub(super) fn promote_best(&self) -> Result<()> {
        let pending = self.best_pending();
        if !pending.is_dir() {
            return Ok(());
        }
        move_in(&self.best(), &pending)
    }

    /// Drops a pending best policy (a new run's: left by a run stopped before its first
    /// checkpoint).
    pub(super) fn discard_pending_best(&self) -> Result<()> {
        if self.best_pending().is_dir() {
            remove_dir(&self.best_pending())?;
        }
        Ok(())
    }

    /// On a resume from a checkpoint that records `best`: a best policy pending at the stop is
    /// this checkpoint's if the checkpoint records it (the stop came between the two writes),
    /// and becomes `best/`; otherwise it is from after the checkpoint, and the run finds it
    /// again, bit for bit, or not at all (a changed budget): dropped.
    pub(super) fn settle_pending_best(&self, best: Option<(u64, f64)>) -> Result<()> {
        if !self.best_pending().is_dir() {
            return Ok(());
        }
        let pending: CheckpointState = load_state(&self.best_pending())?;
        if pending.progress.best.is_some() && pending.progress.best == best {
            self.promote_best()
        } else {
            remove_dir(&self.best_pending())
        }
    }

    /// Writes the run's effective config (`config.toml`).
    pub(super) fn write_config(&self, text: &str) -> Result<()> {
        std::fs::write(self.file("config.toml"), text).map_err(io_at(&self.root))
    }

    /// Keeps the learning curve's and the episode log's rows up to `env_steps` (what a run wrote
    /// after its last checkpoint goes), creating either file with its header if absent.
    pub(super) fn keep_logs_until(&self, env_steps: u64) -> Result<()> {
        self.trim_csv("curve.csv", CURVE_HEADER, 0, env_steps)?;
        self.trim_csv("episodes.csv", EPISODE_HEADER, 1, env_steps)
    }

    /// Adds an evaluation to the learning curve.
    pub(super) fn append_curve(&self, point: &CurvePoint) -> Result<()> {
        let stability = point.stability.as_ref();
        let line = format!(
            "{},{},{},{},{},{},{},{},{:.3},{},{},{}",
            point.env_steps,
            point.episodes,
            point.updates,
            point.eval_return,
            cell(point.normalized_return),
            point.iae,
            point.ise,
            point.diverged,
            point.wall_seconds,
            cell(stability.map(|s| s.satisfied)),
            cell(stability.map(|s| s.multiplier)),
            cell(stability.map(|s| s.mean_value)),
        );
        self.append("curve.csv", &line)
    }

    /// Adds the episode that ended at `progress` to the episode log.
    pub(super) fn append_episode(
        &self,
        progress: &ProgressState,
        episode_return: f64,
        length: u64,
    ) -> Result<()> {
        let line = format!(
            "{},{},{episode_return},{length}",
            progress.episodes, progress.env_steps
        );
        self.append("episodes.csv", &line)
    }

    fn file(&self, name: &str) -> PathBuf {
        self.root.join(name)
    }

    /// Keeps the rows of a CSV up to `env_steps` (column `column`), dropping what a run wrote
    /// after its last checkpoint; creates the file with its header if absent.
    fn trim_csv(&self, name: &str, header: &str, column: usize, env_steps: u64) -> Result<()> {
        let path = self.file(name);
        let text = std::fs::read_to_string(&path).unwrap_or_default();
        let mut out = format!("{header}\n");
        for line in text.lines().skip(1) {
            let steps: Option<u64> = line.split(',').nth(column).and_then(|v| v.parse().ok());
            if steps.is_some_and(|s| s <= env_steps) {
                out.push_str(line);
                out.push('\n');
            }
        }
        std::fs::write(&path, out).map_err(io_at(&path))
    }

    fn append(&self, name: &str, line: &str) -> Result<()> {
        let path = self.file(name);
        let mut file = std::fs::OpenOptions::new()
            .append(true)
            .create(true)
            .open(&path)
            .map_err(io_at(&path))?;
        writeln!(file, "{line}").map_err(io_at(&path))
    }
}

fn cell(v: Option<f64>) -> String {
    v.map_or_else(String::new, |v| format!("{v}"))
}

/// Removes directory `dir` and what it holds.
fn remove_dir(dir: &Path) -> Result<()> {
    std::fs::remove_dir_all(dir).map_err(io_at(dir))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_curve_reads_its_columns_by_name_and_leaves_out_evaluations_without_a_value() {
        let dir = std::env::temp_dir().join(format!("mtlhrl-read-curve-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(
            dir.join("curve.csv"),
            format!("{CURVE_HEADER}\n5000,5,1,-5.3,,5.3,1.2,0,24.5,,,\n10000,10,2,-3.0,0.9,3.0,0.6,0,56.9,,,\n"),
        )
        .unwrap();
        assert_eq!(
            read_curve(&dir, "iae").unwrap(),
            vec![[5000.0, 24.5, 5.3], [10000.0, 56.9, 3.0]]
        );
        assert_eq!(
            read_curve(&dir, "normalized_return").unwrap(),
            vec![[10000.0, 56.9, 0.9]]
        );
        assert!(read_curve(&dir, "lyapunov_satisfied").is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
