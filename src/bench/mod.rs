//! Benchmarks. `mtlhrl bench plant`: single-thread control-step throughput of a plant, optionally next to
//! the straightforward NumPy implementation in `benches/`, run on the same machine in the same
//! command so that the ratio compares like with like.

pub mod generator;
pub mod learn;
pub mod service;

use std::path::Path;
use std::process::Command;
use std::time::Instant;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::plant::{Plant, ResetOptions};

/// Throughput of one run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Throughput {
    /// Control steps timed per repetition.
    pub steps: u64,
    /// Control steps per second, best of the repetitions.
    pub steps_per_second: f64,
    /// Control steps per second, median of the repetitions.
    pub median_steps_per_second: f64,
}

/// The action the benchmark holds: for a fully actuated control-affine model the one that keeps
/// e = 0 an equilibrium, u = -B^-1 f(0, 0); for any other model, zeros.
pub fn holding_action(plant: &dyn Plant) -> Result<Vec<f64>> {
    let model = plant.dynamics();
    let (n, m) = (model.state_dim(), model.action_dim());
    let zero_u = vec![0.0; m];
    if n != m {
        return Ok(zero_u);
    }
    let drift = model.drift(0.0, &vec![0.0; n], &zero_u)?;
    let b = model.input_matrix(0.0, &vec![0.0; n], &zero_u)?;
    Ok(match b.try_inverse() {
        Some(b_inv) => (-(b_inv * drift)).iter().copied().collect(),
        None => zero_u,
    })
}

/// Steps `plant` with `action` for `steps` control steps, `repetitions` times after a warm-up,
/// resetting (continuing the noise streams) whenever an episode ends.
pub fn plant_throughput(
    plant: &mut dyn Plant,
    action: &[f64],
    steps: u64,
    repetitions: usize,
) -> Result<Throughput> {
    plant.reset(Some(0), &ResetOptions::default())?;
    let mut run = |n: u64| -> Result<f64> {
        let start = Instant::now();
        for _ in 0..n {
            let step = plant.step(action)?;
            if step.terminated || step.truncated {
                plant.reset(None, &ResetOptions::default())?;
            }
        }
        Ok(start.elapsed().as_secs_f64())
    };
    run(steps / 10 + 1)?;
    let mut rates: Vec<f64> = (0..repetitions.max(1))
        .map(|_| run(steps).map(|s| steps as f64 / s))
        .collect::<Result<_>>()?;
    rates.sort_by(f64::total_cmp);
    Ok(Throughput {
        steps,
        steps_per_second: rates[rates.len() - 1],
        median_steps_per_second: rates[rates.len() / 2],
    })
}

/// What a reference script in `benches/` measured (the fields after the first three only where
/// the script has them).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ReferenceRun {
    /// Control steps timed per repetition.
    pub steps: u64,
    /// Control steps per second of the whole plant step, best of the repetitions (`None`: the
    /// reference times the physics alone, as for the `arm` plant's robots).
    #[serde(default)]
    pub steps_per_second: Option<f64>,
    /// The same, median.
    #[serde(default)]
    pub median_steps_per_second: Option<f64>,
    /// Control steps per second of the physics alone (the engine's own loop), best.
    #[serde(default)]
    pub physics_steps_per_second: Option<f64>,
    /// Cost of one forward-dynamics evaluation, microseconds.
    #[serde(default)]
    pub forward_dynamics_us: Option<f64>,
}

/// The reference implementation of a plant in `benches/`, and what it is.
pub fn reference_script(plant: &str) -> Option<(&'static str, &'static str)> {
    match plant {
        crate::plant::hyperchaos::ID => Some(("hyperchaos8d_numpy.py", "numpy")),
        crate::plant::arm::ID | crate::plant::arm::GENERIC_ID => {
            Some(("arm5dof_mujoco.py", "mujoco"))
        }
        _ => None,
    }
}

/// The reference script's arguments beyond the step counts: for the `arm` plant, MuJoCo's
/// physics alone on the same URDF, armature, start and actuated joints (the others welded).
fn reference_args(id: &str, plant_table: &toml::Table) -> Result<Vec<String>> {
    if id != crate::plant::arm::GENERIC_ID {
        return Ok(Vec::new());
    }
    let config: crate::plant::arm::ArmConfig = crate::config::from_table(plant_table)?;
    let arm = config.description()?;
    let resolved = config.resolve(&arm)?;
    let urdf = match (&config.urdf, &config.robot) {
        (Some(path), _) => path.clone(),
        (None, name) => {
            let robot = crate::plant::arm::robots::find(name.as_deref().unwrap_or("arm5dof"))?;
            crate::plant::arm::robots::robots_dir().join(robot.path)
        }
    };
    let numbers = |v: &[f64]| v.iter().map(f64::to_string).collect::<Vec<_>>();
    let mut args = vec!["--physics-only".into(), "--urdf".into()];
    args.push(urdf.display().to_string());
    args.push("--armature".into());
    args.extend(numbers(&resolved.armature));
    args.push("--q0".into());
    args.extend(numbers(&resolved.initial_position));
    args.push("--actuated".into());
    args.extend(arm.joints.iter().map(|j| j.name.clone()));
    Ok(args)
}

/// Runs a reference script and reads its JSON result.
pub fn reference_throughput(
    python: &str,
    script: &Path,
    steps: u64,
    repetitions: usize,
    extra: &[String],
) -> Result<ReferenceRun> {
    let output = Command::new(python)
        .arg(script)
        .args([
            "--steps",
            &steps.to_string(),
            "--repetitions",
            &repetitions.to_string(),
        ])
        .args(extra)
        .output()
        .map_err(|e| crate::error::io_on(format!("cannot run {python} {}", script.display()), e))?;
    if !output.status.success() {
        return Err(Error::Io(format!(
            "{} failed: {}",
            script.display(),
            String::from_utf8_lossy(&output.stderr).trim()
        )));
    }
    serde_json::from_slice(&output.stdout)
        .map_err(|e| Error::Io(format!("{}: bad JSON output: {e}", script.display())))
}

/// Control steps per second of the arm's rapier physics alone (no noise, observation or
/// reward; its colliders with `contacts = "simulate"`): `substeps` rapier steps per control
/// period with a constant torque (gravity's at the start), best of `repetitions`.
pub fn arm_physics_throughput(
    config: &crate::plant::arm::ArmConfig,
    steps: u64,
    repetitions: usize,
) -> Result<f64> {
    let arm = config.description()?;
    let resolved = config.resolve(&arm)?;
    let geometry = (config.contacts == crate::plant::arm::ContactMode::Simulate)
        .then(|| {
            crate::plant::arm::clearance::ArmGeometry::new(
                &arm,
                &config.obstacles,
                &resolved.reference_center,
            )
        })
        .transpose()?;
    let torque = crate::plant::arm::rigid_body::RigidBodyModel::new(&arm, config.gravity)
        .gravity_torques(&resolved.initial_position)?;
    let h = config.dt / config.substeps as f64;
    let mut best = 0.0f64;
    for _ in 0..repetitions.max(1) {
        let mut sim = crate::plant::arm::sim::RapierArm::new(
            &arm,
            config.gravity,
            h,
            &resolved.initial_position,
            &resolved.initial_velocity,
            geometry.as_ref(),
        );
        let start = Instant::now();
        for _ in 0..steps * config.substeps as u64 {
            sim.step(torque.as_slice());
        }
        best = best.max(steps as f64 / start.elapsed().as_secs_f64());
    }
    Ok(best)
}

/// Mean cost of one `Dynamics::drift` evaluation at the origin of the error state, microseconds.
pub fn drift_cost_us(plant: &dyn Plant, evaluations: u32) -> Result<f64> {
    let model = plant.dynamics();
    let (e, u) = (vec![0.01; model.state_dim()], vec![0.0; model.action_dim()]);
    let start = Instant::now();
    let mut sink = 0.0;
    for k in 0..evaluations {
        sink += model.drift(f64::from(k) * 1e-3, &e, &u)?[0];
    }
    std::hint::black_box(sink);
    Ok(start.elapsed().as_secs_f64() * 1e6 / f64::from(evaluations.max(1)))
}

/// What `mtlhrl bench plant` measures: this build's throughput, the arm's physics alone, the
/// model's drift cost, and the reference implementation's figures with the ratios.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PlantReport {
    /// Plant id.
    pub plant: String,
    /// Repetitions of each figure.
    #[serde(skip)]
    pub repetitions: usize,
    /// This build's control steps.
    pub rust: Throughput,
    /// arm5dof: control steps/s of the rapier physics alone.
    pub rust_physics_steps_per_second: Option<f64>,
    /// One drift evaluation through `Dynamics`, microseconds.
    pub drift_us: f64,
    /// The reference implementation's run, with `--compare`.
    pub reference: Option<ReferenceRun>,
    /// What the reference is (NumPy, MuJoCo).
    pub reference_name: &'static str,
    /// rust / reference control steps per second.
    pub ratio: Option<f64>,
    /// rust / reference physics-only steps per second.
    pub physics_ratio: Option<f64>,
}

/// The reference run of `mtlhrl bench plant --compare`: which interpreter, how many steps.
pub struct CompareWith<'a> {
    /// Python interpreter with the reference's packages.
    pub python: &'a str,
    /// Control steps per repetition of the reference.
    pub steps: u64,
}

/// Measures plant `id` at its effective `[plant]` table: `steps` control steps, `repetitions`
/// times, and the reference implementation with `compare`.
pub fn plant_report(
    id: &str,
    plant_table: &toml::Table,
    steps: u64,
    repetitions: usize,
    compare: Option<CompareWith<'_>>,
) -> Result<PlantReport> {
    let mut plant = crate::plant::build_plant(id, plant_table)?;
    let action = holding_action(plant.as_ref())?;
    let rust = plant_throughput(plant.as_mut(), &action, steps, repetitions)?;
    let physics = match id {
        crate::plant::arm::ID | crate::plant::arm::GENERIC_ID => Some(arm_physics_throughput(
            &crate::config::from_table(plant_table)?,
            steps / 10,
            repetitions,
        )?),
        _ => None,
    };
    let drift_us = drift_cost_us(plant.as_ref(), 20_000)?;
    let reference = match compare {
        Some(with) => {
            let (script, _) = reference_script(id)
                .ok_or_else(|| Error::Config(format!("no reference implementation for {id}")))?;
            let path = Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("benches")
                .join(script);
            Some(reference_throughput(
                with.python,
                &path,
                with.steps,
                repetitions,
                &reference_args(id, plant_table)?,
            )?)
        }
        None => None,
    };
    let ratio = reference
        .as_ref()
        .and_then(|r| r.steps_per_second)
        .map(|theirs| rust.steps_per_second / theirs);
    let physics_ratio = physics
        .zip(reference.as_ref().and_then(|r| r.physics_steps_per_second))
        .map(|(ours, theirs)| ours / theirs);
    Ok(PlantReport {
        plant: id.to_string(),
        repetitions,
        rust,
        rust_physics_steps_per_second: physics,
        drift_us,
        reference,
        reference_name: reference_script(id).map_or("reference", |(_, name)| name),
        ratio,
        physics_ratio,
    })
}

impl PlantReport {
    /// The report as lines of text.
    pub fn text(&self) -> String {
        let (id, name, rust) = (&self.plant, self.reference_name, &self.rust);
        let mut out = format!(
            "{id}: rust {:.0} control steps/s (best of {}; median {:.0}), {:.3} us/step\n",
            rust.steps_per_second,
            self.repetitions,
            rust.median_steps_per_second,
            1e6 / rust.steps_per_second
        );
        if let Some(physics) = self.rust_physics_steps_per_second {
            out += &format!("{id}: rust physics alone {physics:.0} control steps/s\n");
        }
        out += &format!("{id}: model drift evaluation {:.3} us\n", self.drift_us);
        if let Some(r) = &self.reference {
            if let (Some(theirs), Some(median), Some(ratio)) =
                (r.steps_per_second, r.median_steps_per_second, self.ratio)
            {
                out += &format!(
                    "{id}: {name} {theirs:.0} control steps/s (best; median {median:.0}) -> rust/{name} = {ratio:.2}x\n"
                );
            }
            if let (Some(theirs), Some(ratio)) = (r.physics_steps_per_second, self.physics_ratio) {
                out += &format!(
                    "{id}: {name} physics alone {theirs:.0} control steps/s -> rust/{name} = {ratio:.2}x\n"
                );
            }
            if let Some(us) = r.forward_dynamics_us {
                out += &format!("{id}: {name} forward dynamics {us:.3} us (from Python)\n");
            }
        }
        out
    }
}
