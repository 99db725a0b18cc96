//! The arm's parameter error: what an episode's true arm has that its model does not — a
//! payload at the tip, scaled link masses, centres of mass and inertias, added joint friction,
//! an actuator gain and bias, a torque delay, a sensor bias — each fixed or drawn at every
//! reset from the episode's parameter stream ([`ParameterDraws`]). The model (and every law on
//! it) stays nominal; [`EpisodeParameters::true_arm`] and [`Actuator`] are what the simulation,
//! and the oracle law's model, use instead.

use std::collections::BTreeMap;

use nalgebra::{Matrix3, Point3, Vector3};

use crate::error::Result;
use crate::plant::arm::ArmConfig;
use crate::plant::arm::description::ArmDescription;
use crate::plant::randomization::{Parameter, ParameterDraws};

/// How a key is bounded, and its nominal value.
#[derive(Clone, Copy)]
enum Kind {
    /// A factor on a nominal value (nominal 1).
    Factor,
    /// A value of its own in `[min, max]` (nominal 0).
    Within(f64, f64),
    /// A whole number in `[0, max]` (nominal 0).
    Whole(f64),
}

impl Kind {
    fn nominal(self) -> f64 {
        match self {
            Self::Factor => 1.0,
            Self::Within(..) | Self::Whole(_) => 0.0,
        }
    }
}

/// The most control periods a torque may be delayed by.
pub const MAX_TORQUE_DELAY: f64 = 50.0;

/// The parameter-error keys of `config`, in the order their draws are taken, with their bounds.
fn keys(config: &ArmConfig) -> [(&'static str, &Parameter, Kind); 10] {
    [
        (
            "payload_mass",
            &config.payload_mass,
            Kind::Within(0.0, 100.0),
        ),
        ("link_mass_scale", &config.link_mass_scale, Kind::Factor),
        ("link_com_scale", &config.link_com_scale, Kind::Factor),
        (
            "link_inertia_scale",
            &config.link_inertia_scale,
            Kind::Factor,
        ),
        (
            "joint_viscous_friction",
            &config.joint_viscous_friction,
            Kind::Within(0.0, 1e3),
        ),
        (
            "joint_coulomb_friction",
            &config.joint_coulomb_friction,
            Kind::Within(0.0, 1e3),
        ),
        ("actuator_gain", &config.actuator_gain, Kind::Factor),
        (
            "actuator_bias",
            &config.actuator_bias,
            Kind::Within(-1.0, 1.0),
        ),
        (
            "torque_delay",
            &config.torque_delay,
            Kind::Whole(MAX_TORQUE_DELAY),
        ),
        ("sensor_bias", &config.sensor_bias, Kind::Within(-1.0, 1.0)),
    ]
}

/// Checks every parameter-error key of `config`, naming the first bad one.
pub fn validate(config: &ArmConfig) -> Result<()> {
    for (key, parameter, kind) in keys(config) {
        match kind {
            Kind::Factor => parameter.validate_factor(key)?,
            Kind::Within(min, max) => parameter.validate_within(key, min, max)?,
            Kind::Whole(max) => parameter.validate_whole(key, max)?,
        }
    }
    let bad = |why: &str| Err(crate::error::Error::Config(why.into()));
    if !config
        .payload_offset
        .iter()
        .all(|x| x.is_finite() && x.abs() <= 10.0)
    {
        return bad("payload_offset: must be finite, within 10 m");
    }
    if !(config.payload_radius.is_finite() && (0.0..=1.0).contains(&config.payload_radius)) {
        return bad("payload_radius: must be in [0, 1] m");
    }
    Ok(())
}

/// The parameter-error keys in which `config`'s plant differs from its model.
pub fn unmodelled(config: &ArmConfig) -> Vec<String> {
    keys(config)
        .into_iter()
        .filter(|(_, parameter, kind)| !parameter.is_always(kind.nominal()))
        .map(|(key, ..)| key.to_string())
        .collect()
}

/// What the actuators apply for a command `u`: `gain ⊙ u + bias` (N m; N on a prismatic joint).
#[derive(Clone, Debug, PartialEq)]
pub struct Actuator {
    /// The factor on each joint's command.
    pub gain: Vec<f64>,
    /// The effort added to each joint's command.
    pub bias: Vec<f64>,
}

impl Actuator {
    /// The effort joint `i` applies for command `u`.
    #[inline]
    pub fn apply(&self, i: usize, u: f64) -> f64 {
        self.gain[i] * u + self.bias[i]
    }
}

/// One episode's true parameters of the arm, as drawn at its reset.
#[derive(Clone, Debug, PartialEq)]
pub struct EpisodeParameters {
    /// The payload's mass at the tip, kg.
    pub payload_mass: f64,
    /// The factor on each link's mass.
    pub link_mass_scale: Vec<f64>,
    /// The factor on each link's centre of mass (its position in the link frame).
    pub link_com_scale: Vec<f64>,
    /// The factor on each link's inertia about its centre of mass.
    pub link_inertia_scale: Vec<f64>,
    /// Viscous friction added to each joint's, N m s/rad.
    pub joint_viscous_friction: Vec<f64>,
    /// Coulomb friction added to each joint's, N m.
    pub joint_coulomb_friction: Vec<f64>,
    /// The actuators' gain and bias (the bias in N m, the config's share of each effort).
    pub actuator: Actuator,
    /// Control periods between a command and the torque it applies.
    pub torque_delay: usize,
    /// The offset on each joint's measured position, rad (m): the observed position error is
    /// `q_d - (q + bias)`.
    pub sensor_bias: Vec<f64>,
}

impl EpisodeParameters {
    /// This episode's parameters of `arm` under `config`, drawn from `draws` key by key (each
    /// per-link or per-joint key one draw per link or joint, from the base outwards).
    pub fn draw(config: &ArmConfig, arm: &ArmDescription, draws: &mut ParameterDraws) -> Self {
        let n = arm.dof();
        let bias_share = |draws: &mut ParameterDraws| {
            draws
                .each(&config.actuator_bias, n)
                .iter()
                .zip(&arm.joints)
                .map(|(share, joint)| share * joint.effort)
                .collect()
        };
        Self {
            payload_mass: draws.one(&config.payload_mass),
            link_mass_scale: draws.each(&config.link_mass_scale, n),
            link_com_scale: draws.each(&config.link_com_scale, n),
            link_inertia_scale: draws.each(&config.link_inertia_scale, n),
            joint_viscous_friction: draws.each(&config.joint_viscous_friction, n),
            joint_coulomb_friction: draws.each(&config.joint_coulomb_friction, n),
            actuator: Actuator {
                gain: draws.each(&config.actuator_gain, n),
                bias: bias_share(draws),
            },
            torque_delay: draws.whole(&config.torque_delay),
            sensor_bias: draws.each(&config.sensor_bias, n),
        }
    }

    /// The true arm: `nominal` with the links scaled, the payload (a solid sphere of
    /// `config.payload_radius` at `config.payload_offset` in the tip link's frame) fixed to the
    /// last link, and the joints' friction added. A nominal draw returns `nominal`, bit for bit.
    pub fn true_arm(&self, config: &ArmConfig, nominal: &ArmDescription) -> ArmDescription {
        let mut arm = nominal.clone();
        for (i, link) in arm.links.iter_mut().enumerate() {
            link.mass *= self.link_mass_scale[i];
            link.com *= self.link_com_scale[i];
            link.inertia *= self.link_inertia_scale[i];
        }
        if self.payload_mass > 0.0 {
            let at = arm.tip_offset * Point3::from(Vector3::from(config.payload_offset));
            let (m, r) = (self.payload_mass, config.payload_radius);
            let sphere = Matrix3::identity() * (0.4 * m * r * r);
            if let Some(last) = arm.links.last_mut() {
                last.attach(m, at.coords, sphere);
            }
        }
        for (i, joint) in arm.joints.iter_mut().enumerate() {
            joint.damping += self.joint_viscous_friction[i];
            joint.friction += self.joint_coulomb_friction[i];
        }
        arm
    }

    /// The values that differ from the model's, by key (the nominal keys left out): the
    /// episode's `info.parameters`.
    pub fn report(&self, config: &ArmConfig) -> BTreeMap<String, Vec<f64>> {
        // In the order of `keys`.
        let values = [
            vec![self.payload_mass],
            self.link_mass_scale.clone(),
            self.link_com_scale.clone(),
            self.link_inertia_scale.clone(),
            self.joint_viscous_friction.clone(),
            self.joint_coulomb_friction.clone(),
            self.actuator.gain.clone(),
            self.actuator.bias.clone(),
            vec![self.torque_delay as f64],
            self.sensor_bias.clone(),
        ];
        keys(config)
            .into_iter()
            .zip(values)
            .filter(|((_, parameter, kind), _)| !parameter.is_always(kind.nominal()))
            .map(|((key, ..), v)| (key.to_string(), v))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Dynamics;
    use crate::plant::arm::sim::RapierArm;
    use crate::plant::arm::{Arm, PerJoint};
    use crate::plant::{Plant, ResetOptions};

    /// The paper's arm without noise, 0.5 s long.
    fn quiet() -> ArmConfig {
        ArmConfig {
            actuator_noise_std: 0.0,
            sensor_noise_variance: 0.0,
            process_noise_variance: Some(PerJoint::Same(0.0)),
            horizon: 0.5,
            ..ArmConfig::default()
        }
    }

    /// Every parameter-error key drawn from a range.
    fn everything_drawn() -> ArmConfig {
        ArmConfig {
            payload_mass: Parameter::Drawn([0.5, 2.0]),
            payload_offset: [0.0, 0.0, 0.05],
            link_mass_scale: Parameter::Drawn([0.8, 1.2]),
            link_com_scale: Parameter::Drawn([0.9, 1.1]),
            link_inertia_scale: Parameter::Drawn([0.8, 1.2]),
            joint_viscous_friction: Parameter::Drawn([0.0, 0.5]),
            joint_coulomb_friction: Parameter::Drawn([0.0, 0.2]),
            actuator_gain: Parameter::Drawn([0.8, 1.2]),
            actuator_bias: Parameter::Drawn([-0.02, 0.02]),
            sensor_bias: Parameter::Drawn([-0.01, 0.01]),
            ..quiet()
        }
    }

    /// `steps` steps of a fixed command; each step's joint state.
    fn run(plant: &mut Arm, command: &[f64], steps: usize) -> Vec<Vec<f64>> {
        (0..steps)
            .map(|_| plant.step(command).unwrap().info.state)
            .collect()
    }

    #[test]
    fn the_drawn_parameters_reported_are_the_ones_simulated_and_modelled_bit_for_bit() {
        let config = everything_drawn();
        let mut plant = Arm::new("arm5dof", config.clone()).unwrap();
        let reset = plant.reset(Some(3), &ResetOptions::default()).unwrap();
        let reported = reset.info.parameters.clone().unwrap();
        assert_eq!(reported.len(), 9, "every key but the delay: {reported:?}");
        // The true arm rebuilt by hand from the reported values alone.
        let mut arm = plant.description().clone();
        for (i, link) in arm.links.iter_mut().enumerate() {
            link.mass *= reported["link_mass_scale"][i];
            link.com *= reported["link_com_scale"][i];
            link.inertia *= reported["link_inertia_scale"][i];
        }
        let m = reported["payload_mass"][0];
        let sphere = Matrix3::identity() * (0.4 * m * 0.05 * 0.05);
        let at = arm.tip_offset * Point3::new(0.0, 0.0, 0.05);
        arm.links.last_mut().unwrap().attach(m, at.coords, sphere);
        for (i, joint) in arm.joints.iter_mut().enumerate() {
            joint.damping += reported["joint_viscous_friction"][i];
            joint.friction += reported["joint_coulomb_friction"][i];
        }
        let (gain, bias) = (&reported["actuator_gain"], &reported["actuator_bias"]);
        // The bias is reported in N m: its share of each effort drawn in [-0.02, 0.02].
        for (b, joint) in bias.iter().zip(&arm.joints) {
            assert!(b.abs() <= 0.02 * joint.effort && *b != 0.0);
        }
        let resolved = plant.resolved().clone();
        let (q0, v0) = (&resolved.initial_position, &resolved.initial_velocity);
        let h = config.dt / config.substeps as f64;
        let mut sim = RapierArm::new(&arm, config.gravity, h, q0, v0, None);
        let command = [5.0, -3.0, 2.0, 1.0, -0.5];
        for (k, state) in run(&mut plant, &command, 20).iter().enumerate() {
            for s in 0..config.substeps {
                let disturbance = resolved.disturbance((k * config.substeps + s) as f64 * h);
                let torque: Vec<f64> = (0..5)
                    .map(|i| gain[i] * command[i] + bias[i] + disturbance[i])
                    .collect();
                sim.step(&torque);
            }
            let expected: Vec<f64> = sim
                .positions()
                .into_iter()
                .chain(sim.velocities())
                .collect();
            assert_eq!(state, &expected, "step {k}");
        }
        // The sensor's offset is on the observed position error alone.
        let step = plant.step(&command).unwrap();
        let (q, reference) = (&step.info.state, &step.info.reference);
        for i in 0..5 {
            let biased = reference[i] - (q[i] + reported["sensor_bias"][i]);
            assert_eq!(step.observation[i], biased);
        }
        // The episode's model is the model of that arm with those actuators; the nominal
        // model names what it leaves out.
        let by_hand = plant
            .model
            .of_true_arm(&arm, plant.parameters.as_ref().unwrap());
        let (e, u) = (
            [0.1, -0.2, 0.05, 0.0, 0.3, 0.5, 0.1, -0.4, 0.2, 0.0],
            [1.0; 5],
        );
        let truth = plant.true_dynamics();
        assert_eq!(
            truth.drift(1.0, &e, &u).unwrap(),
            by_hand.drift(1.0, &e, &u).unwrap()
        );
        assert_eq!(
            truth.input_matrix(1.0, &e, &u).unwrap(),
            by_hand.input_matrix(1.0, &e, &u).unwrap()
        );
        assert_ne!(
            truth.drift(1.0, &e, &u).unwrap(),
            plant.dynamics().drift(1.0, &e, &u).unwrap()
        );
        let nominal = plant.dynamics().unmodelled();
        assert!(
            nominal.iter().any(|l| l.starts_with("payload_mass:")),
            "{nominal:?}"
        );
        assert!(
            truth
                .unmodelled()
                .iter()
                .all(|l| !l.starts_with("payload_mass"))
        );
    }

    #[test]
    fn draws_replay_by_seed_and_leave_every_noise_stream_as_it_was() {
        let noisy = ArmConfig {
            sensor_noise_variance: 0.01,
            actuator_noise_std: 0.05,
            process_noise_variance: Some(PerJoint::Same(0.05)),
            ..quiet()
        };
        let with_bias = ArmConfig {
            sensor_bias: Parameter::Drawn([-0.1, 0.1]),
            // A zero-width range: the true-arm path with its nominal values.
            link_mass_scale: Parameter::Drawn([1.0, 1.0]),
            ..noisy.clone()
        };
        let mut nominal = Arm::new("arm5dof", noisy).unwrap();
        let mut biased = Arm::new("arm5dof", with_bias.clone()).unwrap();
        let options = ResetOptions::default();
        nominal.reset(Some(5), &options).unwrap();
        let b = biased.reset(Some(5), &options).unwrap();
        let bias = b.info.parameters.clone().unwrap()["sensor_bias"].clone();
        assert_eq!(
            b.info.parameters.as_ref().unwrap().len(),
            1,
            "only the non-nominal key"
        );
        let command = [3.0, -2.0, 1.0, 0.5, 0.0];
        for _ in 0..10 {
            let (x, y) = (
                nominal.step(&command).unwrap(),
                biased.step(&command).unwrap(),
            );
            // The same noise, so the same states bit for bit; the same sensor noise on the
            // velocity errors; the positions' off by the bias.
            assert_eq!(x.info.state, y.info.state);
            assert_eq!(x.observation[5..], y.observation[5..]);
            for (i, b) in bias.iter().enumerate() {
                // One rounding of each of qd - (q + b) and + b: within 1e-12 of qd - q.
                assert!((y.observation[i] + b - x.observation[i]).abs() < 1e-12);
            }
        }
        // A reset with the seed draws the same; without one, the stream's next values.
        let again = biased
            .reset(Some(5), &options)
            .unwrap()
            .info
            .parameters
            .unwrap();
        assert_eq!(again["sensor_bias"], bias);
        let next = biased
            .reset(None, &options)
            .unwrap()
            .info
            .parameters
            .unwrap();
        assert_ne!(next["sensor_bias"], bias);
        let mut other = Arm::new("arm5dof", with_bias).unwrap();
        let fixed = ResetOptions {
            parameter_seed: Some(5),
            ..ResetOptions::default()
        };
        let drawn = other
            .reset(Some(99), &fixed)
            .unwrap()
            .info
            .parameters
            .unwrap();
        assert_eq!(
            drawn["sensor_bias"], bias,
            "a parameter seed fixes the draw"
        );
    }

    #[test]
    fn a_delayed_torque_is_the_command_of_k_periods_before() {
        let delayed = ArmConfig {
            torque_delay: Parameter::Fixed(3.0),
            ..quiet()
        };
        let mut plant = Arm::new("arm5dof", delayed).unwrap();
        let mut reference = Arm::new("arm5dof", quiet()).unwrap();
        let options = ResetOptions::default();
        let reset = plant.reset(Some(1), &options).unwrap();
        assert_eq!(reset.info.parameters.unwrap()["torque_delay"], [3.0]);
        reference.reset(Some(1), &options).unwrap();
        let commands: Vec<[f64; 5]> = (0..12).map(|k| [k as f64, -1.0, 2.0, 0.0, 0.5]).collect();
        let zero = [0.0; 5];
        for k in 0..12 {
            let late = if k < 3 { &zero } else { &commands[k - 3] };
            let (x, y) = (
                plant.step(&commands[k]).unwrap(),
                reference.step(late).unwrap(),
            );
            assert_eq!(x.info.state, y.info.state, "step {k}");
        }
    }

    #[test]
    fn the_oracles_view_is_the_unbiased_error_its_command_will_meet() {
        let config = ArmConfig {
            torque_delay: Parameter::Fixed(3.0),
            sensor_bias: Parameter::Fixed(0.02),
            payload_mass: Parameter::Fixed(1.0),
            disturbance_scale: 0.0,
            ..quiet()
        };
        let mut plant = Arm::new("arm5dof", config).unwrap();
        let mut observation = plant
            .reset(Some(2), &ResetOptions::default())
            .unwrap()
            .observation;
        let truth = plant.true_dynamics();
        assert_eq!(truth.command_delay(), 3);
        // The commands sent so far, behind the three periods of no effort the plant starts with.
        let mut sent = vec![vec![0.0; 5]; 3];
        for k in 0..4 {
            let pending = sent[sent.len() - 3..].to_vec();
            let t = plant.info().unwrap().time;
            let (at, view) = truth.oracle_view(t, &observation, &pending).unwrap();
            // The next three steps apply the pending commands, whatever is sent meanwhile.
            let mut step = None;
            for j in 0..3 {
                let command = vec![10.0 - (3 * k + j) as f64, 4.0, -3.0, 1.0, 0.5];
                step = Some(plant.step(&command).unwrap());
                sent.push(command);
            }
            let step = step.unwrap();
            let (state, reference) = (&step.info.state, &step.info.reference);
            assert!((step.info.time - at).abs() < 1e-12);
            // The model integrated as rapier integrates, against rapier, over 30 ms: within
            // 1e-4 rad and 5e-3 rad/s (the rigid-body model's and the multibody's arithmetic
            // differ), where the error itself moves by 0.1 to 1 rad/s: the view is the error
            // the command will meet, not the one observed.
            let (mut missed, mut moved) = (0.0, 0.0);
            for i in 0..5 {
                let q_missed = (view[i] - (reference[i] - state[i])).abs();
                let v_missed = (view[5 + i] - step.observation[5 + i]).abs();
                assert!(
                    q_missed < 1e-4 && v_missed < 5e-3,
                    "k {k} joint {i}: {q_missed} rad, {v_missed} rad/s"
                );
                missed += v_missed;
                moved += (step.observation[5 + i] - observation[5 + i]).abs();
            }
            assert!(missed < 0.02 * moved, "k {k}: {missed} of {moved} rad/s");
            observation = step.observation;
        }
        // Without a delay or a bias the view is the observation.
        let mut nominal = Arm::new("arm5dof", quiet()).unwrap();
        let observation = nominal
            .reset(Some(2), &ResetOptions::default())
            .unwrap()
            .observation;
        let model = nominal.true_dynamics();
        assert_eq!(
            model.oracle_view(0.0, &observation, &[]).unwrap(),
            (0.0, observation)
        );
    }

    #[test]
    fn bad_parameter_errors_are_refused_by_name() {
        for (config, why) in [
            (
                ArmConfig {
                    payload_mass: Parameter::Fixed(-1.0),
                    ..quiet()
                },
                "payload_mass: must lie in [0, 100]",
            ),
            (
                ArmConfig {
                    link_mass_scale: Parameter::Drawn([1.2, 0.8]),
                    ..quiet()
                },
                "link_mass_scale: a range is [low, high]",
            ),
            (
                ArmConfig {
                    actuator_gain: Parameter::Fixed(f64::NAN),
                    ..quiet()
                },
                "actuator_gain: must be finite",
            ),
            (
                ArmConfig {
                    torque_delay: Parameter::Drawn([0.0, 2.5]),
                    ..quiet()
                },
                "torque_delay: must be a whole number",
            ),
            (
                ArmConfig {
                    link_inertia_scale: Parameter::Fixed(0.0),
                    ..quiet()
                },
                "link_inertia_scale: a factor must be > 0",
            ),
            (
                ArmConfig {
                    payload_radius: -0.1,
                    ..quiet()
                },
                "payload_radius",
            ),
        ] {
            let Err(err) = Arm::new("arm5dof", config) else {
                panic!("{why}: accepted");
            };
            assert!(err.to_string().contains(why), "{err}");
        }
    }
}
