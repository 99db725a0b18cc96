"""Submit a training run to `mtlhrl serve`, wait for it, evaluate its policy remotely on an env of
the same service, and plot the learning curve.

    cargo run --release -- serve &
    python clients/python/examples/train_and_evaluate.py [--url http://127.0.0.1:8000]

Needs matplotlib (not installed by the client; not run in CI).
"""

import argparse

import matplotlib.pyplot as plt
import numpy as np

from mtlhrl_client import Client, MtlhrlEnv


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--url", default="http://127.0.0.1:8000")
    parser.add_argument("--token")
    parser.add_argument("--algo", default="sac")
    parser.add_argument("--plant", default="pendulum")
    parser.add_argument("--steps", type=int, default=20_000)
    args = parser.parse_args()

    client = Client(args.url, token=args.token)
    run = client.runs.submit(args.algo, args.plant, seed=0, total_steps=args.steps)
    print(f"submitted {run.id}; waiting")
    info = run.wait()
    print(f"{run.id} finished: {info['progress']['env_steps']} env steps, last IAE {info['progress']['last_iae']}")

    # Remote evaluation: the policy acts on the service's plant, one session per episode.
    env = MtlhrlEnv(args.plant, base_url=args.url, token=args.token)
    returns = []
    for seed in range(5):
        policy = run.policy(session=f"eval-{seed}")
        obs, info_ = env.reset(seed=seed)
        total, done = 0.0, False
        while not done:
            obs, reward, terminated, truncated, info_ = env.step(np.array(policy.act(obs, info_["time"])))
            total += reward
            done = terminated or truncated
        returns.append(total)
    env.close()
    print(f"return over 5 seeds: {np.mean(returns):.2f} +- {np.std(returns, ddof=1):.2f}")

    curve = run.curve()
    plt.plot([p["env_steps"] for p in curve], [p["iae"] for p in curve], marker="o")
    plt.xlabel("env steps")
    plt.ylabel("IAE (in-training evaluation)")
    plt.title(f"{args.algo} on {args.plant} ({run.id})")
    plt.savefig(f"{run.id}-curve.png", dpi=120)
    print(f"wrote {run.id}-curve.png")


if __name__ == "__main__":
    main()
