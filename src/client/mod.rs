//! `RemotePlant`: the HTTP API behind the [`Plant`] and [`Dynamics`] traits, so evaluation (and
//! training) code runs unchanged against a service on another machine. Blocking HTTP/1.1 with
//! keep-alive (reqwest); floats cross the wire exactly, so a remote episode is the in-process one
//! bit for bit.

use std::sync::Arc;

use nalgebra::{DMatrix, DVector};
use serde::Deserialize;
use serde::de::DeserializeOwned;
use serde_json::{Value, json};

use crate::error::{Error, Result};
use crate::model::Dynamics;
use crate::plant::{Plant, PlantSpec, Reset, ResetOptions, Step, StepInfo};

/// A connection to the service.
#[derive(Clone)]
struct Connection {
    http: reqwest::blocking::Client,
    base: String,
    token: Option<String>,
}

#[derive(Deserialize)]
struct ErrorBody {
    error: ErrorDetail,
}

#[derive(Deserialize)]
struct ErrorDetail {
    code: String,
    message: String,
}

fn unreachable(e: reqwest::Error) -> Error {
    Error::Remote {
        status: 0,
        code: "unreachable".into(),
        message: e.to_string(),
    }
}

impl Connection {
    fn send<T: DeserializeOwned>(
        &self,
        method: reqwest::Method,
        path: &str,
        body: Option<&Value>,
    ) -> Result<T> {
        let mut request = self.http.request(method, format!("{}{path}", self.base));
        if let Some(token) = &self.token {
            request = request.bearer_auth(token);
        }
        if let Some(body) = body {
            request = request.json(body);
        }
        let response = request.send().map_err(unreachable)?;
        let status = response.status();
        let bytes = response.bytes().map_err(unreachable)?;
        if !status.is_success() {
            let detail = serde_json::from_slice::<ErrorBody>(&bytes)
                .map(|b| b.error)
                .unwrap_or_else(|_| ErrorDetail {
                    code: "unexpected".into(),
                    message: String::from_utf8_lossy(&bytes).into_owned(),
                });
            return Err(Error::Remote {
                status: status.as_u16(),
                code: detail.code,
                message: detail.message,
            });
        }
        let bytes: &[u8] = if bytes.is_empty() { b"null" } else { &bytes };
        serde_json::from_slice(bytes).map_err(|e| Error::Remote {
            status: status.as_u16(),
            code: "bad_reply".into(),
            message: e.to_string(),
        })
    }
}

/// A plant living in a remote `mtlhrl serve`.
pub struct RemotePlant {
    connection: Connection,
    env_id: String,
    spec: PlantSpec,
    model: Arc<RemoteModel>,
}

#[derive(Deserialize)]
struct ModelDims {
    state_dim: usize,
    action_dim: usize,
    noise_dim: usize,
}

#[derive(Deserialize)]
struct About {
    model: ModelDims,
}

#[derive(Deserialize)]
struct Created {
    env_id: String,
    spec: PlantSpec,
}

/// Plant `id` with its effective `[plant]` table: on the service at `remote` (with `token`) when
/// given, else in process — the same plant behind the same trait either way.
pub fn plant_at(
    remote: Option<&str>,
    token: Option<String>,
    id: &str,
    plant_table: &toml::Table,
) -> Result<Box<dyn crate::plant::Plant>> {
    match remote {
        Some(url) => Ok(Box::new(RemotePlant::connect(url, id, plant_table, token)?)),
        None => crate::plant::build_plant(id, plant_table),
    }
}

impl RemotePlant {
    /// Creates an env of `plant` with these config overrides on the service at `base_url`
    /// (e.g. `http://127.0.0.1:8000`).
    pub fn connect(
        base_url: &str,
        plant: &str,
        config: &toml::Table,
        token: Option<String>,
    ) -> Result<Self> {
        let http = reqwest::blocking::Client::builder()
            .pool_max_idle_per_host(1)
            .build()
            .map_err(unreachable)?;
        let connection = Connection {
            http,
            base: base_url.trim_end_matches('/').to_string(),
            token,
        };
        let config = serde_json::to_value(config).map_err(|e| Error::Config(e.to_string()))?;
        let about: About =
            connection.send(reqwest::Method::GET, &format!("/v1/plants/{plant}"), None)?;
        let created: Created = connection.send(
            reqwest::Method::POST,
            "/v1/envs",
            Some(&json!({"plant": plant, "config": config})),
        )?;
        let model = Arc::new(RemoteModel {
            connection: connection.clone(),
            plant: plant.to_string(),
            config,
            state_dim: about.model.state_dim,
            action_dim: about.model.action_dim,
            noise_dim: about.model.noise_dim,
            local: crate::plant::build_model(plant, &toml::Table::new()).ok(),
        });
        Ok(Self {
            connection,
            env_id: created.env_id,
            spec: created.spec,
            model,
        })
    }

    fn path(&self, what: &str) -> String {
        format!("/v1/envs/{}/{what}", self.env_id)
    }
}

impl Drop for RemotePlant {
    fn drop(&mut self) {
        // Best effort: an env left behind is reaped by the service when idle.
        let _ = self.connection.send::<Value>(
            reqwest::Method::DELETE,
            &format!("/v1/envs/{}", self.env_id),
            None,
        );
    }
}

impl Plant for RemotePlant {
    fn spec(&self) -> &PlantSpec {
        &self.spec
    }

    fn reset(&mut self, seed: Option<u64>, options: &ResetOptions) -> Result<Reset> {
        let body = json!({"seed": seed, "options": {"initial_state": options.initial_state}});
        self.connection
            .send(reqwest::Method::POST, &self.path("reset"), Some(&body))
    }

    fn step(&mut self, action: &[f64]) -> Result<Step> {
        self.connection.send(
            reqwest::Method::POST,
            &self.path("step"),
            Some(&json!({"action": action})),
        )
    }

    fn info(&self) -> Result<StepInfo> {
        self.connection
            .send(reqwest::Method::GET, &self.path("state"), None)
    }

    fn dynamics(&self) -> Arc<dyn Dynamics> {
        self.model.clone()
    }
}

/// A plant's model queried over HTTP (`POST /v1/plants/{plant}/model`), one point per call.
pub struct RemoteModel {
    connection: Connection,
    plant: String,
    config: Value,
    state_dim: usize,
    action_dim: usize,
    noise_dim: usize,
    /// The same plant's model built here, for what needs no query (the observation's layout).
    local: Option<Arc<dyn Dynamics>>,
}

impl RemoteModel {
    fn query(&self, t: f64, e: &[f64], u: &[f64], quantity: &str) -> Result<Value> {
        self.check_point(e, u)?;
        let body = json!({"states": [e], "actions": [u], "t": [t], "quantities": [quantity], "config": self.config});
        let mut reply: Value = self.connection.send(
            reqwest::Method::POST,
            &format!("/v1/plants/{}/model", self.plant),
            Some(&body),
        )?;
        Ok(reply[quantity].take())
    }
}

fn matrix(value: &Value) -> Result<DMatrix<f64>> {
    let rows: Vec<Vec<f64>> = serde_json::from_value(value.clone()).map_err(|e| Error::Remote {
        status: 200,
        code: "bad_reply".into(),
        message: e.to_string(),
    })?;
    let (r, c) = (rows.len(), rows.first().map_or(0, Vec::len));
    Ok(DMatrix::from_row_iterator(r, c, rows.into_iter().flatten()))
}

impl Dynamics for RemoteModel {
    fn state_dim(&self) -> usize {
        self.state_dim
    }
    fn action_dim(&self) -> usize {
        self.action_dim
    }
    fn noise_dim(&self) -> usize {
        self.noise_dim
    }

    fn drift(&self, t: f64, e: &[f64], u: &[f64]) -> Result<DVector<f64>> {
        let value = self.query(t, e, u, "drift")?;
        let v: Vec<f64> = serde_json::from_value(value[0].clone()).map_err(|e| Error::Remote {
            status: 200,
            code: "bad_reply".into(),
            message: e.to_string(),
        })?;
        Ok(DVector::from_vec(v))
    }

    fn diffusion(&self, t: f64, e: &[f64], u: &[f64]) -> Result<DMatrix<f64>> {
        matrix(&self.query(t, e, u, "diffusion")?[0])
    }

    fn jacobians(&self, t: f64, e: &[f64], u: &[f64]) -> Result<(DMatrix<f64>, DMatrix<f64>)> {
        let value = self.query(t, e, u, "jacobians")?;
        Ok((matrix(&value["state"][0])?, matrix(&value["action"][0])?))
    }

    fn input_matrix(&self, t: f64, e: &[f64], u: &[f64]) -> Result<DMatrix<f64>> {
        // Its own query: the server has a closed form where the full Jacobians need differences.
        matrix(&self.query(t, e, u, "input_matrix")?[0])
    }

    fn error_state(&self, t: f64, state: &[f64]) -> Option<Vec<f64>> {
        self.local.as_ref()?.error_state(t, state)
    }

    fn observed_error(&self, observation: &[f64]) -> Option<Vec<f64>> {
        self.local.as_ref()?.observed_error(observation)
    }

    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
}

/// The training runs of a remote `mtlhrl serve` (`/v1/runs`) and its evaluation jobs: the
/// replies as the service sends them (JSON), its refusals as [`Error::Remote`].
pub struct RemoteRuns {
    connection: Connection,
}

impl RemoteRuns {
    /// The runs of the service at `base_url`.
    pub fn new(base_url: &str, token: Option<String>) -> Result<Self> {
        let http = reqwest::blocking::Client::builder()
            .build()
            .map_err(unreachable)?;
        Ok(Self {
            connection: Connection {
                http,
                base: base_url.trim_end_matches('/').to_string(),
                token,
            },
        })
    }

    /// `POST /v1/runs` with this body: the queued run.
    pub fn submit(&self, body: &Value) -> Result<Value> {
        self.connection
            .send(reqwest::Method::POST, "/v1/runs", Some(body))
    }

    /// `GET /v1/runs`, only the runs with `status` when given.
    pub fn list(&self, status: Option<&str>) -> Result<Value> {
        let path = match status {
            Some(s) => format!("/v1/runs?status={s}"),
            None => "/v1/runs".to_string(),
        };
        self.connection.send(reqwest::Method::GET, &path, None)
    }

    /// `GET /v1/runs/{id}`.
    pub fn get(&self, id: &str) -> Result<Value> {
        self.connection
            .send(reqwest::Method::GET, &format!("/v1/runs/{id}"), None)
    }

    /// `GET /v1/runs/{id}/curve`: the in-training evaluations so far.
    pub fn curve(&self, id: &str) -> Result<Value> {
        self.connection
            .send(reqwest::Method::GET, &format!("/v1/runs/{id}/curve"), None)
    }

    /// `POST /v1/runs/{id}/stop`.
    pub fn stop(&self, id: &str) -> Result<Value> {
        self.connection.send(
            reqwest::Method::POST,
            &format!("/v1/runs/{id}/stop"),
            Some(&json!({})),
        )
    }

    /// `POST /v1/runs/{id}/resume`, with a larger budget when given.
    pub fn resume(&self, id: &str, total_steps: Option<u64>) -> Result<Value> {
        let body = match total_steps {
            Some(n) => json!({"total_steps": n}),
            None => json!({}),
        };
        self.connection.send(
            reqwest::Method::POST,
            &format!("/v1/runs/{id}/resume"),
            Some(&body),
        )
    }

    /// Runs an evaluation job (`POST /v1/evaluations` with this body) and waits for it: its
    /// report, what `mtlhrl eval --format json` prints.
    pub fn evaluate(&self, body: &Value) -> Result<Value> {
        let job: Value =
            self.connection
                .send(reqwest::Method::POST, "/v1/evaluations", Some(body))?;
        let id = job["evaluation_id"]
            .as_str()
            .unwrap_or_default()
            .to_string();
        loop {
            let mut job: Value = self.connection.send(
                reqwest::Method::GET,
                &format!("/v1/evaluations/{id}"),
                None,
            )?;
            match job["status"].as_str() {
                Some("finished") => return Ok(job["result"].take()),
                Some("queued" | "running") => {
                    std::thread::sleep(std::time::Duration::from_millis(200))
                }
                _ => {
                    return Err(Error::Remote {
                        status: 200,
                        code: "evaluation_failed".into(),
                        message: format!("{id}: {}", job["error"].as_str().unwrap_or("?")),
                    });
                }
            }
        }
    }

    /// `DELETE /v1/runs/{id}`.
    pub fn delete(&self, id: &str) -> Result<()> {
        self.connection
            .send::<Value>(reqwest::Method::DELETE, &format!("/v1/runs/{id}"), None)
            .map(|_| ())
    }
}
