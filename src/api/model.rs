//! The model route: drift, diffusion and Jacobians of a plant's error-state SDE, batched.

use std::sync::Arc;

use axum::Json;
use axum::extract::{Path, State};
use axum::http::StatusCode;

use crate::api::dto::{ModelQuery, ModelReply, PlantId};
use crate::api::error::{ApiError, ApiJson, BodyErrors, ErrorReply, TokenErrors};
use crate::api::limits::MAX_MODEL_BATCH;
use crate::api::{AppState, PLANTS_TAG, blocking};
use crate::model::{Evaluation, Points, Quantity};
use crate::plant;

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
    let entry = plant::entry(&id)?;
    let config = state.limits.config(entry, query.config)?;
    let n = query.states.len();
    if !(1..=MAX_MODEL_BATCH).contains(&n) {
        return Err(ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "wrong_shape",
            format!("states must hold 1..={MAX_MODEL_BATCH} points"),
        ));
    }
    let times = query.t.unwrap_or_else(|| vec![0.0; n]);
    Points::new(&times, &query.states, &query.actions)?;
    let quantities: Arc<[Quantity]> = query
        .quantities
        .unwrap_or_else(|| vec![Quantity::Drift, Quantity::Diffusion, Quantity::Jacobians])
        .into();
    let batch = Arc::new((times, query.states, query.actions));
    let models = state.models.clone();
    let model = blocking(move || {
        models
            .get(entry.id, &config.table)
            .map_err(|e| config.in_client_terms(e.into()))
    })
    .await?;
    let unmodelled = model.unmodelled();
    // The batch in slices of the work budget, each its own blocking task: no request holds a
    // blocking thread longer than a budget's worth of model evaluations.
    let slice = state.limits.model_slice(entry);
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
