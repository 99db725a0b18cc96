//! The model route: drift, diffusion and Jacobians of a plant's error-state SDE, batched.

use std::sync::Arc;

use axum::Json;
use axum::extract::{Path, State};
use axum::http::StatusCode;

use crate::api::dto::{
    KinematicsQuery, KinematicsReply, ModelQuery, ModelReply, PairDistance, PlantId, Pose,
};
use crate::api::error::{ApiError, ApiJson, BodyErrors, ErrorReply, TokenErrors};
use crate::api::limits::MAX_MODEL_BATCH;
use crate::api::{AppState, PLANTS_TAG, blocking};
use crate::model::{Evaluation, Points, Quantity};
use crate::plant;
use crate::plant::arm::ArmModel;

/// `POST /v1/plants/{plant}/model`: drift, diffusion and Jacobians of the error-state SDE at a
/// batch of (state, action, time) points.
#[utoipa::path(post, path = "/v1/plants/{plant}/model", tag = PLANTS_TAG, security(("bearer" = [])),
    params(("plant" = PlantId, Path, description = "Plant id")),
    request_body(content = ModelQuery, example = json!({
        "states": [[0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]],
        "actions": [[-1.0, -76.0, 1.0, 6.0, 1.2, 0.1, 0.1, 0.0]],
        "quantities": ["drift", "jacobians"]})),
    responses(
        (status = 200, description = "The quantities at every point", body = ModelReply),
        BodyErrors,
        TokenErrors,
        (status = 404, description = "Unknown plant (`unknown_plant`)", body = ErrorReply),
        (status = 422, description = "Wrong shapes, non-finite values, an unknown quantity or a bad config (`wrong_shape`, `non_finite`, `invalid_body`, `invalid_config`)", body = ErrorReply),
    ))]
pub async fn model_query(
    State(state): State<AppState>,
    Path(id): Path<String>,
    ApiJson(query): ApiJson<ModelQuery>,
) -> Result<Json<ModelReply>, ApiError> {
    let n = query.states.len();
    let (entry, model) = batch_model(&state, &id, query.config, "states", n, |n| {
        let times = query.t.clone().unwrap_or_else(|| vec![0.0; n]);
        Points::new(&times, &query.states, &query.actions).map(|_| ())
    })
    .await?;
    let times = query.t.unwrap_or_else(|| vec![0.0; n]);
    let quantities: Arc<[Quantity]> = query
        .quantities
        .unwrap_or_else(|| vec![Quantity::Drift, Quantity::Diffusion, Quantity::Jacobians])
        .into();
    let batch = Arc::new((times, query.states, query.actions));
    let unmodelled = model.unmodelled();
    // The batch in slices of the work budget, each its own blocking task: no request holds a
    // blocking thread longer than a budget's worth of model evaluations.
    let slice = state.limits.model_slice(entry, model.action_dim());
    let mut evaluation = Evaluation::default();
    for start in (0..n).step_by(slice) {
        let (batch, model, quantities) = (batch.clone(), model.clone(), quantities.clone());
        let part = blocking(move || {
            let (times, states, actions) = &*batch;
            let range = start..(start + slice).min(n);
            let points = Points::new(
                &times[range.clone()],
                &states[range.clone()],
                &actions[range],
            )?;
            Ok(points.evaluate(model.as_ref(), &quantities)?)
        })
        .await?;
        evaluation.extend(part);
    }
    Ok(Json(ModelReply {
        unmodelled,
        ..evaluation.into()
    }))
}

/// `POST /v1/plants/{plant}/kinematics`: the arm's forward kinematics, the tip link's world pose
/// at a batch of joint positions (the rigid-body model's, which the simulation shares).
#[utoipa::path(post, path = "/v1/plants/{plant}/kinematics", tag = PLANTS_TAG, security(("bearer" = [])),
    params(("plant" = PlantId, Path, description = "Plant id (an arm)")),
    request_body(content = KinematicsQuery, example = json!({
        "positions": [[0.0, -1.0, 1.0, 0.5, 0.0]]})),
    responses(
        (status = 200, description = "The tip's pose at every point", body = KinematicsReply),
        BodyErrors,
        TokenErrors,
        (status = 404, description = "Unknown plant, or one that is not an arm (`unknown_plant`, `no_kinematics`)", body = ErrorReply),
        (status = 422, description = "Wrong shapes, non-finite values or a bad config (`wrong_shape`, `non_finite`, `invalid_config`)", body = ErrorReply),
    ))]
pub async fn kinematics_query(
    State(state): State<AppState>,
    Path(id): Path<String>,
    ApiJson(query): ApiJson<KinematicsQuery>,
) -> Result<Json<KinematicsReply>, ApiError> {
    let n = query.positions.len();
    let (_, model) = batch_model(&state, &id, query.config, "positions", n, |_| Ok(())).await?;
    let Some(arm) = model.as_any().downcast_ref::<ArmModel>() else {
        return Err(ApiError::new(
            StatusCode::NOT_FOUND,
            "no_kinematics",
            format!("plant '{id}' is not an arm: it has no kinematics"),
        ));
    };
    let tip_link = arm.tip_link().to_string();
    let positions = query.positions;
    let (tip, clearances) = blocking(move || {
        let arm = model
            .as_any()
            .downcast_ref::<ArmModel>()
            .ok_or_else(ApiError::internal)?;
        let tip = positions
            .iter()
            .map(|q| {
                let pose = arm.rigid_body().tip_pose(q)?;
                let r = pose.rotation.to_rotation_matrix();
                let t = pose.translation.vector;
                Ok(Pose {
                    translation: [t.x, t.y, t.z],
                    rotation: std::array::from_fn(|i| std::array::from_fn(|j| r[(i, j)])),
                })
            })
            .collect::<crate::error::Result<Vec<_>>>()?;
        let clearances = positions
            .iter()
            .map(|q| {
                let pairs = arm.clearances(q)?;
                Ok(pairs.map(|pairs| {
                    pairs
                        .into_iter()
                        .map(|c| PairDistance {
                            between: c.between,
                            distance: c.distance,
                        })
                        .collect()
                }))
            })
            .collect::<crate::error::Result<Option<Vec<_>>>>()?;
        Ok((tip, clearances))
    })
    .await?;
    Ok(Json(KinematicsReply {
        tip_link,
        tip,
        clearances,
    }))
}

/// The model of plant `id` under a client's config for a batch of `n` points (`field` names the
/// batch): the batch's size and `check` (the points' shapes) refused before the model is built.
async fn batch_model(
    state: &AppState,
    id: &str,
    config: Option<serde_json::Map<String, serde_json::Value>>,
    field: &str,
    n: usize,
    check: impl FnOnce(usize) -> crate::error::Result<()>,
) -> Result<(&'static plant::PlantEntry, Arc<dyn crate::model::Dynamics>), ApiError> {
    let entry = plant::entry(id)?;
    let config = state.limits.config(entry, config)?;
    if !(1..=MAX_MODEL_BATCH).contains(&n) {
        return Err(ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "wrong_shape",
            format!("{field} must hold 1..={MAX_MODEL_BATCH} points"),
        ));
    }
    check(n)?;
    let models = state.models.clone();
    let model = blocking(move || {
        models
            .get(entry.id, &config.table)
            .map_err(|e| config.in_client_terms(e.into()))
    })
    .await?;
    Ok((entry, model))
}
