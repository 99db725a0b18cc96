//! The training daemon's runs over HTTP (`/v1/runs`): a submitted run trains to its budget and
//! serves its curve; bad submissions change nothing; stop and resume; and a server killed with
//! `kill -9` mid-run resumes the run when it starts again, ending bit for bit as the same run
//! trained without a break.

use crate::common;

use std::path::Path;
use std::time::{Duration, Instant};

use serde_json::{Value, json};

/// A short SAC run's settings on the pendulum (episodes of 200 steps): checkpoints and
/// evaluations every 500 env steps, small networks (1500 steps train in about a second in a
/// test build).
const SHORT_RUN: [&str; 7] = [
    "train.eval_every=500",
    "train.checkpoint_every=500",
    "train.eval_seeds=2",
    "sac.learning_starts=200",
    "sac.batch_size=32",
    "sac.actor.width=16",
    "sac.critic.width=16",
];

/// The short run of `total_steps` env steps as a `POST /v1/runs` body.
fn short_run(total_steps: u64) -> Value {
    let config: serde_json::Map<String, Value> = SHORT_RUN
        .iter()
        .map(|set| {
            let (key, value) = set.split_once('=').unwrap();
            (key.to_string(), value.parse::<u64>().unwrap().into())
        })
        .collect();
    json!({
        "algo": "sac",
        "plant": "pendulum",
        "seed": 4,
        "total_steps": total_steps,
        "config": config,
    })
}

/// The same run as `mtlhrl train` arguments.
fn short_run_args(total_steps: u64, out: &Path) -> Vec<String> {
    let mut args: Vec<String> = [
        "train", "--algo", "sac", "--plant", "pendulum", "--seed", "4", "--out",
    ]
    .map(String::from)
    .to_vec();
    args.push(out.display().to_string());
    for set in SHORT_RUN {
        args.extend(["--set".to_string(), set.to_string()]);
    }
    args.extend([
        "--set".to_string(),
        format!("train.total_steps={total_steps}"),
    ]);
    args
}

struct Api {
    url: String,
    http: reqwest::blocking::Client,
}

impl Api {
    fn new(server: &common::Server) -> Self {
        Self {
            url: server.url.clone(),
            http: reqwest::blocking::Client::new(),
        }
    }

    fn call(&self, method: reqwest::Method, path: &str, body: Option<Value>) -> (u16, Value) {
        let mut request = self.http.request(method, format!("{}{path}", self.url));
        if let Some(body) = body {
            request = request.json(&body);
        }
        let response = request.send().expect("the server answers");
        let status = response.status().as_u16();
        let text = response.text().expect("a body");
        let value = if text.is_empty() {
            Value::Null
        } else {
            serde_json::from_str(&text).unwrap_or_else(|_| panic!("JSON: {text}"))
        };
        (status, value)
    }

    fn get(&self, path: &str) -> (u16, Value) {
        self.call(reqwest::Method::GET, path, None)
    }

    fn post(&self, path: &str, body: Value) -> (u16, Value) {
        self.call(reqwest::Method::POST, path, Some(body))
    }

    /// The run's event stream, read to its end, and its (event, data) pairs.
    fn events(&self, id: &str) -> (String, Vec<(String, Value)>) {
        let stream = self
            .http
            .get(format!("{}/v1/runs/{id}/events", self.url))
            .send()
            .expect("the server answers")
            .text()
            .expect("a body");
        let events = parse_events(&stream);
        (stream, events)
    }

    /// Polls the run until `done` holds for it (panics after `within`).
    fn wait_for(&self, id: &str, within: Duration, done: impl Fn(&Value) -> bool) -> Value {
        let start = Instant::now();
        loop {
            let (status, run) = self.get(&format!("/v1/runs/{id}"));
            assert_eq!(status, 200, "{run}");
            if done(&run) {
                return run;
            }
            assert_ne!(run["status"], "failed", "{run}");
            assert!(start.elapsed() < within, "still waiting: {run}");
            std::thread::sleep(Duration::from_millis(100));
        }
    }
}

fn finished(run: &Value) -> bool {
    run["status"] == "finished"
}

/// A curve.csv without its wall-clock column (the one column that differs between two runs).
fn without_wall_time(csv: &str) -> String {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let wall = header.iter().position(|c| *c == "wall_seconds");
    std::iter::once(header.join(","))
        .chain(lines.map(|line| {
            line.split(',')
                .enumerate()
                .filter(|(k, _)| Some(*k) != wall)
                .map(|(_, v)| v)
                .collect::<Vec<_>>()
                .join(",")
        }))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The greedy action of a SAC checkpoint's actor on the pendulum, computed here from its
/// SafeTensors weights and nothing of the crate's: `2 tanh(mean)` of the ReLU MLP's output
/// (burn stores a weight `[inputs, outputs]`), with that mean.
fn sac_greedy_by_hand(checkpoint: &Path, observation: &[f64]) -> (f64, f64) {
    let bytes = std::fs::read(checkpoint.join("actor.safetensors")).unwrap();
    let tensors = safetensors::SafeTensors::deserialize(&bytes).unwrap();
    let read = |name: &str| -> (Vec<f64>, Vec<usize>) {
        let t = tensors.tensor(name).unwrap();
        let values = t
            .data()
            .chunks_exact(4)
            .map(|b| f64::from(f32::from_le_bytes([b[0], b[1], b[2], b[3]])))
            .collect();
        (values, t.shape().to_vec())
    };
    let mut x = observation.to_vec();
    for layer in 0..3 {
        let (w, shape) = read(&format!("net.layers.{layer}.weight"));
        let (b, _) = read(&format!("net.layers.{layer}.bias"));
        let (inputs, outputs) = (shape[0], shape[1]);
        assert_eq!(inputs, x.len());
        x = (0..outputs)
            .map(|j| {
                let y = b[j] + (0..inputs).map(|i| x[i] * w[i * outputs + j]).sum::<f64>();
                if layer < 2 { y.max(0.0) } else { y }
            })
            .collect();
    }
    // The output holds the mean and the log standard deviation of the one action.
    (2.0 * x[0].tanh(), x[0])
}

/// The (event, data) pairs of a Server-Sent Events body.
fn parse_events(stream: &str) -> Vec<(String, Value)> {
    stream
        .split("\n\n")
        .filter_map(|block| {
            let name = block.lines().find_map(|l| l.strip_prefix("event: "))?;
            let data = block.lines().find_map(|l| l.strip_prefix("data: "))?;
            Some((name.to_string(), serde_json::from_str(data).unwrap()))
        })
        .collect()
}

/// The evaluation job `body`, submitted and waited for until it finishes (within two minutes).
fn evaluation(api: &Api, body: Value) -> Value {
    let (status, job) = api.post("/v1/evaluations", body.clone());
    assert_eq!((status, &job["status"]), (201, &json!("queued")), "{job}");
    finished_evaluation(api, &job)
}

/// Evaluation `job` once it has finished (within two minutes; failing it fails the test).
fn finished_evaluation(api: &Api, job: &Value) -> Value {
    let path = format!("/v1/evaluations/{}", job["evaluation_id"].as_str().unwrap());
    let start = Instant::now();
    loop {
        let (_, job) = api.get(&path);
        if job["status"] == "finished" {
            return job;
        }
        assert_ne!(job["status"], "failed", "{job}");
        assert!(start.elapsed() < Duration::from_secs(120), "{job}");
        std::thread::sleep(Duration::from_millis(50));
    }
}

#[test]
fn a_run_that_keeps_its_best_policy_serves_and_evaluates_the_one_checkpoint_dir_loads() {
    let data = common::scratch("runs-keep-best");
    let server = common::Server::start(&["--data-dir", data.to_str().unwrap(), "--max-runs", "1"]);
    let api = Api::new(&server);
    let mut body = short_run(1500);
    body["config"]["train.keep_best"] = json!("return");
    body["config"]["train.eval_first_seed"] = json!(100);
    let (status, run) = api.post("/v1/runs", body);
    assert_eq!(status, 201, "{run}");
    api.wait_for("run-1", Duration::from_secs(300), finished);
    let train = data.join("runs/run-1/train");
    // The best evaluation is not the last (the first's return is the highest on this seed), so
    // the kept policy and the latest checkpoint act apart: the test can tell them apart.
    let state: Value =
        serde_json::from_str(&std::fs::read_to_string(train.join("best/state.json")).unwrap())
            .unwrap();
    assert_eq!(state["progress"]["best"][0], 500, "{}", state["progress"]);
    let observation = [0.6, -0.8, 0.3];
    let act = |dir: &Path| {
        let (mut policy, _) = mtlhrl::learn::run::load_policy(dir).unwrap();
        policy.reset(0);
        policy.act(&observation, 0.0).unwrap()
    };
    let (kept, latest) = (act(&train), act(&train.join("checkpoint")));
    assert_eq!(
        kept,
        act(&train.join("best")),
        "checkpoint:DIR on a run is its best"
    );
    assert_ne!(kept, latest);
    // The act route and a session act with the kept policy, bit for bit.
    let (status, reply) = api.post(
        "/v1/policies/run-1/act",
        json!({"observation": observation}),
    );
    assert_eq!((status, &reply), (200, &json!({"action": kept})));
    let (_, reply) = api.post(
        "/v1/policies/run-1/act",
        json!({"observation": observation, "time": 0.0, "session": "s", "reset": true}),
    );
    assert_eq!(reply, json!({"action": kept}));
    // An evaluation of run:run-1 is `mtlhrl eval --controller checkpoint:TRAIN_DIR`'s report.
    let job = evaluation(
        &api,
        json!({"plant": "pendulum", "controller": "run:run-1", "seeds": 2}),
    );
    let checkpoint = format!("checkpoint:{}", train.display());
    let args = [
        "eval",
        "--plant",
        "pendulum",
        "--controller",
        &checkpoint,
        "--seeds",
        "2",
    ];
    let expected: Value =
        serde_json::from_str(&common::ok(&[&args[..], &["--format", "json"]].concat())).unwrap();
    assert_eq!(job["result"]["per_seed"], expected["per_seed"], "{job}");
    let latest_dir = format!("checkpoint:{}", train.join("checkpoint").display());
    let args = [
        "eval",
        "--plant",
        "pendulum",
        "--controller",
        &latest_dir,
        "--seeds",
        "2",
    ];
    let latest: Value =
        serde_json::from_str(&common::ok(&[&args[..], &["--format", "json"]].concat())).unwrap();
    assert_ne!(job["result"]["per_seed"], latest["per_seed"]);
}

#[test]
fn a_run_trains_to_its_budget_and_serves_its_curve_and_config() {
    let data = common::scratch("runs-basic");
    let server = common::Server::start(&["--data-dir", data.to_str().unwrap(), "--max-runs", "1"]);
    let api = Api::new(&server);
    let (status, run) = api.post("/v1/runs", short_run(1500));
    assert_eq!(status, 201, "{run}");
    assert_eq!(
        (&run["run_id"], &run["total_steps"]),
        (&json!("run-1"), &json!(1500))
    );
    let run = api.wait_for("run-1", Duration::from_secs(300), finished);
    // The budget ends the run mid-episode, after 7 episodes of 200 steps.
    assert_eq!(run["progress"]["env_steps"], 1500, "{run}");
    assert_eq!(run["progress"]["episodes"], 7, "{run}");
    assert_eq!(
        run["effective_config"]["train"]["total_steps"], 1500,
        "{run}"
    );
    assert_eq!(run["effective_config"]["sac"]["batch_size"], 32, "{run}");
    let (_, curve) = api.get("/v1/runs/run-1/curve");
    let points = curve["points"].as_array().unwrap();
    // Evaluations every 500 env steps.
    let steps: Vec<&Value> = points.iter().map(|p| &p["env_steps"]).collect();
    assert_eq!(steps, [&json!(500), &json!(1000), &json!(1500)], "{curve}");
    // Each point's IAE is the curve file's, to the last digit.
    let file = std::fs::read_to_string(data.join("runs/run-1/train/curve.csv")).unwrap();
    let iae: Vec<f64> = file
        .lines()
        .skip(1)
        .map(|line| line.split(',').nth(5).unwrap().parse().unwrap())
        .collect();
    let served: Vec<f64> = points.iter().map(|p| p["iae"].as_f64().unwrap()).collect();
    assert_eq!(served, iae);
    // The CSV is the run's file, and the JSON its rows.
    let csv = api
        .http
        .get(format!("{}/v1/runs/run-1/curve", api.url))
        .header("Accept", "text/csv")
        .send()
        .unwrap()
        .text()
        .unwrap();
    let file = data.join("runs/run-1/train/curve.csv");
    assert_eq!(csv, std::fs::read_to_string(file).unwrap());
    let (_, list) = api.get("/v1/runs?status=finished");
    assert_eq!(list["runs"].as_array().unwrap().len(), 1, "{list}");
    let (_, list) = api.get("/v1/runs?status=running");
    assert!(list["runs"].as_array().unwrap().is_empty(), "{list}");
    // The event stream of an ended run: every evaluation, the progress, the status; then it ends.
    let (stream, events) = api.events("run-1");
    let names: Vec<&str> = events.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        [
            "evaluation",
            "evaluation",
            "evaluation",
            "progress",
            "status"
        ],
        "{stream}"
    );
    assert_eq!(events[2].1["env_steps"], 1500);
    assert_eq!(events[4].1["status"], "finished");
    // Its policy acts over HTTP as the checkpoint does in process, bit for bit.
    let observation = [0.6, -0.8, 0.3];
    let (mut policy, _) =
        mtlhrl::learn::run::load_policy(&data.join("runs/run-1/train/checkpoint")).unwrap();
    policy.reset(0);
    let expected = policy.act(&observation, 0.0).unwrap();
    let (status, reply) = api.post(
        "/v1/policies/run-1/act",
        json!({"observation": observation}),
    );
    assert_eq!((status, &reply), (200, &json!({"action": expected})));
    let (_, batch) = api.post(
        "/v1/policies/run-1/act",
        json!({"observations": [observation, [1.0, 0.0, 0.0]], "times": [0.0, 0.5]}),
    );
    assert_eq!(batch["actions"][0], json!(expected), "{batch}");
    assert_eq!(batch["actions"].as_array().unwrap().len(), 2, "{batch}");
    // A session steps an episode; every action stays in the pendulum's torque box.
    for k in 0..3 {
        let body = json!({"observation": observation, "time": 0.05 * k as f64, "session": "s", "reset": k == 0});
        let (status, reply) = api.post("/v1/policies/run-1/act", body);
        assert_eq!(status, 200, "{reply}");
        assert!(
            reply["action"][0].as_f64().is_some_and(|u| u.abs() <= 2.0),
            "{reply}"
        );
    }
    // A live episode driven by the run's policy steps as the policy does in process.
    let (status, env) = api.post("/v1/envs", json!({"plant": "pendulum"}));
    assert_eq!(status, 201, "{env}");
    let live = format!("/v1/envs/{}/live", env["env_id"].as_str().unwrap());
    let (status, played) = api.post(
        &live,
        json!({"controller": "run:run-1", "seed": 5, "steps": 30}),
    );
    assert_eq!(status, 201, "{played}");
    let (mut policy, _) = mtlhrl::learn::run::load_policy(&data.join("runs/run-1/train")).unwrap();
    let mut plant = mtlhrl::plant::build_plant("pendulum", &toml::Table::new()).unwrap();
    let reset = plant
        .reset(Some(5), &mtlhrl::plant::ResetOptions::default())
        .unwrap();
    policy.reset(5);
    let mut observation = reset.observation;
    let mut state = reset.info.state;
    for _ in 0..30 {
        let time = plant.info().unwrap().time;
        let step = plant
            .step(&policy.act(&observation, time).unwrap())
            .unwrap();
        (observation, state) = (step.observation, step.info.state);
    }
    assert_eq!(played["frame"]["step"], 30, "{played}");
    assert_eq!(played["frame"]["state"], json!(state));
    // The route's actions are an independent computation's, out to where the squash saturates
    // (a policy that left out its tanh, or clipped instead, would answer otherwise there).
    let checkpoint = data.join("runs/run-1/train/checkpoint");
    let mut saturated = 0;
    for scale in [1.0, 3.0, 10.0, 30.0, 100.0] {
        let observation = [0.6 * scale, -0.8 * scale, 0.3 * scale];
        let (expected, mean) = sac_greedy_by_hand(&checkpoint, &observation);
        saturated += usize::from(mean.abs() >= 1.5);
        let (_, reply) = api.post(
            "/v1/policies/run-1/act",
            json!({"observation": observation}),
        );
        let got = reply["action"][0].as_f64().unwrap();
        // f32 networks: a few ulps of the pre-activations, well under 1e-5 of the box.
        assert!(
            (got - expected).abs() < 1e-5,
            "x{scale}: {got} against {expected}"
        );
    }
    assert!(
        saturated >= 1,
        "no input reached |mean| >= 1.5: the check would be vacuous"
    );
    for (body, code) in [
        (json!({"observation": [0.6, -0.8]}), "wrong_shape"),
        (
            json!({"observation": observation, "times": [0.0]}),
            "invalid_body",
        ),
        (
            json!({"observations": [observation], "times": [0.0, 1.0]}),
            "wrong_shape",
        ),
        (
            json!({"observations": [observation], "session": "s"}),
            "invalid_body",
        ),
        (
            json!({"observation": observation, "reset": true}),
            "invalid_body",
        ),
    ] {
        let (status, reply) = api.post("/v1/policies/run-1/act", body.clone());
        assert_eq!(
            (status, &reply["error"]["code"]),
            (422, &json!(code)),
            "{body}: {reply}"
        );
    }
    // Evaluation jobs: the run's policy and a model-based controller, each the report
    // `mtlhrl eval --format json` gives.
    let checkpoint = format!("checkpoint:{}", data.join("runs/run-1/train").display());
    let mut last_accepted = String::new();
    for (body, cli) in [
        (
            json!({"plant": "pendulum", "controller": "run:run-1", "seeds": 2}),
            vec![
                "--plant",
                "pendulum",
                "--controller",
                checkpoint.as_str(),
                "--seeds",
                "2",
            ],
        ),
        (
            json!({"plant": "pendulum", "controller": "run:run-1", "against": "zero", "seeds": 2}),
            vec![
                "--plant",
                "pendulum",
                "--controller",
                checkpoint.as_str(),
                "--against",
                "zero",
                "--seeds",
                "2",
            ],
        ),
        (
            json!({"plant": "hyperchaos8d", "controller": "reference", "seeds": 2,
                   "config": {"plant.horizon": 1.0}}),
            vec![
                "--plant",
                "hyperchaos8d",
                "--controller",
                "reference",
                "--seeds",
                "2",
                "--set",
                "plant.horizon=1.0",
            ],
        ),
        (
            json!({"plant": "hyperchaos8d", "controller": "reference", "seeds": 2,
                   "training_defaults": true, "config": {"plant.horizon": 1.0}}),
            vec![
                "--plant",
                "hyperchaos8d",
                "--controller",
                "reference",
                "--seeds",
                "2",
                "--training-defaults",
                "--set",
                "plant.horizon=1.0",
            ],
        ),
    ] {
        let job = evaluation(&api, body.clone());
        last_accepted = job["evaluation_id"].as_str().unwrap().to_string();
        let expected: Value = serde_json::from_str(&common::ok(
            &[&["eval"], &cli[..], &["--format", "json"]].concat(),
        ))
        .unwrap();
        // With `against`, `paired` too (the CLI's controller is named by its checkpoint path,
        // the service's by the run: the figures are compared, not the names).
        for key in ["per_seed", "mean", "std", "diverged", "config"] {
            assert_eq!(job["result"][key], expected[key], "{key}: {body}");
        }
        for index in ["iae", "ise", "energy"] {
            assert_eq!(
                job["result"]["paired"][index], expected["paired"][index],
                "{index}: {body}"
            );
        }
        assert_eq!(job["against"], body["against"], "{job}");
        let training_defaults = body.get("training_defaults").unwrap_or(&json!(false));
        assert_eq!(&job["training_defaults"], training_defaults, "{job}");
    }
    for (body, status, code) in [
        (
            json!({"plant": "pendulum", "controller": "lqr9"}),
            404,
            "unknown_controller",
        ),
        (
            json!({"plant": "pendulum", "controller": "run:run-99"}),
            404,
            "unknown_run",
        ),
        (
            json!({"plant": "pendulum", "controller": "zero", "against": "lqr9"}),
            404,
            "unknown_controller",
        ),
        (
            json!({"plant": "pendulum", "controller": "zero", "against": "run:run-99"}),
            404,
            "unknown_run",
        ),
        (
            json!({"plant": "pendulum", "controller": "zero", "against": "reference", "seeds": 1}),
            422,
            "invalid_config",
        ),
        (
            // Alone, 200 seeds of 7500 steps (1.5M) fit the job's 2M; with a second controller not.
            json!({"plant": "hyperchaos8d", "controller": "zero", "against": "reference",
                   "seeds": 200, "config": {"plant.horizon": 75.0}}),
            422,
            "invalid_config",
        ),
        (
            json!({"plant": "arm5dof", "controller": "reference", "config": {"plant.urdf": "/etc/passwd"}}),
            422,
            "invalid_config",
        ),
        (
            json!({"plant": "pendulum", "controller": "zero", "config": {"eval.seeds": 100000}}),
            422,
            "invalid_config",
        ),
        (
            json!({"plant": "hyperchaos8d", "controller": "run:run-1"}),
            422,
            "invalid_config",
        ),
        (
            json!({"plant": "hyperchaos8d", "controller": "zero", "seeds": 200,
                   "config": {"plant.horizon": 1000.0}}),
            422,
            "invalid_config",
        ),
        (
            json!({"plant": "pendulum", "controller": "zero", "seeds": 0}),
            422,
            "invalid_config",
        ),
        (
            json!({"plant": "pendulum", "controller": "zero", "config": {"plant.nope": 1}}),
            422,
            "invalid_config",
        ),
        (
            json!({"plant": "hyperchaos8d", "controller": "reference", "training_defaults": "yes"}),
            422,
            "invalid_body",
        ),
        (
            // The training defaults' overlay goes under `config`, which still gets checked.
            json!({"plant": "hyperchaos8d", "controller": "reference", "training_defaults": true,
                   "config": {"controller.feedback_lqr.action_weight": -1.0}}),
            422,
            "invalid_config",
        ),
    ] {
        let (got, reply) = api.post("/v1/evaluations", body.clone());
        assert_eq!(
            (got, &reply["error"]["code"]),
            (status, &json!(code)),
            "{body}: {reply}"
        );
    }
    // The refused requests queued nothing: the id after the last accepted one is unknown.
    let next: u64 = last_accepted
        .strip_prefix("eval-")
        .unwrap()
        .parse()
        .unwrap();
    let (status, reply) = api.get(&format!("/v1/evaluations/eval-{}", next + 1));
    assert_eq!(
        (status, &reply["error"]["code"]),
        (404, &json!("unknown_evaluation"))
    );
    let (status, reply) = api.get("/v1/evaluations/eval-99");
    assert_eq!(
        (status, &reply["error"]["code"]),
        (404, &json!("unknown_evaluation"))
    );
    // A finished run resumes only with a larger budget, and then trains on to it.
    let (status, body) = api.post("/v1/runs/run-1/resume", json!({}));
    assert_eq!(
        (status, &body["error"]["code"]),
        (409, &json!("conflict")),
        "{body}"
    );
    let (status, body) = api.post("/v1/runs/run-1/resume", json!({"total_steps": 2000}));
    assert_eq!(status, 200, "{body}");
    let run = api.wait_for("run-1", Duration::from_secs(300), finished);
    assert_eq!(run["progress"]["env_steps"], 2000, "{run}");
    let (status, _) = api.call(reqwest::Method::DELETE, "/v1/runs/run-1", None);
    assert_eq!(status, 204);
    assert!(!data.join("runs/run-1").exists());
    let (status, body) = api.get("/v1/runs/run-1");
    assert_eq!(
        (status, &body["error"]["code"]),
        (404, &json!("unknown_run"))
    );
    drop(server);
    std::fs::remove_dir_all(&data).unwrap();
}

#[test]
fn the_act_route_follows_a_resumed_run_while_a_session_keeps_its_checkpoint_until_evicted() {
    use mtlhrl::runs::policy::MAX_SESSIONS;
    let data = common::scratch("runs-policy-cache");
    let server = common::Server::start(&["--data-dir", data.to_str().unwrap(), "--max-runs", "1"]);
    let api = Api::new(&server);
    let (status, run) = api.post("/v1/runs", short_run(1000));
    assert_eq!(status, 201, "{run}");
    api.wait_for("run-1", Duration::from_secs(300), finished);
    let checkpoint = data.join("runs/run-1/train/checkpoint");
    let observation = [0.6, -0.8, 0.3];
    let act_of = |dir: &Path| {
        let (mut policy, _) = mtlhrl::learn::run::load_policy(dir).unwrap();
        policy.reset(0);
        json!({"action": policy.act(&observation, 0.0).unwrap()})
    };
    let act = |session: Option<&str>, reset: bool| {
        let mut body = json!({"observation": observation, "time": 0.0});
        if let Some(session) = session {
            body["session"] = json!(session);
            body["reset"] = json!(reset);
        }
        let (status, reply) = api.post("/v1/policies/run-1/act", body);
        assert_eq!(status, 200, "{reply}");
        reply
    };
    let first = act_of(&checkpoint);
    assert_eq!(act(None, false), first);
    assert_eq!(act(Some("kept"), true), first);
    // The run trains on: a newer checkpoint, which acts otherwise.
    let (status, body) = api.post("/v1/runs/run-1/resume", json!({"total_steps": 1500}));
    assert_eq!(status, 200, "{body}");
    let run = api.wait_for("run-1", Duration::from_secs(300), finished);
    assert_eq!(run["progress"]["env_steps"], 1500, "{run}");
    let second = act_of(&checkpoint);
    assert_ne!(first, second);
    // A request without a session acts with the newest checkpoint (the cache is stale) ...
    assert_eq!(act(None, false), second);
    // ... a session goes on with the one it began on ...
    assert_eq!(act(Some("kept"), false), first);
    // ... until MAX_SESSIONS newer sessions evict it, the least recently used: it then begins
    // again, on the newest.
    for k in 0..MAX_SESSIONS {
        assert_eq!(act(Some(&format!("s{k}")), true), second);
    }
    assert_eq!(act(Some("kept"), false), second);
    drop(server);
    std::fs::remove_dir_all(&data).unwrap();
}

#[test]
fn a_running_run_stops_resumes_within_its_budget_and_deletes_with_its_process() {
    let data = common::scratch("runs-running");
    let server = common::Server::start(&["--data-dir", data.to_str().unwrap(), "--max-runs", "1"]);
    let api = Api::new(&server);
    let (status, run) = api.post("/v1/runs", short_run(200_000));
    assert_eq!(status, 201, "{run}");
    let checkpointed = |run: &Value| {
        run["status"] == "running" && run["progress"]["env_steps"].as_u64() >= Some(500)
    };
    api.wait_for("run-1", Duration::from_secs(120), checkpointed);
    // Running, it does not resume; it stops, and stays where it stopped.
    let (status, body) = api.post("/v1/runs/run-1/resume", json!({}));
    assert_eq!(
        (status, &body["error"]["code"]),
        (409, &json!("conflict")),
        "{body}"
    );
    let (status, run) = api.post("/v1/runs/run-1/stop", json!({}));
    assert_eq!((status, &run["status"]), (200, &json!("stopped")), "{run}");
    let stopped_at = api.get("/v1/runs/run-1").1["progress"]["env_steps"].clone();
    std::thread::sleep(Duration::from_millis(500));
    let (_, later) = api.get("/v1/runs/run-1");
    assert_eq!(later["progress"]["env_steps"], stopped_at, "{later}");
    assert!(stopped_at.as_u64().unwrap() < 200_000, "{later}");
    // A resume below the run's budget is refused and changes nothing.
    let (status, body) = api.post("/v1/runs/run-1/resume", json!({"total_steps": 1000}));
    assert_eq!(
        (status, &body["error"]["code"]),
        (422, &json!("invalid_config")),
        "{body}"
    );
    assert_eq!(api.get("/v1/runs/run-1").1["status"], "stopped");
    // Resumed, it trains on from its checkpoint; deleted while running, its process goes with
    // it: nothing writes into its directory again.
    let (status, body) = api.post("/v1/runs/run-1/resume", json!({}));
    assert_eq!(status, 200, "{body}");
    let beyond = |run: &Value| {
        run["status"] == "running" && run["progress"]["env_steps"].as_u64() > stopped_at.as_u64()
    };
    api.wait_for("run-1", Duration::from_secs(120), beyond);
    let (status, _) = api.call(reqwest::Method::DELETE, "/v1/runs/run-1", None);
    assert_eq!(status, 204);
    std::thread::sleep(Duration::from_millis(500));
    assert!(!data.join("runs/run-1").exists());
    let (status, body) = api.get("/v1/runs/run-1");
    assert_eq!(
        (status, &body["error"]["code"]),
        (404, &json!("unknown_run")),
        "{body}"
    );
    drop(server);
    std::fs::remove_dir_all(&data).unwrap();
}

#[test]
fn an_evaluation_left_queued_by_a_stopped_server_runs_under_the_next() {
    let data = common::scratch("runs-job-requeued");
    let job = json!({"plant": "hyperchaos8d", "controller": "reference", "seeds": 2,
                     "config": {"plant.horizon": 0.5}});
    // A server that runs nothing queues the job, and stops.
    let server = common::Server::start(&["--data-dir", data.to_str().unwrap(), "--max-runs", "0"]);
    let (status, queued) = Api::new(&server).post("/v1/evaluations", job);
    assert_eq!(
        (status, &queued["status"]),
        (201, &json!("queued")),
        "{queued}"
    );
    drop(server);
    // The next one runs it to the report `mtlhrl eval` gives.
    let server = common::Server::start(&["--data-dir", data.to_str().unwrap(), "--max-runs", "1"]);
    let api = Api::new(&server);
    let done = finished_evaluation(&api, &queued);
    let args = [
        "eval",
        "--plant",
        "hyperchaos8d",
        "--controller",
        "reference",
        "--seeds",
        "2",
    ];
    let set = ["--set", "plant.horizon=0.5", "--format", "json"];
    let expected: Value =
        serde_json::from_str(&common::ok(&[&args[..], &set[..]].concat())).unwrap();
    assert_eq!(done["result"]["per_seed"], expected["per_seed"], "{done}");
    drop(server);
    std::fs::remove_dir_all(&data).unwrap();
}

#[test]
fn an_unreadable_evaluation_record_is_reported_and_keeps_neither_the_server_nor_the_others_down() {
    let data = common::scratch("runs-broken-job");
    let serve = ["--data-dir", data.to_str().unwrap(), "--max-runs", "1"];
    let job = json!({"plant": "hyperchaos8d", "controller": "reference", "seeds": 2,
                     "config": {"plant.horizon": 0.5}});
    let server = common::Server::start(&serve);
    let api = Api::new(&server);
    let first = evaluation(&api, job.clone());
    let second = evaluation(&api, job.clone());
    drop(server);
    let broken = data
        .join("evaluations")
        .join(first["evaluation_id"].as_str().unwrap());
    std::fs::write(
        broken.join("job.json"),
        "{\"id\": \"eval-1\", \"request\": ",
    )
    .unwrap();
    let server = common::Server::start(&serve);
    let api = Api::new(&server);
    // The other job is kept, report and all.
    let (status, kept) = api.get(&format!(
        "/v1/evaluations/{}",
        second["evaluation_id"].as_str().unwrap()
    ));
    assert_eq!((status, &kept), (200, &second));
    // The broken one is reported as such, without the server's paths.
    let (status, reply) = api.get(&format!(
        "/v1/evaluations/{}",
        first["evaluation_id"].as_str().unwrap()
    ));
    assert_eq!(
        (status, &reply["error"]["code"]),
        (409, &json!("conflict")),
        "{reply}"
    );
    let message = reply["error"]["message"].as_str().unwrap();
    assert!(message.contains("could not be read"), "{message}");
    assert!(!message.contains(data.to_str().unwrap()), "{message}");
    // A new job takes a new id: the broken one's is never given out again.
    let third = evaluation(&api, job);
    assert_eq!(third["evaluation_id"], "eval-3", "{third}");
    assert_eq!(third["result"], second["result"]);
    drop(server);
    std::fs::remove_dir_all(&data).unwrap();
}

#[test]
fn the_runs_and_evaluations_a_service_takes_are_bounded_at_their_limits() {
    use mtlhrl::runs::evaluation::{MAX_PHYSICS_SECONDS, MAX_QUEUED};
    use mtlhrl::runs::{MAX_QUEUED_RUNS, MAX_RUN_PHYSICS_SECONDS, MAX_RUN_STEPS};
    let data = common::scratch("runs-bounds");
    // Nothing runs with --max-runs 0: every accepted run and job stays queued.
    let server = common::Server::start(&["--data-dir", data.to_str().unwrap(), "--max-runs", "0"]);
    let api = Api::new(&server);
    let refused = |path: &str, body: Value, status: u16, code: &str| {
        let (got, reply) = api.post(path, body.clone());
        assert_eq!(
            (got, &reply["error"]["code"]),
            (status, &json!(code)),
            "{body}: {reply}"
        );
        reply["error"]["message"].as_str().unwrap().to_string()
    };
    // The env steps of a run.
    let message = refused(
        "/v1/runs",
        short_run(MAX_RUN_STEPS + 1),
        422,
        "invalid_config",
    );
    assert!(message.contains(&MAX_RUN_STEPS.to_string()), "{message}");
    // Its physics: arm5dof at 1000 substeps a control step, one step over the most that fit.
    let entry = mtlhrl::plant::entry("arm5dof").unwrap();
    let mut table = toml::Table::new();
    table.insert("substeps".into(), 1000.into());
    let plant = mtlhrl::plant::build_plant("arm5dof", &table).unwrap();
    let step_ns = entry.step_ns(plant.spec());
    let most = (MAX_RUN_PHYSICS_SECONDS * 1e9 / step_ns).floor() as u64;
    let heavy = |steps: u64| {
        json!({"algo": "sac", "plant": "arm5dof", "total_steps": steps,
               "config": {"plant.substeps": 1000}})
    };
    let message = refused("/v1/runs", heavy(most + 1), 422, "invalid_config");
    assert!(
        message.contains(&format!("at most {most} env steps")),
        "{message}"
    );
    let (status, reply) = api.post("/v1/runs", heavy(most));
    assert_eq!(status, 201, "{reply}");
    // The queue: full at MAX_QUEUED_RUNS, the one above them refused, nothing written for it.
    for _ in 1..MAX_QUEUED_RUNS {
        let (status, reply) = api.post("/v1/runs", short_run(1500));
        assert_eq!(status, 201, "{reply}");
    }
    let message = refused("/v1/runs", short_run(1500), 429, "queue_full");
    assert!(message.contains(&MAX_QUEUED_RUNS.to_string()), "{message}");
    let (_, list) = api.get("/v1/runs");
    assert_eq!(list["runs"].as_array().unwrap().len(), MAX_QUEUED_RUNS);
    // An evaluation's physics: the seeds of arm5dof episodes at 1000 substeps that fit, and one
    // more seed.
    let episode_ns = plant.spec().max_steps as f64 * step_ns;
    let seeds = (MAX_PHYSICS_SECONDS * 1e9 / episode_ns).floor() as u64;
    assert!((2..200).contains(&seeds), "{seeds}");
    let job = |seeds: u64| {
        json!({"plant": "arm5dof", "controller": "reference", "seeds": seeds,
               "config": {"plant.substeps": 1000}})
    };
    let message = refused("/v1/evaluations", job(seeds + 1), 422, "invalid_config");
    assert!(message.contains("s of physics"), "{message}");
    let (status, reply) = api.post("/v1/evaluations", job(seeds));
    assert_eq!(status, 201, "{reply}");
    // Fixed parameter draws multiply the episodes: the seeds that fit, on 2 draws, do not.
    let mut drawn = job(seeds);
    drawn["config"]["eval.draws"] = json!(2);
    let message = refused("/v1/evaluations", drawn, 422, "invalid_config");
    assert!(message.contains("s of physics"), "{message}");
    // The evaluation queue.
    let light = json!({"plant": "hyperchaos8d", "controller": "reference", "seeds": 2});
    for _ in 1..MAX_QUEUED {
        let (status, reply) = api.post("/v1/evaluations", light.clone());
        assert_eq!(status, 201, "{reply}");
    }
    refused("/v1/evaluations", light, 429, "queue_full");
    drop(server);
    std::fs::remove_dir_all(&data).unwrap();
}

#[test]
fn bad_submissions_are_refused_and_change_nothing() {
    let data = common::scratch("runs-bad");
    let server = common::Server::start(&["--data-dir", data.to_str().unwrap(), "--max-runs", "0"]);
    let api = Api::new(&server);
    let with = |key: &str, value: Value| {
        let mut body = short_run(1500);
        body[key] = value;
        body
    };
    for (body, status, code) in [
        (with("algo", json!("sax")), 422, "invalid_config"),
        (with("plant", json!("pendulum2")), 404, "unknown_plant"),
        (
            with("config", json!({"sac.no_such_key": 1})),
            422,
            "invalid_config",
        ),
        (
            with("config", json!({"train.eval_every": 0})),
            422,
            "invalid_config",
        ),
        (
            with("config", json!({"sac.batch_size": null})),
            422,
            "invalid_config",
        ),
        (with("total_steps", json!(-5)), 422, "invalid_body"),
        // train.seed is a TOML integer: at most 2^63 - 1.
        (with("seed", json!(u64::MAX)), 422, "invalid_config"),
        (with("extra", json!(1)), 422, "invalid_body"),
        // The service opens no path a client names.
        (
            json!({"algo": "sac", "plant": "arm5dof", "config": {"plant.urdf": "/etc/passwd"}}),
            422,
            "invalid_config",
        ),
    ] {
        let (got, reply) = api.post("/v1/runs", body.clone());
        assert_eq!(
            (got, &reply["error"]["code"]),
            (status, &json!(code)),
            "{body}: {reply}"
        );
    }
    let (_, list) = api.get("/v1/runs");
    assert_eq!(list, json!({"runs": []}));
    assert_eq!(std::fs::read_dir(data.join("runs")).unwrap().count(), 0);
    // With no slot (--max-runs 0) a run waits queued; it stops, and stops only once.
    let (status, _) = api.post("/v1/runs", short_run(1500));
    assert_eq!(status, 201);
    let (status, run) = api.post("/v1/runs/run-1/stop", json!({}));
    assert_eq!((status, &run["status"]), (200, &json!("stopped")), "{run}");
    let (status, body) = api.post("/v1/runs/run-1/stop", json!({}));
    assert_eq!(
        (status, &body["error"]["code"]),
        (409, &json!("conflict")),
        "{body}"
    );
    let (status, body) = api.post("/v1/runs/run-9/stop", json!({}));
    assert_eq!(
        (status, &body["error"]["code"]),
        (404, &json!("unknown_run")),
        "{body}"
    );
    let (status, body) = api.post(
        "/v1/policies/run-1/act",
        json!({"observation": [0.0, 1.0, 0.0]}),
    );
    assert_eq!(
        (status, &body["error"]["code"]),
        (409, &json!("conflict")),
        "{body}"
    );
    let (status, body) = api.post(
        "/v1/evaluations",
        json!({"plant": "pendulum", "controller": "run:run-1"}),
    );
    assert_eq!(
        (status, &body["error"]["code"]),
        (409, &json!("conflict")),
        "{body}"
    );
    let (status, body) = api.get("/v1/runs?status=bogus");
    assert_eq!(
        (status, &body["error"]["code"]),
        (422, &json!("invalid_query")),
        "{body}"
    );
    drop(server);
    std::fs::remove_dir_all(&data).unwrap();
}

#[test]
fn a_server_killed_mid_run_resumes_it_and_the_run_ends_bit_for_bit_as_an_unbroken_one() {
    let data = common::scratch("runs-durable");
    let reference = common::scratch("runs-durable-reference");
    // Long enough (about 4 s) that the kill lands mid-run.
    let args = short_run_args(6000, &reference);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    common::ok(&args);

    let serve = ["--data-dir", data.to_str().unwrap(), "--max-runs", "1"];
    let server = common::Server::start(&serve);
    let api = Api::new(&server);
    assert_eq!(api.post("/v1/runs", short_run(6000)).0, 201);
    // Past the first checkpoint (500 env steps), before the end.
    let run = api.wait_for("run-1", Duration::from_secs(300), |run| {
        run["progress"]["env_steps"].as_u64().unwrap_or(0) >= 800 || finished(run)
    });
    assert_eq!(
        run["status"], "running",
        "the kill must land mid-run: {run}"
    );
    let pid = server.pid().to_string();
    let killed = std::process::Command::new("kill")
        .args(["-9", &pid])
        .status()
        .unwrap();
    assert!(killed.success());
    drop(server);

    let server = common::Server::start(&serve);
    let api = Api::new(&server);
    let (_, list) = api.get("/v1/runs");
    assert_eq!(list["runs"][0]["run_id"], "run-1", "{list}");
    // Followed live to its end: every evaluation once, in order, and the run's end last.
    let (stream, events) = api.events("run-1");
    let steps: Vec<u64> = events
        .iter()
        .filter(|(name, _)| name == "evaluation")
        .map(|(_, point)| point["env_steps"].as_u64().unwrap())
        .collect();
    assert_eq!(
        steps,
        (1..=12).map(|k| 500 * k).collect::<Vec<u64>>(),
        "{stream}"
    );
    let (last, run) = events.last().unwrap();
    assert_eq!(
        (last.as_str(), &run["status"]),
        ("status", &json!("finished"))
    );
    let log = std::fs::read_to_string(data.join("runs/run-1/log.txt")).unwrap();
    assert!(log.contains("train --resume train"), "{log}");
    let train = data.join("runs/run-1/train");
    for file in ["episodes.csv", "curve.csv"] {
        let read =
            |dir: &Path| without_wall_time(&std::fs::read_to_string(dir.join(file)).unwrap());
        assert_eq!(read(&train), read(&reference), "{file}");
    }
    // The trained policies act alike: the same evaluation, to the last bit.
    let eval = |dir: &Path| {
        let controller = format!("checkpoint:{}", dir.display());
        let report: Value = serde_json::from_str(&common::ok(&[
            "eval",
            "--plant",
            "pendulum",
            "--controller",
            &controller,
            "--seeds",
            "2",
            "--format",
            "json",
        ]))
        .unwrap();
        report["per_seed"].clone()
    };
    assert_eq!(eval(&train), eval(&reference));
    drop(server);
    std::fs::remove_dir_all(&data).unwrap();
    std::fs::remove_dir_all(&reference).unwrap();
}

#[test]
fn the_cli_submits_watches_lists_stops_and_deletes_runs() {
    let data = common::scratch("runs-cli");
    let server = common::Server::start_with_env(
        &["--data-dir", data.to_str().unwrap(), "--max-runs", "1"],
        &[("MTLHRL_TOKEN", "t0ken")],
    );
    // `mtlhrl runs ARGS --remote URL --token TOKEN`, run to completion.
    let runs = |args: &[&str], token: &str| {
        let mut all = vec!["runs"];
        all.extend_from_slice(args);
        all.extend(["--remote", server.url.as_str(), "--token", token]);
        common::mtlhrl(&all)
    };
    let ok = |args: &[&str]| {
        let out = runs(args, "t0ken");
        let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
        assert!(out.status.success(), "{args:?}: {stderr}");
        (String::from_utf8_lossy(&out.stdout).into_owned(), stderr)
    };
    let refused = |args: &[&str], token: &str| {
        let out = runs(args, token);
        assert!(!out.status.success(), "{args:?} should fail");
        String::from_utf8_lossy(&out.stderr).into_owned()
    };
    let mut submit = vec![
        "submit",
        "--algo",
        "sac",
        "--plant",
        "pendulum",
        "--seed",
        "4",
        "--total-steps",
        "1500",
        "--watch",
    ];
    for set in SHORT_RUN {
        submit.extend(["--set", set]);
    }
    let (_, stderr) = ok(&submit);
    assert!(
        stderr.contains("run-1 finished: 1500 env steps"),
        "{stderr}"
    );
    let (list, _) = ok(&["list"]);
    assert!(
        list.lines()
            .nth(1)
            .is_some_and(|l| l.contains("run-1") && l.contains("finished")),
        "{list}"
    );
    let shown: Value = serde_json::from_str(&ok(&["show", "run-1"]).0).unwrap();
    assert_eq!(
        shown["effective_config"]["sac"]["actor"]["width"], 16,
        "{shown}"
    );
    // The service's refusals come back as errors with their code.
    // `mtlhrl eval --remote --controller run:ID`: the service evaluates the run's policy, with
    // the report the checkpoint gives in process.
    let evaluate = |controller: &str, remote: &[&str]| {
        let mut args = vec![
            "eval", "--plant", "pendulum", "--seeds", "2", "--format", "json",
        ];
        args.extend(["--controller", controller]);
        args.extend_from_slice(remote);
        let report: Value = serde_json::from_str(&common::ok(&args)).unwrap();
        report["per_seed"].clone()
    };
    let checkpoint = format!("checkpoint:{}", data.join("runs/run-1/train").display());
    assert_eq!(
        evaluate(
            "run:run-1",
            &["--remote", server.url.as_str(), "--token", "t0ken"]
        ),
        evaluate(&checkpoint, &[])
    );
    let local = common::failure(&["eval", "--plant", "pendulum", "--controller", "run:run-1"]);
    assert!(local.contains("--remote"), "{local}");
    let stop = refused(&["stop", "run-1"], "t0ken");
    assert!(
        stop.contains("conflict") && stop.contains("finished"),
        "{stop}"
    );
    let list = refused(&["list"], "wrong");
    assert!(list.contains("unauthorized"), "{list}");
    ok(&["delete", "run-1"]);
    assert!(!data.join("runs/run-1").exists());
    drop(server);
    std::fs::remove_dir_all(&data).unwrap();
}

#[test]
fn sigterm_stops_a_followed_run_and_the_next_server_resumes_it() {
    let data = common::scratch("runs-sigterm");
    let serve = ["--data-dir", data.to_str().unwrap(), "--max-runs", "1"];
    let mut server = common::Server::start(&serve);
    let api = Api::new(&server);
    assert_eq!(api.post("/v1/runs", short_run(10_000_000)).0, 201);
    api.wait_for("run-1", Duration::from_secs(300), |run| {
        run["progress"]["env_steps"].as_u64().unwrap_or(0) >= 600
    });
    // A client follows the run; the graceful stop must not wait for its stream to end.
    let url = api.url.clone();
    let follower = std::thread::spawn(move || {
        reqwest::blocking::get(format!("{url}/v1/runs/run-1/events"))
            .and_then(|r| r.text())
            .is_ok()
    });
    std::thread::sleep(Duration::from_millis(300));
    let before = api.get("/v1/runs/run-1").1["progress"]["env_steps"]
        .as_u64()
        .unwrap();
    let term = std::process::Command::new("kill")
        .args(["-TERM", &server.pid().to_string()])
        .status()
        .unwrap();
    assert!(term.success());
    let start = Instant::now();
    assert!(server.wait().success());
    assert!(
        start.elapsed() < Duration::from_secs(10),
        "{:?}",
        start.elapsed()
    );
    assert!(follower.join().unwrap(), "the stream ended cleanly");
    // The run stayed `running` on disk: the next server trains it on.
    let server = common::Server::start(&serve);
    let api = Api::new(&server);
    // ... from its checkpoint (`train --resume`, not a fresh start), past where it stood.
    api.wait_for("run-1", Duration::from_secs(60), |run| {
        run["status"] == "running" && run["progress"]["env_steps"].as_u64() > Some(before)
    });
    let log = std::fs::read_to_string(data.join("runs/run-1/log.txt")).unwrap();
    assert!(log.contains("train --resume train"), "{log}");
    assert_eq!(api.post("/v1/runs/run-1/stop", json!({})).0, 200);
    drop(server);
    std::fs::remove_dir_all(&data).unwrap();
}
