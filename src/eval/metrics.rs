//! Performance indices of one trajectory (DESIGN §6), all on the true error:
//! IAE = ∫|e|_1 dt, ISE = ∫|e|_2^2 dt (trapezoidal rule over the control instants), control
//! energy ∫|u|_2^2 dt (exact for the piecewise-constant action), peak |u|_inf, settling time
//! (the first time after which |e|_2 stays below a threshold) and steady error (mean |e|_2 over
//! the final part of the episode).
//!
//! A diverged episode is charged for the whole horizon T: its last error (that of the last state
//! within the divergence bound, which the plants report at the diverging step) and its last
//! action are held from the divergence time t_div to T, so IAE gains |e_last|_1 (T - t_div),
//! ISE |e_last|_2^2 (T - t_div) and energy |u_last|_2^2 (T - t_div); the steady error is the
//! mean over the final window of that held sequence, and a diverged episode never settles.
//! Integrated over its shortened trajectory alone, an early divergence would score better than
//! staying bounded at the error it diverged from. Peak |u| and the return are those of the
//! steps taken.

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
    /// Whether the plant's disturbance acts at t_0..t_N (the arm's window).
    #[serde(default)]
    pub disturbed: Vec<bool>,
    /// Applied actions over [t_k, t_k+1), k < N.
    pub actions: Vec<Vec<f64>>,
    /// Rewards of the N transitions.
    pub rewards: Vec<f64>,
    /// Whether the episode ended by divergence.
    pub diverged: bool,
    /// Control periods of a full episode (the plant's `max_steps`): a diverged episode is
    /// charged for those it did not run.
    pub max_steps: usize,
    /// The contacts of a plant that reports them (arm5dof's `contacts = "report"`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contacts: Option<EpisodeContacts>,
    /// A randomized plant's true parameters in the episode (its reset info's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub parameters: Option<std::collections::BTreeMap<String, Vec<f64>>>,
}

/// An episode's contacts: its smallest clearance and the time it spent in contact.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EpisodeContacts {
    /// The smallest clearance over the episode, m (negative: a penetration that deep).
    pub min_clearance: f64,
    /// The pair at that clearance.
    pub between: [String; 2],
    /// Time of the episode spent in contact (steps that ended with clearance <= 0 times dt), s.
    pub contact_time: f64,
}

impl EpisodeContacts {
    /// Folds one instant's report into the episode's.
    pub fn record(summary: &mut Option<Self>, report: &crate::plant::ContactReport, dt: f64) {
        let contact_time = report.steps_in_contact as f64 * dt;
        match summary {
            Some(s) => {
                if report.clearance < s.min_clearance {
                    s.min_clearance = report.clearance;
                    s.between = report.between.clone();
                }
                s.contact_time = contact_time;
            }
            None => {
                *summary = Some(Self {
                    min_clearance: report.clearance,
                    between: report.between.clone(),
                    contact_time,
                })
            }
        }
    }
}

impl Trajectory {
    /// The trajectory as CSV: `t`, the tracked states `x1..xk` (the components the reference
    /// gives), the references `r1..rk`, the errors `e1..en`, the actions `u1..um` (empty on the
    /// last row: no action follows the last instant) and `disturbed` (0/1).
    pub fn to_csv(&self) -> String {
        let tracked = self.references.first().map_or(0, Vec::len);
        let errors = self.errors.first().map_or(0, Vec::len);
        let actions = self.actions.first().map_or(0, Vec::len);
        let names = |prefix: &'static str, n: usize| (1..=n).map(move |i| format!("{prefix}{i}"));
        let header: Vec<String> = std::iter::once("t".to_string())
            .chain(names("x", tracked))
            .chain(names("r", tracked))
            .chain(names("e", errors))
            .chain(names("u", actions))
            .chain(std::iter::once("disturbed".to_string()))
            .collect();
        let mut out = header.join(",") + "\n";
        for (k, t) in self.times.iter().enumerate() {
            let mut row = vec![t.to_string()];
            row.extend(self.states[k][..tracked].iter().map(f64::to_string));
            row.extend(self.references[k].iter().map(f64::to_string));
            row.extend(self.errors[k].iter().map(f64::to_string));
            match self.actions.get(k) {
                Some(u) => row.extend(u.iter().map(f64::to_string)),
                None => row.extend((0..actions).map(|_| String::new())),
            }
            row.push(u8::from(self.disturbed.get(k).copied().unwrap_or(false)).to_string());
            out.push_str(&row.join(","));
            out.push('\n');
        }
        out
    }

    /// A trajectory from [`Trajectory::to_csv`]'s text: its states are the tracked ones; `dt`
    /// is the first period; `rewards`, `diverged` and `max_steps` are not in the file.
    pub fn from_csv(text: &str) -> crate::Result<Self> {
        let bad = |what: String| crate::Error::Config(format!("trajectory CSV: {what}"));
        let mut lines = text.lines();
        let header: Vec<&str> = lines
            .next()
            .ok_or_else(|| bad("empty".into()))?
            .split(',')
            .collect();
        let columns = |prefix: char| -> Vec<usize> {
            (0..header.len())
                .filter(|&c| {
                    header[c].starts_with(prefix) && header[c][1..].parse::<usize>().is_ok()
                })
                .collect()
        };
        let (x, r, e, u) = (columns('x'), columns('r'), columns('e'), columns('u'));
        let disturbed = header.iter().position(|h| *h == "disturbed");
        if header.first() != Some(&"t") || x.len() != r.len() {
            return Err(bad(format!("unexpected header {header:?}")));
        }
        let mut trajectory = Self::default();
        for (row, line) in lines.enumerate() {
            let cells: Vec<&str> = line.split(',').collect();
            if cells.len() != header.len() {
                return Err(bad(format!(
                    "row {} has {} cells, not {}",
                    row + 2,
                    cells.len(),
                    header.len()
                )));
            }
            let number = |c: usize| {
                cells[c]
                    .parse::<f64>()
                    .map_err(|_| bad(format!("row {}: '{}' is not a number", row + 2, cells[c])))
            };
            let pick = |cols: &[usize]| {
                cols.iter()
                    .map(|&c| number(c))
                    .collect::<crate::Result<Vec<f64>>>()
            };
            trajectory.times.push(number(0)?);
            trajectory.states.push(pick(&x)?);
            trajectory.references.push(pick(&r)?);
            trajectory.errors.push(pick(&e)?);
            if u.iter().all(|&c| !cells[c].is_empty()) {
                trajectory.actions.push(pick(&u)?);
            }
            trajectory
                .disturbed
                .push(disturbed.is_some_and(|c| cells[c] == "1"));
        }
        trajectory.dt = match trajectory.times.as_slice() {
            [t0, t1, ..] => t1 - t0,
            _ => 0.0,
        };
        trajectory.max_steps = trajectory.actions.len();
        Ok(trajectory)
    }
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
/// IAE, ISE, energy and steady error hold its last error and action to the horizon, and its
/// settling time is `None` (the module docs give the rule).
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
    /// First time after which |e|_2 stays below the threshold; `None` if it never does or the
    /// episode diverged.
    pub settling_time: Option<f64>,
    /// Mean |e|_2 over the final window of the horizon.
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

/// `values` with its last entry repeated `periods` more times.
fn hold_last(mut values: Vec<f64>, periods: usize) -> Vec<f64> {
    if let Some(&last) = values.last() {
        values.resize(values.len() + periods, last);
    }
    values
}

/// `f` of the error at every instant of the horizon: the recorded instants, then `held` more at
/// the last error.
fn per_instant(errors: &[Vec<f64>], held: usize, f: impl Fn(&[f64]) -> f64) -> Vec<f64> {
    hold_last(errors.iter().map(|e| f(e)).collect(), held)
}

impl Metrics {
    /// Computes the indices of `trajectory`.
    pub fn of(trajectory: &Trajectory, settings: &MetricSettings) -> Self {
        let dt = trajectory.dt;
        let errors = &trajectory.errors;
        // The periods a diverged episode did not run, charged at its last error and action.
        let held = if trajectory.diverged {
            trajectory
                .max_steps
                .saturating_sub(trajectory.actions.len())
        } else {
            0
        };
        let l1 = per_instant(errors, held, |e| e.iter().map(|x| x.abs()).sum());
        let iae = trapezoid(dt, l1.into_iter());
        let squares = per_instant(errors, held, |e| e.iter().map(|x| x * x).sum());
        let ise = trapezoid(dt, squares.into_iter());
        let energy = hold_last(
            trajectory
                .actions
                .iter()
                .map(|u| u.iter().map(|x| x * x).sum::<f64>())
                .collect(),
            held,
        )
        .iter()
        .sum::<f64>()
            * dt;
        let peak_u = trajectory
            .actions
            .iter()
            .flatten()
            .fold(0.0f64, |m, u| m.max(u.abs()));
        let norms = per_instant(errors, held, norm2);
        let settling_time = if trajectory.diverged {
            None
        } else {
            match norms
                .iter()
                .rposition(|n| *n >= settings.settling_threshold)
            {
                None => Some(trajectory.times.first().copied().unwrap_or(0.0)),
                Some(last) if last + 1 < norms.len() => Some(trajectory.times[last + 1]),
                Some(_) => None,
            }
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
            disturbed: vec![false; n + 1],
            actions: vec![vec![1.0, -3.0]; n],
            rewards: vec![-0.5; n],
            times,
            diverged: false,
            max_steps: n,
            contacts: None,
            parameters: None,
        }
    }

    /// An episode of `max_steps` periods of `dt` that ran `errors.len() - 1` of them, the
    /// action `[1, -1]` held; diverged when shorter.
    fn episode(dt: f64, max_steps: usize, errors: Vec<Vec<f64>>) -> Trajectory {
        let n = errors.len() - 1;
        Trajectory {
            dt,
            times: (0..=n).map(|k| k as f64 * dt).collect(),
            states: vec![vec![]; n + 1],
            references: vec![vec![]; n + 1],
            disturbed: vec![false; n + 1],
            errors,
            actions: vec![vec![1.0, -1.0]; n],
            rewards: vec![-1.0; n],
            diverged: n < max_steps,
            max_steps,
            contacts: None,
            parameters: None,
        }
    }

    /// The indices as they were computed before diverged episodes were charged for the whole
    /// horizon: integrated over the recorded part only.
    fn recorded_only(trajectory: &Trajectory, settings: &MetricSettings) -> Metrics {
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
        Metrics {
            iae,
            ise,
            energy,
            peak_u,
            settling_time,
            steady_error,
            episode_return: trajectory.rewards.iter().sum(),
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

    #[test]
    fn a_bounded_episode_scores_as_before_bit_for_bit() {
        // Charging diverged episodes for the horizon must leave every other one exactly as it
        // was: the closed-form trajectory, and one whose error wanders and never settles.
        let wandering = {
            let errors = (0..=400)
                .map(|k| {
                    let t = k as f64 * 0.01;
                    vec![(3.0 * t).sin() + 0.1 * t, -0.5 * (7.0 * t).cos()]
                })
                .collect();
            let mut t = episode(0.01, 400, errors);
            t.actions = (0..400)
                .map(|k| vec![(k as f64 * 0.1).sin(), -2.0 + 0.01 * k as f64])
                .collect();
            t
        };
        for trajectory in [decaying(1000, 0.005), wandering] {
            assert!(!trajectory.diverged);
            for (settling_threshold, steady_window) in [(0.1, 0.1), (1e-3, 0.37), (10.0, 1.0)] {
                let settings = MetricSettings {
                    settling_threshold,
                    steady_window,
                };
                assert_eq!(
                    Metrics::of(&trajectory, &settings),
                    recorded_only(&trajectory, &settings)
                );
            }
        }
    }

    #[test]
    fn diverging_early_never_scores_better_than_staying_bounded() {
        // The bounded episode holds |e| at `level` for the whole horizon; the diverging ones start
        // there, grow geometrically to the divergence bound and stop after m periods. Integrated
        // over their recorded part only, the early ones scored better than the bounded one; charged
        // for the horizon at the error they diverged from, none does, in any index.
        let (dt, n, level, bound) = (0.01, 200, 1.0, 3.0);
        let settings = MetricSettings {
            settling_threshold: 0.5,
            steady_window: 0.1,
        };
        let bounded = Metrics::of(&episode(dt, n, vec![vec![level, -level]; n + 1]), &settings);
        assert_eq!(bounded.settling_time, None);
        let mut flattered = 0;
        for m in 1..=n {
            let errors = (0..=m)
                .map(|k| {
                    let e = level * (bound / level).powf(k as f64 / m as f64);
                    vec![e, -e]
                })
                .collect();
            let trajectory = episode(dt, n, errors);
            let charged = Metrics::of(&trajectory, &settings);
            assert!(charged.iae >= bounded.iae, "m = {m}: {charged:?}");
            assert!(charged.ise >= bounded.ise, "m = {m}: {charged:?}");
            assert!(
                charged.steady_error >= bounded.steady_error,
                "m = {m}: {charged:?}"
            );
            assert!(
                charged.energy >= bounded.energy - 1e-12,
                "m = {m}: {charged:?}"
            );
            assert_eq!(charged.settling_time, None);
            if m < n {
                // The held part alone: |e_last|_1 (T - t_div) = 2 bound (n - m) dt.
                let held = 2.0 * bound * (n - m) as f64 * dt;
                assert!(charged.iae >= held, "m = {m}: {charged:?}");
            }
            flattered += usize::from(recorded_only(&trajectory, &settings).iae < bounded.iae);
        }
        assert!(
            flattered > 0,
            "the old rule should have let early divergence win"
        );
    }

    #[test]
    fn a_diverged_episode_never_settles() {
        // Every recorded error is below the threshold, but the episode stopped by divergence.
        let m = Metrics::of(
            &episode(0.1, 10, vec![vec![0.01]; 4]),
            &MetricSettings {
                settling_threshold: 1.0,
                steady_window: 0.5,
            },
        );
        assert_eq!(m.settling_time, None);
        // Held to the horizon: 10 periods of |e| = 0.01, the action [1, -1] over all of them.
        assert!(
            (m.iae - 0.01).abs() < 1e-12 && (m.energy - 2.0).abs() < 1e-12,
            "{m:?}"
        );
        assert!((m.steady_error - 0.01).abs() < 1e-15);
    }

    #[test]
    fn a_trajectory_survives_its_csv_bit_for_bit() {
        let trajectory = Trajectory {
            dt: 0.1,
            times: vec![0.0, 0.1, 0.2],
            states: vec![
                vec![1.0, 2.0, 9.0],
                vec![0.5, 1.0 / 3.0, 9.0],
                vec![0.25, 0.1, 9.0],
            ],
            references: vec![vec![0.0, 1.0]; 3],
            errors: vec![vec![-1.0, -1.0], vec![-0.5, 2.0 / 3.0], vec![-0.25, 0.9]],
            disturbed: vec![false, true, false],
            actions: vec![vec![std::f64::consts::PI], vec![-1e-300]],
            rewards: vec![],
            diverged: false,
            max_steps: 2,
            contacts: None,
            parameters: None,
        };
        let text = trajectory.to_csv();
        assert!(
            text.starts_with("t,x1,x2,r1,r2,e1,e2,u1,disturbed\n"),
            "{text}"
        );
        let back = Trajectory::from_csv(&text).unwrap();
        // The untracked third state is not written.
        let tracked: Vec<Vec<f64>> = trajectory.states.iter().map(|x| x[..2].to_vec()).collect();
        assert_eq!(back.states, tracked);
        assert_eq!(
            (
                &back.times,
                &back.references,
                &back.errors,
                &back.actions,
                &back.disturbed
            ),
            (
                &trajectory.times,
                &trajectory.references,
                &trajectory.errors,
                &trajectory.actions,
                &trajectory.disturbed
            )
        );
        assert_eq!(back.dt, 0.1);
        assert!(Trajectory::from_csv("t,x1\n0,1\n").is_err(), "x without r");
        assert!(Trajectory::from_csv("t,x1,r1\n0,1\n").is_err(), "short row");
        assert!(
            Trajectory::from_csv("t,x1,r1\n0,a,1\n").is_err(),
            "not a number"
        );
    }
}
