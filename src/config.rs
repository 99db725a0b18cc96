//! Typed TOML configs: a file (or a plant's built-in default file) with `--set key=value`
//! overrides on top, deserialized into documented structs that reject unknown keys.
//!
//! A run config has the sections `[plant]` (the plant's parameters), `[controller]` (the
//! reference controllers'), `[eval]` (the evaluation protocol's), and for training `[train]`
//! (budget, evaluation and checkpoint periods, seed) and one per algorithm (`[sac]`, `[ddpg]`, `[ppo]`).
//! Missing keys take their defaults; every run can print the effective config, with every
//! default filled in.

use std::path::Path;

use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::error::{Error, Result};

/// The sections a run config may have.
pub const SECTIONS: &[&str] = &[
    "plant",
    "controller",
    "eval",
    "train",
    "sac",
    "ddpg",
    "ppo",
    "mtlhrl",
];

/// A JSON config value with every number that JSON Schema counts as an integer (no fractional
/// part, within i64) written as one: `3.0` is a valid `usize` key, as the document says, and a
/// float key takes an integer all the same.
pub fn integral_numbers(value: &mut serde_json::Value) {
    match value {
        serde_json::Value::Number(n) => {
            // Within i64 an integral f64 converts exactly, and back.
            if let Some(f) = n.as_f64().filter(|f| n.is_f64() && f.fract() == 0.0)
                && (-9.2e18..9.2e18).contains(&f)
            {
                *value = (f as i64).into();
            }
        }
        serde_json::Value::Array(items) => items.iter_mut().for_each(integral_numbers),
        serde_json::Value::Object(map) => map.values_mut().for_each(integral_numbers),
        _ => {}
    }
}

/// Deserializes a typed config from a table, with an error that names the bad key.
pub fn from_table<T: DeserializeOwned>(table: &toml::Table) -> Result<T> {
    T::deserialize(toml::Value::Table(table.clone()))
        .map_err(|e| Error::Config(e.to_string().trim().to_string()))
}

/// A section typed as `T` whose missing keys take `T::default()`'s values, those of a flattened
/// struct too (serde's container `default` does not reach into `#[serde(flatten)]`, which would
/// take the flattened struct's own defaults), and whose every key must be one of `T`'s (serde's
/// `deny_unknown_fields` does not work with `flatten`).
pub fn from_section<T: Default + Serialize + DeserializeOwned>(table: &toml::Table) -> Result<T> {
    let mut merged = to_table(&T::default())?;
    for (key, value) in table {
        merged.insert(key.clone(), value.clone());
    }
    let typed: T = from_table(&merged)?;
    let known = to_table(&typed)?;
    if let Some(unknown) = table.keys().find(|k| !known.contains_key(*k)) {
        let keys: Vec<&str> = known.keys().map(String::as_str).collect();
        return Err(Error::Config(format!(
            "unknown key `{unknown}`; the keys are {}",
            keys.join(", ")
        )));
    }
    Ok(typed)
}

/// `top`'s keys written over `base`'s, nested tables merged key by key.
pub fn overlay(base: &mut toml::Table, top: toml::Table) {
    for (key, value) in top {
        match (base.get_mut(&key), value) {
            (Some(toml::Value::Table(inner)), toml::Value::Table(top)) => overlay(inner, top),
            (_, value) => {
                base.insert(key, value);
            }
        }
    }
}

/// A typed config as a table, every field present (the effective config).
pub fn to_table<T: Serialize>(config: &T) -> Result<toml::Table> {
    toml::Table::try_from(config).map_err(|e| Error::Config(e.to_string()))
}

/// Reads a run config: `path` if given, else `default_text` (a built-in file, named
/// `default_name` in messages); the caller picks the default (a plant's config file), so this
/// module knows no plant.
pub fn load(path: Option<&Path>, default_name: &str, default_text: &str) -> Result<toml::Table> {
    let (text, where_) = match path {
        Some(path) => (
            std::fs::read_to_string(path)
                .map_err(|e| Error::Config(format!("cannot read {}: {e}", path.display())))?,
            path.display().to_string(),
        ),
        None => (default_text.to_string(), default_name.to_string()),
    };
    let table: toml::Table = text
        .parse()
        .map_err(|e: toml::de::Error| Error::Config(format!("{where_}: {e}")))?;
    if let Some(bad) = table.keys().find(|k| !SECTIONS.contains(&k.as_str())) {
        return Err(Error::Config(format!(
            "{where_}: unknown section [{bad}]; sections are {SECTIONS:?}"
        )));
    }
    Ok(table)
}

/// Applies `key=value` overrides, `key` a dotted path such as `plant.dt` and `value` a TOML
/// value (`0.02`, `[1, 2]`, `"reject"`); a bare word that is not TOML is taken as a string. A
/// key without a section is a `[train]` key (`total_steps=20000`).
pub fn apply_overrides(table: &mut toml::Table, overrides: &[String]) -> Result<()> {
    for item in overrides {
        let (key, raw) = item
            .split_once('=')
            .ok_or_else(|| Error::Config(format!("--set '{item}': expected key=value")))?;
        let key = key.trim();
        let key = if key.contains('.') {
            key.to_string()
        } else {
            format!("train.{key}")
        };
        let path: Vec<&str> = key.split('.').collect();
        if path.len() < 2 || path.iter().any(|p| p.is_empty()) || !SECTIONS.contains(&path[0]) {
            return Err(Error::Config(format!(
                "--set '{item}': the key must be section.name with a section in {SECTIONS:?}"
            )));
        }
        let value = parse_value(raw.trim());
        let mut node = &mut *table;
        for part in &path[..path.len() - 1] {
            let entry = node
                .entry(part.to_string())
                .or_insert_with(|| toml::Value::Table(Default::default()));
            node = entry
                .as_table_mut()
                .ok_or_else(|| Error::Config(format!("--set '{item}': '{part}' is not a table")))?;
        }
        node.insert(path[path.len() - 1].to_string(), value);
    }
    Ok(())
}

/// A `--set` value: a TOML literal (`3`, `0.5`, `true`, `"a"`, `[1, 2]`), else the raw text as
/// a string.
pub fn parse_value(raw: &str) -> toml::Value {
    format!("v = {raw}")
        .parse::<toml::Table>()
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(raw.to_string()))
}

/// The section `name` of a run config, empty if absent.
pub fn section(table: &toml::Table, name: &str) -> Result<toml::Table> {
    match table.get(name) {
        None => Ok(toml::Table::new()),
        Some(toml::Value::Table(t)) => Ok(t.clone()),
        Some(_) => Err(Error::Config(format!("[{name}] must be a table"))),
    }
}

/// A config type's schema, whole: the schemas it names put in place of their `$ref`s, `null`
/// taken out of every type (a config has no null: a key left out takes its default), and no
/// `default`s (an arm's depend on its robot: `GET /v1/plants/{plant}` has each plant's). Keys
/// and types only: the ranges, and what one key implies for another, are the type's `validate`.
pub fn schema<T: utoipa::ToSchema>() -> serde_json::Value {
    let mut named = Vec::new();
    T::schemas(&mut named);
    // Schemas are plain data: serializing them cannot fail.
    let named: std::collections::HashMap<String, serde_json::Value> = named
        .into_iter()
        .map(|(name, schema)| (name, serde_json::to_value(schema).unwrap_or_default()))
        .collect();
    let mut schema = serde_json::to_value(T::schema()).unwrap_or_default();
    inline_schema(&mut schema, &named);
    schema
}

/// [`schema`]'s rewrite of one schema, recursively.
fn inline_schema(
    schema: &mut serde_json::Value,
    named: &std::collections::HashMap<String, serde_json::Value>,
) {
    use serde_json::Value;
    let Value::Object(map) = schema else {
        if let Value::Array(items) = schema {
            items.iter_mut().for_each(|item| inline_schema(item, named));
        }
        return;
    };
    if let Some(Value::Array(types)) = map.get_mut("type") {
        types.retain(|t| t != "null");
        if let [one] = types.as_slice() {
            let one = one.clone();
            map.insert("type".into(), one);
        }
    }
    for key in ["oneOf", "anyOf"] {
        let Some(Value::Array(branches)) = map.get_mut(key) else {
            continue;
        };
        branches.retain(|b| b.get("type").and_then(Value::as_str) != Some("null"));
        if let [one] = branches.as_slice() {
            let one = one.clone();
            map.remove(key);
            if let Value::Object(inner) = one {
                for (k, v) in inner {
                    map.entry(k).or_insert(v);
                }
            }
        }
    }
    let referenced = map
        .get("$ref")
        .and_then(Value::as_str)
        .and_then(|r| r.strip_prefix("#/components/schemas/"))
        .and_then(|name| named.get(name));
    if let Some(target) = referenced {
        let description = map.get("description").cloned();
        *schema = target.clone();
        if let (Some(description), Value::Object(map)) = (description, &mut *schema) {
            map.insert("description".into(), description);
        }
        return inline_schema(schema, named);
    }
    map.remove("default");
    for (key, value) in map.iter_mut() {
        // Values, not schemas.
        if !matches!(
            key.as_str(),
            "enum" | "const" | "default" | "example" | "examples"
        ) {
            inline_schema(value, named);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::hyperchaos::Hyperchaos8dConfig;

    #[test]
    fn a_flattened_section_takes_its_own_defaults_and_refuses_unknown_keys() {
        use crate::learn::mtlhrl::MtlhrlConfig;
        use crate::learn::sac::SacConfig;
        // MTLHRL's replay defaults differ from the shared struct's: a section that sets one
        // replay key keeps MTLHRL's others.
        let table: toml::Table = toml::from_str("batch_size = 64").unwrap();
        let typed: MtlhrlConfig = from_section(&table).unwrap();
        let defaults = MtlhrlConfig::default();
        assert_eq!(typed.off_policy.batch_size, 64);
        assert_eq!(
            typed.off_policy.buffer_size,
            defaults.off_policy.buffer_size
        );
        assert_eq!(
            typed.off_policy.prioritized,
            defaults.off_policy.prioritized
        );
        assert_ne!(
            typed.off_policy.buffer_size,
            SacConfig::default().off_policy.buffer_size
        );
        // An empty section is the defaults, and a key of no struct is named.
        assert_eq!(
            from_section::<SacConfig>(&toml::Table::new()).unwrap(),
            SacConfig::default()
        );
        let bad: toml::Table = toml::from_str("batch_sise = 64").unwrap();
        let err = from_section::<SacConfig>(&bad).unwrap_err().to_string();
        assert!(err.contains("batch_sise"), "{err}");
        // Nested tables keep their own checks.
        let nested: toml::Table = toml::from_str("[actor]\nwidht = 3").unwrap();
        let err = from_section::<SacConfig>(&nested).unwrap_err().to_string();
        assert!(err.contains("widht"), "{err}");
    }

    #[test]
    fn overrides_are_typed_and_unknown_keys_named() {
        let mut table = crate::plant::load_config("hyperchaos8d", None).unwrap();
        apply_overrides(
            &mut table,
            &["plant.dt=0.02".into(), "plant.action_bounds=reject".into()],
        )
        .unwrap();
        let config: Hyperchaos8dConfig = from_table(&section(&table, "plant").unwrap()).unwrap();
        assert_eq!(config.dt, 0.02);
        assert_eq!(config.action_bounds, crate::plant::ActionBounds::Reject);

        apply_overrides(&mut table, &["plant.dtt=0.02".into()]).unwrap();
        let err = from_table::<Hyperchaos8dConfig>(&section(&table, "plant").unwrap()).unwrap_err();
        assert!(err.to_string().contains("dtt"), "{err}");
        assert!(apply_overrides(&mut table, &["bogus.key=1".into()]).is_err());
        // A bare key is a [train] key, checked (and named) when the section is read.
        apply_overrides(&mut table, &["total_stepz=1".into()]).unwrap();
        assert_eq!(table["train"]["total_stepz"].as_integer(), Some(1));
        let err = from_table::<crate::learn::run::TrainConfig>(&section(&table, "train").unwrap())
            .unwrap_err();
        assert!(err.to_string().contains("total_stepz"), "{err}");
        assert!(apply_overrides(&mut table, &["plant.dt".into()]).is_err());
    }
}
