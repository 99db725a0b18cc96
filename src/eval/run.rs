//! The effective config of an evaluation-style run (`eval`, `stability`, `bench plant`): a
//! config file (or the plant's built-in one) with `--set` overrides, its sections typed and
//! validated, and the table that `--print-config` prints and the JSON report carries.

use std::path::Path;

use crate::config;
use crate::control::ControllerConfig;
use crate::error::Result;
use crate::eval::protocol::EvalConfig;

/// The effective run config and its typed sections.
#[derive(Clone, Debug, PartialEq)]
pub struct RunConfig {
    /// `[plant]`, `[controller]` and `[eval]`, every default filled in.
    pub table: toml::Table,
    /// The effective `[plant]` section.
    pub plant_table: toml::Table,
    /// `[controller]`.
    pub controller: ControllerConfig,
    /// `[eval]`, with `seeds` replaced when a count is given.
    pub eval: EvalConfig,
}

impl RunConfig {
    /// Reads plant `plant`'s run config from `path` (or its built-in file), applies
    /// `overrides` (`section.key=value`) and, when given, the number of evaluation seeds.
    pub fn load(
        plant: &str,
        path: Option<&Path>,
        overrides: &[String],
        seeds: Option<usize>,
    ) -> Result<Self> {
        Self::load_with(plant, path, overrides, seeds, false)
    }

    /// [`Self::load`], with the `[plant]` and `[controller]` keys of the plant's training
    /// defaults (`configs/training/PLANT.toml`) on top of the config, before `overrides`, when
    /// `training_defaults`: the plant and the warm-start law that training runs of the defaults
    /// act with (`--training-defaults`).
    pub fn load_with(
        plant: &str,
        path: Option<&Path>,
        overrides: &[String],
        seeds: Option<usize>,
        training_defaults: bool,
    ) -> Result<Self> {
        let mut table = crate::plant::load_config(plant, path)?;
        if training_defaults {
            let mut defaults = crate::plant::training_defaults(plant)?;
            defaults.retain(|name, _| name == "plant" || name == "controller");
            config::overlay(&mut table, defaults);
        }
        config::apply_overrides(&mut table, overrides)?;
        let plant_table =
            crate::plant::effective_config(plant, &config::section(&table, "plant")?)?;
        let controller: ControllerConfig =
            config::from_table(&config::section(&table, "controller")?)?;
        let mut eval: EvalConfig = config::from_table(&config::section(&table, "eval")?)?;
        if let Some(seeds) = seeds {
            eval.seeds = seeds;
        }
        eval.validate()?;
        let mut effective = toml::Table::new();
        effective.insert("plant".into(), plant_table.clone().into());
        effective.insert("controller".into(), config::to_table(&controller)?.into());
        effective.insert("eval".into(), config::to_table(&eval)?.into());
        Ok(Self {
            table: effective,
            plant_table,
            controller,
            eval,
        })
    }

    /// The effective config as TOML (what `--print-config` prints; fed back with `--config`
    /// it reproduces the run).
    pub fn toml(&self) -> Result<String> {
        toml::to_string(&self.table).map_err(|e| crate::Error::Config(e.to_string()))
    }
}
