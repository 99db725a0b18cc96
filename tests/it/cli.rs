//! The `mtlhrl` binary as a user runs it: the eval JSON schema of docs/cli.md, determinism,
//! the effective config round trip, figures, and clear errors for bad input.

use crate::common;

use common::{failure, mtlhrl};
use serde_json::Value;

fn ok_json(args: &[&str]) -> Value {
    serde_json::from_str(&common::ok(args)).expect("JSON on stdout")
}

const EVAL: &[&str] = &[
    "eval",
    "--plant",
    "hyperchaos8d",
    "--controller",
    "reference",
    "--seeds",
    "20",
    "--format",
    "json",
];

#[test]
fn eval_json_has_the_documented_shape_and_finite_figures() {
    let mut args = EVAL.to_vec();
    args.push("--predict");
    let report = ok_json(&args);
    assert_eq!(report["plant"], "hyperchaos8d");
    assert_eq!(report["controller"], "reference");
    assert_eq!(report["seeds"].as_array().unwrap().len(), 20);
    let per_seed = report["per_seed"].as_array().unwrap();
    assert_eq!(per_seed.len(), 20);
    let keys = [
        "iae",
        "ise",
        "energy",
        "peak_u",
        "settling_time",
        "steady_error",
        "return",
    ];
    for (k, row) in per_seed.iter().enumerate() {
        assert_eq!(row["seed"], k as u64);
        assert_eq!(row["diverged"], false);
        for key in keys {
            assert!(
                row[key].as_f64().is_some_and(f64::is_finite),
                "per_seed[{k}].{key} = {}",
                row[key]
            );
        }
    }
    for summary in ["mean", "std"] {
        for key in keys {
            assert!(
                report[summary][key].as_f64().is_some_and(f64::is_finite),
                "{summary}.{key}"
            );
        }
    }
    // The mean IAE agrees with the OU prediction within 5 standard errors of the mean.
    let (mean, std, predicted) = (
        report["mean"]["iae"].as_f64().unwrap(),
        report["std"]["iae"].as_f64().unwrap(),
        report["prediction"]["iae"].as_f64().unwrap(),
    );
    assert!(
        (mean - predicted).abs() < 5.0 * std / 20f64.sqrt(),
        "IAE {mean} vs predicted {predicted}"
    );
    assert_eq!(report["config"]["plant"]["dt"], 0.01);
}

#[test]
fn eval_is_reproducible_and_its_printed_config_replays_it() {
    let first = mtlhrl(EVAL);
    assert_eq!(first.stdout, mtlhrl(EVAL).stdout, "same seeds, same bytes");

    let mut print = EVAL.to_vec();
    print.extend(["--set", "plant.horizon=2.0", "--print-config"]);
    let printed = mtlhrl(&print);
    assert!(printed.status.success());
    let dir = common::scratch("cli-config");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("effective.toml");
    std::fs::write(&file, &printed.stdout).unwrap();

    let mut with_set = EVAL.to_vec();
    with_set.extend(["--set", "plant.horizon=2.0"]);
    let mut from_file = EVAL.to_vec();
    from_file.extend(["--config", file.to_str().unwrap()]);
    let (a, b) = (ok_json(&with_set), ok_json(&from_file));
    assert_eq!(a, b);
    assert_eq!(a["config"]["plant"]["horizon"], 2.0);
}

/// EVAL's JSON report on two evaluation seeds, with `extra` arguments.
fn eval_on_two_seeds(extra: &[&str]) -> Value {
    let mut args: Vec<&str> = EVAL
        .iter()
        .map(|&a| if a == "20" { "2" } else { a })
        .collect();
    args.extend_from_slice(extra);
    ok_json(&args)
}

#[test]
fn a_scenario_is_its_plant_keys_before_the_sets() {
    // EVAL on two seeds with the scenario is EVAL with its key spelled out, bit for bit; a
    // later --set wins over the scenario's; its config names the drawn range.
    let with = eval_on_two_seeds;
    let named = with(&["--scenario", "hyperchaos8d-input-gain"]);
    assert_eq!(named, with(&["--set", "plant.input_gain=[1.0,2.0]"]));
    assert_eq!(
        named["config"]["plant"]["input_gain"],
        serde_json::json!([1.0, 2.0])
    );
    assert_ne!(named["mean"], with(&[])["mean"], "the gain is drawn");
    let fixed = with(&[
        "--scenario",
        "hyperchaos8d-input-gain",
        "--set",
        "plant.input_gain=1.5",
    ]);
    assert_eq!(fixed, with(&["--set", "plant.input_gain=1.5"]));
    // Another plant's scenario, and an unknown one, are refused by name.
    let err = failure(&["eval", "--plant", "hyperchaos8d", "--scenario", "arm-delay"]);
    assert!(
        err.contains("arm5dof") && err.contains("not hyperchaos8d"),
        "{err}"
    );
    let err = failure(&["eval", "--plant", "hyperchaos8d", "--scenario", "nope"]);
    assert!(err.contains("hyperchaos8d-input-gain"), "{err}");
    let err = failure(&[
        "train",
        "--resume",
        "/nonexistent",
        "--scenario",
        "arm-delay",
    ]);
    assert!(err.contains("keeps its own plant"), "{err}");
}

#[test]
fn training_defaults_evaluate_the_warm_start_law_that_set_spells_out() {
    let with = eval_on_two_seeds;
    let defaults = with(&["--training-defaults"]);
    // configs/training/hyperchaos8d.toml: the LQR of the held action, R = 1e-6, and the
    // absolute error cost.
    let spelled = with(&[
        "--set",
        "controller.feedback_lqr.action_weight=0.000001",
        "--set",
        "controller.feedback_lqr.design=\"sampled\"",
        "--set",
        "plant.error_cost=\"absolute\"",
    ]);
    assert_eq!(defaults, spelled);
    let plain = with(&[]);
    assert_ne!(plain["mean"]["iae"], defaults["mean"]["iae"]);
    // --set still goes on top of them.
    let over = with(&[
        "--training-defaults",
        "--set",
        "controller.feedback_lqr.action_weight=0.01",
    ]);
    assert_eq!(
        over["config"]["controller"]["feedback_lqr"]["action_weight"],
        0.01
    );
}

#[test]
fn plot_writes_labelled_png_and_svg_figures() {
    let dir = common::scratch("cli-figures").join("figures");
    let out = mtlhrl(&[
        "eval",
        "--plant",
        "hyperchaos8d",
        "--seeds",
        "3",
        "--plot",
        dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for (name, title) in [
        ("states", "states under reference"),
        ("error_norm", "Euclidean error norm"),
        ("controls", "control signals"),
    ] {
        let png = std::fs::read(dir.join(format!("{name}.png"))).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        let svg = std::fs::read_to_string(dir.join(format!("{name}.svg"))).unwrap();
        // Labels are drawn as text: the axis label and the title must be there.
        assert!(
            svg.contains("t [s]") && svg.contains(title),
            "{name}.svg lacks its labels"
        );
    }
}

#[test]
fn csv_has_a_row_per_seed_and_the_summary() {
    let out = mtlhrl(&[
        "eval",
        "--plant",
        "hyperchaos8d",
        "--seeds",
        "4",
        "--format",
        "csv",
    ]);
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "seed,iae,ise,energy,peak_u,settling_time,steady_error,return,diverged"
    );
    assert_eq!(lines.len(), 1 + 4 + 2);
    assert!(lines[5].starts_with("mean,") && lines[6].starts_with("std,"));
}

#[test]
fn against_pairs_two_controllers_seed_by_seed() {
    let eval = |controller: &str, against: Option<&str>| {
        let mut args: Vec<&str> = "eval --plant hyperchaos8d --seeds 4 --format json --controller"
            .split(' ')
            .collect();
        args.push(controller);
        args.extend(against.map(|a| ["--against", a]).into_iter().flatten());
        ok_json(&args)
    };
    // Against itself: every difference is exactly 0 (the same episodes), so within.
    let same = eval("reference", Some("reference"));
    for index in ["iae", "ise", "energy"] {
        let d = &same["paired"][index];
        assert_eq!(
            (d["mean"].as_f64(), d["standard_error"].as_f64()),
            (Some(0.0), Some(0.0))
        );
        assert_eq!(
            (d["seeds"].as_u64(), d["verdict"].as_str()),
            (Some(4), Some("within"))
        );
    }
    assert_eq!(same["paired"]["against"], "reference");
    // Zero torque against the law: the mean difference is the difference of the two reports'
    // means (a mean of differences), far above 0; the report itself is the zero law's alone.
    let zero = eval("zero", Some("reference"));
    let (alone, reference) = (eval("zero", None), eval("reference", None));
    assert_eq!(zero["per_seed"], alone["per_seed"]);
    assert!(alone.get("paired").is_none());
    let want = alone["mean"]["iae"].as_f64().unwrap() - reference["mean"]["iae"].as_f64().unwrap();
    let d = &zero["paired"]["iae"];
    assert!(
        (d["mean"].as_f64().unwrap() - want).abs() < 1e-9 * want.abs(),
        "{d} vs {want}"
    );
    assert_eq!(d["verdict"], "above");
    let table = common::ok(&[
        "eval",
        "--plant",
        "hyperchaos8d",
        "--seeds",
        "4",
        "--controller",
        "zero",
        "--against",
        "reference",
    ]);
    assert!(
        table.contains("minus reference on the same 4 seeds"),
        "{table}"
    );
    // A bad name is refused before anything runs; CSV has no place for the comparison.
    let bad = failure(&["eval", "--plant", "hyperchaos8d", "--against", "nonsense"]);
    assert!(
        bad.contains("--against nonsense") && bad.contains("unknown controller"),
        "{bad}"
    );
    let csv = failure(&[
        "eval",
        "--plant",
        "hyperchaos8d",
        "--against",
        "reference",
        "--format",
        "csv",
    ]);
    assert!(
        csv.contains("--against reports in --format table or json"),
        "{csv}"
    );
    // One seed has no spread to pair: refused before either controller runs.
    let one = failure(&[
        "eval",
        "--plant",
        "hyperchaos8d",
        "--seeds",
        "1",
        "--against",
        "zero",
    ]);
    assert!(one.contains("needs 2 seeds or more, not 1"), "{one}");
}

#[test]
fn plants_lists_specs_with_json_safe_bounds() {
    let specs = ok_json(&["plants", "--format", "json"]);
    let spec = specs
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["id"] == "hyperchaos8d")
        .unwrap();
    assert_eq!(spec["action_space"]["high"][0], 100.0);
    assert_eq!(
        spec["observation_space"]["low"][0],
        Value::Null,
        "infinite bounds are null in JSON"
    );
    assert_eq!(spec["max_steps"], 1000);
}

#[test]
fn openapi_prints_the_served_document() {
    let document = ok_json(&["openapi"]);
    assert_eq!(
        document,
        serde_json::to_value(mtlhrl::api::openapi()).unwrap()
    );
    assert!(document["paths"]["/v1/envs/{env_id}/step"]["post"].is_object());
}

#[test]
fn bad_input_gets_a_clear_error() {
    assert!(failure(&["eval", "--plant", "hyperchaos8d", "--set", "plant.dtt=1"]).contains("dtt"));
    assert!(failure(&["eval", "--plant", "hyperchaos8d", "--set", "plant.dt=-1"]).contains("dt"));
    assert!(failure(&["eval", "--plant", "hyperchaos8d", "--set", "plant.dt=fast"]).contains("dt"));
    assert!(failure(&["eval", "--plant", "nope"]).contains("unknown plant 'nope'"));
    assert!(
        failure(&["eval", "--plant", "hyperchaos8d", "--controller", "magic"])
            .contains("available: reference")
    );
    assert!(failure(&["eval", "--plant", "hyperchaos8d", "--seeds", "0"]).contains("seeds"));
    assert!(
        failure(&[
            "eval",
            "--plant",
            "hyperchaos8d",
            "--config",
            "/nonexistent.toml"
        ])
        .contains("cannot read")
    );
}

#[test]
fn the_arm_evaluates_with_its_reference_and_pd_controllers() {
    for controller in ["reference", "pd"] {
        let report = ok_json(&[
            "eval",
            "--plant",
            "arm5dof",
            "--controller",
            controller,
            "--seeds",
            "2",
            "--format",
            "json",
        ]);
        assert_eq!(report["plant"], "arm5dof");
        assert_eq!(report["diverged"], 0, "{controller}");
        let iae = report["mean"]["iae"].as_f64().unwrap();
        // Over 30 s with the paper's disturbance both track: IAE well below the 300 of u = 0.
        assert!(iae.is_finite() && iae < 30.0, "{controller}: IAE {iae}");
        assert_eq!(report["config"]["plant"]["substeps"], 4);
    }
    assert!(failure(&["eval", "--plant", "hyperchaos8d", "--controller", "pd"]).contains("arm"));
    assert!(
        failure(&[
            "eval",
            "--plant",
            "arm5dof",
            "--set",
            "plant.urdf=/nonexistent.urdf"
        ])
        .contains("cannot read")
    );
}

/// A training run's directory holding `curve.csv` with these rows after the real header.
fn fake_run(root: &std::path::Path, name: &str, rows: &[&str]) -> std::path::PathBuf {
    let dir = root.join(name);
    std::fs::create_dir_all(&dir).unwrap();
    let header = "env_steps,episodes,updates,eval_return,normalized_return,iae,ise,diverged,wall_seconds,lyapunov_satisfied,multiplier,mean_lyapunov";
    std::fs::write(
        dir.join("curve.csv"),
        format!("{header}\n{}\n", rows.join("\n")),
    )
    .unwrap();
    dir
}

#[test]
fn curves_draw_each_run_against_env_steps_and_wall_time_and_refuse_what_is_not_a_run() {
    let root = common::scratch("cli-curves");
    let a = fake_run(
        &root,
        "mtlhrl-a",
        &[
            "5000,5,4001,-5.3,,5.3,1.2,0,24.5,0.99,0,0.02",
            "10000,10,9001,-3.0,1.0,3.0,0.6,0,56.9,0.99,0,0.01",
        ],
    );
    let b = fake_run(&root, "ppo-b", &["50000,50,0,-2.6,,2.65,0.5,0,8.0,,,"]);
    let out = root.join("figures");
    common::ok(&[
        "curves",
        a.to_str().unwrap(),
        b.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let png = std::fs::read(out.join("curves.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let svg = std::fs::read_to_string(out.join("curves.svg")).unwrap();
    for text in ["mtlhrl-a", "ppo-b", "env steps", "wall time [s]", "iae"] {
        assert!(svg.contains(text), "curves.svg lacks '{text}'");
    }
    // Not a run, an unknown column, a column without a value in any row: each named.
    assert!(failure(&["curves", root.to_str().unwrap(), "--out", "/tmp/x"]).contains("curve.csv"));
    let bad_column = failure(&[
        "curves",
        a.to_str().unwrap(),
        "--y",
        "speed",
        "--out",
        "/tmp/x",
    ]);
    assert!(bad_column.contains("no column 'speed'") && bad_column.contains("iae"));
    assert!(
        failure(&[
            "curves",
            b.to_str().unwrap(),
            "--y",
            "normalized_return",
            "--out",
            "/tmp/x"
        ])
        .contains("no evaluation with a value of 'normalized_return'")
    );
}

#[test]
fn bench_service_times_the_step_and_policy_routes_it_was_asked_to() {
    // Tiny sizes: this checks that every figure comes from answered requests (a failed request
    // ends the command with an error), not how fast they are.
    let report = ok_json(&[
        "bench",
        "service",
        "--steps",
        "30",
        "--num-envs",
        "4",
        "--vector-steps",
        "3",
        "--policy-train-steps",
        "300",
        "--policy-requests",
        "20",
        "--batch-size",
        "7",
        "--batches",
        "10",
        "--format",
        "json",
    ]);
    assert_eq!(report["mtlhrl"]["single"]["requests"], 30);
    assert_eq!(report["flask_gym_http_api"], Value::Null);
    let policies = report["policies"].as_array().unwrap();
    let names: Vec<&str> = policies
        .iter()
        .map(|p| p["policy"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        ["sac, actor 2x256 relu", "mtlhrl, actor 2x64 relu"],
        "the defaults' actors"
    );
    for policy in policies {
        assert_eq!(policy["single"]["requests"], 20, "{policy}");
        assert_eq!(policy["batch"]["requests"], 10, "{policy}");
        assert_eq!(policy["batch_size"], 7, "{policy}");
        let (p50, p99) = (
            policy["single"]["p50_us"].as_f64().unwrap(),
            policy["single"]["p99_us"].as_f64().unwrap(),
        );
        assert!(0.0 < p50 && p50 <= p99, "{policy}");
        assert!(
            policy["actions_per_second"].as_f64().unwrap() > 0.0,
            "{policy}"
        );
    }
}
