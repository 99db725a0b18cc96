//! Under the reference controller (feedback linearization + LQR) the error of `hyperchaos8d`
//! is an Ornstein–Uhlenbeck process near the target. Its stationary spread, and the mean IAE
//! and ISE of the paper's protocol, must match the analytic sampled-data prediction of
//! `eval::prediction` within sampling error.

use mtlhrl::control::Controller;
use mtlhrl::control::feedback_lqr::{FeedbackLinearizingLqr, FeedbackLqrConfig, LqrDesign};
use mtlhrl::eval::prediction::predict_hyperchaos_reference;
use mtlhrl::eval::protocol::{EvalConfig, evaluate};
use mtlhrl::plant::hyperchaos::{Hyperchaos8d, Hyperchaos8dConfig};
use mtlhrl::plant::{Plant, ResetOptions};

const PATHS: u64 = 4000;
/// Samples per path, one per second from t = 1 s: the slowest closed-loop mode decays at
/// 10.05 /s (see tests/it/reference_controller.rs), so samples 1 s apart correlate by e^-10 and
/// the start (e = 0) is forgotten by t = 1 s (covariance within e^-20 of stationary).
const SAMPLES_PER_PATH: usize = 10;

#[test]
fn stationary_error_variance_matches_the_sampled_ou_covariance() {
    let config = Hyperchaos8dConfig::default();
    let reference = FeedbackLqrConfig::default();
    let prediction = predict_hyperchaos_reference(&config, &reference).unwrap();
    let mut plant = Hyperchaos8d::new(config.clone()).unwrap();
    let mut controller = FeedbackLinearizingLqr::new(
        plant.dynamics(),
        &plant.spec().action_space,
        plant.spec().dt,
        &reference,
    )
    .unwrap();
    let start = ResetOptions {
        initial_state: Some(config.target.to_vec()),
        ..ResetOptions::default()
    };
    let steps_per_sample = (1.0 / config.dt).round() as usize;

    let (mut sum, mut sum_sq) = ([0.0f64; 8], [0.0f64; 8]);
    for seed in 0..PATHS {
        let mut observation = plant.reset(Some(seed), &start).unwrap().observation;
        for _ in 0..SAMPLES_PER_PATH {
            for _ in 0..steps_per_sample {
                let step = plant
                    .step(&controller.act(&observation, 0.0).unwrap())
                    .unwrap();
                assert!(
                    !step.info.action_clipped,
                    "near the target the loop must stay linear"
                );
                observation = step.observation;
            }
            for i in 0..8 {
                sum[i] += observation[i];
                sum_sq[i] += observation[i] * observation[i];
            }
        }
    }
    let n = (PATHS as usize * SAMPLES_PER_PATH) as f64;
    for i in 0..8 {
        let mean = sum[i] / n;
        let variance = (sum_sq[i] - n * mean * mean) / (n - 1.0);
        let predicted = prediction.stationary_std[i].powi(2);
        let continuous = prediction.continuous_stationary_std[i].powi(2);
        // The sample variance of n independent Gaussian samples has relative standard error
        // sqrt(2/(n-1)) = 0.71 % for n = 40000: 5 standard errors is 3.5 %, which still
        // separates the sampled-data variance from the continuous-time OU one (4.8 % to 40 %
        // apart, per component), so the test checks the discretization, not just the scale.
        let tolerance = 5.0 * (2.0 / (n - 1.0)).sqrt();
        let relative = variance / predicted - 1.0;
        eprintln!(
            "e{}: variance {variance:.6e}, predicted {predicted:.6e} ({:+.2} %), continuous OU {continuous:.6e}",
            i + 1,
            100.0 * relative
        );
        assert!(
            relative.abs() < tolerance,
            "e{}: variance {variance} vs predicted {predicted}",
            i + 1
        );
        // The mean is 0 within 5 standard errors.
        assert!(
            mean.abs() < 5.0 * (predicted / n).sqrt(),
            "e{}: mean {mean}",
            i + 1
        );
    }
}

#[test]
fn mean_iae_and_ise_over_seeds_match_the_prediction() {
    // The plant file's continuous design, and the training warm start: the design for the held
    // action with a gain near deadbeat, whose first steps clip.
    let sampled = FeedbackLqrConfig {
        design: LqrDesign::Sampled,
        action_weight: 1e-6,
        ..Default::default()
    };
    for reference in [FeedbackLqrConfig::default(), sampled] {
        mean_iae_and_ise_match_the_prediction(&reference);
    }
}

fn mean_iae_and_ise_match_the_prediction(reference: &FeedbackLqrConfig) {
    let config = Hyperchaos8dConfig::default();
    let prediction = predict_hyperchaos_reference(&config, reference).unwrap();
    let mut plant = Hyperchaos8d::new(config).unwrap();
    let mut controller = FeedbackLinearizingLqr::new(
        plant.dynamics(),
        &plant.spec().action_space,
        plant.spec().dt,
        reference,
    )
    .unwrap();
    let eval = EvalConfig {
        seeds: 100,
        ..Default::default()
    };
    let (report, _) = evaluate(&mut plant, &mut controller, "reference", &eval).unwrap();
    let k = eval.seeds as f64;
    for (name, mean, std, predicted) in [
        ("IAE", report.mean.iae, report.std.iae, prediction.iae),
        ("ISE", report.mean.ise, report.std.ise, prediction.ise),
    ] {
        // Sampling error of the mean over K seeds is std/sqrt(K); 5 of those bound it. The
        // prediction's own approximations (the first two clipped steps, the quadratic terms
        // near the target) are far smaller: 0.1 % of IAE in the 20-seed run of docs/plants.md.
        let tolerance = 5.0 * std / k.sqrt();
        eprintln!(
            "{:?}, R = {}: {name} measured {mean:.4} ± {:.4} (std of mean), predicted {predicted:.4}",
            reference.design,
            reference.action_weight,
            std / k.sqrt()
        );
        assert!(
            (mean - predicted).abs() < tolerance,
            "{name}: {mean} vs {predicted} (tolerance {tolerance})"
        );
    }
}
