//! The analytic prediction of the reference controller's statistics.
//!
//! Under feedback linearization + LQR the closed loop is linear, `de = (A - BK) e dt + sigma dW`,
//! wherever the action is not clipped. The simulation holds u over `dt` and integrates by
//! Euler–Maruyama with `m` substeps `h`, so the error at control instants follows exactly (for
//! the linearized drift) the Gauss–Markov recursion
//!
//! ```text
//! e_{k+1} = F e_k + w_k,  F = M^m - (sum_{j<m} M^j) h B K,  M = I + h A,
//! Cov(w_k) = Q_d = sum_{j<m} M^j (h sigma sigma^T) M^jT,
//! ```
//! whose stationary covariance solves `X = F X F^T + Q_d` (it tends to the continuous
//! Ornstein–Uhlenbeck covariance, `A_cl X + X A_cl^T + sigma sigma^T = 0`, as dt -> 0).
//! With the mean taken as the noise-free trajectory and `Cov(e_k)` from the recursion started
//! at 0, each `e_i(t_k)` is Gaussian, so `E|e_i| = s sqrt(2/pi) exp(-m^2/2s^2) + m erf(m/(s sqrt 2))`
//! and `E e_i^2 = m^2 + s^2` give the expected IAE and ISE by the same trapezoidal rule as the
//! indices themselves.

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use crate::control::feedback_lqr::{FeedbackLinearizingLqr, FeedbackLqrConfig};
use crate::error::Result;
use crate::eval::metrics::Trajectory;
use crate::eval::protocol::rollout;
use crate::linalg::{solve_continuous_lyapunov, solve_discrete_lyapunov};
use crate::plant::hyperchaos::{Hyperchaos8d, Hyperchaos8dConfig, Hyperchaos8dModel};
use crate::plant::{Plant, ResetOptions};

/// The sampled-data linear closed loop at control instants.
#[derive(Clone, Debug)]
pub struct SampledLoop {
    /// Transition matrix F.
    pub transition: DMatrix<f64>,
    /// Noise covariance Q_d per control period.
    pub noise_covariance: DMatrix<f64>,
}

impl SampledLoop {
    /// The recursion for drift matrix `a`, input matrix `b`, gain `gain`, diffusion `sigma`,
    /// control period `dt` and `substeps` Euler–Maruyama substeps.
    pub fn new(
        a: &DMatrix<f64>,
        b: &DMatrix<f64>,
        gain: &DMatrix<f64>,
        sigma: &DMatrix<f64>,
        dt: f64,
        substeps: usize,
    ) -> Self {
        let n = a.nrows();
        let h = dt / substeps as f64;
        let m = DMatrix::identity(n, n) + a * h;
        let noise_step = sigma * sigma.transpose() * h;
        let mut power = DMatrix::identity(n, n);
        let mut power_sum = DMatrix::zeros(n, n);
        let mut noise_covariance = DMatrix::zeros(n, n);
        for _ in 0..substeps {
            power_sum += &power;
            noise_covariance += &power * &noise_step * power.transpose();
            power = &m * &power;
        }
        let transition = power - power_sum * h * b * gain;
        Self {
            transition,
            noise_covariance,
        }
    }
}

/// Predicted statistics of the reference controller.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OuPrediction {
    /// Expected IAE over the episode.
    pub iae: f64,
    /// Expected ISE over the episode.
    pub ise: f64,
    /// Stationary standard deviation of each error component at control instants (the
    /// sampled-data recursion: what the simulation should show).
    pub stationary_std: Vec<f64>,
    /// Stationary standard deviation of the continuous-time OU process (the dt -> 0 limit).
    pub continuous_stationary_std: Vec<f64>,
}

/// E|X| for X ~ N(mean, std^2).
fn mean_abs_gaussian(mean: f64, std: f64) -> f64 {
    if std <= 0.0 {
        return mean.abs();
    }
    let z = mean / (std * std::f64::consts::SQRT_2);
    std * (2.0 / std::f64::consts::PI).sqrt() * (-z * z).exp() + mean * libm::erf(z)
}

/// Predicts the expected IAE and ISE, and the stationary spread, given the noise-free
/// trajectory of the same controller (the mean path) and the sampled loop.
pub fn predict(
    mean_path: &Trajectory,
    sampled: &SampledLoop,
    closed_loop: &DMatrix<f64>,
    sigma: &DMatrix<f64>,
) -> Result<OuPrediction> {
    let n = closed_loop.nrows();
    let f = &sampled.transition;
    let mut covariance = DMatrix::<f64>::zeros(n, n);
    let (mut iae, mut ise) = (0.0, 0.0);
    let last = mean_path.errors.len().saturating_sub(1);
    for (k, mean) in mean_path.errors.iter().enumerate() {
        let weight = if k == 0 || k == last { 0.5 } else { 1.0 } * mean_path.dt;
        for (i, m) in mean.iter().enumerate() {
            let var = covariance[(i, i)].max(0.0);
            iae += weight * mean_abs_gaussian(*m, var.sqrt());
            ise += weight * (m * m + var);
        }
        covariance = f * &covariance * f.transpose() + &sampled.noise_covariance;
    }
    let stationary = solve_discrete_lyapunov(f, &sampled.noise_covariance)?;
    let continuous = solve_continuous_lyapunov(closed_loop, &(sigma * sigma.transpose()))?;
    let stds = |x: &DMatrix<f64>| x.diagonal().iter().map(|v| v.max(0.0).sqrt()).collect();
    Ok(OuPrediction {
        iae,
        ise,
        stationary_std: stds(&stationary),
        continuous_stationary_std: stds(&continuous),
    })
}

/// The prediction for the `reference` controller on `hyperchaos8d` with this plant config: the
/// mean path is the same controller on the noise-free plant.
pub fn predict_hyperchaos_reference(
    config: &Hyperchaos8dConfig,
    reference: &FeedbackLqrConfig,
) -> Result<OuPrediction> {
    let noise_free = Hyperchaos8dConfig {
        process_noise_variance: 0.0,
        ..config.clone()
    };
    let mut plant = Hyperchaos8d::new(noise_free)?;
    let model: std::sync::Arc<dyn crate::model::Dynamics> =
        std::sync::Arc::new(Hyperchaos8dModel::new(config));
    let mut controller = FeedbackLinearizingLqr::new(
        model.clone(),
        &plant.spec().action_space,
        config.dt,
        reference,
    )?;
    let mean_path = rollout(&mut plant, &mut controller, 0, &ResetOptions::default())?;
    let n = model.state_dim();
    let sigma = model.diffusion(0.0, &vec![0.0; n], &vec![0.0; model.action_dim()])?;
    let (a, b) = controller.linearization();
    let design = controller.design();
    let sampled = SampledLoop::new(a, b, &design.gain, &sigma, config.dt, config.substeps);
    predict(&mean_path, &sampled, &design.closed_loop, &sigma)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_abs_of_a_gaussian() {
        // E|N(0, s^2)| = s sqrt(2/pi); far from 0 the mean dominates.
        assert!(
            (mean_abs_gaussian(0.0, 2.0) - 2.0 * (2.0 / std::f64::consts::PI).sqrt()).abs() < 1e-15
        );
        assert!((mean_abs_gaussian(-10.0, 1.0) - 10.0).abs() < 1e-12);
    }

    #[test]
    fn sampled_loop_tends_to_the_continuous_covariance() {
        // Scalar OU de = -l e dt + s dW: continuous variance s^2 / 2l; the sampled one differs by O(l dt).
        let (l, s) = (10.0, 0.5);
        let a = DMatrix::from_element(1, 1, 0.0);
        let b = DMatrix::from_element(1, 1, 1.0);
        let k = DMatrix::from_element(1, 1, l);
        let sigma = DMatrix::from_element(1, 1, s);
        let var = |dt: f64| {
            let sampled = SampledLoop::new(&a, &b, &k, &sigma, dt, 10);
            solve_discrete_lyapunov(&sampled.transition, &sampled.noise_covariance).unwrap()[(0, 0)]
        };
        let exact = s * s / (2.0 * l);
        let (coarse, fine) = ((var(0.01) - exact).abs(), (var(0.001) - exact).abs());
        assert!(
            coarse < 0.1 * exact && 5.0 * fine < coarse,
            "coarse {coarse}, fine {fine}"
        );
    }
}
