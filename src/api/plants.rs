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
