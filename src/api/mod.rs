//! The simulation service (DESIGN §4): both plants behind a versioned HTTP/JSON API with
//! Gymnasium semantics. A thin adapter: handlers extract, call the library, and map results and
//! errors; physics runs in the blocking pool.

pub mod dto;
pub mod envs;
pub mod error;
pub mod limits;
pub mod live;
pub mod metrics;
pub mod model;
pub mod plants;
pub mod runs;
pub mod service;
pub mod store;
pub mod urdf_files;
pub mod web;

use std::net::SocketAddr;
use std::sync::Arc;
use std::time::{Duration, Instant};

use axum::Router;
use axum::extract::{DefaultBodyLimit, MatchedPath, Request, State};
use axum::http::{StatusCode, header};
use axum::middleware::{self, Next};
use axum::response::{IntoResponse, Response};
use tower_http::catch_panic::CatchPanicLayer;
use utoipa::OpenApi;
use utoipa_axum::router::OpenApiRouter;
use utoipa_axum::routes;

use crate::plant::{PLANTS, PlantEntry};

use error::ApiError;
use metrics::Metrics;
use store::EnvStore;

/// The OpenAPI tag of the env routes.
pub(crate) const ENVS: &str = "envs";
/// The OpenAPI tag of the plant and model routes.
pub(crate) const PLANTS_TAG: &str = "plants";
/// The OpenAPI tag of the training runs.
pub(crate) const RUNS: &str = "runs";
/// The OpenAPI tag of health, metrics and the document itself.
pub(crate) const SERVICE: &str = "service";

/// Runs `work` in the blocking pool (physics and model evaluations are CPU work).
pub(crate) async fn blocking<T: Send + 'static>(
    work: impl FnOnce() -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    tokio::task::spawn_blocking(work)
        .await
        .map_err(|_| ApiError::internal())?
}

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
    /// What one request may ask for: work budget, URDF directory.
    pub limits: limits::Limits,
    /// Where the training runs live; without it the run routes answer 503.
    pub data_dir: Option<std::path::PathBuf>,
    /// Most runs training at once (the rest wait in a queue).
    pub max_runs: usize,
    /// The `mtlhrl` binary that trains the runs (the running one when absent).
    pub runner: Option<std::path::PathBuf>,
}

impl Default for ServeConfig {
    fn default() -> Self {
        Self {
            bind: SocketAddr::from(([127, 0, 0, 1], 8000)),
            token: None,
            max_plants: 4096,
            idle_timeout: Duration::from_secs(600),
            max_body_bytes: 8 << 20,
            limits: limits::Limits::default(),
            data_dir: None,
            max_runs: 1,
            runner: None,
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
    /// What one request may ask for.
    pub limits: Arc<limits::Limits>,
    /// The training runs, when the server has a data dir.
    pub runs: Option<Arc<crate::runs::RunManager>>,
    /// Their trained policies.
    pub policies: Option<Arc<crate::runs::policy::Policies>>,
    /// The evaluation jobs.
    pub evaluations: Option<Arc<crate::runs::evaluation::Evaluations>>,
    /// The envs driven live (the browser client's episodes).
    pub live: Arc<live::LiveEpisodes>,
    token: Option<Arc<str>>,
}

impl AppState {
    /// Fresh state for these settings.
    pub fn new(config: &ServeConfig) -> Self {
        Self {
            store: Arc::new(EnvStore::new(config.max_plants)),
            metrics: Arc::new(Metrics::default()),
            models: Arc::new(store::ModelCache::default()),
            limits: Arc::new(config.limits.clone()),
            runs: None,
            policies: None,
            evaluations: None,
            live: Arc::default(),
            token: config.token.as_deref().map(Arc::from),
        }
    }

    /// The state with the runs in `config.data_dir` opened (and their scheduler started), when
    /// it names one.
    pub fn with_runs(mut self, config: &ServeConfig) -> crate::Result<Self> {
        if let Some(dir) = &config.data_dir {
            let exe = match &config.runner {
                Some(exe) => exe.clone(),
                None => std::env::current_exe()
                    .map_err(|e| crate::error::io_on("cannot find the running binary", e))?,
            };
            let runs = crate::runs::RunManager::open(dir, exe, config.max_runs)?;
            runs.start();
            self.policies = Some(Arc::new(crate::runs::policy::Policies::new(runs.clone())));
            self.evaluations = Some(crate::runs::evaluation::Evaluations::open(
                dir,
                runs.clone(),
                config.max_runs > 0,
            )?);
            self.runs = Some(runs);
        }
        Ok(self)
    }
}

async fn authorize(State(state): State<AppState>, request: Request, next: Next) -> Response {
    if let Some(token) = &state.token {
        let given = request
            .headers()
            .get(header::AUTHORIZATION)
            .and_then(|v| v.to_str().ok());
        // Compared in constant time: how long a refusal takes says nothing of how much of a
        // guess was right (the length aside).
        let given = given
            .and_then(|v| v.strip_prefix("Bearer "))
            .unwrap_or_default();
        if !bool::from(subtle::ConstantTimeEq::ct_eq(
            given.as_bytes(),
            token.as_bytes(),
        )) {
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

/// The document's fixed parts; the paths and schemas come from the handlers' annotations.
#[derive(OpenApi)]
#[openapi(
    info(
        title = "mtlhrl",
        description = "Stochastic plants (hyperchaos8d, arm5dof; pendulum, Gymnasium's Pendulum-v1) with Gymnasium semantics over HTTP/JSON: \
            envs (single or vector), reset, step, state, and model queries (drift, diffusion, Jacobians of \
            the error-state SDE). Every error is `{\"error\": {\"code\", \"message\"}}` and changes no state. \
            Unbounded space components are `null`."
    ),
    modifiers(&BearerScheme),
    tags(
        (name = "envs", description = "Create, reset, step, inspect and delete envs"),
        (name = "plants", description = "Plant specs and model queries"),
        (name = "runs", description = "Training runs: submit, follow, stop, resume, delete; their trained policies' actions"),
        (name = "service", description = "Health, metrics, this document"),
    )
)]
struct ApiDoc;

/// Declares the bearer scheme the protected routes name; it applies when the server runs with
/// `--token`.
struct BearerScheme;

impl utoipa::Modify for BearerScheme {
    fn modify(&self, openapi: &mut utoipa::openapi::OpenApi) {
        use utoipa::openapi::security::{Http, HttpAuthScheme, SecurityScheme};
        openapi
            .components
            .get_or_insert_with(Default::default)
            .add_security_scheme(
                "bearer",
                SecurityScheme::Http(Http::new(HttpAuthScheme::Bearer)),
            );
    }
}

/// Rules of the bodies that the types alone do not say.
struct BodyRules;

impl utoipa::Modify for BodyRules {
    fn modify(&self, openapi: &mut utoipa::openapi::OpenApi) {
        use utoipa::openapi::RefOr;
        use utoipa::openapi::schema::{ArrayItems, Schema};
        let Some(components) = openapi.components.as_mut() else {
            return;
        };
        let mut rule = |name: &str, rules: serde_json::Value| {
            // One extension key (`allOf`), so that the document serializes the same every time.
            if let Some(RefOr::T(Schema::Object(body))) = components.schemas.get_mut(name) {
                body.extensions = Some(std::iter::once(("allOf", rules)).collect());
            }
        };
        // `autoreset_mode` needs `num_envs` (a single env has no autoreset), and the config is
        // the named plant's.
        let autoreset = serde_json::json!({
            "if": {"required": ["autoreset_mode"], "properties": {"autoreset_mode": {"type": "string"}}},
            "then": {"required": ["num_envs"], "properties": {"num_envs": {"type": "integer"}}},
        });
        rule(
            "CreateEnv",
            serde_json::json!([autoreset, by_plant(|p| (p.config_schema)())]),
        );
        // The plant is the path's: the config is one of the plants'.
        let mut schemas = plant_schemas();
        schemas.insert(0, serde_json::json!({"type": "null"}));
        let any_plant = serde_json::json!([{"properties": {"config": {"anyOf": schemas}}}]);
        rule("ModelQuery", any_plant.clone());
        rule("KinematicsQuery", any_plant);
        // `section.key` overrides: each section's keys with their types (the `plant.` keys the
        // named plant's), the algorithm's own section only, and no oracle law in training; a
        // paired comparison needs 2 seeds.
        let oracle_off = serde_json::json!({"properties": {"config": {"properties": {
            "controller.oracle": {"const": false}}}}});
        rule(
            "SubmitRun",
            serde_json::json!([
                by_plant(|p| override_keys(p, &run_sections())),
                by_algorithm(),
                oracle_off,
            ]),
        );
        rule(
            "SubmitEvaluation",
            serde_json::json!([
                by_plant(|p| override_keys(p, &["controller", "eval"])),
                {"dependentSchemas": {"against": {"properties": {"seeds": {"minimum": 2}}}}},
            ]),
        );
        // Which members of a policy request go together (`runs::act` checks the same).
        if let Some(RefOr::T(Schema::Object(act))) = components.schemas.get_mut("ActRequest") {
            let one = serde_json::json!({"required": ["observation"],
                "not": {"anyOf": [{"required": ["observations"]}, {"required": ["times"]}]}});
            let batch = serde_json::json!({"required": ["observations"],
                "not": {"anyOf": [{"required": ["observation"]}, {"required": ["time"]},
                                  {"required": ["session"]}, {"required": ["reset"]}]}});
            // One extension key (`allOf`), as above.
            let rule = serde_json::json!([
                {"oneOf": [one, batch]},
                {"dependentRequired": {"reset": ["session"]}},
            ]);
            act.extensions = Some(std::iter::once(("allOf", rule)).collect());
        }
        // A single env's vector is never empty; `[]` is a vector env's reply for no sub-env, and
        // the two branches of the `oneOf` must not both match it.
        if let Some(RefOr::T(Schema::OneOf(vectors))) = components.schemas.get_mut("EnvVectors")
            && let Some(RefOr::T(Schema::Array(single))) = vectors.items.first_mut()
            && matches!(single.items, ArrayItems::RefOrSchema(_))
        {
            single.min_items = Some(1);
        }
    }
}

/// A rule on a body that names a plant (`plant`): one branch per plant, with `config` as
/// `schema` gives it for that plant.
fn by_plant(schema: impl Fn(&PlantEntry) -> serde_json::Value) -> serde_json::Value {
    let branches: Vec<_> = PLANTS
        .iter()
        .map(|p| {
            // `null` is an absent config.
            let config = serde_json::json!({"anyOf": [{"type": "null"}, schema(p)]});
            serde_json::json!({"properties": {"plant": {"const": p.id}, "config": config}})
        })
        .collect();
    serde_json::json!({"oneOf": branches})
}

/// Every plant's config schema, each once (the arms share theirs).
fn plant_schemas() -> Vec<serde_json::Value> {
    let mut schemas: Vec<serde_json::Value> = Vec::new();
    for schema in PLANTS.iter().map(|p| (p.config_schema)()) {
        if !schemas.contains(&schema) {
            schemas.push(schema);
        }
    }
    schemas
}

/// The sections a run's overrides may name besides `plant` (each algorithm's; `train` also by
/// its bare keys).
fn run_sections() -> Vec<&'static str> {
    let mut sections = vec!["controller", "eval", "train"];
    sections.extend(algorithm_sections());
    sections
}

/// The algorithms' config sections, each once (the MTLHRL variants share theirs).
fn algorithm_sections() -> Vec<&'static str> {
    let mut sections: Vec<&'static str> = Vec::new();
    for algo in crate::learn::algorithms::ALGORITHMS {
        if !sections.contains(&algo.section()) {
            sections.push(algo.section());
        }
    }
    sections
}

/// The JSON Schema of a section's keys: the named plant's `[plant]` table, or one of
/// [`run_sections`].
fn section_schema(plant: &PlantEntry, section: &str) -> serde_json::Value {
    use crate::config::schema;
    match section {
        "plant" => (plant.config_schema)(),
        "controller" => schema::<crate::control::ControllerConfig>(),
        "eval" => schema::<crate::eval::protocol::EvalConfig>(),
        "train" => schema::<crate::learn::run::TrainConfig>(),
        _ => crate::learn::algorithms::ALGORITHMS
            .iter()
            .find(|a| a.section() == section)
            .map(|a| a.config_schema())
            .unwrap_or_default(),
    }
}

/// The config keys of `plant` and `sections` as `section.key` overrides name them, each with
/// its type, and no other key: a nested table's keys dotted on (`sac.actor.width`), a bare
/// key for each `[train]` key when `train` is one of them, and no path key of the plant's (runs
/// and evaluations open no file a client names). The service's bounds on a run's budget and
/// seed are stated on their keys.
fn override_keys(plant: &PlantEntry, sections: &[&str]) -> serde_json::Value {
    let mut keys = serde_json::Map::new();
    for section in std::iter::once(&"plant").chain(sections) {
        dotted_keys(section, &section_schema(plant, section), &mut keys);
    }
    for path in plant.path_keys {
        keys.remove(&format!("plant.{path}"));
    }
    let bounds = serde_json::json!({
        "train.total_steps": {"minimum": 1, "maximum": crate::runs::MAX_RUN_STEPS},
        "train.seed": {"maximum": crate::runs::MAX_SEED},
    });
    for (key, bound) in bounds.as_object().into_iter().flatten() {
        if let Some(serde_json::Value::Object(schema)) = keys.get_mut(key) {
            schema.extend(bound.as_object().cloned().unwrap_or_default());
        }
    }
    if sections.contains(&"train") {
        let bare: Vec<_> = keys
            .iter()
            .filter_map(|(k, v)| Some((k.strip_prefix("train.")?.to_string(), v.clone())))
            .collect();
        keys.extend(bare);
    }
    let names: Vec<&String> = keys.keys().collect();
    serde_json::json!({"propertyNames": {"enum": names}, "properties": keys})
}

/// Adds the keys of the table `schema` describes to `keys` as `prefix.key`, a nested table's
/// (`properties`, or the branches of an `allOf`, `oneOf` or `anyOf`: flattened or tagged
/// tables) dotted on; a key two branches type differently takes either type.
fn dotted_keys(
    prefix: &str,
    schema: &serde_json::Value,
    keys: &mut serde_json::Map<String, serde_json::Value>,
) {
    let mut properties = Vec::new();
    table_properties(schema, &mut properties);
    for (key, value) in properties {
        let name = format!("{prefix}.{key}");
        let mut nested = Vec::new();
        table_properties(value, &mut nested);
        if !nested.is_empty() {
            dotted_keys(&name, value, keys);
            continue;
        }
        match keys.get_mut(&name) {
            Some(known) if known != value => {
                let mut either = match known.get("anyOf").and_then(serde_json::Value::as_array) {
                    Some(branches) => branches.clone(),
                    None => vec![known.clone()],
                };
                either.push(value.clone());
                *known = serde_json::json!({ "anyOf": either });
            }
            Some(_) => {}
            None => {
                keys.insert(name, value.clone());
            }
        }
    }
}

/// The properties of a table's schema, with those of its `allOf`, `oneOf` and `anyOf` branches.
fn table_properties<'a>(
    schema: &'a serde_json::Value,
    into: &mut Vec<(&'a String, &'a serde_json::Value)>,
) {
    if let Some(properties) = schema
        .get("properties")
        .and_then(serde_json::Value::as_object)
    {
        into.extend(properties);
    }
    for key in ["allOf", "oneOf", "anyOf"] {
        for branch in schema
            .get(key)
            .and_then(serde_json::Value::as_array)
            .into_iter()
            .flatten()
        {
            table_properties(branch, into);
        }
    }
}

/// A run's algorithm and its config: the overrides name no other algorithm's section (it would
/// be refused, not ignored).
fn by_algorithm() -> serde_json::Value {
    let algorithms = algorithm_sections();
    let branches: Vec<_> = algorithms
        .iter()
        .map(|section| {
            let names: Vec<_> = crate::learn::algorithms::ALGORITHMS
                .iter()
                .filter(|a| a.section() == *section)
                .map(|a| a.name())
                .collect();
            let others: Vec<_> = algorithms
                .iter()
                .filter(|s| s != &section)
                .copied()
                .collect();
            let pattern = format!("^({})\\.", others.join("|"));
            serde_json::json!({"properties": {
                "algo": {"enum": names},
                "config": {"propertyNames": {"not": {"pattern": pattern}}},
            }})
        })
        .collect();
    serde_json::json!({"oneOf": branches})
}

/// The routes with their OpenAPI paths, one source for both.
fn documented_routes(state: &AppState) -> OpenApiRouter<AppState> {
    let protected = OpenApiRouter::new()
        .routes(routes!(plants::plants))
        .routes(routes!(plants::plant_spec))
        .routes(routes!(plants::robots))
        .routes(routes!(urdf_files::urdf_files))
        .routes(routes!(urdf_files::urdf_file))
        .routes(routes!(urdf_files::urdf_file_text))
        .routes(routes!(urdf_files::urdf_file_mesh))
        .routes(routes!(model::model_query))
        .routes(routes!(model::kinematics_query))
        .routes(routes!(envs::create_env))
        .routes(routes!(envs::delete_env))
        .routes(routes!(envs::reset_env))
        .routes(routes!(envs::step_env))
        .routes(routes!(envs::env_state))
        .routes(routes!(
            live::live_episode,
            live::live_status,
            live::stop_live
        ))
        .routes(routes!(live::live_events))
        .routes(routes!(plants::plant_urdf))
        .routes(routes!(plants::robot_urdf))
        .routes(routes!(runs::submit_run, runs::list_runs))
        .routes(routes!(runs::get_run, runs::delete_run))
        .routes(routes!(runs::run_curve))
        .routes(routes!(runs::run_events))
        .routes(routes!(runs::stop_run))
        .routes(routes!(runs::resume_run))
        .routes(routes!(runs::act))
        .routes(routes!(runs::submit_evaluation))
        .routes(routes!(runs::get_evaluation))
        .routes(routes!(service::metrics))
        .route_layer(middleware::from_fn_with_state(state.clone(), authorize));
    OpenApiRouter::with_openapi(ApiDoc::openapi())
        .routes(routes!(service::health))
        .routes(routes!(service::openapi_document))
        .merge(protected)
}

/// The OpenAPI document of the service, as `GET /openapi.json` serves it.
pub fn openapi() -> utoipa::openapi::OpenApi {
    let state = AppState::new(&ServeConfig::default());
    split(documented_routes(&state)).1
}

/// The router and its finished document (the body rules apply to the handlers' schemas, so
/// they come after the routes are merged).
fn split(routes: OpenApiRouter<AppState>) -> (Router<AppState>, utoipa::openapi::OpenApi) {
    let (router, mut document) = routes.split_for_parts();
    utoipa::Modify::modify(&BodyRules, &mut document);
    (router, document)
}

/// The router, for `serve` and for tests that drive it directly.
pub fn app(state: AppState, max_body_bytes: usize) -> Router {
    let (router, document) = split(documented_routes(&state));
    // The document is plain data: serializing it cannot fail, and an empty one would show.
    let json = serde_json::to_string(&document).unwrap_or_default();
    with_service_layers(
        router
            .layer(axum::Extension(service::OpenApiDocument(json.into())))
            .merge(web::routes()),
        state,
        max_body_bytes,
    )
}

/// What every route runs behind: the JSON 404 for unknown paths, request metrics, the body
/// limit, and a panic guard that answers a JSON 500 `internal` and keeps the service up.
pub fn with_service_layers(
    router: Router<AppState>,
    state: AppState,
    max_body_bytes: usize,
) -> Router {
    router
        .fallback(service::not_found)
        .layer(middleware::from_fn_with_state(state.clone(), measure))
        .layer(DefaultBodyLimit::max(max_body_bytes))
        .layer(CatchPanicLayer::custom(panicked))
        .with_state(state)
}

/// The reply to a request whose handler panicked (the panic's text goes to the log only).
fn panicked(panic: Box<dyn std::any::Any + Send + 'static>) -> Response {
    let what = panic
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_default();
    tracing::error!(panic = %what, "a handler panicked");
    ApiError::internal().into_response()
}

/// Serves until SIGINT or SIGTERM, reaping idle sessions once a second.
pub async fn serve(config: ServeConfig) -> std::io::Result<()> {
    let state = AppState::new(&config)
        .with_runs(&config)
        .map_err(|e| std::io::Error::other(e.to_string()))?;
    if let Some(runs) = &state.runs {
        eprintln!(
            "mtlhrl serve: training runs in {} (at most {} at once)",
            runs.root().display(),
            config.max_runs
        );
    }
    let runs = state.runs.clone();
    let live = state.live.clone();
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
    // At the signal the live episodes and the runs stop first (they stay `running` on disk: the next server resumes
    // them from their checkpoints), so that the event streams end and the graceful stop's wait
    // for open responses ends with them.
    axum::serve(listener, app(state, config.max_body_bytes))
        .with_graceful_shutdown(async move {
            shutdown_signal().await;
            live.shutdown();
            if let Some(runs) = runs {
                runs.shutdown();
            }
        })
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

#[cfg(test)]
mod tests {
    use super::*;
    use axum::body::Body;
    use axum::routing::get;
    use http_body_util::BodyExt;
    use tower::ServiceExt;

    async fn get_json(router: &Router, path: &str) -> (StatusCode, serde_json::Value) {
        let request = Request::builder()
            .uri(path)
            .body(Body::empty())
            .expect("a request");
        let response = router.clone().oneshot(request).await.expect("an answer");
        let status = response.status();
        let bytes = response
            .into_body()
            .collect()
            .await
            .expect("a body")
            .to_bytes();
        (status, serde_json::from_slice(&bytes).expect("JSON"))
    }

    async fn boom() -> &'static str {
        panic!("a bug in a handler")
    }

    #[tokio::test]
    async fn a_panicking_handler_answers_a_json_500_and_the_service_goes_on() {
        let state = AppState::new(&ServeConfig::default());
        let router = with_service_layers(
            Router::new()
                .route("/boom", get(boom))
                .route("/v1/health", get(service::health)),
            state,
            1024,
        );
        for _ in 0..2 {
            let (status, body) = get_json(&router, "/boom").await;
            assert_eq!(status, StatusCode::INTERNAL_SERVER_ERROR);
            assert_eq!(body["error"]["code"], "internal", "{body}");
            assert!(
                !body.to_string().contains("a bug in a handler"),
                "the panic's text stays in the log: {body}"
            );
            let (status, body) = get_json(&router, "/v1/health").await;
            assert_eq!((status, &body["status"]), (StatusCode::OK, &"ok".into()));
        }
    }
}
