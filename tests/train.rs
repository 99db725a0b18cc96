//! `mtlhrl train` end to end on the pendulum: a run interrupted with `--until` and continued with
//! `--resume` ends bit-identical to the same run uninterrupted (both algorithms), the learning
//! curve and checkpoints have their documented shape, `eval --controller checkpoint:DIR`
//! evaluates the trained policy, and bad invocations fail clearly without touching a run.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn mtlhrl(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mtlhrl"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn ok(args: &[&str]) -> String {
    let out = mtlhrl(args);
    assert!(
        out.status.success(),
        "mtlhrl {args:?} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mtlhrl-train-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// A small, quick budget: 1200 env steps (6 pendulum episodes), learning from step 300, narrow
/// networks, small batches.
fn small(algo: &str) -> Vec<String> {
    let mut args: Vec<String> = [
        "train",
        "--algo",
        algo,
        "--plant",
        "pendulum",
        "--seed",
        "7",
        "--set",
        "total_steps=1200",
        "--set",
        "eval_every=600",
        "--set",
        "checkpoint_every=400",
        "--set",
        "eval_seeds=2",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let keys: &[&str] = if algo == "ppo" {
        &[
            "rollout_steps=256",
            "minibatches=4",
            "epochs=2",
            "actor.width=32",
            "critic.width=32",
        ]
    } else {
        &[
            "learning_starts=300",
            "batch_size=32",
            "actor.width=32",
            "critic.width=32",
        ]
    };
    // DDPG runs on prioritized replay, so its priorities go through the checkpoint too.
    let prioritized: &[&str] = if algo == "ddpg" {
        &["prioritized.alpha=0.6"]
    } else {
        &[]
    };
    for key in keys.iter().chain(prioritized) {
        args.push("--set".into());
        args.push(format!("{algo}.{key}"));
    }
    args
}

fn run(args: &[String], extra: &[&str]) {
    let mut all: Vec<&str> = args.iter().map(String::as_str).collect();
    all.extend_from_slice(extra);
    ok(&all);
}

fn read(path: &Path) -> Vec<u8> {
    std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The learning curve without its wall-time column (the one figure that may differ).
fn curve_without_wall_time(dir: &Path) -> Vec<String> {
    String::from_utf8(read(&dir.join("curve.csv")))
        .unwrap()
        .lines()
        .map(|l| l.rsplit_once(',').unwrap().0.to_string())
        .collect()
}

/// Every tensor of a SafeTensors file by name: dtype, shape and raw bytes (the header's key
/// order is not fixed, so the files are compared tensor by tensor).
fn tensors(path: &Path) -> Vec<(String, String, Vec<usize>, Vec<u8>)> {
    let raw = read(path);
    let file = safetensors::SafeTensors::deserialize(&raw).unwrap();
    let mut all: Vec<_> = file
        .tensors()
        .into_iter()
        .map(|(name, view)| {
            (
                name,
                format!("{:?}", view.dtype()),
                view.shape().to_vec(),
                view.data().to_vec(),
            )
        })
        .collect();
    all.sort();
    all
}

fn assert_same_run(a: &Path, b: &Path, networks: &[&str]) {
    let buffers: &[&str] = if a.join("checkpoint/replay.safetensors").exists() {
        &["replay"]
    } else {
        &[]
    };
    for name in networks.iter().chain(buffers) {
        let file = format!("checkpoint/{name}.safetensors");
        let (ta, tb) = (tensors(&a.join(&file)), tensors(&b.join(&file)));
        assert!(!ta.is_empty());
        assert!(ta == tb, "{file} differs");
    }
    assert_eq!(curve_without_wall_time(a), curve_without_wall_time(b));
    assert_eq!(read(&a.join("episodes.csv")), read(&b.join("episodes.csv")));
}

#[test]
fn an_interrupted_and_resumed_run_is_bit_identical_to_an_uninterrupted_one() {
    for (algo, networks) in [
        (
            "sac",
            &["actor", "critic", "critic_target", "temperature"][..],
        ),
        (
            "ddpg",
            &["actor", "actor_target", "critic", "critic_target"][..],
        ),
        ("ppo", &["model"][..]),
    ] {
        let whole = scratch(&format!("{algo}-whole"));
        let parts = scratch(&format!("{algo}-parts"));
        run(&small(algo), &["--out", whole.to_str().unwrap()]);
        // Stop after the third episode (600 steps: one evaluation done, mid-way between
        // checkpoints), then continue.
        run(
            &small(algo),
            &["--out", parts.to_str().unwrap(), "--until", "550"],
        );
        let state = String::from_utf8(read(&parts.join("checkpoint/state.json"))).unwrap();
        assert!(state.contains("\"env_steps\": 600"), "{state}");
        ok(&["train", "--resume", parts.to_str().unwrap()]);
        assert_same_run(&whole, &parts, networks);

        // The curve: a row per evaluation (600 and 1200 steps) with finite figures.
        let curve = curve_without_wall_time(&whole);
        assert_eq!(
            curve[0],
            "env_steps,episodes,updates,eval_return,normalized_return,iae,ise,diverged"
        );
        assert_eq!(curve.len(), 3, "{curve:?}");
        // Updates: SAC and DDPG one per step from step 300; PPO 4 rollouts of 256 steps, 2
        // epochs of 4 minibatches each.
        let updates = if algo == "ppo" { 32 } else { 901 };
        assert!(
            curve[2].starts_with(&format!("1200,6,{updates},")),
            "{curve:?}"
        );

        // The trained policy evaluates through the common protocol.
        let report = ok(&[
            "eval",
            "--plant",
            "pendulum",
            "--controller",
            &format!("checkpoint:{}", whole.display()),
            "--seeds",
            "2",
            "--format",
            "json",
        ]);
        let report: serde_json::Value = serde_json::from_str(&report).unwrap();
        assert!(report["mean"]["iae"].as_f64().unwrap().is_finite());
        let _ = std::fs::remove_dir_all(&whole);
        let _ = std::fs::remove_dir_all(&parts);
    }
}

#[test]
fn bad_training_invocations_fail_clearly_and_leave_runs_alone() {
    let dir = scratch("bad");
    let dir_s = dir.to_str().unwrap();
    let failure = |args: &[&str]| {
        let out = mtlhrl(args);
        assert!(!out.status.success(), "{args:?} succeeded");
        String::from_utf8_lossy(&out.stderr).to_string()
    };
    let base = [
        "train", "--algo", "sac", "--plant", "pendulum", "--out", dir_s,
    ];
    assert!(failure(&[&base[..], &["--set", "sac.batch_size=0"]].concat()).contains("batch_size"));
    assert!(failure(&[&base[..], &["--set", "sac.bogus=1"]].concat()).contains("bogus"));
    assert!(failure(&[&base[..], &["--set", "total_steps=0"]].concat()).contains("total_steps"));
    assert!(failure(&["train", "--resume", dir_s]).contains("no checkpoint"));
    assert!(!dir.join("checkpoint").exists());
    // A finished run refuses a second fresh start in its directory, and its checkpoint stays.
    run(
        &small("sac"),
        &[
            "--out",
            dir_s,
            "--set",
            "total_steps=200",
            "--set",
            "eval_every=200",
        ],
    );
    let before = read(&dir.join("checkpoint/actor.safetensors"));
    let again = failure(
        &[
            &small("sac").iter().map(String::as_str).collect::<Vec<_>>()[..],
            &["--out", dir_s],
        ]
        .concat(),
    );
    assert!(again.contains("already holds a run"), "{again}");
    assert!(
        failure(&["train", "--resume", dir_s, "--set", "sac.tau=0.5"])
            .contains("only train.total_steps")
    );
    assert_eq!(read(&dir.join("checkpoint/actor.safetensors")), before);
    let _ = std::fs::remove_dir_all(&dir);
}
