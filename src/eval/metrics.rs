//! Performance indices of one trajectory (DESIGN §6), all on the true error:
//! IAE = ∫|e|_1 dt, ISE = ∫|e|_2^2 dt (trapezoidal rule over the control instants), control
//! energy ∫|u|_2^2 dt (exact for the piecewise-constant action), peak |u|_inf, settling time
//! (the first time after which |e|_2 stays below a threshold) and steady error (mean |e|_2 over
//! the final part of the episode).

use serde::{Deserialize, Serialize};

/// A recorded episode: `errors`, `states`, `references` at times `t_0..t_N`, `actions`
/// (applied, noise-free) over the N periods between them.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    /// Control period in seconds.
    pub dt: f64,
    /// Times t_0..t_N.
    pub times: Vec<f64>,
    /// True states at t_0..t_N.
    pub states: Vec<Vec<f64>>,
    /// References at t_0..t_N.
    pub references: Vec<Vec<f64>>,
    /// True errors at t_0..t_N.
    pub errors: Vec<Vec<f64>>,
    /// Applied actions over [t_k, t_k+1), k < N.
    pub actions: Vec<Vec<f64>>,
    /// Rewards of the N transitions.
    pub rewards: Vec<f64>,
    /// Whether the episode ended by divergence.
    pub diverged: bool,
}

/// Parameters of the indices (`[eval]` without the seed count).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MetricSettings {
    /// |e|_2 threshold of the settling time.
    pub settling_threshold: f64,
    /// Final fraction of the episode over which the steady error is averaged.
    pub steady_window: f64,
}

/// The indices of one trajectory (or their mean or spread over seeds). A diverged trajectory's
/// indices cover the part before divergence.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// ∫|e|_1 dt.
    pub iae: f64,
    /// ∫|e|_2^2 dt.
    pub ise: f64,
    /// ∫|u|_2^2 dt.
    pub energy: f64,
    /// max_k |u_k|_inf.
    pub peak_u: f64,
    /// First time after which |e|_2 stays below the threshold; `None` if it never does.
    pub settling_time: Option<f64>,
    /// Mean |e|_2 over the final window.
    pub steady_error: f64,
    /// Sum of rewards.
    #[serde(rename = "return")]
    pub episode_return: f64,
}

fn trapezoid(dt: f64, values: impl ExactSizeIterator<Item = f64>) -> f64 {
    let n = values.len();
    values
        .enumerate()
        .map(|(k, v)| if k == 0 || k + 1 == n { 0.5 * v } else { v })
        .sum::<f64>()
        * dt
}

fn norm2(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

impl Metrics {
    /// Computes the indices of `trajectory`.
    pub fn of(trajectory: &Trajectory, settings: &MetricSettings) -> Self {
        let dt = trajectory.dt;
        let errors = &trajectory.errors;
        let iae = trapezoid(dt, errors.iter().map(|e| e.iter().map(|x| x.abs()).sum()));
        let ise = trapezoid(dt, errors.iter().map(|e| e.iter().map(|x| x * x).sum()));
        let energy = trajectory
            .actions
            .iter()
            .map(|u| u.iter().map(|x| x * x).sum::<f64>())
            .sum::<f64>()
            * dt;
        let peak_u = trajectory
            .actions
            .iter()
            .flatten()
            .fold(0.0f64, |m, u| m.max(u.abs()));
        let norms: Vec<f64> = errors.iter().map(|e| norm2(e)).collect();
        let settling_time = match norms
            .iter()
            .rposition(|n| *n >= settings.settling_threshold)
        {
            None => Some(trajectory.times.first().copied().unwrap_or(0.0)),
            Some(last) if last + 1 < norms.len() && !trajectory.diverged => {
                Some(trajectory.times[last + 1])
            }
            Some(_) => None,
        };
        let window = ((norms.len() as f64 * settings.steady_window).ceil() as usize)
            .clamp(1, norms.len().max(1));
        let tail = &norms[norms.len().saturating_sub(window)..];
        let steady_error = if tail.is_empty() {
            0.0
        } else {
            tail.iter().sum::<f64>() / tail.len() as f64
        };
        Self {
            iae,
            ise,
            energy,
            peak_u,
            settling_time,
            steady_error,
            episode_return: trajectory.rewards.iter().sum(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn decaying(n: usize, dt: f64) -> Trajectory {
        // e(t) = [e^-t, -2 e^-t], u = [1, -3] held: IAE = 3(1 - e^-T), ISE = 5(1 - e^-2T)/2.
        let times: Vec<f64> = (0..=n).map(|k| k as f64 * dt).collect();
        Trajectory {
            dt,
            errors: times
                .iter()
                .map(|t| vec![(-t).exp(), -2.0 * (-t).exp()])
                .collect(),
            states: vec![vec![]; n + 1],
            references: vec![vec![]; n + 1],
            actions: vec![vec![1.0, -3.0]; n],
            rewards: vec![-0.5; n],
            times,
            diverged: false,
        }
    }

    #[test]
    fn indices_match_closed_forms() {
        let (n, dt) = (1000, 0.005);
        let m = Metrics::of(
            &decaying(n, dt),
            &MetricSettings {
                settling_threshold: 0.1,
                steady_window: 0.1,
            },
        );
        let horizon = n as f64 * dt;
        // Trapezoid error for a smooth integrand over [0, 5] with dt = 0.005: ~dt^2/12 |f'| ≈ 1e-5.
        assert!(
            (m.iae - 3.0 * (1.0 - (-horizon).exp())).abs() < 1e-4,
            "{}",
            m.iae
        );
        assert!(
            (m.ise - 2.5 * (1.0 - (-2.0 * horizon).exp())).abs() < 1e-4,
            "{}",
            m.ise
        );
        assert!((m.energy - 10.0 * horizon).abs() < 1e-9);
        assert_eq!(m.peak_u, 3.0);
        // |e|_2 = sqrt(5) e^-t < 0.1 from t = ln(10 sqrt 5) = 3.1073 on.
        let settle = m.settling_time.unwrap();
        assert!((settle - (10.0 * 5f64.sqrt()).ln()).abs() <= dt, "{settle}");
        assert!((m.episode_return + 0.5 * n as f64).abs() < 1e-9);
    }

    #[test]
    fn an_error_that_never_settles_has_no_settling_time() {
        let m = Metrics::of(
            &decaying(100, 0.01),
            &MetricSettings {
                settling_threshold: 1e-3,
                steady_window: 0.1,
            },
        );
        assert_eq!(m.settling_time, None);
    }
}
