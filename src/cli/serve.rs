//! `mtlhrl serve`: the HTTP/JSON service.

use std::path::PathBuf;

use anyhow::{Context, Result};
use mtlhrl::api::limits::{DEFAULT_MAX_STEP_MS, Limits};
use mtlhrl::api::{ServeConfig, serve};

/// Options of `mtlhrl serve`.
#[derive(clap::Args)]
pub struct ServeArgs {
    /// Address to bind (loopback by default).
    #[arg(long, default_value = "127.0.0.1:8000")]
    bind: std::net::SocketAddr,
    /// Require `Authorization: Bearer TOKEN` on every route but /v1/health and /openapi.json.
    #[arg(long, env = "MTLHRL_TOKEN")]
    token: Option<String>,
    /// Most live plants (a vector env of n counts n).
    #[arg(long, default_value_t = 4096)]
    max_envs: usize,
    /// Envs unused for this many seconds are removed.
    #[arg(long, default_value_t = 600)]
    idle_timeout: u64,
    /// Largest request body, bytes.
    #[arg(long, default_value_t = 8 << 20)]
    max_body_bytes: usize,
    /// Nominal physics one request may cost, milliseconds: one step of an env (all its
    /// sub-envs) or one slice of a model query; envs that would cost more are refused.
    #[arg(long, default_value_t = DEFAULT_MAX_STEP_MS)]
    max_step_ms: f64,
    /// Serve the URDF files in DIR: clients then name one by a relative name in
    /// `config.urdf` (no `..`, no absolute paths, symlinks must stay inside DIR). Without it
    /// the service opens no file a client names.
    #[arg(long, value_name = "DIR")]
    urdf_dir: Option<PathBuf>,
    /// Where the training runs submitted to /v1/runs live (default: mtlhrl/ in the user's data
    /// directory, e.g. ~/.local/share/mtlhrl); runs left unfinished by an earlier server resume.
    #[arg(long, value_name = "DIR")]
    data_dir: Option<PathBuf>,
    /// Most runs training at once; the rest wait in a queue (default: the cores less one, at
    /// least one, so a core is left for serving; 0 queues runs without training them).
    #[arg(long)]
    max_runs: Option<usize>,
}

/// Serves until SIGINT or SIGTERM.
pub fn run(args: ServeArgs) -> Result<()> {
    let config = ServeConfig {
        bind: args.bind,
        token: args.token,
        max_plants: args.max_envs,
        idle_timeout: std::time::Duration::from_secs(args.idle_timeout),
        max_body_bytes: args.max_body_bytes,
        limits: Limits::new(args.max_step_ms, args.urdf_dir.as_deref())?,
        data_dir: Some(match args.data_dir {
            Some(dir) => dir,
            None => dirs::data_dir()
                .context("no user data directory here: give --data-dir")?
                .join("mtlhrl"),
        }),
        max_runs: args.max_runs.unwrap_or_else(|| {
            std::thread::available_parallelism().map_or(1, |n| n.get().saturating_sub(1).max(1))
        }),
        runner: None,
    };
    let runtime = tokio::runtime::Runtime::new().context("starting the runtime")?;
    runtime.block_on(serve(config)).context("serving")
}
