//! A grid's report: the tables ([`crate::reproduce::table`]), the paper's figures — learning
//! curves (Figure 2), trajectories, error norms and control inputs of every controller
//! (Figures 3–6), stability per algorithm — and `report.md` with a self-contained
//! `report.html` that show them with every run's commands.

use crate::error::io_at;
use std::collections::BTreeMap;
use std::path::Path;

use crate::error::{Error, Result};
use crate::eval::metrics::Trajectory;
use crate::eval::plot::{Curve, Overlay, OverlayPanel, plot_overlay};
use crate::reproduce::grid::{Plan, Task, TaskKind};
use crate::reproduce::table::{PlantTable, TaskOutputs, tables, write_tables};

/// Per-seed curves joined on their x values: the mean, and the lowest and highest seed, at
/// each x every seed has.
fn band(seeds: &[BTreeMap<u64, f64>]) -> Option<(Curve, Curve, Curve)> {
    let first = seeds.first()?;
    let (mut mean, mut low, mut high) = (Vec::new(), Vec::new(), Vec::new());
    for &x in first.keys() {
        let ys: Option<Vec<f64>> = seeds.iter().map(|s| s.get(&x).copied()).collect();
        let Some(ys) = ys else { continue };
        let x = x as f64;
        mean.push((x, ys.iter().sum::<f64>() / ys.len() as f64));
        low.push((x, ys.iter().copied().fold(f64::INFINITY, f64::min)));
        high.push((x, ys.iter().copied().fold(f64::NEG_INFINITY, f64::max)));
    }
    (!mean.is_empty()).then_some((mean, low, high))
}

/// The runs of `algo` on `plant`.
fn runs<'a>(plan: &'a Plan, plant: &'a str, algo: &'a str) -> impl Iterator<Item = &'a Task> {
    plan.tasks.iter().filter(move |t| {
        t.plant == plant && matches!(&t.kind, TaskKind::Run { algo: a, .. } if a == algo)
    })
}

/// The x axis of a learning-curve panel.
#[derive(Clone, Copy)]
enum CurveAxis {
    /// Training episodes at the evaluation.
    Episodes,
    /// Env steps at the evaluation.
    EnvSteps,
    /// Training wall time at the evaluation.
    WallTime,
}

impl CurveAxis {
    fn label(self) -> &'static str {
        match self {
            Self::Episodes => "training episodes",
            Self::EnvSteps => "env steps",
            Self::WallTime => "training wall time [s]",
        }
    }
}

/// A learning-curve figure: a `curve.csv` column (its log10) against two axes.
struct CurveFigure {
    name: &'static str,
    column: &'static str,
    log10: bool,
    y_label: &'static str,
    title: &'static str,
    axes: [CurveAxis; 2],
}

/// Figure 2, normalized return (0: random actions, 1: the plant file's reference controller)
/// against episodes and env steps; and the IAE of the in-training evaluations on a log scale
/// against env steps and wall time (the two axes).
const CURVE_FIGURES: [CurveFigure; 2] = [
    CurveFigure {
        name: "curves",
        column: "normalized_return",
        log10: false,
        y_label: "normalized return",
        title: "normalized return (0 random, 1 reference)",
        axes: [CurveAxis::Episodes, CurveAxis::EnvSteps],
    },
    CurveFigure {
        name: "curves-iae",
        column: "iae",
        log10: true,
        y_label: "log10 IAE",
        title: "in-training evaluation IAE, log scale",
        axes: [CurveAxis::EnvSteps, CurveAxis::WallTime],
    },
];

/// One learning-curve figure of a plant: each algorithm's mean over its seeds with the lowest
/// and highest seed as its band, joined on the env steps of the evaluations (the same for every
/// seed); episodes and wall time at an evaluation are the seeds' mean. Whether it was drawn.
fn learning_curves(
    root: &Path,
    plan: &Plan,
    plant: &str,
    out: &Path,
    figure: &CurveFigure,
) -> Result<bool> {
    let mut panels: [Vec<Overlay>; 2] = Default::default();
    for algo in &plan.grid.algos {
        // Per seed: env steps -> y, and env steps -> (episodes, wall seconds).
        let (mut values, mut positions) = (Vec::new(), Vec::new());
        for task in runs(plan, plant, algo) {
            let dir = root.join(&task.dir);
            let (Ok(points), Ok(episodes)) = (
                crate::learn::run::read_curve(&dir, figure.column),
                crate::learn::run::read_curve(&dir, "episodes"),
            ) else {
                continue;
            };
            let y = |v: f64| {
                if figure.log10 {
                    v.max(1e-12).log10()
                } else {
                    v
                }
            };
            values.push(
                points
                    .iter()
                    .map(|p| (p[0] as u64, y(p[2])))
                    .collect::<BTreeMap<_, _>>(),
            );
            positions.push(
                episodes
                    .iter()
                    .map(|p| (p[0] as u64, (p[2], p[1])))
                    .collect::<BTreeMap<_, _>>(),
            );
        }
        let Some((mean, low, high)) = band(&values) else {
            continue;
        };
        for (panel, axis) in panels.iter_mut().zip(figure.axes) {
            let x_of = |steps: f64| -> f64 {
                let at: Vec<(f64, f64)> = positions
                    .iter()
                    .filter_map(|p| p.get(&(steps as u64)).copied())
                    .collect();
                let mean = |f: fn(&(f64, f64)) -> f64| {
                    at.iter().map(f).sum::<f64>() / at.len().max(1) as f64
                };
                match axis {
                    CurveAxis::Episodes => mean(|p| p.0),
                    CurveAxis::EnvSteps => steps,
                    CurveAxis::WallTime => mean(|p| p.1),
                }
            };
            let remap = |c: &Curve| c.iter().map(|&(x, y)| (x_of(x), y)).collect::<Curve>();
            panel.push(Overlay {
                label: algo.clone(),
                points: remap(&mean),
                band: Some((remap(&low), remap(&high))),
            });
        }
    }
    if panels[0].is_empty() {
        return Ok(false);
    }
    let [first, second] = panels;
    let panels = [first, second]
        .into_iter()
        .zip(figure.axes)
        .map(|(curves, axis)| OverlayPanel {
            title: format!("{} against {}", figure.y_label, axis.label()),
            x_label: axis.label().into(),
            y_label: figure.y_label.into(),
            curves,
            references: Vec::new(),
        })
        .collect();
    plot_overlay(
        out,
        &format!("{}-{plant}", figure.name),
        &format!(
            "{plant}: {}, mean over seeds, band lowest to highest seed",
            figure.title
        ),
        panels,
        2,
    )?;
    Ok(true)
}

/// The controllers whose seed-0 evaluation trajectory the figures overlay: every model-based
/// row, and each algorithm's training seed with the lowest IAE. (label, task).
fn shown<'a>(
    plan: &'a Plan,
    plant: &'a str,
    outputs: &BTreeMap<&str, TaskOutputs>,
) -> Vec<(String, &'a Task)> {
    let iae = |t: &Task| {
        outputs
            .get(t.name.as_str())
            .and_then(|o| o.eval.as_ref())
            .map(|e| e.mean.iae)
    };
    let mut shown: Vec<(String, &Task)> = plan
        .tasks
        .iter()
        .filter(|t| t.plant == plant && t.kind == TaskKind::Anchor && iae(t).is_some())
        .map(|t| {
            (
                t.name
                    .trim_start_matches(&format!("anchor-{plant}-"))
                    .to_string(),
                t,
            )
        })
        .collect();
    for algo in &plan.grid.algos {
        let best = runs(plan, plant, algo)
            .filter_map(|t| iae(t).map(|v| (v, t)))
            .min_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((_, task)) = best {
            let seed = match task.kind {
                TaskKind::Run { seed, .. } => seed,
                TaskKind::Anchor => 0,
            };
            shown.push((format!("{algo} (seed {seed})"), task));
        }
    }
    shown
}

/// Figures 3–6: per tracked state against the target, the error norm (linear and log10), the
/// control inputs, every shown controller overlaid (evaluation seed 0).
fn trajectories(
    root: &Path,
    shown: &[(String, &Task)],
    plant: &str,
    out: &Path,
) -> Result<Vec<String>> {
    let mut loaded = Vec::new();
    for (label, task) in shown {
        let path = root.join(&task.dir).join("trajectory.csv");
        let Ok(text) = std::fs::read_to_string(&path) else {
            continue;
        };
        let trajectory = Trajectory::from_csv(&text)
            .map_err(|e| Error::Config(format!("{}: {e}", path.display())))?;
        loaded.push((label.clone(), trajectory));
    }
    let Some((_, first)) = loaded.first() else {
        return Ok(Vec::new());
    };
    let tracked = first.references.first().map_or(0, Vec::len);
    let actions = first.actions.first().map_or(0, Vec::len);
    let over_time = |t: &Trajectory, f: &dyn Fn(usize) -> f64, n: usize| -> Curve {
        (0..n).map(|k| (t.times[k], f(k))).collect()
    };
    let curves = |f: &dyn Fn(&Trajectory, usize) -> f64, actions_only: bool| -> Vec<Overlay> {
        loaded
            .iter()
            .map(|(label, t)| {
                let n = if actions_only {
                    t.actions.len()
                } else {
                    t.times.len()
                };
                Overlay {
                    label: label.clone(),
                    points: over_time(t, &|k| f(t, k), n),
                    band: None,
                }
            })
            .collect()
    };
    let time = "t [s]".to_string();
    let states = (0..tracked)
        .map(|i| OverlayPanel {
            title: format!("x{}", i + 1),
            x_label: time.clone(),
            y_label: format!("x{}", i + 1),
            curves: curves(&|t, k| t.states[k][i], false),
            references: vec![(
                "target".into(),
                over_time(first, &|k| first.references[k][i], first.times.len()),
            )],
        })
        .collect();
    let norm = |t: &Trajectory, k: usize| t.errors[k].iter().map(|e| e * e).sum::<f64>().sqrt();
    let error_panel = |log: bool| OverlayPanel {
        title: String::new(),
        x_label: time.clone(),
        y_label: if log { "log10 |e|_2" } else { "|e|_2" }.into(),
        curves: curves(
            &|t, k| {
                if log {
                    norm(t, k).max(1e-12).log10()
                } else {
                    norm(t, k)
                }
            },
            false,
        ),
        references: Vec::new(),
    };
    let controls = (0..actions)
        .map(|j| OverlayPanel {
            title: format!("u{}", j + 1),
            x_label: time.clone(),
            y_label: format!("u{}", j + 1),
            curves: curves(&|t, k| t.actions[k][j], true),
            references: Vec::new(),
        })
        .collect();
    let seed0 = "evaluation seed 0; each algorithm's best training seed";
    plot_overlay(
        out,
        &format!("states-{plant}"),
        &format!("{plant}: states against the target ({seed0})"),
        states,
        2,
    )?;
    plot_overlay(
        out,
        &format!("error-norm-{plant}"),
        &format!("{plant}: Euclidean error norm ({seed0})"),
        vec![error_panel(false)],
        1,
    )?;
    plot_overlay(
        out,
        &format!("error-norm-log-{plant}"),
        &format!("{plant}: Euclidean error norm, log scale ({seed0})"),
        vec![error_panel(true)],
        1,
    )?;
    plot_overlay(
        out,
        &format!("controls-{plant}"),
        &format!("{plant}: control inputs ({seed0})"),
        controls,
        2,
    )?;
    Ok(["states", "error-norm", "error-norm-log", "controls"]
        .iter()
        .map(|f| format!("{f}-{plant}"))
        .collect())
}

/// `stability.csv`'s (t, mean, low, high, bound) rows.
fn stability_curve(path: &Path) -> Option<[Curve; 4]> {
    let text = std::fs::read_to_string(path).ok()?;
    let mut curves: [Curve; 4] = Default::default();
    for line in text.lines().skip(1) {
        let v: Vec<f64> = line.split(',').filter_map(|c| c.parse().ok()).collect();
        let [t, _, mean, low, high, bound] = v[..] else {
            return None;
        };
        for (curve, y) in curves.iter_mut().zip([mean, low, high, bound]) {
            curve.push((t, y));
        }
    }
    Some(curves)
}

/// The stability figure of a plant: one panel per algorithm (its best seed), E[V(e_t)] with its
/// 95 % band against its bound.
fn stability_figure(
    root: &Path,
    shown: &[(String, &Task)],
    plant: &str,
    out: &Path,
) -> Result<bool> {
    let panels: Vec<OverlayPanel> = shown
        .iter()
        .filter(|(_, t)| matches!(t.kind, TaskKind::Run { .. }))
        .filter_map(|(label, task)| {
            let [mean, low, high, bound] =
                stability_curve(&root.join(&task.dir).join("stability").join("stability.csv"))?;
            Some(OverlayPanel {
                title: label.clone(),
                x_label: "t [s]".into(),
                y_label: "V".into(),
                curves: vec![Overlay {
                    label: "E[V(e_t)], 95 % band".into(),
                    points: mean,
                    band: Some((low, high)),
                }],
                references: vec![("bound".into(), bound)],
            })
        })
        .collect();
    if panels.is_empty() {
        return Ok(false);
    }
    plot_overlay(
        out,
        &format!("stability-{plant}"),
        &format!(
            "{plant}: E[V(e_t)] against V(e0) exp(-alpha t) + beta / alpha, each algorithm's own V"
        ),
        panels,
        2,
    )?;
    Ok(true)
}

/// The report's line on the matmul kernels the runs were trained with: rows of different
/// kernels differ in their last bits, and a run resumed on another kernel is neither's.
fn kernel_line(outputs: &BTreeMap<&str, TaskOutputs>) -> String {
    let mut runs: BTreeMap<String, usize> = BTreeMap::new();
    let mut mixed = Vec::new();
    for (name, output) in outputs {
        match output.kernels.as_slice() {
            [] => {}
            [one] => *runs.entry(one.clone()).or_default() += 1,
            _ => mixed.push(*name),
        }
    }
    if runs.is_empty() && mixed.is_empty() {
        return String::new();
    }
    let mut line = format!(
        "\nMatmul kernels the runs were trained with (gemm picks one at run time; a run repeats bit for bit only on the same): {}.",
        runs.iter()
            .map(|(kernel, n)| format!("{kernel} {n}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    if !mixed.is_empty() {
        line.push_str(&format!(
            " Trained on more than one (resumed on another machine): {}.",
            mixed.join(", ")
        ));
    }
    line.push('\n');
    line
}

/// Writes the tables (`tables/`), the figures (`figures/`), `report.md` and `report.html` of
/// the grid in `root` from what its tasks have written; `command` is the command line that
/// reproduces the grid. Returns the paths written.
pub fn write_report(root: &Path, plan: &Plan, command: &str) -> Result<Vec<String>> {
    // Each task's outputs read once, for the tables and the figures.
    let read: Vec<TaskOutputs> = plan
        .tasks
        .iter()
        .map(|t| TaskOutputs::read(root, t))
        .collect::<Result<_>>()?;
    let plant_tables: Vec<PlantTable> = tables(plan, &read)?;
    let mut written = write_tables(&root.join("tables"), &plant_tables)?;
    let outputs: BTreeMap<&str, TaskOutputs> = plan
        .tasks
        .iter()
        .map(|t| t.name.as_str())
        .zip(read)
        .collect();
    let figures = root.join("figures");
    let done = plan.tasks.iter().filter(|t| t.done(root)).count();
    let mut md = format!(
        "# MTLHRL reproduction: {}\n\nRegenerate with `{command}` (finished runs are skipped, interrupted ones resume). {done} of {} tasks done. Grid (`grid.toml`): plants {:?}, algorithms {:?}, {} training seed(s), budget `{}`, overrides {:?}; {} evaluation seeds per controller, {} stability paths per run.\n",
        plan.grid.plants.join(", "),
        plan.tasks.len(),
        plan.grid.plants,
        plan.grid.algos,
        plan.grid.seeds,
        plan.grid.budget,
        plan.grid.overrides,
        plan.eval_seeds,
        plan.stability_paths,
    );
    md.push_str(&kernel_line(&outputs));
    for table in &plant_tables {
        let plant = table.plant.as_str();
        md.push_str(&format!("\n## {plant}\n\n{}\nAs CSV, JSON and LaTeX: `tables/table-{plant}.{{csv,json,tex}}`.\n", table.markdown()));
        let mut shown_figures = Vec::new();
        for figure in &CURVE_FIGURES {
            if learning_curves(root, plan, plant, &figures, figure)? {
                shown_figures.push(format!("{}-{plant}", figure.name));
            }
        }
        let shown = shown(plan, plant, &outputs);
        shown_figures.extend(trajectories(root, &shown, plant, &figures)?);
        if stability_figure(root, &shown, plant, &figures)? {
            shown_figures.push(format!("stability-{plant}"));
        }
        md.push('\n');
        for name in &shown_figures {
            md.push_str(&format!("![{name}](figures/{name}.png)\n\n"));
            written.extend(
                ["png", "svg"].map(|e| figures.join(format!("{name}.{e}")).display().to_string()),
            );
        }
    }
    md.push_str("\n## Every run's commands\n\nRun in this directory with the `mtlhrl` binary; each training run's effective config (every default filled in) is its `config.toml`, each task's commands and messages its `log.txt`.\n\n");
    for task in &plan.tasks {
        let state = if task.done(root) { "done" } else { "not done" };
        let config = match task.kind {
            TaskKind::Run { .. } => format!("[config]({}/config.toml), ", task.dir),
            TaskKind::Anchor => String::new(),
        };
        md.push_str(&format!(
            "* `{}` ({state}; {config}[log]({}/log.txt)):\n",
            task.name, task.dir
        ));
        for step in &task.steps {
            md.push_str(&format!("  * `mtlhrl {}`", step.args.join(" ")));
            if step.stdout {
                md.push_str(&format!(
                    " `> {}`",
                    step.output.as_deref().unwrap_or_default()
                ));
            }
            md.push('\n');
        }
    }
    let md_path = root.join("report.md");
    std::fs::write(&md_path, &md).map_err(io_at(&md_path))?;
    let html_path = root.join("report.html");
    std::fs::write(&html_path, html(&md, &figures)).map_err(io_at(&html_path))?;
    written.extend([md_path, html_path].map(|p| p.display().to_string()));
    Ok(written)
}

/// The report as one HTML file: the Markdown rendered, each figure's SVG inlined in place of
/// its PNG, so it needs no other file.
fn html(md: &str, figures: &Path) -> String {
    use pulldown_cmark::{Event, Options, Parser, Tag, TagEnd};
    let mut inlined = Vec::new();
    let mut in_image = false;
    for event in Parser::new_ext(md, Options::ENABLE_TABLES) {
        match event {
            Event::Start(Tag::Image { dest_url, .. }) => {
                let name = Path::new(dest_url.as_ref()).with_extension("svg");
                let svg = name
                    .file_name()
                    .and_then(|f| std::fs::read_to_string(figures.join(f)).ok())
                    .unwrap_or_else(|| format!("<p>missing figure {}</p>", name.display()));
                inlined.push(Event::Html(
                    format!("<div class=\"figure\">{svg}</div>").into(),
                ));
                in_image = true;
            }
            Event::End(TagEnd::Image) => in_image = false,
            _ if in_image => {}
            other => inlined.push(other),
        }
    }
    let mut body = String::new();
    pulldown_cmark::html::push_html(&mut body, inlined.into_iter());
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>MTLHRL reproduction</title><style>body{{font-family:sans-serif;max-width:1200px;margin:auto}}table{{border-collapse:collapse;font-size:13px}}td,th{{border:1px solid #bbb;padding:3px 6px}}.figure svg{{max-width:100%;height:auto}}</style></head><body>\n{body}</body></html>\n"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_band_joins_seeds_on_the_x_they_share() {
        let a: BTreeMap<u64, f64> = [(10, 1.0), (20, 2.0), (30, 5.0)].into();
        let b: BTreeMap<u64, f64> = [(10, 3.0), (20, 4.0)].into();
        let (mean, low, high) = band(&[a, b]).unwrap();
        assert_eq!(mean, vec![(10.0, 2.0), (20.0, 3.0)]);
        assert_eq!(low, vec![(10.0, 1.0), (20.0, 2.0)]);
        assert_eq!(high, vec![(10.0, 3.0), (20.0, 4.0)]);
        assert!(band(&[]).is_none());
    }

    #[test]
    fn the_kernel_line_counts_runs_per_kernel_and_names_the_mixed_ones() {
        let with = |kernels: &[&str]| TaskOutputs {
            eval: None,
            stability: None,
            trained: None,
            kernels: kernels.iter().map(|k| k.to_string()).collect(),
        };
        let outputs: BTreeMap<&str, TaskOutputs> = [
            ("sac-s0", with(&["avx2"])),
            ("sac-s1", with(&["avx2"])),
            ("ppo-s0", with(&["avx512"])),
            ("ppo-s1", with(&["avx2", "avx512"])),
            ("anchor", with(&[])),
        ]
        .into();
        let line = kernel_line(&outputs);
        assert!(line.contains("): avx2 2, avx512 1."), "{line}");
        assert!(line.contains("another machine): ppo-s1."), "{line}");
        // Checkpoints without the record: no line.
        assert_eq!(kernel_line(&[("anchor", with(&[]))].into()), "");
    }
}
