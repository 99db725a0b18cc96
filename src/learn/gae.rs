//! Generalized advantage estimation (Schulman et al. 2016), with Gymnasium's split of episode
//! ends: a terminated step does not bootstrap, a truncated one bootstraps from the value of the
//! observation it ended in.

/// One step of a rollout, for GAE.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaeStep {
    /// Reward of the step.
    pub reward: f64,
    /// V(s) of the observation the step was taken from.
    pub value: f64,
    /// V of the observation the step ended in (for a truncated step: of its final observation).
    pub next_value: f64,
    /// The episode terminated here: no bootstrap.
    pub terminated: bool,
    /// The episode ended here (terminated or truncated): advantages do not flow back across.
    pub episode_end: bool,
}

/// Advantages and returns (advantage + value) of a rollout, in order.
pub fn gae(steps: &[GaeStep], gamma: f64, lambda: f64) -> (Vec<f64>, Vec<f64>) {
    let mut advantages = vec![0.0; steps.len()];
    let mut running = 0.0;
    for (k, step) in steps.iter().enumerate().rev() {
        let bootstrap = if step.terminated {
            0.0
        } else {
            gamma * step.next_value
        };
        let delta = step.reward + bootstrap - step.value;
        let carry = if step.episode_end {
            0.0
        } else {
            gamma * lambda * running
        };
        running = delta + carry;
        advantages[k] = running;
    }
    let returns = advantages
        .iter()
        .zip(steps)
        .map(|(a, s)| a + s.value)
        .collect();
    (advantages, returns)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn step(reward: f64, value: f64, next_value: f64, terminated: bool, end: bool) -> GaeStep {
        GaeStep {
            reward,
            value,
            next_value,
            terminated,
            episode_end: end,
        }
    }

    #[test]
    fn lambda_one_gives_discounted_returns_and_zero_gives_td_errors() {
        let steps = [
            step(1.0, 0.5, 0.4, false, false),
            step(2.0, 0.4, 9.0, true, true),
        ];
        let (adv, ret) = gae(&steps, 0.9, 1.0);
        // Monte Carlo: G_1 = 2 (terminated, no bootstrap), G_0 = 1 + 0.9 * 2.
        assert!((ret[1] - 2.0).abs() < 1e-12 && (ret[0] - 2.8).abs() < 1e-12);
        let (td, _) = gae(&steps, 0.9, 0.0);
        assert!((td[0] - (1.0 + 0.9 * 0.4 - 0.5)).abs() < 1e-12);
        assert!((adv[1] - td[1]).abs() < 1e-12);
    }

    #[test]
    fn truncation_bootstraps_and_episodes_do_not_leak() {
        let steps = [
            step(1.0, 0.0, 5.0, false, true),
            step(1.0, 0.0, 0.0, false, false),
        ];
        let (adv, _) = gae(&steps, 0.5, 0.95);
        // Truncated: bootstrap from its final observation's value, nothing from the next episode.
        assert!((adv[0] - (1.0 + 0.5 * 5.0)).abs() < 1e-12);
    }
}
