//! `mtlhrl bench plant`: single-thread control-step throughput of a plant, optionally next to
//! the straightforward NumPy implementation in `benches/`, run on the same machine in the same
//! command so that the ratio compares like with like.

use std::path::Path;
use std::process::Command;
use std::time::Instant;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::plant::{Plant, ResetOptions};

/// Throughput of one run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Throughput {
    /// Control steps timed per repetition.
    pub steps: u64,
    /// Control steps per second, best of the repetitions.
    pub steps_per_second: f64,
    /// Control steps per second, median of the repetitions.
    pub median_steps_per_second: f64,
}

/// The action that holds the model's equilibrium at e = 0 (for a fully actuated control-affine
/// model, u = -B^-1 f(0, 0)); zeros when the input matrix is not square and invertible.
pub fn holding_action(plant: &dyn Plant) -> Result<Vec<f64>> {
    let model = plant.dynamics();
    let (n, m) = (model.state_dim(), model.action_dim());
    let zero_u = vec![0.0; m];
    let drift = model.drift(0.0, &vec![0.0; n], &zero_u)?;
    let (_, b) = model.jacobians(0.0, &vec![0.0; n], &zero_u)?;
    Ok(match b.try_inverse() {
        Some(b_inv) if n == m => (-(b_inv * drift)).iter().copied().collect(),
        _ => zero_u,
    })
}

/// Steps `plant` with `action` for `steps` control steps, `repetitions` times after a warm-up,
/// resetting (continuing the noise streams) whenever an episode ends.
pub fn plant_throughput(
    plant: &mut dyn Plant,
    action: &[f64],
    steps: u64,
    repetitions: usize,
) -> Result<Throughput> {
    plant.reset(Some(0), &ResetOptions::default())?;
    let mut run = |n: u64| -> Result<f64> {
        let start = Instant::now();
        for _ in 0..n {
            let step = plant.step(action)?;
            if step.terminated || step.truncated {
                plant.reset(None, &ResetOptions::default())?;
            }
        }
        Ok(start.elapsed().as_secs_f64())
    };
    run(steps / 10 + 1)?;
    let mut rates: Vec<f64> = (0..repetitions.max(1))
        .map(|_| run(steps).map(|s| steps as f64 / s))
        .collect::<Result<_>>()?;
    rates.sort_by(f64::total_cmp);
    Ok(Throughput {
        steps,
        steps_per_second: rates[rates.len() - 1],
        median_steps_per_second: rates[rates.len() / 2],
    })
}

/// Runs the NumPy reference script (`benches/<plant>_numpy.py`) and reads its JSON result.
pub fn numpy_throughput(
    python: &str,
    script: &Path,
    steps: u64,
    repetitions: usize,
) -> Result<Throughput> {
    let output = Command::new(python)
        .arg(script)
        .args([
            "--steps",
            &steps.to_string(),
            "--repetitions",
            &repetitions.to_string(),
        ])
        .output()
        .map_err(|e| Error::Output(format!("cannot run {python} {}: {e}", script.display())))?;
    if !output.status.success() {
        return Err(Error::Output(format!(
            "{} failed: {}",
            script.display(),
            String::from_utf8_lossy(&output.stderr).trim()
        )));
    }
    serde_json::from_slice(&output.stdout)
        .map_err(|e| Error::Output(format!("{}: bad JSON output: {e}", script.display())))
}
