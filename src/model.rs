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

    /// The concrete model, for controllers that need more than the SDE (in process only).
    fn as_any(&self) -> &dyn std::any::Any;

    /// Checks the shapes and finiteness of a query point.
    fn check_point(&self, e: &[f64], u: &[f64]) -> Result<()> {
        check_vector("state", e, self.state_dim())?;
        check_vector("action", u, self.action_dim())
    }
}
