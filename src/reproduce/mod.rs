//! `mtlhrl reproduce`: the paper's experiments as one grid — every algorithm × plant × training
//! seed trained, evaluated on the protocol and examined for stability, the model-based rows
//! beside them — and the report built from the outputs (tables, figures, `report.md`).
//!
//! A grid lives in one directory: `grid.toml` (what it is), `plan.json` (its tasks and their
//! `mtlhrl` commands, for any executor), `runs/` and `anchors/` (one directory per task),
//! `tables/`, `figures/`, `report.md`, `report.html`.

pub mod grid;
pub mod report;
pub mod run;
pub mod table;

use std::path::Path;

use crate::error::{Error, Result, io_at};
use grid::{Grid, Plan};

/// The grid a command asks for; `None` fields take the directory's grid, or the defaults in a
/// new directory.
#[derive(Clone, Debug, Default)]
pub struct GridRequest {
    /// Plant ids.
    pub plants: Option<Vec<String>>,
    /// Algorithm names.
    pub algos: Option<Vec<String>>,
    /// Training seeds.
    pub seeds: Option<u64>,
    /// Budget name or env steps.
    pub budget: Option<String>,
    /// `--set` overrides (none given: `None`).
    pub overrides: Option<Vec<String>>,
}

/// The grid in `root` as `request` asks for it: a new directory gets the requested grid (the
/// defaults filling in) and its `grid.toml`; a directory that holds one continues it, or grows
/// it ([`Grid::grows`]: more seeds, plants or algorithms, the runs done kept), and a request
/// that would change or drop what it holds is refused. Writes `plan.json`.
pub fn prepare(root: &Path, request: &GridRequest) -> Result<Plan> {
    let path = root.join("grid.toml");
    let stored: Option<Grid> = match std::fs::read_to_string(&path) {
        Ok(text) => Some(
            toml::from_str(&text).map_err(|e| Error::Config(format!("{}: {e}", path.display())))?,
        ),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
        Err(e) => return Err(io_at(&path)(e)),
    };
    let base = stored.clone().unwrap_or_default();
    let grid = Grid {
        plants: request.plants.clone().unwrap_or(base.plants),
        algos: request.algos.clone().unwrap_or(base.algos),
        seeds: request.seeds.unwrap_or(base.seeds),
        budget: request.budget.clone().unwrap_or(base.budget),
        overrides: request.overrides.clone().unwrap_or(base.overrides),
    };
    if let Some(stored) = &stored
        && !grid.grows(stored)
    {
        return Err(Error::Config(format!(
            "{} holds another grid ({}): run in it without grid options to continue it, with more --seeds, --plants or --algos to grow it, or choose another --out",
            root.display(),
            toml::to_string(stored)
                .unwrap_or_default()
                .trim()
                .replace('\n', "; ")
        )));
    }
    let plan = grid.plan()?;
    std::fs::create_dir_all(root).map_err(io_at(root))?;
    if stored.as_ref() != Some(&grid) {
        let text = toml::to_string(&grid).map_err(|e| Error::Config(e.to_string()))?;
        std::fs::write(&path, text).map_err(io_at(&path))?;
    }
    // Every task's process prepares the grid too: the plan is written only when it changes,
    // and then whole (renamed into place), so that executors side by side never see half a file.
    let plan_path = root.join("plan.json");
    let json = serde_json::to_string_pretty(&plan).map_err(|e| Error::Io(e.to_string()))? + "\n";
    if std::fs::read_to_string(&plan_path).ok().as_deref() != Some(json.as_str()) {
        let staged = root.join(format!(".plan.json.{}", std::process::id()));
        std::fs::write(&staged, json).map_err(io_at(&staged))?;
        std::fs::rename(&staged, &plan_path).map_err(io_at(&plan_path))?;
    }
    Ok(plan)
}

/// The command line that runs `grid` into `root` (in a new directory as in this one).
pub fn command_line(root: &Path, grid: &Grid) -> String {
    let mut line = format!(
        "mtlhrl reproduce --out {} --plants {} --algos {} --seeds {} --budget {}",
        root.display(),
        grid.plants.join(","),
        grid.algos.join(","),
        grid.seeds,
        grid.budget
    );
    for o in &grid.overrides {
        line.push_str(&format!(" --set {o}"));
    }
    line
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_directory_keeps_its_grid_grows_it_and_refuses_a_change() {
        let root = std::env::temp_dir().join(format!("mtlhrl-prepare-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        let request = GridRequest {
            algos: Some(vec!["ppo".into()]),
            seeds: Some(1),
            ..Default::default()
        };
        let plan = prepare(&root, &request).unwrap();
        assert_eq!(plan.grid.algos, ["ppo"]);
        // No options: the stored grid; the same options again: fine.
        assert_eq!(prepare(&root, &GridRequest::default()).unwrap(), plan);
        assert_eq!(prepare(&root, &request).unwrap(), plan);
        let stored = || std::fs::read_to_string(root.join("grid.toml")).unwrap();
        let refused = |request: GridRequest, why: &str| {
            let before = stored();
            let err = prepare(&root, &request).unwrap_err().to_string();
            assert!(err.contains("another grid"), "{why}: {err}");
            assert_eq!(stored(), before, "{why}: a refused request changes nothing");
        };
        // More seeds and a new algorithm after the old: the grid grows, and every task it held
        // is still in the plan as it was (same commands, same directories).
        let grown = prepare(
            &root,
            &GridRequest {
                algos: Some(vec!["ppo".into(), "sac".into()]),
                seeds: Some(2),
                ..Default::default()
            },
        )
        .unwrap();
        assert!(stored().contains("seeds = 2"), "{}", stored());
        assert_eq!(prepare(&root, &GridRequest::default()).unwrap(), grown);
        for task in &plan.tasks {
            assert!(
                grown.tasks.contains(task),
                "{} dropped or changed",
                task.name
            );
        }
        assert!(grown.tasks.len() > plan.tasks.len());
        let seeds = |n| GridRequest {
            seeds: Some(n),
            ..Default::default()
        };
        refused(seeds(1), "fewer seeds");
        let algos = |a: &[&str]| GridRequest {
            algos: Some(a.iter().map(|s| s.to_string()).collect()),
            ..Default::default()
        };
        refused(algos(&["sac"]), "an algorithm dropped");
        refused(algos(&["sac", "ppo"]), "the algorithms reordered");
        let budget = GridRequest {
            budget: Some("smoke".into()),
            ..Default::default()
        };
        refused(budget, "another budget");
        std::fs::remove_dir_all(&root).unwrap();
    }
}
