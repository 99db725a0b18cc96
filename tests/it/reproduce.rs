//! `mtlhrl reproduce`: the smoke grid end to end (every algorithm on both plants, the tables
//! against the evaluations they summarize), skipping what is done, resuming a killed grid bit
//! for bit, and refusing bad grids without touching anything.

use crate::common;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::{failure, scratch};

fn reproduce(out: &Path, extra: &[&str]) -> std::process::Output {
    let output = Command::new(env!("CARGO_BIN_EXE_mtlhrl"))
        .arg("reproduce")
        .arg("--out")
        .arg(out)
        .args(extra)
        .output()
        .expect("the binary runs");
    assert!(
        output.status.success(),
        "reproduce {extra:?} failed:\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    output
}

fn json(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap()
}

/// Every file under `dir` with its bytes, by path relative to it.
fn files(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut all = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else {
                all.push((
                    path.strip_prefix(dir).unwrap().to_path_buf(),
                    std::fs::read(&path).unwrap(),
                ));
            }
        }
    }
    all.sort();
    all
}

#[test]
fn the_smoke_grid_runs_every_algorithm_and_its_tables_are_its_evaluations() {
    let out = scratch("reproduce-smoke");
    reproduce(&out, &["--budget", "smoke", "--seeds", "1", "--jobs", "2"]);
    let plan = json(&out.join("plan.json"));
    let tasks = plan["tasks"].as_array().unwrap();
    // 8 algorithms x 2 plants x 1 seed, and the model-based rows: 3 on hyperchaos8d, 2 on
    // the arm.
    assert_eq!(tasks.len(), 8 * 2 + 5);
    for plant in ["hyperchaos8d", "arm5dof"] {
        let table = json(&out.join(format!("tables/table-{plant}.json")));
        let rows = table["rows"].as_array().unwrap();
        let warm_start =
            json(&out.join(format!("anchors/anchor-{plant}-reference-tuned/eval.json")));
        let iae_by_seed = |eval: &serde_json::Value| -> Vec<(u64, f64)> {
            let seeds = eval["per_seed"].as_array().unwrap().iter();
            seeds
                .map(|s| (s["seed"].as_u64().unwrap(), s["iae"].as_f64().unwrap()))
                .collect()
        };
        for task in tasks.iter().filter(|t| t["plant"] == plant) {
            let dir = out.join(task["dir"].as_str().unwrap());
            let eval = json(&dir.join("eval.json"));
            assert_eq!(
                eval["per_seed"].as_array().unwrap().len(),
                3,
                "the smoke budget's 3 seeds"
            );
            let label = task["label"].as_str().unwrap();
            let row = rows
                .iter()
                .find(|r| r["controller"] == label)
                .unwrap_or_else(|| panic!("no row {label}"));
            // One training seed: the row's IAE is that run's evaluation mean, exactly.
            assert_eq!(row["iae"]["mean"], eval["mean"]["iae"], "{plant} {label}");
            assert_eq!(row["ise"]["mean"], eval["mean"]["ise"], "{plant} {label}");
            assert_eq!(row["diverged"][0], eval["diverged"], "{plant} {label}");
            // The paired figure: the IAE minus the warm start's, seed by seed (the same seeds).
            if label.contains("warm start") {
                assert!(row["paired"].is_null(), "{plant} {label}");
            } else {
                let (ours, warm) = (iae_by_seed(&eval), iae_by_seed(&warm_start));
                for seeds in [&ours, &warm] {
                    assert_eq!(seeds.iter().map(|s| s.0).collect::<Vec<_>>(), [0, 1, 2]);
                }
                let want = ours.iter().zip(&warm).map(|(a, b)| a.1 - b.1).sum::<f64>() / 3.0;
                let got = row["paired"]["mean"]["mean"].as_f64().unwrap();
                assert!((got - want).abs() < 1e-12, "{plant} {label}: {got} {want}");
            }
            if task["kind"] == "run" {
                let stability = json(&dir.join("stability/stability.json"));
                assert_eq!(stability["paths"], 8);
                assert!(
                    std::fs::read_to_string(dir.join("trajectory.csv"))
                        .unwrap()
                        .starts_with("t,x1,")
                );
                assert_eq!(row["runs"], serde_json::json!([1, 1]));
            }
        }
        // The tuned warm start beats the plant file's gains on both plants (docs/results.md:
        // 2.15 against 5.18 and 2.87 against 9.79 over 20 seeds; 3 seeds keep the order).
        let iae = |label_start: &str| {
            rows.iter()
                .find(|r| r["controller"].as_str().unwrap().starts_with(label_start))
                .unwrap()["iae"]["mean"]
                .as_f64()
                .unwrap()
        };
        assert!(iae("reference, tuned:") < iae("reference:"), "{plant}");
        for ext in ["md", "csv", "tex"] {
            let text =
                std::fs::read_to_string(out.join(format!("tables/table-{plant}.{ext}"))).unwrap();
            assert!(text.contains("mtlhrl-no-hierarchy"), "{ext}");
        }
        for figure in [
            "curves",
            "curves-iae",
            "states",
            "error-norm",
            "error-norm-log",
            "controls",
            "stability",
        ] {
            // A PNG of a real size, and beside it an SVG that draws data: lines of more than
            // the two points an axis or a grid line has, or the dots of one-point curves.
            let png = std::fs::read(out.join(format!("figures/{figure}-{plant}.png"))).unwrap();
            assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{figure}-{plant}");
            let size =
                |at: usize| u32::from_be_bytes([png[at], png[at + 1], png[at + 2], png[at + 3]]);
            assert!(
                size(16) >= 400 && size(20) >= 300,
                "{figure}-{plant}: {}x{}",
                size(16),
                size(20)
            );
            let svg =
                std::fs::read_to_string(out.join(format!("figures/{figure}-{plant}.svg"))).unwrap();
            let lines = svg
                .split("<polyline")
                .skip(1)
                .filter(|l| {
                    let points = l.split("points=\"").nth(1).unwrap_or("");
                    let points = &points[..points.find('"').unwrap_or(0)];
                    points.split_whitespace().count() > 2
                })
                .count();
            let dots = svg.matches("<circle").count();
            assert!(lines + dots >= 1, "{figure}-{plant}: no data drawn");
        }
    }
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        report.contains("21 of 21 tasks done") && report.contains("mtlhrl train --algo mtlhrl")
    );
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(html.contains("<table>") && html.contains("<svg") && !html.contains("<img"));

    // Again: nothing runs, and no run's file changes.
    let before = files(&out.join("runs"));
    let again = reproduce(&out, &[]);
    assert!(String::from_utf8_lossy(&again.stderr).contains("0 of 21 tasks to run"));
    assert!(
        files(&out.join("runs")) == before,
        "a finished grid runs nothing"
    );
    std::fs::remove_dir_all(&out).unwrap();
}

/// Whether a process works in `dir` (its current directory, which every command of a grid
/// runs in).
fn process_in(dir: &Path) -> bool {
    let dir = dir.canonicalize().unwrap();
    std::fs::read_dir("/proc")
        .unwrap()
        .flatten()
        .any(|entry| std::fs::read_link(entry.path().join("cwd")).is_ok_and(|cwd| cwd == dir))
}

#[test]
fn a_killed_grid_resumes_to_the_same_bytes_as_an_uninterrupted_one() {
    let grid = [
        "--plants",
        "hyperchaos8d",
        "--algos",
        "ppo",
        "--seeds",
        "1",
        "--budget",
        "20000",
    ];
    let smaller = ["--set", "checkpoint_every=2000", "--set", "plant.horizon=2"];
    let args: Vec<&str> = grid.iter().chain(&smaller).copied().collect();
    let whole = scratch("reproduce-whole");
    reproduce(&whole, &args);

    let killed = scratch("reproduce-killed");
    let mut child = Command::new(env!("CARGO_BIN_EXE_mtlhrl"))
        .arg("reproduce")
        .arg("--out")
        .arg(&killed)
        .args(&args)
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let run = killed.join("runs/ppo-hyperchaos8d-s0");
    let start = Instant::now();
    while !run.join("checkpoint").exists() {
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "no checkpoint in 2 min"
        );
        std::thread::sleep(Duration::from_millis(10));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    // The kill landed mid-training (the first checkpoint is at 2000 of 20000 steps)...
    assert!(!run.join("eval.json").exists());
    // ...and took the training process with it: nothing goes on writing into the run.
    std::thread::sleep(Duration::from_millis(300));
    assert!(
        !process_in(&killed),
        "a training process outlived its executor"
    );

    reproduce(&killed, &[]);
    // Resumed from its checkpoint, not trained again from the start (which would end in the
    // same bytes): the second executor ran `train --resume`.
    let log = std::fs::read_to_string(run.join("log.txt")).unwrap();
    assert!(
        log.contains("$ mtlhrl train --resume runs/ppo-hyperchaos8d-s0"),
        "{log}"
    );
    for file in [
        "episodes.csv",
        "eval.json",
        "trajectory.csv",
        "stability/stability.json",
        "stability/stability.csv",
        "config.toml",
    ] {
        assert!(
            std::fs::read(run.join(file)).unwrap()
                == std::fs::read(whole.join("runs/ppo-hyperchaos8d-s0").join(file)).unwrap(),
            "{file} differs"
        );
    }
    // curve.csv's wall-time column (the 9th) is the one figure that may differ.
    let curve = |dir: &Path| -> Vec<String> {
        std::fs::read_to_string(dir.join("curve.csv"))
            .unwrap()
            .lines()
            .map(|l| {
                let mut cells: Vec<&str> = l.split(',').collect();
                cells.remove(8);
                cells.join(",")
            })
            .collect()
    };
    assert_eq!(curve(&run), curve(&whole.join("runs/ppo-hyperchaos8d-s0")));
    std::fs::remove_dir_all(&whole).unwrap();
    std::fs::remove_dir_all(&killed).unwrap();
}

#[test]
fn bad_grids_are_refused_by_name_and_create_nothing() {
    let out = scratch("reproduce-bad");
    for (args, word) in [
        (vec!["--algos", "td3"], "td3"),
        (vec!["--plants", "cartpole"], "cartpole"),
        (vec!["--budget", "enormous"], "enormous"),
        (vec!["--seeds", "0"], "one seed"),
    ] {
        let mut all = vec!["reproduce", "--out", out.to_str().unwrap()];
        all.extend(args);
        let err = failure(&all);
        assert!(err.contains(word), "{err}");
        assert!(!out.exists(), "a refused grid leaves no directory");
    }
    let plan = Command::new(env!("CARGO_BIN_EXE_mtlhrl"))
        .args([
            "reproduce",
            "--out",
            out.to_str().unwrap(),
            "--algos",
            "ppo",
            "--seeds",
            "1",
            "--plan",
        ])
        .output()
        .unwrap();
    let plan: serde_json::Value = serde_json::from_slice(&plan.stdout).unwrap();
    assert_eq!(plan["tasks"].as_array().unwrap().len(), 2 + 5);
    let err = failure(&[
        "reproduce",
        "--out",
        out.to_str().unwrap(),
        "--task",
        "sac-arm5dof-s0",
    ]);
    assert!(
        err.contains("no task 'sac-arm5dof-s0'") && err.contains("ppo-arm5dof-s0"),
        "{err}"
    );
    // More seeds would grow the grid (and run it); another budget or a dropped algorithm
    // changes what it holds: refused, the grid left as it was.
    let stored = std::fs::read_to_string(out.join("grid.toml")).unwrap();
    for change in [["--budget", "smoke"], ["--algos", "sac"]] {
        let mut all = vec!["reproduce", "--out", out.to_str().unwrap()];
        all.extend(change);
        let err = failure(&all);
        assert!(err.contains("another grid"), "{change:?}: {err}");
        assert_eq!(
            std::fs::read_to_string(out.join("grid.toml")).unwrap(),
            stored
        );
    }
    std::fs::remove_dir_all(&out).unwrap();
}
