//! Stability evidence (DESIGN §6, `mtlhrl stability`): Monte-Carlo paths of a closed loop, the
//! mean of V(e_t) over them with a 95 % confidence band, against the bound
//! `V(e_0) exp(-decay_rate t) + bound / decay_rate` that `LV + decay_rate V <= bound` implies
//! (Dynkin's formula and Gronwall), and the fraction of visited states where that inequality
//! holds at the controller's actions.
//!
//! Every path counts at every time point of the horizon. A path ends where the plant diverges
//! (at its last recorded state, the last one within the divergence bound) or where V first stops
//! being finite; from there on its V is held at the largest value it reached, which is at least
//! its V where it met the bound. Dropping such paths would leave the mean to the paths that stay
//! small, so the bound could look held while paths blow up. The bound's own V is not used: the
//! divergence bound is a set of states (hyperchaos8d bounds |x_i|, arm5dof only the velocities),
//! V is not one number on it, and a neural V is not known there. The held value stands in for
//! V past the bound, where the plant stops (for a V that grows with |e|, a floor on it there);
//! the share of diverged paths is reported beside the mean.
//!
//! V is a checkpoint's neural Lyapunov function when it has one, otherwise a quadratic
//! `e^T P e` with `A_cl^T P + P A_cl = -I`: by default for the closed loop of the LQR of the
//! plant's linearization (so baselines and reference controllers can be examined with the same
//! yardstick), or for the controller's own linear closed loop (a law's own certificate).

use crate::error::io_at;
use std::path::Path;

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::control::Controller;
use crate::error::{Error, Result};
use crate::eval::protocol::rollout;
use crate::learn::lyapunov::{LinearDesign, LyapunovConstraint, NeuralLyapunov};
use crate::learn::{batch, cpu, values};
use crate::model::Dynamics;
use crate::plant::{Plant, ResetOptions};

/// The function V the evidence is about.
pub enum Certificate {
    /// A trained neural Lyapunov function.
    Neural(NeuralLyapunov),
    /// `e^T P e` of a linear closed loop at the target.
    Quadratic {
        /// The loop and its P.
        design: LinearDesign,
        /// Whether the loop is the controller's own (else the LQR's).
        own_loop: bool,
    },
}

impl Certificate {
    /// The certificate of a controller: a trained policy's own V when it has one, else the
    /// quadratic of `own_loop` (the controller's linear closed loop, when given; it must be
    /// stable) or of the LQR of `model`'s linearization; with the constraint the policy was
    /// trained under (its decay rate and bound), or the defaults.
    pub fn of(
        trained: Option<crate::learn::run::Trained>,
        model: &dyn Dynamics,
        own_loop: Option<DMatrix<f64>>,
    ) -> Result<(Self, LyapunovConstraint)> {
        let defaults = crate::learn::mtlhrl::MtlhrlConfig::default();
        let constraint = trained
            .as_ref()
            .and_then(|t| t.spec.algorithm.constraint())
            .unwrap_or(LyapunovConstraint {
                decay_rate: defaults.decay_rate,
                bound: defaults.bound,
            });
        let certificate = match trained.and_then(|t| t.lyapunov) {
            Some(v) => Self::Neural(v),
            None => {
                let own = crate::learn::lyapunov::PretrainConfig {
                    closed_loop: crate::learn::lyapunov::PretrainLoop::WarmStart,
                    ..defaults.pretrain.clone()
                };
                Self::Quadratic {
                    own_loop: own_loop.is_some(),
                    design: LinearDesign::of(model, &own, own_loop)?,
                }
            }
        };
        Ok((certificate, constraint))
    }

    /// What V is, for reports.
    pub fn kind(&self) -> &'static str {
        match self {
            Self::Neural(_) => "neural (from the checkpoint)",
            Self::Quadratic {
                own_loop: false, ..
            } => "LQR quadratic e^T P e",
            Self::Quadratic { own_loop: true, .. } => {
                "the controller's closed-loop quadratic e^T P e"
            }
        }
    }

    /// V and LV at `rows` points (row-major errors, drifts, and sigma's columns).
    fn generator(
        &self,
        errors: &[f64],
        drifts: &[f64],
        sigma: &[Vec<f64>],
        n: usize,
    ) -> Result<(Vec<f64>, Vec<f64>)> {
        let rows = errors.len() / n;
        match self {
            Self::Neural(v) => {
                let plain = cpu();
                let columns: Vec<_> = sigma.iter().map(|c| batch(c, rows, n, &plain)).collect();
                let g = v.generator(
                    batch(errors, rows, n, &plain),
                    batch(drifts, rows, n, &plain),
                    &columns,
                )?;
                Ok((values(g.value.clone())?, values(g.lv())?))
            }
            Self::Quadratic { design, .. } => {
                let p = &design.lyapunov;
                let mut value = Vec::with_capacity(rows);
                let mut lv = Vec::with_capacity(rows);
                for k in 0..rows {
                    let e = DVector::from_column_slice(&errors[k * n..(k + 1) * n]);
                    let f = DVector::from_column_slice(&drifts[k * n..(k + 1) * n]);
                    let trace: f64 = sigma
                        .iter()
                        .map(|c| {
                            let s = DVector::from_column_slice(&c[k * n..(k + 1) * n]);
                            (s.transpose() * p * &s)[0]
                        })
                        .sum();
                    value.push((e.transpose() * p * &e)[0]);
                    lv.push(2.0 * (e.transpose() * p * f)[0] + trace);
                }
                Ok((value, lv))
            }
        }
    }

    /// V at `rows` points.
    fn value(&self, errors: &[f64], n: usize) -> Result<Vec<f64>> {
        let rows = errors.len() / n;
        match self {
            Self::Neural(v) => values(v.value(batch(errors, rows, n, &cpu()))),
            Self::Quadratic { design, .. } => {
                Ok(errors.chunks(n).map(|e| design.quadratic(e)).collect())
            }
        }
    }
}

/// One row of the stability curve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StabilityPoint {
    /// Time in seconds.
    pub t: f64,
    /// Share of the paths that have diverged by t (they count in the mean with V held).
    pub diverged: f64,
    /// Mean V(e_t) over every path.
    pub mean: f64,
    /// Lower end of the 95 % confidence band of the mean.
    pub low: f64,
    /// Upper end.
    pub high: f64,
    /// V(e_0) exp(-decay_rate t) + bound / decay_rate.
    pub bound: f64,
}

/// The summary of a stability run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StabilitySummary {
    /// Plant id.
    pub plant: String,
    /// The controller examined.
    pub controller: String,
    /// What V is.
    pub lyapunov: String,
    /// Paths simulated (seeds 0..paths-1).
    pub paths: usize,
    /// Paths that diverged (or whose V stopped being finite, which ends a path the same way).
    pub diverged: usize,
    /// `diverged / paths`: each counts to the horizon with V held.
    pub diverged_share: f64,
    /// The constraint's decay rate (alpha).
    pub decay_rate: f64,
    /// The constraint's bound (beta).
    pub bound: f64,
    /// Mean V(e_0).
    pub initial_value: f64,
    /// Fraction of the horizon's time points where the mean is at or below the bound curve.
    pub mean_below_bound: f64,
    /// Fraction of time points where the band's upper end is at or below the bound curve.
    pub band_below_bound: f64,
    /// Fraction of visited states (every `stride`-th step of every path) with
    /// LV + decay_rate V <= bound at the controller's action.
    pub satisfied: f64,
    /// Visited states checked for `satisfied`.
    pub states_checked: usize,
    /// Mean over the checked states of LV at e = 0 with the diffusion found there,
    /// `1/2 tr(sigma^T Hess V(0) sigma)`: near the target LV + decay_rate V stays above this, so
    /// a bound below it cannot hold there.
    pub noise_floor: f64,
    /// Largest mean V over the run.
    pub max_mean: f64,
    /// The shares outside and inside the plant's disturbance window (the arm's 10 <= t < 20 s,
    /// which V's model does not know), when the paths met one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub disturbance: Option<DisturbanceSplit>,
}

/// The summary's shares over one part of the horizon.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PartShares {
    /// Fraction of the part's time points where the mean is at or below the bound curve.
    pub mean_below_bound: f64,
    /// Fraction of the part's checked states with LV + decay_rate V <= bound.
    pub satisfied: f64,
    /// Checked states in the part.
    pub states_checked: usize,
}

/// The summary split at the plant's disturbance window.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DisturbanceSplit {
    /// Time points and states with the disturbance off.
    pub outside: PartShares,
    /// Time points and states with it on.
    pub inside: PartShares,
}

/// Simulates `paths` closed-loop paths of `controller` on `plant` and computes the curve over
/// the plant's horizon and the summary; LV is checked at every `stride`-th visited state. A
/// diverged path counts to the horizon with V held (the module docs give the rule).
pub fn stability(
    plant: &mut dyn Plant,
    controller: &mut dyn Controller,
    certificate: &Certificate,
    (decay_rate, bound): (f64, f64),
    paths: usize,
    stride: usize,
) -> Result<(Vec<StabilityPoint>, StabilitySummary)> {
    if paths < 2 || stride == 0 || !(decay_rate > 0.0 && bound >= 0.0) {
        return Err(Error::Config(
            "stability: need paths >= 2, stride >= 1, decay_rate > 0, bound >= 0".into(),
        ));
    }
    let constraint = (decay_rate, bound);
    let checks = (0..paths as u64)
        .map(|seed| check_path(plant, controller, certificate, constraint, seed, stride))
        .collect::<Result<Vec<PathCheck>>>()?;
    let instants = plant.spec().max_steps + 1;
    let (times, window) = horizon(&checks, instants, plant.spec().dt);
    let per_path: Vec<HeldPath> = checks.iter().map(|c| c.held.clone()).collect();
    let initial_value = per_path.iter().map(|p| p.values[0]).sum::<f64>() / paths as f64;
    let points = curve(&per_path, &times, initial_value, constraint);
    let diverged = per_path
        .iter()
        .filter(|p| p.diverged_from < instants)
        .count();
    let tally = |f: fn(&PathCheck) -> [usize; 2]| {
        checks
            .iter()
            .map(f)
            .fold([0, 0], |t, c| [t[0] + c[0], t[1] + c[1]])
    };
    let (checked, satisfied) = (tally(|c| c.checked), tally(|c| c.satisfied));
    let noise_floor: f64 = checks.iter().map(|c| c.noise_floor).sum();
    let share = |keep: &dyn Fn(usize) -> bool, f: &dyn Fn(&StabilityPoint) -> bool| {
        share_of(&points, keep, f)
    };
    let part = |inside: bool| {
        let k = usize::from(inside);
        PartShares {
            mean_below_bound: share(&|t| window[t] == inside, &|p| p.mean <= p.bound),
            satisfied: satisfied[k] as f64 / checked[k].max(1) as f64,
            states_checked: checked[k],
        }
    };
    let (checked_all, satisfied_all) = (checked[0] + checked[1], satisfied[0] + satisfied[1]);
    let summary = StabilitySummary {
        plant: plant.spec().id.clone(),
        controller: String::new(),
        lyapunov: certificate.kind().into(),
        paths,
        diverged,
        diverged_share: diverged as f64 / paths as f64,
        decay_rate,
        bound,
        initial_value,
        mean_below_bound: share(&|_| true, &|p| p.mean <= p.bound),
        band_below_bound: share(&|_| true, &|p| p.high <= p.bound),
        satisfied: satisfied_all as f64 / checked_all.max(1) as f64,
        states_checked: checked_all,
        noise_floor: noise_floor / checked_all.max(1) as f64,
        max_mean: points
            .iter()
            .map(|p| p.mean)
            .fold(f64::NEG_INFINITY, f64::max),
        disturbance: window.contains(&true).then(|| DisturbanceSplit {
            outside: part(false),
            inside: part(true),
        }),
    };
    Ok((points, summary))
}

/// The share of the time points `keep` selects where `f` holds.
fn share_of(
    points: &[StabilityPoint],
    keep: &dyn Fn(usize) -> bool,
    f: &dyn Fn(&StabilityPoint) -> bool,
) -> f64 {
    let kept: Vec<&StabilityPoint> = (0..points.len())
        .filter(|&k| keep(k))
        .map(|k| &points[k])
        .collect();
    kept.iter().filter(|p| f(p)).count() as f64 / kept.len().max(1) as f64
}

/// What one closed-loop path shows: V along it, and the tallies of its checked states.
struct PathCheck {
    held: HeldPath,
    times: Vec<f64>,
    /// Whether the disturbance acts at each of `times`.
    disturbed: Vec<bool>,
    /// Checked and satisfied states, [outside, inside] the disturbance window.
    checked: [usize; 2],
    satisfied: [usize; 2],
    /// The sum over the checked states of LV at e = 0 with the diffusion found there.
    noise_floor: f64,
}

/// The horizon's time points, t_k = k dt, k = 0..`instants`, as the plants count them, and
/// whether the disturbance acts at each (a function of time, the same on every path): the
/// longest path's, continued (when every path diverged, none spans the horizon).
fn horizon(checks: &[PathCheck], instants: usize, dt: f64) -> (Vec<f64>, Vec<bool>) {
    let longest = checks
        .iter()
        .reduce(|a, b| if b.times.len() > a.times.len() { b } else { a });
    let (mut times, mut window) =
        longest.map_or_else(Default::default, |p| (p.times.clone(), p.disturbed.clone()));
    for k in times.len()..instants {
        times.push(k as f64 * dt);
    }
    window.resize(times.len(), false);
    (times, window)
}

/// Path `seed` of `controller` on `plant`, V along it and LV + decay_rate V <= bound checked at
/// every `stride`-th visited state.
fn check_path(
    plant: &mut dyn Plant,
    controller: &mut dyn Controller,
    certificate: &Certificate,
    (decay_rate, bound): (f64, f64),
    seed: u64,
    stride: usize,
) -> Result<PathCheck> {
    let model = plant.dynamics();
    let n = model.state_dim();
    let trajectory = rollout(plant, controller, seed, &ResetOptions::default())?;
    let mut errors = Vec::with_capacity(trajectory.states.len() * n);
    for (t, x) in trajectory.times.iter().zip(&trajectory.states) {
        let e = model.error_state(*t, x).ok_or_else(|| {
            Error::Config(format!(
                "{}: no error state for its states",
                plant.spec().id
            ))
        })?;
        errors.extend(e);
    }
    let states = visited(model.as_ref(), &trajectory, &errors, stride)?;
    let (mut checked, mut satisfied, mut noise_floor) = ([0usize; 2], [0usize; 2], 0.0);
    if !states.errors.is_empty() {
        let (v, lv) = certificate.generator(&states.errors, &states.drifts, &states.sigma, n)?;
        for ((v, lv), inside) in v.iter().zip(&lv).zip(&states.disturbed) {
            let part = usize::from(*inside);
            checked[part] += 1;
            satisfied[part] += usize::from(lv + decay_rate * v <= bound);
        }
        // LV at e = 0 (no drift term: V's gradient vanishes at its minimum) with the
        // diffusion of each checked state: the noise term alone.
        let zeros = vec![0.0; states.errors.len()];
        let (_, at_target) = certificate.generator(&zeros, &zeros, &states.sigma, n)?;
        noise_floor = at_target.iter().sum::<f64>();
    }
    let instants = plant.spec().max_steps + 1;
    Ok(PathCheck {
        held: held_path(
            certificate.value(&errors, n)?,
            trajectory.diverged,
            instants,
        )?,
        times: trajectory.times,
        disturbed: trajectory.disturbed,
        checked,
        satisfied,
        noise_floor,
    })
}

/// V along one path at the horizon's time points.
#[derive(Clone)]
struct HeldPath {
    /// V while the path runs and V is finite, then held.
    values: Vec<f64>,
    /// The first time index at which the path counts as diverged (the horizon's length when it
    /// never does).
    diverged_from: usize,
}

/// A path's V over the horizon's `points` time points from V at its recorded states: the path
/// ends at its last recorded state when the plant diverged there, or where V first is not
/// finite; from there on V is held at the largest value it reached.
fn held_path(mut values: Vec<f64>, diverged: bool, points: usize) -> Result<HeldPath> {
    let finite = values.iter().take_while(|v| v.is_finite()).count();
    if finite == 0 {
        return Err(Error::Numerical(
            "stability: V is not finite at the initial state".into(),
        ));
    }
    let diverged_from = if finite < values.len() {
        finite
    } else if diverged {
        finite - 1
    } else {
        points
    };
    values.truncate(finite);
    let held = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    values.resize(points.max(finite), held);
    Ok(HeldPath {
        values,
        diverged_from,
    })
}

/// The mean of V over every path at each of `times` with its 95 % band, the bound curve
/// `initial_value exp(-decay_rate t) + bound / decay_rate`, and the share of diverged paths.
fn curve(
    per_path: &[HeldPath],
    times: &[f64],
    initial_value: f64,
    (decay_rate, bound): (f64, f64),
) -> Vec<StabilityPoint> {
    let m = per_path.len() as f64;
    times
        .iter()
        .enumerate()
        .map(|(k, t)| {
            let mean = per_path.iter().map(|p| p.values[k]).sum::<f64>() / m;
            let sd = (per_path
                .iter()
                .map(|p| (p.values[k] - mean).powi(2))
                .sum::<f64>()
                / (m - 1.0))
                .sqrt();
            let half = 1.96 * sd / m.sqrt();
            StabilityPoint {
                t: *t,
                diverged: per_path.iter().filter(|p| p.diverged_from <= k).count() as f64 / m,
                mean,
                low: mean - half,
                high: mean + half,
                bound: initial_value * (-decay_rate * t).exp() + bound / decay_rate,
            }
        })
        .collect()
}

/// Visited states and the model there, row-major.
struct Visited {
    errors: Vec<f64>,
    drifts: Vec<f64>,
    /// One row-major block per column of sigma.
    sigma: Vec<Vec<f64>>,
    /// Whether the disturbance acts at each state.
    disturbed: Vec<bool>,
}

/// Every `stride`-th visited state of a trajectory with the action applied there (non-finite
/// points left out).
fn visited(
    model: &dyn Dynamics,
    trajectory: &crate::eval::metrics::Trajectory,
    errors: &[f64],
    stride: usize,
) -> Result<Visited> {
    let n = model.state_dim();
    let (mut e, mut f, mut disturbed) = (Vec::new(), Vec::new(), Vec::new());
    let mut sigma = vec![Vec::new(); model.noise_dim()];
    for k in (0..trajectory.actions.len()).step_by(stride) {
        let point = &errors[k * n..(k + 1) * n];
        let u = &trajectory.actions[k];
        if point.iter().chain(u).any(|v| !v.is_finite()) {
            continue;
        }
        let t = trajectory.times[k];
        let drift = model.drift(t, point, u)?;
        let s: DMatrix<f64> = model.diffusion(t, point, u)?;
        if drift.iter().chain(s.iter()).any(|v| !v.is_finite()) {
            continue;
        }
        e.extend_from_slice(point);
        f.extend(drift.iter());
        disturbed.push(trajectory.disturbed.get(k).copied().unwrap_or(false));
        for (j, column) in sigma.iter_mut().enumerate() {
            column.extend(s.column(j).iter());
        }
    }
    Ok(Visited {
        errors: e,
        drifts: f,
        sigma,
        disturbed,
    })
}

/// Writes `stability.csv`, `stability.json` and the plot (`stability.png`, `.svg`) into `dir`.
pub fn write_stability(
    dir: &Path,
    points: &[StabilityPoint],
    summary: &StabilitySummary,
) -> Result<Vec<String>> {
    std::fs::create_dir_all(dir).map_err(io_at(dir))?;
    let io = io_at(dir);
    let mut csv = String::from("t,diverged,mean_v,ci_low,ci_high,bound\n");
    for p in points {
        csv.push_str(&format!(
            "{},{},{},{},{},{}\n",
            p.t, p.diverged, p.mean, p.low, p.high, p.bound
        ));
    }
    std::fs::write(dir.join("stability.csv"), csv).map_err(&io)?;
    let json = serde_json::to_string_pretty(summary).map_err(|e| Error::Io(e.to_string()))?;
    std::fs::write(dir.join("stability.json"), json).map_err(&io)?;
    let series = |f: &dyn Fn(&StabilityPoint) -> f64| -> Vec<(f64, f64)> {
        points.iter().map(|p| (p.t, f(p))).collect()
    };
    crate::eval::plot::plot_band(
        dir,
        "stability",
        &format!(
            "E[V(e_t)] of {} on {} ({} paths, {} diverged and held at their largest V; V: {})",
            summary.controller, summary.plant, summary.paths, summary.diverged, summary.lyapunov
        ),
        "V",
        (series(&|p| p.mean), series(&|p| p.low), series(&|p| p.high)),
        series(&|p| p.bound),
    )?;
    Ok([
        "stability.csv",
        "stability.json",
        "stability.png",
        "stability.svg",
    ]
    .iter()
    .map(|f| dir.join(f).display().to_string())
    .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The reference controller's stability run on `plant` (`[plant]` keys `overrides`) under
    /// the LQR quadratic, 2 paths, with the certificate.
    fn reference_run(
        plant: &str,
        overrides: &str,
        stride: usize,
    ) -> (Certificate, StabilitySummary) {
        let mut plant = crate::plant::build_plant(plant, &overrides.parse().unwrap()).unwrap();
        let config = crate::control::ControllerConfig::default();
        let mut controller =
            crate::control::build_controller("reference", plant.as_ref(), &config).unwrap();
        let (certificate, constraint) =
            Certificate::of(None, plant.dynamics().as_ref(), None).unwrap();
        let (_, summary) = stability(
            plant.as_mut(),
            controller.as_mut(),
            &certificate,
            (constraint.decay_rate, constraint.bound),
            2,
            stride,
        )
        .unwrap();
        (certificate, summary)
    }

    #[test]
    fn a_diverged_path_counts_to_the_horizon_with_v_held() {
        // Two paths over five time points: one decays; the other blows up and diverges at t_2.
        // Dropped after its divergence, it would leave the mean to the decaying path (or, with
        // fewer than two paths left, end the curve at t_2), and the bound would look held.
        let decaying = held_path(vec![1.0, 0.5, 0.25, 0.125, 0.0625], false, 5).unwrap();
        let diverging = held_path(vec![1.0, 4.0, 16.0], true, 5).unwrap();
        assert_eq!(diverging.values, vec![1.0, 4.0, 16.0, 16.0, 16.0]);
        assert_eq!((decaying.diverged_from, diverging.diverged_from), (5, 2));
        let times = [0.0, 1.0, 2.0, 3.0, 4.0];
        let points = curve(&[decaying, diverging], &times, 1.0, (0.1, 0.01));
        assert_eq!(points.len(), times.len());
        let shares: Vec<f64> = points.iter().map(|p| p.diverged).collect();
        assert_eq!(shares, vec![0.0, 0.0, 0.5, 0.5, 0.5]);
        assert_eq!(points[4].mean, (0.0625 + 16.0) / 2.0);
        for p in &points[1..] {
            assert!(p.mean > p.bound, "{p:?}");
        }
    }

    #[test]
    fn the_noise_floor_of_a_quadratic_under_additive_noise_is_the_trace_of_sigma_p_sigma() {
        // hyperchaos8d's noise is additive, sigma = sqrt(0.1) I, so LV at e = 0 is
        // 1/2 tr(sigma^T 2P sigma) = 0.1 tr(P) at every state.
        let (certificate, summary) = reference_run("hyperchaos8d", "", 100);
        let Certificate::Quadratic { design, .. } = &certificate else {
            panic!("no checkpoint: the LQR quadratic");
        };
        let expected = 0.1 * design.lyapunov.trace();
        assert!(
            (summary.noise_floor - expected).abs() < 1e-9 * expected,
            "{} vs {expected}",
            summary.noise_floor
        );
        // No disturbance window on this plant: no split.
        assert_eq!(summary.disturbance, None);
    }

    #[test]
    fn a_linearizing_law_s_own_quadratic_falls_by_exactly_its_squared_error() {
        // The feedback-linearizing LQR makes the loop exactly linear where no action clips,
        // de = A_cl e dt + sigma dW; with A_cl^T P + P A_cl = -I and hyperchaos8d's additive
        // sigma = sqrt(0.1) I, the generator of e^T P e is LV = -|e|^2 + 0.1 tr(P) at every
        // such state. The sampled design at R = 1e-6 (the training default) is not the loop the
        // LQR yardstick is of, so its own quadratic is another function.
        let plant = crate::plant::build_plant("hyperchaos8d", &Default::default()).unwrap();
        let mut config = crate::control::ControllerConfig::default();
        config.feedback_lqr.design = crate::control::feedback_lqr::LqrDesign::Sampled;
        config.feedback_lqr.action_weight = 1e-6;
        let mut law =
            crate::control::build_controller("reference", plant.as_ref(), &config).unwrap();
        let model = plant.dynamics();
        let (own, _) = Certificate::of(
            None,
            model.as_ref(),
            Some(law.linear_closed_loop().unwrap()),
        )
        .unwrap();
        let (lqr, _) = Certificate::of(None, model.as_ref(), None).unwrap();
        assert_eq!(own.kind(), "the controller's closed-loop quadratic e^T P e");
        let (Certificate::Quadratic { design, .. }, Certificate::Quadratic { design: other, .. }) =
            (&own, &lqr)
        else {
            panic!("no checkpoint: quadratics");
        };
        let floor = 0.1 * design.lyapunov.trace();
        assert!(floor < 0.5 * 0.1 * other.lyapunov.trace(), "{floor}");
        let n = 8;
        let mut rng = <rand::rngs::StdRng as rand::SeedableRng>::seed_from_u64(3);
        for _ in 0..20 {
            let e: Vec<f64> = (0..n)
                .map(|_| rand::RngExt::random_range(&mut rng, -0.05..0.05))
                .collect();
            let u = law.act(&e, 0.0).unwrap();
            assert!(u.iter().all(|u| u.abs() < 100.0), "{u:?}");
            let drift: Vec<f64> = model.drift(0.0, &e, &u).unwrap().iter().copied().collect();
            let sigma = model.diffusion(0.0, &e, &u).unwrap();
            let columns: Vec<Vec<f64>> = sigma
                .column_iter()
                .map(|c| c.iter().copied().collect())
                .collect();
            let (v, lv) = own.generator(&e, &drift, &columns, n).unwrap();
            let squared: f64 = e.iter().map(|x| x * x).sum();
            assert!((v[0] - design.quadratic(&e)).abs() < 1e-15, "{v:?}");
            let expected = floor - squared;
            assert!(
                (lv[0] - expected).abs() < 1e-9 * floor,
                "{} vs {expected}",
                lv[0]
            );
        }
    }

    #[test]
    fn the_arm_reports_its_disturbance_window_apart_and_the_parts_add_up_to_the_whole() {
        // An 11 s episode: the window (10 <= t < 20) holds 101 of its 1101 time points (t = 10.00
        // to 11.00), and with a stride of 50 two of each path's 22 checked states (t = 10.0 and
        // 10.5; the last time point has no action).
        let (_, summary) = reference_run("arm5dof", "horizon = 11.0", 50);
        let split = summary.disturbance.clone().expect("the arm has a window");
        let (outside, inside) = (&split.outside, &split.inside);
        assert_eq!((outside.states_checked, inside.states_checked), (40, 4));
        assert_eq!(summary.states_checked, 44);
        let whole = |out: f64, within: f64, n_out: f64, n_in: f64| {
            (out * n_out + within * n_in) / (n_out + n_in)
        };
        let satisfied = whole(outside.satisfied, inside.satisfied, 40.0, 4.0);
        assert!((satisfied - summary.satisfied).abs() < 1e-12, "{summary:?}");
        let below = whole(
            outside.mean_below_bound,
            inside.mean_below_bound,
            1000.0,
            101.0,
        );
        assert!(
            (below - summary.mean_below_bound).abs() < 1e-12,
            "{summary:?}"
        );
    }

    #[test]
    fn a_path_is_held_at_the_largest_v_it_reached_and_ends_where_v_stops_being_finite() {
        // V rose and fell before the divergence: held at its peak, never below where it ended.
        let dipped = held_path(vec![1.0, 8.0, 2.0], true, 5).unwrap();
        assert_eq!(dipped.values, vec![1.0, 8.0, 2.0, 8.0, 8.0]);
        assert_eq!(dipped.diverged_from, 2);
        // A non-finite V ends a path that the plant did not stop.
        let overflowed = held_path(vec![1.0, 3.0, f64::INFINITY, 2.0, 1.0], false, 5).unwrap();
        assert_eq!(overflowed.values, vec![1.0, 3.0, 3.0, 3.0, 3.0]);
        assert_eq!(overflowed.diverged_from, 2);
        // A path that ran to the horizon is unchanged.
        let bounded = held_path(vec![2.0, 1.0, 0.5], false, 3).unwrap();
        assert_eq!(
            (bounded.values, bounded.diverged_from),
            (vec![2.0, 1.0, 0.5], 3)
        );
        assert!(held_path(vec![f64::NAN, 1.0], false, 2).is_err());
    }
}
