//! The browser client (`web-client/`): its built files, embedded at compile time from
//! `web-client/dist` (rebuilt by `npm run build` there), served at `/` and `/assets/`. They hold
//! no data, so they are served without the token; everything the page shows comes from the
//! protected routes, with the token the page asks for. The shipped robots' meshes are served
//! beside them (`/robots/...`), published files the page's URDF names.

use axum::Router;
use axum::extract::Path;
use axum::http::header;
use axum::response::{IntoResponse, Response};
use axum::routing::get;

use crate::api::AppState;
use crate::api::error::ApiError;

static DIST: include_dir::Dir<'static> =
    include_dir::include_dir!("$CARGO_MANIFEST_DIR/web-client/dist");

/// The page's routes.
pub fn routes() -> Router<AppState> {
    Router::new()
        .route("/", get(|| async { file("index.html") }))
        .route(
            "/assets/{*path}",
            get(|Path(path): Path<String>| async move { file(&format!("assets/{path}")) }),
        )
        .route("/robots/{robot}/meshes/{index}/{file}", get(robot_mesh))
}

/// A shipped robot's mesh, as the page's URDF (`GET /v1/robots/{robot}/urdf`) names it:
/// published files, served without the token as the page's own are (the page's mesh loader
/// sends none).
async fn robot_mesh(Path((robot, index, name)): Path<(String, usize, String)>) -> Response {
    let bytes = crate::api::blocking(move || {
        crate::api::plants::robot_mesh(&robot, index, &name).map(|b| (name, b))
    })
    .await;
    match bytes {
        Ok((name, bytes)) => (
            [
                (header::CONTENT_TYPE, content_type(&name)),
                (header::CACHE_CONTROL, "public, max-age=86400"),
            ],
            bytes,
        )
            .into_response(),
        Err(e) => e.into_response(),
    }
}

fn content_type(path: &str) -> &'static str {
    match path.rsplit('.').next() {
        Some("html") => "text/html; charset=utf-8",
        Some("js") => "text/javascript; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        Some("svg") => "image/svg+xml",
        Some("png") => "image/png",
        Some("stl") | Some("STL") => "model/stl",
        Some("dae") => "model/vnd.collada+xml",
        _ => "application/octet-stream",
    }
}

fn file(path: &str) -> Response {
    match DIST.get_file(path) {
        // The assets' names carry a hash of their contents: cached for good; the page itself
        // is looked at again each time, so a new build shows at once.
        Some(file) => {
            let cache = if path.starts_with("assets/") {
                "public, max-age=31536000, immutable"
            } else {
                "no-cache"
            };
            (
                [
                    (header::CONTENT_TYPE, content_type(path)),
                    (header::CACHE_CONTROL, cache),
                ],
                file.contents(),
            )
                .into_response()
        }
        None => ApiError::new(
            axum::http::StatusCode::NOT_FOUND,
            "not_found",
            format!("the browser client has no file '{path}'"),
        )
        .into_response(),
    }
}
