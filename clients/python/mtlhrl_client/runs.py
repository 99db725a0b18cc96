"""The training runs of `mtlhrl serve` (`/v1/runs`) and their trained policies (`/v1/policies`)."""

from __future__ import annotations

import time as _time
from typing import TYPE_CHECKING, Any, Optional, Sequence

from .errors import MtlhrlError

if TYPE_CHECKING:
    from .client import Client


class RunEnded(RuntimeError):
    """A run that `Run.wait` waited for ended without finishing (failed or stopped)."""

    def __init__(self, run: dict):
        error = run.get("error")
        super().__init__(f"run {run['run_id']} is {run['status']}" + (f": {error}" if error else ""))
        self.run = run


def _through_restarts(read, start: float, timeout: Optional[float], poll: float):
    """`read()`, tried again while the service is unreachable or answers 5xx (a restarted
    server resumes its runs and jobs), until `timeout` seconds after `start`."""
    import requests

    while True:
        try:
            return read()
        except (requests.ConnectionError, MtlhrlError) as e:
            if isinstance(e, MtlhrlError) and e.status < 500:
                raise
            if timeout is not None and _time.monotonic() - start > timeout:
                raise
            _time.sleep(poll)


class Run:
    """One training run of the service, by id."""

    def __init__(self, client: "Client", run_id: str):
        self.client, self.id = client, run_id

    def __repr__(self) -> str:
        return f"Run({self.id!r})"

    def info(self) -> dict:
        """Status, progress (env_steps, episodes, updates_per_second, last_iae, last_return,
        eta_seconds), the request, and the effective config once training has started."""
        return self.client._call("GET", f"/v1/runs/{self.id}")

    @property
    def status(self) -> str:
        """queued, running, finished, failed or stopped."""
        return self.info()["status"]

    def wait(self, timeout: Optional[float] = None, poll: float = 0.5) -> dict:
        """Blocks until the run finishes and returns its info; raises `RunEnded` if it fails or
        is stopped, `TimeoutError` after `timeout` seconds."""
        start = _time.monotonic()
        while True:
            run = _through_restarts(self.info, start, timeout, poll)
            if run["status"] == "finished":
                return run
            if run["status"] in ("failed", "stopped"):
                raise RunEnded(run)
            if timeout is not None and _time.monotonic() - start > timeout:
                raise TimeoutError(f"run {self.id} still {run['status']} after {timeout} s")
            _time.sleep(poll)

    def curve(self) -> list[dict]:
        """The in-training evaluations so far, one dict per point (env_steps, episodes, updates,
        eval_return, iae, ise, diverged, wall_seconds, ...)."""
        return self.client._call("GET", f"/v1/runs/{self.id}/curve")["points"]

    def stop(self) -> dict:
        """Stops the run (its checkpoint is kept)."""
        return self.client._call("POST", f"/v1/runs/{self.id}/stop", {})

    def resume(self, total_steps: Optional[int] = None) -> dict:
        """Queues a stopped, failed or finished run again from its checkpoint (a finished one
        needs a larger `total_steps`)."""
        body = {} if total_steps is None else {"total_steps": int(total_steps)}
        return self.client._call("POST", f"/v1/runs/{self.id}/resume", body)

    def delete(self) -> None:
        """Stops the run and removes its files."""
        self.client._call("DELETE", f"/v1/runs/{self.id}")

    def policy(self, session: Optional[str] = None) -> "Policy":
        """The run's trained policy (see `Policy`)."""
        return Policy(self.client, self.id, session)


class Runs:
    """The service's training runs (`Client.runs`)."""

    def __init__(self, client: "Client"):
        self.client = client

    def submit(self, algo: str, plant: str, seed: Optional[int] = None, total_steps: Optional[int] = None,
               config: Optional[dict] = None) -> Run:
        """Queues a training run, as `mtlhrl train --algo ALGO --plant PLANT --seed SEED --set
        total_steps=N --set KEY=VALUE...` would train it; `config` maps "section.key" to values."""
        body: dict[str, Any] = {"algo": algo, "plant": plant}
        for key, value in (("seed", seed), ("total_steps", total_steps), ("config", config)):
            if value is not None:
                body[key] = value
        return Run(self.client, self.client._call("POST", "/v1/runs", body)["run_id"])

    def list(self, status: Optional[str] = None) -> list[dict]:
        """Every run's info, oldest first; only those with `status` when given."""
        path = "/v1/runs" if status is None else f"/v1/runs?status={status}"
        return self.client._call("GET", path)["runs"]

    def get(self, run_id: str) -> Run:
        """A run by id (it must exist)."""
        run = Run(self.client, run_id)
        run.info()
        return run


class Policy:
    """The greedy policy of a run's latest checkpoint, served by `POST /v1/policies/{run}/act`.
    Without a session each observation is acted on from a fresh episode's state; with one, the
    policy's state (a filter, a held subgoal) carries from one `act` to the next, as in an
    episode, until `reset`."""

    def __init__(self, client: "Client", run_id: str, session: Optional[str] = None):
        self.client, self.run_id, self.session = client, run_id, session
        self._restart = session is not None

    def _post(self, body: dict) -> dict:
        return self.client._call("POST", f"/v1/policies/{self.run_id}/act", body)

    def act(self, observation: Sequence[float], time: float = 0.0) -> list[float]:
        """The action for `observation` at episode time `time`, in the plant's units."""
        body: dict[str, Any] = {"observation": [float(x) for x in observation], "time": float(time)}
        if self.session is not None:
            body["session"] = self.session
            if self._restart:
                body["reset"] = True
                self._restart = False
        return self._post(body)["action"]

    def act_batch(self, observations: Sequence[Sequence[float]], times: Optional[Sequence[float]] = None) -> list[list[float]]:
        """The actions for a batch of observations (each from a fresh state; no session)."""
        if self.session is not None:
            raise ValueError("a session acts on one observation at a time")
        body: dict[str, Any] = {"observations": [[float(x) for x in row] for row in observations]}
        if times is not None:
            body["times"] = [float(t) for t in times]
        return self._post(body)["actions"]

    def reset(self) -> None:
        """Starts the session's episode over at the next `act`."""
        self._restart = self.session is not None
