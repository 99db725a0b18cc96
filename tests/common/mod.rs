//! What the black-box tests share: running the `mtlhrl` binary, and a `mtlhrl serve` process
//! on an ephemeral loopback port that is ready when `start` returns.
#![allow(dead_code)] // each test binary uses its own part

pub mod api;

use std::io::{BufRead, BufReader};
use std::path::PathBuf;
use std::process::{Child, Command, Output, Stdio};
use std::sync::mpsc;
use std::time::Duration;

/// Runs `mtlhrl ARGS` to completion.
pub fn mtlhrl(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mtlhrl"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// Runs `mtlhrl ARGS`, asserts success, returns stdout.
pub fn ok(args: &[&str]) -> String {
    let out = mtlhrl(args);
    assert!(
        out.status.success(),
        "mtlhrl {args:?} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into()
}

/// Runs `mtlhrl ARGS`, asserts failure, returns stderr.
pub fn failure(args: &[&str]) -> String {
    let out = mtlhrl(args);
    assert!(!out.status.success(), "{args:?} should fail");
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// A fresh scratch directory for test `name` (removed first if a previous run left it).
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mtlhrl-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// How long a server may take to say where it listens (a cold debug binary on a loaded 2-core
/// machine starts in well under a second; the margin is for CI).
const READY_WITHIN: Duration = Duration::from_secs(60);

/// Servers started by this test binary (names their data dirs apart).
static SERVERS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// A running `mtlhrl serve`, killed on drop.
pub struct Server {
    child: Child,
    /// `http://ADDR` where it listens.
    pub url: String,
    /// Every stderr line after the readiness line, as the server prints them.
    pub log: mpsc::Receiver<String>,
}

impl Server {
    /// Starts `mtlhrl serve --bind 127.0.0.1:0 EXTRA` and waits until it says where it listens,
    /// whatever it prints before (e.g. tracing lines with `RUST_LOG=info`); stderr keeps being
    /// drained so the server never blocks on a full pipe.
    pub fn start(extra: &[&str]) -> Self {
        Self::start_with_env(extra, &[])
    }

    /// `start` with these environment variables set for the server.
    pub fn start_with_env(extra: &[&str], vars: &[(&str, &str)]) -> Self {
        // Its own data dir unless the test names one: a server resumes the unfinished runs it
        // finds, and the user's data dir may hold some.
        let own_data = (!extra.contains(&"--data-dir")).then(|| {
            let dir = std::env::temp_dir().join(format!(
                "mtlhrl-serve-data-{}-{}",
                std::process::id(),
                SERVERS.fetch_add(1, std::sync::atomic::Ordering::SeqCst)
            ));
            let _ = std::fs::remove_dir_all(&dir);
            dir
        });
        let mut child = Command::new(env!("CARGO_BIN_EXE_mtlhrl"))
            .args(["serve", "--bind", "127.0.0.1:0"])
            .args(extra)
            .args(
                own_data
                    .iter()
                    .flat_map(|d| [std::ffi::OsStr::new("--data-dir"), d.as_os_str()]),
            )
            .envs(vars.iter().copied())
            .stderr(Stdio::piped())
            .spawn()
            .expect("the binary runs");
        let stderr = BufReader::new(child.stderr.take().expect("piped"));
        let (ready, addr) = mpsc::channel();
        let (log_tx, log) = mpsc::channel();
        std::thread::spawn(move || {
            let mut ready = Some(ready);
            let mut before = Vec::new();
            for line in stderr.lines().map_while(Result::ok) {
                match (&ready, line.split_once("listening on http://")) {
                    (Some(_), Some((_, addr))) => {
                        let _ = ready
                            .take()
                            .expect("once")
                            .send(Ok(addr.trim().to_string()));
                    }
                    (Some(_), None) => before.push(line),
                    (None, _) => {
                        let _ = log_tx.send(line);
                    }
                }
            }
            if let Some(ready) = ready {
                let _ = ready.send(Err(before.join("\n")));
            }
        });
        match addr.recv_timeout(READY_WITHIN) {
            Ok(Ok(addr)) => Self {
                child,
                url: format!("http://{addr}"),
                log,
            },
            Ok(Err(printed)) => {
                let _ = child.kill();
                panic!("the server exited before listening; it printed:\n{printed}")
            }
            Err(_) => {
                let _ = child.kill();
                panic!("the server did not say where it listens within {READY_WITHIN:?}")
            }
        }
    }

    /// The server's process id.
    pub fn pid(&self) -> u32 {
        self.child.id()
    }

    /// Waits for the process to exit (after a signal the test sent).
    pub fn wait(&mut self) -> std::process::ExitStatus {
        self.child.wait().expect("the server process")
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}
