//! The plant's drift against an independent transcription of the paper's 8 equations
//! (§"8D Hyperchaotic System"), at random points, in physical and in error coordinates, and
//! through one noise-free Euler step of the plant itself.

use mtlhrl::model::Dynamics;
use mtlhrl::plant::hyperchaos::{Hyperchaos8d, Hyperchaos8dConfig, Hyperchaos8dModel};
use mtlhrl::plant::{Plant, ResetOptions};
use proptest::prelude::*;

/// Written from the paper's text, not from the library: x' = f(x) + u.
fn paper_rhs(x: &[f64; 8], u: &[f64; 8]) -> [f64; 8] {
    let (g1, g2, g3, g4, g5, g6, g7) = (10.0, 76.0, 3.0, 0.2, 0.1, 0.1, 0.2);
    [
        g1 * (x[1] - x[0]) + x[3] + u[0],
        g2 * x[0] - x[0] * x[2] + x[3] + u[1],
        x[0] * x[1] - x[2] - x[3] + x[6] + u[2],
        -g3 * (x[0] + x[1]) + x[4] + u[3],
        -x[1] - g4 * x[3] + x[5] + u[4],
        -g5 * (x[0] + x[4]) + g4 * x[6] + u[5],
        -g6 * (x[0] + x[5] - x[7]) + u[6],
        -g7 * x[6] + u[7],
    ]
}

fn close(a: f64, b: f64) -> bool {
    // Same operations in a different order: agreement to a few ulps of the largest term.
    (a - b).abs() <= 1e-12 * (1.0 + a.abs().max(b.abs()))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn drift_matches_the_paper(x in prop::array::uniform8(-50.0f64..50.0), u in prop::array::uniform8(-100.0f64..100.0)) {
        let model = Hyperchaos8dModel::new(&Hyperchaos8dConfig::default());
        let f = model.physical_drift(&x);
        let expected = paper_rhs(&x, &u);
        for i in 0..8 {
            prop_assert!(close(f[i] + u[i], expected[i]), "x{}': {} vs {}", i + 1, f[i] + u[i], expected[i]);
        }
        // Error coordinates: e = x_d - x, so de/dt = -(f(x) + u).
        let target = [1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0];
        let e: Vec<f64> = (0..8).map(|i| target[i] - x[i]).collect();
        let de = model.drift(0.0, &e, &u).unwrap();
        for i in 0..8 {
            prop_assert!(close(de[i], -expected[i]), "e{}': {} vs {}", i + 1, de[i], -expected[i]);
        }
    }

    #[test]
    fn one_noise_free_substep_is_an_euler_step(x in prop::array::uniform8(-5.0f64..5.0), u in prop::array::uniform8(-100.0f64..100.0)) {
        let config = Hyperchaos8dConfig { process_noise_variance: 0.0, substeps: 1, ..Default::default() };
        let mut plant = Hyperchaos8d::new(config).unwrap();
        plant.reset(Some(1), &ResetOptions { initial_state: Some(x.to_vec()), ..ResetOptions::default() }).unwrap();
        let step = plant.step(&u).unwrap();
        let rhs = paper_rhs(&x, &u);
        for i in 0..8 {
            prop_assert!(close(step.info.state[i], x[i] + 0.01 * rhs[i]));
        }
    }
}
