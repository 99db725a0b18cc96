//! The handlers: extract, call the library (physics in `spawn_blocking`), map the result.

use std::sync::Arc;
use std::sync::atomic::Ordering;
use std::time::Instant;

use axum::Json;
use axum::extract::{Path, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use utoipa::ToSchema;

use crate::api::AppState;
use crate::api::error::{ApiError, ApiJson, ErrorReply};
use crate::api::limits::{MAX_MODEL_BATCH, MAX_VECTOR, step_cost_ns, steps_inline};
use crate::api::store::{Env, SessionHandle, lock};
use crate::model::{Evaluation, Points, Quantity};
use crate::plant::vector::{AutoresetMode, SubStep, VectorEnv};
use crate::plant::{self, PLANTS, PlantSpec, Reset, ResetOptions, Step, StepInfo};

/// The OpenAPI tag of the env routes.
const ENVS: &str = "envs";
/// The OpenAPI tag of the plant and model routes.
const PLANTS_TAG: &str = "plants";
/// The OpenAPI tag of health, metrics and the document itself.
const SERVICE: &str = "service";

/// Runs `work` in the blocking pool (physics and model evaluations are CPU work).
async fn blocking<T: Send + 'static>(
    work: impl FnOnce() -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    tokio::task::spawn_blocking(work)
        .await
        .map_err(|_| ApiError::internal())?
}

/// Runs `work` on a session, touching its idle clock. A single env at the default configs steps
/// in microseconds (30 at most, the arm), so it runs inline and saves the blocking pool's
/// hand-off; a vector env, a single env whose nominal step is costly, or a session another
/// request holds right now, goes to the blocking pool.
async fn with_session<T: Send + 'static>(
    session: SessionHandle,
    work: impl FnOnce(&mut Env) -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    if let Ok(mut guard) = session.try_lock()
        && matches!(guard.env, Env::Single(_))
        && steps_inline(guard.step_cost_ns)
    {
        guard.last_used = Instant::now();
        return work(&mut guard.env);
    }
    blocking(move || {
        let mut guard = lock(&session);
        guard.last_used = Instant::now();
        work(&mut guard.env)
    })
    .await
}

/// Deserializes an optional non-negative integer as JSON Schema counts integers: `4095` and
/// `4095.0` alike (a float with no fractional part within the type's range).
fn integer<'de, D, T>(deserializer: D) -> Result<Option<T>, D::Error>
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
    status: &'static str,
    /// The server's version.
    version: &'static str,
    /// Live envs (a vector env counts once).
    envs: usize,
    /// Live plants (a vector env of n counts n).
    plants: usize,
}

/// `GET /v1/health`.
#[utoipa::path(get, path = "/v1/health", tag = SERVICE,
    responses((status = 200, description = "The service is up", body = Health)))]
pub async fn health(State(state): State<AppState>) -> Json<Health> {
    Json(Health {
        status: "ok",
        version: env!("CARGO_PKG_VERSION"),
        envs: state.store.len(),
        plants: state.store.live_plants(),
    })
}

/// Reply of `GET /v1/plants`.
#[derive(Serialize, ToSchema)]
pub struct PlantList {
    /// Every plant's spec at its default config.
    plants: Vec<PlantSpec>,
}

/// `GET /v1/plants`.
#[utoipa::path(get, path = "/v1/plants", tag = PLANTS_TAG, security(("bearer" = [])),
    responses(
        (status = 200, description = "The plants this server runs", body = PlantList),
        (status = 401, description = "Missing or wrong bearer token", body = ErrorReply),
    ))]
pub async fn plants() -> Result<Json<PlantList>, ApiError> {
    Ok(Json(PlantList {
        plants: plant::default_specs()?,
    }))
}

/// Dimensions of a plant's error-state SDE.
#[derive(Serialize, ToSchema)]
pub struct ModelDims {
    /// Dimension of the error state e.
    state_dim: usize,
    /// Dimension of the action u.
    action_dim: usize,
    /// Dimension of the Brownian motion (columns of the diffusion).
    noise_dim: usize,
}

/// Reply of `GET /v1/plants/{plant}`.
#[derive(Serialize, ToSchema)]
pub struct PlantDetail {
    /// The spec at the default config.
    spec: PlantSpec,
    /// The default `[plant]` config, every key filled in.
    #[schema(value_type = Object)]
    config: toml::Table,
    /// The model's dimensions.
    model: ModelDims,
}

/// `GET /v1/plants/{plant}`: the spec, the default config, and the model's dimensions.
#[utoipa::path(get, path = "/v1/plants/{plant}", tag = PLANTS_TAG, security(("bearer" = [])),
    params(("plant" = PlantId, Path, description = "Plant id")),
    responses(
        (status = 200, description = "The plant", body = PlantDetail),
        (status = 401, description = "Missing or wrong bearer token", body = ErrorReply),
        (status = 404, description = "Unknown plant (`unknown_plant`)", body = ErrorReply),
    ))]
pub async fn plant_spec(Path(id): Path<String>) -> Result<Json<PlantDetail>, ApiError> {
    let plant = plant::build_plant(&id, &toml::Table::new())?;
    let model = plant.dynamics();
    Ok(Json(PlantDetail {
        spec: plant.spec().clone(),
        config: plant::effective_config(&id, &toml::Table::new())?,
        model: ModelDims {
            state_dim: model.state_dim(),
            action_dim: model.action_dim(),
            noise_dim: model.noise_dim(),
        },
    }))
}

/// Body of `POST /v1/envs`.
#[derive(Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct CreateEnv {
    /// Plant id.
    #[schema(value_type = PlantId)]
    plant: String,
    /// When given, the env is reset with it at once and the reply carries the first observation.
    #[serde(default, deserialize_with = "integer")]
    #[schema(value_type = Option<Seed>)]
    seed: Option<u64>,
    /// When given, a vector env of this many sub-envs (1..=4096); sub-env i is seeded seed + i.
    #[serde(default, deserialize_with = "integer")]
    #[schema(minimum = 1, maximum = 4096)]
    num_envs: Option<usize>,
    /// Vector envs only: when ended sub-envs restart (default `next_step`).
    autoreset_mode: Option<AutoresetMode>,
    /// Overrides of the plant's config (the `[plant]` keys of its config file).
    #[schema(value_type = Option<Object>)]
    config: Option<serde_json::Map<String, Value>>,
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
    Single(StepInfo),
    /// A vector env's infos, in sub-env order.
    Vector(Vec<StepInfo>),
}

/// Reply of a reset: a single env's `Reset`, or a vector env's reset sub-envs.
#[derive(Serialize, ToSchema)]
pub struct ResetReply {
    /// First observation(s).
    observation: EnvVectors,
    /// Info(s) at time zero.
    info: Infos,
    /// Vector envs: the sub-envs that were reset, in the order of `observation`.
    #[serde(skip_serializing_if = "Option::is_none")]
    indices: Option<Vec<usize>>,
}

impl From<Reset> for ResetReply {
    fn from(reset: Reset) -> Self {
        Self {
            observation: EnvVectors::Single(reset.observation),
            info: Infos::Single(reset.info),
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
    env_id: String,
    /// The plant's spec at the env's config.
    spec: PlantSpec,
    /// Vector envs: the number of sub-envs (`null` for a single env).
    num_envs: Option<usize>,
    /// Vector envs: the autoreset mode (`null` for a single env).
    autoreset_mode: Option<AutoresetMode>,
    /// With a seed: the first observation(s), as a reset replies.
    #[serde(skip_serializing_if = "Option::is_none")]
    observation: Option<EnvVectors>,
    /// With a seed: the info(s) at time zero.
    #[serde(skip_serializing_if = "Option::is_none")]
    info: Option<Infos>,
    /// With a seed and a vector env: the sub-envs reset (all of them).
    #[serde(skip_serializing_if = "Option::is_none")]
    indices: Option<Vec<usize>>,
}

/// `POST /v1/envs`.
#[utoipa::path(post, path = "/v1/envs", tag = ENVS, security(("bearer" = [])),
    request_body = CreateEnv,
    responses(
        (status = 201, description = "The env; with a seed, reset and its first observation", body = Created,
            links(
                ("reset" = (operation_id = "reset_env", parameters(("env_id" = "$response.body#/env_id")),
                    description = "Reset the new env")),
                ("step" = (operation_id = "step_env", parameters(("env_id" = "$response.body#/env_id")),
                    description = "Step the new env (after a reset)")),
                ("state" = (operation_id = "env_state", parameters(("env_id" = "$response.body#/env_id")),
                    description = "The new env's true state")),
                ("delete" = (operation_id = "delete_env", parameters(("env_id" = "$response.body#/env_id")),
                    description = "Delete the new env")),
            )),
        (status = 400, description = "Malformed JSON (`malformed_json`)", body = ErrorReply),
        (status = 401, description = "Missing or wrong bearer token", body = ErrorReply),
        (status = 404, description = "Unknown plant (`unknown_plant`)", body = ErrorReply),
        (status = 413, description = "Body over the size limit (`too_large`)", body = ErrorReply),
        (status = 415, description = "Not `application/json` (`content_type`)", body = ErrorReply),
        (status = 422, description = "Bad body or config (`invalid_body`, `invalid_config`)", body = ErrorReply),
        (status = 429, description = "The plant limit is reached (`too_many_envs`)", body = ErrorReply),
    ))]
pub async fn create_env(
    State(state): State<AppState>,
    ApiJson(body): ApiJson<CreateEnv>,
) -> Result<Response, ApiError> {
    let entry = plant::entry(&body.plant)?;
    let config = state.limits.config(entry, body.config)?;
    if body.num_envs.is_none() && body.autoreset_mode.is_some() {
        return Err(ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_body",
            "autoreset_mode needs num_envs (a vector env)",
        ));
    }
    let n = body.num_envs.unwrap_or(1);
    if !(1..=MAX_VECTOR).contains(&n) {
        return Err(ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_body",
            format!("num_envs must be in 1..={MAX_VECTOR}"),
        ));
    }
    let (seed, vector, mode) = (
        body.seed,
        body.num_envs.is_some(),
        body.autoreset_mode.unwrap_or_default(),
    );
    let limits = state.limits.clone();
    let built = blocking(move || -> Result<(Env, f64, Option<ResetReply>), ApiError> {
        let build = || (entry.build)(&config.table).map_err(|e| config.in_client_terms(e.into()));
        // One plant first: its spec says whether n of them fit the limits before n are built.
        let first = build()?;
        limits.check_env(entry, first.spec(), n)?;
        let cost = step_cost_ns(entry, first.spec(), n);
        if !vector {
            let mut plant = first;
            let reply = match seed {
                Some(seed) => Some(plant.reset(Some(seed), &ResetOptions::default())?.into()),
                None => None,
            };
            return Ok((Env::Single(plant), cost, reply));
        }
        let plants = std::iter::once(Ok(first))
            .chain((1..n).map(|_| build()))
            .collect::<Result<Vec<_>, _>>()?;
        let mut vector = VectorEnv::new(plants, mode)?;
        let reply = match seed {
            Some(seed) => Some(
                vector
                    .reset(Some(seed), &ResetOptions::default(), None)?
                    .into(),
            ),
            None => None,
        };
        Ok((Env::Vector(vector), cost, reply))
    })
    .await?;
    let (env, step_cost_ns, first) = built;
    let (spec, num_envs, autoreset_mode) = match &env {
        Env::Single(p) => (p.spec().clone(), None, None),
        Env::Vector(v) => (v.spec().clone(), Some(v.len()), Some(v.mode())),
    };
    let env_id = state.store.insert(env, step_cost_ns)?;
    let (observation, info, indices) = match first {
        Some(first) => (Some(first.observation), Some(first.info), first.indices),
        None => (None, None, None),
    };
    let reply = Created {
        env_id,
        spec,
        num_envs,
        autoreset_mode,
        observation,
        info,
        indices,
    };
    Ok((StatusCode::CREATED, Json(reply)).into_response())
}

/// Options of a reset.
#[derive(Deserialize, Default, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ApiResetOptions {
    /// Start from this true state instead of the configured initial state.
    initial_state: Option<Vec<f64>>,
    /// Vector envs: which sub-envs to reset (all when absent).
    reset_mask: Option<Vec<bool>>,
}

/// Body of `POST /v1/envs/{id}/reset`.
#[derive(Deserialize, Default, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ResetBody {
    /// Reseeds every noise stream (sub-env i of a vector env: seed + i); without it the streams
    /// continue.
    #[serde(default, deserialize_with = "integer")]
    #[schema(value_type = Option<Seed>)]
    seed: Option<u64>,
    /// Reset options.
    options: Option<ApiResetOptions>,
}

/// The env-id path parameter.
#[derive(Deserialize, utoipa::IntoParams)]
#[into_params(parameter_in = Path)]
pub struct EnvId {
    /// The id `POST /v1/envs` returned.
    env_id: String,
}

/// `POST /v1/envs/{id}/reset`.
#[utoipa::path(post, path = "/v1/envs/{env_id}/reset", tag = ENVS, security(("bearer" = [])),
    params(EnvId), request_body = ResetBody,
    responses(
        (status = 200, description = "The first observation and info", body = ResetReply),
        (status = 400, description = "Malformed JSON (`malformed_json`)", body = ErrorReply),
        (status = 401, description = "Missing or wrong bearer token", body = ErrorReply),
        (status = 404, description = "Unknown env (`unknown_env`)", body = ErrorReply),
        (status = 413, description = "Body over the size limit (`too_large`)", body = ErrorReply),
        (status = 415, description = "Not `application/json` (`content_type`)", body = ErrorReply),
        (status = 422, description = "Bad body: wrong shape or non-finite initial state, a reset mask on a single env (`invalid_body`, `wrong_shape`, `non_finite`)", body = ErrorReply),
    ))]
pub async fn reset_env(
    State(state): State<AppState>,
    Path(EnvId { env_id: id }): Path<EnvId>,
    ApiJson(body): ApiJson<ResetBody>,
) -> Result<Json<ResetReply>, ApiError> {
    let session = state.store.get(&id)?;
    let options = body.options.unwrap_or_default();
    let plant_options = ResetOptions {
        initial_state: options.initial_state,
    };
    let reply = with_session(session, move |env| match env {
        Env::Single(plant) => {
            if options.reset_mask.is_some() {
                return Err(ApiError::new(
                    StatusCode::UNPROCESSABLE_ENTITY,
                    "invalid_body",
                    "reset_mask applies to vector envs",
                ));
            }
            Ok(plant.reset(body.seed, &plant_options)?.into())
        }
        Env::Vector(vector) => Ok(vector
            .reset(body.seed, &plant_options, options.reset_mask.as_deref())?
            .into()),
    })
    .await?;
    Ok(Json(reply))
}

/// Body of `POST /v1/envs/{id}/step`.
#[derive(Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct StepBody {
    /// The action: an array of numbers, or for a vector env one such array per sub-env. Kept
    /// raw and parsed once the env's kind (single or vector) says into what.
    #[schema(value_type = EnvVectors)]
    action: Box<serde_json::value::RawValue>,
}

fn parse_action<T: serde::de::DeserializeOwned>(
    action: &serde_json::value::RawValue,
    want: &str,
) -> Result<T, ApiError> {
    serde_json::from_str(action.get()).map_err(|e| {
        // JSON has no NaN or infinity; a literal beyond f64's range (1e999) is how one arrives.
        let code = if e.to_string().contains("out of range") {
            "non_finite"
        } else {
            "wrong_shape"
        };
        ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            code,
            format!("action must be {want}: {e}"),
        )
    })
}

/// `POST /v1/envs/{id}/step`.
#[utoipa::path(post, path = "/v1/envs/{env_id}/step", tag = ENVS, security(("bearer" = [])),
    params(EnvId), request_body = StepBody,
    responses(
        (status = 200, description = "The transition", body = StepReply),
        (status = 400, description = "Malformed JSON (`malformed_json`)", body = ErrorReply),
        (status = 401, description = "Missing or wrong bearer token", body = ErrorReply),
        (status = 404, description = "Unknown env (`unknown_env`)", body = ErrorReply),
        (status = 409, description = "The episode ended or never began: reset first (`needs_reset`)", body = ErrorReply),
        (status = 413, description = "Body over the size limit (`too_large`)", body = ErrorReply),
        (status = 415, description = "Not `application/json` (`content_type`)", body = ErrorReply),
        (status = 422, description = "Wrong action length, a non-finite or (with `action_bounds = \"reject\"`) out-of-bounds component (`wrong_shape`, `non_finite`, `out_of_bounds`, `invalid_body`)", body = ErrorReply),
    ))]
pub async fn step_env(
    State(state): State<AppState>,
    Path(EnvId { env_id: id }): Path<EnvId>,
    ApiJson(body): ApiJson<StepBody>,
) -> Result<Response, ApiError> {
    let session = state.store.get(&id)?;
    let metrics = state.metrics.clone();
    // Replies are serialized straight from the step structs (no intermediate JSON tree): the
    // step route is the hot path.
    let bytes = with_session(session, move |env| match env {
        Env::Single(plant) => {
            let action: Vec<f64> = parse_action(&body.action, "an array of numbers")?;
            let step = plant.step(&action)?;
            metrics.env_steps.fetch_add(1, Ordering::Relaxed);
            json_bytes(&StepReply::Single(step), REPLY_BYTES_PER_ENV)
        }
        Env::Vector(vector) => {
            let actions: Vec<Vec<f64>> =
                parse_action(&body.action, "an array of num_envs arrays of numbers")?;
            let steps = vector.step(&actions)?;
            metrics
                .env_steps
                .fetch_add(steps.len() as u64, Ordering::Relaxed);
            json_bytes(
                &StepReply::Vector(steps.into()),
                REPLY_BYTES_PER_ENV * actions.len(),
            )
        }
    })
    .await?;
    Ok((
        [(axum::http::header::CONTENT_TYPE, "application/json")],
        bytes,
    )
        .into_response())
}

/// About the size of one env's part of a step reply (hyperchaos8d: 743 bytes). Sizing the
/// buffer up front saves the copies of growing it: a 256-env reply is ~190 kB.
const REPLY_BYTES_PER_ENV: usize = 1024;

fn json_bytes<T: serde::Serialize>(value: &T, capacity: usize) -> Result<Vec<u8>, ApiError> {
    let mut bytes = Vec::with_capacity(capacity);
    serde_json::to_writer(&mut bytes, value)
        .map_err(|e| ApiError::new(StatusCode::INTERNAL_SERVER_ERROR, "internal", e.to_string()))?;
    Ok(bytes)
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
    observation: Vec<Vec<f64>>,
    /// Rewards (0 for a `next_step` reset step).
    reward: Vec<f64>,
    /// Whether each episode diverged in this step.
    terminated: Vec<bool>,
    /// Whether each episode reached its horizon in this step.
    truncated: Vec<bool>,
    /// Infos.
    info: Vec<VectorInfo>,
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
            reply.info.push(VectorInfo {
                info: step.info,
                autoreset: step.autoreset,
                final_observation: step.final_observation,
                final_info: step.final_info,
            });
        }
        reply
    }
}

/// One sub-env's info in a vector step: its `StepInfo`, whether it was reset automatically, and
/// in `same_step` mode the episode's final observation and info.
#[derive(Serialize, ToSchema)]
pub struct VectorInfo {
    /// The sub-env's info.
    #[serde(flatten)]
    info: StepInfo,
    /// This step was an automatic reset.
    autoreset: bool,
    /// `same_step`: the observation the episode ended with.
    #[serde(skip_serializing_if = "Option::is_none")]
    final_observation: Option<Vec<f64>>,
    /// `same_step`: the info the episode ended with.
    #[serde(skip_serializing_if = "Option::is_none")]
    final_info: Option<StepInfo>,
}

/// Reply of `GET /v1/envs/{id}/state`.
#[derive(Serialize, ToSchema)]
#[serde(untagged)]
pub enum StateReply {
    /// A single env's current info.
    Single(StepInfo),
    /// A vector env's current infos, in sub-env order.
    Vector {
        /// One info per sub-env.
        envs: Vec<StepInfo>,
    },
}

/// `GET /v1/envs/{id}/state`: true state, reference, error, time.
#[utoipa::path(get, path = "/v1/envs/{env_id}/state", tag = ENVS, security(("bearer" = [])),
    params(EnvId),
    responses(
        (status = 200, description = "True state, reference, error and time", body = StateReply),
        (status = 401, description = "Missing or wrong bearer token", body = ErrorReply),
        (status = 404, description = "Unknown env (`unknown_env`)", body = ErrorReply),
        (status = 409, description = "Never reset (`needs_reset`)", body = ErrorReply),
    ))]
pub async fn env_state(
    State(state): State<AppState>,
    Path(EnvId { env_id: id }): Path<EnvId>,
) -> Result<Json<StateReply>, ApiError> {
    let session = state.store.get(&id)?;
    let reply = with_session(session, |env| match env {
        Env::Single(plant) => Ok(StateReply::Single(plant.info()?)),
        Env::Vector(vector) => Ok(StateReply::Vector {
            envs: vector.infos()?,
        }),
    })
    .await?;
    Ok(Json(reply))
}

/// `DELETE /v1/envs/{id}`.
#[utoipa::path(delete, path = "/v1/envs/{env_id}", tag = ENVS, security(("bearer" = [])),
    params(EnvId),
    responses(
        (status = 204, description = "Deleted"),
        (status = 401, description = "Missing or wrong bearer token", body = ErrorReply),
        (status = 404, description = "Unknown env (`unknown_env`)", body = ErrorReply),
    ))]
pub async fn delete_env(
    State(state): State<AppState>,
    Path(EnvId { env_id: id }): Path<EnvId>,
) -> Result<StatusCode, ApiError> {
    state.store.remove(&id)?;
    Ok(StatusCode::NO_CONTENT)
}

/// Body of `POST /v1/plants/{plant}/model`.
#[derive(Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ModelQuery {
    /// Error states e, one per point (1..=4096 points).
    #[schema(min_items = 1, max_items = 4096)]
    states: Vec<Vec<f64>>,
    /// Actions u, one per point.
    #[schema(min_items = 1, max_items = 4096)]
    actions: Vec<Vec<f64>>,
    /// Times, one per point (0 when absent).
    #[schema(min_items = 1, max_items = 4096)]
    t: Option<Vec<f64>>,
    /// What to evaluate (default drift, diffusion and jacobians).
    quantities: Option<Vec<Quantity>>,
    /// Overrides of the plant's config, as in `POST /v1/envs`.
    #[schema(value_type = Option<Object>)]
    config: Option<serde_json::Map<String, Value>>,
}

/// A matrix, as its rows.
#[derive(Serialize, ToSchema)]
#[serde(transparent)]
pub struct Matrix(Vec<Vec<f64>>);

/// The Jacobians of the drift at each point.
#[derive(Serialize, ToSchema, Default)]
pub struct Jacobians {
    /// df/de, n x n per point.
    state: Vec<Matrix>,
    /// df/du, n x m per point.
    action: Vec<Matrix>,
}

/// Reply of a model query: the asked quantities, one entry per point.
#[derive(Serialize, ToSchema, Default)]
pub struct ModelReply {
    /// f(t, e, u) per point.
    #[serde(skip_serializing_if = "Option::is_none")]
    drift: Option<Vec<Vec<f64>>>,
    /// sigma(t, e, u) per point.
    #[serde(skip_serializing_if = "Option::is_none")]
    diffusion: Option<Vec<Matrix>>,
    /// df/de and df/du per point.
    #[serde(skip_serializing_if = "Option::is_none")]
    jacobians: Option<Jacobians>,
    /// df/du per point, in closed form.
    #[serde(skip_serializing_if = "Option::is_none")]
    input_matrix: Option<Vec<Matrix>>,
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
            input_matrix: evaluation.input_matrix.map(|m| m.iter().map(rows).collect()),
        }
    }
}

/// `POST /v1/plants/{plant}/model`: drift, diffusion and Jacobians of the error-state SDE at a
/// batch of (state, action, time) points.
#[utoipa::path(post, path = "/v1/plants/{plant}/model", tag = PLANTS_TAG, security(("bearer" = [])),
    params(("plant" = PlantId, Path, description = "Plant id")), request_body = ModelQuery,
    responses(
        (status = 200, description = "The quantities at every point", body = ModelReply),
        (status = 400, description = "Malformed JSON (`malformed_json`)", body = ErrorReply),
        (status = 401, description = "Missing or wrong bearer token", body = ErrorReply),
        (status = 404, description = "Unknown plant (`unknown_plant`)", body = ErrorReply),
        (status = 413, description = "Body over the size limit (`too_large`)", body = ErrorReply),
        (status = 415, description = "Not `application/json` (`content_type`)", body = ErrorReply),
        (status = 422, description = "Wrong shapes, non-finite values, an unknown quantity or a bad config (`wrong_shape`, `non_finite`, `invalid_body`, `invalid_config`)", body = ErrorReply),
    ))]
pub async fn model_query(
    State(state): State<AppState>,
    Path(id): Path<String>,
    ApiJson(query): ApiJson<ModelQuery>,
) -> Result<Json<ModelReply>, ApiError> {
    let entry = plant::entry(&id)?;
    let config = state.limits.config(entry, query.config)?;
    let n = query.states.len();
    if !(1..=MAX_MODEL_BATCH).contains(&n) {
        return Err(ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "wrong_shape",
            format!("states must hold 1..={MAX_MODEL_BATCH} points"),
        ));
    }
    let times = query.t.unwrap_or_else(|| vec![0.0; n]);
    Points::new(&times, &query.states, &query.actions)?;
    let quantities: Arc<[Quantity]> = query
        .quantities
        .unwrap_or_else(|| vec![Quantity::Drift, Quantity::Diffusion, Quantity::Jacobians])
        .into();
    let batch = Arc::new((times, query.states, query.actions));
    let models = state.models.clone();
    let model = blocking(move || {
        models
            .get(entry.id, &config.table)
            .map_err(|e| config.in_client_terms(e.into()))
    })
    .await?;
    // The batch in slices of the work budget, each its own blocking task: no request holds a
    // blocking thread longer than a budget's worth of model evaluations.
    let slice = state.limits.model_slice(entry);
    let mut evaluation = Evaluation::default();
    for start in (0..n).step_by(slice) {
        let (batch, model, quantities) = (batch.clone(), model.clone(), quantities.clone());
        let part = blocking(move || {
            let (times, states, actions) = &*batch;
            let points = Points::new(times, states, actions)?;
            Ok(points
                .slice(start..(start + slice).min(n))
                .evaluate(model.as_ref(), &quantities)?)
        })
        .await?;
        evaluation.extend(part);
    }
    Ok(Json(evaluation.into()))
}

/// `GET /metrics`: Prometheus text.
#[utoipa::path(get, path = "/metrics", tag = SERVICE, security(("bearer" = [])),
    responses(
        (status = 200, description = "Requests and latency by route, live envs, env steps", body = String, content_type = "text/plain"),
        (status = 401, description = "Missing or wrong bearer token", body = ErrorReply),
    ))]
pub async fn metrics(State(state): State<AppState>) -> Response {
    let text = state
        .metrics
        .render(state.store.len(), state.store.live_plants());
    (
        [(
            axum::http::header::CONTENT_TYPE,
            "text/plain; version=0.0.4",
        )],
        text,
    )
        .into_response()
}

/// `GET /openapi.json`: this service's OpenAPI document, generated from the handlers.
#[utoipa::path(get, path = "/openapi.json", tag = SERVICE,
    responses((status = 200, description = "The OpenAPI 3.1 document", body = Object)))]
pub async fn openapi_document(
    axum::Extension(document): axum::Extension<OpenApiDocument>,
) -> Response {
    (
        [(axum::http::header::CONTENT_TYPE, "application/json")],
        document.0.to_string(),
    )
        .into_response()
}

/// The OpenAPI document, serialized once when the router is built.
#[derive(Clone)]
pub struct OpenApiDocument(pub std::sync::Arc<str>);

/// Any other path: a JSON 404.
pub async fn not_found() -> ApiError {
    ApiError::new(
        StatusCode::NOT_FOUND,
        "not_found",
        "no such route (see /v1/health, /v1/plants, /v1/envs)",
    )
}
