//! Evaluation reports as a terminal table, JSON, or CSV.

use std::fmt::Write;

use serde::Serialize;

use crate::eval::prediction::OuPrediction;
use crate::eval::protocol::{EvalReport, Summary};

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
    /// The effective config.
    pub config: &'a toml::Table,
}

fn opt(v: Option<f64>) -> String {
    v.map_or_else(|| "-".into(), |v| format!("{v:.3}"))
}

/// A human-readable table: one row per seed, then mean and std.
pub fn table(report: &EvalReport, prediction: Option<&OuPrediction>) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "plant {}  controller {}  seeds {}",
        report.plant,
        report.controller,
        report.seeds.len()
    );
    let _ = writeln!(
        out,
        "{:>6} {:>10} {:>10} {:>12} {:>8} {:>8} {:>8} {:>11} {:>8}",
        "seed", "IAE", "ISE", "energy", "peak|u|", "settle", "steady", "return", "diverged"
    );
    for r in &report.per_seed {
        let m = &r.metrics;
        let _ = writeln!(
            out,
            "{:>6} {:>10.4} {:>10.4} {:>12.2} {:>8.2} {:>8} {:>8.4} {:>11.4} {:>8}",
            r.seed,
            m.iae,
            m.ise,
            m.energy,
            m.peak_u,
            opt(m.settling_time),
            m.steady_error,
            m.episode_return,
            m.diverged
        );
    }
    let row = |out: &mut String, name: &str, s: &Summary| {
        let _ = writeln!(
            out,
            "{:>6} {:>10.4} {:>10.4} {:>12.2} {:>8.2} {:>8} {:>8.4} {:>11.4}",
            name,
            s.iae,
            s.ise,
            s.energy,
            s.peak_u,
            opt(s.settling_time),
            s.steady_error,
            s.episode_return
        );
    };
    row(&mut out, "mean", &report.mean);
    row(&mut out, "std", &report.std);
    let _ = writeln!(
        out,
        "diverged {}  never settled {}",
        report.diverged, report.unsettled
    );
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

/// CSV: a header, one row per seed, then rows `mean` and `std`.
pub fn csv(report: &EvalReport) -> String {
    let mut out =
        String::from("seed,iae,ise,energy,peak_u,settling_time,steady_error,return,diverged\n");
    let num = |v: Option<f64>| v.map_or_else(String::new, |v| v.to_string());
    for r in &report.per_seed {
        let m = &r.metrics;
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{}",
            r.seed,
            m.iae,
            m.ise,
            m.energy,
            m.peak_u,
            num(m.settling_time),
            m.steady_error,
            m.episode_return,
            m.diverged
        );
    }
    for (name, s) in [("mean", &report.mean), ("std", &report.std)] {
        let _ = writeln!(
            out,
            "{name},{},{},{},{},{},{},{},",
            s.iae,
            s.ise,
            s.energy,
            s.peak_u,
            num(s.settling_time),
            s.steady_error,
            s.episode_return
        );
    }
    out
}
