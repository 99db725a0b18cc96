//! The service's one error type: every failure is JSON `{"error": {"code", "message"}}` with the
//! status of DESIGN §4, and a request that fails changes no state.

use axum::body::Bytes;
use axum::extract::rejection::JsonRejection;
use axum::extract::{FromRequest, Request};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::error::Error;

/// An error reply.
#[derive(Debug, Clone, PartialEq)]
pub struct ApiError {
    /// HTTP status.
    pub status: StatusCode,
    /// A stable machine-readable code.
    pub code: &'static str,
    /// What went wrong, for a person.
    pub message: String,
}

impl ApiError {
    /// An error with this status, code and message.
    pub fn new(status: StatusCode, code: &'static str, message: impl Into<String>) -> Self {
        Self {
            status,
            code,
            message: message.into(),
        }
    }

    /// 500: a bug on the server's side (its details go to the log, not to the client).
    pub fn internal() -> Self {
        Self::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            "internal",
            "internal error",
        )
    }

    /// 404 for an env id that does not exist (or was deleted or reaped).
    pub fn unknown_env(id: &str) -> Self {
        Self::new(
            StatusCode::NOT_FOUND,
            "unknown_env",
            format!("no env '{id}' (deleted, reaped when idle, or never created)"),
        )
    }
}

impl From<Error> for ApiError {
    fn from(e: Error) -> Self {
        let (status, code) = match &e {
            Error::Shape { .. } => (StatusCode::UNPROCESSABLE_ENTITY, "wrong_shape"),
            Error::NonFinite { .. } => (StatusCode::UNPROCESSABLE_ENTITY, "non_finite"),
            Error::ActionOutOfBounds { .. } | Error::InitialState(_) => {
                (StatusCode::UNPROCESSABLE_ENTITY, "out_of_bounds")
            }
            Error::NeedsReset { .. } => (StatusCode::CONFLICT, "needs_reset"),
            Error::Config(_) | Error::Urdf(_) => {
                (StatusCode::UNPROCESSABLE_ENTITY, "invalid_config")
            }
            Error::UnknownPlant(_) => (StatusCode::NOT_FOUND, "unknown_plant"),
            Error::UnknownController { .. } => (StatusCode::NOT_FOUND, "unknown_controller"),
            Error::UnknownRun(_) => (StatusCode::NOT_FOUND, "unknown_run"),
            Error::UnknownEvaluation(_) => (StatusCode::NOT_FOUND, "unknown_evaluation"),
            Error::Conflict(_) => (StatusCode::CONFLICT, "conflict"),
            Error::QueueFull(_) => (StatusCode::TOO_MANY_REQUESTS, "queue_full"),
            Error::Numerical(_) => (StatusCode::UNPROCESSABLE_ENTITY, "numerical"),
            _ => (StatusCode::INTERNAL_SERVER_ERROR, "internal"),
        };
        let message = if status == StatusCode::INTERNAL_SERVER_ERROR {
            "internal error".to_string()
        } else {
            e.to_string()
        };
        Self::new(status, code, message)
    }
}

/// The body of every error reply.
#[derive(Serialize, utoipa::ToSchema)]
pub struct ErrorReply {
    /// What failed.
    pub error: ErrorDetail,
}

/// The answer every protected route may give: no or a wrong bearer token.
#[derive(utoipa::IntoResponses)]
pub enum TokenErrors {
    /// 401 `unauthorized`.
    #[response(status = 401, description = "Missing or wrong bearer token")]
    Unauthorized(ErrorReply),
}

/// The answers every route that reads a JSON body may give before it looks at the body.
#[derive(utoipa::IntoResponses)]
pub enum BodyErrors {
    /// 400 `malformed_json`.
    #[response(status = 400, description = "Malformed JSON (`malformed_json`)")]
    Malformed(ErrorReply),
    /// 413 `too_large`.
    #[response(status = 413, description = "Body over the size limit (`too_large`)")]
    TooLarge(ErrorReply),
    /// 415 `content_type`.
    #[response(status = 415, description = "Not `application/json` (`content_type`)")]
    ContentType(ErrorReply),
}

/// The `error` member of an error reply.
#[derive(Serialize, utoipa::ToSchema)]
pub struct ErrorDetail {
    /// A stable machine-readable code (`unknown_env`, `wrong_shape`, `needs_reset`, ...).
    pub code: &'static str,
    /// What went wrong, for a person.
    pub message: String,
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let body = ErrorReply {
            error: ErrorDetail {
                code: self.code,
                message: self.message,
            },
        };
        (self.status, axum::Json(body)).into_response()
    }
}

/// `axum::Json` with JSON errors: malformed JSON is 400, a body that is not a JSON object or not
/// of the route's shape 422, a body over the size limit 413, a missing content type 415.
pub struct ApiJson<T>(pub T);

/// Whether a `Content-Type` names JSON (`application/json`, or `application/*+json`).
fn is_json(content_type: Option<&axum::http::HeaderValue>) -> bool {
    let Some(mime) = content_type.and_then(|v| v.to_str().ok()) else {
        return false;
    };
    let essence = mime
        .split(';')
        .next()
        .unwrap_or_default()
        .trim()
        .to_ascii_lowercase();
    essence == "application/json"
        || (essence.starts_with("application/") && essence.ends_with("+json"))
}

impl<S: Send + Sync, T: DeserializeOwned> FromRequest<S> for ApiJson<T> {
    type Rejection = ApiError;

    async fn from_request(req: Request, state: &S) -> Result<Self, Self::Rejection> {
        if !is_json(req.headers().get(axum::http::header::CONTENT_TYPE)) {
            return Err(ApiError::new(
                StatusCode::UNSUPPORTED_MEDIA_TYPE,
                "content_type",
                "expected Content-Type: application/json",
            ));
        }
        let bytes = Bytes::from_request(req, state).await.map_err(|rejection| {
            if rejection.status() == StatusCode::PAYLOAD_TOO_LARGE {
                ApiError::new(
                    StatusCode::PAYLOAD_TOO_LARGE,
                    "too_large",
                    "the request body exceeds the size limit",
                )
            } else {
                ApiError::new(
                    StatusCode::BAD_REQUEST,
                    "bad_request",
                    rejection.body_text(),
                )
            }
        })?;
        // serde fills a struct from a JSON array too (`["pendulum", 1]`); every body here is an
        // object, as the document says, so anything else is refused before it is read.
        let first = bytes.iter().find(|b| !b.is_ascii_whitespace());
        if first != Some(&b'{') {
            let malformed = serde_json::from_slice::<serde::de::IgnoredAny>(&bytes).is_err();
            return Err(if malformed {
                ApiError::new(
                    StatusCode::BAD_REQUEST,
                    "malformed_json",
                    "the body is not JSON",
                )
            } else {
                ApiError::new(
                    StatusCode::UNPROCESSABLE_ENTITY,
                    "invalid_body",
                    "the body must be a JSON object",
                )
            });
        }
        match axum::Json::<T>::from_bytes(&bytes) {
            Ok(axum::Json(value)) => Ok(Self(value)),
            Err(rejection) => Err(match &rejection {
                JsonRejection::JsonSyntaxError(_) => ApiError::new(
                    StatusCode::BAD_REQUEST,
                    "malformed_json",
                    rejection.body_text(),
                ),
                _ => ApiError::new(
                    StatusCode::UNPROCESSABLE_ENTITY,
                    "invalid_body",
                    rejection.body_text(),
                ),
            }),
        }
    }
}
