//! `arm5dof`: the paper's 5-DOF manipulator (§"5-DOF Robot Manipulator"), from
//! `urdf/arm5dof.urdf`, simulated by rapier3d-f64 as a torque-controlled multibody:
//!
//! ```text
//! M(q) q'' + C(q, q') q' + G(q) + D q' = u (1 + sigma_a xi) + w + Dist(t)
//! ```
//! with actuator noise xi ~ N(0, I) and process noise w ~ N(0, var_w I) drawn once per control
//! period and held over it, Dist(t) the paper's windowed disturbance (active for 10 <= t < 20 s),
//! and sensor noise v ~ N(0, var_v I) on the observed error. The reference is
//! q_d(t) = A sin(f t + phi); the error state is e = [q_d - q, q_d' - q'] (10-D), the tracked
//! error (for rewards and metrics) is q_d - q, and the observation is
//! `[e + v (10), q_d (5), q_d' (5)]`.

pub mod clearance;
pub mod description;
pub mod rigid_body;
pub mod sim;

use std::f64::consts::PI;
use std::path::PathBuf;
use std::sync::Arc;

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result, check_vector};
use crate::model::Dynamics;
use crate::plant::episode::Episode;
use crate::plant::noise::{GaussianStream, StreamId};
use crate::plant::{
    ActionBounds, BoxSpace, ContactReport, ErrorCost, NoiseSource, Plant, PlantSpec, Reset,
    ResetOptions, Step, StepInfo, apply_action_bounds, tracking_reward,
};
use clearance::{ArmGeometry, Clearance};
use description::{ARM5DOF_URDF, ArmDescription};
use rigid_body::RigidBodyModel;
use sim::RapierArm;

/// Plant id.
pub const ID: &str = "arm5dof";
/// One line on the plant.
pub const DESCRIPTION: &str = "5-DOF URDF arm in rapier3d (paper §5-DOF), torque control, actuator/process/sensor noise, windowed disturbance";

/// The registry entry.
pub const ENTRY: super::PlantEntry = super::PlantEntry {
    id: ID,
    description: DESCRIPTION,
    default_config: include_str!("../../../configs/arm5dof.toml"),
    training_defaults: Some(include_str!("../../../configs/training/arm5dof.toml")),
    urdf: Some(description::ARM5DOF_URDF),
    path_keys: &["urdf"],
    episode_keys: "horizon / dt",
    substep_ns: 8_000.0,
    model_point_ns: 70_000.0,
    build: |config| Ok(Box::new(Arm5dof::new(crate::config::from_table(config)?)?)),
    model: |config| {
        Ok(Arc::new(ArmModel::new(&crate::config::from_table(
            config,
        )?)?))
    },
    effective_config: |config| {
        let typed: Arm5dofConfig = crate::config::from_table(config)?;
        typed.description()?;
        typed.validate()?;
        crate::config::to_table(&typed)
    },
};
/// Joints.
pub const DOF: usize = 5;

/// Every parameter of the plant; `configs/arm5dof.toml` documents each one.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Arm5dofConfig {
    /// URDF file of the arm; `None` uses the built-in `urdf/arm5dof.urdf`.
    pub urdf: Option<PathBuf>,
    /// Gravity along -Z, m/s^2.
    pub gravity: f64,
    /// Factor on every joint's URDF damping (0 switches joint friction off).
    pub damping_scale: f64,
    /// Reflected rotor inertia of each joint's geared actuator, kg m^2.
    pub armature: [f64; DOF],
    /// q(0), rad.
    pub initial_position: [f64; DOF],
    /// q'(0), rad/s.
    pub initial_velocity: [f64; DOF],
    /// A of the reference q_d = A sin(f t + phi).
    pub reference_amplitude: f64,
    /// f of the reference, rad/s.
    pub reference_frequency: f64,
    /// phi of the reference per joint, rad.
    pub reference_phases: [f64; DOF],
    /// A of Dist(t), N m.
    pub disturbance_amplitude: f64,
    /// The factor in front of Dist(t).
    pub disturbance_scale: f64,
    /// f of Dist(t), rad/s.
    pub disturbance_frequency: f64,
    /// The per-joint factors of Dist(t) (the paper's 1 and 0.9).
    pub disturbance_gains: [f64; DOF],
    /// The per-joint phases of Dist(t), rad, as printed in the paper.
    pub disturbance_phases: [f64; DOF],
    /// Dist(t) is active for disturbance_start <= t < disturbance_end, s.
    pub disturbance_start: f64,
    /// End of the disturbance window, s.
    pub disturbance_end: f64,
    /// Variance of the process-noise torque w per joint, drawn once per control period, N^2 m^2.
    pub process_noise_variance: f64,
    /// sigma_a of the multiplicative actuator noise u (1 + sigma_a xi).
    pub actuator_noise_std: f64,
    /// Variance of the sensor noise on each observed error component.
    pub sensor_noise_variance: f64,
    /// Control period, s.
    pub dt: f64,
    /// Rapier steps per control period.
    pub substeps: usize,
    /// Episode length, s.
    pub horizon: f64,
    /// `clip` or `reject` torques beyond the URDF efforts.
    pub action_bounds: ActionBounds,
    /// The episode terminates as diverged when some |q'_i| exceeds this, rad/s.
    pub divergence_velocity: f64,
    /// How the reward charges the position error: `squared` or `absolute` (`|q_d - q|_1`).
    pub error_cost: ErrorCost,
    /// Weight rho of the action term in the reward -(c(q_d - q) + rho |u / effort|^2) dt.
    pub action_cost: f64,
    /// `off`: no geometry; `report`: every step's info carries the clearance between the links,
    /// the ground and the obstacles (the physics unchanged); `simulate`: that report, and rapier
    /// resolves the contacts.
    pub contacts: ContactMode,
    /// Static shapes in the arm's workspace (need `contacts` other than `off`).
    pub obstacles: Vec<Obstacle>,
}

/// What the arm does with its links' collision shapes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ContactMode {
    /// Nothing: the links pass through each other and the ground (the paper's protocol).
    #[default]
    Off,
    /// The clearance reported in every step's info; the physics as with `off`.
    Report,
    /// The clearance reported, and the links held off each other, the ground and the obstacles
    /// by rapier's contact solver (which the model does not include).
    Simulate,
}

/// A static obstacle: a collision primitive at a pose in the world (the base's frame, z up).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Obstacle {
    /// Its name in the contact reports (unique, not a link's, not `ground`).
    pub name: String,
    /// Position of the shape's centre, m.
    pub xyz: [f64; 3],
    /// Orientation as URDF's roll, pitch, yaw, rad.
    #[serde(default)]
    pub rpy: [f64; 3],
    /// The shape, as URDF's `<geometry>`: box, cylinder, capsule or sphere.
    pub geometry: description::Primitive,
}

impl Default for Arm5dofConfig {
    fn default() -> Self {
        Self {
            urdf: None,
            gravity: 9.81,
            damping_scale: 1.0,
            armature: [0.3, 0.3, 0.2, 0.05, 0.05],
            initial_position: [-1.0, -2.0, 2.0, 1.0, 0.0],
            initial_velocity: [0.5, 1.0, -1.0, -0.5, 0.0],
            reference_amplitude: 2.0,
            reference_frequency: 0.5,
            reference_phases: [
                PI / 5.0,
                2.0 * PI / 5.0,
                3.0 * PI / 5.0,
                4.0 * PI / 5.0,
                6.0 * PI / 5.0,
            ],
            disturbance_amplitude: 6.5,
            disturbance_scale: 0.5,
            disturbance_frequency: 4.0,
            disturbance_gains: [1.0, 0.9, 1.0, 0.9, 1.0],
            disturbance_phases: [
                PI / 5.0,
                2.0 * PI / 5.0,
                3.0 * PI / 5.0,
                2.0 * PI / 5.0,
                2.0 * PI / 5.0,
            ],
            disturbance_start: 10.0,
            disturbance_end: 20.0,
            process_noise_variance: 0.05,
            actuator_noise_std: 0.05,
            sensor_noise_variance: 0.01,
            dt: 0.01,
            substeps: 4,
            horizon: 30.0,
            action_bounds: ActionBounds::Clip,
            divergence_velocity: 100.0,
            error_cost: ErrorCost::Squared,
            action_cost: 0.01,
            contacts: ContactMode::Off,
            obstacles: Vec::new(),
        }
    }
}

impl Arm5dofConfig {
    /// Checks every field, naming the first bad one.
    pub fn validate(&self) -> Result<()> {
        let bad = |field: &str, why: &str| Err(Error::Config(format!("{field}: {why}")));
        let vectors = [
            &self.initial_position,
            &self.initial_velocity,
            &self.reference_phases,
            &self.disturbance_gains,
            &self.disturbance_phases,
            &self.armature,
        ];
        if !vectors.iter().all(|v| v.iter().all(|x| x.is_finite())) {
            return bad(
                "initial_position/initial_velocity/phases/gains/armature",
                "must be finite",
            );
        }
        if self.armature.iter().any(|a| *a < 0.0) {
            return bad("armature", "must be >= 0");
        }
        let scalars = [
            ("gravity", self.gravity),
            ("reference_amplitude", self.reference_amplitude),
            ("reference_frequency", self.reference_frequency),
            ("disturbance_amplitude", self.disturbance_amplitude),
            ("disturbance_scale", self.disturbance_scale),
            ("disturbance_frequency", self.disturbance_frequency),
            ("disturbance_start", self.disturbance_start),
            ("disturbance_end", self.disturbance_end),
        ];
        if let Some((name, _)) = scalars.iter().find(|(_, v)| !v.is_finite()) {
            return bad(name, "must be finite");
        }
        for (name, v) in [
            ("process_noise_variance", self.process_noise_variance),
            ("actuator_noise_std", self.actuator_noise_std),
            ("sensor_noise_variance", self.sensor_noise_variance),
            ("action_cost", self.action_cost),
            ("damping_scale", self.damping_scale),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return bad(name, "must be >= 0");
            }
        }
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return bad("dt", "must be a positive number of seconds");
        }
        if self.substeps == 0 {
            return bad("substeps", "must be at least 1");
        }
        if !(self.horizon.is_finite() && self.horizon >= self.dt) {
            return bad("horizon", "must be at least one control period");
        }
        if !(self.divergence_velocity > 0.0 && self.divergence_velocity <= 1e6) {
            return bad("divergence_velocity", "must be in (0, 1e6]");
        }
        // Bounded so that squared errors, and so rewards, stay finite (the velocity bound does
        // that for the state; these do it for the reference and the start).
        for (name, v) in [
            ("reference_amplitude", self.reference_amplitude),
            ("reference_frequency", self.reference_frequency),
        ] {
            if v.abs() > 1e3 {
                return bad(name, "must be in [-1e3, 1e3]");
            }
        }
        if self.initial_position.iter().any(|q| q.abs() > 1e3) {
            return bad("initial_position", "must be in [-1e3, 1e3] rad");
        }
        if self
            .initial_velocity
            .iter()
            .any(|v| v.abs() >= self.divergence_velocity)
        {
            return bad("initial_velocity", "lies beyond divergence_velocity");
        }
        if self.action_cost > 1e6 {
            return bad("action_cost", "must be in [0, 1e6]");
        }
        if !self.obstacles.is_empty() && self.contacts == ContactMode::Off {
            return bad(
                "obstacles",
                "need contacts = \"report\" or \"simulate\" (with \"off\" nothing reads them)",
            );
        }
        // Rapier's collision groups are 32 bits: the arm's 6 bodies, the ground, and these.
        if self.obstacles.len() > 31 - (DOF + 1) {
            return bad("obstacles", "at most 25 (one collision group each)");
        }
        for (k, obstacle) in self.obstacles.iter().enumerate() {
            let field = format!("obstacles[{k}] ('{}')", obstacle.name);
            if obstacle.name.is_empty() || obstacle.name == clearance::GROUND {
                return bad(&field, "needs a name other than \"\" and \"ground\"");
            }
            if self.obstacles[..k].iter().any(|o| o.name == obstacle.name) {
                return bad(&field, "has the name of an earlier obstacle");
            }
            if !obstacle
                .xyz
                .iter()
                .chain(&obstacle.rpy)
                .all(|v| v.abs() <= 1e3)
            {
                return bad(&field, "needs a finite pose within 1e3 m and rad");
            }
            if matches!(obstacle.geometry, description::Primitive::Mesh { .. }) {
                return bad(
                    &field,
                    "a mesh is read only from a URDF file, never from a config, which a client \
                     can send (box, cylinder, capsule, sphere are)",
                );
            }
            if !obstacle.geometry.has_positive_dimensions() {
                return bad(&field, "needs positive, finite dimensions");
            }
            let largest = match &obstacle.geometry {
                description::Primitive::Box { size } => size.iter().copied().fold(0.0, f64::max),
                description::Primitive::Cylinder { radius, length }
                | description::Primitive::Capsule { radius, length } => radius.max(*length),
                description::Primitive::Sphere { radius } => *radius,
                description::Primitive::Mesh { .. } => 0.0,
            };
            if largest > 1e3 {
                return bad(&field, "dimensions must be at most 1e3 m");
            }
        }
        Ok(())
    }

    /// Control steps per episode.
    pub fn max_steps(&self) -> usize {
        (self.horizon / self.dt).round() as usize
    }

    /// Reads and checks the arm description this config names.
    pub fn description(&self) -> Result<ArmDescription> {
        let mut arm = match &self.urdf {
            Some(path) => ArmDescription::from_urdf_file(path)?,
            None => ArmDescription::from_urdf_str(ARM5DOF_URDF)?,
        };
        for (joint, armature) in arm.joints.iter_mut().zip(self.armature) {
            joint.damping *= self.damping_scale;
            joint.armature = armature;
        }
        if arm.dof() != DOF {
            return Err(Error::Urdf(format!(
                "arm5dof needs 5 joints, the URDF has {}",
                arm.dof()
            )));
        }
        for (joint, q0) in arm.joints.iter().zip(self.initial_position) {
            if q0 <= joint.lower || q0 >= joint.upper {
                return Err(Error::Config(format!(
                    "initial_position of '{}' lies outside its limits",
                    joint.name
                )));
            }
        }
        Ok(arm)
    }

    /// The reference q_d(t), q_d'(t), q_d''(t).
    pub fn reference(&self, t: f64) -> [[f64; DOF]; 3] {
        let (a, f) = (self.reference_amplitude, self.reference_frequency);
        let phase = |i: usize| f * t + self.reference_phases[i];
        [
            std::array::from_fn(|i| a * phase(i).sin()),
            std::array::from_fn(|i| a * f * phase(i).cos()),
            std::array::from_fn(|i| -a * f * f * phase(i).sin()),
        ]
    }

    /// Whether the disturbance window contains t.
    pub fn disturbance_active(&self, t: f64) -> bool {
        self.disturbance_start <= t && t < self.disturbance_end
    }

    /// The paper's Dist(t): scale · A · [g_i w(t) sin(f t + phi_i)], w the window.
    pub fn disturbance(&self, t: f64) -> [f64; DOF] {
        if !self.disturbance_active(t) {
            return [0.0; DOF];
        }
        let amplitude = self.disturbance_scale * self.disturbance_amplitude;
        std::array::from_fn(|i| {
            amplitude
                * self.disturbance_gains[i]
                * (self.disturbance_frequency * t + self.disturbance_phases[i]).sin()
        })
    }
}

/// The analytic model of the arm's error state e = [q_d - q, q_d' - q'] (DESIGN §3):
/// `de = [e_v, q_d'' - q''(u)] dt + sigma dW` with q'' the rigid-body forward dynamics and the
/// control-period noise torques as a diffusion of intensity (var_w + (sigma_a u_i)^2) dt per joint.
/// The disturbance is external: it is not part of the nominal model.
#[derive(Clone, Debug)]
pub struct ArmModel {
    config: Arm5dofConfig,
    rigid_body: RigidBodyModel,
}

impl ArmModel {
    /// The model of a plant with this config.
    pub fn new(config: &Arm5dofConfig) -> Result<Self> {
        config.validate()?;
        Ok(Self {
            rigid_body: RigidBodyModel::new(&config.description()?, config.gravity),
            config: config.clone(),
        })
    }

    /// The rigid-body model (M, C q', G).
    pub fn rigid_body(&self) -> &RigidBodyModel {
        &self.rigid_body
    }

    /// The joint state (q, q') of an error state at time t.
    pub fn joint_state(&self, t: f64, e: &[f64]) -> ([f64; DOF], [f64; DOF]) {
        let [qd, vd, _] = self.config.reference(t);
        (
            std::array::from_fn(|i| qd[i] - e[i]),
            std::array::from_fn(|i| vd[i] - e[DOF + i]),
        )
    }
}

impl Dynamics for ArmModel {
    fn state_dim(&self) -> usize {
        2 * DOF
    }
    fn unmodelled(&self) -> Vec<String> {
        match self.config.contacts {
            ContactMode::Simulate => vec![
                "contacts: the simulation (plant.contacts = \"simulate\") resolves contacts \
                 between the links, the ground and the obstacles; the model has no contact \
                 forces"
                    .into(),
            ],
            ContactMode::Off | ContactMode::Report => Vec::new(),
        }
    }
    fn action_dim(&self) -> usize {
        DOF
    }
    fn noise_dim(&self) -> usize {
        DOF
    }

    fn drift(&self, t: f64, e: &[f64], u: &[f64]) -> Result<DVector<f64>> {
        self.check_point(e, u)?;
        let (q, v) = self.joint_state(t, e);
        let acceleration = self.rigid_body.forward_dynamics(&q, &v, u)?;
        let [_, _, ad] = self.config.reference(t);
        Ok(DVector::from_fn(2 * DOF, |k, _| {
            if k < DOF {
                e[DOF + k]
            } else {
                ad[k - DOF] - acceleration[k - DOF]
            }
        }))
    }

    fn diffusion(&self, t: f64, e: &[f64], u: &[f64]) -> Result<DMatrix<f64>> {
        let b = self.input_matrix(t, e, u)?;
        let c = &self.config;
        let scale = DVector::from_fn(DOF, |i, _| {
            ((c.process_noise_variance + (c.actuator_noise_std * u[i]).powi(2)) * c.dt).sqrt()
        });
        Ok(b * DMatrix::from_diagonal(&scale))
    }

    fn jacobians(&self, t: f64, e: &[f64], u: &[f64]) -> Result<(DMatrix<f64>, DMatrix<f64>)> {
        // df/de by central differences (step 1e-6: truncation ~1e-12, rounding ~1e-10 relative).
        let n = 2 * DOF;
        let step = 1e-6;
        let mut a = DMatrix::zeros(n, n);
        let mut point = e.to_vec();
        for j in 0..n {
            point[j] = e[j] + step;
            let plus = self.drift(t, &point, u)?;
            point[j] = e[j] - step;
            let minus = self.drift(t, &point, u)?;
            point[j] = e[j];
            a.set_column(j, &((plus - minus) / (2.0 * step)));
        }
        Ok((a, self.input_matrix(t, e, u)?))
    }

    fn input_matrix(&self, t: f64, e: &[f64], u: &[f64]) -> Result<DMatrix<f64>> {
        self.check_point(e, u)?;
        // de_v/du = -M(q)^-1.
        let (q, _) = self.joint_state(t, e);
        let m_inv = self
            .rigid_body
            .mass_matrix(&q)?
            .try_inverse()
            .ok_or_else(|| Error::Numerical("M(q) is singular".into()))?;
        let mut b = DMatrix::zeros(2 * DOF, DOF);
        b.view_mut((DOF, 0), (DOF, DOF)).copy_from(&(-m_inv));
        Ok(b)
    }

    fn as_any(&self) -> &dyn std::any::Any {
        self
    }

    fn error_state(&self, t: f64, state: &[f64]) -> Option<Vec<f64>> {
        // state = [q, q']: e = [q_d - q, q_d' - q'].
        if state.len() != 2 * DOF {
            return None;
        }
        let [qd, vd, _] = self.config.reference(t);
        Some(
            qd.iter()
                .chain(&vd)
                .zip(state)
                .map(|(r, x)| r - x)
                .collect(),
        )
    }

    fn observed_error(&self, observation: &[f64]) -> Option<Vec<f64>> {
        // [q_d - q + v, q_d' - q' + v, q_d, q_d']: the error state leads.
        observation.get(..2 * DOF).map(<[f64]>::to_vec)
    }
}

/// The noise streams of an episode.
struct Streams {
    process: GaussianStream,
    actuator: GaussianStream,
    sensor: GaussianStream,
}

impl Streams {
    fn new(seed: u64) -> Self {
        Self {
            process: GaussianStream::new(seed, StreamId::Process),
            actuator: GaussianStream::new(seed, StreamId::Actuator),
            sensor: GaussianStream::new(seed, StreamId::Sensor),
        }
    }
}

/// The `arm5dof` plant.
pub struct Arm5dof {
    config: Arm5dofConfig,
    arm: ArmDescription,
    spec: PlantSpec,
    model: Arc<ArmModel>,
    sim: RapierArm,
    q: [f64; DOF],
    v: [f64; DOF],
    episode: Episode,
    streams: Streams,
    observation: Vec<f64>,
    last_action: Option<[f64; DOF]>,
    action_clipped: bool,
    diverged: bool,
    /// The collision geometry, with `contacts` other than `off`.
    geometry: Option<ArmGeometry>,
    /// The closest pair now, and the episode's steps that ended in contact.
    contact: Option<(Clearance, usize)>,
}

impl Arm5dof {
    /// A plant with this config (validated; the URDF read and checked).
    pub fn new(config: Arm5dofConfig) -> Result<Self> {
        let model = Arc::new(ArmModel::new(&config)?);
        let arm = config.description()?;
        let efforts: Vec<f64> = arm.joints.iter().map(|j| j.effort).collect();
        let unbounded = BoxSpace::uniform(4 * DOF, f64::NEG_INFINITY, f64::INFINITY);
        let std = |var: f64| var.sqrt();
        let spec = PlantSpec {
            id: ID.into(),
            description: DESCRIPTION.into(),
            observation_space: unbounded,
            action_space: BoxSpace {
                shape: vec![DOF],
                low: efforts.iter().map(|e| -e).collect(),
                high: efforts.clone(),
                dtype: "float64".into(),
            },
            state_dim: 2 * DOF,
            dt: config.dt,
            substeps: config.substeps,
            horizon: config.horizon,
            max_steps: config.max_steps(),
            action_bounds: config.action_bounds,
            noise: vec![
                NoiseSource {
                    name: "process".into(),
                    description: "torque w ~ N(0, scale^2) per joint, drawn per control period"
                        .into(),
                    scale: std(config.process_noise_variance),
                },
                NoiseSource {
                    name: "actuator".into(),
                    description:
                        "applied torque u (1 + scale xi), xi ~ N(0, 1) per joint and control period"
                            .into(),
                    scale: config.actuator_noise_std,
                },
                NoiseSource {
                    name: "sensor".into(),
                    description: "N(0, scale^2) on each observed error component".into(),
                    scale: std(config.sensor_noise_variance),
                },
            ],
        };
        let geometry = match config.contacts {
            ContactMode::Off => None,
            ContactMode::Report | ContactMode::Simulate => {
                Some(ArmGeometry::new(&arm, &config.obstacles)?)
            }
        };
        let sim = RapierArm::new(
            &arm,
            config.gravity,
            config.dt / config.substeps as f64,
            &config.initial_position,
            &config.initial_velocity,
            geometry
                .as_ref()
                .filter(|_| config.contacts == ContactMode::Simulate),
        );
        Ok(Self {
            q: config.initial_position,
            v: config.initial_velocity,
            sim,
            arm,
            spec,
            model,
            episode: Episode::default(),
            streams: Streams::new(0),
            observation: vec![0.0; 4 * DOF],
            last_action: None,
            action_clipped: false,
            diverged: false,
            geometry,
            contact: None,
            config,
        })
    }

    /// The geometry rapier resolves contacts of (with `contacts = "simulate"`).
    fn simulated_geometry(&self) -> Option<&ArmGeometry> {
        self.geometry
            .as_ref()
            .filter(|_| self.config.contacts == ContactMode::Simulate)
    }

    /// The closest pair at the current joint positions (with `contacts` other than `off`).
    fn closest_pair(&self) -> Option<Clearance> {
        let poses = self.model.rigid_body().link_poses(&self.q);
        self.geometry.as_ref()?.clearance(&poses)
    }

    /// The plant's config.
    pub fn config(&self) -> &Arm5dofConfig {
        &self.config
    }

    fn time(&self) -> f64 {
        self.episode.step as f64 * self.config.dt
    }

    fn tracking_error(&self) -> Vec<f64> {
        let [qd, ..] = self.config.reference(self.time());
        (0..DOF).map(|i| qd[i] - self.q[i]).collect()
    }

    /// Draws the sensor noise and forms the observation [e + v, q_d, q_d'].
    fn observe(&mut self) -> Vec<f64> {
        let [qd, vd, _] = self.config.reference(self.time());
        let sensor = self.config.sensor_noise_variance.sqrt();
        let mut obs = Vec::with_capacity(4 * DOF);
        for i in 0..2 * DOF {
            let e = if i < DOF {
                qd[i] - self.q[i]
            } else {
                vd[i - DOF] - self.v[i - DOF]
            };
            let noise = if sensor > 0.0 {
                sensor * self.streams.sensor.standard_normal()
            } else {
                0.0
            };
            obs.push(e + noise);
        }
        obs.extend_from_slice(&qd);
        obs.extend_from_slice(&vd);
        self.observation = obs.clone();
        obs
    }

    fn current_info(&self) -> StepInfo {
        let t = self.time();
        StepInfo {
            time: t,
            step: self.episode.step,
            state: self.q.iter().chain(&self.v).copied().collect(),
            reference: self.config.reference(t)[0].to_vec(),
            error: self.tracking_error(),
            applied_action: self.last_action.map(|u| u.to_vec()),
            action_clipped: self.action_clipped,
            disturbance_active: self.config.disturbance_active(t),
            diverged: self.diverged,
            episode_seed: self.episode.seed,
            contacts: self
                .contact
                .as_ref()
                .map(|(closest, steps_in_contact)| ContactReport {
                    clearance: closest.distance,
                    between: closest.between.clone(),
                    steps_in_contact: *steps_in_contact,
                }),
        }
    }
}

impl Plant for Arm5dof {
    fn spec(&self) -> &PlantSpec {
        &self.spec
    }

    fn reset(&mut self, seed: Option<u64>, options: &ResetOptions) -> Result<Reset> {
        let (q0, v0) = match &options.initial_state {
            Some(x0) => {
                check_vector("initial_state", x0, 2 * DOF)?;
                for (i, joint) in self.arm.joints.iter().enumerate() {
                    if x0[i] <= joint.lower || x0[i] >= joint.upper {
                        return Err(Error::InitialState(format!(
                            "q of '{}' lies outside its limits",
                            joint.name
                        )));
                    }
                }
                if x0[DOF..]
                    .iter()
                    .any(|v| v.abs() > self.config.divergence_velocity)
                {
                    return Err(Error::InitialState(
                        "a velocity exceeds divergence_velocity".into(),
                    ));
                }
                (
                    std::array::from_fn(|i| x0[i]),
                    std::array::from_fn(|i| x0[DOF + i]),
                )
            }
            None => (self.config.initial_position, self.config.initial_velocity),
        };
        if let Some(seed) = self.episode.begin(seed) {
            self.streams = Streams::new(seed);
        }
        // A fresh world per episode: nothing of the previous one (solver state) carries over.
        self.sim = RapierArm::new(
            &self.arm,
            self.config.gravity,
            self.config.dt / self.config.substeps as f64,
            &q0,
            &v0,
            self.simulated_geometry(),
        );
        (self.q, self.v) = (q0, v0);
        self.last_action = None;
        self.action_clipped = false;
        self.diverged = false;
        self.contact = self.closest_pair().map(|c| (c, 0));
        let observation = self.observe();
        Ok(Reset {
            observation,
            info: self.current_info(),
        })
    }

    fn step(&mut self, action: &[f64]) -> Result<Step> {
        self.episode.check_running()?;
        let (applied, clipped) = apply_action_bounds(&self.spec, action)?;
        let c = &self.config;
        let process = c.process_noise_variance.sqrt();
        // One draw per joint and period from each stream, whatever the scales, so that setting one
        // scale to 0 leaves the other noises' draws as they were.
        let torque: [f64; DOF] = std::array::from_fn(|i| {
            let xi = self.streams.actuator.standard_normal();
            let w = self.streams.process.standard_normal();
            applied[i] * (1.0 + c.actuator_noise_std * xi) + process * w
        });
        let h = c.dt / c.substeps as f64;
        let start = self.time();
        for s in 0..c.substeps {
            let disturbance = c.disturbance(start + s as f64 * h);
            let total: [f64; DOF] = std::array::from_fn(|i| torque[i] + disturbance[i]);
            self.sim.step(&total);
        }
        let (q, v) = (self.sim.positions(), self.sim.velocities());
        let finite =
            q.iter().all(|x| x.is_finite()) && v.iter().all(|x| x.abs() <= c.divergence_velocity);
        if finite {
            self.q = std::array::from_fn(|i| q[i]);
            self.v = std::array::from_fn(|i| v[i]);
        }
        let (terminated, truncated) = self.episode.end_step(!finite, self.spec.max_steps);
        self.last_action = Some(std::array::from_fn(|i| applied[i]));
        self.action_clipped = clipped;
        self.diverged = !finite;
        if let Some(closest) = self.closest_pair() {
            let touching = usize::from(closest.distance <= 0.0);
            let before = self.contact.as_ref().map_or(0, |c| c.1);
            self.contact = Some((closest, before + touching));
        }

        let observation = self.observe();
        let error = self.tracking_error();
        let high = &self.spec.action_space.high;
        let reward = tracking_reward(
            &error,
            self.config.error_cost,
            &applied,
            high,
            self.config.action_cost,
            self.config.dt,
        );
        Ok(Step {
            observation,
            reward,
            terminated,
            truncated,
            info: self.current_info(),
        })
    }

    fn info(&self) -> Result<StepInfo> {
        self.episode.check_started()?;
        Ok(self.current_info())
    }

    fn dynamics(&self) -> Arc<dyn Dynamics> {
        self.model.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn disturbance_is_the_papers_inside_the_window_only() {
        let c = Arm5dofConfig::default();
        for t in [0.0, 5.0, 9.999, 20.0, 25.0, 29.99] {
            assert_eq!(c.disturbance(t), [0.0; DOF], "t = {t}");
        }
        for t in [10.0, 12.345, 19.999] {
            let d = c.disturbance(t);
            // 0.5 * 6.5 * [w sin(4t + pi/5), 0.9 w sin(4t + 2pi/5), w sin(4t + 3pi/5), 0.9 w sin(4t + 2pi/5), w sin(4t + 2pi/5)]
            let paper = [
                3.25 * (4.0 * t + PI / 5.0).sin(),
                3.25 * 0.9 * (4.0 * t + 2.0 * PI / 5.0).sin(),
                3.25 * (4.0 * t + 3.0 * PI / 5.0).sin(),
                3.25 * 0.9 * (4.0 * t + 2.0 * PI / 5.0).sin(),
                3.25 * (4.0 * t + 2.0 * PI / 5.0).sin(),
            ];
            for i in 0..DOF {
                assert!((d[i] - paper[i]).abs() < 1e-12, "t = {t}, joint {i}");
            }
        }
    }

    #[test]
    fn reference_derivatives_are_consistent() {
        let c = Arm5dofConfig::default();
        let t = 3.7;
        let [_, v, a] = c.reference(t);
        let [p_plus, v_plus, _] = c.reference(t + 1e-6);
        let [p_minus, v_minus, _] = c.reference(t - 1e-6);
        for i in 0..DOF {
            assert!(((p_plus[i] - p_minus[i]) / 2e-6 - v[i]).abs() < 1e-8);
            assert!(((v_plus[i] - v_minus[i]) / 2e-6 - a[i]).abs() < 1e-8);
        }
    }
}
