//! A bounded load test of a real `mtlhrl serve` on loopback: clients on their own envs and
//! clients sharing one, then every env's clock says exactly how many steps succeeded; health
//! answers while a long step runs; the env limit answers 429 and deletes leak nothing.

mod common;

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

use reqwest::blocking::Client;
use serde_json::{Value, json};

struct Api {
    http: Client,
    url: String,
}

impl Api {
    fn new(server: &common::Server) -> Self {
        Self {
            http: Client::builder()
                .timeout(Duration::from_secs(60))
                .build()
                .unwrap(),
            url: server.url.clone(),
        }
    }

    fn send(&self, method: reqwest::Method, path: &str, body: Option<Value>) -> (u16, Value) {
        let mut request = self.http.request(method, format!("{}{path}", self.url));
        if let Some(body) = body {
            request = request.json(&body);
        }
        let response = request.send().unwrap();
        let status = response.status().as_u16();
        let text = response.text().unwrap();
        (status, serde_json::from_str(&text).unwrap_or(Value::Null))
    }

    fn post(&self, path: &str, body: Value) -> (u16, Value) {
        self.send(reqwest::Method::POST, path, Some(body))
    }

    fn get(&self, path: &str) -> (u16, Value) {
        self.send(reqwest::Method::GET, path, None)
    }

    fn create(&self, body: Value) -> String {
        let (status, reply) = self.post("/v1/envs", body);
        assert_eq!(status, 201, "{reply}");
        reply["env_id"].as_str().unwrap().to_string()
    }
}

/// hyperchaos8d's control period.
const DT: f64 = 0.01;

/// The tests here measure a server under load: one at a time, or each would load the other's.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn alone() -> std::sync::MutexGuard<'static, ()> {
    ONE_AT_A_TIME
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

#[test]
fn no_step_is_lost_or_doubled_under_load() {
    let _alone = alone();
    let server = common::Server::start(&[]);
    let api = Arc::new(Api::new(&server));
    // A long horizon: 300 x 4 steps on the shared env stay inside one episode.
    let config = json!({"horizon": 100.0});
    let own: Vec<String> = (0..8)
        .map(|seed| api.create(json!({"plant": "hyperchaos8d", "seed": seed, "config": config})))
        .collect();
    let shared = api.create(json!({"plant": "hyperchaos8d", "seed": 99, "config": config}));
    let shared_ok = Arc::new(AtomicU64::new(0));
    let mut clients = Vec::new();
    for (k, id) in own.iter().enumerate() {
        let (api, id) = (api.clone(), id.clone());
        clients.push(std::thread::spawn(move || {
            let mut ok = 0;
            for i in 0..300 {
                let action = vec![(k as f64 + i as f64 * 0.01).sin(); 8];
                let (status, reply) =
                    api.post(&format!("/v1/envs/{id}/step"), json!({"action": action}));
                assert_eq!(status, 200, "{reply}");
                ok += 1;
            }
            ok
        }));
    }
    for _ in 0..4 {
        let (api, id, count) = (api.clone(), shared.clone(), shared_ok.clone());
        clients.push(std::thread::spawn(move || {
            for _ in 0..300 {
                let (status, reply) = api.post(
                    &format!("/v1/envs/{id}/step"),
                    json!({"action": vec![0.0; 8]}),
                );
                assert_eq!(status, 200, "{reply}");
                count.fetch_add(1, Ordering::Relaxed);
            }
            0
        }));
    }
    let own_ok: Vec<u64> = clients.into_iter().map(|c| c.join().unwrap()).collect();
    for (id, ok) in own.iter().zip(&own_ok) {
        let (_, state) = api.get(&format!("/v1/envs/{id}/state"));
        assert_eq!(state["step"], *ok, "{state}");
        // The clock is the step count times dt (to its rounding): nothing lost or doubled.
        let time = state["time"].as_f64().unwrap();
        assert!(
            (time - *ok as f64 * DT).abs() < 1e-9,
            "{time} after {ok} steps"
        );
    }
    let (_, state) = api.get(&format!("/v1/envs/{shared}/state"));
    assert_eq!(state["step"], shared_ok.load(Ordering::Relaxed), "{state}");
    assert_eq!(state["step"], 1200);
    eprintln!("3600 steps by 12 clients: every env's step count and clock equal its successes");
    let text = api
        .http
        .get(format!("{}/metrics", api.url))
        .send()
        .unwrap()
        .text()
        .unwrap();
    assert!(
        text.lines().any(|l| l == "mtlhrl_env_steps_total 3600"),
        "{text}"
    );
}

#[test]
fn health_answers_while_a_long_step_runs_and_the_env_limit_leaks_nothing() {
    let _alone = alone();
    // A budget that admits a step of ~0.1-0.3 s (2 million hyperchaos8d substeps): it runs in
    // the blocking pool, so the async workers keep answering.
    let server = common::Server::start(&["--max-step-ms", "1000", "--max-envs", "6"]);
    let api = Arc::new(Api::new(&server));
    let long =
        api.create(json!({"plant": "hyperchaos8d", "seed": 0, "config": {"substeps": 2_000_000}}));
    let stepping = {
        let (api, long) = (api.clone(), long.clone());
        std::thread::spawn(move || {
            let start = Instant::now();
            let mut steps = 0;
            while start.elapsed() < Duration::from_secs(2) {
                let (status, reply) = api.post(
                    &format!("/v1/envs/{long}/step"),
                    json!({"action": vec![0.0; 8]}),
                );
                assert_eq!(status, 200, "{reply}");
                steps += 1;
            }
            (steps, start.elapsed())
        })
    };
    std::thread::sleep(Duration::from_millis(100));
    let mut slowest = Duration::ZERO;
    for _ in 0..20 {
        let start = Instant::now();
        let (status, _) = api.get("/v1/health");
        assert_eq!(status, 200);
        slowest = slowest.max(start.elapsed());
        std::thread::sleep(Duration::from_millis(50));
    }
    let (steps, took) = stepping.join().unwrap();
    let per_step = took / steps;
    eprintln!("health: slowest {slowest:?} of 20 replies during {steps} steps of {per_step:?}");
    assert!(
        per_step > Duration::from_millis(20),
        "the step was long ({per_step:?})"
    );
    // 50 ms: the bound; a health reply over loopback takes well under 1 ms otherwise.
    assert!(
        slowest < Duration::from_millis(50),
        "health took {slowest:?} during {per_step:?} steps"
    );

    // The limit counts plants (a vector env of n counts n): 1 + 3 + 2 = 6, then 429.
    let vector = api.create(json!({"plant": "pendulum", "num_envs": 3}));
    let two = api.create(json!({"plant": "pendulum", "num_envs": 2}));
    let (status, reply) = api.post("/v1/envs", json!({"plant": "pendulum"}));
    assert_eq!(
        (status, &reply["error"]["code"]),
        (429, &json!("too_many_envs")),
        "{reply}"
    );
    assert_eq!(api.get("/v1/health").1["plants"], 6);
    for id in [&long, &vector, &two] {
        let response = api
            .http
            .delete(format!("{}/v1/envs/{id}", api.url))
            .send()
            .unwrap();
        assert_eq!(response.status().as_u16(), 204);
    }
    let (_, health) = api.get("/v1/health");
    assert_eq!(
        (health["envs"].as_u64(), health["plants"].as_u64()),
        (Some(0), Some(0)),
        "{health}"
    );
    // All six slots are free again.
    let again = api.create(json!({"plant": "pendulum", "num_envs": 6}));
    assert_eq!(api.get("/v1/health").1["plants"], 6, "{again}");
}
