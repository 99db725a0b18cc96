#!/usr/bin/env python3
"""Trains stable-baselines3 PPO on hyperchaos8d through the mtlhrl service, then evaluates it.

    cargo run --release -- serve &          # the service at http://127.0.0.1:8000
    pip install ./clients/python stable-baselines3
    python clients/python/examples/train_sb3_ppo.py --steps 200000

The observation is the 8-D error; actions are scaled from [-1, 1] to the plant's +-100 bounds
(PPO's Gaussian policy wants a normalized box). Prints the evaluation's mean episode return and
IAE over a few seeds next to the reference controller's (see docs/plants.md in the repository).
"""

import argparse

import gymnasium as gym
import numpy as np

from mtlhrl_client import MtlhrlEnv


class Normalized(gym.ActionWrapper):
    """Maps actions in [-1, 1] onto the plant's action box."""

    def __init__(self, env):
        super().__init__(env)
        self.low, self.high = env.action_space.low, env.action_space.high
        self.action_space = gym.spaces.Box(-1.0, 1.0, env.action_space.shape, np.float32)

    def action(self, action):
        return self.low + (np.clip(action, -1, 1) + 1) * 0.5 * (self.high - self.low)


def iae(info_errors, dt):
    norms = np.abs(np.asarray(info_errors)).sum(axis=1)
    return float((norms[1:] + norms[:-1]).sum() * 0.5 * dt)


def main():
    from stable_baselines3 import PPO

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--url", default="http://127.0.0.1:8000")
    parser.add_argument("--steps", type=int, default=200_000)
    parser.add_argument("--eval-seeds", type=int, default=5)
    args = parser.parse_args()

    env = Normalized(MtlhrlEnv("hyperchaos8d", base_url=args.url))
    model = PPO("MlpPolicy", env, seed=0, verbose=0)
    model.learn(total_timesteps=args.steps)

    returns, iaes = [], []
    for seed in range(args.eval_seeds):
        obs, info = env.reset(seed=seed)
        errors, total, done = [info["error"]], 0.0, False
        while not done:
            action, _ = model.predict(obs, deterministic=True)
            obs, reward, terminated, truncated, info = env.step(action)
            errors.append(info["error"])
            total += reward
            done = terminated or truncated
        returns.append(total)
        iaes.append(iae(errors, 0.01))
    print(f"PPO after {args.steps} steps: return {np.mean(returns):.3f} +- {np.std(returns):.3f}, "
          f"IAE {np.mean(iaes):.3f} +- {np.std(iaes):.3f} over {args.eval_seeds} seeds")
    env.close()


if __name__ == "__main__":
    main()
