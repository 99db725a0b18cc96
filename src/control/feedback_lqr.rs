//! The reference controller of fully actuated plants: exact feedback linearization around an
//! LQR design on the linearization.
//!
//! For error dynamics `de = (f(e, 0) + B u) dt + sigma dW` with B square and invertible (for
//! `hyperchaos8d`, B = -I), let `A = df/de (0)` and K the LQR gain of (A, B). The law
//! `u = B^-1 (A e - f(e, 0)) - K e` cancels the nonlinear part of the drift exactly, leaving the
//! closed loop `de = (A - B K) e dt + sigma dW`: an Ornstein–Uhlenbeck process as long as u stays
//! inside the action bounds (it is clipped to them). The Riccati solution P gives the quadratic
//! Lyapunov function `e^T P e`.
//!
//! The plant holds each action for its control period dt. With a fast mode a continuous design
//! can ask for more than a held action gives (on `hyperchaos8d` at R = 1e-4 the e1 gain is
//! |K11| dt = 1.10, past the deadbeat 0.951 of e1's own mode); the `sampled` design takes K
//! from the discrete Riccati equation of the zero-order-hold discretization of (A, B) over dt
//! instead, with the cost `Σ (e'Qe + u'Ru) dt` so that P keeps the continuous design's scale.

use std::sync::Arc;

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::control::{Controller, clip_to};
use crate::error::{Error, Result};
use crate::linalg::{Lqr, discrete_lqr, lqr, zero_order_hold};
use crate::model::Dynamics;
use crate::plant::BoxSpace;

/// Parameters of the reference controller (`[controller.feedback_lqr]`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct FeedbackLqrConfig {
    /// Q = state_weight · I in the LQR cost.
    pub state_weight: f64,
    /// R = action_weight · I in the LQR cost.
    pub action_weight: f64,
    /// Which Riccati equation gives K: of the continuous (A, B), or of the plant with its
    /// action held for the control period.
    pub design: LqrDesign,
}

/// The time base of the LQR design.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum LqrDesign {
    /// The continuous algebraic Riccati equation of (A, B).
    #[default]
    Continuous,
    /// The discrete one of the zero-order-hold discretization of (A, B) over the control period.
    Sampled,
}

impl Default for FeedbackLqrConfig {
    fn default() -> Self {
        Self {
            state_weight: 1.0,
            action_weight: 0.01,
            design: LqrDesign::Continuous,
        }
    }
}

/// Feedback linearization + LQR; see the module docs.
pub struct FeedbackLinearizingLqr {
    model: Arc<dyn Dynamics>,
    linear_drift: DMatrix<f64>,
    input_matrix: DMatrix<f64>,
    input_inverse: DMatrix<f64>,
    design: Lqr,
    space: BoxSpace,
    zero_action: Vec<f64>,
}

impl FeedbackLinearizingLqr {
    /// Designs the controller for `model` at e = 0, with actions clipped into `space` and held
    /// for `control_period` seconds (which only the `sampled` design uses).
    pub fn new(
        model: Arc<dyn Dynamics>,
        space: &BoxSpace,
        control_period: f64,
        config: &FeedbackLqrConfig,
    ) -> Result<Self> {
        let (n, m) = (model.state_dim(), model.action_dim());
        if n != m {
            return Err(Error::Numerical(format!(
                "feedback linearization needs a fully actuated plant; state {n}, action {m}"
            )));
        }
        for (name, w) in [
            ("state_weight", config.state_weight),
            ("action_weight", config.action_weight),
        ] {
            if !(w.is_finite() && w > 0.0) {
                return Err(Error::Config(format!(
                    "controller.feedback_lqr.{name} must be > 0"
                )));
            }
        }
        let zero_action = vec![0.0; m];
        let (a, b) = model.jacobians(0.0, &vec![0.0; n], &zero_action)?;
        let input_inverse = b
            .clone()
            .try_inverse()
            .ok_or_else(|| Error::Numerical("the input matrix df/du is singular".into()))?;
        let q = DMatrix::identity(n, n) * config.state_weight;
        let r = DMatrix::identity(m, m) * config.action_weight;
        let design = match config.design {
            LqrDesign::Continuous => lqr(&a, &b, &q, &r)?,
            LqrDesign::Sampled => {
                let (ad, bd) = zero_order_hold(&a, &b, control_period)?;
                let held = discrete_lqr(&ad, &bd, &(q * control_period), &(r * control_period))?;
                // The continuous loop the gain closes, as consumers of `design` expect.
                let closed_loop = &a - &b * &held.gain;
                Lqr {
                    closed_loop,
                    ..held
                }
            }
        };
        Ok(Self {
            model,
            linear_drift: a,
            input_matrix: b,
            input_inverse,
            design,
            space: space.clone(),
            zero_action,
        })
    }

    /// The LQR design: gain, Riccati solution, and the continuous closed-loop matrix A - BK
    /// (for either design).
    pub fn design(&self) -> &Lqr {
        &self.design
    }

    /// The linearization (A, B) of the error dynamics at e = 0 the design used.
    pub fn linearization(&self) -> (&DMatrix<f64>, &DMatrix<f64>) {
        (&self.linear_drift, &self.input_matrix)
    }
}

impl Controller for FeedbackLinearizingLqr {
    fn reset(&mut self, _seed: u64) {}

    /// `A - B K` with the law's gain (the continuous loop also for the `sampled` design).
    fn linear_closed_loop(&self) -> Option<DMatrix<f64>> {
        Some(self.design.closed_loop.clone())
    }

    fn act(&mut self, observation: &[f64], time: f64) -> Result<Vec<f64>> {
        let e = DVector::from_column_slice(observation);
        let drift = self.model.drift(time, observation, &self.zero_action)?;
        let u = &self.input_inverse * (&self.linear_drift * &e - drift) - &self.design.gain * &e;
        let mut u: Vec<f64> = u.iter().copied().collect();
        clip_to(&self.space, &mut u);
        Ok(u)
    }
}
