//! Property tests of every route's parser: arbitrary JSON bodies (and valid bodies with one part
//! replaced by arbitrary JSON, so the deep parsers are reached) never make the server panic;
//! each answer is a success or an error the document lists for the route (the harness checks
//! status and schema on every exchange), never a 500; and after an error the env is as before.

use crate::common;

use axum::Router;
use axum::http::StatusCode;
use common::api::*;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};
use serde_json::{Map, Value, json};

/// Keys the routes and the plants' configs know, and some they do not.
fn key() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => prop::sample::select(vec![
            "plant", "seed", "num_envs", "autoreset_mode", "config", "action", "options",
            "initial_state", "reset_mask", "states", "actions", "t", "quantities", "substeps",
            "dt", "horizon", "divergence_bound", "initial_state", "action_bounds", "gamma",
            "max_steps", "urdf", "armature", "process_noise_variance",
        ])
        .prop_map(str::to_string),
        1 => "[a-z_]{1,10}",
    ]
}

/// Arbitrary JSON, weighted towards the numbers and shapes the plants care about.
fn json_value() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::from),
        any::<i64>().prop_map(Value::from),
        any::<u64>().prop_map(Value::from),
        any::<f64>()
            .prop_filter("JSON has no NaN or infinity", |f| f.is_finite())
            .prop_map(Value::from),
        prop::sample::select(vec![
            0.0, -0.0, 1.0, 3.0, 0.5, 1e-300, 1e300, -1e300, 4096.0, 4097.0, 1e9
        ])
        .prop_map(Value::from),
        prop::sample::select(vec![
            "hyperchaos8d",
            "arm5dof",
            "pendulum",
            "next_step",
            "same_step",
            "disabled",
            "drift",
            "jacobians",
            "reject",
            "clip",
            "",
            "../etc/passwd"
        ])
        .prop_map(Value::from),
        "\\PC{0,12}".prop_map(Value::from),
    ];
    leaf.prop_recursive(3, 48, 10, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..10).prop_map(Value::Array),
            prop::collection::btree_map(key(), inner, 0..6)
                .prop_map(|m| Value::Object(m.into_iter().collect::<Map<_, _>>())),
        ]
    })
}

/// A body for a route: arbitrary JSON; a valid body with one member replaced or added; or the
/// valid body with every number scaled (mostly accepted: the parsers' success side).
fn body(valid: Value) -> impl Strategy<Value = Value> {
    let members: Vec<String> = valid.as_object().unwrap().keys().cloned().collect();
    let replaced = valid.clone();
    prop_oneof![
        1 => json_value(),
        2 => (prop_oneof![prop::sample::select(members), key()], json_value()).prop_map(
            move |(k, v)| {
                let mut body = replaced.clone();
                body[k] = v;
                body
            }
        ),
        2 => (-1e3..1e3f64).prop_map(move |factor| scaled(&valid, factor)),
    ]
}

/// `value` with every float multiplied by `factor` (integers, such as seeds, kept).
fn scaled(value: &Value, factor: f64) -> Value {
    match value {
        Value::Number(n) if n.is_f64() => json!(n.as_f64().unwrap() * factor),
        Value::Array(items) => Value::Array(items.iter().map(|v| scaled(v, factor)).collect()),
        Value::Object(map) => Value::Object(
            map.iter()
                .map(|(k, v)| (k.clone(), scaled(v, factor)))
                .collect(),
        ),
        _ => value.clone(),
    }
}

fn runner(cases: u32) -> TestRunner {
    // A fixed seed: the same cases every run (CI is reproducible; a failure names its case).
    TestRunner::new(Config {
        cases,
        rng_seed: RngSeed::Fixed(20261215),
        failure_persistence: None,
        ..Config::default()
    })
}

/// The env's observable state: what an error must leave unchanged.
async fn snapshot(r: &Router, id: &str) -> Value {
    let (status, state) = get(r, &format!("/v1/envs/{id}/state")).await;
    assert_eq!(status, StatusCode::OK);
    state
}

/// Successes and refusals of one route's cases: a generator that only ever produced one of
/// them would test half of what it claims.
#[derive(Default)]
struct Outcomes {
    ok: std::cell::Cell<u32>,
    refused: std::cell::Cell<u32>,
}

impl Outcomes {
    fn count(&self, ok: bool) -> bool {
        let cell = if ok { &self.ok } else { &self.refused };
        cell.set(cell.get() + 1);
        ok
    }

    fn assert_both(&self, route: &str) {
        let (ok, refused) = (self.ok.get(), self.refused.get());
        assert!(
            ok >= 5 && refused >= 5,
            "{route}: {ok} accepted, {refused} refused"
        );
    }
}

/// Sends `body` to `path` and checks the answer; returns whether it succeeded.
async fn exchange(r: &Router, path: &str, body: &Value) -> bool {
    let (status, reply) = call(r, "POST", path, Some(body.to_string()), None).await;
    assert_ne!(
        status,
        StatusCode::INTERNAL_SERVER_ERROR,
        "{path} {body}: {reply}"
    );
    status.is_success()
}

#[test]
fn arbitrary_bodies_get_documented_answers_and_errors_change_nothing() {
    let rt = tokio::runtime::Runtime::new().unwrap();
    let r = router();
    let (single, vector) = rt.block_on(async {
        let single = create(&r, json!({"plant": "hyperchaos8d", "seed": 1})).await;
        let vector = create(&r, json!({"plant": "pendulum", "seed": 1, "num_envs": 3})).await;
        (single, vector)
    });
    let routes = [
        (
            format!("/v1/envs/{single}/step"),
            json!({"action": vec![0.5; 8]}),
        ),
        (
            format!("/v1/envs/{vector}/step"),
            json!({"action": vec![vec![0.5]; 3]}),
        ),
        (
            format!("/v1/envs/{single}/reset"),
            json!({"seed": 2, "options": {"initial_state": vec![0.1; 8]}}),
        ),
        (
            format!("/v1/envs/{vector}/reset"),
            json!({"seed": 2, "options": {"reset_mask": [true, false, true]}}),
        ),
    ];
    for (path, valid) in routes {
        let id = if path.contains(&single) {
            &single
        } else {
            &vector
        };
        let outcomes = Outcomes::default();
        runner(96)
            .run(&body(valid), |body| {
                rt.block_on(async {
                    let before = snapshot(&r, id).await;
                    let ok = outcomes.count(exchange(&r, &path, &body).await);
                    if !ok {
                        assert_eq!(snapshot(&r, id).await, before, "{path} {body}");
                    }
                    // Keep the env steppable for the next case.
                    call(
                        &r,
                        "POST",
                        &format!("/v1/envs/{id}/reset"),
                        Some("{}".into()),
                        None,
                    )
                    .await;
                });
                Ok(())
            })
            .unwrap();
        outcomes.assert_both(&path);
    }
    let creates =
        json!({"plant": "hyperchaos8d", "seed": 0, "num_envs": 2, "config": {"horizon": 1.0}});
    let outcomes = Outcomes::default();
    runner(160)
        .run(&body(creates), |body| {
            rt.block_on(async {
                let before = get(&r, "/v1/health").await.1["plants"].clone();
                let (status, reply) =
                    call(&r, "POST", "/v1/envs", Some(body.to_string()), None).await;
                assert_ne!(status, StatusCode::INTERNAL_SERVER_ERROR, "{body}: {reply}");
                let after = get(&r, "/v1/health").await.1["plants"].clone();
                if outcomes.count(status.is_success()) {
                    let id = reply["env_id"].as_str().unwrap();
                    call(&r, "DELETE", &format!("/v1/envs/{id}"), None, None).await;
                } else {
                    assert_eq!(after, before, "a refused create keeps nothing: {body}");
                }
            });
            Ok(())
        })
        .unwrap();
    outcomes.assert_both("/v1/envs");
    let model = json!({"states": [vec![0.0; 10]], "actions": [vec![0.0; 5]], "t": [0.5],
        "quantities": ["drift", "jacobians"], "config": {"gravity": 9.81}});
    let outcomes = Outcomes::default();
    runner(96)
        .run(&body(model), |body| {
            outcomes.count(rt.block_on(exchange(&r, "/v1/plants/arm5dof/model", &body)));
            Ok(())
        })
        .unwrap();
    outcomes.assert_both("/v1/plants/arm5dof/model");
}

#[test]
fn arbitrary_configs_over_the_network_get_documented_answers() {
    // Config members of every plant with arbitrary values: the service builds the plant (or
    // refuses with `invalid_config`), and a built one steps without a 500 or a NaN in its reply.
    let rt = tokio::runtime::Runtime::new().unwrap();
    let r = router();
    let plants = prop::sample::select(vec!["hyperchaos8d", "arm5dof", "pendulum"]);
    let config = prop::collection::btree_map(key(), json_value(), 0..4);
    let outcomes = Outcomes::default();
    runner(160)
        .run(&(plants, config), |(plant, config)| {
            rt.block_on(async {
                let config: Map<String, Value> = config.into_iter().collect();
                let body = json!({"plant": plant, "seed": 0, "config": config});
                let (status, reply) =
                    call(&r, "POST", "/v1/envs", Some(body.to_string()), None).await;
                assert_ne!(status, StatusCode::INTERNAL_SERVER_ERROR, "{body}: {reply}");
                if outcomes.count(status.is_success()) {
                    let id = reply["env_id"].as_str().unwrap();
                    let dim = reply["spec"]["action_space"]["shape"][0].as_u64().unwrap() as usize;
                    let path = format!("/v1/envs/{id}/step");
                    let (status, step) = post(&r, &path, json!({"action": vec![1.0; dim]})).await;
                    // 422 for a reject-bounds config whose box excludes 1.0; never a 500.
                    assert!(
                        status == StatusCode::OK || status == StatusCode::UNPROCESSABLE_ENTITY,
                        "{body}: {step}"
                    );
                    call(&r, "DELETE", &format!("/v1/envs/{id}"), None, None).await;
                } else {
                    assert_error(
                        status,
                        &reply,
                        StatusCode::UNPROCESSABLE_ENTITY,
                        "invalid_config",
                    );
                }
            });
            Ok(())
        })
        .unwrap();
    outcomes.assert_both("configs");
}
