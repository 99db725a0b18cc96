//! Stability evidence (DESIGN §6, `mtlhrl stability`): Monte-Carlo paths of a closed loop, the
//! mean of V(e_t) over them with a 95 % confidence band, against the bound
//! `V(e_0) exp(-decay_rate t) + bound / decay_rate` that `LV + decay_rate V <= bound` implies
//! (Dynkin's formula and Gronwall), and the fraction of visited states where that inequality
//! holds at the controller's actions.
//!
//! V is a checkpoint's neural Lyapunov function when it has one, otherwise the LQR quadratic
//! `e^T P e` of the plant's linearization (so baselines and reference controllers can be
//! examined with the same yardstick).

use std::path::Path;

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::control::Controller;
use crate::error::{Error, Result};
use crate::eval::protocol::rollout;
use crate::learn::lyapunov::{LinearDesign, NeuralLyapunov};
use crate::learn::{batch, cpu, values};
use crate::model::Dynamics;
use crate::plant::{Plant, ResetOptions};

/// The function V the evidence is about.
pub enum Certificate {
    /// A trained neural Lyapunov function.
    Neural(NeuralLyapunov),
    /// `e^T P e` of the LQR design at the target.
    Quadratic(LinearDesign),
}

impl Certificate {
    /// The certificate of a controller: a trained policy's own V when it has one, else the LQR
    /// quadratic of `model`'s linearization; with the constraint the policy was trained under
    /// (its decay rate and bound), or the defaults.
    pub fn of(
        trained: Option<crate::learn::train::Trained>,
        model: &dyn Dynamics,
    ) -> Result<(Self, crate::learn::mtlhrl::MtlhrlConfig)> {
        let defaults = crate::learn::mtlhrl::MtlhrlConfig::default();
        let constraint = trained
            .as_ref()
            .and_then(|t| t.spec.algorithm.constraint().cloned())
            .unwrap_or_else(|| defaults.clone());
        let certificate = match trained.and_then(|t| t.lyapunov) {
            Some(v) => Self::Neural(v),
            None => Self::Quadratic(LinearDesign::of(model, &defaults.pretrain)?),
        };
        Ok((certificate, constraint))
    }

    /// What V is, for reports.
    pub fn kind(&self) -> &'static str {
        match self {
            Self::Neural(_) => "neural (from the checkpoint)",
            Self::Quadratic(_) => "LQR quadratic e^T P e",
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
            Self::Quadratic(design) => {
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
            Self::Quadratic(design) => Ok(errors.chunks(n).map(|e| design.quadratic(e)).collect()),
        }
    }
}

/// One row of the stability curve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StabilityPoint {
    /// Time in seconds.
    pub t: f64,
    /// Paths still running at t (diverged ones end).
    pub paths: usize,
    /// Mean V(e_t) over them.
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
    /// Paths that diverged.
    pub diverged: usize,
    /// The constraint's decay rate (alpha).
    pub decay_rate: f64,
    /// The constraint's bound (beta).
    pub bound: f64,
    /// Mean V(e_0).
    pub initial_value: f64,
    /// Fraction of time points where the mean is at or below the bound curve.
    pub mean_below_bound: f64,
    /// Fraction of time points where the band's upper end is at or below the bound curve.
    pub band_below_bound: f64,
    /// Fraction of visited states (every `stride`-th step of every path) with
    /// LV + decay_rate V <= bound at the controller's action.
    pub satisfied: f64,
    /// Visited states checked for `satisfied`.
    pub states_checked: usize,
    /// Largest mean V over the run.
    pub max_mean: f64,
}

/// Simulates `paths` closed-loop paths of `controller` on `plant` and computes the curve and
/// the summary; LV is checked at every `stride`-th visited state.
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
    let model = plant.dynamics();
    let n = model.state_dim();
    let mut per_path: Vec<Vec<f64>> = Vec::with_capacity(paths);
    let (mut times, mut diverged) = (Vec::new(), 0);
    let (mut checked, mut satisfied) = (0usize, 0usize);
    for seed in 0..paths as u64 {
        let trajectory = rollout(plant, controller, seed, &ResetOptions::default())?;
        diverged += usize::from(trajectory.diverged);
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
        // Diverged paths end with their last finite state; a non-finite V ends them too.
        let value: Vec<f64> = certificate
            .value(&errors, n)?
            .into_iter()
            .take_while(|v| v.is_finite())
            .collect();
        let states = visited(model.as_ref(), &trajectory, &errors, stride)?;
        if !states.errors.is_empty() {
            let (v, lv) =
                certificate.generator(&states.errors, &states.drifts, &states.sigma, n)?;
            for (v, lv) in v.iter().zip(&lv) {
                checked += 1;
                satisfied += usize::from(lv + decay_rate * v <= bound);
            }
        }
        if trajectory.times.len() > times.len() {
            times = trajectory.times.clone();
        }
        per_path.push(value);
    }
    let initial_value = per_path.iter().map(|v| v[0]).sum::<f64>() / paths as f64;
    let mut points = Vec::with_capacity(times.len());
    for (k, t) in times.iter().enumerate() {
        let live: Vec<f64> = per_path.iter().filter_map(|v| v.get(k).copied()).collect();
        if live.len() < 2 {
            break;
        }
        let m = live.len() as f64;
        let mean = live.iter().sum::<f64>() / m;
        let sd = (live.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (m - 1.0)).sqrt();
        let half = 1.96 * sd / m.sqrt();
        points.push(StabilityPoint {
            t: *t,
            paths: live.len(),
            mean,
            low: mean - half,
            high: mean + half,
            bound: initial_value * (-decay_rate * t).exp() + bound / decay_rate,
        });
    }
    let share = |f: &dyn Fn(&StabilityPoint) -> bool| {
        points.iter().filter(|p| f(p)).count() as f64 / points.len().max(1) as f64
    };
    let summary = StabilitySummary {
        plant: plant.spec().id.clone(),
        controller: String::new(),
        lyapunov: certificate.kind().into(),
        paths,
        diverged,
        decay_rate,
        bound,
        initial_value,
        mean_below_bound: share(&|p| p.mean <= p.bound),
        band_below_bound: share(&|p| p.high <= p.bound),
        satisfied: satisfied as f64 / checked.max(1) as f64,
        states_checked: checked,
        max_mean: points
            .iter()
            .map(|p| p.mean)
            .fold(f64::NEG_INFINITY, f64::max),
    };
    Ok((points, summary))
}

/// Visited states and the model there, row-major.
struct Visited {
    errors: Vec<f64>,
    drifts: Vec<f64>,
    /// One row-major block per column of sigma.
    sigma: Vec<Vec<f64>>,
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
    let (mut e, mut f) = (Vec::new(), Vec::new());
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
        for (j, column) in sigma.iter_mut().enumerate() {
            column.extend(s.column(j).iter());
        }
    }
    Ok(Visited {
        errors: e,
        drifts: f,
        sigma,
    })
}

/// Writes `stability.csv`, `stability.json` and the plot (`stability.png`, `.svg`) into `dir`.
pub fn write_stability(
    dir: &Path,
    points: &[StabilityPoint],
    summary: &StabilitySummary,
) -> Result<Vec<String>> {
    std::fs::create_dir_all(dir).map_err(|e| Error::Io(format!("{}: {e}", dir.display())))?;
    let io = |e: std::io::Error| Error::Io(format!("{}: {e}", dir.display()));
    let mut csv = String::from("t,paths,mean_v,ci_low,ci_high,bound\n");
    for p in points {
        csv.push_str(&format!(
            "{},{},{},{},{},{}\n",
            p.t, p.paths, p.mean, p.low, p.high, p.bound
        ));
    }
    std::fs::write(dir.join("stability.csv"), csv).map_err(io)?;
    let json = serde_json::to_string_pretty(summary).map_err(|e| Error::Io(e.to_string()))?;
    std::fs::write(dir.join("stability.json"), json).map_err(io)?;
    let series = |f: &dyn Fn(&StabilityPoint) -> f64| -> Vec<(f64, f64)> {
        points.iter().map(|p| (p.t, f(p))).collect()
    };
    crate::eval::plot::plot_band(
        dir,
        "stability",
        &format!(
            "E[V(e_t)] of {} on {} ({} paths, V: {})",
            summary.controller, summary.plant, summary.paths, summary.lyapunov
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
