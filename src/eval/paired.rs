//! Two controllers compared on the same evaluation seeds. A seed fixes the initial state and
//! every noise stream, and the plants draw their streams whatever the actions, so the two
//! episodes of a seed share their noise: the per-seed difference of an index cancels most of
//! the spread over seeds that hides a small gain (on the arm, 0.11 for one controller's IAE,
//! 0.01-0.02 for a learned controller's difference from its warm start).

use std::collections::BTreeMap;

use serde::Serialize;

use crate::control::Controller;
use crate::error::{Error, Result};
use crate::eval::metrics::Metrics;
use crate::eval::protocol::{EvalConfig, EvalReport, evaluate, mean_std};
use crate::plant::Plant;

/// Standard errors a mean difference must clear to count as below or above 0. (With 20 seeds,
/// Student's t at 19 degrees of freedom puts a two-sided 5 % test at 2.09: "2 standard errors"
/// is a rule of thumb, and every report says which.)
pub const SIGNIFICANT: f64 = 2.0;

/// Where a mean difference lies against 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// More than [`SIGNIFICANT`] standard errors below 0.
    Below,
    /// More than [`SIGNIFICANT`] standard errors above 0.
    Above,
    /// Within them.
    Within,
}

/// The mean over seeds of one index's difference, with its standard error.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Difference {
    /// Mean of the per-seed differences.
    pub mean: f64,
    /// Their sample deviation over the square root of their number.
    pub standard_error: f64,
    /// Seeds both sides hold.
    pub seeds: usize,
    /// Where the mean lies against 0.
    pub verdict: Verdict,
}

impl Difference {
    /// `ours - theirs` over the seeds both hold, matched by seed; `None` with fewer than two.
    pub fn of(
        ours: impl IntoIterator<Item = (u64, f64)>,
        theirs: impl IntoIterator<Item = (u64, f64)>,
    ) -> Option<Self> {
        let theirs: BTreeMap<u64, f64> = theirs.into_iter().collect();
        let differences: Vec<f64> = ours
            .into_iter()
            .filter_map(|(seed, value)| Some(value - theirs.get(&seed)?))
            .collect();
        if differences.len() < 2 {
            return None;
        }
        let (mean, std) = mean_std(&differences);
        let standard_error = std / (differences.len() as f64).sqrt();
        let verdict = if mean < -SIGNIFICANT * standard_error {
            Verdict::Below
        } else if mean > SIGNIFICANT * standard_error {
            Verdict::Above
        } else {
            Verdict::Within
        };
        Some(Self {
            mean,
            standard_error,
            seeds: differences.len(),
            verdict,
        })
    }
}

/// One evaluation's IAE, ISE and energy minus another's on the same seeds (`mtlhrl eval
/// --against`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PairedComparison {
    /// The controller compared with.
    pub against: String,
    /// IAE difference.
    pub iae: Difference,
    /// ISE difference.
    pub ise: Difference,
    /// Control energy difference.
    pub energy: Difference,
}

impl PairedComparison {
    /// `report` minus `against`, seed by seed. Both must be of one plant and hold the same
    /// seeds, at least two.
    pub fn of(report: &EvalReport, against: &EvalReport) -> Result<Self> {
        if report.plant != against.plant || report.seeds != against.seeds {
            return Err(Error::Config(format!(
                "a paired comparison needs one plant and the same seeds: {} on {:?} against {} on {:?}",
                report.plant, report.seeds, against.plant, against.seeds
            )));
        }
        let difference = |index: fn(&Metrics) -> f64| {
            let values = |r: &EvalReport| -> Vec<(u64, f64)> {
                r.per_seed
                    .iter()
                    .map(|s| (s.seed, index(&s.metrics)))
                    .collect()
            };
            Difference::of(values(report), values(against))
                .ok_or_else(|| Error::Config("a paired comparison needs two seeds or more".into()))
        };
        Ok(Self {
            against: against.controller.clone(),
            iae: difference(|m| m.iae)?,
            ise: difference(|m| m.ise)?,
            energy: difference(|m| m.energy)?,
        })
    }

    /// Evaluates `controller` (named `name`) on `plant` over `config`'s seeds and returns
    /// `report` minus it: what `mtlhrl eval --against` and the service's `against` run.
    pub fn against(
        report: &EvalReport,
        plant: &mut dyn Plant,
        controller: &mut dyn Controller,
        name: &str,
        config: &EvalConfig,
    ) -> Result<Self> {
        let (theirs, _) = evaluate(plant, controller, name, config)?;
        Self::of(report, &theirs)
    }

    /// Refuses a comparison over fewer than two seeds, before anything runs.
    pub fn check_seeds(seeds: usize) -> Result<()> {
        if seeds < 2 {
            return Err(Error::Config(format!(
                "a paired comparison (against) needs 2 seeds or more, not {seeds}"
            )));
        }
        Ok(())
    }

    /// One line per index for the terminal table.
    pub fn table(&self) -> String {
        let verdict = |d: &Difference| match d.verdict {
            Verdict::Below => "below",
            Verdict::Above => "above",
            Verdict::Within => "within 2 SE of 0",
        };
        let mut out = format!(
            "minus {} on the same {} seeds (mean ± standard error):\n",
            self.against, self.iae.seeds
        );
        for (name, d) in [
            ("IAE", &self.iae),
            ("ISE", &self.ise),
            ("energy", &self.energy),
        ] {
            out.push_str(&format!(
                "{name:>8} {:+.6} ± {:.6}  {}\n",
                d.mean,
                d.standard_error,
                verdict(d)
            ));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_small_gain_on_every_seed_is_told_apart_from_the_spread_over_seeds() {
        // The reference spreads by ~1 over seeds; ours is 0.01 below it on every seed (± 0.002):
        // unpaired, the gain is a hundredth of the spread, paired it is clearly below.
        let theirs: Vec<(u64, f64)> = (0..20).map(|k| (k, 3.0 + (k as f64 * 1.7).sin())).collect();
        let wobble = |k: u64| 0.002 * (k as f64 * 2.3).cos();
        let ours: Vec<(u64, f64)> = theirs
            .iter()
            .map(|&(k, v)| (k, v - 0.01 + wobble(k)))
            .collect();
        let d = Difference::of(ours.clone(), theirs.clone()).unwrap();
        let mean_wobble = (0..20).map(wobble).sum::<f64>() / 20.0;
        assert!((d.mean - (mean_wobble - 0.01)).abs() < 1e-12, "{d:?}");
        assert!(d.standard_error > 1e-4 && d.standard_error < 1e-3, "{d:?}");
        assert_eq!((d.seeds, d.verdict), (20, Verdict::Below));
        // Seeds are matched by number: reversed, with one seed the other lacks, the same figure.
        let mut shuffled: Vec<(u64, f64)> = ours.iter().rev().copied().collect();
        shuffled.push((99, 50.0));
        assert_eq!(Difference::of(shuffled, theirs.clone()).unwrap(), d);
        // The same shifts around 0: within; a constant offset: above with no spread at all.
        let around: Vec<(u64, f64)> = theirs.iter().map(|&(k, v)| (k, v + wobble(k))).collect();
        assert_eq!(
            Difference::of(around, theirs.clone()).unwrap().verdict,
            Verdict::Within
        );
        let offset: Vec<(u64, f64)> = theirs.iter().map(|&(k, v)| (k, v + 0.5)).collect();
        let above = Difference::of(offset, theirs.clone()).unwrap();
        assert_eq!(above.verdict, Verdict::Above);
        assert!(above.standard_error < 1e-12);
        // Fewer than two common seeds: no figure.
        assert!(Difference::of([(40, 1.0), (41, 2.0)], theirs.clone()).is_none());
        assert!(Difference::of([(0, 1.0)], theirs).is_none());
    }
}
