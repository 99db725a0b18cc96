//! Reference controllers of second-order plants (the arm), whose error state splits as
//! `e = [e_q, e_v]` with `de_q = e_v dt` and `de_v = (f_v(e, 0) + B_v u) dt + noise`.
//!
//! * Computed torque: `u = B_v^-1 (-kp e_q - kd e_v - f_v(e, 0))` makes the error dynamics
//!   `e_q'' + kd e_q' + kp e_q = 0`. For the arm (B_v = -M^-1) this is the textbook
//!   `u = M (q_d'' + kp e_q + kd e_v) + C q' + G + D q'`. It uses the model only through
//!   [`Dynamics`], so it also runs on a remote model.
//! * PD + gravity compensation: `u = Kp e_q + Kd e_v + G(q)`, per-joint gains scaled by the
//!   diagonal of M(0); it needs the arm's rigid-body model, so in process only.
//!
//! Both act on the observation `[e + sensor noise, q_d, q_d']` and clip to the torque limits.

use std::sync::Arc;

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::control::{Controller, clip_to};
use crate::error::{Error, Result};
use crate::model::Dynamics;
use crate::plant::BoxSpace;
use crate::plant::arm::ArmModel;

/// Gains as a natural frequency and damping ratio (`[controller.computed_torque]`, `[controller.pd]`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SecondOrderGains {
    /// Natural frequency omega of each joint's error dynamics, rad/s.
    pub natural_frequency: f64,
    /// Damping ratio zeta.
    pub damping_ratio: f64,
}

impl Default for SecondOrderGains {
    fn default() -> Self {
        Self {
            natural_frequency: 10.0,
            damping_ratio: 1.0,
        }
    }
}

impl SecondOrderGains {
    /// (kp, kd) = (omega^2, 2 zeta omega).
    fn gains(&self, section: &str) -> Result<(f64, f64)> {
        let (w, z) = (self.natural_frequency, self.damping_ratio);
        if !(w.is_finite() && w > 0.0 && z.is_finite() && z >= 0.0) {
            return Err(Error::Config(format!(
                "controller.{section}: natural_frequency must be > 0, damping_ratio >= 0"
            )));
        }
        Ok((w * w, 2.0 * z * w))
    }
}

fn split_dims(model: &dyn Dynamics, what: &str) -> Result<usize> {
    let (n, m) = (model.state_dim(), model.action_dim());
    if n != 2 * m {
        return Err(Error::Numerical(format!(
            "{what} needs a second-order plant (state 2 x action); state {n}, action {m}"
        )));
    }
    Ok(m)
}

/// Computed torque through the error dynamics; see the module docs.
pub struct ComputedTorque {
    model: Arc<dyn Dynamics>,
    kp: f64,
    kd: f64,
    space: BoxSpace,
    dof: usize,
}

impl ComputedTorque {
    /// The controller for `model` with torques clipped into `space`.
    pub fn new(
        model: Arc<dyn Dynamics>,
        space: &BoxSpace,
        gains: &SecondOrderGains,
    ) -> Result<Self> {
        let dof = split_dims(model.as_ref(), "computed torque")?;
        let (kp, kd) = gains.gains("computed_torque")?;
        Ok(Self {
            model,
            kp,
            kd,
            space: space.clone(),
            dof,
        })
    }
}

impl Controller for ComputedTorque {
    fn reset(&mut self, _seed: u64) {}

    fn act(&mut self, observation: &[f64], time: f64) -> Result<Vec<f64>> {
        let m = self.dof;
        let e = &observation[..2 * m];
        let zero = vec![0.0; m];
        let drift = self.model.drift(time, e, &zero)?;
        let input = self.model.input_matrix(time, e, &zero)?;
        let b_v: DMatrix<f64> = input.rows(m, m).into_owned();
        let target = DVector::from_fn(m, |i, _| {
            -self.kp * e[i] - self.kd * e[m + i] - drift[m + i]
        });
        let u = b_v
            .lu()
            .solve(&target)
            .ok_or_else(|| Error::Numerical("the input matrix is singular".into()))?;
        let mut u: Vec<f64> = u.iter().copied().collect();
        clip_to(&self.space, &mut u);
        Ok(u)
    }
}

/// PD + gravity compensation on the arm; see the module docs.
pub struct PdGravity {
    model: Arc<dyn Dynamics>,
    kp: DVector<f64>,
    kd: DVector<f64>,
    space: BoxSpace,
}

impl PdGravity {
    /// The controller for the arm model `model` with torques clipped into `space`.
    pub fn new(
        model: Arc<dyn Dynamics>,
        space: &BoxSpace,
        gains: &SecondOrderGains,
    ) -> Result<Self> {
        let arm = model.as_any().downcast_ref::<ArmModel>().ok_or_else(|| {
            Error::Numerical(
                "PD + gravity compensation needs the arm's rigid-body model in process".into(),
            )
        })?;
        let (kp, kd) = gains.gains("pd")?;
        let inertia = arm
            .rigid_body()
            .mass_matrix(&vec![0.0; arm.rigid_body().dof()])?
            .diagonal();
        Ok(Self {
            kp: &inertia * kp,
            kd: &inertia * kd,
            space: space.clone(),
            model,
        })
    }
}

impl Controller for PdGravity {
    fn reset(&mut self, _seed: u64) {}

    fn act(&mut self, observation: &[f64], time: f64) -> Result<Vec<f64>> {
        let arm = self
            .model
            .as_any()
            .downcast_ref::<ArmModel>()
            .expect("checked at construction");
        let m = self.kp.len();
        let (q, _) = arm.joint_state(time, &observation[..2 * m]);
        let gravity = arm.rigid_body().gravity_torques(&q)?;
        let mut u: Vec<f64> = (0..m)
            .map(|i| self.kp[i] * observation[i] + self.kd[i] * observation[m + i] + gravity[i])
            .collect();
        clip_to(&self.space, &mut u);
        Ok(u)
    }
}
