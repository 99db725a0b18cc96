//! Figures like the paper's (plotters, PNG and SVG): each state against its reference, the
//! Euclidean error norm over seeds, and the control signals. Text uses the DejaVu Sans font
//! compiled into the binary, so a bare machine without system fonts still draws labels.

use crate::error::io_on;
use std::path::Path;
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::{Error, Result};
use crate::eval::metrics::Trajectory;

/// One line of a panel.
struct Line {
    points: Vec<(f64, f64)>,
    color: RGBAColor,
    width: u32,
    dashed: bool,
    label: Option<String>,
}

/// One subplot.
struct Panel {
    title: String,
    x_label: String,
    y_label: String,
    lines: Vec<Line>,
}

/// The x axis of the figures over an episode.
const TIME: &str = "t [s]";

static FONT: Once = Once::new();

fn register_font() {
    FONT.call_once(|| {
        // The bytes are a valid TrueType file shipped by the dejavu crate.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
    });
}

fn output_error<E: std::fmt::Debug>(e: E) -> Error {
    Error::Io(format!("{e:?}"))
}

fn draw_panels<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    title: &str,
    panels: &[Panel],
    columns: usize,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(output_error)?;
    let root = root
        .titled(title, ("sans-serif", 26))
        .map_err(output_error)?;
    let rows = panels.len().div_ceil(columns);
    let areas = root.split_evenly((rows, columns));
    for (panel, area) in panels.iter().zip(areas) {
        let points = panel.lines.iter().flat_map(|l| l.points.iter());
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for (x, y) in points {
            (x0, x1, y0, y1) = (x0.min(*x), x1.max(*x), y0.min(*y), y1.max(*y));
        }
        if x0 > x1 {
            continue;
        }
        let pad = ((y1 - y0) * 0.05).max(1e-6);
        let mut chart = ChartBuilder::on(&area)
            .caption(&panel.title, ("sans-serif", 18))
            .margin(8)
            .margin_right(24)
            .x_label_area_size(32)
            .y_label_area_size(56)
            .build_cartesian_2d(x0..x1.max(x0 + 1e-9), (y0 - pad)..(y1 + pad))
            .map_err(output_error)?;
        chart
            .configure_mesh()
            .x_desc(&panel.x_label)
            .y_desc(&panel.y_label)
            .x_label_formatter(&|x| tick(*x))
            .y_label_formatter(&|y| tick(*y))
            .label_style(("sans-serif", 13))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(output_error)?;
        let mut labelled = false;
        for line in &panel.lines {
            let style = ShapeStyle {
                color: line.color,
                filled: false,
                stroke_width: line.width,
            };
            // A line of one point draws nothing: a single evaluation (a short run's learning
            // curve) shows as a dot.
            let drawn = if line.points.len() == 1 {
                chart.draw_series(
                    line.points
                        .iter()
                        .map(|&point| Circle::new(point, 3, style.filled())),
                )
            } else if line.dashed {
                chart.draw_series(DashedLineSeries::new(
                    line.points.iter().copied(),
                    6,
                    4,
                    style,
                ))
            } else {
                chart.draw_series(LineSeries::new(line.points.iter().copied(), style))
            }
            .map_err(output_error)?;
            if let Some(label) = &line.label {
                labelled = true;
                drawn
                    .label(label)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], style));
            }
        }
        if labelled {
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .label_font(("sans-serif", 13))
                .draw()
                .map_err(output_error)?;
        }
    }
    root.present().map_err(output_error)
}

/// Draws `panels` into `dir/name.png` and `dir/name.svg`.
fn render(dir: &Path, name: &str, title: &str, panels: &[Panel], columns: usize) -> Result<()> {
    register_font();
    let rows = panels.len().div_ceil(columns) as u32;
    let size = if panels.len() == 1 {
        (900, 520)
    } else {
        (560 * columns as u32, 60 + 260 * rows)
    };
    let png = dir.join(format!("{name}.png"));
    let svg = dir.join(format!("{name}.svg"));
    draw_panels(
        BitMapBackend::new(&png, size).into_drawing_area(),
        title,
        panels,
        columns,
    )?;
    draw_panels(
        SVGBackend::new(&svg, size).into_drawing_area(),
        title,
        panels,
        columns,
    )
}

/// An axis label: whole numbers without a fraction ("50000", not "50000.0"), others with up
/// to four significant decimals.
fn tick(v: f64) -> String {
    if v == v.round() && v.abs() < 1e15 {
        format!("{v:.0}")
    } else {
        let text = format!("{v:.4}");
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

fn series(times: &[f64], values: impl Iterator<Item = f64>) -> Vec<(f64, f64)> {
    times.iter().copied().zip(values).collect()
}

fn solid(points: Vec<(f64, f64)>, color: RGBAColor, width: u32, label: Option<String>) -> Line {
    Line {
        points,
        color,
        width,
        dashed: false,
        label,
    }
}

/// Writes `states`, `error_norm` and `controls` figures (PNG and SVG) into `dir` for the
/// trajectories of one controller: the first trajectory in the state and control panels, all of
/// them in the error-norm panel. Returns the paths written.
pub fn plot_evaluation(
    dir: &Path,
    plant: &str,
    controller: &str,
    trajectories: &[Trajectory],
) -> Result<Vec<String>> {
    let first = trajectories
        .first()
        .ok_or_else(|| Error::Io("nothing to plot".into()))?;
    std::fs::create_dir_all(dir)
        .map_err(|e| io_on(format!("cannot create {}", dir.display()), e))?;
    let blue = BLUE.to_rgba();
    let red = RED.to_rgba();
    // One panel per tracked component (the arm's joint positions, the 8-D plant's states).
    let tracked = first.references.first().map_or(0, Vec::len);
    let states: Vec<Panel> = (0..tracked)
        .map(|i| Panel {
            title: format!("x{} (seed {})", i + 1, 0),
            x_label: TIME.into(),
            y_label: format!("x{}", i + 1),
            lines: vec![
                solid(
                    series(&first.times, first.states.iter().map(|x| x[i])),
                    blue,
                    2,
                    Some(format!("x{} under {controller}", i + 1)),
                ),
                Line {
                    points: series(&first.times, first.references.iter().map(|r| r[i])),
                    color: red,
                    width: 2,
                    dashed: true,
                    label: Some("target".into()),
                },
            ],
        })
        .collect();
    render(
        dir,
        "states",
        &format!("{plant}: states under {controller}"),
        &states,
        2,
    )?;

    let norm = |e: &Vec<f64>| e.iter().map(|v| v * v).sum::<f64>().sqrt();
    let mut lines: Vec<Line> = trajectories
        .iter()
        .skip(1)
        .map(|t| {
            solid(
                series(&t.times, t.errors.iter().map(norm)),
                BLACK.mix(0.2),
                1,
                None,
            )
        })
        .collect();
    lines.push(solid(
        series(&first.times, first.errors.iter().map(norm)),
        blue,
        2,
        Some(format!("{controller}, seed 0")),
    ));
    let title = format!(
        "Euclidean error norm |e(t)|_2 over {} seeds",
        trajectories.len()
    );
    render(
        dir,
        "error_norm",
        &title,
        &[Panel {
            title: String::new(),
            x_label: TIME.into(),
            y_label: "|e|_2".into(),
            lines,
        }],
        1,
    )?;

    let action_dim = first.actions.first().map_or(0, Vec::len);
    let controls: Vec<Panel> = (0..action_dim)
        .map(|i| Panel {
            title: format!("u{} (seed 0)", i + 1),
            x_label: TIME.into(),
            y_label: format!("u{}", i + 1),
            lines: vec![solid(
                series(&first.times, first.actions.iter().map(|u| u[i])),
                blue,
                2,
                None,
            )],
        })
        .collect();
    render(
        dir,
        "controls",
        &format!("{plant}: control signals of {controller}"),
        &controls,
        2,
    )?;
    Ok(["states", "error_norm", "controls"]
        .iter()
        .flat_map(|n| {
            ["png", "svg"].map(|ext| dir.join(format!("{n}.{ext}")).display().to_string())
        })
        .collect())
}

/// A curve's (x, y) points.
pub type Curve = Vec<(f64, f64)>;

/// Writes `dir/name.png` and `.svg`: a mean curve with its band (dashed) against a bound.
pub fn plot_band(
    dir: &Path,
    name: &str,
    title: &str,
    y_label: &str,
    (mean, low, high): (Curve, Curve, Curve),
    bound: Curve,
) -> Result<()> {
    let (blue, red) = (BLUE.to_rgba(), RED.to_rgba());
    let dashed = |points, color, width, label: Option<&str>| Line {
        points,
        color,
        width,
        dashed: true,
        label: label.map(String::from),
    };
    // One panel: its caption carries the title (the figure's own title would repeat it).
    let panel = Panel {
        title: title.into(),
        x_label: TIME.into(),
        y_label: y_label.into(),
        lines: vec![
            solid(mean, blue, 2, Some("mean over paths".into())),
            dashed(low, blue.mix(0.5), 1, Some("95 % band")),
            dashed(high, blue.mix(0.5), 1, None),
            dashed(bound, red, 2, Some("V(e0) exp(-alpha t) + beta / alpha")),
        ],
    };
    render(dir, name, "", &[panel], 1)
}

/// One run's learning curve: its label and (env steps, wall seconds, y) per evaluation.
pub type LearningCurve = (String, Vec<[f64; 3]>);

/// The curves with log10 of their values, for a figure whose runs differ by orders of
/// magnitude; an error names the first run and env step whose value has no logarithm.
pub fn log10_curves(runs: &[LearningCurve]) -> Result<Vec<LearningCurve>> {
    runs.iter()
        .map(|(label, points)| {
            let points = points
                .iter()
                .map(|&[steps, seconds, y]| {
                    if y > 0.0 && y.is_finite() {
                        Ok([steps, seconds, y.log10()])
                    } else {
                        Err(Error::Config(format!(
                            "a log scale needs positive values: {label} has {y} at env step {steps}"
                        )))
                    }
                })
                .collect::<Result<Vec<_>>>()?;
            Ok((label.clone(), points))
        })
        .collect()
}

/// Writes `dir/name.png` and `.svg`: every run's `y_label` against env steps (sample
/// efficiency) and, beside it, against wall time, one colour per run.
pub fn plot_learning_curves(
    dir: &Path,
    name: &str,
    y_label: &str,
    runs: &[LearningCurve],
) -> Result<()> {
    std::fs::create_dir_all(dir)
        .map_err(|e| io_on(format!("cannot create {}", dir.display()), e))?;
    let panel = |x: usize, x_label: &str| Panel {
        title: format!("{y_label} against {x_label}"),
        x_label: x_label.into(),
        y_label: y_label.into(),
        lines: runs
            .iter()
            .enumerate()
            .map(|(i, (label, points))| {
                solid(
                    points.iter().map(|p| (p[x], p[2])).collect(),
                    Palette99::pick(i).to_rgba(),
                    2,
                    Some(label.clone()),
                )
            })
            .collect(),
    };
    render(
        dir,
        name,
        "",
        &[panel(0, "env steps"), panel(1, "wall time [s]")],
        2,
    )
}

/// One controller's (or run's) curve in an overlay panel, with an optional band.
pub struct Overlay {
    /// Its legend entry.
    pub label: String,
    /// Its (x, y) points.
    pub points: Curve,
    /// Lower and upper edges of its band (drawn dashed in its colour, lighter).
    pub band: Option<(Curve, Curve)>,
}

/// One panel of an overlay figure: a curve per controller in the same colour in every panel,
/// and optional dashed black lines (targets, bounds).
pub struct OverlayPanel {
    /// Its caption.
    pub title: String,
    /// The x axis' label.
    pub x_label: String,
    /// The y axis' label.
    pub y_label: String,
    /// The curves; the k-th takes the k-th colour.
    pub curves: Vec<Overlay>,
    /// Dashed black lines with their legend entries.
    pub references: Vec<(String, Curve)>,
}

/// Writes `dir/name.png` and `.svg`: `panels` in `columns` columns under `title`, each curve in
/// its index's colour, its band dashed and lighter, the references dashed black; the legend in
/// the first panel.
pub fn plot_overlay(
    dir: &Path,
    name: &str,
    title: &str,
    panels: Vec<OverlayPanel>,
    columns: usize,
) -> Result<()> {
    std::fs::create_dir_all(dir)
        .map_err(|e| io_on(format!("cannot create {}", dir.display()), e))?;
    let dashed = |points, color, width, label| Line {
        points,
        color,
        width,
        dashed: true,
        label,
    };
    // Colours mean the same in every panel, so the first panel's legend says it for all.
    let panels: Vec<Panel> = panels
        .into_iter()
        .enumerate()
        .map(|(p, panel)| {
            let legend = |label: String| (p == 0).then_some(label);
            let mut lines = Vec::new();
            for (k, curve) in panel.curves.into_iter().enumerate() {
                let color = Palette99::pick(k).to_rgba();
                if let Some((low, high)) = curve.band {
                    lines.push(dashed(low, color.mix(0.45), 1, None));
                    lines.push(dashed(high, color.mix(0.45), 1, None));
                }
                lines.push(solid(curve.points, color, 2, legend(curve.label)));
            }
            for (label, points) in panel.references {
                lines.push(dashed(points, BLACK.to_rgba(), 2, legend(label)));
            }
            Panel {
                title: panel.title,
                x_label: panel.x_label,
                y_label: panel.y_label,
                lines,
            }
        })
        .collect();
    render(dir, name, title, &panels, columns.max(1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_drop_a_whole_number_fraction_and_keep_others() {
        assert_eq!(tick(50000.0), "50000");
        assert_eq!(tick(-3.0), "-3");
        assert_eq!(tick(0.25), "0.25");
        assert_eq!(tick(2.5e-5), "0");
        assert_eq!(tick(1.23456), "1.2346");
    }

    #[test]
    fn a_log_scale_takes_log10_and_refuses_what_has_none() {
        let run = |y: f64| ("run".to_string(), vec![[10.0, 1.0, 100.0], [20.0, 2.0, y]]);
        let scaled = log10_curves(&[run(0.01)]).unwrap();
        assert_eq!(scaled[0].1, vec![[10.0, 1.0, 2.0], [20.0, 2.0, -2.0]]);
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let err = log10_curves(&[run(bad)]).unwrap_err().to_string();
            assert!(err.contains("run") && err.contains("env step 20"), "{err}");
        }
    }
}
