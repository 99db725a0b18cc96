//! Running observation normalization: (x - mean) / sqrt(var + eps), clipped, with mean and
//! variance updated by batches (Chan et al.'s parallel merge, as Stable-Baselines3's
//! `RunningMeanStd`).

use serde::{Deserialize, Serialize};

/// Running per-component mean and variance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunningNorm {
    mean: Vec<f64>,
    var: Vec<f64>,
    count: f64,
    /// Normalized values are clipped to `[-clip, clip]`.
    pub clip: f64,
}

impl RunningNorm {
    /// Statistics of `dim` components, starting at mean 0, variance 1.
    pub fn new(dim: usize, clip: f64) -> Self {
        Self {
            mean: vec![0.0; dim],
            var: vec![1.0; dim],
            // SB3's epsilon count: the first batch dominates without dividing by zero.
            count: 1e-4,
            clip,
        }
    }

    /// Merges a batch of `rows` row-major samples into the statistics.
    pub fn update(&mut self, samples: &[f64], rows: usize) {
        let dim = self.mean.len();
        if rows == 0 {
            return;
        }
        let n = rows as f64;
        for j in 0..dim {
            let column = (0..rows).map(|r| samples[r * dim + j]);
            let batch_mean = column.clone().sum::<f64>() / n;
            let batch_var = column.map(|x| (x - batch_mean).powi(2)).sum::<f64>() / n;
            let delta = batch_mean - self.mean[j];
            let total = self.count + n;
            self.mean[j] += delta * n / total;
            let m2 =
                self.var[j] * self.count + batch_var * n + delta * delta * self.count * n / total;
            self.var[j] = m2 / total;
        }
        self.count += n;
    }

    /// Normalizes one observation (components past the normalizer's dimension kept as they are).
    pub fn normalize(&self, x: &[f64]) -> Vec<f64> {
        // max(1): chunks of 0 would panic on an empty observation.
        self.normalize_leading(x.to_vec(), x.len().max(1))
    }

    /// Normalizes the leading components of every `width`-wide row of `rows` (row-major) in
    /// place, leaving the rest of each row as it is, with each standard deviation taken once
    /// per batch, not once per row.
    pub fn normalize_leading(&self, mut rows: Vec<f64>, width: usize) -> Vec<f64> {
        let scale: Vec<f64> = self.var.iter().map(|v| (v + 1e-8).sqrt()).collect();
        for row in rows.chunks_mut(width) {
            for ((x, m), s) in row.iter_mut().zip(&self.mean).zip(&scale) {
                *x = ((*x - m) / s).clamp(-self.clip, self.clip);
            }
        }
        rows
    }

    /// The running mean.
    pub fn mean(&self) -> &[f64] {
        &self.mean
    }

    /// The running (population) variance.
    pub fn var(&self) -> &[f64] {
        &self.var
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn batched_updates_equal_the_statistics_of_all_samples() {
        let samples: Vec<f64> = (0..60)
            .map(|k| ((k * 37) % 11) as f64 - 3.0 + 0.1 * k as f64)
            .collect();
        let mut norm = RunningNorm::new(2, 10.0);
        for chunk in samples.chunks(14) {
            norm.update(chunk, chunk.len() / 2);
        }
        for j in 0..2 {
            let column: Vec<f64> = samples.iter().skip(j).step_by(2).copied().collect();
            let mean = column.iter().sum::<f64>() / 30.0;
            let var = column.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / 30.0;
            // The 1e-4 prior count shifts the statistics by about 1e-4 / 30 relative.
            assert!((norm.mean()[j] - mean).abs() < 1e-4 * (1.0 + mean.abs()));
            assert!((norm.var()[j] - var).abs() < 1e-4 * (1.0 + var));
        }
        let z = norm.normalize(&[norm.mean()[0], 1e9]);
        assert!(z[0].abs() < 1e-9 && z[1] == 10.0);
    }

    #[test]
    fn a_batch_is_normalized_row_by_row_with_the_tail_kept() {
        let mut norm = RunningNorm::new(2, 3.0);
        norm.update(&[1.0, -2.0, 4.0, 6.0, -0.5, 2.5], 3);
        let expected = |x: f64, j: usize| {
            ((x - norm.mean()[j]) / (norm.var()[j] + 1e-8).sqrt()).clamp(-3.0, 3.0)
        };
        // Rows of width 3: two normalized components, then one kept (a subgoal, a time).
        let rows = vec![0.3, 1e6, 7.0, -4.0, 2.0, -1.5];
        let batch = norm.normalize_leading(rows.clone(), 3);
        for (row, out) in rows.chunks(3).zip(batch.chunks(3)) {
            assert_eq!(out[..2], [expected(row[0], 0), expected(row[1], 1)]);
            assert_eq!(out[2], row[2]);
            // The greedy policy's one row at a time is the same, bit for bit.
            assert_eq!(out, norm.normalize(row).as_slice());
        }
        assert_eq!(batch[1], 3.0, "clipped");
        assert!(norm.normalize(&[]).is_empty());
    }
}
