//! `mtlhrl serve` as a process: it binds an ephemeral loopback port, answers HTTP/1.1 with
//! keep-alive, and shuts down cleanly on SIGTERM.

use crate::common;

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::Command;

fn request(stream: &mut TcpStream, method: &str, path: &str, body: &str) -> (u16, String) {
    write!(
        stream,
        "{method} {path} HTTP/1.1\r\nHost: localhost\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n{body}",
        body.len()
    )
    .unwrap();
    let mut reader = BufReader::new(stream.try_clone().unwrap());
    let mut status_line = String::new();
    reader.read_line(&mut status_line).unwrap();
    let status: u16 = status_line
        .split_whitespace()
        .nth(1)
        .unwrap()
        .parse()
        .unwrap();
    let mut length = 0;
    loop {
        let mut line = String::new();
        reader.read_line(&mut line).unwrap();
        if line == "\r\n" {
            break;
        }
        if let Some(v) = line.to_ascii_lowercase().strip_prefix("content-length:") {
            length = v.trim().parse().unwrap();
        }
    }
    let mut body = vec![0; length];
    reader.read_exact(&mut body).unwrap();
    (status, String::from_utf8(body).unwrap())
}

#[test]
fn serve_binds_answers_and_stops_on_sigterm() {
    // With tracing at info, log lines come before the readiness line: `start` waits past them.
    let mut server = common::Server::start_with_env(&["--max-envs", "8"], &[("RUST_LOG", "info")]);
    let addr = server.url.trim_start_matches("http://").to_string();
    let mut stream = TcpStream::connect(&addr).unwrap();
    let (status, body) = request(&mut stream, "GET", "/v1/health", "");
    assert_eq!(status, 200, "{body}");
    // The same connection (keep-alive) creates and steps an env.
    let (status, body) = request(
        &mut stream,
        "POST",
        "/v1/envs",
        r#"{"plant": "hyperchaos8d", "seed": 3}"#,
    );
    assert_eq!(status, 201, "{body}");
    let reply: serde_json::Value = serde_json::from_str(&body).unwrap();
    let id = reply["env_id"].as_str().unwrap();
    let (status, body) = request(
        &mut stream,
        "POST",
        &format!("/v1/envs/{id}/step"),
        r#"{"action": [0, 0, 0, 0, 0, 0, 0, 0]}"#,
    );
    assert_eq!(status, 200, "{body}");
    let (status, body) = request(&mut stream, "POST", "/v1/envs", "{oops");
    assert_eq!(status, 400);
    assert!(body.starts_with("{\"error\""), "JSON, never HTML: {body}");
    drop(stream);
    Command::new("kill")
        .args(["-TERM", &server.pid().to_string()])
        .status()
        .unwrap();
    let exit = server.wait();
    assert!(exit.success(), "graceful shutdown exits 0, got {exit:?}");
}

#[test]
fn idle_envs_are_reaped_by_the_server_and_used_ones_kept() {
    let server = common::Server::start(&["--idle-timeout", "1"]);
    let addr = server.url.trim_start_matches("http://").to_string();
    let mut stream = TcpStream::connect(&addr).unwrap();
    let create = |stream: &mut TcpStream, body: &str| {
        let (status, body) = request(stream, "POST", "/v1/envs", body);
        assert_eq!(status, 201, "{body}");
        let reply: serde_json::Value = serde_json::from_str(&body).unwrap();
        reply["env_id"].as_str().unwrap().to_string()
    };
    let used = create(&mut stream, r#"{"plant": "pendulum", "seed": 0}"#);
    let unused = create(&mut stream, r#"{"plant": "pendulum", "num_envs": 3}"#);
    let plants = |stream: &mut TcpStream| {
        let (_, body) = request(stream, "GET", "/v1/health", "");
        serde_json::from_str::<serde_json::Value>(&body).unwrap()["plants"].clone()
    };
    assert_eq!(plants(&mut stream), 4, "a vector env counts by its size");
    // The reaper runs once a second and removes envs idle for over 1 s: an env used every
    // 0.5 s for 3 s survives, one left alone is gone by then.
    for _ in 0..6 {
        std::thread::sleep(std::time::Duration::from_millis(500));
        let (status, body) = request(&mut stream, "GET", &format!("/v1/envs/{used}/state"), "");
        assert_eq!(status, 200, "{body}");
    }
    let (status, body) = request(&mut stream, "GET", &format!("/v1/envs/{unused}/state"), "");
    assert_eq!(status, 404, "{body}");
    assert!(body.contains("unknown_env"), "{body}");
    assert_eq!(plants(&mut stream), 1);
}
