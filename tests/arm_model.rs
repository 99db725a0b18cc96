//! The arm's rigid-body model against rapier's multibody simulation of the same URDF.

use mtlhrl::plant::arm::description::{ARM5DOF_URDF, ArmDescription};
use mtlhrl::plant::arm::rigid_body::RigidBodyModel;
use mtlhrl::plant::arm::sim::RapierArm;
use mtlhrl::plant::noise::{GaussianStream, StreamId};

fn arm() -> ArmDescription {
    ArmDescription::from_urdf_str(ARM5DOF_URDF).unwrap()
}

/// Rapier's joint acceleration over one step of size h from (q, qd) under tau.
fn rapier_acceleration(arm: &ArmDescription, q: &[f64], qd: &[f64], tau: &[f64], h: f64) -> Vec<f64> {
    let mut sim = RapierArm::new(arm, 9.81, h, q, qd);
    sim.step(tau);
    sim.velocities().iter().zip(qd).map(|(v, v0)| (v - v0) / h).collect()
}

#[test]
fn model_accelerations_agree_with_rapier() {
    let arm = arm();
    let model = RigidBodyModel::new(&arm, 9.81);
    let mut rng = GaussianStream::new(11, StreamId::Process);
    let uniform = |rng: &mut GaussianStream, half: f64| (half * rng.standard_normal()).clamp(-2.5, 2.5);
    let (mut worst_single, mut worst_extrapolated) = (0.0f64, 0.0f64);
    for _ in 0..100 {
        let q: Vec<f64> = (0..5).map(|_| uniform(&mut rng, 1.2)).collect();
        let qd: Vec<f64> = (0..5).map(|_| rng.standard_normal()).collect();
        let tau: Vec<f64> = [20.0, 40.0, 20.0, 5.0, 1.0].iter().map(|s| s * rng.standard_normal()).collect();
        let expected = model.forward_dynamics(&q, &qd, &tau).unwrap();
        let (h1, h2) = (2e-5, 1e-5);
        let (a1, a2) = (rapier_acceleration(&arm, &q, &qd, &tau, h1), rapier_acceleration(&arm, &q, &qd, &tau, h2));
        let scale = expected.amax().max(1.0);
        for i in 0..5 {
            // Rapier's step is first order in h (semi-implicit Euler with implicit joint damping),
            // so its one-step acceleration is off by O(h); Richardson extrapolation to h = 0
            // removes that term and leaves O(h^2).
            let extrapolated = a2[i] + (a2[i] - a1[i]) * h2 / (h1 - h2);
            worst_single = worst_single.max((a2[i] - expected[i]).abs() / scale);
            worst_extrapolated = worst_extrapolated.max((extrapolated - expected[i]).abs() / scale);
        }
    }
    eprintln!("worst relative error: one step of 1e-5 s {worst_single:.3e}, extrapolated to h = 0 {worst_extrapolated:.3e}");
    // Measured: 1.2e-3 and 2.8e-6; at ten times the step, 1.2e-2 and 2.8e-4 (the orders 1 and 2
    // the integrator implies). A wrong inertia, Coriolis or gravity term would stay put as h
    // shrinks; the bounds leave a few times the measured values.
    assert!(worst_single < 5e-3, "{worst_single}");
    assert!(worst_extrapolated < 2e-5, "{worst_extrapolated}");
}
