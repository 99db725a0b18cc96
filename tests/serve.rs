//! `mtlhrl serve` as a process: it binds an ephemeral loopback port, answers HTTP/1.1 with
//! keep-alive, and shuts down cleanly on SIGTERM.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::{Command, Stdio};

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
    let mut child = Command::new(env!("CARGO_BIN_EXE_mtlhrl"))
        .args(["serve", "--bind", "127.0.0.1:0"])
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stderr = BufReader::new(child.stderr.take().unwrap());
    let mut line = String::new();
    stderr.read_line(&mut line).unwrap();
    let addr = line.trim().rsplit("http://").next().unwrap().to_string();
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
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    let exit = child.wait().unwrap();
    assert!(exit.success(), "graceful shutdown exits 0, got {exit:?}");
}
