//! `hyperchaos8d`: the paper's 8-D hyperchaotic system (§"8D Hyperchaotic System"), fully
//! actuated, as an SDE with additive noise, driven to a constant target.
//!
//! ```text
//! x1' = g1 (x2 - x1) + x4 + u1          x5' = -x2 - g4 x4 + x6 + u5
//! x2' = g2 x1 - x1 x3 + x4 + u2         x6' = -g5 (x1 + x5) + g4 x7 + u6
//! x3' = x1 x2 - x3 - x4 + x7 + u3       x7' = -g6 (x1 + x6 - x8) + u7
//! x4' = -g3 (x1 + x2) + x5 + u4         x8' = -g7 x7 + u8
//! ```
//! with `g = [10, 76, 3, 0.2, 0.1, 0.1, 0.2]`, `dx = (f(x) + u) dt + sigma dW`,
//! `sigma = sqrt(0.1)·I` (the paper's N(0, 0.1) read as variance per unit time). The control is
//! held for `dt = 0.01 s` and integrated by Euler–Maruyama in `substeps` = 10 substeps.
//! The observation is the error `e = x_d - x` (the target is constant, so nothing else is needed).

use std::sync::Arc;

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result, check_vector};
use crate::model::Dynamics;
use crate::plant::episode::Episode;
use crate::plant::noise::{GaussianStream, StreamId};
use crate::plant::randomization::{Parameter, ParameterDraws};
use crate::plant::sde::{euler_maruyama_step, within_bound};
use crate::plant::{
    ActionBounds, BoxSpace, ErrorCost, NoiseSource, Plant, PlantSpec, Reset, ResetOptions, Step,
    StepInfo, apply_action_bounds, check_timing, tracking_reward,
};

/// Plant id.
pub const ID: &str = "hyperchaos8d";
/// One line on the plant.
pub const DESCRIPTION: &str =
    "8-D hyperchaotic SDE (paper §8D), additive Wiener noise, fully actuated, constant target";
/// State (and action) dimension.
pub const N: usize = 8;

/// The registry entry.
pub const ENTRY: super::PlantEntry = super::PlantEntry {
    id: ID,
    description: DESCRIPTION,
    default_config: include_str!("../../configs/hyperchaos8d.toml"),
    training_defaults: Some(include_str!("../../configs/training/hyperchaos8d.toml")),
    urdf: None,
    path_keys: &[],
    named_files: |_, _| Ok(Vec::new()),
    episode_keys: "horizon / dt",
    substep_ns: 60.0,
    model_point_ns: 1_000.0,
    cost_scale: |_| 1.0,
    build: |config| {
        Ok(Box::new(Hyperchaos8d::new(crate::config::from_table(
            config,
        )?)?))
    },
    model: |config| {
        let config: Hyperchaos8dConfig = crate::config::from_table(config)?;
        config.validate()?;
        Ok(Arc::new(Hyperchaos8dModel::new(&config)))
    },
    effective_config: |config| {
        let typed: Hyperchaos8dConfig = crate::config::from_table(config)?;
        typed.validate()?;
        crate::config::to_table(&typed)
    },
    config_schema: crate::config::schema::<Hyperchaos8dConfig>,
};

/// Every parameter of the plant; `configs/hyperchaos8d.toml` documents each one.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Hyperchaos8dConfig {
    /// The paper's gamma_1..gamma_7.
    #[schema(min_items = 7, max_items = 7)]
    pub gamma: [f64; 7],
    /// Variance per unit time of each component of the Wiener noise (sigma = sqrt of it).
    pub process_noise_variance: f64,
    /// x(0).
    #[schema(min_items = 8, max_items = 8)]
    pub initial_state: [f64; N],
    /// The constant target x_d.
    #[schema(min_items = 8, max_items = 8)]
    pub target: [f64; N],
    /// Control period in seconds.
    pub dt: f64,
    /// Euler–Maruyama substeps per control period.
    pub substeps: usize,
    /// Episode length in seconds.
    pub horizon: f64,
    /// Bound on each action component, |u_i| <= action_limit.
    pub action_limit: f64,
    /// `clip` or `reject` actions outside the bound.
    pub action_bounds: ActionBounds,
    /// The episode terminates as diverged when some |x_i| would exceed this.
    pub divergence_bound: f64,
    /// How the reward charges the error: `squared` (-|e|^2 dt) or `absolute` (-|e|_1 dt).
    pub error_cost: ErrorCost,
    /// Weight rho of the action term in the reward -(c(e) + rho |u/u_max|^2) dt.
    pub action_cost: f64,
    /// Parameter error: the true gamma_i are gamma_i times a factor, one per component (a
    /// number, or `[low, high]` drawn at every reset); the model keeps the nominal gamma.
    pub gamma_scale: Parameter,
    /// Parameter error: the plant applies each action component times a factor (drawn as
    /// `gamma_scale`); the model's input gain stays 1.
    pub input_gain: Parameter,
}

impl Default for Hyperchaos8dConfig {
    fn default() -> Self {
        Self {
            gamma: [10.0, 76.0, 3.0, 0.2, 0.1, 0.1, 0.2],
            process_noise_variance: 0.1,
            initial_state: [-1.1, -1.4, 1.7, 0.8, 1.45, -1.6, -1.8, 1.34],
            target: [1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0],
            dt: 0.01,
            substeps: 10,
            horizon: 10.0,
            action_limit: 100.0,
            action_bounds: ActionBounds::Clip,
            divergence_bound: 1e4,
            error_cost: ErrorCost::Squared,
            action_cost: 0.01,
            gamma_scale: Parameter::default(),
            input_gain: Parameter::default(),
        }
    }
}

impl Hyperchaos8dConfig {
    /// The IAE floor of a controller that acts once per control period (DESIGN §6): the
    /// noise of one period, which no such controller sees before it acts, left on every
    /// component for the whole horizon, `N · T · E|N(0, σ² dt)| = N T sqrt(2 σ² dt / π)`.
    pub fn one_period_noise_iae(&self) -> f64 {
        N as f64
            * self.horizon
            * (2.0 * self.process_noise_variance * self.dt / std::f64::consts::PI).sqrt()
    }

    /// Checks every field, naming the first bad one.
    pub fn validate(&self) -> Result<()> {
        let bad = |field: &str, why: &str| Err(Error::Config(format!("{field}: {why}")));
        let all_finite = self
            .gamma
            .iter()
            .chain(&self.initial_state)
            .chain(&self.target)
            .all(|v| v.is_finite());
        if !all_finite {
            return bad("gamma/initial_state/target", "must be finite");
        }
        check_timing(self.dt, self.substeps, self.horizon)?;
        if !(self.process_noise_variance.is_finite() && self.process_noise_variance >= 0.0) {
            return bad("process_noise_variance", "must be >= 0");
        }
        if !(self.action_limit.is_finite() && self.action_limit > 0.0) {
            return bad("action_limit", "must be > 0");
        }
        // Up to 1e150 so that squared errors, and so rewards, stay finite.
        if !(self.divergence_bound > 0.0 && self.divergence_bound <= 1e150) {
            return bad("divergence_bound", "must be in (0, 1e150]");
        }
        if !within_bound(&self.initial_state, self.divergence_bound) {
            return bad("initial_state", "lies beyond divergence_bound");
        }
        if !within_bound(&self.target, self.divergence_bound) {
            return bad("target", "lies beyond divergence_bound");
        }
        // Bounded so that the action term of the reward stays finite.
        if !(self.action_cost.is_finite() && (0.0..=1e6).contains(&self.action_cost)) {
            return bad("action_cost", "must be in [0, 1e6]");
        }
        self.gamma_scale.validate_factor("gamma_scale")?;
        self.input_gain.validate_factor("input_gain")
    }

    /// The parameter-error keys that are not nominal.
    pub fn unmodelled(&self) -> Vec<String> {
        [
            ("gamma_scale", &self.gamma_scale),
            ("input_gain", &self.input_gain),
        ]
        .into_iter()
        .filter(|(_, factor)| !factor.is_always(1.0))
        .map(|(key, _)| key.to_string())
        .collect()
    }

    /// Control steps per episode.
    pub fn max_steps(&self) -> usize {
        (self.horizon / self.dt).round() as usize
    }
}

/// The analytic model: the physical drift f(x) and, through [`Dynamics`], the error SDE
/// `de = -(f(x_d - e) + u) dt - sigma dW`.
#[derive(Clone, Debug, PartialEq)]
pub struct Hyperchaos8dModel {
    gamma: [f64; 7],
    input_gain: [f64; N],
    target: [f64; N],
    sigma: f64,
    /// The parameter-error keys in which the plant differs from this model.
    parameter_error: Vec<String>,
}

impl Hyperchaos8dModel {
    /// The model of a plant with this config: its nominal parameters.
    pub fn new(config: &Hyperchaos8dConfig) -> Self {
        Self {
            gamma: config.gamma,
            input_gain: [1.0; N],
            target: config.target,
            sigma: config.process_noise_variance.sqrt(),
            parameter_error: config.unmodelled(),
        }
    }

    /// This model with its gamma and input gain scaled by these factors, component by component
    /// (a randomized episode's true plant).
    pub fn scaled(&self, gamma_factors: &[f64; 7], gain_factors: &[f64; N]) -> Self {
        Self {
            gamma: std::array::from_fn(|i| self.gamma[i] * gamma_factors[i]),
            input_gain: std::array::from_fn(|i| self.input_gain[i] * gain_factors[i]),
            parameter_error: Vec::new(),
            ..self.clone()
        }
    }

    /// The parameters a randomized plant reports: gamma and the input gain.
    fn parameters(&self) -> std::collections::BTreeMap<String, Vec<f64>> {
        [
            ("gamma".to_string(), self.gamma.to_vec()),
            ("input_gain".to_string(), self.input_gain.to_vec()),
        ]
        .into()
    }

    /// The uncontrolled drift f(x) of the paper's equations (the control enters additively).
    #[inline]
    pub fn physical_drift(&self, x: &[f64; N]) -> [f64; N] {
        let g = &self.gamma;
        let [x1, x2, x3, x4, x5, x6, x7, x8] = *x;
        [
            g[0] * (x2 - x1) + x4,
            g[1] * x1 - x1 * x3 + x4,
            x1 * x2 - x3 - x4 + x7,
            -g[2] * (x1 + x2) + x5,
            -x2 - g[3] * x4 + x6,
            -g[4] * (x1 + x5) + g[3] * x7,
            -g[5] * (x1 + x6 - x8),
            -g[6] * x7,
        ]
    }

    /// The Jacobian df/dx at x.
    pub fn physical_jacobian(&self, x: &[f64; N]) -> DMatrix<f64> {
        let g = &self.gamma;
        let [x1, x2, x3, ..] = *x;
        #[rustfmt::skip]
        let rows = [
            -g[0],     g[0], 0.0, 1.0,   0.0,   0.0,  0.0,  0.0,
            g[1] - x3, 0.0,  -x1, 1.0,   0.0,   0.0,  0.0,  0.0,
            x2,        x1,   -1.0, -1.0, 0.0,   0.0,  1.0,  0.0,
            -g[2],     -g[2], 0.0, 0.0,  1.0,   0.0,  0.0,  0.0,
            0.0,       -1.0, 0.0, -g[3], 0.0,   1.0,  0.0,  0.0,
            -g[4],     0.0,  0.0, 0.0,   -g[4], 0.0,  g[3], 0.0,
            -g[5],     0.0,  0.0, 0.0,   0.0,   -g[5], 0.0, g[5],
            0.0,       0.0,  0.0, 0.0,   0.0,   0.0,  -g[6], 0.0,
        ];
        DMatrix::from_row_slice(N, N, &rows)
    }

    /// The diffusion scale sigma (the noise is sigma·I).
    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// The physical state of an error state, x = x_d - e.
    fn state_of(&self, e: &[f64]) -> [f64; N] {
        std::array::from_fn(|i| self.target[i] - e[i])
    }
}

impl Dynamics for Hyperchaos8dModel {
    fn state_dim(&self) -> usize {
        N
    }
    fn unmodelled(&self) -> Vec<String> {
        crate::plant::randomization::unmodelled_lines(&self.parameter_error)
    }
    fn action_dim(&self) -> usize {
        N
    }
    fn noise_dim(&self) -> usize {
        N
    }

    fn drift(&self, _t: f64, e: &[f64], u: &[f64]) -> Result<DVector<f64>> {
        self.check_point(e, u)?;
        let f = self.physical_drift(&self.state_of(e));
        Ok(DVector::from_fn(N, |i, _| {
            -(f[i] + self.input_gain[i] * u[i])
        }))
    }

    fn diffusion(&self, _t: f64, e: &[f64], u: &[f64]) -> Result<DMatrix<f64>> {
        self.check_point(e, u)?;
        Ok(DMatrix::from_diagonal_element(N, N, -self.sigma))
    }

    fn as_any(&self) -> &dyn std::any::Any {
        self
    }

    fn error_state(&self, _t: f64, state: &[f64]) -> Option<Vec<f64>> {
        (state.len() == N).then(|| (0..N).map(|i| self.target[i] - state[i]).collect())
    }

    fn observed_error(&self, observation: &[f64]) -> Option<Vec<f64>> {
        // The observation is e itself.
        observation.get(..N).map(<[f64]>::to_vec)
    }

    fn jacobians(&self, _t: f64, e: &[f64], u: &[f64]) -> Result<(DMatrix<f64>, DMatrix<f64>)> {
        self.check_point(e, u)?;
        // de/dt = -f(x_d - e) - G u: d/de = +J(x), d/du = -G (G the input gain, I nominally).
        Ok((
            self.physical_jacobian(&self.state_of(e)),
            self.input_matrix(0.0, e, u)?,
        ))
    }

    /// -G, without the drift's Jacobian that [`Dynamics::jacobians`] also forms.
    fn input_matrix(&self, _t: f64, e: &[f64], u: &[f64]) -> Result<DMatrix<f64>> {
        self.check_point(e, u)?;
        Ok(-DMatrix::from_diagonal(&DVector::from_column_slice(
            &self.input_gain,
        )))
    }
}

/// The `hyperchaos8d` plant.
#[derive(Clone, Debug)]
pub struct Hyperchaos8d {
    config: Hyperchaos8dConfig,
    spec: PlantSpec,
    /// The nominal model, as controllers see it.
    model: Arc<Hyperchaos8dModel>,
    /// This episode's true plant: the model with the drawn parameters.
    truth: Arc<Hyperchaos8dModel>,
    x: [f64; N],
    episode: Episode,
    noise: GaussianStream,
    draws: ParameterDraws,
    last_action: Option<[f64; N]>,
    action_clipped: bool,
    diverged: bool,
}

impl Hyperchaos8d {
    /// A plant with this config (validated); call [`Plant::reset`] before stepping.
    pub fn new(config: Hyperchaos8dConfig) -> Result<Self> {
        config.validate()?;
        let sigma = config.process_noise_variance.sqrt();
        let spec = PlantSpec {
            id: ID.into(),
            description: DESCRIPTION.into(),
            observation_space: BoxSpace::uniform(N, f64::NEG_INFINITY, f64::INFINITY),
            action_space: BoxSpace::uniform(N, -config.action_limit, config.action_limit),
            state_dim: N,
            dt: config.dt,
            substeps: config.substeps,
            horizon: config.horizon,
            max_steps: config.max_steps(),
            action_bounds: config.action_bounds,
            noise: vec![NoiseSource {
                name: "process".into(),
                description: "additive Wiener noise sigma·dW on every state; scale = sigma".into(),
                scale: sigma,
            }],
            unmodelled: config.unmodelled(),
        };
        let model = Arc::new(Hyperchaos8dModel::new(&config));
        Ok(Self {
            truth: model.clone(),
            model,
            x: config.initial_state,
            episode: Episode::default(),
            noise: GaussianStream::new(0, StreamId::Process),
            draws: ParameterDraws::new(0),
            last_action: None,
            action_clipped: false,
            diverged: false,
            spec,
            config,
        })
    }

    /// The plant's config.
    pub fn config(&self) -> &Hyperchaos8dConfig {
        &self.config
    }

    fn error(&self) -> Vec<f64> {
        (0..N).map(|i| self.config.target[i] - self.x[i]).collect()
    }

    fn current_info(&self) -> StepInfo {
        StepInfo {
            time: self.episode.step as f64 * self.config.dt,
            step: self.episode.step,
            state: self.x.to_vec(),
            reference: self.config.target.to_vec(),
            error: self.error(),
            applied_action: self.last_action.map(|u| u.to_vec()),
            action_clipped: self.action_clipped,
            disturbance_active: false,
            diverged: self.diverged,
            episode_seed: self.episode.seed,
            contacts: None,
            parameters: (!self.spec.unmodelled.is_empty()).then(|| self.truth.parameters()),
        }
    }

    /// Integrates one control period with the action held; returns false if the state left the
    /// divergence bound, in which case `x` is the last substep state within it.
    fn integrate(&mut self, u: &[f64; N]) -> bool {
        let h = self.config.dt / self.config.substeps as f64;
        let noise_scale = (self.config.process_noise_variance * h).sqrt();
        let truth = &*self.truth;
        let drift = |x: &[f64; N]| {
            let f = truth.physical_drift(x);
            std::array::from_fn(|i| f[i] + truth.input_gain[i] * u[i])
        };
        for _ in 0..self.config.substeps {
            let increment: [f64; N] = if noise_scale > 0.0 {
                std::array::from_fn(|_| noise_scale * self.noise.standard_normal())
            } else {
                [0.0; N]
            };
            let before = self.x;
            euler_maruyama_step(&mut self.x, h, drift, &increment);
            if !within_bound(&self.x, self.config.divergence_bound) {
                self.x = before;
                return false;
            }
        }
        true
    }
}

impl Plant for Hyperchaos8d {
    fn spec(&self) -> &PlantSpec {
        &self.spec
    }

    fn reset(&mut self, seed: Option<u64>, options: &ResetOptions) -> Result<Reset> {
        let x0 = match &options.initial_state {
            Some(x0) => {
                check_vector("initial_state", x0, N)?;
                if !within_bound(x0, self.config.divergence_bound) {
                    return Err(Error::InitialState("lies beyond divergence_bound".into()));
                }
                std::array::from_fn(|i| x0[i])
            }
            None => self.config.initial_state,
        };
        if let Some(seed) = self.episode.begin(seed) {
            self.noise = GaussianStream::new(seed, StreamId::Process);
            self.draws = ParameterDraws::new(seed);
        }
        if let Some(parameter_seed) = options.parameter_seed {
            self.draws = ParameterDraws::new(parameter_seed);
        }
        let gamma_factors = self.draws.values(&self.config.gamma_scale);
        let gain_factors = self.draws.values(&self.config.input_gain);
        self.truth = Arc::new(self.model.scaled(&gamma_factors, &gain_factors));
        self.x = x0;
        self.last_action = None;
        self.action_clipped = false;
        self.diverged = false;
        Ok(Reset {
            observation: self.error(),
            info: self.current_info(),
        })
    }

    fn step(&mut self, action: &[f64]) -> Result<Step> {
        self.episode.check_running()?;
        let (applied, clipped) = apply_action_bounds(&self.spec, action)?;
        let u: [f64; N] = std::array::from_fn(|i| applied[i]);
        let stayed = self.integrate(&u);
        let (terminated, truncated) = self.episode.end_step(!stayed, self.spec.max_steps);
        self.last_action = Some(u);
        self.action_clipped = clipped;
        self.diverged = !stayed;

        let error = self.error();
        let high = &self.spec.action_space.high;
        let reward = tracking_reward(
            &error,
            self.config.error_cost,
            &u,
            high,
            self.config.action_cost,
            self.config.dt,
        );
        Ok(Step {
            observation: error,
            reward,
            terminated,
            truncated,
            info: self.current_info(),
        })
    }

    fn info(&self) -> Result<StepInfo> {
        self.episode.check_started()?;
        Ok(self.current_info())
    }

    fn dynamics(&self) -> Arc<dyn Dynamics> {
        self.model.clone()
    }

    fn true_dynamics(&self) -> Arc<dyn Dynamics> {
        self.truth.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn holding_action_is_an_equilibrium_at_the_target() {
        // u = -f(x_d) = [-1, -76, 1, 6, 1.2, 0.1, 0.1, 0] (DESIGN §3) keeps x_d fixed without noise.
        let config = Hyperchaos8dConfig {
            process_noise_variance: 0.0,
            ..Default::default()
        };
        let mut plant = Hyperchaos8d::new(config.clone()).unwrap();
        let options = ResetOptions {
            initial_state: Some(config.target.to_vec()),
            ..ResetOptions::default()
        };
        plant.reset(Some(0), &options).unwrap();
        let hold = [-1.0, -76.0, 1.0, 6.0, 1.2, 0.1, 0.1, 0.0];
        for _ in 0..100 {
            let step = plant.step(&hold).unwrap();
            assert!(
                step.observation.iter().all(|e| e.abs() < 1e-12),
                "{:?}",
                step.observation
            );
        }
    }

    /// Observations and rewards of `plant` from a reset with `seed` under `actions`.
    fn trajectory(
        plant: &mut Hyperchaos8d,
        seed: u64,
        actions: &[[f64; N]],
    ) -> Vec<(Vec<f64>, f64)> {
        plant.reset(Some(seed), &ResetOptions::default()).unwrap();
        actions
            .iter()
            .map(|u| {
                let step = plant.step(u).unwrap();
                (step.observation, step.reward)
            })
            .collect()
    }

    #[test]
    fn a_drawn_parameter_is_the_one_applied_and_the_noise_is_unchanged() {
        let actions: Vec<[f64; N]> = (0..50)
            .map(|k| std::array::from_fn(|i| 20.0 * ((k * N + i) as f64 * 0.37).sin()))
            .collect();
        // gamma drawn: the episode is, bit for bit, that of a nominal plant whose gamma is the
        // drawn one, with the same process noise (the draws have a stream of their own).
        let randomized = Hyperchaos8dConfig {
            gamma_scale: Parameter::Drawn([0.8, 1.2]),
            ..Default::default()
        };
        let mut plant = Hyperchaos8d::new(randomized).unwrap();
        assert_eq!(plant.spec().unmodelled, ["gamma_scale"]);
        let reset = plant.reset(Some(5), &ResetOptions::default()).unwrap();
        let drawn = reset.info.parameters.clone().unwrap();
        let gamma: [f64; 7] = drawn["gamma"].clone().try_into().unwrap();
        assert_ne!(gamma, Hyperchaos8dConfig::default().gamma);
        assert_eq!(drawn["input_gain"], [1.0; N]);
        let mut twin = Hyperchaos8d::new(Hyperchaos8dConfig {
            gamma,
            ..Default::default()
        })
        .unwrap();
        assert_eq!(
            trajectory(&mut plant, 5, &actions),
            trajectory(&mut twin, 5, &actions)
        );
        // The plant's own model stays nominal; its true one has the drawn gamma.
        let (e, u) = ([0.1; N], [0.0; N]);
        let nominal = Hyperchaos8dModel::new(&Hyperchaos8dConfig::default());
        assert_eq!(
            plant.dynamics().drift(0.0, &e, &u).unwrap(),
            nominal.drift(0.0, &e, &u).unwrap()
        );
        assert_eq!(
            plant.true_dynamics().drift(0.0, &e, &u).unwrap(),
            twin.dynamics().drift(0.0, &e, &u).unwrap()
        );
        // The input gain drawn: the plant applies g u, as a nominal plant given g u does.
        let mut plant = Hyperchaos8d::new(Hyperchaos8dConfig {
            input_gain: Parameter::Drawn([0.5, 1.0]),
            ..Default::default()
        })
        .unwrap();
        let reset = plant.reset(Some(9), &ResetOptions::default()).unwrap();
        let gain = reset.info.parameters.unwrap()["input_gain"].clone();
        assert!(gain.iter().all(|g| (0.5..1.0).contains(g)), "{gain:?}");
        let scaled: Vec<[f64; N]> = actions
            .iter()
            .map(|u| std::array::from_fn(|i| gain[i] * u[i]))
            .collect();
        let mut nominal_plant = Hyperchaos8d::new(Hyperchaos8dConfig::default()).unwrap();
        let ours = trajectory(&mut plant, 9, &actions);
        let theirs = trajectory(&mut nominal_plant, 9, &scaled);
        // Observations equal bit for bit; the reward charges the action asked for, not g u.
        assert!(ours.iter().zip(&theirs).all(|(a, b)| a.0 == b.0));
    }

    #[test]
    fn draws_replay_by_seed_continue_without_one_and_a_point_range_changes_nothing() {
        let config = Hyperchaos8dConfig {
            gamma_scale: Parameter::Drawn([0.5, 1.5]),
            input_gain: Parameter::Drawn([0.9, 1.1]),
            ..Default::default()
        };
        let mut plant = Hyperchaos8d::new(config.clone()).unwrap();
        let parameters = |plant: &mut Hyperchaos8d, seed| {
            plant
                .reset(seed, &ResetOptions::default())
                .unwrap()
                .info
                .parameters
                .unwrap()
        };
        let first = parameters(&mut plant, Some(3));
        let next = parameters(&mut plant, None);
        assert_ne!(
            first, next,
            "a reset without a seed draws the stream's next values"
        );
        assert_eq!(parameters(&mut plant, Some(3)), first);
        assert_eq!(
            plant.info().unwrap().parameters.unwrap(),
            first,
            "GET /state reports them"
        );
        let other = Hyperchaos8d::new(config)
            .unwrap()
            .reset(Some(4), &ResetOptions::default());
        assert_ne!(other.unwrap().info.parameters.unwrap(), first);
        // [1, 1] is the nominal plant, bit for bit: same spec, infos and trajectory.
        let point = Hyperchaos8dConfig {
            gamma_scale: Parameter::Drawn([1.0, 1.0]),
            input_gain: Parameter::Drawn([1.0, 1.0]),
            ..Default::default()
        };
        let mut point = Hyperchaos8d::new(point).unwrap();
        let mut nominal = Hyperchaos8d::new(Hyperchaos8dConfig::default()).unwrap();
        assert_eq!(point.spec(), nominal.spec());
        let actions = vec![[3.0; N]; 30];
        assert_eq!(
            trajectory(&mut point, 2, &actions),
            trajectory(&mut nominal, 2, &actions)
        );
        assert_eq!(point.info().unwrap(), nominal.info().unwrap());
        // Bad factors are refused by name.
        let inverted = Hyperchaos8dConfig {
            input_gain: Parameter::Drawn([1.2, 0.8]),
            ..Default::default()
        };
        let err = Hyperchaos8d::new(inverted).unwrap_err().to_string();
        assert!(
            err.contains("input_gain") && err.contains("low <= high"),
            "{err}"
        );
    }

    #[test]
    fn error_model_jacobian_matches_finite_differences() {
        let model = Hyperchaos8dModel::new(&Hyperchaos8dConfig::default());
        let e = [0.3, -0.2, 0.5, 0.1, -0.4, 0.2, 0.7, -0.1];
        let u = [1.0; N];
        let (a, b) = model.jacobians(0.0, &e, &u).unwrap();
        let step = 1e-6;
        for j in 0..N {
            let mut plus = e;
            let mut minus = e;
            plus[j] += step;
            minus[j] -= step;
            let column = (model.drift(0.0, &plus, &u).unwrap()
                - model.drift(0.0, &minus, &u).unwrap())
                / (2.0 * step);
            assert!((column - a.column(j)).amax() < 1e-7, "column {j}");
        }
        assert_eq!(b, -DMatrix::identity(N, N));
        assert_eq!(model.input_matrix(0.0, &e, &u).unwrap(), b);
        // The closed form checks its point as the Jacobians do.
        assert!(model.input_matrix(0.0, &e, &[f64::NAN; N]).is_err());
    }

    #[test]
    fn bad_configs_are_refused_with_the_field_named() {
        let config = Hyperchaos8dConfig {
            substeps: 0,
            ..Default::default()
        };
        let err = Hyperchaos8d::new(config).unwrap_err();
        assert!(err.to_string().contains("substeps"), "{err}");
        let config = Hyperchaos8dConfig {
            dt: f64::NAN,
            ..Default::default()
        };
        assert!(
            Hyperchaos8d::new(config)
                .unwrap_err()
                .to_string()
                .contains("dt")
        );
    }

    #[test]
    fn the_one_period_noise_floor_is_design_s_two_point_zero_two() {
        // DESIGN §6 states 2.02 for the plant file's sigma^2 = 0.1, dt = 0.01, T = 10.
        let config = Hyperchaos8dConfig::default();
        assert!((config.one_period_noise_iae() - 2.0185).abs() < 1e-4);
        let noisier = Hyperchaos8dConfig {
            process_noise_variance: 0.4,
            ..config.clone()
        };
        let ratio = noisier.one_period_noise_iae() / config.one_period_noise_iae();
        assert!((ratio - 2.0).abs() < 1e-12, "the floor grows with sigma");
    }
}
