//! Every algorithm must learn: on a 1-D open-loop-unstable linear plant, `x' = x + u`, each
//! agent's greedy policy after a few thousand env steps must hold the state near 0, where doing
//! nothing lets it grow e^2 ~ 7.4-fold per episode. A wrong update rule (a sign, a detached
//! gradient, a frozen layer) fails here, however deterministic it is.
//!
//! MTLHRL is tested with `policy_base = "none"`: its default residual policy starts at the
//! plant's reference law, which already stabilizes this plant, so only the plain form tests
//! that it learns.

use std::sync::Arc;

use mtlhrl::Result;
use mtlhrl::control::ControllerConfig;
use mtlhrl::learn::agent::Algo;
use mtlhrl::learn::agent::{Agent, explore_step};
use mtlhrl::learn::{ddpg::DDPG, mtlhrl::MTLHRL, ppo::PPO, sac::SAC};
use mtlhrl::model::Dynamics;
use mtlhrl::plant::episode::Episode;
use mtlhrl::plant::noise::{GaussianStream, StreamId};
use mtlhrl::plant::{
    ActionBounds, BoxSpace, Plant, PlantSpec, Reset, ResetOptions, Step, StepInfo,
    apply_action_bounds,
};
use nalgebra::{DMatrix, DVector};

const DT: f64 = 0.05;
const STEPS: usize = 40;
const LIMIT: f64 = 2.0;
/// |x| beyond this ends the episode as diverged.
const BOUND: f64 = 20.0;

/// `x' = x + u` in the error coordinates `e = -x`: `e' = e - u`.
struct UnstableModel;

impl Dynamics for UnstableModel {
    fn state_dim(&self) -> usize {
        1
    }
    fn action_dim(&self) -> usize {
        1
    }
    fn noise_dim(&self) -> usize {
        0
    }
    fn drift(&self, _t: f64, e: &[f64], u: &[f64]) -> Result<DVector<f64>> {
        Ok(DVector::from_vec(vec![e[0] - u[0]]))
    }
    fn diffusion(&self, _t: f64, _e: &[f64], _u: &[f64]) -> Result<DMatrix<f64>> {
        Ok(DMatrix::zeros(1, 0))
    }
    fn jacobians(&self, _t: f64, _e: &[f64], _u: &[f64]) -> Result<(DMatrix<f64>, DMatrix<f64>)> {
        Ok((
            DMatrix::from_element(1, 1, 1.0),
            DMatrix::from_element(1, 1, -1.0),
        ))
    }
    fn observed_error(&self, observation: &[f64]) -> Option<Vec<f64>> {
        observation.first().map(|x| vec![-x])
    }
    fn error_state(&self, _t: f64, state: &[f64]) -> Option<Vec<f64>> {
        state.first().map(|x| vec![-x])
    }
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
}

/// The plant: explicit Euler on the control period, x0 uniform in [-1.5, 1.5] from the seed,
/// reward `-(x^2 + 0.01 u^2) dt`, 40 steps.
struct Unstable {
    spec: PlantSpec,
    episode: Episode,
    initial: GaussianStream,
    x: f64,
    last_action: Option<Vec<f64>>,
}

impl Unstable {
    fn new() -> Self {
        Self {
            spec: PlantSpec {
                id: "unstable1d".into(),
                description: "x' = x + u".into(),
                observation_space: BoxSpace::uniform(1, f64::NEG_INFINITY, f64::INFINITY),
                action_space: BoxSpace::uniform(1, -LIMIT, LIMIT),
                state_dim: 1,
                dt: DT,
                substeps: 1,
                horizon: STEPS as f64 * DT,
                max_steps: STEPS,
                action_bounds: ActionBounds::Clip,
                noise: Vec::new(),
                unmodelled: Vec::new(),
            },
            episode: Episode::default(),
            initial: GaussianStream::new(0, StreamId::InitialState),
            x: 0.0,
            last_action: None,
        }
    }

    fn info(&self) -> StepInfo {
        StepInfo {
            time: self.episode.step as f64 * DT,
            step: self.episode.step,
            state: vec![self.x],
            reference: vec![0.0],
            error: vec![-self.x],
            applied_action: self.last_action.clone(),
            action_clipped: false,
            disturbance_active: false,
            diverged: self.x.abs() > BOUND,
            episode_seed: self.episode.seed,
            contacts: None,
            parameters: None,
        }
    }
}

impl Plant for Unstable {
    fn spec(&self) -> &PlantSpec {
        &self.spec
    }
    fn reset(&mut self, seed: Option<u64>, _options: &ResetOptions) -> Result<Reset> {
        if let Some(seed) = self.episode.begin(seed) {
            self.initial = GaussianStream::new(seed, StreamId::InitialState);
        }
        self.x = self.initial.uniform(-1.5, 1.5);
        self.last_action = None;
        Ok(Reset {
            observation: vec![self.x],
            info: self.info(),
        })
    }
    fn step(&mut self, action: &[f64]) -> Result<Step> {
        self.episode.check_running()?;
        let (applied, _) = apply_action_bounds(&self.spec, action)?;
        let u = applied[0];
        let reward = -(self.x * self.x + 0.01 * u * u) * DT;
        self.x += (self.x + u) * DT;
        let diverged = self.x.abs() > BOUND;
        let (terminated, truncated) = self.episode.end_step(diverged, STEPS);
        self.last_action = Some(applied);
        Ok(Step {
            observation: vec![self.x],
            reward,
            terminated,
            truncated,
            info: self.info(),
        })
    }
    fn info(&self) -> Result<StepInfo> {
        self.episode.check_started()?;
        Ok(Unstable::info(self))
    }
    fn dynamics(&self) -> Arc<dyn Dynamics> {
        Arc::new(UnstableModel)
    }
}

/// Burn's seeded generator is global: agents built on parallel test threads would draw their
/// initial weights in an order that varies from run to run. One at a time, each run is
/// bit-reproducible.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Trains `algo` with `overrides` (its section's keys) for `steps` env steps, then returns the
/// mean |x| of the greedy policy over the last 10 steps of 10 fixed episodes.
fn learned_final_error(algo: Algo, overrides: &str, steps: usize) -> f64 {
    let _serial = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let (agent, mut plant) = trained(algo, overrides, steps);
    let mut policy = agent.policy().unwrap();
    let mut total = 0.0;
    for seed in 0..10 {
        let reset = plant.reset(Some(seed), &ResetOptions::default()).unwrap();
        policy.reset(seed);
        let (mut observation, mut time) = (reset.observation, reset.info.time);
        for k in 0..STEPS {
            let step = plant
                .step(&policy.act(&observation, time).unwrap())
                .unwrap();
            if k >= STEPS - 10 {
                total += step.info.state[0].abs();
            }
            if step.terminated {
                // Diverged: charged as the bound for every remaining counted step.
                total += BOUND * (STEPS - k.max(STEPS - 10)) as f64;
                break;
            }
            (observation, time) = (step.observation, step.info.time);
        }
    }
    total / 100.0
}

/// `algo` with `overrides` trained for `steps` env steps on the unstable plant (callers hold
/// [`ONE_AT_A_TIME`]), with the plant.
fn trained(algo: Algo, overrides: &str, steps: usize) -> (Box<dyn Agent>, Unstable) {
    let table: toml::Table = overrides.parse().unwrap();
    let config = algo.config(&table).unwrap();
    let mut plant = Unstable::new();
    let mut agent: Box<dyn Agent> = config
        .agent(&plant, &ControllerConfig::default(), 7)
        .unwrap();
    let mut episode = 0;
    let mut taken = 0;
    while taken < steps {
        let reset = plant
            .reset(Some(1000 + episode), &ResetOptions::default())
            .unwrap();
        episode += 1;
        let (mut observation, mut time) = (reset.observation, reset.info.time);
        loop {
            let progress = taken as f64 / steps as f64;
            let (step, _) = explore_step(
                agent.as_mut(),
                &mut plant,
                &observation,
                time,
                progress,
                false,
            )
            .unwrap();
            taken += 1;
            if step.terminated || step.truncated {
                break;
            }
            (observation, time) = (step.observation, step.info.time);
        }
    }
    (agent, plant)
}

/// Doing nothing ends episodes at |x0| e^2 (|x0| ~ 0.75 on average: ~5); the LQR-like optimum
/// holds |x| below 0.01 after a second. 0.1 is far from the first and loose on the second,
/// so it tells a policy that learned from one that did not.
const LEARNED: f64 = 0.1;

const SMALL: &str = "actor = { width = 32 }\ncritic = { width = 32 }\nlearning_starts = 200\n";

#[test]
fn sac_stabilizes_an_unstable_linear_plant() {
    let error = learned_final_error(SAC, SMALL, 6000);
    assert!(error < LEARNED, "final |x| {error}");
}

#[test]
fn ddpg_stabilizes_an_unstable_linear_plant() {
    let error = learned_final_error(DDPG, SMALL, 6000);
    assert!(error < LEARNED, "final |x| {error}");
}

#[test]
fn ppo_stabilizes_an_unstable_linear_plant() {
    let config = "rollout_steps = 400\nminibatches = 4\n";
    let error = learned_final_error(PPO, config, 40_000);
    assert!(error < LEARNED, "final |x| {error}");
}

#[test]
fn mtlhrl_stabilizes_an_unstable_linear_plant() {
    let config = format!(
        "{SMALL}policy_base = \"none\"\nbatch_size = 64\npretrain = {{ steps = 200 }}\nlyapunov = {{ features = {{ width = 16 }} }}\n"
    );
    let error = learned_final_error(MTLHRL, &config, 3000);
    assert!(error < LEARNED, "final |x| {error}");
}

#[test]
fn every_baseline_can_start_as_a_residual_on_the_reference_law() {
    // The baselines' warm start (the same as MTLHRL's, for a fair comparison): with
    // `policy_base = "reference"` the output layer starts at zero, so the first greedy policy is
    // the plant's reference controller bit for bit, and exploring moves the action by at most
    // residual_scale half widths around it.
    let _serial = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let controllers = ControllerConfig::default();
    for algo in [SAC, DDPG, PPO] {
        for name in ["hyperchaos8d", "arm5dof"] {
            let table: toml::Table =
                format!("{SMALL_NETS}policy_base = \"reference\"\nresidual_scale = 0.1\n")
                    .parse()
                    .unwrap();
            let config = algo.config(&table).unwrap();
            let mut plant = mtlhrl::plant::build_plant(name, &toml::Table::new()).unwrap();
            let mut agent = config.agent(plant.as_ref(), &controllers, 3).unwrap();
            let mut policy = agent.policy().unwrap();
            let mut reference =
                mtlhrl::control::build_controller("reference", plant.as_ref(), &controllers)
                    .unwrap();
            let space = plant.spec().action_space.clone();
            let reset = plant.reset(Some(4), &ResetOptions::default()).unwrap();
            let (mut observation, mut time) = (reset.observation, reset.info.time);
            for _ in 0..30 {
                let base = reference.act(&observation, time).unwrap();
                let action = policy.act(&observation, time).unwrap();
                assert_eq!(action, base, "{algo:?} on {name}: greedy = reference");
                let explored = agent.act(&observation, time, true).unwrap();
                for k in 0..base.len() {
                    let half_width = 0.5 * (space.high[k] - space.low[k]);
                    assert!(
                        (explored[k] - base[k]).abs() <= 0.1 * half_width * (1.0 + 1e-12),
                        "{algo:?} on {name}: exploration {} from base {}",
                        explored[k],
                        base[k]
                    );
                }
                let next = plant.step(&action).unwrap();
                (observation, time) = (next.observation, next.info.time);
            }
        }
    }
}

const SMALL_NETS: &str = "actor = { width = 16 }\ncritic = { width = 16 }\n";

#[test]
fn a_residual_penalty_holds_each_baseline_nearer_its_warm_start() {
    // The penalty MTLHRL's warm start has, as a switch of the baselines: trained from the same
    // seed on the reference law, the greedy residual |pi(x) - u_ref(x)| (over x in [-1.5, 1.5])
    // of a heavily penalized agent stays under a tenth of a free one's. Measured: SAC 0.0010
    // against 0.18, DDPG 0.0004 against 0.037, PPO 0.0003 against 0.051.
    let _serial = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    for (algo, extra, steps) in [
        (SAC, SMALL, 2000),
        (DDPG, SMALL, 2000),
        (PPO, "rollout_steps = 400\nminibatches = 4\n", 4000),
    ] {
        let residual = |penalty: f64| {
            let overrides = format!(
                "{extra}policy_base = \"reference\"\nresidual_scale = 0.5\nresidual_penalty = {penalty}\n"
            );
            let (agent, plant) = trained(algo, &overrides, steps);
            let mut policy = agent.policy().unwrap();
            let mut reference = mtlhrl::control::build_controller(
                "reference",
                &plant,
                &ControllerConfig::default(),
            )
            .unwrap();
            (0..=30)
                .map(|k| {
                    let x = [-1.5 + 0.1 * k as f64];
                    (policy.act(&x, 0.0).unwrap()[0] - reference.act(&x, 0.0).unwrap()[0]).abs()
                })
                .sum::<f64>()
                / 31.0
        };
        let (free, penalized) = (residual(0.0), residual(100.0));
        assert!(
            penalized < 0.1 * free,
            "{algo:?}: residual {penalized} with the penalty, {free} without"
        );
    }
}

#[test]
fn a_batch_of_fresh_actions_is_each_rows_own_action_bit_for_bit() {
    // The policy route acts on a batch in one forward pass (`act_fresh`); each row must be the
    // action `reset(0)` then `act` gives it alone, whatever the batch around it: the actor's
    // matrix products at 1 and at 37 rows, and a base law with state (the arm's reference
    // filters the error, as its training defaults have it) started over for every row.
    let _serial = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let mut controllers = ControllerConfig::default();
    controllers.computed_torque.observer.enabled = true;
    for algo in [SAC, DDPG, PPO] {
        for (name, base) in [
            ("hyperchaos8d", "none"),
            ("arm5dof", "none"),
            ("arm5dof", "reference"),
        ] {
            let table: toml::Table = format!("policy_base = \"{base}\"\nresidual_scale = 0.1\n")
                .parse()
                .unwrap();
            let config = algo.config(&table).unwrap();
            let mut plant = mtlhrl::plant::build_plant(name, &toml::Table::new()).unwrap();
            let agent = config.agent(plant.as_ref(), &controllers, 5).unwrap();
            let mut policy = agent.policy().unwrap();
            let (mut rows, mut times) = (vec![], vec![]);
            let reset = plant.reset(Some(9), &ResetOptions::default()).unwrap();
            let (mut observation, mut time) = (reset.observation, reset.info.time);
            for _ in 0..37 {
                rows.push(observation.clone());
                times.push(time);
                let next = plant.step(&plant.spec().action_space.low.clone()).unwrap();
                (observation, time) = (next.observation, next.info.time);
            }
            let together = policy.act_fresh(&rows, &times).unwrap();
            let alone: Vec<Vec<f64>> = rows
                .iter()
                .zip(&times)
                .map(|(row, &t)| {
                    policy.reset(0);
                    policy.act(row, t).unwrap()
                })
                .collect();
            assert_eq!(together, alone, "{algo:?} on {name}, base {base}");
            assert!(
                policy.act_fresh(&rows, &times[1..]).is_err(),
                "one time per row"
            );
        }
    }
}
