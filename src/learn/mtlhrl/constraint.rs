//! The Lyapunov constraint's pieces and the trust region: the model's terms at replayed
//! points, the generator, the dual step on lambda, and the KL line search on actor steps.

use burn::module::Module;
use burn::tensor::{Device, Tensor};

use crate::error::Result;
use crate::learn::lyapunov::{Generator, NeuralLyapunov};
use crate::learn::noise::NoiseStream;
use crate::learn::policy::GaussianPolicy;
use crate::learn::target::interpolate;
use crate::learn::{autodiff, batch, scalar};

use super::MtlhrlConfig;

/// The model's f, B^T and sigma at a batch of points, row-major.
pub(super) struct ModelTerms {
    pub(super) rows: usize,
    pub(super) state_dim: usize,
    pub(super) action_dim: usize,
    pub(super) drift: Vec<f64>,
    /// `rows x m x n`.
    pub(super) input_t: Vec<f64>,
    /// One `rows x n` array per noise dimension.
    pub(super) sigma: Vec<Vec<f64>>,
}

impl ModelTerms {
    pub(super) fn drift(&self, device: &Device) -> Tensor<2> {
        batch(&self.drift, self.rows, self.state_dim, device)
    }

    pub(super) fn sigma(&self, device: &Device) -> Vec<Tensor<2>> {
        self.sigma
            .iter()
            .map(|c| batch(c, self.rows, self.state_dim, device))
            .collect()
    }

    /// `B^T w` per row for vectors `w` (`rows x n`, row-major): `rows x m`.
    pub(super) fn along_input(&self, w: &[f64]) -> Vec<f64> {
        let (m, n) = (self.action_dim, self.state_dim);
        self.input_t
            .chunks(m * n)
            .zip(w.chunks(n))
            .flat_map(|(b_t, w)| {
                b_t.chunks(n)
                    .map(move |column| column.iter().zip(w).map(|(b, w)| b * w).sum::<f64>())
            })
            .collect()
    }

    /// `f + B du` per row for actions shifted by `du` (`rows x m`, row-major).
    pub(super) fn drift_shifted(&self, du: &[f64]) -> Vec<f64> {
        let (m, n) = (self.action_dim, self.state_dim);
        let mut f = self.drift.clone();
        for k in 0..self.rows {
            let b_t = &self.input_t[k * m * n..(k + 1) * m * n];
            for j in 0..m {
                for i in 0..n {
                    f[k * n + i] += b_t[j * n + i] * du[k * m + j];
                }
            }
        }
        f
    }
}

/// The trust region's backtracking line search on an actor step from `before` to `stepped`:
/// `stepped` when its mean KL to `before` over the inputs `x` is within `limit` (or there is no
/// limit), else the first of `before + f_j (stepped - before)`, j = 1..=`steps`, within it, else
/// `before` itself; with the kept actor's mean KL, which is never above the limit. The fractions
/// shrink by at least half each time, and to `0.9 sqrt(limit / KL)` of the last when that is
/// smaller: the KL grows about quadratically with a small step, so one shrink usually lands
/// inside the limit (a forward pass of the actor per try is the search's cost). `reference` is
/// `before`'s `(mean, log_std)` at `x`, which the step's own loss has computed already.
pub(super) fn line_search(
    stepped: GaussianPolicy,
    before: &GaussianPolicy,
    reference: (Tensor<2>, Tensor<2>),
    x: &Tensor<2>,
    limit: Option<f64>,
    steps: usize,
) -> Result<(GaussianPolicy, f64)> {
    let kl = |actor: &GaussianPolicy| -> Result<f64> {
        scalar(actor.valid().kl_to(reference.clone(), x.clone()).mean())
    };
    let mut divergence = kl(&stepped)?;
    let Some(limit) = limit else {
        return Ok((stepped, divergence));
    };
    if divergence <= limit {
        return Ok((stepped, divergence));
    }
    let device = autodiff();
    let mut fraction = 1.0;
    for _ in 0..steps {
        // NaN compares false: a KL that is not a number halves the step.
        let quadratic = 0.9 * (limit / divergence).sqrt();
        fraction *= if quadratic < 0.5 { quadratic } else { 0.5 };
        let actor = interpolate(stepped.clone(), before, fraction, &device);
        divergence = kl(&actor)?;
        if divergence <= limit {
            return Ok((actor, divergence));
        }
    }
    // No point of the search is within the limit (or its KL is not a number): no step.
    Ok((interpolate(stepped, before, 0.0, &device), 0.0))
}

/// One projected dual step on lambda from a batch's slacks `s = LV + decay_rate V - bound` at
/// the policy's actions and V at the same rows. With `signed_dual_step` the step follows the
/// mean of `s / (|LV| + decay_rate |V| + bound)`: each term in [-1, 1] (0 where LV, V and bound
/// all vanish or s is not a number, the sign of s where LV overflowed), so a violation in V's
/// units of thousands moves lambda no further than one in units, and lambda falls where the
/// constraint holds. Without, it follows the mean hinge `max(0, s)`, which never lowers lambda.
/// Then lambda is projected onto [0, max_multiplier] and, with `halve_multiplier_on_violation`,
/// halved when more than 10 % of the rows violate.
pub(super) fn dual_step(
    config: &MtlhrlConfig,
    multiplier: f64,
    step_size: f64,
    slack: &[f64],
    value: &[f64],
) -> f64 {
    let rows = slack.len() as f64;
    let direction = if config.signed_dual_step {
        slack
            .iter()
            .zip(value)
            .map(|(s, v)| {
                let lv = s + config.bound - config.decay_rate * v;
                let scale = lv.abs() + config.decay_rate * v.abs() + config.bound;
                if scale.is_infinite() {
                    s.signum()
                } else if scale > 0.0 {
                    s / scale
                } else {
                    0.0
                }
            })
            .sum::<f64>()
            / rows
    } else {
        slack.iter().map(|s| s.max(0.0)).sum::<f64>() / rows
    };
    let mut multiplier = (multiplier + step_size * direction).clamp(0.0, config.max_multiplier);
    let violating = slack.iter().filter(|s| **s > 0.0).count() as f64 / rows;
    if config.halve_multiplier_on_violation && violating > 0.1 {
        multiplier *= 0.5;
    }
    multiplier
}

/// The generator of `v` at a batch: the exact trace, or Hutchinson's estimate with `probes`.
pub(super) fn lyapunov_generator(
    v: &NeuralLyapunov,
    (e, f, sigma): (Tensor<2>, Tensor<2>, &[Tensor<2>]),
    probes: Option<usize>,
    noise: &mut NoiseStream,
) -> Result<Generator> {
    match probes {
        None => v.generator(e, f, sigma),
        Some(probes) => v.generator_estimated(e, f, sigma, probes, noise),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_model_terms_are_b_transpose_w_and_f_plus_b_du_row_by_row() {
        // Two rows, 3 states, 2 inputs; each row's B^T row-major. Every product and sum below
        // is exact in f64, so the results are compared exactly.
        let terms = ModelTerms {
            rows: 2,
            state_dim: 3,
            action_dim: 2,
            drift: vec![1.0, 2.0, 3.0, -1.0, 0.5, 4.0],
            input_t: vec![
                1.0, 0.0, 2.0, 0.0, 3.0, -1.0, // row 0: B^T = [[1, 0, 2], [0, 3, -1]]
                0.5, 1.0, 0.0, 2.0, 0.0, 1.0, // row 1: B^T = [[0.5, 1, 0], [2, 0, 1]]
            ],
            sigma: Vec::new(),
        };
        // B^T w: row 0 [1 + 0 + 6, 0 + 6 - 3], row 1 [-1 + 1 + 0, -4 + 0 + 0.5].
        let w = [1.0, 2.0, 3.0, -2.0, 1.0, 0.5];
        assert_eq!(terms.along_input(&w), vec![7.0, 3.0, 0.0, -3.5]);
        // f + B du: row 0 [1 + 1 - 0, 2 + 0 - 3, 3 + 2 + 1], row 1 [-1 + 1 + 1, 0.5 + 2 + 0, 4 + 0 + 0.5].
        let du = [1.0, -1.0, 2.0, 0.5];
        assert_eq!(
            terms.drift_shifted(&du),
            vec![2.0, -1.0, 6.0, 1.0, 2.5, 4.5]
        );
    }
}
