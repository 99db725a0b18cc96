//! Euler–Maruyama strong convergence on the hyperchaotic drift: the error at T against a fine
//! reference solution falls as the substep shrinks, at strong order 1 (the order of EM for
//! additive noise, where Milstein's correction vanishes), both without noise and with one
//! Brownian path shared by every step size.

use mtlhrl::plant::hyperchaos::{Hyperchaos8dConfig, Hyperchaos8dModel};
use mtlhrl::plant::noise::{GaussianStream, StreamId};
use mtlhrl::plant::sde::euler_maruyama_step;

const T: f64 = 0.1;
const FINEST: u32 = 14; // reference: 2^14 substeps over T
const LEVELS: [u32; 4] = [5, 6, 7, 8];

/// Solves from the paper's x(0) with the target's holding action plus a constant offset (so the
/// path moves) at 2^level steps, using the fine Brownian increments summed in blocks.
fn solve(model: &Hyperchaos8dModel, fine_increments: &[[f64; 8]], level: u32) -> [f64; 8] {
    let u = [-1.0 + 20.0, -76.0, 1.0, 6.0 - 10.0, 1.2, 0.1, 0.1, 0.0];
    let mut x = Hyperchaos8dConfig::default().initial_state;
    let steps = 1usize << level;
    let block = fine_increments.len() / steps;
    let h = T / steps as f64;
    for chunk in fine_increments.chunks(block) {
        let mut increment = [0.0; 8];
        for dw in chunk {
            for i in 0..8 {
                increment[i] += dw[i];
            }
        }
        euler_maruyama_step(
            &mut x,
            h,
            |x| {
                let f = model.physical_drift(x);
                std::array::from_fn(|i| f[i] + u[i])
            },
            &increment,
        );
    }
    x
}

/// Mean |X_h(T) - X_ref(T)|_2 over `paths` paths, per level.
fn strong_errors(sigma: f64, paths: u64) -> Vec<f64> {
    let model = Hyperchaos8dModel::new(&Hyperchaos8dConfig::default());
    let fine = 1usize << FINEST;
    let scale = sigma * (T / fine as f64).sqrt();
    let mut errors = vec![0.0; LEVELS.len()];
    for path in 0..paths {
        let mut stream = GaussianStream::new(path, StreamId::Process);
        let increments: Vec<[f64; 8]> = (0..fine)
            .map(|_| std::array::from_fn(|_| scale * stream.standard_normal()))
            .collect();
        let reference = solve(&model, &increments, FINEST);
        for (k, level) in LEVELS.iter().enumerate() {
            let x = solve(&model, &increments, *level);
            errors[k] += (0..8)
                .map(|i| (x[i] - reference[i]).powi(2))
                .sum::<f64>()
                .sqrt()
                / paths as f64;
        }
    }
    errors
}

/// The slope of log(error) against log(h) by least squares.
fn observed_order(errors: &[f64]) -> f64 {
    let xs: Vec<f64> = LEVELS.iter().map(|l| -(*l as f64) * 2f64.ln()).collect();
    let ys: Vec<f64> = errors.iter().map(|e| e.ln()).collect();
    let (mx, my) = (xs.iter().sum::<f64>() / 4.0, ys.iter().sum::<f64>() / 4.0);
    let cov: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    cov / xs.iter().map(|x| (x - mx).powi(2)).sum::<f64>()
}

fn check(errors: &[f64]) {
    assert!(
        errors.windows(2).all(|w| w[1] < w[0]),
        "errors must fall with h: {errors:?}"
    );
    let order = observed_order(errors);
    eprintln!("strong errors {errors:?}, observed order {order:.3}");
    // Order 1 in theory; the band allows the pre-asymptotic curvature seen at these step sizes.
    assert!(
        (0.8..=1.25).contains(&order),
        "observed strong order {order}, errors {errors:?}"
    );
}

#[test]
fn noise_free_error_falls_at_first_order() {
    check(&strong_errors(0.0, 1));
}

#[test]
fn strong_error_with_a_shared_brownian_path_falls_at_first_order() {
    check(&strong_errors(0.1f64.sqrt(), 64));
}
