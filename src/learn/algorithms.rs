//! The algorithms `mtlhrl train --algo` knows, one line each: an algorithm's file defines its
//! entry (`sac::SAC`, ...), and this table makes it reachable by name from the command line,
//! the API and checkpoints (as `plant::PLANTS` does the plants).

use crate::error::{Error, Result};
use crate::learn::agent::Algo;
use crate::learn::{ddpg, mtlhrl, ppo, sac};

/// Every algorithm, in the order the command line and reports list them.
pub const ALGORITHMS: &[Algo] = &[
    sac::SAC,
    ddpg::DDPG,
    ppo::PPO,
    mtlhrl::MTLHRL,
    mtlhrl::STLHRL,
    mtlhrl::NO_HIERARCHY,
    mtlhrl::NO_LYAPUNOV,
    mtlhrl::NO_MULTISCALE,
];

/// The algorithm called `name`; an error listing the names when none is.
pub fn named(name: &str) -> Result<Algo> {
    find(name).ok_or_else(|| {
        Error::Config(format!(
            "unknown algorithm '{name}'; the algorithms are: {}",
            names().join(", ")
        ))
    })
}

/// The algorithm called `name` or, as checkpoints written before the names were the entries'
/// spelled them, with `_` for `-` (`mtlhrl_no_hierarchy`).
fn find(name: &str) -> Option<Algo> {
    ALGORITHMS
        .iter()
        .copied()
        .find(|a| a.name() == name || a.name().replace('-', "_") == name)
}

/// The algorithms' names.
pub fn names() -> Vec<&'static str> {
    ALGORITHMS.iter().map(|a| a.name()).collect()
}

/// Whether `name` is an algorithm's config section (`[sac]`, `[mtlhrl]`, ...).
pub fn is_section(name: &str) -> bool {
    ALGORITHMS.iter().any(|a| a.section() == name)
}

impl clap::ValueEnum for Algo {
    fn value_variants<'a>() -> &'a [Self] {
        ALGORITHMS
    }

    fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
        Some(clap::builder::PossibleValue::new(self.name()).help(self.0.description))
    }
}

impl<'de> serde::Deserialize<'de> for Algo {
    fn deserialize<D: serde::Deserializer<'de>>(
        deserializer: D,
    ) -> std::result::Result<Self, D::Error> {
        let name = String::deserialize(deserializer)?;
        find(&name).ok_or_else(|| {
            serde::de::Error::custom(format!(
                "unknown algorithm '{name}'; the algorithms are: {}",
                names().join(", ")
            ))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_algorithm_is_found_by_its_name_and_by_its_old_checkpoint_spelling() {
        for (old, algo) in [
            ("sac", sac::SAC),
            ("ddpg", ddpg::DDPG),
            ("ppo", ppo::PPO),
            ("mtlhrl", mtlhrl::MTLHRL),
            ("stlhrl", mtlhrl::STLHRL),
            ("mtlhrl_no_hierarchy", mtlhrl::NO_HIERARCHY),
            ("mtlhrl_no_lyapunov", mtlhrl::NO_LYAPUNOV),
            ("mtlhrl_no_multiscale", mtlhrl::NO_MULTISCALE),
        ] {
            assert_eq!(named(algo.name()).unwrap(), algo);
            let read: Algo = serde_json::from_str(&format!("\"{old}\"")).unwrap();
            assert_eq!(read, algo);
            assert_eq!(
                serde_json::to_string(&algo).unwrap(),
                format!("\"{}\"", algo.name())
            );
        }
        let names = names();
        let distinct: std::collections::BTreeSet<_> = names.iter().collect();
        assert_eq!(distinct.len(), names.len(), "two algorithms share a name");
        let unknown = named("a2c").unwrap_err().to_string();
        assert!(
            unknown.contains("'a2c'") && unknown.contains("mtlhrl-no-lyapunov"),
            "{unknown}"
        );
        assert!(serde_json::from_str::<Algo>("\"a2c\"").is_err());
    }
}
