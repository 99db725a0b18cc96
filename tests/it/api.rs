//! Black-box tests of the HTTP API, driving the router directly: every endpoint, every error
//! class with its status and an unchanged env, vector autoreset modes, model queries and
//! determinism against the in-process plant. Every exchange is also checked against the OpenAPI
//! document the server serves: the reply's status must be documented for its route and its body
//! must validate against the documented schema, and every accepted request body must validate
//! against the documented request schema.

use crate::common;

use axum::Router;
use axum::body::Body;
use axum::http::{Request, StatusCode};
use common::api::*;
use mtlhrl::api::ServeConfig;
use mtlhrl::plant::hyperchaos::{Hyperchaos8d, Hyperchaos8dConfig};
use mtlhrl::plant::{Plant, ResetOptions};
use serde_json::{Value, json};
use tower::ServiceExt;

#[tokio::test]
async fn health_plants_and_specs() {
    let r = router();
    let (status, health) = get(&r, "/v1/health").await;
    assert_eq!(
        (status, health["status"].as_str()),
        (StatusCode::OK, Some("ok"))
    );
    let (_, plants) = get(&r, "/v1/plants").await;
    let ids: Vec<&str> = plants["plants"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["id"].as_str().unwrap())
        .collect();
    assert_eq!(ids, ["hyperchaos8d", "arm5dof", "arm", "pendulum"]);
    let (status, spec) = get(&r, "/v1/plants/arm5dof").await;
    assert_eq!(status, StatusCode::OK);
    assert_eq!(
        spec["spec"]["action_space"]["high"],
        json!([80.0, 150.0, 80.0, 30.0, 10.0])
    );
    assert_eq!(spec["spec"]["observation_space"]["low"][0], Value::Null);
    assert_eq!(spec["config"]["substeps"], 4);
    // Its controllers, from the one table (src/control/mod.rs), and each one runs a live
    // episode; hyperchaos8d's are its own.
    let names = |spec: &Value| -> Vec<String> {
        spec["controllers"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["name"].as_str().unwrap().to_string())
            .collect()
    };
    assert_eq!(
        names(&spec),
        ["reference", "computed_torque", "pd", "zero", "random"]
    );
    for controller in names(&spec) {
        let id = create(&r, json!({"plant": "arm5dof"})).await;
        let (status, reply) = post(
            &r,
            &format!("/v1/envs/{id}/live"),
            json!({"controller": controller, "steps": 2}),
        )
        .await;
        assert_eq!(status, StatusCode::CREATED, "{controller}: {reply}");
        assert_eq!(reply["frame"]["step"], 2, "{controller}: {reply}");
    }
    let (_, chaos) = get(&r, "/v1/plants/hyperchaos8d").await;
    assert_eq!(
        names(&chaos),
        ["reference", "feedback_lqr", "zero", "random"]
    );
    let (status, reply) = get(&r, "/v1/plants/nope").await;
    assert_error(status, &reply, StatusCode::NOT_FOUND, "unknown_plant");
    let (status, reply) = get(&r, "/nowhere").await;
    assert_error(status, &reply, StatusCode::NOT_FOUND, "not_found");
}

#[tokio::test]
async fn an_episode_over_http_is_the_in_process_episode_bit_for_bit() {
    let r = router();
    let id = create(&r, json!({"plant": "hyperchaos8d"})).await;
    let (status, reset) = post(&r, &format!("/v1/envs/{id}/reset"), json!({"seed": 7})).await;
    assert_eq!(status, StatusCode::OK);
    let mut local = Hyperchaos8d::new(Hyperchaos8dConfig::default()).unwrap();
    let local_reset = local.reset(Some(7), &ResetOptions::default()).unwrap();
    assert_eq!(serde_json::to_value(&local_reset).unwrap(), reset);
    for k in 0..50 {
        let action: Vec<f64> = (0..8)
            .map(|i| {
                [-1.0, -76.0, 1.0, 6.0, 1.2, 0.1, 0.1, 0.0][i] + (k as f64 * 0.3 + i as f64).sin()
            })
            .collect();
        let (status, step) = post(
            &r,
            &format!("/v1/envs/{id}/step"),
            json!({"action": action}),
        )
        .await;
        assert_eq!(status, StatusCode::OK);
        let expected = serde_json::to_value(local.step(&action).unwrap()).unwrap();
        // Regression: serde_json parses floats exactly only with its `float_roundtrip` feature;
        // without it actions and replies were off in the last digit and replays not bit-identical.
        assert_eq!(step, expected, "step {k}");
    }
    let (status, state) = get(&r, &format!("/v1/envs/{id}/state")).await;
    assert_eq!(status, StatusCode::OK);
    assert_eq!(state, serde_json::to_value(local.info().unwrap()).unwrap());
    let (status, _) = call(&r, "DELETE", &format!("/v1/envs/{id}"), None, None).await;
    assert_eq!(status, StatusCode::NO_CONTENT);
    let (status, reply) = get(&r, &format!("/v1/envs/{id}/state")).await;
    assert_error(status, &reply, StatusCode::NOT_FOUND, "unknown_env");
}

#[tokio::test]
async fn a_randomized_plant_reports_what_it_drew_and_its_model_stays_nominal() {
    let r = router();
    let config = json!({"input_gain": [1.0, 2.0], "gamma_scale": 1.1});
    let (status, created) = post(
        &r,
        "/v1/envs",
        json!({"plant": "hyperchaos8d", "seed": 4, "config": config}),
    )
    .await;
    assert_eq!(status, StatusCode::CREATED, "{created}");
    assert_eq!(
        created["spec"]["unmodelled"],
        json!(["gamma_scale", "input_gain"])
    );
    // The parameters in process with the same seed are the ones served, and the state says them.
    let mut local = Hyperchaos8d::new(Hyperchaos8dConfig {
        input_gain: mtlhrl::plant::randomization::Parameter::Drawn([1.0, 2.0]),
        gamma_scale: mtlhrl::plant::randomization::Parameter::Fixed(1.1),
        ..Default::default()
    })
    .unwrap();
    let drawn = local
        .reset(Some(4), &ResetOptions::default())
        .unwrap()
        .info
        .parameters
        .unwrap();
    assert_eq!(
        created["info"]["parameters"],
        serde_json::to_value(&drawn).unwrap()
    );
    let gains = drawn["input_gain"].clone();
    assert!(gains.iter().all(|g| (1.0..2.0).contains(g)) && gains.windows(2).any(|w| w[0] != w[1]));
    let gamma = Hyperchaos8dConfig::default().gamma.map(|g| g * 1.1);
    assert_eq!(drawn["gamma"], gamma);
    let id = created["env_id"].as_str().unwrap();
    let (_, state) = get(&r, &format!("/v1/envs/{id}/state")).await;
    assert_eq!(state["parameters"], created["info"]["parameters"]);
    // A reset's `parameter_seed` fixes the draw, whatever the episode's seed.
    let reset = format!("/v1/envs/{id}/reset");
    let fixed = |seed: u64| json!({"seed": seed, "options": {"parameter_seed": 7}});
    let (_, one) = post(&r, &reset, fixed(1)).await;
    let (_, two) = post(&r, &reset, fixed(2)).await;
    assert_eq!(one["info"]["parameters"], two["info"]["parameters"]);
    assert_ne!(one["info"]["parameters"], created["info"]["parameters"]);
    // The model route answers with the nominal model under the same config.
    let query = |config: Value| {
        let (states, actions) = (vec![vec![0.1; 8]], vec![vec![1.0; 8]]);
        json!({"states": states, "actions": actions, "quantities": ["drift"], "config": config})
    };
    let (_, randomized) = post(&r, "/v1/plants/hyperchaos8d/model", query(config)).await;
    let (_, nominal) = post(&r, "/v1/plants/hyperchaos8d/model", query(json!({}))).await;
    assert_eq!(randomized["drift"], nominal["drift"]);
    // ... and names what it leaves out.
    let named = |reply: &Value| -> Vec<String> {
        let lines = reply["unmodelled"].as_array().cloned().unwrap_or_default();
        lines
            .iter()
            .map(|l| l.as_str().unwrap().split(':').next().unwrap().to_string())
            .collect()
    };
    assert_eq!(named(&randomized), ["gamma_scale", "input_gain"]);
    assert!(named(&nominal).is_empty());
    // A nominal plant's replies carry neither (the document's replies are unchanged).
    let (_, plain) = post(&r, "/v1/envs", json!({"plant": "hyperchaos8d", "seed": 4})).await;
    assert!(plain["spec"].get("unmodelled").is_none() && plain["info"].get("parameters").is_none());
    // The arm's keys alike: a payload drawn, a delay fixed, served as in process.
    let arm = json!({"payload_mass": [0.5, 2.0], "torque_delay": 2});
    let (status, created) = post(
        &r,
        "/v1/envs",
        json!({"plant": "arm5dof", "seed": 4, "config": arm}),
    )
    .await;
    assert_eq!(status, StatusCode::CREATED, "{created}");
    assert_eq!(
        created["spec"]["unmodelled"],
        json!(["payload_mass", "torque_delay"])
    );
    let table: toml::Table = serde_json::from_value(arm.clone()).unwrap();
    let mut local = mtlhrl::plant::build_plant("arm5dof", &table).unwrap();
    let drawn = local
        .reset(Some(4), &ResetOptions::default())
        .unwrap()
        .info
        .parameters;
    assert_eq!(
        created["info"]["parameters"],
        serde_json::to_value(&drawn).unwrap()
    );
    assert_eq!(created["info"]["parameters"]["torque_delay"], json!([2.0]));
    let query = json!({"states": [vec![0.1; 10]], "actions": [vec![1.0; 5]], "quantities": ["drift"], "config": arm});
    let (_, model) = post(&r, "/v1/plants/arm5dof/model", query).await;
    assert_eq!(named(&model), ["payload_mass", "torque_delay"]);
}

#[tokio::test]
async fn every_bad_request_gets_its_status_and_changes_nothing() {
    let r = router();
    let id = create(&r, json!({"plant": "hyperchaos8d", "seed": 1})).await;
    let step = format!("/v1/envs/{id}/step");
    let state = format!("/v1/envs/{id}/state");
    let (_, before) = get(&r, &state).await;
    let bad: Vec<(Option<String>, StatusCode, &str)> = vec![
        (
            Some("{\"action\": [1, 2".into()),
            StatusCode::BAD_REQUEST,
            "malformed_json",
        ),
        (
            Some(json!({"action": vec![0.0; 7]}).to_string()),
            StatusCode::UNPROCESSABLE_ENTITY,
            "wrong_shape",
        ),
        (
            Some(json!({"action": "fast"}).to_string()),
            StatusCode::UNPROCESSABLE_ENTITY,
            "wrong_shape",
        ),
        (
            Some(json!({"action": [0, 0, 0, "NaN", 0, 0, 0, 0]}).to_string()),
            StatusCode::UNPROCESSABLE_ENTITY,
            "wrong_shape",
        ),
        (
            Some("{\"action\": [0, 0, 0, 1e999, 0, 0, 0, 0]}".into()),
            StatusCode::UNPROCESSABLE_ENTITY,
            "non_finite",
        ),
        (
            Some(json!({"action": vec![0.0; 8], "extra": 1}).to_string()),
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_body",
        ),
        (
            Some(json!({}).to_string()),
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_body",
        ),
        // serde would fill the body's struct from an array; the document says object.
        (
            Some(json!([vec![0.0; 8]]).to_string()),
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_body",
        ),
        (
            Some("  [oops".into()),
            StatusCode::BAD_REQUEST,
            "malformed_json",
        ),
        (
            Some(String::new()),
            StatusCode::BAD_REQUEST,
            "malformed_json",
        ),
    ];
    for (body, want, code) in bad {
        let (status, reply) = call(&r, "POST", &step, body.clone(), None).await;
        assert_error(status, &reply, want, code);
        assert_eq!(get(&r, &state).await.1, before, "{body:?} changed the env");
    }
    let (status, reply) = call(&r, "POST", &step, None, None).await;
    assert_error(
        status,
        &reply,
        StatusCode::UNSUPPORTED_MEDIA_TYPE,
        "content_type",
    );
    let (status, reply) = post(&r, "/v1/envs/0000/step", json!({"action": vec![0.0; 8]})).await;
    assert_error(status, &reply, StatusCode::NOT_FOUND, "unknown_env");
    let (status, reply) = post(
        &r,
        "/v1/envs",
        json!({"plant": "hyperchaos8d", "config": {"dt": -1}}),
    )
    .await;
    assert_error(
        status,
        &reply,
        StatusCode::UNPROCESSABLE_ENTITY,
        "invalid_config",
    );
    let (status, reply) = post(
        &r,
        "/v1/envs",
        json!({"plant": "hyperchaos8d", "config": {"dtt": 1}}),
    )
    .await;
    assert_error(
        status,
        &reply,
        StatusCode::UNPROCESSABLE_ENTITY,
        "invalid_config",
    );
    let (status, reply) = post(&r, "/v1/envs", json!({"plant": "nope"})).await;
    assert_error(status, &reply, StatusCode::NOT_FOUND, "unknown_plant");
    let (status, reply) = post(
        &r,
        &format!("/v1/envs/{id}/reset"),
        json!({"options": {"initial_state": [1.0]}}),
    )
    .await;
    assert_error(
        status,
        &reply,
        StatusCode::UNPROCESSABLE_ENTITY,
        "wrong_shape",
    );
    assert_eq!(get(&r, &state).await.1, before);
    // A good step still works and equals the in-process one: nothing was consumed.
    let mut local = Hyperchaos8d::new(Hyperchaos8dConfig::default()).unwrap();
    local.reset(Some(1), &ResetOptions::default()).unwrap();
    let (_, reply) = post(&r, &step, json!({"action": vec![0.0; 8]})).await;
    assert_eq!(
        reply,
        serde_json::to_value(local.step(&[0.0; 8]).unwrap()).unwrap()
    );
}

#[tokio::test]
async fn stepping_an_ended_episode_is_a_conflict() {
    let r = router();
    let id = create(
        &r,
        json!({"plant": "hyperchaos8d", "seed": 0, "config": {"horizon": 0.02}}),
    )
    .await;
    let step = format!("/v1/envs/{id}/step");
    assert_eq!(
        post(&r, &step, json!({"action": vec![0.0; 8]})).await.1["truncated"],
        false
    );
    assert_eq!(
        post(&r, &step, json!({"action": vec![0.0; 8]})).await.1["truncated"],
        true
    );
    let (status, reply) = post(&r, &step, json!({"action": vec![0.0; 8]})).await;
    assert_error(status, &reply, StatusCode::CONFLICT, "needs_reset");
    let fresh = create(&r, json!({"plant": "arm5dof"})).await;
    let (status, reply) = post(
        &r,
        &format!("/v1/envs/{fresh}/step"),
        json!({"action": vec![0.0; 5]}),
    )
    .await;
    assert_error(status, &reply, StatusCode::CONFLICT, "needs_reset");
}

#[tokio::test]
async fn limits_on_bodies_envs_and_tokens() {
    let r = router_with(ServeConfig {
        max_plants: 3,
        max_body_bytes: 1024,
        token: Some("s3cret".into()),
        ..Default::default()
    });
    let authed = |method: &'static str, path: String, body: Value| {
        let r = r.clone();
        async move { call(&r, method, &path, Some(body.to_string()), Some("s3cret")).await }
    };
    let (status, reply) = post(&r, "/v1/envs", json!({"plant": "hyperchaos8d"})).await;
    assert_error(status, &reply, StatusCode::UNAUTHORIZED, "unauthorized");
    // A wrong token, and the right one's prefix, extension and the empty one (what a
    // constant-time comparison of unequal lengths must still refuse).
    for wrong in ["wrong", "s3cre", "s3cret!", ""] {
        let (status, reply) = call(
            &r,
            "POST",
            "/v1/envs",
            Some(json!({"plant": "hyperchaos8d"}).to_string()),
            Some(wrong),
        )
        .await;
        assert_error(status, &reply, StatusCode::UNAUTHORIZED, "unauthorized");
    }
    assert_eq!(
        get(&r, "/v1/health").await.0,
        StatusCode::OK,
        "health needs no token"
    );
    assert_eq!(
        get(&r, "/openapi.json").await.0,
        StatusCode::OK,
        "the API document needs no token"
    );
    assert_eq!(get(&r, "/metrics").await.0, StatusCode::UNAUTHORIZED);
    let (status, reply) = authed(
        "POST",
        "/v1/envs".into(),
        json!({"plant": "hyperchaos8d", "num_envs": 2}),
    )
    .await;
    assert_eq!(status, StatusCode::CREATED, "{reply}");
    let (status, reply) = authed(
        "POST",
        "/v1/envs".into(),
        json!({"plant": "hyperchaos8d", "num_envs": 2}),
    )
    .await;
    assert_error(
        status,
        &reply,
        StatusCode::TOO_MANY_REQUESTS,
        "too_many_envs",
    );
    let (status, reply) = authed(
        "POST",
        "/v1/envs".into(),
        json!({"plant": "hyperchaos8d", "config": {"gamma": vec![1.0; 400]}}),
    )
    .await;
    assert_error(status, &reply, StatusCode::PAYLOAD_TOO_LARGE, "too_large");
    assert_eq!(
        r.clone()
            .oneshot(Request::get("/v1/health").body(Body::empty()).unwrap())
            .await
            .unwrap()
            .status(),
        StatusCode::OK
    );
}

#[tokio::test]
async fn every_post_route_refuses_a_body_over_the_limit() {
    let data = common::scratch("api-body-limit");
    let r = router_with(ServeConfig {
        max_body_bytes: 1024,
        data_dir: Some(data.clone()),
        max_runs: 0,
        ..Default::default()
    });
    // A well-formed JSON object of 2 kB: only its size is wrong.
    let body = json!({"padding": "x".repeat(2048)}).to_string();
    let document = mtlhrl::api::openapi().to_json().unwrap();
    let document: Value = serde_json::from_str(&document).unwrap();
    let mut posts = 0;
    for (path, item) in document["paths"].as_object().unwrap() {
        // The routes that read a body (`stop` takes none and never reads one).
        if item.pointer("/post/requestBody").is_none() {
            continue;
        }
        posts += 1;
        // Every path parameter an id that exists nowhere: the size is refused before it is read.
        let concrete = path
            .split('/')
            .map(|part| if part.starts_with('{') { "x" } else { part })
            .collect::<Vec<_>>()
            .join("/");
        let (status, reply) = call(&r, "POST", &concrete, Some(body.clone()), None).await;
        assert_eq!(
            (status, &reply["error"]["code"]),
            (StatusCode::PAYLOAD_TOO_LARGE, &json!("too_large")),
            "POST {path}: {reply}"
        );
    }
    // The envs, their steps and resets, live episodes, evaluations, kinematics, the model, the
    // policies' actions, new and resumed runs: a document that lost them would pass the loop.
    assert_eq!(posts, 10, "POST routes with a body");
    let _ = std::fs::remove_dir_all(&data);
}

#[tokio::test]
async fn vector_envs_autoreset_as_gymnasium_does() {
    let r = router();
    let horizon = json!({"horizon": 0.02});
    for (mode, expect) in [("next_step", 0), ("same_step", 1), ("disabled", 2)] {
        let id = create(&r, json!({"plant": "hyperchaos8d", "num_envs": 3, "seed": 10, "autoreset_mode": mode, "config": horizon})).await;
        let step = format!("/v1/envs/{id}/step");
        let actions = json!({"action": vec![vec![0.0; 8]; 3]});
        let first = post(&r, &step, actions.clone()).await.1;
        assert_eq!(first["truncated"], json!([false, false, false]));
        let (status, second) = post(&r, &step, actions.clone()).await;
        assert_eq!(status, StatusCode::OK);
        assert_eq!(second["truncated"], json!([true, true, true]), "{mode}");
        match expect {
            0 => {
                // The next step is the reset step: reward 0, flags false, first observation.
                let third = post(&r, &step, actions.clone()).await.1;
                assert_eq!(third["reward"], json!([0.0, 0.0, 0.0]));
                assert_eq!(third["info"][0]["autoreset"], true);
                assert_eq!(third["info"][0]["time"], 0.0);
            }
            1 => {
                assert_eq!(second["info"][1]["autoreset"], true);
                assert_eq!(second["info"][1]["time"], 0.0, "already reset");
                assert!(
                    (second["info"][1]["final_info"]["time"].as_f64().unwrap() - 0.02).abs()
                        < 1e-12
                );
                assert!(second["info"][1]["final_observation"].is_array());
            }
            _ => {
                let (status, reply) = post(&r, &step, actions.clone()).await;
                assert_error(status, &reply, StatusCode::CONFLICT, "needs_reset");
                let (status, reply) = post(
                    &r,
                    &format!("/v1/envs/{id}/reset"),
                    json!({"options": {"reset_mask": [false, true, false]}}),
                )
                .await;
                assert_eq!(
                    (status, reply["indices"].clone()),
                    (StatusCode::OK, json!([1]))
                );
            }
        }
        // Sub-env i was seeded 10 + i: its first observation equals a single env's with that seed.
        let mut local = Hyperchaos8d::new(Hyperchaos8dConfig {
            horizon: 0.02,
            ..Default::default()
        })
        .unwrap();
        local.reset(Some(12), &ResetOptions::default()).unwrap();
        assert_eq!(
            first["observation"][2],
            json!(local.step(&[0.0; 8]).unwrap().observation)
        );
    }
    let id = create(
        &r,
        json!({"plant": "hyperchaos8d", "num_envs": 2, "seed": 0}),
    )
    .await;
    let (status, reply) = post(
        &r,
        &format!("/v1/envs/{id}/step"),
        json!({"action": [vec![0.0; 8], vec![0.0; 7]]}),
    )
    .await;
    assert_error(
        status,
        &reply,
        StatusCode::UNPROCESSABLE_ENTITY,
        "wrong_shape",
    );
    let (_, state) = get(&r, &format!("/v1/envs/{id}/state")).await;
    assert!(
        state["envs"]
            .as_array()
            .unwrap()
            .iter()
            .all(|e| e["step"] == 0),
        "no sub-env moved"
    );
}

#[tokio::test]
async fn model_queries_match_the_in_process_model() {
    let r = router();
    let e = vec![0.1, -0.2, 0.3, 0.0, 0.5, -0.1, 0.2, 0.05];
    let u = vec![1.0; 8];
    let (status, reply) = post(
        &r,
        "/v1/plants/hyperchaos8d/model",
        json!({"states": [e], "actions": [u]}),
    )
    .await;
    assert_eq!(status, StatusCode::OK, "{reply}");
    let model = Hyperchaos8d::new(Hyperchaos8dConfig::default())
        .unwrap()
        .dynamics();
    let drift = model.drift(0.0, &e, &u).unwrap();
    assert_eq!(reply["drift"][0], json!(drift.as_slice()));
    let (a, _) = model.jacobians(0.0, &e, &u).unwrap();
    assert_eq!(
        reply["jacobians"]["state"][0][1],
        json!(a.row(1).iter().copied().collect::<Vec<_>>())
    );
    assert_eq!(reply["diffusion"][0][0][0], json!(-(0.1f64.sqrt())));
    let (status, reply) = post(&r, "/v1/plants/arm5dof/model", json!({"states": [vec![0.0; 10]], "actions": [vec![0.0; 5]], "t": [1.0], "quantities": ["drift"]})).await;
    assert_eq!(status, StatusCode::OK, "{reply}");
    assert_eq!(reply["drift"][0].as_array().unwrap().len(), 10);
    assert!(reply.get("diffusion").is_none());
    let (status, reply) = post(
        &r,
        "/v1/plants/arm5dof/model",
        json!({"states": [vec![0.0; 10]], "actions": [vec![0.0; 5]], "quantities": ["input_matrix"]}),
    )
    .await;
    assert_eq!(status, StatusCode::OK, "{reply}");
    let b = reply["input_matrix"][0].as_array().unwrap();
    // de/du = [0; -M^-1]: 10 x 5, zero on the position rows, negative diagonal below.
    assert_eq!(b.len(), 10);
    assert!(
        b[..5]
            .iter()
            .all(|row| row.as_array().unwrap().iter().all(|v| v == 0.0))
    );
    assert!((0..5).all(|i| b[5 + i][i].as_f64().unwrap() < 0.0));
    // The model has no contact forces: with contacts simulated the reply says so, and its
    // figures are the contact-free model's.
    assert!(reply.get("unmodelled").is_none(), "{reply}");
    let (status, simulated) = post(
        &r,
        "/v1/plants/arm5dof/model",
        json!({"states": [vec![0.0; 10]], "actions": [vec![0.0; 5]], "quantities": ["input_matrix"],
               "config": {"contacts": "simulate"}}),
    )
    .await;
    assert_eq!(status, StatusCode::OK, "{simulated}");
    assert_eq!(simulated["input_matrix"], reply["input_matrix"]);
    let unmodelled = simulated["unmodelled"].as_array().unwrap();
    assert_eq!(unmodelled.len(), 1);
    assert!(
        unmodelled[0].as_str().unwrap().starts_with("contacts:"),
        "{simulated}"
    );
    let bad = [
        (
            json!({"states": [vec![0.0; 7]], "actions": [vec![0.0; 8]]}),
            "wrong_shape",
        ),
        (
            json!({"states": [vec![0.0; 8]], "actions": []}),
            "wrong_shape",
        ),
        (
            json!({"states": [vec![0.0; 8]], "actions": [vec![0.0; 8]], "quantities": ["hessian"]}),
            "invalid_body",
        ),
    ];
    for (body, code) in bad {
        let (status, reply) = post(&r, "/v1/plants/hyperchaos8d/model", body).await;
        assert_error(status, &reply, StatusCode::UNPROCESSABLE_ENTITY, code);
    }
}

#[tokio::test]
async fn metrics_count_requests_steps_and_envs() {
    let r = router();
    let id = create(&r, json!({"plant": "hyperchaos8d", "seed": 0})).await;
    for _ in 0..3 {
        post(
            &r,
            &format!("/v1/envs/{id}/step"),
            json!({"action": vec![0.0; 8]}),
        )
        .await;
    }
    let response = r
        .clone()
        .oneshot(Request::get("/metrics").body(Body::empty()).unwrap())
        .await
        .unwrap();
    let text = body_text(response).await;
    // Whole lines: `steps_total 3` must not pass for 30.
    let lines: Vec<&str> = text.lines().collect();
    for line in [
        "mtlhrl_requests_total{route=\"/v1/envs/{env_id}/step\",status=\"200\"} 3",
        "mtlhrl_env_steps_total 3",
        "mtlhrl_live_envs 1",
    ] {
        assert!(lines.contains(&line), "{line} in\n{text}");
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn concurrent_steps_on_one_env_are_serialized_and_none_is_lost() {
    let r = router();
    let shared = create(
        &r,
        json!({"plant": "hyperchaos8d", "seed": 0, "config": {"horizon": 100.0}}),
    )
    .await;
    let own: Vec<String> = create_many(&r, 4).await;
    let mut tasks = Vec::new();
    for client in 0..8 {
        let (r, shared, own) = (r.clone(), shared.clone(), own[client % 4].clone());
        tasks.push(tokio::spawn(async move {
            for _ in 0..50 {
                let target = if client < 4 { &shared } else { &own };
                let (status, reply) = post(
                    &r,
                    &format!("/v1/envs/{target}/step"),
                    json!({"action": vec![0.0; 8]}),
                )
                .await;
                assert_eq!(status, StatusCode::OK, "{reply}");
            }
        }));
    }
    for task in tasks {
        task.await.unwrap();
    }
    // Every client sends the zero action, so any interleaving is the same episode: the final
    // states equal sequential in-process runs bit for bit (none lost, doubled or torn).
    let sequential = |seed: u64, steps: usize| {
        let mut plant = Hyperchaos8d::new(Hyperchaos8dConfig {
            horizon: 100.0,
            ..Hyperchaos8dConfig::default()
        })
        .unwrap();
        plant.reset(Some(seed), &ResetOptions::default()).unwrap();
        for _ in 0..steps {
            plant.step(&[0.0; 8]).unwrap();
        }
        serde_json::to_value(plant.info().unwrap()).unwrap()
    };
    let state = get(&r, &format!("/v1/envs/{shared}/state")).await.1;
    assert_eq!(state["step"], 200, "4 clients x 50 steps");
    assert_eq!(state, sequential(0, 200));
    for (seed, id) in own.iter().enumerate() {
        let state = get(&r, &format!("/v1/envs/{id}/state")).await.1;
        assert_eq!(
            state,
            sequential(seed as u64, 50),
            "1 client x 50 steps on env {seed}"
        );
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn resets_and_deletes_racing_steps_leave_whole_states() {
    let r = router();
    let id = create(&r, json!({"plant": "hyperchaos8d", "seed": 5})).await;
    let (_, first) = post(&r, &format!("/v1/envs/{id}/reset"), json!({"seed": 5})).await;
    let stepper = {
        let (r, id) = (r.clone(), id.clone());
        tokio::spawn(async move {
            let mut codes = Vec::new();
            for _ in 0..200 {
                let (status, reply) = post(
                    &r,
                    &format!("/v1/envs/{id}/step"),
                    json!({"action": vec![0.0; 8]}),
                )
                .await;
                assert!(
                    status == StatusCode::OK || status == StatusCode::NOT_FOUND,
                    "{status}: {reply}"
                );
                codes.push(status);
            }
            codes
        })
    };
    for _ in 0..20 {
        // A reset is whole: never a half-stepped state, always the seed's first observation.
        let (status, reset) = post(&r, &format!("/v1/envs/{id}/reset"), json!({"seed": 5})).await;
        assert_eq!(status, StatusCode::OK);
        assert_eq!(reset, first);
        tokio::task::yield_now().await;
    }
    let (status, _) = call(&r, "DELETE", &format!("/v1/envs/{id}"), None, None).await;
    assert_eq!(status, StatusCode::NO_CONTENT);
    let codes = stepper.await.unwrap();
    // Once deleted, gone for good: no step succeeds after the first 404.
    let gone = codes
        .iter()
        .position(|c| *c == StatusCode::NOT_FOUND)
        .unwrap_or(codes.len());
    assert!(
        codes[gone..].iter().all(|c| *c == StatusCode::NOT_FOUND),
        "{codes:?}"
    );
    let (status, reply) = get(&r, &format!("/v1/envs/{id}/state")).await;
    assert_error(status, &reply, StatusCode::NOT_FOUND, "unknown_env");
}

async fn create_many(r: &Router, n: usize) -> Vec<String> {
    let mut ids = Vec::new();
    for seed in 0..n {
        ids.push(
            create(
                r,
                json!({"plant": "hyperchaos8d", "seed": seed, "config": {"horizon": 100.0}}),
            )
            .await,
        );
    }
    ids
}

#[tokio::test]
async fn the_openapi_document_is_served_and_its_schemas_can_fail() {
    let r = router();
    let (status, served) = get(&r, "/openapi.json").await;
    assert_eq!(status, StatusCode::OK);
    assert_eq!(served, *OPENAPI);
    assert_eq!(served["openapi"], "3.1.0");
    let paths: Vec<&String> = served["paths"].as_object().unwrap().keys().collect();
    assert_eq!(paths.len(), 30, "{paths:?}");
    // Public routes carry no security requirement; all others name the bearer scheme.
    for (path, item) in served["paths"].as_object().unwrap() {
        for operation in item.as_object().unwrap().values() {
            let public = ["/v1/health", "/openapi.json"].contains(&path.as_str());
            assert_eq!(operation["security"].is_null(), public, "{path}");
        }
    }
    // The checker `call` runs on every exchange is only worth something if it can fail: a real
    // step reply passes, the same reply with a mistyped or a missing field does not.
    let id = create(&r, json!({"plant": "hyperchaos8d", "seed": 3})).await;
    let (_, step) = post(
        &r,
        &format!("/v1/envs/{id}/step"),
        json!({"action": vec![0.0; 8]}),
    )
    .await;
    let schema = json!({"$ref": "#/components/schemas/StepReply"});
    assert!(schema_errors(&schema, &step).is_empty());
    let mut mistyped = step.clone();
    mistyped["reward"] = json!("-0.1");
    assert!(!schema_errors(&schema, &mistyped).is_empty());
    let mut missing = step.clone();
    missing["info"].as_object_mut().unwrap().remove("state");
    assert!(!schema_errors(&schema, &missing).is_empty());
    let created = json!({"$ref": "#/components/schemas/Created"});
    assert!(!schema_errors(&created, &json!({"spec": served["paths"]})).is_empty());
}

#[test]
fn the_document_states_each_plants_config_keys_and_types() {
    let create = json!({"$ref": "#/components/schemas/CreateEnv"});
    let accepts = |body: Value| schema_errors(&create, &body).is_empty();
    // Every plant's every key, as its effective config fills them in (every shipped robot's
    // for the arm), is a config the document accepts for that plant.
    let mut configs: Vec<(&str, toml::Table)> = mtlhrl::plant::PLANTS
        .iter()
        .map(|p| {
            (
                p.id,
                mtlhrl::plant::effective_config(p.id, &toml::Table::new()).unwrap(),
            )
        })
        .collect();
    for robot in mtlhrl::plant::arm::robots::ROBOTS {
        let table = toml::Table::from_iter([("robot".to_string(), robot.name.into())]);
        configs.push((
            "arm",
            mtlhrl::plant::effective_config("arm", &table).unwrap(),
        ));
    }
    for (plant, config) in configs {
        let body = integral(&json!({"plant": plant, "config": config}));
        assert_eq!(
            schema_errors(&create, &body),
            Vec::<String>::new(),
            "{body}"
        );
    }
    // Another plant's key, and a mistyped value, are refused by the document as by the server.
    assert!(accepts(
        json!({"plant": "hyperchaos8d", "config": {"horizon": 2}})
    ));
    assert!(!accepts(
        json!({"plant": "pendulum", "config": {"horizon": 2}})
    ));
    assert!(!accepts(
        json!({"plant": "pendulum", "config": {"max_steps": "2"}})
    ));
    assert!(!accepts(
        json!({"plant": "arm", "config": {"obstacles": [{"name": "a", "xyz": [0, 0], "geometry": {"sphere": {"radius": 1}}}]}})
    ));
    assert!(accepts(
        json!({"plant": "arm", "config": {"obstacles": [{"name": "a", "xyz": [0, 0, 1], "geometry": {"sphere": {"radius": 1}}}]}})
    ));
    // Overrides name the plant's keys as `plant.KEY`; other sections are the algorithm's.
    let run = json!({"$ref": "#/components/schemas/SubmitRun"});
    let run_with = |plant: &str, key: &str| {
        schema_errors(
            &run,
            &json!({"algo": "sac", "plant": plant, "config": {key: 2}}),
        )
        .is_empty()
    };
    assert!(run_with("hyperchaos8d", "plant.horizon"));
    assert!(!run_with("pendulum", "plant.horizon"));
    assert!(run_with("pendulum", "sac.batch_size"));
    assert!(
        run_with("pendulum", "total_steps"),
        "a bare key is a [train] key"
    );
    assert!(!run_with("pendulum", "0.batch_size"), "not a section");
    assert!(
        !run_with("arm", "plant.urdf"),
        "a run opens no file a client names"
    );
    assert!(accepts(
        json!({"plant": "arm", "config": {"urdf": "ur5.urdf"}})
    ));
    assert!(accepts(json!({"plant": "pendulum", "config": null})));
    // Every key of every algorithm's effective run config (nested tables dotted, `[plant]`
    // without its path keys), as an override of a run of that algorithm, is in the document
    // with its type; the refused overrides are not.
    for algo in mtlhrl::learn::algorithms::ALGORITHMS {
        for plant in mtlhrl::plant::PLANTS {
            let spec =
                mtlhrl::learn::run::TrainSpec::from_table(*algo, plant.id, &toml::Table::new())
                    .unwrap();
            let mut config = serde_json::Map::new();
            dotted(&spec.table().unwrap(), "", &mut config);
            for key in plant.path_keys {
                config.remove(&format!("plant.{key}"));
            }
            let body = integral(&json!({"algo": algo.name(), "plant": plant.id, "config": config}));
            assert_eq!(schema_errors(&run, &body), Vec::<String>::new(), "{body}");
        }
    }
    for config in refused_run_overrides() {
        let body = json!({"algo": "sac", "plant": "pendulum", "config": config});
        assert!(!schema_errors(&run, &body).is_empty(), "{body}");
    }
    // A paired comparison needs 2 seeds.
    let evaluation = json!({"$ref": "#/components/schemas/SubmitEvaluation"});
    let paired = |seeds: u64| {
        let body =
            json!({"plant": "pendulum", "controller": "zero", "against": "random", "seeds": seeds});
        schema_errors(&evaluation, &body).is_empty()
    };
    assert!(paired(2));
    assert!(!paired(1));
}

/// A TOML table's values as `section.key` overrides name them, nested tables dotted on.
fn dotted(table: &toml::Table, prefix: &str, into: &mut serde_json::Map<String, Value>) {
    for (key, value) in table {
        let name = format!("{prefix}{key}");
        match value {
            toml::Value::Table(inner) => dotted(inner, &format!("{name}."), into),
            other => {
                into.insert(name, serde_json::to_value(other).unwrap());
            }
        }
    }
}

/// Overrides of a SAC run on the pendulum that break the document, each refused by the
/// server as well.
fn refused_run_overrides() -> Vec<Value> {
    vec![
        json!({"total_stepz": 1}),
        json!({"eval.seedz": 1}),
        json!({"sac.actor.widht": 8}),
        json!({"sac.actor.width": "wide"}),
        json!({"ppo.clip": 0.1}),
        json!({"controller.oracle": true}),
        json!({"train.total_steps": 0}),
        json!({"total_steps": 10_000_001}),
    ]
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_run_routes_answer_as_the_document_says() {
    // Without a data dir the run routes say so.
    let r = router();
    let (status, reply) = get(&r, "/v1/runs").await;
    assert_error(status, &reply, StatusCode::SERVICE_UNAVAILABLE, "no_runs");
    // With one, every exchange below is checked against the document by `call`.
    let data = std::env::temp_dir().join(format!("mtlhrl-api-runs-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&data);
    let r = router_with(ServeConfig {
        data_dir: Some(data.clone()),
        max_runs: 1,
        runner: Some(env!("CARGO_BIN_EXE_mtlhrl").into()),
        ..ServeConfig::default()
    });
    let body = json!({"algo": "ddpg", "plant": "pendulum", "seed": 2, "total_steps": 400,
        "config": {"ddpg.learning_starts": 100, "train.eval_every": 200, "train.eval_seeds": 1,
                   "ddpg.actor.width": 8, "ddpg.critic.width": 8}});
    let (status, run) = post(&r, "/v1/runs", body).await;
    assert_eq!(status, StatusCode::CREATED, "{run}");
    let id = run["run_id"].as_str().unwrap().to_string();
    for config in refused_run_overrides() {
        let body = json!({"algo": "sac", "plant": "pendulum", "config": config});
        let (status, reply) = post(&r, "/v1/runs", body.clone()).await;
        assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{body}: {reply}");
    }
    let start = std::time::Instant::now();
    let run = loop {
        let (status, run) = get(&r, &format!("/v1/runs/{id}")).await;
        assert_eq!(status, StatusCode::OK);
        if run["status"] == "finished" {
            break run;
        }
        assert_ne!(run["status"], "failed", "{run}");
        assert!(start.elapsed().as_secs() < 300, "{run}");
        tokio::time::sleep(std::time::Duration::from_millis(100)).await;
    };
    assert_eq!(run["progress"]["env_steps"], 400, "{run}");
    assert!(run["effective_config"]["ddpg"].is_object(), "{run}");
    let (_, curve) = get(&r, &format!("/v1/runs/{id}/curve")).await;
    assert_eq!(curve["points"].as_array().unwrap().len(), 2, "{curve}");
    let (_, list) = get(&r, "/v1/runs?status=finished").await;
    assert_eq!(list["runs"][0]["run_id"], id.as_str(), "{list}");
    let act = format!("/v1/policies/{id}/act");
    let (status, reply) = post(&r, &act, json!({"observation": [1.0, 0.0, 0.2]})).await;
    assert_eq!(status, StatusCode::OK, "{reply}");
    let (status, reply) = post(&r, &act, json!({"observations": [[1.0, 0.0, 0.2]]})).await;
    assert_eq!(
        reply["actions"].as_array().map(Vec::len),
        Some(1),
        "{status} {reply}"
    );
    let body = json!({"plant": "pendulum", "controller": format!("run:{id}"), "seeds": 1});
    let (status, job) = post(&r, "/v1/evaluations", body).await;
    assert_eq!(status, StatusCode::CREATED, "{job}");
    let path = format!("/v1/evaluations/{}", job["evaluation_id"].as_str().unwrap());
    let job = loop {
        let (_, job) = get(&r, &path).await;
        if job["status"] == "finished" {
            break job;
        }
        assert_ne!(job["status"], "failed", "{job}");
        assert!(start.elapsed().as_secs() < 300, "{job}");
        tokio::time::sleep(std::time::Duration::from_millis(50)).await;
    };
    assert_eq!(
        job["result"]["per_seed"].as_array().map(Vec::len),
        Some(1),
        "{job}"
    );
    let (status, reply) = post(&r, &format!("/v1/runs/{id}/stop"), json!({})).await;
    assert_error(status, &reply, StatusCode::CONFLICT, "conflict");
    let (status, reply) = post(
        &r,
        &format!("/v1/runs/{id}/resume"),
        json!({"total_steps": 100}),
    )
    .await;
    assert_error(
        status,
        &reply,
        StatusCode::UNPROCESSABLE_ENTITY,
        "invalid_config",
    );
    let (status, reply) = post(&r, "/v1/runs/run-77/resume", json!({})).await;
    assert_error(status, &reply, StatusCode::NOT_FOUND, "unknown_run");
    let (status, _) = call(&r, "DELETE", &format!("/v1/runs/{id}"), None, None).await;
    assert_eq!(status, StatusCode::NO_CONTENT);
    let (_, list) = get(&r, "/v1/runs").await;
    assert_eq!(list, json!({"runs": []}));
    std::fs::remove_dir_all(&data).unwrap();
}
