//! Reference controllers of second-order plants (the arm), whose error state splits as
//! `e = [e_q, e_v]` with `de_q = e_v dt` and `de_v = (f_v(e, 0) + B_v u) dt + noise`.
//!
//! * Computed torque: `u = B_v^-1 (-kp e_q - kd e_v - f_v(e, 0))` makes the error dynamics
//!   `e_q'' + kd e_q' + kp e_q = 0`. For the arm (B_v = -M^-1) this is the textbook
//!   `u = M (q_d'' + kp e_q + kd e_v) + C q' + G + D q'`. It uses the model only through
//!   [`Dynamics`], so it also runs on a remote model.
//!   With its observer on, it acts instead on a Kalman filter's estimate of `e` and cancels
//!   the filter's estimate `d` of the unmodelled error acceleration (the disturbance):
//!   `u = B_v^-1 (-kp ê_q - kd ê_v - f_v(ê, 0) - d̂)` ([`ObserverConfig`]).
//! * PD + gravity compensation: `u = Kp e_q + Kd e_v + G(q)`, per-joint gains scaled by the
//!   diagonal of M(0); it needs the arm's rigid-body model, so in process only.
//!
//! Both act on the observation `[e + sensor noise, q_d, q_d']` and clip to the torque limits.

use std::sync::Arc;

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::control::{Controller, clip_to};
use crate::error::{Error, Result};
use crate::model::Dynamics;
use crate::plant::BoxSpace;
use crate::plant::arm::ArmModel;

/// Gains as a natural frequency and damping ratio (`[controller.computed_torque]`, `[controller.pd]`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct SecondOrderGains {
    /// Natural frequency omega of each joint's error dynamics, rad/s.
    pub natural_frequency: f64,
    /// Damping ratio zeta.
    pub damping_ratio: f64,
}

impl Default for SecondOrderGains {
    fn default() -> Self {
        Self {
            natural_frequency: 10.0,
            damping_ratio: 1.0,
        }
    }
}

impl SecondOrderGains {
    /// (kp, kd) = (omega^2, 2 zeta omega).
    fn gains(&self, section: &str) -> Result<(f64, f64)> {
        let (w, z) = (self.natural_frequency, self.damping_ratio);
        if !(w.is_finite() && w > 0.0 && z.is_finite() && z >= 0.0) {
            return Err(Error::Config(format!(
                "controller.{section}: natural_frequency must be > 0, damping_ratio >= 0"
            )));
        }
        Ok((w * w, 2.0 * z * w))
    }
}

fn split_dims(model: &dyn Dynamics, what: &str) -> Result<usize> {
    let (n, m) = (model.state_dim(), model.action_dim());
    if n != 2 * m {
        return Err(Error::Numerical(format!(
            "{what} needs a second-order plant (state 2 x action); state {n}, action {m}"
        )));
    }
    Ok(m)
}

/// The computed torque's config (`[controller.computed_torque]`): its gains and its observer.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct ComputedTorqueConfig {
    /// Natural frequency omega of each joint's error dynamics, rad/s.
    pub natural_frequency: f64,
    /// Damping ratio zeta.
    pub damping_ratio: f64,
    /// The state observer the law acts on (off: it acts on the observed error itself).
    pub observer: ObserverConfig,
}

impl Default for ComputedTorqueConfig {
    fn default() -> Self {
        let gains = SecondOrderGains::default();
        Self {
            natural_frequency: gains.natural_frequency,
            damping_ratio: gains.damping_ratio,
            observer: ObserverConfig::default(),
        }
    }
}

/// A steady-state Kalman filter of each joint's error `[e_q, e_v]` and of an unmodelled error
/// acceleration `d` (a random walk: the disturbance, the model's errors), predicting with the
/// model's error acceleration under the torque applied. The law then acts on the estimate and
/// cancels the estimated `d` (an extended-state observer).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct ObserverConfig {
    /// Whether the law acts on the observer's estimate.
    pub enabled: bool,
    /// The variance of the sensor noise on each observed error component it assumes.
    pub sensor_noise_variance: f64,
    /// Standard deviation of the white error acceleration it assumes (process and actuator
    /// noise through M^-1), rad/s^2, held over a control period.
    pub acceleration_noise: f64,
    /// Standard deviation of the unmodelled acceleration's random walk, rad/s^2 per sqrt(s).
    pub disturbance_rate: f64,
}

impl Default for ObserverConfig {
    fn default() -> Self {
        Self {
            enabled: false,
            sensor_noise_variance: 0.01,
            acceleration_noise: 10.0,
            disturbance_rate: 1000.0,
        }
    }
}

impl ObserverConfig {
    fn validate(&self) -> Result<()> {
        let positive = |v: f64| v.is_finite() && v > 0.0;
        if positive(self.sensor_noise_variance)
            && positive(self.acceleration_noise)
            && positive(self.disturbance_rate)
        {
            Ok(())
        } else {
            Err(Error::Config(
                "controller.computed_torque.observer: sensor_noise_variance, acceleration_noise and disturbance_rate must be > 0".into(),
            ))
        }
    }

    /// The steady-state Kalman gain (rows p, v, d; columns the p and v innovations) of the
    /// per-joint model `p' = v, v' = a + d, d' = noise` sampled every `dt`.
    fn gain(&self, dt: f64) -> nalgebra::Matrix3x2<f64> {
        use nalgebra::{Matrix2, Matrix2x3, Matrix3, Vector3};
        let f = Matrix3::new(1.0, dt, 0.5 * dt * dt, 0.0, 1.0, dt, 0.0, 0.0, 1.0);
        let h = Matrix2x3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0);
        let g = Vector3::new(0.5 * dt * dt, dt, 0.0);
        let mut q = g * g.transpose() * self.acceleration_noise.powi(2);
        q[(2, 2)] = self.disturbance_rate.powi(2) * dt;
        let r = Matrix2::identity() * self.sensor_noise_variance;
        let mut p = Matrix3::identity();
        let mut k = nalgebra::Matrix3x2::zeros();
        // The Riccati recursion converges geometrically; a few thousand steps reach its fixed
        // point to rounding for any of these models.
        for _ in 0..5000 {
            let prior = f * p * f.transpose() + q;
            let s = h * prior * h.transpose() + r;
            let s_inv = s.try_inverse().expect("R > 0 keeps S positive definite");
            k = prior * h.transpose() * s_inv;
            p = (Matrix3::identity() - k * h) * prior;
        }
        k
    }
}

/// The observer's state between steps.
#[derive(Clone, Debug)]
struct Estimate {
    /// Time of the last step.
    time: f64,
    /// The error estimate `[e_q, e_v]` at it.
    error: Vec<f64>,
    /// The model's error acceleration then is `drift + input torque` (the rows of e_v).
    drift: DVector<f64>,
    input: DMatrix<f64>,
    /// The torque applied then: the law's own, or what it was told the plant was given
    /// ([`Controller::applied`]).
    torque: Vec<f64>,
    /// The unmodelled error acceleration's estimate.
    disturbance: Vec<f64>,
}

/// Computed torque through the error dynamics; see the module docs.
pub struct ComputedTorque {
    model: Arc<dyn Dynamics>,
    kp: f64,
    kd: f64,
    space: BoxSpace,
    dof: usize,
    observer: Option<ObserverConfig>,
    /// The Kalman gain and the period it was computed for.
    gain: Option<(f64, nalgebra::Matrix3x2<f64>)>,
    estimate: Option<Estimate>,
}

impl ComputedTorque {
    /// The controller for `model` with torques clipped into `space`.
    pub fn new(
        model: Arc<dyn Dynamics>,
        space: &BoxSpace,
        config: &ComputedTorqueConfig,
    ) -> Result<Self> {
        let dof = split_dims(model.as_ref(), "computed torque")?;
        let (kp, kd) = SecondOrderGains {
            natural_frequency: config.natural_frequency,
            damping_ratio: config.damping_ratio,
        }
        .gains("computed_torque")?;
        config.observer.validate()?;
        let observer = config.observer.enabled.then_some(config.observer);
        Ok(Self {
            model,
            kp,
            kd,
            space: space.clone(),
            dof,
            observer,
            gain: None,
            estimate: None,
        })
    }

    /// The observer's estimate of the error and of the unmodelled acceleration at `time` from
    /// the observed error `y`. An episode starts when time does not advance: the estimate is
    /// then the observation itself. One law follows one episode at a time (every caller here
    /// does): episodes interleaved on one law would mix their estimates.
    fn estimate(&mut self, config: &ObserverConfig, y: &[f64], time: f64) -> (Vec<f64>, Vec<f64>) {
        let m = self.dof;
        let Some(last) = self.estimate.as_ref().filter(|last| time > last.time) else {
            return (y.to_vec(), vec![0.0; m]);
        };
        let dt = time - last.time;
        let k = match self.gain {
            Some((period, k)) if (period - dt).abs() <= 1e-9 * dt => k,
            _ => {
                let k = config.gain(dt);
                self.gain = Some((dt, k));
                k
            }
        };
        let mut error = vec![0.0; 2 * m];
        let mut disturbance = last.disturbance.clone();
        let modelled = acceleration(&last.drift, &last.input, &last.torque);
        for i in 0..m {
            let a = modelled[i] + last.disturbance[i];
            let p = last.error[i] + dt * last.error[m + i] + 0.5 * dt * dt * a;
            let v = last.error[m + i] + dt * a;
            let (np, nv) = (y[i] - p, y[m + i] - v);
            error[i] = p + k[(0, 0)] * np + k[(0, 1)] * nv;
            error[m + i] = v + k[(1, 0)] * np + k[(1, 1)] * nv;
            disturbance[i] += k[(2, 0)] * np + k[(2, 1)] * nv;
        }
        (error, disturbance)
    }
}

impl Controller for ComputedTorque {
    fn reset(&mut self, _seed: u64) {
        self.estimate = None;
    }

    /// `[0 I; -kp I -kd I]`: the law cancels the drift, so this is exact while the torques stay
    /// inside their limits (on the estimate, with the observer on).
    fn linear_closed_loop(&self) -> Option<DMatrix<f64>> {
        let m = self.dof;
        let mut a = DMatrix::zeros(2 * m, 2 * m);
        for i in 0..m {
            a[(i, m + i)] = 1.0;
            a[(m + i, i)] = -self.kp;
            a[(m + i, m + i)] = -self.kd;
        }
        Some(a)
    }

    fn act(&mut self, observation: &[f64], time: f64) -> Result<Vec<f64>> {
        let m = self.dof;
        let observed = &observation[..2 * m];
        let (e, disturbance) = match self.observer {
            Some(config) => self.estimate(&config, observed, time),
            None => (observed.to_vec(), vec![0.0; m]),
        };
        let zero = vec![0.0; m];
        let drift = self.model.drift(time, &e, &zero)?;
        let input = self.model.input_matrix(time, &e, &zero)?;
        let b_v: DMatrix<f64> = input.rows(m, m).into_owned();
        let target = DVector::from_fn(m, |i, _| {
            -self.kp * e[i] - self.kd * e[m + i] - drift[m + i] - disturbance[i]
        });
        let u = b_v
            .clone()
            .lu()
            .solve(&target)
            .ok_or_else(|| Error::Numerical("the input matrix is singular".into()))?;
        let mut u: Vec<f64> = u.iter().copied().collect();
        clip_to(&self.space, &mut u);
        if self.observer.is_some() {
            // The next step predicts with the model's error acceleration under the (clipped)
            // torque applied: drift is affine in u.
            self.estimate = Some(Estimate {
                time,
                error: e,
                drift: drift.rows(m, m).into_owned(),
                input: b_v,
                torque: u.clone(),
                disturbance,
            });
        }
        Ok(u)
    }

    /// The observer predicts with the torque the plant was given: were it to predict with its
    /// own, a residual added to it would look like an unmodelled acceleration, which the
    /// disturbance estimate would learn and the law cancel.
    fn applied(&mut self, action: &[f64]) {
        if let Some(last) = self.estimate.as_mut() {
            last.torque = action.to_vec();
        }
    }
}

/// The model's error acceleration `drift + input u` under torque `u`.
fn acceleration(drift: &DVector<f64>, input: &DMatrix<f64>, u: &[f64]) -> Vec<f64> {
    (drift + input * DVector::from_column_slice(u))
        .iter()
        .copied()
        .collect()
}

/// PD + gravity compensation on the arm; see the module docs.
pub struct PdGravity {
    model: Arc<dyn Dynamics>,
    kp: DVector<f64>,
    kd: DVector<f64>,
    space: BoxSpace,
}

impl PdGravity {
    /// The controller for the arm model `model` with torques clipped into `space`.
    pub fn new(
        model: Arc<dyn Dynamics>,
        space: &BoxSpace,
        gains: &SecondOrderGains,
    ) -> Result<Self> {
        let arm = model.as_any().downcast_ref::<ArmModel>().ok_or_else(|| {
            Error::Numerical(
                "PD + gravity compensation needs the arm's rigid-body model in process".into(),
            )
        })?;
        let (kp, kd) = gains.gains("pd")?;
        let inertia = arm
            .rigid_body()
            .mass_matrix(&vec![0.0; arm.rigid_body().dof()])?
            .diagonal();
        Ok(Self {
            kp: &inertia * kp,
            kd: &inertia * kd,
            space: space.clone(),
            model,
        })
    }
}

impl Controller for PdGravity {
    fn reset(&mut self, _seed: u64) {}

    fn act(&mut self, observation: &[f64], time: f64) -> Result<Vec<f64>> {
        let arm = self
            .model
            .as_any()
            .downcast_ref::<ArmModel>()
            .expect("checked at construction");
        let m = self.kp.len();
        let (q, _) = arm.joint_state(time, &observation[..2 * m]);
        let gravity = arm.rigid_body().gravity_torques(&q)?;
        let mut u: Vec<f64> = (0..m)
            .map(|i| self.kp[i] * observation[i] + self.kd[i] * observation[m + i] + gravity[i])
            .collect();
        clip_to(&self.space, &mut u);
        Ok(u)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::Controller;
    use crate::eval::protocol::{EvalConfig, evaluate};
    use crate::plant::arm::{Arm, ArmConfig, ID};
    use crate::plant::{Plant, ResetOptions};

    fn law(plant: &Arm, observer: bool) -> ComputedTorque {
        let config = ComputedTorqueConfig {
            natural_frequency: 30.0,
            damping_ratio: 1.5,
            observer: ObserverConfig {
                enabled: observer,
                ..Default::default()
            },
        };
        ComputedTorque::new(plant.dynamics(), &plant.spec().action_space, &config).unwrap()
    }

    /// One closed-loop episode of `steps` periods: the torques' bits, and from the second
    /// second on the sums of squares of (observation - true error) and (estimate - true error)
    /// over every component.
    fn episode(
        plant: &mut Arm,
        law: &mut ComputedTorque,
        seed: u64,
        steps: usize,
    ) -> (Vec<u64>, [f64; 2], [f64; 2]) {
        let model = plant.dynamics();
        let error_state =
            |info: &crate::plant::StepInfo| model.error_state(info.time, &info.state).unwrap();
        let reset = plant.reset(Some(seed), &ResetOptions::default()).unwrap();
        let (mut observation, mut truth) = (reset.observation, error_state(&reset.info));
        law.reset(seed);
        let (mut torques, mut sensor, mut estimate) = (Vec::new(), [0.0; 2], [0.0; 2]);
        for k in 0..steps {
            let u = law.act(&observation, k as f64 * plant.spec().dt).unwrap();
            torques.extend(u.iter().map(|v| v.to_bits()));
            if k >= 100 {
                let estimated = &law.estimate.as_ref().unwrap().error;
                for i in 0..10 {
                    sensor[i / 5] += (observation[i] - truth[i]).powi(2);
                    estimate[i / 5] += (estimated[i] - truth[i]).powi(2);
                }
            }
            let step = plant.step(&u).unwrap();
            (observation, truth) = (step.observation, error_state(&step.info));
        }
        (torques, sensor, estimate)
    }

    #[test]
    fn the_observer_estimates_the_arm_position_error_closer_than_the_sensor_reads_it() {
        let mut plant = Arm::new(ID, ArmConfig::default()).unwrap();
        let mut law = law(&plant, true);
        // 1 to 15 s: quiet tracking and the first half of the disturbance window.
        let (_, sensor, estimate) = episode(&mut plant, &mut law, 3, 1500);
        let rms = |sums: [f64; 2]| sums.map(|s| (s / 7000.0).sqrt());
        let (sensor, estimate) = (rms(sensor), rms(estimate));
        // The sensor's RMS error is its noise, 0.1 (7000 draws per half: within 3 %).
        for s in sensor {
            assert!((s - 0.1).abs() < 0.003, "sensor RMS {s}");
        }
        // Positions: measured 0.011-0.015 on seeds 0-4 (a ratio of 0.11-0.15); 0.25 is more than
        // twice the worst of them. Velocities are not filtered much (0.098-0.100): the unknown
        // disturbance moves the hand's velocity by up to 0.65 rad/s per period, so the filter
        // must follow the velocity observations closely to estimate it.
        assert!(
            estimate[0] < 0.25 * sensor[0],
            "position RMS {} against {}",
            estimate[0],
            sensor[0]
        );
        assert!(
            estimate[1] < 1.05 * sensor[1],
            "velocity RMS {} against {}",
            estimate[1],
            sensor[1]
        );
    }

    #[test]
    fn the_observer_starts_over_with_each_episode() {
        let mut plant = Arm::new(ID, ArmConfig::default()).unwrap();
        let mut fresh = law(&plant, true);
        let (first, _, _) = episode(&mut plant, &mut fresh, 7, 50);
        // A law that ran another episode before acts bit for bit as a fresh one, whether the new
        // episode is announced by reset or only by its time starting over at 0.
        let mut reused = law(&plant, true);
        episode(&mut plant, &mut reused, 2, 80);
        assert_eq!(episode(&mut plant, &mut reused, 7, 50).0, first);
        episode(&mut plant, &mut reused, 2, 80);
        let reset = plant.reset(Some(7), &ResetOptions::default()).unwrap();
        let u = reused.act(&reset.observation, 0.0).unwrap();
        assert_eq!(
            u.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            first[..5]
        );
        // At t = 0 the law acts on the observation itself: as the law without an observer.
        let mut plain = law(&plant, false);
        assert_eq!(plain.act(&reset.observation, 0.0).unwrap(), u);
    }

    #[test]
    fn the_observer_predicts_with_the_torque_applied_not_its_own() {
        // No noise and no disturbance: the only acceleration the model does not know of is the
        // rapier integration's own difference from it.
        let mut plant = Arm::new(
            ID,
            ArmConfig {
                process_noise_variance: Some(0.0.into()),
                actuator_noise_std: 0.0,
                sensor_noise_variance: 0.0,
                disturbance_amplitude: 0.0,
                ..Default::default()
            },
        )
        .unwrap();
        let space = plant.spec().action_space.clone();
        // A residual of 3 N m on every joint, as a residual policy adds it; returns the
        // largest disturbance estimate over the last 2 of 3 s.
        let mut largest_disturbance = |told: bool| {
            let mut law = law(&plant, true);
            let mut observation = plant
                .reset(Some(0), &ResetOptions::default())
                .unwrap()
                .observation;
            let mut largest = 0.0_f64;
            for k in 0..300 {
                let mut u = law.act(&observation, k as f64 * 0.01).unwrap();
                u.iter_mut().for_each(|v| *v += 3.0);
                clip_to(&space, &mut u);
                if told {
                    law.applied(&u);
                }
                if k >= 100 {
                    let d = &law.estimate.as_ref().unwrap().disturbance;
                    largest = d.iter().fold(largest, |a, d| a.max(d.abs()));
                }
                observation = plant.step(&u).unwrap().observation;
            }
            largest
        };
        let (told, not_told) = (largest_disturbance(true), largest_disturbance(false));
        // Not told, the filter learns the residual's acceleration M^-1 r as a disturbance
        // (the law then cancels it); told, only the model's error is left in the estimate.
        // Measured: 58.1 rad/s^2 not told, 0.17 told; a tenth leaves room for either to move.
        assert!(
            told < 0.1 * not_told,
            "largest disturbance estimate {told} told of the residual, {not_told} not told"
        );
    }

    #[test]
    fn an_observer_with_a_bad_noise_is_refused_by_name() {
        let plant = Arm::new(ID, ArmConfig::default()).unwrap();
        // Refused whether the observer is on or off: a bad setting is an error before it is used.
        for (bad, enabled) in [0.0, -1.0, f64::NAN, f64::INFINITY]
            .into_iter()
            .flat_map(|bad| [(bad, true), (bad, false)])
        {
            let mut config = ComputedTorqueConfig::default();
            config.observer.enabled = enabled;
            config.observer.disturbance_rate = bad;
            let error = ComputedTorque::new(plant.dynamics(), &plant.spec().action_space, &config)
                .err()
                .expect("refused");
            assert!(
                matches!(&error, Error::Config(m) if m.contains("computed_torque.observer")),
                "{error}"
            );
        }
    }

    #[test]
    fn acting_on_the_estimate_lowers_the_arm_iae() {
        let mut plant = Arm::new(
            ID,
            ArmConfig {
                horizon: 12.0,
                ..Default::default()
            },
        )
        .unwrap();
        let config = EvalConfig {
            seeds: 2,
            ..Default::default()
        };
        let iae = |observer: bool, plant: &mut Arm| {
            let mut law = law(plant, observer);
            evaluate(plant, &mut law, "computed_torque", &config)
                .unwrap()
                .0
                .mean
                .iae
        };
        let (plain, observed) = (iae(false, &mut plant), iae(true, &mut plant));
        // Over the first 12 s (the transient, quiet tracking, 2 s of the disturbance), measured
        // on 20 seeds: 2.94 ± 0.10 plain, 2.12 ± 0.11 observed, a ratio of 0.72 (0.74 on these
        // two seeds): the observer removes most of the sensor noise's share and cancels the
        // disturbance. 0.85 leaves room for two seeds' spread.
        assert!(
            observed < 0.85 * plain,
            "IAE {observed} with the observer, {plain} without"
        );
    }
}
