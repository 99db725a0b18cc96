//! The plant contract on `hyperchaos8d`: bit-identical replay, seeds and streams, truncation,
//! divergence without NaN, and bad actions refused with the state unchanged.

use mtlhrl::Error;
use mtlhrl::plant::hyperchaos::{Hyperchaos8d, Hyperchaos8dConfig};
use mtlhrl::plant::{ActionBounds, Plant, ResetOptions, Step};

fn plant(config: Hyperchaos8dConfig) -> Hyperchaos8d {
    Hyperchaos8d::new(config).unwrap()
}

/// A deterministic, state-independent action sequence that keeps the state bounded.
fn action(k: usize) -> Vec<f64> {
    let hold = [-1.0, -76.0, 1.0, 6.0, 1.2, 0.1, 0.1, 0.0];
    hold.iter()
        .enumerate()
        .map(|(i, u)| u + 5.0 * ((k + i) as f64 * 0.1).sin())
        .collect()
}

fn run(plant: &mut Hyperchaos8d, seed: u64, steps: usize) -> Vec<Step> {
    plant.reset(Some(seed), &ResetOptions::default()).unwrap();
    (0..steps)
        .map(|k| plant.step(&action(k)).unwrap())
        .collect()
}

fn bits(steps: &[Step]) -> Vec<u64> {
    steps
        .iter()
        .flat_map(|s| {
            s.observation
                .iter()
                .chain(&s.info.state)
                .chain(std::iter::once(&s.reward))
        })
        .map(|v| v.to_bits())
        .collect()
}

#[test]
fn same_seed_same_actions_replay_bit_for_bit() {
    let a = run(&mut plant(Hyperchaos8dConfig::default()), 42, 300);
    let b = run(&mut plant(Hyperchaos8dConfig::default()), 42, 300);
    assert_eq!(bits(&a), bits(&b));
    assert_eq!(a, b, "infos too");
    let c = run(&mut plant(Hyperchaos8dConfig::default()), 43, 300);
    assert_ne!(bits(&a), bits(&c), "another seed must give another path");
    // Reusing one plant: a reset with the seed forgets everything before it.
    let mut reused = plant(Hyperchaos8dConfig::default());
    run(&mut reused, 7, 50);
    assert_eq!(bits(&run(&mut reused, 42, 300)), bits(&a));
}

#[test]
fn a_reset_without_seed_continues_the_streams() {
    let mut p = plant(Hyperchaos8dConfig::default());
    let first = run(&mut p, 5, 10);
    assert_eq!(first[0].info.episode_seed, Some(5));
    let reset = p.reset(None, &ResetOptions::default()).unwrap();
    assert_eq!(reset.info.episode_seed, None);
    let continued = p.step(&action(0)).unwrap();
    // Not a replay of the seeded episode's first step: the noise stream went on.
    assert_ne!(continued.observation, first[0].observation);
    // The first reset ever without a seed draws one and reports it, so the episode can be replayed.
    let mut fresh = plant(Hyperchaos8dConfig::default());
    let drawn = fresh
        .reset(None, &ResetOptions::default())
        .unwrap()
        .info
        .episode_seed
        .unwrap();
    let step = fresh.step(&action(0)).unwrap();
    assert_eq!(
        run(&mut plant(Hyperchaos8dConfig::default()), drawn, 1)[0],
        step
    );
}

#[test]
fn the_horizon_truncates_and_then_steps_are_refused() {
    let mut p = plant(Hyperchaos8dConfig::default());
    let steps = run(&mut p, 0, 1000);
    assert!(steps[..999].iter().all(|s| !s.truncated && !s.terminated));
    let last = &steps[999];
    assert!(last.truncated && !last.terminated);
    assert!((last.info.time - 10.0).abs() < 1e-12 && last.info.step == 1000);
    let before = p.info().unwrap();
    assert!(matches!(p.step(&action(0)), Err(Error::NeedsReset { .. })));
    assert_eq!(p.info().unwrap(), before);
}

#[test]
fn stepping_before_any_reset_is_refused() {
    let mut p = plant(Hyperchaos8dConfig::default());
    assert!(matches!(p.step(&action(0)), Err(Error::NeedsReset { .. })));
    assert!(p.info().is_err());
}

fn assert_finite(step: &Step) {
    let values = step
        .observation
        .iter()
        .chain(&step.info.state)
        .chain(&step.info.error)
        .chain(std::iter::once(&step.reward));
    assert!(values.clone().all(|v| v.is_finite()), "{step:?}");
}

#[test]
fn leaving_the_bound_terminates_as_diverged() {
    // Uncontrolled, the chaotic flow leaves |x_i| <= 5 within a few seconds.
    let mut p = plant(Hyperchaos8dConfig {
        divergence_bound: 5.0,
        ..Default::default()
    });
    p.reset(Some(0), &ResetOptions::default()).unwrap();
    let last = loop {
        let step = p.step(&[0.0; 8]).unwrap();
        if step.terminated || step.truncated {
            break step;
        }
    };
    assert!(last.terminated && last.info.diverged, "{last:?}");
    assert!(
        last.info.state.iter().all(|x| x.abs() <= 5.0),
        "the reported state is the last one inside the bound"
    );
    assert_finite(&last);
    assert!(matches!(p.step(&[0.0; 8]), Err(Error::NeedsReset { .. })));
}

#[test]
fn runaway_growth_terminates_before_the_bound_is_passed() {
    // A huge step with full action: the x1 x2 terms square the state every step.
    let config = Hyperchaos8dConfig {
        dt: 0.5,
        substeps: 1,
        horizon: 100.0,
        divergence_bound: 1e150,
        ..Default::default()
    };
    let mut p = plant(config);
    p.reset(Some(0), &ResetOptions::default()).unwrap();
    let last = (0..200)
        .map(|_| p.step(&[100.0; 8]).unwrap())
        .inspect(assert_finite)
        .find(|s| s.terminated)
        .expect("must diverge");
    assert!(last.info.diverged && last.info.state.iter().all(|x| x.abs() <= 1e150));
}

#[test]
fn a_substep_that_overflows_to_infinity_never_leaves_the_plant() {
    // gamma_2 x1 = 1.7e308 * -1.1 overflows to -inf in the very first substep (then NaN).
    let mut gamma = Hyperchaos8dConfig::default().gamma;
    gamma[1] = 1.7e308;
    let mut p = plant(Hyperchaos8dConfig {
        gamma,
        ..Default::default()
    });
    let start = p.reset(Some(0), &ResetOptions::default()).unwrap();
    let step = p.step(&[0.0; 8]).unwrap();
    assert_finite(&step);
    assert!(step.terminated && step.info.diverged);
    assert_eq!(
        step.info.state, start.info.state,
        "the last finite state is reported"
    );
}

#[test]
fn bad_actions_are_refused_and_change_nothing() {
    let mut p = plant(Hyperchaos8dConfig::default());
    let mut twin = plant(Hyperchaos8dConfig::default());
    run(&mut p, 3, 10);
    run(&mut twin, 3, 10);
    let before = p.info().unwrap();
    let mut nan = action(0);
    nan[3] = f64::NAN;
    let mut inf = action(0);
    inf[7] = f64::NEG_INFINITY;
    let cases: Vec<(Vec<f64>, &str)> = vec![
        (vec![0.0; 7], "length 7, expected 8"),
        (vec![0.0; 9], "length 9, expected 8"),
        (nan, "action[3] is not finite (NaN)"),
        (inf, "action[7] is not finite (-inf)"),
    ];
    for (bad, message) in cases {
        let err = p.step(&bad).unwrap_err();
        assert!(err.to_string().contains(message), "{err}");
        assert_eq!(p.info().unwrap(), before);
    }
    // Unchanged includes the noise stream: the next good step equals the twin's.
    assert_eq!(
        p.step(&action(10)).unwrap(),
        twin.step(&action(10)).unwrap()
    );
}

#[test]
fn out_of_bounds_actions_are_clipped_or_rejected_as_configured() {
    let mut clip = plant(Hyperchaos8dConfig::default());
    clip.reset(Some(0), &ResetOptions::default()).unwrap();
    let step = clip
        .step(&[150.0, -250.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
        .unwrap();
    assert!(step.info.action_clipped);
    assert_eq!(step.info.applied_action.unwrap()[..2], [100.0, -100.0]);

    let mut reject = plant(Hyperchaos8dConfig {
        action_bounds: ActionBounds::Reject,
        ..Default::default()
    });
    reject.reset(Some(0), &ResetOptions::default()).unwrap();
    let before = reject.info().unwrap();
    let err = reject
        .step(&[0.0, -100.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
        .unwrap_err();
    assert_eq!(
        err,
        Error::ActionOutOfBounds {
            index: 1,
            value: -100.5,
            low: -100.0,
            high: 100.0
        }
    );
    assert_eq!(reject.info().unwrap(), before);
    assert!(
        reject.step(&[100.0; 8]).is_ok(),
        "the bound itself is inside"
    );
}

#[test]
fn a_bad_initial_state_is_refused_and_a_good_one_used() {
    let mut p = plant(Hyperchaos8dConfig::default());
    for bad in [vec![0.0; 3], vec![f64::NAN; 8], vec![1e9; 8]] {
        assert!(
            p.reset(
                Some(0),
                &ResetOptions {
                    initial_state: Some(bad),
                    ..ResetOptions::default()
                }
            )
            .is_err()
        );
    }
    let start = vec![0.5; 8];
    let reset = p
        .reset(
            Some(0),
            &ResetOptions {
                initial_state: Some(start.clone()),
                ..ResetOptions::default()
            },
        )
        .unwrap();
    assert_eq!(reset.info.state, start);
    assert_eq!(
        reset.observation,
        [0.5, 0.5, 0.5, 0.5, -0.5, -0.5, -0.5, -0.5]
    );
}

#[test]
fn reward_is_minus_the_weighted_square_error_on_the_true_state() {
    let mut p = plant(Hyperchaos8dConfig::default());
    p.reset(Some(9), &ResetOptions::default()).unwrap();
    let u = action(0);
    let step = p.step(&u).unwrap();
    let e2: f64 = step.info.error.iter().map(|e| e * e).sum();
    let u2: f64 = u.iter().map(|u| (u / 100.0).powi(2)).sum();
    assert_eq!(step.reward, -(e2 + 0.01 * u2) * 0.01);
    let target = [1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0];
    for ((e, x), d) in step.info.error.iter().zip(&step.info.state).zip(target) {
        assert_eq!(*e, d - x);
    }
}
