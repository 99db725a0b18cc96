"""The raw HTTP/JSON API of `mtlhrl serve`, over one keep-alive session."""

from __future__ import annotations

import time
import urllib.parse
from typing import Any, Optional

import requests

from .errors import MtlhrlError
from .runs import Policy, Runs, _through_restarts

__all__ = ["Client", "MtlhrlError"]


class Client:
    """A connection to `mtlhrl serve` at `base_url`."""

    def __init__(self, base_url: str = "http://127.0.0.1:8000", token: Optional[str] = None, timeout: float = 60.0):
        self.base_url = base_url.rstrip("/")
        self.timeout = timeout
        self.session = requests.Session()
        if token:
            self.session.headers["Authorization"] = f"Bearer {token}"

    def _call(self, method: str, path: str, body: Optional[dict] = None) -> Any:
        response = self.session.request(method, self.base_url + path, json=body, timeout=self.timeout)
        if response.status_code >= 400:
            try:
                error = response.json()["error"]
            except (ValueError, KeyError, TypeError):
                error = {"code": "unexpected", "message": response.text}
            raise MtlhrlError(response.status_code, error["code"], error["message"])
        return response.json() if response.content else None

    def plants(self) -> list:
        return self._call("GET", "/v1/plants")["plants"]

    def plant(self, plant: str) -> dict:
        return self._call("GET", f"/v1/plants/{plant}")

    def create_env(self, plant: str, seed: Optional[int] = None, num_envs: Optional[int] = None,
                   autoreset_mode: Optional[str] = None, config: Optional[dict] = None) -> dict:
        body: dict = {"plant": plant}
        for key, value in (("seed", seed), ("num_envs", num_envs), ("autoreset_mode", autoreset_mode), ("config", config)):
            if value is not None:
                body[key] = value
        return self._call("POST", "/v1/envs", body)

    def reset(self, env_id: str, seed: Optional[int] = None, options: Optional[dict] = None) -> dict:
        body: dict = {}
        if seed is not None:
            body["seed"] = int(seed)
        if options:
            body["options"] = options
        return self._call("POST", f"/v1/envs/{env_id}/reset", body)

    def step(self, env_id: str, action) -> dict:
        return self._call("POST", f"/v1/envs/{env_id}/step", {"action": action})

    def state(self, env_id: str) -> dict:
        return self._call("GET", f"/v1/envs/{env_id}/state")

    def delete(self, env_id: str) -> None:
        self._call("DELETE", f"/v1/envs/{env_id}")

    @property
    def runs(self) -> Runs:
        """The service's training runs: `submit`, `list`, `get` (see `mtlhrl_client.runs`)."""
        return Runs(self)

    def policy(self, run_id: str, session: Optional[str] = None) -> Policy:
        """The greedy policy of run `run_id`'s latest checkpoint (`Policy.act`, `act_batch`)."""
        return Policy(self, run_id, session)

    def evaluate(self, plant: str, controller: str, seeds: Optional[int] = None, config: Optional[dict] = None,
                 timeout: Optional[float] = None, poll: float = 0.2, against: Optional[str] = None,
                 training_defaults: bool = False) -> dict:
        """Runs the evaluation protocol on the service (`POST /v1/evaluations`) and waits: the
        report `mtlhrl eval --format json` prints (`per_seed`, `mean`, `std`, `diverged`, ...).
        `controller` is a model-based one (`reference`, `pd`, ...) or `run:ID`, a run's latest
        checkpoint; `config` maps "section.key" of [plant], [controller], [eval] to values;
        `against`, a second controller, adds `paired`: the indices minus its, seed by seed;
        `training_defaults` puts the plant's training defaults' [plant] and [controller] under
        `config` (`reference` is then the training runs' warm-start law)."""
        body: dict = {"plant": plant, "controller": controller}
        if training_defaults:
            body["training_defaults"] = True
        for key, value in (("seeds", seeds), ("config", config), ("against", against)):
            if value is not None:
                body[key] = value
        job = self._call("POST", "/v1/evaluations", body)
        path, start = f"/v1/evaluations/{job['evaluation_id']}", time.monotonic()
        while True:
            job = _through_restarts(lambda: self._call("GET", path), start, timeout, poll)
            if job["status"] == "finished":
                return job["result"]
            if job["status"] == "failed":
                raise MtlhrlError(200, "evaluation_failed", job.get("error", ""))
            if timeout is not None and time.monotonic() - start > timeout:
                raise TimeoutError(f"evaluation {job['evaluation_id']} still {job['status']} after {timeout} s")
            time.sleep(poll)

    def robots(self) -> list:
        """The shipped robots the `arm` plant simulates by name (`GET /v1/robots`)."""
        return self._call("GET", "/v1/robots")["robots"]

    def urdf_files(self) -> list:
        """The URDF files of the server's `--urdf-dir`, the names `config={"urdf": NAME}` takes
        (`GET /v1/urdf-files`; empty when it serves none)."""
        return self._call("GET", "/v1/urdf-files")["files"]

    def urdf_file(self, name: str) -> dict:
        """One such file's arm as `robots()` describes a robot: root and tip links, joints
        (`GET /v1/urdf-files/{file}`)."""
        return self._call("GET", f"/v1/urdf-files/{urllib.parse.quote(name, safe='')}")

    def kinematics(self, plant: str, positions, config=None) -> dict:
        """The arm's tip pose at each joint-position list (`POST /v1/plants/{plant}/kinematics`)."""
        body: dict = {"positions": positions}
        if config is not None:
            body["config"] = config
        return self._call("POST", f"/v1/plants/{plant}/kinematics", body)

    def model(self, plant: str, states, actions, t=None, quantities=None, config=None) -> dict:
        body: dict = {"states": states, "actions": actions}
        for key, value in (("t", t), ("quantities", quantities), ("config", config)):
            if value is not None:
                body[key] = value
        return self._call("POST", f"/v1/plants/{plant}/model", body)
