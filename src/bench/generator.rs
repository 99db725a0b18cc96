//! `mtlhrl bench generator`: the cost of one Lyapunov-loss step (V, LV by tangent propagation,
//! the hinge loss E[max(0, LV + alpha V - beta)^2], its backward pass) per batch against the
//! state dimension n, with the exact trace (n second directional derivatives) and Hutchinson's
//! estimate (k probes). Exact: n + 1 directions through psi, each costing O(n w + w^2) per row,
//! so between linear and quadratic in n; Hutchinson: k + 1 directions plus forming sigma z
//! (O(k n^2) per row for a dense sigma), so about linear in n until the n^2 term shows.

use std::time::Instant;

use burn::tensor::Tensor;
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::learn::lyapunov::{LyapunovConfig, NeuralLyapunov};
use crate::learn::noise::NoiseStream;
use crate::learn::{autodiff, batch, seed_backend};

/// One row of the generator benchmark.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GeneratorCost {
    /// State dimension n (the noise is n-dimensional too, sigma dense).
    pub state_dim: usize,
    /// "exact" or "hutchinson-k".
    pub trace: String,
    /// Batch rows.
    pub batch: usize,
    /// Median milliseconds per loss step (forward + backward).
    pub milliseconds: f64,
}

/// Median milliseconds of `reps` Lyapunov-loss steps at dimension `n` (after one warm-up),
/// with the exact trace (`probes = None`) or Hutchinson's with `probes`.
pub fn generator_cost(
    n: usize,
    rows: usize,
    probes: Option<usize>,
    reps: usize,
) -> Result<GeneratorCost> {
    seed_backend(0);
    let device = autodiff();
    let v = NeuralLyapunov::new(&LyapunovConfig::default(), n, &device)?;
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
    let mut draw = |k: usize, scale: f64| -> Vec<f64> {
        (0..k)
            .map(|_| {
                scale * <StandardNormal as Distribution<f64>>::sample(&StandardNormal, &mut rng)
            })
            .collect()
    };
    let e = batch(&draw(rows * n, 1.0), rows, n, &device);
    let f = batch(&draw(rows * n, 1.0), rows, n, &device);
    let sigma: Vec<Tensor<2>> = (0..n)
        .map(|_| batch(&draw(rows * n, 0.3), rows, n, &device))
        .collect();
    let mut noise = NoiseStream::new(2);
    let mut times = Vec::with_capacity(reps);
    for rep in 0..=reps {
        let start = Instant::now();
        let generator = match probes {
            None => v.generator(e.clone(), f.clone(), &sigma)?,
            Some(k) => v.generator_estimated(e.clone(), f.clone(), &sigma, k, &mut noise)?,
        };
        let loss = (generator.lv() + generator.value.mul_scalar(0.1))
            .sub_scalar(0.01)
            .clamp_min(0.0)
            .square()
            .mean();
        let _ = loss.backward();
        if rep > 0 {
            times.push(start.elapsed().as_secs_f64() * 1e3);
        }
    }
    times.sort_by(f64::total_cmp);
    Ok(GeneratorCost {
        state_dim: n,
        trace: probes.map_or_else(|| "exact".into(), |k| format!("hutchinson-{k}")),
        batch: rows,
        milliseconds: times[times.len() / 2],
    })
}

/// The generator benchmark at every dimension of `dims`, exact trace then Hutchinson's with
/// `probes`, `reps` timed repetitions each.
pub fn costs(
    dims: &[usize],
    rows: usize,
    probes: usize,
    reps: usize,
) -> Result<Vec<GeneratorCost>> {
    if dims.is_empty() || dims.contains(&0) || probes == 0 || reps == 0 {
        return Err(crate::Error::Config(
            "--dims must be >= 1 each, --probes and --reps >= 1".into(),
        ));
    }
    let mut out = Vec::new();
    for &n in dims {
        for trace in [None, Some(probes)] {
            out.push(generator_cost(n, rows, trace, reps)?);
        }
    }
    Ok(out)
}

/// `costs`'s rows as a Markdown table, with the log-log growth against the same trace at the
/// previous dimension.
pub fn table(rows: &[GeneratorCost]) -> String {
    let mut out = String::from(
        "| n | trace | batch | ms per loss step | growth vs previous n |\n| --- | --- | --- | --- | --- |\n",
    );
    for (k, row) in rows.iter().enumerate() {
        let growth = (k >= 2).then(|| {
            let prev = &rows[k - 2];
            (row.milliseconds / prev.milliseconds).ln()
                / (row.state_dim as f64 / prev.state_dim as f64).ln()
        });
        out += &format!(
            "| {} | {} | {} | {:.2} | {} |\n",
            row.state_dim,
            row.trace,
            row.batch,
            row.milliseconds,
            growth.map_or_else(|| "—".into(), |g| format!("n^{g:.2}"))
        );
    }
    out
}
