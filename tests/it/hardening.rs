//! What a remote client cannot make the service do: open a file it names, buy unbounded work
//! with one request, or reach a protected route without the token; and what the document
//! promises about numbers, the server keeps (`4095.0` is an integer, `[]` is under `minItems`).

use crate::common;

use std::path::Path;

use axum::http::StatusCode;
use common::api::*;
use mtlhrl::api::ServeConfig;
use mtlhrl::api::limits::Limits;
use serde_json::{Value, json};

fn with_limits(limits: Limits) -> axum::Router {
    router_with(ServeConfig {
        limits,
        ..ServeConfig::default()
    })
}

async fn live_plants(r: &axum::Router) -> u64 {
    get(r, "/v1/health").await.1["plants"].as_u64().unwrap()
}

#[tokio::test]
async fn no_config_key_names_a_server_path_unless_served_from_the_urdf_dir() {
    let r = router();
    for urdf in [
        "/etc/passwd",
        "urdf/arm5dof.urdf",
        "../../etc/hosts",
        "/nonexistent",
    ] {
        for (path, body) in [
            (
                "/v1/envs",
                json!({"plant": "arm5dof", "seed": 0, "config": {"urdf": urdf}}),
            ),
            (
                "/v1/plants/arm5dof/model",
                json!({"states": [vec![0.0; 10]], "actions": [vec![0.0; 5]], "config": {"urdf": urdf}}),
            ),
        ] {
            let (status, reply) = post(&r, path, body).await;
            assert_error(
                status,
                &reply,
                StatusCode::UNPROCESSABLE_ENTITY,
                "invalid_config",
            );
            let message = reply["error"]["message"].as_str().unwrap();
            // The same answer whether or not the file exists: no existence or content oracle.
            assert!(
                message.starts_with("config.urdf: this server opens no file a client names"),
                "{message}"
            );
        }
    }
    // The SRDF is a path key as the URDF is.
    let (status, reply) = post(
        &r,
        "/v1/envs",
        json!({"plant": "arm", "config": {"srdf": "/etc/passwd"}}),
    )
    .await;
    assert_error(
        status,
        &reply,
        StatusCode::UNPROCESSABLE_ENTITY,
        "invalid_config",
    );
    let message = reply["error"]["message"].as_str().unwrap();
    assert!(
        message.starts_with("config.srdf: this server opens no file a client names"),
        "{message}"
    );
    assert_eq!(live_plants(&r).await, 0);

    // With --urdf-dir, clients name files inside it, and only those.
    let dir = common::scratch("urdf-dir");
    std::fs::create_dir_all(dir.join("arms")).unwrap();
    let urdf = Path::new(env!("CARGO_MANIFEST_DIR")).join("urdf/arm5dof.urdf");
    std::fs::copy(&urdf, dir.join("arms/mine.urdf")).unwrap();
    std::fs::write(dir.join("broken.urdf"), "<robot name='x'>").unwrap();
    let outside = common::scratch("urdf-outside");
    std::fs::create_dir_all(&outside).unwrap();
    std::fs::copy(&urdf, outside.join("secret.urdf")).unwrap();
    std::os::unix::fs::symlink(outside.join("secret.urdf"), dir.join("escape.urdf")).unwrap();
    let r = with_limits(Limits::new(10.0, Some(&dir)).unwrap());
    let (status, reply) = post(
        &r,
        "/v1/envs",
        json!({"plant": "arm5dof", "seed": 0, "config": {"urdf": "arms/mine.urdf"}}),
    )
    .await;
    assert_eq!(status, StatusCode::CREATED, "{reply}");
    let (status, reply) = post(
        &r,
        "/v1/plants/arm5dof/model",
        json!({"states": [vec![0.0; 10]], "actions": [vec![0.0; 5]], "config": {"urdf": "arms/mine.urdf"}}),
    )
    .await;
    assert_eq!(status, StatusCode::OK, "{reply}");
    for (name, says) in [
        ("../urdf-outside/secret.urdf", "without '..'"),
        ("./arms/mine.urdf", "without '..', '.'"),
        ("/etc/passwd", "without '..', '.' or a leading '/'"),
        ("escape.urdf", "resolves outside the URDF directory"),
        ("missing.urdf", "no file 'missing.urdf'"),
        ("arms", "no file 'arms'"),
    ] {
        let (status, reply) = post(
            &r,
            "/v1/envs",
            json!({"plant": "arm5dof", "config": {"urdf": name}}),
        )
        .await;
        assert_error(
            status,
            &reply,
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_config",
        );
        assert!(
            reply["error"]["message"].as_str().unwrap().contains(says),
            "{name}: {reply}"
        );
    }
    // A file inside that does not parse is named as the client named it, not by its server path.
    let (status, reply) = post(
        &r,
        "/v1/envs",
        json!({"plant": "arm5dof", "config": {"urdf": "broken.urdf"}}),
    )
    .await;
    assert_error(
        status,
        &reply,
        StatusCode::UNPROCESSABLE_ENTITY,
        "invalid_config",
    );
    let message = reply["error"]["message"].as_str().unwrap();
    assert!(message.contains("broken.urdf"), "{message}");
    assert!(!message.contains(dir.to_str().unwrap()), "{message}");
    assert_eq!(live_plants(&r).await, 1, "only the one good env");
}

#[tokio::test]
async fn a_served_urdf_reads_only_meshes_inside_the_urdf_dir_and_no_error_shows_a_server_path() {
    // ROS's layout under the served directory: pkg/urdf/arm.urdf beside pkg/meshes/link.stl; a
    // mesh and a secret outside it.
    let root = common::scratch("urdf-meshes");
    let dir = root.join("served");
    std::fs::create_dir_all(dir.join("pkg/urdf")).unwrap();
    std::fs::create_dir_all(dir.join("pkg/meshes")).unwrap();
    let stl = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("urdf/example-robot-data/robots/ur_description/meshes/ur5/collision/wrist3.stl");
    std::fs::copy(&stl, dir.join("pkg/meshes/link.stl")).unwrap();
    std::fs::copy(&stl, root.join("outside.stl")).unwrap();
    let turret = r#"<geometry><cylinder radius="0.06" length="0.15"/></geometry>"#;
    let arm = mtlhrl::plant::arm::description::ARM5DOF_URDF;
    assert!(arm.contains(turret));
    let write = |file: &str, mesh: &str| {
        let urdf = arm.replace(
            turret,
            &format!(r#"<geometry><mesh filename="{mesh}"/></geometry>"#),
        );
        std::fs::write(dir.join("pkg/urdf").join(file), urdf).unwrap();
    };
    write("good.urdf", "package://pkg/meshes/link.stl");
    write("relative.urdf", "../meshes/link.stl");
    write("up.urdf", "../../../outside.stl");
    write("absolute.urdf", root.join("outside.stl").to_str().unwrap());
    write("url.urdf", "file:///etc/passwd");
    write("missing.urdf", "package://pkg/meshes/none.stl");
    let r = with_limits(Limits::new(10.0, Some(&dir)).unwrap());
    let create = |urdf: &str| {
        json!({"plant": "arm5dof", "seed": 0,
               "config": {"urdf": format!("pkg/urdf/{urdf}"), "contacts": "report"}})
    };
    for good in ["good.urdf", "relative.urdf"] {
        let (status, reply) = post(&r, "/v1/envs", create(good)).await;
        assert_eq!(status, StatusCode::CREATED, "{good}: {reply}");
    }
    for (urdf, mesh) in [
        ("up.urdf", "../../../outside.stl".to_string()),
        (
            "absolute.urdf",
            root.join("outside.stl").display().to_string(),
        ),
        ("url.urdf", "file:///etc/passwd".to_string()),
        ("missing.urdf", "package://pkg/meshes/none.stl".to_string()),
    ] {
        for (path, body) in [
            ("/v1/envs", create(urdf)),
            (
                "/v1/plants/arm5dof/model",
                json!({"states": [vec![0.0; 10]], "actions": [vec![0.0; 5]],
                       "config": {"urdf": format!("pkg/urdf/{urdf}")}}),
            ),
        ] {
            let (status, reply) = post(&r, path, body).await;
            assert_error(
                status,
                &reply,
                StatusCode::UNPROCESSABLE_ENTITY,
                "invalid_config",
            );
            let message = reply["error"]["message"].as_str().unwrap();
            assert!(
                message.contains(&format!(
                    "names the mesh '{mesh}', which is not a file inside"
                )),
                "{urdf}: {message}"
            );
            assert!(!message.contains(dir.to_str().unwrap()), "{message}");
        }
    }
    // A mesh inside that does not parse: the error names it relative to the directory.
    std::fs::write(dir.join("pkg/meshes/link.stl"), "solid nothing").unwrap();
    let (status, reply) = post(&r, "/v1/envs", create("good.urdf")).await;
    assert_error(
        status,
        &reply,
        StatusCode::UNPROCESSABLE_ENTITY,
        "invalid_config",
    );
    let message = reply["error"]["message"].as_str().unwrap();
    assert!(message.contains("pkg/meshes/link.stl"), "{message}");
    assert!(!message.contains(dir.to_str().unwrap()), "{message}");
    assert_eq!(live_plants(&r).await, 2, "only the two good envs");
    std::fs::remove_dir_all(root).unwrap();
}

#[tokio::test]
async fn the_urdf_dir_is_listed_and_drawn_from_its_own_files_only() {
    // The shipped UR5 copied into a served directory as example-robot-data lays it out (its URDF
    // names its meshes package://example-robot-data/robots/ur_description/...), beside a URDF
    // that names a mesh outside it.
    let root = common::scratch("urdf-files");
    let dir = root.join("served");
    let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("urdf/example-robot-data/robots");
    let copy = |from: &Path, to: &Path| {
        for entry in walk(from) {
            let target = to.join(entry.strip_prefix(from).unwrap());
            std::fs::create_dir_all(target.parent().unwrap()).unwrap();
            std::fs::copy(&entry, target).unwrap();
        }
    };
    let ur = "example-robot-data/robots/ur_description";
    copy(&shipped.join("ur_description"), &dir.join(ur));
    std::fs::write(root.join("secret.stl"), "solid secret").unwrap();
    let arm = mtlhrl::plant::arm::description::ARM5DOF_URDF.replace(
        r#"<geometry><cylinder radius="0.06" length="0.15"/></geometry>"#,
        r#"<geometry><mesh filename="../secret.stl"/></geometry>"#,
    );
    std::fs::write(dir.join("outside.urdf"), arm).unwrap();
    let r = with_limits(Limits::new(10.0, Some(&dir)).unwrap());
    let (status, list) = get(&r, "/v1/urdf-files").await;
    assert_eq!(status, StatusCode::OK);
    assert_eq!(
        list["files"],
        json!([
            "example-robot-data/robots/ur_description/urdf/ur5_robot.urdf",
            "outside.urdf"
        ])
    );
    // Its chain, as the shipped robot's: the same joints and tip.
    let file = "example-robot-data%2Frobots%2Fur_description%2Furdf%2Fur5_robot.urdf";
    let (status, info) = get(&r, &format!("/v1/urdf-files/{file}")).await;
    assert_eq!(status, StatusCode::OK, "{info}");
    let (_, robots) = get(&r, "/v1/robots").await;
    let ur5 = robots["robots"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["name"] == "ur5")
        .unwrap();
    assert_eq!(info["joints"], ur5["joints"]);
    assert_eq!(info["tip_link"], ur5["tip_link"]);
    assert_eq!(
        info["name"],
        "example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"
    );
    // Its text names each mesh by the URL that serves that file's bytes.
    let (status, urdf) = get(&r, &format!("/v1/urdf-files/{file}/urdf")).await;
    assert_eq!(status, StatusCode::OK);
    let urdf = urdf.as_str().unwrap();
    assert!(!urdf.contains("package://"), "every mesh renamed");
    let path = dir.join(ur).join("urdf/ur5_robot.urdf");
    let meshes = mtlhrl::plant::arm::description::mesh_files(&path).unwrap();
    assert!(meshes.len() >= 12, "{meshes:?}");
    for (index, (name, on_disk)) in meshes.iter().enumerate() {
        let mesh = name.rsplit('/').next().unwrap();
        let url = format!("/v1/urdf-files/{file}/meshes/{index}/{mesh}");
        assert!(urdf.contains(&format!("filename=\"{url}\"")), "{url}");
        let (status, bytes) = raw_get(&r, &url).await;
        assert_eq!(status, StatusCode::OK, "{url}");
        assert_eq!(bytes, std::fs::read(on_disk).unwrap(), "{name}");
    }
    // Nothing else: a wrong index or name, a name that leaves the directory, a URDF there that
    // names a mesh outside it; no reply shows where the server keeps its files.
    for (path, code) in [
        (
            format!("/v1/urdf-files/{file}/meshes/0/secret.stl"),
            "not_found",
        ),
        (
            format!("/v1/urdf-files/{file}/meshes/99/base.dae"),
            "not_found",
        ),
        (
            format!("/v1/urdf-files/{file}/meshes/-1/base.dae"),
            "not_found",
        ),
        ("/v1/urdf-files/outside.urdf".into(), "unknown_urdf_file"),
        (
            "/v1/urdf-files/outside.urdf/urdf".into(),
            "unknown_urdf_file",
        ),
        (
            "/v1/urdf-files/outside.urdf/meshes/0/secret.stl".into(),
            "unknown_urdf_file",
        ),
        ("/v1/urdf-files/..%2Fsecret.stl".into(), "unknown_urdf_file"),
        ("/v1/urdf-files/nope.urdf".into(), "unknown_urdf_file"),
    ] {
        let (status, reply) = get(&r, &path).await;
        assert_error(status, &reply, StatusCode::NOT_FOUND, code);
        let message = reply["error"]["message"].as_str().unwrap();
        assert!(
            !message.contains(root.to_str().unwrap()),
            "{path}: {message}"
        );
    }
    // A server without --urdf-dir lists none and serves none.
    let (_, list) = get(&router(), "/v1/urdf-files").await;
    assert_eq!(list["files"], json!([]));
    let (status, reply) = get(&router(), &format!("/v1/urdf-files/{file}")).await;
    assert_error(status, &reply, StatusCode::NOT_FOUND, "unknown_urdf_file");
    std::fs::remove_dir_all(root).unwrap();
}

/// Every file under `dir`.
fn walk(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut files = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            files.extend(walk(&path));
        } else {
            files.push(path);
        }
    }
    files
}

/// A GET through the router without the document check (a mesh is bytes, not JSON).
async fn raw_get(r: &axum::Router, path: &str) -> (StatusCode, Vec<u8>) {
    use http_body_util::BodyExt;
    use tower::ServiceExt;
    let request = axum::http::Request::get(path)
        .body(axum::body::Body::empty())
        .unwrap();
    let response = r.clone().oneshot(request).await.unwrap();
    let status = response.status();
    let bytes = response.into_body().collect().await.unwrap().to_bytes();
    (status, bytes.to_vec())
}

#[tokio::test]
async fn work_per_request_is_bounded_and_the_refusal_names_the_key_and_the_limit() {
    let r = router();
    for (config, num_envs, key, limit) in [
        (
            json!({"substeps": 100_000_000u64}),
            None,
            "config.substeps:",
            "10 ms (--max-step-ms)",
        ),
        (
            json!({"substeps": 4_000_000_000u64}),
            None,
            "config.substeps:",
            "at most",
        ),
        (
            json!({"horizon": 1e300}),
            None,
            "horizon / dt",
            "limit of 10000000",
        ),
        (
            json!({"horizon": 200_000.0}),
            None,
            "horizon / dt",
            "limit of 10000000",
        ),
        (
            json!({}),
            Some(4096),
            "config.substeps / num_envs:",
            "at most",
        ),
    ] {
        let plant = if num_envs.is_some() {
            "arm5dof"
        } else {
            "hyperchaos8d"
        };
        let mut body = json!({"plant": plant, "seed": 0, "config": config});
        if let Some(n) = num_envs {
            body["num_envs"] = n.into();
        }
        let (status, reply) = post(&r, "/v1/envs", body.clone()).await;
        assert_error(
            status,
            &reply,
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_config",
        );
        let message = reply["error"]["message"].as_str().unwrap();
        assert!(
            message.contains(key) && message.contains(limit),
            "{body}: {message}"
        );
    }
    assert_eq!(live_plants(&r).await, 0, "nothing was kept");
    // The defaults fit with room: a 256-arm vector env (the benchmark's size) and 4096
    // hyperchaos8d sub-envs, each at its default substeps.
    for (plant, n) in [("arm5dof", 256), ("hyperchaos8d", 4096)] {
        let (status, reply) = post(&r, "/v1/envs", json!({"plant": plant, "num_envs": n})).await;
        assert_eq!(status, StatusCode::CREATED, "{plant} x {n}: {reply}");
        let id = reply["env_id"].as_str().unwrap();
        let (status, _) = call(&r, "DELETE", &format!("/v1/envs/{id}"), None, None).await;
        assert_eq!(status, StatusCode::NO_CONTENT);
    }
    // The command line is not bound by the service's budget: the same config builds there.
    let table: toml::Table = toml::from_str("substeps = 100000000").unwrap();
    assert!(mtlhrl::plant::build_plant("hyperchaos8d", &table).is_ok());
}

#[tokio::test]
async fn a_costly_single_env_within_the_budget_still_steps_correctly() {
    // 20 000 substeps is within 10 ms nominally: such a step leaves the async worker (see
    // `limits::steps_inline`) and still gives the in-process result.
    let r = router();
    let config = json!({"substeps": 20_000});
    let id = create(
        &r,
        json!({"plant": "hyperchaos8d", "seed": 5, "config": config}),
    )
    .await;
    let (status, reply) = post(
        &r,
        &format!("/v1/envs/{id}/step"),
        json!({"action": vec![1.0; 8]}),
    )
    .await;
    assert_eq!(status, StatusCode::OK, "{reply}");
    let table: toml::Table = toml::from_str("substeps = 20000").unwrap();
    let mut plant = mtlhrl::plant::build_plant("hyperchaos8d", &table).unwrap();
    plant.reset(Some(5), &Default::default()).unwrap();
    let step = plant.step(&[1.0; 8]).unwrap();
    assert_eq!(reply["observation"], json!(step.observation));
}

#[tokio::test]
async fn integers_are_integers_as_json_schema_counts_them() {
    let r = router();
    let (status, a) = post(
        &r,
        "/v1/envs",
        json!({"plant": "pendulum", "seed": 1_152_613.0}),
    )
    .await;
    assert_eq!(status, StatusCode::CREATED, "{a}");
    let (_, b) = post(
        &r,
        "/v1/envs",
        json!({"plant": "pendulum", "seed": 1_152_613}),
    )
    .await;
    assert_eq!(
        a["observation"], b["observation"],
        "3.0 and 3 are the same seed"
    );
    let (status, v) = post(
        &r,
        "/v1/envs",
        json!({"plant": "pendulum", "num_envs": 3.0, "seed": 0}),
    )
    .await;
    assert_eq!(
        (status, v["num_envs"].as_u64()),
        (StatusCode::CREATED, Some(3)),
        "{v}"
    );
    // So is an integer config key: `max_steps: 20.0` is the episode of `max_steps: 20`, and a
    // float key takes an integer (hyperchaos8d's `horizon: 2` is 2.0 s).
    for (plant, config, field, want) in [
        (
            "pendulum",
            json!({"max_steps": 20.0}),
            "max_steps",
            json!(20),
        ),
        ("hyperchaos8d", json!({"horizon": 2}), "horizon", json!(2.0)),
    ] {
        let (status, reply) = post(&r, "/v1/envs", json!({"plant": plant, "config": config})).await;
        assert_eq!(status, StatusCode::CREATED, "{reply}");
        assert_eq!(reply["spec"][field], want, "{reply}");
    }
    let id = a["env_id"].as_str().unwrap();
    let (status, reply) = post(&r, &format!("/v1/envs/{id}/reset"), json!({"seed": 7.0})).await;
    assert_eq!(status, StatusCode::OK, "{reply}");
    let largest = json!(u64::MAX);
    let (status, _) = post(
        &r,
        "/v1/envs",
        json!({"plant": "pendulum", "seed": largest}),
    )
    .await;
    assert_eq!(
        status,
        StatusCode::CREATED,
        "the document's maximum is accepted"
    );
    let before = live_plants(&r).await;
    for bad in [
        json!(3.5),
        json!(-1),
        json!(-1.0),
        json!(1.8446744073709552e19),
        json!("3"),
        json!(1e300),
    ] {
        let (status, reply) = post(&r, "/v1/envs", json!({"plant": "pendulum", "seed": bad})).await;
        assert_error(
            status,
            &reply,
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_body",
        );
        let (status, reply) = post(
            &r,
            "/v1/envs",
            json!({"plant": "pendulum", "num_envs": bad}),
        )
        .await;
        assert_error(
            status,
            &reply,
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_body",
        );
    }
    for n in [0, 4097] {
        let (status, reply) =
            post(&r, "/v1/envs", json!({"plant": "pendulum", "num_envs": n})).await;
        assert_error(
            status,
            &reply,
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_body",
        );
    }
    assert_eq!(live_plants(&r).await, before);
    // The document says the same bounds.
    let schemas = &OPENAPI["components"]["schemas"];
    assert_eq!(
        schemas["CreateEnv"]["properties"]["num_envs"]["maximum"],
        4096
    );
    assert_eq!(schemas["Seed"]["maximum"], largest);
    assert_eq!(schemas["ModelQuery"]["properties"]["states"]["minItems"], 1);
    assert_eq!(
        schemas["ModelQuery"]["properties"]["states"]["maxItems"],
        4096
    );
    let (status, reply) = post(
        &r,
        "/v1/plants/pendulum/model",
        json!({"states": [], "actions": []}),
    )
    .await;
    assert_error(
        status,
        &reply,
        StatusCode::UNPROCESSABLE_ENTITY,
        "wrong_shape",
    );
}

/// Every documented operation, with its path filled in (an existing env, a real plant, a run
/// id).
fn operations(env_id: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for (template, item) in OPENAPI["paths"].as_object().unwrap() {
        for method in item.as_object().unwrap().keys() {
            let path = template
                .replace("{env_id}", env_id)
                .replace("{plant}", "hyperchaos8d")
                .replace("{robot}", "ur5")
                .replace("{file}", "arm.urdf")
                .replace("{index}", "0")
                .replace("{name}", "link.stl")
                .replace("{run_id}", "run-1")
                .replace("{evaluation_id}", "eval-1");
            out.push((method.to_uppercase(), path));
        }
    }
    out
}

#[tokio::test]
async fn every_route_but_health_and_the_document_needs_the_token() {
    let r = router_with(ServeConfig {
        token: Some("s3cret".into()),
        ..ServeConfig::default()
    });
    let (status, created) = call(
        &r,
        "POST",
        "/v1/envs",
        Some(json!({"plant": "hyperchaos8d", "seed": 0}).to_string()),
        Some("s3cret"),
    )
    .await;
    assert_eq!(status, StatusCode::CREATED);
    let id = created["env_id"].as_str().unwrap();
    let routes = operations(id);
    assert_eq!(routes.len(), 34, "{routes:?}");
    let mut open = Vec::new();
    for (method, path) in &routes {
        // A plausible body, so that only the token can be what refuses the request.
        let body = (method == "POST").then(|| json!({"action": vec![0.0; 8]}).to_string());
        for token in [None, Some("wrong"), Some("s3cret ")] {
            let (status, reply) = call(&r, method, path, body.clone(), token).await;
            if status == StatusCode::UNAUTHORIZED {
                assert_eq!(reply["error"]["code"], "unauthorized");
            } else {
                open.push(format!("{method} {path}"));
            }
        }
    }
    open.dedup();
    assert_eq!(
        open,
        ["GET /openapi.json", "GET /v1/health"],
        "the public routes, and no other"
    );
    // Nothing the refused requests asked for happened.
    let (status, state) = call(
        &r,
        "GET",
        &format!("/v1/envs/{id}/state"),
        None,
        Some("s3cret"),
    )
    .await;
    assert_eq!(
        (status, &state["step"]),
        (StatusCode::OK, &Value::from(0)),
        "{state}"
    );
}

/// A URDF of `joints` revolute joints in a line, alternately about z and y, each link a
/// 10 cm box of 1 kg.
fn serial_urdf(joints: usize) -> String {
    let mut text = String::from(r#"<robot name="line"><link name="l0"/>"#);
    for i in 1..=joints {
        let axis = if i % 2 == 1 { "0 0 1" } else { "0 1 0" };
        text += &format!(
            r#"<link name="l{i}"><inertial><mass value="1"/>
              <inertia ixx="0.002" iyy="0.002" izz="0.002" ixy="0" ixz="0" iyz="0"/></inertial>
              <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
            <joint name="j{i}" type="revolute"><parent link="l{p}"/><child link="l{i}"/>
              <origin xyz="0 0 0.1"/><axis xyz="{axis}"/>
              <limit lower="-2" upper="2" effort="50" velocity="3"/></joint>"#,
            p = i - 1
        );
    }
    text + "</robot>"
}

/// The spec of a served `arm` of that URDF (`joints` joints, the default 4 substeps).
fn spec(joints: usize) -> mtlhrl::plant::PlantSpec {
    let path = std::env::temp_dir().join(format!(
        "mtlhrl-limits-{}-{joints}.urdf",
        std::process::id()
    ));
    std::fs::write(&path, serial_urdf(joints)).unwrap();
    let mut table = toml::Table::new();
    table.insert("urdf".into(), path.to_str().unwrap().into());
    let plant = (mtlhrl::plant::arm::GENERIC_ENTRY.build)(&table).unwrap();
    std::fs::remove_file(&path).unwrap();
    let spec = plant.spec();
    assert_eq!(spec.action_space.dim(), joints);
    spec.clone()
}

#[test]
fn an_arm_of_more_joints_than_seven_costs_in_proportion_to_them() {
    // The arm's nominal costs were measured on the 7-joint Panda: up to 7 joints a substep
    // counts 12 us and a model point 140 us; at 14 joints twice and four times that.
    let limits = Limits::default();
    let cost = |joints| {
        limits
            .check_env(&mtlhrl::plant::arm::GENERIC_ENTRY, &spec(joints), 1)
            .unwrap()
    };
    let substeps = spec(7).substeps as f64;
    assert_eq!(cost(3), substeps * 12_000.0);
    assert_eq!(cost(7), substeps * 12_000.0);
    assert_eq!(cost(14), 2.0 * substeps * 12_000.0);
    // 10 ms over 140 us a point: 71 points a slice; over 560 us: 17.
    assert_eq!(
        limits.model_slice(&mtlhrl::plant::arm::GENERIC_ENTRY, 7),
        71
    );
    assert_eq!(
        limits.model_slice(&mtlhrl::plant::arm::GENERIC_ENTRY, 14),
        17
    );
    // A budget that holds 100 envs of 7 joints (4 substeps x 12 us each: 4.8 ms, exactly
    // 4.8e6 ns in floating point) holds 50 of 14, and says so.
    assert_eq!(substeps, 4.0);
    let tight = Limits {
        max_step_ms: 4.8,
        ..Limits::default()
    };
    assert!(
        tight
            .check_env(&mtlhrl::plant::arm::GENERIC_ENTRY, &spec(7), 100)
            .is_ok()
    );
    let refused = tight
        .check_env(&mtlhrl::plant::arm::GENERIC_ENTRY, &spec(14), 51)
        .unwrap_err();
    assert_eq!(refused.code, "invalid_config");
    assert!(
        refused.message.contains("24.00 us per arm substep")
            && refused.message.contains("or at most 50 envs"),
        "{}",
        refused.message
    );
    assert!(
        tight
            .check_env(&mtlhrl::plant::arm::GENERIC_ENTRY, &spec(14), 50)
            .is_ok()
    );
}
