//! `mtlhrl bench service`: HTTP round-trip latency of single-env steps (p50/p99, loopback,
//! keep-alive) and env-steps/s through a vector env, for `mtlhrl serve` and, next to it, for
//! the gym-http-api pattern (Flask + Gymnasium, `benches/flask_gym_server.py`) on the same
//! machine. The client is a minimal HTTP/1.1 writer/reader over one kept-alive TCP connection,
//! so the figures are the servers', not a client library's.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::process::{Child, Command, Stdio};
use std::time::Instant;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

fn io_error(e: std::io::Error) -> Error {
    crate::error::io_on("benchmark connection", e)
}

/// One HTTP/1.1 connection, kept alive unless the server closes it (werkzeug's development
/// server, behind the Flask comparison, answers `Connection: close`; then it reconnects).
pub struct RawHttp {
    addr: SocketAddr,
    writer: TcpStream,
    reader: BufReader<TcpStream>,
}

impl RawHttp {
    /// Connects to `addr`.
    pub fn connect(addr: SocketAddr) -> Result<Self> {
        let writer = TcpStream::connect(addr).map_err(io_error)?;
        writer.set_nodelay(true).map_err(io_error)?;
        let reader = BufReader::new(writer.try_clone().map_err(io_error)?);
        Ok(Self {
            addr,
            writer,
            reader,
        })
    }

    /// Sends one request and reads the whole reply: (status, body).
    pub fn request(&mut self, method: &str, path: &str, body: &str) -> Result<(u16, Vec<u8>)> {
        // One write per request, as an HTTP client library does: with TCP_NODELAY, a separate
        // write for the body is a second segment and a second wake-up of the server.
        let request = format!(
            "{method} {path} HTTP/1.1\r\nHost: localhost\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n{body}",
            body.len()
        );
        self.writer
            .write_all(request.as_bytes())
            .map_err(io_error)?;
        let mut line = String::new();
        self.reader.read_line(&mut line).map_err(io_error)?;
        let status = line
            .split_whitespace()
            .nth(1)
            .and_then(|s| s.parse().ok())
            .ok_or_else(|| Error::Io(format!("bad status line {line:?}")))?;
        let (mut length, mut close) = (0usize, false);
        loop {
            line.clear();
            self.reader.read_line(&mut line).map_err(io_error)?;
            if line == "\r\n" || line.is_empty() {
                break;
            }
            let lower = line.to_ascii_lowercase();
            if let Some(v) = lower.strip_prefix("content-length:") {
                length = v.trim().parse().unwrap_or(0);
            }
            close |= lower.starts_with("connection:") && lower.contains("close");
        }
        let mut reply = vec![0; length];
        self.reader.read_exact(&mut reply).map_err(io_error)?;
        if close {
            *self = Self::connect(self.addr)?;
        }
        Ok((status, reply))
    }

    fn json(&mut self, method: &str, path: &str, body: &str) -> Result<serde_json::Value> {
        let (status, reply) = self.request(method, path, body)?;
        if status >= 400 {
            return Err(Error::Io(format!(
                "{path}: HTTP {status}: {}",
                String::from_utf8_lossy(&reply)
            )));
        }
        serde_json::from_slice(&reply).map_err(|e| Error::Io(format!("{path}: {e}")))
    }
}

/// Latency of single-env step round trips.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Latency {
    /// Requests timed.
    pub requests: usize,
    /// Median, microseconds.
    pub p50_us: f64,
    /// 99th percentile, microseconds.
    pub p99_us: f64,
}

/// The figures of one server.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ServiceFigures {
    /// Single-env step round trips.
    pub single: Latency,
    /// The bare TCP echo round trip with messages of the same sizes (see [`loopback_floor`]),
    /// measured right after `single`.
    pub loopback_floor: Option<Latency>,
    /// Sub-envs of the vector figure.
    pub num_envs: usize,
    /// Env steps per second through `num_envs` envs (one request per vector step where the
    /// server batches, one per env step where it does not).
    pub env_steps_per_second: f64,
}

fn latency(mut samples: Vec<f64>) -> Latency {
    samples.sort_by(f64::total_cmp);
    let pick = |q: f64| samples[((samples.len() as f64 - 1.0) * q).round() as usize];
    Latency {
        requests: samples.len(),
        p50_us: pick(0.5),
        p99_us: pick(0.99),
    }
}

const HOLD: &str = "[-1.0, -76.0, 1.0, 6.0, 1.2, 0.1, 0.1, 0.0]";

/// Starts `mtlhrl serve` (this build's router, with `config`'s runs when it names a data dir)
/// on an ephemeral loopback port in a background thread with its own runtime, and returns its
/// address.
pub fn start_server(config: crate::api::ServeConfig) -> Result<SocketAddr> {
    let (sender, receiver) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let runtime = match tokio::runtime::Runtime::new() {
            Ok(r) => r,
            Err(e) => return sender.send(Err(e.to_string())).unwrap_or(()),
        };
        runtime.block_on(async move {
            let state = match crate::api::AppState::new(&config).with_runs(&config) {
                Ok(s) => s,
                Err(e) => return sender.send(Err(e.to_string())).unwrap_or(()),
            };
            let listener = match tokio::net::TcpListener::bind("127.0.0.1:0").await {
                Ok(l) => l,
                Err(e) => return sender.send(Err(e.to_string())).unwrap_or(()),
            };
            let _ = sender.send(listener.local_addr().map_err(|e| e.to_string()));
            let app = crate::api::app(state, config.max_body_bytes);
            let _ = axum::serve(listener, app).await;
        });
    });
    receiver
        .recv()
        .map_err(|e| Error::Io(e.to_string()))?
        .map_err(Error::Io)
}

/// Times `n` POSTs of `body` to `path` (after a tenth as many untimed ones), in microseconds,
/// and the size of the last reply; any status but 200 is an error.
fn round_trips(http: &mut RawHttp, path: &str, body: &str, n: usize) -> Result<(Vec<f64>, usize)> {
    let mut samples = Vec::with_capacity(n);
    let mut reply_bytes = 0;
    for k in 0..n + n / 10 {
        let start = Instant::now();
        let (status, reply) = http.request("POST", path, body)?;
        if k >= n / 10 {
            samples.push(start.elapsed().as_secs_f64() * 1e6);
        }
        if status != 200 {
            return Err(Error::Io(format!(
                "{path}: HTTP {status}: {}",
                String::from_utf8_lossy(&reply)
            )));
        }
        reply_bytes = reply.len();
    }
    Ok((samples, reply_bytes))
}

/// Benchmarks `mtlhrl serve` at `addr` on hyperchaos8d.
pub fn bench_mtlhrl(
    addr: SocketAddr,
    steps: usize,
    num_envs: usize,
    vector_steps: usize,
) -> Result<ServiceFigures> {
    let mut http = RawHttp::connect(addr)?;
    let created = http.json(
        "POST",
        "/v1/envs",
        r#"{"plant": "hyperchaos8d", "seed": 0, "config": {"horizon": 1000.0}}"#,
    )?;
    let id = created["env_id"].as_str().unwrap_or_default().to_string();
    let path = format!("/v1/envs/{id}/step");
    let body = format!("{{\"action\": {HOLD}}}");
    let (samples, reply_bytes) = round_trips(&mut http, &path, &body, steps)?;
    // Headers: the request's ~110 bytes of head, the reply's ~100.
    let floor = loopback_floor(steps, body.len() + 110, reply_bytes + 100)?;
    let create = format!(
        r#"{{"plant": "hyperchaos8d", "seed": 0, "num_envs": {num_envs}, "config": {{"horizon": 1000.0}}}}"#
    );
    let vector = http.json("POST", "/v1/envs", &create)?;
    let vid = vector["env_id"].as_str().unwrap_or_default().to_string();
    let vpath = format!("/v1/envs/{vid}/step");
    let rows = vec![HOLD; num_envs].join(", ");
    let vbody = format!("{{\"action\": [{rows}]}}");
    http.request("POST", &vpath, &vbody)?;
    let start = Instant::now();
    for _ in 0..vector_steps {
        http.request("POST", &vpath, &vbody)?;
    }
    let rate = (vector_steps * num_envs) as f64 / start.elapsed().as_secs_f64();
    Ok(ServiceFigures {
        single: latency(samples),
        loopback_floor: Some(floor),
        num_envs,
        env_steps_per_second: rate,
    })
}

/// The machine's floor under any HTTP figure: the round trip of a bare TCP echo between two
/// threads of this process over loopback, with a request and a reply of `request_bytes` and
/// `reply_bytes` (those of a single-env step). No server can answer faster than this.
pub fn loopback_floor(steps: usize, request_bytes: usize, reply_bytes: usize) -> Result<Latency> {
    let listener = std::net::TcpListener::bind("127.0.0.1:0").map_err(io_error)?;
    let addr = listener.local_addr().map_err(io_error)?;
    let echo = std::thread::spawn(move || -> std::io::Result<()> {
        let (mut stream, _) = listener.accept()?;
        stream.set_nodelay(true)?;
        let (mut request, reply) = (vec![0; request_bytes], vec![b' '; reply_bytes]);
        while stream.read_exact(&mut request).is_ok() {
            stream.write_all(&reply)?;
        }
        Ok(())
    });
    let mut stream = TcpStream::connect(addr).map_err(io_error)?;
    stream.set_nodelay(true).map_err(io_error)?;
    let (request, mut reply) = (vec![b' '; request_bytes], vec![0; reply_bytes]);
    let mut samples = Vec::with_capacity(steps);
    for k in 0..steps + steps / 10 {
        let start = Instant::now();
        stream.write_all(&request).map_err(io_error)?;
        stream.read_exact(&mut reply).map_err(io_error)?;
        if k >= steps / 10 {
            samples.push(start.elapsed().as_secs_f64() * 1e6);
        }
    }
    drop(stream);
    echo.join()
        .map_err(|_| Error::Io("the echo thread panicked".into()))?
        .map_err(io_error)?;
    Ok(latency(samples))
}

/// The policy route's figures for one policy, or the Flask + PyTorch server's for the same MLP.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PolicyFigures {
    /// What was served: the algorithm and its actor's shape.
    pub policy: String,
    /// Round trips of one observation, acted on from a fresh state.
    pub single: Latency,
    /// Rows of each batch request.
    pub batch_size: usize,
    /// Round trips of one batch request.
    pub batch: Latency,
    /// Actions per second through batch requests, one after another.
    pub actions_per_second: f64,
}

/// Times `requests` single and `batches` batch round trips of `path` (after a tenth as many
/// untimed ones), with observations of `obs_dim` components.
fn time_policy(
    http: &mut RawHttp,
    path: &str,
    policy: String,
    obs_dim: usize,
    requests: usize,
    batch_size: usize,
    batches: usize,
) -> Result<PolicyFigures> {
    // A state off the target, as a policy sees at the start of an episode.
    let row = format!("[{}]", vec!["0.5"; obs_dim].join(", "));
    let single = format!("{{\"observation\": {row}}}");
    let batch = format!(
        "{{\"observations\": [{}]}}",
        vec![row.as_str(); batch_size].join(", ")
    );
    let single = latency(round_trips(http, path, &single, requests)?.0);
    let batch_samples = round_trips(http, path, &batch, batches)?.0;
    let seconds: f64 = batch_samples.iter().sum::<f64>() * 1e-6;
    Ok(PolicyFigures {
        policy,
        single,
        batch_size,
        actions_per_second: (batch_samples.len() * batch_size) as f64 / seconds,
        batch: latency(batch_samples),
    })
}

/// The actor shape of a run's effective config: (width, depth, activation).
fn actor_shape(run: &serde_json::Value, algo: &str) -> Result<(u64, u64, String)> {
    let actor = &run["effective_config"][algo]["actor"];
    match (actor["width"].as_u64(), actor["depth"].as_u64()) {
        (Some(width), Some(depth)) => Ok((
            width,
            depth,
            actor["activation"].as_str().unwrap_or("relu").to_string(),
        )),
        _ => Err(Error::Io(format!(
            "the run's effective config has no [{algo}.actor] width and depth"
        ))),
    }
}

/// Trains a `total_steps` run of `algo` on hyperchaos8d through the runs API of the server at
/// `addr` and waits (at most two minutes) until it has finished; returns its record.
fn train_run(http: &mut RawHttp, algo: &str, total_steps: u64) -> Result<serde_json::Value> {
    let submitted = http.json(
        "POST",
        "/v1/runs",
        &format!(
            r#"{{"algo": "{algo}", "plant": "hyperchaos8d", "seed": 0, "total_steps": {total_steps}}}"#
        ),
    )?;
    let id = submitted["run_id"].as_str().unwrap_or_default().to_string();
    let deadline = Instant::now() + std::time::Duration::from_secs(120);
    loop {
        let run = http.json("GET", &format!("/v1/runs/{id}"), "")?;
        match run["status"].as_str() {
            Some("finished") => return Ok(run),
            Some("queued" | "running") if Instant::now() < deadline => {
                std::thread::sleep(std::time::Duration::from_millis(100))
            }
            status => {
                return Err(Error::Io(format!(
                    "the benchmark's {algo} run {id} ended {status:?}: {}",
                    run["error"]
                )));
            }
        }
    }
}

/// The sizes of the policy benchmark.
#[derive(Clone, Copy, Debug)]
pub struct PolicyRun {
    /// Env steps of each benchmark run's training (its policy need not be good to be timed).
    pub train_steps: u64,
    /// Single-observation requests timed.
    pub requests: usize,
    /// Rows of each batch request.
    pub batch_size: usize,
    /// Batch requests timed.
    pub batches: usize,
}

/// A data dir of the benchmark's own, removed when dropped.
struct ScratchDir(std::path::PathBuf);

impl Drop for ScratchDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The algorithms whose policies the benchmark serves: SAC's actor is the plain MLP that
/// `benches/flask_torch_policy.py` writes; MTLHRL's is the hierarchy on its LQR warm start.
const POLICY_ALGOS: [&str; 2] = ["sac", "mtlhrl"];

/// Serves policies trained for the benchmark through `mtlhrl serve`'s policy route (a server with
/// its own scratch data dir, training with this binary), and with `python` the same MLP as SAC's
/// actor through Flask + PyTorch.
pub fn bench_policies(
    run: PolicyRun,
    python: Option<&str>,
    compare_requests: usize,
) -> Result<(Vec<PolicyFigures>, Option<PolicyFigures>)> {
    let scratch = ScratchDir(
        std::env::temp_dir().join(format!("mtlhrl-bench-service-{}", std::process::id())),
    );
    let addr = start_server(crate::api::ServeConfig {
        data_dir: Some(scratch.0.clone()),
        ..Default::default()
    })?;
    let mut http = RawHttp::connect(addr)?;
    let mut ours = Vec::new();
    let mut sac_actor = None;
    for algo in POLICY_ALGOS {
        let record = train_run(&mut http, algo, run.train_steps)?;
        let (width, depth, activation) = actor_shape(&record, algo)?;
        if algo == "sac" {
            sac_actor = Some((width, depth, activation.clone()));
        }
        let id = record["run_id"].as_str().unwrap_or_default();
        ours.push(time_policy(
            &mut http,
            &format!("/v1/policies/{id}/act"),
            format!("{algo}, actor {depth}x{width} {activation}"),
            8,
            run.requests,
            run.batch_size,
            run.batches,
        )?);
    }
    let theirs = match (python, sac_actor) {
        (Some(python), Some((width, depth, activation))) => {
            let server = start_python_server(
                python,
                "flask_torch_policy.py",
                &[
                    "--width".into(),
                    width.to_string(),
                    "--depth".into(),
                    depth.to_string(),
                ],
            )?;
            let mut http = RawHttp::connect(server.addr)?;
            let batches = (compare_requests / 10).max(2);
            Some(time_policy(
                &mut http,
                "/act",
                format!("PyTorch MLP {depth}x{width} {activation}, Flask"),
                8,
                compare_requests,
                run.batch_size,
                batches,
            )?)
        }
        _ => None,
    };
    Ok((ours, theirs))
}

/// A Python benchmark server in a child process.
pub struct FlaskServer {
    child: Child,
    /// Its address.
    pub addr: SocketAddr,
}

impl Drop for FlaskServer {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Starts `benches/SCRIPT` with `python` and `args` on a free loopback port.
pub fn start_python_server(python: &str, script: &str, args: &[String]) -> Result<FlaskServer> {
    let script = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("benches")
        .join(script);
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .map_err(io_error)?
        .port();
    let mut child = Command::new(python)
        .arg(&script)
        .args(["--port", &port.to_string()])
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .map_err(|e| crate::error::io_on(format!("cannot run {python} {}", script.display()), e))?;
    let mut line = String::new();
    BufReader::new(child.stdout.take().expect("piped"))
        .read_line(&mut line)
        .map_err(io_error)?;
    let addr = SocketAddr::from(([127, 0, 0, 1], port));
    // The banner comes just before app.run binds: wait until it accepts.
    for _ in 0..200 {
        if TcpStream::connect(addr).is_ok() {
            return Ok(FlaskServer { child, addr });
        }
        std::thread::sleep(std::time::Duration::from_millis(25));
    }
    Err(Error::Io(format!(
        "{} did not start ({line:?})",
        script.display()
    )))
}

/// Benchmarks a gym-http-api server at `addr`: one env per request, no batching.
pub fn bench_gym_http_api(
    addr: SocketAddr,
    steps: usize,
    num_envs: usize,
    vector_steps: usize,
) -> Result<ServiceFigures> {
    let mut http = RawHttp::connect(addr)?;
    let create = |http: &mut RawHttp| -> Result<String> {
        let id = http.json("POST", "/v1/envs/", r#"{"env_id": "hyperchaos8d"}"#)?["instance_id"]
            .as_str()
            .unwrap_or_default()
            .to_string();
        http.json("POST", &format!("/v1/envs/{id}/reset/"), "{}")?;
        Ok(id)
    };
    let id = create(&mut http)?;
    let body = format!("{{\"action\": {HOLD}, \"render\": false}}");
    let path = format!("/v1/envs/{id}/step/");
    let mut samples = Vec::with_capacity(steps);
    for k in 0..steps + steps / 10 {
        let start = Instant::now();
        let (status, reply) = http.request("POST", &path, &body)?;
        if k >= steps / 10 {
            samples.push(start.elapsed().as_secs_f64() * 1e6);
        }
        if status != 200 {
            return Err(Error::Io(format!("step: HTTP {status}")));
        }
        if reply.windows(12).any(|w| w == b"\"done\":true,") {
            http.json("POST", &format!("/v1/envs/{id}/reset/"), "{}")?;
        }
    }
    let ids = (0..num_envs)
        .map(|_| create(&mut http))
        .collect::<Result<Vec<_>>>()?;
    let start = Instant::now();
    for _ in 0..vector_steps {
        for id in &ids {
            http.request("POST", &format!("/v1/envs/{id}/step/"), &body)?;
        }
    }
    let rate = (vector_steps * num_envs) as f64 / start.elapsed().as_secs_f64();
    Ok(ServiceFigures {
        single: latency(samples),
        loopback_floor: None,
        num_envs,
        env_steps_per_second: rate,
    })
}

/// What `mtlhrl bench service` measures: this build's server and, with `--compare`, the Flask
/// gym-http-api server on the same machine.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ServiceReport {
    /// This build's figures.
    pub mtlhrl: ServiceFigures,
    /// The Flask server's figures, with `--compare`.
    pub flask_gym_http_api: Option<ServiceFigures>,
    /// This build's policy route, one entry per policy served.
    pub policies: Vec<PolicyFigures>,
    /// The Flask + PyTorch server of SAC's actor MLP, with `--compare`.
    pub flask_torch_policy: Option<PolicyFigures>,
}

/// The sizes of `mtlhrl bench service`.
#[derive(Clone, Copy, Debug)]
pub struct ServiceRun {
    /// Single-env steps timed.
    pub steps: usize,
    /// Sub-envs of the vector figure.
    pub num_envs: usize,
    /// Vector steps timed.
    pub vector_steps: usize,
    /// Single-env steps (and env steps of the vector figure) of the slower Flask run; also the
    /// single requests of the Flask policy server (and ten times its batch requests).
    pub compare_steps: usize,
    /// The policy route's benchmark.
    pub policy: PolicyRun,
}

/// Measures this build's server, and the Flask ones with `python` (`benches/flask_gym_server.py`,
/// `benches/flask_torch_policy.py`).
pub fn report(run: ServiceRun, python: Option<&str>) -> Result<ServiceReport> {
    let addr = start_server(crate::api::ServeConfig::default())?;
    let mtlhrl = bench_mtlhrl(addr, run.steps, run.num_envs, run.vector_steps)?;
    let flask = match python {
        Some(python) => {
            let server = start_python_server(python, "flask_gym_server.py", &[])?;
            let vector_steps = (run.compare_steps / run.num_envs).max(2);
            Some(bench_gym_http_api(
                server.addr,
                run.compare_steps,
                run.num_envs,
                vector_steps,
            )?)
        }
        None => None,
    };
    let (policies, flask_torch_policy) = bench_policies(run.policy, python, run.compare_steps)?;
    Ok(ServiceReport {
        mtlhrl,
        flask_gym_http_api: flask,
        policies,
        flask_torch_policy,
    })
}

impl ServiceReport {
    /// The report as lines of text.
    pub fn text(&self) -> String {
        let show = |name: &str, f: &ServiceFigures| {
            format!(
                "{name}: single-env step round trip p50 {:.1} us, p99 {:.1} us ({} requests); {} envs: {:.0} env-steps/s\n",
                f.single.p50_us,
                f.single.p99_us,
                f.single.requests,
                f.num_envs,
                f.env_steps_per_second
            )
        };
        let ours = &self.mtlhrl;
        let mut out = show("mtlhrl serve", ours);
        if let Some(floor) = &ours.loopback_floor {
            out += &format!(
                "loopback floor (bare TCP echo, same message sizes): p50 {:.1} us, p99 {:.1} us -> mtlhrl p50 is {:.2}x the floor\n",
                floor.p50_us,
                floor.p99_us,
                ours.single.p50_us / floor.p50_us
            );
        }
        if let Some(flask) = &self.flask_gym_http_api {
            out += &show("flask gym-http-api", flask);
            out += &format!(
                "ratios: p50 {:.1}x lower, p99 {:.1}x lower, env-steps/s {:.0}x higher\n",
                flask.single.p50_us / ours.single.p50_us,
                flask.single.p99_us / ours.single.p99_us,
                ours.env_steps_per_second / flask.env_steps_per_second
            );
        }
        let show_policy = |name: &str, f: &PolicyFigures| {
            format!(
                "{name} ({}): one observation p50 {:.1} us, p99 {:.1} us ({} requests); batch {}: p50 {:.1} us, p99 {:.1} us, {:.0} actions/s\n",
                f.policy,
                f.single.p50_us,
                f.single.p99_us,
                f.single.requests,
                f.batch_size,
                f.batch.p50_us,
                f.batch.p99_us,
                f.actions_per_second
            )
        };
        for policy in &self.policies {
            out += &show_policy("mtlhrl policy route", policy);
        }
        if let (Some(torch), Some(sac)) = (&self.flask_torch_policy, self.policies.first()) {
            out += &show_policy("flask + pytorch", torch);
            out += &format!(
                "policy ratios (sac): p50 {:.1}x lower, p99 {:.1}x lower, batch p50 {:.1}x lower, actions/s {:.1}x higher\n",
                torch.single.p50_us / sac.single.p50_us,
                torch.single.p99_us / sac.single.p99_us,
                torch.batch.p50_us / sac.batch.p50_us,
                sac.actions_per_second / torch.actions_per_second
            );
        }
        out
    }
}
