//! The URDF files of the operator's `--urdf-dir`, as the browser client draws them: listed,
//! described (joints, tip), their text with each mesh named by the URL that serves it, and those
//! meshes, read only inside the directory (the same checks as `config.urdf`). All behind the
//! token: unlike the shipped robots' published files, these are the operator's.

use axum::Json;
use axum::extract::{Path, State};
use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Response};
use percent_encoding::{AsciiSet, NON_ALPHANUMERIC, utf8_percent_encode};

use crate::api::dto::{RobotInfo, UrdfFileList};
use crate::api::error::{ApiError, ErrorReply, TokenErrors};
use crate::api::limits::NetworkConfig;
use crate::api::plants::{mesh_bytes, robot_info, with_mesh_urls};
use crate::api::{AppState, PLANTS_TAG, blocking};
use crate::plant::arm::description::{ArmDescription, mesh_files};

/// `GET /v1/urdf-files`: the URDF files clients may name as `config.urdf`.
#[utoipa::path(get, path = "/v1/urdf-files", tag = PLANTS_TAG, security(("bearer" = [])),
    responses(
        (status = 200, description = "The URDF files of the server's --urdf-dir", body = UrdfFileList),
        TokenErrors,
    ))]
pub async fn urdf_files(State(state): State<AppState>) -> Result<Json<UrdfFileList>, ApiError> {
    let limits = state.limits.clone();
    let files = blocking(move || Ok(limits.urdf_files())).await?;
    Ok(Json(UrdfFileList { files }))
}

/// The URDF file `name` as `config.urdf` would accept it, and its canonical path; otherwise
/// 404 `unknown_urdf_file` saying why in the client's terms.
fn served(state: &AppState, name: &str) -> Result<(NetworkConfig, std::path::PathBuf), ApiError> {
    let mut config = serde_json::Map::new();
    config.insert("urdf".into(), name.into());
    let network = state
        .limits
        .config(&crate::plant::arm::GENERIC_ENTRY, Some(config))
        .map_err(|e| {
            ApiError::new(
                StatusCode::NOT_FOUND,
                "unknown_urdf_file",
                e.message.replacen("config.urdf: ", "", 1),
            )
        })?;
    let path = network
        .table
        .get("urdf")
        .and_then(|v| v.as_str())
        .map(std::path::PathBuf::from)
        .ok_or_else(ApiError::internal)?;
    Ok((network, path))
}

/// A URDF error in the client's terms (no server path).
fn refused(network: &NetworkConfig, e: crate::error::Error) -> ApiError {
    network.in_client_terms(ApiError::from(e))
}

/// `GET /v1/urdf-files/{file}`: the file's arm as the `arm` plant actuates it by default.
#[utoipa::path(get, path = "/v1/urdf-files/{file}", tag = PLANTS_TAG, security(("bearer" = [])),
    params(("file" = String, Path, description = "A name `GET /v1/urdf-files` lists, percent-encoded as one segment")),
    responses(
        (status = 200, description = "Its chain and joints", body = RobotInfo),
        TokenErrors,
        (status = 404, description = "No such file in the URDF directory, or none served (`unknown_urdf_file`)", body = ErrorReply),
        (status = 422, description = "A URDF the arm plant refuses (`invalid_config`)", body = ErrorReply),
    ))]
pub async fn urdf_file(
    State(state): State<AppState>,
    Path(name): Path<String>,
) -> Result<Json<RobotInfo>, ApiError> {
    let (network, path) = served(&state, &name)?;
    let info = blocking(move || {
        let arm = ArmDescription::from_urdf_file(&path, &Default::default())
            .map_err(|e| refused(&network, e))?;
        let description = format!(
            "robot '{}', {} joints, from the server's URDF directory",
            arm.name,
            arm.dof()
        );
        Ok(robot_info(&name, &description, "not stated", &arm))
    })
    .await?;
    Ok(Json(info))
}

/// What a path segment escapes: all but RFC 3986's unreserved characters (so a `/` in a name
/// stays inside its segment, and a mesh keeps its extension).
const SEGMENT: &AsciiSet = &NON_ALPHANUMERIC
    .remove(b'-')
    .remove(b'.')
    .remove(b'_')
    .remove(b'~');

/// Where the page fetches mesh `index` (named `file`) of the URDF file `name`.
fn mesh_url(name: &str, index: usize, file: &str) -> String {
    let segment = |s: &str| utf8_percent_encode(s, SEGMENT).to_string();
    format!(
        "/v1/urdf-files/{}/meshes/{index}/{}",
        segment(name),
        segment(file)
    )
}

/// `GET /v1/urdf-files/{file}/urdf`: its text, each mesh named by the URL that serves it.
#[utoipa::path(get, path = "/v1/urdf-files/{file}/urdf", tag = PLANTS_TAG, security(("bearer" = [])),
    params(("file" = String, Path, description = "A name `GET /v1/urdf-files` lists, percent-encoded as one segment")),
    responses(
        (status = 200, description = "The URDF file, its meshes' names rewritten", body = String, content_type = "application/xml"),
        TokenErrors,
        (status = 404, description = "No such file in the URDF directory, or none served (`unknown_urdf_file`)", body = ErrorReply),
    ))]
pub async fn urdf_file_text(
    State(state): State<AppState>,
    Path(name): Path<String>,
) -> Result<Response, ApiError> {
    let (network, path) = served(&state, &name)?;
    let urdf = blocking(move || {
        let text = std::fs::read_to_string(&path).map_err(|_| ApiError::internal())?;
        let meshes = mesh_files(&path).map_err(|e| refused(&network, e))?;
        Ok(with_mesh_urls(&text, &meshes, |index, file| {
            mesh_url(&name, index, file)
        }))
    })
    .await?;
    Ok(([(header::CONTENT_TYPE, "application/xml")], urdf).into_response())
}

/// `GET /v1/urdf-files/{file}/meshes/{index}/{name}`: a mesh the URDF file names, as its text
/// from `/urdf` names it.
#[utoipa::path(get, path = "/v1/urdf-files/{file}/meshes/{index}/{name}", tag = PLANTS_TAG, security(("bearer" = [])),
    params(
        ("file" = String, Path, description = "A name `GET /v1/urdf-files` lists, percent-encoded as one segment"),
        ("index" = usize, Path, description = "The mesh's index among the file's meshes, sorted by name"),
        ("name" = String, Path, description = "The mesh's file name"),
    ),
    responses(
        (status = 200, description = "The mesh file", body = Vec<u8>, content_type = "application/octet-stream"),
        TokenErrors,
        (status = 404, description = "No such file or mesh (`unknown_urdf_file`, `not_found`)", body = ErrorReply),
    ))]
pub async fn urdf_file_mesh(
    State(state): State<AppState>,
    Path((name, index, file)): Path<(String, String, String)>,
) -> Result<Response, ApiError> {
    let (urdf, mesh) = (name.clone(), file.clone());
    let missing = move |index: &str| {
        ApiError::new(
            StatusCode::NOT_FOUND,
            "not_found",
            format!("'{urdf}' has no mesh {index} named '{mesh}'"),
        )
    };
    // Parsed here, not by the extractor: a bad index is a missing mesh (404), as documented.
    let Ok(index) = index.parse::<usize>() else {
        return Err(missing(&index));
    };
    let (network, path) = served(&state, &name)?;
    let dir = state
        .limits
        .urdf_dir
        .clone()
        .ok_or_else(ApiError::internal)?;
    let bytes = blocking(move || {
        let meshes = mesh_files(&path).map_err(|e| refused(&network, e))?;
        mesh_bytes(&meshes, index, &file, &dir, || missing(&index.to_string()))
    })
    .await?;
    Ok(([(header::CONTENT_TYPE, "application/octet-stream")], bytes).into_response())
}
