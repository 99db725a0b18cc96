//! The API tests' harness: the router driven in process, and a checker that holds every
//! exchange to the OpenAPI document the server serves — the reply's status must be documented
//! for its route and its body must validate against the documented schema, and every accepted
//! request body must validate against the documented request schema.

use std::sync::LazyLock;

use axum::Router;
use axum::body::Body;
use axum::http::{Request, StatusCode};
use http_body_util::BodyExt;
use mtlhrl::api::{AppState, ServeConfig, app};
use serde_json::{Value, json};
use tower::ServiceExt;

/// The service's router with these settings.
pub fn router_with(config: ServeConfig) -> Router {
    let body_limit = config.max_body_bytes;
    let state = AppState::new(&config)
        .with_runs(&config)
        .expect("the runs' data dir opens");
    app(state, body_limit)
}

/// The router with the default settings.
pub fn router() -> Router {
    router_with(ServeConfig::default())
}

/// One request through the router; the exchange is checked against the document.
pub async fn call(
    router: &Router,
    method: &str,
    path: &str,
    body: Option<String>,
    token: Option<&str>,
) -> (StatusCode, Value) {
    let mut request = Request::builder().method(method).uri(path);
    if body.is_some() {
        request = request.header("content-type", "application/json");
    }
    if let Some(token) = token {
        request = request.header("authorization", format!("Bearer {token}"));
    }
    let request_body = body.as_deref().and_then(|b| serde_json::from_str(b).ok());
    let request = request
        .body(body.map_or_else(Body::empty, Body::from))
        .unwrap();
    let response = router.clone().oneshot(request).await.unwrap();
    let status = response.status();
    let json_reply = response
        .headers()
        .get("content-type")
        .is_some_and(|v| v.as_bytes().starts_with(b"application/json"));
    let bytes = response.into_body().collect().await.unwrap().to_bytes();
    let value = if bytes.is_empty() {
        Value::Null
    } else {
        serde_json::from_slice(&bytes)
            .unwrap_or_else(|_| Value::String(String::from_utf8_lossy(&bytes).into()))
    };
    conforms(
        method,
        path,
        request_body.as_ref(),
        status,
        json_reply.then_some(&value),
    );
    (status, value)
}

/// The document the server serves (a test below checks that `/openapi.json` is this one).
pub static OPENAPI: LazyLock<Value> =
    LazyLock::new(|| serde_json::to_value(mtlhrl::api::openapi()).unwrap());

/// The documented path template `path` falls under, if any (`/v1/envs/abc/step` ->
/// `/v1/envs/{env_id}/step`).
pub fn template_of(path: &str) -> Option<String> {
    let path = path.split('?').next().unwrap();
    let parts: Vec<&str> = path.split('/').collect();
    OPENAPI["paths"]
        .as_object()
        .unwrap()
        .keys()
        .find(|template| {
            let t: Vec<&str> = template.split('/').collect();
            t.len() == parts.len()
                && t.iter()
                    .zip(&parts)
                    .all(|(t, p)| t == p || (t.starts_with('{') && !p.is_empty()))
        })
        .cloned()
}

/// Where `instance` fails `schema`, resolving `$ref`s in the document's components.
pub fn schema_errors(schema: &Value, instance: &Value) -> Vec<String> {
    let wrapped = json!({
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "components": OPENAPI["components"],
        "allOf": [schema],
    });
    let validator = jsonschema::validator_for(&wrapped).unwrap();
    validator
        .iter_errors(instance)
        .map(|e| format!("{e} at {}", e.instance_path))
        .collect()
}

/// Asserts that `instance` matches `schema`.
pub fn validate(schema: &Value, instance: &Value, what: &str) {
    let errors = schema_errors(schema, instance);
    assert!(
        errors.is_empty(),
        "{what} does not match the OpenAPI document: {errors:?}\n{instance}"
    );
}

/// `value` with every float that has no fractional part written as an integer. JSON Schema
/// (2020-12, §6.1.1 of the validation spec) counts `3.0` as an integer; the validator crate
/// does so for `"type": "integer"` but not inside a list of types (`["integer", "null"]`).
pub fn integral(value: &Value) -> Value {
    match value {
        Value::Number(n) => match n.as_f64() {
            Some(f) if n.is_f64() && f.fract() == 0.0 && f.abs() < 9.0e15 => json!(f as i64),
            _ => value.clone(),
        },
        Value::Array(items) => Value::Array(items.iter().map(integral).collect()),
        Value::Object(map) => {
            Value::Object(map.iter().map(|(k, v)| (k.clone(), integral(v))).collect())
        }
        _ => value.clone(),
    }
}

/// Checks one exchange against the document (see the module doc).
pub fn conforms(
    method: &str,
    path: &str,
    request: Option<&Value>,
    status: StatusCode,
    reply: Option<&Value>,
) {
    let error_schema = json!({"$ref": "#/components/schemas/ErrorReply"});
    // The browser client's files: served beside the API, not part of its document.
    if path == "/" || path.starts_with("/assets/") {
        return;
    }
    let Some(template) = template_of(path) else {
        // The fallback: a JSON 404 for any undocumented path.
        assert_eq!(status, StatusCode::NOT_FOUND, "{method} {path}");
        validate(&error_schema, reply.unwrap(), "the 404 of an unknown path");
        return;
    };
    let operation = &OPENAPI["paths"][&template][method.to_lowercase()];
    if operation.is_null() {
        // axum answers a known path with an undocumented method 405, without a body.
        assert_eq!(status, StatusCode::METHOD_NOT_ALLOWED, "{method} {path}");
        return;
    }
    let what = format!("{method} {template} -> {}", status.as_u16());
    let response = &operation["responses"][status.as_str()];
    assert!(!response.is_null(), "{what}: status not documented");
    if let Some(reply) = reply {
        let schema = &response["content"]["application/json"]["schema"];
        assert!(
            !schema.is_null(),
            "{what}: a JSON reply with no documented schema"
        );
        validate(schema, reply, &format!("{what} reply"));
    }
    if status.is_success()
        && let Some(request) = request
    {
        let schema = &operation["requestBody"]["content"]["application/json"]["schema"];
        validate(schema, &integral(request), &format!("{what} request"));
    }
}

/// A reply's whole body as text.
pub async fn body_text(response: axum::response::Response) -> String {
    let bytes = response.into_body().collect().await.unwrap().to_bytes();
    String::from_utf8(bytes.to_vec()).unwrap()
}

/// `POST path` with a JSON body.
pub async fn post(router: &Router, path: &str, body: Value) -> (StatusCode, Value) {
    call(router, "POST", path, Some(body.to_string()), None).await
}

/// `GET path`.
pub async fn get(router: &Router, path: &str) -> (StatusCode, Value) {
    call(router, "GET", path, None, None).await
}

/// Creates an env, asserting 201; its id.
pub async fn create(router: &Router, body: Value) -> String {
    let (status, reply) = post(router, "/v1/envs", body).await;
    assert_eq!(status, StatusCode::CREATED, "{reply}");
    reply["env_id"].as_str().unwrap().to_string()
}

/// Asserts an error reply with this status and code and a message.
pub fn assert_error(status: StatusCode, reply: &Value, want: StatusCode, code: &str) {
    assert_eq!(status, want, "{reply}");
    assert_eq!(reply["error"]["code"], code, "{reply}");
    assert!(
        reply["error"]["message"]
            .as_str()
            .is_some_and(|m| !m.is_empty())
    );
}
