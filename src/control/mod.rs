//! Controllers that act on a plant's observation: the model-based reference controllers, and
//! the trivial baselines that anchor normalized returns (zero and uniform random actions).

pub mod computed_torque;
pub mod feedback_lqr;

use std::collections::VecDeque;
use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::model::Dynamics;
use crate::plant::noise::{GaussianStream, StreamId};
use crate::plant::{BoxSpace, Plant};

/// A feedback law from observations to actions.
pub trait Controller: Send {
    /// Starts an episode; `seed` seeds any randomness of the controller itself.
    fn reset(&mut self, seed: u64);
    /// The action for `observation` at time `time`.
    fn act(&mut self, observation: &[f64], time: f64) -> Result<Vec<f64>>;
    /// Told the action the plant was given after the last `act`, where something (a residual
    /// policy) changed it; a law with state that predicts with its own action (the arm's
    /// observer) predicts with this one instead.
    fn applied(&mut self, _action: &[f64]) {}
    /// The error dynamics this law closes, linearized at the target: `de = A_cl e dt` (noise
    /// and the action bounds aside), where the law has it in closed form.
    fn linear_closed_loop(&self) -> Option<nalgebra::DMatrix<f64>> {
        None
    }
    /// Told the model of the plant's true dynamics after each reset, before `reset` (a
    /// randomized plant draws its parameters then): the oracle law rebuilds itself on it, every
    /// other law keeps the model it was built on.
    fn episode_model(&mut self, _truth: Arc<dyn Dynamics>) -> Result<()> {
        Ok(())
    }
    /// The actions for `observations` at `times`, each from a fresh episode's state, as
    /// `reset(0)` then `act` on each row gives them; a law without state overrides it to compute
    /// the rows together.
    fn act_fresh(&mut self, observations: &[Vec<f64>], times: &[f64]) -> Result<Vec<Vec<f64>>> {
        check_times(observations, times)?;
        observations
            .iter()
            .zip(times)
            .map(|(observation, &time)| {
                self.reset(0);
                self.act(observation, time)
            })
            .collect()
    }
}

/// Checks that a batch has one time per observation.
pub fn check_times(observations: &[Vec<f64>], times: &[f64]) -> Result<()> {
    if times.len() != observations.len() {
        return Err(Error::Shape {
            what: "times",
            got: times.len(),
            want: observations.len(),
        });
    }
    Ok(())
}

/// One controller [`build_controller`] knows: the one place to add a controller.
pub struct ControllerEntry {
    /// Its name (`--controller NAME`, the API's `"controller"`).
    pub name: &'static str,
    /// One line on what it is.
    pub description: &'static str,
    /// Builds it for a plant; an error where it does not apply to that plant.
    pub build: fn(&dyn Plant, &ControllerConfig) -> Result<Box<dyn Controller>>,
}

/// Every controller, in the order listings show them.
pub const CONTROLLERS: &[ControllerEntry] = &[
    ControllerEntry {
        name: "reference",
        description: "the plant's model-based reference: feedback_lqr (fully actuated) or computed_torque (second order)",
        build: |plant, config| model_based("reference", plant, config),
    },
    ControllerEntry {
        name: "feedback_lqr",
        description: "feedback linearization + LQR on the linearization (hyperchaos8d)",
        build: |plant, config| model_based("feedback_lqr", plant, config),
    },
    ControllerEntry {
        name: "computed_torque",
        description: "computed torque with PD error dynamics (arm5dof, arm)",
        build: |plant, config| model_based("computed_torque", plant, config),
    },
    ControllerEntry {
        name: "pd",
        description: "PD + gravity compensation, inertia-scaled gains (arm5dof, arm; in process)",
        build: |plant, config| {
            let space = &plant.spec().action_space;
            Ok(Box::new(computed_torque::PdGravity::new(
                plant.dynamics(),
                space,
                &config.pd,
            )?))
        },
    },
    ControllerEntry {
        name: "zero",
        description: "u = 0 always",
        build: |plant, _| {
            Ok(Box::new(Zero {
                dim: plant.spec().action_space.dim(),
            }))
        },
    },
    ControllerEntry {
        name: "random",
        description: "actions uniform in the action space (the 0 of normalized returns)",
        build: |plant, _| {
            Ok(Box::new(UniformRandom {
                space: plant.spec().action_space.clone(),
                stream: GaussianStream::new(0, StreamId::Controller),
            }))
        },
    },
];

/// The model-based controller `name` for `plant`, as [`build_model_based`] builds it.
fn model_based(
    name: &str,
    plant: &dyn Plant,
    config: &ControllerConfig,
) -> Result<Box<dyn Controller>> {
    let spec = plant.spec();
    let model = match config.oracle {
        true => plant.true_dynamics(),
        false => plant.dynamics(),
    };
    let law = build_model_based(name, model.clone(), &spec.action_space, spec.dt, config)?;
    if !config.oracle {
        return Ok(law);
    }
    Ok(Box::new(Oracle {
        name: name.to_string(),
        space: spec.action_space.clone(),
        control_period: spec.dt,
        config: config.clone(),
        truth: model,
        pending: VecDeque::new(),
        law,
    }))
}

/// A model-based law on each episode's true plant (`[controller] oracle = true`): rebuilt at
/// every reset on the parameters the plant drew, the anchor of what the law does with a perfect
/// model of a randomized plant. It acts on the true model's [`Dynamics::oracle_view`] of each
/// observation: on a delayed plant, the state its command will meet (a predictor over the
/// commands still on their way, which it keeps).
struct Oracle {
    name: String,
    space: BoxSpace,
    control_period: f64,
    config: ControllerConfig,
    truth: Arc<dyn Dynamics>,
    /// The commands sent and not yet applied, oldest first.
    pending: VecDeque<Vec<f64>>,
    law: Box<dyn Controller>,
}

impl Controller for Oracle {
    fn reset(&mut self, seed: u64) {
        // The plant's queue starts with no effort.
        let delay = self.truth.command_delay();
        self.pending = std::iter::repeat_n(vec![0.0; self.space.dim()], delay).collect();
        self.law.reset(seed);
    }

    fn act(&mut self, observation: &[f64], time: f64) -> Result<Vec<f64>> {
        let pending = self.pending.make_contiguous();
        let (time, observation) = self.truth.oracle_view(time, observation, pending)?;
        let action = self.law.act(&observation, time)?;
        if !self.pending.is_empty() {
            self.pending.pop_front();
            self.pending.push_back(action.clone());
        }
        Ok(action)
    }

    fn applied(&mut self, action: &[f64]) {
        if let Some(last) = self.pending.back_mut() {
            last.copy_from_slice(action);
        }
        self.law.applied(action);
    }

    fn linear_closed_loop(&self) -> Option<nalgebra::DMatrix<f64>> {
        self.law.linear_closed_loop()
    }

    fn episode_model(&mut self, truth: Arc<dyn Dynamics>) -> Result<()> {
        self.truth = truth.clone();
        self.law = build_model_based(
            &self.name,
            truth,
            &self.space,
            self.control_period,
            &self.config,
        )?;
        Ok(())
    }
}

/// The controllers that apply to `plant` with `config`: those that build for it.
pub fn controllers_for(
    plant: &dyn Plant,
    config: &ControllerConfig,
) -> Vec<&'static ControllerEntry> {
    CONTROLLERS
        .iter()
        .filter(|entry| (entry.build)(plant, config).is_ok())
        .collect()
}

/// Configs of the controllers, the `[controller]` section of a run config.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct ControllerConfig {
    /// Feedback linearization + LQR.
    pub feedback_lqr: feedback_lqr::FeedbackLqrConfig,
    /// Computed torque.
    pub computed_torque: computed_torque::ComputedTorqueConfig,
    /// PD + gravity compensation.
    pub pd: computed_torque::SecondOrderGains,
    /// The model-based laws act on each episode's true plant (its drawn parameters) instead of
    /// the nominal model: the oracle anchor of a randomized plant (evaluations only).
    pub oracle: bool,
}

/// Builds the controller `name` for `plant`; `reference` picks the plant's model-based one by
/// the shape of its model.
pub fn build_controller(
    name: &str,
    plant: &dyn Plant,
    config: &ControllerConfig,
) -> Result<Box<dyn Controller>> {
    let entry = CONTROLLERS
        .iter()
        .find(|entry| entry.name == name)
        .ok_or_else(|| Error::UnknownController {
            name: name.into(),
            plant: plant.spec().id.clone(),
            available: CONTROLLERS
                .iter()
                .map(|entry| entry.name)
                .collect::<Vec<_>>()
                .join(", "),
        })?;
    (entry.build)(plant, config)
}

/// The model-based controller `name` (`reference`, `feedback_lqr` or `computed_torque`) for a
/// plant's `model` with actions clipped into `space` and held for `control_period` seconds:
/// what a learner needs to warm-start on the reference without holding the plant. `reference`
/// picks by the model's shape.
pub fn build_model_based(
    name: &str,
    model: std::sync::Arc<dyn crate::model::Dynamics>,
    space: &BoxSpace,
    control_period: f64,
    config: &ControllerConfig,
) -> Result<Box<dyn Controller>> {
    let name = match name {
        "reference" if model.state_dim() == model.action_dim() => "feedback_lqr",
        "reference" => "computed_torque",
        other => other,
    };
    if name == "feedback_lqr" {
        Ok(Box::new(feedback_lqr::FeedbackLinearizingLqr::new(
            model,
            space,
            control_period,
            &config.feedback_lqr,
        )?))
    } else {
        Ok(Box::new(computed_torque::ComputedTorque::new(
            model,
            space,
            &config.computed_torque,
        )?))
    }
}

/// u = 0.
struct Zero {
    dim: usize,
}

impl Controller for Zero {
    fn reset(&mut self, _seed: u64) {}
    fn act(&mut self, _observation: &[f64], _time: f64) -> Result<Vec<f64>> {
        Ok(vec![0.0; self.dim])
    }
}

/// Uniform random actions; each component from the normal CDF of a draw, so one seeded stream
/// type serves every source of randomness.
struct UniformRandom {
    space: BoxSpace,
    stream: GaussianStream,
}

impl Controller for UniformRandom {
    fn reset(&mut self, seed: u64) {
        // Its own stream of the seed, independent of every plant noise stream.
        self.stream = GaussianStream::new(seed, StreamId::Controller);
    }
    fn act(&mut self, _observation: &[f64], _time: f64) -> Result<Vec<f64>> {
        Ok((0..self.space.dim())
            .map(|i| {
                let p = 0.5 * libm::erfc(-self.stream.standard_normal() / std::f64::consts::SQRT_2);
                self.space.low[i] + p * (self.space.high[i] - self.space.low[i])
            })
            .collect())
    }
}

/// Clips each component of `u` into the space.
pub(crate) fn clip_to(space: &BoxSpace, u: &mut [f64]) {
    for (i, v) in u.iter_mut().enumerate() {
        *v = v.clamp(space.low[i], space.high[i]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_plant_lists_the_controllers_that_build_for_it() {
        let names = |id: &str| -> Vec<&str> {
            let plant = crate::plant::build_plant(id, &toml::Table::new()).unwrap();
            controllers_for(plant.as_ref(), &ControllerConfig::default())
                .into_iter()
                .map(|entry| entry.name)
                .collect()
        };
        // Fully actuated: its feedback linearization; second order: computed torque and PD.
        assert_eq!(
            names("hyperchaos8d"),
            ["reference", "feedback_lqr", "zero", "random"]
        );
        let arm = ["reference", "computed_torque", "pd", "zero", "random"];
        assert_eq!(names("arm5dof"), arm);
        assert_eq!(names("arm"), arm);
        // Every name once, and each one builds by name.
        let mut all: Vec<&str> = CONTROLLERS.iter().map(|e| e.name).collect();
        all.sort();
        all.dedup();
        assert_eq!(all.len(), CONTROLLERS.len());
        let plant = crate::plant::build_plant("arm5dof", &toml::Table::new()).unwrap();
        let err = build_controller("lqg", plant.as_ref(), &ControllerConfig::default())
            .err()
            .unwrap();
        assert!(matches!(err, Error::UnknownController { .. }), "{err}");
    }
}
