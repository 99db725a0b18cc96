//! The simulation service (DESIGN §4): both plants behind a versioned HTTP/JSON API with
//! Gymnasium semantics. A thin adapter: handlers extract, call the library, and map results and
//! errors; physics runs in the blocking pool.

pub mod error;
pub mod metrics;
pub mod routes;
pub mod store;

use std::net::SocketAddr;
use std::sync::Arc;
use std::time::{Duration, Instant};

use axum::Router;
use axum::extract::{DefaultBodyLimit, MatchedPath, Request, State};
use axum::http::{StatusCode, header};
use axum::middleware::{self, Next};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};

use error::ApiError;
use metrics::Metrics;
use store::EnvStore;

/// Settings of `mtlhrl serve`.
#[derive(Clone, Debug)]
pub struct ServeConfig {
    /// Address to bind.
    pub bind: SocketAddr,
    /// Bearer token every route but `/v1/health` requires, if set.
    pub token: Option<String>,
    /// Most live plants (a vector env of n counts n).
    pub max_plants: usize,
    /// Sessions unused this long are removed.
    pub idle_timeout: Duration,
    /// Largest request body, bytes.
    pub max_body_bytes: usize,
}

impl Default for ServeConfig {
    fn default() -> Self {
        Self {
            bind: SocketAddr::from(([127, 0, 0, 1], 8000)),
            token: None,
            max_plants: 4096,
            idle_timeout: Duration::from_secs(600),
            max_body_bytes: 8 << 20,
        }
    }
}

/// The state every handler shares.
#[derive(Clone)]
pub struct AppState {
    /// Live envs.
    pub store: Arc<EnvStore>,
    /// Counters.
    pub metrics: Arc<Metrics>,
    /// Models for model queries.
    pub models: Arc<store::ModelCache>,
    token: Option<Arc<str>>,
}

impl AppState {
    /// Fresh state for these settings.
    pub fn new(config: &ServeConfig) -> Self {
        Self {
            store: Arc::new(EnvStore::new(config.max_plants)),
            metrics: Arc::new(Metrics::default()),
            models: Arc::new(store::ModelCache::default()),
            token: config.token.as_deref().map(Arc::from),
        }
    }
}

async fn authorize(State(state): State<AppState>, request: Request, next: Next) -> Response {
    if let Some(token) = &state.token {
        let given = request
            .headers()
            .get(header::AUTHORIZATION)
            .and_then(|v| v.to_str().ok());
        if given.and_then(|v| v.strip_prefix("Bearer ")) != Some(token) {
            return ApiError::new(
                StatusCode::UNAUTHORIZED,
                "unauthorized",
                "missing or wrong bearer token",
            )
            .into_response();
        }
    }
    next.run(request).await
}

async fn measure(State(state): State<AppState>, request: Request, next: Next) -> Response {
    let route = request
        .extensions()
        .get::<MatchedPath>()
        .map_or_else(|| "unmatched".to_string(), |p| p.as_str().to_string());
    let start = Instant::now();
    let response = next.run(request).await;
    state.metrics.record(
        &route,
        response.status().as_u16(),
        start.elapsed().as_secs_f64(),
    );
    response
}

/// The router, for `serve` and for tests that drive it directly.
pub fn app(state: AppState, max_body_bytes: usize) -> Router {
    let protected = Router::new()
        .route("/v1/plants", get(routes::plants))
        .route("/v1/plants/{plant}", get(routes::plant_spec))
        .route("/v1/plants/{plant}/model", post(routes::model_query))
        .route("/v1/envs", post(routes::create_env))
        .route(
            "/v1/envs/{env_id}",
            axum::routing::delete(routes::delete_env),
        )
        .route("/v1/envs/{env_id}/reset", post(routes::reset_env))
        .route("/v1/envs/{env_id}/step", post(routes::step_env))
        .route("/v1/envs/{env_id}/state", get(routes::env_state))
        .route("/metrics", get(routes::metrics))
        .route_layer(middleware::from_fn_with_state(state.clone(), authorize));
    Router::new()
        .route("/v1/health", get(routes::health))
        .merge(protected)
        .fallback(routes::not_found)
        .layer(middleware::from_fn_with_state(state.clone(), measure))
        .layer(DefaultBodyLimit::max(max_body_bytes))
        .with_state(state)
}

/// Serves until SIGINT or SIGTERM, reaping idle sessions once a second.
pub async fn serve(config: ServeConfig) -> std::io::Result<()> {
    let state = AppState::new(&config);
    let store = state.store.clone();
    let idle = config.idle_timeout;
    tokio::spawn(async move {
        let mut tick = tokio::time::interval(Duration::from_secs(1));
        loop {
            tick.tick().await;
            let removed = store.reap(idle);
            if removed > 0 {
                tracing::info!(removed, "reaped idle envs");
            }
        }
    });
    let listener = tokio::net::TcpListener::bind(config.bind).await?;
    tracing::info!(addr = %listener.local_addr()?, "serving");
    eprintln!(
        "mtlhrl serve: listening on http://{}",
        listener.local_addr()?
    );
    axum::serve(listener, app(state, config.max_body_bytes))
        .with_graceful_shutdown(shutdown_signal())
        .await
}

async fn shutdown_signal() {
    let interrupt = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let terminate = async {
        if let Ok(mut sig) =
            tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate())
        {
            sig.recv().await;
        }
    };
    #[cfg(not(unix))]
    let terminate = std::future::pending::<()>();
    tokio::select! {
        () = interrupt => {},
        () = terminate => {},
    }
    eprintln!("mtlhrl serve: shutting down");
}
