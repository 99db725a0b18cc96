//! `pendulum`: Gymnasium's `Pendulum-v1`, equation for equation, as the learning code's sanity
//! anchor (well-known returns for SAC, DDPG and PPO).
//!
//! ```text
//! thdot' = clip(thdot + (3 g / (2 l) sin th + 3 / (m l^2) u) dt, -8, 8)
//! th'    = th + thdot' dt
//! r      = -(normalize(th)^2 + 0.1 thdot^2 + 0.001 u^2)      (on the state before the step)
//! ```
//! with g = 10, m = l = 1, dt = 0.05, |u| <= 2, observation [cos th, sin th, thdot], initial
//! state uniform in [-pi, pi] x [-1, 1] (from the reset seed), 200 steps, never terminated.
//! `th = 0` is upright; the reported error is `-(normalize(th), thdot)` (reference 0).

use std::f64::consts::PI;
use std::sync::Arc;

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result, check_vector};
use crate::model::Dynamics;
use crate::plant::episode::Episode;
use crate::plant::noise::{GaussianStream, StreamId};
use crate::plant::{
    ActionBounds, BoxSpace, Plant, PlantSpec, Reset, ResetOptions, Step, StepInfo,
    apply_action_bounds,
};

/// Plant id.
pub const ID: &str = "pendulum";
/// One line on the plant.
pub const DESCRIPTION: &str =
    "Gymnasium's Pendulum-v1 (swing-up), the learning code's sanity anchor";

/// The registry entry.
pub const ENTRY: super::PlantEntry = super::PlantEntry {
    id: ID,
    description: DESCRIPTION,
    default_config: include_str!("../../configs/pendulum.toml"),
    training_defaults: None,
    urdf: None,
    path_keys: &[],
    named_files: |_, _| Ok(Vec::new()),
    episode_keys: "max_steps",
    substep_ns: 100.0,
    model_point_ns: 1_000.0,
    cost_scale: |_| 1.0,
    build: |config| Ok(Box::new(Pendulum::new(crate::config::from_table(config)?)?)),
    model: |config| {
        let config: PendulumConfig = crate::config::from_table(config)?;
        config.validate()?;
        Ok(Arc::new(PendulumModel))
    },
    effective_config: |config| {
        let typed: PendulumConfig = crate::config::from_table(config)?;
        typed.validate()?;
        crate::config::to_table(&typed)
    },
    config_schema: crate::config::schema::<PendulumConfig>,
};

/// Gymnasium's constants; only the episode length and bounds handling are configurable.
const G: f64 = 10.0;
const MASS: f64 = 1.0;
const LENGTH: f64 = 1.0;
const DT: f64 = 0.05;
const MAX_SPEED: f64 = 8.0;
const MAX_TORQUE: f64 = 2.0;

/// The plant's parameters; `configs/pendulum.toml` documents each one.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct PendulumConfig {
    /// Episode length in control steps (Gymnasium's TimeLimit: 200).
    pub max_steps: usize,
    /// `clip` (as Gymnasium does) or `reject` actions outside [-2, 2].
    pub action_bounds: ActionBounds,
}

impl Default for PendulumConfig {
    fn default() -> Self {
        Self {
            max_steps: 200,
            action_bounds: ActionBounds::Clip,
        }
    }
}

impl PendulumConfig {
    /// Checks every field.
    pub fn validate(&self) -> Result<()> {
        if self.max_steps == 0 {
            return Err(Error::Config("max_steps: must be at least 1".into()));
        }
        Ok(())
    }
}

/// An angle mapped to [-pi, pi), as Gymnasium's `angle_normalize`.
pub fn angle_normalize(th: f64) -> f64 {
    (th + PI).rem_euclid(2.0 * PI) - PI
}

/// The pendulum's model in error coordinates e = -(th, thdot) (reference: upright at rest):
/// de/dt = -(thdot, 3g/(2l) sin th + 3/(m l^2) u), noise-free. The speed clip of the simulation
/// is not part of the model.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PendulumModel;

impl Dynamics for PendulumModel {
    fn state_dim(&self) -> usize {
        2
    }

    fn action_dim(&self) -> usize {
        1
    }

    fn noise_dim(&self) -> usize {
        0
    }

    fn drift(&self, _t: f64, e: &[f64], u: &[f64]) -> Result<DVector<f64>> {
        self.check_point(e, u)?;
        let (th, thdot) = (-e[0], -e[1]);
        let accel = 3.0 * G / (2.0 * LENGTH) * th.sin() + 3.0 / (MASS * LENGTH * LENGTH) * u[0];
        Ok(DVector::from_vec(vec![-thdot, -accel]))
    }

    fn diffusion(&self, _t: f64, e: &[f64], u: &[f64]) -> Result<DMatrix<f64>> {
        self.check_point(e, u)?;
        Ok(DMatrix::zeros(2, 0))
    }

    fn jacobians(&self, _t: f64, e: &[f64], u: &[f64]) -> Result<(DMatrix<f64>, DMatrix<f64>)> {
        self.check_point(e, u)?;
        // d(-accel)/de0 = -3g/(2l) cos(th) * d(th)/de0 = 3g/(2l) cos(-e0).
        let a = DMatrix::from_row_slice(
            2,
            2,
            &[0.0, 1.0, 3.0 * G / (2.0 * LENGTH) * (-e[0]).cos(), 0.0],
        );
        let b = DMatrix::from_row_slice(2, 1, &[0.0, -3.0 / (MASS * LENGTH * LENGTH)]);
        Ok((a, b))
    }

    fn as_any(&self) -> &dyn std::any::Any {
        self
    }

    fn error_state(&self, _t: f64, state: &[f64]) -> Option<Vec<f64>> {
        // state = (th, thdot), e = -(th, thdot) with th wrapped to [-pi, pi).
        match state {
            [th, thdot] => Some(vec![-angle_normalize(*th), -thdot]),
            _ => None,
        }
    }

    fn observed_error(&self, observation: &[f64]) -> Option<Vec<f64>> {
        // [cos th, sin th, thdot] -> e = -(th, thdot), th in (-pi, pi].
        match observation {
            [c, s, thdot] => Some(vec![-s.atan2(*c), -thdot]),
            _ => None,
        }
    }
}

/// The `pendulum` plant.
#[derive(Clone, Debug)]
pub struct Pendulum {
    spec: PlantSpec,
    /// (th, thdot).
    x: [f64; 2],
    episode: Episode,
    initial: GaussianStream,
    last_action: Option<f64>,
    action_clipped: bool,
}

impl Pendulum {
    /// A plant with this config (validated); call [`Plant::reset`] before stepping.
    pub fn new(config: PendulumConfig) -> Result<Self> {
        config.validate()?;
        let spec = PlantSpec {
            id: ID.into(),
            description: DESCRIPTION.into(),
            observation_space: BoxSpace {
                shape: vec![3],
                low: vec![-1.0, -1.0, -MAX_SPEED],
                high: vec![1.0, 1.0, MAX_SPEED],
                dtype: "float64".into(),
            },
            action_space: BoxSpace::uniform(1, -MAX_TORQUE, MAX_TORQUE),
            state_dim: 2,
            dt: DT,
            substeps: 1,
            horizon: config.max_steps as f64 * DT,
            max_steps: config.max_steps,
            action_bounds: config.action_bounds,
            noise: vec![],
            unmodelled: Vec::new(),
        };
        Ok(Self {
            spec,
            x: [0.0; 2],
            episode: Episode::default(),
            initial: GaussianStream::new(0, StreamId::InitialState),
            last_action: None,
            action_clipped: false,
        })
    }

    fn observation(&self) -> Vec<f64> {
        vec![self.x[0].cos(), self.x[0].sin(), self.x[1]]
    }

    fn current_info(&self) -> StepInfo {
        StepInfo {
            time: self.episode.step as f64 * DT,
            step: self.episode.step,
            state: self.x.to_vec(),
            reference: vec![0.0, 0.0],
            error: vec![-angle_normalize(self.x[0]), -self.x[1]],
            applied_action: self.last_action.map(|u| vec![u]),
            action_clipped: self.action_clipped,
            disturbance_active: false,
            diverged: false,
            episode_seed: self.episode.seed,
            contacts: None,
            parameters: None,
        }
    }
}

impl Plant for Pendulum {
    fn spec(&self) -> &PlantSpec {
        &self.spec
    }

    fn reset(&mut self, seed: Option<u64>, options: &ResetOptions) -> Result<Reset> {
        if let Some(x0) = &options.initial_state {
            check_vector("initial_state", x0, 2)?;
        }
        if let Some(seed) = self.episode.begin(seed) {
            self.initial = GaussianStream::new(seed, StreamId::InitialState);
        }
        self.x = match &options.initial_state {
            Some(x0) => [x0[0], x0[1]],
            None => [
                self.initial.uniform(-PI, PI),
                self.initial.uniform(-1.0, 1.0),
            ],
        };
        self.last_action = None;
        self.action_clipped = false;
        Ok(Reset {
            observation: self.observation(),
            info: self.current_info(),
        })
    }

    fn step(&mut self, action: &[f64]) -> Result<Step> {
        self.episode.check_running()?;
        let (applied, clipped) = apply_action_bounds(&self.spec, action)?;
        let u = applied[0];
        let [th, thdot] = self.x;
        // Gymnasium's order of operations, so the two agree to the last bit.
        let cost = angle_normalize(th).powi(2) + 0.1 * (thdot * thdot) + 0.001 * (u * u);
        let accel = 3.0 * G / (2.0 * LENGTH) * th.sin() + 3.0 / (MASS * LENGTH * LENGTH) * u;
        let new_thdot = (thdot + accel * DT).clamp(-MAX_SPEED, MAX_SPEED);
        self.x = [th + new_thdot * DT, new_thdot];
        let (terminated, truncated) = self.episode.end_step(false, self.spec.max_steps);
        self.last_action = Some(u);
        self.action_clipped = clipped;
        Ok(Step {
            observation: self.observation(),
            reward: -cost,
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
        Arc::new(PendulumModel)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angle_normalize_matches_gymnasium() {
        // Gymnasium: ((x + pi) % (2 pi)) - pi, with Python's floored modulo.
        for (th, want) in [
            (0.0, 0.0),
            (PI, -PI),
            (-PI, -PI),
            (3.0 * PI / 2.0, -PI / 2.0),
        ] {
            assert!((angle_normalize(th) - want).abs() < 1e-12, "{th}");
        }
    }

    #[test]
    fn upright_at_rest_is_an_equilibrium_with_zero_reward() {
        let mut plant = Pendulum::new(PendulumConfig::default()).unwrap();
        let options = ResetOptions {
            initial_state: Some(vec![0.0, 0.0]),
            ..ResetOptions::default()
        };
        plant.reset(Some(0), &options).unwrap();
        let step = plant.step(&[0.0]).unwrap();
        assert_eq!(step.observation, vec![1.0, 0.0, 0.0]);
        assert_eq!(step.reward, 0.0);
    }

    #[test]
    fn episodes_truncate_at_200_steps_and_resets_are_seeded() {
        let mut plant = Pendulum::new(PendulumConfig::default()).unwrap();
        let first = plant.reset(Some(7), &ResetOptions::default()).unwrap();
        let again = plant.reset(Some(7), &ResetOptions::default()).unwrap();
        assert_eq!(first, again);
        let [th, thdot] = [first.info.state[0], first.info.state[1]];
        assert!((-PI..PI).contains(&th) && (-1.0..1.0).contains(&thdot));
        for k in 1..=200 {
            let step = plant.step(&[1.0]).unwrap();
            assert!(!step.terminated);
            assert_eq!(step.truncated, k == 200);
        }
        assert!(plant.step(&[0.0]).is_err());
    }

    #[test]
    fn the_model_is_the_simulation_away_from_the_speed_clip() {
        let model = PendulumModel;
        let (th, thdot, u) = (0.7, -0.4, 1.3);
        let f = model.drift(0.0, &[-th, -thdot], &[u]).unwrap();
        let mut plant = Pendulum::new(PendulumConfig::default()).unwrap();
        let options = ResetOptions {
            initial_state: Some(vec![th, thdot]),
            ..ResetOptions::default()
        };
        plant.reset(Some(0), &options).unwrap();
        let step = plant.step(&[u]).unwrap();
        // Semi-implicit Euler: the speed moves by accel dt exactly.
        let accel = -f[1];
        assert!((step.info.state[1] - (thdot + accel * DT)).abs() < 1e-12);
        let (a, b) = model.jacobians(0.0, &[-th, -thdot], &[u]).unwrap();
        let h = 1e-6;
        let fe = model.drift(0.0, &[-th + h, -thdot], &[u]).unwrap();
        assert!(((fe[1] - f[1]) / h - a[(1, 0)]).abs() < 1e-4);
        assert_eq!(b[(1, 0)], -3.0);
    }
}
