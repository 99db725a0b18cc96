//! Step-size schedules. `Blocks` is the paper's two-timescale form a0 / (1 + k / K)^p with k
//! counted in blocks of K updates (DESIGN §5: taken per update, the paper's rates vanish within
//! a few thousand updates).

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// A learning-rate schedule over updates.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Schedule {
    /// The same rate throughout.
    Constant {
        /// The rate.
        rate: f64,
    },
    /// Linear from `start` to `end` over `updates`, then `end`.
    Linear {
        /// Rate at update 0.
        start: f64,
        /// Final rate.
        end: f64,
        /// Updates to get there.
        updates: u64,
    },
    /// `initial / (1 + k / block)^power`.
    Blocks {
        /// a0.
        initial: f64,
        /// Updates per block K.
        block: u64,
        /// The exponent p.
        power: f64,
    },
}

impl Schedule {
    /// The rate at update `k`.
    pub fn at(&self, k: u64) -> f64 {
        match *self {
            Self::Constant { rate } => rate,
            Self::Linear {
                start,
                end,
                updates,
            } => {
                let f = (k as f64 / updates.max(1) as f64).min(1.0);
                start + (end - start) * f
            }
            Self::Blocks {
                initial,
                block,
                power,
            } => initial / (1.0 + (k / block.max(1)) as f64).powf(power),
        }
    }

    /// Checks the parameters.
    pub fn validate(&self, what: &str) -> Result<()> {
        let positive = |v: f64| v.is_finite() && v > 0.0;
        let ok = match *self {
            Self::Constant { rate } => positive(rate),
            Self::Linear { start, end, .. } => positive(start) && end.is_finite() && end >= 0.0,
            Self::Blocks {
                initial,
                block,
                power,
            } => positive(initial) && block > 0 && power.is_finite() && power >= 0.0,
        };
        if ok {
            Ok(())
        } else {
            Err(Error::Config(format!(
                "{what}: rates must be positive and finite, blocks >= 1"
            )))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schedules_take_their_documented_values() {
        let blocks = Schedule::Blocks {
            initial: 1e-3,
            block: 1000,
            power: 0.8,
        };
        assert_eq!(blocks.at(999), 1e-3);
        assert!((blocks.at(1000) - 1e-3 / 2f64.powf(0.8)).abs() < 1e-18);
        let linear = Schedule::Linear {
            start: 1.0,
            end: 0.0,
            updates: 4,
        };
        assert_eq!([linear.at(0), linear.at(2), linear.at(8)], [1.0, 0.5, 0.0]);
        assert!(
            Schedule::Constant { rate: f64::NAN }
                .validate("lr")
                .is_err()
        );
    }
}
