#!/usr/bin/env python3
"""The gym-http-api pattern (Flask + a Gymnasium env per instance, one env per request, no
batching) serving hyperchaos8d, for `mtlhrl bench service --compare`. Routes as in
gym-http-api: POST /v1/envs/ {"env_id"} -> {"instance_id"}; POST /v1/envs/<id>/reset/ ->
{"observation"}; POST /v1/envs/<id>/step/ {"action"} -> {"observation", "reward", "done", "info"}.
The plant step is the NumPy one of benches/hyperchaos8d_numpy.py. Flask's development server
(werkzeug, threaded) closes the connection after every reply, as gym-http-api's did; the
benchmark client reconnects. Prints "listening <port>".
"""

import argparse
import logging
import os
import pathlib
import sys
import uuid

import gymnasium as gym
import numpy as np
from flask import Flask, jsonify, request

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from hyperchaos8d_numpy import TARGET, Hyperchaos8d  # noqa: E402


class Hyperchaos8dEnv(gym.Env):
    def __init__(self):
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (8,), np.float64)
        self.action_space = gym.spaces.Box(-100.0, 100.0, (8,), np.float64)
        self.plant = Hyperchaos8d(0)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        if seed is not None:
            self.plant = Hyperchaos8d(seed)
        return self.plant.reset(), {}

    def step(self, action):
        obs, reward, terminated, truncated = self.plant.step(np.asarray(action, dtype=float))
        return obs, reward, terminated, truncated, {"state": (TARGET - obs).tolist()}


app = Flask(__name__)
envs = {}


@app.post("/v1/envs/")
def create():
    instance_id = uuid.uuid4().hex[:8]
    envs[instance_id] = Hyperchaos8dEnv()
    return jsonify(instance_id=instance_id)


@app.post("/v1/envs/<instance_id>/reset/")
def reset(instance_id):
    obs, _ = envs[instance_id].reset(seed=0)
    return jsonify(observation=obs.tolist())


@app.post("/v1/envs/<instance_id>/step/")
def step(instance_id):
    obs, reward, terminated, truncated, info = envs[instance_id].step(request.get_json()["action"])
    return jsonify(observation=obs.tolist(), reward=float(reward), done=bool(terminated or truncated), info=info)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--port", type=int, default=5000)
    args = parser.parse_args()
    logging.getLogger("werkzeug").setLevel(logging.ERROR)
    print(f"listening {args.port}", flush=True)
    # The reader of that line may close the pipe: send Flask's own banner elsewhere.
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    app.run(host="127.0.0.1", port=args.port)
