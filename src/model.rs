//! The analytic model of a plant as an SDE in error coordinates:
//! `de = f(e, u, t) dt + sigma(e, u, t) dW`.
//!
//! The error state `e` is where the reference controllers, the LQR design and the Lyapunov
//! function live (paper §3: `V(0) = 0` at the equilibrium of the tracking problem). The paper's
//! generator `LV = grad V · f + ½ Tr(sigma^T Hess V sigma)` needs exactly the methods below.
//! Shapes: `e` has `state_dim` components, `u` has `action_dim`, `sigma` is
//! `state_dim × noise_dim`, the Jacobians are `state_dim × state_dim` and `state_dim × action_dim`.

use nalgebra::{DMatrix, DVector};
use serde::Deserialize;

use crate::error::{Error, Result, check_vector};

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

    /// What the simulation does that this model leaves out, one line each (the arm's contact
    /// forces with `contacts = "simulate"`, the keys of a parameter error); empty when the model
    /// covers the plant's dynamics.
    fn unmodelled(&self) -> Vec<String> {
        Vec::new()
    }

    /// Control periods between a command and the effort it applies (a delayed plant's true
    /// model; 0 for every nominal model).
    fn command_delay(&self) -> usize {
        0
    }

    /// What an oracle law acts on at time `t` for `observation`, knowing the true plant: the
    /// time and observation it should see. `pending` are the commands sent and not yet applied
    /// ([`Dynamics::command_delay`] of them, oldest first). The default: the observation itself.
    fn oracle_view(
        &self,
        t: f64,
        observation: &[f64],
        pending: &[Vec<f64>],
    ) -> Result<(f64, Vec<f64>)> {
        let _ = pending;
        Ok((t, observation.to_vec()))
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

/// A quantity a batched model evaluation can produce.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// f(t, e, u), n values per point.
    Drift,
    /// sigma(t, e, u), n x d per point.
    Diffusion,
    /// df/de (n x n) and df/du (n x m) per point.
    Jacobians,
    /// df/du in closed form where the model has one (n x m per point).
    InputMatrix,
}

/// The quantities of a batched evaluation, each one entry per point (`None`: not asked for).
#[derive(Debug, Default, PartialEq)]
pub struct Evaluation {
    /// f(t, e, u) per point.
    pub drift: Option<Vec<DVector<f64>>>,
    /// sigma(t, e, u) per point.
    pub diffusion: Option<Vec<DMatrix<f64>>>,
    /// (df/de, df/du) per point.
    pub jacobians: Option<Vec<(DMatrix<f64>, DMatrix<f64>)>>,
    /// df/du per point.
    pub input_matrix: Option<Vec<DMatrix<f64>>>,
}

impl Evaluation {
    /// Appends the points of `later` (evaluated for the same quantities) after these.
    pub fn extend(&mut self, later: Evaluation) {
        fn join<T>(into: &mut Option<Vec<T>>, from: Option<Vec<T>>) {
            match (into.as_mut(), from) {
                (Some(into), Some(from)) => into.extend(from),
                (None, from) => *into = from,
                (Some(_), None) => {}
            }
        }
        join(&mut self.drift, later.drift);
        join(&mut self.diffusion, later.diffusion);
        join(&mut self.jacobians, later.jacobians);
        join(&mut self.input_matrix, later.input_matrix);
    }
}

/// A batch of points (t, e, u) at which to evaluate a model.
#[derive(Clone, Copy, Debug)]
pub struct Points<'a> {
    /// Times.
    pub times: &'a [f64],
    /// Error states.
    pub states: &'a [Vec<f64>],
    /// Actions.
    pub actions: &'a [Vec<f64>],
}

impl<'a> Points<'a> {
    /// The batch, checked: as many times and actions as states, every time finite (each point's
    /// state and action are checked by the model itself).
    pub fn new(times: &'a [f64], states: &'a [Vec<f64>], actions: &'a [Vec<f64>]) -> Result<Self> {
        for (what, got) in [("actions", actions.len()), ("t", times.len())] {
            if got != states.len() {
                return Err(Error::Shape {
                    what,
                    got,
                    want: states.len(),
                });
            }
        }
        if let Some(index) = times.iter().position(|t| !t.is_finite()) {
            return Err(Error::NonFinite {
                what: "t",
                index,
                value: times[index].to_string(),
            });
        }
        Ok(Self {
            times,
            states,
            actions,
        })
    }

    /// Evaluates `quantities` of `model` at every point.
    pub fn evaluate(&self, model: &dyn Dynamics, quantities: &[Quantity]) -> Result<Evaluation> {
        let points = || {
            self.times
                .iter()
                .zip(self.states)
                .zip(self.actions)
                .map(|((t, e), u)| (*t, e.as_slice(), u.as_slice()))
        };
        let mut out = Evaluation::default();
        for quantity in quantities {
            match quantity {
                Quantity::Drift => {
                    out.drift = Some(
                        points()
                            .map(|(t, e, u)| model.drift(t, e, u))
                            .collect::<Result<_>>()?,
                    );
                }
                Quantity::Diffusion => {
                    out.diffusion = Some(
                        points()
                            .map(|(t, e, u)| model.diffusion(t, e, u))
                            .collect::<Result<_>>()?,
                    );
                }
                Quantity::Jacobians => {
                    out.jacobians = Some(
                        points()
                            .map(|(t, e, u)| model.jacobians(t, e, u))
                            .collect::<Result<_>>()?,
                    );
                }
                Quantity::InputMatrix => {
                    out.input_matrix = Some(
                        points()
                            .map(|(t, e, u)| model.input_matrix(t, e, u))
                            .collect::<Result<_>>()?,
                    );
                }
            }
        }
        Ok(out)
    }
}
