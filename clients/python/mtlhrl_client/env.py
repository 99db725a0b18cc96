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
    # A null (`applied_action` after a reset, `episode_seed` after a reset without a seed) is a
    # key without a value: left out, as Gymnasium's vector envs expect (their `_key` masks mark
    # the sub-envs that carry a key; a None among ints breaks SyncVectorEnv's info batching).
    return {
        k: (np.asarray(v, dtype=np.float64) if isinstance(v, list) else v) for k, v in info.items() if v is not None
    }


def _jsonable(options: Optional[dict]) -> Optional[dict]:
    # Gymnasium passes reset options as numpy arrays (`reset_mask` must be one); JSON needs lists.
    if not options:
        return options
    return {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in options.items()}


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
        reply = self.client.reset(self.env_id, seed=seed, options=_jsonable(options))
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
        # The last observation of every sub-env (zeros before the first reset, as in SyncVectorEnv).
        self._observations = np.zeros(self.observation_space.shape, dtype=np.float64)

    def _infos(self, infos: list, indices=None) -> dict:
        """Gymnasium's vector info layout, built by its own `VectorEnv._add_info` (as
        SyncVectorEnv does): every key as an array over all sub-envs with a boolean `_key` mask of
        the sub-envs that carry it (keys whose value is null are left out, see `_info`); in
        `same_step` mode `final_obs` (an object array) and `final_info` (a dict of such arrays)
        for the sub-envs whose episode ended. `indices`: the sub-envs `infos` belong to (a masked
        reset), all of them by default."""
        out: dict[str, Any] = {}
        for i, info in zip(range(len(infos)) if indices is None else indices, infos):
            if info.get("final_observation") is not None:
                final = {
                    "final_obs": np.asarray(info["final_observation"], dtype=np.float64),
                    "final_info": _info(info["final_info"]),
                }
                out = self._add_info(out, final, i)
            step_info = {k: v for k, v in info.items() if k not in ("final_observation", "final_info")}
            out = self._add_info(out, _info(step_info), i)
        return out

    def reset(self, *, seed=None, options: Optional[dict] = None):
        """`seed` as SyncVectorEnv takes it: None (every stream continues), an int (sub-env i
        is seeded seed + i) or a list of `num_envs` ints and Nones (sub-env i: seed[i]; None
        continues its streams)."""
        if isinstance(seed, (list, tuple)):
            return self._reset_each(list(seed), options)
        super().reset(seed=seed)
        reply = self.client.reset(self.env_id, seed=seed, options=_jsonable(options))
        # A masked reset replies for the reset sub-envs only (`indices`); the others keep their
        # last observation, as in SyncVectorEnv.
        indices = reply.get("indices", list(range(self.num_envs)))
        self._observations[indices] = np.asarray(reply["observation"], dtype=np.float64)
        return self._observations.copy(), self._infos(reply["info"], indices)

    def _reset_each(self, seeds: list, options: Optional[dict]):
        """A reset with a seed per sub-env. The service seeds sub-env i of a reset with seed s
        as s + i (mod 2^64), so the sub-envs whose seeds share s_i - i go in one masked reset:
        a list like [s, s + 1, ...] is one request. Seeds are checked before any request, and
        the options are the same in every request, so a bad one fails at the first, before any
        sub-env has changed."""
        if len(seeds) != self.num_envs:
            raise ValueError(f"a list of seeds needs one per sub-env: {self.num_envs}, got {len(seeds)}")
        if not all(s is None or (isinstance(s, (int, np.integer)) and 0 <= s < 2**64) for s in seeds):
            raise ValueError(f"each seed must be None or an integer in [0, 2^64): {seeds}")
        options = dict(options or {})
        mask = options.pop("reset_mask", None)
        mask = np.ones(self.num_envs, dtype=bool) if mask is None else np.asarray(mask)
        if mask.shape != (self.num_envs,) or mask.dtype != np.bool_ or not mask.any():
            raise ValueError(f"reset_mask must be a boolean array of {self.num_envs} with a True: {mask}")
        groups: dict = {}
        for i in np.flatnonzero(mask):
            base = None if seeds[i] is None else (int(seeds[i]) - int(i)) % 2**64
            groups.setdefault(base, []).append(int(i))
        replies = []
        for base, members in groups.items():
            group_mask = np.zeros(self.num_envs, dtype=bool)
            group_mask[members] = True
            replies.append(self.client.reset(
                self.env_id, seed=base, options=_jsonable({**options, "reset_mask": group_mask})
            ))
        pairs = sorted(
            (pair for reply in replies for pair in zip(reply["indices"], reply["observation"], reply["info"])),
            key=lambda pair: pair[0],
        )
        indices = [i for i, _, _ in pairs]
        self._observations[indices] = np.asarray([obs for _, obs, _ in pairs], dtype=np.float64)
        return self._observations.copy(), self._infos([info for _, _, info in pairs], indices)

    def step(self, actions):
        reply = self.client.step(self.env_id, np.asarray(actions, dtype=np.float64).tolist())
        self._observations = np.asarray(reply["observation"], dtype=np.float64)
        return (
            self._observations.copy(),
            np.asarray(reply["reward"], dtype=np.float64),
            np.asarray(reply["terminated"], dtype=bool),
            np.asarray(reply["truncated"], dtype=bool),
            self._infos(reply["info"]),
        )

    def close_extras(self, **kwargs):
        if getattr(self, "env_id", None) is not None:
            try:
                self.client.delete(self.env_id)
            finally:
                self.env_id = None
