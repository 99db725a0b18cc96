//! The arm's rigid-body model against rapier's multibody simulation of the same URDF.

use mtlhrl::model::Dynamics;
use mtlhrl::plant::arm::description::{ArmDescription, JointKind};
use mtlhrl::plant::arm::rigid_body::RigidBodyModel;
use mtlhrl::plant::arm::sim::RapierArm;
use mtlhrl::plant::arm::{ArmConfig, ArmModel};
use mtlhrl::plant::noise::{GaussianStream, StreamId};

/// The benchmark arm as the plant builds it (URDF damping and the config's armature).
fn arm() -> ArmDescription {
    ArmConfig::default().description().unwrap()
}

/// Rapier's joint acceleration over one step of size h from (q, qd) under tau.
fn rapier_acceleration(
    arm: &ArmDescription,
    q: &[f64],
    qd: &[f64],
    tau: &[f64],
    h: f64,
) -> Vec<f64> {
    let mut sim = RapierArm::new(arm, 9.81, h, q, qd, None);
    sim.step(tau);
    sim.velocities()
        .iter()
        .zip(qd)
        .map(|(v, v0)| (v - v0) / h)
        .collect()
}

/// The worst relative gap between the model's forward dynamics and rapier's one-step
/// acceleration over 100 random states and torques: (one step of 1e-5 s, extrapolated to h = 0).
/// Positions are drawn inside each joint's limits, torques at a fifth of each effort limit.
fn acceleration_gaps(arm: &ArmDescription) -> (f64, f64) {
    let model = RigidBodyModel::new(arm, 9.81);
    let n = arm.dof();
    let mut rng = GaussianStream::new(11, StreamId::Process);
    let (mut worst_single, mut worst_extrapolated) = (0.0f64, 0.0f64);
    for _ in 0..100 {
        let q: Vec<f64> = arm
            .joints
            .iter()
            .map(|j| {
                let (lower, upper) = (j.lower.max(-3.0), j.upper.min(3.0));
                let (centre, half) = (0.5 * (lower + upper), 0.5 * (upper - lower));
                centre + (0.4 * half * rng.standard_normal()).clamp(-0.9 * half, 0.9 * half)
            })
            .collect();
        let qd: Vec<f64> = (0..n).map(|_| rng.standard_normal()).collect();
        let tau: Vec<f64> = arm
            .joints
            .iter()
            .map(|j| 0.2 * j.effort * rng.standard_normal())
            .collect();
        let expected = model.forward_dynamics(&q, &qd, &tau).unwrap();
        let (h1, h2) = (2e-5, 1e-5);
        let (a1, a2) = (
            rapier_acceleration(arm, &q, &qd, &tau, h1),
            rapier_acceleration(arm, &q, &qd, &tau, h2),
        );
        let scale = expected.amax().max(1.0);
        for i in 0..n {
            // Rapier's step is first order in h (semi-implicit Euler with implicit joint damping),
            // so its one-step acceleration is off by O(h); Richardson extrapolation to h = 0
            // removes that term and leaves O(h^2).
            let extrapolated = a2[i] + (a2[i] - a1[i]) * h2 / (h1 - h2);
            worst_single = worst_single.max((a2[i] - expected[i]).abs() / scale);
            worst_extrapolated = worst_extrapolated.max((extrapolated - expected[i]).abs() / scale);
        }
    }
    eprintln!(
        "worst relative error: one step of 1e-5 s {worst_single:.3e}, extrapolated to h = 0 {worst_extrapolated:.3e}"
    );
    (worst_single, worst_extrapolated)
}

/// A shipped robot as the generic plant builds it (its armature 0.1).
fn robot(name: &str) -> ArmDescription {
    ArmConfig {
        robot: Some(name.into()),
        ..ArmConfig::generic()
    }
    .description()
    .unwrap()
}

/// `build` of the paper's arm's config read from a file holding `urdf` (removed afterwards).
fn with_urdf_file<T>(tag: &str, urdf: &str, build: impl FnOnce(ArmConfig) -> T) -> T {
    let dir = std::env::temp_dir().join(format!("mtlhrl-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("arm.urdf");
    std::fs::write(&path, urdf).unwrap();
    let built = build(ArmConfig {
        urdf: Some(path),
        ..ArmConfig::default()
    });
    std::fs::remove_dir_all(dir).unwrap();
    built
}

/// The paper's arm with its elbow a prismatic joint sliding along y (+-0.3 m), read from a file.
fn arm_with_a_prismatic_elbow() -> ArmDescription {
    let urdf = mtlhrl::plant::arm::description::ARM5DOF_URDF
        .replace(
            r#"<joint name="elbow_pitch" type="revolute">"#,
            r#"<joint name="elbow_pitch" type="prismatic">"#,
        )
        .replace(
            r#"<limit lower="-3.0" upper="3.0" effort="80" velocity="6.0"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>

  <link name="forearm">"#,
            r#"<limit lower="-0.3" upper="0.3" effort="80" velocity="6.0"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>

  <link name="forearm">"#,
        );
    let arm = with_urdf_file("prismatic", &urdf, |config| config.description().unwrap());
    assert_eq!(arm.joints[2].kind, JointKind::Prismatic);
    assert_eq!((arm.joints[2].lower, arm.joints[2].upper), (-0.3, 0.3));
    arm
}

#[test]
fn model_accelerations_agree_with_rapier() {
    let (single, extrapolated) = acceleration_gaps(&arm());
    // Measured: 2.5e-5 and 2.0e-9 (without armature, whose inertia hides the damping's
    // implicit term: 1.2e-3 and 2.8e-6, and 10x and 100x that at ten times the step: the
    // orders 1 and 2 the integrator implies). A wrong inertia, Coriolis, gravity or armature
    // term would stay put as h shrinks; the bounds leave about five times the measured values.
    assert!(single < 2e-4, "{single}");
    assert!(extrapolated < 1e-8, "{extrapolated}");
}

#[test]
fn model_accelerations_agree_with_rapier_on_every_shipped_robot_and_a_prismatic_joint() {
    // The same check as above on the published arms (meshes, fixed joints merged, fingers
    // welded) and on a prismatic joint, whose RNEA terms are its own (and whose force rapier
    // takes as a force pair about the bodies' centres of mass: sim.rs). Measured: UR5 3.3e-5 and
    // 2.3e-9, Panda 4.7e-5 and 4.3e-9, the prismatic elbow 7.7e-5 and 4.6e-9 (7.5e-2 at both
    // before the bodies' mass properties were filled in before the first step).
    for (name, arm) in [
        ("ur5", robot("ur5")),
        ("panda", robot("panda")),
        ("prismatic elbow", arm_with_a_prismatic_elbow()),
    ] {
        let (single, extrapolated) = acceleration_gaps(&arm);
        eprintln!("{name}: {single:.3e} {extrapolated:.3e}");
        assert!(single < 2e-4, "{name}: {single}");
        assert!(extrapolated < 1e-8, "{name}: {extrapolated}");
    }
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let model = RigidBodyModel::new(&arm(), 9.81);
    let mut rng = GaussianStream::new(3, StreamId::Process);
    for _ in 0..200 {
        let q: Vec<f64> = (0..5).map(|_| 3.0 * rng.standard_normal()).collect();
        let m = model.mass_matrix(&q).unwrap();
        assert!((&m - m.transpose()).amax() < 1e-12);
        let eigen = m.symmetric_eigenvalues();
        assert!(eigen.min() > 0.0, "q = {q:?}: eigenvalues {eigen}");
    }
}

#[test]
fn a_torque_on_one_joint_from_rest_accelerates_as_the_inverse_inertia_says() {
    // Without gravity, from rest, q'' = M^-1 tau exactly (no Coriolis, no damping at q' = 0).
    let arm = arm();
    let model = RigidBodyModel::new(&arm, 0.0);
    let q = [0.4, -0.9, 1.3, 0.6, -0.5];
    for joint in 0..5 {
        let mut tau = [0.0; 5];
        tau[joint] = 2.0;
        let expected = model.mass_matrix(&q).unwrap().try_inverse().unwrap()
            * nalgebra::DVector::from_column_slice(&tau);
        let h = 1e-5;
        let mut sim = RapierArm::new(&arm, 0.0, h, &q, &[0.0; 5], None);
        sim.step(&tau);
        let measured: Vec<f64> = sim.velocities().iter().map(|v| v / h).collect();
        for i in 0..5 {
            // One implicit step from rest: off from M^-1 tau by O(h D / M) (damping sees the new
            // velocity), below 1e-3 relative at h = 1e-5 s.
            assert!(
                (measured[i] - expected[i]).abs() < 1e-3 * expected.amax(),
                "torque on {joint}: {measured:?} vs {expected}"
            );
        }
    }
}

#[test]
fn gravity_compensation_holds_the_arm_still() {
    let arm = arm();
    let model = RigidBodyModel::new(&arm, 9.81);
    let q0 = [0.3, -0.8, 1.2, 0.5, 0.7];
    let hold: Vec<f64> = model
        .gravity_torques(&q0)
        .unwrap()
        .iter()
        .copied()
        .collect();
    let mut sim = RapierArm::new(&arm, 9.81, 0.0025, &q0, &[0.0; 5], None);
    for _ in 0..400 {
        sim.step(&hold);
    }
    let drift = sim
        .positions()
        .iter()
        .zip(q0)
        .map(|(q, q0)| (q - q0).abs())
        .fold(0.0, f64::max);
    let speed = sim.velocities().iter().fold(0.0f64, |m, v| m.max(v.abs()));
    // The model's G(q) balances rapier's gravity to rounding, so 1 s of holding leaves the
    // pose within 1e-9 rad; a gravity term off by 1 % would sag by ~1e-1 rad.
    assert!(
        drift < 1e-9 && speed < 1e-9,
        "drift {drift:e} rad, speed {speed:e} rad/s"
    );
}

#[test]
fn energy_drift_of_free_motion_stays_under_the_documented_bound() {
    // No gravity, damping, noise or torque: the mechanical energy should stay constant; rapier's
    // integrator changes it by an amount that shrinks with the step (DESIGN §3). Limits are
    // moved out of reach so that only the dynamics act.
    let mut arm = arm();
    for joint in &mut arm.joints {
        joint.damping = 0.0;
        (joint.lower, joint.upper) = (-1e3, 1e3);
    }
    let model = RigidBodyModel::new(&arm, 0.0);
    let (q0, v0) = ([0.2, -0.4, 0.9, 0.3, 0.0], [0.5, 1.0, -1.0, -0.5, 0.8]);
    let e0 = model.energy(&q0, &v0).unwrap();
    let mut drifts = Vec::new();
    for substeps in [4, 8] {
        let mut sim = RapierArm::new(&arm, 0.0, 0.01 / substeps as f64, &q0, &v0, None);
        for _ in 0..(1000 * substeps) {
            sim.step(&[0.0; 5]);
        }
        let e = model.energy(&sim.positions(), &sim.velocities()).unwrap();
        drifts.push((e - e0).abs() / e0);
    }
    eprintln!(
        "relative energy drift over 10 s: {:.3e} at 4 substeps, {:.3e} at 8",
        drifts[0], drifts[1]
    );
    // Documented bound (docs/plants.md): under 1 % over 10 s at the default 4 substeps (measured
    // 0.55 %), and halving the step must reduce it (measured: halved; first-order integrator).
    assert!(drifts[0] < 0.01, "{drifts:?}");
    assert!(drifts[1] < drifts[0], "{drifts:?}");
}

/// The paper's arm with Coulomb friction `friction` on its base yaw, read from a file, and what
/// its model says it leaves out.
fn arm_with_yaw_friction(friction: f64) -> (ArmDescription, Vec<String>) {
    let urdf = mtlhrl::plant::arm::description::ARM5DOF_URDF.replacen(
        r#"<dynamics damping="0.05" friction="0"/>"#,
        &format!(r#"<dynamics damping="0.05" friction="{friction}"/>"#),
        1,
    );
    let (arm, unmodelled) = with_urdf_file(&format!("friction-{friction}"), &urdf, |config| {
        let model = ArmModel::new(&config).unwrap();
        (config.description().unwrap(), model.unmodelled())
    });
    assert_eq!(arm.joints[0].friction, friction);
    (arm, unmodelled)
}

#[test]
fn coulomb_friction_holds_a_joint_below_it_and_takes_its_share_above_it() {
    // Without gravity the yaw joint feels only its own torque. Below the friction (2 N m) it
    // stays at rest; above it, it accelerates as the model says under the torque less the
    // friction. The friction is the simulation's, not the model's, and the model says so.
    let (arm, unmodelled) = arm_with_yaw_friction(2.0);
    assert!(
        unmodelled
            .iter()
            .any(|u| u.starts_with("friction:") && u.contains("base_yaw")),
        "{unmodelled:?}"
    );
    let (_, frictionless) = arm_with_yaw_friction(0.0);
    assert!(frictionless.is_empty(), "{frictionless:?}");
    let model = RigidBodyModel::new(&arm, 0.0);
    let q = [0.4, -0.9, 1.3, 0.6, -0.5];
    let h = 1e-4;
    let run = |yaw: f64, steps: usize| {
        let mut sim = RapierArm::new(&arm, 0.0, h, &q, &[0.0; 5], None);
        for _ in 0..steps {
            sim.step(&[yaw, 0.0, 0.0, 0.0, 0.0]);
        }
        sim.velocities()
    };
    // 1.5 N m for 10 ms without friction would turn the yaw at ~0.03 rad/s; measured 6.6e-10.
    let held = run(1.5, 100);
    assert!(held.iter().all(|v| v.abs() < 1e-8), "{held:?}");
    // One step of 5 N m: the model's acceleration under 3 N m, to the step's O(h) (measured
    // 1e-5 of the largest component; under the full 5 N m the yaw's would be 67 % higher).
    let expected = model
        .forward_dynamics(&q, &[0.0; 5], &[3.0, 0.0, 0.0, 0.0, 0.0])
        .unwrap();
    let measured: Vec<f64> = run(5.0, 1).iter().map(|v| v / h).collect();
    for (m, e) in measured.iter().zip(expected.iter()) {
        assert!(
            (m - e).abs() < 1e-4 * expected.amax(),
            "{measured:?} vs {:?}",
            expected.as_slice()
        );
    }
}
