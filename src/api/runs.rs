//! The run routes: the training daemon's runs (`crate::runs`) behind the API — submit, list,
//! inspect, follow the curve, stop, resume, delete.

use std::sync::Arc;

use axum::Json;
use axum::extract::rejection::QueryRejection;
use axum::extract::{Path, Query, State};
use axum::http::{HeaderMap, StatusCode, header};
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::{IntoResponse, Response};

use crate::api::dto::{
    ActReply, ActRequest, EvaluationReply, MAX_ACT_BATCH, ResumeRun, RunCurve, RunEvent, RunFilter,
    RunList, RunReply, SubmitEvaluation, SubmitRun,
};
use crate::api::error::{ApiError, ApiJson, BodyErrors, ErrorReply, TokenErrors};
use crate::api::{AppState, RUNS, blocking};
use crate::runs::RunManager;
use crate::runs::evaluation::Evaluations;
use crate::runs::policy::{Policies, Request};

/// The server's runs, or 503 when it was started without a data dir.
pub(crate) fn manager(state: &AppState) -> Result<Arc<RunManager>, ApiError> {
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
                ("act" = (operation_id = "act", parameters(("run_id" = "$response.body#/run_id")),
                    description = "The new run's policy: actions for observations, once it has a checkpoint")),
            )),
        BodyErrors,
        TokenErrors,
        (status = 404, description = "Unknown plant (`unknown_plant`)", body = ErrorReply),
        (status = 422, description = "Bad body, algorithm or config, or a budget over the service's bounds (`invalid_body`, `invalid_config`)", body = ErrorReply),
        (status = 429, description = "As many runs queued as the service holds (`queue_full`)", body = ErrorReply),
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
        (status = 422, description = "Bad body, or a budget below the run's or over the service's bounds (`invalid_body`, `invalid_config`)", body = ErrorReply),
        (status = 429, description = "As many runs queued as the service holds (`queue_full`)", body = ErrorReply),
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
    let policies = state.policies.clone();
    blocking(move || {
        runs.delete(&id)?;
        if let Some(policies) = policies {
            policies.forget(&id);
        }
        Ok(())
    })
    .await?;
    Ok(StatusCode::NO_CONTENT)
}

/// How often the event stream looks at a run's files.
const EVENT_POLL: std::time::Duration = std::time::Duration::from_millis(250);

/// What the event stream has sent of a run so far.
struct Sent {
    runs: Arc<RunManager>,
    id: String,
    status: Option<crate::runs::RunStatus>,
    progress: Option<serde_json::Value>,
    points: usize,
    pending: std::collections::VecDeque<Event>,
    ended: bool,
}

impl Sent {
    /// Reads the run and queues the events of what changed since the last look.
    async fn look(&mut self) {
        let (runs, id) = (self.runs.clone(), self.id.clone());
        let read = blocking(move || Ok(runs.snapshot(&id)?)).await;
        let (view, curve) = match read {
            Ok(read) => read,
            Err(e) if e.code == "unknown_run" => {
                self.pending
                    .push_back(Event::default().event("deleted").data(self.id.clone()));
                self.ended = true;
                return;
            }
            // A file read failing now (a checkpoint being swapped) is tried again next time.
            Err(_) => return,
        };
        for point in curve.iter().skip(self.points) {
            self.pending.push_back(json_event("evaluation", point));
        }
        self.points = self.points.max(curve.len());
        let progress = serde_json::to_value(&view.progress).unwrap_or_default();
        if self.progress.as_ref() != Some(&progress) {
            self.pending.push_back(json_event("progress", &progress));
            self.progress = Some(progress);
        }
        let status = view.record.status;
        if self.status != Some(status) {
            self.pending
                .push_back(json_event("status", &RunReply::from(view)));
            self.status = Some(status);
        }
        self.ended = !status.active();
    }
}

fn json_event(name: &str, data: &impl serde::Serialize) -> Event {
    Event::default()
        .event(name)
        .data(serde_json::to_string(data).unwrap_or_default())
}

/// `GET /v1/runs/{run_id}/events`: Server-Sent Events as the run goes: `status` (the run, when
/// its status changes), `progress` (when it changes) and `evaluation` (each new point of the
/// curve, the earlier ones first); the stream ends after the run ends (finished, failed,
/// stopped) or is deleted (`deleted`).
#[utoipa::path(get, path = "/v1/runs/{run_id}/events", tag = RUNS, security(("bearer" = [])),
    params(("run_id" = String, Path, description = "Run id")),
    responses(
        (status = 200, description = "The event stream: each event's data is its JSON document", body = RunEvent, content_type = "text/event-stream"),
        TokenErrors,
        (status = 404, description = "Unknown run (`unknown_run`)", body = ErrorReply),
        (status = 503, description = "The server trains nothing (`no_runs`)", body = ErrorReply),
    ))]
pub async fn run_events(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<Sse<impl futures_util::Stream<Item = Result<Event, std::convert::Infallible>>>, ApiError>
{
    let runs = manager(&state)?;
    let check = (runs.clone(), id.clone());
    blocking(move || Ok(check.0.get(&check.1)?)).await?;
    let sent = Sent {
        runs,
        id,
        status: None,
        progress: None,
        points: 0,
        pending: Default::default(),
        ended: false,
    };
    let stream = futures_util::stream::unfold((sent, true), |(mut sent, first)| async move {
        loop {
            if let Some(event) = sent.pending.pop_front() {
                return Some((Ok(event), (sent, false)));
            }
            // A server shutting down ends its streams (its graceful stop waits for them).
            if sent.ended || sent.runs.shutting_down() {
                return None;
            }
            if !first {
                tokio::time::sleep(EVENT_POLL).await;
            }
            sent.look().await;
        }
    });
    Ok(Sse::new(stream).keep_alive(KeepAlive::default()))
}

fn invalid_body(message: impl Into<String>) -> ApiError {
    ApiError::new(StatusCode::UNPROCESSABLE_ENTITY, "invalid_body", message)
}

/// `POST /v1/policies/{run_id}/act`: the greedy action(s) of the run's policy (its kept best,
/// else its latest checkpoint).
#[utoipa::path(post, path = "/v1/policies/{run_id}/act", tag = RUNS, security(("bearer" = [])),
    params(("run_id" = String, Path, description = "Run id")),
    request_body(content = ActRequest, example = json!({"observation": [0.5, -0.2, 0.1], "time": 0.0})),
    responses(
        (status = 200, description = "The action (`action`), or the batch's (`actions`)", body = ActReply),
        BodyErrors,
        TokenErrors,
        (status = 404, description = "Unknown run (`unknown_run`)", body = ErrorReply),
        (status = 409, description = "The run has no checkpoint yet (`conflict`)", body = ErrorReply),
        (status = 422, description = "Bad body, an observation of the wrong length or not finite (`invalid_body`, `wrong_shape`, `non_finite`, `invalid_config`)", body = ErrorReply),
        (status = 503, description = "The server trains nothing (`no_runs`)", body = ErrorReply),
    ))]
pub async fn act(
    State(state): State<AppState>,
    Path(id): Path<String>,
    ApiJson(body): ApiJson<ActRequest>,
) -> Result<Json<ActReply>, ApiError> {
    manager(&state)?;
    let policies: Arc<Policies> = state.policies.clone().ok_or_else(ApiError::internal)?;
    // The rules the document's `oneOf` and bounds state (`BodyRules`).
    let single = body.observation.is_some() && body.observations.is_none() && body.times.is_none();
    let batch = body.observations.is_some()
        && body.observation.is_none()
        && body.time.is_none()
        && body.session.is_none()
        && body.reset.is_none();
    if !(single || batch) {
        return Err(invalid_body(
            "give `observation` (with `time`, `session`, `reset`) or `observations` (with `times`)",
        ));
    }
    if body.reset.is_some() && body.session.is_none() {
        return Err(invalid_body(
            "`reset` starts a session over: it needs `session`",
        ));
    }
    if body
        .session
        .as_ref()
        .is_some_and(|s| !(1..=128).contains(&s.chars().count()))
    {
        return Err(invalid_body("`session` is 1 to 128 characters"));
    }
    if let Some(rows) = &body.observations {
        if !(1..=MAX_ACT_BATCH).contains(&rows.len()) {
            return Err(invalid_body(format!(
                "`observations` holds 1 to {MAX_ACT_BATCH} rows"
            )));
        }
        if body.times.as_ref().is_some_and(|t| t.len() != rows.len()) {
            return Err(ApiError::new(
                StatusCode::UNPROCESSABLE_ENTITY,
                "wrong_shape",
                "`times` needs one time per row of `observations`",
            ));
        }
    }
    let one = body.observation.is_some();
    let actions = blocking(move || {
        let times = body
            .times
            .clone()
            .unwrap_or_else(|| vec![0.0; body.observations.as_ref().map_or(0, Vec::len)]);
        let request = match (&body.observation, &body.observations) {
            (Some(observation), _) => Request::One {
                observation,
                time: body.time.unwrap_or(0.0),
            },
            (None, Some(observations)) => Request::Batch {
                observations,
                times: &times,
            },
            (None, None) => return Err(invalid_body("no observation")),
        };
        let reset = body.reset == Some(true);
        Ok(policies.act(&id, request, body.session.as_deref(), reset)?)
    })
    .await?;
    Ok(Json(if one {
        ActReply::One {
            action: actions.into_iter().next().unwrap_or_default(),
        }
    } else {
        ActReply::Batch { actions }
    }))
}

/// The server's evaluation jobs, or 503 when it was started without a data dir.
fn evaluations(state: &AppState) -> Result<Arc<Evaluations>, ApiError> {
    manager(state)?;
    state.evaluations.clone().ok_or_else(ApiError::internal)
}

/// `POST /v1/evaluations`.
#[utoipa::path(post, path = "/v1/evaluations", tag = RUNS, security(("bearer" = [])),
    request_body(content = SubmitEvaluation,
        example = json!({"plant": "hyperchaos8d", "controller": "reference", "seeds": 5})),
    responses(
        (status = 201, description = "The job, queued", body = EvaluationReply,
            links(("result" = (operation_id = "evaluation",
                parameters(("evaluation_id" = "$response.body#/evaluation_id")),
                description = "The job's status, and its report once finished")))),
        BodyErrors,
        TokenErrors,
        (status = 404, description = "Unknown plant, controller or run (`unknown_plant`, `unknown_controller`, `unknown_run`)", body = ErrorReply),
        (status = 409, description = "The run has no checkpoint yet (`conflict`)", body = ErrorReply),
        (status = 422, description = "Bad body or config, or a job over the service's bounds (`invalid_body`, `invalid_config`)", body = ErrorReply),
        (status = 429, description = "As many evaluations queued as the service holds (`queue_full`)", body = ErrorReply),
        (status = 503, description = "The server trains nothing (`no_runs`)", body = ErrorReply),
    ))]
pub async fn submit_evaluation(
    State(state): State<AppState>,
    ApiJson(body): ApiJson<SubmitEvaluation>,
) -> Result<Response, ApiError> {
    let jobs = evaluations(&state)?;
    let record = blocking(move || Ok(jobs.submit(body.into())?)).await?;
    Ok((
        StatusCode::CREATED,
        Json(EvaluationReply::from((record, None))),
    )
        .into_response())
}

/// `GET /v1/evaluations/{evaluation_id}`.
#[utoipa::path(get, path = "/v1/evaluations/{evaluation_id}", tag = RUNS, operation_id = "evaluation",
    security(("bearer" = [])),
    params(("evaluation_id" = String, Path, description = "Evaluation id")),
    responses(
        (status = 200, description = "The job, with its report once finished", body = EvaluationReply),
        TokenErrors,
        (status = 404, description = "Unknown evaluation (`unknown_evaluation`)", body = ErrorReply),
        (status = 409, description = "The job's record could not be read when the server started (`conflict`); the server kept every other job", body = ErrorReply),
        (status = 503, description = "The server trains nothing (`no_runs`)", body = ErrorReply),
    ))]
pub async fn get_evaluation(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<Json<EvaluationReply>, ApiError> {
    let jobs = evaluations(&state)?;
    let job = blocking(move || Ok(jobs.get(&id)?)).await?;
    Ok(Json(job.into()))
}
