//! The run routes: the training daemon's runs (`crate::runs`) behind the API — submit, list,
//! inspect, follow the curve, stop, resume, delete.

use std::sync::Arc;

use axum::Json;
use axum::extract::rejection::QueryRejection;
use axum::extract::{Path, Query, State};
use axum::http::{HeaderMap, StatusCode, header};
use axum::response::{IntoResponse, Response};

use crate::api::dto::{ResumeRun, RunCurve, RunFilter, RunList, RunReply, SubmitRun};
use crate::api::error::{ApiError, ApiJson, BodyErrors, ErrorReply, TokenErrors};
use crate::api::{AppState, RUNS, blocking};
use crate::runs::RunManager;

/// The server's runs, or 503 when it was started without a data dir.
fn manager(state: &AppState) -> Result<Arc<RunManager>, ApiError> {
    state.runs.clone().ok_or_else(|| {
        ApiError::new(
            StatusCode::SERVICE_UNAVAILABLE,
            "no_runs",
            "this server trains nothing (it was started without a data dir)",
        )
    })
}

/// `POST /v1/runs`.
#[utoipa::path(post, path = "/v1/runs", tag = RUNS, security(("bearer" = [])),
    request_body(content = SubmitRun,
        example = json!({"algo": "sac", "plant": "pendulum", "seed": 0, "total_steps": 5000, "config": {"sac.batch_size": 128}})),
    responses(
        (status = 201, description = "The run, queued", body = RunReply,
            links(
                ("show" = (operation_id = "run", parameters(("run_id" = "$response.body#/run_id")),
                    description = "The new run's status and progress")),
                ("curve" = (operation_id = "run_curve", parameters(("run_id" = "$response.body#/run_id")),
                    description = "The new run's learning curve")),
                ("stop" = (operation_id = "stop_run", parameters(("run_id" = "$response.body#/run_id")),
                    description = "Stop the new run")),
                ("resume" = (operation_id = "resume_run", parameters(("run_id" = "$response.body#/run_id")),
                    description = "Resume the new run once stopped")),
                ("delete" = (operation_id = "delete_run", parameters(("run_id" = "$response.body#/run_id")),
                    description = "Delete the new run and its files")),
            )),
        BodyErrors,
        TokenErrors,
        (status = 404, description = "Unknown plant (`unknown_plant`)", body = ErrorReply),
        (status = 422, description = "Bad body, algorithm or config (`invalid_body`, `invalid_config`)", body = ErrorReply),
        (status = 503, description = "The server trains nothing (`no_runs`)", body = ErrorReply),
    ))]
pub async fn submit_run(
    State(state): State<AppState>,
    ApiJson(body): ApiJson<SubmitRun>,
) -> Result<Response, ApiError> {
    let runs = manager(&state)?;
    let view = blocking(move || Ok(runs.submit(body.into())?)).await?;
    Ok((StatusCode::CREATED, Json(RunReply::from(view))).into_response())
}

/// `GET /v1/runs`.
#[utoipa::path(get, path = "/v1/runs", tag = RUNS, security(("bearer" = [])),
    params(RunFilter),
    responses(
        (status = 200, description = "The runs, oldest first", body = RunList),
        TokenErrors,
        (status = 422, description = "Bad query (`invalid_query`)", body = ErrorReply),
        (status = 503, description = "The server trains nothing (`no_runs`)", body = ErrorReply),
    ))]
pub async fn list_runs(
    State(state): State<AppState>,
    filter: Result<Query<RunFilter>, QueryRejection>,
) -> Result<Json<RunList>, ApiError> {
    let Query(filter) = filter.map_err(|e| {
        ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_query",
            e.body_text(),
        )
    })?;
    let runs = manager(&state)?;
    let runs = blocking(move || Ok(runs.list(filter.status))).await?;
    Ok(Json(RunList {
        runs: runs.into_iter().map(RunReply::from).collect(),
    }))
}

/// `GET /v1/runs/{run_id}`: status, progress and the effective config.
#[utoipa::path(get, path = "/v1/runs/{run_id}", tag = RUNS, operation_id = "run", security(("bearer" = [])),
    params(("run_id" = String, Path, description = "Run id")),
    responses(
        (status = 200, description = "The run", body = RunReply),
        TokenErrors,
        (status = 404, description = "Unknown run (`unknown_run`)", body = ErrorReply),
        (status = 503, description = "The server trains nothing (`no_runs`)", body = ErrorReply),
    ))]
pub async fn get_run(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<Json<RunReply>, ApiError> {
    let runs = manager(&state)?;
    let (view, config) =
        blocking(move || Ok((runs.get(&id)?, runs.effective_config(&id)?))).await?;
    let mut reply = RunReply::from(view);
    reply.effective_config = config;
    Ok(Json(reply))
}

/// `GET /v1/runs/{run_id}/curve`: the in-training evaluations so far, as JSON, or as the run's
/// `curve.csv` with `Accept: text/csv`.
#[utoipa::path(get, path = "/v1/runs/{run_id}/curve", tag = RUNS, security(("bearer" = [])),
    params(("run_id" = String, Path, description = "Run id")),
    responses(
        (status = 200, description = "The learning curve", content(
            (RunCurve = "application/json"),
            (String = "text/csv"),
        )),
        TokenErrors,
        (status = 404, description = "Unknown run (`unknown_run`)", body = ErrorReply),
        (status = 503, description = "The server trains nothing (`no_runs`)", body = ErrorReply),
    ))]
pub async fn run_curve(
    State(state): State<AppState>,
    Path(id): Path<String>,
    headers: HeaderMap,
) -> Result<Response, ApiError> {
    let runs = manager(&state)?;
    let csv = headers
        .get(header::ACCEPT)
        .and_then(|v| v.to_str().ok())
        .is_some_and(|v| v.contains("text/csv"));
    if csv {
        let text = blocking(move || Ok(runs.curve_csv(&id)?)).await?;
        return Ok(([(header::CONTENT_TYPE, "text/csv")], text).into_response());
    }
    let points = blocking(move || Ok(runs.curve(&id)?)).await?;
    Ok(Json(RunCurve { points }).into_response())
}

/// `POST /v1/runs/{run_id}/stop`.
#[utoipa::path(post, path = "/v1/runs/{run_id}/stop", tag = RUNS, security(("bearer" = [])),
    params(("run_id" = String, Path, description = "Run id")),
    responses(
        (status = 200, description = "The run, stopped (its checkpoint kept)", body = RunReply),
        TokenErrors,
        (status = 404, description = "Unknown run (`unknown_run`)", body = ErrorReply),
        (status = 409, description = "The run is not queued or running (`conflict`)", body = ErrorReply),
        (status = 503, description = "The server trains nothing (`no_runs`)", body = ErrorReply),
    ))]
pub async fn stop_run(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<Json<RunReply>, ApiError> {
    let runs = manager(&state)?;
    let view = blocking(move || Ok(runs.stop(&id)?)).await?;
    Ok(Json(view.into()))
}

/// `POST /v1/runs/{run_id}/resume`: queues a stopped, failed or finished run again from its
/// checkpoint, with a larger budget when given.
#[utoipa::path(post, path = "/v1/runs/{run_id}/resume", tag = RUNS, security(("bearer" = [])),
    params(("run_id" = String, Path, description = "Run id")),
    request_body(content = ResumeRun, example = json!({"total_steps": 20000})),
    responses(
        (status = 200, description = "The run, queued", body = RunReply),
        BodyErrors,
        TokenErrors,
        (status = 404, description = "Unknown run (`unknown_run`)", body = ErrorReply),
        (status = 409, description = "The run is queued or running, or finished at its budget (`conflict`)", body = ErrorReply),
        (status = 422, description = "Bad body, or a budget below the run's (`invalid_body`, `invalid_config`)", body = ErrorReply),
        (status = 503, description = "The server trains nothing (`no_runs`)", body = ErrorReply),
    ))]
pub async fn resume_run(
    State(state): State<AppState>,
    Path(id): Path<String>,
    ApiJson(body): ApiJson<ResumeRun>,
) -> Result<Json<RunReply>, ApiError> {
    let runs = manager(&state)?;
    let view = blocking(move || Ok(runs.resume(&id, body.total_steps)?)).await?;
    Ok(Json(view.into()))
}

/// `DELETE /v1/runs/{run_id}`: stops the run and removes its files.
#[utoipa::path(delete, path = "/v1/runs/{run_id}", tag = RUNS, security(("bearer" = [])),
    params(("run_id" = String, Path, description = "Run id")),
    responses(
        (status = 204, description = "Deleted"),
        TokenErrors,
        (status = 404, description = "Unknown run (`unknown_run`)", body = ErrorReply),
        (status = 503, description = "The server trains nothing (`no_runs`)", body = ErrorReply),
    ))]
pub async fn delete_run(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<StatusCode, ApiError> {
    let runs = manager(&state)?;
    blocking(move || Ok(runs.delete(&id)?)).await?;
    Ok(StatusCode::NO_CONTENT)
}
