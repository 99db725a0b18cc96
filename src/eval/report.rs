//! Evaluation reports as a terminal table, JSON, or CSV.

use std::fmt::Write;

use serde::Serialize;

use crate::eval::metrics::Metrics;
use crate::eval::paired::PairedComparison;
use crate::eval::prediction::OuPrediction;
use crate::eval::protocol::EvalReport;

/// What `mtlhrl eval --format json` prints: the report, the OU prediction when asked for, and
/// the effective config of the run.
#[derive(Serialize)]
pub struct EvalOutput<'a> {
    /// The protocol's report.
    #[serde(flatten)]
    pub report: &'a EvalReport,
    /// The analytic prediction (reference controller, `--predict`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub prediction: Option<&'a OuPrediction>,
    /// The indices minus another controller's on the same seeds (`--against`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub paired: Option<&'a PairedComparison>,
    /// The effective config.
    pub config: &'a toml::Table,
}

/// The rows of a report: each seed (`DRAW/SEED` on fixed draws) with its divergence flag, then
/// `mean` and `std`.
fn rows(report: &EvalReport) -> Vec<(String, &Metrics, Option<bool>)> {
    let seeds = report.per_seed.iter().map(|r| {
        let name = match r.draw {
            Some(draw) => format!("{draw}/{}", r.seed),
            None => r.seed.to_string(),
        };
        (name, &r.metrics, Some(r.diverged))
    });
    let summary =
        [("mean", &report.mean), ("std", &report.std)].map(|(n, m)| (n.to_string(), m, None));
    seeds.chain(summary).collect()
}

/// A human-readable table: one row per seed, then mean and std.
pub fn table(report: &EvalReport, prediction: Option<&OuPrediction>) -> String {
    let opt = |v: Option<f64>| v.map_or_else(|| "-".into(), |v| format!("{v:.3}"));
    let mut out = format!(
        "plant {}  controller {}  seeds {}\n{:>6} {:>10} {:>10} {:>12} {:>8} {:>8} {:>8} {:>11} {:>8}\n",
        report.plant,
        report.controller,
        report.seeds.len(),
        "seed",
        "IAE",
        "ISE",
        "energy",
        "peak|u|",
        "settle",
        "steady",
        "return",
        "diverged"
    );
    for (name, m, diverged) in rows(report) {
        let _ = writeln!(
            out,
            "{name:>6} {:>10.4} {:>10.4} {:>12.2} {:>8.2} {:>8} {:>8.4} {:>11.4} {:>8}",
            m.iae,
            m.ise,
            m.energy,
            m.peak_u,
            opt(m.settling_time),
            m.steady_error,
            m.episode_return,
            diverged.map_or_else(String::new, |d| d.to_string())
        );
    }
    let _ = writeln!(
        out,
        "diverged {}  never settled {}",
        report.diverged, report.unsettled
    );
    for d in &report.per_draw {
        let parameters = d.parameters.iter().flatten().map(|(name, values)| {
            let values: Vec<String> = values.iter().map(|v| format!("{v:.4}")).collect();
            format!("{name} [{}]", values.join(", "))
        });
        let _ = writeln!(
            out,
            "draw {}: IAE {:.4}  ISE {:.4}  diverged {}{}  {}",
            d.draw,
            d.iae,
            d.ise,
            d.diverged,
            if report.worst_draw == Some(d.draw) {
                "  (worst)"
            } else {
                ""
            },
            parameters.collect::<Vec<_>>().join("; ")
        );
    }
    for r in &report.per_seed {
        if let Some(c) = &r.contacts {
            let _ = writeln!(
                out,
                "seed {}: min clearance {:.4} m ({} - {}), {:.2} s in contact",
                r.seed, c.min_clearance, c.between[0], c.between[1], c.contact_time
            );
        }
    }
    if let Some(p) = prediction {
        let _ = writeln!(out, "OU prediction: IAE {:.4}  ISE {:.4}", p.iae, p.ise);
        let stds: Vec<String> = p.stationary_std.iter().map(|s| format!("{s:.4}")).collect();
        let _ = writeln!(
            out,
            "stationary std per error component: [{}]",
            stds.join(", ")
        );
    }
    out
}

/// CSV: a header, one row per seed, then rows `mean` and `std` (empty `diverged`).
pub fn csv(report: &EvalReport) -> String {
    let mut out =
        String::from("seed,iae,ise,energy,peak_u,settling_time,steady_error,return,diverged\n");
    let num = |v: Option<f64>| v.map_or_else(String::new, |v| v.to_string());
    for (name, m, diverged) in rows(report) {
        let _ = writeln!(
            out,
            "{name},{},{},{},{},{},{},{},{}",
            m.iae,
            m.ise,
            m.energy,
            m.peak_u,
            num(m.settling_time),
            m.steady_error,
            m.episode_return,
            diverged.map_or_else(String::new, |d| d.to_string())
        );
    }
    out
}
