#!/usr/bin/env python3
"""MuJoCo reference for `mtlhrl bench plant --plant arm5dof --mujoco`.

Loads the same URDF (urdf/arm5dof.urdf) into MuJoCo with the plant's settings: gravity -Z,
the URDF's damping, the config's armature [0.3, 0.3, 0.2, 0.05, 0.05], contacts off, 4 steps of
2.5 ms per 0.01 s control period (MuJoCo's default semi-implicit Euler). Two figures:

* env: a Python plant step as a researcher would write it over MuJoCo (the torque noises drawn
  per period, the paper's disturbance per substep, the error, observation and reward), in
  control steps per second;
* physics: MuJoCo's own C loop (`mj_step(..., nstep=4)` holding gravity's torque at q(0)), in
  control steps per second: the physics alone, without Python per substep.
Also the cost of one forward-dynamics evaluation (mj_forward from Python), in microseconds.
Prints one JSON object.

`--physics-only --urdf FILE --armature A... --q0 Q... --actuated JOINT...`: the physics figures
alone for any arm
(the `arm` plant's robots): the URDF's <visual> and <collision> elements are dropped (contacts
are off, and MuJoCo reads no Collada), the armature and the start are the plant's, and the
constant torque is gravity's at the start (as `mtlhrl bench plant` holds it).
"""

import argparse
import json
import pathlib
import time
from xml.etree import ElementTree

import mujoco
import numpy as np

DT, SUBSTEPS = 0.01, 4
ARMATURE = [0.3, 0.3, 0.2, 0.05, 0.05]
Q0 = np.array([-1.0, -2.0, 2.0, 1.0, 0.0])
V0 = np.array([0.5, 1.0, -1.0, -0.5, 0.0])
PHASES = np.pi * np.array([1, 2, 3, 4, 6]) / 5
DIST_GAINS = np.array([1.0, 0.9, 1.0, 0.9, 1.0])
DIST_PHASES = np.pi * np.array([1, 2, 3, 2, 2]) / 5
EFFORT = np.array([80.0, 150.0, 80.0, 30.0, 10.0])
HOLD = np.array([0.0, -20.0, -8.0, -1.0, 0.0])


def load(urdf, armature=ARMATURE, geometry=True, actuated=None):
    if geometry:
        model = mujoco.MjModel.from_xml_path(str(urdf))
    else:
        robot = ElementTree.parse(urdf).getroot()
        for link in robot.iter("link"):
            for shape in link.findall("visual") + link.findall("collision"):
                link.remove(shape)
        for joint in robot.iter("joint"):
            # The joints off the plant's chain welded, as the plant welds them.
            if actuated is not None and joint.get("type") != "fixed" and joint.get("name") not in actuated:
                joint.set("type", "fixed")
                for mimic in joint.findall("mimic"):
                    joint.remove(mimic)
        text = ElementTree.tostring(robot, encoding="unicode")
        model = mujoco.MjModel.from_xml_string(text)
    model.opt.timestep = DT / SUBSTEPS
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
    model.dof_armature[:] = armature
    return model, mujoco.MjData(model)


def physics_figures(model, data, q0, v0, steps, repetitions):
    """MuJoCo's C loop from (q0, v0) holding gravity's torque at q0 (as `mtlhrl bench plant`
    holds it), and one mj_forward from Python."""
    data.qpos[:], data.qvel[:] = q0, 0.0
    mujoco.mj_forward(model, data)
    hold = data.qfrc_bias.copy()

    def physics():
        mujoco.mj_resetData(model, data)
        data.qpos[:], data.qvel[:] = q0, v0
        data.qfrc_applied[:] = hold
        mujoco.mj_step(model, data, nstep=SUBSTEPS * steps)
        return steps

    def forward():
        for _ in range(steps):
            mujoco.mj_forward(model, data)
        return steps

    physics_best, physics_median = timed(physics, repetitions)
    forward_best, _ = timed(forward, repetitions)
    return {
        "physics_steps_per_second": physics_best,
        "physics_median_steps_per_second": physics_median,
        "forward_dynamics_us": 1e6 / forward_best,
    }


class Arm:
    def __init__(self, model, data, seed):
        self.m, self.d = model, data
        self.rng = np.random.default_rng(seed)
        self.reset()

    def reset(self):
        mujoco.mj_resetData(self.m, self.d)
        self.d.qpos[:], self.d.qvel[:] = Q0, V0
        self.k = 0

    def step(self, action):
        u = np.clip(action, -EFFORT, EFFORT)
        torque = u * (1 + 0.05 * self.rng.standard_normal(5)) + np.sqrt(0.05) * self.rng.standard_normal(5)
        t0 = self.k * DT
        for s in range(SUBSTEPS):
            t = t0 + s * DT / SUBSTEPS
            window = 1.0 if 10.0 <= t < 20.0 else 0.0
            self.d.qfrc_applied[:] = torque + 3.25 * window * DIST_GAINS * np.sin(4.0 * t + DIST_PHASES)
            mujoco.mj_step(self.m, self.d)
        self.k += 1
        t = self.k * DT
        qd = 2.0 * np.sin(0.5 * t + PHASES)
        vd = np.cos(0.5 * t + PHASES)
        e = np.concatenate([qd - self.d.qpos, vd - self.d.qvel])
        obs = np.concatenate([e + 0.1 * self.rng.standard_normal(10), qd, vd])
        reward = -(e[:5] @ e[:5] + 0.01 * np.sum((u / EFFORT) ** 2)) * DT
        diverged = not np.all(np.abs(self.d.qvel) <= 100.0)
        return obs, reward, diverged, self.k >= 3000


def timed(fn, repetitions):
    rates = []
    for _ in range(max(1, repetitions)):
        start = time.perf_counter()
        n = fn()
        rates.append(n / (time.perf_counter() - start))
    rates.sort()
    return rates[-1], rates[len(rates) // 2]


def main():
    root = pathlib.Path(__file__).resolve().parent.parent
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=5000)
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--urdf", default=str(root / "urdf" / "arm5dof.urdf"))
    parser.add_argument("--physics-only", action="store_true")
    parser.add_argument("--armature", type=float, nargs="+", default=ARMATURE)
    parser.add_argument("--q0", type=float, nargs="+", default=list(Q0))
    parser.add_argument("--actuated", nargs="*", help="--physics-only: the joints the plant actuates (others welded)")
    args = parser.parse_args()
    if args.physics_only:
        model, data = load(args.urdf, args.armature, geometry=False, actuated=args.actuated)
        figures = physics_figures(model, data, np.array(args.q0), 0.0, args.steps, args.repetitions)
        print(json.dumps({"dof": model.nv, "steps": args.steps, **figures, "mujoco": mujoco.__version__}))
        return
    model, data = load(args.urdf)
    arm = Arm(model, data, 0)

    def env():
        for _ in range(args.steps):
            _, _, terminated, truncated = arm.step(HOLD)
            if terminated or truncated:
                arm.reset()
        return args.steps

    env()  # warm-up
    best, median = timed(env, args.repetitions)
    figures = physics_figures(model, data, Q0, V0, args.steps, args.repetitions)
    print(json.dumps({
        "steps": args.steps,
        "steps_per_second": best,
        "median_steps_per_second": median,
        **figures,
        "mujoco": mujoco.__version__,
    }))


if __name__ == "__main__":
    main()
