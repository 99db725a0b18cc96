//! The API's request and reply bodies, as the OpenAPI document describes them.

use serde::{Deserialize, Serialize};
use serde_json::Value;
use utoipa::ToSchema;

use crate::model::{Evaluation, Quantity};
use crate::plant::vector::{AutoresetMode, SubStep, VectorInfo};
use crate::plant::{PLANTS, PlantSpec, Reset, Step, StepInfo};

/// Deserializes an optional non-negative integer as JSON Schema counts integers: `4095` and
/// `4095.0` alike (a float with no fractional part within the type's range).
pub(crate) fn integer<'de, D, T>(deserializer: D) -> Result<Option<T>, D::Error>
where
    D: serde::Deserializer<'de>,
    T: TryFrom<u64>,
{
    use serde::de::Error;
    let Some(number) = Option::<serde_json::Number>::deserialize(deserializer)? else {
        return Ok(None);
    };
    // 2^64 as f64: every integral f64 below it is a u64.
    const U64_END: f64 = 18_446_744_073_709_551_616.0;
    let value = number.as_u64().or_else(|| {
        number
            .as_f64()
            .filter(|f| f.fract() == 0.0 && (0.0..U64_END).contains(f))
            .map(|f| f as u64)
    });
    value
        .and_then(|v| T::try_from(v).ok())
        .map(Some)
        .ok_or_else(|| D::Error::custom(format!("{number} is not a non-negative integer in range")))
}

/// The plant ids, as the document's enum for a plant field or path parameter.
pub struct PlantId;

impl utoipa::PartialSchema for PlantId {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        utoipa::openapi::schema::ObjectBuilder::new()
            .schema_type(utoipa::openapi::schema::Type::String)
            .enum_values(Some(PLANTS.iter().map(|p| p.id)))
            .description(Some("Plant id"))
            .into()
    }
}

impl ToSchema for PlantId {}

/// The algorithm names `mtlhrl train --algo` takes, as the document's enum.
pub struct AlgoName;

impl utoipa::PartialSchema for AlgoName {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        utoipa::openapi::schema::ObjectBuilder::new()
            .schema_type(utoipa::openapi::schema::Type::String)
            .enum_values(Some(crate::learn::algorithms::names()))
            .description(Some("Algorithm"))
            .into()
    }
}

impl ToSchema for AlgoName {}

/// A run's config overrides: keys `section.name` with a section of [`crate::config::SECTIONS`]
/// (or a bare `name`, a `[train]` key), each value a number, a boolean, a string or an array of
/// them.
pub struct ConfigOverrides;

impl utoipa::PartialSchema for ConfigOverrides {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        use utoipa::openapi::schema::{AnyOfBuilder, ArrayBuilder, ObjectBuilder, Type};
        let scalar = || {
            AnyOfBuilder::new()
                .item(ObjectBuilder::new().schema_type(Type::Number))
                .item(ObjectBuilder::new().schema_type(Type::Boolean))
                .item(ObjectBuilder::new().schema_type(Type::String))
        };
        let value = scalar().item(ArrayBuilder::new().items(scalar()));
        ObjectBuilder::new()
            .schema_type(Type::Object)
            .property_names(Some(
                ObjectBuilder::new()
                    .schema_type(Type::String)
                    .pattern(Some(format!(
                        "^(({})(\\.[A-Za-z0-9_]+)+|[A-Za-z0-9_]+)$",
                        crate::config::SECTIONS.join("|")
                    ))),
            ))
            .additional_properties(Some(utoipa::openapi::schema::AdditionalProperties::RefOr(
                utoipa::openapi::RefOr::T(value.into()),
            )))
            .into()
    }
}

impl ToSchema for ConfigOverrides {}

/// One event of a Server-Sent Events stream as a client's parser gives it: `event`, one of the
/// stream's `names`, and `data`, its text.
fn sse_event(names: &[&str]) -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
    use utoipa::openapi::schema::{ObjectBuilder, Type};
    ObjectBuilder::new()
        .property(
            "event",
            ObjectBuilder::new()
                .schema_type(Type::String)
                .enum_values(Some(names.iter().copied())),
        )
        .property("data", ObjectBuilder::new().schema_type(Type::String))
        .required("event")
        .required("data")
        .into()
}

/// An event of a run's stream: `status` (the run, as JSON), `progress` (its progress),
/// `evaluation` (a curve point) or `deleted` (the run id).
pub struct RunEvent;

impl utoipa::PartialSchema for RunEvent {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        sse_event(&["status", "progress", "evaluation", "deleted"])
    }
}

impl ToSchema for RunEvent {}

/// An event of a live episode's stream: `frames` (a JSON array of frames), `failed` (why the
/// episode paused) or `lagged` (how many updates a slow reader missed).
pub struct LiveEvent;

impl utoipa::PartialSchema for LiveEvent {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        sse_event(&["frames", "failed", "lagged"])
    }
}

impl ToSchema for LiveEvent {}

/// A seed's schema: the integers of u64's range (JSON Schema counts `3.0` among them, and so does
/// the server).
pub struct Seed;

impl utoipa::PartialSchema for Seed {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        use utoipa::Number;
        utoipa::openapi::schema::ObjectBuilder::new()
            .schema_type(utoipa::openapi::schema::Type::Integer)
            .minimum(Some(Number::UInt(0)))
            .maximum(Some(Number::UInt(u64::MAX as usize)))
            .into()
    }
}

impl ToSchema for Seed {}

/// Reply of `GET /v1/health`.
#[derive(Serialize, ToSchema)]
pub struct Health {
    /// Always `"ok"`.
    pub status: &'static str,
    /// The server's version.
    pub version: &'static str,
    /// Live envs (a vector env counts once).
    pub envs: usize,
    /// Live plants (a vector env of n counts n).
    pub plants: usize,
}

/// Reply of `GET /v1/plants`.
#[derive(Serialize, ToSchema)]
pub struct PlantList {
    /// Every plant's spec at its default config.
    pub plants: Vec<PlantSpec>,
}

/// Reply of `GET /v1/robots`.
#[derive(Serialize, ToSchema)]
pub struct RobotList {
    /// Every shipped robot, its chain as the `arm` plant actuates it by default.
    pub robots: Vec<RobotInfo>,
}

/// Reply of `GET /v1/urdf-files`.
#[derive(Serialize, ToSchema)]
pub struct UrdfFileList {
    /// The URDF files of the server's `--urdf-dir` (`{"plant": "arm", "config": {"urdf":
    /// NAME}}`), by their names relative to it, sorted; empty when it serves none.
    pub files: Vec<String>,
}

/// A shipped robot (`{"plant": "arm", "config": {"robot": NAME}}`).
#[derive(Serialize, ToSchema)]
pub struct RobotInfo {
    /// Its name, `plant.robot`.
    pub name: String,
    /// Maker, model, where the description was published.
    pub description: String,
    /// The licence of its description.
    pub licence: String,
    /// The chain's root link (fixed to the world).
    pub root_link: String,
    /// The chain's tip link.
    pub tip_link: String,
    /// The actuated joints, from the base outwards.
    pub joints: Vec<RobotJoint>,
}

/// One actuated joint of a shipped robot.
#[derive(Serialize, ToSchema)]
pub struct RobotJoint {
    /// Joint name.
    pub name: String,
    /// `revolute`, `continuous` or `prismatic`.
    #[schema(value_type = String)]
    pub kind: crate::plant::arm::description::JointKind,
    /// Lower position limit, rad or m (null for a continuous joint).
    pub lower: Option<f64>,
    /// Upper position limit, rad or m (null for a continuous joint).
    pub upper: Option<f64>,
    /// Effort limit: the action bound, N m or N.
    pub effort: f64,
    /// The URDF's velocity limit, rad/s or m/s (0 where it gives none).
    pub velocity: f64,
}

/// Dimensions of a plant's error-state SDE.
#[derive(Serialize, ToSchema)]
pub struct ModelDims {
    /// Dimension of the error state e.
    pub state_dim: usize,
    /// Dimension of the action u.
    pub action_dim: usize,
    /// Dimension of the Brownian motion (columns of the diffusion).
    pub noise_dim: usize,
}

/// Reply of `GET /v1/plants/{plant}`.
#[derive(Serialize, ToSchema)]
pub struct PlantDetail {
    /// The spec at the default config.
    pub spec: PlantSpec,
    /// The default `[plant]` config, every key filled in.
    #[schema(value_type = Object)]
    pub config: toml::Table,
    /// The model's dimensions.
    pub model: ModelDims,
    /// The controllers that apply to it (`"controller"` of a live episode or an evaluation;
    /// also a run of this plant, `run:ID`), as `mtlhrl plants` lists them.
    pub controllers: Vec<ControllerInfo>,
}

/// A controller of `GET /v1/plants/{plant}`.
#[derive(Serialize, ToSchema)]
pub struct ControllerInfo {
    /// Its name.
    pub name: String,
    /// What it is.
    pub description: String,
}

/// Body of `POST /v1/envs`.
#[derive(Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct CreateEnv {
    /// Plant id.
    #[schema(value_type = PlantId)]
    pub plant: String,
    /// When given, the env is reset with it at once and the reply carries the first observation.
    #[serde(default, deserialize_with = "integer")]
    #[schema(value_type = Option<Seed>)]
    pub seed: Option<u64>,
    /// When given, a vector env of this many sub-envs (1..=4096); sub-env i is seeded seed + i.
    #[serde(default, deserialize_with = "integer")]
    #[schema(minimum = 1, maximum = 4096)]
    pub num_envs: Option<usize>,
    /// Vector envs only: when ended sub-envs restart (default `next_step`).
    pub autoreset_mode: Option<AutoresetMode>,
    /// Overrides of the plant's config (the `[plant]` keys of its config file).
    #[schema(value_type = Option<Object>)]
    pub config: Option<serde_json::Map<String, Value>>,
}

/// An observation or an action: one vector for a single env, one per sub-env (in sub-env
/// order) for a vector env.
#[derive(Serialize, ToSchema)]
#[serde(untagged)]
pub enum EnvVectors {
    /// A single env's vector.
    Single(Vec<f64>),
    /// A vector env's vectors, in sub-env order.
    Vector(Vec<Vec<f64>>),
}

/// Infos: one for a single env, one per sub-env for a vector env.
#[derive(Serialize, ToSchema)]
#[serde(untagged)]
pub enum Infos {
    /// A single env's info.
    Single(Box<StepInfo>),
    /// A vector env's infos, in sub-env order.
    Vector(Vec<StepInfo>),
}

/// Reply of a reset: a single env's `Reset`, or a vector env's reset sub-envs.
#[derive(Serialize, ToSchema)]
pub struct ResetReply {
    /// First observation(s).
    pub observation: EnvVectors,
    /// Info(s) at time zero.
    pub info: Infos,
    /// Vector envs: the sub-envs that were reset, in the order of `observation`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub indices: Option<Vec<usize>>,
}

impl From<Reset> for ResetReply {
    fn from(reset: Reset) -> Self {
        Self {
            observation: EnvVectors::Single(reset.observation),
            info: Infos::Single(Box::new(reset.info)),
            indices: None,
        }
    }
}

impl From<Vec<(usize, Vec<f64>, StepInfo)>> for ResetReply {
    fn from(resets: Vec<(usize, Vec<f64>, StepInfo)>) -> Self {
        let mut indices = Vec::with_capacity(resets.len());
        let mut observations = Vec::with_capacity(resets.len());
        let mut infos = Vec::with_capacity(resets.len());
        for (index, observation, info) in resets {
            indices.push(index);
            observations.push(observation);
            infos.push(info);
        }
        Self {
            observation: EnvVectors::Vector(observations),
            info: Infos::Vector(infos),
            indices: Some(indices),
        }
    }
}

/// Reply of `POST /v1/envs`.
#[derive(Serialize, ToSchema)]
pub struct Created {
    /// The new env's id.
    pub env_id: String,
    /// The plant's spec at the env's config.
    pub spec: PlantSpec,
    /// Vector envs: the number of sub-envs (`null` for a single env).
    pub num_envs: Option<usize>,
    /// Vector envs: the autoreset mode (`null` for a single env).
    pub autoreset_mode: Option<AutoresetMode>,
    /// With a seed: the first observation(s), as a reset replies.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub observation: Option<EnvVectors>,
    /// With a seed: the info(s) at time zero.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub info: Option<Infos>,
    /// With a seed and a vector env: the sub-envs reset (all of them).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub indices: Option<Vec<usize>>,
}

/// Options of a reset.
#[derive(Deserialize, Default, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ApiResetOptions {
    /// Start from this true state instead of the configured initial state.
    pub initial_state: Option<Vec<f64>>,
    /// Vector envs: which sub-envs to reset (all when absent).
    pub reset_mask: Option<Vec<bool>>,
    /// A randomized plant draws its parameters from this seed's stream instead of the episode
    /// seed's (every sub-env of a vector env the same draw); ignored by a nominal plant.
    #[serde(default, deserialize_with = "integer")]
    #[schema(value_type = Option<Seed>)]
    pub parameter_seed: Option<u64>,
}

/// Body of `POST /v1/envs/{id}/reset`.
#[derive(Deserialize, Default, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ResetBody {
    /// Reseeds every noise stream (sub-env i of a vector env: seed + i); without it the streams
    /// continue.
    #[serde(default, deserialize_with = "integer")]
    #[schema(value_type = Option<Seed>)]
    pub seed: Option<u64>,
    /// Reset options.
    pub options: Option<ApiResetOptions>,
}

/// The env-id path parameter.
#[derive(Deserialize, utoipa::IntoParams)]
#[into_params(parameter_in = Path)]
pub struct EnvId {
    /// The id `POST /v1/envs` returned.
    pub env_id: String,
}

/// Body of `POST /v1/envs/{id}/step`.
#[derive(Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct StepBody {
    /// The action: an array of numbers, or for a vector env one such array per sub-env. Kept
    /// raw and parsed once the env's kind (single or vector) says into what.
    #[schema(value_type = EnvVectors)]
    pub action: Box<serde_json::value::RawValue>,
}

/// Reply of a step: a single env's `Step`, or a vector env's columns.
#[derive(Serialize, ToSchema)]
#[serde(untagged)]
pub enum StepReply {
    /// A single env's transition.
    Single(Step),
    /// A vector env's transitions.
    Vector(VectorStepReply),
}

/// The reply of a vector step: one column per field, in sub-env order.
#[derive(Serialize, ToSchema)]
pub struct VectorStepReply {
    /// Observations (after an automatic reset: the new episode's first).
    pub observation: Vec<Vec<f64>>,
    /// Rewards (0 for a `next_step` reset step).
    pub reward: Vec<f64>,
    /// Whether each episode diverged in this step.
    pub terminated: Vec<bool>,
    /// Whether each episode reached its horizon in this step.
    pub truncated: Vec<bool>,
    /// Infos.
    pub info: Vec<VectorInfo>,
}

impl From<Vec<SubStep>> for VectorStepReply {
    fn from(steps: Vec<SubStep>) -> Self {
        let n = steps.len();
        let mut reply = Self {
            observation: Vec::with_capacity(n),
            reward: Vec::with_capacity(n),
            terminated: Vec::with_capacity(n),
            truncated: Vec::with_capacity(n),
            info: Vec::with_capacity(n),
        };
        for step in steps {
            reply.observation.push(step.observation);
            reply.reward.push(step.reward);
            reply.terminated.push(step.terminated);
            reply.truncated.push(step.truncated);
            reply.info.push(step.info);
        }
        reply
    }
}

/// Reply of `GET /v1/envs/{id}/state`.
#[derive(Serialize, ToSchema)]
#[serde(untagged)]
pub enum StateReply {
    /// A single env's current info.
    Single(Box<StepInfo>),
    /// A vector env's current infos, in sub-env order.
    Vector {
        /// One info per sub-env.
        envs: Vec<StepInfo>,
    },
}

/// Body of `POST /v1/plants/{plant}/model`.
#[derive(Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ModelQuery {
    /// Error states e, one per point (1..=4096 points).
    #[schema(min_items = 1, max_items = 4096)]
    pub states: Vec<Vec<f64>>,
    /// Actions u, one per point.
    #[schema(min_items = 1, max_items = 4096)]
    pub actions: Vec<Vec<f64>>,
    /// Times, one per point (0 when absent).
    #[schema(min_items = 1, max_items = 4096)]
    pub t: Option<Vec<f64>>,
    /// What to evaluate (default drift, diffusion and jacobians).
    pub quantities: Option<Vec<Quantity>>,
    /// Overrides of the plant's config, as in `POST /v1/envs`.
    #[schema(value_type = Option<Object>)]
    pub config: Option<serde_json::Map<String, Value>>,
}

/// A matrix, as its rows.
#[derive(Serialize, ToSchema)]
#[serde(transparent)]
pub struct Matrix(Vec<Vec<f64>>);

/// Body of `POST /v1/plants/{plant}/kinematics`.
#[derive(Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct KinematicsQuery {
    /// Joint positions q, one list per point (1..=4096 points).
    #[schema(min_items = 1, max_items = 4096)]
    pub positions: Vec<Vec<f64>>,
    /// Overrides of the plant's config, as in `POST /v1/envs`.
    #[schema(value_type = Option<Object>)]
    pub config: Option<serde_json::Map<String, Value>>,
}

/// A rigid pose in the world (the base's frame, z up).
#[derive(Serialize, ToSchema)]
pub struct Pose {
    /// Position, m.
    pub translation: [f64; 3],
    /// Rotation matrix, as its rows.
    pub rotation: [[f64; 3]; 3],
}

/// Reply of a kinematics query: the tip's pose at each point.
#[derive(Serialize, ToSchema)]
pub struct KinematicsReply {
    /// The tip link's name (`plant.tip_link`, or the chain's end).
    pub tip_link: String,
    /// Its world pose at each point.
    pub tip: Vec<Pose>,
    /// With `config.contacts` `report` or `simulate`: at each point, the signed distance of
    /// every pair the contacts check (links, ground, obstacles).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub clearances: Option<Vec<Vec<PairDistance>>>,
}

/// The signed distance of one checked pair.
#[derive(Serialize, ToSchema)]
pub struct PairDistance {
    /// The two bodies (a link and `ground` or an obstacle), by name.
    pub between: [String; 2],
    /// The gap between their closest shapes, m, or minus the deepest penetration.
    pub distance: f64,
}

/// The Jacobians of the drift at each point.
#[derive(Serialize, ToSchema, Default)]
pub struct Jacobians {
    /// df/de, n x n per point.
    pub state: Vec<Matrix>,
    /// df/du, n x m per point.
    pub action: Vec<Matrix>,
}

/// Reply of a model query: the asked quantities, one entry per point.
#[derive(Serialize, ToSchema, Default)]
pub struct ModelReply {
    /// f(t, e, u) per point.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub drift: Option<Vec<Vec<f64>>>,
    /// sigma(t, e, u) per point.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub diffusion: Option<Vec<Matrix>>,
    /// df/de and df/du per point.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub jacobians: Option<Jacobians>,
    /// df/du per point, in closed form.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub input_matrix: Option<Vec<Matrix>>,
    /// What the plant's simulation does that the model leaves out, one line each (the arm's
    /// contact forces with `contacts = "simulate"`); absent when the model covers it all.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub unmodelled: Vec<String>,
}

impl From<Evaluation> for ModelReply {
    fn from(evaluation: Evaluation) -> Self {
        let rows = |m: &nalgebra::DMatrix<f64>| {
            Matrix(m.row_iter().map(|r| r.iter().copied().collect()).collect())
        };
        Self {
            drift: evaluation
                .drift
                .map(|d| d.iter().map(|v| v.as_slice().to_vec()).collect()),
            diffusion: evaluation.diffusion.map(|d| d.iter().map(rows).collect()),
            jacobians: evaluation.jacobians.map(|j| Jacobians {
                state: j.iter().map(|(a, _)| rows(a)).collect(),
                action: j.iter().map(|(_, b)| rows(b)).collect(),
            }),
            input_matrix: evaluation
                .input_matrix
                .map(|m| m.iter().map(rows).collect()),
            unmodelled: Vec::new(),
        }
    }
}

/// Body of `POST /v1/runs`: a training run, as `mtlhrl train` takes one.
#[derive(Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SubmitRun {
    /// The algorithm, as `mtlhrl train --algo` names it.
    #[schema(value_type = AlgoName)]
    pub algo: String,
    /// Plant id.
    #[schema(value_type = PlantId)]
    pub plant: String,
    /// The run's seed (`train.seed`, default 0): at most `runs::MAX_SEED`, the largest double
    /// below 2^63 (`train.seed` is a TOML integer).
    #[serde(default, deserialize_with = "integer")]
    #[schema(minimum = 0, maximum = 9_223_372_036_854_774_784_u64)]
    pub seed: Option<u64>,
    /// Overrides `{"section.key": value}` as `mtlhrl train --set` takes them (numbers,
    /// booleans, strings or arrays of them; a key without a section is a `[train]` key).
    #[schema(value_type = Option<ConfigOverrides>)]
    pub config: Option<serde_json::Map<String, Value>>,
    /// The env-step budget (the plant's training default when absent; at most
    /// `runs::MAX_RUN_STEPS`, and within the service's physics bound).
    #[serde(default, deserialize_with = "integer")]
    #[schema(minimum = 1, maximum = 10_000_000)]
    pub total_steps: Option<u64>,
}

impl From<SubmitRun> for crate::runs::RunRequest {
    fn from(body: SubmitRun) -> Self {
        Self {
            algo: body.algo,
            plant: body.plant,
            seed: body.seed,
            config: body.config.unwrap_or_default().into_iter().collect(),
            total_steps: body.total_steps,
        }
    }
}

/// Body of `POST /v1/runs/{run_id}/resume`.
#[derive(Deserialize, ToSchema, Default)]
#[serde(deny_unknown_fields)]
pub struct ResumeRun {
    /// A larger env-step budget (a finished run needs one; default: the run's budget; at most
    /// `runs::MAX_RUN_STEPS`).
    #[serde(default, deserialize_with = "integer")]
    #[schema(minimum = 1, maximum = 10_000_000)]
    pub total_steps: Option<u64>,
}

/// A training run: what was asked, where it stands, its progress.
#[derive(Serialize, ToSchema)]
pub struct RunReply {
    /// The run's id.
    pub run_id: String,
    /// Where it stands.
    pub status: crate::runs::RunStatus,
    /// The algorithm.
    pub algo: String,
    /// The plant.
    pub plant: String,
    /// The seed.
    pub seed: u64,
    /// The env-step budget.
    pub total_steps: u64,
    /// The overrides it was submitted with.
    #[schema(value_type = Object)]
    pub config: std::collections::BTreeMap<String, Value>,
    /// Submission time, seconds since the Unix epoch.
    pub created: f64,
    /// A failed run's error.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// Progress from its training files.
    pub progress: crate::runs::RunProgress,
    /// `GET /v1/runs/{run_id}` only: the effective config, every key filled in, once training
    /// has started.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(value_type = Option<Object>)]
    pub effective_config: Option<toml::Table>,
}

impl From<crate::runs::RunView> for RunReply {
    fn from(view: crate::runs::RunView) -> Self {
        let r = view.record;
        Self {
            run_id: r.id,
            status: r.status,
            seed: r.request.seed.unwrap_or(0),
            algo: r.request.algo,
            plant: r.request.plant,
            total_steps: r.total_steps,
            config: r.request.config,
            created: r.created,
            error: r.error,
            progress: view.progress,
            effective_config: None,
        }
    }
}

/// Reply of `GET /v1/runs`.
#[derive(Serialize, ToSchema)]
pub struct RunList {
    /// The runs, oldest first.
    pub runs: Vec<RunReply>,
}

/// Query of `GET /v1/runs`.
#[derive(Deserialize, utoipa::IntoParams)]
#[into_params(parameter_in = Query)]
pub struct RunFilter {
    /// Only the runs with this status.
    pub status: Option<crate::runs::RunStatus>,
}

/// Reply of `GET /v1/runs/{run_id}/curve` as JSON: the in-training evaluations so far.
#[derive(Serialize, ToSchema)]
pub struct RunCurve {
    /// One row per evaluation, by `curve.csv`'s column names (`env_steps`, `episodes`,
    /// `updates`, `eval_return`, `iae`, `ise`, `diverged`, `wall_seconds`, ...).
    #[schema(value_type = Vec<Object>)]
    pub points: Vec<crate::runs::CurveRow>,
}

/// A member that may be absent but not null (so that "present" means the same to the server as
/// to the document's `required`).
fn present<'de, D, T>(deserializer: D) -> Result<Option<T>, D::Error>
where
    D: serde::Deserializer<'de>,
    T: Deserialize<'de>,
{
    T::deserialize(deserializer).map(Some)
}

/// Body of `POST /v1/policies/{run_id}/act`: one observation (`observation`, `time`, and
/// `session`, `reset`), or a batch (`observations`, `times`); the document's `oneOf` says which
/// members go together.
#[derive(Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ActRequest {
    /// One observation (the plant's).
    #[serde(default, deserialize_with = "present")]
    #[schema(nullable = false)]
    pub observation: Option<Vec<f64>>,
    /// A batch of observations, each acted on from a fresh episode's state (1..=4096).
    #[serde(default, deserialize_with = "present")]
    #[schema(nullable = false, min_items = 1, max_items = 4096)]
    pub observations: Option<Vec<Vec<f64>>>,
    /// The episode time of `observation` (default 0; the arm's reference depends on it).
    #[serde(default, deserialize_with = "present")]
    #[schema(nullable = false)]
    pub time: Option<f64>,
    /// The episode times of `observations`, one per row (default all 0).
    #[serde(default, deserialize_with = "present")]
    #[schema(nullable = false)]
    pub times: Option<Vec<f64>>,
    /// A name the client chooses: the policy's state (a filter's estimate, a held subgoal)
    /// carries from one request of the session to the next, as in an episode.
    #[serde(default, deserialize_with = "present")]
    #[schema(nullable = false, min_length = 1, max_length = 128)]
    pub session: Option<String>,
    /// With `session`: start its episode over before acting (when true).
    #[serde(default, deserialize_with = "present")]
    #[schema(nullable = false)]
    pub reset: Option<bool>,
}

/// Most rows of a batch `POST /v1/policies/{run_id}/act`.
pub const MAX_ACT_BATCH: usize = 4096;

/// Reply of `POST /v1/policies/{run_id}/act`: the greedy action(s), in plant units.
#[derive(Serialize, ToSchema)]
#[serde(untagged)]
pub enum ActReply {
    /// For one observation.
    One {
        /// The action.
        action: Vec<f64>,
    },
    /// For a batch, in its order.
    Batch {
        /// The actions.
        actions: Vec<Vec<f64>>,
    },
}

/// Body of `POST /v1/evaluations`: the protocol of `mtlhrl eval` on a controller or a run's
/// trained policy.
#[derive(Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SubmitEvaluation {
    /// Plant id.
    #[schema(value_type = PlantId)]
    pub plant: String,
    /// `reference`, `feedback_lqr`, `computed_torque`, `pd`, `zero`, `random`, or `run:ID` (the
    /// run's policy: its kept best, else its latest checkpoint).
    #[schema(example = "reference")]
    pub controller: String,
    /// Also evaluate this controller (the names of `controller`) on the same seeds: the
    /// report's `paired` then gives IAE, ISE and energy minus its, seed by seed (mean, standard
    /// error, and whether it lies more than 2 standard errors below or above 0). Needs 2 seeds
    /// or more.
    #[serde(default)]
    #[schema(example = "zero")]
    pub against: Option<String>,
    /// Seeds 0..seeds-1 (1..=200; default: the plant file's `eval.seeds`, 20 on the paper's
    /// plants).
    #[serde(default, deserialize_with = "integer")]
    #[schema(minimum = 1, maximum = 200)]
    pub seeds: Option<usize>,
    /// Put the `[plant]` and `[controller]` keys of the plant's training defaults
    /// (`configs/training/PLANT.toml`) on top of its config, under `config`: `reference` is then
    /// the warm-start law that training runs act with (`mtlhrl eval --training-defaults`).
    #[serde(default)]
    pub training_defaults: bool,
    /// Overrides `{"section.key": value}` of `[plant]`, `[controller]` and `[eval]`.
    #[schema(value_type = Option<ConfigOverrides>)]
    pub config: Option<serde_json::Map<String, Value>>,
}

impl From<SubmitEvaluation> for crate::runs::evaluation::EvaluationRequest {
    fn from(body: SubmitEvaluation) -> Self {
        Self {
            plant: body.plant,
            controller: body.controller,
            against: body.against,
            seeds: body.seeds,
            training_defaults: body.training_defaults,
            config: body.config.unwrap_or_default().into_iter().collect(),
        }
    }
}

/// An evaluation job: what was asked, where it stands, and once finished its report.
#[derive(Serialize, ToSchema)]
pub struct EvaluationReply {
    /// The job's id.
    pub evaluation_id: String,
    /// queued, running, finished or failed.
    pub status: crate::runs::RunStatus,
    /// The plant.
    pub plant: String,
    /// The controller, as asked for.
    pub controller: String,
    /// The controller it is compared with, if any.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub against: Option<String>,
    /// Whether the plant's training defaults are under its config.
    pub training_defaults: bool,
    /// Submission time, seconds since the Unix epoch.
    pub created: f64,
    /// A failed job's error.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// A finished job's report: what `mtlhrl eval --format json` prints (`per_seed`, `mean`,
    /// `std`, `diverged`, `config`, ...).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(value_type = Option<Object>)]
    pub result: Option<Value>,
}

impl From<(crate::runs::evaluation::EvaluationRecord, Option<Value>)> for EvaluationReply {
    fn from((record, result): (crate::runs::evaluation::EvaluationRecord, Option<Value>)) -> Self {
        Self {
            evaluation_id: record.id,
            status: record.status,
            plant: record.request.plant,
            controller: record.request.controller,
            against: record.request.against,
            training_defaults: record.request.training_defaults,
            created: record.created,
            error: record.error,
            result,
        }
    }
}

/// Most steps one `POST /v1/envs/{env_id}/live/control` may ask for.
pub const MAX_LIVE_STEPS: u64 = 10_000;
/// The fastest real-time speed a live episode may run at (simulated seconds per wall second).
pub const MAX_LIVE_SPEED: f64 = 1000.0;

/// Body of `POST /v1/envs/{env_id}/live`: what changes in the env's live episode (the first
/// request starts one, paused, in real time, on the reference controller); an absent member is
/// unchanged.
#[derive(Deserialize, ToSchema, Default)]
#[serde(deny_unknown_fields)]
pub struct LiveRequest {
    /// `reference`, `pd`, `zero`, ... (`mtlhrl plants`), or `run:ID` (a training run's latest
    /// checkpoint). A new controller starts the episode over.
    #[serde(default, deserialize_with = "present")]
    #[schema(nullable = false, min_length = 1, max_length = 128)]
    pub controller: Option<String>,
    /// Start the episode over with this seed (the env is reset, the controller too).
    #[serde(default, deserialize_with = "integer")]
    #[schema(value_type = Option<Seed>)]
    pub seed: Option<u64>,
    /// Stepping on its own (true) or waiting.
    #[serde(default, deserialize_with = "present")]
    #[schema(nullable = false)]
    pub playing: Option<bool>,
    /// Simulated seconds per wall second (real time = 1), in (0, 1000].
    #[serde(default, deserialize_with = "present")]
    #[schema(nullable = false, exclusive_minimum = 0.0, maximum = 1000.0)]
    pub speed: Option<f64>,
    /// As fast as the server steps instead (half a core at most); `speed` then waits.
    #[serde(default, deserialize_with = "present")]
    #[schema(nullable = false)]
    pub fastest: Option<bool>,
    /// Added to the controller's action before the plant clips it (the page's sliders): one
    /// per action component, in the plant's units.
    #[serde(default, deserialize_with = "present")]
    #[schema(nullable = false)]
    pub action_offset: Option<Vec<f64>>,
    /// Control steps to take now, after the changes above and before replying (1 to 10 000).
    #[serde(default, deserialize_with = "integer")]
    #[schema(minimum = 1, maximum = 10000)]
    pub steps: Option<u64>,
}

/// One control step of a live episode, as the page draws it.
#[derive(Clone, Debug, Serialize, ToSchema)]
pub struct LiveFrame {
    /// Control steps of the episode so far.
    pub step: usize,
    /// Simulated time, seconds.
    pub time: f64,
    /// The true state (the arm: joint angles, then velocities).
    pub state: Vec<f64>,
    /// The reference at this time, in the state's coordinates.
    pub reference: Vec<f64>,
    /// The true tracking error.
    pub error: Vec<f64>,
    /// The action applied in the step that led here (after clipping); absent at the start.
    pub action: Option<Vec<f64>>,
    /// The step's reward; absent at the start.
    pub reward: Option<f64>,
    /// Whether the disturbance is on.
    pub disturbance_active: bool,
    /// Whether the state diverged (the episode is over).
    pub diverged: bool,
    /// Whether the episode is over (diverged or at its horizon): reset it to go on.
    pub done: bool,
    /// The arm's clearance, when its env reports contacts (`contacts = "report"`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub contacts: Option<crate::plant::ContactReport>,
}

/// A live episode's settings and its latest frame.
#[derive(Clone, Debug, Serialize, ToSchema)]
pub struct LiveReply {
    /// The env it drives.
    pub env_id: String,
    /// Its controller.
    pub controller: String,
    /// Stepping on its own.
    pub playing: bool,
    /// Simulated seconds per wall second.
    pub speed: f64,
    /// As fast as the server steps (`speed` ignored).
    pub fastest: bool,
    /// Added to each action.
    pub action_offset: Vec<f64>,
    /// The latest step.
    pub frame: LiveFrame,
}
