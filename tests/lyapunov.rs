//! The neural Lyapunov function and its generator against finite differences, in f64 (this test
//! process configures burn's float type once, before any tensor exists): V(0) = 0 < V(e), the
//! first directional derivative (grad V . f), the trace term 1/2 Tr(sigma^T Hess V sigma), and the
//! gradients of the Lyapunov loss E[max(0, LV + alpha V - beta)^2] with respect to V's parameters.

use std::sync::Once;

use burn::module::{Module, ModuleMapper, ModuleVisitor, Param};
use burn::tensor::{Device, FloatDType, Tensor, TensorData};
use mtlhrl::learn::lyapunov::{LyapunovConfig, LyapunovForm, NeuralLyapunov};
use mtlhrl::learn::{autodiff, batch, cpu, seed_backend, values};
use mtlhrl::model::Dynamics;
use mtlhrl::plant::hyperchaos::{Hyperchaos8dConfig, Hyperchaos8dModel};
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};
use rand_xoshiro::Xoshiro256PlusPlus;

const N: usize = 8;
const BATCH: usize = 6;

fn f64_backend() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let mut device = Device::flex();
        device
            .configure(FloatDType::F64)
            .expect("f64 before any tensor");
    });
}

/// Random error states and the hyperchaos8d model's drift and diffusion columns there.
fn points() -> (Vec<f64>, Vec<f64>, Vec<Vec<f64>>) {
    let model = Hyperchaos8dModel::new(&Hyperchaos8dConfig::default());
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(11);
    let normal = Normal::new(0.0, 0.7).unwrap();
    let (mut e, mut f) = (Vec::new(), Vec::new());
    let mut sigma = vec![Vec::new(); N];
    for _ in 0..BATCH {
        let point: Vec<f64> = (0..N).map(|_| normal.sample(&mut rng)).collect();
        let u: Vec<f64> = (0..N).map(|_| normal.sample(&mut rng)).collect();
        f.extend(model.drift(0.0, &point, &u).unwrap().iter());
        let s = model.diffusion(0.0, &point, &u).unwrap();
        for (j, column) in sigma.iter_mut().enumerate() {
            column.extend(s.column(j).iter());
        }
        e.extend(point);
    }
    (e, f, sigma)
}

fn lyapunov(device: &Device) -> NeuralLyapunov {
    lyapunov_of(LyapunovForm::Mlp, device)
}

/// A small V of either form: 6 MLP features, or 6 RBF centres.
fn lyapunov_of(form: LyapunovForm, device: &Device) -> NeuralLyapunov {
    seed_backend(4);
    let config = LyapunovConfig {
        feature_dim: 6,
        centres: 6,
        form,
        ..Default::default()
    };
    NeuralLyapunov::new(&config, N, device).unwrap()
}

fn v(net: &NeuralLyapunov, e: &[f64]) -> Vec<f64> {
    values(net.value(batch(e, BATCH, N, &cpu()))).unwrap()
}

fn shifted(e: &[f64], d: &[f64], h: f64) -> Vec<f64> {
    e.iter().zip(d).map(|(a, b)| a + h * b).collect()
}

#[test]
fn v_vanishes_at_zero_and_is_positive_elsewhere() {
    f64_backend();
    for form in [LyapunovForm::Mlp, LyapunovForm::Rbf] {
        let net = lyapunov_of(form, &cpu());
        let (e, _, _) = points();
        assert!(v(&net, &e).iter().all(|x| *x > 0.0), "{form:?}");
        let zero = values(net.value(batch(&[0.0; N], 1, N, &cpu()))).unwrap();
        assert_eq!(zero, vec![0.0], "{form:?}");
    }
}

/// hyperchaos8d's linear design and a 1500-step pretraining config (f64 backend on).
fn hyperchaos_design() -> (
    mtlhrl::learn::lyapunov::LinearDesign,
    mtlhrl::learn::lyapunov::PretrainConfig,
) {
    use mtlhrl::learn::lyapunov::{LinearDesign, PretrainConfig};
    f64_backend();
    let model = Hyperchaos8dModel::new(&Hyperchaos8dConfig::default());
    let config = PretrainConfig {
        steps: 1500,
        ..Default::default()
    };
    (LinearDesign::of(&model, &config, None).unwrap(), config)
}

#[test]
fn rbf_pretraining_fits_the_quadratic() {
    use mtlhrl::learn::lyapunov::sample_ball;
    let (design, config) = hyperchaos_design();
    seed_backend(3);
    let rbf = LyapunovConfig {
        form: LyapunovForm::Rbf,
        ..Default::default()
    };
    let net = NeuralLyapunov::new(&rbf, N, &autodiff()).unwrap();
    let mut noise = mtlhrl::learn::noise::NoiseStream::new(1);
    let (net, report) = net.pretrain(&design, &config, &mut noise).unwrap();
    let net = net.valid();
    let rows = 500;
    let points = sample_ball(
        &mut mtlhrl::learn::noise::NoiseStream::new(77),
        rows,
        N,
        1.0,
    );
    let value = values(net.value(batch(&points, rows, N, &cpu()))).unwrap();
    let rms = (points
        .chunks(N)
        .zip(&value)
        .map(|(e, v)| ((v - design.quadratic(e)) / design.quadratic(e)).powi(2))
        .sum::<f64>()
        / rows as f64)
        .sqrt();
    eprintln!(
        "rbf pretraining: train {:.4}, test {rms:.4}",
        report.value_error
    );
    assert!(
        rms < 0.05,
        "relative RMS error of the RBF V vs e^T P e: {rms}"
    );
}

#[test]
fn the_generator_matches_finite_differences() {
    for form in [LyapunovForm::Mlp, LyapunovForm::Rbf] {
        generator_matches_finite_differences(form);
    }
}

fn generator_matches_finite_differences(form: LyapunovForm) {
    f64_backend();
    let net = lyapunov_of(form, &cpu());
    let (e, f, sigma) = points();
    let columns: Vec<Tensor<2>> = sigma.iter().map(|c| batch(c, BATCH, N, &cpu())).collect();
    let generator = net
        .generator(
            batch(&e, BATCH, N, &cpu()),
            batch(&f, BATCH, N, &cpu()),
            &columns,
        )
        .unwrap();
    assert_eq!(values(generator.value.clone()).unwrap(), v(&net, &e));
    let drift_term = values(generator.drift_term.clone()).unwrap();
    let diffusion_term = values(generator.diffusion_term.clone()).unwrap();

    // grad V . f by central differences along f scaled to unit length per point (|f| reaches
    // ~100 here, and the O(h^2) error grows with |f|^3): truncation ~1e-11, rounding ~1e-11.
    let h = 1e-5;
    let norms: Vec<f64> = f
        .chunks(N)
        .map(|r| r.iter().map(|x| x * x).sum::<f64>().sqrt())
        .collect();
    let unit: Vec<f64> = f
        .iter()
        .enumerate()
        .map(|(i, x)| x / norms[i / N])
        .collect();
    let (plus, minus) = (
        v(&net, &shifted(&e, &unit, h)),
        v(&net, &shifted(&e, &unit, -h)),
    );
    for k in 0..BATCH {
        let fd = norms[k] * (plus[k] - minus[k]) / (2.0 * h);
        assert!(
            (fd - drift_term[k]).abs() <= 1e-8 * (1.0 + fd.abs()),
            "{k}: {fd} vs {}",
            drift_term[k]
        );
    }
    // 1/2 sum_j D^2_{sigma_j} V by second differences: O(h^2) truncation plus O(eps/h^2) rounding,
    // ~1e-8 at h = 1e-4.
    let h = 1e-4;
    let center = v(&net, &e);
    let mut fd = [0.0; BATCH];
    for column in &sigma {
        let (plus, minus) = (
            v(&net, &shifted(&e, column, h)),
            v(&net, &shifted(&e, column, -h)),
        );
        for k in 0..BATCH {
            fd[k] += 0.5 * (plus[k] - 2.0 * center[k] + minus[k]) / (h * h);
        }
    }
    for k in 0..BATCH {
        assert!(
            (fd[k] - diffusion_term[k]).abs() <= 1e-6 * (1.0 + fd[k].abs()),
            "{k}: {} vs {}",
            fd[k],
            diffusion_term[k]
        );
    }
}

/// Adds `h` to entry `index` of the `which`-th float parameter (in visiting order).
struct Nudge {
    which: usize,
    index: usize,
    h: f64,
    seen: usize,
}

impl ModuleMapper for Nudge {
    fn map_float<const D: usize>(&mut self, param: Param<Tensor<D>>) -> Param<Tensor<D>> {
        let hit = self.seen == self.which;
        self.seen += 1;
        if !hit {
            return param;
        }
        let (index, h) = (self.index, self.h);
        param.map(|t| {
            let (shape, device) = (t.shape(), t.device());
            let mut flat: Vec<f64> = t.into_data().convert::<f64>().try_into_vec().unwrap();
            flat[index] += h;
            Tensor::from_data(TensorData::new(flat, shape), &device)
        })
    }
}

/// Each float parameter's gradient, flattened, in visiting order.
struct Grads<'a>(&'a burn::tensor::Gradients, Vec<Vec<f64>>);

impl ModuleVisitor for Grads<'_> {
    fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<D>>) {
        let g = param
            .val()
            .grad(self.0)
            .map(|g| values(g).unwrap())
            .unwrap_or_default();
        self.1.push(g);
    }
}

#[test]
fn the_lyapunov_loss_gradients_match_finite_differences() {
    // Parameters in visiting order. MLP: each feature layer's weight and bias, then the
    // Cholesky factor; RBF: the centres (6 x 8), the log widths (1 x 6), the Cholesky factor.
    loss_gradients_match_finite_differences(LyapunovForm::Mlp, |count| {
        vec![
            (0, 0),
            (0, 13),
            (1, 3),
            (3, 5),
            (count - 2, 1),
            (count - 1, 0),
            (count - 1, 7),
        ]
    });
    loss_gradients_match_finite_differences(LyapunovForm::Rbf, |_| {
        vec![
            (0, 0),
            (0, 13),
            (0, 47),
            (1, 2),
            (1, 5),
            (2, 0),
            (2, 7),
            (2, 35),
        ]
    });
}

fn loss_gradients_match_finite_differences(
    form: LyapunovForm,
    parameters: impl Fn(usize) -> Vec<(usize, usize)>,
) {
    f64_backend();
    // beta < 0 puts every point in the hinge's active part, where it is smooth.
    let (alpha, beta) = (0.5, -10.0);
    let (e, f, sigma) = points();
    let loss = |net: &NeuralLyapunov, device: &Device| -> Tensor<1> {
        let columns: Vec<Tensor<2>> = sigma.iter().map(|c| batch(c, BATCH, N, device)).collect();
        let g = net
            .generator(
                batch(&e, BATCH, N, device),
                batch(&f, BATCH, N, device),
                &columns,
            )
            .unwrap();
        let violation = (g.lv() + g.value.mul_scalar(alpha))
            .sub_scalar(beta)
            .clamp_min(0.0);
        violation.square().mean()
    };
    let net = lyapunov_of(form, &autodiff());
    let grads = loss(&net, &autodiff()).backward();
    let mut analytic = Grads(&grads, Vec::new());
    net.visit(&mut analytic);
    let count = analytic.1.len();
    // The finite differences perturb plain copies of this very network (a second network drawn
    // from the same seed is initialized lazily, so its values depend on what else drew first).
    let h = 1e-6;
    for (which, index) in parameters(count) {
        let at = |sign: f64| {
            let nudged = net.valid().map(&mut Nudge {
                which,
                index,
                h: sign * h,
                seen: 0,
            });
            values(loss(&nudged, &cpu())).unwrap()[0]
        };
        let fd = (at(1.0) - at(-1.0)) / (2.0 * h);
        let got = analytic.1[which][index];
        // Central differences of the f64 loss at h = 1e-6: truncation ~1e-12, rounding ~1e-10
        // relative to the loss.
        assert!(
            (fd - got).abs() <= 1e-6 * (1.0 + fd.abs()),
            "{form:?} param {which}[{index}]: {fd} vs {got}"
        );
    }
}

#[test]
fn the_hutchinson_estimate_is_unbiased_for_the_trace() {
    f64_backend();
    let net = lyapunov(&cpu());
    let (e, f, _) = points();
    // A dense random diffusion (a diagonal one would make Rademacher probes exact).
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(5);
    let normal = Normal::new(0.0, 0.5).unwrap();
    let columns: Vec<Tensor<2>> = (0..N)
        .map(|_| {
            let c: Vec<f64> = (0..BATCH * N).map(|_| normal.sample(&mut rng)).collect();
            batch(&c, BATCH, N, &cpu())
        })
        .collect();
    let (e, f) = (batch(&e, BATCH, N, &cpu()), batch(&f, BATCH, N, &cpu()));
    let exact = values(
        net.generator(e.clone(), f.clone(), &columns)
            .unwrap()
            .diffusion_term,
    )
    .unwrap();
    let mut noise = mtlhrl::learn::noise::NoiseStream::new(9);
    let draws = 400;
    let mut samples = vec![Vec::new(); BATCH];
    for _ in 0..draws {
        let one = net
            .generator_estimated(e.clone(), f.clone(), &columns, 1, &mut noise)
            .unwrap();
        for (k, v) in values(one.diffusion_term).unwrap().into_iter().enumerate() {
            samples[k].push(v);
        }
    }
    for k in 0..BATCH {
        let mean = samples[k].iter().sum::<f64>() / draws as f64;
        let var = samples[k].iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (draws - 1) as f64;
        // One probe per draw: the mean of 400 i.i.d. unbiased estimates is within 5 standard
        // errors of the exact trace unless the estimator is biased (or the trace term is wrong).
        let se = (var / draws as f64).sqrt();
        assert!(
            (mean - exact[k]).abs() < 5.0 * se + 1e-12,
            "{k}: mean {mean} exact {} se {se}",
            exact[k]
        );
        assert!(se > 0.0, "a dense sigma must make single probes noisy");
    }
}

#[test]
fn pretraining_fits_the_lqr_quadratic_and_decreases_along_the_closed_loop() {
    use mtlhrl::learn::lyapunov::sample_ball;
    let (design, config) = hyperchaos_design();
    // The design itself: A_cl^T P + P A_cl = -I, P symmetric positive definite.
    let (a, p) = (&design.closed_loop, &design.lyapunov);
    let residual = a.transpose() * p + p * a + nalgebra::DMatrix::<f64>::identity(N, N);
    assert!(
        residual.amax() < 1e-9,
        "Lyapunov residual {}",
        residual.amax()
    );
    assert!(
        p.clone().cholesky().is_some(),
        "P must be positive definite"
    );

    seed_backend(3);
    let net = NeuralLyapunov::new(&LyapunovConfig::default(), N, &autodiff()).unwrap();
    let mut noise = mtlhrl::learn::noise::NoiseStream::new(1);
    let (net, report) = net.pretrain(&design, &config, &mut noise).unwrap();
    let net = net.valid();
    assert_eq!(report.steps, 1500);

    // Fresh points: V within 10 % of e^T P e (RMS), and dV/dt along de = A_cl e negative at
    // every point with |e| >= 0.05 (the linear closed loop's e^T P e decreases at rate |e|^2).
    let rows = 1000;
    let points = sample_ball(
        &mut mtlhrl::learn::noise::NoiseStream::new(77),
        rows,
        N,
        1.0,
    );
    let e = nalgebra::DMatrix::from_row_slice(rows, N, &points);
    let f = &e * a.transpose();
    let f_rows: Vec<f64> = f.transpose().iter().copied().collect();
    let generator = net
        .generator(
            batch(&points, rows, N, &cpu()),
            batch(&f_rows, rows, N, &cpu()),
            &[],
        )
        .unwrap();
    let value = values(generator.value).unwrap();
    let decrease = values(generator.drift_term).unwrap();
    let mut squared_error = 0.0;
    for k in 0..rows {
        let point = &points[k * N..(k + 1) * N];
        let q = design.quadratic(point);
        squared_error += ((value[k] - q) / q).powi(2);
        let norm = point.iter().map(|x| x * x).sum::<f64>().sqrt();
        if norm >= 0.05 {
            assert!(
                decrease[k] < 0.0,
                "LV = {} >= 0 at |e| = {norm}",
                decrease[k]
            );
        }
    }
    let rms = (squared_error / rows as f64).sqrt();
    // The fit reaches < 1 % on these settings; 5 % leaves room for other seeds and platforms
    // while still failing a fit that only gets the scale right.
    assert!(rms < 0.05, "relative RMS error of V vs e^T P e: {rms}");
    eprintln!(
        "pretraining: train value error {:.4}, decrease error {:.4}; test value error {rms:.4}",
        report.value_error, report.decrease_error
    );
}

#[test]
fn the_gradient_composes_the_drift_term_of_a_shifted_action() {
    // The MTLHRL actor's constraint uses LV(u_s + du) = LV(u_s) + grad V . B du for drifts affine
    // in u: check grad V (reverse mode) against the generator's drift term (forward-mode
    // tangents) at the shifted drift.
    f64_backend();
    let net = lyapunov(&cpu());
    let model = Hyperchaos8dModel::new(&Hyperchaos8dConfig::default());
    let (e, f, _) = points();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(8);
    let normal = Normal::new(0.0, 1.0).unwrap();
    let b = model.input_matrix(0.0, &e[..N], &[0.0; N]).unwrap();
    let du: Vec<f64> = (0..BATCH * N).map(|_| normal.sample(&mut rng)).collect();
    let mut shifted = f.clone();
    for k in 0..BATCH {
        for j in 0..N {
            for i in 0..N {
                shifted[k * N + i] += b[(i, j)] * du[k * N + j];
            }
        }
    }
    let at = |drift: &[f64]| {
        values(
            net.generator(
                batch(&e, BATCH, N, &cpu()),
                batch(drift, BATCH, N, &cpu()),
                &[],
            )
            .unwrap()
            .drift_term,
        )
        .unwrap()
    };
    let (base, want) = (at(&f), at(&shifted));
    let gradient = values(net.gradient(batch(&e, BATCH, N, &cpu())).unwrap()).unwrap();
    for k in 0..BATCH {
        let got = base[k]
            + (0..N)
                .map(|j| {
                    let along_b: f64 = (0..N).map(|i| b[(i, j)] * gradient[k * N + i]).sum();
                    du[k * N + j] * along_b
                })
                .sum::<f64>();
        // f64 throughout: agreement to rounding.
        assert!(
            (got - want[k]).abs() <= 1e-9 * (1.0 + want[k].abs()),
            "{k}: {got} vs {}",
            want[k]
        );
    }
}
