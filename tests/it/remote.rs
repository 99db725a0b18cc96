//! The remote client: `mtlhrl eval --remote URL` against a running `mtlhrl serve` prints the
//! same report as the in-process evaluation, bit for bit, for both plants.

use crate::common;

use common::Server;

fn eval(args: &[&str]) -> (bool, String, String) {
    let out = common::mtlhrl(args);
    (
        out.status.success(),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

#[test]
fn remote_evaluation_equals_in_process_bit_for_bit() {
    let server = Server::start(&[]);
    for (plant, seeds) in [("hyperchaos8d", "3"), ("arm5dof", "1")] {
        let local = [
            "eval",
            "--plant",
            plant,
            "--controller",
            "reference",
            "--seeds",
            seeds,
            "--format",
            "json",
        ];
        let (ok, in_process, err) = eval(&local);
        assert!(ok, "{err}");
        let mut remote = local.to_vec();
        remote.extend(["--remote", &server.url]);
        let (ok, over_http, err) = eval(&remote);
        assert!(ok, "{err}");
        assert_eq!(
            in_process, over_http,
            "{plant}: the remote report must be byte-identical"
        );
    }
}

#[test]
fn remote_errors_name_the_service_and_the_cause() {
    let server = Server::start(&["--token", "t0k"]);
    let run = |url: &str, token: Option<&str>| {
        let mut args = vec![
            "eval",
            "--plant",
            "hyperchaos8d",
            "--seeds",
            "1",
            "--remote",
            url,
        ];
        args.extend(token.map(|t| ["--token", t]).into_iter().flatten());
        eval(&args)
    };
    let (ok, _, err) = run(&server.url, None);
    assert!(!ok && err.contains("unauthorized"), "{err}");
    let (ok, out, err) = run(&server.url, Some("t0k"));
    assert!(ok, "stdout {out} stderr {err}");
    let (ok, _, err) = run("http://127.0.0.1:9", None);
    assert!(!ok && err.contains("unreachable"), "{err}");
}

#[test]
fn remote_training_equals_in_process_training_bit_for_bit() {
    let server = Server::start(&[]);
    let dir = std::env::temp_dir().join(format!("mtlhrl-remote-train-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    // DDPG sees the plant only through reset/step; MTLHRL also queries the model (f, B, sigma at
    // every replayed point, over HTTP when remote).
    for (algo, section, extra) in [
        ("ddpg", "ddpg", &[][..]),
        (
            "mtlhrl",
            "mtlhrl",
            &["mtlhrl.high_batch_size=8", "mtlhrl.pretrain.steps=20"][..],
        ),
    ] {
        let train = |out: &std::path::Path, remote: Option<&str>| {
            let settings = [
                "total_steps=400".to_string(),
                "eval_every=400".into(),
                "eval_seeds=1".into(),
                format!("{section}.learning_starts=200"),
                format!("{section}.batch_size=16"),
                format!("{section}.actor.width=16"),
                format!("{section}.critic.width=16"),
            ];
            let mut args = vec![
                "train", "--algo", algo, "--plant", "pendulum", "--seed", "2",
            ];
            for s in settings
                .iter()
                .map(String::as_str)
                .chain(extra.iter().copied())
            {
                args.extend(["--set", s]);
            }
            args.extend(["--out", out.to_str().unwrap()]);
            if let Some(url) = remote {
                args.extend(["--remote", url]);
            }
            let (ok, _, err) = eval(&args);
            assert!(ok, "{algo}: {err}");
            let curve = std::fs::read_to_string(out.join("curve.csv")).unwrap();
            // Every column but wall_seconds (the 9th).
            let curve: Vec<String> = curve
                .lines()
                .map(|l| {
                    let mut cells: Vec<&str> = l.split(',').collect();
                    cells.remove(8);
                    cells.join(",")
                })
                .collect();
            (
                std::fs::read_to_string(out.join("episodes.csv")).unwrap(),
                curve,
            )
        };
        let local = train(&dir.join(format!("{algo}-local")), None);
        let remote = train(&dir.join(format!("{algo}-remote")), Some(&server.url));
        // Episode returns are sums of every reward: equal text means every step agreed.
        assert_eq!(local, remote, "{algo}");
        assert_eq!(local.0.lines().count(), 3, "{}", local.0);
    }
    let _ = std::fs::remove_dir_all(&dir);
}
