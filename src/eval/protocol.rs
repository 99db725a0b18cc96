//! Rollouts and the K-seed protocol. A rollout records the plant's full episode length, so a
//! seed that diverges is charged for the whole horizon (its last error and action held from the
//! divergence on, [`Metrics`]): diverging early never scores better than staying bounded at the
//! error it diverged from.

use serde::{Deserialize, Serialize};

use crate::control::Controller;
use crate::error::{Error, Result};
use crate::eval::metrics::{MetricSettings, Metrics, Trajectory};
use crate::plant::{Plant, ResetOptions};

/// The `[eval]` section of a run config.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct EvalConfig {
    /// Number of seeds; seeds 0..seeds-1 are used.
    pub seeds: usize,
    /// |e|_2 threshold of the settling time.
    pub settling_threshold: f64,
    /// Final fraction of the episode over which the steady error is averaged.
    pub steady_window: f64,
    /// Fixed parameter draws of a randomized plant: 0, each episode draws from its own seed;
    /// N, every seed runs on each of N draws (parameter seeds 0..N-1), reported draw by draw.
    pub draws: usize,
}

/// The most draws an evaluation takes.
pub const MAX_DRAWS: usize = 1000;

impl Default for EvalConfig {
    fn default() -> Self {
        Self {
            seeds: 20,
            settling_threshold: 0.5,
            steady_window: 0.1,
            draws: 0,
        }
    }
}

impl EvalConfig {
    /// Checks the fields.
    pub fn validate(&self) -> Result<()> {
        if self.seeds == 0 {
            return Err(Error::Config("eval.seeds must be at least 1".into()));
        }
        if !(self.settling_threshold.is_finite() && self.settling_threshold > 0.0) {
            return Err(Error::Config("eval.settling_threshold must be > 0".into()));
        }
        if !(self.steady_window > 0.0 && self.steady_window <= 1.0) {
            return Err(Error::Config("eval.steady_window must be in (0, 1]".into()));
        }
        if self.draws > MAX_DRAWS {
            return Err(Error::Config(format!(
                "eval.draws must be at most {MAX_DRAWS}"
            )));
        }
        Ok(())
    }

    /// Episodes of the protocol: every seed on every draw.
    pub fn episodes(&self) -> usize {
        self.seeds * self.draws.max(1)
    }

    /// The parameter seeds of the draws: `None` alone where each episode draws from its seed.
    fn parameter_seeds(&self) -> Vec<Option<u64>> {
        match self.draws {
            0 => vec![None],
            n => (0..n as u64).map(Some).collect(),
        }
    }

    /// The settings of the indices.
    pub fn metric_settings(&self) -> MetricSettings {
        MetricSettings {
            settling_threshold: self.settling_threshold,
            steady_window: self.steady_window,
        }
    }
}

/// Runs one episode of `controller` on `plant` from the reset with `seed`, to termination or
/// truncation, recording everything the indices and the figures need (with the plant's
/// `max_steps`, what a diverged episode is charged up to).
pub fn rollout(
    plant: &mut dyn Plant,
    controller: &mut dyn Controller,
    seed: u64,
    options: &ResetOptions,
) -> Result<Trajectory> {
    let reset = plant.reset(Some(seed), options)?;
    controller.episode_model(plant.true_dynamics())?;
    controller.reset(seed);
    let steps = plant.spec().max_steps;
    let mut trajectory = Trajectory {
        dt: plant.spec().dt,
        max_steps: steps,
        parameters: reset.info.parameters.clone(),
        ..Default::default()
    };
    let record = |t: &mut Trajectory, info: &crate::plant::StepInfo| {
        t.times.push(info.time);
        t.states.push(info.state.clone());
        t.references.push(info.reference.clone());
        t.errors.push(info.error.clone());
        t.disturbed.push(info.disturbance_active);
        if let Some(report) = &info.contacts {
            crate::eval::metrics::EpisodeContacts::record(&mut t.contacts, report, t.dt);
        }
    };
    trajectory.times.reserve(steps + 1);
    trajectory.errors.reserve(steps + 1);
    record(&mut trajectory, &reset.info);
    let (mut observation, mut time) = (reset.observation, reset.info.time);
    loop {
        let action = controller.act(&observation, time)?;
        let step = plant.step(&action)?;
        record(&mut trajectory, &step.info);
        trajectory
            .actions
            .push(step.info.applied_action.clone().unwrap_or(action));
        trajectory.rewards.push(step.reward);
        if step.terminated || step.truncated {
            trajectory.diverged = step.info.diverged;
            return Ok(trajectory);
        }
        observation = step.observation;
        time = step.info.time;
    }
}

/// The indices of one seed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeedResult {
    /// The seed.
    pub seed: u64,
    /// The parameter draw it ran on (`eval.draws`), if fixed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub draw: Option<u64>,
    /// Its indices.
    #[serde(flatten)]
    pub metrics: Metrics,
    /// Whether its episode diverged.
    pub diverged: bool,
    /// Its smallest clearance and time in contact, where the plant reports contacts.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contacts: Option<crate::eval::metrics::EpisodeContacts>,
}

/// The outcome of the protocol.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EvalReport {
    /// Plant id.
    pub plant: String,
    /// Controller name.
    pub controller: String,
    /// The seeds used.
    pub seeds: Vec<u64>,
    /// Indices per seed.
    pub per_seed: Vec<SeedResult>,
    /// Mean over seeds (a diverged seed's indices charged for the whole horizon); the settling
    /// time is `None` when some seed never settled.
    pub mean: Metrics,
    /// Sample standard deviation over seeds (0 for one seed).
    pub std: Metrics,
    /// Seeds whose episode diverged.
    pub diverged: usize,
    /// Seeds that never settled (every diverged seed among them).
    pub unsettled: usize,
    /// With `eval.draws`: each draw's parameters and its seeds' mean IAE and ISE.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub per_draw: Vec<DrawResult>,
    /// With `eval.draws`: the draw of the highest mean IAE.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub worst_draw: Option<u64>,
}

/// One parameter draw of an evaluation over `eval.draws`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DrawResult {
    /// The draw (its parameter seed).
    pub draw: u64,
    /// The parameters the plant drew (none for a nominal plant).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub parameters: Option<std::collections::BTreeMap<String, Vec<f64>>>,
    /// Mean IAE over its seeds.
    pub iae: f64,
    /// Mean ISE over its seeds.
    pub ise: f64,
    /// Its seeds whose episode diverged.
    pub diverged: usize,
}

/// Mean and sample standard deviation (n - 1; 0 for one value) of `values`.
pub(crate) fn mean_std(values: &[f64]) -> (f64, f64) {
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let var = if values.len() > 1 {
        values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)
    } else {
        0.0
    };
    (mean, var.sqrt())
}

impl EvalReport {
    /// Summarizes per-seed results.
    pub fn new(plant: &str, controller: &str, per_seed: Vec<SeedResult>) -> Self {
        let column = |f: fn(&Metrics) -> f64| {
            mean_std(&per_seed.iter().map(|r| f(&r.metrics)).collect::<Vec<_>>())
        };
        let settling: Option<Vec<f64>> = per_seed.iter().map(|r| r.metrics.settling_time).collect();
        let settling = settling.map(|s| mean_std(&s));
        let (iae, ise, energy) = (column(|m| m.iae), column(|m| m.ise), column(|m| m.energy));
        let (peak, steady, ret) = (
            column(|m| m.peak_u),
            column(|m| m.steady_error),
            column(|m| m.episode_return),
        );
        let pick = |part: fn((f64, f64)) -> f64| Metrics {
            iae: part(iae),
            ise: part(ise),
            energy: part(energy),
            peak_u: part(peak),
            settling_time: settling.map(part),
            steady_error: part(steady),
            episode_return: part(ret),
        };
        Self {
            plant: plant.into(),
            controller: controller.into(),
            seeds: per_seed.iter().map(|r| r.seed).collect(),
            diverged: per_seed.iter().filter(|r| r.diverged).count(),
            unsettled: per_seed
                .iter()
                .filter(|r| r.metrics.settling_time.is_none())
                .count(),
            mean: pick(|(mean, _)| mean),
            std: pick(|(_, std)| std),
            per_seed,
            per_draw: Vec::new(),
            worst_draw: None,
        }
    }
}

impl DrawResult {
    /// The summary of one draw's results (`results`, its seeds) and the parameters it drew.
    fn of(
        draw: u64,
        results: &[SeedResult],
        parameters: Option<std::collections::BTreeMap<String, Vec<f64>>>,
    ) -> Self {
        let mean = |f: fn(&Metrics) -> f64| {
            mean_std(&results.iter().map(|r| f(&r.metrics)).collect::<Vec<_>>()).0
        };
        Self {
            draw,
            parameters,
            iae: mean(|m| m.iae),
            ise: mean(|m| m.ise),
            diverged: results.iter().filter(|r| r.diverged).count(),
        }
    }
}

/// Runs the protocol: one rollout per seed, the indices of each, and their summary. Returns the
/// report and the trajectories (for figures).
pub fn evaluate(
    plant: &mut dyn Plant,
    controller: &mut dyn Controller,
    controller_name: &str,
    config: &EvalConfig,
) -> Result<(EvalReport, Vec<Trajectory>)> {
    let seeds = 0..config.seeds as u64;
    evaluate_seeds(plant, controller, controller_name, config, seeds)
}

/// [`evaluate`] on the seeds `seeds` instead of `0..config.seeds` (a training run's
/// evaluations on seeds held out from the protocol's).
pub fn evaluate_seeds(
    plant: &mut dyn Plant,
    controller: &mut dyn Controller,
    controller_name: &str,
    config: &EvalConfig,
    seeds: std::ops::Range<u64>,
) -> Result<(EvalReport, Vec<Trajectory>)> {
    config.validate()?;
    if seeds.is_empty() {
        return Err(Error::Config(
            "an evaluation needs at least one seed".into(),
        ));
    }
    let settings = config.metric_settings();
    let mut per_seed = Vec::with_capacity(seeds.clone().count() * config.draws.max(1));
    let mut trajectories = Vec::with_capacity(per_seed.capacity());
    let mut per_draw = Vec::with_capacity(config.draws);
    for draw in config.parameter_seeds() {
        let options = ResetOptions {
            parameter_seed: draw,
            ..ResetOptions::default()
        };
        for seed in seeds.clone() {
            let trajectory = rollout(plant, controller, seed, &options)?;
            per_seed.push(SeedResult {
                seed,
                draw,
                metrics: Metrics::of(&trajectory, &settings),
                diverged: trajectory.diverged,
                contacts: trajectory.contacts.clone(),
            });
            trajectories.push(trajectory);
        }
        if let Some(draw) = draw {
            // This draw's seeds are the last ones run, all on the parameters the first drew.
            let first = per_seed.len() - seeds.clone().count();
            let parameters = trajectories[first].parameters.clone();
            per_draw.push(DrawResult::of(draw, &per_seed[first..], parameters));
        }
    }
    let id = plant.spec().id.clone();
    let mut report = EvalReport::new(&id, controller_name, per_seed);
    report.worst_draw = per_draw
        .iter()
        .max_by(|a, b| a.iae.total_cmp(&b.iae))
        .map(|d| d.draw);
    report.per_draw = per_draw;
    Ok((report, trajectories))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::{ControllerConfig, build_controller};

    #[test]
    fn an_evaluation_on_a_range_of_seeds_is_those_seeds_of_the_protocol_bit_for_bit() {
        let mut plant = crate::plant::build_plant("pendulum", &toml::Table::new()).unwrap();
        let mut random =
            build_controller("random", plant.as_ref(), &ControllerConfig::default()).unwrap();
        let config = EvalConfig {
            seeds: 5,
            ..EvalConfig::default()
        };
        let (all, _) = evaluate(plant.as_mut(), random.as_mut(), "random", &config).unwrap();
        let (part, _) =
            evaluate_seeds(plant.as_mut(), random.as_mut(), "random", &config, 3..5).unwrap();
        assert_eq!(part.seeds, [3, 4]);
        let returns = |r: &EvalReport| -> Vec<u64> {
            r.per_seed
                .iter()
                .map(|s| s.metrics.episode_return.to_bits())
                .collect()
        };
        assert_eq!(returns(&part), returns(&all)[3..]);
        // The pendulum starts at a random angle: other seeds, other returns.
        assert_ne!(returns(&part), returns(&all)[..2]);
        let empty = evaluate_seeds(plant.as_mut(), random.as_mut(), "random", &config, 4..4);
        assert!(matches!(empty, Err(Error::Config(_))));
    }

    #[test]
    fn the_oracle_law_is_the_nominal_law_on_a_nominal_plant_and_acts_on_the_drawn_plant() {
        let plant_with = |id: &str, error: &[(&str, toml::Value)]| {
            let mut table: toml::Table = error
                .iter()
                .map(|(k, v)| (k.to_string(), v.clone()))
                .collect();
            table.insert("horizon".into(), 2.0.into());
            crate::plant::build_plant(id, &table).unwrap()
        };
        let config = EvalConfig {
            seeds: 3,
            ..EvalConfig::default()
        };
        let iae = |plant: &mut Box<dyn Plant>, oracle: bool| -> Vec<u64> {
            let controllers = ControllerConfig {
                oracle,
                ..ControllerConfig::default()
            };
            let mut law = build_controller("reference", plant.as_ref(), &controllers).unwrap();
            let (report, _) = evaluate(plant.as_mut(), law.as_mut(), "reference", &config).unwrap();
            report
                .per_seed
                .iter()
                .map(|s| s.metrics.iae.to_bits())
                .collect()
        };
        let range = |low: f64, high: f64| toml::Value::Array(vec![low.into(), high.into()]);
        // gamma drawn from [0.5, 1.5] on hyperchaos8d; on the arm a payload and weak actuators.
        for (id, error) in [
            ("hyperchaos8d", vec![("gamma_scale", range(0.5, 1.5))]),
            (
                "arm5dof",
                vec![
                    ("payload_mass", range(1.0, 2.0)),
                    ("actuator_gain", range(0.6, 0.8)),
                ],
            ),
        ] {
            let mut nominal = plant_with(id, &[]);
            assert_eq!(
                iae(&mut nominal, true),
                iae(&mut nominal, false),
                "{id}: bit for bit"
            );
            // The nominal law's cancellation misses; the oracle's, rebuilt on each episode's
            // draw, does not, and tracks better on every seed.
            let mut drawn = plant_with(id, &error);
            let (nominal_law, oracle_law) = (iae(&mut drawn, false), iae(&mut drawn, true));
            for (n, o) in nominal_law.iter().zip(&oracle_law) {
                let (n, o) = (f64::from_bits(*n), f64::from_bits(*o));
                assert!(o < n, "{id}: oracle {o} vs nominal {n}");
            }
        }
    }

    #[test]
    fn fixed_draws_run_every_seed_on_each_draw_and_report_the_worst() {
        let mut table = toml::Table::new();
        table.insert(
            "input_gain".into(),
            toml::Value::Array(vec![1.0.into(), 2.0.into()]),
        );
        table.insert("horizon".into(), 1.0.into());
        let mut plant = crate::plant::build_plant("hyperchaos8d", &table).unwrap();
        let controllers = ControllerConfig::default();
        let mut law = build_controller("reference", plant.as_ref(), &controllers).unwrap();
        let config = EvalConfig {
            seeds: 2,
            draws: 3,
            ..EvalConfig::default()
        };
        let (report, _) = evaluate(plant.as_mut(), law.as_mut(), "reference", &config).unwrap();
        let runs: Vec<(Option<u64>, u64)> =
            report.per_seed.iter().map(|r| (r.draw, r.seed)).collect();
        let want: Vec<(Option<u64>, u64)> = (0..3)
            .flat_map(|d| (0..2).map(move |s| (Some(d), s)))
            .collect();
        assert_eq!(runs, want);
        // A draw is the same parameters on each of its seeds (a fixed draw), another draw's differ.
        let gains: Vec<Vec<f64>> = report
            .per_draw
            .iter()
            .map(|d| d.parameters.as_ref().unwrap()["input_gain"].clone())
            .collect();
        assert_eq!(gains.len(), 3);
        assert!(gains[0] != gains[1] && gains[1] != gains[2]);
        for (k, d) in report.per_draw.iter().enumerate() {
            let iae =
                (report.per_seed[2 * k].metrics.iae + report.per_seed[2 * k + 1].metrics.iae) / 2.0;
            assert_eq!((d.draw, d.iae), (k as u64, iae));
        }
        let worst = report
            .per_draw
            .iter()
            .max_by(|a, b| a.iae.total_cmp(&b.iae))
            .unwrap();
        assert_eq!(report.worst_draw, Some(worst.draw));
        let (again, _) = evaluate(plant.as_mut(), law.as_mut(), "reference", &config).unwrap();
        assert_eq!(again, report, "replayed bit for bit");
        // A seed's noise is the same on every draw: on a nominal plant its draws tie.
        let mut nominal = crate::plant::build_plant(
            "hyperchaos8d",
            &toml::Table::from_iter([("horizon".to_string(), 1.0.into())]),
        )
        .unwrap();
        let (flat, _) = evaluate(nominal.as_mut(), law.as_mut(), "reference", &config).unwrap();
        assert_eq!(flat.per_seed[0].metrics, flat.per_seed[2].metrics);
        assert!(flat.per_draw.iter().all(|d| d.parameters.is_none()));
        // Without fixed draws, no draw summary.
        let (plain, _) = evaluate(
            plant.as_mut(),
            law.as_mut(),
            "reference",
            &EvalConfig {
                seeds: 2,
                ..EvalConfig::default()
            },
        )
        .unwrap();
        assert!(plain.per_draw.is_empty() && plain.worst_draw.is_none());
        let too_many = EvalConfig {
            draws: MAX_DRAWS + 1,
            ..EvalConfig::default()
        };
        assert!(
            too_many
                .validate()
                .unwrap_err()
                .to_string()
                .contains("eval.draws")
        );
    }

    #[test]
    fn a_rollout_records_the_horizon_a_divergence_is_charged_up_to() {
        let mut plant = crate::plant::build_plant("pendulum", &toml::Table::new()).unwrap();
        let mut zero =
            build_controller("zero", plant.as_ref(), &ControllerConfig::default()).unwrap();
        let trajectory =
            rollout(plant.as_mut(), zero.as_mut(), 0, &ResetOptions::default()).unwrap();
        assert_eq!(trajectory.max_steps, plant.spec().max_steps);
        assert!(!trajectory.diverged);
        assert_eq!(trajectory.actions.len(), trajectory.max_steps);
        assert_eq!(trajectory.errors.len(), trajectory.max_steps + 1);
    }
}
