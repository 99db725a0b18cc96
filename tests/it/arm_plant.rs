//! The plant contract on `arm5dof`: bit-identical replay, independent noise streams, the
//! disturbance window, truncation, divergence, bad actions and bad configs.

use mtlhrl::Error;
use mtlhrl::plant::arm::description::Primitive;
use mtlhrl::plant::arm::rigid_body::RigidBodyModel;
use mtlhrl::plant::arm::{Arm, ArmConfig, ContactMode, ID, Obstacle, PerJoint};
use mtlhrl::plant::{ActionBounds, Plant, ResetOptions, Step};

fn plant(config: ArmConfig) -> Arm {
    Arm::new(ID, config).unwrap()
}

/// A fixed torque sequence that roughly holds the arm up and wiggles every joint.
fn action(k: usize) -> Vec<f64> {
    (0..5)
        .map(|i| [0.0, -20.0, -8.0, -1.0, 0.0][i] + 3.0 * ((k + 2 * i) as f64 * 0.05).sin())
        .collect()
}

fn run(plant: &mut Arm, seed: u64, steps: usize) -> Vec<Step> {
    plant.reset(Some(seed), &ResetOptions::default()).unwrap();
    (0..steps)
        .map(|k| plant.step(&action(k)).unwrap())
        .collect()
}

fn bits(values: impl Iterator<Item = f64>) -> Vec<u64> {
    values.map(f64::to_bits).collect()
}

fn state_bits(steps: &[Step]) -> Vec<u64> {
    bits(steps.iter().flat_map(|s| s.info.state.clone()))
}

#[test]
fn same_seed_same_actions_replay_bit_for_bit() {
    let a = run(&mut plant(ArmConfig::default()), 4, 200);
    let b = run(&mut plant(ArmConfig::default()), 4, 200);
    assert_eq!(a, b);
    let c = run(&mut plant(ArmConfig::default()), 5, 200);
    assert_ne!(state_bits(&a), state_bits(&c));
    // A reused plant forgets its previous episode at a seeded reset.
    let mut reused = plant(ArmConfig::default());
    run(&mut reused, 9, 30);
    assert_eq!(run(&mut reused, 4, 200), a);
}

#[test]
fn switching_one_noise_off_leaves_the_others_draws_unchanged() {
    let full = run(&mut plant(ArmConfig::default()), 1, 100);
    // Sensor noise only touches the observation: the true trajectory is the same, bit for bit.
    let no_sensor = run(
        &mut plant(ArmConfig {
            sensor_noise_variance: 0.0,
            ..Default::default()
        }),
        1,
        100,
    );
    assert_eq!(state_bits(&full), state_bits(&no_sensor));
    assert_ne!(
        bits(full.iter().flat_map(|s| s.observation.clone())),
        bits(no_sensor.iter().flat_map(|s| s.observation.clone()))
    );
    // Process noise off: the sensor draws are unchanged, so observation - true error is too.
    let no_process = run(
        &mut plant(ArmConfig {
            process_noise_variance: Some(0.0.into()),
            ..Default::default()
        }),
        1,
        100,
    );
    let sensor_part = |steps: &[Step]| -> Vec<f64> {
        steps
            .iter()
            .flat_map(|s| {
                (0..5)
                    .map(|i| s.observation[i] - s.info.error[i])
                    .collect::<Vec<_>>()
            })
            .collect()
    };
    let (a, b) = (sensor_part(&full), sensor_part(&no_process));
    // (e + v) - e recovers v up to the rounding of e + v, below 1e-15 for |e| < 10.
    assert!(
        a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-14),
        "the sensor draws changed"
    );
    assert_ne!(state_bits(&full), state_bits(&no_process));
}

#[test]
fn the_disturbance_acts_only_from_10_s_on() {
    let calm = ArmConfig {
        disturbance_amplitude: 0.0,
        ..Default::default()
    };
    let a = run(&mut plant(ArmConfig::default()), 2, 1100);
    let b = run(&mut plant(calm), 2, 1100);
    // Steps 1..=1000 end at t <= 10 s and integrate over [0, 10): identical, bit for bit.
    assert_eq!(state_bits(&a[..1000]), state_bits(&b[..1000]));
    assert!(
        a[..1000]
            .iter()
            .all(|s| !s.info.disturbance_active || s.info.time >= 10.0)
    );
    // The step from 10.00 s to 10.01 s is the first the disturbance acts on.
    assert_ne!(state_bits(&a[1000..1001]), state_bits(&b[1000..1001]));
    assert!(a[1000].info.disturbance_active && !a[998].info.disturbance_active);
}

#[test]
fn the_disturbance_window_closes_at_20_s() {
    // Against the same plant whose window stays open to 30 s: identical, bit for bit, through
    // the step ending at 20 s, different from the first step after it.
    let shut = run(&mut plant(ArmConfig::default()), 3, 2100);
    let open = run(
        &mut plant(ArmConfig {
            disturbance_end: 30.0,
            ..Default::default()
        }),
        3,
        2100,
    );
    assert_eq!(state_bits(&shut[..2000]), state_bits(&open[..2000]));
    assert_ne!(state_bits(&shut[2000..2001]), state_bits(&open[2000..2001]));
    assert!(shut[1998].info.disturbance_active && !shut[1999].info.disturbance_active);
}

#[test]
fn the_horizon_truncates_at_3000_steps() {
    let mut p = plant(ArmConfig::default());
    let steps = run(&mut p, 0, 3000);
    assert!(steps[..2999].iter().all(|s| !s.truncated && !s.terminated));
    assert!(steps[2999].truncated && (steps[2999].info.time - 30.0).abs() < 1e-9);
    assert!(matches!(p.step(&action(0)), Err(Error::NeedsReset { .. })));
}

#[test]
fn a_runaway_joint_terminates_as_diverged_without_nan() {
    // Full torque on the light wrist roll spins it past a tight velocity bound quickly.
    let mut p = plant(ArmConfig {
        divergence_velocity: 5.0,
        ..Default::default()
    });
    p.reset(Some(0), &ResetOptions::default()).unwrap();
    let last = (0..500)
        .map(|_| p.step(&[0.0, 0.0, 0.0, 0.0, 10.0]).unwrap())
        .find(|s| s.terminated)
        .expect("diverges");
    assert!(last.info.diverged);
    let values = last
        .observation
        .iter()
        .chain(&last.info.state)
        .chain(std::iter::once(&last.reward));
    assert!(values.clone().all(|v| v.is_finite()));
    assert!(
        last.info.state[5..].iter().all(|v| v.abs() <= 5.0),
        "the last state within the bound is reported"
    );
}

#[test]
fn bad_actions_are_refused_and_change_nothing() {
    let mut p = plant(ArmConfig::default());
    let mut twin = plant(ArmConfig::default());
    run(&mut p, 6, 20);
    run(&mut twin, 6, 20);
    let before = p.info().unwrap();
    for bad in [
        vec![0.0; 4],
        vec![0.0; 6],
        vec![0.0, f64::NAN, 0.0, 0.0, 0.0],
        vec![f64::INFINITY; 5],
    ] {
        assert!(p.step(&bad).is_err());
        assert_eq!(p.info().unwrap(), before);
    }
    assert_eq!(
        p.step(&action(20)).unwrap(),
        twin.step(&action(20)).unwrap(),
        "noise streams untouched"
    );

    let mut reject = plant(ArmConfig {
        action_bounds: ActionBounds::Reject,
        ..Default::default()
    });
    reject.reset(Some(0), &ResetOptions::default()).unwrap();
    let err = reject.step(&[0.0, 150.5, 0.0, 0.0, 0.0]).unwrap_err();
    assert_eq!(
        err,
        Error::ActionOutOfBounds {
            index: 1,
            value: 150.5,
            low: -150.0,
            high: 150.0
        }
    );
    let mut clip = plant(ArmConfig::default());
    clip.reset(Some(0), &ResetOptions::default()).unwrap();
    let step = clip.step(&[0.0, 0.0, 0.0, 0.0, -12.0]).unwrap();
    assert!(step.info.action_clipped && step.info.applied_action.unwrap()[4] == -10.0);
}

#[test]
fn bad_configs_and_urdfs_are_refused_with_the_reason() {
    let err = |config: ArmConfig| Arm::new(ID, config).err().expect("refused").to_string();
    assert!(
        err(ArmConfig {
            substeps: 0,
            ..Default::default()
        })
        .contains("substeps")
    );
    assert!(
        err(ArmConfig {
            initial_position: Some(vec![0.0, -3.5, 0.0, 0.0, 0.0]),
            ..Default::default()
        })
        .contains("shoulder_pitch")
    );
    assert!(
        err(ArmConfig {
            urdf: Some("/nonexistent.urdf".into()),
            ..Default::default()
        })
        .contains("cannot read /nonexistent.urdf")
    );
    let dir = std::env::temp_dir().join(format!("mtlhrl-arm-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let four = dir.join("four.urdf");
    let text = mtlhrl::plant::arm::description::ARM5DOF_URDF;
    let cut = text.find("  <joint name=\"wrist_roll\"").unwrap();
    std::fs::write(&four, format!("{}</robot>\n", &text[..cut])).unwrap();
    assert!(
        err(ArmConfig {
            urdf: Some(four),
            ..Default::default()
        })
        .contains("armature: 5 values for a robot of 4 joints")
    );
}

#[test]
fn observation_is_noisy_error_then_reference() {
    let mut p = plant(ArmConfig {
        sensor_noise_variance: 0.0,
        ..Default::default()
    });
    let reset = p.reset(Some(0), &ResetOptions::default()).unwrap();
    let c = p.resolved();
    let [qd, vd, _] = c.reference(0.0);
    for i in 0..5 {
        assert_eq!(reset.observation[i], qd[i] - c.initial_position[i]);
        assert_eq!(reset.observation[5 + i], vd[i] - c.initial_velocity[i]);
        assert_eq!(reset.observation[10 + i], qd[i]);
        assert_eq!(reset.observation[15 + i], vd[i]);
    }
    assert_eq!(reset.info.error, reset.observation[..5]);
}

#[test]
fn reporting_contacts_changes_no_bit_of_the_physics_and_reports_the_closest_pair() {
    let report = ArmConfig {
        contacts: ContactMode::Report,
        ..Default::default()
    };
    let (off, on) = (
        run(&mut plant(ArmConfig::default()), 3, 300),
        run(&mut plant(report.clone()), 3, 300),
    );
    assert_eq!(state_bits(&off), state_bits(&on));
    assert_eq!(
        bits(off.iter().map(|s| s.reward)),
        bits(on.iter().map(|s| s.reward))
    );
    for (a, b) in off.iter().zip(&on) {
        assert_eq!(a.observation, b.observation);
        assert!(a.info.contacts.is_none(), "off reports nothing");
    }
    // Each step's report is the clearance of that step's joint positions, and the count of
    // steps in contact never falls within the episode.
    let geometry = mtlhrl::plant::arm::clearance::ArmGeometry::new(
        &report.description().unwrap(),
        &[],
        &[0.0; 5],
    )
    .unwrap();
    let model = RigidBodyModel::new(&report.description().unwrap(), 9.81);
    let mut before = 0;
    for step in &on {
        let contacts = step.info.contacts.as_ref().expect("report mode reports");
        let closest = geometry
            .clearance(&model.link_poses(&step.info.state[..5]))
            .unwrap();
        assert_eq!(
            (contacts.clearance, &contacts.between),
            (closest.distance, &closest.between)
        );
        assert!(contacts.steps_in_contact >= before);
        assert_eq!(
            contacts.steps_in_contact - before,
            usize::from(contacts.clearance <= 0.0)
        );
        before = contacts.steps_in_contact;
    }
    // A reset starts the count over.
    let mut p = plant(report);
    let first = p.reset(Some(3), &ResetOptions::default()).unwrap();
    assert_eq!(first.info.contacts.unwrap().steps_in_contact, 0);
}

/// The arm alone under gravity from rest at `q0`: no noise, no disturbance.
fn quiet(contacts: ContactMode, q0: [f64; 5]) -> ArmConfig {
    ArmConfig {
        contacts,
        initial_position: Some(q0.to_vec()),
        initial_velocity: PerJoint::Same(0.0),
        process_noise_variance: Some(0.0.into()),
        actuator_noise_std: 0.0,
        sensor_noise_variance: 0.0,
        disturbance_scale: 0.0,
        ..Default::default()
    }
}

/// Runs `steps` control periods of `policy(k, q, q')`; returns every step.
fn drive(
    config: ArmConfig,
    steps: usize,
    policy: impl Fn(usize, &[f64], &[f64]) -> Vec<f64>,
) -> Vec<Step> {
    let mut p = plant(config);
    let mut state = p
        .reset(Some(0), &ResetOptions::default())
        .unwrap()
        .info
        .state;
    (0..steps)
        .map(|k| {
            let step = p.step(&policy(k, &state[..5], &state[5..])).unwrap();
            state = step.info.state.clone();
            step
        })
        .collect()
}

fn clearances(steps: &[Step]) -> Vec<f64> {
    steps
        .iter()
        .map(|s| s.info.contacts.as_ref().expect("reported").clearance)
        .collect()
}

#[test]
fn simulated_contacts_change_nothing_but_rounding_while_nothing_touches() {
    // Held by gravity compensation and a PD law about a leaning pose, with a wiggle: the
    // colliders, their groups and the ground are in the world, but no pair comes within
    // rapier's prediction distance, so nothing of the physics may change.
    let q0 = [0.5, 0.4, 0.6, 0.3, 0.2];
    let model = RigidBodyModel::new(&ArmConfig::default().description().unwrap(), 9.81);
    let hold = |k: usize, q: &[f64], v: &[f64]| -> Vec<f64> {
        let g = model.gravity_torques(q).unwrap();
        (0..5)
            .map(|i| {
                let target = q0[i] + 0.3 * (k as f64 * 0.02 + i as f64).sin();
                g[i] + 40.0 * (target - q[i]) - 8.0 * v[i]
            })
            .collect()
    };
    let off = drive(quiet(ContactMode::Off, q0), 300, hold);
    let simulated = drive(quiet(ContactMode::Simulate, q0), 300, hold);
    let closest = clearances(&simulated)
        .into_iter()
        .fold(f64::INFINITY, f64::min);
    assert!(closest > 0.02, "the pose touches something: {closest}");
    let gap = off
        .iter()
        .zip(&simulated)
        .flat_map(|(a, b)| {
            a.info
                .state
                .iter()
                .zip(&b.info.state)
                .map(|(x, y)| (x - y).abs())
        })
        .fold(0.0f64, f64::max);
    // Not bit for bit: with colliders in its world rapier orders some of its floating-point
    // work differently (measured: 5.6e-16 at most over these 300 periods, first at the 7th);
    // a contact force of any size would move the joints by orders more.
    assert!(gap < 1e-12, "the states parted by {gap:e}");
}

#[test]
fn a_dropped_arm_comes_to_rest_on_the_ground_without_gaining_energy() {
    // From rest, leaning, no torque: the arm falls under gravity. Without contacts it passes
    // through the floor; with them it lands and lies still on it.
    let q0 = [0.0, 1.0, 0.5, 0.0, 0.0];
    let model = RigidBodyModel::new(&ArmConfig::default().description().unwrap(), 9.81);
    let limp = |_: usize, _: &[f64], _: &[f64]| vec![0.0; 5];
    let through = drive(quiet(ContactMode::Report, q0), 400, limp);
    let deepest = clearances(&through)
        .into_iter()
        .fold(f64::INFINITY, f64::min);
    assert!(
        deepest < -0.2,
        "the floor is in the way of the fall: {deepest}"
    );
    let landed = drive(quiet(ContactMode::Simulate, q0), 400, limp);
    let gaps = clearances(&landed);
    // No tunnelling: rapier lets a resting contact sink by up to its allowed linear error
    // (integration_parameters.normalized_allowed_linear_error = 5 mm at length unit 1 m) and
    // pushes it back out; no step may end deeper than that.
    let deepest = gaps.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(deepest >= -0.005, "deepest penetration {deepest}");
    // At rest at the end, still, and on the ground (within that tolerance; measured here: the
    // deepest step 0.19 mm in, the hand folded onto the forearm, 1.8e-12 rad/s).
    let last = landed.last().unwrap();
    let speed = last.info.state[5..]
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(speed < 1e-2, "joint speeds at the end {speed}");
    let description = ArmConfig::default().description().unwrap();
    let geometry =
        mtlhrl::plant::arm::clearance::ArmGeometry::new(&description, &[], &[0.0; 5]).unwrap();
    let on_ground = geometry
        .clearances(&model.link_poses(&last.info.state[..5]))
        .into_iter()
        .filter(|c| c.between[1] == "ground")
        .map(|c| c.distance)
        .fold(f64::INFINITY, f64::min);
    assert!(
        on_ground.abs() <= 0.005,
        "resting on the ground at {on_ground}"
    );
    // Energy: with joint damping and inelastic contacts it can only fall; the contact solver
    // may add no more than it would take to lift the whole arm (7.2 kg) by its 5 mm slop
    // (measured: it never rises above the start, 27.78 J, and ends at 8.34 J).
    let energy = |s: &Step| {
        model
            .energy(&s.info.state[..5], &s.info.state[5..])
            .unwrap()
    };
    let start = model.energy(&q0, &[0.0; 5]).unwrap();
    let bound = 7.2 * 9.81 * 0.005;
    let highest = landed.iter().map(energy).fold(f64::NEG_INFINITY, f64::max);
    assert!(
        highest <= start + bound,
        "energy rose to {highest} J from {start} J"
    );
    assert!(energy(last) < start - 1.0, "the fall released energy");
}

#[test]
fn obstacles_are_reported_and_simulated_by_name() {
    // A table under the elbow's fall: the falling arm lands on it, not on the floor.
    let q0 = [0.0, 1.0, 0.5, 0.0, 0.0];
    let model = RigidBodyModel::new(&ArmConfig::default().description().unwrap(), 9.81);
    let elbow = model.link_poses(&q0)[2].translation.vector;
    let table = Obstacle {
        name: "table".into(),
        xyz: [elbow.x.signum() * 0.6, 0.0, 0.15],
        rpy: [0.0; 3],
        geometry: Primitive::Box {
            size: [0.4, 1.0, 0.3],
        },
    };
    let limp = |_: usize, _: &[f64], _: &[f64]| vec![0.0; 5];
    let config = ArmConfig {
        obstacles: vec![table],
        ..quiet(ContactMode::Simulate, q0)
    };
    let landed = drive(config.clone(), 400, limp);
    let report = landed.last().unwrap().info.contacts.clone().unwrap();
    assert_eq!(report.between[1], "table", "{report:?}");
    assert!(report.clearance.abs() <= 0.005, "{report:?}");
    assert!(clearances(&landed).iter().all(|c| *c >= -0.005));
    // Reported only, it falls through the table.
    let through = drive(
        ArmConfig {
            contacts: ContactMode::Report,
            ..config.clone()
        },
        400,
        limp,
    );
    assert!(clearances(&through).iter().any(|c| *c < -0.05));
    // With contacts off an obstacle would be read by nothing: refused, as are bad ones.
    let err = |config: ArmConfig| Arm::new(ID, config).err().expect("refused").to_string();
    let mut bad = config.clone();
    bad.contacts = ContactMode::Off;
    assert!(err(bad).contains("obstacles: need contacts"));
    for (geometry, why) in [
        (Primitive::Sphere { radius: -0.1 }, "positive, finite"),
        (Primitive::Sphere { radius: 1e300 }, "at most 1e3 m"),
        (
            Primitive::Mesh {
                filename: "table.stl".into(),
                scale: [1.0; 3],
            },
            "a mesh is read only from a URDF file",
        ),
    ] {
        let mut bad = config.clone();
        bad.obstacles[0].geometry = geometry;
        assert!(err(bad).contains(why));
    }
    let mut bad = config.clone();
    bad.obstacles.push(bad.obstacles[0].clone());
    assert!(err(bad).contains("name of an earlier obstacle"));
    let mut bad = config.clone();
    bad.obstacles = (0..26)
        .map(|k| Obstacle {
            name: format!("ball{k}"),
            ..bad.obstacles[0].clone()
        })
        .collect();
    assert!(err(bad).contains("at most 25"));
    let mut bad = config;
    bad.obstacles[0].xyz[2] = f64::NAN;
    assert!(err(bad).contains("finite pose"));
}

#[test]
fn simulated_links_block_each_other_where_reported_ones_pass_through() {
    // Driven from upright to a pose that folds the hand into the upper arm (4 cm deep there,
    // the ground 25 cm away): with contacts only reported the links pass through each other;
    // simulated, the pair (not adjacent, so in rapier's collision groups) stops at contact.
    let target = [0.0, 0.0, -2.5, -2.5, 0.0];
    let description = ArmConfig::default().description().unwrap();
    let model = RigidBodyModel::new(&description, 9.81);
    let geometry =
        mtlhrl::plant::arm::clearance::ArmGeometry::new(&description, &[], &[0.0; 5]).unwrap();
    let pair = |step: &Step| {
        geometry
            .clearances(&model.link_poses(&step.info.state[..5]))
            .into_iter()
            .find(|c| c.between == ["upper_arm", "hand"])
            .expect("the pair is checked")
            .distance
    };
    let fold = |_: usize, q: &[f64], v: &[f64]| -> Vec<f64> {
        let g = model.gravity_torques(q).unwrap();
        (0..5)
            .map(|i| g[i] + 40.0 * (target[i] - q[i]) - 8.0 * v[i])
            .collect()
    };
    let deepest = |steps: &[Step]| steps.iter().map(pair).fold(f64::INFINITY, f64::min);
    let through = drive(quiet(ContactMode::Report, [0.0; 5]), 300, fold);
    assert!(deepest(&through) < -0.02, "reported: {}", deepest(&through));
    let blocked = drive(quiet(ContactMode::Simulate, [0.0; 5]), 300, fold);
    // rapier's allowed linear error (5 mm, as for the ground) is the most a contact may sink.
    assert!(
        deepest(&blocked) >= -0.005,
        "simulated: {}",
        deepest(&blocked)
    );
}
