#!/usr/bin/env python3
"""Straightforward NumPy implementation of the hyperchaos8d plant step, the reference for
`mtlhrl bench plant --plant hyperchaos8d --numpy`.

The same plant as src/plant/hyperchaos.rs: 10 Euler-Maruyama substeps per 0.01 s control
period, additive noise sqrt(0.1)*dW, the action held over the period and clipped to +-100,
the error, reward and divergence check of every step. It is written the way a researcher
would write it with NumPy (vectors per substep, one RNG call per substep), not tuned.
Prints one JSON object: {"steps", "steps_per_second", "median_steps_per_second"}.
"""

import argparse
import json
import time

import numpy as np

GAMMA = np.array([10.0, 76.0, 3.0, 0.2, 0.1, 0.1, 0.2])
X0 = np.array([-1.1, -1.4, 1.7, 0.8, 1.45, -1.6, -1.8, 1.34])
TARGET = np.array([1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0])
DT, SUBSTEPS, HORIZON_STEPS = 0.01, 10, 1000
SIGMA, U_MAX, RHO, BOUND = np.sqrt(0.1), 100.0, 0.01, 1e4


def drift(x, g=GAMMA):
    x1, x2, x3, x4, x5, x6, x7, x8 = x
    return np.array([
        g[0] * (x2 - x1) + x4,
        g[1] * x1 - x1 * x3 + x4,
        x1 * x2 - x3 - x4 + x7,
        -g[2] * (x1 + x2) + x5,
        -x2 - g[3] * x4 + x6,
        -g[4] * (x1 + x5) + g[3] * x7,
        -g[5] * (x1 + x6 - x8),
        -g[6] * x7,
    ])


class Hyperchaos8d:
    def __init__(self, seed):
        self.rng = np.random.default_rng(seed)
        self.reset()

    def reset(self):
        self.x = X0.copy()
        self.k = 0
        return TARGET - self.x

    def step(self, action):
        u = np.clip(np.asarray(action, dtype=float), -U_MAX, U_MAX)
        h = DT / SUBSTEPS
        scale = SIGMA * np.sqrt(h)
        diverged = False
        for _ in range(SUBSTEPS):
            new = self.x + h * (drift(self.x) + u) + scale * self.rng.standard_normal(8)
            if not np.all(np.abs(new) <= BOUND):
                diverged = True
                break
            self.x = new
        self.k += 1
        e = TARGET - self.x
        reward = -(e @ e + RHO * np.sum((u / U_MAX) ** 2)) * DT
        return e, reward, diverged, self.k >= HORIZON_STEPS


def run(plant, action, steps):
    start = time.perf_counter()
    for _ in range(steps):
        _, _, terminated, truncated = plant.step(action)
        if terminated or truncated:
            plant.reset()
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=5000)
    parser.add_argument("--repetitions", type=int, default=5)
    args = parser.parse_args()
    plant = Hyperchaos8d(0)
    hold = -drift(TARGET)  # the equilibrium action, as the Rust benchmark uses
    run(plant, hold, args.steps // 10 + 1)
    rates = sorted(args.steps / run(plant, hold, args.steps) for _ in range(max(1, args.repetitions)))
    print(json.dumps({"steps": args.steps, "steps_per_second": rates[-1],
                      "median_steps_per_second": rates[len(rates) // 2]}))


if __name__ == "__main__":
    main()
