//! Live episodes (the browser client's) and the page's own routes, through the router: a live
//! episode steps its env as the same controller does in process, bit for bit; bad requests
//! change nothing; the event stream starts at the latest step and carries every step; the page
//! and the URDF it draws are served.

mod common;

use axum::body::Body;
use axum::http::{Request, StatusCode};
use common::api::*;
use http_body_util::BodyExt;
use mtlhrl::api::ServeConfig;
use mtlhrl::plant::ResetOptions;
use serde_json::{Value, json};
use tower::ServiceExt;

/// The arm with the reference controller (the plant file's settings), in process: the frames a
/// live episode of `seed` must show after each step, with `offset` added to every action.
fn in_process(seed: u64, steps: usize, offset: &[f64]) -> Vec<Value> {
    let mut plant = mtlhrl::plant::build_plant("arm5dof", &toml::Table::new()).unwrap();
    let config = mtlhrl::eval::run::RunConfig::load("arm5dof", None, &[], None).unwrap();
    let mut controller =
        mtlhrl::control::build_controller("reference", plant.as_ref(), &config.controller).unwrap();
    let reset = plant.reset(Some(seed), &ResetOptions::default()).unwrap();
    controller.reset(seed);
    let mut observation = reset.observation;
    let mut states = vec![serde_json::to_value(&reset.info.state).unwrap()];
    for _ in 0..steps {
        let mut action = controller
            .act(&observation, plant.info().unwrap().time)
            .unwrap();
        for (a, o) in action.iter_mut().zip(offset) {
            *a += o;
        }
        let step = plant.step(&action).unwrap();
        observation = step.observation;
        states.push(serde_json::to_value(&step.info.state).unwrap());
    }
    states
}

#[tokio::test]
async fn a_live_episode_steps_as_its_controller_does_in_process_bit_for_bit() {
    let r = router();
    let id = create(&r, json!({"plant": "arm5dof"})).await;
    let live = format!("/v1/envs/{id}/live");
    let (status, started) = post(&r, &live, json!({"controller": "reference", "seed": 3})).await;
    assert_eq!(status, StatusCode::CREATED, "{started}");
    assert_eq!(
        (&started["playing"], &started["speed"], &started["fastest"]),
        (&json!(false), &json!(1.0), &json!(false)),
        "paused, in real time, by default"
    );
    let expected = in_process(3, 150, &[0.0; 5]);
    assert_eq!(started["frame"]["state"], expected[0]);
    let (status, stepped) = post(&r, &live, json!({"steps": 150})).await;
    assert_eq!(status, StatusCode::OK, "{stepped}");
    assert_eq!(stepped["frame"]["step"], 150);
    assert_eq!(stepped["frame"]["state"], expected[150]);
    let (_, state) = get(&r, &format!("/v1/envs/{id}/state")).await;
    assert_eq!(
        state["state"], expected[150],
        "the env itself holds the frame's state"
    );
    // A new seed starts over; an offset is added to every action.
    let offset = [2.0, -3.0, 1.0, 0.5, 0.0];
    let (status, restarted) = post(
        &r,
        &live,
        json!({"seed": 4, "action_offset": offset, "steps": 40}),
    )
    .await;
    assert_eq!(status, StatusCode::OK, "{restarted}");
    assert_eq!(restarted["frame"]["state"], in_process(4, 40, &offset)[40]);
    assert_eq!(restarted["action_offset"], json!(offset));
    assert!(
        restarted["frame"].get("contacts").is_none(),
        "off reports none"
    );
    // An env that reports contacts: each frame carries the env's own report.
    let reporting = create(
        &r,
        json!({"plant": "arm5dof", "config": {"contacts": "report"}}),
    )
    .await;
    let (_, stepped) = post(
        &r,
        &format!("/v1/envs/{reporting}/live"),
        json!({"steps": 20}),
    )
    .await;
    let (_, state) = get(&r, &format!("/v1/envs/{reporting}/state")).await;
    assert_eq!(stepped["frame"]["contacts"], state["contacts"]);
    assert!(state["contacts"]["clearance"].is_f64(), "{state}");
}

#[tokio::test]
async fn a_live_episode_plays_at_its_speed() {
    // Simulated seconds per wall second: at speed 10 an episode covers about ten times the
    // simulated time it covers at speed 1 in the same wall time. The window is long against a
    // tick and the bounds loose (a factor 2 either way), so a loaded machine's late ticks cannot
    // make it fail, and a speed that were ignored (a ratio of 1) still does.
    let r = router();
    let played = |speed: f64| {
        let r = r.clone();
        async move {
            let id = create(&r, json!({"plant": "arm5dof"})).await;
            let live = format!("/v1/envs/{id}/live");
            post(&r, &live, json!({"controller": "reference", "seed": 1})).await;
            let (_, start) = post(&r, &live, json!({"playing": true, "speed": speed})).await;
            tokio::time::sleep(std::time::Duration::from_millis(600)).await;
            let (_, end) = post(&r, &live, json!({"playing": false})).await;
            end["frame"]["time"].as_f64().unwrap() - start["frame"]["time"].as_f64().unwrap()
        }
    };
    let slow = played(1.0).await;
    let fast = played(10.0).await;
    assert!(
        slow > 0.3 && slow < 1.2,
        "speed 1 covered {slow} s in 0.6 s"
    );
    assert!(
        fast > 5.0 * slow && fast < 20.0 * slow,
        "{fast} s against {slow} s"
    );
}

#[tokio::test]
async fn bad_live_requests_get_clear_errors_and_change_nothing() {
    let r = router();
    let id = create(&r, json!({"plant": "arm5dof"})).await;
    let live = format!("/v1/envs/{id}/live");
    let (status, reply) = get(&r, &live).await;
    assert_error(status, &reply, StatusCode::NOT_FOUND, "no_live_episode");
    let (status, reply) = post(&r, &live, json!({"controller": "nope"})).await;
    assert_error(status, &reply, StatusCode::NOT_FOUND, "unknown_controller");
    let (status, reply) = get(&r, &live).await;
    assert_error(status, &reply, StatusCode::NOT_FOUND, "no_live_episode");
    post(&r, &live, json!({"seed": 1, "steps": 5})).await;
    let (_, before) = get(&r, &live).await;
    let (_, state_before) = get(&r, &format!("/v1/envs/{id}/state")).await;
    for (body, status, code) in [
        (
            json!({"speed": 0.0}),
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_body",
        ),
        (
            json!({"speed": 1001.0}),
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_body",
        ),
        (
            json!({"steps": 0}),
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_body",
        ),
        (
            json!({"steps": 10001}),
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_body",
        ),
        // The arm's nominal step costs 32 us: 10 ms of physics is 312 steps.
        (
            json!({"steps": 313}),
            StatusCode::UNPROCESSABLE_ENTITY,
            "over_budget",
        ),
        (
            json!({"action_offset": [1.0]}),
            StatusCode::UNPROCESSABLE_ENTITY,
            "wrong_shape",
        ),
        (
            json!({"controller": "nope", "steps": 3}),
            StatusCode::NOT_FOUND,
            "unknown_controller",
        ),
        (
            json!({"controller": "run:run-1"}),
            StatusCode::SERVICE_UNAVAILABLE,
            "no_runs",
        ),
        (
            json!({"paused": true}),
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_body",
        ),
        (
            json!({"speed": "fast"}),
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_body",
        ),
    ] {
        let (got, reply) = post(&r, &live, body.clone()).await;
        assert_error(got, &reply, status, code);
        assert_eq!(
            get(&r, &live).await.1,
            before,
            "{body}: the episode is unchanged"
        );
        assert_eq!(
            get(&r, &format!("/v1/envs/{id}/state")).await.1,
            state_before,
            "{body}: the env is unchanged"
        );
    }
    let (status, reply) = call(&r, "POST", &live, Some("{\"steps\": ".into()), None).await;
    assert_error(status, &reply, StatusCode::BAD_REQUEST, "malformed_json");
    let vector = create(&r, json!({"plant": "arm5dof", "num_envs": 2})).await;
    let (status, reply) = post(&r, &format!("/v1/envs/{vector}/live"), json!({})).await;
    assert_error(
        status,
        &reply,
        StatusCode::UNPROCESSABLE_ENTITY,
        "vector_env",
    );
    let (status, reply) = post(&r, "/v1/envs/nope/live", json!({})).await;
    assert_error(status, &reply, StatusCode::NOT_FOUND, "unknown_env");
    // While live, only the episode steps or resets the env.
    for (route, body) in [
        ("step", json!({"action": [0.0, 0.0, 0.0, 0.0, 0.0]})),
        ("reset", json!({"seed": 9})),
    ] {
        let (status, reply) = post(&r, &format!("/v1/envs/{id}/{route}"), body).await;
        assert_error(status, &reply, StatusCode::CONFLICT, "live_episode");
    }
    assert_eq!(
        get(&r, &format!("/v1/envs/{id}/state")).await.1,
        state_before
    );
    // Stopped, the env stays as it was, and no episode is live.
    let (status, _) = call(&r, "DELETE", &live, None, None).await;
    assert_eq!(status, StatusCode::NO_CONTENT);
    assert_eq!(
        get(&r, &format!("/v1/envs/{id}/state")).await.1,
        state_before
    );
    let (status, reply) = call(&r, "DELETE", &live, None, None).await;
    assert_error(status, &reply, StatusCode::NOT_FOUND, "no_live_episode");
    let (status, reply) = post(
        &r,
        &format!("/v1/envs/{id}/step"),
        json!({"action": [0.0, 0.0, 0.0, 0.0, 0.0]}),
    )
    .await;
    assert_eq!(status, StatusCode::OK, "the env steps again: {reply}");
}

/// The next Server-Sent Event of `body`: (name, data as JSON); `None` when the stream ended.
async fn next_event(body: &mut Body, pending: &mut String) -> Option<(String, Value)> {
    loop {
        if let Some(end) = pending.find("\n\n") {
            let block: String = pending.drain(..end + 2).collect();
            let (mut name, mut data) = (String::new(), String::new());
            for line in block.lines() {
                if let Some(n) = line.strip_prefix("event: ") {
                    name = n.to_string();
                } else if let Some(d) = line.strip_prefix("data: ") {
                    data += d;
                }
            }
            if name.is_empty() {
                continue; // a keep-alive comment
            }
            return Some((
                name,
                serde_json::from_str(&data).unwrap_or(Value::String(data)),
            ));
        }
        let frame = tokio::time::timeout(std::time::Duration::from_secs(10), body.frame())
            .await
            .expect("an event within 10 s")?
            .unwrap();
        if let Ok(bytes) = frame.into_data() {
            pending.push_str(&String::from_utf8_lossy(&bytes));
        }
    }
}

#[tokio::test]
async fn the_event_stream_starts_at_the_latest_step_carries_every_step_and_ends_with_the_episode() {
    let r = router();
    let id = create(&r, json!({"plant": "hyperchaos8d"})).await;
    let live = format!("/v1/envs/{id}/live");
    post(&r, &live, json!({"seed": 2, "steps": 7})).await;
    let request = Request::get(format!("{live}/events"))
        .body(Body::empty())
        .unwrap();
    let response = r.clone().oneshot(request).await.unwrap();
    assert_eq!(response.status(), StatusCode::OK);
    assert_eq!(response.headers()["content-type"], "text/event-stream");
    let mut body = response.into_body();
    let mut pending = String::new();
    let (name, first) = next_event(&mut body, &mut pending).await.unwrap();
    assert_eq!(name, "frames");
    assert_eq!(first.as_array().unwrap().len(), 1);
    assert_eq!(first[0]["step"], 7, "the latest step first");
    let (_, stepped) = post(&r, &live, json!({"steps": 5})).await;
    let (_, batch) = next_event(&mut body, &mut pending).await.unwrap();
    let steps: Vec<u64> = batch
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["step"].as_u64().unwrap())
        .collect();
    assert_eq!(steps, [8, 9, 10, 11, 12]);
    assert_eq!(
        batch[4], stepped["frame"],
        "the last streamed frame is the reply's"
    );
    // Playing as fast as it steps, frames keep coming, thinned to at most 16 an event.
    post(&r, &live, json!({"playing": true, "fastest": true})).await;
    let (_, batch) = next_event(&mut body, &mut pending).await.unwrap();
    let frames = batch.as_array().unwrap();
    assert!((1..=16).contains(&frames.len()), "{} frames", frames.len());
    assert!(frames[0]["step"].as_u64().unwrap() > 12);
    let (_, paused) = post(&r, &live, json!({"playing": false})).await;
    tokio::time::sleep(std::time::Duration::from_millis(100)).await;
    let (_, later) = get(&r, &live).await;
    assert_eq!(
        later["frame"]["step"], paused["frame"]["step"],
        "paused, it stays"
    );
    // Deleting the env ends its episode and the stream.
    call(&r, "DELETE", &format!("/v1/envs/{id}"), None, None).await;
    let mut rest = vec![];
    while let Some((name, _)) = next_event(&mut body, &mut pending).await {
        rest.push(name);
    }
    assert!(rest.iter().all(|n| n == "frames"), "{rest:?}");
}

#[tokio::test]
async fn the_page_and_the_urdf_it_draws_are_served_and_only_the_data_needs_the_token() {
    let r = router_with(ServeConfig {
        token: Some("secret".into()),
        ..Default::default()
    });
    let page = Request::get("/").body(Body::empty()).unwrap();
    let response = r.clone().oneshot(page).await.unwrap();
    assert_eq!(response.status(), StatusCode::OK);
    assert!(
        response.headers()["content-type"]
            .to_str()
            .unwrap()
            .starts_with("text/html")
    );
    let html = body_text(response).await;
    assert!(html.contains("id=\"scene\""), "{html}");
    // Every script and stylesheet the page names is served, from this binary (no CDN).
    let assets: Vec<&str> = html
        .split(['"', '\''])
        .filter(|s| s.starts_with("./assets/"))
        .collect();
    assert_eq!(assets.len(), 2, "one script and one stylesheet: {html}");
    for asset in assets {
        let response = r
            .clone()
            .oneshot(Request::get(&asset[1..]).body(Body::empty()).unwrap())
            .await
            .unwrap();
        assert_eq!(response.status(), StatusCode::OK, "{asset}");
    }
    let (status, reply) = get(&r, "/assets/nope.js").await;
    assert_error(status, &reply, StatusCode::NOT_FOUND, "not_found");
    let (status, reply) = get(&r, "/v1/plants/arm5dof/urdf").await;
    assert_error(status, &reply, StatusCode::UNAUTHORIZED, "unauthorized");
    let (status, urdf) = call(&r, "GET", "/v1/plants/arm5dof/urdf", None, Some("secret")).await;
    assert_eq!(status, StatusCode::OK);
    assert_eq!(
        urdf,
        Value::String(mtlhrl::plant::arm::description::ARM5DOF_URDF.into())
    );
    let (status, reply) = call(
        &r,
        "GET",
        "/v1/plants/hyperchaos8d/urdf",
        None,
        Some("secret"),
    )
    .await;
    assert_error(status, &reply, StatusCode::NOT_FOUND, "no_urdf");
    // A shipped robot's URDF names each of its meshes by a URL of the service, which serves the
    // robot's own files there without the token (the page's mesh loader sends none), and no
    // other: a wrong index, name or robot is a 404.
    let (status, urdf) = call(&r, "GET", "/v1/robots/panda/urdf", None, Some("secret")).await;
    assert_eq!(status, StatusCode::OK);
    let urdf = urdf.as_str().unwrap();
    assert!(!urdf.contains("package://"), "every mesh renamed");
    let robot = mtlhrl::plant::arm::robots::find("panda").unwrap();
    let meshes = robot.meshes().unwrap();
    // 10 visual meshes (the fingers share one) and 9 collision meshes.
    assert_eq!(meshes.len(), 19, "{meshes:?}");
    let raw = |path: String| {
        let r = r.clone();
        async move {
            let response = r
                .oneshot(Request::get(&path).body(Body::empty()).unwrap())
                .await
                .unwrap();
            let status = response.status();
            let bytes = response.into_body().collect().await.unwrap().to_bytes();
            (status, bytes)
        }
    };
    for (index, (name, path)) in meshes.iter().enumerate() {
        let file = name.rsplit('/').next().unwrap();
        let url = format!("/robots/panda/meshes/{index}/{file}");
        assert!(urdf.contains(&format!("filename=\"{url}\"")), "{url}");
        let (status, bytes) = raw(url).await;
        assert_eq!(status, StatusCode::OK);
        assert_eq!(bytes.as_ref(), std::fs::read(path).unwrap(), "{name}");
    }
    for path in [
        "/robots/panda/meshes/0/link0.stl",
        "/robots/panda/meshes/20/hand.dae",
        "/robots/nope/meshes/0/finger.dae",
        "/robots/panda/meshes/0/..%2F..%2FCargo.toml",
    ] {
        assert_eq!(raw(path.into()).await.0, StatusCode::NOT_FOUND, "{path}");
    }
    let (status, reply) = call(&r, "GET", "/v1/robots/nope/urdf", None, Some("secret")).await;
    assert_error(status, &reply, StatusCode::NOT_FOUND, "unknown_robot");
    let (status, reply) = call(&r, "POST", "/v1/envs/x/live", Some("{}".into()), None).await;
    assert_error(status, &reply, StatusCode::UNAUTHORIZED, "unauthorized");
}
