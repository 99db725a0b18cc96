//! The analytic model of a plant as an SDE in error coordinates:
//! `de = f(e, u, t) dt + sigma(e, u, t) dW`.
//!
//! The error state `e` is where the reference controllers, the LQR design and the Lyapunov
//! function live (paper §3: `V(0) = 0` at the equilibrium of the tracking problem). The paper's
//! generator `LV = grad V · f + ½ Tr(sigma^T Hess V sigma)` needs exactly the methods below.
//! Shapes: `e` has `state_dim` components, `u` has `action_dim`, `sigma` is
//! `state_dim × noise_dim`, the Jacobians are `state_dim × state_dim` and `state_dim × action_dim`.

use nalgebra::{DMatrix, DVector};

use crate::error::{Result, check_vector};

/// The drift and diffusion of a plant's error state, with their Jacobians.
///
/// Implemented in process by each plant's model, and over HTTP by the remote client, so every
/// method is fallible.
pub trait Dynamics: Send + Sync {
    /// Dimension of the error state `e`.
    fn state_dim(&self) -> usize;
    /// Dimension of the action `u`.
    fn action_dim(&self) -> usize;
    /// Dimension of the Wiener process `W`.
    fn noise_dim(&self) -> usize;
    /// Drift `f(e, u, t)`.
    fn drift(&self, t: f64, e: &[f64], u: &[f64]) -> Result<DVector<f64>>;
    /// Diffusion `sigma(e, u, t)`, `state_dim × noise_dim`.
    fn diffusion(&self, t: f64, e: &[f64], u: &[f64]) -> Result<DMatrix<f64>>;
    /// Jacobians `(df/de, df/du)` at `(e, u, t)`.
    fn jacobians(&self, t: f64, e: &[f64], u: &[f64]) -> Result<(DMatrix<f64>, DMatrix<f64>)>;

    /// The input matrix df/du alone (the second Jacobian); models with a cheap closed form
    /// override it.
    fn input_matrix(&self, t: f64, e: &[f64], u: &[f64]) -> Result<DMatrix<f64>> {
        Ok(self.jacobians(t, e, u)?.1)
    }

    /// The error state an observation of the plant measures (through its sensor noise), for
    /// learners that work in error coordinates; `None` when the observation does not reveal it.
    fn observed_error(&self, observation: &[f64]) -> Option<Vec<f64>> {
        let _ = observation;
        None
    }

    /// The true error state at time `t` of the true state `state` (as `info.state` reports it),
    /// for evaluations in error coordinates; `None` when the shapes do not fit.
    fn error_state(&self, t: f64, state: &[f64]) -> Option<Vec<f64>> {
        let _ = (t, state);
        None
    }

    /// The concrete model, for controllers that need more than the SDE (in process only).
    fn as_any(&self) -> &dyn std::any::Any;

    /// Checks the shapes and finiteness of a query point.
    fn check_point(&self, e: &[f64], u: &[f64]) -> Result<()> {
        check_vector("state", e, self.state_dim())?;
        check_vector("action", u, self.action_dim())
    }
}

/// The action that best holds `e = 0` at time `t`: `u = -B^+ f(0, 0, t)` with `B = df/du` (exact
/// for a control-affine model whose drift at rest lies in B's range, as for every plant here).
pub fn equilibrium_action(model: &dyn Dynamics, t: f64) -> Result<Vec<f64>> {
    let (n, m) = (model.state_dim(), model.action_dim());
    let (zero_e, zero_u) = (vec![0.0; n], vec![0.0; m]);
    let drift = model.drift(t, &zero_e, &zero_u)?;
    let pseudo_inverse = model
        .input_matrix(t, &zero_e, &zero_u)?
        .pseudo_inverse(1e-12)
        .map_err(|e| crate::error::Error::Numerical(format!("df/du: {e}")))?;
    Ok((-(pseudo_inverse * drift)).iter().copied().collect())
}
