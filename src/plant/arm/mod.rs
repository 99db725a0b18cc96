//! The arm plants: any serial manipulator from its URDF (`arm`), and the paper's 5-DOF
//! manipulator (§"5-DOF Robot Manipulator", `arm5dof`, on `urdf/arm5dof.urdf`) as one instance
//! of it, simulated by rapier3d-f64 as a torque-controlled multibody of N joints:
//!
//! ```text
//! M(q) q'' + C(q, q') q' + G(q) + D q' = u (1 + sigma_a xi) + w + Dist(t)
//! ```
//! with actuator noise xi ~ N(0, I) and process noise w ~ N(0, diag(var_w)) drawn once per
//! control period and held over it, Dist(t) the paper's windowed disturbance (active for
//! 10 <= t < 20 s), and sensor noise v ~ N(0, var_v I) on the observed error. The reference is
//! q_d(t) = c + A ⊙ sin(f t + phi) (the paper's arm: c = 0); the error state is
//! e = [q_d - q, q_d' - q'] (2N), the tracked error (for rewards and metrics) is q_d - q, and the
//! observation is `[e + v (2N), q_d (N), q_d' (N)]`. The keys that depend on the robot (the
//! reference, the start, the disturbance's gains and phases, the process noise) are derived
//! from its URDF where a config leaves them out (`configs/arm.toml` says how).

pub mod clearance;
pub mod description;
pub mod parameter_error;
pub mod rigid_body;
pub mod robots;
pub mod sim;
pub mod waypoints;

use std::f64::consts::PI;
use std::path::PathBuf;
use std::sync::Arc;

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result, check_vector};
use crate::model::Dynamics;
use crate::plant::episode::Episode;
use crate::plant::noise::{GaussianStream, StreamId};
use crate::plant::randomization::{Parameter, ParameterDraws};
use crate::plant::{
    ActionBounds, BoxSpace, ContactReport, ErrorCost, NoiseSource, Plant, PlantSpec, Reset,
    ResetOptions, Step, StepInfo, apply_action_bounds, check_timing, tracking_reward,
};
use clearance::{ArmGeometry, Clearance};
use description::{ARM5DOF_URDF, ArmDescription, Chain, JointKind};
use parameter_error::EpisodeParameters;
use rigid_body::RigidBodyModel;
use sim::RapierArm;

/// Plant id of the paper's arm.
pub const ID: &str = "arm5dof";
/// One line on the paper's arm.
pub const DESCRIPTION: &str = "5-DOF URDF arm in rapier3d (paper §5-DOF), torque control, actuator/process/sensor noise, windowed disturbance";
/// Plant id of any serial manipulator.
pub const GENERIC_ID: &str = "arm";
/// One line on the generic arm.
pub const GENERIC_DESCRIPTION: &str = "any serial manipulator from its URDF (a shipped robot, or plant.urdf) in rapier3d, N joints, torque control, the paper's noises and windowed disturbance sized per joint";

/// The registry entry of the paper's arm.
pub const ENTRY: super::PlantEntry = super::PlantEntry {
    id: ID,
    description: DESCRIPTION,
    default_config: include_str!("../../../configs/arm5dof.toml"),
    training_defaults: Some(include_str!("../../../configs/training/arm5dof.toml")),
    urdf: Some(description::ARM5DOF_URDF),
    path_keys: &["urdf", "srdf"],
    named_files,
    episode_keys: "horizon / dt",
    substep_ns: 8_000.0,
    model_point_ns: 70_000.0,
    cost_scale: |_| 1.0,
    build: |config| Ok(Box::new(Arm::new(ID, typed(ID, config)?)?)),
    model: |config| Ok(Arc::new(ArmModel::new(&typed(ID, config)?)?)),
    effective_config: |config| effective(ID, config),
    config_schema: crate::config::schema::<ArmConfig>,
};

/// The registry entry of any serial manipulator (its defaults those of `configs/arm.toml`).
pub const GENERIC_ENTRY: super::PlantEntry = super::PlantEntry {
    id: GENERIC_ID,
    description: GENERIC_DESCRIPTION,
    default_config: include_str!("../../../configs/arm.toml"),
    training_defaults: Some(include_str!("../../../configs/training/arm.toml")),
    urdf: None,
    path_keys: &["urdf", "srdf"],
    named_files,
    episode_keys: "horizon / dt",
    // For the 7 joints of the largest shipped robot (measured: 10.5 us a substep on the Panda,
    // release), and in proportion beyond.
    substep_ns: 12_000.0,
    model_point_ns: 140_000.0,
    cost_scale: |joints| (joints as f64 / 7.0).max(1.0),
    build: |config| Ok(Box::new(Arm::new(GENERIC_ID, typed(GENERIC_ID, config)?)?)),
    model: |config| Ok(Arc::new(ArmModel::new(&typed(GENERIC_ID, config)?)?)),
    effective_config: |config| effective(GENERIC_ID, config),
    config_schema: crate::config::schema::<ArmConfig>,
};

/// The meshes a file of path key `key` names: a URDF's; an SRDF names none.
fn named_files(key: &str, path: &std::path::Path) -> Result<Vec<(String, PathBuf)>> {
    match key {
        "urdf" => description::mesh_files(path),
        _ => Ok(Vec::new()),
    }
}

/// The typed config of plant `id` (`arm5dof` or `arm`): `config`'s keys over the plant's defaults.
fn typed(id: &str, config: &toml::Table) -> Result<ArmConfig> {
    let defaults = if id == ID {
        ArmConfig::default()
    } else {
        ArmConfig::generic()
    };
    let mut table = crate::config::to_table(&defaults)?;
    if config.contains_key("urdf") {
        // A URDF file in place of the default robot.
        table.remove("robot");
    }
    table.extend(config.clone());
    crate::config::from_table(&table)
}

/// The effective `[plant]` section: every default filled in, the robot's derived values too.
fn effective(id: &str, config: &toml::Table) -> Result<toml::Table> {
    let mut typed = typed(id, config)?;
    typed.validate()?;
    let arm = typed.description()?;
    let resolved = typed.resolve(&arm)?;
    typed.fill(&resolved);
    crate::config::to_table(&typed)
}

/// A value per joint: one number for every joint, or a list of one per joint.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(untagged)]
pub enum PerJoint {
    /// The same value for every joint.
    Same(f64),
    /// One value per joint, from the base outwards.
    Each(Vec<f64>),
}

impl From<f64> for PerJoint {
    fn from(value: f64) -> Self {
        Self::Same(value)
    }
}

impl PerJoint {
    /// The values for `n` joints (a list of another length is refused, naming `field`).
    fn values(&self, field: &str, n: usize) -> Result<Vec<f64>> {
        match self {
            Self::Same(v) => Ok(vec![*v; n]),
            Self::Each(v) if v.len() == n => Ok(v.clone()),
            Self::Each(v) => Err(Error::Config(format!(
                "{field}: {} values for a robot of {n} joints",
                v.len()
            ))),
        }
    }
}

/// Every parameter of the arm plants; `configs/arm5dof.toml` and `configs/arm.toml` document
/// each one. `Default` is the paper's arm; a key missing from a table takes
/// [`ArmConfig::derived`]'s value (each robot-dependent key derived), so the plants' entries lay
/// a table over their own defaults.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default = "ArmConfig::derived")]
pub struct ArmConfig {
    /// A shipped robot by name (`GET /v1/robots`, `urdf/README.md`); `None` (and no `urdf`):
    /// the paper's arm.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub robot: Option<String>,
    /// URDF file of the arm (in place of `robot`).
    #[schema(value_type = Option<String>)]
    pub urdf: Option<PathBuf>,
    /// SRDF file whose `disable_collisions` pairs contacts leave out (in place of a shipped
    /// robot's own); `None`: the robot's, or none for a URDF file.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(value_type = Option<String>)]
    pub srdf: Option<PathBuf>,
    /// The chain's root link (fixed to the world); `None`: the URDF tree's root.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub root_link: Option<String>,
    /// The chain's tip link; `None`: where the chain from the root branches or ends.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tip_link: Option<String>,
    /// Gravity along -Z, m/s^2.
    pub gravity: f64,
    /// Factor on every joint's URDF viscous damping (0 switches it off).
    pub damping_scale: f64,
    /// Reflected rotor inertia of each joint's geared actuator, kg m^2.
    pub armature: PerJoint,
    /// q(0), rad (m for a prismatic joint); `None`: the reference's centre.
    pub initial_position: Option<Vec<f64>>,
    /// q'(0), rad/s.
    pub initial_velocity: PerJoint,
    /// c of the reference q_d = c + A sin(f t + phi); `None`: a shipped robot's home pose, else
    /// each joint's mid-range (0 for a continuous joint).
    pub reference_center: Option<Vec<f64>>,
    /// A of the reference; `None`: a quarter of each joint's half-range, at most 0.5 rad
    /// (0.5 rad for a continuous joint).
    pub reference_amplitude: Option<PerJoint>,
    /// f of the reference, rad/s.
    pub reference_frequency: f64,
    /// A reference through waypoints in place of the sinusoid: rows `[t, q_1, .., q_N]`, t in s
    /// strictly increasing; per joint the cubic spline through them that starts and ends at rest,
    /// held at the first row before it and at the last after it (`waypoints.rs`). Empty: the
    /// sinusoid.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub reference_waypoints: Vec<Vec<f64>>,
    /// phi of the reference per joint, rad; `None`: 2 pi i / N for joint i.
    pub reference_phases: Option<Vec<f64>>,
    /// A of Dist(t), N m.
    pub disturbance_amplitude: f64,
    /// The factor in front of Dist(t).
    pub disturbance_scale: f64,
    /// f of Dist(t), rad/s.
    pub disturbance_frequency: f64,
    /// The per-joint factors of Dist(t) (the paper's 1 and 0.9); `None`: each joint's effort
    /// over the largest effort.
    pub disturbance_gains: Option<Vec<f64>>,
    /// The per-joint phases of Dist(t), rad, as printed in the paper; `None`: 2 pi i / N.
    pub disturbance_phases: Option<Vec<f64>>,
    /// Dist(t) is active for disturbance_start <= t < disturbance_end, s.
    pub disturbance_start: f64,
    /// End of the disturbance window, s.
    pub disturbance_end: f64,
    /// Variance of the process-noise torque w per joint, drawn once per control period, N^2 m^2;
    /// `None`: 0.05 (the paper's) times the square of each joint's effort over the largest.
    pub process_noise_variance: Option<PerJoint>,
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
    /// Parameter error: a payload of this mass at the tip, kg, in [0, 100] (one value, or
    /// `[low, high]` drawn at every reset, as every parameter-error key).
    pub payload_mass: Parameter,
    /// The payload's centre in the tip link's frame, m.
    #[schema(min_items = 3, max_items = 3)]
    pub payload_offset: [f64; 3],
    /// The payload's radius as a solid sphere (its inertia 2/5 m r^2), m, in [0, 1].
    pub payload_radius: f64,
    /// Parameter error: the factor on each link's mass (one draw per link).
    pub link_mass_scale: Parameter,
    /// Parameter error: the factor on each link's centre of mass (one draw per link).
    pub link_com_scale: Parameter,
    /// Parameter error: the factor on each link's inertia about its centre of mass (one draw
    /// per link).
    pub link_inertia_scale: Parameter,
    /// Parameter error: viscous friction added to each joint's, N m s/rad, in [0, 1e3] (one
    /// draw per joint; the model has the URDF's).
    pub joint_viscous_friction: Parameter,
    /// Parameter error: Coulomb friction added to each joint's, N m, in [0, 1e3] (one draw per
    /// joint).
    pub joint_coulomb_friction: Parameter,
    /// Parameter error: the factor on each joint's commanded torque (one draw per joint).
    pub actuator_gain: Parameter,
    /// Parameter error: a torque added to each joint's command, as a share of its effort, in
    /// [-1, 1] (one draw per joint).
    pub actuator_bias: Parameter,
    /// Parameter error: control periods between a command and the torque it applies, a whole
    /// number in [0, 50] (zero torque before the first command arrives).
    pub torque_delay: Parameter,
    /// Parameter error: the offset on each joint's measured position, rad (m), in [-1, 1]: the
    /// observed position error is q_d - (q + bias) (one draw per joint).
    pub sensor_bias: Parameter,
}

/// What the arm does with its links' collision shapes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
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
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Obstacle {
    /// Its name in the contact reports (unique, not a link's, not `ground`).
    pub name: String,
    /// Position of the shape's centre, m.
    #[schema(min_items = 3, max_items = 3)]
    pub xyz: [f64; 3],
    /// Orientation as URDF's roll, pitch, yaw, rad.
    #[serde(default)]
    #[schema(min_items = 3, max_items = 3)]
    pub rpy: [f64; 3],
    /// The shape, as URDF's `<geometry>`: box, cylinder, capsule or sphere.
    pub geometry: description::Primitive,
}

impl Default for ArmConfig {
    fn default() -> Self {
        Self {
            robot: None,
            urdf: None,
            srdf: None,
            root_link: None,
            tip_link: None,
            gravity: 9.81,
            damping_scale: 1.0,
            armature: PerJoint::Each(vec![0.3, 0.3, 0.2, 0.05, 0.05]),
            initial_position: Some(vec![-1.0, -2.0, 2.0, 1.0, 0.0]),
            initial_velocity: PerJoint::Each(vec![0.5, 1.0, -1.0, -0.5, 0.0]),
            reference_center: None,
            reference_amplitude: Some(PerJoint::Same(2.0)),
            reference_frequency: 0.5,
            reference_waypoints: Vec::new(),
            reference_phases: Some(vec![
                PI / 5.0,
                2.0 * PI / 5.0,
                3.0 * PI / 5.0,
                4.0 * PI / 5.0,
                6.0 * PI / 5.0,
            ]),
            disturbance_amplitude: 6.5,
            disturbance_scale: 0.5,
            disturbance_frequency: 4.0,
            disturbance_gains: Some(vec![1.0, 0.9, 1.0, 0.9, 1.0]),
            disturbance_phases: Some(vec![
                PI / 5.0,
                2.0 * PI / 5.0,
                3.0 * PI / 5.0,
                2.0 * PI / 5.0,
                2.0 * PI / 5.0,
            ]),
            disturbance_start: 10.0,
            disturbance_end: 20.0,
            process_noise_variance: Some(PerJoint::Same(0.05)),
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
            payload_mass: Parameter::ZERO,
            payload_offset: [0.0; 3],
            payload_radius: 0.05,
            link_mass_scale: Parameter::default(),
            link_com_scale: Parameter::default(),
            link_inertia_scale: Parameter::default(),
            joint_viscous_friction: Parameter::ZERO,
            joint_coulomb_friction: Parameter::ZERO,
            actuator_gain: Parameter::default(),
            actuator_bias: Parameter::ZERO,
            torque_delay: Parameter::ZERO,
            sensor_bias: Parameter::ZERO,
        }
    }
}

/// The per-joint values of a config for one robot, every derived default filled in.
#[derive(Clone, Debug, PartialEq)]
pub struct Resolved {
    /// Reflected rotor inertia per joint.
    pub armature: Vec<f64>,
    /// q(0).
    pub initial_position: Vec<f64>,
    /// q'(0).
    pub initial_velocity: Vec<f64>,
    /// c of the reference.
    pub reference_center: Vec<f64>,
    /// A of the reference per joint.
    pub reference_amplitude: Vec<f64>,
    /// f of the reference, rad/s.
    pub reference_frequency: f64,
    /// phi of the reference.
    pub reference_phases: Vec<f64>,
    /// The waypoints' splines, in place of the sinusoid.
    pub reference_waypoints: Option<waypoints::Waypoints>,
    /// scale · A of Dist(t).
    pub disturbance_amplitude: f64,
    /// f of Dist(t), rad/s.
    pub disturbance_frequency: f64,
    /// The per-joint factors of Dist(t).
    pub disturbance_gains: Vec<f64>,
    /// The per-joint phases of Dist(t).
    pub disturbance_phases: Vec<f64>,
    /// Dist(t)'s window [start, end), s.
    pub disturbance_window: (f64, f64),
    /// Process-noise variance per joint.
    pub process_noise_variance: Vec<f64>,
}

impl ArmConfig {
    /// The paper's arm with every robot-dependent key derived (no armature, at rest at start).
    pub fn derived() -> Self {
        Self {
            armature: PerJoint::Same(0.0),
            initial_position: None,
            initial_velocity: PerJoint::Same(0.0),
            reference_amplitude: None,
            reference_phases: None,
            disturbance_gains: None,
            disturbance_phases: None,
            process_noise_variance: None,
            ..Self::default()
        }
    }

    /// The defaults of the generic `arm` plant (`configs/arm.toml`): a shipped UR5, every
    /// robot-dependent key derived.
    pub fn generic() -> Self {
        Self {
            robot: Some("ur5".into()),
            armature: PerJoint::Same(0.1),
            ..Self::derived()
        }
    }

    /// Checks every field that does not depend on the robot, naming the first bad one.
    pub fn validate(&self) -> Result<()> {
        let bad = |field: &str, why: &str| Err(Error::Config(format!("{field}: {why}")));
        if self.robot.is_some() && self.urdf.is_some() {
            return bad(
                "robot",
                "names a shipped robot; leave it out with urdf, or urdf out",
            );
        }
        let scalars = [
            ("gravity", self.gravity),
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
            ("actuator_noise_std", self.actuator_noise_std),
            ("sensor_noise_variance", self.sensor_noise_variance),
            ("action_cost", self.action_cost),
            ("damping_scale", self.damping_scale),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return bad(name, "must be >= 0");
            }
        }
        check_timing(self.dt, self.substeps, self.horizon)?;
        if !(self.divergence_velocity > 0.0 && self.divergence_velocity <= 1e6) {
            return bad("divergence_velocity", "must be in (0, 1e6]");
        }
        // Bounded so that squared errors, and so rewards, stay finite (the velocity bound does
        // that for the state; these do it for the reference and the start).
        if self.reference_frequency.abs() > 1e3 {
            return bad("reference_frequency", "must be in [-1e3, 1e3]");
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
        parameter_error::validate(self)
    }

    /// Control steps per episode.
    pub fn max_steps(&self) -> usize {
        (self.horizon / self.dt).round() as usize
    }

    /// Reads and checks the arm description this config names, its damping scaled and its
    /// armature set.
    pub fn description(&self) -> Result<ArmDescription> {
        let chain = Chain {
            root: self.root_link.clone(),
            tip: self.tip_link.clone(),
        };
        let mut arm = match (&self.urdf, &self.robot) {
            (Some(path), _) => ArmDescription::from_urdf_file(path, &chain)?,
            (None, Some(name)) => robots::find(name)?.description(&chain)?,
            (None, None) => ArmDescription::from_urdf_str(ARM5DOF_URDF, &chain)?,
        };
        if let Some(path) = &self.srdf {
            let text = std::fs::read_to_string(path)
                .map_err(|e| Error::Config(format!("srdf: cannot read {}: {e}", path.display())))?;
            arm.disable_collisions_from_srdf(&text)
                .map_err(|e| Error::Config(format!("srdf {}: {e}", path.display())))?;
        }
        let armature = self.armature.values("armature", arm.dof())?;
        if armature.iter().any(|a| !(a.is_finite() && *a >= 0.0)) {
            return Err(Error::Config("armature: must be finite and >= 0".into()));
        }
        for (joint, armature) in arm.joints.iter_mut().zip(armature) {
            joint.damping *= self.damping_scale;
            joint.armature = armature;
        }
        // Rapier's collision groups are 32 bits: the arm's bodies, the ground, and the obstacles.
        if self.obstacles.len() > 31 - (arm.dof() + 1) {
            return Err(Error::Config(format!(
                "obstacles: at most {} with {} links (one collision group each)",
                31 - (arm.dof() + 1),
                arm.dof() + 1
            )));
        }
        if self.contacts != ContactMode::Off && arm.dof() + 1 + self.obstacles.len() > 31 {
            return Err(Error::Config(format!(
                "contacts: at most 30 links (rapier's collision groups), not {}",
                arm.dof() + 1
            )));
        }
        Ok(arm)
    }

    /// The per-joint values for `arm`, each left-out key derived from it; lists of the wrong
    /// length, non-finite values and a start outside the limits are refused by name.
    pub fn resolve(&self, arm: &ArmDescription) -> Result<Resolved> {
        let n = arm.dof();
        let bad = |field: &str, why: String| Err(Error::Config(format!("{field}: {why}")));
        let list =
            |field: &str, values: &Option<Vec<f64>>, derived: &dyn Fn() -> Vec<f64>| match values {
                Some(v) => PerJoint::Each(v.clone()).values(field, n),
                None => Ok(derived()),
            };
        let largest_effort = arm.joints.iter().map(|j| j.effort).fold(0.0, f64::max);
        let effort_share = || -> Vec<f64> {
            arm.joints
                .iter()
                .map(|j| j.effort / largest_effort)
                .collect()
        };
        let spread = || (0..n).map(|i| 2.0 * PI * i as f64 / n as f64).collect();
        // A shipped robot's published home pose (on its default chain), else mid-range.
        let home = self
            .robot
            .as_deref()
            .filter(|_| self.root_link.is_none() && self.tip_link.is_none())
            .and_then(|name| robots::find(name).ok()?.home)
            .filter(|home| home.len() == n);
        let center = list("reference_center", &self.reference_center, &|| match home {
            Some(home) => home.to_vec(),
            None => arm
                .joints
                .iter()
                .map(|j| match j.kind {
                    JointKind::Continuous => 0.0,
                    _ => 0.5 * (j.lower + j.upper),
                })
                .collect(),
        })?;
        let amplitude = match &self.reference_amplitude {
            Some(a) => a.values("reference_amplitude", n)?,
            None => arm
                .joints
                .iter()
                .map(|j| match j.kind {
                    JointKind::Continuous => 0.5,
                    JointKind::Revolute => (0.125 * (j.upper - j.lower)).min(0.5),
                    JointKind::Prismatic => 0.125 * (j.upper - j.lower),
                })
                .collect(),
        };
        let through = (!self.reference_waypoints.is_empty())
            .then(|| waypoints::Waypoints::new(&self.reference_waypoints, n))
            .transpose()?;
        if let Some(through) = &through {
            for (k, q) in through.positions().iter().enumerate() {
                if let Some(joint) = arm
                    .joints
                    .iter()
                    .zip(q)
                    .find(|(j, q)| **q < j.lower || **q > j.upper)
                    .map(|(j, _)| j)
                {
                    return bad(
                        "reference_waypoints",
                        format!("row {k} puts '{}' outside its limits", joint.name),
                    );
                }
            }
        }
        // The start: the first waypoint, else the sinusoid's centre.
        let start = match &through {
            Some(w) => w.positions()[0].clone(),
            None => center.clone(),
        };
        let resolved = Resolved {
            armature: self.armature.values("armature", n)?,
            initial_position: list("initial_position", &self.initial_position, &|| {
                start.clone()
            })?,
            initial_velocity: self.initial_velocity.values("initial_velocity", n)?,
            reference_amplitude: amplitude,
            reference_center: center.clone(),
            reference_frequency: self.reference_frequency,
            reference_phases: list("reference_phases", &self.reference_phases, &spread)?,
            reference_waypoints: through,
            disturbance_amplitude: self.disturbance_scale * self.disturbance_amplitude,
            disturbance_frequency: self.disturbance_frequency,
            disturbance_gains: list("disturbance_gains", &self.disturbance_gains, &effort_share)?,
            disturbance_phases: list("disturbance_phases", &self.disturbance_phases, &spread)?,
            disturbance_window: (self.disturbance_start, self.disturbance_end),
            process_noise_variance: match &self.process_noise_variance {
                Some(v) => v.values("process_noise_variance", n)?,
                None => effort_share().iter().map(|s| 0.05 * s * s).collect(),
            },
        };
        let vectors = [
            ("initial_position", &resolved.initial_position),
            ("initial_velocity", &resolved.initial_velocity),
            ("reference_center", &resolved.reference_center),
            ("reference_amplitude", &resolved.reference_amplitude),
            ("reference_phases", &resolved.reference_phases),
            ("disturbance_gains", &resolved.disturbance_gains),
            ("disturbance_phases", &resolved.disturbance_phases),
        ];
        if let Some((name, _)) = vectors
            .iter()
            .find(|(_, v)| !v.iter().all(|x| x.is_finite()))
        {
            return bad(name, "must be finite".into());
        }
        if resolved
            .process_noise_variance
            .iter()
            .any(|v| !(v.is_finite() && *v >= 0.0))
        {
            return bad("process_noise_variance", "must be >= 0".into());
        }
        for (name, v) in [
            ("reference_amplitude", &resolved.reference_amplitude),
            ("reference_center", &resolved.reference_center),
            ("initial_position", &resolved.initial_position),
        ] {
            if v.iter().any(|x| x.abs() > 1e3) {
                return bad(name, "must be in [-1e3, 1e3]".into());
            }
        }
        if resolved
            .initial_velocity
            .iter()
            .any(|v| v.abs() >= self.divergence_velocity)
        {
            return bad("initial_velocity", "lies beyond divergence_velocity".into());
        }
        for (joint, q0) in arm.joints.iter().zip(&resolved.initial_position) {
            if *q0 <= joint.lower || *q0 >= joint.upper {
                return Err(Error::Config(format!(
                    "initial_position of '{}' lies outside its limits",
                    joint.name
                )));
            }
        }
        Ok(resolved)
    }

    /// Writes the derived values of `resolved` into the keys this config leaves out.
    fn fill(&mut self, resolved: &Resolved) {
        let fill = |slot: &mut Option<Vec<f64>>, values: &Vec<f64>| {
            slot.get_or_insert_with(|| values.clone());
        };
        fill(&mut self.initial_position, &resolved.initial_position);
        fill(&mut self.reference_center, &resolved.reference_center);
        fill(&mut self.reference_phases, &resolved.reference_phases);
        fill(&mut self.disturbance_gains, &resolved.disturbance_gains);
        fill(&mut self.disturbance_phases, &resolved.disturbance_phases);
        self.reference_amplitude
            .get_or_insert_with(|| PerJoint::Each(resolved.reference_amplitude.clone()));
        self.process_noise_variance
            .get_or_insert_with(|| PerJoint::Each(resolved.process_noise_variance.clone()));
    }
}

impl Resolved {
    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.reference_phases.len()
    }

    /// The reference q_d(t), q_d'(t), q_d''(t).
    pub fn reference(&self, t: f64) -> [Vec<f64>; 3] {
        if let Some(through) = &self.reference_waypoints {
            return through.at(t);
        }
        let f = self.reference_frequency;
        let n = self.dof();
        let phase = |i: usize| f * t + self.reference_phases[i];
        let a = &self.reference_amplitude;
        // The centre is added only where it is not 0, so that the paper's arm keeps its bits
        // (a sign of zero included).
        let centred = |i: usize, x: f64| {
            let c = self.reference_center[i];
            if c == 0.0 { x } else { c + x }
        };
        [
            (0..n).map(|i| centred(i, a[i] * phase(i).sin())).collect(),
            (0..n).map(|i| a[i] * f * phase(i).cos()).collect(),
            (0..n).map(|i| -a[i] * f * f * phase(i).sin()).collect(),
        ]
    }

    /// Whether the disturbance window contains t.
    pub fn disturbance_active(&self, t: f64) -> bool {
        self.disturbance_window.0 <= t && t < self.disturbance_window.1
    }

    /// The paper's Dist(t): scale · A · [g_i w(t) sin(f t + phi_i)], w the window.
    pub fn disturbance(&self, t: f64) -> Vec<f64> {
        let n = self.dof();
        if !self.disturbance_active(t) {
            return vec![0.0; n];
        }
        (0..n)
            .map(|i| {
                self.disturbance_amplitude
                    * self.disturbance_gains[i]
                    * (self.disturbance_frequency * t + self.disturbance_phases[i]).sin()
            })
            .collect()
    }
}

/// The joints of `arm` with Coulomb friction (simulated, not modelled).
fn dry_friction(arm: &ArmDescription) -> Vec<String> {
    arm.joints
        .iter()
        .filter(|j| j.friction > 0.0)
        .map(|j| j.name.clone())
        .collect()
}

/// The analytic model of the arm's error state e = [q_d - q, q_d' - q'] (DESIGN §3):
/// `de = [e_v, q_d'' - q''(u)] dt + sigma dW` with q'' the rigid-body forward dynamics and the
/// control-period noise torques as a diffusion of intensity (var_w + (sigma_a u_i)^2) dt per joint.
/// The disturbance is external: it is not part of the nominal model.
#[derive(Clone, Debug)]
pub struct ArmModel {
    config: ArmConfig,
    resolved: Resolved,
    rigid_body: RigidBodyModel,
    tip_link: String,
    /// The joints with Coulomb friction (simulated, not modelled).
    dry_friction: Vec<String>,
    /// The collision geometry, with contacts other than `off`.
    geometry: Option<Arc<ArmGeometry>>,
    /// The draws of an episode's true arm, its actuators, delay and sensor bias among them
    /// (`None`: the nominal model, u the torque).
    drawn: Option<EpisodeParameters>,
    /// The parameter-error keys in which the plant differs from this model.
    parameter_error: Vec<String>,
}

impl ArmModel {
    /// The model of a plant with this config.
    pub fn new(config: &ArmConfig) -> Result<Self> {
        config.validate()?;
        let arm = config.description()?;
        let resolved = config.resolve(&arm)?;
        Ok(Self {
            rigid_body: RigidBodyModel::new(&arm, config.gravity),
            tip_link: arm.tip.clone(),
            geometry: match config.contacts {
                ContactMode::Off => None,
                _ => Some(Arc::new(ArmGeometry::new(
                    &arm,
                    &config.obstacles,
                    &resolved.reference_center,
                )?)),
            },
            resolved,
            dry_friction: dry_friction(&arm),
            drawn: None,
            parameter_error: parameter_error::unmodelled(config),
            config: config.clone(),
        })
    }

    /// The model of an episode's true arm: this model on `arm` (the drawn links and friction)
    /// with the drawn actuators, torque delay and sensor bias, nothing left unmodelled but
    /// what no draw changes (contacts, Coulomb friction).
    pub fn of_true_arm(&self, arm: &ArmDescription, drawn: &EpisodeParameters) -> Self {
        Self {
            rigid_body: RigidBodyModel::new(arm, self.config.gravity),
            dry_friction: dry_friction(arm),
            drawn: Some(drawn.clone()),
            parameter_error: Vec::new(),
            ..self.clone()
        }
    }

    /// The joint torques of commands `u`: the actuators' `gain ⊙ u + bias`, or `u` itself.
    fn torques<'a>(&self, u: &'a [f64]) -> std::borrow::Cow<'a, [f64]> {
        match &self.drawn {
            None => u.into(),
            Some(d) => u
                .iter()
                .enumerate()
                .map(|(i, u)| d.actuator.apply(i, *u))
                .collect(),
        }
    }

    /// The rigid-body model (M, C q', G).
    pub fn rigid_body(&self) -> &RigidBodyModel {
        &self.rigid_body
    }

    /// The config's per-joint values (reference, disturbance, noise).
    pub fn resolved(&self) -> &Resolved {
        &self.resolved
    }

    /// The tip link's name.
    pub fn tip_link(&self) -> &str {
        &self.tip_link
    }

    /// The signed distance of every pair the contacts check, at joint positions q (`None` with
    /// contacts off).
    pub fn clearances(&self, q: &[f64]) -> Result<Option<Vec<Clearance>>> {
        let Some(geometry) = &self.geometry else {
            return Ok(None);
        };
        check_vector("q", q, self.dof())?;
        Ok(Some(geometry.clearances(&self.rigid_body.link_poses(q))))
    }

    fn dof(&self) -> usize {
        self.rigid_body.dof()
    }

    /// de/d(torque) = [0; -M(q)^-1] at the error state e at time t.
    fn torque_input(&self, t: f64, e: &[f64]) -> Result<DMatrix<f64>> {
        let n = self.dof();
        let (q, _) = self.joint_state(t, e);
        let m_inv = self
            .rigid_body
            .mass_matrix(&q)?
            .try_inverse()
            .ok_or_else(|| Error::Numerical("M(q) is singular".into()))?;
        let mut b = DMatrix::zeros(2 * n, n);
        b.view_mut((n, 0), (n, n)).copy_from(&(-m_inv));
        Ok(b)
    }

    /// The joint state (q, q') of an error state at time t.
    pub fn joint_state(&self, t: f64, e: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let n = self.dof();
        let [qd, vd, _] = self.resolved.reference(t);
        (
            (0..n).map(|i| qd[i] - e[i]).collect(),
            (0..n).map(|i| vd[i] - e[n + i]).collect(),
        )
    }
}

impl Dynamics for ArmModel {
    fn state_dim(&self) -> usize {
        2 * self.dof()
    }
    fn unmodelled(&self) -> Vec<String> {
        let mut out = Vec::new();
        if self.config.contacts == ContactMode::Simulate {
            out.push(
                "contacts: the simulation (plant.contacts = \"simulate\") resolves contacts \
                 between the links, the ground and the obstacles; the model has no contact \
                 forces"
                    .into(),
            );
        }
        if !self.dry_friction.is_empty() {
            out.push(format!(
                "friction: the simulation applies the URDF's Coulomb friction on {:?}; the \
                 model has viscous damping only",
                self.dry_friction
            ));
        }
        out.extend(crate::plant::randomization::unmodelled_lines(
            &self.parameter_error,
        ));
        out
    }
    fn action_dim(&self) -> usize {
        self.dof()
    }
    fn noise_dim(&self) -> usize {
        self.dof()
    }
    fn command_delay(&self) -> usize {
        self.drawn.as_ref().map_or(0, |d| d.torque_delay)
    }

    fn oracle_view(
        &self,
        t: f64,
        observation: &[f64],
        pending: &[Vec<f64>],
    ) -> Result<(f64, Vec<f64>)> {
        let n = self.dof();
        check_vector("observation", observation, 4 * n)?;
        // The error without the sensors' offset (the observed one is q_d - (q + bias)) ...
        let mut e = observation[..2 * n].to_vec();
        let bias = self.drawn.as_ref().map(|d| &d.sensor_bias);
        for (e, bias) in e.iter_mut().zip(bias.into_iter().flatten()) {
            *e += bias;
        }
        if pending.is_empty() {
            let mut view = observation.to_vec();
            view[..2 * n].copy_from_slice(&e);
            return Ok((t, view));
        }
        // ... carried by the model over the commands still on their way, to the time the next
        // one takes effect, substep by substep as rapier integrates (semi-implicit Euler: the
        // velocity first, the position with the new velocity).
        let c = &self.config;
        let h = c.dt / c.substeps as f64;
        let (mut q, mut v) = self.joint_state(t, &e);
        let mut time = t;
        for u in pending {
            let torques = self.torques(u);
            for _ in 0..c.substeps {
                let acceleration = self.rigid_body.forward_dynamics(&q, &v, &torques)?;
                for i in 0..n {
                    v[i] += h * acceleration[i];
                    q[i] += h * v[i];
                }
                time += h;
            }
        }
        let [qd, vd, _] = self.resolved.reference(time);
        let mut view: Vec<f64> = (0..n).map(|i| qd[i] - q[i]).collect();
        view.extend((0..n).map(|i| vd[i] - v[i]));
        view.extend(qd);
        view.extend(vd);
        Ok((time, view))
    }

    fn drift(&self, t: f64, e: &[f64], u: &[f64]) -> Result<DVector<f64>> {
        self.check_point(e, u)?;
        let n = self.dof();
        let (q, v) = self.joint_state(t, e);
        let acceleration = self.rigid_body.forward_dynamics(&q, &v, &self.torques(u))?;
        let [_, _, ad] = self.resolved.reference(t);
        Ok(DVector::from_fn(2 * n, |k, _| {
            if k < n {
                e[n + k]
            } else {
                ad[k - n] - acceleration[k - n]
            }
        }))
    }

    fn diffusion(&self, t: f64, e: &[f64], u: &[f64]) -> Result<DMatrix<f64>> {
        self.check_point(e, u)?;
        let c = &self.config;
        let variance = &self.resolved.process_noise_variance;
        let gain = |i: usize| self.drawn.as_ref().map_or(1.0, |d| d.actuator.gain[i]);
        // The actuator noise rides on the applied torque, the process noise on none.
        let scale = DVector::from_fn(self.dof(), |i, _| {
            ((variance[i] + (c.actuator_noise_std * gain(i) * u[i]).powi(2)) * c.dt).sqrt()
        });
        Ok(self.torque_input(t, e)? * DMatrix::from_diagonal(&scale))
    }

    fn jacobians(&self, t: f64, e: &[f64], u: &[f64]) -> Result<(DMatrix<f64>, DMatrix<f64>)> {
        // df/de by central differences (step 1e-6: truncation ~1e-12, rounding ~1e-10 relative).
        let n = 2 * self.dof();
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
        let b = self.torque_input(t, e)?;
        Ok(match &self.drawn {
            None => b,
            Some(d) => b * DMatrix::from_diagonal(&DVector::from_column_slice(&d.actuator.gain)),
        })
    }

    fn as_any(&self) -> &dyn std::any::Any {
        self
    }

    fn error_state(&self, t: f64, state: &[f64]) -> Option<Vec<f64>> {
        // state = [q, q']: e = [q_d - q, q_d' - q'].
        if state.len() != 2 * self.dof() {
            return None;
        }
        let [qd, vd, _] = self.resolved.reference(t);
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
        observation.get(..2 * self.dof()).map(<[f64]>::to_vec)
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

/// An arm plant (`arm5dof`, or `arm` on any serial manipulator).
pub struct Arm {
    config: ArmConfig,
    arm: ArmDescription,
    spec: PlantSpec,
    model: Arc<ArmModel>,
    sim: RapierArm,
    q: Vec<f64>,
    v: Vec<f64>,
    episode: Episode,
    streams: Streams,
    observation: Vec<f64>,
    last_action: Option<Vec<f64>>,
    action_clipped: bool,
    diverged: bool,
    /// The collision geometry, with `contacts` other than `off`.
    geometry: Option<ArmGeometry>,
    /// The closest pair now, and the episode's steps that ended in contact.
    contact: Option<(Clearance, usize)>,
    /// The stream the episodes' true parameters are drawn from.
    draws: ParameterDraws,
    /// This episode's true parameters (`None`: the plant is its model).
    parameters: Option<EpisodeParameters>,
    /// The model of this episode's true arm (the nominal model without parameter error).
    truth: Arc<ArmModel>,
    /// The commands on their way to the actuators (`torque_delay` of them).
    pending: std::collections::VecDeque<Vec<f64>>,
}

impl Arm {
    /// Plant `id` (`arm5dof` or `arm`) with this config (validated; the URDF read and checked).
    pub fn new(id: &str, config: ArmConfig) -> Result<Self> {
        let model = Arc::new(ArmModel::new(&config)?);
        let arm = config.description()?;
        let n = arm.dof();
        let resolved = model.resolved();
        let efforts: Vec<f64> = arm.joints.iter().map(|j| j.effort).collect();
        let unbounded = BoxSpace::uniform(4 * n, f64::NEG_INFINITY, f64::INFINITY);
        let largest_variance = resolved
            .process_noise_variance
            .iter()
            .copied()
            .fold(0.0, f64::max);
        let description = if id == ID {
            DESCRIPTION
        } else {
            GENERIC_DESCRIPTION
        };
        let spec = PlantSpec {
            id: id.into(),
            description: description.into(),
            observation_space: unbounded,
            action_space: BoxSpace {
                shape: vec![n],
                low: efforts.iter().map(|e| -e).collect(),
                high: efforts.clone(),
                dtype: "float64".into(),
            },
            state_dim: 2 * n,
            dt: config.dt,
            substeps: config.substeps,
            horizon: config.horizon,
            max_steps: config.max_steps(),
            action_bounds: config.action_bounds,
            noise: vec![
                NoiseSource {
                    name: "process".into(),
                    description: "torque w ~ N(0, scale^2) per joint, drawn per control period \
                                  (scale: the largest joint's)"
                        .into(),
                    scale: largest_variance.sqrt(),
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
                    scale: config.sensor_noise_variance.sqrt(),
                },
            ],
            unmodelled: parameter_error::unmodelled(&config),
        };
        let geometry = match config.contacts {
            ContactMode::Off => None,
            ContactMode::Report | ContactMode::Simulate => Some(ArmGeometry::new(
                &arm,
                &config.obstacles,
                &resolved.reference_center,
            )?),
        };
        let (q, v) = (
            resolved.initial_position.clone(),
            resolved.initial_velocity.clone(),
        );
        let sim = RapierArm::new(
            &arm,
            config.gravity,
            config.dt / config.substeps as f64,
            &q,
            &v,
            geometry
                .as_ref()
                .filter(|_| config.contacts == ContactMode::Simulate),
        );
        Ok(Self {
            q,
            v,
            sim,
            arm,
            spec,
            truth: model.clone(),
            model,
            draws: ParameterDraws::new(0),
            parameters: None,
            pending: Default::default(),
            episode: Episode::default(),
            streams: Streams::new(0),
            observation: vec![0.0; 4 * n],
            last_action: None,
            action_clipped: false,
            diverged: false,
            geometry,
            contact: None,
            config,
        })
    }

    /// Number of joints.
    fn dof(&self) -> usize {
        self.arm.dof()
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
    pub fn config(&self) -> &ArmConfig {
        &self.config
    }

    /// The checked description the plant simulates.
    pub fn description(&self) -> &ArmDescription {
        &self.arm
    }

    /// The config's per-joint values for this robot.
    pub fn resolved(&self) -> &Resolved {
        self.model.resolved()
    }

    fn time(&self) -> f64 {
        self.episode.step as f64 * self.config.dt
    }

    fn tracking_error(&self) -> Vec<f64> {
        let [qd, ..] = self.resolved().reference(self.time());
        (0..self.dof()).map(|i| qd[i] - self.q[i]).collect()
    }

    /// Draws the sensor noise and forms the observation [e + v, q_d, q_d'].
    fn observe(&mut self) -> Vec<f64> {
        let n = self.dof();
        let [qd, vd, _] = self.resolved().reference(self.time());
        let sensor = self.config.sensor_noise_variance.sqrt();
        let mut obs = Vec::with_capacity(4 * n);
        for i in 0..2 * n {
            let e = if i < n {
                match &self.parameters {
                    Some(p) => qd[i] - (self.q[i] + p.sensor_bias[i]),
                    None => qd[i] - self.q[i],
                }
            } else {
                vd[i - n] - self.v[i - n]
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
        let [reference, ..] = self.resolved().reference(t);
        StepInfo {
            time: t,
            step: self.episode.step,
            state: self.q.iter().chain(&self.v).copied().collect(),
            reference,
            error: self.tracking_error(),
            applied_action: self.last_action.clone(),
            action_clipped: self.action_clipped,
            disturbance_active: self.resolved().disturbance_active(t),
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
            parameters: self.parameters.as_ref().map(|p| p.report(&self.config)),
        }
    }
}

impl Plant for Arm {
    fn spec(&self) -> &PlantSpec {
        &self.spec
    }

    fn reset(&mut self, seed: Option<u64>, options: &ResetOptions) -> Result<Reset> {
        let n = self.dof();
        let (q0, v0) = match &options.initial_state {
            Some(x0) => {
                check_vector("initial_state", x0, 2 * n)?;
                for (i, joint) in self.arm.joints.iter().enumerate() {
                    if x0[i] <= joint.lower || x0[i] >= joint.upper {
                        return Err(Error::InitialState(format!(
                            "q of '{}' lies outside its limits",
                            joint.name
                        )));
                    }
                }
                if x0[n..]
                    .iter()
                    .any(|v| v.abs() > self.config.divergence_velocity)
                {
                    return Err(Error::InitialState(
                        "a velocity exceeds divergence_velocity".into(),
                    ));
                }
                (x0[..n].to_vec(), x0[n..].to_vec())
            }
            None => (
                self.resolved().initial_position.clone(),
                self.resolved().initial_velocity.clone(),
            ),
        };
        if let Some(seed) = self.episode.begin(seed) {
            self.streams = Streams::new(seed);
            self.draws = ParameterDraws::new(seed);
        }
        if let Some(parameter_seed) = options.parameter_seed {
            self.draws = ParameterDraws::new(parameter_seed);
        }
        let true_arm = if self.spec.unmodelled.is_empty() {
            None
        } else {
            let drawn = EpisodeParameters::draw(&self.config, &self.arm, &mut self.draws);
            let arm = drawn.true_arm(&self.config, &self.arm);
            self.truth = Arc::new(self.model.of_true_arm(&arm, &drawn));
            self.pending = std::iter::repeat_n(vec![0.0; n], drawn.torque_delay).collect();
            self.parameters = Some(drawn);
            Some(arm)
        };
        // A fresh world per episode: nothing of the previous one (solver state) carries over.
        self.sim = RapierArm::new(
            true_arm.as_ref().unwrap_or(&self.arm),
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
        let n = self.dof();
        let model = self.model.clone();
        let resolved = model.resolved();
        let c = &self.config;
        // The command that reaches the actuators now: this one, or one `torque_delay` periods old.
        let command: std::borrow::Cow<'_, [f64]> = match self.pending.pop_front() {
            Some(late) => {
                self.pending.push_back(applied[..n].to_vec());
                late.into()
            }
            None => (&applied[..n]).into(),
        };
        let actuator = self.parameters.as_ref().map(|p| &p.actuator);
        // One draw per joint and period from each stream, whatever the scales, so that setting one
        // scale to 0 leaves the other noises' draws as they were.
        let torque: Vec<f64> = (0..n)
            .map(|i| {
                let xi = self.streams.actuator.standard_normal();
                let w = self.streams.process.standard_normal();
                let noisy = command[i] * (1.0 + c.actuator_noise_std * xi);
                actuator.map_or(noisy, |a| a.apply(i, noisy))
                    + resolved.process_noise_variance[i].sqrt() * w
            })
            .collect();
        let h = c.dt / c.substeps as f64;
        let start = self.time();
        let mut total = vec![0.0; n];
        for s in 0..c.substeps {
            let disturbance = resolved.disturbance(start + s as f64 * h);
            for i in 0..n {
                total[i] = torque[i] + disturbance[i];
            }
            self.sim.step(&total);
        }
        let (q, v) = (self.sim.positions(), self.sim.velocities());
        let finite =
            q.iter().all(|x| x.is_finite()) && v.iter().all(|x| x.abs() <= c.divergence_velocity);
        if finite {
            (self.q, self.v) = (q, v);
        }
        let (terminated, truncated) = self.episode.end_step(!finite, self.spec.max_steps);
        self.last_action = Some(applied[..n].to_vec());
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

    fn true_dynamics(&self) -> Arc<dyn Dynamics> {
        self.truth.clone()
    }
}

#[cfg(test)]
// The tests compare with the robots' published home poses, digit for digit.
#[allow(clippy::approx_constant)]
mod tests {
    use super::*;

    #[test]
    fn disturbance_is_the_papers_inside_the_window_only() {
        let c = ArmConfig::default();
        let c = c.resolve(&c.description().unwrap()).unwrap();
        for t in [0.0, 5.0, 9.999, 20.0, 25.0, 29.99] {
            assert_eq!(c.disturbance(t), vec![0.0; 5], "t = {t}");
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
            for i in 0..5 {
                assert!((d[i] - paper[i]).abs() < 1e-12, "t = {t}, joint {i}");
            }
        }
    }

    #[test]
    fn a_shipped_robots_derived_keys_follow_its_home_pose_and_its_joints() {
        let resolved = |config: ArmConfig| config.resolve(&config.description().unwrap());
        let panda = |extra: ArmConfig| ArmConfig {
            robot: Some("panda".into()),
            ..extra
        };
        let home = resolved(panda(ArmConfig::generic())).unwrap();
        assert_eq!(
            home.reference_center,
            [0.0, -0.785398, 0.0, -2.35619, 0.0, 1.5707, 0.785398]
        );
        assert_eq!(home.initial_position, home.reference_center);
        // An eighth of each range, at most 0.5 rad (joint 4: -3.0718 .. -0.0698).
        assert_eq!(home.reference_amplitude[0], 0.5);
        assert_eq!(home.reference_amplitude[3], 0.125 * (-0.0698 + 3.0718));
        // Efforts 87 x 4 and 12 x 3: the disturbance and the noise scale with them.
        assert_eq!(home.disturbance_gains[6], 12.0 / 87.0);
        assert_eq!(
            home.process_noise_variance[6],
            0.05 * (12.0f64 / 87.0).powi(2)
        );
        assert_eq!(home.process_noise_variance[0], 0.05);
        // Another chain of the same length is not the one the home pose was published for.
        let other_chain = resolved(panda(ArmConfig {
            tip_link: Some("panda_link7".into()),
            ..ArmConfig::generic()
        }))
        .unwrap();
        assert_eq!(other_chain.reference_center[3], 0.5 * (-3.0718 - 0.0698));
        assert_eq!(
            resolved(ArmConfig::generic()).unwrap().reference_center,
            [-1.5708, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
        );
        let err = resolved(panda(ArmConfig {
            reference_phases: Some(vec![0.0; 6]),
            ..ArmConfig::generic()
        }))
        .unwrap_err()
        .to_string();
        assert!(
            err.contains("reference_phases: 6 values for a robot of 7 joints"),
            "{err}"
        );
    }

    #[test]
    fn waypoints_replace_the_sinusoid_and_start_the_arm_at_the_first() {
        let home = [-1.5708, -1.5708, 1.5708, -1.5708, -1.5708, 0.0];
        let row = |t: f64, lift: f64| {
            let mut r = vec![t];
            r.extend(
                home.iter()
                    .enumerate()
                    .map(|(i, q)| if i == 1 { q + lift } else { *q }),
            );
            r
        };
        let rows = vec![row(0.0, 0.0), row(2.0, 0.4), row(4.0, 0.0)];
        let config = ArmConfig {
            reference_waypoints: rows.clone(),
            ..ArmConfig::generic()
        };
        let resolved = config.resolve(&config.description().unwrap()).unwrap();
        assert_eq!(resolved.initial_position, home);
        let spline = waypoints::Waypoints::new(&rows, 6).unwrap();
        for t in [0.0, 0.7, 2.0, 3.3, 9.0] {
            assert_eq!(resolved.reference(t), spline.at(t), "t = {t}");
        }
        assert!((resolved.reference(2.0)[0][1] - (home[1] + 0.4)).abs() < 1e-12);
        // A waypoint beyond a joint's limits (the UR5's are +-2 pi) is refused by name.
        let far = ArmConfig {
            reference_waypoints: vec![row(0.0, 0.0), row(1.0, 9.0)],
            ..ArmConfig::generic()
        };
        let err = far
            .resolve(&far.description().unwrap())
            .unwrap_err()
            .to_string();
        assert!(
            err.contains(
                "reference_waypoints: row 1 puts 'shoulder_lift_joint' outside its limits"
            ),
            "{err}"
        );
    }

    #[test]
    fn reference_derivatives_are_consistent() {
        let c = ArmConfig::default();
        let c = c.resolve(&c.description().unwrap()).unwrap();
        let t = 3.7;
        let [_, v, a] = c.reference(t);
        let [p_plus, v_plus, _] = c.reference(t + 1e-6);
        let [p_minus, v_minus, _] = c.reference(t - 1e-6);
        for i in 0..5 {
            assert!(((p_plus[i] - p_minus[i]) / 2e-6 - v[i]).abs() < 1e-8);
            assert!(((v_plus[i] - v_minus[i]) / 2e-6 - a[i]).abs() < 1e-8);
        }
    }
}
