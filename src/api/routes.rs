//! The handlers: extract, call the library (physics in `spawn_blocking`), map the result.

use std::sync::atomic::Ordering;
use std::time::Instant;

use axum::Json;
use axum::extract::{Path, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use serde::Deserialize;
use serde_json::{Value, json};

use crate::api::AppState;
use crate::api::error::{ApiError, ApiJson};
use crate::api::store::{Env, SessionHandle, lock};
use crate::plant::vector::{AutoresetMode, VectorEnv};
use crate::plant::{self, PLANTS, Plant, ResetOptions};

/// Most sub-envs in one vector env.
pub const MAX_VECTOR: usize = 4096;
/// Most points in one model query.
pub const MAX_MODEL_BATCH: usize = 4096;

fn to_json<T: serde::Serialize>(value: &T) -> Result<Value, ApiError> {
    serde_json::to_value(value)
        .map_err(|e| ApiError::new(StatusCode::INTERNAL_SERVER_ERROR, "internal", e.to_string()))
}

/// Runs `work` in the blocking pool (physics and model evaluations are CPU work).
async fn blocking<T: Send + 'static>(
    work: impl FnOnce() -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    tokio::task::spawn_blocking(work).await.map_err(|_| {
        ApiError::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            "internal",
            "internal error",
        )
    })?
}

/// Runs `work` on a session, touching its idle clock. A single env steps in microseconds (30 at
/// most, the arm), so it runs inline and saves the blocking pool's hand-off; a vector env, or a
/// session another request holds right now, goes to the blocking pool.
async fn with_session<T: Send + 'static>(
    session: SessionHandle,
    work: impl FnOnce(&mut Env) -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    if let Ok(mut guard) = session.try_lock()
        && matches!(guard.env, Env::Single(_))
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

fn json_config(config: Option<serde_json::Map<String, Value>>) -> Result<toml::Table, ApiError> {
    let Some(config) = config else {
        return Ok(toml::Table::new());
    };
    toml::Table::deserialize(Value::Object(config)).map_err(|e| {
        ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_config",
            format!("config: {e}"),
        )
    })
}

fn build(plant_id: &str, config: &toml::Table) -> Result<Box<dyn Plant>, ApiError> {
    Ok(plant::build_plant(plant_id, config)?)
}

/// `GET /v1/health`.
pub async fn health(State(state): State<AppState>) -> Json<Value> {
    Json(
        json!({"status": "ok", "version": env!("CARGO_PKG_VERSION"), "envs": state.store.len(), "plants": state.store.live_plants()}),
    )
}

/// `GET /v1/plants`.
pub async fn plants() -> Result<Json<Value>, ApiError> {
    let specs = PLANTS
        .iter()
        .map(|(id, _)| build(id, &toml::Table::new()).map(|p| p.spec().clone()))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Json(json!({"plants": to_json(&specs)?})))
}

/// `GET /v1/plants/{plant}`: the spec, the default config, and the model's dimensions.
pub async fn plant_spec(Path(id): Path<String>) -> Result<Json<Value>, ApiError> {
    let plant = build(&id, &toml::Table::new())?;
    let defaults = plant::effective_config(&id, &toml::Table::new())?;
    let model = plant.dynamics();
    let dims = json!({"state_dim": model.state_dim(), "action_dim": model.action_dim(), "noise_dim": model.noise_dim()});
    Ok(Json(
        json!({"spec": to_json(plant.spec())?, "config": to_json(&defaults)?, "model": dims}),
    ))
}

/// Body of `POST /v1/envs`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CreateEnv {
    plant: String,
    /// When given, the env is reset with it at once and the reply carries the first observation.
    seed: Option<u64>,
    /// When given, a vector env of this many sub-envs.
    num_envs: Option<usize>,
    autoreset_mode: Option<AutoresetMode>,
    /// Overrides of the plant's config (the `[plant]` keys).
    config: Option<serde_json::Map<String, Value>>,
}

/// `POST /v1/envs`.
pub async fn create_env(
    State(state): State<AppState>,
    ApiJson(body): ApiJson<CreateEnv>,
) -> Result<Response, ApiError> {
    let config = json_config(body.config)?;
    if body.num_envs.is_none() && body.autoreset_mode.is_some() {
        return Err(ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_body",
            "autoreset_mode needs num_envs (a vector env)",
        ));
    }
    let (plant_id, seed, num_envs, mode) = (
        body.plant,
        body.seed,
        body.num_envs,
        body.autoreset_mode.unwrap_or_default(),
    );
    let (env, first) = blocking(move || -> Result<(Env, Value), ApiError> {
        match num_envs {
            None => {
                let mut plant = build(&plant_id, &config)?;
                let first = match seed {
                    Some(seed) => to_json(&plant.reset(Some(seed), &ResetOptions::default())?)?,
                    None => Value::Null,
                };
                Ok((Env::Single(plant), first))
            }
            Some(n) if n == 0 || n > MAX_VECTOR => Err(ApiError::new(
                StatusCode::UNPROCESSABLE_ENTITY,
                "invalid_body",
                format!("num_envs must be in 1..={MAX_VECTOR}"),
            )),
            Some(n) => {
                let plants = (0..n)
                    .map(|_| build(&plant_id, &config))
                    .collect::<Result<Vec<_>, _>>()?;
                let mut vector = VectorEnv::new(plants, mode)?;
                let first = match seed {
                    Some(seed) => vector_reset_reply(vector.reset(
                        Some(seed),
                        &ResetOptions::default(),
                        None,
                    )?),
                    None => Value::Null,
                };
                Ok((Env::Vector(vector), first))
            }
        }
    })
    .await?;
    let spec = match &env {
        Env::Single(p) => to_json(p.spec())?,
        Env::Vector(v) => to_json(v.spec())?,
    };
    let (num_envs, mode) = match &env {
        Env::Single(_) => (Value::Null, Value::Null),
        Env::Vector(v) => (json!(v.len()), to_json(&v.mode())?),
    };
    let id = state.store.insert(env)?;
    let mut reply =
        json!({"env_id": id, "spec": spec, "num_envs": num_envs, "autoreset_mode": mode});
    if let (Value::Object(first), Value::Object(reply)) = (first, &mut reply) {
        reply.extend(first);
    }
    Ok((StatusCode::CREATED, Json(reply)).into_response())
}

fn vector_reset_reply(resets: Vec<(usize, Vec<f64>, plant::StepInfo)>) -> Value {
    let indices: Vec<usize> = resets.iter().map(|r| r.0).collect();
    let observations: Vec<&Vec<f64>> = resets.iter().map(|r| &r.1).collect();
    let infos: Vec<&plant::StepInfo> = resets.iter().map(|r| &r.2).collect();
    json!({"observation": observations, "info": infos, "indices": indices})
}

/// Options of a reset.
#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct ApiResetOptions {
    initial_state: Option<Vec<f64>>,
    /// Vector envs: which sub-envs to reset (all when absent).
    reset_mask: Option<Vec<bool>>,
}

/// Body of `POST /v1/envs/{id}/reset`.
#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct ResetBody {
    seed: Option<u64>,
    options: Option<ApiResetOptions>,
}

/// `POST /v1/envs/{id}/reset`.
pub async fn reset_env(
    State(state): State<AppState>,
    Path(id): Path<String>,
    ApiJson(body): ApiJson<ResetBody>,
) -> Result<Json<Value>, ApiError> {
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
            to_json(&plant.reset(body.seed, &plant_options)?)
        }
        Env::Vector(vector) => Ok(vector_reset_reply(vector.reset(
            body.seed,
            &plant_options,
            options.reset_mask.as_deref(),
        )?)),
    })
    .await?;
    Ok(Json(reply))
}

/// Body of `POST /v1/envs/{id}/step`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StepBody {
    /// Kept raw and parsed once the env's kind (single or vector) says into what.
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
pub async fn step_env(
    State(state): State<AppState>,
    Path(id): Path<String>,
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
            json_bytes(&step)
        }
        Env::Vector(vector) => {
            let actions: Vec<Vec<f64>> =
                parse_action(&body.action, "an array of num_envs arrays of numbers")?;
            let steps = vector.step(&actions)?;
            metrics
                .env_steps
                .fetch_add(steps.len() as u64, Ordering::Relaxed);
            json_bytes(&VectorStepReply {
                observation: steps.iter().map(|s| s.observation.as_slice()).collect(),
                reward: steps.iter().map(|s| s.reward).collect(),
                terminated: steps.iter().map(|s| s.terminated).collect(),
                truncated: steps.iter().map(|s| s.truncated).collect(),
                info: steps
                    .iter()
                    .map(|s| VectorInfo {
                        info: &s.info,
                        autoreset: s.autoreset,
                        final_observation: s.final_observation.as_deref(),
                        final_info: s.final_info.as_ref(),
                    })
                    .collect(),
            })
        }
    })
    .await?;
    Ok((
        [(axum::http::header::CONTENT_TYPE, "application/json")],
        bytes,
    )
        .into_response())
}

fn json_bytes<T: serde::Serialize>(value: &T) -> Result<Vec<u8>, ApiError> {
    serde_json::to_vec(value)
        .map_err(|e| ApiError::new(StatusCode::INTERNAL_SERVER_ERROR, "internal", e.to_string()))
}

/// The reply of a vector step: one column per field.
#[derive(serde::Serialize)]
struct VectorStepReply<'a> {
    observation: Vec<&'a [f64]>,
    reward: Vec<f64>,
    terminated: Vec<bool>,
    truncated: Vec<bool>,
    info: Vec<VectorInfo<'a>>,
}

/// One sub-env's info in a vector step: its `StepInfo`, whether it was reset automatically, and
/// in `same_step` mode the episode's final observation and info.
#[derive(serde::Serialize)]
struct VectorInfo<'a> {
    #[serde(flatten)]
    info: &'a plant::StepInfo,
    autoreset: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    final_observation: Option<&'a [f64]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    final_info: Option<&'a plant::StepInfo>,
}

/// `GET /v1/envs/{id}/state`: true state, reference, error, time.
pub async fn env_state(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<Json<Value>, ApiError> {
    let session = state.store.get(&id)?;
    let reply = with_session(session, |env| match env {
        Env::Single(plant) => to_json(&plant.info()?),
        Env::Vector(vector) => Ok(json!({"envs": to_json(&vector.infos()?)?})),
    })
    .await?;
    Ok(Json(reply))
}

/// `DELETE /v1/envs/{id}`.
pub async fn delete_env(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<StatusCode, ApiError> {
    state.store.remove(&id)?;
    Ok(StatusCode::NO_CONTENT)
}

/// Body of `POST /v1/plants/{plant}/model`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelQuery {
    states: Vec<Vec<f64>>,
    actions: Vec<Vec<f64>>,
    t: Option<Vec<f64>>,
    quantities: Option<Vec<String>>,
    config: Option<serde_json::Map<String, Value>>,
}

/// `POST /v1/plants/{plant}/model`: drift, diffusion and Jacobians of the error-state SDE at a
/// batch of (state, action, time) points.
pub async fn model_query(
    State(state): State<AppState>,
    Path(id): Path<String>,
    ApiJson(query): ApiJson<ModelQuery>,
) -> Result<Json<Value>, ApiError> {
    let config = json_config(query.config)?;
    let models = state.models.clone();
    let n = query.states.len();
    let invalid = |msg: String| ApiError::new(StatusCode::UNPROCESSABLE_ENTITY, "wrong_shape", msg);
    if n == 0 || n > MAX_MODEL_BATCH {
        return Err(invalid(format!(
            "states must hold 1..={MAX_MODEL_BATCH} points"
        )));
    }
    if query.actions.len() != n || query.t.as_ref().is_some_and(|t| t.len() != n) {
        return Err(invalid(format!(
            "states has {n} points: actions (and t) must have as many"
        )));
    }
    let quantities = query
        .quantities
        .unwrap_or_else(|| vec!["drift".into(), "diffusion".into(), "jacobians".into()]);
    if let Some(bad) = quantities
        .iter()
        .find(|q| !["drift", "diffusion", "jacobians", "input_matrix"].contains(&q.as_str()))
    {
        return Err(ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_body",
            format!("unknown quantity '{bad}' (drift, diffusion, jacobians, input_matrix)"),
        ));
    }
    let reply = blocking(move || -> Result<Value, ApiError> {
        let model = models.get(&id, &config)?;
        let times = query.t.unwrap_or_else(|| vec![0.0; n]);
        if let Some(k) = times.iter().position(|t| !t.is_finite()) {
            return Err(ApiError::from(crate::Error::NonFinite {
                what: "t",
                index: k,
                value: times[k].to_string(),
            }));
        }
        let mut reply = serde_json::Map::new();
        let rows = |m: &nalgebra::DMatrix<f64>| -> Vec<Vec<f64>> {
            m.row_iter().map(|r| r.iter().copied().collect()).collect()
        };
        for quantity in &quantities {
            let mut values = Vec::with_capacity(n);
            let mut actions_jac = Vec::new();
            for ((t, e), u) in times.iter().zip(&query.states).zip(&query.actions) {
                let t = *t;
                match quantity.as_str() {
                    "drift" => values.push(json!(model.drift(t, e, u)?.as_slice())),
                    "diffusion" => values.push(json!(rows(&model.diffusion(t, e, u)?))),
                    "input_matrix" => values.push(json!(rows(&model.input_matrix(t, e, u)?))),
                    _ => {
                        let (a, b) = model.jacobians(t, e, u)?;
                        values.push(json!(rows(&a)));
                        actions_jac.push(json!(rows(&b)));
                    }
                }
            }
            let value = if quantity == "jacobians" {
                json!({"state": values, "action": actions_jac})
            } else {
                Value::Array(values)
            };
            reply.insert(quantity.clone(), value);
        }
        Ok(Value::Object(reply))
    })
    .await?;
    Ok(Json(reply))
}

/// `GET /metrics`: Prometheus text.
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

/// Any other path: a JSON 404.
pub async fn not_found() -> ApiError {
    ApiError::new(
        StatusCode::NOT_FOUND,
        "not_found",
        "no such route (see /v1/health, /v1/plants, /v1/envs)",
    )
}
