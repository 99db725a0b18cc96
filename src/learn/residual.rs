//! The warm start of a policy on the plant's model-based reference law (the paper, after its
//! stability theorem: "warm-start the policy with a linear-quadratic regulator ... and refine"):
//! a residual policy `u = clip(u_ref(o, t) + residual_scale * half_width * y)`, with y in
//! `[-1, 1]^m` the actor's squashed output. With the actor's output layer zero-initialized,
//! y = 0 at the start, so the first greedy policy *is* the reference law, and exploration is
//! the reference plus bounded noise. Without a base it is the plain squashed policy
//! `u = center + half_width * y`.

use std::sync::Arc;

use burn::tensor::Tensor;
use serde::{Deserialize, Serialize};

use crate::control::{Controller, ControllerConfig, build_model_based, clip_to};
use crate::error::{Error, Result};
use crate::learn::policy::ActionScale;
use crate::model::Dynamics;
use crate::plant::{BoxSpace, PlantSpec};

/// What a policy's squashed output is added to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum PolicyBase {
    /// Nothing: the output spans the action box.
    None,
    /// The plant's reference controller (`[controller]` section): the output is a residual.
    Reference,
}

/// The warm-start keys of a policy's config section (flattened into it: `sac.policy_base`,
/// `mtlhrl.residual_scale`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct WarmStart {
    /// What the policy's output is added to: the plant's reference law (a residual policy,
    /// warm-started on it: the first greedy policy is the reference) or nothing.
    pub policy_base: PolicyBase,
    /// With a base: the residual spans this fraction of the action box's half widths.
    pub residual_scale: f64,
    /// Weight of `E|y|^2`, the greedy output's size (the residual's, with a base), in the
    /// actor's loss: 0 lets the critic alone move the residual.
    #[serde(default)]
    pub residual_penalty: f64,
}

impl WarmStart {
    /// No base: the policy spans the whole box (the baselines' default).
    pub const NONE: Self = Self {
        policy_base: PolicyBase::None,
        residual_scale: 0.2,
        residual_penalty: 0.0,
    };

    /// A residual on the reference law spanning a fifth of the box (MTLHRL's default).
    pub const REFERENCE: Self = Self {
        policy_base: PolicyBase::Reference,
        residual_scale: 0.2,
        residual_penalty: 0.0,
    };

    /// Checks the residual's scale and penalty; errors name `section`.
    pub fn validate(&self, section: &str) -> Result<()> {
        if !(self.residual_scale.is_finite() && self.residual_scale > 0.0) {
            return Err(Error::Config(format!(
                "{section}: residual_scale must be > 0"
            )));
        }
        if !(self.residual_penalty.is_finite() && self.residual_penalty >= 0.0) {
            return Err(Error::Config(format!(
                "{section}: residual_penalty must be >= 0"
            )));
        }
        Ok(())
    }

    /// `loss + residual_penalty E|y|^2` over the rows of `greedy`, the actor's greedy outputs
    /// (SAC's and MTLHRL's tanh(mu), DDPG's output, PPO's mean): where the critic's action
    /// gradient is weak the residual stays near 0, the reference law.
    pub fn penalized(&self, loss: Tensor<1>, greedy: Tensor<2>) -> Tensor<1> {
        if self.residual_penalty > 0.0 {
            loss + greedy
                .square()
                .sum_dim(1)
                .mean()
                .mul_scalar(self.residual_penalty)
        } else {
            loss
        }
    }

    /// The action map for `plant`, its base built from `controllers`.
    pub fn action_map(
        &self,
        plant: &dyn crate::plant::Plant,
        controllers: &ControllerConfig,
    ) -> Result<ActionMap> {
        ActionMap::new(
            self.policy_base,
            self.residual_scale,
            plant.dynamics(),
            plant.spec(),
            controllers,
        )
    }
}

/// The map from squashed outputs to actions, with the base law it adds them to.
pub struct ActionMap {
    kind: PolicyBase,
    residual_scale: f64,
    model: Arc<dyn Dynamics>,
    controllers: ControllerConfig,
    base: Option<Box<dyn Controller>>,
    control_period: f64,
    /// The base action of the last [`Self::choose`], until [`Self::take_chosen`].
    chosen: Option<Vec<f64>>,
    space: BoxSpace,
    center: Vec<f64>,
    width: Vec<f64>,
}

impl ActionMap {
    /// The map for actions in `spec`'s action space: `kind`'s base, outputs scaled by
    /// `residual_scale` times the box's half widths when there is a base (by the half widths
    /// alone when not).
    pub fn new(
        kind: PolicyBase,
        residual_scale: f64,
        model: Arc<dyn Dynamics>,
        spec: &PlantSpec,
        controllers: &ControllerConfig,
    ) -> Result<Self> {
        let (space, period) = (&spec.action_space, spec.dt);
        Self::held(kind, residual_scale, model, space, period, controllers)
    }

    /// [`Self::new`] for actions in `space` held for `control_period` seconds.
    fn held(
        kind: PolicyBase,
        residual_scale: f64,
        model: Arc<dyn Dynamics>,
        space: &BoxSpace,
        control_period: f64,
        controllers: &ControllerConfig,
    ) -> Result<Self> {
        let scale = ActionScale::of(space)?;
        WarmStart {
            policy_base: kind,
            residual_scale,
            residual_penalty: 0.0,
        }
        .validate("policy")?;
        let (base, factor) = match kind {
            PolicyBase::None => (None, 1.0),
            PolicyBase::Reference => (
                Some(build_model_based(
                    "reference",
                    model.clone(),
                    space,
                    control_period,
                    controllers,
                )?),
                residual_scale,
            ),
        };
        Ok(Self {
            kind,
            residual_scale,
            model,
            controllers: controllers.clone(),
            base,
            control_period,
            chosen: None,
            space: space.clone(),
            width: scale.half_width.iter().map(|w| factor * w).collect(),
            center: scale.center,
        })
    }

    /// An independent copy (its own base controller), for a greedy policy.
    pub fn try_clone(&self) -> Result<Self> {
        Self::held(
            self.kind,
            self.residual_scale,
            self.model.clone(),
            &self.space,
            self.control_period,
            &self.controllers,
        )
    }

    /// Starts an episode of the base law (a law with state, such as an observer, forgets it).
    pub fn reset(&mut self, seed: u64) {
        if let Some(law) = self.base.as_mut() {
            law.reset(seed);
        }
    }

    /// Whether the outputs are residuals on a base law.
    pub fn is_residual(&self) -> bool {
        self.base.is_some()
    }

    /// The base law's linearized closed loop, where there is a base law that has one.
    pub fn linear_closed_loop(&self) -> Option<nalgebra::DMatrix<f64>> {
        self.base.as_ref()?.linear_closed_loop()
    }

    /// The base action at `observation` and `time`: the reference law's, or the box's center.
    fn base(&mut self, observation: &[f64], time: f64) -> Result<Vec<f64>> {
        match self.base.as_mut() {
            Some(law) => law.act(observation, time),
            None => Ok(self.center.clone()),
        }
    }

    /// Per component, what one unit of squashed output moves the action by.
    pub fn width(&self) -> &[f64] {
        &self.width
    }

    /// The action of squashed output `y` on `base`, clipped into the box.
    pub fn action(&self, base: &[f64], y: &[f64]) -> Vec<f64> {
        let mut u: Vec<f64> = base
            .iter()
            .zip(y)
            .zip(&self.width)
            .map(|((b, y), w)| b + w * y)
            .collect();
        clip_to(&self.space, &mut u);
        u
    }

    /// The action of squashed output `y` on `base`, the base law's last [`Self::base`], as the
    /// plant will be given it: the base law is told ([`Controller::applied`]), so that a law
    /// with state predicts with the residual in, rather than taking it for a disturbance.
    fn apply(&mut self, base: &[f64], y: &[f64]) -> Vec<f64> {
        let action = self.action(base, y);
        if let Some(law) = self.base.as_mut() {
            law.applied(&action);
        }
        action
    }

    /// The action of squashed output `y` at `observation` and `time`, as the plant will be
    /// given it: the base law acts there and is told the action ([`Self::apply`]). Every
    /// online caller goes through this (or [`Self::choose`]), so none can forget to tell it.
    pub fn act(&mut self, observation: &[f64], time: f64, y: &[f64]) -> Result<Vec<f64>> {
        let base = self.base(observation, time)?;
        Ok(self.apply(&base, y))
    }

    /// As [`Self::act`], the base kept for the same step's transition ([`Self::take_chosen`]):
    /// the base law is computed once per step.
    pub fn choose(&mut self, observation: &[f64], time: f64, y: &[f64]) -> Result<Vec<f64>> {
        let base = self.base(observation, time)?;
        let action = self.apply(&base, y);
        self.chosen = Some(base);
        Ok(action)
    }

    /// The base of the last [`Self::choose`], once: an agent records only transitions it chose.
    pub fn take_chosen(&mut self) -> Result<Vec<f64>> {
        self.chosen.take().ok_or_else(|| {
            Error::Config("an agent observes only transitions it chose with act".into())
        })
    }

    /// The squashed output (clamped into `[-1, 1]`) that gives `action` on `base`: what the
    /// replay stores of an applied action.
    pub fn squashed(&self, base: &[f64], action: &[f64]) -> Vec<f64> {
        action
            .iter()
            .zip(base)
            .zip(&self.width)
            .map(|((u, b), w)| ((u - b) / w).clamp(-1.0, 1.0))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A residual map on `plant`'s reference law spanning a fifth of the box.
    fn reference_map(plant: &dyn crate::plant::Plant, config: &ControllerConfig) -> ActionMap {
        ActionMap::new(
            PolicyBase::Reference,
            0.2,
            plant.dynamics(),
            plant.spec(),
            config,
        )
        .unwrap()
    }

    #[test]
    fn a_zero_residual_is_the_reference_law_and_outputs_round_trip() {
        let plant = crate::plant::build_plant("hyperchaos8d", &toml::Table::new()).unwrap();
        let space = plant.spec().action_space.clone();
        let config = ControllerConfig::default();
        let mut map = reference_map(plant.as_ref(), &config);
        let mut reference = build_model_based(
            "reference",
            plant.dynamics(),
            &space,
            plant.spec().dt,
            &config,
        )
        .unwrap();
        let observation = [0.3, -1.2, 2.0, 0.1, -0.4, 0.9, 1.5, -2.2];
        let base = map.base(&observation, 0.0).unwrap();
        assert_eq!(
            map.action(&base, &[0.0; 8]),
            reference.act(&observation, 0.0).unwrap(),
            "zero output = the reference, bit for bit"
        );
        let y = [0.5, -0.25, 0.0, 1.0, -1.0, 0.125, 0.75, -0.5];
        let u = map.action(&base, &y);
        let back = map.squashed(&base, &u);
        for (a, b) in back.iter().zip(&y) {
            // Exact up to rounding, unless the box clipped the action.
            assert!(
                (a - b).abs() < 1e-12 || u.iter().any(|u| u.abs() >= 100.0),
                "{a} {b}"
            );
        }
        // A residual moves the action by at most residual_scale of the half width.
        for (u, b) in u.iter().zip(&base) {
            assert!((u - b).abs() <= 0.2 * 100.0 + 1e-9);
        }
        let plain = ActionMap::new(
            PolicyBase::None,
            0.2,
            plant.dynamics(),
            plant.spec(),
            &config,
        )
        .unwrap();
        assert_eq!(plain.width(), &[100.0; 8][..], "no base: the whole box");
    }

    #[test]
    fn act_tells_a_base_law_with_state_the_action_applied() {
        let mut plant = crate::plant::build_plant("arm5dof", &toml::Table::new()).unwrap();
        let space = plant.spec().action_space.clone();
        let mut config = ControllerConfig::default();
        config.computed_torque.observer.enabled = true;
        let mut map = reference_map(plant.as_ref(), &config);
        let dt = plant.spec().dt;
        let law = || build_model_based("reference", plant.dynamics(), &space, dt, &config).unwrap();
        // The same law told of each applied action by hand, and one never told.
        let (mut told, mut not_told) = (law(), law());
        let y = [0.3, -0.2, 0.1, 0.4, -0.5];
        let mut observation = plant
            .reset(Some(0), &crate::plant::ResetOptions::default())
            .unwrap()
            .observation;
        let mut parted = false;
        for k in 0..50 {
            let time = k as f64 * plant.spec().dt;
            let u = map.act(&observation, time, &y).unwrap();
            let base = told.act(&observation, time).unwrap();
            assert_eq!(u, map.action(&base, &y), "step {k}");
            told.applied(&u);
            parted |= base != not_told.act(&observation, time).unwrap();
            observation = plant.step(&u).unwrap().observation;
        }
        // From the second step on the observer's prediction differs by the residual.
        assert!(parted, "a law never told acts as one told");
    }
}
