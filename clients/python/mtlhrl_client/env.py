"""`gymnasium.Env` and `gymnasium.vector.VectorEnv` over the service."""

from __future__ import annotations

from typing import Any, Optional

import gymnasium as gym
import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv

from .client import Client


def _box(space: dict) -> gym.spaces.Box:
    # JSON has no infinities: the service writes unbounded components as null.
    low = np.array([-np.inf if v is None else v for v in space["low"]], dtype=np.float64)
    high = np.array([np.inf if v is None else v for v in space["high"]], dtype=np.float64)
    return gym.spaces.Box(low, high, shape=tuple(space["shape"]), dtype=np.float64)


def _info(info: dict) -> dict:
    return {k: (np.asarray(v, dtype=np.float64) if isinstance(v, list) else v) for k, v in info.items()}


class MtlhrlEnv(gym.Env):
    """One plant of the service as a Gymnasium environment."""

    metadata = {"render_modes": []}

    def __init__(self, plant: str, base_url: str = "http://127.0.0.1:8000", config: Optional[dict] = None,
                 token: Optional[str] = None):
        self.client = Client(base_url, token)
        created = self.client.create_env(plant, config=config)
        self.env_id = created["env_id"]
        spec = created["spec"]
        self.plant_spec = spec
        self.observation_space = _box(spec["observation_space"])
        self.action_space = _box(spec["action_space"])

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        super().reset(seed=seed)
        reply = self.client.reset(self.env_id, seed=seed, options=options)
        return np.asarray(reply["observation"], dtype=np.float64), _info(reply["info"])

    def step(self, action):
        reply = self.client.step(self.env_id, np.asarray(action, dtype=np.float64).tolist())
        return (
            np.asarray(reply["observation"], dtype=np.float64),
            float(reply["reward"]),
            bool(reply["terminated"]),
            bool(reply["truncated"]),
            _info(reply["info"]),
        )

    def close(self):
        if getattr(self, "env_id", None) is not None:
            try:
                self.client.delete(self.env_id)
            finally:
                self.env_id = None
        super().close()


_MODES = {"next_step": AutoresetMode.NEXT_STEP, "same_step": AutoresetMode.SAME_STEP, "disabled": AutoresetMode.DISABLED}


class MtlhrlVectorEnv(VectorEnv):
    """`num_envs` sub-envs of one plant, stepped by the service in one request."""

    def __init__(self, plant: str, num_envs: int, autoreset_mode: str = "next_step",
                 base_url: str = "http://127.0.0.1:8000", config: Optional[dict] = None, token: Optional[str] = None):
        self.client = Client(base_url, token)
        created = self.client.create_env(plant, num_envs=num_envs, autoreset_mode=autoreset_mode, config=config)
        self.env_id = created["env_id"]
        self.num_envs = num_envs
        spec = created["spec"]
        self.single_observation_space = _box(spec["observation_space"])
        self.single_action_space = _box(spec["action_space"])
        self.observation_space = gym.vector.utils.batch_space(self.single_observation_space, num_envs)
        self.action_space = gym.vector.utils.batch_space(self.single_action_space, num_envs)
        self.metadata = {"autoreset_mode": _MODES[autoreset_mode]}

    def _infos(self, infos: list) -> dict:
        """Gymnasium's vector info layout: every key of the sub-envs' infos as an array over
        sub-envs, with a boolean `_key` mask of the sub-envs that have a value (`applied_action`
        is null after a reset, `episode_seed` without a seed). Episode-end fields are added by
        `step` as `final_obs` / `final_info`."""
        out: dict[str, Any] = {}
        keys = [k for k in infos[0] if k not in ("final_observation", "final_info")] if infos else []
        for key in keys:
            values = [info.get(key) for info in infos]
            mask = np.array([v is not None for v in values])
            if mask.all():
                out[key] = np.asarray(values)
            else:
                out[key] = np.array(
                    [np.asarray(v) if isinstance(v, list) else v for v in values], dtype=object
                )
            out["_" + key] = mask
        return out

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        super().reset(seed=seed)
        reply = self.client.reset(self.env_id, seed=seed, options=options)
        return np.asarray(reply["observation"], dtype=np.float64), self._infos(reply["info"])

    def step(self, actions):
        reply = self.client.step(self.env_id, np.asarray(actions, dtype=np.float64).tolist())
        infos = self._infos(reply["info"])
        finals = [info.get("final_observation") for info in reply["info"]]
        if any(f is not None for f in finals):
            infos["final_obs"] = np.array([np.asarray(f) if f is not None else None for f in finals], dtype=object)
            infos["_final_obs"] = np.array([f is not None for f in finals])
            infos["final_info"] = np.array(
                [_info(info["final_info"]) if "final_info" in info else None for info in reply["info"]],
                dtype=object,
            )
            infos["_final_info"] = infos["_final_obs"]
        return (
            np.asarray(reply["observation"], dtype=np.float64),
            np.asarray(reply["reward"], dtype=np.float64),
            np.asarray(reply["terminated"], dtype=bool),
            np.asarray(reply["truncated"], dtype=bool),
            infos,
        )

    def close_extras(self, **kwargs):
        if getattr(self, "env_id", None) is not None:
            try:
                self.client.delete(self.env_id)
            finally:
                self.env_id = None
