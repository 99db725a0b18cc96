//! The neural Lyapunov function on the error state and its generator (DESIGN §5):
//! `V(e) = psi(e)^T P psi(e) + eps |e|^2` with `psi(e) = MLP(e) - MLP(0)` (smooth activations)
//! and `P = L L^T` (L lower triangular), so V(0) = 0 and V > 0 elsewhere; and
//! `LV = grad V . f + 1/2 Tr(sigma^T Hess V sigma)`, computed by forward-mode tangent
//! propagation as ordinary tensor ops, so first-order reverse-mode autodiff gives its gradients
//! for V's parameters (and, through f, for a policy's).

use burn::module::{Module, Param};
use burn::optim::GradientsParams;
use burn::tensor::{Device, Tensor, TensorData};
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::learn::mlp::{Activation, Mlp, MlpConfig, Tangents};
use crate::learn::noise::NoiseStream;
use crate::learn::optim::adam;
use crate::learn::{autodiff, batch, scalar};
use crate::linalg::{lqr, solve_continuous_lyapunov, spectral_abscissa};
use crate::model::{Dynamics, equilibrium_action};

/// The Lyapunov condition an algorithm trains under, LV + decay_rate V <= bound: what a
/// stability check of its policy takes from it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LyapunovConstraint {
    /// The decay rate (the paper's alpha of the condition).
    pub decay_rate: f64,
    /// The bound (the paper's beta).
    pub bound: f64,
}

/// The shape of a neural Lyapunov function.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct LyapunovConfig {
    /// The feature network psi (its activation must be smooth: squareplus, softplus or tanh);
    /// keys left out keep this section's defaults (squareplus, 64 x 2), not a generic MLP's.
    #[serde(deserialize_with = "features_over_defaults")]
    pub features: MlpConfig,
    /// Dimension of psi(e) (the MLP form).
    pub feature_dim: usize,
    /// Weight of the quadratic floor eps |e|^2.
    pub eps: f64,
    /// The features' form: an MLP, or Gaussian radial basis functions.
    pub form: LyapunovForm,
    /// Number of RBF centres M (the RBF form; the paper's 50-100).
    pub centres: usize,
}

/// The form of V's features psi.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum LyapunovForm {
    /// psi = MLP(e) - MLP(0).
    #[default]
    Mlp,
    /// psi_j = phi_j(e) - phi_j(0), phi_j = exp(-|e - mu_j|^2 / (2 s_j^2)): the paper's RBF
    /// expansion, squared through P so that V(0) = 0 <= V (the literal sum of bumps is
    /// neither); centres by k-means on the pretraining states, widths s_j ~ U(0.5, 2), P
    /// initialized to diag(w_j), w_j ~ U(0.1, 1).
    Rbf,
}

impl Default for LyapunovConfig {
    fn default() -> Self {
        Self {
            features: MlpConfig {
                width: 64,
                depth: 2,
                activation: Activation::Squareplus,
            },
            feature_dim: 16,
            eps: 1e-3,
            form: LyapunovForm::Mlp,
            centres: 64,
        }
    }
}

/// Reads `[lyapunov.features]` over the section's own defaults.
fn features_over_defaults<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> std::result::Result<MlpConfig, D::Error> {
    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Given {
        width: Option<usize>,
        depth: Option<usize>,
        activation: Option<Activation>,
    }
    let given = Given::deserialize(d)?;
    let base = LyapunovConfig::default().features;
    Ok(MlpConfig {
        width: given.width.unwrap_or(base.width),
        depth: given.depth.unwrap_or(base.depth),
        activation: given.activation.unwrap_or(base.activation),
    })
}

/// Gaussian radial basis functions `phi_j(e) = exp(-|e - mu_j|^2 / (2 s_j^2))`.
#[derive(Module, Debug)]
pub struct RbfFeatures {
    /// mu, `M x n`.
    centres: Param<Tensor<2>>,
    /// log s, `1 x M`.
    log_width: Param<Tensor<2>>,
}

impl RbfFeatures {
    fn new(centres: usize, n: usize, device: &Device) -> Self {
        use burn::tensor::Distribution;
        let widths = Tensor::<2>::random([1, centres], Distribution::Uniform(0.5, 2.0), device);
        Self {
            centres: Param::from_tensor(Tensor::random(
                [centres, n],
                Distribution::Uniform(-1.0, 1.0),
                device,
            )),
            log_width: Param::from_tensor(widths.log()),
        }
    }

    /// `(e - mu_j) . d` for every row and centre, `batch x M`.
    fn offsets(&self, e: Tensor<2>, d: Tensor<2>) -> Tensor<2> {
        (e * d.clone()).sum_dim(1) - d.matmul(self.centres.val().transpose())
    }

    /// phi and 1 / s^2 (`1 x M`).
    fn phi(&self, e: Tensor<2>) -> (Tensor<2>, Tensor<2>) {
        let mu = self.centres.val();
        let squared = e.clone().square().sum_dim(1)
            - e.matmul(mu.clone().transpose()).mul_scalar(2.0)
            + mu.square().sum_dim(1).transpose();
        let inverse = self.log_width.val().mul_scalar(-2.0).exp();
        ((squared * inverse.clone()).mul_scalar(-0.5).exp(), inverse)
    }

    /// phi with its first derivatives along `directions` and the sum of its second ones along
    /// all but the first `linear`: `D_d phi = -phi a / s^2` and `D_d^2 phi = phi (a^2 / s^4 -
    /// |d|^2 / s^2)`, `a = (e - mu) . d`.
    fn forward_tangents(&self, e: Tensor<2>, directions: &[Tensor<2>], linear: usize) -> Tangents {
        let (phi, inverse) = self.phi(e.clone());
        let scaled: Vec<_> = directions
            .iter()
            .map(|d| self.offsets(e.clone(), d.clone()) * inverse.clone())
            .collect();
        let first: Vec<_> = scaled.iter().map(|a| -(phi.clone() * a.clone())).collect();
        let second = scaled
            .into_iter()
            .zip(directions)
            .skip(linear)
            .map(|(a, d)| a.square() - d.clone().square().sum_dim(1) * inverse.clone())
            .reduce(|sum, term| sum + term)
            .map_or_else(|| phi.zeros_like(), |sum| phi.clone() * sum);
        Tangents {
            value: phi,
            first: Tensor::stack(first, 0),
            second,
        }
    }
}

/// `V(e) = psi(e)^T L L^T psi(e) + eps |e|^2`.
#[derive(Module, Debug)]
pub struct NeuralLyapunov {
    /// The MLP form's features (named as before the RBF form existed, so its checkpoints load).
    features: Option<Mlp>,
    /// The RBF form's features.
    rbf: Option<RbfFeatures>,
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
                "lyapunov.features.activation must be smooth (softplus, squareplus or tanh): ReLU has no Hessian".into(),
            ));
        }
        config.features.validate("lyapunov.features")?;
        if config.feature_dim == 0 || !(config.eps.is_finite() && config.eps > 0.0) {
            return Err(Error::Config(
                "lyapunov: feature_dim >= 1 and eps > 0".into(),
            ));
        }
        let (features, cholesky) = match config.form {
            LyapunovForm::Mlp => {
                let k = config.feature_dim;
                let identity: Vec<f64> = (0..k * k)
                    .map(|i| if i % (k + 1) == 0 { 1.0 } else { 0.0 })
                    .collect();
                let features = (Some(config.features.init(state_dim, k, device)), None);
                (
                    features,
                    Tensor::from_data(TensorData::new(identity, [k, k]), device),
                )
            }
            LyapunovForm::Rbf => {
                use burn::tensor::Distribution;
                let m = config.centres;
                if m == 0 || m > 4096 {
                    return Err(Error::Config("lyapunov.centres must be in 1..=4096".into()));
                }
                let features = (None, Some(RbfFeatures::new(m, state_dim, device)));
                // L = diag(sqrt(w)), w ~ U(0.1, 1).
                let w = Tensor::<2>::random([1, m], Distribution::Uniform(0.1, 1.0), device);
                let diagonal = Tensor::<2>::eye(m, device) * w.sqrt();
                (features, diagonal)
            }
        };
        Ok(Self {
            features: features.0,
            rbf: features.1,
            cholesky: Param::from_tensor(cholesky),
            eps: config.eps,
            state_dim,
        })
    }

    /// P = L L^T with L the lower triangle of the Cholesky parameter.
    fn p(&self) -> Tensor<2> {
        let l = self.cholesky.val().tril(0);
        l.clone().matmul(l.transpose())
    }

    /// psi before the shift: MLP(e) or phi(e).
    fn raw_features(&self, e: Tensor<2>) -> Tensor<2> {
        match (&self.features, &self.rbf) {
            (Some(mlp), _) => mlp.forward(e),
            (None, Some(rbf)) => rbf.phi(e).0,
            (None, None) => unreachable!("built with one form"),
        }
    }

    /// The raw features at e = 0, `1 x features` (broadcast over a batch like `e`'s): one row
    /// instead of a batch of zeros, whose forward and backward passes cost as much as `e`'s.
    fn features_at_origin(&self, e: &Tensor<2>) -> Tensor<2> {
        self.raw_features(Tensor::zeros([1, self.state_dim], &e.device()))
    }

    /// The raw features with their tangents along `directions` (second ones summed, after the
    /// first `linear`).
    fn feature_tangents(
        &self,
        e: Tensor<2>,
        directions: &[Tensor<2>],
        linear: usize,
    ) -> Option<Tangents> {
        match (&self.features, &self.rbf) {
            (Some(mlp), _) => mlp.forward_tangents(e, directions, linear),
            (None, Some(rbf)) => Some(rbf.forward_tangents(e, directions, linear)),
            (None, None) => unreachable!("built with one form"),
        }
    }

    /// Dimension of the error state.
    pub fn state_dim(&self) -> usize {
        self.state_dim
    }

    /// V at a batch of error states (`batch x n` -> `batch x 1`).
    pub fn value(&self, e: Tensor<2>) -> Tensor<2> {
        let psi = self.raw_features(e.clone()) - self.features_at_origin(&e);
        (psi.clone().matmul(self.p()) * psi).sum_dim(1) + e.square().sum_dim(1).mul_scalar(self.eps)
    }

    /// grad V(e) per row (`batch x n`, on the plain device): one reverse-mode pass over the
    /// batch (V's own parameters get no gradient), where tangents would need a direction per
    /// vector the gradient is dotted with.
    pub fn gradient(&self, e: Tensor<2>) -> Result<Tensor<2>> {
        let device = autodiff();
        let v = self.clone().fork(&device).no_grad();
        let e = Tensor::<2>::from_data(e.into_data(), &device).require_grad();
        let grads = v.value(e.clone()).sum().backward();
        e.grad(&grads)
            .ok_or_else(|| Error::Numerical("V's gradient at a batch is missing".into()))
    }

    /// V, grad V . f and 1/2 Tr(sigma^T Hess V sigma) at a batch of error states `e`, with the
    /// drift `f` (`batch x n`) and the diffusion's columns `sigma[j]` (each `batch x n`); the
    /// trace is exact (one second directional derivative per column).
    pub fn generator(&self, e: Tensor<2>, f: Tensor<2>, sigma: &[Tensor<2>]) -> Result<Generator> {
        self.generator_along(e, f, sigma, 1.0)
    }

    /// As [`Self::generator`] with Hutchinson's estimate of the trace: `probes` Rademacher
    /// vectors z (drawn from `noise`, one per row and probe), `Tr(sigma^T H sigma) ~ mean_z
    /// (sigma z)^T H (sigma z)`, so the cost grows with `probes`, not with the noise dimension.
    pub fn generator_estimated(
        &self,
        e: Tensor<2>,
        f: Tensor<2>,
        sigma: &[Tensor<2>],
        probes: usize,
        noise: &mut NoiseStream,
    ) -> Result<Generator> {
        let [rows, _] = e.dims();
        let device = e.device();
        let directions: Vec<Tensor<2>> = (0..probes)
            .map(|_| {
                sigma.iter().fold(e.zeros_like(), |sum, column| {
                    let signs: Vec<f64> = (0..rows)
                        .map(|_| {
                            if rand::RngExt::random::<bool>(noise.rng()) {
                                1.0
                            } else {
                                -1.0
                            }
                        })
                        .collect();
                    sum + column.clone() * batch(&signs, rows, 1, &device)
                })
            })
            .collect();
        self.generator_along(e, f, &directions, 1.0 / probes.max(1) as f64)
    }

    /// The generator with the trace as `weight * sum_d D_d^2 V` over `directions`.
    fn generator_along(
        &self,
        e: Tensor<2>,
        f: Tensor<2>,
        sigma: &[Tensor<2>],
        weight: f64,
    ) -> Result<Generator> {
        let [rows, _] = e.dims();
        let mut directions = vec![f.clone()];
        directions.extend(sigma.iter().cloned());
        let tangents = self
            .feature_tangents(e.clone(), &directions, 1)
            .ok_or_else(|| {
                Error::Config("the Lyapunov features need a smooth activation".into())
            })?;
        let psi = tangents.value - self.features_at_origin(&e);
        let p = self.p();
        let p_psi = psi.clone().matmul(p.clone());
        let value =
            (p_psi.clone() * psi).sum_dim(1) + e.clone().square().sum_dim(1).mul_scalar(self.eps);
        let [directions_count, _, features] = tangents.first.dims();
        // D_d V = 2 (P psi) . psi' + 2 eps e . d, with d = f the first direction.
        let first_f = tangents
            .first
            .clone()
            .narrow(0, 0, 1)
            .reshape([rows, features]);
        let drift_term = (p_psi.clone() * first_f).sum_dim(1).mul_scalar(2.0)
            + (e * f).sum_dim(1).mul_scalar(2.0 * self.eps);
        // D_d^2 V = 2 psi'^T P psi' + 2 (P psi) . psi'' + 2 eps |d|^2, summed over the columns:
        // the quadratic and eps terms on the stacked first tangents, every column at once; the
        // curvature on the features' summed second tangents, (P psi) . sum_d psi''_d.
        let columns = directions_count - 1;
        let diffusion_term = if columns == 0 {
            Tensor::zeros([rows, 1], &p_psi.device())
        } else {
            let first = tangents.first.narrow(0, 1, columns);
            let quadratic = first
                .clone()
                .reshape([columns * rows, features])
                .matmul(p)
                .reshape([columns, rows, features])
                * first;
            let floor = Tensor::stack::<3>(sigma.to_vec(), 0)
                .square()
                .sum_dim(2)
                .mul_scalar(self.eps);
            let curvature = (p_psi * tangents.second).sum_dim(1);
            ((quadratic.sum_dim(2) + floor).sum_dim(0).reshape([rows, 1]) + curvature)
                .mul_scalar(weight)
        };
        Ok(Generator {
            value,
            drift_term,
            diffusion_term,
        })
    }
}

/// How V is pretrained on the linearization (DESIGN §5, the paper's Algorithm 1 line 3).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct PretrainConfig {
    /// Adam steps of the fit (0: no pretraining).
    pub steps: usize,
    /// Points per step.
    pub batch_size: usize,
    /// Adam learning rate.
    pub lr: f64,
    /// Points are drawn with |e| uniform in [0, radius] (uniform directions).
    pub radius: f64,
    /// LQR state weight: Q = state_weight I.
    pub state_weight: f64,
    /// LQR action weight: R = action_weight I.
    pub action_weight: f64,
    /// The closed loop whose `e^T P e` V is fitted to.
    pub closed_loop: PretrainLoop,
}

/// The linear closed loop V is pretrained on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum PretrainLoop {
    /// The LQR of the linearization with `state_weight` and `action_weight`.
    Lqr,
    /// The warm start's own law (`A - B K` of the tuned LQR, the computed torque's
    /// `[0 I; -kp I -kd I]`), the loop the residual policy starts as; the LQR where the policy
    /// has no base law.
    WarmStart,
}

impl Default for PretrainConfig {
    fn default() -> Self {
        Self {
            steps: 2000,
            batch_size: 256,
            lr: 1e-3,
            radius: 1.0,
            state_weight: 1.0,
            action_weight: 0.01,
            closed_loop: PretrainLoop::Lqr,
        }
    }
}

impl PretrainConfig {
    /// Checks every field.
    pub fn validate(&self) -> Result<()> {
        let positive = [self.lr, self.radius, self.state_weight, self.action_weight];
        if self.batch_size == 0 || positive.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
            return Err(Error::Config(
                "pretrain: batch_size >= 1 and lr, radius, state_weight, action_weight > 0".into(),
            ));
        }
        Ok(())
    }
}

/// The linear design at the target: `de = (A e + B (u - u_eq)) dt`, a closed loop `A_cl` (the
/// LQR's `A - B K`, or a given law's) and the P solving `A_cl^T P + P A_cl = -I`, so that
/// `e^T P e` is a Lyapunov function of the linear closed loop with `L(e^T P e) = -|e|^2` (noise
/// aside).
#[derive(Clone, Debug)]
pub struct LinearDesign {
    /// The action holding e = 0 at t = 0.
    pub equilibrium_action: Vec<f64>,
    /// df/de at (0, u_eq).
    pub drift_jacobian: DMatrix<f64>,
    /// df/du at (0, u_eq).
    pub input_matrix: DMatrix<f64>,
    /// A_cl.
    pub closed_loop: DMatrix<f64>,
    /// P of the closed loop's Lyapunov equation.
    pub lyapunov: DMatrix<f64>,
}

impl LinearDesign {
    /// The design of `model` linearized at e = 0, t = 0, on the closed loop `config` names:
    /// `warm_start` (the base law's, when there is one) or the LQR's.
    pub fn of(
        model: &dyn Dynamics,
        config: &PretrainConfig,
        warm_start: Option<DMatrix<f64>>,
    ) -> Result<Self> {
        let (n, m) = (model.state_dim(), model.action_dim());
        let equilibrium_action = equilibrium_action(model, 0.0)?;
        let (a, b) = model.jacobians(0.0, &vec![0.0; n], &equilibrium_action)?;
        let closed_loop = match warm_start.filter(|_| config.closed_loop == PretrainLoop::WarmStart)
        {
            Some(a_cl) if a_cl.shape() != (n, n) => {
                return Err(Error::Config(format!(
                    "the controller's linear closed loop is {}x{}, the error state has {n} dimensions",
                    a_cl.nrows(),
                    a_cl.ncols()
                )));
            }
            Some(a_cl) => {
                let abscissa = spectral_abscissa(&a_cl);
                // NaN (eigenvalues that do not converge) is refused too.
                if abscissa.is_nan() || abscissa >= 0.0 {
                    return Err(Error::Numerical(format!(
                        "the controller's linear closed loop is not stable (largest real part \
                         {abscissa:.3e}): no e^T P e with A_cl^T P + P A_cl = -I for it"
                    )));
                }
                a_cl
            }
            None => {
                lqr(
                    &a,
                    &b,
                    &(DMatrix::identity(n, n) * config.state_weight),
                    &(DMatrix::identity(m, m) * config.action_weight),
                )?
                .closed_loop
            }
        };
        // solve_continuous_lyapunov solves M X + X M^T + Q = 0; M = A_cl^T gives A_cl^T P + P A_cl + I = 0.
        let lyapunov =
            solve_continuous_lyapunov(&closed_loop.transpose(), &DMatrix::identity(n, n))?;
        Ok(Self {
            equilibrium_action,
            drift_jacobian: a,
            input_matrix: b,
            closed_loop,
            lyapunov,
        })
    }

    /// `e^T P e` for one point.
    pub fn quadratic(&self, e: &[f64]) -> f64 {
        let e = nalgebra::DVector::from_column_slice(e);
        (e.transpose() * &self.lyapunov * &e)[0]
    }
}

/// The fit of a pretraining, on its last batch.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PretrainReport {
    /// Adam steps taken.
    pub steps: usize,
    /// Root-mean-square of (V - e^T P e) / e^T P e.
    pub value_error: f64,
    /// Root-mean-square of (grad V . A_cl e + |e|^2) / |e|^2.
    pub decrease_error: f64,
}

impl NeuralLyapunov {
    /// Fits V (on the autodiff device) to `e^T P e` of `design`, and its derivative along the
    /// linear closed loop to `-|e|^2` (a Sobolev fit: matching values alone leaves the gradient,
    /// and so LV, loose), both relative so small errors count as much as large ones.
    pub fn pretrain(
        mut self,
        design: &LinearDesign,
        config: &PretrainConfig,
        noise: &mut NoiseStream,
    ) -> Result<(Self, PretrainReport)> {
        config.validate()?;
        let (n, rows) = (self.state_dim, config.batch_size);
        let device = autodiff();
        if let Some(rbf) = self.rbf.as_mut() {
            let m = rbf.centres.val().dims()[0];
            let points = sample_ball(noise, (8 * m).max(4096), n, config.radius);
            let centres = k_means(&points, n, m, 25);
            rbf.centres = Param::from_tensor(batch(&centres, m, n, &device));
        }
        let mut optimizer = adam(Some(1.0));
        let closed_loop_t = design.closed_loop.transpose();
        let mut report = PretrainReport {
            steps: 0,
            value_error: f64::NAN,
            decrease_error: f64::NAN,
        };
        for step in 0..config.steps {
            let points = sample_ball(noise, rows, n, config.radius);
            let e = DMatrix::from_row_slice(rows, n, &points);
            let f = &e * &closed_loop_t;
            let targets: Vec<f64> = (0..rows)
                .map(|k| design.quadratic(&points[k * n..(k + 1) * n]))
                .collect();
            let squared: Vec<f64> = (0..rows)
                .map(|k| points[k * n..(k + 1) * n].iter().map(|v| v * v).sum())
                .collect();
            let f_rows: Vec<f64> = f.transpose().iter().copied().collect();
            let generator = self.generator(
                batch(&points, rows, n, &device),
                batch(&f_rows, rows, n, &device),
                &[],
            )?;
            let q = batch(&targets, rows, 1, &device);
            let s = batch(&squared, rows, 1, &device);
            let value_error = (generator.value - q.clone()) / q;
            let decrease_error = (generator.drift_term + s.clone()) / s;
            let value_loss = value_error.square().mean();
            let decrease_loss = decrease_error.square().mean();
            report = PretrainReport {
                steps: step + 1,
                value_error: scalar(value_loss.clone().detach())?.sqrt(),
                decrease_error: scalar(decrease_loss.clone().detach())?.sqrt(),
            };
            let grads = GradientsParams::from_grads((value_loss + decrease_loss).backward(), &self);
            self = optimizer.step(config.lr, self, grads);
        }
        Ok((self, report))
    }
}

/// `rows` points in R^n, row-major: uniform directions, norms uniform in `[radius/100, radius]`
/// (not at 0, where the relative errors are 0/0).
pub fn sample_ball(noise: &mut NoiseStream, rows: usize, n: usize, radius: f64) -> Vec<f64> {
    let mut points = Vec::with_capacity(rows * n);
    for _ in 0..rows {
        let direction = noise.normals(n);
        let norm = direction
            .iter()
            .map(|v| v * v)
            .sum::<f64>()
            .sqrt()
            .max(1e-12);
        let r = radius * rand::RngExt::random_range(noise.rng(), 0.01..=1.0);
        points.extend(direction.iter().map(|v| v * r / norm));
    }
    points
}

/// `k` centres of `points` (row-major, dimension `n`) by Lloyd's algorithm from the first `k`
/// points, `iterations` rounds (an empty cluster keeps its centre). A few dozen lines do not
/// justify a clustering crate and its array stack.
pub fn k_means(points: &[f64], n: usize, k: usize, iterations: usize) -> Vec<f64> {
    let rows = points.len() / n;
    let mut centres: Vec<f64> = points[..k.min(rows) * n].to_vec();
    let mut nearest = vec![0usize; rows];
    for _ in 0..iterations {
        for (r, slot) in nearest.iter_mut().enumerate() {
            let p = &points[r * n..(r + 1) * n];
            let distance = |c: usize| -> f64 {
                centres[c * n..(c + 1) * n]
                    .iter()
                    .zip(p)
                    .map(|(a, b)| (a - b) * (a - b))
                    .sum()
            };
            *slot = (0..centres.len() / n)
                .min_by(|&a, &b| distance(a).total_cmp(&distance(b)))
                .unwrap_or(0);
        }
        let mut sums = vec![0.0; centres.len()];
        let mut counts = vec![0usize; centres.len() / n];
        for (r, &c) in nearest.iter().enumerate() {
            counts[c] += 1;
            for i in 0..n {
                sums[c * n + i] += points[r * n + i];
            }
        }
        for (c, &count) in counts.iter().enumerate() {
            if count > 0 {
                for i in 0..n {
                    centres[c * n + i] = sums[c * n + i] / count as f64;
                }
            }
        }
    }
    centres
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::hyperchaos::{Hyperchaos8dConfig, Hyperchaos8dModel};

    #[test]
    fn the_design_takes_the_warm_start_loop_when_asked_and_refuses_one_it_cannot_use() {
        let model = Hyperchaos8dModel::new(&Hyperchaos8dConfig::default());
        let lqr = PretrainConfig::default();
        let warm = PretrainConfig {
            closed_loop: PretrainLoop::WarmStart,
            ..Default::default()
        };
        // A stable loop unlike the LQR's: every mode decays at its own rate 1..8.
        let a_cl = DMatrix::from_diagonal(&nalgebra::DVector::from_fn(8, |i, _| -(i as f64 + 1.0)));
        let design = LinearDesign::of(&model, &warm, Some(a_cl.clone())).unwrap();
        assert_eq!(design.closed_loop, a_cl);
        // A_cl^T P + P A_cl = -I: P = diag(1 / (2 (i + 1))).
        for i in 0..8 {
            assert!((design.lyapunov[(i, i)] - 0.5 / (i as f64 + 1.0)).abs() < 1e-12);
        }
        // The LQR's loop: with "lqr" a given loop is ignored, and without one "warm_start"
        // falls back to it.
        let of_lqr = LinearDesign::of(&model, &lqr, None).unwrap();
        for design in [
            LinearDesign::of(&model, &lqr, Some(a_cl.clone())).unwrap(),
            LinearDesign::of(&model, &warm, None).unwrap(),
        ] {
            assert_eq!(design.closed_loop, of_lqr.closed_loop);
        }
        // An unstable loop or one of the wrong size is a clear error.
        let mut unstable = a_cl.clone();
        unstable[(3, 3)] = 0.5;
        let refused = LinearDesign::of(&model, &warm, Some(unstable)).unwrap_err();
        assert!(refused.to_string().contains("not stable"), "{refused}");
        let refused = LinearDesign::of(&model, &warm, Some(DMatrix::identity(3, 3))).unwrap_err();
        assert!(refused.to_string().contains("3x3"), "{refused}");
    }

    #[test]
    fn k_means_finds_two_separated_clusters() {
        // 1-D points around -5 and +5; the first two points start in the same cluster.
        let points = [-5.1, -4.9, 4.8, 5.2, -5.0, 5.0];
        let mut centres = k_means(&points, 1, 2, 10);
        centres.sort_by(f64::total_cmp);
        assert!(
            (centres[0] + 5.0).abs() < 1e-12 && (centres[1] - 5.0).abs() < 1e-12,
            "{centres:?}"
        );
    }
}
