//! The plant routes: the plants this server runs, their specs and default configs.

use axum::Json;
use axum::extract::Path;
use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Response};

use crate::api::PLANTS_TAG;
use crate::api::dto::{
    ModelDims, PlantDetail, PlantId, PlantList, RobotInfo, RobotJoint, RobotList,
};
use crate::api::error::{ApiError, ErrorReply, TokenErrors};
use crate::plant;

/// `GET /v1/plants`.
#[utoipa::path(get, path = "/v1/plants", tag = PLANTS_TAG, security(("bearer" = [])),
    responses(
        (status = 200, description = "The plants this server runs", body = PlantList),
        TokenErrors,
    ))]
pub async fn plants() -> Result<Json<PlantList>, ApiError> {
    Ok(Json(PlantList {
        plants: plant::default_specs()?,
    }))
}

/// `GET /v1/robots`: the shipped robots the `arm` plant simulates by name, with their joints.
#[utoipa::path(get, path = "/v1/robots", tag = PLANTS_TAG, security(("bearer" = [])),
    responses(
        (status = 200, description = "The shipped robots", body = RobotList),
        TokenErrors,
    ))]
pub async fn robots() -> Result<Json<RobotList>, ApiError> {
    let finite = |x: f64| x.is_finite().then_some(x);
    let robots = plant::arm::robots::ROBOTS
        .iter()
        .map(|robot| {
            let arm = plant::arm::description::ArmDescription::from_urdf_str(
                robot.urdf,
                &Default::default(),
            )?;
            Ok(RobotInfo {
                name: robot.name.into(),
                description: robot.description.into(),
                licence: robot.licence.into(),
                root_link: arm.base.clone(),
                tip_link: arm.tip.clone(),
                joints: arm
                    .joints
                    .iter()
                    .map(|j| RobotJoint {
                        name: j.name.clone(),
                        kind: j.kind,
                        lower: finite(j.lower),
                        upper: finite(j.upper),
                        effort: j.effort,
                        velocity: j.velocity,
                    })
                    .collect(),
            })
        })
        .collect::<crate::error::Result<_>>()?;
    Ok(Json(RobotList { robots }))
}

/// `GET /v1/plants/{plant}`: the spec, the default config, and the model's dimensions.
#[utoipa::path(get, path = "/v1/plants/{plant}", tag = PLANTS_TAG, security(("bearer" = [])),
    params(("plant" = PlantId, Path, description = "Plant id")),
    responses(
        (status = 200, description = "The plant", body = PlantDetail),
        TokenErrors,
        (status = 404, description = "Unknown plant (`unknown_plant`)", body = ErrorReply),
    ))]
pub async fn plant_spec(Path(id): Path<String>) -> Result<Json<PlantDetail>, ApiError> {
    let plant = plant::build_plant(&id, &toml::Table::new())?;
    let model = plant.dynamics();
    Ok(Json(PlantDetail {
        spec: plant.spec().clone(),
        config: plant::effective_config(&id, &toml::Table::new())?,
        model: ModelDims {
            state_dim: model.state_dim(),
            action_dim: model.action_dim(),
            noise_dim: model.noise_dim(),
        },
    }))
}

/// `GET /v1/plants/{plant}/urdf`: the built-in robot description the plant is simulated from
/// (the browser client draws the arm from it).
#[utoipa::path(get, path = "/v1/plants/{plant}/urdf", tag = PLANTS_TAG, security(("bearer" = [])),
    params(("plant" = PlantId, Path, description = "Plant id")),
    responses(
        (status = 200, description = "The URDF file", body = String, content_type = "application/xml"),
        TokenErrors,
        (status = 404, description = "Unknown plant, or one without a URDF (`unknown_plant`, `no_urdf`)", body = ErrorReply),
    ))]
pub async fn plant_urdf(Path(id): Path<String>) -> Result<Response, ApiError> {
    let urdf = plant::entry(&id)?.urdf.ok_or_else(|| {
        ApiError::new(
            StatusCode::NOT_FOUND,
            "no_urdf",
            format!("plant '{id}' is not described by a URDF file"),
        )
    })?;
    Ok(([(header::CONTENT_TYPE, "application/xml")], urdf).into_response())
}

/// The shipped robot `name`, or 404 `unknown_robot`.
fn shipped(name: &str) -> Result<&'static plant::arm::robots::Robot, ApiError> {
    plant::arm::robots::find(name)
        .map_err(|e| ApiError::new(StatusCode::NOT_FOUND, "unknown_robot", e.to_string()))
}

/// Where the page fetches mesh `index` of robot `robot` (named `file`): `web.rs` serves it.
pub fn mesh_url(robot: &str, index: usize, file: &str) -> String {
    format!("/robots/{robot}/meshes/{index}/{file}")
}

/// The last component of a mesh's name.
pub fn file_name(mesh: &str) -> &str {
    mesh.rsplit('/').next().unwrap_or(mesh)
}

/// `GET /v1/robots/{robot}/urdf`: a shipped robot's URDF as the browser client draws it, each
/// mesh named by the URL the service serves it at (`/robots/{robot}/meshes/...`).
#[utoipa::path(get, path = "/v1/robots/{robot}/urdf", tag = PLANTS_TAG, security(("bearer" = [])),
    params(("robot" = String, Path, description = "A shipped robot (`GET /v1/robots`)")),
    responses(
        (status = 200, description = "The URDF file, its meshes' names rewritten", body = String, content_type = "application/xml"),
        TokenErrors,
        (status = 404, description = "Not a shipped robot (`unknown_robot`)", body = ErrorReply),
    ))]
pub async fn robot_urdf(Path(name): Path<String>) -> Result<Response, ApiError> {
    let robot = shipped(&name)?;
    let mut urdf = robot.urdf.to_string();
    for (index, (mesh, _)) in robot.meshes()?.iter().enumerate() {
        let url = mesh_url(robot.name, index, file_name(mesh));
        urdf = urdf.replace(
            &format!("filename=\"{mesh}\""),
            &format!("filename=\"{url}\""),
        );
    }
    Ok(([(header::CONTENT_TYPE, "application/xml")], urdf).into_response())
}

/// The bytes of mesh `index` of shipped robot `name` if it is named `file` and lies in the
/// robots directory (a file the robot's own URDF names, never one a request names).
pub fn robot_mesh(name: &str, index: usize, file: &str) -> Result<Vec<u8>, ApiError> {
    let missing = || {
        ApiError::new(
            StatusCode::NOT_FOUND,
            "not_found",
            format!("robot '{name}' has no mesh {index} named '{file}'"),
        )
    };
    let meshes = shipped(name)?.meshes()?;
    let (mesh, path) = meshes.get(index).ok_or_else(missing)?;
    let root = plant::arm::robots::robots_dir()
        .canonicalize()
        .map_err(|_| missing())?;
    let path = path.canonicalize().map_err(|_| missing())?;
    if file_name(mesh) != file || !path.starts_with(&root) {
        return Err(missing());
    }
    std::fs::read(path).map_err(|_| missing())
}
