//! The service's one error type: every failure is JSON `{"error": {"code", "message"}}` with the
//! status of DESIGN §4, and a request that fails changes no state.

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
            Error::ActionOutOfBounds { .. } => (StatusCode::UNPROCESSABLE_ENTITY, "out_of_bounds"),
            Error::NeedsReset { .. } => (StatusCode::CONFLICT, "needs_reset"),
            Error::Config(_) | Error::Urdf(_) => {
                (StatusCode::UNPROCESSABLE_ENTITY, "invalid_config")
            }
            Error::UnknownPlant(_) => (StatusCode::NOT_FOUND, "unknown_plant"),
            Error::UnknownController { .. } => (StatusCode::NOT_FOUND, "unknown_controller"),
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

/// `axum::Json` with JSON errors: malformed JSON is 400, a body of the wrong shape 422, a body
/// over the size limit 413, a missing content type 415.
pub struct ApiJson<T>(pub T);

impl<S: Send + Sync, T: DeserializeOwned> FromRequest<S> for ApiJson<T> {
    type Rejection = ApiError;

    async fn from_request(req: Request, state: &S) -> Result<Self, Self::Rejection> {
        match axum::Json::<T>::from_request(req, state).await {
            Ok(axum::Json(value)) => Ok(Self(value)),
            Err(rejection) => Err(match &rejection {
                JsonRejection::JsonSyntaxError(_) => ApiError::new(
                    StatusCode::BAD_REQUEST,
                    "malformed_json",
                    rejection.body_text(),
                ),
                JsonRejection::JsonDataError(_) => ApiError::new(
                    StatusCode::UNPROCESSABLE_ENTITY,
                    "invalid_body",
                    rejection.body_text(),
                ),
                JsonRejection::MissingJsonContentType(_) => ApiError::new(
                    StatusCode::UNSUPPORTED_MEDIA_TYPE,
                    "content_type",
                    "expected Content-Type: application/json",
                ),
                _ if rejection.status() == StatusCode::PAYLOAD_TOO_LARGE => ApiError::new(
                    StatusCode::PAYLOAD_TOO_LARGE,
                    "too_large",
                    "the request body exceeds the size limit",
                ),
                _ => ApiError::new(
                    StatusCode::BAD_REQUEST,
                    "bad_request",
                    rejection.body_text(),
                ),
            }),
        }
    }
}
