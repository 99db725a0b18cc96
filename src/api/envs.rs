//! The env routes: create, reset, step, inspect and delete envs.

use std::sync::atomic::Ordering;
use std::time::Instant;

use axum::Json;
use axum::extract::{Path, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};

use crate::api::dto::*;
use crate::api::error::{ApiError, ApiJson, BodyErrors, ErrorReply, TokenErrors};
use crate::api::limits::{MAX_VECTOR, steps_inline};
use crate::api::store::{Env, SessionHandle, lock};
use crate::api::{AppState, ENVS, blocking};
use crate::plant::vector::VectorEnv;
use crate::plant::{self, ResetOptions};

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

/// `POST /v1/envs`.
#[utoipa::path(post, path = "/v1/envs", tag = ENVS, security(("bearer" = [])),
    request_body(content = CreateEnv,
        example = json!({"plant": "hyperchaos8d", "seed": 0, "config": {"horizon": 2.0}})),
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
                ("live" = (operation_id = "live_episode", parameters(("env_id" = "$response.body#/env_id")),
                    description = "Drive the new env live with a controller")),
            )),
        BodyErrors,
        TokenErrors,
        (status = 404, description = "Unknown plant (`unknown_plant`)", body = ErrorReply),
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
    state.store.check_room(n)?;
    let (seed, vector, mode) = (
        body.seed,
        body.num_envs.is_some(),
        body.autoreset_mode.unwrap_or_default(),
    );
    let limits = state.limits.clone();
    let built = blocking(
        move || -> Result<(Env, f64, Option<ResetReply>), ApiError> {
            let build =
                || (entry.build)(&config.table).map_err(|e| config.in_client_terms(e.into()));
            // One plant first: its spec says whether n of them fit the limits before n are built.
            let first = build()?;
            let cost = limits.check_env(entry, first.spec(), n)?;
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
        },
    )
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

/// `POST /v1/envs/{id}/reset`.
#[utoipa::path(post, path = "/v1/envs/{env_id}/reset", tag = ENVS, security(("bearer" = [])),
    params(EnvId), request_body(content = ResetBody, example = json!({"seed": 1})),
    responses(
        (status = 200, description = "The first observation and info", body = ResetReply,
            links(
                ("step" = (operation_id = "step_env", parameters(("env_id" = "$request.path.env_id")), description = "Step the env just reset")),
                ("state" = (operation_id = "env_state", parameters(("env_id" = "$request.path.env_id")), description = "The env's true state")),
            )),
        BodyErrors,
        TokenErrors,
        (status = 404, description = "Unknown env (`unknown_env`)", body = ErrorReply),
        (status = 409, description = "The env is driven by a live episode (`live_episode`)", body = ErrorReply),
        (status = 422, description = "Bad body: wrong shape or non-finite initial state, an initial state outside the plant's bounds, a reset mask on a single env (`wrong_shape`, `non_finite`, `out_of_bounds`, `invalid_body`)", body = ErrorReply),
    ))]
pub async fn reset_env(
    State(state): State<AppState>,
    Path(EnvId { env_id: id }): Path<EnvId>,
    ApiJson(body): ApiJson<ResetBody>,
) -> Result<Json<ResetReply>, ApiError> {
    let session = state.store.get(&id)?;
    not_live(&state, &id)?;
    let options = body.options.unwrap_or_default();
    let plant_options = ResetOptions {
        initial_state: options.initial_state,
        parameter_seed: options.parameter_seed,
    };
    let reply = with_session(session, move |env| match env {
        Env::Single(plant) => {
            if options.reset_mask.is_some() {
                // The env's kind decides this, not the body's shape: like a wrong length.
                return Err(ApiError::new(
                    StatusCode::UNPROCESSABLE_ENTITY,
                    "wrong_shape",
                    "reset_mask applies to vector envs (this env is a single env)",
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

/// 409 while the env is driven by a live episode: it alone steps and resets the env, so that
/// the episode's controller sees every step.
fn not_live(state: &AppState, id: &str) -> Result<(), ApiError> {
    if state.live.drives(id) {
        return Err(ApiError::new(
            StatusCode::CONFLICT,
            "live_episode",
            format!("env '{id}' is driven by a live episode: DELETE /v1/envs/{id}/live first"),
        ));
    }
    Ok(())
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
    params(EnvId),
    request_body(content = StepBody, example = json!({"action": [-1.0, -76.0, 1.0, 6.0, 1.2, 0.1, 0.1, 0.0]})),
    responses(
        (status = 200, description = "The transition", body = StepReply,
            links(
                ("step" = (operation_id = "step_env", parameters(("env_id" = "$request.path.env_id")), description = "Step on")),
                ("state" = (operation_id = "env_state", parameters(("env_id" = "$request.path.env_id")), description = "The env's true state")),
                ("reset" = (operation_id = "reset_env", parameters(("env_id" = "$request.path.env_id")), description = "Start a new episode")),
            )),
        BodyErrors,
        TokenErrors,
        (status = 404, description = "Unknown env (`unknown_env`)", body = ErrorReply),
        (status = 409, description = "The episode ended or never began: reset first (`needs_reset`); the env is driven by a live episode (`live_episode`)", body = ErrorReply),
        (status = 422, description = "Wrong action length, a non-finite or (with `action_bounds = \"reject\"`) out-of-bounds component (`wrong_shape`, `non_finite`, `out_of_bounds`, `invalid_body`)", body = ErrorReply),
    ))]
pub async fn step_env(
    State(state): State<AppState>,
    Path(EnvId { env_id: id }): Path<EnvId>,
    ApiJson(body): ApiJson<StepBody>,
) -> Result<Response, ApiError> {
    let session = state.store.get(&id)?;
    not_live(&state, &id)?;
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

/// `GET /v1/envs/{id}/state`: true state, reference, error, time.
#[utoipa::path(get, path = "/v1/envs/{env_id}/state", tag = ENVS, security(("bearer" = [])),
    params(EnvId),
    responses(
        (status = 200, description = "True state, reference, error and time", body = StateReply),
        TokenErrors,
        (status = 404, description = "Unknown env (`unknown_env`)", body = ErrorReply),
        (status = 409, description = "Never reset (`needs_reset`)", body = ErrorReply),
    ))]
pub async fn env_state(
    State(state): State<AppState>,
    Path(EnvId { env_id: id }): Path<EnvId>,
) -> Result<Json<StateReply>, ApiError> {
    let session = state.store.get(&id)?;
    let reply = with_session(session, |env| match env {
        Env::Single(plant) => Ok(StateReply::Single(Box::new(plant.info()?))),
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
        TokenErrors,
        (status = 404, description = "Unknown env (`unknown_env`)", body = ErrorReply),
    ))]
pub async fn delete_env(
    State(state): State<AppState>,
    Path(EnvId { env_id: id }): Path<EnvId>,
) -> Result<StatusCode, ApiError> {
    state.store.remove(&id)?;
    state.live.remove(&id);
    Ok(StatusCode::NO_CONTENT)
}
