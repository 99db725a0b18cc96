//! The service routes: health, metrics, the OpenAPI document, and the JSON 404.

use axum::Json;
use axum::extract::State;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};

use crate::api::dto::Health;
use crate::api::error::{ApiError, TokenErrors};
use crate::api::{AppState, SERVICE};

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

/// `GET /metrics`: Prometheus text.
#[utoipa::path(get, path = "/metrics", tag = SERVICE, security(("bearer" = [])),
    responses(
        (status = 200, description = "Requests and latency by route, live envs, env steps", body = String, content_type = "text/plain"),
        TokenErrors,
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
