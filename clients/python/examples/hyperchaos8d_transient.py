"""How much IAE a controller could take from hyperchaos8d's warm start in its saturated first
periods: a pattern search over the first K held actions on the service's noise-free plant,
started from the warm start's own actions.

    cargo run --release -- eval --plant hyperchaos8d --seeds 1 \\
        --set 'controller.feedback_lqr.design="sampled"' --set controller.feedback_lqr.action_weight=0.000001 \\
        --set plant.process_noise_variance=0 --set plant.horizon=0.05 --trajectory warm.csv
    cargo run --release -- serve &
    python clients/python/examples/hyperchaos8d_transient.py --trajectory warm.csv

The objective is the protocol's IAE of the first K periods (the trapezoid of |e|_1 over the
samples) plus |e_K|_1 dt / 2, the last error charged as one ideal deadbeat period: the warm start
reaches the target within 3 periods, after which the plant's noise alone sets the IAE. Prints the
warm start's objective, the search's, and the actions it found
(docs/experiments/hyperchaos8d-what-any-controller-could-take-from-the.md).
"""

import argparse
import csv

from mtlhrl_client import Client


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--url", default="http://127.0.0.1:8000")
    parser.add_argument("--token")
    parser.add_argument("--trajectory", required=True, help="CSV of `mtlhrl eval --trajectory` (columns u1..u8)")
    parser.add_argument("--periods", type=int, default=4)
    parser.add_argument("--step", type=float, default=10.0, help="the search's first step in each action")
    parser.add_argument("--tolerance", type=float, default=0.01,
                        help="the step it stops at (each tenfold finer costs about ten times the evaluations)")
    args = parser.parse_args()

    client = Client(args.url, token=args.token)
    spec = client.plant("hyperchaos8d")["spec"]
    limit, dim, dt = spec["action_space"]["high"][0], len(spec["action_space"]["high"]), spec["dt"]
    env = client.create_env("hyperchaos8d", config={"process_noise_variance": 0.0})["env_id"]

    def objective(actions: list) -> float:
        errors = [sum(abs(v) for v in client.reset(env, seed=0)["observation"])]
        for k in range(args.periods):
            step = client.step(env, actions[dim * k: dim * (k + 1)])
            errors.append(sum(abs(v) for v in step["observation"]))
        iae = sum((a + b) / 2 * dt for a, b in zip(errors, errors[1:]))
        return iae + errors[-1] * dt / 2

    with open(args.trajectory) as f:
        rows = list(csv.DictReader(f))[: args.periods]
    actions = [float(row[f"u{i + 1}"]) for row in rows for i in range(dim)]
    warm = best = objective(actions)
    step, evaluations = args.step, 1
    while step > args.tolerance:
        improved = False
        for i in range(len(actions)):
            for delta in (step, -step):
                trial = list(actions)
                trial[i] = max(-limit, min(limit, trial[i] + delta))
                value = objective(trial)
                evaluations += 1
                if value < best - 1e-14:
                    actions, best, improved = trial, value, True
        if not improved:
            step /= 2
    client.delete(env)
    print(f"warm start: {warm:.6f}; pattern search ({evaluations} evaluations): {best:.6f}; gain {warm - best:.6f}")
    for k in range(args.periods):
        print(f"period {k}: " + ", ".join(f"{u:.2f}" for u in actions[dim * k: dim * (k + 1)]))


if __name__ == "__main__":
    main()
