//! The reference controller of `hyperchaos8d`: the LQR design against an independent solver,
//! the quadratic Lyapunov function it provides, and the noise-free closed loop.

use mtlhrl::control::Controller;
use mtlhrl::control::feedback_lqr::{FeedbackLinearizingLqr, FeedbackLqrConfig};
use mtlhrl::eval::protocol::rollout;
use mtlhrl::plant::hyperchaos::{Hyperchaos8d, Hyperchaos8dConfig};
use mtlhrl::plant::{Plant, ResetOptions};
use nalgebra::DMatrix;

fn design() -> (Hyperchaos8d, FeedbackLinearizingLqr) {
    let plant = Hyperchaos8d::new(Hyperchaos8dConfig::default()).unwrap();
    let controller = FeedbackLinearizingLqr::new(
        plant.dynamics(),
        &plant.spec().action_space,
        plant.spec().dt,
        &FeedbackLqrConfig::default(),
    )
    .unwrap();
    (plant, controller)
}

#[test]
fn lqr_design_agrees_with_scipy() {
    let (_, controller) = design();
    let lqr = controller.design();
    let mut eigen: Vec<_> = lqr
        .closed_loop
        .complex_eigenvalues()
        .iter()
        .copied()
        .collect();
    eigen.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    // scipy.linalg.solve_continuous_are(A, -I, I, 0.01 I) on the same A = df/de(0), as
    // eigenvalues of A - BK (scipy 1.17.1, an independent Riccati solver).
    let scipy = [
        (-31.214966060044702, -9.284690184716),
        (-31.214966060044702, 9.284690184716),
        (-10.158193157012837, -0.902796970045201),
        (-10.158193157012837, 0.902796970045201),
        (-10.142677087305737, 0.0),
        (-10.05632934643382, 0.0),
        (-10.045280890919727, -0.5403494483431142),
        (-10.045280890919727, 0.5403494483431142),
    ];
    for (ours, (re, im)) in eigen.iter().zip(scipy) {
        assert!(
            (ours.re - re).abs() < 1e-8 && (ours.im - im).abs() < 1e-8,
            "{ours} vs {re}{im:+}i"
        );
    }
    // Its trace, again from scipy: tr P = 1.1203588664998843.
    assert!(
        (lqr.riccati.trace() - 1.1203588664998843).abs() < 1e-10,
        "{}",
        lqr.riccati.trace()
    );
}

#[test]
fn riccati_solution_is_a_quadratic_lyapunov_function_of_the_closed_loop() {
    let (_, controller) = design();
    let lqr = controller.design();
    let p = &lqr.riccati;
    assert!(
        p.clone().cholesky().is_some(),
        "P must be positive definite"
    );
    assert!((p - p.transpose()).amax() < 1e-12);
    // d/dt e'Pe = e'(P A_cl + A_cl' P) e = -e'(Q + K'RK) e < 0 along the noise-free loop.
    let decrease = p * &lqr.closed_loop + lqr.closed_loop.transpose() * p;
    let expected = -(DMatrix::identity(8, 8) + lqr.gain.transpose() * &lqr.gain * 0.01);
    assert!(
        (&decrease - &expected).amax() < 1e-9,
        "{}",
        (&decrease - &expected).amax()
    );
}

#[test]
fn noise_free_closed_loop_reaches_the_target_within_the_bounds() {
    let config = Hyperchaos8dConfig {
        process_noise_variance: 0.0,
        ..Default::default()
    };
    let mut plant = Hyperchaos8d::new(config).unwrap();
    let mut controller = FeedbackLinearizingLqr::new(
        plant.dynamics(),
        &plant.spec().action_space,
        plant.spec().dt,
        &FeedbackLqrConfig::default(),
    )
    .unwrap();
    let trajectory = rollout(&mut plant, &mut controller, 0, &ResetOptions::default()).unwrap();
    let norm = |e: &Vec<f64>| e.iter().map(|v| v * v).sum::<f64>().sqrt();
    // Slowest mode -10.05 /s: after 2 s the error is below |e0| e^-20 ≈ 1e-8 (with margin).
    let at_2s = norm(&trajectory.errors[200]);
    assert!(at_2s < 1e-6, "|e(2 s)| = {at_2s}");
    assert!(norm(trajectory.errors.last().unwrap()) < 1e-12);
    assert!(
        trajectory
            .actions
            .iter()
            .flatten()
            .all(|u| u.abs() <= 100.0)
    );
    // Holding the target needs u = -f(x_d).
    let hold = [-1.0, -76.0, 1.0, 6.0, 1.2, 0.1, 0.1, 0.0];
    let last = trajectory.actions.last().unwrap();
    assert!(
        last.iter().zip(hold).all(|(u, h)| (u - h).abs() < 1e-9),
        "{last:?}"
    );
}

#[test]
fn actions_are_clipped_to_the_action_space() {
    let (plant, mut controller) = design();
    // A far error asks for far more than 100.
    let u = controller.act(&[50.0; 8], 0.0).unwrap();
    assert!(
        u.iter()
            .all(|u| u.abs() <= plant.spec().action_space.high[0])
    );
    assert!(u.iter().any(|u| u.abs() == 100.0));
}

#[test]
fn the_sampled_design_stays_within_a_held_action_and_beats_the_best_continuous_one() {
    use mtlhrl::control::feedback_lqr::LqrDesign;
    use mtlhrl::eval::prediction::predict_hyperchaos_reference;
    let plant = Hyperchaos8d::new(Hyperchaos8dConfig::default()).unwrap();
    let dt = plant.spec().dt;
    let config = |design, action_weight| FeedbackLqrConfig {
        design,
        action_weight,
        ..Default::default()
    };
    // The best continuous design on the protocol (R = 1e-4) and the training warm start.
    let continuous = config(LqrDesign::Continuous, 1e-4);
    let sampled = config(LqrDesign::Sampled, 1e-6);
    let e1_gain = |c: &FeedbackLqrConfig| {
        let law = FeedbackLinearizingLqr::new(plant.dynamics(), &plant.spec().action_space, dt, c)
            .unwrap();
        law.design().gain[(0, 0)].abs() * dt
    };
    // e1's own mode, e1' = -gamma1 e1 - k e1 with k held for dt, is cancelled in one period
    // (deadbeat) at |k| dt = gamma1 dt e^(-gamma1 dt) / (1 - e^(-gamma1 dt)) = 0.951; a larger
    // gain overshoots every period. The continuous gain is past it, the sampled one is not.
    let decay = (-10.0 * dt).exp();
    let deadbeat = 10.0 * dt * decay / (1.0 - decay);
    let (fast, held) = (e1_gain(&continuous), e1_gain(&sampled));
    eprintln!("|K11| dt: continuous {fast}, sampled {held}, deadbeat {deadbeat}");
    assert!(
        fast > deadbeat + 0.1,
        "|K11| dt {fast} vs deadbeat {deadbeat}"
    );
    assert!(
        held <= deadbeat + 1e-3,
        "|K11| dt {held} vs deadbeat {deadbeat}"
    );
    // The exact sampled-data prediction of the protocol's mean IAE (tests/it/ou_statistics.rs
    // checks it against simulation for both designs, within 0.1 % of IAE); measured over 20
    // seeds: 2.1731 (continuous) and 2.1486 (sampled).
    let plant_config = Hyperchaos8dConfig::default();
    let iae = |c| predict_hyperchaos_reference(&plant_config, c).unwrap().iae;
    let (iae_continuous, iae_sampled) = (iae(&continuous), iae(&sampled));
    assert!(
        iae_sampled < iae_continuous - 0.01,
        "predicted IAE {iae_sampled} (sampled) vs {iae_continuous} (continuous)"
    );
}

/// `d/de f(0, e, u(e))` at e = 0 by central differences, u the law's action on an observation
/// whose leading `n` entries (the error the law reads) are e and whose rest is `rest`.
fn closed_loop_jacobian(
    model: &dyn mtlhrl::model::Dynamics,
    law: &mut dyn Controller,
    rest: &[f64],
) -> DMatrix<f64> {
    let n = model.state_dim();
    let h = 1e-6;
    let mut jacobian = DMatrix::zeros(n, n);
    for j in 0..n {
        let at = |sign: f64, law: &mut dyn Controller| {
            let mut e = vec![0.0; n];
            e[j] = sign * h;
            let observation: Vec<f64> = e.iter().chain(rest).copied().collect();
            let u = law.act_fresh(&[observation], &[0.0]).unwrap().remove(0);
            model.drift(0.0, &e, &u).unwrap()
        };
        let column = (at(1.0, law) - at(-1.0, law)) / (2.0 * h);
        jacobian.set_column(j, &column);
    }
    jacobian
}

#[test]
fn each_reference_law_reports_the_closed_loop_it_makes() {
    use mtlhrl::control::computed_torque::{ComputedTorque, ComputedTorqueConfig, ObserverConfig};
    use mtlhrl::control::feedback_lqr::LqrDesign;
    use mtlhrl::plant::arm::{Arm, ArmConfig, ID};
    // The closed loop V is pretrained on (`mtlhrl.pretrain.closed_loop = "warm_start"`) must be
    // the one the law closes: against the model's drift under the law's own actions.
    let (plant, _) = design();
    for (design, action_weight) in [(LqrDesign::Continuous, 0.01), (LqrDesign::Sampled, 1e-6)] {
        let config = FeedbackLqrConfig {
            design,
            action_weight,
            ..Default::default()
        };
        let dt = plant.spec().dt;
        let mut law =
            FeedbackLinearizingLqr::new(plant.dynamics(), &plant.spec().action_space, dt, &config)
                .unwrap();
        let claimed = law.linear_closed_loop().unwrap();
        let measured = closed_loop_jacobian(plant.dynamics().as_ref(), &mut law, &[]);
        let gap = (&claimed - &measured).abs().max();
        assert!(gap < 1e-6 * claimed.abs().max(), "{design:?}: {gap}");
    }
    let mut arm = Arm::new(ID, ArmConfig::default()).unwrap();
    let observation = arm
        .reset(Some(0), &ResetOptions::default())
        .unwrap()
        .observation;
    for observer in [false, true] {
        let config = ComputedTorqueConfig {
            natural_frequency: 30.0,
            damping_ratio: 1.5,
            observer: ObserverConfig {
                enabled: observer,
                ..Default::default()
            },
        };
        let mut law =
            ComputedTorque::new(arm.dynamics(), &arm.spec().action_space, &config).unwrap();
        let claimed = law.linear_closed_loop().unwrap();
        // [0 I; -900 I -90 I]: kp = omega^2, kd = 2 zeta omega.
        assert_eq!(
            (claimed[(0, 5)], claimed[(5, 0)], claimed[(5, 5)]),
            (1.0, -900.0, -90.0)
        );
        let measured = closed_loop_jacobian(arm.dynamics().as_ref(), &mut law, &observation[10..]);
        let gap = (&claimed - &measured).abs().max();
        // Central differences of a drift whose entries reach ~1e3: 1e-4 of the largest.
        assert!(
            gap < 1e-4 * claimed.abs().max(),
            "observer {observer}: {gap}"
        );
    }
}
