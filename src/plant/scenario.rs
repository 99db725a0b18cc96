//! Named parameter-error scenarios (`configs/scenarios/NAME.toml`): a `[plant]` table of
//! parameter-error keys that `--scenario NAME` puts before a command's `--set` overrides, so
//! that a training run keeps its plant's training defaults and its evaluations, stability
//! evidence and grid all meet the same plant.

use serde::Deserialize;

use crate::error::{Error, Result};

/// The scenarios built into the binary, by name (the files of `configs/scenarios/`).
pub const SCENARIOS: &[(&str, &str)] = &[
    (
        "arm-delay",
        include_str!("../../configs/scenarios/arm-delay.toml"),
    ),
    (
        "hyperchaos8d-input-gain",
        include_str!("../../configs/scenarios/hyperchaos8d-input-gain.toml"),
    ),
];

/// A scenario: what it is, the plants it is for, and their config keys.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// What differs from the model, in a line.
    pub description: String,
    /// The plant ids whose `[plant]` tables take its keys.
    pub plants: Vec<String>,
    /// The `[plant]` keys (each a value or a `[low, high]` range drawn at every reset).
    pub plant: toml::Table,
}

impl Scenario {
    /// The built-in scenario `name`, or else the scenario file at that path (a command-line
    /// argument: the service opens no path a client names).
    pub fn named_or_file(name: &str) -> Result<Self> {
        let (what, text) = match SCENARIOS.iter().find(|(n, _)| *n == name) {
            Some((_, text)) => (format!("built-in scenario {name}"), (*text).to_string()),
            None => match std::fs::read_to_string(name) {
                Ok(text) => (format!("scenario file {name}"), text),
                Err(e) => {
                    let names: Vec<&str> = SCENARIOS.iter().map(|(n, _)| *n).collect();
                    return Err(Error::Config(format!(
                        "--scenario {name}: neither a built-in scenario ({}) nor a readable file ({e})",
                        names.join(", ")
                    )));
                }
            },
        };
        let scenario: Self =
            toml::from_str(&text).map_err(|e| Error::Config(format!("{what}: {e}")))?;
        if scenario.plants.is_empty() || scenario.plant.is_empty() {
            return Err(Error::Config(format!(
                "{what}: a scenario names at least one plant and one [plant] key"
            )));
        }
        Ok(scenario)
    }

    /// Refuses a plant the scenario is not for.
    pub fn check_plant(&self, plant: &str) -> Result<()> {
        if self.plants.iter().any(|p| p == plant) {
            return Ok(());
        }
        Err(Error::Config(format!(
            "the scenario ({}) is for the plants {}, not {plant}",
            self.description,
            self.plants.join(", ")
        )))
    }

    /// Its keys as `--set` overrides, `plant.KEY=VALUE`, in the file's order.
    pub fn overrides(&self) -> Vec<String> {
        self.plant
            .iter()
            .map(|(key, value)| format!("plant.{key}={value}"))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_built_in_scenario_is_a_parameter_error_its_plants_take() {
        for (name, _) in SCENARIOS {
            let scenario = Scenario::named_or_file(name).unwrap();
            assert!(!scenario.description.is_empty(), "{name}");
            for plant in &scenario.plants {
                scenario.check_plant(plant).unwrap();
                let mut table = crate::plant::load_config(plant, None).unwrap();
                crate::config::apply_overrides(&mut table, &scenario.overrides()).unwrap();
                let section = crate::config::section(&table, "plant").unwrap();
                // Every key is the plant's, and each one is a parameter error: the model stays
                // nominal and names it as unmodelled.
                let model = (crate::plant::entry(plant).unwrap().model)(&section).unwrap();
                let unmodelled = model.unmodelled();
                for key in scenario.plant.keys() {
                    assert!(
                        unmodelled.iter().any(|line| line.contains(key.as_str())),
                        "{name} on {plant}: {key} not in {unmodelled:?}"
                    );
                }
                let built = crate::plant::build_plant(plant, &section).unwrap();
                assert_eq!(built.spec().id, *plant);
            }
        }
    }

    #[test]
    fn a_scenario_is_its_overrides_and_refuses_other_plants() {
        let scenario = Scenario::named_or_file("hyperchaos8d-input-gain").unwrap();
        assert_eq!(scenario.overrides(), vec!["plant.input_gain=[1.0, 2.0]"]);
        let err = scenario.check_plant("arm5dof").unwrap_err().to_string();
        assert!(
            err.contains("hyperchaos8d") && err.contains("arm5dof"),
            "{err}"
        );
        let err = Scenario::named_or_file("no-such-scenario")
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("arm-delay") && err.contains("no-such-scenario"),
            "{err}"
        );
        let dir = std::env::temp_dir().join(format!("mtlhrl-scenario-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("bad.toml");
        std::fs::write(&file, "description = \"x\"\nplants = [\"arm\"]\n[plant]\n").unwrap();
        let err = Scenario::named_or_file(file.to_str().unwrap())
            .unwrap_err()
            .to_string();
        assert!(err.contains("one [plant] key"), "{err}");
        std::fs::write(&file, "descripton = \"x\"\n").unwrap();
        let err = Scenario::named_or_file(file.to_str().unwrap())
            .unwrap_err()
            .to_string();
        assert!(err.contains("descripton"), "{err}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
