//! Controllers that act on a plant's observation: the model-based reference controllers, and
//! the trivial baselines that anchor normalized returns (zero and uniform random actions).

pub mod computed_torque;
pub mod feedback_lqr;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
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

/// The controllers `build_controller` knows, with one line on each.
pub const CONTROLLERS: &[(&str, &str)] = &[
    (
        "reference",
        "the plant's model-based reference: feedback_lqr (fully actuated) or computed_torque (second order)",
    ),
    (
        "feedback_lqr",
        "feedback linearization + LQR on the linearization (hyperchaos8d)",
    ),
    (
        "computed_torque",
        "computed torque with PD error dynamics (arm5dof, arm)",
    ),
    (
        "pd",
        "PD + gravity compensation, inertia-scaled gains (arm5dof, arm; in process)",
    ),
    ("zero", "u = 0 always"),
    (
        "random",
        "actions uniform in the action space (the 0 of normalized returns)",
    ),
];

/// Configs of the controllers, the `[controller]` section of a run config.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ControllerConfig {
    /// Feedback linearization + LQR.
    pub feedback_lqr: feedback_lqr::FeedbackLqrConfig,
    /// Computed torque.
    pub computed_torque: computed_torque::ComputedTorqueConfig,
    /// PD + gravity compensation.
    pub pd: computed_torque::SecondOrderGains,
}

/// Builds the controller `name` for `plant`; `reference` picks the plant's model-based one by
/// the shape of its model.
pub fn build_controller(
    name: &str,
    plant: &dyn Plant,
    config: &ControllerConfig,
) -> Result<Box<dyn Controller>> {
    let space = plant.spec().action_space.clone();
    let model = plant.dynamics();
    match name {
        "reference" | "feedback_lqr" | "computed_torque" => {
            build_model_based(name, model, &space, plant.spec().dt, config)
        }
        "pd" => Ok(Box::new(computed_torque::PdGravity::new(
            model, &space, &config.pd,
        )?)),
        "zero" => Ok(Box::new(Zero { dim: space.dim() })),
        "random" => Ok(Box::new(UniformRandom {
            space,
            stream: GaussianStream::new(0, StreamId::Controller),
        })),
        other => Err(Error::UnknownController {
            name: other.into(),
            plant: plant.spec().id.clone(),
            available: CONTROLLERS
                .iter()
                .map(|(n, _)| *n)
                .collect::<Vec<_>>()
                .join(", "),
        }),
    }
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
