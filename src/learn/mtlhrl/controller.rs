//! The greedy hierarchical policy of a trained MTLHRL agent, as a controller.

use std::sync::Arc;

use crate::control::Controller;
use crate::error::Result;
use crate::learn::normalize::RunningNorm;
use crate::learn::policy::GaussianPolicy;
use crate::learn::residual::ActionMap;
use crate::learn::{batch, cpu, values};
use crate::model::Dynamics;

use super::layout::{EpisodeMemory, Layout, Segment, normalized, observed_error, segment_due};

/// The greedy hierarchical policy: a new high output every T_h steps, the low level every step.
pub struct HierarchicalController {
    pub(super) model: Arc<dyn Dynamics>,
    pub(super) layout: Layout,
    pub(super) actions: ActionMap,
    pub(super) low: GaussianPolicy,
    pub(super) high: Option<GaussianPolicy>,
    pub(super) segment: Option<Segment>,
    /// The low level's held output and the steps it has been held.
    pub(super) held: Option<(Vec<f64>, usize)>,
    pub(super) action_repeat: usize,
    pub(super) observation_norm: Option<RunningNorm>,
    pub(super) memory: EpisodeMemory,
    /// The last step's time, error and action, for the model's error at the next.
    pub(super) last_step: Option<(f64, Vec<f64>, Vec<f64>)>,
}

impl Controller for HierarchicalController {
    fn reset(&mut self, seed: u64) {
        self.segment = None;
        self.held = None;
        self.memory.reset();
        self.last_step = None;
        self.actions.reset(seed);
    }

    fn act(&mut self, plant_observation: &[f64], time: f64) -> Result<Vec<f64>> {
        use crate::learn::off_policy::Actor;
        let l = &self.layout;
        crate::error::check_vector("observation", plant_observation, l.plant_obs_dim)?;
        let e = observed_error(self.model.as_ref(), plant_observation)?;
        let plain = cpu();
        let o = l.obs_dim;
        if let Some((then, last_e, last_u)) = &self.last_step {
            let step = (&last_e[..], &last_u[..], &e[..]);
            self.memory.update(self.model.as_ref(), *then, step)?;
        }
        let observation = &l.observation_input(plant_observation, time, self.memory.inputs());
        let normalized_observation =
            normalized(self.observation_norm.as_ref(), observation.to_vec(), o);
        if let Some(high) = &self.high
            && segment_due(self.segment.as_ref(), self.layout.high_period)
        {
            let x = batch(&normalized_observation, 1, o, &plain);
            let output = values(high.greedy(x))?;
            self.segment = Some(Segment::open(&self.layout, observation, output));
        }
        let low = match self.held.as_mut() {
            Some((low, steps)) if *steps < self.action_repeat => {
                *steps += 1;
                low.clone()
            }
            _ => {
                let mut input = normalized_observation;
                input.extend(self.layout.goal_input(&e, self.segment.as_ref()));
                let low = values(self.low.greedy(batch(&input, 1, input.len(), &plain)))?;
                self.held = Some((low.clone(), 1));
                low
            }
        };
        let high_output = match self.segment.as_mut() {
            Some(segment) => {
                segment.steps += 1;
                segment.output.clone()
            }
            None => Vec::new(),
        };
        let action = self.actions.act(
            plant_observation,
            time,
            &self.layout.compose(&high_output, &low),
        )?;
        if self.memory.inputs().is_empty() {
            return Ok(action);
        }
        self.last_step = Some((time, e, action.clone()));
        Ok(action)
    }

    fn applied(&mut self, action: &[f64]) {
        if let Some((_, _, last)) = self.last_step.as_mut() {
            last.copy_from_slice(action);
        }
    }
}
