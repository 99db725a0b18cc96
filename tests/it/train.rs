//! `mtlhrl train` end to end on the pendulum: a run interrupted with `--until` and continued with
//! `--resume` ends bit-identical to the same run uninterrupted (SAC, DDPG, PPO and MTLHRL), the learning
//! curve and checkpoints have their documented shape, `eval --controller checkpoint:DIR`
//! evaluates the trained policy, and bad invocations fail clearly without touching a run.

use crate::common;
use std::path::Path;

use common::{mtlhrl, ok, scratch};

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
    let keys: &[&str] = if algo == "mtlhrl" {
        &[
            "learning_starts=300",
            "batch_size=32",
            "high_batch_size=8",
            "actor.width=32",
            "critic.width=32",
            "lyapunov.features.width=16",
            "pretrain.steps=50",
        ]
    } else if algo == "ppo" {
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

/// A finished SAC run of 200 steps (one evaluation, one checkpoint) in `dir`.
fn short_sac_run(dir: &str) {
    run(
        &small("sac"),
        &[
            "--out",
            dir,
            "--set",
            "total_steps=200",
            "--set",
            "eval_every=200",
        ],
    );
}

fn read(path: &Path) -> Vec<u8> {
    std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The mean indices of `mtlhrl eval --plant PLANT --controller checkpoint:DIR --seeds SEEDS`.
fn evaluated(plant: &str, dir: &Path, seeds: usize) -> serde_json::Value {
    let out = ok(&[
        "eval",
        "--plant",
        plant,
        "--controller",
        &format!("checkpoint:{}", dir.display()),
        "--seeds",
        &seeds.to_string(),
        "--format",
        "json",
    ]);
    let report: serde_json::Value = serde_json::from_str(&out).unwrap();
    report["mean"].clone()
}

/// Column of `wall_seconds` in curve.csv.
const WALL_COLUMN: usize = 8;

/// The learning curve without its wall-time column (the one figure that may differ).
fn curve_without_wall_time(dir: &Path) -> Vec<String> {
    String::from_utf8(read(&dir.join("curve.csv")))
        .unwrap()
        .lines()
        .map(|l| {
            let mut cells: Vec<&str> = l.split(',').collect();
            cells.remove(WALL_COLUMN);
            cells.join(",")
        })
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
    let buffers: Vec<&str> = ["replay", "high_replay"]
        .into_iter()
        .filter(|b| a.join(format!("checkpoint/{b}.safetensors")).exists())
        .collect();
    for name in networks.iter().chain(&buffers) {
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
        (
            "mtlhrl",
            &[
                "low_actor",
                "low_critic",
                "low_critic_target",
                "low_temperature",
                "high_actor",
                "high_critic",
                "high_critic_target",
                "high_temperature",
                "lyapunov",
            ][..],
        ),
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
            "env_steps,episodes,updates,eval_return,normalized_return,iae,ise,diverged,lyapunov_satisfied,multiplier,mean_lyapunov"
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
        assert!(
            evaluated("pendulum", &whole, 2)["iae"]
                .as_f64()
                .unwrap()
                .is_finite()
        );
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
    short_sac_run(dir_s);
    let before = read(&dir.join("checkpoint/actor.safetensors"));
    let again = failure(
        &[
            &small("sac").iter().map(String::as_str).collect::<Vec<_>>()[..],
            &["--out", dir_s],
        ]
        .concat(),
    );
    assert!(again.contains("already holds a run"), "{again}");
    let changed = failure(&["train", "--resume", dir_s, "--set", "sac.tau=0.5"]);
    assert!(
        changed.contains("at sac.tau (checkpoint 0.005, this run 0.5); only train.total_steps"),
        "{changed}"
    );
    assert_eq!(read(&dir.join("checkpoint/actor.safetensors")), before);
    // A checkpoint written before a key existed (here without train.episode_horizons) resumes:
    // the missing key takes its default, which is this run's value.
    let state_path = dir.join("checkpoint/state.json");
    let mut state: serde_json::Value = serde_json::from_slice(&read(&state_path)).unwrap();
    let config = state["config"].as_str().unwrap().to_string();
    let older = config.replace("episode_horizons = []\n", "");
    assert_ne!(
        older, config,
        "the stored config has no episode_horizons line to drop"
    );
    state["config"] = older.into();
    std::fs::write(&state_path, serde_json::to_vec(&state).unwrap()).unwrap();
    ok(&["train", "--resume", dir_s, "--set", "total_steps=400"]);
    assert_eq!(progress_of(&dir.join("checkpoint"))["env_steps"], 400);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_resume_on_another_matmul_kernel_says_so_and_the_checkpoint_records_both() {
    let dir = scratch("kernels");
    let dir_s = dir.to_str().unwrap();
    short_sac_run(dir_s);
    let state_path = dir.join("checkpoint/state.json");
    let kernels = |path: &Path| -> serde_json::Value {
        serde_json::from_slice::<serde_json::Value>(&read(path)).unwrap()["kernels"].clone()
    };
    let here = mtlhrl::learn::matmul_kernel();
    assert_eq!(kernels(&state_path), serde_json::json!([here]));
    // As if the first part had run on a machine with another kernel.
    let mut state: serde_json::Value = serde_json::from_slice(&read(&state_path)).unwrap();
    state["kernels"] = serde_json::json!(["elsewhere"]);
    std::fs::write(&state_path, serde_json::to_vec(&state).unwrap()).unwrap();
    let resumed = mtlhrl(&["train", "--resume", dir_s, "--set", "total_steps=400"]);
    assert!(resumed.status.success());
    let stderr = String::from_utf8_lossy(&resumed.stderr);
    let note = format!(
        "note: the checkpoint was trained with the elsewhere matmul kernel, this machine has the {here}: the run goes on, but not bit for bit"
    );
    assert!(stderr.contains(&note), "{stderr}");
    let log = String::from_utf8(read(&dir.join("train.log"))).unwrap();
    assert!(log.contains(&note), "{log}");
    assert_eq!(kernels(&state_path), serde_json::json!(["elsewhere", here]));
    // A kernel the run has seen already needs no note.
    let again = mtlhrl(&["train", "--resume", dir_s, "--set", "total_steps=600"]);
    assert!(again.status.success());
    assert!(!String::from_utf8_lossy(&again.stderr).contains("note:"));
    assert_eq!(kernels(&state_path), serde_json::json!(["elsewhere", here]));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn training_episodes_follow_their_cycle_of_lengths_and_resume_bit_identically() {
    let whole = scratch("cycle-whole");
    let parts = scratch("cycle-parts");
    // The pendulum's dt is 0.05 s: 2.5 s is 50 steps, 60 s beyond its 200-step horizon is 200.
    let cycle = ["--set", "train.episode_horizons=[2.5, 60.0]"];
    run(
        &small("sac"),
        &[&["--out", whole.to_str().unwrap()][..], &cycle].concat(),
    );
    let episodes = String::from_utf8(read(&whole.join("episodes.csv"))).unwrap();
    let lengths: Vec<&str> = episodes
        .lines()
        .skip(1)
        .map(|row| row.rsplit(',').next().unwrap())
        .collect();
    // 1200 steps: four cycles of 250, then a short episode; the last, cut by the budget, is
    // not an episode end.
    assert_eq!(
        lengths,
        ["50", "200", "50", "200", "50", "200", "50", "200", "50"],
        "{episodes}"
    );
    // The cycle's position is the episode count the checkpoint keeps: a run stopped between
    // cycles continues where it was.
    run(
        &small("sac"),
        &[
            &["--out", parts.to_str().unwrap(), "--until", "300"][..],
            &cycle,
        ]
        .concat(),
    );
    ok(&["train", "--resume", parts.to_str().unwrap()]);
    assert_same_run(
        &whole,
        &parts,
        &["actor", "critic", "critic_target", "temperature"],
    );
    assert_refused(
        "train.episode_horizons=[1.0, 0.0]",
        "train.episode_horizons",
    );
    for dir in [whole, parts] {
        let _ = std::fs::remove_dir_all(&dir);
    }
}

/// The small SAC run with `--set SET` fails, its error naming `key`, and leaves no checkpoint.
fn assert_refused(set: &str, key: &str) {
    let bad = scratch(&format!("refused-{key}"));
    let refused = mtlhrl(
        &[
            &small("sac").iter().map(String::as_str).collect::<Vec<_>>()[..],
            &["--out", bad.to_str().unwrap(), "--set", set],
        ]
        .concat(),
    );
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(
        !refused.status.success() && stderr.contains(key),
        "{stderr}"
    );
    assert!(!bad.join("checkpoint").exists());
    let _ = std::fs::remove_dir_all(&bad);
}

/// `progress` of a checkpoint directory's sidecar.
fn progress_of(dir: &Path) -> serde_json::Value {
    let text = String::from_utf8(read(&dir.join("state.json"))).unwrap();
    let state: serde_json::Value = serde_json::from_str(&text).unwrap();
    state["progress"].clone()
}

#[test]
fn the_best_evaluation_s_policy_is_kept_on_held_out_seeds_and_resumes_bit_identically() {
    let whole = scratch("best-whole");
    let parts = scratch("best-parts");
    let keep = [
        "--set",
        "eval_every=200",
        "--set",
        "keep_best=\"return\"",
        "--set",
        "eval_first_seed=1000",
    ];
    run(
        &small("sac"),
        &[&["--out", whole.to_str().unwrap()][..], &keep].concat(),
    );
    // The curve's best row (the first of equal ones: a later one must be strictly better).
    let curve = String::from_utf8(read(&whole.join("curve.csv"))).unwrap();
    let rows: Vec<(u64, f64)> = curve
        .lines()
        .skip(1)
        .map(|row| {
            let cells: Vec<&str> = row.split(',').collect();
            (cells[0].parse().unwrap(), cells[3].parse().unwrap())
        })
        .collect();
    assert_eq!(rows.len(), 6, "{curve}");
    let best = rows
        .iter()
        .fold(rows[0], |b, r| if r.1 > b.1 { *r } else { b });
    // best/ is a whole checkpoint of that evaluation's agent, and the run records it.
    let kept = progress_of(&whole.join("best"));
    assert_eq!(kept["env_steps"].as_u64(), Some(best.0), "{kept}");
    assert_eq!(kept["best"][0].as_u64(), Some(best.0), "{kept}");
    assert_eq!(kept["best"][1].as_f64(), Some(best.1), "{kept}");
    assert_eq!(progress_of(&whole.join("checkpoint"))["best"], kept["best"]);
    // The run's policy is its best one: `checkpoint:RUN` evaluates best/, not the latest
    // (this run's best evaluation is not its last).
    assert_ne!(best.0, rows.last().unwrap().0);
    assert_eq!(
        evaluated("pendulum", &whole, 2),
        evaluated("pendulum", &whole.join("best"), 2)
    );
    assert_ne!(
        evaluated("pendulum", &whole, 2),
        evaluated("pendulum", &whole.join("checkpoint"), 2)
    );
    // A run stopped with a best policy pending that its checkpoint does not record (found
    // after it: a crash between the two writes), made here from the checkpoint with another
    // record. The resume drops it and finds the same best again, bit for bit.
    run(
        &small("sac"),
        &[
            &["--out", parts.to_str().unwrap(), "--until", "500"][..],
            &keep,
        ]
        .concat(),
    );
    let pending = parts.join(".best.pending");
    std::fs::create_dir_all(&pending).unwrap();
    for entry in std::fs::read_dir(parts.join("checkpoint")).unwrap() {
        let entry = entry.unwrap();
        std::fs::copy(entry.path(), pending.join(entry.file_name())).unwrap();
    }
    let text = String::from_utf8(read(&pending.join("state.json"))).unwrap();
    let mut state: serde_json::Value = serde_json::from_str(&text).unwrap();
    state["progress"]["best"] = serde_json::json!([700, 1e9]);
    std::fs::write(pending.join("state.json"), state.to_string()).unwrap();
    ok(&["train", "--resume", parts.to_str().unwrap()]);
    assert_same_run(
        &whole,
        &parts,
        &["actor", "critic", "critic_target", "temperature"],
    );
    assert_eq!(progress_of(&parts.join("best"))["best"], kept["best"]);
    assert!(
        tensors(&whole.join("best/actor.safetensors"))
            == tensors(&parts.join("best/actor.safetensors"))
    );
    assert!(!parts.join(".best.pending").exists());
    // Chosen on the protocol's own seeds, the best would flatter it: refused, nothing written.
    assert_refused("keep_best=\"iae\"", "train.eval_first_seed");
    for dir in [whole, parts] {
        let _ = std::fs::remove_dir_all(&dir);
    }
}

/// A quick MTLHRL budget on `plant`: 400 env steps, learning from step 200 with one update per
/// step (the arm's training default holds each output for 5 steps), tiny networks.
fn quick_mtlhrl(algo: &str, plant: &str, out: &Path, extra: &[&str]) -> Vec<String> {
    let mut args: Vec<String> = [
        "train", "--algo", algo, "--plant", plant, "--seed", "3", "--out",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    args.push(out.to_str().unwrap().into());
    let keys = [
        "total_steps=400",
        "eval_every=400",
        "eval_seeds=1",
        "mtlhrl.learning_starts=200",
        "mtlhrl.action_repeat=1",
        "mtlhrl.batch_size=32",
        "mtlhrl.high_batch_size=8",
        "mtlhrl.actor.width=32",
        "mtlhrl.critic.width=32",
        "mtlhrl.lyapunov.features.width=16",
        "mtlhrl.pretrain.steps=20",
    ];
    for key in keys.iter().chain(extra) {
        args.push("--set".into());
        args.push(key.to_string());
    }
    args
}

#[test]
fn every_mtlhrl_variant_trains_on_both_plants_with_stability_figures() {
    let variants = [
        ("mtlhrl", &[][..]),
        ("stlhrl", &[][..]),
        ("mtlhrl-no-hierarchy", &[][..]),
        ("mtlhrl-no-lyapunov", &[][..]),
        ("mtlhrl-no-multiscale", &[][..]),
        // The paper-literal hierarchy: the high level sets the first two torques.
        (
            "mtlhrl",
            &["mtlhrl.hierarchy=split", "mtlhrl.split_high_dims=2"][..],
        ),
        // Hutchinson's trace instead of the exact one.
        ("mtlhrl", &["mtlhrl.hutchinson_probes=2"][..]),
        // The RBF form of V.
        (
            "mtlhrl",
            &["mtlhrl.lyapunov.form=rbf", "mtlhrl.lyapunov.centres=8"][..],
        ),
    ];
    for plant in ["hyperchaos8d", "arm5dof"] {
        for (k, (algo, extra)) in variants.iter().enumerate() {
            let dir = scratch(&format!("variant-{plant}-{k}"));
            run(&quick_mtlhrl(algo, plant, &dir, extra), &[]);
            let config = String::from_utf8(read(&dir.join("config.toml"))).unwrap();
            // The variant's switches are part of the effective config.
            let switch = |key: &str, value: &str| config.contains(&format!("{key} = {value}"));
            match *algo {
                "stlhrl" => {
                    assert!(switch("multiscale", "false") && switch("high_every_step", "true"))
                }
                "mtlhrl-no-hierarchy" => assert!(switch("hierarchy", "\"none\"")),
                "mtlhrl-no-lyapunov" => assert!(switch("lyapunov_constraint", "false")),
                "mtlhrl-no-multiscale" => assert!(switch("multiscale", "false")),
                _ => assert!(switch("multiscale", "true") && switch("lyapunov_constraint", "true")),
            }
            let curve = String::from_utf8(read(&dir.join("curve.csv"))).unwrap();
            let row: Vec<&str> = curve
                .lines()
                .nth(1)
                .expect("one evaluation")
                .split(',')
                .collect();
            assert!(
                row[0] == "400" && row[2] == "201",
                "{plant} {algo}: {curve}"
            );
            let stability = &row[9..12];
            if *algo == "mtlhrl-no-lyapunov" {
                assert!(stability.iter().all(|c| c.is_empty()), "{curve}");
            } else {
                let satisfied: f64 = stability[0].parse().unwrap();
                let multiplier: f64 = stability[1].parse().unwrap();
                let mean_v: f64 = stability[2].parse().unwrap();
                assert!((0.0..=1.0).contains(&satisfied), "{curve}");
                assert!(
                    multiplier >= 0.0 && mean_v > 0.0 && mean_v.is_finite(),
                    "{curve}"
                );
            }
            // The checkpoint evaluates through the common protocol.
            let mean = evaluated(plant, &dir, 1);
            assert!(mean["iae"].as_f64().is_some(), "{mean}");
            let _ = std::fs::remove_dir_all(&dir);
        }
    }
}

#[test]
fn mtlhrl_refuses_bad_configs_without_starting_a_run() {
    let dir = scratch("mtlhrl-bad");
    for (set, message) in [
        ("mtlhrl.high_period=0", "high_period"),
        ("mtlhrl.hierarchy=sideways", "hierarchy"),
        ("mtlhrl.split_high_dims=8", "split_high_dims"),
        ("mtlhrl.lyapunov.features.activation=relu", "smooth"),
        ("mtlhrl.kl_limit=-1", "kl_limit"),
        ("mtlhrl.hutchinson_probes=0", "hutchinson_probes"),
    ] {
        let mut args = quick_mtlhrl("mtlhrl", "hyperchaos8d", &dir, &[set]);
        if set.starts_with("mtlhrl.split") {
            args.extend(["--set".into(), "mtlhrl.hierarchy=split".into()]);
        }
        let out = mtlhrl(&args.iter().map(String::as_str).collect::<Vec<_>>());
        assert!(!out.status.success(), "{set} was accepted");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains(message), "{set}: {stderr}");
        assert!(!dir.join("checkpoint").exists(), "{set} started a run");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_stability_command_compares_the_mean_of_v_with_its_bound() {
    let dir = scratch("stability-run");
    run(&quick_mtlhrl("mtlhrl", "hyperchaos8d", &dir, &[]), &[]);
    let out = scratch("stability-out");
    let summary = ok(&[
        "stability",
        "--plant",
        "hyperchaos8d",
        "--controller",
        &format!("checkpoint:{}", dir.display()),
        "--paths",
        "5",
        "--out",
        out.to_str().unwrap(),
    ]);
    let summary: serde_json::Value = serde_json::from_str(&summary).unwrap();
    assert_eq!(summary["lyapunov"], "neural (from the checkpoint)");
    assert_eq!(summary["paths"], 5);
    let v0 = summary["initial_value"].as_f64().unwrap();
    assert!(v0 > 0.0 && v0.is_finite());
    // beta and alpha are the checkpoint's: hyperchaos8d's training defaults set beta = 0.05.
    assert_eq!(summary["bound"], 0.05);
    assert_eq!(summary["decay_rate"], 0.1);
    // The curve: one row per control instant of the whole horizon (diverged paths count with V
    // held), the share of diverged paths rising to the summary's, the bound exactly
    // V(e0) exp(-0.1 t) + 0.05 / 0.1, the band around the mean.
    let csv = String::from_utf8(read(&out.join("stability.csv"))).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("t,diverged,mean_v,ci_low,ci_high,bound"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 1001);
    for r in &rows {
        let bound = v0 * (-0.1 * r[0]).exp() + 0.5;
        assert!((r[5] - bound).abs() <= 1e-12 * bound, "{r:?}");
        assert!(r[3] <= r[2] && r[2] <= r[4], "{r:?}");
        assert!((0.0..=1.0).contains(&r[1]), "{r:?}");
    }
    assert!(rows.windows(2).all(|w| w[0][1] <= w[1][1]));
    let diverged = summary["diverged"].as_u64().unwrap() as f64;
    assert_eq!(rows[1000][1], diverged / 5.0);
    assert_eq!(summary["diverged_share"].as_f64().unwrap(), diverged / 5.0);
    assert!(read(&out.join("stability.png")).starts_with(b"\x89PNG"));

    // The reference controller with the LQR quadratic: its closed loop is the LQR's, so the mean
    // of e^T P e decays below the bound at every step (the stationary noise floor, about
    // 0.1 tr(P) / 2, lies well under beta / alpha = 0.1).
    let summary = ok(&[
        "stability",
        "--plant",
        "hyperchaos8d",
        "--paths",
        "20",
        "--out",
        out.to_str().unwrap(),
    ]);
    let summary: serde_json::Value = serde_json::from_str(&summary).unwrap();
    assert_eq!(summary["lyapunov"], "LQR quadratic e^T P e");
    assert_eq!(summary["diverged"], 0);
    assert_eq!(summary["band_below_bound"], 1.0, "{summary}");

    // The law's own loop: for the plant file's LQR it is the loop the yardstick is of (the same
    // weights), so the same function; a law with no loop in closed form is refused by name.
    let own = ok(&[
        "stability",
        "--plant",
        "hyperchaos8d",
        "--paths",
        "20",
        "--quadratic",
        "own-loop",
        "--out",
        out.to_str().unwrap(),
    ]);
    let own: serde_json::Value = serde_json::from_str(&own).unwrap();
    assert_eq!(
        own["lyapunov"],
        "the controller's closed-loop quadratic e^T P e"
    );
    let (floor, lqr_floor) = (
        own["noise_floor"].as_f64().unwrap(),
        summary["noise_floor"].as_f64().unwrap(),
    );
    assert!((floor - lqr_floor).abs() < 1e-9 * lqr_floor, "{own}");
    let refused = mtlhrl(&[
        "stability",
        "--plant",
        "hyperchaos8d",
        "--controller",
        "zero",
        "--paths",
        "2",
        "--quadratic",
        "own-loop",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!refused.status.success());
    assert!(
        String::from_utf8_lossy(&refused.stderr).contains("zero reports no linear closed loop"),
        "{}",
        String::from_utf8_lossy(&refused.stderr)
    );

    let bad = mtlhrl(&[
        "stability",
        "--plant",
        "hyperchaos8d",
        "--paths",
        "1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("paths >= 2"));
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_dir_all(&out);
}
