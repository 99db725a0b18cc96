//! The plant routes: the plants this server runs, their specs and default configs.

use axum::Json;
use axum::extract::Path;
use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Response};

use crate::api::PLANTS_TAG;
use crate::api::dto::{
    ControllerInfo, ModelDims, PlantDetail, PlantId, PlantList, RobotInfo, RobotJoint, RobotList,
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
    let robots = plant::arm::robots::ROBOTS
        .iter()
        .map(|robot| {
            let arm = plant::arm::description::ArmDescription::from_urdf_str(
                robot.urdf,
                &Default::default(),
            )?;
            Ok(robot_info(
                robot.name,
                robot.description,
                robot.licence,
                &arm,
            ))
        })
        .collect::<crate::error::Result<_>>()?;
    Ok(Json(RobotList { robots }))
}

/// What `GET /v1/robots` says of a robot: `arm` as the `arm` plant actuates it by default.
pub fn robot_info(
    name: &str,
    description: &str,
    licence: &str,
    arm: &plant::arm::description::ArmDescription,
) -> RobotInfo {
    let finite = |x: f64| x.is_finite().then_some(x);
    RobotInfo {
        name: name.into(),
        description: description.into(),
        licence: licence.into(),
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
    }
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
    let controllers = crate::control::controllers_for(plant.as_ref(), &Default::default())
        .into_iter()
        .map(|entry| ControllerInfo {
            name: entry.name.into(),
            description: entry.description.into(),
        })
        .collect();
    Ok(Json(PlantDetail {
        controllers,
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
    let urdf = with_mesh_urls(robot.urdf, &robot.meshes()?, |index, file| {
        mesh_url(robot.name, index, file)
    });
    Ok(([(header::CONTENT_TYPE, "application/xml")], urdf).into_response())
}

/// `urdf` with every mesh of `meshes` (as [`plant::arm::description::mesh_files`] lists them)
/// named by `url(index, file name)`.
pub fn with_mesh_urls(
    urdf: &str,
    meshes: &[(String, std::path::PathBuf)],
    url: impl Fn(usize, &str) -> String,
) -> String {
    let mut urdf = urdf.to_string();
    for (index, (mesh, _)) in meshes.iter().enumerate() {
        urdf = urdf.replace(
            &format!("filename=\"{mesh}\""),
            &format!("filename=\"{}\"", url(index, file_name(mesh))),
        );
    }
    urdf
}

/// The bytes of mesh `index` of `meshes` if it is named `file` and lies under `root` (a file
/// the URDF names, never one a request names); `missing` otherwise.
pub fn mesh_bytes(
    meshes: &[(String, std::path::PathBuf)],
    index: usize,
    file: &str,
    root: &std::path::Path,
    missing: impl Fn() -> ApiError,
) -> Result<Vec<u8>, ApiError> {
    let (mesh, path) = meshes.get(index).ok_or_else(&missing)?;
    let root = root.canonicalize().map_err(|_| missing())?;
    let path = path.canonicalize().map_err(|_| missing())?;
    if file_name(mesh) != file || !path.starts_with(&root) {
        return Err(missing());
    }
    std::fs::read(path).map_err(|_| missing())
}

/// The bytes of mesh `index` of shipped robot `name` if it is named `file` and lies in the
/// robots directory.
pub fn robot_mesh(name: &str, index: usize, file: &str) -> Result<Vec<u8>, ApiError> {
    let missing = || {
        ApiError::new(
            StatusCode::NOT_FOUND,
            "not_found",
            format!("robot '{name}' has no mesh {index} named '{file}'"),
        )
    };
    let meshes = shipped(name)?.meshes()?;
    mesh_bytes(
        &meshes,
        index,
        file,
        &plant::arm::robots::robots_dir(),
        missing,
    )
}
