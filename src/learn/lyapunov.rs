//! The neural Lyapunov function on the error state and its generator (DESIGN §5):
//! `V(e) = psi(e)^T P psi(e) + eps |e|^2` with `psi(e) = MLP(e) - MLP(0)` (smooth activations)
//! and `P = L L^T` (L lower triangular), so V(0) = 0 and V > 0 elsewhere; and
//! `LV = grad V . f + 1/2 Tr(sigma^T Hess V sigma)`, computed by forward-mode tangent
//! propagation as ordinary tensor ops, so first-order reverse-mode autodiff gives its gradients
//! for V's parameters (and, through f, for a policy's).

use burn::module::{Module, Param};
use burn::tensor::{Device, Tensor, TensorData};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::learn::mlp::{Activation, Mlp, MlpConfig};

/// The shape of a neural Lyapunov function.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LyapunovConfig {
    /// The feature network psi (its activation must be smooth: softplus or tanh).
    pub features: MlpConfig,
    /// Dimension of psi(e).
    pub feature_dim: usize,
    /// Weight of the quadratic floor eps |e|^2.
    pub eps: f64,
}

impl Default for LyapunovConfig {
    fn default() -> Self {
        Self {
            features: MlpConfig {
                width: 64,
                depth: 2,
                activation: Activation::Softplus,
            },
            feature_dim: 16,
            eps: 1e-3,
        }
    }
}

/// `V(e) = psi(e)^T L L^T psi(e) + eps |e|^2`.
#[derive(Module, Debug)]
pub struct NeuralLyapunov {
    features: Mlp,
    /// Only its lower triangle is used.
    cholesky: Param<Tensor<2>>,
    #[module(skip)]
    eps: f64,
    #[module(skip)]
    state_dim: usize,
}

/// V and LV at a batch of points, `batch x 1` each.
pub struct Generator {
    /// V(e).
    pub value: Tensor<2>,
    /// grad V(e) . f.
    pub drift_term: Tensor<2>,
    /// 1/2 Tr(sigma^T Hess V sigma).
    pub diffusion_term: Tensor<2>,
}

impl Generator {
    /// LV = drift term + diffusion term.
    pub fn lv(&self) -> Tensor<2> {
        self.drift_term.clone() + self.diffusion_term.clone()
    }
}

impl NeuralLyapunov {
    /// A function on `state_dim`-dimensional error states, L initialized to the identity.
    pub fn new(config: &LyapunovConfig, state_dim: usize, device: &Device) -> Result<Self> {
        if config.features.activation == Activation::Relu {
            return Err(Error::Config(
                "lyapunov.features.activation must be smooth (softplus or tanh): ReLU has no Hessian".into(),
            ));
        }
        config.features.validate("lyapunov.features")?;
        if config.feature_dim == 0 || !(config.eps.is_finite() && config.eps > 0.0) {
            return Err(Error::Config(
                "lyapunov: feature_dim >= 1 and eps > 0".into(),
            ));
        }
        let k = config.feature_dim;
        let identity: Vec<f64> = (0..k * k)
            .map(|i| if i % (k + 1) == 0 { 1.0 } else { 0.0 })
            .collect();
        Ok(Self {
            features: config.features.init(state_dim, k, device),
            cholesky: Param::from_tensor(Tensor::from_data(
                TensorData::new(identity, [k, k]),
                device,
            )),
            eps: config.eps,
            state_dim,
        })
    }

    /// P = L L^T with L the lower triangle of the Cholesky parameter.
    fn p(&self) -> Tensor<2> {
        let l = self.cholesky.val().tril(0);
        l.clone().matmul(l.transpose())
    }

    /// V at a batch of error states (`batch x n` -> `batch x 1`).
    pub fn value(&self, e: Tensor<2>) -> Tensor<2> {
        let psi = self.features.forward(e.clone()) - self.features.forward(e.zeros_like());
        (psi.clone().matmul(self.p()) * psi).sum_dim(1) + e.square().sum_dim(1).mul_scalar(self.eps)
    }

    /// V, grad V . f and 1/2 Tr(sigma^T Hess V sigma) at a batch of error states `e`, with the
    /// drift `f` (`batch x n`) and the diffusion's columns `sigma[j]` (each `batch x n`); the
    /// trace is exact (one second directional derivative per column).
    pub fn generator(&self, e: Tensor<2>, f: Tensor<2>, sigma: &[Tensor<2>]) -> Result<Generator> {
        let [rows, _] = e.dims();
        let mut directions = vec![f.clone()];
        directions.extend(sigma.iter().cloned());
        let tangents = self
            .features
            .forward_tangents(e.clone(), &directions)
            .ok_or_else(|| {
                Error::Config("the Lyapunov features need a smooth activation".into())
            })?;
        let psi = tangents.value - self.features.forward(e.zeros_like());
        let p = self.p();
        let p_psi = psi.clone().matmul(p.clone());
        let value =
            (p_psi.clone() * psi).sum_dim(1) + e.clone().square().sum_dim(1).mul_scalar(self.eps);
        // D_d V = 2 (P psi) . psi' + 2 eps e . d
        let (first_f, _) = &tangents.along[0];
        let drift_term = (p_psi.clone() * first_f.clone()).sum_dim(1).mul_scalar(2.0)
            + (e * f).sum_dim(1).mul_scalar(2.0 * self.eps);
        // D_d^2 V = 2 psi'^T P psi' + 2 (P psi) . psi'' + 2 eps |d|^2, summed over the columns.
        let mut trace = Tensor::zeros([rows, 1], &p_psi.device());
        for ((first, second), column) in tangents.along[1..].iter().zip(sigma) {
            trace = trace
                + (first.clone().matmul(p.clone()) * first.clone())
                    .sum_dim(1)
                    .mul_scalar(2.0)
                + (p_psi.clone() * second.clone()).sum_dim(1).mul_scalar(2.0)
                + column
                    .clone()
                    .square()
                    .sum_dim(1)
                    .mul_scalar(2.0 * self.eps);
        }
        Ok(Generator {
            value,
            drift_term,
            diffusion_term: trace.mul_scalar(0.5),
        })
    }
}
